// `hxtube modes CONFIG [--json]`: natural frequencies and planes of a finite-element tube
// without its loose supports (the FREMOD step), without a time run.
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "run/config_document.hpp"
#include "config_reader.hpp"
#include "hxtube/tubes/fe_tube_model.hpp"
#include "run_config.hpp"

namespace hxtube {

void register_modes(CLI::App& app) {
    struct Args {
        std::string config, solver = "auto";
        bool json = false;
        std::string supports = "free";
    };
    auto a = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("modes", "Natural frequencies of a finite-element tube (tube.model = \"fe\")");
    sub->add_option("config", a->config, "run configuration with tube.model = \"fe\" (or a sweep config: its base)")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_flag("--json", a->json, "print one JSON object (with the nodes' positions and the modes' translations)");
    sub->add_option("--supports", a->supports, "the loose supports in the modes: free (the model's own) or pinned (the stability screen's)")
        ->check(CLI::IsMember({"free", "pinned"}));
    sub->add_option("--solver", a->solver,
                    "auto (sparse Lanczos for the lowest modes of a large model), dense, or sparse")
        ->check(CLI::IsMember({"auto", "dense", "sparse"}));
    add_command(sub, [a] {
        // A sweep config's tube is its base's (a base_config file's errors name /base_config).
        const nlohmann::json doc = read_json_file(a->config);
        const nlohmann::json run = run_config_of(doc, config_dir(a->config));
        RunConfig cfg;
        try {
            cfg = parse_run_config(run);
        } catch (const ConfigError& e) {
            if (is_sweep_config(doc)) throw e.under("/base", "the sweep's base");
            throw;
        }
        const FeTubeModel* fe = cfg.spec.tube.as<FeTubeModel>();
        if (!fe)
            throw ConfigError::at("/tube/model", fmt::format("modes needs \"fe\", got \"{}\"",
                                                         cfg.spec.tube->name()));
        const BeamModel beam = a->supports == "pinned" ? fe->beam_with_supports_pinned() : fe->spec.beam;
        const AssembledBeam asm_ = assemble(beam);
        const EigenMethod method = a->solver == "dense"    ? EigenMethod::dense
                                   : a->solver == "sparse" ? EigenMethod::sparse
                                                           : EigenMethod::automatic;
        const Modes m = natural_modes(beam, asm_, fe->spec.modes, method);
        nlohmann::json modes = nlohmann::json::array();
        for (int i = 0; i < m.omega_rad_per_s.size(); ++i) {
            nlohmann::json shape = nlohmann::json::array();
            for (int node = 0; node < beam.nodes(); ++node)
                shape.push_back({m.shape(6 * node, i), m.shape(6 * node + 1, i), m.shape(6 * node + 2, i)});
            modes.push_back({{"mode", i + 1}, {"frequency_Hz", m.omega_rad_per_s[i] / (2 * std::numbers::pi)},
                             {"plane", std::string(1, m.plane[static_cast<std::size_t>(i)])}, {"translation_m", shape}});
        }
        if (a->json) {
            nlohmann::json nodes = nlohmann::json::array();
            for (const Eigen::Vector3d& x : beam.mesh().x) nodes.push_back({x[0], x[1], x[2]});
            std::cout << nlohmann::json{{"kept_dof", asm_.kept.size()}, {"nodes_m", nodes}, {"modes", modes}}.dump() << '\n';
            return 0;
        }
        fmt::print("{} kept DOF; the lowest {} modes of the tube {}:\n", asm_.kept.size(), modes.size(),
                   a->supports == "pinned" ? "with its loose supports pinned" : "without its loose supports");
        fmt::print("  mode  frequency (Hz)  plane\n");
        for (const auto& x : modes)
            fmt::print("  {:4}  {:14.3f}  {}\n", x["mode"].get<int>(), x["frequency_Hz"].get<double>(), x["plane"].get<std::string>());
        return 0;
    });
}

}  // namespace hxtube
