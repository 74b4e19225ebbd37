// The render program timed by the SPU timing pass: it charges nothing, the same render gives the
// same cycles every time, the threads backend's fast estimate from the timed build equals the
// simulator's compute, and the profile accounts for every estimated cycle.
#include <gtest/gtest.h>

#include "tracer/builtin_scenes.h"
#include "tracer/render_job.h"

namespace cellrt::tracer {
namespace {

RenderOptions box_options(host::Backend backend, host::SpuModule module = host::SpuModule::kDefault) {
  RenderOptions o;
  o.backend = backend;
  o.spu_module = module;
  o.spu_profile = true;
  o.spes = 3;
  o.width = 48;
  o.height = 36;
  o.depth = 4;
  return o;
}

TEST(RenderTiming, TheSameRenderGivesTheSameCyclesTwice) {
  const Scene scene = builtin_scene("box");
  const RenderResult a = render_on_machine(scene, box_options(host::Backend::kSim));
  const RenderResult b = render_on_machine(scene, box_options(host::Backend::kSim));
  ASSERT_GT(a.stats.total_cycles, 0u);
  EXPECT_EQ(a.stats.total_cycles, b.stats.total_cycles);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.stats.spes[k].compute_cycles, b.stats.spes[k].compute_cycles);
    EXPECT_EQ(a.stats.spes[k].dma_wait_cycles, b.stats.spes[k].dma_wait_cycles);
  }
}

TEST(RenderTiming, ComputeIsThePassEstimateAndTheProfileHoldsAllOfIt) {
  const Scene scene = builtin_scene("box");
  const RenderResult sim = render_on_machine(scene, box_options(host::Backend::kSim));
  const RenderResult thr = render_on_machine(scene, box_options(host::Backend::kThreads, host::SpuModule::kTimed));
  for (int k = 0; k < 3; ++k) {
    const host::SpeRunStats& s = sim.stats.spes[k];
    EXPECT_TRUE(s.timed_module);
    EXPECT_EQ(s.charged_cycles(), 0u);
    EXPECT_EQ(s.profile.total_cycles(), s.estimated_cycles);
    // Same program, same rows, same code: the same estimate without the simulator.
    EXPECT_EQ(thr.stats.spes[k].estimated_cycles, s.estimated_cycles) << "SPE " << k;
  }
  // The busiest function of a KD-tree render is the tree walk (kd_walk, inlined into the
  // queries occluded_kdtree / nearest_hit_kdtree).
  const auto functions = sim.stats.spes[0].profile.by_function();
  ASSERT_FALSE(functions.empty());
  const std::string& busiest = functions[0].function;
  EXPECT_TRUE(busiest.find("kd_walk") != std::string::npos || busiest.find("_kdtree(") != std::string::npos) << busiest;
  EXPECT_NE(sim.stats.spu_profile_report(5).find("traverse.h:"), std::string::npos);
}

}  // namespace
}  // namespace cellrt::tracer
