# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The ``sim`` and ``plot`` subcommands (in-process through cli.main, short runs)."""
from pathlib import Path
import re

import pytest

from icepowertrain_ros import cli
from icepowertrain_ros.io.plots import FIGURES
from icepowertrain_ros.io.runlog import read_run
from icepowertrain_ros.model.simulate import PlantModel, SolverError


def test_unknown_scenario_exits_2_with_one_line(capsys, tmp_path):
    assert cli.main(['sim', 'no_such_case', '--out', str(tmp_path / 'r')]) == 2
    cap = capsys.readouterr()
    lines = cap.err.strip().splitlines()
    assert len(lines) == 1, cap.err
    assert "unknown scenario 'no_such_case'" in lines[0]
    assert 'traffic' in lines[0] and 'stop_and_go' in lines[0] and 'reverse' in lines[0]
    assert not (tmp_path / 'r').exists()


@pytest.mark.parametrize('args, words', [
    (['--sample-dt', '0.03'], 'does not divide'),
    (['--duration', '-1'], '--duration must be positive'),
])
def test_bad_options_exit_2(capsys, tmp_path, args, words):
    assert cli.main(['sim', 'traffic', '--out', str(tmp_path / 'r'), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and len(err.splitlines()) == 1


@pytest.mark.timeout(120)
def test_sim_writes_bag_and_figures_and_plot_rereads_them(capsys, tmp_path):
    out = tmp_path / 'run'
    assert cli.main(['sim', 'stop_and_go', '--duration', '1', '--out', str(out)]) == 0
    text = capsys.readouterr().out
    assert re.search(r'stop_and_go: 1\.0 s simulated in [0-9.]+ s wall time '
                     r'\(real-time factor [0-9.]+x\), 10 ticks, \d+ switching events', text)
    assert f'bag:     {out / "bag"}' in text
    assert f'figures: {out / "figures"} ({len(FIGURES)} PNG)' in text
    assert (out / 'bag' / 'metadata.yaml').is_file()
    pngs = sorted((out / 'figures').glob('*.png'))
    assert len(pngs) == len(FIGURES) and all(p.stat().st_size > 0 for p in pngs)
    run = read_run(out)
    assert run.scenario == 'stop_and_go' and run.n_ticks == 10 and not run.truncated

    assert cli.main(['plot', str(out / 'bag'), '--out', str(tmp_path / 'again')]) == 0
    assert f'{len(FIGURES)} figures in {tmp_path / "again"}' in capsys.readouterr().out
    assert len(list((tmp_path / 'again').glob('*.png'))) == len(FIGURES)
    # existing bag: refused
    assert cli.main(['sim', 'stop_and_go', '--duration', '1', '--out', str(out)]) == 2
    assert 'exists already' in capsys.readouterr().err


@pytest.mark.timeout(120)
def test_sim_default_folder_under_runs(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert cli.main(['sim', 'reverse', '--duration', '0.3', '--no-plots',
                     '--sample-dt', '0']) == 0
    runs = list((tmp_path / 'runs').iterdir())
    assert len(runs) == 1 and re.fullmatch(r'reverse-\d{8}T\d{6}Z', runs[0].name)
    assert (runs[0] / 'bag' / 'bag.mcap').is_file()
    assert not (runs[0] / 'figures').exists()
    assert 'figures:' not in capsys.readouterr().out


@pytest.mark.timeout(120)
def test_solver_error_exits_1_with_one_line_and_keeps_the_bag(capsys, tmp_path, monkeypatch):
    real_advance = PlantModel.advance

    def advance(self, state, u, dt, sample_dt=None):
        if state.t >= 0.4 - 1e-9:
            raise SolverError('solver failed at t = 0.437500 s: torque converter states went '
                              'bad (turbine_speed_rad_s)', 0.4375, 'torque converter')
        return real_advance(self, state, u, dt, sample_dt)

    monkeypatch.setattr(PlantModel, 'advance', advance)
    out = tmp_path / 'run'
    assert cli.main(['sim', 'traffic', '--duration', '2', '--out', str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert 'torque converter' in err[0] and '0.437500 s' in err[0]
    assert str(out / 'bag') in err[0]
    run = read_run(out / 'bag')
    assert not run.truncated and run.status == 'solver error'
    assert run.n_ticks == 4 and run.end_time == pytest.approx(0.4)
    assert len(list((out / 'figures').glob('*.png'))) == len(FIGURES)


def test_plot_of_an_empty_folder_exits_1(capsys, tmp_path):
    assert cli.main(['plot', str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and 'no rosbag2 bag' in err


@pytest.mark.timeout(120)
def test_plot_of_a_truncated_bag_warns_and_plots(capsys, tmp_path):
    out = tmp_path / 'run'
    assert cli.main(['sim', 'traffic', '--duration', '2', '--out', str(out),
                     '--no-plots']) == 0
    capsys.readouterr()
    cut = tmp_path / 'cut' / 'bag'
    cut.mkdir(parents=True)
    data = (out / 'bag' / 'bag.mcap').read_bytes()
    (cut / 'bag.mcap').write_bytes(data[:int(len(data) * 0.7)])
    assert cli.main(['plot', str(cut.parent)]) == 0
    cap = capsys.readouterr()
    assert 'cut short' in cap.err
    assert len(list((cut.parent / 'figures').glob('*.png'))) == len(FIGURES)
    assert Path(cut.parent / 'figures').is_dir()
