# GLOSA / AGLOSA advice for one ingress lane (decoded from V2X).
Header header                  # stamp: sending time (simulation)
string intersection_id
string ingress_lane
string[] egress_lanes
uint8 PHASE_UNKNOWN=0
uint8 PHASE_RED=1
uint8 PHASE_AMBER=2
uint8 PHASE_GREEN=3
uint8 phase
float64 min_end_time           # [s] simulation time
float64 likely_end_time        # [s]
float64 stop_line_x            # [m] map frame
float64 stop_line_y            # [m]
coopdrive/GlosaZone[] zones
