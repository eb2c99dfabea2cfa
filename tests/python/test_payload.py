"""avsim.sim payload and players API: a vehicle with the EO/IR turret stares at a point set on a
waypoint action, tracks a player added from Python, refuses bad commands with the reason."""
import math

import pytest

from avsim import fdm, sim

DEG = math.pi / 180.0


def eoir_world(data_dir, mission=None):
    s = sim.VehicleSetup()
    s.id = "uav-p"
    s.aircraft = fdm.AircraftDefinition.load(data_dir, "tactical_uav")
    s.config = sim.load_vehicle_config(data_dir / "vehicles" / "tactical_uav_eoir.json")
    s.initial = fdm.load_initial_conditions(data_dir / "aircraft" / "tactical_uav" / "cruise.xml")
    if mission is not None:
        s.mission = mission
    w = sim.World(sim.WorldOptions())
    w.add_vehicle(s)
    return w


def test_payload_config_from_the_vehicle_file(data_dir):
    cfg = sim.load_vehicle_config(data_dir / "vehicles" / "tactical_uav_eoir.json")
    assert len(cfg.payloads) == 1
    g = cfg.payloads[0]
    assert g.station == 1
    assert g.eo.min_hfov_rad == pytest.approx(1.0 * DEG)
    assert g.ir.max_hfov_rad == pytest.approx(24.0 * DEG)
    assert g.max_rate_rad_s == pytest.approx(60.0 * DEG)
    assert len(g.mask) == 1


def test_stare_from_a_waypoint_action_and_track_a_player(data_dir):
    lat0, lon0 = 47.0 * DEG, 8.0 * DEG
    wp1 = sim.Waypoint(number=1, position_type=sim.PositionType.Relative, north_m=1500.0,
                       altitude_m=1000.0)
    stare = sim.PayloadCommand(station=1, mode=sim.GimbalMode.Active,
                               pointing=sim.PointingMode.LatLonSlaved,
                               latitude_rad=lat0 + 3000.0 / 6371000.0, longitude_rad=lon0,
                               altitude_m=0.0)
    wp1.actions = [sim.WaypointAction(type=sim.WaypointActionType.Payload, target_id=1, payload=stare)]
    wp2 = sim.Waypoint(number=2, position_type=sim.PositionType.Relative, north_m=6000.0,
                       altitude_m=1000.0)
    m = sim.Mission(origin_latitude_rad=lat0, origin_longitude_rad=lon0,
                    routes=[sim.Route(name="r", waypoints=[wp1, wp2])])
    w = eoir_world(data_dir, m)
    v = w.vehicle(0)
    v.vehicle.command_waypoint(1)
    assert v.payload_stations == [1]
    w.run_until(20.0)
    assert v.payload_status(1).mode == sim.GimbalMode.Standby  # not reached yet
    w.run_until(50.0)
    st = v.payload_status(1)
    assert st.mode == sim.GimbalMode.Active and st.pointing == sim.PointingMode.LatLonSlaved
    assert st.image_valid
    assert st.image_latitude_rad == pytest.approx(stare.latitude_rad, abs=15.0 / 6.4e6)
    assert math.isfinite(st.slant_range_m) and 1000.0 < st.slant_range_m < 4000.0

    truck = sim.PlayerSetup(id="truck", identity="truck", side=sim.Side.Hostile,
                            kind=sim.PlayerKind.GroundVehicle, speed_m_s=15.0,
                            route=[sim.RoutePoint(latitude_rad=lat0 + 4000.0 / 6371000.0,
                                                  longitude_rad=lon0 - 0.0003, altitude_m=0.0),
                                   sim.RoutePoint(latitude_rad=lat0 + 4000.0 / 6371000.0,
                                                  longitude_rad=lon0 + 0.0006, altitude_m=0.0)])
    assert w.add_player(truck) == 0
    assert w.player_ids == ["truck"]
    r = v.command_payload(sim.PayloadCommand(station=1, pointing=sim.PointingMode.TargetSlaved,
                                             target_id="truck"))
    assert r == sim.PayloadCommandResult.Accepted
    w.run_until(60.0)
    st = v.payload_status(1)
    p = w.player_state("truck")
    assert p.speed_m_s == 15.0 and p.heading_rad == pytest.approx(math.pi / 2, abs=1e-3)
    assert st.pointing == sim.PointingMode.TargetSlaved and not st.target_lost
    assert st.image_valid
    # the image centre is on the truck (within a few metres at ~2.5 km)
    north = (st.image_latitude_rad - p.latitude_rad) * 6.37e6
    east = (st.image_longitude_rad - p.longitude_rad) * 6.37e6 * math.cos(lat0)
    assert math.hypot(north, east) < 15.0


def test_bad_payload_commands_are_refused(data_dir):
    w = eoir_world(data_dir)
    v = w.vehicle(0)
    assert v.command_payload(sim.PayloadCommand(station=4, mode=sim.GimbalMode.Active)) == \
        sim.PayloadCommandResult.NoSuchStation
    assert v.payload_refusals == 1
    r = v.command_payload(sim.PayloadCommand(station=1, pointing=sim.PointingMode.AngleRelative,
                                             azimuth_rad=0.0, elevation_rad=40.0 * DEG))
    assert r == sim.PayloadCommandResult.OutsideFieldOfRegard
    r = v.command_payload(sim.PayloadCommand(station=1, pointing=sim.PointingMode.TargetSlaved,
                                             target_id="nobody"))
    assert r == sim.PayloadCommandResult.UnknownTarget
    st = v.payload_status(1)
    assert st.refused_commands == 2 and "nobody" in st.last_refusal_text
    assert st.mode == sim.GimbalMode.Standby and st.accepted_commands == 0
    with pytest.raises(KeyError):
        v.payload_status(2)
    with pytest.raises(sim.Error, match="route: needs at least one point"):
        w.add_player(sim.PlayerSetup(id="x"))
