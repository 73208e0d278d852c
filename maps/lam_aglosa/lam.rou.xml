<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/lam_aglosa (coopdrive make-scenario lane-change): maps/lam_lane_change's three
     steady cars on the left lane of in_W (L1-L2 too short a gap, L2-L3 the gap to take). -->
<routes>
    <!-- 12 m/s (+- 1.5 %: each car's own desired speed from SUMO's seed, speedFactor x the 13.89 m/s
         limit, raised by SUMO to at least the departSpeed 12), no driver imperfection, no own lane changes. -->
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8639,0.0130,0.8380,0.8898)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <vehicle id="L1" type="steady_left" route="W_E" depart="0" departLane="1" departPos="243.2" departSpeed="12"/>
    <vehicle id="L2" type="steady_left" route="W_E" depart="0" departLane="1" departPos="223.6" departSpeed="12"/>
    <vehicle id="L3" type="steady_left" route="W_E" depart="0" departLane="1" departPos="161.6" departSpeed="12"/>
</routes>
