# One raw V2X datagram as received (a rosbag of these replays through the same decoder).
Header header                  # stamp: reception (simulation time)
string source                  # sender address:port
uint8[] data
