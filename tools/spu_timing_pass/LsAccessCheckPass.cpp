#include "LsAccessCheckPass.h"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "RuntimeCalls.h"
#include "llvm/Analysis/CaptureTracking.h"
#include "llvm/Analysis/ValueTracking.h"
#include "llvm/IR/Constants.h"
#include "llvm/IR/DebugInfoMetadata.h"
#include "llvm/IR/DerivedTypes.h"
#include "llvm/IR/GlobalAlias.h"
#include "llvm/IR/GlobalVariable.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/IntrinsicInst.h"
#include "llvm/IR/MDBuilder.h"
#include "llvm/IR/Module.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Transforms/Utils/BasicBlockUtils.h"

namespace cellrt::spu_timing {

using namespace llvm;

namespace {

cl::opt<bool> EnableLsAccessCheck("cellrt-ls-access-check", cl::init(false), cl::Hidden,
                                  cl::desc("Instrument loads and stores for the cellrt DMA race checker"));

// The symbols of spe_runtime/backend/dma_race_abi.h.
constexpr const char* kWatchName = "cellrt_race_watch";
constexpr const char* kHookName = "cellrt_race_hook";
constexpr const char* kHookContextName = "cellrt_race_hook_context";
constexpr const char* kCallSiteName = "cellrt_race_call_site";
constexpr const char* kSitesName = "cellrt_race_sites";
constexpr const char* kSiteCountName = "cellrt_race_site_count";
// Not read by the runtime: how many inline tests the module has and how many of them cover
// several accesses (tests/races/race_check_test.cpp reads them; `nm -D` shows them too).
constexpr const char* kTestCountName = "cellrt_race_tests";
constexpr const char* kMergedTestCountName = "cellrt_race_merged_tests";

struct Site {
  uint32_t line = 0;
  std::string function;
  std::string file;
  bool operator<(const Site& o) const {
    return std::tie(file, line, function) < std::tie(o.file, o.line, o.function);
  }
};

// The runtime's inline API (spe_runtime/*.h, spe_runtime/sdk/*.h): a site in there is
// reported as the program line that used it.
bool inRuntimeHeaders(const DILocation& loc) {
  const std::string path = (loc.getDirectory() + "/" + loc.getFilename()).str();
  return path.find("spe_runtime/") != std::string::npos;
}

// Where `inst` is in the program's source: the innermost inlined frame outside the runtime's
// headers (so an inlined mfc_get reports its caller's line).
Site siteOf(const Instruction& inst, const std::string& module_file) {
  Site site;
  site.file = module_file;
  site.function = inst.getFunction()->getName().str();
  // A location of line 0 is what LLVM gives an instruction merged from several lines (two
  // calls folded into one): its caller's line is then the closest true position.
  const DILocation* chosen = nullptr;
  for (const DILocation* loc = inst.getDebugLoc().get(); loc != nullptr; loc = loc->getInlinedAt()) {
    chosen = loc;
    if (!inRuntimeHeaders(*loc) && loc->getLine() != 0) break;
  }
  if (chosen == nullptr) return site;
  site.line = chosen->getLine();
  site.file = chosen->getFilename().str();
  if (!chosen->getFilename().startswith("/") && !chosen->getDirectory().empty())
    site.file = (chosen->getDirectory() + "/" + chosen->getFilename()).str();
  if (const DISubprogram* sp = chosen->getScope()->getSubprogram()) site.function = sp->getName().str();
  return site;
}

// Replaces a declaration the module has (from dma_race_abi.h) with the pass's definition.
GlobalVariable* defineAbiGlobal(Module& module, StringRef name, Type* type, bool constant, Constant* init) {
  GlobalVariable* existing = module.getGlobalVariable(name, true);
  auto* gv = new GlobalVariable(module, type, constant, GlobalValue::ExternalLinkage, init,
                                existing ? name + ".cellrt" : name);
  if (existing) {
    existing->replaceAllUsesWith(gv);
    gv->takeName(existing);
    existing->eraseFromParent();
  }
  gv->setVisibility(GlobalValue::DefaultVisibility);
  gv->setDSOLocal(false);
  gv->setAlignment(Align(8));
  return gv;
}

// A module-local alias, so the inline test is a PC-relative load rather than one through the GOT.
Constant* localAlias(Module& module, GlobalVariable* gv) {
  return GlobalAlias::create(gv->getValueType(), 0, GlobalValue::PrivateLinkage, gv->getName() + ".local", gv,
                             &module);
}

bool reservedName(StringRef name) {
  return name.startswith("cellrt_") || name.startswith(".cellrt") || name.startswith("cellrt.");
}

// Whether an access through `pointer` could touch LS that a DMA names.
bool mayTouchDmaLs(const Value* pointer, const RuntimeCalls& runtime, const Instruction& access) {
  if (runtime.isPlumbing(&access)) return false;
  const Value* object = getUnderlyingObject(pointer, 0);
  if (const auto* global = dyn_cast<GlobalValue>(object)) {
    if (reservedName(global->getName())) return false;
    if (const auto* var = dyn_cast<GlobalVariable>(global)) {
      if (var->isConstant()) return false;  // read-only pages: no get can write them
      if (reservedName(var->getName())) return false;
    }
    if (const auto* alias = dyn_cast<GlobalAlias>(global)) {
      if (reservedName(alias->getAliasee()->getName())) return false;
    }
  }
  if (const auto* alloca = dyn_cast<AllocaInst>(object)) {
    // A stack object whose address never leaves the function cannot be a DMA's LS range.
    if (!PointerMayBeCaptured(alloca, /*ReturnCaptures=*/true, /*StoreCaptures=*/true)) return false;
  }
  return true;
}

struct Access {
  Instruction* before;
  Value* pointer;
  Value* size;  // i64, or nullptr for a constant size below
  uint64_t constant_size;
  bool write;
  uint32_t site;
};

// One inline test: of the bytes [base + offset, base + offset + span) before `members[0]`'s
// access. A single access is a group of one. Several accesses of one basic block off the same
// base pointer at constant offsets, with no call between them, share one test of the union of
// their ranges: a race is an access overlapping a DMA in flight, and what is in flight changes
// only in a runtime call, so the test at the first access sees the state every member sees.
// On a hit each member is still reported to the hook with its own range, kind and site.
struct CheckGroup {
  Value* base = nullptr;  // nullptr: one access, tested as it is (maybe of variable size)
  int64_t offset = 0;     // of the union's first byte from base
  uint64_t span = 0;
  std::vector<std::pair<Access, int64_t>> members;  // (access, its offset from base)
};

// Members of a merged test: at most this many bytes apart, so a member's place in the union
// (8 bits) and its size (64 bytes at most) fit the report's table entry.
constexpr uint64_t kMaxMergedSpan = 128;
constexpr uint64_t kMaxMergedAccessBytes = 64;
constexpr uint32_t kMaxMergedSite = 0xFFFF;
// A single access's report packs its site (23 bits), its size less one (7 bits) and its kind
// (1 bit) into one 32-bit immediate; bit 31 set means "a merged test, members from entry N".
constexpr uint32_t kMaxPackedSite = (1u << 23) - 1;
constexpr uint64_t kMaxPackedBytes = 128;

// Whether any instruction between a group's accesses may change what is in flight: any call
// (a runtime call directly, or a function that makes one). Intrinsics that are no calls at
// all (debug records, lifetime markers, assumptions) do not.
bool endsGroups(const Instruction& inst) {
  const auto* call = dyn_cast<CallBase>(&inst);
  if (call == nullptr) return false;
  if (const auto* intrinsic = dyn_cast<IntrinsicInst>(call)) {
    switch (intrinsic->getIntrinsicID()) {
      case Intrinsic::dbg_declare:
      case Intrinsic::dbg_value:
      case Intrinsic::dbg_label:
      case Intrinsic::lifetime_start:
      case Intrinsic::lifetime_end:
      case Intrinsic::assume:
      case Intrinsic::experimental_noalias_scope_decl:
        return false;
      default:
        return true;
    }
  }
  return true;
}

// The reporters: what a test's rarely taken branch calls. One per module rather than the
// hook call inline at every test, and with the preserve_all calling convention (the callee
// saves every register it uses), so a test's cold branch is an address, an immediate and a
// call, with nothing spilled around it.
//
// report(address, packed): bit 31 clear, one access: its site (bits 0-22), size less one
// (23-29) and whether it writes (30). Bit 31 set, a merged test: bits 0-30 are the index of
// its first member in `members`, each member an entry of site (0-15), byte offset from
// `address` (16-23), size less one (24-29), write (30) and "last member" (31); each member is
// passed to the hook as the access it is.
void setReporterAttributes(Function* f) {
  f->setCallingConv(CallingConv::PreserveAll);
  f->addFnAttr(Attribute::NoInline);
  f->addFnAttr(Attribute::Cold);
  f->addFnAttr(Attribute::DisableSanitizerInstrumentation);
  // The hook may throw (a race that stops the run): the unwinder must get through.
  f->setUWTableKind(UWTableKind::Default);
}

FunctionType* hookType(LLVMContext& context) {
  Type* i32 = Type::getInt32Ty(context);
  Type* i64 = Type::getInt64Ty(context);
  PointerType* ptr = PointerType::getUnqual(context);
  return FunctionType::get(Type::getVoidTy(context), {ptr, i64, i32, i32, i32}, false);
}

Function* defineReporter(Module& module, Constant* hook_ref, Constant* hook_context_ref, GlobalVariable* members,
                         ArrayType* members_type) {
  LLVMContext& context = module.getContext();
  Type* i32 = Type::getInt32Ty(context);
  Type* i64 = Type::getInt64Ty(context);
  PointerType* ptr = PointerType::getUnqual(context);
  auto* f = Function::Create(FunctionType::get(Type::getVoidTy(context), {i64, i32}, false),
                             GlobalValue::PrivateLinkage, "cellrt.race.report", module);
  setReporterAttributes(f);
  Argument* address = f->getArg(0);
  Argument* packed = f->getArg(1);
  BasicBlock* entry = BasicBlock::Create(context, "entry", f);
  BasicBlock* one = BasicBlock::Create(context, "one", f);
  BasicBlock* group = BasicBlock::Create(context, "group", f);
  BasicBlock* member = BasicBlock::Create(context, "member", f);
  BasicBlock* done = BasicBlock::Create(context, "done", f);
  IRBuilder<> b(entry);
  Value* fn = b.CreateLoad(ptr, hook_ref);
  Value* fn_context = b.CreateLoad(ptr, hook_context_ref);
  b.CreateCondBr(b.CreateICmpSLT(packed, b.getInt32(0)), group, one);

  b.SetInsertPoint(one);
  b.CreateCall(hookType(context), fn,
               {fn_context, address, b.CreateAdd(b.CreateAnd(b.CreateLShr(packed, 23), 0x7F), b.getInt32(1)),
                b.CreateAnd(b.CreateLShr(packed, 30), 1), b.CreateAnd(packed, 0x7FFFFF)});
  b.CreateRetVoid();

  b.SetInsertPoint(group);
  Value* first = b.CreateZExt(b.CreateAnd(packed, 0x7FFFFFFF), i64);
  b.CreateBr(member);

  b.SetInsertPoint(member);
  PHINode* index = b.CreatePHI(i64, 2);
  index->addIncoming(first, group);
  Value* e = b.CreateLoad(i32, b.CreateInBoundsGEP(members_type, members, {b.getInt64(0), index}));
  Value* at = b.CreateAdd(address, b.CreateZExt(b.CreateAnd(b.CreateLShr(e, 16), 0xFF), i64));
  b.CreateCall(hookType(context), fn,
               {fn_context, at, b.CreateAdd(b.CreateAnd(b.CreateLShr(e, 24), 0x3F), b.getInt32(1)),
                b.CreateAnd(b.CreateLShr(e, 30), 1), b.CreateAnd(e, 0xFFFF)});
  index->addIncoming(b.CreateAdd(index, b.getInt64(1)), member);
  b.CreateCondBr(b.CreateICmpSLT(e, b.getInt32(0)), done, member);

  b.SetInsertPoint(done);
  b.CreateRetVoid();
  return f;
}

// report_sized(address, size, site | write << 31): an access of variable or large size
// (memcpy, memmove, memset).
Function* defineSizedReporter(Module& module, Constant* hook_ref, Constant* hook_context_ref) {
  LLVMContext& context = module.getContext();
  Type* i32 = Type::getInt32Ty(context);
  Type* i64 = Type::getInt64Ty(context);
  PointerType* ptr = PointerType::getUnqual(context);
  auto* f = Function::Create(FunctionType::get(Type::getVoidTy(context), {i64, i64, i32}, false),
                             GlobalValue::PrivateLinkage, "cellrt.race.report_sized", module);
  setReporterAttributes(f);
  IRBuilder<> b(BasicBlock::Create(context, "entry", f));
  Value* packed = f->getArg(2);
  b.CreateCall(hookType(context), b.CreateLoad(ptr, hook_ref),
               {b.CreateLoad(ptr, hook_context_ref), f->getArg(0), b.CreateTrunc(f->getArg(1), i32),
                b.CreateLShr(packed, 31), b.CreateAnd(packed, 0x7FFFFFFF)});
  b.CreateRetVoid();
  return f;
}

}  // namespace

PreservedAnalyses LsAccessCheckPass::run(Module& module, ModuleAnalysisManager&) {
  if (!EnableLsAccessCheck) return PreservedAnalyses::all();
  if (GlobalVariable* sites = module.getGlobalVariable(kSitesName, true)) {
    if (!sites->isDeclaration()) return PreservedAnalyses::all();  // instrumented already
  }
  LLVMContext& context = module.getContext();
  const DataLayout& layout = module.getDataLayout();
  Type* i32 = Type::getInt32Ty(context);
  Type* i64 = Type::getInt64Ty(context);
  PointerType* ptr = PointerType::getUnqual(context);
  const std::string module_file = module.getSourceFileName();

  std::map<Site, uint32_t> site_numbers;
  std::vector<Site> sites;
  sites.push_back(Site{0, "", "(before the first runtime call)"});
  auto siteNumber = [&](const Instruction& inst) {
    Site site = siteOf(inst, module_file);
    auto [it, inserted] = site_numbers.emplace(site, static_cast<uint32_t>(sites.size()));
    if (inserted) sites.push_back(site);
    return it->second;
  };

  // Gather first, instrument after: instrumenting splits blocks. Accesses are grouped per
  // basic block while they are gathered (CheckGroup): a call ends every open group.
  std::vector<CheckGroup> groups;
  std::vector<std::pair<Instruction*, uint32_t>> runtime_calls;
  for (Function& function : module) {
    if (function.isDeclaration()) continue;
    RuntimeCalls runtime;
    runtime.compute(function);
    for (BasicBlock& block : function) {
      std::vector<CheckGroup> open;  // this block's groups that may still take a member
      auto closeAll = [&] {
        for (CheckGroup& g : open) groups.push_back(std::move(g));
        open.clear();
      };
      auto single = [&](const Access& access) {
        CheckGroup g;
        g.members.push_back({access, 0});
        groups.push_back(std::move(g));
      };
      // A load or store of constant size: joins an open group off the same base, or opens one.
      auto add = [&](const Access& access) {
        int64_t offset = 0;
        Value* base = GetPointerBaseWithConstantOffset(access.pointer, offset, layout);
        if (access.constant_size > kMaxMergedAccessBytes || access.site > kMaxMergedSite) {
          single(access);
          return;
        }
        for (CheckGroup& g : open) {
          if (g.base != base) continue;
          const int64_t lo = std::min(g.offset, offset);
          const int64_t hi = std::max(g.offset + int64_t(g.span), offset + int64_t(access.constant_size));
          if (uint64_t(hi - lo) > kMaxMergedSpan) continue;
          g.offset = lo;
          g.span = uint64_t(hi - lo);
          g.members.push_back({access, offset});
          return;
        }
        CheckGroup g;
        g.base = base;
        g.offset = offset;
        g.span = access.constant_size;
        g.members.push_back({access, offset});
        open.push_back(std::move(g));
      };
      for (Instruction& inst : block) {
        if (runtime.isRuntimeCall(&inst)) {
          closeAll();
          runtime_calls.push_back({&inst, siteNumber(inst)});
        } else if (auto* load = dyn_cast<LoadInst>(&inst)) {
          if (!mayTouchDmaLs(load->getPointerOperand(), runtime, inst)) continue;
          const uint64_t size = layout.getTypeStoreSize(load->getType()).getFixedValue();
          add({load, load->getPointerOperand(), nullptr, size, false, siteNumber(inst)});
        } else if (auto* store = dyn_cast<StoreInst>(&inst)) {
          if (!mayTouchDmaLs(store->getPointerOperand(), runtime, inst)) continue;
          const uint64_t size = layout.getTypeStoreSize(store->getValueOperand()->getType()).getFixedValue();
          add({store, store->getPointerOperand(), nullptr, size, true, siteNumber(inst)});
        } else if (auto* mem = dyn_cast<MemIntrinsic>(&inst)) {
          closeAll();
          const uint32_t site = siteNumber(inst);
          if (mayTouchDmaLs(mem->getDest(), runtime, inst)) single({mem, mem->getDest(), mem->getLength(), 0, true, site});
          if (auto* transfer = dyn_cast<MemTransferInst>(mem)) {
            if (mayTouchDmaLs(transfer->getSource(), runtime, inst))
              single({mem, transfer->getSource(), mem->getLength(), 0, false, site});
          }
        } else if (endsGroups(inst)) {
          closeAll();
        }
      }
      closeAll();
    }
  }

  auto* watch_type = ArrayType::get(i64, 2);
  GlobalVariable* watch = defineAbiGlobal(module, kWatchName, watch_type, false, ConstantAggregateZero::get(watch_type));
  GlobalVariable* hook = defineAbiGlobal(module, kHookName, ptr, false, ConstantPointerNull::get(ptr));
  GlobalVariable* hook_context =
      defineAbiGlobal(module, kHookContextName, ptr, false, ConstantPointerNull::get(ptr));
  GlobalVariable* call_site = defineAbiGlobal(module, kCallSiteName, i32, false, ConstantInt::get(i32, 0));
  Constant* watch_ref = localAlias(module, watch);
  Constant* hook_ref = localAlias(module, hook);
  Constant* hook_context_ref = localAlias(module, hook_context);
  Constant* call_site_ref = localAlias(module, call_site);
  MDNode* rarely = MDBuilder(context).createBranchWeights(1, 1000);

  // The merged tests' members, one 32-bit entry each (see `report` below).
  std::vector<uint32_t> member_entries;
  for (const CheckGroup& g : groups) {
    if (g.members.size() < 2) continue;
    for (size_t k = 0; k < g.members.size(); ++k) {
      const auto& [access, offset] = g.members[k];
      const uint32_t delta = static_cast<uint32_t>(offset - g.offset);
      member_entries.push_back((k + 1 == g.members.size() ? 1u << 31 : 0u) | (access.write ? 1u << 30 : 0u) |
                               static_cast<uint32_t>(access.constant_size - 1) << 24 | delta << 16 | access.site);
    }
  }
  auto* members_type = ArrayType::get(i32, member_entries.size());
  auto* members = new GlobalVariable(module, members_type, true, GlobalValue::PrivateLinkage,
                                     ConstantDataArray::get(context, member_entries), ".cellrt.race.members");
  Function* report = defineReporter(module, hook_ref, hook_context_ref, members, members_type);
  Function* report_sized = defineSizedReporter(module, hook_ref, hook_context_ref);

  IRBuilder<> builder(context);
  for (auto& [call, site] : runtime_calls) {
    builder.SetInsertPoint(call);
    builder.CreateStore(ConstantInt::get(i32, site), call_site_ref);
  }
  uint32_t next_member = 0;
  for (CheckGroup& g : groups) {
    const Access& first = g.members.front().first;
    builder.SetInsertPoint(first.before);
    builder.SetCurrentDebugLocation(first.before->getDebugLoc());
    const bool merged = g.members.size() > 1;
    Value* address = merged ? builder.CreateAdd(builder.CreatePtrToInt(g.base, i64), builder.getInt64(uint64_t(g.offset)),
                                                "cellrt.race.addr")
                            : builder.CreatePtrToInt(first.pointer, i64, "cellrt.race.addr");
    Value* size = merged       ? builder.getInt64(g.span)
                  : first.size ? builder.CreateZExtOrTrunc(first.size, i64)
                               : builder.getInt64(first.constant_size);
    Value* end = builder.CreateAdd(address, size);
    Value* lo = builder.CreateLoad(i64, builder.CreateConstInBoundsGEP2_64(watch_type, watch_ref, 0, 0), "cellrt.race.lo");
    Value* hi = builder.CreateLoad(i64, builder.CreateConstInBoundsGEP2_64(watch_type, watch_ref, 0, 1), "cellrt.race.hi");
    Value* hit = builder.CreateAnd(builder.CreateICmpULT(address, hi), builder.CreateICmpUGT(end, lo));
    Instruction* then = SplitBlockAndInsertIfThen(hit, first.before, false, rarely);
    builder.SetInsertPoint(then);
    CallInst* call = nullptr;
    if (merged) {
      call = builder.CreateCall(report, {address, builder.getInt32((1u << 31) | next_member)});
      next_member += static_cast<uint32_t>(g.members.size());
    } else if (first.size == nullptr && first.constant_size <= kMaxPackedBytes && first.site <= kMaxPackedSite) {
      const uint32_t packed = (first.write ? 1u << 30 : 0u) | static_cast<uint32_t>(first.constant_size - 1) << 23 | first.site;
      call = builder.CreateCall(report, {address, builder.getInt32(packed)});
    } else {
      call = builder.CreateCall(report_sized, {address, size, builder.getInt32((first.write ? 1u << 31 : 0u) | first.site)});
    }
    call->setCallingConv(CallingConv::PreserveAll);
  }

  // The site table.
  auto* site_type = StructType::get(context, {i32, i32, ptr, ptr});
  std::map<std::string, Constant*> strings;
  auto stringConstant = [&](const std::string& text) -> Constant* {
    auto found = strings.find(text);
    if (found != strings.end()) return found->second;
    Constant* data = ConstantDataArray::getString(context, text);
    auto* gv = new GlobalVariable(module, data->getType(), true, GlobalValue::PrivateLinkage, data, ".cellrt.race.str");
    gv->setUnnamedAddr(GlobalValue::UnnamedAddr::Global);
    gv->setAlignment(Align(1));
    strings.emplace(text, gv);
    return gv;
  };
  std::vector<Constant*> entries;
  for (const Site& site : sites) {
    entries.push_back(ConstantStruct::get(site_type, {ConstantInt::get(i32, site.line), ConstantInt::get(i32, 0),
                                                      stringConstant(site.function), stringConstant(site.file)}));
  }
  auto* table_type = ArrayType::get(site_type, entries.size());
  defineAbiGlobal(module, kSitesName, table_type, true, ConstantArray::get(table_type, entries));
  defineAbiGlobal(module, kSiteCountName, i32, true, ConstantInt::get(i32, static_cast<uint32_t>(entries.size())));
  const auto merged_tests = std::count_if(groups.begin(), groups.end(), [](const CheckGroup& g) { return g.members.size() > 1; });
  defineAbiGlobal(module, kTestCountName, i32, true, ConstantInt::get(i32, static_cast<uint32_t>(groups.size())));
  defineAbiGlobal(module, kMergedTestCountName, i32, true, ConstantInt::get(i32, static_cast<uint32_t>(merged_tests)));
  return PreservedAnalyses::none();
}

}  // namespace cellrt::spu_timing
