# What the tactical decision gives its v2x_interface to send in step t (one
# message per cycle, so the interface knows when the step's sending is done).
Header header              # stamp: the step t [s]
Cam[] cam                  # the AV's CAM candidate, 0 or 1 (the generation rule picks which go out)
PlatoonMessage[] platoon   # its platoon message while forming, in or leaving a platoon (0 or 1)
bool platooning            # platoon_status is FORMING / IN_PLATOON / LEAVING: CAMs at the platoon rate
