# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""One message from another process (the venv's Python) to this one, exactly.

Run as a script, this file is the publisher: it publishes a sample message
while a subscriber is matched and exits 0 once that subscriber has gone (or
after --seconds). The ROS domain comes from conftest.py (one per test run).
"""
import argparse
import os
from pathlib import Path
import subprocess
import sys
import time

import pytest

from icepowertrain_ros.io import msgdefs
from icepowertrain_ros.io.msgvalues import rclpy_class, sample_message, to_plain

SEED = 7
RECEIVE_TIMEOUT_S = 30.0


def _richest_message():
    """The message type with the most fields (covers the most field types)."""
    names = [p.stem for p in msgdefs.msg_files()]
    if not names:
        return None

    def size(name):
        cls = rclpy_class(msgdefs.type_name(name))
        return len(cls.get_fields_and_field_types())
    return max(sorted(names), key=size)


def publish(type_name, topic, seed, seconds):
    """Publish while a subscriber is matched; return 0 after it left, 1 if none came."""
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    cls = rclpy_class(type_name)
    msg = sample_message(cls, seed)
    rclpy.init()
    node = rclpy.create_node('foundation_interprocess_pub')
    try:
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        pub = node.create_publisher(cls, topic, qos)
        published = 0
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if pub.get_subscription_count() > 0:
                pub.publish(msg)
                published += 1
            elif published:
                return 0
            rclpy.spin_once(node, timeout_sec=0.05)
        return 0 if published else 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


@pytest.mark.timeout(120)
def test_message_from_another_process():
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    name = _richest_message()
    assert name, 'no .msg files'
    type_name = msgdefs.type_name(name)
    cls = rclpy_class(type_name)
    topic = f'/foundation_interprocess_{os.getpid()}'
    cmd = [sys.executable, str(Path(__file__).resolve()), '--type', type_name,
           '--topic', topic, '--seed', str(SEED), '--seconds', '60']
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('foundation_interprocess_sub', context=ctx)
    executor = SingleThreadedExecutor(context=ctx)
    received = []
    try:
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        sub = node.create_subscription(cls, topic, received.append, qos)
        executor.add_node(node)
        deadline = time.monotonic() + RECEIVE_TIMEOUT_S
        while not received and time.monotonic() < deadline and proc.poll() is None:
            executor.spin_once(timeout_sec=0.1)
        node.destroy_subscription(sub)  # tells the publisher to stop
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
        try:
            out, _ = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
    assert received, (f'no {type_name} from the publisher process within '
                      f'{RECEIVE_TIMEOUT_S} s (exit {proc.returncode}):\n{out}')
    assert proc.returncode == 0, f'publisher exited {proc.returncode}:\n{out}'
    expected = to_plain(sample_message(cls, SEED))
    assert to_plain(received[0]) == expected


def main(argv=None):
    parser = argparse.ArgumentParser(description='publisher half of this test')
    parser.add_argument('--type', required=True)
    parser.add_argument('--topic', required=True)
    parser.add_argument('--seed', type=int, default=SEED)
    parser.add_argument('--seconds', type=float, default=60.0)
    args = parser.parse_args(argv)
    return publish(args.type, args.topic, args.seed, args.seconds)


if __name__ == '__main__':
    sys.exit(main())
