// The misuse suite's SPU program (tests/races/race_check_test.cpp): one DMA race per case, the
// classic mistakes of SPU code, and ordered variants of them that are not races.
//
//   argp  EA of a 1 KiB main-memory block the test filled (bytes 0..511 read by gets, 512..1023
//         written by puts)
//   envp  the case (RaceCase below)
// Writes to the outbound mailbox: the LS address of its buffer `a`, then one word of what it
// observed (the test's "checks off" half compares it with what the hardware could give).
//
// The `// @name` comments mark the lines the race reports must name; the test finds them in
// this file, so the expected lines follow the code when it is edited.
#include "spe_runtime/spu.h"

namespace {

enum RaceCase : uint64_t {
  kReadBeforeWait = 1,
  kWriteDuringGet = 2,
  kPutSourceChanged = 3,
  kGetGetLsOverlap = 4,
  kGetIntoPutSource = 5,
  kPutPutMemoryOverlap = 6,
  kGetAfterPutOfTheSameEa = 7,
  kListChangedInFlight = 8,
  // The LS access check pass's merged tests (one inline test for several accesses of a block
  // off one base): the race is the second access's, and a call between two accesses keeps
  // their tests apart (what it issues or waits for is seen by the second).
  kMergedSecondStoreRaces = 9,
  kPutIssuedByACallBetween = 10,
  // Not races: the same patterns, ordered.
  kReadAfterWait = 20,
  kFencedGetAfterPut = 21,
  kBarrierBetween = 22,
  kWaitBetween = 23,
  kWaitByACallBetween = 24,
};

constexpr uint32_t kIn = 0;      // offset of the get data in the test's block
constexpr uint32_t kOut = 512;   // offset of the put data

void wait_tags(uint32_t mask) {
  mfc_write_tag_mask(mask);
  mfc_read_tag_status_all();
}

// Out of line on purpose: calls that issue or retire a DMA between two stores of one block.
__attribute__((noinline)) void put_upper_half(uint32_t* a, uint64_t ea) {
  mfc_put(a + 16, ea, 64, 15, 0, 0);  // @put-by-call
}
__attribute__((noinline)) void wait_tag_15() { wait_tags(1u << 15); }

int race_main(uint64_t, uint64_t argp, uint64_t envp) {
  auto* a = static_cast<uint32_t*>(cellrt::spu::ls_alloc(256, 128));
  auto* b = static_cast<uint32_t*>(cellrt::spu::ls_alloc(256, 128));
  for (int i = 0; i < 64; ++i) a[i] = b[i] = 0;
  uint32_t seen = 0;
  switch (envp) {
    case kReadBeforeWait:
      mfc_get(a, argp + kIn, 128, 3, 0, 0);  // @get-read
      seen = a[0];                           // @read
      wait_tags(1u << 3);
      break;
    case kWriteDuringGet:
      mfc_get(a, argp + kIn, 128, 4, 0, 0);  // @get-write
      a[1] = 7;                              // @write
      wait_tags(1u << 4);
      seen = a[1];
      break;
    case kPutSourceChanged:
      a[0] = 1;
      mfc_put(a, argp + kOut, 128, 5, 0, 0);  // @put-source
      a[0] = 2;                               // @change-source
      wait_tags(1u << 5);
      break;
    case kGetGetLsOverlap:
      mfc_get(a, argp + kIn, 128, 6, 0, 0);        // @get-first
      mfc_get(a + 16, argp + kIn + 256, 128, 7, 0, 0);  // @get-second
      wait_tags((1u << 6) | (1u << 7));
      seen = a[16];
      break;
    case kGetIntoPutSource:
      for (int i = 0; i < 32; ++i) a[i] = 0x5000u + i;
      mfc_put(a, argp + kOut, 128, 8, 0, 0);  // @put-inplace
      mfc_get(a, argp + kIn, 128, 8, 0, 0);   // @get-inplace
      wait_tags(1u << 8);
      break;
    case kPutPutMemoryOverlap:
      for (int i = 0; i < 32; ++i) {
        a[i] = 0xA0u;
        b[i] = 0xB0u;
      }
      mfc_put(a, argp + kOut, 128, 10, 0, 0);  // @put-first
      mfc_put(b, argp + kOut, 128, 11, 0, 0);  // @put-second
      wait_tags((1u << 10) | (1u << 11));
      break;
    case kGetAfterPutOfTheSameEa:
      for (int i = 0; i < 32; ++i) a[i] = 0xC0u + i;
      mfc_put(a, argp + kOut, 128, 12, 0, 0);  // @put-then-get
      mfc_get(b, argp + kOut, 128, 12, 0, 0);  // @get-after-put
      wait_tags(1u << 12);
      seen = b[0];
      break;
    case kListChangedInFlight: {
      auto* list = static_cast<cellrt::MfcListElement*>(cellrt::spu::ls_alloc(16, 8));
      list[0] = cellrt::MfcListElement{64, static_cast<uint32_t>(argp + kIn)};
      list[1] = cellrt::MfcListElement{64, static_cast<uint32_t>(argp + kIn + 64)};
      mfc_getl(a, argp, list, 16, 13, 0, 0);  // @getl
      list[1].eal = static_cast<uint32_t>(argp + kIn + 128);  // @change-list
      wait_tags(1u << 13);
      break;
    }
    case kMergedSecondStoreRaces:
      // Words 15 and 16 of `a`: one test of bytes [60, 68) before the first store; only the
      // second (word 16, the put's first) overlaps the put in flight.
      mfc_put(a + 16, argp + kOut, 64, 14, 0, 0);  // @put-merged
      a[15] = static_cast<uint32_t>(envp);
      a[16] = static_cast<uint32_t>(argp);  // @merged-second
      wait_tags(1u << 14);
      break;
    case kPutIssuedByACallBetween:
      a[15] = static_cast<uint32_t>(envp);
      put_upper_half(a, argp + kOut);
      a[16] = static_cast<uint32_t>(argp);  // @after-call
      wait_tags(1u << 15);
      break;
    case kReadAfterWait:
      mfc_get(a, argp + kIn, 128, 3, 0, 0);
      wait_tags(1u << 3);
      seen = a[0];
      break;
    case kFencedGetAfterPut:
      for (int i = 0; i < 32; ++i) a[i] = 0xC0u + i;
      mfc_put(a, argp + kOut, 128, 12, 0, 0);
      mfc_getf(a, argp + kOut, 128, 12, 0, 0);
      wait_tags(1u << 12);
      seen = a[0];
      break;
    case kBarrierBetween:
      for (int i = 0; i < 32; ++i) a[i] = 0xC0u + i;
      mfc_put(a, argp + kOut, 128, 12, 0, 0);
      mfc_barrier(0);
      mfc_get(b, argp + kOut, 128, 14, 0, 0);
      wait_tags((1u << 12) | (1u << 14));
      seen = b[0];
      break;
    case kWaitBetween:
      for (int i = 0; i < 32; ++i) a[i] = 0xC0u + i;
      mfc_put(a, argp + kOut, 128, 12, 0, 0);
      wait_tags(1u << 12);
      a[0] = 1;
      mfc_get(a, argp + kOut, 128, 12, 0, 0);
      wait_tags(1u << 12);
      seen = a[0];
      break;
    case kWaitByACallBetween:
      mfc_put(a + 16, argp + kOut, 64, 15, 0, 0);
      a[15] = static_cast<uint32_t>(envp);
      wait_tag_15();
      a[16] = static_cast<uint32_t>(argp);
      break;
    default:
      cellrt::spu::abort_program("race_kinds_spu: unknown case");
  }
  spu_write_out_mbox(cellrt::spu::ls_address(a));
  spu_write_out_mbox(seen);
  return 0;
}

}  // namespace

CELLRT_SPU_MAIN(race_main)
