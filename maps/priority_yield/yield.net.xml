<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 20:39:21 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="yield.nod.xml"/>
        <edge-files value="yield.edg.xml"/>
    </input>

    <output>
        <output-file value="yield.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,300.00" convBoundary="0.00,0.00,800.00,300.00" origBoundary="0.00,-300.00,800.00,0.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="6.51" length="9.03" shape="401.60,292.80 401.95,295.25 403.00,297.00 404.75,298.05 407.20,298.40"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.89" length="11.20" shape="396.00,298.40 407.20,298.40"/>
    </edge>

    <edge id="main_in" from="W" to="J" priority="3">
        <lane id="main_in_0" index="0" speed="13.89" length="396.00" shape="0.00,298.40 396.00,298.40"/>
    </edge>
    <edge id="main_out" from="J" to="E" priority="3">
        <lane id="main_out_0" index="0" speed="13.89" length="392.80" shape="407.20,298.40 800.00,298.40"/>
    </edge>
    <edge id="side_in" from="S" to="J" priority="1">
        <lane id="side_in_0" index="0" speed="13.89" length="292.80" shape="401.60,0.00 401.60,292.80"/>
    </edge>

    <junction id="E" type="dead_end" x="800.00" y="300.00" incLanes="main_out_0" intLanes="" shape="800.00,296.80 800.00,300.00"/>
    <junction id="J" type="priority" x="400.00" y="300.00" incLanes="side_in_0 main_in_0" intLanes=":J_0_0 :J_1_0" shape="407.20,300.00 407.20,296.80 404.98,296.36 404.20,295.80 403.64,295.02 403.31,294.02 403.20,292.80 400.00,292.80 399.56,295.02 399.00,295.80 398.22,296.36 397.22,296.69 396.00,296.80 396.00,300.00">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="S" type="dead_end" x="400.00" y="0.00" incLanes="" intLanes="" shape="400.00,0.00 403.20,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="300.00" incLanes="" intLanes="" shape="0.00,300.00 0.00,296.80"/>

    <connection from="main_in" to="main_out" fromLane="0" toLane="0" via=":J_1_0" dir="s" state="M"/>
    <connection from="side_in" to="main_out" fromLane="0" toLane="0" via=":J_0_0" dir="r" state="m"/>

    <connection from=":J_0" to="main_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_1" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
