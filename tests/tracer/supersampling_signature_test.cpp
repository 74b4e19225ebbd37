// tracer/shared/sample_signature.h on a real scene: trace_signed_path's colour is trace_path's
// bit for bit, and its signature changes across a silhouette and a shadow edge but not along
// one lit surface or across the terminator.
#include <gtest/gtest.h>

#include <cstring>

#include "tracer/scene_blob.h"
#include "tracer/shared/sample_signature.h"

namespace cellrt::tracer {
namespace {

// A floor (y = 0), a sphere of radius 1 at (0, 1, 0) on it, one light straight above at
// (0, 10, 0): the sphere's shadow on the floor is about the disc x^2 + z^2 < 1.1^2.
Scene floor_and_sphere(uint32_t lights) {
  Scene s;
  s.materials.push_back(Material{"floor", {0.8f, 0.8f, 0.8f}, 0.8f, 0.0f, 0.0f, 20});
  s.materials.push_back(Material{"ball", {0.9f, 0.2f, 0.2f}, 0.7f, 0.5f, 0.0f, 30});
  s.planes.push_back(Plane{{0, 1, 0}, 0.0f, 0});
  s.spheres.push_back(Sphere{{0, 1, 0}, 1.0f, 1});
  s.lights.push_back(Light{{0, 10, 0}, {1, 1, 1}});
  if (lights > 1) s.lights.push_back(Light{{30, 10, 0}, {0.1f, 0.1f, 0.1f}});
  return s;
}

// A ray straight down onto (x, z) from y = 5 (hits the sphere's top when x^2 + z^2 < 1).
Ray down_at(float x, float z) { return Ray{{x, 5, z}, {0, -1, 0}}; }

SignedSample signed_at(const SceneView& v, const Ray& ray) {
  PixelWork w;
  return trace_signed_path(v, ray, 3, kAccelNone, &w);
}

TEST(SupersamplingSignature, ColourIsTracePathsAndTheSignatureMarksEdges) {
  const SceneBlob blob = build_scene_blob(floor_and_sphere(2), false);
  const SceneView v = blob.view();
  for (const Ray& ray : {down_at(0.2f, 0.1f), down_at(1.05f, 0.0f), down_at(3.0f, 0.5f), Ray{{0, 5, 0}, {0, 1, 0}}}) {
    PixelWork a, b;
    const Vec3 plain = trace_path(v, ray, 3, kAccelNone, &a);
    const SignedSample sig = trace_signed_path(v, ray, 3, kAccelNone, &b);
    EXPECT_EQ(std::memcmp(&plain, &sig.colour, sizeof plain), 0);
    EXPECT_EQ(a.shadow_rays, b.shadow_rays);
  }
  const uint32_t sphere = signed_at(v, down_at(0.2f, 0.1f)).signature;
  const uint32_t shadowed_floor = signed_at(v, down_at(1.05f, 0.0f)).signature;
  const uint32_t lit_floor = signed_at(v, down_at(3.0f, 0.5f)).signature;
  EXPECT_NE(sphere, shadowed_floor);     // a silhouette
  EXPECT_NE(shadowed_floor, lit_floor);  // a shadow edge (same plane, one light fewer)
  EXPECT_EQ(signed_at(v, down_at(3.0f, -2.0f)).signature, lit_floor);  // one lit surface
  EXPECT_EQ(signed_at(v, down_at(-0.3f, 0.4f)).signature, sphere);
  // A ray that misses everything has the signature an empty coverage cell gives its samples.
  EXPECT_EQ(signed_at(v, Ray{{0, 5, 0}, {0, 1, 0}}).signature, kMissSignature);
}

TEST(SupersamplingSignature, TheTerminatorIsNoEdge) {
  // Seen from the side, the sphere's points lit by the far light (30, 10, 0) and those that
  // face away from it differ only in a light behind the surface, which casts no shadow ray:
  // the same signature on both sides of the terminator.
  const SceneBlob blob = build_scene_blob(floor_and_sphere(2), false);
  const SceneView v = blob.view();
  const Ray towards_light{{0.5f, 1.5f, 5}, {0, 0, -1}};     // hits (0.5, 1.5, 0.71): faces the far light
  const Ray away_from_light{{-0.5f, 1.5f, 5}, {0, 0, -1}};  // (-0.5, 1.5, 0.71): the far light is behind
  PixelWork w;
  const SignedSample a = trace_signed_path(v, towards_light, 3, kAccelNone, &w);
  const SignedSample b = trace_signed_path(v, away_from_light, 3, kAccelNone, &w);
  EXPECT_NE(std::memcmp(&a.colour, &b.colour, sizeof a.colour), 0);
  EXPECT_EQ(a.signature, b.signature);
}

}  // namespace
}  // namespace cellrt::tracer
