# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Physics of the aggregated ICE powertrain (no ROS import anywhere below here).

One module per subsystem; each declares its parameters as a frozen dataclass
(:mod:`icepowertrain_ros.model.params`) and its physics as plain scalar
functions that numba can compile (:mod:`icepowertrain_ros.model.jit`).
Equation numbers in comments are those of the paper "An Aggregated Dynamic
Model of an Electronically Actuated ICE Powertrain" unless a reference is named.
"""
