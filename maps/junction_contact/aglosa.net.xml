<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 01:48:30 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="aglosa.nod.xml"/>
        <edge-files value="aglosa.edg.xml"/>
    </input>

    <output>
        <output-file value="aglosa.net.xml"/>
    </output>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="700.00,400.00" convBoundary="0.00,0.00,1200.00,800.00" origBoundary="-700.00,-400.00,500.00,400.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" shape="695.20,410.40 694.85,407.95 693.80,406.20 692.05,405.15 689.60,404.80"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="20.80" shape="695.20,410.40 695.20,389.60"/>
        <lane id=":J1_1_1" index="1" speed="13.89" length="20.80" shape="698.40,410.40 698.40,389.60"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="9.26" length="5.01" shape="698.40,410.40 699.11,405.44"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="9.26" length="14.34" shape="699.11,405.44 699.15,405.15 701.40,401.40 705.15,399.15 710.40,398.40"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="6.51" length="9.03" shape="710.40,404.80 707.95,405.15 706.20,406.20 705.15,407.95 704.80,410.40"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="13.89" length="20.80" shape="710.40,404.80 689.60,404.80"/>
        <lane id=":J1_5_1" index="1" speed="13.89" length="20.80" shape="710.40,401.60 689.60,401.60"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="9.26" length="5.01" shape="710.40,401.60 705.44,400.89"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="9.26" length="14.34" shape="705.44,400.89 705.15,400.85 701.40,398.60 699.15,394.85 698.40,389.60"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="6.51" length="9.03" shape="704.80,389.60 705.15,392.05 706.20,393.80 707.95,394.85 710.40,395.20"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="13.89" length="20.80" shape="704.80,389.60 704.80,410.40"/>
        <lane id=":J1_9_1" index="1" speed="13.89" length="20.80" shape="701.60,389.60 701.60,410.40"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="9.26" length="5.01" shape="701.60,389.60 700.89,394.56"/>
    </edge>
    <edge id=":J1_18" function="internal">
        <lane id=":J1_18_0" index="0" speed="9.26" length="14.34" shape="700.89,394.56 700.85,394.85 698.60,398.60 694.85,400.85 689.60,401.60"/>
    </edge>
    <edge id=":J1_12" function="internal">
        <lane id=":J1_12_0" index="0" speed="6.51" length="9.03" shape="689.60,395.20 692.05,394.85 693.80,393.80 694.85,392.05 695.20,389.60"/>
    </edge>
    <edge id=":J1_13" function="internal">
        <lane id=":J1_13_0" index="0" speed="13.89" length="20.80" shape="689.60,395.20 710.40,395.20"/>
        <lane id=":J1_13_1" index="1" speed="13.89" length="20.80" shape="689.60,398.40 710.40,398.40"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="9.26" length="5.01" shape="689.60,398.40 694.56,399.11"/>
    </edge>
    <edge id=":J1_19" function="internal">
        <lane id=":J1_19_0" index="0" speed="9.26" length="14.34" shape="694.56,399.11 694.85,399.15 698.60,401.40 700.85,405.15 701.60,410.40"/>
    </edge>

    <edge id="in_E" from="E" to="J1" priority="-1">
        <lane id="in_E_0" index="0" speed="13.89" length="489.60" shape="1200.00,404.80 710.40,404.80"/>
        <lane id="in_E_1" index="1" speed="13.89" length="489.60" shape="1200.00,401.60 710.40,401.60"/>
    </edge>
    <edge id="in_N" from="N" to="J1" priority="-1">
        <lane id="in_N_0" index="0" speed="13.89" length="389.60" shape="695.20,800.00 695.20,410.40"/>
        <lane id="in_N_1" index="1" speed="13.89" length="389.60" shape="698.40,800.00 698.40,410.40"/>
    </edge>
    <edge id="in_S" from="S" to="J1" priority="-1">
        <lane id="in_S_0" index="0" speed="13.89" length="389.60" shape="704.80,0.00 704.80,389.60"/>
        <lane id="in_S_1" index="1" speed="13.89" length="389.60" shape="701.60,0.00 701.60,389.60"/>
    </edge>
    <edge id="in_W" from="W" to="J1" priority="-1">
        <lane id="in_W_0" index="0" speed="13.89" length="689.60" shape="0.00,395.20 689.60,395.20"/>
        <lane id="in_W_1" index="1" speed="13.89" length="689.60" shape="0.00,398.40 689.60,398.40"/>
    </edge>
    <edge id="out_E" from="J1" to="E" priority="-1">
        <lane id="out_E_0" index="0" speed="13.89" length="489.60" shape="710.40,395.20 1200.00,395.20"/>
        <lane id="out_E_1" index="1" speed="13.89" length="489.60" shape="710.40,398.40 1200.00,398.40"/>
    </edge>
    <edge id="out_N" from="J1" to="N" priority="-1">
        <lane id="out_N_0" index="0" speed="13.89" length="389.60" shape="704.80,410.40 704.80,800.00"/>
        <lane id="out_N_1" index="1" speed="13.89" length="389.60" shape="701.60,410.40 701.60,800.00"/>
    </edge>
    <edge id="out_S" from="J1" to="S" priority="-1">
        <lane id="out_S_0" index="0" speed="13.89" length="389.60" shape="695.20,389.60 695.20,0.00"/>
        <lane id="out_S_1" index="1" speed="13.89" length="389.60" shape="698.40,389.60 698.40,0.00"/>
    </edge>
    <edge id="out_W" from="J1" to="W" priority="-1">
        <lane id="out_W_0" index="0" speed="13.89" length="689.60" shape="689.60,404.80 0.00,404.80"/>
        <lane id="out_W_1" index="1" speed="13.89" length="689.60" shape="689.60,401.60 0.00,401.60"/>
    </edge>

    <tlLogic id="J1" type="static" programID="0" offset="12">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="1200.00" y="400.00" incLanes="out_E_0 out_E_1" intLanes="" shape="1200.00,400.00 1200.00,393.60 1200.00,400.00"/>
    <junction id="J1" type="traffic_light" x="700.00" y="400.00" incLanes="in_N_0 in_N_1 in_E_0 in_E_1 in_S_0 in_S_1 in_W_0 in_W_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_16_0 :J1_4_0 :J1_5_0 :J1_5_1 :J1_17_0 :J1_8_0 :J1_9_0 :J1_9_1 :J1_18_0 :J1_12_0 :J1_13_0 :J1_13_1 :J1_19_0" shape="693.60,410.40 706.40,410.40 706.84,408.18 707.40,407.40 708.18,406.84 709.18,406.51 710.40,406.40 710.40,393.60 708.18,393.16 707.40,392.60 706.84,391.82 706.51,390.82 706.40,389.60 693.60,389.60 693.16,391.82 692.60,392.60 691.82,393.16 690.82,393.49 689.60,393.60 689.60,406.40 691.82,406.84 692.60,407.40 693.16,408.18 693.49,409.18">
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
    <junction id="N" type="dead_end" x="700.00" y="800.00" incLanes="out_N_0 out_N_1" intLanes="" shape="700.00,800.00 706.40,800.00 700.00,800.00"/>
    <junction id="S" type="dead_end" x="700.00" y="0.00" incLanes="out_S_0 out_S_1" intLanes="" shape="700.00,0.00 693.60,0.00 700.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="400.00" incLanes="out_W_0 out_W_1" intLanes="" shape="0.00,400.00 0.00,406.40 0.00,400.00"/>

    <junction id=":J1_16_0" type="internal" x="699.11" y="405.44" incLanes=":J1_3_0 in_S_0 in_S_1" intLanes=":J1_5_0 :J1_5_1 :J1_7_0 :J1_8_0 :J1_9_0 :J1_9_1 :J1_13_0 :J1_13_1 :J1_15_0"/>
    <junction id=":J1_17_0" type="internal" x="705.44" y="400.89" incLanes=":J1_7_0 in_W_0 in_W_1" intLanes=":J1_1_0 :J1_1_1 :J1_3_0 :J1_9_0 :J1_9_1 :J1_11_0 :J1_12_0 :J1_13_0 :J1_13_1"/>
    <junction id=":J1_18_0" type="internal" x="700.89" y="394.56" incLanes=":J1_11_0 in_N_0 in_N_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_5_0 :J1_5_1 :J1_7_0 :J1_13_0 :J1_13_1 :J1_15_0"/>
    <junction id=":J1_19_0" type="internal" x="694.56" y="399.11" incLanes=":J1_15_0 in_E_0 in_E_1" intLanes=":J1_1_0 :J1_1_1 :J1_3_0 :J1_4_0 :J1_5_0 :J1_5_1 :J1_9_0 :J1_9_1 :J1_11_0"/>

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
