#pragma once
// The one error type thrown at input boundaries (files, command lines, JSON).
// Its message is a single line that names the file and the field or byte offset,
// e.g. "vessels.tre: tube 3: point 12: radius -0.3, expected > 0".
#include <stdexcept>
#include <string>

namespace tc {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Prefixes a context ("file.tre", "tube 3") to an error raised deeper down.
inline InputError withContext(const std::string& context, const std::exception& inner) {
  return InputError(context + ": " + inner.what());
}

}  // namespace tc
