Header header            # stamp: the time it applies from
float64 steering         # [rad]
float64 drive_force      # [N]
float64 lateral_error    # [m] tracking error it reacts to
float64 heading_error    # [rad]
float64 speed_error      # [m/s]
