// The SPU render program: one source, compiled unchanged for every backend.
//
//   1. DMA its RenderArgs in from argp and the scene blob into an LS arena block (one DMA
//      list, or one get per 16 KB, on one tag, one wait; ls_alloc stops the program if the
//      blob does not fit); check the blob's header and index links. A scene larger than the
//      LS (RenderArgs::cache_ls_bytes != 0) stays in main memory: only its header, planes,
//      materials and lights come into LS, and its KD nodes, leaf lists and spheres are read
//      through a software cache (spe_runtime/software_cache.h; tracer/shared/scene_view.h).
//   2. Render work items until its schedule has none left (tracer/shared/work_items.h): the
//      thesis's rows k, k+n, ...; 16x16 tiles k, k+n, ...; or runs of one row taken from a
//      shared counter in main memory (getllar/putllc) or handed out by the PPE through the
//      mailboxes. It computes the primary rays itself (as ray packets when kPrimaryRayPackets).
//   3. Output through one or two LS buffers (RenderArgs::out_buffers): each piece of an item
//      (at most kBufferPixels pixels) is traced into a buffer and put by DMA on that buffer's
//      tag (a DMA list when the piece spans rows); before a buffer is refilled the program
//      waits on its tag. With two, tracing the next piece overlaps the put of the last one.
//   4. Put its RenderCounters to main memory at the end.
// Its SPU cycles are the SPU timing pass's estimate of this compiled code (docs/spu-timing.md),
// folded into the SPE's time at every runtime call: nothing is charged by hand.
//
// Only spe_runtime and tracer/shared headers: no heap, exceptions, RTTI, iostreams or host/.
#include <stdint.h>

#include "spe_runtime/software_cache.h"
#include "spe_runtime/spu.h"
#include "tracer/shared/blob_layout.h"
#include "tracer/shared/coverage_mask.h"
#include "tracer/shared/packet.h"
#include "tracer/shared/scene_view.h"
#include "tracer/shared/supersampling.h"
#include "tracer/shared/whitted.h"
#include "tracer/shared/work_items.h"

namespace {

using namespace cellrt::tracer;

constexpr uint32_t kBufferPixels = 512;    // 8 KB per output buffer
constexpr uint32_t kMaxOutBuffers = 2;
constexpr uint32_t kMaxPieceRows = kTileSide;  // rows of one put: the elements of its DMA list
constexpr uint32_t kMaxDmaBytes = 16384;   // the MFC's largest single transfer
constexpr uint32_t kMaxSceneElements = 16; // 16 x 16 KB: the whole 256 KB LS, more than ls_alloc
                                           // can give the blob, so its list always fits
// Primary rays in 4-wide packets and the shadow rays of their hits in 4-wide shadow packets
// (tracer/shared/packet.h, shadow_packet.h; same image and counts as single rays, tested).
// Off: the race-checked build (librender_spu.checked.so), whose every LS access through a
// pointer carries an inline check and a stub, grows from 192 KB to 275 KB with them (primary
// packets alone: about +37 KB), more than the 256 KB LS less the 32 KB stack reserve, while
// the box scene's blob needs the 17 KB it has left today. On once that build shrinks.
constexpr bool kPrimaryRayPackets = false;

constexpr uint32_t kTagArgs = 0;
constexpr uint32_t kTagScene = 1;
constexpr uint32_t kTagOut0 = 2;           // buffer b uses tag kTagOut0 + b
constexpr uint32_t kTagCache = 4;          // the software cache's misses (scenes beyond the LS)

RenderArgs g_args __attribute__((aligned(128)));
RenderCounters g_counters __attribute__((aligned(128)));
FramePixel g_out[kMaxOutBuffers][kBufferPixels] __attribute__((aligned(128)));
// A buffer's DMA list lives as long as its put: one list per buffer.
cellrt::MfcListElement g_out_list[kMaxOutBuffers][kMaxPieceRows] __attribute__((aligned(16)));
cellrt::MfcListElement g_scene_list[kMaxSceneElements] __attribute__((aligned(16)));
// The dynamic schedule's copy of the shared work counter's line (getllar/putllc move 128 bytes).
uint32_t g_work_line[32] __attribute__((aligned(128)));
char g_message[160];
// Scenes larger than the LS: the header's LS copy and the cache of the rest of the blob.
BlobHeader g_header __attribute__((aligned(128)));
cellrt::spu::SoftwareCache g_cache;
// Adaptive supersampling's samples on pixel boundaries: ls_alloc'd (8.6 KiB) only when it is on.
cellrt::tracer::SampleCache* g_samples = nullptr;
// The screen-space skip's coverage mask (RenderArgs::coverage_*): ls_alloc'd, or null for none.
const uint8_t* g_coverage = nullptr;

// Some primitive may be seen through pixel (x, y)'s coverage cell.
bool pixel_covered(uint32_t x, uint32_t y) {
  const RenderArgs& a = g_args;
  return g_coverage == nullptr ||
         coverage_cell_covered(g_coverage, a.coverage_cells_x, x >> a.coverage_cell_shift, y >> a.coverage_cell_shift);
}

// Every cell the piece touches has some primitive in it.
bool piece_covered(uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) {
  if (g_coverage == nullptr) return true;
  const RenderArgs& a = g_args;
  const uint32_t s = a.coverage_cell_shift;
  for (uint32_t cy = y0 >> s; cy <= (y0 + h - 1u) >> s; ++cy)
    for (uint32_t cx = x0 >> s; cx <= (x0 + w - 1u) >> s; ++cx)
      if (!coverage_cell_covered(g_coverage, a.coverage_cells_x, cx, cy)) return false;
  return true;
}

void wait_tag(uint32_t tag) {
  mfc_write_tag_mask(cellrt::tag_mask(tag));
  mfc_read_tag_status_all();
}

// Message building without printf (not available to SPU programs here).
struct Msg {
  uint32_t n = 0;
  Msg& s(const char* t) {
    while (*t && n + 1 < sizeof g_message) g_message[n++] = *t++;
    g_message[n] = '\0';
    return *this;
  }
  Msg& u(uint64_t v) {
    char digits[24];
    int k = 0;
    do {
      digits[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (k > 0 && n + 1 < sizeof g_message) g_message[n++] = digits[--k];
    g_message[n] = '\0';
    return *this;
  }
};

[[noreturn]] void fail(const char* what) {
  Msg m;
  m.s("render_spu (SPE ").u(g_args.spe_index).s("): ").s(what);
  cellrt::spu::abort_program(g_message);
}

void add_work(const PixelWork& w) {
  g_counters.primary_rays += w.primary_rays;
  g_counters.shadow_rays += w.shadow_rays;
  g_counters.reflection_rays += w.reflection_rays;
  g_counters.sphere_tests += w.trace.sphere_tests;
  g_counters.triangle_tests += w.trace.triangle_tests;
  g_counters.plane_tests += w.trace.plane_tests;
  g_counters.node_steps += w.trace.node_steps;
  g_counters.leaf_visits += w.trace.leaf_visits;
  g_counters.shaded_hits += w.shaded_hits;
  g_counters.light_samples += w.light_samples;
}

// 1. The scene, by one DMA list (one queue entry, the MFC walks the elements) or by one get
// per 16 KB (one queue entry and one issue sequence each); either way one tag and one wait.
void get_scene(uint8_t* blob) {
  const RenderArgs& a = g_args;
  if (a.scene_dma == kSceneDmaList) {
    // A list gives the EA's high word once: the blob must not cross a 4 GB boundary.
    if ((a.blob_ea >> 32) != ((a.blob_ea + a.blob_bytes - 1u) >> 32))
      fail("the scene blob crosses a 4 GB boundary of the EA space (use --scene-dma gets)");
    cellrt::MfcListElement* e = g_scene_list;
    for (uint32_t off = 0; off < a.blob_bytes; off += kMaxDmaBytes, ++e) {
      const uint32_t size = a.blob_bytes - off < kMaxDmaBytes ? a.blob_bytes - off : kMaxDmaBytes;
      *e = cellrt::mfc_list_element(static_cast<uint32_t>(a.blob_ea + off), size);
    }
    const uint32_t list_bytes = static_cast<uint32_t>(reinterpret_cast<uint8_t*>(e) - reinterpret_cast<uint8_t*>(g_scene_list));
    mfc_getl(blob, a.blob_ea, g_scene_list, list_bytes, kTagScene, 0, 0);
  } else {
    for (uint32_t off = 0; off < a.blob_bytes; off += kMaxDmaBytes) {
      const uint32_t n = a.blob_bytes - off < kMaxDmaBytes ? a.blob_bytes - off : kMaxDmaBytes;
      mfc_get(blob + off, a.blob_ea + off, n, kTagScene, 0, 0);
    }
  }
  wait_tag(kTagScene);
}

// 2. The schedules: the next work item of this SPE, false when it has none left.
//
// dynamic: the shared counter's line in main memory holds the next unclaimed item in word 0.
// Claim it by the lock-line idiom: getllar (load and reserve), bump, putllc (store only if no
// other SPE wrote the line since); a lost reservation means another SPE claimed that item
// first, so read the line again.
bool take_counter_item(uint32_t count, uint32_t* item) {
  const uint64_t ea = g_args.work_counter_ea;
  for (;;) {
    mfc_getllar(g_work_line, ea, 0, 0);
    mfc_read_atomic_status();
    const uint32_t next = g_work_line[0];
    if (next >= count) return false;  // all claimed: the reservation is simply dropped
    g_work_line[0] = next + 1u;
    mfc_putllc(g_work_line, ea, 0, 0);
    if ((mfc_read_atomic_status() & MFC_PUTLLC_STATUS) == 0) {
      *item = next;
      return true;
    }
  }
}

// mailbox: the PPE keeps one item waiting in the inbound mailbox; the SPE acknowledges each
// item it takes by writing its index to the outbound mailbox, which asks the PPE for the
// next one while this one renders (so the SPE finds it waiting), until kNoMoreWork.
bool take_mailbox_item(uint32_t count, uint32_t* item) {
  const uint32_t v = spu_read_in_mbox();
  if (v == kNoMoreWork) return false;
  if (v >= count) fail("the PPE sent a work item index beyond the frame");
  spu_write_out_mbox(v);
  *item = v;
  return true;
}

struct ScheduleState {
  uint32_t count;        // items in the frame
  uint32_t next_static;  // rows, tiles: this SPE's next item (k, k+n, ...)
};

bool next_item(ScheduleState* s, uint32_t* item) {
  const RenderArgs& a = g_args;
  if (a.schedule == kScheduleDynamic) return take_counter_item(s->count, item);
  if (a.schedule == kScheduleMailbox) return take_mailbox_item(s->count, item);
  if (s->next_static >= s->count) return false;
  *item = s->next_static;
  s->next_static += a.spe_count;
  return true;
}

// 3. Output. A piece of at most kBufferPixels pixels (a whole tile, or a run of one row) goes
// out in one command on its buffer's tag: a put, or for a tile a put list with one element per
// row (the rows are frame_row_bytes apart in the frame, contiguous in LS).
static_assert(kTileSide * kTileSide <= kBufferPixels, "a tile fits one output buffer");

void put_piece(uint32_t buffer, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) {
  const RenderArgs& a = g_args;
  const uint64_t ea = a.frame_ea + uint64_t(y0) * a.frame_row_bytes + uint64_t(x0) * sizeof(FramePixel);
  const uint32_t bytes = w * static_cast<uint32_t>(sizeof(FramePixel));
  const uint32_t tag = kTagOut0 + buffer;
  if (h == 1) {
    mfc_put(g_out[buffer], ea, bytes, tag, 0, 0);
    return;
  }
  if ((ea >> 32) != ((ea + uint64_t(h - 1) * a.frame_row_bytes) >> 32))
    fail("a tile's rows cross a 4 GB boundary of the EA space");
  cellrt::MfcListElement* e = g_out_list[buffer];
  for (uint32_t j = 0; j < h; ++j, ++e)
    *e = cellrt::mfc_list_element(static_cast<uint32_t>(ea + uint64_t(j) * a.frame_row_bytes), bytes);
  mfc_putl(g_out[buffer], ea, g_out_list[buffer], h * static_cast<uint32_t>(sizeof(cellrt::MfcListElement)), tag, 0, 0);
}

// Renders one work item piece by piece, alternating over the out_buffers buffers: a tile in
// one piece, a row in runs of kBufferPixels.
void render_item(const SceneView& scene, const PixelCamera& cam, const PixelRect& r, uint32_t* buffer) {
  const RenderArgs& a = g_args;
  if (r.height > kMaxPieceRows || (r.height > 1 && r.width * r.height > kBufferPixels))
    fail("a work item of several rows larger than an output buffer");
  const uint32_t piece_w = r.width < kBufferPixels ? r.width : kBufferPixels;
  for (uint32_t x0 = r.x0; x0 < r.x0 + r.width; x0 += piece_w) {
    const uint32_t w = r.x0 + r.width - x0 < piece_w ? r.x0 + r.width - x0 : piece_w;
    // The one wait before a buffer is refilled: the put that last used it has completed.
#if !defined(CELLRT_TEST_SKIP_OUTPUT_WAIT)  // a test-only variant skips it: a race (tests/races/)
    wait_tag(kTagOut0 + *buffer);
#endif
    FramePixel* const pixels = g_out[*buffer];
    PixelWork work;
    const SupersampleSpec ss{a.supersample, a.supersample_level, a.supersample_threshold};
    const bool covered = piece_covered(x0, r.y0, w, r.height);
    if (kPrimaryRayPackets && ss.mode == kSupersampleOff && covered) {
      // Primary rays in 4-wide packets (2x2 quads, or runs of 4 in one row): tracer/shared/packet.h.
      // (tests/races/render_race_test.cpp finds the pixel store below by its text: switching
      // packets on means pointing it at this one.)
      trace_block(scene, cam, x0, r.y0, w, r.height, a.max_depth, a.accel, &work,
                  [pixels](uint32_t index, Vec3 c) { pixels[index] = FramePixel{c.x, c.y, c.z, 1.0f}; });
    } else {
      // Each primary ray of the pixel (one, or the supersampling's samples) through this;
      // in an empty coverage cell none is cast: every one would miss, so each sample is the
      // colour a miss gives (shade_path's), and the pixel is the one value the same
      // supersampling arithmetic makes of them, worked out at the piece's first such pixel.
      bool empty_cell = false;
      const Vec3 miss = Vec3{0.0f, 0.0f, 0.0f} + scene.header->background * 1.0f;
      auto trace_sample = [&](float fx, float fy) {
        if (empty_cell) return miss;
        ++work.primary_rays;
        return trace_path(scene, sample_ray(cam, fx, fy), a.max_depth, a.accel, &work);
      };
      bool have_background = false;
      Vec3 background{0.0f, 0.0f, 0.0f};
      FramePixel* out = pixels;
      for (uint32_t y = r.y0; y < r.y0 + r.height; ++y) {
        for (uint32_t x = x0; x < x0 + w; ++x, ++out) {
          empty_cell = !covered && !pixel_covered(x, y);
          if (empty_cell && !have_background) {
            background = supersample_pixel(ss, g_samples, x, y, trace_sample);
            have_background = true;
          }
          if (empty_cell) ++g_counters.skipped_pixels;
          const Vec3 c = empty_cell ? background : supersample_pixel(ss, g_samples, x, y, trace_sample);
          *out = FramePixel{c.x, c.y, c.z, 1.0f};
        }
      }
    }
    // The header's depth is checked above, but a damaged tree may be deeper than it says:
    // kd_walk stops at the stack bound and counts it, and the piece is not put.
    if (work.trace.stack_overflows != 0) fail("KD-tree deeper than the traversal stack");
    g_counters.pixels += w * r.height;
    add_work(work);
    put_piece(*buffer, x0, r.y0, w, r.height);
    *buffer = *buffer + 1u < a.out_buffers ? *buffer + 1u : 0u;
  }
}

// 1, for a scene larger than the LS (RenderArgs::cache_ls_bytes != 0): the header and the
// small resident sections of the blob (planes, materials, lights) into LS, and a software
// cache over the whole blob in main memory for the KD nodes, leaf lists, spheres and triangles. The PPE validated the
// blob's links (validate_scene_blob); here the header is checked, and every cached read is
// bounded by the blob (a damaged index stops the program instead of reading other memory).
SceneView get_cached_scene() {
  const RenderArgs& a = g_args;
  mfc_get(&g_header, a.blob_ea, sizeof(BlobHeader), kTagScene, 0, 0);
  wait_tag(kTagScene);
  if (const char* why = blob_header_error(g_header, a.blob_bytes)) fail(why);
  const uint32_t tail_offset = blob_resident_offset(g_header);
  if (blob_resident_end(g_header) < tail_offset) fail("scene blob: the triangle section comes before the planes");
  const uint32_t tail_bytes = blob_resident_end(g_header) - tail_offset;
  uint8_t* tail = static_cast<uint8_t*>(cellrt::spu::ls_alloc(tail_bytes != 0 ? tail_bytes : 16u, 128));
  for (uint32_t off = 0; off < tail_bytes; off += kMaxDmaBytes) {
    const uint32_t n = tail_bytes - off < kMaxDmaBytes ? tail_bytes - off : kMaxDmaBytes;
    mfc_get(tail + off, a.blob_ea + tail_offset + off, n, kTagScene, 0, 0);
  }
  void* lines = cellrt::spu::ls_alloc(a.cache_ls_bytes, 128);
  if (!g_cache.init(lines, a.cache_ls_bytes, a.blob_ea, a.blob_bytes, kTagCache))
    fail("software cache: no room for one set in the LS given to it");
  spu_write_decrementer(0xFFFFFFFFu);  // the miss stall clock
  wait_tag(kTagScene);
  return make_cached_scene_view(&g_header, tail, &g_cache);
}

int render_main(uint64_t /*spe_id*/, uint64_t argp, uint64_t /*envp*/) {
  g_counters = RenderCounters{};
  g_samples = nullptr;
  g_coverage = nullptr;
  // Arguments.
  mfc_get(&g_args, argp, sizeof(RenderArgs), kTagArgs, 0, 0);
  wait_tag(kTagArgs);
  const RenderArgs& a = g_args;
  if (a.spe_count == 0 || a.spe_index >= a.spe_count) fail("bad SPE index/count in the arguments");
  if (a.width == 0 || a.height == 0 || a.frame_row_bytes < a.width * sizeof(FramePixel) ||
      a.frame_row_bytes % 16 != 0)
    fail("bad image size in the arguments");
  if (a.accel != kAccelNone && a.accel != kAccelKdTree) fail("unknown acceleration mode");
  if (a.schedule != kScheduleRows && a.schedule != kScheduleTiles && a.schedule != kScheduleDynamic &&
      a.schedule != kScheduleMailbox)
    fail("unknown schedule");
  if (!schedule_is_static(a.schedule) && a.item_pixels == 0) fail("work items of 0 pixels");
  if (a.schedule == kScheduleDynamic && (a.work_counter_ea & 127) != 0) fail("work counter EA not 128-byte aligned");
  if (a.out_buffers < 1 || a.out_buffers > kMaxOutBuffers) fail("out_buffers must be 1 or 2");
  if (a.scene_dma != kSceneDmaList && a.scene_dma != kSceneDmaGets) fail("unknown scene DMA mode");
  if (a.blob_bytes == 0 || a.blob_bytes % 16 != 0 || (a.blob_ea & 127) != 0) fail("bad scene blob size or EA");
  if (const char* why = supersample_spec_error(SupersampleSpec{a.supersample, a.supersample_level, a.supersample_threshold}))
    fail(why);
  if (a.coverage_ea != 0) {
    const CoverageGrid grid = coverage_grid(a.width, a.height);
    if ((a.coverage_ea & 15) != 0 || a.coverage_bytes != grid.bytes || a.coverage_cell_shift != grid.cell_shift ||
        a.coverage_cells_x != grid.cells_x)
      fail("bad coverage mask in the arguments");
    // Whole 128-byte lines, so the blob after it needs no alignment padding (the PPE's LS
    // budget counts the same: coverage_ls_bytes).
    uint8_t* mask = static_cast<uint8_t*>(cellrt::spu::ls_alloc(coverage_ls_bytes(a.coverage_bytes), 128));
    mfc_get(mask, a.coverage_ea, a.coverage_bytes, kTagArgs, 0, 0);
    wait_tag(kTagArgs);
    g_coverage = mask;
  }
  if (a.supersample == kSupersampleAdaptive) {
    g_samples = static_cast<SampleCache*>(cellrt::spu::ls_alloc(sizeof(SampleCache), 16));
    clear_sample_cache(g_samples);
  }

  // 1. The scene, next to the program and its buffers in the LS, or behind the software cache.
  // ls_alloc never returns null: running out of LS stops the program with a message naming
  // the LS budget (spe_runtime/ls_alloc.h).
  SceneView scene;
  if (a.cache_ls_bytes == 0) {
    uint8_t* blob = static_cast<uint8_t*>(cellrt::spu::ls_alloc(a.blob_bytes, 128));
    get_scene(blob);
    if (const char* why = blob_header_error(*reinterpret_cast<const BlobHeader*>(blob), a.blob_bytes)) fail(why);
    scene = make_scene_view(blob);
    if (const char* why = blob_links_error(scene)) fail(why);
  } else {
    scene = get_cached_scene();
  }
  const BlobHeader& h = *scene.header;
  if (a.accel == kAccelKdTree && h.nodes.count == 0 && h.spheres.count != 0) fail("kdtree mode but the blob has no tree");
  if (h.kd_max_depth > kKdMaxTreeDepth) fail("KD-tree deeper than the traversal stack");
  const PixelCamera cam{a.eye, a.top_left, a.pixel_dx, a.pixel_dy};

  // 2 and 3. Work items until the schedule has none left.
  ScheduleState schedule{work_item_count(a.schedule, a.width, a.height, a.item_pixels), a.spe_index};
  uint32_t buffer = 0;
  uint32_t item = 0;
  while (next_item(&schedule, &item)) {
    render_item(scene, cam, work_item_rect(a.schedule, a.width, a.height, a.item_pixels, item), &buffer);
    ++g_counters.work_items;
    if (a.schedule == kScheduleRows) ++g_counters.rows;
  }
  for (uint32_t b = 0; b < a.out_buffers; ++b) wait_tag(kTagOut0 + b);

  // 4. Counters.
  if (a.cache_ls_bytes != 0) {
    g_counters.cache_hits = g_cache.stats().hits;
    g_counters.cache_misses = g_cache.stats().misses;
    g_counters.cache_stall_ticks = g_cache.stats().stall_ticks;
  }
  mfc_put(&g_counters, a.counters_ea, sizeof(RenderCounters), kTagArgs, 0, 0);
  wait_tag(kTagArgs);
  return 0;
}

}  // namespace

CELLRT_SPU_MAIN(render_main)
