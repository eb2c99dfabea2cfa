"""User metrics for campaign files: each is f(trajectory, run) -> number or bool.

trajectory: dict column -> numpy array, one value per sample (avsim.sim.TRAJECTORY_COLUMNS plus
cross_track_m, last_reached_waypoint, route_finished, in_turn, in_waypoint_action, on_ground).
run: dict with index, seed, parameters (dict), start_latitude_rad, start_longitude_rad, north_m
and east_m (arrays: the samples' positions from the template's start).
"""
import numpy as np


def max_bank_deg(trajectory, run):
    """Largest bank angle magnitude of the run [deg]."""
    return float(np.degrees(np.abs(trajectory["phi_rad"]).max()))
