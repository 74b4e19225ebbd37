// cellrt's threads backend against Embree 3 on the same Whitted scenes, in one run.
//
//   build/release/bin/cellrt_embree_bench [--width W --height H] [--depth D] [--threads N]
//                                         [--scenes thesis|big|all] [--scene SPEC] [--no-sim]
//
// Scenes: the thesis's (random 0..80 spheres and the mirrored box, 10 lights, as the thesis
// rendered them) and a 1,000-sphere random scene with 1 light; 800x600, 10 reflections.
// --scene SPEC renders that one built-in scene instead (e.g. box:lights=10).
// The peer: an Embree 3 Whitted renderer (RTC_GEOMETRY_TYPE_SPHERE_POINT, BVH of build quality
// high, rtcIntersect1 / rtcOccluded1 per ray) that shades with cellrt's own shading code
// (tracer/shared/whitted.h shade_path, the same rays by kind, counted on both sides and printed)
// and tests the scenes' infinite planes as cellrt does (Embree has no plane primitive). cellrt:
// the SPU render program on the threads backend (render_on_machine), default rows schedule,
// KD-tree (primary-ray packets when render_spu.cpp has kPrimaryRayPackets on).
// Rays/s = all rays (primary + shadow + reflection) / time of the render only (tree and BVH
// builds excluded, printed apart). One thread: CPU time of the render (cellrt: the process's
// CPU time during the run, one SPE thread; Embree: the rendering thread's), which other load
// on a shared machine disturbs less than wall time; all cores: wall time, N SPEs against N
// threads. The images are compared (pixels differing by more than 1/255).
// Then the simulated PS3 time of each thesis scene (sim backend, 6 SPEs) next to the thesis's
// measured time (apps/thesis_ps3_figures.h): cellrt's recreated scene and the thesis-like one
// (`spheres`, no planes). cellrt_thesis_bench prints the full comparison (1 and 6 SPEs,
// efficiency, cycles per pixel and per ray, rays by kind).
#include <embree3/rtcore.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "apps/thesis_ps3_figures.h"
#include "tracer/builtin_scenes.h"
#include "tracer/render_job.h"
#include "tracer/scene_blob.h"
#include "tracer/shared/whitted.h"

namespace {

using namespace cellrt::tracer;
namespace ps3 = cellrt::apps::thesis_ps3;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// An Embree scene of the blob's spheres (eye-relative, as cellrt traces them).
struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  double build_seconds = 0;

  explicit EmbreeScene(const SceneView& v) {
    device = rtcNewDevice(nullptr);
    if (!device) {
      std::fprintf(stderr, "embree_bench: rtcNewDevice failed (error %d)\n", int(rtcGetDeviceError(nullptr)));
      std::exit(1);
    }
    const auto t0 = Clock::now();
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    if (v.sphere_count != 0) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      float* p = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                             4 * sizeof(float), v.sphere_count));
      for (uint32_t i = 0; i < v.sphere_count; ++i) {
        p[4 * i + 0] = v.spheres[i].center.x;
        p[4 * i + 1] = v.spheres[i].center.y;
        p[4 * i + 2] = v.spheres[i].center.z;
        p[4 * i + 3] = v.spheres[i].radius;
      }
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
    build_seconds = seconds_since(t0);
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
      std::fprintf(stderr, "embree_bench: building the Embree scene failed\n");
      std::exit(1);
    }
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
};

// Embree's answers to shade_path's two queries. Planes are tested first, exactly as cellrt's
// kernel does (every plane for every ray); the sphere query then looks no farther than the
// nearest plane hit. SPHERE_POINT has no self-intersection avoidance: the secondary rays start
// at cellrt's offset origin, and tnear skips hits closer than kTNear.
struct EmbreeQueries {
  const SceneView& s;
  RTCScene scene;
  static constexpr float kTNear = 1e-4f;

  Hit nearest(const Ray& ray, TraceWork* w) const {
    Hit best;
    test_planes(s, ray, &best, w);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.tnear = kTNear;
    rh.ray.dir_x = ray.dir.x;
    rh.ray.dir_y = ray.dir.y;
    rh.ray.dir_z = ray.dir.z;
    rh.ray.time = 0.0f;
    rh.ray.tfar = best.t;
    rh.ray.mask = 0xFFFFFFFFu;  // Debian's build has ray masks: 0 would hit nothing
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) best = Hit{rh.ray.tfar, kHitSphere, rh.hit.primID};
    return best;
  }

  bool occluded_by(const Ray& ray, float t_max, TraceWork* w) const {
    for (uint32_t i = 0; i < s.plane_count; ++i) {
      ++w->plane_tests;
      if (intersect_plane(ray, s.planes[i], t_max) != kNoHit) return true;
    }
    if (t_max <= kTNear) return false;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.tnear = kTNear;
    r.dir_x = ray.dir.x;
    r.dir_y = ray.dir.y;
    r.dir_z = ray.dir.z;
    r.time = 0.0f;
    r.tfar = t_max;
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(scene, &ctx, &r);
    return r.tfar < 0.0f;  // rtcOccluded1 marks a hit with tfar = -inf
  }
};

struct EmbreeRun {
  std::vector<float> rgb;
  PixelWork work;
  double cpu_seconds = 0;   // one thread: the rendering thread's CPU time
  double wall_seconds = 0;
};

// Rows y = k, k+n, ... on thread k, as cellrt's rows schedule shares them among SPEs.
EmbreeRun render_embree(const SceneView& v, RTCScene scene, const PixelCamera& cam, uint32_t w, uint32_t h,
                        uint32_t depth, int threads) {
  EmbreeRun run;
  run.rgb.assign(size_t(w) * h * 3, 0.0f);
  std::vector<PixelWork> works(static_cast<size_t>(threads));
  std::vector<double> cpu(static_cast<size_t>(threads));
  const EmbreeQueries q{v, scene};
  auto body = [&](int k) {
    const double c0 = thread_cpu_seconds();
    PixelWork& pw = works[size_t(k)];
    for (uint32_t y = uint32_t(k); y < h; y += uint32_t(threads))
      for (uint32_t x = 0; x < w; ++x) {
        ++pw.primary_rays;
        const Ray ray = primary_ray(cam, x, y);
        const Vec3 c = shade_path(v, q, ray, q.nearest(ray, &pw.trace), depth, &pw);
        float* p = &run.rgb[(size_t(y) * w + x) * 3];
        p[0] = c.x;
        p[1] = c.y;
        p[2] = c.z;
      }
    cpu[size_t(k)] = thread_cpu_seconds() - c0;
  };
  const auto t0 = Clock::now();
  if (threads == 1) {
    body(0);
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k) pool.emplace_back(body, k);
    for (auto& t : pool) t.join();
  }
  run.wall_seconds = seconds_since(t0);
  for (int k = 0; k < threads; ++k) {
    const PixelWork& pw = works[size_t(k)];
    run.work.primary_rays += pw.primary_rays;
    run.work.shadow_rays += pw.shadow_rays;
    run.work.reflection_rays += pw.reflection_rays;
    run.cpu_seconds += cpu[size_t(k)];
  }
  return run;
}

uint64_t total_rays(uint64_t primary, uint64_t shadow, uint64_t reflection) { return primary + shadow + reflection; }

// Pixels of `a` and `b` (linear RGB) that differ by more than 1/255 in some channel.
size_t differing_pixels(const std::vector<float>& a, const std::vector<float>& b) {
  size_t n = 0;
  for (size_t i = 0; i + 2 < a.size(); i += 3) {
    bool d = false;
    for (size_t c = 0; c < 3; ++c) {
      const float x = std::min(std::max(a[i + c], 0.0f), 1.0f), y = std::min(std::max(b[i + c], 0.0f), 1.0f);
      d = d || std::fabs(x - y) > 1.0f / 255.0f;
    }
    n += d;
  }
  return n;
}

struct Options {
  uint32_t width = 800, height = 600, depth = 10;
  int threads = 0;  // 0: all cores
  std::string scenes = "all";
  std::string scene;  // --scene: one built-in scene instead of the sets
  bool sim = true;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "embree_bench: %s\nusage: cellrt_embree_bench [--width W --height H] [--depth D] [--threads N] "
               "[--scenes thesis|big|all] [--scene SPEC] [--no-sim]\n",
               why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto number = [&](long lo, long hi) -> long {
      if (i + 1 >= argc) usage((a + " needs a value").c_str());
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || v < lo || v > hi) usage((a + ": a whole number from " + std::to_string(lo) + " to " + std::to_string(hi)).c_str());
      return v;
    };
    if (a == "--width") o.width = uint32_t(number(1, 8192));
    else if (a == "--height") o.height = uint32_t(number(1, 8192));
    else if (a == "--depth") o.depth = uint32_t(number(0, 64));
    else if (a == "--threads") o.threads = int(number(1, 256));
    else if (a == "--no-sim") o.sim = false;
    else if (a == "--scene") {
      if (i + 1 >= argc) usage("--scene needs a value");
      o.scene = argv[++i];
    }
    else if (a == "--scenes") {
      if (i + 1 >= argc) usage("--scenes needs a value");
      o.scenes = argv[++i];
      if (o.scenes != "thesis" && o.scenes != "big" && o.scenes != "all") usage("--scenes: thesis, big or all");
    } else {
      usage(("unknown option " + a).c_str());
    }
  }
  if (o.threads == 0) o.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return o;
}

}  // namespace

int run(const Options& opt);

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  try {
    return run(opt);
  } catch (const std::exception& e) {  // a bad --scene, a render that fails
    std::fprintf(stderr, "embree_bench: %s\n", e.what());
    return 1;
  }
}

int run(const Options& opt) {
  std::vector<std::pair<std::string, std::string>> scenes;  // (name, spec)
  if (!opt.scene.empty()) {
    scenes.emplace_back(opt.scene, opt.scene);
  } else {
    if (opt.scenes != "big")
      for (int c = 0; c < ps3::kScenes; ++c) scenes.emplace_back(ps3::kSceneNames[c], ps3::kSceneSpecs[c]);
    if (opt.scenes != "thesis") scenes.emplace_back("1000", "random:n=1000,lights=1");
  }

  std::printf("cellrt (threads backend, SPU render program, KD-tree) against Embree %d.%d.%d\n",
              RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH);
  std::printf("%ux%u, %u reflections; Mrays/s = (primary + shadow + reflection rays) / render time.\n", opt.width,
              opt.height, opt.depth);
  std::printf("1 thread: CPU seconds of the render; %d threads: wall seconds (%d SPEs against %d Embree threads).\n\n",
              opt.threads, opt.threads, opt.threads);
  std::printf("%-6s %-24s | %-33s | %-33s | %9s %9s | %7s %7s | %8s\n", "scene", "rays (cellrt / embree)",
              "1 thread Mrays/s: cellrt embree", "all cores Mrays/s: cellrt embree", "ratio 1t", "ratio Nt",
              "kd ms", "bvh ms", "px diff");
  for (const auto& [name, spec] : scenes) {
    const Scene scene = builtin_scene(spec);
    const SceneBlob blob = build_scene_blob(scene, true);
    const SceneView view = blob.view();
    const PixelCamera cam = scene.camera.pixel_camera(opt.width, opt.height);
    const EmbreeScene es(view);

    RenderOptions ro;
    ro.backend = cellrt::host::Backend::kThreads;
    ro.width = opt.width;
    ro.height = opt.height;
    ro.depth = opt.depth;
    ro.spes = 1;
    const RenderResult c1 = render_on_machine(scene, ro);
    ro.spes = opt.threads;
    const RenderResult cn = render_on_machine(scene, ro);
    const EmbreeRun e1 = render_embree(view, es.scene, cam, opt.width, opt.height, opt.depth, 1);
    const EmbreeRun en = render_embree(view, es.scene, cam, opt.width, opt.height, opt.depth, opt.threads);

    const uint64_t cr = total_rays(c1.total.primary_rays, c1.total.shadow_rays, c1.total.reflection_rays);
    const uint64_t er = total_rays(e1.work.primary_rays, e1.work.shadow_rays, e1.work.reflection_rays);
    const double c1_mrays = 1e-6 * double(cr) / c1.run_cpu_seconds;
    const double e1_mrays = 1e-6 * double(er) / e1.cpu_seconds;
    const double cn_mrays = 1e-6 * double(cr) / cn.run_seconds;
    const double en_mrays = 1e-6 * double(er) / en.wall_seconds;
    const std::string rays = std::to_string(cr) + " / " + std::to_string(er);
    std::printf("%-6s %-24s | %16.3f %16.3f | %16.3f %16.3f | %8.2fx %8.2fx | %7.1f %7.1f | %8zu\n", name.c_str(),
                rays.c_str(), c1_mrays, e1_mrays, cn_mrays, en_mrays, c1_mrays / e1_mrays, cn_mrays / en_mrays,
                1e3 * c1.build_seconds, 1e3 * es.build_seconds, differing_pixels(c1.image.rgb, e1.rgb));
    std::printf("       rays by kind: cellrt %llu primary, %llu shadow, %llu reflection; embree %llu, %llu, %llu\n",
                (unsigned long long)c1.total.primary_rays, (unsigned long long)c1.total.shadow_rays,
                (unsigned long long)c1.total.reflection_rays, (unsigned long long)e1.work.primary_rays,
                (unsigned long long)e1.work.shadow_rays, (unsigned long long)e1.work.reflection_rays);
    std::fflush(stdout);
  }

  if (opt.sim && opt.scenes != "big" && opt.scene.empty()) {
    std::printf("\nSimulated PS3 (sim backend, 6 SPEs, ps3 preset) against the thesis's measured PS3 (6 SPUs), %ux%u:\n",
                opt.width, opt.height);
    std::printf("%-6s %-24s %14s %14s %8s\n", "column", "scene", "simulated ms", "thesis ms", "ratio");
    const double scale = double(800 * 600) / (double(opt.width) * opt.height);
    for (int c = 0; c < ps3::kScenes; ++c) {
      for (int variant = 0; variant < 2; ++variant) {
        const char* spec = variant == 0 ? ps3::kSceneSpecs[c] : ps3::kThesisLikeSpecs[c];
        if (variant == 1 && std::strcmp(spec, ps3::kSceneSpecs[c]) == 0) continue;  // the box: once
        RenderOptions ro;
        ro.backend = cellrt::host::Backend::kSim;
        ro.width = opt.width;
        ro.height = opt.height;
        ro.depth = opt.depth;
        ro.spes = 6;
        const RenderResult r = render_on_machine(builtin_scene(spec), ro);
        const double ms = 1e3 * r.stats.simulated_seconds() * scale;
        std::printf("%-6s %-24s %14.1f %14.1f %7.2fx\n", variant == 0 ? ps3::kSceneNames[c] : "", spec,
                    ms, ps3::kMs6Spu[c], ms / ps3::kMs6Spu[c]);
        std::fflush(stdout);
      }
    }
    if (scale != 1.0) std::printf("(simulated ms scaled to 800x600 by pixel count)\n");
  }
  return 0;
}
