// What a primary ray's path met, as one number: adaptive supersampling's discontinuity test
// (tracer/shared/supersampling.h). Two samples with different signatures lie on different
// sides of a geometric edge (another primitive hit first, or none), a shadow edge (another
// number of the lights hidden from the hit point), or such an edge seen in the first
// reflection, however little their colours differ: with 10 lights a shadow of one of them
// dims a surface by a tenth, under any useful colour threshold.
//
// The signature comes out of the one shading code (shade_path_from, whitted.h), through
// queries that forward to the kernel's and note what they answered; the colour is the same
// float arithmetic as trace_path's. Counted per bounce: the primitive hit (its key, or a miss)
// and the number of occluded shadow rays, for the primary hit and the first reflection (a
// deeper bounce is weighted by two reflectivities, at most 0.25 in the thesis's scenes).
// Lights behind the surface cast no shadow ray, so the terminator, where shading is smooth,
// does not change the signature.
#pragma once

#include <stdint.h>

#include "tracer/shared/whitted.h"

namespace cellrt::tracer {

struct SignedSample {
  Vec3 colour;
  uint32_t signature;
};

constexpr uint32_t kSignatureBounces = 2;  // the primary hit and the first reflection

namespace sample_signature_detail {

// One step of FNV-1a over 32-bit words: order-sensitive and cheap on the SPU (a multiply).
constexpr uint32_t mix(uint32_t h, uint32_t word) { return (h ^ word) * 16777619u; }
constexpr uint32_t kBasis = 2166136261u;
constexpr uint32_t kMissWord = 0xFFFFFFFFu;  // no hit_key is this

}  // namespace sample_signature_detail

// The signature of a primary ray that hits nothing, which an empty coverage cell's samples get
// without being traced: the same as a traced miss's, so a pixel beside the cell sees no edge
// between the two.
constexpr uint32_t kMissSignature = sample_signature_detail::mix(sample_signature_detail::kBasis,
                                                                 sample_signature_detail::kMissWord);

namespace sample_signature_detail {

struct SignatureState {
  uint32_t bounce = 0;     // hits reported so far (the primary one first)
  uint32_t occluded = 0;   // occluded shadow rays at the current bounce
  uint32_t hash = kBasis;
  void hit(const Hit& h) {
    if (bounce < kSignatureBounces) hash = mix(hash, h.hit() ? h.key() : kMissWord);
    ++bounce;
    occluded = 0;
  }
  void shadow(bool blocked) {
    if (blocked && bounce <= kSignatureBounces) hash = mix(hash, 0x9E3779B9u + bounce * 64u + ++occluded);
  }
};

// The kernel's queries, noting each answer in `state`.
struct SigningQueries {
  KernelQueries kernel;
  SignatureState* state;
  Hit nearest(const Ray& ray, TraceWork* w) const {
    const Hit h = kernel.nearest(ray, w);
    state->hit(h);
    return h;
  }
  bool occluded_by(const Ray& ray, float t_max, TraceWork* w) const {
    const bool blocked = kernel.occluded_by(ray, t_max, w);
    state->shadow(blocked);
    return blocked;
  }
};

}  // namespace sample_signature_detail

// trace_path's colour along `ray` and its signature.
inline SignedSample trace_signed_path(const SceneView& s, Ray ray, uint32_t max_depth, uint32_t accel, PixelWork* w) {
  sample_signature_detail::SignatureState state;
  const sample_signature_detail::SigningQueries q{KernelQueries{s, accel}, &state};
  const Hit first = q.nearest(ray, &w->trace);
  const Vec3 c = shade_path(s, q, ray, first, max_depth, w);
  return SignedSample{c, state.hash};
}

}  // namespace cellrt::tracer
