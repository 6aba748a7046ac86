<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2024-12-09 18:48:18 by Eclipse SUMO netedit Version 1.21.0
<neteditConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/neteditConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\mattr\Documents\Git\simulated-eccles-interchange\interchange.net.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\mattr\Documents\Git\simulated-eccles-interchange\interchange.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="0"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.50"/>
        <rectangular-lane-cut value="0"/>
    </junctions>

    <pedestrian>
        <walkingareas value="0"/>
    </pedestrian>

</neteditConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-540457.17,-5925778.69" convBoundary="-12.34,-90.69,1690.60,2500.40" origBoundary="-2.390327,53.479357,-2.365135,53.501872" projParameter="+proj=utm +zone=30 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1050880328-AddedOnRampNode_0" function="internal">
        <lane id=":1050880328-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="1088.76,1027.35 1095.72,1031.29"/>
        <lane id=":1050880328-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="1087.18,1030.13 1094.14,1034.08"/>
    </edge>
    <edge id=":1270490932_0" function="internal">
        <lane id=":1270490932_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.99" shape="474.35,674.57 496.77,687.76"/>
        <lane id=":1270490932_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.99" shape="472.77,677.35 495.15,690.52"/>
    </edge>
    <edge id=":1270490932_2" function="internal">
        <lane id=":1270490932_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.80" shape="471.19,680.13 493.38,693.30"/>
    </edge>
    <edge id=":145852815-AddedOffRampNode_0" function="internal">
        <lane id=":145852815-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.65" shape="452.10,1676.14 448.71,1683.36"/>
        <lane id=":145852815-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.65" shape="449.26,1674.65 445.87,1681.88"/>
        <lane id=":145852815-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.65" shape="446.43,1673.16 443.03,1680.41"/>
        <lane id=":145852815-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.65" shape="446.43,1673.16 444.90,1675.12 443.30,1676.04 441.71,1676.97 440.19,1678.93"/>
        <lane id=":145852815-AddedOffRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.65" shape="443.60,1671.67 442.06,1673.63 440.47,1674.56 438.87,1675.49 437.35,1677.46"/>
        <lane id=":145852815-AddedOffRampNode_0_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.65" shape="443.60,1671.67 441.52,1673.60 439.04,1673.82 436.58,1674.05 434.51,1675.98"/>
    </edge>
    <edge id=":145868725-AddedOnRampNode_0" function="internal">
        <lane id=":145868725-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="1403.01,1183.71 1410.81,1185.49"/>
        <lane id=":145868725-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="1402.30,1186.83 1410.10,1188.61"/>
        <lane id=":145868725-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="1401.59,1189.95 1409.39,1191.73"/>
    </edge>
    <edge id=":145876507-AddedOffRampNode_0" function="internal">
        <lane id=":145876507-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="9.12" shape="886.68,652.27 884.99,654.58 885.10,657.13 885.22,659.69 883.53,662.01"/>
        <lane id=":145876507-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="9.12" shape="886.68,652.27 884.90,654.04 884.22,655.80 883.54,657.57 881.77,659.34"/>
        <lane id=":145876507-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="9.12" shape="884.92,649.59 883.14,651.36 882.46,653.13 881.78,654.89 880.00,656.67"/>
        <lane id=":145876507-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="9.12" shape="884.92,649.59 878.24,654.00"/>
    </edge>
    <edge id=":146417963-AddedOffRampNode_0" function="internal">
        <lane id=":146417963-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="947.14,391.84 947.14,392.08"/>
        <lane id=":146417963-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="943.94,391.82 943.94,392.12"/>
        <lane id=":146417963-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="940.74,391.81 940.74,392.15"/>
    </edge>
    <edge id=":146417974#1-AddedOnRampNode_0" function="internal">
        <lane id=":146417974#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="976.24,439.15 976.20,431.15"/>
    </edge>
    <edge id=":158470844#1-AddedOnRampNode_0" function="internal">
        <lane id=":158470844#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.36" shape="785.64,1191.18 785.53,1191.40"/>
        <lane id=":158470844#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.36" shape="782.83,1189.66 782.66,1189.98"/>
        <lane id=":158470844#1-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.36" shape="780.01,1188.14 779.79,1188.56"/>
    </edge>
    <edge id=":1591847283_0" function="internal">
        <lane id=":1591847283_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.42" shape="745.08,1265.50 744.67,1266.23 744.40,1266.74 744.10,1267.22 743.61,1267.91"/>
        <lane id=":1591847283_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.42" shape="742.28,1263.94 741.94,1264.57 741.70,1265.01 741.45,1265.43 741.03,1266.01"/>
        <lane id=":1591847283_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.42" shape="739.48,1262.38 739.20,1262.91 739.01,1263.28 738.80,1263.63 738.45,1264.12"/>
    </edge>
    <edge id=":1591847283_3" function="internal">
        <lane id=":1591847283_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="1.62" shape="736.58,1260.77 736.37,1261.20 736.26,1261.52 736.13,1261.82 735.88,1262.22"/>
    </edge>
    <edge id=":1591847337_0" function="internal">
        <lane id=":1591847337_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.48" shape="633.97,1423.42 633.47,1424.09"/>
        <lane id=":1591847337_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.48" shape="631.33,1421.60 630.98,1422.08"/>
        <lane id=":1591847337_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.48" shape="628.70,1419.78 628.48,1420.07"/>
        <lane id=":1591847337_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.48" shape="626.07,1417.97 625.99,1418.06"/>
    </edge>
    <edge id=":1591847592_0" function="internal">
        <lane id=":1591847592_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.00" shape="362.53,1976.16 362.51,1975.41 362.49,1974.90 362.51,1974.39 362.59,1973.65"/>
        <lane id=":1591847592_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.00" shape="365.73,1976.08 365.71,1975.49 365.69,1975.08 365.70,1974.67 365.76,1974.08"/>
        <lane id=":1591847592_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.00" shape="368.93,1976.00 368.91,1975.56 368.89,1975.26 368.89,1974.95 368.93,1974.51"/>
    </edge>
    <edge id=":1591847592_3" function="internal">
        <lane id=":1591847592_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="0.99" shape="372.05,1975.93 372.05,1975.63 372.05,1975.43 372.07,1975.23 372.10,1974.94"/>
    </edge>
    <edge id=":1591849085_0" function="internal">
        <lane id=":1591849085_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="23.14" shape="432.86,2436.08 444.32,2456.42"/>
        <lane id=":1591849085_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="23.14" shape="430.08,2437.65 441.47,2457.87"/>
        <lane id=":1591849085_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="23.14" shape="427.29,2439.22 438.62,2459.32"/>
        <lane id=":1591849085_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="23.14" shape="424.50,2440.79 435.77,2460.77"/>
    </edge>
    <edge id=":1591849085_4" function="internal">
        <lane id=":1591849085_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="22.41" shape="421.84,2442.75 424.01,2446.15 426.50,2450.31 429.43,2455.56 432.92,2462.22"/>
    </edge>
    <edge id=":1591971755_0" function="internal">
        <lane id=":1591971755_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="2.77" shape="863.17,1152.11 863.90,1151.64 864.41,1151.33 864.93,1151.04 865.70,1150.64"/>
        <lane id=":1591971755_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="2.77" shape="864.91,1154.80 865.56,1154.38 866.01,1154.10 866.48,1153.85 867.16,1153.49"/>
    </edge>
    <edge id=":1591971755_2" function="internal">
        <lane id=":1591971755_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="2.12" shape="866.65,1157.48 867.22,1157.11 867.61,1156.86 868.01,1156.63 868.61,1156.32"/>
        <lane id=":1591971755_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="2.12" shape="868.39,1160.17 868.88,1159.85 869.21,1159.63 869.56,1159.43 870.08,1159.17"/>
    </edge>
    <edge id=":1592003797_0" function="internal">
        <lane id=":1592003797_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.07" shape="948.98,459.59 949.67,493.64"/>
        <lane id=":1592003797_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.07" shape="945.77,459.58 946.47,493.63"/>
        <lane id=":1592003797_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.07" shape="942.57,459.56 943.27,493.62"/>
    </edge>
    <edge id=":1592003797_3" function="internal">
        <lane id=":1592003797_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="34.06" shape="942.57,459.56 942.51,470.47 941.60,480.25 940.45,488.15 939.67,493.43"/>
    </edge>
    <edge id=":1592003809_0" function="internal">
        <lane id=":1592003809_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="81.15" shape="269.89,553.07 197.65,515.52"/>
        <lane id=":1592003809_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="81.15" shape="271.33,550.20 199.32,512.79"/>
        <lane id=":1592003809_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="81.15" shape="272.76,547.34 200.99,510.06"/>
    </edge>
    <edge id=":1592003809_3" function="internal">
        <lane id=":1592003809_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="80.30" shape="274.13,544.42 202.66,507.33"/>
        <lane id=":1592003809_3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="80.30" shape="275.41,541.47 204.33,504.60"/>
    </edge>
    <edge id=":1592003993_0" function="internal">
        <lane id=":1592003993_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="6.49" shape="1075.78,931.58 1075.44,929.70 1075.53,928.35 1075.56,927.01 1075.05,925.20"/>
    </edge>
    <edge id=":1592003993_1" function="internal">
        <lane id=":1592003993_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.50" length="6.03" shape="1078.84,930.64 1078.42,928.93 1078.39,927.71 1078.60,926.48 1078.92,924.71"/>
    </edge>
    <edge id=":1592004012_0" function="internal">
        <lane id=":1592004012_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4.41" shape="1224.72,1098.71 1223.52,1098.04 1222.73,1097.53 1221.97,1096.98 1220.87,1096.15"/>
        <lane id=":1592004012_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4.41" shape="1226.26,1095.91 1225.18,1095.30 1224.46,1094.84 1223.77,1094.33 1222.78,1093.58"/>
    </edge>
    <edge id=":1592004012_2" function="internal">
        <lane id=":1592004012_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.61" shape="1227.80,1093.10 1226.87,1092.58 1226.25,1092.18 1225.68,1091.72 1224.88,1091.00"/>
    </edge>
    <edge id=":1596923514_0" function="internal">
        <lane id=":1596923514_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="8.08" shape="998.09,-13.14 997.07,-10.97 996.34,-9.49 995.74,-7.96 995.13,-5.65"/>
    </edge>
    <edge id=":1596923514_1" function="internal">
        <lane id=":1596923514_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="8.29" shape="994.60,-14.20 994.14,-11.81 993.49,-10.25 992.74,-8.71 992.01,-6.37"/>
    </edge>
    <edge id=":1596923514_2" function="internal">
        <lane id=":1596923514_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.76" length="9.98" shape="990.56,-16.83 990.65,-13.91 990.32,-11.92 989.69,-9.95 988.89,-7.08"/>
    </edge>
    <edge id=":1596923580_0" function="internal">
        <lane id=":1596923580_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.91" shape="970.88,360.85 970.84,357.95"/>
    </edge>
    <edge id=":1596923580_1" function="internal">
        <lane id=":1596923580_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.67" shape="974.11,360.64 974.04,357.97"/>
    </edge>
    <edge id=":20922412_0" function="internal">
        <lane id=":20922412_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="3.27" shape="791.45,692.65 788.34,693.07"/>
        <lane id=":20922412_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="3.27" shape="791.15,689.46 787.78,689.92"/>
    </edge>
    <edge id=":20922412_2" function="internal">
        <lane id=":20922412_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="3.13" shape="790.86,686.27 787.70,686.53"/>
        <lane id=":20922412_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="3.13" shape="790.57,683.09 787.48,683.33"/>
    </edge>
    <edge id=":20938580_0" function="internal">
        <lane id=":20938580_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="9.15" shape="948.46,667.87 949.37,658.80"/>
        <lane id=":20938580_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="9.15" shape="951.64,668.26 952.55,659.12"/>
    </edge>
    <edge id=":20938580_2" function="internal">
        <lane id=":20938580_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="10.38" shape="954.82,668.65 956.20,658.36"/>
    </edge>
    <edge id=":230600243-AddedOnRampNode_0" function="internal">
        <lane id=":230600243-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.13" shape="116.38,466.26 109.58,461.90"/>
        <lane id=":230600243-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.13" shape="118.04,463.52 111.28,459.19"/>
        <lane id=":230600243-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.13" shape="119.69,460.78 112.97,456.48"/>
        <lane id=":230600243-AddedOnRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.13" shape="121.34,458.04 114.67,453.77"/>
        <lane id=":230600243-AddedOnRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.13" shape="122.99,455.30 120.67,454.46 118.82,454.56 116.98,454.64 114.67,453.77"/>
    </edge>
    <edge id=":28180422-AddedOffRampNode_0" function="internal">
        <lane id=":28180422-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="791.01,1230.56 792.84,1226.17 793.02,1222.70 793.23,1219.24 795.13,1214.89"/>
        <lane id=":28180422-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="791.01,1230.56 793.20,1226.52 794.37,1223.57 795.55,1220.63 797.82,1216.63"/>
        <lane id=":28180422-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="793.73,1232.25 795.91,1228.22 797.07,1225.28 798.25,1222.35 800.50,1218.37"/>
        <lane id=":28180422-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="793.73,1232.25 796.33,1228.50 798.41,1226.15 800.52,1223.81 803.19,1220.11"/>
    </edge>
    <edge id=":298553553_0" function="internal">
        <lane id=":298553553_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.14" shape="976.85,536.71 976.76,535.79 976.72,535.15 976.70,534.51 976.69,533.58"/>
    </edge>
    <edge id=":298553553_1" function="internal">
        <lane id=":298553553_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.13" shape="973.50,536.72 973.49,533.59"/>
    </edge>
    <edge id=":3005116315_0" function="internal">
        <lane id=":3005116315_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.06" shape="505.34,688.22 502.63,686.71"/>
        <lane id=":3005116315_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.06" shape="506.82,685.38 504.19,683.92"/>
    </edge>
    <edge id=":3005116315_2" function="internal">
        <lane id=":3005116315_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.43" shape="507.58,683.92 506.87,683.28 506.66,682.54 506.44,681.80 505.75,681.12"/>
        <lane id=":3005116315_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.43" shape="509.06,681.09 508.37,680.45 508.17,679.72 507.98,678.99 507.31,678.33"/>
    </edge>
    <edge id=":3005116317_0" function="internal">
        <lane id=":3005116317_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.86" shape="848.91,1062.83 838.91,1086.92"/>
        <lane id=":3005116317_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.86" shape="845.94,1061.65 836.02,1085.54"/>
        <lane id=":3005116317_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.86" shape="842.96,1060.47 833.14,1084.16"/>
    </edge>
    <edge id=":3005116317_3" function="internal">
        <lane id=":3005116317_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.68" shape="839.14,1059.33 838.56,1063.66 837.83,1069.26 836.26,1076.11 833.14,1084.16"/>
    </edge>
    <edge id=":3005116322_0" function="internal">
        <lane id=":3005116322_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="1.87" shape="665.26,855.99 665.55,856.53 665.72,856.92 665.87,857.32 666.10,857.89"/>
        <lane id=":3005116322_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="1.87" shape="662.49,857.60 662.73,858.03 662.86,858.35 662.97,858.67 663.14,859.13"/>
    </edge>
    <edge id=":309760545_0" function="internal">
        <lane id=":309760545_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="23.62" shape="1684.65,1174.93 1680.55,1175.36 1675.56,1176.45 1669.34,1178.02 1661.59,1179.92"/>
    </edge>
    <edge id=":309760545_1" function="internal">
        <lane id=":309760545_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="23.43" shape="1683.70,1171.54 1660.87,1176.80"/>
    </edge>
    <edge id=":309760545_2" function="internal">
        <lane id=":309760545_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="18.56" shape="1678.08,1168.95 1674.56,1170.11 1670.74,1171.16 1666.10,1172.30 1660.15,1173.68"/>
    </edge>
    <edge id=":309783959_0" function="internal">
        <lane id=":309783959_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="34.07" shape="-6.51,395.35 -2.56,398.44 3.69,402.56 11.97,407.72 22.01,413.92"/>
    </edge>
    <edge id=":309783959_1" function="internal">
        <lane id=":309783959_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="26.84" shape="-3.22,403.78 0.58,406.02 5.81,408.64 12.41,412.05 20.32,416.64"/>
        <lane id=":309783959_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="26.84" shape="-3.22,403.78 18.64,419.36"/>
    </edge>
    <edge id=":309783959_3" function="internal">
        <lane id=":309783959_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="26.79" shape="-5.17,406.98 -1.45,409.32 3.28,412.74 9.32,417.06 16.95,422.08"/>
    </edge>
    <edge id=":322825_0" function="internal">
        <lane id=":322825_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.74" shape="411.45,1763.16 411.22,1763.84 411.15,1764.33 411.09,1764.83 410.90,1765.53"/>
        <lane id=":322825_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.74" shape="408.50,1761.90 408.25,1762.64 408.16,1763.17 408.09,1763.71 407.88,1764.46"/>
        <lane id=":322825_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.74" shape="405.56,1760.65 405.28,1761.44 405.18,1762.01 405.10,1762.58 404.87,1763.39"/>
        <lane id=":322825_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.74" shape="402.61,1759.40 402.32,1760.24 402.20,1760.85 402.10,1761.46 401.85,1762.32"/>
    </edge>
    <edge id=":322825_4" function="internal">
        <lane id=":322825_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="3.30" shape="399.67,1758.15 398.20,1761.02"/>
        <lane id=":322825_4_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="3.30" shape="396.72,1756.89 395.20,1759.90"/>
    </edge>
    <edge id=":322835_0" function="internal">
        <lane id=":322835_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="12.68" shape="721.97,1306.35 729.53,1296.10"/>
        <lane id=":322835_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="12.68" shape="724.66,1308.09 732.15,1297.93"/>
    </edge>
    <edge id=":322835_2" function="internal">
        <lane id=":322835_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="12.31" shape="727.34,1309.83 729.33,1306.76 730.76,1304.71 732.34,1302.77 734.79,1300.06"/>
        <lane id=":322835_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="11.77" shape="730.03,1311.57 731.93,1308.64 733.29,1306.67 734.81,1304.82 737.15,1302.23"/>
    </edge>
    <edge id=":323804_0" function="internal">
        <lane id=":323804_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.96" shape="236.63,540.77 239.23,542.37"/>
        <lane id=":323804_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.96" shape="235.04,543.54 237.47,545.04"/>
    </edge>
    <edge id=":323804_2" function="internal">
        <lane id=":323804_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.56" shape="233.45,546.32 234.13,546.71 234.60,546.99 235.05,547.28 235.70,547.73"/>
        <lane id=":323804_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.56" shape="231.86,549.10 232.49,549.46 232.92,549.71 233.34,549.99 233.94,550.40"/>
    </edge>
    <edge id=":323814_0" function="internal">
        <lane id=":323814_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.49" shape="1003.86,979.61 1006.19,980.77"/>
        <lane id=":323814_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.49" shape="1002.54,982.53 1004.66,983.58"/>
    </edge>
    <edge id=":323814_2" function="internal">
        <lane id=":323814_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.96" shape="1006.48,973.81 1009.26,975.15"/>
        <lane id=":323814_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.96" shape="1005.16,976.73 1007.72,977.96"/>
    </edge>
    <edge id=":323816_0" function="internal">
        <lane id=":323816_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.95" shape="1313.13,1148.00 1315.96,1149.17"/>
        <lane id=":323816_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.95" shape="1312.03,1151.01 1314.64,1152.08"/>
    </edge>
    <edge id=":323816_2" function="internal">
        <lane id=":323816_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.99" shape="1311.48,1152.52 1313.32,1155.00"/>
        <lane id=":323816_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.99" shape="1310.37,1155.52 1312.00,1157.91"/>
    </edge>
    <edge id=":3993176-AddedOnRampNode_0" function="internal">
        <lane id=":3993176-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="421.64,637.82 414.66,633.92"/>
        <lane id=":3993176-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="423.20,635.02 416.22,631.13"/>
        <lane id=":3993176-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="424.76,632.23 417.78,628.33"/>
    </edge>
    <edge id=":4448204-AddedOffRampNode_0" function="internal">
        <lane id=":4448204-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.27" shape="382.28,626.10 384.67,626.88 386.55,626.68 388.43,626.48 390.82,627.26"/>
        <lane id=":4448204-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.27" shape="382.28,626.10 389.24,630.04"/>
        <lane id=":4448204-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.27" shape="380.70,628.88 387.66,632.83"/>
    </edge>
    <edge id=":5788394993_0" function="internal">
        <lane id=":5788394993_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.42" shape="1158.85,1041.54 1156.53,1040.57 1154.60,1040.64 1152.70,1040.66 1150.47,1039.56"/>
        <lane id=":5788394993_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.42" shape="1158.85,1041.54 1152.31,1036.93"/>
    </edge>
    <edge id=":91733514#0-AddedOffRampNode_0" function="internal">
        <lane id=":91733514#0-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.09" shape="939.48,764.25 939.65,761.92 939.36,760.29 939.04,758.67 939.11,756.31"/>
        <lane id=":91733514#0-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.09" shape="939.48,764.25 940.15,761.98 940.95,760.51 941.71,759.04 942.28,756.75"/>
        <lane id=":91733514#0-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.09" shape="942.63,764.84 943.30,762.52 944.11,761.02 944.88,759.52 945.45,757.19"/>
    </edge>
    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" speed="32.00" length="28.60" shape="998.13,-44.11 994.76,-15.71"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" speed="32.00" length="28.60" shape="994.76,-44.30 994.85,-38.42 994.97,-29.99 994.99,-21.57 994.76,-15.71"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="32.00" length="33.12" shape="988.10,-51.04 990.45,-18.01"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="32.00" length="33.10" shape="984.43,-50.55 985.71,-44.10 987.63,-34.31 989.45,-24.50 990.45,-18.01"/>
    </edge>
    <edge id=":J15_0" function="internal">
        <lane id=":J15_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.93" shape="708.95,1315.80 704.14,1322.55"/>
        <lane id=":J15_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.93" shape="706.20,1314.15 701.53,1320.70"/>
        <lane id=":J15_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.93" shape="703.45,1312.49 698.91,1318.86"/>
        <lane id=":J15_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.93" shape="700.69,1310.84 696.30,1317.01"/>
    </edge>
    <edge id=":J15_4" function="internal">
        <lane id=":J15_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="7.84" shape="698.68,1309.63 697.78,1311.74 697.58,1313.38 697.33,1314.99 696.30,1317.01"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="32.00" length="35.37" shape="1008.99,-47.43 1006.99,-40.79 1003.87,-30.49 1000.65,-20.23 998.34,-13.70"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="32.00" length="35.36" shape="1005.75,-48.26 1004.46,-41.44 1002.43,-30.86 1000.21,-20.34 998.34,-13.70"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.18" length="13.62" shape="743.16,1247.49 737.17,1259.72"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.18" length="19.44" shape="740.37,1245.92 737.27,1251.57 734.87,1256.02 732.79,1259.64 730.68,1262.76"/>
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="8.11" shape="938.19,517.60 938.33,519.96 938.82,521.54 939.35,523.13 939.59,525.49"/>
        <lane id=":J4_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="8.11" shape="938.19,517.60 937.83,519.96 937.22,521.54 936.65,523.11 936.39,525.49"/>
    </edge>

    <edge id="1050880328" from="1050880328-AddedOnRampNode" to="323816" priority="14" type="highway.motorway" spreadType="center" shape="1091.45,1030.71 1147.53,1062.55 1198.41,1092.06 1245.52,1118.21 1279.15,1136.95 1314.14,1150.09">
        <lane id="1050880328_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="247.40" shape="1095.72,1031.29 1148.33,1061.16 1199.20,1090.67 1246.30,1116.81 1279.82,1135.49 1313.13,1148.00"/>
        <lane id="1050880328_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="247.40" shape="1094.14,1034.08 1146.73,1063.94 1197.62,1093.45 1244.74,1119.61 1278.48,1138.41 1312.03,1151.01"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="1050880328-AddedOnRampEdge" from="323814" to="1050880328-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="1005.89,978.78 1020.43,986.71 1038.21,996.51 1059.65,1008.98 1093.03,1027.93">
        <lane id="1050880328-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.83" acceleration="1" shape="1009.26,975.15 1022.74,982.50 1040.58,992.33 1062.04,1004.82 1091.92,1021.78"/>
        <lane id="1050880328-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.83" acceleration="1" shape="1007.72,977.96 1021.20,985.31 1039.00,995.12 1060.45,1007.59 1090.34,1024.56"/>
        <lane id="1050880328-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.83" shape="1006.19,980.77 1019.66,988.11 1037.42,997.90 1058.85,1010.37 1088.76,1027.35"/>
        <lane id="1050880328-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.83" shape="1004.66,983.58 1018.12,990.92 1035.84,1000.69 1057.26,1013.14 1087.18,1030.13"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="1066957350" from="322825" to="1591849085" priority="14" type="highway.motorway" spreadType="center" shape="406.88,1762.50 390.62,1808.30 380.89,1840.83 372.54,1872.71 365.92,1902.75 360.22,1933.98 356.62,1958.26 353.38,1981.95 351.55,2000.53 350.39,2015.98 349.04,2035.37 348.36,2054.21 348.27,2071.76 348.24,2087.48 348.62,2107.27 349.49,2128.57 351.49,2148.84 353.93,2176.75 356.43,2200.06 361.19,2229.03 366.43,2256.55 371.73,2280.12 380.33,2312.32 390.78,2347.07 401.52,2377.08 409.81,2399.02 420.31,2423.57 440.04,2458.60">
        <lane id="1066957350_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="693.86" shape="410.90,1765.53 395.18,1809.79 385.51,1842.13 377.21,1873.84 370.63,1903.70 364.96,1934.76 361.37,1958.94 358.15,1982.51 356.33,2000.94 355.18,2016.33 353.83,2035.62 353.16,2054.31 353.07,2071.78 353.04,2087.44 353.42,2107.13 354.28,2128.24 356.27,2148.40 358.71,2176.29 361.19,2199.41 365.92,2228.19 371.13,2255.57 376.39,2278.97 384.95,2311.01 395.34,2345.57 406.03,2375.42 414.26,2397.23 424.62,2421.44 432.86,2436.08"/>
        <lane id="1066957350_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="693.86" shape="407.88,1764.46 392.14,1808.80 382.43,1841.26 374.10,1873.09 367.49,1903.07 361.80,1934.24 358.20,1958.49 354.97,1982.14 353.14,2000.67 351.99,2016.10 350.64,2035.45 349.96,2054.24 349.87,2071.77 349.84,2087.47 350.22,2107.22 351.09,2128.46 353.08,2148.69 355.52,2176.60 358.02,2199.84 362.77,2228.75 368.00,2256.22 373.28,2279.74 381.87,2311.88 392.30,2346.57 403.02,2376.53 411.29,2398.42 421.75,2422.86 430.08,2437.65"/>
        <lane id="1066957350_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="693.86" shape="404.87,1763.39 389.10,1807.80 379.35,1840.40 370.98,1872.33 364.35,1902.43 358.64,1933.72 355.04,1958.03 351.79,1981.76 349.96,2000.39 348.79,2015.86 347.44,2035.29 346.76,2054.18 346.67,2071.75 346.64,2087.49 347.02,2107.32 347.89,2128.68 349.90,2148.99 352.34,2176.90 354.84,2200.28 359.61,2229.31 364.86,2256.88 370.18,2280.50 378.79,2312.76 389.26,2347.57 400.02,2377.63 408.33,2399.62 418.87,2424.28 427.29,2439.22"/>
        <lane id="1066957350_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="693.86" shape="401.85,1762.32 386.06,1806.81 376.27,1839.53 367.87,1871.58 361.21,1901.80 355.48,1933.20 351.87,1957.58 348.61,1981.39 346.77,2000.12 345.60,2015.63 344.25,2035.12 343.56,2054.11 343.47,2071.74 343.44,2087.52 343.82,2107.41 344.70,2128.90 346.71,2149.28 349.15,2177.21 351.67,2200.71 356.46,2229.87 361.73,2257.53 367.07,2281.27 375.71,2313.63 386.22,2348.57 397.01,2378.74 405.36,2400.81 416.00,2425.70 424.50,2440.79"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="111538044" from="323804" to="3005116322" priority="9" type="highway.motorway_link" spreadType="center" shape="233.91,548.43 268.77,572.86 299.24,590.94 346.87,617.62 444.91,674.25 474.76,691.85 503.91,709.68 547.22,738.11 576.60,758.34 590.24,768.65 610.83,785.79 623.67,798.78 629.67,805.48 635.06,812.19 640.49,819.43 645.79,826.86 655.06,841.66 665.20,859.07">
        <lane id="111538044_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="533.92" shape="235.70,547.73 269.64,571.51 300.04,589.55 347.66,616.23 445.72,672.87 475.58,690.48 504.77,708.33 548.11,736.78 577.54,757.04 591.23,767.40 611.91,784.61 624.84,797.68 630.89,804.44 636.32,811.21 641.78,818.49 647.12,825.97 656.43,840.83 665.26,855.99"/>
        <lane id="111538044_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="533.92" shape="233.94,550.40 267.90,574.21 298.44,592.33 346.08,619.01 444.10,675.63 473.94,693.22 503.05,711.03 546.33,739.44 575.66,759.64 589.25,769.90 609.75,786.97 622.50,799.88 628.45,806.52 633.80,813.17 639.20,820.37 644.46,827.75 653.69,842.49 662.49,857.60"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="1317395437" from="1591847592" to="322835" priority="14" type="highway.motorway" spreadType="center" shape="367.28,1974.79 370.89,1948.15 374.97,1924.54 380.04,1898.06 386.65,1868.45 394.79,1839.68 402.02,1815.44 412.20,1786.41 421.30,1761.91 433.03,1735.16 449.16,1701.10 467.99,1665.22 481.91,1641.06 496.09,1618.49 517.57,1586.58 537.65,1558.89 565.44,1522.64 603.80,1475.36 639.52,1430.53 658.47,1405.76 673.46,1385.47 690.48,1361.99 704.79,1341.71 726.00,1308.96">
        <lane id="1317395437_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="767.50" acceleration="1" shape="362.59,1973.65 366.15,1947.42 370.25,1923.68 375.34,1897.09 381.99,1867.27 390.18,1838.34 397.45,1813.96 407.69,1784.78 416.85,1760.11 428.66,1733.17 444.86,1698.96 463.78,1662.91 477.80,1638.58 492.07,1615.87 513.63,1583.83 533.80,1556.02 561.67,1519.67 600.06,1472.35 635.74,1427.58 654.63,1402.88 669.59,1382.64 686.58,1359.20 700.81,1339.02 721.97,1306.35"/>
        <lane id="1317395437_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="767.50" acceleration="1" shape="365.76,1974.08 369.31,1947.91 373.40,1924.25 378.47,1897.74 385.10,1868.06 393.25,1839.23 400.50,1814.95 410.70,1785.87 419.82,1761.31 431.57,1734.50 447.73,1700.39 466.59,1664.45 480.54,1640.23 494.75,1617.62 516.26,1585.66 536.37,1557.93 564.18,1521.65 602.55,1474.36 638.26,1429.55 657.19,1404.80 672.17,1384.53 689.18,1361.06 703.46,1340.81 724.66,1308.09"/>
        <lane id="1317395437_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="767.50" acceleration="1" shape="368.93,1974.51 372.47,1948.39 376.54,1924.83 381.61,1898.38 388.20,1868.84 396.33,1840.13 403.54,1815.93 413.70,1786.95 422.78,1762.51 434.49,1735.82 450.59,1701.81 469.39,1665.99 483.28,1641.89 497.43,1619.36 518.88,1587.50 538.93,1559.85 566.70,1523.63 605.05,1476.36 640.78,1431.51 659.75,1406.72 674.75,1386.41 691.78,1362.92 706.12,1342.61 727.34,1309.83"/>
        <lane id="1317395437_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="767.50" shape="372.10,1974.94 375.63,1948.88 379.69,1925.40 384.74,1899.03 391.31,1869.63 399.40,1841.02 406.59,1816.92 416.71,1788.04 425.75,1763.71 437.40,1737.15 453.46,1703.24 472.20,1667.53 486.02,1643.54 500.11,1621.11 521.51,1589.33 541.50,1561.76 569.21,1525.61 607.54,1478.37 643.30,1433.48 662.31,1408.64 677.33,1388.30 694.38,1364.78 708.77,1344.40 730.03,1311.57"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852800#1" from="1591849085" to="1591849214" priority="14" type="highway.motorway" spreadType="center" shape="438.62,2459.32 447.86,2477.47 459.97,2499.63">
        <lane id="145852800#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="45.62" acceleration="1" shape="444.32,2456.42 453.52,2474.48 465.59,2496.56"/>
        <lane id="145852800#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="45.62" acceleration="1" shape="441.47,2457.87 450.69,2475.98 462.78,2498.10"/>
        <lane id="145852800#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="45.62" acceleration="1" shape="438.62,2459.32 447.86,2477.47 459.97,2499.63"/>
        <lane id="145852800#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="45.62" acceleration="1" shape="435.77,2460.77 445.03,2478.96 457.16,2501.17"/>
        <lane id="145852800#1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="45.62" shape="432.92,2462.22 442.20,2480.46 454.36,2502.70"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852801" from="1591849159" to="1591847592" priority="14" type="highway.motorway" spreadType="center" shape="472.30,2492.74 461.28,2471.94 451.76,2452.81 432.98,2412.76 422.57,2387.58 416.22,2371.35 407.00,2343.20 396.71,2307.02 388.12,2277.72 382.36,2253.16 377.97,2229.57 374.19,2208.27 370.30,2179.52 367.48,2151.58 365.38,2122.33 364.59,2101.65 364.25,2085.26 364.25,2069.63 364.64,2051.18 365.65,2031.98 366.61,2015.44 365.70,1974.58">
        <lane id="145852801_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="535.19" shape="469.47,2494.24 458.43,2473.40 448.88,2454.20 430.05,2414.05 419.60,2388.77 413.21,2372.43 403.94,2344.14 393.64,2307.91 385.02,2278.54 379.23,2253.82 374.82,2230.14 371.03,2208.76 367.12,2179.90 364.29,2151.86 362.18,2122.51 361.39,2101.74 361.05,2085.29 361.05,2069.60 361.44,2051.06 362.45,2031.80 363.41,2015.38 362.53,1976.16"/>
        <lane id="145852801_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="535.19" shape="472.30,2492.74 461.28,2471.94 451.76,2452.81 432.98,2412.76 422.57,2387.58 416.22,2371.35 407.00,2343.20 396.71,2307.02 388.12,2277.72 382.36,2253.16 377.97,2229.57 374.19,2208.27 370.30,2179.52 367.48,2151.58 365.38,2122.33 364.59,2101.65 364.25,2085.26 364.25,2069.63 364.64,2051.18 365.65,2031.98 366.61,2015.44 365.73,1976.08"/>
        <lane id="145852801_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="535.19" shape="475.13,2491.24 464.13,2470.48 454.64,2451.42 435.91,2411.47 425.54,2386.39 419.23,2370.27 410.06,2342.26 399.78,2306.13 391.22,2276.90 385.49,2252.50 381.12,2229.00 377.35,2207.78 373.48,2179.14 370.67,2151.30 368.58,2122.15 367.79,2101.56 367.45,2085.23 367.45,2069.66 367.84,2051.30 368.85,2032.16 369.81,2015.50 368.93,1976.00"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852815" from="1591847337" to="145852815-AddedOffRampNode" priority="14" type="highway.motorway" spreadType="center" shape="629.88,1420.89 591.74,1468.16 524.21,1554.72 498.63,1590.94 474.10,1627.83 452.71,1664.67 446.00,1677.42">
        <lane id="145852815_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="311.97" shape="633.47,1424.09 595.50,1471.14 528.06,1557.58 502.59,1593.65 478.18,1630.37 456.91,1666.99 452.10,1676.14"/>
        <lane id="145852815_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="311.97" shape="630.98,1422.08 592.99,1469.15 525.49,1555.67 499.95,1591.84 475.46,1628.68 454.11,1665.44 449.26,1674.65"/>
        <lane id="145852815_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="311.97" shape="628.48,1420.07 590.49,1467.17 522.93,1553.77 497.31,1590.04 472.74,1626.98 451.31,1663.90 446.43,1673.16"/>
        <lane id="145852815_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="311.97" shape="625.99,1418.06 587.98,1465.18 520.36,1551.86 494.67,1588.23 470.02,1625.29 448.51,1662.35 443.60,1671.67"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852815-AddedOffRampEdge" from="145852815-AddedOffRampNode" to="322825" priority="14" type="highway.motorway" spreadType="center" shape="443.44,1676.14 430.33,1701.39 415.57,1733.02 403.56,1761.26">
        <lane id="145852815-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="88.72" shape="448.71,1683.36 437.51,1704.93 422.88,1736.28 411.45,1763.16"/>
        <lane id="145852815-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="88.72" shape="445.87,1681.88 434.64,1703.51 419.95,1734.97 408.50,1761.90"/>
        <lane id="145852815-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="88.72" shape="443.03,1680.41 431.77,1702.10 417.03,1733.67 405.56,1760.65"/>
        <lane id="145852815-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="88.72" shape="440.19,1678.93 428.89,1700.68 414.11,1732.37 402.61,1759.40"/>
        <lane id="145852815-AddedOffRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="88.72" shape="437.35,1677.46 426.02,1699.27 411.19,1731.07 399.67,1758.15"/>
        <lane id="145852815-AddedOffRampEdge_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="88.72" shape="434.51,1675.98 423.15,1697.85 408.26,1729.76 396.72,1756.89"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852821" from="1591847283" to="J15" priority="14" type="highway.motorway" spreadType="center" shape="740.27,1264.35 720.92,1290.68 699.02,1321.48">
        <lane id="145852821_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.57" acceleration="1" shape="743.61,1267.91 724.81,1293.49 708.95,1315.80"/>
        <lane id="145852821_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.57" acceleration="1" shape="741.03,1266.01 722.22,1291.62 706.20,1314.15"/>
        <lane id="145852821_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.57" acceleration="1" shape="738.45,1264.12 719.62,1289.74 703.45,1312.49"/>
        <lane id="145852821_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.57" shape="735.88,1262.22 717.03,1287.87 700.69,1310.84"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852821.67" from="J15" to="1591847337" priority="14" type="highway.motorway" spreadType="center" shape="699.02,1321.48 698.78,1321.82 681.71,1345.82 629.88,1420.89">
        <lane id="145852821.67_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="122.93" acceleration="1" shape="704.14,1322.55 702.70,1324.60 685.64,1348.57 633.97,1423.42"/>
        <lane id="145852821.67_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="122.93" acceleration="1" shape="701.53,1320.70 700.09,1322.75 683.02,1346.74 631.33,1421.60"/>
        <lane id="145852821.67_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="122.93" acceleration="1" shape="698.91,1318.86 697.47,1320.89 680.40,1344.90 628.70,1419.78"/>
        <lane id="145852821.67_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="122.93" shape="696.30,1317.01 694.86,1319.04 677.78,1343.07 626.07,1417.97"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852845" from="1591848047" to="1591847592" priority="9" type="highway.motorway_link" spreadType="center" shape="428.55,2257.06 423.78,2250.12 417.58,2240.67 411.91,2231.01 406.76,2221.15 403.06,2213.07 399.57,2204.48 395.79,2194.89 391.51,2180.49 388.25,2169.38 384.66,2154.95 381.41,2138.09 379.61,2127.52 377.83,2114.66 376.17,2100.96 374.64,2084.34 373.25,2070.67 372.61,2053.34 372.37,2033.91 373.03,2015.90 372.04,1975.44">
        <lane id="145852845_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="291.87" shape="428.55,2257.06 423.78,2250.12 417.58,2240.67 411.91,2231.01 406.76,2221.15 403.06,2213.07 399.57,2204.48 395.79,2194.89 391.51,2180.49 388.25,2169.38 384.66,2154.95 381.41,2138.09 379.61,2127.52 377.83,2114.66 376.17,2100.96 374.64,2084.34 373.25,2070.67 372.61,2053.34 372.37,2033.91 373.03,2015.90 372.05,1975.93"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852856" from="322825" to="1591848917" priority="9" type="highway.motorway_link" spreadType="center" shape="396.72,1760.40 366.86,1850.26 359.66,1878.55 349.35,1912.07 339.54,1939.16 330.43,1961.89 320.71,1984.97 309.89,2009.41 294.64,2041.00 278.40,2071.37 261.91,2101.16 244.33,2133.34 231.05,2156.55 209.88,2192.35 189.62,2228.36 180.41,2245.48 173.30,2259.82 168.17,2272.60 164.70,2284.97 162.05,2295.61 161.02,2305.04 160.63,2313.75 160.55,2320.92 161.47,2329.19 163.49,2340.67 165.85,2351.51 168.51,2361.91 178.25,2391.66">
        <lane id="145852856_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="685.36" shape="398.20,1761.02 368.40,1850.71 361.20,1878.98 350.87,1912.58 341.04,1939.73 331.91,1962.50 322.18,1985.60 311.34,2010.08 296.07,2041.73 279.81,2072.13 263.31,2101.93 245.73,2134.12 232.43,2157.35 211.27,2193.15 191.02,2229.13 181.83,2246.21 174.76,2260.47 169.69,2273.12 166.25,2285.38 163.63,2295.89 162.62,2305.16 162.23,2313.79 162.15,2320.84 163.05,2328.96 165.06,2340.36 167.41,2351.14 170.05,2361.46 179.77,2391.16"/>
        <lane id="145852856_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="685.36" shape="395.20,1759.90 365.32,1849.81 358.12,1878.12 347.83,1911.56 338.04,1938.59 328.95,1961.28 319.24,1984.34 308.44,2008.74 293.21,2040.27 276.99,2070.61 260.51,2100.39 242.93,2132.56 229.67,2155.75 208.49,2191.55 188.22,2227.59 178.99,2244.75 171.84,2259.17 166.65,2272.08 163.15,2284.56 160.47,2295.33 159.42,2304.92 159.03,2313.71 158.95,2321.00 159.89,2329.42 161.92,2340.98 164.29,2351.88 166.97,2362.36 176.73,2392.16"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145852863" from="1591848901" to="1591849085" priority="9" type="highway.motorway_link" spreadType="center" shape="186.15,2390.16 177.73,2358.20 175.46,2346.96 173.86,2335.15 173.56,2325.81 173.64,2316.38 173.88,2311.38 174.78,2304.70 176.55,2297.53 179.07,2289.82 184.28,2277.80 187.84,2270.94 191.95,2265.31 196.25,2260.25 202.36,2253.90 207.98,2248.75 214.55,2244.19 220.25,2240.56 227.19,2237.22 233.73,2234.54 241.22,2232.15 249.46,2230.24 257.32,2229.18 264.89,2228.77 272.17,2228.93 280.01,2229.85 288.88,2231.81 296.90,2234.33 304.53,2237.51 313.00,2242.01 319.58,2246.41 325.22,2250.90 331.13,2256.61 336.09,2261.93 340.58,2267.54 346.19,2275.60 351.59,2284.23 357.00,2293.80 364.81,2309.44 373.62,2329.52 385.64,2360.08 403.10,2405.03 413.25,2429.58 424.41,2446.68 437.19,2460.05">
        <lane id="145852863_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="496.76" shape="186.15,2390.16 177.73,2358.20 175.46,2346.96 173.86,2335.15 173.56,2325.81 173.64,2316.38 173.88,2311.38 174.78,2304.70 176.55,2297.53 179.07,2289.82 184.28,2277.80 187.84,2270.94 191.95,2265.31 196.25,2260.25 202.36,2253.90 207.98,2248.75 214.55,2244.19 220.25,2240.56 227.19,2237.22 233.73,2234.54 241.22,2232.15 249.46,2230.24 257.32,2229.18 264.89,2228.77 272.17,2228.93 280.01,2229.85 288.88,2231.81 296.90,2234.33 304.53,2237.51 313.00,2242.01 319.58,2246.41 325.22,2250.90 331.13,2256.61 336.09,2261.93 340.58,2267.54 346.19,2275.60 351.59,2284.23 357.00,2293.80 364.81,2309.44 373.62,2329.52 385.64,2360.08 403.10,2405.03 413.25,2429.58 421.84,2442.75"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145868725" from="145868725-AddedOnRampNode" to="309760544" priority="14" type="highway.motorway" spreadType="center" shape="1406.20,1187.72 1449.41,1197.54 1505.06,1203.01 1560.00,1202.78 1610.85,1198.15 1664.70,1187.32">
        <lane id="145868725_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="257.16" shape="1410.81,1185.49 1449.92,1194.38 1505.21,1199.81 1559.85,1199.58 1610.39,1194.98 1664.07,1184.18"/>
        <lane id="145868725_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="257.16" shape="1410.10,1188.61 1449.41,1197.54 1505.06,1203.01 1560.00,1202.78 1610.85,1198.15 1664.70,1187.32"/>
        <lane id="145868725_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="257.16" shape="1409.39,1191.73 1448.90,1200.70 1504.91,1206.21 1560.15,1205.98 1611.31,1201.32 1665.33,1190.46"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145868725-AddedOnRampEdge" from="323816" to="145868725-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="1312.81,1153.01 1343.06,1166.71 1350.28,1169.52 1368.03,1175.69 1397.73,1184.15 1406.56,1186.16">
        <lane id="145868725-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.39" acceleration="1" shape="1315.96,1149.17 1344.92,1162.28 1351.94,1165.01 1369.48,1171.11 1398.92,1179.50 1403.72,1180.59"/>
        <lane id="145868725-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.39" acceleration="1" shape="1314.64,1152.08 1343.68,1165.23 1350.83,1168.02 1368.51,1174.16 1398.13,1182.60 1403.01,1183.71"/>
        <lane id="145868725-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.39" shape="1313.32,1155.00 1342.44,1168.19 1349.73,1171.02 1367.55,1177.22 1397.33,1185.70 1402.30,1186.83"/>
        <lane id="145868725-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.39" shape="1312.00,1157.91 1341.20,1171.14 1348.62,1174.03 1366.58,1180.27 1396.54,1188.80 1401.59,1189.95"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145868728" from="309760545" to="1592004012" priority="14" type="highway.motorway" spreadType="center" shape="1660.87,1176.80 1634.85,1182.84 1607.84,1187.34 1582.41,1190.66 1556.48,1192.35 1530.41,1192.61 1505.42,1191.71 1477.61,1189.21 1450.28,1185.66 1426.77,1181.38 1398.23,1174.71 1380.81,1169.66 1360.89,1162.76 1355.33,1160.52 1319.31,1144.65 1301.67,1136.82 1279.39,1125.06 1224.77,1095.09">
        <lane id="145868728_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="455.16" shape="1661.59,1179.92 1635.48,1185.98 1608.31,1190.51 1582.72,1193.85 1556.60,1195.55 1530.37,1195.81 1505.22,1194.90 1477.26,1192.39 1449.79,1188.82 1426.12,1184.51 1397.42,1177.81 1379.84,1172.71 1359.77,1165.76 1354.09,1163.47 1318.02,1147.58 1300.27,1139.70 1277.87,1127.88 1224.72,1098.71"/>
        <lane id="145868728_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="455.16" shape="1660.87,1176.80 1634.85,1182.84 1607.84,1187.34 1582.41,1190.66 1556.48,1192.35 1530.41,1192.61 1505.42,1191.71 1477.61,1189.21 1450.28,1185.66 1426.77,1181.38 1398.23,1174.71 1380.81,1169.66 1360.89,1162.76 1355.33,1160.52 1319.31,1144.65 1301.67,1136.82 1279.39,1125.06 1226.26,1095.91"/>
        <lane id="145868728_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="455.16" shape="1660.15,1173.68 1634.22,1179.70 1607.37,1184.17 1582.10,1187.47 1556.36,1189.15 1530.45,1189.41 1505.62,1188.52 1477.96,1186.03 1450.77,1182.50 1427.42,1178.25 1399.04,1171.61 1381.78,1166.61 1362.01,1159.76 1356.57,1157.57 1320.60,1141.72 1303.07,1133.94 1280.91,1122.24 1227.80,1093.10"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145868734" from="1591971755" to="323816" priority="9" type="highway.motorway_link" spreadType="center" shape="868.66,1158.08 933.54,1126.14 970.87,1107.02 986.50,1099.32 1002.55,1092.61 1014.78,1088.52 1027.99,1084.72 1038.95,1082.29 1051.02,1080.31 1061.69,1079.00 1072.08,1078.39 1082.04,1078.34 1091.98,1078.84 1101.65,1079.77 1110.61,1080.83 1122.38,1082.89 1133.01,1085.22 1143.22,1088.39 1157.76,1092.99 1178.02,1100.86 1211.62,1113.12 1270.59,1139.25 1312.15,1154.47">
        <lane id="145868734_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="471.95" shape="868.61,1156.32 932.82,1124.71 970.15,1105.59 985.84,1097.86 1001.99,1091.11 1014.30,1086.99 1027.60,1083.17 1038.65,1080.72 1050.79,1078.73 1061.55,1077.41 1072.03,1076.79 1082.08,1076.74 1092.10,1077.24 1101.82,1078.18 1110.84,1079.25 1122.69,1081.32 1133.42,1083.67 1143.70,1086.86 1158.29,1091.48 1178.58,1099.36 1212.22,1111.64 1271.19,1137.77 1311.48,1152.52"/>
        <lane id="145868734_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="471.95" shape="870.08,1159.17 934.26,1127.57 971.59,1108.45 987.16,1100.78 1003.11,1094.11 1015.26,1090.05 1028.38,1086.27 1039.25,1083.86 1051.25,1081.89 1061.83,1080.59 1072.13,1079.99 1082.00,1079.94 1091.86,1080.44 1101.48,1081.36 1110.38,1082.41 1122.07,1084.46 1132.60,1086.77 1142.74,1089.92 1157.23,1094.50 1177.46,1102.36 1211.02,1114.60 1269.99,1140.73 1310.37,1155.52"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145876495" from="1592004012" to="3005116315" priority="14" type="highway.motorway" spreadType="center" shape="1224.00,1096.49 1203.55,1081.27 1157.17,1054.94 1062.13,1000.91 1023.39,978.67 955.24,940.41 916.86,918.05 868.37,890.61 822.43,864.92 770.63,835.38 679.35,783.52 662.68,774.24 613.18,745.80 504.68,686.03">
        <lane id="145876495_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="824.08" shape="1220.87,1096.15 1202.67,1082.61 1156.38,1056.33 1061.34,1002.30 1022.60,980.06 954.45,941.80 916.06,919.44 867.59,892.00 821.64,866.31 769.84,836.77 678.57,784.91 661.89,775.63 612.40,747.19 505.34,688.22"/>
        <lane id="145876495_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="824.08" shape="1222.78,1093.58 1204.43,1079.93 1157.96,1053.55 1062.92,999.52 1024.18,977.28 956.03,939.02 917.66,916.66 869.15,889.22 823.22,863.53 771.42,833.99 680.13,782.13 663.47,772.85 613.96,744.41 506.82,685.38"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145876496" from="1592004012" to="5788394993" priority="9" type="highway.motorway_link" spreadType="center" shape="1226.31,1092.28 1209.87,1077.58 1195.28,1067.11 1155.58,1039.24">
        <lane id="145876496_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="82.60" shape="1224.88,1091.00 1209.87,1077.58 1195.28,1067.11 1158.85,1041.54"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145876499" from="1592003993" to="3005116317" priority="9" type="highway.motorway_link" spreadType="center" shape="1075.65,926.60 1072.14,918.32 1069.93,899.29 1065.18,854.67 1059.59,798.21 1057.63,781.68 1056.03,772.86 1053.74,761.79 1051.59,751.41 1047.91,739.49 1043.79,729.53 1038.27,719.54 1033.56,712.50 1026.76,704.33 1019.81,697.97 1013.49,692.60 1007.69,688.59 1001.98,684.70 995.98,681.31 991.79,679.46 987.70,677.89 983.72,676.63 978.77,675.25 972.89,673.91 965.08,672.84 958.36,672.46 951.48,672.62 944.04,673.22 937.31,674.22 929.96,675.75 921.90,678.19 913.65,681.41 905.59,685.25 898.79,689.42 892.80,693.97 885.15,700.69 876.77,710.82 872.41,716.13 867.86,723.98 862.73,733.39 859.56,742.73 857.04,751.55 854.90,761.44 854.25,771.92 854.63,786.38 855.34,799.15 857.47,813.02 864.56,845.90 868.23,864.45 870.11,877.55 870.63,895.52 869.42,915.56 866.85,942.91 865.74,953.00 857.93,986.27 849.90,1017.18 844.34,1035.60 840.41,1052.96 834.92,1080.49">
        <lane id="145876499_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="759.40" shape="1075.05,925.20 1072.14,918.32 1069.93,899.29 1065.18,854.67 1059.59,798.21 1057.63,781.68 1056.03,772.86 1053.74,761.79 1051.59,751.41 1047.91,739.49 1043.79,729.53 1038.27,719.54 1033.56,712.50 1026.76,704.33 1019.81,697.97 1013.49,692.60 1007.69,688.59 1001.98,684.70 995.98,681.31 991.79,679.46 987.70,677.89 983.72,676.63 978.77,675.25 972.89,673.91 965.08,672.84 958.36,672.46 951.48,672.62 944.04,673.22 937.31,674.22 929.96,675.75 921.90,678.19 913.65,681.41 905.59,685.25 898.79,689.42 892.80,693.97 885.15,700.69 876.77,710.82 872.41,716.13 867.86,723.98 862.73,733.39 859.56,742.73 857.04,751.55 854.90,761.44 854.25,771.92 854.63,786.38 855.34,799.15 857.47,813.02 864.56,845.90 868.23,864.45 870.11,877.55 870.63,895.52 869.42,915.56 866.85,942.91 865.74,953.00 857.93,986.27 849.90,1017.18 844.34,1035.60 840.41,1052.96 839.14,1059.33"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145876501" from="1592003993" to="298553553" priority="9" type="highway.motorway_link" spreadType="center" shape="1078.29,928.86 1079.43,921.36 1078.71,900.51 1075.62,853.49 1071.88,800.15 1069.75,771.88 1068.32,758.71 1066.72,749.19 1064.98,740.36 1062.94,733.06 1060.62,726.19 1057.58,720.15 1053.58,713.26 1048.46,705.38 1041.67,696.23 1023.63,674.94 1014.74,664.80 1008.49,657.04 1004.06,651.55 999.90,645.22 995.90,638.05 991.77,629.62 988.34,620.64 985.74,613.20 983.57,604.65 981.96,596.38 981.33,588.82 980.32,575.93 978.54,554.66 976.70,535.15">
        <lane id="145876501_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="413.65" shape="1078.92,924.71 1079.43,921.36 1078.71,900.51 1075.62,853.49 1071.88,800.15 1069.75,771.88 1068.32,758.71 1066.72,749.19 1064.98,740.36 1062.94,733.06 1060.62,726.19 1057.58,720.15 1053.58,713.26 1048.46,705.38 1041.67,696.23 1023.63,674.94 1014.74,664.80 1008.49,657.04 1004.06,651.55 999.90,645.22 995.90,638.05 991.77,629.62 988.34,620.64 985.74,613.20 983.57,604.65 981.96,596.38 981.33,588.82 980.32,575.93 978.54,554.66 976.85,536.71"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145876504" from="20922412" to="323814" priority="9" type="highway.motorway_link" spreadType="center" shape="789.75,691.19 751.23,698.06 737.61,702.81 725.92,707.69 717.31,712.92 708.57,718.59 700.38,725.65 694.01,732.31 687.74,739.97 681.38,750.02 676.67,759.30 671.94,770.02 669.12,779.30 667.74,786.64 668.14,794.88 668.37,801.27 669.73,809.13 671.03,818.50 673.25,826.00 676.59,834.74 680.88,843.50 685.55,851.99 690.73,858.48 698.24,867.09 706.55,875.00 715.11,881.37 728.51,889.05 741.76,894.21 755.01,897.65 771.99,900.70 787.77,902.93 813.38,907.09 829.70,909.77 847.77,914.30 867.04,920.32 883.33,927.25 910.85,939.32 1004.35,981.59">
        <lane id="145876504_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="583.63" shape="788.34,693.07 751.64,699.61 738.18,704.30 726.65,709.12 718.16,714.28 709.53,719.87 701.48,726.81 695.21,733.37 689.04,740.91 682.77,750.81 678.12,759.99 673.44,770.58 670.68,779.68 669.35,786.75 669.74,794.81 669.97,801.10 671.31,808.88 672.60,818.16 674.77,825.49 678.06,834.10 682.30,842.76 686.89,851.10 691.96,857.45 699.40,865.98 707.58,873.77 715.99,880.03 729.20,887.60 742.25,892.68 755.35,896.09 772.24,899.12 788.01,901.35 813.64,905.51 830.02,908.20 848.20,912.76 867.59,918.82 883.96,925.78 911.50,937.86 1003.86,979.61"/>
        <lane id="145876504_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="583.63" shape="787.78,689.92 750.82,696.51 737.04,701.32 725.19,706.26 716.46,711.56 707.61,717.31 699.28,724.49 692.81,731.25 686.44,739.03 679.99,749.23 675.22,758.61 670.44,769.46 667.56,778.92 666.13,786.53 666.54,794.95 666.77,801.44 668.15,809.38 669.46,818.84 671.73,826.51 675.12,835.38 679.46,844.24 684.21,852.88 689.50,859.51 697.08,868.20 705.52,876.23 714.23,882.71 727.82,890.50 741.27,895.74 754.67,899.21 771.74,902.28 787.53,904.51 813.12,908.67 829.38,911.34 847.34,915.84 866.49,921.82 882.70,928.72 910.20,940.78 1002.54,982.53"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145876507" from="1592003797" to="J4" priority="9" type="highway.motorway_link" spreadType="center" shape="940.08,489.53 939.12,498.77 938.64,505.91 938.41,512.83 938.00,521.54">
        <lane id="145876507_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="24.22" shape="939.67,493.43 939.12,498.77 938.64,505.91 938.41,512.83 938.19,517.60"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145876507-AddedOffRampEdge" from="145876507-AddedOffRampNode" to="20922412" priority="9" type="highway.motorway_link" spreadType="center" shape="884.22,655.80 878.56,659.54 866.45,666.96 852.02,674.25 838.22,679.71 822.65,683.70 809.67,686.15 789.46,688.01">
        <lane id="145876507-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="96.02" shape="883.53,662.01 881.14,663.59 868.79,671.16 853.99,678.63 839.70,684.28 823.69,688.39 810.34,690.91 791.45,692.65"/>
        <lane id="145876507-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="96.02" shape="881.77,659.34 879.42,660.89 867.23,668.36 852.68,675.71 838.71,681.23 823.00,685.26 809.89,687.74 791.15,689.46"/>
        <lane id="145876507-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="96.02" shape="880.00,656.67 877.70,658.19 865.67,665.56 851.36,672.79 837.73,678.19 822.30,682.14 809.45,684.56 790.86,686.27"/>
        <lane id="145876507-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="96.02" shape="878.24,654.00 875.98,655.49 864.11,662.76 850.05,669.87 836.74,675.14 821.61,679.01 809.00,681.39 790.57,683.09"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145876507.29" from="J4" to="145876507-AddedOffRampNode" priority="9" type="highway.motorway_link" spreadType="center" shape="938.00,521.54 937.94,552.83 936.69,564.42 935.18,572.85 932.09,582.52 928.55,593.45 924.15,604.43 918.05,614.52 910.41,626.18 901.79,636.97 889.20,648.69 882.46,653.13">
        <lane id="145876507.29_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="141.84" shape="939.59,525.49 939.54,552.92 938.27,564.65 936.74,573.24 933.61,583.01 930.06,593.99 925.59,605.15 919.40,615.37 911.71,627.12 902.97,638.06 890.19,649.95 886.68,652.27"/>
        <lane id="145876507.29_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="141.84" shape="936.39,525.49 936.34,552.74 935.11,564.19 933.62,572.46 930.57,582.03 927.04,592.91 922.71,603.71 916.70,613.67 909.11,625.24 900.61,635.88 888.21,647.43 884.92,649.59"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="146417963" from="1596923514" to="146417963-AddedOffRampNode" priority="14" type="highway.motorway" spreadType="center" shape="990.55,0.00 983.69,29.89 980.53,43.65 974.85,70.89 969.81,97.06 964.08,129.10 958.47,167.21 955.12,193.39 951.39,229.03 946.57,282.64 944.16,327.44 943.94,391.97">
        <lane id="146417963_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="402.17" shape="995.13,-5.65 986.81,30.61 983.66,44.33 977.99,71.52 972.96,97.64 967.24,129.61 961.64,167.65 958.30,193.76 954.58,229.34 949.76,282.87 947.36,327.53 947.14,391.84"/>
        <lane id="146417963_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="402.17" shape="992.01,-6.37 983.69,29.89 980.53,43.65 974.85,70.89 969.81,97.06 964.08,129.10 958.47,167.21 955.12,193.39 951.39,229.03 946.57,282.64 944.16,327.44 943.94,391.82"/>
        <lane id="146417963_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="402.17" shape="988.89,-7.08 980.57,29.17 977.40,42.97 971.71,70.26 966.66,96.48 960.92,128.59 955.30,166.77 951.94,193.02 948.20,228.72 943.38,282.41 940.96,327.35 940.74,391.81"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="146417963-AddedOffRampEdge" from="146417963-AddedOffRampNode" to="1592003797" priority="14" type="highway.motorway" spreadType="center" shape="943.94,391.97 944.11,408.27 944.78,440.10 946.50,473.78 946.42,489.36">
        <lane id="146417963-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.49" shape="947.14,392.08 947.31,408.22 947.98,439.98 948.98,459.59"/>
        <lane id="146417963-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.49" shape="943.94,392.12 944.11,408.27 944.78,440.10 945.77,459.58"/>
        <lane id="146417963-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.49" shape="940.74,392.15 940.91,408.32 941.58,440.22 942.57,459.56"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="146417967" from="20938580" to="1596923580" priority="9" type="highway.motorway_link" spreadType="center" shape="955.50,661.81 959.30,643.07 962.96,618.88 965.62,590.63 968.52,535.82 969.78,492.41 970.88,468.08 971.53,418.08 971.79,388.69 970.83,359.30">
        <lane id="146417967_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="298.36" shape="956.20,658.36 959.30,643.07 962.96,618.88 965.62,590.63 968.52,535.82 969.78,492.41 970.88,468.08 971.53,418.08 971.79,388.69 970.88,360.85"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="146417970" from="1596923580" to="1596923518" priority="9" type="highway.motorway_link" spreadType="center" shape="972.43,359.31 972.70,328.58 974.84,284.90 978.38,232.92 981.98,198.02 985.51,172.35 991.79,133.77 997.35,101.97 1003.31,75.46 1008.81,50.26 1020.19,6.24">
        <lane id="146417970_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="356.01" acceleration="1" shape="970.84,357.95 971.10,328.53 973.24,284.81 976.79,232.78 980.39,197.83 983.93,172.11 990.21,133.50 995.78,101.66 1001.75,75.11 1007.25,49.89 1018.64,5.84"/>
        <lane id="146417970_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="356.01" shape="974.04,357.97 974.30,328.63 976.44,284.99 979.97,233.06 983.57,198.21 987.09,172.59 993.37,134.04 998.92,102.28 1004.87,75.81 1010.37,50.63 1021.74,6.64"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="146417974#1" from="146417974#1-AddedOnRampNode" to="1596923580" priority="9" type="highway.motorway_link" spreadType="center" shape="976.22,435.15 976.14,418.56 975.96,389.17 974.03,359.33">
        <lane id="146417974#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="70.57" shape="976.20,431.15 976.14,418.56 975.96,389.17 974.11,360.64"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="146417974#1-AddedOnRampEdge" from="298553553" to="146417974#1-AddedOnRampNode" priority="9" type="highway.motorway_link" spreadType="center" shape="975.10,535.16 974.77,468.57 974.62,435.16">
        <lane id="146417974#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.43" acceleration="1" shape="973.49,533.59 973.17,468.58 973.04,439.17"/>
        <lane id="146417974#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.43" shape="976.69,533.58 976.37,468.56 976.24,439.15"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="158470844#0" from="1592003797" to="3005116317" priority="14" type="highway.motorway" spreadType="center" shape="946.48,489.41 946.34,534.65 944.76,590.92 943.44,618.20 942.19,638.76 940.19,660.29 937.21,690.10 933.17,725.42 928.87,755.31 923.31,787.05 917.61,817.08 908.54,858.09 898.90,895.22 884.62,945.65 871.49,989.73 855.24,1035.17 847.18,1058.69 842.20,1070.55 837.33,1082.80">
        <lane id="158470844#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="580.44" shape="949.67,493.64 949.54,534.70 947.96,591.04 946.64,618.37 945.38,639.01 943.38,660.60 940.39,690.44 936.34,725.83 932.03,755.81 926.46,787.62 920.74,817.72 911.65,858.84 901.99,896.06 887.69,946.54 874.53,990.73 858.26,1036.23 850.17,1059.83 848.91,1062.83"/>
        <lane id="158470844#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="580.44" shape="946.47,493.63 946.34,534.65 944.76,590.92 943.44,618.20 942.19,638.76 940.19,660.29 937.21,690.10 933.17,725.42 928.87,755.31 923.31,787.05 917.61,817.08 908.54,858.09 898.90,895.22 884.62,945.65 871.49,989.73 855.24,1035.17 847.18,1058.69 845.94,1061.65"/>
        <lane id="158470844#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="580.44" shape="943.27,493.62 943.14,534.60 941.56,590.80 940.24,618.03 939.00,638.51 937.00,659.98 934.03,689.76 930.00,725.01 925.71,754.81 920.16,786.48 914.48,816.44 905.43,857.34 895.81,894.38 881.55,944.76 868.45,988.73 852.22,1034.11 844.19,1057.55 842.96,1060.47"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="158470844#1" from="158470844#1-AddedOnRampNode" to="1591847283" priority="14" type="highway.motorway" spreadType="center" shape="782.74,1189.82 779.87,1195.61 759.65,1232.96 741.26,1265.76">
        <lane id="158470844#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="84.27" shape="785.53,1191.40 782.71,1197.08 762.45,1234.50 745.08,1265.50"/>
        <lane id="158470844#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="84.27" shape="782.66,1189.98 779.87,1195.61 759.65,1232.96 742.28,1263.94"/>
        <lane id="158470844#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="84.27" shape="779.79,1188.56 777.03,1194.14 756.85,1231.42 739.48,1262.38"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="158470844#1-AddedOnRampEdge" from="3005116317" to="158470844#1-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="837.33,1082.80 823.59,1111.60 804.56,1149.41 782.74,1189.82">
        <lane id="158470844#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="116.95" acceleration="1" shape="838.91,1086.92 826.46,1113.01 807.40,1150.89 785.64,1191.18"/>
        <lane id="158470844#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="116.95" acceleration="1" shape="836.02,1085.54 823.59,1111.60 804.56,1149.41 782.83,1189.66"/>
        <lane id="158470844#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="116.95" acceleration="1" shape="833.14,1084.16 820.72,1110.19 801.72,1147.93 780.01,1188.14"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="166118925" from="1591971755" to="3005116315" priority="9" type="highway.motorway_link" spreadType="center" shape="865.18,1152.71 910.13,1129.64 945.52,1107.46 976.01,1087.86 1001.62,1070.49 1010.24,1062.46 1018.45,1054.14 1026.52,1044.98 1034.32,1034.56 1039.17,1025.51 1043.46,1016.44 1052.64,992.60 1055.13,985.03 1056.37,979.11 1057.92,971.70 1058.78,964.39 1059.28,952.22 1058.96,943.82 1058.25,934.41 1057.13,926.19 1055.23,916.48 1053.41,909.35 1052.30,902.13 1047.69,890.73 1043.07,880.93 1039.82,875.24 1038.29,872.57 1032.63,862.96 1022.13,850.04 1016.24,843.50 1009.22,837.13 999.74,829.54 991.72,824.07 984.69,819.36 977.10,815.28 969.14,811.62 963.72,809.52 957.30,807.35 950.42,805.47 943.27,803.72 936.43,802.47 930.06,801.63 923.74,801.08 915.27,800.71 902.70,800.76 869.43,803.30 854.65,804.65 841.63,805.76 826.90,806.63 812.53,806.94 800.29,806.71 788.32,805.75 771.42,803.46 746.47,798.50 727.15,790.85 710.91,784.80 682.09,770.70 663.23,761.66 625.13,743.41 617.88,739.55 507.02,681.83">
        <lane id="166118925_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="961.07" shape="865.70,1150.64 909.34,1128.25 944.66,1106.11 975.13,1086.52 1000.62,1069.24 1009.12,1061.31 1017.28,1053.05 1025.28,1043.97 1032.97,1033.70 1037.74,1024.79 1041.99,1015.81 1051.13,992.06 1053.58,984.61 1054.80,978.78 1056.34,971.44 1057.18,964.26 1057.68,952.22 1057.36,943.91 1056.66,934.58 1055.55,926.45 1053.67,916.83 1051.84,909.67 1050.75,902.56 1046.22,891.37 1041.65,881.67 1038.43,876.03 1036.91,873.37 1031.31,863.88 1020.91,851.08 1015.11,844.63 1008.18,838.35 998.79,830.83 990.82,825.40 983.86,820.73 976.39,816.71 968.52,813.09 963.17,811.02 956.83,808.88 950.02,807.02 942.94,805.29 936.18,804.05 929.89,803.22 923.64,802.68 915.24,802.31 902.76,802.36 869.56,804.89 854.79,806.24 841.75,807.36 826.96,808.23 812.53,808.54 800.21,808.31 788.15,807.34 771.16,805.04 746.02,800.04 726.58,792.34 710.28,786.27 681.39,772.14 662.54,763.10 624.41,744.84 617.13,740.97 507.58,683.92"/>
        <lane id="166118925_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="961.07" shape="867.16,1153.49 910.92,1131.03 946.38,1108.81 976.89,1089.20 1002.62,1071.74 1011.36,1063.61 1019.62,1055.23 1027.76,1045.99 1035.67,1035.42 1040.60,1026.23 1044.93,1017.07 1054.15,993.14 1056.68,985.45 1057.94,979.44 1059.50,971.96 1060.38,964.52 1060.88,952.22 1060.56,943.73 1059.84,934.24 1058.71,925.93 1056.79,916.13 1054.98,909.03 1053.85,901.70 1049.16,890.09 1044.49,880.19 1041.21,874.45 1039.67,871.77 1033.95,862.04 1023.35,849.00 1017.37,842.37 1010.26,835.91 1000.69,828.25 992.62,822.74 985.52,817.99 977.81,813.85 969.76,810.15 964.27,808.02 957.77,805.82 950.82,803.92 943.60,802.15 936.68,800.89 930.23,800.04 923.84,799.48 915.30,799.11 902.64,799.16 869.30,801.71 854.51,803.06 841.51,804.16 826.84,805.03 812.53,805.34 800.37,805.11 788.49,804.16 771.68,801.88 746.92,796.96 727.72,789.36 711.54,783.33 682.79,769.26 663.92,760.22 625.85,741.98 618.63,738.13 509.06,681.09"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="166118952" from="20922412" to="1592003809" priority="9" type="highway.motorway_link" spreadType="center" shape="789.17,684.82 737.23,688.41 709.98,690.65 695.57,690.88 679.55,690.74 654.98,690.53 618.51,689.14 593.05,686.92 574.89,684.94 556.55,682.06 541.89,678.53 526.09,673.61 506.75,666.33 472.62,649.80 414.62,618.60 250.60,529.87 201.74,508.64">
        <lane id="166118952_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="546.79" shape="787.70,686.53 737.35,690.01 710.06,692.25 695.58,692.48 679.54,692.34 654.94,692.13 618.41,690.74 592.89,688.51 574.68,686.53 556.24,683.63 541.46,680.07 525.57,675.12 506.12,667.80 471.89,651.23 413.86,620.01 274.13,544.42"/>
        <lane id="166118952_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="546.79" shape="787.48,683.33 737.11,686.81 709.90,689.05 695.56,689.28 679.56,689.14 655.02,688.93 618.61,687.54 593.21,685.33 575.10,683.35 556.86,680.49 542.32,676.99 526.61,672.10 507.38,664.86 473.35,648.37 415.38,617.19 275.41,541.47"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="230600243" from="230600243-AddedOnRampNode" to="1698661261" priority="14" type="highway.motorway" spreadType="center" shape="115.54,459.97 49.81,418.86 29.32,406.39 0.00,386.00">
        <lane id="230600243_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="109.58,461.90 47.29,422.95 26.70,410.41 -2.74,389.94"/>
        <lane id="230600243_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="111.28,459.19 48.97,420.22 28.45,407.73 -0.91,387.31"/>
        <lane id="230600243_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="112.97,456.48 50.65,417.50 30.19,405.05 0.91,384.69"/>
        <lane id="230600243_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="114.67,453.77 52.33,414.77 31.94,402.37 2.74,382.06"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="230600243-AddedOnRampEdge" from="1592003809" to="230600243-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="200.99,510.06 169.24,490.67 116.25,458.71">
        <lane id="230600243-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="95.07" acceleration="1" shape="197.65,515.52 165.92,496.14 116.38,466.26"/>
        <lane id="230600243-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="95.07" acceleration="1" shape="199.32,512.79 167.58,493.41 118.04,463.52"/>
        <lane id="230600243-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="95.07" acceleration="1" shape="200.99,510.06 169.24,490.67 119.69,460.78"/>
        <lane id="230600243-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="95.07" shape="202.66,507.33 170.90,487.93 121.34,458.04"/>
        <lane id="230600243-AddedOnRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="95.07" shape="204.33,504.60 172.56,485.20 122.99,455.30"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="28180422" from="322835" to="28180422-AddedOffRampNode" priority="9" type="highway.motorway_link" spreadType="center" shape="733.25,1304.10 770.80,1263.27 777.19,1255.14 782.89,1246.69 788.46,1237.71">
        <lane id="28180422_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="89.97" shape="734.79,1300.06 769.58,1262.23 775.90,1254.20 781.55,1245.82 791.01,1230.56"/>
        <lane id="28180422_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="89.97" shape="737.15,1302.23 772.02,1264.31 778.48,1256.08 784.23,1247.56 793.73,1232.25"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="28180422-AddedOffRampEdge" from="28180422-AddedOffRampNode" to="1591971755" priority="9" type="highway.motorway_link" spreadType="center" shape="799.16,1217.50 802.81,1211.86 808.82,1204.00 815.20,1195.83 822.94,1187.64 832.44,1179.34 847.21,1168.18 866.92,1155.40">
        <lane id="28180422-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="91.51" shape="795.13,1214.89 798.88,1209.09 805.02,1201.06 811.56,1192.70 819.61,1184.18 829.41,1175.61 844.45,1164.25 863.17,1152.11"/>
        <lane id="28180422-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="91.51" shape="797.82,1216.63 801.50,1210.94 807.55,1203.02 813.99,1194.79 821.83,1186.49 831.43,1178.10 846.29,1166.87 864.91,1154.80"/>
        <lane id="28180422-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="91.51" shape="800.50,1218.37 804.12,1212.78 810.09,1204.98 816.41,1196.87 824.05,1188.79 833.45,1180.58 848.13,1169.49 866.65,1157.48"/>
        <lane id="28180422-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="91.51" shape="803.19,1220.11 806.74,1214.63 812.62,1206.94 818.84,1198.96 826.27,1191.10 835.47,1183.07 849.97,1172.11 868.39,1160.17"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="296694121" from="1270490932" to="323814" priority="14" type="highway.motorway" spreadType="center" shape="473.56,675.95 661.40,786.55 677.68,795.70 765.26,845.59 867.77,903.86 913.69,929.27 949.08,950.33 1007.42,975.97">
        <lane id="296694121_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="585.02" shape="496.77,687.76 662.20,785.16 678.47,794.31 766.05,844.20 868.55,902.46 914.49,927.88 949.81,948.90 1006.48,973.81"/>
        <lane id="296694121_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="585.02" shape="495.15,690.52 660.60,787.94 676.89,797.09 764.47,846.98 866.99,905.26 912.89,930.66 948.35,951.76 1005.16,976.73"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="296702213" from="3005116322" to="J3" priority="9" type="highway.motorway_link" spreadType="center" shape="664.62,858.51 670.87,873.52 691.33,912.99 699.44,928.67 724.87,977.33 740.84,1009.13 753.83,1035.48 761.96,1052.05 767.96,1065.80 772.51,1077.60 777.34,1093.44 780.39,1106.95 782.88,1121.77 783.31,1135.46 783.03,1145.54 781.10,1158.75 775.26,1178.64 770.63,1190.99 764.44,1204.29 757.39,1218.84 744.52,1241.79">
        <lane id="296702213_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="423.62" shape="666.10,857.89 672.32,872.84 692.75,912.25 700.86,927.93 726.29,976.60 742.27,1008.42 755.27,1034.77 763.41,1051.38 769.44,1065.19 774.02,1077.08 778.89,1093.03 781.96,1106.64 784.48,1121.61 784.91,1135.46 784.63,1145.68 782.67,1159.09 776.78,1179.15 772.11,1191.61 765.89,1204.98 758.81,1219.58 743.16,1247.49"/>
        <lane id="296702213_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="423.62" shape="663.14,859.13 669.42,874.20 689.91,913.73 698.02,929.41 723.45,978.06 739.41,1009.84 752.39,1036.19 760.51,1052.72 766.48,1066.41 771.00,1078.12 775.79,1093.85 778.82,1107.26 781.28,1121.93 781.71,1135.46 781.43,1145.40 779.53,1158.41 773.74,1178.13 769.15,1190.37 762.99,1203.60 755.97,1218.10 740.37,1245.92"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="296702213.417" from="J3" to="1591847283" priority="9" type="highway.motorway_link" spreadType="center" shape="744.52,1241.79 741.35,1252.20 736.16,1261.53">
        <lane id="296702213.417_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="32.00" length="1.20" shape="737.17,1259.72 736.58,1260.77"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="296702218" from="1270490932" to="298553553" priority="9" type="highway.motorway_link" spreadType="center" shape="471.98,678.74 564.99,742.02 580.42,752.69 595.27,764.14 609.51,776.35 623.09,789.28 632.19,798.75 640.95,808.55 665.38,845.29 697.21,904.42 726.65,956.71 755.31,1005.61 769.94,1029.34 780.04,1042.68 790.82,1055.18 798.80,1063.67 807.43,1071.24 816.19,1077.09 825.67,1082.61 830.19,1084.99 835.54,1087.54 840.03,1089.46 845.22,1091.39 850.46,1093.10 855.78,1094.60 861.69,1096.04 868.09,1097.21 875.42,1098.14 882.13,1098.61 890.67,1098.86 900.30,1098.37 911.36,1097.24 924.61,1094.76 937.33,1090.99 951.10,1085.83 962.66,1080.07 972.33,1074.21 981.09,1067.69 989.23,1061.15 997.00,1053.91 1004.26,1045.73 1011.78,1036.35 1017.14,1027.94 1020.78,1020.53 1024.12,1011.72 1026.52,1003.99 1029.43,990.99 1031.57,976.90 1032.11,968.53 1031.74,958.60 1030.27,948.66 1028.33,939.03 1025.31,929.55 1021.20,919.12 1015.09,907.13 1009.11,897.78 984.84,865.47 969.47,845.48 963.95,836.76 958.59,827.40 955.23,820.08 953.28,813.09 951.19,802.99 950.63,796.01 950.54,788.10 951.09,779.11 952.41,769.20 954.86,756.82 963.25,721.38 968.12,698.31 970.41,684.54 972.24,670.76 972.75,658.65 973.42,642.85 973.50,535.17">
        <lane id="296702218_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="1258.78" shape="493.38,693.30 564.99,742.02 580.42,752.69 595.27,764.14 609.51,776.35 623.09,789.28 632.19,798.75 640.95,808.55 665.38,845.29 697.21,904.42 726.65,956.71 755.31,1005.61 769.94,1029.34 780.04,1042.68 790.82,1055.18 798.80,1063.67 807.43,1071.24 816.19,1077.09 825.67,1082.61 830.19,1084.99 835.54,1087.54 840.03,1089.46 845.22,1091.39 850.46,1093.10 855.78,1094.60 861.69,1096.04 868.09,1097.21 875.42,1098.14 882.13,1098.61 890.67,1098.86 900.30,1098.37 911.36,1097.24 924.61,1094.76 937.33,1090.99 951.10,1085.83 962.66,1080.07 972.33,1074.21 981.09,1067.69 989.23,1061.15 997.00,1053.91 1004.26,1045.73 1011.78,1036.35 1017.14,1027.94 1020.78,1020.53 1024.12,1011.72 1026.52,1003.99 1029.43,990.99 1031.57,976.90 1032.11,968.53 1031.74,958.60 1030.27,948.66 1028.33,939.03 1025.31,929.55 1021.20,919.12 1015.09,907.13 1009.11,897.78 984.84,865.47 969.47,845.48 963.95,836.76 958.59,827.40 955.23,820.08 953.28,813.09 951.19,802.99 950.63,796.01 950.54,788.10 951.09,779.11 952.41,769.20 954.86,756.82 963.25,721.38 968.12,698.31 970.41,684.54 972.24,670.76 972.75,658.65 973.42,642.85 973.50,536.72"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="3993176" from="3993176-AddedOnRampNode" to="1592003809" priority="14" type="highway.motorway" spreadType="center" shape="419.71,633.08 248.85,537.65 199.50,512.89">
        <lane id="3993176_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.96" shape="414.66,633.92 269.89,553.07"/>
        <lane id="3993176_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.96" shape="416.22,631.13 271.33,550.20"/>
        <lane id="3993176_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.96" shape="417.78,628.33 272.76,547.34"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="3993176-AddedOnRampEdge" from="3005116315" to="3993176-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="506.24,683.23 418.93,634.47">
        <lane id="3993176-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" acceleration="1" shape="502.63,686.71 420.08,640.61"/>
        <lane id="3993176-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" acceleration="1" shape="504.19,683.92 421.64,637.82"/>
        <lane id="3993176-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" shape="505.75,681.12 423.20,635.02"/>
        <lane id="3993176-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" shape="507.31,678.33 424.76,632.23"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="4448204" from="323804" to="4448204-AddedOffRampNode" priority="14" type="highway.motorway" spreadType="center" shape="237.09,542.87 272.78,566.39 345.77,607.27 384.97,629.46">
        <lane id="4448204_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.93" shape="239.23,542.37 273.61,565.02 346.56,605.88 382.28,626.10"/>
        <lane id="4448204_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.93" shape="237.47,545.04 271.95,567.76 344.98,608.66 380.70,628.88"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="4448204-AddedOffRampEdge" from="4448204-AddedOffRampNode" to="1270490932" priority="14" type="highway.motorway" spreadType="center" shape="385.76,628.07 472.77,677.35">
        <lane id="4448204-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="96.00" shape="390.82,627.26 474.35,674.57"/>
        <lane id="4448204-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="96.00" shape="389.24,630.04 472.77,677.35"/>
        <lane id="4448204-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="96.00" shape="387.66,632.83 471.19,680.13"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="46372495" from="309783959" to="323804" priority="14" type="highway.motorway" spreadType="center" shape="19.48,418.00 99.67,467.85 235.50,545.65">
        <lane id="46372495_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="249.51" shape="22.01,413.92 102.13,463.73 236.63,540.77"/>
        <lane id="46372495_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="249.51" shape="20.32,416.64 100.49,466.48 235.04,543.54"/>
        <lane id="46372495_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="249.51" shape="18.64,419.36 98.85,469.22 233.45,546.32"/>
        <lane id="46372495_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="249.51" shape="16.95,422.08 97.21,471.97 231.86,549.10"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="611356040" from="5788394993" to="1592003993" priority="9" type="highway.motorway_link" spreadType="center" shape="1154.66,1040.55 1151.51,1038.34 1133.25,1023.55 1124.39,1015.90 1113.54,1004.31 1108.66,998.58 1100.35,987.45 1095.59,979.06 1090.72,969.98 1087.39,962.01 1083.79,952.25 1076.76,929.33">
        <lane id="611356040_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.44" shape="1150.47,1039.56 1132.22,1024.78 1123.28,1017.06 1112.35,1005.38 1107.41,999.58 1099.01,988.33 1094.19,979.83 1089.27,970.67 1085.90,962.60 1082.27,952.76 1075.78,931.58"/>
        <lane id="611356040_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.44" shape="1152.31,1036.93 1134.28,1022.32 1125.50,1014.74 1114.73,1003.24 1109.91,997.58 1101.69,986.57 1096.99,978.29 1092.17,969.29 1088.88,961.42 1085.31,951.74 1078.84,930.64"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="91733514#0" from="322835" to="91733514#0-AddedOffRampNode" priority="14" type="highway.motorway" spreadType="center" shape="728.90,1299.78 749.71,1270.14 767.66,1238.57 789.31,1199.73 813.19,1154.51 833.57,1113.48 853.64,1071.81 860.64,1054.65 870.58,1028.16 883.23,992.69 890.34,970.26 896.62,950.02 911.12,899.92 921.37,859.88 930.51,819.40 936.49,789.19 941.72,760.95">
        <lane id="91733514#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="576.88" shape="729.53,1296.10 748.36,1269.28 766.27,1237.79 787.90,1198.97 811.77,1153.78 832.13,1112.78 852.18,1071.16 859.15,1054.07 869.08,1027.61 881.71,992.18 888.81,969.78 895.09,949.56 909.58,899.50 919.81,859.51 928.94,819.07 934.92,788.89 939.48,764.25"/>
        <lane id="91733514#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="576.88" shape="732.15,1297.93 751.06,1271.00 769.05,1239.35 790.72,1200.49 814.61,1155.24 835.01,1114.18 855.10,1072.46 862.13,1055.23 872.08,1028.71 884.75,993.20 891.87,970.74 898.15,950.48 912.66,900.34 922.93,860.25 932.08,819.73 938.06,789.49 942.63,764.84"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="91733514#0-AddedOffRampEdge" from="91733514#0-AddedOffRampNode" to="20938580" priority="14" type="highway.motorway" spreadType="center" shape="941.78,760.37 943.58,747.26 945.13,725.71 948.95,690.22 951.64,668.26">
        <lane id="91733514#0-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="89.00" shape="939.11,756.31 940.40,746.93 941.94,725.42 945.77,689.85 948.46,667.87"/>
        <lane id="91733514#0-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="89.00" shape="942.28,756.75 943.58,747.26 945.13,725.71 948.95,690.22 951.64,668.26"/>
        <lane id="91733514#0-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="89.00" shape="945.45,757.19 946.76,747.59 948.32,726.00 952.13,690.59 954.82,668.65"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="91733514#1" from="20938580" to="1596923517" priority="14" type="highway.motorway" spreadType="center" shape="950.96,658.96 953.07,638.00 954.17,617.00 955.45,590.38 957.58,534.44 958.65,493.10 956.96,409.31 958.11,327.96 960.04,283.46 964.68,230.87 968.28,195.81 971.81,169.95 977.20,132.28 982.98,99.65 987.82,74.03 993.77,47.10 1004.05,3.11">
        <lane id="91733514#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="659.94" shape="949.37,658.80 951.47,637.88 952.57,616.92 953.85,590.31 955.98,534.39 957.05,493.10 955.36,409.31 956.51,327.91 958.44,283.35 963.09,230.72 966.69,195.62 970.23,169.73 975.62,132.03 981.41,99.36 986.25,73.71 992.21,46.75 1002.49,2.75"/>
        <lane id="91733514#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="659.94" shape="952.55,659.12 954.67,638.12 955.77,617.08 957.05,590.45 959.18,534.49 960.25,493.10 958.56,409.31 959.71,328.01 961.64,283.57 966.27,231.02 969.87,196.00 973.39,170.17 978.78,132.53 984.55,99.94 989.39,74.35 995.33,47.45 1005.61,3.47"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="E0" from="J0" to="1596923514" priority="-1" shape="993.33,-17.37 992.69,-11.34 990.55,0.00">
        <lane id="E0_0" index="0" speed="32.00" length="1.52" shape="994.76,-15.71 994.60,-14.20"/>
    </edge>
    <edge id="E1" from="J1" to="1596923514" priority="-1" shape="988.48,-21.84 988.30,-43.40 990.55,0.00">
        <lane id="E1_0" index="0" speed="32.00" length="1.18" shape="990.45,-18.01 990.56,-16.83"/>
    </edge>
    <edge id="E10" from="J9" to="J1" priority="-1">
        <lane id="E10_0" index="0" speed="32.00" length="38.65" shape="985.49,-89.60 988.10,-51.04"/>
    </edge>
    <edge id="E11" from="J10" to="J0" priority="-1">
        <lane id="E11_0" index="0" speed="32.00" length="45.95" shape="994.46,-90.25 994.76,-44.30"/>
    </edge>
    <edge id="E12" from="J11" to="J0" priority="-1">
        <lane id="E12_0" index="0" speed="32.00" length="46.72" shape="1003.67,-90.50 998.13,-44.11"/>
    </edge>
    <edge id="E13" from="J12" to="J2" priority="-1">
        <lane id="E13_0" index="0" speed="32.00" length="41.73" shape="1014.10,-89.15 1005.75,-48.26"/>
    </edge>
    <edge id="E14" from="J13" to="J2" priority="-1">
        <lane id="E14_0" index="0" speed="32.00" length="42.60" shape="1021.62,-88.12 1008.99,-47.43"/>
    </edge>
    <edge id="E15" from="J3" to="J15" priority="-1" shape="744.52,1241.79 710.68,1286.56 698.39,1307.01">
        <lane id="E15_0" index="0" speed="32.00" length="56.83" shape="730.68,1262.76 712.01,1287.46 698.68,1309.63"/>
    </edge>
    <edge id="E2" from="J2" to="1596923514" priority="-1">
        <lane id="E2_0" index="0" speed="32.00" length="0.62" shape="998.34,-13.70 998.09,-13.14"/>
    </edge>
    <edge id="E3" from="X0" to="309760545" priority="-1">
        <lane id="E3_0" index="0" speed="32.00" length="10.63" shape="1688.08,1165.36 1678.08,1168.95"/>
    </edge>
    <edge id="E4" from="X1" to="309760545" priority="-1">
        <lane id="E4_0" index="0" speed="32.00" length="5.47" shape="1689.10,1170.68 1683.70,1171.54"/>
    </edge>
    <edge id="E5" from="X2" to="309760545" priority="-1">
        <lane id="E5_0" index="0" speed="32.00" length="5.97" shape="1690.62,1174.84 1684.65,1174.93"/>
    </edge>
    <edge id="E6" from="J5" to="309783959" priority="-1">
        <lane id="E6_0" index="0" speed="32.00" length="6.93" shape="-8.86,399.76 -3.22,403.78"/>
    </edge>
    <edge id="E7" from="J6" to="309783959" priority="-1">
        <lane id="E7_0" index="0" speed="32.00" length="0.20" shape="-6.66,395.21 -6.51,395.35"/>
    </edge>
    <edge id="E8" from="J7" to="309783959" priority="-1">
        <lane id="E8_0" index="0" speed="32.00" length="7.24" shape="-11.60,403.64 -5.17,406.98"/>
    </edge>
    <edge id="E9" from="J8" to="J1" priority="-1">
        <lane id="E9_0" index="0" speed="32.00" length="38.76" shape="976.91,-88.58 984.43,-50.55"/>
    </edge>

    <junction id="1050880328-AddedOnRampNode" type="priority" x="1091.45" y="1030.71" incLanes="1050880328-AddedOnRampEdge_0 1050880328-AddedOnRampEdge_1 1050880328-AddedOnRampEdge_2 1050880328-AddedOnRampEdge_3" intLanes=":1050880328-AddedOnRampNode_0_0 :1050880328-AddedOnRampNode_0_1" shape="1093.35,1035.47 1096.51,1029.90 1094.99,1028.50 1094.53,1026.87 1094.69,1023.42 1094.23,1021.80 1092.71,1020.39 1086.39,1031.52">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1270490932" type="priority" x="471.98" y="678.74" incLanes="4448204-AddedOffRampEdge_0 4448204-AddedOffRampEdge_1 4448204-AddedOffRampEdge_2" intLanes=":1270490932_0_0 :1270490932_0_1 :1270490932_2_0" shape="492.48,694.62 494.28,691.98 497.58,686.38 475.14,673.17 470.40,681.53">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="145852815-AddedOffRampNode" type="priority" x="446.00" y="1677.42" incLanes="145852815_0 145852815_1 145852815_2 145852815_3" intLanes=":145852815-AddedOffRampNode_0_0 :145852815-AddedOffRampNode_0_1 :145852815-AddedOffRampNode_0_2 :145852815-AddedOffRampNode_0_3 :145852815-AddedOffRampNode_0_4 :145852815-AddedOffRampNode_0_5" shape="453.51,1676.89 442.19,1670.93 440.86,1672.48 439.30,1673.03 435.96,1673.13 434.40,1673.68 433.09,1675.25 450.13,1684.09">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="145868725-AddedOnRampNode" type="priority" x="1406.20" y="1187.72" incLanes="145868725-AddedOnRampEdge_0 145868725-AddedOnRampEdge_1 145868725-AddedOnRampEdge_2 145868725-AddedOnRampEdge_3" intLanes=":145868725-AddedOnRampNode_0_0 :145868725-AddedOnRampNode_0_1 :145868725-AddedOnRampNode_0_2" shape="1409.04,1193.29 1411.17,1183.93 1408.40,1182.45 1406.85,1180.51 1405.77,1179.66 1404.08,1179.03 1401.24,1191.51">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="145876507-AddedOffRampNode" type="priority" x="882.46" y="653.13" incLanes="145876507.29_0 145876507.29_1" intLanes=":145876507-AddedOffRampNode_0_0 :145876507-AddedOffRampNode_0_1 :145876507-AddedOffRampNode_0_2 :145876507-AddedOffRampNode_0_3" shape="887.56,653.60 884.04,648.26 877.36,652.66 884.41,663.34 885.83,661.84 886.18,660.19 885.79,656.75 886.14,655.11">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="146417963-AddedOffRampNode" type="priority" x="943.94" y="391.97" incLanes="146417963_0 146417963_1 146417963_2" intLanes=":146417963-AddedOffRampNode_0_0 :146417963-AddedOffRampNode_0_1 :146417963-AddedOffRampNode_0_2" shape="939.14,392.17 948.74,392.07 948.74,391.84 939.14,391.81">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="146417974#1-AddedOnRampNode" type="priority" x="976.22" y="435.15" incLanes="146417974#1-AddedOnRampEdge_0 146417974#1-AddedOnRampEdge_1" intLanes=":146417974#1-AddedOnRampNode_0_0" shape="971.44,439.17 977.84,439.14 977.80,431.14 974.60,431.16 973.79,434.19 972.25,436.14 971.67,437.38">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="158470844#1-AddedOnRampNode" type="priority" x="782.74" y="1189.82" incLanes="158470844#1-AddedOnRampEdge_0 158470844#1-AddedOnRampEdge_1 158470844#1-AddedOnRampEdge_2" intLanes=":158470844#1-AddedOnRampNode_0_0 :158470844#1-AddedOnRampNode_0_1 :158470844#1-AddedOnRampNode_0_2" shape="787.05,1191.94 778.60,1187.38 778.36,1187.85 786.96,1192.11">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1591847283" type="zipper" x="737.51" y="1263.15" incLanes="158470844#1_0 158470844#1_1 158470844#1_2 296702213.417_0" intLanes=":1591847283_0_0 :1591847283_0_1 :1591847283_0_2 :1591847283_3_0" shape="746.48,1266.27 735.18,1259.99 734.97,1260.47 734.91,1260.65 734.85,1260.83 734.75,1261.03 734.59,1261.28 744.90,1268.86 745.54,1267.94 745.75,1267.60 745.94,1267.26 746.16,1266.84">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1591847337" type="priority" x="629.88" y="1420.89" incLanes="145852821.67_0 145852821.67_1 145852821.67_2 145852821.67_3" intLanes=":1591847337_0_0 :1591847337_0_1 :1591847337_0_2 :1591847337_0_3" shape="635.28,1424.33 624.75,1417.06 634.71,1425.09">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1591847592" type="priority" x="372.04" y="1975.44" incLanes="145852801_0 145852801_1 145852801_2 145852845_0" intLanes=":1591847592_0_0 :1591847592_0_1 :1591847592_0_2 :1591847592_3_0" shape="360.93,1976.20 373.65,1975.89 373.65,1975.62 373.65,1975.52 373.66,1975.43 373.67,1975.31 373.69,1975.16 361.00,1973.44 360.90,1974.46 360.89,1974.81 360.90,1975.17 360.92,1975.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1591848047" type="dead_end" x="428.55" y="2257.06" incLanes="" intLanes="" shape="429.87,2256.15 427.23,2257.97"/>
    <junction id="1591848901" type="dead_end" x="186.15" y="2390.16" incLanes="" intLanes="" shape="187.70,2389.75 184.60,2390.57"/>
    <junction id="1591848917" type="dead_end" x="178.25" y="2391.66" incLanes="145852856_0 145852856_1" intLanes="" shape="181.29,2390.66 175.21,2392.66"/>
    <junction id="1591849085" type="priority" x="437.19" y="2460.05" incLanes="1066957350_0 1066957350_1 1066957350_2 1066957350_3 145852863_0" intLanes=":1591849085_0_0 :1591849085_0_1 :1591849085_0_2 :1591849085_0_3 :1591849085_4_0" shape="431.49,2462.95 445.75,2455.69 434.26,2435.29 423.11,2441.57 420.67,2443.87 423.20,2447.79 425.03,2450.73 426.46,2453.19 427.80,2455.70 429.38,2458.78">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1591849159" type="dead_end" x="472.30" y="2492.74" incLanes="" intLanes="" shape="476.54,2490.49 468.06,2494.99"/>
    <junction id="1591849214" type="dead_end" x="458.57" y="2500.40" incLanes="145852800#1_0 145852800#1_1 145852800#1_2 145852800#1_3 145852800#1_4" intLanes="" shape="466.99,2495.80 452.95,2503.47"/>
    <junction id="1591971755" type="priority" x="868.66" y="1158.08" incLanes="28180422-AddedOffRampEdge_0 28180422-AddedOffRampEdge_1 28180422-AddedOffRampEdge_2 28180422-AddedOffRampEdge_3" intLanes=":1591971755_0_0 :1591971755_0_1 :1591971755_2_0 :1591971755_2_1" shape="870.81,1160.59 864.97,1149.22 863.96,1149.75 863.61,1149.94 863.26,1150.15 862.85,1150.41 862.30,1150.77 869.26,1161.51 869.82,1161.14 870.02,1161.01 870.22,1160.90 870.46,1160.76">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1592003797" type="priority" x="940.08" y="489.53" incLanes="146417963-AddedOffRampEdge_0 146417963-AddedOffRampEdge_1 146417963-AddedOffRampEdge_2" intLanes=":1592003797_0_0 :1592003797_0_1 :1592003797_0_2 :1592003797_3_0" shape="950.58,459.60 940.97,459.55 941.17,466.75 940.99,472.06 940.50,476.43 939.80,480.80 938.96,486.10 938.08,493.27 941.27,493.60 941.67,493.62 951.27,493.65">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1592003809" type="priority" x="201.74" y="508.64" incLanes="3993176_0 3993176_1 3993176_2 166118952_0 166118952_1" intLanes=":1592003809_0_0 :1592003809_0_1 :1592003809_0_2 :1592003809_3_0 :1592003809_3_1" shape="269.17,554.50 273.48,545.91 276.05,540.00 205.16,503.23 196.82,516.89">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1592003993" type="priority" x="1078.29" y="928.86" incLanes="611356040_0 611356040_1" intLanes=":1592003993_0_0 :1592003993_1_0" shape="1074.25,932.05 1080.37,930.18 1079.97,928.28 1080.00,927.59 1080.12,926.90 1080.30,926.06 1080.50,924.95 1077.34,924.47 1076.53,924.57 1073.58,925.82 1074.09,928.05 1074.03,928.89 1073.94,929.75 1073.96,930.75">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1592004012" type="priority" x="1226.31" y="1092.28" incLanes="145868728_0 145868728_1 145868728_2" intLanes=":1592004012_0_0 :1592004012_0_1 :1592004012_2_0" shape="1223.95,1100.12 1228.57,1091.70 1227.53,1091.10 1227.18,1090.87 1226.85,1090.61 1226.46,1090.27 1225.95,1089.81 1223.82,1092.20 1223.73,1092.30 1219.91,1097.44 1221.35,1098.51 1221.86,1098.88 1222.39,1099.22 1223.05,1099.61">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1596923514" type="priority" x="990.55" y="0.00" incLanes="E2_0 E0_0 E1_0" intLanes=":1596923514_0_0 :1596923514_1_0 :1596923514_2_0" shape="999.55,-12.49 996.63,-13.78 996.18,-13.90 993.03,-14.50 992.78,-13.37 992.64,-13.54 992.49,-14.20 992.33,-15.34 992.15,-16.98 988.97,-16.68 988.97,-13.22 988.71,-12.02 988.32,-10.83 987.85,-9.39 987.33,-7.44 996.69,-5.29 997.47,-8.05 997.86,-8.98 998.31,-9.89 998.86,-10.99">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1596923517" type="dead_end" x="1004.05" y="3.11" incLanes="91733514#1_0 91733514#1_1" intLanes="" shape="1000.93,2.38 1007.17,3.84"/>
    <junction id="1596923518" type="dead_end" x="1021.74" y="6.64" incLanes="146417970_0 146417970_1" intLanes="" shape="1017.09,5.44 1023.29,7.04"/>
    <junction id="1596923580" type="priority" x="974.03" y="359.33" incLanes="146417967_0 146417974#1_0" intLanes=":1596923580_0_0 :1596923580_1_0" shape="969.28,360.96 975.71,360.54 975.64,357.99 969.24,357.93">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1698661261" type="dead_end" x="0.00" y="386.00" incLanes="230600243_0 230600243_1 230600243_2 230600243_3" intLanes="" shape="-3.65,391.25 3.65,380.75"/>
    <junction id="20922412" type="priority" x="789.17" y="684.82" incLanes="145876507-AddedOffRampEdge_0 145876507-AddedOffRampEdge_1 145876507-AddedOffRampEdge_2 145876507-AddedOffRampEdge_3" intLanes=":20922412_0_0 :20922412_0_1 :20922412_2_0 :20922412_2_1" shape="791.59,694.24 790.42,681.49 787.37,681.74 787.81,688.12 787.50,688.34 788.62,694.64">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="20938580" type="priority" x="955.50" y="661.81" incLanes="91733514#0-AddedOffRampEdge_0 91733514#0-AddedOffRampEdge_1 91733514#0-AddedOffRampEdge_2" intLanes=":20938580_0_0 :20938580_0_1 :20938580_2_0" shape="957.77,658.68 954.63,658.04 954.14,659.28 947.78,658.64 946.88,667.68 956.40,668.84">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="230600243-AddedOnRampNode" type="priority" x="115.54" y="459.97" incLanes="230600243-AddedOnRampEdge_0 230600243-AddedOnRampEdge_1 230600243-AddedOnRampEdge_2 230600243-AddedOnRampEdge_3 230600243-AddedOnRampEdge_4" intLanes=":230600243-AddedOnRampNode_0_0 :230600243-AddedOnRampNode_0_1 :230600243-AddedOnRampNode_0_2 :230600243-AddedOnRampNode_0_3 :230600243-AddedOnRampNode_0_4" shape="115.56,467.63 123.82,453.93 120.86,453.07 119.66,453.19 118.46,453.31 117.13,453.15 115.52,452.41 108.73,463.26">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00000" foes="01000" cont="0"/>
    </junction>
    <junction id="28180422-AddedOffRampNode" type="priority" x="788.46" y="1237.71" incLanes="28180422_0 28180422_1" intLanes=":28180422-AddedOffRampNode_0_0 :28180422-AddedOffRampNode_0_1 :28180422-AddedOffRampNode_0_2 :28180422-AddedOffRampNode_0_3" shape="804.53,1220.98 793.79,1214.02 792.25,1217.07 791.71,1219.59 791.67,1221.84 791.64,1224.10 791.14,1226.64 789.65,1229.72 795.09,1233.09 796.90,1230.38 798.41,1228.48 799.76,1227.01 801.13,1225.53 802.67,1223.66">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="298553553" type="priority" x="976.70" y="535.15" incLanes="145876501_0 296702218_0" intLanes=":298553553_0_0 :298553553_1_0" shape="975.25,536.86 978.44,536.56 978.34,535.46 978.32,535.07 978.30,534.68 978.30,534.21 978.29,533.57 971.89,533.60 971.90,536.72 975.10,536.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3005116315" type="priority" x="507.02" y="681.83" incLanes="145876495_0 145876495_1 166118925_0 166118925_1" intLanes=":3005116315_0_0 :3005116315_0_1 :3005116315_2_0 :3005116315_2_1" shape="504.60,689.64 509.80,679.67 509.03,678.80 508.93,678.32 508.84,677.83 508.61,677.36 508.09,676.93 501.85,688.11">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="3005116317" type="zipper" x="837.33" y="1082.80" incLanes="158470844#0_0 158470844#0_1 158470844#0_2 145876499_0" intLanes=":3005116317_0_0 :3005116317_0_1 :3005116317_0_2 :3005116317_3_0" shape="850.40,1063.43 841.47,1059.88 840.71,1059.64 837.57,1059.02 836.66,1064.32 836.16,1068.32 835.74,1071.61 835.08,1074.83 833.84,1078.58 831.69,1083.47 840.36,1087.60">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0100" foes="0100" cont="0"/>
    </junction>
    <junction id="3005116322" type="priority" x="665.20" y="859.07" incLanes="111538044_0 111538044_1" intLanes=":3005116322_0_0 :3005116322_0_1" shape="661.67,859.74 667.57,857.28 667.26,856.49 667.16,856.21 667.04,855.93 666.88,855.61 666.64,855.19 661.11,858.41 661.35,858.88 661.42,859.06 661.48,859.24 661.55,859.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="309760544" type="dead_end" x="1664.70" y="1187.32" incLanes="145868725_0 145868725_1 145868725_2" intLanes="" shape="1663.75,1182.61 1665.65,1192.03"/>
    <junction id="309760545" type="priority" x="1660.15" y="1173.69" incLanes="E5_0 E4_0 E3_0" intLanes=":309760545_0_0 :309760545_1_0 :309760545_2_0" shape="1684.67,1176.53 1684.63,1173.33 1683.96,1173.12 1683.45,1169.96 1680.14,1170.46 1679.12,1170.59 1678.53,1170.63 1678.36,1170.58 1678.62,1170.45 1677.54,1167.44 1673.84,1168.72 1671.08,1169.57 1668.78,1170.17 1666.44,1170.68 1663.60,1171.27 1659.78,1172.12 1661.96,1181.48 1666.76,1180.21 1670.30,1179.06 1673.20,1178.08 1676.13,1177.30 1679.74,1176.77">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="309783959" type="zipper" x="17.79" y="420.72" incLanes="E7_0 E6_0 E8_0" intLanes=":309783959_0_0 :309783959_1_0 :309783959_1_1 :309783959_3_0" shape="16.10,423.44 22.86,412.56 -5.89,393.73 -8.10,396.05 -2.29,402.48 -4.14,405.08 -4.44,405.56 -5.91,408.40 -0.96,411.16 2.54,413.47 5.28,415.58 7.99,417.78 11.36,420.31">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="322825" type="priority" x="396.72" y="1760.40" incLanes="145852815-AddedOffRampEdge_0 145852815-AddedOffRampEdge_1 145852815-AddedOffRampEdge_2 145852815-AddedOffRampEdge_3 145852815-AddedOffRampEdge_4 145852815-AddedOffRampEdge_5" intLanes=":322825_0_0 :322825_0_1 :322825_0_2 :322825_0_3 :322825_4_0 :322825_4_1" shape="412.92,1763.78 395.25,1756.27 393.67,1759.42 412.40,1766.07 412.61,1765.22 412.64,1764.92 412.67,1764.61 412.75,1764.25">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="322835" type="priority" x="733.25" y="1304.10" incLanes="1317395437_0 1317395437_1 1317395437_2 1317395437_3" intLanes=":322835_0_0 :322835_0_1 :322835_2_0 :322835_2_1" shape="738.32,1303.31 733.61,1298.98 733.46,1298.85 728.22,1295.18 720.63,1305.48 731.37,1312.44 732.70,1310.38 733.70,1308.87 734.56,1307.65 735.49,1306.48 736.68,1305.12">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="323804" type="priority" x="233.91" y="548.43" incLanes="46372495_0 46372495_1 46372495_2 46372495_3" intLanes=":323804_0_0 :323804_0_1 :323804_2_0 :323804_2_1" shape="233.06,551.74 240.11,541.03 237.42,539.38 231.06,550.48 231.82,550.92 232.08,551.08 232.34,551.24 232.64,551.45">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="323814" type="priority" x="1004.35" y="981.59" incLanes="145876504_0 145876504_1 296694121_0 296694121_1" intLanes=":323814_0_0 :323814_0_1 :323814_2_0 :323814_2_1" shape="1003.89,984.98 1010.02,973.74 1007.14,972.35 1001.88,983.99">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="323816" type="priority" x="1312.15" y="1154.47" incLanes="1050880328_0 1050880328_1 145868734_0 145868734_1" intLanes=":323816_0_0 :323816_0_1 :323816_2_0 :323816_2_1" shape="1311.34,1159.37 1316.62,1147.71 1313.68,1146.50 1309.82,1157.03">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="3993176-AddedOnRampNode" type="priority" x="419.71" y="633.08" incLanes="3993176-AddedOnRampEdge_0 3993176-AddedOnRampEdge_1 3993176-AddedOnRampEdge_2 3993176-AddedOnRampEdge_3" intLanes=":3993176-AddedOnRampNode_0_0 :3993176-AddedOnRampNode_0_1 :3993176-AddedOnRampNode_0_2" shape="419.30,642.01 425.54,630.83 418.56,626.94 413.88,635.32 416.12,637.52 417.06,639.81 417.86,640.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="4448204-AddedOffRampNode" type="priority" x="384.97" y="629.46" incLanes="4448204_0 4448204_1" intLanes=":4448204-AddedOffRampNode_0_0 :4448204-AddedOffRampNode_0_1 :4448204-AddedOffRampNode_0_2" shape="386.87,634.22 391.61,625.86 388.56,625.09 386.11,625.48 384.74,625.38 383.07,624.71 379.91,630.27">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="5788394993" type="priority" x="1155.58" y="1039.24" incLanes="145876496_0" intLanes=":5788394993_0_0 :5788394993_0_1" shape="1157.93,1042.85 1159.77,1040.23 1153.23,1035.62 1149.55,1040.87 1152.45,1042.05 1153.69,1041.96 1154.95,1041.85 1156.33,1042.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="91733514#0-AddedOffRampNode" type="priority" x="941.72" y="760.95" incLanes="91733514#0_0 91733514#0_1" intLanes=":91733514#0-AddedOffRampNode_0_0 :91733514#0-AddedOffRampNode_0_1 :91733514#0-AddedOffRampNode_0_2" shape="947.03,757.40 937.52,756.10 937.54,759.01 937.78,760.04 938.01,761.07 938.09,762.31 937.91,763.96 944.20,765.13 945.14,762.23 945.69,761.28 946.22,760.32 946.68,759.11">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J0" type="zipper" x="993.33" y="-17.37" incLanes="E12_0 E11_0" intLanes=":J0_0_0 :J0_1_0" shape="999.72,-43.92 996.54,-44.30 996.36,-44.31 993.16,-44.29 993.29,-38.23 993.53,-33.75 993.76,-30.05 993.85,-26.37 993.70,-21.90 993.17,-15.88 996.35,-15.54">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="J1" type="zipper" x="988.48" y="-21.84" incLanes="E10_0 E9_0" intLanes=":J1_0_0 :J1_1_0" shape="988.86,-17.86 992.04,-18.16 989.70,-51.15 986.51,-50.93 986.00,-50.87 982.86,-50.24 984.31,-43.37 985.49,-38.31 986.48,-34.14 987.32,-29.95 988.10,-24.83">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="J10" type="dead_end" x="992.86" y="-90.24" incLanes="" intLanes="" shape="992.86,-90.24 996.06,-90.26"/>
    <junction id="J11" type="dead_end" x="1002.08" y="-90.69" incLanes="" intLanes="" shape="1002.08,-90.69 1005.26,-90.31"/>
    <junction id="J12" type="dead_end" x="1012.53" y="-89.47" incLanes="" intLanes="" shape="1012.53,-89.47 1015.67,-88.83"/>
    <junction id="J13" type="dead_end" x="1020.09" y="-88.59" incLanes="" intLanes="" shape="1020.09,-88.59 1023.15,-87.64"/>
    <junction id="J15" type="zipper" x="699.02" y="1321.48" incLanes="145852821_0 145852821_1 145852821_2 145852821_3 E15_0" intLanes=":J15_0_0 :J15_0_1 :J15_0_2 :J15_0_3 :J15_4_0" shape="710.32,1316.63 697.31,1308.81 696.32,1311.46 696.24,1312.51 696.13,1313.54 695.79,1314.70 694.99,1316.09 705.45,1323.47">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="01000" foes="01000" cont="0"/>
    </junction>
    <junction id="J2" type="zipper" x="997.48" y="-15.72" incLanes="E14_0 E13_0" intLanes=":J2_0_0 :J2_1_0" shape="1010.52,-46.95 1007.47,-47.90 1007.32,-47.94 1004.19,-48.58 1002.92,-41.20 1002.30,-35.64 1001.87,-31.04 1001.13,-26.53 999.62,-21.25 996.87,-14.35 999.80,-13.06 1002.72,-20.04 1004.60,-25.30 1005.88,-29.74 1007.00,-34.23 1008.40,-39.68">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="J3" type="zipper" x="744.52" y="1241.79" incLanes="296702213_0 296702213_1" intLanes=":J3_0_0 :J3_1_0" shape="744.55,1248.27 738.97,1245.14 737.03,1248.75 735.69,1251.48 734.60,1253.74 733.41,1255.93 731.79,1258.48 729.40,1261.79 731.95,1263.72 733.27,1261.99 734.30,1260.65 735.05,1259.71 735.52,1259.16 735.70,1259.00 735.60,1259.24 738.73,1260.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J4" type="priority" x="938.00" y="521.54" incLanes="145876507_0" intLanes=":J4_0_0 :J4_0_1" shape="939.78,517.67 936.59,517.52 936.04,520.49 935.62,521.50 935.22,522.51 934.91,523.76 934.79,525.48 941.19,525.50 940.79,522.58 940.42,521.58 940.07,520.58 939.82,519.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J5" type="dead_end" x="-9.79" y="401.06" incLanes="" intLanes="" shape="-9.79,401.06 -7.93,398.45"/>
    <junction id="J6" type="dead_end" x="-7.28" y="396.83" incLanes="" intLanes="" shape="-7.28,396.83 -5.07,394.51"/>
    <junction id="J7" type="dead_end" x="-12.34" y="405.06" incLanes="" intLanes="" shape="-12.34,405.06 -10.86,402.22"/>
    <junction id="J8" type="dead_end" x="975.34" y="-88.27" incLanes="" intLanes="" shape="975.34,-88.27 978.48,-88.89"/>
    <junction id="J9" type="dead_end" x="983.89" y="-89.49" incLanes="" intLanes="" shape="983.89,-89.49 987.08,-89.71"/>
    <junction id="X0" type="dead_end" x="1687.54" y="1163.85" incLanes="" intLanes="" shape="1687.54,1163.85 1688.62,1166.86"/>
    <junction id="X1" type="dead_end" x="1688.85" y="1169.10" incLanes="" intLanes="" shape="1688.85,1169.10 1689.36,1172.26"/>
    <junction id="X2" type="dead_end" x="1690.60" y="1173.24" incLanes="" intLanes="" shape="1690.60,1173.24 1690.65,1176.44"/>

    <connection from="1050880328" to="145868725-AddedOnRampEdge" fromLane="0" toLane="0" via=":323816_0_0" dir="s" state="M"/>
    <connection from="1050880328" to="145868725-AddedOnRampEdge" fromLane="1" toLane="1" via=":323816_0_1" dir="s" state="M"/>
    <connection from="1050880328-AddedOnRampEdge" to="1050880328" fromLane="2" toLane="0" via=":1050880328-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="1050880328-AddedOnRampEdge" to="1050880328" fromLane="3" toLane="1" via=":1050880328-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="1066957350" to="145852800#1" fromLane="0" toLane="0" via=":1591849085_0_0" dir="s" state="M"/>
    <connection from="1066957350" to="145852800#1" fromLane="1" toLane="1" via=":1591849085_0_1" dir="s" state="M"/>
    <connection from="1066957350" to="145852800#1" fromLane="2" toLane="2" via=":1591849085_0_2" dir="s" state="M"/>
    <connection from="1066957350" to="145852800#1" fromLane="3" toLane="3" via=":1591849085_0_3" dir="s" state="M"/>
    <connection from="111538044" to="296702213" fromLane="0" toLane="0" via=":3005116322_0_0" dir="s" state="M"/>
    <connection from="111538044" to="296702213" fromLane="1" toLane="1" via=":3005116322_0_1" dir="s" state="M"/>
    <connection from="1317395437" to="91733514#0" fromLane="0" toLane="0" via=":322835_0_0" dir="s" state="M"/>
    <connection from="1317395437" to="91733514#0" fromLane="1" toLane="1" via=":322835_0_1" dir="s" state="M"/>
    <connection from="1317395437" to="28180422" fromLane="2" toLane="0" via=":322835_2_0" dir="L" state="M"/>
    <connection from="1317395437" to="28180422" fromLane="3" toLane="1" via=":322835_2_1" dir="L" state="M"/>
    <connection from="145852801" to="1317395437" fromLane="0" toLane="0" via=":1591847592_0_0" dir="s" state="M"/>
    <connection from="145852801" to="1317395437" fromLane="1" toLane="1" via=":1591847592_0_1" dir="s" state="M"/>
    <connection from="145852801" to="1317395437" fromLane="2" toLane="2" via=":1591847592_0_2" dir="s" state="M"/>
    <connection from="145852815" to="145852815-AddedOffRampEdge" fromLane="0" toLane="0" via=":145852815-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="145852815" to="145852815-AddedOffRampEdge" fromLane="1" toLane="1" via=":145852815-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="145852815" to="145852815-AddedOffRampEdge" fromLane="2" toLane="2" via=":145852815-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="145852815" to="145852815-AddedOffRampEdge" fromLane="2" toLane="3" via=":145852815-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="145852815" to="145852815-AddedOffRampEdge" fromLane="3" toLane="4" via=":145852815-AddedOffRampNode_0_4" dir="s" state="M"/>
    <connection from="145852815" to="145852815-AddedOffRampEdge" fromLane="3" toLane="5" via=":145852815-AddedOffRampNode_0_5" dir="s" state="M"/>
    <connection from="145852815-AddedOffRampEdge" to="1066957350" fromLane="0" toLane="0" via=":322825_0_0" dir="s" state="M"/>
    <connection from="145852815-AddedOffRampEdge" to="1066957350" fromLane="1" toLane="1" via=":322825_0_1" dir="s" state="M"/>
    <connection from="145852815-AddedOffRampEdge" to="1066957350" fromLane="2" toLane="2" via=":322825_0_2" dir="s" state="M"/>
    <connection from="145852815-AddedOffRampEdge" to="1066957350" fromLane="3" toLane="3" via=":322825_0_3" dir="s" state="M"/>
    <connection from="145852815-AddedOffRampEdge" to="145852856" fromLane="4" toLane="0" via=":322825_4_0" dir="s" state="M"/>
    <connection from="145852815-AddedOffRampEdge" to="145852856" fromLane="5" toLane="1" via=":322825_4_1" dir="s" state="M"/>
    <connection from="145852821" to="145852821.67" fromLane="0" toLane="0" via=":J15_0_0" dir="s" state="M"/>
    <connection from="145852821" to="145852821.67" fromLane="1" toLane="1" via=":J15_0_1" dir="s" state="M"/>
    <connection from="145852821" to="145852821.67" fromLane="2" toLane="2" via=":J15_0_2" dir="s" state="M"/>
    <connection from="145852821" to="145852821.67" fromLane="3" toLane="3" via=":J15_0_3" dir="s" state="Z"/>
    <connection from="145852821.67" to="145852815" fromLane="0" toLane="0" via=":1591847337_0_0" dir="s" state="M"/>
    <connection from="145852821.67" to="145852815" fromLane="1" toLane="1" via=":1591847337_0_1" dir="s" state="M"/>
    <connection from="145852821.67" to="145852815" fromLane="2" toLane="2" via=":1591847337_0_2" dir="s" state="M"/>
    <connection from="145852821.67" to="145852815" fromLane="3" toLane="3" via=":1591847337_0_3" dir="s" state="M"/>
    <connection from="145852845" to="1317395437" fromLane="0" toLane="3" via=":1591847592_3_0" dir="s" state="M"/>
    <connection from="145852863" to="145852800#1" fromLane="0" toLane="4" via=":1591849085_4_0" dir="s" state="M"/>
    <connection from="145868725-AddedOnRampEdge" to="145868725" fromLane="1" toLane="0" via=":145868725-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="145868725-AddedOnRampEdge" to="145868725" fromLane="2" toLane="1" via=":145868725-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="145868725-AddedOnRampEdge" to="145868725" fromLane="3" toLane="2" via=":145868725-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="145868728" to="145876495" fromLane="0" toLane="0" via=":1592004012_0_0" dir="s" state="M"/>
    <connection from="145868728" to="145876495" fromLane="1" toLane="1" via=":1592004012_0_1" dir="s" state="M"/>
    <connection from="145868728" to="145876496" fromLane="2" toLane="0" via=":1592004012_2_0" dir="L" state="M"/>
    <connection from="145868734" to="145868725-AddedOnRampEdge" fromLane="0" toLane="2" via=":323816_2_0" dir="s" state="M"/>
    <connection from="145868734" to="145868725-AddedOnRampEdge" fromLane="1" toLane="3" via=":323816_2_1" dir="s" state="M"/>
    <connection from="145876495" to="3993176-AddedOnRampEdge" fromLane="0" toLane="0" via=":3005116315_0_0" dir="s" state="M"/>
    <connection from="145876495" to="3993176-AddedOnRampEdge" fromLane="1" toLane="1" via=":3005116315_0_1" dir="s" state="M"/>
    <connection from="145876496" to="611356040" fromLane="0" toLane="0" via=":5788394993_0_0" dir="s" state="M"/>
    <connection from="145876496" to="611356040" fromLane="0" toLane="1" via=":5788394993_0_1" dir="s" state="M"/>
    <connection from="145876499" to="158470844#1-AddedOnRampEdge" fromLane="0" toLane="2" via=":3005116317_3_0" dir="s" state="Z"/>
    <connection from="145876501" to="146417974#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":298553553_0_0" dir="s" state="M"/>
    <connection from="145876504" to="1050880328-AddedOnRampEdge" fromLane="0" toLane="2" via=":323814_0_0" dir="s" state="M"/>
    <connection from="145876504" to="1050880328-AddedOnRampEdge" fromLane="1" toLane="3" via=":323814_0_1" dir="s" state="M"/>
    <connection from="145876507" to="145876507.29" fromLane="0" toLane="0" via=":J4_0_0" dir="s" state="M"/>
    <connection from="145876507" to="145876507.29" fromLane="0" toLane="1" via=":J4_0_1" dir="s" state="M"/>
    <connection from="145876507-AddedOffRampEdge" to="145876504" fromLane="0" toLane="0" via=":20922412_0_0" dir="s" state="M"/>
    <connection from="145876507-AddedOffRampEdge" to="145876504" fromLane="1" toLane="1" via=":20922412_0_1" dir="s" state="M"/>
    <connection from="145876507-AddedOffRampEdge" to="166118952" fromLane="2" toLane="0" via=":20922412_2_0" dir="s" state="M"/>
    <connection from="145876507-AddedOffRampEdge" to="166118952" fromLane="3" toLane="1" via=":20922412_2_1" dir="s" state="M"/>
    <connection from="145876507.29" to="145876507-AddedOffRampEdge" fromLane="0" toLane="0" via=":145876507-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="145876507.29" to="145876507-AddedOffRampEdge" fromLane="0" toLane="1" via=":145876507-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="145876507.29" to="145876507-AddedOffRampEdge" fromLane="1" toLane="2" via=":145876507-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="145876507.29" to="145876507-AddedOffRampEdge" fromLane="1" toLane="3" via=":145876507-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="146417963" to="146417963-AddedOffRampEdge" fromLane="0" toLane="0" via=":146417963-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="146417963" to="146417963-AddedOffRampEdge" fromLane="1" toLane="1" via=":146417963-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="146417963" to="146417963-AddedOffRampEdge" fromLane="2" toLane="2" via=":146417963-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="146417963-AddedOffRampEdge" to="158470844#0" fromLane="0" toLane="0" via=":1592003797_0_0" dir="s" state="M"/>
    <connection from="146417963-AddedOffRampEdge" to="158470844#0" fromLane="1" toLane="1" via=":1592003797_0_1" dir="s" state="M"/>
    <connection from="146417963-AddedOffRampEdge" to="158470844#0" fromLane="2" toLane="2" via=":1592003797_0_2" dir="s" state="M"/>
    <connection from="146417963-AddedOffRampEdge" to="145876507" fromLane="2" toLane="0" via=":1592003797_3_0" dir="s" state="M"/>
    <connection from="146417967" to="146417970" fromLane="0" toLane="0" via=":1596923580_0_0" dir="s" state="M"/>
    <connection from="146417974#1" to="146417970" fromLane="0" toLane="1" via=":1596923580_1_0" dir="s" state="M"/>
    <connection from="146417974#1-AddedOnRampEdge" to="146417974#1" fromLane="1" toLane="0" via=":146417974#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="158470844#0" to="158470844#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":3005116317_0_0" dir="s" state="M"/>
    <connection from="158470844#0" to="158470844#1-AddedOnRampEdge" fromLane="1" toLane="1" via=":3005116317_0_1" dir="s" state="M"/>
    <connection from="158470844#0" to="158470844#1-AddedOnRampEdge" fromLane="2" toLane="2" via=":3005116317_0_2" dir="s" state="Z"/>
    <connection from="158470844#1" to="145852821" fromLane="0" toLane="0" via=":1591847283_0_0" dir="s" state="M"/>
    <connection from="158470844#1" to="145852821" fromLane="1" toLane="1" via=":1591847283_0_1" dir="s" state="M"/>
    <connection from="158470844#1" to="145852821" fromLane="2" toLane="2" via=":1591847283_0_2" dir="s" state="M"/>
    <connection from="158470844#1-AddedOnRampEdge" to="158470844#1" fromLane="0" toLane="0" via=":158470844#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="158470844#1-AddedOnRampEdge" to="158470844#1" fromLane="1" toLane="1" via=":158470844#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="158470844#1-AddedOnRampEdge" to="158470844#1" fromLane="2" toLane="2" via=":158470844#1-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="166118925" to="3993176-AddedOnRampEdge" fromLane="0" toLane="2" via=":3005116315_2_0" dir="s" state="M"/>
    <connection from="166118925" to="3993176-AddedOnRampEdge" fromLane="1" toLane="3" via=":3005116315_2_1" dir="s" state="M"/>
    <connection from="166118952" to="230600243-AddedOnRampEdge" fromLane="0" toLane="3" via=":1592003809_3_0" dir="s" state="M"/>
    <connection from="166118952" to="230600243-AddedOnRampEdge" fromLane="1" toLane="4" via=":1592003809_3_1" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="0" toLane="0" via=":230600243-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="1" toLane="1" via=":230600243-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="2" toLane="2" via=":230600243-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="3" toLane="3" via=":230600243-AddedOnRampNode_0_3" dir="s" state="m"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="4" toLane="3" via=":230600243-AddedOnRampNode_0_4" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="0" toLane="0" via=":28180422-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="0" toLane="1" via=":28180422-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="1" toLane="2" via=":28180422-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="1" toLane="3" via=":28180422-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="28180422-AddedOffRampEdge" to="166118925" fromLane="0" toLane="0" via=":1591971755_0_0" dir="s" state="M"/>
    <connection from="28180422-AddedOffRampEdge" to="166118925" fromLane="1" toLane="1" via=":1591971755_0_1" dir="s" state="M"/>
    <connection from="28180422-AddedOffRampEdge" to="145868734" fromLane="2" toLane="0" via=":1591971755_2_0" dir="s" state="M"/>
    <connection from="28180422-AddedOffRampEdge" to="145868734" fromLane="3" toLane="1" via=":1591971755_2_1" dir="s" state="M"/>
    <connection from="296694121" to="1050880328-AddedOnRampEdge" fromLane="0" toLane="0" via=":323814_2_0" dir="s" state="M"/>
    <connection from="296694121" to="1050880328-AddedOnRampEdge" fromLane="1" toLane="1" via=":323814_2_1" dir="s" state="M"/>
    <connection from="296702213" to="296702213.417" fromLane="0" toLane="0" via=":J3_0_0" dir="R" state="M"/>
    <connection from="296702213" to="E15" fromLane="1" toLane="0" via=":J3_1_0" dir="s" state="M"/>
    <connection from="296702213.417" to="145852821" fromLane="0" toLane="3" via=":1591847283_3_0" dir="s" state="M"/>
    <connection from="296702218" to="146417974#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":298553553_1_0" dir="s" state="M"/>
    <connection from="3993176" to="230600243-AddedOnRampEdge" fromLane="0" toLane="0" via=":1592003809_0_0" dir="s" state="M"/>
    <connection from="3993176" to="230600243-AddedOnRampEdge" fromLane="1" toLane="1" via=":1592003809_0_1" dir="s" state="M"/>
    <connection from="3993176" to="230600243-AddedOnRampEdge" fromLane="2" toLane="2" via=":1592003809_0_2" dir="s" state="M"/>
    <connection from="3993176-AddedOnRampEdge" to="3993176" fromLane="1" toLane="0" via=":3993176-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="3993176-AddedOnRampEdge" to="3993176" fromLane="2" toLane="1" via=":3993176-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="3993176-AddedOnRampEdge" to="3993176" fromLane="3" toLane="2" via=":3993176-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="4448204" to="4448204-AddedOffRampEdge" fromLane="0" toLane="0" via=":4448204-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="4448204" to="4448204-AddedOffRampEdge" fromLane="0" toLane="1" via=":4448204-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="4448204" to="4448204-AddedOffRampEdge" fromLane="1" toLane="2" via=":4448204-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="4448204-AddedOffRampEdge" to="296694121" fromLane="0" toLane="0" via=":1270490932_0_0" dir="s" state="M"/>
    <connection from="4448204-AddedOffRampEdge" to="296694121" fromLane="1" toLane="1" via=":1270490932_0_1" dir="s" state="M"/>
    <connection from="4448204-AddedOffRampEdge" to="296702218" fromLane="2" toLane="0" via=":1270490932_2_0" dir="s" state="M"/>
    <connection from="46372495" to="4448204" fromLane="0" toLane="0" via=":323804_0_0" dir="s" state="M"/>
    <connection from="46372495" to="4448204" fromLane="1" toLane="1" via=":323804_0_1" dir="s" state="M"/>
    <connection from="46372495" to="111538044" fromLane="2" toLane="0" via=":323804_2_0" dir="s" state="M"/>
    <connection from="46372495" to="111538044" fromLane="3" toLane="1" via=":323804_2_1" dir="s" state="M"/>
    <connection from="611356040" to="145876499" fromLane="0" toLane="0" via=":1592003993_0_0" dir="s" state="M"/>
    <connection from="611356040" to="145876501" fromLane="1" toLane="0" via=":1592003993_1_0" dir="L" state="M"/>
    <connection from="91733514#0" to="91733514#0-AddedOffRampEdge" fromLane="0" toLane="0" via=":91733514#0-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="91733514#0" to="91733514#0-AddedOffRampEdge" fromLane="0" toLane="1" via=":91733514#0-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="91733514#0" to="91733514#0-AddedOffRampEdge" fromLane="1" toLane="2" via=":91733514#0-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="91733514#0-AddedOffRampEdge" to="91733514#1" fromLane="0" toLane="0" via=":20938580_0_0" dir="s" state="M"/>
    <connection from="91733514#0-AddedOffRampEdge" to="91733514#1" fromLane="1" toLane="1" via=":20938580_0_1" dir="s" state="M"/>
    <connection from="91733514#0-AddedOffRampEdge" to="146417967" fromLane="2" toLane="0" via=":20938580_2_0" dir="s" state="M"/>
    <connection from="E0" to="146417963" fromLane="0" toLane="1" via=":1596923514_1_0" dir="s" state="M"/>
    <connection from="E1" to="146417963" fromLane="0" toLane="2" via=":1596923514_2_0" dir="s" state="M"/>
    <connection from="E10" to="E1" fromLane="0" toLane="0" via=":J1_0_0" dir="r" state="Z"/>
    <connection from="E11" to="E0" fromLane="0" toLane="0" via=":J0_1_0" dir="s" state="Z"/>
    <connection from="E12" to="E0" fromLane="0" toLane="0" via=":J0_0_0" dir="s" state="Z"/>
    <connection from="E13" to="E2" fromLane="0" toLane="0" via=":J2_1_0" dir="s" state="Z"/>
    <connection from="E14" to="E2" fromLane="0" toLane="0" via=":J2_0_0" dir="s" state="Z"/>
    <connection from="E15" to="145852821.67" fromLane="0" toLane="3" via=":J15_4_0" dir="s" state="Z"/>
    <connection from="E2" to="146417963" fromLane="0" toLane="0" via=":1596923514_0_0" dir="s" state="M"/>
    <connection from="E3" to="145868728" fromLane="0" toLane="2" via=":309760545_2_0" dir="s" state="M"/>
    <connection from="E4" to="145868728" fromLane="0" toLane="1" via=":309760545_1_0" dir="s" state="M"/>
    <connection from="E5" to="145868728" fromLane="0" toLane="0" via=":309760545_0_0" dir="s" state="M"/>
    <connection from="E6" to="46372495" fromLane="0" toLane="1" via=":309783959_1_0" dir="s" state="M"/>
    <connection from="E6" to="46372495" fromLane="0" toLane="2" via=":309783959_1_1" dir="s" state="M"/>
    <connection from="E7" to="46372495" fromLane="0" toLane="0" via=":309783959_0_0" dir="s" state="M"/>
    <connection from="E8" to="46372495" fromLane="0" toLane="3" via=":309783959_3_0" dir="s" state="M"/>
    <connection from="E9" to="E1" fromLane="0" toLane="0" via=":J1_1_0" dir="r" state="Z"/>

    <connection from=":1050880328-AddedOnRampNode_0" to="1050880328" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050880328-AddedOnRampNode_0" to="1050880328" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1270490932_0" to="296694121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270490932_0" to="296694121" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1270490932_2" to="296702218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145852815-AddedOffRampNode_0" to="145852815-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145852815-AddedOffRampNode_0" to="145852815-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":145852815-AddedOffRampNode_0" to="145852815-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":145852815-AddedOffRampNode_0" to="145852815-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":145852815-AddedOffRampNode_0" to="145852815-AddedOffRampEdge" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":145852815-AddedOffRampNode_0" to="145852815-AddedOffRampEdge" fromLane="5" toLane="5" dir="s" state="M"/>
    <connection from=":145868725-AddedOnRampNode_0" to="145868725" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145868725-AddedOnRampNode_0" to="145868725" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":145868725-AddedOnRampNode_0" to="145868725" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":145876507-AddedOffRampNode_0" to="145876507-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145876507-AddedOffRampNode_0" to="145876507-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":145876507-AddedOffRampNode_0" to="145876507-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":145876507-AddedOffRampNode_0" to="145876507-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":146417963-AddedOffRampNode_0" to="146417963-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":146417963-AddedOffRampNode_0" to="146417963-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":146417963-AddedOffRampNode_0" to="146417963-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":146417974#1-AddedOnRampNode_0" to="146417974#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":158470844#1-AddedOnRampNode_0" to="158470844#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":158470844#1-AddedOnRampNode_0" to="158470844#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":158470844#1-AddedOnRampNode_0" to="158470844#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1591847283_0" to="145852821" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591847283_0" to="145852821" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1591847283_0" to="145852821" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1591847283_3" to="145852821" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":1591847337_0" to="145852815" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591847337_0" to="145852815" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1591847337_0" to="145852815" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1591847337_0" to="145852815" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1591847592_0" to="1317395437" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591847592_0" to="1317395437" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1591847592_0" to="1317395437" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1591847592_3" to="1317395437" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":1591849085_0" to="145852800#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591849085_0" to="145852800#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1591849085_0" to="145852800#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1591849085_0" to="145852800#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1591849085_4" to="145852800#1" fromLane="0" toLane="4" dir="s" state="M"/>
    <connection from=":1591971755_0" to="166118925" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591971755_0" to="166118925" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1591971755_2" to="145868734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591971755_2" to="145868734" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1592003797_0" to="158470844#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592003797_0" to="158470844#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1592003797_0" to="158470844#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1592003797_3" to="145876507" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592003809_0" to="230600243-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592003809_0" to="230600243-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1592003809_0" to="230600243-AddedOnRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1592003809_3" to="230600243-AddedOnRampEdge" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":1592003809_3" to="230600243-AddedOnRampEdge" fromLane="1" toLane="4" dir="s" state="M"/>
    <connection from=":1592003993_0" to="145876499" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592003993_1" to="145876501" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1592004012_0" to="145876495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592004012_0" to="145876495" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1592004012_2" to="145876496" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1596923514_0" to="146417963" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1596923514_1" to="146417963" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1596923514_2" to="146417963" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1596923580_0" to="146417970" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1596923580_1" to="146417970" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":20922412_0" to="145876504" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20922412_0" to="145876504" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20922412_2" to="166118952" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20922412_2" to="166118952" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20938580_0" to="91733514#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20938580_0" to="91733514#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20938580_2" to="146417967" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="4" toLane="3" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":298553553_0" to="146417974#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":298553553_1" to="146417974#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3005116315_0" to="3993176-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3005116315_0" to="3993176-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3005116315_2" to="3993176-AddedOnRampEdge" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":3005116315_2" to="3993176-AddedOnRampEdge" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":3005116317_0" to="158470844#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3005116317_0" to="158470844#1-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3005116317_0" to="158470844#1-AddedOnRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":3005116317_3" to="158470844#1-AddedOnRampEdge" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":3005116322_0" to="296702213" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3005116322_0" to="296702213" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":309760545_0" to="145868728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309760545_1" to="145868728" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":309760545_2" to="145868728" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":309783959_0" to="46372495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309783959_1" to="46372495" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":309783959_1" to="46372495" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":309783959_3" to="46372495" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":322825_0" to="1066957350" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322825_0" to="1066957350" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":322825_0" to="1066957350" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":322825_0" to="1066957350" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":322825_4" to="145852856" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322825_4" to="145852856" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":322835_0" to="91733514#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322835_0" to="91733514#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":322835_2" to="28180422" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":322835_2" to="28180422" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":323804_0" to="4448204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":323804_0" to="4448204" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":323804_2" to="111538044" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":323804_2" to="111538044" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":323814_0" to="1050880328-AddedOnRampEdge" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":323814_0" to="1050880328-AddedOnRampEdge" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":323814_2" to="1050880328-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":323814_2" to="1050880328-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":323816_0" to="145868725-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":323816_0" to="145868725-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":323816_2" to="145868725-AddedOnRampEdge" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":323816_2" to="145868725-AddedOnRampEdge" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":3993176-AddedOnRampNode_0" to="3993176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3993176-AddedOnRampNode_0" to="3993176" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3993176-AddedOnRampNode_0" to="3993176" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":4448204-AddedOffRampNode_0" to="4448204-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4448204-AddedOffRampNode_0" to="4448204-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4448204-AddedOffRampNode_0" to="4448204-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":5788394993_0" to="611356040" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5788394993_0" to="611356040" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":91733514#0-AddedOffRampNode_0" to="91733514#0-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91733514#0-AddedOffRampNode_0" to="91733514#0-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":91733514#0-AddedOffRampNode_0" to="91733514#0-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J0_0" to="E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1" to="E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0" to="E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J15_0" to="145852821.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J15_0" to="145852821.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J15_0" to="145852821.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J15_0" to="145852821.67" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":J15_4" to="145852821.67" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":J2_0" to="E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1" to="E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0" to="296702213.417" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":J3_1" to="E15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0" to="145876507.29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0" to="145876507.29" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
