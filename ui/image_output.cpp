#include "image_output.h"

#include <OpenImageIO/imageio.h>

#include "model/input_error.h"

namespace tc {

void writeImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError(path + ": cannot write this image format: " + OIIO::geterror());
  const OIIO::ImageSpec spec(w, h, channels, type);
  if (!out->open(path, spec) || !out->write_image(type, pixels)) throw InputError(path + ": " + out->geterror());
  out->close();
}

}  // namespace tc
