#pragma once
// Screenshot names that never overwrite: the next number whose files are all still free in the
// folder, whatever an earlier session left there.
#include <string>

namespace tc {

// "<dir>/<prefix><n>" for the least n > `after` such that no "<base>.png", "<base>-depth.exr" or
// "<base>-ids.tif" exists; `after` becomes n.
std::string nextFreeShotBase(const std::string& dir, const std::string& prefix, int& after);

}  // namespace tc
