// 4-wide ray packets for coherent primary rays (a 2x2 pixel quad, or 4 pixels of one row):
// the nearest hit of four rays found by one walk of the KD-tree (or one pass over the spheres)
// with the 4-wide vector type (tracer/shared/float4.h), branch-light: per-lane decisions are
// masks and selects; a branch is taken only on a whole-packet decision (any lane, all lanes).
//
// Each lane's answer is bit-identical to the single-ray query (tracer/shared/traverse.h), and
// so are the operation counts: every lane computes the single ray's float operations in the
// same order, takes the same children with the same (t_min, t_max) intervals and is active in
// exactly the nodes and leaves its single ray visits (a lane leaves the walk where its ray
// would stop, t_min > best t), and the counts add the active lanes. So an image rendered with
// packets equals the single-ray image, on every backend, and the counters equal the PPE's
// single-ray counts (tests/tracer/packet_test.cpp, machine_render_test.cpp).
//
// Packets are used only when they share the ray order at every split: a common origin (every
// primary ray starts at the eye) and, per axis, one direction sign and no direction component
// below kParallelEpsilon in any lane; otherwise the lanes are traced as single rays. The
// primary hits are shaded together so that their shadow rays towards each light go as one
// shadow packet (tracer/shared/shadow_packet.h); reflection rays are single rays.
#pragma once

#include <stdint.h>

#include "tracer/shared/packet_rays.h"
#include "tracer/shared/shadow_packet.h"

namespace cellrt::tracer {

// True when one packet walk gives every lane its single ray's answer (see the file comment).
inline bool packet_is_coherent(const RayPacket& p) {
  const Vec3 o = p.rays[0].origin;
  for (int i = 1; i < 4; ++i)
    if (p.rays[i].origin.x != o.x || p.rays[i].origin.y != o.y || p.rays[i].origin.z != o.z) return false;
  const Float4 eps = Float4::splat(kParallelEpsilon);
  const Float4 zero = Float4::splat(0.0f);
  const Float4 d[3] = {p.dx, p.dy, p.dz};
  for (int a = 0; a < 3; ++a) {
    if (any(cmplt(abs4(d[a]), eps))) return false;
    const uint32_t positive = bits(cmpgt(d[a], zero));
    if (positive != 0u && positive != 15u) return false;
  }
  return true;
}

// The nearest hit of each lane: t (kNoHit if none), kind, index and the tie-break key
// (Hit::key: spheres before planes, then by index).
struct PacketHit {
  Float4 t = Float4::splat(kNoHit);
  UInt4 kind = UInt4::splat(kHitNone);
  UInt4 index = UInt4::splat(0u);
  UInt4 key = UInt4::splat(0u);
  Hit lane(int i) const { return Hit{t.lane(i), kind.lane(i), index.lane(i)}; }
};

// better_hit (ray.h) per lane: nearer, or as near with a lower key than a real best hit.
inline Mask4 packet_better(Float4 t, uint32_t key, const PacketHit& best) {
  const UInt4 k = UInt4::splat(key);
  const Mask4 best_is_hit = ~cmpeq(best.kind, UInt4::splat(kHitNone));
  return cmplt(t, best.t) | (cmpeq(t, best.t) & best_is_hit & cmplt(k, best.key));
}

inline void packet_take(Mask4 take, Float4 t, uint32_t kind, uint32_t index, PacketHit* best) {
  const uint32_t key = hit_key(kind, index);
  best->t = select(take, t, best->t);
  best->kind = select(take, UInt4::splat(kind), best->kind);
  best->index = select(take, UInt4::splat(index), best->index);
  best->key = select(take, UInt4::splat(key), best->key);
}

inline void packet_test_planes(const SceneView& s, const RayPacket& p, PacketHit* best, TraceWork* w) {
  const Float4 no_hit = Float4::splat(kNoHit);
  for (uint32_t i = 0; i < s.plane_count; ++i) {
    w->plane_tests += 4;
    const Float4 t = packet_intersect_plane(p, s.planes[i], best->t);
    packet_take(~cmpeq(t, no_hit) & packet_better(t, hit_key(kHitPlane, i), *best), t, kHitPlane, i, best);
  }
}

// The one place a packet meets a leaf's primitives (so a second primitive kind, triangles,
// is added here): the lanes in `active` test primitives (*indices)[first .. first+count) and keep
// hits no farther than their leaf's t_max (widened as in nearest_hit_kdtree). With no tree,
// brute force passes every sphere as one "leaf" with an unbounded limit.
// A triangle (tree primitive `prim`, after the spheres) is tested lane by lane with the
// single-ray code (intersect_tree_prim), in the leaf's order, so its answers and counts are
// the single ray's too; the 4-wide triangle test is still to come.
// Out of line (as trace_path, whitted.h): inlined into every unrolled lane and call site
// it grew the checked build's image by kilobytes the scene needs in LS.
__attribute__((noinline)) inline void packet_intersect_triangle_lanes(const SceneView& s, const RayPacket& p, uint32_t prim, Float4 limit,
                                            Mask4 active, PacketHit* best, TraceWork* w) {
  for (int lane = 0; lane < 4; ++lane) {
    if (!active.lane(lane)) continue;
    const Ray& ray = p.rays[lane];
    const Hit lane_best = best->lane(lane);
    uint32_t kind, index;
    const float t = intersect_tree_prim(s, ray, triangle_ray(ray), prim, lane_best.t, &kind, &index, w);
    if (t != kNoHit && t <= limit.lane(lane) && better_hit(t, kind, index, lane_best))
      packet_take(Mask4::from_bits(1u << lane), Float4::splat(t), kind, index, best);
  }
}

inline void packet_intersect_leaf(const SceneView& s, const RayPacket& p, const BlobArray<uint32_t>* indices, uint32_t first,
                                  uint32_t count, Float4 limit, Mask4 active, PacketHit* best, TraceWork* w) {
  const Float4 no_hit = Float4::splat(kNoHit);
  const uint32_t lanes = active_lanes(active);
  const BlobSphere* const local_spheres = s.spheres.local();
  BlobSphere spare;  // a sphere read through the cache
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t i = indices ? (*indices)[first + k] : first + k;
    if (!kd_prim_is_sphere(i, s.sphere_count)) {
      packet_intersect_triangle_lanes(s, p, i, limit, active, best, w);
      continue;
    }
    w->sphere_tests += lanes;
    const Float4 t = packet_intersect_sphere(p, blob_ref(local_spheres, s.spheres, i, &spare), best->t);
    const Mask4 found = active & ~cmpeq(t, no_hit);
    w->sphere_hits += active_lanes(found);
    packet_take(found & cmple(t, limit) & packet_better(t, i, *best), t, kHitSphere, i, best);
  }
}

inline PacketHit packet_nearest_hit_brute(const SceneView& s, const RayPacket& p, TraceWork* w) {
  PacketHit best;
  packet_test_planes(s, p, &best, w);
  // Triangles after the planes and before the spheres, as nearest_hit_brute, lane by lane.
  for (int lane = 0; lane < 4 && s.triangle_count != 0; ++lane) {
    Hit h = best.lane(lane);
    test_triangles_brute(s, p.rays[lane], &h, w);
    if (h.hit()) packet_take(Mask4::from_bits(1u << lane), Float4::splat(h.t), h.kind, h.index, &best);
  }
  packet_intersect_leaf(s, p, nullptr, 0, s.sphere_count, Float4::splat(kNoHit), Mask4::all_lanes(), &best, w);
  return best;
}

struct PacketStackEntry {
  Float4 t_min;
  Float4 t_max;
  Mask4 active;
  uint32_t node;
};

// kd_walk and nearest_hit_kdtree (traverse.h) for a coherent packet (packet_is_coherent).
__attribute__((noinline)) inline PacketHit packet_nearest_hit_kdtree(const SceneView& s, const RayPacket& p, TraceWork* w) {
  PacketHit best;
  packet_test_planes(s, p, &best, w);
  if (s.node_count == 0) return best;
  w->box_tests += 4;
  const Float4 one = Float4::splat(1.0f);
  const Float4 org[3] = {p.ox, p.oy, p.oz};
  const Float4 inv_dir[3] = {one / p.dx, one / p.dy, one / p.dz};
  Float4 t_min, t_max;
  Mask4 active = packet_clip_to_scene_box(*s.header, org, inv_dir, &t_min, &t_max);
  // The common origin and direction signs: the near child is the same for every lane.
  const float o[3] = {p.rays[0].origin.x, p.rays[0].origin.y, p.rays[0].origin.z};
  const bool dir_positive[3] = {p.rays[0].dir.x > 0.0f, p.rays[0].dir.y > 0.0f, p.rays[0].dir.z > 0.0f};
  const Float4 zero = Float4::splat(0.0f);

  PacketStackEntry stack[kKdStackSize];
  uint32_t top = 0;
  uint32_t node_index = 0;
  for (;;) {
    active = active & cmple(t_min, best.t);  // a lane whose ray would stop here drops out
    if (any(active)) {
      const KdNode& node = s.nodes[node_index];
      if (!kd_is_leaf(node)) {
        w->node_steps += active_lanes(active);
        const uint32_t axis = kd_axis(node);
        const float split = kd_split(node);
        const uint32_t below = node_index + 1;
        const uint32_t above = kd_above_child(node);
        const Float4 t_plane = Float4::splat(split - o[axis]) * inv_dir[axis];
        const bool below_first = (o[axis] < split) || (o[axis] == split && !dir_positive[axis]);
        const uint32_t first = below_first ? below : above;
        const uint32_t second = below_first ? above : below;
        const Mask4 first_only = cmpgt(t_plane, t_max) | cmple(t_plane, zero);
        const Mask4 second_only = andnot(cmplt(t_plane, t_min), first_only);
        const Mask4 both = ~(first_only | second_only);
        const Mask4 to_first = andnot(active, second_only);
        const Mask4 to_second = andnot(active, first_only);
        if (!any(to_first)) {
          node_index = second;
          active = to_second;
          t_min = select(both, t_plane, t_min);
          continue;
        }
        if (any(to_second)) {
          if (top == kKdStackSize) {
            ++w->stack_overflows;
            return best;
          }
          stack[top++] = PacketStackEntry{select(both, t_plane, t_min), t_max, to_second, second};
        }
        node_index = first;
        active = to_first;
        t_max = select(both, t_plane, t_max);
        continue;
      }
      w->leaf_visits += active_lanes(active);
      const Float4 limit = t_max + t_max * Float4::splat(kLeafTMaxWiden);
      packet_intersect_leaf(s, p, &s.indices, kd_leaf_first(node), kd_leaf_count(node), limit, active, &best, w);
    }
    if (top == 0) return best;
    ++w->stack_pops;
    --top;
    node_index = stack[top].node;
    t_min = stack[top].t_min;
    t_max = stack[top].t_max;
    active = stack[top].active;
  }
}

inline PacketHit packet_nearest_hit(const SceneView& s, const RayPacket& p, uint32_t accel, TraceWork* w) {
  return accel == kAccelKdTree ? packet_nearest_hit_kdtree(s, p, w) : packet_nearest_hit_brute(s, p, w);
}

// The shadow rays of up to four surface points towards one light (lane i: from surface[i]
// along samples[i], in the lanes of `lanes`): the lanes they find occluded, as occluded_kdtree
// finds them one by one. One shadow packet when two or more lanes need a ray and they share
// the direction signs (shadow_packet_is_coherent), else single rays. Out of line: called for
// every light of every packet, inlined it would grow the program image by its walk per call.
__attribute__((noinline)) inline Mask4 occluded4(const SceneView& s, const SurfaceHit (&surface)[4],
                                                 const LightSample (&samples)[4], uint32_t lanes, TraceWork* w) {
  if (lanes == 0u) return Mask4::none();
  if ((lanes & (lanes - 1u)) != 0u) {
    // Lanes without a shadow ray carry a copy of the lowest lane's ray (never traced or
    // counted), so that every lane of the packet holds finite values.
    const int lead = static_cast<int>(__builtin_ctz(lanes));
    Ray rays[4];
    float t_max[4];
    #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
    for (int i = 0; i < 4; ++i) {
      const int k = ((lanes >> i) & 1u) != 0u ? i : lead;
      rays[i] = Ray{surface[k].origin, samples[k].l};
      t_max[i] = samples[k].t_max;
    }
    const RayPacket p = make_packet(rays);
    const Mask4 m = Mask4::from_bits(lanes);
    if (shadow_packet_is_coherent(p, m)) return packet_occluded_kdtree(s, p, m, Float4::load(t_max), w);
  }
  uint32_t occluded_bits = 0;
  #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
  for (int i = 0; i < 4; ++i)
    if (((lanes >> i) & 1u) != 0u && occluded_kdtree(s, Ray{surface[i].origin, samples[i].l}, samples[i].t_max, w))
      occluded_bits |= 1u << i;
  return Mask4::from_bits(occluded_bits);
}

// shade_path (whitted.h) for the four primary rays of a packet and their nearest hits: the
// primary hits are shaded together so that their shadow rays towards each light go as one
// shadow packet (occluded4); each lane computes shade_path's float operations in its order,
// so its colour and counts are the single ray's. The reflection rays after them are single.
__attribute__((noinline)) inline void shade_primary_hits4(const SceneView& s, const Ray (&rays)[4], const PacketHit& hit,
                                                          uint32_t max_depth, PixelWork* w, Vec3 (&out)[4]) {
  const BlobHeader& h = *s.header;
  Hit hits[4];
  SurfaceHit surface[4];
  Vec3 local[4];
  uint32_t shaded = 0;  // lanes whose primary ray hit something
  #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
  for (int i = 0; i < 4; ++i) {
    hits[i] = hit.lane(i);
    if (!hits[i].hit()) {
      out[i] = Vec3{0.0f, 0.0f, 0.0f} + h.background * 1.0f;
      continue;
    }
    shaded |= 1u << i;
    ++w->shaded_hits;
    surface[i] = surface_at(s, rays[i], hits[i]);
    local[i] = mul(h.ambient, s.materials[surface[i].material].colour);
  }
  if (shaded == 0u) return;
  for (uint32_t li = 0; li < s.light_count; ++li) {
    const BlobLight& light = s.lights[li];
    LightSample samples[4];
    uint32_t lanes = 0;  // lanes that need a shadow ray towards this light
    #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
    for (int i = 0; i < 4; ++i) {
      if (((shaded >> i) & 1u) == 0u) continue;
      ++w->light_samples;
      if (!light_sample(light, surface[i], &samples[i])) continue;
      ++w->shadow_rays;
      lanes |= 1u << i;
    }
    const uint32_t lit = lanes & ~bits(occluded4(s, surface, samples, lanes, &w->trace));
    #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
    for (int i = 0; i < 4; ++i) {
      if (((lit >> i) & 1u) == 0u) continue;
      ++w->lit_samples;
      local[i] = add_lit_sample(local[i], s.materials[surface[i].material], light, surface[i], samples[i], rays[i].dir);
    }
  }
  const KernelQueries q{s, kAccelKdTree};
  #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
  for (int i = 0; i < 4; ++i) {
    if (((shaded >> i) & 1u) == 0u) continue;
    const Vec3 colour = Vec3{0.0f, 0.0f, 0.0f} + local[i] * 1.0f;
    const BlobMaterial& m = s.materials[surface[i].material];
    if (0u >= max_depth || m.reflection <= 0.0f) {
      out[i] = colour;
      continue;
    }
    ++w->reflection_rays;
    const Ray reflected{surface[i].origin, reflected_dir(rays[i].dir, surface[i].n)};
    out[i] = shade_path_from(s, q, reflected, q.nearest(reflected, &w->trace), colour, 1.0f * m.reflection, 1,
                             max_depth, w);
  }
}

// The colours of four pixels (xs[i], ys[i]): one packet for their primary rays when it is
// coherent, else four single rays; shading and everything after the primary hit per lane.
__attribute__((noinline)) inline void trace_pixels4(const SceneView& s, const PixelCamera& cam, const uint32_t (&xs)[4],
                          const uint32_t (&ys)[4], uint32_t max_depth, uint32_t accel, PixelWork* w, Vec3 (&out)[4]) {
  Ray rays[4];
  #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
  for (int i = 0; i < 4; ++i) rays[i] = primary_ray(cam, xs[i], ys[i]);
  w->primary_rays += 4;
  const RayPacket p = make_packet(rays);
  // Brute force stays single-ray in the render program: its packet code (packet_nearest_hit_brute,
  // tested) would take LS the scene needs in the checked build, whose image is the largest.
  if (accel != kAccelKdTree || !packet_is_coherent(p)) {
    #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
    for (int i = 0; i < 4; ++i) out[i] = trace_path(s, rays[i], max_depth, accel, w);
    return;
  }
  const PacketHit hit = packet_nearest_hit_kdtree(s, p, &w->trace);
  shade_primary_hits4(s, rays, hit, max_depth, w, out);
}

// Renders the w x h block of pixels at (x0, y0) into `out` (row-major, w per row): 2x2 quads
// where the block has two rows, runs of 4 where it has one (the rows schedules), single rays
// for the pixels left over at the right and bottom edges. `store(index, colour)` writes one.
template <typename Store>
inline void trace_block(const SceneView& s, const PixelCamera& cam, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h,
                        uint32_t max_depth, uint32_t accel, PixelWork* work, Store&& store) {
  for (uint32_t j = 0; j < h;) {
    const uint32_t rows = h - j >= 2 ? 2 : 1;
    const uint32_t cols = 4 / rows;
    uint32_t i = 0;
    for (; i + cols <= w; i += cols) {
      uint32_t xs[4], ys[4];
      for (uint32_t k = 0; k < 4; ++k) {
        xs[k] = x0 + i + k % cols;
        ys[k] = y0 + j + k / cols;
      }
      Vec3 c[4];
      trace_pixels4(s, cam, xs, ys, max_depth, accel, work, c);
      for (uint32_t k = 0; k < 4; ++k) store((j + k / cols) * w + i + k % cols, c[k]);
    }
    for (; i < w; ++i)
      for (uint32_t r = 0; r < rows; ++r)
        store((j + r) * w + i, trace_pixel(s, cam, x0 + i, y0 + j + r, max_depth, accel, work));
    j += rows;
  }
}

}  // namespace cellrt::tracer
