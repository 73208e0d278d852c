# The tactical decision's reformulation of the OCP (D3.3 3.1.3).
Header header
float64 desired_speed    # [m/s] v_des of eq. 13
string speed_source      # which candidate won: speed_limit | headway | lateral_comfort | ...
float64 speed_limit      # [m/s] candidate values, 0 = no candidate
float64 headway_speed    # [m/s]
float64 comfort_speed    # [m/s]
string reference_lane    # SUMO lane id the OCP follows
float64 aglosa_speed     # [m/s] the AGLOSA zone's advised speed, 0 = none
float64 stop_speed       # [m/s] the stop-point profile's speed, 0 = no stop point
float64 stop_s           # [m] hard stop point on the reference path (the planner's s bound), <= 0 = none
