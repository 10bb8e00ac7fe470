#include "image_size.h"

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

void checkImageSide(double side, const std::string& option) {
  if (!(side >= 1 && side <= kMaxImageSide) || side != static_cast<int>(side))
    throw InputError(option + ": " + std::to_string(side) + " is not a whole number in 1.." + std::to_string(kMaxImageSide));
}

}  // namespace tc
