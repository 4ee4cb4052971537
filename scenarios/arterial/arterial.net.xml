<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1400.00,400.00" origBoundary="0.00,0.00,1400.00,400.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="196.80,208.80 196.45,206.35 195.40,204.60 193.65,203.55 191.20,203.20"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="17.60" shape="196.80,208.80 196.80,191.20"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="8.67" length="5.56" shape="200.00,208.80 200.55,203.55 200.66,203.29"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="8.67" length="11.29" shape="200.66,203.29 202.20,199.80 204.95,197.55 208.80,196.80"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="6.51" length="9.03" shape="208.80,203.20 206.35,203.55 204.60,204.60 203.55,206.35 203.20,208.80"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="13.89" length="17.60" shape="208.80,203.20 191.20,203.20"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="8.67" length="5.56" shape="208.80,200.00 203.55,199.45 203.29,199.34"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="8.67" length="11.29" shape="203.29,199.34 199.80,197.80 197.55,195.05 196.80,191.20"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="6.51" length="9.03" shape="203.20,191.20 203.55,193.65 204.60,195.40 206.35,196.45 208.80,196.80"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="13.89" length="17.60" shape="203.20,191.20 203.20,208.80"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="8.67" length="5.56" shape="200.00,191.20 199.45,196.45 199.34,196.71"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="8.67" length="11.29" shape="199.34,196.71 197.80,200.20 195.05,202.45 191.20,203.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="6.51" length="9.03" shape="191.20,196.80 193.65,196.45 195.40,195.40 196.45,193.65 196.80,191.20"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="13.89" length="17.60" shape="191.20,196.80 208.80,196.80"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="8.67" length="5.56" shape="191.20,200.00 196.45,200.55 196.71,200.66"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="8.67" length="11.29" shape="196.71,200.66 200.20,202.20 202.45,204.95 203.20,208.80"/>
    </edge>
    <edge id=":A0B0.200.00_0" function="internal">
        <lane id=":A0B0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="396.00,196.80 404.00,196.80"/>
        <lane id=":A0B0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="396.00,196.80 398.46,197.30 400.00,198.40 401.54,199.50 404.00,200.00"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="446.80,208.80 446.45,206.35 445.40,204.60 443.65,203.55 441.20,203.20"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="17.60" shape="446.80,208.80 446.80,191.20"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="8.67" length="5.56" shape="450.00,208.80 450.55,203.55 450.66,203.29"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="8.67" length="11.29" shape="450.66,203.29 452.20,199.80 454.95,197.55 458.80,196.80"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="458.80,203.20 456.35,203.55 454.60,204.60 453.55,206.35 453.20,208.80"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="17.60" shape="458.80,203.20 441.20,203.20"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.67" length="5.56" shape="458.80,200.00 453.55,199.45 453.29,199.34"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="8.67" length="11.29" shape="453.29,199.34 449.80,197.80 447.55,195.05 446.80,191.20"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="6.51" length="9.03" shape="453.20,191.20 453.55,193.65 454.60,195.40 456.35,196.45 458.80,196.80"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="17.60" shape="453.20,191.20 453.20,208.80"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="8.67" length="5.56" shape="450.00,191.20 449.45,196.45 449.34,196.71"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="8.67" length="11.29" shape="449.34,196.71 447.80,200.20 445.05,202.45 441.20,203.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="6.51" length="9.03" shape="441.20,196.80 443.65,196.45 445.40,195.40 446.45,193.65 446.80,191.20"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="13.89" length="17.60" shape="441.20,196.80 458.80,196.80"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="8.67" length="5.56" shape="441.20,200.00 446.45,200.55 446.71,200.66"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="8.67" length="11.29" shape="446.71,200.66 450.20,202.20 452.45,204.95 453.20,208.80"/>
    </edge>
    <edge id=":B0A0.200.00_0" function="internal">
        <lane id=":B0A0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="254.00,203.20 246.00,203.20"/>
        <lane id=":B0A0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="254.00,203.20 251.54,202.70 250.00,201.60 248.46,200.50 246.00,200.00"/>
    </edge>
    <edge id=":B0C0.200.00_0" function="internal">
        <lane id=":B0C0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="646.00,196.80 654.00,196.80"/>
        <lane id=":B0C0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="646.00,196.80 648.46,197.30 650.00,198.40 651.54,199.50 654.00,200.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="696.80,208.80 696.45,206.35 695.40,204.60 693.65,203.55 691.20,203.20"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="17.60" shape="696.80,208.80 696.80,191.20"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.67" length="5.56" shape="700.00,208.80 700.55,203.55 700.66,203.29"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="8.67" length="11.29" shape="700.66,203.29 702.20,199.80 704.95,197.55 708.80,196.80"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="708.80,203.20 706.35,203.55 704.60,204.60 703.55,206.35 703.20,208.80"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="17.60" shape="708.80,203.20 691.20,203.20"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.67" length="5.56" shape="708.80,200.00 703.55,199.45 703.29,199.34"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="8.67" length="11.29" shape="703.29,199.34 699.80,197.80 697.55,195.05 696.80,191.20"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="6.51" length="9.03" shape="703.20,191.20 703.55,193.65 704.60,195.40 706.35,196.45 708.80,196.80"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="17.60" shape="703.20,191.20 703.20,208.80"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="8.67" length="5.56" shape="700.00,191.20 699.45,196.45 699.34,196.71"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="8.67" length="11.29" shape="699.34,196.71 697.80,200.20 695.05,202.45 691.20,203.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="6.51" length="9.03" shape="691.20,196.80 693.65,196.45 695.40,195.40 696.45,193.65 696.80,191.20"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="13.89" length="17.60" shape="691.20,196.80 708.80,196.80"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="8.67" length="5.56" shape="691.20,200.00 696.45,200.55 696.71,200.66"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="8.67" length="11.29" shape="696.71,200.66 700.20,202.20 702.45,204.95 703.20,208.80"/>
    </edge>
    <edge id=":C0B0.200.00_0" function="internal">
        <lane id=":C0B0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="504.00,203.20 496.00,203.20"/>
        <lane id=":C0B0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="504.00,203.20 501.54,202.70 500.00,201.60 498.46,200.50 496.00,200.00"/>
    </edge>
    <edge id=":C0D0.200.00_0" function="internal">
        <lane id=":C0D0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="896.00,196.80 904.00,196.80"/>
        <lane id=":C0D0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="896.00,196.80 898.46,197.30 900.00,198.40 901.54,199.50 904.00,200.00"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="946.80,208.80 946.45,206.35 945.40,204.60 943.65,203.55 941.20,203.20"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="17.60" shape="946.80,208.80 946.80,191.20"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.67" length="5.56" shape="950.00,208.80 950.55,203.55 950.66,203.29"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="8.67" length="11.29" shape="950.66,203.29 952.20,199.80 954.95,197.55 958.80,196.80"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" shape="958.80,203.20 956.35,203.55 954.60,204.60 953.55,206.35 953.20,208.80"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="17.60" shape="958.80,203.20 941.20,203.20"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.67" length="5.56" shape="958.80,200.00 953.55,199.45 953.29,199.34"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="8.67" length="11.29" shape="953.29,199.34 949.80,197.80 947.55,195.05 946.80,191.20"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="6.51" length="9.03" shape="953.20,191.20 953.55,193.65 954.60,195.40 956.35,196.45 958.80,196.80"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="13.89" length="17.60" shape="953.20,191.20 953.20,208.80"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="8.67" length="5.56" shape="950.00,191.20 949.45,196.45 949.34,196.71"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="8.67" length="11.29" shape="949.34,196.71 947.80,200.20 945.05,202.45 941.20,203.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="6.51" length="9.03" shape="941.20,196.80 943.65,196.45 945.40,195.40 946.45,193.65 946.80,191.20"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="13.89" length="17.60" shape="941.20,196.80 958.80,196.80"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="8.67" length="5.56" shape="941.20,200.00 946.45,200.55 946.71,200.66"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="8.67" length="11.29" shape="946.71,200.66 950.20,202.20 952.45,204.95 953.20,208.80"/>
    </edge>
    <edge id=":D0C0.200.00_0" function="internal">
        <lane id=":D0C0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="754.00,203.20 746.00,203.20"/>
        <lane id=":D0C0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="754.00,203.20 751.54,202.70 750.00,201.60 748.46,200.50 746.00,200.00"/>
    </edge>
    <edge id=":D0E0.200.00_0" function="internal">
        <lane id=":D0E0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="1146.00,196.80 1154.00,196.80"/>
        <lane id=":D0E0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="1146.00,196.80 1148.46,197.30 1150.00,198.40 1151.54,199.50 1154.00,200.00"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="1196.80,208.80 1196.45,206.35 1195.40,204.60 1193.65,203.55 1191.20,203.20"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="17.60" shape="1196.80,208.80 1196.80,191.20"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="8.67" length="5.56" shape="1200.00,208.80 1200.55,203.55 1200.66,203.29"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="8.67" length="11.29" shape="1200.66,203.29 1202.20,199.80 1204.95,197.55 1208.80,196.80"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="6.51" length="9.03" shape="1208.80,203.20 1206.35,203.55 1204.60,204.60 1203.55,206.35 1203.20,208.80"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="17.60" shape="1208.80,203.20 1191.20,203.20"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="8.67" length="5.56" shape="1208.80,200.00 1203.55,199.45 1203.29,199.34"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="8.67" length="11.29" shape="1203.29,199.34 1199.80,197.80 1197.55,195.05 1196.80,191.20"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="6.51" length="9.03" shape="1203.20,191.20 1203.55,193.65 1204.60,195.40 1206.35,196.45 1208.80,196.80"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="13.89" length="17.60" shape="1203.20,191.20 1203.20,208.80"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="8.67" length="5.56" shape="1200.00,191.20 1199.45,196.45 1199.34,196.71"/>
    </edge>
    <edge id=":E0_14" function="internal">
        <lane id=":E0_14_0" index="0" speed="8.67" length="11.29" shape="1199.34,196.71 1197.80,200.20 1195.05,202.45 1191.20,203.20"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="6.51" length="9.03" shape="1191.20,196.80 1193.65,196.45 1195.40,195.40 1196.45,193.65 1196.80,191.20"/>
    </edge>
    <edge id=":E0_10" function="internal">
        <lane id=":E0_10_0" index="0" speed="13.89" length="17.60" shape="1191.20,196.80 1208.80,196.80"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="8.67" length="5.56" shape="1191.20,200.00 1196.45,200.55 1196.71,200.66"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="8.67" length="11.29" shape="1196.71,200.66 1200.20,202.20 1202.45,204.95 1203.20,208.80"/>
    </edge>
    <edge id=":E0D0.200.00_0" function="internal">
        <lane id=":E0D0.200.00_0_0" index="0" speed="13.89" length="8.40" shape="1004.00,203.20 996.00,203.20"/>
        <lane id=":E0D0.200.00_0_1" index="1" speed="13.89" length="8.40" shape="1004.00,203.20 1001.54,202.70 1000.00,201.60 998.46,200.50 996.00,200.00"/>
    </edge>
    <edge id=":bottom0A0.150.00_0" function="internal">
        <lane id=":bottom0A0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="203.20,146.00 203.20,154.00"/>
        <lane id=":bottom0A0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="203.20,146.00 202.70,148.46 201.60,150.00 200.50,151.54 200.00,154.00"/>
    </edge>
    <edge id=":bottom1B0.150.00_0" function="internal">
        <lane id=":bottom1B0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="453.20,146.00 453.20,154.00"/>
        <lane id=":bottom1B0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="453.20,146.00 452.70,148.46 451.60,150.00 450.50,151.54 450.00,154.00"/>
    </edge>
    <edge id=":bottom2C0.150.00_0" function="internal">
        <lane id=":bottom2C0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="703.20,146.00 703.20,154.00"/>
        <lane id=":bottom2C0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="703.20,146.00 702.70,148.46 701.60,150.00 700.50,151.54 700.00,154.00"/>
    </edge>
    <edge id=":bottom3D0.150.00_0" function="internal">
        <lane id=":bottom3D0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="953.20,146.00 953.20,154.00"/>
        <lane id=":bottom3D0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="953.20,146.00 952.70,148.46 951.60,150.00 950.50,151.54 950.00,154.00"/>
    </edge>
    <edge id=":bottom4E0.150.00_0" function="internal">
        <lane id=":bottom4E0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="1203.20,146.00 1203.20,154.00"/>
        <lane id=":bottom4E0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="1203.20,146.00 1202.70,148.46 1201.60,150.00 1200.50,151.54 1200.00,154.00"/>
    </edge>
    <edge id=":left0A0.150.00_0" function="internal">
        <lane id=":left0A0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="146.00,196.80 154.00,196.80"/>
        <lane id=":left0A0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="146.00,196.80 148.46,197.30 150.00,198.40 151.54,199.50 154.00,200.00"/>
    </edge>
    <edge id=":right0E0.150.00_0" function="internal">
        <lane id=":right0E0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="1254.00,203.20 1246.00,203.20"/>
        <lane id=":right0E0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="1254.00,203.20 1251.54,202.70 1250.00,201.60 1248.46,200.50 1246.00,200.00"/>
    </edge>
    <edge id=":top0A0.150.00_0" function="internal">
        <lane id=":top0A0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="196.80,254.00 196.80,246.00"/>
        <lane id=":top0A0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="196.80,254.00 197.30,251.54 198.40,250.00 199.50,248.46 200.00,246.00"/>
    </edge>
    <edge id=":top1B0.150.00_0" function="internal">
        <lane id=":top1B0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="446.80,254.00 446.80,246.00"/>
        <lane id=":top1B0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="446.80,254.00 447.30,251.54 448.40,250.00 449.50,248.46 450.00,246.00"/>
    </edge>
    <edge id=":top2C0.150.00_0" function="internal">
        <lane id=":top2C0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="696.80,254.00 696.80,246.00"/>
        <lane id=":top2C0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="696.80,254.00 697.30,251.54 698.40,250.00 699.50,248.46 700.00,246.00"/>
    </edge>
    <edge id=":top3D0.150.00_0" function="internal">
        <lane id=":top3D0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="946.80,254.00 946.80,246.00"/>
        <lane id=":top3D0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="946.80,254.00 947.30,251.54 948.40,250.00 949.50,248.46 950.00,246.00"/>
    </edge>
    <edge id=":top4E0.150.00_0" function="internal">
        <lane id=":top4E0.150.00_0_0" index="0" speed="13.89" length="8.40" shape="1196.80,254.00 1196.80,246.00"/>
        <lane id=":top4E0.150.00_0_1" index="1" speed="13.89" length="8.40" shape="1196.80,254.00 1197.30,251.54 1198.40,250.00 1199.50,248.46 1200.00,246.00"/>
    </edge>

    <edge id="A0B0" from="A0" to="A0B0.200.00" priority="-1" shape="200.00,198.40 400.00,198.40">
        <lane id="A0B0_0" index="0" speed="13.89" length="187.20" shape="208.80,196.80 396.00,196.80"/>
    </edge>
    <edge id="A0B0.200.00" from="A0B0.200.00" to="B0" priority="-1" shape="400.00,201.60 450.00,201.60">
        <lane id="A0B0.200.00_0" index="0" speed="13.89" length="37.20" shape="404.00,196.80 441.20,196.80"/>
        <lane id="A0B0.200.00_1" index="1" speed="13.89" length="37.20" shape="404.00,200.00 441.20,200.00"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1" shape="198.40,200.00 198.40,0.00">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="191.20" shape="196.80,191.20 196.80,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1" shape="200.00,201.60 0.00,201.60">
        <lane id="A0left0_0" index="0" speed="13.89" length="191.20" shape="191.20,203.20 0.00,203.20"/>
    </edge>
    <edge id="A0top0" from="A0" to="top0" priority="-1" shape="201.60,200.00 201.60,400.00">
        <lane id="A0top0_0" index="0" speed="13.89" length="191.20" shape="203.20,208.80 203.20,400.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="B0A0.200.00" priority="-1" shape="450.00,201.60 250.00,201.60">
        <lane id="B0A0_0" index="0" speed="13.89" length="187.20" shape="441.20,203.20 254.00,203.20"/>
    </edge>
    <edge id="B0A0.200.00" from="B0A0.200.00" to="A0" priority="-1" shape="250.00,198.40 200.00,198.40">
        <lane id="B0A0.200.00_0" index="0" speed="13.89" length="37.20" shape="246.00,203.20 208.80,203.20"/>
        <lane id="B0A0.200.00_1" index="1" speed="13.89" length="37.20" shape="246.00,200.00 208.80,200.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="B0C0.200.00" priority="-1" shape="450.00,198.40 650.00,198.40">
        <lane id="B0C0_0" index="0" speed="13.89" length="187.20" shape="458.80,196.80 646.00,196.80"/>
    </edge>
    <edge id="B0C0.200.00" from="B0C0.200.00" to="C0" priority="-1" shape="650.00,201.60 700.00,201.60">
        <lane id="B0C0.200.00_0" index="0" speed="13.89" length="37.20" shape="654.00,196.80 691.20,196.80"/>
        <lane id="B0C0.200.00_1" index="1" speed="13.89" length="37.20" shape="654.00,200.00 691.20,200.00"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1" shape="448.40,200.00 448.40,0.00">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="191.20" shape="446.80,191.20 446.80,0.00"/>
    </edge>
    <edge id="B0top1" from="B0" to="top1" priority="-1" shape="451.60,200.00 451.60,400.00">
        <lane id="B0top1_0" index="0" speed="13.89" length="191.20" shape="453.20,208.80 453.20,400.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.200.00" priority="-1" shape="700.00,201.60 500.00,201.60">
        <lane id="C0B0_0" index="0" speed="13.89" length="187.20" shape="691.20,203.20 504.00,203.20"/>
    </edge>
    <edge id="C0B0.200.00" from="C0B0.200.00" to="B0" priority="-1" shape="500.00,198.40 450.00,198.40">
        <lane id="C0B0.200.00_0" index="0" speed="13.89" length="37.20" shape="496.00,203.20 458.80,203.20"/>
        <lane id="C0B0.200.00_1" index="1" speed="13.89" length="37.20" shape="496.00,200.00 458.80,200.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="C0D0.200.00" priority="-1" shape="700.00,198.40 900.00,198.40">
        <lane id="C0D0_0" index="0" speed="13.89" length="187.20" shape="708.80,196.80 896.00,196.80"/>
    </edge>
    <edge id="C0D0.200.00" from="C0D0.200.00" to="D0" priority="-1" shape="900.00,201.60 950.00,201.60">
        <lane id="C0D0.200.00_0" index="0" speed="13.89" length="37.20" shape="904.00,196.80 941.20,196.80"/>
        <lane id="C0D0.200.00_1" index="1" speed="13.89" length="37.20" shape="904.00,200.00 941.20,200.00"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1" shape="698.40,200.00 698.40,0.00">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="191.20" shape="696.80,191.20 696.80,0.00"/>
    </edge>
    <edge id="C0top2" from="C0" to="top2" priority="-1" shape="701.60,200.00 701.60,400.00">
        <lane id="C0top2_0" index="0" speed="13.89" length="191.20" shape="703.20,208.80 703.20,400.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="D0C0.200.00" priority="-1" shape="950.00,201.60 750.00,201.60">
        <lane id="D0C0_0" index="0" speed="13.89" length="187.20" shape="941.20,203.20 754.00,203.20"/>
    </edge>
    <edge id="D0C0.200.00" from="D0C0.200.00" to="C0" priority="-1" shape="750.00,198.40 700.00,198.40">
        <lane id="D0C0.200.00_0" index="0" speed="13.89" length="37.20" shape="746.00,203.20 708.80,203.20"/>
        <lane id="D0C0.200.00_1" index="1" speed="13.89" length="37.20" shape="746.00,200.00 708.80,200.00"/>
    </edge>
    <edge id="D0E0" from="D0" to="D0E0.200.00" priority="-1" shape="950.00,198.40 1150.00,198.40">
        <lane id="D0E0_0" index="0" speed="13.89" length="187.20" shape="958.80,196.80 1146.00,196.80"/>
    </edge>
    <edge id="D0E0.200.00" from="D0E0.200.00" to="E0" priority="-1" shape="1150.00,201.60 1200.00,201.60">
        <lane id="D0E0.200.00_0" index="0" speed="13.89" length="37.20" shape="1154.00,196.80 1191.20,196.80"/>
        <lane id="D0E0.200.00_1" index="1" speed="13.89" length="37.20" shape="1154.00,200.00 1191.20,200.00"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1" shape="948.40,200.00 948.40,0.00">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="191.20" shape="946.80,191.20 946.80,0.00"/>
    </edge>
    <edge id="D0top3" from="D0" to="top3" priority="-1" shape="951.60,200.00 951.60,400.00">
        <lane id="D0top3_0" index="0" speed="13.89" length="191.20" shape="953.20,208.80 953.20,400.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="E0D0.200.00" priority="-1" shape="1200.00,201.60 1000.00,201.60">
        <lane id="E0D0_0" index="0" speed="13.89" length="187.20" shape="1191.20,203.20 1004.00,203.20"/>
    </edge>
    <edge id="E0D0.200.00" from="E0D0.200.00" to="D0" priority="-1" shape="1000.00,198.40 950.00,198.40">
        <lane id="E0D0.200.00_0" index="0" speed="13.89" length="37.20" shape="996.00,203.20 958.80,203.20"/>
        <lane id="E0D0.200.00_1" index="1" speed="13.89" length="37.20" shape="996.00,200.00 958.80,200.00"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1" shape="1198.40,200.00 1198.40,0.00">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="191.20" shape="1196.80,191.20 1196.80,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1" shape="1200.00,198.40 1400.00,198.40">
        <lane id="E0right0_0" index="0" speed="13.89" length="191.20" shape="1208.80,196.80 1400.00,196.80"/>
    </edge>
    <edge id="E0top4" from="E0" to="top4" priority="-1" shape="1201.60,200.00 1201.60,400.00">
        <lane id="E0top4_0" index="0" speed="13.89" length="191.20" shape="1203.20,208.80 1203.20,400.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="bottom0A0.150.00" priority="-1" shape="201.60,0.00 201.60,150.00">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="146.00" shape="203.20,0.00 203.20,146.00"/>
    </edge>
    <edge id="bottom0A0.150.00" from="bottom0A0.150.00" to="A0" priority="-1" shape="198.40,150.00 198.40,200.00">
        <lane id="bottom0A0.150.00_0" index="0" speed="13.89" length="37.20" shape="203.20,154.00 203.20,191.20"/>
        <lane id="bottom0A0.150.00_1" index="1" speed="13.89" length="37.20" shape="200.00,154.00 200.00,191.20"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="bottom1B0.150.00" priority="-1" shape="451.60,0.00 451.60,150.00">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="146.00" shape="453.20,0.00 453.20,146.00"/>
    </edge>
    <edge id="bottom1B0.150.00" from="bottom1B0.150.00" to="B0" priority="-1" shape="448.40,150.00 448.40,200.00">
        <lane id="bottom1B0.150.00_0" index="0" speed="13.89" length="37.20" shape="453.20,154.00 453.20,191.20"/>
        <lane id="bottom1B0.150.00_1" index="1" speed="13.89" length="37.20" shape="450.00,154.00 450.00,191.20"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="bottom2C0.150.00" priority="-1" shape="701.60,0.00 701.60,150.00">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="146.00" shape="703.20,0.00 703.20,146.00"/>
    </edge>
    <edge id="bottom2C0.150.00" from="bottom2C0.150.00" to="C0" priority="-1" shape="698.40,150.00 698.40,200.00">
        <lane id="bottom2C0.150.00_0" index="0" speed="13.89" length="37.20" shape="703.20,154.00 703.20,191.20"/>
        <lane id="bottom2C0.150.00_1" index="1" speed="13.89" length="37.20" shape="700.00,154.00 700.00,191.20"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="bottom3D0.150.00" priority="-1" shape="951.60,0.00 951.60,150.00">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="146.00" shape="953.20,0.00 953.20,146.00"/>
    </edge>
    <edge id="bottom3D0.150.00" from="bottom3D0.150.00" to="D0" priority="-1" shape="948.40,150.00 948.40,200.00">
        <lane id="bottom3D0.150.00_0" index="0" speed="13.89" length="37.20" shape="953.20,154.00 953.20,191.20"/>
        <lane id="bottom3D0.150.00_1" index="1" speed="13.89" length="37.20" shape="950.00,154.00 950.00,191.20"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="bottom4E0.150.00" priority="-1" shape="1201.60,0.00 1201.60,150.00">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="146.00" shape="1203.20,0.00 1203.20,146.00"/>
    </edge>
    <edge id="bottom4E0.150.00" from="bottom4E0.150.00" to="E0" priority="-1" shape="1198.40,150.00 1198.40,200.00">
        <lane id="bottom4E0.150.00_0" index="0" speed="13.89" length="37.20" shape="1203.20,154.00 1203.20,191.20"/>
        <lane id="bottom4E0.150.00_1" index="1" speed="13.89" length="37.20" shape="1200.00,154.00 1200.00,191.20"/>
    </edge>
    <edge id="left0A0" from="left0" to="left0A0.150.00" priority="-1" shape="0.00,198.40 150.00,198.40">
        <lane id="left0A0_0" index="0" speed="13.89" length="146.00" shape="0.00,196.80 146.00,196.80"/>
    </edge>
    <edge id="left0A0.150.00" from="left0A0.150.00" to="A0" priority="-1" shape="150.00,201.60 200.00,201.60">
        <lane id="left0A0.150.00_0" index="0" speed="13.89" length="37.20" shape="154.00,196.80 191.20,196.80"/>
        <lane id="left0A0.150.00_1" index="1" speed="13.89" length="37.20" shape="154.00,200.00 191.20,200.00"/>
    </edge>
    <edge id="right0E0" from="right0" to="right0E0.150.00" priority="-1" shape="1400.00,201.60 1250.00,201.60">
        <lane id="right0E0_0" index="0" speed="13.89" length="146.00" shape="1400.00,203.20 1254.00,203.20"/>
    </edge>
    <edge id="right0E0.150.00" from="right0E0.150.00" to="E0" priority="-1" shape="1250.00,198.40 1200.00,198.40">
        <lane id="right0E0.150.00_0" index="0" speed="13.89" length="37.20" shape="1246.00,203.20 1208.80,203.20"/>
        <lane id="right0E0.150.00_1" index="1" speed="13.89" length="37.20" shape="1246.00,200.00 1208.80,200.00"/>
    </edge>
    <edge id="top0A0" from="top0" to="top0A0.150.00" priority="-1" shape="198.40,400.00 198.40,250.00">
        <lane id="top0A0_0" index="0" speed="13.89" length="146.00" shape="196.80,400.00 196.80,254.00"/>
    </edge>
    <edge id="top0A0.150.00" from="top0A0.150.00" to="A0" priority="-1" shape="201.60,250.00 201.60,200.00">
        <lane id="top0A0.150.00_0" index="0" speed="13.89" length="37.20" shape="196.80,246.00 196.80,208.80"/>
        <lane id="top0A0.150.00_1" index="1" speed="13.89" length="37.20" shape="200.00,246.00 200.00,208.80"/>
    </edge>
    <edge id="top1B0" from="top1" to="top1B0.150.00" priority="-1" shape="448.40,400.00 448.40,250.00">
        <lane id="top1B0_0" index="0" speed="13.89" length="146.00" shape="446.80,400.00 446.80,254.00"/>
    </edge>
    <edge id="top1B0.150.00" from="top1B0.150.00" to="B0" priority="-1" shape="451.60,250.00 451.60,200.00">
        <lane id="top1B0.150.00_0" index="0" speed="13.89" length="37.20" shape="446.80,246.00 446.80,208.80"/>
        <lane id="top1B0.150.00_1" index="1" speed="13.89" length="37.20" shape="450.00,246.00 450.00,208.80"/>
    </edge>
    <edge id="top2C0" from="top2" to="top2C0.150.00" priority="-1" shape="698.40,400.00 698.40,250.00">
        <lane id="top2C0_0" index="0" speed="13.89" length="146.00" shape="696.80,400.00 696.80,254.00"/>
    </edge>
    <edge id="top2C0.150.00" from="top2C0.150.00" to="C0" priority="-1" shape="701.60,250.00 701.60,200.00">
        <lane id="top2C0.150.00_0" index="0" speed="13.89" length="37.20" shape="696.80,246.00 696.80,208.80"/>
        <lane id="top2C0.150.00_1" index="1" speed="13.89" length="37.20" shape="700.00,246.00 700.00,208.80"/>
    </edge>
    <edge id="top3D0" from="top3" to="top3D0.150.00" priority="-1" shape="948.40,400.00 948.40,250.00">
        <lane id="top3D0_0" index="0" speed="13.89" length="146.00" shape="946.80,400.00 946.80,254.00"/>
    </edge>
    <edge id="top3D0.150.00" from="top3D0.150.00" to="D0" priority="-1" shape="951.60,250.00 951.60,200.00">
        <lane id="top3D0.150.00_0" index="0" speed="13.89" length="37.20" shape="946.80,246.00 946.80,208.80"/>
        <lane id="top3D0.150.00_1" index="1" speed="13.89" length="37.20" shape="950.00,246.00 950.00,208.80"/>
    </edge>
    <edge id="top4E0" from="top4" to="top4E0.150.00" priority="-1" shape="1198.40,400.00 1198.40,250.00">
        <lane id="top4E0_0" index="0" speed="13.89" length="146.00" shape="1196.80,400.00 1196.80,254.00"/>
    </edge>
    <edge id="top4E0.150.00" from="top4E0.150.00" to="E0" priority="-1" shape="1201.60,250.00 1201.60,200.00">
        <lane id="top4E0.150.00_0" index="0" speed="13.89" length="37.20" shape="1196.80,246.00 1196.80,208.80"/>
        <lane id="top4E0.150.00_1" index="1" speed="13.89" length="37.20" shape="1200.00,246.00 1200.00,208.80"/>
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
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="33" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryygrrryyg"/>
        <phase duration="6"  state="rrrrrGrrrrrG"/>
        <phase duration="3"  state="rrrrryrrrrry"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="200.00" y="200.00" incLanes="top0A0.150.00_0 top0A0.150.00_1 B0A0.200.00_0 B0A0.200.00_1 bottom0A0.150.00_0 bottom0A0.150.00_1 left0A0.150.00_0 left0A0.150.00_1" intLanes=":A0_0_0 :A0_1_0 :A0_12_0 :A0_3_0 :A0_4_0 :A0_13_0 :A0_6_0 :A0_7_0 :A0_14_0 :A0_9_0 :A0_10_0 :A0_15_0" shape="195.20,208.80 204.80,208.80 205.24,206.58 205.80,205.80 206.58,205.24 207.58,204.91 208.80,204.80 208.80,195.20 206.58,194.76 205.80,194.20 205.24,193.42 204.91,192.42 204.80,191.20 195.20,191.20 194.76,193.42 194.20,194.20 193.42,194.76 192.42,195.09 191.20,195.20 191.20,204.80 193.42,205.24 194.20,205.80 194.76,206.58 195.09,207.58">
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
    <junction id="A0B0.200.00" type="priority" x="400.00" y="200.00" incLanes="A0B0_0" intLanes=":A0B0.200.00_0_0 :A0B0.200.00_0_1" shape="404.00,201.60 404.00,195.20 396.00,195.20 396.00,198.40 399.03,199.23 400.97,200.77 402.21,201.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="450.00" y="200.00" incLanes="top1B0.150.00_0 top1B0.150.00_1 C0B0.200.00_0 C0B0.200.00_1 bottom1B0.150.00_0 bottom1B0.150.00_1 A0B0.200.00_0 A0B0.200.00_1" intLanes=":B0_0_0 :B0_1_0 :B0_12_0 :B0_3_0 :B0_4_0 :B0_13_0 :B0_6_0 :B0_7_0 :B0_14_0 :B0_9_0 :B0_10_0 :B0_15_0" shape="445.20,208.80 454.80,208.80 455.24,206.58 455.80,205.80 456.58,205.24 457.58,204.91 458.80,204.80 458.80,195.20 456.58,194.76 455.80,194.20 455.24,193.42 454.91,192.42 454.80,191.20 445.20,191.20 444.76,193.42 444.20,194.20 443.42,194.76 442.42,195.09 441.20,195.20 441.20,204.80 443.42,205.24 444.20,205.80 444.76,206.58 445.09,207.58">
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
    <junction id="B0A0.200.00" type="priority" x="250.00" y="200.00" incLanes="B0A0_0" intLanes=":B0A0.200.00_0_0 :B0A0.200.00_0_1" shape="254.00,204.80 254.00,201.60 250.97,200.77 249.03,199.23 247.79,198.64 246.00,198.40 246.00,204.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0C0.200.00" type="priority" x="650.00" y="200.00" incLanes="B0C0_0" intLanes=":B0C0.200.00_0_0 :B0C0.200.00_0_1" shape="654.00,201.60 654.00,195.20 646.00,195.20 646.00,198.40 649.03,199.23 650.97,200.77 652.21,201.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="700.00" y="200.00" incLanes="top2C0.150.00_0 top2C0.150.00_1 D0C0.200.00_0 D0C0.200.00_1 bottom2C0.150.00_0 bottom2C0.150.00_1 B0C0.200.00_0 B0C0.200.00_1" intLanes=":C0_0_0 :C0_1_0 :C0_12_0 :C0_3_0 :C0_4_0 :C0_13_0 :C0_6_0 :C0_7_0 :C0_14_0 :C0_9_0 :C0_10_0 :C0_15_0" shape="695.20,208.80 704.80,208.80 705.24,206.58 705.80,205.80 706.58,205.24 707.58,204.91 708.80,204.80 708.80,195.20 706.58,194.76 705.80,194.20 705.24,193.42 704.91,192.42 704.80,191.20 695.20,191.20 694.76,193.42 694.20,194.20 693.42,194.76 692.42,195.09 691.20,195.20 691.20,204.80 693.42,205.24 694.20,205.80 694.76,206.58 695.09,207.58">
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
    <junction id="C0B0.200.00" type="priority" x="500.00" y="200.00" incLanes="C0B0_0" intLanes=":C0B0.200.00_0_0 :C0B0.200.00_0_1" shape="504.00,204.80 504.00,201.60 500.97,200.77 499.03,199.23 497.79,198.64 496.00,198.40 496.00,204.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C0D0.200.00" type="priority" x="900.00" y="200.00" incLanes="C0D0_0" intLanes=":C0D0.200.00_0_0 :C0D0.200.00_0_1" shape="904.00,201.60 904.00,195.20 896.00,195.20 896.00,198.40 899.03,199.23 900.97,200.77 902.21,201.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="950.00" y="200.00" incLanes="top3D0.150.00_0 top3D0.150.00_1 E0D0.200.00_0 E0D0.200.00_1 bottom3D0.150.00_0 bottom3D0.150.00_1 C0D0.200.00_0 C0D0.200.00_1" intLanes=":D0_0_0 :D0_1_0 :D0_12_0 :D0_3_0 :D0_4_0 :D0_13_0 :D0_6_0 :D0_7_0 :D0_14_0 :D0_9_0 :D0_10_0 :D0_15_0" shape="945.20,208.80 954.80,208.80 955.24,206.58 955.80,205.80 956.58,205.24 957.58,204.91 958.80,204.80 958.80,195.20 956.58,194.76 955.80,194.20 955.24,193.42 954.91,192.42 954.80,191.20 945.20,191.20 944.76,193.42 944.20,194.20 943.42,194.76 942.42,195.09 941.20,195.20 941.20,204.80 943.42,205.24 944.20,205.80 944.76,206.58 945.09,207.58">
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
    <junction id="D0C0.200.00" type="priority" x="750.00" y="200.00" incLanes="D0C0_0" intLanes=":D0C0.200.00_0_0 :D0C0.200.00_0_1" shape="754.00,204.80 754.00,201.60 750.97,200.77 749.03,199.23 747.79,198.64 746.00,198.40 746.00,204.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D0E0.200.00" type="priority" x="1150.00" y="200.00" incLanes="D0E0_0" intLanes=":D0E0.200.00_0_0 :D0E0.200.00_0_1" shape="1154.00,201.60 1154.00,195.20 1146.00,195.20 1146.00,198.40 1149.03,199.23 1150.97,200.77 1152.21,201.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1200.00" y="200.00" incLanes="top4E0.150.00_0 top4E0.150.00_1 right0E0.150.00_0 right0E0.150.00_1 bottom4E0.150.00_0 bottom4E0.150.00_1 D0E0.200.00_0 D0E0.200.00_1" intLanes=":E0_0_0 :E0_1_0 :E0_12_0 :E0_3_0 :E0_4_0 :E0_13_0 :E0_6_0 :E0_7_0 :E0_14_0 :E0_9_0 :E0_10_0 :E0_15_0" shape="1195.20,208.80 1204.80,208.80 1205.24,206.58 1205.80,205.80 1206.58,205.24 1207.58,204.91 1208.80,204.80 1208.80,195.20 1206.58,194.76 1205.80,194.20 1205.24,193.42 1204.91,192.42 1204.80,191.20 1195.20,191.20 1194.76,193.42 1194.20,194.20 1193.42,194.76 1192.42,195.09 1191.20,195.20 1191.20,204.80 1193.42,205.24 1194.20,205.80 1194.76,206.58 1195.09,207.58">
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
    <junction id="E0D0.200.00" type="priority" x="1000.00" y="200.00" incLanes="E0D0_0" intLanes=":E0D0.200.00_0_0 :E0D0.200.00_0_1" shape="1004.00,204.80 1004.00,201.60 1000.97,200.77 999.03,199.23 997.79,198.64 996.00,198.40 996.00,204.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="200.00" y="0.00" incLanes="A0bottom0_0" intLanes="" shape="201.60,0.00 195.20,0.00 198.40,0.00" fringe="outer"/>
    <junction id="bottom0A0.150.00" type="priority" x="200.00" y="150.00" incLanes="bottom0A0_0" intLanes=":bottom0A0.150.00_0_0 :bottom0A0.150.00_0_1" shape="198.40,154.00 204.80,154.00 204.80,146.00 201.60,146.00 200.77,149.03 199.23,150.97 198.64,152.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom1" type="dead_end" x="450.00" y="0.00" incLanes="B0bottom1_0" intLanes="" shape="451.60,0.00 445.20,0.00 448.40,0.00" fringe="outer"/>
    <junction id="bottom1B0.150.00" type="priority" x="450.00" y="150.00" incLanes="bottom1B0_0" intLanes=":bottom1B0.150.00_0_0 :bottom1B0.150.00_0_1" shape="448.40,154.00 454.80,154.00 454.80,146.00 451.60,146.00 450.77,149.03 449.23,150.97 448.64,152.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom2" type="dead_end" x="700.00" y="0.00" incLanes="C0bottom2_0" intLanes="" shape="701.60,0.00 695.20,0.00 698.40,0.00" fringe="outer"/>
    <junction id="bottom2C0.150.00" type="priority" x="700.00" y="150.00" incLanes="bottom2C0_0" intLanes=":bottom2C0.150.00_0_0 :bottom2C0.150.00_0_1" shape="698.40,154.00 704.80,154.00 704.80,146.00 701.60,146.00 700.77,149.03 699.23,150.97 698.64,152.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom3" type="dead_end" x="950.00" y="0.00" incLanes="D0bottom3_0" intLanes="" shape="951.60,0.00 945.20,0.00 948.40,0.00" fringe="outer"/>
    <junction id="bottom3D0.150.00" type="priority" x="950.00" y="150.00" incLanes="bottom3D0_0" intLanes=":bottom3D0.150.00_0_0 :bottom3D0.150.00_0_1" shape="948.40,154.00 954.80,154.00 954.80,146.00 951.60,146.00 950.77,149.03 949.23,150.97 948.64,152.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="bottom4" type="dead_end" x="1200.00" y="0.00" incLanes="E0bottom4_0" intLanes="" shape="1201.60,0.00 1195.20,0.00 1198.40,0.00" fringe="outer"/>
    <junction id="bottom4E0.150.00" type="priority" x="1200.00" y="150.00" incLanes="bottom4E0_0" intLanes=":bottom4E0.150.00_0_0 :bottom4E0.150.00_0_1" shape="1198.40,154.00 1204.80,154.00 1204.80,146.00 1201.60,146.00 1200.77,149.03 1199.23,150.97 1198.64,152.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="left0" type="dead_end" x="0.00" y="200.00" incLanes="A0left0_0" intLanes="" shape="0.00,198.40 0.00,204.80 0.00,201.60" fringe="outer"/>
    <junction id="left0A0.150.00" type="priority" x="150.00" y="200.00" incLanes="left0A0_0" intLanes=":left0A0.150.00_0_0 :left0A0.150.00_0_1" shape="154.00,201.60 154.00,195.20 146.00,195.20 146.00,198.40 149.03,199.23 150.97,200.77 152.21,201.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="right0" type="dead_end" x="1400.00" y="200.00" incLanes="E0right0_0" intLanes="" shape="1400.00,201.60 1400.00,195.20 1400.00,198.40" fringe="outer"/>
    <junction id="right0E0.150.00" type="priority" x="1250.00" y="200.00" incLanes="right0E0_0" intLanes=":right0E0.150.00_0_0 :right0E0.150.00_0_1" shape="1254.00,204.80 1254.00,201.60 1250.97,200.77 1249.03,199.23 1247.79,198.64 1246.00,198.40 1246.00,204.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top0" type="dead_end" x="200.00" y="400.00" incLanes="A0top0_0" intLanes="" shape="198.40,400.00 204.80,400.00 201.60,400.00" fringe="outer"/>
    <junction id="top0A0.150.00" type="priority" x="200.00" y="250.00" incLanes="top0A0_0" intLanes=":top0A0.150.00_0_0 :top0A0.150.00_0_1" shape="195.20,254.00 198.40,254.00 199.23,250.97 200.77,249.03 201.36,247.79 201.60,246.00 195.20,246.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top1" type="dead_end" x="450.00" y="400.00" incLanes="B0top1_0" intLanes="" shape="448.40,400.00 454.80,400.00 451.60,400.00" fringe="outer"/>
    <junction id="top1B0.150.00" type="priority" x="450.00" y="250.00" incLanes="top1B0_0" intLanes=":top1B0.150.00_0_0 :top1B0.150.00_0_1" shape="445.20,254.00 448.40,254.00 449.23,250.97 450.77,249.03 451.36,247.79 451.60,246.00 445.20,246.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top2" type="dead_end" x="700.00" y="400.00" incLanes="C0top2_0" intLanes="" shape="698.40,400.00 704.80,400.00 701.60,400.00" fringe="outer"/>
    <junction id="top2C0.150.00" type="priority" x="700.00" y="250.00" incLanes="top2C0_0" intLanes=":top2C0.150.00_0_0 :top2C0.150.00_0_1" shape="695.20,254.00 698.40,254.00 699.23,250.97 700.77,249.03 701.36,247.79 701.60,246.00 695.20,246.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top3" type="dead_end" x="950.00" y="400.00" incLanes="D0top3_0" intLanes="" shape="948.40,400.00 954.80,400.00 951.60,400.00" fringe="outer"/>
    <junction id="top3D0.150.00" type="priority" x="950.00" y="250.00" incLanes="top3D0_0" intLanes=":top3D0.150.00_0_0 :top3D0.150.00_0_1" shape="945.20,254.00 948.40,254.00 949.23,250.97 950.77,249.03 951.36,247.79 951.60,246.00 945.20,246.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="top4" type="dead_end" x="1200.00" y="400.00" incLanes="E0top4_0" intLanes="" shape="1198.40,400.00 1204.80,400.00 1201.60,400.00" fringe="outer"/>
    <junction id="top4E0.150.00" type="priority" x="1200.00" y="250.00" incLanes="top4E0_0" intLanes=":top4E0.150.00_0_0 :top4E0.150.00_0_1" shape="1195.20,254.00 1198.40,254.00 1199.23,250.97 1200.77,249.03 1201.36,247.79 1201.60,246.00 1195.20,246.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A0_12_0" type="internal" x="200.66" y="203.29" incLanes=":A0_2_0 bottom0A0.150.00_0" intLanes=":A0_4_0 :A0_5_0 :A0_6_0 :A0_7_0 :A0_10_0 :A0_11_0"/>
    <junction id=":A0_13_0" type="internal" x="203.29" y="199.34" incLanes=":A0_5_0 left0A0.150.00_0" intLanes=":A0_1_0 :A0_2_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0"/>
    <junction id=":A0_14_0" type="internal" x="199.34" y="196.71" incLanes=":A0_8_0 top0A0.150.00_0" intLanes=":A0_0_0 :A0_1_0 :A0_4_0 :A0_5_0 :A0_10_0 :A0_11_0"/>
    <junction id=":A0_15_0" type="internal" x="196.71" y="200.66" incLanes=":A0_11_0 B0A0.200.00_0" intLanes=":A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0"/>
    <junction id=":B0_12_0" type="internal" x="450.66" y="203.29" incLanes=":B0_2_0 bottom1B0.150.00_0" intLanes=":B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_10_0 :B0_11_0"/>
    <junction id=":B0_13_0" type="internal" x="453.29" y="199.34" incLanes=":B0_5_0 A0B0.200.00_0" intLanes=":B0_1_0 :B0_2_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0"/>
    <junction id=":B0_14_0" type="internal" x="449.34" y="196.71" incLanes=":B0_8_0 top1B0.150.00_0" intLanes=":B0_0_0 :B0_1_0 :B0_4_0 :B0_5_0 :B0_10_0 :B0_11_0"/>
    <junction id=":B0_15_0" type="internal" x="446.71" y="200.66" incLanes=":B0_11_0 C0B0.200.00_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_8_0"/>
    <junction id=":C0_12_0" type="internal" x="700.66" y="203.29" incLanes=":C0_2_0 bottom2C0.150.00_0" intLanes=":C0_4_0 :C0_5_0 :C0_6_0 :C0_7_0 :C0_10_0 :C0_11_0"/>
    <junction id=":C0_13_0" type="internal" x="703.29" y="199.34" incLanes=":C0_5_0 B0C0.200.00_0" intLanes=":C0_1_0 :C0_2_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0"/>
    <junction id=":C0_14_0" type="internal" x="699.34" y="196.71" incLanes=":C0_8_0 top2C0.150.00_0" intLanes=":C0_0_0 :C0_1_0 :C0_4_0 :C0_5_0 :C0_10_0 :C0_11_0"/>
    <junction id=":C0_15_0" type="internal" x="696.71" y="200.66" incLanes=":C0_11_0 D0C0.200.00_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_8_0"/>
    <junction id=":D0_12_0" type="internal" x="950.66" y="203.29" incLanes=":D0_2_0 bottom3D0.150.00_0" intLanes=":D0_4_0 :D0_5_0 :D0_6_0 :D0_7_0 :D0_10_0 :D0_11_0"/>
    <junction id=":D0_13_0" type="internal" x="953.29" y="199.34" incLanes=":D0_5_0 C0D0.200.00_0" intLanes=":D0_1_0 :D0_2_0 :D0_7_0 :D0_8_0 :D0_9_0 :D0_10_0"/>
    <junction id=":D0_14_0" type="internal" x="949.34" y="196.71" incLanes=":D0_8_0 top3D0.150.00_0" intLanes=":D0_0_0 :D0_1_0 :D0_4_0 :D0_5_0 :D0_10_0 :D0_11_0"/>
    <junction id=":D0_15_0" type="internal" x="946.71" y="200.66" incLanes=":D0_11_0 E0D0.200.00_0" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_8_0"/>
    <junction id=":E0_12_0" type="internal" x="1200.66" y="203.29" incLanes=":E0_2_0 bottom4E0.150.00_0" intLanes=":E0_4_0 :E0_5_0 :E0_6_0 :E0_7_0 :E0_10_0 :E0_11_0"/>
    <junction id=":E0_13_0" type="internal" x="1203.29" y="199.34" incLanes=":E0_5_0 D0E0.200.00_0" intLanes=":E0_1_0 :E0_2_0 :E0_7_0 :E0_8_0 :E0_9_0 :E0_10_0"/>
    <junction id=":E0_14_0" type="internal" x="1199.34" y="196.71" incLanes=":E0_8_0 top4E0.150.00_0" intLanes=":E0_0_0 :E0_1_0 :E0_4_0 :E0_5_0 :E0_10_0 :E0_11_0"/>
    <junction id=":E0_15_0" type="internal" x="1196.71" y="200.66" incLanes=":E0_11_0 right0E0.150.00_0" intLanes=":E0_1_0 :E0_2_0 :E0_3_0 :E0_4_0 :E0_7_0 :E0_8_0"/>

    <connection from="A0B0" to="A0B0.200.00" fromLane="0" toLane="0" via=":A0B0.200.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.200.00" fromLane="0" toLane="1" via=":A0B0.200.00_0_1" dir="s" state="M"/>
    <connection from="A0B0.200.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="r" state="o"/>
    <connection from="A0B0.200.00" to="B0C0" fromLane="0" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="A0B0.200.00" to="B0top1" fromLane="1" toLane="0" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="B0A0" to="B0A0.200.00" fromLane="0" toLane="0" via=":B0A0.200.00_0_0" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.200.00" fromLane="0" toLane="1" via=":B0A0.200.00_0_1" dir="s" state="M"/>
    <connection from="B0A0.200.00" to="A0top0" fromLane="0" toLane="0" via=":A0_3_0" tl="A0" linkIndex="3" dir="r" state="o"/>
    <connection from="B0A0.200.00" to="A0left0" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0A0.200.00" to="A0bottom0" fromLane="1" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="l" state="o"/>
    <connection from="B0C0" to="B0C0.200.00" fromLane="0" toLane="0" via=":B0C0.200.00_0_0" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.200.00" fromLane="0" toLane="1" via=":B0C0.200.00_0_1" dir="s" state="M"/>
    <connection from="B0C0.200.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="r" state="o"/>
    <connection from="B0C0.200.00" to="C0D0" fromLane="0" toLane="0" via=":C0_10_0" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="B0C0.200.00" to="C0top2" fromLane="1" toLane="0" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="C0B0" to="C0B0.200.00" fromLane="0" toLane="0" via=":C0B0.200.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.200.00" fromLane="0" toLane="1" via=":C0B0.200.00_0_1" dir="s" state="M"/>
    <connection from="C0B0.200.00" to="B0top1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="o"/>
    <connection from="C0B0.200.00" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0B0.200.00" to="B0bottom1" fromLane="1" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="C0D0" to="C0D0.200.00" fromLane="0" toLane="0" via=":C0D0.200.00_0_0" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.200.00" fromLane="0" toLane="1" via=":C0D0.200.00_0_1" dir="s" state="M"/>
    <connection from="C0D0.200.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="r" state="o"/>
    <connection from="C0D0.200.00" to="D0E0" fromLane="0" toLane="0" via=":D0_10_0" tl="D0" linkIndex="10" dir="s" state="o"/>
    <connection from="C0D0.200.00" to="D0top3" fromLane="1" toLane="0" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="D0C0" to="D0C0.200.00" fromLane="0" toLane="0" via=":D0C0.200.00_0_0" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.200.00" fromLane="0" toLane="1" via=":D0C0.200.00_0_1" dir="s" state="M"/>
    <connection from="D0C0.200.00" to="C0top2" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="o"/>
    <connection from="D0C0.200.00" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="D0C0.200.00" to="C0bottom2" fromLane="1" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="D0E0" to="D0E0.200.00" fromLane="0" toLane="0" via=":D0E0.200.00_0_0" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.200.00" fromLane="0" toLane="1" via=":D0E0.200.00_0_1" dir="s" state="M"/>
    <connection from="D0E0.200.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_9_0" tl="E0" linkIndex="9" dir="r" state="o"/>
    <connection from="D0E0.200.00" to="E0right0" fromLane="0" toLane="0" via=":E0_10_0" tl="E0" linkIndex="10" dir="s" state="o"/>
    <connection from="D0E0.200.00" to="E0top4" fromLane="1" toLane="0" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="E0D0" to="E0D0.200.00" fromLane="0" toLane="0" via=":E0D0.200.00_0_0" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.200.00" fromLane="0" toLane="1" via=":E0D0.200.00_0_1" dir="s" state="M"/>
    <connection from="E0D0.200.00" to="D0top3" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="o"/>
    <connection from="E0D0.200.00" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="E0D0.200.00" to="D0bottom3" fromLane="1" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="bottom0A0" to="bottom0A0.150.00" fromLane="0" toLane="0" via=":bottom0A0.150.00_0_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.150.00" fromLane="0" toLane="1" via=":bottom0A0.150.00_0_1" dir="s" state="M"/>
    <connection from="bottom0A0.150.00" to="A0B0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom0A0.150.00" to="A0top0" fromLane="0" toLane="0" via=":A0_7_0" tl="A0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom0A0.150.00" to="A0left0" fromLane="1" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom1B0" to="bottom1B0.150.00" fromLane="0" toLane="0" via=":bottom1B0.150.00_0_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.150.00" fromLane="0" toLane="1" via=":bottom1B0.150.00_0_1" dir="s" state="M"/>
    <connection from="bottom1B0.150.00" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom1B0.150.00" to="B0top1" fromLane="0" toLane="0" via=":B0_7_0" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom1B0.150.00" to="B0A0" fromLane="1" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom2C0" to="bottom2C0.150.00" fromLane="0" toLane="0" via=":bottom2C0.150.00_0_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.150.00" fromLane="0" toLane="1" via=":bottom2C0.150.00_0_1" dir="s" state="M"/>
    <connection from="bottom2C0.150.00" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom2C0.150.00" to="C0top2" fromLane="0" toLane="0" via=":C0_7_0" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom2C0.150.00" to="C0B0" fromLane="1" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom3D0" to="bottom3D0.150.00" fromLane="0" toLane="0" via=":bottom3D0.150.00_0_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.150.00" fromLane="0" toLane="1" via=":bottom3D0.150.00_0_1" dir="s" state="M"/>
    <connection from="bottom3D0.150.00" to="D0E0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom3D0.150.00" to="D0top3" fromLane="0" toLane="0" via=":D0_7_0" tl="D0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom3D0.150.00" to="D0C0" fromLane="1" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom4E0" to="bottom4E0.150.00" fromLane="0" toLane="0" via=":bottom4E0.150.00_0_0" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.150.00" fromLane="0" toLane="1" via=":bottom4E0.150.00_0_1" dir="s" state="M"/>
    <connection from="bottom4E0.150.00" to="E0right0" fromLane="0" toLane="0" via=":E0_6_0" tl="E0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom4E0.150.00" to="E0top4" fromLane="0" toLane="0" via=":E0_7_0" tl="E0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom4E0.150.00" to="E0D0" fromLane="1" toLane="0" via=":E0_8_0" tl="E0" linkIndex="8" dir="l" state="o"/>
    <connection from="left0A0" to="left0A0.150.00" fromLane="0" toLane="0" via=":left0A0.150.00_0_0" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.150.00" fromLane="0" toLane="1" via=":left0A0.150.00_0_1" dir="s" state="M"/>
    <connection from="left0A0.150.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="r" state="o"/>
    <connection from="left0A0.150.00" to="A0B0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="left0A0.150.00" to="A0top0" fromLane="1" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="right0E0" to="right0E0.150.00" fromLane="0" toLane="0" via=":right0E0.150.00_0_0" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.150.00" fromLane="0" toLane="1" via=":right0E0.150.00_0_1" dir="s" state="M"/>
    <connection from="right0E0.150.00" to="E0top4" fromLane="0" toLane="0" via=":E0_3_0" tl="E0" linkIndex="3" dir="r" state="o"/>
    <connection from="right0E0.150.00" to="E0D0" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="s" state="o"/>
    <connection from="right0E0.150.00" to="E0bottom4" fromLane="1" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="l" state="o"/>
    <connection from="top0A0" to="top0A0.150.00" fromLane="0" toLane="0" via=":top0A0.150.00_0_0" dir="s" state="M"/>
    <connection from="top0A0" to="top0A0.150.00" fromLane="0" toLane="1" via=":top0A0.150.00_0_1" dir="s" state="M"/>
    <connection from="top0A0.150.00" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A0.150.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A0.150.00" to="A0B0" fromLane="1" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="l" state="o"/>
    <connection from="top1B0" to="top1B0.150.00" fromLane="0" toLane="0" via=":top1B0.150.00_0_0" dir="s" state="M"/>
    <connection from="top1B0" to="top1B0.150.00" fromLane="0" toLane="1" via=":top1B0.150.00_0_1" dir="s" state="M"/>
    <connection from="top1B0.150.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B0.150.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B0.150.00" to="B0C0" fromLane="1" toLane="0" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="top2C0" to="top2C0.150.00" fromLane="0" toLane="0" via=":top2C0.150.00_0_0" dir="s" state="M"/>
    <connection from="top2C0" to="top2C0.150.00" fromLane="0" toLane="1" via=":top2C0.150.00_0_1" dir="s" state="M"/>
    <connection from="top2C0.150.00" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C0.150.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C0.150.00" to="C0D0" fromLane="1" toLane="0" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="top3D0" to="top3D0.150.00" fromLane="0" toLane="0" via=":top3D0.150.00_0_0" dir="s" state="M"/>
    <connection from="top3D0" to="top3D0.150.00" fromLane="0" toLane="1" via=":top3D0.150.00_0_1" dir="s" state="M"/>
    <connection from="top3D0.150.00" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D0.150.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D0.150.00" to="D0E0" fromLane="1" toLane="0" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="top4E0" to="top4E0.150.00" fromLane="0" toLane="0" via=":top4E0.150.00_0_0" dir="s" state="M"/>
    <connection from="top4E0" to="top4E0.150.00" fromLane="0" toLane="1" via=":top4E0.150.00_0_1" dir="s" state="M"/>
    <connection from="top4E0.150.00" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E0.150.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E0.150.00" to="E0right0" fromLane="1" toLane="0" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="0" via=":A0_12_0" dir="l" state="m"/>
    <connection from=":A0_12" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_3" to="A0top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_4" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0bottom0" fromLane="0" toLane="0" via=":A0_13_0" dir="l" state="m"/>
    <connection from=":A0_13" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_8" to="A0left0" fromLane="0" toLane="0" via=":A0_14_0" dir="l" state="m"/>
    <connection from=":A0_14" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_9" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0top0" fromLane="0" toLane="0" via=":A0_15_0" dir="l" state="m"/>
    <connection from=":A0_15" to="A0top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0B0.200.00_0" to="A0B0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.200.00_0" to="A0B0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="0" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_3" to="B0top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0bottom1" fromLane="0" toLane="0" via=":B0_13_0" dir="l" state="m"/>
    <connection from=":B0_13" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="0" via=":B0_14_0" dir="l" state="m"/>
    <connection from=":B0_14" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_9" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_11" to="B0top1" fromLane="0" toLane="0" via=":B0_15_0" dir="l" state="m"/>
    <connection from=":B0_15" to="B0top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0A0.200.00_0" to="B0A0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0A0.200.00_0" to="B0A0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0C0.200.00_0" to="B0C0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0C0.200.00_0" to="B0C0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="0" via=":C0_12_0" dir="l" state="m"/>
    <connection from=":C0_12" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0bottom2" fromLane="0" toLane="0" via=":C0_13_0" dir="l" state="m"/>
    <connection from=":C0_13" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0B0" fromLane="0" toLane="0" via=":C0_14_0" dir="l" state="m"/>
    <connection from=":C0_14" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_9" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_11" to="C0top2" fromLane="0" toLane="0" via=":C0_15_0" dir="l" state="m"/>
    <connection from=":C0_15" to="C0top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0B0.200.00_0" to="C0B0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0B0.200.00_0" to="C0B0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0D0.200.00_0" to="C0D0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0D0.200.00_0" to="C0D0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="0" via=":D0_12_0" dir="l" state="m"/>
    <connection from=":D0_12" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0bottom3" fromLane="0" toLane="0" via=":D0_13_0" dir="l" state="m"/>
    <connection from=":D0_13" to="D0bottom3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_7" to="D0top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_8" to="D0C0" fromLane="0" toLane="0" via=":D0_14_0" dir="l" state="m"/>
    <connection from=":D0_14" to="D0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_9" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_10" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_11" to="D0top3" fromLane="0" toLane="0" via=":D0_15_0" dir="l" state="m"/>
    <connection from=":D0_15" to="D0top3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0C0.200.00_0" to="D0C0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0C0.200.00_0" to="D0C0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0E0.200.00_0" to="D0E0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0E0.200.00_0" to="D0E0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_2" to="E0right0" fromLane="0" toLane="0" via=":E0_12_0" dir="l" state="m"/>
    <connection from=":E0_12" to="E0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_3" to="E0top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0bottom4" fromLane="0" toLane="0" via=":E0_13_0" dir="l" state="m"/>
    <connection from=":E0_13" to="E0bottom4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_6" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_7" to="E0top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_8" to="E0D0" fromLane="0" toLane="0" via=":E0_14_0" dir="l" state="m"/>
    <connection from=":E0_14" to="E0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_9" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_10" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_11" to="E0top4" fromLane="0" toLane="0" via=":E0_15_0" dir="l" state="m"/>
    <connection from=":E0_15" to="E0top4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0D0.200.00_0" to="E0D0.200.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0D0.200.00_0" to="E0D0.200.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom0A0.150.00_0" to="bottom0A0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0A0.150.00_0" to="bottom0A0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom1B0.150.00_0" to="bottom1B0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom1B0.150.00_0" to="bottom1B0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom2C0.150.00_0" to="bottom2C0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom2C0.150.00_0" to="bottom2C0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom3D0.150.00_0" to="bottom3D0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom3D0.150.00_0" to="bottom3D0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom4E0.150.00_0" to="bottom4E0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom4E0.150.00_0" to="bottom4E0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left0A0.150.00_0" to="left0A0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0A0.150.00_0" to="left0A0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right0E0.150.00_0" to="right0E0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0E0.150.00_0" to="right0E0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top0A0.150.00_0" to="top0A0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0A0.150.00_0" to="top0A0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top1B0.150.00_0" to="top1B0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top1B0.150.00_0" to="top1B0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top2C0.150.00_0" to="top2C0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top2C0.150.00_0" to="top2C0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top3D0.150.00_0" to="top3D0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top3D0.150.00_0" to="top3D0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top4E0.150.00_0" to="top4E0.150.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top4E0.150.00_0" to="top4E0.150.00" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
