// The viewer's frame loop without a window: an "event loop" thread submits views faster than the
// worker renders them and takes whatever is finished. The newest view must always be the one
// rendered last, every finished frame must equal a direct render of its view, and the scene
// may change under the worker, whose frames the loop hands back to be rendered into again. The
// scene loader and the extraction job on their threads. Also
// run under ThreadSanitizer (scripts/tsan).
#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "model/phantom.h"

#include "render_fixtures.h"
#include "ui/async_loader.h"
#include "ui/extraction_job.h"
#include "ui/render_worker.h"

namespace tc {
namespace {

bool sameFrame(const Frame& a, const Frame& b) {
  return a.width == b.width && a.height == b.height && a.vesselId == b.vesselId &&
         std::memcmp(a.value.data(), b.value.data(), a.value.size() * sizeof(float)) == 0;
}

std::shared_ptr<const Scene> phantomScene() {
  PhantomOptions o;
  o.size = 48;
  return std::make_shared<const Scene>(makePhantom(o));
}

TEST(RenderWorker, NewestViewWinsAndFramesMatchDirectRenders) {
  const auto scene = phantomScene();
  const auto same = phantomScene();  // equal content at another address: the scene changes
  std::atomic<int> wakes{0};
  RenderWorker worker(2, [&] { ++wakes; });
  Camera base = Camera::fitted(scene->tree.bounds(true), 0, 0, 1.0, 20, 64, 48);
  std::vector<RenderedFrames> got;
  std::uint64_t last = 0;
  for (std::uint64_t id = 1; id <= 60; ++id) {
    RenderJob job;
    job.scene = id > 30 ? same : scene;
    job.camera = base;
    job.camera.orbit(6.0 * static_cast<double>(id), 0);
    job.sideBySide = id % 7 == 0;
    job.id = last = id;
    worker.submit(job);
    if (auto r = worker.take()) {
      got.push_back(std::move(*r));
      // As the window does: the frames shown before go back to the worker, which renders the
      // next views into them (their pages and background-tile records kept, not fresh).
      if (got.size() >= 2) worker.recycle(Frame(got[got.size() - 2].frame), Frame(got[got.size() - 2].blockFrame));
    }
    if (id % 5 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  while (!worker.idle()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (auto r = worker.take()) got.push_back(std::move(*r));
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.back().id, last) << "the newest view is the last one rendered";
  EXPECT_GE(wakes.load(), static_cast<int>(got.size()));

  TilePool pool(1);
  FrameRenderer direct(pool);
  for (std::size_t k = 0; k < got.size(); ++k) {
    for (std::size_t j = k + 1; j < got.size(); ++j) ASSERT_LT(got[k].id, got[j].id) << "frames arrive in order";
    Frame expected;
    direct.render(*scene, {}, got[k].camera, ViewSettings{}, expected);
    EXPECT_TRUE(sameFrame(got[k].frame, expected)) << "frame " << got[k].id;
  }
}

TEST(AsyncSceneLoader, LoadsOnItsThreadAndReportsErrors) {
  AsyncSceneLoader loader;
  SceneRequest bad;
  bad.volumePath = "/nonexistent/volume.mha";
  ASSERT_TRUE(loader.start(bad, "bad"));
  std::optional<AsyncSceneLoader::Result> result;
  while (!(result = loader.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FALSE(result->scene);
  EXPECT_NE(result->error.find("/nonexistent/volume.mha"), std::string::npos) << result->error;

  ASSERT_TRUE(loader.start(SceneRequest{}, "phantom"));
  EXPECT_FALSE(loader.start(SceneRequest{}, "again")) << "a second load waits for the first";
  while (!(result = loader.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(result->scene);
  EXPECT_GT(result->scene->scene.tree.vesselCount(), 0u);
}

TEST(ExtractionJob, RunsOnItsThreadReportsErrorsAndCancels) {
  auto scene = std::make_shared<const Scene>(makePhantom({64, 0.4, 20011}));
  ExtractionJob job;
  ExtractSettings outside;
  outside.seedsMm = {glm::dvec3(1e4, 0, 0)};
  ASSERT_TRUE(job.start(scene, outside));
  std::optional<ExtractionJob::Outcome> o;
  while (!(o = job.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_NE(o->error.find("outside the volume"), std::string::npos) << o->error;

  ExtractSettings seeded;
  seeded.seedsMm = {scene->tree.pointsOf(scene->tree.roots().front())[2].positionMm};
  ASSERT_TRUE(job.start(scene, seeded));
  EXPECT_FALSE(job.start(scene, seeded)) << "one at a time";
  while (!(o = job.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(o->result) << o->error;
  EXPECT_EQ(o->source, scene);
  const Scene made = sceneFromExtraction(*scene, *o->result);
  EXPECT_GT(made.tree.vesselCount(), 3u);
  EXPECT_EQ(made.volume.voxelCount(), scene->volume.voxelCount());

  ASSERT_TRUE(job.start(scene, seeded));
  job.cancel();
  while (!(o = job.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(o->cancelled || o->result) << "cancelled, unless it had finished already";
}

}  // namespace
}  // namespace tc
