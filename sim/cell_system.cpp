#include "sim/cell_system.h"

#include <thread>

#include <tlm_utils/tlm_quantumkeeper.h>

#include "spe_runtime/backend/dma_rules.h"

namespace cellrt::sim {

namespace {

// SC_THREAD stacks. The SPU thread runs the program (its LS stack is a part of this one) and
// the PPE thread runs arbitrary host code, so both get generous stacks; sanitizers need more.
#if defined(__SANITIZE_ADDRESS__)
constexpr size_t kStackScale = 4;
#else
constexpr size_t kStackScale = 1;
#endif
constexpr size_t kSpuStackBytes = kStackScale * (4u << 20);
constexpr size_t kPpeStackBytes = kStackScale * (16u << 20);

}  // namespace

CellSystem::CellSystem(const CellConfig& config)
    : config_(config), clocks_(config_), storage_(config_.memory_bytes) {
  if (config_.spe_count < 1 || config_.spe_count > 8)
    throw Error("config spe_count must be 1-8, not " + std::to_string(config_.spe_count));
  if (config_.mfc_packet_bytes > 128 || config_.mfc_packet_bytes == 0 ||
      (config_.mfc_packet_bytes & (config_.mfc_packet_bytes - 1)) != 0)
    throw Error("config mfc_packet_bytes must be a power of two up to 128");
  trace_.core_cycle_fs = clocks_.core_cycle();
  tlm_utils::tlm_quantumkeeper::set_global_quantum(Clocks::time(Clocks::from_ns(config_.quantum_ns)));

  mic_ = std::make_unique<Mic>("mic", config_, storage_, reservations_);
  eib_ = std::make_unique<Eib>("eib", config_, clocks_, control_);
  eib_->memory.bind(mic_->socket);
  eib_->set_address_map(AddressMap::cell(storage_.capacity(), config_.spe_count));
  storage_.map_spe_areas(config_.spe_count);  // the DMA checker accepts SPE-area EAs
  // Bookings reach the profiler's busy timelines only while the trace records (sim/trace.h).
  mic_->record_bookings(trace_);
  eib_->record_bookings(trace_);
  std::vector<Spe*> spe_ptrs;
  for (int i = 0; i < config_.spe_count; ++i) {
    const std::string name = "spe" + std::to_string(i);
    spes_.push_back(std::make_unique<Spe>(name.c_str(), i, config_, clocks_, control_, storage_, *mic_, trace_,
                                          SpeThreadStacks{kSpuStackBytes}));
    eib_->connect_unit(spes_.back()->mfc().bus, spe_unit(i));
    eib_->local_stores.bind(spes_.back()->areas().ls_socket);
    eib_->problem_states.bind(spes_.back()->areas().ps_socket);
    eib_->privilege2_states.bind(spes_.back()->areas().p2_socket);
    spe_ptrs.push_back(spes_.back().get());
  }
  ppe_ = std::make_unique<Ppe>("ppe", config_, clocks_, control_, spe_ptrs, kPpeStackBytes);
  eib_->connect_unit(ppe_->bus, kUnitPpe);
}

CellSystem::~CellSystem() = default;

// Runs the scheduler until nothing is left to do; returns an error message or "".
std::string CellSystem::schedule() {
  try {
    sc_core::sc_start();
  } catch (const sc_core::sc_report& r) {
    return std::string("SystemC error: ") + r.what();
  } catch (const std::exception& e) {
    return std::string("error in the simulation kernel: ") + e.what();
  }
  return "";
}

// The whole life of the scheduler for one run: until nothing is left to do; then, if the run
// has not ended, it deadlocked: record that (which asks every thread to unwind) and let the
// threads unwind. Returns a kernel error message or "".
std::string CellSystem::drive() {
  std::string error = schedule();
  if (error.empty() && !control_.stopping()) {
    control_.fail(deadlock_report(), FaultKind::kOther);
    error = schedule();
  }
  return error;
}

void CellSystem::start_scheduler() {
  std::string error;
#if defined(__SANITIZE_ADDRESS__)
  // libsystemc annotates its coroutine switches for AddressSanitizer, but after a simulation
  // has run on a thread, that thread's stack bounds as ASan knows them are off: the next
  // exception thrown on it crashes inside ASan, and so does one thrown in a coroutine resumed
  // from another thread. So under ASan the scheduler runs, for the whole run, on one thread of
  // its own, which throws nothing outside the coroutines, and the caller's thread stays clean
  // for the exceptions run() throws.
  std::thread scheduler([&] { error = drive(); });
  scheduler.join();
#else
  error = drive();
#endif
  if (!error.empty()) throw Error(error);
}

void CellSystem::run(std::function<void()> ppe_main) {
  if (ran_) throw Error("a Machine runs once; create a new one for another run");
  ran_ = true;
  running_ = true;
  // The TLM global quantum is process-wide: another model may have set its own since.
  tlm_utils::tlm_quantumkeeper::set_global_quantum(Clocks::time(Clocks::from_ns(config_.quantum_ns)));
  ppe_->set_main(std::move(ppe_main));
  start_scheduler();
  running_ = false;
  end_time_ = ppe_->end_time() != 0 ? ppe_->end_time() : Clocks::now();
  mic_->settle_all();
  BusUsage& u = trace_.bus;
  u.eib_packets = eib_->packets();
  u.eib_bytes = eib_->bytes();
  u.command_bus_busy_fs = eib_->command_bus().busy_time();
  u.mic_busy_fs = mic_->channels().busy_time();
  u.mic_bytes_read = mic_->bytes_read();
  u.mic_bytes_written = mic_->bytes_written();
  for (int unit = 0; unit < kUnitCount; ++unit) {
    u.port_in_busy_fs[unit] = eib_->in_port(unit).busy_time();
    u.port_out_busy_fs[unit] = eib_->out_port(unit).busy_time();
  }
  u.reservations_lost = reservations_.reservations_lost();
  trace_.end_fs = end_time_;
  if (control_.ppe_exception()) std::rethrow_exception(control_.ppe_exception());
  if (control_.fault_kind() == FaultKind::kDma) throw DmaError(control_.fault_message());
  if (control_.fault_kind() != FaultKind::kNone) throw Error(control_.fault_message());
}

std::string CellSystem::deadlock_report() const {
  std::string r = "deadlock: nothing can make progress at cycle " + std::to_string(clocks_.to_cycles(Clocks::now())) +
                  " and the run has not ended. PPE: " + ppe_->describe_state();
  for (const auto& s : spes_) r += "; SPE " + std::to_string(s->index()) + ": " + s->describe_state();
  return r;
}

}  // namespace cellrt::sim
