# The AV as the stack models it, and how hard it drives: each value that more than one layer
# uses, in this one place. The planner (planner.yaml), the tactical decision (tactical.yaml)
# and the controller (controller.yaml) read the vehicle.yaml beside their own file (the same
# config_dir). The car's geometry and steering limit are urdf/vehicle.urdf's; the car the
# simulation drives is plant.yaml's, different on purpose (1550 kg, other tyres and drag).
model:                 # the planner's single-track model (eq. 11) and the controller's feed-forward
  mass: 1500.0         # [kg]
  drag_area: 0.7       # [m^2] c_w * A
  air_density: 1.2     # [kg/m^3]
  rolling: 0.012       # [-] rolling resistance coefficient
  gravity: 9.81        # [m/s^2]
  min_drive_force: -12000.0  # [N] F_D lower bound (braking, ~8 m/s^2): the OCP's bound, the controller's clamp
  max_drive_force: 6000.0    # [N] F_D upper bound (~4 m/s^2)
limits:
  lateral_accel: 2.0   # [m/s^2] lateral comfort (D3.3 3.1.3.2: 2): the tactical curve speed sqrt(a / |kappa|), the planner's v_des cap at each horizon node
  jerk: 2.5            # [m/s^3] comfort, not in D3.3: the OCP's hard bound on |d(F_D/m)/dt| (released for safety braking, counted), the braking build-up of the tactical amber decision
  stop_decel: 2.0      # [m/s^2] a stop point's speed profile sqrt(2 a d): the tactical stop candidate, the planner's v_des along the horizon
  braking_decel: 3.0   # [m/s^2] braking without a usable plan: the planner's fallback trajectory, the controller's when it has no trajectory
