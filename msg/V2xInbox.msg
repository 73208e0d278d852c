# What v2x_channel released to this AV at step t, decoded by its v2x_interface
# (docs/architecture.md §2.3): the DMM and the tactical decision join it by
# stamp, so a decision at t reads the same V2X whatever the processes' timing.
Header header              # stamp: the step t [s]
GlosaAdvice[] glosa        # in delivery order
LaneAdvice[] lam
Cam[] cam
PlatoonMessage[] platoon
uint32 datagrams           # datagrams released (dropped ones by the decoder included)
