#pragma once
// The benchmark's plots, drawn by gnuplot (Debian's gnuplot-nox) into PNG files: time against
// error per scene and mode, time against image size, against point count and voxel count.
#include <string>

#include <nlohmann/json.hpp>

namespace tc {

// `results` and `scaling` as written to the JSON; returns the files written (or throws
// InputError when gnuplot is missing or fails).
std::vector<std::string> writePlots(const nlohmann::ordered_json& results, const nlohmann::ordered_json& scaling, const std::string& dir);

}  // namespace tc
