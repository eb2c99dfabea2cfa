#!/usr/bin/python3
"""Mission scripting with avsim.sim: build a mission in Python (a survey box with a payload
action and a loiter), upload it to a tactical_uav, fly it faster than real time, fail the engine
at a scheduled time, and plot the track and the altitude to a PNG (matplotlib, Agg backend).

The vehicle glides home after the engine stops (best-glide speed, course to the start point).
The script checks the flight and exits 1 if something is off, so it doubles as a test.

    examples/python/mission_engine_failure.py --data data --out track.png
(PYTHONPATH must reach the avsim package: a venv where it is pip-installed, or
build/bindings/python/package.)
"""
import argparse
import os
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from avsim import fdm, sim  # noqa: E402


# The data folder: AVSIM_DATA_DIR, else the repository's data/ next to this script, so the
# example runs from any folder.
DEFAULT_DATA = pathlib.Path(os.environ.get("AVSIM_DATA_DIR") or pathlib.Path(__file__).resolve().parents[2] / "data")

def build_mission(lat0_rad, lon0_rad):
    """A 1.8 km x 1.2 km box north-east of the start, flown clockwise; a photo at waypoint 2,
    one loiter turn at waypoint 3."""
    photo = sim.WaypointAction.make_command(sim.WaypointActionType.Payload, target_id=1,
                                            command=1, text="photo")
    loiter = sim.WaypointAction.make_loiter(turns=1.0, pattern=sim.LoiterPattern(radius_m=300.0))
    wps = [
        sim.Waypoint.relative(1, north_m=1800.0, east_m=0.0, altitude_m=1100.0, speed_m_s=42.0),
        sim.Waypoint.relative(2, 1800.0, 1200.0, altitude_m=1100.0, speed_m_s=42.0,
                              turn_type=sim.TurnType.FlyOver),
        sim.Waypoint.relative(3, 0.0, 1200.0, altitude_m=1050.0, speed_m_s=40.0),
        sim.Waypoint.relative(4, 0.0, 0.0, altitude_m=1050.0, speed_m_s=42.0),
    ]
    wps[1].add_action(photo)
    wps[2].add_action(loiter)
    wps[3].next_waypoint = 1  # fly the box again
    return sim.Mission(origin_latitude_rad=lat0_rad, origin_longitude_rad=lon0_rad,
                       routes=[sim.Route(name="box", waypoints=wps)])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=pathlib.Path, default=DEFAULT_DATA,
                    help="avsim data folder (aircraft/, vehicles/)")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("mission_track.png"))
    ap.add_argument("--fail-at", type=float, default=200.0, help="engine failure time [s]")
    ap.add_argument("--end", type=float, default=290.0, help="end of the run [s]")
    a = ap.parse_args()

    setup = sim.VehicleSetup()
    setup.id = "uav-py"
    setup.aircraft = fdm.AircraftDefinition.load(a.data, "tactical_uav")
    setup.config = sim.load_vehicle_config(a.data / "vehicles" / "tactical_uav.json")
    setup.initial = fdm.load_initial_conditions(a.data / "aircraft" / "tactical_uav" / "cruise.xml")
    world = sim.World(sim.WorldOptions())
    world.add_vehicle(setup)
    uav = world.vehicle(0)
    lat0, lon0 = uav.vehicle.truth.latitude_geod_rad, uav.vehicle.truth.longitude_rad

    mission = build_mission(lat0, lon0)
    uav.vehicle.set_mission(mission)
    uav.vehicle.command_waypoint(1)
    world.schedule_failure(0, sim.ScheduledFailure(kind=sim.FailureKind.EngineStop,
                                                   start_s=a.fail_at))
    (traj,) = world.record(a.end, every_s=1.0)
    c = sim.trajectory_columns(traj)
    north, east = sim.local_north_east_m(traj, lat0, lon0)
    t = c["time_s"]
    before, after = t < a.fail_at, t > a.fail_at + 5.0

    # ---- checks on the numbers
    problems = []
    reached = uav.vehicle.navigation_status.waypoints_reached
    if reached < 3:
        problems.append(f"only {reached} waypoints reached (3 expected before the failure)")
    events = uav.vehicle.take_action_events()
    if not any(e.waypoint == 2 and e.action.text == "photo" for e in events):
        problems.append("the photo action at waypoint 2 never came due")
    alt = c["altitude_msl_m"]
    if not (1050.0 - 40.0 < alt[before & (t > 100.0)].min()):
        problems.append(f"altitude dipped to {alt[before & (t > 100.0)].min():.0f} m before the failure")
    if c["engine_running"][before].min() != 1.0 or c["engine_running"][after].max() != 0.0:
        problems.append("engine_running does not drop at the failure time")
    sink_m_s = -c["climb_rate_m_s"][after].mean()
    if not 1.0 < sink_m_s < 12.0:
        problems.append(f"mean sink rate after the failure {sink_m_s:.2f} m/s (1..12 expected)")
    if not uav.systems.gliding:
        problems.append("the vehicle is not gliding after the engine failure")
    home_before = math.hypot(north[after][0], east[after][0])
    home_end = math.hypot(north[-1], east[-1])
    if not home_end < home_before + 200.0:
        problems.append(f"the glide does not head home ({home_before:.0f} m -> {home_end:.0f} m)")

    # ---- plot
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 5))
    ax1.plot(east[before], north[before], "b-", label="engine running")
    ax1.plot(east[~before], north[~before], "r-", label="engine failed (glide)")
    for w in mission.routes[0].waypoints:
        ax1.plot(w.east_m, w.north_m, "ks")
        ax1.annotate(str(w.number), (w.east_m, w.north_m), textcoords="offset points",
                     xytext=(5, 5))
    ax1.set_xlabel("east [m]")
    ax1.set_ylabel("north [m]")
    ax1.set_aspect("equal")
    ax1.legend(loc="lower right")
    ax1.set_title("track")
    ax2.plot(t, alt, "k-")
    ax2.axvline(a.fail_at, color="r", ls="--", label="engine failure")
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("altitude WGS-84 [m]")
    ax2.legend()
    ax2.set_title("altitude")
    fig.tight_layout()
    fig.savefig(a.out, dpi=80)
    if not a.out.is_file() or a.out.stat().st_size < 10000:
        problems.append(f"{a.out} was not written")

    print(f"mission_engine_failure: {reached} waypoints reached, {len(events)} action event(s), "
          f"engine failed at {a.fail_at:.0f} s, mean sink {sink_m_s:.2f} m/s, distance home "
          f"{home_before:.0f} m -> {home_end:.0f} m, altitude {alt[-1]:.0f} m at {t[-1]:.0f} s; "
          f"plot: {a.out}")
    for p in problems:
        print("mission_engine_failure: FAILED:", p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
