// What a scene does not need, decided on the PPE before the render and reported in the
// summary (docs/tracer.md, "Skipping what a scene does not need"):
//   - no reflective material: no reflection rays, so the SPUs get a reflection limit of 0 and
//     never enter the reflection step;
//   - few primitives (spheres and triangles): brute force instead of the KD-tree (no tree built, no traversal), below
//     a threshold measured on the simulator (kBruteForceMaxSpheres), where the primary rays are
//     single rays anyway (supersampling); the KD-tree's ray packets beat brute force at any size;
//   - the whole scene in LS: no software cache (decided by the render job, which knows the LS
//     left next to the program; RenderResult::cache_ls_bytes);
//   - image cells (16 x 16 pixels) where no primitive projects: no primary ray, no traversal
//     (tracer/screen_coverage.h; the render job hands the SPUs the coverage mask);
//   - a light behind the surface (n.L <= 0): no shadow ray — per hit, in the kernel
//     (shared/whitted.h), counted as light samples without a shadow ray.
#pragma once

#include <stdint.h>

#include <string>

#include "tracer/scene.h"

namespace cellrt::tracer {

// Brute force is cheaper than the KD-tree up to this many spheres when both trace single
// primary rays. Measured on the sim (bench/brute_force_threshold_bench.cpp: ps3, 1 SPE,
// random:n=N, depth 10, kdtree / none cycles) with the KD constants of kdtree_build.h (leaves of
// up to 4 spheres, so N <= 4 is a one-leaf tree), before the render program's ray packets: at
// 32x24 N=1 1.135, 2 1.065, 3 0.985, 4 1.024, 5 0.945, 6..8 0.91-0.94; at 64x48 the same within
// 0.01. Brute force wins clearly only up to 2 (at 4 by 2%, at 3 it loses 2%). With the packets
// (the KD-tree only: tracer/spu/render_spu.cpp, kPrimaryRayPackets) the tree wins at every N
// (N=1 0.871, 2 0.800, 3 0.733, 4 0.726 at 32x24), so brute force is chosen only for renders
// whose primary rays stay single: supersampled ones.
constexpr uint32_t kBruteForceMaxSpheres = 2;

struct SceneAnalysis {
  bool reflective = false;          // some material has reflection > 0
  uint32_t requested_depth = 0;
  uint32_t depth = 0;               // the reflection limit the SPUs get
  uint32_t requested_accel = 0;
  uint32_t accel = 0;               // the acceleration the SPUs use
  uint32_t spheres = 0;
  uint32_t triangles = 0;
  // The screen-space skip (tracer/screen_coverage.h; filled by the render job, which knows the
  // image size): cells of cell_side x cell_side pixels, those no primitive projects onto, and
  // their pixels, which get the background colour without traversal.
  uint32_t cell_side = 0;   // 0: not analysed
  uint32_t cells = 0;
  uint32_t cells_empty = 0;
  uint64_t pixels_empty = 0;
};

// The analysis of `scene` for a render asking for `depth` reflections and `accel`, whose
// primary rays the SPUs trace in ray packets with the KD-tree (`primary_ray_packets`: every
// render without supersampling) or as single rays.
SceneAnalysis analyse_scene(const Scene& scene, uint32_t depth, uint32_t accel, bool primary_ray_packets);

// The summary line: "skips: ..." naming each skip taken and why, or "skips: none".
std::string describe_skips(const SceneAnalysis& a);

}  // namespace cellrt::tracer
