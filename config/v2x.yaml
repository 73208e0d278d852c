# V2X over UDP on loopback (docs/v2x_wire_format.md).
# The run's port block (src/nodes/v2x_ports.hpp) starts at port_base + the
# launch arg v2x_port_offset: +0 the v2x_channel, +1 the RSU, +2+i the AV with
# index i in scenario.yaml's avs list. Runs side by side need offsets at least
# 2 + (number of AVs) apart.
port_base: 47100         # [-] UDP port on 127.0.0.1
poll_period: 0.05        # [s] wall time: v2x_channel and v2x_interface block on their sockets and wake after this without a datagram (to see a shutdown, a frame that never came)
step_frame_wait: 1.0     # [s] wall time a step waits for a frame its end frame announced before it goes on without it (counted lost)
cam_rate: 10.0           # [Hz] simulation time: an AV's v2x_interface sends its latest CAM at most this often (> 0)
cam:                     # when an AV generates a CAM (ETSI EN 302 637-2; v2x::CamTrigger; docs/v2x_wire_format.md)
  heading_deg: 4.0       # [deg] the heading changed by more than this since the last CAM (> 0)
  position_m: 4.0        # [m] ... or the position by more than this (> 0)
  speed_mps: 0.5         # [m/s] ... or the speed by more than this (> 0)
  min_interval_s: 0.1    # [s] at least this between CAMs; while platooning a CAM every this (10 Hz) (> 0)
  max_interval_s: 1.0    # [s] at most this between CAMs (>= min_interval_s)
platoon_rate: 10.0       # [Hz] ... and its latest platoon message (> 0; D3.3 3.1.3.3: 10 Hz)
green_horizon: 180.0     # [s] the RSU looks this far ahead for green windows
arrival_delay: 1.5       # [s] AGLOSA speeds aim this long after green starts
prediction_tolerance: 2.0  # [s] an actuated phase's past duration counts toward the confidence within this of the likely one
channel:                 # the radio between AVs and from the RSU (v2x_channel node, v2x::ChannelParams); lossless by default
  range: 300.0           # [m] V2V: an AV hears another within this distance (> 0)
  rsu_range: 0.0         # [m] the RSU reaches AVs within this of its signals; <= 0: every AV of the run
  latency: 0.0           # [s] simulation time from sending to delivery (>= 0)
  jitter: 0.0            # [s] the delay varies uniformly by +- this, never delivered before sent (>= 0)
  loss: 0.0              # [0, 1] probability a receiver in range misses a datagram (seeded: the run's seed)
  # Faults (off by default; seeded; each per delivery). docs/faults.md.
  duplicate: 0.0         # [0, 1] probability a delivery arrives twice
  duplicate_delay: 0.05  # [s] the copy this much later (>= 0)
  reorder: 0.0           # [0, 1] probability a delivery is held back reorder_delay (later ones overtake it)
  reorder_delay: 0.2     # [s] (> 0)
  corrupt: 0.0           # [0, 1] probability one random bit of a delivery is flipped (the CRC drops it)
  spoof: none            # [-] a spoofing sender in range forging from each RSU GLOSA datagram:
                         #     none | green_while_red | red_over | lam_blocked | future_stamp (unsigned) |
                         #     unknown_certificate | av_ticket_spatem | av_ticket_lam | replay |
                         #     rsu_key_green_while_red (signed: docs/security.md)
max_future_skew: 2.0     # [s] v2x_interface drops a message stamped later than its clock + this (counted as
                         #     future_stamp). Not less: in a loaded lockstep run at 12x real time a receiver's
                         #     /clock lags the sender's by up to ~0.6 s (0.5 s dropped 12-48 genuine GLOSA per run)
security:                # signed messages (ETSI TS 103 097 on IEEE 1609.2, docs/security.md)
  enabled: true          # [-] the RSU and the AVs sign what they send; v2x_interface verifies what it receives and
                         #     drops what fails (counted by reason in v2x_<av>.json); false: nothing signed or verified
  certificate_interval: 1.0  # [s] a station's ticket in full this often (and on its first message), else its HashedId8
  max_age: 2.0           # [s] a message's generation time within this of the receiver's clock (TS 103 097: 2 s)
  replay_window: 10.0    # [s] genuine messages remembered: the same signed message again is a replay (>= 2 max_age)
  validity_hours: 48     # [h] the run's certificates (coopdrive_pki), from an hour before simulation time 0
its:                     # the ETSI messages on the wire (docs/v2x_wire_format.md "ETSI ITS messages")
  rsu_station_id: 1000   # [-] the RSU's ItsPduHeader.stationID and GN_ADDR MID (0..2147483647)
  av_station_id_base: 2000  # [-] the AVs' stationIDs: this + the AV's index in scenario.yaml's avs (not the RSU's)
  mapem_interval: 1.0    # [s] simulation time between a signal's MAPEMs (> 0); SPATEM and LAM at infrastructure.broadcast_rate
  utc_second_of_hour_at_zero: 0.0  # [s] simulation time 0 on UTC: this second of the first hour of a year (TimeMark, MinuteOfTheYear); a multiple of 0.1
  origin_latitude: 44.4949   # [degree] WGS84 of the net's x/y (0, 0): the local tangent plane of a net without a
  origin_longitude: 11.3426  # [degree]   PROJ projection (map::LocalTangentPlane); every node of the run uses it
  match:                 # the AV matching a MAPEM's lanes to its map by geometry (world::matchMapem)
    max_mean_distance: 1.0   # [m] a lane's nodes from the map lane, after the fit
    max_end_distance: 3.0    # [m] its first node from the map lane's stop line / start
    max_heading: 20.0        # [deg] its first segment against the map lane's direction there
    ambiguity_margin: 0.3    # [m] a second map lane within this of the best: ambiguous, not used
    search_radius: 250.0     # [m] map lanes with an end this close to the reference point
    max_rotation: 10.0       # [deg] the RSU frame's rotation the fit searches
    max_shift: 6.0           # [m] ... and its shift
    fit_iterations: 8        # [-] closest-point iterations
