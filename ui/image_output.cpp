#include "image_output.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include "model/input_error.h"

namespace tc {

namespace {

using WriteFn = int (*)(const char*, int, int, int, int, const void*, char*, std::size_t);

// The module sits beside the executable; a test binary elsewhere in the build tree finds it by
// the path CMake gave at build time.
WriteFn loadWriter(std::string& why) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::string tried;
  for (const fs::path& candidate : {ec ? fs::path() : exe.parent_path() / TUBECAST_IMAGE_IO_NAME, fs::path(TUBECAST_IMAGE_IO_PATH)}) {
    if (candidate.empty()) continue;
    if (void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      if (auto fn = reinterpret_cast<WriteFn>(::dlsym(handle, "tubecast_write_image"))) return fn;
    }
    const char* e = ::dlerror();
    tried += std::string(tried.empty() ? "" : "; ") + (e ? e : candidate.string() + ": no tubecast_write_image");
  }
  why = "cannot load the image writer (" + tried + ")";
  return nullptr;
}

}  // namespace

void writeImage(const std::string& path, int w, int h, int channels, PixelType type, const void* pixels) {
  static std::once_flag once;
  static WriteFn write = nullptr;
  static std::string loadError;
  std::call_once(once, [] { write = loadWriter(loadError); });
  if (!write) throw InputError(path + ": " + loadError);
  char error[1024] = "";
  const int code = type == PixelType::UInt8 ? 0 : type == PixelType::Float ? 1 : 2;
  if (write(path.c_str(), w, h, channels, code, pixels, error, sizeof error) != 0) throw InputError(path + ": " + error);
}

}  // namespace tc
