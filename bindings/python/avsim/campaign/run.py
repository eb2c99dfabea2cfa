"""One run of a campaign: the template scenario with the run's parameters, flown, and its metrics.

``run_one(job, index)`` is what a Dask worker executes; it needs nothing but the job (a Campaign
with its template, see ``make_job``) and the run index, so ``run_one(job, i)`` in a plain Python
session gives the row the campaign recorded for run ``i``, bit for bit.
"""
import copy
import importlib
import importlib.util
import json
import math
import os
import pathlib
import re
import shutil
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

from .spec import CampaignError, SCENARIO_PREFIX, load_json_with_comments, metric_columns

EARTH_RADIUS_M = 6371000.0  # local tangent plane, as avsim.sim.local_north_east_m

# Extra per-sample columns recorded besides sim.TRAJECTORY_COLUMNS.
EXTRA_COLUMNS = ("cross_track_m", "last_reached_waypoint", "route_finished", "in_turn",
                 "in_waypoint_action", "on_ground")


class Template:
    """The template scenario: its JSON (a dict), file, data folder, and the chosen vehicle's
    index in "vehicles", its start (latitude_deg, longitude_deg) and aircraft name."""

    def __init__(self, campaign):
        doc, _ = load_json_with_comments(campaign.scenario_file, "scenario file")
        if not isinstance(doc, dict) or not isinstance(doc.get("vehicles"), list) or not doc["vehicles"]:
            raise CampaignError(f"{campaign.scenario_file}: vehicles: required, a non-empty list")
        self.doc = doc
        self.file = str(campaign.scenario_file)
        if campaign.data_dir is not None:
            self.data_dir = str(campaign.data_dir)
        else:
            dd = doc.get("data_dir", "..")
            self.data_dir = str((pathlib.Path(self.file).parent / str(dd)).resolve())
        self.vehicle_index = 0
        if campaign.vehicle is not None:
            ids = [v.get("id") if isinstance(v, dict) else None for v in doc["vehicles"]]
            if campaign.vehicle not in ids:
                raise CampaignError(f"{campaign.file}: vehicle: no vehicle '{campaign.vehicle}' in "
                                    f"{self.file} (ids: {', '.join(str(i) for i in ids)})")
            self.vehicle_index = ids.index(campaign.vehicle)
        v = doc["vehicles"][self.vehicle_index]
        merged = dict(doc.get("defaults", {}) or {})
        merged.update(v)
        self.vehicle_id = str(v.get("id", ""))
        if int(v.get("count", 1)) > 1:
            self.vehicle_id += "-1"  # the first copy is the one measured
        self.aircraft = merged.get("aircraft", "tactical_uav")
        initial = merged.get("initial")
        self.start_lat_deg = self.start_lon_deg = None
        if isinstance(initial, dict):
            self.start_lat_deg = initial.get("latitude_deg")
            self.start_lon_deg = initial.get("longitude_deg")
        # The scenario is checked once here (any error names the template file and JSON path).
        from avsim import sim
        try:
            sim.parse_scenario(json.dumps(doc), self.file, self.data_dir)
        except Exception as e:  # noqa: BLE001 - re-raised with the campaign's context
            raise CampaignError(f"{campaign.file}: scenario: {e}") from None


def make_job(campaign):
    """The job a worker needs: the campaign with its template attached."""
    job = copy.copy(campaign)
    job.template = Template(campaign)
    if any(p.name.startswith("start_") for p in campaign.parameters) and job.template.start_lat_deg is None:
        raise CampaignError(f"{campaign.file}: parameters: start_* offsets need the vehicle's "
                            f"'initial' object in {job.template.file} (not init_file)")
    return job


# --- the scenario of one run -------------------------------------------------------------------

_PATH_TOKEN = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def set_json_path(doc, path, value, where):
    """Set doc[path] for a path like 'vehicles[0].sensors.gps_position_noise_m' (objects on the way
    are made when missing; list indices must exist)."""
    tokens = []
    pos = 0
    for m in _PATH_TOKEN.finditer(path):
        if m.start() != pos and not (path[pos] == "." and m.start() == pos + 1):
            break
        tokens.append(int(m.group(2)) if m.group(2) is not None else m.group(1))
        pos = m.end()
    if pos != len(path) or not tokens or not isinstance(tokens[0], str):
        raise CampaignError(f"{where}: '{path}' is not a JSON path like a.b[0].c")
    node = doc
    for i, t in enumerate(tokens):
        last = i == len(tokens) - 1
        if isinstance(t, int):
            if not isinstance(node, list) or t >= len(node):
                raise CampaignError(f"{where}: '{path}': no element [{t}] in the template scenario")
            if last:
                node[t] = value
            else:
                node = node[t]
        else:
            if not isinstance(node, dict):
                raise CampaignError(f"{where}: '{path}': '{t}' is inside a non-object")
            if last:
                node[t] = value
            else:
                if t not in node:
                    node[t] = {} if not isinstance(tokens[i + 1], int) else []
                node = node[t]


def _offset_lat_lon_deg(lat_deg, lon_deg, north_m, east_m):
    lat = math.radians(lat_deg)
    return (lat_deg + math.degrees(north_m / EARTH_RADIUS_M),
            lon_deg + math.degrees(east_m / (EARTH_RADIUS_M * math.cos(lat))))


def _pin_relative(obj, lat_deg, lon_deg):
    """Make a {north_m, east_m} or missing position absolute, from (lat_deg, lon_deg)."""
    if "latitude_deg" in obj and "longitude_deg" in obj:
        return
    n, e = obj.pop("north_m", 0.0), obj.pop("east_m", 0.0)
    obj["latitude_deg"], obj["longitude_deg"] = _offset_lat_lon_deg(lat_deg, lon_deg, n, e)


def scenario_document(job, seed, params):
    """The scenario JSON (a dict) of a run with these parameters."""
    t = job.template
    doc = copy.deepcopy(t.doc)
    doc["seed"] = params.get("world_seed", seed)
    if job.end_s is not None:
        doc["end_s"] = job.end_s
    vehicle = doc["vehicles"][t.vehicle_index]
    where = f"{job.file}: parameters"
    wind = doc.setdefault("wind", {})
    if "wind_speed_m_s" in params:
        wind["speed_m_s"] = params["wind_speed_m_s"]
    if "wind_from_deg" in params:
        wind["from_deg"] = params["wind_from_deg"]
    if "turbulence" in params:
        wind["turbulence"] = params["turbulence"]
    if "failure_time_s" in params:
        kind = params.get("failure_kind", "engine_stop")
        if kind != "none":
            f = {"at_s": params["failure_time_s"], "kind": kind}
            if "failure_duration_s" in params:
                f["until_s"] = params["failure_time_s"] + params["failure_duration_s"]
            if "failure_throttle_limit" in params and kind == "engine_derate":
                f["throttle_limit"] = params["failure_throttle_limit"]
            failures = vehicle.get("failures", doc.get("defaults", {}).get("failures", []))
            vehicle["failures"] = list(failures) + [f]
    if any(k in params for k in ("start_north_m", "start_east_m", "start_altitude_m",
                                 "start_heading_deg", "start_airspeed_m_s")):
        defaults = doc.get("defaults", {}) or {}
        initial = copy.deepcopy(vehicle.get("initial", defaults.get("initial")))
        lat0, lon0 = t.start_lat_deg, t.start_lon_deg
        # The mission origin, home and a loiter centre stay where the template puts them.
        for key in ("mission", "home", "loiter"):
            obj = copy.deepcopy(vehicle.get(key, defaults.get(key)))
            if key == "mission" and isinstance(obj, dict):
                origin = obj.setdefault("origin", {})
                _pin_relative(origin, lat0, lon0)
                vehicle["mission"] = obj
            elif key == "home":
                obj = obj if isinstance(obj, dict) else {}
                _pin_relative(obj, lat0, lon0)
                vehicle["home"] = obj
            elif key == "loiter" and isinstance(obj, dict):
                _pin_relative(obj, lat0, lon0)
                vehicle["loiter"] = obj
        lat, lon = _offset_lat_lon_deg(lat0, lon0, params.get("start_north_m", 0.0),
                                       params.get("start_east_m", 0.0))
        initial["latitude_deg"], initial["longitude_deg"] = lat, lon
        initial["altitude_m"] = initial["altitude_m"] + params.get("start_altitude_m", 0.0)
        initial["heading_deg"] = initial.get("heading_deg", 0.0) + params.get("start_heading_deg", 0.0)
        initial["airspeed_m_s"] = initial["airspeed_m_s"] + params.get("start_airspeed_m_s", 0.0)
        vehicle["initial"] = initial
    for name, value in params.items():
        if name.startswith(SCENARIO_PREFIX):
            set_json_path(doc, name[len(SCENARIO_PREFIX):], value, f"{where}.{name}")
    return doc


# --- mass and CG: a copy of the aircraft file with its empty weight and CG moved ----------------

_MASS_TO_KG = {"LBS": 0.45359237, "KG": 1.0, "SLUG": 14.593902937}
_LENGTH_TO_M = {"IN": 0.0254, "FT": 0.3048, "M": 1.0, "CM": 0.01, "MM": 0.001}


def modified_aircraft(data_dir, aircraft, mass_offset_kg, cg_offset_m):
    """The aircraft with `mass_offset_kg` added to its empty weight (at the empty CG) and its
    empty CG moved by cg_offset_m = (x, y, z) in the structural frame (x aft, y right, z up),
    loaded from a copy of the aircraft file (every other file of the folder linked) in a
    temporary folder, removed before returning. @return fdm.AircraftDefinition."""
    from avsim import fdm
    src_dir = pathlib.Path(data_dir) / "aircraft" / aircraft
    src = src_dir / f"{aircraft}.xml"
    try:
        tree = ET.parse(src)
    except (OSError, ET.ParseError) as e:
        raise CampaignError(f"{src}: cannot read the aircraft file for mass/CG offsets ({e})") from None
    mb = tree.getroot().find("mass_balance")
    if mb is None:
        raise CampaignError(f"{src}: no <mass_balance> to apply mass/CG offsets to")
    if mass_offset_kg:
        ew = mb.find("emptywt")
        if ew is None:
            raise CampaignError(f"{src}: no <emptywt> in <mass_balance> for mass_offset_kg")
        unit = ew.get("unit", "LBS").upper()
        if unit not in _MASS_TO_KG:
            raise CampaignError(f"{src}: <emptywt unit='{unit}'> is not one of {', '.join(_MASS_TO_KG)}")
        w = float(ew.text) + mass_offset_kg / _MASS_TO_KG[unit]
        if not w > 0:
            raise CampaignError(f"mass_offset_kg = {mass_offset_kg} leaves the empty weight of {src} at "
                                f"{w * _MASS_TO_KG[unit]:.3f} kg (must stay > 0)")
        ew.text = repr(w)
    if any(cg_offset_m):
        loc = next((e for e in mb.findall("location") if e.get("name", "CG").upper() == "CG"), None)
        if loc is None:
            raise CampaignError(f"{src}: no <location name='CG'> in <mass_balance> for cg_offset_*")
        unit = loc.get("unit", "IN").upper()
        if unit not in _LENGTH_TO_M:
            raise CampaignError(f"{src}: CG <location unit='{unit}'> is not one of {', '.join(_LENGTH_TO_M)}")
        for axis, d in zip(("x", "y", "z"), cg_offset_m):
            e = loc.find(axis)
            if e is None:
                e = ET.SubElement(loc, axis)
                e.text = "0"
            e.text = repr(float(e.text) + d / _LENGTH_TO_M[unit])
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="avsim-campaign-"))
    try:
        dst_dir = tmp / aircraft
        dst_dir.mkdir()
        for entry in src_dir.iterdir():
            if entry.name != src.name:
                os.symlink(entry.resolve(), dst_dir / entry.name)
        tree.write(dst_dir / src.name, encoding="utf-8", xml_declaration=True)
        return fdm.AircraftDefinition.load_file(dst_dir / src.name, data_dir)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def build_world(job, index):
    """The world of run `index` and its (seed, parameters). @return (world, vehicle, seed, params)."""
    from avsim import sim
    t = job.template
    seed, params = job.draw(index)
    doc = scenario_document(job, seed, params)
    scenario = sim.parse_scenario(json.dumps(doc), f"{t.file} (campaign run {index})", t.data_dir)
    mass = params.get("mass_offset_kg", 0.0)
    cg = tuple(params.get(f"cg_offset_{a}_m", 0.0) for a in "xyz")
    if mass or any(cg):
        definition = modified_aircraft(t.data_dir, t.aircraft, mass, cg)
        base = t.doc["vehicles"][t.vehicle_index].get("id")
        setups = scenario.vehicles
        for s in setups:
            if s.id == base or (s.id.startswith(f"{base}-") and s.id[len(base) + 1:].isdigit()):
                s.aircraft = definition
        scenario.vehicles = setups
    world = sim.World(scenario)
    return world, world.find(t.vehicle_id), seed, params, scenario.end_s


# --- flying and measuring ----------------------------------------------------------------------

def fly(world, vehicle, end_s, every_s):
    """Fly to end_s, sampling every every_s (and the touchdown): @return dict column -> array
    (sim.TRAJECTORY_COLUMNS and EXTRA_COLUMNS). Stops when the vehicle reaches the ground."""
    from avsim import sim
    rows = []
    k = 0
    while True:
        st = vehicle.state_array()
        nav = vehicle.vehicle.navigation_status
        on_ground = vehicle.systems.on_ground
        rows.append(np.concatenate([st, [nav.cross_track_m, nav.last_reached_waypoint,
                                          nav.route_finished, nav.in_turn, nav.in_waypoint_action,
                                          on_ground]]))
        if on_ground or world.time_s >= end_s - 1e-9:
            break
        k += 1
        world.run_until(min(k * every_s, end_s))
    a = np.array(rows)
    names = list(sim.TRAJECTORY_COLUMNS) + list(EXTRA_COLUMNS)
    return {n: a[:, i] for i, n in enumerate(names)}


def _north_east_m(traj, lat0_rad, lon0_rad):
    return ((traj["latitude_rad"] - lat0_rad) * EARTH_RADIUS_M,
            (traj["longitude_rad"] - lon0_rad) * EARTH_RADIUS_M * math.cos(lat0_rad))


def _load_function(spec):
    mod, fn = spec.rsplit(":", 1)
    if mod.endswith(".py"):
        name = "avsim_campaign_user_" + re.sub(r"\W", "_", mod)
        module = sys.modules.get(name)
        if module is None:
            s = importlib.util.spec_from_file_location(name, mod)
            module = importlib.util.module_from_spec(s)
            s.loader.exec_module(module)
            sys.modules[name] = module
    else:
        module = importlib.import_module(mod)
    f = getattr(module, fn, None)
    if not callable(f):
        raise CampaignError(f"python metric: {spec}: '{fn}' is not a function of {mod}")
    return f


def compute_metrics(job, traj, index, seed, params):
    """The metric columns of a run from its trajectory."""
    from avsim import sim
    t = job.template
    lat0 = math.radians(t.start_lat_deg) if t.start_lat_deg is not None else traj["latitude_rad"][0]
    lon0 = math.radians(t.start_lon_deg) if t.start_lon_deg is not None else traj["longitude_rad"][0]
    north, east = _north_east_m(traj, lat0, lon0)
    out = {}
    for m in job.metrics:
        o = m.options
        if m.type == "mission_completed":
            if "waypoint" in o:
                v = bool(np.any(traj["last_reached_waypoint"] == o["waypoint"]))
            else:
                v = bool(np.any(traj["route_finished"] > 0.5))
            out[m.name] = v
        elif m.type == "flight_time":
            out[m.name] = float(traj["time_s"][-1] - traj["time_s"][0])
        elif m.type == "distance_to_point":
            if "latitude_deg" in o:
                pn = (math.radians(o["latitude_deg"]) - lat0) * EARTH_RADIUS_M
                pe = (math.radians(o["longitude_deg"]) - lon0) * EARTH_RADIUS_M * math.cos(lat0)
            else:
                pn, pe = o.get("north_m", 0.0), o.get("east_m", 0.0)
            d = np.hypot(north - pn, east - pe)
            out[m.name] = float(d[-1] if o.get("at", "end") == "end" else d.min())
        elif m.type == "impact_point":
            landed = bool(traj["on_ground"][-1] > 0.5)
            nan = float("nan")
            out[f"{m.name}_landed"] = landed
            out[f"{m.name}_north_m"] = float(north[-1]) if landed else nan
            out[f"{m.name}_east_m"] = float(east[-1]) if landed else nan
            out[f"{m.name}_latitude_deg"] = math.degrees(traj["latitude_rad"][-1]) if landed else nan
            out[f"{m.name}_longitude_deg"] = math.degrees(traj["longitude_rad"][-1]) if landed else nan
        elif m.type == "worst_cross_track":
            sel = ((traj["mode"] == int(sim.FlightMode.Waypoint)) & (traj["in_turn"] < 0.5)
                   & (traj["in_waypoint_action"] < 0.5) & (traj["on_ground"] < 0.5)
                   & (traj["time_s"] >= o.get("after_s", 0.0)))
            out[m.name] = float(np.abs(traj["cross_track_m"][sel]).max()) if sel.any() else float("nan")
        elif m.type == "min_altitude":
            col = "altitude_agl_m" if o.get("reference", "msl") == "agl" else "altitude_msl_m"
            out[m.name] = float(traj[col].min())
        elif m.type == "python":
            f = _load_function(o["function"])
            run = {"index": index, "seed": seed, "parameters": dict(params),
                   "start_latitude_rad": lat0, "start_longitude_rad": lon0,
                   "north_m": north, "east_m": east}
            v = f(traj, run)
            if isinstance(v, (bool, np.bool_)):
                v = bool(v)
            elif isinstance(v, (int, float, np.integer, np.floating)):
                v = float(v)
            else:
                raise CampaignError(f"python metric {m.name} ({o['function']}) returned "
                                    f"{type(v).__name__}, not a number or bool")
            out[m.name] = v
    return out


def run_one(job, index, keep_trajectory=None):
    """Fly run `index` of the campaign job. Never raises for a failure of the run itself: the row's
    status is "ok" or "failed" (with the error). @return (row dict, trajectory dict or None)."""
    t0 = time.perf_counter()
    seed, params = job.draw(index)
    row = {"run": index, "seed": seed, "status": "ok", "error": ""}
    row.update(params)
    keep = job.trajectories if keep_trajectory is None else keep_trajectory
    traj = None
    try:
        world, vehicle, seed, params, end_s = build_world(job, index)
        traj = fly(world, vehicle, end_s, job.sample_every_s)
        row.update(compute_metrics(job, traj, index, seed, params))
    except Exception as e:  # noqa: BLE001 - a failed run is recorded, not raised
        row["status"] = "failed"
        row["error"] = f"{type(e).__name__}: {e}"
        for m in job.metrics:
            for c in metric_columns(m):
                row.setdefault(c, None)
    row["wall_time_s"] = time.perf_counter() - t0
    return row, (traj if keep else None)
