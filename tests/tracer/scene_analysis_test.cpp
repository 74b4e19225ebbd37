// The scene analysis's skips (tracer/scene_analysis.h): each one's work saved, counted or in
// simulated cycles, with the image unchanged. (The whole-scene-in-LS skip of the software
// cache is tests/tracer/software_cache_render_test.cpp.)
#include <gtest/gtest.h>

#include "tracer/builtin_scenes.h"
#include "tracer/reference_renderer.h"
#include "tracer/render_job.h"
#include "tracer/render_report.h"
#include "tracer/scene_analysis.h"
#include "tests/tracer/sim_available.h"

namespace cellrt::tracer {
namespace {

RenderOptions one_spe(host::Backend b, bool skip) {
  RenderOptions o;
  o.backend = b;
  o.spes = 1;
  o.width = 32;
  o.height = 24;
  o.depth = 10;
  o.skip_analysis = skip;
  return o;
}

TEST(SceneAnalysis, DecidesFromMaterialsAndSphereCount) {
  Scene s = builtin_scene("random:n=2");
  SceneAnalysis a = analyse_scene(s, 10, kAccelKdTree, false);
  EXPECT_TRUE(a.reflective);
  EXPECT_EQ(a.depth, 10u);
  EXPECT_EQ(a.accel, kAccelNone);
  EXPECT_EQ(describe_skips(a), "skips: 2 spheres <= 2: brute force instead of the KD-tree\n");
  // With the tree's primary-ray packets the tree is cheaper at any size: no brute force.
  a = analyse_scene(s, 10, kAccelKdTree, true);
  EXPECT_EQ(a.accel, kAccelKdTree);
  EXPECT_EQ(describe_skips(a), "skips: none\n");
  s = builtin_scene("random:n=3");
  for (Material& m : s.materials) m.reflection = 0.0f;
  a = analyse_scene(s, 10, kAccelKdTree, false);
  EXPECT_FALSE(a.reflective);
  EXPECT_EQ(a.depth, 0u);
  EXPECT_EQ(a.accel, kAccelKdTree);
  EXPECT_EQ(describe_skips(a), "skips: no reflective material: reflection limit 10 -> 0\n");
  EXPECT_EQ(describe_skips(analyse_scene(builtin_scene("box"), 10, kAccelKdTree, false)), "skips: none\n");
}

TEST(SceneAnalysis, AFewSpheresRenderByBruteForceInFewerCyclesAndTheSameImage) {
  if (!sim_available()) GTEST_SKIP() << "the saving is measured in simulated cycles: sim backend not built";
  const Scene s = builtin_scene("random:n=2,lights=2");
  // Supersampled (2x2): single primary rays, where brute force beats the tree.
  RenderOptions with_skip = one_spe(host::Backend::kSim, true), without = one_spe(host::Backend::kSim, false);
  with_skip.supersample = without.supersample = SupersampleSpec{kSupersampleUniform, 2, 0.0f};
  const RenderResult skipped = render_on_machine(s, with_skip);
  const RenderResult tree = render_on_machine(s, without);
  EXPECT_EQ(skipped.analysis.accel, kAccelNone);
  EXPECT_EQ(skipped.kd_nodes, 0u);
  EXPECT_EQ(skipped.total.node_steps + skipped.total.leaf_visits, 0u);
  // With leaves of up to 4 spheres the two spheres' tree is one leaf: the tree path still
  // visits it (and pays for the walk's setup) where brute force does not.
  EXPECT_GT(tree.kd_nodes, 0u);
  EXPECT_GT(tree.total.node_steps + tree.total.leaf_visits, 0u);
  EXPECT_EQ(skipped.image.rgb, tree.image.rgb);
  EXPECT_LT(skipped.stats.total_cycles, tree.stats.total_cycles);
  // One ray per pixel: the tree's packets are cheaper than brute force's single rays, so the
  // analysis keeps the tree.
  const RenderResult packets = render_on_machine(s, one_spe(host::Backend::kSim, true));
  RenderOptions brute = one_spe(host::Backend::kSim, false);
  brute.accel = kAccelNone;
  const RenderResult single = render_on_machine(s, brute);
  EXPECT_EQ(packets.analysis.accel, kAccelKdTree);
  EXPECT_EQ(packets.image.rgb, single.image.rgb);
  EXPECT_LT(packets.stats.total_cycles, single.stats.total_cycles);
}

TEST(SceneAnalysis, WithoutReflectiveMaterialsTheSpusGetNoReflectionLimit) {
  // The kernel already ends a path at a non-reflective hit, so no reflection ray is counted
  // either way; the analysis makes it one up-front decision (limit 0) and the image is the same.
  Scene s = builtin_scene("random:n=20,lights=2");
  for (Material& m : s.materials) m.reflection = 0.0f;
  const RenderResult skipped = render_on_machine(s, one_spe(host::Backend::kThreads, true));
  const RenderResult full = render_on_machine(s, one_spe(host::Backend::kThreads, false));
  EXPECT_EQ(skipped.analysis.depth, 0u);
  EXPECT_EQ(full.analysis.depth, 10u);
  EXPECT_EQ(skipped.total.reflection_rays, 0u);
  EXPECT_EQ(full.total.reflection_rays, 0u);
  EXPECT_EQ(skipped.total.shadow_rays, full.total.shadow_rays);
  EXPECT_EQ(skipped.image.rgb, full.image.rgb);
}

TEST(SceneAnalysis, ALightBehindTheSurfaceCastsNoShadowRay) {
  // Only the floor, lit from below: every hit has n.L <= 0 for the light, so every light
  // sample is skipped without a shadow ray, and the image is the reference's (ambient only).
  Scene s = builtin_scene("twoplanes:lights=1");
  s.spheres.clear();
  s.planes.resize(1);
  s.lights[0].position = Vec3{0.0f, -5.0f, -4.0f};
  s.validate();
  const RenderResult r = render_on_machine(s, one_spe(host::Backend::kThreads, true));
  EXPECT_GT(r.total.light_samples, 0u);
  EXPECT_EQ(r.total.light_samples, r.total.shaded_hits);
  EXPECT_EQ(r.total.shadow_rays, 0u);
  const ImageError e = compare_images(r.image, render_reference(s, 32, 24, 10));
  EXPECT_EQ(e.frac_over, 0.0);
  EXPECT_NE(render_summary(r, one_spe(host::Backend::kThreads, true), 1.0)
                .find("shadow rays: 0 of " + std::to_string(r.total.light_samples) + " light samples"),
            std::string::npos);
}

}  // namespace
}  // namespace cellrt::tracer
