# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""``python -m icepowertrain_ros`` is the ``icepowertrain`` command."""
import sys

from icepowertrain_ros.cli import main

sys.exit(main())
