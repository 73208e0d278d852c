"""make bench: the planner (planner_bench) against its CasADi + Ipopt peer (casadi_peer)
and its acados peer (acados_peer); check_peer (in make test); closed-loop figures
(fleet_scale, junction_runs)."""
