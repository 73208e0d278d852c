<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/lam_abort (scripts/make_lane_change_scenarios.py): maps/lam_lane_change's three
     steady cars on the left lane of in_W; scenario.yaml event 0 makes L2, the leader of the
     gap L2-L3 that av1 changes into, brake hard while av1 is changing. -->
<routes>
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="12.0" accel="2.6" decel="4.5"
           sigma="0" speedFactor="1" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <vehicle id="L1" type="steady_left" route="W_E" depart="0" departLane="1" departPos="241.6" departSpeed="12"/>
    <vehicle id="L2" type="steady_left" route="W_E" depart="0" departLane="1" departPos="223.6" departSpeed="12"/>
    <vehicle id="L3" type="steady_left" route="W_E" depart="0" departLane="1" departPos="161.6" departSpeed="12"/>
</routes>
