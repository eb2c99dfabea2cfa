"""avsim.sim.FlightGearOutput: native-fdm packets (FGNetFDM v24) of a World's vehicle received on
a loopback UDP socket and decoded; a removed vehicle is an error, a re-added one is followed."""
import math
import socket
import struct

import pytest

from avsim import sim


def _receiver():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    s.setblocking(False)
    return s


def _drain(s):
    out = []
    while True:
        try:
            out.append(s.recv(2048))
        except BlockingIOError:
            return out


def test_flightgear_packets(data_dir):
    world = sim.World.from_scenario_file(data_dir / "scenarios" / "default.json", data_dir)
    rx = _receiver()
    fg = sim.FlightGearOutput(world, "uav-1", f"localhost:{rx.getsockname()[1]}", rate_hz=10.0)
    assert fg.vehicle_id == "uav-1"
    for _ in range(100):  # 2 s at 0.02 s
        world.step()
        fg.update()
    packets = _drain(rx)
    assert fg.packets_sent == 21 == len(packets)  # due at 0, 0.1, ... 2.0 s
    p = packets[-1]
    assert len(p) == 408
    version, = struct.unpack_from(">I", p, 0)
    lon, lat, alt = struct.unpack_from(">ddd", p, 8)
    assert version == 24
    assert math.degrees(lat) == pytest.approx(47.0, abs=0.01)
    assert math.degrees(lon) == pytest.approx(8.0, abs=0.01)
    assert 950.0 < alt < 1100.0
    world.remove_vehicle("uav-1")
    with pytest.raises(KeyError, match="was removed"):
        fg.update()
    rx.close()


def test_flightgear_bad_arguments(data_dir):
    world = sim.World.from_scenario_file(data_dir / "scenarios" / "default.json", data_dir)
    with pytest.raises(RuntimeError, match="is not HOST:PORT"):
        sim.FlightGearOutput(world, 0, "localhost")
    with pytest.raises(ValueError, match="rate_hz"):
        sim.FlightGearOutput(world, 0, "127.0.0.1:5500", rate_hz=0.0)
    with pytest.raises(KeyError):
        sim.FlightGearOutput(world, "nobody", "127.0.0.1:5500")
