<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/lam_abort (coopdrive make-scenario lane-change): maps/lam_lane_change's three
     steady cars on the left lane of in_W; scenario.yaml event 0 makes L2, the leader of the
     gap L2-L3 that av1 changes into, brake hard while av1 is changing. -->
<routes>
    <!-- L2, L3: exactly 12 m/s (maxSpeed 12, speedFactor 1, sigma 0), no own lane changes. -->
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="12.0" accel="2.6" decel="4.5"
           sigma="0" speedFactor="1" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <!-- L1: its desired speed drawn from SUMO's seed, 12.0..12.5 m/s (mean 12.25). -->
    <vType id="steady_lead" vClass="passenger" length="4.4" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8819,0.0090,0.8639,0.8999)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <vehicle id="L1" type="steady_lead" route="W_E" depart="0" departLane="1" departPos="243.2" departSpeed="12"/>
    <vehicle id="L2" type="steady_left" route="W_E" depart="0" departLane="1" departPos="223.6" departSpeed="12"/>
    <vehicle id="L3" type="steady_left" route="W_E" depart="0" departLane="1" departPos="161.6" departSpeed="12"/>
</routes>
