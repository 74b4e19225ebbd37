#include "tracer/render_job.h"

#include <elf.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>

#include "host/spe_program.h"
#include "spe_runtime/backend/error.h"
#include "spe_runtime/backend/local_store.h"
#include "spe_runtime/backend/main_storage.h"
#include "tracer/mailbox_dispatch.h"
#include "spe_runtime/software_cache.h"
#include "tracer/scene_blob.h"
#include "tracer/screen_coverage.h"
#include "tracer/shared/work_items.h"

namespace cellrt::tracer {

namespace {

// Main memory the KD-tree must leave beside the rest of the blob and the frame: the EAs below
// the first allocation, the sections' alignment, the per-SPE arguments and counters and the
// schedule's counter line (a few KB at most).
constexpr uint64_t kTreeSectionSlack = MainStorage::kFirstEa + (64u << 10);

// The render program's own counts, per SPE, for the profile's outputs (host::ProgramCounter):
// rays by kind and the work behind them, and the software cache's hits, misses and miss stall
// when the scene was read through it, so a report shows which SPE did how much of what.
// The miss stall is counted in decrementer ticks on the SPU; the profile shows SPU cycles.
void add_render_counters(host::Machine& machine, const std::vector<RenderCounters>& counters, bool software_cache,
                         double cycles_per_tick) {
  struct Field {
    const char* name;
    const char* unit;
    uint64_t RenderCounters::*value;
  };
  static const Field kAlways[] = {
      {"primary rays", "rays", &RenderCounters::primary_rays},
      {"shadow rays", "rays", &RenderCounters::shadow_rays},
      {"reflection rays", "rays", &RenderCounters::reflection_rays},
      {"KD-tree interior nodes visited", "nodes", &RenderCounters::node_steps},
      {"KD-tree leaves visited", "leaves", &RenderCounters::leaf_visits},
      {"ray/sphere tests", "tests", &RenderCounters::sphere_tests},
      {"ray/triangle tests", "tests", &RenderCounters::triangle_tests},
      {"pixels", "pixels", &RenderCounters::pixels},
      {"pixels in cells no primitive covers (not traced)", "pixels", &RenderCounters::skipped_pixels},
  };
  static const Field kCache[] = {
      {"software cache hits", "reads", &RenderCounters::cache_hits},
      {"software cache misses", "reads (one 128-byte get each)", &RenderCounters::cache_misses},
  };
  auto add = [&](const Field& f) {
    host::ProgramCounter c{f.name, f.unit, {}};
    for (const RenderCounters& r : counters) c.per_spe.push_back(r.*(f.value));
    machine.add_program_counter(std::move(c));
  };
  for (const Field& f : kAlways) add(f);
  if (!software_cache) return;
  for (const Field& f : kCache) add(f);
  host::ProgramCounter stall{"software cache miss stall", "SPU cycles (decrementer ticks x core clock / timebase)", {}};
  for (const RenderCounters& r : counters)
    stall.per_spe.push_back(static_cast<uint64_t>(std::llround(double(r.cache_stall_ticks) * cycles_per_tick)));
  machine.add_program_counter(std::move(stall));
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

constexpr uint32_t kMaxImageSide = 16384;
constexpr uint32_t kSpuStackBytes = 32 * 1024;
constexpr uint32_t kFallbackImageBytes = 64 * 1024;
// The mailbox schedule's PPE sleeps this long between sweeps that found no request: 3.1 us at
// 3.2 GHz, under 2% of the cheapest 64-pixel item (~400k cycles), whose successor the SPE asks
// for as it starts it, so the answer is back before it is needed; and few enough sweeps
// (~100k in a 1-second frame) that polling costs the simulation little host time.
constexpr uint64_t kMailboxPollCycles = 10000;

// The LS image the loader will map for an SPU program: the span of its ELF PT_LOAD segments
// (code, data, bss, which holds the two 8 KiB output buffers), as spe_program_instance maps
// it. About 46 KiB in a release build, 187 KiB under ASan. 0 when the file cannot be read.
uint32_t spu_image_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  Elf64_Ehdr eh{};
  if (!f.read(reinterpret_cast<char*>(&eh), sizeof eh)) return 0;
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64 ||
      eh.e_phentsize != sizeof(Elf64_Phdr))
    return 0;
  uint64_t lo = UINT64_MAX, hi = 0;
  for (uint32_t i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    f.seekg(static_cast<std::streamoff>(eh.e_phoff + uint64_t(i) * sizeof ph));
    if (!f.read(reinterpret_cast<char*>(&ph), sizeof ph)) return 0;
    if (ph.p_type != PT_LOAD) continue;
    lo = std::min<uint64_t>(lo, ph.p_vaddr);
    hi = std::max<uint64_t>(hi, ph.p_vaddr + ph.p_memsz);
  }
  if (hi <= lo || hi - lo >= LocalStore::kSize) return hi > lo ? LocalStore::kSize : 0;
  return static_cast<uint32_t>(hi - lo);
}

}  // namespace

const char* schedule_name(uint32_t schedule) {
  switch (schedule) {
    case kScheduleRows: return "rows";
    case kScheduleTiles: return "tiles";
    case kScheduleDynamic: return "dynamic";
    case kScheduleMailbox: return "mailbox";
    default: return "?";
  }
}

double run_efficiency(const host::RunStats& stats, int n) {
  if (stats.total_cycles == 0 || n <= 0) return 0.0;
  double busy = 0;
  for (const auto& s : stats.spes)
    if (s.spe < n) busy += double(s.compute_cycles);
  return busy / (double(n) * double(stats.total_cycles));
}

namespace {

// RenderOptions::fit_tree_to_ls: `*tree` and `*blob` (the SAH's, larger than `budget`) are
// replaced by a tree built to fit the LS when its SAH cost is at most kLsFitMaxSahRatio times
// theirs; `*result` records which happened. The rest of the blob does not depend on the tree;
// the slack covers two sections' 128-byte alignment. A tree the budget cannot hold at all is
// not tried.
void fit_tree_to_ls(const Scene& scene, const KdBuildOptions& build_options, uint32_t budget, KdTree* tree,
                    SceneBlob* blob, RenderResult* result) {
  const uint64_t sections = scene_blob_min_bytes(scene, false);
  const uint64_t rest = sections + 256;
  const uint64_t least_tree = scene_blob_min_bytes(scene, true) - sections;
  if (budget <= rest || budget - rest < least_tree) return;
  KdBuildOptions fit = build_options;
  fit.max_tree_bytes = std::min<uint64_t>(build_options.max_tree_bytes, budget - rest);
  KdTree fitted;
  SceneBlob fitted_blob = build_scene_blob(scene, true, &fitted, fit);
  if (fitted_blob.size() > budget) return;
  const double unfitted_cost = kdtree_stats(*tree).sah_cost;
  const double fitted_cost = kdtree_stats(fitted).sah_cost;
  if (fitted_cost > kLsFitMaxSahRatio * unfitted_cost) {
    result->refused_fitted_sah_cost = fitted_cost;
    return;
  }
  result->tree_fitted_to_ls = true;
  result->unfitted_tree_bytes = tree->bytes();
  result->unfitted_sah_cost = unfitted_cost;
  *tree = std::move(fitted);
  *blob = std::move(fitted_blob);
}

}  // namespace

uint32_t check_scene_fits(const Scene& scene, const RenderOptions& opt, uint32_t* image_bytes) {
  // LS left for the scene blob: 256 KiB minus the program image (rounded to a line, as the
  // arena starts there) and the stack reserve.
  // The machine loads the timed build or the native one (host::SpeProgramInstance); they differ
  // in size (the timed one carries the timing pass's block table), so measure the one it loads.
  const std::string native = host::SpeProgram::find(opt.program).path;
  const bool timed = host::loads_timed_module(opt.backend, opt.spu_module) &&
                     (opt.spu_module == host::SpuModule::kTimed || std::ifstream(host::timed_module_path(native)).good());
  // The race checker loads the checked build, the largest (every LS access carries its check).
  uint32_t image = spu_image_bytes(opt.race_check != RaceCheck::kOff ? host::checked_module_path(native)
                                   : timed                           ? host::timed_module_path(native)
                                                                     : native);
  if (image == 0) image = kFallbackImageBytes;
  image = (image + 127u) & ~127u;
  if (image_bytes != nullptr) *image_bytes = image;
  // Adaptive supersampling's sample cache and the coverage mask are ls_alloc'd before the blob.
  const uint32_t extra = (opt.supersample.mode == kSupersampleAdaptive ? uint32_t(sizeof(SampleCache)) : 0u) +
                         (opt.skip_analysis && opt.screen_space_skip ? coverage_ls_bytes(coverage_grid(opt.width, opt.height).bytes) : 0u);
  const uint32_t budget = image + kSpuStackBytes + extra < LocalStore::kSize ? LocalStore::kSize - image - kSpuStackBytes - extra : 0;
  if (!opt.ppe_ls_check) return budget;
  const bool with_tree = opt.accel == kAccelKdTree;
  const uint64_t least = scene_blob_min_bytes(scene, with_tree);
  const uint64_t frame = uint64_t((opt.width * uint64_t(sizeof(FramePixel)) + 127u) / 128u * 128u) * opt.height;
  const std::string what = "scene '" + scene.name + "' (" + std::to_string(scene.spheres.size()) + " spheres, " +
                           std::to_string(scene.planes.size()) + " planes, " + std::to_string(scene.lights.size()) +
                           " lights)";
  if (least + frame > opt.config.memory_bytes)
    throw Error(what + " needs a blob of at least " + std::to_string(least) + " bytes" +
                (with_tree ? " with any KD-tree" : "") + " and a " + std::to_string(frame) + "-byte frame, more than the " +
                std::to_string(opt.config.memory_bytes) + " bytes of main memory of the '" + opt.config.name +
                "' configuration; use fewer spheres");
  const uint64_t resident = (scene_blob_resident_bytes(scene) + 127u) / 128u * 128u;
  if (least > budget && resident + kMinCacheLsBytes > budget)
    throw Error(what + " keeps " + std::to_string(resident) +
                " bytes in the local store (header, planes, materials, lights), which leaves less than the software "
                "cache's least " + std::to_string(kMinCacheLsBytes) + " bytes of the " + std::to_string(budget) +
                " bytes left next to the render program (" + std::to_string(image) + " B) and its stack (" +
                std::to_string(kSpuStackBytes) + " B); use fewer planes, materials or lights");
  return budget;
}

RenderResult render_on_machine(const Scene& scene, const RenderOptions& opt) {
  if (opt.width == 0 || opt.height == 0 || opt.width > kMaxImageSide || opt.height > kMaxImageSide)
    throw Error("image size " + std::to_string(opt.width) + "x" + std::to_string(opt.height) +
                " is out of range (1.." + std::to_string(kMaxImageSide) + " each)");
  if (opt.spes < 1 || opt.spes > opt.config.spe_count)
    throw Error("--spes " + std::to_string(opt.spes) + ": the '" + opt.config.name + "' configuration has " +
                std::to_string(opt.config.spe_count) + " SPEs (1.." + std::to_string(opt.config.spe_count) + ")");
  if (opt.depth > 1000) throw Error("reflection depth " + std::to_string(opt.depth) + " is too large (at most 1000)");
  if (opt.accel != kAccelNone && opt.accel != kAccelKdTree) throw Error("unknown acceleration mode");
  if (work_item_count(opt.schedule, 1, 1, 1) == 0) throw Error("unknown schedule " + std::to_string(opt.schedule));
  if (opt.item_pixels < 1 || opt.item_pixels > kMaxImageSide)
    throw Error("work items of " + std::to_string(opt.item_pixels) + " pixels (1.." + std::to_string(kMaxImageSide) + ")");
  if (opt.out_buffers != 1 && opt.out_buffers != 2)
    throw Error("output buffers: " + std::to_string(opt.out_buffers) + " (1 or 2)");
  if (opt.scene_dma != kSceneDmaList && opt.scene_dma != kSceneDmaGets) throw Error("unknown scene DMA mode");
  if (const char* why = supersample_spec_error(opt.supersample)) throw Error(why);

  host::SpeProgram program = host::SpeProgram::find(opt.program);
  program.stack_bytes = kSpuStackBytes;
  uint32_t image = 0;
  const uint32_t budget = check_scene_fits(scene, opt, &image);

  RenderResult result;
  // The render program traces primary rays in packets unless it supersamples (render_spu.cpp).
  result.analysis = opt.skip_analysis
                        ? analyse_scene(scene, opt.depth, opt.accel, opt.supersample.mode == kSupersampleOff)
                        : SceneAnalysis{};
  if (!opt.skip_analysis) {
    result.analysis.requested_depth = result.analysis.depth = opt.depth;
    result.analysis.requested_accel = result.analysis.accel = opt.accel;
    result.analysis.spheres = static_cast<uint32_t>(scene.spheres.size());
  }
  const uint32_t accel = result.analysis.accel;
  const PixelCamera cam = scene.camera.pixel_camera(opt.width, opt.height);
  ScreenCoverage coverage;
  const bool screen_skip = opt.skip_analysis && opt.screen_space_skip;
  if (screen_skip) {
    coverage = analyse_coverage(scene, cam, opt.width, opt.height);
    result.analysis.cell_side = 1u << coverage.grid.cell_shift;
    result.analysis.cells = coverage.grid.cells_x * coverage.grid.cells_y;
    result.analysis.cells_empty = coverage.cells_empty;
    result.analysis.pixels_empty = coverage.pixels_empty;
  }
  const auto t_build = std::chrono::steady_clock::now();
  KdTree tree;
  // The tree is built to fit main memory beside the rest of the blob and the frame (its SAH
  // quality gives way only where it must), so a scene whose primitives fit is never refused
  // after its build; the slack covers the sections' alignment.
  KdBuildOptions build_options;
  {
    const uint64_t frame = uint64_t((opt.width * uint64_t(sizeof(FramePixel)) + 127u) / 128u * 128u) * opt.height;
    const uint64_t rest = scene_blob_min_bytes(scene, false) + frame + kTreeSectionSlack;
    build_options.max_tree_bytes = opt.config.memory_bytes > rest ? opt.config.memory_bytes - rest : 1;
  }
  SceneBlob blob = build_scene_blob(scene, accel == kAccelKdTree, &tree, build_options);
  if (accel == kAccelKdTree && opt.fit_tree_to_ls && opt.ppe_ls_check && opt.force_cache_ls_bytes == 0 &&
      blob.size() > budget && !tree.nodes.empty())
    fit_tree_to_ls(scene, build_options, budget, &tree, &blob, &result);
  result.build_seconds = seconds_since(t_build);
  result.blob_bytes = blob.size();
  result.kd_nodes = static_cast<uint32_t>(tree.nodes.size());
  result.kd_leaves = tree.leaf_count;
  result.kd_depth = tree.max_depth;
  result.kd_stats = kdtree_stats(tree);
  result.ls_blob_budget = budget;
  const uint64_t frame_bytes = uint64_t((opt.width * uint32_t(sizeof(FramePixel)) + 127u) / 128u * 128u) * opt.height;
  if (uint64_t(blob.size()) + frame_bytes > opt.config.memory_bytes)
    throw Error("scene '" + scene.name + "' needs a " + std::to_string(blob.size()) + "-byte blob and a " +
                std::to_string(frame_bytes) + "-byte frame, more than the " + std::to_string(opt.config.memory_bytes) +
                " bytes of main memory of the '" + opt.config.name + "' configuration; use fewer spheres");
  // The whole blob in LS when it fits (one DMA, plain loads: the thesis's design); else the
  // blob stays in main memory and the SPU reads it through a software cache in all the LS
  // the resident tail (header, planes, materials, lights) leaves.
  if (opt.force_cache_ls_bytes != 0) {
    result.cache_ls_bytes = opt.force_cache_ls_bytes;
  } else if (opt.ppe_ls_check && blob.size() > budget) {
    const uint32_t resident = (blob_resident_end(blob.header()) - blob_resident_offset(blob.header()) + 127u) / 128u * 128u;
    result.cache_ls_bytes = budget > resident ? budget - resident : 0;
  }
  if (result.cache_ls_bytes != 0) {
    result.cache_sets = spu::software_cache_sets(result.cache_ls_bytes);
    if (result.cache_sets == 0 || result.cache_ls_bytes < kMinCacheLsBytes)
      throw Error("software cache of " + std::to_string(result.cache_ls_bytes) + " LS bytes: less than the least " +
                  std::to_string(kMinCacheLsBytes));
    // Only what the sets use (a power of two of them) is allocated.
    result.cache_ls_bytes = result.cache_sets * spu::kCacheSetBytes;
  }

  host::MachineOptions mopt;
  mopt.backend = opt.backend;
  mopt.config = opt.config;
  mopt.spu_module = opt.spu_module;
  mopt.spu_profile = opt.spu_profile;
  mopt.spu_float = opt.spu_float;
  mopt.race_check = opt.race_check;
  mopt.profile = opt.profile;
  // Progress: a row is done when its last pixel (alpha 1, the frame starts zeroed) has landed.
  // The reads are untimed (MachineOptions::progress), so the run is the same with or without.
  host::MainMemory* progress_memory = nullptr;
  host::ea_t progress_frame = 0;
  const uint32_t row_bytes = (opt.width * uint32_t(sizeof(FramePixel)) + 127u) / 128u * 128u;
  if (opt.progress)
    mopt.progress = [&](const host::RunProgress& p) {
      if (progress_memory == nullptr) return;
      RenderProgress r{0, opt.height, p.simulated_cycles, p.host_seconds};
      for (uint32_t y = 0; y < opt.height; ++y) {
        FramePixel last{};
        progress_memory->copy_out(&last, progress_frame + uint64_t(y) * row_bytes + uint64_t(opt.width - 1) * sizeof(FramePixel),
                                  sizeof last);
        if (last.a == 1.0f) ++r.rows_done;
      }
      opt.progress(r);
    };
  mopt.progress_interval_seconds = opt.progress_interval_seconds;
  auto machine = host::Machine::create(mopt);
  host::MainMemory& mem = machine->memory();

  const host::ea_t blob_ea = mem.allocate(blob.size(), 128);
  mem.copy_in(blob_ea, blob.data(), blob.size());
  const host::ea_t frame_ea = mem.allocate(frame_bytes, 128);
  progress_frame = frame_ea;
  progress_memory = &mem;
  const host::ea_t counters_ea = mem.allocate(sizeof(RenderCounters) * uint64_t(opt.spes), 128);
  const host::ea_t args_ea = mem.allocate(sizeof(RenderArgs) * uint64_t(opt.spes), 128);
  // The dynamic schedule's shared counter: a line of its own (zeroed: item 0 comes first), so
  // no other data shares its reservation granule.
  const host::ea_t counter_ea = opt.schedule == kScheduleDynamic ? mem.allocate(128, 128) : 0;
  const uint32_t item_count = work_item_count(opt.schedule, opt.width, opt.height, opt.item_pixels);
  host::ea_t coverage_ea = 0;
  if (screen_skip) {
    coverage_ea = mem.allocate(coverage.mask.size(), 128);
    mem.copy_in(coverage_ea, coverage.mask.data(), coverage.mask.size());
  }
  for (int k = 0; k < opt.spes; ++k) {
    RenderArgs a{};
    a.blob_ea = blob_ea;
    a.frame_ea = frame_ea;
    a.counters_ea = counters_ea + sizeof(RenderCounters) * uint64_t(k);
    a.blob_bytes = blob.size();
    a.width = opt.width;
    a.height = opt.height;
    a.frame_row_bytes = row_bytes;
    a.spe_index = static_cast<uint32_t>(k);
    a.spe_count = static_cast<uint32_t>(opt.spes);
    a.max_depth = result.analysis.depth;
    a.accel = accel;
    a.schedule = opt.schedule;
    a.out_buffers = opt.out_buffers;
    a.work_counter_ea = counter_ea;
    a.item_pixels = opt.item_pixels;
    a.scene_dma = opt.scene_dma;
    a.cache_ls_bytes = result.cache_ls_bytes;
    a.supersample = opt.supersample.mode;
    a.supersample_level = opt.supersample.level;
    a.supersample_threshold = opt.supersample.threshold;
    if (screen_skip) {
      a.coverage_ea = coverage_ea;
      a.coverage_bytes = coverage.grid.bytes;
      a.coverage_cell_shift = coverage.grid.cell_shift;
      a.coverage_cells_x = coverage.grid.cells_x;
    }
    a.eye = cam.eye;
    a.top_left = cam.top_left;
    a.pixel_dx = cam.pixel_dx;
    a.pixel_dy = cam.pixel_dy;
    mem.store(args_ea + sizeof(RenderArgs) * uint64_t(k), a);
  }

  std::vector<int> codes(static_cast<size_t>(opt.spes), -1);
  const auto t_run = std::chrono::steady_clock::now();
  const double cpu_run = process_cpu_seconds();
  machine->run([&] {
    for (int k = 0; k < opt.spes; ++k) {
      machine->spe(k).load(program);
      machine->spe(k).start(args_ea + sizeof(RenderArgs) * uint64_t(k));
    }
    if (opt.schedule == kScheduleMailbox)
      result.mailbox_items = dispatch_items_by_mailbox(*machine, opt.spes, item_count, kMailboxPollCycles).items_per_spe;
    for (int k = 0; k < opt.spes; ++k) codes[static_cast<size_t>(k)] = machine->spe(k).join();
    // Read once, before run() returns, so the profile files the machine writes then carry them.
    if (std::all_of(codes.begin(), codes.end(), [](int c) { return c == 0; })) {
      result.counters = mem.load_array<RenderCounters>(counters_ea, static_cast<size_t>(opt.spes));
      add_render_counters(*machine, result.counters, result.cache_ls_bytes != 0,
                          opt.config.core_clock_hz / opt.config.timebase_hz);
    }
  });
  result.run_seconds = seconds_since(t_run);
  result.run_cpu_seconds = process_cpu_seconds() - cpu_run;
  for (int k = 0; k < opt.spes; ++k)
    if (codes[static_cast<size_t>(k)] != 0)
      throw Error("render program on SPE " + std::to_string(k) + " returned " + std::to_string(codes[static_cast<size_t>(k)]));
  result.stats = machine->stats();

  for (const RenderCounters& c : result.counters) {
    result.total.primary_rays += c.primary_rays;
    result.total.shadow_rays += c.shadow_rays;
    result.total.reflection_rays += c.reflection_rays;
    result.total.sphere_tests += c.sphere_tests;
    result.total.triangle_tests += c.triangle_tests;
    result.total.plane_tests += c.plane_tests;
    result.total.node_steps += c.node_steps;
    result.total.leaf_visits += c.leaf_visits;
    result.total.shaded_hits += c.shaded_hits;
    result.total.light_samples += c.light_samples;
    result.total.pixels += c.pixels;
    result.total.rows += c.rows;
    result.total.charged_cycles += c.charged_cycles;
    result.total.work_items += c.work_items;
    result.total.cache_hits += c.cache_hits;
    result.total.cache_misses += c.cache_misses;
    result.total.cache_stall_ticks += c.cache_stall_ticks;
    result.total.skipped_pixels += c.skipped_pixels;
  }
  if (result.total.pixels != uint64_t(opt.width) * opt.height || result.total.work_items != item_count)
    throw Error("render incomplete: " + std::to_string(result.total.pixels) + " of " +
                std::to_string(uint64_t(opt.width) * opt.height) + " pixels and " +
                std::to_string(result.total.work_items) + " of " + std::to_string(item_count) + " work items reported");

  std::vector<uint8_t> frame(frame_bytes);
  mem.copy_out(frame.data(), frame_ea, frame_bytes);
  result.image = Image(opt.width, opt.height);
  for (uint32_t y = 0; y < opt.height; ++y) {
    for (uint32_t x = 0; x < opt.width; ++x) {
      FramePixel p;
      std::memcpy(&p, frame.data() + size_t(y) * row_bytes + size_t(x) * sizeof(FramePixel), sizeof p);
      float* dst = result.image.pixel(x, y);
      dst[0] = p.r;
      dst[1] = p.g;
      dst[2] = p.b;
    }
  }
  return result;
}

}  // namespace cellrt::tracer
