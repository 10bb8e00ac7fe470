#pragma once
// Small, strict text-field helpers shared by the text readers (.tre, .swc, .mha header, .vtk).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "../input_error.h"

namespace tc {

inline std::string_view trim(std::string_view s) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; };
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n' || s[i] == ',')) ++i;
    const std::size_t start = i;
    while (i < s.size() && !(s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n' || s[i] == ',')) ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

// Parses the whole word as a number ("nan" and "inf" are accepted, so that validation can name
// them); throws InputError "<context>: 'word' is not a number".
inline double parseDouble(std::string_view word, const std::string& context) {
  double v = 0.0;
  const char* begin = word.data();
  const char* end = word.data() + word.size();
  if (!word.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec == std::errc::result_out_of_range) return v;  // denormal or huge: keep what from_chars made
  if (ec != std::errc() || ptr != end || begin == end)
    throw InputError(context + ": '" + std::string(word.substr(0, 40)) + "' is not a number");
  return v;
}

inline std::int64_t parseInteger(std::string_view word, const std::string& context) {
  std::int64_t v = 0;
  const char* begin = word.data();
  const char* end = word.data() + word.size();
  if (!word.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || begin == end) {
    // Some writers print integer fields as "3.0".
    const double d = parseDouble(word, context);
    // Range first: converting a double outside int64 (or NaN) is undefined behaviour.
    if (!(d >= -9.2e18 && d <= 9.2e18) || d != std::trunc(d))
      throw InputError(context + ": '" + std::string(word.substr(0, 40)) + "' is not an integer");
    return static_cast<std::int64_t>(d);
  }
  return v;
}

inline std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace tc
