#include "model/flow/tmip.h"

#include <algorithm>
#include <cmath>

#include "model/flow/float_image_io.h"
#include "model/flow/velocity_io.h"
#include "model/input_error.h"

namespace tc {

Volume volumeOnFieldGrid(const FieldGrid& grid, const std::vector<float>& values) {
  Volume g;
  g.dims = grid.dims;
  g.spacingMm = grid.spacingMm;
  g.originMm = grid.originMm;
  g.direction = grid.direction;
  return volumeOnGrid(g, values);
}

Volume temporalMaximum(const FieldGrid& grid, const std::vector<std::vector<float>>& phases) {
  std::vector<float> m(grid.voxelCount(), 0.0f);
  for (const auto& p : phases)
    for (std::size_t i = 0; i < m.size() && i < p.size(); ++i) m[i] = std::max(m[i], p[i]);
  return volumeOnFieldGrid(grid, m);
}

Volume speedTmip(const VelocityField& field) {
  std::vector<float> m(field.grid.voxelCount(), 0.0f);
  for (std::size_t p = 0; p < field.phases.size(); ++p) {
    const std::vector<float> s = speedOf(field, p);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = std::max(m[i], s[i]);
  }
  return volumeOnFieldGrid(field.grid, m);
}

Volume magnitudeTmip(const std::vector<std::string>& files, const FieldGrid* mustMatch, const LoadLimits& limits) {
  if (files.empty()) throw InputError("no magnitude images given");
  checkPhaseNumbering(files);
  std::vector<float> m;
  FieldGrid grid;
  for (const std::string& f : files) {
    const FloatImage img = readFloatImage(f, limits);
    if (img.components != 1) throw InputError(f + ": " + std::to_string(img.components) + " components per voxel, expected 1 (a magnitude image)");
    if (m.empty()) {
      grid = img.grid;
      m.assign(grid.voxelCount(), -INFINITY);
      if (mustMatch && !grid.sameAs(*mustMatch))
        throw InputError(f + ": grid " + grid.describe() + " differs from the velocity field's (" + mustMatch->describe() + ")");
    } else if (!img.grid.sameAs(grid)) {
      throw InputError(f + ": grid " + img.grid.describe() + " differs from " + files.front() + "'s (" + grid.describe() + ")");
    }
    for (std::size_t k = 0; k < img.values.size(); ++k) {
      const float v = img.values[k];
      if (std::isfinite(v)) m[k % m.size()] = std::max(m[k % m.size()], v);
    }
  }
  for (float& v : m)
    if (!std::isfinite(v)) v = 0;
  return volumeOnFieldGrid(grid, m);
}

}  // namespace tc
