<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="500.00,500.00" convBoundary="0.00,0.00,2000.00,2000.00" origBoundary="-500.00,-500.00,1500.00,1500.00" projParameter="!"/>

    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1494.75,1018.00 1494.39,1015.48 1493.31,1013.69 1491.52,1012.61 1489.00,1012.25"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" speed="20.00" length="29.00" width="3.50" shape="1494.75,1018.00 1494.75,989.00"/>
        <lane id=":10_1_1" index="1" speed="20.00" length="29.00" width="3.50" shape="1498.25,1018.00 1498.25,989.00"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" speed="10.77" length="8.68" width="3.50" shape="1498.25,1018.00 1499.05,1009.36"/>
    </edge>
    <edge id=":10_16" function="internal">
        <lane id=":10_16_0" index="0" speed="10.77" length="17.77" width="3.50" shape="1499.05,1009.36 1501.44,1003.19 1505.42,999.48 1511.00,998.25"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" speed="8.32" length="15.35" width="3.50" shape="1511.00,1005.25 1508.48,1006.05 1506.69,1008.44 1505.61,1012.42 1505.25,1018.00"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" speed="20.00" length="22.36" width="3.50" shape="1511.00,1005.25 1504.91,1005.80 1500.43,1007.00 1495.73,1008.20 1489.00,1008.75"/>
        <lane id=":10_5_1" index="1" speed="20.00" length="22.36" width="3.50" shape="1511.00,1001.75 1504.91,1002.30 1500.43,1003.50 1495.73,1004.70 1489.00,1005.25"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="1511.00,1001.75 1505.42,1000.95"/>
    </edge>
    <edge id=":10_17" function="internal">
        <lane id=":10_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="1505.42,1000.95 1501.44,998.56 1499.05,994.58 1498.25,989.00"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1505.25,989.00 1505.61,991.52 1506.69,993.31 1508.48,994.39 1511.00,994.75"/>
    </edge>
    <edge id=":10_9" function="internal">
        <lane id=":10_9_0" index="0" speed="20.00" length="29.00" width="3.50" shape="1505.25,989.00 1505.25,1018.00"/>
        <lane id=":10_9_1" index="1" speed="20.00" length="29.00" width="3.50" shape="1501.75,989.00 1501.75,1018.00"/>
    </edge>
    <edge id=":10_11" function="internal">
        <lane id=":10_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="1501.75,989.00 1500.95,994.58"/>
    </edge>
    <edge id=":10_18" function="internal">
        <lane id=":10_18_0" index="0" speed="9.55" length="14.93" width="3.50" shape="1500.95,994.58 1498.56,998.56 1494.58,1000.95 1489.00,1001.75"/>
    </edge>
    <edge id=":10_12" function="internal">
        <lane id=":10_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1489.00,994.75 1491.52,994.39 1493.31,993.31 1494.39,991.52 1494.75,989.00"/>
    </edge>
    <edge id=":10_13" function="internal">
        <lane id=":10_13_0" index="0" speed="20.00" length="22.00" width="3.50" shape="1489.00,994.75 1511.00,994.75"/>
        <lane id=":10_13_1" index="1" speed="20.00" length="22.00" width="3.50" shape="1489.00,998.25 1511.00,998.25"/>
    </edge>
    <edge id=":10_15" function="internal">
        <lane id=":10_15_0" index="0" speed="10.77" length="8.91" width="3.50" shape="1489.00,998.25 1494.58,999.48 1496.92,1001.66"/>
    </edge>
    <edge id=":10_19" function="internal">
        <lane id=":10_19_0" index="0" speed="10.77" length="17.53" width="3.50" shape="1496.92,1001.66 1498.56,1003.19 1500.95,1009.36 1501.75,1018.00"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="494.75,507.00 495.52,501.64 497.81,497.81 501.64,495.52 507.00,494.75"/>
        <lane id=":11_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="498.25,507.00 498.80,503.17 500.44,500.44 503.17,498.80 507.00,498.25"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="507.00,505.25 506.23,505.36 505.69,505.69 505.36,506.23 505.25,507.00"/>
        <lane id=":11_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="507.00,501.75 504.70,502.08 503.06,503.06 502.08,504.70 501.75,507.00"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="994.75,511.00 994.39,508.48 993.31,506.69 991.52,505.61 989.00,505.25"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" speed="20.00" length="22.00" width="3.50" shape="994.75,511.00 994.75,489.00"/>
        <lane id=":12_1_1" index="1" speed="20.00" length="22.00" width="3.50" shape="998.25,511.00 998.25,489.00"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" speed="10.77" length="8.91" width="3.50" shape="998.25,511.00 999.48,505.42 1001.66,503.08"/>
    </edge>
    <edge id=":12_16" function="internal">
        <lane id=":12_16_0" index="0" speed="10.77" length="17.53" width="3.50" shape="1001.66,503.08 1003.19,501.44 1009.36,499.05 1018.00,498.25"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1018.00,505.25 1015.48,505.61 1013.69,506.69 1012.61,508.48 1012.25,511.00"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" speed="20.00" length="29.00" width="3.50" shape="1018.00,505.25 989.00,505.25"/>
        <lane id=":12_5_1" index="1" speed="20.00" length="29.00" width="3.50" shape="1018.00,501.75 989.00,501.75"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" speed="10.77" length="8.68" width="3.50" shape="1018.00,501.75 1009.36,500.95"/>
    </edge>
    <edge id=":12_17" function="internal">
        <lane id=":12_17_0" index="0" speed="10.77" length="17.77" width="3.50" shape="1009.36,500.95 1003.19,498.56 999.48,494.58 998.25,489.00"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" speed="8.32" length="15.35" width="3.50" shape="1005.25,489.00 1006.05,491.52 1008.44,493.31 1012.42,494.39 1018.00,494.75"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" speed="20.00" length="22.36" width="3.50" shape="1005.25,489.00 1005.80,495.09 1007.00,499.57 1008.20,504.27 1008.75,511.00"/>
        <lane id=":12_9_1" index="1" speed="20.00" length="22.36" width="3.50" shape="1001.75,489.00 1002.30,495.09 1003.50,499.57 1004.70,504.27 1005.25,511.00"/>
    </edge>
    <edge id=":12_11" function="internal">
        <lane id=":12_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="1001.75,489.00 1000.95,494.58"/>
    </edge>
    <edge id=":12_18" function="internal">
        <lane id=":12_18_0" index="0" speed="9.55" length="14.93" width="3.50" shape="1000.95,494.58 998.56,498.56 994.58,500.95 989.00,501.75"/>
    </edge>
    <edge id=":12_12" function="internal">
        <lane id=":12_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="989.00,494.75 991.52,494.39 993.31,493.31 994.39,491.52 994.75,489.00"/>
    </edge>
    <edge id=":12_13" function="internal">
        <lane id=":12_13_0" index="0" speed="20.00" length="29.00" width="3.50" shape="989.00,494.75 1018.00,494.75"/>
        <lane id=":12_13_1" index="1" speed="20.00" length="29.00" width="3.50" shape="989.00,498.25 1018.00,498.25"/>
    </edge>
    <edge id=":12_15" function="internal">
        <lane id=":12_15_0" index="0" speed="9.55" length="5.63" width="3.50" shape="989.00,498.25 994.58,499.05"/>
    </edge>
    <edge id=":12_19" function="internal">
        <lane id=":12_19_0" index="0" speed="9.55" length="14.93" width="3.50" shape="994.58,499.05 998.56,501.44 1000.95,505.42 1001.75,511.00"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1494.75,507.00 1494.64,506.23 1494.31,505.69 1493.77,505.36 1493.00,505.25"/>
        <lane id=":13_0_1" index="1" speed="6.36" length="8.47" width="3.50" shape="1498.25,507.00 1497.92,504.70 1496.94,503.06 1495.30,502.08 1493.00,501.75"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" speed="9.37" length="19.76" width="3.50" shape="1493.00,494.75 1498.36,495.52 1502.19,497.81 1504.48,501.64 1505.25,507.00"/>
        <lane id=":13_2_1" index="1" speed="8.01" length="14.11" width="3.50" shape="1493.00,498.25 1496.83,498.80 1499.56,500.44 1501.20,503.17 1501.75,507.00"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="507.00,1505.25 501.64,1504.48 497.81,1502.19 495.52,1498.36 494.75,1493.00"/>
        <lane id=":5_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="507.00,1501.75 503.17,1501.20 500.44,1499.56 498.80,1496.83 498.25,1493.00"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="505.25,1493.00 505.36,1493.77 505.69,1494.31 506.23,1494.64 507.00,1494.75"/>
        <lane id=":5_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="501.75,1493.00 502.08,1495.30 503.06,1496.94 504.70,1497.92 507.00,1498.25"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="8.32" length="15.35" width="3.50" shape="994.75,1511.00 993.95,1508.48 991.56,1506.69 987.58,1505.61 982.00,1505.25"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="20.00" length="22.36" width="3.50" shape="994.75,1511.00 994.20,1504.91 993.00,1500.43 991.80,1495.73 991.25,1489.00"/>
        <lane id=":6_1_1" index="1" speed="20.00" length="22.36" width="3.50" shape="998.25,1511.00 997.70,1504.91 996.50,1500.43 995.30,1495.73 994.75,1489.00"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="998.25,1511.00 999.05,1505.42"/>
    </edge>
    <edge id=":6_16" function="internal">
        <lane id=":6_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="999.05,1505.42 1001.44,1501.44 1005.42,1499.05 1011.00,1498.25"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1011.00,1505.25 1008.48,1505.61 1006.69,1506.69 1005.61,1508.48 1005.25,1511.00"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="20.00" length="29.00" width="3.50" shape="1011.00,1505.25 982.00,1505.25"/>
        <lane id=":6_5_1" index="1" speed="20.00" length="29.00" width="3.50" shape="1011.00,1501.75 982.00,1501.75"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="1011.00,1501.75 1005.42,1500.95"/>
    </edge>
    <edge id=":6_17" function="internal">
        <lane id=":6_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="1005.42,1500.95 1001.44,1498.56 999.05,1494.58 998.25,1489.00"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1005.25,1489.00 1005.61,1491.52 1006.69,1493.31 1008.48,1494.39 1011.00,1494.75"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" speed="20.00" length="22.00" width="3.50" shape="1005.25,1489.00 1005.25,1511.00"/>
        <lane id=":6_9_1" index="1" speed="20.00" length="22.00" width="3.50" shape="1001.75,1489.00 1001.75,1511.00"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" speed="10.77" length="8.91" width="3.50" shape="1001.75,1489.00 1000.52,1494.58 998.34,1496.92"/>
    </edge>
    <edge id=":6_18" function="internal">
        <lane id=":6_18_0" index="0" speed="10.77" length="17.53" width="3.50" shape="998.34,1496.92 996.81,1498.56 990.64,1500.95 982.00,1501.75"/>
    </edge>
    <edge id=":6_12" function="internal">
        <lane id=":6_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="982.00,1494.75 984.52,1494.39 986.31,1493.31 987.39,1491.52 987.75,1489.00"/>
    </edge>
    <edge id=":6_13" function="internal">
        <lane id=":6_13_0" index="0" speed="20.00" length="29.00" width="3.50" shape="982.00,1494.75 1011.00,1494.75"/>
        <lane id=":6_13_1" index="1" speed="20.00" length="29.00" width="3.50" shape="982.00,1498.25 1011.00,1498.25"/>
    </edge>
    <edge id=":6_15" function="internal">
        <lane id=":6_15_0" index="0" speed="10.77" length="8.68" width="3.50" shape="982.00,1498.25 990.64,1499.05"/>
    </edge>
    <edge id=":6_19" function="internal">
        <lane id=":6_19_0" index="0" speed="10.77" length="17.77" width="3.50" shape="990.64,1499.05 996.81,1501.44 1000.52,1505.42 1001.75,1511.00"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="1505.25,1493.00 1504.48,1498.36 1502.19,1502.19 1498.36,1504.48 1493.00,1505.25"/>
        <lane id=":7_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="1501.75,1493.00 1501.20,1496.83 1499.56,1499.56 1496.83,1501.20 1493.00,1501.75"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1493.00,1494.75 1493.77,1494.64 1494.31,1494.31 1494.64,1493.77 1494.75,1493.00"/>
        <lane id=":7_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="1493.00,1498.25 1495.30,1497.92 1496.94,1496.94 1497.92,1495.30 1498.25,1493.00"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="494.75,1011.00 494.39,1008.48 493.31,1006.69 491.52,1005.61 489.00,1005.25"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" speed="20.00" length="29.00" width="3.50" shape="494.75,1011.00 494.75,982.00"/>
        <lane id=":8_1_1" index="1" speed="20.00" length="29.00" width="3.50" shape="498.25,1011.00 498.25,982.00"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="498.25,1011.00 499.05,1005.42"/>
    </edge>
    <edge id=":8_16" function="internal">
        <lane id=":8_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="499.05,1005.42 501.44,1001.44 505.42,999.05 511.00,998.25"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="511.00,1005.25 508.48,1005.61 506.69,1006.69 505.61,1008.48 505.25,1011.00"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" speed="20.00" length="22.00" width="3.50" shape="511.00,1005.25 489.00,1005.25"/>
        <lane id=":8_5_1" index="1" speed="20.00" length="22.00" width="3.50" shape="511.00,1001.75 489.00,1001.75"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" speed="10.77" length="8.91" width="3.50" shape="511.00,1001.75 505.42,1000.52 503.08,998.34"/>
    </edge>
    <edge id=":8_17" function="internal">
        <lane id=":8_17_0" index="0" speed="10.77" length="17.53" width="3.50" shape="503.08,998.34 501.44,996.81 499.05,990.64 498.25,982.00"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="505.25,982.00 505.61,984.52 506.69,986.31 508.48,987.39 511.00,987.75"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" speed="20.00" length="29.00" width="3.50" shape="505.25,982.00 505.25,1011.00"/>
        <lane id=":8_9_1" index="1" speed="20.00" length="29.00" width="3.50" shape="501.75,982.00 501.75,1011.00"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" speed="10.77" length="8.68" width="3.50" shape="501.75,982.00 500.95,990.64"/>
    </edge>
    <edge id=":8_18" function="internal">
        <lane id=":8_18_0" index="0" speed="10.77" length="17.77" width="3.50" shape="500.95,990.64 498.56,996.81 494.58,1000.52 489.00,1001.75"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" speed="8.32" length="15.35" width="3.50" shape="489.00,994.75 491.52,993.95 493.31,991.56 494.39,987.58 494.75,982.00"/>
    </edge>
    <edge id=":8_13" function="internal">
        <lane id=":8_13_0" index="0" speed="20.00" length="22.36" width="3.50" shape="489.00,994.75 495.09,994.20 499.57,993.00 504.27,991.80 511.00,991.25"/>
        <lane id=":8_13_1" index="1" speed="20.00" length="22.36" width="3.50" shape="489.00,998.25 495.09,997.70 499.57,996.50 504.27,995.30 511.00,994.75"/>
    </edge>
    <edge id=":8_15" function="internal">
        <lane id=":8_15_0" index="0" speed="9.55" length="5.63" width="3.50" shape="489.00,998.25 494.58,999.05"/>
    </edge>
    <edge id=":8_19" function="internal">
        <lane id=":8_19_0" index="0" speed="9.55" length="14.93" width="3.50" shape="494.58,999.05 498.56,1001.44 500.95,1005.42 501.75,1011.00"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" speed="8.32" length="15.35" width="3.50" shape="987.75,1018.00 987.39,1012.42 986.31,1008.44 984.52,1006.05 982.00,1005.25"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" speed="20.00" length="36.21" width="3.50" shape="991.25,1018.00 991.80,1006.15 993.00,996.97 994.20,989.30 994.75,982.00"/>
        <lane id=":9_1_1" index="1" speed="20.00" length="36.21" width="3.50" shape="994.75,1018.00 995.30,1006.15 996.50,996.97 997.70,989.30 998.25,982.00"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" speed="11.77" length="31.85" width="3.50" shape="998.25,1018.00 999.48,1009.36 1003.19,1003.19 1009.36,999.48 1018.00,998.25"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" speed="8.32" length="15.35" width="3.50" shape="1018.00,1012.25 1012.42,1012.61 1008.44,1013.69 1006.05,1015.48 1005.25,1018.00"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" speed="20.00" length="36.21" width="3.50" shape="1018.00,1008.75 1006.15,1008.20 996.97,1007.00 989.30,1005.80 982.00,1005.25"/>
        <lane id=":9_5_1" index="1" speed="20.00" length="36.21" width="3.50" shape="1018.00,1005.25 1006.15,1004.70 996.97,1003.50 989.30,1002.30 982.00,1001.75"/>
    </edge>
    <edge id=":9_7" function="internal">
        <lane id=":9_7_0" index="0" speed="11.77" length="31.85" width="3.50" shape="1018.00,1001.75 1009.36,1000.52 1003.19,996.81 999.48,990.64 998.25,982.00"/>
    </edge>
    <edge id=":9_8" function="internal">
        <lane id=":9_8_0" index="0" speed="8.32" length="15.35" width="3.50" shape="1012.25,982.00 1012.61,987.58 1013.69,991.56 1015.48,993.95 1018.00,994.75"/>
    </edge>
    <edge id=":9_9" function="internal">
        <lane id=":9_9_0" index="0" speed="20.00" length="36.21" width="3.50" shape="1008.75,982.00 1008.20,993.85 1007.00,1003.03 1005.80,1010.70 1005.25,1018.00"/>
        <lane id=":9_9_1" index="1" speed="20.00" length="36.21" width="3.50" shape="1005.25,982.00 1004.70,993.85 1003.50,1003.03 1002.30,1010.70 1001.75,1018.00"/>
    </edge>
    <edge id=":9_11" function="internal">
        <lane id=":9_11_0" index="0" speed="11.77" length="31.85" width="3.50" shape="1001.75,982.00 1000.52,990.64 996.81,996.81 990.64,1000.52 982.00,1001.75"/>
    </edge>
    <edge id=":9_12" function="internal">
        <lane id=":9_12_0" index="0" speed="8.32" length="15.35" width="3.50" shape="982.00,987.75 987.58,987.39 991.56,986.31 993.95,984.52 994.75,982.00"/>
    </edge>
    <edge id=":9_13" function="internal">
        <lane id=":9_13_0" index="0" speed="20.00" length="36.21" width="3.50" shape="982.00,991.25 993.85,991.80 1003.03,993.00 1010.70,994.20 1018.00,994.75"/>
        <lane id=":9_13_1" index="1" speed="20.00" length="36.21" width="3.50" shape="982.00,994.75 993.85,995.30 1003.03,996.50 1010.70,997.70 1018.00,998.25"/>
    </edge>
    <edge id=":9_15" function="internal">
        <lane id=":9_15_0" index="0" speed="11.77" length="31.85" width="3.50" shape="982.00,998.25 990.64,999.48 996.81,1003.19 1000.52,1009.36 1001.75,1018.00"/>
    </edge>

    <edge id="10to13" from="10" to="13" priority="1" length="482.50">
        <lane id="10to13_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1494.75,989.00 1494.75,507.00"/>
        <lane id="10to13_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1498.25,989.00 1498.25,507.00"/>
    </edge>
    <edge id="10to3" from="10" to="3" priority="3" length="489.50">
        <lane id="10to3_0" index="0" speed="20.00" length="489.50" width="3.50" shape="1511.00,994.75 2000.00,994.75"/>
        <lane id="10to3_1" index="1" speed="20.00" length="489.50" width="3.50" shape="1511.00,998.25 2000.00,998.25"/>
    </edge>
    <edge id="10to7" from="10" to="7" priority="1" length="482.50">
        <lane id="10to7_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1505.25,1018.00 1505.25,1493.00"/>
        <lane id="10to7_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1501.75,1018.00 1501.75,1493.00"/>
    </edge>
    <edge id="10to9" from="10" to="9" priority="3" length="482.50">
        <lane id="10to9_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1489.00,1012.25 1018.00,1012.25"/>
        <lane id="10to9_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1489.00,1008.75 1018.00,1008.75"/>
        <lane id="10to9_2" index="2" speed="20.00" length="482.50" width="3.50" shape="1489.00,1005.25 1018.00,1005.25"/>
        <lane id="10to9_3" index="3" speed="20.00" length="482.50" width="3.50" shape="1489.00,1001.75 1018.00,1001.75"/>
    </edge>
    <edge id="11to12" from="11" to="12" priority="1" length="482.50">
        <lane id="11to12_0" index="0" speed="20.00" length="482.50" width="3.50" shape="507.00,494.75 989.00,494.75"/>
        <lane id="11to12_1" index="1" speed="20.00" length="482.50" width="3.50" shape="507.00,498.25 989.00,498.25"/>
    </edge>
    <edge id="11to8" from="11" to="8" priority="1" length="482.50">
        <lane id="11to8_0" index="0" speed="20.00" length="482.50" width="3.50" shape="505.25,507.00 505.25,982.00"/>
        <lane id="11to8_1" index="1" speed="20.00" length="482.50" width="3.50" shape="501.75,507.00 501.75,982.00"/>
    </edge>
    <edge id="12to11" from="12" to="11" priority="1" length="482.50">
        <lane id="12to11_0" index="0" speed="20.00" length="482.50" width="3.50" shape="989.00,505.25 507.00,505.25"/>
        <lane id="12to11_1" index="1" speed="20.00" length="482.50" width="3.50" shape="989.00,501.75 507.00,501.75"/>
    </edge>
    <edge id="12to13" from="12" to="13" priority="1" length="482.50">
        <lane id="12to13_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1018.00,494.75 1493.00,494.75"/>
        <lane id="12to13_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1018.00,498.25 1493.00,498.25"/>
    </edge>
    <edge id="12to4" from="12" to="4" priority="3" length="489.50">
        <lane id="12to4_0" index="0" speed="20.00" length="489.50" width="3.50" shape="994.75,489.00 994.75,0.00"/>
        <lane id="12to4_1" index="1" speed="20.00" length="489.50" width="3.50" shape="998.25,489.00 998.25,0.00"/>
    </edge>
    <edge id="12to9" from="12" to="9" priority="3" length="482.50">
        <lane id="12to9_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1012.25,511.00 1012.25,982.00"/>
        <lane id="12to9_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1008.75,511.00 1008.75,982.00"/>
        <lane id="12to9_2" index="2" speed="20.00" length="482.50" width="3.50" shape="1005.25,511.00 1005.25,982.00"/>
        <lane id="12to9_3" index="3" speed="20.00" length="482.50" width="3.50" shape="1001.75,511.00 1001.75,982.00"/>
    </edge>
    <edge id="13to10" from="13" to="10" priority="1" length="482.50">
        <lane id="13to10_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1505.25,507.00 1505.25,989.00"/>
        <lane id="13to10_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1501.75,507.00 1501.75,989.00"/>
    </edge>
    <edge id="13to12" from="13" to="12" priority="1" length="482.50">
        <lane id="13to12_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1493.00,505.25 1018.00,505.25"/>
        <lane id="13to12_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1493.00,501.75 1018.00,501.75"/>
    </edge>
    <edge id="1to6" from="1" to="6" priority="3" length="489.50">
        <lane id="1to6_0" index="0" speed="20.00" length="489.50" width="3.50" shape="994.75,2000.00 994.75,1511.00"/>
        <lane id="1to6_1" index="1" speed="20.00" length="489.50" width="3.50" shape="998.25,2000.00 998.25,1511.00"/>
    </edge>
    <edge id="2to8" from="2" to="8" priority="3" length="489.50">
        <lane id="2to8_0" index="0" speed="20.00" length="489.50" width="3.50" shape="0.00,994.75 489.00,994.75"/>
        <lane id="2to8_1" index="1" speed="20.00" length="489.50" width="3.50" shape="0.00,998.25 489.00,998.25"/>
    </edge>
    <edge id="3to10" from="3" to="10" priority="3" length="489.50">
        <lane id="3to10_0" index="0" speed="20.00" length="489.50" width="3.50" shape="2000.00,1005.25 1511.00,1005.25"/>
        <lane id="3to10_1" index="1" speed="20.00" length="489.50" width="3.50" shape="2000.00,1001.75 1511.00,1001.75"/>
    </edge>
    <edge id="4to12" from="4" to="12" priority="3" length="489.50">
        <lane id="4to12_0" index="0" speed="20.00" length="489.50" width="3.50" shape="1005.25,0.00 1005.25,489.00"/>
        <lane id="4to12_1" index="1" speed="20.00" length="489.50" width="3.50" shape="1001.75,0.00 1001.75,489.00"/>
    </edge>
    <edge id="5to6" from="5" to="6" priority="1" length="482.50">
        <lane id="5to6_0" index="0" speed="20.00" length="482.50" width="3.50" shape="507.00,1494.75 982.00,1494.75"/>
        <lane id="5to6_1" index="1" speed="20.00" length="482.50" width="3.50" shape="507.00,1498.25 982.00,1498.25"/>
    </edge>
    <edge id="5to8" from="5" to="8" priority="1" length="482.50">
        <lane id="5to8_0" index="0" speed="20.00" length="482.50" width="3.50" shape="494.75,1493.00 494.75,1011.00"/>
        <lane id="5to8_1" index="1" speed="20.00" length="482.50" width="3.50" shape="498.25,1493.00 498.25,1011.00"/>
    </edge>
    <edge id="6to1" from="6" to="1" priority="3" length="489.50">
        <lane id="6to1_0" index="0" speed="20.00" length="489.50" width="3.50" shape="1005.25,1511.00 1005.25,2000.00"/>
        <lane id="6to1_1" index="1" speed="20.00" length="489.50" width="3.50" shape="1001.75,1511.00 1001.75,2000.00"/>
    </edge>
    <edge id="6to5" from="6" to="5" priority="1" length="482.50">
        <lane id="6to5_0" index="0" speed="20.00" length="482.50" width="3.50" shape="982.00,1505.25 507.00,1505.25"/>
        <lane id="6to5_1" index="1" speed="20.00" length="482.50" width="3.50" shape="982.00,1501.75 507.00,1501.75"/>
    </edge>
    <edge id="6to7" from="6" to="7" priority="1" length="482.50">
        <lane id="6to7_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1011.00,1494.75 1493.00,1494.75"/>
        <lane id="6to7_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1011.00,1498.25 1493.00,1498.25"/>
    </edge>
    <edge id="6to9" from="6" to="9" priority="3" length="482.50">
        <lane id="6to9_0" index="0" speed="20.00" length="482.50" width="3.50" shape="987.75,1489.00 987.75,1018.00"/>
        <lane id="6to9_1" index="1" speed="20.00" length="482.50" width="3.50" shape="991.25,1489.00 991.25,1018.00"/>
        <lane id="6to9_2" index="2" speed="20.00" length="482.50" width="3.50" shape="994.75,1489.00 994.75,1018.00"/>
        <lane id="6to9_3" index="3" speed="20.00" length="482.50" width="3.50" shape="998.25,1489.00 998.25,1018.00"/>
    </edge>
    <edge id="7to10" from="7" to="10" priority="1" length="482.50">
        <lane id="7to10_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1494.75,1493.00 1494.75,1018.00"/>
        <lane id="7to10_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1498.25,1493.00 1498.25,1018.00"/>
    </edge>
    <edge id="7to6" from="7" to="6" priority="1" length="482.50">
        <lane id="7to6_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1493.00,1505.25 1011.00,1505.25"/>
        <lane id="7to6_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1493.00,1501.75 1011.00,1501.75"/>
    </edge>
    <edge id="8to11" from="8" to="11" priority="1" length="482.50">
        <lane id="8to11_0" index="0" speed="20.00" length="482.50" width="3.50" shape="494.75,982.00 494.75,507.00"/>
        <lane id="8to11_1" index="1" speed="20.00" length="482.50" width="3.50" shape="498.25,982.00 498.25,507.00"/>
    </edge>
    <edge id="8to2" from="8" to="2" priority="3" length="489.50">
        <lane id="8to2_0" index="0" speed="20.00" length="489.50" width="3.50" shape="489.00,1005.25 0.00,1005.25"/>
        <lane id="8to2_1" index="1" speed="20.00" length="489.50" width="3.50" shape="489.00,1001.75 0.00,1001.75"/>
    </edge>
    <edge id="8to5" from="8" to="5" priority="1" length="482.50">
        <lane id="8to5_0" index="0" speed="20.00" length="482.50" width="3.50" shape="505.25,1011.00 505.25,1493.00"/>
        <lane id="8to5_1" index="1" speed="20.00" length="482.50" width="3.50" shape="501.75,1011.00 501.75,1493.00"/>
    </edge>
    <edge id="8to9" from="8" to="9" priority="3" length="482.50">
        <lane id="8to9_0" index="0" speed="20.00" length="482.50" width="3.50" shape="511.00,987.75 982.00,987.75"/>
        <lane id="8to9_1" index="1" speed="20.00" length="482.50" width="3.50" shape="511.00,991.25 982.00,991.25"/>
        <lane id="8to9_2" index="2" speed="20.00" length="482.50" width="3.50" shape="511.00,994.75 982.00,994.75"/>
        <lane id="8to9_3" index="3" speed="20.00" length="482.50" width="3.50" shape="511.00,998.25 982.00,998.25"/>
    </edge>
    <edge id="9to10" from="9" to="10" priority="3" length="482.50">
        <lane id="9to10_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1018.00,994.75 1489.00,994.75"/>
        <lane id="9to10_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1018.00,998.25 1489.00,998.25"/>
    </edge>
    <edge id="9to12" from="9" to="12" priority="3" length="482.50">
        <lane id="9to12_0" index="0" speed="20.00" length="482.50" width="3.50" shape="994.75,982.00 994.75,511.00"/>
        <lane id="9to12_1" index="1" speed="20.00" length="482.50" width="3.50" shape="998.25,982.00 998.25,511.00"/>
    </edge>
    <edge id="9to6" from="9" to="6" priority="3" length="482.50">
        <lane id="9to6_0" index="0" speed="20.00" length="482.50" width="3.50" shape="1005.25,1018.00 1005.25,1489.00"/>
        <lane id="9to6_1" index="1" speed="20.00" length="482.50" width="3.50" shape="1001.75,1018.00 1001.75,1489.00"/>
    </edge>
    <edge id="9to8" from="9" to="8" priority="3" length="482.50">
        <lane id="9to8_0" index="0" speed="20.00" length="482.50" width="3.50" shape="982.00,1005.25 511.00,1005.25"/>
        <lane id="9to8_1" index="1" speed="20.00" length="482.50" width="3.50" shape="982.00,1001.75 511.00,1001.75"/>
    </edge>

    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="40" state="GrrrGGGgrrrrGGGg"/>
        <phase duration="5"  state="Grrryyyyrrrryyyy"/>
        <phase duration="40" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="5"  state="Gyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="11" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="12" type="static" programID="0" offset="0">
        <phase duration="40" state="GGGgGrrrGGGgrrrr"/>
        <phase duration="5"  state="yyyyGrrryyyyrrrr"/>
        <phase duration="40" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="5"  state="rrrrGyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="13" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="5" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="40" state="GGGgrrrrGGGgGrrr"/>
        <phase duration="5"  state="yyyyrrrryyyyGrrr"/>
        <phase duration="40" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="5"  state="rrrryyyyrrrrGyyy"/>
    </tlLogic>
    <tlLogic id="7" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="8" type="static" programID="0" offset="0">
        <phase duration="40" state="rrrrGGGgGrrrGGGg"/>
        <phase duration="5"  state="rrrryyyyGrrryyyy"/>
        <phase duration="40" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="5"  state="yyyyrrrrGyyyrrrr"/>
    </tlLogic>
    <tlLogic id="9" type="static" programID="0" offset="0">
        <phase duration="25" state="grrrgGGrgrrrgGGr"/>
        <phase duration="3"  state="grrrgyyrgrrrgyyr"/>
        <phase duration="15" state="grrrgrrGgrrrgrrG"/>
        <phase duration="3"  state="grrrgrrygrrrgrry"/>
        <phase duration="25" state="gGGrgrrrgGGrgrrr"/>
        <phase duration="3"  state="gyyrgrrrgyyrgrrr"/>
        <phase duration="15" state="grrGgrrrgrrGgrrr"/>
        <phase duration="3"  state="grrygrrrgrrygrrr"/>
    </tlLogic>

    <junction id="1" type="dead_end" x="1000.00" y="2000.00" incLanes="6to1_0 6to1_1" intLanes="" shape="1000.00,2000.00 1007.00,2000.00 1000.00,2000.00"/>
    <junction id="10" type="traffic_light" x="1500.00" y="1000.00" incLanes="7to10_0 7to10_1 3to10_0 3to10_1 13to10_0 13to10_1 9to10_0 9to10_1" intLanes=":10_0_0 :10_1_0 :10_1_1 :10_16_0 :10_4_0 :10_5_0 :10_5_1 :10_17_0 :10_8_0 :10_9_0 :10_9_1 :10_18_0 :10_12_0 :10_13_0 :10_13_1 :10_19_0" shape="1493.00,1018.00 1507.00,1018.00 1507.11,1014.64 1507.44,1011.89 1508.00,1009.75 1508.78,1008.22 1509.78,1007.31 1511.00,1007.00 1511.00,993.00 1508.78,992.56 1508.00,992.00 1507.44,991.22 1507.11,990.22 1507.00,989.00 1493.00,989.00 1492.56,991.22 1492.00,992.00 1491.22,992.56 1490.22,992.89 1489.00,993.00 1489.00,1014.00 1491.22,1014.44 1492.00,1015.00 1492.56,1015.78 1492.89,1016.78">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000011000001110" cont="0"/>
        <request index="6"  response="0000000000001000" foes="1000011000001110" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000010000110" foes="1110000010000110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="11" type="traffic_light" x="500.00" y="500.00" incLanes="8to11_0 8to11_1 12to11_0 12to11_1" intLanes=":11_0_0 :11_0_1 :11_2_0 :11_2_1" shape="493.00,507.00 507.00,507.00 507.00,493.00 502.72,493.39 499.22,494.56 496.50,496.50 494.56,499.22 493.39,502.72">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="12" type="traffic_light" x="1000.00" y="500.00" incLanes="9to12_0 9to12_1 13to12_0 13to12_1 4to12_0 4to12_1 11to12_0 11to12_1" intLanes=":12_0_0 :12_1_0 :12_1_1 :12_16_0 :12_4_0 :12_5_0 :12_5_1 :12_17_0 :12_8_0 :12_9_0 :12_9_1 :12_18_0 :12_12_0 :12_13_0 :12_13_1 :12_19_0" shape="993.00,511.00 1014.00,511.00 1014.44,508.78 1015.00,508.00 1015.78,507.44 1016.78,507.11 1018.00,507.00 1018.00,493.00 1014.64,492.89 1011.89,492.56 1009.75,492.00 1008.22,491.22 1007.31,490.22 1007.00,489.00 993.00,489.00 992.56,491.22 992.00,492.00 991.22,492.56 990.22,492.89 989.00,493.00 989.00,507.00 991.22,507.44 992.00,508.00 992.56,508.78 992.89,509.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="0110000011101000" cont="0"/>
        <request index="10" response="0000000010000000" foes="0110000011101000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101110" foes="0000100001101110" cont="1"/>
    </junction>
    <junction id="13" type="traffic_light" x="1500.00" y="500.00" incLanes="10to13_0 10to13_1 12to13_0 12to13_1" intLanes=":13_0_0 :13_0_1 :13_2_0 :13_2_1" shape="1493.00,507.00 1507.00,507.00 1506.61,502.72 1505.44,499.22 1503.50,496.50 1500.78,494.56 1497.28,493.39 1493.00,493.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="2" type="dead_end" x="0.00" y="1000.00" incLanes="8to2_0 8to2_1" intLanes="" shape="0.00,1000.00 0.00,1007.00 0.00,1000.00"/>
    <junction id="3" type="dead_end" x="2000.00" y="1000.00" incLanes="10to3_0 10to3_1" intLanes="" shape="2000.00,1000.00 2000.00,993.00 2000.00,1000.00"/>
    <junction id="4" type="dead_end" x="1000.00" y="0.00" incLanes="12to4_0 12to4_1" intLanes="" shape="1000.00,0.00 993.00,0.00 1000.00,0.00"/>
    <junction id="5" type="traffic_light" x="500.00" y="1500.00" incLanes="6to5_0 6to5_1 8to5_0 8to5_1" intLanes=":5_0_0 :5_0_1 :5_2_0 :5_2_1" shape="507.00,1507.00 507.00,1493.00 493.00,1493.00 493.39,1497.28 494.56,1500.78 496.50,1503.50 499.22,1505.44 502.72,1506.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="6" type="traffic_light" x="1000.00" y="1500.00" incLanes="1to6_0 1to6_1 7to6_0 7to6_1 9to6_0 9to6_1 5to6_0 5to6_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_16_0 :6_4_0 :6_5_0 :6_5_1 :6_17_0 :6_8_0 :6_9_0 :6_9_1 :6_18_0 :6_12_0 :6_13_0 :6_13_1 :6_19_0" shape="993.00,1511.00 1007.00,1511.00 1007.44,1508.78 1008.00,1508.00 1008.78,1507.44 1009.78,1507.11 1011.00,1507.00 1011.00,1493.00 1008.78,1492.56 1008.00,1492.00 1007.44,1491.22 1007.11,1490.22 1007.00,1489.00 986.00,1489.00 985.56,1491.22 985.00,1492.00 984.22,1492.56 983.22,1492.89 982.00,1493.00 982.00,1507.00 985.36,1507.11 988.11,1507.44 990.25,1508.00 991.78,1508.78 992.69,1509.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1110100001100000" cont="0"/>
        <request index="2"  response="1000000000000000" foes="1110100001100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001000" foes="0110111000001000" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="7" type="traffic_light" x="1500.00" y="1500.00" incLanes="10to7_0 10to7_1 6to7_0 6to7_1" intLanes=":7_0_0 :7_0_1 :7_2_0 :7_2_1" shape="1507.00,1493.00 1493.00,1493.00 1493.00,1507.00 1497.28,1506.61 1500.78,1505.44 1503.50,1503.50 1505.44,1500.78 1506.61,1497.28">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="8" type="traffic_light" x="500.00" y="1000.00" incLanes="5to8_0 5to8_1 9to8_0 9to8_1 11to8_0 11to8_1 2to8_0 2to8_1" intLanes=":8_0_0 :8_1_0 :8_1_1 :8_16_0 :8_4_0 :8_5_0 :8_5_1 :8_17_0 :8_8_0 :8_9_0 :8_9_1 :8_18_0 :8_12_0 :8_13_0 :8_13_1 :8_19_0" shape="493.00,1011.00 507.00,1011.00 507.44,1008.78 508.00,1008.00 508.78,1007.44 509.78,1007.11 511.00,1007.00 511.00,986.00 508.78,985.56 508.00,985.00 507.44,984.22 507.11,983.22 507.00,982.00 493.00,982.00 492.89,985.36 492.56,988.11 492.00,990.25 491.22,991.78 490.22,992.69 489.00,993.00 489.00,1007.00 491.22,1007.44 492.00,1008.00 492.56,1008.78 492.89,1009.78">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011011100000" foes="1000011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111010000110" cont="0"/>
        <request index="14" response="0000100000000000" foes="0000111010000110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="9" type="traffic_light" x="1000.00" y="1000.00" incLanes="6to9_0 6to9_1 6to9_2 6to9_3 10to9_0 10to9_1 10to9_2 10to9_3 12to9_0 12to9_1 12to9_2 12to9_3 8to9_0 8to9_1 8to9_2 8to9_3" intLanes=":9_0_0 :9_1_0 :9_1_1 :9_3_0 :9_4_0 :9_5_0 :9_5_1 :9_7_0 :9_8_0 :9_9_0 :9_9_1 :9_11_0 :9_12_0 :9_13_0 :9_13_1 :9_15_0" shape="986.00,1018.00 1007.00,1018.00 1008.22,1015.78 1009.75,1015.00 1011.89,1014.44 1014.64,1014.11 1018.00,1014.00 1018.00,993.00 1015.78,991.78 1015.00,990.25 1014.44,988.11 1014.11,985.36 1014.00,982.00 993.00,982.00 991.78,984.22 990.25,985.00 988.11,985.56 985.36,985.89 982.00,986.00 982.00,1007.00 984.22,1008.22 985.00,1009.75 985.56,1011.89 985.89,1014.64">
        <request index="0"  response="0000100001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="1000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0110000000001000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000010000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>

    <junction id=":10_16_0" type="internal" x="1499.05" y="1009.36" incLanes=":10_3_0 13to10_0 13to10_1" intLanes=":10_5_0 :10_5_1 :10_7_0 :10_8_0 :10_9_0 :10_9_1 :10_13_0 :10_13_1 :10_15_0"/>
    <junction id=":10_17_0" type="internal" x="1505.42" y="1000.95" incLanes=":10_7_0 9to10_0 9to10_1" intLanes=":10_1_0 :10_1_1 :10_3_0 :10_9_0 :10_9_1 :10_11_0 :10_12_0 :10_13_0 :10_13_1"/>
    <junction id=":10_18_0" type="internal" x="1500.95" y="994.58" incLanes=":10_11_0 7to10_0 7to10_1" intLanes=":10_1_0 :10_1_1 :10_7_0 :10_13_0 :10_13_1 :10_15_0"/>
    <junction id=":10_19_0" type="internal" x="1496.92" y="1001.66" incLanes=":10_15_0 3to10_0 3to10_1" intLanes=":10_1_0 :10_1_1 :10_3_0 :10_4_0 :10_5_0 :10_5_1 :10_9_0 :10_9_1 :10_11_0"/>
    <junction id=":12_16_0" type="internal" x="1001.66" y="503.08" incLanes=":12_3_0 4to12_0 4to12_1" intLanes=":12_5_0 :12_5_1 :12_7_0 :12_8_0 :12_9_0 :12_9_1 :12_13_0 :12_13_1 :12_15_0"/>
    <junction id=":12_17_0" type="internal" x="1009.36" y="500.95" incLanes=":12_7_0 11to12_0 11to12_1" intLanes=":12_1_0 :12_1_1 :12_3_0 :12_9_0 :12_9_1 :12_11_0 :12_12_0 :12_13_0 :12_13_1"/>
    <junction id=":12_18_0" type="internal" x="1000.95" y="494.58" incLanes=":12_11_0 9to12_0 9to12_1" intLanes=":12_0_0 :12_1_0 :12_1_1 :12_5_0 :12_5_1 :12_7_0 :12_13_0 :12_13_1 :12_15_0"/>
    <junction id=":12_19_0" type="internal" x="994.58" y="499.05" incLanes=":12_15_0 13to12_0 13to12_1" intLanes=":12_1_0 :12_1_1 :12_3_0 :12_5_0 :12_5_1 :12_11_0"/>
    <junction id=":6_16_0" type="internal" x="999.05" y="1505.42" incLanes=":6_3_0 9to6_0 9to6_1" intLanes=":6_5_0 :6_5_1 :6_7_0 :6_8_0 :6_9_0 :6_9_1 :6_13_0 :6_13_1 :6_15_0"/>
    <junction id=":6_17_0" type="internal" x="1005.42" y="1500.95" incLanes=":6_7_0 5to6_0 5to6_1" intLanes=":6_3_0 :6_9_0 :6_9_1 :6_11_0 :6_13_0 :6_13_1"/>
    <junction id=":6_18_0" type="internal" x="998.34" y="1496.92" incLanes=":6_11_0 1to6_0 1to6_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_5_0 :6_5_1 :6_7_0 :6_13_0 :6_13_1 :6_15_0"/>
    <junction id=":6_19_0" type="internal" x="990.64" y="1499.05" incLanes=":6_15_0 7to6_0 7to6_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_4_0 :6_5_0 :6_5_1 :6_9_0 :6_9_1 :6_11_0"/>
    <junction id=":8_16_0" type="internal" x="499.05" y="1005.42" incLanes=":8_3_0 11to8_0 11to8_1" intLanes=":8_5_0 :8_5_1 :8_7_0 :8_9_0 :8_9_1 :8_15_0"/>
    <junction id=":8_17_0" type="internal" x="503.08" y="998.34" incLanes=":8_7_0 2to8_0 2to8_1" intLanes=":8_1_0 :8_1_1 :8_3_0 :8_9_0 :8_9_1 :8_11_0 :8_12_0 :8_13_0 :8_13_1"/>
    <junction id=":8_18_0" type="internal" x="500.95" y="990.64" incLanes=":8_11_0 5to8_0 5to8_1" intLanes=":8_0_0 :8_1_0 :8_1_1 :8_5_0 :8_5_1 :8_7_0 :8_13_0 :8_13_1 :8_15_0"/>
    <junction id=":8_19_0" type="internal" x="494.58" y="999.05" incLanes=":8_15_0 9to8_0 9to8_1" intLanes=":8_1_0 :8_1_1 :8_3_0 :8_4_0 :8_5_0 :8_5_1 :8_9_0 :8_9_1 :8_11_0"/>

    <connection from="10to13" to="13to12" fromLane="0" toLane="0" via=":13_0_0" tl="13" linkIndex="0" dir="r" state="O"/>
    <connection from="10to13" to="13to12" fromLane="1" toLane="1" via=":13_0_1" tl="13" linkIndex="1" dir="r" state="O"/>
    <connection from="10to7" to="7to6" fromLane="0" toLane="0" via=":7_0_0" tl="7" linkIndex="0" dir="l" state="O"/>
    <connection from="10to7" to="7to6" fromLane="1" toLane="1" via=":7_0_1" tl="7" linkIndex="1" dir="l" state="O"/>
    <connection from="10to9" to="9to6" fromLane="0" toLane="0" via=":9_4_0" tl="9" linkIndex="4" dir="r" state="o"/>
    <connection from="10to9" to="9to8" fromLane="1" toLane="0" via=":9_5_0" tl="9" linkIndex="5" dir="s" state="o"/>
    <connection from="10to9" to="9to8" fromLane="2" toLane="1" via=":9_5_1" tl="9" linkIndex="6" dir="s" state="o"/>
    <connection from="10to9" to="9to12" fromLane="3" toLane="1" via=":9_7_0" tl="9" linkIndex="7" dir="l" state="o"/>
    <connection from="11to12" to="12to4" fromLane="0" toLane="0" via=":12_12_0" tl="12" linkIndex="12" dir="r" state="o"/>
    <connection from="11to12" to="12to13" fromLane="0" toLane="0" via=":12_13_0" tl="12" linkIndex="13" dir="s" state="o"/>
    <connection from="11to12" to="12to13" fromLane="1" toLane="1" via=":12_13_1" tl="12" linkIndex="14" dir="s" state="o"/>
    <connection from="11to12" to="12to9" fromLane="1" toLane="3" via=":12_15_0" tl="12" linkIndex="15" dir="l" state="o"/>
    <connection from="11to8" to="8to9" fromLane="0" toLane="0" via=":8_8_0" tl="8" linkIndex="8" dir="r" state="O"/>
    <connection from="11to8" to="8to5" fromLane="0" toLane="0" via=":8_9_0" tl="8" linkIndex="9" dir="s" state="o"/>
    <connection from="11to8" to="8to5" fromLane="1" toLane="1" via=":8_9_1" tl="8" linkIndex="10" dir="s" state="o"/>
    <connection from="11to8" to="8to2" fromLane="1" toLane="1" via=":8_11_0" tl="8" linkIndex="11" dir="l" state="o"/>
    <connection from="12to11" to="11to8" fromLane="0" toLane="0" via=":11_2_0" tl="11" linkIndex="2" dir="r" state="O"/>
    <connection from="12to11" to="11to8" fromLane="1" toLane="1" via=":11_2_1" tl="11" linkIndex="3" dir="r" state="O"/>
    <connection from="12to13" to="13to10" fromLane="0" toLane="0" via=":13_2_0" tl="13" linkIndex="2" dir="l" state="O"/>
    <connection from="12to13" to="13to10" fromLane="1" toLane="1" via=":13_2_1" tl="13" linkIndex="3" dir="l" state="O"/>
    <connection from="12to9" to="9to10" fromLane="0" toLane="0" via=":9_8_0" tl="9" linkIndex="8" dir="r" state="O"/>
    <connection from="12to9" to="9to6" fromLane="1" toLane="0" via=":9_9_0" tl="9" linkIndex="9" dir="s" state="O"/>
    <connection from="12to9" to="9to6" fromLane="2" toLane="1" via=":9_9_1" tl="9" linkIndex="10" dir="s" state="O"/>
    <connection from="12to9" to="9to8" fromLane="3" toLane="1" via=":9_11_0" tl="9" linkIndex="11" dir="l" state="o"/>
    <connection from="13to10" to="10to3" fromLane="0" toLane="0" via=":10_8_0" tl="10" linkIndex="8" dir="r" state="o"/>
    <connection from="13to10" to="10to7" fromLane="0" toLane="0" via=":10_9_0" tl="10" linkIndex="9" dir="s" state="o"/>
    <connection from="13to10" to="10to7" fromLane="1" toLane="1" via=":10_9_1" tl="10" linkIndex="10" dir="s" state="o"/>
    <connection from="13to10" to="10to9" fromLane="1" toLane="3" via=":10_11_0" tl="10" linkIndex="11" dir="l" state="o"/>
    <connection from="13to12" to="12to9" fromLane="0" toLane="0" via=":12_4_0" tl="12" linkIndex="4" dir="r" state="O"/>
    <connection from="13to12" to="12to11" fromLane="0" toLane="0" via=":12_5_0" tl="12" linkIndex="5" dir="s" state="o"/>
    <connection from="13to12" to="12to11" fromLane="1" toLane="1" via=":12_5_1" tl="12" linkIndex="6" dir="s" state="o"/>
    <connection from="13to12" to="12to4" fromLane="1" toLane="1" via=":12_7_0" tl="12" linkIndex="7" dir="l" state="o"/>
    <connection from="1to6" to="6to5" fromLane="0" toLane="0" via=":6_0_0" tl="6" linkIndex="0" dir="r" state="O"/>
    <connection from="1to6" to="6to9" fromLane="0" toLane="1" via=":6_1_0" tl="6" linkIndex="1" dir="s" state="O"/>
    <connection from="1to6" to="6to9" fromLane="1" toLane="2" via=":6_1_1" tl="6" linkIndex="2" dir="s" state="O"/>
    <connection from="1to6" to="6to7" fromLane="1" toLane="1" via=":6_3_0" tl="6" linkIndex="3" dir="l" state="o"/>
    <connection from="2to8" to="8to11" fromLane="0" toLane="0" via=":8_12_0" tl="8" linkIndex="12" dir="r" state="O"/>
    <connection from="2to8" to="8to9" fromLane="0" toLane="1" via=":8_13_0" tl="8" linkIndex="13" dir="s" state="O"/>
    <connection from="2to8" to="8to9" fromLane="1" toLane="2" via=":8_13_1" tl="8" linkIndex="14" dir="s" state="O"/>
    <connection from="2to8" to="8to5" fromLane="1" toLane="1" via=":8_15_0" tl="8" linkIndex="15" dir="l" state="o"/>
    <connection from="3to10" to="10to7" fromLane="0" toLane="0" via=":10_4_0" tl="10" linkIndex="4" dir="r" state="O"/>
    <connection from="3to10" to="10to9" fromLane="0" toLane="1" via=":10_5_0" tl="10" linkIndex="5" dir="s" state="O"/>
    <connection from="3to10" to="10to9" fromLane="1" toLane="2" via=":10_5_1" tl="10" linkIndex="6" dir="s" state="O"/>
    <connection from="3to10" to="10to13" fromLane="1" toLane="1" via=":10_7_0" tl="10" linkIndex="7" dir="l" state="o"/>
    <connection from="4to12" to="12to13" fromLane="0" toLane="0" via=":12_8_0" tl="12" linkIndex="8" dir="r" state="O"/>
    <connection from="4to12" to="12to9" fromLane="0" toLane="1" via=":12_9_0" tl="12" linkIndex="9" dir="s" state="O"/>
    <connection from="4to12" to="12to9" fromLane="1" toLane="2" via=":12_9_1" tl="12" linkIndex="10" dir="s" state="O"/>
    <connection from="4to12" to="12to11" fromLane="1" toLane="1" via=":12_11_0" tl="12" linkIndex="11" dir="l" state="o"/>
    <connection from="5to6" to="6to9" fromLane="0" toLane="0" via=":6_12_0" tl="6" linkIndex="12" dir="r" state="O"/>
    <connection from="5to6" to="6to7" fromLane="0" toLane="0" via=":6_13_0" tl="6" linkIndex="13" dir="s" state="o"/>
    <connection from="5to6" to="6to7" fromLane="1" toLane="1" via=":6_13_1" tl="6" linkIndex="14" dir="s" state="o"/>
    <connection from="5to6" to="6to1" fromLane="1" toLane="1" via=":6_15_0" tl="6" linkIndex="15" dir="l" state="o"/>
    <connection from="5to8" to="8to2" fromLane="0" toLane="0" via=":8_0_0" tl="8" linkIndex="0" dir="r" state="o"/>
    <connection from="5to8" to="8to11" fromLane="0" toLane="0" via=":8_1_0" tl="8" linkIndex="1" dir="s" state="o"/>
    <connection from="5to8" to="8to11" fromLane="1" toLane="1" via=":8_1_1" tl="8" linkIndex="2" dir="s" state="o"/>
    <connection from="5to8" to="8to9" fromLane="1" toLane="3" via=":8_3_0" tl="8" linkIndex="3" dir="l" state="o"/>
    <connection from="6to5" to="5to8" fromLane="0" toLane="0" via=":5_0_0" tl="5" linkIndex="0" dir="l" state="O"/>
    <connection from="6to5" to="5to8" fromLane="1" toLane="1" via=":5_0_1" tl="5" linkIndex="1" dir="l" state="O"/>
    <connection from="6to7" to="7to10" fromLane="0" toLane="0" via=":7_2_0" tl="7" linkIndex="2" dir="r" state="O"/>
    <connection from="6to7" to="7to10" fromLane="1" toLane="1" via=":7_2_1" tl="7" linkIndex="3" dir="r" state="O"/>
    <connection from="6to9" to="9to8" fromLane="0" toLane="0" via=":9_0_0" tl="9" linkIndex="0" dir="r" state="O"/>
    <connection from="6to9" to="9to12" fromLane="1" toLane="0" via=":9_1_0" tl="9" linkIndex="1" dir="s" state="O"/>
    <connection from="6to9" to="9to12" fromLane="2" toLane="1" via=":9_1_1" tl="9" linkIndex="2" dir="s" state="O"/>
    <connection from="6to9" to="9to10" fromLane="3" toLane="1" via=":9_3_0" tl="9" linkIndex="3" dir="l" state="o"/>
    <connection from="7to10" to="10to9" fromLane="0" toLane="0" via=":10_0_0" tl="10" linkIndex="0" dir="r" state="O"/>
    <connection from="7to10" to="10to13" fromLane="0" toLane="0" via=":10_1_0" tl="10" linkIndex="1" dir="s" state="o"/>
    <connection from="7to10" to="10to13" fromLane="1" toLane="1" via=":10_1_1" tl="10" linkIndex="2" dir="s" state="o"/>
    <connection from="7to10" to="10to3" fromLane="1" toLane="1" via=":10_3_0" tl="10" linkIndex="3" dir="l" state="o"/>
    <connection from="7to6" to="6to1" fromLane="0" toLane="0" via=":6_4_0" tl="6" linkIndex="4" dir="r" state="o"/>
    <connection from="7to6" to="6to5" fromLane="0" toLane="0" via=":6_5_0" tl="6" linkIndex="5" dir="s" state="o"/>
    <connection from="7to6" to="6to5" fromLane="1" toLane="1" via=":6_5_1" tl="6" linkIndex="6" dir="s" state="o"/>
    <connection from="7to6" to="6to9" fromLane="1" toLane="3" via=":6_7_0" tl="6" linkIndex="7" dir="l" state="o"/>
    <connection from="8to11" to="11to12" fromLane="0" toLane="0" via=":11_0_0" tl="11" linkIndex="0" dir="l" state="O"/>
    <connection from="8to11" to="11to12" fromLane="1" toLane="1" via=":11_0_1" tl="11" linkIndex="1" dir="l" state="O"/>
    <connection from="8to5" to="5to6" fromLane="0" toLane="0" via=":5_2_0" tl="5" linkIndex="2" dir="r" state="O"/>
    <connection from="8to5" to="5to6" fromLane="1" toLane="1" via=":5_2_1" tl="5" linkIndex="3" dir="r" state="O"/>
    <connection from="8to9" to="9to12" fromLane="0" toLane="0" via=":9_12_0" tl="9" linkIndex="12" dir="r" state="o"/>
    <connection from="8to9" to="9to10" fromLane="1" toLane="0" via=":9_13_0" tl="9" linkIndex="13" dir="s" state="o"/>
    <connection from="8to9" to="9to10" fromLane="2" toLane="1" via=":9_13_1" tl="9" linkIndex="14" dir="s" state="o"/>
    <connection from="8to9" to="9to6" fromLane="3" toLane="1" via=":9_15_0" tl="9" linkIndex="15" dir="l" state="o"/>
    <connection from="9to10" to="10to13" fromLane="0" toLane="0" via=":10_12_0" tl="10" linkIndex="12" dir="r" state="O"/>
    <connection from="9to10" to="10to3" fromLane="0" toLane="0" via=":10_13_0" tl="10" linkIndex="13" dir="s" state="O"/>
    <connection from="9to10" to="10to3" fromLane="1" toLane="1" via=":10_13_1" tl="10" linkIndex="14" dir="s" state="O"/>
    <connection from="9to10" to="10to7" fromLane="1" toLane="1" via=":10_15_0" tl="10" linkIndex="15" dir="l" state="o"/>
    <connection from="9to12" to="12to11" fromLane="0" toLane="0" via=":12_0_0" tl="12" linkIndex="0" dir="r" state="O"/>
    <connection from="9to12" to="12to4" fromLane="0" toLane="0" via=":12_1_0" tl="12" linkIndex="1" dir="s" state="O"/>
    <connection from="9to12" to="12to4" fromLane="1" toLane="1" via=":12_1_1" tl="12" linkIndex="2" dir="s" state="O"/>
    <connection from="9to12" to="12to13" fromLane="1" toLane="1" via=":12_3_0" tl="12" linkIndex="3" dir="l" state="o"/>
    <connection from="9to6" to="6to7" fromLane="0" toLane="0" via=":6_8_0" tl="6" linkIndex="8" dir="r" state="O"/>
    <connection from="9to6" to="6to1" fromLane="0" toLane="0" via=":6_9_0" tl="6" linkIndex="9" dir="s" state="O"/>
    <connection from="9to6" to="6to1" fromLane="1" toLane="1" via=":6_9_1" tl="6" linkIndex="10" dir="s" state="O"/>
    <connection from="9to6" to="6to5" fromLane="1" toLane="1" via=":6_11_0" tl="6" linkIndex="11" dir="l" state="o"/>
    <connection from="9to8" to="8to5" fromLane="0" toLane="0" via=":8_4_0" tl="8" linkIndex="4" dir="r" state="O"/>
    <connection from="9to8" to="8to2" fromLane="0" toLane="0" via=":8_5_0" tl="8" linkIndex="5" dir="s" state="O"/>
    <connection from="9to8" to="8to2" fromLane="1" toLane="1" via=":8_5_1" tl="8" linkIndex="6" dir="s" state="O"/>
    <connection from="9to8" to="8to11" fromLane="1" toLane="1" via=":8_7_0" tl="8" linkIndex="7" dir="l" state="o"/>

    <connection from=":10_0" to="10to9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_1" to="10to13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_1" to="10to13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_3" to="10to3" fromLane="0" toLane="1" via=":10_16_0" dir="l" state="m"/>
    <connection from=":10_16" to="10to3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_4" to="10to7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_5" to="10to9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_5" to="10to9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_7" to="10to13" fromLane="0" toLane="1" via=":10_17_0" dir="l" state="m"/>
    <connection from=":10_17" to="10to13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_8" to="10to3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_9" to="10to7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_9" to="10to7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_11" to="10to9" fromLane="0" toLane="3" via=":10_18_0" dir="l" state="m"/>
    <connection from=":10_18" to="10to9" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":10_12" to="10to13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_13" to="10to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_13" to="10to3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_15" to="10to7" fromLane="0" toLane="1" via=":10_19_0" dir="l" state="m"/>
    <connection from=":10_19" to="10to7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_0" to="11to12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_0" to="11to12" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":11_2" to="11to8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_2" to="11to8" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":12_0" to="12to11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_1" to="12to4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_1" to="12to4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":12_3" to="12to13" fromLane="0" toLane="1" via=":12_16_0" dir="l" state="m"/>
    <connection from=":12_16" to="12to13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_4" to="12to9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_5" to="12to11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_5" to="12to11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":12_7" to="12to4" fromLane="0" toLane="1" via=":12_17_0" dir="l" state="m"/>
    <connection from=":12_17" to="12to4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_8" to="12to13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_9" to="12to9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":12_9" to="12to9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":12_11" to="12to11" fromLane="0" toLane="1" via=":12_18_0" dir="l" state="m"/>
    <connection from=":12_18" to="12to11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_12" to="12to4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_13" to="12to13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_13" to="12to13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":12_15" to="12to9" fromLane="0" toLane="3" via=":12_19_0" dir="l" state="m"/>
    <connection from=":12_19" to="12to9" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":13_0" to="13to12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_0" to="13to12" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":13_2" to="13to10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_2" to="13to10" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":5_0" to="5to8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5_0" to="5to8" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":5_2" to="5to6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_2" to="5to6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":6_0" to="6to5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="6to9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_1" to="6to9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_3" to="6to7" fromLane="0" toLane="1" via=":6_16_0" dir="l" state="m"/>
    <connection from=":6_16" to="6to7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_4" to="6to1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_5" to="6to5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_5" to="6to5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_7" to="6to9" fromLane="0" toLane="3" via=":6_17_0" dir="l" state="m"/>
    <connection from=":6_17" to="6to9" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":6_8" to="6to7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_9" to="6to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_9" to="6to1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_11" to="6to5" fromLane="0" toLane="1" via=":6_18_0" dir="l" state="m"/>
    <connection from=":6_18" to="6to5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_12" to="6to9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_13" to="6to7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_13" to="6to7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_15" to="6to1" fromLane="0" toLane="1" via=":6_19_0" dir="l" state="m"/>
    <connection from=":6_19" to="6to1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_0" to="7to6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_0" to="7to6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":7_2" to="7to10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_2" to="7to10" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":8_0" to="8to2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="8to11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_1" to="8to11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_3" to="8to9" fromLane="0" toLane="3" via=":8_16_0" dir="l" state="m"/>
    <connection from=":8_16" to="8to9" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":8_4" to="8to5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_5" to="8to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="8to2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_7" to="8to11" fromLane="0" toLane="1" via=":8_17_0" dir="l" state="m"/>
    <connection from=":8_17" to="8to11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_8" to="8to9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_9" to="8to5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_9" to="8to5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_11" to="8to2" fromLane="0" toLane="1" via=":8_18_0" dir="l" state="m"/>
    <connection from=":8_18" to="8to2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_12" to="8to11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_13" to="8to9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_13" to="8to9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":8_15" to="8to5" fromLane="0" toLane="1" via=":8_19_0" dir="l" state="m"/>
    <connection from=":8_19" to="8to5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_0" to="9to8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_1" to="9to12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_1" to="9to12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_3" to="9to10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_4" to="9to6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_5" to="9to8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_5" to="9to8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_7" to="9to12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_8" to="9to10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_9" to="9to6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_9" to="9to6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_11" to="9to8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_12" to="9to12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_13" to="9to10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_13" to="9to10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_15" to="9to6" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
