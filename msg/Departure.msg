# An AV enters the world (sumo_bridge, latched on /<av>/departure): SUMO has
# inserted it, and its plant starts here at header.stamp (docs/scenarios.md
# "Depart and warm-up"). Its other nodes idle until its first vehicle_state.
Header header
float64 s       # [m] its reference point on its route (from the start of the first edge)
float64 speed   # [m/s]
string lane     # the SUMO lane it entered on
