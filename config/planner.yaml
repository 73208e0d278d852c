# coopdrive trajectory planner (D3.3 2.1, 3.1.1-3.1.2). Every value has its unit.
# The model of the car (mass, drag, F_D bounds) and the limits the tactical decision and the
# controller share (jerk, stop and braking decelerations, lateral comfort) are vehicle.yaml's,
# beside this file; l_f, l_r, the width and the steering limit the URDF's.
ocp:
  horizon_steps: 50    # [-] N; horizon tau = N * step
  step: 0.1            # [s] dt of one RK4 shooting interval
  w_centre_line: 1.0   # [1/(m^2 s)] W_cl, eq. 12
  w_offset: 100.0      # [1/(m^3 s)] W_offs, eq. 12 (penalty e^3 beyond the boundary)
  w_velocity: 1.0      # [s/m^2] W_v, eq. 13
  w_distance: 0.1      # [1/m] W_s, eq. 14 (the Mayer term against standstill)
  w_steering_rate: 1.0 # [s/rad^2] comfort, not in D3.3: integral of (d delta/dt)^2
  w_accel_rate: 0.05   # [s^5/m^2] comfort, not in D3.3: integral of (d(F_D/m)/dt)^2
  max_steering_rate: 0.5 # [rad/s] comfort, not in D3.3: hard bound on |d delta/dt| (a road wheel rate of a passenger car; <= the URDF steering joints' velocity)
  # the |delta| bound (eq. 6) is the URDF steering joints' <limit>
  max_speed: 40.0      # [m/s] v upper bound (eq. 5); lower bound is 0
  boundary_margin: 0.2 # [m] kept between car body and road boundary

solver:
  backend: sqp_hpipm   # sqp_hpipm | ipopt: the SQP below, or Ipopt (the reference; the keys after sqp)
  sqp:                 # docs/planner.md, "SQP backend"
    max_iterations: 30      # [-] SQP iterations (QPs) per solve
    tolerance: 1.0e-8       # [-] converged: full step (F_D as F_D / m) and dynamics defects below this
    regularisation: 1.0e-6  # [-] each interval's 7x7 Hessian: + this x I if then PD, else eigenvalues floored here (F_D / m scaled; 1e-4 cost a 3rd iteration on warm curves)
    armijo: 1.0e-4          # [-] sufficient decrease of the l1 merit function
    backtracking: 0.5       # [-] line-search step factor per trial
    line_search_trials: 12  # [-] trials before a step is refused
    merit_noise: 1.0e-7     # [-] ... unless its merit rises by at most this x (1 + |merit|): rounding near the optimum
    qp_max_iterations: 50   # [-] HPIPM interior-point iterations per QP
    qp_tolerance: 1.0e-9    # [-] HPIPM stationarity / equality / inequality / complementarity
    qp_condensing: 10       # [-] stages per block of HPIPM's partial condensing (0: none)
  tolerance: 1.0e-6    # [-] Ipopt tol
  max_iterations: 200  # [-] Ipopt max_iter
  hessian: exact       # exact | lbfgs
  linear_solver: mumps # Ipopt linear_solver
  cpu_budget: 0.08     # [s] per solve, wall time (checked at every Ipopt iteration)
  warm_bound_push: 1.0e-6       # [-] Ipopt warm_start_bound_push
  warm_mult_bound_push: 1.0e-6  # [-] Ipopt warm_start_mult_bound_push
  warm_mu_init: 1.0e-4          # [-] Ipopt mu_init on warm starts
  print_level: 0       # [0..12] Ipopt print_level
  reuse_structure: true # [bool] warm solves: Ipopt ReOptimizeTNLP + warm_start_same_structure
                        #        (reuses Ipopt's objects between cycles)
  ipopt_options:        # further Ipopt options, as Ipopt names them (also given to the bench peer)
    mumps_scaling: 0    # [-] no MUMPS scaling: the user-scaled KKT system needs none; ~15 % per solve

moving_horizon:
  fallback_validity: 1.0     # [s] a previous trajectory is reused at most this long
  max_deviation: 1.0         # [m] ... and only while the car is this close to it
  initial_acceleration: 1.5  # [m/s^2] speed change of the initial solution (3.1.1)
  executed_portion: 0.1      # [s] xi of fig. 3: replanning period, a multiple of ocp.step
  desired_speed_deceleration: 2.0  # [m/s^2] a lower v_des is ramped to along the horizon
  lateral_comfort_margin: 0.05 # [-] v_des at each node <= sqrt(a / |kappa|) there (a: vehicle.yaml limits.lateral_accel), and v_k <= sqrt(a (1 + this) / |kappa|) as a hard bound
  curvature_window: 4.0      # [m] kappa at a node: the largest within +- this of its s
  hold_speed: 0.1            # [m/s] slower than this and ...
  hold_distance: 0.3         # [m] ... the stop point at most this far ahead: held without an OCP
  stop_reach_margin: 0.2     # [m] a stop point closer than the car can stop (min_drive_force) moves to that reach + this: safety braking, counted
