// `hxtube schema`: the results file layout, generated from the analyses' column declarations
// (results_schema/sweep_results.json is this output, checked in; a test compares the two).
#include <iostream>

#include "commands.hpp"
#include "results_layout.hpp"

namespace hxtube {

void register_schema(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("schema", "Print the layout of a sweep results file (JSON)");
    add_command(sub, [] {
        std::cout << results_schema().dump(2) << '\n';
        return 0;
    });
}

}  // namespace hxtube
