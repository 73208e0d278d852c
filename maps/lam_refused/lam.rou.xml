<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/lam_refused (coopdrive make-scenario lane-change): the left lane of in_W is a dense
     steady stream (front to front 20 m at 12 m/s = 15.6 m bumper gaps, 1.3 s) for the whole
     run: d_* on the lane at t = 0 (0..540 m), d_stream entering every 1.667 s. At J1's red
     (until t = 57 s) they queue, still without a gap. -->
<routes>
    <!-- 12 m/s (+- 0.5 %: each car's own desired speed from SUMO's seed, speedFactor x the 13.89 m/s
         limit, raised by SUMO to at least the departSpeed 12), no driver imperfection, no own lane changes. -->
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.8639,0.0043,0.8553,0.8726)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <vehicle id="d_00" type="steady_left" route="W_E" depart="0" departLane="1" departPos="540.0" departSpeed="12.0"/>
    <vehicle id="d_01" type="steady_left" route="W_E" depart="0" departLane="1" departPos="520.0" departSpeed="12.0"/>
    <vehicle id="d_02" type="steady_left" route="W_E" depart="0" departLane="1" departPos="500.0" departSpeed="12.0"/>
    <vehicle id="d_03" type="steady_left" route="W_E" depart="0" departLane="1" departPos="480.0" departSpeed="12.0"/>
    <vehicle id="d_04" type="steady_left" route="W_E" depart="0" departLane="1" departPos="460.0" departSpeed="12.0"/>
    <vehicle id="d_05" type="steady_left" route="W_E" depart="0" departLane="1" departPos="440.0" departSpeed="12.0"/>
    <vehicle id="d_06" type="steady_left" route="W_E" depart="0" departLane="1" departPos="420.0" departSpeed="12.0"/>
    <vehicle id="d_07" type="steady_left" route="W_E" depart="0" departLane="1" departPos="400.0" departSpeed="12.0"/>
    <vehicle id="d_08" type="steady_left" route="W_E" depart="0" departLane="1" departPos="380.0" departSpeed="12.0"/>
    <vehicle id="d_09" type="steady_left" route="W_E" depart="0" departLane="1" departPos="360.0" departSpeed="12.0"/>
    <vehicle id="d_10" type="steady_left" route="W_E" depart="0" departLane="1" departPos="340.0" departSpeed="12.0"/>
    <vehicle id="d_11" type="steady_left" route="W_E" depart="0" departLane="1" departPos="320.0" departSpeed="12.0"/>
    <vehicle id="d_12" type="steady_left" route="W_E" depart="0" departLane="1" departPos="300.0" departSpeed="12.0"/>
    <vehicle id="d_13" type="steady_left" route="W_E" depart="0" departLane="1" departPos="280.0" departSpeed="12.0"/>
    <vehicle id="d_14" type="steady_left" route="W_E" depart="0" departLane="1" departPos="260.0" departSpeed="12.0"/>
    <vehicle id="d_15" type="steady_left" route="W_E" depart="0" departLane="1" departPos="240.0" departSpeed="12.0"/>
    <vehicle id="d_16" type="steady_left" route="W_E" depart="0" departLane="1" departPos="220.0" departSpeed="12.0"/>
    <vehicle id="d_17" type="steady_left" route="W_E" depart="0" departLane="1" departPos="200.0" departSpeed="12.0"/>
    <vehicle id="d_18" type="steady_left" route="W_E" depart="0" departLane="1" departPos="180.0" departSpeed="12.0"/>
    <vehicle id="d_19" type="steady_left" route="W_E" depart="0" departLane="1" departPos="160.0" departSpeed="12.0"/>
    <vehicle id="d_20" type="steady_left" route="W_E" depart="0" departLane="1" departPos="140.0" departSpeed="12.0"/>
    <vehicle id="d_21" type="steady_left" route="W_E" depart="0" departLane="1" departPos="120.0" departSpeed="12.0"/>
    <vehicle id="d_22" type="steady_left" route="W_E" depart="0" departLane="1" departPos="100.0" departSpeed="12.0"/>
    <vehicle id="d_23" type="steady_left" route="W_E" depart="0" departLane="1" departPos="80.0" departSpeed="12.0"/>
    <vehicle id="d_24" type="steady_left" route="W_E" depart="0" departLane="1" departPos="60.0" departSpeed="12.0"/>
    <vehicle id="d_25" type="steady_left" route="W_E" depart="0" departLane="1" departPos="40.0" departSpeed="12.0"/>
    <vehicle id="d_26" type="steady_left" route="W_E" depart="0" departLane="1" departPos="20.0" departSpeed="12.0"/>
    <vehicle id="d_27" type="steady_left" route="W_E" depart="0" departLane="1" departPos="0.0" departSpeed="12.0"/>
    <flow id="d_stream" type="steady_left" route="W_E" begin="1.667" end="100.000" period="1.6667" departLane="1" departPos="0" departSpeed="max"/>
</routes>
