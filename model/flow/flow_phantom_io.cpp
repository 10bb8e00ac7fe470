// The flow phantom written in every input form the velocity readers take.
#include <cstring>
#include <filesystem>
#include <fstream>

#include "model/flow/flow_phantom.h"
#include "model/flow/float_image_io.h"
#include "model/input_error.h"
#include "model/io/file_access.h"

namespace tc {

namespace {

FloatImage imageOf(const FieldGrid& g, int components, std::vector<float> values, int frames = 1, double frameMs = 0) {
  FloatImage img;
  img.grid = g;
  img.components = components;
  img.frames = frames;
  img.frameSpacing = frameMs;
  img.values = std::move(values);
  return img;
}

std::vector<float> inMetresPerSecond(const std::vector<float>& mmPerS) {
  std::vector<float> v(mmPerS.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = mmPerS[i] / 1000.0f;
  return v;
}

void putBigEndian(std::ostream& o, const std::vector<float>& values) {
  std::vector<char> bytes(4 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    char b[4];
    std::memcpy(b, &values[i], 4);
    for (int k = 0; k < 4; ++k) bytes[4 * i + static_cast<std::size_t>(k)] = b[3 - k];
  }
  o.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Legacy VTK STRUCTURED_POINTS, big-endian: the magnitude as scalars, the velocity as vectors.
void writeLegacyVtk(const std::string& path, const FieldGrid& g, const std::vector<float>& magnitude, const std::vector<float>& velocity) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "# vtk DataFile Version 3.0\ntubecast flow phantom, phase 0, velocity in m/s\nBINARY\nDATASET STRUCTURED_POINTS\n"
      << "DIMENSIONS " << g.dims[0] << ' ' << g.dims[1] << ' ' << g.dims[2] << "\nSPACING " << g.spacingMm.x << ' ' << g.spacingMm.y << ' '
      << g.spacingMm.z << "\nORIGIN " << g.originMm.x << ' ' << g.originMm.y << ' ' << g.originMm.z << "\nPOINT_DATA " << g.voxelCount()
      << "\nSCALARS magnitude float\nLOOKUP_TABLE default\n";
    putBigEndian(o, magnitude);
    o << "\nVECTORS velocity float\n";
    putBigEndian(o, velocity);
    o << "\n";
  });
}

}  // namespace

void writeFlowPhantom(const std::string& dir, const FlowPhantom& ph) {
  std::filesystem::create_directories(dir);
  const FieldGrid& g = ph.field.grid;
  const std::size_t phases = ph.field.phases.size(), n = g.voxelCount();
  std::vector<float> all, x, y, z;
  for (std::size_t k = 0; k < phases; ++k) {
    char name[48];
    const std::vector<float> v = inMetresPerSecond(ph.field.phases[k]);
    std::snprintf(name, sizeof name, "velocity_%02zu.mha", k);
    writeFloatImage((std::filesystem::path(dir) / name).string(), imageOf(g, 3, v));
    std::snprintf(name, sizeof name, "magnitude_%02zu.mha", k);
    writeFloatImage((std::filesystem::path(dir) / name).string(), imageOf(g, 1, ph.magnitude[k]));
    all.insert(all.end(), v.begin(), v.end());
    for (std::size_t i = 0; i < n; ++i) x.push_back(v[3 * i]), y.push_back(v[3 * i + 1]), z.push_back(v[3 * i + 2]);
  }
  const int frames = static_cast<int>(phases);
  writeFloatImage((std::filesystem::path(dir) / "velocity.nii.gz").string(), imageOf(g, 3, std::move(all), frames, ph.field.phaseMs));
  writeFloatImage((std::filesystem::path(dir) / "vx.nrrd").string(), imageOf(g, 1, std::move(x), frames, ph.field.phaseMs));
  writeFloatImage((std::filesystem::path(dir) / "vy.nrrd").string(), imageOf(g, 1, std::move(y), frames, ph.field.phaseMs));
  writeFloatImage((std::filesystem::path(dir) / "vz.nrrd").string(), imageOf(g, 1, std::move(z), frames, ph.field.phaseMs));
  writeFloatImage((std::filesystem::path(dir) / "mask.mha").string(), imageOf(g, 1, std::vector<float>(ph.lumen.begin(), ph.lumen.end())));
  writeLegacyVtk((std::filesystem::path(dir) / "velocity.vtk").string(), g, ph.magnitude[0], inMetresPerSecond(ph.field.phases[0]));
}

}  // namespace tc
