// hxtube: the command line. Exit codes: 0 ok, 1 run failed numerically, 2 bad input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <sys/prctl.h>
#include <unistd.h>
#include <hdf5.h>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "commands.hpp"
#include "config_reader.hpp"
#include "provenance.hpp"

int main(int argc, char** argv) {
    // A file-size limit (ulimit -f) is a write error like a full disk, not a signal.
    std::signal(SIGXFSZ, SIG_IGN);
    // Every file is closed explicitly (and checked); HDF5's exit handler would retry a file whose
    // close failed on a full disk and crash in it (HDF5 1.10), so it is not installed.
    H5dont_atexit();
    // HDF5 failures are reported by hxtube's own messages, not HDF5's error stack.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    // A rank started by mpirun dies with it: a killed mpirun must not leave ranks that hold
    // the output's lock or keep computing (they would otherwise run on for about a second).
    if (std::getenv("OMPI_COMM_WORLD_RANK")) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() == 1) return 1;  // mpirun died before the line above
    }
    hxtube::record_command_line(argc, argv);
    CLI::App app{"hxtube: squeeze-film and contact forces on heat-exchanger tubes"};
    app.set_version_flag("--version", hxtube::version_text());
    app.require_subcommand(1);
    hxtube::register_commands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        if (argc > 1 && argv[1][0] != '-') {
            std::vector<std::string> names;
            for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
            if (std::find(names.begin(), names.end(), argv[1]) == names.end())
                if (const std::string near = hxtube::nearest_spelling(argv[1], names); !near.empty())
                    std::cerr << fmt::format("did you mean \"hxtube {}\"?\n", near);
        }
        return rc == 0 ? 0 : 2;
    }
    try {
        return hxtube::run_selected(app);
    } catch (const hxtube::ConfigError& e) {
        std::cerr << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "hxtube: " << e.what() << '\n';
        return 1;
    }
}
