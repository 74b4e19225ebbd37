// The single-ray kernel's shortcuts give the full computation's answers bit for bit: the
// sphere test's early out (a sphere behind an outside origin) and the any-hit sphere_occludes
// (no division when q is a root). The reference routine below is the test as it was before
// the early out: a second copy on purpose, the oracle the shortcuts are checked against.
#include <gtest/gtest.h>

#include <random>

#include "tracer/shared/ray.h"

namespace cellrt::tracer {
namespace {

// intersect_sphere without the early out.
float reference_sphere(const Ray& ray, const BlobSphere& s, float t_max) {
  const Vec3 f = ray.origin - s.center;
  const float b = dot(f, ray.dir);
  const Vec3 l = f - ray.dir * b;
  const float r2 = s.radius * s.radius;
  const float disc = r2 - dot(l, l);
  if (disc < 0.0f) return kNoHit;
  const float c = dot(f, f) - r2;
  const float root = __builtin_sqrtf(disc);
  const float q = b >= 0.0f ? -(b + root) : -(b - root);
  if (q == 0.0f) return kNoHit;
  float t0 = c / q;
  float t1 = q;
  if (t0 > t1) {
    const float tmp = t0;
    t0 = t1;
    t1 = tmp;
  }
  if (t0 > 0.0f && t0 <= t_max) return t0;
  if (t1 > 0.0f && t1 <= t_max) return t1;
  return kNoHit;
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (;;) {
    const Vec3 v{n(rng), n(rng), n(rng)};
    if (dot(v, v) > 1e-6f) return normalize(v);
  }
}

TEST(KernelShortcut, SphereAnswersAreTheFullComputationsBitForBit) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> coord(-10.0f, 10.0f), radius(0.01f, 3.0f), reach(0.0f, 30.0f);
  uint64_t behind_outside = 0, hits = 0;
  for (int i = 0; i < 200000; ++i) {
    const BlobSphere s{{coord(rng), coord(rng), coord(rng)}, radius(rng), 0, {0, 0, 0}};
    Ray ray;
    if (i % 2 == 0) {
      ray = Ray{{coord(rng), coord(rng), coord(rng)}, random_unit(rng)};
    } else {
      // A secondary ray: from the sphere's surface, offset as shading offsets it, leaving
      // into either side (the case the early out is for, and the grazing ones).
      const Vec3 n = random_unit(rng);
      const Vec3 p = s.center + n * s.radius;
      ray = Ray{offset_ray_origin(p, n, surface_error_bound(p, n, s.radius)), random_unit(rng)};
    }
    const float t_max = i % 3 == 0 ? kNoHit : reach(rng);
    const float want = reference_sphere(ray, s, t_max);
    EXPECT_EQ(float_bits(intersect_sphere(ray, s, t_max)), float_bits(want)) << "case " << i;
    EXPECT_EQ(sphere_occludes(ray, s, t_max), want != kNoHit) << "case " << i;
    const Vec3 f = ray.origin - s.center;
    if (dot(f, f) - s.radius * s.radius > 0.0f && dot(f, ray.dir) >= 0.0f) ++behind_outside;
    if (want != kNoHit) ++hits;
  }
  // The shortcuts were taken often: the comparison covered them.
  EXPECT_GT(behind_outside, 50000u);
  EXPECT_GT(hits, 10000u);
}

}  // namespace
}  // namespace cellrt::tracer
