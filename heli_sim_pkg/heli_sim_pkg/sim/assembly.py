"""The one assembly of a simulator: aircraft file, profile, flapping lag, overrides, Simulator.

The ``heli_sim`` node (:mod:`heli_sim_pkg.nodes.heli_sim_node`) and the in-process runner
(:mod:`heli_sim_pkg.run.inprocess`) both build their simulator here, so the order in which a
run's plant parameters are resolved (the aircraft file, then the profile, then the scenario's
``plant.flapping_time_constant_s``, then a caller's plant overrides) is written once.
"""
from typing import NamedTuple, Optional

from ..aircraft.layer import resolve_params
from ..aircraft.profile import Profile, load_profile
from ..plant import HeliParams, load_params
from .simulator import Simulator

__all__ = ['Assembly', 'assemble']


class Assembly(NamedTuple):
    """A simulator and what it was built from (``params`` as resolved: the plant it flies)."""

    sim: Simulator
    params: HeliParams
    profile: Profile


def assemble(aircraft, profile, state_rate_hz, physics_rate_hz, position_ned, yaw_rad, *,
             flapping_time_constant_s: Optional[float] = None, plant_overrides=None, seed=0,
             ground_height_m=None, **simulator_kw) -> Assembly:
    """Build a run's simulator.

    Parameters
    ----------
    aircraft : HeliParams, str, Path or None
        The aircraft's parameters, or its file (None: the shipped aircraft).
    profile : Profile, str or None
        The aircraft profile, or its name/file (None: ``ideal``).
    state_rate_hz, physics_rate_hz : float
    position_ned : sequence of 3 floats
        Initial position (m); the run starts trimmed in hover there.
    yaw_rad : float
    flapping_time_constant_s : float, optional
        The scenario's (or the node parameter's) flapping lag; overrides the profile's and the
        file's (:func:`heli_sim_pkg.aircraft.layer.resolve_params`).
    plant_overrides : dict, optional
        ``HeliParams.replace`` keywords applied last (studies, tests).
    seed : int
        The profile's noise generators.
    ground_height_m : float, optional
        None: no ground.
    **simulator_kw
        Further :class:`~heli_sim_pkg.sim.simulator.Simulator` keywords (``reject_limit_rad``).
    """
    params = aircraft if isinstance(aircraft, HeliParams) else load_params(aircraft)
    if not isinstance(profile, Profile):
        profile = load_profile(profile or 'ideal')
    params = resolve_params(params, profile, flapping_time_constant_s)
    if plant_overrides:
        params = params.replace(**plant_overrides)
    sim = Simulator(params, state_rate_hz, physics_rate_hz, tuple(position_ned), yaw_rad,
                    profile=profile, seed=seed, ground_height_m=ground_height_m, **simulator_kw)
    return Assembly(sim, params, profile)
