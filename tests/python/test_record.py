"""World.record: the run reaches its end on the world's fixed-step clock, and a trajectory
stops at the vehicle's last real time (no repeated time stamps once it is on the ground)."""
import numpy as np
import pytest

from avsim import fdm, sim

COL = {name: i for i, name in enumerate(sim.TRAJECTORY_COLUMNS)}


def tactical_world(data_dir, step_s):
    o = sim.WorldOptions()
    o.step_s = step_s
    w = sim.World(o)
    s = sim.VehicleSetup()
    s.id = "uav-r"
    s.aircraft = fdm.AircraftDefinition.load(data_dir, "tactical_uav")
    s.config = sim.load_vehicle_config(data_dir / "vehicles" / "tactical_uav.json")
    s.initial = fdm.load_initial_conditions(data_dir / "aircraft" / "tactical_uav" / "cruise.xml")
    w.add_vehicle(s)
    return w


def test_record_flies_the_step_that_covers_the_end(data_dir):
    # 10.005 s is half a step past the 10.00 s tick of a 0.01 s clock: the step covering it is
    # flown, so the run ends at 10.01 s, where run_until(10.005) ends; never short of the end.
    w = tactical_world(data_dir, 0.01)
    (traj,) = w.record(10.005, every_s=1.0)
    assert w.step_count == 1001
    assert w.time_s == pytest.approx(10.01, abs=1e-12)
    # the flight model inside steps at its own rate (120 Hz): its time is within one of its steps
    assert abs(w.vehicle(0).vehicle.truth.time_s - 10.01) <= 1.0 / 120.0 + 1e-9
    assert traj.shape[0] == 11  # 0, 1, ..., 10 s
    other = tactical_world(data_dir, 0.01)
    other.run_until(10.005)
    assert other.step_count == w.step_count


def test_record_remainder_under_half_a_step_is_flown(data_dir):
    # 10.004 s: 0.4 of a step past the 10.00 s tick (before, this remainder was never flown).
    w = tactical_world(data_dir, 0.01)
    w.record(10.004, every_s=5.0)
    assert w.step_count == 1001 and w.time_s >= 10.004


def test_a_loop_on_record_terminates(data_dir):
    w = tactical_world(data_dir, 0.01)
    end = 10.005
    calls = 0
    while w.time_s < end:
        w.record(end, every_s=1.0)
        calls += 1
        assert calls < 3, f"record({end}) left the clock at {w.time_s} s"
    assert calls == 1 and w.step_count == 1001
    # at the end already: a further record flies nothing and returns the present state only
    (traj,) = w.record(end, every_s=1.0)
    assert w.step_count == 1001 and traj.shape[0] == 1


def test_trajectory_ends_at_the_last_real_time_after_the_crash(data_dir):
    # Flight termination at 1000 m: the vehicle falls, reaches the terrain and is no longer
    # stepped; the trajectory keeps no rows with the frozen time stamp after that.
    w = tactical_world(data_dir, 0.02)
    sv = w.vehicle(0)
    sv.arm_termination()
    assert sv.execute_termination() == sim.CommandResult.Accepted
    (traj,) = w.record(240.0, every_s=1.0)
    assert sv.systems.on_ground, f"still flying at {sv.vehicle.truth.altitude_agl_m:.0f} m AGL"
    t = traj[:, COL["time_s"]]
    assert np.all(np.isfinite(t))
    assert np.all(np.diff(t) > 0.0), "repeated time stamps"
    t_ground = sv.vehicle.truth.time_s
    # one row per second while flying (30.2 s from 1000 m), then the touchdown row last
    assert 10.0 < t_ground < 200.0
    assert t[-1] == pytest.approx(t_ground, abs=1e-12)
    assert traj.shape[0] == int(t_ground) + 2 and t[-2] == pytest.approx(int(t_ground), abs=0.021)
    assert traj[-1, COL["altitude_agl_m"]] < 50.0
    # the world clock itself still reaches the end
    assert w.time_s == pytest.approx(240.0, abs=1e-9)
    # a further record adds no row with the frozen time
    (more,) = w.record(250.0, every_s=1.0)
    assert more.shape[0] == 1 and more[0, COL["time_s"]] == pytest.approx(t_ground)
