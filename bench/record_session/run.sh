#!/usr/bin/env bash
# Recording benchmark (not a test): N vehicles (default 10) streaming Inertial States at 10 Hz
# (plus the default-rate status messages) to a static monitor for D seconds of wall time
# (default 600), recorded by avsim-vsm --record. Prints: datagrams the VSM counted, recorded and
# received by the monitor (loss), the replay (avsim-replay --side=vsm at a speed factor) against
# the recording byte for byte, and tshark with tools/wireshark/stanag4586.lua over the whole file
# (datagrams decoded, datagrams flagged). Usage: bench/record_session/run.sh [SECONDS] [VEHICLES]
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
build="${AVSIM_BUILD_DIR:-$here/build}"
dur="${1:-600}"
vehicles="${2:-10}"
speed="${REPLAY_SPEED:-20}"
tmp="$(mktemp -d /tmp/avsim_record_bench.XXXXXX)"
[ -n "${KEEP:-}" ] || trap 'rm -rf "$tmp"' EXIT

# A UDP sink: counts datagrams and hashes them in order until idle for 3 s after the deadline.
cat > "$tmp/sink.py" <<'PY'
import hashlib, socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 64 << 20)
s.bind(("127.0.0.1", 0))
open(sys.argv[1], "w").write(str(s.getsockname()[1]))
deadline = time.time() + float(sys.argv[2])
h, n = hashlib.sha256(), 0
s.settimeout(3.0)
while True:
    try:
        d = s.recv(65536)
    except socket.timeout:
        if time.time() > deadline:
            break
        continue
    h.update(len(d).to_bytes(4, "big") + d)
    n += 1
print(n, h.hexdigest())
PY
# The VSM's outgoing datagrams of a pcap (link type 101), hashed the same way.
cat > "$tmp/hash_pcap.py" <<'PY'
import hashlib, struct, sys
data = open(sys.argv[1], "rb").read()
port = int(sys.argv[2])
h, n, off = hashlib.sha256(), 0, 24
while off + 16 <= len(data):
    incl = struct.unpack_from("<I", data, off + 8)[0]
    pkt = data[off + 16: off + 16 + incl]
    off += 16 + incl
    ihl = (pkt[0] & 15) * 4
    dport = struct.unpack_from(">H", pkt, ihl + 2)[0]
    if dport == port:
        d = pkt[ihl + 8:]
        h.update(len(d).to_bytes(4, "big") + d)
        n += 1
print(n, h.hexdigest())
PY

python3 "$tmp/sink.py" "$tmp/port1" "$dur" > "$tmp/sink1.out" &
sink1=$!
while [ ! -s "$tmp/port1" ]; do sleep 0.1; done
mon="127.0.0.1:$(cat "$tmp/port1")"
python3 - "$vehicles" "$mon" > "$tmp/scenario.json" <<'PY'
import json, sys
n, mon = int(sys.argv[1]), sys.argv[2]
print(json.dumps({"name": "record-bench", "seed": 1, "step_s": 0.02,
  "vehicles": [{"id": f"uav-{i}", "aircraft": "tactical_uav", "config": "vehicles/tactical_uav.json",
                "initial": {"latitude_deg": 47 + 0.01 * i, "longitude_deg": 8.0, "altitude_m": 1000,
                            "airspeed_m_s": 41.7, "heading_deg": 0}} for i in range(n)],
  "vsm": {"status_rates_hz": {"101": 10},
          "static_monitors": [{"cucs_id": "0x0700FF10", "address": mon}]}}))
PY
echo "record: $vehicles vehicles, #101 at 10 Hz, $dur s of wall time"
"$build/apps/avsim-vsm/avsim-vsm" "$tmp/scenario.json" --data="$here/data" --listen=127.0.0.1 --port=0 \
  --wall-limit="$dur" --quiet --record="$tmp/session.pcap" | tee "$tmp/vsm.out"
wait "$sink1"
read -r got1 hash_received < "$tmp/sink1.out"
mon_port="${mon##*:}"
read -r rec_out hash_recorded < <(python3 "$tmp/hash_pcap.py" "$tmp/session.pcap" "$mon_port")
echo "record: monitor received $got1 datagrams, the file holds $rec_out to it ($(du -h "$tmp/session.pcap" | cut -f1)); identical bytes in order: $([ "$hash_received" = "$hash_recorded" ] && echo yes || echo NO)"

python3 "$tmp/sink.py" "$tmp/port2" "$(python3 -c "print($dur / $speed + 5)")" > "$tmp/sink2.out" &
sink2=$!
while [ ! -s "$tmp/port2" ]; do sleep 0.1; done
start=$(date +%s.%N)
"$build/apps/avsim-replay/avsim-replay" "$tmp/session.pcap" --side=vsm --to="127.0.0.1:$(cat "$tmp/port2")" \
  --speed="$speed" --linger=0.5 --quiet
end=$(date +%s.%N)
wait "$sink2"
read -r got2 hash_replayed < "$tmp/sink2.out"
echo "replay: x$speed in $(python3 -c "print(round($end - $start, 1))") s, received $got2 datagrams; same bytes in order as recorded: $([ "$hash_replayed" = "$hash_recorded" ] && echo yes || echo NO)"

if command -v tshark > /dev/null; then
  lua="$here/tools/wireshark/stanag4586.lua"
  start=$(date +%s.%N)
  all=$(tshark -X lua_script:"$lua" -r "$tmp/session.pcap" -T fields -e frame.number 2>/dev/null | wc -l)
  decoded=$(tshark -X lua_script:"$lua" -r "$tmp/session.pcap" -Y stanag4586 -T fields -e frame.number 2>/dev/null | wc -l)
  flagged=$(tshark -X lua_script:"$lua" -r "$tmp/session.pcap" -Y "_ws.malformed || stanag4586.malformed || stanag4586.checksum.bad || stanag4586.unknown_type || stanag4586.checksum.ok == 0" -T fields -e frame.number 2>/dev/null | wc -l)
  end=$(date +%s.%N)
  echo "tshark: $decoded of $all datagrams decoded as STANAG 4586, $flagged flagged ($(python3 -c "print(round($end - $start, 1))") s for three passes)"
else
  echo "tshark: not installed (scripts/install-deps installs it)"
fi
