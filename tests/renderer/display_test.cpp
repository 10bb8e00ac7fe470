// The CPU display pass: tiles that the cast left all background are filled without reading the
// frame, and give the bytes the pixel-by-pixel pass gives, whatever frame came before and
// whichever buffer the bytes go into.
#include <memory>

#include <gtest/gtest.h>

#include "model/transfer_presets.h"
#include "render_fixtures.h"
#include "renderer/display.h"
#include "renderer/frame_renderer.h"

namespace tc {
namespace {

// The display of `f` by the pixel-by-pixel pass (the frame's record of background tiles dropped).
std::vector<std::uint8_t> pixelByPixel(const Frame& f, const DisplayOptions& d) {
  Frame g = f;
  g.backgroundTiles.forget();
  return displayFrame(g, d);
}

int cleanTiles(const Frame& f) {
  const int ts = f.backgroundTiles.tileSize();
  int clean = 0;
  for (int y = 0; y < f.height; y += ts)
    for (int x = 0; x < f.width; x += ts) clean += f.backgroundTiles.clean(Tile{x, y, x + ts, y + ts});
  return clean;
}

TEST(Display, BackgroundTilesGiveThePixelByPixelBytes) {
  const Scene& s = test::smallPhantom();
  TilePool pool(2, 16);
  FrameRenderer renderer(pool);
  Frame f;
  DisplayOptions d;
  d.window = 1000, d.level = 500, d.depthCue = true, d.highlightVesselId = 2;
  std::vector<std::uint8_t> kept(7, 0);  // a buffer of another size, kept from frame to frame
  int framesWithCleanTiles = 0;
  for (int k = 0; k < 6; ++k) {
    // Zoomed out and in, turned, and a colour mode in between: tiles change from background to
    // covered and back.
    ViewSettings view;
    if (k == 3) {
      view.mode.compositing = Compositing::Dvr;
      view.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
    }
    const Camera c = Camera::fitted(s.tree.bounds(true), 50.0 * k, 10, k % 2 ? 2.5 : 0.6, 20, 173, 121);
    renderer.render(s, {}, c, view, f);
    framesWithCleanTiles += f.backgroundTiles.holdsFor(f.width, f.height, pool.tileSize()) && cleanTiles(f) > 0;
    const auto expected = pixelByPixel(f, d);
    EXPECT_EQ(displayFrame(f, d), expected) << "frame " << k;
    displayFrameInto(f, d, kept, &pool);
    EXPECT_EQ(kept, expected) << "frame " << k << ", into the kept buffer on two threads";
  }
  EXPECT_GE(framesWithCleanTiles, 3) << "the zoomed-out views should leave background tiles";
}

}  // namespace
}  // namespace tc
