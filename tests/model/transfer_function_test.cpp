// Transfer functions: classification between and beyond control points, 2D widgets, JSON round
// trips, the presets in assets/, and one clear error per malformed field.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/transfer_function.h"
#include "model/transfer_presets.h"
#include "model/volume.h"
#include "test_paths.h"

namespace tc {
namespace {

TEST(TransferFunction, OneDInterpolatesAndClampsAtTheEnds) {
  const TransferFunction tf = parseTransferFunction(
      R"({"kind": "1d", "points": [{"value": 0, "color": [0, 0, 0], "opacity": 0},
                                   {"value": 100, "color": [1, 0.5, 0], "opacity": 0.8}]})",
      "t.json");
  EXPECT_FLOAT_EQ(tf.classify(50).a, 0.4f);
  EXPECT_FLOAT_EQ(tf.classify(50).g, 0.25f);
  EXPECT_FLOAT_EQ(tf.classify(-10).a, 0.0f);
  EXPECT_FLOAT_EQ(tf.classify(1e9).a, 0.8f);
  EXPECT_FLOAT_EQ(tf.classify(std::nan("")).a, 0.0f);
}

TEST(TransferFunction, TwoDWidgetsCoverValueAndGradient) {
  const TransferFunction tf = parseTransferFunction(
      R"({"kind": "2d", "widgets": [{"shape": "trapezoid", "value": [0, 100], "top": [25, 75], "gradient": [10, 20],
                                     "color": [1, 0, 0], "opacity": 0.6}]})",
      "t.json");
  EXPECT_FLOAT_EQ(tf.classify(50, 15).a, 0.6f);
  EXPECT_FLOAT_EQ(tf.classify(12.5, 15).a, 0.3f);  // half way up the ramp
  EXPECT_FLOAT_EQ(tf.classify(50, 25).a, 0.0f);    // outside the gradient band
  EXPECT_FLOAT_EQ(tf.classify(50, 15).r, 1.0f);
}

TEST(TransferFunction, JsonRoundTripsAndPresetsLoad) {
  for (const char* name : {"cta.json", "tof-mra.json", "bone.json"}) {
    const std::string path = std::string(TUBECAST_SOURCE_DIR) + "/assets/transfer_functions/" + name;
    const TransferFunction tf = readTransferFunction(path);
    const TransferFunction again = parseTransferFunction(transferFunctionToJson(tf), "again");
    ASSERT_EQ(again.points.size(), tf.points.size()) << name;
    ASSERT_EQ(again.widgets.size(), tf.widgets.size()) << name;
    for (double v = -500; v < 4000; v += 37) EXPECT_FLOAT_EQ(again.classify(v, 60).a, tf.classify(v, 60).a) << name << " " << v;
  }
  const std::string out = (std::filesystem::temp_directory_path() / "tubecast-tf-test.json").string();
  TransferFunction tf;
  tf.points = {{0, {0, 0, 0}, 0}, {1, {1, 1, 1}, 1}};
  writeTransferFunction(out, tf);
  EXPECT_FLOAT_EQ(readTransferFunction(out).classify(0.5).a, 0.5f);
  std::filesystem::remove(out);
}

TEST(TransferFunction, MalformedFieldsAreNamed) {
  const auto message = [](const std::string& json) {
    try {
      parseTransferFunction(json, "f.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("[1]"), "f.json: expected a JSON object with \"kind\"");
  EXPECT_NE(message(R"({"kind": "3d"})").find("kind"), std::string::npos);
  EXPECT_NE(message(R"({"kind": "1d", "points": []})").find("points: expected a non-empty list"), std::string::npos);
  EXPECT_NE(message(R"({"kind": "1d", "points": [{"value": 0, "color": [0, 0, 0], "opacity": 1.5}]})").find("points[0].opacity: 1.5, expected 0..1"),
            std::string::npos);
  EXPECT_NE(message(R"({"kind": "1d", "points": [{"value": 5, "color": [0, 0, 0], "opacity": 1}, {"value": 5, "color": [0, 0, 0], "opacity": 1}]})")
                .find("points[1].value"),
            std::string::npos);
  EXPECT_NE(message(R"({"kind": "2d", "widgets": [{"shape": "trapezoid", "value": [0, 10], "top": [5, 20], "gradient": [0, 1], "color": [1, 1, 1], "opacity": 1}]})")
                .find("widgets[0].top: expected inside .value"),
            std::string::npos);
  EXPECT_NE(message("{\"kind\": \"1d\", \"points\": [{\"value\": 1e999}]}").find("not JSON"), std::string::npos);
}

TEST(TransferFunction, HounsfieldPresetsWarnOnDataThatIsNotInHounsfield) {
  Volume v;  // only its value range matters
  v.storedMin = 0;
  v.storedMax = 2570;
  EXPECT_NE(presetUnitsWarning("cta", v).find("Hounsfield"), std::string::npos);
  EXPECT_NE(presetUnitsWarning("bone", v).find("0 to 2570"), std::string::npos);
  EXPECT_EQ(presetUnitsWarning("tof-mra", v), "");
  EXPECT_EQ(presetUnitsWarning("auto", v), "");
  v.valueOffset = -1024;  // a CT stored with its usual offset: air at -1024
  EXPECT_EQ(presetUnitsWarning("cta", v), "");
}

}  // namespace
}  // namespace tc
