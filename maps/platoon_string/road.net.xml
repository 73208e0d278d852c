<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 01:26:16 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1600.00,0.00" origBoundary="0.00,0.00,1600.00,0.00" projParameter="!"/>

    <edge id="e1" from="N0" to="N1" priority="-1">
        <lane id="e1_0" index="0" speed="14.00" length="1600.00" shape="0.00,-1.60 1600.00,-1.60"/>
    </edge>

    <junction id="N0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="N1" type="dead_end" x="1600.00" y="0.00" incLanes="e1_0" intLanes="" shape="1600.00,-3.20 1600.00,0.00"/>

</net>
