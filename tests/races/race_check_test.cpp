// The misuse suite, one case per DMA race kind (tests/races/race_kinds_spu.cpp): with the
// checker on, the exact report (SPE, kind, both parties' command or access, tag, LS range, EA
// range, source lines); with it off, what the program silently gets on the simulator instead.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host/machine.h"
#include "host/spe_program_instance.h"
#include "spe_runtime/backend/error.h"
#include "tests/races/race_test_support.h"

namespace cellrt::test {
namespace {

constexpr const char* kSource = "tests/races/race_kinds_spu.cpp";
constexpr uint32_t kIn = 0, kOut = 512;  // as in race_kinds_spu.cpp

struct CaseRun {
  std::vector<DmaRace> races;
  host::ea_t block = 0;     // the 1 KiB block the program DMAs to and from
  uint32_t lsa = 0;         // LS address of the program's buffer `a`
  uint32_t seen = 0;        // the word it reported
  uint32_t out_word0 = 0;   // memory at block + kOut after the run
  uint64_t total_cycles = 0;
};

CaseRun run_case(uint64_t which, RaceCheck check, host::Backend backend = host::Backend::kSim) {
  host::MachineOptions o;
  o.backend = backend;
  o.config.spe_count = 1;
  o.config.memory_bytes = 64ull << 20;
  o.race_check = check;
  auto m = host::Machine::create(o);
  CaseRun r;
  r.block = m->memory().allocate(1024, 128);
  std::vector<uint32_t> words(256, 0);
  for (uint32_t i = 0; i < 128; ++i) words[i] = 0x1000u + i;  // the get side
  m->memory().copy_in(r.block, words.data(), 1024);
  m->run([&] {
    auto& spe = m->spe(0);
    spe.load(host::SpeProgram::find("race_kinds_spu"));
    spe.start(r.block, which);
    r.lsa = spe.out_mbox_read_blocking();
    r.seen = spe.out_mbox_read_blocking();
    EXPECT_EQ(spe.join(), 0);
  });
  r.out_word0 = m->memory().load<uint32_t>(r.block + kOut);
  const host::RunStats s = m->stats();
  r.races = s.spes.at(0).dma_races;
  r.total_cycles = s.total_cycles;
  return r;
}

uint32_t line(const char* marker) { return marker_line(kSource, marker); }

void expect_site(const RaceSite& site, const char* marker, const char* function = "race_main") {
  EXPECT_EQ(site.line, line(marker)) << marker;
  EXPECT_TRUE(ends_with(site.file, kSource)) << site.file;
  EXPECT_EQ(site.function, function);
}

TEST(DmaRaces, ReadOfAGetBufferBeforeTheTagWaitIsReportedExactly) {
  const CaseRun r = run_case(1, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kReadBeforeWait);
  EXPECT_EQ(race.spe, 0);
  EXPECT_EQ(race.count, 1u);
  EXPECT_TRUE(race.dma.is_dma);
  EXPECT_EQ(race.dma.what, "mfc_get");
  EXPECT_EQ(race.dma.tag, 3u);
  EXPECT_EQ(race.dma.ls_begin, r.lsa);
  EXPECT_EQ(race.dma.ls_end, r.lsa + 128);
  EXPECT_EQ(race.dma.ea_begin, r.block + kIn);
  EXPECT_EQ(race.dma.ea_end, r.block + kIn + 128);
  expect_site(race.dma.site, "get-read");
  EXPECT_FALSE(race.other.is_dma);
  EXPECT_EQ(race.other.what, "load");
  EXPECT_EQ(race.other.ls_begin, r.lsa);
  EXPECT_EQ(race.other.ls_end, r.lsa + 4);
  expect_site(race.other.site, "read");
  // The whole message, once, so its wording is pinned too.
  char lsa[16], lsa_end[16], lsa_word[16], ea[24], ea_end[24];
  std::snprintf(lsa, sizeof lsa, "0x%x", r.lsa);
  std::snprintf(lsa_end, sizeof lsa_end, "0x%x", r.lsa + 128);
  std::snprintf(lsa_word, sizeof lsa_word, "0x%x", r.lsa + 4);
  std::snprintf(ea, sizeof ea, "0x%llx", static_cast<unsigned long long>(r.block));
  std::snprintf(ea_end, sizeof ea_end, "0x%llx", static_cast<unsigned long long>(r.block + 128));
  RecordProperty("report", race.message());  // docs/debugging.md quotes it
  const std::string file = race.dma.site.file;
  EXPECT_EQ(race.message(),
            "DMA race on SPE 0: read before the tag wait: load of LS [" + std::string(lsa) + ", " + lsa_word +
                ") at " + file + ":" + std::to_string(line("read")) + " (race_main) reads the destination of mfc_get tag 3 (LS [" +
                lsa + ", " + lsa_end + "), EA [" + ea + ", " + ea_end + ")) issued at " + file + ":" +
                std::to_string(line("get-read")) + " (race_main) before a tag-status read reported tag 3 complete");
}

TEST(DmaRaces, WithoutTheCheckerTheEarlyReadSilentlyGetsTheOldBytes) {
  const CaseRun r = run_case(1, RaceCheck::kOff);
  EXPECT_TRUE(r.races.empty());
  EXPECT_EQ(r.seen, 0u);  // memory holds 0x1000: the get had not landed
}

TEST(DmaRaces, AStoreIntoAGetInFlightIsReported) {
  const CaseRun r = run_case(2, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kWriteDuringGet);
  EXPECT_EQ(race.dma.what, "mfc_get");
  EXPECT_EQ(race.dma.tag, 4u);
  EXPECT_EQ(race.dma.ls_begin, r.lsa);
  EXPECT_EQ(race.dma.ls_end, r.lsa + 128);
  expect_site(race.dma.site, "get-write");
  EXPECT_EQ(race.other.what, "store");
  EXPECT_EQ(race.other.ls_begin, r.lsa + 4);
  EXPECT_EQ(race.other.ls_end, r.lsa + 8);
  expect_site(race.other.site, "write");
}

TEST(DmaRaces, WithoutTheCheckerTheStoreIntoTheGetIsSilentlyLost) {
  const CaseRun r = run_case(2, RaceCheck::kOff);
  EXPECT_EQ(r.seen, 0x1001u);  // the program stored 7; the get landed on top of it
}

TEST(DmaRaces, ChangingAPutsSourceBeforeItsTagWaitIsReported) {
  const CaseRun r = run_case(3, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kPutSourceChanged);
  EXPECT_EQ(race.dma.what, "mfc_put");
  EXPECT_EQ(race.dma.tag, 5u);
  EXPECT_EQ(race.dma.ls_begin, r.lsa);
  EXPECT_EQ(race.dma.ls_end, r.lsa + 128);
  EXPECT_EQ(race.dma.ea_begin, r.block + kOut);
  EXPECT_EQ(race.dma.ea_end, r.block + kOut + 128);
  expect_site(race.dma.site, "put-source");
  EXPECT_EQ(race.other.what, "store");
  EXPECT_EQ(race.other.ls_begin, r.lsa);
  EXPECT_EQ(race.other.ls_end, r.lsa + 4);
  expect_site(race.other.site, "change-source");
}

TEST(DmaRaces, WithoutTheCheckerThePutSilentlySendsTheChangedBytes) {
  // The simulated MFC reads the put's source when its packet goes out, after the SPU's next
  // store: memory gets 2, the value the program meant to send was 1.
  const CaseRun r = run_case(3, RaceCheck::kOff);
  EXPECT_EQ(r.out_word0, 2u);
}

TEST(DmaRaces, TwoGetsIntoOverlappingLsAreReportedWithTheOverlap) {
  const CaseRun r = run_case(4, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kLsOverlap);
  EXPECT_EQ(race.dma.what, "mfc_get");
  EXPECT_EQ(race.dma.tag, 6u);
  EXPECT_EQ(race.dma.ls_begin, r.lsa);
  expect_site(race.dma.site, "get-first");
  EXPECT_TRUE(race.other.is_dma);
  EXPECT_EQ(race.other.what, "mfc_get");
  EXPECT_EQ(race.other.tag, 7u);
  EXPECT_EQ(race.other.ls_begin, r.lsa + 64);
  EXPECT_EQ(race.other.ls_end, r.lsa + 192);
  EXPECT_EQ(race.other.ea_begin, r.block + kIn + 256);
  expect_site(race.other.site, "get-second");
  EXPECT_NE(race.message().find("in LS [0x" + [&] {
    char b[16];
    std::snprintf(b, sizeof b, "%x", r.lsa + 64);
    return std::string(b);
  }()), std::string::npos) << race.message();
}

TEST(DmaRaces, WithoutTheCheckerTheOverlapHoldsWhicheverGetLandedLast) {
  const CaseRun r = run_case(4, RaceCheck::kOff);
  EXPECT_EQ(r.seen, 0x1040u);  // word 16 of the buffer: the second get's first word
}

TEST(DmaRaces, AnInPlaceGetIntoAPutsSourceWithoutAFenceIsReported) {
  const CaseRun r = run_case(5, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kLsOverlap);
  EXPECT_EQ(race.dma.what, "mfc_put");
  EXPECT_EQ(race.dma.tag, 8u);
  expect_site(race.dma.site, "put-inplace");
  EXPECT_EQ(race.other.what, "mfc_get");
  EXPECT_EQ(race.other.tag, 8u);
  expect_site(race.other.site, "get-inplace");
}

TEST(DmaRaces, OverlappingPutsToOneEaWithoutOrderingAreReported) {
  const CaseRun r = run_case(6, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kMemoryOverlap);
  EXPECT_EQ(race.dma.what, "mfc_put");
  EXPECT_EQ(race.dma.tag, 10u);
  EXPECT_EQ(race.dma.ea_begin, r.block + kOut);
  expect_site(race.dma.site, "put-first");
  EXPECT_EQ(race.other.what, "mfc_put");
  EXPECT_EQ(race.other.tag, 11u);
  EXPECT_EQ(race.other.ea_begin, r.block + kOut);
  EXPECT_EQ(race.other.ea_end, r.block + kOut + 128);
  expect_site(race.other.site, "put-second");
}

TEST(DmaRaces, AGetOfAnEaWhosePutIsInFlightIsReported) {
  const CaseRun r = run_case(7, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kMemoryOverlap);
  EXPECT_EQ(race.dma.what, "mfc_put");
  EXPECT_EQ(race.dma.tag, 12u);
  expect_site(race.dma.site, "put-then-get");
  EXPECT_EQ(race.other.what, "mfc_get");
  expect_site(race.other.site, "get-after-put");
}

TEST(DmaRaces, WithoutTheCheckerTheGetOvertakesThePutAndReadsOldMemory) {
  const CaseRun r = run_case(7, RaceCheck::kOff);
  EXPECT_EQ(r.seen, 0u);  // not the 0xC0 the put carried
}

TEST(DmaRaces, RewritingADmaListInFlightIsReported) {
  const CaseRun r = run_case(8, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kPutSourceChanged);
  EXPECT_EQ(race.dma.what, "mfc_getl");
  EXPECT_EQ(race.dma.tag, 13u);
  EXPECT_EQ(race.dma.ls_end - race.dma.ls_begin, 16u);  // the two 8-byte elements
  EXPECT_EQ(race.dma.ea_begin, race.dma.ea_end);        // the list itself has no EA
  expect_site(race.dma.site, "getl");
  EXPECT_EQ(race.other.what, "store");
  EXPECT_EQ(race.other.ls_begin, race.dma.ls_begin + 12);  // element 1's EA word
  expect_site(race.other.site, "change-list");
  EXPECT_NE(race.message().find("changes the DMA list of mfc_getl tag 13"), std::string::npos) << race.message();
}

// The LS access check pass tests the stores to words 15 and 16 of `a` (one basic block, one
// base, no call between) with one inline test of their union: the report is still the racing
// store's own, the second one's, with its bytes and its line, once.
TEST(DmaRaces, AMergedTestReportsTheSecondAccessWithItsOwnBytes) {
  const CaseRun r = run_case(9, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kPutSourceChanged);
  EXPECT_EQ(race.count, 1u);
  EXPECT_EQ(race.dma.what, "mfc_put");
  EXPECT_EQ(race.dma.tag, 14u);
  EXPECT_EQ(race.dma.ls_begin, r.lsa + 64);
  EXPECT_EQ(race.dma.ls_end, r.lsa + 128);
  expect_site(race.dma.site, "put-merged");
  EXPECT_EQ(race.other.what, "store");
  EXPECT_EQ(race.other.ls_begin, r.lsa + 64);
  EXPECT_EQ(race.other.ls_end, r.lsa + 68);
  expect_site(race.other.site, "merged-second");
}

// A call between two such stores keeps their tests apart: a put it issues is in flight for the
// second store (a test merged into the first one's, before the call, would miss the race)...
TEST(DmaRaces, APutIssuedByACallBetweenTwoStoresIsSeenByTheSecond) {
  const CaseRun r = run_case(10, RaceCheck::kReport);
  ASSERT_EQ(r.races.size(), 1u);
  const DmaRace& race = r.races[0];
  EXPECT_EQ(race.kind, DmaRaceKind::kPutSourceChanged);
  EXPECT_EQ(race.dma.tag, 15u);
  expect_site(race.dma.site, "put-by-call", "put_upper_half");
  EXPECT_EQ(race.other.ls_begin, r.lsa + 64);
  EXPECT_EQ(race.other.ls_end, r.lsa + 68);
  expect_site(race.other.site, "after-call");
}

// ... and a put it waits for is no longer in flight for the second store (a merged test before
// the call would report a race that is not there).
TEST(DmaRaces, APutRetiredByACallBetweenTwoStoresIsNoRaceForTheSecond) {
  const CaseRun r = run_case(24, RaceCheck::kReport);
  EXPECT_TRUE(r.races.empty()) << (r.races.empty() ? "" : r.races[0].message());
}

// The pass did merge tests in this program (the cases above exercise the merged path, not a
// test per access).
TEST(DmaRaces, TheCheckedBuildMergesTestsOfAccessesOffOneBase) {
  const std::string path = host::checked_module_path(host::SpeProgram::find("race_kinds_spu").path);
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(module, nullptr) << dlerror();
  const auto* merged = static_cast<const uint32_t*>(dlsym(module, "cellrt_race_merged_tests"));
  const auto* tests = static_cast<const uint32_t*>(dlsym(module, "cellrt_race_tests"));
  ASSERT_NE(merged, nullptr);
  ASSERT_NE(tests, nullptr);
  EXPECT_GT(*merged, 0u);
  EXPECT_LT(*merged, *tests);
  dlclose(module);
}

TEST(DmaRaces, OrderedVariantsAreNotRaces) {
  struct Expect {
    uint64_t which;
    uint32_t seen;
  };
  // read after the wait; a fenced get after the put; mfc_barrier between; a tag wait between.
  for (const Expect e : {Expect{20, 0x1000u}, Expect{21, 0xC0u}, Expect{22, 0xC0u}, Expect{23, 0xC0u}}) {
    const CaseRun r = run_case(e.which, RaceCheck::kReport);
    EXPECT_TRUE(r.races.empty()) << "case " << e.which << ": " << (r.races.empty() ? "" : r.races[0].message());
    EXPECT_EQ(r.seen, e.seen) << "case " << e.which;
  }
}

TEST(DmaRaces, RacesEqualsErrorStopsTheRunAtTheFirstRaceWithItsReport) {
  std::string message;
  try {
    run_case(1, RaceCheck::kError);
  } catch (const Error& e) {
    message = e.what();
  }
  const CaseRun reported = run_case(1, RaceCheck::kReport);
  ASSERT_EQ(reported.races.size(), 1u);
  EXPECT_EQ(message, reported.races[0].message());
}

TEST(DmaRaces, TheCheckedBuildTakesTheTimedBuildsSimulatedTime) {
  // The checks run after the timing pass: they cost host time, never SPU cycles.
  EXPECT_EQ(run_case(20, RaceCheck::kReport).total_cycles, run_case(20, RaceCheck::kOff).total_cycles);
  EXPECT_EQ(run_case(1, RaceCheck::kReport).total_cycles, run_case(1, RaceCheck::kOff).total_cycles);
}

TEST(DmaRaces, TheThreadsBackendGivesTheSimulatorsReports) {
  // The checker goes by issues and tag waits, not by when a backend moves the data: on threads,
  // where every DMA is complete when issued and none of these races changes a result, the
  // reports are the same, word for word.
  for (uint64_t which : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u, 20u, 21u, 22u, 23u, 24u}) {
    const CaseRun sim = run_case(which, RaceCheck::kReport);
    const CaseRun threads = run_case(which, RaceCheck::kReport, host::Backend::kThreads);
    ASSERT_EQ(threads.races.size(), sim.races.size()) << "case " << which;
    for (size_t i = 0; i < sim.races.size(); ++i)
      EXPECT_EQ(threads.races[i].message(), sim.races[i].message()) << "case " << which;
  }
  // And the early read that returns old bytes on the sim returns the new ones there: luck.
  EXPECT_EQ(run_case(1, RaceCheck::kOff, host::Backend::kThreads).seen, 0x1000u);
}

}  // namespace
}  // namespace cellrt::test
