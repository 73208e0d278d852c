<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 01:26:16 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="urban.nod.xml"/>
        <edge-files value="urban.edg.xml"/>
    </input>

    <output>
        <output-file value="urban.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,1600.00,400.00" origBoundary="0.00,-200.00,1600.00,200.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="13.89" length="14.40" shape="398.40,204.00 398.40,189.60"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="6.51" length="9.03" shape="398.40,204.00 398.75,201.55 399.80,199.80 401.55,198.75 404.00,198.40"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="6.51" length="9.03" shape="392.80,195.20 395.25,194.85 397.00,193.80 398.05,192.05 398.40,189.60"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="13.89" length="11.20" shape="392.80,195.20 404.00,195.20"/>
        <lane id=":J1_3_1" index="1" speed="13.89" length="11.20" shape="392.80,198.40 404.00,198.40"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="13.89" length="14.40" shape="798.40,204.00 798.40,189.60"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="6.51" length="9.03" shape="798.40,204.00 798.75,201.55 799.80,199.80 801.55,198.75 804.00,198.40"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="6.51" length="9.03" shape="792.80,195.20 795.25,194.85 797.00,193.80 798.05,192.05 798.40,189.60"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="13.89" length="11.20" shape="792.80,195.20 804.00,195.20"/>
        <lane id=":J2_3_1" index="1" speed="13.89" length="11.20" shape="792.80,198.40 804.00,198.40"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="6.51" length="9.03" shape="1192.80,195.20 1195.25,194.85 1197.00,193.80 1198.05,192.05 1198.40,189.60"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="13.89" length="11.20" shape="1192.80,195.20 1204.00,195.20"/>
        <lane id=":J3_1_1" index="1" speed="13.89" length="11.20" shape="1192.80,198.40 1204.00,198.40"/>
    </edge>

    <edge id="a" from="W" to="J1" priority="-1">
        <lane id="a_0" index="0" speed="13.89" length="392.80" shape="0.00,195.20 392.80,195.20"/>
        <lane id="a_1" index="1" speed="13.89" length="392.80" shape="0.00,198.40 392.80,198.40"/>
    </edge>
    <edge id="b" from="J1" to="J2" priority="-1">
        <lane id="b_0" index="0" speed="13.89" length="388.80" shape="404.00,195.20 792.80,195.20"/>
        <lane id="b_1" index="1" speed="13.89" length="388.80" shape="404.00,198.40 792.80,198.40"/>
    </edge>
    <edge id="c" from="J2" to="J3" priority="-1">
        <lane id="c_0" index="0" speed="13.89" length="388.80" shape="804.00,195.20 1192.80,195.20"/>
        <lane id="c_1" index="1" speed="13.89" length="388.80" shape="804.00,198.40 1192.80,198.40"/>
    </edge>
    <edge id="d" from="J3" to="E" priority="-1">
        <lane id="d_0" index="0" speed="13.89" length="396.00" shape="1204.00,195.20 1600.00,195.20"/>
        <lane id="d_1" index="1" speed="13.89" length="396.00" shape="1204.00,198.40 1600.00,198.40"/>
    </edge>
    <edge id="s1in" from="N1" to="J1" priority="-1">
        <lane id="s1in_0" index="0" speed="13.89" length="196.00" shape="398.40,400.00 398.40,204.00"/>
    </edge>
    <edge id="s1out" from="J1" to="S1" priority="-1">
        <lane id="s1out_0" index="0" speed="13.89" length="189.60" shape="398.40,189.60 398.40,0.00"/>
    </edge>
    <edge id="s2in" from="N2" to="J2" priority="-1">
        <lane id="s2in_0" index="0" speed="13.89" length="196.00" shape="798.40,400.00 798.40,204.00"/>
    </edge>
    <edge id="s2out" from="J2" to="S2" priority="-1">
        <lane id="s2out_0" index="0" speed="13.89" length="189.60" shape="798.40,189.60 798.40,0.00"/>
    </edge>
    <edge id="s3out" from="J3" to="S3" priority="-1">
        <lane id="s3out_0" index="0" speed="13.89" length="189.60" shape="1198.40,189.60 1198.40,0.00"/>
    </edge>

    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrr"/>
        <phase duration="3"  state="yyrrr"/>
        <phase duration="42" state="rrGGG"/>
        <phase duration="3"  state="rryyy"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrr"/>
        <phase duration="3"  state="yyrrr"/>
        <phase duration="42" state="rrGGG"/>
        <phase duration="3"  state="rryyy"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="1600.00" y="200.00" incLanes="d_0 d_1" intLanes="" shape="1600.00,193.60 1600.00,200.00"/>
    <junction id="J1" type="traffic_light" x="400.00" y="200.00" incLanes="s1in_0 a_0 a_1" intLanes=":J1_0_0 :J1_1_0 :J1_2_0 :J1_3_0 :J1_3_1" shape="396.80,204.00 400.00,204.00 400.44,201.78 401.00,201.00 401.78,200.44 402.78,200.11 404.00,200.00 404.00,193.60 401.78,193.16 401.00,192.60 400.44,191.82 400.11,190.82 400.00,189.60 396.80,189.60 396.36,191.82 395.80,192.60 395.02,193.16 394.02,193.49 392.80,193.60 392.80,200.00 395.02,200.44 395.80,201.00 396.36,201.78 396.69,202.78">
        <request index="0" response="11100" foes="11100" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="800.00" y="200.00" incLanes="s2in_0 b_0 b_1" intLanes=":J2_0_0 :J2_1_0 :J2_2_0 :J2_3_0 :J2_3_1" shape="796.80,204.00 800.00,204.00 800.44,201.78 801.00,201.00 801.78,200.44 802.78,200.11 804.00,200.00 804.00,193.60 801.78,193.16 801.00,192.60 800.44,191.82 800.11,190.82 800.00,189.60 796.80,189.60 796.36,191.82 795.80,192.60 795.02,193.16 794.02,193.49 792.80,193.60 792.80,200.00 795.02,200.44 795.80,201.00 796.36,201.78 796.69,202.78">
        <request index="0" response="11100" foes="11100" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="J3" type="priority" x="1200.00" y="200.00" incLanes="c_0 c_1" intLanes=":J3_0_0 :J3_1_0 :J3_1_1" shape="1204.00,200.00 1204.00,193.60 1201.78,193.16 1201.00,192.60 1200.44,191.82 1200.11,190.82 1200.00,189.60 1196.80,189.60 1196.36,191.82 1195.80,192.60 1195.02,193.16 1194.02,193.49 1192.80,193.60 1192.80,200.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="N1" type="dead_end" x="400.00" y="400.00" incLanes="" intLanes="" shape="400.00,400.00 396.80,400.00"/>
    <junction id="N2" type="dead_end" x="800.00" y="400.00" incLanes="" intLanes="" shape="800.00,400.00 796.80,400.00"/>
    <junction id="S1" type="dead_end" x="400.00" y="0.00" incLanes="s1out_0" intLanes="" shape="396.80,0.00 400.00,0.00"/>
    <junction id="S2" type="dead_end" x="800.00" y="0.00" incLanes="s2out_0" intLanes="" shape="796.80,0.00 800.00,0.00"/>
    <junction id="S3" type="dead_end" x="1200.00" y="0.00" incLanes="s3out_0" intLanes="" shape="1196.80,0.00 1200.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,193.60"/>

    <connection from="a" to="s1out" fromLane="0" toLane="0" via=":J1_2_0" tl="J1" linkIndex="2" dir="r" state="O"/>
    <connection from="a" to="b" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="s" state="O"/>
    <connection from="a" to="b" fromLane="1" toLane="1" via=":J1_3_1" tl="J1" linkIndex="4" dir="s" state="O"/>
    <connection from="b" to="s2out" fromLane="0" toLane="0" via=":J2_2_0" tl="J2" linkIndex="2" dir="r" state="O"/>
    <connection from="b" to="c" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="s" state="O"/>
    <connection from="b" to="c" fromLane="1" toLane="1" via=":J2_3_1" tl="J2" linkIndex="4" dir="s" state="O"/>
    <connection from="c" to="s3out" fromLane="0" toLane="0" via=":J3_0_0" dir="r" state="M"/>
    <connection from="c" to="d" fromLane="0" toLane="0" via=":J3_1_0" dir="s" state="M"/>
    <connection from="c" to="d" fromLane="1" toLane="1" via=":J3_1_1" dir="s" state="M"/>
    <connection from="s1in" to="s1out" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="s" state="o"/>
    <connection from="s1in" to="b" fromLane="0" toLane="1" via=":J1_1_0" tl="J1" linkIndex="1" dir="l" state="o"/>
    <connection from="s2in" to="s2out" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="s" state="o"/>
    <connection from="s2in" to="c" fromLane="0" toLane="1" via=":J2_1_0" tl="J2" linkIndex="1" dir="l" state="o"/>

    <connection from=":J1_0" to="s1out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="b" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_2" to="s1out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_3" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0" to="s2out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1" to="c" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_2" to="s2out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_3" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3" to="c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0" to="s3out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_1" to="d" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1" to="d" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
