Header header
string sender_id
string platoon_id
uint8 role                     # 0 none, 1 leader, 2 follower, 3 joiner, 4 leaver
uint8 position
float64 x                      # [m]
float64 y                      # [m]
float64 speed                  # [m/s]
float64 accel                  # [m/s^2]
float64 time_gap               # [s]
