#!/usr/bin/env python3
"""Writes the message tables of tools/wireshark/stanag4586.lua from libvsm's codecs.

The Ed 2.5 layouts are read from the body() functions of libvsm/src/edition25_codec.cpp and the
Ed 3 ones from body3() in libvsm/src/edition3_codec.cpp, the message numbers from
libvsm/src/message.cpp, so the dissector decodes exactly what libvsm encodes. The tables go
between the "-- BEGIN GENERATED TABLES" and "-- END GENERATED TABLES" lines of the Lua file.

Usage: generate_tables.py [--check]   (--check: exit 1 when the Lua file is not up to date)
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SRC = ROOT / "libvsm" / "src"
LUA = ROOT / "tools" / "wireshark" / "stanag4586.lua"

# Ed 2.5 text widths that come from options: the codec's defaults (vsm::Edition25Options).
OPTION_WIDTHS = {"route_id_bytes": 33, "alert_text_bytes": 80, "help_text_bytes": 80,
                 "enumeration_text_bytes": 16, "eo_ir_type_bytes": 14}


def code_table_enums():
    """PayloadEnumCodes table name -> the enum it codes (from the ///< comments in codec.hpp)."""
    text = (ROOT / "libvsm" / "include" / "vsm" / "codec.hpp").read_text()
    return dict(re.findall(r"std::array<std::uint8_t, \d+> (\w+)\{[^}]*\};\s*///< (\w+)\.", text))


def enum_names():
    """enum -> {value: name} for the enums of vsm/messages/enums.hpp."""
    text = (ROOT / "libvsm" / "include" / "vsm" / "messages" / "enums.hpp").read_text()
    out = {}
    for name, body in re.findall(r"enum class (\w+) : std::uint8_t \{(.*?)\};", text, re.S):
        body = re.sub(r"///<[^\n]*", "", body)
        out[name] = {int(v): n for n, v in re.findall(r"(\w+) = (\d+)", body)}
    return out


CODE_TABLE_ENUM = code_table_enums()


def message_numbers():
    text = (SRC / "message.cpp").read_text()
    out = {}
    for name, e25, e3 in re.findall(r'\{"(\w+)", (\d+), (\d+), k\w+\}', text):
        out[name] = (int(e25), int(e3))
    return out


def expand_ed25_body(body, name):
    """[(kind, field, width)] in wire order for one Ed 2.5 body text."""
    fields = []
    # #803: the bearing is D8 unless an option says F4; the dissector follows the default.
    body = re.sub(r"if \(io\.o\.loiter_waypoint_bearing_f4\) io\.f4\(F\(bearing_rad\)\);\s*else ", "", body)
    # #200: the stare point altitude is D8 unless an option says F4; the default again.
    body = re.sub(r"if \(io\.o\.payload_steering_altitude_f4\) io\.f4\(F\(altitude_m\)\);\s*else ", "", body)
    if "field_response(io, m)" in body:
        limit = "i4" if "Integer" in name else "d8"
        fields += [("u4", "vsm_id", 0), ("u4", "data_link_id", 0), ("stations", "station", 0),
                   ("u4", "requested_message", 0), ("u1", "requested_field", 0),
                   ("u1", "field_supported", 0)]
        for n in ["max", "min", "max_display", "min_display", "min_display_resolution",
                  "high_caution", "high_warning", "low_caution", "low_warning"]:
            fields.append((limit, n, 0))
        fields += [("text", "help_text", OPTION_WIDTHS["help_text_bytes"]), ("u1", "subsystem_id", 0)]
        return fields
    pattern = re.compile(
        r"io\.(\w+)\(F\((\w+)\)\)"                                   # io.f4(F(name))
        r"|io\.text\(m\.(\w+), (?:(\d+)|io\.o\.(\w+)), \"\w+\"\)"     # io.text(m.x, 16, "x")
        r"|io\.waypoint_position\(m\)"
        r"|waypoint_block\(io, m\.(\w+), (true|false)\)"
        r"|io\.code\(C\((\w+), (\w+)\)\)")                          # enum through its code table
    for m in pattern.finditer(body):
        if m.group(8):
            # The default code table is the identity: the enumerator values, named.
            fields.append(("u1", m.group(8), 0, CODE_TABLE_ENUM[m.group(9)]))
        elif m.group(1):
            fields.append((m.group(1), m.group(2), 0))
        elif m.group(3):
            width = int(m.group(4)) if m.group(4) else OPTION_WIDTHS[m.group(5)]
            fields.append(("text", m.group(3), width))
        elif m.group(0).startswith("io.waypoint_position"):
            fields += [("d8", "latitude_rad", 0), ("d8", "longitude_rad", 0),
                       ("u1", "location_type", 0)]
        else:
            w = m.group(6)
            fields += [("d8", w + "_latitude_rad", 0), ("d8", w + "_longitude_rad", 0),
                       ("f4", w + "_altitude_m", 0)]
            if m.group(7) == "true":
                fields.append(("f4", w + "_speed_m_s", 0))
            fields += [("time_d8", w + "_time_s", 0), ("u2", w + "_waypoint_number", 0)]
    return fields


def ed25_layouts():
    text = (SRC / "edition25_codec.cpp").read_text()
    out = {}
    for m in re.finditer(r"VSM_BODY\((\w+)\) \{(.*?)\n?\}\s*(?://[^\n]*)?\n", text, re.S):
        out[m.group(1)] = expand_ed25_body(m.group(2), m.group(1))
    return out


def ed3_layouts():
    text = (SRC / "edition3_codec.cpp").read_text()
    out = {}
    for m in re.finditer(r"VSM_BODY3\((\w+), (\d+), (\d+)\) \{(.*?)\n\}", text, re.S):
        fields = []
        for f in re.finditer(r"io\.(bam|sint|uint|u1)\(F::\w+,\s*m\.(\w+),\s*(?:(\d+),\s*)?(?:([\d.]+),\s*)?\"\w+\"\)",
                             m.group(4)):
            kind, name = f.group(1), f.group(2)
            nbytes = int(f.group(3)) if f.group(3) else 1
            lsb = float(f.group(4)) if f.group(4) else 1.0
            fields.append((kind, name, nbytes, lsb))
        if len(fields) != int(m.group(3)):
            raise SystemExit(f"{m.group(1)}: read {len(fields)} Ed 3 fields, the table has {m.group(3)}")
        out[m.group(1)] = (int(m.group(2)), fields)
    return out


def lua_tables():
    numbers = message_numbers()
    e25 = ed25_layouts()
    e3 = ed3_layouts()
    lines = ["-- Generated by tools/wireshark/generate_tables.py from libvsm's codecs: do not edit.",
             "-- ED25[type] = {name, {{kind, field, width}, ...}}; the 16-byte prefix (Time Stamp,",
             "-- Vehicle ID, CUCS ID) is decoded before these fields.",
             "local ED25 = {"]
    for name, (t25, _) in sorted(numbers.items(), key=lambda kv: kv[1][0]):
        if name not in e25:
            raise SystemExit(f"no Ed 2.5 layout for {name} in edition25_codec.cpp")
        fs = ", ".join(('{"%s", "%s", %d, "%s"}' if len(f) == 4 else '{"%s", "%s", %d}') % f
                       for f in e25[name])
        lines.append('  [%d] = {"%s", {%s}},' % (t25, name, fs))
    lines.append("}")
    used = sorted({f[3] for fs in e25.values() for f in fs if len(f) == 4})
    names = enum_names()
    lines.append("-- ENUMS[name] = {[value] = enumerator}: names of the enumeration fields above")
    lines.append("local ENUMS = {")
    for e in used:
        vals = ", ".join('[%d] = "%s"' % kv for kv in sorted(names[e].items()))
        lines.append("  %s = {%s}," % (e, vals))
    lines.append("}")
    lines.append("-- ED3[type] = {name, presence vector bytes, {{kind, field, bytes, lsb}, ...}}")
    lines.append("local ED3 = {")
    for name, (_, t3) in sorted(numbers.items(), key=lambda kv: kv[1][1]):
        if not t3:
            continue
        if name not in e3:
            raise SystemExit(f"no Ed 3 layout for {name} in edition3_codec.cpp")
        pv, fields = e3[name]
        fs = ", ".join('{"%s", "%s", %d, %r}' % f for f in fields)
        lines.append('  [%d] = {"%s", %d, {%s}},' % (t3, name, pv, fs))
    lines.append("}")
    return "\n".join(lines) + "\n"


def main():
    text = LUA.read_text()
    begin, end = "-- BEGIN GENERATED TABLES\n", "-- END GENERATED TABLES\n"
    a, b = text.index(begin) + len(begin), text.index(end)
    new = text[:a] + lua_tables() + text[b:]
    if "--check" in sys.argv:
        if new != text:
            print(f"{LUA}: the message tables are out of date: run {__file__}", file=sys.stderr)
            return 1
        print("tables up to date")
        return 0
    LUA.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
