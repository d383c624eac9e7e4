// `hxtube merge OUT.h5 PART.h5...`: the slices of an array job (sweep --slice K/N) as the one
// results file of the whole sweep.
#include <filesystem>
#include <fmt/format.h>
#include <memory>

#include "commands.hpp"
#include "config_reader.hpp"
#include "output_lock.hpp"
#include "storage/results_merge.hpp"

namespace hxtube {

void register_merge(CLI::App& app) {
    struct Args {
        std::string out;
        std::vector<std::string> parts;
        bool force = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("merge", "Join the results files of a sweep's slices (sweep --slice K/N)");
    sub->add_option("out", a->out, "the merged results file")->required();
    sub->add_option("parts", a->parts, "every slice's results file")->required()->check(CLI::ExistingFile);
    sub->add_flag("--force", a->force, "overwrite an existing output");
    add_command(sub, [a] {
        check_writable_output(a->out, "out");
        for (const std::string& p : a->parts)
            if (p == a->out) throw ConfigError("out", fmt::format("error: the output {} is one of the parts", a->out));
        const OutputLock lock(a->out, "out");
        if (!a->force && std::filesystem::exists(a->out))
            throw ConfigError("out", fmt::format("error: {} exists; use --force to overwrite it", a->out));
        const MergeSummary s = merge_results(a->out, a->parts);
        fmt::print("{}: {} points from {} slices ({} failed)\n", a->out, s.points, a->parts.size(), s.failed);
        return s.failed > 0 ? 1 : 0;
    });
}

}  // namespace hxtube
