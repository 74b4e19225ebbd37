// tracer/shared/supersampling.h with a synthetic "scene": a trace callback that records every
// sample position and returns a known colour, so positions, ray counts and pixel values are
// checked exactly against hand-worked figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "tracer/shared/supersampling.h"

namespace cellrt::tracer {
namespace {

struct Recorder {
  std::vector<std::pair<float, float>> samples;
  // Colour of a sample: white left of the vertical edge x = edge, black right of it.
  float edge = 1e9f;
  Vec3 operator()(float fx, float fy) {
    samples.emplace_back(fx, fy);
    const float v = fx < edge ? 1.0f : 0.0f;
    return Vec3{v, v, v};
  }
};

SupersampleSpec uniform(uint32_t n) { return SupersampleSpec{kSupersampleUniform, n, 0.0f}; }
SupersampleSpec adaptive(uint32_t depth, float threshold) { return SupersampleSpec{kSupersampleAdaptive, depth, threshold}; }

TEST(Supersampling, OffAndUniformOneTraceThePixelCentreOnce) {
  for (const SupersampleSpec& s : {SupersampleSpec{}, uniform(1)}) {
    Recorder r;
    supersample_pixel(s, nullptr, 7, 3, r);
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_EQ(r.samples[0], std::make_pair(7.5f, 3.5f));
  }
}

TEST(Supersampling, SampleRayAtThePixelCentreIsThePrimaryRay) {
  const PixelCamera cam{{0, 0, 0}, {-1.3f, 0.9f, 2.0f}, {0.0137f, 0, 0}, {0, -0.0211f, 0.001f}};
  const Ray a = sample_ray(cam, 17.0f + 0.5f, 5.0f + 0.5f);
  const Ray b = primary_ray(cam, 17, 5);
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
}

TEST(Supersampling, UniformTracesTheNByNGridAndAveragesIt) {
  Recorder r;
  r.edge = 2.3f;  // 0.3 of pixel 2 is white: columns at 2.125 and 2.375 of 4 -> 1 of 4 white
  const Vec3 c = supersample_pixel(uniform(4), nullptr, 2, 0, r);
  ASSERT_EQ(r.samples.size(), 16u);
  EXPECT_EQ(r.samples[0], std::make_pair(2.125f, 0.125f));
  EXPECT_EQ(r.samples[1], std::make_pair(2.375f, 0.125f));
  EXPECT_EQ(r.samples[4], std::make_pair(2.125f, 0.375f));
  EXPECT_EQ(r.samples[15], std::make_pair(2.875f, 0.875f));
  EXPECT_EQ(c.x, 0.25f);
  Recorder r3;
  supersample_pixel(uniform(3), nullptr, 0, 0, r3);
  ASSERT_EQ(r3.samples.size(), 9u);
  EXPECT_EQ(r3.samples[4], std::make_pair(0.5f, 0.5f));  // (1 + 1/2) / 3
}

TEST(Supersampling, AdaptiveSplitsAnEdgePixelAsWorkedByHand) {
  // Edge at x = 0.3 in pixel (0, 0). Corners 1 0 / 1 0, centre 0: the centre is 0.5 from the
  // corners' mean, more than 0.1: split, the four edge midpoints. Quarters (level 0 left):
  //   top left: corners (0,0)=1 (.5,0)=0 (0,.5)=1 (.5,.5)=0 span 1, more than 2 x 0.2 (the
  //     threshold doubled at level 1): centre (.25,.25)=1 traced,
  //     1/8 of its corners + 1/2 of its centre -> 2/8 + 1/2 = 0.75
  //   top right, bottom right: corners all 0, no centre ray -> 0;  bottom left: as top left -> 0.75
  // Pixel = (0.75 + 0 + 0.75 + 0) / 4 = 0.375 (the true coverage is 0.3); 5 + 4 + 2 = 11 rays.
  SampleCache cache;
  clear_sample_cache(&cache);
  Recorder r;
  r.edge = 0.3f;
  const Vec3 c = supersample_pixel(adaptive(1, 0.1f), &cache, 0, 0, r);
  EXPECT_EQ(c.x, 0.375f);
  EXPECT_EQ(c.z, 0.375f);
  ASSERT_EQ(r.samples.size(), 11u);
  const std::vector<std::pair<float, float>> expected = {
      {0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5f, 0.5f},                          // corners, centre
      {0.5f, 0}, {0, 0.5f}, {1, 0.5f}, {0.5f, 1},                            // edge midpoints
      {0.25f, 0.25f}, {0.25f, 0.75f}};                                       // the left quarters' centres
  EXPECT_EQ(r.samples, expected);
}

TEST(Supersampling, AdaptiveWithoutContrastOrLevelsDoesNotSplit) {
  for (const SupersampleSpec& s : {adaptive(0, 0.1f), adaptive(3, 1.0f)}) {
    SampleCache cache;
    clear_sample_cache(&cache);
    Recorder r;
    r.edge = 0.3f;
    const Vec3 c = supersample_pixel(s, &cache, 0, 0, r);
    EXPECT_EQ(r.samples.size(), 5u);
    EXPECT_EQ(c.x, 0.25f);  // two white corners of 1/8 each, black centre
  }
  // Corners 0.55 0.5 / 0.55 0.5, centre 0.5: 0.025 from the corners' mean. Threshold 0.03: no
  // split (5 rays). 0.02: split (+ 4 midpoints), but the left quarters' corners span 0.05, not
  // more than 2 x 0.04 (twice the threshold doubled at level 1): no centres. 0.01: they get
  // centres (5 + 4 + 2). A linear ramp never splits (the colour test has nothing to correct).
  auto two_tone = [](std::vector<int>* n) {
    return [n](float fx, float) {
      n->push_back(0);
      const float v = fx < 0.3f ? 0.55f : 0.5f;
      return Vec3{v, 0.5f, 0.5f};
    };
  };
  for (const auto& [threshold, rays] :
       {std::pair<float, size_t>{0.03f, 5u}, std::pair<float, size_t>{0.02f, 9u}, std::pair<float, size_t>{0.01f, 11u}}) {
    SampleCache cache;
    clear_sample_cache(&cache);
    std::vector<int> n;
    supersample_pixel(adaptive(1, threshold), &cache, 0, 0, two_tone(&n));
    EXPECT_EQ(n.size(), rays) << threshold;
  }
}

TEST(Supersampling, AdaptiveSharesCornersWithTheNeighbours) {
  // A flat colour: no splits. Row 0 of 10 pixels: 11 top + 11 bottom corners + 10 centres;
  // row 1 below it finds its top corners in the cache: 11 + 10.
  SampleCache cache;
  clear_sample_cache(&cache);
  Recorder r;
  for (uint32_t x = 0; x < 10; ++x) supersample_pixel(adaptive(2, 0.1f), &cache, 100 + x, 0, r);
  EXPECT_EQ(r.samples.size(), 32u);
  r.samples.clear();
  for (uint32_t x = 0; x < 10; ++x) supersample_pixel(adaptive(2, 0.1f), &cache, 100 + x, 1, r);
  EXPECT_EQ(r.samples.size(), 21u);
  // Columns 256 apart share a slot: pixel 356 evicts corners 100 and 101 of rows 1 and 2, so
  // pixel 100 of row 1 traces those four again (and its centre).
  r.samples.clear();
  supersample_pixel(adaptive(2, 0.1f), &cache, 356, 1, r);
  supersample_pixel(adaptive(2, 0.1f), &cache, 100, 1, r);
  EXPECT_EQ(r.samples.size(), 5u + 5u);
}

TEST(Supersampling, AdaptiveSharesEdgeMidpointsWithTheNeighbours) {
  // White where fx + fy < 1.5: pixels (0, 0), (1, 0) and (0, 1) all split once.
  // (0, 0): 4 corners + centre + 4 edge midpoints + the centres of the 3 quarters the
  //   diagonal crosses (the top left one's corners are all white) = 12.
  // (1, 0): corners (1, 0), (1, 1) and its left midpoint (1, 0.5) are (0, 0)'s: 2 new corners
  //   + centre + 3 midpoints + 1 quarter centre (only the top left quarter's corner (1, 0) is
  //   white) = 7.
  // (0, 1): the mirror image of (1, 0) about the diagonal: 7.
  std::vector<std::pair<float, float>> traced;
  auto diagonal = [&traced](float fx, float fy) {
    traced.emplace_back(fx, fy);
    const float v = fx + fy < 1.5f ? 1.0f : 0.0f;
    return Vec3{v, v, v};
  };
  SampleCache cache;
  clear_sample_cache(&cache);
  const SupersampleSpec s = adaptive(1, 0.1f);
  Vec3 shared[3];
  const uint32_t px[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  const size_t rays[3] = {12, 7, 7};
  for (int k = 0; k < 3; ++k) {
    traced.clear();
    shared[k] = supersample_pixel(s, &cache, px[k][0], px[k][1], diagonal);
    EXPECT_EQ(traced.size(), rays[k]) << k;
  }
  EXPECT_EQ(std::count(traced.begin(), traced.end(), std::make_pair(0.5f, 1.0f)), 0);
  // The colours do not depend on what was found cached: each pixel alone gives the same.
  for (int k = 0; k < 3; ++k) {
    SampleCache fresh;
    clear_sample_cache(&fresh);
    const Vec3 c = supersample_pixel(s, &fresh, px[k][0], px[k][1], diagonal);
    EXPECT_EQ(std::memcmp(&c, &shared[k], sizeof c), 0) << k;
  }
  // Depth 3: a pixel's left edge has 7 lattice points; the right neighbour of a pixel split to
  // the bottom along its whole right edge finds all 7 (and its 2 left corners) cached.
  SampleCache deep;
  clear_sample_cache(&deep);
  std::vector<std::pair<float, float>> left_edge;
  auto ramp = [&left_edge](float fx, float fy) {
    if (fx == 11.0f) left_edge.emplace_back(fx, fy);
    // A parabola over row 5, v = (y - 5)^2: the centre of a square of side s lies s^2/4 below
    // its corners' mean and a quarter's corners span at least s^2, so at threshold 0.001
    // (0.004 at level 2) every square down to side 1/4 splits: both pixels reach depth 3.
    const float v = (fy - 5.0f) * (fy - 5.0f);
    return Vec3{v, v, v};
  };
  supersample_pixel(adaptive(3, 0.001f), &deep, 10, 5, ramp);
  const size_t on_edge = left_edge.size();
  EXPECT_EQ(on_edge, 2u + 7u);
  supersample_pixel(adaptive(3, 0.001f), &deep, 11, 5, ramp);
  EXPECT_EQ(left_edge.size(), on_edge);
}

TEST(Supersampling, AdaptiveLimitDoublesPerLevel) {
  // A parabola across pixel (0, 0), v = 4 (x - 1/2)^2: corners 1, centre 0, 1 from the
  // corners' mean: split at threshold 0.1, + 4 midpoints (top and bottom 0, left and right 1).
  // Each quarter's corners span 1 > 2 x 0.2 (the threshold doubled at level 1): a centre each,
  // v = 1/4, 1/4 from its corners' mean (1/2), more than 0.2: each splits again, + 4 midpoints
  // (a midpoint inside the pixel that two quarters share is traced by each: only samples on
  // pixel boundaries are cached). Their quarters' corners span at most 3/4, not more than
  // 2 x 0.4: no more centres. 5 + 4 + 4 x (1 + 4) = 29.
  // At threshold 0.15 the quarters' centres are 1/4 from their corners' mean, under 0.3 (the
  // threshold doubled): no second level, 5 + 4 + 4 = 13.
  for (const auto& [threshold, rays] : {std::pair<float, size_t>{0.1f, 29u}, std::pair<float, size_t>{0.15f, 13u}}) {
    SampleCache cache;
    clear_sample_cache(&cache);
    size_t n = 0;
    supersample_pixel(adaptive(2, threshold), &cache, 0, 0, [&n](float fx, float) {
      ++n;
      const float v = 4.0f * (fx - 0.5f) * (fx - 0.5f);
      return Vec3{v, v, v};
    });
    EXPECT_EQ(n, rays) << threshold;
  }
  EXPECT_EQ(kAdaptiveLevelScale, 2.0f);
}

TEST(Supersampling, SpecErrors) {
  EXPECT_EQ(supersample_spec_error(SupersampleSpec{}), nullptr);
  EXPECT_EQ(supersample_spec_error(uniform(16)), nullptr);
  EXPECT_STREQ(supersample_spec_error(uniform(0)), "uniform supersampling: n outside 1..16");
  EXPECT_STREQ(supersample_spec_error(uniform(17)), "uniform supersampling: n outside 1..16");
  EXPECT_EQ(supersample_spec_error(adaptive(4, 1.0f)), nullptr);
  EXPECT_STREQ(supersample_spec_error(adaptive(5, 0.1f)), "adaptive supersampling: depth outside 0..4");
  EXPECT_STREQ(supersample_spec_error(adaptive(2, -0.1f)), "adaptive supersampling: threshold outside 0..1");
  EXPECT_STREQ(supersample_spec_error(adaptive(2, __builtin_nanf(""))), "adaptive supersampling: threshold outside 0..1");
  EXPECT_STREQ(supersample_spec_error(SupersampleSpec{7, 1, 0.0f}), "unknown supersampling mode");
}

}  // namespace
}  // namespace cellrt::tracer
