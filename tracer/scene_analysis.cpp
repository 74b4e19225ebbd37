#include "tracer/scene_analysis.h"

#include "tracer/shared/blob_layout.h"

namespace cellrt::tracer {

SceneAnalysis analyse_scene(const Scene& scene, uint32_t depth, uint32_t accel, bool primary_ray_packets) {
  SceneAnalysis a;
  for (const Material& m : scene.materials) a.reflective = a.reflective || m.reflection > 0.0f;
  a.requested_depth = depth;
  a.depth = a.reflective ? depth : 0u;
  a.requested_accel = accel;
  a.spheres = static_cast<uint32_t>(scene.spheres.size());
  a.triangles = static_cast<uint32_t>(scene.triangles.size());
  // Every tree primitive counts: the threshold was measured on spheres, and a triangle test
  // costs more than a sphere test (docs/tracer.md, "Triangles"), which favours the tree. Only
  // where the tree's primary rays would be single rays too: its packets beat brute force.
  a.accel = accel == kAccelKdTree && !primary_ray_packets && uint64_t(a.spheres) + a.triangles <= kBruteForceMaxSpheres
                ? kAccelNone
                : accel;
  return a;
}

std::string describe_skips(const SceneAnalysis& a) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  if (a.depth != a.requested_depth)
    add("no reflective material: reflection limit " + std::to_string(a.requested_depth) + " -> 0");
  if (a.accel != a.requested_accel)
    add(std::to_string(a.spheres) + " spheres" +
        (a.triangles != 0 ? " + " + std::to_string(a.triangles) + " triangles" : std::string()) + " <= " +
        std::to_string(kBruteForceMaxSpheres) + ": brute force instead of the KD-tree");
  if (a.cells_empty != 0)
    add(std::to_string(a.cells_empty) + " of " + std::to_string(a.cells) + " " + std::to_string(a.cell_side) + "x" +
        std::to_string(a.cell_side) + " cells (" + std::to_string(a.pixels_empty) +
        " pixels) see no primitive: background without traversal");
  return "skips: " + (out.empty() ? std::string("none") : out) + "\n";
}

}  // namespace cellrt::tracer
