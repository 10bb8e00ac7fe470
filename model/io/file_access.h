#pragma once
// Opening, sizing and atomically replacing files, with one-line errors that name the file.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "../load_limits.h"

namespace tc {

// Size of a regular, non-empty file; throws InputError for a missing file, a directory,
// an empty file or one that cannot be opened.
std::uint64_t regularFileSize(const std::string& path);

// The whole file as bytes (checked against the memory cap).
std::string readWholeFile(const std::string& path, const LoadLimits& limits);

// Writes through `write` into a temporary file beside `path`, then renames it over `path`,
// so an existing file is never truncated by a failed write. Throws InputError on failure.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

std::string lowercaseExtension(const std::string& path);  // ".mha", ".nii.gz", ...

}  // namespace tc
