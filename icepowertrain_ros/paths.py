# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Where the package finds its ``config/`` (checkout or installed share dir), no ROS needed.

One place for the search that the plant parameters, the controllers, the
scenarios and the message definitions all need.

Search order, first existing folder wins:

1. ``$ICEPT_CONFIG_DIR`` (the same variable the plant parameter loader honours);
2. ``config/`` of the source checkout this module was imported from;
3. ``<prefix>/share/icepowertrain_ros/config`` for the prefix this module is
   installed under, ``sys.prefix`` and every entry of ``$AMENT_PREFIX_PATH``.
"""
import os
from pathlib import Path
import sys

_PACKAGE = 'icepowertrain_ros'


def install_prefix():
    """The prefix whose lib/pythonX.Y/site-packages holds this package, or None (checkout)."""
    here = Path(__file__).resolve()
    for parent in here.parents:
        if parent.name in ('site-packages', 'dist-packages'):
            prefix = parent.parent.parent
            return prefix.parent if prefix.name == 'local' else prefix
    return None


def config_dir_candidates():
    """Return the candidate ``config`` folders, in order of preference."""
    dirs = []
    env = os.environ.get('ICEPT_CONFIG_DIR')
    if env:
        dirs.append(Path(env))
    dirs.append(Path(__file__).resolve().parents[1] / 'config')
    prefixes = [p for p in (install_prefix(), Path(sys.prefix)) if p is not None]
    prefixes += [Path(e) for e in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if e]
    for prefix in prefixes:
        dirs.append(prefix / 'share' / _PACKAGE / 'config')
    unique = []
    for d in dirs:
        if d not in unique:
            unique.append(d)
    return unique


def find_config_path(relative):
    """Return the first existing ``<config>/<relative>``; raise FileNotFoundError otherwise."""
    tried = []
    for base in config_dir_candidates():
        cand = base / relative
        if cand.exists():
            return cand
        tried.append(str(cand))
    raise FileNotFoundError(
        f'cannot find config/{relative} (tried: {", ".join(tried)}; set ICEPT_CONFIG_DIR)')
