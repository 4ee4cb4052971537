<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="194.16,228.25" convBoundary="0.00,0.00,434.16,456.51" origBoundary="-194.16,-228.25,240.00,228.25" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.10" shape="195.24,236.74 194.08,234.38 192.54,233.23 190.62,233.26 188.30,234.48"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="15.22" shape="195.24,236.74 193.78,233.25 191.77,229.99 189.29,227.07 186.42,224.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="13.89" length="17.18" shape="195.24,236.74 194.37,232.75 194.08,228.25 194.37,223.75 195.24,219.76"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="7.56" length="2.98" shape="195.24,236.74 194.72,233.81"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="7.56" length="12.58" shape="194.72,233.81 194.46,232.32 195.43,229.17 198.13,227.28 202.56,226.65"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="5.93" length="9.09" shape="202.56,229.85 199.97,230.22 198.39,231.32 197.83,233.17 198.28,235.75"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="15.22" shape="202.56,229.85 198.80,230.16 195.07,231.07 191.53,232.52 188.30,234.48"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="17.18" shape="202.56,229.85 198.50,229.44 194.13,228.33 189.95,226.66 186.42,224.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="7.56" length="15.55" shape="202.56,229.85 198.13,229.22 195.43,227.33 194.46,224.18 195.24,219.76"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="5.93" length="9.09" shape="198.28,220.75 197.83,223.33 198.39,225.18 199.97,226.28 202.56,226.65"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="15.22" shape="198.28,220.75 197.41,224.43 197.12,228.25 197.41,232.07 198.28,235.75"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="17.18" shape="198.28,220.75 196.64,224.49 194.23,228.30 191.35,231.77 188.30,234.48"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="7.56" length="5.47" shape="198.28,220.75 196.31,224.77 195.52,225.37"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="7.56" length="10.08" shape="195.52,225.37 193.68,226.76 190.38,226.70 186.42,224.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.10" shape="188.30,222.02 190.62,223.24 192.54,223.28 194.08,222.12 195.24,219.76"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="15.22" shape="188.30,222.02 191.53,223.98 195.07,225.43 198.80,226.34 202.56,226.65"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="13.89" length="17.18" shape="188.30,222.02 191.35,224.73 194.23,228.20 196.64,232.01 198.28,235.75"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="7.56" length="5.47" shape="188.30,222.02 191.52,225.13 191.84,226.07"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="7.56" length="10.08" shape="191.84,226.07 192.59,228.25 191.52,231.37 188.30,234.48"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="5.93" length="9.09" shape="186.42,231.90 188.30,230.07 188.93,228.25 188.30,226.43 186.42,224.60"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="13.89" length="15.22" shape="186.42,231.90 189.29,229.43 191.77,226.51 193.78,223.25 195.24,219.76"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="13.89" length="17.18" shape="186.42,231.90 189.95,229.84 194.13,228.17 198.50,227.06 202.56,226.65"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="7.56" length="2.98" shape="186.42,231.90 189.05,230.50"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="7.56" length="12.58" shape="189.05,230.50 190.38,229.80 193.68,229.74 196.31,231.73 198.28,235.75"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.58" length="13.31" shape="319.79,229.85 317.34,230.33 314.79,231.76 312.15,234.16 309.41,237.51"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="15.91" shape="319.79,229.85 303.88,229.85"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="11.67" length="3.52" shape="319.79,229.85 316.56,229.29 316.35,229.18"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="11.67" length="12.80" shape="316.35,229.18 313.33,227.61 310.08,224.80 306.82,220.87"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="10.58" length="13.31" shape="309.41,218.99 312.15,222.34 314.79,224.74 317.34,226.17 319.79,226.65"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="10.71" length="19.95" shape="309.41,218.99 311.93,223.62 312.77,228.25 311.93,232.88 309.41,237.51"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.38" length="8.16" shape="309.41,218.99 312.02,223.74 311.98,226.48"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="7.38" length="9.47" shape="311.98,226.48 311.97,227.14 309.26,229.17 303.88,229.85"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="5.57" length="9.38" shape="303.88,226.65 306.74,226.29 308.19,225.21 308.21,223.40 306.82,220.87"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="15.91" shape="303.88,226.65 319.79,226.65"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="7.38" length="5.28" shape="303.88,226.65 309.12,227.31"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="7.38" length="12.35" shape="309.12,227.31 309.26,227.33 311.97,229.36 312.02,232.76 309.41,237.51"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="5.57" length="9.38" shape="306.82,235.63 308.21,233.10 308.19,231.29 306.74,230.21 303.88,229.85"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="9.61" length="15.90" shape="306.82,235.63 308.83,231.94 309.50,228.25 308.83,224.56 306.82,220.87"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="11.67" length="3.59" shape="306.82,235.63 309.12,232.86"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="11.67" length="12.72" shape="309.12,232.86 310.08,231.70 313.33,228.89 316.56,227.21 319.79,226.65"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.58" length="13.31" shape="231.47,348.23 230.25,346.04 228.10,344.06 225.01,342.29 220.98,340.73"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="15.91" shape="231.47,348.23 226.55,333.10"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="11.67" length="3.52" shape="231.47,348.23 231.00,344.99 231.04,344.75"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="11.67" length="12.80" shape="231.04,344.75 231.60,341.39 233.27,337.43 236.00,333.12"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="10.58" length="13.31" shape="238.59,335.00 236.25,338.64 234.79,341.89 234.21,344.76 234.51,347.24"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="10.71" length="19.95" shape="238.59,335.00 234.96,338.83 230.82,341.06 226.16,341.69 220.98,340.73"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.38" length="8.16" shape="238.59,335.00 234.88,338.96 232.26,339.76"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="7.38" length="9.47" shape="232.26,339.76 231.63,339.96 228.86,338.00 226.55,333.10"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="5.57" length="9.38" shape="229.59,332.11 230.82,334.72 232.30,335.76 234.02,335.23 236.00,333.12"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="15.91" shape="229.59,332.11 234.51,347.24"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="7.38" length="5.28" shape="229.59,332.11 230.58,337.29"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="7.38" length="12.35" shape="230.58,337.29 230.61,337.43 229.51,340.64 226.30,341.74 220.98,340.73"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="5.57" length="9.38" shape="221.97,337.68 224.80,338.22 226.51,337.64 227.09,335.93 226.55,333.10"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="9.61" length="15.90" shape="221.97,337.68 226.10,338.45 229.81,337.95 233.11,336.17 236.00,333.12"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="11.67" length="3.59" shape="221.97,337.68 225.30,339.01"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="11.67" length="12.73" shape="225.30,339.01 226.71,339.56 230.38,341.79 232.98,344.34 234.51,347.24"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.58" length="13.31" shape="106.36,303.49 102.18,302.39 98.64,302.00 95.73,302.34 93.47,303.39"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="10.71" length="19.95" shape="106.36,303.49 101.60,301.23 98.20,297.98 96.16,293.74 95.48,288.51"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="7.38" length="8.16" shape="106.36,303.49 101.46,301.18 99.88,298.94"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="7.38" length="9.47" shape="99.88,298.94 99.50,298.41 100.50,295.16 104.46,291.45"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.57" length="9.38" shape="106.34,294.04 104.23,296.02 103.70,297.74 104.74,299.22 107.35,300.44"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="15.91" shape="106.34,294.04 93.47,303.39"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="7.38" length="5.28" shape="106.34,294.04 101.71,296.59"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="7.38" length="12.35" shape="101.71,296.59 101.59,296.65 98.19,296.60 96.16,293.89 95.48,288.51"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="5.57" length="9.38" shape="98.68,288.51 99.04,291.37 100.12,292.82 101.93,292.84 104.46,291.45"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.61" length="15.90" shape="98.68,288.51 99.22,292.67 100.85,296.05 103.56,298.64 107.35,300.44"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="11.67" length="3.59" shape="98.68,288.51 98.45,292.09"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="11.67" length="12.73" shape="98.45,292.09 98.35,293.60 97.38,297.78 95.75,301.04 93.47,303.39"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="10.58" length="13.31" shape="91.58,300.81 93.29,298.98 94.51,296.32 95.24,292.83 95.48,288.51"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="15.91" shape="91.58,300.81 104.46,291.45"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="11.67" length="3.52" shape="91.58,300.81 94.53,299.36 94.76,299.33"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="11.67" length="12.80" shape="94.76,299.33 98.13,298.82 102.41,299.18 107.35,300.44"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.58" length="13.31" shape="95.48,168.00 95.24,163.68 94.51,160.19 93.29,157.53 91.58,155.70"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="10.71" length="19.95" shape="95.48,168.00 96.16,162.77 98.20,158.53 101.60,155.28 106.36,153.02"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="7.38" length="8.16" shape="95.48,168.00 96.16,162.62 97.80,160.43"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="7.38" length="9.47" shape="97.80,160.43 98.19,159.91 101.59,159.86 106.34,162.47"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.57" length="9.38" shape="104.46,165.06 101.93,163.67 100.12,163.69 99.04,165.14 98.68,168.00"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="15.91" shape="104.46,165.06 91.58,155.70"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="7.38" length="5.28" shape="104.46,165.06 100.61,161.44"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="7.38" length="12.35" shape="100.61,161.44 100.50,161.35 99.50,158.10 101.46,155.33 106.36,153.02"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="5.57" length="9.38" shape="107.35,156.07 104.74,157.29 103.70,158.77 104.23,160.49 106.34,162.47"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.61" length="15.90" shape="107.35,156.07 103.56,157.87 100.85,160.46 99.22,163.84 98.68,168.00"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="11.67" length="3.59" shape="107.35,156.07 103.87,156.95"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="11.67" length="12.73" shape="103.87,156.95 102.41,157.33 98.13,157.69 94.53,157.15 91.58,155.70"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="10.58" length="13.31" shape="93.47,153.12 95.73,154.17 98.64,154.51 102.18,154.12 106.36,153.02"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="15.91" shape="93.47,153.12 106.34,162.47"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="11.67" length="3.52" shape="93.47,153.12 95.75,155.47 95.85,155.68"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="11.67" length="12.80" shape="95.85,155.68 97.38,158.73 98.35,162.91 98.68,168.00"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="236.00,123.39 234.02,121.28 232.30,120.75 230.82,121.79 229.59,124.40"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="9.61" length="15.90" shape="236.00,123.39 233.11,120.34 229.81,118.56 226.10,118.06 221.97,118.83"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="11.67" length="3.59" shape="236.00,123.39 234.08,120.35"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="11.67" length="12.73" shape="234.08,120.35 233.27,119.08 231.60,115.12 231.00,111.52 231.47,108.28"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="10.58" length="13.31" shape="234.51,109.27 234.21,111.75 234.79,114.62 236.25,117.87 238.59,121.51"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.89" length="15.91" shape="234.51,109.27 229.59,124.40"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="11.67" length="3.52" shape="234.51,109.27 232.98,112.17 232.81,112.34"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="11.67" length="12.80" shape="232.81,112.34 230.38,114.72 226.71,116.95 221.97,118.83"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="10.58" length="13.31" shape="220.98,115.78 225.01,114.22 228.10,112.45 230.25,110.47 231.47,108.28"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="10.71" length="19.95" shape="220.98,115.78 226.16,114.82 230.82,115.45 234.96,117.68 238.59,121.51"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="7.38" length="8.16" shape="220.98,115.78 226.30,114.77 228.89,115.65"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="7.38" length="9.47" shape="228.89,115.65 229.51,115.87 230.61,119.08 229.59,124.40"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="5.57" length="9.38" shape="226.55,123.41 227.09,120.58 226.51,118.87 224.80,118.29 221.97,118.83"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="13.89" length="15.91" shape="226.55,123.41 231.47,108.28"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="7.38" length="5.28" shape="226.55,123.41 228.80,118.64"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="7.38" length="12.35" shape="228.80,118.64 228.86,118.51 231.63,116.55 234.88,117.55 238.59,121.51"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="10.71" length="19.95" shape="429.41,218.99 431.93,223.62 432.77,228.25 431.93,232.88 429.41,237.51"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="7.38" length="8.16" shape="429.41,218.99 432.02,223.74 431.98,226.48"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="7.38" length="9.47" shape="431.98,226.48 431.97,227.14 429.26,229.17 423.88,229.85"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="5.57" length="9.38" shape="423.88,226.65 426.74,226.29 428.19,225.21 428.21,223.40 426.82,220.87"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="7.38" length="17.63" shape="423.88,226.65 429.26,227.33 431.97,229.36 432.02,232.76 429.41,237.51"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="5.57" length="9.38" shape="426.82,235.63 428.21,233.10 428.19,231.29 426.74,230.21 423.88,229.85"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.61" length="15.90" shape="426.82,235.63 428.83,231.94 429.50,228.25 428.83,224.56 426.82,220.87"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="10.71" length="19.95" shape="275.67,449.13 272.04,452.96 267.90,455.19 263.24,455.82 258.06,454.85"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="7.38" length="8.16" shape="275.67,449.13 271.96,453.09 269.34,453.89"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="7.38" length="9.47" shape="269.34,453.89 268.71,454.09 265.94,452.13 263.63,447.23"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="5.57" length="9.38" shape="266.68,446.24 267.90,448.85 269.38,449.89 271.10,449.35 273.08,447.25"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="7.38" length="17.63" shape="266.68,446.24 267.69,451.56 266.59,454.77 263.38,455.87 258.06,454.85"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="5.57" length="9.38" shape="259.05,451.81 261.88,452.35 263.59,451.77 264.17,450.06 263.63,447.23"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="9.61" length="15.90" shape="259.05,451.81 263.18,452.58 266.89,452.08 270.19,450.30 273.08,447.25"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="10.71" length="19.95" shape="9.28,374.02 4.52,371.76 1.12,368.51 -0.92,364.27 -1.60,359.04"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="7.38" length="8.16" shape="9.28,374.02 4.38,371.71 2.80,369.47"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="7.38" length="9.47" shape="2.80,369.47 2.42,368.94 3.42,365.69 7.38,361.98"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="5.57" length="9.38" shape="9.26,364.57 7.15,366.55 6.62,368.27 7.66,369.75 10.27,370.98"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="7.38" length="17.63" shape="9.26,364.57 4.51,367.18 1.11,367.13 -0.92,364.42 -1.60,359.04"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.57" length="9.38" shape="1.60,359.04 1.96,361.90 3.04,363.35 4.85,363.37 7.38,361.98"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="9.61" length="15.90" shape="1.60,359.04 2.14,363.20 3.77,366.58 6.48,369.17 10.27,370.98"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="10.71" length="19.95" shape="-1.60,97.47 -0.92,92.24 1.12,88.00 4.52,84.75 9.28,82.49"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="7.38" length="8.16" shape="-1.60,97.47 -0.92,92.09 0.72,89.90"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="7.38" length="9.47" shape="0.72,89.90 1.11,89.38 4.51,89.33 9.26,91.94"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="5.57" length="9.38" shape="7.38,94.53 4.85,93.14 3.04,93.16 1.96,94.61 1.60,97.47"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="7.38" length="17.63" shape="7.38,94.53 3.42,90.82 2.42,87.57 4.38,84.80 9.28,82.49"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.57" length="9.38" shape="10.27,85.53 7.66,86.76 6.62,88.24 7.15,89.96 9.26,91.94"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="9.61" length="15.90" shape="10.27,85.53 6.48,87.34 3.77,89.93 2.14,93.31 1.60,97.47"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.57" length="9.38" shape="273.08,9.26 271.10,7.15 269.38,6.62 267.90,7.66 266.68,10.27"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="9.61" length="15.90" shape="273.08,9.26 270.19,6.21 266.89,4.43 263.18,3.93 259.05,4.70"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="10.71" length="19.95" shape="258.06,1.66 263.24,0.69 267.90,1.32 272.04,3.55 275.67,7.38"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="7.38" length="8.16" shape="258.06,1.66 263.38,0.64 265.97,1.52"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="7.38" length="9.47" shape="265.97,1.52 266.59,1.74 267.69,4.95 266.68,10.27"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="5.57" length="9.38" shape="263.63,9.28 264.17,6.45 263.59,4.74 261.88,4.16 259.05,4.70"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="7.38" length="17.63" shape="263.63,9.28 265.94,4.38 268.71,2.42 271.96,3.42 275.67,7.38"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="101.31" shape="202.56,226.65 303.88,226.65"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="101.32" shape="198.28,235.75 229.59,332.11"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="101.32" shape="188.30,234.48 106.34,294.04"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.89" length="101.31" shape="186.42,224.60 104.46,165.06"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="13.89" length="101.31" shape="195.24,219.76 226.55,123.41"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="101.31" shape="303.88,229.85 202.56,229.85"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="120.51" shape="309.41,237.51 238.59,335.00"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="13.89" length="120.50" shape="306.82,220.87 236.00,123.39"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="104.09" shape="319.79,226.65 423.88,226.65"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="101.32" shape="226.55,333.10 195.24,236.74"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="120.51" shape="236.00,333.12 306.82,235.63"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="120.51" shape="220.98,340.73 106.36,303.49"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="104.09" shape="234.51,347.24 266.68,446.24"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="101.32" shape="104.46,291.45 186.42,231.90"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="120.51" shape="107.35,300.44 221.97,337.68"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="120.51" shape="95.48,288.51 95.48,168.00"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="104.08" shape="93.47,303.39 9.26,364.57"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.89" length="101.31" shape="106.34,162.47 188.30,222.02"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="120.51" shape="98.68,168.00 98.68,288.51"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="120.51" shape="106.36,153.02 220.98,115.78"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="104.08" shape="91.58,155.70 7.38,94.53"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="13.89" length="101.31" shape="229.59,124.40 198.28,220.75"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="13.89" length="120.50" shape="238.59,121.51 309.41,218.99"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="120.51" shape="221.97,118.83 107.35,156.07"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="104.09" shape="231.47,108.28 263.63,9.28"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="104.09" shape="423.88,229.85 319.79,229.85"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="261.58" shape="429.41,237.51 275.67,449.13"/>
    </edge>
    <edge id="C1C5" from="C1" to="C5" priority="-1">
        <lane id="C1C5_0" index="0" speed="13.89" length="261.57" shape="426.82,220.87 273.08,9.26"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="104.09" shape="263.63,447.23 231.47,348.23"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="261.58" shape="273.08,447.25 426.82,235.63"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="261.58" shape="258.06,454.85 9.28,374.02"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="104.08" shape="7.38,361.98 91.58,300.81"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="261.58" shape="10.27,370.98 259.05,451.81"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="261.57" shape="-1.60,359.04 -1.60,97.47"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="104.08" shape="9.26,91.94 93.47,153.12"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="261.57" shape="1.60,97.47 1.60,359.04"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="261.58" shape="9.28,82.49 258.06,1.66"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="104.09" shape="266.68,10.27 234.51,109.27"/>
    </edge>
    <edge id="C5C1" from="C5" to="C1" priority="-1">
        <lane id="C5C1_0" index="0" speed="13.89" length="261.57" shape="275.67,7.38 429.41,218.99"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="261.58" shape="259.05,4.70 10.27,85.53"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrrrrrggGgrrrrGGgg"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrryyyy"/>
        <phase duration="27" state="GGggrrrrrrrrggGgrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrryyyyrrrr"/>
        <phase duration="27" state="rrrrGGGGGrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrr"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="194.16" y="228.25" incLanes="B2A1_0 B1A1_0 B5A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_20_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_21_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_22_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_23_0" shape="193.71,237.23 199.80,235.25 199.56,233.14 199.87,232.40 200.48,231.87 201.38,231.56 202.56,231.45 202.56,225.05 200.48,224.63 199.87,224.10 199.56,223.36 199.53,222.41 199.80,221.25 193.71,219.27 192.67,221.12 191.98,221.53 191.18,221.60 190.26,221.33 189.24,220.72 185.48,225.90 186.92,227.47 187.10,228.25 186.92,229.03 186.38,229.82 185.48,230.60 189.24,235.78 191.18,234.90 191.98,234.97 192.67,235.38 193.25,236.14">
        <request index="0"  response="00000000010000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000110001000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11100100110000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="11000110001101000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="10000100001000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="10001100011000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01111000111000001100" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011111000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="01000000000000001000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="01000000000000001000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00001000000000000000" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00111000000000000000" foes="00111110000011000110" cont="1"/>
        <request index="12" response="00100000000000000100" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01100000111100000100" foes="01100000111110001100" cont="0"/>
        <request index="14" response="11100000111001000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="11100000110001100011" foes="11100000110001100011" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001000000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001000010000001000" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001000011000001000" foes="00001100011000111110" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="314.16" y="228.25" incLanes="C1B1_0 B5B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_13_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_9_0 :B1_10_0 :B1_15_0" shape="319.79,231.45 319.79,225.05 317.00,224.27 315.52,223.30 313.98,221.94 312.37,220.19 310.71,218.05 305.53,221.81 306.39,223.61 306.29,224.24 305.84,224.69 305.04,224.96 303.88,225.05 303.88,231.45 305.84,231.81 306.29,232.26 306.39,232.89 306.14,233.70 305.53,234.69 310.71,238.45 312.37,236.31 313.98,234.56 315.52,233.20 317.00,232.23 318.43,231.64">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="231.25" y="342.38" incLanes="C2B2_0 B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_13_0 :B2_6_0 :B2_7_0 :B2_14_0 :B2_9_0 :B2_10_0 :B2_15_0" shape="229.95,348.72 236.03,346.75 235.91,343.86 236.38,342.14 237.19,340.25 238.36,338.19 239.88,335.94 234.70,332.18 233.26,333.56 232.63,333.66 232.06,333.37 231.56,332.69 231.12,331.61 225.03,333.59 225.29,335.57 225.01,336.14 224.44,336.42 223.59,336.43 222.46,336.16 220.48,342.25 223.03,343.17 225.19,344.15 226.96,345.20 228.35,346.31 229.34,347.49">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="97.08" y="298.79" incLanes="B2B3_0 A1B3_0 B4B3_0 C3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_12_0 :B3_3_0 :B3_4_0 :B3_13_0 :B3_6_0 :B3_7_0 :B3_14_0 :B3_9_0 :B3_10_0 :B3_15_0" shape="105.87,305.01 107.85,298.92 106.09,297.98 105.80,297.41 105.90,296.78 106.39,296.09 107.28,295.34 103.52,290.16 101.72,291.02 101.09,290.92 100.64,290.47 100.37,289.67 100.28,288.51 93.88,288.51 93.79,291.22 93.52,293.58 93.07,295.58 92.44,297.24 91.63,298.55 90.64,299.51 94.41,304.69 97.12,303.68 98.89,303.59 100.94,303.79 103.26,304.26">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="97.08" y="157.72" incLanes="B3B4_0 A1B4_0 B5B4_0 C4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_12_0 :B4_3_0 :B4_4_0 :B4_13_0 :B4_6_0 :B4_7_0 :B4_14_0 :B4_9_0 :B4_10_0 :B4_15_0" shape="93.88,168.00 100.28,168.00 100.64,166.04 101.09,165.59 101.72,165.49 102.53,165.74 103.52,166.35 107.28,161.17 105.90,159.73 105.80,159.10 106.09,158.53 106.77,158.03 107.85,157.59 105.87,151.50 103.27,152.25 100.94,152.72 98.89,152.92 97.12,152.83 95.62,152.47 94.41,151.82 90.64,157.00 92.44,159.27 93.07,160.93 93.52,162.93 93.79,165.29">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="231.25" y="114.13" incLanes="B1B5_0 C5B5_0 B4B5_0 A1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_12_0 :B5_3_0 :B5_4_0 :B5_13_0 :B5_6_0 :B5_7_0 :B5_14_0 :B5_9_0 :B5_10_0 :B5_15_0" shape="234.70,124.33 239.88,120.57 238.36,118.32 237.19,116.26 236.38,114.37 235.91,112.65 235.80,111.12 236.03,109.76 229.95,107.79 228.35,110.20 226.96,111.31 225.19,112.36 223.03,113.34 220.48,114.26 222.46,120.35 224.44,120.09 225.01,120.37 225.29,120.94 225.30,121.79 225.03,122.92 231.12,124.90 232.06,123.14 232.63,122.85 233.26,122.95 233.95,123.44">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="434.16" y="228.25" incLanes="C5C1_0 B1C1_0 C2C1_0" intLanes=":C1_0_0 :C1_6_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0" shape="430.71,218.05 425.53,221.81 426.39,223.61 426.29,224.24 425.84,224.69 425.04,224.96 423.88,225.05 423.88,231.45 425.84,231.81 426.29,232.26 426.39,232.89 426.14,233.70 425.53,234.69 430.71,238.45 432.76,235.05 434.00,231.65 434.41,228.25 434.00,224.85 432.76,221.45">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="268.33" y="456.51" incLanes="C1C2_0 B2C2_0 C3C2_0" intLanes=":C2_0_0 :C2_6_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_5_0" shape="276.96,450.07 271.78,446.31 270.34,447.69 269.71,447.79 269.14,447.50 268.64,446.82 268.20,445.74 262.11,447.72 262.37,449.70 262.09,450.27 261.52,450.55 260.67,450.56 259.54,450.29 257.56,456.38 261.43,457.28 265.05,457.41 268.41,456.75 271.51,455.31 274.36,453.08">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="0.00" y="369.32" incLanes="C2C3_0 B3C3_0 C4C3_0" intLanes=":C3_0_0 :C3_6_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0" shape="8.79,375.54 10.77,369.45 9.01,368.51 8.72,367.94 8.82,367.31 9.31,366.62 10.20,365.87 6.44,360.69 4.64,361.55 4.01,361.45 3.56,361.00 3.29,360.20 3.20,359.04 -3.20,359.04 -2.87,363.00 -1.87,366.48 -0.20,369.47 2.13,371.98 5.13,374.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="0.00" y="87.19" incLanes="C3C4_0 B4C4_0 C5C4_0" intLanes=":C4_0_0 :C4_6_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0" shape="-3.20,97.47 3.20,97.47 3.56,95.51 4.01,95.06 4.64,94.96 5.45,95.21 6.44,95.82 10.20,90.64 8.82,89.20 8.72,88.57 9.01,88.00 9.69,87.50 10.77,87.06 8.79,80.97 5.13,82.51 2.13,84.53 -0.20,87.04 -1.87,90.03 -2.87,93.51">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C5" type="traffic_light" x="268.33" y="0.00" incLanes="C1C5_0 C4C5_0 B5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_2_0 :C5_6_0 :C5_4_0 :C5_5_0" shape="271.78,10.20 276.96,6.44 274.36,3.43 271.51,1.20 268.41,-0.24 265.05,-0.90 261.43,-0.77 257.56,0.13 259.54,6.22 261.52,5.96 262.09,6.24 262.37,6.81 262.38,7.66 262.11,8.79 268.20,10.77 269.14,9.01 269.71,8.72 270.34,8.82 271.03,9.32">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":A1_20_0" type="internal" x="194.72" y="233.81" incLanes=":A1_3_0 B4A1_0" intLanes=":A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_13_0 :A1_14_0 :A1_18_0 :A1_19_0"/>
    <junction id=":A1_21_0" type="internal" x="195.52" y="225.37" incLanes=":A1_11_0 B3A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_6_0 :A1_7_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0"/>
    <junction id=":A1_22_0" type="internal" x="191.84" y="226.07" incLanes=":A1_15_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_5_0 :A1_6_0 :A1_10_0 :A1_11_0 :A1_17_0 :A1_18_0 :A1_19_0"/>
    <junction id=":A1_23_0" type="internal" x="189.05" y="230.50" incLanes=":A1_19_0 B5A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_9_0 :A1_10_0 :A1_14_0 :A1_15_0"/>
    <junction id=":B1_12_0" type="internal" x="316.35" y="229.18" incLanes=":B1_2_0 A1B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="311.98" y="226.48" incLanes=":B1_5_0 B2B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0"/>
    <junction id=":B1_14_0" type="internal" x="309.12" y="227.31" incLanes=":B1_8_0 C1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_15_0" type="internal" x="309.12" y="232.86" incLanes=":B1_11_0 B5B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0"/>
    <junction id=":B2_12_0" type="internal" x="231.04" y="344.75" incLanes=":B2_2_0 A1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="232.26" y="339.76" incLanes=":B2_5_0 B3B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0"/>
    <junction id=":B2_14_0" type="internal" x="230.58" y="337.29" incLanes=":B2_8_0 C2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_15_0" type="internal" x="225.30" y="339.01" incLanes=":B2_11_0 B1B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0"/>
    <junction id=":B3_12_0" type="internal" x="99.88" y="298.94" incLanes=":B3_2_0 B4B3_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="101.71" y="296.59" incLanes=":B3_5_0 C3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_14_0" type="internal" x="98.45" y="292.09" incLanes=":B3_8_0 B2B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_15_0" type="internal" x="94.76" y="299.33" incLanes=":B3_11_0 A1B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0"/>
    <junction id=":B4_12_0" type="internal" x="97.80" y="160.43" incLanes=":B4_2_0 B5B4_0" intLanes=":B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_13_0" type="internal" x="100.61" y="161.44" incLanes=":B4_5_0 C4B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0"/>
    <junction id=":B4_14_0" type="internal" x="103.87" y="156.95" incLanes=":B4_8_0 B3B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_15_0" type="internal" x="95.85" y="155.68" incLanes=":B4_11_0 A1B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_7_0 :B4_8_0"/>
    <junction id=":B5_12_0" type="internal" x="234.08" y="120.35" incLanes=":B5_2_0 B4B5_0" intLanes=":B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_13_0" type="internal" x="232.81" y="112.34" incLanes=":B5_5_0 A1B5_0" intLanes=":B5_1_0 :B5_2_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0"/>
    <junction id=":B5_14_0" type="internal" x="228.89" y="115.65" incLanes=":B5_8_0 B1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_4_0 :B5_5_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_15_0" type="internal" x="228.80" y="118.64" incLanes=":B5_11_0 C5B5_0" intLanes=":B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_7_0 :B5_8_0"/>
    <junction id=":C1_6_0" type="internal" x="431.98" y="226.48" incLanes=":C1_1_0 C2C1_0" intLanes=":C1_3_0 :C1_4_0 :C1_5_0"/>
    <junction id=":C2_6_0" type="internal" x="269.34" y="453.89" incLanes=":C2_1_0 C3C2_0" intLanes=":C2_3_0 :C2_4_0 :C2_5_0"/>
    <junction id=":C3_6_0" type="internal" x="2.80" y="369.47" incLanes=":C3_1_0 C4C3_0" intLanes=":C3_3_0 :C3_4_0 :C3_5_0"/>
    <junction id=":C4_6_0" type="internal" x="0.72" y="89.90" incLanes=":C4_1_0 C5C4_0" intLanes=":C4_3_0 :C4_4_0 :C4_5_0"/>
    <junction id=":C5_6_0" type="internal" x="265.97" y="1.52" incLanes=":C5_3_0 C1C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_5_0"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="O"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="O"/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="s" state="O"/>
    <connection from="A1B4" to="B4B5" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_9_0" tl="B5" linkIndex="9" dir="r" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_10_0" tl="B5" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B5" to="B5B1" fromLane="0" toLane="0" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="L" state="o"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="R" state="o"/>
    <connection from="B1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_2_0" tl="B5" linkIndex="2" dir="l" state="o"/>
    <connection from="B1C1" to="C1C5" fromLane="0" toLane="0" via=":C1_2_0" tl="C1" linkIndex="2" dir="r" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="R" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="L" state="o"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" tl="C2" linkIndex="2" dir="r" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="r" state="O"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="R" state="O"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="R" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="L" state="o"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_2_0" tl="C3" linkIndex="2" dir="r" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="R" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" tl="B5" linkIndex="6" dir="r" state="o"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_7_0" tl="B5" linkIndex="7" dir="L" state="o"/>
    <connection from="B4B5" to="B5A1" fromLane="0" toLane="0" via=":B5_8_0" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_2_0" tl="C4" linkIndex="2" dir="r" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="R" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="B5A1" to="A1B4" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B5B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="L" state="o"/>
    <connection from="B5B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="r" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="R" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="r" state="o"/>
    <connection from="B5C5" to="C5C1" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="L" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="l" state="o"/>
    <connection from="C1C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="R" state="O"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="O"/>
    <connection from="C2C1" to="C1C5" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="R" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="L" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="R" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="L" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="r" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="s" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="R" state="O"/>
    <connection from="C4C5" to="C5C1" fromLane="0" toLane="0" via=":C5_2_0" tl="C5" linkIndex="2" dir="L" state="O"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="C5B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" tl="B5" linkIndex="3" dir="r" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="s" state="O"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="l" state="o"/>
    <connection from="C5C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="L" state="O"/>
    <connection from="C5C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="R" state="O"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="0" via=":A1_20_0" dir="l" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_10" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B4" fromLane="0" toLane="0" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="0" via=":A1_22_0" dir="l" state="m"/>
    <connection from=":A1_22" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" via=":A1_23_0" dir="l" state="m"/>
    <connection from=":A1_23" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B5" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="0" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from=":B2_14" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="0" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="0" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="m"/>
    <connection from=":B4_12" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="0" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" via=":B4_14_0" dir="l" state="m"/>
    <connection from=":B4_14" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="0" toLane="0" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="0" via=":B5_12_0" dir="l" state="m"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" via=":B5_13_0" dir="l" state="m"/>
    <connection from=":B5_13" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_8" to="B5A1" fromLane="0" toLane="0" via=":B5_14_0" dir="l" state="m"/>
    <connection from=":B5_14" to="B5A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_10" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B1" fromLane="0" toLane="0" via=":B5_15_0" dir="l" state="m"/>
    <connection from=":B5_15" to="B5B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="l" state="m"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_2" to="C1C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" dir="l" state="m"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" dir="l" state="m"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_0" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_1" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" dir="l" state="m"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_2" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_3" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_2" to="C5C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_3" to="C5B5" fromLane="0" toLane="0" via=":C5_6_0" dir="l" state="m"/>
    <connection from=":C5_6" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_4" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5C1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
