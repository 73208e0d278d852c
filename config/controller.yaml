# Closed-loop trajectory tracking (control::TrajectoryTracker). Its model of the car (mass, force
# limits) and its braking fallback are vehicle.yaml's (beside this file), the planner's too.
controller:
  lateral_gain: 0.3         # [rad/m] steering per metre of lateral error
  heading_gain: 1.0         # [rad/rad] steering per radian of heading error
  speed_gain: 1.0           # [1/s] acceleration per m/s of speed error
  feedforward_preview: 0.1  # [s] the planned drive force taken this far ahead (force lag)
  steering_preview: 0.25    # [s] the planned steering taken this far ahead (actuator lag + yaw build-up)
  characteristic_speed: 30.0 # [m/s] understeer: planned steering x (1 + v^2 / v_ch^2); v_ch^2 = L / K_us from the
                            #       controller's model (vehicle.yaml 1500 kg, 80 / 90 kN/rad, l_f 1.2, l_r 1.5 m: 29.9; the plant's 29.5)
  # the steering clamp is the URDF's steering joints' <limit>
