"""avsim.control against a running avsim-vsm (AVSIM_VSM_EXE names it; skipped otherwise): pause,
step, failures, wind, add/remove, errors; and the client's own argument checks."""
import os
import re
import subprocess

import pytest

from avsim.control import Control, ControlError


def test_address_and_argument_checks():
    with pytest.raises(ValueError, match="HOST:PORT or unix:PATH"):
        Control("localhost")
    with pytest.raises(ValueError, match="HOST:PORT or unix:PATH"):
        Control("localhost:99999")
    with pytest.raises(OSError):
        Control("unix:/nonexistent/avsim-control.sock", timeout_s=1.0)


@pytest.fixture()
def control_vsm(data_dir, tmp_path):
    exe = os.environ.get("AVSIM_VSM_EXE")
    if not exe or not os.path.exists(exe):
        if os.environ.get("CI") == "true":
            pytest.fail("AVSIM_VSM_EXE does not name the avsim-vsm executable")
        pytest.skip("skipping: AVSIM_VSM_EXE does not name the avsim-vsm executable")
    sock = tmp_path / "control.sock"
    p = subprocess.Popen([exe, str(data_dir / "scenarios" / "default.json"), "--port=0",
                          "--listen=127.0.0.1", "--quiet", "--wall-limit=60",
                          f"--control=unix:{sock}"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    address = None
    for _ in range(3):
        line = p.stdout.readline()
        m = re.search(r"control channel on (\S+)", line)
        if m:
            address = m.group(1)
            break
    if address is None:
        p.kill()
        pytest.fail("avsim-vsm did not say where its control channel is")
    yield address
    if p.poll() is None:
        p.terminate()
    p.wait(timeout=10)
    assert not sock.exists()  # the socket file is removed at the end


def test_control_session(control_vsm):
    with Control(control_vsm) as c:
        c.pause()
        s0 = c.status()
        assert s0["paused"] is True
        assert [v["id"] for v in s0["vehicles"]] == ["uav-1"]
        assert c.step(50).startswith("stepped 50 frame(s)")
        s1 = c.status()
        assert s1["frames"] == s0["frames"] + 50
        assert s1["time_s"] == pytest.approx(s0["time_s"] + 50 * s0["step_s"])
        assert c.status()["frames"] == s1["frames"]  # paused: no frame between the two
        c.fail("uav-1", "gps_loss")
        assert c.status()["vehicles"][0]["failures"] == ["GpsLoss"]
        c.clear("uav-1", "gps_loss")
        assert c.status()["vehicles"][0]["failures"] == []
        c.wind(90, 7.5)
        assert c.status()["wind"] == {"from_deg": pytest.approx(90.0), "speed_m_s": 7.5}
        c.add("uav-2", "tactical_uav", 47.02, 8.02, 1100, 40, 180)
        assert [v["id"] for v in c.status()["vehicles"]] == ["uav-1", "uav-2"]
        before = [v for v in c.status()["vehicles"] if v["id"] == "uav-2"][0]
        assert c.move("uav-2", 47.03, 8.03, 1300).startswith("uav-2 moved to 47.030000 8.030000 1300.0 m")
        v2 = [v for v in c.status()["vehicles"] if v["id"] == "uav-2"][0]
        assert v2["latitude_deg"] == pytest.approx(47.03, abs=1e-6)
        assert v2["altitude_msl_m"] == pytest.approx(1300.0, abs=1.0)
        # in place: its clock and Vehicle ID stay, its heading too (none given)
        assert v2["time_s"] == before["time_s"] and v2["vehicle_id"] == before["vehicle_id"]
        assert v2["heading_deg"] == pytest.approx(before["heading_deg"], abs=1e-6)
        c.remove("uav-2")
        with pytest.raises(ControlError, match="no vehicle 'uav-2'"):
            c.remove("uav-2")
        with pytest.raises(ControlError, match="unknown failure kind"):
            c.fail("uav-1", "meteor")
        with pytest.raises(ValueError, match="finite"):
            c.speed(float("nan"))
        c.speed(4)
        c.resume()
        assert c.status()["paused"] is False
        c.stop()
