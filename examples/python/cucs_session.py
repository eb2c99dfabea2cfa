#!/usr/bin/python3
"""A STANAG 4586 CUCS in Python (avsim.vsm) against a running avsim-vsm.

Starts avsim-vsm as a subprocess on a free loopback port (or talks to --vsm ADDRESS:PORT),
discovers the vehicle, requests LOI 2 + 4 (monitor and control), asks for the LOI 4 field
configuration, uploads a mission (four absolute waypoints around the vehicle), flies it in
Waypoint mode, downloads it back and compares, configures and enters a loiter, injects an engine
failure through avsim-vsm's test-panel termination modes and waits for the subsystem alert.
Prints the telemetry and checks the numbers (exit 1 if something is off).

    examples/python/cucs_session.py --avsim-vsm build/apps/avsim-vsm/avsim-vsm --data data
"""
import argparse
import math
import os
import pathlib
import re
import subprocess
import sys

from avsim import vsm

R_EARTH_M = 6371000.0


# The data folder: AVSIM_DATA_DIR, else the repository's data/ next to this script, so the
# example runs from any folder.
DEFAULT_DATA = pathlib.Path(os.environ.get("AVSIM_DATA_DIR") or pathlib.Path(__file__).resolve().parents[2] / "data")
_BUILT_VSM = pathlib.Path(__file__).resolve().parents[2] / "build" / "apps" / "avsim-vsm" / "avsim-vsm"
DEFAULT_VSM = (pathlib.Path(os.environ["AVSIM_VSM_EXE"]) if os.environ.get("AVSIM_VSM_EXE")
               else _BUILT_VSM if _BUILT_VSM.exists() else None)

def offset(lat_rad, lon_rad, north_m, east_m):
    return (lat_rad + north_m / R_EARTH_M,
            lon_rad + east_m / (R_EARTH_M * math.cos(lat_rad)))


def distance_m(lat1, lon1, lat2, lon2):
    return math.hypot((lat2 - lat1) * R_EARTH_M, (lon2 - lon1) * R_EARTH_M * math.cos(lat1))


class Checks:
    def __init__(self):
        self.failed = []

    def __call__(self, ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            self.failed.append(what)


def start_vsm(exe, data):
    p = subprocess.Popen([str(exe), str(data / "scenarios" / "default.json"), "--port=0",
                          "--listen=127.0.0.1", "--speed=20", "--quiet", "--wall-limit=60"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = p.stdout.readline()
    m = re.search(r"listening on ([0-9.]+:[0-9]+)", line)
    if not m:
        p.kill()
        sys.exit(f"cucs_session: avsim-vsm did not say where it listens: {line!r}")
    return p, m.group(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--avsim-vsm", type=pathlib.Path, default=DEFAULT_VSM,
                    help="the avsim-vsm executable to start (default: AVSIM_VSM_EXE, else the build tree's)")
    ap.add_argument("--vsm", help="address:port of a VSM already running (instead)")
    ap.add_argument("--data", type=pathlib.Path, default=DEFAULT_DATA)
    a = ap.parse_args()
    if not a.vsm and not a.avsim_vsm:
        ap.error("give --avsim-vsm EXE or --vsm ADDRESS:PORT")
    proc = None
    address = a.vsm
    if not address:
        proc, address = start_vsm(a.avsim_vsm, a.data)
    check = Checks()
    try:
        run(vsm.CucsClient(address, cucs_id=0x0700FF42, bind_address="127.0.0.1"), check)
    finally:
        if proc:
            proc.terminate()
            proc.wait(timeout=10)
    print(f"cucs_session: {len(check.failed)} check(s) failed" if check.failed
          else "cucs_session: all checks passed")
    return 1 if check.failed else 0


def run(cucs, check):
    print(f"CUCS 0x{cucs.cucs_id:08X} on port {cucs.local_port}")
    cucs.discover()
    check(cucs.wait_for(lambda: len(cucs.vehicle_ids()) > 0, 10.0), "a vehicle answers discovery (#20)")
    vid = cucs.vehicle_ids()[0]
    ident = cucs.identity(vid)
    print(f"vehicle 0x{vid:08X} tail '{ident.tail_number}' VSM 0x{ident.vsm_id:08X}")

    cucs.request_loi(vid, [2, 4])
    check(cucs.wait_for(lambda: cucs.in_control(vid), 10.0), "LOI 2+4 granted, in control (#21)")
    cucs.request_field_configuration(vid, vsm.FieldConfigurationRequestType.Loi4)
    check(cucs.wait_for(lambda: any(isinstance(x, vsm.FieldConfigurationCommand)
                                    for x in cucs.field_configuration(vid)), 10.0),
          "LOI 4 field configuration answered (#1300-#1303)")
    alt_field = [x for x in cucs.field_configuration(vid)
                 if isinstance(x, vsm.FieldConfigurationDoubleResponse)
                 and (x.requested_message, x.requested_field) == (43, 5)]
    check(bool(alt_field) and alt_field[0].min == 100.0 and alt_field[0].max == 4500.0,
          "#43 commanded altitude limits 100..4500 m")

    check(cucs.wait_for(lambda: cucs.inertial_states(vid) is not None, 10.0), "#101 received")
    s = cucs.inertial_states(vid)
    print(f"#101: lat {math.degrees(s.latitude_rad):.5f} lon {math.degrees(s.longitude_rad):.5f} "
          f"alt {s.altitude_m:.1f} m heading {math.degrees(s.heading_rad):.1f} deg")
    check(900.0 < s.altitude_m < 1200.0, f"altitude {s.altitude_m:.0f} m in 900..1200")

    # A box of absolute waypoints 1.5 km around the present position.
    lat, lon = s.latitude_rad, s.longitude_rad
    items = [vsm.AvRoute(initial_waypoint_number=1, route_id="PYBOX",
                         route_type=vsm.RouteType.Flight)]
    corners = [(1500.0, 0.0), (1500.0, 1500.0), (0.0, 1500.0), (0.0, 0.0)]
    for i, (n, e) in enumerate(corners, start=1):
        wlat, wlon = offset(lat, lon, n, e)
        items.append(vsm.PositionWaypoint(
            waypoint_number=i, latitude_rad=wlat, longitude_rad=wlon, altitude_m=1080.0,
            altitude_type=vsm.AltitudeType.Wgs84, speed_m_s=42.0, speed_type=vsm.WaypointSpeedType.True_,
            next_waypoint=i % 4 + 1))
    items.append(vsm.LoiterWaypoint(waypoint_number=3, loiter_time_s=30.0, radius_m=400.0,
                                    loiter_type=vsm.LoiterType.Circular,
                                    direction=vsm.LoiterDirection.Clockwise))
    mission = vsm.Mission("PYBOX", items)
    cucs.upload_mission(vid, mission)
    check(cucs.wait_for(lambda: cucs.upload_complete(vid), 10.0), "mission upload complete (#900)")

    cucs.set_mode(vid, vsm.FlightPathControlMode.Waypoint)
    cucs.steer(vid, vsm.VehicleSteeringCommand(commanded_waypoint_number=1))
    check(cucs.wait_for(lambda: cucs.operating_mode(vid) == vsm.FlightPathControlMode.Waypoint, 10.0),
          "Waypoint mode reported (#106)")
    wlat, wlon = offset(lat, lon, 1500.0, 0.0)

    def to_uploaded_wp1():
        w = cucs.waypoint_states(vid)  # the first #110 may still be about the scenario's mission
        return (w is not None and w.to.waypoint_number == 1
                and distance_m(w.to.latitude_rad, w.to.longitude_rad, wlat, wlon) < 1.0)
    check(cucs.wait_for(to_uploaded_wp1, 10.0),
          "#110: flying to the uploaded waypoint 1 (position within 1 m)")
    to = cucs.waypoint_states(vid).to
    check(abs(to.altitude_m - 1080.0) < 0.5 and abs(to.speed_m_s - 42.0) < 0.5,
          f"#110 to-waypoint altitude {to.altitude_m:.1f} m, speed {to.speed_m_s:.1f} m/s")
    # At speed x20, 1.5 km at 42 m/s takes about 2 s of wall time.
    check(cucs.wait_for(lambda: cucs.waypoint_states(vid).to.waypoint_number == 2, 15.0),
          "waypoint 1 reached, flying to 2")
    s = cucs.inertial_states(vid)
    d1 = distance_m(s.latitude_rad, s.longitude_rad, wlat, wlon)
    print(f"#101 after waypoint 1: {d1:.0f} m from it, alt {s.altitude_m:.1f} m")
    check(d1 < 600.0, f"the vehicle is near waypoint 1 ({d1:.0f} m)")

    cucs.download_mission(vid)
    check(cucs.wait_for(lambda: cucs.download_complete(vid), 10.0), "mission download complete")
    check(cucs.downloaded(vid) == mission, "downloaded mission equals the uploaded one")

    cucs.configure_loiter(vid, vsm.LoiterConfiguration(
        loiter_type=vsm.LoiterType.Circular, radius_m=500.0, direction=vsm.LoiterDirection.Clockwise,
        altitude_m=1150.0, altitude_type=vsm.AltitudeType.Wgs84, speed_m_s=40.0,
        speed_type=vsm.SpeedType.True_))
    cucs.set_mode(vid, vsm.FlightPathControlMode.Loiter)
    check(cucs.wait_for(lambda: cucs.operating_mode(vid) == vsm.FlightPathControlMode.Loiter, 10.0),
          "Loiter mode reported (#106)")
    check(cucs.wait_for(lambda: cucs.operating_states(vid) is not None
                        and abs(cucs.operating_states(vid).commanded_altitude_m - 1150.0) < 1.0, 10.0),
          "#104 commanded altitude 1150 m")

    # avsim-vsm test panel: #46 Reset with mode 100 + kind injects a failure (0 = EngineStop).
    cucs.flight_termination(vid, vsm.FlightTerminationState.Reset, mode=100)
    check(cucs.wait_for(lambda: any(al.subsystem_id == vsm.SubsystemId.Engine
                                    and int(al.priority) >= int(vsm.SubsystemState.Warning)
                                    for al in cucs.alerts(vid)), 10.0),
          "engine failure alert (#1100)")
    for al in cucs.alerts(vid):
        print(f"#1100: {al.subsystem_id} {al.priority} '{al.text}'")
    check(cucs.wait_for(lambda: cucs.engine_states(vid) is not None and
                        cucs.engine_states(vid).engine_status == vsm.EngineStatus.Stopped, 10.0),
          "#105 engine stopped")
    print(f"messages received: #101 x{cucs.message_count(vid, 101)}, "
          f"#110 x{cucs.message_count(vid, 110)}, #1100 x{cucs.message_count(vid, 1100)}")


if __name__ == "__main__":
    sys.exit(main())
