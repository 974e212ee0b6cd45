# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Controller parameters from ``config/controllers.yaml`` as validated frozen dataclasses.

The file is in ROS 2 parameter form, one block per node::

    cvt_controller:
      ros__parameters:
        dcv_on_voltage_v: 10.0   # source ...

The loader strips the ``<node>: ros__parameters:`` wrapper and rejects, with a
message naming the file and the key: a missing or unknown node or key, a value
of the wrong type (an integer where a float is expected is rejected too,
because ROS 2 would type ``5`` as an integer parameter; write ``5.0``), and a
value outside its range or inconsistent with another one (e.g. a lower bound
not below its upper bound).
"""
import dataclasses
import math
from pathlib import Path

import yaml

from icepowertrain_ros.control._paths import find_config_path

__all__ = [
    'ControllerParamError', 'CvtParams', 'TccParams', 'SequencerParams', 'ControllerParams',
    'load_controller_params', 'controller_params_from_dict', 'default_controllers_path',
    'NODE_NAMES',
]


class ControllerParamError(ValueError):
    """A controller parameter file is malformed or a key is missing, unknown or invalid."""


def _float(lo=-math.inf, hi=math.inf, lo_open=False, hi_open=False):
    return dataclasses.field(metadata={'kind': 'float', 'lo': lo, 'hi': hi,
                                       'lo_open': lo_open, 'hi_open': hi_open})


def _bool():
    return dataclasses.field(metadata={'kind': 'bool'})


def _ratios(n, lo=0.0, hi=math.inf):
    return dataclasses.field(metadata={'kind': 'ratios', 'n': n, 'lo': lo, 'hi': hi})


_TIME = dict(lo=0.0, hi=3600.0)
_VOLT = dict(lo=0.0, hi=12.0)
_RADIUS = dict(lo=0.0, hi=0.5, lo_open=True)
_PRESSURE = dict(lo=0.0, hi=1.0e8, lo_open=True)


class _NodeParams:
    NODE = ''

    @classmethod
    def from_ros_parameters(cls, mapping, where='<mapping>'):
        """Build from the ``ros__parameters`` mapping of this node; validate every key."""
        prefix = f'{cls.NODE}.ros__parameters'
        if not isinstance(mapping, dict):
            raise ControllerParamError(f'{where}: {prefix} must be a mapping of parameters')
        fields = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(mapping) - set(fields))
        if unknown:
            raise ControllerParamError(
                f'{where}: unknown parameter {prefix}.{unknown[0]} '
                f'(known: {", ".join(sorted(fields))})')
        values = {}
        for name, f in fields.items():
            key = f'{prefix}.{name}'
            if name not in mapping:
                raise ControllerParamError(f'{where}: missing parameter {key}')
            values[name] = _check(key, mapping[name], f.metadata, where)
        obj = cls(**values)
        obj._check_consistency(where)
        return obj

    def _check_consistency(self, where):
        pass

    def _fail(self, where, name, message):
        raise ControllerParamError(f'{where}: {self.NODE}.ros__parameters.{name} {message}')

    def _require_below(self, where, lower, upper, strict=True):
        lo, hi = getattr(self, lower), getattr(self, upper)
        if lo > hi or (strict and lo == hi):
            self._fail(where, lower, f'= {lo!r} must be {"below" if strict else "at most"} '
                                     f'{upper} = {hi!r}')


def _check(key, value, meta, where):
    kind = meta['kind']
    if kind == 'bool':
        if not isinstance(value, bool):
            raise ControllerParamError(f'{where}: {key} must be true or false, got {value!r}')
        return value
    if kind == 'ratios':
        if not isinstance(value, (list, tuple)) or len(value) != meta['n']:
            raise ControllerParamError(
                f'{where}: {key} must be a list of {meta["n"]} floats, got {value!r}')
        out = tuple(_check_float(f'{key}[{i}]', v, meta, where) for i, v in enumerate(value))
        if any(b <= a for a, b in zip(out, out[1:])):
            raise ControllerParamError(
                f'{where}: {key} must be strictly increasing, got {value!r}')
        return out
    return _check_float(key, value, meta, where)


def _check_float(key, value, meta, where):
    if isinstance(value, int) and not isinstance(value, bool):
        raise ControllerParamError(
            f'{where}: {key} must be a float, got the integer {value!r} (write {value!r}.0: '
            'ROS 2 types a number without a decimal point as an integer parameter)')
    if not isinstance(value, float):
        hint = ''
        if isinstance(value, str):
            hint = (' (PyYAML reads an exponent without a sign, e.g. 5.0e5, as a string; '
                    'write 5.0e+5 or 500000.0)')
        raise ControllerParamError(f'{where}: {key} must be a float, got {value!r}{hint}')
    if not math.isfinite(value):
        raise ControllerParamError(f'{where}: {key} is not finite ({value!r})')
    lo, hi = meta['lo'], meta['hi']
    lo_bad = value <= lo if meta.get('lo_open') else value < lo
    hi_bad = value >= hi if meta.get('hi_open') else value > hi
    if lo_bad or hi_bad:
        lb = '(' if meta.get('lo_open') else '['
        rb = ')' if meta.get('hi_open') else ']'
        raise ControllerParamError(
            f'{where}: {key} = {value!r} is outside {lb}{lo:g}, {hi:g}{rb} (check unit and sign)')
    return value


@dataclasses.dataclass(frozen=True)
class CvtParams(_NodeParams):
    """Parameters of the rule-based CVT controller (paper Section X)."""

    NODE = 'cvt_controller'

    control_period_s: float = _float(lo=0.0, hi=10.0, lo_open=True)
    start_gap_after_forward_lock_s: float = _float(**_TIME)
    shift_ratios: tuple = _ratios(5, lo=0.0, hi=5.0)
    non_drive_ratio: float = _float(lo=0.0, hi=5.0, lo_open=True)
    arrival_band_lower: float = _float(lo=0.5, hi=1.0)
    arrival_band_upper: float = _float(lo=1.0, hi=1.5)
    rearm_band_lower: float = _float(lo=0.5, hi=1.0)
    rearm_band_upper: float = _float(lo=1.0, hi=1.5)
    throttle_change_deadband_rad: float = _float(lo=0.0, hi=0.1)
    dcv_on_voltage_v: float = _float(**_VOLT)
    dcv_off_voltage_v: float = _float(**_VOLT)
    radius_min_m: float = _float(**_RADIUS)
    radius_max_m: float = _float(**_RADIUS)
    primary_radius_lower_bound_m: float = _float(**_RADIUS)
    primary_radius_upper_bound_m: float = _float(**_RADIUS)
    secondary_radius_lower_bound_m: float = _float(**_RADIUS)
    secondary_radius_upper_bound_m: float = _float(**_RADIUS)
    primary_pressure_lower_bound_pa: float = _float(**_PRESSURE)
    primary_pressure_upper_bound_pa: float = _float(**_PRESSURE)
    secondary_pressure_lower_bound_pa: float = _float(**_PRESSURE)
    secondary_pressure_upper_bound_pa: float = _float(**_PRESSURE)
    low_ratio_end_stop_exemption: bool = _bool()
    shift_min_primary_speed_rad_s: float = _float(lo=0.0, hi=1000.0)
    downshift_secondary_ceiling_exemption: bool = _bool()

    def _check_consistency(self, where):
        self._require_below(where, 'dcv_off_voltage_v', 'dcv_on_voltage_v')
        self._require_below(where, 'rearm_band_lower', 'arrival_band_lower', strict=False)
        self._require_below(where, 'arrival_band_upper', 'rearm_band_upper', strict=False)
        self._require_below(where, 'radius_min_m', 'radius_max_m')
        for side in ('primary', 'secondary'):
            lb, ub = f'{side}_radius_lower_bound_m', f'{side}_radius_upper_bound_m'
            self._require_below(where, 'radius_min_m', lb, strict=False)
            self._require_below(where, lb, ub)
            self._require_below(where, ub, 'radius_max_m', strict=False)
            self._require_below(where, f'{side}_pressure_lower_bound_pa',
                                f'{side}_pressure_upper_bound_pa')
        if not self.shift_ratios[0] <= self.non_drive_ratio <= self.shift_ratios[-1]:
            self._fail(where, 'non_drive_ratio',
                       f'= {self.non_drive_ratio!r} is outside the shift_ratios range')


@dataclasses.dataclass(frozen=True)
class TccParams(_NodeParams):
    """Parameters of the TCC lock/unlock strategy (paper Section XII-A)."""

    NODE = 'tcc_controller'

    control_period_s: float = _float(lo=0.0, hi=10.0, lo_open=True)
    pad_after_forward_lock_s: float = _float(**_TIME)
    on_hold_s: float = _float(**_TIME)
    off_hold_s: float = _float(**_TIME)
    lock_ratio_threshold: float = _float(lo=0.0, hi=5.0, lo_open=True)
    throttle_threshold_v: float = _float(**_VOLT)
    solenoid_on_voltage_v: float = _float(**_VOLT)
    solenoid_off_voltage_v: float = _float(**_VOLT)
    allow_relock_after_unlock: bool = _bool()

    def _check_consistency(self, where):
        self._require_below(where, 'solenoid_off_voltage_v', 'solenoid_on_voltage_v')


@dataclasses.dataclass(frozen=True)
class SequencerParams(_NodeParams):
    """Parameters of the forward/reverse clutch sequencer (paper Sections XI, XII-A, XII-C)."""

    NODE = 'clutch_sequencer'

    control_period_s: float = _float(lo=0.0, hi=10.0, lo_open=True)
    startup_gap_s: float = _float(**_TIME)
    min_release_time_s: float = _float(**_TIME)
    neutral_dwell_s: float = _float(**_TIME)
    solenoid_on_voltage_v: float = _float(**_VOLT)
    solenoid_off_voltage_v: float = _float(**_VOLT)

    def _check_consistency(self, where):
        self._require_below(where, 'solenoid_off_voltage_v', 'solenoid_on_voltage_v')


_NODES = (CvtParams, TccParams, SequencerParams)
NODE_NAMES = tuple(cls.NODE for cls in _NODES)
"""The node blocks ``config/controllers.yaml`` must hold."""


@dataclasses.dataclass(frozen=True)
class ControllerParams:
    """The three controllers' parameters plus the file they came from."""

    cvt: CvtParams
    tcc: TccParams
    sequencer: SequencerParams
    source: str = '<mapping>'

    @property
    def control_period_s(self):
        """The common control period [s] (checked equal in all three nodes)."""
        return self.cvt.control_period_s


def default_controllers_path():
    """Return the path of ``config/controllers.yaml`` (checkout or installed share dir)."""
    return find_config_path('controllers.yaml')


def controller_params_from_dict(data, source='<mapping>'):
    """Validate a parsed controllers.yaml mapping and return :class:`ControllerParams`."""
    if not isinstance(data, dict):
        raise ControllerParamError(f'{source}: expected a mapping of node names at the top level')
    unknown = sorted(set(data) - set(NODE_NAMES), key=str)
    if unknown:
        raise ControllerParamError(
            f'{source}: unknown node {unknown[0]!r} (known: {", ".join(NODE_NAMES)})')
    out = {}
    for cls in _NODES:
        node = cls.NODE
        if node not in data:
            raise ControllerParamError(f'{source}: missing node {node!r}')
        block = data[node]
        if not isinstance(block, dict) or set(block) != {'ros__parameters'}:
            raise ControllerParamError(
                f'{source}: {node} must hold exactly one key, ros__parameters '
                f'(got {sorted(block) if isinstance(block, dict) else block!r})')
        out[node] = cls.from_ros_parameters(block['ros__parameters'], source)
    periods = {node: p.control_period_s for node, p in out.items()}
    if len(set(periods.values())) != 1:
        raise ControllerParamError(
            f'{source}: control_period_s differs between nodes ({periods}); '
            'all controllers run on the same tick')
    return ControllerParams(out['cvt_controller'], out['tcc_controller'],
                            out['clutch_sequencer'], str(source))


def load_controller_params(path=None):
    """Read and validate ``config/controllers.yaml`` (or ``path``)."""
    path = Path(path) if path is not None else default_controllers_path()
    try:
        with path.open() as fh:
            data = yaml.safe_load(fh)
    except yaml.YAMLError as exc:
        raise ControllerParamError(f'{path}: not valid YAML ({exc})'.replace('\n', ' ')) from None
    except OSError as exc:
        raise ControllerParamError(f'{path}: cannot read ({exc.strerror})') from None
    return controller_params_from_dict(data, str(path))
