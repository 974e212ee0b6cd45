# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Run logs: a run as a rosbag2 bag (MCAP storage), written tick by tick, and read back.

Topics (namespace ``/vehicle``; ``/clock`` is global), all stamped with
simulated time (header stamp = bag log time):

============================== ======================================== ===============
topic                          type                                     rate
============================== ======================================== ===============
/vehicle/plant/state           icepowertrain_msgs/msg/PlantState        every sample
/vehicle/plant/applied_inputs  icepowertrain_msgs/msg/ActuatorVoltages  per tick
/vehicle/driver/input          icepowertrain_msgs/msg/DriverInput       per tick
/vehicle/driver/throttle       icepowertrain_msgs/msg/ThrottleCommand   per tick
/vehicle/tcc/command           icepowertrain_msgs/msg/TccCommand        per tick
/vehicle/clutch/command        icepowertrain_msgs/msg/ClutchCommand     per tick
/vehicle/cvt/dcv_command       icepowertrain_msgs/msg/DcvCommand        per tick
/clock                         rosgraph_msgs/msg/Clock                  per tick
/vehicle/plant/events          std_msgs/msg/String                      per event
============================== ======================================== ===============

Order within tick k: the state at t_k (the last sample of tick k-1), /clock
(t_k), the driver input and the commands of tick k, the applied inputs; then
the samples and switching events of (t_k, t_{k+1}] in time order. An event is
one line ``t=20.123456 s, tcc locked [tcc]`` (the switch name in brackets);
a run ended by the solver adds ``t=..., solver error: ... [error]``.

Every channel carries its full message definition (``ros2msg`` schema from the
project's typestore), so ``mcap`` tools, Foxglove and ``mcap_ros2`` decode the
bag without this package. :class:`BagRecorder` writes incrementally and closes
an MCAP chunk every few ticks (flushed to disk), so a run that is interrupted
or killed still leaves a bag that :func:`read_run` reads up to the last chunk.
"""
import math
from pathlib import Path

import numpy as np

from icepowertrain_ros.model import layout as L
from icepowertrain_ros.runner.observation import plant_state_fields, tick_of_time
from icepowertrain_ros.runner.record import error_of_event, parse_event_line, RunRecord

__all__ = ['TOPICS', 'BagRecorder', 'write_run', 'read_run', 'find_bag']

_PKG = 'icepowertrain_msgs/msg/'
TOPICS = {
    'state': ('plant/state', _PKG + 'PlantState'),
    'applied_inputs': ('plant/applied_inputs', _PKG + 'ActuatorVoltages'),
    'driver_input': ('driver/input', _PKG + 'DriverInput'),
    'throttle': ('driver/throttle', _PKG + 'ThrottleCommand'),
    'tcc': ('tcc/command', _PKG + 'TccCommand'),
    'clutch': ('clutch/command', _PKG + 'ClutchCommand'),
    'dcv': ('cvt/dcv_command', _PKG + 'DcvCommand'),
    'clock': ('/clock', 'rosgraph_msgs/msg/Clock'),
    'events': ('plant/events', 'std_msgs/msg/String'),
}
"""``{role: (topic relative to the namespace, or absolute, message type)}``."""

_MCAP_MAGIC = b'\x89MCAP0\r\n'
_INPUT_FIELDS = L.INPUT_NAMES[:L.U_BRAKE]   # ActuatorVoltages names = layout's voltages


def topic_name(role, namespace='/vehicle'):
    """Full topic name of ``role`` (a key of :data:`TOPICS`)."""
    rel = TOPICS[role][0]
    return rel if rel.startswith('/') else f'{namespace.rstrip("/")}/{rel}'


def _ns(t):
    """Seconds -> integer nanoseconds (bag log time)."""
    return int(round(t * 1e9))


def _qos():
    from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness,
                                    QosReliability, QosTime)
    zero = QosTime(0, 0)
    return [Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.VOLATILE,
                zero, zero, QosLiveliness.AUTOMATIC, zero, False)]


class BagRecorder:
    """Write a run as a rosbag2 bag (MCAP) while it runs; use as ``on_tick``.

    ::

        rec = BagRecorder('runs/x/bag', scenario='traffic', sample_dt=0.01)
        rec.open()
        try:
            record = run_offline('traffic', on_tick=rec, on_error='return')
        finally:
            rec.close(status=record.status)   # in finally: Ctrl-C leaves a readable bag

    ``chunk_ticks``: close (and flush) an MCAP chunk every that many ticks, so
    at most that much is lost if the process is killed without closing.
    """

    def __init__(self, path, scenario='', control_dt=0.1, sample_dt=None, duration_s=None,
                 namespace='/vehicle', chunk_ticks=10, typestore=None):
        self.path = Path(path)
        self.scenario = scenario
        self.control_dt = float(control_dt)
        self.sample_dt = sample_dt
        self.duration_s = duration_s
        self.namespace = namespace
        self.chunk_ticks = max(1, int(chunk_ticks))
        self._store = typestore
        self._writer = None
        self._conns = {}
        self._classes = {}
        self._ticks = 0
        self._last_t = None
        self.messages = 0

    # ------------------------------------------------------------------ life
    def open(self):
        """Create the bag folder (must not exist) and register every topic."""
        from rosbags.rosbag2 import StoragePlugin, Writer
        from icepowertrain_ros.io.msgdefs import load_typestore

        if self.path.exists():
            raise FileExistsError(f'{self.path} exists already; not overwriting it')
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self._store is None:
            self._store = load_typestore()
        self._writer = Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        qos = _qos()
        for role, (_rel, msgtype) in TOPICS.items():
            self._conns[role] = self._writer.add_connection(
                topic_name(role, self.namespace), msgtype, typestore=self._store,
                offered_qos_profiles=qos)
            self._classes[role] = self._store.types[msgtype]
        self._header = self._store.types['std_msgs/msg/Header']
        self._time = self._store.types['builtin_interfaces/msg/Time']
        return self

    @property
    def is_open(self):
        return self._writer is not None

    def close(self, status='complete', error=None, wall_time_s=None, error_time=None):
        """Write the index and metadata.yaml; safe to call twice. Returns the bag path.

        ``status`` ('complete', 'solver error', 'interrupted', ...) and
        ``error`` (a message) go into metadata.yaml's ``custom_data``; an error
        is also logged on the events topic as ``t=..., <status>: <error> [error]``
        at ``error_time`` (default: the error's ``t``, else the last sample).
        """
        if self._writer is None:
            return self.path
        if error:
            error = ' '.join(str(error).split())
            t = error_time if error_time is not None else getattr(error, 't', None)
            if t is None:
                t = self._last_t if self._last_t is not None else 0.0
            self._write('events', float(t), data=f't={float(t):.6f} s, {status}: {error} '
                                                 '[error]')
        w = self._writer
        w.set_custom_data('generator', 'icepowertrain_ros')
        w.set_custom_data('scenario', str(self.scenario))
        w.set_custom_data('control_dt_s', repr(self.control_dt))
        w.set_custom_data('sample_dt_s', repr(self.sample_dt) if self.sample_dt else 'none')
        if self.duration_s is not None:
            w.set_custom_data('duration_s', repr(float(self.duration_s)))
        w.set_custom_data('ticks', str(self._ticks))
        w.set_custom_data('status', str(status))
        if error:
            w.set_custom_data('error', str(error))
        if wall_time_s is not None:
            w.set_custom_data('wall_time_s', f'{wall_time_s:.3f}')
        self._writer = None
        w.close()
        return self.path

    def __enter__(self):
        return self.open()

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.close()
        elif issubclass(exc_type, KeyboardInterrupt):
            self.close(status='interrupted')
        else:
            self.close(status='error', error=f'{exc_type.__name__}: {exc}')
        return False

    # --------------------------------------------------------------- writing
    def _stamp(self, t):
        ns = _ns(t)
        return self._header(stamp=self._time(sec=ns // 1_000_000_000,
                                             nanosec=ns % 1_000_000_000), frame_id='')

    def _write(self, role, t, **fields):
        cls = self._classes[role]
        if role == 'clock':
            ns = _ns(t)
            msg = cls(clock=self._time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000))
        elif role == 'events':
            msg = cls(**fields)
        else:
            msg = cls(header=self._stamp(t), **fields)
        data = self._store.serialize_cdr(msg, cls.__msgtype__)
        self._writer.write(self._conns[role], _ns(t), data)
        self.messages += 1

    def write_state(self, t, x, y, modes, tick=None):
        """Write one PlantState sample at sim time ``t``."""
        k = tick_of_time(t, self.control_dt) if tick is None else tick
        self._write('state', t, **plant_state_fields(k, t, x, y, modes))

    def write_commands(self, k, t, u, gear_request):
        """Write the per-tick topics of tick ``k`` from its 12 inputs ``u`` and gear request.

        In the closed loop the commands are the applied inputs (the plant
        clamps nothing offline), so every per-tick topic follows from ``u``.
        """
        u = [float(v) for v in u]
        gear = int(gear_request)
        self._write('clock', t)
        self._write('driver_input', t, tick=k, brake_force_n=u[L.U_BRAKE], gear_request=gear)
        self._write('throttle', t, tick=k, voltage_v=u[L.U_THROTTLE])
        self._write('clutch', t, tick=k, forward_inflow_voltage_v=u[L.U_FC_IN],
                    forward_outflow_voltage_v=u[L.U_FC_OUT],
                    reverse_inflow_voltage_v=u[L.U_RC_IN],
                    reverse_outflow_voltage_v=u[L.U_RC_OUT])
        self._write('tcc', t, tick=k, inflow_voltage_v=u[L.U_TCC_IN],
                    outflow_voltage_v=u[L.U_TCC_OUT])
        self._write('dcv', t, tick=k, primary_left_voltage_v=u[L.U_DCVP_L],
                    primary_right_voltage_v=u[L.U_DCVP_R],
                    secondary_left_voltage_v=u[L.U_DCVS_L],
                    secondary_right_voltage_v=u[L.U_DCVS_R])
        self._write('applied_inputs', t, tick=k, brake_force_n=u[L.U_BRAKE],
                    gear_request=gear, clamped_mask=0,
                    **dict(zip(_INPUT_FIELDS, u[:L.U_BRAKE])))

    def write_event(self, event):
        """Write one switching :class:`Event` on the events topic."""
        self._write('events', event.t, data=event.line())

    def write_tick(self, rec):
        """Write everything of one :class:`~icepowertrain_ros.runner.offline.TickRecord`."""
        if self._writer is None:
            raise RuntimeError('BagRecorder is not open')
        eps = 1e-9
        items = [(float(t), 0, i) for i, t in enumerate(rec.samples_t)]
        items += [(ev.t, 1, j) for j, ev in enumerate(rec.events)]
        items.sort()
        head = [it for it in items if it[1] == 0 and it[0] <= rec.t + eps]
        for t, _kind, i in head:   # tick 0: the initial state precedes the commands
            self.write_state(t, rec.samples_x[i], rec.samples_y[i], rec.samples_modes[i])
        self.write_commands(rec.k, rec.t, rec.u, rec.cmd.gear_request)
        for t, kind, i in items:
            if kind == 0 and t <= rec.t + eps:
                continue
            if kind == 0:
                self.write_state(t, rec.samples_x[i], rec.samples_y[i], rec.samples_modes[i])
            else:
                self.write_event(rec.events[i])
        self.count_tick(float(rec.samples_t[-1]) if len(rec.samples_t) else rec.t)

    def count_tick(self, t_end=None):
        """Note that a tick is complete (flushes a chunk every ``chunk_ticks``)."""
        self._ticks += 1
        if t_end is not None:
            self._last_t = t_end
        if self._ticks % self.chunk_ticks == 0:
            self.flush()

    __call__ = write_tick

    def flush(self):
        """Close the pending MCAP chunk and flush the file (a no-op on other writers)."""
        storage = getattr(self._writer, 'storage', None)
        chunk = getattr(storage, 'chunk', None)
        if chunk is not None and hasattr(storage, 'close_chunk') and chunk.bio.tell():
            storage.close_chunk()
            bio = getattr(storage, 'bio', None)
            if bio is not None:
                bio.flush()


def write_run(record, path, namespace='/vehicle', chunk_ticks=10):
    """Write a finished :class:`RunRecord` as a bag at ``path`` (a new folder); return it.

    The same topics and order as :class:`BagRecorder` during a run; the
    per-tick commands are rebuilt from the record's applied inputs.
    """
    rec = BagRecorder(path, record.scenario, record.control_dt, record.sample_dt,
                      record.duration_s, namespace, chunk_ticks)
    rec.open()
    try:
        si, ei = 0, 0
        events = sorted(record.events, key=lambda e: e.t)
        for i in range(record.n_ticks):
            t_k = float(record.tick_t[i])
            t_end = t_k + record.control_dt
            while si < record.n_samples and record.t[si] <= t_k + 1e-9:
                rec.write_state(record.t[si], record.x[si], record.y[si], record.modes[si])
                si += 1
            rec.write_commands(int(record.tick[i]), t_k, record.u[i],
                               max(0, int(record.gear_request[i])))
            while True:
                ts = record.t[si] if si < record.n_samples else math.inf
                te = events[ei].t if ei < len(events) else math.inf
                if min(ts, te) > t_end + 1e-9:
                    break
                if te < ts:
                    rec.write_event(events[ei])
                    ei += 1
                else:
                    rec.write_state(ts, record.x[si], record.y[si], record.modes[si])
                    si += 1
            rec.count_tick()
    finally:
        rec.close(status=record.status, error=record.error, wall_time_s=record.wall_time_s,
                  error_time=record.error_time)
    return rec.path


# ------------------------------------------------------------------- reading
def find_bag(path):
    """Return ``(bag folder or None, .mcap file)`` for a run folder, bag folder or .mcap file.

    Raises ValueError (one line) if there is no MCAP bag there.
    """
    p = Path(path)
    if not p.exists():
        raise ValueError(f'{p}: no such file or folder')
    if p.is_file():
        return (p.parent if (p.parent / 'metadata.yaml').is_file() else None), p
    if (p / 'bag').is_dir() and not (p / 'metadata.yaml').exists():
        p = p / 'bag'
    meta = read_metadata(p)
    if meta is not None:
        storage = meta.get('storage_identifier', 'mcap')
        if storage != 'mcap':
            raise ValueError(f'{p}: a {storage} bag; only MCAP storage is read')
        for rel in meta.get('relative_file_paths') or []:
            if (p / rel).is_file():
                return p, p / rel
    files = sorted(p.glob('*.mcap'))
    if not files:
        if any(p.glob('*.db3')):
            raise ValueError(f'{p}: a sqlite3 bag; only MCAP storage is read')
        raise ValueError(f'{p}: no rosbag2 bag here (no .mcap file)')
    return p, files[0]


def read_metadata(folder):
    """The ``rosbag2_bagfile_information`` of a bag folder, None without metadata.yaml."""
    f = Path(folder) / 'metadata.yaml'
    if not f.is_file():
        return None
    import yaml
    try:
        data = yaml.safe_load(f.read_text(encoding='utf-8'))
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise ValueError(f'{f}: not a rosbag2 metadata file ({type(exc).__name__})') from None
    info = data.get('rosbag2_bagfile_information') if isinstance(data, dict) else None
    if not isinstance(info, dict):
        raise ValueError(f'{f}: not a rosbag2 metadata file (no rosbag2_bagfile_information)')
    return info


def _pick(channels, role, msgtype):
    """Choose the channel id of ``role``: by type, preferring the default topic name."""
    cands = [c for c in channels.values() if c[1] == msgtype]
    if not cands:
        return None
    default = topic_name(role)
    suffix = '/' + TOPICS[role][0].lstrip('/')
    for test in (lambda c: c[0] == default, lambda c: c[0].endswith(suffix)):
        for c in cands:
            if test(c):
                return c[2]
    return cands[0][2]


def read_run(path):
    """Read a run bag (run folder, bag folder or .mcap file) into a :class:`RunRecord`.

    Reads the MCAP file sequentially, so a bag cut short (killed writer,
    partial copy) gives every message before the cut and ``truncated=True``.
    Messages are decoded with the schemas embedded in the file. Fields that no
    topic carries (effective gear, sequencer phase, desired ratio) are -1 /
    '' / NaN. Raises ValueError with one line for a missing, empty or foreign
    bag.
    """
    from mcap.records import Channel, Footer, Message, Schema
    from mcap.stream_reader import StreamReader
    from rosbags.typesys import get_types_from_msg, get_typestore, Stores

    folder, mcap_file = find_bag(path)
    meta = read_metadata(folder) if folder is not None else None
    with open(mcap_file, 'rb') as f:
        if f.read(len(_MCAP_MAGIC)) != _MCAP_MAGIC:
            raise ValueError(f'{mcap_file}: not an MCAP file')
        f.seek(0)
        schemas, channels, msgs = {}, {}, []
        footer = False
        try:
            for record in StreamReader(f, record_size_limit=1 << 30).records:
                if isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Channel):
                    sch = schemas.get(record.schema_id)
                    channels[record.id] = (record.topic, sch.name if sch else '', record.id)
                elif isinstance(record, Message):
                    msgs.append((record.channel_id, record.log_time, record.data))
                elif isinstance(record, Footer):
                    footer = True
        except Exception:  # noqa: BLE001 - any damage past this point means "cut short"
            footer = False
        truncated = not footer

    ids = {role: _pick(channels, role, msgtype) for role, (_r, msgtype) in TOPICS.items()}
    if ids['state'] is None:
        what = ', '.join(sorted({c[0] for c in channels.values()})) or 'no readable channel'
        raise ValueError(f'{mcap_file}: not an icepowertrain run bag (no PlantState topic; '
                         f'found: {what})' + (' [file cut short]' if truncated else ''))

    store = get_typestore(Stores.EMPTY)
    wanted = {c[1] for c in channels.values() if c[2] in ids.values()}
    for sch in schemas.values():
        if sch.name in wanted:
            if sch.encoding != 'ros2msg':
                raise ValueError(f'{mcap_file}: schema {sch.name} is {sch.encoding!r}, '
                                 'expected ros2msg')
            store.register(get_types_from_msg(sch.data.decode('utf-8'), sch.name))

    by_id = {v: k for k, v in ids.items() if v is not None}
    decoded = {role: [] for role in TOPICS}
    for cid, log_time, data in msgs:
        role = by_id.get(cid)
        if role is None:
            continue
        try:
            decoded[role].append((log_time, store.deserialize_cdr(data, channels[cid][1])))
        except Exception:  # noqa: BLE001 - a damaged last message ends the read
            truncated = True
            break

    info = (meta or {}).get('custom_data') or {}
    if meta is None:
        truncated = True   # the writer never finished (metadata.yaml is written at close)
    return _to_record(decoded, info, truncated, str(mcap_file))


def _float(text, default):
    try:
        return float(text)
    except (TypeError, ValueError):
        return default


def _to_record(decoded, info, truncated, source):
    states = sorted(decoded['state'], key=lambda m: m[1].sim_time_s)
    ticks = sorted(decoded['applied_inputs'], key=lambda m: m[1].tick)
    control_dt = _float(info.get('control_dt_s'), None)
    if control_dt is None:
        ts = [m[0] for m in ticks]
        control_dt = (round((ts[1] - ts[0]) * 1e-9, 9) if len(ts) > 1 else 0.1)
    sample_dt = _float(info.get('sample_dt_s'), None)
    if sample_dt is None and info.get('sample_dt_s') != 'none' and len(states) > 1:
        sample_dt = round(states[1][1].sim_time_s - states[0][1].sim_time_s, 9)

    rec = RunRecord.empty(info.get('scenario', ''), control_dt, sample_dt, len(states),
                          len(ticks))
    for i, (_lt, m) in enumerate(states):
        rec.t[i] = m.sim_time_s
        rec.x[i] = [getattr(m, n, np.nan) for n in L.STATE_NAMES]
        rec.y[i] = [getattr(m, n, np.nan) for n in L.OUTPUT_NAMES]
        rec.modes[i] = [bool(getattr(m, n, False)) for n in L.MODE_NAMES]
    drv = {m.tick: m for _lt, m in decoded['driver_input']}
    for i, (lt, m) in enumerate(ticks):
        rec.tick[i] = m.tick
        rec.tick_t[i] = lt / 1e9
        rec.u[i, :L.U_BRAKE] = [getattr(m, n) for n in _INPUT_FIELDS]
        rec.u[i, L.U_BRAKE] = m.brake_force_n
        d = drv.get(m.tick)
        rec.gear_request[i] = d.gear_request if d is not None else m.gear_request
    if len(states) and len(ticks):   # the state each tick's controllers saw
        j = np.searchsorted(rec.t, rec.tick_t - 1e-9)
        for i, ji in enumerate(j):
            if ji < len(rec.t) and abs(rec.t[ji] - rec.tick_t[i]) < 1e-6:
                rec.tick_x[i], rec.tick_y[i] = rec.x[ji], rec.y[ji]
                rec.tick_modes[i] = rec.modes[ji]
    status = info.get('status', 'truncated' if truncated else 'unknown')
    for _lt, m in sorted(decoded['events'], key=lambda e: e[0]):
        ev = parse_event_line(m.data)
        err = error_of_event(ev)
        if err is not None:
            rec.error, rec.error_time = err[1], ev.t
            if status in ('unknown', 'truncated'):
                status = err[0]
            continue
        rec.events.append(ev)
    rec.error = info.get('error', rec.error)
    rec.status = status
    rec.truncated = bool(truncated)
    rec.duration_s = _float(info.get('duration_s'), None)
    rec.wall_time_s = _float(info.get('wall_time_s'), None)
    rec.source = source
    return rec
