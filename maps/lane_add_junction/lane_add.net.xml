<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22 03:26:14 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lane_add.nod.xml"/>
        <edge-files value="lane_add.edg.xml"/>
        <connection-files value="lane_add.con.xml"/>
    </input>

    <output>
        <output-file value="lane_add.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,500.00,0.00" origBoundary="0.00,0.00,500.00,0.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="8.21" shape="246.00,-1.60 248.40,-1.85 250.00,-2.40 251.60,-2.95 254.00,-3.20"/>
        <lane id=":J_0_1" index="1" speed="13.89" length="8.21" shape="246.00,1.60 248.40,1.35 250.00,0.80 251.60,0.25 254.00,0.00"/>
    </edge>

    <edge id="in" from="W" to="J" priority="2" spreadType="center">
        <lane id="in_0" index="0" speed="13.89" length="246.00" shape="0.00,-1.60 246.00,-1.60"/>
        <lane id="in_1" index="1" speed="13.89" length="246.00" shape="0.00,1.60 246.00,1.60"/>
    </edge>
    <edge id="out" from="J" to="E" priority="2" spreadType="center">
        <lane id="out_0" index="0" speed="13.89" length="246.00" shape="254.00,-3.20 500.00,-3.20"/>
        <lane id="out_1" index="1" speed="13.89" length="246.00" shape="254.00,0.00 500.00,0.00"/>
        <lane id="out_2" index="2" speed="13.89" length="246.00" shape="254.00,3.20 500.00,3.20"/>
    </edge>

    <junction id="E" type="dead_end" x="500.00" y="0.00" incLanes="out_0 out_1 out_2" intLanes="" shape="500.00,-4.80 500.00,4.80"/>
    <junction id="J" type="priority" x="250.00" y="0.00" incLanes="in_0 in_1" intLanes=":J_0_0 :J_0_1" shape="254.00,4.80 254.00,-4.80 251.02,-4.39 248.98,-3.61 247.73,-3.32 246.00,-3.20 246.00,3.20 248.98,3.61 251.02,4.39 252.27,4.68" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,3.20 0.00,-3.20"/>

    <connection from="in" to="out" fromLane="0" toLane="0" via=":J_0_0" dir="s" state="M"/>
    <connection from="in" to="out" fromLane="1" toLane="1" via=":J_0_1" dir="s" state="M"/>

    <connection from=":J_0" to="out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_0" to="out" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
