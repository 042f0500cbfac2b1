// fsim_validate_dev: `fatiguesim validate` on its own, for developing the suite before the lead
// registers the command in cli/main.cpp (same parsing and exit statuses).
#include "cli/UsageError.h"
#include "validation/suite/ValidateCommand.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    using namespace fsim::cli;
    CLI::App app{"fsim_validate_dev: the validate subcommand alone"};
    app.require_subcommand(1);
    CommandAction run;
    addValidateCommand(app, run);
    try {
        app.parse(argc, argv);
        return run ? run() : kExitOk;
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? kExitOk : kExitUsage;
    } catch (const UsageError& e) {
        std::cerr << "fsim_validate_dev: error: " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "fsim_validate_dev: failed: " << e.what() << "\n";
        return kExitFailure;
    }
}
