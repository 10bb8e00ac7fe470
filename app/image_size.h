#pragma once
// Image sizes on the command line: WxH, each side 1..kMaxImageSide pixels, the same range for
// every subcommand (render, reformat, the window, bench).
#include <string>

#include <CLI/CLI.hpp>

namespace tc {

constexpr int kMaxImageSide = 16384;

struct ImageSize {
  int width = 0, height = 0;
};

// Throws InputError naming `option` for anything but two whole numbers in range around an 'x'.
ImageSize parseImageSize(const std::string& text, const std::string& option);

// The same, or one side alone for a square (bench's --sizes: 500,1920x1080).
ImageSize parseImageSizeOrSide(const std::string& text, const std::string& option);

// The check for a WxH option: a malformed size is a usage error (exit 1), caught while parsing.
CLI::Validator imageSizeCheck();
// The same for a comma-separated list of sizes or sides (bench's --sizes).
CLI::Validator imageSizeListCheck();

}  // namespace tc
