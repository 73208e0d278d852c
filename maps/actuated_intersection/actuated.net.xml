<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 20:01:11 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="actuated.nod.xml"/>
        <edge-files value="actuated.edg.xml"/>
    </input>

    <output>
        <output-file value="actuated.net.xml"/>
    </output>

    <tls_building>
        <tls.green.time value="20"/>
        <tls.allred.time value="2"/>
        <tls.default-type value="actuated"/>
        <tls.min-dur value="5"/>
        <tls.max-dur value="40"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="520.00,450.00" convBoundary="0.00,0.00,1000.00,900.00" origBoundary="-520.00,-450.00,480.00,450.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" shape="515.20,460.40 514.85,457.95 513.80,456.20 512.05,455.15 509.60,454.80"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="20.80" shape="515.20,460.40 515.20,439.60"/>
        <lane id=":J1_1_1" index="1" speed="13.89" length="20.80" shape="518.40,460.40 518.40,439.60"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="9.26" length="5.01" shape="518.40,460.40 519.11,455.44"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="9.26" length="14.34" shape="519.11,455.44 519.15,455.15 521.40,451.40 525.15,449.15 530.40,448.40"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="6.51" length="9.03" shape="530.40,454.80 527.95,455.15 526.20,456.20 525.15,457.95 524.80,460.40"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="13.89" length="20.80" shape="530.40,454.80 509.60,454.80"/>
        <lane id=":J1_5_1" index="1" speed="13.89" length="20.80" shape="530.40,451.60 509.60,451.60"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="9.26" length="5.01" shape="530.40,451.60 525.44,450.89"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="9.26" length="14.34" shape="525.44,450.89 525.15,450.85 521.40,448.60 519.15,444.85 518.40,439.60"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="6.51" length="9.03" shape="524.80,439.60 525.15,442.05 526.20,443.80 527.95,444.85 530.40,445.20"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="13.89" length="20.80" shape="524.80,439.60 524.80,460.40"/>
        <lane id=":J1_9_1" index="1" speed="13.89" length="20.80" shape="521.60,439.60 521.60,460.40"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="9.26" length="5.01" shape="521.60,439.60 520.89,444.56"/>
    </edge>
    <edge id=":J1_18" function="internal">
        <lane id=":J1_18_0" index="0" speed="9.26" length="14.34" shape="520.89,444.56 520.85,444.85 518.60,448.60 514.85,450.85 509.60,451.60"/>
    </edge>
    <edge id=":J1_12" function="internal">
        <lane id=":J1_12_0" index="0" speed="6.51" length="9.03" shape="509.60,445.20 512.05,444.85 513.80,443.80 514.85,442.05 515.20,439.60"/>
    </edge>
    <edge id=":J1_13" function="internal">
        <lane id=":J1_13_0" index="0" speed="13.89" length="20.80" shape="509.60,445.20 530.40,445.20"/>
        <lane id=":J1_13_1" index="1" speed="13.89" length="20.80" shape="509.60,448.40 530.40,448.40"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="9.26" length="5.01" shape="509.60,448.40 514.56,449.11"/>
    </edge>
    <edge id=":J1_19" function="internal">
        <lane id=":J1_19_0" index="0" speed="9.26" length="14.34" shape="514.56,449.11 514.85,449.15 518.60,451.40 520.85,455.15 521.60,460.40"/>
    </edge>

    <edge id="in_E" from="E" to="J1" priority="-1">
        <lane id="in_E_0" index="0" speed="13.89" length="469.60" shape="1000.00,454.80 530.40,454.80"/>
        <lane id="in_E_1" index="1" speed="13.89" length="469.60" shape="1000.00,451.60 530.40,451.60"/>
    </edge>
    <edge id="in_N" from="N" to="J1" priority="-1">
        <lane id="in_N_0" index="0" speed="13.89" length="439.60" shape="515.20,900.00 515.20,460.40"/>
        <lane id="in_N_1" index="1" speed="13.89" length="439.60" shape="518.40,900.00 518.40,460.40"/>
    </edge>
    <edge id="in_S" from="S" to="J1" priority="-1">
        <lane id="in_S_0" index="0" speed="13.89" length="439.60" shape="524.80,0.00 524.80,439.60"/>
        <lane id="in_S_1" index="1" speed="13.89" length="439.60" shape="521.60,0.00 521.60,439.60"/>
    </edge>
    <edge id="in_W" from="W" to="J1" priority="-1">
        <lane id="in_W_0" index="0" speed="13.89" length="509.60" shape="0.00,445.20 509.60,445.20"/>
        <lane id="in_W_1" index="1" speed="13.89" length="509.60" shape="0.00,448.40 509.60,448.40"/>
    </edge>
    <edge id="out_E" from="J1" to="E" priority="-1">
        <lane id="out_E_0" index="0" speed="13.89" length="469.60" shape="530.40,445.20 1000.00,445.20"/>
        <lane id="out_E_1" index="1" speed="13.89" length="469.60" shape="530.40,448.40 1000.00,448.40"/>
    </edge>
    <edge id="out_N" from="J1" to="N" priority="-1">
        <lane id="out_N_0" index="0" speed="13.89" length="439.60" shape="524.80,460.40 524.80,900.00"/>
        <lane id="out_N_1" index="1" speed="13.89" length="439.60" shape="521.60,460.40 521.60,900.00"/>
    </edge>
    <edge id="out_S" from="J1" to="S" priority="-1">
        <lane id="out_S_0" index="0" speed="13.89" length="439.60" shape="515.20,439.60 515.20,0.00"/>
        <lane id="out_S_1" index="1" speed="13.89" length="439.60" shape="518.40,439.60 518.40,0.00"/>
    </edge>
    <edge id="out_W" from="J1" to="W" priority="-1">
        <lane id="out_W_0" index="0" speed="13.89" length="509.60" shape="509.60,454.80 0.00,454.80"/>
        <lane id="out_W_1" index="1" speed="13.89" length="509.60" shape="509.60,451.60 0.00,451.60"/>
    </edge>

    <tlLogic id="J1" type="actuated" programID="0" offset="0">
        <phase duration="20" state="GGGgrrrrGGGgrrrr" minDur="5" maxDur="40"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="40"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="1000.00" y="450.00" incLanes="out_E_0 out_E_1" intLanes="" shape="1000.00,450.00 1000.00,443.60 1000.00,450.00"/>
    <junction id="J1" type="traffic_light" x="520.00" y="450.00" incLanes="in_N_0 in_N_1 in_E_0 in_E_1 in_S_0 in_S_1 in_W_0 in_W_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_16_0 :J1_4_0 :J1_5_0 :J1_5_1 :J1_17_0 :J1_8_0 :J1_9_0 :J1_9_1 :J1_18_0 :J1_12_0 :J1_13_0 :J1_13_1 :J1_19_0" shape="513.60,460.40 526.40,460.40 526.84,458.18 527.40,457.40 528.18,456.84 529.18,456.51 530.40,456.40 530.40,443.60 528.18,443.16 527.40,442.60 526.84,441.82 526.51,440.82 526.40,439.60 513.60,439.60 513.16,441.82 512.60,442.60 511.82,443.16 510.82,443.49 509.60,443.60 509.60,456.40 511.82,456.84 512.60,457.40 513.16,458.18 513.49,459.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="N" type="dead_end" x="520.00" y="900.00" incLanes="out_N_0 out_N_1" intLanes="" shape="520.00,900.00 526.40,900.00 520.00,900.00"/>
    <junction id="S" type="dead_end" x="520.00" y="0.00" incLanes="out_S_0 out_S_1" intLanes="" shape="520.00,0.00 513.60,0.00 520.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="450.00" incLanes="out_W_0 out_W_1" intLanes="" shape="0.00,450.00 0.00,456.40 0.00,450.00"/>

    <junction id=":J1_16_0" type="internal" x="519.11" y="455.44" incLanes=":J1_3_0 in_S_0 in_S_1" intLanes=":J1_5_0 :J1_5_1 :J1_7_0 :J1_8_0 :J1_9_0 :J1_9_1 :J1_13_0 :J1_13_1 :J1_15_0"/>
    <junction id=":J1_17_0" type="internal" x="525.44" y="450.89" incLanes=":J1_7_0 in_W_0 in_W_1" intLanes=":J1_1_0 :J1_1_1 :J1_3_0 :J1_9_0 :J1_9_1 :J1_11_0 :J1_12_0 :J1_13_0 :J1_13_1"/>
    <junction id=":J1_18_0" type="internal" x="520.89" y="444.56" incLanes=":J1_11_0 in_N_0 in_N_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_5_0 :J1_5_1 :J1_7_0 :J1_13_0 :J1_13_1 :J1_15_0"/>
    <junction id=":J1_19_0" type="internal" x="514.56" y="449.11" incLanes=":J1_15_0 in_E_0 in_E_1" intLanes=":J1_1_0 :J1_1_1 :J1_3_0 :J1_4_0 :J1_5_0 :J1_5_1 :J1_9_0 :J1_9_1 :J1_11_0"/>

    <connection from="in_E" to="out_N" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="r" state="o"/>
    <connection from="in_E" to="out_W" fromLane="0" toLane="0" via=":J1_5_0" tl="J1" linkIndex="5" dir="s" state="o"/>
    <connection from="in_E" to="out_W" fromLane="1" toLane="1" via=":J1_5_1" tl="J1" linkIndex="6" dir="s" state="o"/>
    <connection from="in_E" to="out_S" fromLane="1" toLane="1" via=":J1_7_0" tl="J1" linkIndex="7" dir="l" state="o"/>
    <connection from="in_N" to="out_W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="O"/>
    <connection from="in_N" to="out_S" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="O"/>
    <connection from="in_N" to="out_S" fromLane="1" toLane="1" via=":J1_1_1" tl="J1" linkIndex="2" dir="s" state="O"/>
    <connection from="in_N" to="out_E" fromLane="1" toLane="1" via=":J1_3_0" tl="J1" linkIndex="3" dir="l" state="o"/>
    <connection from="in_S" to="out_E" fromLane="0" toLane="0" via=":J1_8_0" tl="J1" linkIndex="8" dir="r" state="O"/>
    <connection from="in_S" to="out_N" fromLane="0" toLane="0" via=":J1_9_0" tl="J1" linkIndex="9" dir="s" state="O"/>
    <connection from="in_S" to="out_N" fromLane="1" toLane="1" via=":J1_9_1" tl="J1" linkIndex="10" dir="s" state="O"/>
    <connection from="in_S" to="out_W" fromLane="1" toLane="1" via=":J1_11_0" tl="J1" linkIndex="11" dir="l" state="o"/>
    <connection from="in_W" to="out_S" fromLane="0" toLane="0" via=":J1_12_0" tl="J1" linkIndex="12" dir="r" state="o"/>
    <connection from="in_W" to="out_E" fromLane="0" toLane="0" via=":J1_13_0" tl="J1" linkIndex="13" dir="s" state="o"/>
    <connection from="in_W" to="out_E" fromLane="1" toLane="1" via=":J1_13_1" tl="J1" linkIndex="14" dir="s" state="o"/>
    <connection from="in_W" to="out_N" fromLane="1" toLane="1" via=":J1_15_0" tl="J1" linkIndex="15" dir="l" state="o"/>

    <connection from=":J1_0" to="out_W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="out_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="out_S" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3" to="out_E" fromLane="0" toLane="1" via=":J1_16_0" dir="l" state="m"/>
    <connection from=":J1_16" to="out_E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_4" to="out_N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_5" to="out_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5" to="out_W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_7" to="out_S" fromLane="0" toLane="1" via=":J1_17_0" dir="l" state="m"/>
    <connection from=":J1_17" to="out_S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_8" to="out_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_9" to="out_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_9" to="out_N" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_11" to="out_W" fromLane="0" toLane="1" via=":J1_18_0" dir="l" state="m"/>
    <connection from=":J1_18" to="out_W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_12" to="out_S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_13" to="out_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_13" to="out_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_15" to="out_N" fromLane="0" toLane="1" via=":J1_19_0" dir="l" state="m"/>
    <connection from=":J1_19" to="out_N" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
