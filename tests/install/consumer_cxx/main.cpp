// Uses avsim::fdm, avsim::avsim, avsim::vsm, avsim::vsm_adapter and avsim::dis from an installed tree.
// Usage: consumer_cxx <installed share/avsim> <scratch folder>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "avsim_vsm/adapter.hpp"
#include "dis/entity_state.hpp"
#include "fdm/model.hpp"
#include "vsm/pcap.hpp"
#include "vsm/transport.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer_cxx DATA_DIR SCRATCH_DIR\n");
    return 2;
  }
  const std::filesystem::path data = argv[1];
  int failures = 0;
  // libfdm: load the default aircraft and fly 2 s from its cruise condition.
  auto aircraft = fdm::AircraftDefinition::load(data, "tactical_uav");
  fdm::Model model{aircraft};
  model.set_initial_conditions(fdm::load_initial_conditions(aircraft->aircraft_dir() / "cruise.xml"));
  for (int i = 0; i < 240; ++i) model.step();
  const double h_ft = model.property("position/h-sl-ft");
  std::printf("fdm: h-sl-ft=%.1f after 2 s\n", h_ft);
  if (!std::isfinite(h_ft) || h_ft < 100.0) ++failures;
  // libavsim: the default scenario for 5 s.
  avsim::World world = avsim::build_world(avsim::load_scenario((data / "scenarios" / "default.json").string()));
  while (world.time_s() < 5.0) world.step();
  const double alt_m = world.vehicle(0).vehicle().truth().altitude_msl_m;
  std::printf("avsim: %zu vehicle(s), alt=%.1f m at t=%.2f s\n", world.size(), alt_m, world.time_s());
  if (world.size() < 1 || !std::isfinite(alt_m) || alt_m < 10.0) ++failures;
  // avsim::vsm_adapter: the vehicle behind the VSM's interface reports where it is.
  {
    avsim_vsm::SimulatedVehicleAdapter adapter{world.vehicle(0), 0x07000101, 0.0};
    adapter.update();
    const double adapter_alt_m = adapter.inertial_states().altitude_m;
    std::printf("vsm_adapter: vehicle 0x%08x at %.1f m\n", static_cast<unsigned>(adapter.vehicle_id()),
                adapter_alt_m);
    if (!std::isfinite(adapter_alt_m) || std::abs(adapter_alt_m - alt_m) > 50.0) ++failures;
  }
  // libvsm: a pcap file written and read back.
  const std::string file = (std::filesystem::path(argv[2]) / "consumer.pcap").string();
  {
    vsm::PcapWriter w{file};
    const std::uint8_t bytes[3] = {1, 2, 3};
    w.write(1.5, vsm::Endpoint::parse("127.0.0.1:4587"), vsm::Endpoint::parse("127.0.0.1:4586"), bytes);
  }
  const auto packets = vsm::read_pcap(file);
  std::printf("vsm: %zu packet(s), to %s\n", packets.size(),
              packets.empty() ? "-" : packets[0].destination.to_string().c_str());
  if (packets.size() != 1 || packets[0].payload.size() != 3 || packets[0].destination.port != 4586) ++failures;
  // avsim::dis: an Entity State PDU round trip.
  {
    dis::EntityStatePdu pdu;
    pdu.set_marking("CONSUMER");
    const auto decoded = dis::decode(dis::encode(pdu));
    std::printf("dis: %s\n", decoded ? decoded->marking_text().c_str() : "-");
    if (!decoded || decoded->marking_text() != "CONSUMER") ++failures;
  }
  std::printf("%s\n", failures ? "FAILED" : "consumer_cxx OK");
  return failures ? 1 : 0;
}
