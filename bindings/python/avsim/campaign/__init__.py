"""placeholder"""
from .spec import CampaignError, load_campaign, parse_campaign, run_seed
from .run import make_job, run_one
