# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The rosbags typestore built from the .msg text agrees with rclpy's classes.

For every message of msg_defs/msg: same field names, order and types; CDR
bytes from rclpy decode in rosbags to the same values, and rosbags' bytes
decode in rclpy to the same values. Bytes themselves are not compared: rclpy's
padding bytes are arbitrary (see the project notes).
"""
import pytest

from icepowertrain_ros.io import msgdefs
from icepowertrain_ros.io.msgvalues import rclpy_class, sample_message, to_plain

MSG_NAMES = [p.stem for p in msgdefs.msg_files()]

# rosbags base type names -> rosidl's names in get_fields_and_field_types()
_ROSIDL_BASE = {'bool': 'boolean', 'byte': 'octet', 'char': 'uint8',
                'float32': 'float', 'float64': 'double'}


@pytest.fixture(scope='module')
def store():
    return msgdefs.load_typestore()


def rosidl_type(desc):
    """Spell a rosbags field description the way rosidl_generator_py does."""
    from rosbags.interfaces import Nodetype

    kind, detail = desc
    if kind == Nodetype.BASE:
        name, bound = detail
        name = _ROSIDL_BASE.get(name, name)
        return f'{name}<{bound}>' if bound else name
    if kind == Nodetype.NAME:
        pkg, _, typ = detail.split('/')
        return f'{pkg}/{typ}'
    sub, size = detail
    if kind == Nodetype.ARRAY:
        return f'{rosidl_type(sub)}[{size}]'
    if kind == Nodetype.SEQUENCE:
        return f'sequence<{rosidl_type(sub)}, {size}>' if size else f'sequence<{rosidl_type(sub)}>'
    raise AssertionError(f'unknown rosbags field kind {kind}')


def unsigned_octets(plain, cls):
    """rosbags decodes ROS 2 `byte` (octet) as int8, rclpy as 0..255: fold to 0..255."""
    from rosidl_parser import definition as d

    def fold(value, slot):
        if isinstance(slot, (d.Array, d.AbstractSequence)):
            return [fold(v, slot.value_type) for v in value]
        if isinstance(slot, d.BasicType) and slot.typename == 'octet':
            return value % 256
        if isinstance(slot, d.NamespacedType):
            return unsigned_octets(value, rclpy_class('/'.join([*slot.namespaces, slot.name])))
        return value

    return {name: fold(plain[name], slot)
            for name, slot in zip(cls.get_fields_and_field_types(), cls.SLOT_TYPES)}


def test_typestore_has_every_message(store):
    ours = {n for n in store.types if n.startswith(msgdefs.PACKAGE + '/')}
    assert ours == {msgdefs.type_name(n) for n in MSG_NAMES}
    assert ours, 'no icepowertrain_msgs types registered'


@pytest.mark.timeout(60)
@pytest.mark.parametrize('name', MSG_NAMES)
def test_typestore_agrees_with_rclpy(name, store):
    from rclpy.serialization import deserialize_message, serialize_message

    type_name = msgdefs.type_name(name)
    cls = rclpy_class(type_name)
    _consts, fields = store.fielddefs[type_name]
    assert [(n, rosidl_type(desc)) for n, desc in fields] == \
        list(cls.get_fields_and_field_types().items())

    sent = sample_message(cls, seed=100 + MSG_NAMES.index(name))
    expected = to_plain(sent)

    decoded = store.deserialize_cdr(serialize_message(sent), type_name)
    assert decoded.__msgtype__ == type_name
    assert unsigned_octets(to_plain(decoded), cls) == expected

    raw = store.serialize_cdr(decoded, type_name)
    back = deserialize_message(bytes(raw), cls)
    assert to_plain(back) == expected
    assert back == sent
    assert to_plain(store.deserialize_cdr(raw, type_name)) == to_plain(decoded)

    # the schema text an MCAP file carries for this type (rosbags / mcap_ros2)
    msgdef, _ = store.generate_msgdef(type_name, ros_version=2)
    for fname, _desc in fields:
        assert fname in msgdef
