// Write-then-read round trips, and the project's own MetaImage reader against ITK's.
#include <cstring>

#include <gtest/gtest.h>
#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageSeriesWriter.h>
#include <itkMetaImageIO.h>
#include <itkNumericSeriesFileNames.h>

#include "model/input_error.h"
#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "model/phantom.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::dataPath;

void expectSameVolume(const Volume& a, const Volume& b, const std::string& what) {
  ASSERT_EQ(a.dims, b.dims) << what;
  EXPECT_EQ(a.spacingMm, b.spacingMm) << what;
  EXPECT_EQ(a.originMm, b.originMm) << what;
  EXPECT_EQ(a.direction, b.direction) << what;
  for (std::size_t i = 0; i < a.voxelCount(); ++i)
    ASSERT_EQ(a.stored()[i], b.stored()[i]) << what << ": voxel " << i << " of " << a.describe() << " vs " << b.describe();
  EXPECT_NEAR(a.valueOffset, b.valueOffset, 1e-6 * std::max(1.0, std::abs(a.valueOffset))) << what;
  EXPECT_NEAR(a.valueScale, b.valueScale, 1e-6 * a.valueScale) << what;
}

void expectSameTree(const VesselTree& a, const VesselTree& b) {
  ASSERT_EQ(a.vesselCount(), b.vesselCount());
  ASSERT_EQ(a.pointCount(), b.pointCount());
  for (std::size_t i = 0; i < a.vesselCount(); ++i) {
    EXPECT_EQ(a.vessels()[i].id, b.vessels()[i].id);
    EXPECT_EQ(a.vessels()[i].parentId, b.vessels()[i].parentId);
    EXPECT_EQ(a.vessels()[i].parentPoint, b.vessels()[i].parentPoint);
  }
  for (std::size_t i = 0; i < a.pointCount(); ++i) {
    ASSERT_EQ(a.points()[i].positionMm, b.points()[i].positionMm) << "point " << i << " must be bit-exact";
    ASSERT_EQ(a.points()[i].radiusMm, b.points()[i].radiusMm) << "point " << i;
  }
}

TEST(RoundTrip, TreBitExact) {
  const auto dir = test::scratchDir("tre");
  for (const char* f : {"vmtk-aorta-cta/aorta-centerline.vtp", "brava-cerebral-arteries-swc/BG0003_ColorCoded.CNG.swc",
                        "coronary-centrelines-vtk/721A_Centreline.vtk"}) {
    const VesselTree t = readTree(dataPath(f));
    const std::string out = (dir / "t.tre").string();
    writeTree(out, t);
    expectSameTree(t, readTree(out));
  }
  std::filesystem::remove_all(dir);
}

TEST(RoundTrip, MhaBitExactForFloatAndIntegerSources) {
  const auto dir = test::scratchDir("mha");
  const Volume aorta = readVolume(dataPath("vmtk-aorta-cta/aorta.mha"));
  const Volume phantom = makePhantom().volume;
  for (const Volume* v : {&aorta, &phantom})
    for (const char* name : {"v.mha", "v.mhd", "raw.mha"}) {
      const std::string out = (dir / name).string();
      writeVolume(out, *v, std::string(name) != "raw.mha");
      expectSameVolume(*v, readVolume(out), name);
    }
  std::filesystem::remove_all(dir);
}

TEST(RoundTrip, NiftiAndNrrdThroughItk) {
  const auto dir = test::scratchDir("nii");
  Volume v = makePhantom().volume;
  v.direction = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  v.spacingMm = {0.4, 0.4, 3.0};
  for (const char* name : {"v.nii", "v.nii.gz", "v.nrrd"}) {
    const std::string out = (dir / name).string();
    writeVolume(out, v);
    const Volume back = readVolume(out);
    ASSERT_EQ(back.dims, v.dims) << name;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(back.spacingMm[a], v.spacingMm[a], 1e-5) << name;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(back.direction[c][r], v.direction[c][r], 1e-6) << name;
    for (std::size_t i = 0; i < v.voxelCount(); i += 997) ASSERT_EQ(back.toValue(back.stored()[i]), v.toValue(v.stored()[i])) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(RoundTrip, OwnMetaImageReaderAgreesWithItkOnTheAorta) {
  using Image = itk::Image<float, 3>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(itk::MetaImageIO::New());
  reader->SetFileName(dataPath("vmtk-aorta-cta/aorta.mha"));
  reader->Update();
  const Image* img = reader->GetOutput();
  const Volume v = readVolume(dataPath("vmtk-aorta-cta/aorta.mha"));
  for (unsigned a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(v.spacingMm[static_cast<int>(a)], img->GetSpacing()[a]);
    EXPECT_DOUBLE_EQ(v.originMm[static_cast<int>(a)], img->GetOrigin()[a]);
    for (unsigned r = 0; r < 3; ++r) EXPECT_DOUBLE_EQ(v.direction[static_cast<int>(a)][static_cast<int>(r)], img->GetDirection()[r][a]);
  }
  const float* ref = img->GetBufferPointer();
  double worst = 0;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) worst = std::max(worst, std::abs(v.toValue(v.stored()[i]) - ref[i]));
  EXPECT_NEAR(worst, v.quantizationErrorMax, 1e-9) << "same voxels up to the reported quantization";
}

TEST(RoundTrip, ObliqueTransformMatrixMeansWhatItkMeans) {
  const auto dir = test::scratchDir("oblique");
  using Image = itk::Image<std::int16_t, 3>;
  auto img = Image::New();
  Image::SizeType size{{4, 5, 6}};
  img->SetRegions(Image::RegionType(size));
  img->Allocate();
  img->FillBuffer(7);
  Image::DirectionType d;
  const double c = std::cos(0.3), s = std::sin(0.3);
  d[0][0] = c; d[0][1] = -s; d[0][2] = 0;
  d[1][0] = s; d[1][1] = c;  d[1][2] = 0;
  d[2][0] = 0; d[2][1] = 0;  d[2][2] = -1;
  img->SetDirection(d);
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetInput(img);
  writer->SetImageIO(itk::MetaImageIO::New());
  writer->SetFileName((dir / "oblique.mha").string());
  writer->Update();
  const Volume v = readVolume((dir / "oblique.mha").string());
  for (int axis = 0; axis < 3; ++axis)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(v.direction[axis][r], d[static_cast<unsigned>(r)][static_cast<unsigned>(axis)], 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(RoundTrip, DicomSeriesFolder) {
  const auto dir = test::scratchDir("dicom");
  using Image = itk::Image<std::int16_t, 3>;
  using Slice = itk::Image<std::int16_t, 2>;
  auto img = Image::New();
  Image::SizeType size{{16, 12, 5}};
  img->SetRegions(Image::RegionType(size));
  img->Allocate();
  std::int16_t* buf = img->GetBufferPointer();
  for (std::size_t i = 0; i < 16 * 12 * 5; ++i) buf[i] = static_cast<std::int16_t>(static_cast<int>(i % 977) - 300);
  Image::SpacingType sp;
  sp[0] = 0.5; sp[1] = 0.5; sp[2] = 2.0;
  img->SetSpacing(sp);
  auto names = itk::NumericSeriesFileNames::New();
  names->SetStartIndex(1);
  names->SetEndIndex(5);
  names->SetSeriesFormat((dir / "slice%03d.dcm").string());
  auto writer = itk::ImageSeriesWriter<Image, Slice>::New();
  auto io = itk::GDCMImageIO::New();
  writer->SetInput(img);
  writer->SetImageIO(io);
  writer->SetFileNames(names->GetFileNames());
  writer->Update();
  const Volume v = readVolume(dir.string());
  ASSERT_EQ(v.dims, (std::array<std::int64_t, 3>{16, 12, 5}));
  // The folder's series as the file browser lists them, and that one read by its UID.
  const std::vector<DicomSeries> series = listDicomSeries(dir.string());
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].columns, 16);
  EXPECT_EQ(series[0].rows, 12);
  EXPECT_EQ(series[0].slices, 5);
  EXPECT_EQ(readDicomSeries(dir.string(), series[0].uid, {}).dims, v.dims);
  EXPECT_THROW(readDicomSeries(dir.string(), "1.2.3.nosuch", {}), InputError);
  EXPECT_TRUE(listDicomSeries(dir.parent_path().string() + "/no-such-folder").empty());
  EXPECT_NEAR(v.spacingMm.x, 0.5, 1e-6);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) ASSERT_EQ(v.toValue(v.stored()[i]), buf[i]) << "voxel " << i;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tc
