#pragma once
// The subcommands of `tubecast`. Each registers its options on the CLI11 app and returns the
// function that runs it; main() only wires them and maps errors to exit codes.
#include <functional>

#include <CLI/CLI.hpp>

namespace tc {

using Command = std::function<int()>;

Command addInfoCommand(CLI::App& app);
Command addPhantomCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addExtractCommand(CLI::App& app);
Command addReformatCommand(CLI::App& app);
Command addMeasureCommand(CLI::App& app);
Command addPlaqueTfCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);  // registers `view` and the same options on the top level

}  // namespace tc
