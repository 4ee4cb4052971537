<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="100.00,1000.00" convBoundary="0.00,0.00,900.00,1400.00" origBoundary="-100.00,-1000.00,800.00,400.00" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="6.51" length="9.03" shape="98.40,1007.20 98.05,1004.75 97.00,1003.00 95.25,1001.95 92.80,1001.60"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.89" length="14.40" shape="98.40,1007.20 98.40,992.80"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="8.00" length="4.07" shape="98.40,1007.20 98.95,1003.35 99.04,1003.20"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="8.00" length="10.13" shape="99.04,1003.20 100.60,1000.60 103.35,998.95 107.20,998.40"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="6.51" length="9.03" shape="107.20,1001.60 104.75,1001.95 103.00,1003.00 101.95,1004.75 101.60,1007.20"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.89" length="14.40" shape="107.20,1001.60 92.80,1001.60"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="8.00" length="4.07" shape="107.20,1001.60 103.35,1001.05 103.20,1000.96"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="8.00" length="10.13" shape="103.20,1000.96 100.60,999.40 98.95,996.65 98.40,992.80"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="6.51" length="9.03" shape="101.60,992.80 101.95,995.25 103.00,997.00 104.75,998.05 107.20,998.40"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="13.89" length="14.40" shape="101.60,992.80 101.60,1007.20"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="8.00" length="4.07" shape="101.60,992.80 101.05,996.65 100.96,996.80"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" speed="8.00" length="10.13" shape="100.96,996.80 99.40,999.40 96.65,1001.05 92.80,1001.60"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="6.51" length="9.03" shape="92.80,998.40 95.25,998.05 97.00,997.00 98.05,995.25 98.40,992.80"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="13.89" length="14.40" shape="92.80,998.40 107.20,998.40"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="8.00" length="4.07" shape="92.80,998.40 96.65,998.95 96.80,999.04"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="8.00" length="10.13" shape="96.80,999.04 99.40,1000.60 101.05,1003.35 101.60,1007.20"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="13.89" length="19.24" shape="-1.60,1007.20 -1.05,1003.21 0.59,999.11 3.33,994.90 7.16,990.58"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" speed="8.94" length="4.59" shape="-1.60,1007.20 -0.77,1003.35 -0.33,1002.87"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" speed="8.94" length="13.40" shape="-0.33,1002.87 1.73,1000.60 5.90,998.95 11.73,998.40"/>
    </edge>
    <edge id=":10_2" function="internal">
        <lane id=":10_2_0" index="0" speed="7.65" length="12.89" shape="11.73,1001.60 7.30,1001.95 4.13,1003.00 2.23,1004.75 1.60,1007.20"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" speed="7.42" length="19.31" shape="11.73,1001.60 5.59,1000.91 2.79,998.84 3.31,995.40 7.16,990.58"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" speed="5.47" length="9.74" shape="9.42,992.84 7.48,995.27 7.22,997.01 8.63,998.05 11.73,998.40"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" speed="13.42" length="16.74" shape="9.42,992.84 6.00,996.67 3.56,1000.34 2.09,1003.85 1.60,1007.20"/>
    </edge>
    <edge id=":177_0" function="internal">
        <lane id=":177_0_0" index="0" speed="6.51" length="9.03" shape="398.40,807.20 398.05,804.75 397.00,803.00 395.25,801.95 392.80,801.60"/>
    </edge>
    <edge id=":177_1" function="internal">
        <lane id=":177_1_0" index="0" speed="13.89" length="14.40" shape="398.40,807.20 398.40,792.80"/>
    </edge>
    <edge id=":177_2" function="internal">
        <lane id=":177_2_0" index="0" speed="13.89" length="14.40" shape="401.60,792.80 401.60,807.20"/>
    </edge>
    <edge id=":177_3" function="internal">
        <lane id=":177_3_0" index="0" speed="8.00" length="4.07" shape="401.60,792.80 401.05,796.65 400.96,796.80"/>
    </edge>
    <edge id=":177_6" function="internal">
        <lane id=":177_6_0" index="0" speed="8.00" length="10.13" shape="400.96,796.80 399.40,799.40 396.65,801.05 392.80,801.60"/>
    </edge>
    <edge id=":177_4" function="internal">
        <lane id=":177_4_0" index="0" speed="6.51" length="9.03" shape="392.80,798.40 395.25,798.05 397.00,797.00 398.05,795.25 398.40,792.80"/>
    </edge>
    <edge id=":177_5" function="internal">
        <lane id=":177_5_0" index="0" speed="8.00" length="14.19" shape="392.80,798.40 396.65,798.95 399.40,800.60 401.05,803.35 401.60,807.20"/>
    </edge>
    <edge id=":186_0" function="internal">
        <lane id=":186_0_0" index="0" speed="8.37" length="10.08" shape="398.40,707.20 398.12,704.34 397.28,701.98 395.89,700.12 393.94,698.76"/>
    </edge>
    <edge id=":186_1" function="internal">
        <lane id=":186_1_0" index="0" speed="8.00" length="14.19" shape="398.40,707.20 398.95,703.35 400.60,700.60 403.35,698.95 407.20,698.40"/>
    </edge>
    <edge id=":186_2" function="internal">
        <lane id=":186_2_0" index="0" speed="6.51" length="9.03" shape="407.20,701.60 404.75,701.95 403.00,703.00 401.95,704.75 401.60,707.20"/>
    </edge>
    <edge id=":186_3" function="internal">
        <lane id=":186_3_0" index="0" speed="13.89" length="13.70" shape="407.20,701.60 403.65,701.47 400.37,701.02 397.19,700.15 393.94,698.76"/>
    </edge>
    <edge id=":186_4" function="internal">
        <lane id=":186_4_0" index="0" speed="13.89" length="12.24" shape="395.37,695.90 398.40,697.23 401.09,697.99 403.87,698.32 407.20,698.40"/>
    </edge>
    <edge id=":186_5" function="internal">
        <lane id=":186_5_0" index="0" speed="9.65" length="3.31" shape="395.37,695.90 398.10,697.77"/>
    </edge>
    <edge id=":186_6" function="internal">
        <lane id=":186_6_0" index="0" speed="9.65" length="10.33" shape="398.10,697.77 400.04,700.28 401.21,703.42 401.60,707.20"/>
    </edge>
    <edge id=":195_0" function="internal">
        <lane id=":195_0_0" index="0" speed="6.51" length="9.03" shape="598.40,907.20 598.05,904.75 597.00,903.00 595.25,901.95 592.80,901.60"/>
    </edge>
    <edge id=":195_1" function="internal">
        <lane id=":195_1_0" index="0" speed="13.89" length="14.40" shape="598.40,907.20 598.40,892.80"/>
    </edge>
    <edge id=":195_2" function="internal">
        <lane id=":195_2_0" index="0" speed="8.00" length="4.07" shape="598.40,907.20 598.95,903.35 599.04,903.20"/>
    </edge>
    <edge id=":195_12" function="internal">
        <lane id=":195_12_0" index="0" speed="8.00" length="10.13" shape="599.04,903.20 600.60,900.60 603.35,898.95 607.20,898.40"/>
    </edge>
    <edge id=":195_3" function="internal">
        <lane id=":195_3_0" index="0" speed="6.51" length="9.03" shape="607.20,901.60 604.75,901.95 603.00,903.00 601.95,904.75 601.60,907.20"/>
    </edge>
    <edge id=":195_4" function="internal">
        <lane id=":195_4_0" index="0" speed="13.89" length="14.40" shape="607.20,901.60 592.80,901.60"/>
    </edge>
    <edge id=":195_5" function="internal">
        <lane id=":195_5_0" index="0" speed="8.00" length="4.07" shape="607.20,901.60 603.35,901.05 603.20,900.96"/>
    </edge>
    <edge id=":195_13" function="internal">
        <lane id=":195_13_0" index="0" speed="8.00" length="10.13" shape="603.20,900.96 600.60,899.40 598.95,896.65 598.40,892.80"/>
    </edge>
    <edge id=":195_6" function="internal">
        <lane id=":195_6_0" index="0" speed="6.51" length="9.03" shape="601.60,892.80 601.95,895.25 603.00,897.00 604.75,898.05 607.20,898.40"/>
    </edge>
    <edge id=":195_7" function="internal">
        <lane id=":195_7_0" index="0" speed="13.89" length="14.40" shape="601.60,892.80 601.60,907.20"/>
    </edge>
    <edge id=":195_8" function="internal">
        <lane id=":195_8_0" index="0" speed="8.00" length="4.07" shape="601.60,892.80 601.05,896.65 600.96,896.80"/>
    </edge>
    <edge id=":195_14" function="internal">
        <lane id=":195_14_0" index="0" speed="8.00" length="10.13" shape="600.96,896.80 599.40,899.40 596.65,901.05 592.80,901.60"/>
    </edge>
    <edge id=":195_9" function="internal">
        <lane id=":195_9_0" index="0" speed="6.51" length="9.03" shape="592.80,898.40 595.25,898.05 597.00,897.00 598.05,895.25 598.40,892.80"/>
    </edge>
    <edge id=":195_10" function="internal">
        <lane id=":195_10_0" index="0" speed="13.89" length="14.40" shape="592.80,898.40 607.20,898.40"/>
    </edge>
    <edge id=":195_11" function="internal">
        <lane id=":195_11_0" index="0" speed="8.00" length="4.07" shape="592.80,898.40 596.65,898.95 596.80,899.04"/>
    </edge>
    <edge id=":195_15" function="internal">
        <lane id=":195_15_0" index="0" speed="8.00" length="10.13" shape="596.80,899.04 599.40,900.60 601.05,903.35 601.60,907.20"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.51" length="9.03" shape="198.40,1007.20 198.05,1004.75 197.00,1003.00 195.25,1001.95 192.80,1001.60"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="13.89" length="14.40" shape="198.40,1007.20 198.40,992.80"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="8.00" length="4.07" shape="198.40,1007.20 198.95,1003.35 199.04,1003.20"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" speed="8.00" length="10.13" shape="199.04,1003.20 200.60,1000.60 203.35,998.95 207.20,998.40"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="6.51" length="9.03" shape="207.20,1001.60 204.75,1001.95 203.00,1003.00 201.95,1004.75 201.60,1007.20"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="13.89" length="14.40" shape="207.20,1001.60 192.80,1001.60"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="8.00" length="4.07" shape="207.20,1001.60 203.35,1001.05 203.20,1000.96"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" speed="8.00" length="10.13" shape="203.20,1000.96 200.60,999.40 198.95,996.65 198.40,992.80"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="6.51" length="9.03" shape="201.60,992.80 201.95,995.25 203.00,997.00 204.75,998.05 207.20,998.40"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="13.89" length="14.40" shape="201.60,992.80 201.60,1007.20"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="8.00" length="4.07" shape="201.60,992.80 201.05,996.65 200.96,996.80"/>
    </edge>
    <edge id=":2_14" function="internal">
        <lane id=":2_14_0" index="0" speed="8.00" length="10.13" shape="200.96,996.80 199.40,999.40 196.65,1001.05 192.80,1001.60"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="6.51" length="9.03" shape="192.80,998.40 195.25,998.05 197.00,997.00 198.05,995.25 198.40,992.80"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" speed="13.89" length="14.40" shape="192.80,998.40 207.20,998.40"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="8.00" length="4.07" shape="192.80,998.40 196.65,998.95 196.80,999.04"/>
    </edge>
    <edge id=":2_15" function="internal">
        <lane id=":2_15_0" index="0" speed="8.00" length="10.13" shape="196.80,999.04 199.40,1000.60 201.05,1003.35 201.60,1007.20"/>
    </edge>
    <edge id=":203_0" function="internal">
        <lane id=":203_0_0" index="0" speed="13.89" length="18.93" shape="611.73,1001.60 592.80,1001.60"/>
    </edge>
    <edge id=":203_1" function="internal">
        <lane id=":203_1_0" index="0" speed="9.73" length="21.49" shape="611.73,1001.60 605.90,1000.77 601.73,998.27 599.23,994.10 598.40,988.27"/>
    </edge>
    <edge id=":203_2" function="internal">
        <lane id=":203_2_0" index="0" speed="7.42" length="19.31" shape="611.73,1001.60 605.59,1000.91 602.79,998.84 603.31,995.40 607.16,990.58"/>
    </edge>
    <edge id=":203_3" function="internal">
        <lane id=":203_3_0" index="0" speed="5.47" length="9.74" shape="609.42,992.84 607.48,995.27 607.22,997.01 608.63,998.05 611.73,998.40"/>
    </edge>
    <edge id=":203_4" function="internal">
        <lane id=":203_4_0" index="0" speed="13.89" length="19.24" shape="609.42,992.84 605.10,996.67 600.89,999.41 596.79,1001.05 592.80,1001.60"/>
    </edge>
    <edge id=":203_5" function="internal">
        <lane id=":203_5_0" index="0" speed="7.42" length="19.31" shape="609.42,992.84 604.60,996.69 601.16,997.21 599.09,994.41 598.40,988.27"/>
    </edge>
    <edge id=":203_6" function="internal">
        <lane id=":203_6_0" index="0" speed="5.47" length="9.74" shape="601.60,988.27 601.95,991.37 602.99,992.78 604.73,992.52 607.16,990.58"/>
    </edge>
    <edge id=":203_7" function="internal">
        <lane id=":203_7_0" index="0" speed="8.54" length="16.33" shape="601.60,988.27 602.23,992.70 604.13,995.87 607.30,997.77 611.73,998.40"/>
    </edge>
    <edge id=":203_8" function="internal">
        <lane id=":203_8_0" index="0" speed="8.94" length="17.99" shape="601.60,988.27 601.05,994.10 599.40,998.27 596.65,1000.77 592.80,1001.60"/>
    </edge>
    <edge id=":203_9" function="internal">
        <lane id=":203_9_0" index="0" speed="7.65" length="12.89" shape="592.80,998.40 595.25,997.77 597.00,995.87 598.05,992.70 598.40,988.27"/>
    </edge>
    <edge id=":203_10" function="internal">
        <lane id=":203_10_0" index="0" speed="13.42" length="16.74" shape="592.80,998.40 596.15,997.91 599.66,996.44 603.33,994.00 607.16,990.58"/>
    </edge>
    <edge id=":203_11" function="internal">
        <lane id=":203_11_0" index="0" speed="13.89" length="18.93" shape="592.80,998.40 611.73,998.40"/>
    </edge>
    <edge id=":209_0" function="internal">
        <lane id=":209_0_0" index="0" speed="7.65" length="12.89" shape="703.96,906.22 701.78,904.94 699.20,905.04 696.22,906.54 692.84,909.42"/>
    </edge>
    <edge id=":209_1" function="internal">
        <lane id=":209_1_0" index="0" speed="13.42" length="16.74" shape="703.96,906.22 701.25,904.20 697.73,902.76 693.40,901.89 688.27,901.60"/>
    </edge>
    <edge id=":209_2" function="internal">
        <lane id=":209_2_0" index="0" speed="13.89" length="19.24" shape="688.27,898.40 694.04,898.75 698.96,899.79 703.02,901.53 706.22,903.96"/>
    </edge>
    <edge id=":209_3" function="internal">
        <lane id=":209_3_0" index="0" speed="7.42" length="6.93" shape="688.27,898.40 694.41,899.09 695.02,899.54"/>
    </edge>
    <edge id=":209_6" function="internal">
        <lane id=":209_6_0" index="0" speed="7.42" length="12.37" shape="695.02,899.54 697.21,901.16 696.69,904.60 692.84,909.42"/>
    </edge>
    <edge id=":209_4" function="internal">
        <lane id=":209_4_0" index="0" speed="5.47" length="9.74" shape="690.58,907.16 692.52,904.73 692.78,902.99 691.37,901.95 688.27,901.60"/>
    </edge>
    <edge id=":209_5" function="internal">
        <lane id=":209_5_0" index="0" speed="8.94" length="17.99" shape="690.58,907.16 695.09,903.43 699.20,901.65 702.91,901.83 706.22,903.96"/>
    </edge>
    <edge id=":211_0" function="internal">
        <lane id=":211_0_0" index="0" speed="3.90" length="2.58" shape="598.40,703.20 598.30,702.50 598.00,702.00 597.50,701.70 596.80,701.60"/>
    </edge>
    <edge id=":211_1" function="internal">
        <lane id=":211_1_0" index="0" speed="6.08" length="7.74" shape="596.80,698.40 598.90,698.70 600.40,699.60 601.30,701.10 601.60,703.20"/>
    </edge>
    <edge id=":221_0" function="internal">
        <lane id=":221_0_0" index="0" speed="13.89" length="17.05" shape="805.33,1001.60 788.27,1001.60"/>
    </edge>
    <edge id=":221_1" function="internal">
        <lane id=":221_1_0" index="0" speed="13.73" length="3.53" shape="805.33,1001.60 802.16,1001.05 801.87,1000.92"/>
    </edge>
    <edge id=":221_6" function="internal">
        <lane id=":221_6_0" index="0" speed="13.73" length="13.98" shape="801.87,1000.92 798.64,999.41 794.78,996.67 790.58,992.84"/>
    </edge>
    <edge id=":221_2" function="internal">
        <lane id=":221_2_0" index="0" speed="12.73" length="15.02" shape="792.84,990.58 796.55,994.00 799.87,996.44 802.80,997.91 805.33,998.40"/>
    </edge>
    <edge id=":221_3" function="internal">
        <lane id=":221_3_0" index="0" speed="7.42" length="19.31" shape="792.84,990.58 796.69,995.40 797.21,998.84 794.41,1000.91 788.27,1001.60"/>
    </edge>
    <edge id=":221_4" function="internal">
        <lane id=":221_4_0" index="0" speed="5.47" length="9.74" shape="788.27,998.40 791.37,998.05 792.78,997.01 792.52,995.27 790.58,992.84"/>
    </edge>
    <edge id=":221_5" function="internal">
        <lane id=":221_5_0" index="0" speed="13.89" length="17.05" shape="788.27,998.40 805.33,998.40"/>
    </edge>
    <edge id=":225_0" function="internal">
        <lane id=":225_0_0" index="0" speed="6.51" length="9.03" shape="498.40,1007.20 498.05,1004.75 497.00,1003.00 495.25,1001.95 492.80,1001.60"/>
    </edge>
    <edge id=":225_1" function="internal">
        <lane id=":225_1_0" index="0" speed="8.00" length="14.19" shape="498.40,1007.20 498.95,1003.35 500.60,1000.60 503.35,998.95 507.20,998.40"/>
    </edge>
    <edge id=":225_2" function="internal">
        <lane id=":225_2_0" index="0" speed="6.51" length="9.03" shape="507.20,1001.60 504.75,1001.95 503.00,1003.00 501.95,1004.75 501.60,1007.20"/>
    </edge>
    <edge id=":225_3" function="internal">
        <lane id=":225_3_0" index="0" speed="13.89" length="14.40" shape="507.20,1001.60 492.80,1001.60"/>
    </edge>
    <edge id=":225_4" function="internal">
        <lane id=":225_4_0" index="0" speed="13.89" length="14.40" shape="492.80,998.40 507.20,998.40"/>
    </edge>
    <edge id=":225_5" function="internal">
        <lane id=":225_5_0" index="0" speed="8.00" length="4.07" shape="492.80,998.40 496.65,998.95 496.80,999.04"/>
    </edge>
    <edge id=":225_6" function="internal">
        <lane id=":225_6_0" index="0" speed="8.00" length="10.13" shape="496.80,999.04 499.40,1000.60 501.05,1003.35 501.60,1007.20"/>
    </edge>
    <edge id=":246_0" function="internal">
        <lane id=":246_0_0" index="0" speed="13.89" length="19.24" shape="507.20,1101.60 503.21,1101.05 499.11,1099.41 494.90,1096.67 490.58,1092.84"/>
    </edge>
    <edge id=":246_1" function="internal">
        <lane id=":246_1_0" index="0" speed="8.94" length="4.74" shape="507.20,1101.60 503.35,1100.77 502.76,1100.23"/>
    </edge>
    <edge id=":246_6" function="internal">
        <lane id=":246_6_0" index="0" speed="8.94" length="13.25" shape="502.76,1100.23 500.60,1098.27 498.95,1094.10 498.40,1088.27"/>
    </edge>
    <edge id=":246_2" function="internal">
        <lane id=":246_2_0" index="0" speed="7.65" length="12.89" shape="501.60,1088.27 501.95,1092.70 503.00,1095.87 504.75,1097.77 507.20,1098.40"/>
    </edge>
    <edge id=":246_3" function="internal">
        <lane id=":246_3_0" index="0" speed="7.42" length="19.31" shape="501.60,1088.27 500.91,1094.41 498.84,1097.21 495.40,1096.69 490.58,1092.84"/>
    </edge>
    <edge id=":246_4" function="internal">
        <lane id=":246_4_0" index="0" speed="5.47" length="9.74" shape="492.84,1090.58 495.27,1092.52 497.01,1092.78 498.05,1091.37 498.40,1088.27"/>
    </edge>
    <edge id=":246_5" function="internal">
        <lane id=":246_5_0" index="0" speed="13.40" length="16.68" shape="492.84,1090.58 495.87,1093.29 499.47,1095.81 503.34,1097.67 507.20,1098.40"/>
    </edge>
    <edge id=":248_0" function="internal">
        <lane id=":248_0_0" index="0" speed="7.65" length="12.89" shape="398.40,1011.73 398.05,1007.30 397.00,1004.13 395.25,1002.23 392.80,1001.60"/>
    </edge>
    <edge id=":248_1" function="internal">
        <lane id=":248_1_0" index="0" speed="9.73" length="21.49" shape="398.40,1011.73 399.23,1005.90 401.73,1001.73 405.90,999.23 411.73,998.40"/>
    </edge>
    <edge id=":248_2" function="internal">
        <lane id=":248_2_0" index="0" speed="7.42" length="19.31" shape="398.40,1011.73 399.09,1005.59 401.16,1002.79 404.60,1003.31 409.42,1007.16"/>
    </edge>
    <edge id=":248_3" function="internal">
        <lane id=":248_3_0" index="0" speed="5.47" length="9.74" shape="407.16,1009.42 404.73,1007.48 402.99,1007.22 401.95,1008.63 401.60,1011.73"/>
    </edge>
    <edge id=":248_4" function="internal">
        <lane id=":248_4_0" index="0" speed="13.42" length="16.74" shape="407.16,1009.42 403.33,1006.00 399.66,1003.56 396.15,1002.09 392.80,1001.60"/>
    </edge>
    <edge id=":248_5" function="internal">
        <lane id=":248_5_0" index="0" speed="7.42" length="19.31" shape="407.16,1009.42 403.31,1004.60 402.79,1001.16 405.59,999.09 411.73,998.40"/>
    </edge>
    <edge id=":248_6" function="internal">
        <lane id=":248_6_0" index="0" speed="5.47" length="9.74" shape="411.73,1001.60 408.63,1001.95 407.22,1002.99 407.48,1004.73 409.42,1007.16"/>
    </edge>
    <edge id=":248_7" function="internal">
        <lane id=":248_7_0" index="0" speed="8.54" length="16.33" shape="411.73,1001.60 407.30,1002.23 404.13,1004.13 402.23,1007.30 401.60,1011.73"/>
    </edge>
    <edge id=":248_8" function="internal">
        <lane id=":248_8_0" index="0" speed="13.89" length="18.93" shape="411.73,1001.60 392.80,1001.60"/>
    </edge>
    <edge id=":248_9" function="internal">
        <lane id=":248_9_0" index="0" speed="13.89" length="18.93" shape="392.80,998.40 411.73,998.40"/>
    </edge>
    <edge id=":248_10" function="internal">
        <lane id=":248_10_0" index="0" speed="13.89" length="19.09" shape="392.80,998.40 397.01,999.27 401.66,1001.45 406.04,1004.30 409.42,1007.16"/>
    </edge>
    <edge id=":248_11" function="internal">
        <lane id=":248_11_0" index="0" speed="8.94" length="17.99" shape="392.80,998.40 396.65,999.23 399.40,1001.73 401.05,1005.90 401.60,1011.73"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" speed="6.51" length="9.03" shape="198.40,907.20 198.05,904.75 197.00,903.00 195.25,901.95 192.80,901.60"/>
    </edge>
    <edge id=":36_1" function="internal">
        <lane id=":36_1_0" index="0" speed="13.89" length="14.40" shape="198.40,907.20 198.40,892.80"/>
    </edge>
    <edge id=":36_2" function="internal">
        <lane id=":36_2_0" index="0" speed="8.00" length="4.07" shape="198.40,907.20 198.95,903.35 199.04,903.20"/>
    </edge>
    <edge id=":36_12" function="internal">
        <lane id=":36_12_0" index="0" speed="8.00" length="10.13" shape="199.04,903.20 200.60,900.60 203.35,898.95 207.20,898.40"/>
    </edge>
    <edge id=":36_3" function="internal">
        <lane id=":36_3_0" index="0" speed="6.51" length="9.03" shape="207.20,901.60 204.75,901.95 203.00,903.00 201.95,904.75 201.60,907.20"/>
    </edge>
    <edge id=":36_4" function="internal">
        <lane id=":36_4_0" index="0" speed="13.89" length="14.40" shape="207.20,901.60 192.80,901.60"/>
    </edge>
    <edge id=":36_5" function="internal">
        <lane id=":36_5_0" index="0" speed="8.00" length="4.07" shape="207.20,901.60 203.35,901.05 203.20,900.96"/>
    </edge>
    <edge id=":36_13" function="internal">
        <lane id=":36_13_0" index="0" speed="8.00" length="10.13" shape="203.20,900.96 200.60,899.40 198.95,896.65 198.40,892.80"/>
    </edge>
    <edge id=":36_6" function="internal">
        <lane id=":36_6_0" index="0" speed="6.51" length="9.03" shape="201.60,892.80 201.95,895.25 203.00,897.00 204.75,898.05 207.20,898.40"/>
    </edge>
    <edge id=":36_7" function="internal">
        <lane id=":36_7_0" index="0" speed="13.89" length="14.40" shape="201.60,892.80 201.60,907.20"/>
    </edge>
    <edge id=":36_8" function="internal">
        <lane id=":36_8_0" index="0" speed="8.00" length="4.07" shape="201.60,892.80 201.05,896.65 200.96,896.80"/>
    </edge>
    <edge id=":36_14" function="internal">
        <lane id=":36_14_0" index="0" speed="8.00" length="10.13" shape="200.96,896.80 199.40,899.40 196.65,901.05 192.80,901.60"/>
    </edge>
    <edge id=":36_9" function="internal">
        <lane id=":36_9_0" index="0" speed="6.51" length="9.03" shape="192.80,898.40 195.25,898.05 197.00,897.00 198.05,895.25 198.40,892.80"/>
    </edge>
    <edge id=":36_10" function="internal">
        <lane id=":36_10_0" index="0" speed="13.89" length="14.40" shape="192.80,898.40 207.20,898.40"/>
    </edge>
    <edge id=":36_11" function="internal">
        <lane id=":36_11_0" index="0" speed="8.00" length="4.07" shape="192.80,898.40 196.65,898.95 196.80,899.04"/>
    </edge>
    <edge id=":36_15" function="internal">
        <lane id=":36_15_0" index="0" speed="8.00" length="10.13" shape="196.80,899.04 199.40,900.60 201.05,903.35 201.60,907.20"/>
    </edge>
    <edge id=":394_0" function="internal">
        <lane id=":394_0_0" index="0" speed="6.51" length="9.03" shape="398.40,1207.20 398.05,1204.75 397.00,1203.00 395.25,1201.95 392.80,1201.60"/>
    </edge>
    <edge id=":394_1" function="internal">
        <lane id=":394_1_0" index="0" speed="13.89" length="14.40" shape="398.40,1207.20 398.40,1192.80"/>
    </edge>
    <edge id=":394_2" function="internal">
        <lane id=":394_2_0" index="0" speed="8.00" length="4.07" shape="398.40,1207.20 398.95,1203.35 399.04,1203.20"/>
    </edge>
    <edge id=":394_12" function="internal">
        <lane id=":394_12_0" index="0" speed="8.00" length="10.13" shape="399.04,1203.20 400.60,1200.60 403.35,1198.95 407.20,1198.40"/>
    </edge>
    <edge id=":394_3" function="internal">
        <lane id=":394_3_0" index="0" speed="6.51" length="9.03" shape="407.20,1201.60 404.75,1201.95 403.00,1203.00 401.95,1204.75 401.60,1207.20"/>
    </edge>
    <edge id=":394_4" function="internal">
        <lane id=":394_4_0" index="0" speed="13.89" length="14.40" shape="407.20,1201.60 392.80,1201.60"/>
    </edge>
    <edge id=":394_5" function="internal">
        <lane id=":394_5_0" index="0" speed="8.00" length="4.07" shape="407.20,1201.60 403.35,1201.05 403.20,1200.96"/>
    </edge>
    <edge id=":394_13" function="internal">
        <lane id=":394_13_0" index="0" speed="8.00" length="10.13" shape="403.20,1200.96 400.60,1199.40 398.95,1196.65 398.40,1192.80"/>
    </edge>
    <edge id=":394_6" function="internal">
        <lane id=":394_6_0" index="0" speed="6.51" length="9.03" shape="401.60,1192.80 401.95,1195.25 403.00,1197.00 404.75,1198.05 407.20,1198.40"/>
    </edge>
    <edge id=":394_7" function="internal">
        <lane id=":394_7_0" index="0" speed="13.89" length="14.40" shape="401.60,1192.80 401.60,1207.20"/>
    </edge>
    <edge id=":394_8" function="internal">
        <lane id=":394_8_0" index="0" speed="8.00" length="4.07" shape="401.60,1192.80 401.05,1196.65 400.96,1196.80"/>
    </edge>
    <edge id=":394_14" function="internal">
        <lane id=":394_14_0" index="0" speed="8.00" length="10.13" shape="400.96,1196.80 399.40,1199.40 396.65,1201.05 392.80,1201.60"/>
    </edge>
    <edge id=":394_9" function="internal">
        <lane id=":394_9_0" index="0" speed="6.51" length="9.03" shape="392.80,1198.40 395.25,1198.05 397.00,1197.00 398.05,1195.25 398.40,1192.80"/>
    </edge>
    <edge id=":394_10" function="internal">
        <lane id=":394_10_0" index="0" speed="13.89" length="14.40" shape="392.80,1198.40 407.20,1198.40"/>
    </edge>
    <edge id=":394_11" function="internal">
        <lane id=":394_11_0" index="0" speed="8.00" length="4.07" shape="392.80,1198.40 396.65,1198.95 396.80,1199.04"/>
    </edge>
    <edge id=":394_15" function="internal">
        <lane id=":394_15_0" index="0" speed="8.00" length="10.13" shape="396.80,1199.04 399.40,1200.60 401.05,1203.35 401.60,1207.20"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="5.47" length="9.74" shape="98.40,911.73 98.05,908.63 97.01,907.22 95.27,907.48 92.84,909.42"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="13.89" length="23.14" shape="98.40,911.73 99.27,906.81 101.45,900.60 104.30,894.67 107.16,890.58"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="9.73" length="21.49" shape="98.40,911.73 99.23,905.90 101.73,901.73 105.90,899.23 111.73,898.40"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="8.54" length="16.33" shape="111.73,901.60 107.30,902.23 104.13,904.13 102.23,907.30 101.60,911.73"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="13.89" length="20.98" shape="111.73,901.60 106.40,902.09 101.47,903.56 96.95,906.00 92.84,909.42"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="7.42" length="19.31" shape="111.73,901.60 105.59,900.91 102.79,898.84 103.31,895.40 107.16,890.58"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="5.47" length="9.74" shape="109.42,892.84 107.48,895.27 107.22,897.01 108.63,898.05 111.73,898.40"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="13.89" length="20.98" shape="109.42,892.84 106.00,896.95 103.56,901.47 102.09,906.40 101.60,911.73"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" speed="13.89" length="23.45" shape="109.42,892.84 92.84,909.42"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="13.89" length="23.45" shape="90.58,907.16 107.16,890.58"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" speed="13.89" length="23.49" shape="90.58,907.16 95.18,903.33 100.24,900.59 105.76,898.95 111.73,898.40"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" speed="7.42" length="19.31" shape="90.58,907.16 95.40,903.31 98.84,902.79 100.91,905.59 101.60,911.73"/>
    </edge>
    <edge id=":402_0" function="internal">
        <lane id=":402_0_0" index="0" speed="13.89" length="15.16" shape="198.40,609.18 198.40,594.02"/>
    </edge>
    <edge id=":402_1" function="internal">
        <lane id=":402_1_0" index="0" speed="7.44" length="4.86" shape="198.40,609.18 199.06,604.36"/>
    </edge>
    <edge id=":402_6" function="internal">
        <lane id=":402_6_0" index="0" speed="7.44" length="11.54" shape="199.06,604.36 201.03,601.67 204.32,601.11 208.92,602.67"/>
    </edge>
    <edge id=":402_2" function="internal">
        <lane id=":402_2_0" index="0" speed="5.74" length="9.18" shape="207.49,605.54 204.91,604.66 203.07,604.97 201.97,606.48 201.60,609.18"/>
    </edge>
    <edge id=":402_3" function="internal">
        <lane id=":402_3_0" index="0" speed="10.24" length="15.45" shape="207.49,605.54 203.51,603.11 200.67,600.38 198.97,597.35 198.40,594.02"/>
    </edge>
    <edge id=":402_4" function="internal">
        <lane id=":402_4_0" index="0" speed="9.05" length="11.91" shape="201.60,594.02 202.06,596.43 203.43,598.68 205.72,600.76 208.92,602.67"/>
    </edge>
    <edge id=":402_5" function="internal">
        <lane id=":402_5_0" index="0" speed="13.89" length="15.16" shape="201.60,594.02 201.60,609.18"/>
    </edge>
    <edge id=":412_0" function="internal">
        <lane id=":412_0_0" index="0" speed="7.65" length="12.89" shape="198.40,1207.20 197.77,1204.75 195.87,1203.00 192.70,1201.95 188.27,1201.60"/>
    </edge>
    <edge id=":412_1" function="internal">
        <lane id=":412_1_0" index="0" speed="13.42" length="16.74" shape="198.40,1207.20 197.91,1203.85 196.44,1200.34 194.00,1196.67 190.58,1192.84"/>
    </edge>
    <edge id=":412_2" function="internal">
        <lane id=":412_2_0" index="0" speed="13.89" length="18.93" shape="198.40,1207.20 198.40,1188.27"/>
    </edge>
    <edge id=":412_3" function="internal">
        <lane id=":412_3_0" index="0" speed="8.00" length="4.07" shape="198.40,1207.20 198.95,1203.35 199.04,1203.20"/>
    </edge>
    <edge id=":412_20" function="internal">
        <lane id=":412_20_0" index="0" speed="8.00" length="10.13" shape="199.04,1203.20 200.60,1200.60 203.35,1198.95 207.20,1198.40"/>
    </edge>
    <edge id=":412_4" function="internal">
        <lane id=":412_4_0" index="0" speed="6.51" length="9.03" shape="207.20,1201.60 204.75,1201.95 203.00,1203.00 201.95,1204.75 201.60,1207.20"/>
    </edge>
    <edge id=":412_5" function="internal">
        <lane id=":412_5_0" index="0" speed="13.89" length="18.93" shape="207.20,1201.60 188.27,1201.60"/>
    </edge>
    <edge id=":412_6" function="internal">
        <lane id=":412_6_0" index="0" speed="13.89" length="3.54" shape="207.20,1201.60 203.73,1200.88"/>
    </edge>
    <edge id=":412_7" function="internal">
        <lane id=":412_7_0" index="0" speed="8.94" length="3.41" shape="207.20,1201.60 203.87,1200.88"/>
    </edge>
    <edge id=":412_21" function="internal">
        <lane id=":412_21_0" index="0" speed="13.89" length="15.54" shape="203.73,1200.88 202.99,1200.73 198.34,1198.55 193.96,1195.70 190.58,1192.84"/>
    </edge>
    <edge id=":412_22" function="internal">
        <lane id=":412_22_0" index="0" speed="8.94" length="14.58" shape="203.87,1200.88 203.35,1200.77 200.60,1198.27 198.95,1194.10 198.40,1188.27"/>
    </edge>
    <edge id=":412_8" function="internal">
        <lane id=":412_8_0" index="0" speed="7.65" length="12.89" shape="201.60,1188.27 201.95,1192.70 203.00,1195.87 204.75,1197.77 207.20,1198.40"/>
    </edge>
    <edge id=":412_9" function="internal">
        <lane id=":412_9_0" index="0" speed="13.89" length="18.93" shape="201.60,1188.27 201.60,1207.20"/>
    </edge>
    <edge id=":412_10" function="internal">
        <lane id=":412_10_0" index="0" speed="9.73" length="5.01" shape="201.60,1188.27 200.89,1193.24"/>
    </edge>
    <edge id=":412_11" function="internal">
        <lane id=":412_11_0" index="0" speed="7.42" length="6.00" shape="201.60,1188.27 200.93,1194.24"/>
    </edge>
    <edge id=":412_23" function="internal">
        <lane id=":412_23_0" index="0" speed="9.73" length="16.48" shape="200.89,1193.24 200.77,1194.10 198.27,1198.27 194.10,1200.77 188.27,1201.60"/>
    </edge>
    <edge id=":412_24" function="internal">
        <lane id=":412_24_0" index="0" speed="7.42" length="13.30" shape="200.93,1194.24 200.91,1194.41 198.84,1197.21 195.40,1196.69 190.58,1192.84"/>
    </edge>
    <edge id=":412_12" function="internal">
        <lane id=":412_12_0" index="0" speed="5.47" length="9.74" shape="192.84,1190.58 195.27,1192.52 197.01,1192.78 198.05,1191.37 198.40,1188.27"/>
    </edge>
    <edge id=":412_13" function="internal">
        <lane id=":412_13_0" index="0" speed="13.42" length="16.74" shape="192.84,1190.58 196.67,1194.00 200.34,1196.44 203.85,1197.91 207.20,1198.40"/>
    </edge>
    <edge id=":412_14" function="internal">
        <lane id=":412_14_0" index="0" speed="13.89" length="19.09" shape="192.84,1190.58 195.70,1193.96 198.55,1198.34 200.73,1202.99 201.60,1207.20"/>
    </edge>
    <edge id=":412_15" function="internal">
        <lane id=":412_15_0" index="0" speed="7.42" length="19.31" shape="192.84,1190.58 196.69,1195.40 197.21,1198.84 194.41,1200.91 188.27,1201.60"/>
    </edge>
    <edge id=":412_16" function="internal">
        <lane id=":412_16_0" index="0" speed="5.47" length="9.74" shape="188.27,1198.40 191.37,1198.05 192.78,1197.01 192.52,1195.27 190.58,1192.84"/>
    </edge>
    <edge id=":412_17" function="internal">
        <lane id=":412_17_0" index="0" speed="8.54" length="16.33" shape="188.27,1198.40 192.70,1197.77 195.87,1195.87 197.77,1192.70 198.40,1188.27"/>
    </edge>
    <edge id=":412_18" function="internal">
        <lane id=":412_18_0" index="0" speed="13.89" length="18.93" shape="188.27,1198.40 207.20,1198.40"/>
    </edge>
    <edge id=":412_19" function="internal">
        <lane id=":412_19_0" index="0" speed="8.94" length="6.18" shape="188.27,1198.40 194.10,1198.95 194.40,1199.07"/>
    </edge>
    <edge id=":412_25" function="internal">
        <lane id=":412_25_0" index="0" speed="8.94" length="11.81" shape="194.40,1199.07 198.27,1200.60 200.77,1203.35 201.60,1207.20"/>
    </edge>
    <edge id=":414_0" function="internal">
        <lane id=":414_0_0" index="0" speed="13.89" length="0.10" shape="500.00,1201.60 500.00,1201.60"/>
    </edge>
    <edge id=":414_1" function="internal">
        <lane id=":414_1_0" index="0" speed="13.89" length="0.10" shape="500.00,1198.40 500.00,1198.40"/>
    </edge>
    <edge id=":444_0" function="internal">
        <lane id=":444_0_0" index="0" speed="6.16" length="10.83" shape="401.60,1394.82 401.17,1398.00 399.86,1399.78 397.69,1400.15 394.65,1399.12"/>
    </edge>
    <edge id=":444_1" function="internal">
        <lane id=":444_1_0" index="0" speed="3.95" length="3.61" shape="396.08,1396.25 397.10,1396.60 397.82,1396.47 398.26,1395.88 398.40,1394.82"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" speed="5.47" length="9.74" shape="198.40,811.73 198.05,808.63 197.01,807.22 195.27,807.48 192.84,809.42"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" speed="13.89" length="18.93" shape="198.40,811.73 198.40,792.80"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" speed="8.71" length="6.18" shape="198.40,811.73 199.16,807.40 199.90,805.78"/>
    </edge>
    <edge id=":45_12" function="internal">
        <lane id=":45_12_0" index="0" speed="8.71" length="10.84" shape="199.90,805.78 201.15,803.07 203.97,799.73 207.20,798.40"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" speed="7.65" length="12.89" shape="207.20,801.60 204.75,802.23 203.00,804.13 201.95,807.30 201.60,811.73"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" speed="13.42" length="16.74" shape="207.20,801.60 203.85,802.09 200.34,803.56 196.67,806.00 192.84,809.42"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" speed="8.00" length="2.57" shape="207.20,801.60 204.66,801.24"/>
    </edge>
    <edge id=":45_13" function="internal">
        <lane id=":45_13_0" index="0" speed="8.00" length="11.63" shape="204.66,801.24 203.35,801.05 200.60,799.40 198.95,796.65 198.40,792.80"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" speed="6.51" length="9.03" shape="201.60,792.80 201.95,795.25 203.00,797.00 204.75,798.05 207.20,798.40"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" speed="13.89" length="18.93" shape="201.60,792.80 201.60,811.73"/>
    </edge>
    <edge id=":45_8" function="internal">
        <lane id=":45_8_0" index="0" speed="13.89" length="4.39" shape="201.60,792.80 200.85,796.44 200.58,797.05"/>
    </edge>
    <edge id=":45_14" function="internal">
        <lane id=":45_14_0" index="0" speed="13.89" length="14.68" shape="200.58,797.05 198.86,800.94 196.06,805.53 192.84,809.42"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" speed="13.40" length="16.68" shape="190.58,807.16 193.29,804.13 195.81,800.53 197.67,796.66 198.40,792.80"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" speed="13.89" length="19.24" shape="190.58,807.16 194.90,803.33 199.11,800.59 203.21,798.95 207.20,798.40"/>
    </edge>
    <edge id=":45_11" function="internal">
        <lane id=":45_11_0" index="0" speed="7.42" length="6.93" shape="190.58,807.16 195.40,803.31 196.15,803.20"/>
    </edge>
    <edge id=":45_15" function="internal">
        <lane id=":45_15_0" index="0" speed="7.42" length="12.37" shape="196.15,803.20 198.84,802.79 200.91,805.59 201.60,811.73"/>
    </edge>
    <edge id=":455_0" function="internal">
        <lane id=":455_0_0" index="0" speed="6.51" length="9.03" shape="198.40,407.20 198.05,404.75 197.00,403.00 195.25,401.95 192.80,401.60"/>
    </edge>
    <edge id=":455_1" function="internal">
        <lane id=":455_1_0" index="0" speed="13.89" length="14.40" shape="198.40,407.20 198.40,392.80"/>
    </edge>
    <edge id=":455_2" function="internal">
        <lane id=":455_2_0" index="0" speed="8.00" length="4.07" shape="198.40,407.20 198.95,403.35 199.04,403.20"/>
    </edge>
    <edge id=":455_12" function="internal">
        <lane id=":455_12_0" index="0" speed="8.00" length="10.13" shape="199.04,403.20 200.60,400.60 203.35,398.95 207.20,398.40"/>
    </edge>
    <edge id=":455_3" function="internal">
        <lane id=":455_3_0" index="0" speed="6.51" length="9.03" shape="207.20,401.60 204.75,401.95 203.00,403.00 201.95,404.75 201.60,407.20"/>
    </edge>
    <edge id=":455_4" function="internal">
        <lane id=":455_4_0" index="0" speed="13.89" length="14.40" shape="207.20,401.60 192.80,401.60"/>
    </edge>
    <edge id=":455_5" function="internal">
        <lane id=":455_5_0" index="0" speed="8.00" length="4.07" shape="207.20,401.60 203.35,401.05 203.20,400.96"/>
    </edge>
    <edge id=":455_13" function="internal">
        <lane id=":455_13_0" index="0" speed="8.00" length="10.13" shape="203.20,400.96 200.60,399.40 198.95,396.65 198.40,392.80"/>
    </edge>
    <edge id=":455_6" function="internal">
        <lane id=":455_6_0" index="0" speed="6.51" length="9.03" shape="201.60,392.80 201.95,395.25 203.00,397.00 204.75,398.05 207.20,398.40"/>
    </edge>
    <edge id=":455_7" function="internal">
        <lane id=":455_7_0" index="0" speed="13.89" length="14.40" shape="201.60,392.80 201.60,407.20"/>
    </edge>
    <edge id=":455_8" function="internal">
        <lane id=":455_8_0" index="0" speed="8.00" length="4.07" shape="201.60,392.80 201.05,396.65 200.96,396.80"/>
    </edge>
    <edge id=":455_14" function="internal">
        <lane id=":455_14_0" index="0" speed="8.00" length="10.13" shape="200.96,396.80 199.40,399.40 196.65,401.05 192.80,401.60"/>
    </edge>
    <edge id=":455_9" function="internal">
        <lane id=":455_9_0" index="0" speed="6.51" length="9.03" shape="192.80,398.40 195.25,398.05 197.00,397.00 198.05,395.25 198.40,392.80"/>
    </edge>
    <edge id=":455_10" function="internal">
        <lane id=":455_10_0" index="0" speed="13.89" length="14.40" shape="192.80,398.40 207.20,398.40"/>
    </edge>
    <edge id=":455_11" function="internal">
        <lane id=":455_11_0" index="0" speed="8.00" length="4.07" shape="192.80,398.40 196.65,398.95 196.80,399.04"/>
    </edge>
    <edge id=":455_15" function="internal">
        <lane id=":455_15_0" index="0" speed="8.00" length="10.13" shape="196.80,399.04 199.40,400.60 201.05,403.35 201.60,407.20"/>
    </edge>
    <edge id=":465_0" function="internal">
        <lane id=":465_0_0" index="0" speed="6.25" length="5.33" shape="201.05,1302.32 199.89,1301.55 199.06,1300.58 198.57,1299.40 198.40,1298.02"/>
    </edge>
    <edge id=":465_1" function="internal">
        <lane id=":465_1_0" index="0" speed="4.00" length="1.78" shape="201.60,1298.02 201.66,1298.48 201.82,1298.87 202.10,1299.20 202.48,1299.45"/>
    </edge>
    <edge id=":479_0" function="internal">
        <lane id=":479_0_0" index="0" speed="6.08" length="7.74" shape="3.20,1201.60 1.10,1201.30 -0.40,1200.40 -1.30,1198.90 -1.60,1196.80"/>
    </edge>
    <edge id=":479_1" function="internal">
        <lane id=":479_1_0" index="0" speed="3.90" length="2.58" shape="1.60,1196.80 1.70,1197.50 2.00,1198.00 2.50,1198.30 3.20,1198.40"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" speed="13.89" length="14.40" shape="407.20,901.60 392.80,901.60"/>
    </edge>
    <edge id=":51_1" function="internal">
        <lane id=":51_1_0" index="0" speed="8.00" length="4.07" shape="407.20,901.60 403.35,901.05 403.20,900.96"/>
    </edge>
    <edge id=":51_6" function="internal">
        <lane id=":51_6_0" index="0" speed="8.00" length="10.13" shape="403.20,900.96 400.60,899.40 398.95,896.65 398.40,892.80"/>
    </edge>
    <edge id=":51_2" function="internal">
        <lane id=":51_2_0" index="0" speed="6.51" length="9.03" shape="401.60,892.80 401.95,895.25 403.00,897.00 404.75,898.05 407.20,898.40"/>
    </edge>
    <edge id=":51_3" function="internal">
        <lane id=":51_3_0" index="0" speed="8.00" length="14.19" shape="401.60,892.80 401.05,896.65 399.40,899.40 396.65,901.05 392.80,901.60"/>
    </edge>
    <edge id=":51_4" function="internal">
        <lane id=":51_4_0" index="0" speed="6.51" length="9.03" shape="392.80,898.40 395.25,898.05 397.00,897.00 398.05,895.25 398.40,892.80"/>
    </edge>
    <edge id=":51_5" function="internal">
        <lane id=":51_5_0" index="0" speed="13.89" length="14.40" shape="392.80,898.40 407.20,898.40"/>
    </edge>
    <edge id=":592_0" function="internal">
        <lane id=":592_0_0" index="0" speed="5.47" length="9.74" shape="198.40,311.73 198.05,308.63 197.01,307.22 195.27,307.48 192.84,309.42"/>
    </edge>
    <edge id=":592_1" function="internal">
        <lane id=":592_1_0" index="0" speed="13.89" length="17.05" shape="198.40,311.73 198.40,294.67"/>
    </edge>
    <edge id=":592_2" function="internal">
        <lane id=":592_2_0" index="0" speed="7.42" length="6.00" shape="198.40,311.73 199.07,305.76"/>
    </edge>
    <edge id=":592_12" function="internal">
        <lane id=":592_12_0" index="0" speed="7.42" length="13.30" shape="199.07,305.76 199.09,305.59 201.16,302.79 204.60,303.31 209.42,307.16"/>
    </edge>
    <edge id=":592_3" function="internal">
        <lane id=":592_3_0" index="0" speed="5.47" length="9.74" shape="207.16,309.42 204.73,307.48 202.99,307.22 201.95,308.63 201.60,311.73"/>
    </edge>
    <edge id=":592_4" function="internal">
        <lane id=":592_4_0" index="0" speed="8.54" length="16.33" shape="207.16,309.42 203.58,306.74 200.00,305.84 196.42,306.74 192.84,309.42"/>
    </edge>
    <edge id=":592_5" function="internal">
        <lane id=":592_5_0" index="0" speed="13.73" length="3.65" shape="207.16,309.42 204.70,306.72"/>
    </edge>
    <edge id=":592_13" function="internal">
        <lane id=":592_13_0" index="0" speed="13.73" length="13.87" shape="204.70,306.72 203.33,305.22 200.59,301.36 198.95,297.84 198.40,294.67"/>
    </edge>
    <edge id=":592_6" function="internal">
        <lane id=":592_6_0" index="0" speed="12.73" length="15.02" shape="201.60,294.67 202.09,297.20 203.56,300.13 206.00,303.45 209.42,307.16"/>
    </edge>
    <edge id=":592_7" function="internal">
        <lane id=":592_7_0" index="0" speed="13.89" length="17.05" shape="201.60,294.67 201.60,311.73"/>
    </edge>
    <edge id=":592_8" function="internal">
        <lane id=":592_8_0" index="0" speed="13.73" length="3.53" shape="201.60,294.67 201.05,297.84 200.92,298.13"/>
    </edge>
    <edge id=":592_14" function="internal">
        <lane id=":592_14_0" index="0" speed="13.73" length="13.98" shape="200.92,298.13 199.41,301.36 196.67,305.22 192.84,309.42"/>
    </edge>
    <edge id=":592_9" function="internal">
        <lane id=":592_9_0" index="0" speed="12.73" length="15.02" shape="190.58,307.16 194.00,303.45 196.44,300.13 197.91,297.20 198.40,294.67"/>
    </edge>
    <edge id=":592_10" function="internal">
        <lane id=":592_10_0" index="0" speed="9.73" length="21.49" shape="190.58,307.16 195.29,303.63 200.00,302.45 204.71,303.63 209.42,307.16"/>
    </edge>
    <edge id=":592_11" function="internal">
        <lane id=":592_11_0" index="0" speed="7.42" length="9.49" shape="190.58,307.16 195.40,303.31 198.68,302.81"/>
    </edge>
    <edge id=":592_15" function="internal">
        <lane id=":592_15_0" index="0" speed="7.42" length="9.82" shape="198.68,302.81 198.84,302.79 200.91,305.59 201.60,311.73"/>
    </edge>
    <edge id=":598_0" function="internal">
        <lane id=":598_0_0" index="0" speed="13.89" length="17.05" shape="305.33,401.60 288.27,401.60"/>
    </edge>
    <edge id=":598_1" function="internal">
        <lane id=":598_1_0" index="0" speed="13.73" length="3.53" shape="305.33,401.60 302.16,401.05 301.87,400.92"/>
    </edge>
    <edge id=":598_6" function="internal">
        <lane id=":598_6_0" index="0" speed="13.73" length="13.98" shape="301.87,400.92 298.64,399.41 294.78,396.67 290.58,392.84"/>
    </edge>
    <edge id=":598_2" function="internal">
        <lane id=":598_2_0" index="0" speed="12.73" length="15.02" shape="292.84,390.58 296.55,394.00 299.87,396.44 302.80,397.91 305.33,398.40"/>
    </edge>
    <edge id=":598_3" function="internal">
        <lane id=":598_3_0" index="0" speed="7.42" length="19.31" shape="292.84,390.58 296.69,395.40 297.21,398.84 294.41,400.91 288.27,401.60"/>
    </edge>
    <edge id=":598_4" function="internal">
        <lane id=":598_4_0" index="0" speed="5.47" length="9.74" shape="288.27,398.40 291.37,398.05 292.78,397.01 292.52,395.27 290.58,392.84"/>
    </edge>
    <edge id=":598_5" function="internal">
        <lane id=":598_5_0" index="0" speed="13.89" length="17.05" shape="288.27,398.40 305.33,398.40"/>
    </edge>
    <edge id=":600_0" function="internal">
        <lane id=":600_0_0" index="0" speed="6.51" length="9.03" shape="98.40,407.20 98.05,404.75 97.00,403.00 95.25,401.95 92.80,401.60"/>
    </edge>
    <edge id=":600_1" function="internal">
        <lane id=":600_1_0" index="0" speed="13.89" length="18.93" shape="98.40,407.20 98.40,388.27"/>
    </edge>
    <edge id=":600_2" function="internal">
        <lane id=":600_2_0" index="0" speed="13.89" length="4.39" shape="98.40,407.20 98.95,403.21 99.08,402.88"/>
    </edge>
    <edge id=":600_3" function="internal">
        <lane id=":600_3_0" index="0" speed="8.71" length="2.01" shape="98.40,407.20 99.17,405.34"/>
    </edge>
    <edge id=":600_20" function="internal">
        <lane id=":600_20_0" index="0" speed="13.89" length="14.85" shape="99.08,402.88 100.59,399.11 103.33,394.90 107.16,390.58"/>
    </edge>
    <edge id=":600_21" function="internal">
        <lane id=":600_21_0" index="0" speed="8.71" length="15.01" shape="99.17,405.34 99.73,403.97 103.07,401.15 107.40,399.16 111.73,398.40"/>
    </edge>
    <edge id=":600_4" function="internal">
        <lane id=":600_4_0" index="0" speed="7.65" length="12.89" shape="111.73,401.60 107.30,401.95 104.13,403.00 102.23,404.75 101.60,407.20"/>
    </edge>
    <edge id=":600_5" function="internal">
        <lane id=":600_5_0" index="0" speed="13.89" length="18.93" shape="111.73,401.60 92.80,401.60"/>
    </edge>
    <edge id=":600_6" function="internal">
        <lane id=":600_6_0" index="0" speed="9.73" length="5.01" shape="111.73,401.60 106.76,400.89"/>
    </edge>
    <edge id=":600_7" function="internal">
        <lane id=":600_7_0" index="0" speed="7.42" length="6.00" shape="111.73,401.60 105.76,400.93"/>
    </edge>
    <edge id=":600_22" function="internal">
        <lane id=":600_22_0" index="0" speed="9.73" length="16.48" shape="106.76,400.89 105.90,400.77 101.73,398.27 99.23,394.10 98.40,388.27"/>
    </edge>
    <edge id=":600_23" function="internal">
        <lane id=":600_23_0" index="0" speed="7.42" length="13.30" shape="105.76,400.93 105.59,400.91 102.79,398.84 103.31,395.40 107.16,390.58"/>
    </edge>
    <edge id=":600_8" function="internal">
        <lane id=":600_8_0" index="0" speed="5.47" length="9.74" shape="109.42,392.84 107.48,395.27 107.22,397.01 108.63,398.05 111.73,398.40"/>
    </edge>
    <edge id=":600_9" function="internal">
        <lane id=":600_9_0" index="0" speed="13.42" length="16.74" shape="109.42,392.84 106.00,396.67 103.56,400.34 102.09,403.85 101.60,407.20"/>
    </edge>
    <edge id=":600_10" function="internal">
        <lane id=":600_10_0" index="0" speed="13.89" length="19.24" shape="109.42,392.84 105.10,396.67 100.89,399.41 96.79,401.05 92.80,401.60"/>
    </edge>
    <edge id=":600_11" function="internal">
        <lane id=":600_11_0" index="0" speed="7.42" length="19.31" shape="109.42,392.84 104.60,396.69 101.16,397.21 99.09,394.41 98.40,388.27"/>
    </edge>
    <edge id=":600_12" function="internal">
        <lane id=":600_12_0" index="0" speed="5.47" length="9.74" shape="101.60,388.27 101.95,391.37 102.99,392.78 104.73,392.52 107.16,390.58"/>
    </edge>
    <edge id=":600_13" function="internal">
        <lane id=":600_13_0" index="0" speed="8.54" length="16.33" shape="101.60,388.27 102.23,392.70 104.13,395.87 107.30,397.77 111.73,398.40"/>
    </edge>
    <edge id=":600_14" function="internal">
        <lane id=":600_14_0" index="0" speed="13.89" length="18.93" shape="101.60,388.27 101.60,407.20"/>
    </edge>
    <edge id=":600_15" function="internal">
        <lane id=":600_15_0" index="0" speed="8.71" length="6.18" shape="101.60,388.27 100.84,392.60 100.10,394.22"/>
    </edge>
    <edge id=":600_24" function="internal">
        <lane id=":600_24_0" index="0" speed="8.71" length="10.84" shape="100.10,394.22 98.85,396.93 96.03,400.27 92.80,401.60"/>
    </edge>
    <edge id=":600_16" function="internal">
        <lane id=":600_16_0" index="0" speed="7.65" length="12.89" shape="92.80,398.40 95.25,397.77 97.00,395.87 98.05,392.70 98.40,388.27"/>
    </edge>
    <edge id=":600_17" function="internal">
        <lane id=":600_17_0" index="0" speed="13.42" length="16.74" shape="92.80,398.40 96.15,397.91 99.66,396.44 103.33,394.00 107.16,390.58"/>
    </edge>
    <edge id=":600_18" function="internal">
        <lane id=":600_18_0" index="0" speed="13.89" length="18.93" shape="92.80,398.40 111.73,398.40"/>
    </edge>
    <edge id=":600_19" function="internal">
        <lane id=":600_19_0" index="0" speed="8.00" length="4.07" shape="92.80,398.40 96.65,398.95 96.80,399.04"/>
    </edge>
    <edge id=":600_25" function="internal">
        <lane id=":600_25_0" index="0" speed="8.00" length="10.13" shape="96.80,399.04 99.40,400.60 101.05,403.35 101.60,407.20"/>
    </edge>
    <edge id=":717_0" function="internal">
        <lane id=":717_0_0" index="0" speed="5.47" length="9.74" shape="198.40,111.73 198.05,108.63 197.01,107.22 195.27,107.48 192.84,109.42"/>
    </edge>
    <edge id=":717_1" function="internal">
        <lane id=":717_1_0" index="0" speed="13.89" length="17.05" shape="198.40,111.73 198.40,94.67"/>
    </edge>
    <edge id=":717_2" function="internal">
        <lane id=":717_2_0" index="0" speed="13.89" length="17.05" shape="201.60,94.67 201.60,111.73"/>
    </edge>
    <edge id=":717_3" function="internal">
        <lane id=":717_3_0" index="0" speed="13.73" length="3.53" shape="201.60,94.67 201.05,97.84 200.92,98.13"/>
    </edge>
    <edge id=":717_6" function="internal">
        <lane id=":717_6_0" index="0" speed="13.73" length="13.98" shape="200.92,98.13 199.41,101.36 196.67,105.22 192.84,109.42"/>
    </edge>
    <edge id=":717_4" function="internal">
        <lane id=":717_4_0" index="0" speed="12.73" length="15.02" shape="190.58,107.16 194.00,103.45 196.44,100.13 197.91,97.20 198.40,94.67"/>
    </edge>
    <edge id=":717_5" function="internal">
        <lane id=":717_5_0" index="0" speed="7.42" length="19.31" shape="190.58,107.16 195.40,103.31 198.84,102.79 200.91,105.59 201.60,111.73"/>
    </edge>
    <edge id=":723_0" function="internal">
        <lane id=":723_0_0" index="0" speed="13.89" length="14.40" shape="507.20,401.60 492.80,401.60"/>
    </edge>
    <edge id=":723_1" function="internal">
        <lane id=":723_1_0" index="0" speed="8.00" length="4.07" shape="507.20,401.60 503.35,401.05 503.20,400.96"/>
    </edge>
    <edge id=":723_6" function="internal">
        <lane id=":723_6_0" index="0" speed="8.00" length="10.13" shape="503.20,400.96 500.60,399.40 498.95,396.65 498.40,392.80"/>
    </edge>
    <edge id=":723_2" function="internal">
        <lane id=":723_2_0" index="0" speed="6.51" length="9.03" shape="501.60,392.80 501.95,395.25 503.00,397.00 504.75,398.05 507.20,398.40"/>
    </edge>
    <edge id=":723_3" function="internal">
        <lane id=":723_3_0" index="0" speed="8.00" length="14.19" shape="501.60,392.80 501.05,396.65 499.40,399.40 496.65,401.05 492.80,401.60"/>
    </edge>
    <edge id=":723_4" function="internal">
        <lane id=":723_4_0" index="0" speed="6.51" length="9.03" shape="492.80,398.40 495.25,398.05 497.00,397.00 498.05,395.25 498.40,392.80"/>
    </edge>
    <edge id=":723_5" function="internal">
        <lane id=":723_5_0" index="0" speed="13.89" length="14.40" shape="492.80,398.40 507.20,398.40"/>
    </edge>
    <edge id=":727_0" function="internal">
        <lane id=":727_0_0" index="0" speed="6.63" length="3.77" shape="98.40,201.33 98.49,200.37 98.75,199.48 99.19,198.67 99.81,197.93"/>
    </edge>
    <edge id=":727_1" function="internal">
        <lane id=":727_1_0" index="0" speed="4.20" length="1.26" shape="102.07,200.19 101.86,200.44 101.72,200.71 101.63,201.01 101.60,201.33"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="6.63" length="3.77" shape="99.81,1102.07 99.19,1101.33 98.75,1100.52 98.49,1099.63 98.40,1098.67"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" speed="4.15" length="1.22" shape="101.60,1098.67 102.07,1099.81"/>
    </edge>

    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" speed="13.89" length="81.07" shape="11.73,998.40 92.80,998.40"/>
    </edge>
    <edge id="-13" from="10" to="4" priority="-1">
        <lane id="-13_0" index="0" speed="13.89" length="117.97" shape="7.16,990.58 90.58,907.16"/>
    </edge>
    <edge id="-178" from="177" to="51" priority="-1">
        <lane id="-178_0" index="0" speed="13.89" length="85.60" shape="401.60,807.20 401.60,892.80"/>
    </edge>
    <edge id="-184" from="177" to="45" priority="-1">
        <lane id="-184_0" index="0" speed="13.89" length="185.60" shape="392.80,801.60 207.20,801.60"/>
    </edge>
    <edge id="-187" from="186" to="177" priority="-1">
        <lane id="-187_0" index="0" speed="13.89" length="85.60" shape="401.60,707.20 401.60,792.80"/>
    </edge>
    <edge id="-196" from="195" to="51" priority="-1">
        <lane id="-196_0" index="0" speed="13.89" length="185.60" shape="592.80,901.60 407.20,901.60"/>
    </edge>
    <edge id="-204" from="203" to="195" priority="-1">
        <lane id="-204_0" index="0" speed="13.89" length="81.07" shape="598.40,988.27 598.40,907.20"/>
    </edge>
    <edge id="-210" from="209" to="195" priority="-1">
        <lane id="-210_0" index="0" speed="13.89" length="81.07" shape="688.27,901.60 607.20,901.60"/>
    </edge>
    <edge id="-212" from="211" to="195" priority="-1">
        <lane id="-212_0" index="0" speed="13.89" length="189.60" shape="601.60,703.20 601.60,892.80"/>
    </edge>
    <edge id="-218" from="211" to="186" priority="-1">
        <lane id="-218_0" index="0" speed="13.89" length="189.60" shape="596.80,701.60 407.20,701.60"/>
    </edge>
    <edge id="-220" from="209" to="203" priority="-1">
        <lane id="-220_0" index="0" speed="13.89" length="117.97" shape="692.84,909.42 609.42,992.84"/>
    </edge>
    <edge id="-222" from="221" to="203" priority="-1">
        <lane id="-222_0" index="0" speed="13.89" length="176.55" shape="788.27,1001.60 611.73,1001.60"/>
    </edge>
    <edge id="-226" from="225" to="203" priority="-1">
        <lane id="-226_0" index="0" speed="13.89" length="85.60" shape="507.20,998.40 592.80,998.40"/>
    </edge>
    <edge id="-235" from="209" to="221" priority="-1">
        <lane id="-235_0" index="0" speed="13.89" length="122.50" shape="706.22,903.96 792.84,990.58"/>
    </edge>
    <edge id="-239" from="238" to="221" priority="-1">
        <lane id="-239_0" index="0" speed="13.89" length="94.67" shape="900.00,1001.60 805.33,1001.60"/>
    </edge>
    <edge id="-247" from="246" to="225" priority="-1">
        <lane id="-247_0" index="0" speed="13.89" length="81.07" shape="498.40,1088.27 498.40,1007.20"/>
    </edge>
    <edge id="-249" from="248" to="225" priority="-1">
        <lane id="-249_0" index="0" speed="13.89" length="81.07" shape="411.73,998.40 492.80,998.40"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="13.89" length="85.60" shape="192.80,1001.60 107.20,1001.60"/>
    </edge>
    <edge id="-356" from="248" to="2" priority="-1">
        <lane id="-356_0" index="0" speed="13.89" length="185.60" shape="392.80,1001.60 207.20,1001.60"/>
    </edge>
    <edge id="-361" from="248" to="246" priority="-1">
        <lane id="-361_0" index="0" speed="13.89" length="117.97" shape="409.42,1007.16 492.84,1090.58"/>
    </edge>
    <edge id="-37" from="36" to="4" priority="-1">
        <lane id="-37_0" index="0" speed="13.89" length="81.07" shape="192.80,901.60 111.73,901.60"/>
    </edge>
    <edge id="-373" from="372" to="246" priority="-1">
        <lane id="-373_0" index="0" speed="13.89" length="192.80" shape="700.00,1101.60 507.20,1101.60"/>
    </edge>
    <edge id="-395" from="394" to="248" priority="-1">
        <lane id="-395_0" index="0" speed="13.89" length="181.07" shape="398.40,1192.80 398.40,1011.73"/>
    </edge>
    <edge id="-403" from="402" to="45" priority="-1">
        <lane id="-403_0" index="0" speed="13.89" length="183.62" shape="201.60,609.18 201.60,792.80"/>
    </edge>
    <edge id="-405" from="402" to="186" priority="-1">
        <lane id="-405_0" index="0" speed="13.89" length="208.45" shape="208.92,602.67 395.37,695.90"/>
    </edge>
    <edge id="-41" from="36" to="2" priority="-1">
        <lane id="-41_0" index="0" speed="13.89" length="85.60" shape="201.60,907.20 201.60,992.80"/>
    </edge>
    <edge id="-413" from="412" to="394" priority="-1">
        <lane id="-413_0" index="0" speed="13.89" length="185.60" shape="207.20,1198.40 392.80,1198.40"/>
    </edge>
    <edge id="-415" from="414" to="394" priority="-1">
        <lane id="-415_0" index="0" speed="13.89" length="92.80" shape="500.00,1201.60 407.20,1201.60"/>
    </edge>
    <edge id="-445" from="444" to="394" priority="-1">
        <lane id="-445_0" index="0" speed="13.89" length="187.62" shape="398.40,1394.82 398.40,1207.20"/>
    </edge>
    <edge id="-451" from="412" to="2" priority="-1">
        <lane id="-451_0" index="0" speed="13.89" length="181.07" shape="198.40,1188.27 198.40,1007.20"/>
    </edge>
    <edge id="-456" from="455" to="402" priority="-1">
        <lane id="-456_0" index="0" speed="13.89" length="186.82" shape="201.60,407.20 201.60,594.02"/>
    </edge>
    <edge id="-457" from="4" to="45" priority="-1">
        <lane id="-457_0" index="0" speed="13.89" length="117.97" shape="107.16,890.58 190.58,807.16"/>
    </edge>
    <edge id="-46" from="45" to="36" priority="-1">
        <lane id="-46_0" index="0" speed="13.89" length="81.07" shape="201.60,811.73 201.60,892.80"/>
    </edge>
    <edge id="-460" from="8" to="412" priority="-1">
        <lane id="-460_0" index="0" speed="13.89" length="128.37" shape="102.07,1099.81 192.84,1190.58"/>
    </edge>
    <edge id="-466" from="465" to="412" priority="-1">
        <lane id="-466_0" index="0" speed="13.89" length="90.82" shape="198.40,1298.02 198.40,1207.20"/>
    </edge>
    <edge id="-480" from="479" to="412" priority="-1">
        <lane id="-480_0" index="0" speed="13.89" length="185.07" shape="3.20,1198.40 188.27,1198.40"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" speed="13.89" length="81.07" shape="101.60,911.73 101.60,992.80"/>
    </edge>
    <edge id="-52" from="51" to="36" priority="-1">
        <lane id="-52_0" index="0" speed="13.89" length="185.60" shape="392.80,901.60 207.20,901.60"/>
    </edge>
    <edge id="-583" from="465" to="444" priority="-1">
        <lane id="-583_0" index="0" speed="13.89" length="216.45" shape="202.48,1299.45 396.08,1396.25"/>
    </edge>
    <edge id="-589" from="479" to="10" priority="-1">
        <lane id="-589_0" index="0" speed="13.89" length="189.60" shape="-1.60,1196.80 -1.60,1007.20"/>
    </edge>
    <edge id="-593" from="592" to="455" priority="-1">
        <lane id="-593_0" index="0" speed="13.89" length="81.07" shape="201.60,311.73 201.60,392.80"/>
    </edge>
    <edge id="-599" from="598" to="455" priority="-1">
        <lane id="-599_0" index="0" speed="13.89" length="81.07" shape="288.27,401.60 207.20,401.60"/>
    </edge>
    <edge id="-601" from="600" to="455" priority="-1">
        <lane id="-601_0" index="0" speed="13.89" length="81.07" shape="111.73,398.40 192.80,398.40"/>
    </edge>
    <edge id="-715" from="598" to="592" priority="-1">
        <lane id="-715_0" index="0" speed="13.89" length="117.97" shape="290.58,392.84 207.16,309.42"/>
    </edge>
    <edge id="-716" from="600" to="592" priority="-1">
        <lane id="-716_0" index="0" speed="13.89" length="117.97" shape="107.16,390.58 190.58,307.16"/>
    </edge>
    <edge id="-718" from="717" to="592" priority="-1">
        <lane id="-718_0" index="0" speed="13.89" length="182.95" shape="201.60,111.73 201.60,294.67"/>
    </edge>
    <edge id="-724" from="723" to="598" priority="-1">
        <lane id="-724_0" index="0" speed="13.89" length="187.47" shape="492.80,401.60 305.33,401.60"/>
    </edge>
    <edge id="-726" from="725" to="600" priority="-1">
        <lane id="-726_0" index="0" speed="13.89" length="192.80" shape="98.40,600.00 98.40,407.20"/>
    </edge>
    <edge id="-728" from="727" to="600" priority="-1">
        <lane id="-728_0" index="0" speed="13.89" length="186.95" shape="101.60,201.33 101.60,388.27"/>
    </edge>
    <edge id="-748" from="747" to="600" priority="-1">
        <lane id="-748_0" index="0" speed="13.89" length="92.80" shape="0.00,398.40 92.80,398.40"/>
    </edge>
    <edge id="-859" from="858" to="414" priority="-1">
        <lane id="-859_0" index="0" speed="13.89" length="100.00" shape="600.00,1201.60 500.00,1201.60"/>
    </edge>
    <edge id="-868" from="727" to="717" priority="-1">
        <lane id="-868_0" index="0" speed="13.89" length="128.37" shape="99.81,197.93 190.58,107.16"/>
    </edge>
    <edge id="-872" from="871" to="717" priority="-1">
        <lane id="-872_0" index="0" speed="13.89" length="94.67" shape="201.60,0.00 201.60,94.67"/>
    </edge>
    <edge id="-876" from="875" to="723" priority="-1">
        <lane id="-876_0" index="0" speed="13.89" length="192.80" shape="501.60,200.00 501.60,392.80"/>
    </edge>
    <edge id="-878" from="877" to="723" priority="-1">
        <lane id="-878_0" index="0" speed="13.89" length="92.80" shape="600.00,401.60 507.20,401.60"/>
    </edge>
    <edge id="-9" from="8" to="1" priority="-1">
        <lane id="-9_0" index="0" speed="13.89" length="91.47" shape="98.40,1098.67 98.40,1007.20"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" speed="13.89" length="81.07" shape="92.80,1001.60 11.73,1001.60"/>
    </edge>
    <edge id="13" from="4" to="10" priority="-1">
        <lane id="13_0" index="0" speed="13.89" length="117.97" shape="92.84,909.42 9.42,992.84"/>
    </edge>
    <edge id="178" from="51" to="177" priority="-1">
        <lane id="178_0" index="0" speed="13.89" length="85.60" shape="398.40,892.80 398.40,807.20"/>
    </edge>
    <edge id="184" from="45" to="177" priority="-1">
        <lane id="184_0" index="0" speed="13.89" length="185.60" shape="207.20,798.40 392.80,798.40"/>
    </edge>
    <edge id="187" from="177" to="186" priority="-1">
        <lane id="187_0" index="0" speed="13.89" length="85.60" shape="398.40,792.80 398.40,707.20"/>
    </edge>
    <edge id="196" from="51" to="195" priority="-1">
        <lane id="196_0" index="0" speed="13.89" length="185.60" shape="407.20,898.40 592.80,898.40"/>
    </edge>
    <edge id="204" from="195" to="203" priority="-1">
        <lane id="204_0" index="0" speed="13.89" length="81.07" shape="601.60,907.20 601.60,988.27"/>
    </edge>
    <edge id="210" from="195" to="209" priority="-1">
        <lane id="210_0" index="0" speed="13.89" length="81.07" shape="607.20,898.40 688.27,898.40"/>
    </edge>
    <edge id="212" from="195" to="211" priority="-1">
        <lane id="212_0" index="0" speed="13.89" length="189.60" shape="598.40,892.80 598.40,703.20"/>
    </edge>
    <edge id="218" from="186" to="211" priority="-1">
        <lane id="218_0" index="0" speed="13.89" length="189.60" shape="407.20,698.40 596.80,698.40"/>
    </edge>
    <edge id="220" from="203" to="209" priority="-1">
        <lane id="220_0" index="0" speed="13.89" length="117.97" shape="607.16,990.58 690.58,907.16"/>
    </edge>
    <edge id="222" from="203" to="221" priority="-1">
        <lane id="222_0" index="0" speed="13.89" length="176.55" shape="611.73,998.40 788.27,998.40"/>
    </edge>
    <edge id="226" from="203" to="225" priority="-1">
        <lane id="226_0" index="0" speed="13.89" length="85.60" shape="592.80,1001.60 507.20,1001.60"/>
    </edge>
    <edge id="235" from="221" to="209" priority="-1">
        <lane id="235_0" index="0" speed="13.89" length="122.50" shape="790.58,992.84 703.96,906.22"/>
    </edge>
    <edge id="239" from="221" to="238" priority="-1">
        <lane id="239_0" index="0" speed="13.89" length="94.67" shape="805.33,998.40 900.00,998.40"/>
    </edge>
    <edge id="247" from="225" to="246" priority="-1">
        <lane id="247_0" index="0" speed="13.89" length="81.07" shape="501.60,1007.20 501.60,1088.27"/>
    </edge>
    <edge id="249" from="225" to="248" priority="-1">
        <lane id="249_0" index="0" speed="13.89" length="81.07" shape="492.80,1001.60 411.73,1001.60"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="13.89" length="85.60" shape="107.20,998.40 192.80,998.40"/>
    </edge>
    <edge id="356" from="2" to="248" priority="-1">
        <lane id="356_0" index="0" speed="13.89" length="185.60" shape="207.20,998.40 392.80,998.40"/>
    </edge>
    <edge id="361" from="246" to="248" priority="-1">
        <lane id="361_0" index="0" speed="13.89" length="117.97" shape="490.58,1092.84 407.16,1009.42"/>
    </edge>
    <edge id="37" from="4" to="36" priority="-1">
        <lane id="37_0" index="0" speed="13.89" length="81.07" shape="111.73,898.40 192.80,898.40"/>
    </edge>
    <edge id="373" from="246" to="372" priority="-1">
        <lane id="373_0" index="0" speed="13.89" length="192.80" shape="507.20,1098.40 700.00,1098.40"/>
    </edge>
    <edge id="395" from="248" to="394" priority="-1">
        <lane id="395_0" index="0" speed="13.89" length="181.07" shape="401.60,1011.73 401.60,1192.80"/>
    </edge>
    <edge id="403" from="45" to="402" priority="-1">
        <lane id="403_0" index="0" speed="13.89" length="183.62" shape="198.40,792.80 198.40,609.18"/>
    </edge>
    <edge id="405" from="186" to="402" priority="-1">
        <lane id="405_0" index="0" speed="13.89" length="208.45" shape="393.94,698.76 207.49,605.54"/>
    </edge>
    <edge id="41" from="2" to="36" priority="-1">
        <lane id="41_0" index="0" speed="13.89" length="85.60" shape="198.40,992.80 198.40,907.20"/>
    </edge>
    <edge id="413" from="394" to="412" priority="-1">
        <lane id="413_0" index="0" speed="13.89" length="185.60" shape="392.80,1201.60 207.20,1201.60"/>
    </edge>
    <edge id="415" from="394" to="414" priority="-1">
        <lane id="415_0" index="0" speed="13.89" length="92.80" shape="407.20,1198.40 500.00,1198.40"/>
    </edge>
    <edge id="445" from="394" to="444" priority="-1">
        <lane id="445_0" index="0" speed="13.89" length="187.62" shape="401.60,1207.20 401.60,1394.82"/>
    </edge>
    <edge id="451" from="2" to="412" priority="-1">
        <lane id="451_0" index="0" speed="13.89" length="181.07" shape="201.60,1007.20 201.60,1188.27"/>
    </edge>
    <edge id="456" from="402" to="455" priority="-1">
        <lane id="456_0" index="0" speed="13.89" length="186.82" shape="198.40,594.02 198.40,407.20"/>
    </edge>
    <edge id="457" from="45" to="4" priority="-1">
        <lane id="457_0" index="0" speed="13.89" length="117.97" shape="192.84,809.42 109.42,892.84"/>
    </edge>
    <edge id="46" from="36" to="45" priority="-1">
        <lane id="46_0" index="0" speed="13.89" length="81.07" shape="198.40,892.80 198.40,811.73"/>
    </edge>
    <edge id="460" from="412" to="8" priority="-1">
        <lane id="460_0" index="0" speed="13.89" length="128.37" shape="190.58,1192.84 99.81,1102.07"/>
    </edge>
    <edge id="466" from="412" to="465" priority="-1">
        <lane id="466_0" index="0" speed="13.89" length="90.82" shape="201.60,1207.20 201.60,1298.02"/>
    </edge>
    <edge id="480" from="412" to="479" priority="-1">
        <lane id="480_0" index="0" speed="13.89" length="185.07" shape="188.27,1201.60 3.20,1201.60"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" speed="13.89" length="81.07" shape="98.40,992.80 98.40,911.73"/>
    </edge>
    <edge id="52" from="36" to="51" priority="-1">
        <lane id="52_0" index="0" speed="13.89" length="185.60" shape="207.20,898.40 392.80,898.40"/>
    </edge>
    <edge id="583" from="444" to="465" priority="-1">
        <lane id="583_0" index="0" speed="13.89" length="216.45" shape="394.65,1399.12 201.05,1302.32"/>
    </edge>
    <edge id="589" from="10" to="479" priority="-1">
        <lane id="589_0" index="0" speed="13.89" length="189.60" shape="1.60,1007.20 1.60,1196.80"/>
    </edge>
    <edge id="593" from="455" to="592" priority="-1">
        <lane id="593_0" index="0" speed="13.89" length="81.07" shape="198.40,392.80 198.40,311.73"/>
    </edge>
    <edge id="599" from="455" to="598" priority="-1">
        <lane id="599_0" index="0" speed="13.89" length="81.07" shape="207.20,398.40 288.27,398.40"/>
    </edge>
    <edge id="601" from="455" to="600" priority="-1">
        <lane id="601_0" index="0" speed="13.89" length="81.07" shape="192.80,401.60 111.73,401.60"/>
    </edge>
    <edge id="715" from="592" to="598" priority="-1">
        <lane id="715_0" index="0" speed="13.89" length="117.97" shape="209.42,307.16 292.84,390.58"/>
    </edge>
    <edge id="716" from="592" to="600" priority="-1">
        <lane id="716_0" index="0" speed="13.89" length="117.97" shape="192.84,309.42 109.42,392.84"/>
    </edge>
    <edge id="718" from="592" to="717" priority="-1">
        <lane id="718_0" index="0" speed="13.89" length="182.95" shape="198.40,294.67 198.40,111.73"/>
    </edge>
    <edge id="724" from="598" to="723" priority="-1">
        <lane id="724_0" index="0" speed="13.89" length="187.47" shape="305.33,398.40 492.80,398.40"/>
    </edge>
    <edge id="726" from="600" to="725" priority="-1">
        <lane id="726_0" index="0" speed="13.89" length="192.80" shape="101.60,407.20 101.60,600.00"/>
    </edge>
    <edge id="728" from="600" to="727" priority="-1">
        <lane id="728_0" index="0" speed="13.89" length="186.95" shape="98.40,388.27 98.40,201.33"/>
    </edge>
    <edge id="748" from="600" to="747" priority="-1">
        <lane id="748_0" index="0" speed="13.89" length="92.80" shape="92.80,401.60 0.00,401.60"/>
    </edge>
    <edge id="859" from="414" to="858" priority="-1">
        <lane id="859_0" index="0" speed="13.89" length="100.00" shape="500.00,1198.40 600.00,1198.40"/>
    </edge>
    <edge id="868" from="717" to="727" priority="-1">
        <lane id="868_0" index="0" speed="13.89" length="128.37" shape="192.84,109.42 102.07,200.19"/>
    </edge>
    <edge id="872" from="717" to="871" priority="-1">
        <lane id="872_0" index="0" speed="13.89" length="94.67" shape="198.40,94.67 198.40,0.00"/>
    </edge>
    <edge id="876" from="723" to="875" priority="-1">
        <lane id="876_0" index="0" speed="13.89" length="192.80" shape="498.40,392.80 498.40,200.00"/>
    </edge>
    <edge id="878" from="723" to="877" priority="-1">
        <lane id="878_0" index="0" speed="13.89" length="92.80" shape="507.20,398.40 600.00,398.40"/>
    </edge>
    <edge id="9" from="1" to="8" priority="-1">
        <lane id="9_0" index="0" speed="13.89" length="91.47" shape="101.60,1007.20 101.60,1098.67"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="177" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrr"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="186" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGGGg"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="195" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="203" type="static" programID="0" offset="0">
        <phase duration="18" state="GrrrrrrrrGGG"/>
        <phase duration="3"  state="yrrrrrrrrGyy"/>
        <phase duration="20" state="rrrrrrGGGGrr"/>
        <phase duration="3"  state="rrrrrryyyyrr"/>
        <phase duration="20" state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyGrrrrrrrr"/>
        <phase duration="20" state="rrrGGGGrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="209" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrr"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="221" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="225" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGGGg"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="246" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="248" type="static" programID="0" offset="0">
        <phase duration="18" state="GrrrrrrrrGGG"/>
        <phase duration="3"  state="yrrrrrrrryyy"/>
        <phase duration="20" state="rrrGGGGrrrrr"/>
        <phase duration="3"  state="rrryyyGrrrrr"/>
        <phase duration="20" state="rrrrrrGGGGrr"/>
        <phase duration="3"  state="rrrrrryyyyrr"/>
        <phase duration="20" state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="Gyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="36" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="394" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="18" state="rrrrrrGGGGrr"/>
        <phase duration="3"  state="rrrrrryyyyrr"/>
        <phase duration="20" state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="Gyyyrrrrrrrr"/>
        <phase duration="20" state="GrrrrrrrrGGG"/>
        <phase duration="3"  state="yrrrrrrrryyy"/>
        <phase duration="20" state="rrrGGGGrrrrr"/>
        <phase duration="3"  state="rrryyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="402" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="412" type="static" programID="0" offset="0">
        <phase duration="27" state="GGGgrrrrGGggrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="27" state="rrrrGGggrrrrrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrGyyy"/>
        <phase duration="27" state="rrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="455" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="51" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="592" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="598" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="600" type="static" programID="0" offset="0">
        <phase duration="27" state="GGggrrrrrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrryyyyrrrr"/>
        <phase duration="27" state="rrrrGGggrrrrrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrryyyy"/>
        <phase duration="27" state="rrrrrrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="717" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrr"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="723" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="100.00" y="1000.00" incLanes="-9_0 -3_0 -5_0 -11_0" intLanes=":1_0_0 :1_1_0 :1_12_0 :1_3_0 :1_4_0 :1_13_0 :1_6_0 :1_7_0 :1_14_0 :1_9_0 :1_10_0 :1_15_0" shape="96.80,1007.20 103.20,1007.20 103.64,1004.98 104.20,1004.20 104.98,1003.64 105.98,1003.31 107.20,1003.20 107.20,996.80 104.98,996.36 104.20,995.80 103.64,995.02 103.31,994.02 103.20,992.80 96.80,992.80 96.36,995.02 95.80,995.80 95.02,996.36 94.02,996.69 92.80,996.80 92.80,1003.20 95.02,1003.64 95.80,1004.20 96.36,1004.98 96.69,1005.98">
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
    <junction id="10" type="traffic_light" x="0.00" y="1000.00" incLanes="-589_0 11_0 13_0" intLanes=":10_0_0 :10_6_0 :10_2_0 :10_3_0 :10_4_0 :10_5_0" shape="-3.20,1007.20 3.20,1007.20 4.15,1004.98 5.33,1004.20 6.99,1003.64 9.12,1003.31 11.73,1003.20 11.73,996.80 9.82,996.49 9.43,996.09 9.43,995.54 9.80,994.84 10.55,993.97 6.03,989.45 3.21,992.50 0.90,995.52 -0.89,998.50 -2.17,1001.44 -2.94,1004.34">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="177" type="traffic_light" x="400.00" y="800.00" incLanes="178_0 -187_0 184_0" intLanes=":177_0_0 :177_1_0 :177_2_0 :177_6_0 :177_4_0 :177_5_0" shape="396.80,807.20 403.20,807.20 403.20,792.80 396.80,792.80 396.36,795.02 395.80,795.80 395.02,796.36 394.02,796.69 392.80,796.80 392.80,803.20 395.02,803.64 395.80,804.20 396.36,804.98 396.69,805.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="186" type="traffic_light" x="400.00" y="700.00" incLanes="187_0 -218_0 -405_0" intLanes=":186_0_0 :186_1_0 :186_2_0 :186_3_0 :186_4_0 :186_6_0" shape="396.80,707.20 403.20,707.20 403.64,704.98 404.20,704.20 404.98,703.64 405.98,703.31 407.20,703.20 407.20,696.80 404.76,696.80 402.92,696.76 401.42,696.58 399.96,696.20 398.28,695.52 396.08,694.46 393.22,700.19 395.21,701.76 395.91,702.84 396.40,704.10 396.70,705.55">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="195" type="traffic_light" x="600.00" y="900.00" incLanes="-204_0 -210_0 -212_0 196_0" intLanes=":195_0_0 :195_1_0 :195_12_0 :195_3_0 :195_4_0 :195_13_0 :195_6_0 :195_7_0 :195_14_0 :195_9_0 :195_10_0 :195_15_0" shape="596.80,907.20 603.20,907.20 603.64,904.98 604.20,904.20 604.98,903.64 605.98,903.31 607.20,903.20 607.20,896.80 604.98,896.36 604.20,895.80 603.64,895.02 603.31,894.02 603.20,892.80 596.80,892.80 596.36,895.02 595.80,895.80 595.02,896.36 594.02,896.69 592.80,896.80 592.80,903.20 595.02,903.64 595.80,904.20 596.36,904.98 596.69,905.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="2" type="traffic_light" x="200.00" y="1000.00" incLanes="-451_0 -356_0 -41_0 3_0" intLanes=":2_0_0 :2_1_0 :2_12_0 :2_3_0 :2_4_0 :2_13_0 :2_6_0 :2_7_0 :2_14_0 :2_9_0 :2_10_0 :2_15_0" shape="196.80,1007.20 203.20,1007.20 203.64,1004.98 204.20,1004.20 204.98,1003.64 205.98,1003.31 207.20,1003.20 207.20,996.80 204.98,996.36 204.20,995.80 203.64,995.02 203.31,994.02 203.20,992.80 196.80,992.80 196.36,995.02 195.80,995.80 195.02,996.36 194.02,996.69 192.80,996.80 192.80,1003.20 195.02,1003.64 195.80,1004.20 196.36,1004.98 196.69,1005.98">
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
    <junction id="203" type="traffic_light" x="600.00" y="1000.00" incLanes="-222_0 -220_0 204_0 -226_0" intLanes=":203_0_0 :203_1_0 :203_2_0 :203_3_0 :203_4_0 :203_5_0 :203_6_0 :203_7_0 :203_8_0 :203_9_0 :203_10_0 :203_11_0" shape="611.73,1003.20 611.73,996.80 609.82,996.49 609.43,996.09 609.43,995.54 609.80,994.84 610.55,993.97 606.03,989.45 604.46,990.57 603.91,990.57 603.51,990.18 603.28,989.42 603.20,988.27 596.80,988.27 596.69,990.88 596.36,993.01 595.80,994.67 595.02,995.85 594.02,996.56 592.80,996.80 592.80,1003.20">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="209" type="traffic_light" x="700.00" y="900.00" incLanes="235_0 210_0 220_0" intLanes=":209_0_0 :209_1_0 :209_2_0 :209_6_0 :209_4_0 :209_5_0" shape="702.83,907.35 707.35,902.83 705.15,900.99 702.55,899.48 699.57,898.31 696.19,897.47 692.43,896.97 688.27,896.80 688.27,903.20 690.18,903.51 690.57,903.91 690.57,904.46 690.20,905.16 689.45,906.03 693.97,910.55 695.89,908.79 697.63,907.52 699.20,906.74 700.59,906.45 701.80,906.66">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="211" type="right_before_left" x="600.00" y="700.00" incLanes="212_0 218_0" intLanes=":211_0_0 :211_1_0" shape="596.80,703.20 603.20,703.20 602.49,699.64 601.60,698.40 600.36,697.51 598.76,696.98 596.80,696.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="221" type="traffic_light" x="800.00" y="1000.00" incLanes="-239_0 -235_0 222_0" intLanes=":221_0_0 :221_6_0 :221_2_0 :221_3_0 :221_4_0 :221_5_0" shape="805.33,1003.20 805.33,996.80 802.29,995.98 800.49,994.96 798.50,993.53 796.33,991.69 793.97,989.45 789.45,993.97 790.57,995.54 790.57,996.09 790.18,996.49 789.42,996.72 788.27,996.80 788.27,1003.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="225" type="traffic_light" x="500.00" y="1000.00" incLanes="-247_0 226_0 -249_0" intLanes=":225_0_0 :225_1_0 :225_2_0 :225_3_0 :225_4_0 :225_6_0" shape="496.80,1007.20 503.20,1007.20 503.64,1004.98 504.20,1004.20 504.98,1003.64 505.98,1003.31 507.20,1003.20 507.20,996.80 492.80,996.80 492.80,1003.20 495.02,1003.64 495.80,1004.20 496.36,1004.98 496.69,1005.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="238" type="dead_end" x="900.00" y="1000.00" incLanes="239_0" intLanes="" shape="900.00,1000.00 900.00,996.80 900.00,1000.00"/>
    <junction id="246" type="traffic_light" x="500.00" y="1100.00" incLanes="-373_0 247_0 -361_0" intLanes=":246_0_0 :246_6_0 :246_2_0 :246_3_0 :246_4_0 :246_5_0" shape="507.20,1103.20 507.20,1096.80 504.98,1095.85 504.20,1094.67 503.64,1093.01 503.31,1090.88 503.20,1088.27 496.80,1088.27 496.49,1090.18 496.09,1090.57 495.54,1090.57 494.84,1090.20 493.97,1089.45 489.45,1093.97 492.50,1096.79 495.52,1099.10 498.50,1100.89 501.44,1102.17 504.34,1102.94">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="248" type="traffic_light" x="400.00" y="1000.00" incLanes="-395_0 361_0 249_0 356_0" intLanes=":248_0_0 :248_1_0 :248_2_0 :248_3_0 :248_4_0 :248_5_0 :248_6_0 :248_7_0 :248_8_0 :248_9_0 :248_10_0 :248_11_0" shape="396.80,1011.73 403.20,1011.73 403.51,1009.82 403.91,1009.43 404.46,1009.43 405.16,1009.80 406.03,1010.55 410.55,1006.03 409.43,1004.46 409.43,1003.91 409.82,1003.51 410.58,1003.28 411.73,1003.20 411.73,996.80 392.80,996.80 392.80,1003.20 395.02,1004.15 395.80,1005.33 396.36,1006.99 396.69,1009.12">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="36" type="traffic_light" x="200.00" y="900.00" incLanes="41_0 -52_0 -46_0 37_0" intLanes=":36_0_0 :36_1_0 :36_12_0 :36_3_0 :36_4_0 :36_13_0 :36_6_0 :36_7_0 :36_14_0 :36_9_0 :36_10_0 :36_15_0" shape="196.80,907.20 203.20,907.20 203.64,904.98 204.20,904.20 204.98,903.64 205.98,903.31 207.20,903.20 207.20,896.80 204.98,896.36 204.20,895.80 203.64,895.02 203.31,894.02 203.20,892.80 196.80,892.80 196.36,895.02 195.80,895.80 195.02,896.36 194.02,896.69 192.80,896.80 192.80,903.20 195.02,903.64 195.80,904.20 196.36,904.98 196.69,905.98">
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
    <junction id="372" type="dead_end" x="700.00" y="1100.00" incLanes="373_0" intLanes="" shape="700.00,1100.00 700.00,1096.80 700.00,1100.00"/>
    <junction id="394" type="traffic_light" x="400.00" y="1200.00" incLanes="-445_0 -415_0 395_0 -413_0" intLanes=":394_0_0 :394_1_0 :394_12_0 :394_3_0 :394_4_0 :394_13_0 :394_6_0 :394_7_0 :394_14_0 :394_9_0 :394_10_0 :394_15_0" shape="396.80,1207.20 403.20,1207.20 403.64,1204.98 404.20,1204.20 404.98,1203.64 405.98,1203.31 407.20,1203.20 407.20,1196.80 404.98,1196.36 404.20,1195.80 403.64,1195.02 403.31,1194.02 403.20,1192.80 396.80,1192.80 396.36,1195.02 395.80,1195.80 395.02,1196.36 394.02,1196.69 392.80,1196.80 392.80,1203.20 395.02,1203.64 395.80,1204.20 396.36,1204.98 396.69,1205.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="4" type="traffic_light" x="100.00" y="900.00" incLanes="5_0 -37_0 457_0 -13_0" intLanes=":4_0_0 :4_1_0 :4_2_0 :4_3_0 :4_4_0 :4_5_0 :4_6_0 :4_7_0 :4_8_0 :4_9_0 :4_10_0 :4_11_0" shape="96.80,911.73 103.20,911.73 103.44,909.12 104.15,906.99 105.33,905.33 106.99,904.15 109.12,903.44 111.73,903.20 111.73,896.80 109.82,896.49 109.43,896.09 109.43,895.54 109.80,894.84 110.55,893.97 106.03,889.45 89.45,906.03 93.97,910.55 95.54,909.43 96.09,909.43 96.49,909.82 96.72,910.58">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="402" type="traffic_light" x="200.00" y="600.00" incLanes="403_0 405_0 -456_0" intLanes=":402_0_0 :402_6_0 :402_2_0 :402_3_0 :402_4_0 :402_5_0" shape="196.80,609.18 203.20,609.18 203.60,607.15 204.09,606.62 204.79,606.42 205.68,606.53 206.78,606.97 209.64,601.24 207.67,600.15 206.06,599.01 204.81,597.83 203.92,596.60 203.38,595.33 203.20,594.02 196.80,594.02">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="412" type="traffic_light" x="200.00" y="1200.00" incLanes="-466_0 413_0 451_0 -460_0 -480_0" intLanes=":412_0_0 :412_1_0 :412_2_0 :412_20_0 :412_4_0 :412_5_0 :412_21_0 :412_22_0 :412_8_0 :412_9_0 :412_23_0 :412_24_0 :412_12_0 :412_13_0 :412_14_0 :412_15_0 :412_16_0 :412_17_0 :412_18_0 :412_25_0" shape="196.80,1207.20 203.20,1207.20 203.64,1204.98 204.20,1204.20 204.98,1203.64 205.98,1203.31 207.20,1203.20 207.20,1196.80 204.98,1195.85 204.20,1194.67 203.64,1193.01 203.31,1190.88 203.20,1188.27 196.80,1188.27 196.49,1190.18 196.09,1190.57 195.54,1190.57 194.84,1190.20 193.97,1189.45 189.45,1193.97 190.57,1195.54 190.57,1196.09 190.18,1196.49 189.42,1196.72 188.27,1196.80 188.27,1203.20 190.88,1203.31 193.01,1203.64 194.67,1204.20 195.85,1204.98 196.56,1205.98">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="10000000000001000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="10000000000011000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="10000000001111000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="00000000001000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000011000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000111000001110" foes="11111100111000001110" cont="1"/>
        <request index="7"  response="01100011111000001100" foes="01100111111000001100" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="10000000000011000000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="10000000000011000111" foes="11001110000011100111" cont="1"/>
        <request index="11" response="00000000000011000110" foes="00111110000011000110" cont="1"/>
        <request index="12" response="00000000000010000100" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01000000111110001100" foes="01100000111110001100" cont="0"/>
        <request index="14" response="11000000111011111100" foes="11100000111011111100" cont="0"/>
        <request index="15" response="11000000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000100000000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111100000000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00000000011100001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011001111110" foes="00001100011001111110" cont="1"/>
    </junction>
    <junction id="414" type="right_before_left" x="500.00" y="1200.00" incLanes="-859_0 415_0" intLanes=":414_0_0 :414_1_0" shape="500.00,1203.20 500.00,1196.80 500.00,1203.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="444" type="right_before_left" x="400.00" y="1400.00" incLanes="445_0 -583_0" intLanes=":444_0_0 :444_1_0" shape="403.20,1394.82 396.80,1394.82 393.94,1400.55 396.77,1401.67 399.08,1401.97 400.88,1401.43 402.17,1400.06 402.94,1397.86">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="45" type="traffic_light" x="200.00" y="800.00" incLanes="46_0 -184_0 -403_0 -457_0" intLanes=":45_0_0 :45_1_0 :45_12_0 :45_3_0 :45_4_0 :45_13_0 :45_6_0 :45_7_0 :45_14_0 :45_9_0 :45_10_0 :45_15_0" shape="196.80,811.73 203.20,811.73 203.31,809.12 203.64,806.99 204.20,805.33 204.98,804.15 205.98,803.44 207.20,803.20 207.20,796.80 204.98,796.36 204.20,795.80 203.64,795.02 203.31,794.02 203.20,792.80 196.80,792.80 196.60,794.80 195.98,796.88 194.96,799.04 193.53,801.29 191.69,803.62 189.45,806.03 193.97,810.55 195.54,809.43 196.09,809.43 196.49,809.82 196.72,810.58">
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
    <junction id="455" type="traffic_light" x="200.00" y="400.00" incLanes="456_0 -599_0 -593_0 -601_0" intLanes=":455_0_0 :455_1_0 :455_12_0 :455_3_0 :455_4_0 :455_13_0 :455_6_0 :455_7_0 :455_14_0 :455_9_0 :455_10_0 :455_15_0" shape="196.80,407.20 203.20,407.20 203.64,404.98 204.20,404.20 204.98,403.64 205.98,403.31 207.20,403.20 207.20,396.80 204.98,396.36 204.20,395.80 203.64,395.02 203.31,394.02 203.20,392.80 196.80,392.80 196.36,395.02 195.80,395.80 195.02,396.36 194.02,396.69 192.80,396.80 192.80,403.20 195.02,403.64 195.80,404.20 196.36,404.98 196.69,405.98">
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
    <junction id="465" type="right_before_left" x="200.00" y="1300.00" incLanes="583_0 466_0" intLanes=":465_0_0 :465_1_0" shape="200.34,1303.75 203.20,1298.02 196.80,1298.02 197.19,1300.42 197.68,1301.43 198.37,1302.32 199.26,1303.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="479" type="right_before_left" x="0.00" y="1200.00" incLanes="480_0 589_0" intLanes=":479_0_0 :479_1_0" shape="3.20,1203.20 3.20,1196.80 -3.20,1196.80 -2.49,1200.36 -1.60,1201.60 -0.36,1202.49 1.24,1203.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="51" type="traffic_light" x="400.00" y="900.00" incLanes="-196_0 -178_0 52_0" intLanes=":51_0_0 :51_6_0 :51_2_0 :51_3_0 :51_4_0 :51_5_0" shape="407.20,903.20 407.20,896.80 404.98,896.36 404.20,895.80 403.64,895.02 403.31,894.02 403.20,892.80 396.80,892.80 396.36,895.02 395.80,895.80 395.02,896.36 394.02,896.69 392.80,896.80 392.80,903.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="592" type="traffic_light" x="200.00" y="300.00" incLanes="593_0 -715_0 -718_0 -716_0" intLanes=":592_0_0 :592_1_0 :592_12_0 :592_3_0 :592_4_0 :592_13_0 :592_6_0 :592_7_0 :592_14_0 :592_9_0 :592_10_0 :592_15_0" shape="196.80,311.73 203.20,311.73 203.51,309.82 203.91,309.43 204.46,309.43 205.16,309.80 206.03,310.55 210.55,306.03 208.31,303.67 206.47,301.50 205.04,299.51 204.02,297.71 203.40,296.10 203.20,294.67 196.80,294.67 195.98,297.71 194.96,299.51 193.53,301.50 191.69,303.67 189.45,306.03 193.97,310.55 195.54,309.43 196.09,309.43 196.49,309.82 196.72,310.58">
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
    <junction id="598" type="traffic_light" x="300.00" y="400.00" incLanes="-724_0 715_0 599_0" intLanes=":598_0_0 :598_6_0 :598_2_0 :598_3_0 :598_4_0 :598_5_0" shape="305.33,403.20 305.33,396.80 302.29,395.98 300.49,394.96 298.50,393.53 296.33,391.69 293.97,389.45 289.45,393.97 290.57,395.54 290.57,396.09 290.18,396.49 289.42,396.72 288.27,396.80 288.27,403.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="600" type="traffic_light" x="100.00" y="400.00" incLanes="-726_0 601_0 716_0 -728_0 -748_0" intLanes=":600_0_0 :600_1_0 :600_20_0 :600_21_0 :600_4_0 :600_5_0 :600_22_0 :600_23_0 :600_8_0 :600_9_0 :600_10_0 :600_11_0 :600_12_0 :600_13_0 :600_14_0 :600_24_0 :600_16_0 :600_17_0 :600_18_0 :600_25_0" shape="96.80,407.20 103.20,407.20 104.15,404.98 105.33,404.20 106.99,403.64 109.12,403.31 111.73,403.20 111.73,396.80 109.82,396.49 109.43,396.09 109.43,395.54 109.80,394.84 110.55,393.97 106.03,389.45 104.46,390.57 103.91,390.57 103.51,390.18 103.28,389.42 103.20,388.27 96.80,388.27 96.69,390.88 96.36,393.01 95.80,394.67 95.02,395.85 94.02,396.56 92.80,396.80 92.80,403.20 95.02,403.64 95.80,404.20 96.36,404.98 96.69,405.98">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="10000000000001000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="10000111000011000000" foes="11100111110011100000" cont="1"/>
        <request index="3"  response="10000110000011000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="00000100000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00001100000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01111100000000001110" foes="01111100111000001110" cont="1"/>
        <request index="7"  response="01100011000000001100" foes="01100011111000001100" cont="1"/>
        <request index="8"  response="01000010000000001000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="11000110000011111000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="11001110000011100111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00111110000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000010000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000000010000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="10000000000001000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="10000000000001000011" foes="11100000110001100011" cont="1"/>
        <request index="16" response="00000000000000000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110000000001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000111110" foes="00001100011000111110" cont="1"/>
    </junction>
    <junction id="717" type="traffic_light" x="200.00" y="100.00" incLanes="718_0 -872_0 -868_0" intLanes=":717_0_0 :717_1_0 :717_2_0 :717_6_0 :717_4_0 :717_5_0" shape="196.80,111.73 203.20,111.73 203.20,94.67 196.80,94.67 195.98,97.71 194.96,99.51 193.53,101.50 191.69,103.67 189.45,106.03 193.97,110.55 195.54,109.43 196.09,109.43 196.49,109.82 196.72,110.58">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="723" type="traffic_light" x="500.00" y="400.00" incLanes="-878_0 -876_0 724_0" intLanes=":723_0_0 :723_6_0 :723_2_0 :723_3_0 :723_4_0 :723_5_0" shape="507.20,403.20 507.20,396.80 504.98,396.36 504.20,395.80 503.64,395.02 503.31,394.02 503.20,392.80 496.80,392.80 496.36,395.02 495.80,395.80 495.02,396.36 494.02,396.69 492.80,396.80 492.80,403.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="725" type="dead_end" x="100.00" y="600.00" incLanes="726_0" intLanes="" shape="100.00,600.00 103.20,600.00 100.00,600.00"/>
    <junction id="727" type="right_before_left" x="100.00" y="200.00" incLanes="728_0 868_0" intLanes=":727_0_0 :727_1_0" shape="96.80,201.33 103.20,201.33 98.67,196.80 97.63,198.14 97.27,198.87 97.01,199.64 96.85,200.46">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="747" type="dead_end" x="0.00" y="400.00" incLanes="748_0" intLanes="" shape="0.00,400.00 0.00,403.20 0.00,400.00"/>
    <junction id="8" type="right_before_left" x="100.00" y="1100.00" incLanes="460_0 9_0" intLanes=":8_0_0 :8_1_0" shape="98.67,1103.20 103.20,1098.67 96.80,1098.67 97.01,1100.36 97.27,1101.13 97.63,1101.86 98.10,1102.55">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="858" type="dead_end" x="600.00" y="1200.00" incLanes="859_0" intLanes="" shape="600.00,1200.00 600.00,1196.80 600.00,1200.00"/>
    <junction id="871" type="dead_end" x="200.00" y="0.00" incLanes="872_0" intLanes="" shape="200.00,0.00 196.80,0.00 200.00,0.00"/>
    <junction id="875" type="dead_end" x="500.00" y="200.00" incLanes="876_0" intLanes="" shape="500.00,200.00 496.80,200.00 500.00,200.00"/>
    <junction id="877" type="dead_end" x="600.00" y="400.00" incLanes="878_0" intLanes="" shape="600.00,400.00 600.00,396.80 600.00,400.00"/>

    <junction id=":1_12_0" type="internal" x="99.04" y="1003.20" incLanes=":1_2_0 -5_0" intLanes=":1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_10_0 :1_11_0"/>
    <junction id=":1_13_0" type="internal" x="103.20" y="1000.96" incLanes=":1_5_0 -11_0" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0"/>
    <junction id=":1_14_0" type="internal" x="100.96" y="996.80" incLanes=":1_8_0 -9_0" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_5_0 :1_10_0 :1_11_0"/>
    <junction id=":1_15_0" type="internal" x="96.80" y="999.04" incLanes=":1_11_0 -3_0" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0"/>
    <junction id=":10_6_0" type="internal" x="-0.33" y="1002.87" incLanes=":10_1_0 13_0" intLanes=":10_3_0 :10_4_0 :10_5_0"/>
    <junction id=":177_6_0" type="internal" x="400.96" y="796.80" incLanes=":177_3_0 178_0" intLanes=":177_0_0 :177_1_0 :177_5_0"/>
    <junction id=":186_6_0" type="internal" x="398.10" y="697.77" incLanes=":186_5_0 -218_0" intLanes=":186_1_0 :186_2_0 :186_3_0"/>
    <junction id=":195_12_0" type="internal" x="599.04" y="903.20" incLanes=":195_2_0 -212_0" intLanes=":195_4_0 :195_5_0 :195_6_0 :195_7_0 :195_10_0 :195_11_0"/>
    <junction id=":195_13_0" type="internal" x="603.20" y="900.96" incLanes=":195_5_0 196_0" intLanes=":195_1_0 :195_2_0 :195_7_0 :195_8_0 :195_9_0 :195_10_0"/>
    <junction id=":195_14_0" type="internal" x="600.96" y="896.80" incLanes=":195_8_0 -204_0" intLanes=":195_0_0 :195_1_0 :195_4_0 :195_5_0 :195_10_0 :195_11_0"/>
    <junction id=":195_15_0" type="internal" x="596.80" y="899.04" incLanes=":195_11_0 -210_0" intLanes=":195_1_0 :195_2_0 :195_3_0 :195_4_0 :195_7_0 :195_8_0"/>
    <junction id=":2_12_0" type="internal" x="199.04" y="1003.20" incLanes=":2_2_0 -41_0" intLanes=":2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_10_0 :2_11_0"/>
    <junction id=":2_13_0" type="internal" x="203.20" y="1000.96" incLanes=":2_5_0 3_0" intLanes=":2_1_0 :2_2_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0"/>
    <junction id=":2_14_0" type="internal" x="200.96" y="996.80" incLanes=":2_8_0 -451_0" intLanes=":2_0_0 :2_1_0 :2_4_0 :2_5_0 :2_10_0 :2_11_0"/>
    <junction id=":2_15_0" type="internal" x="196.80" y="999.04" incLanes=":2_11_0 -356_0" intLanes=":2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_7_0 :2_8_0"/>
    <junction id=":209_6_0" type="internal" x="695.02" y="899.54" incLanes=":209_3_0 235_0" intLanes=":209_0_0 :209_1_0 :209_5_0"/>
    <junction id=":221_6_0" type="internal" x="801.87" y="1000.92" incLanes=":221_1_0 222_0" intLanes=":221_3_0 :221_4_0 :221_5_0"/>
    <junction id=":225_6_0" type="internal" x="496.80" y="999.04" incLanes=":225_5_0 226_0" intLanes=":225_1_0 :225_2_0 :225_3_0"/>
    <junction id=":246_6_0" type="internal" x="502.76" y="1100.23" incLanes=":246_1_0 -361_0" intLanes=":246_3_0 :246_4_0 :246_5_0"/>
    <junction id=":36_12_0" type="internal" x="199.04" y="903.20" incLanes=":36_2_0 -46_0" intLanes=":36_4_0 :36_5_0 :36_6_0 :36_7_0 :36_10_0 :36_11_0"/>
    <junction id=":36_13_0" type="internal" x="203.20" y="900.96" incLanes=":36_5_0 37_0" intLanes=":36_1_0 :36_2_0 :36_7_0 :36_8_0 :36_9_0 :36_10_0"/>
    <junction id=":36_14_0" type="internal" x="200.96" y="896.80" incLanes=":36_8_0 41_0" intLanes=":36_0_0 :36_1_0 :36_4_0 :36_5_0 :36_10_0 :36_11_0"/>
    <junction id=":36_15_0" type="internal" x="196.80" y="899.04" incLanes=":36_11_0 -52_0" intLanes=":36_1_0 :36_2_0 :36_3_0 :36_4_0 :36_7_0 :36_8_0"/>
    <junction id=":394_12_0" type="internal" x="399.04" y="1203.20" incLanes=":394_2_0 395_0" intLanes=":394_4_0 :394_5_0 :394_6_0 :394_7_0 :394_10_0 :394_11_0"/>
    <junction id=":394_13_0" type="internal" x="403.20" y="1200.96" incLanes=":394_5_0 -413_0" intLanes=":394_1_0 :394_2_0 :394_7_0 :394_8_0 :394_9_0 :394_10_0"/>
    <junction id=":394_14_0" type="internal" x="400.96" y="1196.80" incLanes=":394_8_0 -445_0" intLanes=":394_0_0 :394_1_0 :394_4_0 :394_5_0 :394_10_0 :394_11_0"/>
    <junction id=":394_15_0" type="internal" x="396.80" y="1199.04" incLanes=":394_11_0 -415_0" intLanes=":394_1_0 :394_2_0 :394_3_0 :394_4_0 :394_7_0 :394_8_0"/>
    <junction id=":402_6_0" type="internal" x="199.06" y="604.36" incLanes=":402_1_0 -456_0" intLanes=":402_3_0 :402_4_0 :402_5_0"/>
    <junction id=":412_20_0" type="internal" x="199.04" y="1203.20" incLanes=":412_3_0 451_0" intLanes=":412_5_0 :412_6_0 :412_7_0 :412_8_0 :412_9_0 :412_13_0 :412_14_0 :412_18_0 :412_19_0"/>
    <junction id=":412_21_0" type="internal" x="203.73" y="1200.88" incLanes=":412_6_0 -480_0" intLanes=":412_1_0 :412_2_0 :412_3_0 :412_9_0 :412_10_0 :412_11_0 :412_14_0 :412_15_0 :412_16_0 :412_17_0 :412_18_0"/>
    <junction id=":412_22_0" type="internal" x="203.87" y="1200.88" incLanes=":412_7_0 -480_0" intLanes=":412_2_0 :412_3_0 :412_9_0 :412_10_0 :412_11_0 :412_12_0 :412_13_0 :412_17_0 :412_18_0"/>
    <junction id=":412_23_0" type="internal" x="200.89" y="1193.24" incLanes=":412_10_0 -466_0" intLanes=":412_0_0 :412_1_0 :412_2_0 :412_5_0 :412_6_0 :412_7_0 :412_13_0 :412_14_0 :412_15_0 :412_18_0 :412_19_0"/>
    <junction id=":412_24_0" type="internal" x="200.93" y="1194.24" incLanes=":412_11_0 -466_0" intLanes=":412_1_0 :412_2_0 :412_6_0 :412_7_0 :412_13_0 :412_14_0 :412_15_0 :412_16_0 :412_17_0"/>
    <junction id=":412_25_0" type="internal" x="194.40" y="1199.07" incLanes=":412_19_0 413_0" intLanes=":412_1_0 :412_2_0 :412_3_0 :412_4_0 :412_5_0 :412_9_0 :412_10_0 :412_14_0 :412_15_0"/>
    <junction id=":45_12_0" type="internal" x="199.90" y="805.78" incLanes=":45_2_0 -403_0" intLanes=":45_4_0 :45_5_0 :45_6_0 :45_7_0 :45_10_0 :45_11_0"/>
    <junction id=":45_13_0" type="internal" x="204.66" y="801.24" incLanes=":45_5_0 -457_0" intLanes=":45_1_0 :45_2_0 :45_7_0 :45_8_0 :45_9_0 :45_10_0"/>
    <junction id=":45_14_0" type="internal" x="200.58" y="797.05" incLanes=":45_8_0 46_0" intLanes=":45_0_0 :45_1_0 :45_4_0 :45_5_0 :45_10_0 :45_11_0"/>
    <junction id=":45_15_0" type="internal" x="196.15" y="803.20" incLanes=":45_11_0 -184_0" intLanes=":45_1_0 :45_2_0 :45_3_0 :45_4_0 :45_7_0 :45_8_0"/>
    <junction id=":455_12_0" type="internal" x="199.04" y="403.20" incLanes=":455_2_0 -593_0" intLanes=":455_4_0 :455_5_0 :455_6_0 :455_7_0 :455_10_0 :455_11_0"/>
    <junction id=":455_13_0" type="internal" x="203.20" y="400.96" incLanes=":455_5_0 -601_0" intLanes=":455_1_0 :455_2_0 :455_7_0 :455_8_0 :455_9_0 :455_10_0"/>
    <junction id=":455_14_0" type="internal" x="200.96" y="396.80" incLanes=":455_8_0 456_0" intLanes=":455_0_0 :455_1_0 :455_4_0 :455_5_0 :455_10_0 :455_11_0"/>
    <junction id=":455_15_0" type="internal" x="196.80" y="399.04" incLanes=":455_11_0 -599_0" intLanes=":455_1_0 :455_2_0 :455_3_0 :455_4_0 :455_7_0 :455_8_0"/>
    <junction id=":51_6_0" type="internal" x="403.20" y="900.96" incLanes=":51_1_0 52_0" intLanes=":51_3_0 :51_4_0 :51_5_0"/>
    <junction id=":592_12_0" type="internal" x="199.07" y="305.76" incLanes=":592_2_0 -718_0" intLanes=":592_4_0 :592_5_0 :592_6_0 :592_7_0 :592_10_0 :592_11_0"/>
    <junction id=":592_13_0" type="internal" x="204.70" y="306.72" incLanes=":592_5_0 -716_0" intLanes=":592_1_0 :592_2_0 :592_7_0 :592_8_0 :592_9_0 :592_10_0"/>
    <junction id=":592_14_0" type="internal" x="200.92" y="298.13" incLanes=":592_8_0 593_0" intLanes=":592_0_0 :592_1_0 :592_4_0 :592_5_0 :592_10_0 :592_11_0"/>
    <junction id=":592_15_0" type="internal" x="198.68" y="302.81" incLanes=":592_11_0 -715_0" intLanes=":592_1_0 :592_2_0 :592_3_0 :592_4_0 :592_7_0 :592_8_0"/>
    <junction id=":598_6_0" type="internal" x="301.87" y="400.92" incLanes=":598_1_0 599_0" intLanes=":598_3_0 :598_4_0 :598_5_0"/>
    <junction id=":600_20_0" type="internal" x="99.08" y="402.88" incLanes=":600_2_0 -728_0" intLanes=":600_5_0 :600_6_0 :600_7_0 :600_10_0 :600_11_0 :600_12_0 :600_13_0 :600_14_0 :600_17_0 :600_18_0 :600_19_0"/>
    <junction id=":600_21_0" type="internal" x="99.17" y="405.34" incLanes=":600_3_0 -728_0" intLanes=":600_5_0 :600_6_0 :600_7_0 :600_8_0 :600_9_0 :600_13_0 :600_14_0 :600_18_0 :600_19_0"/>
    <junction id=":600_22_0" type="internal" x="106.76" y="400.89" incLanes=":600_6_0 -748_0" intLanes=":600_1_0 :600_2_0 :600_3_0 :600_9_0 :600_10_0 :600_11_0 :600_14_0 :600_15_0 :600_16_0 :600_17_0 :600_18_0"/>
    <junction id=":600_23_0" type="internal" x="105.76" y="400.93" incLanes=":600_7_0 -748_0" intLanes=":600_2_0 :600_3_0 :600_9_0 :600_10_0 :600_11_0 :600_12_0 :600_13_0 :600_17_0 :600_18_0"/>
    <junction id=":600_24_0" type="internal" x="100.10" y="394.22" incLanes=":600_15_0 -726_0" intLanes=":600_0_0 :600_1_0 :600_5_0 :600_6_0 :600_10_0 :600_11_0 :600_17_0 :600_18_0 :600_19_0"/>
    <junction id=":600_25_0" type="internal" x="96.80" y="399.04" incLanes=":600_19_0 601_0" intLanes=":600_1_0 :600_2_0 :600_3_0 :600_4_0 :600_5_0 :600_9_0 :600_10_0 :600_14_0 :600_15_0"/>
    <junction id=":717_6_0" type="internal" x="200.92" y="98.13" incLanes=":717_3_0 718_0" intLanes=":717_0_0 :717_1_0 :717_5_0"/>
    <junction id=":723_6_0" type="internal" x="503.20" y="400.96" incLanes=":723_1_0 724_0" intLanes=":723_3_0 :723_4_0 :723_5_0"/>

    <connection from="-11" to="5" fromLane="0" toLane="0" via=":1_9_0" tl="1" linkIndex="9" dir="r" state="o"/>
    <connection from="-11" to="3" fromLane="0" toLane="0" via=":1_10_0" tl="1" linkIndex="10" dir="s" state="o"/>
    <connection from="-11" to="9" fromLane="0" toLane="0" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="-13" to="-457" fromLane="0" toLane="0" via=":4_9_0" tl="4" linkIndex="9" dir="s" state="O"/>
    <connection from="-13" to="37" fromLane="0" toLane="0" via=":4_10_0" tl="4" linkIndex="10" dir="L" state="o"/>
    <connection from="-13" to="-5" fromLane="0" toLane="0" via=":4_11_0" tl="4" linkIndex="11" dir="l" state="o"/>
    <connection from="-178" to="196" fromLane="0" toLane="0" via=":51_2_0" tl="51" linkIndex="2" dir="r" state="o"/>
    <connection from="-178" to="-52" fromLane="0" toLane="0" via=":51_3_0" tl="51" linkIndex="3" dir="l" state="o"/>
    <connection from="-184" to="-46" fromLane="0" toLane="0" via=":45_3_0" tl="45" linkIndex="3" dir="r" state="o"/>
    <connection from="-184" to="457" fromLane="0" toLane="0" via=":45_4_0" tl="45" linkIndex="4" dir="R" state="o"/>
    <connection from="-184" to="403" fromLane="0" toLane="0" via=":45_5_0" tl="45" linkIndex="5" dir="l" state="o"/>
    <connection from="-187" to="-178" fromLane="0" toLane="0" via=":177_2_0" tl="177" linkIndex="2" dir="s" state="O"/>
    <connection from="-187" to="-184" fromLane="0" toLane="0" via=":177_3_0" tl="177" linkIndex="3" dir="l" state="o"/>
    <connection from="-196" to="-52" fromLane="0" toLane="0" via=":51_0_0" tl="51" linkIndex="0" dir="s" state="O"/>
    <connection from="-196" to="178" fromLane="0" toLane="0" via=":51_1_0" tl="51" linkIndex="1" dir="l" state="o"/>
    <connection from="-204" to="-196" fromLane="0" toLane="0" via=":195_0_0" tl="195" linkIndex="0" dir="r" state="O"/>
    <connection from="-204" to="212" fromLane="0" toLane="0" via=":195_1_0" tl="195" linkIndex="1" dir="s" state="O"/>
    <connection from="-204" to="210" fromLane="0" toLane="0" via=":195_2_0" tl="195" linkIndex="2" dir="l" state="o"/>
    <connection from="-210" to="204" fromLane="0" toLane="0" via=":195_3_0" tl="195" linkIndex="3" dir="r" state="o"/>
    <connection from="-210" to="-196" fromLane="0" toLane="0" via=":195_4_0" tl="195" linkIndex="4" dir="s" state="o"/>
    <connection from="-210" to="212" fromLane="0" toLane="0" via=":195_5_0" tl="195" linkIndex="5" dir="l" state="o"/>
    <connection from="-212" to="210" fromLane="0" toLane="0" via=":195_6_0" tl="195" linkIndex="6" dir="r" state="O"/>
    <connection from="-212" to="204" fromLane="0" toLane="0" via=":195_7_0" tl="195" linkIndex="7" dir="s" state="O"/>
    <connection from="-212" to="-196" fromLane="0" toLane="0" via=":195_8_0" tl="195" linkIndex="8" dir="l" state="o"/>
    <connection from="-218" to="-187" fromLane="0" toLane="0" via=":186_2_0" tl="186" linkIndex="2" dir="r" state="O"/>
    <connection from="-218" to="405" fromLane="0" toLane="0" via=":186_3_0" tl="186" linkIndex="3" dir="s" state="O"/>
    <connection from="-220" to="222" fromLane="0" toLane="0" via=":203_3_0" tl="203" linkIndex="3" dir="r" state="o"/>
    <connection from="-220" to="226" fromLane="0" toLane="0" via=":203_4_0" tl="203" linkIndex="4" dir="L" state="o"/>
    <connection from="-220" to="-204" fromLane="0" toLane="0" via=":203_5_0" tl="203" linkIndex="5" dir="l" state="o"/>
    <connection from="-222" to="226" fromLane="0" toLane="0" via=":203_0_0" tl="203" linkIndex="0" dir="s" state="O"/>
    <connection from="-222" to="-204" fromLane="0" toLane="0" via=":203_1_0" tl="203" linkIndex="1" dir="L" state="o"/>
    <connection from="-222" to="220" fromLane="0" toLane="0" via=":203_2_0" tl="203" linkIndex="2" dir="l" state="o"/>
    <connection from="-226" to="-204" fromLane="0" toLane="0" via=":203_9_0" tl="203" linkIndex="9" dir="r" state="O"/>
    <connection from="-226" to="220" fromLane="0" toLane="0" via=":203_10_0" tl="203" linkIndex="10" dir="R" state="O"/>
    <connection from="-226" to="222" fromLane="0" toLane="0" via=":203_11_0" tl="203" linkIndex="11" dir="s" state="O"/>
    <connection from="-235" to="239" fromLane="0" toLane="0" via=":221_2_0" tl="221" linkIndex="2" dir="r" state="o"/>
    <connection from="-235" to="-222" fromLane="0" toLane="0" via=":221_3_0" tl="221" linkIndex="3" dir="l" state="o"/>
    <connection from="-239" to="-222" fromLane="0" toLane="0" via=":221_0_0" tl="221" linkIndex="0" dir="s" state="O"/>
    <connection from="-239" to="235" fromLane="0" toLane="0" via=":221_1_0" tl="221" linkIndex="1" dir="l" state="o"/>
    <connection from="-247" to="249" fromLane="0" toLane="0" via=":225_0_0" tl="225" linkIndex="0" dir="r" state="o"/>
    <connection from="-247" to="-226" fromLane="0" toLane="0" via=":225_1_0" tl="225" linkIndex="1" dir="l" state="o"/>
    <connection from="-249" to="-226" fromLane="0" toLane="0" via=":225_4_0" tl="225" linkIndex="4" dir="s" state="O"/>
    <connection from="-249" to="247" fromLane="0" toLane="0" via=":225_5_0" tl="225" linkIndex="5" dir="l" state="o"/>
    <connection from="-3" to="9" fromLane="0" toLane="0" via=":1_3_0" tl="1" linkIndex="3" dir="r" state="o"/>
    <connection from="-3" to="11" fromLane="0" toLane="0" via=":1_4_0" tl="1" linkIndex="4" dir="s" state="o"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_5_0" tl="1" linkIndex="5" dir="l" state="o"/>
    <connection from="-356" to="451" fromLane="0" toLane="0" via=":2_3_0" tl="2" linkIndex="3" dir="r" state="o"/>
    <connection from="-356" to="-3" fromLane="0" toLane="0" via=":2_4_0" tl="2" linkIndex="4" dir="s" state="o"/>
    <connection from="-356" to="41" fromLane="0" toLane="0" via=":2_5_0" tl="2" linkIndex="5" dir="l" state="o"/>
    <connection from="-361" to="-247" fromLane="0" toLane="0" via=":246_4_0" tl="246" linkIndex="4" dir="r" state="O"/>
    <connection from="-361" to="373" fromLane="0" toLane="0" via=":246_5_0" tl="246" linkIndex="5" dir="R" state="O"/>
    <connection from="-37" to="-5" fromLane="0" toLane="0" via=":4_3_0" tl="4" linkIndex="3" dir="r" state="o"/>
    <connection from="-37" to="13" fromLane="0" toLane="0" via=":4_4_0" tl="4" linkIndex="4" dir="R" state="o"/>
    <connection from="-37" to="-457" fromLane="0" toLane="0" via=":4_5_0" tl="4" linkIndex="5" dir="l" state="o"/>
    <connection from="-373" to="361" fromLane="0" toLane="0" via=":246_0_0" tl="246" linkIndex="0" dir="L" state="O"/>
    <connection from="-373" to="-247" fromLane="0" toLane="0" via=":246_1_0" tl="246" linkIndex="1" dir="l" state="o"/>
    <connection from="-395" to="-356" fromLane="0" toLane="0" via=":248_0_0" tl="248" linkIndex="0" dir="r" state="o"/>
    <connection from="-395" to="-249" fromLane="0" toLane="0" via=":248_1_0" tl="248" linkIndex="1" dir="L" state="o"/>
    <connection from="-395" to="-361" fromLane="0" toLane="0" via=":248_2_0" tl="248" linkIndex="2" dir="l" state="o"/>
    <connection from="-403" to="184" fromLane="0" toLane="0" via=":45_6_0" tl="45" linkIndex="6" dir="r" state="O"/>
    <connection from="-403" to="-46" fromLane="0" toLane="0" via=":45_7_0" tl="45" linkIndex="7" dir="s" state="O"/>
    <connection from="-403" to="457" fromLane="0" toLane="0" via=":45_8_0" tl="45" linkIndex="8" dir="l" state="o"/>
    <connection from="-405" to="218" fromLane="0" toLane="0" via=":186_4_0" tl="186" linkIndex="4" dir="s" state="O"/>
    <connection from="-405" to="-187" fromLane="0" toLane="0" via=":186_5_0" tl="186" linkIndex="5" dir="l" state="o"/>
    <connection from="-41" to="356" fromLane="0" toLane="0" via=":2_6_0" tl="2" linkIndex="6" dir="r" state="O"/>
    <connection from="-41" to="451" fromLane="0" toLane="0" via=":2_7_0" tl="2" linkIndex="7" dir="s" state="O"/>
    <connection from="-41" to="-3" fromLane="0" toLane="0" via=":2_8_0" tl="2" linkIndex="8" dir="l" state="o"/>
    <connection from="-413" to="-395" fromLane="0" toLane="0" via=":394_9_0" tl="394" linkIndex="9" dir="r" state="o"/>
    <connection from="-413" to="415" fromLane="0" toLane="0" via=":394_10_0" tl="394" linkIndex="10" dir="s" state="o"/>
    <connection from="-413" to="445" fromLane="0" toLane="0" via=":394_11_0" tl="394" linkIndex="11" dir="l" state="o"/>
    <connection from="-415" to="445" fromLane="0" toLane="0" via=":394_3_0" tl="394" linkIndex="3" dir="r" state="o"/>
    <connection from="-415" to="413" fromLane="0" toLane="0" via=":394_4_0" tl="394" linkIndex="4" dir="s" state="o"/>
    <connection from="-415" to="-395" fromLane="0" toLane="0" via=":394_5_0" tl="394" linkIndex="5" dir="l" state="o"/>
    <connection from="-445" to="413" fromLane="0" toLane="0" via=":394_0_0" tl="394" linkIndex="0" dir="r" state="O"/>
    <connection from="-445" to="-395" fromLane="0" toLane="0" via=":394_1_0" tl="394" linkIndex="1" dir="s" state="O"/>
    <connection from="-445" to="415" fromLane="0" toLane="0" via=":394_2_0" tl="394" linkIndex="2" dir="l" state="o"/>
    <connection from="-451" to="-3" fromLane="0" toLane="0" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="O"/>
    <connection from="-451" to="41" fromLane="0" toLane="0" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="O"/>
    <connection from="-451" to="356" fromLane="0" toLane="0" via=":2_2_0" tl="2" linkIndex="2" dir="l" state="o"/>
    <connection from="-456" to="-405" fromLane="0" toLane="0" via=":402_4_0" tl="402" linkIndex="4" dir="r" state="O"/>
    <connection from="-456" to="-403" fromLane="0" toLane="0" via=":402_5_0" tl="402" linkIndex="5" dir="s" state="O"/>
    <connection from="-457" to="403" fromLane="0" toLane="0" via=":45_9_0" tl="45" linkIndex="9" dir="r" state="o"/>
    <connection from="-457" to="184" fromLane="0" toLane="0" via=":45_10_0" tl="45" linkIndex="10" dir="L" state="o"/>
    <connection from="-457" to="-46" fromLane="0" toLane="0" via=":45_11_0" tl="45" linkIndex="11" dir="l" state="o"/>
    <connection from="-46" to="52" fromLane="0" toLane="0" via=":36_6_0" tl="36" linkIndex="6" dir="r" state="O"/>
    <connection from="-46" to="-41" fromLane="0" toLane="0" via=":36_7_0" tl="36" linkIndex="7" dir="s" state="O"/>
    <connection from="-46" to="-37" fromLane="0" toLane="0" via=":36_8_0" tl="36" linkIndex="8" dir="l" state="o"/>
    <connection from="-460" to="-451" fromLane="0" toLane="0" via=":412_12_0" tl="412" linkIndex="12" dir="r" state="o"/>
    <connection from="-460" to="-413" fromLane="0" toLane="0" via=":412_13_0" tl="412" linkIndex="13" dir="R" state="o"/>
    <connection from="-460" to="466" fromLane="0" toLane="0" via=":412_14_0" tl="412" linkIndex="14" dir="L" state="o"/>
    <connection from="-460" to="480" fromLane="0" toLane="0" via=":412_15_0" tl="412" linkIndex="15" dir="l" state="o"/>
    <connection from="-466" to="480" fromLane="0" toLane="0" via=":412_0_0" tl="412" linkIndex="0" dir="r" state="O"/>
    <connection from="-466" to="460" fromLane="0" toLane="0" via=":412_1_0" tl="412" linkIndex="1" dir="R" state="O"/>
    <connection from="-466" to="-451" fromLane="0" toLane="0" via=":412_2_0" tl="412" linkIndex="2" dir="s" state="O"/>
    <connection from="-466" to="-413" fromLane="0" toLane="0" via=":412_3_0" tl="412" linkIndex="3" dir="l" state="o"/>
    <connection from="-480" to="460" fromLane="0" toLane="0" via=":412_16_0" tl="412" linkIndex="16" dir="r" state="o"/>
    <connection from="-480" to="-451" fromLane="0" toLane="0" via=":412_17_0" tl="412" linkIndex="17" dir="R" state="o"/>
    <connection from="-480" to="-413" fromLane="0" toLane="0" via=":412_18_0" tl="412" linkIndex="18" dir="s" state="o"/>
    <connection from="-480" to="466" fromLane="0" toLane="0" via=":412_19_0" tl="412" linkIndex="19" dir="l" state="o"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_6_0" tl="1" linkIndex="6" dir="r" state="O"/>
    <connection from="-5" to="9" fromLane="0" toLane="0" via=":1_7_0" tl="1" linkIndex="7" dir="s" state="O"/>
    <connection from="-5" to="11" fromLane="0" toLane="0" via=":1_8_0" tl="1" linkIndex="8" dir="l" state="o"/>
    <connection from="-52" to="-41" fromLane="0" toLane="0" via=":36_3_0" tl="36" linkIndex="3" dir="r" state="o"/>
    <connection from="-52" to="-37" fromLane="0" toLane="0" via=":36_4_0" tl="36" linkIndex="4" dir="s" state="o"/>
    <connection from="-52" to="46" fromLane="0" toLane="0" via=":36_5_0" tl="36" linkIndex="5" dir="l" state="o"/>
    <connection from="-583" to="-445" fromLane="0" toLane="0" via=":444_1_0" dir="r" state="M"/>
    <connection from="-589" to="-13" fromLane="0" toLane="0" via=":10_0_0" tl="10" linkIndex="0" dir="L" state="O"/>
    <connection from="-589" to="-11" fromLane="0" toLane="0" via=":10_1_0" tl="10" linkIndex="1" dir="l" state="o"/>
    <connection from="-593" to="599" fromLane="0" toLane="0" via=":455_6_0" tl="455" linkIndex="6" dir="r" state="O"/>
    <connection from="-593" to="-456" fromLane="0" toLane="0" via=":455_7_0" tl="455" linkIndex="7" dir="s" state="O"/>
    <connection from="-593" to="601" fromLane="0" toLane="0" via=":455_8_0" tl="455" linkIndex="8" dir="l" state="o"/>
    <connection from="-599" to="-456" fromLane="0" toLane="0" via=":455_3_0" tl="455" linkIndex="3" dir="r" state="o"/>
    <connection from="-599" to="601" fromLane="0" toLane="0" via=":455_4_0" tl="455" linkIndex="4" dir="s" state="o"/>
    <connection from="-599" to="593" fromLane="0" toLane="0" via=":455_5_0" tl="455" linkIndex="5" dir="l" state="o"/>
    <connection from="-601" to="593" fromLane="0" toLane="0" via=":455_9_0" tl="455" linkIndex="9" dir="r" state="o"/>
    <connection from="-601" to="599" fromLane="0" toLane="0" via=":455_10_0" tl="455" linkIndex="10" dir="s" state="o"/>
    <connection from="-601" to="-456" fromLane="0" toLane="0" via=":455_11_0" tl="455" linkIndex="11" dir="l" state="o"/>
    <connection from="-715" to="-593" fromLane="0" toLane="0" via=":592_3_0" tl="592" linkIndex="3" dir="r" state="o"/>
    <connection from="-715" to="716" fromLane="0" toLane="0" via=":592_4_0" tl="592" linkIndex="4" dir="R" state="o"/>
    <connection from="-715" to="718" fromLane="0" toLane="0" via=":592_5_0" tl="592" linkIndex="5" dir="l" state="o"/>
    <connection from="-716" to="718" fromLane="0" toLane="0" via=":592_9_0" tl="592" linkIndex="9" dir="r" state="o"/>
    <connection from="-716" to="715" fromLane="0" toLane="0" via=":592_10_0" tl="592" linkIndex="10" dir="L" state="o"/>
    <connection from="-716" to="-593" fromLane="0" toLane="0" via=":592_11_0" tl="592" linkIndex="11" dir="l" state="o"/>
    <connection from="-718" to="715" fromLane="0" toLane="0" via=":592_6_0" tl="592" linkIndex="6" dir="r" state="O"/>
    <connection from="-718" to="-593" fromLane="0" toLane="0" via=":592_7_0" tl="592" linkIndex="7" dir="s" state="O"/>
    <connection from="-718" to="716" fromLane="0" toLane="0" via=":592_8_0" tl="592" linkIndex="8" dir="l" state="o"/>
    <connection from="-724" to="-599" fromLane="0" toLane="0" via=":598_0_0" tl="598" linkIndex="0" dir="s" state="O"/>
    <connection from="-724" to="-715" fromLane="0" toLane="0" via=":598_1_0" tl="598" linkIndex="1" dir="l" state="o"/>
    <connection from="-726" to="748" fromLane="0" toLane="0" via=":600_0_0" tl="600" linkIndex="0" dir="r" state="O"/>
    <connection from="-726" to="728" fromLane="0" toLane="0" via=":600_1_0" tl="600" linkIndex="1" dir="s" state="O"/>
    <connection from="-726" to="-716" fromLane="0" toLane="0" via=":600_2_0" tl="600" linkIndex="2" dir="L" state="o"/>
    <connection from="-726" to="-601" fromLane="0" toLane="0" via=":600_3_0" tl="600" linkIndex="3" dir="l" state="o"/>
    <connection from="-728" to="-716" fromLane="0" toLane="0" via=":600_12_0" tl="600" linkIndex="12" dir="r" state="O"/>
    <connection from="-728" to="-601" fromLane="0" toLane="0" via=":600_13_0" tl="600" linkIndex="13" dir="R" state="O"/>
    <connection from="-728" to="726" fromLane="0" toLane="0" via=":600_14_0" tl="600" linkIndex="14" dir="s" state="O"/>
    <connection from="-728" to="748" fromLane="0" toLane="0" via=":600_15_0" tl="600" linkIndex="15" dir="l" state="o"/>
    <connection from="-748" to="728" fromLane="0" toLane="0" via=":600_16_0" tl="600" linkIndex="16" dir="r" state="o"/>
    <connection from="-748" to="-716" fromLane="0" toLane="0" via=":600_17_0" tl="600" linkIndex="17" dir="R" state="o"/>
    <connection from="-748" to="-601" fromLane="0" toLane="0" via=":600_18_0" tl="600" linkIndex="18" dir="s" state="o"/>
    <connection from="-748" to="726" fromLane="0" toLane="0" via=":600_19_0" tl="600" linkIndex="19" dir="l" state="o"/>
    <connection from="-859" to="-415" fromLane="0" toLane="0" via=":414_0_0" dir="s" state="M"/>
    <connection from="-868" to="872" fromLane="0" toLane="0" via=":717_4_0" tl="717" linkIndex="4" dir="r" state="o"/>
    <connection from="-868" to="-718" fromLane="0" toLane="0" via=":717_5_0" tl="717" linkIndex="5" dir="l" state="o"/>
    <connection from="-872" to="-718" fromLane="0" toLane="0" via=":717_2_0" tl="717" linkIndex="2" dir="s" state="O"/>
    <connection from="-872" to="868" fromLane="0" toLane="0" via=":717_3_0" tl="717" linkIndex="3" dir="l" state="o"/>
    <connection from="-876" to="878" fromLane="0" toLane="0" via=":723_2_0" tl="723" linkIndex="2" dir="r" state="o"/>
    <connection from="-876" to="-724" fromLane="0" toLane="0" via=":723_3_0" tl="723" linkIndex="3" dir="l" state="o"/>
    <connection from="-878" to="-724" fromLane="0" toLane="0" via=":723_0_0" tl="723" linkIndex="0" dir="s" state="O"/>
    <connection from="-878" to="876" fromLane="0" toLane="0" via=":723_1_0" tl="723" linkIndex="1" dir="l" state="o"/>
    <connection from="-9" to="11" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="O"/>
    <connection from="-9" to="5" fromLane="0" toLane="0" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="O"/>
    <connection from="-9" to="3" fromLane="0" toLane="0" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="11" to="589" fromLane="0" toLane="0" via=":10_2_0" tl="10" linkIndex="2" dir="r" state="o"/>
    <connection from="11" to="-13" fromLane="0" toLane="0" via=":10_3_0" tl="10" linkIndex="3" dir="l" state="o"/>
    <connection from="13" to="-11" fromLane="0" toLane="0" via=":10_4_0" tl="10" linkIndex="4" dir="r" state="O"/>
    <connection from="13" to="589" fromLane="0" toLane="0" via=":10_5_0" tl="10" linkIndex="5" dir="R" state="O"/>
    <connection from="178" to="-184" fromLane="0" toLane="0" via=":177_0_0" tl="177" linkIndex="0" dir="r" state="O"/>
    <connection from="178" to="187" fromLane="0" toLane="0" via=":177_1_0" tl="177" linkIndex="1" dir="s" state="O"/>
    <connection from="184" to="187" fromLane="0" toLane="0" via=":177_4_0" tl="177" linkIndex="4" dir="r" state="o"/>
    <connection from="184" to="-178" fromLane="0" toLane="0" via=":177_5_0" tl="177" linkIndex="5" dir="l" state="o"/>
    <connection from="187" to="405" fromLane="0" toLane="0" via=":186_0_0" tl="186" linkIndex="0" dir="r" state="o"/>
    <connection from="187" to="218" fromLane="0" toLane="0" via=":186_1_0" tl="186" linkIndex="1" dir="l" state="o"/>
    <connection from="196" to="212" fromLane="0" toLane="0" via=":195_9_0" tl="195" linkIndex="9" dir="r" state="o"/>
    <connection from="196" to="210" fromLane="0" toLane="0" via=":195_10_0" tl="195" linkIndex="10" dir="s" state="o"/>
    <connection from="196" to="204" fromLane="0" toLane="0" via=":195_11_0" tl="195" linkIndex="11" dir="l" state="o"/>
    <connection from="204" to="220" fromLane="0" toLane="0" via=":203_6_0" tl="203" linkIndex="6" dir="r" state="o"/>
    <connection from="204" to="222" fromLane="0" toLane="0" via=":203_7_0" tl="203" linkIndex="7" dir="R" state="o"/>
    <connection from="204" to="226" fromLane="0" toLane="0" via=":203_8_0" tl="203" linkIndex="8" dir="l" state="o"/>
    <connection from="210" to="-235" fromLane="0" toLane="0" via=":209_2_0" tl="209" linkIndex="2" dir="L" state="O"/>
    <connection from="210" to="-220" fromLane="0" toLane="0" via=":209_3_0" tl="209" linkIndex="3" dir="l" state="o"/>
    <connection from="212" to="-218" fromLane="0" toLane="0" via=":211_0_0" dir="r" state="M"/>
    <connection from="218" to="-212" fromLane="0" toLane="0" via=":211_1_0" dir="l" state="M"/>
    <connection from="220" to="-210" fromLane="0" toLane="0" via=":209_4_0" tl="209" linkIndex="4" dir="r" state="o"/>
    <connection from="220" to="-235" fromLane="0" toLane="0" via=":209_5_0" tl="209" linkIndex="5" dir="l" state="o"/>
    <connection from="222" to="235" fromLane="0" toLane="0" via=":221_4_0" tl="221" linkIndex="4" dir="r" state="O"/>
    <connection from="222" to="239" fromLane="0" toLane="0" via=":221_5_0" tl="221" linkIndex="5" dir="s" state="O"/>
    <connection from="226" to="247" fromLane="0" toLane="0" via=":225_2_0" tl="225" linkIndex="2" dir="r" state="O"/>
    <connection from="226" to="249" fromLane="0" toLane="0" via=":225_3_0" tl="225" linkIndex="3" dir="s" state="O"/>
    <connection from="235" to="-220" fromLane="0" toLane="0" via=":209_0_0" tl="209" linkIndex="0" dir="r" state="O"/>
    <connection from="235" to="-210" fromLane="0" toLane="0" via=":209_1_0" tl="209" linkIndex="1" dir="R" state="O"/>
    <connection from="247" to="373" fromLane="0" toLane="0" via=":246_2_0" tl="246" linkIndex="2" dir="r" state="o"/>
    <connection from="247" to="361" fromLane="0" toLane="0" via=":246_3_0" tl="246" linkIndex="3" dir="l" state="o"/>
    <connection from="249" to="-361" fromLane="0" toLane="0" via=":248_6_0" tl="248" linkIndex="6" dir="r" state="O"/>
    <connection from="249" to="395" fromLane="0" toLane="0" via=":248_7_0" tl="248" linkIndex="7" dir="R" state="O"/>
    <connection from="249" to="-356" fromLane="0" toLane="0" via=":248_8_0" tl="248" linkIndex="8" dir="s" state="O"/>
    <connection from="3" to="41" fromLane="0" toLane="0" via=":2_9_0" tl="2" linkIndex="9" dir="r" state="o"/>
    <connection from="3" to="356" fromLane="0" toLane="0" via=":2_10_0" tl="2" linkIndex="10" dir="s" state="o"/>
    <connection from="3" to="451" fromLane="0" toLane="0" via=":2_11_0" tl="2" linkIndex="11" dir="l" state="o"/>
    <connection from="356" to="-249" fromLane="0" toLane="0" via=":248_9_0" tl="248" linkIndex="9" dir="s" state="O"/>
    <connection from="356" to="-361" fromLane="0" toLane="0" via=":248_10_0" tl="248" linkIndex="10" dir="L" state="o"/>
    <connection from="356" to="395" fromLane="0" toLane="0" via=":248_11_0" tl="248" linkIndex="11" dir="l" state="o"/>
    <connection from="361" to="395" fromLane="0" toLane="0" via=":248_3_0" tl="248" linkIndex="3" dir="r" state="o"/>
    <connection from="361" to="-356" fromLane="0" toLane="0" via=":248_4_0" tl="248" linkIndex="4" dir="R" state="o"/>
    <connection from="361" to="-249" fromLane="0" toLane="0" via=":248_5_0" tl="248" linkIndex="5" dir="l" state="o"/>
    <connection from="37" to="46" fromLane="0" toLane="0" via=":36_9_0" tl="36" linkIndex="9" dir="r" state="o"/>
    <connection from="37" to="52" fromLane="0" toLane="0" via=":36_10_0" tl="36" linkIndex="10" dir="s" state="o"/>
    <connection from="37" to="-41" fromLane="0" toLane="0" via=":36_11_0" tl="36" linkIndex="11" dir="l" state="o"/>
    <connection from="395" to="415" fromLane="0" toLane="0" via=":394_6_0" tl="394" linkIndex="6" dir="r" state="O"/>
    <connection from="395" to="445" fromLane="0" toLane="0" via=":394_7_0" tl="394" linkIndex="7" dir="s" state="O"/>
    <connection from="395" to="413" fromLane="0" toLane="0" via=":394_8_0" tl="394" linkIndex="8" dir="l" state="o"/>
    <connection from="403" to="456" fromLane="0" toLane="0" via=":402_0_0" tl="402" linkIndex="0" dir="s" state="O"/>
    <connection from="403" to="-405" fromLane="0" toLane="0" via=":402_1_0" tl="402" linkIndex="1" dir="l" state="o"/>
    <connection from="405" to="-403" fromLane="0" toLane="0" via=":402_2_0" tl="402" linkIndex="2" dir="r" state="o"/>
    <connection from="405" to="456" fromLane="0" toLane="0" via=":402_3_0" tl="402" linkIndex="3" dir="l" state="o"/>
    <connection from="41" to="-37" fromLane="0" toLane="0" via=":36_0_0" tl="36" linkIndex="0" dir="r" state="O"/>
    <connection from="41" to="46" fromLane="0" toLane="0" via=":36_1_0" tl="36" linkIndex="1" dir="s" state="O"/>
    <connection from="41" to="52" fromLane="0" toLane="0" via=":36_2_0" tl="36" linkIndex="2" dir="l" state="o"/>
    <connection from="413" to="466" fromLane="0" toLane="0" via=":412_4_0" tl="412" linkIndex="4" dir="r" state="o"/>
    <connection from="413" to="480" fromLane="0" toLane="0" via=":412_5_0" tl="412" linkIndex="5" dir="s" state="o"/>
    <connection from="413" to="460" fromLane="0" toLane="0" via=":412_6_0" tl="412" linkIndex="6" dir="L" state="o"/>
    <connection from="413" to="-451" fromLane="0" toLane="0" via=":412_7_0" tl="412" linkIndex="7" dir="l" state="o"/>
    <connection from="415" to="859" fromLane="0" toLane="0" via=":414_1_0" dir="s" state="M"/>
    <connection from="445" to="583" fromLane="0" toLane="0" via=":444_0_0" dir="l" state="M"/>
    <connection from="451" to="-413" fromLane="0" toLane="0" via=":412_8_0" tl="412" linkIndex="8" dir="r" state="O"/>
    <connection from="451" to="466" fromLane="0" toLane="0" via=":412_9_0" tl="412" linkIndex="9" dir="s" state="O"/>
    <connection from="451" to="480" fromLane="0" toLane="0" via=":412_10_0" tl="412" linkIndex="10" dir="L" state="o"/>
    <connection from="451" to="460" fromLane="0" toLane="0" via=":412_11_0" tl="412" linkIndex="11" dir="l" state="o"/>
    <connection from="456" to="601" fromLane="0" toLane="0" via=":455_0_0" tl="455" linkIndex="0" dir="r" state="O"/>
    <connection from="456" to="593" fromLane="0" toLane="0" via=":455_1_0" tl="455" linkIndex="1" dir="s" state="O"/>
    <connection from="456" to="599" fromLane="0" toLane="0" via=":455_2_0" tl="455" linkIndex="2" dir="l" state="o"/>
    <connection from="457" to="37" fromLane="0" toLane="0" via=":4_6_0" tl="4" linkIndex="6" dir="r" state="O"/>
    <connection from="457" to="-5" fromLane="0" toLane="0" via=":4_7_0" tl="4" linkIndex="7" dir="R" state="O"/>
    <connection from="457" to="13" fromLane="0" toLane="0" via=":4_8_0" tl="4" linkIndex="8" dir="s" state="O"/>
    <connection from="46" to="457" fromLane="0" toLane="0" via=":45_0_0" tl="45" linkIndex="0" dir="r" state="O"/>
    <connection from="46" to="403" fromLane="0" toLane="0" via=":45_1_0" tl="45" linkIndex="1" dir="s" state="O"/>
    <connection from="46" to="184" fromLane="0" toLane="0" via=":45_2_0" tl="45" linkIndex="2" dir="l" state="o"/>
    <connection from="460" to="-9" fromLane="0" toLane="0" via=":8_0_0" dir="l" state="M"/>
    <connection from="466" to="-583" fromLane="0" toLane="0" via=":465_1_0" dir="r" state="M"/>
    <connection from="480" to="-589" fromLane="0" toLane="0" via=":479_0_0" dir="l" state="M"/>
    <connection from="5" to="13" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="o"/>
    <connection from="5" to="-457" fromLane="0" toLane="0" via=":4_1_0" tl="4" linkIndex="1" dir="L" state="o"/>
    <connection from="5" to="37" fromLane="0" toLane="0" via=":4_2_0" tl="4" linkIndex="2" dir="l" state="o"/>
    <connection from="52" to="178" fromLane="0" toLane="0" via=":51_4_0" tl="51" linkIndex="4" dir="r" state="O"/>
    <connection from="52" to="196" fromLane="0" toLane="0" via=":51_5_0" tl="51" linkIndex="5" dir="s" state="O"/>
    <connection from="583" to="-466" fromLane="0" toLane="0" via=":465_0_0" dir="l" state="M"/>
    <connection from="589" to="-480" fromLane="0" toLane="0" via=":479_1_0" dir="r" state="M"/>
    <connection from="593" to="716" fromLane="0" toLane="0" via=":592_0_0" tl="592" linkIndex="0" dir="r" state="O"/>
    <connection from="593" to="718" fromLane="0" toLane="0" via=":592_1_0" tl="592" linkIndex="1" dir="s" state="O"/>
    <connection from="593" to="715" fromLane="0" toLane="0" via=":592_2_0" tl="592" linkIndex="2" dir="l" state="o"/>
    <connection from="599" to="-715" fromLane="0" toLane="0" via=":598_4_0" tl="598" linkIndex="4" dir="r" state="O"/>
    <connection from="599" to="724" fromLane="0" toLane="0" via=":598_5_0" tl="598" linkIndex="5" dir="s" state="O"/>
    <connection from="601" to="726" fromLane="0" toLane="0" via=":600_4_0" tl="600" linkIndex="4" dir="r" state="o"/>
    <connection from="601" to="748" fromLane="0" toLane="0" via=":600_5_0" tl="600" linkIndex="5" dir="s" state="o"/>
    <connection from="601" to="728" fromLane="0" toLane="0" via=":600_6_0" tl="600" linkIndex="6" dir="L" state="o"/>
    <connection from="601" to="-716" fromLane="0" toLane="0" via=":600_7_0" tl="600" linkIndex="7" dir="l" state="o"/>
    <connection from="715" to="724" fromLane="0" toLane="0" via=":598_2_0" tl="598" linkIndex="2" dir="r" state="o"/>
    <connection from="715" to="-599" fromLane="0" toLane="0" via=":598_3_0" tl="598" linkIndex="3" dir="l" state="o"/>
    <connection from="716" to="-601" fromLane="0" toLane="0" via=":600_8_0" tl="600" linkIndex="8" dir="r" state="o"/>
    <connection from="716" to="726" fromLane="0" toLane="0" via=":600_9_0" tl="600" linkIndex="9" dir="R" state="o"/>
    <connection from="716" to="748" fromLane="0" toLane="0" via=":600_10_0" tl="600" linkIndex="10" dir="L" state="o"/>
    <connection from="716" to="728" fromLane="0" toLane="0" via=":600_11_0" tl="600" linkIndex="11" dir="l" state="o"/>
    <connection from="718" to="868" fromLane="0" toLane="0" via=":717_0_0" tl="717" linkIndex="0" dir="r" state="O"/>
    <connection from="718" to="872" fromLane="0" toLane="0" via=":717_1_0" tl="717" linkIndex="1" dir="s" state="O"/>
    <connection from="724" to="876" fromLane="0" toLane="0" via=":723_4_0" tl="723" linkIndex="4" dir="r" state="O"/>
    <connection from="724" to="878" fromLane="0" toLane="0" via=":723_5_0" tl="723" linkIndex="5" dir="s" state="O"/>
    <connection from="728" to="-868" fromLane="0" toLane="0" via=":727_0_0" dir="l" state="M"/>
    <connection from="868" to="-728" fromLane="0" toLane="0" via=":727_1_0" dir="r" state="M"/>
    <connection from="9" to="-460" fromLane="0" toLane="0" via=":8_1_0" dir="r" state="M"/>

    <connection from=":1_0" to="11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_2" to="3" fromLane="0" toLane="0" via=":1_12_0" dir="l" state="m"/>
    <connection from=":1_12" to="3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="5" fromLane="0" toLane="0" via=":1_13_0" dir="l" state="m"/>
    <connection from=":1_13" to="5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_6" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_8" to="11" fromLane="0" toLane="0" via=":1_14_0" dir="l" state="m"/>
    <connection from=":1_14" to="11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_9" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_10" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_11" to="9" fromLane="0" toLane="0" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_0" to="-13" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":10_1" to="-11" fromLane="0" toLane="0" via=":10_6_0" dir="l" state="m"/>
    <connection from=":10_6" to="-11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_2" to="589" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_3" to="-13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_4" to="-11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_5" to="589" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":177_0" to="-184" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":177_1" to="187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":177_2" to="-178" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":177_3" to="-184" fromLane="0" toLane="0" via=":177_6_0" dir="l" state="m"/>
    <connection from=":177_6" to="-184" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":177_4" to="187" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":177_5" to="-178" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":186_0" to="405" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":186_1" to="218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":186_2" to="-187" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":186_3" to="405" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_4" to="218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":186_5" to="-187" fromLane="0" toLane="0" via=":186_6_0" dir="l" state="m"/>
    <connection from=":186_6" to="-187" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":195_0" to="-196" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":195_1" to="212" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":195_2" to="210" fromLane="0" toLane="0" via=":195_12_0" dir="l" state="m"/>
    <connection from=":195_12" to="210" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":195_3" to="204" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":195_4" to="-196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":195_5" to="212" fromLane="0" toLane="0" via=":195_13_0" dir="l" state="m"/>
    <connection from=":195_13" to="212" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":195_6" to="210" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":195_7" to="204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":195_8" to="-196" fromLane="0" toLane="0" via=":195_14_0" dir="l" state="m"/>
    <connection from=":195_14" to="-196" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":195_9" to="212" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":195_10" to="210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":195_11" to="204" fromLane="0" toLane="0" via=":195_15_0" dir="l" state="m"/>
    <connection from=":195_15" to="204" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="356" fromLane="0" toLane="0" via=":2_12_0" dir="l" state="m"/>
    <connection from=":2_12" to="356" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_3" to="451" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="41" fromLane="0" toLane="0" via=":2_13_0" dir="l" state="m"/>
    <connection from=":2_13" to="41" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_6" to="356" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_7" to="451" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_8" to="-3" fromLane="0" toLane="0" via=":2_14_0" dir="l" state="m"/>
    <connection from=":2_14" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_9" to="41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_10" to="356" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_11" to="451" fromLane="0" toLane="0" via=":2_15_0" dir="l" state="m"/>
    <connection from=":2_15" to="451" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203_0" to="226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203_1" to="-204" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":203_2" to="220" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203_3" to="222" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203_4" to="226" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":203_5" to="-204" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203_6" to="220" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203_7" to="222" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":203_8" to="226" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203_9" to="-204" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203_10" to="220" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":203_11" to="222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":209_0" to="-220" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":209_1" to="-210" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":209_2" to="-235" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":209_3" to="-220" fromLane="0" toLane="0" via=":209_6_0" dir="l" state="m"/>
    <connection from=":209_6" to="-220" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":209_4" to="-210" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":209_5" to="-235" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":211_0" to="-218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":211_1" to="-212" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":221_0" to="-222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":221_1" to="235" fromLane="0" toLane="0" via=":221_6_0" dir="l" state="m"/>
    <connection from=":221_6" to="235" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":221_2" to="239" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":221_3" to="-222" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":221_4" to="235" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":221_5" to="239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_0" to="249" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":225_1" to="-226" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":225_2" to="247" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":225_3" to="249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_4" to="-226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_5" to="247" fromLane="0" toLane="0" via=":225_6_0" dir="l" state="m"/>
    <connection from=":225_6" to="247" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_0" to="361" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":246_1" to="-247" fromLane="0" toLane="0" via=":246_6_0" dir="l" state="m"/>
    <connection from=":246_6" to="-247" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_2" to="373" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_3" to="361" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_4" to="-247" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_5" to="373" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":248_0" to="-356" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":248_1" to="-249" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":248_2" to="-361" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":248_3" to="395" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":248_4" to="-356" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":248_5" to="-249" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":248_6" to="-361" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":248_7" to="395" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":248_8" to="-356" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_9" to="-249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_10" to="-361" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":248_11" to="395" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_0" to="-37" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_1" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_2" to="52" fromLane="0" toLane="0" via=":36_12_0" dir="l" state="m"/>
    <connection from=":36_12" to="52" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_3" to="-41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_4" to="-37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_5" to="46" fromLane="0" toLane="0" via=":36_13_0" dir="l" state="m"/>
    <connection from=":36_13" to="46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_6" to="52" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_7" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_8" to="-37" fromLane="0" toLane="0" via=":36_14_0" dir="l" state="m"/>
    <connection from=":36_14" to="-37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_9" to="46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_10" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_11" to="-41" fromLane="0" toLane="0" via=":36_15_0" dir="l" state="m"/>
    <connection from=":36_15" to="-41" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":394_0" to="413" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":394_1" to="-395" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":394_2" to="415" fromLane="0" toLane="0" via=":394_12_0" dir="l" state="m"/>
    <connection from=":394_12" to="415" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":394_3" to="445" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":394_4" to="413" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":394_5" to="-395" fromLane="0" toLane="0" via=":394_13_0" dir="l" state="m"/>
    <connection from=":394_13" to="-395" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":394_6" to="415" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":394_7" to="445" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":394_8" to="413" fromLane="0" toLane="0" via=":394_14_0" dir="l" state="m"/>
    <connection from=":394_14" to="413" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":394_9" to="-395" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":394_10" to="415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":394_11" to="445" fromLane="0" toLane="0" via=":394_15_0" dir="l" state="m"/>
    <connection from=":394_15" to="445" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_1" to="-457" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_2" to="37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_3" to="-5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_4" to="13" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4_5" to="-457" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_6" to="37" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_7" to="-5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4_8" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_9" to="-457" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_10" to="37" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_11" to="-5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":402_0" to="456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":402_1" to="-405" fromLane="0" toLane="0" via=":402_6_0" dir="l" state="m"/>
    <connection from=":402_6" to="-405" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":402_2" to="-403" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":402_3" to="456" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":402_4" to="-405" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":402_5" to="-403" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":412_0" to="480" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":412_1" to="460" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":412_2" to="-451" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":412_3" to="-413" fromLane="0" toLane="0" via=":412_20_0" dir="l" state="m"/>
    <connection from=":412_20" to="-413" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":412_4" to="466" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":412_5" to="480" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":412_6" to="460" fromLane="0" toLane="0" via=":412_21_0" dir="L" state="m"/>
    <connection from=":412_21" to="460" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":412_7" to="-451" fromLane="0" toLane="0" via=":412_22_0" dir="l" state="m"/>
    <connection from=":412_22" to="-451" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":412_8" to="-413" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":412_9" to="466" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":412_10" to="480" fromLane="0" toLane="0" via=":412_23_0" dir="L" state="m"/>
    <connection from=":412_23" to="480" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":412_11" to="460" fromLane="0" toLane="0" via=":412_24_0" dir="l" state="m"/>
    <connection from=":412_24" to="460" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":412_12" to="-451" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":412_13" to="-413" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":412_14" to="466" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":412_15" to="480" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":412_16" to="460" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":412_17" to="-451" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":412_18" to="-413" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":412_19" to="466" fromLane="0" toLane="0" via=":412_25_0" dir="l" state="m"/>
    <connection from=":412_25" to="466" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":414_0" to="-415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":414_1" to="859" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":444_0" to="583" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":444_1" to="-445" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_0" to="457" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_1" to="403" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_2" to="184" fromLane="0" toLane="0" via=":45_12_0" dir="l" state="m"/>
    <connection from=":45_12" to="184" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_3" to="-46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_4" to="457" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":45_5" to="403" fromLane="0" toLane="0" via=":45_13_0" dir="l" state="m"/>
    <connection from=":45_13" to="403" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_6" to="184" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_7" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_8" to="457" fromLane="0" toLane="0" via=":45_14_0" dir="l" state="m"/>
    <connection from=":45_14" to="457" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_9" to="403" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_10" to="184" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":45_11" to="-46" fromLane="0" toLane="0" via=":45_15_0" dir="l" state="m"/>
    <connection from=":45_15" to="-46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":455_0" to="601" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":455_1" to="593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":455_2" to="599" fromLane="0" toLane="0" via=":455_12_0" dir="l" state="m"/>
    <connection from=":455_12" to="599" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":455_3" to="-456" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":455_4" to="601" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":455_5" to="593" fromLane="0" toLane="0" via=":455_13_0" dir="l" state="m"/>
    <connection from=":455_13" to="593" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":455_6" to="599" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":455_7" to="-456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":455_8" to="601" fromLane="0" toLane="0" via=":455_14_0" dir="l" state="m"/>
    <connection from=":455_14" to="601" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":455_9" to="593" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":455_10" to="599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":455_11" to="-456" fromLane="0" toLane="0" via=":455_15_0" dir="l" state="m"/>
    <connection from=":455_15" to="-456" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":465_0" to="-466" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":465_1" to="-583" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":479_0" to="-589" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":479_1" to="-480" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_0" to="-52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_1" to="178" fromLane="0" toLane="0" via=":51_6_0" dir="l" state="m"/>
    <connection from=":51_6" to="178" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_2" to="196" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_3" to="-52" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_4" to="178" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_5" to="196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_0" to="716" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_1" to="718" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_2" to="715" fromLane="0" toLane="0" via=":592_12_0" dir="l" state="m"/>
    <connection from=":592_12" to="715" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":592_3" to="-593" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_4" to="716" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":592_5" to="718" fromLane="0" toLane="0" via=":592_13_0" dir="l" state="m"/>
    <connection from=":592_13" to="718" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":592_6" to="715" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_7" to="-593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_8" to="716" fromLane="0" toLane="0" via=":592_14_0" dir="l" state="m"/>
    <connection from=":592_14" to="716" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":592_9" to="718" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_10" to="715" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":592_11" to="-593" fromLane="0" toLane="0" via=":592_15_0" dir="l" state="m"/>
    <connection from=":592_15" to="-593" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":598_0" to="-599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":598_1" to="-715" fromLane="0" toLane="0" via=":598_6_0" dir="l" state="m"/>
    <connection from=":598_6" to="-715" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":598_2" to="724" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":598_3" to="-599" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":598_4" to="-715" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":598_5" to="724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_0" to="748" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_1" to="728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_2" to="-716" fromLane="0" toLane="0" via=":600_20_0" dir="L" state="m"/>
    <connection from=":600_20" to="-716" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":600_3" to="-601" fromLane="0" toLane="0" via=":600_21_0" dir="l" state="m"/>
    <connection from=":600_21" to="-601" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_4" to="726" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_5" to="748" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_6" to="728" fromLane="0" toLane="0" via=":600_22_0" dir="L" state="m"/>
    <connection from=":600_22" to="728" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":600_7" to="-716" fromLane="0" toLane="0" via=":600_23_0" dir="l" state="m"/>
    <connection from=":600_23" to="-716" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_8" to="-601" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_9" to="726" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":600_10" to="748" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":600_11" to="728" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_12" to="-716" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_13" to="-601" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":600_14" to="726" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_15" to="748" fromLane="0" toLane="0" via=":600_24_0" dir="l" state="m"/>
    <connection from=":600_24" to="748" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_16" to="728" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_17" to="-716" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":600_18" to="-601" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_19" to="726" fromLane="0" toLane="0" via=":600_25_0" dir="l" state="m"/>
    <connection from=":600_25" to="726" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":717_0" to="868" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":717_1" to="872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":717_2" to="-718" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":717_3" to="868" fromLane="0" toLane="0" via=":717_6_0" dir="l" state="m"/>
    <connection from=":717_6" to="868" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":717_4" to="872" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":717_5" to="-718" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":723_0" to="-724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":723_1" to="876" fromLane="0" toLane="0" via=":723_6_0" dir="l" state="m"/>
    <connection from=":723_6" to="876" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":723_2" to="878" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":723_3" to="-724" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":723_4" to="876" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":723_5" to="878" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":727_0" to="-868" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":727_1" to="-728" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_0" to="-9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_1" to="-460" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
