<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,900.00,900.00" origBoundary="0.00,0.00,900.00,900.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="146.80,158.80 146.45,156.35 145.40,154.60 143.65,153.55 141.20,153.20"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="17.60" shape="146.80,158.80 146.80,141.20"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="8.67" length="5.56" shape="150.00,158.80 150.55,153.55 150.66,153.29"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="8.67" length="11.29" shape="150.66,153.29 152.20,149.80 154.95,147.55 158.80,146.80"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="6.51" length="9.03" shape="158.80,153.20 156.35,153.55 154.60,154.60 153.55,156.35 153.20,158.80"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="13.89" length="17.60" shape="158.80,153.20 141.20,153.20"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="8.67" length="5.56" shape="158.80,150.00 153.55,149.45 153.29,149.34"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="8.67" length="11.29" shape="153.29,149.34 149.80,147.80 147.55,145.05 146.80,141.20"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="6.51" length="9.03" shape="153.20,141.20 153.55,143.65 154.60,145.40 156.35,146.45 158.80,146.80"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="13.89" length="17.60" shape="153.20,141.20 153.20,158.80"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="8.67" length="5.56" shape="150.00,141.20 149.45,146.45 149.34,146.71"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="8.67" length="11.29" shape="149.34,146.71 147.80,150.20 145.05,152.45 141.20,153.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="6.51" length="9.03" shape="141.20,146.80 143.65,146.45 145.40,145.40 146.45,143.65 146.80,141.20"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="13.89" length="17.60" shape="141.20,146.80 158.80,146.80"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="8.67" length="5.56" shape="141.20,150.00 146.45,150.55 146.71,150.66"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="8.67" length="11.29" shape="146.71,150.66 150.20,152.20 152.45,154.95 153.20,158.80"/>
    </edge>
    <edge id=":A0A1.150.00_0" function="internal">
        <lane id=":A0A1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="153.20,296.00 153.20,304.00"/>
        <lane id=":A0A1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="153.20,296.00 152.70,298.46 151.60,300.00 150.50,301.54 150.00,304.00"/>
    </edge>
    <edge id=":A0B0.150.00_0" function="internal">
        <lane id=":A0B0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="296.00,146.80 304.00,146.80"/>
        <lane id=":A0B0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="296.00,146.80 298.46,147.30 300.00,148.40 301.54,149.50 304.00,150.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="146.80,358.80 146.45,356.35 145.40,354.60 143.65,353.55 141.20,353.20"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="17.60" shape="146.80,358.80 146.80,341.20"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.67" length="5.56" shape="150.00,358.80 150.55,353.55 150.66,353.29"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="8.67" length="11.29" shape="150.66,353.29 152.20,349.80 154.95,347.55 158.80,346.80"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="158.80,353.20 156.35,353.55 154.60,354.60 153.55,356.35 153.20,358.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="13.89" length="17.60" shape="158.80,353.20 141.20,353.20"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.67" length="5.56" shape="158.80,350.00 153.55,349.45 153.29,349.34"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.67" length="11.29" shape="153.29,349.34 149.80,347.80 147.55,345.05 146.80,341.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="153.20,341.20 153.55,343.65 154.60,345.40 156.35,346.45 158.80,346.80"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="17.60" shape="153.20,341.20 153.20,358.80"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="8.67" length="5.56" shape="150.00,341.20 149.45,346.45 149.34,346.71"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="8.67" length="11.29" shape="149.34,346.71 147.80,350.20 145.05,352.45 141.20,353.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.51" length="9.03" shape="141.20,346.80 143.65,346.45 145.40,345.40 146.45,343.65 146.80,341.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="17.60" shape="141.20,346.80 158.80,346.80"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.67" length="5.56" shape="141.20,350.00 146.45,350.55 146.71,350.66"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.67" length="11.29" shape="146.71,350.66 150.20,352.20 152.45,354.95 153.20,358.80"/>
    </edge>
    <edge id=":A1A0.150.00_0" function="internal">
        <lane id=":A1A0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="146.80,204.00 146.80,196.00"/>
        <lane id=":A1A0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="146.80,204.00 147.30,201.54 148.40,200.00 149.50,198.46 150.00,196.00"/>
    </edge>
    <edge id=":A1A2.150.00_0" function="internal">
        <lane id=":A1A2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="153.20,496.00 153.20,504.00"/>
        <lane id=":A1A2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="153.20,496.00 152.70,498.46 151.60,500.00 150.50,501.54 150.00,504.00"/>
    </edge>
    <edge id=":A1B1.150.00_0" function="internal">
        <lane id=":A1B1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="296.00,346.80 304.00,346.80"/>
        <lane id=":A1B1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="296.00,346.80 298.46,347.30 300.00,348.40 301.54,349.50 304.00,350.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="146.80,558.80 146.45,556.35 145.40,554.60 143.65,553.55 141.20,553.20"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="17.60" shape="146.80,558.80 146.80,541.20"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="8.67" length="5.56" shape="150.00,558.80 150.55,553.55 150.66,553.29"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="8.67" length="11.29" shape="150.66,553.29 152.20,549.80 154.95,547.55 158.80,546.80"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="158.80,553.20 156.35,553.55 154.60,554.60 153.55,556.35 153.20,558.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="13.89" length="17.60" shape="158.80,553.20 141.20,553.20"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="8.67" length="5.56" shape="158.80,550.00 153.55,549.45 153.29,549.34"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="8.67" length="11.29" shape="153.29,549.34 149.80,547.80 147.55,545.05 146.80,541.20"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" shape="153.20,541.20 153.55,543.65 154.60,545.40 156.35,546.45 158.80,546.80"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="17.60" shape="153.20,541.20 153.20,558.80"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="8.67" length="5.56" shape="150.00,541.20 149.45,546.45 149.34,546.71"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="8.67" length="11.29" shape="149.34,546.71 147.80,550.20 145.05,552.45 141.20,553.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="6.51" length="9.03" shape="141.20,546.80 143.65,546.45 145.40,545.40 146.45,543.65 146.80,541.20"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="13.89" length="17.60" shape="141.20,546.80 158.80,546.80"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="8.67" length="5.56" shape="141.20,550.00 146.45,550.55 146.71,550.66"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="8.67" length="11.29" shape="146.71,550.66 150.20,552.20 152.45,554.95 153.20,558.80"/>
    </edge>
    <edge id=":A2A1.150.00_0" function="internal">
        <lane id=":A2A1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="146.80,404.00 146.80,396.00"/>
        <lane id=":A2A1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="146.80,404.00 147.30,401.54 148.40,400.00 149.50,398.46 150.00,396.00"/>
    </edge>
    <edge id=":A2A3.150.00_0" function="internal">
        <lane id=":A2A3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="153.20,696.00 153.20,704.00"/>
        <lane id=":A2A3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="153.20,696.00 152.70,698.46 151.60,700.00 150.50,701.54 150.00,704.00"/>
    </edge>
    <edge id=":A2B2.150.00_0" function="internal">
        <lane id=":A2B2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="296.00,546.80 304.00,546.80"/>
        <lane id=":A2B2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="296.00,546.80 298.46,547.30 300.00,548.40 301.54,549.50 304.00,550.00"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="146.80,758.80 146.45,756.35 145.40,754.60 143.65,753.55 141.20,753.20"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="17.60" shape="146.80,758.80 146.80,741.20"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="8.67" length="5.56" shape="150.00,758.80 150.55,753.55 150.66,753.29"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="8.67" length="11.29" shape="150.66,753.29 152.20,749.80 154.95,747.55 158.80,746.80"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="158.80,753.20 156.35,753.55 154.60,754.60 153.55,756.35 153.20,758.80"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="13.89" length="17.60" shape="158.80,753.20 141.20,753.20"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="8.67" length="5.56" shape="158.80,750.00 153.55,749.45 153.29,749.34"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="8.67" length="11.29" shape="153.29,749.34 149.80,747.80 147.55,745.05 146.80,741.20"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="6.51" length="9.03" shape="153.20,741.20 153.55,743.65 154.60,745.40 156.35,746.45 158.80,746.80"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="13.89" length="17.60" shape="153.20,741.20 153.20,758.80"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="8.67" length="5.56" shape="150.00,741.20 149.45,746.45 149.34,746.71"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="8.67" length="11.29" shape="149.34,746.71 147.80,750.20 145.05,752.45 141.20,753.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="6.51" length="9.03" shape="141.20,746.80 143.65,746.45 145.40,745.40 146.45,743.65 146.80,741.20"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="13.89" length="17.60" shape="141.20,746.80 158.80,746.80"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="8.67" length="5.56" shape="141.20,750.00 146.45,750.55 146.71,750.66"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="8.67" length="11.29" shape="146.71,750.66 150.20,752.20 152.45,754.95 153.20,758.80"/>
    </edge>
    <edge id=":A3A2.150.00_0" function="internal">
        <lane id=":A3A2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="146.80,604.00 146.80,596.00"/>
        <lane id=":A3A2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="146.80,604.00 147.30,601.54 148.40,600.00 149.50,598.46 150.00,596.00"/>
    </edge>
    <edge id=":A3B3.150.00_0" function="internal">
        <lane id=":A3B3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="296.00,746.80 304.00,746.80"/>
        <lane id=":A3B3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="296.00,746.80 298.46,747.30 300.00,748.40 301.54,749.50 304.00,750.00"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="346.80,158.80 346.45,156.35 345.40,154.60 343.65,153.55 341.20,153.20"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="17.60" shape="346.80,158.80 346.80,141.20"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="8.67" length="5.56" shape="350.00,158.80 350.55,153.55 350.66,153.29"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="8.67" length="11.29" shape="350.66,153.29 352.20,149.80 354.95,147.55 358.80,146.80"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="358.80,153.20 356.35,153.55 354.60,154.60 353.55,156.35 353.20,158.80"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="17.60" shape="358.80,153.20 341.20,153.20"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.67" length="5.56" shape="358.80,150.00 353.55,149.45 353.29,149.34"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="8.67" length="11.29" shape="353.29,149.34 349.80,147.80 347.55,145.05 346.80,141.20"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="6.51" length="9.03" shape="353.20,141.20 353.55,143.65 354.60,145.40 356.35,146.45 358.80,146.80"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="17.60" shape="353.20,141.20 353.20,158.80"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="8.67" length="5.56" shape="350.00,141.20 349.45,146.45 349.34,146.71"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="8.67" length="11.29" shape="349.34,146.71 347.80,150.20 345.05,152.45 341.20,153.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="6.51" length="9.03" shape="341.20,146.80 343.65,146.45 345.40,145.40 346.45,143.65 346.80,141.20"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="13.89" length="17.60" shape="341.20,146.80 358.80,146.80"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="8.67" length="5.56" shape="341.20,150.00 346.45,150.55 346.71,150.66"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="8.67" length="11.29" shape="346.71,150.66 350.20,152.20 352.45,154.95 353.20,158.80"/>
    </edge>
    <edge id=":B0A0.150.00_0" function="internal">
        <lane id=":B0A0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="204.00,153.20 196.00,153.20"/>
        <lane id=":B0A0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="204.00,153.20 201.54,152.70 200.00,151.60 198.46,150.50 196.00,150.00"/>
    </edge>
    <edge id=":B0B1.150.00_0" function="internal">
        <lane id=":B0B1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="353.20,296.00 353.20,304.00"/>
        <lane id=":B0B1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="353.20,296.00 352.70,298.46 351.60,300.00 350.50,301.54 350.00,304.00"/>
    </edge>
    <edge id=":B0C0.150.00_0" function="internal">
        <lane id=":B0C0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="496.00,146.80 504.00,146.80"/>
        <lane id=":B0C0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="496.00,146.80 498.46,147.30 500.00,148.40 501.54,149.50 504.00,150.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="346.80,358.80 346.45,356.35 345.40,354.60 343.65,353.55 341.20,353.20"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="17.60" shape="346.80,358.80 346.80,341.20"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.67" length="5.56" shape="350.00,358.80 350.55,353.55 350.66,353.29"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.67" length="11.29" shape="350.66,353.29 352.20,349.80 354.95,347.55 358.80,346.80"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.51" length="9.03" shape="358.80,353.20 356.35,353.55 354.60,354.60 353.55,356.35 353.20,358.80"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="17.60" shape="358.80,353.20 341.20,353.20"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.67" length="5.56" shape="358.80,350.00 353.55,349.45 353.29,349.34"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.67" length="11.29" shape="353.29,349.34 349.80,347.80 347.55,345.05 346.80,341.20"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="353.20,341.20 353.55,343.65 354.60,345.40 356.35,346.45 358.80,346.80"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="17.60" shape="353.20,341.20 353.20,358.80"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.67" length="5.56" shape="350.00,341.20 349.45,346.45 349.34,346.71"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="8.67" length="11.29" shape="349.34,346.71 347.80,350.20 345.05,352.45 341.20,353.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.51" length="9.03" shape="341.20,346.80 343.65,346.45 345.40,345.40 346.45,343.65 346.80,341.20"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="17.60" shape="341.20,346.80 358.80,346.80"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.67" length="5.56" shape="341.20,350.00 346.45,350.55 346.71,350.66"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="8.67" length="11.29" shape="346.71,350.66 350.20,352.20 352.45,354.95 353.20,358.80"/>
    </edge>
    <edge id=":B1A1.150.00_0" function="internal">
        <lane id=":B1A1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="204.00,353.20 196.00,353.20"/>
        <lane id=":B1A1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="204.00,353.20 201.54,352.70 200.00,351.60 198.46,350.50 196.00,350.00"/>
    </edge>
    <edge id=":B1B0.150.00_0" function="internal">
        <lane id=":B1B0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="346.80,204.00 346.80,196.00"/>
        <lane id=":B1B0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="346.80,204.00 347.30,201.54 348.40,200.00 349.50,198.46 350.00,196.00"/>
    </edge>
    <edge id=":B1B2.150.00_0" function="internal">
        <lane id=":B1B2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="353.20,496.00 353.20,504.00"/>
        <lane id=":B1B2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="353.20,496.00 352.70,498.46 351.60,500.00 350.50,501.54 350.00,504.00"/>
    </edge>
    <edge id=":B1C1.150.00_0" function="internal">
        <lane id=":B1C1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="496.00,346.80 504.00,346.80"/>
        <lane id=":B1C1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="496.00,346.80 498.46,347.30 500.00,348.40 501.54,349.50 504.00,350.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="346.80,558.80 346.45,556.35 345.40,554.60 343.65,553.55 341.20,553.20"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="17.60" shape="346.80,558.80 346.80,541.20"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.67" length="5.56" shape="350.00,558.80 350.55,553.55 350.66,553.29"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.67" length="11.29" shape="350.66,553.29 352.20,549.80 354.95,547.55 358.80,546.80"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="358.80,553.20 356.35,553.55 354.60,554.60 353.55,556.35 353.20,558.80"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="17.60" shape="358.80,553.20 341.20,553.20"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.67" length="5.56" shape="358.80,550.00 353.55,549.45 353.29,549.34"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.67" length="11.29" shape="353.29,549.34 349.80,547.80 347.55,545.05 346.80,541.20"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.51" length="9.03" shape="353.20,541.20 353.55,543.65 354.60,545.40 356.35,546.45 358.80,546.80"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="17.60" shape="353.20,541.20 353.20,558.80"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.67" length="5.56" shape="350.00,541.20 349.45,546.45 349.34,546.71"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="8.67" length="11.29" shape="349.34,546.71 347.80,550.20 345.05,552.45 341.20,553.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.51" length="9.03" shape="341.20,546.80 343.65,546.45 345.40,545.40 346.45,543.65 346.80,541.20"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="17.60" shape="341.20,546.80 358.80,546.80"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.67" length="5.56" shape="341.20,550.00 346.45,550.55 346.71,550.66"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="8.67" length="11.29" shape="346.71,550.66 350.20,552.20 352.45,554.95 353.20,558.80"/>
    </edge>
    <edge id=":B2A2.150.00_0" function="internal">
        <lane id=":B2A2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="204.00,553.20 196.00,553.20"/>
        <lane id=":B2A2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="204.00,553.20 201.54,552.70 200.00,551.60 198.46,550.50 196.00,550.00"/>
    </edge>
    <edge id=":B2B1.150.00_0" function="internal">
        <lane id=":B2B1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="346.80,404.00 346.80,396.00"/>
        <lane id=":B2B1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="346.80,404.00 347.30,401.54 348.40,400.00 349.50,398.46 350.00,396.00"/>
    </edge>
    <edge id=":B2B3.150.00_0" function="internal">
        <lane id=":B2B3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="353.20,696.00 353.20,704.00"/>
        <lane id=":B2B3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="353.20,696.00 352.70,698.46 351.60,700.00 350.50,701.54 350.00,704.00"/>
    </edge>
    <edge id=":B2C2.150.00_0" function="internal">
        <lane id=":B2C2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="496.00,546.80 504.00,546.80"/>
        <lane id=":B2C2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="496.00,546.80 498.46,547.30 500.00,548.40 501.54,549.50 504.00,550.00"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="346.80,758.80 346.45,756.35 345.40,754.60 343.65,753.55 341.20,753.20"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="17.60" shape="346.80,758.80 346.80,741.20"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.67" length="5.56" shape="350.00,758.80 350.55,753.55 350.66,753.29"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="8.67" length="11.29" shape="350.66,753.29 352.20,749.80 354.95,747.55 358.80,746.80"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="9.03" shape="358.80,753.20 356.35,753.55 354.60,754.60 353.55,756.35 353.20,758.80"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="17.60" shape="358.80,753.20 341.20,753.20"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.67" length="5.56" shape="358.80,750.00 353.55,749.45 353.29,749.34"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="8.67" length="11.29" shape="353.29,749.34 349.80,747.80 347.55,745.05 346.80,741.20"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.51" length="9.03" shape="353.20,741.20 353.55,743.65 354.60,745.40 356.35,746.45 358.80,746.80"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="13.89" length="17.60" shape="353.20,741.20 353.20,758.80"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.67" length="5.56" shape="350.00,741.20 349.45,746.45 349.34,746.71"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="8.67" length="11.29" shape="349.34,746.71 347.80,750.20 345.05,752.45 341.20,753.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="6.51" length="9.03" shape="341.20,746.80 343.65,746.45 345.40,745.40 346.45,743.65 346.80,741.20"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="17.60" shape="341.20,746.80 358.80,746.80"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="8.67" length="5.56" shape="341.20,750.00 346.45,750.55 346.71,750.66"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.67" length="11.29" shape="346.71,750.66 350.20,752.20 352.45,754.95 353.20,758.80"/>
    </edge>
    <edge id=":B3A3.150.00_0" function="internal">
        <lane id=":B3A3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="204.00,753.20 196.00,753.20"/>
        <lane id=":B3A3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="204.00,753.20 201.54,752.70 200.00,751.60 198.46,750.50 196.00,750.00"/>
    </edge>
    <edge id=":B3B2.150.00_0" function="internal">
        <lane id=":B3B2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="346.80,604.00 346.80,596.00"/>
        <lane id=":B3B2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="346.80,604.00 347.30,601.54 348.40,600.00 349.50,598.46 350.00,596.00"/>
    </edge>
    <edge id=":B3C3.150.00_0" function="internal">
        <lane id=":B3C3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="496.00,746.80 504.00,746.80"/>
        <lane id=":B3C3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="496.00,746.80 498.46,747.30 500.00,748.40 501.54,749.50 504.00,750.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="546.80,158.80 546.45,156.35 545.40,154.60 543.65,153.55 541.20,153.20"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="17.60" shape="546.80,158.80 546.80,141.20"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.67" length="5.56" shape="550.00,158.80 550.55,153.55 550.66,153.29"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="8.67" length="11.29" shape="550.66,153.29 552.20,149.80 554.95,147.55 558.80,146.80"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="558.80,153.20 556.35,153.55 554.60,154.60 553.55,156.35 553.20,158.80"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="17.60" shape="558.80,153.20 541.20,153.20"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.67" length="5.56" shape="558.80,150.00 553.55,149.45 553.29,149.34"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="8.67" length="11.29" shape="553.29,149.34 549.80,147.80 547.55,145.05 546.80,141.20"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="6.51" length="9.03" shape="553.20,141.20 553.55,143.65 554.60,145.40 556.35,146.45 558.80,146.80"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="17.60" shape="553.20,141.20 553.20,158.80"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="8.67" length="5.56" shape="550.00,141.20 549.45,146.45 549.34,146.71"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="8.67" length="11.29" shape="549.34,146.71 547.80,150.20 545.05,152.45 541.20,153.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="6.51" length="9.03" shape="541.20,146.80 543.65,146.45 545.40,145.40 546.45,143.65 546.80,141.20"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="13.89" length="17.60" shape="541.20,146.80 558.80,146.80"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="8.67" length="5.56" shape="541.20,150.00 546.45,150.55 546.71,150.66"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="8.67" length="11.29" shape="546.71,150.66 550.20,152.20 552.45,154.95 553.20,158.80"/>
    </edge>
    <edge id=":C0B0.150.00_0" function="internal">
        <lane id=":C0B0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="404.00,153.20 396.00,153.20"/>
        <lane id=":C0B0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="404.00,153.20 401.54,152.70 400.00,151.60 398.46,150.50 396.00,150.00"/>
    </edge>
    <edge id=":C0C1.150.00_0" function="internal">
        <lane id=":C0C1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="553.20,296.00 553.20,304.00"/>
        <lane id=":C0C1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="553.20,296.00 552.70,298.46 551.60,300.00 550.50,301.54 550.00,304.00"/>
    </edge>
    <edge id=":C0D0.150.00_0" function="internal">
        <lane id=":C0D0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="696.00,146.80 704.00,146.80"/>
        <lane id=":C0D0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="696.00,146.80 698.46,147.30 700.00,148.40 701.54,149.50 704.00,150.00"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="546.80,358.80 546.45,356.35 545.40,354.60 543.65,353.55 541.20,353.20"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="17.60" shape="546.80,358.80 546.80,341.20"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.67" length="5.56" shape="550.00,358.80 550.55,353.55 550.66,353.29"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.67" length="11.29" shape="550.66,353.29 552.20,349.80 554.95,347.55 558.80,346.80"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.51" length="9.03" shape="558.80,353.20 556.35,353.55 554.60,354.60 553.55,356.35 553.20,358.80"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="17.60" shape="558.80,353.20 541.20,353.20"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.67" length="5.56" shape="558.80,350.00 553.55,349.45 553.29,349.34"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.67" length="11.29" shape="553.29,349.34 549.80,347.80 547.55,345.05 546.80,341.20"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="553.20,341.20 553.55,343.65 554.60,345.40 556.35,346.45 558.80,346.80"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="17.60" shape="553.20,341.20 553.20,358.80"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.67" length="5.56" shape="550.00,341.20 549.45,346.45 549.34,346.71"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="8.67" length="11.29" shape="549.34,346.71 547.80,350.20 545.05,352.45 541.20,353.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.51" length="9.03" shape="541.20,346.80 543.65,346.45 545.40,345.40 546.45,343.65 546.80,341.20"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="17.60" shape="541.20,346.80 558.80,346.80"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.67" length="5.56" shape="541.20,350.00 546.45,350.55 546.71,350.66"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.67" length="11.29" shape="546.71,350.66 550.20,352.20 552.45,354.95 553.20,358.80"/>
    </edge>
    <edge id=":C1B1.150.00_0" function="internal">
        <lane id=":C1B1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="404.00,353.20 396.00,353.20"/>
        <lane id=":C1B1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="404.00,353.20 401.54,352.70 400.00,351.60 398.46,350.50 396.00,350.00"/>
    </edge>
    <edge id=":C1C0.150.00_0" function="internal">
        <lane id=":C1C0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="546.80,204.00 546.80,196.00"/>
        <lane id=":C1C0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="546.80,204.00 547.30,201.54 548.40,200.00 549.50,198.46 550.00,196.00"/>
    </edge>
    <edge id=":C1C2.150.00_0" function="internal">
        <lane id=":C1C2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="553.20,496.00 553.20,504.00"/>
        <lane id=":C1C2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="553.20,496.00 552.70,498.46 551.60,500.00 550.50,501.54 550.00,504.00"/>
    </edge>
    <edge id=":C1D1.150.00_0" function="internal">
        <lane id=":C1D1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="696.00,346.80 704.00,346.80"/>
        <lane id=":C1D1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="696.00,346.80 698.46,347.30 700.00,348.40 701.54,349.50 704.00,350.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="546.80,558.80 546.45,556.35 545.40,554.60 543.65,553.55 541.20,553.20"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="17.60" shape="546.80,558.80 546.80,541.20"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.67" length="5.56" shape="550.00,558.80 550.55,553.55 550.66,553.29"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.67" length="11.29" shape="550.66,553.29 552.20,549.80 554.95,547.55 558.80,546.80"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="9.03" shape="558.80,553.20 556.35,553.55 554.60,554.60 553.55,556.35 553.20,558.80"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="17.60" shape="558.80,553.20 541.20,553.20"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.67" length="5.56" shape="558.80,550.00 553.55,549.45 553.29,549.34"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.67" length="11.29" shape="553.29,549.34 549.80,547.80 547.55,545.05 546.80,541.20"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="553.20,541.20 553.55,543.65 554.60,545.40 556.35,546.45 558.80,546.80"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="17.60" shape="553.20,541.20 553.20,558.80"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="8.67" length="5.56" shape="550.00,541.20 549.45,546.45 549.34,546.71"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="8.67" length="11.29" shape="549.34,546.71 547.80,550.20 545.05,552.45 541.20,553.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.51" length="9.03" shape="541.20,546.80 543.65,546.45 545.40,545.40 546.45,543.65 546.80,541.20"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="17.60" shape="541.20,546.80 558.80,546.80"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.67" length="5.56" shape="541.20,550.00 546.45,550.55 546.71,550.66"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.67" length="11.29" shape="546.71,550.66 550.20,552.20 552.45,554.95 553.20,558.80"/>
    </edge>
    <edge id=":C2B2.150.00_0" function="internal">
        <lane id=":C2B2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="404.00,553.20 396.00,553.20"/>
        <lane id=":C2B2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="404.00,553.20 401.54,552.70 400.00,551.60 398.46,550.50 396.00,550.00"/>
    </edge>
    <edge id=":C2C1.150.00_0" function="internal">
        <lane id=":C2C1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="546.80,404.00 546.80,396.00"/>
        <lane id=":C2C1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="546.80,404.00 547.30,401.54 548.40,400.00 549.50,398.46 550.00,396.00"/>
    </edge>
    <edge id=":C2C3.150.00_0" function="internal">
        <lane id=":C2C3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="553.20,696.00 553.20,704.00"/>
        <lane id=":C2C3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="553.20,696.00 552.70,698.46 551.60,700.00 550.50,701.54 550.00,704.00"/>
    </edge>
    <edge id=":C2D2.150.00_0" function="internal">
        <lane id=":C2D2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="696.00,546.80 704.00,546.80"/>
        <lane id=":C2D2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="696.00,546.80 698.46,547.30 700.00,548.40 701.54,549.50 704.00,550.00"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="546.80,758.80 546.45,756.35 545.40,754.60 543.65,753.55 541.20,753.20"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="17.60" shape="546.80,758.80 546.80,741.20"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.67" length="5.56" shape="550.00,758.80 550.55,753.55 550.66,753.29"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="8.67" length="11.29" shape="550.66,753.29 552.20,749.80 554.95,747.55 558.80,746.80"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="9.03" shape="558.80,753.20 556.35,753.55 554.60,754.60 553.55,756.35 553.20,758.80"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="17.60" shape="558.80,753.20 541.20,753.20"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="8.67" length="5.56" shape="558.80,750.00 553.55,749.45 553.29,749.34"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="8.67" length="11.29" shape="553.29,749.34 549.80,747.80 547.55,745.05 546.80,741.20"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="553.20,741.20 553.55,743.65 554.60,745.40 556.35,746.45 558.80,746.80"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="17.60" shape="553.20,741.20 553.20,758.80"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="8.67" length="5.56" shape="550.00,741.20 549.45,746.45 549.34,746.71"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="8.67" length="11.29" shape="549.34,746.71 547.80,750.20 545.05,752.45 541.20,753.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="6.51" length="9.03" shape="541.20,746.80 543.65,746.45 545.40,745.40 546.45,743.65 546.80,741.20"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="17.60" shape="541.20,746.80 558.80,746.80"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="8.67" length="5.56" shape="541.20,750.00 546.45,750.55 546.71,750.66"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.67" length="11.29" shape="546.71,750.66 550.20,752.20 552.45,754.95 553.20,758.80"/>
    </edge>
    <edge id=":C3B3.150.00_0" function="internal">
        <lane id=":C3B3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="404.00,753.20 396.00,753.20"/>
        <lane id=":C3B3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="404.00,753.20 401.54,752.70 400.00,751.60 398.46,750.50 396.00,750.00"/>
    </edge>
    <edge id=":C3C2.150.00_0" function="internal">
        <lane id=":C3C2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="546.80,604.00 546.80,596.00"/>
        <lane id=":C3C2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="546.80,604.00 547.30,601.54 548.40,600.00 549.50,598.46 550.00,596.00"/>
    </edge>
    <edge id=":C3D3.150.00_0" function="internal">
        <lane id=":C3D3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="696.00,746.80 704.00,746.80"/>
        <lane id=":C3D3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="696.00,746.80 698.46,747.30 700.00,748.40 701.54,749.50 704.00,750.00"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="746.80,158.80 746.45,156.35 745.40,154.60 743.65,153.55 741.20,153.20"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="17.60" shape="746.80,158.80 746.80,141.20"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.67" length="5.56" shape="750.00,158.80 750.55,153.55 750.66,153.29"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="8.67" length="11.29" shape="750.66,153.29 752.20,149.80 754.95,147.55 758.80,146.80"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" shape="758.80,153.20 756.35,153.55 754.60,154.60 753.55,156.35 753.20,158.80"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="17.60" shape="758.80,153.20 741.20,153.20"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.67" length="5.56" shape="758.80,150.00 753.55,149.45 753.29,149.34"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="8.67" length="11.29" shape="753.29,149.34 749.80,147.80 747.55,145.05 746.80,141.20"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="6.51" length="9.03" shape="753.20,141.20 753.55,143.65 754.60,145.40 756.35,146.45 758.80,146.80"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="13.89" length="17.60" shape="753.20,141.20 753.20,158.80"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="8.67" length="5.56" shape="750.00,141.20 749.45,146.45 749.34,146.71"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="8.67" length="11.29" shape="749.34,146.71 747.80,150.20 745.05,152.45 741.20,153.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="6.51" length="9.03" shape="741.20,146.80 743.65,146.45 745.40,145.40 746.45,143.65 746.80,141.20"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="13.89" length="17.60" shape="741.20,146.80 758.80,146.80"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="8.67" length="5.56" shape="741.20,150.00 746.45,150.55 746.71,150.66"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="8.67" length="11.29" shape="746.71,150.66 750.20,152.20 752.45,154.95 753.20,158.80"/>
    </edge>
    <edge id=":D0C0.150.00_0" function="internal">
        <lane id=":D0C0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="604.00,153.20 596.00,153.20"/>
        <lane id=":D0C0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="604.00,153.20 601.54,152.70 600.00,151.60 598.46,150.50 596.00,150.00"/>
    </edge>
    <edge id=":D0D1.150.00_0" function="internal">
        <lane id=":D0D1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="753.20,296.00 753.20,304.00"/>
        <lane id=":D0D1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="753.20,296.00 752.70,298.46 751.60,300.00 750.50,301.54 750.00,304.00"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="746.80,358.80 746.45,356.35 745.40,354.60 743.65,353.55 741.20,353.20"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="17.60" shape="746.80,358.80 746.80,341.20"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.67" length="5.56" shape="750.00,358.80 750.55,353.55 750.66,353.29"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.67" length="11.29" shape="750.66,353.29 752.20,349.80 754.95,347.55 758.80,346.80"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="9.03" shape="758.80,353.20 756.35,353.55 754.60,354.60 753.55,356.35 753.20,358.80"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="17.60" shape="758.80,353.20 741.20,353.20"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.67" length="5.56" shape="758.80,350.00 753.55,349.45 753.29,349.34"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.67" length="11.29" shape="753.29,349.34 749.80,347.80 747.55,345.05 746.80,341.20"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="753.20,341.20 753.55,343.65 754.60,345.40 756.35,346.45 758.80,346.80"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="17.60" shape="753.20,341.20 753.20,358.80"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.67" length="5.56" shape="750.00,341.20 749.45,346.45 749.34,346.71"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="8.67" length="11.29" shape="749.34,346.71 747.80,350.20 745.05,352.45 741.20,353.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="741.20,346.80 743.65,346.45 745.40,345.40 746.45,343.65 746.80,341.20"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="17.60" shape="741.20,346.80 758.80,346.80"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.67" length="5.56" shape="741.20,350.00 746.45,350.55 746.71,350.66"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="8.67" length="11.29" shape="746.71,350.66 750.20,352.20 752.45,354.95 753.20,358.80"/>
    </edge>
    <edge id=":D1C1.150.00_0" function="internal">
        <lane id=":D1C1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="604.00,353.20 596.00,353.20"/>
        <lane id=":D1C1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="604.00,353.20 601.54,352.70 600.00,351.60 598.46,350.50 596.00,350.00"/>
    </edge>
    <edge id=":D1D0.150.00_0" function="internal">
        <lane id=":D1D0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="746.80,204.00 746.80,196.00"/>
        <lane id=":D1D0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="746.80,204.00 747.30,201.54 748.40,200.00 749.50,198.46 750.00,196.00"/>
    </edge>
    <edge id=":D1D2.150.00_0" function="internal">
        <lane id=":D1D2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="753.20,496.00 753.20,504.00"/>
        <lane id=":D1D2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="753.20,496.00 752.70,498.46 751.60,500.00 750.50,501.54 750.00,504.00"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="746.80,558.80 746.45,556.35 745.40,554.60 743.65,553.55 741.20,553.20"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="17.60" shape="746.80,558.80 746.80,541.20"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.67" length="5.56" shape="750.00,558.80 750.55,553.55 750.66,553.29"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.67" length="11.29" shape="750.66,553.29 752.20,549.80 754.95,547.55 758.80,546.80"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.51" length="9.03" shape="758.80,553.20 756.35,553.55 754.60,554.60 753.55,556.35 753.20,558.80"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="17.60" shape="758.80,553.20 741.20,553.20"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.67" length="5.56" shape="758.80,550.00 753.55,549.45 753.29,549.34"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.67" length="11.29" shape="753.29,549.34 749.80,547.80 747.55,545.05 746.80,541.20"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.51" length="9.03" shape="753.20,541.20 753.55,543.65 754.60,545.40 756.35,546.45 758.80,546.80"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="17.60" shape="753.20,541.20 753.20,558.80"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.67" length="5.56" shape="750.00,541.20 749.45,546.45 749.34,546.71"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="8.67" length="11.29" shape="749.34,546.71 747.80,550.20 745.05,552.45 741.20,553.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.51" length="9.03" shape="741.20,546.80 743.65,546.45 745.40,545.40 746.45,543.65 746.80,541.20"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="17.60" shape="741.20,546.80 758.80,546.80"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.67" length="5.56" shape="741.20,550.00 746.45,550.55 746.71,550.66"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="8.67" length="11.29" shape="746.71,550.66 750.20,552.20 752.45,554.95 753.20,558.80"/>
    </edge>
    <edge id=":D2C2.150.00_0" function="internal">
        <lane id=":D2C2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="604.00,553.20 596.00,553.20"/>
        <lane id=":D2C2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="604.00,553.20 601.54,552.70 600.00,551.60 598.46,550.50 596.00,550.00"/>
    </edge>
    <edge id=":D2D1.150.00_0" function="internal">
        <lane id=":D2D1.150.00_0_0" index="0" speed="13.89" length="8.40" shape="746.80,404.00 746.80,396.00"/>
        <lane id=":D2D1.150.00_0_1" index="1" speed="13.89" length="8.40" shape="746.80,404.00 747.30,401.54 748.40,400.00 749.50,398.46 750.00,396.00"/>
    </edge>
    <edge id=":D2D3.150.00_0" function="internal">
        <lane id=":D2D3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="753.20,696.00 753.20,704.00"/>
        <lane id=":D2D3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="753.20,696.00 752.70,698.46 751.60,700.00 750.50,701.54 750.00,704.00"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="746.80,758.80 746.45,756.35 745.40,754.60 743.65,753.55 741.20,753.20"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="17.60" shape="746.80,758.80 746.80,741.20"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.67" length="5.56" shape="750.00,758.80 750.55,753.55 750.66,753.29"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="8.67" length="11.29" shape="750.66,753.29 752.20,749.80 754.95,747.55 758.80,746.80"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="9.03" shape="758.80,753.20 756.35,753.55 754.60,754.60 753.55,756.35 753.20,758.80"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="17.60" shape="758.80,753.20 741.20,753.20"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.67" length="5.56" shape="758.80,750.00 753.55,749.45 753.29,749.34"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="8.67" length="11.29" shape="753.29,749.34 749.80,747.80 747.55,745.05 746.80,741.20"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="6.51" length="9.03" shape="753.20,741.20 753.55,743.65 754.60,745.40 756.35,746.45 758.80,746.80"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="13.89" length="17.60" shape="753.20,741.20 753.20,758.80"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="8.67" length="5.56" shape="750.00,741.20 749.45,746.45 749.34,746.71"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="8.67" length="11.29" shape="749.34,746.71 747.80,750.20 745.05,752.45 741.20,753.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="6.51" length="9.03" shape="741.20,746.80 743.65,746.45 745.40,745.40 746.45,743.65 746.80,741.20"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="13.89" length="17.60" shape="741.20,746.80 758.80,746.80"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="8.67" length="5.56" shape="741.20,750.00 746.45,750.55 746.71,750.66"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="8.67" length="11.29" shape="746.71,750.66 750.20,752.20 752.45,754.95 753.20,758.80"/>
    </edge>
    <edge id=":D3C3.150.00_0" function="internal">
        <lane id=":D3C3.150.00_0_0" index="0" speed="13.89" length="8.40" shape="604.00,753.20 596.00,753.20"/>
        <lane id=":D3C3.150.00_0_1" index="1" speed="13.89" length="8.40" shape="604.00,753.20 601.54,752.70 600.00,751.60 598.46,750.50 596.00,750.00"/>
    </edge>
    <edge id=":D3D2.150.00_0" function="internal">
        <lane id=":D3D2.150.00_0_0" index="0" speed="13.89" length="8.40" shape="746.80,604.00 746.80,596.00"/>
        <lane id=":D3D2.150.00_0_1" index="1" speed="13.89" length="8.40" shape="746.80,604.00 747.30,601.54 748.40,600.00 749.50,598.46 750.00,596.00"/>
    </edge>
    <edge id=":bottom0A0.100.00_0" function="internal">
        <lane id=":bottom0A0.100.00_0_0" index="0" speed="13.89" length="8.40" shape="153.20,96.00 153.20,104.00"/>
        <lane id=":bottom0A0.100.00_0_1" index="1" speed="13.89" length="8.40" shape="153.20,96.00 152.70,98.46 151.60,100.00 150.50,101.54 150.00,104.00"/>
    </edge>
    <edge id=":bottom1B0.100.00_0" function="internal">
        <lane id=":bottom1B0.100.00_0_0" index="0" speed="13.89" length="8.40" shape="353.20,96.00 353.20,104.00"/>
        <lane id=":bottom1B0.100.00_0_1" index="1" speed="13.89" length="8.40" shape="353.20,96.00 352.70,98.46 351.60,100.00 350.50,101.54 350.00,104.00"/>
    </edge>
    <edge id=":bottom2C0.100.00_0" function="internal">
        <lane id=":bottom2C0.100.00_0_0" index="0" speed="13.89" length="8.40" shape="553.20,96.00 553.20,104.00"/>
        <lane id=":bottom2C0.100.00_0_1" index="1" speed="13.89" length="8.40" shape="553.20,96.00 552.70,98.46 551.60,100.00 550.50,101.54 550.00,104.00"/>
    </edge>
    <edge id=":bottom3D0.100.00_0" function="internal">
        <lane id=":bottom3D0.100.00_0_0" index="0" speed="13.89" length="8.40" shape="753.20,96.00 753.20,104.00"/>
        <lane id=":bottom3D0.100.00_0_1" index="1" speed="13.89" length="8.40" shape="753.20,96.00 752.70,98.46 751.60,100.00 750.50,101.54 750.00,104.00"/>
    </edge>
    <edge id=":left0A0.100.00_0" function="internal">
        <lane id=":left0A0.100.00_0_0" index="0" speed="13.89" length="8.40" shape="96.00,146.80 104.00,146.80"/>
        <lane id=":left0A0.100.00_0_1" index="1" speed="13.89" length="8.40" shape="96.00,146.80 98.46,147.30 100.00,148.40 101.54,149.50 104.00,150.00"/>
    </edge>
    <edge id=":left1A1.100.00_0" function="internal">
        <lane id=":left1A1.100.00_0_0" index="0" speed="13.89" length="8.40" shape="96.00,346.80 104.00,346.80"/>
        <lane id=":left1A1.100.00_0_1" index="1" speed="13.89" length="8.40" shape="96.00,346.80 98.46,347.30 100.00,348.40 101.54,349.50 104.00,350.00"/>
    </edge>
    <edge id=":left2A2.100.00_0" function="internal">
        <lane id=":left2A2.100.00_0_0" index="0" speed="13.89" length="8.40" shape="96.00,546.80 104.00,546.80"/>
        <lane id=":left2A2.100.00_0_1" index="1" speed="13.89" length="8.40" shape="96.00,546.80 98.46,547.30 100.00,548.40 101.54,549.50 104.00,550.00"/>
    </edge>
    <edge id=":left3A3.100.00_0" function="internal">
        <lane id=":left3A3.100.00_0_0" index="0" speed="13.89" length="8.40" shape="96.00,746.80 104.00,746.80"/>
        <lane id=":left3A3.100.00_0_1" index="1" speed="13.89" length="8.40" shape="96.00,746.80 98.46,747.30 100.00,748.40 101.54,749.50 104.00,750.00"/>
    </edge>
    <edge id=":right0D0.100.00_0" function="internal">
        <lane id=":right0D0.100.00_0_0" index="0" speed="13.89" length="8.40" shape="804.00,153.20 796.00,153.20"/>
        <lane id=":right0D0.100.00_0_1" index="1" speed="13.89" length="8.40" shape="804.00,153.20 801.54,152.70 800.00,151.60 798.46,150.50 796.00,150.00"/>
    </edge>
    <edge id=":right1D1.100.00_0" function="internal">
        <lane id=":right1D1.100.00_0_0" index="0" speed="13.89" length="8.40" shape="804.00,353.20 796.00,353.20"/>
        <lane id=":right1D1.100.00_0_1" index="1" speed="13.89" length="8.40" shape="804.00,353.20 801.54,352.70 800.00,351.60 798.46,350.50 796.00,350.00"/>
    </edge>
    <edge id=":right2D2.100.00_0" function="internal">
        <lane id=":right2D2.100.00_0_0" index="0" speed="13.89" length="8.40" shape="804.00,553.20 796.00,553.20"/>
        <lane id=":right2D2.100.00_0_1" index="1" speed="13.89" length="8.40" shape="804.00,553.20 801.54,552.70 800.00,551.60 798.46,550.50 796.00,550.00"/>
    </edge>
    <edge id=":right3D3.100.00_0" function="internal">
        <lane id=":right3D3.100.00_0_0" index="0" speed="13.89" length="8.40" shape="804.00,753.20 796.00,753.20"/>
        <lane id=":right3D3.100.00_0_1" index="1" speed="13.89" length="8.40" shape="804.00,753.20 801.54,752.70 800.00,751.60 798.46,750.50 796.00,750.00"/>
    </edge>
    <edge id=":top0A3.100.00_0" function="internal">
        <lane id=":top0A3.100.00_0_0" index="0" speed="13.89" length="8.40" shape="146.80,804.00 146.80,796.00"/>
        <lane id=":top0A3.100.00_0_1" index="1" speed="13.89" length="8.40" shape="146.80,804.00 147.30,801.54 148.40,800.00 149.50,798.46 150.00,796.00"/>
    </edge>
    <edge id=":top1B3.100.00_0" function="internal">
        <lane id=":top1B3.100.00_0_0" index="0" speed="13.89" length="8.40" shape="346.80,804.00 346.80,796.00"/>
        <lane id=":top1B3.100.00_0_1" index="1" speed="13.89" length="8.40" shape="346.80,804.00 347.30,801.54 348.40,800.00 349.50,798.46 350.00,796.00"/>
    </edge>
    <edge id=":top2C3.100.00_0" function="internal">
        <lane id=":top2C3.100.00_0_0" index="0" speed="13.89" length="8.40" shape="546.80,804.00 546.80,796.00"/>
        <lane id=":top2C3.100.00_0_1" index="1" speed="13.89" length="8.40" shape="546.80,804.00 547.30,801.54 548.40,800.00 549.50,798.46 550.00,796.00"/>
    </edge>
    <edge id=":top3D3.100.00_0" function="internal">
        <lane id=":top3D3.100.00_0_0" index="0" speed="13.89" length="8.40" shape="746.80,804.00 746.80,796.00"/>
        <lane id=":top3D3.100.00_0_1" index="1" speed="13.89" length="8.40" shape="746.80,804.00 747.30,801.54 748.40,800.00 749.50,798.46 750.00,796.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.150.00" priority="-1" shape="151.60,150.00 151.60,300.00">
        <lane id="A0A1_0" index="0" speed="13.89" length="137.20" shape="153.20,158.80 153.20,296.00"/>
    </edge>
    <edge id="A0A1.150.00" from="A0A1.150.00" to="A1" priority="-1" shape="148.40,300.00 148.40,350.00">
        <lane id="A0A1.150.00_0" index="0" speed="13.89" length="37.20" shape="153.20,304.00 153.20,341.20"/>
        <lane id="A0A1.150.00_1" index="1" speed="13.89" length="37.20" shape="150.00,304.00 150.00,341.20"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.150.00" priority="-1" shape="150.00,148.40 300.00,148.40">
        <lane id="A0B0_0" index="0" speed="13.89" length="137.20" shape="158.80,146.80 296.00,146.80"/>
    </edge>
    <edge id="A0B0.150.00" from="A0B0.150.00" to="B0" priority="-1" shape="300.00,151.60 350.00,151.60">
        <lane id="A0B0.150.00_0" index="0" speed="13.89" length="37.20" shape="304.00,146.80 341.20,146.80"/>
        <lane id="A0B0.150.00_1" index="1" speed="13.89" length="37.20" shape="304.00,150.00 341.20,150.00"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1" shape="148.40,150.00 148.40,0.00">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="141.20" shape="146.80,141.20 146.80,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1" shape="150.00,151.60 0.00,151.60">
        <lane id="A0left0_0" index="0" speed="13.89" length="141.20" shape="141.20,153.20 0.00,153.20"/>
    </edge>
    <edge id="A1A0" from="A1" to="A1A0.150.00" priority="-1" shape="148.40,350.00 148.40,200.00">
        <lane id="A1A0_0" index="0" speed="13.89" length="137.20" shape="146.80,341.20 146.80,204.00"/>
    </edge>
    <edge id="A1A0.150.00" from="A1A0.150.00" to="A0" priority="-1" shape="151.60,200.00 151.60,150.00">
        <lane id="A1A0.150.00_0" index="0" speed="13.89" length="37.20" shape="146.80,196.00 146.80,158.80"/>
        <lane id="A1A0.150.00_1" index="1" speed="13.89" length="37.20" shape="150.00,196.00 150.00,158.80"/>
    </edge>
    <edge id="A1A2" from="A1" to="A1A2.150.00" priority="-1" shape="151.60,350.00 151.60,500.00">
        <lane id="A1A2_0" index="0" speed="13.89" length="137.20" shape="153.20,358.80 153.20,496.00"/>
    </edge>
    <edge id="A1A2.150.00" from="A1A2.150.00" to="A2" priority="-1" shape="148.40,500.00 148.40,550.00">
        <lane id="A1A2.150.00_0" index="0" speed="13.89" length="37.20" shape="153.20,504.00 153.20,541.20"/>
        <lane id="A1A2.150.00_1" index="1" speed="13.89" length="37.20" shape="150.00,504.00 150.00,541.20"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.150.00" priority="-1" shape="150.00,348.40 300.00,348.40">
        <lane id="A1B1_0" index="0" speed="13.89" length="137.20" shape="158.80,346.80 296.00,346.80"/>
    </edge>
    <edge id="A1B1.150.00" from="A1B1.150.00" to="B1" priority="-1" shape="300.00,351.60 350.00,351.60">
        <lane id="A1B1.150.00_0" index="0" speed="13.89" length="37.20" shape="304.00,346.80 341.20,346.80"/>
        <lane id="A1B1.150.00_1" index="1" speed="13.89" length="37.20" shape="304.00,350.00 341.20,350.00"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1" shape="150.00,351.60 0.00,351.60">
        <lane id="A1left1_0" index="0" speed="13.89" length="141.20" shape="141.20,353.20 0.00,353.20"/>
    </edge>
    <edge id="A2A1" from="A2" to="A2A1.150.00" priority="-1" shape="148.40,550.00 148.40,400.00">
        <lane id="A2A1_0" index="0" speed="13.89" length="137.20" shape="146.80,541.20 146.80,404.00"/>
    </edge>
    <edge id="A2A1.150.00" from="A2A1.150.00" to="A1" priority="-1" shape="151.60,400.00 151.60,350.00">
        <lane id="A2A1.150.00_0" index="0" speed="13.89" length="37.20" shape="146.80,396.00 146.80,358.80"/>
        <lane id="A2A1.150.00_1" index="1" speed="13.89" length="37.20" shape="150.00,396.00 150.00,358.80"/>
    </edge>
    <edge id="A2A3" from="A2" to="A2A3.150.00" priority="-1" shape="151.60,550.00 151.60,700.00">
        <lane id="A2A3_0" index="0" speed="13.89" length="137.20" shape="153.20,558.80 153.20,696.00"/>
    </edge>
    <edge id="A2A3.150.00" from="A2A3.150.00" to="A3" priority="-1" shape="148.40,700.00 148.40,750.00">
        <lane id="A2A3.150.00_0" index="0" speed="13.89" length="37.20" shape="153.20,704.00 153.20,741.20"/>
        <lane id="A2A3.150.00_1" index="1" speed="13.89" length="37.20" shape="150.00,704.00 150.00,741.20"/>
    </edge>
    <edge id="A2B2" from="A2" to="A2B2.150.00" priority="-1" shape="150.00,548.40 300.00,548.40">
        <lane id="A2B2_0" index="0" speed="13.89" length="137.20" shape="158.80,546.80 296.00,546.80"/>
    </edge>
    <edge id="A2B2.150.00" from="A2B2.150.00" to="B2" priority="-1" shape="300.00,551.60 350.00,551.60">
        <lane id="A2B2.150.00_0" index="0" speed="13.89" length="37.20" shape="304.00,546.80 341.20,546.80"/>
        <lane id="A2B2.150.00_1" index="1" speed="13.89" length="37.20" shape="304.00,550.00 341.20,550.00"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1" shape="150.00,551.60 0.00,551.60">
        <lane id="A2left2_0" index="0" speed="13.89" length="141.20" shape="141.20,553.20 0.00,553.20"/>
    </edge>
    <edge id="A3A2" from="A3" to="A3A2.150.00" priority="-1" shape="148.40,750.00 148.40,600.00">
        <lane id="A3A2_0" index="0" speed="13.89" length="137.20" shape="146.80,741.20 146.80,604.00"/>
    </edge>
    <edge id="A3A2.150.00" from="A3A2.150.00" to="A2" priority="-1" shape="151.60,600.00 151.60,550.00">
        <lane id="A3A2.150.00_0" index="0" speed="13.89" length="37.20" shape="146.80,596.00 146.80,558.80"/>
        <lane id="A3A2.150.00_1" index="1" speed="13.89" length="37.20" shape="150.00,596.00 150.00,558.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="A3B3.150.00" priority="-1" shape="150.00,748.40 300.00,748.40">
        <lane id="A3B3_0" index="0" speed="13.89" length="137.20" shape="158.80,746.80 296.00,746.80"/>
    </edge>
    <edge id="A3B3.150.00" from="A3B3.150.00" to="B3" priority="-1" shape="300.00,751.60 350.00,751.60">
        <lane id="A3B3.150.00_0" index="0" speed="13.89" length="37.20" shape="304.00,746.80 341.20,746.80"/>
        <lane id="A3B3.150.00_1" index="1" speed="13.89" length="37.20" shape="304.00,750.00 341.20,750.00"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1" shape="150.00,751.60 0.00,751.60">
        <lane id="A3left3_0" index="0" speed="13.89" length="141.20" shape="141.20,753.20 0.00,753.20"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1" shape="151.60,750.00 151.60,900.00">
        <lane id="A3top0_0" index="0" speed="13.89" length="141.20" shape="153.20,758.80 153.20,900.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="B0A0.150.00" priority="-1" shape="350.00,151.60 200.00,151.60">
        <lane id="B0A0_0" index="0" speed="13.89" length="137.20" shape="341.20,153.20 204.00,153.20"/>
    </edge>
    <edge id="B0A0.150.00" from="B0A0.150.00" to="A0" priority="-1" shape="200.00,148.40 150.00,148.40">
        <lane id="B0A0.150.00_0" index="0" speed="13.89" length="37.20" shape="196.00,153.20 158.80,153.20"/>
        <lane id="B0A0.150.00_1" index="1" speed="13.89" length="37.20" shape="196.00,150.00 158.80,150.00"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.150.00" priority="-1" shape="351.60,150.00 351.60,300.00">
        <lane id="B0B1_0" index="0" speed="13.89" length="137.20" shape="353.20,158.80 353.20,296.00"/>
    </edge>
    <edge id="B0B1.150.00" from="B0B1.150.00" to="B1" priority="-1" shape="348.40,300.00 348.40,350.00">
        <lane id="B0B1.150.00_0" index="0" speed="13.89" length="37.20" shape="353.20,304.00 353.20,341.20"/>
        <lane id="B0B1.150.00_1" index="1" speed="13.89" length="37.20" shape="350.00,304.00 350.00,341.20"/>
    </edge>
    <edge id="B0C0" from="B0" to="B0C0.150.00" priority="-1" shape="350.00,148.40 500.00,148.40">
        <lane id="B0C0_0" index="0" speed="13.89" length="137.20" shape="358.80,146.80 496.00,146.80"/>
    </edge>
    <edge id="B0C0.150.00" from="B0C0.150.00" to="C0" priority="-1" shape="500.00,151.60 550.00,151.60">
        <lane id="B0C0.150.00_0" index="0" speed="13.89" length="37.20" shape="504.00,146.80 541.20,146.80"/>
        <lane id="B0C0.150.00_1" index="1" speed="13.89" length="37.20" shape="504.00,150.00 541.20,150.00"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1" shape="348.40,150.00 348.40,0.00">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="141.20" shape="346.80,141.20 346.80,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.150.00" priority="-1" shape="350.00,351.60 200.00,351.60">
        <lane id="B1A1_0" index="0" speed="13.89" length="137.20" shape="341.20,353.20 204.00,353.20"/>
    </edge>
    <edge id="B1A1.150.00" from="B1A1.150.00" to="A1" priority="-1" shape="200.00,348.40 150.00,348.40">
        <lane id="B1A1.150.00_0" index="0" speed="13.89" length="37.20" shape="196.00,353.20 158.80,353.20"/>
        <lane id="B1A1.150.00_1" index="1" speed="13.89" length="37.20" shape="196.00,350.00 158.80,350.00"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.150.00" priority="-1" shape="348.40,350.00 348.40,200.00">
        <lane id="B1B0_0" index="0" speed="13.89" length="137.20" shape="346.80,341.20 346.80,204.00"/>
    </edge>
    <edge id="B1B0.150.00" from="B1B0.150.00" to="B0" priority="-1" shape="351.60,200.00 351.60,150.00">
        <lane id="B1B0.150.00_0" index="0" speed="13.89" length="37.20" shape="346.80,196.00 346.80,158.80"/>
        <lane id="B1B0.150.00_1" index="1" speed="13.89" length="37.20" shape="350.00,196.00 350.00,158.80"/>
    </edge>
    <edge id="B1B2" from="B1" to="B1B2.150.00" priority="-1" shape="351.60,350.00 351.60,500.00">
        <lane id="B1B2_0" index="0" speed="13.89" length="137.20" shape="353.20,358.80 353.20,496.00"/>
    </edge>
    <edge id="B1B2.150.00" from="B1B2.150.00" to="B2" priority="-1" shape="348.40,500.00 348.40,550.00">
        <lane id="B1B2.150.00_0" index="0" speed="13.89" length="37.20" shape="353.20,504.00 353.20,541.20"/>
        <lane id="B1B2.150.00_1" index="1" speed="13.89" length="37.20" shape="350.00,504.00 350.00,541.20"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.150.00" priority="-1" shape="350.00,348.40 500.00,348.40">
        <lane id="B1C1_0" index="0" speed="13.89" length="137.20" shape="358.80,346.80 496.00,346.80"/>
    </edge>
    <edge id="B1C1.150.00" from="B1C1.150.00" to="C1" priority="-1" shape="500.00,351.60 550.00,351.60">
        <lane id="B1C1.150.00_0" index="0" speed="13.89" length="37.20" shape="504.00,346.80 541.20,346.80"/>
        <lane id="B1C1.150.00_1" index="1" speed="13.89" length="37.20" shape="504.00,350.00 541.20,350.00"/>
    </edge>
    <edge id="B2A2" from="B2" to="B2A2.150.00" priority="-1" shape="350.00,551.60 200.00,551.60">
        <lane id="B2A2_0" index="0" speed="13.89" length="137.20" shape="341.20,553.20 204.00,553.20"/>
    </edge>
    <edge id="B2A2.150.00" from="B2A2.150.00" to="A2" priority="-1" shape="200.00,548.40 150.00,548.40">
        <lane id="B2A2.150.00_0" index="0" speed="13.89" length="37.20" shape="196.00,553.20 158.80,553.20"/>
        <lane id="B2A2.150.00_1" index="1" speed="13.89" length="37.20" shape="196.00,550.00 158.80,550.00"/>
    </edge>
    <edge id="B2B1" from="B2" to="B2B1.150.00" priority="-1" shape="348.40,550.00 348.40,400.00">
        <lane id="B2B1_0" index="0" speed="13.89" length="137.20" shape="346.80,541.20 346.80,404.00"/>
    </edge>
    <edge id="B2B1.150.00" from="B2B1.150.00" to="B1" priority="-1" shape="351.60,400.00 351.60,350.00">
        <lane id="B2B1.150.00_0" index="0" speed="13.89" length="37.20" shape="346.80,396.00 346.80,358.80"/>
        <lane id="B2B1.150.00_1" index="1" speed="13.89" length="37.20" shape="350.00,396.00 350.00,358.80"/>
    </edge>
    <edge id="B2B3" from="B2" to="B2B3.150.00" priority="-1" shape="351.60,550.00 351.60,700.00">
        <lane id="B2B3_0" index="0" speed="13.89" length="137.20" shape="353.20,558.80 353.20,696.00"/>
    </edge>
    <edge id="B2B3.150.00" from="B2B3.150.00" to="B3" priority="-1" shape="348.40,700.00 348.40,750.00">
        <lane id="B2B3.150.00_0" index="0" speed="13.89" length="37.20" shape="353.20,704.00 353.20,741.20"/>
        <lane id="B2B3.150.00_1" index="1" speed="13.89" length="37.20" shape="350.00,704.00 350.00,741.20"/>
    </edge>
    <edge id="B2C2" from="B2" to="B2C2.150.00" priority="-1" shape="350.00,548.40 500.00,548.40">
        <lane id="B2C2_0" index="0" speed="13.89" length="137.20" shape="358.80,546.80 496.00,546.80"/>
    </edge>
    <edge id="B2C2.150.00" from="B2C2.150.00" to="C2" priority="-1" shape="500.00,551.60 550.00,551.60">
        <lane id="B2C2.150.00_0" index="0" speed="13.89" length="37.20" shape="504.00,546.80 541.20,546.80"/>
        <lane id="B2C2.150.00_1" index="1" speed="13.89" length="37.20" shape="504.00,550.00 541.20,550.00"/>
    </edge>
    <edge id="B3A3" from="B3" to="B3A3.150.00" priority="-1" shape="350.00,751.60 200.00,751.60">
        <lane id="B3A3_0" index="0" speed="13.89" length="137.20" shape="341.20,753.20 204.00,753.20"/>
    </edge>
    <edge id="B3A3.150.00" from="B3A3.150.00" to="A3" priority="-1" shape="200.00,748.40 150.00,748.40">
        <lane id="B3A3.150.00_0" index="0" speed="13.89" length="37.20" shape="196.00,753.20 158.80,753.20"/>
        <lane id="B3A3.150.00_1" index="1" speed="13.89" length="37.20" shape="196.00,750.00 158.80,750.00"/>
    </edge>
    <edge id="B3B2" from="B3" to="B3B2.150.00" priority="-1" shape="348.40,750.00 348.40,600.00">
        <lane id="B3B2_0" index="0" speed="13.89" length="137.20" shape="346.80,741.20 346.80,604.00"/>
    </edge>
    <edge id="B3B2.150.00" from="B3B2.150.00" to="B2" priority="-1" shape="351.60,600.00 351.60,550.00">
        <lane id="B3B2.150.00_0" index="0" speed="13.89" length="37.20" shape="346.80,596.00 346.80,558.80"/>
        <lane id="B3B2.150.00_1" index="1" speed="13.89" length="37.20" shape="350.00,596.00 350.00,558.80"/>
    </edge>
    <edge id="B3C3" from="B3" to="B3C3.150.00" priority="-1" shape="350.00,748.40 500.00,748.40">
        <lane id="B3C3_0" index="0" speed="13.89" length="137.20" shape="358.80,746.80 496.00,746.80"/>
    </edge>
    <edge id="B3C3.150.00" from="B3C3.150.00" to="C3" priority="-1" shape="500.00,751.60 550.00,751.60">
        <lane id="B3C3.150.00_0" index="0" speed="13.89" length="37.20" shape="504.00,746.80 541.20,746.80"/>
        <lane id="B3C3.150.00_1" index="1" speed="13.89" length="37.20" shape="504.00,750.00 541.20,750.00"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1" shape="351.60,750.00 351.60,900.00">
        <lane id="B3top1_0" index="0" speed="13.89" length="141.20" shape="353.20,758.80 353.20,900.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.150.00" priority="-1" shape="550.00,151.60 400.00,151.60">
        <lane id="C0B0_0" index="0" speed="13.89" length="137.20" shape="541.20,153.20 404.00,153.20"/>
    </edge>
    <edge id="C0B0.150.00" from="C0B0.150.00" to="B0" priority="-1" shape="400.00,148.40 350.00,148.40">
        <lane id="C0B0.150.00_0" index="0" speed="13.89" length="37.20" shape="396.00,153.20 358.80,153.20"/>
        <lane id="C0B0.150.00_1" index="1" speed="13.89" length="37.20" shape="396.00,150.00 358.80,150.00"/>
    </edge>
    <edge id="C0C1" from="C0" to="C0C1.150.00" priority="-1" shape="551.60,150.00 551.60,300.00">
        <lane id="C0C1_0" index="0" speed="13.89" length="137.20" shape="553.20,158.80 553.20,296.00"/>
    </edge>
    <edge id="C0C1.150.00" from="C0C1.150.00" to="C1" priority="-1" shape="548.40,300.00 548.40,350.00">
        <lane id="C0C1.150.00_0" index="0" speed="13.89" length="37.20" shape="553.20,304.00 553.20,341.20"/>
        <lane id="C0C1.150.00_1" index="1" speed="13.89" length="37.20" shape="550.00,304.00 550.00,341.20"/>
    </edge>
    <edge id="C0D0" from="C0" to="C0D0.150.00" priority="-1" shape="550.00,148.40 700.00,148.40">
        <lane id="C0D0_0" index="0" speed="13.89" length="137.20" shape="558.80,146.80 696.00,146.80"/>
    </edge>
    <edge id="C0D0.150.00" from="C0D0.150.00" to="D0" priority="-1" shape="700.00,151.60 750.00,151.60">
        <lane id="C0D0.150.00_0" index="0" speed="13.89" length="37.20" shape="704.00,146.80 741.20,146.80"/>
        <lane id="C0D0.150.00_1" index="1" speed="13.89" length="37.20" shape="704.00,150.00 741.20,150.00"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1" shape="548.40,150.00 548.40,0.00">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="141.20" shape="546.80,141.20 546.80,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.150.00" priority="-1" shape="550.00,351.60 400.00,351.60">
        <lane id="C1B1_0" index="0" speed="13.89" length="137.20" shape="541.20,353.20 404.00,353.20"/>
    </edge>
    <edge id="C1B1.150.00" from="C1B1.150.00" to="B1" priority="-1" shape="400.00,348.40 350.00,348.40">
        <lane id="C1B1.150.00_0" index="0" speed="13.89" length="37.20" shape="396.00,353.20 358.80,353.20"/>
        <lane id="C1B1.150.00_1" index="1" speed="13.89" length="37.20" shape="396.00,350.00 358.80,350.00"/>
    </edge>
    <edge id="C1C0" from="C1" to="C1C0.150.00" priority="-1" shape="548.40,350.00 548.40,200.00">
        <lane id="C1C0_0" index="0" speed="13.89" length="137.20" shape="546.80,341.20 546.80,204.00"/>
    </edge>
    <edge id="C1C0.150.00" from="C1C0.150.00" to="C0" priority="-1" shape="551.60,200.00 551.60,150.00">
        <lane id="C1C0.150.00_0" index="0" speed="13.89" length="37.20" shape="546.80,196.00 546.80,158.80"/>
        <lane id="C1C0.150.00_1" index="1" speed="13.89" length="37.20" shape="550.00,196.00 550.00,158.80"/>
    </edge>
    <edge id="C1C2" from="C1" to="C1C2.150.00" priority="-1" shape="551.60,350.00 551.60,500.00">
        <lane id="C1C2_0" index="0" speed="13.89" length="137.20" shape="553.20,358.80 553.20,496.00"/>
    </edge>
    <edge id="C1C2.150.00" from="C1C2.150.00" to="C2" priority="-1" shape="548.40,500.00 548.40,550.00">
        <lane id="C1C2.150.00_0" index="0" speed="13.89" length="37.20" shape="553.20,504.00 553.20,541.20"/>
        <lane id="C1C2.150.00_1" index="1" speed="13.89" length="37.20" shape="550.00,504.00 550.00,541.20"/>
    </edge>
    <edge id="C1D1" from="C1" to="C1D1.150.00" priority="-1" shape="550.00,348.40 700.00,348.40">
        <lane id="C1D1_0" index="0" speed="13.89" length="137.20" shape="558.80,346.80 696.00,346.80"/>
    </edge>
    <edge id="C1D1.150.00" from="C1D1.150.00" to="D1" priority="-1" shape="700.00,351.60 750.00,351.60">
        <lane id="C1D1.150.00_0" index="0" speed="13.89" length="37.20" shape="704.00,346.80 741.20,346.80"/>
        <lane id="C1D1.150.00_1" index="1" speed="13.89" length="37.20" shape="704.00,350.00 741.20,350.00"/>
    </edge>
    <edge id="C2B2" from="C2" to="C2B2.150.00" priority="-1" shape="550.00,551.60 400.00,551.60">
        <lane id="C2B2_0" index="0" speed="13.89" length="137.20" shape="541.20,553.20 404.00,553.20"/>
    </edge>
    <edge id="C2B2.150.00" from="C2B2.150.00" to="B2" priority="-1" shape="400.00,548.40 350.00,548.40">
        <lane id="C2B2.150.00_0" index="0" speed="13.89" length="37.20" shape="396.00,553.20 358.80,553.20"/>
        <lane id="C2B2.150.00_1" index="1" speed="13.89" length="37.20" shape="396.00,550.00 358.80,550.00"/>
    </edge>
    <edge id="C2C1" from="C2" to="C2C1.150.00" priority="-1" shape="548.40,550.00 548.40,400.00">
        <lane id="C2C1_0" index="0" speed="13.89" length="137.20" shape="546.80,541.20 546.80,404.00"/>
    </edge>
    <edge id="C2C1.150.00" from="C2C1.150.00" to="C1" priority="-1" shape="551.60,400.00 551.60,350.00">
        <lane id="C2C1.150.00_0" index="0" speed="13.89" length="37.20" shape="546.80,396.00 546.80,358.80"/>
        <lane id="C2C1.150.00_1" index="1" speed="13.89" length="37.20" shape="550.00,396.00 550.00,358.80"/>
    </edge>
    <edge id="C2C3" from="C2" to="C2C3.150.00" priority="-1" shape="551.60,550.00 551.60,700.00">
        <lane id="C2C3_0" index="0" speed="13.89" length="137.20" shape="553.20,558.80 553.20,696.00"/>
    </edge>
    <edge id="C2C3.150.00" from="C2C3.150.00" to="C3" priority="-1" shape="548.40,700.00 548.40,750.00">
        <lane id="C2C3.150.00_0" index="0" speed="13.89" length="37.20" shape="553.20,704.00 553.20,741.20"/>
        <lane id="C2C3.150.00_1" index="1" speed="13.89" length="37.20" shape="550.00,704.00 550.00,741.20"/>
    </edge>
    <edge id="C2D2" from="C2" to="C2D2.150.00" priority="-1" shape="550.00,548.40 700.00,548.40">
        <lane id="C2D2_0" index="0" speed="13.89" length="137.20" shape="558.80,546.80 696.00,546.80"/>
    </edge>
    <edge id="C2D2.150.00" from="C2D2.150.00" to="D2" priority="-1" shape="700.00,551.60 750.00,551.60">
        <lane id="C2D2.150.00_0" index="0" speed="13.89" length="37.20" shape="704.00,546.80 741.20,546.80"/>
        <lane id="C2D2.150.00_1" index="1" speed="13.89" length="37.20" shape="704.00,550.00 741.20,550.00"/>
    </edge>
    <edge id="C3B3" from="C3" to="C3B3.150.00" priority="-1" shape="550.00,751.60 400.00,751.60">
        <lane id="C3B3_0" index="0" speed="13.89" length="137.20" shape="541.20,753.20 404.00,753.20"/>
    </edge>
    <edge id="C3B3.150.00" from="C3B3.150.00" to="B3" priority="-1" shape="400.00,748.40 350.00,748.40">
        <lane id="C3B3.150.00_0" index="0" speed="13.89" length="37.20" shape="396.00,753.20 358.80,753.20"/>
        <lane id="C3B3.150.00_1" index="1" speed="13.89" length="37.20" shape="396.00,750.00 358.80,750.00"/>
    </edge>
    <edge id="C3C2" from="C3" to="C3C2.150.00" priority="-1" shape="548.40,750.00 548.40,600.00">
        <lane id="C3C2_0" index="0" speed="13.89" length="137.20" shape="546.80,741.20 546.80,604.00"/>
    </edge>
    <edge id="C3C2.150.00" from="C3C2.150.00" to="C2" priority="-1" shape="551.60,600.00 551.60,550.00">
        <lane id="C3C2.150.00_0" index="0" speed="13.89" length="37.20" shape="546.80,596.00 546.80,558.80"/>
        <lane id="C3C2.150.00_1" index="1" speed="13.89" length="37.20" shape="550.00,596.00 550.00,558.80"/>
    </edge>
    <edge id="C3D3" from="C3" to="C3D3.150.00" priority="-1" shape="550.00,748.40 700.00,748.40">
        <lane id="C3D3_0" index="0" speed="13.89" length="137.20" shape="558.80,746.80 696.00,746.80"/>
    </edge>
    <edge id="C3D3.150.00" from="C3D3.150.00" to="D3" priority="-1" shape="700.00,751.60 750.00,751.60">
        <lane id="C3D3.150.00_0" index="0" speed="13.89" length="37.20" shape="704.00,746.80 741.20,746.80"/>
        <lane id="C3D3.150.00_1" index="1" speed="13.89" length="37.20" shape="704.00,750.00 741.20,750.00"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1" shape="551.60,750.00 551.60,900.00">
        <lane id="C3top2_0" index="0" speed="13.89" length="141.20" shape="553.20,758.80 553.20,900.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="D0C0.150.00" priority="-1" shape="750.00,151.60 600.00,151.60">
        <lane id="D0C0_0" index="0" speed="13.89" length="137.20" shape="741.20,153.20 604.00,153.20"/>
    </edge>
    <edge id="D0C0.150.00" from="D0C0.150.00" to="C0" priority="-1" shape="600.00,148.40 550.00,148.40">
        <lane id="D0C0.150.00_0" index="0" speed="13.89" length="37.20" shape="596.00,153.20 558.80,153.20"/>
        <lane id="D0C0.150.00_1" index="1" speed="13.89" length="37.20" shape="596.00,150.00 558.80,150.00"/>
    </edge>
    <edge id="D0D1" from="D0" to="D0D1.150.00" priority="-1" shape="751.60,150.00 751.60,300.00">
        <lane id="D0D1_0" index="0" speed="13.89" length="137.20" shape="753.20,158.80 753.20,296.00"/>
    </edge>
    <edge id="D0D1.150.00" from="D0D1.150.00" to="D1" priority="-1" shape="748.40,300.00 748.40,350.00">
        <lane id="D0D1.150.00_0" index="0" speed="13.89" length="37.20" shape="753.20,304.00 753.20,341.20"/>
        <lane id="D0D1.150.00_1" index="1" speed="13.89" length="37.20" shape="750.00,304.00 750.00,341.20"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1" shape="748.40,150.00 748.40,0.00">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="141.20" shape="746.80,141.20 746.80,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1" shape="750.00,148.40 900.00,148.40">
        <lane id="D0right0_0" index="0" speed="13.89" length="141.20" shape="758.80,146.80 900.00,146.80"/>
    </edge>
    <edge id="D1C1" from="D1" to="D1C1.150.00" priority="-1" shape="750.00,351.60 600.00,351.60">
        <lane id="D1C1_0" index="0" speed="13.89" length="137.20" shape="741.20,353.20 604.00,353.20"/>
    </edge>
    <edge id="D1C1.150.00" from="D1C1.150.00" to="C1" priority="-1" shape="600.00,348.40 550.00,348.40">
        <lane id="D1C1.150.00_0" index="0" speed="13.89" length="37.20" shape="596.00,353.20 558.80,353.20"/>
        <lane id="D1C1.150.00_1" index="1" speed="13.89" length="37.20" shape="596.00,350.00 558.80,350.00"/>
    </edge>
    <edge id="D1D0" from="D1" to="D1D0.150.00" priority="-1" shape="748.40,350.00 748.40,200.00">
        <lane id="D1D0_0" index="0" speed="13.89" length="137.20" shape="746.80,341.20 746.80,204.00"/>
    </edge>
    <edge id="D1D0.150.00" from="D1D0.150.00" to="D0" priority="-1" shape="751.60,200.00 751.60,150.00">
        <lane id="D1D0.150.00_0" index="0" speed="13.89" length="37.20" shape="746.80,196.00 746.80,158.80"/>
        <lane id="D1D0.150.00_1" index="1" speed="13.89" length="37.20" shape="750.00,196.00 750.00,158.80"/>
    </edge>
    <edge id="D1D2" from="D1" to="D1D2.150.00" priority="-1" shape="751.60,350.00 751.60,500.00">
        <lane id="D1D2_0" index="0" speed="13.89" length="137.20" shape="753.20,358.80 753.20,496.00"/>
    </edge>
    <edge id="D1D2.150.00" from="D1D2.150.00" to="D2" priority="-1" shape="748.40,500.00 748.40,550.00">
        <lane id="D1D2.150.00_0" index="0" speed="13.89" length="37.20" shape="753.20,504.00 753.20,541.20"/>
        <lane id="D1D2.150.00_1" index="1" speed="13.89" length="37.20" shape="750.00,504.00 750.00,541.20"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1" shape="750.00,348.40 900.00,348.40">
        <lane id="D1right1_0" index="0" speed="13.89" length="141.20" shape="758.80,346.80 900.00,346.80"/>
    </edge>
    <edge id="D2C2" from="D2" to="D2C2.150.00" priority="-1" shape="750.00,551.60 600.00,551.60">
        <lane id="D2C2_0" index="0" speed="13.89" length="137.20" shape="741.20,553.20 604.00,553.20"/>
    </edge>
    <edge id="D2C2.150.00" from="D2C2.150.00" to="C2" priority="-1" shape="600.00,548.40 550.00,548.40">
        <lane id="D2C2.150.00_0" index="0" speed="13.89" length="37.20" shape="596.00,553.20 558.80,553.20"/>
        <lane id="D2C2.150.00_1" index="1" speed="13.89" length="37.20" shape="596.00,550.00 558.80,550.00"/>
    </edge>
    <edge id="D2D1" from="D2" to="D2D1.150.00" priority="-1" shape="748.40,550.00 748.40,400.00">
        <lane id="D2D1_0" index="0" speed="13.89" length="137.20" shape="746.80,541.20 746.80,404.00"/>
    </edge>
    <edge id="D2D1.150.00" from="D2D1.150.00" to="D1" priority="-1" shape="751.60,400.00 751.60,350.00">
        <lane id="D2D1.150.00_0" index="0" speed="13.89" length="37.20" shape="746.80,396.00 746.80,358.80"/>
        <lane id="D2D1.150.00_1" index="1" speed="13.89" length="37.20" shape="750.00,396.00 750.00,358.80"/>
    </edge>
    <edge id="D2D3" from="D2" to="D2D3.150.00" priority="-1" shape="751.60,550.00 751.60,700.00">
        <lane id="D2D3_0" index="0" speed="13.89" length="137.20" shape="753.20,558.80 753.20,696.00"/>
    </edge>
    <edge id="D2D3.150.00" from="D2D3.150.00" to="D3" priority="-1" shape="748.40,700.00 748.40,750.00">
        <lane id="D2D3.150.00_0" index="0" speed="13.89" length="37.20" shape="753.20,704.00 753.20,741.20"/>
        <lane id="D2D3.150.00_1" index="1" speed="13.89" length="37.20" shape="750.00,704.00 750.00,741.20"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1" shape="750.00,548.40 900.00,548.40">
        <lane id="D2right2_0" index="0" speed="13.89" length="141.20" shape="758.80,546.80 900.00,546.80"/>
    </edge>
    <edge id="D3C3" from="D3" to="D3C3.150.00" priority="-1" shape="750.00,751.60 600.00,751.60">
        <lane id="D3C3_0" index="0" speed="13.89" length="137.20" shape="741.20,753.20 604.00,753.20"/>
    </edge>
    <edge id="D3C3.150.00" from="D3C3.150.00" to="C3" priority="-1" shape="600.00,748.40 550.00,748.40">
        <lane id="D3C3.150.00_0" index="0" speed="13.89" length="37.20" shape="596.00,753.20 558.80,753.20"/>
        <lane id="D3C3.150.00_1" index="1" speed="13.89" length="37.20" shape="596.00,750.00 558.80,750.00"/>
    </edge>
    <edge id="D3D2" from="D3" to="D3D2.150.00" priority="-1" shape="748.40,750.00 748.40,600.00">
        <lane id="D3D2_0" index="0" speed="13.89" length="137.20" shape="746.80,741.20 746.80,604.00"/>
    </edge>
    <edge id="D3D2.150.00" from="D3D2.150.00" to="D2" priority="-1" shape="751.60,600.00 751.60,550.00">
        <lane id="D3D2.150.00_0" index="0" speed="13.89" length="37.20" shape="746.80,596.00 746.80,558.80"/>
        <lane id="D3D2.150.00_1" index="1" speed="13.89" length="37.20" shape="750.00,596.00 750.00,558.80"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1" shape="750.00,748.40 900.00,748.40">
        <lane id="D3right3_0" index="0" speed="13.89" length="141.20" shape="758.80,746.80 900.00,746.80"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1" shape="751.60,750.00 751.60,900.00">
        <lane id="D3top3_0" index="0" speed="13.89" length="141.20" shape="753.20,758.80 753.20,900.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="bottom0A0.100.00" priority="-1" shape="151.60,0.00 151.60,100.00">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="96.00" shape="153.20,0.00 153.20,96.00"/>
    </edge>
    <edge id="bottom0A0.100.00" from="bottom0A0.100.00" to="A0" priority="-1" shape="148.40,100.00 148.40,150.00">
        <lane id="bottom0A0.100.00_0" index="0" speed="13.89" length="37.20" shape="153.20,104.00 153.20,141.20"/>
        <lane id="bottom0A0.100.00_1" index="1" speed="13.89" length="37.20" shape="150.00,104.00 150.00,141.20"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="bottom1B0.100.00" priority="-1" shape="351.60,0.00 351.60,100.00">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="96.00" shape="353.20,0.00 353.20,96.00"/>
    </edge>
    <edge id="bottom1B0.100.00" from="bottom1B0.100.00" to="B0" priority="-1" shape="348.40,100.00 348.40,150.00">
        <lane id="bottom1B0.100.00_0" index="0" speed="13.89" length="37.20" shape="353.20,104.00 353.20,141.20"/>
        <lane id="bottom1B0.100.00_1" index="1" speed="13.89" length="37.20" shape="350.00,104.00 350.00,141.20"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="bottom2C0.100.00" priority="-1" shape="551.60,0.00 551.60,100.00">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="96.00" shape="553.20,0.00 553.20,96.00"/>
    </edge>
    <edge id="bottom2C0.100.00" from="bottom2C0.100.00" to="C0" priority="-1" shape="548.40,100.00 548.40,150.00">
        <lane id="bottom2C0.100.00_0" index="0" speed="13.89" length="37.20" shape="553.20,104.00 553.20,141.20"/>
        <lane id="bottom2C0.100.00_1" index="1" speed="13.89" length="37.20" shape="550.00,104.00 550.00,141.20"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="bottom3D0.100.00" priority="-1" shape="751.60,0.00 751.60,100.00">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="96.00" shape="753.20,0.00 753.20,96.00"/>
    </edge>
    <edge id="bottom3D0.100.00" from="bottom3D0.100.00" to="D0" priority="-1" shape="748.40,100.00 748.40,150.00">
        <lane id="bottom3D0.100.00_0" index="0" speed="13.89" length="37.20" shape="753.20,104.00 753.20,141.20"/>
        <lane id="bottom3D0.100.00_1" index="1" speed="13.89" length="37.20" shape="750.00,104.00 750.00,141.20"/>
    </edge>
    <edge id="left0A0" from="left0" to="left0A0.100.00" priority="-1" shape="0.00,148.40 100.00,148.40">
        <lane id="left0A0_0" index="0" speed="13.89" length="96.00" shape="0.00,146.80 96.00,146.80"/>
    </edge>
    <edge id="left0A0.100.00" from="left0A0.100.00" to="A0" priority="-1" shape="100.00,151.60 150.00,151.60">
        <lane id="left0A0.100.00_0" index="0" speed="13.89" length="37.20" shape="104.00,146.80 141.20,146.80"/>
        <lane id="left0A0.100.00_1" index="1" speed="13.89" length="37.20" shape="104.00,150.00 141.20,150.00"/>
    </edge>
    <edge id="left1A1" from="left1" to="left1A1.100.00" priority="-1" shape="0.00,348.40 100.00,348.40">
        <lane id="left1A1_0" index="0" speed="13.89" length="96.00" shape="0.00,346.80 96.00,346.80"/>
    </edge>
    <edge id="left1A1.100.00" from="left1A1.100.00" to="A1" priority="-1" shape="100.00,351.60 150.00,351.60">
        <lane id="left1A1.100.00_0" index="0" speed="13.89" length="37.20" shape="104.00,346.80 141.20,346.80"/>
        <lane id="left1A1.100.00_1" index="1" speed="13.89" length="37.20" shape="104.00,350.00 141.20,350.00"/>
    </edge>
    <edge id="left2A2" from="left2" to="left2A2.100.00" priority="-1" shape="0.00,548.40 100.00,548.40">
        <lane id="left2A2_0" index="0" speed="13.89" length="96.00" shape="0.00,546.80 96.00,546.80"/>
    </edge>
    <edge id="left2A2.100.00" from="left2A2.100.00" to="A2" priority="-1" shape="100.00,551.60 150.00,551.60">
        <lane id="left2A2.100.00_0" index="0" speed="13.89" length="37.20" shape="104.00,546.80 141.20,546.80"/>
        <lane id="left2A2.100.00_1" index="1" speed="13.89" length="37.20" shape="104.00,550.00 141.20,550.00"/>
    </edge>
    <edge id="left3A3" from="left3" to="left3A3.100.00" priority="-1" shape="0.00,748.40 100.00,748.40">
        <lane id="left3A3_0" index="0" speed="13.89" length="96.00" shape="0.00,746.80 96.00,746.80"/>
    </edge>
    <edge id="left3A3.100.00" from="left3A3.100.00" to="A3" priority="-1" shape="100.00,751.60 150.00,751.60">
        <lane id="left3A3.100.00_0" index="0" speed="13.89" length="37.20" shape="104.00,746.80 141.20,746.80"/>
        <lane id="left3A3.100.00_1" index="1" speed="13.89" length="37.20" shape="104.00,750.00 141.20,750.00"/>
    </edge>
    <edge id="right0D0" from="right0" to="right0D0.100.00" priority="-1" shape="900.00,151.60 800.00,151.60">
        <lane id="right0D0_0" index="0" speed="13.89" length="96.00" shape="900.00,153.20 804.00,153.20"/>
    </edge>
    <edge id="right0D0.100.00" from="right0D0.100.00" to="D0" priority="-1" shape="800.00,148.40 750.00,148.40">
        <lane id="right0D0.100.00_0" index="0" speed="13.89" length="37.20" shape="796.00,153.20 758.80,153.20"/>
        <lane id="right0D0.100.00_1" index="1" speed="13.89" length="37.20" shape="796.00,150.00 758.80,150.00"/>
    </edge>
    <edge id="right1D1" from="right1" to="right1D1.100.00" priority="-1" shape="900.00,351.60 800.00,351.60">
        <lane id="right1D1_0" index="0" speed="13.89" length="96.00" shape="900.00,353.20 804.00,353.20"/>
    </edge>
    <edge id="right1D1.100.00" from="right1D1.100.00" to="D1" priority="-1" shape="800.00,348.40 750.00,348.40">
        <lane id="right1D1.100.00_0" index="0" speed="13.89" length="37.20" shape="796.00,353.20 758.80,353.20"/>
        <lane id="right1D1.100.00_1" index="1" speed="13.89" length="37.20" shape="796.00,350.00 758.80,350.00"/>
    </edge>
    <edge id="right2D2" from="right2" to="right2D2.100.00" priority="-1" shape="900.00,551.60 800.00,551.60">
        <lane id="right2D2_0" index="0" speed="13.89" length="96.00" shape="900.00,553.20 804.00,553.20"/>
    </edge>
    <edge id="right2D2.100.00" from="right2D2.100.00" to="D2" priority="-1" shape="800.00,548.40 750.00,548.40">
        <lane id="right2D2.100.00_0" index="0" speed="13.89" length="37.20" shape="796.00,553.20 758.80,553.20"/>
        <lane id="right2D2.100.00_1" index="1" speed="13.89" length="37.20" shape="796.00,550.00 758.80,550.00"/>
    </edge>
    <edge id="right3D3" from="right3" to="right3D3.100.00" priority="-1" shape="900.00,751.60 800.00,751.60">
        <lane id="right3D3_0" index="0" speed="13.89" length="96.00" shape="900.00,753.20 804.00,753.20"/>
    </edge>
    <edge id="right3D3.100.00" from="right3D3.100.00" to="D3" priority="-1" shape="800.00,748.40 750.00,748.40">
        <lane id="right3D3.100.00_0" index="0" speed="13.89" length="37.20" shape="796.00,753.20 758.80,753.20"/>
        <lane id="right3D3.100.00_1" index="1" speed="13.89" length="37.20" shape="796.00,750.00 758.80,750.00"/>
    </edge>
    <edge id="top0A3" from="top0" to="top0A3.100.00" priority="-1" shape="148.40,900.00 148.40,800.00">
        <lane id="top0A3_0" index="0" speed="13.89" length="96.00" shape="146.80,900.00 146.80,804.00"/>
    </edge>
    <edge id="top0A3.100.00" from="top0A3.100.00" to="A3" priority="-1" shape="151.60,800.00 151.60,750.00">
        <lane id="top0A3.100.00_0" index="0" speed="13.89" length="37.20" shape="146.80,796.00 146.80,758.80"/>
        <lane id="top0A3.100.00_1" index="1" speed="13.89" length="37.20" shape="150.00,796.00 150.00,758.80"/>
    </edge>
    <edge id="top1B3" from="top1" to="top1B3.100.00" priority="-1" shape="348.40,900.00 348.40,800.00">
        <lane id="top1B3_0" index="0" speed="13.89" length="96.00" shape="346.80,900.00 346.80,804.00"/>
    </edge>
    <edge id="top1B3.100.00" from="top1B3.100.00" to="B3" priority="-1" shape="351.60,800.00 351.60,750.00">
        <lane id="top1B3.100.00_0" index="0" speed="13.89" length="37.20" shape="346.80,796.00 346.80,758.80"/>
        <lane id="top1B3.100.00_1" index="1" speed="13.89" length="37.20" shape="350.00,796.00 350.00,758.80"/>
    </edge>
    <edge id="top2C3" from="top2" to="top2C3.100.00" priority="-1" shape="548.40,900.00 548.40,800.00">
        <lane id="top2C3_0" index="0" speed="13.89" length="96.00" shape="546.80,900.00 546.80,804.00"/>
    </edge>
    <edge id="top2C3.100.00" from="top2C3.100.00" to="C3" priority="-1" shape="551.60,800.00 551.60,750.00">
        <lane id="top2C3.100.00_0" index="0" speed="13.89" length="37.20" shape="546.80,796.00 546.80,758.80"/>
        <lane id="top2C3.100.00_1" index="1" speed="13.89" length="37.20" shape="550.00,796.00 550.00,758.80"/>
    </edge>
    <edge id="top3D3" from="top3" to="top3D3.100.00" priority="-1" shape="748.40,900.00 748.40,800.00">
        <lane id="top3D3_0" index="0" speed="13.89" length="96.00" shape="746.80,900.00 746.80,804.00"/>
    </edge>
    <edge id="top3D3.100.00" from="top3D3.100.00" to="D3" priority="-1" shape="751.60,800.00 751.60,750.00">
        <lane id="top3D3.100.00_0" index="0" speed="13.89" length="37.20" shape="746.80,796.00 746.80,758.80"/>
        <lane id="top3D3.100.00_1" index="1" speed="13.89" length="37.20" shape="750.00,796.00 750.00,758.80"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="150.00" y="150.00" incLanes="A1A0.150.00_0 A1A0.150.00_1 B0A0.150.00_0 B0A0.150.00_1 bottom0A0.100.00_0 bottom0A0.100.00_1 left0A0.100.00_0 left0A0.100.00_1" intLanes=":A0_0_0 :A0_1_0 :A0_12_0 :A0_3_0 :A0_4_0 :A0_13_0 :A0_6_0 :A0_7_0 :A0_14_0 :A0_9_0 :A0_10_0 :A0_15_0" shape="145.20,158.80 154.80,158.80 155.24,156.58 155.80,155.80 156.58,155.24 157.58,154.91 158.80,154.80 158.80,145.20 156.58,144.76 155.80,144.20 155.24,143.42 154.91,142.42 154.80,141.20 145.20,141.20 144.76,143.42 144.20,144.20 143.42,144.76 142.42,145.09 141.20,145.20 141.20,154.80 143.42,155.24 144.20,155.80 144.76,156.58 145.09,157.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="A0A1.150.00" type="priority" x="150.00" y="300.00" incLanes="A0A1_0" intLanes=":A0A1.150.00_0_0 :A0A1.150.00_0_1" shape="148.40,304.00 154.80,304.00 154.80,296.00 151.60,296.00 150.77,299.03 149.23,300.97 148.64,302.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A0B0.150.00" type="priority" x="300.00" y="150.00" incLanes="A0B0_0" intLanes=":A0B0.150.00_0_0 :A0B0.150.00_0_1" shape="304.00,151.60 304.00,145.20 296.00,145.20 296.00,148.40 299.03,149.23 300.97,150.77 302.21,151.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="150.00" y="350.00" incLanes="A2A1.150.00_0 A2A1.150.00_1 B1A1.150.00_0 B1A1.150.00_1 A0A1.150.00_0 A0A1.150.00_1 left1A1.100.00_0 left1A1.100.00_1" intLanes=":A1_0_0 :A1_1_0 :A1_12_0 :A1_3_0 :A1_4_0 :A1_13_0 :A1_6_0 :A1_7_0 :A1_14_0 :A1_9_0 :A1_10_0 :A1_15_0" shape="145.20,358.80 154.80,358.80 155.24,356.58 155.80,355.80 156.58,355.24 157.58,354.91 158.80,354.80 158.80,345.20 156.58,344.76 155.80,344.20 155.24,343.42 154.91,342.42 154.80,341.20 145.20,341.20 144.76,343.42 144.20,344.20 143.42,344.76 142.42,345.09 141.20,345.20 141.20,354.80 143.42,355.24 144.20,355.80 144.76,356.58 145.09,357.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="A1A0.150.00" type="priority" x="150.00" y="200.00" incLanes="A1A0_0" intLanes=":A1A0.150.00_0_0 :A1A0.150.00_0_1" shape="145.20,204.00 148.40,204.00 149.23,200.97 150.77,199.03 151.36,197.79 151.60,196.00 145.20,196.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1A2.150.00" type="priority" x="150.00" y="500.00" incLanes="A1A2_0" intLanes=":A1A2.150.00_0_0 :A1A2.150.00_0_1" shape="148.40,504.00 154.80,504.00 154.80,496.00 151.60,496.00 150.77,499.03 149.23,500.97 148.64,502.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1B1.150.00" type="priority" x="300.00" y="350.00" incLanes="A1B1_0" intLanes=":A1B1.150.00_0_0 :A1B1.150.00_0_1" shape="304.00,351.60 304.00,345.20 296.00,345.20 296.00,348.40 299.03,349.23 300.97,350.77 302.21,351.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="150.00" y="550.00" incLanes="A3A2.150.00_0 A3A2.150.00_1 B2A2.150.00_0 B2A2.150.00_1 A1A2.150.00_0 A1A2.150.00_1 left2A2.100.00_0 left2A2.100.00_1" intLanes=":A2_0_0 :A2_1_0 :A2_12_0 :A2_3_0 :A2_4_0 :A2_13_0 :A2_6_0 :A2_7_0 :A2_14_0 :A2_9_0 :A2_10_0 :A2_15_0" shape="145.20,558.80 154.80,558.80 155.24,556.58 155.80,555.80 156.58,555.24 157.58,554.91 158.80,554.80 158.80,545.20 156.58,544.76 155.80,544.20 155.24,543.42 154.91,542.42 154.80,541.20 145.20,541.20 144.76,543.42 144.20,544.20 143.42,544.76 142.42,545.09 141.20,545.20 141.20,554.80 143.42,555.24 144.20,555.80 144.76,556.58 145.09,557.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="A2A1.150.00" type="priority" x="150.00" y="400.00" incLanes="A2A1_0" intLanes=":A2A1.150.00_0_0 :A2A1.150.00_0_1" shape="145.20,404.00 148.40,404.00 149.23,400.97 150.77,399.03 151.36,397.79 151.60,396.00 145.20,396.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A2A3.150.00" type="priority" x="150.00" y="700.00" incLanes="A2A3_0" intLanes=":A2A3.150.00_0_0 :A2A3.150.00_0_1" shape="148.40,704.00 154.80,704.00 154.80,696.00 151.60,696.00 150.77,699.03 149.23,700.97 148.64,702.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A2B2.150.00" type="priority" x="300.00" y="550.00" incLanes="A2B2_0" intLanes=":A2B2.150.00_0_0 :A2B2.150.00_0_1" shape="304.00,551.60 304.00,545.20 296.00,545.20 296.00,548.40 299.03,549.23 300.97,550.77 302.21,551.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="150.00" y="750.00" incLanes="top0A3.100.00_0 top0A3.100.00_1 B3A3.150.00_0 B3A3.150.00_1 A2A3.150.00_0 A2A3.150.00_1 left3A3.100.00_0 left3A3.100.00_1" intLanes=":A3_0_0 :A3_1_0 :A3_12_0 :A3_3_0 :A3_4_0 :A3_13_0 :A3_6_0 :A3_7_0 :A3_14_0 :A3_9_0 :A3_10_0 :A3_15_0" shape="145.20,758.80 154.80,758.80 155.24,756.58 155.80,755.80 156.58,755.24 157.58,754.91 158.80,754.80 158.80,745.20 156.58,744.76 155.80,744.20 155.24,743.42 154.91,742.42 154.80,741.20 145.20,741.20 144.76,743.42 144.20,744.20 143.42,744.76 142.42,745.09 141.20,745.20 141.20,754.80 143.42,755.24 144.20,755.80 144.76,756.58 145.09,757.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="A3A2.150.00" type="priority" x="150.00" y="600.00" incLanes="A3A2_0" intLanes=":A3A2.150.00_0_0 :A3A2.150.00_0_1" shape="145.20,604.00 148.40,604.00 149.23,600.97 150.77,599.03 151.36,597.79 151.60,596.00 145.20,596.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A3B3.150.00" type="priority" x="300.00" y="750.00" incLanes="A3B3_0" intLanes=":A3B3.150.00_0_0 :A3B3.150.00_0_1" shape="304.00,751.60 304.00,745.20 296.00,745.20 296.00,748.40 299.03,749.23 300.97,750.77 302.21,751.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="350.00" y="150.00" incLanes="B1B0.150.00_0 B1B0.150.00_1 C0B0.150.00_0 C0B0.150.00_1 bottom1B0.100.00_0 bottom1B0.100.00_1 A0B0.150.00_0 A0B0.150.00_1" intLanes=":B0_0_0 :B0_1_0 :B0_12_0 :B0_3_0 :B0_4_0 :B0_13_0 :B0_6_0 :B0_7_0 :B0_14_0 :B0_9_0 :B0_10_0 :B0_15_0" shape="345.20,158.80 354.80,158.80 355.24,156.58 355.80,155.80 356.58,155.24 357.58,154.91 358.80,154.80 358.80,145.20 356.58,144.76 355.80,144.20 355.24,143.42 354.91,142.42 354.80,141.20 345.20,141.20 344.76,143.42 344.20,144.20 343.42,144.76 342.42,145.09 341.20,145.20 341.20,154.80 343.42,155.24 344.20,155.80 344.76,156.58 345.09,157.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="B0A0.150.00" type="priority" x="200.00" y="150.00" incLanes="B0A0_0" intLanes=":B0A0.150.00_0_0 :B0A0.150.00_0_1" shape="204.00,154.80 204.00,151.60 200.97,150.77 199.03,149.23 197.79,148.64 196.00,148.40 196.00,154.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0B1.150.00" type="priority" x="350.00" y="300.00" incLanes="B0B1_0" intLanes=":B0B1.150.00_0_0 :B0B1.150.00_0_1" shape="348.40,304.00 354.80,304.00 354.80,296.00 351.60,296.00 350.77,299.03 349.23,300.97 348.64,302.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0C0.150.00" type="priority" x="500.00" y="150.00" incLanes="B0C0_0" intLanes=":B0C0.150.00_0_0 :B0C0.150.00_0_1" shape="504.00,151.60 504.00,145.20 496.00,145.20 496.00,148.40 499.03,149.23 500.97,150.77 502.21,151.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="350.00" y="350.00" incLanes="B2B1.150.00_0 B2B1.150.00_1 C1B1.150.00_0 C1B1.150.00_1 B0B1.150.00_0 B0B1.150.00_1 A1B1.150.00_0 A1B1.150.00_1" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_13_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_9_0 :B1_10_0 :B1_15_0" shape="345.20,358.80 354.80,358.80 355.24,356.58 355.80,355.80 356.58,355.24 357.58,354.91 358.80,354.80 358.80,345.20 356.58,344.76 355.80,344.20 355.24,343.42 354.91,342.42 354.80,341.20 345.20,341.20 344.76,343.42 344.20,344.20 343.42,344.76 342.42,345.09 341.20,345.20 341.20,354.80 343.42,355.24 344.20,355.80 344.76,356.58 345.09,357.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="B1A1.150.00" type="priority" x="200.00" y="350.00" incLanes="B1A1_0" intLanes=":B1A1.150.00_0_0 :B1A1.150.00_0_1" shape="204.00,354.80 204.00,351.60 200.97,350.77 199.03,349.23 197.79,348.64 196.00,348.40 196.00,354.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B1B0.150.00" type="priority" x="350.00" y="200.00" incLanes="B1B0_0" intLanes=":B1B0.150.00_0_0 :B1B0.150.00_0_1" shape="345.20,204.00 348.40,204.00 349.23,200.97 350.77,199.03 351.36,197.79 351.60,196.00 345.20,196.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B1B2.150.00" type="priority" x="350.00" y="500.00" incLanes="B1B2_0" intLanes=":B1B2.150.00_0_0 :B1B2.150.00_0_1" shape="348.40,504.00 354.80,504.00 354.80,496.00 351.60,496.00 350.77,499.03 349.23,500.97 348.64,502.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B1C1.150.00" type="priority" x="500.00" y="350.00" incLanes="B1C1_0" intLanes=":B1C1.150.00_0_0 :B1C1.150.00_0_1" shape="504.00,351.60 504.00,345.20 496.00,345.20 496.00,348.40 499.03,349.23 500.97,350.77 502.21,351.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="350.00" y="550.00" incLanes="B3B2.150.00_0 B3B2.150.00_1 C2B2.150.00_0 C2B2.150.00_1 B1B2.150.00_0 B1B2.150.00_1 A2B2.150.00_0 A2B2.150.00_1" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_13_0 :B2_6_0 :B2_7_0 :B2_14_0 :B2_9_0 :B2_10_0 :B2_15_0" shape="345.20,558.80 354.80,558.80 355.24,556.58 355.80,555.80 356.58,555.24 357.58,554.91 358.80,554.80 358.80,545.20 356.58,544.76 355.80,544.20 355.24,543.42 354.91,542.42 354.80,541.20 345.20,541.20 344.76,543.42 344.20,544.20 343.42,544.76 342.42,545.09 341.20,545.20 341.20,554.80 343.42,555.24 344.20,555.80 344.76,556.58 345.09,557.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="B2A2.150.00" type="priority" x="200.00" y="550.00" incLanes="B2A2_0" intLanes=":B2A2.150.00_0_0 :B2A2.150.00_0_1" shape="204.00,554.80 204.00,551.60 200.97,550.77 199.03,549.23 197.79,548.64 196.00,548.40 196.00,554.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B2B1.150.00" type="priority" x="350.00" y="400.00" incLanes="B2B1_0" intLanes=":B2B1.150.00_0_0 :B2B1.150.00_0_1" shape="345.20,404.00 348.40,404.00 349.23,400.97 350.77,399.03 351.36,397.79 351.60,396.00 345.20,396.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B2B3.150.00" type="priority" x="350.00" y="700.00" incLanes="B2B3_0" intLanes=":B2B3.150.00_0_0 :B2B3.150.00_0_1" shape="348.40,704.00 354.80,704.00 354.80,696.00 351.60,696.00 350.77,699.03 349.23,700.97 348.64,702.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B2C2.150.00" type="priority" x="500.00" y="550.00" incLanes="B2C2_0" intLanes=":B2C2.150.00_0_0 :B2C2.150.00_0_1" shape="504.00,551.60 504.00,545.20 496.00,545.20 496.00,548.40 499.03,549.23 500.97,550.77 502.21,551.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="350.00" y="750.00" incLanes="top1B3.100.00_0 top1B3.100.00_1 C3B3.150.00_0 C3B3.150.00_1 B2B3.150.00_0 B2B3.150.00_1 A3B3.150.00_0 A3B3.150.00_1" intLanes=":B3_0_0 :B3_1_0 :B3_12_0 :B3_3_0 :B3_4_0 :B3_13_0 :B3_6_0 :B3_7_0 :B3_14_0 :B3_9_0 :B3_10_0 :B3_15_0" shape="345.20,758.80 354.80,758.80 355.24,756.58 355.80,755.80 356.58,755.24 357.58,754.91 358.80,754.80 358.80,745.20 356.58,744.76 355.80,744.20 355.24,743.42 354.91,742.42 354.80,741.20 345.20,741.20 344.76,743.42 344.20,744.20 343.42,744.76 342.42,745.09 341.20,745.20 341.20,754.80 343.42,755.24 344.20,755.80 344.76,756.58 345.09,757.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="B3A3.150.00" type="priority" x="200.00" y="750.00" incLanes="B3A3_0" intLanes=":B3A3.150.00_0_0 :B3A3.150.00_0_1" shape="204.00,754.80 204.00,751.60 200.97,750.77 199.03,749.23 197.79,748.64 196.00,748.40 196.00,754.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B3B2.150.00" type="priority" x="350.00" y="600.00" incLanes="B3B2_0" intLanes=":B3B2.150.00_0_0 :B3B2.150.00_0_1" shape="345.20,604.00 348.40,604.00 349.23,600.97 350.77,599.03 351.36,597.79 351.60,596.00 345.20,596.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B3C3.150.00" type="priority" x="500.00" y="750.00" incLanes="B3C3_0" intLanes=":B3C3.150.00_0_0 :B3C3.150.00_0_1" shape="504.00,751.60 504.00,745.20 496.00,745.20 496.00,748.40 499.03,749.23 500.97,750.77 502.21,751.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="550.00" y="150.00" incLanes="C1C0.150.00_0 C1C0.150.00_1 D0C0.150.00_0 D0C0.150.00_1 bottom2C0.100.00_0 bottom2C0.100.00_1 B0C0.150.00_0 B0C0.150.00_1" intLanes=":C0_0_0 :C0_1_0 :C0_12_0 :C0_3_0 :C0_4_0 :C0_13_0 :C0_6_0 :C0_7_0 :C0_14_0 :C0_9_0 :C0_10_0 :C0_15_0" shape="545.20,158.80 554.80,158.80 555.24,156.58 555.80,155.80 556.58,155.24 557.58,154.91 558.80,154.80 558.80,145.20 556.58,144.76 555.80,144.20 555.24,143.42 554.91,142.42 554.80,141.20 545.20,141.20 544.76,143.42 544.20,144.20 543.42,144.76 542.42,145.09 541.20,145.20 541.20,154.80 543.42,155.24 544.20,155.80 544.76,156.58 545.09,157.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="C0B0.150.00" type="priority" x="400.00" y="150.00" incLanes="C0B0_0" intLanes=":C0B0.150.00_0_0 :C0B0.150.00_0_1" shape="404.00,154.80 404.00,151.60 400.97,150.77 399.03,149.23 397.79,148.64 396.00,148.40 396.00,154.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C0C1.150.00" type="priority" x="550.00" y="300.00" incLanes="C0C1_0" intLanes=":C0C1.150.00_0_0 :C0C1.150.00_0_1" shape="548.40,304.00 554.80,304.00 554.80,296.00 551.60,296.00 550.77,299.03 549.23,300.97 548.64,302.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C0D0.150.00" type="priority" x="700.00" y="150.00" incLanes="C0D0_0" intLanes=":C0D0.150.00_0_0 :C0D0.150.00_0_1" shape="704.00,151.60 704.00,145.20 696.00,145.20 696.00,148.40 699.03,149.23 700.97,150.77 702.21,151.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="550.00" y="350.00" incLanes="C2C1.150.00_0 C2C1.150.00_1 D1C1.150.00_0 D1C1.150.00_1 C0C1.150.00_0 C0C1.150.00_1 B1C1.150.00_0 B1C1.150.00_1" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_13_0 :C1_6_0 :C1_7_0 :C1_14_0 :C1_9_0 :C1_10_0 :C1_15_0" shape="545.20,358.80 554.80,358.80 555.24,356.58 555.80,355.80 556.58,355.24 557.58,354.91 558.80,354.80 558.80,345.20 556.58,344.76 555.80,344.20 555.24,343.42 554.91,342.42 554.80,341.20 545.20,341.20 544.76,343.42 544.20,344.20 543.42,344.76 542.42,345.09 541.20,345.20 541.20,354.80 543.42,355.24 544.20,355.80 544.76,356.58 545.09,357.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="C1B1.150.00" type="priority" x="400.00" y="350.00" incLanes="C1B1_0" intLanes=":C1B1.150.00_0_0 :C1B1.150.00_0_1" shape="404.00,354.80 404.00,351.60 400.97,350.77 399.03,349.23 397.79,348.64 396.00,348.40 396.00,354.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C1C0.150.00" type="priority" x="550.00" y="200.00" incLanes="C1C0_0" intLanes=":C1C0.150.00_0_0 :C1C0.150.00_0_1" shape="545.20,204.00 548.40,204.00 549.23,200.97 550.77,199.03 551.36,197.79 551.60,196.00 545.20,196.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C1C2.150.00" type="priority" x="550.00" y="500.00" incLanes="C1C2_0" intLanes=":C1C2.150.00_0_0 :C1C2.150.00_0_1" shape="548.40,504.00 554.80,504.00 554.80,496.00 551.60,496.00 550.77,499.03 549.23,500.97 548.64,502.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C1D1.150.00" type="priority" x="700.00" y="350.00" incLanes="C1D1_0" intLanes=":C1D1.150.00_0_0 :C1D1.150.00_0_1" shape="704.00,351.60 704.00,345.20 696.00,345.20 696.00,348.40 699.03,349.23 700.97,350.77 702.21,351.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="550.00" y="550.00" incLanes="C3C2.150.00_0 C3C2.150.00_1 D2C2.150.00_0 D2C2.150.00_1 C1C2.150.00_0 C1C2.150.00_1 B2C2.150.00_0 B2C2.150.00_1" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_13_0 :C2_6_0 :C2_7_0 :C2_14_0 :C2_9_0 :C2_10_0 :C2_15_0" shape="545.20,558.80 554.80,558.80 555.24,556.58 555.80,555.80 556.58,555.24 557.58,554.91 558.80,554.80 558.80,545.20 556.58,544.76 555.80,544.20 555.24,543.42 554.91,542.42 554.80,541.20 545.20,541.20 544.76,543.42 544.20,544.20 543.42,544.76 542.42,545.09 541.20,545.20 541.20,554.80 543.42,555.24 544.20,555.80 544.76,556.58 545.09,557.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="C2B2.150.00" type="priority" x="400.00" y="550.00" incLanes="C2B2_0" intLanes=":C2B2.150.00_0_0 :C2B2.150.00_0_1" shape="404.00,554.80 404.00,551.60 400.97,550.77 399.03,549.23 397.79,548.64 396.00,548.40 396.00,554.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C2C1.150.00" type="priority" x="550.00" y="400.00" incLanes="C2C1_0" intLanes=":C2C1.150.00_0_0 :C2C1.150.00_0_1" shape="545.20,404.00 548.40,404.00 549.23,400.97 550.77,399.03 551.36,397.79 551.60,396.00 545.20,396.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C2C3.150.00" type="priority" x="550.00" y="700.00" incLanes="C2C3_0" intLanes=":C2C3.150.00_0_0 :C2C3.150.00_0_1" shape="548.40,704.00 554.80,704.00 554.80,696.00 551.60,696.00 550.77,699.03 549.23,700.97 548.64,702.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C2D2.150.00" type="priority" x="700.00" y="550.00" incLanes="C2D2_0" intLanes=":C2D2.150.00_0_0 :C2D2.150.00_0_1" shape="704.00,551.60 704.00,545.20 696.00,545.20 696.00,548.40 699.03,549.23 700.97,550.77 702.21,551.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="550.00" y="750.00" incLanes="top2C3.100.00_0 top2C3.100.00_1 D3C3.150.00_0 D3C3.150.00_1 C2C3.150.00_0 C2C3.150.00_1 B3C3.150.00_0 B3C3.150.00_1" intLanes=":C3_0_0 :C3_1_0 :C3_12_0 :C3_3_0 :C3_4_0 :C3_13_0 :C3_6_0 :C3_7_0 :C3_14_0 :C3_9_0 :C3_10_0 :C3_15_0" shape="545.20,758.80 554.80,758.80 555.24,756.58 555.80,755.80 556.58,755.24 557.58,754.91 558.80,754.80 558.80,745.20 556.58,744.76 555.80,744.20 555.24,743.42 554.91,742.42 554.80,741.20 545.20,741.20 544.76,743.42 544.20,744.20 543.42,744.76 542.42,745.09 541.20,745.20 541.20,754.80 543.42,755.24 544.20,755.80 544.76,756.58 545.09,757.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="C3B3.150.00" type="priority" x="400.00" y="750.00" incLanes="C3B3_0" intLanes=":C3B3.150.00_0_0 :C3B3.150.00_0_1" shape="404.00,754.80 404.00,751.60 400.97,750.77 399.03,749.23 397.79,748.64 396.00,748.40 396.00,754.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C3C2.150.00" type="priority" x="550.00" y="600.00" incLanes="C3C2_0" intLanes=":C3C2.150.00_0_0 :C3C2.150.00_0_1" shape="545.20,604.00 548.40,604.00 549.23,600.97 550.77,599.03 551.36,597.79 551.60,596.00 545.20,596.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C3D3.150.00" type="priority" x="700.00" y="750.00" incLanes="C3D3_0" intLanes=":C3D3.150.00_0_0 :C3D3.150.00_0_1" shape="704.00,751.60 704.00,745.20 696.00,745.20 696.00,748.40 699.03,749.23 700.97,750.77 702.21,751.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="750.00" y="150.00" incLanes="D1D0.150.00_0 D1D0.150.00_1 right0D0.100.00_0 right0D0.100.00_1 bottom3D0.100.00_0 bottom3D0.100.00_1 C0D0.150.00_0 C0D0.150.00_1" intLanes=":D0_0_0 :D0_1_0 :D0_12_0 :D0_3_0 :D0_4_0 :D0_13_0 :D0_6_0 :D0_7_0 :D0_14_0 :D0_9_0 :D0_10_0 :D0_15_0" shape="745.20,158.80 754.80,158.80 755.24,156.58 755.80,155.80 756.58,155.24 757.58,154.91 758.80,154.80 758.80,145.20 756.58,144.76 755.80,144.20 755.24,143.42 754.91,142.42 754.80,141.20 745.20,141.20 744.76,143.42 744.20,144.20 743.42,144.76 742.42,145.09 741.20,145.20 741.20,154.80 743.42,155.24 744.20,155.80 744.76,156.58 745.09,157.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="D0C0.150.00" type="priority" x="600.00" y="150.00" incLanes="D0C0_0" intLanes=":D0C0.150.00_0_0 :D0C0.150.00_0_1" shape="604.00,154.80 604.00,151.60 600.97,150.77 599.03,149.23 597.79,148.64 596.00,148.40 596.00,154.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D0D1.150.00" type="priority" x="750.00" y="300.00" incLanes="D0D1_0" intLanes=":D0D1.150.00_0_0 :D0D1.150.00_0_1" shape="748.40,304.00 754.80,304.00 754.80,296.00 751.60,296.00 750.77,299.03 749.23,300.97 748.64,302.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="750.00" y="350.00" incLanes="D2D1.150.00_0 D2D1.150.00_1 right1D1.100.00_0 right1D1.100.00_1 D0D1.150.00_0 D0D1.150.00_1 C1D1.150.00_0 C1D1.150.00_1" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_13_0 :D1_6_0 :D1_7_0 :D1_14_0 :D1_9_0 :D1_10_0 :D1_15_0" shape="745.20,358.80 754.80,358.80 755.24,356.58 755.80,355.80 756.58,355.24 757.58,354.91 758.80,354.80 758.80,345.20 756.58,344.76 755.80,344.20 755.24,343.42 754.91,342.42 754.80,341.20 745.20,341.20 744.76,343.42 744.20,344.20 743.42,344.76 742.42,345.09 741.20,345.20 741.20,354.80 743.42,355.24 744.20,355.80 744.76,356.58 745.09,357.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="D1C1.150.00" type="priority" x="600.00" y="350.00" incLanes="D1C1_0" intLanes=":D1C1.150.00_0_0 :D1C1.150.00_0_1" shape="604.00,354.80 604.00,351.60 600.97,350.77 599.03,349.23 597.79,348.64 596.00,348.40 596.00,354.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D1D0.150.00" type="priority" x="750.00" y="200.00" incLanes="D1D0_0" intLanes=":D1D0.150.00_0_0 :D1D0.150.00_0_1" shape="745.20,204.00 748.40,204.00 749.23,200.97 750.77,199.03 751.36,197.79 751.60,196.00 745.20,196.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D1D2.150.00" type="priority" x="750.00" y="500.00" incLanes="D1D2_0" intLanes=":D1D2.150.00_0_0 :D1D2.150.00_0_1" shape="748.40,504.00 754.80,504.00 754.80,496.00 751.60,496.00 750.77,499.03 749.23,500.97 748.64,502.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="750.00" y="550.00" incLanes="D3D2.150.00_0 D3D2.150.00_1 right2D2.100.00_0 right2D2.100.00_1 D1D2.150.00_0 D1D2.150.00_1 C2D2.150.00_0 C2D2.150.00_1" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_13_0 :D2_6_0 :D2_7_0 :D2_14_0 :D2_9_0 :D2_10_0 :D2_15_0" shape="745.20,558.80 754.80,558.80 755.24,556.58 755.80,555.80 756.58,555.24 757.58,554.91 758.80,554.80 758.80,545.20 756.58,544.76 755.80,544.20 755.24,543.42 754.91,542.42 754.80,541.20 745.20,541.20 744.76,543.42 744.20,544.20 743.42,544.76 742.42,545.09 741.20,545.20 741.20,554.80 743.42,555.24 744.20,555.80 744.76,556.58 745.09,557.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="D2C2.150.00" type="priority" x="600.00" y="550.00" incLanes="D2C2_0" intLanes=":D2C2.150.00_0_0 :D2C2.150.00_0_1" shape="604.00,554.80 604.00,551.60 600.97,550.77 599.03,549.23 597.79,548.64 596.00,548.40 596.00,554.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D2D1.150.00" type="priority" x="750.00" y="400.00" incLanes="D2D1_0" intLanes=":D2D1.150.00_0_0 :D2D1.150.00_0_1" shape="745.20,404.00 748.40,404.00 749.23,400.97 750.77,399.03 751.36,397.79 751.60,396.00 745.20,396.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D2D3.150.00" type="priority" x="750.00" y="700.00" incLanes="D2D3_0" intLanes=":D2D3.150.00_0_0 :D2D3.150.00_0_1" shape="748.40,704.00 754.80,704.00 754.80,696.00 751.60,696.00 750.77,699.03 749.23,700.97 748.64,702.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="750.00" y="750.00" incLanes="top3D3.100.00_0 top3D3.100.00_1 right3D3.100.00_0 right3D3.100.00_1 D2D3.150.00_0 D2D3.150.00_1 C3D3.150.00_0 C3D3.150.00_1" intLanes=":D3_0_0 :D3_1_0 :D3_12_0 :D3_3_0 :D3_4_0 :D3_13_0 :D3_6_0 :D3_7_0 :D3_14_0 :D3_9_0 :D3_10_0 :D3_15_0" shape="745.20,758.80 754.80,758.80 755.24,756.58 755.80,755.80 756.58,755.24 757.58,754.91 758.80,754.80 758.80,745.20 756.58,744.76 755.80,744.20 755.24,743.42 754.91,742.42 754.80,741.20 745.20,741.20 744.76,743.42 744.20,744.20 743.42,744.76 742.42,745.09 741.20,745.20 741.20,754.80 743.42,755.24 744.20,755.80 744.76,756.58 745.09,757.58">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="D3C3.150.00" type="priority" x="600.00" y="750.00" incLanes="D3C3_0" intLanes=":D3C3.150.00_0_0 :D3C3.150.00_0_1" shape="604.00,754.80 604.00,751.60 600.97,750.77 599.03,749.23 597.79,748.64 596.00,748.40 596.00,754.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D3D2.150.00" type="priority" x="750.00" y="600.00" incLanes="D3D2_0" intLanes=":D3D2.150.00_0_0 :D3D2.150.00_0_1" shape="745.20,604.00 748.40,604.00 749.23,600.97 750.77,599.03 751.36,597.79 751.60,596.00 745.20,596.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="150.00" y="0.00" incLanes="A0bottom0_0" intLanes="" shape="151.60,0.00 145.20,0.00 148.40,0.00" fringe="outer"/>
    <junction id="bottom0A0.100.00" type="priority" x="150.00" y="100.00" incLanes="bottom0A0_0" intLanes=":bottom0A0.100.00_0_0 :bottom0A0.100.00_0_1" shape="148.40,104.00 154.80,104.00 154.80,96.00 151.60,96.00 150.77,99.03 149.23,100.97 148.64,102.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom1" type="dead_end" x="350.00" y="0.00" incLanes="B0bottom1_0" intLanes="" shape="351.60,0.00 345.20,0.00 348.40,0.00" fringe="outer"/>
    <junction id="bottom1B0.100.00" type="priority" x="350.00" y="100.00" incLanes="bottom1B0_0" intLanes=":bottom1B0.100.00_0_0 :bottom1B0.100.00_0_1" shape="348.40,104.00 354.80,104.00 354.80,96.00 351.60,96.00 350.77,99.03 349.23,100.97 348.64,102.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom2" type="dead_end" x="550.00" y="0.00" incLanes="C0bottom2_0" intLanes="" shape="551.60,0.00 545.20,0.00 548.40,0.00" fringe="outer"/>
    <junction id="bottom2C0.100.00" type="priority" x="550.00" y="100.00" incLanes="bottom2C0_0" intLanes=":bottom2C0.100.00_0_0 :bottom2C0.100.00_0_1" shape="548.40,104.00 554.80,104.00 554.80,96.00 551.60,96.00 550.77,99.03 549.23,100.97 548.64,102.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom3" type="dead_end" x="750.00" y="0.00" incLanes="D0bottom3_0" intLanes="" shape="751.60,0.00 745.20,0.00 748.40,0.00" fringe="outer"/>
    <junction id="bottom3D0.100.00" type="priority" x="750.00" y="100.00" incLanes="bottom3D0_0" intLanes=":bottom3D0.100.00_0_0 :bottom3D0.100.00_0_1" shape="748.40,104.00 754.80,104.00 754.80,96.00 751.60,96.00 750.77,99.03 749.23,100.97 748.64,102.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="left0" type="dead_end" x="0.00" y="150.00" incLanes="A0left0_0" intLanes="" shape="0.00,148.40 0.00,154.80 0.00,151.60" fringe="outer"/>
    <junction id="left0A0.100.00" type="priority" x="100.00" y="150.00" incLanes="left0A0_0" intLanes=":left0A0.100.00_0_0 :left0A0.100.00_0_1" shape="104.00,151.60 104.00,145.20 96.00,145.20 96.00,148.40 99.03,149.23 100.97,150.77 102.21,151.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="left1" type="dead_end" x="0.00" y="350.00" incLanes="A1left1_0" intLanes="" shape="0.00,348.40 0.00,354.80 0.00,351.60" fringe="outer"/>
    <junction id="left1A1.100.00" type="priority" x="100.00" y="350.00" incLanes="left1A1_0" intLanes=":left1A1.100.00_0_0 :left1A1.100.00_0_1" shape="104.00,351.60 104.00,345.20 96.00,345.20 96.00,348.40 99.03,349.23 100.97,350.77 102.21,351.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="left2" type="dead_end" x="0.00" y="550.00" incLanes="A2left2_0" intLanes="" shape="0.00,548.40 0.00,554.80 0.00,551.60" fringe="outer"/>
    <junction id="left2A2.100.00" type="priority" x="100.00" y="550.00" incLanes="left2A2_0" intLanes=":left2A2.100.00_0_0 :left2A2.100.00_0_1" shape="104.00,551.60 104.00,545.20 96.00,545.20 96.00,548.40 99.03,549.23 100.97,550.77 102.21,551.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="left3" type="dead_end" x="0.00" y="750.00" incLanes="A3left3_0" intLanes="" shape="0.00,748.40 0.00,754.80 0.00,751.60" fringe="outer"/>
    <junction id="left3A3.100.00" type="priority" x="100.00" y="750.00" incLanes="left3A3_0" intLanes=":left3A3.100.00_0_0 :left3A3.100.00_0_1" shape="104.00,751.60 104.00,745.20 96.00,745.20 96.00,748.40 99.03,749.23 100.97,750.77 102.21,751.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="right0" type="dead_end" x="900.00" y="150.00" incLanes="D0right0_0" intLanes="" shape="900.00,151.60 900.00,145.20 900.00,148.40" fringe="outer"/>
    <junction id="right0D0.100.00" type="priority" x="800.00" y="150.00" incLanes="right0D0_0" intLanes=":right0D0.100.00_0_0 :right0D0.100.00_0_1" shape="804.00,154.80 804.00,151.60 800.97,150.77 799.03,149.23 797.79,148.64 796.00,148.40 796.00,154.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="right1" type="dead_end" x="900.00" y="350.00" incLanes="D1right1_0" intLanes="" shape="900.00,351.60 900.00,345.20 900.00,348.40" fringe="outer"/>
    <junction id="right1D1.100.00" type="priority" x="800.00" y="350.00" incLanes="right1D1_0" intLanes=":right1D1.100.00_0_0 :right1D1.100.00_0_1" shape="804.00,354.80 804.00,351.60 800.97,350.77 799.03,349.23 797.79,348.64 796.00,348.40 796.00,354.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="right2" type="dead_end" x="900.00" y="550.00" incLanes="D2right2_0" intLanes="" shape="900.00,551.60 900.00,545.20 900.00,548.40" fringe="outer"/>
    <junction id="right2D2.100.00" type="priority" x="800.00" y="550.00" incLanes="right2D2_0" intLanes=":right2D2.100.00_0_0 :right2D2.100.00_0_1" shape="804.00,554.80 804.00,551.60 800.97,550.77 799.03,549.23 797.79,548.64 796.00,548.40 796.00,554.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="right3" type="dead_end" x="900.00" y="750.00" incLanes="D3right3_0" intLanes="" shape="900.00,751.60 900.00,745.20 900.00,748.40" fringe="outer"/>
    <junction id="right3D3.100.00" type="priority" x="800.00" y="750.00" incLanes="right3D3_0" intLanes=":right3D3.100.00_0_0 :right3D3.100.00_0_1" shape="804.00,754.80 804.00,751.60 800.97,750.77 799.03,749.23 797.79,748.64 796.00,748.40 796.00,754.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top0" type="dead_end" x="150.00" y="900.00" incLanes="A3top0_0" intLanes="" shape="148.40,900.00 154.80,900.00 151.60,900.00" fringe="outer"/>
    <junction id="top0A3.100.00" type="priority" x="150.00" y="800.00" incLanes="top0A3_0" intLanes=":top0A3.100.00_0_0 :top0A3.100.00_0_1" shape="145.20,804.00 148.40,804.00 149.23,800.97 150.77,799.03 151.36,797.79 151.60,796.00 145.20,796.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top1" type="dead_end" x="350.00" y="900.00" incLanes="B3top1_0" intLanes="" shape="348.40,900.00 354.80,900.00 351.60,900.00" fringe="outer"/>
    <junction id="top1B3.100.00" type="priority" x="350.00" y="800.00" incLanes="top1B3_0" intLanes=":top1B3.100.00_0_0 :top1B3.100.00_0_1" shape="345.20,804.00 348.40,804.00 349.23,800.97 350.77,799.03 351.36,797.79 351.60,796.00 345.20,796.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top2" type="dead_end" x="550.00" y="900.00" incLanes="C3top2_0" intLanes="" shape="548.40,900.00 554.80,900.00 551.60,900.00" fringe="outer"/>
    <junction id="top2C3.100.00" type="priority" x="550.00" y="800.00" incLanes="top2C3_0" intLanes=":top2C3.100.00_0_0 :top2C3.100.00_0_1" shape="545.20,804.00 548.40,804.00 549.23,800.97 550.77,799.03 551.36,797.79 551.60,796.00 545.20,796.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top3" type="dead_end" x="750.00" y="900.00" incLanes="D3top3_0" intLanes="" shape="748.40,900.00 754.80,900.00 751.60,900.00" fringe="outer"/>
    <junction id="top3D3.100.00" type="priority" x="750.00" y="800.00" incLanes="top3D3_0" intLanes=":top3D3.100.00_0_0 :top3D3.100.00_0_1" shape="745.20,804.00 748.40,804.00 749.23,800.97 750.77,799.03 751.36,797.79 751.60,796.00 745.20,796.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A0_12_0" type="internal" x="150.66" y="153.29" incLanes=":A0_2_0 bottom0A0.100.00_0" intLanes=":A0_4_0 :A0_5_0 :A0_6_0 :A0_7_0 :A0_10_0 :A0_11_0"/>
    <junction id=":A0_13_0" type="internal" x="153.29" y="149.34" incLanes=":A0_5_0 left0A0.100.00_0" intLanes=":A0_1_0 :A0_2_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0"/>
    <junction id=":A0_14_0" type="internal" x="149.34" y="146.71" incLanes=":A0_8_0 A1A0.150.00_0" intLanes=":A0_0_0 :A0_1_0 :A0_4_0 :A0_5_0 :A0_10_0 :A0_11_0"/>
    <junction id=":A0_15_0" type="internal" x="146.71" y="150.66" incLanes=":A0_11_0 B0A0.150.00_0" intLanes=":A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0"/>
    <junction id=":A1_12_0" type="internal" x="150.66" y="353.29" incLanes=":A1_2_0 A0A1.150.00_0" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_13_0" type="internal" x="153.29" y="349.34" incLanes=":A1_5_0 left1A1.100.00_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0"/>
    <junction id=":A1_14_0" type="internal" x="149.34" y="346.71" incLanes=":A1_8_0 A2A1.150.00_0" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_5_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_15_0" type="internal" x="146.71" y="350.66" incLanes=":A1_11_0 B1A1.150.00_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0"/>
    <junction id=":A2_12_0" type="internal" x="150.66" y="553.29" incLanes=":A2_2_0 A1A2.150.00_0" intLanes=":A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_10_0 :A2_11_0"/>
    <junction id=":A2_13_0" type="internal" x="153.29" y="549.34" incLanes=":A2_5_0 left2A2.100.00_0" intLanes=":A2_1_0 :A2_2_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0"/>
    <junction id=":A2_14_0" type="internal" x="149.34" y="546.71" incLanes=":A2_8_0 A3A2.150.00_0" intLanes=":A2_0_0 :A2_1_0 :A2_4_0 :A2_5_0 :A2_10_0 :A2_11_0"/>
    <junction id=":A2_15_0" type="internal" x="146.71" y="550.66" incLanes=":A2_11_0 B2A2.150.00_0" intLanes=":A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_7_0 :A2_8_0"/>
    <junction id=":A3_12_0" type="internal" x="150.66" y="753.29" incLanes=":A3_2_0 A2A3.150.00_0" intLanes=":A3_4_0 :A3_5_0 :A3_6_0 :A3_7_0 :A3_10_0 :A3_11_0"/>
    <junction id=":A3_13_0" type="internal" x="153.29" y="749.34" incLanes=":A3_5_0 left3A3.100.00_0" intLanes=":A3_1_0 :A3_2_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0"/>
    <junction id=":A3_14_0" type="internal" x="149.34" y="746.71" incLanes=":A3_8_0 top0A3.100.00_0" intLanes=":A3_0_0 :A3_1_0 :A3_4_0 :A3_5_0 :A3_10_0 :A3_11_0"/>
    <junction id=":A3_15_0" type="internal" x="146.71" y="750.66" incLanes=":A3_11_0 B3A3.150.00_0" intLanes=":A3_1_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_7_0 :A3_8_0"/>
    <junction id=":B0_12_0" type="internal" x="350.66" y="153.29" incLanes=":B0_2_0 bottom1B0.100.00_0" intLanes=":B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_10_0 :B0_11_0"/>
    <junction id=":B0_13_0" type="internal" x="353.29" y="149.34" incLanes=":B0_5_0 A0B0.150.00_0" intLanes=":B0_1_0 :B0_2_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0"/>
    <junction id=":B0_14_0" type="internal" x="349.34" y="146.71" incLanes=":B0_8_0 B1B0.150.00_0" intLanes=":B0_0_0 :B0_1_0 :B0_4_0 :B0_5_0 :B0_10_0 :B0_11_0"/>
    <junction id=":B0_15_0" type="internal" x="346.71" y="150.66" incLanes=":B0_11_0 C0B0.150.00_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_8_0"/>
    <junction id=":B1_12_0" type="internal" x="350.66" y="353.29" incLanes=":B1_2_0 B0B1.150.00_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="353.29" y="349.34" incLanes=":B1_5_0 A1B1.150.00_0" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0"/>
    <junction id=":B1_14_0" type="internal" x="349.34" y="346.71" incLanes=":B1_8_0 B2B1.150.00_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_15_0" type="internal" x="346.71" y="350.66" incLanes=":B1_11_0 C1B1.150.00_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0"/>
    <junction id=":B2_12_0" type="internal" x="350.66" y="553.29" incLanes=":B2_2_0 B1B2.150.00_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="353.29" y="549.34" incLanes=":B2_5_0 A2B2.150.00_0" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0"/>
    <junction id=":B2_14_0" type="internal" x="349.34" y="546.71" incLanes=":B2_8_0 B3B2.150.00_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_15_0" type="internal" x="346.71" y="550.66" incLanes=":B2_11_0 C2B2.150.00_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0"/>
    <junction id=":B3_12_0" type="internal" x="350.66" y="753.29" incLanes=":B3_2_0 B2B3.150.00_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="353.29" y="749.34" incLanes=":B3_5_0 A3B3.150.00_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_14_0" type="internal" x="349.34" y="746.71" incLanes=":B3_8_0 top1B3.100.00_0" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_15_0" type="internal" x="346.71" y="750.66" incLanes=":B3_11_0 C3B3.150.00_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0"/>
    <junction id=":C0_12_0" type="internal" x="550.66" y="153.29" incLanes=":C0_2_0 bottom2C0.100.00_0" intLanes=":C0_4_0 :C0_5_0 :C0_6_0 :C0_7_0 :C0_10_0 :C0_11_0"/>
    <junction id=":C0_13_0" type="internal" x="553.29" y="149.34" incLanes=":C0_5_0 B0C0.150.00_0" intLanes=":C0_1_0 :C0_2_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0"/>
    <junction id=":C0_14_0" type="internal" x="549.34" y="146.71" incLanes=":C0_8_0 C1C0.150.00_0" intLanes=":C0_0_0 :C0_1_0 :C0_4_0 :C0_5_0 :C0_10_0 :C0_11_0"/>
    <junction id=":C0_15_0" type="internal" x="546.71" y="150.66" incLanes=":C0_11_0 D0C0.150.00_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_8_0"/>
    <junction id=":C1_12_0" type="internal" x="550.66" y="353.29" incLanes=":C1_2_0 C0C1.150.00_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="553.29" y="349.34" incLanes=":C1_5_0 B1C1.150.00_0" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0"/>
    <junction id=":C1_14_0" type="internal" x="549.34" y="346.71" incLanes=":C1_8_0 C2C1.150.00_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_15_0" type="internal" x="546.71" y="350.66" incLanes=":C1_11_0 D1C1.150.00_0" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0"/>
    <junction id=":C2_12_0" type="internal" x="550.66" y="553.29" incLanes=":C2_2_0 C1C2.150.00_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="553.29" y="549.34" incLanes=":C2_5_0 B2C2.150.00_0" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0"/>
    <junction id=":C2_14_0" type="internal" x="549.34" y="546.71" incLanes=":C2_8_0 C3C2.150.00_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_15_0" type="internal" x="546.71" y="550.66" incLanes=":C2_11_0 D2C2.150.00_0" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0"/>
    <junction id=":C3_12_0" type="internal" x="550.66" y="753.29" incLanes=":C3_2_0 C2C3.150.00_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_13_0" type="internal" x="553.29" y="749.34" incLanes=":C3_5_0 B3C3.150.00_0" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0"/>
    <junction id=":C3_14_0" type="internal" x="549.34" y="746.71" incLanes=":C3_8_0 top2C3.100.00_0" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_15_0" type="internal" x="546.71" y="750.66" incLanes=":C3_11_0 D3C3.150.00_0" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0"/>
    <junction id=":D0_12_0" type="internal" x="750.66" y="153.29" incLanes=":D0_2_0 bottom3D0.100.00_0" intLanes=":D0_4_0 :D0_5_0 :D0_6_0 :D0_7_0 :D0_10_0 :D0_11_0"/>
    <junction id=":D0_13_0" type="internal" x="753.29" y="149.34" incLanes=":D0_5_0 C0D0.150.00_0" intLanes=":D0_1_0 :D0_2_0 :D0_7_0 :D0_8_0 :D0_9_0 :D0_10_0"/>
    <junction id=":D0_14_0" type="internal" x="749.34" y="146.71" incLanes=":D0_8_0 D1D0.150.00_0" intLanes=":D0_0_0 :D0_1_0 :D0_4_0 :D0_5_0 :D0_10_0 :D0_11_0"/>
    <junction id=":D0_15_0" type="internal" x="746.71" y="150.66" incLanes=":D0_11_0 right0D0.100.00_0" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_8_0"/>
    <junction id=":D1_12_0" type="internal" x="750.66" y="353.29" incLanes=":D1_2_0 D0D1.150.00_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="753.29" y="349.34" incLanes=":D1_5_0 C1D1.150.00_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_14_0" type="internal" x="749.34" y="346.71" incLanes=":D1_8_0 D2D1.150.00_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_15_0" type="internal" x="746.71" y="350.66" incLanes=":D1_11_0 right1D1.100.00_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0"/>
    <junction id=":D2_12_0" type="internal" x="750.66" y="553.29" incLanes=":D2_2_0 D1D2.150.00_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="753.29" y="549.34" incLanes=":D2_5_0 C2D2.150.00_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_14_0" type="internal" x="749.34" y="546.71" incLanes=":D2_8_0 D3D2.150.00_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_15_0" type="internal" x="746.71" y="550.66" incLanes=":D2_11_0 right2D2.100.00_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0"/>
    <junction id=":D3_12_0" type="internal" x="750.66" y="753.29" incLanes=":D3_2_0 D2D3.150.00_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_13_0" type="internal" x="753.29" y="749.34" incLanes=":D3_5_0 C3D3.150.00_0" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0"/>
    <junction id=":D3_14_0" type="internal" x="749.34" y="746.71" incLanes=":D3_8_0 top3D3.100.00_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_15_0" type="internal" x="746.71" y="750.66" incLanes=":D3_11_0 right3D3.100.00_0" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0"/>

    <connection from="A0A1" to="A0A1.150.00" fromLane="0" toLane="0" via=":A0A1.150.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.150.00" fromLane="0" toLane="1" via=":A0A1.150.00_0_1" dir="s" state="M"/>
    <connection from="A0A1.150.00" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A0A1.150.00" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="A0A1.150.00" to="A1left1" fromLane="1" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="A0B0" to="A0B0.150.00" fromLane="0" toLane="0" via=":A0B0.150.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.150.00" fromLane="0" toLane="1" via=":A0B0.150.00_0_1" dir="s" state="M"/>
    <connection from="A0B0.150.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="r" state="o"/>
    <connection from="A0B0.150.00" to="B0C0" fromLane="0" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="A0B0.150.00" to="B0B1" fromLane="1" toLane="0" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="A1A0" to="A1A0.150.00" fromLane="0" toLane="0" via=":A1A0.150.00_0_0" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.150.00" fromLane="0" toLane="1" via=":A1A0.150.00_0_1" dir="s" state="M"/>
    <connection from="A1A0.150.00" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0.150.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0.150.00" to="A0B0" fromLane="1" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="l" state="o"/>
    <connection from="A1A2" to="A1A2.150.00" fromLane="0" toLane="0" via=":A1A2.150.00_0_0" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.150.00" fromLane="0" toLane="1" via=":A1A2.150.00_0_1" dir="s" state="M"/>
    <connection from="A1A2.150.00" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1A2.150.00" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1A2.150.00" to="A2left2" fromLane="1" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B1" to="A1B1.150.00" fromLane="0" toLane="0" via=":A1B1.150.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.150.00" fromLane="0" toLane="1" via=":A1B1.150.00_0_1" dir="s" state="M"/>
    <connection from="A1B1.150.00" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1.150.00" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1.150.00" to="B1B2" fromLane="1" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A2A1.150.00" fromLane="0" toLane="0" via=":A2A1.150.00_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.150.00" fromLane="0" toLane="1" via=":A2A1.150.00_0_1" dir="s" state="M"/>
    <connection from="A2A1.150.00" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1.150.00" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1.150.00" to="A1B1" fromLane="1" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A2A3.150.00" fromLane="0" toLane="0" via=":A2A3.150.00_0_0" dir="s" state="M"/>
    <connection from="A2A3" to="A2A3.150.00" fromLane="0" toLane="1" via=":A2A3.150.00_0_1" dir="s" state="M"/>
    <connection from="A2A3.150.00" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="O"/>
    <connection from="A2A3.150.00" to="A3top0" fromLane="0" toLane="0" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="O"/>
    <connection from="A2A3.150.00" to="A3left3" fromLane="1" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="l" state="o"/>
    <connection from="A2B2" to="A2B2.150.00" fromLane="0" toLane="0" via=":A2B2.150.00_0_0" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.150.00" fromLane="0" toLane="1" via=":A2B2.150.00_0_1" dir="s" state="M"/>
    <connection from="A2B2.150.00" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="A2B2.150.00" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="A2B2.150.00" to="B2B3" fromLane="1" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A3A2.150.00" fromLane="0" toLane="0" via=":A3A2.150.00_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.150.00" fromLane="0" toLane="1" via=":A3A2.150.00_0_1" dir="s" state="M"/>
    <connection from="A3A2.150.00" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2.150.00" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2.150.00" to="A2B2" fromLane="1" toLane="0" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3B3" to="A3B3.150.00" fromLane="0" toLane="0" via=":A3B3.150.00_0_0" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.150.00" fromLane="0" toLane="1" via=":A3B3.150.00_0_1" dir="s" state="M"/>
    <connection from="A3B3.150.00" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="A3B3.150.00" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="A3B3.150.00" to="B3top1" fromLane="1" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B0A0" to="B0A0.150.00" fromLane="0" toLane="0" via=":B0A0.150.00_0_0" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.150.00" fromLane="0" toLane="1" via=":B0A0.150.00_0_1" dir="s" state="M"/>
    <connection from="B0A0.150.00" to="A0A1" fromLane="0" toLane="0" via=":A0_3_0" tl="A0" linkIndex="3" dir="r" state="o"/>
    <connection from="B0A0.150.00" to="A0left0" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0A0.150.00" to="A0bottom0" fromLane="1" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="l" state="o"/>
    <connection from="B0B1" to="B0B1.150.00" fromLane="0" toLane="0" via=":B0B1.150.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.150.00" fromLane="0" toLane="1" via=":B0B1.150.00_0_1" dir="s" state="M"/>
    <connection from="B0B1.150.00" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="B0B1.150.00" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="O"/>
    <connection from="B0B1.150.00" to="B1A1" fromLane="1" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="B0C0.150.00" fromLane="0" toLane="0" via=":B0C0.150.00_0_0" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.150.00" fromLane="0" toLane="1" via=":B0C0.150.00_0_1" dir="s" state="M"/>
    <connection from="B0C0.150.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="r" state="o"/>
    <connection from="B0C0.150.00" to="C0D0" fromLane="0" toLane="0" via=":C0_10_0" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="B0C0.150.00" to="C0C1" fromLane="1" toLane="0" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="B1A1" to="B1A1.150.00" fromLane="0" toLane="0" via=":B1A1.150.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.150.00" fromLane="0" toLane="1" via=":B1A1.150.00_0_1" dir="s" state="M"/>
    <connection from="B1A1.150.00" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1.150.00" to="A1left1" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B1A1.150.00" to="A1A0" fromLane="1" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B1B0.150.00" fromLane="0" toLane="0" via=":B1B0.150.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.150.00" fromLane="0" toLane="1" via=":B1B0.150.00_0_1" dir="s" state="M"/>
    <connection from="B1B0.150.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0.150.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0.150.00" to="B0C0" fromLane="1" toLane="0" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B1B2.150.00" fromLane="0" toLane="0" via=":B1B2.150.00_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.150.00" fromLane="0" toLane="1" via=":B1B2.150.00_0_1" dir="s" state="M"/>
    <connection from="B1B2.150.00" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="O"/>
    <connection from="B1B2.150.00" to="B2B3" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="O"/>
    <connection from="B1B2.150.00" to="B2A2" fromLane="1" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="B1C1.150.00" fromLane="0" toLane="0" via=":B1C1.150.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.150.00" fromLane="0" toLane="1" via=":B1C1.150.00_0_1" dir="s" state="M"/>
    <connection from="B1C1.150.00" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="B1C1.150.00" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="B1C1.150.00" to="C1C2" fromLane="1" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A2" to="B2A2.150.00" fromLane="0" toLane="0" via=":B2A2.150.00_0_0" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.150.00" fromLane="0" toLane="1" via=":B2A2.150.00_0_1" dir="s" state="M"/>
    <connection from="B2A2.150.00" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2.150.00" to="A2left2" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="s" state="o"/>
    <connection from="B2A2.150.00" to="A2A1" fromLane="1" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B2B1.150.00" fromLane="0" toLane="0" via=":B2B1.150.00_0_0" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.150.00" fromLane="0" toLane="1" via=":B2B1.150.00_0_1" dir="s" state="M"/>
    <connection from="B2B1.150.00" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1.150.00" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1.150.00" to="B1C1" fromLane="1" toLane="0" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B2B3.150.00" fromLane="0" toLane="0" via=":B2B3.150.00_0_0" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.150.00" fromLane="0" toLane="1" via=":B2B3.150.00_0_1" dir="s" state="M"/>
    <connection from="B2B3.150.00" to="B3C3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="O"/>
    <connection from="B2B3.150.00" to="B3top1" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="O"/>
    <connection from="B2B3.150.00" to="B3A3" fromLane="1" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B2C2" to="B2C2.150.00" fromLane="0" toLane="0" via=":B2C2.150.00_0_0" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.150.00" fromLane="0" toLane="1" via=":B2C2.150.00_0_1" dir="s" state="M"/>
    <connection from="B2C2.150.00" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2C2.150.00" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="B2C2.150.00" to="C2C3" fromLane="1" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="B3A3.150.00" fromLane="0" toLane="0" via=":B3A3.150.00_0_0" dir="s" state="M"/>
    <connection from="B3A3" to="B3A3.150.00" fromLane="0" toLane="1" via=":B3A3.150.00_0_1" dir="s" state="M"/>
    <connection from="B3A3.150.00" to="A3top0" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3.150.00" to="A3left3" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="s" state="o"/>
    <connection from="B3A3.150.00" to="A3A2" fromLane="1" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B3B2.150.00" fromLane="0" toLane="0" via=":B3B2.150.00_0_0" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.150.00" fromLane="0" toLane="1" via=":B3B2.150.00_0_1" dir="s" state="M"/>
    <connection from="B3B2.150.00" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2.150.00" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2.150.00" to="B2C2" fromLane="1" toLane="0" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="B3C3.150.00" fromLane="0" toLane="0" via=":B3C3.150.00_0_0" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.150.00" fromLane="0" toLane="1" via=":B3C3.150.00_0_1" dir="s" state="M"/>
    <connection from="B3C3.150.00" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="B3C3.150.00" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="B3C3.150.00" to="C3top2" fromLane="1" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C0B0" to="C0B0.150.00" fromLane="0" toLane="0" via=":C0B0.150.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.150.00" fromLane="0" toLane="1" via=":C0B0.150.00_0_1" dir="s" state="M"/>
    <connection from="C0B0.150.00" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="o"/>
    <connection from="C0B0.150.00" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0B0.150.00" to="B0bottom1" fromLane="1" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="C0C1" to="C0C1.150.00" fromLane="0" toLane="0" via=":C0C1.150.00_0_0" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.150.00" fromLane="0" toLane="1" via=":C0C1.150.00_0_1" dir="s" state="M"/>
    <connection from="C0C1.150.00" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="O"/>
    <connection from="C0C1.150.00" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="O"/>
    <connection from="C0C1.150.00" to="C1B1" fromLane="1" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C0D0" to="C0D0.150.00" fromLane="0" toLane="0" via=":C0D0.150.00_0_0" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.150.00" fromLane="0" toLane="1" via=":C0D0.150.00_0_1" dir="s" state="M"/>
    <connection from="C0D0.150.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="r" state="o"/>
    <connection from="C0D0.150.00" to="D0right0" fromLane="0" toLane="0" via=":D0_10_0" tl="D0" linkIndex="10" dir="s" state="o"/>
    <connection from="C0D0.150.00" to="D0D1" fromLane="1" toLane="0" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="C1B1.150.00" fromLane="0" toLane="0" via=":C1B1.150.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.150.00" fromLane="0" toLane="1" via=":C1B1.150.00_0_1" dir="s" state="M"/>
    <connection from="C1B1.150.00" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1.150.00" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1.150.00" to="B1B0" fromLane="1" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C1C0.150.00" fromLane="0" toLane="0" via=":C1C0.150.00_0_0" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.150.00" fromLane="0" toLane="1" via=":C1C0.150.00_0_1" dir="s" state="M"/>
    <connection from="C1C0.150.00" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0.150.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0.150.00" to="C0D0" fromLane="1" toLane="0" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C1C2.150.00" fromLane="0" toLane="0" via=":C1C2.150.00_0_0" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.150.00" fromLane="0" toLane="1" via=":C1C2.150.00_0_1" dir="s" state="M"/>
    <connection from="C1C2.150.00" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="O"/>
    <connection from="C1C2.150.00" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="O"/>
    <connection from="C1C2.150.00" to="C2B2" fromLane="1" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="C1D1.150.00" fromLane="0" toLane="0" via=":C1D1.150.00_0_0" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.150.00" fromLane="0" toLane="1" via=":C1D1.150.00_0_1" dir="s" state="M"/>
    <connection from="C1D1.150.00" to="D1D0" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="o"/>
    <connection from="C1D1.150.00" to="D1right1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="C1D1.150.00" to="D1D2" fromLane="1" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="C2B2.150.00" fromLane="0" toLane="0" via=":C2B2.150.00_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.150.00" fromLane="0" toLane="1" via=":C2B2.150.00_0_1" dir="s" state="M"/>
    <connection from="C2B2.150.00" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2.150.00" to="B2A2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2.150.00" to="B2B1" fromLane="1" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C2C1.150.00" fromLane="0" toLane="0" via=":C2C1.150.00_0_0" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.150.00" fromLane="0" toLane="1" via=":C2C1.150.00_0_1" dir="s" state="M"/>
    <connection from="C2C1.150.00" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1.150.00" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1.150.00" to="C1D1" fromLane="1" toLane="0" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C2C3.150.00" fromLane="0" toLane="0" via=":C2C3.150.00_0_0" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.150.00" fromLane="0" toLane="1" via=":C2C3.150.00_0_1" dir="s" state="M"/>
    <connection from="C2C3.150.00" to="C3D3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="O"/>
    <connection from="C2C3.150.00" to="C3top2" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="O"/>
    <connection from="C2C3.150.00" to="C3B3" fromLane="1" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C2D2" to="C2D2.150.00" fromLane="0" toLane="0" via=":C2D2.150.00_0_0" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.150.00" fromLane="0" toLane="1" via=":C2D2.150.00_0_1" dir="s" state="M"/>
    <connection from="C2D2.150.00" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="o"/>
    <connection from="C2D2.150.00" to="D2right2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="C2D2.150.00" to="D2D3" fromLane="1" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3B3" to="C3B3.150.00" fromLane="0" toLane="0" via=":C3B3.150.00_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.150.00" fromLane="0" toLane="1" via=":C3B3.150.00_0_1" dir="s" state="M"/>
    <connection from="C3B3.150.00" to="B3top1" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3B3.150.00" to="B3A3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="C3B3.150.00" to="B3B2" fromLane="1" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="C3C2" to="C3C2.150.00" fromLane="0" toLane="0" via=":C3C2.150.00_0_0" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.150.00" fromLane="0" toLane="1" via=":C3C2.150.00_0_1" dir="s" state="M"/>
    <connection from="C3C2.150.00" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2.150.00" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2.150.00" to="C2D2" fromLane="1" toLane="0" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="C3D3.150.00" fromLane="0" toLane="0" via=":C3D3.150.00_0_0" dir="s" state="M"/>
    <connection from="C3D3" to="C3D3.150.00" fromLane="0" toLane="1" via=":C3D3.150.00_0_1" dir="s" state="M"/>
    <connection from="C3D3.150.00" to="D3D2" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3D3.150.00" to="D3right3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="C3D3.150.00" to="D3top3" fromLane="1" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D0C0" to="D0C0.150.00" fromLane="0" toLane="0" via=":D0C0.150.00_0_0" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.150.00" fromLane="0" toLane="1" via=":D0C0.150.00_0_1" dir="s" state="M"/>
    <connection from="D0C0.150.00" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="o"/>
    <connection from="D0C0.150.00" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="D0C0.150.00" to="C0bottom2" fromLane="1" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="D0D1" to="D0D1.150.00" fromLane="0" toLane="0" via=":D0D1.150.00_0_0" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.150.00" fromLane="0" toLane="1" via=":D0D1.150.00_0_1" dir="s" state="M"/>
    <connection from="D0D1.150.00" to="D1right1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="O"/>
    <connection from="D0D1.150.00" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="O"/>
    <connection from="D0D1.150.00" to="D1C1" fromLane="1" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="D1C1.150.00" fromLane="0" toLane="0" via=":D1C1.150.00_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.150.00" fromLane="0" toLane="1" via=":D1C1.150.00_0_1" dir="s" state="M"/>
    <connection from="D1C1.150.00" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1C1.150.00" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1.150.00" to="C1C0" fromLane="1" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D0" to="D1D0.150.00" fromLane="0" toLane="0" via=":D1D0.150.00_0_0" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.150.00" fromLane="0" toLane="1" via=":D1D0.150.00_0_1" dir="s" state="M"/>
    <connection from="D1D0.150.00" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0.150.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0.150.00" to="D0right0" fromLane="1" toLane="0" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D1D2.150.00" fromLane="0" toLane="0" via=":D1D2.150.00_0_0" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.150.00" fromLane="0" toLane="1" via=":D1D2.150.00_0_1" dir="s" state="M"/>
    <connection from="D1D2.150.00" to="D2right2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="O"/>
    <connection from="D1D2.150.00" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="s" state="O"/>
    <connection from="D1D2.150.00" to="D2C2" fromLane="1" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="D2C2" to="D2C2.150.00" fromLane="0" toLane="0" via=":D2C2.150.00_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.150.00" fromLane="0" toLane="1" via=":D2C2.150.00_0_1" dir="s" state="M"/>
    <connection from="D2C2.150.00" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2C2.150.00" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="D2C2.150.00" to="C2C1" fromLane="1" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D2D1.150.00" fromLane="0" toLane="0" via=":D2D1.150.00_0_0" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.150.00" fromLane="0" toLane="1" via=":D2D1.150.00_0_1" dir="s" state="M"/>
    <connection from="D2D1.150.00" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1.150.00" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1.150.00" to="D1right1" fromLane="1" toLane="0" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D2D3.150.00" fromLane="0" toLane="0" via=":D2D3.150.00_0_0" dir="s" state="M"/>
    <connection from="D2D3" to="D2D3.150.00" fromLane="0" toLane="1" via=":D2D3.150.00_0_1" dir="s" state="M"/>
    <connection from="D2D3.150.00" to="D3right3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="O"/>
    <connection from="D2D3.150.00" to="D3top3" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="s" state="O"/>
    <connection from="D2D3.150.00" to="D3C3" fromLane="1" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="D3C3" to="D3C3.150.00" fromLane="0" toLane="0" via=":D3C3.150.00_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.150.00" fromLane="0" toLane="1" via=":D3C3.150.00_0_1" dir="s" state="M"/>
    <connection from="D3C3.150.00" to="C3top2" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="D3C3.150.00" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="D3C3.150.00" to="C3C2" fromLane="1" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D2" to="D3D2.150.00" fromLane="0" toLane="0" via=":D3D2.150.00_0_0" dir="s" state="M"/>
    <connection from="D3D2" to="D3D2.150.00" fromLane="0" toLane="1" via=":D3D2.150.00_0_1" dir="s" state="M"/>
    <connection from="D3D2.150.00" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2.150.00" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2.150.00" to="D2right2" fromLane="1" toLane="0" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="bottom0A0" to="bottom0A0.100.00" fromLane="0" toLane="0" via=":bottom0A0.100.00_0_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.100.00" fromLane="0" toLane="1" via=":bottom0A0.100.00_0_1" dir="s" state="M"/>
    <connection from="bottom0A0.100.00" to="A0B0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom0A0.100.00" to="A0A1" fromLane="0" toLane="0" via=":A0_7_0" tl="A0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom0A0.100.00" to="A0left0" fromLane="1" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom1B0" to="bottom1B0.100.00" fromLane="0" toLane="0" via=":bottom1B0.100.00_0_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.100.00" fromLane="0" toLane="1" via=":bottom1B0.100.00_0_1" dir="s" state="M"/>
    <connection from="bottom1B0.100.00" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom1B0.100.00" to="B0B1" fromLane="0" toLane="0" via=":B0_7_0" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom1B0.100.00" to="B0A0" fromLane="1" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom2C0" to="bottom2C0.100.00" fromLane="0" toLane="0" via=":bottom2C0.100.00_0_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.100.00" fromLane="0" toLane="1" via=":bottom2C0.100.00_0_1" dir="s" state="M"/>
    <connection from="bottom2C0.100.00" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom2C0.100.00" to="C0C1" fromLane="0" toLane="0" via=":C0_7_0" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom2C0.100.00" to="C0B0" fromLane="1" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom3D0" to="bottom3D0.100.00" fromLane="0" toLane="0" via=":bottom3D0.100.00_0_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.100.00" fromLane="0" toLane="1" via=":bottom3D0.100.00_0_1" dir="s" state="M"/>
    <connection from="bottom3D0.100.00" to="D0right0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom3D0.100.00" to="D0D1" fromLane="0" toLane="0" via=":D0_7_0" tl="D0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom3D0.100.00" to="D0C0" fromLane="1" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="left0A0" to="left0A0.100.00" fromLane="0" toLane="0" via=":left0A0.100.00_0_0" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.100.00" fromLane="0" toLane="1" via=":left0A0.100.00_0_1" dir="s" state="M"/>
    <connection from="left0A0.100.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="r" state="o"/>
    <connection from="left0A0.100.00" to="A0B0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="left0A0.100.00" to="A0A1" fromLane="1" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="left1A1" to="left1A1.100.00" fromLane="0" toLane="0" via=":left1A1.100.00_0_0" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.100.00" fromLane="0" toLane="1" via=":left1A1.100.00_0_1" dir="s" state="M"/>
    <connection from="left1A1.100.00" to="A1A0" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="o"/>
    <connection from="left1A1.100.00" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="left1A1.100.00" to="A1A2" fromLane="1" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="left2A2" to="left2A2.100.00" fromLane="0" toLane="0" via=":left2A2.100.00_0_0" dir="s" state="M"/>
    <connection from="left2A2" to="left2A2.100.00" fromLane="0" toLane="1" via=":left2A2.100.00_0_1" dir="s" state="M"/>
    <connection from="left2A2.100.00" to="A2A1" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="r" state="o"/>
    <connection from="left2A2.100.00" to="A2B2" fromLane="0" toLane="0" via=":A2_10_0" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="left2A2.100.00" to="A2A3" fromLane="1" toLane="0" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="left3A3" to="left3A3.100.00" fromLane="0" toLane="0" via=":left3A3.100.00_0_0" dir="s" state="M"/>
    <connection from="left3A3" to="left3A3.100.00" fromLane="0" toLane="1" via=":left3A3.100.00_0_1" dir="s" state="M"/>
    <connection from="left3A3.100.00" to="A3A2" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="r" state="o"/>
    <connection from="left3A3.100.00" to="A3B3" fromLane="0" toLane="0" via=":A3_10_0" tl="A3" linkIndex="10" dir="s" state="o"/>
    <connection from="left3A3.100.00" to="A3top0" fromLane="1" toLane="0" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="right0D0" to="right0D0.100.00" fromLane="0" toLane="0" via=":right0D0.100.00_0_0" dir="s" state="M"/>
    <connection from="right0D0" to="right0D0.100.00" fromLane="0" toLane="1" via=":right0D0.100.00_0_1" dir="s" state="M"/>
    <connection from="right0D0.100.00" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="o"/>
    <connection from="right0D0.100.00" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="right0D0.100.00" to="D0bottom3" fromLane="1" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="right1D1" to="right1D1.100.00" fromLane="0" toLane="0" via=":right1D1.100.00_0_0" dir="s" state="M"/>
    <connection from="right1D1" to="right1D1.100.00" fromLane="0" toLane="1" via=":right1D1.100.00_0_1" dir="s" state="M"/>
    <connection from="right1D1.100.00" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="right1D1.100.00" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="right1D1.100.00" to="D1D0" fromLane="1" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="right2D2" to="right2D2.100.00" fromLane="0" toLane="0" via=":right2D2.100.00_0_0" dir="s" state="M"/>
    <connection from="right2D2" to="right2D2.100.00" fromLane="0" toLane="1" via=":right2D2.100.00_0_1" dir="s" state="M"/>
    <connection from="right2D2.100.00" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="right2D2.100.00" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="right2D2.100.00" to="D2D1" fromLane="1" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="right3D3" to="right3D3.100.00" fromLane="0" toLane="0" via=":right3D3.100.00_0_0" dir="s" state="M"/>
    <connection from="right3D3" to="right3D3.100.00" fromLane="0" toLane="1" via=":right3D3.100.00_0_1" dir="s" state="M"/>
    <connection from="right3D3.100.00" to="D3top3" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="right3D3.100.00" to="D3C3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="right3D3.100.00" to="D3D2" fromLane="1" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="top0A3" to="top0A3.100.00" fromLane="0" toLane="0" via=":top0A3.100.00_0_0" dir="s" state="M"/>
    <connection from="top0A3" to="top0A3.100.00" fromLane="0" toLane="1" via=":top0A3.100.00_0_1" dir="s" state="M"/>
    <connection from="top0A3.100.00" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A3.100.00" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A3.100.00" to="A3B3" fromLane="1" toLane="0" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="top1B3" to="top1B3.100.00" fromLane="0" toLane="0" via=":top1B3.100.00_0_0" dir="s" state="M"/>
    <connection from="top1B3" to="top1B3.100.00" fromLane="0" toLane="1" via=":top1B3.100.00_0_1" dir="s" state="M"/>
    <connection from="top1B3.100.00" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B3.100.00" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B3.100.00" to="B3C3" fromLane="1" toLane="0" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="top2C3" to="top2C3.100.00" fromLane="0" toLane="0" via=":top2C3.100.00_0_0" dir="s" state="M"/>
    <connection from="top2C3" to="top2C3.100.00" fromLane="0" toLane="1" via=":top2C3.100.00_0_1" dir="s" state="M"/>
    <connection from="top2C3.100.00" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C3.100.00" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C3.100.00" to="C3D3" fromLane="1" toLane="0" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="top3D3" to="top3D3.100.00" fromLane="0" toLane="0" via=":top3D3.100.00_0_0" dir="s" state="M"/>
    <connection from="top3D3" to="top3D3.100.00" fromLane="0" toLane="1" via=":top3D3.100.00_0_1" dir="s" state="M"/>
    <connection from="top3D3.100.00" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D3.100.00" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D3.100.00" to="D3right3" fromLane="1" toLane="0" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="0" via=":A0_12_0" dir="l" state="m"/>
    <connection from=":A0_12" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_4" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0bottom0" fromLane="0" toLane="0" via=":A0_13_0" dir="l" state="m"/>
    <connection from=":A0_13" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_8" to="A0left0" fromLane="0" toLane="0" via=":A0_14_0" dir="l" state="m"/>
    <connection from=":A0_14" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_9" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="0" toLane="0" via=":A0_15_0" dir="l" state="m"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0A1.150.00_0" to="A0A1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0A1.150.00_0" to="A0A1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.150.00_0" to="A0B0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.150.00_0" to="A0B0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="0" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1left1" fromLane="0" toLane="0" via=":A1_14_0" dir="l" state="m"/>
    <connection from=":A1_14" to="A1left1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_9" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="0" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1A0.150.00_0" to="A1A0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A0.150.00_0" to="A1A0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A2.150.00_0" to="A1A2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A2.150.00_0" to="A1A2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.150.00_0" to="A1B1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.150.00_0" to="A1B1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" via=":A2_12_0" dir="l" state="m"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="0" via=":A2_13_0" dir="l" state="m"/>
    <connection from=":A2_13" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_8" to="A2left2" fromLane="0" toLane="0" via=":A2_14_0" dir="l" state="m"/>
    <connection from=":A2_14" to="A2left2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_9" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="0" toLane="0" via=":A2_15_0" dir="l" state="m"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2A1.150.00_0" to="A2A1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A1.150.00_0" to="A2A1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2A3.150.00_0" to="A2A3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A3.150.00_0" to="A2A3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2B2.150.00_0" to="A2B2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2B2.150.00_0" to="A2B2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" via=":A3_12_0" dir="l" state="m"/>
    <connection from=":A3_12" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_3" to="A3top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="0" via=":A3_13_0" dir="l" state="m"/>
    <connection from=":A3_13" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_8" to="A3left3" fromLane="0" toLane="0" via=":A3_14_0" dir="l" state="m"/>
    <connection from=":A3_14" to="A3left3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_9" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_10" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_11" to="A3top0" fromLane="0" toLane="0" via=":A3_15_0" dir="l" state="m"/>
    <connection from=":A3_15" to="A3top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3A2.150.00_0" to="A3A2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3A2.150.00_0" to="A3A2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3B3.150.00_0" to="A3B3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3B3.150.00_0" to="A3B3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="0" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0bottom1" fromLane="0" toLane="0" via=":B0_13_0" dir="l" state="m"/>
    <connection from=":B0_13" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="0" via=":B0_14_0" dir="l" state="m"/>
    <connection from=":B0_14" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_9" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="0" via=":B0_15_0" dir="l" state="m"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0A0.150.00_0" to="B0A0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0A0.150.00_0" to="B0A0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.150.00_0" to="B0B1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.150.00_0" to="B0B1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0C0.150.00_0" to="B0C0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0C0.150.00_0" to="B0C0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1A1.150.00_0" to="B1A1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.150.00_0" to="B1A1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.150.00_0" to="B1B0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.150.00_0" to="B1B0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B2.150.00_0" to="B1B2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B2.150.00_0" to="B1B2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.150.00_0" to="B1C1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.150.00_0" to="B1C1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2A2.150.00_0" to="B2A2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2A2.150.00_0" to="B2A2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B1.150.00_0" to="B2B1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B1.150.00_0" to="B2B1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B3.150.00_0" to="B2B3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B3.150.00_0" to="B2B3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2C2.150.00_0" to="B2C2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2C2.150.00_0" to="B2C2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3top1" fromLane="0" toLane="0" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3A3.150.00_0" to="B3A3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3A3.150.00_0" to="B3A3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B2.150.00_0" to="B3B2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B2.150.00_0" to="B3B2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3C3.150.00_0" to="B3C3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3C3.150.00_0" to="B3C3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="0" via=":C0_12_0" dir="l" state="m"/>
    <connection from=":C0_12" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0bottom2" fromLane="0" toLane="0" via=":C0_13_0" dir="l" state="m"/>
    <connection from=":C0_13" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0B0" fromLane="0" toLane="0" via=":C0_14_0" dir="l" state="m"/>
    <connection from=":C0_14" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_9" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="0" via=":C0_15_0" dir="l" state="m"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0B0.150.00_0" to="C0B0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0B0.150.00_0" to="C0B0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0C1.150.00_0" to="C0C1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0C1.150.00_0" to="C0C1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0D0.150.00_0" to="C0D0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0D0.150.00_0" to="C0D0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1B1.150.00_0" to="C1B1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.150.00_0" to="C1B1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C0.150.00_0" to="C1C0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C0.150.00_0" to="C1C0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C2.150.00_0" to="C1C2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C2.150.00_0" to="C1C2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1D1.150.00_0" to="C1D1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1D1.150.00_0" to="C1D1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2B2.150.00_0" to="C2B2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2B2.150.00_0" to="C2B2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C1.150.00_0" to="C2C1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C1.150.00_0" to="C2C1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C3.150.00_0" to="C2C3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C3.150.00_0" to="C2C3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2D2.150.00_0" to="C2D2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2D2.150.00_0" to="C2D2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3top2" fromLane="0" toLane="0" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3B3.150.00_0" to="C3B3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3B3.150.00_0" to="C3B3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3C2.150.00_0" to="C3C2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C2.150.00_0" to="C3C2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3D3.150.00_0" to="C3D3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3D3.150.00_0" to="C3D3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_2" to="D0right0" fromLane="0" toLane="0" via=":D0_12_0" dir="l" state="m"/>
    <connection from=":D0_12" to="D0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0bottom3" fromLane="0" toLane="0" via=":D0_13_0" dir="l" state="m"/>
    <connection from=":D0_13" to="D0bottom3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_6" to="D0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_8" to="D0C0" fromLane="0" toLane="0" via=":D0_14_0" dir="l" state="m"/>
    <connection from=":D0_14" to="D0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_9" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_10" to="D0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="0" via=":D0_15_0" dir="l" state="m"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0C0.150.00_0" to="D0C0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0C0.150.00_0" to="D0C0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0D1.150.00_0" to="D0D1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0D1.150.00_0" to="D0D1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1right1" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1right1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" via=":D1_14_0" dir="l" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1C1.150.00_0" to="D1C1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1C1.150.00_0" to="D1C1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D0.150.00_0" to="D1D0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D0.150.00_0" to="D1D0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D2.150.00_0" to="D1D2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D2.150.00_0" to="D1D2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2right2" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2right2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" via=":D2_14_0" dir="l" state="m"/>
    <connection from=":D2_14" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2C2.150.00_0" to="D2C2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2C2.150.00_0" to="D2C2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2D1.150.00_0" to="D2D1.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2D1.150.00_0" to="D2D1.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2D3.150.00_0" to="D2D3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2D3.150.00_0" to="D2D3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3right3" fromLane="0" toLane="0" via=":D3_12_0" dir="l" state="m"/>
    <connection from=":D3_12" to="D3right3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="0" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="0" via=":D3_14_0" dir="l" state="m"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3top3" fromLane="0" toLane="0" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3top3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3C3.150.00_0" to="D3C3.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3C3.150.00_0" to="D3C3.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3D2.150.00_0" to="D3D2.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3D2.150.00_0" to="D3D2.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom0A0.100.00_0" to="bottom0A0.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0A0.100.00_0" to="bottom0A0.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom1B0.100.00_0" to="bottom1B0.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom1B0.100.00_0" to="bottom1B0.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom2C0.100.00_0" to="bottom2C0.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom2C0.100.00_0" to="bottom2C0.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom3D0.100.00_0" to="bottom3D0.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom3D0.100.00_0" to="bottom3D0.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left0A0.100.00_0" to="left0A0.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0A0.100.00_0" to="left0A0.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left1A1.100.00_0" to="left1A1.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left1A1.100.00_0" to="left1A1.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left2A2.100.00_0" to="left2A2.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left2A2.100.00_0" to="left2A2.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left3A3.100.00_0" to="left3A3.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left3A3.100.00_0" to="left3A3.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right0D0.100.00_0" to="right0D0.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0D0.100.00_0" to="right0D0.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right1D1.100.00_0" to="right1D1.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right1D1.100.00_0" to="right1D1.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right2D2.100.00_0" to="right2D2.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right2D2.100.00_0" to="right2D2.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right3D3.100.00_0" to="right3D3.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right3D3.100.00_0" to="right3D3.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top0A3.100.00_0" to="top0A3.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0A3.100.00_0" to="top0A3.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top1B3.100.00_0" to="top1B3.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top1B3.100.00_0" to="top1B3.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top2C3.100.00_0" to="top2C3.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top2C3.100.00_0" to="top2C3.100.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top3D3.100.00_0" to="top3D3.100.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top3D3.100.00_0" to="top3D3.100.00" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
