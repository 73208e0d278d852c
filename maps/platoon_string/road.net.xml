<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 00:31:04 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="road.nod.xml"/>
        <edge-files value="road.edg.xml"/>
    </input>

    <output>
        <output-file value="road.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2400.00,0.00" origBoundary="0.00,0.00,2400.00,0.00" projParameter="!"/>

    <edge id=":N1_0" function="internal">
        <lane id=":N1_0_0" index="0" speed="11.00" length="0.10" shape="1400.00,-4.80 1400.00,-4.80"/>
        <lane id=":N1_0_1" index="1" speed="11.00" length="0.10" shape="1400.00,-1.60 1400.00,-1.60"/>
    </edge>

    <edge id="e1" from="N0" to="N1" priority="-1">
        <lane id="e1_0" index="0" speed="14.00" length="1400.00" shape="0.00,-4.80 1400.00,-4.80"/>
        <lane id="e1_1" index="1" speed="14.00" length="1400.00" shape="0.00,-1.60 1400.00,-1.60"/>
    </edge>
    <edge id="e2" from="N1" to="N2" priority="-1">
        <lane id="e2_0" index="0" speed="8.00" length="1000.00" shape="1400.00,-4.80 2400.00,-4.80"/>
        <lane id="e2_1" index="1" speed="8.00" length="1000.00" shape="1400.00,-1.60 2400.00,-1.60"/>
    </edge>

    <junction id="N0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="N1" type="priority" x="1400.00" y="0.00" incLanes="e1_0 e1_1" intLanes=":N1_0_0 :N1_0_1" shape="1400.00,0.00 1400.00,-6.40 1400.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N2" type="dead_end" x="2400.00" y="0.00" incLanes="e2_0 e2_1" intLanes="" shape="2400.00,-6.40 2400.00,0.00"/>

    <connection from="e1" to="e2" fromLane="0" toLane="0" via=":N1_0_0" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="1" toLane="1" via=":N1_0_1" dir="s" state="M"/>

    <connection from=":N1_0" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N1_0" to="e2" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
