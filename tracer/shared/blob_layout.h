// The scene blob and the per-SPE argument block: the bytes the PPE writes to main memory and
// the SPU render program DMAs into its local store. docs/blob-layout.md describes every field.
//
// Layout rules (property 7 of docs/design-properties.md): fixed-width fields only (uint32_t, uint64_t EAs,
// float), named padding, every struct a multiple of 16 bytes, offsets pinned by static_assert;
// no pointers, size_t, bool, enums or bitfields. Sections refer to each other by index
// relative to their section start, so the blob means the same wherever it is loaded.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "tracer/shared/vec3.h"

namespace cellrt::tracer {

constexpr uint32_t kBlobMagic = 0x43524254u;  // "CRBT"
// 2: the triangle section (header word 128) and leaf lists that name spheres and triangles.
constexpr uint32_t kBlobVersion = 2u;
constexpr uint32_t kBlobAlign = 128u;         // blob start and section alignment (DMA-friendly)

// Offset and element count of one section, relative to the blob start.
struct BlobSection {
  uint32_t offset;
  uint32_t count;
};
static_assert(sizeof(BlobSection) == 8, "section descriptor is 8 bytes");

struct BlobHeader {
  uint32_t magic;         // kBlobMagic
  uint32_t version;       // kBlobVersion
  uint32_t total_bytes;   // whole blob, header included, a multiple of 128
  uint32_t kd_max_depth;  // deepest node of the tree (0 when there is no tree)
  BlobSection nodes;      // KdNode[]      (count 0 = no tree: brute force only)
  BlobSection indices;    // uint32_t[]    primitive indices of the leaves (kd_prim_is_sphere)
  BlobSection spheres;    // BlobSphere[]
  BlobSection planes;     // BlobPlane[]   infinite planes, never in the tree
  BlobSection materials;  // BlobMaterial[]
  BlobSection lights;     // BlobLight[]
  Vec3 bounds_min;        // box of all spheres (the tree's root voxel)
  uint32_t pad0;
  Vec3 bounds_max;
  uint32_t pad1;
  Vec3 ambient;           // ambient light colour
  uint32_t pad2;
  Vec3 background;        // colour of rays that hit nothing
  uint32_t pad3;
  BlobSection triangles;  // BlobTriangle[] (mesh triangles, in the tree with the spheres)
  uint32_t reserved[2];
};
static_assert(sizeof(BlobHeader) == 144, "BlobHeader layout");
static_assert(offsetof(BlobHeader, triangles) == 128, "BlobHeader layout");
static_assert(offsetof(BlobHeader, nodes) == 16, "BlobHeader layout");
static_assert(offsetof(BlobHeader, lights) == 56, "BlobHeader layout");
static_assert(offsetof(BlobHeader, bounds_min) == 64, "BlobHeader layout");
static_assert(offsetof(BlobHeader, bounds_max) == 80, "BlobHeader layout");
static_assert(offsetof(BlobHeader, ambient) == 96, "BlobHeader layout");
static_assert(offsetof(BlobHeader, background) == 112, "BlobHeader layout");
static_assert(sizeof(BlobHeader) % 16 == 0, "BlobHeader is a multiple of 16 bytes");

// A KD-tree node in 8 bytes (PBRT's layout, as two words so no bitfields are needed):
//   word0: interior: the split position (float bits); leaf: first entry in `indices`
//   word1: low 2 bits: split axis 0/1/2, or 3 for a leaf;
//          bits 2..31: interior: index of the above (right) child; leaf: number of primitives.
// The below (left) child of an interior node is always the next node.
struct KdNode {
  uint32_t word0;
  uint32_t word1;
};
static_assert(sizeof(KdNode) == 8, "KdNode is 8 bytes");
constexpr uint32_t kKdLeaf = 3u;

inline uint32_t float_bits(float f) {
  uint32_t u;
  __builtin_memcpy(&u, &f, sizeof u);
  return u;
}
inline float bits_float(uint32_t u) {
  float f;
  __builtin_memcpy(&f, &u, sizeof f);
  return f;
}
inline KdNode kd_interior(uint32_t axis, float split, uint32_t above_child) {
  return KdNode{float_bits(split), axis | (above_child << 2)};
}
inline KdNode kd_leaf(uint32_t first_index, uint32_t count) {
  return KdNode{first_index, kKdLeaf | (count << 2)};
}
inline bool kd_is_leaf(const KdNode& n) { return (n.word1 & 3u) == kKdLeaf; }
inline uint32_t kd_axis(const KdNode& n) { return n.word1 & 3u; }
inline float kd_split(const KdNode& n) { return bits_float(n.word0); }
inline uint32_t kd_above_child(const KdNode& n) { return n.word1 >> 2; }
inline uint32_t kd_leaf_first(const KdNode& n) { return n.word0; }
inline uint32_t kd_leaf_count(const KdNode& n) { return n.word1 >> 2; }
constexpr uint32_t kKdMaxChildIndex = (1u << 30) - 1u;

// The tree's primitive numbering, used by the leaf lists: spheres 0 .. S-1, then the
// triangles, S .. S+T-1 (triangle i is entry S + i). One list, so that a leaf holds both kinds
// and the KD-tree is the same tree over all bounded primitives.
inline bool kd_prim_is_sphere(uint32_t prim, uint32_t sphere_count) { return prim < sphere_count; }

struct BlobSphere {
  Vec3 center;
  float radius;
  uint32_t material;  // index into materials
  uint32_t pad[3];
};
static_assert(sizeof(BlobSphere) == 32, "BlobSphere layout");
static_assert(offsetof(BlobSphere, radius) == 12, "BlobSphere layout");
static_assert(offsetof(BlobSphere, material) == 16, "BlobSphere layout");

// The plane { p : dot(normal, p) == offset }, normal of unit length.
struct BlobPlane {
  Vec3 normal;
  float offset;
  uint32_t material;
  uint32_t pad[3];
};
static_assert(sizeof(BlobPlane) == 32, "BlobPlane layout");
static_assert(offsetof(BlobPlane, material) == 16, "BlobPlane layout");

// A mesh triangle: its vertices (eye-relative, like every blob coordinate) and the unit
// geometric normal, cross(v1 - v0, v2 - v0) normalised in double on the PPE (so that a tiny
// triangle's normal does not underflow in float: the SPU flushes denormals). `degenerate` is 1
// for a triangle of zero area (repeated vertices, collinear): it is in no leaf list and never
// hit (shared/triangle.h), and its normal is zero. The vertices sit at 0, 16 and 32, each
// 16-byte aligned for quadword loads.
struct BlobTriangle {
  Vec3 v0;
  uint32_t material;  // index into materials
  Vec3 v1;
  uint32_t degenerate;
  Vec3 v2;
  uint32_t pad0;
  Vec3 normal;
  uint32_t pad1;
};
static_assert(sizeof(BlobTriangle) == 64, "BlobTriangle layout");
static_assert(offsetof(BlobTriangle, material) == 12, "BlobTriangle layout");
static_assert(offsetof(BlobTriangle, v1) == 16, "BlobTriangle layout");
static_assert(offsetof(BlobTriangle, degenerate) == 28, "BlobTriangle layout");
static_assert(offsetof(BlobTriangle, v2) == 32, "BlobTriangle layout");
static_assert(offsetof(BlobTriangle, normal) == 48, "BlobTriangle layout");

// The thesis's material: colour and three levels in [0, 1]; `shininess` is the Phong
// exponent of the specular term (a whole number, evaluated by repeated squaring).
struct BlobMaterial {
  Vec3 colour;
  float diffuse;
  float specular;
  float reflection;
  uint32_t shininess;
  uint32_t pad0;
};
static_assert(sizeof(BlobMaterial) == 32, "BlobMaterial layout");
static_assert(offsetof(BlobMaterial, diffuse) == 12, "BlobMaterial layout");
static_assert(offsetof(BlobMaterial, shininess) == 24, "BlobMaterial layout");

struct BlobLight {
  Vec3 position;
  uint32_t pad0;
  Vec3 colour;
  uint32_t pad1;
};
static_assert(sizeof(BlobLight) == 32, "BlobLight layout");
static_assert(offsetof(BlobLight, colour) == 16, "BlobLight layout");

// ---- The per-SPE argument block (argp points at it) ----

constexpr uint32_t kAccelNone = 0u;    // brute force: every sphere for every ray
constexpr uint32_t kAccelKdTree = 1u;
// Schedules: how the frame's work items are shared out (tracer/shared/work_items.h).
constexpr uint32_t kScheduleRows = 0u;     // SPE k renders rows k, k+n, k+2n, ... (the thesis)
constexpr uint32_t kScheduleTiles = 1u;    // SPE k renders 16x16 tiles k, k+n, ...
constexpr uint32_t kScheduleDynamic = 2u;  // each SPE takes the next run from a shared counter
constexpr uint32_t kScheduleMailbox = 3u;  // the PPE hands out runs through the mailboxes

// How the SPU brings the scene blob into its LS (gets, the default, measured the faster:
// docs/tracer.md, "Double buffering and the scene DMA, measured").
constexpr uint32_t kSceneDmaGets = 0u;     // one mfc_get per <= 16 KiB, all on one tag
constexpr uint32_t kSceneDmaList = 1u;     // one mfc_getl, one list element per <= 16 KiB

// The output: one RGBA float pixel (16 bytes) per pixel, rows `frame_row_bytes` apart.
struct FramePixel {
  float r, g, b, a;
};
static_assert(sizeof(FramePixel) == 16, "FramePixel layout");

struct RenderArgs {
  uint64_t blob_ea;         // scene blob (128-aligned)
  uint64_t frame_ea;        // FramePixel rows (128-aligned)
  uint64_t counters_ea;     // this SPE's RenderCounters (128-aligned)
  uint32_t blob_bytes;      // == header.total_bytes
  uint32_t width;
  uint32_t height;
  uint32_t frame_row_bytes; // width * 16 rounded up to 128
  uint32_t spe_index;       // k
  uint32_t spe_count;       // n
  uint32_t max_depth;       // reflection limit: reflection rays per primary ray, at most
  uint32_t accel;           // kAccelNone / kAccelKdTree
  uint32_t schedule;        // kSchedule*
  uint32_t out_buffers;     // 1: wait for each put before refilling; 2: double buffering
  // Camera, as the thesis gives it: focal point and the view plane; pixel (x, y) centre is
  // eye + top_left + (x + 0.5) * pixel_dx + (y + 0.5) * pixel_dy: top_left is relative to the
  // eye, so a camera far from the origin keeps sub-pixel steps (shared/whitted.h).
  Vec3 eye;
  uint32_t pad1;
  Vec3 top_left;
  uint32_t pad2;
  Vec3 pixel_dx;
  uint32_t pad3;
  Vec3 pixel_dy;
  uint32_t pad4;
  // Schedule and DMA choices (docs/tracer.md, "Schedules").
  uint64_t work_counter_ea; // dynamic: the shared 128-byte line whose word 0 is the next item
  uint32_t item_pixels;     // dynamic, mailbox: pixels per work item (a run of one row)
  uint32_t scene_dma;       // kSceneDmaGets / kSceneDmaList
  // 0: the whole blob is DMAed into LS. Otherwise the blob stays in main memory and the SPU
  // reads its KD nodes, leaf lists and spheres through a software cache of this many LS
  // bytes (spe_runtime/software_cache.h); only the header, planes, materials and lights are
  // copied into LS (docs/tracer.md, "Scenes larger than the local store").
  uint32_t cache_ls_bytes;
  // Supersampling (tracer/shared/supersampling.h): kSupersampleOff / Uniform / Adaptive, the
  // uniform side n or the adaptive subdivision levels, and the adaptive threshold.
  uint32_t supersample;
  uint32_t supersample_level;
  float supersample_threshold;
  // The screen-space skip (tracer/shared/coverage_mask.h): the coverage mask's EA (16-aligned)
  // and size, 0 and 0 for none (every pixel traced); its cells are 2^coverage_cell_shift
  // pixels on a side, coverage_cells_x to a row.
  uint64_t coverage_ea;
  uint32_t coverage_bytes;
  uint32_t coverage_cell_shift;
  uint32_t coverage_cells_x;
  uint32_t pad5[3];
};
static_assert(sizeof(RenderArgs) == 192, "RenderArgs layout");
static_assert(offsetof(RenderArgs, coverage_ea) == 160, "RenderArgs layout");
static_assert(offsetof(RenderArgs, coverage_cells_x) == 176, "RenderArgs layout");
static_assert(offsetof(RenderArgs, blob_bytes) == 24, "RenderArgs layout");
static_assert(offsetof(RenderArgs, schedule) == 56, "RenderArgs layout");
static_assert(offsetof(RenderArgs, eye) == 64, "RenderArgs layout");
static_assert(offsetof(RenderArgs, out_buffers) == 60, "RenderArgs layout");
static_assert(offsetof(RenderArgs, pixel_dy) == 112, "RenderArgs layout");
static_assert(offsetof(RenderArgs, work_counter_ea) == 128, "RenderArgs layout");
static_assert(offsetof(RenderArgs, item_pixels) == 136, "RenderArgs layout");
static_assert(offsetof(RenderArgs, scene_dma) == 140, "RenderArgs layout");
static_assert(offsetof(RenderArgs, cache_ls_bytes) == 144, "RenderArgs layout");
static_assert(offsetof(RenderArgs, supersample) == 148, "RenderArgs layout");
static_assert(offsetof(RenderArgs, supersample_threshold) == 156, "RenderArgs layout");

// What one SPE counted, put to main memory when it finishes.
struct RenderCounters {
  uint64_t primary_rays;
  uint64_t shadow_rays;
  uint64_t reflection_rays;
  uint64_t sphere_tests;
  uint64_t plane_tests;
  uint64_t node_steps;      // interior nodes visited
  uint64_t leaf_visits;
  uint64_t shaded_hits;     // hit points shaded (once per light loop)
  uint64_t light_samples;   // (hit, light) pairs evaluated
  uint64_t pixels;
  uint64_t rows;            // whole rows rendered (the rows schedule; 0 for the others)
  uint64_t charged_cycles;  // SPU cycles charged by hand: 0 (the timing pass times the program)
  uint64_t work_items;      // items of the schedule rendered (tracer/shared/work_items.h)
  uint64_t triangle_tests;  // ray/triangle tests (shared/triangle.h)
  // The software cache (RenderArgs::cache_ls_bytes != 0; all 0 without it): element reads
  // that found their line in LS, reads that fetched it, and decrementer ticks spent waiting.
  uint64_t cache_hits;
  uint64_t cache_misses;
  uint64_t cache_stall_ticks;
  // Pixels given the background colour without a ray: their coverage cell is empty.
  uint64_t skipped_pixels;
};
static_assert(sizeof(RenderCounters) == 144, "RenderCounters layout");

}  // namespace cellrt::tracer
