#include "model/flow/velocity_io.h"

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <cctype>

#include "model/flow/float_image_io.h"
#include "model/input_error.h"
#include "model/io/file_access.h"

namespace tc {

double mmPerSecondIn(VelocityUnit unit) {
  switch (unit) {
    case VelocityUnit::MetresPerSecond: return 1000.0;
    case VelocityUnit::CentimetresPerSecond: return 10.0;
    case VelocityUnit::MillimetresPerSecond: return 1.0;
  }
  return 1.0;
}

namespace {

// One file's phases: frames x (3 components per voxel along the image's axes), in file units.
struct PhaseStack {
  FieldGrid grid;
  std::vector<std::vector<float>> frames;
  double frameSpacing = 0;
};

PhaseStack readComponents(const std::string& path, int components, const LoadLimits& limits) {
  PhaseStack s;
  if (lowercaseExtension(path) == ".vtk") {
    if (components != 3) throw InputError(path + ": legacy VTK holds a vector field, not one component");
    Volume v = readVolume(path, limits);
    if (v.vectors.empty()) throw InputError(path + ": no VECTORS in the file (no velocity field)");
    s.grid = FieldGrid::of(v);
    s.frames.push_back(std::move(v.vectors));
    return s;
  }
  FloatImage img = readFloatImage(path, limits);
  if (img.components != components)
    throw InputError(path + ": " + std::to_string(img.components) + " component" + (img.components == 1 ? "" : "s") + " per voxel, expected " +
                     std::to_string(components));
  s.grid = img.grid;
  s.frameSpacing = img.frameSpacing;
  const std::size_t per = img.grid.voxelCount() * static_cast<std::size_t>(components);
  for (int f = 0; f < img.frames; ++f)
    s.frames.emplace_back(img.values.begin() + static_cast<std::ptrdiff_t>(per * static_cast<std::size_t>(f)),
                          img.values.begin() + static_cast<std::ptrdiff_t>(per * static_cast<std::size_t>(f + 1)));
  return s;
}

void requireGrid(const FieldGrid& g, const FieldGrid& first, const std::string& path, const std::string& firstPath) {
  if (!g.sameAs(first))
    throw InputError(path + ": grid " + g.describe() + " differs from " + firstPath + "'s (" + first.describe() + "): phases and components must share one grid");
}

// Appends the phases of `files` (each 1 or more frames) to `out`, every frame as one phase.
void readStack(const std::vector<std::string>& files, int components, const LoadLimits& limits, const ProgressFn& progress, double done,
               double share, PhaseStack& out, std::string& firstPath) {
  checkPhaseNumbering(files);
  for (std::size_t k = 0; k < files.size(); ++k) {
    PhaseStack s = readComponents(files[k], components, limits);
    if (firstPath.empty()) {
      out.grid = s.grid;
      firstPath = files[k];
    }
    requireGrid(s.grid, out.grid, files[k], firstPath);
    if (out.frameSpacing == 0) out.frameSpacing = s.frameSpacing;
    for (auto& f : s.frames) out.frames.push_back(std::move(f));
    if (progress) progress(done + share * static_cast<double>(k + 1) / static_cast<double>(files.size()));
  }
}

// Three scalar stacks interleaved into vectors.
std::vector<std::vector<float>> interleave(const PhaseStack& x, const PhaseStack& y, const PhaseStack& z) {
  std::vector<std::vector<float>> out(x.frames.size());
  for (std::size_t f = 0; f < out.size(); ++f) {
    out[f].resize(3 * x.frames[f].size());
    for (std::size_t i = 0; i < x.frames[f].size(); ++i) {
      out[f][3 * i] = x.frames[f][i];
      out[f][3 * i + 1] = y.frames[f][i];
      out[f][3 * i + 2] = z.frames[f][i];
    }
  }
  return out;
}

// mm/s along the world axes; non-finite components counted and zeroed.
void toWorldMmPerSecond(VelocityField& field, double scale) {
  const glm::dmat3 m = field.grid.direction * scale;
  for (auto& p : field.phases)
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
      glm::dvec3 v(p[i], p[i + 1], p[i + 2]);
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(v[a])) {
          v[a] = 0;
          ++field.nonFiniteCount;
        }
      v = m * v;
      p[i] = static_cast<float>(v.x);
      p[i + 1] = static_cast<float>(v.y);
      p[i + 2] = static_cast<float>(v.z);
    }
}

}  // namespace

namespace {

// "v_07.mha" -> {"v_", 7, ".mha"}: the digits just before the extension (from the name's first
// dot, so ".nii.gz" is one). False if there are none.
struct NumberedName {
  std::string stem, extension;
  long number = 0;
};
bool splitNumbered(const std::string& path, NumberedName& n) {
  const std::string name = std::filesystem::path(path).filename().string();
  const std::size_t dot = std::min(name.find('.'), name.size());
  std::size_t begin = dot;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(name[begin - 1]))) --begin;
  if (begin == dot || dot - begin > 9) return false;
  n.stem = name.substr(0, begin);
  n.extension = name.substr(dot);
  n.number = std::stol(name.substr(begin, dot - begin));
  return true;
}

}  // namespace

void checkPhaseNumbering(const std::vector<std::string>& files) {
  NumberedName first, next;
  for (std::size_t k = 0; k + 1 < files.size(); ++k) {
    if (!splitNumbered(files[k], first) || !splitNumbered(files[k + 1], next) || first.stem != next.stem || first.extension != next.extension) return;
    const long na = first.number, nb = next.number;
    if (nb != na + 1)
      throw InputError(files[k + 1] + ": phase " + std::to_string(nb) + " follows phase " + std::to_string(na) +
                       (nb > na + 1 ? ": phase " + std::to_string(na + 1) + " is missing" : ": phases out of order"));
  }
}

VelocityField readVelocityField(const VelocitySources& src, const LoadLimits& limits, const ProgressFn& progress) {
  const bool byComponent = !src.vx.empty() || !src.vy.empty() || !src.vz.empty();
  if (byComponent && !src.fields.empty()) throw InputError("--flow and --vx/--vy/--vz: give the field one way");
  if (!byComponent && src.fields.empty()) throw InputError("no velocity field given");
  VelocityField field;
  PhaseStack stack;
  std::string firstPath;
  if (!byComponent) {
    readStack(src.fields, 3, limits, progress, 0, 1, stack, firstPath);
    field.phases = std::move(stack.frames);
  } else {
    if (src.vx.size() != src.vy.size() || src.vx.size() != src.vz.size())
      throw InputError("--vx, --vy, --vz: " + std::to_string(src.vx.size()) + ", " + std::to_string(src.vy.size()) + " and " +
                       std::to_string(src.vz.size()) + " files, expected the same number of each");
    PhaseStack x, y, z;
    readStack(src.vx, 1, limits, progress, 0, 1 / 3.0, x, firstPath);
    y.grid = z.grid = x.grid;
    readStack(src.vy, 1, limits, progress, 1 / 3.0, 1 / 3.0, y, firstPath);
    readStack(src.vz, 1, limits, progress, 2 / 3.0, 1 / 3.0, z, firstPath);
    if (y.frames.size() != x.frames.size() || z.frames.size() != x.frames.size())
      throw InputError(src.vy.front() + ": " + std::to_string(y.frames.size()) + " phases in vy and " + std::to_string(z.frames.size()) +
                       " in vz, expected " + std::to_string(x.frames.size()) + " as in vx");
    stack.grid = x.grid;
    stack.frameSpacing = x.frameSpacing;
    field.phases = interleave(x, y, z);
  }
  field.grid = stack.grid;
  if (field.phases.size() > 1) {
    field.phaseMs = !std::isnan(src.phaseMs) ? src.phaseMs : stack.frameSpacing;
    if (!(field.phaseMs > 0) || !std::isfinite(field.phaseMs))
      throw InputError(firstPath + ": " + std::to_string(field.phases.size()) + " phases but no interval between them: give --phase-ms");
  }
  toWorldMmPerSecond(field, mmPerSecondIn(src.unit));
  return field;
}

}  // namespace tc
