"""avsim.dis: a World's vehicle published as DIS Entity State PDUs over loopback UDP and received
back, with dead reckoning deciding when; bad arguments raise with what is wrong."""
import math

import pytest

from avsim import dis, sim


def _drain(listener, want, time_s):
    for _ in range(200):
        if listener.counts["datagrams"] >= want:
            return
        listener.wait(10)
        listener.poll(time_s)


def test_vehicle_published_and_received(data_dir):
    rx = dis.Listener(port=0, bind_address="127.0.0.1", exercise_id=3)
    pub = dis.Publisher(f"127.0.0.1:{rx.port}", exercise_id=3, site=21, application=2)
    world = sim.World.from_scenario_file(data_dir / "scenarios" / "default.json", data_dir)
    i = pub.add_entity(1, (1, 2, 225, 50, 0, 0, 0), "UAV-1")
    for _ in range(int(12.0 / world.step_s)):
        world.step()
        if pub.publish_vehicle(i, world.vehicle(0)):
            _drain(rx, pub.sent, world.time_s)  # received at the time it was sent
    assert pub.sent >= 3  # t = 0, 5, 10 s at least (heartbeat)
    assert pub.sent < 12.0 / world.step_s / 5  # dead reckoning: far fewer than one per step
    assert rx.counts["accepted"] == pub.sent
    [e] = rx.entities(world.time_s)
    assert e["id"] == (21, 2, 1)
    assert e["marking"] == "UAV-1"
    assert e["entity_type"] == (1, 2, 225, 50, 0, 0, 0) or list(e["entity_type"]) == [1, 2, 225, 50, 0, 0, 0]
    truth = world.vehicle(0).vehicle.truth
    assert math.isfinite(e["latitude_rad"])
    # Within the 1 m threshold of the truth (plus a step's travel).
    north_m = (e["latitude_rad"] - truth.latitude_geod_rad) * 6.37e6
    east_m = (e["longitude_rad"] - truth.longitude_rad) * 6.37e6 * math.cos(truth.latitude_geod_rad)
    assert math.hypot(north_m, east_m) < 2.0
    assert abs(e["altitude_m"] - truth.altitude_msl_m) < 2.0


def test_state_in_local_terms_and_errors():
    rx = dis.Listener(port=0, bind_address="127.0.0.1")
    pub = dis.Publisher(f"127.0.0.1:{rx.port}", algorithm=2)
    i = pub.add_entity(9, marking="TRUCK", force="Opposing")
    assert pub.publish(i, 0.0, 0.8, 0.1, 300.0, velocity_ned_m_s=(0.0, 15.0, 0.0), heading_rad=math.pi / 2)
    _drain(rx, 1, 0.0)
    [e] = rx.entities(2.0)
    assert e["force"] == "Opposing"
    assert e["velocity_ned_m_s"][1] == pytest.approx(15.0, abs=1e-3)
    assert e["heading_rad"] == pytest.approx(math.pi / 2, abs=1e-4)  # the meridians converge over the 30 m
    assert e["age_s"] == pytest.approx(2.0)
    with pytest.raises(ValueError, match="exercise_id"):
        dis.Publisher(exercise_id=0)
    with pytest.raises(ValueError, match="port"):
        dis.Publisher("host:abc")
    with pytest.raises(ValueError, match="used twice"):
        pub.add_entity(9)
    with pytest.raises(ValueError, match="force"):
        pub.add_entity(10, force="Blue")
    with pytest.raises(ValueError, match="finite"):
        pub.publish(i, 0.0, float("nan"), 0.1, 300.0)
    with pytest.raises(IndexError):
        pub.publish(5, 0.0, 0.8, 0.1, 300.0)
