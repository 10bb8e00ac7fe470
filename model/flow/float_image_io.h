#pragma once
// Float images of one or three components, 3D or 4D (the 4th axis: phases), read and written
// through ITK (MetaImage, NIfTI, NRRD): the velocity fields and magnitude series of 4D flow.
// ITK stays inside float_image_io.cpp.
#include <string>
#include <vector>

#include "model/flow/velocity_field.h"
#include "model/load_limits.h"

namespace tc {

struct FloatImage {
  FieldGrid grid;
  int components = 1;
  int frames = 1;            // the 4th axis
  double frameSpacing = 0;   // the 4th axis' spacing as the header gives it (0: none)
  std::vector<float> values; // x fastest, components interleaved, frames outermost
};

// Throws InputError naming the file (unreadable, not 1 or 3 components, over the limits).
FloatImage readFloatImage(const std::string& path, const LoadLimits& limits = {});
// .mha/.mhd (compressed), .nii/.nii.gz, .nrrd; frames > 1 writes a 4D image.
void writeFloatImage(const std::string& path, const FloatImage& image);

}  // namespace tc
