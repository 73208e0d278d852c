<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 02:54:30 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="track.nod.xml"/>
        <edge-files value="track.edg.xml"/>
        <tllogic-files value="track.tll.xml"/>
    </input>

    <output>
        <output-file value="track.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1000.00,0.00" origBoundary="0.00,0.00,1000.00,0.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="0.10" shape="850.00,-1.60 850.00,-1.60"/>
    </edge>

    <edge id="in" from="W" to="J" priority="-1">
        <lane id="in_0" index="0" speed="13.89" length="850.00" shape="0.00,-1.60 850.00,-1.60"/>
    </edge>
    <edge id="out" from="J" to="E" priority="-1">
        <lane id="out_0" index="0" speed="13.89" length="150.00" shape="850.00,-1.60 1000.00,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="40" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="32" state="r"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="1000.00" y="0.00" incLanes="out_0" intLanes="" shape="1000.00,-3.20 1000.00,0.00"/>
    <junction id="J" type="traffic_light" x="850.00" y="0.00" incLanes="in_0" intLanes=":J_0_0" shape="850.00,0.00 850.00,-3.20 850.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>

    <connection from="in" to="out" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="s" state="O"/>

    <connection from=":J_0" to="out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
