"""coopdrive verdict (a run's kpi.json -> ok and safe / NOT OK / NOT SAFE) and coopdrive
test-summary (the closing line of make test), on files written here."""
import json

from conftest import coopdrive


def write_kpi(d, **kpi):
    d.mkdir(exist_ok=True)
    (d / 'kpi.json').write_text(json.dumps(dict({'scenario': 'sc'}, **kpi)))
    return d


def test_ok_and_safe(tmp_path):
    p = coopdrive('verdict', write_kpi(tmp_path / 'r', ok=True, safe=True, violations=[]))
    assert (p.returncode, p.stdout.strip()) == (0, 'sc: ok and safe')


def test_not_safe_names_the_violations(tmp_path):
    p = coopdrive('verdict', write_kpi(tmp_path / 'r', ok=True, safe=False, violations=['av1: red light at 12.3 s']))
    assert p.returncode == 1
    assert p.stdout.strip() == 'sc: NOT SAFE: av1: red light at 12.3 s'


def test_a_kpi_without_violations_is_not_safe(tmp_path):
    p = coopdrive('verdict', write_kpi(tmp_path / 'r', ok=True))
    assert p.returncode == 1 and 'no violations list' in p.stdout


def test_the_required_node_that_died_becomes_the_error(tmp_path):
    d = write_kpi(tmp_path / 'r', ok=False, error='shut down at 3.0 s', violations=[])
    (d / 'roslaunch.log').write_text('...\n[av1/trajectory_planner-7] process has died [pid 4242, exit code -9, cmd x]\n'
                                     'REQUIRED process [av1/trajectory_planner-7] has died!\n')
    p = coopdrive('verdict', d)
    assert p.returncode == 1
    err = json.loads((d / 'kpi.json').read_text())['error']
    assert err.startswith('required node av1/trajectory_planner died (pid 4242, exit code -9, SIGKILL)')
    assert err in p.stdout


def test_no_kpi_exits_2(tmp_path):
    p = coopdrive('verdict', tmp_path)
    assert p.returncode == 2 and 'no readable kpi.json' in p.stderr


def junit(path, cases, errors=0):
    body = ''.join('<testcase name="c%d">%s</testcase>' % (i, {'ok': '', 'fail': '<failure/>', 'skip': '<skipped/>'}[c])
                   for i, c in enumerate(cases))
    path.write_text('<testsuite name="s" errors="%d">%s</testsuite>' % (errors, body))


def test_summary_counts_passed_failed_skipped(tmp_path):
    junit(tmp_path / 'a.xml', ['ok', 'ok', 'skip'])
    junit(tmp_path / 'b.xml', ['fail', 'ok'])
    p = coopdrive('test-summary', tmp_path)
    assert p.returncode == 1
    assert p.stdout.strip().splitlines()[-2:] == ['tests run: 5', '3 passed, 1 failed, 1 skipped']


def test_summary_of_a_green_run_exits_0(tmp_path):
    junit(tmp_path / 'a.xml', ['ok', 'ok'])
    p = coopdrive('test-summary', tmp_path)
    assert (p.returncode, p.stdout.strip().splitlines()[-1]) == (0, '2 passed, 0 failed, 0 skipped')


def test_nothing_run_is_not_green(tmp_path):
    p = coopdrive('test-summary', tmp_path)
    assert p.returncode == 1 and '0 passed, 0 failed, 0 skipped' in p.stdout


def test_errors_outside_cases_and_empty_ros_suites_count_as_failures(tmp_path):
    junit(tmp_path / 'a.xml', ['ok'], errors=2)  # setUpClass broke: two errors, one case
    junit(tmp_path / 'rosunit-x.xml', [])        # a test node that ran nothing
    (tmp_path / 'c.xml').write_text('<testsuite')  # cut off
    p = coopdrive('test-summary', tmp_path)
    assert p.returncode == 1
    assert p.stdout.strip().splitlines()[-1] == '1 passed, 4 failed, 0 skipped'
