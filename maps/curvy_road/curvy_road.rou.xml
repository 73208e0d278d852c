<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic of maps/curvy_road. The automated vehicle (av1) is not here:
     coopdrive inserts it from scenario.yaml. -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="16.0" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="slow" vClass="passenger" length="4.8" width="1.9" maxSpeed="9.0" accel="1.5" decel="4.0" sigma="0.2" color="0,0,1"/>
    <route id="forward" edges="E0 E1 E2"/>
    <route id="backward" edges="-E2 -E1 -E0"/>
    <!-- A slower vehicle ahead of av1 in its lane: av1 must keep its time headway. -->
    <vehicle id="slow_ahead" type="slow" route="forward" depart="0" departLane="0" departPos="60" departSpeed="8.0"/>
    <!-- Traffic on the left lane, and oncoming traffic: random, drawn from SUMO's seed (insertion
         probability per second = 1 / the mean headway of 12 s and 8 s; each car its own
         speedFactor, SUMO's default normc(1, 0.1, 0.2, 2), and sigma 0.5). -->
    <flow id="left_lane" type="car" route="forward" begin="0" end="120" probability="0.0833" departLane="1" departPos="0" departSpeed="max"/>
    <flow id="oncoming" type="car" route="backward" begin="0" end="120" probability="0.1250" departLane="random" departSpeed="max"/>
</routes>
