# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""What the plant reports: PlantState fields and the controllers' observation.

Both are computed from the same numbers (state x, outputs y, modes), and the
observation is a subset of the PlantState fields with the same names, so a
controller fed from the ``/vehicle/plant/state`` topic sees exactly what the
offline runner hands it (``PlantObservation.from_mapping(plant_state_fields)``).

Clutch states (PlantState.msg, ``ClutchState``): LOCKED while the element's
mode is locked (stuck), SLIPPING while it is not locked but its plates carry a
normal force (``*_normal_force_n`` > 0), OPEN otherwise.
"""
import math

from icepowertrain_ros.control.observation import ClutchState, OBSERVATION_FIELDS
from icepowertrain_ros.model import layout as L

__all__ = ['CLUTCH_STATE_FIELDS', 'PLANT_STATE_FIELDS', 'clutch_states', 'observation',
           'plant_state_fields', 'tick_of_time']

CLUTCH_STATE_FIELDS = ('tcc_state', 'forward_clutch_state', 'reverse_clutch_state')
"""PlantState's clutch-state fields, in the order :func:`clutch_states` returns them."""

PLANT_STATE_FIELDS = (('tick', 'sim_time_s') + L.STATE_NAMES + L.MODE_NAMES
                      + CLUTCH_STATE_FIELDS + L.OUTPUT_NAMES)
"""Every PlantState.msg field except ``header``, in message order."""

_CLUTCHES = ((L.M_TCC, L.Y_FN_TCC), (L.M_FC, L.Y_FN_FC), (L.M_RC, L.Y_FN_RC))


def clutch_states(x, y, modes):
    """Return ``(tcc, forward, reverse)`` as :class:`ClutchState` values.

    ``x`` is unused (kept for a uniform signature with the other helpers).
    """
    del x
    out = []
    for mode, fn in _CLUTCHES:
        if modes[mode]:
            out.append(ClutchState.LOCKED)
        elif y[fn] > 0.0:
            out.append(ClutchState.SLIPPING)
        else:
            out.append(ClutchState.OPEN)
    return tuple(out)


def tick_of_time(t, dt=0.1):
    """Control tick in force at time ``t``: k for k*dt <= t < (k+1)*dt (1e-6 dt guard)."""
    return int(math.floor(t / dt + 1e-6))


def plant_state_fields(tick, t, x, y, modes):
    """Return ``{field: value}`` with every PlantState field except ``header``.

    Floats for states and outputs, bools for modes, ints for the clutch states
    and the tick, in message order.
    """
    fields = {'tick': int(tick), 'sim_time_s': float(t)}
    fields.update(zip(L.STATE_NAMES, (float(v) for v in x)))
    fields.update(zip(L.MODE_NAMES, (bool(m) for m in modes)))
    fields.update(zip(CLUTCH_STATE_FIELDS, (int(c) for c in clutch_states(x, y, modes))))
    fields.update(zip(L.OUTPUT_NAMES, (float(v) for v in y)))
    return fields


def observation(t, x, y, modes):
    """Return ``{field: value}`` with every PlantObservation field (see module doc)."""
    fields = plant_state_fields(0, t, x, y, modes)
    return {name: fields[name] for name in OBSERVATION_FIELDS}
