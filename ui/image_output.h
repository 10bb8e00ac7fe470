#pragma once
// Writes an image through OpenImageIO; the format follows the file's extension. Throws
// InputError naming the path if the format or the write fails; an existing file is replaced only
// once the new one is complete (never truncated by a failed write).
//
// OpenImageIO and the ~270 libraries it pulls in cost about 130 MB of resident memory at start-up
// (measured: an empty program linked with it peaks at 131 MB), more than a whole scene. So it
// lives in a module (image_io_module.cpp) loaded on the first write, and a render, bench or view
// that writes nothing never maps it.
#include <string>

namespace tc {

enum class PixelType { UInt8, Float, Int32 };

void writeImage(const std::string& path, int width, int height, int channels, PixelType type, const void* pixels);

}  // namespace tc
