// tubecast: selective volume rendering of segmented vessels.
// With no subcommand it opens the window (`view`).
// Exit codes: 0 success, 1 usage error, 2 bad input (a file or a value), 3 internal error.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <new>
#include <numeric>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model/input_error.h"
#include "model/load_limits.h"

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A first word that is no option, no command and no file (no dot, no slash, not on disk) was
// meant as a command: the message names it and the nearest command. Empty when it is fine.
std::string unknownCommandMessage(int argc, char** argv, const std::vector<std::string>& names) {
  if (argc < 2) return {};
  const std::string word = argv[1];
  std::error_code ec;
  if (word.empty() || word[0] == '-' || word.find_first_of("./") != std::string::npos || std::filesystem::exists(word, ec) ||
      std::find(names.begin(), names.end(), word) != names.end())
    return {};
  const auto nearest = std::min_element(names.begin(), names.end(), [&](const std::string& a, const std::string& b) { return editDistance(word, a) < editDistance(word, b); });
  if (editDistance(word, *nearest) <= 2) return "unknown command '" + word + "'; did you mean '" + *nearest + "'?";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return "unknown command '" + word + "' (commands: " + list + "; or give a volume file to open)";
}

}  // namespace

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
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (const std::string unknown = unknownCommandMessage(argc, argv, names); !unknown.empty()) {
    std::fprintf(stderr, "tubecast: %s\n", unknown.c_str());
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // help is not an error; every usage error is status 1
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
