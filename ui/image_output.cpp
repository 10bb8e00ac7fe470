#include "image_output.h"

#include <unistd.h>

#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "model/input_error.h"

namespace tc {

void writeImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels) {
  namespace fs = std::filesystem;
  // Written beside the target under a temporary name with the same extension (OIIO picks the
  // format by it), then renamed over it: a failed write never truncates an existing image.
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                                               target.extension().string());
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError(path + ": cannot write this image format: " + OIIO::geterror());
  const OIIO::ImageSpec spec(w, h, channels, type);
  std::error_code ec;
  if (!out->open(tmp.string(), spec) || !out->write_image(type, pixels) || !out->close()) {
    std::string why = out->geterror();
    fs::remove(tmp, ec);
    if (why.empty()) why = "write failed";
    throw InputError(path + ": " + why);
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path + ": cannot replace: " + ec.message());
  }
}

}  // namespace tc
