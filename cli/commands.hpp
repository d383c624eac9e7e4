// Subcommands of the hxtube CLI; each lives in its own file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hxtube {

void register_commands(CLI::App& app);
// Runs the subcommand that was parsed; returns the process exit code.
int run_selected(CLI::App& app);

// Registered by each command file.
using CommandAction = std::function<int()>;
void add_command(CLI::App* sub, CommandAction action);

// --max-steps: the cap on planned integration steps (kDefaultMaxPlannedSteps, docs/SWEEPS.md).
CLI::Option* add_max_steps(CLI::App* sub, double& cap);

void register_run(CLI::App& app);
void register_validate(CLI::App& app);
void register_bench(CLI::App& app);
void register_sweep(CLI::App& app);
void register_query(CLI::App& app);
void register_fit_fmod(CLI::App& app);
void register_modes(CLI::App& app);
void register_schema(CLI::App& app);
void register_merge(CLI::App& app);

}  // namespace hxtube
