"""Campaign files: reading and checking them, run seeds, and drawing each run's parameters.

A campaign file (JSON, ``//`` and ``/* */`` comments allowed) names a template scenario, the
parameter distributions and the metrics; the format is documented in data/campaigns/README.md.
Every error is a ``CampaignError`` naming the file and the JSON path of the bad value, e.g.
``c.json: parameters.wind_speed_m_s.uniform: expected [low, high] with low <= high``.

Seeds: run ``i`` (0-based) of a campaign with seed ``S`` has the seed
``run_seed(S, i) = splitmix64_mix(S + (i + 1) * 0x9E3779B97F4A7C15 mod 2**64)``, i.e. the
``(i+1)``-th output of a SplitMix64 generator seeded with ``S``. The run's parameters are drawn
from its own SplitMix64 stream seeded with the run seed, in the order the parameters appear in the
file; the run seed is also the scenario's world seed (turbulence, sensor noise and random
failures of every vehicle) unless a world_seed parameter sets it, so a run depends on the campaign
seed and its index only.
"""
import json
import math
import pathlib

MASK64 = (1 << 64) - 1
GOLDEN_GAMMA = 0x9E3779B97F4A7C15


class CampaignError(ValueError):
    """A bad campaign file or campaign argument; the message names the file and JSON path."""


def splitmix64_mix(z):
    """SplitMix64's output function (Steele, Lea, Flood 2014) on a 64-bit integer."""
    z &= MASK64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    return z ^ (z >> 31)


def run_seed(campaign_seed, index):
    """Seed of run ``index`` (0-based) of a campaign seeded with ``campaign_seed`` (module doc)."""
    return splitmix64_mix((campaign_seed + (index + 1) * GOLDEN_GAMMA) & MASK64)


class RunRandom:
    """The random stream of one run: SplitMix64 seeded with the run seed. uniform() is the top
    53 bits of the next output over 2**53 ([0, 1)); normal() is Box-Muller on two uniforms (one
    normal per two draws, no cached spare, so each parameter uses a fixed number of draws)."""

    def __init__(self, seed):
        self._state = seed & MASK64

    def next_u64(self):
        self._state = (self._state + GOLDEN_GAMMA) & MASK64
        return splitmix64_mix(self._state)

    def uniform(self):
        return (self.next_u64() >> 11) * (1.0 / (1 << 53))

    def normal(self):
        u1 = 1.0 - self.uniform()  # (0, 1]: log is finite
        u2 = self.uniform()
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


def strip_json_comments(text):
    """The text with // and /* */ comments outside strings replaced by spaces (newlines kept, so
    JSON error positions stay right)."""
    out = []
    i, n = 0, len(text)
    in_string = False
    while i < n:
        c = text[i]
        if in_string:
            out.append(c)
            if c == "\\" and i + 1 < n:
                out.append(text[i + 1])
                i += 2
                continue
            if c == '"':
                in_string = False
            i += 1
        elif c == '"':
            in_string = True
            out.append(c)
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise ValueError(f"unterminated /* comment at offset {i}")
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j + 2]))
            i = j + 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def load_json_with_comments(path, what):
    """Parse a JSON file with comments; errors are CampaignErrors naming the file, line, column."""
    path = pathlib.Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise CampaignError(f"{path}: cannot read the {what} ({e.strerror})") from None
    try:
        return json.loads(strip_json_comments(text)), text
    except json.JSONDecodeError as e:
        raise CampaignError(f"{path}:{e.lineno}:{e.colno}: {what} is not valid JSON: {e.msg}") from None
    except ValueError as e:
        raise CampaignError(f"{path}: {what}: {e}") from None


# Named parameters: what each sets (see data/campaigns/README.md). The value checks are [low, high]
# of a drawn number, or the allowed strings.
TURBULENCE = ("none", "light", "moderate", "severe")
FAILURE_KINDS = ("none", "engine_stop", "engine_derate", "gps_loss", "ins_failure",
                 "air_data_failure", "link_loss", "electrical_failure")
NAMED_PARAMETERS = {
    "wind_speed_m_s": (0.0, 100.0),
    "wind_from_deg": (-720.0, 720.0),
    "turbulence": TURBULENCE,
    "failure_kind": FAILURE_KINDS,
    "failure_time_s": (0.0, 1e7),
    "failure_duration_s": (0.0, 1e7),
    "failure_throttle_limit": (0.0, 0.999999),
    "start_north_m": (-1e6, 1e6),
    "start_east_m": (-1e6, 1e6),
    "start_altitude_m": (-1e4, 1e4),
    "start_heading_deg": (-720.0, 720.0),
    "start_airspeed_m_s": (-100.0, 100.0),
    "world_seed": (0, MASK64),
    "mass_offset_kg": (-1e6, 1e6),
    "cg_offset_x_m": (-100.0, 100.0),
    "cg_offset_y_m": (-100.0, 100.0),
    "cg_offset_z_m": (-100.0, 100.0),
}
SCENARIO_PREFIX = "scenario:"
DISTRIBUTIONS = ("uniform", "normal", "choice", "list", "value")

METRIC_TYPES = {
    # metric type -> its option keys (besides "type" and "name")
    "mission_completed": ("waypoint",),
    "flight_time": (),
    "distance_to_point": ("north_m", "east_m", "latitude_deg", "longitude_deg", "at"),
    "impact_point": (),
    "worst_cross_track": ("after_s",),
    "min_altitude": ("reference",),
    "python": ("function",),
}
DEFAULT_METRIC_NAMES = {
    "mission_completed": "mission_completed",
    "flight_time": "flight_time_s",
    "distance_to_point": "distance_m",
    "impact_point": "impact",
    "worst_cross_track": "worst_cross_track_m",
    "min_altitude": "min_altitude_m",
}

TOP_KEYS = ("name", "description", "scenario", "data_dir", "seed", "runs", "end_s", "sample_every_s",
            "vehicle", "parameters", "metrics", "trajectories")


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


class Parameter:
    """One parameter: its name, distribution and the distribution's arguments."""

    def __init__(self, name, kind, args, clip=None):
        self.name = name
        self.kind = kind      # one of DISTRIBUTIONS
        self.args = args      # uniform: (low, high); normal: (mean, sigma); choice: (values, weights)
        self.clip = clip      # (min, max) or None, for uniform/normal

    def draw(self, rnd, index):
        if self.kind == "value":
            return self.args
        if self.kind == "list":
            return self.args[index % len(self.args)]
        if self.kind == "uniform":
            low, high = self.args
            return low + (high - low) * rnd.uniform()
        if self.kind == "normal":
            mean, sigma = self.args
            x = mean + sigma * rnd.normal()
            if self.clip is not None:
                x = min(max(x, self.clip[0]), self.clip[1])
            return x
        values, cumulative = self.args
        u = rnd.uniform() * cumulative[-1]
        for v, c in zip(values, cumulative):
            if u < c:
                return v
        return values[-1]


class Metric:
    """One metric to record per run: its type, column name and options."""

    def __init__(self, type_, name, options):
        self.type = type_
        self.name = name
        self.options = options


class Campaign:
    """A checked campaign file. Attributes: file, name, scenario_file, data_dir, seed, runs,
    end_s (None: the scenario's), sample_every_s, vehicle (None: the first), parameters (list of
    Parameter), metrics (list of Metric), trajectories (bool), base_dir (relative paths)."""

    def parameter_names(self):
        return [p.name for p in self.parameters]

    def draw(self, index):
        """The parameters of run ``index``: (seed, {name: value})."""
        seed = run_seed(self.seed, index)
        rnd = RunRandom(seed)
        return seed, {p.name: p.draw(rnd, index) for p in self.parameters}


def _fail(file, path, what):
    raise CampaignError(f"{file}: {path}: {what}")


def _check_value_against(file, path, name, value):
    rule = NAMED_PARAMETERS.get(name)
    if rule is None:
        return
    if name == "world_seed" and not (isinstance(value, int) and not isinstance(value, bool)):
        _fail(file, path, f"expected an integer seed, got {value!r}")
    if isinstance(rule, tuple) and rule and isinstance(rule[0], str):
        if value not in rule:
            _fail(file, path, f"{value!r} is not one of {', '.join(rule)}")
    else:
        if not _is_number(value):
            _fail(file, path, f"expected a finite number, got {value!r}")
        if not rule[0] <= value <= rule[1]:
            _fail(file, path, f"= {value} is outside [{rule[0]:g}, {rule[1]:g}]")


def _parse_parameter(file, name, spec):
    path = f"parameters.{name}"
    if not (name in NAMED_PARAMETERS or (name.startswith(SCENARIO_PREFIX) and len(name) > len(SCENARIO_PREFIX))):
        _fail(file, path, "unknown parameter (named parameters: " + ", ".join(NAMED_PARAMETERS)
              + f"; or '{SCENARIO_PREFIX}<JSON path in the scenario>', e.g. "
              "'scenario:vehicles[0].max_sink_rate_m_s')")
    if not isinstance(spec, dict):
        _check_value_against(file, path, name, spec)
        return Parameter(name, "value", spec)
    kinds = [k for k in spec if k in DISTRIBUTIONS]
    if len(kinds) != 1:
        _fail(file, path, f"expected exactly one of {', '.join(DISTRIBUTIONS)}, got keys "
              f"{', '.join(spec) or 'none'}")
    kind = kinds[0]
    allowed = {"uniform": ("uniform",), "normal": ("normal", "min", "max"),
               "choice": ("choice", "weights"), "list": ("list",), "value": ("value",)}[kind]
    for k in spec:
        if k not in allowed:
            _fail(file, f"{path}.{k}", f"unknown key for a {kind} distribution (allowed: {', '.join(allowed)})")
    arg = spec[kind]
    p = f"{path}.{kind}"
    rule = NAMED_PARAMETERS.get(name)
    if kind in ("uniform", "normal") and rule is not None and isinstance(rule[0], str):
        _fail(file, p, f"{name} takes one of {', '.join(rule)}: use choice, list or value")
    if kind in ("uniform", "normal") and name == "world_seed":
        _fail(file, p, "world_seed takes integers: use choice, list or value")
    if kind == "value":
        _check_value_against(file, p, name, arg)
        return Parameter(name, kind, arg)
    if kind in ("uniform", "normal"):
        if not (isinstance(arg, list) and len(arg) == 2 and all(_is_number(x) for x in arg)):
            _fail(file, p, f"expected [{'low, high' if kind == 'uniform' else 'mean, sigma'}] "
                  f"(two finite numbers), got {json.dumps(arg)}")
        a, b = float(arg[0]), float(arg[1])
        if kind == "uniform":
            if a > b:
                _fail(file, p, f"expected [low, high] with low <= high, got {json.dumps(arg)}")
            _check_value_against(file, p + "[0]", name, a)
            _check_value_against(file, p + "[1]", name, b)
            return Parameter(name, kind, (a, b))
        if b < 0:
            _fail(file, p + "[1]", f"sigma = {b} is negative")
        clip = None
        lo, hi = spec.get("min", -math.inf), spec.get("max", math.inf)
        for key, v in (("min", lo), ("max", hi)):
            if key in spec and not _is_number(v):
                _fail(file, f"{path}.{key}", f"expected a finite number, got {json.dumps(v)}")
        if lo > hi:
            _fail(file, path, f"min = {lo} > max = {hi}")
        rule = NAMED_PARAMETERS.get(name)
        if rule is not None and not isinstance(rule[0], str):
            lo, hi = max(lo, rule[0]), min(hi, rule[1])  # a normal's tails are clipped to the range
            if lo > hi:
                _fail(file, path, f"[min, max] does not meet the allowed range [{rule[0]:g}, {rule[1]:g}]")
        if math.isfinite(lo) or math.isfinite(hi):
            clip = (lo, hi)
        return Parameter(name, kind, (a, b), clip)
    if not (isinstance(arg, list) and arg):
        _fail(file, p, f"expected a non-empty list of values, got {json.dumps(arg)}")
    for i, v in enumerate(arg):
        _check_value_against(file, f"{p}[{i}]", name, v)
    if kind == "list":
        return Parameter(name, kind, list(arg))
    weights = spec.get("weights", [1.0] * len(arg))
    if not (isinstance(weights, list) and len(weights) == len(arg)
            and all(_is_number(w) and w >= 0 for w in weights) and sum(weights) > 0):
        _fail(file, f"{path}.weights", f"expected {len(arg)} non-negative numbers with a positive sum, "
              f"got {json.dumps(weights)}")
    cumulative, c = [], 0.0
    for w in weights:
        c += float(w)
        cumulative.append(c)
    return Parameter(name, kind, (list(arg), cumulative))


def _parse_metric(file, i, spec, base_dir):
    path = f"metrics[{i}]"
    if isinstance(spec, str):
        spec = {"type": spec}
    if not isinstance(spec, dict):
        _fail(file, path, f"expected an object with a 'type' or a type name, got {json.dumps(spec)}")
    t = spec.get("type")
    if t not in METRIC_TYPES:
        _fail(file, f"{path}.type", f"{json.dumps(t)} is not one of {', '.join(METRIC_TYPES)}")
    for k in spec:
        if k not in ("type", "name") + METRIC_TYPES[t]:
            _fail(file, f"{path}.{k}", f"unknown key for a {t} metric (allowed: type, name"
                  + "".join(", " + a for a in METRIC_TYPES[t]) + ")")
    name = spec.get("name", DEFAULT_METRIC_NAMES.get(t))
    if not isinstance(name, str) or not name.isidentifier():
        _fail(file, f"{path}.name", f"expected a name made of letters, digits and _, got {json.dumps(name)}")
    opts = {k: v for k, v in spec.items() if k not in ("type", "name")}
    if t == "mission_completed" and "waypoint" in opts:
        w = opts["waypoint"]
        if not (isinstance(w, int) and not isinstance(w, bool) and 1 <= w <= 65535):
            _fail(file, f"{path}.waypoint", f"expected a waypoint number 1..65535, got {json.dumps(w)}")
    if t == "distance_to_point":
        rel = "north_m" in opts or "east_m" in opts
        absolute = "latitude_deg" in opts or "longitude_deg" in opts
        if rel == absolute:
            _fail(file, path, "give either north_m/east_m (from the template's start) or "
                  "latitude_deg/longitude_deg")
        for k in ("north_m", "east_m", "latitude_deg", "longitude_deg"):
            if k in opts and not _is_number(opts[k]):
                _fail(file, f"{path}.{k}", f"expected a finite number, got {json.dumps(opts[k])}")
        if absolute and not ("latitude_deg" in opts and "longitude_deg" in opts):
            _fail(file, path, "latitude_deg and longitude_deg go together")
        if opts.get("at", "end") not in ("end", "min"):
            _fail(file, f"{path}.at", f"{json.dumps(opts['at'])} is not one of end, min")
    if t == "worst_cross_track" and "after_s" in opts and not (_is_number(opts["after_s"]) and opts["after_s"] >= 0):
        _fail(file, f"{path}.after_s", f"expected a number >= 0, got {json.dumps(opts['after_s'])}")
    if t == "min_altitude" and opts.get("reference", "msl") not in ("msl", "agl"):
        _fail(file, f"{path}.reference", f"{json.dumps(opts['reference'])} is not one of msl, agl")
    if t == "python":
        f = opts.get("function")
        if not (isinstance(f, str) and ":" in f and f.rsplit(":", 1)[1].isidentifier()):
            _fail(file, f"{path}.function", "expected 'module:function' or 'file.py:function', got "
                  f"{json.dumps(f)}")
        if "name" not in spec:
            _fail(file, f"{path}.name", "a python metric needs a name (its column)")
        mod, fn = f.rsplit(":", 1)
        if mod.endswith(".py"):
            mp = pathlib.Path(mod)
            mp = mp if mp.is_absolute() else (base_dir / mp)
            if not mp.is_file():
                _fail(file, f"{path}.function", f"{mp} is not a file")
            opts["function"] = f"{mp.resolve()}:{fn}"
    return Metric(t, name, opts)


def parse_campaign(data, file="<campaign>", base_dir=None):
    """Check a campaign given as a dict (as read from JSON); file names it in errors, base_dir
    resolves relative paths (default: the file's folder). @return a Campaign."""
    file = str(file)
    base_dir = pathlib.Path(base_dir) if base_dir is not None else pathlib.Path(file).resolve().parent
    if not isinstance(data, dict):
        raise CampaignError(f"{file}: the top level must be an object")
    for k in data:
        if k not in TOP_KEYS:
            _fail(file, k, f"unknown key (allowed: {', '.join(TOP_KEYS)})")
    c = Campaign()
    c.file = file
    c.base_dir = base_dir
    c.name = data.get("name", pathlib.Path(file).stem)
    c.description = data.get("description", "")
    for key in ("name", "description"):
        if not isinstance(getattr(c, key), str):
            _fail(file, key, "expected a string")
    scen = data.get("scenario")
    if not isinstance(scen, str) or not scen:
        _fail(file, "scenario", "required: the template scenario file (relative to the campaign file)")
    c.scenario_file = (base_dir / scen).resolve()
    dd = data.get("data_dir")
    if dd is not None and not isinstance(dd, str):
        _fail(file, "data_dir", "expected a string")
    c.data_dir = (base_dir / dd).resolve() if dd else None
    seed = data.get("seed", 1)
    if not (isinstance(seed, int) and not isinstance(seed, bool) and 0 <= seed <= MASK64):
        _fail(file, "seed", f"expected an integer in [0, 2^64), got {json.dumps(seed)}")
    c.seed = seed
    runs = data.get("runs")
    if not (isinstance(runs, int) and not isinstance(runs, bool) and 1 <= runs <= 10_000_000):
        _fail(file, "runs", f"required: the number of runs, an integer in [1, 10000000], got {json.dumps(runs)}")
    c.runs = runs
    end = data.get("end_s")
    if end is not None and not (_is_number(end) and 0 < end <= 1e7):
        _fail(file, "end_s", f"expected a number in (0, 1e7], got {json.dumps(end)}")
    c.end_s = None if end is None else float(end)
    every = data.get("sample_every_s", 1.0)
    if not (_is_number(every) and 0 < every <= 3600):
        _fail(file, "sample_every_s", f"expected a number in (0, 3600], got {json.dumps(every)}")
    c.sample_every_s = float(every)
    veh = data.get("vehicle")
    if veh is not None and not isinstance(veh, str):
        _fail(file, "vehicle", "expected a vehicle id (string)")
    c.vehicle = veh
    traj = data.get("trajectories", False)
    if not isinstance(traj, bool):
        _fail(file, "trajectories", "expected true or false")
    c.trajectories = traj
    params = data.get("parameters", {})
    if not isinstance(params, dict):
        _fail(file, "parameters", "expected an object: parameter name -> distribution")
    c.parameters = [_parse_parameter(file, n, s) for n, s in params.items()]
    metrics = data.get("metrics", ["mission_completed", "flight_time"])
    if not isinstance(metrics, list):
        _fail(file, "metrics", "expected a list of metric objects")
    c.metrics = [_parse_metric(file, i, m, base_dir) for i, m in enumerate(metrics)]
    names = c.parameter_names()
    if "failure_kind" in names and "failure_time_s" not in names:
        _fail(file, "parameters.failure_kind", "needs a failure_time_s parameter (when it begins)")
    for n in ("failure_duration_s", "failure_throttle_limit"):
        if n in names and "failure_time_s" not in names:
            _fail(file, f"parameters.{n}", "needs a failure_time_s parameter")
    seen = set(c.parameter_names())
    for i, m in enumerate(c.metrics):
        cols = metric_columns(m)
        for col in cols:
            if col in seen or col in RESERVED_COLUMNS:
                _fail(file, f"metrics[{i}].name", f"column '{col}' is already used")
            seen.add(col)
    return c


RESERVED_COLUMNS = ("run", "seed", "status", "error", "wall_time_s")


def metric_columns(m):
    """The result columns of one metric."""
    if m.type == "impact_point":
        return [f"{m.name}_landed", f"{m.name}_north_m", f"{m.name}_east_m",
                f"{m.name}_latitude_deg", f"{m.name}_longitude_deg"]
    return [m.name]


def load_campaign(path):
    """Read and check a campaign file. @throws CampaignError naming the file and JSON path."""
    data, _ = load_json_with_comments(path, "campaign file")
    return parse_campaign(data, str(path))
