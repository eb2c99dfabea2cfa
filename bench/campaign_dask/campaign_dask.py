#!/usr/bin/python3
"""Benchmark (not a test): avsim.campaign runs per second on Dask distributed against a plain loop.

The campaign flies data/scenarios/default.json's survey mission for --flight-s seconds (default
60 s: "runs of 1 minute of flight") per run, with random wind, turbulence, start offsets, mass and
CG, and records the usual metrics. The same runs (same indices, same seeds) are flown by:
  loop        run_one(job, i) in a plain Python loop in this process (no Dask, no results file)
  local-1     run_campaign on a LocalCluster of 1 worker process (cluster made beforehand)
  local-2     the same with 2 worker processes
  tcp-2       a dask-scheduler and two dask-worker processes started here as separate programs
              over TCP on 127.0.0.1 (as a cluster would be), run_campaign(scheduler=...)
Printed: wall time, runs/s, and the Dask overhead as ratios: for one worker T(local-1)/T(loop)-1
(the same work on one core); for two, 2*rate(loop)/rate(...)-1 (0 = perfect scaling); and, as
wall times mean little on a loaded machine, the CPU time of every process of the side (this
client, the workers, a separate scheduler; psutil) against the loop's, CPU(side)/CPU(loop)-1.
Cluster start-up is timed separately. Each Dask side checks its rows against the loop's (same numbers).
Usage: campaign_dask.py [--runs N] [--flight-s S] [--reps R] [--data DIR] (PYTHONPATH must reach
the avsim package; dask-scheduler/dask-worker from Debian's python3-distributed.)"""
import argparse
import json
import os
import pathlib
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time

from avsim import campaign


def campaign_file(tmp, data, runs, flight_s):
    spec = {
        "name": "bench", "scenario": str(data / "scenarios" / "default.json"), "seed": 99,
        "runs": runs, "end_s": flight_s, "sample_every_s": 1,
        "parameters": {
            "wind_speed_m_s": {"uniform": [0, 10]}, "wind_from_deg": {"uniform": [0, 360]},
            "turbulence": {"choice": ["none", "light", "moderate"]},
            "start_north_m": {"normal": [0, 30]}, "start_east_m": {"normal": [0, 30]},
            "mass_offset_kg": {"normal": [0, 5]}, "cg_offset_x_m": {"normal": [0, 0.01]},
        },
        "metrics": [{"type": "mission_completed", "waypoint": 1}, "flight_time",
                    {"type": "distance_to_point", "name": "wp1_m", "north_m": 4000, "east_m": 0},
                    "worst_cross_track", "min_altitude"],
    }
    f = tmp / "bench.json"
    f.write_text(json.dumps(spec))
    return f


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rows_of(path):
    df = campaign.load_results(path)
    return df.drop(columns=["wall_time_s"]).to_dict("records")


def main():
    here = pathlib.Path(__file__).resolve()
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("--flight-s", type=float, default=60.0)
    ap.add_argument("--reps", type=int, default=3, help="repetitions of each side (median reported)")
    ap.add_argument("--data", type=pathlib.Path, default=here.parents[2] / "data")
    a = ap.parse_args()
    from distributed import Client, LocalCluster
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="avsim-campaign-bench-"))
    procs = []
    try:
        cfile = campaign_file(tmp, a.data.resolve(), a.runs, a.flight_s)
        c = campaign.load_campaign(cfile)
        job = campaign.make_job(c)
        times = {}

        import psutil
        cpu = {}
        pids = {}

        def cpu_s(pid_list):
            total = 0.0
            for pid in pid_list:
                t = psutil.Process(pid).cpu_times()
                total += t.user + t.system
            return total

        def loop():
            c0 = cpu_s([os.getpid()])
            t0 = time.perf_counter()
            for i in range(c.runs):
                campaign.run_one(job, i)
            cpu.setdefault("loop", []).append(cpu_s([os.getpid()]) - c0)
            return time.perf_counter() - t0

        def on(client, name):
            out = tmp / f"{name}.csv"
            c0 = cpu_s(pids[name])
            s = campaign.run_campaign(c, out, client=client, overwrite=True, progress=False)
            cpu.setdefault(name, []).append(cpu_s(pids[name]) - c0)
            assert s.failed == 0 and s.ran == c.runs, s
            return s.wall_s, out

        campaign.run_one(job, 0)  # warm this process (imports, first aircraft load)
        clients = {}
        startup = {}
        for n in (1, 2):
            t0 = time.perf_counter()
            import dask
            with dask.config.set(campaign.execute.LOCAL_CLUSTER_CONFIG):  # as run_campaign's own
                cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                       dashboard_address=":0", silence_logs=40,
                                       local_directory=str(tmp))
            cl = Client(cluster)
            cl.run(lambda: __import__("avsim.campaign"))
            startup[f"local-{n}"] = time.perf_counter() - t0
            clients[f"local-{n}"] = (cl, cluster)
        port = free_port()
        env = dict(os.environ)
        t0 = time.perf_counter()
        procs.append(subprocess.Popen(["dask-scheduler", "--host", "127.0.0.1", "--port", str(port),
                                       "--no-dashboard"], env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        for _ in range(2):
            procs.append(subprocess.Popen(["dask-worker", f"tcp://127.0.0.1:{port}", "--nworkers", "1",
                                           "--nthreads", "1", "--no-dashboard", "--no-nanny",
                                           "--local-directory", str(tmp)], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        tcp = Client(f"tcp://127.0.0.1:{port}", timeout="30s")
        tcp.wait_for_workers(2, timeout=60)
        tcp.run(lambda: __import__("avsim.campaign"))
        startup["tcp-2"] = time.perf_counter() - t0
        clients["tcp-2"] = (tcp, None)
        for name, (cl, _) in clients.items():
            pids[name] = [os.getpid()] + list(cl.run(os.getpid).values())
        # (a LocalCluster's scheduler and nannies live in this process; the TCP scheduler does not)
        pids["tcp-2"].append(procs[0].pid)
        # warm every worker (first aircraft load) with one throw-away campaign
        for name, (cl, _) in clients.items():
            campaign.run_campaign(c, tmp / "warm.csv", client=cl, overwrite=True, progress=False,
                                  max_runs=4)
        # the idle CPU of each side (its background: heartbeats, monitors, event loops) per
        # wall second, to tell it from the cost per run
        idle = {}
        for name in clients:
            c0, t0 = cpu_s(pids[name]), time.perf_counter()
            time.sleep(3.0)
            idle[name] = (cpu_s(pids[name]) - c0) / (time.perf_counter() - t0)
        reference = None
        for rep in range(a.reps):  # in rotation, so machine load hits every side alike
            times.setdefault("loop", []).append(loop())
            for name, (cl, _) in clients.items():
                t, out = on(cl, name)
                times.setdefault(name, []).append(t)
                rows = rows_of(out)
                if reference is None:
                    reference = rows
                assert rows == reference, f"{name}: rows differ from the first side's"
        for cl, cluster in clients.values():
            cl.close()
            if cluster is not None:
                cluster.close()
        med = {k: statistics.median(v) for k, v in times.items()}
        rate = {k: c.runs / v for k, v in med.items()}
        print(f"campaign_dask: {c.runs} runs of {a.flight_s:g} s of flight (default.json survey), "
              f"median of {a.reps}; machine: {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}")
        mcpu = {k: statistics.median(v) for k, v in cpu.items()}
        print(f"{'side':10s} {'wall s':>8s} {'runs/s':>8s} {'overhead':>9s} {'CPU s':>7s} {'CPU ovh':>8s}"
              f"  start-up s")
        for k in ("loop", "local-1", "local-2", "tcp-2"):
            if k == "loop":
                ov = ""
            elif k == "local-1":
                ov = f"{med[k] / med['loop'] - 1:+.1%}"
            else:
                ov = f"{2 * rate['loop'] / rate[k] - 1:+.1%}"
            cov = "" if k == "loop" else f"{mcpu[k] / mcpu['loop'] - 1:+.1%}"
            print(f"{k:10s} {med[k]:8.2f} {rate[k]:8.2f} {ov:>9s} {mcpu[k]:7.2f} {cov:>8s}"
                  f"  {startup.get(k, 0.0):.2f}")
        print(f"per run: loop {1000 * med['loop'] / c.runs:.1f} ms wall, {1000 * mcpu['loop'] / c.runs:.1f} ms CPU")
        print("Dask's CPU split into its idle background (per wall second) and its cost per run "
              "(the rest); quiet = the overhead this gives on an unloaded machine, where a side's "
              "wall time is the loop's CPU time / workers:")
        print(f"{'side':10s} {'idle CPU/s':>10s} {'per run ms':>10s} {'quiet ovh':>9s}")
        for k, n in (("local-1", 1), ("local-2", 2), ("tcp-2", 2)):
            per_run = (mcpu[k] - idle[k] * med[k] - mcpu["loop"]) / c.runs
            # a negative cost per run is below what the machine's noise resolves: counted as 0
            quiet = (max(per_run, 0.0) * c.runs + idle[k] * mcpu["loop"] / n) / mcpu["loop"]
            print(f"{k:10s} {idle[k]:10.3f} {1000 * per_run:+10.2f} {quiet:+9.1%}")
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
