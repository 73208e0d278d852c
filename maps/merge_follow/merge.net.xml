<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 20:15:02 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="merge.nod.xml"/>
        <edge-files value="merge.edg.xml"/>
        <connection-files value="merge.con.xml"/>
    </input>

    <output>
        <output-file value="merge.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,850.00,0.00" origBoundary="0.00,0.00,850.00,0.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" disallow="delivery" speed="13.89" length="8.40" shape="246.00,-1.60 248.46,-2.10 250.00,-3.20 251.54,-4.30 254.00,-4.80"/>
        <lane id=":J1_0_1" index="1" speed="13.89" length="8.40" shape="246.00,-1.60 254.00,-1.60"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" disallow="delivery" speed="13.89" length="8.40" shape="496.00,-4.80 498.46,-4.30 500.00,-3.20 501.54,-2.10 504.00,-1.60"/>
        <lane id=":J2_0_1" index="1" speed="13.89" length="8.40" shape="496.00,-1.60 504.00,-1.60"/>
    </edge>

    <edge id="a" from="W" to="J1" priority="-1">
        <lane id="a_0" index="0" speed="13.89" length="246.00" shape="0.00,-1.60 246.00,-1.60"/>
    </edge>
    <edge id="b" from="J1" to="J2" priority="-1">
        <lane id="b_0" index="0" disallow="delivery" speed="13.89" length="242.00" shape="254.00,-4.80 496.00,-4.80"/>
        <lane id="b_1" index="1" speed="13.89" length="242.00" shape="254.00,-1.60 496.00,-1.60"/>
    </edge>
    <edge id="c" from="J2" to="E" priority="-1">
        <lane id="c_0" index="0" speed="13.89" length="346.00" shape="504.00,-1.60 850.00,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="850.00" y="0.00" incLanes="c_0" intLanes="" shape="850.00,-3.20 850.00,0.00"/>
    <junction id="J1" type="priority" x="250.00" y="0.00" incLanes="a_0" intLanes=":J1_0_0 :J1_0_1" shape="254.00,0.00 254.00,-6.40 250.97,-5.57 249.03,-4.03 247.79,-3.44 246.00,-3.20 246.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J2" type="priority" x="500.00" y="0.00" incLanes="b_0 b_1" intLanes=":J2_0_0 :J2_0_1" shape="504.00,0.00 504.00,-3.20 500.97,-4.03 499.03,-5.57 497.79,-6.16 496.00,-6.40 496.00,0.00">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":J1_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="0" toLane="1" via=":J1_0_1" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="0" toLane="0" via=":J2_0_0" dir="s" state="m"/>
    <connection from="b" to="c" fromLane="1" toLane="0" keepClear="0" via=":J2_0_1" dir="s" state="M"/>

    <connection from=":J1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0" to="c" fromLane="1" toLane="0" dir="s" state="M"/>

</net>
