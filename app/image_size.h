#pragma once
// Image sizes on the command line: WxH, each side 1..kMaxImageSide pixels, the same range for
// every subcommand (render, reformat, the window, bench).
#include <string>

namespace tc {

constexpr int kMaxImageSide = 16384;

struct ImageSize {
  int width = 0, height = 0;
};

// Throws InputError naming `option` for anything but two whole numbers in range around an 'x'.
ImageSize parseImageSize(const std::string& text, const std::string& option);

// The same, or one side alone for a square (bench's --sizes: 500,1920x1080).
ImageSize parseImageSizeOrSide(const std::string& text, const std::string& option);

}  // namespace tc
