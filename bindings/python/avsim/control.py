"""Client of avsim-vsm's control channel (``avsim-vsm --control=HOST:PORT`` or ``unix:PATH``).

Pure Python (the standard library's socket only): one line out, one reply line back, as
docs/avsim-vsm.md ("Control channel") describes. A reply starting with ``error`` raises
ControlError with the server's message.

Example::

    from avsim.control import Control
    with Control("127.0.0.1:4587") as c:
        c.pause()
        frame = c.status()["frames"]
        c.step(10)
        assert c.status()["frames"] == frame + 10
        c.fail("uav-1", "engine_stop")
        c.resume()
"""
import json
import socket

__all__ = ["Control", "ControlError"]


class ControlError(RuntimeError):
    """The server refused a command; the message is its reason (e.g. "step: 'x' is not ...")."""


def _parse_address(address):
    if address.startswith("unix:"):
        return socket.AF_UNIX, address[5:]
    host, sep, port = address.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"control address {address!r}: expected HOST:PORT or unix:PATH")
    return socket.AF_INET, (host, int(port))


def _number(name, value):
    v = float(value)
    if v != v or v in (float("inf"), float("-inf")):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return repr(v)


class Control:
    """A connection to a running avsim-vsm's control channel.

    :param address: "HOST:PORT" (the address avsim-vsm prints as "control channel on ...") or
        "unix:PATH".
    :param timeout_s: longest wait for a connection or a reply [s].
    :raises OSError: when nothing listens there.
    """

    def __init__(self, address, timeout_s=10.0):
        family, where = _parse_address(address)
        self._sock = socket.socket(family, socket.SOCK_STREAM)
        self._sock.settimeout(timeout_s)
        try:
            self._sock.connect(where)
        except OSError:
            self._sock.close()
            raise
        self._buffer = b""
        self.address = address

    def close(self):
        """Ends the connection (avsim-vsm keeps running)."""
        if self._sock is not None:
            try:
                self._sock.sendall(b"close\n")
            except OSError:
                pass
            self._sock.close()
            self._sock = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def send(self, line):
        """Sends one command line and returns the reply without its "ok " prefix.

        :raises ControlError: when the reply starts with "error".
        :raises ConnectionError: when avsim-vsm closed the connection.
        """
        if self._sock is None:
            raise ConnectionError("control connection closed")
        if "\n" in line:
            raise ValueError("one command per line: the text must not contain a newline")
        self._sock.sendall(line.encode() + b"\n")
        while b"\n" not in self._buffer:
            chunk = self._sock.recv(65536)
            if not chunk:
                raise ConnectionError(f"avsim-vsm closed the control connection (after {line!r})")
            self._buffer += chunk
        reply, _, self._buffer = self._buffer.partition(b"\n")
        text = reply.decode(errors="replace")
        if text.startswith("error"):
            raise ControlError(text[6:])
        return text[3:] if text.startswith("ok ") else text

    def status(self):
        """Returns the simulation state as a dict: time_s, frames, step_s, paused, speed, wind
        {from_deg, speed_m_s}, recording (file or None), cucs_sessions, vehicles (a list of dicts:
        id, vehicle_id, time_s, latitude_deg, longitude_deg, altitude_msl_m, true_airspeed_m_s,
        heading_deg, mode, failures)."""
        return json.loads(self.send("status"))

    def pause(self):
        """Freezes every vehicle; the VSM keeps answering with frozen time stamps."""
        return self.send("pause")

    def resume(self):
        """Runs again, paced from the present simulated time."""
        return self.send("resume")

    def step(self, frames=1):
        """Pauses (if running) and advances exactly `frames` world frames (1 .. 100000)."""
        if int(frames) != frames:
            raise ValueError(f"frames must be an integer, got {frames!r}")
        return self.send(f"step {int(frames)}")

    def speed(self, factor):
        """Sets simulated seconds per wall-clock second (0.001 .. 10000)."""
        return self.send("speed " + _number("factor", factor))

    def fail(self, vehicle, kind, engine=None):
        """Injects a failure now: kind is engine_stop, engine_derate, gps_loss, ins_failure,
        air_data_failure, link_loss, electrical_failure or subsystem_fault (or the CamelCase
        name); engine: an engine index (default all)."""
        line = f"fail {vehicle} {kind}"
        if engine is not None:
            line += f" {int(engine)}"
        return self.send(line)

    def clear(self, vehicle, kind):
        """Ends a recoverable failure (gps_loss, ins_failure, air_data_failure, link_loss,
        subsystem_fault) now."""
        return self.send(f"clear {vehicle} {kind}")

    def wind(self, from_deg, speed_m_s):
        """Sets the steady wind of every vehicle: the direction it blows from [deg true] and its
        speed [m/s, 0 .. 100]."""
        return self.send("wind " + _number("from_deg", from_deg) + " " + _number("speed_m_s", speed_m_s))

    def move(self, vehicle, latitude_deg, longitude_deg, altitude_m, heading_deg=None):
        """Moves a vehicle in place to a new position (MSL altitude [m]; heading [deg] if given):
        it keeps its clock, mission, autopilot, speed, failures, Vehicle ID and CUCS sessions."""
        line = (f"move {vehicle} " + _number("latitude_deg", latitude_deg) + " " +
                _number("longitude_deg", longitude_deg) + " " + _number("altitude_m", altitude_m))
        if heading_deg is not None:
            line += " " + _number("heading_deg", heading_deg)
        return self.send(line)

    def add(self, vehicle, aircraft="tactical_uav", latitude_deg=0.0, longitude_deg=0.0,
            altitude_m=1000.0, airspeed_m_s=40.0, heading_deg=0.0, entry=None):
        """Adds a vehicle in level flight, or (entry: a dict) any vehicle entry of the scenario
        format (data/scenarios/README.md)."""
        if entry is not None:
            return self.send("add " + json.dumps(entry, separators=(",", ":")))
        return self.send(" ".join([
            "add", str(vehicle), str(aircraft), _number("latitude_deg", latitude_deg),
            _number("longitude_deg", longitude_deg), _number("altitude_m", altitude_m),
            _number("airspeed_m_s", airspeed_m_s), _number("heading_deg", heading_deg)]))

    def remove(self, vehicle):
        """Removes a vehicle (it leaves the VSM)."""
        return self.send(f"remove {vehicle}")

    def record(self, path):
        """Starts recording every datagram in and out to a pcap file (ends a running one)."""
        if any(c.isspace() for c in str(path)):
            raise ValueError("the recording path must not contain white space")
        return self.send(f"record {path}")

    def record_stop(self):
        """Ends the recording; returns "N datagrams (in=A out=B) to PATH"."""
        return self.send("record stop")[len("recorded "):]

    def flightgear(self, address, vehicle=None):
        """Sends a vehicle (default the first) to FlightGear at "HOST:PORT" from now on."""
        return self.send(f"flightgear {address}" + (f" {vehicle}" if vehicle else ""))

    def stop(self):
        """Ends avsim-vsm (as SIGTERM would)."""
        return self.send("stop")
