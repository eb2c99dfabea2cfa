"""The avsim-campaign command: run, rerun one run, check, plot (``avsim-campaign --help``)."""
import argparse
import json
import math
import pathlib
import sys


def _parser():
    p = argparse.ArgumentParser(
        prog="avsim-campaign",
        description="Monte-Carlo campaigns of avsim scenarios on Dask distributed "
                    "(format: data/campaigns/README.md).")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run (or resume) a campaign")
    r.add_argument("campaign", help="campaign file (JSON)")
    r.add_argument("-o", "--results", help="results file (CSV; default <campaign stem>.results.csv "
                   "next to the campaign file). When it exists the campaign resumes")
    r.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster (default 2)")
    r.add_argument("--scheduler", help="a running Dask scheduler, e.g. tcp://HOST:8786 (default: a local "
                   "cluster started and stopped here)")
    r.add_argument("--loop", action="store_true", help="no Dask: run in this process, one after the other")
    r.add_argument("--overwrite", action="store_true", help="start again instead of resuming")
    r.add_argument("--trajectories", action="store_true", default=None,
                   help="save each run's trajectory (<results>.trajectories/run_NNNNNN.npz)")
    r.add_argument("--runs", type=int, help="override the campaign file's number of runs")
    r.add_argument("--max-runs", type=int, help="stop after this many new runs")
    r.add_argument("--batch", type=int, help="runs per Dask task (default: as many as take --task-s)")
    r.add_argument("--task-s", type=float, default=1.0, help="CPU time of work per Dask task when "
                   "--batch is not given, from the tasks done so far (default 1 s)")
    r.add_argument("--progress", dest="progress", action="store_true", default=None,
                   help="progress bar even when stderr is not a terminal")
    r.add_argument("--no-progress", dest="progress", action="store_false")
    r.add_argument("--plots", metavar="DIR", help="write the plots into DIR at the end")
    o = sub.add_parser("rerun", help="fly one run alone and print its row (JSON)")
    o.add_argument("campaign")
    o.add_argument("run", type=int, help="run index (0-based)")
    o.add_argument("--trajectory", metavar="CSV", help="also write its sampled trajectory")
    c = sub.add_parser("check", help="check a campaign file and its scenario; print the first runs' "
                       "parameters")
    c.add_argument("campaign")
    c.add_argument("--show", type=int, default=3, help="runs to print (default 3)")
    g = sub.add_parser("plot", help="plots of a results file")
    g.add_argument("campaign")
    g.add_argument("results")
    g.add_argument("-d", "--out-dir", default=".", help="folder for the PNG files (default .)")
    return p


def _json_row(row):
    return json.dumps({k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in row.items()})


def main(argv=None):
    from . import CampaignError, load_campaign, load_results, make_job, run_campaign, run_one
    args = _parser().parse_args(argv)
    try:
        campaign = load_campaign(args.campaign)
        if args.command == "run":
            if args.runs is not None:
                if not 1 <= args.runs <= 10_000_000:
                    raise CampaignError(f"--runs {args.runs}: expected 1..10000000")
                campaign.runs = args.runs
            if args.batch is not None and args.batch < 1:
                raise CampaignError(f"--batch {args.batch}: expected at least 1")
            if not (args.task_s > 0 and math.isfinite(args.task_s)):
                raise CampaignError(f"--task-s {args.task_s}: expected a positive number of seconds")
            if args.workers < 1:
                raise CampaignError(f"--workers {args.workers}: expected at least 1")
            results = args.results or str(pathlib.Path(args.campaign).with_suffix("")) + ".results.csv"
            s = run_campaign(campaign, results, workers=args.workers, scheduler=args.scheduler,
                             overwrite=args.overwrite, progress=args.progress,
                             trajectories=args.trajectories, executor="loop" if args.loop else "dask",
                             max_runs=args.max_runs, batch=args.batch, task_s=args.task_s)
            print(f"avsim-campaign: {results}: {s.ran} runs flown ({s.failed} failed), {s.skipped} already "
                  f"there, {s.total} in the campaign; {s.wall_s:.1f} s, {s.runs_per_s:.2f} runs/s")
            if args.plots:
                from .plots import plot_all
                for f in plot_all(load_results(results), campaign, args.plots):
                    print(f"avsim-campaign: wrote {f}")
        elif args.command == "rerun":
            if not 0 <= args.run < campaign.runs:
                raise CampaignError(f"run {args.run}: the campaign has runs 0..{campaign.runs - 1}")
            row, traj = run_one(make_job(campaign), args.run, keep_trajectory=bool(args.trajectory))
            print(_json_row(row))
            if args.trajectory and traj is not None:
                import numpy as np
                names = list(traj)
                np.savetxt(args.trajectory, np.column_stack([traj[n] for n in names]), delimiter=",",
                           header=",".join(names), comments="")
        elif args.command == "check":
            make_job(campaign)
            print(f"avsim-campaign: {args.campaign}: {campaign.runs} runs of {campaign.scenario_file}, "
                  f"seed {campaign.seed}, parameters: {', '.join(campaign.parameter_names()) or 'none'}")
            for i in range(min(args.show, campaign.runs)):
                seed, params = campaign.draw(i)
                print(_json_row({"run": i, "seed": seed, **params}))
        elif args.command == "plot":
            from .plots import plot_all
            for f in plot_all(load_results(args.results), campaign, args.out_dir):
                print(f"avsim-campaign: wrote {f}")
    except CampaignError as e:
        print(f"avsim-campaign: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("avsim-campaign: interrupted; run again to resume", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
