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
# SPaT timing of the ingress lane's signal state (ETSI TS 103 301 / SAE J2735):
float64 min_end_time           # [s] simulation time: the state lasts at least until then
float64 likely_end_time        # [s] its most likely end
float64 max_end_time           # [s] it ends at the latest then
float64 confidence             # [0..1] of likely_end_time (1: fixed-time program)
float64 stop_line_x            # [m] map frame
float64 stop_line_y            # [m]
coopdrive/GlosaZone[] zones
string signer                  # the certificate that signed it: "<name> <HashedId8 hex>" ("": unsigned, security off)
