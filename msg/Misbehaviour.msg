# A received message the AV found implausible, with the certificate that signed it (issue 22,
# docs/security.md): a GLOSA advice contradicting the light the AV sees, although the light has
# shown its phase since before the advice was generated. A signature proves who sent it, not
# that it is true.
Header header                  # stamp: when found (simulation)
string reason                  # phase: another phase than the light's | red_over: a red's latest end past while red
string signer                  # "<name> <HashedId8 hex>" of the ticket that signed it ("": unsigned)
float64 message_stamp          # [s] its generation time (simulation)
string intersection_id
string ingress_lane
uint8 advised_phase            # GlosaAdvice.PHASE_*
uint8 seen_phase
