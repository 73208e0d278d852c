# The platoon logic's state for one AV (include/coopdrive/platoon/platoon.hpp), each cycle.
Header header                  # stamp: simulation time
uint8 NOT_IN_PLATOON=0
uint8 FORMING=1
uint8 IN_PLATOON=2
uint8 LEAVING=3
uint8 platooning
uint8 CAM_ONLY=0
uint8 PLATOON_NO_TRAJECTORY=1
uint8 PLATOON_WITH_TRAJECTORY=2
uint8 message
uint8 NORMAL=0
uint8 CLOSE=1
uint8 GAP=2
uint8 distance
uint8 ROLE_NONE=0
uint8 ROLE_LEADER=1
uint8 ROLE_FOLLOWER=2
uint8 ROLE_JOINER=3
uint8 ROLE_LEAVER=4
uint8 role
string platoon_id              # the leader's id, empty = none
uint8 position                 # leader 0
string predecessor             # empty = none
string follower                # empty = none
string[] members               # leader first
float64 headway_target         # [s] time headway to the predecessor the tactical keeps
float64 time_headway           # [s] measured to the predecessor (NaN: none)
float64 speed                  # [m/s] platoon speed candidate, 0 = none
bool predecessor_fresh         # its platoon message within message_timeout
bool used_trajectory           # the feed-forward came from its planned trajectory
bool capable                   # broadcast in the CAM
bool desire                    # broadcast in the CAM
string last_transition
