// SIGINT and SIGTERM as stop requests for a command's life (hxtube/core/stop_request.hpp): the
// sweep under way ends within a step of each point, writes what it has and releases its lock. A
// second signal ends the process at once, as the first would have without this.
#pragma once

namespace hxtube {

class StopOnSignals {
public:
    StopOnSignals();
    ~StopOnSignals();  // the previous handlers back
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;
    // The signal that asked to stop, 0 if none did.
    static int received();
    static const char* name(int signal);
};

}  // namespace hxtube
