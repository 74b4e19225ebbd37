// The SPU render program on the backends: its image equals the shared code run on the PPE bit
// for bit, on every backend and SPE count; it matches the double reference (golden image);
// its counters add up; bad inputs fail clearly.
#include <gtest/gtest.h>

#include <cstring>

#include "host/machine.h"
#include "host/spe_program.h"
#include "spe_runtime/backend/error.h"
#include "tests/tracer/deep_tree_blob.h"
#include "tests/tracer/sim_available.h"
#include "tracer/builtin_scenes.h"
#include "tracer/ppe_render.h"
#include "tracer/reference_renderer.h"
#include "tracer/render_job.h"
#include "tracer/scene_blob.h"

namespace cellrt::tracer {
namespace {


RenderOptions small(host::Backend b, int spes, uint32_t accel, uint32_t w = 40, uint32_t h = 30, uint32_t depth = 4) {
  RenderOptions o;
  o.backend = b;
  o.spes = spes;
  o.accel = accel;
  o.width = w;
  o.height = h;
  o.depth = depth;
  return o;
}

std::vector<host::Backend> backends() {
  std::vector<host::Backend> v{host::Backend::kThreads};
  if (sim_available()) v.push_back(host::Backend::kSim);
  return v;
}

TEST(MachineRender, ImageIsBitIdenticalAcrossBackendsSpeCountsAndThePpeRun) {
  const Scene scene = builtin_scene("random:n=60,lights=3");
  const uint32_t w = 37, h = 23;  // odd sizes: rows and chunks not multiples of anything
  for (uint32_t accel : {kAccelKdTree, kAccelNone}) {
    const SceneBlob blob = build_scene_blob(scene, accel == kAccelKdTree);
    PixelWork ppe_work;
    const Image ppe = render_blob_on_ppe(blob, scene.camera.pixel_camera(w, h), w, h, 4, accel, &ppe_work);
    for (host::Backend b : backends()) {
      for (int spes : {1, 2, 3, 6}) {
        const RenderResult r = render_on_machine(scene, small(b, spes, accel, w, h, 4));
        ASSERT_EQ(r.image.rgb.size(), ppe.rgb.size());
        EXPECT_EQ(std::memcmp(r.image.rgb.data(), ppe.rgb.data(), ppe.rgb.size() * sizeof(float)), 0)
            << host::backend_name(b) << " spes " << spes << " accel " << accel;
        EXPECT_EQ(r.total.primary_rays, uint64_t(w) * h);
        EXPECT_EQ(r.total.shadow_rays, ppe_work.shadow_rays);
        EXPECT_EQ(r.total.reflection_rays, ppe_work.reflection_rays);
        EXPECT_EQ(r.total.sphere_tests, ppe_work.trace.sphere_tests);
        EXPECT_EQ(r.total.rows, h);
        ASSERT_EQ(r.counters.size(), size_t(spes));
        // Static interleave: SPE k renders rows k, k+n, ...
        for (int k = 0; k < spes; ++k)
          EXPECT_EQ(r.counters[size_t(k)].rows, (h - uint32_t(k) + uint32_t(spes) - 1) / uint32_t(spes));
        // Nothing is charged by hand: on the sim all compute is the timing pass's estimate.
        EXPECT_EQ(r.total.charged_cycles, 0u);
        if (b == host::Backend::kSim)
          for (int k = 0; k < spes; ++k) {
            EXPECT_GT(r.stats.spes[size_t(k)].compute_cycles, 0u);
            EXPECT_EQ(r.stats.spes[size_t(k)].compute_cycles, r.stats.spes[size_t(k)].estimated_cycles);
          }
      }
    }
  }
}

TEST(MachineRender, WideRowsAreRenderedInChunks) {
  // 1100 pixels per row: three chunks per row through the two output buffers.
  const Scene scene = builtin_scene("twoplanes");
  const RenderResult r = render_on_machine(scene, small(host::Backend::kThreads, 2, kAccelKdTree, 1100, 4, 2));
  const Image ppe = render_blob_on_ppe(build_scene_blob(scene, true), scene.camera.pixel_camera(1100, 4), 1100, 4, 2,
                                       kAccelKdTree);
  EXPECT_EQ(r.image.rgb, ppe.rgb);
}

TEST(MachineRender, GoldenImageAgainstTheDoubleReference) {
  // Metric and tolerance as in golden_image_test.cpp: PSNR >= 40 dB on clamped linear RGB and
  // at most 2% of pixels off by more than 1/255.
  const Scene scene = builtin_scene("twoplanes");
  const RenderResult r = render_on_machine(scene, small(host::Backend::kThreads, 3, kAccelKdTree, 64, 48, 5));
  const ImageError e = compare_images(r.image, render_reference(scene, 64, 48, 5));
  EXPECT_GE(e.psnr_db, 40.0);
  EXPECT_LE(e.frac_over, 0.02);
}

TEST(MachineRender, SimulatedTimeIsDeterministicAndKdTreeIsCheaper) {
  if (!sim_available()) GTEST_SKIP() << "sim backend not built";
  const Scene scene = builtin_scene("random:n=150,lights=2");
  const RenderResult a = render_on_machine(scene, small(host::Backend::kSim, 2, kAccelKdTree, 32, 24, 2));
  const RenderResult b = render_on_machine(scene, small(host::Backend::kSim, 2, kAccelKdTree, 32, 24, 2));
  EXPECT_EQ(a.stats.total_cycles, b.stats.total_cycles);
  EXPECT_GT(a.stats.total_cycles, 0u);
  const RenderResult brute = render_on_machine(scene, small(host::Backend::kSim, 2, kAccelNone, 32, 24, 2));
  EXPECT_GT(brute.stats.total_cycles, 2 * a.stats.total_cycles);
  EXPECT_EQ(brute.image.rgb, a.image.rgb);
  // Efficiency counts only the SPEs the render used; one SPE is busy almost all the time.
  const RenderResult one = render_on_machine(scene, small(host::Backend::kSim, 1, kAccelKdTree, 32, 24, 2));
  EXPECT_GT(run_efficiency(one.stats, 1), 0.9);
  EXPECT_LE(run_efficiency(one.stats, 1), 1.0);
  EXPECT_GT(one.stats.total_cycles, a.stats.total_cycles);
}

TEST(MachineRender, BadOptionsAndTooLargeScenesFailClearly) {
  const Scene scene = builtin_scene("twoplanes");
  EXPECT_THROW(render_on_machine(scene, small(host::Backend::kThreads, 0, kAccelKdTree)), Error);
  EXPECT_THROW(render_on_machine(scene, small(host::Backend::kThreads, 7, kAccelKdTree)), Error);
  EXPECT_THROW(render_on_machine(scene, small(host::Backend::kThreads, 1, kAccelKdTree, 0, 10)), Error);
  // A scene larger than the LS renders (through the software cache); one larger than main
  // memory is refused before any tree is built (a 1 MiB machine, 40000 spheres: 1.44 MB of
  // spheres and leaf lists at the least); one whose spheres fit but whose full tree would not
  // gets a tree built to fit (20000 spheres: 640 KB of spheres) and renders brute force's
  // image; one where not even a one-leaf tree fits beside the spheres is refused by the build
  // (26000 spheres: 832 KB).
  RenderOptions tiny_memory = small(host::Backend::kThreads, 1, kAccelKdTree, 8, 8);
  tiny_memory.config.memory_bytes = 1u << 20;
  try {
    render_on_machine(builtin_scene("random:n=40000"), tiny_memory);
    FAIL() << "a 40000-sphere scene cannot fit in 1 MiB of main memory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs a blob of at least 1440640 bytes with any KD-tree"), std::string::npos)
        << e.what();
  }
  const Scene many = builtin_scene("random:n=20000");
  EXPECT_GT(build_scene_blob(many, true).size(), tiny_memory.config.memory_bytes);
  const RenderResult fitted = render_on_machine(many, tiny_memory);
  EXPECT_GT(fitted.kd_stats.budget_leaves, 0u);
  EXPECT_LE(fitted.blob_bytes + 1024u, tiny_memory.config.memory_bytes);
  RenderOptions brute = tiny_memory;
  brute.accel = kAccelNone;
  EXPECT_EQ(fitted.image.rgb, render_on_machine(many, brute).image.rgb);
  try {
    render_on_machine(builtin_scene("random:n=26000"), tiny_memory);
    FAIL() << "a 26000-sphere scene leaves no room in 1 MiB of main memory for even a one-leaf tree";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("26000 primitives need at least 104008 bytes of tree (one leaf listing them "
                                         "all), more than the 83840 allowed"),
              std::string::npos) << e.what();
  }
}

TEST(MachineRender, TheThesisRandomSceneAt1500SpheresRendersThroughTheSoftwareCache) {
  // The thesis's random scene, denser: 1,500 spheres' default tree (232 KB) is too big for the
  // LS: the blob
  // stays in main memory, the SPUs read it through their software cache (no depth-limited
  // rebuilds any more), and the image is still exactly brute force's, whose 48 KB blob fits and
  // is DMAed whole.
  // (The render job would build this scene a tree that fits the LS, next test: not here.)
  const Scene scene = builtin_scene("random:n=1500,lights=1");
  RenderOptions cached = small(host::Backend::kThreads, 2, kAccelKdTree, 24, 18, 2);
  cached.fit_tree_to_ls = false;
  const RenderResult kd = render_on_machine(scene, cached);
  EXPECT_FALSE(kd.tree_fitted_to_ls);
  EXPECT_GT(kd.blob_bytes, kd.ls_blob_budget);
  EXPECT_GT(kd.cache_ls_bytes, 0u);
  EXPECT_GT(kd.total.cache_misses, 0u);
  EXPECT_GT(kd.total.cache_hits, kd.total.cache_misses);
  const RenderResult brute = render_on_machine(scene, small(host::Backend::kThreads, 2, kAccelNone, 24, 18, 2));
  EXPECT_EQ(brute.cache_ls_bytes, 0u);
  EXPECT_EQ(brute.total.cache_hits + brute.total.cache_misses, 0u);
  EXPECT_EQ(kd.image.rgb, brute.image.rgb);
  // The full tree keeps its benefit: far fewer sphere tests than brute force.
  EXPECT_GT(kd.kd_nodes, 1000u);
  EXPECT_LT(kd.total.sphere_tests * 5, brute.total.sphere_tests);
}

// The same scene with the render job's default: the SAH's tree does not fit the LS, so a tree
// built to fit it (KdBuildOptions::max_tree_bytes) replaces it, its SAH cost within
// kLsFitMaxSahRatio of the unfitted one's: the whole blob in LS, no cache, the same image, in
// fewer simulated cycles than the cached walk of the bigger tree.
// The scene: the smallest of a series whose SAH tree just exceeds the LS room, which depends on
// the build's image (the sanitizer builds' are larger).
TEST(MachineRender, ATreeBuiltToFitTheLsReplacesTheSoftwareCacheWhenItCostsLittle) {
  for (host::Backend b : backends()) {
    RenderOptions o = small(b, 2, kAccelKdTree, 24, 18, 2);
    Scene scene;
    for (int n : {125, 250, 500, 1000, 1500}) {
      scene = builtin_scene("random:n=" + std::to_string(n) + ",lights=1");
      RenderOptions probe = o;
      probe.fit_tree_to_ls = false;
      probe.width = probe.height = 1;
      const RenderResult r = render_on_machine(scene, probe);
      if (r.blob_bytes > r.ls_blob_budget) break;
    }
    const RenderResult fitted = render_on_machine(scene, o);
    o.fit_tree_to_ls = false;
    const RenderResult cached = render_on_machine(scene, o);
    SCOPED_TRACE(scene.name);
    ASSERT_TRUE(fitted.tree_fitted_to_ls);
    EXPECT_EQ(fitted.cache_ls_bytes, 0u);
    EXPECT_LE(fitted.blob_bytes, fitted.ls_blob_budget);
    EXPECT_EQ(fitted.total.cache_hits + fitted.total.cache_misses, 0u);
    EXPECT_GT(cached.cache_ls_bytes, 0u);
    EXPECT_LT(fitted.blob_bytes, cached.blob_bytes);
    EXPECT_DOUBLE_EQ(fitted.unfitted_sah_cost, cached.kd_stats.sah_cost);
    EXPECT_LE(fitted.kd_stats.sah_cost, kLsFitMaxSahRatio * cached.kd_stats.sah_cost);
    EXPECT_LT(fitted.kd_nodes, cached.kd_nodes);
    EXPECT_EQ(fitted.image.rgb, cached.image.rgb);
    if (b == host::Backend::kSim) {
      EXPECT_LT(fitted.stats.total_cycles, cached.stats.total_cycles);
    }
  }
}

// A scene whose fitted tree would cost more than kLsFitMaxSahRatio times the SAH's keeps the
// SAH's tree and the software cache.
TEST(MachineRender, ATreeFittedToTheLsAtTooHighACostIsNotUsed) {
  const Scene scene = builtin_scene("random:n=3000,lights=1");
  const RenderResult r = render_on_machine(scene, small(host::Backend::kThreads, 1, kAccelKdTree, 8, 6, 1));
  if (scene_blob_min_bytes(scene, true) + 256 > r.ls_blob_budget)
    GTEST_SKIP() << "this build's LS room (" << r.ls_blob_budget << " B) cannot hold the spheres and a least tree";
  EXPECT_FALSE(r.tree_fitted_to_ls);
  EXPECT_GT(r.cache_ls_bytes, 0u);
  EXPECT_GT(r.refused_fitted_sah_cost, kLsFitMaxSahRatio * r.kd_stats.sah_cost);
}

TEST(MachineRender, TheSpuProgramStopsClearlyWhenTheSceneDoesNotFitItsLocalStore) {
  for (host::Backend b : backends()) {
    // Two SPEs: one faults while the other is running; the run must end with the message.
    RenderOptions o = small(b, 2, kAccelNone, 8, 8, 1);
    o.ppe_ls_check = false;
    try {
      // 8000 spheres: a 256 KB brute-force blob, larger than the whole LS.
      render_on_machine(builtin_scene("random:n=8000"), o);
      FAIL() << "the run should have failed";
    } catch (const Error& e) {
      // The backend's ls_alloc reports the overflow itself ("local store overflow: ...").
      const std::string m = e.what();
      EXPECT_NE(m.find("local store overflow"), std::string::npos) << m;
    }
  }
}

// Runs the render program on one SPE of a threads-backend machine over a given blob (the
// render job always builds a sound one), as a w x 1 image seen through `cam`.
void run_render_program_on_blob(const SceneBlob& blob, const PixelCamera& cam, uint32_t w) {
  host::MachineOptions mopt;
  mopt.backend = host::Backend::kThreads;
  auto machine = host::Machine::create(mopt);
  host::MainMemory& mem = machine->memory();
  const uint32_t row_bytes = (w * uint32_t(sizeof(FramePixel)) + 127u) / 128u * 128u;
  RenderArgs a{};
  a.blob_ea = mem.allocate(blob.size(), 128);
  mem.copy_in(a.blob_ea, blob.data(), blob.size());
  a.frame_ea = mem.allocate(row_bytes, 128);
  a.counters_ea = mem.allocate(sizeof(RenderCounters), 128);
  a.blob_bytes = blob.size();
  a.width = w;
  a.height = 1;
  a.frame_row_bytes = row_bytes;
  a.spe_count = 1;
  a.accel = kAccelKdTree;
  a.schedule = kScheduleRows;
  a.out_buffers = 2;
  a.eye = cam.eye;
  a.top_left = cam.top_left;
  a.pixel_dx = cam.pixel_dx;
  a.pixel_dy = cam.pixel_dy;
  const host::ea_t args_ea = mem.allocate(sizeof(RenderArgs), 128);
  mem.store(args_ea, a);
  host::SpeProgram program = host::SpeProgram::find("render_spu");
  program.stack_bytes = 32 * 1024;
  int code = -1;
  machine->run([&] {
    machine->spe(0).load(program);
    machine->spe(0).start(args_ea);
    code = machine->spe(0).join();
  });
  if (code != 0) throw Error("render program returned " + std::to_string(code));
}

void expect_run_fails_with(const SceneBlob& blob, const std::string& expect, const char* what) {
  try {
    run_render_program_on_blob(blob, testing::deep_tree_camera(), 4);
    ADD_FAILURE() << what << ": the run should have failed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << what << ": " << e.what();
  }
}

TEST(MachineRender, TheSpuProgramStopsClearlyOnADamagedBlob) {
  // A sound hand-made blob renders.
  EXPECT_NO_THROW(run_render_program_on_blob(testing::deep_tree_blob(kKdMaxTreeDepth, kKdMaxTreeDepth),
                                             testing::deep_tree_camera(), 4));
  // The header says the tree is too deep: the program's early check.
  expect_run_fails_with(testing::deep_tree_blob(kKdStackSize + 4, kKdStackSize + 4),
                        "KD-tree deeper than the traversal stack", "honest deep header");
  // The header understates the depth: kd_walk's bound stops the walk and the program aborts.
  expect_run_fails_with(testing::deep_tree_blob(kKdStackSize + 4, 10), "KD-tree deeper than the traversal stack",
                        "understated depth");
  // A broken link: the shared link check.
  SceneBlob bad = testing::deep_tree_blob(8, 8);
  reinterpret_cast<BlobSphere*>(bad.data() + bad.header().spheres.offset)->material = 5;
  expect_run_fails_with(bad, "a sphere names a material that does not exist", "bad material");
}

TEST(MachineRender, OutputBuffersAreNotRefilledWhileTheirPutIsInFlight) {
  // The program traces chunk c+2 into the LS buffer chunk c's put reads from, and must wait
  // on that buffer's tag first. The sim reads a put's data from the LS as each 128-byte
  // packet issues; with a memory interface this slow, an 8 KB put (64 packets, more than the
  // MFC keeps in flight, each taking 128 us here, against ~0.5 ms to trace a chunk) is still
  // issuing when the next-but-one chunk is traced, so without
  // the wait later packets would carry the new chunk's pixels. 1100-pixel rows: three chunks
  // a row, through both buffers.
  if (!sim_available()) GTEST_SKIP() << "sim backend not built";
  const Scene scene = builtin_scene("twoplanes");
  const uint32_t w = 1100, h = 3;
  RenderOptions fast = small(host::Backend::kSim, 1, kAccelKdTree, w, h, 1);
  RenderOptions slow = fast;
  slow.config.set("mic_bandwidth_bytes_per_s=1e6");
  const RenderResult a = render_on_machine(scene, fast);
  const RenderResult b = render_on_machine(scene, slow);
  EXPECT_GT(b.stats.total_cycles, 5 * a.stats.total_cycles);  // the puts, not the tracing, set the pace
  const Image ppe = render_blob_on_ppe(build_scene_blob(scene, true), scene.camera.pixel_camera(w, h), w, h, 1,
                                       kAccelKdTree);
  ASSERT_EQ(a.image.rgb.size(), ppe.rgb.size());
  ASSERT_EQ(b.image.rgb.size(), ppe.rgb.size());
  EXPECT_EQ(std::memcmp(a.image.rgb.data(), ppe.rgb.data(), ppe.rgb.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(b.image.rgb.data(), a.image.rgb.data(), a.image.rgb.size() * sizeof(float)), 0)
      << "the slow-memory render differs: an output buffer was refilled before its put finished";
}

}  // namespace
}  // namespace cellrt::tracer
