"""The `coopdrive` command: every command's --help prints and does nothing else, an unknown
argument or command exits 2, and the tables of the CLI name every module there is."""
import os
import pkgutil

import pytest

from conftest import coopdrive, tree_state
from coopdrive_tools import ROOT, cli, generators, plots

COMMANDS = [['run'], ['record'], ['replay'], ['sweep'], ['check'], ['bench', 'fleet'], ['bench', 'junctions'],
            ['bench', 'its']] + \
    [['plot', k] for k in cli.PLOTS] + [['make-scenario', g] for g in cli.GENERATORS] + [[s] for s in cli.STEPS]


def test_top_level_help_lists_the_commands():
    p = coopdrive('--help')
    assert p.returncode == 0, p.stderr
    for c in ('run', 'record', 'sweep', 'plot', 'check', 'make-scenario', 'bench'):
        assert 'coopdrive %s' % c in p.stdout
    assert coopdrive().returncode == 2  # nothing: the help, as an error


def test_an_unknown_command_exits_2_naming_the_commands():
    p = coopdrive('rnu', 'maps/curvy_road')
    assert p.returncode == 2
    assert "unknown command 'rnu'" in p.stderr and 'make-scenario' in p.stderr


@pytest.mark.parametrize('cmd', COMMANDS, ids=[' '.join(c) for c in COMMANDS])
def test_help_prints_and_writes_nothing(cmd):
    before = tree_state(os.path.join(ROOT, 'maps')), tree_state(os.path.join(ROOT, 'config'))
    p = coopdrive(*(cmd + ['--help']))
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith('usage: coopdrive ' + ' '.join(cmd)), p.stdout[:200]
    assert (tree_state(os.path.join(ROOT, 'maps')), tree_state(os.path.join(ROOT, 'config'))) == before


@pytest.mark.parametrize('cmd', COMMANDS, ids=[' '.join(c) for c in COMMANDS])
def test_an_unknown_option_exits_2(cmd):
    before = tree_state(os.path.join(ROOT, 'maps'))
    p = coopdrive(*(cmd + ['--no-such-option']))
    assert p.returncode == 2, (p.stdout, p.stderr)
    assert ' error: ' in p.stderr  # argparse's message (the missing positional first, if any)
    assert tree_state(os.path.join(ROOT, 'maps')) == before


@pytest.mark.parametrize('group', ['plot', 'make-scenario', 'bench'])
def test_a_wrong_sub_name_exits_2_naming_the_choices(group):
    p = coopdrive(group, 'nonesuch')
    assert p.returncode == 2
    assert "not 'nonesuch'" in p.stderr
    table = {'plot': cli.PLOTS, 'make-scenario': cli.GENERATORS, 'bench': cli.BENCH}[group]
    assert all(k in p.stderr for k in table)


def test_every_generator_and_plot_module_has_a_command():
    gens = {m.name for m in pkgutil.iter_modules(generators.__path__)}
    assert gens == {v.rsplit('.', 1)[1] for v in cli.GENERATORS.values()}
    kinds = {m.name for m in pkgutil.iter_modules(plots.__path__)}
    assert kinds == {v.rsplit('.', 1)[1] for v in cli.PLOTS.values()}


def test_run_refuses_what_is_not_a_launch_argument(tmp_path):
    p = coopdrive('run', os.path.join(ROOT, 'maps', 'curvy_road'), 'seed=3', env=dict(os.environ, RUN_DIR=str(tmp_path / 'r')))
    assert p.returncode == 2
    assert 'not a launch argument name:=value: seed=3' in p.stderr
    assert not (tmp_path / 'r').exists()


def test_run_of_a_folder_without_scenario_yaml_exits_2(tmp_path):
    p = coopdrive('run', tmp_path)
    assert p.returncode == 2
    assert 'no scenario.yaml in %s' % tmp_path in p.stderr


def test_bench_without_its_venv_says_how_to_get_it(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(cli, 'ROOT', str(tmp_path))
    assert cli.main(['bench', 'planner', '--help']) == 1
    assert 'install_deps.sh --bench' in capsys.readouterr().err


def test_replay_of_a_missing_bag_exits_2_naming_it(tmp_path):
    p = coopdrive('replay', tmp_path / 'none.bag', 'av:=av1')
    assert p.returncode == 2, (p.stdout, p.stderr)
    assert "replay_glosa: no bag '%s'" % (tmp_path / 'none.bag') in p.stderr


def test_record_needs_its_bag_and_refuses_what_is_not_a_launch_argument(tmp_path):
    p = coopdrive('record')
    assert p.returncode == 2 and 'bag' in p.stderr
    p = coopdrive('record', tmp_path / 'x.bag', 'gui=true')
    assert p.returncode == 2 and 'not a launch argument name:=value: gui=true' in p.stderr
    assert not (tmp_path / 'x.bag').exists()


def test_the_last_launch_argument_of_a_name_counts():
    from coopdrive_tools.run import last_arg
    assert last_arg(['seed:=1', 'gui:=true', 'seed:=7'], 'seed') == '7'
    assert last_arg(['seeds:=1'], 'seed') is None
    assert last_arg(['config_dir:=/a:=b'], 'config_dir') == '/a:=b'
