# State of an automated vehicle at its centre of gravity (map frame, SI units).
Header header            # stamp: simulation time of the state; frame_id: map
float64 x                # [m]
float64 y                # [m]
float64 yaw              # [rad]
float64 speed            # [m/s] over ground
float64 vx               # [m/s] body frame
float64 vy               # [m/s] body frame
float64 yaw_rate         # [rad/s]
float64 long_accel       # [m/s^2] body frame
float64 lat_accel        # [m/s^2] body frame
float64 steering         # [rad] actual steering angle
float64 drive_force      # [N] actual drive force
