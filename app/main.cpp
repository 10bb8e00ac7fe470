// tubecast: selective volume rendering of segmented vessels.
// With no subcommand it opens the window (`view`).
// Exit codes: 0 success, 1 usage error, 2 bad input (a file or a value), 3 internal error.
#include <cstdio>
#include <exception>
#include <map>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model/input_error.h"
#include "model/load_limits.h"

int main(int argc, char** argv) {
  CLI::App app{"tubecast: volume rendering through segmented vessels"};
  app.require_subcommand(0, 1);
  // Accepted before or after the subcommand's name.
  app.fallthrough();
  std::string memoryLimit;
  app.add_option("--memory-limit", memoryLimit,
                 "Largest allocation a file may ask for, e.g. 4G or 512M (default: physical memory, or $TUBECAST_MEMORY_LIMIT)");
  std::map<std::string, tc::Command> commands;
  tc::Command view;  // `view`, and what runs without a subcommand
  try {
    commands["info"] = tc::addInfoCommand(app);
    commands["phantom"] = tc::addPhantomCommand(app);
    commands["render"] = tc::addRenderCommand(app);
    commands["bench"] = tc::addBenchCommand(app);
    commands["extract"] = tc::addExtractCommand(app);
    commands["reformat"] = tc::addReformatCommand(app);
    commands["measure"] = tc::addMeasureCommand(app);
    commands["plaque-tf"] = tc::addPlaqueTfCommand(app);
    view = tc::addViewCommand(app);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tubecast: %s\n", e.what());
    return 3;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (!memoryLimit.empty()) tc::LoadLimits::setDefaultMaxBytes(tc::parseByteSize(memoryLimit, "--memory-limit"));
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
    return view();
  } catch (const tc::InputError& e) {
    std::fprintf(stderr, "tubecast: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tubecast: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tubecast: internal error: %s\n", e.what());
    return 3;
  }
}
