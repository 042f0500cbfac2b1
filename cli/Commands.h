#pragma once
/// @file Commands.h
/// Each `fatiguesim` subcommand adds itself to the CLI11 app and sets `run` to the work it does
/// once the command line has been parsed. `run` returns the exit status; bad input throws
/// io::UsageError (exit 2).

#include <functional>

namespace CLI {
class App;
}

namespace fsim::cli {

using CommandAction = std::function<int()>;

void addXiaCommand(CLI::App& app, CommandAction& run);
void addIdaCommand(CLI::App& app, CommandAction& run);
void addIdCommand(CLI::App& app, CommandAction& run);
void addSimulateCommand(CLI::App& app, CommandAction& run);
void addElbowCommand(CLI::App& app, CommandAction& run);
void addViewCommand(CLI::App& app, CommandAction& run);
void addSweepCommand(CLI::App& app, CommandAction& run);
void addInspectCommand(CLI::App& app, CommandAction& run);

}  // namespace fsim::cli
