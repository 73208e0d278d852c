# One simulation step of sumo_bridge (/sumo/step): the world clock's tick that
# the run-level nodes and the AVs' decision layers join by stamp
# (docs/architecture.md §2.3). Published once per step (again while the bridge
# waits), before the AVs' objects.
Header header          # stamp: the step's simulation time t [s]
string[] avs           # the driven AVs in the world at t (not arrived), in scenario order
float64[] x            # [m] their positions at t (map frame, centre of gravity), one per avs entry
float64[] y            # [m]
SignalState[] signals  # every traffic light's state at t (each stamped t)
