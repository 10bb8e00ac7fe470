#include "renderer/modes/render_mode.h"

namespace tc {

namespace {
constexpr struct {
  Compositing mode;
  const char* name;
} kModes[] = {{Compositing::Mip, "mip"}, {Compositing::Cvp, "cvp"}, {Compositing::Dvr, "dvr"}, {Compositing::Mida, "mida"}, {Compositing::Peel, "peel"}};
}  // namespace

const char* compositingName(Compositing c) {
  for (const auto& m : kModes)
    if (m.mode == c) return m.name;
  return "?";
}

bool parseCompositing(const std::string& name, Compositing& out) {
  for (const auto& m : kModes)
    if (name == m.name) {
      out = m.mode;
      return true;
    }
  return false;
}

}  // namespace tc
