# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The icepowertrain command, its subcommand registry and the ros2 run wrappers."""
import importlib
import importlib.metadata
import json
import os
from pathlib import Path
import subprocess
import sys

import pytest

from icepowertrain_ros import __version__, cli

ROOT = Path(__file__).resolve().parents[1]
VENV = Path(sys.prefix)
MSG_NAMES = sorted(p.stem for p in (ROOT / 'msg_defs' / 'msg').glob('*.msg'))
SCRIPTS = sorted(e.name for e in importlib.metadata.distribution('icepowertrain_ros').entry_points
                 if e.group == 'console_scripts')


def run(*cmd, timeout=120):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL, cwd=ROOT)


def test_runs_in_the_venv():
    assert sys.prefix != sys.base_prefix, 'run the tests with .venv/bin/python (make test)'


@pytest.mark.parametrize('name', sorted(cli.SUBCOMMANDS))
def test_every_registered_subcommand_is_real(name):
    module = importlib.import_module(cli.SUBCOMMANDS[name][0])
    assert callable(module.add_arguments) and callable(module.run)


@pytest.mark.timeout(60)
def test_help_lists_the_subcommands():
    out = run(VENV / 'bin' / 'icepowertrain', '--help')
    assert out.returncode == 0, out.stderr
    for name in cli.SUBCOMMANDS:
        assert name in out.stdout


@pytest.mark.timeout(120)
@pytest.mark.parametrize('name', sorted(cli.SUBCOMMANDS))
def test_subcommand_help(name):
    out = run(VENV / 'bin' / 'icepowertrain', name, '--help')
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith('usage: icepowertrain ' + name)


def test_unknown_subcommand_is_an_error(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(['no-such-command'])
    assert exc.value.code == 2
    assert 'invalid choice' in capsys.readouterr().err


def test_no_subcommand_prints_help(capsys):
    assert cli.main([]) == 2
    assert 'usage: icepowertrain' in capsys.readouterr().out


@pytest.mark.timeout(120)
def test_info():
    out = run(VENV / 'bin' / 'icepowertrain', 'info')
    assert out.returncode == 0, out.stdout + out.stderr
    assert 'status: ok' in out.stdout
    for name in MSG_NAMES:
        assert name in out.stdout
    for package in ('rclpy', 'numpy', 'scipy', 'rosbags', 'mcap'):
        assert f'\n{package}:' in out.stdout


@pytest.mark.timeout(120)
def test_info_json():
    out = run(sys.executable, '-m', 'icepowertrain_ros', 'info', '--json')
    assert out.returncode == 0, out.stdout + out.stderr
    report = json.loads(out.stdout)
    assert report['ok'] and report['rclpy_import'] and report['msgs_import']
    assert report['msgs_built'] == MSG_NAMES
    assert report['msg_files'] == MSG_NAMES
    assert report['typestore_types'] == [f'icepowertrain_msgs/msg/{n}' for n in MSG_NAMES]
    assert report['venv'] == sys.prefix
    assert report['icepowertrain_ros'] == __version__
    assert all(report['versions'][p] for p in ('rclpy', 'numpy', 'scipy', 'rosbags', 'mcap'))


def test_icepowertrain_is_a_console_script():
    assert 'icepowertrain' in SCRIPTS


@pytest.mark.parametrize('name', SCRIPTS)
def test_ros2_run_wrapper_exists(name):
    wrapper = VENV / 'lib' / 'icepowertrain_ros' / name
    assert wrapper.is_file(), f'{wrapper} missing: run make setup'
    assert os.access(wrapper, os.X_OK)
    assert (VENV / 'bin' / name).is_file()


@pytest.mark.timeout(60)
def test_ros2_run_wrapper_runs():
    out = run(VENV / 'lib' / 'icepowertrain_ros' / 'icepowertrain', '--version')
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == f'icepowertrain {__version__}'


def test_ament_index_and_share_in_the_venv():
    share = VENV / 'share'
    assert (share / 'ament_index' / 'resource_index' / 'packages' / 'icepowertrain_ros').exists()
    assert (share / 'icepowertrain_ros' / 'package.xml').is_file()
    for name in MSG_NAMES:
        assert (share / 'icepowertrain_ros' / 'msg' / f'{name}.msg').is_file()
    for f in (ROOT / 'config').rglob('*'):
        if f.is_file() and not f.name.startswith('.') and '__pycache__' not in f.parts:
            assert (share / 'icepowertrain_ros' / f.relative_to(ROOT)).is_file(), \
                f'{f} is not linked into {share}: run make setup'
