/* Lands the tactical_uav of data/scenarios/landing.json through the C ABI only: the landing is
 * commanded on runway 36 (avsim_vehicle_land), waved off once on the final, then flown to a stop;
 * the landing status gives the touchdown numbers. Usage: c_api_landing <avsim source dir> */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "avsim/avsim.h"
#include "check.h"

int main(int argc, char** argv) {
  char scenario[1024];
  avsim_world* world = NULL;
  avsim_landing_status ls = AVSIM_LANDING_STATUS_INIT;
  avsim_vehicle_state s = AVSIM_VEHICLE_STATE_INIT;
  int waved = 0;
  double t = 0.0;

  if (argc < 2) {
    fprintf(stderr, "usage: %s <avsim source dir>\n", argv[0]);
    return 2;
  }
  snprintf(scenario, sizeof scenario, "%s/data/scenarios/landing.json", argv[1]);
  CHECK_STATUS(avsim_world_create_from_scenario(&world, scenario, NULL), AVSIM_OK);
  if (world == NULL) return 1;
  CHECK_STATUS(avsim_vehicle_wave_off(world, 0), AVSIM_E_INVALID_ARGUMENT); /* no landing */
  CHECK_STATUS(avsim_vehicle_land(world, 0, "99"), AVSIM_E_RANGE);
  CHECK_STATUS(avsim_vehicle_land(world, 0, NULL), AVSIM_E_NULL);
  CHECK_STATUS(avsim_vehicle_land(world, 0, "36"), AVSIM_OK);
  CHECK_STATUS(avsim_vehicle_get_state(&s, world, 0), AVSIM_OK);
  CHECK(s.mode == AVSIM_MODE_LANDING, "mode %d", s.mode);
  while (t < 900.0) {
    CHECK_STATUS(avsim_world_run_until(world, t + 0.5), AVSIM_OK);
    t += 0.5;
    CHECK_STATUS(avsim_vehicle_get_landing_status(&ls, world, 0), AVSIM_OK);
    if (!waved && ls.phase == AVSIM_LANDING_FINAL && ls.height_m < 40.0) {
      CHECK_STATUS(avsim_vehicle_wave_off(world, 0), AVSIM_OK);
      waved = 1;
    }
    if (ls.phase == AVSIM_LANDING_STOPPED) break;
  }
  printf("[c_api landing] t %.0f s: %d go-arounds, touchdown %.1f m along, %.2f m across, sink "
         "%.2f m/s; stop %.0f m along\n",
         t, ls.go_arounds, ls.touchdown_along_m, ls.touchdown_cross_m, ls.touchdown_sink_m_s,
         ls.stop_along_m);
  CHECK(waved, "the final was reached");
  CHECK(ls.go_arounds == 1 && ls.last_go_around == AVSIM_GO_AROUND_WAVE_OFF, "go-arounds %d reason %d",
        ls.go_arounds, ls.last_go_around);
  CHECK(ls.stopped && ls.touched_down, "stopped %d", ls.stopped);
  CHECK(fabs(ls.touchdown_along_m - ls.aim_point_m) < 60.0, "touchdown %.1f m", ls.touchdown_along_m);
  CHECK(fabs(ls.touchdown_cross_m) < 3.0, "across %.2f m", ls.touchdown_cross_m);
  CHECK(ls.touchdown_sink_m_s < 1.0, "sink %.2f m/s", ls.touchdown_sink_m_s);
  CHECK(ls.stop_along_m > 0.0 && ls.stop_along_m < 800.0, "stop %.0f m", ls.stop_along_m);
  CHECK_STATUS(avsim_vehicle_wave_off(world, 0), AVSIM_E_INVALID_ARGUMENT); /* committed */
  avsim_world_destroy(world);
  return check_summary("c_api_landing");
}
