<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="300.00,300.00" convBoundary="0.00,0.00,600.00,300.00" origBoundary="-300.00,-300.00,300.00,0.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="14.40" shape="307.20,304.80 292.80,304.80"/>
        <lane id=":C_0_1" index="1" speed="13.89" length="14.40" shape="307.20,301.60 292.80,301.60"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="8.67" length="3.71" shape="307.20,301.60 303.56,300.89"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="8.67" length="13.14" shape="303.56,300.89 303.35,300.85 300.60,298.60 298.95,294.85 298.40,289.60"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="6.51" length="9.03" shape="301.60,289.60 301.95,292.05 303.00,293.80 304.75,294.85 307.20,295.20"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="8.67" length="16.85" shape="301.60,289.60 301.05,294.85 299.40,298.60 296.65,300.85 292.80,301.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="6.51" length="9.03" shape="292.80,295.20 295.25,294.85 297.00,293.80 298.05,292.05 298.40,289.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="13.89" length="14.40" shape="292.80,295.20 307.20,295.20"/>
        <lane id=":C_6_1" index="1" speed="13.89" length="14.40" shape="292.80,298.40 307.20,298.40"/>
    </edge>

    <edge id="CE" from="C" to="E" priority="-1">
        <lane id="CE_0" index="0" speed="13.89" length="292.80" shape="307.20,295.20 600.00,295.20"/>
        <lane id="CE_1" index="1" speed="13.89" length="292.80" shape="307.20,298.40 600.00,298.40"/>
    </edge>
    <edge id="CS" from="C" to="S" priority="-1">
        <lane id="CS_0" index="0" speed="13.89" length="289.60" shape="298.40,289.60 298.40,0.00"/>
    </edge>
    <edge id="CW" from="C" to="W" priority="-1">
        <lane id="CW_0" index="0" speed="13.89" length="292.80" shape="292.80,304.80 0.00,304.80"/>
        <lane id="CW_1" index="1" speed="13.89" length="292.80" shape="292.80,301.60 0.00,301.60"/>
    </edge>
    <edge id="EC" from="E" to="C" priority="-1">
        <lane id="EC_0" index="0" speed="13.89" length="292.80" shape="600.00,304.80 307.20,304.80"/>
        <lane id="EC_1" index="1" speed="13.89" length="292.80" shape="600.00,301.60 307.20,301.60"/>
    </edge>
    <edge id="SC" from="S" to="C" priority="-1">
        <lane id="SC_0" index="0" speed="13.89" length="289.60" shape="301.60,0.00 301.60,289.60"/>
    </edge>
    <edge id="WC" from="W" to="C" priority="-1">
        <lane id="WC_0" index="0" speed="13.89" length="292.80" shape="0.00,295.20 292.80,295.20"/>
        <lane id="WC_1" index="1" speed="13.89" length="292.80" shape="0.00,298.40 292.80,298.40"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="300.00" y="300.00" incLanes="EC_0 EC_1 SC_0 WC_0 WC_1" intLanes=":C_0_0 :C_0_1 :C_8_0 :C_3_0 :C_4_0 :C_5_0 :C_6_0 :C_6_1" shape="307.20,306.40 307.20,293.60 304.98,293.16 304.20,292.60 303.64,291.82 303.31,290.82 303.20,289.60 296.80,289.60 296.36,291.82 295.80,292.60 295.02,293.16 294.02,293.49 292.80,293.60 292.80,306.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="600.00" y="300.00" incLanes="CE_0 CE_1" intLanes="" shape="600.00,300.00 600.00,293.60 600.00,300.00"/>
    <junction id="S" type="dead_end" x="300.00" y="0.00" incLanes="CS_0" intLanes="" shape="300.00,0.00 296.80,0.00 300.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="300.00" incLanes="CW_0 CW_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00"/>

    <junction id=":C_8_0" type="internal" x="303.56" y="300.89" incLanes=":C_2_0 WC_0 WC_1" intLanes=":C_4_0 :C_5_0 :C_6_0 :C_6_1"/>

    <connection from="EC" to="CW" fromLane="0" toLane="0" via=":C_0_0" tl="C" linkIndex="0" dir="s" state="O"/>
    <connection from="EC" to="CW" fromLane="1" toLane="1" via=":C_0_1" tl="C" linkIndex="1" dir="s" state="O"/>
    <connection from="EC" to="CS" fromLane="1" toLane="0" via=":C_2_0" tl="C" linkIndex="2" dir="l" state="o"/>
    <connection from="SC" to="CE" fromLane="0" toLane="0" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="SC" to="CW" fromLane="0" toLane="1" via=":C_4_0" tl="C" linkIndex="4" dir="l" state="o"/>
    <connection from="WC" to="CS" fromLane="0" toLane="0" via=":C_5_0" tl="C" linkIndex="5" dir="r" state="O"/>
    <connection from="WC" to="CE" fromLane="0" toLane="0" via=":C_6_0" tl="C" linkIndex="6" dir="s" state="O"/>
    <connection from="WC" to="CE" fromLane="1" toLane="1" via=":C_6_1" tl="C" linkIndex="7" dir="s" state="O"/>

    <connection from=":C_0" to="CW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_0" to="CW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_2" to="CS" fromLane="0" toLane="0" via=":C_8_0" dir="l" state="m"/>
    <connection from=":C_8" to="CS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="CE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="CW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_5" to="CS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_6" to="CE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_6" to="CE" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
