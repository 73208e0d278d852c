"""coopdrive check: the one message of a run that failed at start, from its roslaunch.log,
and whether it reached its first step; a scenario folder's start-up check."""
import shutil

import pytest

from conftest import coopdrive
from coopdrive_tools import check, path

LOGS = [
    ('[FATAL] [1700000000.1]: trajectory_planner: config/planner.yaml: horizon: missing\n'
     '[ERROR] [1700000000.2]: something later\n', 'trajectory_planner: config/planner.yaml: horizon: missing'),
    ('RLException: error loading <rosparam> tag: \n\tfile does not exist [/x/v2x.yaml]\nXML is <rosparam/>\n',
     'roslaunch: error loading <rosparam> tag: file does not exist [/x/v2x.yaml]'),
    ("Error: Cannot parse network\n In file '/m/a.net.xml'\n At line/column 3/1.\nQuit\n",
     "SUMO on /m/a.sumocfg: Error: Cannot parse network In file '/m/a.net.xml' At line/column 3/1."),
    ('[av1/stack-3] process has died [pid 77, exit code 134, cmd /lib/av_stack __name:=stack]\n',
     'av_stack died at start (exit code 134)'),
    ('nothing to see\n', 'the run stopped before its first step'),
]


@pytest.mark.parametrize('log,message', LOGS)
def test_the_first_fatal_error_on_one_line(tmp_path, log, message):
    f = tmp_path / 'roslaunch.log'
    f.write_text(log)
    assert check.launch_failure(str(f), '/m/a.sumocfg') == message
    p = coopdrive('check', '--launch-log', f, '--sumo-config', '/m/a.sumocfg')
    assert (p.returncode, p.stdout.strip()) == (0, message)


def test_started_is_the_first_lockstep_step(tmp_path):
    f = tmp_path / 'roslaunch.log'
    f.write_text('\x1b[0m[ INFO] sumo_bridge: every AV (2) answered: the first lockstep step, t = 0.0\n')
    assert coopdrive('check', '--started', f).returncode == 0
    f.write_text('[ INFO] sumo_bridge: connecting\n')
    assert coopdrive('check', '--started', f).returncode == 1


def test_a_scenario_folder_prints_what_the_runner_needs(tmp_path):
    d = tmp_path / 'red_light'
    shutil.copytree(path('maps', 'red_light'), d)
    p = coopdrive('check', d)
    assert p.returncode == 0, p.stderr
    name, n_avs, cfg, baseline = p.stdout.rstrip('\n').split('\t')
    assert (name, n_avs) == ('red_light', '1')
    assert cfg.startswith(str(d)) and cfg.endswith('.sumocfg')
    assert baseline in ('baseline', '-')


def test_a_misspelt_key_is_refused_with_the_closest_one(tmp_path):
    d = tmp_path / 'red_light'
    shutil.copytree(path('maps', 'red_light'), d)
    y = d / 'scenario.yaml'
    y.write_text(y.read_text().replace('duration:', 'duraton:'))
    p = coopdrive('check', '--prog', 'run_scenario', d)
    assert p.returncode == 2
    assert p.stderr.startswith('run_scenario: ')
    assert 'duraton' in p.stderr and "did you mean" in p.stderr and 'duration' in p.stderr


def test_broken_yaml_names_its_line(tmp_path):
    d = tmp_path / 'red_light'
    shutil.copytree(path('maps', 'red_light'), d)
    (d / 'scenario.yaml').write_text('name: x\navs: [\n')
    p = coopdrive('check', d)
    assert p.returncode == 2
    assert 'scenario.yaml' in p.stderr and 'line' in p.stderr
