// Run time against image error of the supersampling modes (tracer/shared/supersampling.h) on
// the thesis's scenes: uniform n x n against adaptive corner/centre subdivision.
//
//   build/release/bin/cellrt_error_vs_time_bench [--width W] [--height H] [--view VWxVH]
//       [--depth D] [--spes N] [--ref-samples N] [--repeat R] [--scenes S1;S2]
//       [--configs C1;C2] [--oracle on|off] [--out DIR]
//
// --configs: the configurations to render, in --supersample's syntax ("4;adaptive:2,0.005";
// default: uniform 1, 2, 3, 4, 6 and adaptive depth 1 and 2 over a range of thresholds); a
// table row whose uniform n x n was left out is skipped. --oracle on: also the bound of
// bench/sample_allocation_oracle.h (the rays a perfect per-pixel choice of n x n needs to
// reach each uniform's quality), from double renders at n = 1, 2, 3, 4, 6, 8.
//
// The image is the centre W x H window of the scene's VW x VH view (default: the centre
// 200 x 150 of 800 x 600, the thesis's image size): the thesis's pixel size, so that edges
// (sphere silhouettes, shadow and reflection boundaries) cover the share of the pixels they
// cover in its images, at 1/16 of the pixels. Adaptive sampling's gain depends on that share:
// at 128 x 96 most pixels are edges. --view WxH renders the whole view.
//
// Per scene, every configuration is rendered by the SPU render program on the sim (its
// simulated PS3 time, deterministic) and on the threads backend (host wall time of the machine
// run, best of --repeat: the machine is shared, so this one is noisy), and measured against the
// reference: the double-precision reference renderer at --ref-samples^2 uniform samples per
// pixel (default 16 x 16: the pixel's box-filtered integral; at 8 x 8 the reference's own
// error was most of uniform 4x4's and 6x6's, 0.00207 and 0.00195 on random:n=40, against
// 0.00222 and 0.00119 at 16 x 16). Metrics
// (tracer/image_metrics.h): RMSE on linear RGB (the one the tables rank by), PSNR, SSIM.
// Printed: every configuration with its primary rays per pixel, both times and its error
// (`*`: on the Pareto front of sim time against RMSE); an equal-time table (for each uniform
// n x n's time, the least-error adaptive configuration within it); an equal-quality table (for
// each uniform n x n's RMSE and SSIM, the fastest adaptive configuration at least as good in
// both, and the time ratio adaptive / uniform), ending with the target: adaptive reaches uniform 4x4's quality in
// at most a third of its time, PASS/FAIL on simulated time (the threads ratio beside it).
// Writes DIR/<scene>.svg: log-log time against RMSE, one panel for simulated time and one for
// threads wall time, one curve per method. Exit status 1 if any scene FAILs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bench/render_bench_options.h"
#include "bench/svg_plot.h"
#include "spe_runtime/backend/error.h"
#include "bench/sample_allocation_oracle.h"
#include "tracer/builtin_scenes.h"
#include "tracer/cli_options.h"
#include "tracer/image_metrics.h"
#include "tracer/reference_renderer.h"
#include "tracer/render_job.h"

namespace {

using namespace cellrt::tracer;

constexpr double kTargetRatio = 1.0 / 3.0;

struct Config {
  std::string name;
  SupersampleSpec spec;
  bool adaptive() const { return spec.mode == kSupersampleAdaptive; }
};

struct Result {
  Config config;
  double rays_per_pixel = 0;
  double sim_ms = 0;
  double threads_ms = 0;
  ErrorMetrics error;
  bool pareto = false;
};

// A configuration's name in the tables: "uniform NxN" or "adaptive:D,T".
Config named(const SupersampleSpec& spec) {
  char name[64];
  if (spec.mode == kSupersampleUniform)
    std::snprintf(name, sizeof name, "uniform %ux%u", spec.level, spec.level);
  else
    std::snprintf(name, sizeof name, "adaptive:%u,%g", spec.level, double(spec.threshold));
  return {name, spec};
}

std::vector<Config> default_configs() {
  std::vector<Config> v;
  for (uint32_t n : {1u, 2u, 3u, 4u, 6u}) v.push_back(named({kSupersampleUniform, n, 0.0f}));
  // Thresholds: the centre's distance from its corners' mean in linear RGB
  // (tracer/shared/supersampling.h); uniform 4x4's quality lies near 0.005 at depth 2.
  for (float t : {0.04f, 0.02f, 0.01f, 0.005f}) v.push_back(named({kSupersampleAdaptive, 1, t}));
  for (float t : {0.04f, 0.02f, 0.01f, 0.0075f, 0.006f, 0.005f, 0.004f, 0.003f, 0.002f})
    v.push_back(named({kSupersampleAdaptive, 2, t}));
  return v;
}

struct Args {
  uint32_t width = 200, height = 150, depth = 5, ref_samples = 16, repeat = 1;
  uint32_t view_width = 800, view_height = 600;  // the window is the centre of this view
  int spes = 6;
  // The thesis's random-sphere scenes with its 10 lights. Its mirrored box (box:lights=10)
  // works too, but its brute-force double reference alone takes several CPU minutes here.
  std::vector<std::string> scenes{"random:n=40,lights=10", "random:n=80,lights=10"};
  std::string out = "out/error_vs_time";
  std::vector<Config> configs = default_configs();
  bool oracle = false;
};

[[noreturn]] void usage(const char* msg) {
  std::fprintf(stderr,
               "cellrt_error_vs_time_bench: %s\nusage: cellrt_error_vs_time_bench [--width W] [--height H] [--view VWxVH] [--depth D] "
               "[--spes N] [--ref-samples N] [--repeat R] [--scenes S1;S2] [--configs C1;C2] [--oracle on|off] [--out DIR]\n",
               msg);
  std::exit(2);
}

// Numbers through the render benches' shared parser (bench/render_bench_options.h).
uint32_t number(const char* opt, const char* text, uint32_t lo, uint32_t hi) {
  return cellrt::bench::parse_bounded("cellrt_error_vs_time_bench", opt, text, lo, hi);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string o = argv[i];
    if (i + 1 >= argc) usage((o + " needs a value (or is unknown)").c_str());
    const char* v = argv[++i];
    if (o == "--width") a.width = number("--width", v, 11, 2048);
    else if (o == "--height") a.height = number("--height", v, 11, 2048);
    else if (o == "--depth") a.depth = number("--depth", v, 0, 20);
    else if (o == "--view") {
      const std::string s = v;
      const size_t x = s.find('x');
      if (x == std::string::npos) usage("--view: expected VWxVH, e.g. 800x600");
      a.view_width = number("--view", s.substr(0, x).c_str(), 11, 16384);
      a.view_height = number("--view", s.substr(x + 1).c_str(), 11, 16384);
    }
    else if (o == "--spes") a.spes = int(number("--spes", v, 1, 6));
    else if (o == "--ref-samples") a.ref_samples = number("--ref-samples", v, 1, 64);
    else if (o == "--repeat") a.repeat = number("--repeat", v, 1, 20);
    else if (o == "--out") a.out = v;
    else if (o == "--oracle") {
      if (std::strcmp(v, "on") != 0 && std::strcmp(v, "off") != 0) usage("--oracle: expected on or off");
      a.oracle = std::strcmp(v, "on") == 0;
    } else if (o == "--configs") {
      // --supersample's syntax (N or adaptive:DEPTH,THRESHOLD), ';'-separated.
      a.configs.clear();
      const std::string s = v;
      for (size_t p = 0; p <= s.size();) {
        const size_t q = std::min(s.find(';', p), s.size());
        if (q > p) {
          try {
            a.configs.push_back(named(parse_supersample(s.substr(p, q - p))));
          } catch (const std::exception& e) {
            usage((std::string("--configs: ") + e.what()).c_str());
          }
        }
        p = q + 1;
      }
      if (a.configs.empty()) usage("--configs: no configuration given");
    } else if (o == "--scenes") {
      a.scenes.clear();
      std::string s = v;
      for (size_t p = 0; p <= s.size();) {
        const size_t q = std::min(s.find(';', p), s.size());
        if (q > p) a.scenes.push_back(s.substr(p, q - p));
        p = q + 1;
      }
      if (a.scenes.empty()) usage("--scenes: no scene given");
    } else {
      usage(("unknown option '" + o + "'").c_str());
    }
  }
  if (a.view_width < a.width || a.view_height < a.height || (a.view_width - a.width) % 2 != 0 ||
      (a.view_height - a.height) % 2 != 0)
    usage("--view must be at least --width x --height and differ from it by an even number of pixels each way");
  return a;
}

std::string file_name(const std::string& scene) {
  std::string f;
  for (char c : scene) f += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return f;
}

RenderOptions options(const Args& a, cellrt::host::Backend b, const SupersampleSpec& ss) {
  RenderOptions o;
  o.backend = b;
  o.spes = a.spes;
  o.width = a.width;
  o.height = a.height;
  o.depth = a.depth;
  o.supersample = ss;
  // 16x16 tiles: adaptive sampling shares pixel corners with the row above only within a
  // tile (about 2.1 rays per pixel where nothing is split, against 3 for runs of one row).
  o.schedule = kScheduleTiles;
  return o;
}

Result measure(const Args& a, const Scene& scene, const Config& c, const Image& reference) {
  Result r;
  r.config = c;
  const RenderResult sim = render_on_machine(scene, options(a, cellrt::host::Backend::kSim, c.spec));
  r.sim_ms = 1e3 * double(sim.stats.total_cycles) / RenderOptions{}.config.core_clock_hz;
  r.rays_per_pixel = double(sim.total.primary_rays) / double(sim.total.pixels);
  r.error = measure_error(sim.image, reference);
  r.threads_ms = std::numeric_limits<double>::infinity();
  for (uint32_t k = 0; k < a.repeat; ++k) {
    const RenderResult t = render_on_machine(scene, options(a, cellrt::host::Backend::kThreads, c.spec));
    if (t.image.rgb != sim.image.rgb) throw cellrt::Error(c.name + ": the threads image differs from the sim's");
    r.threads_ms = std::min(r.threads_ms, 1e3 * t.run_seconds);
  }
  return r;
}

// The fastest adaptive result with RMSE at or below `u`'s and SSIM at or above it (by sim or
// threads time), or null.
const Result* fastest_adaptive_within(const std::vector<Result>& rs, const Result& u, bool sim) {
  const Result* best = nullptr;
  for (const Result& r : rs)
    if (r.config.adaptive() && r.error.rmse <= u.error.rmse && r.error.ssim >= u.error.ssim &&
        (best == nullptr || (sim ? r.sim_ms < best->sim_ms : r.threads_ms < best->threads_ms)))
      best = &r;
  return best;
}

// The least-RMSE adaptive result within `ms` of sim time, or null.
const Result* best_adaptive_in(const std::vector<Result>& rs, double ms) {
  const Result* best = nullptr;
  for (const Result& r : rs)
    if (r.config.adaptive() && r.sim_ms <= ms && (best == nullptr || r.error.rmse < best->error.rmse)) best = &r;
  return best;
}

// Uniform n x n's result, or null when --configs left it out.
const Result* uniform_result(const std::vector<Result>& rs, uint32_t n) {
  for (const Result& r : rs)
    if (r.config.spec.mode == kSupersampleUniform && r.config.spec.level == n) return &r;
  return nullptr;
}

void write_plot(const Args& a, const std::string& scene, const std::vector<Result>& rs) {
  const struct {
    const char* name;
    const char* colour;
    uint32_t mode, depth;
  } methods[] = {{"uniform n x n", "#1f77b4", kSupersampleUniform, 0},
                 {"adaptive depth 1", "#ff7f0e", kSupersampleAdaptive, 1},
                 {"adaptive depth 2", "#2ca02c", kSupersampleAdaptive, 2}};
  cellrt::bench::SvgLogLogPlot plot;
  for (bool sim : {true, false}) {
    cellrt::bench::PlotPanel p;
    p.title = scene + (sim ? ": simulated PS3 time" : ": threads backend wall time");
    p.x_label = sim ? "simulated time (ms)" : "host wall time (ms)";
    p.y_label = "RMSE against the reference";
    for (const auto& m : methods) {
      cellrt::bench::PlotSeries s{m.name, m.colour, {}};
      for (const Result& r : rs)
        if (r.config.spec.mode == m.mode && (m.mode == kSupersampleUniform || r.config.spec.level == m.depth) &&
            r.error.rmse > 0)
          s.points.emplace_back(sim ? r.sim_ms : r.threads_ms, r.error.rmse);
      std::sort(s.points.begin(), s.points.end());
      p.series.push_back(s);
    }
    plot.add_panel(p);
  }
  const std::string path = a.out + "/" + file_name(scene) + ".svg";
  if (!plot.write(path)) throw cellrt::Error("cannot write " + path);
  std::printf("plot: %s\n", path.c_str());
}

// The oracle's bound (bench/sample_allocation_oracle.h): for each uniform n x n rendered, the
// rays per pixel a perfect per-pixel allocation of the reference's samples needs to reach its
// RMSE (and its SSIM too), against uniform's n^2.
void print_oracle(const cellrt::bench::SampleAllocationOracle& oracle, const std::vector<Result>& rs) {
  std::printf("\noracle: every pixel at uniform n x n (the double reference at n = 1, 2, 3, 4, 6, 8; n^2 rays), n chosen "
              "per pixel knowing its error, fewest rays first\n");
  std::printf("%-10s %9s %7s\n", "oracle", "RMSE", "SSIM");
  for (uint32_t n : cellrt::bench::SampleAllocationOracle::kSides) {
    const ErrorMetrics e = measure_error(oracle.uniform(n), oracle.reference());
    std::printf("%-10s %9.5f %7.4f   (every pixel %ux%u)\n", (std::to_string(n) + "x" + std::to_string(n)).c_str(), e.rmse,
                e.ssim, n, n);
  }
  std::printf("%-12s %9s %7s   %-34s   %-34s\n", "to reach", "RMSE", "SSIM", "oracle rays/px (ratio) for RMSE",
              "for RMSE and SSIM (>1 ray, >4 rays)");
  for (uint32_t n : {2u, 3u, 4u, 6u}) {
    const Result* u = uniform_result(rs, n);
    if (u == nullptr) continue;
    const cellrt::bench::OracleResult by_rmse = oracle.allocate(u->error.rmse, 0.0);
    const cellrt::bench::OracleResult both = oracle.allocate(u->error.rmse, u->error.ssim);
    const double rays = double(n * n);
    char a_part[64], b_part[96];
    std::snprintf(a_part, sizeof a_part, "%6.2f (%.3f)%s", by_rmse.rays_per_pixel, by_rmse.rays_per_pixel / rays,
                  by_rmse.reached ? "" : " not reached");
    std::snprintf(b_part, sizeof b_part, "%6.2f (%.3f; %.0f%%, %.0f%%)%s", both.rays_per_pixel, both.rays_per_pixel / rays,
                  100 * both.share_above_1, 100 * both.share_above_4, both.reached ? "" : " not reached");
    std::printf("%-12s %9.5f %7.4f   %-34s   %s\n", u->config.name.c_str() + 8, u->error.rmse, u->error.ssim, a_part, b_part);
  }
}

// `s` seen through the centre width x height window of its view_width x view_height image:
// a view-plane camera whose plane is that window's rectangle (same eye, same direction
// through the centre, same pixel steps).
Scene centre_window(Scene s, const Args& a) {
  if (a.view_width == a.width && a.view_height == a.height) return s;
  const PixelCamera full = s.camera.pixel_camera(a.view_width, a.view_height);
  const float ox = float((a.view_width - a.width) / 2), oy = float((a.view_height - a.height) / 2);
  const Vec3 corner = s.camera.eye + full.top_left;
  s.camera.kind = Camera::Kind::kViewPlane;
  s.camera.top_left = corner + full.pixel_dx * ox + full.pixel_dy * oy;
  s.camera.bottom_right = corner + full.pixel_dx * (ox + float(a.width)) + full.pixel_dy * (oy + float(a.height));
  return s;
}

// One scene's tables; returns true on PASS.
bool run_scene(const Args& a, const std::string& spec) {
  const Scene scene = centre_window(builtin_scene(spec), a);
  std::printf("\n== %s: the centre %ux%u of %ux%u, reflection limit %u, %d SPEs; reference: double precision, "
              "uniform %ux%u ==\n",
              spec.c_str(), a.width, a.height, a.view_width, a.view_height, a.depth, a.spes, a.ref_samples,
              a.ref_samples);
  std::fflush(stdout);
  const Image reference = render_reference(scene, a.width, a.height, a.depth, a.ref_samples);
  std::unique_ptr<cellrt::bench::SampleAllocationOracle> oracle;
  if (a.oracle)
    oracle = std::make_unique<cellrt::bench::SampleAllocationOracle>(
        reference, [&](uint32_t n) { return render_reference(scene, a.width, a.height, a.depth, n); });
  std::vector<Result> rs;
  for (const Config& c : a.configs) rs.push_back(measure(a, scene, c, reference));
  for (Result& r : rs) {
    r.pareto = true;
    for (const Result& o : rs)
      if (&o != &r && o.sim_ms <= r.sim_ms && o.error.rmse <= r.error.rmse &&
          (o.sim_ms < r.sim_ms || o.error.rmse < r.error.rmse))
        r.pareto = false;
  }
  std::printf("%-20s %9s %10s %12s %9s %8s %7s\n", "configuration", "rays/px", "sim ms", "threads ms", "RMSE", "PSNR dB",
              "SSIM");
  for (const Result& r : rs)
    std::printf("%-20s %9.2f %10.3f %12.1f %9.5f %8.2f %7.4f%s\n", r.config.name.c_str(), r.rays_per_pixel, r.sim_ms,
                r.threads_ms, r.error.rmse, r.error.psnr_db, r.error.ssim, r.pareto ? " *" : "");

  std::printf("\nequal time (simulated): the least-error adaptive configuration within uniform n x n's time\n");
  std::printf("%-12s %10s %9s   %-20s %10s %9s %11s\n", "uniform", "sim ms", "RMSE", "adaptive", "sim ms", "RMSE",
              "RMSE ratio");
  for (uint32_t n : {1u, 2u, 3u, 4u, 6u}) {
    if (uniform_result(rs, n) == nullptr) continue;
    const Result& u = *uniform_result(rs, n);
    const Result* b = best_adaptive_in(rs, u.sim_ms);
    if (b == nullptr)
      std::printf("%-12s %10.3f %9.5f   %-20s\n", u.config.name.c_str() + 8, u.sim_ms, u.error.rmse, "(none that fast)");
    else
      std::printf("%-12s %10.3f %9.5f   %-20s %10.3f %9.5f %11.3f\n", u.config.name.c_str() + 8, u.sim_ms, u.error.rmse,
                  b->config.name.c_str(), b->sim_ms, b->error.rmse, b->error.rmse / u.error.rmse);
  }

  std::printf("\nequal quality: the fastest adaptive configuration with RMSE <= and SSIM >= uniform n x n's; "
              "time ratio adaptive/uniform\n");
  std::printf("%-12s %9s %7s %10s   %-20s %10s %8s   %-20s %12s %8s\n", "uniform", "RMSE", "SSIM", "sim ms",
              "adaptive (sim)", "sim ms", "ratio", "adaptive (threads)", "threads ms", "ratio");
  double sim_ratio4 = std::numeric_limits<double>::infinity(), thr_ratio4 = sim_ratio4;
  for (uint32_t n : {2u, 3u, 4u, 6u}) {
    if (uniform_result(rs, n) == nullptr) continue;
    const Result& u = *uniform_result(rs, n);
    const Result* s = fastest_adaptive_within(rs, u, true);
    const Result* t = fastest_adaptive_within(rs, u, false);
    char sim_part[96] = "(none reaches it)", thr_part[96] = "(none reaches it)";
    if (s) std::snprintf(sim_part, sizeof sim_part, "%-20s %10.3f %8.3f", s->config.name.c_str(), s->sim_ms, s->sim_ms / u.sim_ms);
    if (t)
      std::snprintf(thr_part, sizeof thr_part, "%-20s %12.1f %8.3f", t->config.name.c_str(), t->threads_ms,
                    t->threads_ms / u.threads_ms);
    std::printf("%-12s %9.5f %7.4f %10.3f   %-41s   %s\n", u.config.name.c_str() + 8, u.error.rmse, u.error.ssim, u.sim_ms,
                sim_part, thr_part);
    if (n == 4) {
      if (s) sim_ratio4 = s->sim_ms / u.sim_ms;
      if (t) thr_ratio4 = t->threads_ms / u.threads_ms;
    }
  }
  const bool pass = sim_ratio4 <= kTargetRatio;
  std::printf("\ntarget: adaptive reaches uniform 4x4's RMSE in <= 1/3 of its time: simulated ratio %.3f %s "
              "(threads wall-time ratio %.3f)\n",
              sim_ratio4, pass ? "PASS" : "FAIL", thr_ratio4);
  if (oracle) print_oracle(*oracle, rs);
  write_plot(a, spec, rs);
  std::fflush(stdout);
  return pass;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  try {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) throw cellrt::Error("cannot create the directory " + a.out + ": " + ec.message());
    bool all = true;
    for (const std::string& s : a.scenes) all = run_scene(a, s) && all;
    std::printf("\noverall: %s\n", all ? "PASS" : "FAIL");
    return all ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cellrt_error_vs_time_bench: %s\n", e.what());
    return 2;
  }
}
