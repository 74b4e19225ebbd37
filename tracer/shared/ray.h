// Rays, hits and the robust primitive intersection routines shared by the PPE and the SPU.
#pragma once

#include <stdint.h>

#include "tracer/shared/blob_layout.h"
#include "tracer/shared/vec3.h"

namespace cellrt::tracer {

struct Ray {
  Vec3 origin;
  Vec3 dir;  // unit length
};

// Hit kinds. `key` orders hits of equal t so that every search (brute force, KD-tree) picks
// the same one: spheres before triangles before planes, then by index.
constexpr uint32_t kHitNone = 0u;
constexpr uint32_t kHitSphere = 1u;
constexpr uint32_t kHitPlane = 2u;
constexpr uint32_t kHitTriangle = 3u;
inline uint32_t hit_key(uint32_t kind, uint32_t index) {
  return (kind == kHitPlane ? 0x80000000u : (kind == kHitTriangle ? 0x40000000u : 0u)) | index;
}
constexpr float kNoHit = 3.0e38f;  // t of "no hit yet" (the SPU has no infinity)

struct Hit {
  float t = kNoHit;
  uint32_t kind = kHitNone;
  uint32_t index = 0;
  uint32_t key() const { return hit_key(kind, index); }
  bool hit() const { return kind != kHitNone; }
};

// True when (t, kind, index) is a better hit than `best`: nearer, or as near with a lower key.
inline bool better_hit(float t, uint32_t kind, uint32_t index, const Hit& best) {
  if (t < best.t) return true;
  if (t > best.t || !best.hit()) return false;
  return hit_key(kind, index) < best.key();
}

// Ray/sphere, Ray Tracing Gems ch. 7 (Haines et al.): the discriminant through the closest
// point, r^2 - |f - (f.d) d|^2 with f = o - c, and the stable roots q = -(b + sign(b) sqrt),
// t0 = c/q, t1 = q/a (a = 1 for a unit direction). Returns the nearest root in (0, t_max],
// or kNoHit.
//
// Early out, before the discriminant's square root and the division, for a sphere behind an
// origin outside it (c > 0 and b >= 0: the common case for a secondary ray and the sphere it
// leaves). It is exact for the computed values, not only in exact arithmetic: b >= 0 makes
// q = -(b + root) <= 0, so t1 = q is no root in (0, t_max] and neither is t0 = c/q (c > 0
// over q < 0; q == 0 is no hit anyway). So the answer is the full computation's, bit for bit.
inline float intersect_sphere(const Ray& ray, const BlobSphere& s, float t_max) {
  const Vec3 f = ray.origin - s.center;
  const float b = dot(f, ray.dir);           // half the textbook b
  const float r2 = s.radius * s.radius;
  const float c = dot(f, f) - r2;
  if (c > 0.0f && b >= 0.0f) return kNoHit;  // behind an outside origin (see above)
  const Vec3 l = f - ray.dir * b;            // closest point relative to the centre
  const float disc = r2 - dot(l, l);
  if (disc < 0.0f) return kNoHit;
  const float root = __builtin_sqrtf(disc);
  const float q = b >= 0.0f ? -(b + root) : -(b - root);
  if (q == 0.0f) return kNoHit;              // origin on the surface, tangent: t = 0 only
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

// intersect_sphere(ray, s, t_max) != kNoHit, for any-hit (shadow) queries, with the same
// float operations, so the same answer: a root in (0, t_max] exists when q is one (then the
// division c/q is not needed), else when c/q is one. Which of the two is nearer does not
// matter here.
inline bool sphere_occludes(const Ray& ray, const BlobSphere& s, float t_max) {
  const Vec3 f = ray.origin - s.center;
  const float b = dot(f, ray.dir);
  const float r2 = s.radius * s.radius;
  const float c = dot(f, f) - r2;
  if (c > 0.0f && b >= 0.0f) return false;
  const Vec3 l = f - ray.dir * b;
  const float disc = r2 - dot(l, l);
  if (disc < 0.0f) return false;
  const float root = __builtin_sqrtf(disc);
  const float q = b >= 0.0f ? -(b + root) : -(b - root);
  if (q == 0.0f) return false;
  if (q > 0.0f && q <= t_max) return true;
  const float t0 = c / q;
  return t0 > 0.0f && t0 <= t_max;
}

// Ray/plane. A ray parallel to the plane (d.n == 0) never hits it, even when it lies in it.
// (A sign test before the division, which should skip it exactly when t <= 0, gave no
// measurable gain natively and changed the ppc64 build's images at scales 1e-4 and 1e-2: left out.)
inline float intersect_plane(const Ray& ray, const BlobPlane& p, float t_max) {
  const float denom = dot(p.normal, ray.dir);
  if (denom == 0.0f) return kNoHit;
  const float t = (p.offset - dot(p.normal, ray.origin)) / denom;
  if (t > 0.0f && t <= t_max) return t;
  return kNoHit;
}

// gamma(n) = n u / (1 - n u), u = 2^-24 (the unit roundoff of float): the bound on the relative
// error of n chained float operations (Higham; PBRT 3.9).
constexpr float kUnitRoundoff = 5.96046448e-08f;
constexpr float float_gamma(int n) { return float(n) * kUnitRoundoff / (1.0f - float(n) * kUnitRoundoff); }

// The float after `v` in the direction of `sign` (one ulp outward), by its bit pattern: no
// libm nextafter on the SPU. +0 and -0 step to the smallest normal, since the SPU flushes
// denormals to zero.
inline float step_ulp(float v, float sign) {
  if (sign == 0.0f) return v;
  if (v == 0.0f) return sign > 0.0f ? 1.17549435e-38f : -1.17549435e-38f;
  int32_t bits;
  __builtin_memcpy(&bits, &v, sizeof bits);
  bits += ((v > 0.0f) == (sign > 0.0f)) ? 1 : -1;  // away from zero if same sign, else towards
  float out;
  __builtin_memcpy(&out, &bits, sizeof out);
  return out;
}

// A secondary ray's origin: the surface point `p` moved off the surface along `n` (pointing to
// the side the new ray leaves into) by `error`, a bound on how far the computed p may lie from
// the true surface, then one more ulp outward per component for the rounding of that addition
// (PBRT's offsetRayOrigin idea). The bound grows with the hit's magnitude instead of being a
// fixed epsilon or a fixed count of 256 ulps: at 1e5 from the origin, 256 ulps are 2 units,
// enough to lift a shadow ray's start out of a neighbouring sphere.
inline Vec3 offset_ray_origin(Vec3 p, Vec3 n, float error) {
  const Vec3 o = p + n * error;
  return Vec3{step_ulp(o.x, n.x), step_ulp(o.y, n.y), step_ulp(o.z, n.z)};
}

// The error bound of a point p = c + r n_hat computed in float and projected onto a sphere (or
// p projected onto a plane with offset `extent`): each component is a few roundings of values
// no larger than |c| + r, so gamma(6) (|p| + extent) along the unit normal n, summed over the
// normal's components, bounds the distance to the surface (a component's error weighs |n_i|).
// The floor keeps the offset a normal float at the origin (the SPU has no denormals).
inline float surface_error_bound(Vec3 p, Vec3 n, float extent) {
  const float e = float_gamma(6) * (abs_f(n.x) * abs_f(p.x) + abs_f(n.y) * abs_f(p.y) + abs_f(n.z) * abs_f(p.z) +
                                    extent);
  return max_f(e, 1e-30f);
}

}  // namespace cellrt::tracer
