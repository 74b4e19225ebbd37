// Supersampling in the SPU render program (--supersample): uniform n x n against the double
// reference of the same n x n samples, adaptive identical on every backend and schedule, the
// primary-ray counts, and the error it removes against a many-sample reference.
#include <gtest/gtest.h>

#include <string>

#include "spe_runtime/backend/error.h"
#include "tracer/builtin_scenes.h"
#include "tracer/image_metrics.h"
#include "tracer/reference_renderer.h"
#include "tracer/render_job.h"
#include "tracer/render_report.h"

namespace cellrt::tracer {
namespace {

RenderOptions options(host::Backend b, SupersampleSpec ss, uint32_t w, uint32_t h, uint32_t depth) {
  RenderOptions o;
  o.backend = b;
  o.spes = 2;
  o.width = w;
  o.height = h;
  o.depth = depth;
  o.supersample = ss;
  return o;
}

TEST(SupersampleRender, UniformMatchesTheReferenceOfTheSameSamples) {
  // The golden tolerance (golden_image_test.cpp): PSNR >= 40 dB on clamped linear RGB and at
  // most 2% of pixels off by more than 1/255, against the reference of the same 3 x 3 samples.
  const Scene scene = builtin_scene("random:n=40,lights=3");
  const RenderResult r =
      render_on_machine(scene, options(host::Backend::kThreads, {kSupersampleUniform, 3, 0.0f}, 64, 48, 5));
  EXPECT_EQ(r.total.primary_rays, 9u * 64u * 48u);
  const Image ref3 = render_reference(scene, 64, 48, 5, 3);
  const ImageError e = compare_images(r.image, ref3);
  EXPECT_GE(e.psnr_db, 40.0);
  EXPECT_LE(e.frac_over, 0.02);
  // And it is the supersampled image: much nearer the 3 x 3 reference than the 1-sample one.
  const double to_ref1 = image_rmse(r.image, render_reference(scene, 64, 48, 5, 1));
  EXPECT_LT(image_rmse(r.image, ref3) * 4, to_ref1);
}

TEST(SupersampleRender, AdaptiveIsIdenticalOnEveryBackendAndSchedule) {
  // A sample's colour depends only on its position, never on which SPE traced it or whether
  // its corner came from the cache: the image is the same however the frame is shared out.
  const Scene scene = builtin_scene("random:n=30,lights=2");
  const SupersampleSpec ss{kSupersampleAdaptive, 2, 0.1f};
  RenderOptions o = options(host::Backend::kThreads, ss, 40, 30, 3);
  const RenderResult rows = render_on_machine(scene, o);
  o.schedule = kScheduleTiles;
  const RenderResult tiles = render_on_machine(scene, o);
  EXPECT_EQ(rows.image.rgb, tiles.image.rgb);
  o.backend = host::Backend::kSim;
  try {
    const RenderResult sim = render_on_machine(scene, o);
    EXPECT_EQ(sim.image.rgb, tiles.image.rgb);
    EXPECT_EQ(sim.total.primary_rays, tiles.total.primary_rays);
  } catch (const Error& e) {
    if (std::string(e.what()).find("sim") == std::string::npos) throw;
  }
  // Rows of 40 pixels on 2 SPEs share only left/right corners: a row costs 41 x 2 corners +
  // 40 centres, more than in 16 x 16 tiles, which also share the row above's.
  EXPECT_GE(rows.total.primary_rays, 30u * (41u * 2u + 40u));
  EXPECT_LT(tiles.total.primary_rays, rows.total.primary_rays);
  EXPECT_LT(rows.total.primary_rays, 16u * 40u * 30u);  // far fewer than uniform 4 x 4
}

TEST(SupersampleRender, SupersamplingRemovesAliasingError) {
  // Against a 6 x 6 double reference: uniform 2 x 2 and adaptive both beat one sample.
  const Scene scene = builtin_scene("random:n=40,lights=3");
  const Image ref = render_reference(scene, 48, 36, 3, 6);
  auto error = [&](SupersampleSpec ss) {
    return image_rmse(render_on_machine(scene, options(host::Backend::kThreads, ss, 48, 36, 3)).image, ref);
  };
  const double one = error(SupersampleSpec{});
  EXPECT_LT(error({kSupersampleUniform, 2, 0.0f}), 0.7 * one);
  EXPECT_LT(error({kSupersampleAdaptive, 2, 0.1f}), 0.7 * one);
}

TEST(SupersampleRender, TheSummaryGivesTheModeAndPrimaryRaysPerPixel) {
  const Scene scene = builtin_scene("twoplanes");
  const RenderOptions u = options(host::Backend::kThreads, {kSupersampleUniform, 2, 0.0f}, 16, 8, 1);
  const std::string su = render_summary(render_on_machine(scene, u), u, 1.0);
  EXPECT_NE(su.find("supersampling: uniform 2x2, 4.00 primary rays per pixel\n"), std::string::npos) << su;
  EXPECT_NE(su.find("rays: 512 primary,"), std::string::npos) << su;
  // Adaptive at depth 0 never splits: one row of 16 pixels per SPE item (rows schedule, so
  // no row shares corners with another): 8 rows x (17 x 2 corners + 16 centres) = 400 rays.
  const RenderOptions a = options(host::Backend::kThreads, {kSupersampleAdaptive, 0, 0.25f}, 16, 8, 1);
  const std::string sa = render_summary(render_on_machine(scene, a), a, 1.0);
  EXPECT_NE(sa.find("supersampling: adaptive, 0 levels, threshold 0.25, 3.12 primary rays per pixel\n"),
            std::string::npos)
      << sa;
  EXPECT_NE(sa.find("rays: 400 primary,"), std::string::npos) << sa;
  const RenderOptions off = options(host::Backend::kThreads, SupersampleSpec{}, 16, 8, 1);
  EXPECT_EQ(render_summary(render_on_machine(scene, off), off, 1.0).find("supersampling"), std::string::npos);
}

TEST(SupersampleRender, ABadSpecIsRefusedBeforeTheRun) {
  const Scene scene = builtin_scene("twoplanes");
  try {
    render_on_machine(scene, options(host::Backend::kThreads, {kSupersampleUniform, 0, 0.0f}, 8, 8, 1));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "uniform supersampling: n outside 1..16");
  }
  EXPECT_THROW(render_reference(scene, 8, 8, 1, 0), Error);
}

}  // namespace
}  // namespace cellrt::tracer
