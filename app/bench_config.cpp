#include "bench_config.h"

#include <sstream>

#include "model/input_error.h"

namespace tc {

namespace {
constexpr struct {
  BenchMode mode;
  const char* name;
} kModes[] = {{BenchMode::Mip, "mip"},           {BenchMode::Cvp, "cvp"},   {BenchMode::Dvr, "dvr"},
              {BenchMode::DvrPre, "dvr-pre"},    {BenchMode::DvrShaded, "dvr-shaded"}, {BenchMode::Mida, "mida"},
              {BenchMode::Peel, "peel"},         {BenchMode::LoopbackMip, "loopback-mip"}, {BenchMode::LoopbackDvr, "loopback-dvr"}};
}  // namespace

const char* benchPathName(BenchPath path) {
  switch (path) {
    case BenchPath::Selective: return "selective";
    case BenchPath::BlockVessels: return "block-vessels";
    case BenchPath::BlockVolume: return "block-volume";
  }
  return "?";
}

BenchPath parseBenchPath(const std::string& name) {
  for (BenchPath p : {BenchPath::Selective, BenchPath::BlockVessels, BenchPath::BlockVolume})
    if (name == benchPathName(p)) return p;
  throw InputError("--paths: '" + name + "' is not one of selective, block-vessels, block-volume");
}

const char* benchModeName(BenchMode mode) {
  for (const auto& m : kModes)
    if (m.mode == mode) return m.name;
  return "?";
}

BenchMode parseBenchMode(const std::string& name) {
  for (const auto& m : kModes)
    if (name == m.name) return m.mode;
  throw InputError("--render-modes: '" + name + "' is not one of cvp, dvr, dvr-pre, dvr-shaded, mida, peel, loopback-mip, loopback-dvr");
}

BenchConfig BenchConfig::make(BenchPath path, ImageSize size, double stepVoxels, double margin, int threads) {
  BenchConfig c;
  c.path = path;
  c.width = size.width;
  c.height = size.height;
  c.threads = threads;
  c.sampling.stepVoxels = stepVoxels;
  c.tubes.margin = margin;
  return c;
}

std::string BenchConfig::key() const {
  std::ostringstream o;
  o << benchPathName(path) << "/" << benchModeName(rendering) << "/" << (view == BenchView::Default ? "default-view/" : "")
    << (sampling.vessels == RayVessels::Nearest ? "nearest/" : "") << sizeName() << "/" << sampling.stepVoxels << "/" << tubes.margin << "/"
    << threads;
  return o.str();
}

std::string BenchConfig::label() const {
  std::string l = rendering == BenchMode::Mip ? benchPathName(path) : std::string(benchPathName(path)) + "-" + benchModeName(rendering);
  if (path == BenchPath::Selective && sampling.vessels == RayVessels::Nearest) l += "-nearest";
  return view == BenchView::Default ? l + "-default-view" : l;
}

std::string BenchConfig::sizeName() const {
  return width == height ? std::to_string(width) : std::to_string(width) + "x" + std::to_string(height);
}

ModeSettings benchModeSettings(BenchMode mode, std::shared_ptr<const TransferFunction> tf) {
  ModeSettings m;
  m.transferFunction = std::move(tf);
  switch (mode) {
    case BenchMode::Mip:
    case BenchMode::LoopbackMip: m.compositing = Compositing::Mip; break;
    case BenchMode::Cvp: m.compositing = Compositing::Cvp; break;
    case BenchMode::Dvr:
    case BenchMode::DvrPre:
    case BenchMode::DvrShaded:
    case BenchMode::LoopbackDvr: m.compositing = Compositing::Dvr; break;
    case BenchMode::Mida: m.compositing = Compositing::Mida; break;
    case BenchMode::Peel: m.compositing = Compositing::Peel; break;
  }
  m.preIntegrated = mode == BenchMode::DvrPre;
  m.shading = mode == BenchMode::DvrShaded;
  m.loopback.enabled = mode == BenchMode::LoopbackMip || mode == BenchMode::LoopbackDvr;
  return m;
}

ViewSettings benchView(const BenchConfig& c, const std::shared_ptr<const TransferFunction>& tf) {
  ViewSettings v;
  v.path = c.path == BenchPath::Selective ? RenderPath::Selective : RenderPath::Block;
  v.blockBox = c.path == BenchPath::BlockVessels ? BlockBox::Vessels : BlockBox::Volume;
  v.sampling = c.sampling;
  v.tubes = c.tubes;
  v.mode = benchModeSettings(c.rendering, tf);
  return v;
}

}  // namespace tc
