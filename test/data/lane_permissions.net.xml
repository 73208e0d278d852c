<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 21:46:38 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lp.nod.xml"/>
        <edge-files value="lp.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/test/data/lane_permissions.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,0.00" origBoundary="0.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="13.89" length="0.10" shape="200.00,-8.00 200.00,-8.00"/>
        <lane id=":B_0_1" index="1" speed="13.89" length="0.10" shape="200.00,-4.80 200.00,-4.80"/>
        <lane id=":B_0_2" index="2" allow="bus" speed="13.89" length="0.10" shape="200.00,-1.60 200.00,-1.60"/>
    </edge>

    <edge id="E0" from="A" to="B" priority="-1">
        <lane id="E0_0" index="0" speed="13.89" length="200.00" shape="0.00,-8.00 200.00,-8.00" changeLeft="authority"/>
        <lane id="E0_1" index="1" speed="13.89" length="200.00" shape="0.00,-4.80 200.00,-4.80" changeRight="emergency bus"/>
        <lane id="E0_2" index="2" allow="bus" speed="13.89" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="E1" from="B" to="C" priority="-1">
        <lane id="E1_0" index="0" speed="13.89" length="200.00" shape="200.00,-8.00 400.00,-8.00"/>
        <lane id="E1_1" index="1" speed="13.89" length="200.00" shape="200.00,-4.80 400.00,-4.80"/>
        <lane id="E1_2" index="2" allow="bus" speed="13.89" length="200.00" shape="200.00,-1.60 400.00,-1.60"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="B" type="priority" x="200.00" y="0.00" incLanes="E0_0 E0_1 E0_2" intLanes=":B_0_0 :B_0_1 :B_0_2" shape="200.00,0.00 200.00,-9.60 200.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="400.00" y="0.00" incLanes="E1_0 E1_1 E1_2" intLanes="" shape="400.00,-9.60 400.00,0.00"/>

    <connection from="E0" to="E1" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>
    <connection from="E0" to="E1" fromLane="1" toLane="1" via=":B_0_1" dir="s" state="M"/>
    <connection from="E0" to="E1" fromLane="2" toLane="2" via=":B_0_2" dir="s" state="M"/>

    <connection from=":B_0" to="E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_0" to="E1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
