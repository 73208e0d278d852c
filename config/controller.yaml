# Closed-loop trajectory tracking (control::TrajectoryTracker).
controller:
  lateral_gain: 0.3         # [rad/m] steering per metre of lateral error
  heading_gain: 1.0         # [rad/rad] steering per radian of heading error
  speed_gain: 1.0           # [1/s] acceleration per m/s of speed error
  feedforward_preview: 0.1  # [s] the planned drive force taken this far ahead (force lag)
  steering_preview: 0.25    # [s] the planned steering taken this far ahead (actuator lag + yaw build-up)
  max_steering: 0.5         # [rad]
  min_force: -12000.0       # [N]
  max_force: 6000.0         # [N]
  mass: 1500.0              # [kg] the controller's model of the car (the plant's is 1550)
