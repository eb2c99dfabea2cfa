"""avsim: simulator of unmanned aircraft speaking STANAG 4586.

Submodules (all from the one native module ``avsim._core``):

- ``avsim.fdm``: the JSBSim-format 6-DoF flight model (AircraftDefinition, Model, ...).
- ``avsim.sim``: simulated vehicles and worlds: scenarios, missions (routes, waypoints, actions),
  flight modes, steering, loiters, failures (now or scheduled), engines, lights, termination,
  trajectories as numpy arrays.
- ``avsim.vsm``: a STANAG 4586 Edition 2.5 CUCS client over UDP (CucsClient) with the message
  types it sends and receives.
- ``avsim.jsbsim``: a JSBSim-style executive (FGFDMExec: load_model, load_script, run_ic, run,
  get/set_property_value, the property catalog) so JSBSim Python scripts port by their import.
- ``avsim.control``: client of avsim-vsm's control channel (pure Python).
- ``avsim.dis``: DIS (IEEE 1278.1-2012) Entity State PDUs: a Publisher of vehicles and a Listener
  of other entities (libdis).

Manual: docs/python.md in the avsim repository.
"""
import sys as _sys

from . import _core
from ._core import dis, fdm, jsbsim, sim, vsm

__version__ = _core.__version__

# Make ``import avsim.fdm`` and ``from avsim.sim import World`` work.
_sys.modules[__name__ + ".fdm"] = fdm
_sys.modules[__name__ + ".sim"] = sim
_sys.modules[__name__ + ".vsm"] = vsm
_sys.modules[__name__ + ".jsbsim"] = jsbsim
_sys.modules[__name__ + ".dis"] = dis


def _trajectory_columns(trajectory):
    """Split a trajectory array (World.record) into a dict: column name -> 1-D numpy array."""
    names = sim.TRAJECTORY_COLUMNS
    if trajectory.ndim != 2 or trajectory.shape[1] != len(names):
        raise ValueError(f"trajectory_columns: expected an (n, {len(names)}) array, got shape "
                         f"{trajectory.shape}")
    return {name: trajectory[:, i] for i, name in enumerate(names)}


def _local_north_east_m(trajectory, latitude0_rad=None, longitude0_rad=None):
    """North and east offsets [m] of a trajectory's positions from (latitude0_rad,
    longitude0_rad) (default: its first row), on a local spherical-Earth tangent plane (R = 6371
    km; good to a fraction of a percent over tens of km). Returns (north_m, east_m) arrays."""
    import numpy as _np
    lat = trajectory[:, 1]
    lon = trajectory[:, 2]
    lat0 = lat[0] if latitude0_rad is None else latitude0_rad
    lon0 = lon[0] if longitude0_rad is None else longitude0_rad
    r_m = 6371000.0
    return (lat - lat0) * r_m, (lon - lon0) * r_m * _np.cos(lat0)


sim.trajectory_columns = _trajectory_columns
sim.local_north_east_m = _local_north_east_m

__all__ = ["fdm", "sim", "vsm", "__version__"]
