# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The closed loop at 10 Hz, offline: scenario -> controllers -> plant -> record.

Order of one control tick k (t_k = k * dt, dt = 0.1 s), the same in the ROS
lockstep graph:

1. the observation is built from the plant state at t_k, its outputs computed
   with the inputs held over the previous interval (all zero before tick 0);
2. ``cmd = controllers.step(k, observation)`` (driver input, clutch sequencer,
   TCC, CVT: :class:`~icepowertrain_ros.control.closed_loop.ControllerSet`);
3. ``u = [*cmd.as_input_vector(), cmd.brake_force_n]`` (layout.INPUT_NAMES);
4. ``model.advance(state, u, dt, sample_dt)`` integrates to t_{k+1} with u held.

Steps 1-3 are :meth:`ClosedLoop.tick` (one function; a ROS node reuses it, or
:meth:`ClosedLoop.command` when its observation comes from a PlantState
message). :func:`run_offline` adds step 4 and the recording.
"""
import dataclasses
import math
import time

import numpy as np

from icepowertrain_ros.model import layout as L
from icepowertrain_ros.runner.observation import observation
from icepowertrain_ros.runner.record import Event, RunRecord, describe_switch

__all__ = ['ClosedLoop', 'TickRecord', 'run_offline', 'check_sample_dt']


def check_sample_dt(sample_dt, dt=0.1):
    """Return ``sample_dt`` as a float (or None); ValueError unless it divides ``dt``."""
    if sample_dt is None or sample_dt == 0:
        return None
    sample_dt = float(sample_dt)
    if not (math.isfinite(sample_dt) and sample_dt > 0.0):
        raise ValueError(f'sample step must be a positive number of seconds, got {sample_dt!r}')
    n = dt / sample_dt
    if abs(n - round(n)) > 1e-6 or round(n) < 1:
        raise ValueError(f'sample step {sample_dt:g} s does not divide the control period '
                         f'{dt:g} s (use e.g. 0.01, 0.02, 0.05 or 0.1)')
    return sample_dt


class ClosedLoop:
    """The controllers wired to a plant model, one control tick at a time.

    Parameters
    ----------
    model : icepowertrain_ros.model.simulate.PlantModel
        Used for its outputs (and by :func:`run_offline` to integrate).
    controllers : icepowertrain_ros.control.closed_loop.ControllerSet
        Stepped once per tick, ticks increasing from 0.

    A controller node that gets its observation from a PlantState message
    needs no model: ``ClosedLoop(None, controllers).command(k, fields)``
    (PlantState's fields include every PlantObservation field by name).

    """

    def __init__(self, model, controllers):
        self.model = model
        self.controllers = controllers
        self.dt = float(controllers.dt_s)
        self.reset()

    def reset(self):
        """Start again at tick 0 (resets the controllers, the held inputs to zero)."""
        self.controllers.reset()
        self.u_held = np.zeros(L.N_INPUTS)
        self.last_outputs = None
        self.last_observation = None

    def tick_time(self, k):
        """Start time of tick ``k`` [s]."""
        return self.controllers.tick_time(k)

    def outputs(self, state, u=None):
        """Derived outputs (layout.OUTPUTS) of ``state`` with inputs ``u`` (default: held)."""
        u = self.u_held if u is None else u
        return self.model.outputs(state.x, u, state.modes)

    def command(self, k, obs):
        """Steps 2-3: return ``(cmd, u)`` for tick ``k`` from an observation mapping."""
        cmd = self.controllers.step(k, obs)
        u = np.empty(L.N_INPUTS)
        u[:L.U_BRAKE] = cmd.as_input_vector()
        u[L.U_BRAKE] = cmd.brake_force_n
        self.u_held = u.copy()
        return cmd, u

    def tick(self, k, state):
        """Steps 1-3: return ``(cmd, u)`` for tick ``k`` from the plant state at t_k.

        ``state.t`` must be t_k. The observation and the outputs it was built
        from stay available as :attr:`last_observation` and :attr:`last_outputs`.
        """
        t_k = self.tick_time(k)
        if abs(state.t - t_k) > 1e-6:
            raise ValueError(f'tick {k} starts at t = {t_k:g} s but the plant state is at '
                             f't = {state.t:.9g} s')
        y = self.outputs(state)
        obs = observation(t_k, state.x, y, state.modes)
        self.last_outputs = y
        self.last_observation = obs
        return self.command(k, obs)


@dataclasses.dataclass
class TickRecord:
    """What one tick produced; handed to ``on_tick`` (e.g. a bag recorder) as it happens.

    ``samples_*`` cover (t_k, t_k + dt]; for tick 0 they start with the initial
    state at t = 0. ``x``, ``y``, ``modes`` are the state at t_k the
    controllers observed (``obs``).
    """

    k: int
    t: float
    x: np.ndarray
    y: np.ndarray
    modes: np.ndarray
    obs: dict
    cmd: object
    u: np.ndarray
    samples_t: np.ndarray
    samples_x: np.ndarray
    samples_y: np.ndarray
    samples_modes: np.ndarray
    events: list
    wall_s: float


class _Builder:
    """Collects ticks into the arrays of a RunRecord."""

    def __init__(self):
        self.samples = ([], [], [], [])
        self.ticks = []
        self.events = []

    def add(self, rec):
        for dst, src in zip(self.samples, (rec.samples_t, rec.samples_x, rec.samples_y,
                                           rec.samples_modes)):
            dst.append(np.asarray(src))
        self.ticks.append(rec)
        self.events.extend(rec.events)

    def finish(self, scenario, dt, sample_dt, initial):
        n_ticks = len(self.ticks)
        rec = RunRecord.empty(scenario, dt, sample_dt, 0, n_ticks)
        if self.samples[0]:
            rec.t = np.concatenate(self.samples[0])
            rec.x = np.concatenate(self.samples[1]).reshape(-1, L.N_STATES)
            rec.y = np.concatenate(self.samples[2]).reshape(-1, L.N_OUTPUTS)
            rec.modes = np.concatenate(self.samples[3]).reshape(-1, L.N_MODES).astype(np.int8)
        else:  # not even one tick: the initial state alone
            t0, x0, y0, m0 = initial
            rec.t = np.array([t0])
            rec.x, rec.y = x0[None, :].copy(), y0[None, :].copy()
            rec.modes = m0[None, :].astype(np.int8)
        for i, tr in enumerate(self.ticks):
            rec.tick[i] = tr.k
            rec.tick_t[i] = tr.t
            rec.u[i] = tr.u
            rec.gear_request[i] = int(tr.cmd.gear_request)
            rec.effective_gear[i] = int(tr.cmd.effective_gear)
            rec.sequencer_phase[i] = tr.cmd.sequencer_phase.name
            rec.desired_ratio[i] = tr.cmd.desired_ratio
            rec.tick_x[i], rec.tick_y[i], rec.tick_modes[i] = tr.x, tr.y, tr.modes
        rec.events = list(self.events)
        return rec


def _events_of(info, modes_start):
    """Turn StepInfo.events into Events, describing each by the mode change it made."""
    out = []
    before = np.asarray(modes_start).copy()
    for t, switch, modes_after in info.events:
        modes_after = np.asarray(modes_after).copy()
        out.append(Event(float(t), switch, describe_switch(switch, before, modes_after),
                         modes_after))
        before = modes_after
    return out


def run_offline(scenario='traffic', duration_s=None, model=None, controllers=None,
                sample_dt=0.01, on_tick=None, on_error='raise'):
    """Run the closed loop offline and return a :class:`RunRecord`.

    Parameters
    ----------
    scenario : str
        Scenario name or path (``config/scenarios``); ignored when
        ``controllers`` is given (its scenario is used).
    duration_s : float, optional
        Simulated time [s]; default the scenario's ``duration_s``. Rounded up
        to whole ticks.
    model : PlantModel, optional
        Default ``PlantModel.from_config()``.
    controllers : ControllerSet, optional
        Default ``ControllerSet.from_config(scenario)``; it is reset first.
    sample_dt : float or None
        High-rate sample step [s], must divide the control period; None
        samples the state at the ticks only.
    on_tick : callable, optional
        Called with each :class:`TickRecord` right after its interval is
        integrated (write a bag incrementally with it).
    on_error : 'raise' or 'return'
        What a :class:`SolverError` or :class:`InputError` of the plant does:
        propagate, or end the run and return the record so far with
        ``status`` 'solver error' / 'input error' and ``error`` set.

    """
    from icepowertrain_ros.control.closed_loop import ControllerSet
    from icepowertrain_ros.model.simulate import InputError, PlantModel, SolverError

    if on_error not in ('raise', 'return'):
        raise ValueError(f"on_error must be 'raise' or 'return', got {on_error!r}")
    if controllers is None:
        controllers = ControllerSet.from_config(scenario)
    if controllers.scenario is None and duration_s is None:
        raise ValueError('controllers without a scenario need an explicit duration_s')
    name = controllers.scenario.name if controllers.scenario is not None else str(scenario)
    if model is None:
        model = PlantModel.from_config()
    loop = ClosedLoop(model, controllers)
    dt = loop.dt
    sample_dt = check_sample_dt(sample_dt, dt)
    duration = float(controllers.scenario.duration_s if duration_s is None else duration_s)
    if not (math.isfinite(duration) and duration > 0.0):
        raise ValueError(f'duration must be a positive number of seconds, got {duration_s!r}')
    n_ticks = int(math.ceil(duration / dt - 1e-9))

    state = model.initial_state()
    y0 = loop.outputs(state)
    initial = (state.t, state.x.copy(), y0, state.modes.copy())
    builder = _Builder()
    wall_start = time.perf_counter()
    status, error = 'complete', None
    for k in range(n_ticks):
        wall0 = time.perf_counter()
        cmd, u = loop.tick(k, state)
        x_k, modes_k, y_k, obs = (state.x.copy(), state.modes.copy(), loop.last_outputs,
                                  loop.last_observation)
        try:
            new_state, info = model.advance(state, u, dt, sample_dt)
        except (SolverError, InputError) as exc:
            if on_error == 'raise':
                raise
            status = 'solver error' if isinstance(exc, SolverError) else 'input error'
            error = exc
            break
        if sample_dt is None or not info.samples_t:
            st = [new_state.t]
            sx = [new_state.x]
            sm = [new_state.modes]
        else:
            st, sx, sm = list(info.samples_t), list(info.samples_x), list(info.samples_modes)
            # t_{k+1} itself is sampled with exactly the state the next tick observes
            if abs(st[-1] - new_state.t) > 1e-9:
                st.append(new_state.t)
                sx.append(new_state.x)
                sm.append(new_state.modes)
            else:
                sx[-1], sm[-1] = new_state.x, new_state.modes
        st = [round(float(v), 9) for v in st]   # on the ns grid of the bag's stamps
        sy = [model.outputs(xs, u, ms) for xs, ms in zip(sx, sm)]
        if k == 0:
            st, sx, sy, sm = ([initial[0]] + st, [initial[1]] + sx, [initial[2]] + sy,
                              [initial[3]] + sm)
        rec = TickRecord(
            k=k, t=loop.tick_time(k), x=x_k, y=y_k, modes=modes_k, obs=obs, cmd=cmd, u=u,
            samples_t=np.asarray(st, dtype=float),
            samples_x=np.asarray(sx, dtype=float).reshape(-1, L.N_STATES),
            samples_y=np.asarray(sy, dtype=float).reshape(-1, L.N_OUTPUTS),
            samples_modes=np.asarray(sm).reshape(-1, L.N_MODES).astype(np.int8),
            events=_events_of(info, modes_k), wall_s=time.perf_counter() - wall0)
        builder.add(rec)
        if on_tick is not None:
            on_tick(rec)
        state = new_state
    record = builder.finish(name, dt, sample_dt, initial)
    record.duration_s = duration
    record.wall_time_s = time.perf_counter() - wall_start
    record.status = status
    if error is not None:
        record.error = str(error)
        record.error_time = float(getattr(error, 't', record.end_time) or record.end_time)
        record.error_subsystem = getattr(error, 'subsystem', None)
    return record
