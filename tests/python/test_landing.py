"""avsim.sim landing API: command a landing on a scenario runway or on given coordinates, wave
off, read the RecoveryStatus."""
import pytest

from avsim import sim


def landing_world(data_dir):
    # landing.json lands at the end of its route; here the landing is commanded directly.
    return sim.World.from_scenario_file(data_dir / "scenarios" / "landing.json", data_dir)


def test_landing_on_a_scenario_runway_with_a_wave_off(data_dir):
    w = landing_world(data_dir)
    sv = w.find("uav-1")
    v = sv.vehicle
    assert v.gear_height_m == pytest.approx(0.45, abs=0.03)
    with pytest.raises(sim.CommandError, match="no landing"):
        v.command_wave_off()
    with pytest.raises(sim.CommandError, match="not a runway"):
        sv.command_landing_runway("99")
    assert sv.command_landing_runway("36") == sim.CommandResult.Accepted
    assert v.mode == sim.FlightMode.Landing
    waved = False
    while w.time_s < 900.0:
        w.run_until(w.time_s + 0.5)
        st = v.recovery_status
        if not waved and st.phase == sim.RecoveryPhase.Final and st.height_m < 40.0:
            v.command_wave_off()
            waved = True
            assert v.recovery_status.phase == sim.RecoveryPhase.GoAround
        if st.phase == sim.RecoveryPhase.Stopped:
            break
    st = v.recovery_status
    assert waved
    assert st.go_arounds == 1 and st.last_go_around == sim.GoAroundReason.WaveOff
    assert st.stopped and st.touched_down
    assert abs(st.touchdown_along_m - st.aim_point_m) < 60.0
    assert abs(st.touchdown_cross_m) < 3.0
    assert 0.0 < st.touchdown_sink_m_s < 1.5
    assert 0.0 < st.stop_along_m < 800.0
    assert sv.systems.phase == sim.VehiclePhase.Landed
    with pytest.raises(sim.CommandError, match="committed"):
        v.command_wave_off()


def test_command_landing_refuses_a_bad_runway_naming_the_slot(data_dir):
    v = landing_world(data_dir).find("uav-1").vehicle
    with pytest.raises(sim.CommandError, match="width"):
        v.command_landing("36", 47.036, 8.0, 0.0, 800.0, -1.0, 420.0)
    assert v.command_landing("36", 47.036, 8.0, 0.0, 800.0, 20.0, 420.0) == sim.CommandResult.Accepted
    assert v.recovery_status.runway == "36"
