# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Shared pytest set-up: keep every test run's ROS 2 traffic to itself.

Each pytest run gets its own ROS_DOMAIN_ID (1..100, from the process id) and
DDS discovery stays on this host, so concurrent runs and other ROS graphs on
the machine do not see each other. Subprocesses inherit both. To pick the
domain yourself, set ICEPOWERTRAIN_TEST_ROS_DOMAIN_ID.
"""
import os

os.environ['ROS_DOMAIN_ID'] = os.environ.get(
    'ICEPOWERTRAIN_TEST_ROS_DOMAIN_ID', str(1 + os.getpid() % 100))
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
