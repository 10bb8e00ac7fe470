#pragma once
// An option whose text names one value of an enum (--mode dvr, --path block): it binds straight
// into the settings, and the help lists the names, not the numbers behind them.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace tc {

template <class Enum>
CLI::Option* addEnumOption(CLI::App& app, const std::string& name, Enum& target, const std::vector<std::pair<std::string, Enum>>& names,
                           const std::string& help) {
  std::map<std::string, Enum> byName(names.begin(), names.end());
  std::string list, current;
  for (const auto& [text, value] : names) {
    list += (list.empty() ? "" : "|") + text;
    if (value == target) current = text;
  }
  return app.add_option(name, target, help)
      ->transform(CLI::CheckedTransformer(byName).description(""))
      ->type_name(list)
      ->default_str(current);
}

}  // namespace tc
