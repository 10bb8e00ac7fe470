#version 330 core
// The display pass of a Frame (keep in step with renderer/display.cpp, the CPU fallback):
// window/level to grey (or a compositing mode's colour over the background), optional depth cue (near warm, far cool), a dim slate where a vessel
// has no image data, the highlight of the selected vessel, background where no ray was cast.
uniform sampler2D valueTex;    // stored units; NaN where no value
uniform sampler2D depthTex;    // mm from the eye; NaN where none
uniform isampler2D vesselTex;  // vessel id; -1 where none
uniform sampler2D colourTex;   // premultiplied RGBA of compositing modes (colourMode)
uniform bool colourMode;
uniform sampler2D linesTex;    // flow lines behind the samples: RGB and coverage (linesMode)
uniform bool linesMode, linesInFront;
uniform ivec2 frameSize;       // Frame pixels (row 0 at the top)
uniform ivec2 viewOrigin;      // lower-left corner of the viewport in window pixels
uniform ivec2 viewSize;        // the viewport's size (a reduced-resolution frame is stretched)
uniform float windowWidth, windowLevel;
uniform bool depthCue;
uniform float depthNear, depthFar;
uniform int highlightId;
uniform vec3 background;
out vec4 colour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) - viewOrigin;
  ivec2 q = ivec2((vec2(p) + 0.5) * vec2(frameSize) / vec2(viewSize));
  ivec2 texel = ivec2(clamp(q.x, 0, frameSize.x - 1), frameSize.y - 1 - clamp(q.y, 0, frameSize.y - 1));
  float value = texelFetch(valueTex, texel, 0).r;
  float depth = texelFetch(depthTex, texel, 0).r;
  int vessel = texelFetch(vesselTex, texel, 0).r;
  vec4 rgba = colourMode ? texelFetch(colourTex, texel, 0) : vec4(0.0);
  vec4 line = linesMode ? texelFetch(linesTex, texel, 0) : vec4(0.0);
  bool lined = line.a > 0.0;
  vec3 c;
  float alpha = 1.0;  // how much of a line behind the samples they hide
  if (lined && (linesInFront || (!colourMode && isnan(value)))) {
    colour = vec4(line.rgb, 1.0);
    return;
  }
  if (vessel < 0 && isnan(value) && !(rgba.a > 0.0)) {
    c = background;
    alpha = 0.0;
  } else if (colourMode) {
    c = rgba.rgb + (1.0 - rgba.a) * background;
    alpha = rgba.a;
  } else if (isnan(value)) {
    c = vec3(0.16, 0.18, 0.24);
  } else {
    float lo = windowLevel - 0.5 * windowWidth;
    float g = clamp((value - lo) / max(windowWidth, 1e-12), 0.0, 1.0);
    c = vec3(g);
    alpha = g;
    if (depthCue && !isnan(depth)) {
      float d = clamp((depth - depthNear) / max(depthFar - depthNear, 1e-9), 0.0, 1.0);
      c = g * vec3(1.0 - 0.7 * d, 0.75 - 0.15 * d, 0.35 + 0.65 * d);
    }
  }
  if (lined) c += (1.0 - alpha) * (line.rgb - background);
  if (highlightId >= 0 && vessel == highlightId) c = 0.5 * c + vec3(0.5, 0.45, 0.0);
  colour = vec4(c, 1.0);
}
