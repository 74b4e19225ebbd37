#include "tracer/render_report.h"

#include <cstdio>
#include <string>

#include "host/profile/summary.h"
#include "spe_runtime/software_cache.h"

namespace cellrt::tracer {

// Where the SPUs read the scene from: the whole blob in LS, or the software cache with its
// geometry, hit rate and the time the misses cost (decrementer ticks, in SPU cycles).
std::string scene_access_line(const RenderResult& r, const RenderOptions& opt) {
  char line[320];
  if (r.cache_ls_bytes == 0) {
    std::snprintf(line, sizeof line, "scene access: whole blob in LS (%u of %u bytes left next to the program)\n", r.blob_bytes,
                  r.ls_blob_budget);
    return line;
  }
  const RenderCounters& t = r.total;
  const uint64_t reads = t.cache_hits + t.cache_misses;
  const double cycles = double(t.cache_stall_ticks) * opt.config.core_clock_hz / opt.config.timebase_hz;
  std::snprintf(line, sizeof line,
                "scene access: software cache, %u sets x %u ways x %u B (%u B of LS) over the %u-byte blob in main memory: "
                "%llu hits, %llu misses (%.2f%% hits), miss stall %.0f cycles (%.3f ms) summed over the SPEs\n",
                r.cache_sets, spu::kCacheWays, spu::kCacheLineBytes, r.cache_ls_bytes, r.blob_bytes,
                static_cast<unsigned long long>(t.cache_hits), static_cast<unsigned long long>(t.cache_misses),
                reads != 0 ? 100.0 * double(t.cache_hits) / double(reads) : 0.0, cycles, 1e3 * cycles / opt.config.core_clock_hz);
  return line;
}

std::string render_summary(const RenderResult& r, const RenderOptions& opt, double host_total_seconds) {
  const host::RunStats& s = r.stats;
  const bool sim = opt.backend == host::Backend::kSim;
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "scene: %ux%u, reflection limit %u, accel %s, schedule %s, %d SPE%s on %s (%s preset)\n",
                opt.width, opt.height, opt.depth, opt.accel == kAccelKdTree ? "kdtree" : "none",
                schedule_name(opt.schedule), opt.spes,
                opt.spes == 1 ? "" : "s", host::backend_name(opt.backend), opt.config.name.c_str());
  out += line;
  std::snprintf(line, sizeof line, "scene blob: %u bytes; KD-tree: %u nodes, %u leaves, depth %u\n", r.blob_bytes,
                r.kd_nodes, r.kd_leaves, r.kd_depth);
  out += line;
  if (r.kd_stats.nodes != 0) {
    const KdTreeStats& k = r.kd_stats;
    std::snprintf(line, sizeof line, "KD-tree build: %.3f s; %u empty leaves, %.2f spheres per leaf, SAH cost %.1f\n",
                  k.build_seconds, k.empty_leaves, k.mean_leaf_spheres, k.sah_cost);
    out += line;
    if (r.tree_fitted_to_ls) {
      std::snprintf(line, sizeof line,
                    "KD-tree build: fitted to the LS, %u nodes left unsplit (the SAH's own tree: %llu bytes, SAH cost %.1f)\n",
                    k.budget_leaves, static_cast<unsigned long long>(r.unfitted_tree_bytes), r.unfitted_sah_cost);
      out += line;
    } else {
      if (k.budget_leaves != 0) {
        std::snprintf(line, sizeof line, "KD-tree build: %u nodes left unsplit to fit the tree into main memory\n",
                      k.budget_leaves);
        out += line;
      }
      if (r.refused_fitted_sah_cost != 0) {
        std::snprintf(line, sizeof line,
                      "KD-tree build: a tree fitted to the LS would have SAH cost %.1f (over %.0fx): not used\n",
                      r.refused_fitted_sah_cost, kLsFitMaxSahRatio);
        out += line;
      }
    }
  }
  out += scene_access_line(r, opt);
  if (r.cache_ls_bytes != 0 && r.counters.size() > 1) {
    // Per SPE, as the run summary gives each SPE's time: hits / misses / stall cycles.
    out += "software cache per SPE (hits/misses/stall cycles):";
    for (size_t k = 0; k < r.counters.size(); ++k) {
      const RenderCounters& c = r.counters[k];
      std::snprintf(line, sizeof line, " SPE %zu %llu/%llu/%.0f", k, static_cast<unsigned long long>(c.cache_hits),
                    static_cast<unsigned long long>(c.cache_misses),
                    double(c.cache_stall_ticks) * opt.config.core_clock_hz / opt.config.timebase_hz);
      out += line;
    }
    out += "\n";
  }
  out += describe_skips(r.analysis);
  if (sim) {
    std::snprintf(line, sizeof line, "simulated: %llu cycles = %.3f ms at %.2f GHz\n",
                  static_cast<unsigned long long>(s.total_cycles), 1e3 * double(s.total_cycles) / opt.config.core_clock_hz,
                  opt.config.core_clock_hz / 1e9);
    out += line;
  }
  // Per SPE where the time went (absolute cycles beside every share) and the load balance;
  // on the threads backend only what it measures (host/profile/summary.h).
  out += host::run_summary(s, opt.spes);
  if (sim) {
    out += "LS stack high water:";
    for (const auto& e : s.spes)
      if (e.spe < opt.spes) out += " SPE " + std::to_string(e.spe) + " " + std::to_string(e.ls.stack_high_water_bytes) + " B";
    out += "\n";
  }
  const RenderCounters& t = r.total;
  if (opt.supersample.mode != kSupersampleOff && t.pixels != 0) {
    const SupersampleSpec& ss = opt.supersample;
    if (ss.mode == kSupersampleUniform)
      std::snprintf(line, sizeof line, "supersampling: uniform %ux%u, %.2f primary rays per pixel\n", ss.level, ss.level,
                    double(t.primary_rays) / double(t.pixels));
    else
      std::snprintf(line, sizeof line, "supersampling: adaptive, %u levels, threshold %g, %.2f primary rays per pixel\n",
                    ss.level, double(ss.threshold), double(t.primary_rays) / double(t.pixels));
    out += line;
  }
  std::snprintf(line, sizeof line, "rays: %llu primary, %llu shadow, %llu reflection (%llu total); %llu sphere tests, %llu triangle tests, %llu plane tests, %llu KD steps\n",
                static_cast<unsigned long long>(t.primary_rays), static_cast<unsigned long long>(t.shadow_rays),
                static_cast<unsigned long long>(t.reflection_rays),
                static_cast<unsigned long long>(t.primary_rays + t.shadow_rays + t.reflection_rays),
                static_cast<unsigned long long>(t.sphere_tests), static_cast<unsigned long long>(t.triangle_tests),
                static_cast<unsigned long long>(t.plane_tests),
                static_cast<unsigned long long>(t.node_steps + t.leaf_visits));
  out += line;
  std::snprintf(line, sizeof line, "shadow rays: %llu of %llu light samples (the rest: the light behind the surface, n.L <= 0, or at the hit point)\n",
                static_cast<unsigned long long>(t.shadow_rays), static_cast<unsigned long long>(t.light_samples));
  out += line;
  std::snprintf(line, sizeof line, "host: %.3f s total (KD-tree + blob build %.3f s, machine run %.3f s)\n", host_total_seconds,
                r.build_seconds, r.run_seconds);
  out += line;
  return out;
}

std::string render_progress_line(const RenderProgress& p, double core_clock_hz) {
  char line[160];
  const double ms = core_clock_hz > 0 ? 1e3 * double(p.simulated_cycles) / core_clock_hz : 0.0;
  const unsigned pct = p.rows_total > 0 ? unsigned(100ull * p.rows_done / p.rows_total) : 0u;
  std::snprintf(line, sizeof line, "rows %u/%u (%u%%), simulated %.3f ms, host %.1f s, ", p.rows_done, p.rows_total, pct, ms,
                p.host_seconds);
  std::string out = line;
  if (p.rows_done == 0) return out + "ETA ?";
  std::snprintf(line, sizeof line, "ETA %.1f s",
                p.host_seconds * double(p.rows_total - p.rows_done) / double(p.rows_done));
  return out + line;
}

}  // namespace cellrt::tracer
