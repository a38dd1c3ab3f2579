"""Plant parameters: the :class:`HeliParams` record and its YAML loader.

The file format is documented field by field in ``config/align_e1_plus.yaml``;
docs/plant.md gives the origin of every value.
"""

import dataclasses
import math
import os

import yaml

from ..common.memo import FileMemo

#: Default parameter file (ALIGN E1 PLUS, paper Table 4 + our choices).
DEFAULT_PARAMS_PATH = os.path.normpath(os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', 'config', 'align_e1_plus.yaml'))

#: The folder of the shipped aircraft files (``config/NAME.yaml``; ``profile_*.yaml`` there are
#: aircraft profiles, not aircraft).
CONFIG_DIR = os.path.dirname(DEFAULT_PARAMS_PATH)


def aircraft_names():
    """Names of the shipped aircraft files (``align_e1_plus``, ``ardupilot_sitl_heli``, ...)."""
    try:
        files = os.listdir(CONFIG_DIR)
    except FileNotFoundError:
        return ()
    return tuple(sorted(f[:-5] for f in files
                        if f.endswith('.yaml') and not f.startswith('profile_')))


def aircraft_file(name):
    """Path of the shipped aircraft file ``name`` (ValueError naming the known ones)."""
    if name not in aircraft_names():
        raise ValueError(f"aircraft {name!r}: expected one of {', '.join(aircraft_names())}")
    return os.path.join(CONFIG_DIR, name + '.yaml')


# field name -> kind: 'pos' (finite > 0), 'finite', 'int_pos', 'pos_or_none', 'nonneg'
_FIELD_KINDS = {
    'gravity_m_s2': 'pos',
    'air_density_kg_m3': 'pos',
    'mass_kg': 'pos',
    'inertia_xx_kg_m2': 'pos',
    'inertia_yy_kg_m2': 'pos',
    'inertia_zz_kg_m2': 'pos',
    'main_rotor_radius_m': 'pos',
    'main_rotor_speed_rad_s': 'pos',
    'main_rotor_blades': 'int_pos',
    'main_rotor_chord_m': 'pos',
    'main_rotor_lift_slope_per_rad': 'pos',
    'main_rotor_profile_drag_coeff': 'nonneg',
    'main_rotor_hub_stiffness_nm_rad': 'nonneg',
    'main_rotor_hub_height_m': 'finite',
    'main_rotor_lock_number': 'pos',
    'flapping_time_constant_s': 'pos_or_none',
    'lon_cyclic_to_flap_rad_rad': 'pos',
    'lat_cyclic_to_flap_rad_rad': 'pos',
    'flap_speed_derivative_scale': 'nonneg',
    'induced_inflow_iterations': 'int_pos',
    'tail_rotor_radius_m': 'pos',
    'tail_rotor_speed_rad_s': 'pos',
    'tail_rotor_blades': 'int_pos',
    'tail_rotor_chord_m': 'pos',
    'tail_rotor_lift_slope_per_rad': 'pos',
    'tail_rotor_arm_m': 'pos',
    'tail_rotor_height_m': 'finite',
    'fuselage_area_x_m2': 'nonneg',
    'fuselage_area_y_m2': 'nonneg',
    'fuselage_area_z_m2': 'nonneg',
    'collective_min_rad': 'finite',
    'collective_max_rad': 'finite',
    'lon_cyclic_max_rad': 'pos',
    'lat_cyclic_max_rad': 'pos',
    'tail_collective_min_rad': 'finite',
    'tail_collective_max_rad': 'finite',
    'skid_height_m': 'nonneg',
}


@dataclasses.dataclass(frozen=True)
class HeliParams:
    """Physical parameters of the helicopter plant (SI units).

    One attribute per YAML field of ``config/align_e1_plus.yaml``; see that file
    for the unit and origin of each. Build it with :func:`load_params` (validated)
    or :meth:`from_dict`.
    """

    gravity_m_s2: float
    air_density_kg_m3: float
    mass_kg: float
    inertia_xx_kg_m2: float
    inertia_yy_kg_m2: float
    inertia_zz_kg_m2: float
    main_rotor_radius_m: float
    main_rotor_speed_rad_s: float
    main_rotor_blades: int
    main_rotor_chord_m: float
    main_rotor_lift_slope_per_rad: float
    main_rotor_profile_drag_coeff: float
    main_rotor_hub_stiffness_nm_rad: float
    main_rotor_hub_height_m: float
    main_rotor_lock_number: float
    flapping_time_constant_s: object  # float or None
    lon_cyclic_to_flap_rad_rad: float
    lat_cyclic_to_flap_rad_rad: float
    flap_speed_derivative_scale: float
    induced_inflow_iterations: int
    tail_rotor_radius_m: float
    tail_rotor_speed_rad_s: float
    tail_rotor_blades: int
    tail_rotor_chord_m: float
    tail_rotor_lift_slope_per_rad: float
    tail_rotor_arm_m: float
    tail_rotor_height_m: float
    fuselage_area_x_m2: float
    fuselage_area_y_m2: float
    fuselage_area_z_m2: float
    collective_min_rad: float
    collective_max_rad: float
    lon_cyclic_max_rad: float
    lat_cyclic_max_rad: float
    tail_collective_min_rad: float
    tail_collective_max_rad: float
    skid_height_m: float

    @property
    def tau_flap_s(self):
        """Flapping time constant used by the model, s.

        ``flapping_time_constant_s`` if set, else ``16 / (gamma * Omega)``
        (Lock number gamma, rotor speed Omega).
        """
        if self.flapping_time_constant_s is not None:
            return float(self.flapping_time_constant_s)
        return 16.0 / (self.main_rotor_lock_number * self.main_rotor_speed_rad_s)

    @property
    def inertia_diag_kg_m2(self):
        """Nominal (Ixx, Iyy, Izz), kg m^2."""
        return (self.inertia_xx_kg_m2, self.inertia_yy_kg_m2, self.inertia_zz_kg_m2)

    def replace(self, **changes):
        """Return a validated copy with some fields changed.

        Raises
        ------
        ValueError
            If a changed field is unknown or invalid.
        """
        data = dataclasses.asdict(self)
        for key in changes:
            if key not in data:
                raise ValueError(f"HeliParams.replace: unknown field '{key}'")
        data.update(changes)
        return HeliParams.from_dict(data, source='HeliParams.replace')

    @classmethod
    def from_dict(cls, data, source='<dict>'):
        """Validate a mapping of fields and build a :class:`HeliParams`.

        Parameters
        ----------
        data : dict
            Field name -> value, exactly the fields of :class:`HeliParams`.
        source : str
            Name used in error messages (the file path for :func:`load_params`).

        Raises
        ------
        ValueError
            Naming the source and the field: unknown or missing field, wrong type,
            non-finite, non-positive where a positive value is required, or
            inconsistent limits.
        """
        if not isinstance(data, dict):
            raise ValueError(f"{source}: top level must be a mapping of fields, got "
                             f"{type(data).__name__}")
        unknown = sorted(set(data) - set(_FIELD_KINDS))
        if unknown:
            raise ValueError(f"{source}: unknown field(s) {unknown}")
        missing = sorted(set(_FIELD_KINDS) - set(data))
        if missing:
            raise ValueError(f"{source}: missing field(s) {missing}")
        clean = {}
        for name, kind in _FIELD_KINDS.items():
            clean[name] = _check_field(source, name, kind, data[name])
        for lo, hi in (('collective_min_rad', 'collective_max_rad'),
                       ('tail_collective_min_rad', 'tail_collective_max_rad')):
            if not clean[lo] < clean[hi]:
                raise ValueError(f"{source}: field '{lo}' = {clean[lo]} must be below "
                                 f"'{hi}' = {clean[hi]}")
        return cls(**clean)


def _check_field(source, name, kind, value):
    if kind == 'pos_or_none' and value is None:
        return None
    if kind == 'int_pos':
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{source}: field '{name}' = {value!r} must be a positive integer")
        return int(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{source}: field '{name}' = {value!r} must be a number")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{source}: field '{name}' = {value!r} must be finite")
    if kind in ('pos', 'pos_or_none') and value <= 0.0:
        raise ValueError(f"{source}: field '{name}' = {value!r} must be > 0")
    if kind == 'nonneg' and value < 0.0:
        raise ValueError(f"{source}: field '{name}' = {value!r} must be >= 0")
    return value


def load_params(path=None):
    """Load and validate a plant parameter file.

    Parameters
    ----------
    path : str or None
        YAML file; ``None`` loads :data:`DEFAULT_PARAMS_PATH`
        (``heli_sim_pkg/config/align_e1_plus.yaml``).

    Returns
    -------
    HeliParams

    Raises
    ------
    ValueError
        If the file is missing or not YAML, or a field is unknown, missing or
        invalid; the message names the file and the field.
    """
    return _PARAMS.get(DEFAULT_PARAMS_PATH if path is None else str(path), _load_file)


# loaded parameter files, kept while the file is unchanged (a campaign's runs share one)
_PARAMS = FileMemo()


def _load_file(path):
    try:
        with open(path, 'r', encoding='utf-8') as stream:
            data = yaml.safe_load(stream)
    except OSError as exc:
        raise ValueError(f"{path}: cannot read parameter file ({exc})") from exc
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML ({exc})") from exc
    for name in _RULE_SECTIONS:
        if isinstance(data, dict) and name in data:
            data = dict(data)
            _check_rule_section(path, name, data.pop(name))
    return HeliParams.from_dict(data, source=path)


# the optional reference-airframe sections of an aircraft file (heli_sim_pkg.aircraft.payload)
_RULE_SECTIONS = ('payload', 'disturbance_loads')


def _check_rule_section(path, name, sec):
    """An optional ``payload`` or ``disturbance_loads`` section of an aircraft file (its rule:
    heli_sim_pkg.aircraft.payload; not a plant parameter, so not in :class:`HeliParams`):
    ``{reference_aircraft: NAME}``."""
    if not isinstance(sec, dict):
        raise ValueError(f"{path}: field '{name}' = {sec!r} must be a mapping "
                         "{reference_aircraft: NAME}")
    unknown = sorted(set(sec) - {'reference_aircraft'})
    if unknown:
        raise ValueError(f"{path}: unknown field(s) {[name + '.' + k for k in unknown]}")
    ref = sec.get('reference_aircraft')
    if not isinstance(ref, str) or not ref:
        raise ValueError(f"{path}: field '{name}.reference_aircraft' = {ref!r} must be an "
                         "aircraft name")
