# Shared by every node that builds the AV's route from the scenario (map::HdMap::route).
route_resolution: 1.0   # [m] resampling of the lane centre line
route_smoothing: 8      # [-] [1 2 1]/4 smoothing passes of the resampled points (maps/lane_add_junction: test/integration/lane_add.test)
republish_period: 0.5   # [s] wall time: a waiting node offers its last message again
