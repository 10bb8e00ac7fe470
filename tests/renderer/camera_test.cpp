// Camera: fitting, orbit without roll, zoom, pan, near/far, and JSON with VTK's fields.
#include <gtest/gtest.h>

#include "model/input_error.h"
#include "render_fixtures.h"
#include "renderer/camera_json.h"
#include "renderer/view_defaults.h"

namespace tc {
namespace {

Bounds box() {
  Bounds b;
  b.add({-10, -20, -5});
  b.add({30, 20, 15});
  return b;
}

TEST(Camera, FittedLooksAtTheCentreFromAnterior) {
  const Camera c = Camera::fitted(box(), 0, 0, 1.0, 20, 500, 400);
  EXPECT_NEAR(glm::distance(c.focalPoint, box().centre()), 0, 1e-12);
  EXPECT_LT(c.position.y, c.focalPoint.y) << "anterior is -y in LPS";
  EXPECT_NEAR(glm::dot(c.viewUp, glm::dvec3(0, 0, 1)), 1.0, 1e-12);
  EXPECT_GT(c.nearMm, 0);
  EXPECT_GT(c.farMm, c.distance());
  // The bounding sphere fits the shorter side.
  const double r = 0.5 * glm::length(box().size());
  EXPECT_NEAR(r / c.distance(), std::sin(std::atan(std::tan(10.0 * M_PI / 180))), 1e-9);
}

TEST(Camera, OrbitKeepsDistanceAndNeverRolls) {
  Camera c = Camera::fitted(box(), 0, 0, 1.0, 20, 100, 100);
  const double d = c.distance();
  for (int i = 0; i < 100; ++i) {
    c.orbit(7.3, 3.1);
    EXPECT_NEAR(c.distance(), d, 1e-9 * d);
    EXPECT_NEAR(glm::dot(c.viewUp, c.forward()), 0, 1e-9);
    EXPECT_NEAR(glm::length(c.viewUp), 1, 1e-9);
  }
  Camera full = Camera::fitted(box(), 0, 0, 1.0, 20, 100, 100);
  for (int i = 0; i < 36; ++i) full.orbit(10, 0);
  EXPECT_NEAR(glm::distance(full.position, Camera::fitted(box(), 0, 0, 1.0, 20, 100, 100).position), 0, 1e-6);
}

TEST(Camera, ZoomAndPan) {
  Camera c = Camera::fitted(box(), 0, 0, 1.0, 20, 100, 100);
  const double d = c.distance();
  c.zoom(2.0);
  EXPECT_NEAR(c.distance(), d / 2, 1e-9);
  const glm::dvec3 f = c.focalPoint;
  c.pan(10, 0);  // the scene follows the pointer right: the camera moves left
  EXPECT_NEAR(glm::distance(c.focalPoint, f), 10 * c.pixelSizeAtFocalMm(), 1e-9);
  Camera o = Camera::fitted(box(), 0, 0, 1.0, 20, 100, 100, true);
  const double s = o.parallelScale;
  o.zoom(4.0);
  EXPECT_NEAR(o.parallelScale, s / 4, 1e-12);
}

TEST(Camera, PixelOfIsTheRayThroughThePixel) {
  for (bool parallel : {false, true}) {
    Camera c;
    c.position = {10, -80, 20}, c.focalPoint = {2, 3, -1}, c.viewUp = {0, 0.2, 1}, c.parallel = parallel, c.width = 320, c.height = 200;
    const RayGenerator rays(c);
    for (const glm::dvec2 uv : {glm::dvec2(0.5, 0.5), glm::dvec2(17.25, 150.5), glm::dvec2(319, 3)}) {
      const Ray r = rays.rayAt(uv.x, uv.y);
      const auto px = rays.pixelOf(r.origin + 55.0 * r.direction);
      ASSERT_TRUE(px.has_value());
      EXPECT_NEAR(px->x, uv.x, 1e-9);
      EXPECT_NEAR(px->y, uv.y, 1e-9);
      EXPECT_NEAR(px->z, parallel ? 55.0 * glm::dot(r.direction, rays.forward()) : 55.0, 1e-9);
    }
    EXPECT_FALSE(rays.pixelOf(c.position - 5.0 * rays.forward()).has_value()) << "behind the eye";
  }
}

TEST(CameraJson, RoundTripsVtkFields) {
  Camera c = Camera::fitted(box(), 33, -12, 1.7, 35, 320, 240, true);
  const Camera back = cameraFromJson(cameraToJson(c), "cam.json", Camera{});
  EXPECT_EQ(back.position, c.position);
  EXPECT_EQ(back.focalPoint, c.focalPoint);
  EXPECT_EQ(back.viewUp, c.viewUp);
  EXPECT_EQ(back.viewAngleDeg, c.viewAngleDeg);
  EXPECT_EQ(back.parallel, c.parallel);
  EXPECT_EQ(back.parallelScale, c.parallelScale);
  EXPECT_EQ(back.nearMm, c.nearMm);
  EXPECT_EQ(back.farMm, c.farMm);
}

TEST(CameraJson, AcceptsVtkStyleZeroOneAndPartialFiles) {
  bool clip = true;
  const Camera c = cameraFromJson(R"({"position": [0, -100, 0], "focal_point": [0, 0, 0], "parallel_projection": 0})", "cam.json",
                                  Camera{}, &clip);
  EXPECT_FALSE(c.parallel);
  EXPECT_FALSE(clip);
  EXPECT_EQ(c.viewAngleDeg, 20.0);
}

TEST(CameraJson, ErrorsNameTheFileAndField) {
  const auto message = [](const std::string& text) {
    try {
      cameraFromJson(text, "cam.json", Camera{});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("{"), message("{").substr(0, 0) + message("{"));  // parse errors are InputError
  EXPECT_NE(message("{").find("cam.json: not JSON"), std::string::npos);
  EXPECT_NE(message(R"({"position": [0, 1]})").find("cam.json: position"), std::string::npos);
  EXPECT_NE(message(R"({"view_angle": "wide"})").find("cam.json: view_angle"), std::string::npos);
  EXPECT_NE(message(R"({"view_angle": 0})").find("cam.json: view_angle"), std::string::npos);
  EXPECT_NE(message(R"({"position": [0, 0, 0], "focal_point": [0, 0, 0]})").find("cam.json: focal_point"), std::string::npos);
  EXPECT_NE(message(R"({"view_up": [0, 1, 0]})").find("cam.json: view_up"), std::string::npos);
  EXPECT_NE(message(R"({"clipping_range": [5, 1]})").find("cam.json: clipping_range"), std::string::npos);
  EXPECT_NE(message("[1, 2]").find("cam.json: expected a JSON object"), std::string::npos);
}

// The opening view: the standard view across which the tree spreads widest; anterior unless
// another is clearly wider.
TEST(DefaultView, TheWidestStandardView) {
  const auto viewOf = [](glm::dvec3 a, glm::dvec3 b) {
    Scene s;
    s.tree = test::treeOf({test::straight(1, a, b, 20, 1.0), test::straight(2, a + glm::dvec3(3, 3, 3), b + glm::dvec3(3, 3, 3), 20, 1.0)});
    return std::string(widestStandardView(s).name);
  };
  EXPECT_EQ(viewOf({0, 0, -50}, {0, 0, 50}), "anterior");  // head to foot: seen from the front
  EXPECT_EQ(viewOf({-50, 0, 0}, {50, 0, 0}), "anterior");  // left to right: also from the front
  EXPECT_NE(viewOf({0, -50, 0}, {0, 50, 0}), "anterior");  // front to back: not end-on
  EXPECT_EQ(std::string(widestStandardView(Scene{}).name), "anterior");
}

}  // namespace
}  // namespace tc
