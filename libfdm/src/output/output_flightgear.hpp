// Private to libfdm: FlightGear's native-fdm packet (FGNetFDM, version 24) of a Model's state.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fdm/model.hpp"

namespace fdm::internal {

// FGNetFDM version 24: 408 bytes, every field in network (big-endian) byte order. Offsets of
// the published layout (net_fdm.hxx, FG_MAX_ENGINES 4, FG_MAX_WHEELS 3, FG_MAX_TANKS 4):
struct NetFdmLayout {
  static constexpr std::uint32_t kVersion = 24;
  static constexpr int kMaxEngines = 4, kMaxWheels = 3, kMaxTanks = 4;
  static constexpr std::size_t kSize = 408;
  static constexpr std::size_t version = 0, padding = 4;
  static constexpr std::size_t longitude = 8, latitude = 16, altitude = 24;           // double
  static constexpr std::size_t agl = 32, phi = 36, theta = 40, psi = 44, alpha = 48, beta = 52;
  static constexpr std::size_t phidot = 56, thetadot = 60, psidot = 64, vcas = 68, climb_rate = 72;
  static constexpr std::size_t v_north = 76, v_east = 80, v_down = 84;
  static constexpr std::size_t v_wind_body_north = 88, v_wind_body_east = 92, v_wind_body_down = 96;
  static constexpr std::size_t a_x_pilot = 100, a_y_pilot = 104, a_z_pilot = 108;
  static constexpr std::size_t stall_warning = 112, slip_deg = 116;
  static constexpr std::size_t num_engines = 120, eng_state = 124;  // uint32[4]
  static constexpr std::size_t rpm = 140, fuel_flow = 156, fuel_px = 172, egt = 188, cht = 204;
  static constexpr std::size_t mp_osi = 220, tit = 236, oil_temp = 252, oil_px = 268;  // float[4]
  static constexpr std::size_t num_tanks = 284, fuel_quantity = 288;                  // float[4]
  static constexpr std::size_t num_wheels = 304, wow = 308;                           // uint32[3]
  static constexpr std::size_t gear_pos = 320, gear_steer = 332, gear_compression = 344;  // float[3]
  static constexpr std::size_t cur_time = 356, warp = 360, visibility = 364;
  static constexpr std::size_t elevator = 368, elevator_trim_tab = 372, left_flap = 376, right_flap = 380;
  static constexpr std::size_t left_aileron = 384, right_aileron = 388, rudder = 392, nose_wheel = 396;
  static constexpr std::size_t speedbrake = 400, spoilers = 404;
};

// Property indices the packet reads, resolved once.
struct NetFdmSources {
  struct Engine {
    PropertyIndex running, cranking, rpm, fuel_flow_gph, egt_degf, cht_degf, map_inhg, oil_temp_degf, oil_px_psi;
    bool piston = false;
  };
  std::vector<Engine> engines;
  std::vector<PropertyIndex> tanks;  // contents-lbs
  struct Wheel {
    PropertyIndex wow, compression_ft, steer_deg;
    double max_steer_deg = 0.0;
    bool retractable = false;
  };
  std::vector<Wheel> wheels;
  PropertyIndex gear_pos, elevator, pitch_trim, flap, left_aileron, right_aileron, rudder, speedbrake, spoiler;
};

NetFdmSources make_net_fdm_sources(const Model& model);

// Fills `packet` (NetFdmLayout::kSize bytes) from the model's current state.
void fill_net_fdm(std::array<std::uint8_t, NetFdmLayout::kSize>& packet, const NetFdmSources& sources, const Model& model);

}  // namespace fdm::internal
