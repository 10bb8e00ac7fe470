#pragma once
// Writes an image through OpenImageIO; the format follows the file's extension. Throws
// InputError naming the path if the format or the write fails; an existing file is replaced only
// once the new one is complete (never truncated by a failed write).
#include <string>

#include <OpenImageIO/typedesc.h>

namespace tc {

void writeImage(const std::string& path, int width, int height, int channels, OIIO::TypeDesc type, const void* pixels);

}  // namespace tc
