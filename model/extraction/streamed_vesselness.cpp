#include "streamed_vesselness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <itkHessianToObjectnessMeasureImageFilter.h>
#include <itkImage.h>
#include <itkMultiThreaderBase.h>
#include <itkRecursiveGaussianImageFilter.h>
#include <itkSymmetricSecondRankTensor.h>

namespace tc {

namespace {

using Slice = itk::Image<float, 2>;
using Gaussian = itk::RecursiveGaussianImageFilter<Slice, Slice>;
using Hessian = itk::SymmetricSecondRankTensor<double, 3>;
using HessianSlab = itk::Image<Hessian, 3>;  // one slice thick: the measure filter wants 3-D tensors on a 3-D image
using MeasureSlab = itk::Image<float, 3>;
using Objectness = itk::HessianToObjectnessMeasureImageFilter<HessianSlab, MeasureSlab>;

// Along z, the Gaussian of `sigmaMm` and its first and second derivatives sampled at the slice
// spacing out to five sigmas (the tail beyond holds under 1e-6 of the weight), normalised as
// ITK's Hessian normalises across scales: the derivatives times sigma and sigma^2.
struct ZKernels {
  int radius = 0;
  std::vector<float> g0, g1, g2;  // index k + radius: the slice k away

  ZKernels(double sigmaMm, double spacingMm) {
    radius = std::max(1, static_cast<int>(std::ceil(5.0 * sigmaMm / spacingMm)));
    const std::size_t n = static_cast<std::size_t>(2 * radius + 1);
    std::vector<double> w0(n), w1(n), w2(n);
    const double s2 = sigmaMm * sigmaMm;
    double sum0 = 0;
    for (int k = -radius; k <= radius; ++k) sum0 += w0[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * (k * spacingMm) * (k * spacingMm) / s2);
    for (double& w : w0) w /= sum0;
    // Derivative weights whose response to u (first) and u^2 / 2 (second) is exactly one, and to
    // a constant exactly zero, as the continuous kernels' are.
    double m1 = 0, m0 = 0, m2 = 0;
    for (int k = -radius; k <= radius; ++k) {
      const double u = k * spacingMm, g = w0[static_cast<std::size_t>(k + radius)];
      w1[static_cast<std::size_t>(k + radius)] = u / s2 * g;
      m1 += u * u / s2 * g;
      w2[static_cast<std::size_t>(k + radius)] = (u * u / (s2 * s2) - 1.0 / s2) * g;
    }
    for (double& w : w1) w /= m1;
    for (int k = -radius; k <= radius; ++k) m0 += w2[static_cast<std::size_t>(k + radius)];
    for (int k = -radius; k <= radius; ++k) {
      double& w = w2[static_cast<std::size_t>(k + radius)];
      w -= m0 * w0[static_cast<std::size_t>(k + radius)];
      m2 += w * 0.5 * (k * spacingMm) * (k * spacingMm);
    }
    for (double& w : w2) w /= m2;
    for (std::size_t i = 0; i < n; ++i) {
      g0.push_back(static_cast<float>(w0[i]));
      g1.push_back(static_cast<float>(w1[i] * sigmaMm));
      g2.push_back(static_cast<float>(w2[i] * s2));
    }
  }
};

Slice::Pointer sliceOf(const Volume& v) {
  auto s = Slice::New();
  Slice::SizeType size;
  Slice::SpacingType spacing;
  for (unsigned a = 0; a < 2; ++a) {
    size[a] = static_cast<itk::SizeValueType>(v.dims[a]);
    spacing[a] = v.spacingMm[static_cast<int>(a)];
  }
  s->SetRegions(Slice::RegionType(size));
  s->SetSpacing(spacing);
  s->Allocate();
  return s;
}

// One 1-D pass of ITK's recursive Gaussian (order 0, 1 or 2) along `axis` of a slice.
Gaussian::Pointer pass(const Slice* input, unsigned axis, int order, double sigmaMm) {
  auto g = Gaussian::New();
  g->SetInput(input);
  g->SetDirection(axis);
  g->SetOrder(order == 0 ? itk::GaussianOrderEnum::ZeroOrder : order == 1 ? itk::GaussianOrderEnum::FirstOrder : itk::GaussianOrderEnum::SecondOrder);
  g->SetSigma(sigmaMm);
  g->SetNormalizeAcrossScale(true);
  g->InPlaceOff();  // the slice feeds several passes: none may overwrite it
  return g;
}

// One scale over the whole volume, a slice at a time, the largest measure so far kept in `best`.
class ScaleSweep {
 public:
  ScaleSweep(const Volume& v, const VesselnessSettings& s, double sigmaMm)
      : v_(v), kernels_(sigmaMm, v.spacingMm[2]), z0_(sliceOf(v)), z1_(sliceOf(v)), z2_(sliceOf(v)) {
    // The Hessian's components: (source, x order, y order), in ITK's tensor order xx, xy, xz, yy, yz, zz.
    const std::array<std::array<int, 3>, 6> parts{{{0, 2, 0}, {0, 1, 1}, {1, 1, 0}, {0, 0, 2}, {1, 0, 1}, {2, 0, 0}}};
    const Slice* sources[3] = {z0_, z1_, z2_};
    for (std::size_t c = 0; c < 6; ++c) {
      xPass_[c] = pass(sources[parts[c][0]], 0, parts[c][1], sigmaMm);
      yPass_[c] = pass(xPass_[c]->GetOutput(), 1, parts[c][2], sigmaMm);
      // ITK's recursive passes differentiate per voxel: per mm, as ITK's Hessian filter divides.
      perMm_[c] = static_cast<float>(1.0 / (std::pow(v.spacingMm[0], parts[c][1]) * std::pow(v.spacingMm[1], parts[c][2])));
    }
    hessian_ = HessianSlab::New();
    HessianSlab::SizeType size{{static_cast<itk::SizeValueType>(v.dims[0]), static_cast<itk::SizeValueType>(v.dims[1]), 1}};
    hessian_->SetRegions(HessianSlab::RegionType(size));
    hessian_->Allocate();
    measure_ = Objectness::New();
    measure_->SetInput(hessian_);
    measure_->SetAlpha(s.alpha);
    measure_->SetBeta(s.beta);
    measure_->SetGamma(s.gamma);
    measure_->SetScaleObjectnessMeasure(s.scaled);
    measure_->SetBrightObject(true);
    measure_->SetObjectDimension(1);
  }

  void slice(std::int64_t z, float* best) {
    smoothAlongZ(z);
    Hessian* h = hessian_->GetBufferPointer();
    const std::size_t n = sliceVoxels();
    for (std::size_t c = 0; c < 6; ++c) {
      yPass_[c]->Update();
      const float* from = yPass_[c]->GetOutput()->GetBufferPointer();
      for (std::size_t i = 0; i < n; ++i) h[i][static_cast<unsigned>(c)] = from[i] * perMm_[c];
    }
    hessian_->Modified();
    measure_->Update();
    const float* m = measure_->GetOutput()->GetBufferPointer();
    float* into = best + static_cast<std::size_t>(z) * n;
    for (std::size_t i = 0; i < n; ++i) into[i] = std::max(into[i], std::isfinite(m[i]) && m[i] > 0 ? m[i] : 0.0f);
  }

 private:
  std::size_t sliceVoxels() const { return static_cast<std::size_t>(v_.dims[0] * v_.dims[1]); }

  // The slice's smoothed values and z derivatives from the stored samples (edge slices repeated
  // beyond the volume, as ITK's recursive filters extend it), rows on ITK's threads.
  void smoothAlongZ(std::int64_t z) {
    const std::size_t n = sliceVoxels(), w = static_cast<std::size_t>(v_.dims[0]);
    const auto stored = v_.stored();
    float *a0 = z0_->GetBufferPointer(), *a1 = z1_->GetBufferPointer(), *a2 = z2_->GetBufferPointer();
    const float scale = static_cast<float>(v_.valueScale), offset = static_cast<float>(v_.valueOffset);
    const int r = kernels_.radius;
    threads_->ParallelizeArray(
        0, v_.dims[1],
        [&](itk::SizeValueType y) {
          const std::size_t row = static_cast<std::size_t>(y) * w;
          std::fill_n(a0 + row, w, 0.0f), std::fill_n(a1 + row, w, 0.0f), std::fill_n(a2 + row, w, 0.0f);
          for (int k = -r; k <= r; ++k) {
            const std::int64_t zk = std::clamp<std::int64_t>(z + k, 0, v_.dims[2] - 1);
            const std::uint16_t* s = stored.data() + static_cast<std::size_t>(zk) * n + row;
            const float g0 = kernels_.g0[static_cast<std::size_t>(k + r)], g1 = kernels_.g1[static_cast<std::size_t>(k + r)],
                        g2 = kernels_.g2[static_cast<std::size_t>(k + r)];
            for (std::size_t x = 0; x < w; ++x) {
              const float value = static_cast<float>(s[x]);
              a0[row + x] += g0 * value, a1[row + x] += g1 * value, a2[row + x] += g2 * value;
            }
          }
          // The value map is linear, and the derivatives' weights sum to zero: only the smoothed
          // value takes its offset.
          for (std::size_t x = 0; x < w; ++x) a0[row + x] = offset + scale * a0[row + x], a1[row + x] *= scale, a2[row + x] *= scale;
        },
        nullptr);
    z0_->Modified(), z1_->Modified(), z2_->Modified();
  }

  const Volume& v_;
  itk::MultiThreaderBase::Pointer threads_ = itk::MultiThreaderBase::New();
  ZKernels kernels_;
  Slice::Pointer z0_, z1_, z2_;
  std::array<Gaussian::Pointer, 6> xPass_, yPass_;
  std::array<float, 6> perMm_{};
  HessianSlab::Pointer hessian_;
  Objectness::Pointer measure_;
};

}  // namespace

Volume streamedVesselness(const Volume& volume, const VesselnessSettings& s, const ExtractionControl& control) {
  const std::size_t count = volume.voxelCount();
  auto* best = static_cast<float*>(allocateConversionBuffer(ElementType::Float32, count));
  std::fill(best, best + count, 0.0f);
  Volume out = withGridOf(volume);
  try {
    const double slices = static_cast<double>(volume.dims[2]) * static_cast<double>(s.scalesMm.size());
    for (std::size_t k = 0; k < s.scalesMm.size(); ++k) {
      ScaleSweep sweep(volume, s, s.scalesMm[k]);
      for (std::int64_t z = 0; z < volume.dims[2]; ++z) {
        control.checkCancel();
        control.report("vesselness", (static_cast<double>(k) * static_cast<double>(volume.dims[2]) + static_cast<double>(z)) / slices);
        sweep.slice(z, best);
      }
    }
  } catch (...) {
    std::free(best);
    throw;
  }
  control.report("vesselness", 1.0);
  adoptAndQuantize(out, best, ElementType::Float32, count);
  return out;
}

}  // namespace tc
