# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""``plant``: the powertrain model on ROS topics, and the graph's only clock source.

Owns a :class:`~icepowertrain_ros.model.simulate.PlantModel` and integrates it
in 0.1 s ticks with the commands of each tick held (zero-order hold). Per tick
k it publishes ``plant/tick_state``, ``/clock`` (t_k) and ``plant/state``
(the state at t_k, its outputs evaluated with the inputs held over the
previous interval, zeros before tick 0: exactly what
:class:`~icepowertrain_ros.runner.offline.ClosedLoop` observes), then,
once the inputs of tick k are settled, ``plant/applied_inputs`` (what is
integrated, with ``clamped_mask``), the state samples of (t_k, t_{k+1})
every ``sample_dt_s`` and the switching events on ``plant/events``; then
tick k+1 starts. ``/diagnostics`` reports
solver health, lockstep waits and timeouts, command ages, clamping and the
real-time factor, once a second (wall time) and at once on a fault.

Time modes (parameter ``mode``):

* ``lockstep`` (default): the plant waits until every source listed in
  ``lockstep.wait_for`` has sent its command stamped tick k, then integrates.
  Deterministic: a run equals :func:`~icepowertrain_ros.runner.offline.run_offline`
  of the same scenario. While waiting it re-publishes the tick's ``/clock``
  and state every ``lockstep.resend_period_s``. A source silent for
  ``lockstep.timeout_s`` (``startup_timeout_s`` for tick 0) is reported; then
  ``lockstep.on_timeout: hold`` holds its last command and stops waiting for
  it until it sends again (a restarted node rejoins), ``stop`` ends the run
  (exit status 3).
* ``realtime``: ticks follow the wall clock (``realtime.real_time_factor``
  times real time, after the first commands arrived). Tick k is integrated at
  the start of wall slot k+1 with the newest command of each source; a
  command older than ``realtime.max_command_age_s`` (wall) puts the whole
  plant in the safe state (engine 2 V idle, clutch and DCV solenoids off,
  brake force ``safe_state.brake_force_n``) until the source is back. A late
  slot counts as missed ticks (the simulated time then falls behind).

``plant/state`` carries every sample (every ``sample_dt_s``, as the offline
run log does), each once. ``plant/tick_state`` (``publish_tick_state``)
carries the tick-start states alone, and the lockstep re-sends: a controller
needs one state per tick, so the graph remaps the controllers'
``plant/state`` to it; the samples in between then wake only the recorder,
and a bag of ``plant/state`` never holds a re-sent sample twice.

Inputs out of range are clamped, NaN/inf replaced by the safe value
(:mod:`icepowertrain_ros.nodes.inputs`), flagged in ``clamped_mask`` and on
/diagnostics; never integrated. A solver failure ends the run (exit status
1, the error on ``plant/events`` and /diagnostics). With ``duration_s`` > 0
the node exits 0 after the last tick.

Every model parameter of ``config/plant/*.yaml`` is a read-only ROS parameter
``<section>.<name>`` (range and unit in its descriptor; ``-p
engine.crank_inertia:=0.15`` overrides it), besides the parameters of
:data:`PLANT_PARAMS` (``config/graph.yaml``).
"""
import math
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from icepowertrain_msgs.msg import (ActuatorVoltages, ClutchCommand, DcvCommand, DriverInput,
                                    GearStatus, PlantState, TccCommand, ThrottleCommand)
import numpy as np
from rclpy.duration import Duration
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from icepowertrain_ros.control.observation import ClutchState, GearMode
from icepowertrain_ros.io.plant_state_cdr import EncoderMismatch, PlantStateEncoder
from icepowertrain_ros.model import layout as L
from icepowertrain_ros.model.params import load_groups, ParameterError
from icepowertrain_ros.model.simulate import InputError, PlantModel, SolverError
from icepowertrain_ros.nodes import common as C
from icepowertrain_ros.nodes import inputs as I
from icepowertrain_ros.nodes.common import ParamSpec, StartupError
from icepowertrain_ros.runner.observation import clutch_states, tick_of_time
from icepowertrain_ros.runner.offline import check_sample_dt
from icepowertrain_ros.runner.record import describe_switch, Event

__all__ = ['PlantNode', 'main', 'PLANT_PARAMS']

PLANT_PARAMS = (
    ParamSpec('mode', 'lockstep', 'time mode: lockstep (wait for every command of a tick) '
              'or realtime (follow the wall clock)', choices=('lockstep', 'realtime')),
    ParamSpec('control_period_s', 0.1, 'control tick length (the controllers\' period)',
              lo=0.001, hi=10.0, unit='s'),
    ParamSpec('sample_dt_s', 0.01, 'step of the published state samples; must divide '
              'control_period_s (= control_period_s: tick-start states only)',
              lo=0.0001, hi=10.0, unit='s'),
    ParamSpec('duration_s', 0.0, 'simulated time to run, then exit 0; 0 = until stopped',
              lo=0.0, hi=1.0e7, unit='s'),
    ParamSpec('plant_config_dir', '', 'folder of the model parameter files; empty = '
              'config/plant (checkout or installed share)'),
    ParamSpec('startup_timeout_s', 60.0, 'wall time to wait for the first commands '
              '(tick 0) before the timeout rule applies', lo=0.1, hi=3600.0, unit='s'),
    ParamSpec('startup_wait_for_subscribers', '', 'comma-separated TOPIC:N entries (TOPIC '
              'one of the plant\'s topics, e.g. plant/applied_inputs:1): tick 0 starts once '
              'each has N matched subscribers (a recorder or monitor that must not miss the '
              'start), or after startup_timeout_s; empty: none'),
    ParamSpec('lockstep.wait_for', list(I.SOURCES), 'command sources a lockstep tick waits '
              'for', choices=I.SOURCES),
    ParamSpec('lockstep.timeout_s', 5.0, 'wall time to wait for a tick\'s commands before '
              'the on_timeout rule applies', lo=0.01, hi=3600.0, unit='s'),
    ParamSpec('lockstep.on_timeout', 'hold', 'after a lockstep timeout: hold the missing '
              'source\'s last command and go on, or stop the run', choices=('hold', 'stop')),
    ParamSpec('lockstep.resend_period_s', 0.25, 're-publish /clock and the tick state this '
              'often while waiting', lo=0.01, hi=60.0, unit='s'),
    ParamSpec('realtime.real_time_factor', 1.0, 'simulated seconds per wall second in '
              'realtime mode', lo=0.01, hi=100.0),
    ParamSpec('realtime.max_command_age_s', 0.5, 'realtime: a command source silent this '
              'long (wall) puts the plant in the safe state', lo=0.01, hi=3600.0, unit='s'),
    ParamSpec('safe_state.throttle_voltage_v', 2.0, 'safe state: engine actuator voltage '
              '(paper XI: 2 V idle)', lo=0.0, hi=12.0, unit='V'),
    ParamSpec('safe_state.brake_force_n', 250.0, 'safe state: brake pedal force',
              lo=0.0, hi=2000.0, unit='N'),
    ParamSpec('diagnostics_period_s', 1.0, 'publish /diagnostics this often (wall time), '
              'and at once on a fault', lo=0.05, hi=3600.0, unit='s'),
    ParamSpec('state_qos_depth', 100, 'keep-last depth of the plant/state publisher',
              lo=1, hi=100000),
    ParamSpec('publish_tick_state', True, 'also publish each tick-start state on '
              'plant/tick_state, re-sent while lockstep waits (the graph remaps the controllers\' '
              'plant/state to it); false: re-send on plant/state'),
    C.EXECUTOR_PARAM,
)


def _physics_specs(groups):
    """ParamSpecs of every model parameter, defaults = the file values."""
    specs = []
    for sec, group in groups.items():
        for name, (unit, lo, hi, doc) in type(group).spec().items():
            specs.append(ParamSpec(
                f'{sec}.{name}', float(getattr(group, name)),
                (doc or f'{sec} parameter {name}') + ' (config/plant)',
                lo=lo if math.isfinite(lo) else None, hi=hi if math.isfinite(hi) else None,
                unit=unit if unit != '-' else ''))
    return specs


class _Source:
    """Bookkeeping of one command source."""

    def __init__(self, name):
        self.name = name
        self.pending = {}          # tick -> {input index: value}
        self.newest = None         # values of the newest message (realtime hold)
        self.newest_tick = None
        self.applied = None        # values used for the last integrated tick
        self.last_wall = None      # wall time of the last message
        self.received = 0
        self.held_ticks = 0
        self.absent = False        # lockstep hold: not waited for until it sends again

    def age_wall(self, now):
        return math.inf if self.last_wall is None else now - self.last_wall


def _level(name):
    return {'OK': DiagnosticStatus.OK, 'WARN': DiagnosticStatus.WARN,
            'ERROR': DiagnosticStatus.ERROR}[name]


class PlantNode(Node):
    """The plant node (module doc). ``node_kwargs`` go to rclpy's Node (context, ...)."""

    def __init__(self, **node_kwargs):
        super().__init__('plant', **node_kwargs)
        self.exit_code = None
        self._init_parameters()
        self._init_ros()
        self._init_run()

    # ---------------------------------------------------------- set-up
    def _init_parameters(self):
        if C.use_sim_time(self):
            raise StartupError(f'parameter use_sim_time of {self.get_fully_qualified_name()} '
                               'must be false: the plant is the clock source (/clock)')
        p = C.declare_parameters(self, PLANT_PARAMS)
        self.p = p
        self.dt = p['control_period_s']
        try:
            sd = check_sample_dt(p['sample_dt_s'], self.dt)
        except ValueError as exc:
            raise StartupError(f'parameter sample_dt_s of {self.get_fully_qualified_name()}:'
                               f' {exc}') from None
        self.sample_dt = None if sd is None or abs(sd - self.dt) < 1e-12 else sd
        wait_for = p['lockstep.wait_for']
        if len(set(wait_for)) != len(wait_for):
            raise StartupError('parameter lockstep.wait_for lists a source twice: '
                               f'{wait_for}')
        self.wait_for = tuple(wait_for)
        self.startup_subs = self._parse_startup_subscribers(p['startup_wait_for_subscribers'])
        cfg = p['plant_config_dir'] or None
        try:
            groups = load_groups(cfg)
            specs = _physics_specs(groups)
            values = C.declare_parameters(self, specs)
            overrides = {s.name: values[s.name] for s in specs
                         if values[s.name] != s.default}
            if overrides:
                groups = load_groups(cfg, overrides)
            self.model = PlantModel(groups)
        except (ParameterError, ValueError) as exc:
            raise StartupError(' '.join(str(exc).split())) from None
        # load the compiled model now (numba cache), not in the first tick of the run
        st = self.model.initial_state()
        self.model.advance(st, np.zeros(L.N_INPUTS), 1e-3, None)
        if overrides:
            self.get_logger().info(f'model parameters overridden: {sorted(overrides)}')

    def _parse_startup_subscribers(self, entries):
        where = f'parameter startup_wait_for_subscribers of {self.get_fully_qualified_name()}'
        known = ('plant/state', 'plant/tick_state', 'plant/applied_inputs', 'plant/events',
                 '/clock', '/diagnostics')
        out = []
        for e in entries.replace(',', ' ').split():
            if not e:
                continue
            topic, _, n = e.rpartition(':')
            if topic not in known or not n.isdigit():
                raise StartupError(f'{where}: {e!r} is not TOPIC:N with TOPIC one of '
                                   f'{", ".join(known)}')
            out.append((topic, int(n)))
        return out

    def _init_ros(self):
        T = C.TOPICS
        self.pub_clock = self.create_publisher(Clock, T['clock'], C.CLOCK_QOS, **C.quiet_pub())
        self.pub_state = self.create_publisher(
            PlantState, T['state'], C.state_publisher_qos(self.p['state_qos_depth']),
            **C.quiet_pub())
        self.pub_tick_state = None
        if self.p['publish_tick_state']:
            self.pub_tick_state = self.create_publisher(PlantState, T['tick_state'],
                                                        C.COMMAND_QOS, **C.quiet_pub())
        self.pub_applied = self.create_publisher(ActuatorVoltages, T['applied_inputs'],
                                                 C.COMMAND_QOS, **C.quiet_pub())
        self.pub_events = self.create_publisher(String, T['events'], C.COMMAND_QOS,
                                                **C.quiet_pub())
        self.pub_diag = self.create_publisher(DiagnosticArray, T['diagnostics'],
                                              C.DIAGNOSTICS_QOS, **C.quiet_pub())
        types = {'throttle': ThrottleCommand, 'driver_input': DriverInput,
                 'clutch': ClutchCommand, 'tcc': TccCommand, 'dcv': DcvCommand}
        self.sources = {s: _Source(s) for s in I.SOURCES}
        self._subs = [self.create_subscription(
            types[s], I.SOURCE_TOPICS[s], (lambda m, s=s: self._on_command(s, m)),
            C.COMMAND_QOS, **C.quiet_sub()) for s in I.SOURCES]
        # for /diagnostics only: the sequencer's effective gear mode and phase
        self._subs.append(self.create_subscription(GearStatus, T['gear_status'],
                                                   self._on_gear_status, C.COMMAND_QOS,
                                                   **C.quiet_sub()))
        # wall-clock timers (the plant's own clock is system time: it is the clock)
        if self.p['mode'] == 'lockstep':
            self._timer = self.create_timer(0.02, self._lockstep_timer)
        else:
            self._rt_period = self.dt / self.p['realtime.real_time_factor']
            self._timer = self.create_timer(0.02, self._realtime_timer)   # start-up phase
        self._diag_timer = self.create_timer(self.p['diagnostics_period_s'],
                                             self._publish_diagnostics)

    def _init_run(self):
        self.safe = I.safe_inputs(self.p['safe_state.throttle_voltage_v'],
                                  self.p['safe_state.brake_force_n'])
        self.state = self.model.initial_state()
        self.k = 0
        self.u_held = np.zeros(L.N_INPUTS)   # what the tick-0 outputs are evaluated with
        for s in self.sources.values():      # nothing received yet: the safe values
            s.applied = {i: float(self.safe[i]) for _f, i in I.SOURCE_FIELDS[s.name]}
        dur = self.p['duration_s']
        self.n_ticks = int(math.ceil(dur / self.dt - 1e-9)) if dur > 0 else None
        self.status = 'starting'
        self.error = None
        self._tick_bytes = None   # the tick-start PlantState, serialized (None: not yet)
        try:   # every PlantState goes out as its CDR bytes (io/plant_state_cdr.py)
            self.encoder = PlantStateEncoder(PlantState)
        except EncoderMismatch as exc:
            raise StartupError(f'{exc}; rebuild the messages (make setup)') from None
        self._tick_published_wall = None
        self._last_resend = None
        self._startup_wall = time.monotonic()
        self._wall_start = None
        self._wall_end = None
        self._rt_w0 = None
        self._gate_open = False
        # statistics
        self.stats = dict(resends=0, timeouts=0, clamped_ticks=0, clamped_last_mask=0,
                          clamped_inputs=set(), missed_ticks=0, safe_state_ticks=0,
                          events_total=0, steps_last=0, rhs_last=0, events_last=0,
                          events_max=0, wall_ms_last=0.0, wait_ms_sum=0.0, wait_ms_max=0.0,
                          wait_n=0, total_wait_s=0.0, total_integrate_s=0.0,
                          total_publish_s=0.0)
        self.safe_state_active = False
        self.safe_state_reason = ''
        self._diag_dirty = False
        self.gear_request = 0
        self.gear_status = None
        self.get_logger().info(
            f'plant ready: mode {self.p["mode"]}, tick {self.dt:g} s, samples every '
            f'{(self.sample_dt or self.dt):g} s, '
            + (f'{self.n_ticks} ticks ({self.p["duration_s"]:g} s)' if self.n_ticks
               else 'no end') + f', waits for {", ".join(self.wait_for) or "nothing"}')

    # ------------------------------------------------------- commands
    def _on_command(self, source, msg):
        src = self.sources[source]
        now = time.monotonic()
        tick = int(msg.tick)
        vals = I.command_values(source, msg)
        src.last_wall = now
        src.received += 1
        if source == 'driver_input':
            vals = dict(vals)
            vals['gear'] = int(msg.gear_request)
        if src.newest_tick is None or tick >= src.newest_tick:
            src.newest, src.newest_tick = vals, tick
        if tick >= self.k:
            src.pending[tick] = vals
        if src.absent:
            src.absent = False
            self.get_logger().info(f'{I.SOURCE_TOPICS[source]} is back (tick {tick}); '
                                   'waiting for it again')
            self._diag_dirty = True
        if self.p['mode'] == 'lockstep':
            self._lockstep_try()

    def _on_gear_status(self, msg):
        self.gear_status = (int(msg.tick), int(msg.effective_gear), msg.phase_name)

    # ------------------------------------------------------- lockstep
    def _expected(self):
        return [s for s in self.wait_for if not self.sources[s].absent]

    def _missing(self):
        return [s for s in self._expected() if self.k not in self.sources[s].pending]

    def _gate(self, now):
        """Tick 0 waits until the graph is discovered (fewer re-sends at start-up)."""
        if self._gate_open:
            return True
        ready = all(self.count_publishers(I.SOURCE_TOPICS[s]) > 0 for s in self.wait_for)
        subs = self.pub_state.get_subscription_count() + (
            self.pub_tick_state.get_subscription_count() if self.pub_tick_state else 0)
        ready = ready and (not self.wait_for or subs > 0)
        pubs = {'plant/state': self.pub_state, 'plant/tick_state': self.pub_tick_state,
                'plant/applied_inputs': self.pub_applied, 'plant/events': self.pub_events,
                '/clock': self.pub_clock, '/diagnostics': self.pub_diag}
        for topic, n in self.startup_subs:
            pub = pubs[topic]
            if pub is not None and pub.get_subscription_count() < n:
                ready = False
        if ready or now - self._startup_wall > self.p['startup_timeout_s']:
            if not hasattr(self, '_gate_ready_at'):
                self._gate_ready_at = now
            if now - self._gate_ready_at >= 0.2 or not ready:   # let the pairs match
                self._gate_open = True
        return self._gate_open

    def _lockstep_timer(self):
        if self.exit_code is not None:
            return
        now = time.monotonic()
        if self._tick_bytes is None:
            if self._gate(now):
                self._publish_tick_start()
                self._lockstep_try()
            return
        self._lockstep_try()
        if self._tick_bytes is None or self.exit_code is not None:
            return
        waited = now - self._tick_published_wall
        limit = self.p['startup_timeout_s'] if self.k == 0 else self.p['lockstep.timeout_s']
        missing = self._missing()
        if missing and waited > limit:
            self._lockstep_timeout(missing, waited)
            return
        if now - self._last_resend >= self.p['lockstep.resend_period_s']:
            self._resend()

    def _lockstep_try(self):
        t0 = time.monotonic()
        while (self.exit_code is None and self._tick_bytes is not None
               and not self._missing()):
            self._step(self._lockstep_inputs())
            if time.monotonic() - t0 > 0.05:   # let the executor run (Ctrl-C, timers)
                break

    def _lockstep_inputs(self):
        used = {}
        for name, src in self.sources.items():
            vals = src.pending.get(self.k)
            if vals is None:
                vals = src.applied
                src.held_ticks += 1
            used[name] = vals
        return used, False

    def _lockstep_timeout(self, missing, waited):
        t_k = C.tick_time(self.k, self.dt)
        what = ', '.join(f'{I.SOURCE_TOPICS[s]} (from {I.SOURCE_PUBLISHERS[s]})'
                         for s in missing)
        self.stats['timeouts'] += 1
        text = (f'lockstep: no {what} for tick {self.k} (t = {t_k:.3f} s) within '
                f'{waited:.1f} s')
        if self.p['lockstep.on_timeout'] == 'stop':
            self._finish('lockstep timeout', f'{text}; stopping the run (on_timeout: stop)',
                         C.EXIT_LOCKSTEP_TIMEOUT)
            return
        self.get_logger().warning(f'{text}; holding its last command and going on '
                                  '(on_timeout: hold) until it sends again')
        for s in missing:
            self.sources[s].absent = True
        self._diag_dirty = True
        self._publish_diagnostics()
        self._lockstep_try()

    def _resend(self):
        self.stats['resends'] += 1
        self._last_resend = time.monotonic()
        # re-sent on plant/tick_state only: plant/state (the log) never holds a sample twice
        (self.pub_tick_state or self.pub_state).publish(self._tick_bytes)
        self._publish_clock(C.tick_time(self.k, self.dt))

    # ------------------------------------------------------- realtime
    def _realtime_timer(self):
        if self.exit_code is not None:
            return
        now = time.monotonic()
        if self._rt_w0 is None:
            # start: tick 0 waits (like lockstep) for the first commands, then the wall
            # clock runs
            if self._tick_bytes is None:
                if self._gate(now):
                    self._publish_tick_start()
                return
            waited = now - self._tick_published_wall
            if self._missing() and waited <= self.p['startup_timeout_s']:
                if now - self._last_resend >= self.p['lockstep.resend_period_s']:
                    self._resend()
                return
            self._rt_w0 = now
            self._step(self._realtime_inputs(now))
            self._timer.cancel()
            self._timer = self.create_timer(self._rt_period, self._realtime_timer)
            return
        slot = self._rt_w0 + self.k * self._rt_period
        lag = now - slot
        if lag >= self._rt_period:
            missed = int(lag // self._rt_period)
            self.stats['missed_ticks'] += missed
            self._rt_w0 += missed * self._rt_period
            self._diag_dirty = True
        self._step(self._realtime_inputs(now))

    def _realtime_inputs(self, now):
        used = {}
        stale = []
        for name, src in self.sources.items():
            vals = src.pending.get(self.k)
            if vals is None:
                if src.newest is not None:
                    vals = src.newest
                    src.held_ticks += 1
                else:
                    vals = src.applied
            used[name] = vals
            if name in self.wait_for and src.age_wall(now) > self.p[
                    'realtime.max_command_age_s']:
                stale.append(name)
        if stale:
            reason = ', '.join(
                f'{I.SOURCE_TOPICS[s]} silent for {self.sources[s].age_wall(now):.2f} s'
                for s in stale)
            if not self.safe_state_active:
                self.get_logger().error(
                    f'safe state applied (engine idle, clutch and DCV solenoids off, '
                    f'brake {self.safe[L.U_BRAKE]:g} N): {reason} (> '
                    f'{self.p["realtime.max_command_age_s"]:g} s)')
                self._diag_dirty = True
            self.safe_state_active = True
            self.safe_state_reason = reason
        elif self.safe_state_active:
            self.get_logger().warning('every command source is back; leaving the safe '
                                      'state')
            self.safe_state_active = False
            self.safe_state_reason = ''
            self._diag_dirty = True
        return used, bool(stale)

    # ------------------------------------------------------- one tick
    def _publish_clock(self, t):
        msg = Clock()
        msg.clock = C.stamp(t)
        self.pub_clock.publish(msg)

    def _state_bytes(self, t, x, y, modes):
        """The serialized PlantState of one state (stamped with its simulated time)."""
        return self.encoder.encode(tick_of_time(t, self.dt), t, x, y, modes)

    def _outputs(self, x, u, modes):
        return self.model.outputs(x, u, modes)

    def _publish_tick_start(self):
        """The state at t_k (outputs with the inputs held before) and /clock.

        Order: ``plant/tick_state`` first (the controllers start on it at once),
        then ``/clock`` (which wakes every use_sim_time node), then ``plant/state``
        (after the /clock of its time, for a recorder that stamps by /clock).
        """
        st = self.state
        t = round(float(st.t), 9)
        if self._tick_bytes is None and self.k == 0:
            self.status = 'running'
        y = self._outputs(st.x, self.u_held, st.modes)
        # serialized once, as bytes (rclpy would convert a message object per publish)
        self._tick_bytes = self._state_bytes(t, st.x, y, st.modes)
        if self.pub_tick_state is not None:
            self.pub_tick_state.publish(self._tick_bytes)
        self._publish_clock(C.tick_time(self.k, self.dt))
        if self.pub_tick_state is None or self.pub_state.get_subscription_count():
            # volatile: a reader matched later could not get it anyway (the start-up
            # gate waits for the recorder); a graph without one saves ~0.13 ms a tick
            self.pub_state.publish(self._tick_bytes)
        now = time.monotonic()
        self._tick_published_wall = now
        self._last_resend = now

    def _step(self, used_safe):
        used, safe = used_safe
        k = self.k
        t_k = C.tick_time(k, self.dt)
        wall0 = time.monotonic()
        if self._wall_start is None:
            # the run's wall time starts with tick 0's integration: the start-up handshake
            # (discovery, the first commands) is not part of the real-time factor
            self._wall_start = wall0
        if self.p['mode'] == 'lockstep' and self._tick_published_wall is not None and k > 0:
            w = (wall0 - self._tick_published_wall) * 1e3
            self.stats['wait_ms_sum'] += w
            self.stats['wait_ms_max'] = max(self.stats['wait_ms_max'], w)
            self.stats['wait_n'] += 1
            self.stats['total_wait_s'] += w / 1e3
        if safe:
            u_raw = self.safe.copy()
            self.stats['safe_state_ticks'] += 1
        else:
            u_raw = I.assemble({s: {i: v for i, v in vals.items() if i != 'gear'}
                                for s, vals in used.items()}, self.safe)
        u, mask = I.clamp_inputs(u_raw, self.safe)
        if mask:
            names = I.mask_names(mask)
            self.stats['clamped_ticks'] += 1
            self.stats['clamped_last_mask'] = mask
            self.stats['clamped_inputs'].update(names)
            bad = ', '.join(f'{n} = {u_raw[L.INPUT_NAMES.index(n)]!r}' for n in names)
            self.get_logger().warning(
                f'tick {k}: invalid input {bad} not integrated: clamped to its range '
                f'(NaN/inf: the safe value); clamped_mask 0x{mask:03x}',
                throttle_duration_sec=1.0)
            self._diag_dirty = True
        for name, vals in used.items():
            self.sources[name].applied = vals
            self.sources[name].pending = {j: v for j, v in self.sources[name].pending.items()
                                          if j > k}
        gear = int(used['driver_input'].get('gear', self.gear_request))
        self.gear_request = gear
        # applied inputs of tick k
        am = ActuatorVoltages(tick=k, gear_request=gear & 0xFF, clamped_mask=mask,
                                  brake_force_n=float(u[L.U_BRAKE]),
                                  **dict(zip(L.INPUT_NAMES[:L.U_BRAKE],
                                             (float(v) for v in u[:L.U_BRAKE]))))
        am.header.stamp = C.stamp(t_k)
        self.pub_applied.publish(am)
        # integrate
        modes_k = self.state.modes.copy()
        wall1 = time.monotonic()
        try:
            new, info = self.model.advance(self.state, u, self.dt, self.sample_dt)
        except (SolverError, InputError) as exc:
            kind = 'solver error' if isinstance(exc, SolverError) else 'input error'
            t_err = float(getattr(exc, 't', t_k) or t_k)
            msg = String()
            msg.data = f't={t_err:.6f} s, {kind}: {" ".join(str(exc).split())} [error]'
            self.pub_events.publish(msg)
            self._finish(kind, f'{kind} at tick {k} (t = {t_k:.3f} s): '
                         f'{" ".join(str(exc).split())}', C.EXIT_SOLVER_ERROR)
            return
        wall2 = time.monotonic()
        self.stats['total_integrate_s'] += wall2 - wall1
        if self.sample_dt is None or not info.samples_t:
            st, sx, sm = [new.t], [new.x], [new.modes]
        else:
            st, sx, sm = (list(info.samples_t), list(info.samples_x),
                          list(info.samples_modes))
            if abs(st[-1] - new.t) > 1e-9:
                st.append(new.t)
                sx.append(new.x)
                sm.append(new.modes)
            else:
                sx[-1], sm[-1] = new.x, new.modes
        st = [round(float(v), 9) for v in st]
        if self.pub_state.get_subscription_count():    # nobody listens: not even built
            for ts, xs, ms in zip(st[:-1], sx[:-1], sm[:-1]):
                self.pub_state.publish(self._state_bytes(ts, xs, self._outputs(xs, u, ms), ms))
        before = modes_k
        for te, switch, modes_after in info.events:
            ev = Event(float(te), switch, describe_switch(switch, before, modes_after))
            before = np.asarray(modes_after).copy()
            msg = String()
            msg.data = ev.line()
            self.pub_events.publish(msg)
        s = self.stats
        s['steps_last'], s['rhs_last'] = info.n_steps, info.n_rhs
        s['events_last'] = len(info.events)
        s['events_total'] += len(info.events)
        s['events_max'] = max(s['events_max'], len(info.events))
        self.state = new
        self.u_held = u
        self.k = k + 1
        s['wall_ms_last'] = (time.monotonic() - wall0) * 1e3
        s['total_publish_s'] += time.monotonic() - wall2 + (wall1 - wall0)
        if self.n_ticks is not None and self.k >= self.n_ticks:
            # the end state: /clock and the state at t_n (published like a tick start)
            self._publish_tick_start()
            self._finish('complete', None, C.EXIT_OK)
            return
        self._publish_tick_start()
        if self._diag_dirty:
            self._publish_diagnostics()

    # ------------------------------------------------------- the end
    def _finish(self, status, message, code):
        self.status = status
        self.error = message
        self._wall_end = time.monotonic()
        wall = self.run_wall_s()
        sim = float(self.state.t)
        if message:
            self.get_logger().error(message)
        else:
            self.get_logger().info(
                f'run complete: {self.k} ticks, {sim:.1f} s simulated in {wall:.2f} s wall '
                f'({sim / wall if wall > 0 else math.inf:.1f}x real time), '
                f'{self.stats["events_total"]} switching events; wall time waiting for '
                f'commands {self.stats["total_wait_s"]:.2f} s, integrating '
                f'{self.stats["total_integrate_s"]:.2f} s, publishing '
                f'{self.stats["total_publish_s"]:.2f} s')
        self._publish_diagnostics()
        deadline = time.monotonic() + 2.0   # let the subscribers take the last messages
        for pub in (self.pub_state, self.pub_applied, self.pub_events, self.pub_diag,
                    self.pub_clock):
            left = deadline - time.monotonic()
            if left <= 0:
                break
            try:
                pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9)))
            except Exception:  # noqa: BLE001 - best effort before exiting
                pass
        self.exit_code = code

    # ------------------------------------------------------- diagnostics
    def run_wall_s(self):
        """Wall time since tick 0 started (to the end of the run once it ended)."""
        if self._wall_start is None:
            return 0.0
        end = self._wall_end if self._wall_end is not None else time.monotonic()
        return end - self._wall_start

    def real_time_factor(self):
        wall = self.run_wall_s()
        return float(self.state.t) / wall if wall > 0 else 0.0

    def _publish_diagnostics(self):
        self._diag_dirty = False
        now = time.monotonic()
        s = self.stats
        fqn = self.get_fully_qualified_name()

        def status(name, level, message, values):
            return DiagnosticStatus(
                level=_level(level), name=f'{fqn}: {name}', message=message,
                hardware_id='icepowertrain_plant',
                values=[KeyValue(key=k, value=str(v)) for k, v in values])

        if self.status in ('solver error', 'input error'):
            solver = status('solver', 'ERROR', self.error or self.status, [])
        else:
            solver = status('solver', 'OK', 'integrating' if self.status == 'running'
                            else self.status, [])
        solver.values += [KeyValue(key=k, value=str(v)) for k, v in (
            ('sim_time_s', f'{float(self.state.t):.3f}'), ('tick', self.k),
            ('steps_last_tick', s['steps_last']), ('rhs_evals_last_tick', s['rhs_last']),
            ('events_last_tick', s['events_last']), ('events_max_per_tick', s['events_max']),
            ('events_total', s['events_total']),
            ('wall_ms_last_tick', f'{s["wall_ms_last"]:.2f}'))]
        s['events_max'] = 0
        rtf = self.real_time_factor()
        mode = self.p['mode']
        lvl = 'OK'
        msg = f'{mode}, {rtf:.1f}x real time'
        if self.status == 'lockstep timeout':
            lvl, msg = 'ERROR', self.error
        elif s['timeouts'] or s['missed_ticks']:
            lvl = 'WARN'
            msg += (f', {s["timeouts"]} lockstep timeouts' if s['timeouts'] else
                    f', {s["missed_ticks"]} missed ticks')
        wait_mean = s['wait_ms_sum'] / s['wait_n'] if s['wait_n'] else 0.0
        timing = status('time', lvl, msg, (
            ('mode', mode), ('real_time_factor', f'{rtf:.2f}'),
            ('run_wall_s', f'{self.run_wall_s():.4f}'),
            ('lockstep_timeouts', s['timeouts']), ('lockstep_resends', s['resends']),
            ('lockstep_wait_ms_mean', f'{wait_mean:.2f}'),
            ('lockstep_wait_ms_max', f'{s["wait_ms_max"]:.2f}'),
            ('missed_ticks', s['missed_ticks']),
            ('status', self.status)))
        s['wait_ms_sum'], s['wait_ms_max'], s['wait_n'] = 0.0, 0.0, 0
        vals = []
        problems = []
        for name, src in self.sources.items():
            topic = I.SOURCE_TOPICS[name]
            if src.newest_tick is None:
                state = 'never received'
            elif src.absent:
                state = 'absent (held)'
            elif self.k - 1 - src.newest_tick > 0:
                state = 'held'
            else:
                state = 'ok'
            if name in self.wait_for and state != 'ok' and self.k > 0:
                problems.append(f'{topic}: {state}')
            age_ticks = '' if src.newest_tick is None else max(0, self.k - src.newest_tick)
            age_wall = src.age_wall(now)
            vals += [(f'{topic}.state', state), (f'{topic}.last_tick', src.newest_tick),
                     (f'{topic}.age_ticks', age_ticks),
                     (f'{topic}.age_wall_s', 'inf' if math.isinf(age_wall)
                      else f'{age_wall:.3f}'),
                     (f'{topic}.received', src.received),
                     (f'{topic}.held_ticks', src.held_ticks)]
        vals += [('clamped_ticks', s['clamped_ticks']),
                 ('clamped_last_mask', f'0x{s["clamped_last_mask"]:03x}'),
                 ('clamped_inputs', ' '.join(sorted(s['clamped_inputs']))),
                 ('safe_state', self.safe_state_active),
                 ('safe_state_ticks', s['safe_state_ticks'])]
        lvl, msg = 'OK', 'all commands on time'
        if self.safe_state_active:
            lvl, msg = 'ERROR', f'SAFE STATE applied: {self.safe_state_reason}'
        elif problems:
            lvl, msg = 'WARN', '; '.join(problems)
        elif s['clamped_inputs']:
            lvl, msg = 'WARN', ('clamped invalid inputs: '
                                + ', '.join(sorted(s['clamped_inputs'])))
        inputs = status('inputs', lvl, msg, vals)
        st = self.state
        y = self._outputs(st.x, self.u_held, st.modes)
        cs = clutch_states(st.x, y, st.modes)
        try:
            gear = GearMode(self.gear_request).name
        except ValueError:
            gear = str(self.gear_request)
        eff, phase = 'unknown', 'unknown'
        if self.gear_status is not None:
            try:
                eff = GearMode(self.gear_status[1]).name
            except ValueError:
                eff = str(self.gear_status[1])
            phase = self.gear_status[2]
        power = status('powertrain', 'OK', f'gear {eff} (request {gear}), TCC {cs[0].name}, '
                       f'FC {cs[1].name}, RC {cs[2].name}', (
                           ('gear_request', gear), ('effective_gear', eff),
                           ('sequencer_phase', phase),
                           ('tcc_state', ClutchState(cs[0]).name),
                           ('forward_clutch_state', ClutchState(cs[1]).name),
                           ('reverse_clutch_state', ClutchState(cs[2]).name),
                           *((name, bool(m)) for name, m in zip(L.MODE_NAMES, st.modes)),
                           ('vehicle_speed_m_s', f'{st.x[L.V_X]:.3f}'),
                           ('engine_speed_rpm', f'{st.x[L.W_E] * 30 / math.pi:.0f}'),
                           ('cvt_geometric_ratio', f'{st.x[L.R_G]:.4f}')))
        arr = DiagnosticArray()
        arr.header.stamp = self.get_clock().now().to_msg()
        arr.status = [solver, timing, inputs, power]
        self.pub_diag.publish(arr)


def main(args=None):
    """Console script ``plant``."""
    return C.run_node(PlantNode, args, 'plant')


if __name__ == '__main__':
    import sys
    sys.exit(main())
