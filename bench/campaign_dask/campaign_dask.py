#!/usr/bin/python3
"""Benchmark (not a test): avsim.campaign runs per second on Dask distributed against a plain loop.

The campaign flies data/scenarios/default.json's survey mission for --flight-s seconds (default
60 s: "runs of 1 minute of flight") per run, with random wind, turbulence, start offsets, mass and
CG, and records the usual metrics. The same runs (same indices, same seeds) are flown by:
  loop        run_one(job, i) in a plain Python loop in this process (no Dask, no results file)
  dflt-1      run_campaign on a LocalCluster of 1 worker process with Dask's default settings
              (profiler, work stealing, fast monitors), to show what LOCAL_CLUSTER_CONFIG saves
  local-1     run_campaign on a LocalCluster of 1 worker process (cluster made beforehand, with
              avsim.campaign's LOCAL_CLUSTER_CONFIG, as run_campaign makes it)
  local-2     the same with 2 worker processes
  tcp-2       a dask-scheduler and two dask-worker processes started here as separate programs
              over TCP on 127.0.0.1 (as a cluster would be), run_campaign(scheduler=...); they get
              the same settings through DASK_* environment variables (execute.dask_environment())
Each side is started alone (a LocalCluster's scheduler and nannies live in this process: two at
once would bill each other's background), warmed, and measured in turn with the plain loop, so
the machine's load hits both alike. Printed per side: wall time, runs/s, the wall overhead (one
worker: T(side)/T(loop)-1; two: 2 T(side)/T(loop)-1, 0 = perfect scaling), the CPU overhead (CPU
of every process of the side, psutil, against the loop thread's CPU), and Dask's own CPU: all of
the side's CPU minus what the workers' threads spent inside run_one (counted on the workers), so
that the load's effect on the runs' own speed cancels; then the idle background per second, the
cost per run beyond it, and "quiet": the overhead those two give on an unloaded machine. Cluster
start-up is timed separately. Each side checks its rows against the first's (same numbers).
Usage: campaign_dask.py [--runs N] [--flight-s S] [--reps R] [--batch B] [--sides LIST] [--data DIR]
(PYTHONPATH must reach the avsim package; dask-scheduler/dask-worker from Debian's python3-distributed.)"""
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


def count_run_cpu():
    """On a worker: wrap avsim.campaign.execute.run_one so that the CPU time of its thread inside
    the runs adds up in execute.RUN_CPU_S (what the runs cost there, without Dask's part)."""
    from avsim.campaign import execute
    if getattr(execute, "RUN_CPU_S", None) is None:
        inner = execute.run_one

        def counted(job, index, **kw):
            c0 = time.thread_time()
            try:
                return inner(job, index, **kw)
            finally:
                execute.RUN_CPU_S += time.thread_time() - c0
        execute.RUN_CPU_S = 0.0
        execute.run_one = counted


def run_cpu_s():
    from avsim.campaign import execute
    return execute.RUN_CPU_S


def cpu_s(pid_list):
    """CPU time (user + system) of these processes so far [s]."""
    import psutil
    total = 0.0
    for pid in pid_list:
        t = psutil.Process(pid).cpu_times()
        total += t.user + t.system
    return total


class Side:
    """One Dask set-up, alive only while it is measured (a LocalCluster's scheduler and nannies
    live in this process: two alive at once would bill each other's background)."""

    def __init__(self, name, workers, tmp, config=None, tcp=False):
        self.name, self.workers, self.tmp, self.config, self.tcp = name, workers, tmp, config, tcp
        self.procs, self.cluster, self.client = [], None, None

    def start(self):
        import dask
        from distributed import Client, LocalCluster
        t0 = time.perf_counter()
        if not self.tcp:
            with dask.config.set(self.config):  # as run_campaign makes its own
                self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                            dashboard_address=":0", silence_logs=40,
                                            local_directory=str(self.tmp))
                self.client = Client(self.cluster)
        else:
            port = free_port()
            env = dict(os.environ)
            env.update(campaign.execute.dask_environment(self.config))
            self.procs.append(subprocess.Popen(
                ["dask-scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], env=env,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            for _ in range(self.workers):
                self.procs.append(subprocess.Popen(
                    ["dask-worker", f"tcp://127.0.0.1:{port}", "--nworkers", "1", "--nthreads", "1",
                     "--no-dashboard", "--no-nanny", "--local-directory", str(self.tmp)], env=env,
                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            self.client = Client(f"tcp://127.0.0.1:{port}", timeout="30s")
            self.client.wait_for_workers(self.workers, timeout=60)
        self.client.run(count_run_cpu)
        self.startup_s = time.perf_counter() - t0
        # this process (client; a LocalCluster's scheduler and nannies), the workers, and a
        # separate scheduler
        self.pids = [os.getpid()] + list(self.client.run(os.getpid).values())
        if self.tcp:
            self.pids.append(self.procs[0].pid)

    def stop(self):
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        for p in reversed(self.procs):
            p.terminate()
        for p in reversed(self.procs):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.procs, self.cluster, self.client = [], None, None


def main():
    here = pathlib.Path(__file__).resolve()
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("--flight-s", type=float, default=60.0)
    ap.add_argument("--reps", type=int, default=3, help="repetitions of each side (median reported)")
    ap.add_argument("--batch", type=int, help="runs per Dask task (default: run_campaign's)")
    ap.add_argument("--sides", default="dflt-1,local-1,local-2,tcp-2",
                    help="comma-separated sides to measure (default all)")
    ap.add_argument("--data", type=pathlib.Path, default=here.parents[2] / "data")
    a = ap.parse_args()
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="avsim-campaign-bench-"))
    quiet = campaign.execute.LOCAL_CLUSTER_CONFIG
    all_sides = {"dflt-1": Side("dflt-1", 1, tmp, {}), "local-1": Side("local-1", 1, tmp, quiet),
                 "local-2": Side("local-2", 2, tmp, quiet), "tcp-2": Side("tcp-2", 2, tmp, quiet, tcp=True)}
    names = [n for n in a.sides.split(",") if n]
    for n in names:
        if n not in all_sides:
            ap.error(f"--sides: '{n}' is not one of {', '.join(all_sides)}")
    side = None
    try:
        cfile = campaign_file(tmp, a.data.resolve(), a.runs, a.flight_s)
        c = campaign.load_campaign(cfile)
        job = campaign.make_job(c)

        def loop():
            # the loop's CPU is this thread's alone (a LocalCluster alive in this process must
            # not be billed to it); @return (wall s, CPU s)
            c0, t0 = time.thread_time(), time.perf_counter()
            for i in range(c.runs):
                campaign.run_one(job, i)
            return time.perf_counter() - t0, time.thread_time() - c0

        def on(sd):
            out = tmp / f"{sd.name}.csv"
            c0 = cpu_s(sd.pids)
            r0 = sum(sd.client.run(run_cpu_s).values())
            s = campaign.run_campaign(c, out, client=sd.client, overwrite=True, progress=False,
                                      batch=a.batch)
            cpu_used = cpu_s(sd.pids) - c0
            in_runs = sum(sd.client.run(run_cpu_s).values()) - r0
            assert s.failed == 0 and s.ran == c.runs, s
            return s.wall_s, cpu_used, in_runs, out

        campaign.run_one(job, 0)  # warm this process (imports, first aircraft load)
        res = {}
        reference = None
        for name in names:
            side = all_sides[name]
            side.start()
            # warm every worker (first aircraft load) with one throw-away campaign
            campaign.run_campaign(c, tmp / "warm.csv", client=side.client, overwrite=True,
                                  progress=False, max_runs=4 * side.workers, batch=1)
            # the idle CPU of the side (heartbeats, monitors, event loops) per wall second
            c0, t0 = cpu_s(side.pids), time.perf_counter()
            time.sleep(3.0)
            idle = (cpu_s(side.pids) - c0) / (time.perf_counter() - t0)
            r = {"loop_wall": [], "loop_cpu": [], "wall": [], "cpu": [], "in_runs": [], "outside": []}
            for rep in range(a.reps):  # the loop and the side in turn, so load hits both alike
                w, cp = loop()
                r["loop_wall"].append(w)
                r["loop_cpu"].append(cp)
                w, cp, in_runs, out = on(side)
                r["wall"].append(w)
                r["cpu"].append(cp)
                r["in_runs"].append(in_runs)
                r["outside"].append((cp - in_runs) / in_runs)
                rows = rows_of(out)
                if reference is None:
                    reference = rows
                assert rows == reference, f"{name}: rows differ from the first side's"
            r = {k: statistics.median(v) for k, v in r.items()}
            r["idle"], r["startup"], r["workers"] = idle, side.startup_s, side.workers
            res[name] = r
            side.stop()
            side = None
        print(f"campaign_dask: {c.runs} runs of {a.flight_s:g} s of flight (default.json survey), "
              f"median of {a.reps}, batch {a.batch or 'default'}; machine: {os.cpu_count()} cores, "
              f"load {os.getloadavg()[0]:.1f}")
        print("Each side is measured alone, in turn with a plain loop of the same runs (loop columns).")
        print(f"{'side':8s} {'loop s':>7s} {'wall s':>7s} {'runs/s':>7s} {'wall ovh':>9s} {'loop CPU':>8s} "
              f"{'CPU s':>6s} {'CPU ovh':>8s} {'idle/s':>7s} {'start s':>7s}")
        for name, r in res.items():
            n = r["workers"]
            # one worker: the same work on one core; two: 0 = perfect scaling
            wall_ovh = n * r["wall"] / r["loop_wall"] - 1 if n > 1 else r["wall"] / r["loop_wall"] - 1
            print(f"{name:8s} {r['loop_wall']:7.2f} {r['wall']:7.2f} {c.runs / r['wall']:7.2f} "
                  f"{wall_ovh:+9.1%} {r['loop_cpu']:8.2f} {r['cpu']:6.2f} "
                  f"{r['cpu'] / r['loop_cpu'] - 1:+8.1%} {r['idle']:7.3f} {r['startup']:7.2f}")
        print("Wall overhead: T(side)/T(loop) - 1 for one worker; 2 T(side)/T(loop) - 1 for two (on a "
              "loaded 2-core machine this measures the machine). CPU overhead: CPU of every process of "
              "the side (client, workers, scheduler) against the loop's, which the load does not change.")
        print("Dask's own CPU: every process of the side minus the CPU its workers' threads spent "
              "inside run_one (counted there), against the latter - immune to the load's effect on "
              "the runs' own speed (the loop's counterpart is 0):")
        print(f"{'side':8s} {'in runs s':>9s} {'outside s':>9s} {'Dask CPU':>8s} {'per run ms':>10s}")
        for name, r in res.items():
            print(f"{name:8s} {r['in_runs']:9.2f} {r['cpu'] - r['in_runs']:9.2f} {r['outside']:+8.1%} "
                  f"{1000 * (r['cpu'] - r['in_runs']) / c.runs:10.2f}")
        print("quiet = the CPU overhead on an unloaded machine, where the side's wall time is the "
              "loop's CPU / workers: idle background over that time plus the cost per run:")
        print(f"{'side':8s} {'per run ms':>10s} {'quiet ovh':>9s}")
        for name, r in res.items():
            # Dask's CPU beyond its idle background, per run (against the runs' own CPU counted
            # on the workers, so that the load's effect on the runs' speed cancels)
            per_run = (r["cpu"] - r["idle"] * r["wall"] - r["in_runs"]) / c.runs
            # a negative cost per run is below what the machine's noise resolves: counted as 0
            q = (max(per_run, 0.0) * c.runs + r["idle"] * r["in_runs"] / r["workers"]) / r["in_runs"]
            print(f"{name:8s} {1000 * per_run:+10.2f} {q:+9.1%}")
        print(f"per run: loop {1000 * statistics.median([r['loop_wall'] for r in res.values()]) / c.runs:.1f}"
              f" ms wall, {1000 * statistics.median([r['loop_cpu'] for r in res.values()]) / c.runs:.1f} ms CPU")
    finally:
        if side is not None:
            side.stop()
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
