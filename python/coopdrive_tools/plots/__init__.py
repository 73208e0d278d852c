"""The plots: a run (run), a GLOSA drive (glosa), platoons (platoon), manoeuvres
(manoeuvre), the ROS-free planner demo (demo), a sweep (sweep)."""
