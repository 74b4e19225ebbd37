// A render on a cellrt Machine: the PPE side of the thesis's Cell program.
//   build the KD-tree and the scene blob, copy it to main memory, fill one RenderArgs per
//   SPE, load the render program into every SPE, start them all, join them, read back the
//   frame and each SPE's counters.
#pragma once

#include <stdint.h>

#include <functional>
#include <string>
#include <vector>

#include "host/machine.h"
#include "tracer/image.h"
#include "tracer/kdtree_build.h"
#include "tracer/kdtree_stats.h"
#include "tracer/scene.h"
#include "tracer/scene_analysis.h"
#include "tracer/shared/blob_layout.h"
#include "tracer/shared/supersampling.h"

namespace cellrt::tracer {

// How far a render has got: rows whose last pixel has landed in the frame.
struct RenderProgress {
  uint32_t rows_done = 0;
  uint32_t rows_total = 0;
  uint64_t simulated_cycles = 0;
  double host_seconds = 0;  // since the machine run began
};

struct RenderOptions {
  host::Backend backend = host::Backend::kSim;
  CellConfig config = CellConfig::ps3();
  int spes = 6;
  uint32_t accel = kAccelKdTree;
  uint32_t schedule = kScheduleRows;
  // Pixels per work item of the dynamic and mailbox schedules (a run of one row). 64 keeps
  // the per-item cost (an atomic round trip, or two mailbox transfers, ~1-2k cycles) under
  // 0.3% of even the cheapest thesis scene's item and the tail under half an item per SPE
  // (docs/tracer.md, "Schedules").
  uint32_t item_pixels = 64;
  // Output buffers of the render program: 2 overlaps each put with tracing the next piece
  // (the thesis's double buffering), 1 waits for every put. RenderArgs::out_buffers.
  uint32_t out_buffers = 2;
  // How the SPU fetches the scene blob: kSceneDmaGets (one get per 16 KiB; measured faster
  // in the model than one list of the same elements) or kSceneDmaList (one mfc_getl).
  uint32_t scene_dma = kSceneDmaGets;
  uint32_t width = 800;
  uint32_t height = 600;
  uint32_t depth = 10;  // reflection limit
  // Primary rays per pixel: one at the centre, uniform n x n or adaptive (--supersample).
  SupersampleSpec supersample;
  std::string program = "render_spu";
  // Which build of the program the SPEs run (MachineOptions::spu_module) and whether to
  // collect each SPE's source-level profile (MachineOptions::spu_profile).
  host::SpuModule spu_module = host::SpuModule::kDefault;
  bool spu_profile = false;
  // SPU code computes with the SPU's float rules (MachineOptions::spu_float, `--spu-float`).
  bool spu_float = false;
  // The DMA race checker (MachineOptions::race_check, --check races).
  RaceCheck race_check = RaceCheck::kOff;
  // Profile files written when the run ends (MachineOptions::profile; sim backend only).
  host::ProfileOutputs profile;
  // Called about twice a second during a sim render (MachineOptions::progress), if set.
  std::function<void(const RenderProgress&)> progress;
  double progress_interval_seconds = 0.5;
  // The PPE-side LS budget check before starting; tests turn it off to exercise the SPU
  // program's own check (which stops the run with abort_program).
  bool ppe_ls_check = true;
  // Non-zero: read the scene through the SPU's software cache with this many LS bytes even
  // when the whole blob would fit (tests and benches compare the two); 0: the render job
  // decides (the whole blob in LS when it fits, else the cache in all the LS left).
  uint32_t force_cache_ls_bytes = 0;
  // When the KD-tree SAH would build does not fit the LS beside the rest of the blob, build one
  // that does (KdBuildOptions::max_tree_bytes) and keep it if its SAH cost is at most
  // kLsFitMaxSahRatio times the unfitted tree's: the whole blob in LS instead of the software
  // cache. Tests and benches turn it off to compare.
  bool fit_tree_to_ls = true;
  // Apply the scene analysis's skips (tracer/scene_analysis.h): reflection limit 0 without
  // reflective materials, brute force for a few spheres. Tests turn it off to compare.
  bool skip_analysis = true;
  // With skip_analysis: the screen-space skip (tracer/screen_coverage.h), pixels in cells no
  // primitive projects onto get the background without a ray. Tests turn it off alone.
  bool screen_space_skip = true;
};

// The least LS the software cache is given: 32 sets of 4 ways (16 KiB of lines). A scene whose
// LS-resident part (header, planes, materials, lights) leaves less is refused.
constexpr uint32_t kMinCacheLsBytes = 32u * 4u * (128u + 8u);

// Decides, before any KD-tree is built, whether `scene` can be rendered at all: throws
// cellrt::Error with the sizes when even its smallest possible blob (scene_blob_min_bytes) and
// the frame do not fit the modelled main memory (CellConfig::memory_bytes: 256 MiB of XDR on a
// PS3), or when the part of the blob that must stay in LS (header, planes, materials, lights)
// leaves no room for the software cache next to the render program and its stack. A blob
// larger than the LS is fine: the SPU reads it through its software cache. Returns the LS
// bytes left for the blob and, if asked, the program image's LS bytes. Cheap: counts only.
uint32_t check_scene_fits(const Scene& scene, const RenderOptions& opt, uint32_t* image_bytes = nullptr);

struct RenderResult {
  Image image;
  host::RunStats stats;
  std::vector<RenderCounters> counters;  // per SPE
  RenderCounters total{};                // summed
  std::vector<uint32_t> mailbox_items;   // mailbox schedule: items the PPE sent each SPE
  uint32_t blob_bytes = 0;
  uint32_t kd_nodes = 0;
  uint32_t kd_leaves = 0;
  uint32_t kd_depth = 0;
  KdTreeStats kd_stats;         // of the tree in the blob (all zero with --accel none)
  uint32_t ls_blob_budget = 0;  // LS bytes left for the blob next to the program image and stack
  // 0: the whole blob was DMAed into LS. Else the LS bytes of the SPU's software cache and its
  // sets (4 ways of 128-byte lines each); the cache counts are in `total` / `counters`.
  uint32_t cache_ls_bytes = 0;
  uint32_t cache_sets = 0;
  // The tree in the blob was built to fit the LS (RenderOptions::fit_tree_to_ls); then the
  // bytes and SAH cost of the tree the SAH alone would have built, which did not fit.
  bool tree_fitted_to_ls = false;
  uint64_t unfitted_tree_bytes = 0;
  double unfitted_sah_cost = 0;
  // A tree was built to fit the LS but its SAH cost was above kLsFitMaxSahRatio times the SAH
  // tree's, so the SAH tree stayed (and the cache): that cost; else 0.
  double refused_fitted_sah_cost = 0;
  SceneAnalysis analysis;  // what was skipped (the depth and acceleration the SPUs used)
  double build_seconds = 0;  // PPE-side KD-tree + blob build (host time)
  double run_seconds = 0;    // host wall time of Machine::run
  double run_cpu_seconds = 0;  // process CPU time during Machine::run (all threads): with
                               // one SPE on the threads backend, the render's own cost,
                               // independent of other load on the machine
};

// A KD-tree built to fit the LS replaces the SAH's own tree when its SAH cost is at most this
// many times the SAH tree's: a walk through the software cache measured about 2.3x the whole-
// LS walk on the 1,000-sphere scene (docs/tracer.md, "A tree built to fit the LS"), so a fitted
// tree up to twice as costly still wins.
constexpr double kLsFitMaxSahRatio = 2.0;

// Throws cellrt::Error for bad options (image size, SPE count), a scene that does not fit an
// SPE's local store, or any fault of the run.
RenderResult render_on_machine(const Scene& scene, const RenderOptions& options);

// "rows" / "tiles" / "dynamic" / "mailbox"; "?" for an unknown value.
const char* schedule_name(uint32_t schedule);

// Parallel efficiency of one run on SPEs 0..n-1: the sum of their busy (compute)
// cycles divided by n x makespan (the run's total simulated cycles). 0 on the threads backend.
double run_efficiency(const host::RunStats& stats, int n);

}  // namespace cellrt::tracer
