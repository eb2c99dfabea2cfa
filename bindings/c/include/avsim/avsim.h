/**
 * @file
 * avsim C ABI: a thin, stable C99 interface to the avsim simulator (libavsim + libfdm), for plugin
 * hosts and other languages. One shared library, libavsim_c.
 *
 * Conventions (see STYLE.md point 13):
 *  - Every name starts with `avsim_` (functions, types) or `AVSIM_` (macros, constants).
 *  - Objects are opaque handles made by a `_create` function and freed by its `_destroy` twin;
 *    destroy accepts NULL. What the library allocates, the library frees.
 *  - Every call that can fail returns an `int` status: AVSIM_OK (0), AVSIM_WARNING (> 0: done,
 *    but with a caveat, e.g. a loiter radius raised to the envelope) or a negative AVSIM_E_*
 *    code. The message of the last failure on the calling thread is avsim_last_error().
 *  - Output parameters come first and are named `out` (or `out_*`).
 *  - Options structs start with a `uint32_t version` field; initialise them with their `*_INIT`
 *    macro (or `*_init()` function) and then set what you need, so a program compiled against
 *    an older header keeps working with a newer library.
 *  - No C++ exception ever crosses this boundary.
 *  - SI units, with the unit in every field name (_m, _s, _rad, _m_s, _pa, _kg, _w, _j ...).
 *    Angles are radians; headings true, clockwise from north. Positions are geodetic WGS-84.
 *    FDM property values are in the units their JSBSim names say (ft, lbs, psf, ...).
 *  - Vehicles are addressed by their index in the world (0 .. count-1, in the order added).
 *  - Thread-compatible: one world may be used by one thread at a time; different worlds may be
 *    used from different threads at once.
 *
 * Example:
 * @code
 *   avsim_world* world = NULL;
 *   avsim_world_options wo = AVSIM_WORLD_OPTIONS_INIT;
 *   avsim_vehicle_options vo = AVSIM_VEHICLE_OPTIONS_INIT;
 *   vo.id = "uav-1"; vo.root_dir = "data"; vo.aircraft = "tactical_uav";
 *   vo.config_file = "data/vehicles/tactical_uav.json";
 *   vo.latitude_rad = 0.82; vo.longitude_rad = 0.14; vo.altitude_msl_m = 1000.0;
 *   vo.true_airspeed_m_s = 42.0;
 *   if (avsim_world_create_from_aircraft(&world, &wo, &vo) != AVSIM_OK) {
 *     fprintf(stderr, "%s\n", avsim_last_error());
 *   }
 *   avsim_world_run_until(world, 60.0);
 *   avsim_vehicle_state s = AVSIM_VEHICLE_STATE_INIT;
 *   avsim_vehicle_get_state(&s, world, 0);
 *   avsim_world_destroy(world);
 * @endcode
 */
#ifndef AVSIM_AVSIM_H
#define AVSIM_AVSIM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
 * Visibility and version
 * ------------------------------------------------------------------------------------------- */

#if defined(_WIN32)
#  if defined(AVSIM_C_BUILDING)
#    define AVSIM_API __declspec(dllexport)
#  else
#    define AVSIM_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define AVSIM_API __attribute__((visibility("default")))
#else
#  define AVSIM_API
#endif

/** Version of this header (the same as the project version). */
#define AVSIM_VERSION_MAJOR 0
#define AVSIM_VERSION_MINOR 1
#define AVSIM_VERSION_PATCH 0
/** major * 10000 + minor * 100 + patch. */
#define AVSIM_VERSION_NUMBER \
  (AVSIM_VERSION_MAJOR * 10000 + AVSIM_VERSION_MINOR * 100 + AVSIM_VERSION_PATCH)
/** True when this header is at least version major.minor.patch. */
#define AVSIM_VERSION_CHECK(major, minor, patch) \
  (AVSIM_VERSION_NUMBER >= ((major) * 10000 + (minor) * 100 + (patch)))

/** @return the library's version number (major * 10000 + minor * 100 + patch), to compare with
 *          AVSIM_VERSION_NUMBER of the header the caller compiled against. Never fails. */
AVSIM_API uint32_t avsim_version(void);
/** @return the library's version as "major.minor.patch" (static storage). Never fails. */
AVSIM_API const char* avsim_version_string(void);

/* ---------------------------------------------------------------------------------------------
 * Status codes and errors
 * ------------------------------------------------------------------------------------------- */

#define AVSIM_OK 0                   /**< done */
#define AVSIM_WARNING 1              /**< done, with a caveat (see avsim_last_error()) */
#define AVSIM_E_INVALID_ARGUMENT (-1) /**< a value is malformed or out of its valid range */
#define AVSIM_E_NULL (-2)            /**< a required pointer (handle, out, string) is NULL */
#define AVSIM_E_RANGE (-3)           /**< an index (vehicle, property handle) does not exist */
#define AVSIM_E_FILE (-4)            /**< a file is missing, unreadable or malformed */
#define AVSIM_E_STATE (-5)           /**< not possible now (wrong order, e.g. no mission loaded) */
#define AVSIM_E_REFUSED (-6)         /**< the vehicle refused a command (e.g. hover, fixed-wing) */
#define AVSIM_E_NOT_AVAILABLE (-7)   /**< this build does not provide the feature */
#define AVSIM_E_VERSION (-8)         /**< an options struct's version is not known */
#define AVSIM_E_NO_MEMORY (-9)       /**< out of memory */
#define AVSIM_E_INTERNAL (-10)       /**< an unexpected internal error (a bug: please report) */

/** @return a static name of a status code, e.g. "AVSIM_E_RANGE" ("unknown status" otherwise). */
AVSIM_API const char* avsim_status_string(int status);
/** @return the message of the last failed call (status != AVSIM_OK) on the calling thread, or ""
 *          if none. Valid until the next avsim_ call on this thread. Never NULL. */
AVSIM_API const char* avsim_last_error(void);
/** Clears the calling thread's last error message. */
AVSIM_API void avsim_clear_error(void);

/** Receives every failure message as it happens: `status` is the AVSIM_E_* (or AVSIM_WARNING)
 *  code, `message` the text avsim_last_error() will return (valid during the call only). Called on
 *  the thread that made the failing call; it must not call back into the library. */
typedef void (*avsim_log_callback)(int status, const char* message, void* user_data);
/** Installs (or with NULL removes) the process-wide log callback.
 *  @return AVSIM_OK. */
AVSIM_API int avsim_set_log_callback(avsim_log_callback callback, void* user_data);

/* ---------------------------------------------------------------------------------------------
 * Enumerations (plain ints; values are fixed within a major version)
 * ------------------------------------------------------------------------------------------- */

/* Flight modes. */
#define AVSIM_MODE_FLIGHT_DIRECTOR 0 /**< holding a steering command */
#define AVSIM_MODE_WAYPOINT 1        /**< flying the mission */
#define AVSIM_MODE_LOITER 2          /**< flying a loiter pattern */
#define AVSIM_MODE_MANUAL 3          /**< autopilot disengaged */
#define AVSIM_MODE_LAUNCH 4          /**< taking off / being launched (avsim_vehicle_launch) */
#define AVSIM_MODE_LANDING 5         /**< approach, landing and rollout (avsim_vehicle_land) */

/* Altitude command types. */
#define AVSIM_ALTITUDE_NONE 0
#define AVSIM_ALTITUDE_ALTITUDE 1
#define AVSIM_ALTITUDE_VERTICAL_SPEED 2
#define AVSIM_ALTITUDE_RATE_LIMITED 3
/* Altitude references. */
#define AVSIM_ALTREF_PRESSURE 0
#define AVSIM_ALTREF_BARO 1
#define AVSIM_ALTREF_AGL 2
#define AVSIM_ALTREF_WGS84 3
/* Heading command types. */
#define AVSIM_HEADING_NONE 0
#define AVSIM_HEADING_HEADING 1
#define AVSIM_HEADING_COURSE 2
#define AVSIM_HEADING_HEADING_AND_COURSE 3
#define AVSIM_HEADING_ROLL 4
#define AVSIM_HEADING_TURN_RATE 5
/* Speed types. */
#define AVSIM_SPEED_NONE 0
#define AVSIM_SPEED_IAS 1
#define AVSIM_SPEED_TAS 2
#define AVSIM_SPEED_GROUND 3
/* Loiter types and directions. */
#define AVSIM_LOITER_CIRCULAR 0
#define AVSIM_LOITER_RACETRACK 1
#define AVSIM_LOITER_FIGURE8 2
#define AVSIM_LOITER_HOVER 3
#define AVSIM_LOITER_CLOCKWISE 0
#define AVSIM_LOITER_COUNTER_CLOCKWISE 1
#define AVSIM_LOITER_INTO_WIND 2
#define AVSIM_LOITER_VEHICLE_CHOSEN 3
/* Waypoint position types and turn types. */
#define AVSIM_POSITION_ABSOLUTE 0
#define AVSIM_POSITION_RELATIVE 1
#define AVSIM_TURN_SHORT 0
#define AVSIM_TURN_FLY_OVER 1
/* Failure kinds. */
#define AVSIM_FAILURE_ENGINE_STOP 0
#define AVSIM_FAILURE_ENGINE_DERATE 1
#define AVSIM_FAILURE_GPS_LOSS 2
#define AVSIM_FAILURE_INS 3
#define AVSIM_FAILURE_AIR_DATA 4
#define AVSIM_FAILURE_LINK_LOSS 5
#define AVSIM_FAILURE_ELECTRICAL 6
#define AVSIM_FAILURE_SUBSYSTEM_FAULT 7
/* Turbulence severities (world options). */
#define AVSIM_TURBULENCE_OFF (-1)
#define AVSIM_TURBULENCE_NONE 0
#define AVSIM_TURBULENCE_LIGHT 1
#define AVSIM_TURBULENCE_MODERATE 2
#define AVSIM_TURBULENCE_SEVERE 3

/* ---------------------------------------------------------------------------------------------
 * World
 * ------------------------------------------------------------------------------------------- */

/** A world: vehicles on one fixed-step clock. Opaque. */
typedef struct avsim_world avsim_world;

#define AVSIM_WORLD_OPTIONS_VERSION 1u
/** World options. */
typedef struct avsim_world_options {
  uint32_t version;      /**< AVSIM_WORLD_OPTIONS_VERSION */
  uint64_t seed;         /**< randomness seed (turbulence, sensor noise, random failures); 1 */
  double step_s;         /**< clock step, (0, 1] s; 0.02 */
  double wind_from_rad;  /**< direction the steady wind blows from (true) [rad]; 0 */
  double wind_speed_m_s; /**< steady wind speed [0, 100] m/s; 0 */
  int turbulence;        /**< AVSIM_TURBULENCE_*; AVSIM_TURBULENCE_OFF */
} avsim_world_options;
#define AVSIM_WORLD_OPTIONS_INIT {AVSIM_WORLD_OPTIONS_VERSION, 1u, 0.02, 0.0, 0.0, AVSIM_TURBULENCE_OFF}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_options_init(avsim_world_options* out);

#define AVSIM_VEHICLE_OPTIONS_VERSION 1u
/** A vehicle to add: an aircraft (JSBSim-format root folder + name), its avsim vehicle data file
 *  and an initial state. The strings are copied; they need only live during the call. */
typedef struct avsim_vehicle_options {
  uint32_t version;          /**< AVSIM_VEHICLE_OPTIONS_VERSION */
  const char* id;            /**< unique, not empty (seeds the vehicle's randomness) */
  const char* root_dir;      /**< folder holding aircraft/, engine/, systems/ */
  const char* aircraft;      /**< aircraft name: <root_dir>/aircraft/<name>/<name>.xml */
  const char* config_file;   /**< avsim vehicle data file (.json); NULL: built-in defaults */
  const char* init_file;     /**< JSBSim init file; when set, the six position, speed, heading and
                                  terrain fields below are not used */
  double latitude_rad;       /**< initial geodetic latitude [rad] */
  double longitude_rad;      /**< initial longitude [rad] */
  double altitude_msl_m;     /**< initial altitude above the WGS-84 ellipsoid [m] */
  double true_airspeed_m_s;  /**< initial true airspeed, > 0 [m/s] */
  double heading_rad;        /**< initial true heading [rad] */
  double terrain_elevation_m; /**< terrain height [m]; 0 */
  int return_home_on_link_loss; /**< 1: fly home and circle on link loss (default); 0: carry on */
  int glide_on_engine_failure;  /**< 1: fly the best-glide descent on engine failure (default) */
} avsim_vehicle_options;
#define AVSIM_VEHICLE_OPTIONS_INIT \
  {AVSIM_VEHICLE_OPTIONS_VERSION, NULL, NULL, NULL, NULL, NULL, 0.0, 0.0, 1000.0, 40.0, 0.0, 0.0, 1, 1}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_vehicle_options_init(avsim_vehicle_options* out);

/** Creates an empty world.
 *  @param out receives the world (NULL on failure).
 *  @param options NULL: defaults.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_VERSION, AVSIM_E_INVALID_ARGUMENT. */
AVSIM_API int avsim_world_create(avsim_world** out, const avsim_world_options* options);
/** Creates a world with every vehicle of a scenario file (JSON, data/scenarios/README.md).
 *  @param out receives the world (NULL on failure).
 *  @param scenario_file path of the .json file.
 *  @param data_dir root of aircraft/ and vehicles/; NULL: the file's own "data_dir".
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_FILE (missing or malformed, message names file and
 *          key), AVSIM_E_INVALID_ARGUMENT. */
AVSIM_API int avsim_world_create_from_scenario(avsim_world** out, const char* scenario_file,
                                               const char* data_dir);
/** Creates a world holding one vehicle (index 0): avsim_world_create + avsim_world_add_vehicle.
 *  @return as those two. */
AVSIM_API int avsim_world_create_from_aircraft(avsim_world** out,
                                               const avsim_world_options* world_options,
                                               const avsim_vehicle_options* vehicle);
/** Destroys a world and everything in it (stops its VSMs). NULL is accepted. */
AVSIM_API void avsim_world_destroy(avsim_world* world);

/** Adds a vehicle; the aircraft is loaded once per world and shared by every vehicle flying it.
 *  Its clock starts at the world's present time.
 *  @param out_index receives the new vehicle's index (may be NULL).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_VERSION, AVSIM_E_FILE (aircraft, config or init file),
 *          AVSIM_E_INVALID_ARGUMENT (id empty or in use, bad value; the message names it). */
AVSIM_API int avsim_world_add_vehicle(int* out_index, avsim_world* world,
                                      const avsim_vehicle_options* vehicle);
/** Removes vehicle `vehicle`: the vehicles after it move down one index (their ids stay) and fly
 *  on unchanged. A VSM running for it (avsim_vsm_start) is stopped first.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (no such index; nothing changed). */
AVSIM_API int avsim_world_remove_vehicle(avsim_world* world, int vehicle);
/** @param out receives the number of vehicles. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_vehicle_count(int* out, const avsim_world* world);
/** @param out receives the index of the vehicle called `id`.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (no such id). */
AVSIM_API int avsim_world_find_vehicle(int* out, const avsim_world* world, const char* id);
/** @param out receives the simulated time [s]. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_time(double* out, const avsim_world* world);
/** @param out receives the clock step [s]. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_step_size(double* out, const avsim_world* world);
/** @param out receives the scenario's run length "end_s" [s] (600 for a world not made from a
 *  scenario). @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_scenario_end_time(double* out, const avsim_world* world);

/** One clock step (every vehicle in order). @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_step(avsim_world* world);
/** Steps until the world's time >= end_s [s], as fast as possible (no step if already there).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_INVALID_ARGUMENT (end_s not finite). */
AVSIM_API int avsim_world_run_until(avsim_world* world, double end_s);

/* ---------------------------------------------------------------------------------------------
 * Vehicle state
 * ------------------------------------------------------------------------------------------- */

#define AVSIM_VEHICLE_STATE_VERSION 1u
/** A snapshot of one vehicle (truth of the flight model plus autopilot, systems and mission
 *  progress). Set `version` (AVSIM_VEHICLE_STATE_INIT) before calling avsim_vehicle_get_state. */
typedef struct avsim_vehicle_state {
  uint32_t version; /**< AVSIM_VEHICLE_STATE_VERSION, set by the caller */
  double time_s;    /**< the vehicle's simulation time [s] */
  /* position */
  double latitude_rad, longitude_rad; /**< geodetic [rad] */
  double altitude_msl_m;              /**< above the WGS-84 ellipsoid [m] */
  double altitude_agl_m;              /**< above the terrain [m] */
  /* attitude and rates */
  double roll_rad, pitch_rad, heading_rad;     /**< Euler angles, heading true [rad] */
  double roll_rate_rad_s, pitch_rate_rad_s, yaw_rate_rad_s; /**< body p, q, r [rad/s] */
  /* velocities */
  double velocity_north_m_s, velocity_east_m_s, velocity_down_m_s; /**< relative to Earth */
  double ground_speed_m_s;   /**< horizontal [m/s] */
  double climb_rate_m_s;     /**< up [m/s] */
  /* air data */
  double true_airspeed_m_s, calibrated_airspeed_m_s, equivalent_airspeed_m_s;
  double mach;
  double alpha_rad, beta_rad;
  double dynamic_pressure_pa;
  double wind_north_m_s, wind_east_m_s, wind_down_m_s; /**< air-mass velocity */
  /* engine */
  int engine_count;
  int engine_running;      /**< 1 if every engine runs */
  int engine_failed;       /**< 1 if an injected failure stopped an engine */
  double engine_power_w;   /**< shaft power, all engines [W] */
  double throttle_cmd_norm; /**< autopilot throttle demand [0, 1] */
  /* energy */
  double mass_kg;
  double fuel_kg;
  double battery_energy_j;
  double energy_fraction;  /**< fuel or battery left, fraction of the start [0, 1] */
  /* mode and systems */
  int mode;                /**< AVSIM_MODE_* */
  int gliding;             /**< 1: flying the engine-out glide */
  int returning_home;      /**< 1: flying home after a link loss */
  int link_lost;           /**< 1: command link down */
  int on_ground;           /**< 1: reached the terrain, no longer stepped */
  /* autopilot demands */
  double altitude_target_msl_m;
  double airspeed_target_tas_m_s;
  /* waypoint / loiter progress */
  int route_index;         /**< -1 if none */
  int from_waypoint, to_waypoint, next_waypoint, last_reached_waypoint;
  int waypoints_reached;   /**< count since the mission was loaded */
  int route_finished;      /**< 1: end of route, loitering at the last waypoint */
  double distance_to_go_m; /**< to the to-waypoint or loiter centre [m] */
  double cross_track_m;    /**< right of the leg positive [m] */
  int loiter_captured;
  double loiter_turns_flown;
} avsim_vehicle_state;
/* Every field but `version` starts at 0 (a designated initialiser in C, a helper in C++). */
#ifdef __cplusplus
static inline avsim_vehicle_state avsim_vehicle_state_initial_(void) {
  avsim_vehicle_state s = {};
  s.version = AVSIM_VEHICLE_STATE_VERSION;
  return s;
}
#  define AVSIM_VEHICLE_STATE_INIT avsim_vehicle_state_initial_()
#else
#  define AVSIM_VEHICLE_STATE_INIT {.version = AVSIM_VEHICLE_STATE_VERSION}
#endif

/** Fills `out` with zeros and the version. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_vehicle_state_init(avsim_vehicle_state* out);

/** Reads the state of vehicle `vehicle`.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_VERSION. */
AVSIM_API int avsim_vehicle_get_state(avsim_vehicle_state* out, const avsim_world* world,
                                      int vehicle);

/* ---------------------------------------------------------------------------------------------
 * Commands
 * ------------------------------------------------------------------------------------------- */

/** Sets the mode (AVSIM_MODE_*). Waypoint resumes the mission (AVSIM_E_STATE if none is loaded);
 *  Loiter circles the present position; FlightDirector holds the present altitude, heading, speed.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_INVALID_ARGUMENT, AVSIM_E_STATE. */
AVSIM_API int avsim_vehicle_set_mode(avsim_world* world, int vehicle, int mode);

#define AVSIM_STEERING_VERSION 1u
/** A steering (Flight Director) command: STANAG 4586 Vehicle Steering Command. A channel whose
 *  type is *_NONE keeps its present demand. */
typedef struct avsim_steering {
  uint32_t version;            /**< AVSIM_STEERING_VERSION */
  int altitude_type;           /**< AVSIM_ALTITUDE_* */
  int altitude_reference;      /**< AVSIM_ALTREF_*; WGS84 */
  double altitude_m;           /**< [m] in altitude_reference */
  double altimeter_setting_pa; /**< QNH for AVSIM_ALTREF_BARO [Pa]; 101325 */
  double vertical_speed_m_s;   /**< up [m/s] */
  int heading_type;            /**< AVSIM_HEADING_* */
  double heading_rad, course_rad; /**< true [rad] */
  double roll_rad;             /**< right wing down positive [rad] */
  double roll_rate_rad_s;      /**< roll-rate limit, 0: default [rad/s] */
  double turn_rate_rad_s;      /**< right positive [rad/s] */
  int speed_type;              /**< AVSIM_SPEED_* */
  double speed_m_s;            /**< [m/s] */
} avsim_steering;
#define AVSIM_STEERING_INIT \
  {AVSIM_STEERING_VERSION, AVSIM_ALTITUDE_NONE, AVSIM_ALTREF_WGS84, 0.0, 101325.0, 0.0, \
   AVSIM_HEADING_NONE, 0.0, 0.0, 0.0, 0.0, 0.0, AVSIM_SPEED_NONE, 0.0}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_steering_init(avsim_steering* out);
/** Flight Director command (switches to AVSIM_MODE_FLIGHT_DIRECTOR).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_VERSION, AVSIM_E_INVALID_ARGUMENT. */
AVSIM_API int avsim_vehicle_steer(avsim_world* world, int vehicle, const avsim_steering* command);

/** Follow the lead (libavsim avsim/formation.hpp): vehicle `follower` flies formation on vehicle
 *  `leader` at an offset in the leader's heading frame (behind, right, above [m]; at least 10 m
 *  from it). @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (no such vehicle),
 *  AVSIM_E_INVALID_ARGUMENT (itself, a bad offset: named in the message; counted by the world). */
AVSIM_API int avsim_world_follow(avsim_world* world, int follower, int leader, double behind_m,
                                 double right_m, double above_m);
/* Formation states (avsim::FormationState). */
#define AVSIM_FORMATION_INACTIVE 0
#define AVSIM_FORMATION_JOINING 1
#define AVSIM_FORMATION_STATION_KEEPING 2
#define AVSIM_FORMATION_LEADER_TOO_FAST 3
#define AVSIM_FORMATION_LEADER_TOO_SLOW 4
#define AVSIM_FORMATION_LEADER_LOST 5
#define AVSIM_FORMATION_INTERRUPTED 6
/** @param out_state receives AVSIM_FORMATION_* (INACTIVE when the vehicle follows nobody).
 *  @param out_error_m receives the distance to the station [m] (0 when inactive); may be NULL.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE. */
AVSIM_API int avsim_world_formation_state(int* out_state, double* out_error_m,
                                          const avsim_world* world, int follower);
/** Releases one store from `station` of a vehicle (libavsim avsim/stores.hpp); stations come from
 *  the scenario's "stores". @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (no such vehicle),
 *  AVSIM_E_STATE (no such station, or it is empty: named in the message; counted). */
AVSIM_API int avsim_world_release_store(avsim_world* world, int vehicle, int station);
/** Where a store came down (SI, radians; times are world times). */
typedef struct avsim_store_impact {
  int vehicle;            /**< carrier index (-1 if it has left the world) */
  int station;
  double release_time_s, impact_time_s;
  double latitude_rad, longitude_rad, altitude_msl_m;
  double ground_range_m;  /**< from the release point [m] */
} avsim_store_impact;
/** @param out receives the number of store impacts so far. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_store_impact_count(int* out, const avsim_world* world);
/** @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (index >= the count). */
AVSIM_API int avsim_world_get_store_impact(avsim_store_impact* out, const avsim_world* world,
                                           int index);

#define AVSIM_LOITER_VERSION 1u
/** A loiter pattern (STANAG 4586 Loiter Configuration). */
typedef struct avsim_loiter {
  uint32_t version;           /**< AVSIM_LOITER_VERSION */
  int type;                   /**< AVSIM_LOITER_CIRCULAR ... */
  double latitude_rad, longitude_rad; /**< centre [rad] */
  double radius_m;            /**< 0: the vehicle's default [m] */
  double length_m;            /**< racetrack / figure-8 length [m] */
  double bearing_rad;         /**< true direction of the long axis [rad] */
  int direction;              /**< AVSIM_LOITER_CLOCKWISE ... */
  int altitude_reference;     /**< AVSIM_ALTREF_* */
  double altitude_m;          /**< NaN: keep the present altitude [m] */
  int speed_type;             /**< AVSIM_SPEED_*; NONE keeps the present speed */
  double speed_m_s;           /**< [m/s] */
} avsim_loiter;
/* NaN is not a C99 constant expression everywhere; altitude_m defaults to 0 here and
 * avsim_loiter_init() sets NaN ("keep the present altitude"). */
#define AVSIM_LOITER_INIT \
  {AVSIM_LOITER_VERSION, AVSIM_LOITER_CIRCULAR, 0.0, 0.0, 0.0, 0.0, 0.0, \
   AVSIM_LOITER_VEHICLE_CHOSEN, AVSIM_ALTREF_WGS84, 0.0, AVSIM_SPEED_NONE, 0.0}
/** Fills `out` with the defaults (altitude_m NaN). @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_loiter_init(avsim_loiter* out);
/** Loiter command (switches to AVSIM_MODE_LOITER).
 *  @return AVSIM_OK, AVSIM_WARNING (radius raised to the minimum turn radius), AVSIM_E_NULL,
 *          AVSIM_E_RANGE, AVSIM_E_VERSION, AVSIM_E_INVALID_ARGUMENT, AVSIM_E_REFUSED (hover). */
AVSIM_API int avsim_vehicle_loiter(avsim_world* world, int vehicle, const avsim_loiter* pattern);

/* ---------------------------------------------------------------------------------------------
 * Missions
 * ------------------------------------------------------------------------------------------- */

/** One waypoint of a mission (plain data; arrays of it are passed with their element size). */
typedef struct avsim_waypoint {
  int number;                 /**< 1 .. 65535, unique in the mission */
  int position_type;          /**< AVSIM_POSITION_* */
  double latitude_rad, longitude_rad; /**< absolute position [rad] */
  double north_m, east_m;     /**< relative position from the mission origin [m] */
  int altitude_reference;     /**< AVSIM_ALTREF_* */
  double altitude_m;          /**< [m]; NaN: keep the present altitude (avsim_waypoint_init sets NaN,
                                   AVSIM_WAYPOINT_INIT 0.0: C99 has no constant NaN) */
  int speed_type;             /**< AVSIM_SPEED_* */
  double speed_m_s;           /**< 0: keep the present speed [m/s] */
  int turn_type;              /**< AVSIM_TURN_* */
  double acceptance_radius_m; /**< 0: the vehicle's default [m] */
  int next_waypoint;          /**< 0: the next in the array (the route ends after the last) */
  double loiter_time_s;       /**< > 0: loiter this long at the waypoint [s] */
  double loiter_turns;        /**< > 0: loiter this many turns at the waypoint */
  double loiter_radius_m;     /**< radius of that loiter, 0: the default [m] */
} avsim_waypoint;
#define AVSIM_WAYPOINT_INIT \
  {0, AVSIM_POSITION_ABSOLUTE, 0.0, 0.0, 0.0, 0.0, AVSIM_ALTREF_WGS84, 0.0, AVSIM_SPEED_TAS, \
   0.0, AVSIM_TURN_SHORT, 0.0, 0, 0.0, 0.0, 0.0}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_waypoint_init(avsim_waypoint* out);

#define AVSIM_MISSION_VERSION 1u
/** A mission of one route. */
typedef struct avsim_mission {
  uint32_t version;            /**< AVSIM_MISSION_VERSION */
  uint32_t waypoint_size;      /**< sizeof(avsim_waypoint) (the array's element size) */
  const char* route_name;      /**< NULL: "route" */
  double origin_latitude_rad;  /**< origin of relative positions [rad] */
  double origin_longitude_rad;
  const avsim_waypoint* waypoints; /**< waypoint_count elements */
  size_t waypoint_count;
  int start_waypoint;          /**< > 0: fly to this waypoint now (Waypoint mode); 0: only load */
} avsim_mission;
#define AVSIM_MISSION_INIT \
  {AVSIM_MISSION_VERSION, (uint32_t)sizeof(avsim_waypoint), NULL, 0.0, 0.0, NULL, 0, 0}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_mission_init(avsim_mission* out);

/** Uploads a mission to a vehicle (replacing any other), and optionally starts flying it.
 *  Nothing changes if it is refused.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_VERSION, AVSIM_E_INVALID_ARGUMENT (the
 *          message names the waypoint and slot). */
AVSIM_API int avsim_vehicle_upload_mission(avsim_world* world, int vehicle,
                                           const avsim_mission* mission);
/** Flies to waypoint `number` of the loaded mission (Waypoint mode).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle, or no such waypoint), AVSIM_E_STATE
 *          (no mission loaded). */
AVSIM_API int avsim_vehicle_goto_waypoint(avsim_world* world, int vehicle, int number);

/* Landing phases (avsim_landing_status.phase; avsim/recovery.hpp). */
#define AVSIM_LANDING_NONE 0        /**< no landing */
#define AVSIM_LANDING_POSITIONING 1 /**< flying to the entry point of the final */
#define AVSIM_LANDING_INTERCEPT 2   /**< joining the extended centreline */
#define AVSIM_LANDING_FINAL 3       /**< on the glide path */
#define AVSIM_LANDING_FLARE 4
#define AVSIM_LANDING_ROLLOUT 5     /**< on the wheels, braking */
#define AVSIM_LANDING_STOPPED 6     /**< at rest on the runway */
#define AVSIM_LANDING_GO_AROUND 7
/* Go-around reasons (avsim_landing_status.last_go_around). */
#define AVSIM_GO_AROUND_NONE 0
#define AVSIM_GO_AROUND_WAVE_OFF 1
#define AVSIM_GO_AROUND_SPEED 2
#define AVSIM_GO_AROUND_PATH 3
#define AVSIM_GO_AROUND_LATERAL 4
#define AVSIM_GO_AROUND_LONG_LANDING 5

/** Lands on runway `runway` of the vehicle's terrain (a scenario's terrain.runways): approach,
 *  glide path, flare, touchdown near the aim point, rollout braking to a stop (the vehicle file's
 *  "recovery" options).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle, or no such runway),
 *          AVSIM_E_INVALID_ARGUMENT (refused: the message says why), AVSIM_E_REFUSED (no gear). */
AVSIM_API int avsim_vehicle_land(avsim_world* world, int vehicle, const char* runway);
/** Wave-off: the landing goes around, then re-enters the approach.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_INVALID_ARGUMENT (no landing, or the
 *          wheels are down). */
AVSIM_API int avsim_vehicle_wave_off(avsim_world* world, int vehicle);

#define AVSIM_LANDING_STATUS_VERSION 1u
/** Progress of a landing (runway frame: along past the threshold, cross right of the
 *  centreline, metres). Set `version` (AVSIM_LANDING_STATUS_INIT) before reading it. */
typedef struct avsim_landing_status {
  uint32_t version;    /**< AVSIM_LANDING_STATUS_VERSION, set by the caller */
  int phase;           /**< AVSIM_LANDING_* */
  int go_arounds;      /**< go-arounds flown */
  int last_go_around;  /**< AVSIM_GO_AROUND_* */
  int touched_down;    /**< 1 once the wheels have touched */
  int stopped;         /**< 1 at rest on the runway */
  double along_m, cross_m, height_m; /**< now (height: of the wheels above the runway) */
  double aim_point_m;                /**< from the threshold */
  double touchdown_along_m, touchdown_cross_m;
  double touchdown_sink_m_s;         /**< sink rate at touchdown [m/s] */
  double stop_along_m, stop_cross_m;
} avsim_landing_status;
#ifdef __cplusplus
static inline avsim_landing_status avsim_landing_status_initial_(void) {
  avsim_landing_status s = {};
  s.version = AVSIM_LANDING_STATUS_VERSION;
  return s;
}
#  define AVSIM_LANDING_STATUS_INIT avsim_landing_status_initial_()
#else
#  define AVSIM_LANDING_STATUS_INIT {.version = AVSIM_LANDING_STATUS_VERSION}
#endif
/** Reads the landing progress of vehicle `vehicle`.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_VERSION. */
AVSIM_API int avsim_vehicle_get_landing_status(avsim_landing_status* out, const avsim_world* world,
                                               int vehicle);

/* ---------------------------------------------------------------------------------------------
 * Ground operations and launch (a parked vehicle: a scenario's "parked" start,
 * data/scenarios/README.md)
 * ------------------------------------------------------------------------------------------- */

/** Starts (running = 1) or stops (0) engine `engine` (-1: all).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle or engine), AVSIM_E_REFUSED (start of an
 *          engine stopped by a failure). */
AVSIM_API int avsim_vehicle_set_engine(avsim_world* world, int vehicle, int engine, int running);
/** Sets the wheel brakes, [0, 1] (where the aircraft has them).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_INVALID_ARGUMENT (not finite). */
AVSIM_API int avsim_vehicle_set_brakes(avsim_world* world, int vehicle, double brake_norm);
/** Launches the vehicle (AVSIM_MODE_LAUNCH): a take-off from runway `runway` of its terrain
 *  (the vehicle lined up on it, its engine running), or a catapult launch for a vehicle
 *  configured for it (`runway` NULL); then waypoint `next_waypoint` (> 0) or a hold (0).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle, runway name, waypoint),
 *          AVSIM_E_INVALID_ARGUMENT (refused: the message says why, e.g. no engine running). */
AVSIM_API int avsim_vehicle_launch(avsim_world* world, int vehicle, const char* runway,
                                   int next_waypoint);
/** Aborts a launch before rotation (throttle closed, full brakes).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_INVALID_ARGUMENT (nothing to abort). */
AVSIM_API int avsim_vehicle_abort_launch(avsim_world* world, int vehicle);
#define AVSIM_LAUNCH_NONE 0        /**< no launch commanded */
#define AVSIM_LAUNCH_GROUND_ROLL 1 /**< on the runway, accelerating */
#define AVSIM_LAUNCH_ROTATION 2    /**< nose coming up */
#define AVSIM_LAUNCH_CATAPULT 3    /**< on the rail */
#define AVSIM_LAUNCH_CLIMB_OUT 4   /**< airborne, climbing to the launch altitude */
#define AVSIM_LAUNCH_COMPLETE 5    /**< the next mode is flown */
#define AVSIM_LAUNCH_ABORTED 6     /**< aborted before rotation */
#define AVSIM_LAUNCH_FAILED 7      /**< a catapult launch that did not fly */
/** The launch phase (AVSIM_LAUNCH_*) and, if `liftoff_distance_m` is not NULL, the distance from
 *  the start to lift-off [m] (0 before it).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE. */
AVSIM_API int avsim_vehicle_launch_phase(int* out, double* liftoff_distance_m,
                                         const avsim_world* world, int vehicle);

/* ---------------------------------------------------------------------------------------------
 * Failures
 * ------------------------------------------------------------------------------------------- */

#define AVSIM_FAILURE_VERSION 1u
/** A failure to inject now. */
typedef struct avsim_failure {
  uint32_t version;  /**< AVSIM_FAILURE_VERSION */
  int kind;          /**< AVSIM_FAILURE_* */
  int engine;        /**< -1: all engines, or an engine index */
  int subsystem;     /**< AVSIM_FAILURE_SUBSYSTEM_FAULT: subsystem 0..11 (libavsim's Subsystem) */
  int health_state;  /**< AVSIM_FAILURE_SUBSYSTEM_FAULT: 1 caution .. 4 failed */
  const char* text;  /**< NULL or free text */
} avsim_failure;
#define AVSIM_FAILURE_INIT {AVSIM_FAILURE_VERSION, AVSIM_FAILURE_ENGINE_STOP, -1, 1, 4, NULL}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_failure_init(avsim_failure* out);

/** Injects a failure now (permanent until avsim_vehicle_recover()).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_VERSION, AVSIM_E_INVALID_ARGUMENT. */
AVSIM_API int avsim_vehicle_inject_failure(avsim_world* world, int vehicle,
                                           const avsim_failure* failure);
/** Ends failures of `kind` (recoverable kinds: GPS, INS, air data, link, subsystem fault).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_INVALID_ARGUMENT (unknown kind),
 *          AVSIM_E_REFUSED (the kind cannot recover). */
AVSIM_API int avsim_vehicle_recover(avsim_world* world, int vehicle, int kind);

/* ---------------------------------------------------------------------------------------------
 * FDM properties (JSBSim names and units)
 * ------------------------------------------------------------------------------------------- */

/** A resolved property: valid for the vehicle it was found on, for the life of the world. */
typedef int32_t avsim_property;

/** Resolves a property name (e.g. "fcs/throttle-cmd-norm") once; then get/set are array reads.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle, or no such property). */
AVSIM_API int avsim_property_find(avsim_property* out, const avsim_world* world, int vehicle,
                                  const char* name);
/** @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE. */
AVSIM_API int avsim_property_get(double* out, const avsim_world* world, int vehicle,
                                 avsim_property property);
/** Writes a property (takes effect at the next step; the autopilot overwrites the FCS inputs
 *  unless in Manual mode).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_INVALID_ARGUMENT (not finite, or an
 *          action it triggers fails). */
AVSIM_API int avsim_property_set(avsim_world* world, int vehicle, avsim_property property,
                                 double value);
/** Bulk read: out[i] = value of properties[i], i < count (FMI shape).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (nothing is written then). */
AVSIM_API int avsim_property_get_many(double* out, const avsim_world* world, int vehicle,
                                      const avsim_property* properties, size_t count);
/** Bulk write of values[i] to properties[i], i < count. Handles are all checked first.
 *  @return as avsim_property_set. */
AVSIM_API int avsim_property_set_many(avsim_world* world, int vehicle,
                                      const avsim_property* properties, const double* values,
                                      size_t count);

/* ---------------------------------------------------------------------------------------------
 * STANAG 4586 VSM on UDP
 * ------------------------------------------------------------------------------------------- */

#define AVSIM_VSM_OPTIONS_VERSION 1u
/** Where a VSM listens. The VSM answers each CUCS at the address it hears it from (STANAG 4586
 *  sessions); cucs_address/cucs_port are kept for compatibility and not used by this version. */
typedef struct avsim_vsm_options {
  uint32_t version;       /**< AVSIM_VSM_OPTIONS_VERSION */
  const char* bind_address; /**< local IPv4 address to bind; NULL: "0.0.0.0" */
  uint16_t bind_port;     /**< local UDP port; 4586; 0: any free port (see avsim_vsm_port) */
  const char* cucs_address; /**< not used (see above); NULL */
  uint16_t cucs_port;     /**< not used (see above); 4587 */
  uint32_t vehicle_id;    /**< STANAG 4586 Vehicle ID, not 0 or 0xFFFFFFFF; 1 */
} avsim_vsm_options;
#define AVSIM_VSM_OPTIONS_INIT {AVSIM_VSM_OPTIONS_VERSION, NULL, 4586u, NULL, 4587u, 1u}
/** Fills `out` with the defaults. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_vsm_options_init(avsim_vsm_options* out);

/** Starts a STANAG 4586 Edition 2.5 VSM (VSM ID 0x07000001) on UDP for a vehicle: discovery,
 *  authorisation (LOI 2 and 4), status, commands (#40-#46), missions, field configuration, as
 *  the avsim-vsm application serves them (docs/avsim-vsm.md). No thread is started: the VSM is
 *  serviced on the caller's thread after every step of avsim_world_step and
 *  avsim_world_run_until (so run_until with a VSM costs one socket poll per step), or by
 *  avsim_vsm_service between steps. Status rates are in wall-clock time (Unix time stamps).
 *  Several vehicles may each have a VSM (each its own port and Vehicle ID).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle), AVSIM_E_VERSION, AVSIM_E_STATE (one
 *          is already running for it), AVSIM_E_INVALID_ARGUMENT (vehicle_id 0, broadcast or used
 *          by another VSM of the world), AVSIM_E_REFUSED (the socket cannot be opened: address
 *          or port in use, named in the message), AVSIM_E_NOT_AVAILABLE (built without the VSM
 *          glue). */
AVSIM_API int avsim_vsm_start(avsim_world* world, int vehicle, const avsim_vsm_options* options);
/** Stops the vehicle's VSM and closes its socket. @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE,
 *  AVSIM_E_STATE (none running). */
AVSIM_API int avsim_vsm_stop(avsim_world* world, int vehicle);
/** Sends vehicle `vehicle` to FlightGear as native-fdm packets (FGNetFDM v24, libfdm's
 *  FLIGHTGEAR output) over UDP: one now, then after every step of avsim_world_step and
 *  avsim_world_run_until at `rate_hz` packets per simulated second (so run_until with one costs
 *  a check per step). FlightGear started with `--native-fdm=socket,in,30,,PORT,udp
 *  --fdm=external` shows it. Removing the vehicle stops it.
 *  @param address "HOST:PORT" (an IPv4 address or a host name; port 1..65535).
 *  @param rate_hz packets per simulated second, (0, 1000]; 0 means the default, 30.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE (vehicle), AVSIM_E_STATE (one already runs for
 *          it), AVSIM_E_INVALID_ARGUMENT (address or rate; the host does not resolve). */
AVSIM_API int avsim_flightgear_start(avsim_world* world, int vehicle, const char* address, double rate_hz);
/** Stops the vehicle's FlightGear output. @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE,
 *  AVSIM_E_STATE (none running). */
AVSIM_API int avsim_flightgear_stop(avsim_world* world, int vehicle);
/** @param out receives the packets the vehicle's FlightGear output has sent.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_STATE (none running). */
AVSIM_API int avsim_flightgear_packets(uint64_t* out, const avsim_world* world, int vehicle);

/** @param out receives the UDP port the vehicle's VSM is bound to (useful with bind_port 0).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_RANGE, AVSIM_E_STATE (none running). */
AVSIM_API int avsim_vsm_port(uint16_t* out, const avsim_world* world, int vehicle);
/** Services every VSM of the world now without stepping (receive, answer, send due status), for
 *  a host that pauses the simulation but keeps the link alive.
 *  @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_vsm_service(avsim_world* world);

/* ---------------------------------------------------------------------------------------------
 * DIS (IEEE 1278.1-2012 Entity State PDUs; libdis, avsim_vsm/dis_link.hpp)
 * ------------------------------------------------------------------------------------------- */

/** Starts DIS for the world: every vehicle is published as Entity State PDUs when dead reckoning
 *  says one is due (1 m, 3 deg, 5 s heartbeat), and entities received from other simulators
 *  become players of the world. Serviced on the caller's thread after every step of
 *  avsim_world_step and avsim_world_run_until, like the VSMs.
 *  @param options_json the keys of a scenario's "dis" object (docs/avsim-vsm.md), e.g.
 *         "{\"address\": \"192.168.1.255:3000\", \"exercise_id\": 2}"; NULL: the defaults
 *         (127.0.0.1:3000, exercise 1, site 1, application 1).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_STATE (already started), AVSIM_E_INVALID_ARGUMENT
 *          (bad options: the message names the key), AVSIM_E_REFUSED (socket), AVSIM_E_NOT_AVAILABLE. */
AVSIM_API int avsim_dis_start(avsim_world* world, const char* options_json);
/** Stops DIS (its players are left as they are). @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_STATE. */
AVSIM_API int avsim_dis_stop(avsim_world* world);
/** @param out_sent PDUs sent; @param out_accepted PDUs received and accepted; @param out_remote
 *  remote entities heard within the time-out (each NULL to skip).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_STATE (not started). */
AVSIM_API int avsim_dis_counts(uint64_t* out_sent, uint64_t* out_accepted, int* out_remote,
                               avsim_world* world);

/* ---------------------------------------------------------------------------------------------
 * Other players and payloads (avsim/players.hpp, avsim/payload.hpp)
 * ------------------------------------------------------------------------------------------- */

#define AVSIM_SIDE_FRIEND 0
#define AVSIM_SIDE_HOSTILE 1
#define AVSIM_SIDE_NEUTRAL 2
#define AVSIM_SIDE_UNKNOWN 3
#define AVSIM_PLAYER_GROUND_VEHICLE 0 /**< drives its route on the terrain */
#define AVSIM_PLAYER_STATIONARY 1     /**< stays at its first route point */
#define AVSIM_PLAYER_AIRCRAFT 2       /**< flies its route at the points' altitudes */

#define AVSIM_PLAYER_OPTIONS_VERSION 1u
/** Another player: a ground vehicle on a route, a stationary target or a scripted aircraft. The
 *  strings and arrays are copied; they need only live during the call. */
typedef struct avsim_player_options {
  uint32_t version;               /**< AVSIM_PLAYER_OPTIONS_VERSION */
  const char* id;                 /**< unique among players and vehicles, not empty */
  const char* identity;           /**< free text (NULL: "") */
  int side;                       /**< AVSIM_SIDE_*; AVSIM_SIDE_UNKNOWN */
  int kind;                       /**< AVSIM_PLAYER_*; AVSIM_PLAYER_GROUND_VEHICLE */
  const double* route_latitude_rad;  /**< route_count latitudes [rad] */
  const double* route_longitude_rad; /**< route_count longitudes [rad] */
  const double* route_altitude_m;    /**< route_count WGS-84 altitudes [m]; NULL: all 0 */
  int route_count;                /**< >= 1 */
  double speed_m_s;               /**< [0, 400]; 0 */
  double start_s;                 /**< waits at the first point until then [s]; 0 */
  int loop;                       /**< 1: start again after the last point; 0 */
  double height_agl_m;            /**< ground players: above the terrain [m]; 0 */
} avsim_player_options;
#define AVSIM_PLAYER_OPTIONS_INIT \
  {AVSIM_PLAYER_OPTIONS_VERSION, NULL, NULL, AVSIM_SIDE_UNKNOWN, AVSIM_PLAYER_GROUND_VEHICLE, NULL, NULL, NULL, 0, 0.0, 0.0, 0, 0.0}

#define AVSIM_PLAYER_STATE_VERSION 1u
/** Where a player is (truth). Set `version` before calling avsim_world_get_player_state. */
typedef struct avsim_player_state {
  uint32_t version;              /**< AVSIM_PLAYER_STATE_VERSION, set by the caller */
  double latitude_rad, longitude_rad; /**< geodetic [rad] */
  double altitude_m;             /**< WGS-84 [m] */
  double heading_rad;            /**< direction of motion, true [rad] */
  double speed_m_s;              /**< [m/s] */
  int side, kind;                /**< AVSIM_SIDE_*, AVSIM_PLAYER_* */
  int finished;                  /**< 1: reached its last point */
} avsim_player_state;
#define AVSIM_PLAYER_STATE_INIT {AVSIM_PLAYER_STATE_VERSION, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0}

/** Adds a player (stepped before the vehicles, each world step).
 *  @param out_index receives its index (may be NULL).
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_VERSION, AVSIM_E_INVALID_ARGUMENT (bad value or an id
 *          in use; the message names it). */
AVSIM_API int avsim_world_add_player(int* out_index, avsim_world* world,
                                     const avsim_player_options* player);
/** @param out receives the number of players. @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_world_player_count(int* out, const avsim_world* world);
/** @param out receives player `player`'s state.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_VERSION, AVSIM_E_RANGE. */
AVSIM_API int avsim_world_get_player_state(avsim_player_state* out, const avsim_world* world,
                                           int player);

/* Payload operating modes (STANAG 4586 #201 order) and pointing modes. */
#define AVSIM_GIMBAL_STOWED 0
#define AVSIM_GIMBAL_OFF 1
#define AVSIM_GIMBAL_CAGED 2
#define AVSIM_GIMBAL_INITIALISING 3
#define AVSIM_GIMBAL_STANDBY 4
#define AVSIM_GIMBAL_ACTIVE 5
#define AVSIM_GIMBAL_CALIBRATING 6
#define AVSIM_POINTING_NONE 0           /**< keep the angles */
#define AVSIM_POINTING_ANGLE 1          /**< gimbal angles relative to the vehicle */
#define AVSIM_POINTING_SLEW 2           /**< slew rates relative to the vehicle */
#define AVSIM_POINTING_SLEW_INERTIAL 3  /**< slew rates in the local level frame (stabilised) */
#define AVSIM_POINTING_STARE 4          /**< lat/long slaved: stare at a point */
#define AVSIM_POINTING_TRACK 5          /**< target slaved: track a player or vehicle by id */
/* Why a payload command was refused (out_result of avsim_vehicle_command_payload). */
#define AVSIM_PAYLOAD_ACCEPTED 0
#define AVSIM_PAYLOAD_NO_SUCH_STATION 1
#define AVSIM_PAYLOAD_OUTSIDE_FIELD_OF_REGARD 2
#define AVSIM_PAYLOAD_UNKNOWN_TARGET 3
#define AVSIM_PAYLOAD_INVALID_VALUE 4
#define AVSIM_PAYLOAD_NOT_AVAILABLE 5

#define AVSIM_PAYLOAD_COMMAND_VERSION 1u
/** A payload command: applied whole or refused whole. -1 / NaN: not given. */
typedef struct avsim_payload_command {
  uint32_t version;              /**< AVSIM_PAYLOAD_COMMAND_VERSION */
  int station;                   /**< payload station; 1 */
  int mode;                      /**< AVSIM_GIMBAL_*, or -1 */
  int pointing;                  /**< AVSIM_POINTING_*, or -1 */
  double azimuth_rad, elevation_rad;              /**< ANGLE (elevation up positive) [rad] */
  double azimuth_rate_rad_s, elevation_rate_rad_s; /**< SLEW, SLEW_INERTIAL [rad/s] */
  double latitude_rad, longitude_rad;             /**< STARE point [rad] */
  double altitude_m;             /**< STARE point WGS-84 [m]; NaN: the terrain there */
  const char* target_id;         /**< TRACK: player or vehicle id (copied) */
  double eo_hfov_rad, ir_hfov_rad; /**< zoom: horizontal FOV [rad], or NaN */
  int laser;                     /**< 1 fire, 0 stop the rangefinder, -1 unchanged */
} avsim_payload_command;
/** Fills `out` with the defaults (station 1, nothing set). @return AVSIM_OK, AVSIM_E_NULL. */
AVSIM_API int avsim_payload_command_init(avsim_payload_command* out);

#define AVSIM_PAYLOAD_STATE_VERSION 1u
/** A payload's state after the last step (what STANAG #302 reports). */
typedef struct avsim_payload_state {
  uint32_t version;              /**< AVSIM_PAYLOAD_STATE_VERSION, set by the caller */
  int mode, pointing;            /**< AVSIM_GIMBAL_*, AVSIM_POINTING_* */
  double azimuth_rad, elevation_rad;  /**< actual gimbal angles [rad] */
  double hfov_rad, vfov_rad;     /**< output image FOV [rad] */
  int image_valid;               /**< 1: the image centre is valid */
  double image_latitude_rad, image_longitude_rad, image_altitude_m; /**< LOS on the terrain */
  double slant_range_m;          /**< [m] */
  double laser_range_m;          /**< rangefinder range [m] (0: not firing or no return) */
  double pointing_error_rad;     /**< demanded vs actual LOS [rad] */
  int outside_field_of_regard;   /**< 1: the demand is beyond the gimbal limits */
  int obstructed;                /**< 1: the airframe blocks the LOS */
  uint32_t accepted_commands, refused_commands;
} avsim_payload_state;
#define AVSIM_PAYLOAD_STATE_INIT \
  {AVSIM_PAYLOAD_STATE_VERSION, 0, 0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0u, 0u}

/** Commands a vehicle's payload.
 *  @param out_result receives AVSIM_PAYLOAD_* (may be NULL).
 *  @return AVSIM_OK (accepted), AVSIM_E_REFUSED (refused; out_result and the message say why:
 *          no such station, outside the field of regard, unknown target, ...), AVSIM_E_NULL,
 *          AVSIM_E_VERSION, AVSIM_E_RANGE (vehicle). */
AVSIM_API int avsim_vehicle_command_payload(int* out_result, avsim_world* world, int vehicle,
                                            const avsim_payload_command* command);
/** @param out receives the state of the payload at `station`.
 *  @return AVSIM_OK, AVSIM_E_NULL, AVSIM_E_VERSION, AVSIM_E_RANGE (vehicle or station). */
AVSIM_API int avsim_vehicle_get_payload_state(avsim_payload_state* out, const avsim_world* world,
                                              int vehicle, int station);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* AVSIM_AVSIM_H */
