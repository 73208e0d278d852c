<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/platoon_string: the pace car ahead of av1 (no own
     lane changes, sigma 0); scenario.yaml's event slows it from 14 to 8 m/s at t = 50 s.
     Its desired speed is drawn from SUMO's seed: the limit x normc(0.98, 0.01, 0.96, 1), at most
     its maxSpeed 14 m/s (13.44..14.00 m/s). -->
<routes>
    <vType id="pace" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.00" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.98,0.01,0.96,1.0)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0" color="1,0.5,0"/>
    <route id="road" edges="e1"/>
    <vehicle id="pace" type="pace" route="road" depart="0" departLane="0" departPos="185.0" departSpeed="desired"/>
</routes>
