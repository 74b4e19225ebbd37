#include "sim/eib.h"

#include <algorithm>

#include "sim/bus_request.h"

namespace cellrt::sim {

Eib::Eib(sc_core::sc_module_name name, const CellConfig& config, const Clocks& clocks, RunControl& control)
    : sc_core::sc_module(name),
      units("units"),
      memory("memory"),
      local_stores("local_stores"),
      problem_states("problem_states"),
      privilege2_states("privilege2_states"),
      command_hold_(clocks.bus_cycles(config.eib_command_cycles)),
      snoop_time_(clocks.bus_cycles(config.eib_snoop_cycles)),
      // Bookings that ended are dropped every 1600 bus cycles (1 us): the sets are searched by
      // bisection, so a few hundred stale entries cost little, and dropping them touches
      // every port and ring.
      forget_interval_(clocks.bus_cycles(1600)),
      data_(config, clocks),
      control_(control) {
  units.register_b_transport(this, &Eib::b_transport);
  units.register_transport_dbg(this, &Eib::transport_dbg);
}

void Eib::record_bookings(Trace& trace) {
  command_bus_.record_into(&trace, kBusCommand);
  data_.record_into(trace);
}

Femtos Eib::command_phase(Femtos at) {
  const Femtos slot = command_bus_.book(at, command_hold_);
  return slot + command_hold_ + snoop_time_;
}

void Eib::connect_unit(tlm::tlm_initiator_socket<>& socket, int unit) {
  socket.bind(units);
  unit_of_socket_.push_back(unit);
}

int Eib::initiator_of(int id) {
  if (id < 0 || static_cast<size_t>(id) >= unit_of_socket_.size()) {
    // The run fails (its error is this text) and the initiator gets an error response; no
    // SC_REPORT_ERROR: its exception would be rethrown by SystemC on the scheduler's stack.
    control_.fail("a transaction arrived on EIB socket " + std::to_string(id) +
                      ", which no unit is connected to: its initiator is unknown",
                  FaultKind::kOther);
    return -1;
  }
  return unit_of_socket_[static_cast<size_t>(id)];
}

void Eib::b_transport(int id, tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  const int unit = initiator_of(id);
  if (unit < 0) {
    p.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    return;
  }
  const Femtos now = Clocks::now();
  if (now >= forgotten_up_to_ + forget_interval_) {
    // Nothing can arrive before now: what ended is history (busy_resource.h).
    command_bus_.forget_before(now);
    data_.forget_before(now);
    forgotten_up_to_ = now;
  }
  const BusRoute route = map_.route(p.get_address(), p.get_data_length());
  if (route.range == nullptr) {
    p.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (route.range->target == BusTarget::kPrivilege2 && unit != kUnitPpe) {
    p.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (route.range->target != BusTarget::kMemory) {
    to_spe_area(unit, route, p, delay);
    return;
  }
  // The MIC learns the initiator from the BusRequest: the EIB fills it in from the socket.
  BusRequest* req = p.get_extension<BusRequest>();
  if (req == nullptr) {
    own_request_ = BusRequest{};
    own_request_.initiator = unit;
    p.set_extension(&own_request_);
    to_memory(unit, p, delay);
    p.clear_extension(&own_request_);
    return;
  }
  req->initiator = unit;
  to_memory(unit, p, delay);
}

tlm_utils::multi_passthrough_initiator_socket<Eib>& Eib::spe_socket(BusTarget target) {
  if (target == BusTarget::kLocalStore) return local_stores;
  return target == BusTarget::kProblemState ? problem_states : privilege2_states;
}

void Eib::to_spe_area(int unit, const BusRoute& route, tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  const int target = spe_unit(route.range->spe);
  const Femtos now = Clocks::now();
  const uint32_t size = p.get_data_length();
  ++packets_;
  bytes_ += size;
  auto& socket = spe_socket(route.range->target);
  const uint64_t ea = p.get_address();
  p.set_address(route.offset);
  // The same command phase as for memory (the command, the snoop and the combined response),
  // then the data rings between the two units: no MIC slot, no MIC latency.
  const Femtos response = command_phase(now + Clocks::femtos(delay));
  const uint32_t moved = size == 0 ? 1 : size;  // a register access still takes one beat
  Femtos done;
  if (p.is_read()) {
    // The target reads when the combined response is out; the data comes back target -> unit.
    sc_core::sc_time at_target = Clocks::time(response - now);
    socket[route.range->spe]->b_transport(p, at_target);
    // A target that held its reply has waited (simulated time moved on) and returns when the
    // reply is ready; the others return the combined response's time.
    const Femtos ready = std::max(response, Clocks::now() + Clocks::femtos(at_target));
    done = data_.book(target, unit, moved, ready).done;
  } else {
    // The data goes unit -> target and lands there when its last beat arrives.
    done = data_.book(unit, target, moved, response).done;
    sc_core::sc_time landing = Clocks::time(done - now);
    socket[route.range->spe]->b_transport(p, landing);
  }
  p.set_address(ea);
  if (p.get_response_status() != tlm::TLM_OK_RESPONSE) return;
  const Femtos after = Clocks::now();  // later than `now` after a held reply
  delay = Clocks::time(done > after ? done - after : 0);
}

void Eib::to_memory(int unit, tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  const Femtos now = Clocks::now();
  const uint32_t size = p.get_data_length();
  const int target = kUnitMic;  // the address map routed this EA to main memory
  ++packets_;
  bytes_ += size;

  // 1. The command phase.
  const Femtos response = command_phase(now + Clocks::femtos(delay));
  Femtos done;
  if (p.is_read()) {
    // 2. The MIC reads the line (its latency to the first beat), then the data arbiter moves
    //    it to the initiator.
    sc_core::sc_time to_mic = Clocks::time(response - now);
    memory->b_transport(p, to_mic);
    if (p.get_response_status() != tlm::TLM_OK_RESPONSE) return;
    done = data_.book(target, unit, size, now + Clocks::femtos(to_mic)).done;
  } else {
    // 2. The data moves to the MIC, which takes the line as its beats arrive; the write has
    //    landed when both the last beat is in and the MIC's slot is over.
    const EibDataArbiter::Grant g = data_.book(unit, target, size, response);
    sc_core::sc_time to_mic = Clocks::time(g.first_in - now);
    memory->b_transport(p, to_mic);
    if (p.get_response_status() != tlm::TLM_OK_RESPONSE) return;
    done = std::max(g.done, now + Clocks::femtos(to_mic));
  }
  delay = Clocks::time(done - now);
}

// The debug path routes as b_transport does and times nothing.
unsigned int Eib::transport_dbg(int id, tlm::tlm_generic_payload& p) {
  const int unit = initiator_of(id);
  const BusRoute route = map_.route(p.get_address(), p.get_data_length());
  if (unit < 0 || route.range == nullptr) {
    p.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  if (route.range->target == BusTarget::kMemory) {
    BusRequest* req = p.get_extension<BusRequest>();
    if (req != nullptr) req->initiator = unit;
    return memory->transport_dbg(p);
  }
  if (route.range->target == BusTarget::kPrivilege2 && unit != kUnitPpe) {
    p.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  auto& socket = spe_socket(route.range->target);
  const uint64_t ea = p.get_address();
  p.set_address(route.offset);
  const unsigned int n = socket[route.range->spe]->transport_dbg(p);
  p.set_address(ea);
  return n;
}

}  // namespace cellrt::sim
