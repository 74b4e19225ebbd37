// `cellrt render`: render a scene with the SPU render program on the simulated Cell or on
// host threads, write a PNG (or PFM) and print the run's summary.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "spe_runtime/backend/error.h"
#include "spe_runtime/backend/ls_budget.h"
#include "spe_runtime/backend/quoted_input.h"
#include "tracer/builtin_scenes.h"
#include "tracer/cli_options.h"
#include "tracer/image.h"
#include "tracer/output_path.h"
#include "tracer/render_job.h"
#include "tracer/render_report.h"
#include "tracer/scene_file.h"

namespace cellrt::apps {

namespace {

const char* kUsage = R"(usage: cellrt render [SCENE] [options]

Renders SCENE with the SPU render program (one source for every backend) and writes a PNG.
SCENE is a scene file (docs/scene-format.md) or a built-in scene:
  box                      the thesis's 85-sphere five-sided mirrored box (default)
  random[:n=N,lights=L,seed=S,radius=R]  N random spheres over two planes (default N=100,
                           L=2, R=0.6: radii in [R/3, R]; N up to 1,000,000)
  spheres[:n=N,lights=L,seed=S,radius=R]  the same spheres and nothing else (no planes):
                           the thesis's random scenes as its measured times imply
  twoplanes[:lights=L]     2 planes + 2 spheres + 2 lights (the reflection-limit scene)
  band[:lights=L]          a thin row of mirror spheres, 16 lights: all the work in a few
                           rows (the unbalanced case for --schedule)
  (parameters also for box: box:lights=10)

options:
  --backend sim|threads    sim: the SystemC Cell model, cycle-approximate (default);
                           threads: one host thread per SPE, native speed, no timing
  --spes N                 SPEs to use, 1..the preset's count (default 6; ps3 has 6, blade 8)
  --accel kdtree|none      SAH KD-tree, or brute force over all spheres (default kdtree)
  --schedule S             how the SPEs share the frame (default rows):
                           rows     the thesis's static interleave: SPE k renders rows k, k+n, ...
                           tiles    16x16 tiles, tile k, k+n, ... to SPE k
                           dynamic  64-pixel runs, each SPE taking the next from a shared
                                    counter in main memory (getllar/putllc)
                           mailbox  64-pixel runs handed out by the PPE through the mailboxes
  --out-buffers 1|2        LS output buffers: 2 overlaps each put with tracing (default), 1
                           waits for every put
  --scene-dma gets|list    fetch the scene by one get per 16 KB (default) or one DMA list
  --width W --height H     image size (default 800x600)
  --depth D                reflection limit: reflection rays per primary ray (default 10)
  --supersample N|adaptive[:DEPTH,THRESHOLD]
                           primary rays per pixel: N x N on a uniform grid (1..16), or
                           adaptive corner/centre subdivision where a square's centre is
                           more than THRESHOLD (linear RGB) from its corners' mean, DEPTH
                           levels deep (default adaptive:2,0.005; docs/tracer.md)
  --out FILE.png|FILE.pfm  output (default out/render.png; the directory is created). A new
                           or regular file only, never the scene file, a device or a FIFO.
                           A name ending .pfm writes a 32-bit float PFM (linear, unclamped)
  --png-encoding srgb|linear  PNG codes: the sRGB transfer function (default), or linear
                           values scaled to 0..255 (the thesis's images)
  --preset ps3|blade       machine preset (default ps3: 6 SPEs at 3.2 GHz)
  --config KEY=VALUE       override one machine constant (repeatable; see docs)
  --timed                  threads backend: run the timed build of the render program (the
                           SPU timing pass's instrumented code) and print each SPE's
                           estimated SPU cycles (the sim always runs the timed build)
  --spu-profile            print each SPE's top functions and source lines by estimated SPU
                           cycles, with their share of its compute (docs/reading-a-profile.md)
  --ls-report              print each SPE's local-store budget: image, stack reserve and
                           high-water mark, every ls_alloc block with its call site, free
  --spu-float              run the SPU code under the SPU's float rules (round toward zero,
                           denormals flushed; docs/debugging.md), render once more with IEEE
                           rules and print the difference as PSNR
  --check races[=error]    DMA race checker: run the render program's checked build
                           and report on stderr every distinct race (an SPU access to a DMA
                           buffer before its tag wait, overlapping DMAs without ordering)
                           with a count; =error stops at the first (docs/debugging.md)
  --trace FILE.json        write the run's profile as Chrome trace-event JSON (open it in
                           Perfetto or chrome://tracing): a track per SPE, every DMA, MFC
                           queue and EIB/MIC utilisation counters (sim backend)
  --report FILE.html       write a self-contained HTML profile report: SPE Gantt chart, DMA
                           stalls by tag and call site, utilisation plots, LS budget (sim)
  --vcd FILE.vcd           write SPE activity, MFC queue depths and bus utilisation as a VCD
                           waveform through SystemC's sc_trace (GTKWave opens it) (sim)
  --quiet                  print only errors
  --help                   this text
)";

int fail_usage(const std::string& msg) {
  std::fprintf(stderr, "cellrt render: %s\n(cellrt render --help lists the options)\n", msg.c_str());
  return kUsageExit;
}

}  // namespace

int render_command(int argc, char** argv) {
  using namespace cellrt::tracer;
  const auto t0 = std::chrono::steady_clock::now();
  RenderOptions opt;
  std::string scene_spec = "box";
  std::string out = "out/render.png";
  PngEncoding png_encoding = PngEncoding::kSrgb;
  bool quiet = false, have_scene = false, spes_given = false, ls_report = false;
  std::string spes_text;
  std::vector<std::string> overrides;
  std::string preset = "ps3";
  try {
    // argv[0] is "render" when called as `cellrt render ...`: options start at 1.
    ArgReader args(argc, argv, 1);
    while (!args.done()) {
      const std::string a = args.next();
      if (a == "--help" || a == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      } else if (a == "--backend") {
        opt.backend = parse_backend_option(args.value(a));
      } else if (a == "--spes") {
        spes_text = args.value(a);  // checked once the preset says how many SPEs there are
        spes_given = true;
    } else if (a == "--accel") {
        opt.accel = parse_accel(args.value(a));
      } else if (a == "--schedule") {
        opt.schedule = parse_schedule(args.value(a));
      } else if (a == "--out-buffers") {
        opt.out_buffers = args.value_uint(a, 1, 2);
      } else if (a == "--scene-dma") {
        opt.scene_dma = parse_scene_dma(args.value(a));
      } else if (a == "--width") {
        opt.width = args.value_uint(a, 1, 16384);
      } else if (a == "--height") {
        opt.height = args.value_uint(a, 1, 16384);
      } else if (a == "--supersample") {
        opt.supersample = parse_supersample(args.value(a));
      } else if (a == "--depth") {
        opt.depth = args.value_uint(a, 0, 1000);
      } else if (a == "--out") {
        out = args.value(a);
        if (out.empty()) throw UsageError("--out needs a file name");
      } else if (a == "--png-encoding") {
        png_encoding = parse_png_encoding(args.value(a));
      } else if (a == "--preset") {
        preset = args.value(a);
      } else if (a == "--config") {
        overrides.push_back(args.value(a));
      } else if (a == "--timed") {
        opt.spu_module = host::SpuModule::kTimed;
      } else if (a == "--spu-profile") {
        opt.spu_profile = true;
      } else if (a == "--ls-report") {
        ls_report = true;
      } else if (a == "--spu-float") {
        opt.spu_float = true;
      } else if (a == "--check") {
        opt.race_check = parse_check(args.value(a));
      } else if (a == "--trace" || a == "--report" || a == "--vcd") {
        std::string& path = a == "--trace" ? opt.profile.trace_json : a == "--report" ? opt.profile.report_html : opt.profile.vcd;
        path = args.value(a);
        if (path.empty()) throw UsageError(a + " needs a file name");
      } else if (a == "--quiet" || a == "-q") {
        quiet = true;
      } else if (!a.empty() && a[0] == '-') {
        throw UsageError("unknown option " + quoted_input(a));
      } else if (have_scene) {
        throw UsageError("more than one scene given (" + quoted_input(scene_spec) + " and " + quoted_input(a) + ")");
      } else {
        scene_spec = a;
        have_scene = true;
      }
    }
    opt.config = parse_preset(preset);
    for (const std::string& o : overrides) {
      try {
        opt.config.set(o);
      } catch (const Error& e) {
        throw UsageError(std::string("--config: ") + e.what());
      }
    }
    if (opt.profile.any() && opt.backend != host::Backend::kSim)
      throw UsageError("--trace, --report and --vcd need --backend sim (the threads backend has no simulated timeline)");
    // The profile comes from the timed build, which the sim runs anyway.
    if (opt.spu_profile) opt.spu_module = host::SpuModule::kTimed;
    // One check, with the real range: 1 to the SPEs of the chosen preset and --config.
    opt.spes = spes_given ? static_cast<int>(parse_uint("--spes", spes_text, 1, uint32_t(opt.config.spe_count)))
                          : (opt.config.spe_count < 6 ? opt.config.spe_count : 6);
  } catch (const UsageError& e) {
    return fail_usage(e.what());
  }

  try {
    // Everything that can be decided cheaply is decided before the render: the scene parses
    // and can fit an SPE's local store, and the output is a file we may write (never the
    // scene itself, a device or a FIFO), with a temporary file already made beside it.
    const Scene scene = load_scene(scene_spec);
    check_scene_fits(scene, opt);
    const std::vector<std::string> inputs =
        is_builtin_scene(scene_spec) ? std::vector<std::string>{} : std::vector<std::string>{scene_spec};
    OutputPath output(out, inputs);
    // The profile files are checked (and reserved) when the machine is made, before the run;
    // none may be the scene or the image.
    opt.profile.inputs = inputs;
    opt.profile.inputs.push_back(out);
    if (!quiet)
      std::printf("rendering '%s' (%zu spheres, %zu planes, %zu lights) at %ux%u on %s with %d SPE%s...\n",
                  scene.name.c_str(), scene.spheres.size(), scene.planes.size(), scene.lights.size(), opt.width,
                  opt.height, host::backend_name(opt.backend), opt.spes, opt.spes == 1 ? "" : "s");
    std::fflush(stdout);
    // A progress line on the terminal while a sim render runs; none with --quiet or when
    // either output is not a terminal (a log file or a pipe gets only the summary).
    bool progress_shown = false;
    if (!quiet && opt.backend == host::Backend::kSim && ::isatty(STDOUT_FILENO) && ::isatty(STDERR_FILENO))
      opt.progress = [&](const RenderProgress& p) {
        std::fprintf(stderr, "\r%s\033[K", render_progress_line(p, opt.config.core_clock_hz).c_str());
        std::fflush(stderr);
        progress_shown = true;
      };
    struct ClearProgress {  // the line goes before anything else is printed, error or summary
      bool& shown;
      void operator()() {
        if (shown) std::fputs("\r\033[K", stderr);
        shown = false;
      }
      ~ClearProgress() { (*this)(); }
    } clear_progress{progress_shown};
    const RenderResult r = render_on_machine(scene, opt);
    // Under --spu-float the same render with IEEE rules is the reference the difference is
    // measured against; the image written is the SPU-rules one.
    ImageError float_error;
    if (opt.spu_float) {
      RenderOptions ieee = opt;
      ieee.spu_float = false;
      float_error = compare_images(r.image, render_on_machine(scene, ieee).image);
    }
    clear_progress();
    const ImageFormat format = image_format_for_path(out);
    output.commit([&](std::FILE* f) { return write_image(f, r.image, format, png_encoding); });
    // Race reports are diagnostics: on stderr, even with --quiet.
    if (opt.race_check != RaceCheck::kOff) std::fputs(r.stats.dma_race_report().c_str(), stderr);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet) {
      std::fputs(render_summary(r, opt, total).c_str(), stdout);
      if (opt.backend == host::Backend::kThreads && opt.spu_module == host::SpuModule::kTimed) {
        std::printf("estimated SPU cycles (timed build on host threads, no simulator):\n");
        std::fputs(r.stats.estimated_cycles_table().c_str(), stdout);
      }
      if (opt.spu_profile) {
        std::printf("SPU profile (estimated cycles by function and source line):\n");
        std::fputs(r.stats.spu_profile_report(10).c_str(), stdout);
      }
      if (ls_report) {
        std::printf("local-store budget (docs/debugging.md, \"The LS budget\"):\n");
        for (const host::SpeRunStats& s : r.stats.spes)
          if (s.ls.image_bytes != 0) std::fputs(ls_budget_table(s.spe, s.ls).c_str(), stdout);
      }
      if (opt.spu_float)
        std::printf("SPU float rules against IEEE: PSNR %.2f dB, max channel difference %.4f, %.4f%% of pixels "
                    "off by more than 1/255\n",
                    float_error.psnr_db, float_error.max_abs, 100.0 * float_error.frac_over);
      std::printf("wrote %s\n", out.c_str());
      for (const std::string* p : {&opt.profile.trace_json, &opt.profile.report_html, &opt.profile.vcd})
        if (!p->empty()) std::printf("wrote %s\n", p->c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cellrt render: %s\n", e.what());
    return 1;
  }
}

}  // namespace cellrt::apps
