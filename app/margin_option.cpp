#include "margin_option.h"

#include "renderer/view_defaults.h"

namespace tc {

namespace {

constexpr double kMarginMin = 0.1, kMarginMax = 50.0;

}  // namespace

CLI::Option* addMarginOption(CLI::App& app, std::string& margin) {
  return app
      .add_option("--margin", margin,
                  "Fuzzy margin: radius multiplier (the paper used 1.0, 2.0, 2.5), or auto: where the image's wall profile reaches the "
                  "background")
      ->check(CLI::IsMember({"auto"}) | CLI::Range(kMarginMin, kMarginMax))
      ->capture_default_str();
}

double resolveMargin(const std::string& margin, const Scene& scene) {
  return margin == "auto" ? openingMargin(scene) : std::stod(margin);
}

}  // namespace tc
