<?xml version="1.0" encoding="UTF-8"?>
<!-- D3.3 fig. 11: three cars on the left lane of in_W at a steady 12 m/s that
     never change lanes (sigma 0). Each draws its own desired speed from SUMO's seed,
     speedFactor x the 13.89 m/s limit = 12 m/s +- 1.5 %, raised by SUMO to at least the
     departSpeed 12 m/s: 12.0..12.36 m/s. One seed always gives the same run, other
     seeds other gaps. The AV, av1, comes from scenario.yaml on the
     right lane at 189.6 m. Between L1 and L2 there is a 19.6 m (centre to centre) gap:
     too short for the ego with its headways (L1 at 243.2 m, 15.2 m bumper gap: the
     least SUMO's insertion check takes at 12 m/s; at 241.6 m it inserted L2 and L3
     0.1 s late); L2-L3 is 62 m, the ego is beside it when the LAM arrives. The same
     three cars are in lam_abort and lam_aglosa (coopdrive make-scenario lane-change). -->
<routes>
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8639,0.0130,0.8380,0.8898)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <vehicle id="L1" type="steady_left" route="W_E" depart="0" departLane="1" departPos="243.2" departSpeed="12"/>
    <vehicle id="L2" type="steady_left" route="W_E" depart="0" departLane="1" departPos="223.6" departSpeed="12"/>
    <vehicle id="L3" type="steady_left" route="W_E" depart="0" departLane="1" departPos="161.6" departSpeed="12"/>
</routes>
