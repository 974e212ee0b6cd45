# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""ROS 2 Jazzy node graph simulating an electronically actuated ICE powertrain.

Sub-packages: ``model`` (physics, no ROS), ``control`` (controller logic, no
ROS), ``io`` (message definitions and logs, no ROS needed) and, later,
``nodes`` (thin rclpy shells). The ``icepowertrain`` command is
:mod:`icepowertrain_ros.cli`.
"""

__version__ = '0.1.0'
