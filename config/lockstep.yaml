# Lockstep runs (default for tests and batch runs): deterministic, SUMO waits for the stack.
lockstep: true              # [bool] wait for every solve; solver.cpu_budget only counts deadline misses
lockstep_solve_limit: 10.0  # [s] wall time a single solve may take before the planner falls back
