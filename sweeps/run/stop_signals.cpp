#include "run/stop_signals.hpp"

#include <csignal>

#include "hxtube/core/stop_request.hpp"

namespace hxtube {

namespace {

volatile std::sig_atomic_t g_received = 0;
struct sigaction g_previous_int, g_previous_term;

extern "C" void on_stop_signal(int sig) {
    if (g_received != 0) {
        // The second: the default action (the process ends by this signal).
        std::signal(sig, SIG_DFL);
        std::raise(sig);
        return;
    }
    g_received = sig;
    request_stop();
}

}  // namespace

StopOnSignals::StopOnSignals() {
    g_received = 0;
    clear_stop_request();
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &g_previous_int);
    sigaction(SIGTERM, &sa, &g_previous_term);
}

StopOnSignals::~StopOnSignals() {
    sigaction(SIGINT, &g_previous_int, nullptr);
    sigaction(SIGTERM, &g_previous_term, nullptr);
}

int StopOnSignals::received() { return g_received; }

const char* StopOnSignals::name(int signal) {
    return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

}  // namespace hxtube
