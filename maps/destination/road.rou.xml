<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/destination (coopdrive make-scenario lane-change). slower: 9 m/s in the right lane
     ahead of av1; scenario.yaml event 0 moves it to the left lane at t = 5 s, clearing av1's
     way to its arrival point. -->
<routes>
    <!-- Background cars: no driver imperfection, no own lane changes; each its own desired speed
         (12 m/s +- 1.5 %, drawn from SUMO's seed: speedFactor x the 13.89 m/s limit; SUMO
         raises a draw below the departSpeed to it). -->
    <vType id="stream" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8639,0.0130,0.8380,0.8898)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <vType id="slower" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5" sigma="0" speedFactor="normc(0.6479,0.0324,0.5832,0.7127)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0" color="0,0,1"/>
    <route id="road" edges="E0 E1"/>
    <vehicle id="slower" type="slower" route="road" depart="0" departLane="0" departPos="120.0" departSpeed="desired"/>
</routes>
