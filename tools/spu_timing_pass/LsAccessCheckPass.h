// The LS access check pass: the instrumentation of the checked build of an SPU program
// (lib<name>.checked.so), which the DMA race checker (spe_runtime/backend/dma_race_checker.h,
// `cellrt render --check races`) needs to see the program's own loads and stores.
//
// Runs after the SPU timing pass, at OptimizerLast, and does something only when clang is
// given `-mllvm -cellrt-ls-access-check` (with the plugin loaded early: -fplugin= as well as
// -fpass-plugin=). Because it runs after the timing pass, nothing it adds is costed: the
// checked build's simulated time is the timed build's.
//
// Each load, store, memcpy/memmove/memset that may touch DMA-able local store is covered by an
// inline test of a host address range against the watch hull `cellrt_race_watch`; on a hit the
// test's cold branch calls the module's reporter (one per module, preserve_all calling
// convention, so the branch is an address, an immediate and a call with nothing spilled
// around it), which calls `cellrt_race_hook` once per covered access with that access's own
// address, size, kind and site number. Each runtime call first stores its own site number in
// `cellrt_race_call_site`. The symbols, and the site table, are those of
// spe_runtime/backend/dma_race_abi.h.
//
// One test covers one access, or several: loads and stores of one basic block off the same
// base pointer at constant offsets (GetPointerBaseWithConstantOffset), with no call of any kind
// between them (a runtime call, or a function that may make one) and all within 128 bytes, are
// tested once, before the first of them, against the union of their byte ranges. That is
// exact, not an approximation: a race is an access overlapping a DMA in flight, what is in
// flight changes only in a runtime call, so every member sees at the first one's test the
// state it would see at its own; and on a hit each member is still passed to the hook as
// itself, so the reports and their counts are those of a test per access. (A 4-wide packet's
// lanes read through one reference, or a pixel's four float stores, are one test.) A memcpy,
// memmove or memset is tested alone. `cellrt_race_tests` and `cellrt_race_merged_tests` (not
// read by the runtime) say how many tests the module has and how many cover several accesses.
//
// A site is the innermost inlined frame outside spe_runtime's headers with a known line (an
// instruction merged from several lines has line 0; its caller's line is used instead).
//
// Not instrumented: accesses to constant globals (a get cannot write them: they are read-only
// pages), to the runtime's and the passes' own globals, to stack objects whose address never
// escapes (no DMA can name them), and the runtime calls' table plumbing.
#pragma once

#include "llvm/IR/PassManager.h"

namespace cellrt::spu_timing {

class LsAccessCheckPass : public llvm::PassInfoMixin<LsAccessCheckPass> {
 public:
  llvm::PreservedAnalyses run(llvm::Module& module, llvm::ModuleAnalysisManager& analyses);
  static bool isRequired() { return true; }
};

}  // namespace cellrt::spu_timing
