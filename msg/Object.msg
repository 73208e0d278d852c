# A surrounding road user, map frame and relative to the ego route.
string id
float64 x                # [m]
float64 y                # [m]
float64 yaw              # [rad]
float64 speed            # [m/s]
float64 accel            # [m/s^2]
float64 length           # [m]
float64 width            # [m]
string lane_id           # SUMO lane
float64 s                # [m] arc length of its projection on the ego route
float64 d                # [m] lateral offset from the ego route's centre line (left > 0)
uint8 SIGNAL_NONE=0
uint8 SIGNAL_LEFT=1
uint8 SIGNAL_RIGHT=2
uint8 turn_signal        # its blinker as SUMO shows it (a lane-change intention)
