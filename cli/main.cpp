// fatiguesim: the command-line tool. Subcommands live in their own files (see Commands.h).
#include "cli/Commands.h"
#include "cli/ValidateCommand.h"
#include "fatiguesim/Version.h"
#include "io/UsageError.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace {

/// CLI11 reports a word that names no subcommand as "A subcommand is required"; name the word and
/// the subcommands there are instead.
void rejectUnknownSubcommand(CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return;
    std::string known;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        if (sub->check_name(argv[1])) return;
        known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    throw fsim::io::UsageError("unknown subcommand '" + std::string(argv[1]) + "' (known: " + known +
                               "; see fatiguesim --help)");
}

}  // namespace

int main(int argc, char** argv) {
    using namespace fsim::cli;
    namespace io = fsim::io;
    CLI::App app{"FatigueSim: muscle fatigue in multibody biomechanics"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "fatiguesim " FSIM_VERSION);
    CommandAction run;
    addXiaCommand(app, run);
    addSimulateCommand(app, run);
    addIdaCommand(app, run);
    addIdCommand(app, run);
    addElbowCommand(app, run);
    addValidateCommand(app, run);
    addViewCommand(app, run);
    addSweepCommand(app, run);
    addInspectCommand(app, run);
    try {
        rejectUnknownSubcommand(app, argc, argv);
        app.parse(argc, argv);
        return run ? run() : io::kExitOk;
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "fatiguesim: error: " << e.what() << " (see fatiguesim --help)\n";
        return io::kExitUsage;
    } catch (const io::UsageError& e) {
        std::cerr << "fatiguesim: error: " << e.what() << "\n";
        return io::kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "fatiguesim: failed: " << e.what() << "\n";
        return io::kExitFailure;
    }
}
