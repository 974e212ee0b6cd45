# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Generic access to message values, for rclpy and rosbags message classes.

* :func:`to_plain` turns a message of either kind into nested dicts and lists
  of plain Python values, so messages can be compared by decoded content (the
  bytes rclpy serializes carry arbitrary padding; see the project notes) and
  converted from one library's classes to the other's.
* :func:`sample_message` fills every field of an rclpy-generated message with
  a distinct non-default value, driven by the message's own ``SLOT_TYPES``,
  so a test covers any message added later without being edited.
* :func:`rclpy_class` imports the rclpy class of a ``pkg/msg/Name`` type.

Nothing here imports rclpy at module level; the rclpy-specific functions work
on classes handed to them (``rosidl_parser`` is imported when they are called).
"""
import array
import importlib
import re

_FIELD_NAME_RE = re.compile(r'^[a-z][a-z0-9_]*$')


def rclpy_class(type_name):
    """Return the rclpy class of ``'pkg/msg/Name'`` (or ``'pkg/Name'``)."""
    parts = type_name.split('/')
    if len(parts) == 2:
        parts = [parts[0], 'msg', parts[1]]
    if len(parts) != 3:
        raise ValueError(f'not a message type name: {type_name!r}')
    module = importlib.import_module('.'.join(parts[:2]))
    return getattr(module, parts[2])


def field_names(msg):
    """Return the field names of an rclpy or rosbags message, in wire order.

    rclpy messages list them in ``get_fields_and_field_types()``. rosbags
    messages are dataclasses whose fields also include the constants and
    ``__msgtype__``; ROS field names are lower case (constants upper case),
    which tells them apart.
    """
    if hasattr(msg, 'get_fields_and_field_types'):
        return list(msg.get_fields_and_field_types())
    fields = getattr(msg, '__dataclass_fields__', None)
    if fields is None:
        raise TypeError(f'not a message: {type(msg).__name__}')
    return [name for name in fields if _FIELD_NAME_RE.match(name)]


def is_message(value):
    """Return True for an rclpy or rosbags message instance."""
    return hasattr(value, 'get_fields_and_field_types') or (
        hasattr(value, '__dataclass_fields__') and hasattr(value, '__msgtype__'))


def to_plain(value):
    """Return ``value`` as nested dicts and lists of bool, int, float and str.

    Messages become ``{field: value}`` dicts in field order; numpy arrays,
    ``array.array``, lists and tuples become lists; a ``bytes`` of length 1
    (an rclpy ``byte`` field) becomes an int, longer ``bytes`` a list of ints;
    numpy scalars become Python scalars.
    """
    if is_message(value):
        return {name: to_plain(getattr(value, name)) for name in field_names(value)}
    if isinstance(value, (bytes, bytearray)):
        return value[0] if len(value) == 1 else list(value)
    if isinstance(value, (list, tuple, array.array)):
        return [to_plain(v) for v in value]
    tolist = getattr(value, 'tolist', None)
    if tolist is not None:  # numpy array or numpy scalar
        return to_plain(tolist())
    return value


# ----------------------------------------------------------------- sampling --

_INT_SAMPLES = {
    # type: (base value, span); value = base + k % span, far from the default 0
    # and, for the wide types, beyond the range of the next narrower type.
    'int8': (-100, 50), 'uint8': (150, 100), 'char': (65, 26),
    'int16': (-30000, 1000), 'uint16': (40000, 1000),
    'int32': (-2_000_000_000, 1000), 'uint32': (3_000_000_000, 1000),
    'int64': (-(2 ** 62), 1000), 'uint64': (2 ** 63 + 1, 1000),
}


def _sample_basic(typename, k):
    if typename == 'boolean':
        return True
    if typename == 'octet':
        return bytes([1 + k % 254])
    if typename in ('float', 'double'):
        return -1.5 + 0.25 * (k % 4000)  # exact in float32 as well
    if typename in _INT_SAMPLES:
        base, span = _INT_SAMPLES[typename]
        return base + k % span
    raise TypeError(f'unsupported basic type {typename!r}')


def _sample_string(bound, k, wide=False):
    if bound:  # ASCII, so that the bound (in characters) is also one in bytes
        return f'v{k}'[-bound:]
    return f'v{k}-\u00e4\u00df' if not wide else f'w{k}-\u00e4\u20ac'


def _sample(slot, k):
    from rosidl_parser import definition as d

    if isinstance(slot, d.BasicType):
        return _sample_basic(slot.typename, k)
    if isinstance(slot, d.AbstractWString):
        return _sample_string(getattr(slot, 'maximum_size', 0), k, wide=True)
    if isinstance(slot, d.AbstractString):
        return _sample_string(getattr(slot, 'maximum_size', 0), k)
    if isinstance(slot, d.NamespacedType):
        cls = rclpy_class('/'.join([*slot.namespaces, slot.name]))
        return sample_message(cls, k)
    if isinstance(slot, d.Array):
        return [_sample(slot.value_type, k + 7 * j) for j in range(slot.size)]
    if isinstance(slot, d.AbstractSequence):
        n = 3
        if isinstance(slot, d.BoundedSequence):
            n = min(n, slot.maximum_size)
        return [_sample(slot.value_type, k + 7 * j) for j in range(n)]
    raise TypeError(f'unsupported field type {slot!r}')


def sample_message(cls, seed=1):
    """Return an instance of rclpy message class ``cls`` with every field set.

    Each field gets a value that differs from its default and from the other
    fields' values (derived from ``seed`` and the field's position), including
    nested messages, fixed arrays and sequences (3 elements, or the bound).
    The same ``seed`` gives the same message in any process.
    """
    msg = cls()
    names = list(cls.get_fields_and_field_types())
    for i, (name, slot) in enumerate(zip(names, cls.SLOT_TYPES)):
        setattr(msg, name, _sample(slot, 31 * seed + 101 * (i + 1)))
    return msg
