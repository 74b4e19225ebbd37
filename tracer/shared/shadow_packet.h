// 4-wide shadow-ray packets: the shadow rays of a primary packet's four hits towards one light,
// answered by one any-hit walk of the KD-tree with per-lane early termination (a lane that
// finds an occluder leaves the walk; the walk ends when no lane is left).
//
// Each lane's answer, and its operation counts, are the single ray's (occluded_kdtree,
// traverse.h). The four rays start at four different surface points, so unlike a primary
// packet they have no common origin; what keeps every lane on its single ray's path is a
// shared direction sign per axis (and no component below kParallelEpsilon). With the signs
// shared, at each split the lanes that visit both children visit them in one order (below
// then above for a positive direction, above then below for a negative one), and a lane whose
// origin lies on the far side of the plane has t_plane <= 0 and visits only the far child,
// which that order visits second: so one depth-first walk in that order visits every lane's
// leaves in its own order, with its own (t_min, t_max) intervals, computed by the single ray's
// float operations. The walk is masks and selects; a branch is taken only on a whole-packet
// decision (any lane, no lane).
#pragma once

#include <stdint.h>

#include "tracer/shared/packet_rays.h"

namespace cellrt::tracer {

// True when the lanes in `lanes` share the ray order at every split (see the file comment).
inline bool shadow_packet_is_coherent(const RayPacket& p, Mask4 lanes) {
  const Float4 eps = Float4::splat(kParallelEpsilon);
  const Float4 zero = Float4::splat(0.0f);
  const uint32_t want = bits(lanes);
  const Float4 d[3] = {p.dx, p.dy, p.dz};
  for (int a = 0; a < 3; ++a) {
    if ((bits(cmplt(abs4(d[a]), eps)) & want) != 0u) return false;
    const uint32_t positive = bits(cmpgt(d[a], zero)) & want;
    if (positive != 0u && positive != want) return false;
  }
  return true;
}

struct ShadowStackEntry {
  Float4 t_min;
  Float4 t_max;
  Mask4 active;
  uint32_t node;
};

// The lanes of `lanes` that a triangle of the tree (primitive `prim`) occludes, lane by lane
// with the single-ray test (the 4-wide triangle test is still to come). Out of line: it is
// rare, and inlined into the walk it would cost the checked build LS the scene needs.
__attribute__((noinline)) inline Mask4 shadow_packet_triangle_lanes(const SceneView& s, const RayPacket& p, uint32_t prim,
                                                                    Float4 t_max, Mask4 lanes, TraceWork* w) {
  uint32_t hit_bits = 0;
  #pragma GCC unroll 1  // one copy of the lane code (the SPU image shares the LS with the scene)
  for (int lane = 0; lane < 4; ++lane) {
    if (!lanes.lane(lane)) continue;
    const Ray& ray = p.rays[lane];
    uint32_t kind, index;
    if (intersect_tree_prim(s, ray, triangle_ray(ray), prim, t_max.lane(lane), &kind, &index, w) != kNoHit)
      hit_bits |= 1u << lane;
  }
  return Mask4::from_bits(hit_bits);
}

// occluded_kdtree (traverse.h) for the lanes in `lanes` of a packet that passes
// shadow_packet_is_coherent for them: the mask of the lanes that hit something with t in
// (0, t_max]. Lanes outside `lanes` are neither traced nor counted.
__attribute__((noinline)) inline Mask4 packet_occluded_kdtree(const SceneView& s, const RayPacket& p, Mask4 lanes, Float4 t_max, TraceWork* w) {
  const Float4 no_hit = Float4::splat(kNoHit);
  Mask4 occluded = Mask4::none();
  Mask4 live = lanes;  // lanes still looking for an occluder
  // Planes first, in order, each lane stopping at its first hit (as the single ray returns).
  for (uint32_t i = 0; i < s.plane_count && any(live); ++i) {
    w->plane_tests += active_lanes(live);
    const Mask4 hit = live & ~cmpeq(packet_intersect_plane(p, s.planes[i], t_max), no_hit);
    occluded = occluded | hit;
    live = andnot(live, hit);
  }
  if (s.node_count == 0 || !any(live)) return occluded;
  w->box_tests += active_lanes(live);
  Float4 t_min, t_far;
  const Float4 inv_dir[3] = {Float4::splat(1.0f) / p.dx, Float4::splat(1.0f) / p.dy, Float4::splat(1.0f) / p.dz};
  const Float4 org[3] = {p.ox, p.oy, p.oz};
  Mask4 active = live & packet_clip_to_scene_box(*s.header, org, inv_dir, &t_min, &t_far);
  // The shared direction signs: the child every lane that visits both children visits first.
  const int lead = static_cast<int>(__builtin_ctz(bits(lanes)));
  const bool dir_positive[3] = {p.rays[lead].dir.x > 0.0f, p.rays[lead].dir.y > 0.0f, p.rays[lead].dir.z > 0.0f};
  const Float4 zero = Float4::splat(0.0f);

  ShadowStackEntry stack[kKdStackSize];
  const KdNode* const local_nodes = s.nodes.local();
  const uint32_t* const local_indices = s.indices.local();
  const BlobSphere* const local_spheres = s.spheres.local();
  BlobSphere spare;  // a sphere read through the cache
  uint32_t top = 0;
  uint32_t node_index = 0;
  for (;;) {
    // A lane done (occluded) or whose next node starts beyond its reach drops out.
    active = active & live & cmple(t_min, t_max);
    if (any(active)) {
      const KdNode node = blob_at(local_nodes, s.nodes, node_index);
      if (!kd_is_leaf(node)) {
        w->node_steps += active_lanes(active);
        const uint32_t axis = kd_axis(node);
        const Float4 split = Float4::splat(kd_split(node));
        const uint32_t below = node_index + 1;
        const uint32_t above = kd_above_child(node);
        const Float4 t_plane = (split - org[axis]) * inv_dir[axis];
        // Per lane, as the single ray: below first when o < split, or o == split going down.
        // A lane's first child is the packet's first when its origin is on the near side.
        const Mask4 lane_first_is_packet_first =
            dir_positive[axis] ? cmplt(org[axis], split) : cmpgt(org[axis], split);
        const uint32_t first = dir_positive[axis] ? below : above;
        const uint32_t second = dir_positive[axis] ? above : below;
        const Mask4 first_only = cmpgt(t_plane, t_far) | cmple(t_plane, zero);
        const Mask4 second_only = andnot(cmplt(t_plane, t_min), first_only);
        const Mask4 both = ~(first_only | second_only);
        // A lane visits its own first child unless second_only, its second unless first_only.
        const Mask4 own_first = ~second_only, own_second = ~first_only;
        const Mask4 to_first = active & ((lane_first_is_packet_first & own_first) | andnot(own_second, lane_first_is_packet_first));
        const Mask4 to_second = active & ((lane_first_is_packet_first & own_second) | andnot(own_first, lane_first_is_packet_first));
        if (!any(to_first)) {
          node_index = second;
          active = to_second;
          t_min = select(both, t_plane, t_min);
          continue;
        }
        if (any(to_second)) {
          if (top == kKdStackSize) {
            ++w->stack_overflows;
            return occluded;
          }
          stack[top++] = ShadowStackEntry{select(both, t_plane, t_min), t_far, to_second, second};
        }
        node_index = first;
        active = to_first;
        t_far = select(both, t_plane, t_far);
        continue;
      }
      w->leaf_visits += active_lanes(active);
      const uint32_t leaf_first = kd_leaf_first(node), leaf_count = kd_leaf_count(node);
      for (uint32_t k = 0; k < leaf_count && any(active); ++k) {
        const uint32_t prim = blob_at(local_indices, s.indices, leaf_first + k);
        Mask4 hit;
        if (kd_prim_is_sphere(prim, s.sphere_count)) {
          w->sphere_tests += active_lanes(active);
          hit = active & ~cmpeq(packet_intersect_sphere(p, blob_ref(local_spheres, s.spheres, prim, &spare), t_max), no_hit);
          w->sphere_hits += active_lanes(hit);
        } else {
          hit = shadow_packet_triangle_lanes(s, p, prim, t_max, active, w);
        }
        occluded = occluded | hit;
        live = andnot(live, hit);
        active = andnot(active, hit);
      }
      if (!any(live)) return occluded;
    }
    if (top == 0) return occluded;
    ++w->stack_pops;
    --top;
    node_index = stack[top].node;
    t_min = stack[top].t_min;
    t_far = stack[top].t_max;
    active = stack[top].active;
  }
}

}  // namespace cellrt::tracer
