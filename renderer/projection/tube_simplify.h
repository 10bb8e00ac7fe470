#pragma once
// Fewer cones for the projection: consecutive cones of a densely sampled vessel overlap many
// times (about 2r / spacing), and each overlap costs an exact ray test per pixel. Points are
// dropped (Douglas-Peucker on position and radius) while every dropped sphere stays within
// `tolerance` x its radius of the simplified tube: the sphere interpolated at the same
// arc-length fraction is at most that far in centre distance plus radius difference, which
// bounds how far the tube's surface moves. Tolerance 0 keeps every point.
#include <cstddef>
#include <span>
#include <vector>

#include "model/vessel_tree.h"

namespace tc {

// Indices of the points to keep (always the first and the last), ascending. `radii` are the
// radii the solid uses (after margins).
std::vector<std::size_t> simplifiedPoints(std::span<const TubePoint> points, std::span<const double> radii, double tolerance);

}  // namespace tc
