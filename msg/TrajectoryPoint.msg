float64 t                # [s] simulation time
float64 x                # [m]
float64 y                # [m]
float64 yaw              # [rad]
float64 speed            # [m/s]
float64 s                # [m] along the reference path
float64 steering         # [rad] planned input held from t
float64 drive_force      # [N] planned input held from t
