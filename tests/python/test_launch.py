"""avsim.sim: a parked vehicle from a scenario, its engine started, launched from its runway and
refused with the reason; CommandError for a launch with the engine off."""
import math

import pytest

from avsim import sim


def parked_world(data_dir):
    return sim.World.from_scenario_file(data_dir / "scenarios" / "parked.json", data_dir)


def test_parked_vehicle_takes_off_from_its_runway(data_dir):
    w = parked_world(data_dir)
    sv = w.find("uav-1")
    w.run_until(3.0)
    assert sv.vehicle.mode == sim.FlightMode.Manual
    assert sv.systems.weight_on_wheels
    with pytest.raises(sim.CommandError) as e:
        sv.launch("36")
    assert "no engine is running" in str(e.value)
    with pytest.raises(ValueError):
        sv.launch("09")
    sv.command_engine(-1, True)
    w.run_until(13.0)
    assert sv.systems.phase == sim.VehiclePhase.PreLaunch
    assert sv.vehicle.truth.ground_speed_m_s < 0.05  # the brakes hold it at idle
    sv.launch("36")
    assert sv.vehicle.mode == sim.FlightMode.Launch
    assert sv.vehicle.launch_status.phase == sim.LaunchPhase.GroundRoll
    while w.time_s < 120.0 and sv.vehicle.launch_status.phase != sim.LaunchPhase.Complete:
        w.run_until(w.time_s + 1.0)
    ls = sv.vehicle.launch_status
    assert ls.phase == sim.LaunchPhase.Complete
    assert 200.0 < ls.liftoff_distance_m < 450.0
    assert math.isfinite(ls.liftoff_speed_eas_m_s) and ls.liftoff_speed_eas_m_s >= ls.rotation_speed_eas_m_s
    assert abs(ls.max_abs_cross_track_m) < 10.0
    assert sv.vehicle.mode == sim.FlightMode.FlightDirector
    assert not sv.systems.weight_on_wheels
    assert sv.systems.phase == sim.VehiclePhase.Flight
    with pytest.raises(sim.CommandError):
        sv.vehicle.abort_launch()
