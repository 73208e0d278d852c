<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/slow_leader (coopdrive make-scenario lane-change). leader: 7 m/s in the right
     lane, front at 150 m at t = 0. s_*: the left lane full at t = 0 (every 24 m, 12 m/s)
     up to 384 m, l_stream: more entering every 2.0 s until t = 8.0 s; av1 (behind the
     leader) has the left lane beside it free from about t = 44 s on. -->
<routes>
    <!-- Background cars: no driver imperfection, no own lane changes; each its own desired speed
         (12 m/s +- 1.5 %, drawn from SUMO's seed: speedFactor x the 13.89 m/s limit; SUMO
         raises a draw below the departSpeed to it). -->
    <vType id="stream" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8639,0.0130,0.8380,0.8898)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <vType id="slow" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5" sigma="0" speedFactor="normc(0.5040,0.0151,0.4737,0.5342)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0" color="0,0,1"/>
    <route id="road" edges="E0"/>
    <vehicle id="leader" type="slow" route="road" depart="0" departLane="0" departPos="150.0" departSpeed="desired"/>
    <vehicle id="s_00" type="stream" route="road" depart="0" departLane="1" departPos="384.0" departSpeed="12.0"/>
    <vehicle id="s_01" type="stream" route="road" depart="0" departLane="1" departPos="360.0" departSpeed="12.0"/>
    <vehicle id="s_02" type="stream" route="road" depart="0" departLane="1" departPos="336.0" departSpeed="12.0"/>
    <vehicle id="s_03" type="stream" route="road" depart="0" departLane="1" departPos="312.0" departSpeed="12.0"/>
    <vehicle id="s_04" type="stream" route="road" depart="0" departLane="1" departPos="288.0" departSpeed="12.0"/>
    <vehicle id="s_05" type="stream" route="road" depart="0" departLane="1" departPos="264.0" departSpeed="12.0"/>
    <vehicle id="s_06" type="stream" route="road" depart="0" departLane="1" departPos="240.0" departSpeed="12.0"/>
    <vehicle id="s_07" type="stream" route="road" depart="0" departLane="1" departPos="216.0" departSpeed="12.0"/>
    <vehicle id="s_08" type="stream" route="road" depart="0" departLane="1" departPos="192.0" departSpeed="12.0"/>
    <vehicle id="s_09" type="stream" route="road" depart="0" departLane="1" departPos="168.0" departSpeed="12.0"/>
    <vehicle id="s_10" type="stream" route="road" depart="0" departLane="1" departPos="144.0" departSpeed="12.0"/>
    <vehicle id="s_11" type="stream" route="road" depart="0" departLane="1" departPos="120.0" departSpeed="12.0"/>
    <vehicle id="s_12" type="stream" route="road" depart="0" departLane="1" departPos="96.0" departSpeed="12.0"/>
    <vehicle id="s_13" type="stream" route="road" depart="0" departLane="1" departPos="72.0" departSpeed="12.0"/>
    <vehicle id="s_14" type="stream" route="road" depart="0" departLane="1" departPos="48.0" departSpeed="12.0"/>
    <vehicle id="s_15" type="stream" route="road" depart="0" departLane="1" departPos="24.0" departSpeed="12.0"/>
    <vehicle id="s_16" type="stream" route="road" depart="0" departLane="1" departPos="0.0" departSpeed="12.0"/>
    <flow id="l_stream" type="stream" route="road" begin="2.000" end="10.000" period="2.0000" departLane="1" departPos="0" departSpeed="12.0"/>
</routes>
