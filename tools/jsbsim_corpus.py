#!/usr/bin/env python3
"""Fly every run script of a JSBSim root in the reference JSBSim and in avsim-fdm, compare.

For each scripts/*.xml of ROOT (a JSBSim root: aircraft/<name>/, engine/, systems/, scripts/),
both programs run the script from the very same files, logging altitude, calibrated airspeed,
roll, pitch and heading at 10 Hz, up to min(the script's end, --max-time). The two trajectories
are compared at JSBSim's rows (ours interpolated linearly), and each script gets a status:

  agrees        every quantity within its tolerance over the whole span
  diverges      the first quantity past its tolerance, when and by how much
  refused       avsim-fdm did not load or run the script (its error message)
  JSBSim failed the reference did not complete the script (not counted in the fraction)

The fraction printed at the end is agrees / (scripts the reference completed).

Tolerances (absolute, as in the corpus check of issue 12): altitude 50 ft, calibrated airspeed
3 kt, roll and pitch 3 deg, heading 10 deg (the difference wrapped into [-180, 180)).

Both programs get the same command line (JSBSim's: --root, --script, --logdirectivefile, --end),
on a scratch root of links to ROOT's folders inside the work folder: JSBSim writes its output
files relative to its --root, and so does avsim-fdm, so ROOT itself is never written to. The rows
come from the same output directive in both, scheduled by frame count as JSBSim does. The work folder is removed
at the end unless --keep is given.

Exit status: 0 when the agreement fraction is at least --require (default 0: always 0 when the
comparison ran), 1 below it, 2 for bad arguments, 77 when the reference binary is missing
(unless CI=true in the environment, then 1).

  tools/jsbsim_corpus.py --root data --avsim-fdm build/apps/avsim-fdm/avsim-fdm
  tools/jsbsim_corpus.py --root /tmp/corpus --markdown docs-table.md --jobs 2 c1723 ball
"""

import argparse
import concurrent.futures
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

QUANTITIES = [
    # label, property, tolerance, is an angle wrapped at 360
    ("altitude", "position/h-sl-ft", 50.0, False),
    ("CAS", "velocities/vc-kts", 3.0, False),
    ("roll", "attitude/phi-deg", 3.0, True),
    ("pitch", "attitude/theta-deg", 3.0, False),
    ("heading", "attitude/psi-deg", 10.0, True),
]
UNITS = {"altitude": "ft", "CAS": "kt", "roll": "deg", "pitch": "deg", "heading": "deg"}
SKIP = 77


def script_facts(path):
    """(aircraft, init file, end time s) of a run script; None for a file that is not one."""
    with open(path, "rb") as f:
        raw = f.read().decode("utf-8", "replace")
    try:
        top = ET.fromstring(raw.encode("utf-8"))
    except ET.ParseError:
        top = None  # not well formed: both programs are still asked (JSBSim's parser decides)
    if top is not None:
        if top.tag != "runscript":
            return None
        use = top.find("use")
        run = top.find("run")
        aircraft = use.get("aircraft", "") if use is not None else ""
        init = use.get("initialize", "") if use is not None else ""
        for u in top.findall("use"):
            aircraft = u.get("aircraft", aircraft)
            init = u.get("initialize", init)
        end = float(run.get("end", "nan")) if run is not None else math.nan
        return aircraft, init, end
    if "<runscript" not in raw:
        return None
    aircraft = re.search(r'aircraft\s*=\s*"([^"]*)"', raw)
    init = re.search(r'initialize\s*=\s*"([^"]*)"', raw)
    end = re.search(r'<run\b[^>]*\bend\s*=\s*"([^"]*)"', raw)
    try:
        end_s = float(end.group(1)) if end else math.nan
    except ValueError:
        end_s = math.nan
    return (aircraft.group(1) if aircraft else "", init.group(1) if init else "", end_s)


def read_table(path):
    """{column name: [values]} and the time column of a CSV written by either program."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty output")
    names = [n.strip() for n in rows[0]]
    data = []
    for r in rows[1:]:
        if not r or len(r) < len(names):
            continue
        try:
            data.append([float(v) for v in r[: len(names)]])
        except ValueError:
            data.append([math.nan] * len(names))
    return names, data


def column(names, data, prop):
    """Time and values of the column named `prop` or ending in '/prop'; a repeated time keeps
    its later row (written before and after a trim)."""
    index = -1
    for i, n in enumerate(names):
        if n == prop or n.endswith("/" + prop):
            index = i
            break
    if index < 0:
        raise KeyError(prop)
    t, x = [], []
    for row in data:
        if t and row[0] <= t[-1]:
            x[-1] = row[index]
            continue
        t.append(row[0])
        x.append(row[index])
    return t, x


def interpolate(t, x, time_s, angle):
    if time_s <= t[0]:
        return x[0]
    if time_s >= t[-1]:
        return x[-1]
    lo, hi = 0, len(t) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if t[mid] <= time_s:
            lo = mid
        else:
            hi = mid
    f = (time_s - t[lo]) / (t[hi] - t[lo])
    a, b = x[lo], x[hi]
    if f == 0.0:
        return a  # a row at that very time (its neighbour, perhaps non-finite, plays no part)
    if angle:
        b = a + wrapped(b - a)
    return a + f * (b - a)


def wrapped(deg):
    return (deg + 180.0) % 360.0 - 180.0


def compare(jsb_csv, our_csv, span_s, maxima=None):
    """None when the runs agree, else (label, time s, error, unit); errors over t <= span_s.
    `maxima` (a dict), when given, receives each quantity's largest error over the span."""
    jn, jd = read_table(jsb_csv)
    on, od = read_table(our_csv)
    first = None
    jsb_end = None
    ours_end = None
    for label, prop, tol, angle in QUANTITIES:
        try:
            jt, jx = column(jn, jd, prop)
        except KeyError:
            return (label, 0.0, math.inf, "no JSBSim column " + prop)
        try:
            ot, ox = column(on, od, prop)
        except KeyError:
            return (label, 0.0, math.inf, "no avsim-fdm column " + prop)
        if not ot:
            return (label, 0.0, math.inf, "no avsim-fdm rows")
        jsb_end = jt[-1] if jt else 0.0
        ours_end = ot[-1]
        worst = 0.0
        exceeded = False
        for ti, xi in zip(jt, jx):
            if ti > span_s + 1e-9:
                break
            if ti > ours_end + 0.15:  # ours stopped early
                e = math.inf
            else:
                o = interpolate(ot, ox, ti, angle)
                e = abs(wrapped(o - xi)) if angle else abs(o - xi)
                if not math.isfinite(xi):
                    continue  # the reference itself went non-finite: not ours to match
                if not math.isfinite(e):
                    e = math.inf
            worst = max(worst, e)
            if e > tol and not exceeded:
                exceeded = True  # this quantity's first time past its tolerance
                if first is None or ti < first[1]:
                    first = (label, ti, e, UNITS[label])
                if maxima is None:
                    break
        if maxima is not None:
            maxima[label] = worst
    if first is not None and math.isinf(first[2]) and ours_end is not None:
        return (first[0], first[1], math.inf, f"avsim-fdm stopped at {ours_end:.2f} s")
    del jsb_end
    return first


def first_error_line(log_path):
    try:
        with open(log_path, errors="replace") as f:
            lines = [l.strip() for l in f if l.strip()]
    except OSError:
        return "(no log)"
    # the most specific kind of line first: JSBSim's exception text, then our error lines
    for pattern in (r"^avsim-fdm: ", r"The message was:", r"^(error|FATAL)|: error",
                    r"not supported|cannot|unknown|failed|malformed|diverged"):
        for l in lines:
            if re.search(pattern, l, re.I) and not l.startswith("fdm warning"):
                return l[:300]
    return lines[-1][:300] if lines else "(empty log)"


class Case:
    def __init__(self, name):
        self.name = name
        self.status = ""
        self.detail = ""
        self.jsb_s = math.nan
        self.ours_s = math.nan
        self.span_s = math.nan
        self.maxima = {}


def run(cmd, log, cwd, timeout_s):
    start = time.monotonic()
    with open(log, "w") as out:
        try:
            rc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=cwd, timeout=timeout_s).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    return rc, time.monotonic() - start


def fly(name, args, root, work):
    case = Case(name)
    script = os.path.join(root, "scripts", name + ".xml")
    facts = script_facts(script)
    if facts is None:
        return None
    aircraft, init, end_s = facts
    span = args.max_time if not math.isfinite(end_s) else min(end_s, args.max_time)
    case.span_s = span
    cdir = os.path.join(work, name)
    jroot = os.path.join(cdir, "root")
    shutil.rmtree(cdir, ignore_errors=True)  # a --work folder of an earlier run
    os.makedirs(jroot)
    for sub in os.listdir(root):
        full = os.path.join(root, sub)
        if os.path.isdir(full):
            os.symlink(full, os.path.join(jroot, sub))
    directive = os.path.join(cdir, "log_directive.xml")
    with open(directive, "w") as f:
        f.write('<?xml version="1.0"?>\n<output name="jsbsim.csv" type="CSV" rate="10">\n')
        for _, prop, _, _ in QUANTITIES:
            f.write(f"  <property> {prop} </property>\n")
        f.write("</output>\n")
    end_arg = f"--end={span:.6g}"
    # The same command line for both programs (JSBSim's), each writing the directive's file
    # relative to the scratch root; each file is moved into the case folder after its run.
    command = ["--root=" + jroot, "--script=" + os.path.join(jroot, "scripts", name + ".xml"),
               "--logdirectivefile=" + directive, end_arg, "--nohighlight"]
    written = os.path.join(jroot, "jsbsim.csv")
    jlog = os.path.join(cdir, "jsbsim.log")
    rc, case.jsb_s = run([args.jsbsim] + command, jlog, cdir, args.timeout)
    jcsv = os.path.join(cdir, "jsbsim.csv")
    if os.path.isfile(written):
        os.replace(written, jcsv)
    if rc != 0 or not os.path.isfile(jcsv) or os.path.getsize(jcsv) == 0:
        case.status = "JSBSim failed"
        case.detail = f"exit {rc}: {first_error_line(jlog)}"
        return case
    ocsv = os.path.join(cdir, "avsim.csv")
    olog = os.path.join(cdir, "avsim.log")
    rc, case.ours_s = run([args.avsim_fdm] + command + args.avsim_arg, olog, cdir, args.timeout)
    if os.path.isfile(written):
        os.replace(written, ocsv)
    if rc != 0 or not os.path.isfile(ocsv):
        case.status = "refused"
        case.detail = first_error_line(olog)
        if rc == "timeout":
            case.detail = f"timeout after {args.timeout} s"
        # a run that stopped non-finite still wrote rows up to there: compare what there is
        if os.path.isfile(ocsv) and os.path.getsize(ocsv) > 0 and rc not in (2, "timeout"):
            try:
                diff = compare(jcsv, ocsv, span)
            except (ValueError, OSError) as e:
                diff = ("output", 0.0, math.inf, str(e))
            if diff is not None:
                case.status = "diverges"
                case.detail = describe(diff) + " (avsim-fdm: " + case.detail + ")"
        return case
    maxima = {} if args.errors else None
    try:
        diff = compare(jcsv, ocsv, span, maxima)
    except (ValueError, OSError) as e:
        diff = ("output", 0.0, math.inf, str(e))
    if maxima:
        case.maxima = maxima
    if diff is None:
        case.status = "agrees"
    else:
        case.status = "diverges"
        case.detail = describe(diff)
    return case


def describe(diff):
    label, t, e, unit = diff
    if math.isinf(e):
        return f"{label} at {t:.1f} s: {unit}"
    return f"{label} at {t:.1f} s: {e:.3g} {unit}"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scripts", nargs="*", help="script names (scripts/NAME.xml) to fly; default: all")
    p.add_argument("--root", required=True, help="JSBSim root holding aircraft/, engine/, systems/, scripts/")
    p.add_argument("--jsbsim", help="reference JSBSim binary (default: $AVSIM_REFERENCE_JSBSIM, "
                   "else build/reference/usr/games/JSBSim of this repository)")
    p.add_argument("--avsim-fdm", help="avsim-fdm binary (default: build/apps/avsim-fdm/avsim-fdm)")
    p.add_argument("--avsim-arg", action="append", default=[],
                   help="an extra avsim-fdm option (repeatable), e.g. --avsim-arg=--planet=data/planets/jsbsim_2020_earth.xml")
    p.add_argument("--max-time", type=float, default=120.0, help="compare up to min(script end, this) s")
    p.add_argument("--timeout", type=float, default=600.0, help="wall-clock limit of one program run (s)")
    p.add_argument("--jobs", type=int, default=1, help="scripts flown at once")
    p.add_argument("--markdown", help="also write the table as Markdown to this file")
    p.add_argument("--require", type=float, default=0.0, help="exit 1 when the agreement fraction is below this")
    p.add_argument("--expect", action="append", default=[],
                   help="NAME=STATUS (agrees, diverges, refused, JSBSim failed): exit 1 when a script's status differs")
    p.add_argument("--errors", action="store_true",
                   help="also print each quantity's largest difference over the span")
    p.add_argument("--work", help="work folder (default: a temporary one)")
    p.add_argument("--keep", action="store_true", help="keep the work folder (both programs' logs and CSVs)")
    args = p.parse_args()

    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    in_ci = os.environ.get("CI", "") == "true"
    if not args.jsbsim:
        args.jsbsim = os.environ.get("AVSIM_REFERENCE_JSBSIM") or os.path.join(here, "build/reference/usr/games/JSBSim")
    if not os.path.isfile(args.jsbsim):
        print(f"SKIPPED: no reference JSBSim at {args.jsbsim}")
        return 1 if in_ci else SKIP
    if not args.avsim_fdm:
        args.avsim_fdm = os.path.join(here, "build/apps/avsim-fdm/avsim-fdm")
    if not os.path.isfile(args.avsim_fdm):
        print(f"error: no avsim-fdm binary at {args.avsim_fdm}", file=sys.stderr)
        return 2
    root = os.path.abspath(args.root)
    if not os.path.isdir(os.path.join(root, "scripts")):
        print(f"error: --root={args.root}: no scripts/ folder there", file=sys.stderr)
        return 2
    if not (args.max_time > 0 and math.isfinite(args.max_time)) or args.jobs < 1:
        print("error: --max-time must be a positive finite number and --jobs at least 1", file=sys.stderr)
        return 2
    expected = {}
    for e in args.expect:
        name, sep, status = e.partition("=")
        if not sep or status not in ("agrees", "diverges", "refused", "JSBSim failed"):
            print(f"error: --expect={e}: not NAME=agrees|diverges|refused|JSBSim failed", file=sys.stderr)
            return 2
        expected[name] = status
    args.jsbsim = os.path.abspath(args.jsbsim)
    args.avsim_fdm = os.path.abspath(args.avsim_fdm)

    names = args.scripts or sorted(f[:-4] for f in os.listdir(os.path.join(root, "scripts")) if f.endswith(".xml"))
    for n in names:
        if not os.path.isfile(os.path.join(root, "scripts", n + ".xml")):
            print(f"error: {root}/scripts/{n}.xml: no such script", file=sys.stderr)
            return 2
    work = args.work or tempfile.mkdtemp(prefix="avsim_corpus_")
    os.makedirs(work, exist_ok=True)
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            cases = [c for c in pool.map(lambda n: fly(n, args, root, work), names) if c is not None]
    finally:
        if not args.keep and not args.work:
            shutil.rmtree(work, ignore_errors=True)

    width = max([len(c.name) for c in cases] + [6])
    lines = []
    for c in cases:
        speed = f"{c.jsb_s / c.ours_s:5.1f}x" if c.status in ("agrees", "diverges") and c.ours_s > 0 else "     -"
        detail = c.detail
        if c.maxima:
            detail += ("; " if detail else "") + "max " + ", ".join(
                f"{k} {v:.3g}" for k, v in c.maxima.items())
        lines.append((c, f"{c.name:<{width}}  {c.status:<13} {speed}  {detail}"))
    print(f"{'script':<{width}}  {'status':<13} {'speed':>6}  detail")
    for _, l in lines:
        print(l)
    completed = [c for c in cases if c.status != "JSBSim failed"]
    agree = [c for c in completed if c.status == "agrees"]
    fraction = len(agree) / len(completed) if completed else 0.0
    counts = {s: sum(1 for c in cases if c.status == s) for s in ("agrees", "diverges", "refused", "JSBSim failed")}
    summary = (f"{len(agree)} of {len(completed)} scripts the reference completed agree ({100 * fraction:.0f} %); "
               f"diverges {counts['diverges']}, refused {counts['refused']}, JSBSim failed {counts['JSBSim failed']}")
    print(summary)
    jsb_total = sum(c.jsb_s for c in completed)
    ours_total = sum(c.ours_s for c in completed if math.isfinite(c.ours_s))
    if ours_total > 0:
        print(f"wall clock over those scripts: JSBSim {jsb_total:.2f} s, avsim-fdm {ours_total:.2f} s "
              f"({jsb_total / ours_total:.1f}x)")
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("| script | status | detail |\n| --- | --- | --- |\n")
            for c in cases:
                f.write(f"| {c.name} | {c.status} | {c.detail.replace('|', '/')} |\n")
            f.write(f"\n{summary}\n")
    bad = 0
    for name, status in expected.items():
        got = next((c.status for c in cases if c.name == name), None)
        if got != status:
            print(f"FAILED: {name}: expected {status}, got {got}")
            bad += 1
    if bad or fraction < args.require:
        if fraction < args.require:
            print(f"FAILED: agreement {fraction:.2f} below the required {args.require:.2f}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
