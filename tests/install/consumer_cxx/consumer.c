/* Uses the installed C ABI (libavsim_c, avsim/avsim.h): flies the default scenario 5 s.
 * Usage: consumer_c <installed share/avsim> */
#include <math.h>
#include <stdio.h>

#include "avsim/avsim.h"

int main(int argc, char** argv) {
  char scenario[2048];
  avsim_world* world = NULL;
  avsim_vehicle_state s = AVSIM_VEHICLE_STATE_INIT;
  double t = 0.0;
  int n = 0;
  if (argc != 2) {
    fprintf(stderr, "usage: consumer_c DATA_DIR\n");
    return 2;
  }
  snprintf(scenario, sizeof scenario, "%s/scenarios/default.json", argv[1]);
  if (avsim_version() != AVSIM_VERSION_NUMBER) {
    fprintf(stderr, "library version %u, header %d\n", (unsigned)avsim_version(), AVSIM_VERSION_NUMBER);
    return 1;
  }
  if (avsim_world_create_from_scenario(&world, scenario, NULL) != AVSIM_OK) {
    fprintf(stderr, "consumer_c: %s\n", avsim_last_error());
    return 1;
  }
  if (avsim_world_run_until(world, 5.0) != AVSIM_OK || avsim_world_time(&t, world) != AVSIM_OK ||
      avsim_world_vehicle_count(&n, world) != AVSIM_OK || avsim_vehicle_get_state(&s, world, 0) != AVSIM_OK) {
    fprintf(stderr, "consumer_c: %s\n", avsim_last_error());
    avsim_world_destroy(world);
    return 1;
  }
  printf("c: avsim %s, %d vehicle(s), t=%.2f s\n", avsim_version_string(), n, t);
  avsim_world_destroy(world);
  if (n < 1 || fabs(t - 5.0) > 0.05) {
    printf("FAILED\n");
    return 1;
  }
  printf("consumer_c OK\n");
  return 0;
}
