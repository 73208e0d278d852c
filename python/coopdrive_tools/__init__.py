"""coopdrive_tools: the project's Python tools as one package (issue 21).

    scenario    scenario.yaml as the stack reads it (the C++ loader, the one parser)
    check       the run's start-up checks and the one message of a run that failed at start
    ports       each run its own ROS master port and V2X UDP block
    procs       one isolated ROS run (RosSession: environment, own master, port block,
                roslaunch into a folder) and what a roslaunch left behind (reap)
    run         the runner: coopdrive run | record | replay
    cpp         where the project's C++ command-line tools are
    launch      the launch file of a scenario's AVs in one SUMO
    verdict     a run's verdict from its kpi.json
    sumo        SUMO's side: outputs redirected, the baseline (SUMO's own driver), the red-light judge
    plots       the plots of a run, a GLOSA drive, platoons, manoeuvres, the planner demo, a sweep
    sweep       scenarios x seeds x variants as Ray tasks
    generators  the shipped synthetic scenarios and roads
    bench       make bench: the planner against its CasADi and acados peers
    cli         the `coopdrive` command (run | record | replay | sweep | plot | check | make-scenario | bench)

The package is installed editable into .venv/tools (scripts/install_deps.sh), so it
works on the source tree it lives in: ROOT is that tree (COOPDRIVE_ROOT overrides it).
"""
import os

__version__ = '0.21.0'


def _root():
    env = os.environ.get('COOPDRIVE_ROOT')
    if env:
        return os.path.abspath(env)
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


ROOT = _root()


def path(*parts):
    """A path inside the source tree (config/, maps/, launch/, out/, ...)."""
    return os.path.join(ROOT, *parts)
