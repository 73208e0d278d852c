# Shared by every node that builds the AV's route from the scenario (map::HdMap::route).
route_resolution: 2.0   # [m] resampling of the lane centre line
route_smoothing: 3      # [-] [1 2 1]/4 smoothing passes of the resampled points
republish_period: 0.5   # [s] wall time: a waiting node offers its last message again
