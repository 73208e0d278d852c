# A cooperative vehicle's status: an ETSI CAM with MAVEN's awareness message (docs/v2x_wire_format.md).
Header header                  # stamp: the sender's timestamp (simulation time)
string sender_id
float64 x                      # [m] map frame, centre of gravity
float64 y                      # [m]
float64 heading                # [rad]
float64 speed                  # [m/s]
float64 accel                  # [m/s^2]
float64 length                 # [m]
float64 width                  # [m] (0: unknown)
string[] route_ahead           # SUMO edge ids from its current edge on (<= 16)
bool platoon_capable
bool platoon_desire
uint8 LANE_CHANGE_NONE=0
uint8 LANE_CHANGE_LEFT=1
uint8 LANE_CHANGE_RIGHT=2
uint8 lane_change              # its lane-change intention (turn signal)
