# One entry of the DMM's object threat list (D3.3 3.2.1): an object in the
# ego's path whose time to collision or distance is below its threshold.
uint8 REASON_TTC=1        # bit: ttc below dmm.yaml threat_ttc
uint8 REASON_DISTANCE=2   # bit: gap below dmm.yaml threat_distance + threat_time_gap * ego speed
string id
float64 distance          # [m] bumper gap along the path
float64 ttc               # [s] time to collision, < 0 = not closing
bool joining              # on a lane that joins the path ahead (not in the ego lane)
uint8 reasons             # REASON_* bits
