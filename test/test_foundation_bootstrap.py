# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""tools/bootstrap_env.py stops with one clear line on bad input.

These run the script's checks against fake PATHs, a scratch venv and an
unreachable package index; the project's own .venv is not touched.
"""
import importlib.util
import os
from pathlib import Path
import shutil
import subprocess
import sys

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / 'tools' / 'bootstrap_env.py'
DEAD_INDEX = 'http://127.0.0.1:9/simple'  # discard port on loopback: refused at once


@pytest.fixture(scope='module')
def boot():
    spec = importlib.util.spec_from_file_location('bootstrap_env', SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _real_python311():
    return Path(sys.base_prefix) / 'bin' / 'python3.11'


def fake_path(tmp_path, tools):
    """A PATH folder holding symlinks to just ``tools`` (python3.11 from this venv's base)."""
    bindir = tmp_path / 'bin'
    bindir.mkdir(exist_ok=True)
    for tool in tools:
        real = _real_python311() if tool == 'python3.11' else shutil.which(tool)
        assert real, f'{tool} is not on this machine'
        (bindir / tool).symlink_to(real)
    return str(bindir)


ALL = ('python3.11', 'cc', 'c++', 'cmake', 'make')


def test_preflight_passes_here(boot):
    tools = boot.preflight()
    assert set(tools) == {'python', 'cc', 'c++', 'cmake', 'make'}


@pytest.mark.parametrize('missing, message', [
    ('python3.11', 'python3.11 not found on PATH'),
    ('cc', 'no C compiler (cc) found: apt-get install build-essential'),
    ('c++', 'no C++ compiler (c++) found: apt-get install build-essential'),
    ('cmake', 'cmake not found: apt-get install cmake'),
    ('make', 'make not found'),
])
def test_preflight_names_the_missing_tool(boot, tmp_path, missing, message):
    path = fake_path(tmp_path, [t for t in ALL if t != missing])
    with pytest.raises(boot.SetupError) as exc:
        boot.preflight(path=path)
    assert str(exc.value).startswith(message)


def test_preflight_rejects_another_python_version(boot, tmp_path):
    bindir = tmp_path / 'bin'
    bindir.mkdir()
    fake = bindir / 'python3.11'
    fake.write_text('#!/bin/sh\nexec python3 -c "print(3, 9); print(\'/x/python3.9\')"\n')
    fake.chmod(0o755)
    for tool in ALL[1:]:
        (bindir / tool).symlink_to(shutil.which(tool))
    (bindir / 'python3').symlink_to(_real_python311())
    with pytest.raises(boot.SetupError, match='is Python 3.9, not 3.11'):
        boot.preflight(path=str(bindir))


@pytest.mark.timeout(60)
def test_script_without_cc_prints_one_line(tmp_path):
    path = fake_path(tmp_path, [t for t in ALL if t != 'cc'])
    env = dict(os.environ, PATH=path)
    env.pop('CC', None)
    out = subprocess.run([sys.executable, str(SCRIPT), '--preflight'], env=env,
                         capture_output=True, text=True, timeout=50, stdin=subprocess.DEVNULL)
    assert out.returncode == 1
    assert out.stderr.splitlines() == [
        'setup: no C compiler (cc) found: apt-get install build-essential']
    assert 'Traceback' not in out.stdout + out.stderr


def test_network_error_patterns(boot):
    assert boot.network_error("after connection broken by 'NewConnectionError(... "
                              "[Errno 111] Connection refused')") == 'connection refused'
    assert boot.network_error('[Errno -3] Temporary failure in name resolution') == \
        'host name not resolved'
    assert boot.network_error('ERROR: No matching distribution found for x') is None


@pytest.mark.timeout(120)
def test_unreachable_index_is_one_clear_error(boot):
    env = dict(os.environ, PIP_INDEX_URL=DEAD_INDEX)
    with pytest.raises(boot.SetupError) as exc:
        boot.check_index(sys.executable, env=env)
    assert str(exc.value).startswith(
        f'cannot reach the Python package index ({DEAD_INDEX}): connection refused')


@pytest.mark.timeout(300)
def test_setup_with_unreachable_index_stops_with_one_line(tmp_path):
    """The whole script on a scratch venv: creates it, then stops at the index check."""
    env = dict(os.environ, PIP_INDEX_URL=DEAD_INDEX)
    out = subprocess.run([sys.executable, str(SCRIPT), '--venv', str(tmp_path / 'venv')],
                         env=env, capture_output=True, text=True, timeout=280,
                         stdin=subprocess.DEVNULL)
    assert out.returncode == 1, out.stdout + out.stderr
    assert out.stderr.splitlines() == [
        f'setup: cannot reach the Python package index ({DEAD_INDEX}): connection refused; '
        'check the network, a proxy or PIP_INDEX_URL']
    assert 'Traceback' not in out.stdout + out.stderr
    assert (tmp_path / 'venv' / 'bin' / 'python').exists()
    assert not (tmp_path / 'venv' / '.setup-stamps' / 'packages').exists()
