<?xml version="1.0" encoding="UTF-8"?>
<!-- maps/junction_contact: a car standing at J1's stop line on in_S (held there by a scripted
     stop from t = 0) is driven into av1 inside the junction by a scripted `reckless` event
     (SUMO speed mode 0: no right of way, no red light, no safe speed) while av1 crosses on
     green. Some background traffic on the other approaches. -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="car_left" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" decel="4.5" sigma="0.5"
           lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <route id="W_E" edges="in_W out_E"/>
    <route id="E_W" edges="in_E out_W"/>
    <route id="S_N" edges="in_S out_N"/>
    <vehicle id="rusher" type="car" route="S_N" depart="0" departLane="0" departPos="388.6" departSpeed="0"/>
    <flow id="w_left_lane" type="car_left" route="W_E" begin="0" end="150" probability="0.0667" departLane="1" departSpeed="max"/>
    <flow id="east" type="car" route="E_W" begin="0" end="150" probability="0.1000" departLane="random" departSpeed="max"/>
</routes>
