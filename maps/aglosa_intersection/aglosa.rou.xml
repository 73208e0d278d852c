<?xml version="1.0" encoding="UTF-8"?>
<!-- Mixed background traffic at the AGLOSA intersection (the AV, av1, comes from scenario.yaml).
     Random demand drawn from SUMO's seed: each flow inserts with probability p per second
     (p = 1 / the mean headway [s]: the rates of the former fixed periods 15, 10, 9, 25, 20 s),
     each vehicle its own speedFactor (SUMO's default normc(1, 0.1, 0.2, 2)) and sigma. Flows
     sorted by begin (SUMO ignores a flow out of order). in_S: "south" on lane 0, "south_left" on
     lane 1 (on one lane a left turner inserted up to 0.6 s late behind a straight car). -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" decel="4.5" sigma="0.5"/>
    <!-- Stays in the left lane of in_W: the ego's lane (0) ahead of it is kept free of queues. -->
    <vType id="car_left" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" decel="4.5" sigma="0.5"
           lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <vType id="truck" vClass="truck" length="9.0" width="2.4" maxSpeed="12.0" accel="1.2" decel="4.0" sigma="0.3"/>
    <route id="W_E" edges="in_W out_E"/>
    <route id="E_W" edges="in_E out_W"/>
    <route id="S_N" edges="in_S out_N"/>
    <route id="N_S" edges="in_N out_S"/>
    <route id="S_W" edges="in_S out_W"/>
    <flow id="w_left_lane" type="car_left" route="W_E" begin="0" end="150" probability="0.0667" departLane="1" departSpeed="max"/>
    <flow id="east" type="car" route="E_W" begin="0" end="150" probability="0.1000" departLane="random" departSpeed="max"/>
    <flow id="south" type="car" route="S_N" begin="0" end="150" probability="0.1111" departLane="0" departSpeed="max"/>
    <flow id="south_left" type="car" route="S_W" begin="3" end="150" probability="0.0400" departLane="1" departSpeed="max"/>
    <flow id="north" type="truck" route="N_S" begin="5" end="150" probability="0.0500" departLane="0" departSpeed="max"/>
</routes>
