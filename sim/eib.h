// The Element Interconnect Bus: twelve units (PPE, SPE0-7, IOIF0/1, MIC) on one shared
// command (address) bus and four 16-byte data rings, all at the bus clock (half the core
// clock).
//
// Every bus packet (at most one 128-byte line) goes through two phases:
//   1. the command phase: one slot on the address bus (eib_command_cycles bus cycles: the bus
//      takes one command per bus cycle chip-wide), then eib_snoop_cycles until the combined
//      snoop response (the command reflected to every unit, each unit's snoop response,
//      their combination) lets the data move;
//   2. the data phase between the initiator and the unit the address names (today the MIC;
//      routing by address to an SPE's LS replaces `target` below): for a read the target
//      first produces the data (the MIC: mic_latency_ns to the first beat, sim/mic.h), then the
//      data arbiter (sim/eib_data_arbiter.h) moves it target -> initiator on a ring, holding
//      the target's outbound and the initiator's inbound port; for a write the data moves
//      initiator -> target as soon as the command phase is over, and the MIC takes the line as
//      it streams in.
// docs/timing-model.md names the source of each component and works examples to the cycle.
#pragma once

#include <stdint.h>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>

#include "sim/address_map.h"
#include "sim/bus_request.h"
#include "sim/busy_resource.h"
#include "sim/cell_config.h"
#include "sim/clocks.h"
#include "sim/eib_data_arbiter.h"
#include "sim/run_control.h"
#include "sim/unit_id.h"

namespace cellrt::sim {

// Routing (sim/address_map.h): a transaction goes where its effective address is mapped —
// main memory through the MIC, or an SPE's LS or problem-state window, reached without the
// MIC (command, then the data path between the two units' ports). The target sees the
// offset inside its window. The initiator is the unit whose socket the transaction came in
// on (connect_unit), never what the payload claims: the EIB writes it into the BusRequest
// the MIC reads, and a transaction on a socket no unit was connected to is an error. The
// privilege-2 areas answer the PPE only (an SPU's DMA there is refused with an address error).
// A target may hold a read's reply (Prxy_TagStatus under a query: sim/spe_areas.h): the data
// phase back then starts when the reply is ready, not at the combined response.
class Eib : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<Eib> units;     // the PPE and every MFC
  tlm_utils::simple_initiator_socket<Eib> memory;           // to the MIC
  // SPE i's LS window, problem-state and privilege-2 area, bound in SPE order.
  tlm_utils::multi_passthrough_initiator_socket<Eib> local_stores;
  tlm_utils::multi_passthrough_initiator_socket<Eib> problem_states;
  tlm_utils::multi_passthrough_initiator_socket<Eib> privilege2_states;

  // A transaction on an unconnected socket fails the run through `control`.
  Eib(sc_core::sc_module_name name, const CellConfig& config, const Clocks& clocks, RunControl& control);

  // Binds a unit's initiator socket to `units` and records which unit it is.
  void connect_unit(tlm::tlm_initiator_socket<>& socket, int unit);
  void set_address_map(AddressMap map) { map_ = std::move(map); }
  const AddressMap& address_map() const { return map_; }

  // Ring hops between two units (the shorter direction).
  int hops(int from_unit, int to_unit) const { return data_.hops(from_unit, to_unit); }

  uint64_t packets() const { return packets_; }
  uint64_t bytes() const { return bytes_; }
  const BusyResource& command_bus() const { return command_bus_; }
  const BusyResource& in_port(int unit) const { return data_.in_port(unit); }
  const BusyResource& out_port(int unit) const { return data_.out_port(unit); }
  const EibDataArbiter& data_arbiter() const { return data_; }
  // The command bus, every port and every data ring report their bookings to the trace (the
  // profiler's busy timelines, sim/trace.h).
  void record_bookings(Trace& trace);

 private:
  void b_transport(int id, tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
  unsigned int transport_dbg(int id, tlm::tlm_generic_payload& p);
  // Books the command phase of a packet that reaches the address bus at `at`; returns when
  // its combined snoop response is out (the data phase can begin).
  Femtos command_phase(Femtos at);
  // The unit connected on socket `id`; reports an error (and returns -1) for an unknown one.
  int initiator_of(int id);
  void to_memory(int unit, tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
  void to_spe_area(int unit, const BusRoute& route, tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
  tlm_utils::multi_passthrough_initiator_socket<Eib>& spe_socket(BusTarget target);

  AddressMap map_;
  std::vector<int> unit_of_socket_;
  BusRequest own_request_;  // for a payload that arrives without one

  Femtos command_hold_;
  Femtos snoop_time_;
  Femtos forget_interval_;
  Femtos forgotten_up_to_ = 0;
  BusyResource command_bus_;
  EibDataArbiter data_;
  RunControl& control_;
  uint64_t packets_ = 0;
  uint64_t bytes_ = 0;
};

}  // namespace cellrt::sim
