# Platoon message between cooperating automated vehicles (D3.3 3.1.3.3), 10 Hz while in a platoon.
Header header                  # stamp: the sender's timestamp (simulation time)
string sender_id
string platoon_id              # the leader's id; empty = not in a platoon
uint8 ROLE_NONE=0
uint8 ROLE_LEADER=1
uint8 ROLE_FOLLOWER=2
uint8 ROLE_JOINER=3
uint8 ROLE_LEAVER=4
uint8 role
uint8 position                 # index in the platoon (leader 0)
string predecessor             # whom the sender follows (empty: none)
string follower                # who follows the sender (empty: none)
uint8 DISTANCE_NORMAL=0
uint8 DISTANCE_CLOSE=1
uint8 DISTANCE_GAP=2
uint8 distance_state
float64 x                      # [m]
float64 y                      # [m]
float64 speed                  # [m/s]
float64 accel                  # [m/s^2]
float64 time_gap               # [s] its desired time gap to its predecessor
float64[] trajectory_t         # [s] absolute simulation time of its planned samples (empty: no trajectory)
float64[] trajectory_speed     # [m/s] planned speed at trajectory_t
