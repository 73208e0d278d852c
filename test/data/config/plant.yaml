# The "real vehicle" plant (sim::VehiclePlant): richer than the planner's model on purpose.
plant:
  mass: 1550.0               # [kg] (planner assumes 1500)
  yaw_inertia: 2500.0        # [kg m^2]
  # l_f and l_r come from urdf/vehicle.urdf
  cornering_front: 80000.0   # [N/rad] front axle cornering stiffness
  cornering_rear: 90000.0    # [N/rad] rear axle cornering stiffness (understeering car)
  steering_lag: 0.1          # [s] steering actuator time constant
  force_lag: 0.2             # [s] drive / brake force time constant
  # the steering saturation is the URDF's steering joints' <limit>
  rolling: 0.013             # [-] (planner assumes 0.012)
  drag_area: 0.72            # [m^2] c_w A (planner assumes 0.7)
  air_density: 1.2           # [kg/m^3]
  gravity: 9.81              # [m/s^2]
  kinematic_speed: 2.0       # [m/s] below it the tyre model blends into the kinematic bicycle
  relative_tolerance: 1.0e-7 # [-] ARKODE rtol
  absolute_tolerance: 1.0e-9 # [-] ARKODE atol
