<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/static_obstacle (coopdrive make-scenario lane-change). broken_down: a car standing
     in the right lane with its front at 250 m (the scenario.yaml event keeps it there);
     s_*: the left lane already full at t = 0 (every 24 m, 12 m/s), l_stream: more of them
     entering every 2.0 s until t = 68 s; the last passes the obstacle at t = 88.8 s, then
     the left lane is free. av1 comes from scenario.yaml. -->
<routes>
    <!-- Background cars: no driver imperfection, no own lane changes; each its own desired speed
         (12 m/s +- 0.3 %, drawn from SUMO's seed: speedFactor x the 13.89 m/s limit; SUMO
         raises a draw below the departSpeed to it). -->
    <vType id="stream" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8639,0.0026,0.8587,0.8691)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <vType id="broken" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.9" accel="2.6" decel="4.5" sigma="0" speedFactor="1" lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0" color="1,1,0"/>
    <route id="road" edges="E0"/>
    <vehicle id="broken_down" type="broken" route="road" depart="0" departLane="0" departPos="250.0" departSpeed="0"/>
    <vehicle id="s_00" type="stream" route="road" depart="0" departLane="1" departPos="672.0" departSpeed="12.0"/>
    <vehicle id="s_01" type="stream" route="road" depart="0" departLane="1" departPos="648.0" departSpeed="12.0"/>
    <vehicle id="s_02" type="stream" route="road" depart="0" departLane="1" departPos="624.0" departSpeed="12.0"/>
    <vehicle id="s_03" type="stream" route="road" depart="0" departLane="1" departPos="600.0" departSpeed="12.0"/>
    <vehicle id="s_04" type="stream" route="road" depart="0" departLane="1" departPos="576.0" departSpeed="12.0"/>
    <vehicle id="s_05" type="stream" route="road" depart="0" departLane="1" departPos="552.0" departSpeed="12.0"/>
    <vehicle id="s_06" type="stream" route="road" depart="0" departLane="1" departPos="528.0" departSpeed="12.0"/>
    <vehicle id="s_07" type="stream" route="road" depart="0" departLane="1" departPos="504.0" departSpeed="12.0"/>
    <vehicle id="s_08" type="stream" route="road" depart="0" departLane="1" departPos="480.0" departSpeed="12.0"/>
    <vehicle id="s_09" type="stream" route="road" depart="0" departLane="1" departPos="456.0" departSpeed="12.0"/>
    <vehicle id="s_10" type="stream" route="road" depart="0" departLane="1" departPos="432.0" departSpeed="12.0"/>
    <vehicle id="s_11" type="stream" route="road" depart="0" departLane="1" departPos="408.0" departSpeed="12.0"/>
    <vehicle id="s_12" type="stream" route="road" depart="0" departLane="1" departPos="384.0" departSpeed="12.0"/>
    <vehicle id="s_13" type="stream" route="road" depart="0" departLane="1" departPos="360.0" departSpeed="12.0"/>
    <vehicle id="s_14" type="stream" route="road" depart="0" departLane="1" departPos="336.0" departSpeed="12.0"/>
    <vehicle id="s_15" type="stream" route="road" depart="0" departLane="1" departPos="312.0" departSpeed="12.0"/>
    <vehicle id="s_16" type="stream" route="road" depart="0" departLane="1" departPos="288.0" departSpeed="12.0"/>
    <vehicle id="s_17" type="stream" route="road" depart="0" departLane="1" departPos="264.0" departSpeed="12.0"/>
    <vehicle id="s_18" type="stream" route="road" depart="0" departLane="1" departPos="240.0" departSpeed="12.0"/>
    <vehicle id="s_19" type="stream" route="road" depart="0" departLane="1" departPos="216.0" departSpeed="12.0"/>
    <vehicle id="s_20" type="stream" route="road" depart="0" departLane="1" departPos="192.0" departSpeed="12.0"/>
    <vehicle id="s_21" type="stream" route="road" depart="0" departLane="1" departPos="168.0" departSpeed="12.0"/>
    <vehicle id="s_22" type="stream" route="road" depart="0" departLane="1" departPos="144.0" departSpeed="12.0"/>
    <vehicle id="s_23" type="stream" route="road" depart="0" departLane="1" departPos="120.0" departSpeed="12.0"/>
    <vehicle id="s_24" type="stream" route="road" depart="0" departLane="1" departPos="96.0" departSpeed="12.0"/>
    <vehicle id="s_25" type="stream" route="road" depart="0" departLane="1" departPos="72.0" departSpeed="12.0"/>
    <vehicle id="s_26" type="stream" route="road" depart="0" departLane="1" departPos="48.0" departSpeed="12.0"/>
    <vehicle id="s_27" type="stream" route="road" depart="0" departLane="1" departPos="24.0" departSpeed="12.0"/>
    <vehicle id="s_28" type="stream" route="road" depart="0" departLane="1" departPos="0.0" departSpeed="12.0"/>
    <flow id="l_stream" type="stream" route="road" begin="2.000" end="70.000" period="2.0000" departLane="1" departPos="0" departSpeed="12.0"/>
</routes>
