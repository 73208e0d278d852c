# Lane Advice Message (decoded from V2X).
Header header
string intersection_id
string ingress_lane
string target_lane
float64 trigger_distance       # [m] upstream of the stop line
float64 threshold_distance     # [m]
