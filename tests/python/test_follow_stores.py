"""Follow the lead and stores from Python: a formation from the scenario example, a release
command, refusals counted."""
import math

from avsim import sim


def test_follow_and_drop_scenario(data_dir):
    w = sim.World.from_scenario_file(data_dir / "scenarios" / "follow_and_drop.json", data_dir)
    w.run_until(130.0)
    f = w.formation_status("wing")
    assert f is not None
    assert f.leader == "lead"
    assert f.state == sim.FormationState.StationKeeping
    assert math.isfinite(f.error_m) and f.error_m < 20.0
    impacts = w.store_impacts
    assert len(impacts) == 1
    i = impacts[0]
    assert i.vehicle == "lead" and i.station == 1 and i.store == "practice_bomb"
    assert 500.0 < i.ground_range_m < 650.0
    assert i.impact_time_s > i.release_time_s
    assert w.stores_remaining("lead", 1) == 0
    assert w.formation_status("lead") is None


def test_refusals_are_counted(data_dir):
    w = sim.World.from_scenario_file(data_dir / "scenarios" / "follow_and_drop.json", data_dir)
    assert w.command_follow("wing", "ghost", sim.FormationOffset(50.0)) == sim.CommandResult.Invalid
    assert "ghost" in w.last_follow_error
    assert w.command_follow("wing", "wing", sim.FormationOffset(50.0)) == sim.CommandResult.Invalid
    assert w.follow_refusals == 2
    assert w.release_store("lead", 7) == sim.CommandResult.Invalid
    assert "no store station 7" in w.last_store_error
    assert w.release_store("lead", 1) == sim.CommandResult.Accepted
    assert w.release_store("lead", 1) == sim.CommandResult.Invalid
    assert w.store_refusals == 2
    assert w.command_follow("lead", "wing", sim.FormationOffset(60.0, -20.0, 10.0)) == sim.CommandResult.Accepted
