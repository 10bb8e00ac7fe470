// The image-writing module (libtubecast_image_io.so), loaded by writeImage on first use: the only
// code that touches OpenImageIO in the tubecast executable. C entry point, so that the loader
// needs no C++ symbol names.
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>

#include <OpenImageIO/imageio.h>

namespace {

void setError(char* error, std::size_t size, const std::string& why) {
  if (size == 0) return;
  std::strncpy(error, why.c_str(), size - 1);
  error[size - 1] = '\0';
}

}  // namespace

// type: 0 uint8, 1 float, 2 int32. Returns 0 on success, otherwise writes the reason into `error`.
extern "C" __attribute__((visibility("default"))) int tubecast_write_image(const char* path, int w, int h, int channels, int type,
                                                                           const void* pixels, char* error, std::size_t errorSize) {
  namespace fs = std::filesystem;
  const OIIO::TypeDesc desc = type == 0 ? OIIO::TypeDesc::UINT8 : type == 1 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::INT32;
  // Written beside the target under a temporary name with the same extension (OIIO picks the
  // format by it), then renamed over it: a failed write never truncates an existing image.
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                                               target.extension().string());
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    setError(error, errorSize, "cannot write this image format: " + OIIO::geterror());
    return 1;
  }
  const OIIO::ImageSpec spec(w, h, channels, desc);
  std::error_code ec;
  if (!out->open(tmp.string(), spec) || !out->write_image(desc, pixels) || !out->close()) {
    std::string why = out->geterror();
    fs::remove(tmp, ec);
    setError(error, errorSize, why.empty() ? "write failed" : why);
    return 1;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    setError(error, errorSize, "cannot replace: " + ec.message());
    return 1;
  }
  return 0;
}
