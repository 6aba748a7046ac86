<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T13:28:24.037419+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="converted.net.xml"/>
    </input>

    <output>
        <output-file value="uk_eccles_m602_m60_r2.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.explicit value="1317395437,28180422,28180422-AddedOffRampEdge,166118925,3993176-AddedOnRampEdge,3993176,230600243-AddedOnRampEdge,230600243,E4,145868728,145876495"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-540444.83,-5925688.00" convBoundary="12.34,476.69,1701.19,2066.13" origBoundary="-2.390327,53.479357,-2.365135,53.501872" projParameter="+proj=utm +zone=30 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1591971755_0" function="internal">
        <lane id=":1591971755_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="7.65" shape="873.50,1244.10 875.45,1242.85 876.81,1242.02 878.20,1241.26 880.27,1240.20"/>
        <lane id=":1591971755_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="7.65" shape="875.25,1246.79 877.11,1245.58 878.42,1244.79 879.75,1244.07 881.73,1243.05"/>
    </edge>
    <edge id=":1592003809_0" function="internal">
        <lane id=":1592003809_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.78" shape="213.77,608.12 206.73,604.22"/>
        <lane id=":1592003809_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.78" shape="215.20,605.26 208.39,601.49"/>
        <lane id=":1592003809_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.78" shape="216.64,602.40 210.06,598.75"/>
    </edge>
    <edge id=":1592004012_0" function="internal">
        <lane id=":1592004012_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.15" shape="1238.66,1190.28 1236.75,1189.22 1235.46,1188.45 1234.23,1187.60 1232.47,1186.29"/>
        <lane id=":1592004012_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="7.15" shape="1240.20,1187.48 1238.40,1186.48 1237.19,1185.75 1236.03,1184.95 1234.38,1183.73"/>
    </edge>
    <edge id=":230600243-AddedOnRampNode_0" function="internal">
        <lane id=":230600243-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.71" shape="130.38,554.21 128.01,553.34 126.13,553.43 124.26,553.50 121.92,552.59"/>
        <lane id=":230600243-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.71" shape="132.03,551.47 129.68,550.61 127.81,550.70 125.95,550.78 123.62,549.88"/>
        <lane id=":230600243-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.71" shape="133.68,548.73 131.34,547.88 129.48,547.97 127.63,548.06 125.31,547.17"/>
        <lane id=":230600243-AddedOnRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.71" shape="135.33,545.99 133.01,545.15 131.16,545.25 129.32,545.33 127.01,544.46"/>
    </edge>
    <edge id=":28180422-AddedOffRampNode_0" function="internal">
        <lane id=":28180422-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="803.35,1321.25 805.18,1316.86 805.36,1313.39 805.57,1309.93 807.47,1305.58"/>
        <lane id=":28180422-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="803.35,1321.25 805.54,1317.21 806.71,1314.26 807.89,1311.32 810.16,1307.32"/>
        <lane id=":28180422-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="803.35,1321.25 805.96,1317.49 808.05,1315.13 810.16,1312.78 812.84,1309.06"/>
        <lane id=":28180422-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="15.72" shape="806.07,1322.94 808.67,1319.19 810.75,1316.84 812.86,1314.50 815.53,1310.80"/>
    </edge>
    <edge id=":3005116315_0" function="internal">
        <lane id=":3005116315_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.06" shape="517.69,778.90 514.97,777.40"/>
        <lane id=":3005116315_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.06" shape="519.16,776.06 516.53,774.61"/>
    </edge>
    <edge id=":3005116315_2" function="internal">
        <lane id=":3005116315_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.43" shape="519.92,774.61 519.21,773.97 519.00,773.23 518.78,772.49 518.09,771.81"/>
        <lane id=":3005116315_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.43" shape="521.40,771.78 520.71,771.14 520.51,770.41 520.32,769.68 519.65,769.02"/>
    </edge>
    <edge id=":309760545_0" function="internal">
        <lane id=":309760545_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.64" length="7.97" shape="1676.68,1265.33 1674.43,1265.94 1673.01,1266.75 1671.60,1267.61 1669.38,1268.38"/>
    </edge>
    <edge id=":322835_0" function="internal">
        <lane id=":322835_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="7.10" shape="739.68,1400.52 740.81,1398.64 741.54,1397.32 742.36,1396.07 743.77,1394.41"/>
        <lane id=":322835_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.82" length="7.10" shape="742.37,1402.26 743.41,1400.52 744.08,1399.29 744.82,1398.12 746.12,1396.58"/>
    </edge>
    <edge id=":3993176-AddedOnRampNode_0" function="internal">
        <lane id=":3993176-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="433.98,728.51 427.00,724.61"/>
        <lane id=":3993176-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="435.54,725.71 428.56,721.82"/>
        <lane id=":3993176-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="8.00" shape="437.10,722.92 430.12,719.02"/>
    </edge>

    <edge id="1317395437" from="1591847592" to="322835" priority="14" type="highway.motorway" spreadType="center" shape="379.62,2065.48 383.23,2038.84 387.31,2015.23 392.38,1988.75 398.99,1959.14 407.13,1930.37 414.36,1906.13 424.54,1877.10 433.64,1852.60 445.37,1825.85 461.50,1791.79 480.33,1755.91 494.25,1731.75 508.43,1709.18 529.91,1677.27 549.99,1649.58 577.78,1613.33 616.14,1566.05 651.86,1521.22 670.81,1496.45 685.80,1476.16 702.82,1452.68 717.13,1432.40 738.34,1399.65">
        <lane id="1317395437_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="768.00" acceleration="1" shape="374.86,2064.84 378.49,2038.11 382.59,2014.37 387.68,1987.78 394.33,1957.96 402.52,1929.03 409.79,1904.65 420.03,1875.47 429.19,1850.80 441.00,1823.86 457.20,1789.65 476.12,1753.60 490.14,1729.27 504.41,1706.56 525.97,1674.52 546.14,1646.71 574.01,1610.36 612.40,1563.04 648.08,1518.27 666.97,1493.57 681.93,1473.33 698.92,1449.89 713.15,1429.71 734.31,1397.04"/>
        <lane id="1317395437_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="768.00" acceleration="1" shape="378.03,2065.27 381.65,2038.60 385.74,2014.94 390.81,1988.43 397.44,1958.75 405.59,1929.92 412.84,1905.64 423.04,1876.56 432.16,1852.00 443.91,1825.19 460.07,1791.08 478.93,1755.14 492.88,1730.92 507.09,1708.31 528.60,1676.35 548.71,1648.62 576.52,1612.34 614.89,1565.05 650.60,1520.24 669.53,1495.49 684.51,1475.22 701.52,1451.75 715.80,1431.50 737.00,1398.78"/>
        <lane id="1317395437_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="768.00" acceleration="1" shape="381.20,2065.70 384.81,2039.08 388.88,2015.52 393.95,1989.07 400.54,1959.53 408.67,1930.82 415.88,1906.62 426.04,1877.64 435.12,1853.20 446.83,1826.51 462.93,1792.50 481.73,1756.68 495.62,1732.58 509.77,1710.05 531.22,1678.19 551.27,1650.54 579.04,1614.32 617.39,1567.05 653.12,1522.20 672.09,1497.41 687.09,1477.10 704.12,1453.61 718.46,1433.30 739.68,1400.52"/>
        <lane id="1317395437_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="768.00" shape="384.38,2066.13 387.97,2039.57 392.03,2016.09 397.08,1989.72 403.65,1960.32 411.74,1931.71 418.93,1907.61 429.05,1878.73 438.09,1854.40 449.74,1827.84 465.80,1793.93 484.54,1758.22 498.36,1734.23 512.45,1711.80 533.85,1680.02 553.84,1652.45 581.55,1616.30 619.88,1569.06 655.64,1524.17 674.65,1499.33 689.67,1478.99 706.72,1455.47 721.11,1435.09 742.37,1402.26"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="145868728" from="309760545" to="1592004012" priority="14" type="highway.motorway" spreadType="center" shape="1673.21,1267.49 1647.19,1273.53 1620.18,1278.03 1594.75,1281.35 1568.82,1283.04 1542.75,1283.30 1517.76,1282.40 1489.95,1279.90 1462.62,1276.35 1439.11,1272.07 1410.57,1265.40 1393.15,1260.35 1373.23,1253.45 1367.67,1251.21 1331.65,1235.34 1314.01,1227.51 1291.73,1215.75 1237.11,1185.78">
        <lane id="145868728_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="449.40" shape="1670.10,1271.50 1647.82,1276.67 1620.65,1281.20 1595.06,1284.54 1568.94,1286.24 1542.71,1286.50 1517.56,1285.59 1489.60,1283.08 1462.13,1279.51 1438.46,1275.20 1409.76,1268.50 1392.18,1263.40 1372.11,1256.45 1366.43,1254.16 1330.36,1238.27 1312.61,1230.39 1290.21,1218.57 1238.66,1190.28"/>
        <lane id="145868728_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="449.40" shape="1669.38,1268.38 1647.19,1273.53 1620.18,1278.03 1594.75,1281.35 1568.82,1283.04 1542.75,1283.30 1517.76,1282.40 1489.95,1279.90 1462.62,1276.35 1439.11,1272.07 1410.57,1265.40 1393.15,1260.35 1373.23,1253.45 1367.67,1251.21 1331.65,1235.34 1314.01,1227.51 1291.73,1215.75 1240.20,1187.48"/>
        <lane id="145868728_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="449.40" shape="1668.65,1265.26 1646.56,1270.39 1619.71,1274.86 1594.44,1278.16 1568.70,1279.84 1542.79,1280.10 1517.96,1279.21 1490.30,1276.72 1463.11,1273.19 1439.76,1268.94 1411.38,1262.30 1394.12,1257.30 1374.35,1250.45 1368.91,1248.26 1332.94,1232.41 1315.41,1224.63 1293.25,1212.93 1241.74,1184.67"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="145876495" from="1592004012" to="3005116315" priority="14" type="highway.motorway" spreadType="center" shape="1236.34,1187.18 1215.89,1171.96 1169.51,1145.63 1074.47,1091.60 1035.73,1069.36 967.58,1031.10 929.20,1008.74 880.71,981.30 834.77,955.61 782.97,926.07 691.69,874.21 675.02,864.93 625.52,836.49 517.02,776.71">
        <lane id="145876495_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="823.17" shape="1232.47,1186.29 1215.01,1173.30 1168.72,1147.02 1073.68,1092.99 1034.94,1070.75 966.79,1032.49 928.40,1010.13 879.93,982.69 833.98,957.00 782.18,927.46 690.91,875.60 674.23,866.32 624.74,837.88 517.69,778.90"/>
        <lane id="145876495_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="823.17" shape="1234.38,1183.73 1216.77,1170.62 1170.30,1144.24 1075.26,1090.21 1036.52,1067.97 968.37,1029.71 930.00,1007.35 881.49,979.91 835.56,954.22 783.76,924.68 692.47,872.82 675.81,863.54 626.30,835.10 519.16,776.06"/>
        <param key="ref" value="M602"/>
    </edge>
    <edge id="166118925" from="1591971755" to="3005116315" priority="9" type="highway.motorway_link" spreadType="center" shape="877.52,1243.41 922.47,1220.33 957.86,1198.15 988.35,1178.55 1013.96,1161.18 1022.58,1153.15 1030.79,1144.83 1038.86,1135.67 1046.66,1125.25 1051.51,1116.20 1055.80,1107.13 1064.98,1083.29 1067.47,1075.72 1068.71,1069.80 1070.26,1062.39 1071.12,1055.08 1071.62,1042.91 1071.30,1034.51 1070.59,1025.10 1069.47,1016.88 1067.57,1007.17 1065.75,1000.04 1064.64,992.82 1060.03,981.42 1055.41,971.62 1052.16,965.93 1050.63,963.26 1044.97,953.65 1034.47,940.73 1028.58,934.19 1021.56,927.82 1012.08,920.23 1004.06,914.76 997.03,910.05 989.44,905.97 981.48,902.31 976.06,900.21 969.64,898.04 962.76,896.16 955.61,894.41 948.77,893.16 942.40,892.32 936.08,891.77 927.61,891.40 915.04,891.45 881.77,893.99 866.99,895.34 853.97,896.45 839.24,897.32 824.87,897.63 812.63,897.40 800.66,896.44 783.76,894.15 758.81,889.19 739.49,881.54 723.25,875.49 694.43,861.39 675.57,852.35 637.47,834.10 630.22,830.24 519.36,772.52">
        <lane id="166118925_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="958.57" shape="880.27,1240.20 921.68,1218.94 957.00,1196.80 987.47,1177.21 1012.96,1159.93 1021.46,1152.00 1029.62,1143.74 1037.62,1134.66 1045.31,1124.39 1050.08,1115.48 1054.33,1106.50 1063.47,1082.75 1065.92,1075.30 1067.14,1069.47 1068.68,1062.13 1069.52,1054.95 1070.02,1042.91 1069.70,1034.60 1069.00,1025.27 1067.89,1017.14 1066.01,1007.52 1064.18,1000.36 1063.09,993.25 1058.56,982.06 1053.99,972.36 1050.77,966.72 1049.25,964.06 1043.65,954.57 1033.25,941.77 1027.45,935.32 1020.52,929.04 1011.13,921.52 1003.16,916.09 996.20,911.42 988.73,907.40 980.86,903.78 975.51,901.71 969.17,899.57 962.36,897.71 955.28,895.98 948.52,894.74 942.23,893.91 935.98,893.37 927.58,893.00 915.10,893.05 881.90,895.58 867.13,896.93 854.09,898.05 839.30,898.92 824.87,899.23 812.55,899.00 800.49,898.03 783.50,895.73 758.36,890.73 738.92,883.03 722.62,876.96 693.73,862.83 674.88,853.79 636.75,835.53 629.47,831.66 519.92,774.61"/>
        <lane id="166118925_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="958.57" shape="881.73,1243.05 923.26,1221.72 958.72,1199.50 989.23,1179.89 1014.96,1162.43 1023.70,1154.30 1031.96,1145.92 1040.10,1136.68 1048.01,1126.11 1052.94,1116.92 1057.27,1107.76 1066.49,1083.83 1069.02,1076.14 1070.28,1070.13 1071.84,1062.65 1072.72,1055.21 1073.22,1042.91 1072.90,1034.42 1072.18,1024.93 1071.05,1016.62 1069.13,1006.82 1067.32,999.72 1066.19,992.39 1061.50,980.78 1056.83,970.88 1053.55,965.14 1052.01,962.46 1046.29,952.73 1035.69,939.69 1029.71,933.06 1022.60,926.60 1013.03,918.94 1004.96,913.43 997.86,908.68 990.15,904.54 982.10,900.84 976.61,898.71 970.11,896.51 963.16,894.61 955.94,892.84 949.02,891.58 942.57,890.73 936.18,890.17 927.64,889.80 914.98,889.85 881.64,892.40 866.85,893.75 853.85,894.85 839.18,895.72 824.87,896.03 812.71,895.80 800.83,894.85 784.02,892.57 759.26,887.65 740.06,880.05 723.88,874.02 695.13,859.95 676.26,850.91 638.19,832.67 630.97,828.82 521.40,771.78"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="230600243" from="230600243-AddedOnRampNode" to="1698661261" priority="14" type="highway.motorway" spreadType="center" shape="127.88,550.66 62.15,509.55 41.66,497.08 12.34,476.69">
        <lane id="230600243_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="121.92,552.59 59.63,513.64 39.04,501.10 9.60,480.63"/>
        <lane id="230600243_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="123.62,549.88 61.31,510.91 40.79,498.42 11.43,478.00"/>
        <lane id="230600243_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="125.31,547.17 62.99,508.19 42.53,495.74 13.25,475.38"/>
        <lane id="230600243_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="133.20" shape="127.01,544.46 64.67,505.46 44.28,493.06 15.08,472.75"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="230600243-AddedOnRampEdge" from="1592003809" to="230600243-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="213.33,600.75 181.58,581.36 128.59,549.40">
        <lane id="230600243-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="91.24" acceleration="1" shape="206.73,604.22 178.26,586.83 128.72,556.95"/>
        <lane id="230600243-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="91.24" acceleration="1" shape="208.39,601.49 179.92,584.10 130.38,554.21"/>
        <lane id="230600243-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="91.24" acceleration="1" shape="210.06,598.75 181.58,581.36 132.03,551.47"/>
        <lane id="230600243-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="91.24" shape="211.73,596.02 183.24,578.62 133.68,548.73"/>
        <lane id="230600243-AddedOnRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="91.24" shape="213.40,593.29 184.90,575.89 135.33,545.99"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="28180422" from="322835" to="28180422-AddedOffRampNode" priority="9" type="highway.motorway_link" spreadType="center" shape="745.59,1394.79 783.14,1353.96 789.53,1345.83 795.23,1337.38 800.80,1328.40">
        <lane id="28180422_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="94.94" shape="743.77,1394.41 781.92,1352.92 788.24,1344.89 793.89,1336.51 803.35,1321.25"/>
        <lane id="28180422_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="94.94" shape="746.12,1396.58 784.36,1355.00 790.82,1346.77 796.57,1338.25 806.07,1322.94"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="28180422-AddedOffRampEdge" from="28180422-AddedOffRampNode" to="1591971755" priority="9" type="highway.motorway_link" spreadType="center" shape="811.50,1308.19 815.15,1302.55 821.16,1294.69 827.54,1286.52 835.28,1278.33 844.78,1270.03 859.55,1258.87 879.26,1246.09">
        <lane id="28180422-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="89.12" shape="807.47,1305.58 811.22,1299.78 817.36,1291.75 823.90,1283.39 831.95,1274.87 841.75,1266.30 856.79,1254.94 873.50,1244.10"/>
        <lane id="28180422-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="89.12" shape="810.16,1307.32 813.84,1301.63 819.89,1293.71 826.33,1285.48 834.17,1277.18 843.77,1268.79 858.63,1257.56 875.25,1246.79"/>
        <lane id="28180422-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="89.12" shape="812.84,1309.06 816.46,1303.47 822.43,1295.67 828.75,1287.56 836.39,1279.48 845.79,1271.27 860.47,1260.18 876.99,1249.47"/>
        <lane id="28180422-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.35" length="89.12" shape="815.53,1310.80 819.08,1305.32 824.96,1297.63 831.18,1289.65 838.61,1281.79 847.81,1273.76 862.31,1262.80 878.73,1252.16"/>
        <param key="ref" value="M60"/>
    </edge>
    <edge id="3993176" from="3993176-AddedOnRampNode" to="1592003809" priority="14" type="highway.motorway" spreadType="center" shape="432.05,723.77 261.19,628.34 211.66,603.48">
        <lane id="3993176_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="243.16" shape="427.00,724.61 259.69,631.17 213.77,608.12"/>
        <lane id="3993176_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="243.16" shape="428.56,721.82 261.19,628.34 215.20,605.26"/>
        <lane id="3993176_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="243.16" shape="430.12,719.02 262.69,625.51 216.64,602.40"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="3993176-AddedOnRampEdge" from="3005116315" to="3993176-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="518.58,773.92 431.27,725.16">
        <lane id="3993176-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" acceleration="1" shape="514.97,777.40 432.42,731.30"/>
        <lane id="3993176-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" acceleration="1" shape="516.53,774.61 433.98,728.51"/>
        <lane id="3993176-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" shape="518.09,771.81 435.54,725.71"/>
        <lane id="3993176-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="94.55" shape="519.65,769.02 437.10,722.92"/>
        <param key="ref" value="M62"/>
    </edge>
    <edge id="E4" from="X1" to="309760545" priority="-1">
        <lane id="E4_0" index="0" speed="32.00" length="25.08" shape="1701.44,1261.37 1676.68,1265.33"/>
    </edge>

    <junction id="1591847592" type="dead_end" x="384.38" y="2066.13" incLanes="" intLanes="" shape="385.96,2066.34 373.28,2064.63"/>
    <junction id="1591971755" type="priority" x="881.00" y="1248.77" incLanes="28180422-AddedOffRampEdge_0 28180422-AddedOffRampEdge_1 28180422-AddedOffRampEdge_2 28180422-AddedOffRampEdge_3" intLanes=":1591971755_0_0 :1591971755_0_1" shape="882.46,1244.47 879.53,1238.78 876.91,1240.14 876.01,1240.64 875.12,1241.17 874.06,1241.84 872.63,1242.76 879.60,1253.50 881.17,1250.49 880.94,1248.83 880.73,1247.20 881.06,1245.71">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1592003809" type="priority" x="214.08" y="599.33" incLanes="3993176_0 3993176_1 3993176_2" intLanes=":1592003809_0_0 :1592003809_0_1 :1592003809_0_2" shape="213.05,609.55 217.35,600.97 215.55,598.22 215.72,596.58 215.91,594.90 215.58,593.31 214.23,591.93 205.89,605.58">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1592004012" type="priority" x="1238.65" y="1182.97" incLanes="145868728_0 145868728_1 145868728_2" intLanes=":1592004012_0_0 :1592004012_0_1" shape="1237.89,1191.68 1242.51,1183.27 1239.89,1182.76 1238.82,1183.01 1237.78,1183.23 1236.65,1183.13 1235.34,1182.44 1231.51,1187.58 1233.78,1189.24 1234.60,1189.80 1235.44,1190.31 1236.48,1190.90">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1698661261" type="dead_end" x="12.34" y="476.69" incLanes="230600243_0 230600243_1 230600243_2 230600243_3" intLanes="" shape="8.69,481.94 15.99,471.44"/>
    <junction id="230600243-AddedOnRampNode" type="priority" x="127.88" y="550.66" incLanes="230600243-AddedOnRampEdge_0 230600243-AddedOnRampEdge_1 230600243-AddedOnRampEdge_2 230600243-AddedOnRampEdge_3 230600243-AddedOnRampEdge_4" intLanes=":230600243-AddedOnRampNode_0_0 :230600243-AddedOnRampNode_0_1 :230600243-AddedOnRampNode_0_2 :230600243-AddedOnRampNode_0_3" shape="127.90,558.32 136.16,544.62 133.20,543.76 132.00,543.88 130.80,544.00 129.47,543.84 127.86,543.10 121.07,553.95">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="28180422-AddedOffRampNode" type="priority" x="800.80" y="1328.40" incLanes="28180422_0 28180422_1" intLanes=":28180422-AddedOffRampNode_0_0 :28180422-AddedOffRampNode_0_1 :28180422-AddedOffRampNode_0_2 :28180422-AddedOffRampNode_0_3" shape="816.87,1311.67 806.13,1304.71 804.59,1307.76 804.05,1310.28 804.01,1312.53 803.98,1314.79 803.48,1317.33 801.99,1320.41 807.43,1323.78 809.24,1321.07 810.75,1319.17 812.10,1317.70 813.47,1316.22 815.01,1314.35">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="3005116315" type="priority" x="519.36" y="772.52" incLanes="145876495_0 145876495_1 166118925_0 166118925_1" intLanes=":3005116315_0_0 :3005116315_0_1 :3005116315_2_0 :3005116315_2_1" shape="516.95,780.32 522.14,770.36 521.37,769.49 521.27,769.01 521.18,768.52 520.95,768.05 520.43,767.62 514.19,778.80">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="309760545" type="priority" x="1672.49" y="1264.38" incLanes="E4_0" intLanes=":309760545_0_0" shape="1676.93,1266.91 1676.43,1263.75 1673.41,1263.82 1672.34,1263.62 1671.27,1263.45 1669.99,1263.43 1668.29,1263.70 1670.46,1273.06 1673.09,1271.17 1673.68,1269.87 1674.26,1268.59 1675.23,1267.54">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="322835" type="priority" x="745.59" y="1394.79" incLanes="1317395437_0 1317395437_1 1317395437_2 1317395437_3" intLanes=":322835_0_0 :322835_0_1" shape="747.30,1397.66 742.59,1393.33 740.89,1394.53 739.19,1394.77 737.53,1394.55 735.92,1394.38 734.39,1394.75 732.97,1396.17 743.71,1403.13 744.94,1401.03 745.34,1400.27 745.78,1399.54 746.39,1398.71">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3993176-AddedOnRampNode" type="priority" x="432.05" y="723.77" incLanes="3993176-AddedOnRampEdge_0 3993176-AddedOnRampEdge_1 3993176-AddedOnRampEdge_2 3993176-AddedOnRampEdge_3" intLanes=":3993176-AddedOnRampNode_0_0 :3993176-AddedOnRampNode_0_1 :3993176-AddedOnRampNode_0_2" shape="431.64,732.70 437.88,721.52 430.90,717.63 426.22,726.01 428.46,728.21 429.40,730.50 430.20,731.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="X1" type="dead_end" x="1701.19" y="1259.79" incLanes="" intLanes="" shape="1701.19,1259.79 1701.70,1262.95"/>

    <connection from="1317395437" to="28180422" fromLane="2" toLane="0" via=":322835_0_0" dir="s" state="M"/>
    <connection from="1317395437" to="28180422" fromLane="3" toLane="1" via=":322835_0_1" dir="s" state="M"/>
    <connection from="145868728" to="145876495" fromLane="0" toLane="0" via=":1592004012_0_0" dir="s" state="M"/>
    <connection from="145868728" to="145876495" fromLane="1" toLane="1" via=":1592004012_0_1" dir="s" state="M"/>
    <connection from="145876495" to="3993176-AddedOnRampEdge" fromLane="0" toLane="0" via=":3005116315_0_0" dir="s" state="M"/>
    <connection from="145876495" to="3993176-AddedOnRampEdge" fromLane="1" toLane="1" via=":3005116315_0_1" dir="s" state="M"/>
    <connection from="166118925" to="3993176-AddedOnRampEdge" fromLane="0" toLane="2" via=":3005116315_2_0" dir="s" state="M"/>
    <connection from="166118925" to="3993176-AddedOnRampEdge" fromLane="1" toLane="3" via=":3005116315_2_1" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="1" toLane="0" via=":230600243-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="2" toLane="1" via=":230600243-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="3" toLane="2" via=":230600243-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="230600243-AddedOnRampEdge" to="230600243" fromLane="4" toLane="3" via=":230600243-AddedOnRampNode_0_3" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="0" toLane="0" via=":28180422-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="0" toLane="1" via=":28180422-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="0" toLane="2" via=":28180422-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="28180422" to="28180422-AddedOffRampEdge" fromLane="1" toLane="3" via=":28180422-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="28180422-AddedOffRampEdge" to="166118925" fromLane="0" toLane="0" via=":1591971755_0_0" dir="s" state="M"/>
    <connection from="28180422-AddedOffRampEdge" to="166118925" fromLane="1" toLane="1" via=":1591971755_0_1" dir="s" state="M"/>
    <connection from="3993176" to="230600243-AddedOnRampEdge" fromLane="0" toLane="0" via=":1592003809_0_0" dir="s" state="M"/>
    <connection from="3993176" to="230600243-AddedOnRampEdge" fromLane="1" toLane="1" via=":1592003809_0_1" dir="s" state="M"/>
    <connection from="3993176" to="230600243-AddedOnRampEdge" fromLane="2" toLane="2" via=":1592003809_0_2" dir="s" state="M"/>
    <connection from="3993176-AddedOnRampEdge" to="3993176" fromLane="1" toLane="0" via=":3993176-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="3993176-AddedOnRampEdge" to="3993176" fromLane="2" toLane="1" via=":3993176-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="3993176-AddedOnRampEdge" to="3993176" fromLane="3" toLane="2" via=":3993176-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="E4" to="145868728" fromLane="0" toLane="1" via=":309760545_0_0" dir="s" state="M"/>

    <connection from=":1591971755_0" to="166118925" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591971755_0" to="166118925" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1592003809_0" to="230600243-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592003809_0" to="230600243-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1592003809_0" to="230600243-AddedOnRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1592004012_0" to="145876495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1592004012_0" to="145876495" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":230600243-AddedOnRampNode_0" to="230600243" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":28180422-AddedOffRampNode_0" to="28180422-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":3005116315_0" to="3993176-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3005116315_0" to="3993176-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3005116315_2" to="3993176-AddedOnRampEdge" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":3005116315_2" to="3993176-AddedOnRampEdge" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":309760545_0" to="145868728" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":322835_0" to="28180422" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":322835_0" to="28180422" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3993176-AddedOnRampNode_0" to="3993176" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3993176-AddedOnRampNode_0" to="3993176" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3993176-AddedOnRampNode_0" to="3993176" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
