"""sim.AutopilotStatus binds every field of the C++ avsim::AutopilotStatus, with live values."""
import math
import re

import pytest

from avsim import fdm, sim
from conftest import SOURCE_DIR


def cpp_fields():
    text = (SOURCE_DIR / "libavsim" / "include" / "avsim" / "vehicle.hpp").read_text()
    body = re.search(r"struct AutopilotStatus \{(.*?)\n\};", text, re.S).group(1)
    body = re.sub(r"//[^\n]*", "", body)
    return set(re.findall(r"\b([a-z_][a-z0-9_]*)\{", body))


def test_every_cpp_field_is_bound():
    fields = cpp_fields()
    assert len(fields) >= 25, sorted(fields)  # the struct has 25 fields today
    assert {"engine_out", "throttle_limit_norm", "elevator_cmd_norm", "rudder_cmd_norm"} <= fields
    missing = sorted(f for f in fields if not hasattr(sim.AutopilotStatus, f))
    assert not missing, f"not bound in Python: {missing}"


def test_engine_out_fields_follow_the_glide(data_dir):
    w = sim.World(sim.WorldOptions())
    s = sim.VehicleSetup()
    s.id = "uav-a"
    s.aircraft = fdm.AircraftDefinition.load(data_dir, "tactical_uav")
    s.config = sim.load_vehicle_config(data_dir / "vehicles" / "tactical_uav.json")
    s.initial = fdm.load_initial_conditions(data_dir / "aircraft" / "tactical_uav" / "cruise.xml")
    w.add_vehicle(s)
    sv = w.vehicle(0)
    w.run_until(5.0)
    a = sv.vehicle.autopilot_status
    assert not a.engine_out and not a.engine_out_derated
    assert a.glide_speed_eas_m_s == 0.0 and a.throttle_limit_norm == 1.0
    sv.inject_failure(sim.FailureKind.EngineStop)
    w.run_until(30.0)
    a = sv.vehicle.autopilot_status
    assert a.engine_out and not a.engine_out_derated
    assert a.altitude_command_type == sim.AltitudeCommandType.None_
    # tactical_uav's best-glide speed: about 44 m/s EAS at 1000 m
    assert math.isfinite(a.glide_speed_eas_m_s) and 35.0 < a.glide_speed_eas_m_s < 55.0
    assert a.throttle_limit_norm == 1.0
