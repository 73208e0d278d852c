<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/platoon_urban (coopdrive make-scenario platoon). merger: on the left lane of a at
     11 m at t = 0, keeps 50 km/h beside the platoon; scenario.yaml's events make it blink
     right, then change into the right lane (it turns right at J2). cross_*: side-road traffic
     at J1 / J2 in their green, random (insertion probability 1/6 per second, drawn from
     SUMO's seed). av1 / av2 come from scenario.yaml. -->
<routes>
    <vType id="merger" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="1" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0" color="1,0.5,0"/>
    <!-- Side-road cars: each its own desired speed from SUMO's seed, 0.85..1 x the limit. -->
    <vType id="cross" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.95,0.05,0.85,1.0)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="merger_route" edges="a b s2out"/>
    <route id="cross1" edges="s1in s1out"/>
    <route id="cross2" edges="s2in s2out"/>
    <vehicle id="merger" type="merger" route="merger_route" depart="0" departLane="1" departPos="11.0" departSpeed="13.89"/>
    <flow id="cross_J2" type="cross" route="cross2" begin="2" end="38" probability="0.1667" departSpeed="max"/>
    <flow id="cross_J1" type="cross" route="cross1" begin="62" end="88" probability="0.1667" departSpeed="max"/>
</routes>
