"""avsim.campaign: Monte-Carlo campaigns of an avsim scenario, run on Dask distributed.

A campaign file (JSON; format and an example: data/campaigns/README.md) names a template scenario,
parameter distributions (uniform, normal, choice, list, value) over the wind, turbulence, a
failure, start offsets, mass and CG, the world seed or any scenario key, and the metrics recorded
per run. Each run's seed is ``run_seed(campaign seed, index)`` (SplitMix64, see spec.py), so any
run can be flown alone again with ``run_one(make_job(campaign), index)``, bit for bit.

    from avsim import campaign
    c = campaign.load_campaign("data/campaigns/engine_failure.json")
    summary = campaign.run_campaign(c, "results.csv", workers=2)   # or scheduler="tcp://host:8786"
    df = campaign.load_results("results.csv")                       # pandas, one row per run
    campaign.plots.plot_all(df, c, "plots/")

Command line: ``avsim-campaign run|rerun|check|plot`` (``python3 -m avsim.campaign``).
"""
from . import plots
from .execute import Summary, load_results, result_columns, run_campaign, trajectory_dir
from .run import make_job, run_one
from .spec import Campaign, CampaignError, load_campaign, parse_campaign, run_seed

__all__ = ["Campaign", "CampaignError", "Summary", "load_campaign", "parse_campaign", "run_seed",
           "make_job", "run_one", "run_campaign", "load_results", "result_columns", "trajectory_dir",
           "plots"]
