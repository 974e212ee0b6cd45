# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Benchmarks behind ``icepowertrain bench`` (measured figures, not timed tests)."""
