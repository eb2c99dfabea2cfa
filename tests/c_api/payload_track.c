/* The EO/IR payload and other players through the C ABI: a tactical_uav with the turret of
 * data/vehicles/tactical_uav_eoir.json tracks a truck added as a player; refusals (a station
 * that does not exist, pointing outside the field of regard, an unknown target) return
 * AVSIM_E_REFUSED with the reason and change nothing.
 * Usage: c_api_payload_track <avsim source dir> */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "avsim/avsim.h"
#include "check.h"

#define DEG (3.14159265358979323846 / 180.0)
#define EARTH_R_M 6371000.0

int main(int argc, char** argv) {
  char root[1024], config[1024];
  avsim_world* world = NULL;
  avsim_world_options wo = AVSIM_WORLD_OPTIONS_INIT;
  avsim_vehicle_options vo = AVSIM_VEHICLE_OPTIONS_INIT;
  avsim_player_options po = AVSIM_PLAYER_OPTIONS_INIT;
  avsim_player_state ps = AVSIM_PLAYER_STATE_INIT;
  avsim_payload_command pc;
  avsim_payload_state st = AVSIM_PAYLOAD_STATE_INIT;
  avsim_vehicle_state vs = AVSIM_VEHICLE_STATE_INIT;
  const double lat0 = 47.0 * DEG, lon0 = 8.0 * DEG;
  double route_lat[2], route_lon[2];
  int index = -1, result = -1, count = 0;
  double worst_m = 0.0, t;

  if (argc < 2) {
    fprintf(stderr, "usage: %s <avsim source dir>\n", argv[0]);
    return 2;
  }
  snprintf(root, sizeof root, "%s/data", argv[1]);
  snprintf(config, sizeof config, "%s/data/vehicles/tactical_uav_eoir.json", argv[1]);
  vo.id = "uav-c";
  vo.root_dir = root;
  vo.aircraft = "tactical_uav";
  vo.config_file = config;
  vo.latitude_rad = lat0;
  vo.longitude_rad = lon0;
  vo.altitude_msl_m = 1000.0;
  vo.true_airspeed_m_s = 41.7;
  CHECK_STATUS(avsim_world_create_from_aircraft(&world, &wo, &vo), AVSIM_OK);
  if (world == NULL) return check_summary("c_api_payload_track");

  /* A truck 2 km ahead, driving east at 15 m/s. */
  route_lat[0] = route_lat[1] = lat0 + 2000.0 / EARTH_R_M;
  route_lon[0] = lon0 - 1000.0 / (EARTH_R_M * cos(lat0));
  route_lon[1] = lon0 + 3000.0 / (EARTH_R_M * cos(lat0));
  po.id = "truck";
  po.identity = "truck";
  po.side = AVSIM_SIDE_HOSTILE;
  po.route_latitude_rad = route_lat;
  po.route_longitude_rad = route_lon;
  po.route_count = 2;
  po.speed_m_s = 15.0;
  CHECK_STATUS(avsim_world_add_player(&index, world, &po), AVSIM_OK);
  CHECK(index == 0, "player index %d", index);
  CHECK_STATUS(avsim_world_add_player(NULL, world, &po), AVSIM_E_INVALID_ARGUMENT); /* id used */
  CHECK_STATUS(avsim_world_player_count(&count, world), AVSIM_OK);
  CHECK(count == 1, "%d players", count);

  CHECK_STATUS(avsim_payload_command_init(&pc), AVSIM_OK);
  pc.station = 2;
  pc.mode = AVSIM_GIMBAL_ACTIVE;
  CHECK_STATUS(avsim_vehicle_command_payload(&result, world, 0, &pc), AVSIM_E_REFUSED);
  CHECK(result == AVSIM_PAYLOAD_NO_SUCH_STATION, "result %d", result);
  CHECK(strstr(avsim_last_error(), "station 2") != NULL, "message: %s", avsim_last_error());
  pc.station = 1;
  pc.pointing = AVSIM_POINTING_ANGLE;
  pc.azimuth_rad = 0.0;
  pc.elevation_rad = 45.0 * DEG; /* above the +10 deg limit */
  CHECK_STATUS(avsim_vehicle_command_payload(&result, world, 0, &pc), AVSIM_E_REFUSED);
  CHECK(result == AVSIM_PAYLOAD_OUTSIDE_FIELD_OF_REGARD, "result %d", result);
  pc.pointing = AVSIM_POINTING_TRACK;
  pc.target_id = "tank";
  CHECK_STATUS(avsim_vehicle_command_payload(&result, world, 0, &pc), AVSIM_E_REFUSED);
  CHECK(result == AVSIM_PAYLOAD_UNKNOWN_TARGET, "result %d", result);
  CHECK_STATUS(avsim_vehicle_get_payload_state(&st, world, 0, 1), AVSIM_OK);
  CHECK(st.refused_commands == 2 && st.accepted_commands == 0, "refused %u accepted %u",
        (unsigned)st.refused_commands, (unsigned)st.accepted_commands);
  CHECK(st.mode == AVSIM_GIMBAL_STANDBY, "mode %d (unchanged)", st.mode);
  CHECK_STATUS(avsim_vehicle_get_payload_state(&st, world, 0, 3), AVSIM_E_RANGE);

  pc.target_id = "truck";
  pc.laser = 1;
  CHECK_STATUS(avsim_vehicle_command_payload(&result, world, 0, &pc), AVSIM_OK);
  CHECK(result == AVSIM_PAYLOAD_ACCEPTED, "result %d", result);
  for (t = 1.0; t <= 30.0; t += 1.0) {
    double dn, de;
    CHECK_STATUS(avsim_world_run_until(world, t), AVSIM_OK);
    if (t < 6.0) continue; /* slewing from the stow position */
    CHECK_STATUS(avsim_vehicle_get_payload_state(&st, world, 0, 1), AVSIM_OK);
    CHECK_STATUS(avsim_world_get_player_state(&ps, world, 0), AVSIM_OK);
    CHECK(st.image_valid == 1, "image not valid at %.0f s", t);
    dn = (st.image_latitude_rad - ps.latitude_rad) * EARTH_R_M;
    de = (st.image_longitude_rad - ps.longitude_rad) * EARTH_R_M * cos(lat0);
    if (sqrt(dn * dn + de * de) > worst_m) worst_m = sqrt(dn * dn + de * de);
    CHECK(st.laser_range_m > 500.0 && st.laser_range_m < 3000.0, "range %.1f m", st.laser_range_m);
  }
  CHECK(worst_m < 15.0, "image centre up to %.2f m from the truck", worst_m);
  CHECK_STATUS(avsim_vehicle_get_state(&vs, world, 0), AVSIM_OK);
  CHECK(ps.speed_m_s == 15.0 && ps.side == AVSIM_SIDE_HOSTILE, "truck speed %.1f side %d",
        ps.speed_m_s, ps.side);
  avsim_world_destroy(world);
  return check_summary("c_api_payload_track");
}
