"""avsim.jsbsim.FGFDMExec, the JSBSim-style executive: a script flown with run() gives avsim-fdm's
numbers (AVSIM_FDM_EXE; skipped without it), ic/ properties give the same flight as the
InitialConditions they stand for, and the JSBSim names behave as JSBSim documents them."""
import csv
import io
import math
import os
import subprocess

import pytest

from avsim import fdm as avfdm
from avsim import jsbsim


def _fdm_exe():
    exe = os.environ.get("AVSIM_FDM_EXE")
    if not exe and os.environ.get("AVSIM_VSM_EXE"):
        exe = os.path.join(os.path.dirname(os.path.dirname(os.environ["AVSIM_VSM_EXE"])), "avsim-fdm", "avsim-fdm")
    if not exe or not os.path.exists(exe):
        if os.environ.get("CI") == "true":
            pytest.fail("AVSIM_FDM_EXE does not name the avsim-fdm executable")
        pytest.skip("skipping: AVSIM_FDM_EXE does not name the avsim-fdm executable")
    return exe


def test_script_run_matches_avsim_fdm(data_dir):
    exe = _fdm_exe()
    columns = ["position/h-sl-ft", "velocities/vtrue-kts", "attitude/theta-deg"]
    out = subprocess.run([exe, f"--root={data_dir}", "--script=scripts/light_aircraft_elevator_doublet.xml",
                          "--csv=-", "--rate=10"] + [f"--column={c}" for c in columns],
                         capture_output=True, text=True, check=True).stdout
    rows = [r for r in csv.reader(io.StringIO(out[out.index("time,"):]))]
    expected = {round(float(r[0]), 6): [float(x) for x in r[1:]] for r in rows[1:] if r}

    f = jsbsim.FGFDMExec(str(data_dir))
    assert f.load_script("scripts/light_aircraft_elevator_doublet.xml")
    assert f.get_model_name() == "light_aircraft"
    dt = f.get_delta_t()
    f.run_ic()
    got = {}
    steps = 0
    next_row = 0  # as avsim-fdm: row k at the first time t with t + 1e-6 dt >= k / 10
    while True:
        t = f.get_sim_time()
        if t + 1e-6 * dt >= next_row / 10:
            got[round(t, 6)] = [f[c] for c in columns]  # avsim-fdm writes the model time
            while next_row / 10 <= t + 1e-6 * dt:
                next_row += 1
        if not f.run():
            break
        steps += 1
    assert steps > 1000
    common = sorted(set(expected) & set(got))
    assert len(common) >= len(expected) - 1 and len(expected) == 1201  # 0 .. 120 s at 10 Hz
    for t in common:
        for e, g, name in zip(expected[t], got[t], columns):
            assert math.isfinite(g)
            assert g == pytest.approx(e, rel=1e-9, abs=1e-7), f"{name} at t={t}"


def test_ic_properties_fly_like_initial_conditions(data_dir):
    f = jsbsim.FGFDMExec(str(data_dir))
    assert f.load_model("light_aircraft")
    for name, value in {"ic/lat-geod-deg": 47.0, "ic/long-gc-deg": 8.0, "ic/h-sl-ft": 3000.0,
                        "ic/vc-kts": 100.0, "ic/psi-true-deg": 90.0, "ic/gamma-deg": 0.0}.items():
        f.set_property_value(name, value)
    assert f["ic/h-sl-ft"] == 3000.0
    assert f.run_ic()
    assert f["position/h-sl-ft"] == pytest.approx(3000.0, abs=1e-6)
    assert f["velocities/vc-kts"] == pytest.approx(100.0, abs=1e-6)
    assert f["attitude/psi-deg"] == pytest.approx(90.0, abs=1e-9)

    # FGFDMExec flies the reference JSBSim's Earth, as avsim-fdm does, for an aircraft naming none.
    options = avfdm.LoadOptions()
    assert options.default_planet == avfdm.BuiltinPlanet.Wgs84
    options.default_planet = avfdm.BuiltinPlanet.Jsbsim2020
    d = avfdm.AircraftDefinition.load(data_dir, "light_aircraft", options)
    m = avfdm.Model(d)
    ic = avfdm.InitialConditions()
    ic.latitude_geod_rad = math.radians(47.0)
    ic.longitude_rad = math.radians(8.0)
    ic.altitude_msl_m = 3000.0 * 0.3048
    ic.calibrated_airspeed_m_s = 100.0 * 1852.0 / 3600.0
    ic.psi_rad = math.radians(90.0)
    ic.gamma_rad = 0.0
    m.set_initial_conditions(ic)
    for x in (f, m):
        x["fcs/mixture-cmd-norm"] = 1.0
        x["fcs/throttle-cmd-norm"] = 0.7
        x["propulsion/set-running"] = -1
    for _ in range(600):
        assert f.run()
    m.step(600)
    assert f.get_sim_time() == pytest.approx(5.0, abs=1e-9)
    for name in ("position/h-sl-ft", "velocities/vtrue-kts", "attitude/theta-deg", "position/long-gc-deg"):
        assert f[name] == m[name], name


def test_jsbsim_names_and_errors(data_dir, tmp_path):
    f = jsbsim.FGFDMExec(str(data_dir))
    assert f.get_root_dir() == str(data_dir)
    assert f.get_aircraft_path() == str(data_dir / "aircraft")
    with pytest.raises(ValueError, match="no model"):
        f.run()
    f.set_dt(0.01)
    f.load_model("light_aircraft")
    assert f.get_delta_t() == 0.01
    with pytest.raises(ValueError, match="before load_model"):
        f.set_dt(0.02)
    catalog = f.get_property_catalog()
    assert "position/h-sl-ft (RW)" in catalog and "ic/vc-kts (RW)" in catalog
    assert f.query_property_catalog("h-sl-ft").splitlines()[0].endswith("h-sl-ft (RW)")
    assert "position/h-sl-ft" in f and "no/such" not in f
    with pytest.raises(KeyError, match="No property named no/such"):
        f["no/such"]
    with pytest.raises(KeyError, match="ic/ properties run_ic"):
        f["ic/no-such"] = 1.0
    f["ic/h-sl-ft"] = 2000.0
    f["ic/vt-kts"] = 90.0
    f.run_ic()
    f.hold()
    assert f.holding()
    t = f.get_sim_time()
    assert f.run() and f.get_sim_time() == t  # holding: no step
    f.resume()
    assert f.run() and f.get_sim_time() == pytest.approx(t + 0.01)
    with pytest.raises(ValueError, match="no such file"):
        f.load_script("scripts/no_such_script.xml")
    with pytest.raises(avfdm.Error):
        f.load_model("no_such_aircraft")
    assert issubclass(jsbsim.TrimFailureError, jsbsim.BaseError)
    with pytest.raises(ValueError, match="root directory"):
        jsbsim.FGFDMExec(str(tmp_path / "absent"))
