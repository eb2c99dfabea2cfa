"""Running a campaign: on Dask distributed (a local cluster by default, or a scheduler's address),
or in a plain loop; the results file (CSV, one row per run, appended as runs finish) and resuming.

The results file starts with a header: ``run, seed, status, error, wall_time_s``, the parameters
in the campaign file's order, then the metric columns. Rows are appended (and flushed) in the order
runs finish; ``load_results`` reads the file into a pandas DataFrame sorted by run. Resuming reads
the rows already there (a last line cut short by an interruption is dropped), checks that the
file belongs to this campaign (same columns, and every row's seed is the run seed of this
campaign), and runs only the missing runs.
"""
import csv
import io
import math
import os
import pathlib
import shutil
import signal
import sys
import tempfile
import time

import numpy as np

from .run import make_job, run_one
from .spec import CampaignError, metric_columns, run_seed


# Dask settings of the local clusters run_campaign starts (and advised for a cluster's own
# dask-scheduler/dask-worker processes, see docs/campaigns.md). Runs are CPU-bound, take tens of
# milliseconds each, and nobody watches a dashboard, so Dask's background work is cut down:
# - the workers' statistical profiler (a thread that walks every thread's stack each 10 ms, also
#   while a run computes) is off: it was most of an idle worker's 3 % of a core;
# - work stealing (a scheduler callback each 100 ms) is off: the tasks are equal and few;
# - the active memory manager (each 2 s) is off: results are small rows, nothing is replicated;
# - the monitors tick less often (memory 5 s instead of 100 ms, system 10 s instead of 500 ms,
#   event-loop health 1 s instead of 20 ms, the cluster's repr and the client's scheduler info
#   10 s instead of 0.5 / 2 s).
# Measured on a 1-worker local cluster, idle: 4.2 % of a core with Dask's defaults, 0.7 % with
# these (bench/campaign_dask gives the overhead while running).
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.scheduler.work-stealing": False,
    "distributed.scheduler.active-memory-manager.start": False,
    "distributed.worker.memory.monitor-interval": "5s",
    "distributed.admin.system-monitor.interval": "10s",
    "distributed.admin.tick.interval": "1s",
    "distributed.deploy.cluster-repr-interval": "10s",
    "distributed.client.scheduler-info-interval": "10s",
}



def dask_environment(config=None):
    """The environment variables that give Dask processes started apart (dask-scheduler,
    dask-worker) the settings of `config` (default LOCAL_CLUSTER_CONFIG), e.g.
    ``DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False``. @return dict name -> value."""
    out = {}
    for key, value in (LOCAL_CLUSTER_CONFIG if config is None else config).items():
        name = "DASK_" + "__".join(part.upper().replace("-", "_") for part in key.split("."))
        out[name] = str(value)
    return out


def result_columns(campaign):
    """The results file's columns, in order."""
    cols = ["run", "seed", "status", "error", "wall_time_s"] + campaign.parameter_names()
    for m in campaign.metrics:
        cols += metric_columns(m)
    return cols


def trajectory_dir(results):
    """Folder of the per-run trajectories of a results file: ``<results>.trajectories/``."""
    results = pathlib.Path(results)
    return results.with_name(results.name + ".trajectories")


def _format(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "True" if v else "False"
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)
    return str(v)


class ResultsFile:
    """The CSV results file of one campaign, opened for appending rows."""

    def __init__(self, path, campaign, overwrite=False):
        self.path = pathlib.Path(path)
        self.columns = result_columns(campaign)
        self.done = {}  # run -> status of the rows already in the file
        if self.path.exists() and not overwrite:
            self._read_existing(campaign)
            self._fh = open(self.path, "a", newline="")
        else:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._fh = open(self.path, "w", newline="")
            self._write_line(self.columns)
        self._writer = None

    def _read_existing(self, campaign):
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            # an interrupted write: drop the partial last line
            cut = data.rfind(b"\n") + 1
            with open(self.path, "r+b") as fh:
                fh.truncate(cut)
            data = data[:cut]
        text = data.decode("utf-8")
        if not text:
            with open(self.path, "w", newline="") as fh:
                fh.write(",".join(self.columns) + "\r\n")
            return
        reader = csv.reader(io.StringIO(text))
        header = next(reader)
        if header != self.columns:
            raise CampaignError(f"{self.path}: its columns ({', '.join(header)}) are not this campaign's "
                                f"({', '.join(self.columns)}): another campaign's results? (--overwrite "
                                "starts it again)")
        for line_no, fields in enumerate(reader, start=2):
            if len(fields) != len(self.columns):
                raise CampaignError(f"{self.path}:{line_no}: {len(fields)} fields, expected {len(self.columns)}")
            try:
                run, seed = int(fields[0]), int(fields[1])
            except ValueError:
                raise CampaignError(f"{self.path}:{line_no}: run/seed are not integers") from None
            if not 0 <= run < campaign.runs or seed != run_seed(campaign.seed, run):
                raise CampaignError(f"{self.path}:{line_no}: run {run} with seed {seed} is not a run of "
                                    f"this campaign (seed {campaign.seed}, {campaign.runs} runs): another "
                                    "campaign's results? (--overwrite starts it again)")
            self.done[run] = fields[2]

    def _write_line(self, fields, flush=True):
        buf = io.StringIO()
        csv.writer(buf).writerow(fields)
        self._fh.write(buf.getvalue())
        if flush:
            self._fh.flush()

    def append(self, row, flush=True):
        """Appends a row; flush False leaves it in the buffer until flush() (a task's rows go
        together)."""
        self._write_line([_format(row.get(c)) for c in self.columns], flush)
        self.done[row["run"]] = row["status"]

    def flush(self):
        self._fh.flush()

    def close(self):
        self._fh.close()


class Progress:
    """A one-line progress bar on a terminal (stderr); silent otherwise unless forced."""

    def __init__(self, total, already, enabled=None, stream=None):
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.total, self.count, self.failed = total, already, 0
        self.start_count = already
        self.t0 = time.monotonic()
        self._last = 0.0

    def update(self, status):
        self.count += 1
        self.failed += status != "ok"
        now = time.monotonic()
        if self.enabled and (now - self._last > 0.1 or self.count == self.total):
            self._last = now
            done = self.count - self.start_count
            rate = done / max(now - self.t0, 1e-9)
            eta = (self.total - self.count) / rate if rate > 0 else float("inf")
            width = 30
            filled = int(width * self.count / max(self.total, 1))
            self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.count}/{self.total} runs"
                              f", {self.failed} failed, {rate:.1f} runs/s, ETA {eta:.0f} s ")
            self.stream.flush()

    def close(self):
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def _task(job, indices):
    # executed on a worker: a batch of runs, one after the other; the rows (and trajectories) go
    # back to the client, which writes them, with the CPU time the batch took on its thread (what
    # the next batches are sized by)
    c0 = time.thread_time()
    out = [run_one(job, i) for i in indices]
    return {"results": out, "cpu_s": time.thread_time() - c0}


# CPU time of work each Dask task aims at (batch None). Dask costs a few milliseconds of CPU per
# task (scheduler, worker and client together: 2-15 ms on this machine, the more the busier it
# is), 10-50 % of a run of 1 minute of flight (15-20 ms of CPU), so a task carries many runs: 1 s
# of CPU keeps that cost well under 1 % while rows still reach the results file every second or so
# from each worker on an idle machine. CPU rather than wall time, so that a loaded machine (where
# a run's wall time is several times its CPU) does not cut the campaign into more tasks.
TASK_TARGET_S = 1.0


class _Batcher:
    """Cuts the runs to do into Dask tasks as the campaign goes: one run per task (one per
    worker) until a task has come back, then as many runs as take `target_s` of CPU (from the CPU per run of the
    tasks so far), never more than an equal share of what is left per worker (so the workers
    end together); or always `fixed` runs when given."""

    def __init__(self, todo, workers, fixed=None, target_s=TASK_TARGET_S):
        self.todo, self.pos = list(todo), 0
        self.workers, self.fixed, self.target_s = max(1, workers), fixed, target_s
        self.cpu_s, self.timed = 0.0, 0

    def observe(self, runs, cpu_s):
        if runs > 0 and math.isfinite(cpu_s) and cpu_s >= 0.0:
            self.cpu_s += cpu_s
            self.timed += runs

    def size(self):
        remaining = len(self.todo) - self.pos
        if self.fixed is not None:
            return min(self.fixed, remaining)
        if self.timed == 0:
            return min(1, remaining)
        n = int(self.target_s / max(self.cpu_s / self.timed, 1e-6))
        return max(1, min(n, math.ceil(remaining / self.workers), remaining))

    def next(self):
        """@return the next task's run indices, or [] when every run has been handed out."""
        n = self.size()
        out = self.todo[self.pos:self.pos + n]
        self.pos += n
        return out


class Summary:
    """What run_campaign did: results (path), total runs, ran (this call), failed (this call),
    skipped (already in the file), wall_s, runs_per_s (this call)."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __repr__(self):
        return "Summary(" + ", ".join(f"{k}={v!r}" for k, v in self.__dict__.items()) + ")"


def _save_trajectory(results, index, traj):
    d = trajectory_dir(results)
    d.mkdir(parents=True, exist_ok=True)
    tmp = d / f"run_{index:06d}.tmp.npz"
    np.savez_compressed(tmp, **traj)
    os.replace(tmp, d / f"run_{index:06d}.npz")


def run_campaign(campaign, results, workers=2, scheduler=None, client=None, overwrite=False,
                 progress=None, trajectories=None, executor="dask", max_runs=None, batch=None,
                 task_s=TASK_TARGET_S):
    """Run a campaign, appending one row per finished run to `results` (CSV).

    @param campaign a Campaign (load_campaign) or the path of a campaign file.
    @param results the results file; when it exists (and not overwrite) the campaign resumes:
           only runs without a row are flown.
    @param workers worker processes of the local Dask cluster (when no scheduler or client).
    @param scheduler address of a running Dask scheduler, e.g. "tcp://host:8786".
    @param client an existing distributed.Client to use instead.
    @param progress True/False, or None: a progress bar when stderr is a terminal.
    @param trajectories True/False (None: the campaign file's "trajectories"): save each run's
           sampled trajectory as <results>.trajectories/run_NNNNNN.npz.
    @param executor "dask", or "loop" (in this process, one after the other; no Dask).
    @param max_runs stop after this many new runs (None: all).
    @param batch runs per Dask task (None: as many as take task_s of CPU, from the tasks done so
           far; the first task of each worker is one run); rows are written when their task
           ends.
    @param task_s CPU time of work per Dask task when batch is None (default 1 s): Dask's cost
           per task is shared by the runs of the task. Two tasks per worker are in flight.
    @return Summary. A failed run is a row with status "failed" and its error, not an exception.
    @throws CampaignError for a bad campaign or a results file of another campaign.
    """
    from .spec import load_campaign
    if not hasattr(campaign, "runs"):
        campaign = load_campaign(campaign)
    if executor not in ("dask", "loop"):
        raise CampaignError(f"executor: '{executor}' is not one of dask, loop")
    if batch is not None and (not isinstance(batch, int) or batch < 1):
        raise CampaignError(f"batch: {batch!r}: expected a whole number of runs, at least 1")
    if not (isinstance(task_s, (int, float)) and task_s > 0 and math.isfinite(task_s)):
        raise CampaignError(f"task_s: {task_s!r}: expected a positive number of seconds")
    job = make_job(campaign)
    keep = campaign.trajectories if trajectories is None else bool(trajectories)
    job.trajectories = keep
    out = ResultsFile(results, campaign, overwrite=overwrite)
    todo = [i for i in range(campaign.runs) if i not in out.done]
    if max_runs is not None:
        todo = todo[:max_runs]
    bar = Progress(campaign.runs, len(out.done), progress)
    skipped = len(out.done)
    failed = ran = 0
    t0 = time.perf_counter()

    def record(row, traj, flush=True):
        nonlocal failed, ran
        if traj is not None:
            _save_trajectory(results, row["run"], traj)
        out.append(row, flush)
        ran += 1
        failed += row["status"] != "ok"
        bar.update(row["status"])

    own_cluster = own_client = own_space = None
    previous_sigterm = None
    try:
        if threading_main():
            previous_sigterm = signal.signal(signal.SIGTERM, _sigterm_as_interrupt)
        if not todo:
            pass
        elif executor == "loop":
            for i in todo:
                record(*run_one(job, i))
        else:
            from distributed import Client, LocalCluster, as_completed
            if client is None:
                if scheduler:
                    try:
                        client = own_client = Client(scheduler, timeout="20s")
                    except (OSError, TimeoutError) as e:
                        raise CampaignError(f"scheduler {scheduler}: cannot connect ({e})") from None
                else:
                    import dask
                    # the workers' scratch space in a folder of our own, removed at the end
                    own_space = tempfile.mkdtemp(prefix="avsim-campaign-dask-")
                    with dask.config.set(LOCAL_CLUSTER_CONFIG):  # read when each part starts
                        own_cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                                   processes=True, dashboard_address=":0",
                                                   silence_logs=40, local_directory=own_space)
                        client = own_client = Client(own_cluster)
            job_future = client.scatter(job, broadcast=True, hash=False)
            nworkers = max(1, sum(client.nthreads().values()))
            batcher = _Batcher(todo, nworkers, batch, task_s)
            tag = f"{os.getpid()}-{id(job)}-{time.monotonic_ns()}"
            batch_of = {}

            def submit():
                b = batcher.next()
                if not b:
                    return None
                f = client.submit(_task, job_future, b, pure=False,
                                  key=f"avsim-campaign-runs-{b[0]}-{b[-1]}-{tag}")
                batch_of[f.key] = b
                return f

            # one run per worker first (to time a run); then two tasks per worker in flight, so
            # that each worker has its next task while one runs
            first = [f for f in (submit() for _ in range(nworkers)) if f is not None]
            pending = as_completed(first)
            for fut in pending:
                if fut.status == "finished":
                    done = fut.result()
                    batcher.observe(len(done["results"]), done["cpu_s"])
                    for row, traj in done["results"]:
                        record(row, traj, flush=False)
                    out.flush()
                else:
                    # the task itself failed (e.g. its worker died): its runs are recorded as failed
                    exc = fut.exception()
                    for i in batch_of[fut.key]:
                        seed, params = campaign.draw(i)
                        row = {"run": i, "seed": seed, "status": "failed",
                               "error": f"{type(exc).__name__}: {exc}", "wall_time_s": float("nan")}
                        row.update(params)
                        record(row, None, flush=False)
                    out.flush()
                del batch_of[fut.key]
                while len(batch_of) < 2 * nworkers:
                    nxt = submit()
                    if nxt is None:
                        break
                    pending.add(nxt)
                fut.release()
    finally:
        bar.close()
        out.close()
        if previous_sigterm is not None:
            signal.signal(signal.SIGTERM, previous_sigterm)
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
        if own_space is not None:
            shutil.rmtree(own_space, ignore_errors=True)
    wall = time.perf_counter() - t0
    return Summary(results=str(results), total=campaign.runs, ran=ran, failed=failed, skipped=skipped,
                   wall_s=wall, runs_per_s=ran / wall if wall > 0 else float("nan"))


def threading_main():
    import threading
    return threading.current_thread() is threading.main_thread()


def _sigterm_as_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


def load_results(path):
    """The results file as a pandas DataFrame, one row per run, sorted by run."""
    import pandas as pd
    df = pd.read_csv(path, keep_default_na=True)
    if "error" in df:
        df["error"] = df["error"].fillna("")
    return df.sort_values("run").reset_index(drop=True)
