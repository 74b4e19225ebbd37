// Nearest-hit and any-hit queries over a scene blob: brute force (`--accel none`, the
// thesis's Basic programs) and the KD-tree (its KD-tree programs). This is the code the SPU
// render program runs and the code the tests compare against brute force.
//
// Infinite planes have no bounds, so they are never in the tree: both modes test every plane
// for every ray, and the tree (or the sphere and triangle arrays) holds the spheres and the
// mesh triangles (leaf lists number them spheres first: kd_prim_is_sphere).
#pragma once

#include <stdint.h>

#include "tracer/shared/ray.h"
#include "tracer/shared/scene_view.h"
#include "tracer/shared/triangle.h"

namespace cellrt::tracer {

// Operation counts of a query, for rays-by-kind statistics and SPU cycle charging.
struct TraceWork {
  uint64_t sphere_tests = 0;
  uint64_t sphere_hits = 0;  // tests that returned a t in range
  uint64_t triangle_tests = 0;
  uint64_t triangle_hits = 0;
  uint64_t plane_tests = 0;
  uint64_t box_tests = 0;    // ray against the scene box (once per KD query)
  uint64_t node_steps = 0;   // interior nodes visited
  uint64_t leaf_visits = 0;
  uint64_t stack_pops = 0;
  // KD queries cut short because the traversal stack was full (a tree deeper than
  // kKdMaxTreeDepth: a damaged blob). Their answers are wrong; callers must treat a non-zero
  // count as an error (the SPU program stops with abort_program, PPE code throws).
  uint64_t stack_overflows = 0;
};

// The traversal stack never holds more entries than the depth of the node being visited (an
// entry is pushed only when stepping one level down, and a popped entry's node is one level
// below the node that pushed it), and entries are pushed only from interior nodes, so a tree
// of depth <= kKdStackSize cannot fill it. The builder caps the depth lower still; blobs
// deeper than kKdMaxTreeDepth are rejected by the blob builder and the SPU program, and
// kd_walk checks the bound anyway (TraceWork::stack_overflows) rather than trust the header.
constexpr uint32_t kKdStackSize = 64;
constexpr uint32_t kKdMaxTreeDepth = kKdStackSize - 4;

// Directions with a component this small are treated as parallel to that axis: the SPU has no
// infinity, so 1/d is never formed for them (decided explicitly, identically everywhere).
constexpr float kParallelEpsilon = 1e-30f;

// A hit in a leaf counts only if t <= the leaf's t_max, widened by this relative amount to
// absorb the rounding of t and of the split-plane distance. Widening cannot give a wrong
// answer: traversal continues until the next node starts beyond the best hit found.
constexpr float kLeafTMaxWiden = 1.0f / 1024.0f;

// Element i of a blob section, by a plain load from `local` (the section's LS copy, hoisted
// out of the loops by the caller: BlobArray::local()) or, when that is null, through the
// software cache. Hoisted, the walk's loads do not re-read the view after every cache call.
template <typename T>
inline T blob_at(const T* local, const BlobArray<T>& a, uint32_t i) {
  return local != nullptr ? local[i] : a[i];
}
// The same for a large element, by reference: the LS copy in place, or `*spare` filled from
// the cache (by value, a 32-byte sphere was copied to the stack and read back per test).
template <typename T>
inline const T& blob_ref(const T* local, const BlobArray<T>& a, uint32_t i, T* spare) {
  if (local != nullptr) return local[i];
  *spare = a[i];
  return *spare;
}

inline void test_planes(const SceneView& s, const Ray& ray, Hit* best, TraceWork* w) {
  for (uint32_t i = 0; i < s.plane_count; ++i) {
    ++w->plane_tests;
    const float t = intersect_plane(ray, s.planes[i], best->t);
    if (t != kNoHit && better_hit(t, kHitPlane, i, *best)) *best = Hit{t, kHitPlane, i};
  }
}

// One primitive of the tree's numbering (spheres, then triangles): its t in (0, t_max] or
// kNoHit, and its hit kind and index within its own section.
inline float intersect_tree_prim(const SceneView& s, const Ray& ray, const TriangleRay& tr, uint32_t prim,
                                 float t_max, uint32_t* kind, uint32_t* index, TraceWork* w) {
  if (kd_prim_is_sphere(prim, s.sphere_count)) {
    ++w->sphere_tests;
    *kind = kHitSphere;
    *index = prim;
    const float t = intersect_sphere(ray, s.spheres[prim], t_max);
    if (t != kNoHit) ++w->sphere_hits;
    return t;
  }
  ++w->triangle_tests;
  *kind = kHitTriangle;
  *index = prim - s.sphere_count;
  const float t = intersect_triangle(ray, tr, s.triangles[*index], t_max);
  if (t != kNoHit) ++w->triangle_hits;
  return t;
}

inline void test_triangles_brute(const SceneView& s, const Ray& ray, Hit* best, TraceWork* w) {
  if (s.triangle_count == 0) return;
  const TriangleRay tr = triangle_ray(ray);
  for (uint32_t i = 0; i < s.triangle_count; ++i) {
    ++w->triangle_tests;
    const float t = intersect_triangle(ray, tr, s.triangles[i], best->t);
    if (t == kNoHit) continue;
    ++w->triangle_hits;
    if (better_hit(t, kHitTriangle, i, *best)) *best = Hit{t, kHitTriangle, i};
  }
}

inline bool occluded_triangles_brute(const SceneView& s, const Ray& ray, float t_max, TraceWork* w) {
  if (s.triangle_count == 0) return false;
  const TriangleRay tr = triangle_ray(ray);
  for (uint32_t i = 0; i < s.triangle_count; ++i) {
    ++w->triangle_tests;
    if (intersect_triangle(ray, tr, s.triangles[i], t_max) != kNoHit) {
      ++w->triangle_hits;
      return true;
    }
  }
  return false;
}

__attribute__((noinline)) inline Hit nearest_hit_brute(const SceneView& s, const Ray& ray, TraceWork* w) {
  Hit best;
  test_planes(s, ray, &best, w);
  test_triangles_brute(s, ray, &best, w);
  const BlobSphere* const local_spheres = s.spheres.local();
  BlobSphere spare;  // a sphere read through the cache
  uint64_t sphere_hits = 0;
  for (uint32_t i = 0; i < s.sphere_count; ++i) {
    const float t = intersect_sphere(ray, blob_ref(local_spheres, s.spheres, i, &spare), best.t);
    if (t == kNoHit) continue;
    ++sphere_hits;
    if (better_hit(t, kHitSphere, i, best)) best = Hit{t, kHitSphere, i};
  }
  w->sphere_tests += s.sphere_count;
  w->sphere_hits += sphere_hits;
  return best;
}

// Ray against the box of the tree (slab test, far distance widened as in PBRT by
// 1 + 2 gamma(3)), given the ray's reciprocal direction (0 on an axis the ray is parallel to,
// |d| < kParallelEpsilon, as kd_walk forms it). Returns false when the ray misses it.
inline bool clip_to_scene_box(const BlobHeader& h, const float (&org)[3], const float (&inv_dir)[3], float* t_min,
                              float* t_max) {
  float t0 = 0.0f, t1 = kNoHit;
  constexpr float kWiden = 1.0f + 2.0f * (3.0f * 5.96046448e-08f) / (1.0f - 3.0f * 5.96046448e-08f);
  for (uint32_t a = 0; a < 3; ++a) {
    const float o = org[a];
    const float lo = component(h.bounds_min, a);
    const float hi = component(h.bounds_max, a);
    if (inv_dir[a] == 0.0f) {
      if (o < lo || o > hi) return false;
      continue;
    }
    const float inv = inv_dir[a];
    float tn = (lo - o) * inv;
    float tf = (hi - o) * inv;
    if (tn > tf) {
      const float tmp = tn;
      tn = tf;
      tf = tmp;
    }
    tf *= kWiden;
    if (tn > t0) t0 = tn;
    if (tf < t1) t1 = tf;
    if (t0 > t1) return false;
  }
  *t_min = t0;
  *t_max = t1;
  return true;
}

struct KdStackEntry {
  uint32_t node;
  float t_min;
  float t_max;
};

// Calls leaf(first_index, count, t_max_of_leaf) for the leaves along the ray, near to far;
// `leaf` returns the best t found so far (kNoHit if none). Traversal stops when the next node
// starts beyond that t, or when `leaf` returns a negative value (an any-hit query is done).
// If the stack is full when a node must be pushed (a tree deeper than the stack: only a
// damaged blob), the walk stops there and counts it in w->stack_overflows.
//
// The interior step is written as selects rather than a three-way branch on where the split
// plane lies (the children's order and the plane's position against [t_min, t_max] are close
// to random from node to node, so a branch there mispredicts often): the far child's entry is
// stored on every step and kept (top advanced) only when both children are visited. The
// counts are summed in locals and added to *w once.
template <typename LeafFn>
__attribute__((always_inline)) inline void kd_walk(const SceneView& s, const Ray& ray, float best_t, TraceWork* w, LeafFn&& leaf) {
  if (s.node_count == 0) return;
  ++w->box_tests;
  const float dir[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  const float org[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  float inv_dir[3];
  for (int a = 0; a < 3; ++a) inv_dir[a] = abs_f(dir[a]) < kParallelEpsilon ? 0.0f : 1.0f / dir[a];
  float t_min, t_max;
  if (!clip_to_scene_box(*s.header, org, inv_dir, &t_min, &t_max)) return;

  // One spare entry: the far child's entry is stored before the walk knows it is needed.
  KdStackEntry stack[kKdStackSize + 1];
  const KdNode* const local_nodes = s.nodes.local();
  uint32_t top = 0;
  uint32_t node_index = 0;
  uint64_t node_steps = 0, leaf_visits = 0, stack_pops = 0;
  // Everything left starts beyond the best hit (the stack is near to far): checked at the
  // root and after each pop only, since an interior step changes neither t_min nor best_t.
  if (t_min > best_t) return;
  for (;;) {
    const KdNode node = blob_at(local_nodes, s.nodes, node_index);
    if (__builtin_expect(!kd_is_leaf(node), 1)) {  // interior steps outnumber leaves
      ++node_steps;
      const uint32_t axis = kd_axis(node);
      const float split = kd_split(node);
      const uint32_t below = node_index + 1;
      const uint32_t above = kd_above_child(node);
      const float o = org[axis];
      // The hints lay the rare paths out of line: on the SPU a taken branch without a hint
      // costs an 18-cycle refill, and this test used to put one on every interior step.
      if (__builtin_expect(inv_dir[axis] == 0.0f, 0)) {
        // Parallel to the split plane: only the side holding the origin, both if on it.
        if (o < split) {
          node_index = below;
        } else if (o > split) {
          node_index = above;
        } else {
          if (top == kKdStackSize) {
            ++w->stack_overflows;
            break;
          }
          stack[top++] = KdStackEntry{above, t_min, t_max};
          node_index = below;
        }
        continue;
      }
      const float t_plane = (split - o) * inv_dir[axis];
      const bool below_first = (o < split) || (o == split && dir[axis] <= 0.0f);
      const uint32_t first = below_first ? below : above;
      const uint32_t second = below_first ? above : below;
      const bool first_only = t_plane > t_max || t_plane <= 0.0f;
      const bool second_only = !first_only && t_plane < t_min;
      const bool both = !first_only && !second_only;
      if (__builtin_expect(both && top == kKdStackSize, 0)) {
        ++w->stack_overflows;
        break;
      }
      stack[top] = KdStackEntry{second, t_plane, t_max};
      top += both ? 1u : 0u;
      node_index = second_only ? second : first;
      t_max = both ? t_plane : t_max;
      continue;
    }
    ++leaf_visits;
    best_t = leaf(kd_leaf_first(node), kd_leaf_count(node), t_max);
    if (best_t < 0.0f || top == 0) break;
    ++stack_pops;
    --top;
    node_index = stack[top].node;
    t_min = stack[top].t_min;
    t_max = stack[top].t_max;
    if (t_min > best_t) break;
  }
  w->node_steps += node_steps;
  w->leaf_visits += leaf_visits;
  w->stack_pops += stack_pops;
}

// The queries are out of line: shading calls them at several sites, and inlined there they
// would multiply the SPU program's image, which shares the LS with the scene.
__attribute__((noinline)) inline Hit nearest_hit_kdtree(const SceneView& s, const Ray& ray, TraceWork* w) {
  Hit best;
  test_planes(s, ray, &best, w);
  const TriangleRay tr = s.triangle_count != 0 ? triangle_ray(ray) : TriangleRay{};
  const uint32_t* const local_indices = s.indices.local();
  const BlobSphere* const local_spheres = s.spheres.local();
  BlobSphere spare;  // a sphere read through the cache
  // Sphere counts in registers, added to *w once (a store per test costs the walk).
  uint64_t sphere_tests = 0, sphere_hits = 0;
  kd_walk(s, ray, best.t, w, [&](uint32_t first, uint32_t count, float leaf_t_max) -> float {
    const float limit = leaf_t_max + leaf_t_max * kLeafTMaxWiden;
    for (uint32_t k = 0; k < count; ++k) {
      const uint32_t prim = blob_at(local_indices, s.indices, first + k);
      uint32_t kind = kHitSphere, i = prim;
      float t;
      if (kd_prim_is_sphere(prim, s.sphere_count)) {
        ++sphere_tests;
        t = intersect_sphere(ray, blob_ref(local_spheres, s.spheres, prim, &spare), best.t);
        if (t == kNoHit) continue;
        ++sphere_hits;
      } else {
        t = intersect_tree_prim(s, ray, tr, prim, best.t, &kind, &i, w);
        if (t == kNoHit) continue;
      }
      if (t <= limit && better_hit(t, kind, i, best)) best = Hit{t, kind, i};
    }
    return best.t;
  });
  w->sphere_tests += sphere_tests;
  w->sphere_hits += sphere_hits;
  return best;
}

// Any hit with t in (0, t_max]: shadow rays. Planes first (few and cheap), then spheres.
__attribute__((noinline)) inline bool occluded_brute(const SceneView& s, const Ray& ray, float t_max, TraceWork* w) {
  for (uint32_t i = 0; i < s.plane_count; ++i) {
    ++w->plane_tests;
    if (intersect_plane(ray, s.planes[i], t_max) != kNoHit) return true;
  }
  if (occluded_triangles_brute(s, ray, t_max, w)) return true;
  const BlobSphere* const local_spheres = s.spheres.local();
  BlobSphere spare;  // a sphere read through the cache
  for (uint32_t i = 0; i < s.sphere_count; ++i) {
    if (sphere_occludes(ray, blob_ref(local_spheres, s.spheres, i, &spare), t_max)) {
      w->sphere_tests += i + 1u;
      ++w->sphere_hits;
      return true;
    }
  }
  w->sphere_tests += s.sphere_count;
  return false;
}

__attribute__((noinline)) inline bool occluded_kdtree(const SceneView& s, const Ray& ray, float t_max, TraceWork* w) {
  for (uint32_t i = 0; i < s.plane_count; ++i) {
    ++w->plane_tests;
    if (intersect_plane(ray, s.planes[i], t_max) != kNoHit) return true;
  }
  bool found = false;
  const TriangleRay tr = s.triangle_count != 0 ? triangle_ray(ray) : TriangleRay{};
  const uint32_t* const local_indices = s.indices.local();
  const BlobSphere* const local_spheres = s.spheres.local();
  BlobSphere spare;  // a sphere read through the cache
  uint64_t sphere_tests = 0, sphere_hits = 0;
  kd_walk(s, ray, t_max, w, [&](uint32_t first, uint32_t count, float) -> float {
    for (uint32_t k = 0; k < count; ++k) {
      const uint32_t prim = blob_at(local_indices, s.indices, first + k);
      if (kd_prim_is_sphere(prim, s.sphere_count)) {
        ++sphere_tests;
        // Any hit: sphere_occludes answers intersect_sphere(...) != kNoHit with fewer operations.
        if (!sphere_occludes(ray, blob_ref(local_spheres, s.spheres, prim, &spare), t_max)) continue;
        ++sphere_hits;
        found = true;
        return -1.0f;
      }
      uint32_t kind, i;
      if (intersect_tree_prim(s, ray, tr, prim, t_max, &kind, &i, w) != kNoHit) {
        found = true;
        return -1.0f;
      }
    }
    return t_max;
  });
  w->sphere_tests += sphere_tests;
  w->sphere_hits += sphere_hits;
  return found;
}

inline Hit nearest_hit(const SceneView& s, const Ray& ray, uint32_t accel, TraceWork* w) {
  return accel == kAccelKdTree ? nearest_hit_kdtree(s, ray, w) : nearest_hit_brute(s, ray, w);
}
inline bool occluded(const SceneView& s, const Ray& ray, float t_max, uint32_t accel, TraceWork* w) {
  return accel == kAccelKdTree ? occluded_kdtree(s, ray, t_max, w) : occluded_brute(s, ray, t_max, w);
}

}  // namespace cellrt::tracer
