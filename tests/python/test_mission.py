"""avsim.sim mission scripting: build missions, upload them, command modes, steering and loiters,
inject failures now and at a scheduled time, engine/lights/termination, errors as exceptions."""
import math
import threading

import numpy as np
import pytest

from avsim import fdm, sim

DEG = math.pi / 180.0
COL = {name: i for i, name in enumerate(sim.TRAJECTORY_COLUMNS)}


def cruise_setup(data_dir, vehicle_id="uav-t"):
    """tactical_uav at 47 N 8 E, 1000 m, 41.7 m/s heading north (cruise.xml)."""
    s = sim.VehicleSetup()
    s.id = vehicle_id
    s.aircraft = fdm.AircraftDefinition.load(data_dir, "tactical_uav")
    s.config = sim.load_vehicle_config(data_dir / "vehicles" / "tactical_uav.json")
    s.initial = fdm.load_initial_conditions(data_dir / "aircraft" / "tactical_uav" / "cruise.xml")
    return s


def fresh_world(data_dir, n=1):
    w = sim.World(sim.WorldOptions())
    for i in range(n):
        w.add_vehicle(cruise_setup(data_dir, f"uav-{i}"))
    return w


def triangle_mission(lat0, lon0):
    m = sim.Mission(origin_latitude_rad=lat0, origin_longitude_rad=lon0)
    r = sim.Route(name="triangle")
    r.add_waypoint(sim.Waypoint.relative(1, north_m=2000.0, east_m=0.0, altitude_m=1050.0,
                                         speed_m_s=40.0))
    w2 = sim.Waypoint.relative(2, 2000.0, 1500.0, altitude_m=1100.0, speed_m_s=44.0,
                               turn_type=sim.TurnType.FlyOver)
    w2.add_action(sim.WaypointAction.make_command(sim.WaypointActionType.Airframe, target_id=5,
                                                  command=1, text="landing light"))
    r.add_waypoint(w2)
    # waypoint 3 is absolute: 1500 m east of the origin
    lon3 = lon0 + 1500.0 / (6371000.0 * math.cos(lat0))
    w3 = sim.Waypoint.absolute(3, lat0, lon3, altitude_m=1000.0, speed_m_s=40.0)
    w3.add_action(sim.WaypointAction.make_command(sim.WaypointActionType.Payload, target_id=1,
                                                  command=7, value=2.5, text="photo"))
    r.add_waypoint(w3)
    m.add_route(r)
    return m


def test_struct_keyword_construction_and_unknown_field():
    w = sim.Waypoint(number=4, position_type=sim.PositionType.Relative, north_m=10.0, east_m=-5.0)
    assert (w.number, w.north_m, w.east_m) == (4, 10.0, -5.0)
    assert math.isnan(w.altitude_m)  # default: keep the present altitude
    assert "number=4" in repr(w)
    with pytest.raises(AttributeError, match="no field 'nrth_m'"):
        sim.Waypoint(nrth_m=1.0)
    with pytest.raises(TypeError):
        sim.Waypoint(number="one")


def test_mission_lists_are_copies_and_add_methods_append():
    m = triangle_mission(47.0 * DEG, 8.0 * DEG)
    assert len(m.routes) == 1 and len(m.routes[0].waypoints) == 3
    assert m.waypoint(2).turn_type == sim.TurnType.FlyOver
    assert m.waypoint(2).actions[0].text == "landing light"
    assert m.waypoint(9) is None
    assert m.validate() == ""
    bad = triangle_mission(47.0 * DEG, 8.0 * DEG)
    r = bad.routes[0]
    r.add_waypoint(sim.Waypoint.relative(1, 0.0, 0.0))  # duplicate number 1
    bad.routes = [r]
    assert "1" in bad.validate()


def test_uploaded_mission_is_flown_in_order_with_altitudes_and_actions(data_dir):
    w = fresh_world(data_dir)
    sv = w.vehicle(0)
    v = sv.vehicle
    m = triangle_mission(v.truth.latitude_geod_rad, v.truth.longitude_rad)
    assert v.set_mission(m) == sim.CommandResult.Accepted
    assert v.mode == sim.FlightMode.FlightDirector  # loading does not change the mode
    assert v.command_mode(sim.FlightMode.Waypoint) == sim.CommandResult.Accepted  # starts wp 1
    assert v.mission.waypoint(3).latitude_rad == pytest.approx(m.waypoint(3).latitude_rad)
    (traj,) = w.record(240.0, every_s=0.5)
    to = traj[:, COL["to_waypoint"]].astype(int)
    # waypoints flown in order 1 -> 2 -> 3
    order = [int(x) for i, x in enumerate(to) if x != 0 and (i == 0 or x != to[i - 1])]
    assert order[:3] == [1, 2, 3], f"to-waypoint sequence {order}"
    ns = v.navigation_status
    assert ns.waypoints_reached >= 3 and ns.last_reached_waypoint == 3
    # altitude when waypoint 2 is reached (to_waypoint switches 2 -> 3): 1100 m within 40 m
    i23 = int(np.argmax((to[:-1] == 2) & (to[1:] == 3)))
    assert traj[i23, COL["altitude_msl_m"]] == pytest.approx(1100.0, abs=40.0)
    # the vehicle ends near waypoint 3 (it circles the last waypoint): within 1 km of it
    north, east = sim.local_north_east_m(traj, m.origin_latitude_rad, m.origin_longitude_rad)
    assert math.hypot(north[-1] - 0.0, east[-1] - 1500.0) < 1000.0
    # actions came due at their waypoints, with their values
    events = v.take_action_events()
    kinds = [(e.waypoint, e.action.type) for e in events]
    assert (2, sim.WaypointActionType.Airframe) in kinds
    assert (3, sim.WaypointActionType.Payload) in kinds
    photo = [e for e in events if e.waypoint == 3][0]
    assert (photo.action.target_id, photo.action.command, photo.action.value) == (1, 7, 2.5)
    assert v.take_action_events() == []  # taken


def test_loiter_action_circles_its_waypoint(data_dir):
    w = fresh_world(data_dir)
    v = w.vehicle(0).vehicle
    lat0, lon0 = v.truth.latitude_geod_rad, v.truth.longitude_rad
    m = sim.Mission(origin_latitude_rad=lat0, origin_longitude_rad=lon0)
    wp = sim.Waypoint.relative(1, 1500.0, 0.0, altitude_m=1000.0, speed_m_s=40.0)
    wp.add_action(sim.WaypointAction.make_loiter(
        time_s=0.0, turns=0.0, pattern=sim.LoiterPattern(radius_m=350.0,
                                                         direction=sim.LoiterDirection.Clockwise)))
    m.routes = [sim.Route(name="one", waypoints=[wp])]
    v.set_mission(m)
    v.command_waypoint(1)
    assert v.mode == sim.FlightMode.Waypoint
    (traj,) = w.record(200.0, every_s=1.0)
    ns = v.navigation_status
    assert ns.in_waypoint_action and ns.loiter_captured and ns.loiter_clockwise
    north, east = sim.local_north_east_m(traj[-60:], lat0, lon0)
    dist = np.hypot(north - 1500.0, east)
    assert dist.mean() == pytest.approx(350.0, rel=0.15), f"mean radius {dist.mean():.0f} m"


@pytest.mark.parametrize("shape", ["Circular", "Racetrack", "Figure8"])
def test_loiter_patterns(data_dir, shape):
    w = fresh_world(data_dir)
    v = w.vehicle(0).vehicle
    lat0, lon0 = v.truth.latitude_geod_rad, v.truth.longitude_rad
    p = sim.LoiterPattern(type=getattr(sim.LoiterType, shape), latitude_rad=lat0 + 1500.0 / 6371000.0,
                          longitude_rad=lon0, radius_m=300.0, length_m=1200.0, bearing_rad=0.0,
                          direction=sim.LoiterDirection.Clockwise, altitude_m=1050.0)
    assert v.command_loiter(p) in (sim.CommandResult.Accepted, sim.CommandResult.LimitedByEnvelope)
    assert v.mode == sim.FlightMode.Loiter
    (traj,) = w.record(420.0, every_s=1.0)
    assert v.navigation_status.loiter.type == getattr(sim.LoiterType, shape)
    assert v.navigation_status.loiter_captured
    north, east = sim.local_north_east_m(traj[-180:], lat0, lon0)
    north = north - 1500.0
    r = v.navigation_status.loiter.radius_m
    if shape == "Circular":
        assert np.hypot(north, east).mean() == pytest.approx(r, rel=0.15)
    else:  # long axis north-south: extent along it about length/2 + radius (+-25 %)
        half = 0.5 * v.navigation_status.loiter.length_m + r
        assert np.abs(north).max() == pytest.approx(half, rel=0.25), f"{shape} north extent"
        assert np.abs(east).max() < half, f"{shape} east extent {np.abs(east).max():.0f} m"
    assert traj[-60:, COL["altitude_msl_m"]].mean() == pytest.approx(1050.0, abs=25.0)


def test_steering_commands_of_every_type(data_dir):
    w = fresh_world(data_dir, n=5)
    vs = [w.vehicle(i).vehicle for i in range(5)]
    FD, H, A, S = (sim.FlightDirectorCommand, sim.HeadingCommandType, sim.AltitudeCommandType,
                   sim.SpeedType)
    vs[0].command_flight_director(FD(heading_type=H.Heading, heading_rad=90.0 * DEG,
                                     speed_type=S.TrueAirspeed, speed_m_s=45.0))
    vs[1].command_flight_director(FD(heading_type=H.TurnRate, turn_rate_rad_s=3.0 * DEG))
    vs[2].command_flight_director(FD(heading_type=H.Roll, roll_rad=-15.0 * DEG))
    vs[3].command_flight_director(FD(altitude_type=A.VerticalSpeed, vertical_speed_m_s=2.0))
    vs[4].command_flight_director(FD(altitude_type=A.RateLimitedAltitude, altitude_m=1060.0,
                                     vertical_speed_m_s=1.0, heading_type=H.Course,
                                     course_rad=45.0 * DEG, speed_type=S.IndicatedAirspeed,
                                     speed_m_s=38.0))
    assert vs[4].flight_director_command.course_rad == pytest.approx(45.0 * DEG)
    w.run_until(60.0)
    t = [v.truth for v in vs]
    assert math.remainder(t[0].psi_rad - 90.0 * DEG, 2 * math.pi) == pytest.approx(0.0, abs=3 * DEG)
    assert t[0].true_airspeed_m_s == pytest.approx(45.0, abs=1.5)
    assert t[1].body_rates_rad_s[2] > 0.0  # turning right
    assert t[2].phi_rad == pytest.approx(-15.0 * DEG, abs=2.0 * DEG)
    assert -t[3].velocity_ned_m_s[2] == pytest.approx(2.0, abs=0.5)
    # rate-limited: +60 m at 1 m/s takes 60 s: still short of 1060 m after 30 s of climb
    assert t[4].altitude_msl_m == pytest.approx(1060.0, abs=15.0)
    track = math.atan2(t[4].velocity_ned_m_s[1], t[4].velocity_ned_m_s[0])
    assert math.remainder(track - 45.0 * DEG, 2 * math.pi) == pytest.approx(0.0, abs=4 * DEG)
    assert t[4].calibrated_airspeed_m_s == pytest.approx(38.0, abs=1.5)


def test_refused_commands_raise_command_error_with_the_reason(data_dir):
    w = fresh_world(data_dir)
    v = w.vehicle(0).vehicle
    with pytest.raises(sim.CommandError, match="NoMission"):
        v.command_mode(sim.FlightMode.Waypoint)
    v.set_mission(triangle_mission(v.truth.latitude_geod_rad, v.truth.longitude_rad))
    with pytest.raises(sim.CommandError, match="UnknownWaypoint"):
        v.command_waypoint(42)
    with pytest.raises(sim.CommandError, match="Invalid.*roll") as e:
        v.command_flight_director(sim.FlightDirectorCommand(heading_type=sim.HeadingCommandType.Roll,
                                                            roll_rad=2.0))
    assert isinstance(e.value, ValueError)
    bad = sim.Mission(routes=[sim.Route(name="r", waypoints=[sim.Waypoint.relative(0, 1.0, 1.0)])])
    with pytest.raises(sim.CommandError, match="set_mission: Invalid"):
        v.set_mission(bad)
    assert v.mission.waypoint(3) is not None  # the old mission stays


def test_scheduled_engine_failure_glides(data_dir):
    w = fresh_world(data_dir)
    sv = w.vehicle(0)
    w.schedule_failure(0, sim.ScheduledFailure(kind=sim.FailureKind.EngineStop, start_s=20.0))
    assert w.pending_failures == 1
    w.run_until(19.9)
    assert sv.systems.engine_running and not sv.failure_log
    (traj,) = w.record(80.0, every_s=1.0)
    assert w.pending_failures == 0
    assert not sv.systems.engine_running and sv.systems.engine_failed and sv.systems.gliding
    (ev,) = sv.failure_log
    assert ev.failure.kind == sim.FailureKind.EngineStop and ev.begins
    assert ev.time_s == pytest.approx(20.0, abs=0.021)
    assert sv.health(sim.Subsystem.Engine).state != sim.HealthState.Nominal
    # engine column drops to 0 after 20 s; the glide descends
    running = traj[:, COL["engine_running"]]
    t = traj[:, COL["time_s"]]
    assert t[0] == pytest.approx(19.9, abs=0.021)
    assert running[t < 19.99].min() == 1.0 and running[t > 21.0].max() == 0.0
    assert traj[-1, COL["altitude_msl_m"]] < traj[int(np.argmax(t >= 21.0)), COL["altitude_msl_m"]] - 50.0


def test_immediate_and_timed_recoverable_failures(data_dir):
    w = fresh_world(data_dir)
    sv = w.vehicle(0)
    sv.inject_failure(sim.FailureKind.GpsLoss)
    w.run_until(3.0)
    assert sv.health(sim.Subsystem.Navigation).state != sim.HealthState.Nominal
    sv.recover(sim.FailureKind.GpsLoss)
    w.run_until(6.0)
    assert sv.health(sim.Subsystem.Navigation).state == sim.HealthState.Nominal
    # a link loss from 10 s to 20 s by id: begins then ends
    w.schedule_failure("uav-0", sim.ScheduledFailure(kind=sim.FailureKind.LinkLoss, start_s=10.0,
                                                     end_s=20.0))
    w.run_until(15.0)
    assert sv.systems.link_lost
    w.run_until(21.0)
    assert not sv.systems.link_lost
    assert [e.begins for e in sv.failure_log if e.failure.kind == sim.FailureKind.LinkLoss] == [True, False]
    with pytest.raises(ValueError, match="engine 3 does not exist"):
        w.schedule_failure(0, sim.ScheduledFailure(kind=sim.FailureKind.EngineStop, engine=3))
    with pytest.raises(KeyError, match="nobody"):
        w.schedule_failure("nobody", sim.ScheduledFailure())
    with pytest.raises(sim.Error, match="inject"):
        sv.inject(sim.ScheduledFailure(kind=sim.FailureKind.SubsystemFault,
                                       state=sim.HealthState.Nominal))


def test_engine_lights_and_flight_termination(data_dir):
    w = fresh_world(data_dir)
    sv = w.vehicle(0)
    w.run_until(1.0)
    p0_w = sv.systems.engine_power_w
    assert p0_w > 1000.0
    sv.command_engine(-1, False)
    w.run_until(3.0)
    # a commanded stop is no failure; the shaft power drops (below 5 % of cruise power)
    assert not sv.systems.engine_failed
    assert sv.systems.engine_power_w < 0.05 * p0_w, f"{sv.systems.engine_power_w:.0f} W"
    sv.command_engine(0, True)
    w.run_until(6.0)
    assert sv.systems.engine_power_w > 0.5 * p0_w, f"{sv.systems.engine_power_w:.0f} W"
    with pytest.raises(IndexError, match="engine 5"):
        sv.command_engine(5, True)
    sv.set_lights(sim.LightsState(navigation=True, strobe=False, landing=True))
    w.step()
    assert sv.systems.lights.landing and not sv.systems.lights.strobe
    with pytest.raises(sim.CommandError, match="execute_termination"):
        sv.execute_termination()
    sv.arm_termination()
    assert sv.systems.termination == sim.TerminationState.Armed
    assert sv.execute_termination() == sim.CommandResult.Accepted
    w.run_until(8.0)
    assert sv.systems.termination == sim.TerminationState.Executed
    assert not sv.systems.engine_running
    with pytest.raises(sim.CommandError):
        sv.disarm_termination()


def test_remove_vehicle_and_trajectory_columns(data_dir):
    w = fresh_world(data_dir, n=2)
    w.remove_vehicle("uav-0")
    assert len(w) == 1 and w.vehicle(0).id == "uav-1"
    (traj,) = w.record(5.0, every_s=1.0)
    cols = sim.trajectory_columns(traj)
    assert set(cols) == set(sim.TRAJECTORY_COLUMNS) and cols["time_s"].shape == (6,)
    assert np.allclose(traj[-1], w.vehicle(0).state_array())
    with pytest.raises(IndexError):
        w.remove_vehicle(3)


def test_the_gil_is_released_while_running(data_dir):
    # Event-based, not timed: a thread flies the world in chunks of 100 s (run_until), and the
    # main thread reads the clock until it sees a time strictly inside a chunk. Were the GIL held
    # during run_until, the main thread could only run between calls and would only ever see
    # chunk ends (multiples of 100 s); the flying stops as soon as the main thread saw one, and
    # gives up after 100 chunks. (The read races with the stepping thread on one double: a test
    # probe only, the value is only compared.)
    w = fresh_world(data_dir)
    seen = threading.Event()
    done = threading.Event()
    inside = []
    chunks = []

    def fly():
        for k in range(1, 101):
            if seen.is_set():
                break
            w.run_until(100.0 * k)
            chunks.append(k)
        done.set()

    t = threading.Thread(target=fly)
    t.start()
    while not done.is_set() and not seen.is_set():
        now = w.time_s
        off = now % 100.0
        if 0.5 < off < 99.5:
            inside.append(now)
            seen.set()
    t.join()
    assert inside, f"main thread never ran inside run_until ({len(chunks)} chunks of 100 s flown)"
    assert len(chunks) < 100
    assert w.time_s == pytest.approx(100.0 * len(chunks), abs=0.021)
