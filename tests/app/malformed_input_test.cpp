// A corpus of malformed inputs, each made here: `tubecast info FILE` must print one line naming
// the file and the field (or byte offset) and exit with status 2; never crash, hang or allocate
// what the file cannot justify.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/io/encoded_data.h"
#include "run_tubecast.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::RunResult;
using test::runTubecast;

struct Case {
  std::string name;      // file name, its extension picks the reader
  std::string content;
  std::string expected;  // a fragment of the message
};

std::string mhaHeader(const std::string& dims, const std::string& type, const std::string& extra = "") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n" + extra + "DimSize = " + dims +
         "\nElementType = " + type + "\nElementDataFile = LOCAL\n";
}

std::string zlibOf(const std::string& s) { return deflate(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()); }

std::string treTube(const std::string& fields, const std::string& points) {
  return "ObjectType = Scene\nNDims = 3\nNObjects = 1\nObjectType = Tube\nNDims = 3\n" + fields + "PointDim = x y z r\n" + points;
}

std::string vtp(const std::string& attrs, const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" " + attrs +
         ">\n<PolyData>\n<Piece NumberOfPoints=\"2\" NumberOfLines=\"1\">\n" + body + "</Piece>\n</PolyData>\n</VTKFile>\n";
}

const std::string kVtpPoints = "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0</DataArray></Points>\n";
const std::string kVtpLines = "<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1</DataArray>"
                              "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines>\n";
std::string vtpRadius(const std::string& values) {
  return "<PointData><DataArray type=\"Float64\" Name=\"MaximumInscribedSphereRadius\" format=\"ascii\">" + values + "</DataArray></PointData>\n";
}

std::vector<Case> corpus() {
  std::vector<Case> c;
  // MetaImage
  c.push_back({"truncated.mha", mhaHeader("4 4 4", "MET_FLOAT") + std::string(100, '\0'), "truncated data"});
  c.push_back({"huge-dims.mha", mhaHeader("100000 100000 100000", "MET_FLOAT") + std::string(64, '\0'), "claims"});
  c.push_back({"overflow-dims.mha", mhaHeader("4294967296 4294967296 4294967296", "MET_DOUBLE") + "x", "DimSize"});
  c.push_back({"zero-dim.mha", mhaHeader("4 0 4", "MET_UCHAR") + "x", "DimSize"});
  c.push_back({"bad-dim.mha", mhaHeader("4 four 4", "MET_UCHAR") + "x", "DimSize"});
  c.push_back({"short-dims.mha", mhaHeader("4 4", "MET_UCHAR") + "x", "DimSize: 2 values, expected 3"});
  c.push_back({"unknown-type.mha", mhaHeader("2 2 2", "MET_QUATERNION") + std::string(64, '\0'), "ElementType"});
  c.push_back({"no-type.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementDataFile = LOCAL\n" + std::string(8, '\0'), "missing field ElementType"});
  c.push_back({"no-datafile.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n", "ElementDataFile"});
  c.push_back({"bad-zlib.mha", mhaHeader("8 8 8", "MET_USHORT", "CompressedData = True\n") + std::string(200, 'z'), "zlib"});
  c.push_back({"zlib-short.mha", mhaHeader("8 8 8", "MET_USHORT", "CompressedData = True\n") + zlibOf(std::string(100, 'a')), "zlib data decode to 100 bytes, expected 1024"});
  c.push_back({"zlib-bomb-claim.mha", mhaHeader("1024 1024 1024", "MET_UCHAR", "CompressedData = True\n") + zlibOf(std::string(1000, 'a')), "cannot come from"});
  c.push_back({"compressed-size-past-end.mha", mhaHeader("8 8 8", "MET_USHORT", "CompressedData = True\nCompressedDataSize = 99999\n") + zlibOf(std::string(1024, 'a')), "CompressedDataSize"});
  c.push_back({"singular.mha", mhaHeader("2 2 2", "MET_UCHAR", "TransformMatrix = 0 0 0 0 0 0 0 0 0\n") + std::string(8, '\0'), "TransformMatrix"});
  c.push_back({"neg-spacing.mha", mhaHeader("2 2 2", "MET_UCHAR", "ElementSpacing = 1 -1 1\n") + std::string(8, '\0'), "ElementSpacing"});
  c.push_back({"garbage.mha", "\x89PNG\r\n\x1a\n not a header", "expected 'Key = Value'"});
  c.push_back({"missing-raw.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = nowhere.raw\n", "nowhere.raw: no such file"});
  c.push_back({"empty.mha", "", "empty file"});
  // .tre
  c.push_back({"nan-radius.tre", treTube("ID = 1\nNPoints = 2\n", "Points =\n0 0 0 1\n1 0 0 nan\n"), "point 1: radius"});
  c.push_back({"neg-radius.tre", treTube("ID = 1\nNPoints = 2\n", "Points =\n0 0 0 1\n1 0 0 -0.3\n"), "radius -0.3"});
  c.push_back({"truncated.tre", treTube("ID = 1\nNPoints = 5\n", "Points =\n0 0 0 1\n1 0 0 1\n"), "truncated: point 2"});
  c.push_back({"huge-npoints.tre", treTube("ID = 1\nNPoints = 900000000000\n", "Points =\n0 0 0 1\n"), "NPoints"});
  c.push_back({"cyclic.tre",
               "ObjectType = Tube\nID = 1\nParentID = 2\nPointDim = x y z r\nNPoints = 1\nPoints =\n0 0 0 1\n"
               "ObjectType = Tube\nID = 2\nParentID = 1\nPointDim = x y z r\nNPoints = 1\nPoints =\n1 0 0 1\n",
               "cycle"});
  c.push_back({"self-parent.tre", treTube("ID = 3\nParentID = 3\nNPoints = 1\n", "Points =\n0 0 0 1\n"), "own parent"});
  c.push_back({"duplicate-id.tre",
               "ObjectType = Tube\nID = 1\nPointDim = x y z r\nNPoints = 1\nPoints =\n0 0 0 1\n"
               "ObjectType = Tube\nID = 1\nPointDim = x y z r\nNPoints = 1\nPoints =\n1 0 0 1\n",
               "vessel 1: duplicate id"});
  c.push_back({"word-in-points.tre", treTube("ID = 1\nNPoints = 1\n", "Points =\n0 zero 0 1\n"), "'zero' is not a number"});
  c.push_back({"no-tubes.tre", "ObjectType = Scene\nNDims = 3\n", "no Tube objects"});
  // .swc
  c.push_back({"short-row.swc", "1 1 0 0 0 1 -1\n2 1 1 0\n", "line 2: 4 columns"});
  c.push_back({"nan-radius.swc", "1 1 0 0 0 1 -1\n2 1 1 0 0 NaN 1\n", "line 2: radius NaN"});
  c.push_back({"zero-radius.swc", "1 1 0 0 0 0 -1\n", "line 1: radius 0"});
  c.push_back({"cycle.swc", "1 1 0 0 0 1 2\n2 1 1 0 0 1 1\n", "cycle"});
  c.push_back({"dup-id.swc", "1 1 0 0 0 1 -1\n1 1 1 0 0 1 1\n", "id 1 appears twice"});
  c.push_back({"comments-only.swc", "# nothing here\n", "no points"});
  // .vtp
  c.push_back({"not-xml.vtp", "<VTKFile type=\"PolyData\"><PolyData><Piece", "XML"});
  c.push_back({"bad-base64.vtp",
               vtp("header_type=\"UInt32\"", "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">AAAA$$$$</DataArray></Points>\n" + kVtpLines + vtpRadius("1 1")),
               "bad base64 character '$' at offset 4"});
  c.push_back({"bad-zlib.vtp",
               vtp("header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\"",
                   "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">AQAAABgAAAAYAAAAEAAAAA==AAAAAAAAAAAAAAAAAAAAAA==</DataArray></Points>\n" + kVtpLines + vtpRadius("1 1")),
               "zlib"});
  c.push_back({"no-radius.vtp", vtp("", kVtpPoints + kVtpLines), "no radius point array"});
  c.push_back({"nan-radius.vtp", vtp("", kVtpPoints + kVtpLines + vtpRadius("1 nan")), "point 1: radius"});
  c.push_back({"bad-connectivity.vtp",
               vtp("", kVtpPoints + vtpRadius("1 1") +
                           "<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 7</DataArray>"
                           "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines>\n"),
               "connectivity: entry 1 is point 7"});
  c.push_back({"appended-offset.vtp",
               vtp("", "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"9999\"/></Points>\n" + kVtpLines + vtpRadius("1 1")) +
                   "<AppendedData encoding=\"raw\">_abcd</AppendedData>",
               "offset 9999 is outside the appended data"});
  // legacy .vtk
  c.push_back({"truncated-binary.vtk",
               "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 10 10 10\nSPACING 1 1 1\nORIGIN 0 0 0\n"
               "POINT_DATA 1000\nSCALARS s float\nLOOKUP_TABLE default\n" + std::string(40, '\0'),
               "truncated"});
  c.push_back({"bad-dataset.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n", "UNSTRUCTURED_GRID is not supported"});
  c.push_back({"not-vtk.vtk", "hello\n", "line 1"});
  c.push_back({"lines-bad-point.vtk",
               "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 0 0\nLINES 1 3\n2 0 5\n"
               "POINT_DATA 2\nSCALARS radii double\nLOOKUP_TABLE default\n1 1\n",
               "names point 5"});
  // ITK formats: header claims against the file's size.
  c.push_back({"huge-claim.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1000 1000 1000\nencoding: gzip\n\n" + zlibOf(std::string(64, 'a')),
               "ReadImageInformation"});  // teem refuses it before any allocation
  {
    std::string nii(352, '\0');  // NIfTI-1 single file: 348-byte header, data at 352
    const auto put32 = [&](std::size_t at, std::int32_t v) { std::memcpy(nii.data() + at, &v, 4); };
    const auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(nii.data() + at, &v, 2); };
    const auto putF = [&](std::size_t at, float v) { std::memcpy(nii.data() + at, &v, 4); };
    put32(0, 348);
    put16(40, 3);
    for (int a = 1; a <= 3; ++a) put16(40 + 2 * static_cast<std::size_t>(a), 1000);
    for (int a = 4; a <= 7; ++a) put16(40 + 2 * static_cast<std::size_t>(a), 1);
    put16(70, 16);  // float32
    put16(72, 32);
    for (int a = 0; a <= 3; ++a) putF(76 + 4 * static_cast<std::size_t>(a), 1.0f);
    putF(108, 352.0f);
    std::memcpy(nii.data() + 344, "n+1\0", 4);
    c.push_back({"huge-claim.nii", nii + std::string(64, '\0'), "image size claims 4000000000 bytes of voxels, but the file holds 416 bytes"});
  }
  // Found by the fuzzers (tests/fuzz/corpus keeps their exact inputs).
  c.push_back({"huge-cell-size.vtk",
               "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0 1 0 0\nLINES 1 3\n3e28 0 1\n"
               "POINT_DATA 2\nSCALARS radii double\nLOOKUP_TABLE default\n1 1\n",
               "cell list: cell 0 has"});
  c.push_back({"huge-points-claim.vtp",
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
               "<Piece NumberOfPoints=\"6148914691236517206\" NumberOfLines=\"1\">\n" + kVtpPoints + kVtpLines + vtpRadius("1 1") +
                   "</Piece>\n</PolyData>\n</VTKFile>\n",
               "expected 3 x NumberOfPoints (6148914691236517206)"});
  c.push_back({"float-npoints.tre", treTube("ID = 1\nNPoints = 3e28\n", "Points =\n0 0 0 1\n"), "NPoints: '3e28' is not an integer"});
  {
    std::string doubles(16, '\0');
    const double values[2] = {-1.5e308, 1.5e308};
    std::memcpy(doubles.data(), values, 16);
    c.push_back({"huge-range.mha", mhaHeader("2 1 1", "MET_DOUBLE") + doubles, "magnitudes above 4.49423e+307 are not supported"});
  }
  return c;
}

TEST(MalformedInput, EveryFileGetsOneClearLineAndExitStatus2) {
  const auto dir = test::scratchDir("malformed");
  const auto cases = corpus();
  ASSERT_GE(cases.size(), 25u);
  for (const Case& c : cases) {
    const auto path = dir / c.name;
    std::ofstream(path, std::ios::binary) << c.content;
    const RunResult r = runTubecast("info '" + path.string() + "'");
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.name), std::string::npos) << c.name << ": the message must name the file: " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": expected '" << c.expected << "' in: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.name << ": one line: " << r.output;
  }
  std::filesystem::remove_all(dir);
}

TEST(MalformedInput, MissingFileAndDirectory) {
  const auto dir = test::scratchDir("missing");
  RunResult r = runTubecast("info " + (dir / "nothing.tre").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nothing.tre: no such file"), std::string::npos) << r.output;
  std::filesystem::create_directories(dir / "folder.swc");
  r = runTubecast("info " + (dir / "folder.swc").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
  r = runTubecast("info " + dir.string());
  EXPECT_EQ(r.status, 2) << "a folder without DICOM files: " << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tc
