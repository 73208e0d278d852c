<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 19:53:47 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="m.nod.xml"/>
        <edge-files value="m.edg.xml"/>
        <connection-files value="m.con.xml"/>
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

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,600.00,200.00" origBoundary="0.00,-200.00,600.00,0.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="13.89" length="8.40" shape="196.00,198.40 198.46,197.90 200.00,196.80 201.54,195.70 204.00,195.20"/>
        <lane id=":J1_0_1" index="1" speed="13.89" length="8.40" shape="196.00,198.40 204.00,198.40"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="7.33" length="11.73" shape="401.60,189.60 401.95,193.45 403.00,196.20 404.75,197.85 407.20,198.40"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="11.49" shape="396.00,195.20 399.50,195.70 401.91,196.80 404.16,197.90 407.20,198.40"/>
        <lane id=":J2_1_1" index="1" speed="13.89" length="11.49" shape="396.00,198.40 407.20,198.40"/>
    </edge>

    <edge id="a" from="W" to="J1" priority="-1">
        <lane id="a_0" index="0" speed="13.89" length="196.00" shape="0.00,198.40 196.00,198.40"/>
    </edge>
    <edge id="b" from="J1" to="J2" priority="-1">
        <lane id="b_0" index="0" speed="13.89" length="192.00" shape="204.00,195.20 396.00,195.20"/>
        <lane id="b_1" index="1" speed="13.89" length="192.00" shape="204.00,198.40 396.00,198.40"/>
    </edge>
    <edge id="c" from="J2" to="E" priority="-1">
        <lane id="c_0" index="0" speed="13.89" length="192.80" shape="407.20,198.40 600.00,198.40"/>
    </edge>
    <edge id="s" from="S" to="J2" priority="-1">
        <lane id="s_0" index="0" speed="13.89" length="189.60" shape="401.60,0.00 401.60,189.60"/>
    </edge>

    <junction id="E" type="dead_end" x="600.00" y="200.00" incLanes="c_0" intLanes="" shape="600.00,196.80 600.00,200.00"/>
    <junction id="J1" type="priority" x="200.00" y="200.00" incLanes="a_0" intLanes=":J1_0_0 :J1_0_1" shape="204.00,200.00 204.00,193.60 200.97,194.43 199.03,195.97 197.79,196.56 196.00,196.80 196.00,200.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J2" type="priority" x="400.00" y="200.00" incLanes="s_0 b_0 b_1" intLanes=":J2_0_0 :J2_1_0 :J2_1_1" shape="407.20,200.00 407.20,196.80 404.98,196.00 404.20,195.00 403.64,193.60 403.31,191.80 403.20,189.60 400.00,189.60 399.56,191.82 399.00,192.60 398.22,193.16 397.22,193.49 396.00,193.60 396.00,200.00">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="100" foes="101" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="S" type="dead_end" x="400.00" y="0.00" incLanes="" intLanes="" shape="400.00,0.00 403.20,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":J1_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="0" toLane="1" via=":J1_0_1" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="0" toLane="0" via=":J2_1_0" dir="s" state="m"/>
    <connection from="b" to="c" fromLane="1" toLane="0" via=":J2_1_1" dir="s" state="M"/>
    <connection from="s" to="c" fromLane="0" toLane="0" via=":J2_0_0" dir="r" state="m"/>

    <connection from=":J1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0" to="c" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1" to="c" fromLane="1" toLane="0" dir="s" state="M"/>

</net>
