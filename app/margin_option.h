#pragma once
// `--margin auto|X`, shared by render and the window: the fuzzy margin as a radius multiplier,
// or `auto`, the scene's opening margin (where its wall profile reaches the background).
#include <string>

#include <CLI/CLI.hpp>

#include "model/scene.h"

namespace tc {

CLI::Option* addMarginOption(CLI::App& app, std::string& margin);

// The multiplier `margin` names for `scene` (auto: openingMargin).
double resolveMargin(const std::string& margin, const Scene& scene);

}  // namespace tc
