// hxtube: the command line. Exit codes: 0 ok, 1 run failed numerically, 2 bad input.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "commands.hpp"
#include "config_reader.hpp"

int main(int argc, char** argv) {
    CLI::App app{"hxtube: squeeze-film and contact forces on heat-exchanger tubes"};
    app.require_subcommand(1);
    hxtube::register_commands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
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
