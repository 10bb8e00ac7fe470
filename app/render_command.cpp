#include "commands.h"
namespace tc {
Command addRenderCommand(CLI::App& app) {
  app.add_subcommand("render", "Render to an image (not yet built)");
  return [] { return 1; };
}
}  // namespace tc
