// What any refinement criterion could at best achieve (bench/error_vs_time_bench.cpp,
// --oracle): each pixel may be estimated by uniform n x n supersampling, n in a ladder (1, 2,
// 3, 4, 6, 8: the double reference renderer at those n, the same positions as the SPU
// program's uniform mode), for n^2 rays. An oracle that knows every pixel's error at every n
// against the reference gives rays to the pixels where they cut the most squared error per ray
// (the greedy over each pixel's lower convex hull of (rays, error): the optimum of the
// fractional problem, so within one pixel's step of the best allocation) until the image's
// RMSE is at most a target, then further until its SSIM is at least another. No real criterion
// knows the errors, and every ray costs the same here (at edges they cost more), so its rays
// per pixel bound from below what a per-pixel choice of sample counts needs to reach a
// quality. (It does not bound sample placements within a pixel other than a grid.)
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tracer/image.h"
#include "tracer/image_metrics.h"

namespace cellrt::bench {

struct OracleResult {
  double rays_per_pixel = 0;  // the rays of the allocation, per pixel
  double rmse = 0;
  double ssim = 0;
  bool reached = false;       // false: even 16 x 16 everywhere does not reach the target
  double share_above_1 = 0;   // fraction of pixels given more than one ray
  double share_above_4 = 0;   // ... more than 2 x 2 (3 x 3 or more)
};

class SampleAllocationOracle {
 public:
  static constexpr uint32_t kLevels = 6;
  static constexpr uint32_t kSides[kLevels] = {1, 2, 3, 4, 6, 8};

  // `render(n)`: the double reference at n x n samples per pixel.
  template <class Render>
  SampleAllocationOracle(const tracer::Image& reference, Render&& render) : reference_(reference) {
    for (uint32_t n : kSides) estimate_.push_back(render(n));
  }

  const tracer::Image& reference() const { return reference_; }
  // Every pixel at n x n (n in kSides).
  const tracer::Image& uniform(uint32_t n) const { return estimate_[level_of(n)]; }

  // The fewest rays (as above) for RMSE <= rmse_target and SSIM >= ssim_target.
  OracleResult allocate(double rmse_target, double ssim_target) const {
    const size_t pixels = size_t(reference_.width) * reference_.height;
    struct Step {
      double gain;  // squared error removed per added ray
      uint32_t pixel, level, rays;
      double error_drop;
    };
    std::vector<Step> steps;
    std::vector<std::array<double, kLevels>> err(pixels);
    for (uint32_t p = 0; p < pixels; ++p) {
      for (uint32_t k = 0; k < kLevels; ++k) {
        double e = 0;
        for (int c = 0; c < 3; ++c) {
          const double d = double(estimate_[k].rgb[p * 3 + c]) - double(reference_.rgb[p * 3 + c]);
          e += d * d;
        }
        err[p][k] = e;
      }
      // The lower convex hull from level 0: at each point the next level with the steepest
      // drop per ray.
      for (uint32_t k = 0; k + 1 < kLevels;) {
        uint32_t best = k + 1;
        double best_gain = -1;
        for (uint32_t m = k + 1; m < kLevels; ++m) {
          const double g = (err[p][k] - err[p][m]) / double(rays(m) - rays(k));
          if (g > best_gain) best_gain = g, best = m;
        }
        if (best_gain <= 0) break;
        steps.push_back({best_gain, p, best, rays(best) - rays(k), err[p][k] - err[p][best]});
        k = best;
      }
    }
    // Steepest first; a pixel's own steps come out in its hull order (their gains fall).
    std::stable_sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.gain > b.gain; });
    double total = 0;
    for (uint32_t p = 0; p < pixels; ++p) total += err[p][0];
    const double target_sum = rmse_target * rmse_target * 3.0 * double(pixels);
    size_t rmse_prefix = 0;
    while (rmse_prefix < steps.size() && total > target_sum) total -= steps[rmse_prefix++].error_drop;
    // Then the shortest prefix that also meets SSIM, by bisection over the prefix length (SSIM
    // rises with the prefix in practice; checked at the result).
    auto ssim_of = [&](size_t prefix) { return tracer::image_ssim(image_of(steps, prefix), reference_); };
    size_t lo = rmse_prefix, hi = steps.size();
    if (ssim_of(lo) < ssim_target) {
      while (hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        if (ssim_of(mid) >= ssim_target) hi = mid;
        else lo = mid;
      }
      lo = hi;
    }
    OracleResult r;
    const tracer::Image im = image_of(steps, lo);
    r.rmse = tracer::image_rmse(im, reference_);
    r.ssim = tracer::image_ssim(im, reference_);
    r.reached = r.rmse <= rmse_target * (1 + 1e-9) && r.ssim >= ssim_target;
    std::vector<uint32_t> level(pixels, 0);
    for (size_t i = 0; i < lo; ++i) level[steps[i].pixel] = steps[i].level;
    double total_rays = 0;
    for (uint32_t p = 0; p < pixels; ++p) {
      total_rays += rays(level[p]);
      r.share_above_1 += level[p] >= 1 ? 1 : 0;
      r.share_above_4 += level[p] >= 2 ? 1 : 0;  // kSides[2] = 3
    }
    r.rays_per_pixel = total_rays / double(pixels);
    r.share_above_1 /= double(pixels);
    r.share_above_4 /= double(pixels);
    return r;
  }

 private:
  static uint32_t rays(uint32_t level) { return kSides[level] * kSides[level]; }
  static uint32_t level_of(uint32_t n) {
    uint32_t k = 0;
    while (kSides[k] < n && k + 1 < kLevels) ++k;
    return k;
  }

  template <class Steps>
  tracer::Image image_of(const Steps& steps, size_t prefix) const {
    const size_t pixels = size_t(reference_.width) * reference_.height;
    std::vector<uint32_t> level(pixels, 0);
    for (size_t i = 0; i < prefix; ++i) level[steps[i].pixel] = steps[i].level;
    tracer::Image im(reference_.width, reference_.height);
    for (size_t p = 0; p < pixels; ++p)
      for (int c = 0; c < 3; ++c) im.rgb[p * 3 + c] = estimate_[level[p]].rgb[p * 3 + c];
    return im;
  }

  tracer::Image reference_;
  std::vector<tracer::Image> estimate_;
};

}  // namespace cellrt::bench
