// Supersampling: where a pixel's primary rays go and how their colours make the pixel's.
// Shared by the SPU render program (called from its pixel loop) and host-side tests; the
// double-precision reference renderer uses the same uniform sample positions.
//
//   off       one sample at the pixel centre (x + 1/2, y + 1/2): the thesis's renderer.
//   uniform   n x n samples at (x + (i + 1/2)/n, y + (j + 1/2)/n), i, j in 0..n-1, averaged
//             (a box filter). n = 1 is exactly `off`.
//   adaptive  Whitted's (1980) corner/centre subdivision, the thesis's proposal: trace the
//             pixel's four corners and its centre; if they differ (below) and levels remain,
//             split the square into four and trace the four edge midpoints; a quarter whose
//             four corners then differ gets its centre traced and is refined the same way, one
//             whose corners agree is their mean (the bilinear patch through them, no ray). A
//             square that is not split is worth 1/8 of each corner plus 1/2 of its centre: the
//             areas of their cells in the corner/centre (quincunx) lattice, where each corner is
//             shared by four squares. A split square is the mean of its quarters.
//             Samples on pixel boundaries (the corners, and the edge midpoints of split
//             squares) are shared with the neighbouring pixels through a SampleCache (each is
//             traced once while it stays in the cache): a smooth area costs about two rays per
//             pixel (a corner and a centre), and an edge pixel next to a split neighbour finds
//             half of its edge samples already traced.
//             The samples of a square differ when, in some channel of linear RGB, the centre
//             is further than THRESHOLD from the corners' mean: the part of the colour a
//             bilinear patch through the corners does not explain, which is the error the
//             unsplit estimate makes (a linear ramp, however steep, is exact unsplit; a
//             highlight's curve or an edge is not). A quarter, whose centre is not traced
//             yet, differs when its corners span more than twice THRESHOLD. The limit doubles
//             at each level below the pixel: a square of a quarter of the area moves the pixel
//             a quarter as much.
// Positions are in pixels on the view plane: (fx, fy) looks along
// top_left + fx * pixel_dx + fy * pixel_dy (sample_ray). Deterministic: a sample's position and
// hence its colour depend only on the pixel, never on the schedule, the SPE or the cache state.
//
// The hook takes a trace callback `Vec3 trace(float fx, float fy)` that counts and traces one
// primary ray, so the pixel loop that calls it can change (ray packets) without this file.
// Plain float maths, no heap, no libstdc++: it runs on the SPU.
#pragma once

#include <stdint.h>

#include "tracer/shared/vec3.h"
#include "tracer/shared/whitted.h"

namespace cellrt::tracer {

// RenderArgs::supersample.
constexpr uint32_t kSupersampleOff = 0u;
constexpr uint32_t kSupersampleUniform = 1u;
constexpr uint32_t kSupersampleAdaptive = 2u;
constexpr uint32_t kSupersampleMaxSide = 16u;   // uniform: up to 16 x 16 = 256 rays per pixel
constexpr uint32_t kSupersampleMaxDepth = 4u;   // adaptive: down to 1/16 of a pixel's side
// `--supersample adaptive` without parameters (docs/tracer.md, "Supersampling").
constexpr uint32_t kAdaptiveDefaultDepth = 2u;
constexpr float kAdaptiveDefaultThreshold = 0.005f;
// How much each level below the pixel multiplies the threshold by (measured against 1, 1.41
// and 4: docs/tracer.md).
constexpr float kAdaptiveLevelScale = 2.0f;

struct SupersampleSpec {
  uint32_t mode = kSupersampleOff;
  uint32_t level = 1;       // uniform: samples per side (n); adaptive: levels of subdivision
  float threshold = 0.0f;   // adaptive: the centre's distance from its corners' mean above which a square is split
};

// Why `s` is not a valid spec, or nullptr.
inline const char* supersample_spec_error(const SupersampleSpec& s) {
  if (s.mode == kSupersampleOff) return nullptr;
  if (s.mode == kSupersampleUniform)
    return s.level >= 1 && s.level <= kSupersampleMaxSide ? nullptr : "uniform supersampling: n outside 1..16";
  if (s.mode == kSupersampleAdaptive) {
    if (s.level > kSupersampleMaxDepth) return "adaptive supersampling: depth outside 0..4";
    // Written so that NaN fails too.
    if (!(s.threshold >= 0.0f && s.threshold <= 1.0f)) return "adaptive supersampling: threshold outside 0..1";
    return nullptr;
  }
  return "unknown supersampling mode";
}

// The primary ray through view-plane position (fx, fy) in pixels. At (x + 0.5f, y + 0.5f) it is
// primary_ray(cam, x, y), bit for bit.
inline Ray sample_ray(const PixelCamera& cam, float fx, float fy) {
  return Ray{cam.eye, normalize(cam.top_left + cam.pixel_dx * fx + cam.pixel_dy * fy)};
}

// The samples that lie on pixel boundaries, kept for the neighbours that share them. Every
// adaptive sample sits on the fine lattice of 2^(DEPTH+1) points per pixel side (units of
// 1/2^(DEPTH+1) pixel: squares of the deepest level have side 2 there and their centres at odd
// coordinates). A sample strictly inside a pixel is used by that pixel only (the recursion
// hands it to both quarters that share it); one on a pixel's edge or corner is used by the
// pixels on both sides, so it is traced once while it stays here:
//   lines  the horizontal pixel boundaries y and y + 1 that a pixel of row y reads (its top
//          and bottom edges, corners included; they differ in parity): kLineSlots lattice
//          points each, direct-mapped by column (even lattice columns only: a boundary point is
//          never at an odd one). The pixel above's bottom edge is still there when the rows
//          being rendered are at most kLineSlots / 2^DEPTH pixels wide (256 pixels without
//          splits, 64 at depth 2, 16 at depth 4: a 16x16 tile at every depth).
//   edges  the vertical boundaries between pixels, corners excluded (those are on the lines):
//          the left neighbour's right edge is the pixel's left edge. Two columns by parity.
// 8.6 KiB; ls_alloc'd by the SPU program only in the adaptive mode.
struct SampleCache {
  static constexpr uint32_t kLineSlots = 256;
  static constexpr uint32_t kEdgeSlots = 16;        // (2^(kSupersampleMaxDepth+1)) / 2
  static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
  uint32_t line_tag[2][kLineSlots];                 // pixel row << 12 | lattice column >> 9
  Vec3 line_colour[2][kLineSlots];
  uint32_t edge_x[2][kEdgeSlots];                   // pixel column of the boundary
  uint32_t edge_y[2][kEdgeSlots];                   // lattice row
  Vec3 edge_colour[2][kEdgeSlots];
};

inline void clear_sample_cache(SampleCache* c) {
  for (uint32_t r = 0; r < 2; ++r) {
    for (uint32_t i = 0; i < SampleCache::kLineSlots; ++i) c->line_tag[r][i] = SampleCache::kEmpty;
    for (uint32_t i = 0; i < SampleCache::kEdgeSlots; ++i) c->edge_x[r][i] = SampleCache::kEmpty;
  }
}

namespace supersampling_detail {

// Every sample goes through this one out-of-line call, so the callback (the whole of
// trace_path) is inlined once here rather than at each call site below: inlined everywhere it
// added 45 KB to the race checker's build of the SPU program, past the LS.
template <class Trace>
__attribute__((noinline)) Vec3 sample(Trace& trace, float fx, float fy) {
  return trace(fx, fy);
}

inline Vec3 min_v(const Vec3& a, const Vec3& b) { return Vec3{min_f(a.x, b.x), min_f(a.y, b.y), min_f(a.z, b.z)}; }
inline Vec3 max_v(const Vec3& a, const Vec3& b) { return Vec3{max_f(a.x, b.x), max_f(a.y, b.y), max_f(a.z, b.z)}; }
inline float max_abs(const Vec3& v) { return max_f(max_f(abs_f(v.x), abs_f(v.y)), abs_f(v.z)); }

// Whether a square whose corners and centre are known is split (the file's comment);
// `threshold` is already scaled to the square's level.
inline bool square_differs(const Vec3& c00, const Vec3& c10, const Vec3& c01, const Vec3& c11, const Vec3& m,
                           float threshold) {
  return max_abs(m - (c00 + c10 + c01 + c11) * 0.25f) > threshold;
}

// Whether a quarter, its four corners known, gets a centre ray: its corners span more than
// twice the threshold in some channel (the most its centre could then deviate from their mean
// is about the threshold).
inline bool corners_differ(const Vec3& c00, const Vec3& c10, const Vec3& c01, const Vec3& c11, float threshold) {
  return max_abs(max_v(max_v(c00, c10), max_v(c01, c11)) - min_v(min_v(c00, c10), min_v(c01, c11))) > 2.0f * threshold;
}

// One pixel's adaptive refinement on the fine lattice (coordinates X, Y in units of
// 1 / 2^shift pixel, shift = DEPTH + 1). Positions are X * unit exactly (a power of two), the
// same floats as x + 1/2, x + 1/4, ... written out.
template <class Trace>
struct AdaptivePixel {
  SampleCache* cache;
  Trace& trace;
  uint32_t shift;
  float unit;       // 1 / 2^shift
  float threshold;

  Vec3 traced(uint32_t X, uint32_t Y) { return sample(trace, float(X) * unit, float(Y) * unit); }

  // The colour at lattice point (X, Y): from the cache if it lies on a pixel boundary and is
  // there, else traced (and kept if on a boundary).
  Vec3 at(uint32_t X, uint32_t Y) {
    const uint32_t side_mask = (1u << shift) - 1u;
    if ((Y & side_mask) == 0) {  // on a horizontal boundary (corners included)
      const uint32_t row = (Y >> shift) & 1u;
      const uint32_t slot = (X >> 1) & (SampleCache::kLineSlots - 1u);
      const uint32_t tag = (Y >> shift) << 12 | X >> 9;
      if (cache->line_tag[row][slot] == tag) return cache->line_colour[row][slot];
      const Vec3 v = traced(X, Y);
      cache->line_tag[row][slot] = tag;
      cache->line_colour[row][slot] = v;
      return v;
    }
    if ((X & side_mask) == 0) {  // on a vertical boundary, between two corners
      const uint32_t column = X >> shift;
      const uint32_t parity = column & 1u;
      const uint32_t slot = (Y >> 1) & (SampleCache::kEdgeSlots - 1u);
      if (cache->edge_x[parity][slot] == column && cache->edge_y[parity][slot] == Y) return cache->edge_colour[parity][slot];
      const Vec3 v = traced(X, Y);
      cache->edge_x[parity][slot] = column;
      cache->edge_y[parity][slot] = Y;
      cache->edge_colour[parity][slot] = v;
      return v;
    }
    return traced(X, Y);
  }

  // The square at (X0, Y0) of side `side` (even) with its corners (c00 top left, c10 top
  // right, c01 bottom left, c11 bottom right) and centre m already known.
  Vec3 refine(uint32_t X0, uint32_t Y0, uint32_t side, const Vec3& c00, const Vec3& c10,
              const Vec3& c01, const Vec3& c11, const Vec3& m, uint32_t levels, float scale) {
    if (levels == 0 || !square_differs(c00, c10, c01, c11, m, threshold * scale))
      return (c00 + c10 + c01 + c11) * 0.125f + m * 0.5f;
    const uint32_t h = side >> 1;
    const Vec3 top = at(X0 + h, Y0);
    const Vec3 left = at(X0, Y0 + h);
    const Vec3 right = at(X0 + side, Y0 + h);
    const Vec3 bottom = at(X0 + h, Y0 + side);
    const uint32_t next = levels - 1;
    // One statement each: the order of the rays (and of the cache's fills) is the reading
    // order on every compiler, not an unspecified order of the operands of +.
    const float nsc = scale * kAdaptiveLevelScale;
    const Vec3 q00 = quarter(X0, Y0, h, c00, top, left, m, next, nsc);
    const Vec3 q10 = quarter(X0 + h, Y0, h, top, c10, m, right, next, nsc);
    const Vec3 q01 = quarter(X0, Y0 + h, h, left, m, c01, bottom, next, nsc);
    const Vec3 q11 = quarter(X0 + h, Y0 + h, h, m, right, bottom, c11, next, nsc);
    return (q00 + q10 + q01 + q11) * 0.25f;
  }

  // A quarter of a split square, its four corners known (the square's corner, two edge
  // midpoints and its centre): only a quarter whose own corners differ gets a centre sample
  // and is refined further; one whose corners agree is their mean (the bilinear patch through
  // them), without another ray. An edge through a square crosses two or three of its quarters,
  // so this saves the others' centres (and their further levels).
  Vec3 quarter(uint32_t X0, uint32_t Y0, uint32_t side, const Vec3& c00, const Vec3& c10,
               const Vec3& c01, const Vec3& c11, uint32_t levels, float scale) {
    if (!corners_differ(c00, c10, c01, c11, threshold * scale)) return (c00 + c10 + c01 + c11) * 0.25f;
    const uint32_t h = side >> 1;
    return refine(X0, Y0, side, c00, c10, c01, c11, traced(X0 + h, Y0 + h), levels, scale);
  }
};

}  // namespace supersampling_detail

// The colour of pixel (x, y) under an off or uniform `spec`, every primary ray traced through
// `trace(fx, fy)`.
template <class Trace>
Vec3 supersample_uniform_pixel(const SupersampleSpec& spec, uint32_t x, uint32_t y, Trace&& trace) {
  const float fx = static_cast<float>(x);
  const float fy = static_cast<float>(y);
  if (spec.mode == kSupersampleUniform && spec.level > 1) {
    const uint32_t n = spec.level;
    const float side = static_cast<float>(n);
    Vec3 sum{0.0f, 0.0f, 0.0f};
    for (uint32_t j = 0; j < n; ++j) {
      const float sy = fy + (static_cast<float>(j) + 0.5f) / side;
      for (uint32_t i = 0; i < n; ++i)
        sum = sum + supersampling_detail::sample(trace, fx + (static_cast<float>(i) + 0.5f) / side, sy);
    }
    return sum * (1.0f / (side * side));
  }
  return supersampling_detail::sample(trace, fx + 0.5f, fy + 0.5f);  // off, and uniform 1 x 1
}

// The colour of pixel (x, y) under an adaptive `spec`; `samples` must be non-null and cleared
// once before the first pixel.
template <class Trace>
Vec3 supersample_adaptive_pixel(const SupersampleSpec& spec, SampleCache* samples, uint32_t x, uint32_t y, Trace&& trace) {
  const uint32_t shift = spec.level + 1u;
  const uint32_t side = 1u << shift;
  supersampling_detail::AdaptivePixel<Trace> p{samples, trace, shift, 1.0f / static_cast<float>(side), spec.threshold};
  const uint32_t X = x << shift, Y = y << shift;
  const Vec3 c00 = p.at(X, Y);
  const Vec3 c10 = p.at(X + side, Y);
  const Vec3 c01 = p.at(X, Y + side);
  const Vec3 c11 = p.at(X + side, Y + side);
  const Vec3 m = p.traced(X + (side >> 1), Y + (side >> 1));
  return p.refine(X, Y, side, c00, c10, c01, c11, m, spec.level, 1.0f);
}

// Either of the two, by `spec.mode` (`samples` as for the adaptive mode; unused otherwise).
template <class Trace>
Vec3 supersample_pixel(const SupersampleSpec& spec, SampleCache* samples, uint32_t x, uint32_t y, Trace&& trace) {
  if (spec.mode == kSupersampleAdaptive) return supersample_adaptive_pixel(spec, samples, x, y, trace);
  return supersample_uniform_pixel(spec, x, y, trace);
}

}  // namespace cellrt::tracer
