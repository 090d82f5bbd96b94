<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1800.00,1800.00" origBoundary="0.00,0.00,1800.00,1800.00" projParameter="!"/>
    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" width="3.20" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" width="3.20" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" width="3.20" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" width="3.20" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,210.40 -4.80,189.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,210.40 -1.60,189.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,210.40 -0.89,205.44"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,205.44 -0.85,205.15 1.40,201.40 5.15,199.15 10.40,198.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,204.80 7.95,205.15 6.20,206.20 5.15,207.95 4.80,210.40"/>
        <lane id=":A1_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,201.60 6.55,202.15 3.80,203.80 2.15,206.55 1.60,210.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,201.60 5.15,200.85 1.40,198.60 -0.85,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,189.60 5.15,192.05 6.20,193.80 7.95,194.85 10.40,195.20"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,189.60 4.80,210.40"/>
        <lane id=":A1_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,189.60 1.60,210.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,410.40 -4.80,389.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,410.40 -0.89,405.44"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,405.44 -0.85,405.15 1.40,401.40 5.15,399.15 10.40,398.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
        <lane id=":A2_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,401.60 6.55,402.15 3.80,403.80 2.15,406.55 1.60,410.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,401.60 5.15,400.85 1.40,398.60 -0.85,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,389.60 5.15,392.05 6.20,393.80 7.95,394.85 10.40,395.20"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,389.60 4.80,410.40"/>
        <lane id=":A2_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,610.40 -4.80,589.60"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,610.40 -1.60,589.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,610.40 -0.89,605.44"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,605.44 -0.85,605.15 1.40,601.40 5.15,599.15 10.40,598.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,604.80 7.95,605.15 6.20,606.20 5.15,607.95 4.80,610.40"/>
        <lane id=":A3_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,601.60 6.55,602.15 3.80,603.80 2.15,606.55 1.60,610.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,601.60 5.15,600.85 1.40,598.60 -0.85,594.85 -1.60,589.60"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,589.60 5.15,592.05 6.20,593.80 7.95,594.85 10.40,595.20"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,589.60 4.80,610.40"/>
        <lane id=":A3_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,589.60 1.60,610.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,810.40 -4.80,789.60"/>
        <lane id=":A4_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,810.40 -1.60,789.60"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,810.40 -0.89,805.44"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,805.44 -0.85,805.15 1.40,801.40 5.15,799.15 10.40,798.40"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,804.80 7.95,805.15 6.20,806.20 5.15,807.95 4.80,810.40"/>
        <lane id=":A4_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,801.60 6.55,802.15 3.80,803.80 2.15,806.55 1.60,810.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,801.60 5.15,800.85 1.40,798.60 -0.85,794.85 -1.60,789.60"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,789.60 5.15,792.05 6.20,793.80 7.95,794.85 10.40,795.20"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,789.60 4.80,810.40"/>
        <lane id=":A4_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,789.60 1.60,810.40"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,1010.40 -4.80,989.60"/>
        <lane id=":A5_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,1010.40 -1.60,989.60"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,1010.40 -0.89,1005.44"/>
    </edge>
    <edge id=":A5_9" function="internal">
        <lane id=":A5_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,1005.44 -0.85,1005.15 1.40,1001.40 5.15,999.15 10.40,998.40"/>
    </edge>
    <edge id=":A5_3" function="internal">
        <lane id=":A5_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,1004.80 7.95,1005.15 6.20,1006.20 5.15,1007.95 4.80,1010.40"/>
        <lane id=":A5_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,1001.60 6.55,1002.15 3.80,1003.80 2.15,1006.55 1.60,1010.40"/>
    </edge>
    <edge id=":A5_5" function="internal">
        <lane id=":A5_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,1001.60 5.15,1000.85 1.40,998.60 -0.85,994.85 -1.60,989.60"/>
    </edge>
    <edge id=":A5_6" function="internal">
        <lane id=":A5_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,989.60 5.15,992.05 6.20,993.80 7.95,994.85 10.40,995.20"/>
    </edge>
    <edge id=":A5_7" function="internal">
        <lane id=":A5_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,989.60 4.80,1010.40"/>
        <lane id=":A5_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,989.60 1.60,1010.40"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,1210.40 -4.80,1189.60"/>
        <lane id=":A6_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,1210.40 -1.60,1189.60"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,1210.40 -0.89,1205.44"/>
    </edge>
    <edge id=":A6_9" function="internal">
        <lane id=":A6_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,1205.44 -0.85,1205.15 1.40,1201.40 5.15,1199.15 10.40,1198.40"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,1204.80 7.95,1205.15 6.20,1206.20 5.15,1207.95 4.80,1210.40"/>
        <lane id=":A6_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,1201.60 6.55,1202.15 3.80,1203.80 2.15,1206.55 1.60,1210.40"/>
    </edge>
    <edge id=":A6_5" function="internal">
        <lane id=":A6_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,1201.60 5.15,1200.85 1.40,1198.60 -0.85,1194.85 -1.60,1189.60"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,1189.60 5.15,1192.05 6.20,1193.80 7.95,1194.85 10.40,1195.20"/>
    </edge>
    <edge id=":A6_7" function="internal">
        <lane id=":A6_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,1189.60 4.80,1210.40"/>
        <lane id=":A6_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,1189.60 1.60,1210.40"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,1410.40 -4.80,1389.60"/>
        <lane id=":A7_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,1410.40 -1.60,1389.60"/>
    </edge>
    <edge id=":A7_2" function="internal">
        <lane id=":A7_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,1410.40 -0.89,1405.44"/>
    </edge>
    <edge id=":A7_9" function="internal">
        <lane id=":A7_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,1405.44 -0.85,1405.15 1.40,1401.40 5.15,1399.15 10.40,1398.40"/>
    </edge>
    <edge id=":A7_3" function="internal">
        <lane id=":A7_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,1404.80 7.95,1405.15 6.20,1406.20 5.15,1407.95 4.80,1410.40"/>
        <lane id=":A7_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,1401.60 6.55,1402.15 3.80,1403.80 2.15,1406.55 1.60,1410.40"/>
    </edge>
    <edge id=":A7_5" function="internal">
        <lane id=":A7_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,1401.60 5.15,1400.85 1.40,1398.60 -0.85,1394.85 -1.60,1389.60"/>
    </edge>
    <edge id=":A7_6" function="internal">
        <lane id=":A7_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,1389.60 5.15,1392.05 6.20,1393.80 7.95,1394.85 10.40,1395.20"/>
    </edge>
    <edge id=":A7_7" function="internal">
        <lane id=":A7_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,1389.60 4.80,1410.40"/>
        <lane id=":A7_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,1389.60 1.60,1410.40"/>
    </edge>
    <edge id=":A8_0" function="internal">
        <lane id=":A8_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,1610.40 -4.80,1589.60"/>
        <lane id=":A8_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,1610.40 -1.60,1589.60"/>
    </edge>
    <edge id=":A8_2" function="internal">
        <lane id=":A8_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,1610.40 -0.89,1605.44"/>
    </edge>
    <edge id=":A8_9" function="internal">
        <lane id=":A8_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,1605.44 -0.85,1605.15 1.40,1601.40 5.15,1599.15 10.40,1598.40"/>
    </edge>
    <edge id=":A8_3" function="internal">
        <lane id=":A8_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,1604.80 7.95,1605.15 6.20,1606.20 5.15,1607.95 4.80,1610.40"/>
        <lane id=":A8_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="10.40,1601.60 6.55,1602.15 3.80,1603.80 2.15,1606.55 1.60,1610.40"/>
    </edge>
    <edge id=":A8_5" function="internal">
        <lane id=":A8_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,1601.60 5.15,1600.85 1.40,1598.60 -0.85,1594.85 -1.60,1589.60"/>
    </edge>
    <edge id=":A8_6" function="internal">
        <lane id=":A8_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,1589.60 5.15,1592.05 6.20,1593.80 7.95,1594.85 10.40,1595.20"/>
    </edge>
    <edge id=":A8_7" function="internal">
        <lane id=":A8_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,1589.60 4.80,1610.40"/>
        <lane id=":A8_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,1589.60 1.60,1610.40"/>
    </edge>
    <edge id=":A9_0" function="internal">
        <lane id=":A9_0_0" index="0" speed="8.96" length="18.06" width="3.20" shape="6.40,1804.80 1.50,1804.10 -2.00,1802.00 -4.10,1798.50 -4.80,1793.60"/>
        <lane id=":A9_0_1" index="1" speed="7.66" length="12.90" width="3.20" shape="6.40,1801.60 2.90,1801.10 0.40,1799.60 -1.10,1797.10 -1.60,1793.60"/>
    </edge>
    <edge id=":A9_2" function="internal">
        <lane id=":A9_2_0" index="0" speed="3.90" length="2.58" width="3.20" shape="4.80,1793.60 4.90,1794.30 5.20,1794.80 5.70,1795.10 6.40,1795.20"/>
        <lane id=":A9_2_1" index="1" speed="6.08" length="7.74" width="3.20" shape="1.60,1793.60 1.90,1795.70 2.80,1797.20 4.30,1798.10 6.40,1798.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,10.40 194.85,7.95 193.80,6.20 192.05,5.15 189.60,4.80"/>
        <lane id=":B0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="198.40,10.40 197.85,6.55 196.20,3.80 193.45,2.15 189.60,1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="198.40,10.40 199.15,5.15 201.40,1.40 205.15,-0.85 210.40,-1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,4.80 207.95,5.15 206.20,6.20 205.15,7.95 204.80,10.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,4.80 189.60,4.80"/>
        <lane id=":B0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,-4.80 210.40,-4.80"/>
        <lane id=":B0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,-1.60 194.56,-0.89"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,-0.89 194.85,-0.85 198.60,1.40 200.85,5.15 201.60,10.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,410.40 195.20,389.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,410.40 198.40,389.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,401.60 205.44,400.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,400.89 205.15,400.85 201.40,398.60 199.15,394.85 198.40,389.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,389.60 205.15,392.05 206.20,393.80 207.95,394.85 210.40,395.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,389.60 204.80,410.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,389.60 201.60,410.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,389.60 200.89,394.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,394.56 200.85,394.85 198.60,398.60 194.85,400.85 189.60,401.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,395.20 192.05,394.85 193.80,393.80 194.85,392.05 195.20,389.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,395.20 210.40,395.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,398.40 194.56,399.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,399.11 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,610.40 194.85,607.95 193.80,606.20 192.05,605.15 189.60,604.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,610.40 195.20,589.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,610.40 198.40,589.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,610.40 199.11,605.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,605.44 199.15,605.15 201.40,601.40 205.15,599.15 210.40,598.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,604.80 207.95,605.15 206.20,606.20 205.15,607.95 204.80,610.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,604.80 189.60,604.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,601.60 189.60,601.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,601.60 205.44,600.89"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,600.89 205.15,600.85 201.40,598.60 199.15,594.85 198.40,589.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,589.60 205.15,592.05 206.20,593.80 207.95,594.85 210.40,595.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,589.60 204.80,610.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,589.60 201.60,610.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,589.60 200.89,594.56"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,594.56 200.85,594.85 198.60,598.60 194.85,600.85 189.60,601.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,595.20 192.05,594.85 193.80,593.80 194.85,592.05 195.20,589.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,595.20 210.40,595.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,598.40 210.40,598.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,598.40 194.56,599.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,599.11 194.85,599.15 198.60,601.40 200.85,605.15 201.60,610.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,810.40 194.85,807.95 193.80,806.20 192.05,805.15 189.60,804.80"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,810.40 195.20,789.60"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,810.40 198.40,789.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,810.40 199.11,805.44"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,805.44 199.15,805.15 201.40,801.40 205.15,799.15 210.40,798.40"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,804.80 207.95,805.15 206.20,806.20 205.15,807.95 204.80,810.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,804.80 189.60,804.80"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,801.60 189.60,801.60"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,801.60 205.44,800.89"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,800.89 205.15,800.85 201.40,798.60 199.15,794.85 198.40,789.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,789.60 205.15,792.05 206.20,793.80 207.95,794.85 210.40,795.20"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,789.60 204.80,810.40"/>
        <lane id=":B4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,789.60 201.60,810.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,789.60 200.89,794.56"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,794.56 200.85,794.85 198.60,798.60 194.85,800.85 189.60,801.60"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,795.20 192.05,794.85 193.80,793.80 194.85,792.05 195.20,789.60"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,795.20 210.40,795.20"/>
        <lane id=":B4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,798.40 210.40,798.40"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,798.40 194.56,799.11"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,799.11 194.85,799.15 198.60,801.40 200.85,805.15 201.60,810.40"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,1010.40 194.85,1007.95 193.80,1006.20 192.05,1005.15 189.60,1004.80"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,1010.40 195.20,989.60"/>
        <lane id=":B5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,1010.40 198.40,989.60"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,1010.40 199.11,1005.44"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,1005.44 199.15,1005.15 201.40,1001.40 205.15,999.15 210.40,998.40"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,1004.80 207.95,1005.15 206.20,1006.20 205.15,1007.95 204.80,1010.40"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,1004.80 189.60,1004.80"/>
        <lane id=":B5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1001.60 189.60,1001.60"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,1001.60 205.44,1000.89"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,1000.89 205.15,1000.85 201.40,998.60 199.15,994.85 198.40,989.60"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,989.60 205.15,992.05 206.20,993.80 207.95,994.85 210.40,995.20"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,989.60 204.80,1010.40"/>
        <lane id=":B5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,989.60 201.60,1010.40"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,989.60 200.89,994.56"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,994.56 200.85,994.85 198.60,998.60 194.85,1000.85 189.60,1001.60"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,995.20 192.05,994.85 193.80,993.80 194.85,992.05 195.20,989.60"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,995.20 210.40,995.20"/>
        <lane id=":B5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,998.40 210.40,998.40"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,998.40 194.56,999.11"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,999.11 194.85,999.15 198.60,1001.40 200.85,1005.15 201.60,1010.40"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,1210.40 194.85,1207.95 193.80,1206.20 192.05,1205.15 189.60,1204.80"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,1210.40 195.20,1189.60"/>
        <lane id=":B6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,1210.40 198.40,1189.60"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,1210.40 199.11,1205.44"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,1205.44 199.15,1205.15 201.40,1201.40 205.15,1199.15 210.40,1198.40"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,1204.80 207.95,1205.15 206.20,1206.20 205.15,1207.95 204.80,1210.40"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,1204.80 189.60,1204.80"/>
        <lane id=":B6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1201.60 189.60,1201.60"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,1201.60 205.44,1200.89"/>
    </edge>
    <edge id=":B6_17" function="internal">
        <lane id=":B6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,1200.89 205.15,1200.85 201.40,1198.60 199.15,1194.85 198.40,1189.60"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,1189.60 205.15,1192.05 206.20,1193.80 207.95,1194.85 210.40,1195.20"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,1189.60 204.80,1210.40"/>
        <lane id=":B6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,1189.60 201.60,1210.40"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,1189.60 200.89,1194.56"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,1194.56 200.85,1194.85 198.60,1198.60 194.85,1200.85 189.60,1201.60"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,1195.20 192.05,1194.85 193.80,1193.80 194.85,1192.05 195.20,1189.60"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,1195.20 210.40,1195.20"/>
        <lane id=":B6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,1198.40 210.40,1198.40"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,1198.40 194.56,1199.11"/>
    </edge>
    <edge id=":B6_19" function="internal">
        <lane id=":B6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,1199.11 194.85,1199.15 198.60,1201.40 200.85,1205.15 201.60,1210.40"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,1410.40 194.85,1407.95 193.80,1406.20 192.05,1405.15 189.60,1404.80"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,1410.40 195.20,1389.60"/>
        <lane id=":B7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,1410.40 198.40,1389.60"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,1410.40 199.11,1405.44"/>
    </edge>
    <edge id=":B7_16" function="internal">
        <lane id=":B7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,1405.44 199.15,1405.15 201.40,1401.40 205.15,1399.15 210.40,1398.40"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,1404.80 207.95,1405.15 206.20,1406.20 205.15,1407.95 204.80,1410.40"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,1404.80 189.60,1404.80"/>
        <lane id=":B7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1401.60 189.60,1401.60"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,1401.60 205.44,1400.89"/>
    </edge>
    <edge id=":B7_17" function="internal">
        <lane id=":B7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,1400.89 205.15,1400.85 201.40,1398.60 199.15,1394.85 198.40,1389.60"/>
    </edge>
    <edge id=":B7_8" function="internal">
        <lane id=":B7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,1389.60 205.15,1392.05 206.20,1393.80 207.95,1394.85 210.40,1395.20"/>
    </edge>
    <edge id=":B7_9" function="internal">
        <lane id=":B7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,1389.60 204.80,1410.40"/>
        <lane id=":B7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,1389.60 201.60,1410.40"/>
    </edge>
    <edge id=":B7_11" function="internal">
        <lane id=":B7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,1389.60 200.89,1394.56"/>
    </edge>
    <edge id=":B7_18" function="internal">
        <lane id=":B7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,1394.56 200.85,1394.85 198.60,1398.60 194.85,1400.85 189.60,1401.60"/>
    </edge>
    <edge id=":B7_12" function="internal">
        <lane id=":B7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,1395.20 192.05,1394.85 193.80,1393.80 194.85,1392.05 195.20,1389.60"/>
    </edge>
    <edge id=":B7_13" function="internal">
        <lane id=":B7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,1395.20 210.40,1395.20"/>
        <lane id=":B7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,1398.40 210.40,1398.40"/>
    </edge>
    <edge id=":B7_15" function="internal">
        <lane id=":B7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,1398.40 194.56,1399.11"/>
    </edge>
    <edge id=":B7_19" function="internal">
        <lane id=":B7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,1399.11 194.85,1399.15 198.60,1401.40 200.85,1405.15 201.60,1410.40"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,1610.40 194.85,1607.95 193.80,1606.20 192.05,1605.15 189.60,1604.80"/>
    </edge>
    <edge id=":B8_1" function="internal">
        <lane id=":B8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,1610.40 195.20,1589.60"/>
        <lane id=":B8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,1610.40 198.40,1589.60"/>
    </edge>
    <edge id=":B8_3" function="internal">
        <lane id=":B8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,1610.40 199.11,1605.44"/>
    </edge>
    <edge id=":B8_16" function="internal">
        <lane id=":B8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,1605.44 199.15,1605.15 201.40,1601.40 205.15,1599.15 210.40,1598.40"/>
    </edge>
    <edge id=":B8_4" function="internal">
        <lane id=":B8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,1604.80 207.95,1605.15 206.20,1606.20 205.15,1607.95 204.80,1610.40"/>
    </edge>
    <edge id=":B8_5" function="internal">
        <lane id=":B8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,1604.80 189.60,1604.80"/>
        <lane id=":B8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1601.60 189.60,1601.60"/>
    </edge>
    <edge id=":B8_7" function="internal">
        <lane id=":B8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,1601.60 205.44,1600.89"/>
    </edge>
    <edge id=":B8_17" function="internal">
        <lane id=":B8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,1600.89 205.15,1600.85 201.40,1598.60 199.15,1594.85 198.40,1589.60"/>
    </edge>
    <edge id=":B8_8" function="internal">
        <lane id=":B8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,1589.60 205.15,1592.05 206.20,1593.80 207.95,1594.85 210.40,1595.20"/>
    </edge>
    <edge id=":B8_9" function="internal">
        <lane id=":B8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,1589.60 204.80,1610.40"/>
        <lane id=":B8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,1589.60 201.60,1610.40"/>
    </edge>
    <edge id=":B8_11" function="internal">
        <lane id=":B8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,1589.60 200.89,1594.56"/>
    </edge>
    <edge id=":B8_18" function="internal">
        <lane id=":B8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,1594.56 200.85,1594.85 198.60,1598.60 194.85,1600.85 189.60,1601.60"/>
    </edge>
    <edge id=":B8_12" function="internal">
        <lane id=":B8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,1595.20 192.05,1594.85 193.80,1593.80 194.85,1592.05 195.20,1589.60"/>
    </edge>
    <edge id=":B8_13" function="internal">
        <lane id=":B8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,1595.20 210.40,1595.20"/>
        <lane id=":B8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,1598.40 210.40,1598.40"/>
    </edge>
    <edge id=":B8_15" function="internal">
        <lane id=":B8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,1598.40 194.56,1599.11"/>
    </edge>
    <edge id=":B8_19" function="internal">
        <lane id=":B8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,1599.11 194.85,1599.15 198.60,1601.40 200.85,1605.15 201.60,1610.40"/>
    </edge>
    <edge id=":B9_0" function="internal">
        <lane id=":B9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,1804.80 189.60,1804.80"/>
        <lane id=":B9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1801.60 189.60,1801.60"/>
    </edge>
    <edge id=":B9_2" function="internal">
        <lane id=":B9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,1801.60 205.44,1800.89"/>
    </edge>
    <edge id=":B9_9" function="internal">
        <lane id=":B9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,1800.89 205.15,1800.85 201.40,1798.60 199.15,1794.85 198.40,1789.60"/>
    </edge>
    <edge id=":B9_3" function="internal">
        <lane id=":B9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,1789.60 205.15,1792.05 206.20,1793.80 207.95,1794.85 210.40,1795.20"/>
        <lane id=":B9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="201.60,1789.60 202.15,1793.45 203.80,1796.20 206.55,1797.85 210.40,1798.40"/>
    </edge>
    <edge id=":B9_5" function="internal">
        <lane id=":B9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="201.60,1789.60 200.85,1794.85 198.60,1798.60 194.85,1800.85 189.60,1801.60"/>
    </edge>
    <edge id=":B9_6" function="internal">
        <lane id=":B9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,1795.20 192.05,1794.85 193.80,1793.80 194.85,1792.05 195.20,1789.60"/>
    </edge>
    <edge id=":B9_7" function="internal">
        <lane id=":B9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,1795.20 210.40,1795.20"/>
        <lane id=":B9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,1798.40 210.40,1798.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,10.40 394.85,7.95 393.80,6.20 392.05,5.15 389.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="398.40,10.40 397.85,6.55 396.20,3.80 393.45,2.15 389.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="398.40,10.40 399.15,5.15 401.40,1.40 405.15,-0.85 410.40,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,4.80 407.95,5.15 406.20,6.20 405.15,7.95 404.80,10.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,4.80 389.60,4.80"/>
        <lane id=":C0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1.60 389.60,1.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,-4.80 410.40,-4.80"/>
        <lane id=":C0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,-1.60 410.40,-1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,-1.60 394.56,-0.89"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,-0.89 394.85,-0.85 398.60,1.40 400.85,5.15 401.60,10.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,201.60 405.44,200.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,200.89 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,198.40 394.56,199.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,199.11 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,610.40 394.85,607.95 393.80,606.20 392.05,605.15 389.60,604.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,610.40 395.20,589.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,610.40 398.40,589.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,610.40 399.11,605.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,605.44 399.15,605.15 401.40,601.40 405.15,599.15 410.40,598.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,604.80 407.95,605.15 406.20,606.20 405.15,607.95 404.80,610.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,604.80 389.60,604.80"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,601.60 389.60,601.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,601.60 405.44,600.89"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,600.89 405.15,600.85 401.40,598.60 399.15,594.85 398.40,589.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,589.60 405.15,592.05 406.20,593.80 407.95,594.85 410.40,595.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,589.60 404.80,610.40"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,589.60 401.60,610.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,589.60 400.89,594.56"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,594.56 400.85,594.85 398.60,598.60 394.85,600.85 389.60,601.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,595.20 392.05,594.85 393.80,593.80 394.85,592.05 395.20,589.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,595.20 410.40,595.20"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,598.40 410.40,598.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,598.40 394.56,599.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,599.11 394.85,599.15 398.60,601.40 400.85,605.15 401.60,610.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,810.40 394.85,807.95 393.80,806.20 392.05,805.15 389.60,804.80"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,810.40 395.20,789.60"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,810.40 398.40,789.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,810.40 399.11,805.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,805.44 399.15,805.15 401.40,801.40 405.15,799.15 410.40,798.40"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,804.80 407.95,805.15 406.20,806.20 405.15,807.95 404.80,810.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,804.80 389.60,804.80"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,801.60 389.60,801.60"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,801.60 405.44,800.89"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,800.89 405.15,800.85 401.40,798.60 399.15,794.85 398.40,789.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,789.60 405.15,792.05 406.20,793.80 407.95,794.85 410.40,795.20"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,789.60 404.80,810.40"/>
        <lane id=":C4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,789.60 401.60,810.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,789.60 400.89,794.56"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,794.56 400.85,794.85 398.60,798.60 394.85,800.85 389.60,801.60"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,795.20 392.05,794.85 393.80,793.80 394.85,792.05 395.20,789.60"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,795.20 410.40,795.20"/>
        <lane id=":C4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,798.40 410.40,798.40"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,798.40 394.56,799.11"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,799.11 394.85,799.15 398.60,801.40 400.85,805.15 401.60,810.40"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,1010.40 394.85,1007.95 393.80,1006.20 392.05,1005.15 389.60,1004.80"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,1010.40 395.20,989.60"/>
        <lane id=":C5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,1010.40 398.40,989.60"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,1010.40 399.11,1005.44"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,1005.44 399.15,1005.15 401.40,1001.40 405.15,999.15 410.40,998.40"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,1004.80 407.95,1005.15 406.20,1006.20 405.15,1007.95 404.80,1010.40"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,1004.80 389.60,1004.80"/>
        <lane id=":C5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1001.60 389.60,1001.60"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,1001.60 405.44,1000.89"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,1000.89 405.15,1000.85 401.40,998.60 399.15,994.85 398.40,989.60"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,989.60 405.15,992.05 406.20,993.80 407.95,994.85 410.40,995.20"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,989.60 404.80,1010.40"/>
        <lane id=":C5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,989.60 401.60,1010.40"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,989.60 400.89,994.56"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,994.56 400.85,994.85 398.60,998.60 394.85,1000.85 389.60,1001.60"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,995.20 392.05,994.85 393.80,993.80 394.85,992.05 395.20,989.60"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,995.20 410.40,995.20"/>
        <lane id=":C5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,998.40 410.40,998.40"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,998.40 394.56,999.11"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,999.11 394.85,999.15 398.60,1001.40 400.85,1005.15 401.60,1010.40"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,1210.40 394.85,1207.95 393.80,1206.20 392.05,1205.15 389.60,1204.80"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,1210.40 395.20,1189.60"/>
        <lane id=":C6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,1210.40 398.40,1189.60"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,1210.40 399.11,1205.44"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,1205.44 399.15,1205.15 401.40,1201.40 405.15,1199.15 410.40,1198.40"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,1204.80 407.95,1205.15 406.20,1206.20 405.15,1207.95 404.80,1210.40"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,1204.80 389.60,1204.80"/>
        <lane id=":C6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1201.60 389.60,1201.60"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,1201.60 405.44,1200.89"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,1200.89 405.15,1200.85 401.40,1198.60 399.15,1194.85 398.40,1189.60"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,1189.60 405.15,1192.05 406.20,1193.80 407.95,1194.85 410.40,1195.20"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,1189.60 404.80,1210.40"/>
        <lane id=":C6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,1189.60 401.60,1210.40"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,1189.60 400.89,1194.56"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,1194.56 400.85,1194.85 398.60,1198.60 394.85,1200.85 389.60,1201.60"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,1195.20 392.05,1194.85 393.80,1193.80 394.85,1192.05 395.20,1189.60"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,1195.20 410.40,1195.20"/>
        <lane id=":C6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,1198.40 410.40,1198.40"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,1198.40 394.56,1199.11"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,1199.11 394.85,1199.15 398.60,1201.40 400.85,1205.15 401.60,1210.40"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,1410.40 394.85,1407.95 393.80,1406.20 392.05,1405.15 389.60,1404.80"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,1410.40 395.20,1389.60"/>
        <lane id=":C7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,1410.40 398.40,1389.60"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,1410.40 399.11,1405.44"/>
    </edge>
    <edge id=":C7_16" function="internal">
        <lane id=":C7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,1405.44 399.15,1405.15 401.40,1401.40 405.15,1399.15 410.40,1398.40"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,1404.80 407.95,1405.15 406.20,1406.20 405.15,1407.95 404.80,1410.40"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,1404.80 389.60,1404.80"/>
        <lane id=":C7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1401.60 389.60,1401.60"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,1401.60 405.44,1400.89"/>
    </edge>
    <edge id=":C7_17" function="internal">
        <lane id=":C7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,1400.89 405.15,1400.85 401.40,1398.60 399.15,1394.85 398.40,1389.60"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,1389.60 405.15,1392.05 406.20,1393.80 407.95,1394.85 410.40,1395.20"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,1389.60 404.80,1410.40"/>
        <lane id=":C7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,1389.60 401.60,1410.40"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,1389.60 400.89,1394.56"/>
    </edge>
    <edge id=":C7_18" function="internal">
        <lane id=":C7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,1394.56 400.85,1394.85 398.60,1398.60 394.85,1400.85 389.60,1401.60"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,1395.20 392.05,1394.85 393.80,1393.80 394.85,1392.05 395.20,1389.60"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,1395.20 410.40,1395.20"/>
        <lane id=":C7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,1398.40 410.40,1398.40"/>
    </edge>
    <edge id=":C7_15" function="internal">
        <lane id=":C7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,1398.40 394.56,1399.11"/>
    </edge>
    <edge id=":C7_19" function="internal">
        <lane id=":C7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,1399.11 394.85,1399.15 398.60,1401.40 400.85,1405.15 401.60,1410.40"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,1610.40 394.85,1607.95 393.80,1606.20 392.05,1605.15 389.60,1604.80"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,1610.40 395.20,1589.60"/>
        <lane id=":C8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,1610.40 398.40,1589.60"/>
    </edge>
    <edge id=":C8_3" function="internal">
        <lane id=":C8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,1610.40 399.11,1605.44"/>
    </edge>
    <edge id=":C8_16" function="internal">
        <lane id=":C8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,1605.44 399.15,1605.15 401.40,1601.40 405.15,1599.15 410.40,1598.40"/>
    </edge>
    <edge id=":C8_4" function="internal">
        <lane id=":C8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,1604.80 407.95,1605.15 406.20,1606.20 405.15,1607.95 404.80,1610.40"/>
    </edge>
    <edge id=":C8_5" function="internal">
        <lane id=":C8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,1604.80 389.60,1604.80"/>
        <lane id=":C8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1601.60 389.60,1601.60"/>
    </edge>
    <edge id=":C8_7" function="internal">
        <lane id=":C8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,1601.60 405.44,1600.89"/>
    </edge>
    <edge id=":C8_17" function="internal">
        <lane id=":C8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,1600.89 405.15,1600.85 401.40,1598.60 399.15,1594.85 398.40,1589.60"/>
    </edge>
    <edge id=":C8_8" function="internal">
        <lane id=":C8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,1589.60 405.15,1592.05 406.20,1593.80 407.95,1594.85 410.40,1595.20"/>
    </edge>
    <edge id=":C8_9" function="internal">
        <lane id=":C8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,1589.60 404.80,1610.40"/>
        <lane id=":C8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,1589.60 401.60,1610.40"/>
    </edge>
    <edge id=":C8_11" function="internal">
        <lane id=":C8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,1589.60 400.89,1594.56"/>
    </edge>
    <edge id=":C8_18" function="internal">
        <lane id=":C8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,1594.56 400.85,1594.85 398.60,1598.60 394.85,1600.85 389.60,1601.60"/>
    </edge>
    <edge id=":C8_12" function="internal">
        <lane id=":C8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,1595.20 392.05,1594.85 393.80,1593.80 394.85,1592.05 395.20,1589.60"/>
    </edge>
    <edge id=":C8_13" function="internal">
        <lane id=":C8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,1595.20 410.40,1595.20"/>
        <lane id=":C8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,1598.40 410.40,1598.40"/>
    </edge>
    <edge id=":C8_15" function="internal">
        <lane id=":C8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,1598.40 394.56,1599.11"/>
    </edge>
    <edge id=":C8_19" function="internal">
        <lane id=":C8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,1599.11 394.85,1599.15 398.60,1601.40 400.85,1605.15 401.60,1610.40"/>
    </edge>
    <edge id=":C9_0" function="internal">
        <lane id=":C9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,1804.80 389.60,1804.80"/>
        <lane id=":C9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1801.60 389.60,1801.60"/>
    </edge>
    <edge id=":C9_2" function="internal">
        <lane id=":C9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,1801.60 405.44,1800.89"/>
    </edge>
    <edge id=":C9_9" function="internal">
        <lane id=":C9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,1800.89 405.15,1800.85 401.40,1798.60 399.15,1794.85 398.40,1789.60"/>
    </edge>
    <edge id=":C9_3" function="internal">
        <lane id=":C9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,1789.60 405.15,1792.05 406.20,1793.80 407.95,1794.85 410.40,1795.20"/>
        <lane id=":C9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="401.60,1789.60 402.15,1793.45 403.80,1796.20 406.55,1797.85 410.40,1798.40"/>
    </edge>
    <edge id=":C9_5" function="internal">
        <lane id=":C9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="401.60,1789.60 400.85,1794.85 398.60,1798.60 394.85,1800.85 389.60,1801.60"/>
    </edge>
    <edge id=":C9_6" function="internal">
        <lane id=":C9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,1795.20 392.05,1794.85 393.80,1793.80 394.85,1792.05 395.20,1789.60"/>
    </edge>
    <edge id=":C9_7" function="internal">
        <lane id=":C9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,1795.20 410.40,1795.20"/>
        <lane id=":C9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,1798.40 410.40,1798.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,10.40 594.85,7.95 593.80,6.20 592.05,5.15 589.60,4.80"/>
        <lane id=":D0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="598.40,10.40 597.85,6.55 596.20,3.80 593.45,2.15 589.60,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="598.40,10.40 599.15,5.15 601.40,1.40 605.15,-0.85 610.40,-1.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,4.80 607.95,5.15 606.20,6.20 605.15,7.95 604.80,10.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,4.80 589.60,4.80"/>
        <lane id=":D0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1.60 589.60,1.60"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,-4.80 610.40,-4.80"/>
        <lane id=":D0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,-1.60 610.40,-1.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,-1.60 594.56,-0.89"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,-0.89 594.85,-0.85 598.60,1.40 600.85,5.15 601.60,10.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,210.40 594.85,207.95 593.80,206.20 592.05,205.15 589.60,204.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,210.40 595.20,189.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,210.40 598.40,189.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,210.40 599.11,205.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,205.44 599.15,205.15 601.40,201.40 605.15,199.15 610.40,198.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,204.80 607.95,205.15 606.20,206.20 605.15,207.95 604.80,210.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,204.80 589.60,204.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,201.60 589.60,201.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,201.60 605.44,200.89"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,200.89 605.15,200.85 601.40,198.60 599.15,194.85 598.40,189.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,189.60 605.15,192.05 606.20,193.80 607.95,194.85 610.40,195.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,189.60 604.80,210.40"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,189.60 601.60,210.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,189.60 600.89,194.56"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,194.56 600.85,194.85 598.60,198.60 594.85,200.85 589.60,201.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,195.20 592.05,194.85 593.80,193.80 594.85,192.05 595.20,189.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,195.20 610.40,195.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,198.40 610.40,198.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,198.40 594.56,199.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,199.11 594.85,199.15 598.60,201.40 600.85,205.15 601.60,210.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,410.40 594.85,407.95 593.80,406.20 592.05,405.15 589.60,404.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,410.40 595.20,389.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,410.40 598.40,389.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,410.40 599.11,405.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,405.44 599.15,405.15 601.40,401.40 605.15,399.15 610.40,398.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,404.80 607.95,405.15 606.20,406.20 605.15,407.95 604.80,410.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,404.80 589.60,404.80"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,401.60 589.60,401.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,401.60 605.44,400.89"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,400.89 605.15,400.85 601.40,398.60 599.15,394.85 598.40,389.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,389.60 605.15,392.05 606.20,393.80 607.95,394.85 610.40,395.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,389.60 604.80,410.40"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,389.60 601.60,410.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,389.60 600.89,394.56"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,394.56 600.85,394.85 598.60,398.60 594.85,400.85 589.60,401.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,395.20 592.05,394.85 593.80,393.80 594.85,392.05 595.20,389.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,395.20 610.40,395.20"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,398.40 610.40,398.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,398.40 594.56,399.11"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,399.11 594.85,399.15 598.60,401.40 600.85,405.15 601.60,410.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,610.40 594.85,607.95 593.80,606.20 592.05,605.15 589.60,604.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,610.40 595.20,589.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,610.40 598.40,589.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,610.40 599.11,605.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,605.44 599.15,605.15 601.40,601.40 605.15,599.15 610.40,598.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,604.80 607.95,605.15 606.20,606.20 605.15,607.95 604.80,610.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,604.80 589.60,604.80"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,601.60 589.60,601.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,601.60 605.44,600.89"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,600.89 605.15,600.85 601.40,598.60 599.15,594.85 598.40,589.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,589.60 605.15,592.05 606.20,593.80 607.95,594.85 610.40,595.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,589.60 604.80,610.40"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,589.60 601.60,610.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,589.60 600.89,594.56"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,594.56 600.85,594.85 598.60,598.60 594.85,600.85 589.60,601.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,595.20 592.05,594.85 593.80,593.80 594.85,592.05 595.20,589.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,595.20 610.40,595.20"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,598.40 610.40,598.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,598.40 594.56,599.11"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,599.11 594.85,599.15 598.60,601.40 600.85,605.15 601.60,610.40"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,810.40 594.85,807.95 593.80,806.20 592.05,805.15 589.60,804.80"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,810.40 595.20,789.60"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,810.40 598.40,789.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,810.40 599.11,805.44"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,805.44 599.15,805.15 601.40,801.40 605.15,799.15 610.40,798.40"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,804.80 607.95,805.15 606.20,806.20 605.15,807.95 604.80,810.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,804.80 589.60,804.80"/>
        <lane id=":D4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,801.60 589.60,801.60"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,801.60 605.44,800.89"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,800.89 605.15,800.85 601.40,798.60 599.15,794.85 598.40,789.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,789.60 605.15,792.05 606.20,793.80 607.95,794.85 610.40,795.20"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,789.60 604.80,810.40"/>
        <lane id=":D4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,789.60 601.60,810.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,789.60 600.89,794.56"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,794.56 600.85,794.85 598.60,798.60 594.85,800.85 589.60,801.60"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,795.20 592.05,794.85 593.80,793.80 594.85,792.05 595.20,789.60"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,795.20 610.40,795.20"/>
        <lane id=":D4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,798.40 610.40,798.40"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,798.40 594.56,799.11"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,799.11 594.85,799.15 598.60,801.40 600.85,805.15 601.60,810.40"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,1010.40 594.85,1007.95 593.80,1006.20 592.05,1005.15 589.60,1004.80"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,1010.40 595.20,989.60"/>
        <lane id=":D5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,1010.40 598.40,989.60"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,1010.40 599.11,1005.44"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,1005.44 599.15,1005.15 601.40,1001.40 605.15,999.15 610.40,998.40"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,1004.80 607.95,1005.15 606.20,1006.20 605.15,1007.95 604.80,1010.40"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,1004.80 589.60,1004.80"/>
        <lane id=":D5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1001.60 589.60,1001.60"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,1001.60 605.44,1000.89"/>
    </edge>
    <edge id=":D5_17" function="internal">
        <lane id=":D5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,1000.89 605.15,1000.85 601.40,998.60 599.15,994.85 598.40,989.60"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,989.60 605.15,992.05 606.20,993.80 607.95,994.85 610.40,995.20"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,989.60 604.80,1010.40"/>
        <lane id=":D5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,989.60 601.60,1010.40"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,989.60 600.89,994.56"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,994.56 600.85,994.85 598.60,998.60 594.85,1000.85 589.60,1001.60"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,995.20 592.05,994.85 593.80,993.80 594.85,992.05 595.20,989.60"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,995.20 610.40,995.20"/>
        <lane id=":D5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,998.40 610.40,998.40"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,998.40 594.56,999.11"/>
    </edge>
    <edge id=":D5_19" function="internal">
        <lane id=":D5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,999.11 594.85,999.15 598.60,1001.40 600.85,1005.15 601.60,1010.40"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,1210.40 594.85,1207.95 593.80,1206.20 592.05,1205.15 589.60,1204.80"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,1210.40 595.20,1189.60"/>
        <lane id=":D6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,1210.40 598.40,1189.60"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,1210.40 599.11,1205.44"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,1205.44 599.15,1205.15 601.40,1201.40 605.15,1199.15 610.40,1198.40"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,1204.80 607.95,1205.15 606.20,1206.20 605.15,1207.95 604.80,1210.40"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,1204.80 589.60,1204.80"/>
        <lane id=":D6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1201.60 589.60,1201.60"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,1201.60 605.44,1200.89"/>
    </edge>
    <edge id=":D6_17" function="internal">
        <lane id=":D6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,1200.89 605.15,1200.85 601.40,1198.60 599.15,1194.85 598.40,1189.60"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,1189.60 605.15,1192.05 606.20,1193.80 607.95,1194.85 610.40,1195.20"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,1189.60 604.80,1210.40"/>
        <lane id=":D6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,1189.60 601.60,1210.40"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,1189.60 600.89,1194.56"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,1194.56 600.85,1194.85 598.60,1198.60 594.85,1200.85 589.60,1201.60"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,1195.20 592.05,1194.85 593.80,1193.80 594.85,1192.05 595.20,1189.60"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,1195.20 610.40,1195.20"/>
        <lane id=":D6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,1198.40 610.40,1198.40"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,1198.40 594.56,1199.11"/>
    </edge>
    <edge id=":D6_19" function="internal">
        <lane id=":D6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,1199.11 594.85,1199.15 598.60,1201.40 600.85,1205.15 601.60,1210.40"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,1410.40 594.85,1407.95 593.80,1406.20 592.05,1405.15 589.60,1404.80"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,1410.40 595.20,1389.60"/>
        <lane id=":D7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,1410.40 598.40,1389.60"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,1410.40 599.11,1405.44"/>
    </edge>
    <edge id=":D7_16" function="internal">
        <lane id=":D7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,1405.44 599.15,1405.15 601.40,1401.40 605.15,1399.15 610.40,1398.40"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,1404.80 607.95,1405.15 606.20,1406.20 605.15,1407.95 604.80,1410.40"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,1404.80 589.60,1404.80"/>
        <lane id=":D7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1401.60 589.60,1401.60"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,1401.60 605.44,1400.89"/>
    </edge>
    <edge id=":D7_17" function="internal">
        <lane id=":D7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,1400.89 605.15,1400.85 601.40,1398.60 599.15,1394.85 598.40,1389.60"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,1389.60 605.15,1392.05 606.20,1393.80 607.95,1394.85 610.40,1395.20"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,1389.60 604.80,1410.40"/>
        <lane id=":D7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,1389.60 601.60,1410.40"/>
    </edge>
    <edge id=":D7_11" function="internal">
        <lane id=":D7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,1389.60 600.89,1394.56"/>
    </edge>
    <edge id=":D7_18" function="internal">
        <lane id=":D7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,1394.56 600.85,1394.85 598.60,1398.60 594.85,1400.85 589.60,1401.60"/>
    </edge>
    <edge id=":D7_12" function="internal">
        <lane id=":D7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,1395.20 592.05,1394.85 593.80,1393.80 594.85,1392.05 595.20,1389.60"/>
    </edge>
    <edge id=":D7_13" function="internal">
        <lane id=":D7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,1395.20 610.40,1395.20"/>
        <lane id=":D7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,1398.40 610.40,1398.40"/>
    </edge>
    <edge id=":D7_15" function="internal">
        <lane id=":D7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,1398.40 594.56,1399.11"/>
    </edge>
    <edge id=":D7_19" function="internal">
        <lane id=":D7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,1399.11 594.85,1399.15 598.60,1401.40 600.85,1405.15 601.60,1410.40"/>
    </edge>
    <edge id=":D8_0" function="internal">
        <lane id=":D8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,1610.40 594.85,1607.95 593.80,1606.20 592.05,1605.15 589.60,1604.80"/>
    </edge>
    <edge id=":D8_1" function="internal">
        <lane id=":D8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,1610.40 595.20,1589.60"/>
        <lane id=":D8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,1610.40 598.40,1589.60"/>
    </edge>
    <edge id=":D8_3" function="internal">
        <lane id=":D8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,1610.40 599.11,1605.44"/>
    </edge>
    <edge id=":D8_16" function="internal">
        <lane id=":D8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,1605.44 599.15,1605.15 601.40,1601.40 605.15,1599.15 610.40,1598.40"/>
    </edge>
    <edge id=":D8_4" function="internal">
        <lane id=":D8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,1604.80 607.95,1605.15 606.20,1606.20 605.15,1607.95 604.80,1610.40"/>
    </edge>
    <edge id=":D8_5" function="internal">
        <lane id=":D8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,1604.80 589.60,1604.80"/>
        <lane id=":D8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1601.60 589.60,1601.60"/>
    </edge>
    <edge id=":D8_7" function="internal">
        <lane id=":D8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,1601.60 605.44,1600.89"/>
    </edge>
    <edge id=":D8_17" function="internal">
        <lane id=":D8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,1600.89 605.15,1600.85 601.40,1598.60 599.15,1594.85 598.40,1589.60"/>
    </edge>
    <edge id=":D8_8" function="internal">
        <lane id=":D8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,1589.60 605.15,1592.05 606.20,1593.80 607.95,1594.85 610.40,1595.20"/>
    </edge>
    <edge id=":D8_9" function="internal">
        <lane id=":D8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,1589.60 604.80,1610.40"/>
        <lane id=":D8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,1589.60 601.60,1610.40"/>
    </edge>
    <edge id=":D8_11" function="internal">
        <lane id=":D8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,1589.60 600.89,1594.56"/>
    </edge>
    <edge id=":D8_18" function="internal">
        <lane id=":D8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,1594.56 600.85,1594.85 598.60,1598.60 594.85,1600.85 589.60,1601.60"/>
    </edge>
    <edge id=":D8_12" function="internal">
        <lane id=":D8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,1595.20 592.05,1594.85 593.80,1593.80 594.85,1592.05 595.20,1589.60"/>
    </edge>
    <edge id=":D8_13" function="internal">
        <lane id=":D8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,1595.20 610.40,1595.20"/>
        <lane id=":D8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,1598.40 610.40,1598.40"/>
    </edge>
    <edge id=":D8_15" function="internal">
        <lane id=":D8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,1598.40 594.56,1599.11"/>
    </edge>
    <edge id=":D8_19" function="internal">
        <lane id=":D8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,1599.11 594.85,1599.15 598.60,1601.40 600.85,1605.15 601.60,1610.40"/>
    </edge>
    <edge id=":D9_0" function="internal">
        <lane id=":D9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,1804.80 589.60,1804.80"/>
        <lane id=":D9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1801.60 589.60,1801.60"/>
    </edge>
    <edge id=":D9_2" function="internal">
        <lane id=":D9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,1801.60 605.44,1800.89"/>
    </edge>
    <edge id=":D9_9" function="internal">
        <lane id=":D9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,1800.89 605.15,1800.85 601.40,1798.60 599.15,1794.85 598.40,1789.60"/>
    </edge>
    <edge id=":D9_3" function="internal">
        <lane id=":D9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,1789.60 605.15,1792.05 606.20,1793.80 607.95,1794.85 610.40,1795.20"/>
        <lane id=":D9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="601.60,1789.60 602.15,1793.45 603.80,1796.20 606.55,1797.85 610.40,1798.40"/>
    </edge>
    <edge id=":D9_5" function="internal">
        <lane id=":D9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="601.60,1789.60 600.85,1794.85 598.60,1798.60 594.85,1800.85 589.60,1801.60"/>
    </edge>
    <edge id=":D9_6" function="internal">
        <lane id=":D9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,1795.20 592.05,1794.85 593.80,1793.80 594.85,1792.05 595.20,1789.60"/>
    </edge>
    <edge id=":D9_7" function="internal">
        <lane id=":D9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,1795.20 610.40,1795.20"/>
        <lane id=":D9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,1798.40 610.40,1798.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,10.40 794.85,7.95 793.80,6.20 792.05,5.15 789.60,4.80"/>
        <lane id=":E0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="798.40,10.40 797.85,6.55 796.20,3.80 793.45,2.15 789.60,1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="798.40,10.40 799.15,5.15 801.40,1.40 805.15,-0.85 810.40,-1.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,4.80 807.95,5.15 806.20,6.20 805.15,7.95 804.80,10.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,4.80 789.60,4.80"/>
        <lane id=":E0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,1.60 789.60,1.60"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,-4.80 810.40,-4.80"/>
        <lane id=":E0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,-1.60 810.40,-1.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,-1.60 794.56,-0.89"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,-0.89 794.85,-0.85 798.60,1.40 800.85,5.15 801.60,10.40"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,210.40 794.85,207.95 793.80,206.20 792.05,205.15 789.60,204.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,210.40 795.20,189.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,210.40 798.40,189.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,210.40 799.11,205.44"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,205.44 799.15,205.15 801.40,201.40 805.15,199.15 810.40,198.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,204.80 807.95,205.15 806.20,206.20 805.15,207.95 804.80,210.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,204.80 789.60,204.80"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,201.60 789.60,201.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,201.60 805.44,200.89"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,200.89 805.15,200.85 801.40,198.60 799.15,194.85 798.40,189.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,189.60 805.15,192.05 806.20,193.80 807.95,194.85 810.40,195.20"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,189.60 804.80,210.40"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,189.60 801.60,210.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,189.60 800.89,194.56"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,194.56 800.85,194.85 798.60,198.60 794.85,200.85 789.60,201.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,195.20 792.05,194.85 793.80,193.80 794.85,192.05 795.20,189.60"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,195.20 810.40,195.20"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,198.40 810.40,198.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,198.40 794.56,199.11"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,199.11 794.85,199.15 798.60,201.40 800.85,205.15 801.60,210.40"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,410.40 794.85,407.95 793.80,406.20 792.05,405.15 789.60,404.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,410.40 795.20,389.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,410.40 798.40,389.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,410.40 799.11,405.44"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,405.44 799.15,405.15 801.40,401.40 805.15,399.15 810.40,398.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,404.80 807.95,405.15 806.20,406.20 805.15,407.95 804.80,410.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,404.80 789.60,404.80"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,401.60 789.60,401.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,401.60 805.44,400.89"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,400.89 805.15,400.85 801.40,398.60 799.15,394.85 798.40,389.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,389.60 805.15,392.05 806.20,393.80 807.95,394.85 810.40,395.20"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,389.60 804.80,410.40"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,389.60 801.60,410.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,389.60 800.89,394.56"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,394.56 800.85,394.85 798.60,398.60 794.85,400.85 789.60,401.60"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,395.20 792.05,394.85 793.80,393.80 794.85,392.05 795.20,389.60"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,395.20 810.40,395.20"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,398.40 810.40,398.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,398.40 794.56,399.11"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,399.11 794.85,399.15 798.60,401.40 800.85,405.15 801.60,410.40"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,610.40 794.85,607.95 793.80,606.20 792.05,605.15 789.60,604.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,610.40 795.20,589.60"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,610.40 798.40,589.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,610.40 799.11,605.44"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,605.44 799.15,605.15 801.40,601.40 805.15,599.15 810.40,598.40"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,604.80 807.95,605.15 806.20,606.20 805.15,607.95 804.80,610.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,604.80 789.60,604.80"/>
        <lane id=":E3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,601.60 789.60,601.60"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,601.60 805.44,600.89"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,600.89 805.15,600.85 801.40,598.60 799.15,594.85 798.40,589.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,589.60 805.15,592.05 806.20,593.80 807.95,594.85 810.40,595.20"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,589.60 804.80,610.40"/>
        <lane id=":E3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,589.60 801.60,610.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,589.60 800.89,594.56"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,594.56 800.85,594.85 798.60,598.60 794.85,600.85 789.60,601.60"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,595.20 792.05,594.85 793.80,593.80 794.85,592.05 795.20,589.60"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,595.20 810.40,595.20"/>
        <lane id=":E3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,598.40 810.40,598.40"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,598.40 794.56,599.11"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,599.11 794.85,599.15 798.60,601.40 800.85,605.15 801.60,610.40"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,810.40 794.85,807.95 793.80,806.20 792.05,805.15 789.60,804.80"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,810.40 795.20,789.60"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,810.40 798.40,789.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,810.40 799.11,805.44"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,805.44 799.15,805.15 801.40,801.40 805.15,799.15 810.40,798.40"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,804.80 807.95,805.15 806.20,806.20 805.15,807.95 804.80,810.40"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,804.80 789.60,804.80"/>
        <lane id=":E4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,801.60 789.60,801.60"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,801.60 805.44,800.89"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,800.89 805.15,800.85 801.40,798.60 799.15,794.85 798.40,789.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,789.60 805.15,792.05 806.20,793.80 807.95,794.85 810.40,795.20"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,789.60 804.80,810.40"/>
        <lane id=":E4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,789.60 801.60,810.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,789.60 800.89,794.56"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,794.56 800.85,794.85 798.60,798.60 794.85,800.85 789.60,801.60"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,795.20 792.05,794.85 793.80,793.80 794.85,792.05 795.20,789.60"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,795.20 810.40,795.20"/>
        <lane id=":E4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,798.40 810.40,798.40"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,798.40 794.56,799.11"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,799.11 794.85,799.15 798.60,801.40 800.85,805.15 801.60,810.40"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,1010.40 794.85,1007.95 793.80,1006.20 792.05,1005.15 789.60,1004.80"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,1010.40 795.20,989.60"/>
        <lane id=":E5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,1010.40 798.40,989.60"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,1010.40 799.11,1005.44"/>
    </edge>
    <edge id=":E5_16" function="internal">
        <lane id=":E5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,1005.44 799.15,1005.15 801.40,1001.40 805.15,999.15 810.40,998.40"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,1004.80 807.95,1005.15 806.20,1006.20 805.15,1007.95 804.80,1010.40"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,1004.80 789.60,1004.80"/>
        <lane id=":E5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,1001.60 789.60,1001.60"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,1001.60 805.44,1000.89"/>
    </edge>
    <edge id=":E5_17" function="internal">
        <lane id=":E5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,1000.89 805.15,1000.85 801.40,998.60 799.15,994.85 798.40,989.60"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,989.60 805.15,992.05 806.20,993.80 807.95,994.85 810.40,995.20"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,989.60 804.80,1010.40"/>
        <lane id=":E5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,989.60 801.60,1010.40"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,989.60 800.89,994.56"/>
    </edge>
    <edge id=":E5_18" function="internal">
        <lane id=":E5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,994.56 800.85,994.85 798.60,998.60 794.85,1000.85 789.60,1001.60"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,995.20 792.05,994.85 793.80,993.80 794.85,992.05 795.20,989.60"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,995.20 810.40,995.20"/>
        <lane id=":E5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,998.40 810.40,998.40"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,998.40 794.56,999.11"/>
    </edge>
    <edge id=":E5_19" function="internal">
        <lane id=":E5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,999.11 794.85,999.15 798.60,1001.40 800.85,1005.15 801.60,1010.40"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,1210.40 794.85,1207.95 793.80,1206.20 792.05,1205.15 789.60,1204.80"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,1210.40 795.20,1189.60"/>
        <lane id=":E6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,1210.40 798.40,1189.60"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,1210.40 799.11,1205.44"/>
    </edge>
    <edge id=":E6_16" function="internal">
        <lane id=":E6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,1205.44 799.15,1205.15 801.40,1201.40 805.15,1199.15 810.40,1198.40"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,1204.80 807.95,1205.15 806.20,1206.20 805.15,1207.95 804.80,1210.40"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,1204.80 789.60,1204.80"/>
        <lane id=":E6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,1201.60 789.60,1201.60"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,1201.60 805.44,1200.89"/>
    </edge>
    <edge id=":E6_17" function="internal">
        <lane id=":E6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,1200.89 805.15,1200.85 801.40,1198.60 799.15,1194.85 798.40,1189.60"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,1189.60 805.15,1192.05 806.20,1193.80 807.95,1194.85 810.40,1195.20"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,1189.60 804.80,1210.40"/>
        <lane id=":E6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,1189.60 801.60,1210.40"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,1189.60 800.89,1194.56"/>
    </edge>
    <edge id=":E6_18" function="internal">
        <lane id=":E6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,1194.56 800.85,1194.85 798.60,1198.60 794.85,1200.85 789.60,1201.60"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,1195.20 792.05,1194.85 793.80,1193.80 794.85,1192.05 795.20,1189.60"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,1195.20 810.40,1195.20"/>
        <lane id=":E6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,1198.40 810.40,1198.40"/>
    </edge>
    <edge id=":E6_15" function="internal">
        <lane id=":E6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,1198.40 794.56,1199.11"/>
    </edge>
    <edge id=":E6_19" function="internal">
        <lane id=":E6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,1199.11 794.85,1199.15 798.60,1201.40 800.85,1205.15 801.60,1210.40"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,1410.40 794.85,1407.95 793.80,1406.20 792.05,1405.15 789.60,1404.80"/>
    </edge>
    <edge id=":E7_1" function="internal">
        <lane id=":E7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,1410.40 795.20,1389.60"/>
        <lane id=":E7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,1410.40 798.40,1389.60"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,1410.40 799.11,1405.44"/>
    </edge>
    <edge id=":E7_16" function="internal">
        <lane id=":E7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,1405.44 799.15,1405.15 801.40,1401.40 805.15,1399.15 810.40,1398.40"/>
    </edge>
    <edge id=":E7_4" function="internal">
        <lane id=":E7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,1404.80 807.95,1405.15 806.20,1406.20 805.15,1407.95 804.80,1410.40"/>
    </edge>
    <edge id=":E7_5" function="internal">
        <lane id=":E7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,1404.80 789.60,1404.80"/>
        <lane id=":E7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,1401.60 789.60,1401.60"/>
    </edge>
    <edge id=":E7_7" function="internal">
        <lane id=":E7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,1401.60 805.44,1400.89"/>
    </edge>
    <edge id=":E7_17" function="internal">
        <lane id=":E7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,1400.89 805.15,1400.85 801.40,1398.60 799.15,1394.85 798.40,1389.60"/>
    </edge>
    <edge id=":E7_8" function="internal">
        <lane id=":E7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,1389.60 805.15,1392.05 806.20,1393.80 807.95,1394.85 810.40,1395.20"/>
    </edge>
    <edge id=":E7_9" function="internal">
        <lane id=":E7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,1389.60 804.80,1410.40"/>
        <lane id=":E7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,1389.60 801.60,1410.40"/>
    </edge>
    <edge id=":E7_11" function="internal">
        <lane id=":E7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,1389.60 800.89,1394.56"/>
    </edge>
    <edge id=":E7_18" function="internal">
        <lane id=":E7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,1394.56 800.85,1394.85 798.60,1398.60 794.85,1400.85 789.60,1401.60"/>
    </edge>
    <edge id=":E7_12" function="internal">
        <lane id=":E7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,1395.20 792.05,1394.85 793.80,1393.80 794.85,1392.05 795.20,1389.60"/>
    </edge>
    <edge id=":E7_13" function="internal">
        <lane id=":E7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,1395.20 810.40,1395.20"/>
        <lane id=":E7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,1398.40 810.40,1398.40"/>
    </edge>
    <edge id=":E7_15" function="internal">
        <lane id=":E7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,1398.40 794.56,1399.11"/>
    </edge>
    <edge id=":E7_19" function="internal">
        <lane id=":E7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,1399.11 794.85,1399.15 798.60,1401.40 800.85,1405.15 801.60,1410.40"/>
    </edge>
    <edge id=":E8_0" function="internal">
        <lane id=":E8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,1610.40 794.85,1607.95 793.80,1606.20 792.05,1605.15 789.60,1604.80"/>
    </edge>
    <edge id=":E8_1" function="internal">
        <lane id=":E8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,1610.40 795.20,1589.60"/>
        <lane id=":E8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,1610.40 798.40,1589.60"/>
    </edge>
    <edge id=":E8_3" function="internal">
        <lane id=":E8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="798.40,1610.40 799.11,1605.44"/>
    </edge>
    <edge id=":E8_16" function="internal">
        <lane id=":E8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="799.11,1605.44 799.15,1605.15 801.40,1601.40 805.15,1599.15 810.40,1598.40"/>
    </edge>
    <edge id=":E8_4" function="internal">
        <lane id=":E8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="810.40,1604.80 807.95,1605.15 806.20,1606.20 805.15,1607.95 804.80,1610.40"/>
    </edge>
    <edge id=":E8_5" function="internal">
        <lane id=":E8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,1604.80 789.60,1604.80"/>
        <lane id=":E8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,1601.60 789.60,1601.60"/>
    </edge>
    <edge id=":E8_7" function="internal">
        <lane id=":E8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,1601.60 805.44,1600.89"/>
    </edge>
    <edge id=":E8_17" function="internal">
        <lane id=":E8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,1600.89 805.15,1600.85 801.40,1598.60 799.15,1594.85 798.40,1589.60"/>
    </edge>
    <edge id=":E8_8" function="internal">
        <lane id=":E8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,1589.60 805.15,1592.05 806.20,1593.80 807.95,1594.85 810.40,1595.20"/>
    </edge>
    <edge id=":E8_9" function="internal">
        <lane id=":E8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,1589.60 804.80,1610.40"/>
        <lane id=":E8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,1589.60 801.60,1610.40"/>
    </edge>
    <edge id=":E8_11" function="internal">
        <lane id=":E8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,1589.60 800.89,1594.56"/>
    </edge>
    <edge id=":E8_18" function="internal">
        <lane id=":E8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,1594.56 800.85,1594.85 798.60,1598.60 794.85,1600.85 789.60,1601.60"/>
    </edge>
    <edge id=":E8_12" function="internal">
        <lane id=":E8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,1595.20 792.05,1594.85 793.80,1593.80 794.85,1592.05 795.20,1589.60"/>
    </edge>
    <edge id=":E8_13" function="internal">
        <lane id=":E8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,1595.20 810.40,1595.20"/>
        <lane id=":E8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,1598.40 810.40,1598.40"/>
    </edge>
    <edge id=":E8_15" function="internal">
        <lane id=":E8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="789.60,1598.40 794.56,1599.11"/>
    </edge>
    <edge id=":E8_19" function="internal">
        <lane id=":E8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="794.56,1599.11 794.85,1599.15 798.60,1601.40 800.85,1605.15 801.60,1610.40"/>
    </edge>
    <edge id=":E9_0" function="internal">
        <lane id=":E9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="810.40,1804.80 789.60,1804.80"/>
        <lane id=":E9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="810.40,1801.60 789.60,1801.60"/>
    </edge>
    <edge id=":E9_2" function="internal">
        <lane id=":E9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="810.40,1801.60 805.44,1800.89"/>
    </edge>
    <edge id=":E9_9" function="internal">
        <lane id=":E9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="805.44,1800.89 805.15,1800.85 801.40,1798.60 799.15,1794.85 798.40,1789.60"/>
    </edge>
    <edge id=":E9_3" function="internal">
        <lane id=":E9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="804.80,1789.60 805.15,1792.05 806.20,1793.80 807.95,1794.85 810.40,1795.20"/>
        <lane id=":E9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="801.60,1789.60 802.15,1793.45 803.80,1796.20 806.55,1797.85 810.40,1798.40"/>
    </edge>
    <edge id=":E9_5" function="internal">
        <lane id=":E9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="801.60,1789.60 800.85,1794.85 798.60,1798.60 794.85,1800.85 789.60,1801.60"/>
    </edge>
    <edge id=":E9_6" function="internal">
        <lane id=":E9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,1795.20 792.05,1794.85 793.80,1793.80 794.85,1792.05 795.20,1789.60"/>
    </edge>
    <edge id=":E9_7" function="internal">
        <lane id=":E9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="789.60,1795.20 810.40,1795.20"/>
        <lane id=":E9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="789.60,1798.40 810.40,1798.40"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,10.40 994.85,7.95 993.80,6.20 992.05,5.15 989.60,4.80"/>
        <lane id=":F0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="998.40,10.40 997.85,6.55 996.20,3.80 993.45,2.15 989.60,1.60"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="998.40,10.40 999.15,5.15 1001.40,1.40 1005.15,-0.85 1010.40,-1.60"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,4.80 1007.95,5.15 1006.20,6.20 1005.15,7.95 1004.80,10.40"/>
    </edge>
    <edge id=":F0_4" function="internal">
        <lane id=":F0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,4.80 989.60,4.80"/>
        <lane id=":F0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,1.60 989.60,1.60"/>
    </edge>
    <edge id=":F0_6" function="internal">
        <lane id=":F0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,-4.80 1010.40,-4.80"/>
        <lane id=":F0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,-1.60 1010.40,-1.60"/>
    </edge>
    <edge id=":F0_8" function="internal">
        <lane id=":F0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,-1.60 994.56,-0.89"/>
    </edge>
    <edge id=":F0_9" function="internal">
        <lane id=":F0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,-0.89 994.85,-0.85 998.60,1.40 1000.85,5.15 1001.60,10.40"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,210.40 994.85,207.95 993.80,206.20 992.05,205.15 989.60,204.80"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,210.40 995.20,189.60"/>
        <lane id=":F1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,210.40 998.40,189.60"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,210.40 999.11,205.44"/>
    </edge>
    <edge id=":F1_16" function="internal">
        <lane id=":F1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,205.44 999.15,205.15 1001.40,201.40 1005.15,199.15 1010.40,198.40"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,204.80 1007.95,205.15 1006.20,206.20 1005.15,207.95 1004.80,210.40"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,204.80 989.60,204.80"/>
        <lane id=":F1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,201.60 989.60,201.60"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,201.60 1005.44,200.89"/>
    </edge>
    <edge id=":F1_17" function="internal">
        <lane id=":F1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,200.89 1005.15,200.85 1001.40,198.60 999.15,194.85 998.40,189.60"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,189.60 1005.15,192.05 1006.20,193.80 1007.95,194.85 1010.40,195.20"/>
    </edge>
    <edge id=":F1_9" function="internal">
        <lane id=":F1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,189.60 1004.80,210.40"/>
        <lane id=":F1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,189.60 1001.60,210.40"/>
    </edge>
    <edge id=":F1_11" function="internal">
        <lane id=":F1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,189.60 1000.89,194.56"/>
    </edge>
    <edge id=":F1_18" function="internal">
        <lane id=":F1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,194.56 1000.85,194.85 998.60,198.60 994.85,200.85 989.60,201.60"/>
    </edge>
    <edge id=":F1_12" function="internal">
        <lane id=":F1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,195.20 992.05,194.85 993.80,193.80 994.85,192.05 995.20,189.60"/>
    </edge>
    <edge id=":F1_13" function="internal">
        <lane id=":F1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,195.20 1010.40,195.20"/>
        <lane id=":F1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,198.40 1010.40,198.40"/>
    </edge>
    <edge id=":F1_15" function="internal">
        <lane id=":F1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,198.40 994.56,199.11"/>
    </edge>
    <edge id=":F1_19" function="internal">
        <lane id=":F1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,199.11 994.85,199.15 998.60,201.40 1000.85,205.15 1001.60,210.40"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,410.40 994.85,407.95 993.80,406.20 992.05,405.15 989.60,404.80"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,410.40 995.20,389.60"/>
        <lane id=":F2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,410.40 998.40,389.60"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,410.40 999.11,405.44"/>
    </edge>
    <edge id=":F2_16" function="internal">
        <lane id=":F2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,405.44 999.15,405.15 1001.40,401.40 1005.15,399.15 1010.40,398.40"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,404.80 1007.95,405.15 1006.20,406.20 1005.15,407.95 1004.80,410.40"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,404.80 989.60,404.80"/>
        <lane id=":F2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,401.60 989.60,401.60"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,401.60 1005.44,400.89"/>
    </edge>
    <edge id=":F2_17" function="internal">
        <lane id=":F2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,400.89 1005.15,400.85 1001.40,398.60 999.15,394.85 998.40,389.60"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,389.60 1005.15,392.05 1006.20,393.80 1007.95,394.85 1010.40,395.20"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,389.60 1004.80,410.40"/>
        <lane id=":F2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,389.60 1001.60,410.40"/>
    </edge>
    <edge id=":F2_11" function="internal">
        <lane id=":F2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,389.60 1000.89,394.56"/>
    </edge>
    <edge id=":F2_18" function="internal">
        <lane id=":F2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,394.56 1000.85,394.85 998.60,398.60 994.85,400.85 989.60,401.60"/>
    </edge>
    <edge id=":F2_12" function="internal">
        <lane id=":F2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,395.20 992.05,394.85 993.80,393.80 994.85,392.05 995.20,389.60"/>
    </edge>
    <edge id=":F2_13" function="internal">
        <lane id=":F2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,395.20 1010.40,395.20"/>
        <lane id=":F2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,398.40 1010.40,398.40"/>
    </edge>
    <edge id=":F2_15" function="internal">
        <lane id=":F2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,398.40 994.56,399.11"/>
    </edge>
    <edge id=":F2_19" function="internal">
        <lane id=":F2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,399.11 994.85,399.15 998.60,401.40 1000.85,405.15 1001.60,410.40"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,610.40 994.85,607.95 993.80,606.20 992.05,605.15 989.60,604.80"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,610.40 995.20,589.60"/>
        <lane id=":F3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,610.40 998.40,589.60"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,610.40 999.11,605.44"/>
    </edge>
    <edge id=":F3_16" function="internal">
        <lane id=":F3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,605.44 999.15,605.15 1001.40,601.40 1005.15,599.15 1010.40,598.40"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,604.80 1007.95,605.15 1006.20,606.20 1005.15,607.95 1004.80,610.40"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,604.80 989.60,604.80"/>
        <lane id=":F3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,601.60 989.60,601.60"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,601.60 1005.44,600.89"/>
    </edge>
    <edge id=":F3_17" function="internal">
        <lane id=":F3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,600.89 1005.15,600.85 1001.40,598.60 999.15,594.85 998.40,589.60"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,589.60 1005.15,592.05 1006.20,593.80 1007.95,594.85 1010.40,595.20"/>
    </edge>
    <edge id=":F3_9" function="internal">
        <lane id=":F3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,589.60 1004.80,610.40"/>
        <lane id=":F3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,589.60 1001.60,610.40"/>
    </edge>
    <edge id=":F3_11" function="internal">
        <lane id=":F3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,589.60 1000.89,594.56"/>
    </edge>
    <edge id=":F3_18" function="internal">
        <lane id=":F3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,594.56 1000.85,594.85 998.60,598.60 994.85,600.85 989.60,601.60"/>
    </edge>
    <edge id=":F3_12" function="internal">
        <lane id=":F3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,595.20 992.05,594.85 993.80,593.80 994.85,592.05 995.20,589.60"/>
    </edge>
    <edge id=":F3_13" function="internal">
        <lane id=":F3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,595.20 1010.40,595.20"/>
        <lane id=":F3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,598.40 1010.40,598.40"/>
    </edge>
    <edge id=":F3_15" function="internal">
        <lane id=":F3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,598.40 994.56,599.11"/>
    </edge>
    <edge id=":F3_19" function="internal">
        <lane id=":F3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,599.11 994.85,599.15 998.60,601.40 1000.85,605.15 1001.60,610.40"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,810.40 994.85,807.95 993.80,806.20 992.05,805.15 989.60,804.80"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,810.40 995.20,789.60"/>
        <lane id=":F4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,810.40 998.40,789.60"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,810.40 999.11,805.44"/>
    </edge>
    <edge id=":F4_16" function="internal">
        <lane id=":F4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,805.44 999.15,805.15 1001.40,801.40 1005.15,799.15 1010.40,798.40"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,804.80 1007.95,805.15 1006.20,806.20 1005.15,807.95 1004.80,810.40"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,804.80 989.60,804.80"/>
        <lane id=":F4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,801.60 989.60,801.60"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,801.60 1005.44,800.89"/>
    </edge>
    <edge id=":F4_17" function="internal">
        <lane id=":F4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,800.89 1005.15,800.85 1001.40,798.60 999.15,794.85 998.40,789.60"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,789.60 1005.15,792.05 1006.20,793.80 1007.95,794.85 1010.40,795.20"/>
    </edge>
    <edge id=":F4_9" function="internal">
        <lane id=":F4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,789.60 1004.80,810.40"/>
        <lane id=":F4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,789.60 1001.60,810.40"/>
    </edge>
    <edge id=":F4_11" function="internal">
        <lane id=":F4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,789.60 1000.89,794.56"/>
    </edge>
    <edge id=":F4_18" function="internal">
        <lane id=":F4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,794.56 1000.85,794.85 998.60,798.60 994.85,800.85 989.60,801.60"/>
    </edge>
    <edge id=":F4_12" function="internal">
        <lane id=":F4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,795.20 992.05,794.85 993.80,793.80 994.85,792.05 995.20,789.60"/>
    </edge>
    <edge id=":F4_13" function="internal">
        <lane id=":F4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,795.20 1010.40,795.20"/>
        <lane id=":F4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,798.40 1010.40,798.40"/>
    </edge>
    <edge id=":F4_15" function="internal">
        <lane id=":F4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,798.40 994.56,799.11"/>
    </edge>
    <edge id=":F4_19" function="internal">
        <lane id=":F4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,799.11 994.85,799.15 998.60,801.40 1000.85,805.15 1001.60,810.40"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,1010.40 994.85,1007.95 993.80,1006.20 992.05,1005.15 989.60,1004.80"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,1010.40 995.20,989.60"/>
        <lane id=":F5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,1010.40 998.40,989.60"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,1010.40 999.11,1005.44"/>
    </edge>
    <edge id=":F5_16" function="internal">
        <lane id=":F5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,1005.44 999.15,1005.15 1001.40,1001.40 1005.15,999.15 1010.40,998.40"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,1004.80 1007.95,1005.15 1006.20,1006.20 1005.15,1007.95 1004.80,1010.40"/>
    </edge>
    <edge id=":F5_5" function="internal">
        <lane id=":F5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,1004.80 989.60,1004.80"/>
        <lane id=":F5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,1001.60 989.60,1001.60"/>
    </edge>
    <edge id=":F5_7" function="internal">
        <lane id=":F5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,1001.60 1005.44,1000.89"/>
    </edge>
    <edge id=":F5_17" function="internal">
        <lane id=":F5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,1000.89 1005.15,1000.85 1001.40,998.60 999.15,994.85 998.40,989.60"/>
    </edge>
    <edge id=":F5_8" function="internal">
        <lane id=":F5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,989.60 1005.15,992.05 1006.20,993.80 1007.95,994.85 1010.40,995.20"/>
    </edge>
    <edge id=":F5_9" function="internal">
        <lane id=":F5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,989.60 1004.80,1010.40"/>
        <lane id=":F5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,989.60 1001.60,1010.40"/>
    </edge>
    <edge id=":F5_11" function="internal">
        <lane id=":F5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,989.60 1000.89,994.56"/>
    </edge>
    <edge id=":F5_18" function="internal">
        <lane id=":F5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,994.56 1000.85,994.85 998.60,998.60 994.85,1000.85 989.60,1001.60"/>
    </edge>
    <edge id=":F5_12" function="internal">
        <lane id=":F5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,995.20 992.05,994.85 993.80,993.80 994.85,992.05 995.20,989.60"/>
    </edge>
    <edge id=":F5_13" function="internal">
        <lane id=":F5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,995.20 1010.40,995.20"/>
        <lane id=":F5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,998.40 1010.40,998.40"/>
    </edge>
    <edge id=":F5_15" function="internal">
        <lane id=":F5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,998.40 994.56,999.11"/>
    </edge>
    <edge id=":F5_19" function="internal">
        <lane id=":F5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,999.11 994.85,999.15 998.60,1001.40 1000.85,1005.15 1001.60,1010.40"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,1210.40 994.85,1207.95 993.80,1206.20 992.05,1205.15 989.60,1204.80"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,1210.40 995.20,1189.60"/>
        <lane id=":F6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,1210.40 998.40,1189.60"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,1210.40 999.11,1205.44"/>
    </edge>
    <edge id=":F6_16" function="internal">
        <lane id=":F6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,1205.44 999.15,1205.15 1001.40,1201.40 1005.15,1199.15 1010.40,1198.40"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,1204.80 1007.95,1205.15 1006.20,1206.20 1005.15,1207.95 1004.80,1210.40"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,1204.80 989.60,1204.80"/>
        <lane id=":F6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,1201.60 989.60,1201.60"/>
    </edge>
    <edge id=":F6_7" function="internal">
        <lane id=":F6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,1201.60 1005.44,1200.89"/>
    </edge>
    <edge id=":F6_17" function="internal">
        <lane id=":F6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,1200.89 1005.15,1200.85 1001.40,1198.60 999.15,1194.85 998.40,1189.60"/>
    </edge>
    <edge id=":F6_8" function="internal">
        <lane id=":F6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,1189.60 1005.15,1192.05 1006.20,1193.80 1007.95,1194.85 1010.40,1195.20"/>
    </edge>
    <edge id=":F6_9" function="internal">
        <lane id=":F6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,1189.60 1004.80,1210.40"/>
        <lane id=":F6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,1189.60 1001.60,1210.40"/>
    </edge>
    <edge id=":F6_11" function="internal">
        <lane id=":F6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,1189.60 1000.89,1194.56"/>
    </edge>
    <edge id=":F6_18" function="internal">
        <lane id=":F6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,1194.56 1000.85,1194.85 998.60,1198.60 994.85,1200.85 989.60,1201.60"/>
    </edge>
    <edge id=":F6_12" function="internal">
        <lane id=":F6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,1195.20 992.05,1194.85 993.80,1193.80 994.85,1192.05 995.20,1189.60"/>
    </edge>
    <edge id=":F6_13" function="internal">
        <lane id=":F6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,1195.20 1010.40,1195.20"/>
        <lane id=":F6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,1198.40 1010.40,1198.40"/>
    </edge>
    <edge id=":F6_15" function="internal">
        <lane id=":F6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,1198.40 994.56,1199.11"/>
    </edge>
    <edge id=":F6_19" function="internal">
        <lane id=":F6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,1199.11 994.85,1199.15 998.60,1201.40 1000.85,1205.15 1001.60,1210.40"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,1410.40 994.85,1407.95 993.80,1406.20 992.05,1405.15 989.60,1404.80"/>
    </edge>
    <edge id=":F7_1" function="internal">
        <lane id=":F7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,1410.40 995.20,1389.60"/>
        <lane id=":F7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,1410.40 998.40,1389.60"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,1410.40 999.11,1405.44"/>
    </edge>
    <edge id=":F7_16" function="internal">
        <lane id=":F7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,1405.44 999.15,1405.15 1001.40,1401.40 1005.15,1399.15 1010.40,1398.40"/>
    </edge>
    <edge id=":F7_4" function="internal">
        <lane id=":F7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,1404.80 1007.95,1405.15 1006.20,1406.20 1005.15,1407.95 1004.80,1410.40"/>
    </edge>
    <edge id=":F7_5" function="internal">
        <lane id=":F7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,1404.80 989.60,1404.80"/>
        <lane id=":F7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,1401.60 989.60,1401.60"/>
    </edge>
    <edge id=":F7_7" function="internal">
        <lane id=":F7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,1401.60 1005.44,1400.89"/>
    </edge>
    <edge id=":F7_17" function="internal">
        <lane id=":F7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,1400.89 1005.15,1400.85 1001.40,1398.60 999.15,1394.85 998.40,1389.60"/>
    </edge>
    <edge id=":F7_8" function="internal">
        <lane id=":F7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,1389.60 1005.15,1392.05 1006.20,1393.80 1007.95,1394.85 1010.40,1395.20"/>
    </edge>
    <edge id=":F7_9" function="internal">
        <lane id=":F7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,1389.60 1004.80,1410.40"/>
        <lane id=":F7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,1389.60 1001.60,1410.40"/>
    </edge>
    <edge id=":F7_11" function="internal">
        <lane id=":F7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,1389.60 1000.89,1394.56"/>
    </edge>
    <edge id=":F7_18" function="internal">
        <lane id=":F7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,1394.56 1000.85,1394.85 998.60,1398.60 994.85,1400.85 989.60,1401.60"/>
    </edge>
    <edge id=":F7_12" function="internal">
        <lane id=":F7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,1395.20 992.05,1394.85 993.80,1393.80 994.85,1392.05 995.20,1389.60"/>
    </edge>
    <edge id=":F7_13" function="internal">
        <lane id=":F7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,1395.20 1010.40,1395.20"/>
        <lane id=":F7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,1398.40 1010.40,1398.40"/>
    </edge>
    <edge id=":F7_15" function="internal">
        <lane id=":F7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,1398.40 994.56,1399.11"/>
    </edge>
    <edge id=":F7_19" function="internal">
        <lane id=":F7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,1399.11 994.85,1399.15 998.60,1401.40 1000.85,1405.15 1001.60,1410.40"/>
    </edge>
    <edge id=":F8_0" function="internal">
        <lane id=":F8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="995.20,1610.40 994.85,1607.95 993.80,1606.20 992.05,1605.15 989.60,1604.80"/>
    </edge>
    <edge id=":F8_1" function="internal">
        <lane id=":F8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="995.20,1610.40 995.20,1589.60"/>
        <lane id=":F8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="998.40,1610.40 998.40,1589.60"/>
    </edge>
    <edge id=":F8_3" function="internal">
        <lane id=":F8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="998.40,1610.40 999.11,1605.44"/>
    </edge>
    <edge id=":F8_16" function="internal">
        <lane id=":F8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="999.11,1605.44 999.15,1605.15 1001.40,1601.40 1005.15,1599.15 1010.40,1598.40"/>
    </edge>
    <edge id=":F8_4" function="internal">
        <lane id=":F8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1010.40,1604.80 1007.95,1605.15 1006.20,1606.20 1005.15,1607.95 1004.80,1610.40"/>
    </edge>
    <edge id=":F8_5" function="internal">
        <lane id=":F8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,1604.80 989.60,1604.80"/>
        <lane id=":F8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,1601.60 989.60,1601.60"/>
    </edge>
    <edge id=":F8_7" function="internal">
        <lane id=":F8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,1601.60 1005.44,1600.89"/>
    </edge>
    <edge id=":F8_17" function="internal">
        <lane id=":F8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,1600.89 1005.15,1600.85 1001.40,1598.60 999.15,1594.85 998.40,1589.60"/>
    </edge>
    <edge id=":F8_8" function="internal">
        <lane id=":F8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,1589.60 1005.15,1592.05 1006.20,1593.80 1007.95,1594.85 1010.40,1595.20"/>
    </edge>
    <edge id=":F8_9" function="internal">
        <lane id=":F8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1004.80,1589.60 1004.80,1610.40"/>
        <lane id=":F8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1001.60,1589.60 1001.60,1610.40"/>
    </edge>
    <edge id=":F8_11" function="internal">
        <lane id=":F8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1001.60,1589.60 1000.89,1594.56"/>
    </edge>
    <edge id=":F8_18" function="internal">
        <lane id=":F8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1000.89,1594.56 1000.85,1594.85 998.60,1598.60 994.85,1600.85 989.60,1601.60"/>
    </edge>
    <edge id=":F8_12" function="internal">
        <lane id=":F8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,1595.20 992.05,1594.85 993.80,1593.80 994.85,1592.05 995.20,1589.60"/>
    </edge>
    <edge id=":F8_13" function="internal">
        <lane id=":F8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,1595.20 1010.40,1595.20"/>
        <lane id=":F8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,1598.40 1010.40,1598.40"/>
    </edge>
    <edge id=":F8_15" function="internal">
        <lane id=":F8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="989.60,1598.40 994.56,1599.11"/>
    </edge>
    <edge id=":F8_19" function="internal">
        <lane id=":F8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="994.56,1599.11 994.85,1599.15 998.60,1601.40 1000.85,1605.15 1001.60,1610.40"/>
    </edge>
    <edge id=":F9_0" function="internal">
        <lane id=":F9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1010.40,1804.80 989.60,1804.80"/>
        <lane id=":F9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1010.40,1801.60 989.60,1801.60"/>
    </edge>
    <edge id=":F9_2" function="internal">
        <lane id=":F9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1010.40,1801.60 1005.44,1800.89"/>
    </edge>
    <edge id=":F9_9" function="internal">
        <lane id=":F9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1005.44,1800.89 1005.15,1800.85 1001.40,1798.60 999.15,1794.85 998.40,1789.60"/>
    </edge>
    <edge id=":F9_3" function="internal">
        <lane id=":F9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1004.80,1789.60 1005.15,1792.05 1006.20,1793.80 1007.95,1794.85 1010.40,1795.20"/>
        <lane id=":F9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1001.60,1789.60 1002.15,1793.45 1003.80,1796.20 1006.55,1797.85 1010.40,1798.40"/>
    </edge>
    <edge id=":F9_5" function="internal">
        <lane id=":F9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1001.60,1789.60 1000.85,1794.85 998.60,1798.60 994.85,1800.85 989.60,1801.60"/>
    </edge>
    <edge id=":F9_6" function="internal">
        <lane id=":F9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="989.60,1795.20 992.05,1794.85 993.80,1793.80 994.85,1792.05 995.20,1789.60"/>
    </edge>
    <edge id=":F9_7" function="internal">
        <lane id=":F9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="989.60,1795.20 1010.40,1795.20"/>
        <lane id=":F9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="989.60,1798.40 1010.40,1798.40"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,10.40 1194.85,7.95 1193.80,6.20 1192.05,5.15 1189.60,4.80"/>
        <lane id=":G0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1198.40,10.40 1197.85,6.55 1196.20,3.80 1193.45,2.15 1189.60,1.60"/>
    </edge>
    <edge id=":G0_2" function="internal">
        <lane id=":G0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1198.40,10.40 1199.15,5.15 1201.40,1.40 1205.15,-0.85 1210.40,-1.60"/>
    </edge>
    <edge id=":G0_3" function="internal">
        <lane id=":G0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,4.80 1207.95,5.15 1206.20,6.20 1205.15,7.95 1204.80,10.40"/>
    </edge>
    <edge id=":G0_4" function="internal">
        <lane id=":G0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,4.80 1189.60,4.80"/>
        <lane id=":G0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,1.60 1189.60,1.60"/>
    </edge>
    <edge id=":G0_6" function="internal">
        <lane id=":G0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,-4.80 1210.40,-4.80"/>
        <lane id=":G0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,-1.60 1210.40,-1.60"/>
    </edge>
    <edge id=":G0_8" function="internal">
        <lane id=":G0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,-1.60 1194.56,-0.89"/>
    </edge>
    <edge id=":G0_9" function="internal">
        <lane id=":G0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,-0.89 1194.85,-0.85 1198.60,1.40 1200.85,5.15 1201.60,10.40"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,210.40 1194.85,207.95 1193.80,206.20 1192.05,205.15 1189.60,204.80"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,210.40 1195.20,189.60"/>
        <lane id=":G1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,210.40 1198.40,189.60"/>
    </edge>
    <edge id=":G1_3" function="internal">
        <lane id=":G1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,210.40 1199.11,205.44"/>
    </edge>
    <edge id=":G1_16" function="internal">
        <lane id=":G1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,205.44 1199.15,205.15 1201.40,201.40 1205.15,199.15 1210.40,198.40"/>
    </edge>
    <edge id=":G1_4" function="internal">
        <lane id=":G1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,204.80 1207.95,205.15 1206.20,206.20 1205.15,207.95 1204.80,210.40"/>
    </edge>
    <edge id=":G1_5" function="internal">
        <lane id=":G1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,204.80 1189.60,204.80"/>
        <lane id=":G1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,201.60 1189.60,201.60"/>
    </edge>
    <edge id=":G1_7" function="internal">
        <lane id=":G1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,201.60 1205.44,200.89"/>
    </edge>
    <edge id=":G1_17" function="internal">
        <lane id=":G1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,200.89 1205.15,200.85 1201.40,198.60 1199.15,194.85 1198.40,189.60"/>
    </edge>
    <edge id=":G1_8" function="internal">
        <lane id=":G1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,189.60 1205.15,192.05 1206.20,193.80 1207.95,194.85 1210.40,195.20"/>
    </edge>
    <edge id=":G1_9" function="internal">
        <lane id=":G1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,189.60 1204.80,210.40"/>
        <lane id=":G1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,189.60 1201.60,210.40"/>
    </edge>
    <edge id=":G1_11" function="internal">
        <lane id=":G1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,189.60 1200.89,194.56"/>
    </edge>
    <edge id=":G1_18" function="internal">
        <lane id=":G1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,194.56 1200.85,194.85 1198.60,198.60 1194.85,200.85 1189.60,201.60"/>
    </edge>
    <edge id=":G1_12" function="internal">
        <lane id=":G1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,195.20 1192.05,194.85 1193.80,193.80 1194.85,192.05 1195.20,189.60"/>
    </edge>
    <edge id=":G1_13" function="internal">
        <lane id=":G1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,195.20 1210.40,195.20"/>
        <lane id=":G1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,198.40 1210.40,198.40"/>
    </edge>
    <edge id=":G1_15" function="internal">
        <lane id=":G1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,198.40 1194.56,199.11"/>
    </edge>
    <edge id=":G1_19" function="internal">
        <lane id=":G1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,199.11 1194.85,199.15 1198.60,201.40 1200.85,205.15 1201.60,210.40"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,410.40 1194.85,407.95 1193.80,406.20 1192.05,405.15 1189.60,404.80"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,410.40 1195.20,389.60"/>
        <lane id=":G2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,410.40 1198.40,389.60"/>
    </edge>
    <edge id=":G2_3" function="internal">
        <lane id=":G2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,410.40 1199.11,405.44"/>
    </edge>
    <edge id=":G2_16" function="internal">
        <lane id=":G2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,405.44 1199.15,405.15 1201.40,401.40 1205.15,399.15 1210.40,398.40"/>
    </edge>
    <edge id=":G2_4" function="internal">
        <lane id=":G2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,404.80 1207.95,405.15 1206.20,406.20 1205.15,407.95 1204.80,410.40"/>
    </edge>
    <edge id=":G2_5" function="internal">
        <lane id=":G2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,404.80 1189.60,404.80"/>
        <lane id=":G2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,401.60 1189.60,401.60"/>
    </edge>
    <edge id=":G2_7" function="internal">
        <lane id=":G2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,401.60 1205.44,400.89"/>
    </edge>
    <edge id=":G2_17" function="internal">
        <lane id=":G2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,400.89 1205.15,400.85 1201.40,398.60 1199.15,394.85 1198.40,389.60"/>
    </edge>
    <edge id=":G2_8" function="internal">
        <lane id=":G2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,389.60 1205.15,392.05 1206.20,393.80 1207.95,394.85 1210.40,395.20"/>
    </edge>
    <edge id=":G2_9" function="internal">
        <lane id=":G2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,389.60 1204.80,410.40"/>
        <lane id=":G2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,389.60 1201.60,410.40"/>
    </edge>
    <edge id=":G2_11" function="internal">
        <lane id=":G2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,389.60 1200.89,394.56"/>
    </edge>
    <edge id=":G2_18" function="internal">
        <lane id=":G2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,394.56 1200.85,394.85 1198.60,398.60 1194.85,400.85 1189.60,401.60"/>
    </edge>
    <edge id=":G2_12" function="internal">
        <lane id=":G2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,395.20 1192.05,394.85 1193.80,393.80 1194.85,392.05 1195.20,389.60"/>
    </edge>
    <edge id=":G2_13" function="internal">
        <lane id=":G2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,395.20 1210.40,395.20"/>
        <lane id=":G2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,398.40 1210.40,398.40"/>
    </edge>
    <edge id=":G2_15" function="internal">
        <lane id=":G2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,398.40 1194.56,399.11"/>
    </edge>
    <edge id=":G2_19" function="internal">
        <lane id=":G2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,399.11 1194.85,399.15 1198.60,401.40 1200.85,405.15 1201.60,410.40"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,610.40 1194.85,607.95 1193.80,606.20 1192.05,605.15 1189.60,604.80"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,610.40 1195.20,589.60"/>
        <lane id=":G3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,610.40 1198.40,589.60"/>
    </edge>
    <edge id=":G3_3" function="internal">
        <lane id=":G3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,610.40 1199.11,605.44"/>
    </edge>
    <edge id=":G3_16" function="internal">
        <lane id=":G3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,605.44 1199.15,605.15 1201.40,601.40 1205.15,599.15 1210.40,598.40"/>
    </edge>
    <edge id=":G3_4" function="internal">
        <lane id=":G3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,604.80 1207.95,605.15 1206.20,606.20 1205.15,607.95 1204.80,610.40"/>
    </edge>
    <edge id=":G3_5" function="internal">
        <lane id=":G3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,604.80 1189.60,604.80"/>
        <lane id=":G3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,601.60 1189.60,601.60"/>
    </edge>
    <edge id=":G3_7" function="internal">
        <lane id=":G3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,601.60 1205.44,600.89"/>
    </edge>
    <edge id=":G3_17" function="internal">
        <lane id=":G3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,600.89 1205.15,600.85 1201.40,598.60 1199.15,594.85 1198.40,589.60"/>
    </edge>
    <edge id=":G3_8" function="internal">
        <lane id=":G3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,589.60 1205.15,592.05 1206.20,593.80 1207.95,594.85 1210.40,595.20"/>
    </edge>
    <edge id=":G3_9" function="internal">
        <lane id=":G3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,589.60 1204.80,610.40"/>
        <lane id=":G3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,589.60 1201.60,610.40"/>
    </edge>
    <edge id=":G3_11" function="internal">
        <lane id=":G3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,589.60 1200.89,594.56"/>
    </edge>
    <edge id=":G3_18" function="internal">
        <lane id=":G3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,594.56 1200.85,594.85 1198.60,598.60 1194.85,600.85 1189.60,601.60"/>
    </edge>
    <edge id=":G3_12" function="internal">
        <lane id=":G3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,595.20 1192.05,594.85 1193.80,593.80 1194.85,592.05 1195.20,589.60"/>
    </edge>
    <edge id=":G3_13" function="internal">
        <lane id=":G3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,595.20 1210.40,595.20"/>
        <lane id=":G3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,598.40 1210.40,598.40"/>
    </edge>
    <edge id=":G3_15" function="internal">
        <lane id=":G3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,598.40 1194.56,599.11"/>
    </edge>
    <edge id=":G3_19" function="internal">
        <lane id=":G3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,599.11 1194.85,599.15 1198.60,601.40 1200.85,605.15 1201.60,610.40"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,810.40 1194.85,807.95 1193.80,806.20 1192.05,805.15 1189.60,804.80"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,810.40 1195.20,789.60"/>
        <lane id=":G4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,810.40 1198.40,789.60"/>
    </edge>
    <edge id=":G4_3" function="internal">
        <lane id=":G4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,810.40 1199.11,805.44"/>
    </edge>
    <edge id=":G4_16" function="internal">
        <lane id=":G4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,805.44 1199.15,805.15 1201.40,801.40 1205.15,799.15 1210.40,798.40"/>
    </edge>
    <edge id=":G4_4" function="internal">
        <lane id=":G4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,804.80 1207.95,805.15 1206.20,806.20 1205.15,807.95 1204.80,810.40"/>
    </edge>
    <edge id=":G4_5" function="internal">
        <lane id=":G4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,804.80 1189.60,804.80"/>
        <lane id=":G4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,801.60 1189.60,801.60"/>
    </edge>
    <edge id=":G4_7" function="internal">
        <lane id=":G4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,801.60 1205.44,800.89"/>
    </edge>
    <edge id=":G4_17" function="internal">
        <lane id=":G4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,800.89 1205.15,800.85 1201.40,798.60 1199.15,794.85 1198.40,789.60"/>
    </edge>
    <edge id=":G4_8" function="internal">
        <lane id=":G4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,789.60 1205.15,792.05 1206.20,793.80 1207.95,794.85 1210.40,795.20"/>
    </edge>
    <edge id=":G4_9" function="internal">
        <lane id=":G4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,789.60 1204.80,810.40"/>
        <lane id=":G4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,789.60 1201.60,810.40"/>
    </edge>
    <edge id=":G4_11" function="internal">
        <lane id=":G4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,789.60 1200.89,794.56"/>
    </edge>
    <edge id=":G4_18" function="internal">
        <lane id=":G4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,794.56 1200.85,794.85 1198.60,798.60 1194.85,800.85 1189.60,801.60"/>
    </edge>
    <edge id=":G4_12" function="internal">
        <lane id=":G4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,795.20 1192.05,794.85 1193.80,793.80 1194.85,792.05 1195.20,789.60"/>
    </edge>
    <edge id=":G4_13" function="internal">
        <lane id=":G4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,795.20 1210.40,795.20"/>
        <lane id=":G4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,798.40 1210.40,798.40"/>
    </edge>
    <edge id=":G4_15" function="internal">
        <lane id=":G4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,798.40 1194.56,799.11"/>
    </edge>
    <edge id=":G4_19" function="internal">
        <lane id=":G4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,799.11 1194.85,799.15 1198.60,801.40 1200.85,805.15 1201.60,810.40"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,1010.40 1194.85,1007.95 1193.80,1006.20 1192.05,1005.15 1189.60,1004.80"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,1010.40 1195.20,989.60"/>
        <lane id=":G5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,1010.40 1198.40,989.60"/>
    </edge>
    <edge id=":G5_3" function="internal">
        <lane id=":G5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,1010.40 1199.11,1005.44"/>
    </edge>
    <edge id=":G5_16" function="internal">
        <lane id=":G5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,1005.44 1199.15,1005.15 1201.40,1001.40 1205.15,999.15 1210.40,998.40"/>
    </edge>
    <edge id=":G5_4" function="internal">
        <lane id=":G5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,1004.80 1207.95,1005.15 1206.20,1006.20 1205.15,1007.95 1204.80,1010.40"/>
    </edge>
    <edge id=":G5_5" function="internal">
        <lane id=":G5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,1004.80 1189.60,1004.80"/>
        <lane id=":G5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,1001.60 1189.60,1001.60"/>
    </edge>
    <edge id=":G5_7" function="internal">
        <lane id=":G5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,1001.60 1205.44,1000.89"/>
    </edge>
    <edge id=":G5_17" function="internal">
        <lane id=":G5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,1000.89 1205.15,1000.85 1201.40,998.60 1199.15,994.85 1198.40,989.60"/>
    </edge>
    <edge id=":G5_8" function="internal">
        <lane id=":G5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,989.60 1205.15,992.05 1206.20,993.80 1207.95,994.85 1210.40,995.20"/>
    </edge>
    <edge id=":G5_9" function="internal">
        <lane id=":G5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,989.60 1204.80,1010.40"/>
        <lane id=":G5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,989.60 1201.60,1010.40"/>
    </edge>
    <edge id=":G5_11" function="internal">
        <lane id=":G5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,989.60 1200.89,994.56"/>
    </edge>
    <edge id=":G5_18" function="internal">
        <lane id=":G5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,994.56 1200.85,994.85 1198.60,998.60 1194.85,1000.85 1189.60,1001.60"/>
    </edge>
    <edge id=":G5_12" function="internal">
        <lane id=":G5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,995.20 1192.05,994.85 1193.80,993.80 1194.85,992.05 1195.20,989.60"/>
    </edge>
    <edge id=":G5_13" function="internal">
        <lane id=":G5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,995.20 1210.40,995.20"/>
        <lane id=":G5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,998.40 1210.40,998.40"/>
    </edge>
    <edge id=":G5_15" function="internal">
        <lane id=":G5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,998.40 1194.56,999.11"/>
    </edge>
    <edge id=":G5_19" function="internal">
        <lane id=":G5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,999.11 1194.85,999.15 1198.60,1001.40 1200.85,1005.15 1201.60,1010.40"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,1210.40 1194.85,1207.95 1193.80,1206.20 1192.05,1205.15 1189.60,1204.80"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,1210.40 1195.20,1189.60"/>
        <lane id=":G6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,1210.40 1198.40,1189.60"/>
    </edge>
    <edge id=":G6_3" function="internal">
        <lane id=":G6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,1210.40 1199.11,1205.44"/>
    </edge>
    <edge id=":G6_16" function="internal">
        <lane id=":G6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,1205.44 1199.15,1205.15 1201.40,1201.40 1205.15,1199.15 1210.40,1198.40"/>
    </edge>
    <edge id=":G6_4" function="internal">
        <lane id=":G6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,1204.80 1207.95,1205.15 1206.20,1206.20 1205.15,1207.95 1204.80,1210.40"/>
    </edge>
    <edge id=":G6_5" function="internal">
        <lane id=":G6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,1204.80 1189.60,1204.80"/>
        <lane id=":G6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,1201.60 1189.60,1201.60"/>
    </edge>
    <edge id=":G6_7" function="internal">
        <lane id=":G6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,1201.60 1205.44,1200.89"/>
    </edge>
    <edge id=":G6_17" function="internal">
        <lane id=":G6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,1200.89 1205.15,1200.85 1201.40,1198.60 1199.15,1194.85 1198.40,1189.60"/>
    </edge>
    <edge id=":G6_8" function="internal">
        <lane id=":G6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,1189.60 1205.15,1192.05 1206.20,1193.80 1207.95,1194.85 1210.40,1195.20"/>
    </edge>
    <edge id=":G6_9" function="internal">
        <lane id=":G6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,1189.60 1204.80,1210.40"/>
        <lane id=":G6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,1189.60 1201.60,1210.40"/>
    </edge>
    <edge id=":G6_11" function="internal">
        <lane id=":G6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,1189.60 1200.89,1194.56"/>
    </edge>
    <edge id=":G6_18" function="internal">
        <lane id=":G6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,1194.56 1200.85,1194.85 1198.60,1198.60 1194.85,1200.85 1189.60,1201.60"/>
    </edge>
    <edge id=":G6_12" function="internal">
        <lane id=":G6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,1195.20 1192.05,1194.85 1193.80,1193.80 1194.85,1192.05 1195.20,1189.60"/>
    </edge>
    <edge id=":G6_13" function="internal">
        <lane id=":G6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,1195.20 1210.40,1195.20"/>
        <lane id=":G6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,1198.40 1210.40,1198.40"/>
    </edge>
    <edge id=":G6_15" function="internal">
        <lane id=":G6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,1198.40 1194.56,1199.11"/>
    </edge>
    <edge id=":G6_19" function="internal">
        <lane id=":G6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,1199.11 1194.85,1199.15 1198.60,1201.40 1200.85,1205.15 1201.60,1210.40"/>
    </edge>
    <edge id=":G7_0" function="internal">
        <lane id=":G7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,1410.40 1194.85,1407.95 1193.80,1406.20 1192.05,1405.15 1189.60,1404.80"/>
    </edge>
    <edge id=":G7_1" function="internal">
        <lane id=":G7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,1410.40 1195.20,1389.60"/>
        <lane id=":G7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,1410.40 1198.40,1389.60"/>
    </edge>
    <edge id=":G7_3" function="internal">
        <lane id=":G7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,1410.40 1199.11,1405.44"/>
    </edge>
    <edge id=":G7_16" function="internal">
        <lane id=":G7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,1405.44 1199.15,1405.15 1201.40,1401.40 1205.15,1399.15 1210.40,1398.40"/>
    </edge>
    <edge id=":G7_4" function="internal">
        <lane id=":G7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,1404.80 1207.95,1405.15 1206.20,1406.20 1205.15,1407.95 1204.80,1410.40"/>
    </edge>
    <edge id=":G7_5" function="internal">
        <lane id=":G7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,1404.80 1189.60,1404.80"/>
        <lane id=":G7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,1401.60 1189.60,1401.60"/>
    </edge>
    <edge id=":G7_7" function="internal">
        <lane id=":G7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,1401.60 1205.44,1400.89"/>
    </edge>
    <edge id=":G7_17" function="internal">
        <lane id=":G7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,1400.89 1205.15,1400.85 1201.40,1398.60 1199.15,1394.85 1198.40,1389.60"/>
    </edge>
    <edge id=":G7_8" function="internal">
        <lane id=":G7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,1389.60 1205.15,1392.05 1206.20,1393.80 1207.95,1394.85 1210.40,1395.20"/>
    </edge>
    <edge id=":G7_9" function="internal">
        <lane id=":G7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,1389.60 1204.80,1410.40"/>
        <lane id=":G7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,1389.60 1201.60,1410.40"/>
    </edge>
    <edge id=":G7_11" function="internal">
        <lane id=":G7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,1389.60 1200.89,1394.56"/>
    </edge>
    <edge id=":G7_18" function="internal">
        <lane id=":G7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,1394.56 1200.85,1394.85 1198.60,1398.60 1194.85,1400.85 1189.60,1401.60"/>
    </edge>
    <edge id=":G7_12" function="internal">
        <lane id=":G7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,1395.20 1192.05,1394.85 1193.80,1393.80 1194.85,1392.05 1195.20,1389.60"/>
    </edge>
    <edge id=":G7_13" function="internal">
        <lane id=":G7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,1395.20 1210.40,1395.20"/>
        <lane id=":G7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,1398.40 1210.40,1398.40"/>
    </edge>
    <edge id=":G7_15" function="internal">
        <lane id=":G7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,1398.40 1194.56,1399.11"/>
    </edge>
    <edge id=":G7_19" function="internal">
        <lane id=":G7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,1399.11 1194.85,1399.15 1198.60,1401.40 1200.85,1405.15 1201.60,1410.40"/>
    </edge>
    <edge id=":G8_0" function="internal">
        <lane id=":G8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1195.20,1610.40 1194.85,1607.95 1193.80,1606.20 1192.05,1605.15 1189.60,1604.80"/>
    </edge>
    <edge id=":G8_1" function="internal">
        <lane id=":G8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1195.20,1610.40 1195.20,1589.60"/>
        <lane id=":G8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1198.40,1610.40 1198.40,1589.60"/>
    </edge>
    <edge id=":G8_3" function="internal">
        <lane id=":G8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1198.40,1610.40 1199.11,1605.44"/>
    </edge>
    <edge id=":G8_16" function="internal">
        <lane id=":G8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1199.11,1605.44 1199.15,1605.15 1201.40,1601.40 1205.15,1599.15 1210.40,1598.40"/>
    </edge>
    <edge id=":G8_4" function="internal">
        <lane id=":G8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1210.40,1604.80 1207.95,1605.15 1206.20,1606.20 1205.15,1607.95 1204.80,1610.40"/>
    </edge>
    <edge id=":G8_5" function="internal">
        <lane id=":G8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,1604.80 1189.60,1604.80"/>
        <lane id=":G8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,1601.60 1189.60,1601.60"/>
    </edge>
    <edge id=":G8_7" function="internal">
        <lane id=":G8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,1601.60 1205.44,1600.89"/>
    </edge>
    <edge id=":G8_17" function="internal">
        <lane id=":G8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,1600.89 1205.15,1600.85 1201.40,1598.60 1199.15,1594.85 1198.40,1589.60"/>
    </edge>
    <edge id=":G8_8" function="internal">
        <lane id=":G8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,1589.60 1205.15,1592.05 1206.20,1593.80 1207.95,1594.85 1210.40,1595.20"/>
    </edge>
    <edge id=":G8_9" function="internal">
        <lane id=":G8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1204.80,1589.60 1204.80,1610.40"/>
        <lane id=":G8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1201.60,1589.60 1201.60,1610.40"/>
    </edge>
    <edge id=":G8_11" function="internal">
        <lane id=":G8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1201.60,1589.60 1200.89,1594.56"/>
    </edge>
    <edge id=":G8_18" function="internal">
        <lane id=":G8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1200.89,1594.56 1200.85,1594.85 1198.60,1598.60 1194.85,1600.85 1189.60,1601.60"/>
    </edge>
    <edge id=":G8_12" function="internal">
        <lane id=":G8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,1595.20 1192.05,1594.85 1193.80,1593.80 1194.85,1592.05 1195.20,1589.60"/>
    </edge>
    <edge id=":G8_13" function="internal">
        <lane id=":G8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,1595.20 1210.40,1595.20"/>
        <lane id=":G8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,1598.40 1210.40,1598.40"/>
    </edge>
    <edge id=":G8_15" function="internal">
        <lane id=":G8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1189.60,1598.40 1194.56,1599.11"/>
    </edge>
    <edge id=":G8_19" function="internal">
        <lane id=":G8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1194.56,1599.11 1194.85,1599.15 1198.60,1601.40 1200.85,1605.15 1201.60,1610.40"/>
    </edge>
    <edge id=":G9_0" function="internal">
        <lane id=":G9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1210.40,1804.80 1189.60,1804.80"/>
        <lane id=":G9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1210.40,1801.60 1189.60,1801.60"/>
    </edge>
    <edge id=":G9_2" function="internal">
        <lane id=":G9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1210.40,1801.60 1205.44,1800.89"/>
    </edge>
    <edge id=":G9_9" function="internal">
        <lane id=":G9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1205.44,1800.89 1205.15,1800.85 1201.40,1798.60 1199.15,1794.85 1198.40,1789.60"/>
    </edge>
    <edge id=":G9_3" function="internal">
        <lane id=":G9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1204.80,1789.60 1205.15,1792.05 1206.20,1793.80 1207.95,1794.85 1210.40,1795.20"/>
        <lane id=":G9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1201.60,1789.60 1202.15,1793.45 1203.80,1796.20 1206.55,1797.85 1210.40,1798.40"/>
    </edge>
    <edge id=":G9_5" function="internal">
        <lane id=":G9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1201.60,1789.60 1200.85,1794.85 1198.60,1798.60 1194.85,1800.85 1189.60,1801.60"/>
    </edge>
    <edge id=":G9_6" function="internal">
        <lane id=":G9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1189.60,1795.20 1192.05,1794.85 1193.80,1793.80 1194.85,1792.05 1195.20,1789.60"/>
    </edge>
    <edge id=":G9_7" function="internal">
        <lane id=":G9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1189.60,1795.20 1210.40,1795.20"/>
        <lane id=":G9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1189.60,1798.40 1210.40,1798.40"/>
    </edge>
    <edge id=":H0_0" function="internal">
        <lane id=":H0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,10.40 1394.85,7.95 1393.80,6.20 1392.05,5.15 1389.60,4.80"/>
        <lane id=":H0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1398.40,10.40 1397.85,6.55 1396.20,3.80 1393.45,2.15 1389.60,1.60"/>
    </edge>
    <edge id=":H0_2" function="internal">
        <lane id=":H0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1398.40,10.40 1399.15,5.15 1401.40,1.40 1405.15,-0.85 1410.40,-1.60"/>
    </edge>
    <edge id=":H0_3" function="internal">
        <lane id=":H0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,4.80 1407.95,5.15 1406.20,6.20 1405.15,7.95 1404.80,10.40"/>
    </edge>
    <edge id=":H0_4" function="internal">
        <lane id=":H0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,4.80 1389.60,4.80"/>
        <lane id=":H0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,1.60 1389.60,1.60"/>
    </edge>
    <edge id=":H0_6" function="internal">
        <lane id=":H0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,-4.80 1410.40,-4.80"/>
        <lane id=":H0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,-1.60 1410.40,-1.60"/>
    </edge>
    <edge id=":H0_8" function="internal">
        <lane id=":H0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,-1.60 1394.56,-0.89"/>
    </edge>
    <edge id=":H0_9" function="internal">
        <lane id=":H0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,-0.89 1394.85,-0.85 1398.60,1.40 1400.85,5.15 1401.60,10.40"/>
    </edge>
    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,210.40 1394.85,207.95 1393.80,206.20 1392.05,205.15 1389.60,204.80"/>
    </edge>
    <edge id=":H1_1" function="internal">
        <lane id=":H1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,210.40 1395.20,189.60"/>
        <lane id=":H1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,210.40 1398.40,189.60"/>
    </edge>
    <edge id=":H1_3" function="internal">
        <lane id=":H1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,210.40 1399.11,205.44"/>
    </edge>
    <edge id=":H1_16" function="internal">
        <lane id=":H1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,205.44 1399.15,205.15 1401.40,201.40 1405.15,199.15 1410.40,198.40"/>
    </edge>
    <edge id=":H1_4" function="internal">
        <lane id=":H1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,204.80 1407.95,205.15 1406.20,206.20 1405.15,207.95 1404.80,210.40"/>
    </edge>
    <edge id=":H1_5" function="internal">
        <lane id=":H1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,204.80 1389.60,204.80"/>
        <lane id=":H1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,201.60 1389.60,201.60"/>
    </edge>
    <edge id=":H1_7" function="internal">
        <lane id=":H1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,201.60 1405.44,200.89"/>
    </edge>
    <edge id=":H1_17" function="internal">
        <lane id=":H1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,200.89 1405.15,200.85 1401.40,198.60 1399.15,194.85 1398.40,189.60"/>
    </edge>
    <edge id=":H1_8" function="internal">
        <lane id=":H1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,189.60 1405.15,192.05 1406.20,193.80 1407.95,194.85 1410.40,195.20"/>
    </edge>
    <edge id=":H1_9" function="internal">
        <lane id=":H1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,189.60 1404.80,210.40"/>
        <lane id=":H1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,189.60 1401.60,210.40"/>
    </edge>
    <edge id=":H1_11" function="internal">
        <lane id=":H1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,189.60 1400.89,194.56"/>
    </edge>
    <edge id=":H1_18" function="internal">
        <lane id=":H1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,194.56 1400.85,194.85 1398.60,198.60 1394.85,200.85 1389.60,201.60"/>
    </edge>
    <edge id=":H1_12" function="internal">
        <lane id=":H1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,195.20 1392.05,194.85 1393.80,193.80 1394.85,192.05 1395.20,189.60"/>
    </edge>
    <edge id=":H1_13" function="internal">
        <lane id=":H1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,195.20 1410.40,195.20"/>
        <lane id=":H1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,198.40 1410.40,198.40"/>
    </edge>
    <edge id=":H1_15" function="internal">
        <lane id=":H1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,198.40 1394.56,199.11"/>
    </edge>
    <edge id=":H1_19" function="internal">
        <lane id=":H1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,199.11 1394.85,199.15 1398.60,201.40 1400.85,205.15 1401.60,210.40"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,410.40 1394.85,407.95 1393.80,406.20 1392.05,405.15 1389.60,404.80"/>
    </edge>
    <edge id=":H2_1" function="internal">
        <lane id=":H2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,410.40 1395.20,389.60"/>
        <lane id=":H2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,410.40 1398.40,389.60"/>
    </edge>
    <edge id=":H2_3" function="internal">
        <lane id=":H2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,410.40 1399.11,405.44"/>
    </edge>
    <edge id=":H2_16" function="internal">
        <lane id=":H2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,405.44 1399.15,405.15 1401.40,401.40 1405.15,399.15 1410.40,398.40"/>
    </edge>
    <edge id=":H2_4" function="internal">
        <lane id=":H2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,404.80 1407.95,405.15 1406.20,406.20 1405.15,407.95 1404.80,410.40"/>
    </edge>
    <edge id=":H2_5" function="internal">
        <lane id=":H2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,404.80 1389.60,404.80"/>
        <lane id=":H2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,401.60 1389.60,401.60"/>
    </edge>
    <edge id=":H2_7" function="internal">
        <lane id=":H2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,401.60 1405.44,400.89"/>
    </edge>
    <edge id=":H2_17" function="internal">
        <lane id=":H2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,400.89 1405.15,400.85 1401.40,398.60 1399.15,394.85 1398.40,389.60"/>
    </edge>
    <edge id=":H2_8" function="internal">
        <lane id=":H2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,389.60 1405.15,392.05 1406.20,393.80 1407.95,394.85 1410.40,395.20"/>
    </edge>
    <edge id=":H2_9" function="internal">
        <lane id=":H2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,389.60 1404.80,410.40"/>
        <lane id=":H2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,389.60 1401.60,410.40"/>
    </edge>
    <edge id=":H2_11" function="internal">
        <lane id=":H2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,389.60 1400.89,394.56"/>
    </edge>
    <edge id=":H2_18" function="internal">
        <lane id=":H2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,394.56 1400.85,394.85 1398.60,398.60 1394.85,400.85 1389.60,401.60"/>
    </edge>
    <edge id=":H2_12" function="internal">
        <lane id=":H2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,395.20 1392.05,394.85 1393.80,393.80 1394.85,392.05 1395.20,389.60"/>
    </edge>
    <edge id=":H2_13" function="internal">
        <lane id=":H2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,395.20 1410.40,395.20"/>
        <lane id=":H2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,398.40 1410.40,398.40"/>
    </edge>
    <edge id=":H2_15" function="internal">
        <lane id=":H2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,398.40 1394.56,399.11"/>
    </edge>
    <edge id=":H2_19" function="internal">
        <lane id=":H2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,399.11 1394.85,399.15 1398.60,401.40 1400.85,405.15 1401.60,410.40"/>
    </edge>
    <edge id=":H3_0" function="internal">
        <lane id=":H3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,610.40 1394.85,607.95 1393.80,606.20 1392.05,605.15 1389.60,604.80"/>
    </edge>
    <edge id=":H3_1" function="internal">
        <lane id=":H3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,610.40 1395.20,589.60"/>
        <lane id=":H3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,610.40 1398.40,589.60"/>
    </edge>
    <edge id=":H3_3" function="internal">
        <lane id=":H3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,610.40 1399.11,605.44"/>
    </edge>
    <edge id=":H3_16" function="internal">
        <lane id=":H3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,605.44 1399.15,605.15 1401.40,601.40 1405.15,599.15 1410.40,598.40"/>
    </edge>
    <edge id=":H3_4" function="internal">
        <lane id=":H3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,604.80 1407.95,605.15 1406.20,606.20 1405.15,607.95 1404.80,610.40"/>
    </edge>
    <edge id=":H3_5" function="internal">
        <lane id=":H3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,604.80 1389.60,604.80"/>
        <lane id=":H3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,601.60 1389.60,601.60"/>
    </edge>
    <edge id=":H3_7" function="internal">
        <lane id=":H3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,601.60 1405.44,600.89"/>
    </edge>
    <edge id=":H3_17" function="internal">
        <lane id=":H3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,600.89 1405.15,600.85 1401.40,598.60 1399.15,594.85 1398.40,589.60"/>
    </edge>
    <edge id=":H3_8" function="internal">
        <lane id=":H3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,589.60 1405.15,592.05 1406.20,593.80 1407.95,594.85 1410.40,595.20"/>
    </edge>
    <edge id=":H3_9" function="internal">
        <lane id=":H3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,589.60 1404.80,610.40"/>
        <lane id=":H3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,589.60 1401.60,610.40"/>
    </edge>
    <edge id=":H3_11" function="internal">
        <lane id=":H3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,589.60 1400.89,594.56"/>
    </edge>
    <edge id=":H3_18" function="internal">
        <lane id=":H3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,594.56 1400.85,594.85 1398.60,598.60 1394.85,600.85 1389.60,601.60"/>
    </edge>
    <edge id=":H3_12" function="internal">
        <lane id=":H3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,595.20 1392.05,594.85 1393.80,593.80 1394.85,592.05 1395.20,589.60"/>
    </edge>
    <edge id=":H3_13" function="internal">
        <lane id=":H3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,595.20 1410.40,595.20"/>
        <lane id=":H3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,598.40 1410.40,598.40"/>
    </edge>
    <edge id=":H3_15" function="internal">
        <lane id=":H3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,598.40 1394.56,599.11"/>
    </edge>
    <edge id=":H3_19" function="internal">
        <lane id=":H3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,599.11 1394.85,599.15 1398.60,601.40 1400.85,605.15 1401.60,610.40"/>
    </edge>
    <edge id=":H4_0" function="internal">
        <lane id=":H4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,810.40 1394.85,807.95 1393.80,806.20 1392.05,805.15 1389.60,804.80"/>
    </edge>
    <edge id=":H4_1" function="internal">
        <lane id=":H4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,810.40 1395.20,789.60"/>
        <lane id=":H4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,810.40 1398.40,789.60"/>
    </edge>
    <edge id=":H4_3" function="internal">
        <lane id=":H4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,810.40 1399.11,805.44"/>
    </edge>
    <edge id=":H4_16" function="internal">
        <lane id=":H4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,805.44 1399.15,805.15 1401.40,801.40 1405.15,799.15 1410.40,798.40"/>
    </edge>
    <edge id=":H4_4" function="internal">
        <lane id=":H4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,804.80 1407.95,805.15 1406.20,806.20 1405.15,807.95 1404.80,810.40"/>
    </edge>
    <edge id=":H4_5" function="internal">
        <lane id=":H4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,804.80 1389.60,804.80"/>
        <lane id=":H4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,801.60 1389.60,801.60"/>
    </edge>
    <edge id=":H4_7" function="internal">
        <lane id=":H4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,801.60 1405.44,800.89"/>
    </edge>
    <edge id=":H4_17" function="internal">
        <lane id=":H4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,800.89 1405.15,800.85 1401.40,798.60 1399.15,794.85 1398.40,789.60"/>
    </edge>
    <edge id=":H4_8" function="internal">
        <lane id=":H4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,789.60 1405.15,792.05 1406.20,793.80 1407.95,794.85 1410.40,795.20"/>
    </edge>
    <edge id=":H4_9" function="internal">
        <lane id=":H4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,789.60 1404.80,810.40"/>
        <lane id=":H4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,789.60 1401.60,810.40"/>
    </edge>
    <edge id=":H4_11" function="internal">
        <lane id=":H4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,789.60 1400.89,794.56"/>
    </edge>
    <edge id=":H4_18" function="internal">
        <lane id=":H4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,794.56 1400.85,794.85 1398.60,798.60 1394.85,800.85 1389.60,801.60"/>
    </edge>
    <edge id=":H4_12" function="internal">
        <lane id=":H4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,795.20 1392.05,794.85 1393.80,793.80 1394.85,792.05 1395.20,789.60"/>
    </edge>
    <edge id=":H4_13" function="internal">
        <lane id=":H4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,795.20 1410.40,795.20"/>
        <lane id=":H4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,798.40 1410.40,798.40"/>
    </edge>
    <edge id=":H4_15" function="internal">
        <lane id=":H4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,798.40 1394.56,799.11"/>
    </edge>
    <edge id=":H4_19" function="internal">
        <lane id=":H4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,799.11 1394.85,799.15 1398.60,801.40 1400.85,805.15 1401.60,810.40"/>
    </edge>
    <edge id=":H5_0" function="internal">
        <lane id=":H5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,1010.40 1394.85,1007.95 1393.80,1006.20 1392.05,1005.15 1389.60,1004.80"/>
    </edge>
    <edge id=":H5_1" function="internal">
        <lane id=":H5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,1010.40 1395.20,989.60"/>
        <lane id=":H5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,1010.40 1398.40,989.60"/>
    </edge>
    <edge id=":H5_3" function="internal">
        <lane id=":H5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,1010.40 1399.11,1005.44"/>
    </edge>
    <edge id=":H5_16" function="internal">
        <lane id=":H5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,1005.44 1399.15,1005.15 1401.40,1001.40 1405.15,999.15 1410.40,998.40"/>
    </edge>
    <edge id=":H5_4" function="internal">
        <lane id=":H5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,1004.80 1407.95,1005.15 1406.20,1006.20 1405.15,1007.95 1404.80,1010.40"/>
    </edge>
    <edge id=":H5_5" function="internal">
        <lane id=":H5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,1004.80 1389.60,1004.80"/>
        <lane id=":H5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,1001.60 1389.60,1001.60"/>
    </edge>
    <edge id=":H5_7" function="internal">
        <lane id=":H5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,1001.60 1405.44,1000.89"/>
    </edge>
    <edge id=":H5_17" function="internal">
        <lane id=":H5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,1000.89 1405.15,1000.85 1401.40,998.60 1399.15,994.85 1398.40,989.60"/>
    </edge>
    <edge id=":H5_8" function="internal">
        <lane id=":H5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,989.60 1405.15,992.05 1406.20,993.80 1407.95,994.85 1410.40,995.20"/>
    </edge>
    <edge id=":H5_9" function="internal">
        <lane id=":H5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,989.60 1404.80,1010.40"/>
        <lane id=":H5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,989.60 1401.60,1010.40"/>
    </edge>
    <edge id=":H5_11" function="internal">
        <lane id=":H5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,989.60 1400.89,994.56"/>
    </edge>
    <edge id=":H5_18" function="internal">
        <lane id=":H5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,994.56 1400.85,994.85 1398.60,998.60 1394.85,1000.85 1389.60,1001.60"/>
    </edge>
    <edge id=":H5_12" function="internal">
        <lane id=":H5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,995.20 1392.05,994.85 1393.80,993.80 1394.85,992.05 1395.20,989.60"/>
    </edge>
    <edge id=":H5_13" function="internal">
        <lane id=":H5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,995.20 1410.40,995.20"/>
        <lane id=":H5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,998.40 1410.40,998.40"/>
    </edge>
    <edge id=":H5_15" function="internal">
        <lane id=":H5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,998.40 1394.56,999.11"/>
    </edge>
    <edge id=":H5_19" function="internal">
        <lane id=":H5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,999.11 1394.85,999.15 1398.60,1001.40 1400.85,1005.15 1401.60,1010.40"/>
    </edge>
    <edge id=":H6_0" function="internal">
        <lane id=":H6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,1210.40 1394.85,1207.95 1393.80,1206.20 1392.05,1205.15 1389.60,1204.80"/>
    </edge>
    <edge id=":H6_1" function="internal">
        <lane id=":H6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,1210.40 1395.20,1189.60"/>
        <lane id=":H6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,1210.40 1398.40,1189.60"/>
    </edge>
    <edge id=":H6_3" function="internal">
        <lane id=":H6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,1210.40 1399.11,1205.44"/>
    </edge>
    <edge id=":H6_16" function="internal">
        <lane id=":H6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,1205.44 1399.15,1205.15 1401.40,1201.40 1405.15,1199.15 1410.40,1198.40"/>
    </edge>
    <edge id=":H6_4" function="internal">
        <lane id=":H6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,1204.80 1407.95,1205.15 1406.20,1206.20 1405.15,1207.95 1404.80,1210.40"/>
    </edge>
    <edge id=":H6_5" function="internal">
        <lane id=":H6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,1204.80 1389.60,1204.80"/>
        <lane id=":H6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,1201.60 1389.60,1201.60"/>
    </edge>
    <edge id=":H6_7" function="internal">
        <lane id=":H6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,1201.60 1405.44,1200.89"/>
    </edge>
    <edge id=":H6_17" function="internal">
        <lane id=":H6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,1200.89 1405.15,1200.85 1401.40,1198.60 1399.15,1194.85 1398.40,1189.60"/>
    </edge>
    <edge id=":H6_8" function="internal">
        <lane id=":H6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,1189.60 1405.15,1192.05 1406.20,1193.80 1407.95,1194.85 1410.40,1195.20"/>
    </edge>
    <edge id=":H6_9" function="internal">
        <lane id=":H6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,1189.60 1404.80,1210.40"/>
        <lane id=":H6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,1189.60 1401.60,1210.40"/>
    </edge>
    <edge id=":H6_11" function="internal">
        <lane id=":H6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,1189.60 1400.89,1194.56"/>
    </edge>
    <edge id=":H6_18" function="internal">
        <lane id=":H6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,1194.56 1400.85,1194.85 1398.60,1198.60 1394.85,1200.85 1389.60,1201.60"/>
    </edge>
    <edge id=":H6_12" function="internal">
        <lane id=":H6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,1195.20 1392.05,1194.85 1393.80,1193.80 1394.85,1192.05 1395.20,1189.60"/>
    </edge>
    <edge id=":H6_13" function="internal">
        <lane id=":H6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,1195.20 1410.40,1195.20"/>
        <lane id=":H6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,1198.40 1410.40,1198.40"/>
    </edge>
    <edge id=":H6_15" function="internal">
        <lane id=":H6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,1198.40 1394.56,1199.11"/>
    </edge>
    <edge id=":H6_19" function="internal">
        <lane id=":H6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,1199.11 1394.85,1199.15 1398.60,1201.40 1400.85,1205.15 1401.60,1210.40"/>
    </edge>
    <edge id=":H7_0" function="internal">
        <lane id=":H7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,1410.40 1394.85,1407.95 1393.80,1406.20 1392.05,1405.15 1389.60,1404.80"/>
    </edge>
    <edge id=":H7_1" function="internal">
        <lane id=":H7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,1410.40 1395.20,1389.60"/>
        <lane id=":H7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,1410.40 1398.40,1389.60"/>
    </edge>
    <edge id=":H7_3" function="internal">
        <lane id=":H7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,1410.40 1399.11,1405.44"/>
    </edge>
    <edge id=":H7_16" function="internal">
        <lane id=":H7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,1405.44 1399.15,1405.15 1401.40,1401.40 1405.15,1399.15 1410.40,1398.40"/>
    </edge>
    <edge id=":H7_4" function="internal">
        <lane id=":H7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,1404.80 1407.95,1405.15 1406.20,1406.20 1405.15,1407.95 1404.80,1410.40"/>
    </edge>
    <edge id=":H7_5" function="internal">
        <lane id=":H7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,1404.80 1389.60,1404.80"/>
        <lane id=":H7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,1401.60 1389.60,1401.60"/>
    </edge>
    <edge id=":H7_7" function="internal">
        <lane id=":H7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,1401.60 1405.44,1400.89"/>
    </edge>
    <edge id=":H7_17" function="internal">
        <lane id=":H7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,1400.89 1405.15,1400.85 1401.40,1398.60 1399.15,1394.85 1398.40,1389.60"/>
    </edge>
    <edge id=":H7_8" function="internal">
        <lane id=":H7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,1389.60 1405.15,1392.05 1406.20,1393.80 1407.95,1394.85 1410.40,1395.20"/>
    </edge>
    <edge id=":H7_9" function="internal">
        <lane id=":H7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,1389.60 1404.80,1410.40"/>
        <lane id=":H7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,1389.60 1401.60,1410.40"/>
    </edge>
    <edge id=":H7_11" function="internal">
        <lane id=":H7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,1389.60 1400.89,1394.56"/>
    </edge>
    <edge id=":H7_18" function="internal">
        <lane id=":H7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,1394.56 1400.85,1394.85 1398.60,1398.60 1394.85,1400.85 1389.60,1401.60"/>
    </edge>
    <edge id=":H7_12" function="internal">
        <lane id=":H7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,1395.20 1392.05,1394.85 1393.80,1393.80 1394.85,1392.05 1395.20,1389.60"/>
    </edge>
    <edge id=":H7_13" function="internal">
        <lane id=":H7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,1395.20 1410.40,1395.20"/>
        <lane id=":H7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,1398.40 1410.40,1398.40"/>
    </edge>
    <edge id=":H7_15" function="internal">
        <lane id=":H7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,1398.40 1394.56,1399.11"/>
    </edge>
    <edge id=":H7_19" function="internal">
        <lane id=":H7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,1399.11 1394.85,1399.15 1398.60,1401.40 1400.85,1405.15 1401.60,1410.40"/>
    </edge>
    <edge id=":H8_0" function="internal">
        <lane id=":H8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1395.20,1610.40 1394.85,1607.95 1393.80,1606.20 1392.05,1605.15 1389.60,1604.80"/>
    </edge>
    <edge id=":H8_1" function="internal">
        <lane id=":H8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1395.20,1610.40 1395.20,1589.60"/>
        <lane id=":H8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1398.40,1610.40 1398.40,1589.60"/>
    </edge>
    <edge id=":H8_3" function="internal">
        <lane id=":H8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1398.40,1610.40 1399.11,1605.44"/>
    </edge>
    <edge id=":H8_16" function="internal">
        <lane id=":H8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1399.11,1605.44 1399.15,1605.15 1401.40,1601.40 1405.15,1599.15 1410.40,1598.40"/>
    </edge>
    <edge id=":H8_4" function="internal">
        <lane id=":H8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1410.40,1604.80 1407.95,1605.15 1406.20,1606.20 1405.15,1607.95 1404.80,1610.40"/>
    </edge>
    <edge id=":H8_5" function="internal">
        <lane id=":H8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,1604.80 1389.60,1604.80"/>
        <lane id=":H8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,1601.60 1389.60,1601.60"/>
    </edge>
    <edge id=":H8_7" function="internal">
        <lane id=":H8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,1601.60 1405.44,1600.89"/>
    </edge>
    <edge id=":H8_17" function="internal">
        <lane id=":H8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,1600.89 1405.15,1600.85 1401.40,1598.60 1399.15,1594.85 1398.40,1589.60"/>
    </edge>
    <edge id=":H8_8" function="internal">
        <lane id=":H8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,1589.60 1405.15,1592.05 1406.20,1593.80 1407.95,1594.85 1410.40,1595.20"/>
    </edge>
    <edge id=":H8_9" function="internal">
        <lane id=":H8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1404.80,1589.60 1404.80,1610.40"/>
        <lane id=":H8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1401.60,1589.60 1401.60,1610.40"/>
    </edge>
    <edge id=":H8_11" function="internal">
        <lane id=":H8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1401.60,1589.60 1400.89,1594.56"/>
    </edge>
    <edge id=":H8_18" function="internal">
        <lane id=":H8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1400.89,1594.56 1400.85,1594.85 1398.60,1598.60 1394.85,1600.85 1389.60,1601.60"/>
    </edge>
    <edge id=":H8_12" function="internal">
        <lane id=":H8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,1595.20 1392.05,1594.85 1393.80,1593.80 1394.85,1592.05 1395.20,1589.60"/>
    </edge>
    <edge id=":H8_13" function="internal">
        <lane id=":H8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,1595.20 1410.40,1595.20"/>
        <lane id=":H8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,1598.40 1410.40,1598.40"/>
    </edge>
    <edge id=":H8_15" function="internal">
        <lane id=":H8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1389.60,1598.40 1394.56,1599.11"/>
    </edge>
    <edge id=":H8_19" function="internal">
        <lane id=":H8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1394.56,1599.11 1394.85,1599.15 1398.60,1601.40 1400.85,1605.15 1401.60,1610.40"/>
    </edge>
    <edge id=":H9_0" function="internal">
        <lane id=":H9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1410.40,1804.80 1389.60,1804.80"/>
        <lane id=":H9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1410.40,1801.60 1389.60,1801.60"/>
    </edge>
    <edge id=":H9_2" function="internal">
        <lane id=":H9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1410.40,1801.60 1405.44,1800.89"/>
    </edge>
    <edge id=":H9_9" function="internal">
        <lane id=":H9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1405.44,1800.89 1405.15,1800.85 1401.40,1798.60 1399.15,1794.85 1398.40,1789.60"/>
    </edge>
    <edge id=":H9_3" function="internal">
        <lane id=":H9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1404.80,1789.60 1405.15,1792.05 1406.20,1793.80 1407.95,1794.85 1410.40,1795.20"/>
        <lane id=":H9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1401.60,1789.60 1402.15,1793.45 1403.80,1796.20 1406.55,1797.85 1410.40,1798.40"/>
    </edge>
    <edge id=":H9_5" function="internal">
        <lane id=":H9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1401.60,1789.60 1400.85,1794.85 1398.60,1798.60 1394.85,1800.85 1389.60,1801.60"/>
    </edge>
    <edge id=":H9_6" function="internal">
        <lane id=":H9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1389.60,1795.20 1392.05,1794.85 1393.80,1793.80 1394.85,1792.05 1395.20,1789.60"/>
    </edge>
    <edge id=":H9_7" function="internal">
        <lane id=":H9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1389.60,1795.20 1410.40,1795.20"/>
        <lane id=":H9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1389.60,1798.40 1410.40,1798.40"/>
    </edge>
    <edge id=":I0_0" function="internal">
        <lane id=":I0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,10.40 1594.85,7.95 1593.80,6.20 1592.05,5.15 1589.60,4.80"/>
        <lane id=":I0_0_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1598.40,10.40 1597.85,6.55 1596.20,3.80 1593.45,2.15 1589.60,1.60"/>
    </edge>
    <edge id=":I0_2" function="internal">
        <lane id=":I0_2_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1598.40,10.40 1599.15,5.15 1601.40,1.40 1605.15,-0.85 1610.40,-1.60"/>
    </edge>
    <edge id=":I0_3" function="internal">
        <lane id=":I0_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,4.80 1607.95,5.15 1606.20,6.20 1605.15,7.95 1604.80,10.40"/>
    </edge>
    <edge id=":I0_4" function="internal">
        <lane id=":I0_4_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,4.80 1589.60,4.80"/>
        <lane id=":I0_4_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,1.60 1589.60,1.60"/>
    </edge>
    <edge id=":I0_6" function="internal">
        <lane id=":I0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,-4.80 1610.40,-4.80"/>
        <lane id=":I0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,-1.60 1610.40,-1.60"/>
    </edge>
    <edge id=":I0_8" function="internal">
        <lane id=":I0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,-1.60 1594.56,-0.89"/>
    </edge>
    <edge id=":I0_9" function="internal">
        <lane id=":I0_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,-0.89 1594.85,-0.85 1598.60,1.40 1600.85,5.15 1601.60,10.40"/>
    </edge>
    <edge id=":I1_0" function="internal">
        <lane id=":I1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,210.40 1594.85,207.95 1593.80,206.20 1592.05,205.15 1589.60,204.80"/>
    </edge>
    <edge id=":I1_1" function="internal">
        <lane id=":I1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,210.40 1595.20,189.60"/>
        <lane id=":I1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,210.40 1598.40,189.60"/>
    </edge>
    <edge id=":I1_3" function="internal">
        <lane id=":I1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,210.40 1599.11,205.44"/>
    </edge>
    <edge id=":I1_16" function="internal">
        <lane id=":I1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,205.44 1599.15,205.15 1601.40,201.40 1605.15,199.15 1610.40,198.40"/>
    </edge>
    <edge id=":I1_4" function="internal">
        <lane id=":I1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,204.80 1607.95,205.15 1606.20,206.20 1605.15,207.95 1604.80,210.40"/>
    </edge>
    <edge id=":I1_5" function="internal">
        <lane id=":I1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,204.80 1589.60,204.80"/>
        <lane id=":I1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,201.60 1589.60,201.60"/>
    </edge>
    <edge id=":I1_7" function="internal">
        <lane id=":I1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,201.60 1605.44,200.89"/>
    </edge>
    <edge id=":I1_17" function="internal">
        <lane id=":I1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,200.89 1605.15,200.85 1601.40,198.60 1599.15,194.85 1598.40,189.60"/>
    </edge>
    <edge id=":I1_8" function="internal">
        <lane id=":I1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,189.60 1605.15,192.05 1606.20,193.80 1607.95,194.85 1610.40,195.20"/>
    </edge>
    <edge id=":I1_9" function="internal">
        <lane id=":I1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,189.60 1604.80,210.40"/>
        <lane id=":I1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,189.60 1601.60,210.40"/>
    </edge>
    <edge id=":I1_11" function="internal">
        <lane id=":I1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,189.60 1600.89,194.56"/>
    </edge>
    <edge id=":I1_18" function="internal">
        <lane id=":I1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,194.56 1600.85,194.85 1598.60,198.60 1594.85,200.85 1589.60,201.60"/>
    </edge>
    <edge id=":I1_12" function="internal">
        <lane id=":I1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,195.20 1592.05,194.85 1593.80,193.80 1594.85,192.05 1595.20,189.60"/>
    </edge>
    <edge id=":I1_13" function="internal">
        <lane id=":I1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,195.20 1610.40,195.20"/>
        <lane id=":I1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,198.40 1610.40,198.40"/>
    </edge>
    <edge id=":I1_15" function="internal">
        <lane id=":I1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,198.40 1594.56,199.11"/>
    </edge>
    <edge id=":I1_19" function="internal">
        <lane id=":I1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,199.11 1594.85,199.15 1598.60,201.40 1600.85,205.15 1601.60,210.40"/>
    </edge>
    <edge id=":I2_0" function="internal">
        <lane id=":I2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,410.40 1594.85,407.95 1593.80,406.20 1592.05,405.15 1589.60,404.80"/>
    </edge>
    <edge id=":I2_1" function="internal">
        <lane id=":I2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,410.40 1595.20,389.60"/>
        <lane id=":I2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,410.40 1598.40,389.60"/>
    </edge>
    <edge id=":I2_3" function="internal">
        <lane id=":I2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,410.40 1599.11,405.44"/>
    </edge>
    <edge id=":I2_16" function="internal">
        <lane id=":I2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,405.44 1599.15,405.15 1601.40,401.40 1605.15,399.15 1610.40,398.40"/>
    </edge>
    <edge id=":I2_4" function="internal">
        <lane id=":I2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,404.80 1607.95,405.15 1606.20,406.20 1605.15,407.95 1604.80,410.40"/>
    </edge>
    <edge id=":I2_5" function="internal">
        <lane id=":I2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,404.80 1589.60,404.80"/>
        <lane id=":I2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,401.60 1589.60,401.60"/>
    </edge>
    <edge id=":I2_7" function="internal">
        <lane id=":I2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,401.60 1605.44,400.89"/>
    </edge>
    <edge id=":I2_17" function="internal">
        <lane id=":I2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,400.89 1605.15,400.85 1601.40,398.60 1599.15,394.85 1598.40,389.60"/>
    </edge>
    <edge id=":I2_8" function="internal">
        <lane id=":I2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,389.60 1605.15,392.05 1606.20,393.80 1607.95,394.85 1610.40,395.20"/>
    </edge>
    <edge id=":I2_9" function="internal">
        <lane id=":I2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,389.60 1604.80,410.40"/>
        <lane id=":I2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,389.60 1601.60,410.40"/>
    </edge>
    <edge id=":I2_11" function="internal">
        <lane id=":I2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,389.60 1600.89,394.56"/>
    </edge>
    <edge id=":I2_18" function="internal">
        <lane id=":I2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,394.56 1600.85,394.85 1598.60,398.60 1594.85,400.85 1589.60,401.60"/>
    </edge>
    <edge id=":I2_12" function="internal">
        <lane id=":I2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,395.20 1592.05,394.85 1593.80,393.80 1594.85,392.05 1595.20,389.60"/>
    </edge>
    <edge id=":I2_13" function="internal">
        <lane id=":I2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,395.20 1610.40,395.20"/>
        <lane id=":I2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,398.40 1610.40,398.40"/>
    </edge>
    <edge id=":I2_15" function="internal">
        <lane id=":I2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,398.40 1594.56,399.11"/>
    </edge>
    <edge id=":I2_19" function="internal">
        <lane id=":I2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,399.11 1594.85,399.15 1598.60,401.40 1600.85,405.15 1601.60,410.40"/>
    </edge>
    <edge id=":I3_0" function="internal">
        <lane id=":I3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,610.40 1594.85,607.95 1593.80,606.20 1592.05,605.15 1589.60,604.80"/>
    </edge>
    <edge id=":I3_1" function="internal">
        <lane id=":I3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,610.40 1595.20,589.60"/>
        <lane id=":I3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,610.40 1598.40,589.60"/>
    </edge>
    <edge id=":I3_3" function="internal">
        <lane id=":I3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,610.40 1599.11,605.44"/>
    </edge>
    <edge id=":I3_16" function="internal">
        <lane id=":I3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,605.44 1599.15,605.15 1601.40,601.40 1605.15,599.15 1610.40,598.40"/>
    </edge>
    <edge id=":I3_4" function="internal">
        <lane id=":I3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,604.80 1607.95,605.15 1606.20,606.20 1605.15,607.95 1604.80,610.40"/>
    </edge>
    <edge id=":I3_5" function="internal">
        <lane id=":I3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,604.80 1589.60,604.80"/>
        <lane id=":I3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,601.60 1589.60,601.60"/>
    </edge>
    <edge id=":I3_7" function="internal">
        <lane id=":I3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,601.60 1605.44,600.89"/>
    </edge>
    <edge id=":I3_17" function="internal">
        <lane id=":I3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,600.89 1605.15,600.85 1601.40,598.60 1599.15,594.85 1598.40,589.60"/>
    </edge>
    <edge id=":I3_8" function="internal">
        <lane id=":I3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,589.60 1605.15,592.05 1606.20,593.80 1607.95,594.85 1610.40,595.20"/>
    </edge>
    <edge id=":I3_9" function="internal">
        <lane id=":I3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,589.60 1604.80,610.40"/>
        <lane id=":I3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,589.60 1601.60,610.40"/>
    </edge>
    <edge id=":I3_11" function="internal">
        <lane id=":I3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,589.60 1600.89,594.56"/>
    </edge>
    <edge id=":I3_18" function="internal">
        <lane id=":I3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,594.56 1600.85,594.85 1598.60,598.60 1594.85,600.85 1589.60,601.60"/>
    </edge>
    <edge id=":I3_12" function="internal">
        <lane id=":I3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,595.20 1592.05,594.85 1593.80,593.80 1594.85,592.05 1595.20,589.60"/>
    </edge>
    <edge id=":I3_13" function="internal">
        <lane id=":I3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,595.20 1610.40,595.20"/>
        <lane id=":I3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,598.40 1610.40,598.40"/>
    </edge>
    <edge id=":I3_15" function="internal">
        <lane id=":I3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,598.40 1594.56,599.11"/>
    </edge>
    <edge id=":I3_19" function="internal">
        <lane id=":I3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,599.11 1594.85,599.15 1598.60,601.40 1600.85,605.15 1601.60,610.40"/>
    </edge>
    <edge id=":I4_0" function="internal">
        <lane id=":I4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,810.40 1594.85,807.95 1593.80,806.20 1592.05,805.15 1589.60,804.80"/>
    </edge>
    <edge id=":I4_1" function="internal">
        <lane id=":I4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,810.40 1595.20,789.60"/>
        <lane id=":I4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,810.40 1598.40,789.60"/>
    </edge>
    <edge id=":I4_3" function="internal">
        <lane id=":I4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,810.40 1599.11,805.44"/>
    </edge>
    <edge id=":I4_16" function="internal">
        <lane id=":I4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,805.44 1599.15,805.15 1601.40,801.40 1605.15,799.15 1610.40,798.40"/>
    </edge>
    <edge id=":I4_4" function="internal">
        <lane id=":I4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,804.80 1607.95,805.15 1606.20,806.20 1605.15,807.95 1604.80,810.40"/>
    </edge>
    <edge id=":I4_5" function="internal">
        <lane id=":I4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,804.80 1589.60,804.80"/>
        <lane id=":I4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,801.60 1589.60,801.60"/>
    </edge>
    <edge id=":I4_7" function="internal">
        <lane id=":I4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,801.60 1605.44,800.89"/>
    </edge>
    <edge id=":I4_17" function="internal">
        <lane id=":I4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,800.89 1605.15,800.85 1601.40,798.60 1599.15,794.85 1598.40,789.60"/>
    </edge>
    <edge id=":I4_8" function="internal">
        <lane id=":I4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,789.60 1605.15,792.05 1606.20,793.80 1607.95,794.85 1610.40,795.20"/>
    </edge>
    <edge id=":I4_9" function="internal">
        <lane id=":I4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,789.60 1604.80,810.40"/>
        <lane id=":I4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,789.60 1601.60,810.40"/>
    </edge>
    <edge id=":I4_11" function="internal">
        <lane id=":I4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,789.60 1600.89,794.56"/>
    </edge>
    <edge id=":I4_18" function="internal">
        <lane id=":I4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,794.56 1600.85,794.85 1598.60,798.60 1594.85,800.85 1589.60,801.60"/>
    </edge>
    <edge id=":I4_12" function="internal">
        <lane id=":I4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,795.20 1592.05,794.85 1593.80,793.80 1594.85,792.05 1595.20,789.60"/>
    </edge>
    <edge id=":I4_13" function="internal">
        <lane id=":I4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,795.20 1610.40,795.20"/>
        <lane id=":I4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,798.40 1610.40,798.40"/>
    </edge>
    <edge id=":I4_15" function="internal">
        <lane id=":I4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,798.40 1594.56,799.11"/>
    </edge>
    <edge id=":I4_19" function="internal">
        <lane id=":I4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,799.11 1594.85,799.15 1598.60,801.40 1600.85,805.15 1601.60,810.40"/>
    </edge>
    <edge id=":I5_0" function="internal">
        <lane id=":I5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,1010.40 1594.85,1007.95 1593.80,1006.20 1592.05,1005.15 1589.60,1004.80"/>
    </edge>
    <edge id=":I5_1" function="internal">
        <lane id=":I5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,1010.40 1595.20,989.60"/>
        <lane id=":I5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,1010.40 1598.40,989.60"/>
    </edge>
    <edge id=":I5_3" function="internal">
        <lane id=":I5_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,1010.40 1599.11,1005.44"/>
    </edge>
    <edge id=":I5_16" function="internal">
        <lane id=":I5_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,1005.44 1599.15,1005.15 1601.40,1001.40 1605.15,999.15 1610.40,998.40"/>
    </edge>
    <edge id=":I5_4" function="internal">
        <lane id=":I5_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,1004.80 1607.95,1005.15 1606.20,1006.20 1605.15,1007.95 1604.80,1010.40"/>
    </edge>
    <edge id=":I5_5" function="internal">
        <lane id=":I5_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,1004.80 1589.60,1004.80"/>
        <lane id=":I5_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,1001.60 1589.60,1001.60"/>
    </edge>
    <edge id=":I5_7" function="internal">
        <lane id=":I5_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,1001.60 1605.44,1000.89"/>
    </edge>
    <edge id=":I5_17" function="internal">
        <lane id=":I5_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,1000.89 1605.15,1000.85 1601.40,998.60 1599.15,994.85 1598.40,989.60"/>
    </edge>
    <edge id=":I5_8" function="internal">
        <lane id=":I5_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,989.60 1605.15,992.05 1606.20,993.80 1607.95,994.85 1610.40,995.20"/>
    </edge>
    <edge id=":I5_9" function="internal">
        <lane id=":I5_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,989.60 1604.80,1010.40"/>
        <lane id=":I5_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,989.60 1601.60,1010.40"/>
    </edge>
    <edge id=":I5_11" function="internal">
        <lane id=":I5_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,989.60 1600.89,994.56"/>
    </edge>
    <edge id=":I5_18" function="internal">
        <lane id=":I5_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,994.56 1600.85,994.85 1598.60,998.60 1594.85,1000.85 1589.60,1001.60"/>
    </edge>
    <edge id=":I5_12" function="internal">
        <lane id=":I5_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,995.20 1592.05,994.85 1593.80,993.80 1594.85,992.05 1595.20,989.60"/>
    </edge>
    <edge id=":I5_13" function="internal">
        <lane id=":I5_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,995.20 1610.40,995.20"/>
        <lane id=":I5_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,998.40 1610.40,998.40"/>
    </edge>
    <edge id=":I5_15" function="internal">
        <lane id=":I5_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,998.40 1594.56,999.11"/>
    </edge>
    <edge id=":I5_19" function="internal">
        <lane id=":I5_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,999.11 1594.85,999.15 1598.60,1001.40 1600.85,1005.15 1601.60,1010.40"/>
    </edge>
    <edge id=":I6_0" function="internal">
        <lane id=":I6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,1210.40 1594.85,1207.95 1593.80,1206.20 1592.05,1205.15 1589.60,1204.80"/>
    </edge>
    <edge id=":I6_1" function="internal">
        <lane id=":I6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,1210.40 1595.20,1189.60"/>
        <lane id=":I6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,1210.40 1598.40,1189.60"/>
    </edge>
    <edge id=":I6_3" function="internal">
        <lane id=":I6_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,1210.40 1599.11,1205.44"/>
    </edge>
    <edge id=":I6_16" function="internal">
        <lane id=":I6_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,1205.44 1599.15,1205.15 1601.40,1201.40 1605.15,1199.15 1610.40,1198.40"/>
    </edge>
    <edge id=":I6_4" function="internal">
        <lane id=":I6_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,1204.80 1607.95,1205.15 1606.20,1206.20 1605.15,1207.95 1604.80,1210.40"/>
    </edge>
    <edge id=":I6_5" function="internal">
        <lane id=":I6_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,1204.80 1589.60,1204.80"/>
        <lane id=":I6_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,1201.60 1589.60,1201.60"/>
    </edge>
    <edge id=":I6_7" function="internal">
        <lane id=":I6_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,1201.60 1605.44,1200.89"/>
    </edge>
    <edge id=":I6_17" function="internal">
        <lane id=":I6_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,1200.89 1605.15,1200.85 1601.40,1198.60 1599.15,1194.85 1598.40,1189.60"/>
    </edge>
    <edge id=":I6_8" function="internal">
        <lane id=":I6_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,1189.60 1605.15,1192.05 1606.20,1193.80 1607.95,1194.85 1610.40,1195.20"/>
    </edge>
    <edge id=":I6_9" function="internal">
        <lane id=":I6_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,1189.60 1604.80,1210.40"/>
        <lane id=":I6_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,1189.60 1601.60,1210.40"/>
    </edge>
    <edge id=":I6_11" function="internal">
        <lane id=":I6_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,1189.60 1600.89,1194.56"/>
    </edge>
    <edge id=":I6_18" function="internal">
        <lane id=":I6_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,1194.56 1600.85,1194.85 1598.60,1198.60 1594.85,1200.85 1589.60,1201.60"/>
    </edge>
    <edge id=":I6_12" function="internal">
        <lane id=":I6_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,1195.20 1592.05,1194.85 1593.80,1193.80 1594.85,1192.05 1595.20,1189.60"/>
    </edge>
    <edge id=":I6_13" function="internal">
        <lane id=":I6_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,1195.20 1610.40,1195.20"/>
        <lane id=":I6_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,1198.40 1610.40,1198.40"/>
    </edge>
    <edge id=":I6_15" function="internal">
        <lane id=":I6_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,1198.40 1594.56,1199.11"/>
    </edge>
    <edge id=":I6_19" function="internal">
        <lane id=":I6_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,1199.11 1594.85,1199.15 1598.60,1201.40 1600.85,1205.15 1601.60,1210.40"/>
    </edge>
    <edge id=":I7_0" function="internal">
        <lane id=":I7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,1410.40 1594.85,1407.95 1593.80,1406.20 1592.05,1405.15 1589.60,1404.80"/>
    </edge>
    <edge id=":I7_1" function="internal">
        <lane id=":I7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,1410.40 1595.20,1389.60"/>
        <lane id=":I7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,1410.40 1598.40,1389.60"/>
    </edge>
    <edge id=":I7_3" function="internal">
        <lane id=":I7_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,1410.40 1599.11,1405.44"/>
    </edge>
    <edge id=":I7_16" function="internal">
        <lane id=":I7_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,1405.44 1599.15,1405.15 1601.40,1401.40 1605.15,1399.15 1610.40,1398.40"/>
    </edge>
    <edge id=":I7_4" function="internal">
        <lane id=":I7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,1404.80 1607.95,1405.15 1606.20,1406.20 1605.15,1407.95 1604.80,1410.40"/>
    </edge>
    <edge id=":I7_5" function="internal">
        <lane id=":I7_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,1404.80 1589.60,1404.80"/>
        <lane id=":I7_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,1401.60 1589.60,1401.60"/>
    </edge>
    <edge id=":I7_7" function="internal">
        <lane id=":I7_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,1401.60 1605.44,1400.89"/>
    </edge>
    <edge id=":I7_17" function="internal">
        <lane id=":I7_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,1400.89 1605.15,1400.85 1601.40,1398.60 1599.15,1394.85 1598.40,1389.60"/>
    </edge>
    <edge id=":I7_8" function="internal">
        <lane id=":I7_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,1389.60 1605.15,1392.05 1606.20,1393.80 1607.95,1394.85 1610.40,1395.20"/>
    </edge>
    <edge id=":I7_9" function="internal">
        <lane id=":I7_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,1389.60 1604.80,1410.40"/>
        <lane id=":I7_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,1389.60 1601.60,1410.40"/>
    </edge>
    <edge id=":I7_11" function="internal">
        <lane id=":I7_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,1389.60 1600.89,1394.56"/>
    </edge>
    <edge id=":I7_18" function="internal">
        <lane id=":I7_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,1394.56 1600.85,1394.85 1598.60,1398.60 1594.85,1400.85 1589.60,1401.60"/>
    </edge>
    <edge id=":I7_12" function="internal">
        <lane id=":I7_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,1395.20 1592.05,1394.85 1593.80,1393.80 1594.85,1392.05 1595.20,1389.60"/>
    </edge>
    <edge id=":I7_13" function="internal">
        <lane id=":I7_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,1395.20 1610.40,1395.20"/>
        <lane id=":I7_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,1398.40 1610.40,1398.40"/>
    </edge>
    <edge id=":I7_15" function="internal">
        <lane id=":I7_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,1398.40 1594.56,1399.11"/>
    </edge>
    <edge id=":I7_19" function="internal">
        <lane id=":I7_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,1399.11 1594.85,1399.15 1598.60,1401.40 1600.85,1405.15 1601.60,1410.40"/>
    </edge>
    <edge id=":I8_0" function="internal">
        <lane id=":I8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1595.20,1610.40 1594.85,1607.95 1593.80,1606.20 1592.05,1605.15 1589.60,1604.80"/>
    </edge>
    <edge id=":I8_1" function="internal">
        <lane id=":I8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1595.20,1610.40 1595.20,1589.60"/>
        <lane id=":I8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1598.40,1610.40 1598.40,1589.60"/>
    </edge>
    <edge id=":I8_3" function="internal">
        <lane id=":I8_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1598.40,1610.40 1599.11,1605.44"/>
    </edge>
    <edge id=":I8_16" function="internal">
        <lane id=":I8_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1599.11,1605.44 1599.15,1605.15 1601.40,1601.40 1605.15,1599.15 1610.40,1598.40"/>
    </edge>
    <edge id=":I8_4" function="internal">
        <lane id=":I8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1610.40,1604.80 1607.95,1605.15 1606.20,1606.20 1605.15,1607.95 1604.80,1610.40"/>
    </edge>
    <edge id=":I8_5" function="internal">
        <lane id=":I8_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,1604.80 1589.60,1604.80"/>
        <lane id=":I8_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,1601.60 1589.60,1601.60"/>
    </edge>
    <edge id=":I8_7" function="internal">
        <lane id=":I8_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,1601.60 1605.44,1600.89"/>
    </edge>
    <edge id=":I8_17" function="internal">
        <lane id=":I8_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,1600.89 1605.15,1600.85 1601.40,1598.60 1599.15,1594.85 1598.40,1589.60"/>
    </edge>
    <edge id=":I8_8" function="internal">
        <lane id=":I8_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,1589.60 1605.15,1592.05 1606.20,1593.80 1607.95,1594.85 1610.40,1595.20"/>
    </edge>
    <edge id=":I8_9" function="internal">
        <lane id=":I8_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1604.80,1589.60 1604.80,1610.40"/>
        <lane id=":I8_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1601.60,1589.60 1601.60,1610.40"/>
    </edge>
    <edge id=":I8_11" function="internal">
        <lane id=":I8_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1601.60,1589.60 1600.89,1594.56"/>
    </edge>
    <edge id=":I8_18" function="internal">
        <lane id=":I8_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1600.89,1594.56 1600.85,1594.85 1598.60,1598.60 1594.85,1600.85 1589.60,1601.60"/>
    </edge>
    <edge id=":I8_12" function="internal">
        <lane id=":I8_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,1595.20 1592.05,1594.85 1593.80,1593.80 1594.85,1592.05 1595.20,1589.60"/>
    </edge>
    <edge id=":I8_13" function="internal">
        <lane id=":I8_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,1595.20 1610.40,1595.20"/>
        <lane id=":I8_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,1598.40 1610.40,1598.40"/>
    </edge>
    <edge id=":I8_15" function="internal">
        <lane id=":I8_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1589.60,1598.40 1594.56,1599.11"/>
    </edge>
    <edge id=":I8_19" function="internal">
        <lane id=":I8_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1594.56,1599.11 1594.85,1599.15 1598.60,1601.40 1600.85,1605.15 1601.60,1610.40"/>
    </edge>
    <edge id=":I9_0" function="internal">
        <lane id=":I9_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1610.40,1804.80 1589.60,1804.80"/>
        <lane id=":I9_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1610.40,1801.60 1589.60,1801.60"/>
    </edge>
    <edge id=":I9_2" function="internal">
        <lane id=":I9_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1610.40,1801.60 1605.44,1800.89"/>
    </edge>
    <edge id=":I9_9" function="internal">
        <lane id=":I9_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1605.44,1800.89 1605.15,1800.85 1601.40,1798.60 1599.15,1794.85 1598.40,1789.60"/>
    </edge>
    <edge id=":I9_3" function="internal">
        <lane id=":I9_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1604.80,1789.60 1605.15,1792.05 1606.20,1793.80 1607.95,1794.85 1610.40,1795.20"/>
        <lane id=":I9_3_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1601.60,1789.60 1602.15,1793.45 1603.80,1796.20 1606.55,1797.85 1610.40,1798.40"/>
    </edge>
    <edge id=":I9_5" function="internal">
        <lane id=":I9_5_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1601.60,1789.60 1600.85,1794.85 1598.60,1798.60 1594.85,1800.85 1589.60,1801.60"/>
    </edge>
    <edge id=":I9_6" function="internal">
        <lane id=":I9_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1589.60,1795.20 1592.05,1794.85 1593.80,1793.80 1594.85,1792.05 1595.20,1789.60"/>
    </edge>
    <edge id=":I9_7" function="internal">
        <lane id=":I9_7_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1589.60,1795.20 1610.40,1795.20"/>
        <lane id=":I9_7_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1589.60,1798.40 1610.40,1798.40"/>
    </edge>
    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" speed="3.90" length="2.58" width="3.20" shape="1795.20,6.40 1795.10,5.70 1794.80,5.20 1794.30,4.90 1793.60,4.80"/>
        <lane id=":J0_0_1" index="1" speed="6.08" length="7.74" width="3.20" shape="1798.40,6.40 1798.10,4.30 1797.20,2.80 1795.70,1.90 1793.60,1.60"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" speed="8.96" length="18.06" width="3.20" shape="1793.60,-4.80 1798.50,-4.10 1802.00,-2.00 1804.10,1.50 1804.80,6.40"/>
        <lane id=":J0_2_1" index="1" speed="7.66" length="12.90" width="3.20" shape="1793.60,-1.60 1797.10,-1.10 1799.60,0.40 1801.10,2.90 1801.60,6.40"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,210.40 1794.85,207.95 1793.80,206.20 1792.05,205.15 1789.60,204.80"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,210.40 1795.20,189.60"/>
        <lane id=":J1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,210.40 1798.40,189.60"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,189.60 1804.80,210.40"/>
        <lane id=":J1_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,189.60 1801.60,210.40"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,189.60 1800.89,194.56"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,194.56 1800.85,194.85 1798.60,198.60 1794.85,200.85 1789.60,201.60"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,195.20 1792.05,194.85 1793.80,193.80 1794.85,192.05 1795.20,189.60"/>
        <lane id=":J1_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,198.40 1793.45,197.85 1796.20,196.20 1797.85,193.45 1798.40,189.60"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,198.40 1794.85,199.15 1798.60,201.40 1800.85,205.15 1801.60,210.40"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,410.40 1794.85,407.95 1793.80,406.20 1792.05,405.15 1789.60,404.80"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,410.40 1795.20,389.60"/>
        <lane id=":J2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,410.40 1798.40,389.60"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,389.60 1804.80,410.40"/>
        <lane id=":J2_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,389.60 1801.60,410.40"/>
    </edge>
    <edge id=":J2_5" function="internal">
        <lane id=":J2_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,389.60 1800.89,394.56"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,394.56 1800.85,394.85 1798.60,398.60 1794.85,400.85 1789.60,401.60"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,395.20 1792.05,394.85 1793.80,393.80 1794.85,392.05 1795.20,389.60"/>
        <lane id=":J2_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,398.40 1793.45,397.85 1796.20,396.20 1797.85,393.45 1798.40,389.60"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,398.40 1794.85,399.15 1798.60,401.40 1800.85,405.15 1801.60,410.40"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,610.40 1794.85,607.95 1793.80,606.20 1792.05,605.15 1789.60,604.80"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,610.40 1795.20,589.60"/>
        <lane id=":J3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,610.40 1798.40,589.60"/>
    </edge>
    <edge id=":J3_3" function="internal">
        <lane id=":J3_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,589.60 1804.80,610.40"/>
        <lane id=":J3_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,589.60 1801.60,610.40"/>
    </edge>
    <edge id=":J3_5" function="internal">
        <lane id=":J3_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,589.60 1800.89,594.56"/>
    </edge>
    <edge id=":J3_9" function="internal">
        <lane id=":J3_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,594.56 1800.85,594.85 1798.60,598.60 1794.85,600.85 1789.60,601.60"/>
    </edge>
    <edge id=":J3_6" function="internal">
        <lane id=":J3_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,595.20 1792.05,594.85 1793.80,593.80 1794.85,592.05 1795.20,589.60"/>
        <lane id=":J3_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,598.40 1793.45,597.85 1796.20,596.20 1797.85,593.45 1798.40,589.60"/>
    </edge>
    <edge id=":J3_8" function="internal">
        <lane id=":J3_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,598.40 1794.85,599.15 1798.60,601.40 1800.85,605.15 1801.60,610.40"/>
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,810.40 1794.85,807.95 1793.80,806.20 1792.05,805.15 1789.60,804.80"/>
    </edge>
    <edge id=":J4_1" function="internal">
        <lane id=":J4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,810.40 1795.20,789.60"/>
        <lane id=":J4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,810.40 1798.40,789.60"/>
    </edge>
    <edge id=":J4_3" function="internal">
        <lane id=":J4_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,789.60 1804.80,810.40"/>
        <lane id=":J4_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,789.60 1801.60,810.40"/>
    </edge>
    <edge id=":J4_5" function="internal">
        <lane id=":J4_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,789.60 1800.89,794.56"/>
    </edge>
    <edge id=":J4_9" function="internal">
        <lane id=":J4_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,794.56 1800.85,794.85 1798.60,798.60 1794.85,800.85 1789.60,801.60"/>
    </edge>
    <edge id=":J4_6" function="internal">
        <lane id=":J4_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,795.20 1792.05,794.85 1793.80,793.80 1794.85,792.05 1795.20,789.60"/>
        <lane id=":J4_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,798.40 1793.45,797.85 1796.20,796.20 1797.85,793.45 1798.40,789.60"/>
    </edge>
    <edge id=":J4_8" function="internal">
        <lane id=":J4_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,798.40 1794.85,799.15 1798.60,801.40 1800.85,805.15 1801.60,810.40"/>
    </edge>
    <edge id=":J5_0" function="internal">
        <lane id=":J5_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,1010.40 1794.85,1007.95 1793.80,1006.20 1792.05,1005.15 1789.60,1004.80"/>
    </edge>
    <edge id=":J5_1" function="internal">
        <lane id=":J5_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,1010.40 1795.20,989.60"/>
        <lane id=":J5_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,1010.40 1798.40,989.60"/>
    </edge>
    <edge id=":J5_3" function="internal">
        <lane id=":J5_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,989.60 1804.80,1010.40"/>
        <lane id=":J5_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,989.60 1801.60,1010.40"/>
    </edge>
    <edge id=":J5_5" function="internal">
        <lane id=":J5_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,989.60 1800.89,994.56"/>
    </edge>
    <edge id=":J5_9" function="internal">
        <lane id=":J5_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,994.56 1800.85,994.85 1798.60,998.60 1794.85,1000.85 1789.60,1001.60"/>
    </edge>
    <edge id=":J5_6" function="internal">
        <lane id=":J5_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,995.20 1792.05,994.85 1793.80,993.80 1794.85,992.05 1795.20,989.60"/>
        <lane id=":J5_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,998.40 1793.45,997.85 1796.20,996.20 1797.85,993.45 1798.40,989.60"/>
    </edge>
    <edge id=":J5_8" function="internal">
        <lane id=":J5_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,998.40 1794.85,999.15 1798.60,1001.40 1800.85,1005.15 1801.60,1010.40"/>
    </edge>
    <edge id=":J6_0" function="internal">
        <lane id=":J6_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,1210.40 1794.85,1207.95 1793.80,1206.20 1792.05,1205.15 1789.60,1204.80"/>
    </edge>
    <edge id=":J6_1" function="internal">
        <lane id=":J6_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,1210.40 1795.20,1189.60"/>
        <lane id=":J6_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,1210.40 1798.40,1189.60"/>
    </edge>
    <edge id=":J6_3" function="internal">
        <lane id=":J6_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,1189.60 1804.80,1210.40"/>
        <lane id=":J6_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,1189.60 1801.60,1210.40"/>
    </edge>
    <edge id=":J6_5" function="internal">
        <lane id=":J6_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,1189.60 1800.89,1194.56"/>
    </edge>
    <edge id=":J6_9" function="internal">
        <lane id=":J6_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,1194.56 1800.85,1194.85 1798.60,1198.60 1794.85,1200.85 1789.60,1201.60"/>
    </edge>
    <edge id=":J6_6" function="internal">
        <lane id=":J6_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,1195.20 1792.05,1194.85 1793.80,1193.80 1794.85,1192.05 1795.20,1189.60"/>
        <lane id=":J6_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,1198.40 1793.45,1197.85 1796.20,1196.20 1797.85,1193.45 1798.40,1189.60"/>
    </edge>
    <edge id=":J6_8" function="internal">
        <lane id=":J6_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,1198.40 1794.85,1199.15 1798.60,1201.40 1800.85,1205.15 1801.60,1210.40"/>
    </edge>
    <edge id=":J7_0" function="internal">
        <lane id=":J7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,1410.40 1794.85,1407.95 1793.80,1406.20 1792.05,1405.15 1789.60,1404.80"/>
    </edge>
    <edge id=":J7_1" function="internal">
        <lane id=":J7_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,1410.40 1795.20,1389.60"/>
        <lane id=":J7_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,1410.40 1798.40,1389.60"/>
    </edge>
    <edge id=":J7_3" function="internal">
        <lane id=":J7_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,1389.60 1804.80,1410.40"/>
        <lane id=":J7_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,1389.60 1801.60,1410.40"/>
    </edge>
    <edge id=":J7_5" function="internal">
        <lane id=":J7_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,1389.60 1800.89,1394.56"/>
    </edge>
    <edge id=":J7_9" function="internal">
        <lane id=":J7_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,1394.56 1800.85,1394.85 1798.60,1398.60 1794.85,1400.85 1789.60,1401.60"/>
    </edge>
    <edge id=":J7_6" function="internal">
        <lane id=":J7_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,1395.20 1792.05,1394.85 1793.80,1393.80 1794.85,1392.05 1795.20,1389.60"/>
        <lane id=":J7_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,1398.40 1793.45,1397.85 1796.20,1396.20 1797.85,1393.45 1798.40,1389.60"/>
    </edge>
    <edge id=":J7_8" function="internal">
        <lane id=":J7_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,1398.40 1794.85,1399.15 1798.60,1401.40 1800.85,1405.15 1801.60,1410.40"/>
    </edge>
    <edge id=":J8_0" function="internal">
        <lane id=":J8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1795.20,1610.40 1794.85,1607.95 1793.80,1606.20 1792.05,1605.15 1789.60,1604.80"/>
    </edge>
    <edge id=":J8_1" function="internal">
        <lane id=":J8_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1795.20,1610.40 1795.20,1589.60"/>
        <lane id=":J8_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1798.40,1610.40 1798.40,1589.60"/>
    </edge>
    <edge id=":J8_3" function="internal">
        <lane id=":J8_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="1804.80,1589.60 1804.80,1610.40"/>
        <lane id=":J8_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1801.60,1589.60 1801.60,1610.40"/>
    </edge>
    <edge id=":J8_5" function="internal">
        <lane id=":J8_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="1801.60,1589.60 1800.89,1594.56"/>
    </edge>
    <edge id=":J8_9" function="internal">
        <lane id=":J8_9_0" index="0" speed="9.26" length="14.34" width="3.20" shape="1800.89,1594.56 1800.85,1594.85 1798.60,1598.60 1794.85,1600.85 1789.60,1601.60"/>
    </edge>
    <edge id=":J8_6" function="internal">
        <lane id=":J8_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="1789.60,1595.20 1792.05,1594.85 1793.80,1593.80 1794.85,1592.05 1795.20,1589.60"/>
        <lane id=":J8_6_1" index="1" speed="8.00" length="14.19" width="3.20" shape="1789.60,1598.40 1793.45,1597.85 1796.20,1596.20 1797.85,1593.45 1798.40,1589.60"/>
    </edge>
    <edge id=":J8_8" function="internal">
        <lane id=":J8_8_0" index="0" speed="9.26" length="19.35" width="3.20" shape="1789.60,1598.40 1794.85,1599.15 1798.60,1601.40 1800.85,1605.15 1801.60,1610.40"/>
    </edge>
    <edge id=":J9_0" function="internal">
        <lane id=":J9_0_0" index="0" speed="8.96" length="18.06" width="3.20" shape="1804.80,1793.60 1804.10,1798.50 1802.00,1802.00 1798.50,1804.10 1793.60,1804.80"/>
        <lane id=":J9_0_1" index="1" speed="7.66" length="12.90" width="3.20" shape="1801.60,1793.60 1801.10,1797.10 1799.60,1799.60 1797.10,1801.10 1793.60,1801.60"/>
    </edge>
    <edge id=":J9_2" function="internal">
        <lane id=":J9_2_0" index="0" speed="3.90" length="2.58" width="3.20" shape="1793.60,1795.20 1794.30,1795.10 1794.80,1794.80 1795.10,1794.30 1795.20,1793.60"/>
        <lane id=":J9_2_1" index="1" speed="6.08" length="7.74" width="3.20" shape="1793.60,1798.40 1795.70,1798.10 1797.20,1797.20 1798.10,1795.70 1798.40,1793.60"/>
    </edge>
    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="183.20" width="3.20" shape="4.80,6.40 4.80,189.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1.60,6.40 1.60,189.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="6.40,-4.80 189.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="6.40,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="-4.80,189.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="-1.60,189.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,210.40 4.80,389.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,210.40 1.60,389.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,195.20 189.60,195.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,389.60 -4.80,210.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,389.60 -1.60,210.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,410.40 4.80,589.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,410.40 1.60,589.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,395.20 189.60,395.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,589.60 -4.80,410.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,589.60 -1.60,410.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,610.40 4.80,789.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,610.40 1.60,789.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,595.20 189.60,595.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,598.40 189.60,598.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,789.60 -4.80,610.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,789.60 -1.60,610.40"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,810.40 4.80,989.60"/>
        <lane id="A4A5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,810.40 1.60,989.60"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,795.20 189.60,795.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,798.40 189.60,798.40"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,989.60 -4.80,810.40"/>
        <lane id="A5A4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,989.60 -1.60,810.40"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,1010.40 4.80,1189.60"/>
        <lane id="A5A6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,1010.40 1.60,1189.60"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="-1">
        <lane id="A5B5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,995.20 189.60,995.20"/>
        <lane id="A5B5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,998.40 189.60,998.40"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="-1">
        <lane id="A6A5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,1189.60 -4.80,1010.40"/>
        <lane id="A6A5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,1189.60 -1.60,1010.40"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,1210.40 4.80,1389.60"/>
        <lane id="A6A7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,1210.40 1.60,1389.60"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,1195.20 189.60,1195.20"/>
        <lane id="A6B6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,1198.40 189.60,1198.40"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="-1">
        <lane id="A7A6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,1389.60 -4.80,1210.40"/>
        <lane id="A7A6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,1389.60 -1.60,1210.40"/>
    </edge>
    <edge id="A7A8" from="A7" to="A8" priority="-1">
        <lane id="A7A8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,1410.40 4.80,1589.60"/>
        <lane id="A7A8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,1410.40 1.60,1589.60"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="-1">
        <lane id="A7B7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,1395.20 189.60,1395.20"/>
        <lane id="A7B7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,1398.40 189.60,1398.40"/>
    </edge>
    <edge id="A8A7" from="A8" to="A7" priority="-1">
        <lane id="A8A7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,1589.60 -4.80,1410.40"/>
        <lane id="A8A7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,1589.60 -1.60,1410.40"/>
    </edge>
    <edge id="A8A9" from="A8" to="A9" priority="-1">
        <lane id="A8A9_0" index="0" speed="13.89" length="183.20" width="3.20" shape="4.80,1610.40 4.80,1793.60"/>
        <lane id="A8A9_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1.60,1610.40 1.60,1793.60"/>
    </edge>
    <edge id="A8B8" from="A8" to="B8" priority="-1">
        <lane id="A8B8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,1595.20 189.60,1595.20"/>
        <lane id="A8B8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,1598.40 189.60,1598.40"/>
    </edge>
    <edge id="A9A8" from="A9" to="A8" priority="-1">
        <lane id="A9A8_0" index="0" speed="13.89" length="183.20" width="3.20" shape="-4.80,1793.60 -4.80,1610.40"/>
        <lane id="A9A8_1" index="1" speed="13.89" length="183.20" width="3.20" shape="-1.60,1793.60 -1.60,1610.40"/>
    </edge>
    <edge id="A9B9" from="A9" to="B9" priority="-1">
        <lane id="A9B9_0" index="0" speed="13.89" length="183.20" width="3.20" shape="6.40,1795.20 189.60,1795.20"/>
        <lane id="A9B9_1" index="1" speed="13.89" length="183.20" width="3.20" shape="6.40,1798.40 189.60,1798.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="189.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="189.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,10.40 204.80,189.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,10.40 201.60,189.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,-4.80 389.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,-1.60 389.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,204.80 10.40,204.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,201.60 10.40,201.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,189.60 195.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,189.60 198.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,210.40 204.80,389.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,210.40 201.60,389.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,195.20 389.60,195.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,404.80 10.40,404.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,401.60 10.40,401.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,389.60 195.20,210.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,389.60 198.40,210.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,410.40 204.80,589.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,410.40 201.60,589.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,395.20 389.60,395.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,604.80 10.40,604.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,601.60 10.40,601.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,589.60 195.20,410.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,589.60 198.40,410.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,610.40 204.80,789.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,610.40 201.60,789.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,595.20 389.60,595.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,598.40 389.60,598.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,804.80 10.40,804.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,801.60 10.40,801.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,789.60 195.20,610.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,789.60 198.40,610.40"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,810.40 204.80,989.60"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,810.40 201.60,989.60"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,795.20 389.60,795.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,798.40 389.60,798.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,1004.80 10.40,1004.80"/>
        <lane id="B5A5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,1001.60 10.40,1001.60"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,989.60 195.20,810.40"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,989.60 198.40,810.40"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,1010.40 204.80,1189.60"/>
        <lane id="B5B6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,1010.40 201.60,1189.60"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,995.20 389.60,995.20"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,998.40 389.60,998.40"/>
    </edge>
    <edge id="B6A6" from="B6" to="A6" priority="-1">
        <lane id="B6A6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,1204.80 10.40,1204.80"/>
        <lane id="B6A6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,1201.60 10.40,1201.60"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,1189.60 195.20,1010.40"/>
        <lane id="B6B5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,1189.60 198.40,1010.40"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,1210.40 204.80,1389.60"/>
        <lane id="B6B7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,1210.40 201.60,1389.60"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,1195.20 389.60,1195.20"/>
        <lane id="B6C6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,1198.40 389.60,1198.40"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,1404.80 10.40,1404.80"/>
        <lane id="B7A7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,1401.60 10.40,1401.60"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,1389.60 195.20,1210.40"/>
        <lane id="B7B6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,1389.60 198.40,1210.40"/>
    </edge>
    <edge id="B7B8" from="B7" to="B8" priority="-1">
        <lane id="B7B8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,1410.40 204.80,1589.60"/>
        <lane id="B7B8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,1410.40 201.60,1589.60"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,1395.20 389.60,1395.20"/>
        <lane id="B7C7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,1398.40 389.60,1398.40"/>
    </edge>
    <edge id="B8A8" from="B8" to="A8" priority="-1">
        <lane id="B8A8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,1604.80 10.40,1604.80"/>
        <lane id="B8A8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,1601.60 10.40,1601.60"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="-1">
        <lane id="B8B7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,1589.60 195.20,1410.40"/>
        <lane id="B8B7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,1589.60 198.40,1410.40"/>
    </edge>
    <edge id="B8B9" from="B8" to="B9" priority="-1">
        <lane id="B8B9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,1610.40 204.80,1789.60"/>
        <lane id="B8B9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,1610.40 201.60,1789.60"/>
    </edge>
    <edge id="B8C8" from="B8" to="C8" priority="-1">
        <lane id="B8C8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,1595.20 389.60,1595.20"/>
        <lane id="B8C8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,1598.40 389.60,1598.40"/>
    </edge>
    <edge id="B9A9" from="B9" to="A9" priority="-1">
        <lane id="B9A9_0" index="0" speed="13.89" length="183.20" width="3.20" shape="189.60,1804.80 6.40,1804.80"/>
        <lane id="B9A9_1" index="1" speed="13.89" length="183.20" width="3.20" shape="189.60,1801.60 6.40,1801.60"/>
    </edge>
    <edge id="B9B8" from="B9" to="B8" priority="-1">
        <lane id="B9B8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,1789.60 195.20,1610.40"/>
        <lane id="B9B8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,1789.60 198.40,1610.40"/>
    </edge>
    <edge id="B9C9" from="B9" to="C9" priority="-1">
        <lane id="B9C9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,1795.20 389.60,1795.20"/>
        <lane id="B9C9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,1798.40 389.60,1798.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,4.80 210.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1.60 210.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,10.40 404.80,189.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,10.40 401.60,189.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,-4.80 589.60,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,-1.60 589.60,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,204.80 210.40,204.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,189.60 395.20,10.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,189.60 398.40,10.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,210.40 404.80,389.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,210.40 401.60,389.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,195.20 589.60,195.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,198.40 589.60,198.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,404.80 210.40,404.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,389.60 395.20,210.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,389.60 398.40,210.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,410.40 404.80,589.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,410.40 401.60,589.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,395.20 589.60,395.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,398.40 589.60,398.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,604.80 210.40,604.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,601.60 210.40,601.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,589.60 395.20,410.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,589.60 398.40,410.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,610.40 404.80,789.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,610.40 401.60,789.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,595.20 589.60,595.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,598.40 589.60,598.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,804.80 210.40,804.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,801.60 210.40,801.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,789.60 395.20,610.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,789.60 398.40,610.40"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,810.40 404.80,989.60"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,810.40 401.60,989.60"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,795.20 589.60,795.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,798.40 589.60,798.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,1004.80 210.40,1004.80"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1001.60 210.40,1001.60"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,989.60 395.20,810.40"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,989.60 398.40,810.40"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,1010.40 404.80,1189.60"/>
        <lane id="C5C6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,1010.40 401.60,1189.60"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,995.20 589.60,995.20"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,998.40 589.60,998.40"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,1204.80 210.40,1204.80"/>
        <lane id="C6B6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1201.60 210.40,1201.60"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,1189.60 395.20,1010.40"/>
        <lane id="C6C5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,1189.60 398.40,1010.40"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,1210.40 404.80,1389.60"/>
        <lane id="C6C7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,1210.40 401.60,1389.60"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,1195.20 589.60,1195.20"/>
        <lane id="C6D6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,1198.40 589.60,1198.40"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,1404.80 210.40,1404.80"/>
        <lane id="C7B7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1401.60 210.40,1401.60"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,1389.60 395.20,1210.40"/>
        <lane id="C7C6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,1389.60 398.40,1210.40"/>
    </edge>
    <edge id="C7C8" from="C7" to="C8" priority="-1">
        <lane id="C7C8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,1410.40 404.80,1589.60"/>
        <lane id="C7C8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,1410.40 401.60,1589.60"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,1395.20 589.60,1395.20"/>
        <lane id="C7D7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,1398.40 589.60,1398.40"/>
    </edge>
    <edge id="C8B8" from="C8" to="B8" priority="-1">
        <lane id="C8B8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,1604.80 210.40,1604.80"/>
        <lane id="C8B8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1601.60 210.40,1601.60"/>
    </edge>
    <edge id="C8C7" from="C8" to="C7" priority="-1">
        <lane id="C8C7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,1589.60 395.20,1410.40"/>
        <lane id="C8C7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,1589.60 398.40,1410.40"/>
    </edge>
    <edge id="C8C9" from="C8" to="C9" priority="-1">
        <lane id="C8C9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,1610.40 404.80,1789.60"/>
        <lane id="C8C9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,1610.40 401.60,1789.60"/>
    </edge>
    <edge id="C8D8" from="C8" to="D8" priority="-1">
        <lane id="C8D8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,1595.20 589.60,1595.20"/>
        <lane id="C8D8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,1598.40 589.60,1598.40"/>
    </edge>
    <edge id="C9B9" from="C9" to="B9" priority="-1">
        <lane id="C9B9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,1804.80 210.40,1804.80"/>
        <lane id="C9B9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1801.60 210.40,1801.60"/>
    </edge>
    <edge id="C9C8" from="C9" to="C8" priority="-1">
        <lane id="C9C8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,1789.60 395.20,1610.40"/>
        <lane id="C9C8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,1789.60 398.40,1610.40"/>
    </edge>
    <edge id="C9D9" from="C9" to="D9" priority="-1">
        <lane id="C9D9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,1795.20 589.60,1795.20"/>
        <lane id="C9D9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,1798.40 589.60,1798.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,4.80 410.40,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1.60 410.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,10.40 604.80,189.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,10.40 601.60,189.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,-4.80 789.60,-4.80"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,-1.60 789.60,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,204.80 410.40,204.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,189.60 595.20,10.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,189.60 598.40,10.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,210.40 604.80,389.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,210.40 601.60,389.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,195.20 789.60,195.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,198.40 789.60,198.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,404.80 410.40,404.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,389.60 595.20,210.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,389.60 598.40,210.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,410.40 604.80,589.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,410.40 601.60,589.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,395.20 789.60,395.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,398.40 789.60,398.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,604.80 410.40,604.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,601.60 410.40,601.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,589.60 595.20,410.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,589.60 598.40,410.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,610.40 604.80,789.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,610.40 601.60,789.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,595.20 789.60,595.20"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,598.40 789.60,598.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,804.80 410.40,804.80"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,801.60 410.40,801.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,789.60 595.20,610.40"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,789.60 598.40,610.40"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,810.40 604.80,989.60"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,810.40 601.60,989.60"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,795.20 789.60,795.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,798.40 789.60,798.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,1004.80 410.40,1004.80"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1001.60 410.40,1001.60"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,989.60 595.20,810.40"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,989.60 598.40,810.40"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,1010.40 604.80,1189.60"/>
        <lane id="D5D6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,1010.40 601.60,1189.60"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,995.20 789.60,995.20"/>
        <lane id="D5E5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,998.40 789.60,998.40"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,1204.80 410.40,1204.80"/>
        <lane id="D6C6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1201.60 410.40,1201.60"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,1189.60 595.20,1010.40"/>
        <lane id="D6D5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,1189.60 598.40,1010.40"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,1210.40 604.80,1389.60"/>
        <lane id="D6D7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,1210.40 601.60,1389.60"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,1195.20 789.60,1195.20"/>
        <lane id="D6E6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,1198.40 789.60,1198.40"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,1404.80 410.40,1404.80"/>
        <lane id="D7C7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1401.60 410.40,1401.60"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,1389.60 595.20,1210.40"/>
        <lane id="D7D6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,1389.60 598.40,1210.40"/>
    </edge>
    <edge id="D7D8" from="D7" to="D8" priority="-1">
        <lane id="D7D8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,1410.40 604.80,1589.60"/>
        <lane id="D7D8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,1410.40 601.60,1589.60"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="-1">
        <lane id="D7E7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,1395.20 789.60,1395.20"/>
        <lane id="D7E7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,1398.40 789.60,1398.40"/>
    </edge>
    <edge id="D8C8" from="D8" to="C8" priority="-1">
        <lane id="D8C8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,1604.80 410.40,1604.80"/>
        <lane id="D8C8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1601.60 410.40,1601.60"/>
    </edge>
    <edge id="D8D7" from="D8" to="D7" priority="-1">
        <lane id="D8D7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,1589.60 595.20,1410.40"/>
        <lane id="D8D7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,1589.60 598.40,1410.40"/>
    </edge>
    <edge id="D8D9" from="D8" to="D9" priority="-1">
        <lane id="D8D9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,1610.40 604.80,1789.60"/>
        <lane id="D8D9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,1610.40 601.60,1789.60"/>
    </edge>
    <edge id="D8E8" from="D8" to="E8" priority="-1">
        <lane id="D8E8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,1595.20 789.60,1595.20"/>
        <lane id="D8E8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,1598.40 789.60,1598.40"/>
    </edge>
    <edge id="D9C9" from="D9" to="C9" priority="-1">
        <lane id="D9C9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,1804.80 410.40,1804.80"/>
        <lane id="D9C9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1801.60 410.40,1801.60"/>
    </edge>
    <edge id="D9D8" from="D9" to="D8" priority="-1">
        <lane id="D9D8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,1789.60 595.20,1610.40"/>
        <lane id="D9D8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,1789.60 598.40,1610.40"/>
    </edge>
    <edge id="D9E9" from="D9" to="E9" priority="-1">
        <lane id="D9E9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,1795.20 789.60,1795.20"/>
        <lane id="D9E9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,1798.40 789.60,1798.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,4.80 610.40,4.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,1.60 610.40,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,10.40 804.80,189.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,10.40 801.60,189.60"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="-1">
        <lane id="E0F0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,-4.80 989.60,-4.80"/>
        <lane id="E0F0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,-1.60 989.60,-1.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,204.80 610.40,204.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,201.60 610.40,201.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,189.60 795.20,10.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,189.60 798.40,10.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,210.40 804.80,389.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,210.40 801.60,389.60"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="-1">
        <lane id="E1F1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,195.20 989.60,195.20"/>
        <lane id="E1F1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,198.40 989.60,198.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,404.80 610.40,404.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,401.60 610.40,401.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,389.60 795.20,210.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,389.60 798.40,210.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,410.40 804.80,589.60"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,410.40 801.60,589.60"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,395.20 989.60,395.20"/>
        <lane id="E2F2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,398.40 989.60,398.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,604.80 610.40,604.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,601.60 610.40,601.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,589.60 795.20,410.40"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,589.60 798.40,410.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,610.40 804.80,789.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,610.40 801.60,789.60"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="-1">
        <lane id="E3F3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,595.20 989.60,595.20"/>
        <lane id="E3F3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,598.40 989.60,598.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,804.80 610.40,804.80"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,801.60 610.40,801.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,789.60 795.20,610.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,789.60 798.40,610.40"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,810.40 804.80,989.60"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,810.40 801.60,989.60"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,795.20 989.60,795.20"/>
        <lane id="E4F4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,798.40 989.60,798.40"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,1004.80 610.40,1004.80"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,1001.60 610.40,1001.60"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,989.60 795.20,810.40"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,989.60 798.40,810.40"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,1010.40 804.80,1189.60"/>
        <lane id="E5E6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,1010.40 801.60,1189.60"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="-1">
        <lane id="E5F5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,995.20 989.60,995.20"/>
        <lane id="E5F5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,998.40 989.60,998.40"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,1204.80 610.40,1204.80"/>
        <lane id="E6D6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,1201.60 610.40,1201.60"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,1189.60 795.20,1010.40"/>
        <lane id="E6E5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,1189.60 798.40,1010.40"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,1210.40 804.80,1389.60"/>
        <lane id="E6E7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,1210.40 801.60,1389.60"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="-1">
        <lane id="E6F6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,1195.20 989.60,1195.20"/>
        <lane id="E6F6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,1198.40 989.60,1198.40"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,1404.80 610.40,1404.80"/>
        <lane id="E7D7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,1401.60 610.40,1401.60"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,1389.60 795.20,1210.40"/>
        <lane id="E7E6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,1389.60 798.40,1210.40"/>
    </edge>
    <edge id="E7E8" from="E7" to="E8" priority="-1">
        <lane id="E7E8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,1410.40 804.80,1589.60"/>
        <lane id="E7E8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,1410.40 801.60,1589.60"/>
    </edge>
    <edge id="E7F7" from="E7" to="F7" priority="-1">
        <lane id="E7F7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,1395.20 989.60,1395.20"/>
        <lane id="E7F7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,1398.40 989.60,1398.40"/>
    </edge>
    <edge id="E8D8" from="E8" to="D8" priority="-1">
        <lane id="E8D8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,1604.80 610.40,1604.80"/>
        <lane id="E8D8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,1601.60 610.40,1601.60"/>
    </edge>
    <edge id="E8E7" from="E8" to="E7" priority="-1">
        <lane id="E8E7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,1589.60 795.20,1410.40"/>
        <lane id="E8E7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,1589.60 798.40,1410.40"/>
    </edge>
    <edge id="E8E9" from="E8" to="E9" priority="-1">
        <lane id="E8E9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,1610.40 804.80,1789.60"/>
        <lane id="E8E9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,1610.40 801.60,1789.60"/>
    </edge>
    <edge id="E8F8" from="E8" to="F8" priority="-1">
        <lane id="E8F8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,1595.20 989.60,1595.20"/>
        <lane id="E8F8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,1598.40 989.60,1598.40"/>
    </edge>
    <edge id="E9D9" from="E9" to="D9" priority="-1">
        <lane id="E9D9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,1804.80 610.40,1804.80"/>
        <lane id="E9D9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,1801.60 610.40,1801.60"/>
    </edge>
    <edge id="E9E8" from="E9" to="E8" priority="-1">
        <lane id="E9E8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,1789.60 795.20,1610.40"/>
        <lane id="E9E8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,1789.60 798.40,1610.40"/>
    </edge>
    <edge id="E9F9" from="E9" to="F9" priority="-1">
        <lane id="E9F9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="810.40,1795.20 989.60,1795.20"/>
        <lane id="E9F9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="810.40,1798.40 989.60,1798.40"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="-1">
        <lane id="F0E0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,4.80 810.40,4.80"/>
        <lane id="F0E0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,1.60 810.40,1.60"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="-1">
        <lane id="F0F1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,10.40 1004.80,189.60"/>
        <lane id="F0F1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,10.40 1001.60,189.60"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="-1">
        <lane id="F0G0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,-4.80 1189.60,-4.80"/>
        <lane id="F0G0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,-1.60 1189.60,-1.60"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,204.80 810.40,204.80"/>
        <lane id="F1E1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,201.60 810.40,201.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="-1">
        <lane id="F1F0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,189.60 995.20,10.40"/>
        <lane id="F1F0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,189.60 998.40,10.40"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="-1">
        <lane id="F1F2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,210.40 1004.80,389.60"/>
        <lane id="F1F2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,210.40 1001.60,389.60"/>
    </edge>
    <edge id="F1G1" from="F1" to="G1" priority="-1">
        <lane id="F1G1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,195.20 1189.60,195.20"/>
        <lane id="F1G1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,198.40 1189.60,198.40"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="-1">
        <lane id="F2E2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,404.80 810.40,404.80"/>
        <lane id="F2E2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,401.60 810.40,401.60"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,389.60 995.20,210.40"/>
        <lane id="F2F1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,389.60 998.40,210.40"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="-1">
        <lane id="F2F3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,410.40 1004.80,589.60"/>
        <lane id="F2F3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,410.40 1001.60,589.60"/>
    </edge>
    <edge id="F2G2" from="F2" to="G2" priority="-1">
        <lane id="F2G2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,395.20 1189.60,395.20"/>
        <lane id="F2G2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,398.40 1189.60,398.40"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,604.80 810.40,604.80"/>
        <lane id="F3E3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,601.60 810.40,601.60"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,589.60 995.20,410.40"/>
        <lane id="F3F2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,589.60 998.40,410.40"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="-1">
        <lane id="F3F4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,610.40 1004.80,789.60"/>
        <lane id="F3F4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,610.40 1001.60,789.60"/>
    </edge>
    <edge id="F3G3" from="F3" to="G3" priority="-1">
        <lane id="F3G3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,595.20 1189.60,595.20"/>
        <lane id="F3G3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,598.40 1189.60,598.40"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="-1">
        <lane id="F4E4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,804.80 810.40,804.80"/>
        <lane id="F4E4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,801.60 810.40,801.60"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,789.60 995.20,610.40"/>
        <lane id="F4F3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,789.60 998.40,610.40"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="-1">
        <lane id="F4F5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,810.40 1004.80,989.60"/>
        <lane id="F4F5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,810.40 1001.60,989.60"/>
    </edge>
    <edge id="F4G4" from="F4" to="G4" priority="-1">
        <lane id="F4G4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,795.20 1189.60,795.20"/>
        <lane id="F4G4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,798.40 1189.60,798.40"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,1004.80 810.40,1004.80"/>
        <lane id="F5E5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,1001.60 810.40,1001.60"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,989.60 995.20,810.40"/>
        <lane id="F5F4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,989.60 998.40,810.40"/>
    </edge>
    <edge id="F5F6" from="F5" to="F6" priority="-1">
        <lane id="F5F6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,1010.40 1004.80,1189.60"/>
        <lane id="F5F6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,1010.40 1001.60,1189.60"/>
    </edge>
    <edge id="F5G5" from="F5" to="G5" priority="-1">
        <lane id="F5G5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,995.20 1189.60,995.20"/>
        <lane id="F5G5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,998.40 1189.60,998.40"/>
    </edge>
    <edge id="F6E6" from="F6" to="E6" priority="-1">
        <lane id="F6E6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,1204.80 810.40,1204.80"/>
        <lane id="F6E6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,1201.60 810.40,1201.60"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="-1">
        <lane id="F6F5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,1189.60 995.20,1010.40"/>
        <lane id="F6F5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,1189.60 998.40,1010.40"/>
    </edge>
    <edge id="F6F7" from="F6" to="F7" priority="-1">
        <lane id="F6F7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,1210.40 1004.80,1389.60"/>
        <lane id="F6F7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,1210.40 1001.60,1389.60"/>
    </edge>
    <edge id="F6G6" from="F6" to="G6" priority="-1">
        <lane id="F6G6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,1195.20 1189.60,1195.20"/>
        <lane id="F6G6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,1198.40 1189.60,1198.40"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="-1">
        <lane id="F7E7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,1404.80 810.40,1404.80"/>
        <lane id="F7E7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,1401.60 810.40,1401.60"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="-1">
        <lane id="F7F6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,1389.60 995.20,1210.40"/>
        <lane id="F7F6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,1389.60 998.40,1210.40"/>
    </edge>
    <edge id="F7F8" from="F7" to="F8" priority="-1">
        <lane id="F7F8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,1410.40 1004.80,1589.60"/>
        <lane id="F7F8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,1410.40 1001.60,1589.60"/>
    </edge>
    <edge id="F7G7" from="F7" to="G7" priority="-1">
        <lane id="F7G7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,1395.20 1189.60,1395.20"/>
        <lane id="F7G7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,1398.40 1189.60,1398.40"/>
    </edge>
    <edge id="F8E8" from="F8" to="E8" priority="-1">
        <lane id="F8E8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,1604.80 810.40,1604.80"/>
        <lane id="F8E8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,1601.60 810.40,1601.60"/>
    </edge>
    <edge id="F8F7" from="F8" to="F7" priority="-1">
        <lane id="F8F7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,1589.60 995.20,1410.40"/>
        <lane id="F8F7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,1589.60 998.40,1410.40"/>
    </edge>
    <edge id="F8F9" from="F8" to="F9" priority="-1">
        <lane id="F8F9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1004.80,1610.40 1004.80,1789.60"/>
        <lane id="F8F9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1001.60,1610.40 1001.60,1789.60"/>
    </edge>
    <edge id="F8G8" from="F8" to="G8" priority="-1">
        <lane id="F8G8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,1595.20 1189.60,1595.20"/>
        <lane id="F8G8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,1598.40 1189.60,1598.40"/>
    </edge>
    <edge id="F9E9" from="F9" to="E9" priority="-1">
        <lane id="F9E9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="989.60,1804.80 810.40,1804.80"/>
        <lane id="F9E9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="989.60,1801.60 810.40,1801.60"/>
    </edge>
    <edge id="F9F8" from="F9" to="F8" priority="-1">
        <lane id="F9F8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="995.20,1789.60 995.20,1610.40"/>
        <lane id="F9F8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="998.40,1789.60 998.40,1610.40"/>
    </edge>
    <edge id="F9G9" from="F9" to="G9" priority="-1">
        <lane id="F9G9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1010.40,1795.20 1189.60,1795.20"/>
        <lane id="F9G9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1010.40,1798.40 1189.60,1798.40"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="-1">
        <lane id="G0F0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,4.80 1010.40,4.80"/>
        <lane id="G0F0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,1.60 1010.40,1.60"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="-1">
        <lane id="G0G1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,10.40 1204.80,189.60"/>
        <lane id="G0G1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,10.40 1201.60,189.60"/>
    </edge>
    <edge id="G0H0" from="G0" to="H0" priority="-1">
        <lane id="G0H0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,-4.80 1389.60,-4.80"/>
        <lane id="G0H0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,-1.60 1389.60,-1.60"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="-1">
        <lane id="G1F1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,204.80 1010.40,204.80"/>
        <lane id="G1F1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,201.60 1010.40,201.60"/>
    </edge>
    <edge id="G1G0" from="G1" to="G0" priority="-1">
        <lane id="G1G0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,189.60 1195.20,10.40"/>
        <lane id="G1G0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,189.60 1198.40,10.40"/>
    </edge>
    <edge id="G1G2" from="G1" to="G2" priority="-1">
        <lane id="G1G2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,210.40 1204.80,389.60"/>
        <lane id="G1G2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,210.40 1201.60,389.60"/>
    </edge>
    <edge id="G1H1" from="G1" to="H1" priority="-1">
        <lane id="G1H1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,195.20 1389.60,195.20"/>
        <lane id="G1H1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,198.40 1389.60,198.40"/>
    </edge>
    <edge id="G2F2" from="G2" to="F2" priority="-1">
        <lane id="G2F2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,404.80 1010.40,404.80"/>
        <lane id="G2F2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,401.60 1010.40,401.60"/>
    </edge>
    <edge id="G2G1" from="G2" to="G1" priority="-1">
        <lane id="G2G1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,389.60 1195.20,210.40"/>
        <lane id="G2G1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,389.60 1198.40,210.40"/>
    </edge>
    <edge id="G2G3" from="G2" to="G3" priority="-1">
        <lane id="G2G3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,410.40 1204.80,589.60"/>
        <lane id="G2G3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,410.40 1201.60,589.60"/>
    </edge>
    <edge id="G2H2" from="G2" to="H2" priority="-1">
        <lane id="G2H2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,395.20 1389.60,395.20"/>
        <lane id="G2H2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,398.40 1389.60,398.40"/>
    </edge>
    <edge id="G3F3" from="G3" to="F3" priority="-1">
        <lane id="G3F3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,604.80 1010.40,604.80"/>
        <lane id="G3F3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,601.60 1010.40,601.60"/>
    </edge>
    <edge id="G3G2" from="G3" to="G2" priority="-1">
        <lane id="G3G2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,589.60 1195.20,410.40"/>
        <lane id="G3G2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,589.60 1198.40,410.40"/>
    </edge>
    <edge id="G3G4" from="G3" to="G4" priority="-1">
        <lane id="G3G4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,610.40 1204.80,789.60"/>
        <lane id="G3G4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,610.40 1201.60,789.60"/>
    </edge>
    <edge id="G3H3" from="G3" to="H3" priority="-1">
        <lane id="G3H3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,595.20 1389.60,595.20"/>
        <lane id="G3H3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,598.40 1389.60,598.40"/>
    </edge>
    <edge id="G4F4" from="G4" to="F4" priority="-1">
        <lane id="G4F4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,804.80 1010.40,804.80"/>
        <lane id="G4F4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,801.60 1010.40,801.60"/>
    </edge>
    <edge id="G4G3" from="G4" to="G3" priority="-1">
        <lane id="G4G3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,789.60 1195.20,610.40"/>
        <lane id="G4G3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,789.60 1198.40,610.40"/>
    </edge>
    <edge id="G4G5" from="G4" to="G5" priority="-1">
        <lane id="G4G5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,810.40 1204.80,989.60"/>
        <lane id="G4G5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,810.40 1201.60,989.60"/>
    </edge>
    <edge id="G4H4" from="G4" to="H4" priority="-1">
        <lane id="G4H4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,795.20 1389.60,795.20"/>
        <lane id="G4H4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,798.40 1389.60,798.40"/>
    </edge>
    <edge id="G5F5" from="G5" to="F5" priority="-1">
        <lane id="G5F5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,1004.80 1010.40,1004.80"/>
        <lane id="G5F5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,1001.60 1010.40,1001.60"/>
    </edge>
    <edge id="G5G4" from="G5" to="G4" priority="-1">
        <lane id="G5G4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,989.60 1195.20,810.40"/>
        <lane id="G5G4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,989.60 1198.40,810.40"/>
    </edge>
    <edge id="G5G6" from="G5" to="G6" priority="-1">
        <lane id="G5G6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,1010.40 1204.80,1189.60"/>
        <lane id="G5G6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,1010.40 1201.60,1189.60"/>
    </edge>
    <edge id="G5H5" from="G5" to="H5" priority="-1">
        <lane id="G5H5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,995.20 1389.60,995.20"/>
        <lane id="G5H5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,998.40 1389.60,998.40"/>
    </edge>
    <edge id="G6F6" from="G6" to="F6" priority="-1">
        <lane id="G6F6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,1204.80 1010.40,1204.80"/>
        <lane id="G6F6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,1201.60 1010.40,1201.60"/>
    </edge>
    <edge id="G6G5" from="G6" to="G5" priority="-1">
        <lane id="G6G5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,1189.60 1195.20,1010.40"/>
        <lane id="G6G5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,1189.60 1198.40,1010.40"/>
    </edge>
    <edge id="G6G7" from="G6" to="G7" priority="-1">
        <lane id="G6G7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,1210.40 1204.80,1389.60"/>
        <lane id="G6G7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,1210.40 1201.60,1389.60"/>
    </edge>
    <edge id="G6H6" from="G6" to="H6" priority="-1">
        <lane id="G6H6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,1195.20 1389.60,1195.20"/>
        <lane id="G6H6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,1198.40 1389.60,1198.40"/>
    </edge>
    <edge id="G7F7" from="G7" to="F7" priority="-1">
        <lane id="G7F7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,1404.80 1010.40,1404.80"/>
        <lane id="G7F7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,1401.60 1010.40,1401.60"/>
    </edge>
    <edge id="G7G6" from="G7" to="G6" priority="-1">
        <lane id="G7G6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,1389.60 1195.20,1210.40"/>
        <lane id="G7G6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,1389.60 1198.40,1210.40"/>
    </edge>
    <edge id="G7G8" from="G7" to="G8" priority="-1">
        <lane id="G7G8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,1410.40 1204.80,1589.60"/>
        <lane id="G7G8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,1410.40 1201.60,1589.60"/>
    </edge>
    <edge id="G7H7" from="G7" to="H7" priority="-1">
        <lane id="G7H7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,1395.20 1389.60,1395.20"/>
        <lane id="G7H7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,1398.40 1389.60,1398.40"/>
    </edge>
    <edge id="G8F8" from="G8" to="F8" priority="-1">
        <lane id="G8F8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,1604.80 1010.40,1604.80"/>
        <lane id="G8F8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,1601.60 1010.40,1601.60"/>
    </edge>
    <edge id="G8G7" from="G8" to="G7" priority="-1">
        <lane id="G8G7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,1589.60 1195.20,1410.40"/>
        <lane id="G8G7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,1589.60 1198.40,1410.40"/>
    </edge>
    <edge id="G8G9" from="G8" to="G9" priority="-1">
        <lane id="G8G9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1204.80,1610.40 1204.80,1789.60"/>
        <lane id="G8G9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1201.60,1610.40 1201.60,1789.60"/>
    </edge>
    <edge id="G8H8" from="G8" to="H8" priority="-1">
        <lane id="G8H8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,1595.20 1389.60,1595.20"/>
        <lane id="G8H8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,1598.40 1389.60,1598.40"/>
    </edge>
    <edge id="G9F9" from="G9" to="F9" priority="-1">
        <lane id="G9F9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1189.60,1804.80 1010.40,1804.80"/>
        <lane id="G9F9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1189.60,1801.60 1010.40,1801.60"/>
    </edge>
    <edge id="G9G8" from="G9" to="G8" priority="-1">
        <lane id="G9G8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1195.20,1789.60 1195.20,1610.40"/>
        <lane id="G9G8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1198.40,1789.60 1198.40,1610.40"/>
    </edge>
    <edge id="G9H9" from="G9" to="H9" priority="-1">
        <lane id="G9H9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1210.40,1795.20 1389.60,1795.20"/>
        <lane id="G9H9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1210.40,1798.40 1389.60,1798.40"/>
    </edge>
    <edge id="H0G0" from="H0" to="G0" priority="-1">
        <lane id="H0G0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,4.80 1210.40,4.80"/>
        <lane id="H0G0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,1.60 1210.40,1.60"/>
    </edge>
    <edge id="H0H1" from="H0" to="H1" priority="-1">
        <lane id="H0H1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,10.40 1404.80,189.60"/>
        <lane id="H0H1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,10.40 1401.60,189.60"/>
    </edge>
    <edge id="H0I0" from="H0" to="I0" priority="-1">
        <lane id="H0I0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,-4.80 1589.60,-4.80"/>
        <lane id="H0I0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,-1.60 1589.60,-1.60"/>
    </edge>
    <edge id="H1G1" from="H1" to="G1" priority="-1">
        <lane id="H1G1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,204.80 1210.40,204.80"/>
        <lane id="H1G1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,201.60 1210.40,201.60"/>
    </edge>
    <edge id="H1H0" from="H1" to="H0" priority="-1">
        <lane id="H1H0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,189.60 1395.20,10.40"/>
        <lane id="H1H0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,189.60 1398.40,10.40"/>
    </edge>
    <edge id="H1H2" from="H1" to="H2" priority="-1">
        <lane id="H1H2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,210.40 1404.80,389.60"/>
        <lane id="H1H2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,210.40 1401.60,389.60"/>
    </edge>
    <edge id="H1I1" from="H1" to="I1" priority="-1">
        <lane id="H1I1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,195.20 1589.60,195.20"/>
        <lane id="H1I1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,198.40 1589.60,198.40"/>
    </edge>
    <edge id="H2G2" from="H2" to="G2" priority="-1">
        <lane id="H2G2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,404.80 1210.40,404.80"/>
        <lane id="H2G2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,401.60 1210.40,401.60"/>
    </edge>
    <edge id="H2H1" from="H2" to="H1" priority="-1">
        <lane id="H2H1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,389.60 1395.20,210.40"/>
        <lane id="H2H1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,389.60 1398.40,210.40"/>
    </edge>
    <edge id="H2H3" from="H2" to="H3" priority="-1">
        <lane id="H2H3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,410.40 1404.80,589.60"/>
        <lane id="H2H3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,410.40 1401.60,589.60"/>
    </edge>
    <edge id="H2I2" from="H2" to="I2" priority="-1">
        <lane id="H2I2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,395.20 1589.60,395.20"/>
        <lane id="H2I2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,398.40 1589.60,398.40"/>
    </edge>
    <edge id="H3G3" from="H3" to="G3" priority="-1">
        <lane id="H3G3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,604.80 1210.40,604.80"/>
        <lane id="H3G3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,601.60 1210.40,601.60"/>
    </edge>
    <edge id="H3H2" from="H3" to="H2" priority="-1">
        <lane id="H3H2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,589.60 1395.20,410.40"/>
        <lane id="H3H2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,589.60 1398.40,410.40"/>
    </edge>
    <edge id="H3H4" from="H3" to="H4" priority="-1">
        <lane id="H3H4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,610.40 1404.80,789.60"/>
        <lane id="H3H4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,610.40 1401.60,789.60"/>
    </edge>
    <edge id="H3I3" from="H3" to="I3" priority="-1">
        <lane id="H3I3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,595.20 1589.60,595.20"/>
        <lane id="H3I3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,598.40 1589.60,598.40"/>
    </edge>
    <edge id="H4G4" from="H4" to="G4" priority="-1">
        <lane id="H4G4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,804.80 1210.40,804.80"/>
        <lane id="H4G4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,801.60 1210.40,801.60"/>
    </edge>
    <edge id="H4H3" from="H4" to="H3" priority="-1">
        <lane id="H4H3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,789.60 1395.20,610.40"/>
        <lane id="H4H3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,789.60 1398.40,610.40"/>
    </edge>
    <edge id="H4H5" from="H4" to="H5" priority="-1">
        <lane id="H4H5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,810.40 1404.80,989.60"/>
        <lane id="H4H5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,810.40 1401.60,989.60"/>
    </edge>
    <edge id="H4I4" from="H4" to="I4" priority="-1">
        <lane id="H4I4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,795.20 1589.60,795.20"/>
        <lane id="H4I4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,798.40 1589.60,798.40"/>
    </edge>
    <edge id="H5G5" from="H5" to="G5" priority="-1">
        <lane id="H5G5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,1004.80 1210.40,1004.80"/>
        <lane id="H5G5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,1001.60 1210.40,1001.60"/>
    </edge>
    <edge id="H5H4" from="H5" to="H4" priority="-1">
        <lane id="H5H4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,989.60 1395.20,810.40"/>
        <lane id="H5H4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,989.60 1398.40,810.40"/>
    </edge>
    <edge id="H5H6" from="H5" to="H6" priority="-1">
        <lane id="H5H6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,1010.40 1404.80,1189.60"/>
        <lane id="H5H6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,1010.40 1401.60,1189.60"/>
    </edge>
    <edge id="H5I5" from="H5" to="I5" priority="-1">
        <lane id="H5I5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,995.20 1589.60,995.20"/>
        <lane id="H5I5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,998.40 1589.60,998.40"/>
    </edge>
    <edge id="H6G6" from="H6" to="G6" priority="-1">
        <lane id="H6G6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,1204.80 1210.40,1204.80"/>
        <lane id="H6G6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,1201.60 1210.40,1201.60"/>
    </edge>
    <edge id="H6H5" from="H6" to="H5" priority="-1">
        <lane id="H6H5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,1189.60 1395.20,1010.40"/>
        <lane id="H6H5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,1189.60 1398.40,1010.40"/>
    </edge>
    <edge id="H6H7" from="H6" to="H7" priority="-1">
        <lane id="H6H7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,1210.40 1404.80,1389.60"/>
        <lane id="H6H7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,1210.40 1401.60,1389.60"/>
    </edge>
    <edge id="H6I6" from="H6" to="I6" priority="-1">
        <lane id="H6I6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,1195.20 1589.60,1195.20"/>
        <lane id="H6I6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,1198.40 1589.60,1198.40"/>
    </edge>
    <edge id="H7G7" from="H7" to="G7" priority="-1">
        <lane id="H7G7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,1404.80 1210.40,1404.80"/>
        <lane id="H7G7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,1401.60 1210.40,1401.60"/>
    </edge>
    <edge id="H7H6" from="H7" to="H6" priority="-1">
        <lane id="H7H6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,1389.60 1395.20,1210.40"/>
        <lane id="H7H6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,1389.60 1398.40,1210.40"/>
    </edge>
    <edge id="H7H8" from="H7" to="H8" priority="-1">
        <lane id="H7H8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,1410.40 1404.80,1589.60"/>
        <lane id="H7H8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,1410.40 1401.60,1589.60"/>
    </edge>
    <edge id="H7I7" from="H7" to="I7" priority="-1">
        <lane id="H7I7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,1395.20 1589.60,1395.20"/>
        <lane id="H7I7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,1398.40 1589.60,1398.40"/>
    </edge>
    <edge id="H8G8" from="H8" to="G8" priority="-1">
        <lane id="H8G8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,1604.80 1210.40,1604.80"/>
        <lane id="H8G8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,1601.60 1210.40,1601.60"/>
    </edge>
    <edge id="H8H7" from="H8" to="H7" priority="-1">
        <lane id="H8H7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,1589.60 1395.20,1410.40"/>
        <lane id="H8H7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,1589.60 1398.40,1410.40"/>
    </edge>
    <edge id="H8H9" from="H8" to="H9" priority="-1">
        <lane id="H8H9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1404.80,1610.40 1404.80,1789.60"/>
        <lane id="H8H9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1401.60,1610.40 1401.60,1789.60"/>
    </edge>
    <edge id="H8I8" from="H8" to="I8" priority="-1">
        <lane id="H8I8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,1595.20 1589.60,1595.20"/>
        <lane id="H8I8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,1598.40 1589.60,1598.40"/>
    </edge>
    <edge id="H9G9" from="H9" to="G9" priority="-1">
        <lane id="H9G9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1389.60,1804.80 1210.40,1804.80"/>
        <lane id="H9G9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1389.60,1801.60 1210.40,1801.60"/>
    </edge>
    <edge id="H9H8" from="H9" to="H8" priority="-1">
        <lane id="H9H8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1395.20,1789.60 1395.20,1610.40"/>
        <lane id="H9H8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1398.40,1789.60 1398.40,1610.40"/>
    </edge>
    <edge id="H9I9" from="H9" to="I9" priority="-1">
        <lane id="H9I9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1410.40,1795.20 1589.60,1795.20"/>
        <lane id="H9I9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1410.40,1798.40 1589.60,1798.40"/>
    </edge>
    <edge id="I0H0" from="I0" to="H0" priority="-1">
        <lane id="I0H0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,4.80 1410.40,4.80"/>
        <lane id="I0H0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,1.60 1410.40,1.60"/>
    </edge>
    <edge id="I0I1" from="I0" to="I1" priority="-1">
        <lane id="I0I1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,10.40 1604.80,189.60"/>
        <lane id="I0I1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,10.40 1601.60,189.60"/>
    </edge>
    <edge id="I0J0" from="I0" to="J0" priority="-1">
        <lane id="I0J0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1610.40,-4.80 1793.60,-4.80"/>
        <lane id="I0J0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1610.40,-1.60 1793.60,-1.60"/>
    </edge>
    <edge id="I1H1" from="I1" to="H1" priority="-1">
        <lane id="I1H1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,204.80 1410.40,204.80"/>
        <lane id="I1H1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,201.60 1410.40,201.60"/>
    </edge>
    <edge id="I1I0" from="I1" to="I0" priority="-1">
        <lane id="I1I0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,189.60 1595.20,10.40"/>
        <lane id="I1I0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,189.60 1598.40,10.40"/>
    </edge>
    <edge id="I1I2" from="I1" to="I2" priority="-1">
        <lane id="I1I2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,210.40 1604.80,389.60"/>
        <lane id="I1I2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,210.40 1601.60,389.60"/>
    </edge>
    <edge id="I1J1" from="I1" to="J1" priority="-1">
        <lane id="I1J1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,195.20 1789.60,195.20"/>
        <lane id="I1J1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,198.40 1789.60,198.40"/>
    </edge>
    <edge id="I2H2" from="I2" to="H2" priority="-1">
        <lane id="I2H2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,404.80 1410.40,404.80"/>
        <lane id="I2H2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,401.60 1410.40,401.60"/>
    </edge>
    <edge id="I2I1" from="I2" to="I1" priority="-1">
        <lane id="I2I1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,389.60 1595.20,210.40"/>
        <lane id="I2I1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,389.60 1598.40,210.40"/>
    </edge>
    <edge id="I2I3" from="I2" to="I3" priority="-1">
        <lane id="I2I3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,410.40 1604.80,589.60"/>
        <lane id="I2I3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,410.40 1601.60,589.60"/>
    </edge>
    <edge id="I2J2" from="I2" to="J2" priority="-1">
        <lane id="I2J2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,395.20 1789.60,395.20"/>
        <lane id="I2J2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,398.40 1789.60,398.40"/>
    </edge>
    <edge id="I3H3" from="I3" to="H3" priority="-1">
        <lane id="I3H3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,604.80 1410.40,604.80"/>
        <lane id="I3H3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,601.60 1410.40,601.60"/>
    </edge>
    <edge id="I3I2" from="I3" to="I2" priority="-1">
        <lane id="I3I2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,589.60 1595.20,410.40"/>
        <lane id="I3I2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,589.60 1598.40,410.40"/>
    </edge>
    <edge id="I3I4" from="I3" to="I4" priority="-1">
        <lane id="I3I4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,610.40 1604.80,789.60"/>
        <lane id="I3I4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,610.40 1601.60,789.60"/>
    </edge>
    <edge id="I3J3" from="I3" to="J3" priority="-1">
        <lane id="I3J3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,595.20 1789.60,595.20"/>
        <lane id="I3J3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,598.40 1789.60,598.40"/>
    </edge>
    <edge id="I4H4" from="I4" to="H4" priority="-1">
        <lane id="I4H4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,804.80 1410.40,804.80"/>
        <lane id="I4H4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,801.60 1410.40,801.60"/>
    </edge>
    <edge id="I4I3" from="I4" to="I3" priority="-1">
        <lane id="I4I3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,789.60 1595.20,610.40"/>
        <lane id="I4I3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,789.60 1598.40,610.40"/>
    </edge>
    <edge id="I4I5" from="I4" to="I5" priority="-1">
        <lane id="I4I5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,810.40 1604.80,989.60"/>
        <lane id="I4I5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,810.40 1601.60,989.60"/>
    </edge>
    <edge id="I4J4" from="I4" to="J4" priority="-1">
        <lane id="I4J4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,795.20 1789.60,795.20"/>
        <lane id="I4J4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,798.40 1789.60,798.40"/>
    </edge>
    <edge id="I5H5" from="I5" to="H5" priority="-1">
        <lane id="I5H5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,1004.80 1410.40,1004.80"/>
        <lane id="I5H5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,1001.60 1410.40,1001.60"/>
    </edge>
    <edge id="I5I4" from="I5" to="I4" priority="-1">
        <lane id="I5I4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,989.60 1595.20,810.40"/>
        <lane id="I5I4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,989.60 1598.40,810.40"/>
    </edge>
    <edge id="I5I6" from="I5" to="I6" priority="-1">
        <lane id="I5I6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,1010.40 1604.80,1189.60"/>
        <lane id="I5I6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,1010.40 1601.60,1189.60"/>
    </edge>
    <edge id="I5J5" from="I5" to="J5" priority="-1">
        <lane id="I5J5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,995.20 1789.60,995.20"/>
        <lane id="I5J5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,998.40 1789.60,998.40"/>
    </edge>
    <edge id="I6H6" from="I6" to="H6" priority="-1">
        <lane id="I6H6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,1204.80 1410.40,1204.80"/>
        <lane id="I6H6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,1201.60 1410.40,1201.60"/>
    </edge>
    <edge id="I6I5" from="I6" to="I5" priority="-1">
        <lane id="I6I5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,1189.60 1595.20,1010.40"/>
        <lane id="I6I5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,1189.60 1598.40,1010.40"/>
    </edge>
    <edge id="I6I7" from="I6" to="I7" priority="-1">
        <lane id="I6I7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,1210.40 1604.80,1389.60"/>
        <lane id="I6I7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,1210.40 1601.60,1389.60"/>
    </edge>
    <edge id="I6J6" from="I6" to="J6" priority="-1">
        <lane id="I6J6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,1195.20 1789.60,1195.20"/>
        <lane id="I6J6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,1198.40 1789.60,1198.40"/>
    </edge>
    <edge id="I7H7" from="I7" to="H7" priority="-1">
        <lane id="I7H7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,1404.80 1410.40,1404.80"/>
        <lane id="I7H7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,1401.60 1410.40,1401.60"/>
    </edge>
    <edge id="I7I6" from="I7" to="I6" priority="-1">
        <lane id="I7I6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,1389.60 1595.20,1210.40"/>
        <lane id="I7I6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,1389.60 1598.40,1210.40"/>
    </edge>
    <edge id="I7I8" from="I7" to="I8" priority="-1">
        <lane id="I7I8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,1410.40 1604.80,1589.60"/>
        <lane id="I7I8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,1410.40 1601.60,1589.60"/>
    </edge>
    <edge id="I7J7" from="I7" to="J7" priority="-1">
        <lane id="I7J7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,1395.20 1789.60,1395.20"/>
        <lane id="I7J7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,1398.40 1789.60,1398.40"/>
    </edge>
    <edge id="I8H8" from="I8" to="H8" priority="-1">
        <lane id="I8H8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,1604.80 1410.40,1604.80"/>
        <lane id="I8H8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,1601.60 1410.40,1601.60"/>
    </edge>
    <edge id="I8I7" from="I8" to="I7" priority="-1">
        <lane id="I8I7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,1589.60 1595.20,1410.40"/>
        <lane id="I8I7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,1589.60 1598.40,1410.40"/>
    </edge>
    <edge id="I8I9" from="I8" to="I9" priority="-1">
        <lane id="I8I9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1604.80,1610.40 1604.80,1789.60"/>
        <lane id="I8I9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1601.60,1610.40 1601.60,1789.60"/>
    </edge>
    <edge id="I8J8" from="I8" to="J8" priority="-1">
        <lane id="I8J8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1610.40,1595.20 1789.60,1595.20"/>
        <lane id="I8J8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1610.40,1598.40 1789.60,1598.40"/>
    </edge>
    <edge id="I9H9" from="I9" to="H9" priority="-1">
        <lane id="I9H9_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1589.60,1804.80 1410.40,1804.80"/>
        <lane id="I9H9_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1589.60,1801.60 1410.40,1801.60"/>
    </edge>
    <edge id="I9I8" from="I9" to="I8" priority="-1">
        <lane id="I9I8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1595.20,1789.60 1595.20,1610.40"/>
        <lane id="I9I8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1598.40,1789.60 1598.40,1610.40"/>
    </edge>
    <edge id="I9J9" from="I9" to="J9" priority="-1">
        <lane id="I9J9_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1610.40,1795.20 1793.60,1795.20"/>
        <lane id="I9J9_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1610.40,1798.40 1793.60,1798.40"/>
    </edge>
    <edge id="J0I0" from="J0" to="I0" priority="-1">
        <lane id="J0I0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1793.60,4.80 1610.40,4.80"/>
        <lane id="J0I0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1793.60,1.60 1610.40,1.60"/>
    </edge>
    <edge id="J0J1" from="J0" to="J1" priority="-1">
        <lane id="J0J1_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1804.80,6.40 1804.80,189.60"/>
        <lane id="J0J1_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1801.60,6.40 1801.60,189.60"/>
    </edge>
    <edge id="J1I1" from="J1" to="I1" priority="-1">
        <lane id="J1I1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,204.80 1610.40,204.80"/>
        <lane id="J1I1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,201.60 1610.40,201.60"/>
    </edge>
    <edge id="J1J0" from="J1" to="J0" priority="-1">
        <lane id="J1J0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1795.20,189.60 1795.20,6.40"/>
        <lane id="J1J0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1798.40,189.60 1798.40,6.40"/>
    </edge>
    <edge id="J1J2" from="J1" to="J2" priority="-1">
        <lane id="J1J2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,210.40 1804.80,389.60"/>
        <lane id="J1J2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,210.40 1801.60,389.60"/>
    </edge>
    <edge id="J2I2" from="J2" to="I2" priority="-1">
        <lane id="J2I2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,404.80 1610.40,404.80"/>
        <lane id="J2I2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,401.60 1610.40,401.60"/>
    </edge>
    <edge id="J2J1" from="J2" to="J1" priority="-1">
        <lane id="J2J1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,389.60 1795.20,210.40"/>
        <lane id="J2J1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,389.60 1798.40,210.40"/>
    </edge>
    <edge id="J2J3" from="J2" to="J3" priority="-1">
        <lane id="J2J3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,410.40 1804.80,589.60"/>
        <lane id="J2J3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,410.40 1801.60,589.60"/>
    </edge>
    <edge id="J3I3" from="J3" to="I3" priority="-1">
        <lane id="J3I3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,604.80 1610.40,604.80"/>
        <lane id="J3I3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,601.60 1610.40,601.60"/>
    </edge>
    <edge id="J3J2" from="J3" to="J2" priority="-1">
        <lane id="J3J2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,589.60 1795.20,410.40"/>
        <lane id="J3J2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,589.60 1798.40,410.40"/>
    </edge>
    <edge id="J3J4" from="J3" to="J4" priority="-1">
        <lane id="J3J4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,610.40 1804.80,789.60"/>
        <lane id="J3J4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,610.40 1801.60,789.60"/>
    </edge>
    <edge id="J4I4" from="J4" to="I4" priority="-1">
        <lane id="J4I4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,804.80 1610.40,804.80"/>
        <lane id="J4I4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,801.60 1610.40,801.60"/>
    </edge>
    <edge id="J4J3" from="J4" to="J3" priority="-1">
        <lane id="J4J3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,789.60 1795.20,610.40"/>
        <lane id="J4J3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,789.60 1798.40,610.40"/>
    </edge>
    <edge id="J4J5" from="J4" to="J5" priority="-1">
        <lane id="J4J5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,810.40 1804.80,989.60"/>
        <lane id="J4J5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,810.40 1801.60,989.60"/>
    </edge>
    <edge id="J5I5" from="J5" to="I5" priority="-1">
        <lane id="J5I5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,1004.80 1610.40,1004.80"/>
        <lane id="J5I5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,1001.60 1610.40,1001.60"/>
    </edge>
    <edge id="J5J4" from="J5" to="J4" priority="-1">
        <lane id="J5J4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,989.60 1795.20,810.40"/>
        <lane id="J5J4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,989.60 1798.40,810.40"/>
    </edge>
    <edge id="J5J6" from="J5" to="J6" priority="-1">
        <lane id="J5J6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,1010.40 1804.80,1189.60"/>
        <lane id="J5J6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,1010.40 1801.60,1189.60"/>
    </edge>
    <edge id="J6I6" from="J6" to="I6" priority="-1">
        <lane id="J6I6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,1204.80 1610.40,1204.80"/>
        <lane id="J6I6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,1201.60 1610.40,1201.60"/>
    </edge>
    <edge id="J6J5" from="J6" to="J5" priority="-1">
        <lane id="J6J5_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,1189.60 1795.20,1010.40"/>
        <lane id="J6J5_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,1189.60 1798.40,1010.40"/>
    </edge>
    <edge id="J6J7" from="J6" to="J7" priority="-1">
        <lane id="J6J7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,1210.40 1804.80,1389.60"/>
        <lane id="J6J7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,1210.40 1801.60,1389.60"/>
    </edge>
    <edge id="J7I7" from="J7" to="I7" priority="-1">
        <lane id="J7I7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,1404.80 1610.40,1404.80"/>
        <lane id="J7I7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,1401.60 1610.40,1401.60"/>
    </edge>
    <edge id="J7J6" from="J7" to="J6" priority="-1">
        <lane id="J7J6_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,1389.60 1795.20,1210.40"/>
        <lane id="J7J6_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,1389.60 1798.40,1210.40"/>
    </edge>
    <edge id="J7J8" from="J7" to="J8" priority="-1">
        <lane id="J7J8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1804.80,1410.40 1804.80,1589.60"/>
        <lane id="J7J8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1801.60,1410.40 1801.60,1589.60"/>
    </edge>
    <edge id="J8I8" from="J8" to="I8" priority="-1">
        <lane id="J8I8_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1789.60,1604.80 1610.40,1604.80"/>
        <lane id="J8I8_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1789.60,1601.60 1610.40,1601.60"/>
    </edge>
    <edge id="J8J7" from="J8" to="J7" priority="-1">
        <lane id="J8J7_0" index="0" speed="13.89" length="179.20" width="3.20" shape="1795.20,1589.60 1795.20,1410.40"/>
        <lane id="J8J7_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1798.40,1589.60 1798.40,1410.40"/>
    </edge>
    <edge id="J8J9" from="J8" to="J9" priority="-1">
        <lane id="J8J9_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1804.80,1610.40 1804.80,1793.60"/>
        <lane id="J8J9_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1801.60,1610.40 1801.60,1793.60"/>
    </edge>
    <edge id="J9I9" from="J9" to="I9" priority="-1">
        <lane id="J9I9_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1793.60,1804.80 1610.40,1804.80"/>
        <lane id="J9I9_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1793.60,1801.60 1610.40,1801.60"/>
    </edge>
    <edge id="J9J8" from="J9" to="J8" priority="-1">
        <lane id="J9J8_0" index="0" speed="13.89" length="183.20" width="3.20" shape="1795.20,1793.60 1795.20,1610.40"/>
        <lane id="J9J8_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1798.40,1793.60 1798.40,1610.40"/>
    </edge>
    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="F0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="F1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="G0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="G1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="H0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="H1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="H9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="I0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="I1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="I9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="J0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J8" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="J9" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <junction id="A0" type="traffic_light" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="200.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_9_0 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="400.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_9_0 :A2_3_0 :A2_3_1 :A2_5_0 :A2_6_0 :A2_7_0 :A2_7_1" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,393.60 8.18,393.16 7.40,392.60 6.84,391.82 6.51,390.82 6.40,389.60 -6.40,389.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="600.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_9_0 :A3_3_0 :A3_3_1 :A3_5_0 :A3_6_0 :A3_7_0 :A3_7_1" shape="-6.40,610.40 6.40,610.40 6.84,608.18 7.40,607.40 8.18,606.84 9.18,606.51 10.40,606.40 10.40,593.60 8.18,593.16 7.40,592.60 6.84,591.82 6.51,590.82 6.40,589.60 -6.40,589.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="0.00" y="800.00" incLanes="A5A4_0 A5A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_9_0 :A4_3_0 :A4_3_1 :A4_5_0 :A4_6_0 :A4_7_0 :A4_7_1" shape="-6.40,810.40 6.40,810.40 6.84,808.18 7.40,807.40 8.18,806.84 9.18,806.51 10.40,806.40 10.40,793.60 8.18,793.16 7.40,792.60 6.84,791.82 6.51,790.82 6.40,789.60 -6.40,789.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A5" type="traffic_light" x="0.00" y="1000.00" incLanes="A6A5_0 A6A5_1 B5A5_0 B5A5_1 A4A5_0 A4A5_1" intLanes=":A5_0_0 :A5_0_1 :A5_9_0 :A5_3_0 :A5_3_1 :A5_5_0 :A5_6_0 :A5_7_0 :A5_7_1" shape="-6.40,1010.40 6.40,1010.40 6.84,1008.18 7.40,1007.40 8.18,1006.84 9.18,1006.51 10.40,1006.40 10.40,993.60 8.18,993.16 7.40,992.60 6.84,991.82 6.51,990.82 6.40,989.60 -6.40,989.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A6" type="traffic_light" x="0.00" y="1200.00" incLanes="A7A6_0 A7A6_1 B6A6_0 B6A6_1 A5A6_0 A5A6_1" intLanes=":A6_0_0 :A6_0_1 :A6_9_0 :A6_3_0 :A6_3_1 :A6_5_0 :A6_6_0 :A6_7_0 :A6_7_1" shape="-6.40,1210.40 6.40,1210.40 6.84,1208.18 7.40,1207.40 8.18,1206.84 9.18,1206.51 10.40,1206.40 10.40,1193.60 8.18,1193.16 7.40,1192.60 6.84,1191.82 6.51,1190.82 6.40,1189.60 -6.40,1189.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A7" type="traffic_light" x="0.00" y="1400.00" incLanes="A8A7_0 A8A7_1 B7A7_0 B7A7_1 A6A7_0 A6A7_1" intLanes=":A7_0_0 :A7_0_1 :A7_9_0 :A7_3_0 :A7_3_1 :A7_5_0 :A7_6_0 :A7_7_0 :A7_7_1" shape="-6.40,1410.40 6.40,1410.40 6.84,1408.18 7.40,1407.40 8.18,1406.84 9.18,1406.51 10.40,1406.40 10.40,1393.60 8.18,1393.16 7.40,1392.60 6.84,1391.82 6.51,1390.82 6.40,1389.60 -6.40,1389.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A8" type="traffic_light" x="0.00" y="1600.00" incLanes="A9A8_0 A9A8_1 B8A8_0 B8A8_1 A7A8_0 A7A8_1" intLanes=":A8_0_0 :A8_0_1 :A8_9_0 :A8_3_0 :A8_3_1 :A8_5_0 :A8_6_0 :A8_7_0 :A8_7_1" shape="-6.40,1610.40 6.40,1610.40 6.84,1608.18 7.40,1607.40 8.18,1606.84 9.18,1606.51 10.40,1606.40 10.40,1593.60 8.18,1593.16 7.40,1592.60 6.84,1591.82 6.51,1590.82 6.40,1589.60 -6.40,1589.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A9" type="traffic_light" x="0.00" y="1800.00" incLanes="B9A9_0 B9A9_1 A8A9_0 A8A9_1" intLanes=":A9_0_0 :A9_0_1 :A9_2_0 :A9_2_1" shape="6.40,1806.40 6.40,1793.60 -6.40,1793.60 -6.04,1797.51 -4.98,1800.71 -3.20,1803.20 -0.71,1804.98 2.49,1806.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="200.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_9_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="200.00" y="200.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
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
    <junction id="B2" type="traffic_light" x="200.00" y="400.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,393.60 208.18,393.16 207.40,392.60 206.84,391.82 206.51,390.82 206.40,389.60 193.60,389.60 193.16,391.82 192.60,392.60 191.82,393.16 190.82,393.49 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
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
    <junction id="B3" type="traffic_light" x="200.00" y="600.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_18_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="193.60,610.40 206.40,610.40 206.84,608.18 207.40,607.40 208.18,606.84 209.18,606.51 210.40,606.40 210.40,593.60 208.18,593.16 207.40,592.60 206.84,591.82 206.51,590.82 206.40,589.60 193.60,589.60 193.16,591.82 192.60,592.60 191.82,593.16 190.82,593.49 189.60,593.60 189.60,606.40 191.82,606.84 192.60,607.40 193.16,608.18 193.49,609.18">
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
    <junction id="B4" type="traffic_light" x="200.00" y="800.00" incLanes="B5B4_0 B5B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_17_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_18_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_19_0" shape="193.60,810.40 206.40,810.40 206.84,808.18 207.40,807.40 208.18,806.84 209.18,806.51 210.40,806.40 210.40,793.60 208.18,793.16 207.40,792.60 206.84,791.82 206.51,790.82 206.40,789.60 193.60,789.60 193.16,791.82 192.60,792.60 191.82,793.16 190.82,793.49 189.60,793.60 189.60,806.40 191.82,806.84 192.60,807.40 193.16,808.18 193.49,809.18">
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
    <junction id="B5" type="traffic_light" x="200.00" y="1000.00" incLanes="B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1 A5B5_0 A5B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_16_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_17_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_18_0 :B5_12_0 :B5_13_0 :B5_13_1 :B5_19_0" shape="193.60,1010.40 206.40,1010.40 206.84,1008.18 207.40,1007.40 208.18,1006.84 209.18,1006.51 210.40,1006.40 210.40,993.60 208.18,993.16 207.40,992.60 206.84,991.82 206.51,990.82 206.40,989.60 193.60,989.60 193.16,991.82 192.60,992.60 191.82,993.16 190.82,993.49 189.60,993.60 189.60,1006.40 191.82,1006.84 192.60,1007.40 193.16,1008.18 193.49,1009.18">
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
    <junction id="B6" type="traffic_light" x="200.00" y="1200.00" incLanes="B7B6_0 B7B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 A6B6_0 A6B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_16_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_17_0 :B6_8_0 :B6_9_0 :B6_9_1 :B6_18_0 :B6_12_0 :B6_13_0 :B6_13_1 :B6_19_0" shape="193.60,1210.40 206.40,1210.40 206.84,1208.18 207.40,1207.40 208.18,1206.84 209.18,1206.51 210.40,1206.40 210.40,1193.60 208.18,1193.16 207.40,1192.60 206.84,1191.82 206.51,1190.82 206.40,1189.60 193.60,1189.60 193.16,1191.82 192.60,1192.60 191.82,1193.16 190.82,1193.49 189.60,1193.60 189.60,1206.40 191.82,1206.84 192.60,1207.40 193.16,1208.18 193.49,1209.18">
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
    <junction id="B7" type="traffic_light" x="200.00" y="1400.00" incLanes="B8B7_0 B8B7_1 C7B7_0 C7B7_1 B6B7_0 B6B7_1 A7B7_0 A7B7_1" intLanes=":B7_0_0 :B7_1_0 :B7_1_1 :B7_16_0 :B7_4_0 :B7_5_0 :B7_5_1 :B7_17_0 :B7_8_0 :B7_9_0 :B7_9_1 :B7_18_0 :B7_12_0 :B7_13_0 :B7_13_1 :B7_19_0" shape="193.60,1410.40 206.40,1410.40 206.84,1408.18 207.40,1407.40 208.18,1406.84 209.18,1406.51 210.40,1406.40 210.40,1393.60 208.18,1393.16 207.40,1392.60 206.84,1391.82 206.51,1390.82 206.40,1389.60 193.60,1389.60 193.16,1391.82 192.60,1392.60 191.82,1393.16 190.82,1393.49 189.60,1393.60 189.60,1406.40 191.82,1406.84 192.60,1407.40 193.16,1408.18 193.49,1409.18">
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
    <junction id="B8" type="traffic_light" x="200.00" y="1600.00" incLanes="B9B8_0 B9B8_1 C8B8_0 C8B8_1 B7B8_0 B7B8_1 A8B8_0 A8B8_1" intLanes=":B8_0_0 :B8_1_0 :B8_1_1 :B8_16_0 :B8_4_0 :B8_5_0 :B8_5_1 :B8_17_0 :B8_8_0 :B8_9_0 :B8_9_1 :B8_18_0 :B8_12_0 :B8_13_0 :B8_13_1 :B8_19_0" shape="193.60,1610.40 206.40,1610.40 206.84,1608.18 207.40,1607.40 208.18,1606.84 209.18,1606.51 210.40,1606.40 210.40,1593.60 208.18,1593.16 207.40,1592.60 206.84,1591.82 206.51,1590.82 206.40,1589.60 193.60,1589.60 193.16,1591.82 192.60,1592.60 191.82,1593.16 190.82,1593.49 189.60,1593.60 189.60,1606.40 191.82,1606.84 192.60,1607.40 193.16,1608.18 193.49,1609.18">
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
    <junction id="B9" type="traffic_light" x="200.00" y="1800.00" incLanes="C9B9_0 C9B9_1 B8B9_0 B8B9_1 A9B9_0 A9B9_1" intLanes=":B9_0_0 :B9_0_1 :B9_9_0 :B9_3_0 :B9_3_1 :B9_5_0 :B9_6_0 :B9_7_0 :B9_7_1" shape="210.40,1806.40 210.40,1793.60 208.18,1793.16 207.40,1792.60 206.84,1791.82 206.51,1790.82 206.40,1789.60 193.60,1789.60 193.16,1791.82 192.60,1792.60 191.82,1793.16 190.82,1793.49 189.60,1793.60 189.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="400.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1 :C0_6_0 :C0_6_1 :C0_9_0" shape="393.60,10.40 406.40,10.40 406.84,8.18 407.40,7.40 408.18,6.84 409.18,6.51 410.40,6.40 410.40,-6.40 389.60,-6.40 389.60,6.40 391.82,6.84 392.60,7.40 393.16,8.18 393.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="400.00" y="200.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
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
    <junction id="C2" type="traffic_light" x="400.00" y="400.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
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
    <junction id="C3" type="traffic_light" x="400.00" y="600.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_18_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="393.60,610.40 406.40,610.40 406.84,608.18 407.40,607.40 408.18,606.84 409.18,606.51 410.40,606.40 410.40,593.60 408.18,593.16 407.40,592.60 406.84,591.82 406.51,590.82 406.40,589.60 393.60,589.60 393.16,591.82 392.60,592.60 391.82,593.16 390.82,593.49 389.60,593.60 389.60,606.40 391.82,606.84 392.60,607.40 393.16,608.18 393.49,609.18">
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
    <junction id="C4" type="traffic_light" x="400.00" y="800.00" incLanes="C5C4_0 C5C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_16_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_17_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_18_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_19_0" shape="393.60,810.40 406.40,810.40 406.84,808.18 407.40,807.40 408.18,806.84 409.18,806.51 410.40,806.40 410.40,793.60 408.18,793.16 407.40,792.60 406.84,791.82 406.51,790.82 406.40,789.60 393.60,789.60 393.16,791.82 392.60,792.60 391.82,793.16 390.82,793.49 389.60,793.60 389.60,806.40 391.82,806.84 392.60,807.40 393.16,808.18 393.49,809.18">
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
    <junction id="C5" type="traffic_light" x="400.00" y="1000.00" incLanes="C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_16_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_17_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_18_0 :C5_12_0 :C5_13_0 :C5_13_1 :C5_19_0" shape="393.60,1010.40 406.40,1010.40 406.84,1008.18 407.40,1007.40 408.18,1006.84 409.18,1006.51 410.40,1006.40 410.40,993.60 408.18,993.16 407.40,992.60 406.84,991.82 406.51,990.82 406.40,989.60 393.60,989.60 393.16,991.82 392.60,992.60 391.82,993.16 390.82,993.49 389.60,993.60 389.60,1006.40 391.82,1006.84 392.60,1007.40 393.16,1008.18 393.49,1009.18">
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
    <junction id="C6" type="traffic_light" x="400.00" y="1200.00" incLanes="C7C6_0 C7C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_16_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_17_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_18_0 :C6_12_0 :C6_13_0 :C6_13_1 :C6_19_0" shape="393.60,1210.40 406.40,1210.40 406.84,1208.18 407.40,1207.40 408.18,1206.84 409.18,1206.51 410.40,1206.40 410.40,1193.60 408.18,1193.16 407.40,1192.60 406.84,1191.82 406.51,1190.82 406.40,1189.60 393.60,1189.60 393.16,1191.82 392.60,1192.60 391.82,1193.16 390.82,1193.49 389.60,1193.60 389.60,1206.40 391.82,1206.84 392.60,1207.40 393.16,1208.18 393.49,1209.18">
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
    <junction id="C7" type="traffic_light" x="400.00" y="1400.00" incLanes="C8C7_0 C8C7_1 D7C7_0 D7C7_1 C6C7_0 C6C7_1 B7C7_0 B7C7_1" intLanes=":C7_0_0 :C7_1_0 :C7_1_1 :C7_16_0 :C7_4_0 :C7_5_0 :C7_5_1 :C7_17_0 :C7_8_0 :C7_9_0 :C7_9_1 :C7_18_0 :C7_12_0 :C7_13_0 :C7_13_1 :C7_19_0" shape="393.60,1410.40 406.40,1410.40 406.84,1408.18 407.40,1407.40 408.18,1406.84 409.18,1406.51 410.40,1406.40 410.40,1393.60 408.18,1393.16 407.40,1392.60 406.84,1391.82 406.51,1390.82 406.40,1389.60 393.60,1389.60 393.16,1391.82 392.60,1392.60 391.82,1393.16 390.82,1393.49 389.60,1393.60 389.60,1406.40 391.82,1406.84 392.60,1407.40 393.16,1408.18 393.49,1409.18">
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
    <junction id="C8" type="traffic_light" x="400.00" y="1600.00" incLanes="C9C8_0 C9C8_1 D8C8_0 D8C8_1 C7C8_0 C7C8_1 B8C8_0 B8C8_1" intLanes=":C8_0_0 :C8_1_0 :C8_1_1 :C8_16_0 :C8_4_0 :C8_5_0 :C8_5_1 :C8_17_0 :C8_8_0 :C8_9_0 :C8_9_1 :C8_18_0 :C8_12_0 :C8_13_0 :C8_13_1 :C8_19_0" shape="393.60,1610.40 406.40,1610.40 406.84,1608.18 407.40,1607.40 408.18,1606.84 409.18,1606.51 410.40,1606.40 410.40,1593.60 408.18,1593.16 407.40,1592.60 406.84,1591.82 406.51,1590.82 406.40,1589.60 393.60,1589.60 393.16,1591.82 392.60,1592.60 391.82,1593.16 390.82,1593.49 389.60,1593.60 389.60,1606.40 391.82,1606.84 392.60,1607.40 393.16,1608.18 393.49,1609.18">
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
    <junction id="C9" type="traffic_light" x="400.00" y="1800.00" incLanes="D9C9_0 D9C9_1 C8C9_0 C8C9_1 B9C9_0 B9C9_1" intLanes=":C9_0_0 :C9_0_1 :C9_9_0 :C9_3_0 :C9_3_1 :C9_5_0 :C9_6_0 :C9_7_0 :C9_7_1" shape="410.40,1806.40 410.40,1793.60 408.18,1793.16 407.40,1792.60 406.84,1791.82 406.51,1790.82 406.40,1789.60 393.60,1789.60 393.16,1791.82 392.60,1792.60 391.82,1793.16 390.82,1793.49 389.60,1793.60 389.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="600.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_3_0 :D0_4_0 :D0_4_1 :D0_6_0 :D0_6_1 :D0_9_0" shape="593.60,10.40 606.40,10.40 606.84,8.18 607.40,7.40 608.18,6.84 609.18,6.51 610.40,6.40 610.40,-6.40 589.60,-6.40 589.60,6.40 591.82,6.84 592.60,7.40 593.16,8.18 593.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="600.00" y="200.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="593.60,210.40 606.40,210.40 606.84,208.18 607.40,207.40 608.18,206.84 609.18,206.51 610.40,206.40 610.40,193.60 608.18,193.16 607.40,192.60 606.84,191.82 606.51,190.82 606.40,189.60 593.60,189.60 593.16,191.82 592.60,192.60 591.82,193.16 590.82,193.49 589.60,193.60 589.60,206.40 591.82,206.84 592.60,207.40 593.16,208.18 593.49,209.18">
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
    <junction id="D2" type="traffic_light" x="600.00" y="400.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_17_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_18_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_19_0" shape="593.60,410.40 606.40,410.40 606.84,408.18 607.40,407.40 608.18,406.84 609.18,406.51 610.40,406.40 610.40,393.60 608.18,393.16 607.40,392.60 606.84,391.82 606.51,390.82 606.40,389.60 593.60,389.60 593.16,391.82 592.60,392.60 591.82,393.16 590.82,393.49 589.60,393.60 589.60,406.40 591.82,406.84 592.60,407.40 593.16,408.18 593.49,409.18">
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
    <junction id="D3" type="traffic_light" x="600.00" y="600.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_17_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_18_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_19_0" shape="593.60,610.40 606.40,610.40 606.84,608.18 607.40,607.40 608.18,606.84 609.18,606.51 610.40,606.40 610.40,593.60 608.18,593.16 607.40,592.60 606.84,591.82 606.51,590.82 606.40,589.60 593.60,589.60 593.16,591.82 592.60,592.60 591.82,593.16 590.82,593.49 589.60,593.60 589.60,606.40 591.82,606.84 592.60,607.40 593.16,608.18 593.49,609.18">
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
    <junction id="D4" type="traffic_light" x="600.00" y="800.00" incLanes="D5D4_0 D5D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_16_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_17_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_18_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_19_0" shape="593.60,810.40 606.40,810.40 606.84,808.18 607.40,807.40 608.18,806.84 609.18,806.51 610.40,806.40 610.40,793.60 608.18,793.16 607.40,792.60 606.84,791.82 606.51,790.82 606.40,789.60 593.60,789.60 593.16,791.82 592.60,792.60 591.82,793.16 590.82,793.49 589.60,793.60 589.60,806.40 591.82,806.84 592.60,807.40 593.16,808.18 593.49,809.18">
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
    <junction id="D5" type="traffic_light" x="600.00" y="1000.00" incLanes="D6D5_0 D6D5_1 E5D5_0 E5D5_1 D4D5_0 D4D5_1 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_16_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_17_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_18_0 :D5_12_0 :D5_13_0 :D5_13_1 :D5_19_0" shape="593.60,1010.40 606.40,1010.40 606.84,1008.18 607.40,1007.40 608.18,1006.84 609.18,1006.51 610.40,1006.40 610.40,993.60 608.18,993.16 607.40,992.60 606.84,991.82 606.51,990.82 606.40,989.60 593.60,989.60 593.16,991.82 592.60,992.60 591.82,993.16 590.82,993.49 589.60,993.60 589.60,1006.40 591.82,1006.84 592.60,1007.40 593.16,1008.18 593.49,1009.18">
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
    <junction id="D6" type="traffic_light" x="600.00" y="1200.00" incLanes="D7D6_0 D7D6_1 E6D6_0 E6D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_16_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_17_0 :D6_8_0 :D6_9_0 :D6_9_1 :D6_18_0 :D6_12_0 :D6_13_0 :D6_13_1 :D6_19_0" shape="593.60,1210.40 606.40,1210.40 606.84,1208.18 607.40,1207.40 608.18,1206.84 609.18,1206.51 610.40,1206.40 610.40,1193.60 608.18,1193.16 607.40,1192.60 606.84,1191.82 606.51,1190.82 606.40,1189.60 593.60,1189.60 593.16,1191.82 592.60,1192.60 591.82,1193.16 590.82,1193.49 589.60,1193.60 589.60,1206.40 591.82,1206.84 592.60,1207.40 593.16,1208.18 593.49,1209.18">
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
    <junction id="D7" type="traffic_light" x="600.00" y="1400.00" incLanes="D8D7_0 D8D7_1 E7D7_0 E7D7_1 D6D7_0 D6D7_1 C7D7_0 C7D7_1" intLanes=":D7_0_0 :D7_1_0 :D7_1_1 :D7_16_0 :D7_4_0 :D7_5_0 :D7_5_1 :D7_17_0 :D7_8_0 :D7_9_0 :D7_9_1 :D7_18_0 :D7_12_0 :D7_13_0 :D7_13_1 :D7_19_0" shape="593.60,1410.40 606.40,1410.40 606.84,1408.18 607.40,1407.40 608.18,1406.84 609.18,1406.51 610.40,1406.40 610.40,1393.60 608.18,1393.16 607.40,1392.60 606.84,1391.82 606.51,1390.82 606.40,1389.60 593.60,1389.60 593.16,1391.82 592.60,1392.60 591.82,1393.16 590.82,1393.49 589.60,1393.60 589.60,1406.40 591.82,1406.84 592.60,1407.40 593.16,1408.18 593.49,1409.18">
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
    <junction id="D8" type="traffic_light" x="600.00" y="1600.00" incLanes="D9D8_0 D9D8_1 E8D8_0 E8D8_1 D7D8_0 D7D8_1 C8D8_0 C8D8_1" intLanes=":D8_0_0 :D8_1_0 :D8_1_1 :D8_16_0 :D8_4_0 :D8_5_0 :D8_5_1 :D8_17_0 :D8_8_0 :D8_9_0 :D8_9_1 :D8_18_0 :D8_12_0 :D8_13_0 :D8_13_1 :D8_19_0" shape="593.60,1610.40 606.40,1610.40 606.84,1608.18 607.40,1607.40 608.18,1606.84 609.18,1606.51 610.40,1606.40 610.40,1593.60 608.18,1593.16 607.40,1592.60 606.84,1591.82 606.51,1590.82 606.40,1589.60 593.60,1589.60 593.16,1591.82 592.60,1592.60 591.82,1593.16 590.82,1593.49 589.60,1593.60 589.60,1606.40 591.82,1606.84 592.60,1607.40 593.16,1608.18 593.49,1609.18">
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
    <junction id="D9" type="traffic_light" x="600.00" y="1800.00" incLanes="E9D9_0 E9D9_1 D8D9_0 D8D9_1 C9D9_0 C9D9_1" intLanes=":D9_0_0 :D9_0_1 :D9_9_0 :D9_3_0 :D9_3_1 :D9_5_0 :D9_6_0 :D9_7_0 :D9_7_1" shape="610.40,1806.40 610.40,1793.60 608.18,1793.16 607.40,1792.60 606.84,1791.82 606.51,1790.82 606.40,1789.60 593.60,1789.60 593.16,1791.82 592.60,1792.60 591.82,1793.16 590.82,1793.49 589.60,1793.60 589.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="800.00" y="0.00" incLanes="E1E0_0 E1E0_1 F0E0_0 F0E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_3_0 :E0_4_0 :E0_4_1 :E0_6_0 :E0_6_1 :E0_9_0" shape="793.60,10.40 806.40,10.40 806.84,8.18 807.40,7.40 808.18,6.84 809.18,6.51 810.40,6.40 810.40,-6.40 789.60,-6.40 789.60,6.40 791.82,6.84 792.60,7.40 793.16,8.18 793.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="800.00" y="200.00" incLanes="E2E1_0 E2E1_1 F1E1_0 F1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_17_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_18_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_19_0" shape="793.60,210.40 806.40,210.40 806.84,208.18 807.40,207.40 808.18,206.84 809.18,206.51 810.40,206.40 810.40,193.60 808.18,193.16 807.40,192.60 806.84,191.82 806.51,190.82 806.40,189.60 793.60,189.60 793.16,191.82 792.60,192.60 791.82,193.16 790.82,193.49 789.60,193.60 789.60,206.40 791.82,206.84 792.60,207.40 793.16,208.18 793.49,209.18">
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
    <junction id="E2" type="traffic_light" x="800.00" y="400.00" incLanes="E3E2_0 E3E2_1 F2E2_0 F2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_17_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_18_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_19_0" shape="793.60,410.40 806.40,410.40 806.84,408.18 807.40,407.40 808.18,406.84 809.18,406.51 810.40,406.40 810.40,393.60 808.18,393.16 807.40,392.60 806.84,391.82 806.51,390.82 806.40,389.60 793.60,389.60 793.16,391.82 792.60,392.60 791.82,393.16 790.82,393.49 789.60,393.60 789.60,406.40 791.82,406.84 792.60,407.40 793.16,408.18 793.49,409.18">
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
    <junction id="E3" type="traffic_light" x="800.00" y="600.00" incLanes="E4E3_0 E4E3_1 F3E3_0 F3E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_16_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_17_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_18_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_19_0" shape="793.60,610.40 806.40,610.40 806.84,608.18 807.40,607.40 808.18,606.84 809.18,606.51 810.40,606.40 810.40,593.60 808.18,593.16 807.40,592.60 806.84,591.82 806.51,590.82 806.40,589.60 793.60,589.60 793.16,591.82 792.60,592.60 791.82,593.16 790.82,593.49 789.60,593.60 789.60,606.40 791.82,606.84 792.60,607.40 793.16,608.18 793.49,609.18">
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
    <junction id="E4" type="traffic_light" x="800.00" y="800.00" incLanes="E5E4_0 E5E4_1 F4E4_0 F4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_16_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_17_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_18_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_19_0" shape="793.60,810.40 806.40,810.40 806.84,808.18 807.40,807.40 808.18,806.84 809.18,806.51 810.40,806.40 810.40,793.60 808.18,793.16 807.40,792.60 806.84,791.82 806.51,790.82 806.40,789.60 793.60,789.60 793.16,791.82 792.60,792.60 791.82,793.16 790.82,793.49 789.60,793.60 789.60,806.40 791.82,806.84 792.60,807.40 793.16,808.18 793.49,809.18">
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
    <junction id="E5" type="traffic_light" x="800.00" y="1000.00" incLanes="E6E5_0 E6E5_1 F5E5_0 F5E5_1 E4E5_0 E4E5_1 D5E5_0 D5E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_16_0 :E5_4_0 :E5_5_0 :E5_5_1 :E5_17_0 :E5_8_0 :E5_9_0 :E5_9_1 :E5_18_0 :E5_12_0 :E5_13_0 :E5_13_1 :E5_19_0" shape="793.60,1010.40 806.40,1010.40 806.84,1008.18 807.40,1007.40 808.18,1006.84 809.18,1006.51 810.40,1006.40 810.40,993.60 808.18,993.16 807.40,992.60 806.84,991.82 806.51,990.82 806.40,989.60 793.60,989.60 793.16,991.82 792.60,992.60 791.82,993.16 790.82,993.49 789.60,993.60 789.60,1006.40 791.82,1006.84 792.60,1007.40 793.16,1008.18 793.49,1009.18">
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
    <junction id="E6" type="traffic_light" x="800.00" y="1200.00" incLanes="E7E6_0 E7E6_1 F6E6_0 F6E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_16_0 :E6_4_0 :E6_5_0 :E6_5_1 :E6_17_0 :E6_8_0 :E6_9_0 :E6_9_1 :E6_18_0 :E6_12_0 :E6_13_0 :E6_13_1 :E6_19_0" shape="793.60,1210.40 806.40,1210.40 806.84,1208.18 807.40,1207.40 808.18,1206.84 809.18,1206.51 810.40,1206.40 810.40,1193.60 808.18,1193.16 807.40,1192.60 806.84,1191.82 806.51,1190.82 806.40,1189.60 793.60,1189.60 793.16,1191.82 792.60,1192.60 791.82,1193.16 790.82,1193.49 789.60,1193.60 789.60,1206.40 791.82,1206.84 792.60,1207.40 793.16,1208.18 793.49,1209.18">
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
    <junction id="E7" type="traffic_light" x="800.00" y="1400.00" incLanes="E8E7_0 E8E7_1 F7E7_0 F7E7_1 E6E7_0 E6E7_1 D7E7_0 D7E7_1" intLanes=":E7_0_0 :E7_1_0 :E7_1_1 :E7_16_0 :E7_4_0 :E7_5_0 :E7_5_1 :E7_17_0 :E7_8_0 :E7_9_0 :E7_9_1 :E7_18_0 :E7_12_0 :E7_13_0 :E7_13_1 :E7_19_0" shape="793.60,1410.40 806.40,1410.40 806.84,1408.18 807.40,1407.40 808.18,1406.84 809.18,1406.51 810.40,1406.40 810.40,1393.60 808.18,1393.16 807.40,1392.60 806.84,1391.82 806.51,1390.82 806.40,1389.60 793.60,1389.60 793.16,1391.82 792.60,1392.60 791.82,1393.16 790.82,1393.49 789.60,1393.60 789.60,1406.40 791.82,1406.84 792.60,1407.40 793.16,1408.18 793.49,1409.18">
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
    <junction id="E8" type="traffic_light" x="800.00" y="1600.00" incLanes="E9E8_0 E9E8_1 F8E8_0 F8E8_1 E7E8_0 E7E8_1 D8E8_0 D8E8_1" intLanes=":E8_0_0 :E8_1_0 :E8_1_1 :E8_16_0 :E8_4_0 :E8_5_0 :E8_5_1 :E8_17_0 :E8_8_0 :E8_9_0 :E8_9_1 :E8_18_0 :E8_12_0 :E8_13_0 :E8_13_1 :E8_19_0" shape="793.60,1610.40 806.40,1610.40 806.84,1608.18 807.40,1607.40 808.18,1606.84 809.18,1606.51 810.40,1606.40 810.40,1593.60 808.18,1593.16 807.40,1592.60 806.84,1591.82 806.51,1590.82 806.40,1589.60 793.60,1589.60 793.16,1591.82 792.60,1592.60 791.82,1593.16 790.82,1593.49 789.60,1593.60 789.60,1606.40 791.82,1606.84 792.60,1607.40 793.16,1608.18 793.49,1609.18">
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
    <junction id="E9" type="traffic_light" x="800.00" y="1800.00" incLanes="F9E9_0 F9E9_1 E8E9_0 E8E9_1 D9E9_0 D9E9_1" intLanes=":E9_0_0 :E9_0_1 :E9_9_0 :E9_3_0 :E9_3_1 :E9_5_0 :E9_6_0 :E9_7_0 :E9_7_1" shape="810.40,1806.40 810.40,1793.60 808.18,1793.16 807.40,1792.60 806.84,1791.82 806.51,1790.82 806.40,1789.60 793.60,1789.60 793.16,1791.82 792.60,1792.60 791.82,1793.16 790.82,1793.49 789.60,1793.60 789.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="F0" type="traffic_light" x="1000.00" y="0.00" incLanes="F1F0_0 F1F0_1 G0F0_0 G0F0_1 E0F0_0 E0F0_1" intLanes=":F0_0_0 :F0_0_1 :F0_2_0 :F0_3_0 :F0_4_0 :F0_4_1 :F0_6_0 :F0_6_1 :F0_9_0" shape="993.60,10.40 1006.40,10.40 1006.84,8.18 1007.40,7.40 1008.18,6.84 1009.18,6.51 1010.40,6.40 1010.40,-6.40 989.60,-6.40 989.60,6.40 991.82,6.84 992.60,7.40 993.16,8.18 993.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="F1" type="traffic_light" x="1000.00" y="200.00" incLanes="F2F1_0 F2F1_1 G1F1_0 G1F1_1 F0F1_0 F0F1_1 E1F1_0 E1F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_16_0 :F1_4_0 :F1_5_0 :F1_5_1 :F1_17_0 :F1_8_0 :F1_9_0 :F1_9_1 :F1_18_0 :F1_12_0 :F1_13_0 :F1_13_1 :F1_19_0" shape="993.60,210.40 1006.40,210.40 1006.84,208.18 1007.40,207.40 1008.18,206.84 1009.18,206.51 1010.40,206.40 1010.40,193.60 1008.18,193.16 1007.40,192.60 1006.84,191.82 1006.51,190.82 1006.40,189.60 993.60,189.60 993.16,191.82 992.60,192.60 991.82,193.16 990.82,193.49 989.60,193.60 989.60,206.40 991.82,206.84 992.60,207.40 993.16,208.18 993.49,209.18">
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
    <junction id="F2" type="traffic_light" x="1000.00" y="400.00" incLanes="F3F2_0 F3F2_1 G2F2_0 G2F2_1 F1F2_0 F1F2_1 E2F2_0 E2F2_1" intLanes=":F2_0_0 :F2_1_0 :F2_1_1 :F2_16_0 :F2_4_0 :F2_5_0 :F2_5_1 :F2_17_0 :F2_8_0 :F2_9_0 :F2_9_1 :F2_18_0 :F2_12_0 :F2_13_0 :F2_13_1 :F2_19_0" shape="993.60,410.40 1006.40,410.40 1006.84,408.18 1007.40,407.40 1008.18,406.84 1009.18,406.51 1010.40,406.40 1010.40,393.60 1008.18,393.16 1007.40,392.60 1006.84,391.82 1006.51,390.82 1006.40,389.60 993.60,389.60 993.16,391.82 992.60,392.60 991.82,393.16 990.82,393.49 989.60,393.60 989.60,406.40 991.82,406.84 992.60,407.40 993.16,408.18 993.49,409.18">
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
    <junction id="F3" type="traffic_light" x="1000.00" y="600.00" incLanes="F4F3_0 F4F3_1 G3F3_0 G3F3_1 F2F3_0 F2F3_1 E3F3_0 E3F3_1" intLanes=":F3_0_0 :F3_1_0 :F3_1_1 :F3_16_0 :F3_4_0 :F3_5_0 :F3_5_1 :F3_17_0 :F3_8_0 :F3_9_0 :F3_9_1 :F3_18_0 :F3_12_0 :F3_13_0 :F3_13_1 :F3_19_0" shape="993.60,610.40 1006.40,610.40 1006.84,608.18 1007.40,607.40 1008.18,606.84 1009.18,606.51 1010.40,606.40 1010.40,593.60 1008.18,593.16 1007.40,592.60 1006.84,591.82 1006.51,590.82 1006.40,589.60 993.60,589.60 993.16,591.82 992.60,592.60 991.82,593.16 990.82,593.49 989.60,593.60 989.60,606.40 991.82,606.84 992.60,607.40 993.16,608.18 993.49,609.18">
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
    <junction id="F4" type="traffic_light" x="1000.00" y="800.00" incLanes="F5F4_0 F5F4_1 G4F4_0 G4F4_1 F3F4_0 F3F4_1 E4F4_0 E4F4_1" intLanes=":F4_0_0 :F4_1_0 :F4_1_1 :F4_16_0 :F4_4_0 :F4_5_0 :F4_5_1 :F4_17_0 :F4_8_0 :F4_9_0 :F4_9_1 :F4_18_0 :F4_12_0 :F4_13_0 :F4_13_1 :F4_19_0" shape="993.60,810.40 1006.40,810.40 1006.84,808.18 1007.40,807.40 1008.18,806.84 1009.18,806.51 1010.40,806.40 1010.40,793.60 1008.18,793.16 1007.40,792.60 1006.84,791.82 1006.51,790.82 1006.40,789.60 993.60,789.60 993.16,791.82 992.60,792.60 991.82,793.16 990.82,793.49 989.60,793.60 989.60,806.40 991.82,806.84 992.60,807.40 993.16,808.18 993.49,809.18">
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
    <junction id="F5" type="traffic_light" x="1000.00" y="1000.00" incLanes="F6F5_0 F6F5_1 G5F5_0 G5F5_1 F4F5_0 F4F5_1 E5F5_0 E5F5_1" intLanes=":F5_0_0 :F5_1_0 :F5_1_1 :F5_16_0 :F5_4_0 :F5_5_0 :F5_5_1 :F5_17_0 :F5_8_0 :F5_9_0 :F5_9_1 :F5_18_0 :F5_12_0 :F5_13_0 :F5_13_1 :F5_19_0" shape="993.60,1010.40 1006.40,1010.40 1006.84,1008.18 1007.40,1007.40 1008.18,1006.84 1009.18,1006.51 1010.40,1006.40 1010.40,993.60 1008.18,993.16 1007.40,992.60 1006.84,991.82 1006.51,990.82 1006.40,989.60 993.60,989.60 993.16,991.82 992.60,992.60 991.82,993.16 990.82,993.49 989.60,993.60 989.60,1006.40 991.82,1006.84 992.60,1007.40 993.16,1008.18 993.49,1009.18">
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
    <junction id="F6" type="traffic_light" x="1000.00" y="1200.00" incLanes="F7F6_0 F7F6_1 G6F6_0 G6F6_1 F5F6_0 F5F6_1 E6F6_0 E6F6_1" intLanes=":F6_0_0 :F6_1_0 :F6_1_1 :F6_16_0 :F6_4_0 :F6_5_0 :F6_5_1 :F6_17_0 :F6_8_0 :F6_9_0 :F6_9_1 :F6_18_0 :F6_12_0 :F6_13_0 :F6_13_1 :F6_19_0" shape="993.60,1210.40 1006.40,1210.40 1006.84,1208.18 1007.40,1207.40 1008.18,1206.84 1009.18,1206.51 1010.40,1206.40 1010.40,1193.60 1008.18,1193.16 1007.40,1192.60 1006.84,1191.82 1006.51,1190.82 1006.40,1189.60 993.60,1189.60 993.16,1191.82 992.60,1192.60 991.82,1193.16 990.82,1193.49 989.60,1193.60 989.60,1206.40 991.82,1206.84 992.60,1207.40 993.16,1208.18 993.49,1209.18">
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
    <junction id="F7" type="traffic_light" x="1000.00" y="1400.00" incLanes="F8F7_0 F8F7_1 G7F7_0 G7F7_1 F6F7_0 F6F7_1 E7F7_0 E7F7_1" intLanes=":F7_0_0 :F7_1_0 :F7_1_1 :F7_16_0 :F7_4_0 :F7_5_0 :F7_5_1 :F7_17_0 :F7_8_0 :F7_9_0 :F7_9_1 :F7_18_0 :F7_12_0 :F7_13_0 :F7_13_1 :F7_19_0" shape="993.60,1410.40 1006.40,1410.40 1006.84,1408.18 1007.40,1407.40 1008.18,1406.84 1009.18,1406.51 1010.40,1406.40 1010.40,1393.60 1008.18,1393.16 1007.40,1392.60 1006.84,1391.82 1006.51,1390.82 1006.40,1389.60 993.60,1389.60 993.16,1391.82 992.60,1392.60 991.82,1393.16 990.82,1393.49 989.60,1393.60 989.60,1406.40 991.82,1406.84 992.60,1407.40 993.16,1408.18 993.49,1409.18">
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
    <junction id="F8" type="traffic_light" x="1000.00" y="1600.00" incLanes="F9F8_0 F9F8_1 G8F8_0 G8F8_1 F7F8_0 F7F8_1 E8F8_0 E8F8_1" intLanes=":F8_0_0 :F8_1_0 :F8_1_1 :F8_16_0 :F8_4_0 :F8_5_0 :F8_5_1 :F8_17_0 :F8_8_0 :F8_9_0 :F8_9_1 :F8_18_0 :F8_12_0 :F8_13_0 :F8_13_1 :F8_19_0" shape="993.60,1610.40 1006.40,1610.40 1006.84,1608.18 1007.40,1607.40 1008.18,1606.84 1009.18,1606.51 1010.40,1606.40 1010.40,1593.60 1008.18,1593.16 1007.40,1592.60 1006.84,1591.82 1006.51,1590.82 1006.40,1589.60 993.60,1589.60 993.16,1591.82 992.60,1592.60 991.82,1593.16 990.82,1593.49 989.60,1593.60 989.60,1606.40 991.82,1606.84 992.60,1607.40 993.16,1608.18 993.49,1609.18">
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
    <junction id="F9" type="traffic_light" x="1000.00" y="1800.00" incLanes="G9F9_0 G9F9_1 F8F9_0 F8F9_1 E9F9_0 E9F9_1" intLanes=":F9_0_0 :F9_0_1 :F9_9_0 :F9_3_0 :F9_3_1 :F9_5_0 :F9_6_0 :F9_7_0 :F9_7_1" shape="1010.40,1806.40 1010.40,1793.60 1008.18,1793.16 1007.40,1792.60 1006.84,1791.82 1006.51,1790.82 1006.40,1789.60 993.60,1789.60 993.16,1791.82 992.60,1792.60 991.82,1793.16 990.82,1793.49 989.60,1793.60 989.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="G0" type="traffic_light" x="1200.00" y="0.00" incLanes="G1G0_0 G1G0_1 H0G0_0 H0G0_1 F0G0_0 F0G0_1" intLanes=":G0_0_0 :G0_0_1 :G0_2_0 :G0_3_0 :G0_4_0 :G0_4_1 :G0_6_0 :G0_6_1 :G0_9_0" shape="1193.60,10.40 1206.40,10.40 1206.84,8.18 1207.40,7.40 1208.18,6.84 1209.18,6.51 1210.40,6.40 1210.40,-6.40 1189.60,-6.40 1189.60,6.40 1191.82,6.84 1192.60,7.40 1193.16,8.18 1193.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="G1" type="traffic_light" x="1200.00" y="200.00" incLanes="G2G1_0 G2G1_1 H1G1_0 H1G1_1 G0G1_0 G0G1_1 F1G1_0 F1G1_1" intLanes=":G1_0_0 :G1_1_0 :G1_1_1 :G1_16_0 :G1_4_0 :G1_5_0 :G1_5_1 :G1_17_0 :G1_8_0 :G1_9_0 :G1_9_1 :G1_18_0 :G1_12_0 :G1_13_0 :G1_13_1 :G1_19_0" shape="1193.60,210.40 1206.40,210.40 1206.84,208.18 1207.40,207.40 1208.18,206.84 1209.18,206.51 1210.40,206.40 1210.40,193.60 1208.18,193.16 1207.40,192.60 1206.84,191.82 1206.51,190.82 1206.40,189.60 1193.60,189.60 1193.16,191.82 1192.60,192.60 1191.82,193.16 1190.82,193.49 1189.60,193.60 1189.60,206.40 1191.82,206.84 1192.60,207.40 1193.16,208.18 1193.49,209.18">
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
    <junction id="G2" type="traffic_light" x="1200.00" y="400.00" incLanes="G3G2_0 G3G2_1 H2G2_0 H2G2_1 G1G2_0 G1G2_1 F2G2_0 F2G2_1" intLanes=":G2_0_0 :G2_1_0 :G2_1_1 :G2_16_0 :G2_4_0 :G2_5_0 :G2_5_1 :G2_17_0 :G2_8_0 :G2_9_0 :G2_9_1 :G2_18_0 :G2_12_0 :G2_13_0 :G2_13_1 :G2_19_0" shape="1193.60,410.40 1206.40,410.40 1206.84,408.18 1207.40,407.40 1208.18,406.84 1209.18,406.51 1210.40,406.40 1210.40,393.60 1208.18,393.16 1207.40,392.60 1206.84,391.82 1206.51,390.82 1206.40,389.60 1193.60,389.60 1193.16,391.82 1192.60,392.60 1191.82,393.16 1190.82,393.49 1189.60,393.60 1189.60,406.40 1191.82,406.84 1192.60,407.40 1193.16,408.18 1193.49,409.18">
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
    <junction id="G3" type="traffic_light" x="1200.00" y="600.00" incLanes="G4G3_0 G4G3_1 H3G3_0 H3G3_1 G2G3_0 G2G3_1 F3G3_0 F3G3_1" intLanes=":G3_0_0 :G3_1_0 :G3_1_1 :G3_16_0 :G3_4_0 :G3_5_0 :G3_5_1 :G3_17_0 :G3_8_0 :G3_9_0 :G3_9_1 :G3_18_0 :G3_12_0 :G3_13_0 :G3_13_1 :G3_19_0" shape="1193.60,610.40 1206.40,610.40 1206.84,608.18 1207.40,607.40 1208.18,606.84 1209.18,606.51 1210.40,606.40 1210.40,593.60 1208.18,593.16 1207.40,592.60 1206.84,591.82 1206.51,590.82 1206.40,589.60 1193.60,589.60 1193.16,591.82 1192.60,592.60 1191.82,593.16 1190.82,593.49 1189.60,593.60 1189.60,606.40 1191.82,606.84 1192.60,607.40 1193.16,608.18 1193.49,609.18">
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
    <junction id="G4" type="traffic_light" x="1200.00" y="800.00" incLanes="G5G4_0 G5G4_1 H4G4_0 H4G4_1 G3G4_0 G3G4_1 F4G4_0 F4G4_1" intLanes=":G4_0_0 :G4_1_0 :G4_1_1 :G4_16_0 :G4_4_0 :G4_5_0 :G4_5_1 :G4_17_0 :G4_8_0 :G4_9_0 :G4_9_1 :G4_18_0 :G4_12_0 :G4_13_0 :G4_13_1 :G4_19_0" shape="1193.60,810.40 1206.40,810.40 1206.84,808.18 1207.40,807.40 1208.18,806.84 1209.18,806.51 1210.40,806.40 1210.40,793.60 1208.18,793.16 1207.40,792.60 1206.84,791.82 1206.51,790.82 1206.40,789.60 1193.60,789.60 1193.16,791.82 1192.60,792.60 1191.82,793.16 1190.82,793.49 1189.60,793.60 1189.60,806.40 1191.82,806.84 1192.60,807.40 1193.16,808.18 1193.49,809.18">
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
    <junction id="G5" type="traffic_light" x="1200.00" y="1000.00" incLanes="G6G5_0 G6G5_1 H5G5_0 H5G5_1 G4G5_0 G4G5_1 F5G5_0 F5G5_1" intLanes=":G5_0_0 :G5_1_0 :G5_1_1 :G5_16_0 :G5_4_0 :G5_5_0 :G5_5_1 :G5_17_0 :G5_8_0 :G5_9_0 :G5_9_1 :G5_18_0 :G5_12_0 :G5_13_0 :G5_13_1 :G5_19_0" shape="1193.60,1010.40 1206.40,1010.40 1206.84,1008.18 1207.40,1007.40 1208.18,1006.84 1209.18,1006.51 1210.40,1006.40 1210.40,993.60 1208.18,993.16 1207.40,992.60 1206.84,991.82 1206.51,990.82 1206.40,989.60 1193.60,989.60 1193.16,991.82 1192.60,992.60 1191.82,993.16 1190.82,993.49 1189.60,993.60 1189.60,1006.40 1191.82,1006.84 1192.60,1007.40 1193.16,1008.18 1193.49,1009.18">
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
    <junction id="G6" type="traffic_light" x="1200.00" y="1200.00" incLanes="G7G6_0 G7G6_1 H6G6_0 H6G6_1 G5G6_0 G5G6_1 F6G6_0 F6G6_1" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_16_0 :G6_4_0 :G6_5_0 :G6_5_1 :G6_17_0 :G6_8_0 :G6_9_0 :G6_9_1 :G6_18_0 :G6_12_0 :G6_13_0 :G6_13_1 :G6_19_0" shape="1193.60,1210.40 1206.40,1210.40 1206.84,1208.18 1207.40,1207.40 1208.18,1206.84 1209.18,1206.51 1210.40,1206.40 1210.40,1193.60 1208.18,1193.16 1207.40,1192.60 1206.84,1191.82 1206.51,1190.82 1206.40,1189.60 1193.60,1189.60 1193.16,1191.82 1192.60,1192.60 1191.82,1193.16 1190.82,1193.49 1189.60,1193.60 1189.60,1206.40 1191.82,1206.84 1192.60,1207.40 1193.16,1208.18 1193.49,1209.18">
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
    <junction id="G7" type="traffic_light" x="1200.00" y="1400.00" incLanes="G8G7_0 G8G7_1 H7G7_0 H7G7_1 G6G7_0 G6G7_1 F7G7_0 F7G7_1" intLanes=":G7_0_0 :G7_1_0 :G7_1_1 :G7_16_0 :G7_4_0 :G7_5_0 :G7_5_1 :G7_17_0 :G7_8_0 :G7_9_0 :G7_9_1 :G7_18_0 :G7_12_0 :G7_13_0 :G7_13_1 :G7_19_0" shape="1193.60,1410.40 1206.40,1410.40 1206.84,1408.18 1207.40,1407.40 1208.18,1406.84 1209.18,1406.51 1210.40,1406.40 1210.40,1393.60 1208.18,1393.16 1207.40,1392.60 1206.84,1391.82 1206.51,1390.82 1206.40,1389.60 1193.60,1389.60 1193.16,1391.82 1192.60,1392.60 1191.82,1393.16 1190.82,1393.49 1189.60,1393.60 1189.60,1406.40 1191.82,1406.84 1192.60,1407.40 1193.16,1408.18 1193.49,1409.18">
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
    <junction id="G8" type="traffic_light" x="1200.00" y="1600.00" incLanes="G9G8_0 G9G8_1 H8G8_0 H8G8_1 G7G8_0 G7G8_1 F8G8_0 F8G8_1" intLanes=":G8_0_0 :G8_1_0 :G8_1_1 :G8_16_0 :G8_4_0 :G8_5_0 :G8_5_1 :G8_17_0 :G8_8_0 :G8_9_0 :G8_9_1 :G8_18_0 :G8_12_0 :G8_13_0 :G8_13_1 :G8_19_0" shape="1193.60,1610.40 1206.40,1610.40 1206.84,1608.18 1207.40,1607.40 1208.18,1606.84 1209.18,1606.51 1210.40,1606.40 1210.40,1593.60 1208.18,1593.16 1207.40,1592.60 1206.84,1591.82 1206.51,1590.82 1206.40,1589.60 1193.60,1589.60 1193.16,1591.82 1192.60,1592.60 1191.82,1593.16 1190.82,1593.49 1189.60,1593.60 1189.60,1606.40 1191.82,1606.84 1192.60,1607.40 1193.16,1608.18 1193.49,1609.18">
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
    <junction id="G9" type="traffic_light" x="1200.00" y="1800.00" incLanes="H9G9_0 H9G9_1 G8G9_0 G8G9_1 F9G9_0 F9G9_1" intLanes=":G9_0_0 :G9_0_1 :G9_9_0 :G9_3_0 :G9_3_1 :G9_5_0 :G9_6_0 :G9_7_0 :G9_7_1" shape="1210.40,1806.40 1210.40,1793.60 1208.18,1793.16 1207.40,1792.60 1206.84,1791.82 1206.51,1790.82 1206.40,1789.60 1193.60,1789.60 1193.16,1791.82 1192.60,1792.60 1191.82,1793.16 1190.82,1793.49 1189.60,1793.60 1189.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="H0" type="traffic_light" x="1400.00" y="0.00" incLanes="H1H0_0 H1H0_1 I0H0_0 I0H0_1 G0H0_0 G0H0_1" intLanes=":H0_0_0 :H0_0_1 :H0_2_0 :H0_3_0 :H0_4_0 :H0_4_1 :H0_6_0 :H0_6_1 :H0_9_0" shape="1393.60,10.40 1406.40,10.40 1406.84,8.18 1407.40,7.40 1408.18,6.84 1409.18,6.51 1410.40,6.40 1410.40,-6.40 1389.60,-6.40 1389.60,6.40 1391.82,6.84 1392.60,7.40 1393.16,8.18 1393.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="H1" type="traffic_light" x="1400.00" y="200.00" incLanes="H2H1_0 H2H1_1 I1H1_0 I1H1_1 H0H1_0 H0H1_1 G1H1_0 G1H1_1" intLanes=":H1_0_0 :H1_1_0 :H1_1_1 :H1_16_0 :H1_4_0 :H1_5_0 :H1_5_1 :H1_17_0 :H1_8_0 :H1_9_0 :H1_9_1 :H1_18_0 :H1_12_0 :H1_13_0 :H1_13_1 :H1_19_0" shape="1393.60,210.40 1406.40,210.40 1406.84,208.18 1407.40,207.40 1408.18,206.84 1409.18,206.51 1410.40,206.40 1410.40,193.60 1408.18,193.16 1407.40,192.60 1406.84,191.82 1406.51,190.82 1406.40,189.60 1393.60,189.60 1393.16,191.82 1392.60,192.60 1391.82,193.16 1390.82,193.49 1389.60,193.60 1389.60,206.40 1391.82,206.84 1392.60,207.40 1393.16,208.18 1393.49,209.18">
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
    <junction id="H2" type="traffic_light" x="1400.00" y="400.00" incLanes="H3H2_0 H3H2_1 I2H2_0 I2H2_1 H1H2_0 H1H2_1 G2H2_0 G2H2_1" intLanes=":H2_0_0 :H2_1_0 :H2_1_1 :H2_16_0 :H2_4_0 :H2_5_0 :H2_5_1 :H2_17_0 :H2_8_0 :H2_9_0 :H2_9_1 :H2_18_0 :H2_12_0 :H2_13_0 :H2_13_1 :H2_19_0" shape="1393.60,410.40 1406.40,410.40 1406.84,408.18 1407.40,407.40 1408.18,406.84 1409.18,406.51 1410.40,406.40 1410.40,393.60 1408.18,393.16 1407.40,392.60 1406.84,391.82 1406.51,390.82 1406.40,389.60 1393.60,389.60 1393.16,391.82 1392.60,392.60 1391.82,393.16 1390.82,393.49 1389.60,393.60 1389.60,406.40 1391.82,406.84 1392.60,407.40 1393.16,408.18 1393.49,409.18">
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
    <junction id="H3" type="traffic_light" x="1400.00" y="600.00" incLanes="H4H3_0 H4H3_1 I3H3_0 I3H3_1 H2H3_0 H2H3_1 G3H3_0 G3H3_1" intLanes=":H3_0_0 :H3_1_0 :H3_1_1 :H3_16_0 :H3_4_0 :H3_5_0 :H3_5_1 :H3_17_0 :H3_8_0 :H3_9_0 :H3_9_1 :H3_18_0 :H3_12_0 :H3_13_0 :H3_13_1 :H3_19_0" shape="1393.60,610.40 1406.40,610.40 1406.84,608.18 1407.40,607.40 1408.18,606.84 1409.18,606.51 1410.40,606.40 1410.40,593.60 1408.18,593.16 1407.40,592.60 1406.84,591.82 1406.51,590.82 1406.40,589.60 1393.60,589.60 1393.16,591.82 1392.60,592.60 1391.82,593.16 1390.82,593.49 1389.60,593.60 1389.60,606.40 1391.82,606.84 1392.60,607.40 1393.16,608.18 1393.49,609.18">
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
    <junction id="H4" type="traffic_light" x="1400.00" y="800.00" incLanes="H5H4_0 H5H4_1 I4H4_0 I4H4_1 H3H4_0 H3H4_1 G4H4_0 G4H4_1" intLanes=":H4_0_0 :H4_1_0 :H4_1_1 :H4_16_0 :H4_4_0 :H4_5_0 :H4_5_1 :H4_17_0 :H4_8_0 :H4_9_0 :H4_9_1 :H4_18_0 :H4_12_0 :H4_13_0 :H4_13_1 :H4_19_0" shape="1393.60,810.40 1406.40,810.40 1406.84,808.18 1407.40,807.40 1408.18,806.84 1409.18,806.51 1410.40,806.40 1410.40,793.60 1408.18,793.16 1407.40,792.60 1406.84,791.82 1406.51,790.82 1406.40,789.60 1393.60,789.60 1393.16,791.82 1392.60,792.60 1391.82,793.16 1390.82,793.49 1389.60,793.60 1389.60,806.40 1391.82,806.84 1392.60,807.40 1393.16,808.18 1393.49,809.18">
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
    <junction id="H5" type="traffic_light" x="1400.00" y="1000.00" incLanes="H6H5_0 H6H5_1 I5H5_0 I5H5_1 H4H5_0 H4H5_1 G5H5_0 G5H5_1" intLanes=":H5_0_0 :H5_1_0 :H5_1_1 :H5_16_0 :H5_4_0 :H5_5_0 :H5_5_1 :H5_17_0 :H5_8_0 :H5_9_0 :H5_9_1 :H5_18_0 :H5_12_0 :H5_13_0 :H5_13_1 :H5_19_0" shape="1393.60,1010.40 1406.40,1010.40 1406.84,1008.18 1407.40,1007.40 1408.18,1006.84 1409.18,1006.51 1410.40,1006.40 1410.40,993.60 1408.18,993.16 1407.40,992.60 1406.84,991.82 1406.51,990.82 1406.40,989.60 1393.60,989.60 1393.16,991.82 1392.60,992.60 1391.82,993.16 1390.82,993.49 1389.60,993.60 1389.60,1006.40 1391.82,1006.84 1392.60,1007.40 1393.16,1008.18 1393.49,1009.18">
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
    <junction id="H6" type="traffic_light" x="1400.00" y="1200.00" incLanes="H7H6_0 H7H6_1 I6H6_0 I6H6_1 H5H6_0 H5H6_1 G6H6_0 G6H6_1" intLanes=":H6_0_0 :H6_1_0 :H6_1_1 :H6_16_0 :H6_4_0 :H6_5_0 :H6_5_1 :H6_17_0 :H6_8_0 :H6_9_0 :H6_9_1 :H6_18_0 :H6_12_0 :H6_13_0 :H6_13_1 :H6_19_0" shape="1393.60,1210.40 1406.40,1210.40 1406.84,1208.18 1407.40,1207.40 1408.18,1206.84 1409.18,1206.51 1410.40,1206.40 1410.40,1193.60 1408.18,1193.16 1407.40,1192.60 1406.84,1191.82 1406.51,1190.82 1406.40,1189.60 1393.60,1189.60 1393.16,1191.82 1392.60,1192.60 1391.82,1193.16 1390.82,1193.49 1389.60,1193.60 1389.60,1206.40 1391.82,1206.84 1392.60,1207.40 1393.16,1208.18 1393.49,1209.18">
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
    <junction id="H7" type="traffic_light" x="1400.00" y="1400.00" incLanes="H8H7_0 H8H7_1 I7H7_0 I7H7_1 H6H7_0 H6H7_1 G7H7_0 G7H7_1" intLanes=":H7_0_0 :H7_1_0 :H7_1_1 :H7_16_0 :H7_4_0 :H7_5_0 :H7_5_1 :H7_17_0 :H7_8_0 :H7_9_0 :H7_9_1 :H7_18_0 :H7_12_0 :H7_13_0 :H7_13_1 :H7_19_0" shape="1393.60,1410.40 1406.40,1410.40 1406.84,1408.18 1407.40,1407.40 1408.18,1406.84 1409.18,1406.51 1410.40,1406.40 1410.40,1393.60 1408.18,1393.16 1407.40,1392.60 1406.84,1391.82 1406.51,1390.82 1406.40,1389.60 1393.60,1389.60 1393.16,1391.82 1392.60,1392.60 1391.82,1393.16 1390.82,1393.49 1389.60,1393.60 1389.60,1406.40 1391.82,1406.84 1392.60,1407.40 1393.16,1408.18 1393.49,1409.18">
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
    <junction id="H8" type="traffic_light" x="1400.00" y="1600.00" incLanes="H9H8_0 H9H8_1 I8H8_0 I8H8_1 H7H8_0 H7H8_1 G8H8_0 G8H8_1" intLanes=":H8_0_0 :H8_1_0 :H8_1_1 :H8_16_0 :H8_4_0 :H8_5_0 :H8_5_1 :H8_17_0 :H8_8_0 :H8_9_0 :H8_9_1 :H8_18_0 :H8_12_0 :H8_13_0 :H8_13_1 :H8_19_0" shape="1393.60,1610.40 1406.40,1610.40 1406.84,1608.18 1407.40,1607.40 1408.18,1606.84 1409.18,1606.51 1410.40,1606.40 1410.40,1593.60 1408.18,1593.16 1407.40,1592.60 1406.84,1591.82 1406.51,1590.82 1406.40,1589.60 1393.60,1589.60 1393.16,1591.82 1392.60,1592.60 1391.82,1593.16 1390.82,1593.49 1389.60,1593.60 1389.60,1606.40 1391.82,1606.84 1392.60,1607.40 1393.16,1608.18 1393.49,1609.18">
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
    <junction id="H9" type="traffic_light" x="1400.00" y="1800.00" incLanes="I9H9_0 I9H9_1 H8H9_0 H8H9_1 G9H9_0 G9H9_1" intLanes=":H9_0_0 :H9_0_1 :H9_9_0 :H9_3_0 :H9_3_1 :H9_5_0 :H9_6_0 :H9_7_0 :H9_7_1" shape="1410.40,1806.40 1410.40,1793.60 1408.18,1793.16 1407.40,1792.60 1406.84,1791.82 1406.51,1790.82 1406.40,1789.60 1393.60,1789.60 1393.16,1791.82 1392.60,1792.60 1391.82,1793.16 1390.82,1793.49 1389.60,1793.60 1389.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="I0" type="traffic_light" x="1600.00" y="0.00" incLanes="I1I0_0 I1I0_1 J0I0_0 J0I0_1 H0I0_0 H0I0_1" intLanes=":I0_0_0 :I0_0_1 :I0_2_0 :I0_3_0 :I0_4_0 :I0_4_1 :I0_6_0 :I0_6_1 :I0_9_0" shape="1593.60,10.40 1606.40,10.40 1606.84,8.18 1607.40,7.40 1608.18,6.84 1609.18,6.51 1610.40,6.40 1610.40,-6.40 1589.60,-6.40 1589.60,6.40 1591.82,6.84 1592.60,7.40 1593.16,8.18 1593.49,9.18">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="I1" type="traffic_light" x="1600.00" y="200.00" incLanes="I2I1_0 I2I1_1 J1I1_0 J1I1_1 I0I1_0 I0I1_1 H1I1_0 H1I1_1" intLanes=":I1_0_0 :I1_1_0 :I1_1_1 :I1_16_0 :I1_4_0 :I1_5_0 :I1_5_1 :I1_17_0 :I1_8_0 :I1_9_0 :I1_9_1 :I1_18_0 :I1_12_0 :I1_13_0 :I1_13_1 :I1_19_0" shape="1593.60,210.40 1606.40,210.40 1606.84,208.18 1607.40,207.40 1608.18,206.84 1609.18,206.51 1610.40,206.40 1610.40,193.60 1608.18,193.16 1607.40,192.60 1606.84,191.82 1606.51,190.82 1606.40,189.60 1593.60,189.60 1593.16,191.82 1592.60,192.60 1591.82,193.16 1590.82,193.49 1589.60,193.60 1589.60,206.40 1591.82,206.84 1592.60,207.40 1593.16,208.18 1593.49,209.18">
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
    <junction id="I2" type="traffic_light" x="1600.00" y="400.00" incLanes="I3I2_0 I3I2_1 J2I2_0 J2I2_1 I1I2_0 I1I2_1 H2I2_0 H2I2_1" intLanes=":I2_0_0 :I2_1_0 :I2_1_1 :I2_16_0 :I2_4_0 :I2_5_0 :I2_5_1 :I2_17_0 :I2_8_0 :I2_9_0 :I2_9_1 :I2_18_0 :I2_12_0 :I2_13_0 :I2_13_1 :I2_19_0" shape="1593.60,410.40 1606.40,410.40 1606.84,408.18 1607.40,407.40 1608.18,406.84 1609.18,406.51 1610.40,406.40 1610.40,393.60 1608.18,393.16 1607.40,392.60 1606.84,391.82 1606.51,390.82 1606.40,389.60 1593.60,389.60 1593.16,391.82 1592.60,392.60 1591.82,393.16 1590.82,393.49 1589.60,393.60 1589.60,406.40 1591.82,406.84 1592.60,407.40 1593.16,408.18 1593.49,409.18">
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
    <junction id="I3" type="traffic_light" x="1600.00" y="600.00" incLanes="I4I3_0 I4I3_1 J3I3_0 J3I3_1 I2I3_0 I2I3_1 H3I3_0 H3I3_1" intLanes=":I3_0_0 :I3_1_0 :I3_1_1 :I3_16_0 :I3_4_0 :I3_5_0 :I3_5_1 :I3_17_0 :I3_8_0 :I3_9_0 :I3_9_1 :I3_18_0 :I3_12_0 :I3_13_0 :I3_13_1 :I3_19_0" shape="1593.60,610.40 1606.40,610.40 1606.84,608.18 1607.40,607.40 1608.18,606.84 1609.18,606.51 1610.40,606.40 1610.40,593.60 1608.18,593.16 1607.40,592.60 1606.84,591.82 1606.51,590.82 1606.40,589.60 1593.60,589.60 1593.16,591.82 1592.60,592.60 1591.82,593.16 1590.82,593.49 1589.60,593.60 1589.60,606.40 1591.82,606.84 1592.60,607.40 1593.16,608.18 1593.49,609.18">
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
    <junction id="I4" type="traffic_light" x="1600.00" y="800.00" incLanes="I5I4_0 I5I4_1 J4I4_0 J4I4_1 I3I4_0 I3I4_1 H4I4_0 H4I4_1" intLanes=":I4_0_0 :I4_1_0 :I4_1_1 :I4_16_0 :I4_4_0 :I4_5_0 :I4_5_1 :I4_17_0 :I4_8_0 :I4_9_0 :I4_9_1 :I4_18_0 :I4_12_0 :I4_13_0 :I4_13_1 :I4_19_0" shape="1593.60,810.40 1606.40,810.40 1606.84,808.18 1607.40,807.40 1608.18,806.84 1609.18,806.51 1610.40,806.40 1610.40,793.60 1608.18,793.16 1607.40,792.60 1606.84,791.82 1606.51,790.82 1606.40,789.60 1593.60,789.60 1593.16,791.82 1592.60,792.60 1591.82,793.16 1590.82,793.49 1589.60,793.60 1589.60,806.40 1591.82,806.84 1592.60,807.40 1593.16,808.18 1593.49,809.18">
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
    <junction id="I5" type="traffic_light" x="1600.00" y="1000.00" incLanes="I6I5_0 I6I5_1 J5I5_0 J5I5_1 I4I5_0 I4I5_1 H5I5_0 H5I5_1" intLanes=":I5_0_0 :I5_1_0 :I5_1_1 :I5_16_0 :I5_4_0 :I5_5_0 :I5_5_1 :I5_17_0 :I5_8_0 :I5_9_0 :I5_9_1 :I5_18_0 :I5_12_0 :I5_13_0 :I5_13_1 :I5_19_0" shape="1593.60,1010.40 1606.40,1010.40 1606.84,1008.18 1607.40,1007.40 1608.18,1006.84 1609.18,1006.51 1610.40,1006.40 1610.40,993.60 1608.18,993.16 1607.40,992.60 1606.84,991.82 1606.51,990.82 1606.40,989.60 1593.60,989.60 1593.16,991.82 1592.60,992.60 1591.82,993.16 1590.82,993.49 1589.60,993.60 1589.60,1006.40 1591.82,1006.84 1592.60,1007.40 1593.16,1008.18 1593.49,1009.18">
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
    <junction id="I6" type="traffic_light" x="1600.00" y="1200.00" incLanes="I7I6_0 I7I6_1 J6I6_0 J6I6_1 I5I6_0 I5I6_1 H6I6_0 H6I6_1" intLanes=":I6_0_0 :I6_1_0 :I6_1_1 :I6_16_0 :I6_4_0 :I6_5_0 :I6_5_1 :I6_17_0 :I6_8_0 :I6_9_0 :I6_9_1 :I6_18_0 :I6_12_0 :I6_13_0 :I6_13_1 :I6_19_0" shape="1593.60,1210.40 1606.40,1210.40 1606.84,1208.18 1607.40,1207.40 1608.18,1206.84 1609.18,1206.51 1610.40,1206.40 1610.40,1193.60 1608.18,1193.16 1607.40,1192.60 1606.84,1191.82 1606.51,1190.82 1606.40,1189.60 1593.60,1189.60 1593.16,1191.82 1592.60,1192.60 1591.82,1193.16 1590.82,1193.49 1589.60,1193.60 1589.60,1206.40 1591.82,1206.84 1592.60,1207.40 1593.16,1208.18 1593.49,1209.18">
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
    <junction id="I7" type="traffic_light" x="1600.00" y="1400.00" incLanes="I8I7_0 I8I7_1 J7I7_0 J7I7_1 I6I7_0 I6I7_1 H7I7_0 H7I7_1" intLanes=":I7_0_0 :I7_1_0 :I7_1_1 :I7_16_0 :I7_4_0 :I7_5_0 :I7_5_1 :I7_17_0 :I7_8_0 :I7_9_0 :I7_9_1 :I7_18_0 :I7_12_0 :I7_13_0 :I7_13_1 :I7_19_0" shape="1593.60,1410.40 1606.40,1410.40 1606.84,1408.18 1607.40,1407.40 1608.18,1406.84 1609.18,1406.51 1610.40,1406.40 1610.40,1393.60 1608.18,1393.16 1607.40,1392.60 1606.84,1391.82 1606.51,1390.82 1606.40,1389.60 1593.60,1389.60 1593.16,1391.82 1592.60,1392.60 1591.82,1393.16 1590.82,1393.49 1589.60,1393.60 1589.60,1406.40 1591.82,1406.84 1592.60,1407.40 1593.16,1408.18 1593.49,1409.18">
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
    <junction id="I8" type="traffic_light" x="1600.00" y="1600.00" incLanes="I9I8_0 I9I8_1 J8I8_0 J8I8_1 I7I8_0 I7I8_1 H8I8_0 H8I8_1" intLanes=":I8_0_0 :I8_1_0 :I8_1_1 :I8_16_0 :I8_4_0 :I8_5_0 :I8_5_1 :I8_17_0 :I8_8_0 :I8_9_0 :I8_9_1 :I8_18_0 :I8_12_0 :I8_13_0 :I8_13_1 :I8_19_0" shape="1593.60,1610.40 1606.40,1610.40 1606.84,1608.18 1607.40,1607.40 1608.18,1606.84 1609.18,1606.51 1610.40,1606.40 1610.40,1593.60 1608.18,1593.16 1607.40,1592.60 1606.84,1591.82 1606.51,1590.82 1606.40,1589.60 1593.60,1589.60 1593.16,1591.82 1592.60,1592.60 1591.82,1593.16 1590.82,1593.49 1589.60,1593.60 1589.60,1606.40 1591.82,1606.84 1592.60,1607.40 1593.16,1608.18 1593.49,1609.18">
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
    <junction id="I9" type="traffic_light" x="1600.00" y="1800.00" incLanes="J9I9_0 J9I9_1 I8I9_0 I8I9_1 H9I9_0 H9I9_1" intLanes=":I9_0_0 :I9_0_1 :I9_9_0 :I9_3_0 :I9_3_1 :I9_5_0 :I9_6_0 :I9_7_0 :I9_7_1" shape="1610.40,1806.40 1610.40,1793.60 1608.18,1793.16 1607.40,1792.60 1606.84,1791.82 1606.51,1790.82 1606.40,1789.60 1593.60,1789.60 1593.16,1791.82 1592.60,1792.60 1591.82,1793.16 1590.82,1793.49 1589.60,1793.60 1589.60,1806.40">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="J0" type="traffic_light" x="1800.00" y="0.00" incLanes="J1J0_0 J1J0_1 I0J0_0 I0J0_1" intLanes=":J0_0_0 :J0_0_1 :J0_2_0 :J0_2_1" shape="1793.60,6.40 1806.40,6.40 1806.04,2.49 1804.98,-0.71 1803.20,-3.20 1800.71,-4.98 1797.51,-6.04 1793.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J1" type="traffic_light" x="1800.00" y="200.00" incLanes="J2J1_0 J2J1_1 J0J1_0 J0J1_1 I1J1_0 I1J1_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_3_0 :J1_3_1 :J1_9_0 :J1_6_0 :J1_6_1 :J1_8_0" shape="1793.60,210.40 1806.40,210.40 1806.40,189.60 1793.60,189.60 1793.16,191.82 1792.60,192.60 1791.82,193.16 1790.82,193.49 1789.60,193.60 1789.60,206.40 1791.82,206.84 1792.60,207.40 1793.16,208.18 1793.49,209.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="1800.00" y="400.00" incLanes="J3J2_0 J3J2_1 J1J2_0 J1J2_1 I2J2_0 I2J2_1" intLanes=":J2_0_0 :J2_1_0 :J2_1_1 :J2_3_0 :J2_3_1 :J2_9_0 :J2_6_0 :J2_6_1 :J2_8_0" shape="1793.60,410.40 1806.40,410.40 1806.40,389.60 1793.60,389.60 1793.16,391.82 1792.60,392.60 1791.82,393.16 1790.82,393.49 1789.60,393.60 1789.60,406.40 1791.82,406.84 1792.60,407.40 1793.16,408.18 1793.49,409.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J3" type="traffic_light" x="1800.00" y="600.00" incLanes="J4J3_0 J4J3_1 J2J3_0 J2J3_1 I3J3_0 I3J3_1" intLanes=":J3_0_0 :J3_1_0 :J3_1_1 :J3_3_0 :J3_3_1 :J3_9_0 :J3_6_0 :J3_6_1 :J3_8_0" shape="1793.60,610.40 1806.40,610.40 1806.40,589.60 1793.60,589.60 1793.16,591.82 1792.60,592.60 1791.82,593.16 1790.82,593.49 1789.60,593.60 1789.60,606.40 1791.82,606.84 1792.60,607.40 1793.16,608.18 1793.49,609.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J4" type="traffic_light" x="1800.00" y="800.00" incLanes="J5J4_0 J5J4_1 J3J4_0 J3J4_1 I4J4_0 I4J4_1" intLanes=":J4_0_0 :J4_1_0 :J4_1_1 :J4_3_0 :J4_3_1 :J4_9_0 :J4_6_0 :J4_6_1 :J4_8_0" shape="1793.60,810.40 1806.40,810.40 1806.40,789.60 1793.60,789.60 1793.16,791.82 1792.60,792.60 1791.82,793.16 1790.82,793.49 1789.60,793.60 1789.60,806.40 1791.82,806.84 1792.60,807.40 1793.16,808.18 1793.49,809.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J5" type="traffic_light" x="1800.00" y="1000.00" incLanes="J6J5_0 J6J5_1 J4J5_0 J4J5_1 I5J5_0 I5J5_1" intLanes=":J5_0_0 :J5_1_0 :J5_1_1 :J5_3_0 :J5_3_1 :J5_9_0 :J5_6_0 :J5_6_1 :J5_8_0" shape="1793.60,1010.40 1806.40,1010.40 1806.40,989.60 1793.60,989.60 1793.16,991.82 1792.60,992.60 1791.82,993.16 1790.82,993.49 1789.60,993.60 1789.60,1006.40 1791.82,1006.84 1792.60,1007.40 1793.16,1008.18 1793.49,1009.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J6" type="traffic_light" x="1800.00" y="1200.00" incLanes="J7J6_0 J7J6_1 J5J6_0 J5J6_1 I6J6_0 I6J6_1" intLanes=":J6_0_0 :J6_1_0 :J6_1_1 :J6_3_0 :J6_3_1 :J6_9_0 :J6_6_0 :J6_6_1 :J6_8_0" shape="1793.60,1210.40 1806.40,1210.40 1806.40,1189.60 1793.60,1189.60 1793.16,1191.82 1792.60,1192.60 1791.82,1193.16 1790.82,1193.49 1789.60,1193.60 1789.60,1206.40 1791.82,1206.84 1792.60,1207.40 1793.16,1208.18 1793.49,1209.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J7" type="traffic_light" x="1800.00" y="1400.00" incLanes="J8J7_0 J8J7_1 J6J7_0 J6J7_1 I7J7_0 I7J7_1" intLanes=":J7_0_0 :J7_1_0 :J7_1_1 :J7_3_0 :J7_3_1 :J7_9_0 :J7_6_0 :J7_6_1 :J7_8_0" shape="1793.60,1410.40 1806.40,1410.40 1806.40,1389.60 1793.60,1389.60 1793.16,1391.82 1792.60,1392.60 1791.82,1393.16 1790.82,1393.49 1789.60,1393.60 1789.60,1406.40 1791.82,1406.84 1792.60,1407.40 1793.16,1408.18 1793.49,1409.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J8" type="traffic_light" x="1800.00" y="1600.00" incLanes="J9J8_0 J9J8_1 J7J8_0 J7J8_1 I8J8_0 I8J8_1" intLanes=":J8_0_0 :J8_1_0 :J8_1_1 :J8_3_0 :J8_3_1 :J8_9_0 :J8_6_0 :J8_6_1 :J8_8_0" shape="1793.60,1610.40 1806.40,1610.40 1806.40,1589.60 1793.60,1589.60 1793.16,1591.82 1792.60,1592.60 1791.82,1593.16 1790.82,1593.49 1789.60,1593.60 1789.60,1606.40 1791.82,1606.84 1792.60,1607.40 1793.16,1608.18 1793.49,1609.18">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="J9" type="traffic_light" x="1800.00" y="1800.00" incLanes="J8J9_0 J8J9_1 I9J9_0 I9J9_1" intLanes=":J9_0_0 :J9_0_1 :J9_2_0 :J9_2_1" shape="1806.40,1793.60 1793.60,1793.60 1793.60,1806.40 1797.51,1806.04 1800.71,1804.98 1803.20,1803.20 1804.98,1800.71 1806.04,1797.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id=":A1_9_0" type="internal" x="-0.89" y="205.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_7_0 :A1_7_1"/>
    <junction id=":A2_9_0" type="internal" x="-0.89" y="405.44" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_7_0 :A2_7_1"/>
    <junction id=":A3_9_0" type="internal" x="-0.89" y="605.44" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_5_0 :A3_7_0 :A3_7_1"/>
    <junction id=":A4_9_0" type="internal" x="-0.89" y="805.44" incLanes=":A4_2_0 A3A4_0 A3A4_1" intLanes=":A4_5_0 :A4_7_0 :A4_7_1"/>
    <junction id=":A5_9_0" type="internal" x="-0.89" y="1005.44" incLanes=":A5_2_0 A4A5_0 A4A5_1" intLanes=":A5_5_0 :A5_7_0 :A5_7_1"/>
    <junction id=":A6_9_0" type="internal" x="-0.89" y="1205.44" incLanes=":A6_2_0 A5A6_0 A5A6_1" intLanes=":A6_5_0 :A6_7_0 :A6_7_1"/>
    <junction id=":A7_9_0" type="internal" x="-0.89" y="1405.44" incLanes=":A7_2_0 A6A7_0 A6A7_1" intLanes=":A7_5_0 :A7_7_0 :A7_7_1"/>
    <junction id=":A8_9_0" type="internal" x="-0.89" y="1605.44" incLanes=":A8_2_0 A7A8_0 A7A8_1" intLanes=":A8_5_0 :A8_7_0 :A8_7_1"/>
    <junction id=":B0_9_0" type="internal" x="194.56" y="-0.89" incLanes=":B0_8_0 C0B0_0 C0B0_1" intLanes=":B0_2_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B1_16_0" type="internal" x="199.11" y="205.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="205.44" y="200.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="200.89" y="194.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="194.56" y="199.11" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="199.11" y="405.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="205.44" y="400.89" incLanes=":B2_7_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="200.89" y="394.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="194.56" y="399.11" incLanes=":B2_15_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="199.11" y="605.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="205.44" y="600.89" incLanes=":B3_7_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="200.89" y="594.56" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="194.56" y="599.11" incLanes=":B3_15_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0"/>
    <junction id=":B4_16_0" type="internal" x="199.11" y="805.44" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_17_0" type="internal" x="205.44" y="800.89" incLanes=":B4_7_0 A4B4_0 A4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_12_0 :B4_13_0 :B4_13_1"/>
    <junction id=":B4_18_0" type="internal" x="200.89" y="794.56" incLanes=":B4_11_0 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_19_0" type="internal" x="194.56" y="799.11" incLanes=":B4_15_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_9_1 :B4_11_0"/>
    <junction id=":B5_16_0" type="internal" x="199.11" y="1005.44" incLanes=":B5_3_0 B4B5_0 B4B5_1" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_17_0" type="internal" x="205.44" y="1000.89" incLanes=":B5_7_0 A5B5_0 A5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_9_0 :B5_9_1 :B5_11_0 :B5_12_0 :B5_13_0 :B5_13_1"/>
    <junction id=":B5_18_0" type="internal" x="200.89" y="994.56" incLanes=":B5_11_0 B6B5_0 B6B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_5_0 :B5_5_1 :B5_7_0 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_19_0" type="internal" x="194.56" y="999.11" incLanes=":B5_15_0 C5B5_0 C5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_9_0 :B5_9_1 :B5_11_0"/>
    <junction id=":B6_16_0" type="internal" x="199.11" y="1205.44" incLanes=":B6_3_0 B5B6_0 B5B6_1" intLanes=":B6_5_0 :B6_5_1 :B6_7_0 :B6_8_0 :B6_9_0 :B6_9_1 :B6_13_0 :B6_13_1 :B6_15_0"/>
    <junction id=":B6_17_0" type="internal" x="205.44" y="1200.89" incLanes=":B6_7_0 A6B6_0 A6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_9_0 :B6_9_1 :B6_11_0 :B6_12_0 :B6_13_0 :B6_13_1"/>
    <junction id=":B6_18_0" type="internal" x="200.89" y="1194.56" incLanes=":B6_11_0 B7B6_0 B7B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_5_0 :B6_5_1 :B6_7_0 :B6_13_0 :B6_13_1 :B6_15_0"/>
    <junction id=":B6_19_0" type="internal" x="194.56" y="1199.11" incLanes=":B6_15_0 C6B6_0 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_9_0 :B6_9_1 :B6_11_0"/>
    <junction id=":B7_16_0" type="internal" x="199.11" y="1405.44" incLanes=":B7_3_0 B6B7_0 B6B7_1" intLanes=":B7_5_0 :B7_5_1 :B7_7_0 :B7_8_0 :B7_9_0 :B7_9_1 :B7_13_0 :B7_13_1 :B7_15_0"/>
    <junction id=":B7_17_0" type="internal" x="205.44" y="1400.89" incLanes=":B7_7_0 A7B7_0 A7B7_1" intLanes=":B7_1_0 :B7_1_1 :B7_3_0 :B7_9_0 :B7_9_1 :B7_11_0 :B7_12_0 :B7_13_0 :B7_13_1"/>
    <junction id=":B7_18_0" type="internal" x="200.89" y="1394.56" incLanes=":B7_11_0 B8B7_0 B8B7_1" intLanes=":B7_0_0 :B7_1_0 :B7_1_1 :B7_5_0 :B7_5_1 :B7_7_0 :B7_13_0 :B7_13_1 :B7_15_0"/>
    <junction id=":B7_19_0" type="internal" x="194.56" y="1399.11" incLanes=":B7_15_0 C7B7_0 C7B7_1" intLanes=":B7_1_0 :B7_1_1 :B7_3_0 :B7_4_0 :B7_5_0 :B7_5_1 :B7_9_0 :B7_9_1 :B7_11_0"/>
    <junction id=":B8_16_0" type="internal" x="199.11" y="1605.44" incLanes=":B8_3_0 B7B8_0 B7B8_1" intLanes=":B8_5_0 :B8_5_1 :B8_7_0 :B8_8_0 :B8_9_0 :B8_9_1 :B8_13_0 :B8_13_1 :B8_15_0"/>
    <junction id=":B8_17_0" type="internal" x="205.44" y="1600.89" incLanes=":B8_7_0 A8B8_0 A8B8_1" intLanes=":B8_1_0 :B8_1_1 :B8_3_0 :B8_9_0 :B8_9_1 :B8_11_0 :B8_12_0 :B8_13_0 :B8_13_1"/>
    <junction id=":B8_18_0" type="internal" x="200.89" y="1594.56" incLanes=":B8_11_0 B9B8_0 B9B8_1" intLanes=":B8_0_0 :B8_1_0 :B8_1_1 :B8_5_0 :B8_5_1 :B8_7_0 :B8_13_0 :B8_13_1 :B8_15_0"/>
    <junction id=":B8_19_0" type="internal" x="194.56" y="1599.11" incLanes=":B8_15_0 C8B8_0 C8B8_1" intLanes=":B8_1_0 :B8_1_1 :B8_3_0 :B8_4_0 :B8_5_0 :B8_5_1 :B8_9_0 :B8_9_1 :B8_11_0"/>
    <junction id=":B9_9_0" type="internal" x="205.44" y="1800.89" incLanes=":B9_2_0 A9B9_0 A9B9_1" intLanes=":B9_5_0 :B9_7_0 :B9_7_1"/>
    <junction id=":C0_9_0" type="internal" x="394.56" y="-0.89" incLanes=":C0_8_0 D0C0_0 D0C0_1" intLanes=":C0_2_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C1_16_0" type="internal" x="399.11" y="205.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="405.44" y="200.89" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="400.89" y="194.56" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="394.56" y="199.11" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="399.11" y="405.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="405.44" y="400.89" incLanes=":C2_7_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="400.89" y="394.56" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="394.56" y="399.11" incLanes=":C2_15_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="399.11" y="605.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="405.44" y="600.89" incLanes=":C3_7_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="400.89" y="594.56" incLanes=":C3_11_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="394.56" y="599.11" incLanes=":C3_15_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0"/>
    <junction id=":C4_16_0" type="internal" x="399.11" y="805.44" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_17_0" type="internal" x="405.44" y="800.89" incLanes=":C4_7_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_12_0 :C4_13_0 :C4_13_1"/>
    <junction id=":C4_18_0" type="internal" x="400.89" y="794.56" incLanes=":C4_11_0 C5C4_0 C5C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_19_0" type="internal" x="394.56" y="799.11" incLanes=":C4_15_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_9_1 :C4_11_0"/>
    <junction id=":C5_16_0" type="internal" x="399.11" y="1005.44" incLanes=":C5_3_0 C4C5_0 C4C5_1" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_17_0" type="internal" x="405.44" y="1000.89" incLanes=":C5_7_0 B5C5_0 B5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_9_0 :C5_9_1 :C5_11_0 :C5_12_0 :C5_13_0 :C5_13_1"/>
    <junction id=":C5_18_0" type="internal" x="400.89" y="994.56" incLanes=":C5_11_0 C6C5_0 C6C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_5_0 :C5_5_1 :C5_7_0 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_19_0" type="internal" x="394.56" y="999.11" incLanes=":C5_15_0 D5C5_0 D5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_9_0 :C5_9_1 :C5_11_0"/>
    <junction id=":C6_16_0" type="internal" x="399.11" y="1205.44" incLanes=":C6_3_0 C5C6_0 C5C6_1" intLanes=":C6_5_0 :C6_5_1 :C6_7_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_13_0 :C6_13_1 :C6_15_0"/>
    <junction id=":C6_17_0" type="internal" x="405.44" y="1200.89" incLanes=":C6_7_0 B6C6_0 B6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_9_0 :C6_9_1 :C6_11_0 :C6_12_0 :C6_13_0 :C6_13_1"/>
    <junction id=":C6_18_0" type="internal" x="400.89" y="1194.56" incLanes=":C6_11_0 C7C6_0 C7C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_5_0 :C6_5_1 :C6_7_0 :C6_13_0 :C6_13_1 :C6_15_0"/>
    <junction id=":C6_19_0" type="internal" x="394.56" y="1199.11" incLanes=":C6_15_0 D6C6_0 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_9_0 :C6_9_1 :C6_11_0"/>
    <junction id=":C7_16_0" type="internal" x="399.11" y="1405.44" incLanes=":C7_3_0 C6C7_0 C6C7_1" intLanes=":C7_5_0 :C7_5_1 :C7_7_0 :C7_8_0 :C7_9_0 :C7_9_1 :C7_13_0 :C7_13_1 :C7_15_0"/>
    <junction id=":C7_17_0" type="internal" x="405.44" y="1400.89" incLanes=":C7_7_0 B7C7_0 B7C7_1" intLanes=":C7_1_0 :C7_1_1 :C7_3_0 :C7_9_0 :C7_9_1 :C7_11_0 :C7_12_0 :C7_13_0 :C7_13_1"/>
    <junction id=":C7_18_0" type="internal" x="400.89" y="1394.56" incLanes=":C7_11_0 C8C7_0 C8C7_1" intLanes=":C7_0_0 :C7_1_0 :C7_1_1 :C7_5_0 :C7_5_1 :C7_7_0 :C7_13_0 :C7_13_1 :C7_15_0"/>
    <junction id=":C7_19_0" type="internal" x="394.56" y="1399.11" incLanes=":C7_15_0 D7C7_0 D7C7_1" intLanes=":C7_1_0 :C7_1_1 :C7_3_0 :C7_4_0 :C7_5_0 :C7_5_1 :C7_9_0 :C7_9_1 :C7_11_0"/>
    <junction id=":C8_16_0" type="internal" x="399.11" y="1605.44" incLanes=":C8_3_0 C7C8_0 C7C8_1" intLanes=":C8_5_0 :C8_5_1 :C8_7_0 :C8_8_0 :C8_9_0 :C8_9_1 :C8_13_0 :C8_13_1 :C8_15_0"/>
    <junction id=":C8_17_0" type="internal" x="405.44" y="1600.89" incLanes=":C8_7_0 B8C8_0 B8C8_1" intLanes=":C8_1_0 :C8_1_1 :C8_3_0 :C8_9_0 :C8_9_1 :C8_11_0 :C8_12_0 :C8_13_0 :C8_13_1"/>
    <junction id=":C8_18_0" type="internal" x="400.89" y="1594.56" incLanes=":C8_11_0 C9C8_0 C9C8_1" intLanes=":C8_0_0 :C8_1_0 :C8_1_1 :C8_5_0 :C8_5_1 :C8_7_0 :C8_13_0 :C8_13_1 :C8_15_0"/>
    <junction id=":C8_19_0" type="internal" x="394.56" y="1599.11" incLanes=":C8_15_0 D8C8_0 D8C8_1" intLanes=":C8_1_0 :C8_1_1 :C8_3_0 :C8_4_0 :C8_5_0 :C8_5_1 :C8_9_0 :C8_9_1 :C8_11_0"/>
    <junction id=":C9_9_0" type="internal" x="405.44" y="1800.89" incLanes=":C9_2_0 B9C9_0 B9C9_1" intLanes=":C9_5_0 :C9_7_0 :C9_7_1"/>
    <junction id=":D0_9_0" type="internal" x="594.56" y="-0.89" incLanes=":D0_8_0 E0D0_0 E0D0_1" intLanes=":D0_2_0 :D0_4_0 :D0_4_1"/>
    <junction id=":D1_16_0" type="internal" x="599.11" y="205.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="605.44" y="200.89" incLanes=":D1_7_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="600.89" y="194.56" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="594.56" y="199.11" incLanes=":D1_15_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="599.11" y="405.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="605.44" y="400.89" incLanes=":D2_7_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1"/>
    <junction id=":D2_18_0" type="internal" x="600.89" y="394.56" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_19_0" type="internal" x="594.56" y="399.11" incLanes=":D2_15_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0"/>
    <junction id=":D3_16_0" type="internal" x="599.11" y="605.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="605.44" y="600.89" incLanes=":D3_7_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1"/>
    <junction id=":D3_18_0" type="internal" x="600.89" y="594.56" incLanes=":D3_11_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_19_0" type="internal" x="594.56" y="599.11" incLanes=":D3_15_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0"/>
    <junction id=":D4_16_0" type="internal" x="599.11" y="805.44" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_17_0" type="internal" x="605.44" y="800.89" incLanes=":D4_7_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1"/>
    <junction id=":D4_18_0" type="internal" x="600.89" y="794.56" incLanes=":D4_11_0 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_19_0" type="internal" x="594.56" y="799.11" incLanes=":D4_15_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0"/>
    <junction id=":D5_16_0" type="internal" x="599.11" y="1005.44" incLanes=":D5_3_0 D4D5_0 D4D5_1" intLanes=":D5_5_0 :D5_5_1 :D5_7_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_13_0 :D5_13_1 :D5_15_0"/>
    <junction id=":D5_17_0" type="internal" x="605.44" y="1000.89" incLanes=":D5_7_0 C5D5_0 C5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_9_0 :D5_9_1 :D5_11_0 :D5_12_0 :D5_13_0 :D5_13_1"/>
    <junction id=":D5_18_0" type="internal" x="600.89" y="994.56" incLanes=":D5_11_0 D6D5_0 D6D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_5_0 :D5_5_1 :D5_7_0 :D5_13_0 :D5_13_1 :D5_15_0"/>
    <junction id=":D5_19_0" type="internal" x="594.56" y="999.11" incLanes=":D5_15_0 E5D5_0 E5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_9_0 :D5_9_1 :D5_11_0"/>
    <junction id=":D6_16_0" type="internal" x="599.11" y="1205.44" incLanes=":D6_3_0 D5D6_0 D5D6_1" intLanes=":D6_5_0 :D6_5_1 :D6_7_0 :D6_8_0 :D6_9_0 :D6_9_1 :D6_13_0 :D6_13_1 :D6_15_0"/>
    <junction id=":D6_17_0" type="internal" x="605.44" y="1200.89" incLanes=":D6_7_0 C6D6_0 C6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_9_0 :D6_9_1 :D6_11_0 :D6_12_0 :D6_13_0 :D6_13_1"/>
    <junction id=":D6_18_0" type="internal" x="600.89" y="1194.56" incLanes=":D6_11_0 D7D6_0 D7D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_5_0 :D6_5_1 :D6_7_0 :D6_13_0 :D6_13_1 :D6_15_0"/>
    <junction id=":D6_19_0" type="internal" x="594.56" y="1199.11" incLanes=":D6_15_0 E6D6_0 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_9_0 :D6_9_1 :D6_11_0"/>
    <junction id=":D7_16_0" type="internal" x="599.11" y="1405.44" incLanes=":D7_3_0 D6D7_0 D6D7_1" intLanes=":D7_5_0 :D7_5_1 :D7_7_0 :D7_8_0 :D7_9_0 :D7_9_1 :D7_13_0 :D7_13_1 :D7_15_0"/>
    <junction id=":D7_17_0" type="internal" x="605.44" y="1400.89" incLanes=":D7_7_0 C7D7_0 C7D7_1" intLanes=":D7_1_0 :D7_1_1 :D7_3_0 :D7_9_0 :D7_9_1 :D7_11_0 :D7_12_0 :D7_13_0 :D7_13_1"/>
    <junction id=":D7_18_0" type="internal" x="600.89" y="1394.56" incLanes=":D7_11_0 D8D7_0 D8D7_1" intLanes=":D7_0_0 :D7_1_0 :D7_1_1 :D7_5_0 :D7_5_1 :D7_7_0 :D7_13_0 :D7_13_1 :D7_15_0"/>
    <junction id=":D7_19_0" type="internal" x="594.56" y="1399.11" incLanes=":D7_15_0 E7D7_0 E7D7_1" intLanes=":D7_1_0 :D7_1_1 :D7_3_0 :D7_4_0 :D7_5_0 :D7_5_1 :D7_9_0 :D7_9_1 :D7_11_0"/>
    <junction id=":D8_16_0" type="internal" x="599.11" y="1605.44" incLanes=":D8_3_0 D7D8_0 D7D8_1" intLanes=":D8_5_0 :D8_5_1 :D8_7_0 :D8_8_0 :D8_9_0 :D8_9_1 :D8_13_0 :D8_13_1 :D8_15_0"/>
    <junction id=":D8_17_0" type="internal" x="605.44" y="1600.89" incLanes=":D8_7_0 C8D8_0 C8D8_1" intLanes=":D8_1_0 :D8_1_1 :D8_3_0 :D8_9_0 :D8_9_1 :D8_11_0 :D8_12_0 :D8_13_0 :D8_13_1"/>
    <junction id=":D8_18_0" type="internal" x="600.89" y="1594.56" incLanes=":D8_11_0 D9D8_0 D9D8_1" intLanes=":D8_0_0 :D8_1_0 :D8_1_1 :D8_5_0 :D8_5_1 :D8_7_0 :D8_13_0 :D8_13_1 :D8_15_0"/>
    <junction id=":D8_19_0" type="internal" x="594.56" y="1599.11" incLanes=":D8_15_0 E8D8_0 E8D8_1" intLanes=":D8_1_0 :D8_1_1 :D8_3_0 :D8_4_0 :D8_5_0 :D8_5_1 :D8_9_0 :D8_9_1 :D8_11_0"/>
    <junction id=":D9_9_0" type="internal" x="605.44" y="1800.89" incLanes=":D9_2_0 C9D9_0 C9D9_1" intLanes=":D9_5_0 :D9_7_0 :D9_7_1"/>
    <junction id=":E0_9_0" type="internal" x="794.56" y="-0.89" incLanes=":E0_8_0 F0E0_0 F0E0_1" intLanes=":E0_2_0 :E0_4_0 :E0_4_1"/>
    <junction id=":E1_16_0" type="internal" x="799.11" y="205.44" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="805.44" y="200.89" incLanes=":E1_7_0 D1E1_0 D1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1"/>
    <junction id=":E1_18_0" type="internal" x="800.89" y="194.56" incLanes=":E1_11_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_19_0" type="internal" x="794.56" y="199.11" incLanes=":E1_15_0 F1E1_0 F1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0"/>
    <junction id=":E2_16_0" type="internal" x="799.11" y="405.44" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="805.44" y="400.89" incLanes=":E2_7_0 D2E2_0 D2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_9_0 :E2_9_1 :E2_11_0 :E2_12_0 :E2_13_0 :E2_13_1"/>
    <junction id=":E2_18_0" type="internal" x="800.89" y="394.56" incLanes=":E2_11_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_19_0" type="internal" x="794.56" y="399.11" incLanes=":E2_15_0 F2E2_0 F2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_9_0 :E2_9_1 :E2_11_0"/>
    <junction id=":E3_16_0" type="internal" x="799.11" y="605.44" incLanes=":E3_3_0 E2E3_0 E2E3_1" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_17_0" type="internal" x="805.44" y="600.89" incLanes=":E3_7_0 D3E3_0 D3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_9_0 :E3_9_1 :E3_11_0 :E3_12_0 :E3_13_0 :E3_13_1"/>
    <junction id=":E3_18_0" type="internal" x="800.89" y="594.56" incLanes=":E3_11_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_19_0" type="internal" x="794.56" y="599.11" incLanes=":E3_15_0 F3E3_0 F3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_9_0 :E3_9_1 :E3_11_0"/>
    <junction id=":E4_16_0" type="internal" x="799.11" y="805.44" incLanes=":E4_3_0 E3E4_0 E3E4_1" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_17_0" type="internal" x="805.44" y="800.89" incLanes=":E4_7_0 D4E4_0 D4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1"/>
    <junction id=":E4_18_0" type="internal" x="800.89" y="794.56" incLanes=":E4_11_0 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_19_0" type="internal" x="794.56" y="799.11" incLanes=":E4_15_0 F4E4_0 F4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_9_0 :E4_9_1 :E4_11_0"/>
    <junction id=":E5_16_0" type="internal" x="799.11" y="1005.44" incLanes=":E5_3_0 E4E5_0 E4E5_1" intLanes=":E5_5_0 :E5_5_1 :E5_7_0 :E5_8_0 :E5_9_0 :E5_9_1 :E5_13_0 :E5_13_1 :E5_15_0"/>
    <junction id=":E5_17_0" type="internal" x="805.44" y="1000.89" incLanes=":E5_7_0 D5E5_0 D5E5_1" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_9_0 :E5_9_1 :E5_11_0 :E5_12_0 :E5_13_0 :E5_13_1"/>
    <junction id=":E5_18_0" type="internal" x="800.89" y="994.56" incLanes=":E5_11_0 E6E5_0 E6E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_5_0 :E5_5_1 :E5_7_0 :E5_13_0 :E5_13_1 :E5_15_0"/>
    <junction id=":E5_19_0" type="internal" x="794.56" y="999.11" incLanes=":E5_15_0 F5E5_0 F5E5_1" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_4_0 :E5_5_0 :E5_5_1 :E5_9_0 :E5_9_1 :E5_11_0"/>
    <junction id=":E6_16_0" type="internal" x="799.11" y="1205.44" incLanes=":E6_3_0 E5E6_0 E5E6_1" intLanes=":E6_5_0 :E6_5_1 :E6_7_0 :E6_8_0 :E6_9_0 :E6_9_1 :E6_13_0 :E6_13_1 :E6_15_0"/>
    <junction id=":E6_17_0" type="internal" x="805.44" y="1200.89" incLanes=":E6_7_0 D6E6_0 D6E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_3_0 :E6_9_0 :E6_9_1 :E6_11_0 :E6_12_0 :E6_13_0 :E6_13_1"/>
    <junction id=":E6_18_0" type="internal" x="800.89" y="1194.56" incLanes=":E6_11_0 E7E6_0 E7E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_5_0 :E6_5_1 :E6_7_0 :E6_13_0 :E6_13_1 :E6_15_0"/>
    <junction id=":E6_19_0" type="internal" x="794.56" y="1199.11" incLanes=":E6_15_0 F6E6_0 F6E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_3_0 :E6_4_0 :E6_5_0 :E6_5_1 :E6_9_0 :E6_9_1 :E6_11_0"/>
    <junction id=":E7_16_0" type="internal" x="799.11" y="1405.44" incLanes=":E7_3_0 E6E7_0 E6E7_1" intLanes=":E7_5_0 :E7_5_1 :E7_7_0 :E7_8_0 :E7_9_0 :E7_9_1 :E7_13_0 :E7_13_1 :E7_15_0"/>
    <junction id=":E7_17_0" type="internal" x="805.44" y="1400.89" incLanes=":E7_7_0 D7E7_0 D7E7_1" intLanes=":E7_1_0 :E7_1_1 :E7_3_0 :E7_9_0 :E7_9_1 :E7_11_0 :E7_12_0 :E7_13_0 :E7_13_1"/>
    <junction id=":E7_18_0" type="internal" x="800.89" y="1394.56" incLanes=":E7_11_0 E8E7_0 E8E7_1" intLanes=":E7_0_0 :E7_1_0 :E7_1_1 :E7_5_0 :E7_5_1 :E7_7_0 :E7_13_0 :E7_13_1 :E7_15_0"/>
    <junction id=":E7_19_0" type="internal" x="794.56" y="1399.11" incLanes=":E7_15_0 F7E7_0 F7E7_1" intLanes=":E7_1_0 :E7_1_1 :E7_3_0 :E7_4_0 :E7_5_0 :E7_5_1 :E7_9_0 :E7_9_1 :E7_11_0"/>
    <junction id=":E8_16_0" type="internal" x="799.11" y="1605.44" incLanes=":E8_3_0 E7E8_0 E7E8_1" intLanes=":E8_5_0 :E8_5_1 :E8_7_0 :E8_8_0 :E8_9_0 :E8_9_1 :E8_13_0 :E8_13_1 :E8_15_0"/>
    <junction id=":E8_17_0" type="internal" x="805.44" y="1600.89" incLanes=":E8_7_0 D8E8_0 D8E8_1" intLanes=":E8_1_0 :E8_1_1 :E8_3_0 :E8_9_0 :E8_9_1 :E8_11_0 :E8_12_0 :E8_13_0 :E8_13_1"/>
    <junction id=":E8_18_0" type="internal" x="800.89" y="1594.56" incLanes=":E8_11_0 E9E8_0 E9E8_1" intLanes=":E8_0_0 :E8_1_0 :E8_1_1 :E8_5_0 :E8_5_1 :E8_7_0 :E8_13_0 :E8_13_1 :E8_15_0"/>
    <junction id=":E8_19_0" type="internal" x="794.56" y="1599.11" incLanes=":E8_15_0 F8E8_0 F8E8_1" intLanes=":E8_1_0 :E8_1_1 :E8_3_0 :E8_4_0 :E8_5_0 :E8_5_1 :E8_9_0 :E8_9_1 :E8_11_0"/>
    <junction id=":E9_9_0" type="internal" x="805.44" y="1800.89" incLanes=":E9_2_0 D9E9_0 D9E9_1" intLanes=":E9_5_0 :E9_7_0 :E9_7_1"/>
    <junction id=":F0_9_0" type="internal" x="994.56" y="-0.89" incLanes=":F0_8_0 G0F0_0 G0F0_1" intLanes=":F0_2_0 :F0_4_0 :F0_4_1"/>
    <junction id=":F1_16_0" type="internal" x="999.11" y="205.44" incLanes=":F1_3_0 F0F1_0 F0F1_1" intLanes=":F1_5_0 :F1_5_1 :F1_7_0 :F1_8_0 :F1_9_0 :F1_9_1 :F1_13_0 :F1_13_1 :F1_15_0"/>
    <junction id=":F1_17_0" type="internal" x="1005.44" y="200.89" incLanes=":F1_7_0 E1F1_0 E1F1_1" intLanes=":F1_1_0 :F1_1_1 :F1_3_0 :F1_9_0 :F1_9_1 :F1_11_0 :F1_12_0 :F1_13_0 :F1_13_1"/>
    <junction id=":F1_18_0" type="internal" x="1000.89" y="194.56" incLanes=":F1_11_0 F2F1_0 F2F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_5_0 :F1_5_1 :F1_7_0 :F1_13_0 :F1_13_1 :F1_15_0"/>
    <junction id=":F1_19_0" type="internal" x="994.56" y="199.11" incLanes=":F1_15_0 G1F1_0 G1F1_1" intLanes=":F1_1_0 :F1_1_1 :F1_3_0 :F1_4_0 :F1_5_0 :F1_5_1 :F1_9_0 :F1_9_1 :F1_11_0"/>
    <junction id=":F2_16_0" type="internal" x="999.11" y="405.44" incLanes=":F2_3_0 F1F2_0 F1F2_1" intLanes=":F2_5_0 :F2_5_1 :F2_7_0 :F2_8_0 :F2_9_0 :F2_9_1 :F2_13_0 :F2_13_1 :F2_15_0"/>
    <junction id=":F2_17_0" type="internal" x="1005.44" y="400.89" incLanes=":F2_7_0 E2F2_0 E2F2_1" intLanes=":F2_1_0 :F2_1_1 :F2_3_0 :F2_9_0 :F2_9_1 :F2_11_0 :F2_12_0 :F2_13_0 :F2_13_1"/>
    <junction id=":F2_18_0" type="internal" x="1000.89" y="394.56" incLanes=":F2_11_0 F3F2_0 F3F2_1" intLanes=":F2_0_0 :F2_1_0 :F2_1_1 :F2_5_0 :F2_5_1 :F2_7_0 :F2_13_0 :F2_13_1 :F2_15_0"/>
    <junction id=":F2_19_0" type="internal" x="994.56" y="399.11" incLanes=":F2_15_0 G2F2_0 G2F2_1" intLanes=":F2_1_0 :F2_1_1 :F2_3_0 :F2_4_0 :F2_5_0 :F2_5_1 :F2_9_0 :F2_9_1 :F2_11_0"/>
    <junction id=":F3_16_0" type="internal" x="999.11" y="605.44" incLanes=":F3_3_0 F2F3_0 F2F3_1" intLanes=":F3_5_0 :F3_5_1 :F3_7_0 :F3_8_0 :F3_9_0 :F3_9_1 :F3_13_0 :F3_13_1 :F3_15_0"/>
    <junction id=":F3_17_0" type="internal" x="1005.44" y="600.89" incLanes=":F3_7_0 E3F3_0 E3F3_1" intLanes=":F3_1_0 :F3_1_1 :F3_3_0 :F3_9_0 :F3_9_1 :F3_11_0 :F3_12_0 :F3_13_0 :F3_13_1"/>
    <junction id=":F3_18_0" type="internal" x="1000.89" y="594.56" incLanes=":F3_11_0 F4F3_0 F4F3_1" intLanes=":F3_0_0 :F3_1_0 :F3_1_1 :F3_5_0 :F3_5_1 :F3_7_0 :F3_13_0 :F3_13_1 :F3_15_0"/>
    <junction id=":F3_19_0" type="internal" x="994.56" y="599.11" incLanes=":F3_15_0 G3F3_0 G3F3_1" intLanes=":F3_1_0 :F3_1_1 :F3_3_0 :F3_4_0 :F3_5_0 :F3_5_1 :F3_9_0 :F3_9_1 :F3_11_0"/>
    <junction id=":F4_16_0" type="internal" x="999.11" y="805.44" incLanes=":F4_3_0 F3F4_0 F3F4_1" intLanes=":F4_5_0 :F4_5_1 :F4_7_0 :F4_8_0 :F4_9_0 :F4_9_1 :F4_13_0 :F4_13_1 :F4_15_0"/>
    <junction id=":F4_17_0" type="internal" x="1005.44" y="800.89" incLanes=":F4_7_0 E4F4_0 E4F4_1" intLanes=":F4_1_0 :F4_1_1 :F4_3_0 :F4_9_0 :F4_9_1 :F4_11_0 :F4_12_0 :F4_13_0 :F4_13_1"/>
    <junction id=":F4_18_0" type="internal" x="1000.89" y="794.56" incLanes=":F4_11_0 F5F4_0 F5F4_1" intLanes=":F4_0_0 :F4_1_0 :F4_1_1 :F4_5_0 :F4_5_1 :F4_7_0 :F4_13_0 :F4_13_1 :F4_15_0"/>
    <junction id=":F4_19_0" type="internal" x="994.56" y="799.11" incLanes=":F4_15_0 G4F4_0 G4F4_1" intLanes=":F4_1_0 :F4_1_1 :F4_3_0 :F4_4_0 :F4_5_0 :F4_5_1 :F4_9_0 :F4_9_1 :F4_11_0"/>
    <junction id=":F5_16_0" type="internal" x="999.11" y="1005.44" incLanes=":F5_3_0 F4F5_0 F4F5_1" intLanes=":F5_5_0 :F5_5_1 :F5_7_0 :F5_8_0 :F5_9_0 :F5_9_1 :F5_13_0 :F5_13_1 :F5_15_0"/>
    <junction id=":F5_17_0" type="internal" x="1005.44" y="1000.89" incLanes=":F5_7_0 E5F5_0 E5F5_1" intLanes=":F5_1_0 :F5_1_1 :F5_3_0 :F5_9_0 :F5_9_1 :F5_11_0 :F5_12_0 :F5_13_0 :F5_13_1"/>
    <junction id=":F5_18_0" type="internal" x="1000.89" y="994.56" incLanes=":F5_11_0 F6F5_0 F6F5_1" intLanes=":F5_0_0 :F5_1_0 :F5_1_1 :F5_5_0 :F5_5_1 :F5_7_0 :F5_13_0 :F5_13_1 :F5_15_0"/>
    <junction id=":F5_19_0" type="internal" x="994.56" y="999.11" incLanes=":F5_15_0 G5F5_0 G5F5_1" intLanes=":F5_1_0 :F5_1_1 :F5_3_0 :F5_4_0 :F5_5_0 :F5_5_1 :F5_9_0 :F5_9_1 :F5_11_0"/>
    <junction id=":F6_16_0" type="internal" x="999.11" y="1205.44" incLanes=":F6_3_0 F5F6_0 F5F6_1" intLanes=":F6_5_0 :F6_5_1 :F6_7_0 :F6_8_0 :F6_9_0 :F6_9_1 :F6_13_0 :F6_13_1 :F6_15_0"/>
    <junction id=":F6_17_0" type="internal" x="1005.44" y="1200.89" incLanes=":F6_7_0 E6F6_0 E6F6_1" intLanes=":F6_1_0 :F6_1_1 :F6_3_0 :F6_9_0 :F6_9_1 :F6_11_0 :F6_12_0 :F6_13_0 :F6_13_1"/>
    <junction id=":F6_18_0" type="internal" x="1000.89" y="1194.56" incLanes=":F6_11_0 F7F6_0 F7F6_1" intLanes=":F6_0_0 :F6_1_0 :F6_1_1 :F6_5_0 :F6_5_1 :F6_7_0 :F6_13_0 :F6_13_1 :F6_15_0"/>
    <junction id=":F6_19_0" type="internal" x="994.56" y="1199.11" incLanes=":F6_15_0 G6F6_0 G6F6_1" intLanes=":F6_1_0 :F6_1_1 :F6_3_0 :F6_4_0 :F6_5_0 :F6_5_1 :F6_9_0 :F6_9_1 :F6_11_0"/>
    <junction id=":F7_16_0" type="internal" x="999.11" y="1405.44" incLanes=":F7_3_0 F6F7_0 F6F7_1" intLanes=":F7_5_0 :F7_5_1 :F7_7_0 :F7_8_0 :F7_9_0 :F7_9_1 :F7_13_0 :F7_13_1 :F7_15_0"/>
    <junction id=":F7_17_0" type="internal" x="1005.44" y="1400.89" incLanes=":F7_7_0 E7F7_0 E7F7_1" intLanes=":F7_1_0 :F7_1_1 :F7_3_0 :F7_9_0 :F7_9_1 :F7_11_0 :F7_12_0 :F7_13_0 :F7_13_1"/>
    <junction id=":F7_18_0" type="internal" x="1000.89" y="1394.56" incLanes=":F7_11_0 F8F7_0 F8F7_1" intLanes=":F7_0_0 :F7_1_0 :F7_1_1 :F7_5_0 :F7_5_1 :F7_7_0 :F7_13_0 :F7_13_1 :F7_15_0"/>
    <junction id=":F7_19_0" type="internal" x="994.56" y="1399.11" incLanes=":F7_15_0 G7F7_0 G7F7_1" intLanes=":F7_1_0 :F7_1_1 :F7_3_0 :F7_4_0 :F7_5_0 :F7_5_1 :F7_9_0 :F7_9_1 :F7_11_0"/>
    <junction id=":F8_16_0" type="internal" x="999.11" y="1605.44" incLanes=":F8_3_0 F7F8_0 F7F8_1" intLanes=":F8_5_0 :F8_5_1 :F8_7_0 :F8_8_0 :F8_9_0 :F8_9_1 :F8_13_0 :F8_13_1 :F8_15_0"/>
    <junction id=":F8_17_0" type="internal" x="1005.44" y="1600.89" incLanes=":F8_7_0 E8F8_0 E8F8_1" intLanes=":F8_1_0 :F8_1_1 :F8_3_0 :F8_9_0 :F8_9_1 :F8_11_0 :F8_12_0 :F8_13_0 :F8_13_1"/>
    <junction id=":F8_18_0" type="internal" x="1000.89" y="1594.56" incLanes=":F8_11_0 F9F8_0 F9F8_1" intLanes=":F8_0_0 :F8_1_0 :F8_1_1 :F8_5_0 :F8_5_1 :F8_7_0 :F8_13_0 :F8_13_1 :F8_15_0"/>
    <junction id=":F8_19_0" type="internal" x="994.56" y="1599.11" incLanes=":F8_15_0 G8F8_0 G8F8_1" intLanes=":F8_1_0 :F8_1_1 :F8_3_0 :F8_4_0 :F8_5_0 :F8_5_1 :F8_9_0 :F8_9_1 :F8_11_0"/>
    <junction id=":F9_9_0" type="internal" x="1005.44" y="1800.89" incLanes=":F9_2_0 E9F9_0 E9F9_1" intLanes=":F9_5_0 :F9_7_0 :F9_7_1"/>
    <junction id=":G0_9_0" type="internal" x="1194.56" y="-0.89" incLanes=":G0_8_0 H0G0_0 H0G0_1" intLanes=":G0_2_0 :G0_4_0 :G0_4_1"/>
    <junction id=":G1_16_0" type="internal" x="1199.11" y="205.44" incLanes=":G1_3_0 G0G1_0 G0G1_1" intLanes=":G1_5_0 :G1_5_1 :G1_7_0 :G1_8_0 :G1_9_0 :G1_9_1 :G1_13_0 :G1_13_1 :G1_15_0"/>
    <junction id=":G1_17_0" type="internal" x="1205.44" y="200.89" incLanes=":G1_7_0 F1G1_0 F1G1_1" intLanes=":G1_1_0 :G1_1_1 :G1_3_0 :G1_9_0 :G1_9_1 :G1_11_0 :G1_12_0 :G1_13_0 :G1_13_1"/>
    <junction id=":G1_18_0" type="internal" x="1200.89" y="194.56" incLanes=":G1_11_0 G2G1_0 G2G1_1" intLanes=":G1_0_0 :G1_1_0 :G1_1_1 :G1_5_0 :G1_5_1 :G1_7_0 :G1_13_0 :G1_13_1 :G1_15_0"/>
    <junction id=":G1_19_0" type="internal" x="1194.56" y="199.11" incLanes=":G1_15_0 H1G1_0 H1G1_1" intLanes=":G1_1_0 :G1_1_1 :G1_3_0 :G1_4_0 :G1_5_0 :G1_5_1 :G1_9_0 :G1_9_1 :G1_11_0"/>
    <junction id=":G2_16_0" type="internal" x="1199.11" y="405.44" incLanes=":G2_3_0 G1G2_0 G1G2_1" intLanes=":G2_5_0 :G2_5_1 :G2_7_0 :G2_8_0 :G2_9_0 :G2_9_1 :G2_13_0 :G2_13_1 :G2_15_0"/>
    <junction id=":G2_17_0" type="internal" x="1205.44" y="400.89" incLanes=":G2_7_0 F2G2_0 F2G2_1" intLanes=":G2_1_0 :G2_1_1 :G2_3_0 :G2_9_0 :G2_9_1 :G2_11_0 :G2_12_0 :G2_13_0 :G2_13_1"/>
    <junction id=":G2_18_0" type="internal" x="1200.89" y="394.56" incLanes=":G2_11_0 G3G2_0 G3G2_1" intLanes=":G2_0_0 :G2_1_0 :G2_1_1 :G2_5_0 :G2_5_1 :G2_7_0 :G2_13_0 :G2_13_1 :G2_15_0"/>
    <junction id=":G2_19_0" type="internal" x="1194.56" y="399.11" incLanes=":G2_15_0 H2G2_0 H2G2_1" intLanes=":G2_1_0 :G2_1_1 :G2_3_0 :G2_4_0 :G2_5_0 :G2_5_1 :G2_9_0 :G2_9_1 :G2_11_0"/>
    <junction id=":G3_16_0" type="internal" x="1199.11" y="605.44" incLanes=":G3_3_0 G2G3_0 G2G3_1" intLanes=":G3_5_0 :G3_5_1 :G3_7_0 :G3_8_0 :G3_9_0 :G3_9_1 :G3_13_0 :G3_13_1 :G3_15_0"/>
    <junction id=":G3_17_0" type="internal" x="1205.44" y="600.89" incLanes=":G3_7_0 F3G3_0 F3G3_1" intLanes=":G3_1_0 :G3_1_1 :G3_3_0 :G3_9_0 :G3_9_1 :G3_11_0 :G3_12_0 :G3_13_0 :G3_13_1"/>
    <junction id=":G3_18_0" type="internal" x="1200.89" y="594.56" incLanes=":G3_11_0 G4G3_0 G4G3_1" intLanes=":G3_0_0 :G3_1_0 :G3_1_1 :G3_5_0 :G3_5_1 :G3_7_0 :G3_13_0 :G3_13_1 :G3_15_0"/>
    <junction id=":G3_19_0" type="internal" x="1194.56" y="599.11" incLanes=":G3_15_0 H3G3_0 H3G3_1" intLanes=":G3_1_0 :G3_1_1 :G3_3_0 :G3_4_0 :G3_5_0 :G3_5_1 :G3_9_0 :G3_9_1 :G3_11_0"/>
    <junction id=":G4_16_0" type="internal" x="1199.11" y="805.44" incLanes=":G4_3_0 G3G4_0 G3G4_1" intLanes=":G4_5_0 :G4_5_1 :G4_7_0 :G4_8_0 :G4_9_0 :G4_9_1 :G4_13_0 :G4_13_1 :G4_15_0"/>
    <junction id=":G4_17_0" type="internal" x="1205.44" y="800.89" incLanes=":G4_7_0 F4G4_0 F4G4_1" intLanes=":G4_1_0 :G4_1_1 :G4_3_0 :G4_9_0 :G4_9_1 :G4_11_0 :G4_12_0 :G4_13_0 :G4_13_1"/>
    <junction id=":G4_18_0" type="internal" x="1200.89" y="794.56" incLanes=":G4_11_0 G5G4_0 G5G4_1" intLanes=":G4_0_0 :G4_1_0 :G4_1_1 :G4_5_0 :G4_5_1 :G4_7_0 :G4_13_0 :G4_13_1 :G4_15_0"/>
    <junction id=":G4_19_0" type="internal" x="1194.56" y="799.11" incLanes=":G4_15_0 H4G4_0 H4G4_1" intLanes=":G4_1_0 :G4_1_1 :G4_3_0 :G4_4_0 :G4_5_0 :G4_5_1 :G4_9_0 :G4_9_1 :G4_11_0"/>
    <junction id=":G5_16_0" type="internal" x="1199.11" y="1005.44" incLanes=":G5_3_0 G4G5_0 G4G5_1" intLanes=":G5_5_0 :G5_5_1 :G5_7_0 :G5_8_0 :G5_9_0 :G5_9_1 :G5_13_0 :G5_13_1 :G5_15_0"/>
    <junction id=":G5_17_0" type="internal" x="1205.44" y="1000.89" incLanes=":G5_7_0 F5G5_0 F5G5_1" intLanes=":G5_1_0 :G5_1_1 :G5_3_0 :G5_9_0 :G5_9_1 :G5_11_0 :G5_12_0 :G5_13_0 :G5_13_1"/>
    <junction id=":G5_18_0" type="internal" x="1200.89" y="994.56" incLanes=":G5_11_0 G6G5_0 G6G5_1" intLanes=":G5_0_0 :G5_1_0 :G5_1_1 :G5_5_0 :G5_5_1 :G5_7_0 :G5_13_0 :G5_13_1 :G5_15_0"/>
    <junction id=":G5_19_0" type="internal" x="1194.56" y="999.11" incLanes=":G5_15_0 H5G5_0 H5G5_1" intLanes=":G5_1_0 :G5_1_1 :G5_3_0 :G5_4_0 :G5_5_0 :G5_5_1 :G5_9_0 :G5_9_1 :G5_11_0"/>
    <junction id=":G6_16_0" type="internal" x="1199.11" y="1205.44" incLanes=":G6_3_0 G5G6_0 G5G6_1" intLanes=":G6_5_0 :G6_5_1 :G6_7_0 :G6_8_0 :G6_9_0 :G6_9_1 :G6_13_0 :G6_13_1 :G6_15_0"/>
    <junction id=":G6_17_0" type="internal" x="1205.44" y="1200.89" incLanes=":G6_7_0 F6G6_0 F6G6_1" intLanes=":G6_1_0 :G6_1_1 :G6_3_0 :G6_9_0 :G6_9_1 :G6_11_0 :G6_12_0 :G6_13_0 :G6_13_1"/>
    <junction id=":G6_18_0" type="internal" x="1200.89" y="1194.56" incLanes=":G6_11_0 G7G6_0 G7G6_1" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_5_0 :G6_5_1 :G6_7_0 :G6_13_0 :G6_13_1 :G6_15_0"/>
    <junction id=":G6_19_0" type="internal" x="1194.56" y="1199.11" incLanes=":G6_15_0 H6G6_0 H6G6_1" intLanes=":G6_1_0 :G6_1_1 :G6_3_0 :G6_4_0 :G6_5_0 :G6_5_1 :G6_9_0 :G6_9_1 :G6_11_0"/>
    <junction id=":G7_16_0" type="internal" x="1199.11" y="1405.44" incLanes=":G7_3_0 G6G7_0 G6G7_1" intLanes=":G7_5_0 :G7_5_1 :G7_7_0 :G7_8_0 :G7_9_0 :G7_9_1 :G7_13_0 :G7_13_1 :G7_15_0"/>
    <junction id=":G7_17_0" type="internal" x="1205.44" y="1400.89" incLanes=":G7_7_0 F7G7_0 F7G7_1" intLanes=":G7_1_0 :G7_1_1 :G7_3_0 :G7_9_0 :G7_9_1 :G7_11_0 :G7_12_0 :G7_13_0 :G7_13_1"/>
    <junction id=":G7_18_0" type="internal" x="1200.89" y="1394.56" incLanes=":G7_11_0 G8G7_0 G8G7_1" intLanes=":G7_0_0 :G7_1_0 :G7_1_1 :G7_5_0 :G7_5_1 :G7_7_0 :G7_13_0 :G7_13_1 :G7_15_0"/>
    <junction id=":G7_19_0" type="internal" x="1194.56" y="1399.11" incLanes=":G7_15_0 H7G7_0 H7G7_1" intLanes=":G7_1_0 :G7_1_1 :G7_3_0 :G7_4_0 :G7_5_0 :G7_5_1 :G7_9_0 :G7_9_1 :G7_11_0"/>
    <junction id=":G8_16_0" type="internal" x="1199.11" y="1605.44" incLanes=":G8_3_0 G7G8_0 G7G8_1" intLanes=":G8_5_0 :G8_5_1 :G8_7_0 :G8_8_0 :G8_9_0 :G8_9_1 :G8_13_0 :G8_13_1 :G8_15_0"/>
    <junction id=":G8_17_0" type="internal" x="1205.44" y="1600.89" incLanes=":G8_7_0 F8G8_0 F8G8_1" intLanes=":G8_1_0 :G8_1_1 :G8_3_0 :G8_9_0 :G8_9_1 :G8_11_0 :G8_12_0 :G8_13_0 :G8_13_1"/>
    <junction id=":G8_18_0" type="internal" x="1200.89" y="1594.56" incLanes=":G8_11_0 G9G8_0 G9G8_1" intLanes=":G8_0_0 :G8_1_0 :G8_1_1 :G8_5_0 :G8_5_1 :G8_7_0 :G8_13_0 :G8_13_1 :G8_15_0"/>
    <junction id=":G8_19_0" type="internal" x="1194.56" y="1599.11" incLanes=":G8_15_0 H8G8_0 H8G8_1" intLanes=":G8_1_0 :G8_1_1 :G8_3_0 :G8_4_0 :G8_5_0 :G8_5_1 :G8_9_0 :G8_9_1 :G8_11_0"/>
    <junction id=":G9_9_0" type="internal" x="1205.44" y="1800.89" incLanes=":G9_2_0 F9G9_0 F9G9_1" intLanes=":G9_5_0 :G9_7_0 :G9_7_1"/>
    <junction id=":H0_9_0" type="internal" x="1394.56" y="-0.89" incLanes=":H0_8_0 I0H0_0 I0H0_1" intLanes=":H0_2_0 :H0_4_0 :H0_4_1"/>
    <junction id=":H1_16_0" type="internal" x="1399.11" y="205.44" incLanes=":H1_3_0 H0H1_0 H0H1_1" intLanes=":H1_5_0 :H1_5_1 :H1_7_0 :H1_8_0 :H1_9_0 :H1_9_1 :H1_13_0 :H1_13_1 :H1_15_0"/>
    <junction id=":H1_17_0" type="internal" x="1405.44" y="200.89" incLanes=":H1_7_0 G1H1_0 G1H1_1" intLanes=":H1_1_0 :H1_1_1 :H1_3_0 :H1_9_0 :H1_9_1 :H1_11_0 :H1_12_0 :H1_13_0 :H1_13_1"/>
    <junction id=":H1_18_0" type="internal" x="1400.89" y="194.56" incLanes=":H1_11_0 H2H1_0 H2H1_1" intLanes=":H1_0_0 :H1_1_0 :H1_1_1 :H1_5_0 :H1_5_1 :H1_7_0 :H1_13_0 :H1_13_1 :H1_15_0"/>
    <junction id=":H1_19_0" type="internal" x="1394.56" y="199.11" incLanes=":H1_15_0 I1H1_0 I1H1_1" intLanes=":H1_1_0 :H1_1_1 :H1_3_0 :H1_4_0 :H1_5_0 :H1_5_1 :H1_9_0 :H1_9_1 :H1_11_0"/>
    <junction id=":H2_16_0" type="internal" x="1399.11" y="405.44" incLanes=":H2_3_0 H1H2_0 H1H2_1" intLanes=":H2_5_0 :H2_5_1 :H2_7_0 :H2_8_0 :H2_9_0 :H2_9_1 :H2_13_0 :H2_13_1 :H2_15_0"/>
    <junction id=":H2_17_0" type="internal" x="1405.44" y="400.89" incLanes=":H2_7_0 G2H2_0 G2H2_1" intLanes=":H2_1_0 :H2_1_1 :H2_3_0 :H2_9_0 :H2_9_1 :H2_11_0 :H2_12_0 :H2_13_0 :H2_13_1"/>
    <junction id=":H2_18_0" type="internal" x="1400.89" y="394.56" incLanes=":H2_11_0 H3H2_0 H3H2_1" intLanes=":H2_0_0 :H2_1_0 :H2_1_1 :H2_5_0 :H2_5_1 :H2_7_0 :H2_13_0 :H2_13_1 :H2_15_0"/>
    <junction id=":H2_19_0" type="internal" x="1394.56" y="399.11" incLanes=":H2_15_0 I2H2_0 I2H2_1" intLanes=":H2_1_0 :H2_1_1 :H2_3_0 :H2_4_0 :H2_5_0 :H2_5_1 :H2_9_0 :H2_9_1 :H2_11_0"/>
    <junction id=":H3_16_0" type="internal" x="1399.11" y="605.44" incLanes=":H3_3_0 H2H3_0 H2H3_1" intLanes=":H3_5_0 :H3_5_1 :H3_7_0 :H3_8_0 :H3_9_0 :H3_9_1 :H3_13_0 :H3_13_1 :H3_15_0"/>
    <junction id=":H3_17_0" type="internal" x="1405.44" y="600.89" incLanes=":H3_7_0 G3H3_0 G3H3_1" intLanes=":H3_1_0 :H3_1_1 :H3_3_0 :H3_9_0 :H3_9_1 :H3_11_0 :H3_12_0 :H3_13_0 :H3_13_1"/>
    <junction id=":H3_18_0" type="internal" x="1400.89" y="594.56" incLanes=":H3_11_0 H4H3_0 H4H3_1" intLanes=":H3_0_0 :H3_1_0 :H3_1_1 :H3_5_0 :H3_5_1 :H3_7_0 :H3_13_0 :H3_13_1 :H3_15_0"/>
    <junction id=":H3_19_0" type="internal" x="1394.56" y="599.11" incLanes=":H3_15_0 I3H3_0 I3H3_1" intLanes=":H3_1_0 :H3_1_1 :H3_3_0 :H3_4_0 :H3_5_0 :H3_5_1 :H3_9_0 :H3_9_1 :H3_11_0"/>
    <junction id=":H4_16_0" type="internal" x="1399.11" y="805.44" incLanes=":H4_3_0 H3H4_0 H3H4_1" intLanes=":H4_5_0 :H4_5_1 :H4_7_0 :H4_8_0 :H4_9_0 :H4_9_1 :H4_13_0 :H4_13_1 :H4_15_0"/>
    <junction id=":H4_17_0" type="internal" x="1405.44" y="800.89" incLanes=":H4_7_0 G4H4_0 G4H4_1" intLanes=":H4_1_0 :H4_1_1 :H4_3_0 :H4_9_0 :H4_9_1 :H4_11_0 :H4_12_0 :H4_13_0 :H4_13_1"/>
    <junction id=":H4_18_0" type="internal" x="1400.89" y="794.56" incLanes=":H4_11_0 H5H4_0 H5H4_1" intLanes=":H4_0_0 :H4_1_0 :H4_1_1 :H4_5_0 :H4_5_1 :H4_7_0 :H4_13_0 :H4_13_1 :H4_15_0"/>
    <junction id=":H4_19_0" type="internal" x="1394.56" y="799.11" incLanes=":H4_15_0 I4H4_0 I4H4_1" intLanes=":H4_1_0 :H4_1_1 :H4_3_0 :H4_4_0 :H4_5_0 :H4_5_1 :H4_9_0 :H4_9_1 :H4_11_0"/>
    <junction id=":H5_16_0" type="internal" x="1399.11" y="1005.44" incLanes=":H5_3_0 H4H5_0 H4H5_1" intLanes=":H5_5_0 :H5_5_1 :H5_7_0 :H5_8_0 :H5_9_0 :H5_9_1 :H5_13_0 :H5_13_1 :H5_15_0"/>
    <junction id=":H5_17_0" type="internal" x="1405.44" y="1000.89" incLanes=":H5_7_0 G5H5_0 G5H5_1" intLanes=":H5_1_0 :H5_1_1 :H5_3_0 :H5_9_0 :H5_9_1 :H5_11_0 :H5_12_0 :H5_13_0 :H5_13_1"/>
    <junction id=":H5_18_0" type="internal" x="1400.89" y="994.56" incLanes=":H5_11_0 H6H5_0 H6H5_1" intLanes=":H5_0_0 :H5_1_0 :H5_1_1 :H5_5_0 :H5_5_1 :H5_7_0 :H5_13_0 :H5_13_1 :H5_15_0"/>
    <junction id=":H5_19_0" type="internal" x="1394.56" y="999.11" incLanes=":H5_15_0 I5H5_0 I5H5_1" intLanes=":H5_1_0 :H5_1_1 :H5_3_0 :H5_4_0 :H5_5_0 :H5_5_1 :H5_9_0 :H5_9_1 :H5_11_0"/>
    <junction id=":H6_16_0" type="internal" x="1399.11" y="1205.44" incLanes=":H6_3_0 H5H6_0 H5H6_1" intLanes=":H6_5_0 :H6_5_1 :H6_7_0 :H6_8_0 :H6_9_0 :H6_9_1 :H6_13_0 :H6_13_1 :H6_15_0"/>
    <junction id=":H6_17_0" type="internal" x="1405.44" y="1200.89" incLanes=":H6_7_0 G6H6_0 G6H6_1" intLanes=":H6_1_0 :H6_1_1 :H6_3_0 :H6_9_0 :H6_9_1 :H6_11_0 :H6_12_0 :H6_13_0 :H6_13_1"/>
    <junction id=":H6_18_0" type="internal" x="1400.89" y="1194.56" incLanes=":H6_11_0 H7H6_0 H7H6_1" intLanes=":H6_0_0 :H6_1_0 :H6_1_1 :H6_5_0 :H6_5_1 :H6_7_0 :H6_13_0 :H6_13_1 :H6_15_0"/>
    <junction id=":H6_19_0" type="internal" x="1394.56" y="1199.11" incLanes=":H6_15_0 I6H6_0 I6H6_1" intLanes=":H6_1_0 :H6_1_1 :H6_3_0 :H6_4_0 :H6_5_0 :H6_5_1 :H6_9_0 :H6_9_1 :H6_11_0"/>
    <junction id=":H7_16_0" type="internal" x="1399.11" y="1405.44" incLanes=":H7_3_0 H6H7_0 H6H7_1" intLanes=":H7_5_0 :H7_5_1 :H7_7_0 :H7_8_0 :H7_9_0 :H7_9_1 :H7_13_0 :H7_13_1 :H7_15_0"/>
    <junction id=":H7_17_0" type="internal" x="1405.44" y="1400.89" incLanes=":H7_7_0 G7H7_0 G7H7_1" intLanes=":H7_1_0 :H7_1_1 :H7_3_0 :H7_9_0 :H7_9_1 :H7_11_0 :H7_12_0 :H7_13_0 :H7_13_1"/>
    <junction id=":H7_18_0" type="internal" x="1400.89" y="1394.56" incLanes=":H7_11_0 H8H7_0 H8H7_1" intLanes=":H7_0_0 :H7_1_0 :H7_1_1 :H7_5_0 :H7_5_1 :H7_7_0 :H7_13_0 :H7_13_1 :H7_15_0"/>
    <junction id=":H7_19_0" type="internal" x="1394.56" y="1399.11" incLanes=":H7_15_0 I7H7_0 I7H7_1" intLanes=":H7_1_0 :H7_1_1 :H7_3_0 :H7_4_0 :H7_5_0 :H7_5_1 :H7_9_0 :H7_9_1 :H7_11_0"/>
    <junction id=":H8_16_0" type="internal" x="1399.11" y="1605.44" incLanes=":H8_3_0 H7H8_0 H7H8_1" intLanes=":H8_5_0 :H8_5_1 :H8_7_0 :H8_8_0 :H8_9_0 :H8_9_1 :H8_13_0 :H8_13_1 :H8_15_0"/>
    <junction id=":H8_17_0" type="internal" x="1405.44" y="1600.89" incLanes=":H8_7_0 G8H8_0 G8H8_1" intLanes=":H8_1_0 :H8_1_1 :H8_3_0 :H8_9_0 :H8_9_1 :H8_11_0 :H8_12_0 :H8_13_0 :H8_13_1"/>
    <junction id=":H8_18_0" type="internal" x="1400.89" y="1594.56" incLanes=":H8_11_0 H9H8_0 H9H8_1" intLanes=":H8_0_0 :H8_1_0 :H8_1_1 :H8_5_0 :H8_5_1 :H8_7_0 :H8_13_0 :H8_13_1 :H8_15_0"/>
    <junction id=":H8_19_0" type="internal" x="1394.56" y="1599.11" incLanes=":H8_15_0 I8H8_0 I8H8_1" intLanes=":H8_1_0 :H8_1_1 :H8_3_0 :H8_4_0 :H8_5_0 :H8_5_1 :H8_9_0 :H8_9_1 :H8_11_0"/>
    <junction id=":H9_9_0" type="internal" x="1405.44" y="1800.89" incLanes=":H9_2_0 G9H9_0 G9H9_1" intLanes=":H9_5_0 :H9_7_0 :H9_7_1"/>
    <junction id=":I0_9_0" type="internal" x="1594.56" y="-0.89" incLanes=":I0_8_0 J0I0_0 J0I0_1" intLanes=":I0_2_0 :I0_4_0 :I0_4_1"/>
    <junction id=":I1_16_0" type="internal" x="1599.11" y="205.44" incLanes=":I1_3_0 I0I1_0 I0I1_1" intLanes=":I1_5_0 :I1_5_1 :I1_7_0 :I1_8_0 :I1_9_0 :I1_9_1 :I1_13_0 :I1_13_1 :I1_15_0"/>
    <junction id=":I1_17_0" type="internal" x="1605.44" y="200.89" incLanes=":I1_7_0 H1I1_0 H1I1_1" intLanes=":I1_1_0 :I1_1_1 :I1_3_0 :I1_9_0 :I1_9_1 :I1_11_0 :I1_12_0 :I1_13_0 :I1_13_1"/>
    <junction id=":I1_18_0" type="internal" x="1600.89" y="194.56" incLanes=":I1_11_0 I2I1_0 I2I1_1" intLanes=":I1_0_0 :I1_1_0 :I1_1_1 :I1_5_0 :I1_5_1 :I1_7_0 :I1_13_0 :I1_13_1 :I1_15_0"/>
    <junction id=":I1_19_0" type="internal" x="1594.56" y="199.11" incLanes=":I1_15_0 J1I1_0 J1I1_1" intLanes=":I1_1_0 :I1_1_1 :I1_3_0 :I1_4_0 :I1_5_0 :I1_5_1 :I1_9_0 :I1_9_1 :I1_11_0"/>
    <junction id=":I2_16_0" type="internal" x="1599.11" y="405.44" incLanes=":I2_3_0 I1I2_0 I1I2_1" intLanes=":I2_5_0 :I2_5_1 :I2_7_0 :I2_8_0 :I2_9_0 :I2_9_1 :I2_13_0 :I2_13_1 :I2_15_0"/>
    <junction id=":I2_17_0" type="internal" x="1605.44" y="400.89" incLanes=":I2_7_0 H2I2_0 H2I2_1" intLanes=":I2_1_0 :I2_1_1 :I2_3_0 :I2_9_0 :I2_9_1 :I2_11_0 :I2_12_0 :I2_13_0 :I2_13_1"/>
    <junction id=":I2_18_0" type="internal" x="1600.89" y="394.56" incLanes=":I2_11_0 I3I2_0 I3I2_1" intLanes=":I2_0_0 :I2_1_0 :I2_1_1 :I2_5_0 :I2_5_1 :I2_7_0 :I2_13_0 :I2_13_1 :I2_15_0"/>
    <junction id=":I2_19_0" type="internal" x="1594.56" y="399.11" incLanes=":I2_15_0 J2I2_0 J2I2_1" intLanes=":I2_1_0 :I2_1_1 :I2_3_0 :I2_4_0 :I2_5_0 :I2_5_1 :I2_9_0 :I2_9_1 :I2_11_0"/>
    <junction id=":I3_16_0" type="internal" x="1599.11" y="605.44" incLanes=":I3_3_0 I2I3_0 I2I3_1" intLanes=":I3_5_0 :I3_5_1 :I3_7_0 :I3_8_0 :I3_9_0 :I3_9_1 :I3_13_0 :I3_13_1 :I3_15_0"/>
    <junction id=":I3_17_0" type="internal" x="1605.44" y="600.89" incLanes=":I3_7_0 H3I3_0 H3I3_1" intLanes=":I3_1_0 :I3_1_1 :I3_3_0 :I3_9_0 :I3_9_1 :I3_11_0 :I3_12_0 :I3_13_0 :I3_13_1"/>
    <junction id=":I3_18_0" type="internal" x="1600.89" y="594.56" incLanes=":I3_11_0 I4I3_0 I4I3_1" intLanes=":I3_0_0 :I3_1_0 :I3_1_1 :I3_5_0 :I3_5_1 :I3_7_0 :I3_13_0 :I3_13_1 :I3_15_0"/>
    <junction id=":I3_19_0" type="internal" x="1594.56" y="599.11" incLanes=":I3_15_0 J3I3_0 J3I3_1" intLanes=":I3_1_0 :I3_1_1 :I3_3_0 :I3_4_0 :I3_5_0 :I3_5_1 :I3_9_0 :I3_9_1 :I3_11_0"/>
    <junction id=":I4_16_0" type="internal" x="1599.11" y="805.44" incLanes=":I4_3_0 I3I4_0 I3I4_1" intLanes=":I4_5_0 :I4_5_1 :I4_7_0 :I4_8_0 :I4_9_0 :I4_9_1 :I4_13_0 :I4_13_1 :I4_15_0"/>
    <junction id=":I4_17_0" type="internal" x="1605.44" y="800.89" incLanes=":I4_7_0 H4I4_0 H4I4_1" intLanes=":I4_1_0 :I4_1_1 :I4_3_0 :I4_9_0 :I4_9_1 :I4_11_0 :I4_12_0 :I4_13_0 :I4_13_1"/>
    <junction id=":I4_18_0" type="internal" x="1600.89" y="794.56" incLanes=":I4_11_0 I5I4_0 I5I4_1" intLanes=":I4_0_0 :I4_1_0 :I4_1_1 :I4_5_0 :I4_5_1 :I4_7_0 :I4_13_0 :I4_13_1 :I4_15_0"/>
    <junction id=":I4_19_0" type="internal" x="1594.56" y="799.11" incLanes=":I4_15_0 J4I4_0 J4I4_1" intLanes=":I4_1_0 :I4_1_1 :I4_3_0 :I4_4_0 :I4_5_0 :I4_5_1 :I4_9_0 :I4_9_1 :I4_11_0"/>
    <junction id=":I5_16_0" type="internal" x="1599.11" y="1005.44" incLanes=":I5_3_0 I4I5_0 I4I5_1" intLanes=":I5_5_0 :I5_5_1 :I5_7_0 :I5_8_0 :I5_9_0 :I5_9_1 :I5_13_0 :I5_13_1 :I5_15_0"/>
    <junction id=":I5_17_0" type="internal" x="1605.44" y="1000.89" incLanes=":I5_7_0 H5I5_0 H5I5_1" intLanes=":I5_1_0 :I5_1_1 :I5_3_0 :I5_9_0 :I5_9_1 :I5_11_0 :I5_12_0 :I5_13_0 :I5_13_1"/>
    <junction id=":I5_18_0" type="internal" x="1600.89" y="994.56" incLanes=":I5_11_0 I6I5_0 I6I5_1" intLanes=":I5_0_0 :I5_1_0 :I5_1_1 :I5_5_0 :I5_5_1 :I5_7_0 :I5_13_0 :I5_13_1 :I5_15_0"/>
    <junction id=":I5_19_0" type="internal" x="1594.56" y="999.11" incLanes=":I5_15_0 J5I5_0 J5I5_1" intLanes=":I5_1_0 :I5_1_1 :I5_3_0 :I5_4_0 :I5_5_0 :I5_5_1 :I5_9_0 :I5_9_1 :I5_11_0"/>
    <junction id=":I6_16_0" type="internal" x="1599.11" y="1205.44" incLanes=":I6_3_0 I5I6_0 I5I6_1" intLanes=":I6_5_0 :I6_5_1 :I6_7_0 :I6_8_0 :I6_9_0 :I6_9_1 :I6_13_0 :I6_13_1 :I6_15_0"/>
    <junction id=":I6_17_0" type="internal" x="1605.44" y="1200.89" incLanes=":I6_7_0 H6I6_0 H6I6_1" intLanes=":I6_1_0 :I6_1_1 :I6_3_0 :I6_9_0 :I6_9_1 :I6_11_0 :I6_12_0 :I6_13_0 :I6_13_1"/>
    <junction id=":I6_18_0" type="internal" x="1600.89" y="1194.56" incLanes=":I6_11_0 I7I6_0 I7I6_1" intLanes=":I6_0_0 :I6_1_0 :I6_1_1 :I6_5_0 :I6_5_1 :I6_7_0 :I6_13_0 :I6_13_1 :I6_15_0"/>
    <junction id=":I6_19_0" type="internal" x="1594.56" y="1199.11" incLanes=":I6_15_0 J6I6_0 J6I6_1" intLanes=":I6_1_0 :I6_1_1 :I6_3_0 :I6_4_0 :I6_5_0 :I6_5_1 :I6_9_0 :I6_9_1 :I6_11_0"/>
    <junction id=":I7_16_0" type="internal" x="1599.11" y="1405.44" incLanes=":I7_3_0 I6I7_0 I6I7_1" intLanes=":I7_5_0 :I7_5_1 :I7_7_0 :I7_8_0 :I7_9_0 :I7_9_1 :I7_13_0 :I7_13_1 :I7_15_0"/>
    <junction id=":I7_17_0" type="internal" x="1605.44" y="1400.89" incLanes=":I7_7_0 H7I7_0 H7I7_1" intLanes=":I7_1_0 :I7_1_1 :I7_3_0 :I7_9_0 :I7_9_1 :I7_11_0 :I7_12_0 :I7_13_0 :I7_13_1"/>
    <junction id=":I7_18_0" type="internal" x="1600.89" y="1394.56" incLanes=":I7_11_0 I8I7_0 I8I7_1" intLanes=":I7_0_0 :I7_1_0 :I7_1_1 :I7_5_0 :I7_5_1 :I7_7_0 :I7_13_0 :I7_13_1 :I7_15_0"/>
    <junction id=":I7_19_0" type="internal" x="1594.56" y="1399.11" incLanes=":I7_15_0 J7I7_0 J7I7_1" intLanes=":I7_1_0 :I7_1_1 :I7_3_0 :I7_4_0 :I7_5_0 :I7_5_1 :I7_9_0 :I7_9_1 :I7_11_0"/>
    <junction id=":I8_16_0" type="internal" x="1599.11" y="1605.44" incLanes=":I8_3_0 I7I8_0 I7I8_1" intLanes=":I8_5_0 :I8_5_1 :I8_7_0 :I8_8_0 :I8_9_0 :I8_9_1 :I8_13_0 :I8_13_1 :I8_15_0"/>
    <junction id=":I8_17_0" type="internal" x="1605.44" y="1600.89" incLanes=":I8_7_0 H8I8_0 H8I8_1" intLanes=":I8_1_0 :I8_1_1 :I8_3_0 :I8_9_0 :I8_9_1 :I8_11_0 :I8_12_0 :I8_13_0 :I8_13_1"/>
    <junction id=":I8_18_0" type="internal" x="1600.89" y="1594.56" incLanes=":I8_11_0 I9I8_0 I9I8_1" intLanes=":I8_0_0 :I8_1_0 :I8_1_1 :I8_5_0 :I8_5_1 :I8_7_0 :I8_13_0 :I8_13_1 :I8_15_0"/>
    <junction id=":I8_19_0" type="internal" x="1594.56" y="1599.11" incLanes=":I8_15_0 J8I8_0 J8I8_1" intLanes=":I8_1_0 :I8_1_1 :I8_3_0 :I8_4_0 :I8_5_0 :I8_5_1 :I8_9_0 :I8_9_1 :I8_11_0"/>
    <junction id=":I9_9_0" type="internal" x="1605.44" y="1800.89" incLanes=":I9_2_0 H9I9_0 H9I9_1" intLanes=":I9_5_0 :I9_7_0 :I9_7_1"/>
    <junction id=":J1_9_0" type="internal" x="1800.89" y="194.56" incLanes=":J1_5_0 J2J1_0 J2J1_1" intLanes=":J1_1_0 :J1_1_1 :J1_8_0"/>
    <junction id=":J2_9_0" type="internal" x="1800.89" y="394.56" incLanes=":J2_5_0 J3J2_0 J3J2_1" intLanes=":J2_1_0 :J2_1_1 :J2_8_0"/>
    <junction id=":J3_9_0" type="internal" x="1800.89" y="594.56" incLanes=":J3_5_0 J4J3_0 J4J3_1" intLanes=":J3_1_0 :J3_1_1 :J3_8_0"/>
    <junction id=":J4_9_0" type="internal" x="1800.89" y="794.56" incLanes=":J4_5_0 J5J4_0 J5J4_1" intLanes=":J4_1_0 :J4_1_1 :J4_8_0"/>
    <junction id=":J5_9_0" type="internal" x="1800.89" y="994.56" incLanes=":J5_5_0 J6J5_0 J6J5_1" intLanes=":J5_1_0 :J5_1_1 :J5_8_0"/>
    <junction id=":J6_9_0" type="internal" x="1800.89" y="1194.56" incLanes=":J6_5_0 J7J6_0 J7J6_1" intLanes=":J6_1_0 :J6_1_1 :J6_8_0"/>
    <junction id=":J7_9_0" type="internal" x="1800.89" y="1394.56" incLanes=":J7_5_0 J8J7_0 J8J7_1" intLanes=":J7_1_0 :J7_1_1 :J7_8_0"/>
    <junction id=":J8_9_0" type="internal" x="1800.89" y="1594.56" incLanes=":J8_5_0 J9J8_0 J9J8_1" intLanes=":J8_1_0 :J8_1_1 :J8_8_0"/>
    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" tl="A0" linkIndex="1" dir="l" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_7_1" tl="A2" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_7_1" tl="A3" linkIndex="8" dir="s" state="O"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_6_0" tl="A4" linkIndex="6" dir="r" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_7_0" tl="A4" linkIndex="7" dir="s" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_7_1" tl="A4" linkIndex="8" dir="s" state="O"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0" via=":A5_6_0" tl="A5" linkIndex="6" dir="r" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_7_0" tl="A5" linkIndex="7" dir="s" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="1" toLane="1" via=":A5_7_1" tl="A5" linkIndex="8" dir="s" state="O"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_12_0" tl="B4" linkIndex="12" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_13_0" tl="B4" linkIndex="13" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_1" tl="B4" linkIndex="14" dir="s" state="o"/>
    <connection from="A4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_15_0" tl="B4" linkIndex="15" dir="l" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="s" state="O"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="A5A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_0" tl="A4" linkIndex="2" dir="l" state="o"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_6_0" tl="A6" linkIndex="6" dir="r" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_7_0" tl="A6" linkIndex="7" dir="s" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="1" toLane="1" via=":A6_7_1" tl="A6" linkIndex="8" dir="s" state="O"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_12_0" tl="B5" linkIndex="12" dir="r" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_13_0" tl="B5" linkIndex="13" dir="s" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_13_1" tl="B5" linkIndex="14" dir="s" state="o"/>
    <connection from="A5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_15_0" tl="B5" linkIndex="15" dir="l" state="o"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" tl="A5" linkIndex="0" dir="s" state="O"/>
    <connection from="A6A5" to="A5A4" fromLane="1" toLane="1" via=":A5_0_1" tl="A5" linkIndex="1" dir="s" state="O"/>
    <connection from="A6A5" to="A5B5" fromLane="1" toLane="1" via=":A5_2_0" tl="A5" linkIndex="2" dir="l" state="o"/>
    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0" via=":A7_6_0" tl="A7" linkIndex="6" dir="r" state="O"/>
    <connection from="A6A7" to="A7A8" fromLane="0" toLane="0" via=":A7_7_0" tl="A7" linkIndex="7" dir="s" state="O"/>
    <connection from="A6A7" to="A7A8" fromLane="1" toLane="1" via=":A7_7_1" tl="A7" linkIndex="8" dir="s" state="O"/>
    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_12_0" tl="B6" linkIndex="12" dir="r" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_13_0" tl="B6" linkIndex="13" dir="s" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_13_1" tl="B6" linkIndex="14" dir="s" state="o"/>
    <connection from="A6B6" to="B6B7" fromLane="1" toLane="1" via=":B6_15_0" tl="B6" linkIndex="15" dir="l" state="o"/>
    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0" via=":A6_0_0" tl="A6" linkIndex="0" dir="s" state="O"/>
    <connection from="A7A6" to="A6A5" fromLane="1" toLane="1" via=":A6_0_1" tl="A6" linkIndex="1" dir="s" state="O"/>
    <connection from="A7A6" to="A6B6" fromLane="1" toLane="1" via=":A6_2_0" tl="A6" linkIndex="2" dir="l" state="o"/>
    <connection from="A7A8" to="A8B8" fromLane="0" toLane="0" via=":A8_6_0" tl="A8" linkIndex="6" dir="r" state="O"/>
    <connection from="A7A8" to="A8A9" fromLane="0" toLane="0" via=":A8_7_0" tl="A8" linkIndex="7" dir="s" state="O"/>
    <connection from="A7A8" to="A8A9" fromLane="1" toLane="1" via=":A8_7_1" tl="A8" linkIndex="8" dir="s" state="O"/>
    <connection from="A7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_12_0" tl="B7" linkIndex="12" dir="r" state="o"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_13_0" tl="B7" linkIndex="13" dir="s" state="o"/>
    <connection from="A7B7" to="B7C7" fromLane="1" toLane="1" via=":B7_13_1" tl="B7" linkIndex="14" dir="s" state="o"/>
    <connection from="A7B7" to="B7B8" fromLane="1" toLane="1" via=":B7_15_0" tl="B7" linkIndex="15" dir="l" state="o"/>
    <connection from="A8A7" to="A7A6" fromLane="0" toLane="0" via=":A7_0_0" tl="A7" linkIndex="0" dir="s" state="O"/>
    <connection from="A8A7" to="A7A6" fromLane="1" toLane="1" via=":A7_0_1" tl="A7" linkIndex="1" dir="s" state="O"/>
    <connection from="A8A7" to="A7B7" fromLane="1" toLane="1" via=":A7_2_0" tl="A7" linkIndex="2" dir="l" state="o"/>
    <connection from="A8A9" to="A9B9" fromLane="0" toLane="0" via=":A9_2_0" tl="A9" linkIndex="2" dir="r" state="O"/>
    <connection from="A8A9" to="A9B9" fromLane="1" toLane="1" via=":A9_2_1" tl="A9" linkIndex="3" dir="r" state="O"/>
    <connection from="A8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_12_0" tl="B8" linkIndex="12" dir="r" state="o"/>
    <connection from="A8B8" to="B8C8" fromLane="0" toLane="0" via=":B8_13_0" tl="B8" linkIndex="13" dir="s" state="o"/>
    <connection from="A8B8" to="B8C8" fromLane="1" toLane="1" via=":B8_13_1" tl="B8" linkIndex="14" dir="s" state="o"/>
    <connection from="A8B8" to="B8B9" fromLane="1" toLane="1" via=":B8_15_0" tl="B8" linkIndex="15" dir="l" state="o"/>
    <connection from="A9A8" to="A8A7" fromLane="0" toLane="0" via=":A8_0_0" tl="A8" linkIndex="0" dir="s" state="O"/>
    <connection from="A9A8" to="A8A7" fromLane="1" toLane="1" via=":A8_0_1" tl="A8" linkIndex="1" dir="s" state="O"/>
    <connection from="A9A8" to="A8B8" fromLane="1" toLane="1" via=":A8_2_0" tl="A8" linkIndex="2" dir="l" state="o"/>
    <connection from="A9B9" to="B9B8" fromLane="0" toLane="0" via=":B9_6_0" tl="B9" linkIndex="6" dir="r" state="O"/>
    <connection from="A9B9" to="B9C9" fromLane="0" toLane="0" via=":B9_7_0" tl="B9" linkIndex="7" dir="s" state="O"/>
    <connection from="A9B9" to="B9C9" fromLane="1" toLane="1" via=":B9_7_1" tl="B9" linkIndex="8" dir="s" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="r" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" tl="A0" linkIndex="3" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="O"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_3_1" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="s" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_9_1" tl="B4" linkIndex="10" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0" via=":A4_3_0" tl="A4" linkIndex="3" dir="r" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="1" toLane="1" via=":A4_3_1" tl="A4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_5_0" tl="A4" linkIndex="5" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_8_0" tl="B5" linkIndex="8" dir="r" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_9_0" tl="B5" linkIndex="9" dir="s" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_9_1" tl="B5" linkIndex="10" dir="s" state="O"/>
    <connection from="B4B5" to="B5A5" fromLane="1" toLane="1" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_13_0" tl="C4" linkIndex="13" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_1" tl="C4" linkIndex="14" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_15_0" tl="C4" linkIndex="15" dir="l" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_3_0" tl="A5" linkIndex="3" dir="r" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="1" toLane="1" via=":A5_3_1" tl="A5" linkIndex="4" dir="r" state="o"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1" via=":A5_5_0" tl="A5" linkIndex="5" dir="l" state="o"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_8_0" tl="B6" linkIndex="8" dir="r" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_9_0" tl="B6" linkIndex="9" dir="s" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_9_1" tl="B6" linkIndex="10" dir="s" state="O"/>
    <connection from="B5B6" to="B6A6" fromLane="1" toLane="1" via=":B6_11_0" tl="B6" linkIndex="11" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_12_0" tl="C5" linkIndex="12" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_13_0" tl="C5" linkIndex="13" dir="s" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_13_1" tl="C5" linkIndex="14" dir="s" state="o"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_15_0" tl="C5" linkIndex="15" dir="l" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0" via=":A6_3_0" tl="A6" linkIndex="3" dir="r" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="1" toLane="1" via=":A6_3_1" tl="A6" linkIndex="4" dir="r" state="o"/>
    <connection from="B6A6" to="A6A5" fromLane="1" toLane="1" via=":A6_5_0" tl="A6" linkIndex="5" dir="l" state="o"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="O"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_3_0" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_8_0" tl="B7" linkIndex="8" dir="r" state="O"/>
    <connection from="B6B7" to="B7B8" fromLane="0" toLane="0" via=":B7_9_0" tl="B7" linkIndex="9" dir="s" state="O"/>
    <connection from="B6B7" to="B7B8" fromLane="1" toLane="1" via=":B7_9_1" tl="B7" linkIndex="10" dir="s" state="O"/>
    <connection from="B6B7" to="B7A7" fromLane="1" toLane="1" via=":B7_11_0" tl="B7" linkIndex="11" dir="l" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_12_0" tl="C6" linkIndex="12" dir="r" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_13_0" tl="C6" linkIndex="13" dir="s" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_13_1" tl="C6" linkIndex="14" dir="s" state="o"/>
    <connection from="B6C6" to="C6C7" fromLane="1" toLane="1" via=":C6_15_0" tl="C6" linkIndex="15" dir="l" state="o"/>
    <connection from="B7A7" to="A7A8" fromLane="0" toLane="0" via=":A7_3_0" tl="A7" linkIndex="3" dir="r" state="o"/>
    <connection from="B7A7" to="A7A8" fromLane="1" toLane="1" via=":A7_3_1" tl="A7" linkIndex="4" dir="r" state="o"/>
    <connection from="B7A7" to="A7A6" fromLane="1" toLane="1" via=":A7_5_0" tl="A7" linkIndex="5" dir="l" state="o"/>
    <connection from="B7B6" to="B6A6" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="s" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_1" tl="B6" linkIndex="2" dir="s" state="O"/>
    <connection from="B7B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" tl="B6" linkIndex="3" dir="l" state="o"/>
    <connection from="B7B8" to="B8C8" fromLane="0" toLane="0" via=":B8_8_0" tl="B8" linkIndex="8" dir="r" state="O"/>
    <connection from="B7B8" to="B8B9" fromLane="0" toLane="0" via=":B8_9_0" tl="B8" linkIndex="9" dir="s" state="O"/>
    <connection from="B7B8" to="B8B9" fromLane="1" toLane="1" via=":B8_9_1" tl="B8" linkIndex="10" dir="s" state="O"/>
    <connection from="B7B8" to="B8A8" fromLane="1" toLane="1" via=":B8_11_0" tl="B8" linkIndex="11" dir="l" state="o"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_12_0" tl="C7" linkIndex="12" dir="r" state="o"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_13_0" tl="C7" linkIndex="13" dir="s" state="o"/>
    <connection from="B7C7" to="C7D7" fromLane="1" toLane="1" via=":C7_13_1" tl="C7" linkIndex="14" dir="s" state="o"/>
    <connection from="B7C7" to="C7C8" fromLane="1" toLane="1" via=":C7_15_0" tl="C7" linkIndex="15" dir="l" state="o"/>
    <connection from="B8A8" to="A8A9" fromLane="0" toLane="0" via=":A8_3_0" tl="A8" linkIndex="3" dir="r" state="o"/>
    <connection from="B8A8" to="A8A9" fromLane="1" toLane="1" via=":A8_3_1" tl="A8" linkIndex="4" dir="r" state="o"/>
    <connection from="B8A8" to="A8A7" fromLane="1" toLane="1" via=":A8_5_0" tl="A8" linkIndex="5" dir="l" state="o"/>
    <connection from="B8B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" tl="B7" linkIndex="0" dir="r" state="O"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_1_0" tl="B7" linkIndex="1" dir="s" state="O"/>
    <connection from="B8B7" to="B7B6" fromLane="1" toLane="1" via=":B7_1_1" tl="B7" linkIndex="2" dir="s" state="O"/>
    <connection from="B8B7" to="B7C7" fromLane="1" toLane="1" via=":B7_3_0" tl="B7" linkIndex="3" dir="l" state="o"/>
    <connection from="B8B9" to="B9C9" fromLane="0" toLane="0" via=":B9_3_0" tl="B9" linkIndex="3" dir="r" state="o"/>
    <connection from="B8B9" to="B9C9" fromLane="1" toLane="1" via=":B9_3_1" tl="B9" linkIndex="4" dir="r" state="o"/>
    <connection from="B8B9" to="B9A9" fromLane="1" toLane="1" via=":B9_5_0" tl="B9" linkIndex="5" dir="l" state="o"/>
    <connection from="B8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_12_0" tl="C8" linkIndex="12" dir="r" state="o"/>
    <connection from="B8C8" to="C8D8" fromLane="0" toLane="0" via=":C8_13_0" tl="C8" linkIndex="13" dir="s" state="o"/>
    <connection from="B8C8" to="C8D8" fromLane="1" toLane="1" via=":C8_13_1" tl="C8" linkIndex="14" dir="s" state="o"/>
    <connection from="B8C8" to="C8C9" fromLane="1" toLane="1" via=":C8_15_0" tl="C8" linkIndex="15" dir="l" state="o"/>
    <connection from="B9A9" to="A9A8" fromLane="0" toLane="0" via=":A9_0_0" tl="A9" linkIndex="0" dir="l" state="O"/>
    <connection from="B9A9" to="A9A8" fromLane="1" toLane="1" via=":A9_0_1" tl="A9" linkIndex="1" dir="l" state="O"/>
    <connection from="B9B8" to="B8A8" fromLane="0" toLane="0" via=":B8_0_0" tl="B8" linkIndex="0" dir="r" state="O"/>
    <connection from="B9B8" to="B8B7" fromLane="0" toLane="0" via=":B8_1_0" tl="B8" linkIndex="1" dir="s" state="O"/>
    <connection from="B9B8" to="B8B7" fromLane="1" toLane="1" via=":B8_1_1" tl="B8" linkIndex="2" dir="s" state="O"/>
    <connection from="B9B8" to="B8C8" fromLane="1" toLane="1" via=":B8_3_0" tl="B8" linkIndex="3" dir="l" state="o"/>
    <connection from="B9C9" to="C9C8" fromLane="0" toLane="0" via=":C9_6_0" tl="C9" linkIndex="6" dir="r" state="O"/>
    <connection from="B9C9" to="C9D9" fromLane="0" toLane="0" via=":C9_7_0" tl="C9" linkIndex="7" dir="s" state="O"/>
    <connection from="B9C9" to="C9D9" fromLane="1" toLane="1" via=":C9_7_1" tl="C9" linkIndex="8" dir="s" state="O"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_1" tl="B0" linkIndex="5" dir="s" state="O"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="s" state="O"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_6_1" tl="D0" linkIndex="7" dir="s" state="O"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="r" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_9_0" tl="C4" linkIndex="9" dir="s" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_1" tl="C4" linkIndex="10" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_1" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_8_0" tl="C5" linkIndex="8" dir="r" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_9_0" tl="C5" linkIndex="9" dir="s" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_9_1" tl="C5" linkIndex="10" dir="s" state="O"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_12_0" tl="D4" linkIndex="12" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_13_0" tl="D4" linkIndex="13" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_1" tl="D4" linkIndex="14" dir="s" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_15_0" tl="D4" linkIndex="15" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="r" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="s" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_5_1" tl="B5" linkIndex="6" dir="s" state="o"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_7_0" tl="B5" linkIndex="7" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_8_0" tl="C6" linkIndex="8" dir="r" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_9_0" tl="C6" linkIndex="9" dir="s" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="1" toLane="1" via=":C6_9_1" tl="C6" linkIndex="10" dir="s" state="O"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_11_0" tl="C6" linkIndex="11" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_12_0" tl="D5" linkIndex="12" dir="r" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_13_0" tl="D5" linkIndex="13" dir="s" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_13_1" tl="D5" linkIndex="14" dir="s" state="o"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_15_0" tl="D5" linkIndex="15" dir="l" state="o"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_4_0" tl="B6" linkIndex="4" dir="r" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0" via=":B6_5_0" tl="B6" linkIndex="5" dir="s" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="1" toLane="1" via=":B6_5_1" tl="B6" linkIndex="6" dir="s" state="o"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_7_0" tl="B6" linkIndex="7" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_8_0" tl="C7" linkIndex="8" dir="r" state="O"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="0" via=":C7_9_0" tl="C7" linkIndex="9" dir="s" state="O"/>
    <connection from="C6C7" to="C7C8" fromLane="1" toLane="1" via=":C7_9_1" tl="C7" linkIndex="10" dir="s" state="O"/>
    <connection from="C6C7" to="C7B7" fromLane="1" toLane="1" via=":C7_11_0" tl="C7" linkIndex="11" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_12_0" tl="D6" linkIndex="12" dir="r" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_13_0" tl="D6" linkIndex="13" dir="s" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_13_1" tl="D6" linkIndex="14" dir="s" state="o"/>
    <connection from="C6D6" to="D6D7" fromLane="1" toLane="1" via=":D6_15_0" tl="D6" linkIndex="15" dir="l" state="o"/>
    <connection from="C7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_4_0" tl="B7" linkIndex="4" dir="r" state="o"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_5_0" tl="B7" linkIndex="5" dir="s" state="o"/>
    <connection from="C7B7" to="B7A7" fromLane="1" toLane="1" via=":B7_5_1" tl="B7" linkIndex="6" dir="s" state="o"/>
    <connection from="C7B7" to="B7B6" fromLane="1" toLane="1" via=":B7_7_0" tl="B7" linkIndex="7" dir="l" state="o"/>
    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="s" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_1" tl="C6" linkIndex="2" dir="s" state="O"/>
    <connection from="C7C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="l" state="o"/>
    <connection from="C7C8" to="C8D8" fromLane="0" toLane="0" via=":C8_8_0" tl="C8" linkIndex="8" dir="r" state="O"/>
    <connection from="C7C8" to="C8C9" fromLane="0" toLane="0" via=":C8_9_0" tl="C8" linkIndex="9" dir="s" state="O"/>
    <connection from="C7C8" to="C8C9" fromLane="1" toLane="1" via=":C8_9_1" tl="C8" linkIndex="10" dir="s" state="O"/>
    <connection from="C7C8" to="C8B8" fromLane="1" toLane="1" via=":C8_11_0" tl="C8" linkIndex="11" dir="l" state="o"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_12_0" tl="D7" linkIndex="12" dir="r" state="o"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_13_0" tl="D7" linkIndex="13" dir="s" state="o"/>
    <connection from="C7D7" to="D7E7" fromLane="1" toLane="1" via=":D7_13_1" tl="D7" linkIndex="14" dir="s" state="o"/>
    <connection from="C7D7" to="D7D8" fromLane="1" toLane="1" via=":D7_15_0" tl="D7" linkIndex="15" dir="l" state="o"/>
    <connection from="C8B8" to="B8B9" fromLane="0" toLane="0" via=":B8_4_0" tl="B8" linkIndex="4" dir="r" state="o"/>
    <connection from="C8B8" to="B8A8" fromLane="0" toLane="0" via=":B8_5_0" tl="B8" linkIndex="5" dir="s" state="o"/>
    <connection from="C8B8" to="B8A8" fromLane="1" toLane="1" via=":B8_5_1" tl="B8" linkIndex="6" dir="s" state="o"/>
    <connection from="C8B8" to="B8B7" fromLane="1" toLane="1" via=":B8_7_0" tl="B8" linkIndex="7" dir="l" state="o"/>
    <connection from="C8C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" tl="C7" linkIndex="0" dir="r" state="O"/>
    <connection from="C8C7" to="C7C6" fromLane="0" toLane="0" via=":C7_1_0" tl="C7" linkIndex="1" dir="s" state="O"/>
    <connection from="C8C7" to="C7C6" fromLane="1" toLane="1" via=":C7_1_1" tl="C7" linkIndex="2" dir="s" state="O"/>
    <connection from="C8C7" to="C7D7" fromLane="1" toLane="1" via=":C7_3_0" tl="C7" linkIndex="3" dir="l" state="o"/>
    <connection from="C8C9" to="C9D9" fromLane="0" toLane="0" via=":C9_3_0" tl="C9" linkIndex="3" dir="r" state="o"/>
    <connection from="C8C9" to="C9D9" fromLane="1" toLane="1" via=":C9_3_1" tl="C9" linkIndex="4" dir="r" state="o"/>
    <connection from="C8C9" to="C9B9" fromLane="1" toLane="1" via=":C9_5_0" tl="C9" linkIndex="5" dir="l" state="o"/>
    <connection from="C8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_12_0" tl="D8" linkIndex="12" dir="r" state="o"/>
    <connection from="C8D8" to="D8E8" fromLane="0" toLane="0" via=":D8_13_0" tl="D8" linkIndex="13" dir="s" state="o"/>
    <connection from="C8D8" to="D8E8" fromLane="1" toLane="1" via=":D8_13_1" tl="D8" linkIndex="14" dir="s" state="o"/>
    <connection from="C8D8" to="D8D9" fromLane="1" toLane="1" via=":D8_15_0" tl="D8" linkIndex="15" dir="l" state="o"/>
    <connection from="C9B9" to="B9A9" fromLane="0" toLane="0" via=":B9_0_0" tl="B9" linkIndex="0" dir="s" state="O"/>
    <connection from="C9B9" to="B9A9" fromLane="1" toLane="1" via=":B9_0_1" tl="B9" linkIndex="1" dir="s" state="O"/>
    <connection from="C9B9" to="B9B8" fromLane="1" toLane="1" via=":B9_2_0" tl="B9" linkIndex="2" dir="l" state="o"/>
    <connection from="C9C8" to="C8B8" fromLane="0" toLane="0" via=":C8_0_0" tl="C8" linkIndex="0" dir="r" state="O"/>
    <connection from="C9C8" to="C8C7" fromLane="0" toLane="0" via=":C8_1_0" tl="C8" linkIndex="1" dir="s" state="O"/>
    <connection from="C9C8" to="C8C7" fromLane="1" toLane="1" via=":C8_1_1" tl="C8" linkIndex="2" dir="s" state="O"/>
    <connection from="C9C8" to="C8D8" fromLane="1" toLane="1" via=":C8_3_0" tl="C8" linkIndex="3" dir="l" state="o"/>
    <connection from="C9D9" to="D9D8" fromLane="0" toLane="0" via=":D9_6_0" tl="D9" linkIndex="6" dir="r" state="O"/>
    <connection from="C9D9" to="D9E9" fromLane="0" toLane="0" via=":D9_7_0" tl="D9" linkIndex="7" dir="s" state="O"/>
    <connection from="C9D9" to="D9E9" fromLane="1" toLane="1" via=":D9_7_1" tl="D9" linkIndex="8" dir="s" state="O"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_1" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_6_0" tl="E0" linkIndex="6" dir="s" state="O"/>
    <connection from="D0E0" to="E0F0" fromLane="1" toLane="1" via=":E0_6_1" tl="E0" linkIndex="7" dir="s" state="O"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_8_0" tl="E0" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" tl="D0" linkIndex="1" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" tl="E2" linkIndex="12" dir="r" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_13_0" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="1" toLane="1" via=":E2_13_1" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="r" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="s" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_9_1" tl="D4" linkIndex="10" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" tl="E3" linkIndex="12" dir="r" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="0" toLane="0" via=":E3_13_0" tl="E3" linkIndex="13" dir="s" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="1" toLane="1" via=":E3_13_1" tl="E3" linkIndex="14" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_15_0" tl="E3" linkIndex="15" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_8_0" tl="D5" linkIndex="8" dir="r" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_9_0" tl="D5" linkIndex="9" dir="s" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_9_1" tl="D5" linkIndex="10" dir="s" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_11_0" tl="D5" linkIndex="11" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_12_0" tl="E4" linkIndex="12" dir="r" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_13_0" tl="E4" linkIndex="13" dir="s" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="1" toLane="1" via=":E4_13_1" tl="E4" linkIndex="14" dir="s" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_15_0" tl="E4" linkIndex="15" dir="l" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="r" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="s" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_5_1" tl="C5" linkIndex="6" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_8_0" tl="D6" linkIndex="8" dir="r" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_9_0" tl="D6" linkIndex="9" dir="s" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="1" toLane="1" via=":D6_9_1" tl="D6" linkIndex="10" dir="s" state="O"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_11_0" tl="D6" linkIndex="11" dir="l" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_12_0" tl="E5" linkIndex="12" dir="r" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_13_0" tl="E5" linkIndex="13" dir="s" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="1" toLane="1" via=":E5_13_1" tl="E5" linkIndex="14" dir="s" state="o"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1" via=":E5_15_0" tl="E5" linkIndex="15" dir="l" state="o"/>
    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_4_0" tl="C6" linkIndex="4" dir="r" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="s" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_5_1" tl="C6" linkIndex="6" dir="s" state="o"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_7_0" tl="C6" linkIndex="7" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="s" state="O"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="l" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_8_0" tl="D7" linkIndex="8" dir="r" state="O"/>
    <connection from="D6D7" to="D7D8" fromLane="0" toLane="0" via=":D7_9_0" tl="D7" linkIndex="9" dir="s" state="O"/>
    <connection from="D6D7" to="D7D8" fromLane="1" toLane="1" via=":D7_9_1" tl="D7" linkIndex="10" dir="s" state="O"/>
    <connection from="D6D7" to="D7C7" fromLane="1" toLane="1" via=":D7_11_0" tl="D7" linkIndex="11" dir="l" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_12_0" tl="E6" linkIndex="12" dir="r" state="o"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_13_0" tl="E6" linkIndex="13" dir="s" state="o"/>
    <connection from="D6E6" to="E6F6" fromLane="1" toLane="1" via=":E6_13_1" tl="E6" linkIndex="14" dir="s" state="o"/>
    <connection from="D6E6" to="E6E7" fromLane="1" toLane="1" via=":E6_15_0" tl="E6" linkIndex="15" dir="l" state="o"/>
    <connection from="D7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_4_0" tl="C7" linkIndex="4" dir="r" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_5_0" tl="C7" linkIndex="5" dir="s" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_5_1" tl="C7" linkIndex="6" dir="s" state="o"/>
    <connection from="D7C7" to="C7C6" fromLane="1" toLane="1" via=":C7_7_0" tl="C7" linkIndex="7" dir="l" state="o"/>
    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="s" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="s" state="O"/>
    <connection from="D7D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_0" tl="D6" linkIndex="3" dir="l" state="o"/>
    <connection from="D7D8" to="D8E8" fromLane="0" toLane="0" via=":D8_8_0" tl="D8" linkIndex="8" dir="r" state="O"/>
    <connection from="D7D8" to="D8D9" fromLane="0" toLane="0" via=":D8_9_0" tl="D8" linkIndex="9" dir="s" state="O"/>
    <connection from="D7D8" to="D8D9" fromLane="1" toLane="1" via=":D8_9_1" tl="D8" linkIndex="10" dir="s" state="O"/>
    <connection from="D7D8" to="D8C8" fromLane="1" toLane="1" via=":D8_11_0" tl="D8" linkIndex="11" dir="l" state="o"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_12_0" tl="E7" linkIndex="12" dir="r" state="o"/>
    <connection from="D7E7" to="E7F7" fromLane="0" toLane="0" via=":E7_13_0" tl="E7" linkIndex="13" dir="s" state="o"/>
    <connection from="D7E7" to="E7F7" fromLane="1" toLane="1" via=":E7_13_1" tl="E7" linkIndex="14" dir="s" state="o"/>
    <connection from="D7E7" to="E7E8" fromLane="1" toLane="1" via=":E7_15_0" tl="E7" linkIndex="15" dir="l" state="o"/>
    <connection from="D8C8" to="C8C9" fromLane="0" toLane="0" via=":C8_4_0" tl="C8" linkIndex="4" dir="r" state="o"/>
    <connection from="D8C8" to="C8B8" fromLane="0" toLane="0" via=":C8_5_0" tl="C8" linkIndex="5" dir="s" state="o"/>
    <connection from="D8C8" to="C8B8" fromLane="1" toLane="1" via=":C8_5_1" tl="C8" linkIndex="6" dir="s" state="o"/>
    <connection from="D8C8" to="C8C7" fromLane="1" toLane="1" via=":C8_7_0" tl="C8" linkIndex="7" dir="l" state="o"/>
    <connection from="D8D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" tl="D7" linkIndex="0" dir="r" state="O"/>
    <connection from="D8D7" to="D7D6" fromLane="0" toLane="0" via=":D7_1_0" tl="D7" linkIndex="1" dir="s" state="O"/>
    <connection from="D8D7" to="D7D6" fromLane="1" toLane="1" via=":D7_1_1" tl="D7" linkIndex="2" dir="s" state="O"/>
    <connection from="D8D7" to="D7E7" fromLane="1" toLane="1" via=":D7_3_0" tl="D7" linkIndex="3" dir="l" state="o"/>
    <connection from="D8D9" to="D9E9" fromLane="0" toLane="0" via=":D9_3_0" tl="D9" linkIndex="3" dir="r" state="o"/>
    <connection from="D8D9" to="D9E9" fromLane="1" toLane="1" via=":D9_3_1" tl="D9" linkIndex="4" dir="r" state="o"/>
    <connection from="D8D9" to="D9C9" fromLane="1" toLane="1" via=":D9_5_0" tl="D9" linkIndex="5" dir="l" state="o"/>
    <connection from="D8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_12_0" tl="E8" linkIndex="12" dir="r" state="o"/>
    <connection from="D8E8" to="E8F8" fromLane="0" toLane="0" via=":E8_13_0" tl="E8" linkIndex="13" dir="s" state="o"/>
    <connection from="D8E8" to="E8F8" fromLane="1" toLane="1" via=":E8_13_1" tl="E8" linkIndex="14" dir="s" state="o"/>
    <connection from="D8E8" to="E8E9" fromLane="1" toLane="1" via=":E8_15_0" tl="E8" linkIndex="15" dir="l" state="o"/>
    <connection from="D9C9" to="C9B9" fromLane="0" toLane="0" via=":C9_0_0" tl="C9" linkIndex="0" dir="s" state="O"/>
    <connection from="D9C9" to="C9B9" fromLane="1" toLane="1" via=":C9_0_1" tl="C9" linkIndex="1" dir="s" state="O"/>
    <connection from="D9C9" to="C9C8" fromLane="1" toLane="1" via=":C9_2_0" tl="C9" linkIndex="2" dir="l" state="o"/>
    <connection from="D9D8" to="D8C8" fromLane="0" toLane="0" via=":D8_0_0" tl="D8" linkIndex="0" dir="r" state="O"/>
    <connection from="D9D8" to="D8D7" fromLane="0" toLane="0" via=":D8_1_0" tl="D8" linkIndex="1" dir="s" state="O"/>
    <connection from="D9D8" to="D8D7" fromLane="1" toLane="1" via=":D8_1_1" tl="D8" linkIndex="2" dir="s" state="O"/>
    <connection from="D9D8" to="D8E8" fromLane="1" toLane="1" via=":D8_3_0" tl="D8" linkIndex="3" dir="l" state="o"/>
    <connection from="D9E9" to="E9E8" fromLane="0" toLane="0" via=":E9_6_0" tl="E9" linkIndex="6" dir="r" state="O"/>
    <connection from="D9E9" to="E9F9" fromLane="0" toLane="0" via=":E9_7_0" tl="E9" linkIndex="7" dir="s" state="O"/>
    <connection from="D9E9" to="E9F9" fromLane="1" toLane="1" via=":E9_7_1" tl="E9" linkIndex="8" dir="s" state="O"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_4_1" tl="D0" linkIndex="5" dir="s" state="O"/>
    <connection from="E0E1" to="E1F1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E0F0" to="F0G0" fromLane="0" toLane="0" via=":F0_6_0" tl="F0" linkIndex="6" dir="s" state="O"/>
    <connection from="E0F0" to="F0G0" fromLane="1" toLane="1" via=":F0_6_1" tl="F0" linkIndex="7" dir="s" state="O"/>
    <connection from="E0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_8_0" tl="F0" linkIndex="8" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_1" tl="E0" linkIndex="1" dir="r" state="o"/>
    <connection from="E1E0" to="E0F0" fromLane="1" toLane="1" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="o"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_1" tl="E2" linkIndex="10" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="E1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_12_0" tl="F1" linkIndex="12" dir="r" state="o"/>
    <connection from="E1F1" to="F1G1" fromLane="0" toLane="0" via=":F1_13_0" tl="F1" linkIndex="13" dir="s" state="o"/>
    <connection from="E1F1" to="F1G1" fromLane="1" toLane="1" via=":F1_13_1" tl="F1" linkIndex="14" dir="s" state="o"/>
    <connection from="E1F1" to="F1F2" fromLane="1" toLane="1" via=":F1_15_0" tl="F1" linkIndex="15" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1" to="E1F1" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E3" to="E3F3" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="r" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_9_0" tl="E3" linkIndex="9" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_1" tl="E3" linkIndex="10" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_12_0" tl="F2" linkIndex="12" dir="r" state="o"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="0" via=":F2_13_0" tl="F2" linkIndex="13" dir="s" state="o"/>
    <connection from="E2F2" to="F2G2" fromLane="1" toLane="1" via=":F2_13_1" tl="F2" linkIndex="14" dir="s" state="o"/>
    <connection from="E2F2" to="F2F3" fromLane="1" toLane="1" via=":F2_15_0" tl="F2" linkIndex="15" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2" to="E2F2" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_9_0" tl="E4" linkIndex="9" dir="s" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_9_1" tl="E4" linkIndex="10" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_12_0" tl="F3" linkIndex="12" dir="r" state="o"/>
    <connection from="E3F3" to="F3G3" fromLane="0" toLane="0" via=":F3_13_0" tl="F3" linkIndex="13" dir="s" state="o"/>
    <connection from="E3F3" to="F3G3" fromLane="1" toLane="1" via=":F3_13_1" tl="F3" linkIndex="14" dir="s" state="o"/>
    <connection from="E3F3" to="F3F4" fromLane="1" toLane="1" via=":F3_15_0" tl="F3" linkIndex="15" dir="l" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_1" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_7_0" tl="D4" linkIndex="7" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E3" to="E3F3" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="E4E5" to="E5F5" fromLane="0" toLane="0" via=":E5_8_0" tl="E5" linkIndex="8" dir="r" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_9_0" tl="E5" linkIndex="9" dir="s" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_9_1" tl="E5" linkIndex="10" dir="s" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_11_0" tl="E5" linkIndex="11" dir="l" state="o"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_12_0" tl="F4" linkIndex="12" dir="r" state="o"/>
    <connection from="E4F4" to="F4G4" fromLane="0" toLane="0" via=":F4_13_0" tl="F4" linkIndex="13" dir="s" state="o"/>
    <connection from="E4F4" to="F4G4" fromLane="1" toLane="1" via=":F4_13_1" tl="F4" linkIndex="14" dir="s" state="o"/>
    <connection from="E4F4" to="F4F5" fromLane="1" toLane="1" via=":F4_15_0" tl="F4" linkIndex="15" dir="l" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_4_0" tl="D5" linkIndex="4" dir="r" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_5_0" tl="D5" linkIndex="5" dir="s" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_5_1" tl="D5" linkIndex="6" dir="s" state="o"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_7_0" tl="D5" linkIndex="7" dir="l" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="E5E4" to="E4F4" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>
    <connection from="E5E6" to="E6F6" fromLane="0" toLane="0" via=":E6_8_0" tl="E6" linkIndex="8" dir="r" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_9_0" tl="E6" linkIndex="9" dir="s" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="1" toLane="1" via=":E6_9_1" tl="E6" linkIndex="10" dir="s" state="O"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1" via=":E6_11_0" tl="E6" linkIndex="11" dir="l" state="o"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_12_0" tl="F5" linkIndex="12" dir="r" state="o"/>
    <connection from="E5F5" to="F5G5" fromLane="0" toLane="0" via=":F5_13_0" tl="F5" linkIndex="13" dir="s" state="o"/>
    <connection from="E5F5" to="F5G5" fromLane="1" toLane="1" via=":F5_13_1" tl="F5" linkIndex="14" dir="s" state="o"/>
    <connection from="E5F5" to="F5F6" fromLane="1" toLane="1" via=":F5_15_0" tl="F5" linkIndex="15" dir="l" state="o"/>
    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_4_0" tl="D6" linkIndex="4" dir="r" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_5_0" tl="D6" linkIndex="5" dir="s" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_1" tl="D6" linkIndex="6" dir="s" state="o"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_7_0" tl="D6" linkIndex="7" dir="l" state="o"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_1_0" tl="E5" linkIndex="1" dir="s" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_1_1" tl="E5" linkIndex="2" dir="s" state="O"/>
    <connection from="E6E5" to="E5F5" fromLane="1" toLane="1" via=":E5_3_0" tl="E5" linkIndex="3" dir="l" state="o"/>
    <connection from="E6E7" to="E7F7" fromLane="0" toLane="0" via=":E7_8_0" tl="E7" linkIndex="8" dir="r" state="O"/>
    <connection from="E6E7" to="E7E8" fromLane="0" toLane="0" via=":E7_9_0" tl="E7" linkIndex="9" dir="s" state="O"/>
    <connection from="E6E7" to="E7E8" fromLane="1" toLane="1" via=":E7_9_1" tl="E7" linkIndex="10" dir="s" state="O"/>
    <connection from="E6E7" to="E7D7" fromLane="1" toLane="1" via=":E7_11_0" tl="E7" linkIndex="11" dir="l" state="o"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_12_0" tl="F6" linkIndex="12" dir="r" state="o"/>
    <connection from="E6F6" to="F6G6" fromLane="0" toLane="0" via=":F6_13_0" tl="F6" linkIndex="13" dir="s" state="o"/>
    <connection from="E6F6" to="F6G6" fromLane="1" toLane="1" via=":F6_13_1" tl="F6" linkIndex="14" dir="s" state="o"/>
    <connection from="E6F6" to="F6F7" fromLane="1" toLane="1" via=":F6_15_0" tl="F6" linkIndex="15" dir="l" state="o"/>
    <connection from="E7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_4_0" tl="D7" linkIndex="4" dir="r" state="o"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_5_0" tl="D7" linkIndex="5" dir="s" state="o"/>
    <connection from="E7D7" to="D7C7" fromLane="1" toLane="1" via=":D7_5_1" tl="D7" linkIndex="6" dir="s" state="o"/>
    <connection from="E7D7" to="D7D6" fromLane="1" toLane="1" via=":D7_7_0" tl="D7" linkIndex="7" dir="l" state="o"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="r" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" tl="E6" linkIndex="1" dir="s" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="1" toLane="1" via=":E6_1_1" tl="E6" linkIndex="2" dir="s" state="O"/>
    <connection from="E7E6" to="E6F6" fromLane="1" toLane="1" via=":E6_3_0" tl="E6" linkIndex="3" dir="l" state="o"/>
    <connection from="E7E8" to="E8F8" fromLane="0" toLane="0" via=":E8_8_0" tl="E8" linkIndex="8" dir="r" state="O"/>
    <connection from="E7E8" to="E8E9" fromLane="0" toLane="0" via=":E8_9_0" tl="E8" linkIndex="9" dir="s" state="O"/>
    <connection from="E7E8" to="E8E9" fromLane="1" toLane="1" via=":E8_9_1" tl="E8" linkIndex="10" dir="s" state="O"/>
    <connection from="E7E8" to="E8D8" fromLane="1" toLane="1" via=":E8_11_0" tl="E8" linkIndex="11" dir="l" state="o"/>
    <connection from="E7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_12_0" tl="F7" linkIndex="12" dir="r" state="o"/>
    <connection from="E7F7" to="F7G7" fromLane="0" toLane="0" via=":F7_13_0" tl="F7" linkIndex="13" dir="s" state="o"/>
    <connection from="E7F7" to="F7G7" fromLane="1" toLane="1" via=":F7_13_1" tl="F7" linkIndex="14" dir="s" state="o"/>
    <connection from="E7F7" to="F7F8" fromLane="1" toLane="1" via=":F7_15_0" tl="F7" linkIndex="15" dir="l" state="o"/>
    <connection from="E8D8" to="D8D9" fromLane="0" toLane="0" via=":D8_4_0" tl="D8" linkIndex="4" dir="r" state="o"/>
    <connection from="E8D8" to="D8C8" fromLane="0" toLane="0" via=":D8_5_0" tl="D8" linkIndex="5" dir="s" state="o"/>
    <connection from="E8D8" to="D8C8" fromLane="1" toLane="1" via=":D8_5_1" tl="D8" linkIndex="6" dir="s" state="o"/>
    <connection from="E8D8" to="D8D7" fromLane="1" toLane="1" via=":D8_7_0" tl="D8" linkIndex="7" dir="l" state="o"/>
    <connection from="E8E7" to="E7D7" fromLane="0" toLane="0" via=":E7_0_0" tl="E7" linkIndex="0" dir="r" state="O"/>
    <connection from="E8E7" to="E7E6" fromLane="0" toLane="0" via=":E7_1_0" tl="E7" linkIndex="1" dir="s" state="O"/>
    <connection from="E8E7" to="E7E6" fromLane="1" toLane="1" via=":E7_1_1" tl="E7" linkIndex="2" dir="s" state="O"/>
    <connection from="E8E7" to="E7F7" fromLane="1" toLane="1" via=":E7_3_0" tl="E7" linkIndex="3" dir="l" state="o"/>
    <connection from="E8E9" to="E9F9" fromLane="0" toLane="0" via=":E9_3_0" tl="E9" linkIndex="3" dir="r" state="o"/>
    <connection from="E8E9" to="E9F9" fromLane="1" toLane="1" via=":E9_3_1" tl="E9" linkIndex="4" dir="r" state="o"/>
    <connection from="E8E9" to="E9D9" fromLane="1" toLane="1" via=":E9_5_0" tl="E9" linkIndex="5" dir="l" state="o"/>
    <connection from="E8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_12_0" tl="F8" linkIndex="12" dir="r" state="o"/>
    <connection from="E8F8" to="F8G8" fromLane="0" toLane="0" via=":F8_13_0" tl="F8" linkIndex="13" dir="s" state="o"/>
    <connection from="E8F8" to="F8G8" fromLane="1" toLane="1" via=":F8_13_1" tl="F8" linkIndex="14" dir="s" state="o"/>
    <connection from="E8F8" to="F8F9" fromLane="1" toLane="1" via=":F8_15_0" tl="F8" linkIndex="15" dir="l" state="o"/>
    <connection from="E9D9" to="D9C9" fromLane="0" toLane="0" via=":D9_0_0" tl="D9" linkIndex="0" dir="s" state="O"/>
    <connection from="E9D9" to="D9C9" fromLane="1" toLane="1" via=":D9_0_1" tl="D9" linkIndex="1" dir="s" state="O"/>
    <connection from="E9D9" to="D9D8" fromLane="1" toLane="1" via=":D9_2_0" tl="D9" linkIndex="2" dir="l" state="o"/>
    <connection from="E9E8" to="E8D8" fromLane="0" toLane="0" via=":E8_0_0" tl="E8" linkIndex="0" dir="r" state="O"/>
    <connection from="E9E8" to="E8E7" fromLane="0" toLane="0" via=":E8_1_0" tl="E8" linkIndex="1" dir="s" state="O"/>
    <connection from="E9E8" to="E8E7" fromLane="1" toLane="1" via=":E8_1_1" tl="E8" linkIndex="2" dir="s" state="O"/>
    <connection from="E9E8" to="E8F8" fromLane="1" toLane="1" via=":E8_3_0" tl="E8" linkIndex="3" dir="l" state="o"/>
    <connection from="E9F9" to="F9F8" fromLane="0" toLane="0" via=":F9_6_0" tl="F9" linkIndex="6" dir="r" state="O"/>
    <connection from="E9F9" to="F9G9" fromLane="0" toLane="0" via=":F9_7_0" tl="F9" linkIndex="7" dir="s" state="O"/>
    <connection from="E9F9" to="F9G9" fromLane="1" toLane="1" via=":F9_7_1" tl="F9" linkIndex="8" dir="s" state="O"/>
    <connection from="F0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_3_0" tl="E0" linkIndex="3" dir="r" state="O"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="s" state="O"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_4_1" tl="E0" linkIndex="5" dir="s" state="O"/>
    <connection from="F0F1" to="F1G1" fromLane="0" toLane="0" via=":F1_8_0" tl="F1" linkIndex="8" dir="r" state="O"/>
    <connection from="F0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_9_0" tl="F1" linkIndex="9" dir="s" state="O"/>
    <connection from="F0F1" to="F1F2" fromLane="1" toLane="1" via=":F1_9_1" tl="F1" linkIndex="10" dir="s" state="O"/>
    <connection from="F0F1" to="F1E1" fromLane="1" toLane="1" via=":F1_11_0" tl="F1" linkIndex="11" dir="l" state="o"/>
    <connection from="F0G0" to="G0H0" fromLane="0" toLane="0" via=":G0_6_0" tl="G0" linkIndex="6" dir="s" state="O"/>
    <connection from="F0G0" to="G0H0" fromLane="1" toLane="1" via=":G0_6_1" tl="G0" linkIndex="7" dir="s" state="O"/>
    <connection from="F0G0" to="G0G1" fromLane="1" toLane="1" via=":G0_8_0" tl="G0" linkIndex="8" dir="l" state="o"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="F1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" tl="F0" linkIndex="0" dir="r" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_0_1" tl="F0" linkIndex="1" dir="r" state="o"/>
    <connection from="F1F0" to="F0G0" fromLane="1" toLane="1" via=":F0_2_0" tl="F0" linkIndex="2" dir="l" state="o"/>
    <connection from="F1F2" to="F2G2" fromLane="0" toLane="0" via=":F2_8_0" tl="F2" linkIndex="8" dir="r" state="O"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_9_0" tl="F2" linkIndex="9" dir="s" state="O"/>
    <connection from="F1F2" to="F2F3" fromLane="1" toLane="1" via=":F2_9_1" tl="F2" linkIndex="10" dir="s" state="O"/>
    <connection from="F1F2" to="F2E2" fromLane="1" toLane="1" via=":F2_11_0" tl="F2" linkIndex="11" dir="l" state="o"/>
    <connection from="F1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_12_0" tl="G1" linkIndex="12" dir="r" state="o"/>
    <connection from="F1G1" to="G1H1" fromLane="0" toLane="0" via=":G1_13_0" tl="G1" linkIndex="13" dir="s" state="o"/>
    <connection from="F1G1" to="G1H1" fromLane="1" toLane="1" via=":G1_13_1" tl="G1" linkIndex="14" dir="s" state="o"/>
    <connection from="F1G1" to="G1G2" fromLane="1" toLane="1" via=":G1_15_0" tl="G1" linkIndex="15" dir="l" state="o"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="F2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" tl="F1" linkIndex="0" dir="r" state="O"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_1_0" tl="F1" linkIndex="1" dir="s" state="O"/>
    <connection from="F2F1" to="F1F0" fromLane="1" toLane="1" via=":F1_1_1" tl="F1" linkIndex="2" dir="s" state="O"/>
    <connection from="F2F1" to="F1G1" fromLane="1" toLane="1" via=":F1_3_0" tl="F1" linkIndex="3" dir="l" state="o"/>
    <connection from="F2F3" to="F3G3" fromLane="0" toLane="0" via=":F3_8_0" tl="F3" linkIndex="8" dir="r" state="O"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_9_0" tl="F3" linkIndex="9" dir="s" state="O"/>
    <connection from="F2F3" to="F3F4" fromLane="1" toLane="1" via=":F3_9_1" tl="F3" linkIndex="10" dir="s" state="O"/>
    <connection from="F2F3" to="F3E3" fromLane="1" toLane="1" via=":F3_11_0" tl="F3" linkIndex="11" dir="l" state="o"/>
    <connection from="F2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_12_0" tl="G2" linkIndex="12" dir="r" state="o"/>
    <connection from="F2G2" to="G2H2" fromLane="0" toLane="0" via=":G2_13_0" tl="G2" linkIndex="13" dir="s" state="o"/>
    <connection from="F2G2" to="G2H2" fromLane="1" toLane="1" via=":G2_13_1" tl="G2" linkIndex="14" dir="s" state="o"/>
    <connection from="F2G2" to="G2G3" fromLane="1" toLane="1" via=":G2_15_0" tl="G2" linkIndex="15" dir="l" state="o"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="s" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_1" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="F3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_7_0" tl="E3" linkIndex="7" dir="l" state="o"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_0_0" tl="F2" linkIndex="0" dir="r" state="O"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_1_0" tl="F2" linkIndex="1" dir="s" state="O"/>
    <connection from="F3F2" to="F2F1" fromLane="1" toLane="1" via=":F2_1_1" tl="F2" linkIndex="2" dir="s" state="O"/>
    <connection from="F3F2" to="F2G2" fromLane="1" toLane="1" via=":F2_3_0" tl="F2" linkIndex="3" dir="l" state="o"/>
    <connection from="F3F4" to="F4G4" fromLane="0" toLane="0" via=":F4_8_0" tl="F4" linkIndex="8" dir="r" state="O"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_9_0" tl="F4" linkIndex="9" dir="s" state="O"/>
    <connection from="F3F4" to="F4F5" fromLane="1" toLane="1" via=":F4_9_1" tl="F4" linkIndex="10" dir="s" state="O"/>
    <connection from="F3F4" to="F4E4" fromLane="1" toLane="1" via=":F4_11_0" tl="F4" linkIndex="11" dir="l" state="o"/>
    <connection from="F3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_12_0" tl="G3" linkIndex="12" dir="r" state="o"/>
    <connection from="F3G3" to="G3H3" fromLane="0" toLane="0" via=":G3_13_0" tl="G3" linkIndex="13" dir="s" state="o"/>
    <connection from="F3G3" to="G3H3" fromLane="1" toLane="1" via=":G3_13_1" tl="G3" linkIndex="14" dir="s" state="o"/>
    <connection from="F3G3" to="G3G4" fromLane="1" toLane="1" via=":G3_15_0" tl="G3" linkIndex="15" dir="l" state="o"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="s" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_1" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="F4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_0" tl="E4" linkIndex="7" dir="l" state="o"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_0_0" tl="F3" linkIndex="0" dir="r" state="O"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_1_0" tl="F3" linkIndex="1" dir="s" state="O"/>
    <connection from="F4F3" to="F3F2" fromLane="1" toLane="1" via=":F3_1_1" tl="F3" linkIndex="2" dir="s" state="O"/>
    <connection from="F4F3" to="F3G3" fromLane="1" toLane="1" via=":F3_3_0" tl="F3" linkIndex="3" dir="l" state="o"/>
    <connection from="F4F5" to="F5G5" fromLane="0" toLane="0" via=":F5_8_0" tl="F5" linkIndex="8" dir="r" state="O"/>
    <connection from="F4F5" to="F5F6" fromLane="0" toLane="0" via=":F5_9_0" tl="F5" linkIndex="9" dir="s" state="O"/>
    <connection from="F4F5" to="F5F6" fromLane="1" toLane="1" via=":F5_9_1" tl="F5" linkIndex="10" dir="s" state="O"/>
    <connection from="F4F5" to="F5E5" fromLane="1" toLane="1" via=":F5_11_0" tl="F5" linkIndex="11" dir="l" state="o"/>
    <connection from="F4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_12_0" tl="G4" linkIndex="12" dir="r" state="o"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="0" via=":G4_13_0" tl="G4" linkIndex="13" dir="s" state="o"/>
    <connection from="F4G4" to="G4H4" fromLane="1" toLane="1" via=":G4_13_1" tl="G4" linkIndex="14" dir="s" state="o"/>
    <connection from="F4G4" to="G4G5" fromLane="1" toLane="1" via=":G4_15_0" tl="G4" linkIndex="15" dir="l" state="o"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_4_0" tl="E5" linkIndex="4" dir="r" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_5_0" tl="E5" linkIndex="5" dir="s" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="1" toLane="1" via=":E5_5_1" tl="E5" linkIndex="6" dir="s" state="o"/>
    <connection from="F5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_7_0" tl="E5" linkIndex="7" dir="l" state="o"/>
    <connection from="F5F4" to="F4E4" fromLane="0" toLane="0" via=":F4_0_0" tl="F4" linkIndex="0" dir="r" state="O"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_1_0" tl="F4" linkIndex="1" dir="s" state="O"/>
    <connection from="F5F4" to="F4F3" fromLane="1" toLane="1" via=":F4_1_1" tl="F4" linkIndex="2" dir="s" state="O"/>
    <connection from="F5F4" to="F4G4" fromLane="1" toLane="1" via=":F4_3_0" tl="F4" linkIndex="3" dir="l" state="o"/>
    <connection from="F5F6" to="F6G6" fromLane="0" toLane="0" via=":F6_8_0" tl="F6" linkIndex="8" dir="r" state="O"/>
    <connection from="F5F6" to="F6F7" fromLane="0" toLane="0" via=":F6_9_0" tl="F6" linkIndex="9" dir="s" state="O"/>
    <connection from="F5F6" to="F6F7" fromLane="1" toLane="1" via=":F6_9_1" tl="F6" linkIndex="10" dir="s" state="O"/>
    <connection from="F5F6" to="F6E6" fromLane="1" toLane="1" via=":F6_11_0" tl="F6" linkIndex="11" dir="l" state="o"/>
    <connection from="F5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_12_0" tl="G5" linkIndex="12" dir="r" state="o"/>
    <connection from="F5G5" to="G5H5" fromLane="0" toLane="0" via=":G5_13_0" tl="G5" linkIndex="13" dir="s" state="o"/>
    <connection from="F5G5" to="G5H5" fromLane="1" toLane="1" via=":G5_13_1" tl="G5" linkIndex="14" dir="s" state="o"/>
    <connection from="F5G5" to="G5G6" fromLane="1" toLane="1" via=":G5_15_0" tl="G5" linkIndex="15" dir="l" state="o"/>
    <connection from="F6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_4_0" tl="E6" linkIndex="4" dir="r" state="o"/>
    <connection from="F6E6" to="E6D6" fromLane="0" toLane="0" via=":E6_5_0" tl="E6" linkIndex="5" dir="s" state="o"/>
    <connection from="F6E6" to="E6D6" fromLane="1" toLane="1" via=":E6_5_1" tl="E6" linkIndex="6" dir="s" state="o"/>
    <connection from="F6E6" to="E6E5" fromLane="1" toLane="1" via=":E6_7_0" tl="E6" linkIndex="7" dir="l" state="o"/>
    <connection from="F6F5" to="F5E5" fromLane="0" toLane="0" via=":F5_0_0" tl="F5" linkIndex="0" dir="r" state="O"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_1_0" tl="F5" linkIndex="1" dir="s" state="O"/>
    <connection from="F6F5" to="F5F4" fromLane="1" toLane="1" via=":F5_1_1" tl="F5" linkIndex="2" dir="s" state="O"/>
    <connection from="F6F5" to="F5G5" fromLane="1" toLane="1" via=":F5_3_0" tl="F5" linkIndex="3" dir="l" state="o"/>
    <connection from="F6F7" to="F7G7" fromLane="0" toLane="0" via=":F7_8_0" tl="F7" linkIndex="8" dir="r" state="O"/>
    <connection from="F6F7" to="F7F8" fromLane="0" toLane="0" via=":F7_9_0" tl="F7" linkIndex="9" dir="s" state="O"/>
    <connection from="F6F7" to="F7F8" fromLane="1" toLane="1" via=":F7_9_1" tl="F7" linkIndex="10" dir="s" state="O"/>
    <connection from="F6F7" to="F7E7" fromLane="1" toLane="1" via=":F7_11_0" tl="F7" linkIndex="11" dir="l" state="o"/>
    <connection from="F6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_12_0" tl="G6" linkIndex="12" dir="r" state="o"/>
    <connection from="F6G6" to="G6H6" fromLane="0" toLane="0" via=":G6_13_0" tl="G6" linkIndex="13" dir="s" state="o"/>
    <connection from="F6G6" to="G6H6" fromLane="1" toLane="1" via=":G6_13_1" tl="G6" linkIndex="14" dir="s" state="o"/>
    <connection from="F6G6" to="G6G7" fromLane="1" toLane="1" via=":G6_15_0" tl="G6" linkIndex="15" dir="l" state="o"/>
    <connection from="F7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_4_0" tl="E7" linkIndex="4" dir="r" state="o"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_5_0" tl="E7" linkIndex="5" dir="s" state="o"/>
    <connection from="F7E7" to="E7D7" fromLane="1" toLane="1" via=":E7_5_1" tl="E7" linkIndex="6" dir="s" state="o"/>
    <connection from="F7E7" to="E7E6" fromLane="1" toLane="1" via=":E7_7_0" tl="E7" linkIndex="7" dir="l" state="o"/>
    <connection from="F7F6" to="F6E6" fromLane="0" toLane="0" via=":F6_0_0" tl="F6" linkIndex="0" dir="r" state="O"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_1_0" tl="F6" linkIndex="1" dir="s" state="O"/>
    <connection from="F7F6" to="F6F5" fromLane="1" toLane="1" via=":F6_1_1" tl="F6" linkIndex="2" dir="s" state="O"/>
    <connection from="F7F6" to="F6G6" fromLane="1" toLane="1" via=":F6_3_0" tl="F6" linkIndex="3" dir="l" state="o"/>
    <connection from="F7F8" to="F8G8" fromLane="0" toLane="0" via=":F8_8_0" tl="F8" linkIndex="8" dir="r" state="O"/>
    <connection from="F7F8" to="F8F9" fromLane="0" toLane="0" via=":F8_9_0" tl="F8" linkIndex="9" dir="s" state="O"/>
    <connection from="F7F8" to="F8F9" fromLane="1" toLane="1" via=":F8_9_1" tl="F8" linkIndex="10" dir="s" state="O"/>
    <connection from="F7F8" to="F8E8" fromLane="1" toLane="1" via=":F8_11_0" tl="F8" linkIndex="11" dir="l" state="o"/>
    <connection from="F7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_12_0" tl="G7" linkIndex="12" dir="r" state="o"/>
    <connection from="F7G7" to="G7H7" fromLane="0" toLane="0" via=":G7_13_0" tl="G7" linkIndex="13" dir="s" state="o"/>
    <connection from="F7G7" to="G7H7" fromLane="1" toLane="1" via=":G7_13_1" tl="G7" linkIndex="14" dir="s" state="o"/>
    <connection from="F7G7" to="G7G8" fromLane="1" toLane="1" via=":G7_15_0" tl="G7" linkIndex="15" dir="l" state="o"/>
    <connection from="F8E8" to="E8E9" fromLane="0" toLane="0" via=":E8_4_0" tl="E8" linkIndex="4" dir="r" state="o"/>
    <connection from="F8E8" to="E8D8" fromLane="0" toLane="0" via=":E8_5_0" tl="E8" linkIndex="5" dir="s" state="o"/>
    <connection from="F8E8" to="E8D8" fromLane="1" toLane="1" via=":E8_5_1" tl="E8" linkIndex="6" dir="s" state="o"/>
    <connection from="F8E8" to="E8E7" fromLane="1" toLane="1" via=":E8_7_0" tl="E8" linkIndex="7" dir="l" state="o"/>
    <connection from="F8F7" to="F7E7" fromLane="0" toLane="0" via=":F7_0_0" tl="F7" linkIndex="0" dir="r" state="O"/>
    <connection from="F8F7" to="F7F6" fromLane="0" toLane="0" via=":F7_1_0" tl="F7" linkIndex="1" dir="s" state="O"/>
    <connection from="F8F7" to="F7F6" fromLane="1" toLane="1" via=":F7_1_1" tl="F7" linkIndex="2" dir="s" state="O"/>
    <connection from="F8F7" to="F7G7" fromLane="1" toLane="1" via=":F7_3_0" tl="F7" linkIndex="3" dir="l" state="o"/>
    <connection from="F8F9" to="F9G9" fromLane="0" toLane="0" via=":F9_3_0" tl="F9" linkIndex="3" dir="r" state="o"/>
    <connection from="F8F9" to="F9G9" fromLane="1" toLane="1" via=":F9_3_1" tl="F9" linkIndex="4" dir="r" state="o"/>
    <connection from="F8F9" to="F9E9" fromLane="1" toLane="1" via=":F9_5_0" tl="F9" linkIndex="5" dir="l" state="o"/>
    <connection from="F8G8" to="G8G7" fromLane="0" toLane="0" via=":G8_12_0" tl="G8" linkIndex="12" dir="r" state="o"/>
    <connection from="F8G8" to="G8H8" fromLane="0" toLane="0" via=":G8_13_0" tl="G8" linkIndex="13" dir="s" state="o"/>
    <connection from="F8G8" to="G8H8" fromLane="1" toLane="1" via=":G8_13_1" tl="G8" linkIndex="14" dir="s" state="o"/>
    <connection from="F8G8" to="G8G9" fromLane="1" toLane="1" via=":G8_15_0" tl="G8" linkIndex="15" dir="l" state="o"/>
    <connection from="F9E9" to="E9D9" fromLane="0" toLane="0" via=":E9_0_0" tl="E9" linkIndex="0" dir="s" state="O"/>
    <connection from="F9E9" to="E9D9" fromLane="1" toLane="1" via=":E9_0_1" tl="E9" linkIndex="1" dir="s" state="O"/>
    <connection from="F9E9" to="E9E8" fromLane="1" toLane="1" via=":E9_2_0" tl="E9" linkIndex="2" dir="l" state="o"/>
    <connection from="F9F8" to="F8E8" fromLane="0" toLane="0" via=":F8_0_0" tl="F8" linkIndex="0" dir="r" state="O"/>
    <connection from="F9F8" to="F8F7" fromLane="0" toLane="0" via=":F8_1_0" tl="F8" linkIndex="1" dir="s" state="O"/>
    <connection from="F9F8" to="F8F7" fromLane="1" toLane="1" via=":F8_1_1" tl="F8" linkIndex="2" dir="s" state="O"/>
    <connection from="F9F8" to="F8G8" fromLane="1" toLane="1" via=":F8_3_0" tl="F8" linkIndex="3" dir="l" state="o"/>
    <connection from="F9G9" to="G9G8" fromLane="0" toLane="0" via=":G9_6_0" tl="G9" linkIndex="6" dir="r" state="O"/>
    <connection from="F9G9" to="G9H9" fromLane="0" toLane="0" via=":G9_7_0" tl="G9" linkIndex="7" dir="s" state="O"/>
    <connection from="F9G9" to="G9H9" fromLane="1" toLane="1" via=":G9_7_1" tl="G9" linkIndex="8" dir="s" state="O"/>
    <connection from="G0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_3_0" tl="F0" linkIndex="3" dir="r" state="O"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="0" via=":F0_4_0" tl="F0" linkIndex="4" dir="s" state="O"/>
    <connection from="G0F0" to="F0E0" fromLane="1" toLane="1" via=":F0_4_1" tl="F0" linkIndex="5" dir="s" state="O"/>
    <connection from="G0G1" to="G1H1" fromLane="0" toLane="0" via=":G1_8_0" tl="G1" linkIndex="8" dir="r" state="O"/>
    <connection from="G0G1" to="G1G2" fromLane="0" toLane="0" via=":G1_9_0" tl="G1" linkIndex="9" dir="s" state="O"/>
    <connection from="G0G1" to="G1G2" fromLane="1" toLane="1" via=":G1_9_1" tl="G1" linkIndex="10" dir="s" state="O"/>
    <connection from="G0G1" to="G1F1" fromLane="1" toLane="1" via=":G1_11_0" tl="G1" linkIndex="11" dir="l" state="o"/>
    <connection from="G0H0" to="H0I0" fromLane="0" toLane="0" via=":H0_6_0" tl="H0" linkIndex="6" dir="s" state="O"/>
    <connection from="G0H0" to="H0I0" fromLane="1" toLane="1" via=":H0_6_1" tl="H0" linkIndex="7" dir="s" state="O"/>
    <connection from="G0H0" to="H0H1" fromLane="1" toLane="1" via=":H0_8_0" tl="H0" linkIndex="8" dir="l" state="o"/>
    <connection from="G1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_4_0" tl="F1" linkIndex="4" dir="r" state="o"/>
    <connection from="G1F1" to="F1E1" fromLane="0" toLane="0" via=":F1_5_0" tl="F1" linkIndex="5" dir="s" state="o"/>
    <connection from="G1F1" to="F1E1" fromLane="1" toLane="1" via=":F1_5_1" tl="F1" linkIndex="6" dir="s" state="o"/>
    <connection from="G1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_7_0" tl="F1" linkIndex="7" dir="l" state="o"/>
    <connection from="G1G0" to="G0F0" fromLane="0" toLane="0" via=":G0_0_0" tl="G0" linkIndex="0" dir="r" state="o"/>
    <connection from="G1G0" to="G0F0" fromLane="1" toLane="1" via=":G0_0_1" tl="G0" linkIndex="1" dir="r" state="o"/>
    <connection from="G1G0" to="G0H0" fromLane="1" toLane="1" via=":G0_2_0" tl="G0" linkIndex="2" dir="l" state="o"/>
    <connection from="G1G2" to="G2H2" fromLane="0" toLane="0" via=":G2_8_0" tl="G2" linkIndex="8" dir="r" state="O"/>
    <connection from="G1G2" to="G2G3" fromLane="0" toLane="0" via=":G2_9_0" tl="G2" linkIndex="9" dir="s" state="O"/>
    <connection from="G1G2" to="G2G3" fromLane="1" toLane="1" via=":G2_9_1" tl="G2" linkIndex="10" dir="s" state="O"/>
    <connection from="G1G2" to="G2F2" fromLane="1" toLane="1" via=":G2_11_0" tl="G2" linkIndex="11" dir="l" state="o"/>
    <connection from="G1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_12_0" tl="H1" linkIndex="12" dir="r" state="o"/>
    <connection from="G1H1" to="H1I1" fromLane="0" toLane="0" via=":H1_13_0" tl="H1" linkIndex="13" dir="s" state="o"/>
    <connection from="G1H1" to="H1I1" fromLane="1" toLane="1" via=":H1_13_1" tl="H1" linkIndex="14" dir="s" state="o"/>
    <connection from="G1H1" to="H1H2" fromLane="1" toLane="1" via=":H1_15_0" tl="H1" linkIndex="15" dir="l" state="o"/>
    <connection from="G2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_4_0" tl="F2" linkIndex="4" dir="r" state="o"/>
    <connection from="G2F2" to="F2E2" fromLane="0" toLane="0" via=":F2_5_0" tl="F2" linkIndex="5" dir="s" state="o"/>
    <connection from="G2F2" to="F2E2" fromLane="1" toLane="1" via=":F2_5_1" tl="F2" linkIndex="6" dir="s" state="o"/>
    <connection from="G2F2" to="F2F1" fromLane="1" toLane="1" via=":F2_7_0" tl="F2" linkIndex="7" dir="l" state="o"/>
    <connection from="G2G1" to="G1F1" fromLane="0" toLane="0" via=":G1_0_0" tl="G1" linkIndex="0" dir="r" state="O"/>
    <connection from="G2G1" to="G1G0" fromLane="0" toLane="0" via=":G1_1_0" tl="G1" linkIndex="1" dir="s" state="O"/>
    <connection from="G2G1" to="G1G0" fromLane="1" toLane="1" via=":G1_1_1" tl="G1" linkIndex="2" dir="s" state="O"/>
    <connection from="G2G1" to="G1H1" fromLane="1" toLane="1" via=":G1_3_0" tl="G1" linkIndex="3" dir="l" state="o"/>
    <connection from="G2G3" to="G3H3" fromLane="0" toLane="0" via=":G3_8_0" tl="G3" linkIndex="8" dir="r" state="O"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="0" via=":G3_9_0" tl="G3" linkIndex="9" dir="s" state="O"/>
    <connection from="G2G3" to="G3G4" fromLane="1" toLane="1" via=":G3_9_1" tl="G3" linkIndex="10" dir="s" state="O"/>
    <connection from="G2G3" to="G3F3" fromLane="1" toLane="1" via=":G3_11_0" tl="G3" linkIndex="11" dir="l" state="o"/>
    <connection from="G2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_12_0" tl="H2" linkIndex="12" dir="r" state="o"/>
    <connection from="G2H2" to="H2I2" fromLane="0" toLane="0" via=":H2_13_0" tl="H2" linkIndex="13" dir="s" state="o"/>
    <connection from="G2H2" to="H2I2" fromLane="1" toLane="1" via=":H2_13_1" tl="H2" linkIndex="14" dir="s" state="o"/>
    <connection from="G2H2" to="H2H3" fromLane="1" toLane="1" via=":H2_15_0" tl="H2" linkIndex="15" dir="l" state="o"/>
    <connection from="G3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_4_0" tl="F3" linkIndex="4" dir="r" state="o"/>
    <connection from="G3F3" to="F3E3" fromLane="0" toLane="0" via=":F3_5_0" tl="F3" linkIndex="5" dir="s" state="o"/>
    <connection from="G3F3" to="F3E3" fromLane="1" toLane="1" via=":F3_5_1" tl="F3" linkIndex="6" dir="s" state="o"/>
    <connection from="G3F3" to="F3F2" fromLane="1" toLane="1" via=":F3_7_0" tl="F3" linkIndex="7" dir="l" state="o"/>
    <connection from="G3G2" to="G2F2" fromLane="0" toLane="0" via=":G2_0_0" tl="G2" linkIndex="0" dir="r" state="O"/>
    <connection from="G3G2" to="G2G1" fromLane="0" toLane="0" via=":G2_1_0" tl="G2" linkIndex="1" dir="s" state="O"/>
    <connection from="G3G2" to="G2G1" fromLane="1" toLane="1" via=":G2_1_1" tl="G2" linkIndex="2" dir="s" state="O"/>
    <connection from="G3G2" to="G2H2" fromLane="1" toLane="1" via=":G2_3_0" tl="G2" linkIndex="3" dir="l" state="o"/>
    <connection from="G3G4" to="G4H4" fromLane="0" toLane="0" via=":G4_8_0" tl="G4" linkIndex="8" dir="r" state="O"/>
    <connection from="G3G4" to="G4G5" fromLane="0" toLane="0" via=":G4_9_0" tl="G4" linkIndex="9" dir="s" state="O"/>
    <connection from="G3G4" to="G4G5" fromLane="1" toLane="1" via=":G4_9_1" tl="G4" linkIndex="10" dir="s" state="O"/>
    <connection from="G3G4" to="G4F4" fromLane="1" toLane="1" via=":G4_11_0" tl="G4" linkIndex="11" dir="l" state="o"/>
    <connection from="G3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_12_0" tl="H3" linkIndex="12" dir="r" state="o"/>
    <connection from="G3H3" to="H3I3" fromLane="0" toLane="0" via=":H3_13_0" tl="H3" linkIndex="13" dir="s" state="o"/>
    <connection from="G3H3" to="H3I3" fromLane="1" toLane="1" via=":H3_13_1" tl="H3" linkIndex="14" dir="s" state="o"/>
    <connection from="G3H3" to="H3H4" fromLane="1" toLane="1" via=":H3_15_0" tl="H3" linkIndex="15" dir="l" state="o"/>
    <connection from="G4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_4_0" tl="F4" linkIndex="4" dir="r" state="o"/>
    <connection from="G4F4" to="F4E4" fromLane="0" toLane="0" via=":F4_5_0" tl="F4" linkIndex="5" dir="s" state="o"/>
    <connection from="G4F4" to="F4E4" fromLane="1" toLane="1" via=":F4_5_1" tl="F4" linkIndex="6" dir="s" state="o"/>
    <connection from="G4F4" to="F4F3" fromLane="1" toLane="1" via=":F4_7_0" tl="F4" linkIndex="7" dir="l" state="o"/>
    <connection from="G4G3" to="G3F3" fromLane="0" toLane="0" via=":G3_0_0" tl="G3" linkIndex="0" dir="r" state="O"/>
    <connection from="G4G3" to="G3G2" fromLane="0" toLane="0" via=":G3_1_0" tl="G3" linkIndex="1" dir="s" state="O"/>
    <connection from="G4G3" to="G3G2" fromLane="1" toLane="1" via=":G3_1_1" tl="G3" linkIndex="2" dir="s" state="O"/>
    <connection from="G4G3" to="G3H3" fromLane="1" toLane="1" via=":G3_3_0" tl="G3" linkIndex="3" dir="l" state="o"/>
    <connection from="G4G5" to="G5H5" fromLane="0" toLane="0" via=":G5_8_0" tl="G5" linkIndex="8" dir="r" state="O"/>
    <connection from="G4G5" to="G5G6" fromLane="0" toLane="0" via=":G5_9_0" tl="G5" linkIndex="9" dir="s" state="O"/>
    <connection from="G4G5" to="G5G6" fromLane="1" toLane="1" via=":G5_9_1" tl="G5" linkIndex="10" dir="s" state="O"/>
    <connection from="G4G5" to="G5F5" fromLane="1" toLane="1" via=":G5_11_0" tl="G5" linkIndex="11" dir="l" state="o"/>
    <connection from="G4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_12_0" tl="H4" linkIndex="12" dir="r" state="o"/>
    <connection from="G4H4" to="H4I4" fromLane="0" toLane="0" via=":H4_13_0" tl="H4" linkIndex="13" dir="s" state="o"/>
    <connection from="G4H4" to="H4I4" fromLane="1" toLane="1" via=":H4_13_1" tl="H4" linkIndex="14" dir="s" state="o"/>
    <connection from="G4H4" to="H4H5" fromLane="1" toLane="1" via=":H4_15_0" tl="H4" linkIndex="15" dir="l" state="o"/>
    <connection from="G5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_4_0" tl="F5" linkIndex="4" dir="r" state="o"/>
    <connection from="G5F5" to="F5E5" fromLane="0" toLane="0" via=":F5_5_0" tl="F5" linkIndex="5" dir="s" state="o"/>
    <connection from="G5F5" to="F5E5" fromLane="1" toLane="1" via=":F5_5_1" tl="F5" linkIndex="6" dir="s" state="o"/>
    <connection from="G5F5" to="F5F4" fromLane="1" toLane="1" via=":F5_7_0" tl="F5" linkIndex="7" dir="l" state="o"/>
    <connection from="G5G4" to="G4F4" fromLane="0" toLane="0" via=":G4_0_0" tl="G4" linkIndex="0" dir="r" state="O"/>
    <connection from="G5G4" to="G4G3" fromLane="0" toLane="0" via=":G4_1_0" tl="G4" linkIndex="1" dir="s" state="O"/>
    <connection from="G5G4" to="G4G3" fromLane="1" toLane="1" via=":G4_1_1" tl="G4" linkIndex="2" dir="s" state="O"/>
    <connection from="G5G4" to="G4H4" fromLane="1" toLane="1" via=":G4_3_0" tl="G4" linkIndex="3" dir="l" state="o"/>
    <connection from="G5G6" to="G6H6" fromLane="0" toLane="0" via=":G6_8_0" tl="G6" linkIndex="8" dir="r" state="O"/>
    <connection from="G5G6" to="G6G7" fromLane="0" toLane="0" via=":G6_9_0" tl="G6" linkIndex="9" dir="s" state="O"/>
    <connection from="G5G6" to="G6G7" fromLane="1" toLane="1" via=":G6_9_1" tl="G6" linkIndex="10" dir="s" state="O"/>
    <connection from="G5G6" to="G6F6" fromLane="1" toLane="1" via=":G6_11_0" tl="G6" linkIndex="11" dir="l" state="o"/>
    <connection from="G5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_12_0" tl="H5" linkIndex="12" dir="r" state="o"/>
    <connection from="G5H5" to="H5I5" fromLane="0" toLane="0" via=":H5_13_0" tl="H5" linkIndex="13" dir="s" state="o"/>
    <connection from="G5H5" to="H5I5" fromLane="1" toLane="1" via=":H5_13_1" tl="H5" linkIndex="14" dir="s" state="o"/>
    <connection from="G5H5" to="H5H6" fromLane="1" toLane="1" via=":H5_15_0" tl="H5" linkIndex="15" dir="l" state="o"/>
    <connection from="G6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_4_0" tl="F6" linkIndex="4" dir="r" state="o"/>
    <connection from="G6F6" to="F6E6" fromLane="0" toLane="0" via=":F6_5_0" tl="F6" linkIndex="5" dir="s" state="o"/>
    <connection from="G6F6" to="F6E6" fromLane="1" toLane="1" via=":F6_5_1" tl="F6" linkIndex="6" dir="s" state="o"/>
    <connection from="G6F6" to="F6F5" fromLane="1" toLane="1" via=":F6_7_0" tl="F6" linkIndex="7" dir="l" state="o"/>
    <connection from="G6G5" to="G5F5" fromLane="0" toLane="0" via=":G5_0_0" tl="G5" linkIndex="0" dir="r" state="O"/>
    <connection from="G6G5" to="G5G4" fromLane="0" toLane="0" via=":G5_1_0" tl="G5" linkIndex="1" dir="s" state="O"/>
    <connection from="G6G5" to="G5G4" fromLane="1" toLane="1" via=":G5_1_1" tl="G5" linkIndex="2" dir="s" state="O"/>
    <connection from="G6G5" to="G5H5" fromLane="1" toLane="1" via=":G5_3_0" tl="G5" linkIndex="3" dir="l" state="o"/>
    <connection from="G6G7" to="G7H7" fromLane="0" toLane="0" via=":G7_8_0" tl="G7" linkIndex="8" dir="r" state="O"/>
    <connection from="G6G7" to="G7G8" fromLane="0" toLane="0" via=":G7_9_0" tl="G7" linkIndex="9" dir="s" state="O"/>
    <connection from="G6G7" to="G7G8" fromLane="1" toLane="1" via=":G7_9_1" tl="G7" linkIndex="10" dir="s" state="O"/>
    <connection from="G6G7" to="G7F7" fromLane="1" toLane="1" via=":G7_11_0" tl="G7" linkIndex="11" dir="l" state="o"/>
    <connection from="G6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_12_0" tl="H6" linkIndex="12" dir="r" state="o"/>
    <connection from="G6H6" to="H6I6" fromLane="0" toLane="0" via=":H6_13_0" tl="H6" linkIndex="13" dir="s" state="o"/>
    <connection from="G6H6" to="H6I6" fromLane="1" toLane="1" via=":H6_13_1" tl="H6" linkIndex="14" dir="s" state="o"/>
    <connection from="G6H6" to="H6H7" fromLane="1" toLane="1" via=":H6_15_0" tl="H6" linkIndex="15" dir="l" state="o"/>
    <connection from="G7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_4_0" tl="F7" linkIndex="4" dir="r" state="o"/>
    <connection from="G7F7" to="F7E7" fromLane="0" toLane="0" via=":F7_5_0" tl="F7" linkIndex="5" dir="s" state="o"/>
    <connection from="G7F7" to="F7E7" fromLane="1" toLane="1" via=":F7_5_1" tl="F7" linkIndex="6" dir="s" state="o"/>
    <connection from="G7F7" to="F7F6" fromLane="1" toLane="1" via=":F7_7_0" tl="F7" linkIndex="7" dir="l" state="o"/>
    <connection from="G7G6" to="G6F6" fromLane="0" toLane="0" via=":G6_0_0" tl="G6" linkIndex="0" dir="r" state="O"/>
    <connection from="G7G6" to="G6G5" fromLane="0" toLane="0" via=":G6_1_0" tl="G6" linkIndex="1" dir="s" state="O"/>
    <connection from="G7G6" to="G6G5" fromLane="1" toLane="1" via=":G6_1_1" tl="G6" linkIndex="2" dir="s" state="O"/>
    <connection from="G7G6" to="G6H6" fromLane="1" toLane="1" via=":G6_3_0" tl="G6" linkIndex="3" dir="l" state="o"/>
    <connection from="G7G8" to="G8H8" fromLane="0" toLane="0" via=":G8_8_0" tl="G8" linkIndex="8" dir="r" state="O"/>
    <connection from="G7G8" to="G8G9" fromLane="0" toLane="0" via=":G8_9_0" tl="G8" linkIndex="9" dir="s" state="O"/>
    <connection from="G7G8" to="G8G9" fromLane="1" toLane="1" via=":G8_9_1" tl="G8" linkIndex="10" dir="s" state="O"/>
    <connection from="G7G8" to="G8F8" fromLane="1" toLane="1" via=":G8_11_0" tl="G8" linkIndex="11" dir="l" state="o"/>
    <connection from="G7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_12_0" tl="H7" linkIndex="12" dir="r" state="o"/>
    <connection from="G7H7" to="H7I7" fromLane="0" toLane="0" via=":H7_13_0" tl="H7" linkIndex="13" dir="s" state="o"/>
    <connection from="G7H7" to="H7I7" fromLane="1" toLane="1" via=":H7_13_1" tl="H7" linkIndex="14" dir="s" state="o"/>
    <connection from="G7H7" to="H7H8" fromLane="1" toLane="1" via=":H7_15_0" tl="H7" linkIndex="15" dir="l" state="o"/>
    <connection from="G8F8" to="F8F9" fromLane="0" toLane="0" via=":F8_4_0" tl="F8" linkIndex="4" dir="r" state="o"/>
    <connection from="G8F8" to="F8E8" fromLane="0" toLane="0" via=":F8_5_0" tl="F8" linkIndex="5" dir="s" state="o"/>
    <connection from="G8F8" to="F8E8" fromLane="1" toLane="1" via=":F8_5_1" tl="F8" linkIndex="6" dir="s" state="o"/>
    <connection from="G8F8" to="F8F7" fromLane="1" toLane="1" via=":F8_7_0" tl="F8" linkIndex="7" dir="l" state="o"/>
    <connection from="G8G7" to="G7F7" fromLane="0" toLane="0" via=":G7_0_0" tl="G7" linkIndex="0" dir="r" state="O"/>
    <connection from="G8G7" to="G7G6" fromLane="0" toLane="0" via=":G7_1_0" tl="G7" linkIndex="1" dir="s" state="O"/>
    <connection from="G8G7" to="G7G6" fromLane="1" toLane="1" via=":G7_1_1" tl="G7" linkIndex="2" dir="s" state="O"/>
    <connection from="G8G7" to="G7H7" fromLane="1" toLane="1" via=":G7_3_0" tl="G7" linkIndex="3" dir="l" state="o"/>
    <connection from="G8G9" to="G9H9" fromLane="0" toLane="0" via=":G9_3_0" tl="G9" linkIndex="3" dir="r" state="o"/>
    <connection from="G8G9" to="G9H9" fromLane="1" toLane="1" via=":G9_3_1" tl="G9" linkIndex="4" dir="r" state="o"/>
    <connection from="G8G9" to="G9F9" fromLane="1" toLane="1" via=":G9_5_0" tl="G9" linkIndex="5" dir="l" state="o"/>
    <connection from="G8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_12_0" tl="H8" linkIndex="12" dir="r" state="o"/>
    <connection from="G8H8" to="H8I8" fromLane="0" toLane="0" via=":H8_13_0" tl="H8" linkIndex="13" dir="s" state="o"/>
    <connection from="G8H8" to="H8I8" fromLane="1" toLane="1" via=":H8_13_1" tl="H8" linkIndex="14" dir="s" state="o"/>
    <connection from="G8H8" to="H8H9" fromLane="1" toLane="1" via=":H8_15_0" tl="H8" linkIndex="15" dir="l" state="o"/>
    <connection from="G9F9" to="F9E9" fromLane="0" toLane="0" via=":F9_0_0" tl="F9" linkIndex="0" dir="s" state="O"/>
    <connection from="G9F9" to="F9E9" fromLane="1" toLane="1" via=":F9_0_1" tl="F9" linkIndex="1" dir="s" state="O"/>
    <connection from="G9F9" to="F9F8" fromLane="1" toLane="1" via=":F9_2_0" tl="F9" linkIndex="2" dir="l" state="o"/>
    <connection from="G9G8" to="G8F8" fromLane="0" toLane="0" via=":G8_0_0" tl="G8" linkIndex="0" dir="r" state="O"/>
    <connection from="G9G8" to="G8G7" fromLane="0" toLane="0" via=":G8_1_0" tl="G8" linkIndex="1" dir="s" state="O"/>
    <connection from="G9G8" to="G8G7" fromLane="1" toLane="1" via=":G8_1_1" tl="G8" linkIndex="2" dir="s" state="O"/>
    <connection from="G9G8" to="G8H8" fromLane="1" toLane="1" via=":G8_3_0" tl="G8" linkIndex="3" dir="l" state="o"/>
    <connection from="G9H9" to="H9H8" fromLane="0" toLane="0" via=":H9_6_0" tl="H9" linkIndex="6" dir="r" state="O"/>
    <connection from="G9H9" to="H9I9" fromLane="0" toLane="0" via=":H9_7_0" tl="H9" linkIndex="7" dir="s" state="O"/>
    <connection from="G9H9" to="H9I9" fromLane="1" toLane="1" via=":H9_7_1" tl="H9" linkIndex="8" dir="s" state="O"/>
    <connection from="H0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_3_0" tl="G0" linkIndex="3" dir="r" state="O"/>
    <connection from="H0G0" to="G0F0" fromLane="0" toLane="0" via=":G0_4_0" tl="G0" linkIndex="4" dir="s" state="O"/>
    <connection from="H0G0" to="G0F0" fromLane="1" toLane="1" via=":G0_4_1" tl="G0" linkIndex="5" dir="s" state="O"/>
    <connection from="H0H1" to="H1I1" fromLane="0" toLane="0" via=":H1_8_0" tl="H1" linkIndex="8" dir="r" state="O"/>
    <connection from="H0H1" to="H1H2" fromLane="0" toLane="0" via=":H1_9_0" tl="H1" linkIndex="9" dir="s" state="O"/>
    <connection from="H0H1" to="H1H2" fromLane="1" toLane="1" via=":H1_9_1" tl="H1" linkIndex="10" dir="s" state="O"/>
    <connection from="H0H1" to="H1G1" fromLane="1" toLane="1" via=":H1_11_0" tl="H1" linkIndex="11" dir="l" state="o"/>
    <connection from="H0I0" to="I0J0" fromLane="0" toLane="0" via=":I0_6_0" tl="I0" linkIndex="6" dir="s" state="O"/>
    <connection from="H0I0" to="I0J0" fromLane="1" toLane="1" via=":I0_6_1" tl="I0" linkIndex="7" dir="s" state="O"/>
    <connection from="H0I0" to="I0I1" fromLane="1" toLane="1" via=":I0_8_0" tl="I0" linkIndex="8" dir="l" state="o"/>
    <connection from="H1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_4_0" tl="G1" linkIndex="4" dir="r" state="o"/>
    <connection from="H1G1" to="G1F1" fromLane="0" toLane="0" via=":G1_5_0" tl="G1" linkIndex="5" dir="s" state="o"/>
    <connection from="H1G1" to="G1F1" fromLane="1" toLane="1" via=":G1_5_1" tl="G1" linkIndex="6" dir="s" state="o"/>
    <connection from="H1G1" to="G1G0" fromLane="1" toLane="1" via=":G1_7_0" tl="G1" linkIndex="7" dir="l" state="o"/>
    <connection from="H1H0" to="H0G0" fromLane="0" toLane="0" via=":H0_0_0" tl="H0" linkIndex="0" dir="r" state="o"/>
    <connection from="H1H0" to="H0G0" fromLane="1" toLane="1" via=":H0_0_1" tl="H0" linkIndex="1" dir="r" state="o"/>
    <connection from="H1H0" to="H0I0" fromLane="1" toLane="1" via=":H0_2_0" tl="H0" linkIndex="2" dir="l" state="o"/>
    <connection from="H1H2" to="H2I2" fromLane="0" toLane="0" via=":H2_8_0" tl="H2" linkIndex="8" dir="r" state="O"/>
    <connection from="H1H2" to="H2H3" fromLane="0" toLane="0" via=":H2_9_0" tl="H2" linkIndex="9" dir="s" state="O"/>
    <connection from="H1H2" to="H2H3" fromLane="1" toLane="1" via=":H2_9_1" tl="H2" linkIndex="10" dir="s" state="O"/>
    <connection from="H1H2" to="H2G2" fromLane="1" toLane="1" via=":H2_11_0" tl="H2" linkIndex="11" dir="l" state="o"/>
    <connection from="H1I1" to="I1I0" fromLane="0" toLane="0" via=":I1_12_0" tl="I1" linkIndex="12" dir="r" state="o"/>
    <connection from="H1I1" to="I1J1" fromLane="0" toLane="0" via=":I1_13_0" tl="I1" linkIndex="13" dir="s" state="o"/>
    <connection from="H1I1" to="I1J1" fromLane="1" toLane="1" via=":I1_13_1" tl="I1" linkIndex="14" dir="s" state="o"/>
    <connection from="H1I1" to="I1I2" fromLane="1" toLane="1" via=":I1_15_0" tl="I1" linkIndex="15" dir="l" state="o"/>
    <connection from="H2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_4_0" tl="G2" linkIndex="4" dir="r" state="o"/>
    <connection from="H2G2" to="G2F2" fromLane="0" toLane="0" via=":G2_5_0" tl="G2" linkIndex="5" dir="s" state="o"/>
    <connection from="H2G2" to="G2F2" fromLane="1" toLane="1" via=":G2_5_1" tl="G2" linkIndex="6" dir="s" state="o"/>
    <connection from="H2G2" to="G2G1" fromLane="1" toLane="1" via=":G2_7_0" tl="G2" linkIndex="7" dir="l" state="o"/>
    <connection from="H2H1" to="H1G1" fromLane="0" toLane="0" via=":H1_0_0" tl="H1" linkIndex="0" dir="r" state="O"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="0" via=":H1_1_0" tl="H1" linkIndex="1" dir="s" state="O"/>
    <connection from="H2H1" to="H1H0" fromLane="1" toLane="1" via=":H1_1_1" tl="H1" linkIndex="2" dir="s" state="O"/>
    <connection from="H2H1" to="H1I1" fromLane="1" toLane="1" via=":H1_3_0" tl="H1" linkIndex="3" dir="l" state="o"/>
    <connection from="H2H3" to="H3I3" fromLane="0" toLane="0" via=":H3_8_0" tl="H3" linkIndex="8" dir="r" state="O"/>
    <connection from="H2H3" to="H3H4" fromLane="0" toLane="0" via=":H3_9_0" tl="H3" linkIndex="9" dir="s" state="O"/>
    <connection from="H2H3" to="H3H4" fromLane="1" toLane="1" via=":H3_9_1" tl="H3" linkIndex="10" dir="s" state="O"/>
    <connection from="H2H3" to="H3G3" fromLane="1" toLane="1" via=":H3_11_0" tl="H3" linkIndex="11" dir="l" state="o"/>
    <connection from="H2I2" to="I2I1" fromLane="0" toLane="0" via=":I2_12_0" tl="I2" linkIndex="12" dir="r" state="o"/>
    <connection from="H2I2" to="I2J2" fromLane="0" toLane="0" via=":I2_13_0" tl="I2" linkIndex="13" dir="s" state="o"/>
    <connection from="H2I2" to="I2J2" fromLane="1" toLane="1" via=":I2_13_1" tl="I2" linkIndex="14" dir="s" state="o"/>
    <connection from="H2I2" to="I2I3" fromLane="1" toLane="1" via=":I2_15_0" tl="I2" linkIndex="15" dir="l" state="o"/>
    <connection from="H3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_4_0" tl="G3" linkIndex="4" dir="r" state="o"/>
    <connection from="H3G3" to="G3F3" fromLane="0" toLane="0" via=":G3_5_0" tl="G3" linkIndex="5" dir="s" state="o"/>
    <connection from="H3G3" to="G3F3" fromLane="1" toLane="1" via=":G3_5_1" tl="G3" linkIndex="6" dir="s" state="o"/>
    <connection from="H3G3" to="G3G2" fromLane="1" toLane="1" via=":G3_7_0" tl="G3" linkIndex="7" dir="l" state="o"/>
    <connection from="H3H2" to="H2G2" fromLane="0" toLane="0" via=":H2_0_0" tl="H2" linkIndex="0" dir="r" state="O"/>
    <connection from="H3H2" to="H2H1" fromLane="0" toLane="0" via=":H2_1_0" tl="H2" linkIndex="1" dir="s" state="O"/>
    <connection from="H3H2" to="H2H1" fromLane="1" toLane="1" via=":H2_1_1" tl="H2" linkIndex="2" dir="s" state="O"/>
    <connection from="H3H2" to="H2I2" fromLane="1" toLane="1" via=":H2_3_0" tl="H2" linkIndex="3" dir="l" state="o"/>
    <connection from="H3H4" to="H4I4" fromLane="0" toLane="0" via=":H4_8_0" tl="H4" linkIndex="8" dir="r" state="O"/>
    <connection from="H3H4" to="H4H5" fromLane="0" toLane="0" via=":H4_9_0" tl="H4" linkIndex="9" dir="s" state="O"/>
    <connection from="H3H4" to="H4H5" fromLane="1" toLane="1" via=":H4_9_1" tl="H4" linkIndex="10" dir="s" state="O"/>
    <connection from="H3H4" to="H4G4" fromLane="1" toLane="1" via=":H4_11_0" tl="H4" linkIndex="11" dir="l" state="o"/>
    <connection from="H3I3" to="I3I2" fromLane="0" toLane="0" via=":I3_12_0" tl="I3" linkIndex="12" dir="r" state="o"/>
    <connection from="H3I3" to="I3J3" fromLane="0" toLane="0" via=":I3_13_0" tl="I3" linkIndex="13" dir="s" state="o"/>
    <connection from="H3I3" to="I3J3" fromLane="1" toLane="1" via=":I3_13_1" tl="I3" linkIndex="14" dir="s" state="o"/>
    <connection from="H3I3" to="I3I4" fromLane="1" toLane="1" via=":I3_15_0" tl="I3" linkIndex="15" dir="l" state="o"/>
    <connection from="H4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_4_0" tl="G4" linkIndex="4" dir="r" state="o"/>
    <connection from="H4G4" to="G4F4" fromLane="0" toLane="0" via=":G4_5_0" tl="G4" linkIndex="5" dir="s" state="o"/>
    <connection from="H4G4" to="G4F4" fromLane="1" toLane="1" via=":G4_5_1" tl="G4" linkIndex="6" dir="s" state="o"/>
    <connection from="H4G4" to="G4G3" fromLane="1" toLane="1" via=":G4_7_0" tl="G4" linkIndex="7" dir="l" state="o"/>
    <connection from="H4H3" to="H3G3" fromLane="0" toLane="0" via=":H3_0_0" tl="H3" linkIndex="0" dir="r" state="O"/>
    <connection from="H4H3" to="H3H2" fromLane="0" toLane="0" via=":H3_1_0" tl="H3" linkIndex="1" dir="s" state="O"/>
    <connection from="H4H3" to="H3H2" fromLane="1" toLane="1" via=":H3_1_1" tl="H3" linkIndex="2" dir="s" state="O"/>
    <connection from="H4H3" to="H3I3" fromLane="1" toLane="1" via=":H3_3_0" tl="H3" linkIndex="3" dir="l" state="o"/>
    <connection from="H4H5" to="H5I5" fromLane="0" toLane="0" via=":H5_8_0" tl="H5" linkIndex="8" dir="r" state="O"/>
    <connection from="H4H5" to="H5H6" fromLane="0" toLane="0" via=":H5_9_0" tl="H5" linkIndex="9" dir="s" state="O"/>
    <connection from="H4H5" to="H5H6" fromLane="1" toLane="1" via=":H5_9_1" tl="H5" linkIndex="10" dir="s" state="O"/>
    <connection from="H4H5" to="H5G5" fromLane="1" toLane="1" via=":H5_11_0" tl="H5" linkIndex="11" dir="l" state="o"/>
    <connection from="H4I4" to="I4I3" fromLane="0" toLane="0" via=":I4_12_0" tl="I4" linkIndex="12" dir="r" state="o"/>
    <connection from="H4I4" to="I4J4" fromLane="0" toLane="0" via=":I4_13_0" tl="I4" linkIndex="13" dir="s" state="o"/>
    <connection from="H4I4" to="I4J4" fromLane="1" toLane="1" via=":I4_13_1" tl="I4" linkIndex="14" dir="s" state="o"/>
    <connection from="H4I4" to="I4I5" fromLane="1" toLane="1" via=":I4_15_0" tl="I4" linkIndex="15" dir="l" state="o"/>
    <connection from="H5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_4_0" tl="G5" linkIndex="4" dir="r" state="o"/>
    <connection from="H5G5" to="G5F5" fromLane="0" toLane="0" via=":G5_5_0" tl="G5" linkIndex="5" dir="s" state="o"/>
    <connection from="H5G5" to="G5F5" fromLane="1" toLane="1" via=":G5_5_1" tl="G5" linkIndex="6" dir="s" state="o"/>
    <connection from="H5G5" to="G5G4" fromLane="1" toLane="1" via=":G5_7_0" tl="G5" linkIndex="7" dir="l" state="o"/>
    <connection from="H5H4" to="H4G4" fromLane="0" toLane="0" via=":H4_0_0" tl="H4" linkIndex="0" dir="r" state="O"/>
    <connection from="H5H4" to="H4H3" fromLane="0" toLane="0" via=":H4_1_0" tl="H4" linkIndex="1" dir="s" state="O"/>
    <connection from="H5H4" to="H4H3" fromLane="1" toLane="1" via=":H4_1_1" tl="H4" linkIndex="2" dir="s" state="O"/>
    <connection from="H5H4" to="H4I4" fromLane="1" toLane="1" via=":H4_3_0" tl="H4" linkIndex="3" dir="l" state="o"/>
    <connection from="H5H6" to="H6I6" fromLane="0" toLane="0" via=":H6_8_0" tl="H6" linkIndex="8" dir="r" state="O"/>
    <connection from="H5H6" to="H6H7" fromLane="0" toLane="0" via=":H6_9_0" tl="H6" linkIndex="9" dir="s" state="O"/>
    <connection from="H5H6" to="H6H7" fromLane="1" toLane="1" via=":H6_9_1" tl="H6" linkIndex="10" dir="s" state="O"/>
    <connection from="H5H6" to="H6G6" fromLane="1" toLane="1" via=":H6_11_0" tl="H6" linkIndex="11" dir="l" state="o"/>
    <connection from="H5I5" to="I5I4" fromLane="0" toLane="0" via=":I5_12_0" tl="I5" linkIndex="12" dir="r" state="o"/>
    <connection from="H5I5" to="I5J5" fromLane="0" toLane="0" via=":I5_13_0" tl="I5" linkIndex="13" dir="s" state="o"/>
    <connection from="H5I5" to="I5J5" fromLane="1" toLane="1" via=":I5_13_1" tl="I5" linkIndex="14" dir="s" state="o"/>
    <connection from="H5I5" to="I5I6" fromLane="1" toLane="1" via=":I5_15_0" tl="I5" linkIndex="15" dir="l" state="o"/>
    <connection from="H6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_4_0" tl="G6" linkIndex="4" dir="r" state="o"/>
    <connection from="H6G6" to="G6F6" fromLane="0" toLane="0" via=":G6_5_0" tl="G6" linkIndex="5" dir="s" state="o"/>
    <connection from="H6G6" to="G6F6" fromLane="1" toLane="1" via=":G6_5_1" tl="G6" linkIndex="6" dir="s" state="o"/>
    <connection from="H6G6" to="G6G5" fromLane="1" toLane="1" via=":G6_7_0" tl="G6" linkIndex="7" dir="l" state="o"/>
    <connection from="H6H5" to="H5G5" fromLane="0" toLane="0" via=":H5_0_0" tl="H5" linkIndex="0" dir="r" state="O"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="0" via=":H5_1_0" tl="H5" linkIndex="1" dir="s" state="O"/>
    <connection from="H6H5" to="H5H4" fromLane="1" toLane="1" via=":H5_1_1" tl="H5" linkIndex="2" dir="s" state="O"/>
    <connection from="H6H5" to="H5I5" fromLane="1" toLane="1" via=":H5_3_0" tl="H5" linkIndex="3" dir="l" state="o"/>
    <connection from="H6H7" to="H7I7" fromLane="0" toLane="0" via=":H7_8_0" tl="H7" linkIndex="8" dir="r" state="O"/>
    <connection from="H6H7" to="H7H8" fromLane="0" toLane="0" via=":H7_9_0" tl="H7" linkIndex="9" dir="s" state="O"/>
    <connection from="H6H7" to="H7H8" fromLane="1" toLane="1" via=":H7_9_1" tl="H7" linkIndex="10" dir="s" state="O"/>
    <connection from="H6H7" to="H7G7" fromLane="1" toLane="1" via=":H7_11_0" tl="H7" linkIndex="11" dir="l" state="o"/>
    <connection from="H6I6" to="I6I5" fromLane="0" toLane="0" via=":I6_12_0" tl="I6" linkIndex="12" dir="r" state="o"/>
    <connection from="H6I6" to="I6J6" fromLane="0" toLane="0" via=":I6_13_0" tl="I6" linkIndex="13" dir="s" state="o"/>
    <connection from="H6I6" to="I6J6" fromLane="1" toLane="1" via=":I6_13_1" tl="I6" linkIndex="14" dir="s" state="o"/>
    <connection from="H6I6" to="I6I7" fromLane="1" toLane="1" via=":I6_15_0" tl="I6" linkIndex="15" dir="l" state="o"/>
    <connection from="H7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_4_0" tl="G7" linkIndex="4" dir="r" state="o"/>
    <connection from="H7G7" to="G7F7" fromLane="0" toLane="0" via=":G7_5_0" tl="G7" linkIndex="5" dir="s" state="o"/>
    <connection from="H7G7" to="G7F7" fromLane="1" toLane="1" via=":G7_5_1" tl="G7" linkIndex="6" dir="s" state="o"/>
    <connection from="H7G7" to="G7G6" fromLane="1" toLane="1" via=":G7_7_0" tl="G7" linkIndex="7" dir="l" state="o"/>
    <connection from="H7H6" to="H6G6" fromLane="0" toLane="0" via=":H6_0_0" tl="H6" linkIndex="0" dir="r" state="O"/>
    <connection from="H7H6" to="H6H5" fromLane="0" toLane="0" via=":H6_1_0" tl="H6" linkIndex="1" dir="s" state="O"/>
    <connection from="H7H6" to="H6H5" fromLane="1" toLane="1" via=":H6_1_1" tl="H6" linkIndex="2" dir="s" state="O"/>
    <connection from="H7H6" to="H6I6" fromLane="1" toLane="1" via=":H6_3_0" tl="H6" linkIndex="3" dir="l" state="o"/>
    <connection from="H7H8" to="H8I8" fromLane="0" toLane="0" via=":H8_8_0" tl="H8" linkIndex="8" dir="r" state="O"/>
    <connection from="H7H8" to="H8H9" fromLane="0" toLane="0" via=":H8_9_0" tl="H8" linkIndex="9" dir="s" state="O"/>
    <connection from="H7H8" to="H8H9" fromLane="1" toLane="1" via=":H8_9_1" tl="H8" linkIndex="10" dir="s" state="O"/>
    <connection from="H7H8" to="H8G8" fromLane="1" toLane="1" via=":H8_11_0" tl="H8" linkIndex="11" dir="l" state="o"/>
    <connection from="H7I7" to="I7I6" fromLane="0" toLane="0" via=":I7_12_0" tl="I7" linkIndex="12" dir="r" state="o"/>
    <connection from="H7I7" to="I7J7" fromLane="0" toLane="0" via=":I7_13_0" tl="I7" linkIndex="13" dir="s" state="o"/>
    <connection from="H7I7" to="I7J7" fromLane="1" toLane="1" via=":I7_13_1" tl="I7" linkIndex="14" dir="s" state="o"/>
    <connection from="H7I7" to="I7I8" fromLane="1" toLane="1" via=":I7_15_0" tl="I7" linkIndex="15" dir="l" state="o"/>
    <connection from="H8G8" to="G8G9" fromLane="0" toLane="0" via=":G8_4_0" tl="G8" linkIndex="4" dir="r" state="o"/>
    <connection from="H8G8" to="G8F8" fromLane="0" toLane="0" via=":G8_5_0" tl="G8" linkIndex="5" dir="s" state="o"/>
    <connection from="H8G8" to="G8F8" fromLane="1" toLane="1" via=":G8_5_1" tl="G8" linkIndex="6" dir="s" state="o"/>
    <connection from="H8G8" to="G8G7" fromLane="1" toLane="1" via=":G8_7_0" tl="G8" linkIndex="7" dir="l" state="o"/>
    <connection from="H8H7" to="H7G7" fromLane="0" toLane="0" via=":H7_0_0" tl="H7" linkIndex="0" dir="r" state="O"/>
    <connection from="H8H7" to="H7H6" fromLane="0" toLane="0" via=":H7_1_0" tl="H7" linkIndex="1" dir="s" state="O"/>
    <connection from="H8H7" to="H7H6" fromLane="1" toLane="1" via=":H7_1_1" tl="H7" linkIndex="2" dir="s" state="O"/>
    <connection from="H8H7" to="H7I7" fromLane="1" toLane="1" via=":H7_3_0" tl="H7" linkIndex="3" dir="l" state="o"/>
    <connection from="H8H9" to="H9I9" fromLane="0" toLane="0" via=":H9_3_0" tl="H9" linkIndex="3" dir="r" state="o"/>
    <connection from="H8H9" to="H9I9" fromLane="1" toLane="1" via=":H9_3_1" tl="H9" linkIndex="4" dir="r" state="o"/>
    <connection from="H8H9" to="H9G9" fromLane="1" toLane="1" via=":H9_5_0" tl="H9" linkIndex="5" dir="l" state="o"/>
    <connection from="H8I8" to="I8I7" fromLane="0" toLane="0" via=":I8_12_0" tl="I8" linkIndex="12" dir="r" state="o"/>
    <connection from="H8I8" to="I8J8" fromLane="0" toLane="0" via=":I8_13_0" tl="I8" linkIndex="13" dir="s" state="o"/>
    <connection from="H8I8" to="I8J8" fromLane="1" toLane="1" via=":I8_13_1" tl="I8" linkIndex="14" dir="s" state="o"/>
    <connection from="H8I8" to="I8I9" fromLane="1" toLane="1" via=":I8_15_0" tl="I8" linkIndex="15" dir="l" state="o"/>
    <connection from="H9G9" to="G9F9" fromLane="0" toLane="0" via=":G9_0_0" tl="G9" linkIndex="0" dir="s" state="O"/>
    <connection from="H9G9" to="G9F9" fromLane="1" toLane="1" via=":G9_0_1" tl="G9" linkIndex="1" dir="s" state="O"/>
    <connection from="H9G9" to="G9G8" fromLane="1" toLane="1" via=":G9_2_0" tl="G9" linkIndex="2" dir="l" state="o"/>
    <connection from="H9H8" to="H8G8" fromLane="0" toLane="0" via=":H8_0_0" tl="H8" linkIndex="0" dir="r" state="O"/>
    <connection from="H9H8" to="H8H7" fromLane="0" toLane="0" via=":H8_1_0" tl="H8" linkIndex="1" dir="s" state="O"/>
    <connection from="H9H8" to="H8H7" fromLane="1" toLane="1" via=":H8_1_1" tl="H8" linkIndex="2" dir="s" state="O"/>
    <connection from="H9H8" to="H8I8" fromLane="1" toLane="1" via=":H8_3_0" tl="H8" linkIndex="3" dir="l" state="o"/>
    <connection from="H9I9" to="I9I8" fromLane="0" toLane="0" via=":I9_6_0" tl="I9" linkIndex="6" dir="r" state="O"/>
    <connection from="H9I9" to="I9J9" fromLane="0" toLane="0" via=":I9_7_0" tl="I9" linkIndex="7" dir="s" state="O"/>
    <connection from="H9I9" to="I9J9" fromLane="1" toLane="1" via=":I9_7_1" tl="I9" linkIndex="8" dir="s" state="O"/>
    <connection from="I0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_3_0" tl="H0" linkIndex="3" dir="r" state="O"/>
    <connection from="I0H0" to="H0G0" fromLane="0" toLane="0" via=":H0_4_0" tl="H0" linkIndex="4" dir="s" state="O"/>
    <connection from="I0H0" to="H0G0" fromLane="1" toLane="1" via=":H0_4_1" tl="H0" linkIndex="5" dir="s" state="O"/>
    <connection from="I0I1" to="I1J1" fromLane="0" toLane="0" via=":I1_8_0" tl="I1" linkIndex="8" dir="r" state="O"/>
    <connection from="I0I1" to="I1I2" fromLane="0" toLane="0" via=":I1_9_0" tl="I1" linkIndex="9" dir="s" state="O"/>
    <connection from="I0I1" to="I1I2" fromLane="1" toLane="1" via=":I1_9_1" tl="I1" linkIndex="10" dir="s" state="O"/>
    <connection from="I0I1" to="I1H1" fromLane="1" toLane="1" via=":I1_11_0" tl="I1" linkIndex="11" dir="l" state="o"/>
    <connection from="I0J0" to="J0J1" fromLane="0" toLane="0" via=":J0_2_0" tl="J0" linkIndex="2" dir="l" state="O"/>
    <connection from="I0J0" to="J0J1" fromLane="1" toLane="1" via=":J0_2_1" tl="J0" linkIndex="3" dir="l" state="O"/>
    <connection from="I1H1" to="H1H2" fromLane="0" toLane="0" via=":H1_4_0" tl="H1" linkIndex="4" dir="r" state="o"/>
    <connection from="I1H1" to="H1G1" fromLane="0" toLane="0" via=":H1_5_0" tl="H1" linkIndex="5" dir="s" state="o"/>
    <connection from="I1H1" to="H1G1" fromLane="1" toLane="1" via=":H1_5_1" tl="H1" linkIndex="6" dir="s" state="o"/>
    <connection from="I1H1" to="H1H0" fromLane="1" toLane="1" via=":H1_7_0" tl="H1" linkIndex="7" dir="l" state="o"/>
    <connection from="I1I0" to="I0H0" fromLane="0" toLane="0" via=":I0_0_0" tl="I0" linkIndex="0" dir="r" state="o"/>
    <connection from="I1I0" to="I0H0" fromLane="1" toLane="1" via=":I0_0_1" tl="I0" linkIndex="1" dir="r" state="o"/>
    <connection from="I1I0" to="I0J0" fromLane="1" toLane="1" via=":I0_2_0" tl="I0" linkIndex="2" dir="l" state="o"/>
    <connection from="I1I2" to="I2J2" fromLane="0" toLane="0" via=":I2_8_0" tl="I2" linkIndex="8" dir="r" state="O"/>
    <connection from="I1I2" to="I2I3" fromLane="0" toLane="0" via=":I2_9_0" tl="I2" linkIndex="9" dir="s" state="O"/>
    <connection from="I1I2" to="I2I3" fromLane="1" toLane="1" via=":I2_9_1" tl="I2" linkIndex="10" dir="s" state="O"/>
    <connection from="I1I2" to="I2H2" fromLane="1" toLane="1" via=":I2_11_0" tl="I2" linkIndex="11" dir="l" state="o"/>
    <connection from="I1J1" to="J1J0" fromLane="0" toLane="0" via=":J1_6_0" tl="J1" linkIndex="6" dir="r" state="o"/>
    <connection from="I1J1" to="J1J0" fromLane="1" toLane="1" via=":J1_6_1" tl="J1" linkIndex="7" dir="r" state="o"/>
    <connection from="I1J1" to="J1J2" fromLane="1" toLane="1" via=":J1_8_0" tl="J1" linkIndex="8" dir="l" state="o"/>
    <connection from="I2H2" to="H2H3" fromLane="0" toLane="0" via=":H2_4_0" tl="H2" linkIndex="4" dir="r" state="o"/>
    <connection from="I2H2" to="H2G2" fromLane="0" toLane="0" via=":H2_5_0" tl="H2" linkIndex="5" dir="s" state="o"/>
    <connection from="I2H2" to="H2G2" fromLane="1" toLane="1" via=":H2_5_1" tl="H2" linkIndex="6" dir="s" state="o"/>
    <connection from="I2H2" to="H2H1" fromLane="1" toLane="1" via=":H2_7_0" tl="H2" linkIndex="7" dir="l" state="o"/>
    <connection from="I2I1" to="I1H1" fromLane="0" toLane="0" via=":I1_0_0" tl="I1" linkIndex="0" dir="r" state="O"/>
    <connection from="I2I1" to="I1I0" fromLane="0" toLane="0" via=":I1_1_0" tl="I1" linkIndex="1" dir="s" state="O"/>
    <connection from="I2I1" to="I1I0" fromLane="1" toLane="1" via=":I1_1_1" tl="I1" linkIndex="2" dir="s" state="O"/>
    <connection from="I2I1" to="I1J1" fromLane="1" toLane="1" via=":I1_3_0" tl="I1" linkIndex="3" dir="l" state="o"/>
    <connection from="I2I3" to="I3J3" fromLane="0" toLane="0" via=":I3_8_0" tl="I3" linkIndex="8" dir="r" state="O"/>
    <connection from="I2I3" to="I3I4" fromLane="0" toLane="0" via=":I3_9_0" tl="I3" linkIndex="9" dir="s" state="O"/>
    <connection from="I2I3" to="I3I4" fromLane="1" toLane="1" via=":I3_9_1" tl="I3" linkIndex="10" dir="s" state="O"/>
    <connection from="I2I3" to="I3H3" fromLane="1" toLane="1" via=":I3_11_0" tl="I3" linkIndex="11" dir="l" state="o"/>
    <connection from="I2J2" to="J2J1" fromLane="0" toLane="0" via=":J2_6_0" tl="J2" linkIndex="6" dir="r" state="o"/>
    <connection from="I2J2" to="J2J1" fromLane="1" toLane="1" via=":J2_6_1" tl="J2" linkIndex="7" dir="r" state="o"/>
    <connection from="I2J2" to="J2J3" fromLane="1" toLane="1" via=":J2_8_0" tl="J2" linkIndex="8" dir="l" state="o"/>
    <connection from="I3H3" to="H3H4" fromLane="0" toLane="0" via=":H3_4_0" tl="H3" linkIndex="4" dir="r" state="o"/>
    <connection from="I3H3" to="H3G3" fromLane="0" toLane="0" via=":H3_5_0" tl="H3" linkIndex="5" dir="s" state="o"/>
    <connection from="I3H3" to="H3G3" fromLane="1" toLane="1" via=":H3_5_1" tl="H3" linkIndex="6" dir="s" state="o"/>
    <connection from="I3H3" to="H3H2" fromLane="1" toLane="1" via=":H3_7_0" tl="H3" linkIndex="7" dir="l" state="o"/>
    <connection from="I3I2" to="I2H2" fromLane="0" toLane="0" via=":I2_0_0" tl="I2" linkIndex="0" dir="r" state="O"/>
    <connection from="I3I2" to="I2I1" fromLane="0" toLane="0" via=":I2_1_0" tl="I2" linkIndex="1" dir="s" state="O"/>
    <connection from="I3I2" to="I2I1" fromLane="1" toLane="1" via=":I2_1_1" tl="I2" linkIndex="2" dir="s" state="O"/>
    <connection from="I3I2" to="I2J2" fromLane="1" toLane="1" via=":I2_3_0" tl="I2" linkIndex="3" dir="l" state="o"/>
    <connection from="I3I4" to="I4J4" fromLane="0" toLane="0" via=":I4_8_0" tl="I4" linkIndex="8" dir="r" state="O"/>
    <connection from="I3I4" to="I4I5" fromLane="0" toLane="0" via=":I4_9_0" tl="I4" linkIndex="9" dir="s" state="O"/>
    <connection from="I3I4" to="I4I5" fromLane="1" toLane="1" via=":I4_9_1" tl="I4" linkIndex="10" dir="s" state="O"/>
    <connection from="I3I4" to="I4H4" fromLane="1" toLane="1" via=":I4_11_0" tl="I4" linkIndex="11" dir="l" state="o"/>
    <connection from="I3J3" to="J3J2" fromLane="0" toLane="0" via=":J3_6_0" tl="J3" linkIndex="6" dir="r" state="o"/>
    <connection from="I3J3" to="J3J2" fromLane="1" toLane="1" via=":J3_6_1" tl="J3" linkIndex="7" dir="r" state="o"/>
    <connection from="I3J3" to="J3J4" fromLane="1" toLane="1" via=":J3_8_0" tl="J3" linkIndex="8" dir="l" state="o"/>
    <connection from="I4H4" to="H4H5" fromLane="0" toLane="0" via=":H4_4_0" tl="H4" linkIndex="4" dir="r" state="o"/>
    <connection from="I4H4" to="H4G4" fromLane="0" toLane="0" via=":H4_5_0" tl="H4" linkIndex="5" dir="s" state="o"/>
    <connection from="I4H4" to="H4G4" fromLane="1" toLane="1" via=":H4_5_1" tl="H4" linkIndex="6" dir="s" state="o"/>
    <connection from="I4H4" to="H4H3" fromLane="1" toLane="1" via=":H4_7_0" tl="H4" linkIndex="7" dir="l" state="o"/>
    <connection from="I4I3" to="I3H3" fromLane="0" toLane="0" via=":I3_0_0" tl="I3" linkIndex="0" dir="r" state="O"/>
    <connection from="I4I3" to="I3I2" fromLane="0" toLane="0" via=":I3_1_0" tl="I3" linkIndex="1" dir="s" state="O"/>
    <connection from="I4I3" to="I3I2" fromLane="1" toLane="1" via=":I3_1_1" tl="I3" linkIndex="2" dir="s" state="O"/>
    <connection from="I4I3" to="I3J3" fromLane="1" toLane="1" via=":I3_3_0" tl="I3" linkIndex="3" dir="l" state="o"/>
    <connection from="I4I5" to="I5J5" fromLane="0" toLane="0" via=":I5_8_0" tl="I5" linkIndex="8" dir="r" state="O"/>
    <connection from="I4I5" to="I5I6" fromLane="0" toLane="0" via=":I5_9_0" tl="I5" linkIndex="9" dir="s" state="O"/>
    <connection from="I4I5" to="I5I6" fromLane="1" toLane="1" via=":I5_9_1" tl="I5" linkIndex="10" dir="s" state="O"/>
    <connection from="I4I5" to="I5H5" fromLane="1" toLane="1" via=":I5_11_0" tl="I5" linkIndex="11" dir="l" state="o"/>
    <connection from="I4J4" to="J4J3" fromLane="0" toLane="0" via=":J4_6_0" tl="J4" linkIndex="6" dir="r" state="o"/>
    <connection from="I4J4" to="J4J3" fromLane="1" toLane="1" via=":J4_6_1" tl="J4" linkIndex="7" dir="r" state="o"/>
    <connection from="I4J4" to="J4J5" fromLane="1" toLane="1" via=":J4_8_0" tl="J4" linkIndex="8" dir="l" state="o"/>
    <connection from="I5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_4_0" tl="H5" linkIndex="4" dir="r" state="o"/>
    <connection from="I5H5" to="H5G5" fromLane="0" toLane="0" via=":H5_5_0" tl="H5" linkIndex="5" dir="s" state="o"/>
    <connection from="I5H5" to="H5G5" fromLane="1" toLane="1" via=":H5_5_1" tl="H5" linkIndex="6" dir="s" state="o"/>
    <connection from="I5H5" to="H5H4" fromLane="1" toLane="1" via=":H5_7_0" tl="H5" linkIndex="7" dir="l" state="o"/>
    <connection from="I5I4" to="I4H4" fromLane="0" toLane="0" via=":I4_0_0" tl="I4" linkIndex="0" dir="r" state="O"/>
    <connection from="I5I4" to="I4I3" fromLane="0" toLane="0" via=":I4_1_0" tl="I4" linkIndex="1" dir="s" state="O"/>
    <connection from="I5I4" to="I4I3" fromLane="1" toLane="1" via=":I4_1_1" tl="I4" linkIndex="2" dir="s" state="O"/>
    <connection from="I5I4" to="I4J4" fromLane="1" toLane="1" via=":I4_3_0" tl="I4" linkIndex="3" dir="l" state="o"/>
    <connection from="I5I6" to="I6J6" fromLane="0" toLane="0" via=":I6_8_0" tl="I6" linkIndex="8" dir="r" state="O"/>
    <connection from="I5I6" to="I6I7" fromLane="0" toLane="0" via=":I6_9_0" tl="I6" linkIndex="9" dir="s" state="O"/>
    <connection from="I5I6" to="I6I7" fromLane="1" toLane="1" via=":I6_9_1" tl="I6" linkIndex="10" dir="s" state="O"/>
    <connection from="I5I6" to="I6H6" fromLane="1" toLane="1" via=":I6_11_0" tl="I6" linkIndex="11" dir="l" state="o"/>
    <connection from="I5J5" to="J5J4" fromLane="0" toLane="0" via=":J5_6_0" tl="J5" linkIndex="6" dir="r" state="o"/>
    <connection from="I5J5" to="J5J4" fromLane="1" toLane="1" via=":J5_6_1" tl="J5" linkIndex="7" dir="r" state="o"/>
    <connection from="I5J5" to="J5J6" fromLane="1" toLane="1" via=":J5_8_0" tl="J5" linkIndex="8" dir="l" state="o"/>
    <connection from="I6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_4_0" tl="H6" linkIndex="4" dir="r" state="o"/>
    <connection from="I6H6" to="H6G6" fromLane="0" toLane="0" via=":H6_5_0" tl="H6" linkIndex="5" dir="s" state="o"/>
    <connection from="I6H6" to="H6G6" fromLane="1" toLane="1" via=":H6_5_1" tl="H6" linkIndex="6" dir="s" state="o"/>
    <connection from="I6H6" to="H6H5" fromLane="1" toLane="1" via=":H6_7_0" tl="H6" linkIndex="7" dir="l" state="o"/>
    <connection from="I6I5" to="I5H5" fromLane="0" toLane="0" via=":I5_0_0" tl="I5" linkIndex="0" dir="r" state="O"/>
    <connection from="I6I5" to="I5I4" fromLane="0" toLane="0" via=":I5_1_0" tl="I5" linkIndex="1" dir="s" state="O"/>
    <connection from="I6I5" to="I5I4" fromLane="1" toLane="1" via=":I5_1_1" tl="I5" linkIndex="2" dir="s" state="O"/>
    <connection from="I6I5" to="I5J5" fromLane="1" toLane="1" via=":I5_3_0" tl="I5" linkIndex="3" dir="l" state="o"/>
    <connection from="I6I7" to="I7J7" fromLane="0" toLane="0" via=":I7_8_0" tl="I7" linkIndex="8" dir="r" state="O"/>
    <connection from="I6I7" to="I7I8" fromLane="0" toLane="0" via=":I7_9_0" tl="I7" linkIndex="9" dir="s" state="O"/>
    <connection from="I6I7" to="I7I8" fromLane="1" toLane="1" via=":I7_9_1" tl="I7" linkIndex="10" dir="s" state="O"/>
    <connection from="I6I7" to="I7H7" fromLane="1" toLane="1" via=":I7_11_0" tl="I7" linkIndex="11" dir="l" state="o"/>
    <connection from="I6J6" to="J6J5" fromLane="0" toLane="0" via=":J6_6_0" tl="J6" linkIndex="6" dir="r" state="o"/>
    <connection from="I6J6" to="J6J5" fromLane="1" toLane="1" via=":J6_6_1" tl="J6" linkIndex="7" dir="r" state="o"/>
    <connection from="I6J6" to="J6J7" fromLane="1" toLane="1" via=":J6_8_0" tl="J6" linkIndex="8" dir="l" state="o"/>
    <connection from="I7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_4_0" tl="H7" linkIndex="4" dir="r" state="o"/>
    <connection from="I7H7" to="H7G7" fromLane="0" toLane="0" via=":H7_5_0" tl="H7" linkIndex="5" dir="s" state="o"/>
    <connection from="I7H7" to="H7G7" fromLane="1" toLane="1" via=":H7_5_1" tl="H7" linkIndex="6" dir="s" state="o"/>
    <connection from="I7H7" to="H7H6" fromLane="1" toLane="1" via=":H7_7_0" tl="H7" linkIndex="7" dir="l" state="o"/>
    <connection from="I7I6" to="I6H6" fromLane="0" toLane="0" via=":I6_0_0" tl="I6" linkIndex="0" dir="r" state="O"/>
    <connection from="I7I6" to="I6I5" fromLane="0" toLane="0" via=":I6_1_0" tl="I6" linkIndex="1" dir="s" state="O"/>
    <connection from="I7I6" to="I6I5" fromLane="1" toLane="1" via=":I6_1_1" tl="I6" linkIndex="2" dir="s" state="O"/>
    <connection from="I7I6" to="I6J6" fromLane="1" toLane="1" via=":I6_3_0" tl="I6" linkIndex="3" dir="l" state="o"/>
    <connection from="I7I8" to="I8J8" fromLane="0" toLane="0" via=":I8_8_0" tl="I8" linkIndex="8" dir="r" state="O"/>
    <connection from="I7I8" to="I8I9" fromLane="0" toLane="0" via=":I8_9_0" tl="I8" linkIndex="9" dir="s" state="O"/>
    <connection from="I7I8" to="I8I9" fromLane="1" toLane="1" via=":I8_9_1" tl="I8" linkIndex="10" dir="s" state="O"/>
    <connection from="I7I8" to="I8H8" fromLane="1" toLane="1" via=":I8_11_0" tl="I8" linkIndex="11" dir="l" state="o"/>
    <connection from="I7J7" to="J7J6" fromLane="0" toLane="0" via=":J7_6_0" tl="J7" linkIndex="6" dir="r" state="o"/>
    <connection from="I7J7" to="J7J6" fromLane="1" toLane="1" via=":J7_6_1" tl="J7" linkIndex="7" dir="r" state="o"/>
    <connection from="I7J7" to="J7J8" fromLane="1" toLane="1" via=":J7_8_0" tl="J7" linkIndex="8" dir="l" state="o"/>
    <connection from="I8H8" to="H8H9" fromLane="0" toLane="0" via=":H8_4_0" tl="H8" linkIndex="4" dir="r" state="o"/>
    <connection from="I8H8" to="H8G8" fromLane="0" toLane="0" via=":H8_5_0" tl="H8" linkIndex="5" dir="s" state="o"/>
    <connection from="I8H8" to="H8G8" fromLane="1" toLane="1" via=":H8_5_1" tl="H8" linkIndex="6" dir="s" state="o"/>
    <connection from="I8H8" to="H8H7" fromLane="1" toLane="1" via=":H8_7_0" tl="H8" linkIndex="7" dir="l" state="o"/>
    <connection from="I8I7" to="I7H7" fromLane="0" toLane="0" via=":I7_0_0" tl="I7" linkIndex="0" dir="r" state="O"/>
    <connection from="I8I7" to="I7I6" fromLane="0" toLane="0" via=":I7_1_0" tl="I7" linkIndex="1" dir="s" state="O"/>
    <connection from="I8I7" to="I7I6" fromLane="1" toLane="1" via=":I7_1_1" tl="I7" linkIndex="2" dir="s" state="O"/>
    <connection from="I8I7" to="I7J7" fromLane="1" toLane="1" via=":I7_3_0" tl="I7" linkIndex="3" dir="l" state="o"/>
    <connection from="I8I9" to="I9J9" fromLane="0" toLane="0" via=":I9_3_0" tl="I9" linkIndex="3" dir="r" state="o"/>
    <connection from="I8I9" to="I9J9" fromLane="1" toLane="1" via=":I9_3_1" tl="I9" linkIndex="4" dir="r" state="o"/>
    <connection from="I8I9" to="I9H9" fromLane="1" toLane="1" via=":I9_5_0" tl="I9" linkIndex="5" dir="l" state="o"/>
    <connection from="I8J8" to="J8J7" fromLane="0" toLane="0" via=":J8_6_0" tl="J8" linkIndex="6" dir="r" state="o"/>
    <connection from="I8J8" to="J8J7" fromLane="1" toLane="1" via=":J8_6_1" tl="J8" linkIndex="7" dir="r" state="o"/>
    <connection from="I8J8" to="J8J9" fromLane="1" toLane="1" via=":J8_8_0" tl="J8" linkIndex="8" dir="l" state="o"/>
    <connection from="I9H9" to="H9G9" fromLane="0" toLane="0" via=":H9_0_0" tl="H9" linkIndex="0" dir="s" state="O"/>
    <connection from="I9H9" to="H9G9" fromLane="1" toLane="1" via=":H9_0_1" tl="H9" linkIndex="1" dir="s" state="O"/>
    <connection from="I9H9" to="H9H8" fromLane="1" toLane="1" via=":H9_2_0" tl="H9" linkIndex="2" dir="l" state="o"/>
    <connection from="I9I8" to="I8H8" fromLane="0" toLane="0" via=":I8_0_0" tl="I8" linkIndex="0" dir="r" state="O"/>
    <connection from="I9I8" to="I8I7" fromLane="0" toLane="0" via=":I8_1_0" tl="I8" linkIndex="1" dir="s" state="O"/>
    <connection from="I9I8" to="I8I7" fromLane="1" toLane="1" via=":I8_1_1" tl="I8" linkIndex="2" dir="s" state="O"/>
    <connection from="I9I8" to="I8J8" fromLane="1" toLane="1" via=":I8_3_0" tl="I8" linkIndex="3" dir="l" state="o"/>
    <connection from="I9J9" to="J9J8" fromLane="0" toLane="0" via=":J9_2_0" tl="J9" linkIndex="2" dir="r" state="O"/>
    <connection from="I9J9" to="J9J8" fromLane="1" toLane="1" via=":J9_2_1" tl="J9" linkIndex="3" dir="r" state="O"/>
    <connection from="J0I0" to="I0I1" fromLane="0" toLane="0" via=":I0_3_0" tl="I0" linkIndex="3" dir="r" state="O"/>
    <connection from="J0I0" to="I0H0" fromLane="0" toLane="0" via=":I0_4_0" tl="I0" linkIndex="4" dir="s" state="O"/>
    <connection from="J0I0" to="I0H0" fromLane="1" toLane="1" via=":I0_4_1" tl="I0" linkIndex="5" dir="s" state="O"/>
    <connection from="J0J1" to="J1J2" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="s" state="O"/>
    <connection from="J0J1" to="J1J2" fromLane="1" toLane="1" via=":J1_3_1" tl="J1" linkIndex="4" dir="s" state="O"/>
    <connection from="J0J1" to="J1I1" fromLane="1" toLane="1" via=":J1_5_0" tl="J1" linkIndex="5" dir="l" state="o"/>
    <connection from="J1I1" to="I1I2" fromLane="0" toLane="0" via=":I1_4_0" tl="I1" linkIndex="4" dir="r" state="o"/>
    <connection from="J1I1" to="I1H1" fromLane="0" toLane="0" via=":I1_5_0" tl="I1" linkIndex="5" dir="s" state="o"/>
    <connection from="J1I1" to="I1H1" fromLane="1" toLane="1" via=":I1_5_1" tl="I1" linkIndex="6" dir="s" state="o"/>
    <connection from="J1I1" to="I1I0" fromLane="1" toLane="1" via=":I1_7_0" tl="I1" linkIndex="7" dir="l" state="o"/>
    <connection from="J1J0" to="J0I0" fromLane="0" toLane="0" via=":J0_0_0" tl="J0" linkIndex="0" dir="r" state="O"/>
    <connection from="J1J0" to="J0I0" fromLane="1" toLane="1" via=":J0_0_1" tl="J0" linkIndex="1" dir="r" state="O"/>
    <connection from="J1J2" to="J2J3" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="s" state="O"/>
    <connection from="J1J2" to="J2J3" fromLane="1" toLane="1" via=":J2_3_1" tl="J2" linkIndex="4" dir="s" state="O"/>
    <connection from="J1J2" to="J2I2" fromLane="1" toLane="1" via=":J2_5_0" tl="J2" linkIndex="5" dir="l" state="o"/>
    <connection from="J2I2" to="I2I3" fromLane="0" toLane="0" via=":I2_4_0" tl="I2" linkIndex="4" dir="r" state="o"/>
    <connection from="J2I2" to="I2H2" fromLane="0" toLane="0" via=":I2_5_0" tl="I2" linkIndex="5" dir="s" state="o"/>
    <connection from="J2I2" to="I2H2" fromLane="1" toLane="1" via=":I2_5_1" tl="I2" linkIndex="6" dir="s" state="o"/>
    <connection from="J2I2" to="I2I1" fromLane="1" toLane="1" via=":I2_7_0" tl="I2" linkIndex="7" dir="l" state="o"/>
    <connection from="J2J1" to="J1I1" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="O"/>
    <connection from="J2J1" to="J1J0" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="O"/>
    <connection from="J2J1" to="J1J0" fromLane="1" toLane="1" via=":J1_1_1" tl="J1" linkIndex="2" dir="s" state="O"/>
    <connection from="J2J3" to="J3J4" fromLane="0" toLane="0" via=":J3_3_0" tl="J3" linkIndex="3" dir="s" state="O"/>
    <connection from="J2J3" to="J3J4" fromLane="1" toLane="1" via=":J3_3_1" tl="J3" linkIndex="4" dir="s" state="O"/>
    <connection from="J2J3" to="J3I3" fromLane="1" toLane="1" via=":J3_5_0" tl="J3" linkIndex="5" dir="l" state="o"/>
    <connection from="J3I3" to="I3I4" fromLane="0" toLane="0" via=":I3_4_0" tl="I3" linkIndex="4" dir="r" state="o"/>
    <connection from="J3I3" to="I3H3" fromLane="0" toLane="0" via=":I3_5_0" tl="I3" linkIndex="5" dir="s" state="o"/>
    <connection from="J3I3" to="I3H3" fromLane="1" toLane="1" via=":I3_5_1" tl="I3" linkIndex="6" dir="s" state="o"/>
    <connection from="J3I3" to="I3I2" fromLane="1" toLane="1" via=":I3_7_0" tl="I3" linkIndex="7" dir="l" state="o"/>
    <connection from="J3J2" to="J2I2" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="O"/>
    <connection from="J3J2" to="J2J1" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="O"/>
    <connection from="J3J2" to="J2J1" fromLane="1" toLane="1" via=":J2_1_1" tl="J2" linkIndex="2" dir="s" state="O"/>
    <connection from="J3J4" to="J4J5" fromLane="0" toLane="0" via=":J4_3_0" tl="J4" linkIndex="3" dir="s" state="O"/>
    <connection from="J3J4" to="J4J5" fromLane="1" toLane="1" via=":J4_3_1" tl="J4" linkIndex="4" dir="s" state="O"/>
    <connection from="J3J4" to="J4I4" fromLane="1" toLane="1" via=":J4_5_0" tl="J4" linkIndex="5" dir="l" state="o"/>
    <connection from="J4I4" to="I4I5" fromLane="0" toLane="0" via=":I4_4_0" tl="I4" linkIndex="4" dir="r" state="o"/>
    <connection from="J4I4" to="I4H4" fromLane="0" toLane="0" via=":I4_5_0" tl="I4" linkIndex="5" dir="s" state="o"/>
    <connection from="J4I4" to="I4H4" fromLane="1" toLane="1" via=":I4_5_1" tl="I4" linkIndex="6" dir="s" state="o"/>
    <connection from="J4I4" to="I4I3" fromLane="1" toLane="1" via=":I4_7_0" tl="I4" linkIndex="7" dir="l" state="o"/>
    <connection from="J4J3" to="J3I3" fromLane="0" toLane="0" via=":J3_0_0" tl="J3" linkIndex="0" dir="r" state="O"/>
    <connection from="J4J3" to="J3J2" fromLane="0" toLane="0" via=":J3_1_0" tl="J3" linkIndex="1" dir="s" state="O"/>
    <connection from="J4J3" to="J3J2" fromLane="1" toLane="1" via=":J3_1_1" tl="J3" linkIndex="2" dir="s" state="O"/>
    <connection from="J4J5" to="J5J6" fromLane="0" toLane="0" via=":J5_3_0" tl="J5" linkIndex="3" dir="s" state="O"/>
    <connection from="J4J5" to="J5J6" fromLane="1" toLane="1" via=":J5_3_1" tl="J5" linkIndex="4" dir="s" state="O"/>
    <connection from="J4J5" to="J5I5" fromLane="1" toLane="1" via=":J5_5_0" tl="J5" linkIndex="5" dir="l" state="o"/>
    <connection from="J5I5" to="I5I6" fromLane="0" toLane="0" via=":I5_4_0" tl="I5" linkIndex="4" dir="r" state="o"/>
    <connection from="J5I5" to="I5H5" fromLane="0" toLane="0" via=":I5_5_0" tl="I5" linkIndex="5" dir="s" state="o"/>
    <connection from="J5I5" to="I5H5" fromLane="1" toLane="1" via=":I5_5_1" tl="I5" linkIndex="6" dir="s" state="o"/>
    <connection from="J5I5" to="I5I4" fromLane="1" toLane="1" via=":I5_7_0" tl="I5" linkIndex="7" dir="l" state="o"/>
    <connection from="J5J4" to="J4I4" fromLane="0" toLane="0" via=":J4_0_0" tl="J4" linkIndex="0" dir="r" state="O"/>
    <connection from="J5J4" to="J4J3" fromLane="0" toLane="0" via=":J4_1_0" tl="J4" linkIndex="1" dir="s" state="O"/>
    <connection from="J5J4" to="J4J3" fromLane="1" toLane="1" via=":J4_1_1" tl="J4" linkIndex="2" dir="s" state="O"/>
    <connection from="J5J6" to="J6J7" fromLane="0" toLane="0" via=":J6_3_0" tl="J6" linkIndex="3" dir="s" state="O"/>
    <connection from="J5J6" to="J6J7" fromLane="1" toLane="1" via=":J6_3_1" tl="J6" linkIndex="4" dir="s" state="O"/>
    <connection from="J5J6" to="J6I6" fromLane="1" toLane="1" via=":J6_5_0" tl="J6" linkIndex="5" dir="l" state="o"/>
    <connection from="J6I6" to="I6I7" fromLane="0" toLane="0" via=":I6_4_0" tl="I6" linkIndex="4" dir="r" state="o"/>
    <connection from="J6I6" to="I6H6" fromLane="0" toLane="0" via=":I6_5_0" tl="I6" linkIndex="5" dir="s" state="o"/>
    <connection from="J6I6" to="I6H6" fromLane="1" toLane="1" via=":I6_5_1" tl="I6" linkIndex="6" dir="s" state="o"/>
    <connection from="J6I6" to="I6I5" fromLane="1" toLane="1" via=":I6_7_0" tl="I6" linkIndex="7" dir="l" state="o"/>
    <connection from="J6J5" to="J5I5" fromLane="0" toLane="0" via=":J5_0_0" tl="J5" linkIndex="0" dir="r" state="O"/>
    <connection from="J6J5" to="J5J4" fromLane="0" toLane="0" via=":J5_1_0" tl="J5" linkIndex="1" dir="s" state="O"/>
    <connection from="J6J5" to="J5J4" fromLane="1" toLane="1" via=":J5_1_1" tl="J5" linkIndex="2" dir="s" state="O"/>
    <connection from="J6J7" to="J7J8" fromLane="0" toLane="0" via=":J7_3_0" tl="J7" linkIndex="3" dir="s" state="O"/>
    <connection from="J6J7" to="J7J8" fromLane="1" toLane="1" via=":J7_3_1" tl="J7" linkIndex="4" dir="s" state="O"/>
    <connection from="J6J7" to="J7I7" fromLane="1" toLane="1" via=":J7_5_0" tl="J7" linkIndex="5" dir="l" state="o"/>
    <connection from="J7I7" to="I7I8" fromLane="0" toLane="0" via=":I7_4_0" tl="I7" linkIndex="4" dir="r" state="o"/>
    <connection from="J7I7" to="I7H7" fromLane="0" toLane="0" via=":I7_5_0" tl="I7" linkIndex="5" dir="s" state="o"/>
    <connection from="J7I7" to="I7H7" fromLane="1" toLane="1" via=":I7_5_1" tl="I7" linkIndex="6" dir="s" state="o"/>
    <connection from="J7I7" to="I7I6" fromLane="1" toLane="1" via=":I7_7_0" tl="I7" linkIndex="7" dir="l" state="o"/>
    <connection from="J7J6" to="J6I6" fromLane="0" toLane="0" via=":J6_0_0" tl="J6" linkIndex="0" dir="r" state="O"/>
    <connection from="J7J6" to="J6J5" fromLane="0" toLane="0" via=":J6_1_0" tl="J6" linkIndex="1" dir="s" state="O"/>
    <connection from="J7J6" to="J6J5" fromLane="1" toLane="1" via=":J6_1_1" tl="J6" linkIndex="2" dir="s" state="O"/>
    <connection from="J7J8" to="J8J9" fromLane="0" toLane="0" via=":J8_3_0" tl="J8" linkIndex="3" dir="s" state="O"/>
    <connection from="J7J8" to="J8J9" fromLane="1" toLane="1" via=":J8_3_1" tl="J8" linkIndex="4" dir="s" state="O"/>
    <connection from="J7J8" to="J8I8" fromLane="1" toLane="1" via=":J8_5_0" tl="J8" linkIndex="5" dir="l" state="o"/>
    <connection from="J8I8" to="I8I9" fromLane="0" toLane="0" via=":I8_4_0" tl="I8" linkIndex="4" dir="r" state="o"/>
    <connection from="J8I8" to="I8H8" fromLane="0" toLane="0" via=":I8_5_0" tl="I8" linkIndex="5" dir="s" state="o"/>
    <connection from="J8I8" to="I8H8" fromLane="1" toLane="1" via=":I8_5_1" tl="I8" linkIndex="6" dir="s" state="o"/>
    <connection from="J8I8" to="I8I7" fromLane="1" toLane="1" via=":I8_7_0" tl="I8" linkIndex="7" dir="l" state="o"/>
    <connection from="J8J7" to="J7I7" fromLane="0" toLane="0" via=":J7_0_0" tl="J7" linkIndex="0" dir="r" state="O"/>
    <connection from="J8J7" to="J7J6" fromLane="0" toLane="0" via=":J7_1_0" tl="J7" linkIndex="1" dir="s" state="O"/>
    <connection from="J8J7" to="J7J6" fromLane="1" toLane="1" via=":J7_1_1" tl="J7" linkIndex="2" dir="s" state="O"/>
    <connection from="J8J9" to="J9I9" fromLane="0" toLane="0" via=":J9_0_0" tl="J9" linkIndex="0" dir="l" state="O"/>
    <connection from="J8J9" to="J9I9" fromLane="1" toLane="1" via=":J9_0_1" tl="J9" linkIndex="1" dir="l" state="O"/>
    <connection from="J9I9" to="I9H9" fromLane="0" toLane="0" via=":I9_0_0" tl="I9" linkIndex="0" dir="s" state="O"/>
    <connection from="J9I9" to="I9H9" fromLane="1" toLane="1" via=":I9_0_1" tl="I9" linkIndex="1" dir="s" state="O"/>
    <connection from="J9I9" to="I9I8" fromLane="1" toLane="1" via=":I9_2_0" tl="I9" linkIndex="2" dir="l" state="o"/>
    <connection from="J9J8" to="J8I8" fromLane="0" toLane="0" via=":J8_0_0" tl="J8" linkIndex="0" dir="r" state="O"/>
    <connection from="J9J8" to="J8J7" fromLane="0" toLane="0" via=":J8_1_0" tl="J8" linkIndex="1" dir="s" state="O"/>
    <connection from="J9J8" to="J8J7" fromLane="1" toLane="1" via=":J8_1_1" tl="J8" linkIndex="2" dir="s" state="O"/>
    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_9_0" dir="l" state="m"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="1" via=":A4_9_0" dir="l" state="m"/>
    <connection from=":A4_9" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_3" to="A4A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_3" to="A4A5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A4_5" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_7" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_7" to="A4A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="0" toLane="1" via=":A5_9_0" dir="l" state="m"/>
    <connection from=":A5_9" to="A5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_3" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_3" to="A5A6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A5_5" to="A5A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_6" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_7" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_7" to="A5A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_2" to="A6B6" fromLane="0" toLane="1" via=":A6_9_0" dir="l" state="m"/>
    <connection from=":A6_9" to="A6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_3" to="A6A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_3" to="A6A7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A6_5" to="A6A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_6" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_7" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_7" to="A6A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="0" toLane="1" via=":A7_9_0" dir="l" state="m"/>
    <connection from=":A7_9" to="A7B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A7_3" to="A7A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_3" to="A7A8" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A7_5" to="A7A6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A7_6" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_7" to="A7A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_7" to="A7A8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A8_0" to="A8A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A8_0" to="A8A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A8_2" to="A8B8" fromLane="0" toLane="1" via=":A8_9_0" dir="l" state="m"/>
    <connection from=":A8_9" to="A8B8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A8_3" to="A8A9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A8_3" to="A8A9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A8_5" to="A8A7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A8_6" to="A8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A8_7" to="A8A9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A8_7" to="A8A9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A9_0" to="A9A8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A9_0" to="A9A8" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A9_2" to="A9B9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A9_2" to="A9B9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="1" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="1" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="1" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="1" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_9" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_9" to="B5B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_11" to="B5A5" fromLane="0" toLane="1" via=":B5_18_0" dir="l" state="m"/>
    <connection from=":B5_18" to="B5A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_12" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_15" to="B5B6" fromLane="0" toLane="1" via=":B5_19_0" dir="l" state="m"/>
    <connection from=":B5_19" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_16_0" dir="l" state="m"/>
    <connection from=":B6_16" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_5" to="B6A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_7" to="B6B5" fromLane="0" toLane="1" via=":B6_17_0" dir="l" state="m"/>
    <connection from=":B6_17" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_9" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_9" to="B6B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_11" to="B6A6" fromLane="0" toLane="1" via=":B6_18_0" dir="l" state="m"/>
    <connection from=":B6_18" to="B6A6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_12" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_13" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_13" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_15" to="B6B7" fromLane="0" toLane="1" via=":B6_19_0" dir="l" state="m"/>
    <connection from=":B6_19" to="B6B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_1" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_1" to="B7B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_3" to="B7C7" fromLane="0" toLane="1" via=":B7_16_0" dir="l" state="m"/>
    <connection from=":B7_16" to="B7C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_4" to="B7B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_5" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_5" to="B7A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_7" to="B7B6" fromLane="0" toLane="1" via=":B7_17_0" dir="l" state="m"/>
    <connection from=":B7_17" to="B7B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_8" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_9" to="B7B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_9" to="B7B8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_11" to="B7A7" fromLane="0" toLane="1" via=":B7_18_0" dir="l" state="m"/>
    <connection from=":B7_18" to="B7A7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_12" to="B7B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_13" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_13" to="B7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_15" to="B7B8" fromLane="0" toLane="1" via=":B7_19_0" dir="l" state="m"/>
    <connection from=":B7_19" to="B7B8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B8_0" to="B8A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_1" to="B8B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_1" to="B8B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_3" to="B8C8" fromLane="0" toLane="1" via=":B8_16_0" dir="l" state="m"/>
    <connection from=":B8_16" to="B8C8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B8_4" to="B8B9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_5" to="B8A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_5" to="B8A8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_7" to="B8B7" fromLane="0" toLane="1" via=":B8_17_0" dir="l" state="m"/>
    <connection from=":B8_17" to="B8B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B8_8" to="B8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_9" to="B8B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_9" to="B8B9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_11" to="B8A8" fromLane="0" toLane="1" via=":B8_18_0" dir="l" state="m"/>
    <connection from=":B8_18" to="B8A8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B8_12" to="B8B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_13" to="B8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_13" to="B8C8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_15" to="B8B9" fromLane="0" toLane="1" via=":B8_19_0" dir="l" state="m"/>
    <connection from=":B8_19" to="B8B9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B9_0" to="B9A9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_0" to="B9A9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B9_2" to="B9B8" fromLane="0" toLane="1" via=":B9_9_0" dir="l" state="m"/>
    <connection from=":B9_9" to="B9B8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B9_3" to="B9C9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B9_3" to="B9C9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B9_5" to="B9A9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B9_6" to="B9B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B9_7" to="B9C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_7" to="B9C9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" via=":C0_9_0" dir="l" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="1" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5D5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_7" to="C5C4" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_8" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_9" to="C5C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="1" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_12" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_13" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_13" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_15" to="C5C6" fromLane="0" toLane="1" via=":C5_19_0" dir="l" state="m"/>
    <connection from=":C5_19" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_7" to="C6C5" fromLane="0" toLane="1" via=":C6_17_0" dir="l" state="m"/>
    <connection from=":C6_17" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_8" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_9" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_9" to="C6C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_11" to="C6B6" fromLane="0" toLane="1" via=":C6_18_0" dir="l" state="m"/>
    <connection from=":C6_18" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_12" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_15" to="C6C7" fromLane="0" toLane="1" via=":C6_19_0" dir="l" state="m"/>
    <connection from=":C6_19" to="C6C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_1" to="C7C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_1" to="C7C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_3" to="C7D7" fromLane="0" toLane="1" via=":C7_16_0" dir="l" state="m"/>
    <connection from=":C7_16" to="C7D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_4" to="C7C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_5" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_5" to="C7B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_7" to="C7C6" fromLane="0" toLane="1" via=":C7_17_0" dir="l" state="m"/>
    <connection from=":C7_17" to="C7C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_8" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_9" to="C7C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_9" to="C7C8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_11" to="C7B7" fromLane="0" toLane="1" via=":C7_18_0" dir="l" state="m"/>
    <connection from=":C7_18" to="C7B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_12" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_13" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_13" to="C7D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_15" to="C7C8" fromLane="0" toLane="1" via=":C7_19_0" dir="l" state="m"/>
    <connection from=":C7_19" to="C7C8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C8_0" to="C8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_1" to="C8C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_1" to="C8C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C8_3" to="C8D8" fromLane="0" toLane="1" via=":C8_16_0" dir="l" state="m"/>
    <connection from=":C8_16" to="C8D8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C8_4" to="C8C9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_5" to="C8B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_5" to="C8B8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C8_7" to="C8C7" fromLane="0" toLane="1" via=":C8_17_0" dir="l" state="m"/>
    <connection from=":C8_17" to="C8C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C8_8" to="C8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_9" to="C8C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_9" to="C8C9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C8_11" to="C8B8" fromLane="0" toLane="1" via=":C8_18_0" dir="l" state="m"/>
    <connection from=":C8_18" to="C8B8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C8_12" to="C8C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_13" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_13" to="C8D8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C8_15" to="C8C9" fromLane="0" toLane="1" via=":C8_19_0" dir="l" state="m"/>
    <connection from=":C8_19" to="C8C9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C9_0" to="C9B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C9_0" to="C9B9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C9_2" to="C9C8" fromLane="0" toLane="1" via=":C9_9_0" dir="l" state="m"/>
    <connection from=":C9_9" to="C9C8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C9_3" to="C9D9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C9_3" to="C9D9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C9_5" to="C9B9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C9_6" to="C9C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C9_7" to="C9D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C9_7" to="C9D9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" via=":D0_9_0" dir="l" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_18_0" dir="l" state="m"/>
    <connection from=":D3_18" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_16_0" dir="l" state="m"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="1" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="1" via=":D4_18_0" dir="l" state="m"/>
    <connection from=":D4_18" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_15" to="D4D5" fromLane="0" toLane="1" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5E5" fromLane="0" toLane="1" via=":D5_16_0" dir="l" state="m"/>
    <connection from=":D5_16" to="D5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_7" to="D5D4" fromLane="0" toLane="1" via=":D5_17_0" dir="l" state="m"/>
    <connection from=":D5_17" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_8" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_9" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_9" to="D5D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_11" to="D5C5" fromLane="0" toLane="1" via=":D5_18_0" dir="l" state="m"/>
    <connection from=":D5_18" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_12" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_13" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_13" to="D5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_15" to="D5D6" fromLane="0" toLane="1" via=":D5_19_0" dir="l" state="m"/>
    <connection from=":D5_19" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" via=":D6_16_0" dir="l" state="m"/>
    <connection from=":D6_16" to="D6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_7" to="D6D5" fromLane="0" toLane="1" via=":D6_17_0" dir="l" state="m"/>
    <connection from=":D6_17" to="D6D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_8" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_9" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_9" to="D6D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_11" to="D6C6" fromLane="0" toLane="1" via=":D6_18_0" dir="l" state="m"/>
    <connection from=":D6_18" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_12" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_15" to="D6D7" fromLane="0" toLane="1" via=":D6_19_0" dir="l" state="m"/>
    <connection from=":D6_19" to="D6D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_1" to="D7D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_1" to="D7D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_3" to="D7E7" fromLane="0" toLane="1" via=":D7_16_0" dir="l" state="m"/>
    <connection from=":D7_16" to="D7E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_4" to="D7D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_5" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_5" to="D7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_7" to="D7D6" fromLane="0" toLane="1" via=":D7_17_0" dir="l" state="m"/>
    <connection from=":D7_17" to="D7D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_8" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_9" to="D7D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_9" to="D7D8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_11" to="D7C7" fromLane="0" toLane="1" via=":D7_18_0" dir="l" state="m"/>
    <connection from=":D7_18" to="D7C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_12" to="D7D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_13" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_13" to="D7E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_15" to="D7D8" fromLane="0" toLane="1" via=":D7_19_0" dir="l" state="m"/>
    <connection from=":D7_19" to="D7D8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D8_0" to="D8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_1" to="D8D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_1" to="D8D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D8_3" to="D8E8" fromLane="0" toLane="1" via=":D8_16_0" dir="l" state="m"/>
    <connection from=":D8_16" to="D8E8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D8_4" to="D8D9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_5" to="D8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_5" to="D8C8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D8_7" to="D8D7" fromLane="0" toLane="1" via=":D8_17_0" dir="l" state="m"/>
    <connection from=":D8_17" to="D8D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D8_8" to="D8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_9" to="D8D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_9" to="D8D9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D8_11" to="D8C8" fromLane="0" toLane="1" via=":D8_18_0" dir="l" state="m"/>
    <connection from=":D8_18" to="D8C8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D8_12" to="D8D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_13" to="D8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_13" to="D8E8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D8_15" to="D8D9" fromLane="0" toLane="1" via=":D8_19_0" dir="l" state="m"/>
    <connection from=":D8_19" to="D8D9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D9_0" to="D9C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D9_0" to="D9C9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D9_2" to="D9D8" fromLane="0" toLane="1" via=":D9_9_0" dir="l" state="m"/>
    <connection from=":D9_9" to="D9D8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D9_3" to="D9E9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D9_3" to="D9E9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D9_5" to="D9C9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D9_6" to="D9D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D9_7" to="D9E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D9_7" to="D9E9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E0_2" to="E0F0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_3" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_6" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_6" to="E0F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_8" to="E0E1" fromLane="0" toLane="1" via=":E0_9_0" dir="l" state="m"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1F1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_18_0" dir="l" state="m"/>
    <connection from=":E1_18" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2F2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_18_0" dir="l" state="m"/>
    <connection from=":E2_18" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3F3" fromLane="0" toLane="1" via=":E3_16_0" dir="l" state="m"/>
    <connection from=":E3_16" to="E3F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="1" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_8" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" via=":E3_18_0" dir="l" state="m"/>
    <connection from=":E3_18" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="1" via=":E3_19_0" dir="l" state="m"/>
    <connection from=":E3_19" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4F4" fromLane="0" toLane="1" via=":E4_16_0" dir="l" state="m"/>
    <connection from=":E4_16" to="E4F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="1" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_8" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="1" via=":E4_18_0" dir="l" state="m"/>
    <connection from=":E4_18" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_15" to="E4E5" fromLane="0" toLane="1" via=":E4_19_0" dir="l" state="m"/>
    <connection from=":E4_19" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_3" to="E5F5" fromLane="0" toLane="1" via=":E5_16_0" dir="l" state="m"/>
    <connection from=":E5_16" to="E5F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_4" to="E5E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_7" to="E5E4" fromLane="0" toLane="1" via=":E5_17_0" dir="l" state="m"/>
    <connection from=":E5_17" to="E5E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_8" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_9" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_9" to="E5E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_11" to="E5D5" fromLane="0" toLane="1" via=":E5_18_0" dir="l" state="m"/>
    <connection from=":E5_18" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_12" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_13" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_13" to="E5F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_15" to="E5E6" fromLane="0" toLane="1" via=":E5_19_0" dir="l" state="m"/>
    <connection from=":E5_19" to="E5E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_3" to="E6F6" fromLane="0" toLane="1" via=":E6_16_0" dir="l" state="m"/>
    <connection from=":E6_16" to="E6F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_4" to="E6E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_7" to="E6E5" fromLane="0" toLane="1" via=":E6_17_0" dir="l" state="m"/>
    <connection from=":E6_17" to="E6E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_8" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_9" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_9" to="E6E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_11" to="E6D6" fromLane="0" toLane="1" via=":E6_18_0" dir="l" state="m"/>
    <connection from=":E6_18" to="E6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_12" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_13" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_13" to="E6F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_15" to="E6E7" fromLane="0" toLane="1" via=":E6_19_0" dir="l" state="m"/>
    <connection from=":E6_19" to="E6E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_1" to="E7E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_1" to="E7E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E7_3" to="E7F7" fromLane="0" toLane="1" via=":E7_16_0" dir="l" state="m"/>
    <connection from=":E7_16" to="E7F7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_4" to="E7E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_5" to="E7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_5" to="E7D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E7_7" to="E7E6" fromLane="0" toLane="1" via=":E7_17_0" dir="l" state="m"/>
    <connection from=":E7_17" to="E7E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_8" to="E7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_9" to="E7E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_9" to="E7E8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E7_11" to="E7D7" fromLane="0" toLane="1" via=":E7_18_0" dir="l" state="m"/>
    <connection from=":E7_18" to="E7D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_12" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_13" to="E7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_13" to="E7F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E7_15" to="E7E8" fromLane="0" toLane="1" via=":E7_19_0" dir="l" state="m"/>
    <connection from=":E7_19" to="E7E8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E8_0" to="E8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_1" to="E8E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_1" to="E8E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E8_3" to="E8F8" fromLane="0" toLane="1" via=":E8_16_0" dir="l" state="m"/>
    <connection from=":E8_16" to="E8F8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E8_4" to="E8E9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_5" to="E8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_5" to="E8D8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E8_7" to="E8E7" fromLane="0" toLane="1" via=":E8_17_0" dir="l" state="m"/>
    <connection from=":E8_17" to="E8E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E8_8" to="E8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_9" to="E8E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_9" to="E8E9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E8_11" to="E8D8" fromLane="0" toLane="1" via=":E8_18_0" dir="l" state="m"/>
    <connection from=":E8_18" to="E8D8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E8_12" to="E8E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_13" to="E8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_13" to="E8F8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E8_15" to="E8E9" fromLane="0" toLane="1" via=":E8_19_0" dir="l" state="m"/>
    <connection from=":E8_19" to="E8E9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E9_0" to="E9D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E9_0" to="E9D9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E9_2" to="E9E8" fromLane="0" toLane="1" via=":E9_9_0" dir="l" state="m"/>
    <connection from=":E9_9" to="E9E8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E9_3" to="E9F9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E9_3" to="E9F9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E9_5" to="E9D9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E9_6" to="E9E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E9_7" to="E9F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E9_7" to="E9F9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":F0_2" to="F0G0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F0_3" to="F0F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_4" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_4" to="F0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_6" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_6" to="F0G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_8" to="F0F1" fromLane="0" toLane="1" via=":F0_9_0" dir="l" state="m"/>
    <connection from=":F0_9" to="F0F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_3" to="F1G1" fromLane="0" toLane="1" via=":F1_16_0" dir="l" state="m"/>
    <connection from=":F1_16" to="F1G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_4" to="F1F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_7" to="F1F0" fromLane="0" toLane="1" via=":F1_17_0" dir="l" state="m"/>
    <connection from=":F1_17" to="F1F0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_8" to="F1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_9" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_9" to="F1F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_11" to="F1E1" fromLane="0" toLane="1" via=":F1_18_0" dir="l" state="m"/>
    <connection from=":F1_18" to="F1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_12" to="F1F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_13" to="F1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_13" to="F1G1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_15" to="F1F2" fromLane="0" toLane="1" via=":F1_19_0" dir="l" state="m"/>
    <connection from=":F1_19" to="F1F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_3" to="F2G2" fromLane="0" toLane="1" via=":F2_16_0" dir="l" state="m"/>
    <connection from=":F2_16" to="F2G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_4" to="F2F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_5" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_5" to="F2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_7" to="F2F1" fromLane="0" toLane="1" via=":F2_17_0" dir="l" state="m"/>
    <connection from=":F2_17" to="F2F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_8" to="F2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_9" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_9" to="F2F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_11" to="F2E2" fromLane="0" toLane="1" via=":F2_18_0" dir="l" state="m"/>
    <connection from=":F2_18" to="F2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_12" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_13" to="F2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_13" to="F2G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_15" to="F2F3" fromLane="0" toLane="1" via=":F2_19_0" dir="l" state="m"/>
    <connection from=":F2_19" to="F2F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_3" to="F3G3" fromLane="0" toLane="1" via=":F3_16_0" dir="l" state="m"/>
    <connection from=":F3_16" to="F3G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_4" to="F3F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_5" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_5" to="F3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_7" to="F3F2" fromLane="0" toLane="1" via=":F3_17_0" dir="l" state="m"/>
    <connection from=":F3_17" to="F3F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_8" to="F3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_9" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_9" to="F3F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_11" to="F3E3" fromLane="0" toLane="1" via=":F3_18_0" dir="l" state="m"/>
    <connection from=":F3_18" to="F3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_12" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_13" to="F3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_13" to="F3G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_15" to="F3F4" fromLane="0" toLane="1" via=":F3_19_0" dir="l" state="m"/>
    <connection from=":F3_19" to="F3F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_3" to="F4G4" fromLane="0" toLane="1" via=":F4_16_0" dir="l" state="m"/>
    <connection from=":F4_16" to="F4G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_4" to="F4F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_5" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_5" to="F4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_7" to="F4F3" fromLane="0" toLane="1" via=":F4_17_0" dir="l" state="m"/>
    <connection from=":F4_17" to="F4F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_8" to="F4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_9" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_9" to="F4F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_11" to="F4E4" fromLane="0" toLane="1" via=":F4_18_0" dir="l" state="m"/>
    <connection from=":F4_18" to="F4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_12" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_13" to="F4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_13" to="F4G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_15" to="F4F5" fromLane="0" toLane="1" via=":F4_19_0" dir="l" state="m"/>
    <connection from=":F4_19" to="F4F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_3" to="F5G5" fromLane="0" toLane="1" via=":F5_16_0" dir="l" state="m"/>
    <connection from=":F5_16" to="F5G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_4" to="F5F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_5" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_5" to="F5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_7" to="F5F4" fromLane="0" toLane="1" via=":F5_17_0" dir="l" state="m"/>
    <connection from=":F5_17" to="F5F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_8" to="F5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_9" to="F5F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_9" to="F5F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_11" to="F5E5" fromLane="0" toLane="1" via=":F5_18_0" dir="l" state="m"/>
    <connection from=":F5_18" to="F5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_12" to="F5F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_13" to="F5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_13" to="F5G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_15" to="F5F6" fromLane="0" toLane="1" via=":F5_19_0" dir="l" state="m"/>
    <connection from=":F5_19" to="F5F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_0" to="F6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_1" to="F6F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_1" to="F6F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_3" to="F6G6" fromLane="0" toLane="1" via=":F6_16_0" dir="l" state="m"/>
    <connection from=":F6_16" to="F6G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_4" to="F6F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_7" to="F6F5" fromLane="0" toLane="1" via=":F6_17_0" dir="l" state="m"/>
    <connection from=":F6_17" to="F6F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_8" to="F6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_9" to="F6F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_9" to="F6F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_11" to="F6E6" fromLane="0" toLane="1" via=":F6_18_0" dir="l" state="m"/>
    <connection from=":F6_18" to="F6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_12" to="F6F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_13" to="F6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_13" to="F6G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_15" to="F6F7" fromLane="0" toLane="1" via=":F6_19_0" dir="l" state="m"/>
    <connection from=":F6_19" to="F6F7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_0" to="F7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_1" to="F7F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_1" to="F7F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F7_3" to="F7G7" fromLane="0" toLane="1" via=":F7_16_0" dir="l" state="m"/>
    <connection from=":F7_16" to="F7G7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_4" to="F7F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_5" to="F7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_5" to="F7E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F7_7" to="F7F6" fromLane="0" toLane="1" via=":F7_17_0" dir="l" state="m"/>
    <connection from=":F7_17" to="F7F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_8" to="F7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_9" to="F7F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_9" to="F7F8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F7_11" to="F7E7" fromLane="0" toLane="1" via=":F7_18_0" dir="l" state="m"/>
    <connection from=":F7_18" to="F7E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_12" to="F7F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_13" to="F7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_13" to="F7G7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F7_15" to="F7F8" fromLane="0" toLane="1" via=":F7_19_0" dir="l" state="m"/>
    <connection from=":F7_19" to="F7F8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F8_0" to="F8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_1" to="F8F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_1" to="F8F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F8_3" to="F8G8" fromLane="0" toLane="1" via=":F8_16_0" dir="l" state="m"/>
    <connection from=":F8_16" to="F8G8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F8_4" to="F8F9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_5" to="F8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_5" to="F8E8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F8_7" to="F8F7" fromLane="0" toLane="1" via=":F8_17_0" dir="l" state="m"/>
    <connection from=":F8_17" to="F8F7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F8_8" to="F8G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_9" to="F8F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_9" to="F8F9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F8_11" to="F8E8" fromLane="0" toLane="1" via=":F8_18_0" dir="l" state="m"/>
    <connection from=":F8_18" to="F8E8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F8_12" to="F8F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_13" to="F8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_13" to="F8G8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F8_15" to="F8F9" fromLane="0" toLane="1" via=":F8_19_0" dir="l" state="m"/>
    <connection from=":F8_19" to="F8F9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F9_0" to="F9E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F9_0" to="F9E9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F9_2" to="F9F8" fromLane="0" toLane="1" via=":F9_9_0" dir="l" state="m"/>
    <connection from=":F9_9" to="F9F8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F9_3" to="F9G9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F9_3" to="F9G9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":F9_5" to="F9E9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F9_6" to="F9F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F9_7" to="F9G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F9_7" to="F9G9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":G0_2" to="G0H0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G0_3" to="G0G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_4" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_4" to="G0F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G0_6" to="G0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_6" to="G0H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G0_8" to="G0G1" fromLane="0" toLane="1" via=":G0_9_0" dir="l" state="m"/>
    <connection from=":G0_9" to="G0G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_0" to="G1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_3" to="G1H1" fromLane="0" toLane="1" via=":G1_16_0" dir="l" state="m"/>
    <connection from=":G1_16" to="G1H1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_4" to="G1G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_5" to="G1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_5" to="G1F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_7" to="G1G0" fromLane="0" toLane="1" via=":G1_17_0" dir="l" state="m"/>
    <connection from=":G1_17" to="G1G0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_8" to="G1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_9" to="G1G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_9" to="G1G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_11" to="G1F1" fromLane="0" toLane="1" via=":G1_18_0" dir="l" state="m"/>
    <connection from=":G1_18" to="G1F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_12" to="G1G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_13" to="G1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_13" to="G1H1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_15" to="G1G2" fromLane="0" toLane="1" via=":G1_19_0" dir="l" state="m"/>
    <connection from=":G1_19" to="G1G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_0" to="G2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_1" to="G2G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_1" to="G2G1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_3" to="G2H2" fromLane="0" toLane="1" via=":G2_16_0" dir="l" state="m"/>
    <connection from=":G2_16" to="G2H2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_4" to="G2G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_5" to="G2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_5" to="G2F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_7" to="G2G1" fromLane="0" toLane="1" via=":G2_17_0" dir="l" state="m"/>
    <connection from=":G2_17" to="G2G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_8" to="G2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_9" to="G2G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_9" to="G2G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_11" to="G2F2" fromLane="0" toLane="1" via=":G2_18_0" dir="l" state="m"/>
    <connection from=":G2_18" to="G2F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_12" to="G2G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_13" to="G2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_13" to="G2H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_15" to="G2G3" fromLane="0" toLane="1" via=":G2_19_0" dir="l" state="m"/>
    <connection from=":G2_19" to="G2G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_0" to="G3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_1" to="G3G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_1" to="G3G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_3" to="G3H3" fromLane="0" toLane="1" via=":G3_16_0" dir="l" state="m"/>
    <connection from=":G3_16" to="G3H3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_4" to="G3G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_5" to="G3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_5" to="G3F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_7" to="G3G2" fromLane="0" toLane="1" via=":G3_17_0" dir="l" state="m"/>
    <connection from=":G3_17" to="G3G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_8" to="G3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_9" to="G3G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_9" to="G3G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_11" to="G3F3" fromLane="0" toLane="1" via=":G3_18_0" dir="l" state="m"/>
    <connection from=":G3_18" to="G3F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_12" to="G3G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_13" to="G3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_13" to="G3H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_15" to="G3G4" fromLane="0" toLane="1" via=":G3_19_0" dir="l" state="m"/>
    <connection from=":G3_19" to="G3G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_0" to="G4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_1" to="G4G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_1" to="G4G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_3" to="G4H4" fromLane="0" toLane="1" via=":G4_16_0" dir="l" state="m"/>
    <connection from=":G4_16" to="G4H4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_4" to="G4G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_5" to="G4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_5" to="G4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_7" to="G4G3" fromLane="0" toLane="1" via=":G4_17_0" dir="l" state="m"/>
    <connection from=":G4_17" to="G4G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_8" to="G4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_9" to="G4G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_9" to="G4G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_11" to="G4F4" fromLane="0" toLane="1" via=":G4_18_0" dir="l" state="m"/>
    <connection from=":G4_18" to="G4F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_12" to="G4G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_13" to="G4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_13" to="G4H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_15" to="G4G5" fromLane="0" toLane="1" via=":G4_19_0" dir="l" state="m"/>
    <connection from=":G4_19" to="G4G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_0" to="G5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_1" to="G5G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_1" to="G5G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_3" to="G5H5" fromLane="0" toLane="1" via=":G5_16_0" dir="l" state="m"/>
    <connection from=":G5_16" to="G5H5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_4" to="G5G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_5" to="G5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_5" to="G5F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_7" to="G5G4" fromLane="0" toLane="1" via=":G5_17_0" dir="l" state="m"/>
    <connection from=":G5_17" to="G5G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_8" to="G5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_9" to="G5G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_9" to="G5G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_11" to="G5F5" fromLane="0" toLane="1" via=":G5_18_0" dir="l" state="m"/>
    <connection from=":G5_18" to="G5F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_12" to="G5G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_13" to="G5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_13" to="G5H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_15" to="G5G6" fromLane="0" toLane="1" via=":G5_19_0" dir="l" state="m"/>
    <connection from=":G5_19" to="G5G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_0" to="G6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_1" to="G6G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_1" to="G6G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_3" to="G6H6" fromLane="0" toLane="1" via=":G6_16_0" dir="l" state="m"/>
    <connection from=":G6_16" to="G6H6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_4" to="G6G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_5" to="G6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_5" to="G6F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_7" to="G6G5" fromLane="0" toLane="1" via=":G6_17_0" dir="l" state="m"/>
    <connection from=":G6_17" to="G6G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_8" to="G6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_9" to="G6G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_9" to="G6G7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_11" to="G6F6" fromLane="0" toLane="1" via=":G6_18_0" dir="l" state="m"/>
    <connection from=":G6_18" to="G6F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_12" to="G6G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_13" to="G6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_13" to="G6H6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_15" to="G6G7" fromLane="0" toLane="1" via=":G6_19_0" dir="l" state="m"/>
    <connection from=":G6_19" to="G6G7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_0" to="G7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_1" to="G7G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_1" to="G7G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_3" to="G7H7" fromLane="0" toLane="1" via=":G7_16_0" dir="l" state="m"/>
    <connection from=":G7_16" to="G7H7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_4" to="G7G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_5" to="G7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_5" to="G7F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_7" to="G7G6" fromLane="0" toLane="1" via=":G7_17_0" dir="l" state="m"/>
    <connection from=":G7_17" to="G7G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_8" to="G7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_9" to="G7G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_9" to="G7G8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_11" to="G7F7" fromLane="0" toLane="1" via=":G7_18_0" dir="l" state="m"/>
    <connection from=":G7_18" to="G7F7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_12" to="G7G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_13" to="G7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_13" to="G7H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_15" to="G7G8" fromLane="0" toLane="1" via=":G7_19_0" dir="l" state="m"/>
    <connection from=":G7_19" to="G7G8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G8_0" to="G8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_1" to="G8G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_1" to="G8G7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G8_3" to="G8H8" fromLane="0" toLane="1" via=":G8_16_0" dir="l" state="m"/>
    <connection from=":G8_16" to="G8H8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G8_4" to="G8G9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_5" to="G8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_5" to="G8F8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G8_7" to="G8G7" fromLane="0" toLane="1" via=":G8_17_0" dir="l" state="m"/>
    <connection from=":G8_17" to="G8G7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G8_8" to="G8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_9" to="G8G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_9" to="G8G9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G8_11" to="G8F8" fromLane="0" toLane="1" via=":G8_18_0" dir="l" state="m"/>
    <connection from=":G8_18" to="G8F8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G8_12" to="G8G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_13" to="G8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_13" to="G8H8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G8_15" to="G8G9" fromLane="0" toLane="1" via=":G8_19_0" dir="l" state="m"/>
    <connection from=":G8_19" to="G8G9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G9_0" to="G9F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G9_0" to="G9F9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G9_2" to="G9G8" fromLane="0" toLane="1" via=":G9_9_0" dir="l" state="m"/>
    <connection from=":G9_9" to="G9G8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G9_3" to="G9H9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G9_3" to="G9H9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":G9_5" to="G9F9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G9_6" to="G9G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G9_7" to="G9H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G9_7" to="G9H9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H0_2" to="H0I0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H0_3" to="H0H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_4" to="H0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_4" to="H0G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H0_6" to="H0I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_6" to="H0I0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H0_8" to="H0H1" fromLane="0" toLane="1" via=":H0_9_0" dir="l" state="m"/>
    <connection from=":H0_9" to="H0H1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H1_0" to="H1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_3" to="H1I1" fromLane="0" toLane="1" via=":H1_16_0" dir="l" state="m"/>
    <connection from=":H1_16" to="H1I1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H1_4" to="H1H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_5" to="H1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_5" to="H1G1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_7" to="H1H0" fromLane="0" toLane="1" via=":H1_17_0" dir="l" state="m"/>
    <connection from=":H1_17" to="H1H0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H1_8" to="H1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_9" to="H1H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_9" to="H1H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_11" to="H1G1" fromLane="0" toLane="1" via=":H1_18_0" dir="l" state="m"/>
    <connection from=":H1_18" to="H1G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H1_12" to="H1H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_13" to="H1I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_13" to="H1I1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_15" to="H1H2" fromLane="0" toLane="1" via=":H1_19_0" dir="l" state="m"/>
    <connection from=":H1_19" to="H1H2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H2_0" to="H2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_1" to="H2H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_1" to="H2H1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_3" to="H2I2" fromLane="0" toLane="1" via=":H2_16_0" dir="l" state="m"/>
    <connection from=":H2_16" to="H2I2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H2_4" to="H2H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_5" to="H2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_5" to="H2G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_7" to="H2H1" fromLane="0" toLane="1" via=":H2_17_0" dir="l" state="m"/>
    <connection from=":H2_17" to="H2H1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H2_8" to="H2I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_9" to="H2H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_9" to="H2H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_11" to="H2G2" fromLane="0" toLane="1" via=":H2_18_0" dir="l" state="m"/>
    <connection from=":H2_18" to="H2G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H2_12" to="H2H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_13" to="H2I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_13" to="H2I2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_15" to="H2H3" fromLane="0" toLane="1" via=":H2_19_0" dir="l" state="m"/>
    <connection from=":H2_19" to="H2H3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H3_0" to="H3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_3" to="H3I3" fromLane="0" toLane="1" via=":H3_16_0" dir="l" state="m"/>
    <connection from=":H3_16" to="H3I3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H3_4" to="H3H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_5" to="H3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_5" to="H3G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_7" to="H3H2" fromLane="0" toLane="1" via=":H3_17_0" dir="l" state="m"/>
    <connection from=":H3_17" to="H3H2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H3_8" to="H3I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_9" to="H3H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_9" to="H3H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_11" to="H3G3" fromLane="0" toLane="1" via=":H3_18_0" dir="l" state="m"/>
    <connection from=":H3_18" to="H3G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H3_12" to="H3H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_13" to="H3I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_13" to="H3I3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_15" to="H3H4" fromLane="0" toLane="1" via=":H3_19_0" dir="l" state="m"/>
    <connection from=":H3_19" to="H3H4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H4_0" to="H4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_1" to="H4H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_1" to="H4H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_3" to="H4I4" fromLane="0" toLane="1" via=":H4_16_0" dir="l" state="m"/>
    <connection from=":H4_16" to="H4I4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H4_4" to="H4H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_5" to="H4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_5" to="H4G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_7" to="H4H3" fromLane="0" toLane="1" via=":H4_17_0" dir="l" state="m"/>
    <connection from=":H4_17" to="H4H3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H4_8" to="H4I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_9" to="H4H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_9" to="H4H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_11" to="H4G4" fromLane="0" toLane="1" via=":H4_18_0" dir="l" state="m"/>
    <connection from=":H4_18" to="H4G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H4_12" to="H4H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_13" to="H4I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_13" to="H4I4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_15" to="H4H5" fromLane="0" toLane="1" via=":H4_19_0" dir="l" state="m"/>
    <connection from=":H4_19" to="H4H5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H5_0" to="H5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_3" to="H5I5" fromLane="0" toLane="1" via=":H5_16_0" dir="l" state="m"/>
    <connection from=":H5_16" to="H5I5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H5_4" to="H5H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_5" to="H5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_5" to="H5G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_7" to="H5H4" fromLane="0" toLane="1" via=":H5_17_0" dir="l" state="m"/>
    <connection from=":H5_17" to="H5H4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H5_8" to="H5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_9" to="H5H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_9" to="H5H6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_11" to="H5G5" fromLane="0" toLane="1" via=":H5_18_0" dir="l" state="m"/>
    <connection from=":H5_18" to="H5G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H5_12" to="H5H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_13" to="H5I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_13" to="H5I5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_15" to="H5H6" fromLane="0" toLane="1" via=":H5_19_0" dir="l" state="m"/>
    <connection from=":H5_19" to="H5H6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H6_0" to="H6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_1" to="H6H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_1" to="H6H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H6_3" to="H6I6" fromLane="0" toLane="1" via=":H6_16_0" dir="l" state="m"/>
    <connection from=":H6_16" to="H6I6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H6_4" to="H6H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_5" to="H6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_5" to="H6G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H6_7" to="H6H5" fromLane="0" toLane="1" via=":H6_17_0" dir="l" state="m"/>
    <connection from=":H6_17" to="H6H5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H6_8" to="H6I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_9" to="H6H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_9" to="H6H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H6_11" to="H6G6" fromLane="0" toLane="1" via=":H6_18_0" dir="l" state="m"/>
    <connection from=":H6_18" to="H6G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H6_12" to="H6H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_13" to="H6I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_13" to="H6I6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H6_15" to="H6H7" fromLane="0" toLane="1" via=":H6_19_0" dir="l" state="m"/>
    <connection from=":H6_19" to="H6H7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_1" to="H7H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_1" to="H7H6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H7_3" to="H7I7" fromLane="0" toLane="1" via=":H7_16_0" dir="l" state="m"/>
    <connection from=":H7_16" to="H7I7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H7_4" to="H7H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_5" to="H7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_5" to="H7G7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H7_7" to="H7H6" fromLane="0" toLane="1" via=":H7_17_0" dir="l" state="m"/>
    <connection from=":H7_17" to="H7H6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H7_8" to="H7I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_9" to="H7H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_9" to="H7H8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H7_11" to="H7G7" fromLane="0" toLane="1" via=":H7_18_0" dir="l" state="m"/>
    <connection from=":H7_18" to="H7G7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H7_12" to="H7H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_13" to="H7I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_13" to="H7I7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H7_15" to="H7H8" fromLane="0" toLane="1" via=":H7_19_0" dir="l" state="m"/>
    <connection from=":H7_19" to="H7H8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H8_0" to="H8G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_1" to="H8H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_1" to="H8H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H8_3" to="H8I8" fromLane="0" toLane="1" via=":H8_16_0" dir="l" state="m"/>
    <connection from=":H8_16" to="H8I8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H8_4" to="H8H9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_5" to="H8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_5" to="H8G8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H8_7" to="H8H7" fromLane="0" toLane="1" via=":H8_17_0" dir="l" state="m"/>
    <connection from=":H8_17" to="H8H7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H8_8" to="H8I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_9" to="H8H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_9" to="H8H9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H8_11" to="H8G8" fromLane="0" toLane="1" via=":H8_18_0" dir="l" state="m"/>
    <connection from=":H8_18" to="H8G8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H8_12" to="H8H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_13" to="H8I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_13" to="H8I8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H8_15" to="H8H9" fromLane="0" toLane="1" via=":H8_19_0" dir="l" state="m"/>
    <connection from=":H8_19" to="H8H9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H9_0" to="H9G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H9_0" to="H9G9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H9_2" to="H9H8" fromLane="0" toLane="1" via=":H9_9_0" dir="l" state="m"/>
    <connection from=":H9_9" to="H9H8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H9_3" to="H9I9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H9_3" to="H9I9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H9_5" to="H9G9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H9_6" to="H9H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H9_7" to="H9I9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H9_7" to="H9I9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I0_0" to="I0H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_0" to="I0H0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":I0_2" to="I0J0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I0_3" to="I0I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_4" to="I0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_4" to="I0H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I0_6" to="I0J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_6" to="I0J0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I0_8" to="I0I1" fromLane="0" toLane="1" via=":I0_9_0" dir="l" state="m"/>
    <connection from=":I0_9" to="I0I1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I1_0" to="I1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_1" to="I1I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_1" to="I1I0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I1_3" to="I1J1" fromLane="0" toLane="1" via=":I1_16_0" dir="l" state="m"/>
    <connection from=":I1_16" to="I1J1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I1_4" to="I1I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_5" to="I1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_5" to="I1H1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I1_7" to="I1I0" fromLane="0" toLane="1" via=":I1_17_0" dir="l" state="m"/>
    <connection from=":I1_17" to="I1I0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I1_8" to="I1J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_9" to="I1I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_9" to="I1I2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I1_11" to="I1H1" fromLane="0" toLane="1" via=":I1_18_0" dir="l" state="m"/>
    <connection from=":I1_18" to="I1H1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I1_12" to="I1I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_13" to="I1J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_13" to="I1J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I1_15" to="I1I2" fromLane="0" toLane="1" via=":I1_19_0" dir="l" state="m"/>
    <connection from=":I1_19" to="I1I2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I2_0" to="I2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_1" to="I2I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_1" to="I2I1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I2_3" to="I2J2" fromLane="0" toLane="1" via=":I2_16_0" dir="l" state="m"/>
    <connection from=":I2_16" to="I2J2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I2_4" to="I2I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_5" to="I2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_5" to="I2H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I2_7" to="I2I1" fromLane="0" toLane="1" via=":I2_17_0" dir="l" state="m"/>
    <connection from=":I2_17" to="I2I1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I2_8" to="I2J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_9" to="I2I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_9" to="I2I3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I2_11" to="I2H2" fromLane="0" toLane="1" via=":I2_18_0" dir="l" state="m"/>
    <connection from=":I2_18" to="I2H2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I2_12" to="I2I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_13" to="I2J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_13" to="I2J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I2_15" to="I2I3" fromLane="0" toLane="1" via=":I2_19_0" dir="l" state="m"/>
    <connection from=":I2_19" to="I2I3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I3_0" to="I3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_1" to="I3I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_1" to="I3I2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I3_3" to="I3J3" fromLane="0" toLane="1" via=":I3_16_0" dir="l" state="m"/>
    <connection from=":I3_16" to="I3J3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I3_4" to="I3I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_5" to="I3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_5" to="I3H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I3_7" to="I3I2" fromLane="0" toLane="1" via=":I3_17_0" dir="l" state="m"/>
    <connection from=":I3_17" to="I3I2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I3_8" to="I3J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_9" to="I3I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_9" to="I3I4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I3_11" to="I3H3" fromLane="0" toLane="1" via=":I3_18_0" dir="l" state="m"/>
    <connection from=":I3_18" to="I3H3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I3_12" to="I3I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_13" to="I3J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_13" to="I3J3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I3_15" to="I3I4" fromLane="0" toLane="1" via=":I3_19_0" dir="l" state="m"/>
    <connection from=":I3_19" to="I3I4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I4_0" to="I4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_1" to="I4I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_1" to="I4I3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I4_3" to="I4J4" fromLane="0" toLane="1" via=":I4_16_0" dir="l" state="m"/>
    <connection from=":I4_16" to="I4J4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I4_4" to="I4I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_5" to="I4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_5" to="I4H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I4_7" to="I4I3" fromLane="0" toLane="1" via=":I4_17_0" dir="l" state="m"/>
    <connection from=":I4_17" to="I4I3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I4_8" to="I4J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_9" to="I4I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_9" to="I4I5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I4_11" to="I4H4" fromLane="0" toLane="1" via=":I4_18_0" dir="l" state="m"/>
    <connection from=":I4_18" to="I4H4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I4_12" to="I4I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_13" to="I4J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_13" to="I4J4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I4_15" to="I4I5" fromLane="0" toLane="1" via=":I4_19_0" dir="l" state="m"/>
    <connection from=":I4_19" to="I4I5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I5_0" to="I5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_1" to="I5I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_1" to="I5I4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I5_3" to="I5J5" fromLane="0" toLane="1" via=":I5_16_0" dir="l" state="m"/>
    <connection from=":I5_16" to="I5J5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I5_4" to="I5I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_5" to="I5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_5" to="I5H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I5_7" to="I5I4" fromLane="0" toLane="1" via=":I5_17_0" dir="l" state="m"/>
    <connection from=":I5_17" to="I5I4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I5_8" to="I5J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_9" to="I5I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_9" to="I5I6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I5_11" to="I5H5" fromLane="0" toLane="1" via=":I5_18_0" dir="l" state="m"/>
    <connection from=":I5_18" to="I5H5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I5_12" to="I5I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_13" to="I5J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_13" to="I5J5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I5_15" to="I5I6" fromLane="0" toLane="1" via=":I5_19_0" dir="l" state="m"/>
    <connection from=":I5_19" to="I5I6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I6_0" to="I6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_1" to="I6I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_1" to="I6I5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I6_3" to="I6J6" fromLane="0" toLane="1" via=":I6_16_0" dir="l" state="m"/>
    <connection from=":I6_16" to="I6J6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I6_4" to="I6I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_5" to="I6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_5" to="I6H6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I6_7" to="I6I5" fromLane="0" toLane="1" via=":I6_17_0" dir="l" state="m"/>
    <connection from=":I6_17" to="I6I5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I6_8" to="I6J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_9" to="I6I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_9" to="I6I7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I6_11" to="I6H6" fromLane="0" toLane="1" via=":I6_18_0" dir="l" state="m"/>
    <connection from=":I6_18" to="I6H6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I6_12" to="I6I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_13" to="I6J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_13" to="I6J6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I6_15" to="I6I7" fromLane="0" toLane="1" via=":I6_19_0" dir="l" state="m"/>
    <connection from=":I6_19" to="I6I7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I7_0" to="I7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_1" to="I7I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_1" to="I7I6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I7_3" to="I7J7" fromLane="0" toLane="1" via=":I7_16_0" dir="l" state="m"/>
    <connection from=":I7_16" to="I7J7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I7_4" to="I7I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_5" to="I7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_5" to="I7H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I7_7" to="I7I6" fromLane="0" toLane="1" via=":I7_17_0" dir="l" state="m"/>
    <connection from=":I7_17" to="I7I6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I7_8" to="I7J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_9" to="I7I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_9" to="I7I8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I7_11" to="I7H7" fromLane="0" toLane="1" via=":I7_18_0" dir="l" state="m"/>
    <connection from=":I7_18" to="I7H7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I7_12" to="I7I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_13" to="I7J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_13" to="I7J7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I7_15" to="I7I8" fromLane="0" toLane="1" via=":I7_19_0" dir="l" state="m"/>
    <connection from=":I7_19" to="I7I8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I8_0" to="I8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_1" to="I8I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_1" to="I8I7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I8_3" to="I8J8" fromLane="0" toLane="1" via=":I8_16_0" dir="l" state="m"/>
    <connection from=":I8_16" to="I8J8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I8_4" to="I8I9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_5" to="I8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_5" to="I8H8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I8_7" to="I8I7" fromLane="0" toLane="1" via=":I8_17_0" dir="l" state="m"/>
    <connection from=":I8_17" to="I8I7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I8_8" to="I8J8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_9" to="I8I9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_9" to="I8I9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I8_11" to="I8H8" fromLane="0" toLane="1" via=":I8_18_0" dir="l" state="m"/>
    <connection from=":I8_18" to="I8H8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I8_12" to="I8I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_13" to="I8J8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_13" to="I8J8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I8_15" to="I8I9" fromLane="0" toLane="1" via=":I8_19_0" dir="l" state="m"/>
    <connection from=":I8_19" to="I8I9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I9_0" to="I9H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I9_0" to="I9H9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I9_2" to="I9I8" fromLane="0" toLane="1" via=":I9_9_0" dir="l" state="m"/>
    <connection from=":I9_9" to="I9I8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I9_3" to="I9J9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I9_3" to="I9J9" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":I9_5" to="I9H9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":I9_6" to="I9I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I9_7" to="I9J9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I9_7" to="I9J9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J0_0" to="J0I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_0" to="J0I0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J0_2" to="J0J1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_2" to="J0J1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J1_0" to="J1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="J1J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="J1J0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3" to="J1J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3" to="J1J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_5" to="J1I1" fromLane="0" toLane="1" via=":J1_9_0" dir="l" state="m"/>
    <connection from=":J1_9" to="J1I1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_6" to="J1J0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_6" to="J1J0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J1_8" to="J1J2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_0" to="J2I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1" to="J2J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3" to="J2J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3" to="J2J3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_5" to="J2I2" fromLane="0" toLane="1" via=":J2_9_0" dir="l" state="m"/>
    <connection from=":J2_9" to="J2I2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_6" to="J2J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_6" to="J2J1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J2_8" to="J2J3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_0" to="J3I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_1" to="J3J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1" to="J3J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3" to="J3J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3" to="J3J4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_5" to="J3I3" fromLane="0" toLane="1" via=":J3_9_0" dir="l" state="m"/>
    <connection from=":J3_9" to="J3I3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_6" to="J3J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_6" to="J3J2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J3_8" to="J3J4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_0" to="J4I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_1" to="J4J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1" to="J4J3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3" to="J4J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3" to="J4J5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J4_5" to="J4I4" fromLane="0" toLane="1" via=":J4_9_0" dir="l" state="m"/>
    <connection from=":J4_9" to="J4I4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_6" to="J4J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_6" to="J4J3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J4_8" to="J4J5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_0" to="J5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_1" to="J5J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1" to="J5J4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J5_3" to="J5J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3" to="J5J6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J5_5" to="J5I5" fromLane="0" toLane="1" via=":J5_9_0" dir="l" state="m"/>
    <connection from=":J5_9" to="J5I5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_6" to="J5J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_6" to="J5J4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J5_8" to="J5J6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J6_0" to="J6I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_1" to="J6J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1" to="J6J5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J6_3" to="J6J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3" to="J6J7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J6_5" to="J6I6" fromLane="0" toLane="1" via=":J6_9_0" dir="l" state="m"/>
    <connection from=":J6_9" to="J6I6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J6_6" to="J6J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_6" to="J6J5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J6_8" to="J6J7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J7_0" to="J7I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_1" to="J7J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_1" to="J7J6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J7_3" to="J7J8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_3" to="J7J8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J7_5" to="J7I7" fromLane="0" toLane="1" via=":J7_9_0" dir="l" state="m"/>
    <connection from=":J7_9" to="J7I7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J7_6" to="J7J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_6" to="J7J6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J7_8" to="J7J8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J8_0" to="J8I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_1" to="J8J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_1" to="J8J7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J8_3" to="J8J9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_3" to="J8J9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J8_5" to="J8I8" fromLane="0" toLane="1" via=":J8_9_0" dir="l" state="m"/>
    <connection from=":J8_9" to="J8I8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J8_6" to="J8J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_6" to="J8J7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J8_8" to="J8J9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J9_0" to="J9I9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J9_0" to="J9I9" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J9_2" to="J9J8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J9_2" to="J9J8" fromLane="1" toLane="1" dir="r" state="M"/>
</net>
