<?xml version="1.0" encoding="UTF-8"?>
<!-- D3.3 fig. 11: three cars on the left lane of in_W at a steady 12 m/s that
     never change lanes (sigma 0: the run is reproducible). The AV, av1, comes
     from scenario.yaml on the right lane at 189.6 m. Between L1 and L2 there is
     an 18 m (centre to centre) gap: too short for the ego with its headways;
     L2-L3 is 62 m, the ego is beside it when the LAM arrives. -->
<routes>
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="12.0" accel="2.6" decel="4.5"
           sigma="0" speedFactor="1" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <vehicle id="L1" type="steady_left" route="W_E" depart="0" departLane="1" departPos="241.6" departSpeed="12"/>
    <vehicle id="L2" type="steady_left" route="W_E" depart="0" departLane="1" departPos="223.6" departSpeed="12"/>
    <vehicle id="L3" type="steady_left" route="W_E" depart="0" departLane="1" departPos="161.6" departSpeed="12"/>
</routes>
