"""avsim.campaign: a 20-run campaign on a 2-worker local Dask cluster whose every row is flown again
alone bit for bit, resuming after an interruption, a failed run recorded, bad campaign files
named by file and JSON path, the seed formula, and the mass/CG/start-offset hooks."""
import json
import math
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import pytest

# pandas and Dask distributed come from Debian (scripts/install-deps): without them the tests say
# SKIPPED, and fail under CI=true.
for _module in ("pandas", "distributed", "matplotlib"):
    try:
        __import__(_module)
    except ImportError:
        if os.environ.get("CI") == "true":
            raise
        pytest.skip(f"SKIPPED: python3 module {_module} is absent (scripts/install-deps installs it)",
                    allow_module_level=True)

from avsim import campaign  # noqa: E402
from avsim.campaign import run as campaign_run  # noqa: E402

SLOW_METRIC = '''
import time
def slow(trajectory, run):
    time.sleep(0.1)
    return float(trajectory["time_s"][-1])
def failing(trajectory, run):
    if run["index"] % 7 == 3:
        raise RuntimeError(f"metric refuses run {run['index']}")
    return 1.0
'''


@pytest.fixture()
def tmp_dir():
    d = pathlib.Path(tempfile.mkdtemp(prefix="avsim-campaign-test-"))
    try:
        yield d
    finally:
        shutil.rmtree(d, ignore_errors=True)


def short_campaign(data_dir, runs=20, **extra):
    """A campaign of short engine-failure runs: 100 m above the ground, engine out at 2..8 s, so
    most runs land within the 60 s (each run is tens of milliseconds of CPU)."""
    c = {
        "name": "short",
        "scenario": str(data_dir / "scenarios" / "default.json"),
        "seed": 1234,
        "runs": runs,
        "end_s": 60,
        "sample_every_s": 1,
        "parameters": {
            "wind_speed_m_s": {"uniform": [0, 8]},
            "wind_from_deg": {"uniform": [0, 360]},
            "turbulence": {"choice": ["none", "light"]},
            "failure_kind": "engine_stop",
            "failure_time_s": {"uniform": [2, 8]},
            "start_north_m": {"normal": [0, 30]},
            "start_altitude_m": {"value": -900},
            "mass_offset_kg": {"normal": [0, 5]},
            "cg_offset_x_m": {"normal": [0, 0.01]},
        },
        "metrics": [
            {"type": "mission_completed", "waypoint": 1},
            "flight_time", "impact_point",
            {"type": "distance_to_point", "name": "home_m", "north_m": 0, "east_m": 0},
            "worst_cross_track", {"type": "min_altitude", "reference": "agl"},
        ],
    }
    c.update(extra)
    return c


def write(path, obj):
    path.write_text(json.dumps(obj, indent=1))
    return path


def same(a, b):
    """Equal values as the CSV round trip keeps them (floats are written with repr)."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def csv_value(v):
    return campaign.execute._format(v)


def test_seed_formula_is_splitmix64():
    # SplitMix64 seeded with 0 gives 0xE220A8397B1DCDAF first (the reference implementation's
    # well-known first output), and run i takes output i + 1.
    assert campaign.run_seed(0, 0) == 0xE220A8397B1DCDAF
    assert campaign.run_seed(0, 1) == 0x6E789E6AA1B965F4
    assert campaign.run_seed(1234, 5) != campaign.run_seed(1234, 6)
    assert campaign.run_seed(1234, 5) == campaign.run_seed(1234, 5)


def test_twenty_runs_on_two_workers_each_reproducible_alone(data_dir, tmp_dir):
    cfile = write(tmp_dir / "short.json", short_campaign(data_dir))
    c = campaign.load_campaign(cfile)
    results = tmp_dir / "short.results.csv"
    s = campaign.run_campaign(c, results, workers=2, progress=False)
    assert (s.total, s.ran, s.failed, s.skipped) == (20, 20, 0, 0)
    df = campaign.load_results(results)
    assert list(df["run"]) == list(range(20))
    assert (df["status"] == "ok").all()
    landed = df["impact_landed"].astype(bool)
    assert landed.sum() >= 15, df[["run", "impact_landed", "flight_time_s"]]
    ft = df["flight_time_s"].to_numpy()
    assert all(math.isfinite(x) for x in ft) and (ft > 10).all() and (ft <= 60.05).all()
    # landed within a few km of the start, after gliding from 100 m
    assert (df.loc[landed, "home_m"] < 3000).all()
    assert (df["min_altitude_m"] < 5).sum() == landed.sum()
    # parameters follow their distributions
    assert df["wind_speed_m_s"].between(0, 8).all() and df["failure_time_s"].between(2, 8).all()
    assert set(df["turbulence"]) <= {"none", "light"} and (df["start_altitude_m"] == -900).all()
    assert df["wind_speed_m_s"].nunique() == 20
    # every row again, alone, in this process: the same values to the last bit (as written)
    job = campaign.make_job(c)
    lines = results.read_text().splitlines()
    header = lines[0].split(",")
    by_run = {int(line.split(",")[0]): line for line in lines[1:]}
    for i in range(20):
        row, _ = campaign.run_one(job, i)
        written = dict(zip(header, by_run[i].split(",")))
        for col in header:
            if col != "wall_time_s":
                assert csv_value(row[col]) == written[col], (i, col, row[col], written[col])
    # and one through the command line: `avsim-campaign rerun` prints the same row as JSON
    p = subprocess.run([sys.executable, "-m", "avsim.campaign", "rerun", str(cfile), "13"],
                       capture_output=True, text=True, env=dict(os.environ), timeout=120)
    assert p.returncode == 0, p.stderr
    again = json.loads(p.stdout)
    written = dict(zip(header, by_run[13].split(",")))
    for col in header:
        if col != "wall_time_s":
            assert csv_value(float("nan") if again[col] is None else again[col]) == written[col], col


def test_interrupted_campaign_resumes_where_it_stopped(data_dir, tmp_dir):
    (tmp_dir / "slow_metric.py").write_text(SLOW_METRIC)
    spec = short_campaign(data_dir, runs=20)
    spec["metrics"].append({"type": "python", "name": "slow_s", "function": "slow_metric.py:slow"})
    cfile = write(tmp_dir / "slow.json", spec)
    results = tmp_dir / "slow.csv"
    env = dict(os.environ)
    cmd = [sys.executable, "-m", "avsim.campaign", "run", str(cfile), "-o", str(results),
           "--workers", "2", "--no-progress"]
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and p.poll() is None:
            if results.exists() and len(results.read_text().splitlines()) >= 1 + 3:
                break
            time.sleep(0.05)
        assert p.poll() is None, f"finished before the interruption: {p.communicate()}"
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
    assert p.returncode == 130, (p.returncode, out, err)
    assert "interrupted" in err
    rows_before = results.read_text().splitlines()[1:]
    assert 3 <= len(rows_before) < 20
    # an interruption in the middle of a write leaves a partial line: resuming drops it
    with open(results, "a") as fh:
        fh.write("99,123,ok,,0.1,1.0")
    # resumed in a plain loop (the results file is the same for every executor; this saves the
    # start of a second cluster)
    p2 = subprocess.run(cmd + ["--loop"], env=env, capture_output=True, text=True, timeout=120)
    assert p2.returncode == 0, p2.stderr
    assert f"{20 - len(rows_before)} runs flown (0 failed), {len(rows_before)} already there" in p2.stdout
    lines = results.read_text().splitlines()
    assert lines[1:1 + len(rows_before)] == rows_before  # kept as they were
    df = campaign.load_results(results)
    assert list(df["run"]) == list(range(20)) and (df["status"] == "ok").all()
    # the resumed rows are those an uninterrupted run gives (checked on two of them)
    job = campaign.make_job(campaign.load_campaign(cfile))
    header = lines[0].split(",")
    for i in (0, 15):
        row, _ = campaign.run_one(job, i)
        written = dict(zip(header, next(l for l in lines[1:] if l.startswith(f"{i},")).split(",")))
        assert csv_value(row["home_m"]) == written["home_m"]
    # a third call has nothing left to do
    s = campaign.run_campaign(campaign.load_campaign(cfile), results, progress=False)
    assert (s.ran, s.skipped) == (0, 20)


def test_failed_runs_are_recorded_and_the_campaign_goes_on(data_dir, tmp_dir):
    (tmp_dir / "m.py").write_text(SLOW_METRIC)
    spec = short_campaign(data_dir, runs=8)
    # every fourth run gets a sink-rate limit the scenario refuses; run 3 also fails its metric
    spec["parameters"]["scenario:vehicles[0].max_sink_rate_m_s"] = {"list": [3.0, 3.0, -1.0, 3.0]}
    spec["metrics"].append({"type": "python", "name": "picky", "function": "m.py:failing"})
    cfile = write(tmp_dir / "f.json", spec)
    results = tmp_dir / "f.csv"
    s = campaign.run_campaign(campaign.load_campaign(cfile), results, executor="loop", progress=False)
    df = campaign.load_results(results)
    assert (s.ran, s.failed) == (8, 3)
    failed = df[df["status"] == "failed"]
    assert list(failed["run"]) == [2, 3, 6]
    for i in (2, 6):
        err = failed.set_index("run").loc[i, "error"]
        assert "max_sink_rate_m_s" in err and "campaign run" in err, err
    assert "metric refuses run 3" in failed.set_index("run").loc[3, "error"]
    ok = df[df["status"] == "ok"]
    assert len(ok) == 5 and ok["flight_time_s"].notna().all()
    assert failed["flight_time_s"].isna().all()
    # the same on Dask: failed runs do not stop the campaign either
    s2 = campaign.run_campaign(campaign.load_campaign(cfile), tmp_dir / "f2.csv", workers=1,
                               progress=False)
    assert (s2.ran, s2.failed) == (8, 3)


@pytest.mark.parametrize("mutate, where, what", [
    (lambda c: c.pop("runs"), "runs", "required"),
    (lambda c: c.update(seed=-1), "seed", "integer"),
    (lambda c: c.update(colour="red"), "colour", "unknown key"),
    (lambda c: c["parameters"].update(wind_speed_m_s={"uniform": [5, 1]}), "parameters.wind_speed_m_s.uniform",
     "low <= high"),
    (lambda c: c["parameters"].update(wind_speed_m_s={"uniform": [0, 500]}),
     "parameters.wind_speed_m_s.uniform[1]", "outside [0, 100]"),
    (lambda c: c["parameters"].update(turbulence={"choice": ["light", "hurricane"]}),
     "parameters.turbulence.choice[1]", "'hurricane' is not one of"),
    (lambda c: c["parameters"].update(turbulence={"normal": [0, 1]}), "parameters.turbulence.normal",
     "use choice"),
    (lambda c: c["parameters"].update(gust={"uniform": [0, 1]}), "parameters.gust", "unknown parameter"),
    (lambda c: c["parameters"].update(wind_from_deg={"normal": [0, 1], "uniform": [0, 1]}),
     "parameters.wind_from_deg", "exactly one of"),
    (lambda c: c["parameters"].update(mass_offset_kg={"normal": [0, -2]}), "parameters.mass_offset_kg.normal[1]",
     "negative"),
    (lambda c: c["parameters"].update(turbulence={"choice": ["none", "light"], "weights": [1]}),
     "parameters.turbulence.weights", "non-negative numbers"),
    (lambda c: c["metrics"].append({"type": "loiter_quality"}), "metrics[6].type", "is not one of"),
    (lambda c: c["metrics"].append({"type": "min_altitude", "reference": "sea"}), "metrics[6].reference",
     "is not one of msl, agl"),
    (lambda c: c["metrics"].append({"type": "python", "name": "x", "function": "nofile.py:f"}),
     "metrics[6].function", "is not a file"),
    (lambda c: c["metrics"].append({"type": "flight_time"}), "metrics[6].name", "already used"),
    (lambda c: c["parameters"].pop("failure_time_s"), "parameters.failure_kind", "needs a failure_time_s"),
])
def test_bad_campaign_files_name_file_and_json_path(data_dir, tmp_dir, mutate, where, what):
    spec = short_campaign(data_dir)
    mutate(spec)
    cfile = write(tmp_dir / "bad.json", spec)
    with pytest.raises(campaign.CampaignError) as e:
        campaign.load_campaign(cfile)
    msg = str(e.value)
    assert msg.startswith(f"{cfile}: {where}:"), msg
    assert what in msg, msg


def test_bad_campaign_syntax_and_scenario_errors(data_dir, tmp_dir):
    cfile = tmp_dir / "syntax.json"
    cfile.write_text('{\n  "runs": 3,\n  "seed": 1 // comment\n  "scenario": "x"\n}\n')
    with pytest.raises(campaign.CampaignError, match=r"syntax\.json:4:3: campaign file is not valid JSON"):
        campaign.load_campaign(cfile)
    # a scenario path that is not in the template, and a missing template
    spec = short_campaign(data_dir)
    spec["parameters"]["scenario:vehicles[3].max_sink_rate_m_s"] = 2.0
    c = campaign.load_campaign(write(tmp_dir / "p.json", spec))
    row, _ = campaign.run_one(campaign.make_job(c), 0)
    assert row["status"] == "failed" and "no element [3]" in row["error"], row["error"]
    spec = short_campaign(data_dir, scenario="missing.json")
    c = campaign.load_campaign(write(tmp_dir / "m.json", spec))
    with pytest.raises(campaign.CampaignError, match=r"missing\.json: cannot read the scenario file"):
        campaign.make_job(c)
    # the command line reports it as an error, exit status 2
    p = subprocess.run([sys.executable, "-m", "avsim.campaign", "check", str(tmp_dir / "m.json")],
                       capture_output=True, text=True, env=dict(os.environ))
    assert p.returncode == 2 and "avsim-campaign: error:" in p.stderr and "missing.json" in p.stderr


def test_mass_cg_and_start_offsets_reach_the_flight_model(data_dir, tmp_dir):
    base = short_campaign(data_dir, runs=1, parameters={})
    job0 = campaign.make_job(campaign.load_campaign(write(tmp_dir / "a.json", base)))
    w0, v0, *_ = campaign_run.build_world(job0, 0)
    m0 = v0.vehicle.model
    def world_with(params, name):
        spec = short_campaign(data_dir, runs=1, parameters=params)
        job = campaign.make_job(campaign.load_campaign(write(tmp_dir / name, spec)))
        return campaign_run.build_world(job, 0)

    w1, v1, *_ = world_with({"mass_offset_kg": 12.5, "start_north_m": 250.0, "start_altitude_m": -100.0},
                            "b.json")
    mass0, mass1 = v0.vehicle.truth.mass_kg, v1.vehicle.truth.mass_kg
    assert mass1 - mass0 == pytest.approx(12.5, abs=1e-6)
    # the empty CG moves 0.05 m aft: the whole aircraft's CG by 0.05 * empty / total
    w2, v2, *_ = world_with({"cg_offset_x_m": 0.05}, "c.json")
    empty_kg = m0.definition.empty_mass_kg
    assert empty_kg == pytest.approx(225.0)  # tactical_uav.xml
    assert v2.vehicle.truth.mass_kg == pytest.approx(mass0, abs=1e-9)
    dx_in = v2.vehicle.model["inertia/cg-x-in"] - m0["inertia/cg-x-in"]
    assert dx_in == pytest.approx(0.05 / 0.0254 * empty_kg / mass0, rel=1e-6)
    t0, t1 = v0.vehicle.truth, v1.vehicle.truth
    north_m = (t1.latitude_geod_rad - t0.latitude_geod_rad) * campaign_run.EARTH_RADIUS_M
    assert north_m == pytest.approx(250.0, abs=0.5)
    assert t1.altitude_msl_m - t0.altitude_msl_m == pytest.approx(-100.0, abs=1.0)
    # the mission stays where the template puts it (origin pinned to the template's start)
    m_a, m_b = v0.vehicle.mission, v1.vehicle.mission
    assert m_b.origin_latitude_rad == pytest.approx(m_a.origin_latitude_rad, abs=1e-12)
    assert m_b.origin_longitude_rad == pytest.approx(m_a.origin_longitude_rad, abs=1e-12)


def test_plots_and_trajectories(data_dir, tmp_dir):
    spec = short_campaign(data_dir, runs=6)
    cfile = write(tmp_dir / "p.json", spec)
    c = campaign.load_campaign(cfile)
    results = tmp_dir / "p.csv"
    campaign.run_campaign(c, results, executor="loop", trajectories=True, progress=False)
    df = campaign.load_results(results)
    files = campaign.plots.plot_all(df, c, tmp_dir / "plots")
    names = sorted(f.name for f in files)
    assert "dispersion_impact.png" in names and "histograms.png" in names
    assert "success_mission_completed_vs_wind_speed_m_s.png" in names
    for f in files:
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f.stat().st_size > 5000
    # ellipse of a known cloud: axes along x and y with sigma 1 and 3, 95 % -> sqrt(5.991) sigma
    import numpy as np
    rng = np.random.default_rng(1)
    x, y = rng.normal(0, 1, 20000), rng.normal(0, 3, 20000)
    centre, axes, _ = campaign.plots.confidence_ellipse(x, y, 0.95)
    assert sorted(axes) == pytest.approx([math.sqrt(5.991) * 1, math.sqrt(5.991) * 3], rel=0.03)
    # one trajectory per run, its last row the touchdown of a landed run
    tdir = campaign.trajectory_dir(results)
    assert sorted(p.name for p in tdir.iterdir()) == [f"run_{i:06d}.npz" for i in range(6)]
    t = np.load(tdir / "run_000000.npz")
    assert t["time_s"][-1] == pytest.approx(df.loc[0, "flight_time_s"], abs=1e-9)
    assert t["on_ground"][-1] == float(df.loc[0, "impact_landed"])
    rows = campaign.plots.success_table(df, "turbulence", "mission_completed")
    assert sum(r[2] for r in rows) == 6


def test_parse_scenario_binding(data_dir):
    from avsim import sim
    f = data_dir / "scenarios" / "default.json"
    a = sim.load_scenario(f, data_dir)
    b = sim.parse_scenario(f.read_text(), "default text", data_dir)
    assert a.vehicle_ids == b.vehicle_ids == ["uav-1"]
    assert (a.world.seed, a.end_s) == (b.world.seed, b.end_s) == (4586, 1500.0)
    assert b.world.wind_speed_m_s == pytest.approx(5.0)
    wa, wb = sim.World(a), sim.World(b)
    wa.run_until(2.0)
    wb.run_until(2.0)
    assert wa.vehicle(0).state_array().tolist() == wb.vehicle(0).state_array().tolist()
    # without data_dir, load_scenario takes the file's own (default "..": data/), whatever the
    # current folder (the binding's default used to be Path("."))
    c = sim.load_scenario(f)
    assert pathlib.Path(c.data_dir).resolve() == data_dir.resolve()
    assert len(sim.World.from_scenario_file(f)) == 1
    with pytest.raises(sim.Error, match=r"my text.*wind\.speed_m_s"):
        sim.parse_scenario('{"wind": {"speed_m_s": 500}, "vehicles": []}', "my text", data_dir)


def test_world_seed_parameter_holds_turbulence_and_sensor_noise(data_dir, tmp_dir):
    # moderate turbulence, nothing else drawn: with the run seed as the world seed two runs
    # differ; with a fixed world_seed they are the same flight (the row's seed still differs)
    def rows(params, name):
        spec = short_campaign(data_dir, runs=2, end_s=20,
                              parameters={"turbulence": "moderate", **params})
        job = campaign.make_job(campaign.load_campaign(write(tmp_dir / name, spec)))
        return [campaign.run_one(job, i, keep_trajectory=True) for i in range(2)]

    (r0, t0), (r1, t1) = rows({}, "a.json")
    assert r0["status"] == r1["status"] == "ok"
    assert r0["seed"] != r1["seed"] and not (t0["phi_rad"] == t1["phi_rad"]).all()
    (s0, u0), (s1, u1) = rows({"world_seed": {"value": 4586}}, "b.json")
    assert s0["seed"] != s1["seed"]
    assert (u0["phi_rad"] == u1["phi_rad"]).all() and (u0["latitude_rad"] == u1["latitude_rad"]).all()
    with pytest.raises(campaign.CampaignError, match=r"parameters\.world_seed\.uniform: world_seed takes integers"):
        campaign.load_campaign(write(tmp_dir / "c.json", short_campaign(
            data_dir, parameters={"world_seed": {"uniform": [0, 10]}})))


def test_progress_bar_on_a_terminal():
    import io

    class Tty(io.StringIO):
        def isatty(self):
            return True

    out = Tty()
    bar = campaign.execute.Progress(4, 1, stream=out)
    for status in ("ok", "failed", "ok"):
        bar.update(status)
    bar.close()
    text = out.getvalue()
    assert "4/4 runs, 1 failed" in text and text.endswith("\n")
    quiet = io.StringIO()  # not a terminal: silent
    bar = campaign.execute.Progress(4, 0, stream=quiet)
    bar.update("ok")
    bar.close()
    assert quiet.getvalue() == ""


def _dask_command(name):
    """dask-scheduler / dask-worker: the command on PATH, else Debian's module."""
    exe = shutil.which(name)
    if exe:
        return [exe]
    return [sys.executable, "-m", {"dask-scheduler": "distributed.cli.dask_scheduler",
                                   "dask-worker": "distributed.cli.dask_worker"}[name]]


def _stop(procs):
    """Stops processes this test started (each in a session of its own: its worker children go
    with it), pass or fail."""
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    for p in procs:
        try:  # whatever is left of the session (a nanny's worker)
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def test_campaign_on_a_scheduler_and_workers_started_apart(data_dir, tmp_dir):
    # dask-scheduler and two dask-worker processes, as on a cluster, on a free local port (the
    # scheduler picks it and writes it to its scheduler file); avsim-campaign run --scheduler
    # tcp://127.0.0.1:PORT flies the campaign on them.
    (tmp_dir / "pid_metric.py").write_text("import os\ndef pid(trajectory, run):\n    return float(os.getpid())\n")
    spec = short_campaign(data_dir, runs=8)
    spec["metrics"].append({"type": "python", "name": "pid", "function": "pid_metric.py:pid"})
    cfile = write(tmp_dir / "tcp.json", spec)
    env = dict(os.environ)
    env.update(campaign.execute.dask_environment())
    sched_file = tmp_dir / "scheduler.json"
    procs = []
    try:
        procs.append(subprocess.Popen(
            _dask_command("dask-scheduler") + ["--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                               "--scheduler-file", str(sched_file)],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True))
        deadline = time.monotonic() + 90
        address = None
        while time.monotonic() < deadline and address is None:
            assert procs[0].poll() is None, "dask-scheduler exited"
            try:
                address = json.loads(sched_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                time.sleep(0.2)
        assert address and address.startswith("tcp://127.0.0.1:"), address
        for k in range(2):
            procs.append(subprocess.Popen(
                _dask_command("dask-worker") + [address, "--nworkers", "1", "--nthreads", "1",
                                                "--no-dashboard", "--name", f"w{k}",
                                                "--local-directory", str(tmp_dir / f"w{k}")],
                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True))
        from distributed import Client
        with Client(address, timeout="60s") as cl:
            cl.wait_for_workers(2, timeout=120)
            assert sorted(w["name"] for w in cl.scheduler_info()["workers"].values()) == ["w0", "w1"]
        results = tmp_dir / "tcp.csv"
        p = subprocess.run([sys.executable, "-m", "avsim.campaign", "run", str(cfile), "-o", str(results),
                            "--scheduler", address, "--no-progress", "--batch", "1"],
                           env=env, capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        assert "8 runs flown (0 failed), 0 already there, 8 in the campaign" in p.stdout, p.stdout
        df = campaign.load_results(results)
        assert list(df["run"]) == list(range(8)) and (df["status"] == "ok").all()
        assert df["flight_time_s"].between(10, 60.05).all()
        # rows as a plain loop in this process gives them, value for value
        job = campaign.make_job(campaign.load_campaign(cfile))
        lines = results.read_text().splitlines()
        header = lines[0].split(",")
        for line in lines[1:]:
            written = dict(zip(header, line.split(",")))
            row, _ = campaign.run_one(job, int(written["run"]))
            for col in header:
                if col not in ("wall_time_s", "pid"):
                    assert csv_value(row[col]) == written[col], (written["run"], col)
        # both worker processes flew runs (one task per run: the scheduler spreads them)
        with Client(address, timeout="60s") as cl:
            worker_pids = set(cl.run(os.getpid).values())
        pids = set(df["pid"].astype(int))
        assert pids == worker_pids and len(pids) == 2, (pids, worker_pids)
    finally:
        _stop(procs)
    # an address where no scheduler listens: a clear error, exit status 2
    bad = subprocess.run([sys.executable, "-m", "avsim.campaign", "run", str(cfile), "-o",
                          str(tmp_dir / "none.csv"), "--scheduler", address, "--no-progress"],
                         env=env, capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and f"scheduler {address}: cannot connect" in bad.stderr, bad.stderr


def test_killed_campaign_resumes_without_flying_finished_runs_again(data_dir, tmp_dir):
    # SIGKILL (no clean-up at all) part-way through; the resumed campaign flies only the runs
    # without a row, and the file ends with exactly the rows of an uninterrupted campaign.
    (tmp_dir / "count_metric.py").write_text(
        "import os, time\n"
        "def flown(trajectory, run):\n"
        "    time.sleep(0.15)\n"
        "    with open(os.path.join(os.path.dirname(__file__), 'flown.log'), 'a') as fh:\n"
        "        fh.write(f\"{run['index']}\\n\")\n"
        "    return float(run['index'])\n")
    spec = short_campaign(data_dir, runs=16)
    spec["metrics"].append({"type": "python", "name": "index", "function": "count_metric.py:flown"})
    cfile = write(tmp_dir / "k.json", spec)
    results = tmp_dir / "k.csv"
    log = tmp_dir / "flown.log"
    cmd = [sys.executable, "-m", "avsim.campaign", "run", str(cfile), "-o", str(results), "--no-progress"]
    env = dict(os.environ, TMPDIR=str(tmp_dir))  # the local cluster's scratch space, left by the kill
    p = subprocess.Popen(cmd + ["--workers", "2", "--batch", "1"], env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and p.poll() is None:
            if results.exists() and len(results.read_text().splitlines()) >= 1 + 4:
                break
            time.sleep(0.02)
        assert p.poll() is None, "finished before the kill"
        os.killpg(p.pid, signal.SIGKILL)  # the command and its Dask workers, at once
        p.wait(timeout=30)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    text = results.read_text()
    kept = [l for l in text.splitlines()[1:] if text.endswith("\n") or l != text.splitlines()[-1]]
    done_before = {int(l.split(",")[0]) for l in kept}
    assert 4 <= len(done_before) < 16, done_before
    log.unlink()
    p2 = subprocess.run(cmd + ["--loop"], env=env, capture_output=True, text=True, timeout=300)
    assert p2.returncode == 0, p2.stderr
    assert f"{16 - len(done_before)} runs flown (0 failed), {len(done_before)} already there" in p2.stdout
    flown_again = sorted(int(x) for x in log.read_text().split())
    assert flown_again == sorted(set(range(16)) - done_before)  # no finished run flown twice
    # the same rows as an uninterrupted campaign (in a loop: the executor does not change a row)
    whole = tmp_dir / "whole.csv"
    campaign.run_campaign(campaign.load_campaign(cfile), whole, executor="loop", progress=False)

    def by_run(path):
        lines = path.read_text().splitlines()
        header = lines[0].split(",")
        w = header.index("wall_time_s")
        return lines[0], {l.split(",")[0]: l.split(",")[:w] + l.split(",")[w + 1:] for l in lines[1:]}

    h1, r1 = by_run(results)
    h2, r2 = by_run(whole)
    assert h1 == h2 and sorted(r1) == sorted(r2) and len(r1) == 16
    assert all(r1[k] == r2[k] for k in r1), [k for k in r1 if r1[k] != r2[k]]
