#include "commands.hpp"

#include <map>

namespace hxtube {

namespace {
std::map<const CLI::App*, CommandAction>& actions() {
    static std::map<const CLI::App*, CommandAction> a;
    return a;
}
}  // namespace

void add_command(CLI::App* sub, CommandAction action) { actions()[sub] = std::move(action); }

CLI::Option* add_max_steps(CLI::App* sub, double& cap) {
    return sub->add_option("--max-steps", cap, "refuse a run or sweep that plans more integration steps than this")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
}

void register_commands(CLI::App& app) {
    register_run(app);
    register_validate(app);
    register_sweep(app);
    register_merge(app);
    register_query(app);
    register_fit_fmod(app);
    register_modes(app);
    register_bench(app);
    register_schema(app);
}

int run_selected(CLI::App& app) {
    for (CLI::App* sub : app.get_subcommands()) {
        if (auto it = actions().find(sub); it != actions().end()) return it->second();
        if (!sub->get_subcommands().empty()) return run_selected(*sub);
    }
    return 2;
}

}  // namespace hxtube
