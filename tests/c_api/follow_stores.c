/* Follow the lead and stores through the C ABI: the follow_and_drop scenario (wing follows
 * lead, lead drops a practice bomb at waypoint 2), a follow command given through the ABI, and
 * refused commands. Usage: c_api_follow_stores <avsim source dir> */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "avsim/avsim.h"
#include "check.h"

int main(int argc, char** argv) {
  char file[1024], data[1024];
  avsim_world* world = NULL;
  avsim_store_impact imp;
  int state = -1, count = -1;
  double err = -1.0;
  if (argc < 2) {
    fprintf(stderr, "usage: %s <avsim source dir>\n", argv[0]);
    return 2;
  }
  snprintf(file, sizeof file, "%s/data/scenarios/follow_and_drop.json", argv[1]);
  snprintf(data, sizeof data, "%s/data", argv[1]);
  CHECK_STATUS(avsim_world_create_from_scenario(&world, file, data), AVSIM_OK);
  if (world == NULL) return 1;

  /* Refusals: itself, an unknown vehicle, a bad offset, a missing and an empty station. */
  CHECK_STATUS(avsim_world_follow(world, 1, 1, 50.0, 0.0, 0.0), AVSIM_E_INVALID_ARGUMENT);
  CHECK_STATUS(avsim_world_follow(world, 1, 7, 50.0, 0.0, 0.0), AVSIM_E_RANGE);
  CHECK_STATUS(avsim_world_follow(world, 1, 0, 2.0, 0.0, 0.0), AVSIM_E_INVALID_ARGUMENT);
  CHECK_STATUS(avsim_world_release_store(world, 0, 9), AVSIM_E_STATE);
  CHECK_STATUS(avsim_world_release_store(world, 1, 1), AVSIM_E_STATE);
  CHECK_STATUS(avsim_world_get_store_impact(&imp, world, 0), AVSIM_E_RANGE);

  CHECK_STATUS(avsim_world_run_until(world, 130.0), AVSIM_OK);
  CHECK_STATUS(avsim_world_formation_state(&state, &err, world, 1), AVSIM_OK);
  CHECK(state == AVSIM_FORMATION_STATION_KEEPING, "formation state %d", state);
  CHECK(isfinite(err) && err < 20.0, "station error %.2f m", err);
  CHECK_STATUS(avsim_world_formation_state(&state, NULL, world, 0), AVSIM_OK);
  CHECK(state == AVSIM_FORMATION_INACTIVE, "leader's formation state %d", state);
  CHECK_STATUS(avsim_world_store_impact_count(&count, world), AVSIM_OK);
  CHECK(count == 1, "%d impacts", count);
  memset(&imp, 0, sizeof imp);
  CHECK_STATUS(avsim_world_get_store_impact(&imp, world, 0), AVSIM_OK);
  CHECK(imp.vehicle == 0 && imp.station == 1, "impact of vehicle %d station %d", imp.vehicle,
        imp.station);
  CHECK(imp.ground_range_m > 500.0 && imp.ground_range_m < 650.0, "range %.1f m",
        imp.ground_range_m);
  CHECK(imp.impact_time_s > imp.release_time_s + 10.0, "fall %.2f s",
        imp.impact_time_s - imp.release_time_s);

  /* Swap roles: lead now follows wing. */
  CHECK_STATUS(avsim_world_follow(world, 0, 1, 80.0, 30.0, 0.0), AVSIM_OK);
  CHECK_STATUS(avsim_world_step(world), AVSIM_OK);
  CHECK_STATUS(avsim_world_formation_state(&state, &err, world, 0), AVSIM_OK);
  CHECK(state == AVSIM_FORMATION_JOINING || state == AVSIM_FORMATION_STATION_KEEPING,
        "state %d", state);
  CHECK_STATUS(avsim_world_formation_state(NULL, NULL, world, 0), AVSIM_E_NULL);
  avsim_world_destroy(world);
  return check_summary("c_api_follow_stores");
}
