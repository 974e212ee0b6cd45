# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Compile scalar physics functions with numba when it is available.

The model's derivative is called tens of thousands of times per simulated
second, so its pieces are written as plain scalar functions (``math`` only, no
Python objects) that ``numba.njit`` compiles. Set ``ICEPT_NO_JIT=1`` to run the
same code as plain Python (slow, but debuggable and independent of numba).
"""
import os

try:  # numba is a declared dependency; the fallback keeps the code debuggable
    import numba as _numba
except ImportError:  # pragma: no cover - exercised only without numba
    _numba = None

JIT_ENABLED = _numba is not None and os.environ.get('ICEPT_NO_JIT', '') not in ('1', 'true')


def njit(fn=None, **kwargs):
    """Decorate like ``numba.njit(cache=True, fastmath=False)``; identity without numba."""
    opts = {'cache': True}
    opts.update(kwargs)

    def wrap(f):
        if not JIT_ENABLED:
            return f
        return _numba.njit(**opts)(f)

    if fn is not None:
        return wrap(fn)
    return wrap
