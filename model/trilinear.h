#pragma once
// The one trilinear kernel: the eight stored values of a cell blended by the fractions along x,
// then y, then z, in float and in this operation order (a + f (b - a)). Every sampler calls it
// (the renderer's clamped and fast paths, Volume::sampleStored); the eight-wide AVX2 kernel
// (renderer/cast/mip_run_x8.cpp) repeats it operation for operation, so all give the same bits.
#include <cstdint>

namespace tc {

// `c` points at the cell's corner voxel; dx, dy, dz are the offsets (in voxels of the flat
// buffer, x fastest) to its +x, +y and +z neighbours, 0 on a face where the cell is flat.
inline float trilinearCell(const std::uint16_t* c, std::int64_t dx, std::int64_t dy, std::int64_t dz, float fx, float fy,
                           float fz) {
  const float c000 = c[0], c100 = c[dx], c010 = c[dy], c110 = c[dy + dx];
  const float c001 = c[dz], c101 = c[dz + dx], c011 = c[dz + dy], c111 = c[dz + dy + dx];
  const float c00 = c000 + fx * (c100 - c000), c10 = c010 + fx * (c110 - c010);
  const float c01 = c001 + fx * (c101 - c001), c11 = c011 + fx * (c111 - c011);
  const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

}  // namespace tc
