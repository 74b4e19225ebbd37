// Issue 9 item 2: the ray tracer's output path. The render program with the wait before it
// refills an output buffer compiled out (CELLRT_TEST_SKIP_OUTPUT_WAIT, a test-only variant of
// tracer/spu/render_spu.cpp) is reported as a race with the output buffer's tag and LS range;
// the shipped program renders every built-in scene and every thesis scene race-free.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/thesis_ps3_figures.h"
#include "tracer/builtin_scenes.h"
#include "tracer/render_job.h"
#include "tests/races/race_test_support.h"

namespace cellrt::test {
namespace {

tracer::RenderOptions small_render(RaceCheck check, const char* program = "render_spu") {
  tracer::RenderOptions o;
  o.spes = 2;
  o.width = 40;  // a chunk of 40 pixels: 40 x 16 bytes per put
  o.height = 12;
  o.depth = 3;
  o.program = program;
  o.race_check = check;
  return o;
}

TEST(RenderRaces, SkippingTheOutputBufferWaitIsReportedWithTheBuffersTagAndLsRange) {
  const tracer::RenderResult r =
      tracer::render_on_machine(tracer::builtin_scene("box"), small_render(RaceCheck::kReport, "render_spu_no_output_wait"));
  ASSERT_EQ(r.stats.spes.size(), 6u);  // the PS3's six; the render used the first two
  // The put of the output buffer and the store of a traced pixel into it (the ray packets'
  // store: with kPrimaryRayPackets every pixel of these pieces goes through trace_block).
  const uint32_t put_line = source_line("tracer/spu/render_spu.cpp", "mfc_put(g_out[buffer], ea, bytes,");
  const uint32_t store_line = source_line("tracer/spu/render_spu.cpp", "pixels[index] = FramePixel{");
  for (int k = 0; k < 2; ++k) {
    const host::SpeRunStats& spe = r.stats.spes[k];
    // One distinct race (its two sites), first seen on buffer 0 (tag 2), counted for both.
    ASSERT_EQ(spe.dma_races.size(), 1u) << "SPE " << spe.spe << "\n" << r.stats.dma_race_report();
    // The trace of the next chunk stores into a buffer whose put is in flight. Each SPE renders 6 rows, one chunk each, through alternating
    // buffers: 3 puts per buffer, the last two of which refill a buffer too early. Nothing
    // waits on the buffer's tag until the end, so the second refill overwrites the sources of
    // two puts in flight: each of its stores is two occurrences. A pixel is four 4-byte
    // stores (FramePixel{r, g, b, 1}): (1 + 2) x 40 pixels x 4 stores = 480 per buffer. (The
    // checked build tests a pixel's four stores at once, but reports each one: the count and
    // the store's 4-byte range are the accesses', not the test's.)
    {
      const DmaRace& race = spe.dma_races[0];
      EXPECT_EQ(race.kind, DmaRaceKind::kPutSourceChanged) << race.message();
      EXPECT_EQ(race.spe, spe.spe);
      EXPECT_EQ(race.dma.what, "mfc_put");
      EXPECT_EQ(race.dma.tag, 2u);
      EXPECT_EQ(race.dma.ls_end - race.dma.ls_begin, 40u * 16u);
      EXPECT_TRUE(ends_with(race.dma.site.file, "tracer/spu/render_spu.cpp")) << race.dma.site.file;
      EXPECT_EQ(race.other.what, "store");
      EXPECT_GE(race.other.ls_begin, race.dma.ls_begin);
      EXPECT_LE(race.other.ls_end, race.dma.ls_end);
      EXPECT_EQ(race.count, 2u * 3u * 40u * 4u) << race.message();  // both buffers
      EXPECT_EQ(race.dma.site.line, put_line);
      EXPECT_EQ(race.other.site.line, store_line);
    }
  }
}

TEST(RenderRaces, TheShippedProgramRendersEveryBuiltInAndThesisSceneRaceFree) {
  // The built-in scenes, and the thesis's own set (apps/thesis_ps3_figures.h: random spheres
  // 0-80 with 10 lights, the mirrored box with 10 lights).
  std::vector<std::string> scenes = tracer::builtin_scene_names();
  for (const char* spec : apps::thesis_ps3::kSceneSpecs) scenes.push_back(spec);
  for (const std::string& name : scenes) {
    const tracer::RenderResult r = tracer::render_on_machine(tracer::builtin_scene(name), small_render(RaceCheck::kReport));
    EXPECT_EQ(r.stats.dma_race_report(), "no DMA races\n") << name;
    // And the picture is the one the normal (timed) build renders, in the same cycles.
    const tracer::RenderResult plain = tracer::render_on_machine(tracer::builtin_scene(name), small_render(RaceCheck::kOff));
    EXPECT_EQ(r.image.rgb, plain.image.rgb) << name;
    EXPECT_EQ(r.stats.total_cycles, plain.stats.total_cycles) << name;
  }
}

TEST(RenderRaces, TheLsBudgetCountsTheCheckedBuildsLargerImage) {
  // The checked build carries a check per LS access: the blob budget must be computed from it.
  uint32_t timed = 0, checked = 0;
  const tracer::Scene box = tracer::builtin_scene("box");
  const uint32_t timed_budget = tracer::check_scene_fits(box, small_render(RaceCheck::kOff), &timed);
  const uint32_t checked_budget = tracer::check_scene_fits(box, small_render(RaceCheck::kReport), &checked);
  EXPECT_GT(checked, timed);
  EXPECT_EQ(timed_budget - checked_budget, checked - timed);
}

}  // namespace
}  // namespace cellrt::test
