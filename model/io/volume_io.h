#pragma once
// Reading and writing volumes. Formats by extension:
//   .mha / .mhd       MetaImage (the project's own streaming reader: raw or zlib, any
//                     TransformMatrix; bounded by the file's size before any allocation)
//   .nii / .nii.gz    NIfTI, through ITK
//   .nrrd / .nhdr     NRRD, through ITK
//   a directory       a DICOM series, through ITK (GDCM)
//   .vtk              legacy VTK STRUCTURED_POINTS (scalars, and vectors if present)
#include <functional>
#include <string>
#include <vector>

#include "../load_limits.h"
#include "../volume.h"

namespace tc {

// Called with the fraction done (0..1) while a large file loads.
using ProgressFn = std::function<void(double)>;

Volume readVolume(const std::string& path, const LoadLimits& limits = {}, const ProgressFn& progress = {});

// Writes .mha/.mhd (own writer; zlib-compressed when `compress`), .nii/.nii.gz/.nrrd (ITK).
// The element type is the narrowest integer type that holds the values exactly when the value
// map is integral, float32 otherwise.
void writeVolume(const std::string& path, const Volume& volume, bool compress = true);

Volume readMetaImage(const std::string& path, const LoadLimits& limits, const ProgressFn& progress);
void writeMetaImage(const std::string& path, const Volume& volume, bool compress);
Volume readVolumeWithItk(const std::string& path, const LoadLimits& limits);

// The DICOM series of a folder, as a user picks one (the window's file browser).
struct DicomSeries {
  std::string uid, description, modality;
  int columns = 0, rows = 0, slices = 0;
};
// Empty if the folder holds none. Reads each series' first header only.
std::vector<DicomSeries> listDicomSeries(const std::string& dir);
// A folder's series `uid` (empty: the one with the most slices). Throws InputError.
Volume readDicomSeries(const std::string& dir, const std::string& uid, const LoadLimits& limits);
void writeVolumeWithItk(const std::string& path, const Volume& volume);

// The element type writers use for a volume, and the value to write for each stored value.
ElementType exactElementType(const Volume& volume);

}  // namespace tc
