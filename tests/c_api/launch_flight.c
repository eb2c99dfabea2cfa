/* A parked tactical_uav (data/scenarios/parked.json) started, launched and refused through the C
 * ABI only: launch refused with the engine off, engine start, brakes hold it at idle, take-off
 * from runway 36 to the launch altitude, lift-off distance reported.
 * Usage: c_api_launch_flight <avsim source dir> */
#include <math.h>
#include <stdio.h>

#include "avsim/avsim.h"
#include "check.h"

int main(int argc, char** argv) {
  char scenario[1024], data[1024];
  avsim_world* world = NULL;
  avsim_vehicle_state s = AVSIM_VEHICLE_STATE_INIT;
  int phase = -1;
  double liftoff_m = -1.0, t;

  if (argc < 2) {
    fprintf(stderr, "usage: %s <avsim source dir>\n", argv[0]);
    return 2;
  }
  snprintf(scenario, sizeof scenario, "%s/data/scenarios/parked.json", argv[1]);
  snprintf(data, sizeof data, "%s/data", argv[1]);
  CHECK_STATUS(avsim_world_create_from_scenario(&world, scenario, data), AVSIM_OK);
  if (world == NULL) return check_summary("c_api_launch_flight");
  CHECK_STATUS(avsim_world_run_until(world, 3.0), AVSIM_OK);

  /* Refusals: the engine is off; a runway the terrain does not have; an engine that does not exist. */
  CHECK_STATUS(avsim_vehicle_launch(world, 0, "36", 0), AVSIM_E_INVALID_ARGUMENT);
  CHECK_STATUS(avsim_vehicle_launch(world, 0, "09", 0), AVSIM_E_RANGE);
  CHECK_STATUS(avsim_vehicle_set_engine(world, 0, 3, 1), AVSIM_E_RANGE);
  CHECK_STATUS(avsim_vehicle_set_brakes(world, 0, NAN), AVSIM_E_INVALID_ARGUMENT);
  CHECK_STATUS(avsim_vehicle_launch_phase(&phase, NULL, world, 0), AVSIM_OK);
  CHECK(phase == AVSIM_LAUNCH_NONE, "phase %d", phase);

  CHECK_STATUS(avsim_vehicle_set_engine(world, 0, -1, 1), AVSIM_OK);
  CHECK_STATUS(avsim_world_run_until(world, 13.0), AVSIM_OK);
  CHECK_STATUS(avsim_vehicle_get_state(&s, world, 0), AVSIM_OK);
  CHECK(s.engine_running == 1, "engine_running %d", s.engine_running);
  CHECK(s.ground_speed_m_s < 0.05, "parked at idle, brakes set: %.3f m/s", s.ground_speed_m_s);

  CHECK_STATUS(avsim_vehicle_launch(world, 0, "36", 0), AVSIM_OK);
  CHECK_STATUS(avsim_vehicle_get_state(&s, world, 0), AVSIM_OK);
  CHECK(s.mode == AVSIM_MODE_LAUNCH, "mode %d", s.mode);
  for (t = 14.0; t < 120.0; t += 1.0) {
    CHECK_STATUS(avsim_world_run_until(world, t), AVSIM_OK);
    CHECK_STATUS(avsim_vehicle_launch_phase(&phase, &liftoff_m, world, 0), AVSIM_OK);
    if (phase == AVSIM_LAUNCH_COMPLETE) break;
  }
  CHECK(phase == AVSIM_LAUNCH_COMPLETE, "phase %d after %.0f s", phase, t);
  CHECK(liftoff_m > 200.0 && liftoff_m < 450.0, "lift-off after %.1f m", liftoff_m);
  CHECK_STATUS(avsim_vehicle_get_state(&s, world, 0), AVSIM_OK);
  CHECK(s.mode == AVSIM_MODE_FLIGHT_DIRECTOR, "mode %d", s.mode);
  CHECK(s.altitude_agl_m > 90.0, "%.1f m AGL", s.altitude_agl_m);
  CHECK(s.on_ground == 0, "on_ground %d", s.on_ground);
  CHECK_STATUS(avsim_vehicle_abort_launch(world, 0), AVSIM_E_INVALID_ARGUMENT);
  printf("[c_api] launch: lift-off after %.1f m, %.1f m AGL at %.0f s\n", liftoff_m, s.altitude_agl_m, t);
  avsim_world_destroy(world);
  return check_summary("c_api_launch_flight");
}
