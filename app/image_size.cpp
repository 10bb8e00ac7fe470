#include "image_size.h"

#include <sstream>

#include <cctype>

#include "model/input_error.h"

namespace tc {

namespace {

std::string rangeText(const std::string& option, const std::string& text) {
  return option + ": '" + text + "', expected WxH with 1.." + std::to_string(kMaxImageSide) + " each";
}

bool wholeInRange(const std::string& digits, int& out) {
  if (digits.empty() || digits.size() > 5) return false;
  for (char c : digits)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stoi(digits);
  return out >= 1 && out <= kMaxImageSide;
}

}  // namespace

ImageSize parseImageSize(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  ImageSize s;
  if (x == std::string::npos || !wholeInRange(text.substr(0, x), s.width) || !wholeInRange(text.substr(x + 1), s.height))
    throw InputError(rangeText(option, text));
  return s;
}

ImageSize parseImageSizeOrSide(const std::string& text, const std::string& option) {
  if (text.find('x') != std::string::npos) return parseImageSize(text, option);
  ImageSize s;
  if (!wholeInRange(text, s.width)) throw InputError(option + ": '" + text + "', expected N or WxH with 1.." + std::to_string(kMaxImageSide) + " each");
  s.height = s.width;
  return s;
}

CLI::Validator imageSizeListCheck() {
  return CLI::Validator(
      [](std::string& text) {
        std::stringstream in(text);
        for (std::string item; std::getline(in, item, ',');) {
          try {
            parseImageSizeOrSide(item, "");
          } catch (const std::exception&) {
            return "'" + item + "', expected N or WxH with 1.." + std::to_string(kMaxImageSide) + " each";
          }
        }
        return std::string();
      },
      "N|WxH,...");
}

CLI::Validator imageSizeCheck() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          parseImageSize(text, "");
          return std::string();
        } catch (const std::exception&) {
          return "'" + text + "', expected WxH with 1.." + std::to_string(kMaxImageSide) + " each";
        }
      },
      "WxH");
}

}  // namespace tc
