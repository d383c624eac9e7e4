// `hxtube schema`: the results file layout, generated from the analyses' column declarations
// (results_schema/sweep_results.json is this output, checked in; a test compares the two);
// `hxtube schema --config run|sweep`: the JSON Schema of a config, generated from the parsers'
// declarations (results_schema/run_config.schema.json, sweep_config.schema.json).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "run/config_schema.hpp"
#include "storage/results_layout.hpp"

namespace hxtube {

void register_schema(CLI::App& app) {
    auto config = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand("schema", "Print the layout of a sweep results file, or a config's JSON Schema");
    sub->add_option("--config", *config, "print the JSON Schema of a run or a sweep config instead")
        ->check(CLI::IsMember({"run", "sweep"}));
    add_command(sub, [config] {
        const nlohmann::json s = config->empty()   ? results_schema()
                                 : *config == "run" ? run_config_schema()
                                                    : sweep_config_schema();
        std::cout << s.dump(2) << '\n';
        return 0;
    });
}

}  // namespace hxtube
