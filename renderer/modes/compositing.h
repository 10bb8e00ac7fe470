#pragma once
// What each mode does with the samples of one ray, front to back. Accumulators are plain
// structs chosen once per frame (templates, no virtual call per sample):
//   bool add(float stored, double t, double lengthMm, const SamplePoint&)  false: ray done
//   void gap()      the ray left a solid, or ended (pre-integration closes its segment)
//   void store(Frame&, i)
// `lengthMm` is the step, or the length of an interval too short for a regular sample.
#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/modes/classification.h"
#include "renderer/frame.h"
#include "renderer/modes/render_mode.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {

// Where a sample is, for the accumulators that need a gradient (2D functions, shading).
struct SamplePoint {
  const VolumeSampler* sampler;
  glm::dvec3 index;  // index-space position
};

// The per-frame constants of the colour modes.
struct ColourContext {
  const Classifier* classifier = nullptr;
  double valueScale = 1;     // |value units per stored unit|, for gradient magnitudes
  double stepMm = 1;
  bool shading = false;
  bool plain = false;  // post-classified 1D, unshaded: the table alone classifies a sample
  float transparentBelow = -std::numeric_limits<float>::infinity();  // plain: samples below add nothing
  double earlyTermination = 0.99;
  glm::dvec3 towardsEye{0, 0, 1};  // world; set per ray
  float storedLo = 0, storedInvSpan = 1;  // MIDA's normalisation to [0, 1]
};

inline void storeChosen(Frame& f, std::size_t i, float value, double t) {
  if (!(value >= 0.0f)) return;
  f.value[i] = value;
  f.depthMm[i] = static_cast<float>(t);
}

// Whether `acc` takes nothing from a sample of value v, whatever its position and length.
template <class Acc>
bool ignoresSample(const Acc& acc, float v) {
  if constexpr (requires { acc.ignores(v); }) return acc.ignores(v);
  else return false;
}

// The global maximum (the first strict one).
struct MipAccumulator {
  float best = -1;
  double t = std::numeric_limits<double>::quiet_NaN();
  bool add(float v, double s, double, const SamplePoint&) {
    if (v > best) {
      best = v;
      t = s;
    }
    return true;
  }
  void gap() {}
  void store(Frame& f, std::size_t i) const { storeChosen(f, i, best, t); }
};

// Closest vessel projection: the first local maximum at or above `threshold` (stored units).
// A ray that never reaches it keeps its maximum, so CVP <= MIP everywhere.
struct CvpAccumulator : MipAccumulator {
  float threshold = 0;
  bool add(float v, double s, double lengthMm, const SamplePoint& p) {
    if (v > best) return MipAccumulator::add(v, s, lengthMm, p);
    return !(best >= threshold && v < best);  // falling after a peak above the threshold
  }
};

// Classification of one sample: colour (shaded if asked) and the opacity of `lengthMm`.
inline SampleColour classifySample(const ColourContext& c, float v, double lengthMm, const SamplePoint& p, float* raw) {
  SampleColour s;
  glm::dvec3 g(0.0);
  bool haveGradient = false;
  if (c.classifier->twoD()) {
    g = p.sampler->gradientWorld(p.index);
    haveGradient = true;
    s = c.classifier->at(v, static_cast<float>(glm::length(g) * c.valueScale), raw);
  } else {
    s = c.classifier->at(v);
    if (raw) *raw = c.classifier->rawOpacity(v);
  }
  if (s.a <= 0.0f) return s;
  if (lengthMm != c.stepMm) s.a = c.classifier->correctFor(s.a, lengthMm);
  if (c.shading) {
    if (!haveGradient) g = p.sampler->gradientWorld(p.index);
    const double len = glm::length(g);
    if (len > 1e-9) {
      // Headlight, two-sided: ambient + diffuse, and a white highlight.
      const double d = std::abs(glm::dot(g / len, c.towardsEye));
      const auto shade = static_cast<float>(0.3 + 0.7 * d);
      const auto spec = static_cast<float>(0.25 * std::pow(d, 24.0));
      s.r = std::min(1.0f, s.r * shade + spec);
      s.g = std::min(1.0f, s.g * shade + spec);
      s.b = std::min(1.0f, s.b * shade + spec);
    }
  }
  return s;
}

// Emission-absorption, front to back, with early ray termination. Post-classified, or
// pre-integrated: sample k closes the segment from sample k-1; the first sample of an
// interval opens it with a constant half step, and gap() closes it with another (so each
// sample stands for one step, as in post-classification). Chooses the sample with the
// largest contribution for value and depth.
struct DvrAccumulator {
  const ColourContext* c = nullptr;
  float r = 0, g = 0, b = 0, a = 0;
  float bestWeight = 0, chosen = -1;
  double t = std::numeric_limits<double>::quiet_NaN();
  float previous = -1;  // pre-integration: the open segment's front value; < 0 after a gap
  double previousLength = 0, previousT = 0;

  // Composites a pre-integrated segment (premultiplied, for one step) over `lengthMm`.
  float addSegment(SampleColour seg, double lengthMm) {
    if (lengthMm != c->stepMm && seg.a > 0) {
      const float full = c->classifier->correctFor(seg.a, lengthMm);
      const float k = full / seg.a;
      seg.r *= k, seg.g *= k, seg.b *= k, seg.a = full;
    }
    const float rest = 1.0f - a;
    r += rest * seg.r, g += rest * seg.g, b += rest * seg.b;
    a += rest * seg.a;
    return rest * seg.a;
  }
  void choose(float w, float v, double s) {
    if (w > bestWeight) {
      bestWeight = w;
      chosen = v;
      t = s;
    }
  }

  // A sample below the table's first visible entry adds nothing: the walks test this before
  // working out the sample's position and length (most samples of a vessel scene).
  bool ignores(float v) const { return v < c->transparentBelow; }
  bool add(float v, double s, double lengthMm, const SamplePoint& p) {
    if (ignores(v)) return true;
    if (c->plain) {  // the common case, inline: a table lookup
      SampleColour col = c->classifier->at(v);
      if (col.a <= 0.0f) return true;
      if (lengthMm != c->stepMm) col.a = c->classifier->correctFor(col.a, lengthMm);
      return composite(col, v, s);
    }
    if (c->classifier->preIntegrated()) {
      const float w = previous < 0 ? addSegment(c->classifier->segment(v, v), 0.5 * lengthMm)
                                   : addSegment(c->classifier->segment(previous, v), 0.5 * (previousLength + lengthMm));
      choose(w, v, s);
      previous = v;
      previousLength = lengthMm;
      previousT = s;
      return a < c->earlyTermination;
    }
    const SampleColour col = classifySample(*c, v, lengthMm, p, nullptr);
    if (col.a <= 0.0f) return true;
    return composite(col, v, s);
  }
  bool composite(const SampleColour& col, float v, double s) {
    const float w = (1.0f - a) * col.a;
    r += w * col.r, g += w * col.g, b += w * col.b;
    a += w;
    choose(w, v, s);
    return a < c->earlyTermination;
  }
  void gap() {
    if (previous >= 0 && a < c->earlyTermination) choose(addSegment(c->classifier->segment(previous, previous), 0.5 * previousLength), previous, previousT);
    previous = -1;
  }
  void store(Frame& f, std::size_t i) const {
    storeChosen(f, i, chosen, t);
    float* o = &f.rgba[4 * i];
    o[0] = r, o[1] = g, o[2] = b, o[3] = a;
  }
};

// Maximum intensity difference accumulation (Bruckner and Groeller 2009). With delta the rise
// of the normalised value over the running maximum, beta = 1 - delta (1 + min(gamma, 0)):
//   C = beta C + (1 - beta A) a c,  A = beta A + (1 - beta A) a.
// gamma = -1 is DVR (beta = 1; early termination as DVR), 0 is MIDA; above 0 the result is
// blended towards the MIP (the classified maximum, its opacity uncorrected): gamma = 1 is MIP.
struct MidaAccumulator {
  const ColourContext* c = nullptr;
  float gamma = 0;
  float r = 0, g = 0, b = 0, a = 0;
  float fMax = 0;
  float best = -1;  // the MIP, and its classification (opacity uncorrected)
  double tBest = std::numeric_limits<double>::quiet_NaN();
  SampleColour bestColour;
  float bestWeight = 0, chosen = -1;
  double t = std::numeric_limits<double>::quiet_NaN();

  bool add(float v, double s, double lengthMm, const SamplePoint& p) {
    float raw = 0;
    const SampleColour col = classifySample(*c, v, lengthMm, p, &raw);
    if (v > best) {
      best = v;
      tBest = s;
      bestColour = {col.r, col.g, col.b, raw};
    }
    const float f = (v - c->storedLo) * c->storedInvSpan;
    const float delta = f > fMax ? f - fMax : 0.0f;
    fMax = std::max(fMax, f);
    const float beta = 1.0f - delta * (1.0f + std::min(gamma, 0.0f));
    const float w = (1.0f - beta * a) * col.a;
    r = beta * r + w * col.r, g = beta * g + w * col.g, b = beta * b + w * col.b;
    a = beta * a + w;
    if (w > bestWeight) {
      bestWeight = w;
      chosen = v;
      t = s;
    }
    return gamma > -1.0f || a < c->earlyTermination;
  }
  void gap() {}
  void store(Frame& f, std::size_t i) const {
    float* o = &f.rgba[4 * i];
    o[0] = r, o[1] = g, o[2] = b, o[3] = a;
    if (gamma > 0.0f) {
      storeChosen(f, i, best, tBest);
      if (best < 0.0f) return;
      const SampleColour& m = bestColour;
      const float mip[4] = {m.r * m.a, m.g * m.a, m.b * m.a, m.a};
      for (int k = 0; k < 4; ++k) o[k] = (1.0f - gamma) * o[k] + gamma * mip[k];
    } else {
      storeChosen(f, i, chosen, t);
    }
  }
};

// Opacity peeling: the first `layers` layers are skipped, then DVR. A layer starts where a
// sample's (uncorrected) opacity rises to `rise` and ends where it falls back to `fall`;
// compositing starts with the sample after the last skipped layer ends. 0 layers is DVR.
struct PeelAccumulator {
  DvrAccumulator dvr;
  int layers = 1;
  float rise = 0.1f, fall = 0.05f;
  int peeled = 0;
  bool inLayer = false;

  bool add(float v, double s, double lengthMm, const SamplePoint& p) {
    if (peeled >= layers) return dvr.add(v, s, lengthMm, p);
    float raw = 0;
    if (dvr.c->classifier->twoD()) classifySample(*dvr.c, v, lengthMm, p, &raw);
    else raw = dvr.c->classifier->rawOpacity(v);
    if (!inLayer && raw >= rise) inLayer = true;
    else if (inLayer && raw <= fall) inLayer = false, ++peeled;
    return true;
  }
  void gap() {  // leaving a solid ends an open layer
    if (inLayer && peeled < layers) inLayer = false, ++peeled;
    dvr.gap();
  }
  void store(Frame& f, std::size_t i) const { dvr.store(f, i); }
};

}  // namespace tc
