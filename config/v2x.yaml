# V2X over UDP on loopback (docs/v2x_wire_format.md).
av_ports:                # [-] each AV's v2x_interface listens on 127.0.0.1:<port>
  av1: 47101
  av2: 47102
  av3: 47103
poll_period: 0.002       # [s] wall time between socket polls of v2x_interface
green_horizon: 180.0     # [s] the RSU looks this far ahead for green windows
arrival_delay: 1.5       # [s] AGLOSA speeds aim this long after green starts
prediction_tolerance: 2.0  # [s] an actuated phase's past duration counts toward the confidence within this of the likely one
