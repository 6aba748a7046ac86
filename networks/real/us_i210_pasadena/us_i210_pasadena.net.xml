<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 4/13/2020 12:34:41 PM by Netedit Version 0.32.0
<?xml version="1.0" encoding="UTF-8"?>

<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\barbouww\Desktop\i210_with_ghost_cell.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\barbouww\Desktop\i210_with_ghost_cell.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <no-turnarounds value="true"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="false"/>
        <junctions.corner-detail value="5"/>
        <rectangular-lane-cut value="false"/>
        <walkingareas value="false"/>
    </processing>

</configuration>
-->

<net version="0.27" junctionCornerDetail="5" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-390179.01,-3777562.33" convBoundary="-13.71,0.00,2176.02,2286.69" origBoundary="-118.190000,34.130000,-118.170000,34.150000" projParameter="+proj=utm +zone=11 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="8.33" allow="bicycle" oneway="0" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="0"/>
    <type id="highway.living_street" priority="3" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="2.78" allow="bicycle pedestrian" oneway="1" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="9" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.primary_link" priority="8" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.raceway" priority="14" numLanes="2" speed="83.33" allow="vip" oneway="0"/>
    <type id="highway.residential" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.secondary" priority="7" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.service" priority="2" numLanes="1" speed="5.56" allow="delivery bicycle pedestrian" oneway="0"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.trunk" priority="11" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" oneway="0"/>
    <type id="highway.trunk_link" priority="10" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" oneway="0"/>
    <type id="highway.unclassified" priority="5" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="railway.light_rail" priority="15" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="15" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="15" numLanes="1" speed="83.33" allow="rail rail_electric" oneway="1"/>
    <type id="railway.subway" priority="15" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="15" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":119257908#1-AddedOffRampNode_0" function="internal">
        <lane id=":119257908#1-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1534.12,936.62 1538.17,934.85"/>
        <lane id=":119257908#1-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1534.12,936.62 1536.85,937.87"/>
        <lane id=":119257908#1-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1532.81,939.65 1535.53,940.90"/>
        <lane id=":119257908#1-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1531.49,942.67 1534.21,943.92"/>
        <lane id=":119257908#1-AddedOffRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1530.17,945.70 1532.90,946.95"/>
        <lane id=":119257908#1-AddedOffRampNode_0_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1528.85,948.72 1531.58,949.97"/>
    </edge>
    <edge id=":119257908#1-AddedOnRampNode_0" function="internal">
        <lane id=":119257908#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1299.74,868.13 1302.14,871.85"/>
        <lane id=":119257908#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1299.17,871.38 1302.14,871.85"/>
        <lane id=":119257908#1-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1298.60,874.64 1301.57,875.10"/>
        <lane id=":119257908#1-AddedOnRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1298.04,877.89 1301.00,878.35"/>
        <lane id=":119257908#1-AddedOnRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1297.47,881.14 1300.43,881.60"/>
        <lane id=":119257908#1-AddedOnRampNode_0_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1296.90,884.39 1299.86,884.85"/>
    </edge>
    <edge id=":122546682_0" function="internal">
        <lane id=":122546682_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="9.32" shape="1844.44,1167.97 1843.28,1170.48 1842.49,1172.21 1841.89,1174.01 1841.30,1176.69"/>
    </edge>
    <edge id=":122546682_1" function="internal">
        <lane id=":122546682_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="18.06" length="5.85" shape="1844.44,1167.97 1842.43,1171.23 1840.68,1172.24"/>
    </edge>
    <edge id=":122546682_2" function="internal">
        <lane id=":122546682_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="1844.44,1167.97 1843.19,1168.76 1842.27,1168.81"/>
    </edge>
    <edge id=":122546682_9" function="internal">
        <lane id=":122546682_9_0" index="0" speed="18.06" length="7.13" shape="1840.68,1172.24 1840.13,1172.56 1837.54,1171.95 1834.67,1169.42"/>
    </edge>
    <edge id=":122546682_10" function="internal">
        <lane id=":122546682_10_0" index="0" speed="22.22" length="2.41" shape="1842.27,1168.81 1841.68,1168.10 1841.43,1166.63"/>
    </edge>
    <edge id=":122546682_3" function="internal">
        <lane id=":122546682_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="18.06" length="5.66" shape="1837.17,1167.26 1838.42,1168.37 1839.55,1168.63 1840.55,1168.05 1841.43,1166.63"/>
    </edge>
    <edge id=":122546682_4" function="internal">
        <lane id=":122546682_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="18.06" length="10.60" shape="1837.17,1167.26 1839.24,1169.97 1840.63,1172.44 1841.31,1174.68 1841.30,1176.69"/>
    </edge>
    <edge id=":122546682_5" function="internal">
        <lane id=":122546682_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1837.17,1167.26 1837.35,1168.74 1836.99,1169.59 1836.10,1169.82 1834.67,1169.42"/>
    </edge>
    <edge id=":122546682_6" function="internal">
        <lane id=":122546682_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="18.06" length="7.65" shape="1838.05,1176.08 1838.00,1174.82 1837.42,1173.30 1836.31,1171.49 1834.67,1169.42"/>
    </edge>
    <edge id=":122546682_7" function="internal">
        <lane id=":122546682_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="10.07" shape="1838.05,1176.08 1838.69,1173.17 1839.33,1171.23 1840.18,1169.35 1841.43,1166.63"/>
    </edge>
    <edge id=":122546682_8" function="internal">
        <lane id=":122546682_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.52" shape="1838.05,1176.08 1839.10,1175.02 1839.98,1174.76 1840.07,1174.83"/>
    </edge>
    <edge id=":122546682_11" function="internal">
        <lane id=":122546682_11_0" index="0" speed="22.22" length="2.30" shape="1840.07,1174.83 1840.72,1175.32 1841.30,1176.69"/>
    </edge>
    <edge id=":122684743_0" function="internal">
        <lane id=":122684743_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.88" shape="1241.49,851.01 1238.69,850.45 1236.89,849.34 1235.09,848.28 1232.29,847.88"/>
    </edge>
    <edge id=":122684743_1" function="internal">
        <lane id=":122684743_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="12.77" shape="1241.57,847.72 1239.69,847.06 1237.89,845.17 1236.19,842.06 1234.58,837.72"/>
    </edge>
    <edge id=":122684743_2" function="internal">
        <lane id=":122684743_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="1241.57,847.72 1240.35,846.86 1239.96,846.03 1240.39,845.21 1241.65,844.42"/>
    </edge>
    <edge id=":122684743_3" function="internal">
        <lane id=":122684743_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="6.33" shape="1237.72,836.73 1238.49,838.62 1239.41,839.99 1240.49,840.82 1241.73,841.12"/>
    </edge>
    <edge id=":122684743_4" function="internal">
        <lane id=":122684743_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="15.12" shape="1237.72,836.73 1238.67,841.49 1238.08,844.94 1235.96,847.07 1232.29,847.88"/>
    </edge>
    <edge id=":122684743_5" function="internal">
        <lane id=":122684743_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.69" shape="1237.72,836.73 1237.31,838.16 1236.65,838.80 1236.37,838.75"/>
    </edge>
    <edge id=":122684743_10" function="internal">
        <lane id=":122684743_10_0" index="0" speed="22.22" length="2.13" shape="1236.37,838.75 1235.74,838.65 1234.58,837.72"/>
    </edge>
    <edge id=":122684743_6" function="internal">
        <lane id=":122684743_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="5.36" shape="1232.06,841.29 1233.57,841.02 1234.49,840.33 1234.83,839.24 1234.58,837.72"/>
    </edge>
    <edge id=":122684743_7" function="internal">
        <lane id=":122684743_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.57" shape="1232.06,841.29 1241.73,841.12"/>
        <lane id=":122684743_7_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.57" shape="1232.18,844.59 1241.65,844.42"/>
    </edge>
    <edge id=":122684743_9" function="internal">
        <lane id=":122684743_9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="1232.18,844.59 1233.44,845.37 1233.88,846.18 1233.50,847.02 1232.29,847.88"/>
    </edge>
    <edge id=":122695898_0" function="internal">
        <lane id=":122695898_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.70" shape="1459.11,887.55 1456.85,885.89 1455.71,884.12 1454.54,882.45 1452.17,881.05"/>
    </edge>
    <edge id=":122695898_1" function="internal">
        <lane id=":122695898_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="4.51" shape="1460.54,884.57 1458.21,882.77 1457.62,881.32"/>
    </edge>
    <edge id=":122695898_2" function="internal">
        <lane id=":122695898_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1460.54,884.57 1459.78,883.29 1459.76,882.37"/>
    </edge>
    <edge id=":122695898_9" function="internal">
        <lane id=":122695898_9_0" index="0" speed="20.84" length="8.77" shape="1457.62,881.32 1457.18,880.23 1457.47,876.96 1459.07,872.96"/>
    </edge>
    <edge id=":122695898_10" function="internal">
        <lane id=":122695898_10_0" index="0" speed="27.78" length="2.41" shape="1459.76,882.37 1460.49,881.81 1461.97,881.60"/>
    </edge>
    <edge id=":122695898_3" function="internal">
        <lane id=":122695898_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.03" shape="1462.00,874.47 1461.55,875.77 1461.63,876.90 1462.25,877.85 1463.40,878.62"/>
    </edge>
    <edge id=":122695898_4" function="internal">
        <lane id=":122695898_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="12.97" shape="1462.00,874.47 1459.74,878.07 1457.35,880.37 1454.82,881.37 1452.17,881.05"/>
    </edge>
    <edge id=":122695898_5" function="internal">
        <lane id=":122695898_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1462.00,874.47 1460.70,875.19 1459.78,875.18 1459.23,874.43 1459.07,872.96"/>
    </edge>
    <edge id=":122695898_6" function="internal">
        <lane id=":122695898_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="8.22" shape="1453.27,877.94 1454.66,877.99 1456.09,877.18 1457.56,875.50 1459.07,872.96"/>
    </edge>
    <edge id=":122695898_7" function="internal">
        <lane id=":122695898_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.44" shape="1453.27,877.94 1455.91,878.89 1457.69,879.60 1459.44,880.39 1461.97,881.60"/>
    </edge>
    <edge id=":122695898_8" function="internal">
        <lane id=":122695898_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.76" shape="1453.27,877.94 1454.16,879.13 1454.27,880.05 1454.02,880.29"/>
    </edge>
    <edge id=":122695898_11" function="internal">
        <lane id=":122695898_11_0" index="0" speed="27.78" length="2.06" shape="1454.02,880.29 1453.61,880.69 1452.17,881.05"/>
    </edge>
    <edge id=":122919932_0" function="internal">
        <lane id=":122919932_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="0.87" shape="1877.86,868.71 1877.61,868.64 1877.43,868.61 1877.25,868.63 1877.00,868.69"/>
    </edge>
    <edge id=":122919932_1" function="internal">
        <lane id=":122919932_1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="2.07" shape="1877.86,868.71 1876.92,867.56 1876.82,866.99"/>
    </edge>
    <edge id=":122919932_4" function="internal">
        <lane id=":122919932_4_0" index="0" speed="5.56" length="2.75" shape="1876.82,866.99 1876.76,866.65 1877.40,865.98 1878.82,865.56"/>
    </edge>
    <edge id=":122919932_2" function="internal">
        <lane id=":122919932_2_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="2.67" shape="1876.21,865.49 1876.98,865.31 1877.52,865.26 1878.07,865.34 1878.82,865.56"/>
    </edge>
    <edge id=":122919932_3" function="internal">
        <lane id=":122919932_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.85" shape="1876.21,865.49 1877.61,865.99 1878.21,866.69 1878.11,867.12"/>
    </edge>
    <edge id=":122919932_5" function="internal">
        <lane id=":122919932_5_0" index="0" speed="13.89" length="1.97" shape="1878.11,867.12 1878.01,867.59 1877.00,868.69"/>
    </edge>
    <edge id=":122919934_0" function="internal">
        <lane id=":122919934_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.01" shape="1788.48,857.72 1787.11,857.69 1786.06,858.11 1785.33,858.97 1784.92,860.28"/>
    </edge>
    <edge id=":122919934_1" function="internal">
        <lane id=":122919934_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="10.35" shape="1788.48,857.72 1785.78,856.86 1784.00,855.35 1783.15,853.17 1783.24,850.33"/>
    </edge>
    <edge id=":122919934_2" function="internal">
        <lane id=":122919934_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1788.48,857.72 1787.40,856.71 1787.13,855.82 1787.67,855.08 1789.03,854.47"/>
    </edge>
    <edge id=":122919934_3" function="internal">
        <lane id=":122919934_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.01" shape="1786.49,850.89 1786.45,852.26 1786.86,853.32 1787.72,854.05 1789.03,854.47"/>
    </edge>
    <edge id=":122919934_4" function="internal">
        <lane id=":122919934_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.52" shape="1786.49,850.89 1784.92,860.28"/>
    </edge>
    <edge id=":122919934_5" function="internal">
        <lane id=":122919934_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1786.49,850.89 1785.46,851.97 1784.58,852.24"/>
    </edge>
    <edge id=":122919934_9" function="internal">
        <lane id=":122919934_9_0" index="0" speed="13.89" length="2.41" shape="1784.58,852.24 1783.84,851.69 1783.24,850.33"/>
    </edge>
    <edge id=":122919934_6" function="internal">
        <lane id=":122919934_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.56" shape="1781.66,859.76 1783.24,850.33"/>
    </edge>
    <edge id=":122919934_7" function="internal">
        <lane id=":122919934_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.32" shape="1781.66,859.76 1782.51,857.05 1784.01,855.26 1784.15,855.21"/>
    </edge>
    <edge id=":122919934_8" function="internal">
        <lane id=":122919934_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1781.66,859.76 1782.67,858.67 1783.55,858.39"/>
    </edge>
    <edge id=":122919934_10" function="internal">
        <lane id=":122919934_10_0" index="0" speed="13.89" length="5.04" shape="1784.15,855.21 1786.19,854.40 1789.03,854.47"/>
    </edge>
    <edge id=":122919934_11" function="internal">
        <lane id=":122919934_11_0" index="0" speed="13.89" length="2.41" shape="1783.55,858.39 1784.30,858.93 1784.92,860.28"/>
    </edge>
    <edge id=":123382688_0" function="internal">
        <lane id=":123382688_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="10.88" shape="1639.05,968.12 1636.28,966.55 1634.76,964.75 1633.32,962.92 1630.81,961.26"/>
    </edge>
    <edge id=":123382688_1" function="internal">
        <lane id=":123382688_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="4.90" shape="1640.19,965.02 1637.52,963.37 1636.72,961.80"/>
    </edge>
    <edge id=":123382688_2" function="internal">
        <lane id=":123382688_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.52" shape="1640.19,965.02 1639.31,963.82 1639.21,962.90 1639.29,962.83"/>
    </edge>
    <edge id=":123382688_9" function="internal">
        <lane id=":123382688_9_0" index="0" speed="20.84" length="8.81" shape="1636.72,961.80 1636.24,960.87 1636.34,957.54 1637.81,953.36"/>
    </edge>
    <edge id=":123382688_10" function="internal">
        <lane id=":123382688_10_0" index="0" speed="27.78" length="2.30" shape="1639.29,962.83 1639.88,962.27 1641.33,961.92"/>
    </edge>
    <edge id=":123382688_3" function="internal">
        <lane id=":123382688_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.11" shape="1640.80,954.77 1640.38,956.12 1640.52,957.25 1641.22,958.15 1642.46,958.82"/>
    </edge>
    <edge id=":123382688_4" function="internal">
        <lane id=":123382688_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="13.32" shape="1640.80,954.77 1638.58,958.56 1636.17,960.90 1633.58,961.80 1630.81,961.26"/>
    </edge>
    <edge id=":123382688_5" function="internal">
        <lane id=":123382688_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1640.80,954.77 1639.52,955.53 1638.60,955.56 1638.03,954.83 1637.81,953.36"/>
    </edge>
    <edge id=":123382688_6" function="internal">
        <lane id=":123382688_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="8.19" shape="1632.13,958.24 1633.54,958.40 1634.95,957.64 1636.38,955.96 1637.81,953.36"/>
    </edge>
    <edge id=":123382688_7" function="internal">
        <lane id=":123382688_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.90" shape="1632.13,958.24 1641.33,961.92"/>
    </edge>
    <edge id=":123382688_8" function="internal">
        <lane id=":123382688_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.73" shape="1632.13,958.24 1632.93,959.50 1632.98,960.42 1632.73,960.62"/>
    </edge>
    <edge id=":123382688_11" function="internal">
        <lane id=":123382688_11_0" index="0" speed="27.78" length="2.09" shape="1632.73,960.62 1632.27,961.01 1630.81,961.26"/>
    </edge>
    <edge id=":123382690_0" function="internal">
        <lane id=":123382690_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="10.40" shape="1554.50,931.53 1551.98,929.89 1550.68,928.09 1549.41,926.27 1546.98,924.59"/>
    </edge>
    <edge id=":123382690_1" function="internal">
        <lane id=":123382690_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="4.59" shape="1555.80,928.50 1553.44,926.83 1552.74,925.28"/>
    </edge>
    <edge id=":123382690_2" function="internal">
        <lane id=":123382690_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1555.80,928.50 1554.99,927.25 1554.93,926.33"/>
    </edge>
    <edge id=":123382690_9" function="internal">
        <lane id=":123382690_9_0" index="0" speed="20.84" length="8.57" shape="1552.74,925.28 1552.32,924.36 1552.43,921.09 1553.77,917.03"/>
    </edge>
    <edge id=":123382690_10" function="internal">
        <lane id=":123382690_10_0" index="0" speed="27.78" length="2.41" shape="1554.93,926.33 1555.64,925.74 1557.10,925.47"/>
    </edge>
    <edge id=":123382690_3" function="internal">
        <lane id=":123382690_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.01" shape="1556.79,918.36 1556.42,919.68 1556.57,920.80 1557.23,921.72 1558.40,922.43"/>
    </edge>
    <edge id=":123382690_4" function="internal">
        <lane id=":123382690_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="13.14" shape="1556.79,918.36 1554.70,922.09 1552.38,924.38 1549.80,925.21 1546.98,924.59"/>
    </edge>
    <edge id=":123382690_5" function="internal">
        <lane id=":123382690_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1556.79,918.36 1555.54,919.16 1554.61,919.20 1554.03,918.49 1553.77,917.03"/>
    </edge>
    <edge id=":123382690_6" function="internal">
        <lane id=":123382690_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="7.84" shape="1548.35,921.59 1549.76,921.79 1551.13,921.10 1552.46,919.51 1553.77,917.03"/>
    </edge>
    <edge id=":123382690_7" function="internal">
        <lane id=":123382690_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.57" shape="1548.35,921.59 1557.10,925.47"/>
    </edge>
    <edge id=":123382690_8" function="internal">
        <lane id=":123382690_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.74" shape="1548.35,921.59 1549.13,922.86 1549.16,923.78 1548.91,923.98"/>
    </edge>
    <edge id=":123382690_11" function="internal">
        <lane id=":123382690_11_0" index="0" speed="27.78" length="2.08" shape="1548.91,923.98 1548.45,924.36 1546.98,924.59"/>
    </edge>
    <edge id=":123382692_0" function="internal">
        <lane id=":123382692_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.90" shape="1342.13,854.02 1339.82,852.92 1338.53,851.39 1337.22,850.02 1334.85,849.41"/>
    </edge>
    <edge id=":123382692_1" function="internal">
        <lane id=":123382692_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.36" shape="1342.83,850.79 1339.40,849.35 1338.47,848.00"/>
    </edge>
    <edge id=":123382692_2" function="internal">
        <lane id=":123382692_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1342.83,850.79 1341.79,849.72 1341.57,848.83"/>
    </edge>
    <edge id=":123382692_10" function="internal">
        <lane id=":123382692_10_0" index="0" speed="20.84" length="9.68" shape="1338.47,848.00 1337.69,846.89 1337.70,843.40 1339.43,838.89"/>
    </edge>
    <edge id=":123382692_11" function="internal">
        <lane id=":123382692_11_0" index="0" speed="27.78" length="2.41" shape="1341.57,848.83 1342.14,848.11 1343.53,847.57"/>
    </edge>
    <edge id=":123382692_3" function="internal">
        <lane id=":123382692_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.35" shape="1342.36,840.40 1341.86,841.84 1342.01,842.98 1342.80,843.81 1344.23,844.34"/>
    </edge>
    <edge id=":123382692_4" function="internal">
        <lane id=":123382692_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="12.06" shape="1342.36,840.40 1340.15,844.35 1338.16,847.17 1336.40,848.86 1334.85,849.41"/>
    </edge>
    <edge id=":123382692_5" function="internal">
        <lane id=":123382692_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1342.36,840.40 1341.06,841.12 1340.14,841.11 1339.59,840.36 1339.43,838.89"/>
    </edge>
    <edge id=":123382692_6" function="internal">
        <lane id=":123382692_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="6.28" shape="1334.91,842.81 1336.12,842.58 1337.28,841.84 1338.38,840.61 1339.43,838.89"/>
    </edge>
    <edge id=":123382692_7" function="internal">
        <lane id=":123382692_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.14" shape="1334.91,842.81 1337.71,842.93 1339.61,843.22 1341.49,843.69 1344.23,844.34"/>
        <lane id=":123382692_7_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.14" shape="1334.88,846.11 1337.48,846.23 1339.24,846.51 1340.99,846.95 1343.53,847.57"/>
    </edge>
    <edge id=":123382692_9" function="internal">
        <lane id=":123382692_9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.82" shape="1334.88,846.11 1336.11,846.95 1336.52,847.78 1336.33,848.14"/>
    </edge>
    <edge id=":123382692_12" function="internal">
        <lane id=":123382692_12_0" index="0" speed="27.78" length="2.00" shape="1336.33,848.14 1336.10,848.60 1334.85,849.41"/>
    </edge>
    <edge id=":123757727_0" function="internal">
        <lane id=":123757727_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="6.39" shape="1640.31,831.66 1638.77,830.59 1637.58,830.04 1636.28,829.84 1634.40,829.84"/>
    </edge>
    <edge id=":123757727_1" function="internal">
        <lane id=":123757727_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.32" shape="1640.31,831.66 1638.69,830.09 1637.72,828.28"/>
    </edge>
    <edge id=":123757727_2" function="internal">
        <lane id=":123757727_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1640.31,831.66 1639.81,830.26 1639.97,829.36"/>
    </edge>
    <edge id=":123757727_9" function="internal">
        <lane id=":123757727_9_0" index="0" speed="13.89" length="4.43" shape="1637.72,828.28 1637.41,826.21 1637.75,823.89"/>
    </edge>
    <edge id=":123757727_10" function="internal">
        <lane id=":123757727_10_0" index="0" speed="13.89" length="2.41" shape="1639.97,829.36 1640.79,828.94 1642.28,829.01"/>
    </edge>
    <edge id=":123757727_3" function="internal">
        <lane id=":123757727_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.77" shape="1640.93,824.76 1640.74,826.04 1640.90,827.18 1641.41,828.17 1642.28,829.01"/>
    </edge>
    <edge id=":123757727_4" function="internal">
        <lane id=":123757727_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="8.96" shape="1640.93,824.76 1640.01,826.95 1638.61,828.52 1636.74,829.49 1634.40,829.84"/>
    </edge>
    <edge id=":123757727_5" function="internal">
        <lane id=":123757727_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1640.93,824.76 1639.81,825.74 1638.90,825.92 1638.22,825.30 1637.75,823.89"/>
    </edge>
    <edge id=":123757727_6" function="internal">
        <lane id=":123757727_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.67" shape="1634.34,826.54 1635.56,826.36 1636.54,825.85 1637.27,825.03 1637.75,823.89"/>
    </edge>
    <edge id=":123757727_7" function="internal">
        <lane id=":123757727_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="8.58" shape="1634.34,826.54 1636.86,826.55 1638.61,826.82 1640.21,827.57 1642.28,829.01"/>
    </edge>
    <edge id=":123757727_8" function="internal">
        <lane id=":123757727_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1634.34,826.54 1635.59,827.34 1636.02,828.16"/>
    </edge>
    <edge id=":123757727_11" function="internal">
        <lane id=":123757727_11_0" index="0" speed="13.89" length="2.41" shape="1636.02,828.16 1635.62,828.99 1634.40,829.84"/>
    </edge>
    <edge id=":15336477_0" function="internal">
        <lane id=":15336477_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="7.48" shape="455.80,934.73 453.21,935.03 452.14,934.65 452.58,933.60 454.54,931.88"/>
    </edge>
    <edge id=":16218731_0" function="internal">
        <lane id=":16218731_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.67" shape="1935.43,1054.64 1934.24,1054.31 1933.14,1054.37 1932.14,1054.82 1931.24,1055.66"/>
    </edge>
    <edge id=":16218731_1" function="internal">
        <lane id=":16218731_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="12.86" shape="1935.43,1054.64 1931.98,1052.67 1929.78,1050.64 1927.80,1048.77 1925.01,1047.25"/>
    </edge>
    <edge id=":16218731_2" function="internal">
        <lane id=":16218731_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="1936.71,1051.60 1935.89,1050.35 1935.83,1049.43 1936.53,1048.83 1937.99,1048.55"/>
    </edge>
    <edge id=":16218731_3" function="internal">
        <lane id=":16218731_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.35" shape="1926.12,1044.15 1929.31,1044.71 1932.18,1044.50 1935.31,1044.45 1939.27,1045.51"/>
    </edge>
    <edge id=":16218731_4" function="internal">
        <lane id=":16218731_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.80" shape="1926.12,1044.15 1930.68,1046.38 1933.06,1049.04 1933.24,1052.14 1931.24,1055.66"/>
    </edge>
    <edge id=":16218731_5" function="internal">
        <lane id=":16218731_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="1926.12,1044.15 1927.01,1045.34 1927.12,1046.25 1926.46,1046.89 1925.01,1047.25"/>
    </edge>
    <edge id=":16218731_6" function="internal">
        <lane id=":16218731_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.50" shape="1926.15,1051.46 1926.99,1050.09 1927.08,1048.94 1926.42,1047.99 1925.01,1047.25"/>
    </edge>
    <edge id=":16218731_7" function="internal">
        <lane id=":16218731_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.43" shape="1926.15,1051.46 1929.61,1047.89 1932.95,1045.72 1936.17,1044.92 1939.27,1045.51"/>
    </edge>
    <edge id=":16218731_8" function="internal">
        <lane id=":16218731_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.22" shape="1928.70,1053.56 1931.33,1050.77 1933.76,1049.00 1935.98,1048.26 1937.99,1048.55"/>
    </edge>
    <edge id=":16218731_9" function="internal">
        <lane id=":16218731_9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.68" shape="1928.70,1053.56 1930.12,1053.13 1931.02,1053.34 1931.13,1053.58"/>
    </edge>
    <edge id=":16218731_10" function="internal">
        <lane id=":16218731_10_0" index="0" speed="27.78" length="2.14" shape="1931.13,1053.58 1931.39,1054.18 1931.24,1055.66"/>
    </edge>
    <edge id=":16218732_0" function="internal">
        <lane id=":16218732_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="2038.60,1123.54 2039.03,1124.97 2038.83,1125.87 2037.98,1126.24 2036.50,1126.10"/>
    </edge>
    <edge id=":1674227127_0" function="internal">
        <lane id=":1674227127_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="5.04" shape="595.13,1180.28 591.93,1176.39"/>
    </edge>
    <edge id=":1674227127_1" function="internal">
        <lane id=":1674227127_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="595.13,1180.28 594.98,1178.80 595.36,1177.96"/>
    </edge>
    <edge id=":1674227127_4" function="internal">
        <lane id=":1674227127_4_0" index="0" speed="22.22" length="2.41" shape="595.36,1177.96 596.26,1177.75 597.68,1178.18"/>
    </edge>
    <edge id=":1674227127_2" function="internal">
        <lane id=":1674227127_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="5.04" shape="594.48,1174.29 597.68,1178.18"/>
    </edge>
    <edge id=":1674227127_3" function="internal">
        <lane id=":1674227127_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="594.48,1174.29 594.63,1175.77 594.25,1176.61"/>
    </edge>
    <edge id=":1674227127_5" function="internal">
        <lane id=":1674227127_5_0" index="0" speed="22.22" length="2.41" shape="594.25,1176.61 593.35,1176.82 591.93,1176.39"/>
    </edge>
    <edge id=":1674227130_0" function="internal">
        <lane id=":1674227130_0_0" index="0" allow="bicycle pedestrian" speed="2.78" length="3.67" width="2.00" shape="653.92,1194.71 654.11,1193.59 654.55,1193.05 655.25,1193.07 656.21,1193.67"/>
    </edge>
    <edge id=":1674227130_1" function="internal">
        <lane id=":1674227130_1_0" index="0" allow="bicycle pedestrian" speed="2.78" length="2.92" width="2.00" shape="654.12,1191.73 654.64,1192.38 655.19,1192.69 655.73,1193.00 656.21,1193.67"/>
    </edge>
    <edge id=":1674227135_0" function="internal">
        <lane id=":1674227135_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="5.00" shape="632.08,1220.51 628.54,1216.98"/>
    </edge>
    <edge id=":1674227135_1" function="internal">
        <lane id=":1674227135_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="632.08,1220.51 631.79,1219.05 632.08,1218.17"/>
    </edge>
    <edge id=":1674227135_4" function="internal">
        <lane id=":1674227135_4_0" index="0" speed="22.22" length="2.41" shape="632.08,1218.17 632.95,1217.88 634.41,1218.17"/>
    </edge>
    <edge id=":1674227135_2" function="internal">
        <lane id=":1674227135_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="5.00" shape="630.87,1214.64 634.41,1218.17"/>
    </edge>
    <edge id=":1674227135_3" function="internal">
        <lane id=":1674227135_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="630.87,1214.64 631.16,1216.10 630.87,1216.97"/>
    </edge>
    <edge id=":1674227135_5" function="internal">
        <lane id=":1674227135_5_0" index="0" speed="22.22" length="2.41" shape="630.87,1216.97 630.00,1217.27 628.54,1216.98"/>
    </edge>
    <edge id=":1686590993_0" function="internal">
        <lane id=":1686590993_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="10.08" shape="1638.74,1026.74 1629.59,1022.62"/>
        <lane id=":1686590993_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="10.08" shape="1640.17,1023.77 1630.94,1019.61"/>
    </edge>
    <edge id=":1686590993_2" function="internal">
        <lane id=":1686590993_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="7.07" shape="1638.84,1019.51 1632.28,1016.59"/>
        <lane id=":1686590993_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="7.07" shape="1640.13,1016.47 1633.62,1013.58"/>
        <lane id=":1686590993_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="7.07" shape="1641.43,1013.44 1634.96,1010.57"/>
        <lane id=":1686590993_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="7.07" shape="1642.72,1010.40 1636.30,1007.55"/>
        <lane id=":1686590993_2_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="7.07" shape="1644.02,1007.36 1637.65,1004.54"/>
    </edge>
    <edge id=":1686591002_0" function="internal">
        <lane id=":1686591002_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.43" shape="875.78,867.75 875.65,868.16"/>
    </edge>
    <edge id=":1686591002_1" function="internal">
        <lane id=":1686591002_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="875.78,867.75 874.65,868.73 873.75,868.90"/>
    </edge>
    <edge id=":1686591002_4" function="internal">
        <lane id=":1686591002_4_0" index="0" speed="13.89" length="2.41" shape="873.75,868.90 873.06,868.29 872.60,866.87"/>
    </edge>
    <edge id=":1686591002_2" function="internal">
        <lane id=":1686591002_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.14" shape="872.55,867.01 872.60,866.87"/>
    </edge>
    <edge id=":1686591002_3" function="internal">
        <lane id=":1686591002_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="872.55,867.01 873.76,866.13 874.68,866.04"/>
    </edge>
    <edge id=":1686591002_5" function="internal">
        <lane id=":1686591002_5_0" index="0" speed="13.89" length="2.41" shape="874.68,866.04 875.31,866.71 875.65,868.16"/>
    </edge>
    <edge id=":1686591010_0" function="internal">
        <lane id=":1686591010_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="5.59" shape="1628.47,974.21 1633.63,976.36"/>
    </edge>
    <edge id=":1686591010_1" function="internal">
        <lane id=":1686591010_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="5.46" shape="1627.15,977.23 1632.15,979.30"/>
        <lane id=":1686591010_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="5.46" shape="1625.83,980.26 1630.85,982.34"/>
        <lane id=":1686591010_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="5.46" shape="1624.51,983.28 1629.56,985.37"/>
        <lane id=":1686591010_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="5.46" shape="1623.19,986.31 1628.26,988.41"/>
        <lane id=":1686591010_1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="5.46" shape="1621.87,989.33 1626.97,991.44"/>
    </edge>
    <edge id=":1686591015_0" function="internal">
        <lane id=":1686591015_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.28" shape="831.78,985.97 831.75,986.05 831.73,986.10 831.72,986.16 831.70,986.24"/>
    </edge>
    <edge id=":1686591015_1" function="internal">
        <lane id=":1686591015_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="831.78,985.97 830.57,986.84 829.65,986.94"/>
    </edge>
    <edge id=":1686591015_4" function="internal">
        <lane id=":1686591015_4_0" index="0" speed="13.89" length="2.41" shape="829.65,986.94 829.02,986.26 828.68,984.82"/>
    </edge>
    <edge id=":1686591015_2" function="internal">
        <lane id=":1686591015_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.86" shape="828.46,985.64 828.50,985.39 828.54,985.22 828.60,985.06 828.68,984.82"/>
    </edge>
    <edge id=":1686591015_3" function="internal">
        <lane id=":1686591015_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="828.46,985.64 829.49,984.57 830.38,984.32"/>
    </edge>
    <edge id=":1686591015_5" function="internal">
        <lane id=":1686591015_5_0" index="0" speed="13.89" length="2.41" shape="830.38,984.32 831.11,984.87 831.70,986.24"/>
    </edge>
    <edge id=":17588983_0" function="internal">
        <lane id=":17588983_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1888.22,-1.04 1889.64,-1.48 1890.54,-1.28 1890.92,-0.44 1890.78,1.04"/>
    </edge>
    <edge id=":176887337_0" function="internal">
        <lane id=":176887337_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="8.27" shape="1166.47,1104.61 1165.61,1103.64 1164.09,1102.80 1161.89,1102.09 1159.03,1101.51"/>
    </edge>
    <edge id=":176887337_1" function="internal">
        <lane id=":176887337_1_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="10.60" shape="1166.47,1104.61 1162.19,1094.92"/>
    </edge>
    <edge id=":176887337_2" function="internal">
        <lane id=":176887337_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.08" shape="1166.47,1104.61 1166.65,1103.14 1167.00,1102.66"/>
    </edge>
    <edge id=":176887337_9" function="internal">
        <lane id=":176887337_9_0" index="0" speed="13.89" length="2.74" shape="1167.00,1102.66 1167.20,1102.39 1168.12,1102.39 1169.42,1103.12"/>
    </edge>
    <edge id=":176887337_3" function="internal">
        <lane id=":176887337_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="10.35" shape="1165.24,1093.65 1169.42,1103.12"/>
    </edge>
    <edge id=":176887337_4" function="internal">
        <lane id=":176887337_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="13.88" shape="1165.24,1093.65 1166.33,1097.71 1165.66,1100.37 1163.22,1101.64 1159.03,1101.51"/>
    </edge>
    <edge id=":176887337_5" function="internal">
        <lane id=":176887337_5_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1165.24,1093.65 1164.95,1095.11 1164.35,1095.81 1163.43,1095.74 1162.19,1094.92"/>
    </edge>
    <edge id=":176887337_6" function="internal">
        <lane id=":176887337_6_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.90" shape="1159.55,1098.25 1161.34,1098.31 1162.37,1097.77 1162.66,1096.64 1162.19,1094.92"/>
    </edge>
    <edge id=":176887337_7" function="internal">
        <lane id=":176887337_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="11.35" shape="1159.55,1098.25 1163.19,1099.05 1166.05,1100.12 1168.12,1101.48 1169.42,1103.12"/>
    </edge>
    <edge id=":176887337_8" function="internal">
        <lane id=":176887337_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.54" shape="1159.55,1098.25 1160.64,1099.27 1160.92,1100.15 1160.85,1100.25"/>
    </edge>
    <edge id=":176887337_10" function="internal">
        <lane id=":176887337_10_0" index="0" speed="13.89" length="2.28" shape="1160.85,1100.25 1160.38,1100.90 1159.03,1101.51"/>
    </edge>
    <edge id=":176888372_0" function="internal">
        <lane id=":176888372_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.09" shape="1916.02,1078.62 1911.93,1083.12"/>
        <lane id=":176888372_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.09" shape="1913.58,1076.40 1909.48,1080.92"/>
    </edge>
    <edge id=":176888372_2" function="internal">
        <lane id=":176888372_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.84" shape="1913.58,1076.40 1912.13,1076.76 1911.25,1076.51 1911.09,1076.11"/>
    </edge>
    <edge id=":176888372_6" function="internal">
        <lane id=":176888372_6_0" index="0" speed="27.78" length="1.98" shape="1911.09,1076.11 1910.91,1075.65 1911.14,1074.18"/>
    </edge>
    <edge id=":176888372_3" function="internal">
        <lane id=":176888372_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.23" shape="1902.11,1074.30 1903.79,1073.20 1905.40,1073.12 1907.00,1073.05 1908.70,1071.96"/>
        <lane id=":176888372_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.23" shape="1904.57,1076.51 1906.24,1075.41 1907.84,1075.34 1909.45,1075.26 1911.14,1074.18"/>
    </edge>
    <edge id=":176888372_5" function="internal">
        <lane id=":176888372_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1907.02,1078.71 1908.46,1078.34 1909.35,1078.59"/>
    </edge>
    <edge id=":176888372_7" function="internal">
        <lane id=":176888372_7_0" index="0" speed="27.78" length="2.41" shape="1909.35,1078.59 1909.69,1079.45 1909.48,1080.92"/>
    </edge>
    <edge id=":176888378_0" function="internal">
        <lane id=":176888378_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.21" shape="1868.02,1133.70 1867.95,1133.78"/>
        <lane id=":176888378_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.21" shape="1865.49,1131.58 1865.30,1131.83"/>
    </edge>
    <edge id=":176888378_2" function="internal">
        <lane id=":176888378_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1865.49,1131.58 1864.06,1132.00 1863.16,1131.78"/>
    </edge>
    <edge id=":176888378_7" function="internal">
        <lane id=":176888378_7_0" index="0" speed="27.78" length="2.41" shape="1863.16,1131.78 1862.80,1130.94 1862.96,1129.46"/>
    </edge>
    <edge id=":176888378_3" function="internal">
        <lane id=":176888378_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.73" shape="1857.32,1125.96 1857.90,1125.22"/>
        <lane id=":176888378_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.73" shape="1859.98,1127.92 1860.43,1127.34"/>
        <lane id=":176888378_3_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.73" shape="1862.64,1129.87 1862.96,1129.46"/>
    </edge>
    <edge id=":176888378_6" function="internal">
        <lane id=":176888378_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1862.64,1129.87 1864.03,1129.36 1864.94,1129.52"/>
    </edge>
    <edge id=":176888378_8" function="internal">
        <lane id=":176888378_8_0" index="0" speed="27.78" length="2.41" shape="1864.94,1129.52 1865.36,1130.34 1865.30,1131.83"/>
    </edge>
    <edge id=":176888410_0" function="internal">
        <lane id=":176888410_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="2.68" shape="1920.38,1073.85 1920.25,1074.32 1920.69,1074.68 1921.43,1075.00 1922.18,1075.33"/>
    </edge>
    <edge id=":176888410_1" function="internal">
        <lane id=":176888410_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.27" shape="1920.38,1073.85 1916.15,1078.47"/>
        <lane id=":176888410_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.27" shape="1917.95,1071.62 1913.71,1076.25"/>
    </edge>
    <edge id=":176888410_3" function="internal">
        <lane id=":176888410_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1917.95,1071.62 1916.50,1071.97 1915.62,1071.71"/>
    </edge>
    <edge id=":176888410_11" function="internal">
        <lane id=":176888410_11_0" index="0" speed="27.78" length="2.41" shape="1915.62,1071.71 1915.29,1070.85 1915.52,1069.38"/>
    </edge>
    <edge id=":176888410_4" function="internal">
        <lane id=":176888410_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="6.29" shape="1907.07,1067.18 1909.17,1067.74 1910.88,1067.93 1912.18,1067.73 1913.09,1067.14"/>
    </edge>
    <edge id=":176888410_5" function="internal">
        <lane id=":176888410_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.22" shape="1907.07,1067.18 1912.25,1069.25 1916.04,1071.36 1919.11,1073.42 1922.18,1075.33"/>
    </edge>
    <edge id=":176888410_6" function="internal">
        <lane id=":176888410_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="10.90" shape="1906.04,1070.31 1910.29,1071.93 1912.99,1073.46 1914.13,1074.90 1913.71,1076.25"/>
    </edge>
    <edge id=":176888410_7" function="internal">
        <lane id=":176888410_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.31" shape="1908.83,1071.81 1913.09,1067.14"/>
        <lane id=":176888410_7_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.31" shape="1911.27,1074.03 1915.52,1069.38"/>
    </edge>
    <edge id=":176888410_9" function="internal">
        <lane id=":176888410_9_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.70" shape="1911.27,1074.03 1913.02,1072.94 1914.66,1072.84"/>
    </edge>
    <edge id=":176888410_10" function="internal">
        <lane id=":176888410_10_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1911.27,1074.03 1912.72,1073.67 1913.60,1073.92"/>
    </edge>
    <edge id=":176888410_12" function="internal">
        <lane id=":176888410_12_0" index="0" speed="25.00" length="8.01" shape="1914.66,1072.84 1915.42,1072.80 1918.47,1073.59 1922.18,1075.33"/>
    </edge>
    <edge id=":176888410_13" function="internal">
        <lane id=":176888410_13_0" index="0" speed="27.78" length="2.41" shape="1913.60,1073.92 1913.94,1074.78 1913.71,1076.25"/>
    </edge>
    <edge id=":1833689906_0" function="internal">
        <lane id=":1833689906_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.55" shape="1783.08,1015.73 1779.57,1018.36"/>
        <lane id=":1833689906_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.55" shape="1783.08,1015.73 1782.28,1015.59 1781.73,1015.49 1781.19,1015.36 1780.41,1015.16"/>
    </edge>
    <edge id=":1833689906_2" function="internal">
        <lane id=":1833689906_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1783.08,1015.73 1781.99,1014.71 1781.71,1013.83"/>
    </edge>
    <edge id=":1833689906_5" function="internal">
        <lane id=":1833689906_5_0" index="0" speed="27.78" length="2.41" shape="1781.71,1013.83 1782.26,1013.08 1783.61,1012.47"/>
    </edge>
    <edge id=":1833689906_3" function="internal">
        <lane id=":1833689906_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.01" shape="1782.07,1008.77 1783.61,1012.47"/>
    </edge>
    <edge id=":1833689906_4" function="internal">
        <lane id=":1833689906_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1781.24,1011.97 1782.23,1013.08 1782.42,1013.98"/>
    </edge>
    <edge id=":1833689906_6" function="internal">
        <lane id=":1833689906_6_0" index="0" speed="27.78" length="2.41" shape="1782.42,1013.98 1781.81,1014.68 1780.41,1015.16"/>
    </edge>
    <edge id=":1837309506_0" function="internal">
        <lane id=":1837309506_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.18" shape="1078.93,1131.77 1078.28,1130.47 1077.39,1129.76 1076.25,1129.64 1074.88,1130.09"/>
    </edge>
    <edge id=":1837309506_1" function="internal">
        <lane id=":1837309506_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="10.26" shape="1078.93,1131.77 1078.31,1128.87 1078.53,1126.39 1079.60,1124.35 1081.52,1122.74"/>
    </edge>
    <edge id=":1837309506_2" function="internal">
        <lane id=":1837309506_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1078.93,1131.77 1079.32,1130.33 1079.97,1129.68 1080.88,1129.81 1082.06,1130.72"/>
    </edge>
    <edge id=":1837309506_3" function="internal">
        <lane id=":1837309506_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.74" shape="1083.21,1125.58 1082.24,1126.43 1081.73,1127.58 1081.67,1129.01 1082.06,1130.72"/>
    </edge>
    <edge id=":1837309506_4" function="internal">
        <lane id=":1837309506_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.48" shape="1083.21,1125.58 1074.88,1130.09"/>
    </edge>
    <edge id=":1837309506_5" function="internal">
        <lane id=":1837309506_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.54" shape="1083.21,1125.58 1081.73,1125.50 1080.95,1125.01 1080.94,1124.88"/>
    </edge>
    <edge id=":1837309506_9" function="internal">
        <lane id=":1837309506_9_0" index="0" speed="13.89" length="2.28" shape="1080.94,1124.88 1080.88,1124.09 1081.52,1122.74"/>
    </edge>
    <edge id=":1837309506_6" function="internal">
        <lane id=":1837309506_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.23" shape="1073.40,1127.14 1081.52,1122.74"/>
    </edge>
    <edge id=":1837309506_7" function="internal">
        <lane id=":1837309506_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.12" shape="1073.40,1127.14 1076.34,1126.17 1078.35,1126.39"/>
    </edge>
    <edge id=":1837309506_8" function="internal">
        <lane id=":1837309506_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1073.40,1127.14 1074.88,1127.33 1075.62,1127.88"/>
    </edge>
    <edge id=":1837309506_10" function="internal">
        <lane id=":1837309506_10_0" index="0" speed="13.89" length="5.94" shape="1078.35,1126.39 1078.76,1126.44 1080.67,1127.95 1082.06,1130.72"/>
    </edge>
    <edge id=":1837309506_11" function="internal">
        <lane id=":1837309506_11_0" index="0" speed="13.89" length="2.41" shape="1075.62,1127.88 1075.62,1128.80 1074.88,1130.09"/>
    </edge>
    <edge id=":1837309537_0" function="internal">
        <lane id=":1837309537_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="557.03,1300.39 556.28,1301.67 555.48,1302.14 554.63,1301.78 553.73,1300.59"/>
    </edge>
    <edge id=":1837309580_0" function="internal">
        <lane id=":1837309580_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="10.06" shape="1047.44,1410.76 1045.24,1412.82 1043.60,1414.21 1042.40,1415.84 1041.54,1418.58"/>
    </edge>
    <edge id=":1837309580_1" function="internal">
        <lane id=":1837309580_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="15.47" shape="1047.44,1410.76 1043.73,1413.89 1040.89,1414.40 1038.91,1412.29 1037.80,1407.58"/>
    </edge>
    <edge id=":1837309580_2" function="internal">
        <lane id=":1837309580_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1047.44,1410.76 1045.99,1411.11 1045.11,1410.84 1044.79,1409.98 1045.03,1408.51"/>
    </edge>
    <edge id=":1837309580_3" function="internal">
        <lane id=":1837309580_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="6.34" shape="1041.08,1407.20 1041.53,1409.14 1042.34,1410.00 1043.51,1409.79 1045.03,1408.51"/>
    </edge>
    <edge id=":1837309580_4" function="internal">
        <lane id=":1837309580_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="11.46" shape="1041.08,1407.20 1041.52,1410.39 1041.89,1412.92 1041.96,1415.43 1041.54,1418.58"/>
    </edge>
    <edge id=":1837309580_5" function="internal">
        <lane id=":1837309580_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1041.08,1407.20 1040.40,1408.53 1039.62,1409.03"/>
    </edge>
    <edge id=":1837309580_9" function="internal">
        <lane id=":1837309580_9_0" index="0" speed="13.89" length="2.41" shape="1039.62,1409.03 1038.76,1408.71 1037.80,1407.58"/>
    </edge>
    <edge id=":1837309580_6" function="internal">
        <lane id=":1837309580_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="10.45" shape="1038.31,1417.93 1038.72,1414.94 1038.63,1412.78 1038.25,1410.60 1037.80,1407.58"/>
    </edge>
    <edge id=":1837309580_7" function="internal">
        <lane id=":1837309580_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="11.81" shape="1038.31,1417.93 1039.29,1414.91 1040.76,1412.75 1042.68,1410.84 1045.03,1408.51"/>
    </edge>
    <edge id=":1837309580_8" function="internal">
        <lane id=":1837309580_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1038.31,1417.93 1039.36,1416.88 1040.25,1416.64"/>
    </edge>
    <edge id=":1837309580_10" function="internal">
        <lane id=":1837309580_10_0" index="0" speed="13.89" length="2.41" shape="1040.25,1416.64 1040.98,1417.21 1041.54,1418.58"/>
    </edge>
    <edge id=":1837309745_0" function="internal">
        <lane id=":1837309745_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1199.38,2286.87 1198.43,2288.01 1197.56,2288.33 1196.79,2287.83 1196.10,2286.51"/>
    </edge>
    <edge id=":1841976571_0" function="internal">
        <lane id=":1841976571_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="4.82" shape="1732.56,1956.78 1731.85,1958.08 1731.06,1958.56 1730.20,1958.22 1729.28,1957.06"/>
    </edge>
    <edge id=":1842086439_0" function="internal">
        <lane id=":1842086439_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1737.93,327.99 1739.21,327.24 1740.13,327.23 1740.69,327.96 1740.89,329.43"/>
    </edge>
    <edge id=":1842086442_0" function="internal">
        <lane id=":1842086442_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1564.35,370.64 1565.54,369.76 1566.46,369.65 1567.10,370.31 1567.45,371.76"/>
    </edge>
    <edge id=":1842086536_0" function="internal">
        <lane id=":1842086536_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1658.40,765.81 1659.68,765.05 1660.60,765.03 1661.17,765.76 1661.38,767.23"/>
    </edge>
    <edge id=":1842086571_0" function="internal">
        <lane id=":1842086571_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.99" shape="1762.25,1013.85 1759.65,1012.63 1758.20,1011.08 1756.76,1009.52 1754.16,1008.29"/>
    </edge>
    <edge id=":1842086571_1" function="internal">
        <lane id=":1842086571_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="4.76" shape="1763.08,1010.65 1760.79,1009.62 1759.30,1007.93"/>
    </edge>
    <edge id=":1842086571_2" function="internal">
        <lane id=":1842086571_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1763.08,1010.65 1762.09,1009.54 1761.90,1008.64"/>
    </edge>
    <edge id=":1842086571_9" function="internal">
        <lane id=":1842086571_9_0" index="0" speed="20.84" length="5.46" shape="1759.30,1007.93 1758.61,1005.59 1758.71,1002.58"/>
    </edge>
    <edge id=":1842086571_10" function="internal">
        <lane id=":1842086571_10_0" index="0" speed="27.78" length="2.41" shape="1761.90,1008.64 1762.51,1007.95 1763.91,1007.46"/>
    </edge>
    <edge id=":1842086571_3" function="internal">
        <lane id=":1842086571_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="3.27" shape="1761.99,1002.97 1762.22,1003.55 1762.95,1003.89 1763.89,1004.10 1764.75,1004.27"/>
    </edge>
    <edge id=":1842086571_4" function="internal">
        <lane id=":1842086571_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="11.09" shape="1761.99,1002.97 1761.10,1005.98 1759.50,1007.87 1757.19,1008.64 1754.16,1008.29"/>
    </edge>
    <edge id=":1842086571_5" function="internal">
        <lane id=":1842086571_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="1761.99,1002.97 1761.02,1004.10 1760.15,1004.41 1759.38,1003.91 1758.71,1002.58"/>
    </edge>
    <edge id=":1842086571_6" function="internal">
        <lane id=":1842086571_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.23" shape="1755.02,1005.10 1756.44,1005.26 1757.53,1004.90 1758.29,1004.00 1758.71,1002.58"/>
    </edge>
    <edge id=":1842086571_7" function="internal">
        <lane id=":1842086571_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.20" shape="1755.02,1005.10 1763.91,1007.46"/>
    </edge>
    <edge id=":1842086571_8" function="internal">
        <lane id=":1842086571_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.74" shape="1755.02,1005.10 1756.00,1006.22 1756.19,1007.12 1755.96,1007.37"/>
    </edge>
    <edge id=":1842086571_11" function="internal">
        <lane id=":1842086571_11_0" index="0" speed="27.78" length="2.08" shape="1755.96,1007.37 1755.57,1007.81 1754.16,1008.29"/>
    </edge>
    <edge id=":1842086610_0" function="internal">
        <lane id=":1842086610_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="4.19" shape="2149.16,1234.91 2150.17,1235.64 2150.87,1236.12 2151.60,1236.56 2152.67,1237.20"/>
    </edge>
    <edge id=":1842086610_1" function="internal">
        <lane id=":1842086610_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="4.53" shape="2147.29,1237.64 2150.97,1240.03"/>
        <lane id=":1842086610_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="4.53" shape="2145.53,1240.43 2149.27,1242.86"/>
        <lane id=":1842086610_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="4.53" shape="2143.77,1243.22 2147.57,1245.68"/>
        <lane id=":1842086610_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="4.53" shape="2142.00,1246.01 2145.87,1248.51"/>
        <lane id=":1842086610_1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="4.53" shape="2140.24,1248.80 2144.17,1251.34"/>
    </edge>
    <edge id=":1963997432_0" function="internal">
        <lane id=":1963997432_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.24" shape="1414.55,867.67 1413.93,867.45 1413.49,867.31 1413.05,867.20 1412.41,867.04"/>
    </edge>
    <edge id=":1963997432_1" function="internal">
        <lane id=":1963997432_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="1414.55,867.67 1413.66,866.48 1413.55,865.57 1414.11,865.02"/>
    </edge>
    <edge id=":1963997432_4" function="internal">
        <lane id=":1963997432_4_0" index="0" speed="27.78" length="1.63" shape="1414.11,865.02 1414.22,864.93 1415.66,864.56"/>
    </edge>
    <edge id=":1963997432_2" function="internal">
        <lane id=":1963997432_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.28" shape="1413.98,860.63 1415.66,864.56"/>
    </edge>
    <edge id=":1963997432_3" function="internal">
        <lane id=":1963997432_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.51" shape="1413.19,863.83 1414.20,864.93 1414.40,865.83 1414.34,865.91"/>
    </edge>
    <edge id=":1963997432_5" function="internal">
        <lane id=":1963997432_5_0" index="0" speed="27.78" length="2.31" shape="1414.34,865.91 1413.81,866.53 1412.41,867.04"/>
    </edge>
    <edge id=":25583608_0" function="internal">
        <lane id=":25583608_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="12.50" shape="884.95,844.29 883.59,844.97 882.19,846.98 880.76,850.32 879.30,855.00"/>
    </edge>
    <edge id=":25583608_1" function="internal">
        <lane id=":25583608_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.49" shape="884.95,844.29 881.52,844.08 878.35,843.75 874.86,843.93 870.47,845.23"/>
        <lane id=":25583608_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.49" shape="884.95,844.29 881.42,843.56 877.96,842.13 874.07,841.24 869.22,842.18"/>
    </edge>
    <edge id=":25583608_3" function="internal">
        <lane id=":25583608_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="884.95,844.29 883.70,843.48 883.28,842.66 883.68,841.83 884.91,840.99"/>
    </edge>
    <edge id=":25583608_4" function="internal">
        <lane id=":25583608_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="6.19" shape="876.12,854.12 876.40,852.22 875.97,851.12 874.83,850.83 872.98,851.34"/>
    </edge>
    <edge id=":25583608_5" function="internal">
        <lane id=":25583608_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="10.61" shape="876.12,854.12 876.74,850.52 876.21,848.35 874.54,847.60 871.73,848.28"/>
    </edge>
    <edge id=":25583608_6" function="internal">
        <lane id=":25583608_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="19.24" shape="876.12,854.12 878.36,846.95 880.57,841.82 882.74,838.74 884.87,837.69"/>
    </edge>
    <edge id=":25583608_7" function="internal">
        <lane id=":25583608_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="16.63" shape="876.12,854.12 878.02,848.40 880.12,844.30 882.42,841.84 884.91,840.99"/>
    </edge>
    <edge id=":25583608_8" function="internal">
        <lane id=":25583608_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="876.12,854.12 877.25,853.14 878.15,852.97 878.84,853.58 879.30,855.00"/>
    </edge>
    <edge id=":25583610_0" function="internal">
        <lane id=":25583610_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.07" shape="823.51,1018.59 823.26,1017.21 822.63,1016.26 821.62,1015.76 820.22,1015.68"/>
    </edge>
    <edge id=":25583610_1" function="internal">
        <lane id=":25583610_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.25" shape="823.51,1018.59 823.42,1015.85 823.43,1013.96 823.63,1012.09 824.09,1009.39"/>
    </edge>
    <edge id=":25583610_2" function="internal">
        <lane id=":25583610_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="823.51,1018.59 824.29,1017.33 825.10,1016.89"/>
    </edge>
    <edge id=":25583610_9" function="internal">
        <lane id=":25583610_9_0" index="0" speed="13.89" length="2.41" shape="825.10,1016.89 825.94,1017.27 826.80,1018.49"/>
    </edge>
    <edge id=":25583610_3" function="internal">
        <lane id=":25583610_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="8.55" shape="827.34,1009.99 826.91,1012.48 826.73,1014.21 826.72,1015.95 826.80,1018.49"/>
    </edge>
    <edge id=":25583610_4" function="internal">
        <lane id=":25583610_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.66" shape="827.34,1009.99 826.54,1012.27 825.09,1013.98"/>
    </edge>
    <edge id=":25583610_5" function="internal">
        <lane id=":25583610_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="827.34,1009.99 826.30,1011.06 825.42,1011.31"/>
    </edge>
    <edge id=":25583610_10" function="internal">
        <lane id=":25583610_10_0" index="0" speed="13.89" length="5.21" shape="825.09,1013.98 822.98,1015.12 820.22,1015.68"/>
    </edge>
    <edge id=":25583610_11" function="internal">
        <lane id=":25583610_11_0" index="0" speed="13.89" length="2.41" shape="825.42,1011.31 824.68,1010.76 824.09,1009.39"/>
    </edge>
    <edge id=":25583610_6" function="internal">
        <lane id=":25583610_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="5.55" shape="819.92,1012.40 821.56,1012.08 822.81,1011.48 823.65,1010.58 824.09,1009.39"/>
    </edge>
    <edge id=":25583610_7" function="internal">
        <lane id=":25583610_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="10.63" shape="819.92,1012.40 822.85,1012.55 824.98,1013.61 826.30,1015.59 826.80,1018.49"/>
    </edge>
    <edge id=":25583610_8" function="internal">
        <lane id=":25583610_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="819.92,1012.40 821.23,1013.11 821.71,1013.89 821.38,1014.75 820.22,1015.68"/>
    </edge>
    <edge id=":25583704_0" function="internal">
        <lane id=":25583704_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="8.06" shape="1864.09,1144.65 1861.37,1143.70 1859.21,1143.38 1857.62,1143.68 1856.60,1144.61"/>
    </edge>
    <edge id=":25583704_1" function="internal">
        <lane id=":25583704_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="17.74" shape="1864.09,1144.65 1859.34,1142.35 1856.30,1140.36 1853.31,1138.27 1848.70,1135.67"/>
        <lane id=":25583704_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="17.74" shape="1865.36,1141.60 1860.68,1139.34 1857.68,1137.37 1854.73,1135.29 1850.18,1132.72"/>
    </edge>
    <edge id=":25583704_3" function="internal">
        <lane id=":25583704_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.92" shape="1866.64,1138.56 1862.01,1136.23 1859.21,1133.88 1858.23,1131.52 1859.08,1129.14"/>
    </edge>
    <edge id=":25583704_4" function="internal">
        <lane id=":25583704_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="10.51" shape="1866.64,1138.56 1863.35,1136.84 1861.44,1135.03 1860.90,1133.11 1861.73,1131.10"/>
    </edge>
    <edge id=":25583704_5" function="internal">
        <lane id=":25583704_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="14.28" shape="1867.05,1135.01 1864.00,1138.32 1861.21,1140.34 1858.72,1142.10 1856.60,1144.61"/>
    </edge>
    <edge id=":25583704_6" function="internal">
        <lane id=":25583704_6_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="1.88" shape="1864.39,1133.05 1862.94,1134.24"/>
    </edge>
    <edge id=":25583704_7" function="internal">
        <lane id=":25583704_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.81" shape="1864.39,1133.05 1862.99,1133.56 1862.67,1133.51"/>
    </edge>
    <edge id=":25583704_11" function="internal">
        <lane id=":25583704_11_0" index="0" speed="25.00" length="13.50" shape="1862.94,1134.24 1862.13,1134.90 1859.01,1135.45 1855.03,1134.73 1850.18,1132.72"/>
    </edge>
    <edge id=":25583704_12" function="internal">
        <lane id=":25583704_12_0" index="0" speed="27.78" length="3.01" shape="1862.67,1133.51 1862.09,1133.41 1861.67,1132.58 1861.73,1131.10"/>
    </edge>
    <edge id=":25583704_8" function="internal">
        <lane id=":25583704_8_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="9.93" shape="1853.77,1142.92 1854.26,1141.11 1853.58,1139.29 1851.73,1137.48 1848.70,1135.67"/>
    </edge>
    <edge id=":25583704_9" function="internal">
        <lane id=":25583704_9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="16.28" shape="1853.77,1142.92 1854.60,1139.55 1854.28,1135.85 1854.37,1131.75 1856.42,1127.19"/>
    </edge>
    <edge id=":25583704_10" function="internal">
        <lane id=":25583704_10_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.88" shape="1853.77,1142.92 1855.11,1142.28 1856.03,1142.35 1856.28,1142.74"/>
    </edge>
    <edge id=":25583704_13" function="internal">
        <lane id=":25583704_13_0" index="0" speed="22.22" length="1.94" shape="1856.28,1142.74 1856.52,1143.12 1856.60,1144.61"/>
    </edge>
    <edge id=":27414281#1-AddedOnRampNode_0" function="internal">
        <lane id=":27414281#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="322.97,1201.57 320.40,1203.12"/>
        <lane id=":27414281#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="321.31,1198.72 318.75,1200.27"/>
        <lane id=":27414281#1-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="319.66,1195.86 317.09,1197.41"/>
        <lane id=":27414281#1-AddedOnRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="318.01,1193.00 315.44,1194.56"/>
        <lane id=":27414281#1-AddedOnRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="316.35,1190.15 313.78,1191.70"/>
    </edge>
    <edge id=":27414342#1-AddedOnRampNode_0" function="internal">
        <lane id=":27414342#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.00" shape="828.64,893.58 831.57,892.98"/>
    </edge>
    <edge id=":2817031966_0" function="internal">
        <lane id=":2817031966_0_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="0.31" shape="1604.49,1093.49 1604.40,1093.78"/>
    </edge>
    <edge id=":2817031966_1" function="internal">
        <lane id=":2817031966_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1604.49,1093.49 1603.35,1094.44 1602.44,1094.61"/>
    </edge>
    <edge id=":2817031966_4" function="internal">
        <lane id=":2817031966_4_0" index="0" speed="13.89" length="2.41" shape="1602.44,1094.61 1601.77,1093.98 1601.32,1092.56"/>
    </edge>
    <edge id=":2817031966_2" function="internal">
        <lane id=":2817031966_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="0.21" shape="1601.26,1092.76 1601.32,1092.56"/>
    </edge>
    <edge id=":2817031966_3" function="internal">
        <lane id=":2817031966_3_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="2.41" shape="1601.26,1092.76 1602.43,1091.84 1603.34,1091.70"/>
    </edge>
    <edge id=":2817031966_5" function="internal">
        <lane id=":2817031966_5_0" index="0" speed="5.56" length="2.41" shape="1603.34,1091.70 1604.00,1092.35 1604.40,1093.78"/>
    </edge>
    <edge id=":300940491_0" function="internal">
        <lane id=":300940491_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="14.59" shape="648.29,1122.00 647.10,1118.47 645.93,1115.01 645.13,1111.52 645.03,1107.89"/>
    </edge>
    <edge id=":300940491_1" function="internal">
        <lane id=":300940491_1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="2.41" shape="648.29,1122.00 648.72,1120.57 649.39,1119.94"/>
    </edge>
    <edge id=":300940491_4" function="internal">
        <lane id=":300940491_4_0" index="0" speed="5.56" length="2.41" shape="649.39,1119.94 650.30,1120.10 651.45,1121.05"/>
    </edge>
    <edge id=":300940491_2" function="internal">
        <lane id=":300940491_2_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="13.32" shape="648.32,1108.22 648.39,1111.65 649.16,1114.70 650.28,1117.72 651.45,1121.05"/>
    </edge>
    <edge id=":300940491_3" function="internal">
        <lane id=":300940491_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.23" shape="648.32,1108.22 647.37,1109.37 646.68,1109.63"/>
    </edge>
    <edge id=":300940491_5" function="internal">
        <lane id=":300940491_5_0" index="0" speed="13.89" length="2.59" shape="646.68,1109.63 646.51,1109.70 645.73,1109.20 645.03,1107.89"/>
    </edge>
    <edge id=":300942440_0" function="internal">
        <lane id=":300942440_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="5.82" shape="1051.39,903.12 1049.66,903.18 1048.48,903.25 1047.31,903.36 1045.59,903.57"/>
    </edge>
    <edge id=":300942440_1" function="internal">
        <lane id=":300942440_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="6.28" shape="1051.27,899.82 1045.27,900.31"/>
        <lane id=":300942440_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="6.28" shape="1051.16,896.52 1045.03,897.02"/>
        <lane id=":300942440_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="6.28" shape="1051.04,893.22 1044.79,893.73"/>
        <lane id=":300942440_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="6.28" shape="1050.93,889.92 1044.54,890.44"/>
        <lane id=":300942440_1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="6.28" shape="1050.81,886.62 1044.30,887.15"/>
    </edge>
    <edge id=":300942514_0" function="internal">
        <lane id=":300942514_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.48" shape="549.59,1069.76 549.32,1069.91"/>
        <lane id=":300942514_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.48" shape="548.00,1066.87 547.66,1067.06"/>
        <lane id=":300942514_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.48" shape="546.41,1063.97 545.99,1064.21"/>
        <lane id=":300942514_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.48" shape="544.82,1061.08 544.33,1061.36"/>
        <lane id=":300942514_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.48" shape="543.23,1058.19 542.66,1058.51"/>
    </edge>
    <edge id=":300942792_0" function="internal">
        <lane id=":300942792_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.69" shape="819.59,973.86 817.99,974.39 816.86,974.62 815.70,974.74 814.02,974.95"/>
    </edge>
    <edge id=":300942792_1" function="internal">
        <lane id=":300942792_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="4.96" shape="818.44,970.76 817.06,971.24 816.07,971.46 815.07,971.58 813.60,971.73"/>
    </edge>
    <edge id=":300942901_0" function="internal">
        <lane id=":300942901_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="775.48,974.77 775.48,974.77"/>
    </edge>
    <edge id=":300942905_0" function="internal">
        <lane id=":300942905_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="674.00,947.63 673.72,947.51"/>
    </edge>
    <edge id=":300943297_0" function="internal">
        <lane id=":300943297_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="8.14" shape="583.11,1165.70 581.29,1164.31 579.55,1163.99 577.80,1163.68 575.96,1162.30"/>
    </edge>
    <edge id=":300943297_1" function="internal">
        <lane id=":300943297_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="4.82" shape="583.11,1165.70 582.96,1164.22 583.33,1163.38 584.23,1163.17 585.66,1163.60"/>
    </edge>
    <edge id=":300943297_2" function="internal">
        <lane id=":300943297_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="8.64" shape="587.90,1155.71 586.27,1158.38 585.35,1160.58 585.15,1162.32 585.66,1163.60"/>
    </edge>
    <edge id=":300943297_3" function="internal">
        <lane id=":300943297_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="12.17" shape="587.90,1155.71 585.09,1159.23 582.59,1161.14 580.39,1161.46 578.49,1160.17"/>
    </edge>
    <edge id=":300943297_4" function="internal">
        <lane id=":300943297_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="8.17" shape="583.54,1155.93 584.59,1157.98 584.61,1159.75 584.61,1161.53 585.66,1163.60"/>
    </edge>
    <edge id=":300943297_5" function="internal">
        <lane id=":300943297_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="581.01,1158.05 581.18,1159.53 580.81,1160.37 579.91,1160.59 578.49,1160.17"/>
    </edge>
    <edge id=":300943712_0" function="internal">
        <lane id=":300943712_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.34" shape="572.82,1158.56 571.42,1156.84 570.52,1155.61 569.68,1154.34 568.43,1152.50"/>
        <lane id=":300943712_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.34" shape="575.35,1156.44 574.00,1154.78 573.15,1153.60 572.34,1152.38 571.14,1150.61"/>
    </edge>
    <edge id=":300943712_2" function="internal">
        <lane id=":300943712_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="2.02" shape="575.35,1156.44 575.86,1154.73 575.98,1154.52"/>
    </edge>
    <edge id=":300943712_3" function="internal">
        <lane id=":300943712_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="575.35,1156.44 575.18,1154.96 575.55,1154.11"/>
    </edge>
    <edge id=":300943712_8" function="internal">
        <lane id=":300943712_8_0" index="0" speed="25.00" length="9.13" shape="575.98,1154.52 577.67,1151.66 579.70,1148.58 580.90,1146.84"/>
    </edge>
    <edge id=":300943712_9" function="internal">
        <lane id=":300943712_9_0" index="0" speed="27.78" length="2.41" shape="575.55,1154.11 576.45,1153.90 577.87,1154.31"/>
    </edge>
    <edge id=":300943712_4" function="internal">
        <lane id=":300943712_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.51" shape="576.56,1146.85 577.65,1148.02 578.74,1148.41 579.82,1148.02 580.90,1146.84"/>
    </edge>
    <edge id=":300943712_5" function="internal">
        <lane id=":300943712_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.73" shape="576.56,1146.85 577.66,1148.47 578.39,1149.59 579.17,1150.67 580.40,1152.19"/>
        <lane id=":300943712_5_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.73" shape="573.85,1148.73 575.00,1150.42 575.77,1151.59 576.59,1152.73 577.87,1154.31"/>
    </edge>
    <edge id=":300943712_7" function="internal">
        <lane id=":300943712_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="573.85,1148.73 573.88,1150.22 573.44,1151.03"/>
    </edge>
    <edge id=":300943712_10" function="internal">
        <lane id=":300943712_10_0" index="0" speed="27.78" length="2.41" shape="573.44,1151.03 572.53,1151.16 571.14,1150.61"/>
    </edge>
    <edge id=":300944009_0" function="internal">
        <lane id=":300944009_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.26" shape="551.96,1074.20 551.73,1074.32"/>
    </edge>
    <edge id=":300944028_0" function="internal">
        <lane id=":300944028_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.30" shape="500.13,1098.64 499.87,1098.80"/>
        <lane id=":300944028_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.30" shape="498.46,1095.79 498.20,1095.95"/>
        <lane id=":300944028_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.30" shape="496.80,1092.94 496.54,1093.10"/>
        <lane id=":300944028_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.30" shape="495.14,1090.09 494.88,1090.24"/>
        <lane id=":300944028_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.30" shape="493.47,1087.25 493.22,1087.39"/>
    </edge>
    <edge id=":300944075_0" function="internal">
        <lane id=":300944075_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="501.43,1099.14 501.43,1099.14"/>
    </edge>
    <edge id=":300944078_0" function="internal">
        <lane id=":300944078_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="409.54,1151.48 406.91,1152.96"/>
        <lane id=":300944078_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="407.88,1148.63 405.26,1150.10"/>
        <lane id=":300944078_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="406.22,1145.77 403.60,1147.24"/>
        <lane id=":300944078_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="404.55,1142.92 401.95,1144.39"/>
        <lane id=":300944078_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="402.89,1140.07 400.30,1141.53"/>
    </edge>
    <edge id=":300944078_5" function="internal">
        <lane id=":300944078_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="3.04" shape="411.04,1154.05 408.56,1155.81"/>
    </edge>
    <edge id=":300944203_0" function="internal">
        <lane id=":300944203_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="5.06" shape="541.68,1115.42 540.68,1114.55 539.60,1114.18 538.43,1114.32 537.18,1114.98"/>
    </edge>
    <edge id=":300944203_1" function="internal">
        <lane id=":300944203_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.16" shape="541.68,1115.42 539.90,1113.30 538.73,1111.81 537.63,1110.26 536.08,1107.97"/>
        <lane id=":300944203_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.16" shape="544.20,1113.30 542.49,1111.25 541.36,1109.82 540.31,1108.33 538.81,1106.12"/>
    </edge>
    <edge id=":300944203_3" function="internal">
        <lane id=":300944203_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="544.20,1113.30 544.03,1111.82 544.40,1110.97"/>
    </edge>
    <edge id=":300944203_11" function="internal">
        <lane id=":300944203_11_0" index="0" speed="27.78" length="2.41" shape="544.40,1110.97 545.29,1110.76 546.72,1111.17"/>
    </edge>
    <edge id=":300944203_4" function="internal">
        <lane id=":300944203_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.45" shape="544.29,1102.44 545.66,1104.47 546.63,1105.84 547.67,1107.16 549.25,1109.04"/>
        <lane id=":300944203_4_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.45" shape="541.55,1104.28 542.98,1106.40 544.00,1107.83 545.08,1109.21 546.72,1111.17"/>
    </edge>
    <edge id=":300944203_6" function="internal">
        <lane id=":300944203_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="4.39" shape="541.55,1104.28 542.58,1106.89 542.36,1108.46"/>
    </edge>
    <edge id=":300944203_7" function="internal">
        <lane id=":300944203_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="541.55,1104.28 541.56,1105.77 541.10,1106.57"/>
    </edge>
    <edge id=":300944203_12" function="internal">
        <lane id=":300944203_12_0" index="0" speed="20.84" length="8.56" shape="542.36,1108.46 542.20,1109.54 540.40,1112.23 537.18,1114.98"/>
    </edge>
    <edge id=":300944203_13" function="internal">
        <lane id=":300944203_13_0" index="0" speed="27.78" length="2.41" shape="541.10,1106.57 540.19,1106.69 538.81,1106.12"/>
    </edge>
    <edge id=":300944203_8" function="internal">
        <lane id=":300944203_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="4.97" shape="535.28,1112.28 536.27,1111.35 536.73,1110.32 536.67,1109.19 536.08,1107.97"/>
    </edge>
    <edge id=":300944203_9" function="internal">
        <lane id=":300944203_9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="20.84" length="12.68" shape="535.28,1112.28 538.91,1110.16 542.02,1109.27 544.63,1109.60 546.72,1111.17"/>
    </edge>
    <edge id=":300944203_10" function="internal">
        <lane id=":300944203_10_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.82" shape="535.28,1112.28 536.77,1112.24 537.58,1112.68 537.72,1113.59 537.18,1114.98"/>
    </edge>
    <edge id=":300944210_0" function="internal">
        <lane id=":300944210_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="482.34,1010.38 482.55,1008.90 483.11,1008.17 484.04,1008.19 485.32,1008.94"/>
    </edge>
    <edge id=":300944378_0" function="internal">
        <lane id=":300944378_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="21.47" length="0.30" shape="478.76,1067.86 479.06,1067.69"/>
        <lane id=":300944378_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="21.47" length="0.30" shape="480.42,1070.71 480.69,1070.55"/>
        <lane id=":300944378_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="21.47" length="0.30" shape="482.07,1073.56 482.33,1073.42"/>
        <lane id=":300944378_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="21.47" length="0.30" shape="483.73,1076.42 483.97,1076.28"/>
        <lane id=":300944378_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="21.47" length="0.30" shape="485.38,1079.27 485.60,1079.15"/>
    </edge>
    <edge id=":300944379_0" function="internal">
        <lane id=":300944379_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.31" shape="532.26,1037.29 532.62,1037.08"/>
        <lane id=":300944379_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.31" shape="533.90,1040.15 534.21,1039.97"/>
        <lane id=":300944379_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.31" shape="535.54,1043.02 535.81,1042.87"/>
        <lane id=":300944379_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.31" shape="537.17,1045.88 537.40,1045.76"/>
        <lane id=":300944379_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="0.31" shape="538.81,1048.75 538.99,1048.65"/>
    </edge>
    <edge id=":300944436_0" function="internal">
        <lane id=":300944436_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="2.87" shape="1198.87,861.58 1202.02,861.81"/>
        <lane id=":300944436_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="2.87" shape="1198.76,864.87 1201.76,865.10"/>
        <lane id=":300944436_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="2.87" shape="1198.65,868.17 1201.51,868.39"/>
        <lane id=":300944436_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="2.87" shape="1198.53,871.47 1201.25,871.68"/>
        <lane id=":300944436_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="2.87" shape="1198.42,874.77 1201.00,874.97"/>
    </edge>
    <edge id=":300944436_5" function="internal">
        <lane id=":300944436_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.64" length="3.31" shape="1198.97,858.68 1199.95,858.63 1200.62,858.54 1201.29,858.48 1202.27,858.52"/>
    </edge>
    <edge id=":300944703_0" function="internal">
        <lane id=":300944703_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="2.99" shape="729.64,905.14 732.64,905.19"/>
    </edge>
    <edge id=":300944703_1" function="internal">
        <lane id=":300944703_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="2.92" shape="729.68,902.02 732.60,901.89"/>
    </edge>
    <edge id=":300944928_0" function="internal">
        <lane id=":300944928_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="603.04,917.57 602.06,917.43 601.34,917.74 600.61,918.04 599.63,917.91"/>
        <lane id=":300944928_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="603.04,917.57 602.27,916.96 601.98,916.22 601.70,915.48 600.93,914.87"/>
    </edge>
    <edge id=":300944950_0" function="internal">
        <lane id=":300944950_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.28" shape="523.99,885.57 523.70,885.45"/>
        <lane id=":300944950_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.28" shape="525.29,882.54 525.07,882.44"/>
    </edge>
    <edge id=":300945599_0" function="internal">
        <lane id=":300945599_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="521.95,1020.25 521.95,1020.25"/>
    </edge>
    <edge id=":368381320_0" function="internal">
        <lane id=":368381320_0_0" index="0" allow="bicycle pedestrian" speed="2.78" length="0.26" width="2.00" shape="811.99,1333.98 811.96,1333.91 811.94,1333.86 811.91,1333.82 811.86,1333.76"/>
    </edge>
    <edge id=":373561963_0" function="internal">
        <lane id=":373561963_0_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.41" shape="826.11,1093.34 825.78,1091.82 825.05,1090.93 823.93,1090.67 822.42,1091.03"/>
    </edge>
    <edge id=":373561963_1" function="internal">
        <lane id=":373561963_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.77" shape="826.11,1093.34 825.54,1083.59"/>
    </edge>
    <edge id=":373561963_2" function="internal">
        <lane id=":373561963_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="826.11,1093.34 826.84,1092.04 827.63,1091.57"/>
    </edge>
    <edge id=":373561963_9" function="internal">
        <lane id=":373561963_9_0" index="0" speed="13.89" length="2.41" shape="827.63,1091.57 828.49,1091.92 829.40,1093.09"/>
    </edge>
    <edge id=":373561963_3" function="internal">
        <lane id=":373561963_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.62" shape="828.84,1083.48 829.40,1093.09"/>
    </edge>
    <edge id=":373561963_4" function="internal">
        <lane id=":373561963_4_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="4.56" shape="828.84,1083.48 828.50,1085.81 827.39,1087.72"/>
    </edge>
    <edge id=":373561963_5" function="internal">
        <lane id=":373561963_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="828.84,1083.48 828.05,1084.75 827.24,1085.19"/>
    </edge>
    <edge id=":373561963_10" function="internal">
        <lane id=":373561963_10_0" index="0" speed="9.73" length="6.03" shape="827.39,1087.72 827.31,1087.84 825.29,1089.58 822.42,1091.03"/>
    </edge>
    <edge id=":373561963_11" function="internal">
        <lane id=":373561963_11_0" index="0" speed="13.89" length="2.41" shape="827.24,1085.19 826.41,1084.80 825.54,1083.59"/>
    </edge>
    <edge id=":373561963_6" function="internal">
        <lane id=":373561963_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="6.53" shape="821.21,1087.96 823.13,1087.03 824.50,1085.99 825.30,1084.85 825.54,1083.59"/>
    </edge>
    <edge id=":373561963_7" function="internal">
        <lane id=":373561963_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="12.00" shape="821.21,1087.96 824.56,1087.16 827.05,1087.74 828.66,1089.72 829.40,1093.09"/>
    </edge>
    <edge id=":373561963_8" function="internal">
        <lane id=":373561963_8_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="821.21,1087.96 822.66,1088.27 823.35,1088.89 823.27,1089.81 822.42,1091.03"/>
    </edge>
    <edge id=":4077282621_0" function="internal">
        <lane id=":4077282621_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.76" shape="1298.60,849.10 1295.49,852.35"/>
        <lane id=":4077282621_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.76" shape="1298.60,849.10 1295.57,849.05"/>
    </edge>
    <edge id=":4077282621_2" function="internal">
        <lane id=":4077282621_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1298.60,849.10 1297.37,848.27 1296.96,847.44"/>
    </edge>
    <edge id=":4077282621_6" function="internal">
        <lane id=":4077282621_6_0" index="0" speed="27.78" length="2.41" shape="1296.96,847.44 1297.38,846.62 1298.63,845.80"/>
    </edge>
    <edge id=":4077282621_3" function="internal">
        <lane id=":4077282621_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.95" shape="1295.74,842.45 1298.66,842.50"/>
        <lane id=":4077282621_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.95" shape="1295.65,845.75 1298.63,845.80"/>
    </edge>
    <edge id=":4077282621_5" function="internal">
        <lane id=":4077282621_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1295.65,845.75 1296.87,846.61 1297.26,847.44"/>
    </edge>
    <edge id=":4077282621_7" function="internal">
        <lane id=":4077282621_7_0" index="0" speed="27.78" length="2.41" shape="1297.26,847.44 1296.83,848.26 1295.57,849.05"/>
    </edge>
    <edge id=":4077282622_0" function="internal">
        <lane id=":4077282622_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.63" shape="1373.14,857.40 1369.62,859.97"/>
        <lane id=":4077282622_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.63" shape="1373.14,857.40 1370.32,856.74"/>
    </edge>
    <edge id=":4077282622_2" function="internal">
        <lane id=":4077282622_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1373.14,857.40 1372.13,856.30 1371.93,855.40"/>
    </edge>
    <edge id=":4077282622_6" function="internal">
        <lane id=":4077282622_6_0" index="0" speed="27.78" length="2.41" shape="1371.93,855.40 1372.52,854.70 1373.92,854.19"/>
    </edge>
    <edge id=":4077282622_3" function="internal">
        <lane id=":4077282622_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.03" shape="1371.71,850.29 1374.71,850.99"/>
        <lane id=":4077282622_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.03" shape="1371.01,853.52 1373.92,854.19"/>
    </edge>
    <edge id=":4077282622_5" function="internal">
        <lane id=":4077282622_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1371.01,853.52 1372.05,854.59 1372.28,855.48"/>
    </edge>
    <edge id=":4077282622_7" function="internal">
        <lane id=":4077282622_7_0" index="0" speed="27.78" length="2.41" shape="1372.28,855.48 1371.70,856.20 1370.32,856.74"/>
    </edge>
    <edge id=":4077282623_0" function="internal">
        <lane id=":4077282623_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.75" shape="1481.45,894.59 1477.29,896.29"/>
        <lane id=":4077282623_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.75" shape="1481.45,894.59 1478.72,893.31"/>
    </edge>
    <edge id=":4077282623_2" function="internal">
        <lane id=":4077282623_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.20" shape="1481.45,894.59 1480.67,893.33 1480.64,892.40 1481.25,891.91"/>
    </edge>
    <edge id=":4077282623_5" function="internal">
        <lane id=":4077282623_5_0" index="0" speed="27.78" length="1.62" shape="1481.25,891.91 1481.35,891.83 1482.82,891.59"/>
    </edge>
    <edge id=":4077282623_3" function="internal">
        <lane id=":4077282623_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.41" shape="1481.58,887.36 1482.82,891.59"/>
    </edge>
    <edge id=":4077282623_4" function="internal">
        <lane id=":4077282623_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1480.15,890.34 1480.91,891.62 1480.92,892.54"/>
    </edge>
    <edge id=":4077282623_6" function="internal">
        <lane id=":4077282623_6_0" index="0" speed="27.78" length="2.41" shape="1480.92,892.54 1480.19,893.10 1478.72,893.31"/>
    </edge>
    <edge id=":4077282624_0" function="internal">
        <lane id=":4077282624_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.71" shape="1573.68,936.17 1569.64,938.02"/>
        <lane id=":4077282624_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.71" shape="1573.68,936.17 1570.94,934.99"/>
    </edge>
    <edge id=":4077282624_2" function="internal">
        <lane id=":4077282624_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="1573.68,936.17 1572.88,934.92 1572.83,934.00 1573.43,933.50"/>
    </edge>
    <edge id=":4077282624_5" function="internal">
        <lane id=":4077282624_5_0" index="0" speed="27.78" length="1.63" shape="1573.43,933.50 1573.54,933.41 1575.00,933.15"/>
    </edge>
    <edge id=":4077282624_3" function="internal">
        <lane id=":4077282624_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.48" shape="1573.54,928.92 1575.00,933.15"/>
    </edge>
    <edge id=":4077282624_4" function="internal">
        <lane id=":4077282624_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1572.24,931.95 1573.06,933.20 1573.11,934.12"/>
    </edge>
    <edge id=":4077282624_6" function="internal">
        <lane id=":4077282624_6_0" index="0" speed="27.78" length="2.41" shape="1573.11,934.12 1572.41,934.72 1570.94,934.99"/>
    </edge>
    <edge id=":4077282625_0" function="internal">
        <lane id=":4077282625_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.63" shape="1656.54,971.07 1652.70,973.13"/>
        <lane id=":4077282625_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.63" shape="1656.54,971.07 1653.84,970.03"/>
    </edge>
    <edge id=":4077282625_2" function="internal">
        <lane id=":4077282625_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="1656.54,971.07 1655.70,969.84 1655.63,968.92 1656.21,968.41"/>
    </edge>
    <edge id=":4077282625_5" function="internal">
        <lane id=":4077282625_5_0" index="0" speed="27.78" length="1.63" shape="1656.21,968.41 1656.32,968.31 1657.78,968.01"/>
    </edge>
    <edge id=":4077282625_3" function="internal">
        <lane id=":4077282625_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.50" shape="1656.11,963.83 1657.78,968.01"/>
    </edge>
    <edge id=":4077282625_4" function="internal">
        <lane id=":4077282625_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1654.97,966.93 1655.85,968.13 1655.95,969.05"/>
    </edge>
    <edge id=":4077282625_6" function="internal">
        <lane id=":4077282625_6_0" index="0" speed="27.78" length="2.41" shape="1655.95,969.05 1655.28,969.68 1653.84,970.03"/>
    </edge>
    <edge id=":4077324069_0" function="internal">
        <lane id=":4077324069_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="4.82" shape="1226.79,813.16 1227.20,811.73 1227.86,811.09 1228.77,811.23 1229.93,812.16"/>
    </edge>
    <edge id=":4077324072_0" function="internal">
        <lane id=":4077324072_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.40" shape="1919.76,1069.53 1920.51,1073.70"/>
        <lane id=":4077324072_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.40" shape="1919.76,1069.53 1918.08,1071.47"/>
    </edge>
    <edge id=":4077324072_2" function="internal">
        <lane id=":4077324072_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1919.76,1069.53 1918.34,1069.96 1917.44,1069.75"/>
    </edge>
    <edge id=":4077324072_6" function="internal">
        <lane id=":4077324072_6_0" index="0" speed="27.78" length="2.41" shape="1917.44,1069.75 1917.07,1068.91 1917.22,1067.43"/>
    </edge>
    <edge id=":4077324072_3" function="internal">
        <lane id=":4077324072_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.30" shape="1913.23,1067.00 1914.68,1065.32"/>
        <lane id=":4077324072_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.30" shape="1915.66,1069.23 1917.22,1067.43"/>
    </edge>
    <edge id=":4077324072_5" function="internal">
        <lane id=":4077324072_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1915.66,1069.23 1917.10,1068.88 1917.99,1069.14"/>
    </edge>
    <edge id=":4077324072_7" function="internal">
        <lane id=":4077324072_7_0" index="0" speed="27.78" length="2.41" shape="1917.99,1069.14 1918.32,1070.00 1918.08,1071.47"/>
    </edge>
    <edge id=":4077324073_0" function="internal">
        <lane id=":4077324073_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.85" shape="1892.02,1105.30 1890.18,1107.41"/>
        <lane id=":4077324073_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.85" shape="1889.57,1103.10 1887.66,1105.28"/>
    </edge>
    <edge id=":4077324073_2" function="internal">
        <lane id=":4077324073_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1889.57,1103.10 1888.13,1103.47 1887.24,1103.23"/>
    </edge>
    <edge id=":4077324073_7" function="internal">
        <lane id=":4077324073_7_0" index="0" speed="27.78" length="2.41" shape="1887.24,1103.23 1886.90,1102.37 1887.11,1100.90"/>
    </edge>
    <edge id=":4077324073_3" function="internal">
        <lane id=":4077324073_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.00" shape="1882.63,1101.01 1882.20,1096.49"/>
        <lane id=":4077324073_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.00" shape="1885.15,1103.14 1884.66,1098.69"/>
        <lane id=":4077324073_3_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.00" shape="1885.15,1103.14 1887.11,1100.90"/>
    </edge>
    <edge id=":4077324073_6" function="internal">
        <lane id=":4077324073_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1885.15,1103.14 1886.58,1102.73 1887.47,1102.95"/>
    </edge>
    <edge id=":4077324073_8" function="internal">
        <lane id=":4077324073_8_0" index="0" speed="27.78" length="2.41" shape="1887.47,1102.95 1887.84,1103.80 1887.66,1105.28"/>
    </edge>
    <edge id=":4077324074_0" function="internal">
        <lane id=":4077324074_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="547.41,1122.24 547.38,1122.20 547.37,1122.17 547.35,1122.15 547.32,1122.12"/>
        <lane id=":4077324074_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="550.12,1120.35 550.04,1120.24 549.99,1120.17 549.93,1120.09 549.84,1119.99"/>
    </edge>
    <edge id=":4077324074_2" function="internal">
        <lane id=":4077324074_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="550.12,1120.35 550.09,1118.87 550.53,1118.06"/>
    </edge>
    <edge id=":4077324074_6" function="internal">
        <lane id=":4077324074_6_0" index="0" speed="27.78" length="2.41" shape="550.53,1118.06 551.45,1117.92 552.83,1118.47"/>
    </edge>
    <edge id=":4077324074_3" function="internal">
        <lane id=":4077324074_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.92" shape="554.89,1115.74 555.09,1115.98 555.23,1116.15 555.36,1116.33 555.54,1116.59"/>
        <lane id=":4077324074_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.92" shape="552.36,1117.86 552.51,1118.04 552.61,1118.16 552.70,1118.28 552.83,1118.47"/>
    </edge>
    <edge id=":4077324074_5" function="internal">
        <lane id=":4077324074_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="552.36,1117.86 552.53,1119.34 552.17,1120.19"/>
    </edge>
    <edge id=":4077324074_7" function="internal">
        <lane id=":4077324074_7_0" index="0" speed="27.78" length="2.41" shape="552.17,1120.19 551.27,1120.40 549.84,1119.99"/>
    </edge>
    <edge id=":4077324075_0" function="internal">
        <lane id=":4077324075_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.97" shape="1881.54,1117.59 1879.63,1119.86"/>
        <lane id=":4077324075_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.97" shape="1879.03,1115.46 1877.10,1117.74"/>
    </edge>
    <edge id=":4077324075_2" function="internal">
        <lane id=":4077324075_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="1879.03,1115.46 1877.60,1115.87 1876.70,1115.65 1876.39,1114.93"/>
    </edge>
    <edge id=":4077324075_6" function="internal">
        <lane id=":4077324075_6_0" index="0" speed="27.78" length="1.63" shape="1876.39,1114.93 1876.34,1114.80 1876.51,1113.32"/>
    </edge>
    <edge id=":4077324075_3" function="internal">
        <lane id=":4077324075_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.47" shape="1869.52,1111.38 1873.99,1111.19"/>
        <lane id=":4077324075_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.47" shape="1872.04,1113.50 1876.51,1113.32"/>
    </edge>
    <edge id=":4077324075_5" function="internal">
        <lane id=":4077324075_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1874.57,1115.62 1876.00,1115.20 1876.90,1115.41"/>
    </edge>
    <edge id=":4077324075_7" function="internal">
        <lane id=":4077324075_7_0" index="0" speed="27.78" length="2.41" shape="1876.90,1115.41 1877.26,1116.26 1877.10,1117.74"/>
    </edge>
    <edge id=":4085543692_0" function="internal">
        <lane id=":4085543692_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.53" shape="1827.61,1042.67 1828.59,1042.71 1829.29,1042.33 1829.98,1041.96 1830.96,1042.01"/>
        <lane id=":4085543692_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.53" shape="1827.61,1042.67 1828.43,1043.19 1828.77,1043.90 1829.11,1044.60 1829.92,1045.14"/>
    </edge>
    <edge id=":4085543693_0" function="internal">
        <lane id=":4085543693_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.28" shape="1811.65,1113.59 1811.44,1113.47"/>
        <lane id=":4085543693_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.28" shape="1813.36,1110.77 1813.10,1110.61"/>
    </edge>
    <edge id=":4125010995_0" function="internal">
        <lane id=":4125010995_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="4.82" shape="610.88,1405.68 609.47,1405.21 608.86,1404.52 609.04,1403.62 610.02,1402.50"/>
    </edge>
    <edge id=":4524726-AddedOffRampNode_0" function="internal">
        <lane id=":4524726-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.71" shape="912.24,936.07 910.56,940.16"/>
        <lane id=":4524726-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.71" shape="912.24,936.07 909.41,937.06"/>
    </edge>
    <edge id=":4593189521_0" function="internal">
        <lane id=":4593189521_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1545.52,1230.67 1544.18,1230.02 1543.67,1229.26 1543.96,1228.39 1545.08,1227.41"/>
    </edge>
    <edge id=":558794557#1-AddedOffRampNode_0" function="internal">
        <lane id=":558794557#1-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1152.49,897.67 1149.48,900.92"/>
        <lane id=":558794557#1-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1152.49,897.67 1149.49,897.62"/>
        <lane id=":558794557#1-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1152.50,894.37 1149.50,894.32"/>
        <lane id=":558794557#1-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1152.51,891.07 1149.51,891.02"/>
        <lane id=":558794557#1-AddedOffRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1152.52,887.77 1149.52,887.72"/>
        <lane id=":558794557#1-AddedOffRampNode_0_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.24" shape="1152.52,884.47 1149.52,884.42"/>
    </edge>
    <edge id=":558794557#1-AddedOnRampNode_0" function="internal">
        <lane id=":558794557#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="1542.28,976.92 1539.47,975.86"/>
        <lane id=":558794557#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="1543.55,973.88 1540.75,972.81"/>
        <lane id=":558794557#1-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="1544.83,970.84 1542.02,969.77"/>
        <lane id=":558794557#1-AddedOnRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="1546.11,967.79 1543.30,966.73"/>
        <lane id=":558794557#1-AddedOnRampNode_0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="3.00" shape="1547.38,964.75 1544.57,963.68"/>
    </edge>
    <edge id=":5636522802_0" function="internal">
        <lane id=":5636522802_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1147.39,1036.22 1148.47,1035.19 1149.36,1034.97 1150.08,1035.55 1150.61,1036.94"/>
    </edge>
    <edge id=":567545532_0" function="internal">
        <lane id=":567545532_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.63" shape="1888.04,1156.44 1888.34,1154.82"/>
        <lane id=":567545532_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.63" shape="1889.27,1153.37 1889.62,1151.78"/>
        <lane id=":567545532_0_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.63" shape="1890.50,1150.31 1890.89,1148.74"/>
    </edge>
    <edge id=":5676746101_0" function="internal">
        <lane id=":5676746101_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1322.09,1309.31 1320.89,1310.18 1319.97,1310.27 1319.34,1309.60 1319.01,1308.15"/>
    </edge>
    <edge id=":5676746227_0" function="internal">
        <lane id=":5676746227_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1810.28,1244.79 1809.26,1245.88 1808.38,1246.15 1807.64,1245.61 1807.02,1244.25"/>
    </edge>
    <edge id=":5676746254_0" function="internal">
        <lane id=":5676746254_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1630.57,1070.55 1629.81,1069.27 1629.79,1068.35 1630.52,1067.78 1631.99,1067.57"/>
    </edge>
    <edge id=":5676746255_0" function="internal">
        <lane id=":5676746255_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1730.45,1538.01 1729.55,1539.20 1728.70,1539.56 1727.90,1539.09 1727.15,1537.81"/>
    </edge>
    <edge id=":5676746310_0" function="internal">
        <lane id=":5676746310_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1582.45,1331.83 1581.06,1331.29 1580.49,1330.57 1580.72,1329.67 1581.75,1328.61"/>
    </edge>
    <edge id=":5676746311_0" function="internal">
        <lane id=":5676746311_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1555.60,1311.20 1557.06,1310.89 1557.94,1311.16 1558.24,1312.03 1557.98,1313.50"/>
    </edge>
    <edge id=":5676746452_0" function="internal">
        <lane id=":5676746452_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1519.67,1069.80 1520.83,1070.73 1521.16,1071.59 1520.68,1072.38 1519.37,1073.08"/>
    </edge>
    <edge id=":5676746466_0" function="internal">
        <lane id=":5676746466_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="5.15" shape="1479.69,1137.46 1479.23,1136.10 1478.46,1135.27 1477.36,1134.96 1475.94,1135.18"/>
    </edge>
    <edge id=":5676746466_1" function="internal">
        <lane id=":5676746466_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="9.07" shape="1479.69,1137.46 1479.18,1134.82 1478.94,1132.95 1479.12,1131.12 1479.89,1128.58"/>
    </edge>
    <edge id=":5676746466_2" function="internal">
        <lane id=":5676746466_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1479.69,1137.46 1480.28,1136.10 1481.02,1135.55 1481.90,1135.81 1482.93,1136.88"/>
    </edge>
    <edge id=":5676746466_3" function="internal">
        <lane id=":5676746466_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="7.36" shape="1483.00,1129.67 1482.40,1131.73 1482.28,1133.22 1482.51,1134.74 1482.93,1136.88"/>
    </edge>
    <edge id=":5676746466_4" function="internal">
        <lane id=":5676746466_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="9.27" shape="1483.00,1129.67 1482.06,1131.42 1480.58,1132.92 1478.54,1134.18 1475.94,1135.18"/>
    </edge>
    <edge id=":5676746466_5" function="internal">
        <lane id=":5676746466_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1483.00,1129.67 1481.81,1130.57 1480.90,1130.68 1480.25,1130.02 1479.89,1128.58"/>
    </edge>
    <edge id=":5676746466_6" function="internal">
        <lane id=":5676746466_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="6.19" shape="1474.98,1132.02 1476.84,1131.33 1478.28,1130.53 1479.29,1129.61 1479.89,1128.58"/>
    </edge>
    <edge id=":5676746466_7" function="internal">
        <lane id=":5676746466_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="10.94" shape="1474.98,1132.02 1478.00,1131.55 1480.33,1132.21 1481.97,1133.99 1482.93,1136.88"/>
    </edge>
    <edge id=":5676746466_8" function="internal">
        <lane id=":5676746466_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1474.98,1132.02 1476.41,1132.45 1477.04,1133.12 1476.89,1134.03 1475.94,1135.18"/>
    </edge>
    <edge id=":5676746468_0" function="internal">
        <lane id=":5676746468_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1563.76,1021.89 1564.07,1023.34 1563.79,1024.22 1562.92,1024.52 1561.46,1024.25"/>
    </edge>
    <edge id=":5676746666_0" function="internal">
        <lane id=":5676746666_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="5.61" shape="1472.01,1083.06 1471.48,1081.58 1470.61,1080.72 1469.40,1080.48 1467.87,1080.86"/>
    </edge>
    <edge id=":5676746666_1" function="internal">
        <lane id=":5676746666_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="10.17" shape="1472.01,1083.06 1471.39,1080.11 1471.11,1078.02 1471.29,1075.96 1472.03,1073.07"/>
    </edge>
    <edge id=":5676746666_2" function="internal">
        <lane id=":5676746666_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.88" shape="1472.01,1083.06 1472.79,1081.77 1473.60,1081.31 1474.46,1081.69 1475.35,1082.90"/>
    </edge>
    <edge id=":5676746666_3" function="internal">
        <lane id=":5676746666_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="9.05" shape="1475.20,1074.02 1474.56,1076.59 1474.46,1078.42 1474.77,1080.27 1475.35,1082.90"/>
    </edge>
    <edge id=":5676746666_4" function="internal">
        <lane id=":5676746666_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="10.36" shape="1475.20,1074.02 1474.25,1076.09 1472.71,1077.93 1470.58,1079.52 1467.87,1080.86"/>
    </edge>
    <edge id=":5676746666_5" function="internal">
        <lane id=":5676746666_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.82" shape="1475.20,1074.02 1474.05,1074.97 1473.14,1075.12 1472.47,1074.49 1472.03,1073.07"/>
    </edge>
    <edge id=":5676746666_6" function="internal">
        <lane id=":5676746666_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="7.94" shape="1466.12,1078.01 1468.38,1076.93 1470.12,1075.75 1471.34,1074.46 1472.03,1073.07"/>
    </edge>
    <edge id=":5676746666_7" function="internal">
        <lane id=":5676746666_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="12.49" shape="1466.12,1078.01 1469.54,1077.16 1472.22,1077.69 1474.16,1079.60 1475.35,1082.90"/>
    </edge>
    <edge id=":5676746666_8" function="internal">
        <lane id=":5676746666_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="4.88" shape="1466.12,1078.01 1467.62,1078.07 1468.42,1078.56 1468.50,1079.49 1467.87,1080.86"/>
    </edge>
    <edge id=":632005417_0" function="internal">
        <lane id=":632005417_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.61" shape="1967.17,1069.31 1962.91,1070.14"/>
        <lane id=":632005417_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.61" shape="1967.17,1069.31 1964.91,1067.52"/>
    </edge>
    <edge id=":632005417_2" function="internal">
        <lane id=":632005417_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="1967.17,1069.31 1966.74,1067.89 1966.94,1066.99 1967.65,1066.67"/>
    </edge>
    <edge id=":632005417_5" function="internal">
        <lane id=":632005417_5_0" index="0" speed="27.78" length="1.63" shape="1967.65,1066.67 1967.78,1066.61 1969.26,1066.76"/>
    </edge>
    <edge id=":632005417_3" function="internal">
        <lane id=":632005417_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.50" shape="1968.91,1062.27 1969.26,1066.76"/>
    </edge>
    <edge id=":632005417_4" function="internal">
        <lane id=":632005417_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1966.91,1064.90 1967.40,1066.30 1967.22,1067.21"/>
    </edge>
    <edge id=":632005417_6" function="internal">
        <lane id=":632005417_6_0" index="0" speed="27.78" length="2.41" shape="1967.22,1067.21 1966.39,1067.61 1964.91,1067.52"/>
    </edge>
    <edge id=":6480797395_0" function="internal">
        <lane id=":6480797395_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="736.15,1194.45 737.52,1195.03 738.08,1195.76 737.83,1196.65 736.77,1197.69"/>
    </edge>
    <edge id=":6726061784_0" function="internal">
        <lane id=":6726061784_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1933.34,860.59 1934.83,860.59 1935.63,861.04 1935.75,861.96 1935.18,863.33"/>
    </edge>
    <edge id=":6731830143_0" function="internal">
        <lane id=":6731830143_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="713.68,812.24 714.86,811.33 715.77,811.19 716.42,811.84 716.82,813.28"/>
    </edge>
    <edge id=":6731830145_0" function="internal">
        <lane id=":6731830145_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="10.63" shape="715.28,885.92 712.22,885.84 709.97,885.71 707.75,885.39 704.74,884.77"/>
    </edge>
    <edge id=":6731830145_1" function="internal">
        <lane id=":6731830145_1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="12.02" shape="715.28,885.92 711.88,885.35 709.82,883.83 709.12,881.38 709.76,877.98"/>
    </edge>
    <edge id=":6731830145_2" function="internal">
        <lane id=":6731830145_2_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="715.28,885.92 714.07,885.07 713.68,884.23 714.11,883.42 715.37,882.62"/>
    </edge>
    <edge id=":6731830145_3" function="internal">
        <lane id=":6731830145_3_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="5.41" shape="712.88,879.05 712.59,880.58 712.91,881.68 713.84,882.37 715.37,882.62"/>
    </edge>
    <edge id=":6731830145_4" function="internal">
        <lane id=":6731830145_4_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="11.06" shape="712.88,879.05 711.48,882.03 709.65,883.98 707.41,884.89 704.74,884.77"/>
    </edge>
    <edge id=":6731830145_5" function="internal">
        <lane id=":6731830145_5_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="712.88,879.05 711.70,879.95 710.79,880.08 710.14,879.42 709.76,877.98"/>
    </edge>
    <edge id=":6731830145_6" function="internal">
        <lane id=":6731830145_6_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="6.17" shape="705.46,881.55 706.80,881.56 707.97,880.98 708.95,879.78 709.76,877.98"/>
    </edge>
    <edge id=":6731830145_7" function="internal">
        <lane id=":6731830145_7_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="10.00" shape="705.46,881.55 708.36,882.16 710.37,882.44 712.40,882.55 715.37,882.62"/>
    </edge>
    <edge id=":6731830145_8" function="internal">
        <lane id=":6731830145_8_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="705.46,881.55 706.49,882.62 706.71,883.52 706.13,884.23 704.74,884.77"/>
    </edge>
    <edge id=":6731830152_0" function="internal">
        <lane id=":6731830152_0_0" index="0" allow="delivery bicycle pedestrian" speed="16.67" length="5.02" shape="817.76,846.35 816.38,846.36 815.34,846.80 814.64,847.69 814.28,849.03"/>
    </edge>
    <edge id=":6731830152_1" function="internal">
        <lane id=":6731830152_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.50" shape="817.76,846.35 808.35,845.03"/>
        <lane id=":6731830152_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.50" shape="818.22,843.09 808.81,841.76"/>
        <lane id=":6731830152_1_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.50" shape="818.69,839.82 809.28,838.49"/>
        <lane id=":6731830152_1_3" index="3" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.50" shape="819.15,836.55 809.74,835.22"/>
    </edge>
    <edge id=":6731830152_5" function="internal">
        <lane id=":6731830152_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="16.67" length="5.08" shape="811.01,848.63 810.99,847.21 810.54,846.14 809.66,845.41 808.35,845.03"/>
    </edge>
    <edge id=":6731830152_6" function="internal">
        <lane id=":6731830152_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="16.67" length="7.91" shape="811.01,848.63 811.16,845.78 810.85,843.69 810.07,842.34 808.81,841.76"/>
    </edge>
    <edge id=":6731830152_7" function="internal">
        <lane id=":6731830152_7_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="811.01,848.63 811.97,847.50 812.84,847.19 813.61,847.70 814.28,849.03"/>
    </edge>
    <edge id=":6731830153_0" function="internal">
        <lane id=":6731830153_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="729.81,819.22 730.99,818.31 731.90,818.19 732.55,818.85 732.93,820.28"/>
    </edge>
    <edge id=":6734567640_0" function="internal">
        <lane id=":6734567640_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="784.18,1150.70 784.35,1152.18 783.99,1153.03 783.09,1153.25 781.66,1152.84"/>
    </edge>
    <edge id=":6734567641_0" function="internal">
        <lane id=":6734567641_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="9.52" shape="782.87,1119.91 775.23,1125.58"/>
    </edge>
    <edge id=":6734567641_1" function="internal">
        <lane id=":6734567641_1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="10.36" shape="782.87,1119.91 780.48,1121.17 778.17,1121.37 775.91,1120.51 773.73,1118.58"/>
    </edge>
    <edge id=":6734567641_2" function="internal">
        <lane id=":6734567641_2_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="782.87,1119.91 781.39,1119.98 780.56,1119.57 780.40,1118.66 780.90,1117.26"/>
    </edge>
    <edge id=":6734567641_3" function="internal">
        <lane id=":6734567641_3_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="5.33" shape="776.22,1116.41 777.37,1117.45 778.54,1117.93 779.71,1117.87 780.90,1117.26"/>
    </edge>
    <edge id=":6734567641_4" function="internal">
        <lane id=":6734567641_4_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="10.72" shape="776.22,1116.41 777.83,1118.90 778.21,1121.26 777.34,1123.49 775.23,1125.58"/>
    </edge>
    <edge id=":6734567641_5" function="internal">
        <lane id=":6734567641_5_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="776.22,1116.41 776.41,1117.88 776.06,1118.73 775.17,1118.97 773.73,1118.58"/>
    </edge>
    <edge id=":6734567641_6" function="internal">
        <lane id=":6734567641_6_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="5.10" shape="773.26,1122.94 774.26,1121.94 774.68,1120.88 774.50,1119.76 773.73,1118.58"/>
    </edge>
    <edge id=":6734567641_7" function="internal">
        <lane id=":6734567641_7_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="9.52" shape="773.26,1122.94 780.90,1117.26"/>
    </edge>
    <edge id=":6734567641_8" function="internal">
        <lane id=":6734567641_8_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="773.26,1122.94 774.75,1122.86 775.57,1123.28 775.73,1124.18 775.23,1125.58"/>
    </edge>
    <edge id=":6734567642_0" function="internal">
        <lane id=":6734567642_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="745.93,1086.68 745.73,1085.21 746.09,1084.36 746.98,1084.13 748.41,1084.52"/>
    </edge>
    <edge id=":6734567643_0" function="internal">
        <lane id=":6734567643_0_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.32" shape="824.62,1054.10 824.36,1052.61 823.68,1051.69 822.60,1051.32 821.10,1051.52"/>
    </edge>
    <edge id=":6734567643_1" function="internal">
        <lane id=":6734567643_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.69" shape="824.62,1054.10 824.31,1044.42"/>
    </edge>
    <edge id=":6734567643_2" function="internal">
        <lane id=":6734567643_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="824.62,1054.10 825.40,1052.84 826.22,1052.40"/>
    </edge>
    <edge id=":6734567643_9" function="internal">
        <lane id=":6734567643_9_0" index="0" speed="13.89" length="2.41" shape="826.22,1052.40 827.05,1052.79 827.92,1054.00"/>
    </edge>
    <edge id=":6734567643_3" function="internal">
        <lane id=":6734567643_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.69" shape="827.61,1044.31 827.92,1054.00"/>
    </edge>
    <edge id=":6734567643_4" function="internal">
        <lane id=":6734567643_4_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="4.83" shape="827.61,1044.31 827.27,1046.76 826.07,1048.78"/>
    </edge>
    <edge id=":6734567643_5" function="internal">
        <lane id=":6734567643_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="827.61,1044.31 826.83,1045.57 826.01,1046.01"/>
    </edge>
    <edge id=":6734567643_10" function="internal">
        <lane id=":6734567643_10_0" index="0" speed="9.73" length="5.73" shape="826.07,1048.78 824.01,1050.37 821.10,1051.52"/>
    </edge>
    <edge id=":6734567643_11" function="internal">
        <lane id=":6734567643_11_0" index="0" speed="13.89" length="2.41" shape="826.01,1046.01 825.18,1045.63 824.31,1044.42"/>
    </edge>
    <edge id=":6734567643_6" function="internal">
        <lane id=":6734567643_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="6.13" shape="820.21,1048.34 822.04,1047.65 823.33,1046.77 824.09,1045.69 824.31,1044.42"/>
    </edge>
    <edge id=":6734567643_7" function="internal">
        <lane id=":6734567643_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="11.64" shape="820.21,1048.34 823.49,1047.91 825.87,1048.71 827.34,1050.74 827.92,1054.00"/>
    </edge>
    <edge id=":6734567643_8" function="internal">
        <lane id=":6734567643_8_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="820.21,1048.34 821.62,1048.80 822.24,1049.48 822.07,1050.39 821.10,1051.52"/>
    </edge>
    <edge id=":6734567649_0" function="internal">
        <lane id=":6734567649_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="764.67,1075.46 763.99,1074.14 764.03,1073.22 764.79,1072.70 766.27,1072.58"/>
    </edge>
    <edge id=":6788600554_0" function="internal">
        <lane id=":6788600554_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.51" shape="1607.43,1083.43 1604.76,1092.56"/>
    </edge>
    <edge id=":6788600554_1" function="internal">
        <lane id=":6788600554_1_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.20" shape="1607.43,1083.43 1606.28,1085.95 1604.56,1087.52 1604.46,1087.55"/>
    </edge>
    <edge id=":6788600554_2" function="internal">
        <lane id=":6788600554_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1607.43,1083.43 1606.29,1084.39 1605.38,1084.55"/>
    </edge>
    <edge id=":6788600554_9" function="internal">
        <lane id=":6788600554_9_0" index="0" speed="9.73" length="5.14" shape="1604.46,1087.55 1602.27,1088.15 1599.42,1087.83"/>
    </edge>
    <edge id=":6788600554_10" function="internal">
        <lane id=":6788600554_10_0" index="0" speed="13.89" length="2.41" shape="1605.38,1084.55 1604.71,1083.93 1604.26,1082.51"/>
    </edge>
    <edge id=":6788600554_3" function="internal">
        <lane id=":6788600554_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="5.15" shape="1600.23,1084.63 1601.67,1084.80 1602.83,1084.50 1603.69,1083.74 1604.26,1082.51"/>
    </edge>
    <edge id=":6788600554_4" function="internal">
        <lane id=":6788600554_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="10.51" shape="1600.23,1084.63 1602.91,1085.73 1604.55,1087.42 1605.17,1089.70 1604.76,1092.56"/>
    </edge>
    <edge id=":6788600554_5" function="internal">
        <lane id=":6788600554_5_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1600.23,1084.63 1601.22,1085.73 1601.42,1086.63 1600.82,1087.33 1599.42,1087.83"/>
    </edge>
    <edge id=":6788600554_6" function="internal">
        <lane id=":6788600554_6_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.05" shape="1601.59,1091.63 1601.79,1090.26 1601.50,1089.17 1600.70,1088.35 1599.42,1087.83"/>
    </edge>
    <edge id=":6788600554_7" function="internal">
        <lane id=":6788600554_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.51" shape="1601.59,1091.63 1604.26,1082.51"/>
    </edge>
    <edge id=":6788600554_8" function="internal">
        <lane id=":6788600554_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1601.59,1091.63 1602.73,1090.68 1603.64,1090.52"/>
    </edge>
    <edge id=":6788600554_11" function="internal">
        <lane id=":6788600554_11_0" index="0" speed="13.89" length="2.41" shape="1603.64,1090.52 1604.32,1091.14 1604.76,1092.56"/>
    </edge>
    <edge id=":6788600556_0" function="internal">
        <lane id=":6788600556_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="2.55" shape="1576.64,1047.81 1575.95,1047.73 1575.40,1047.89 1574.98,1048.29 1574.70,1048.93"/>
    </edge>
    <edge id=":6788600556_1" function="internal">
        <lane id=":6788600556_1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="2.20" shape="1576.64,1047.81 1575.65,1046.70 1575.51,1046.01"/>
    </edge>
    <edge id=":6788600556_4" function="internal">
        <lane id=":6788600556_4_0" index="0" speed="5.56" length="2.62" shape="1575.51,1046.01 1575.46,1045.80 1576.07,1045.11 1577.48,1044.62"/>
    </edge>
    <edge id=":6788600556_2" function="internal">
        <lane id=":6788600556_2_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="7.80" shape="1571.52,1048.04 1572.38,1046.09 1573.66,1044.87 1575.36,1044.38 1577.48,1044.62"/>
    </edge>
    <edge id=":6788600556_3" function="internal">
        <lane id=":6788600556_3_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="2.80" shape="1571.52,1048.04 1572.65,1047.07 1573.55,1046.90 1573.85,1047.16"/>
    </edge>
    <edge id=":6788600556_5" function="internal">
        <lane id=":6788600556_5_0" index="0" speed="5.56" length="2.02" shape="1573.85,1047.16 1574.24,1047.52 1574.70,1048.93"/>
    </edge>
    <edge id=":6788600558_0" function="internal">
        <lane id=":6788600558_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="9.50" shape="1587.81,1084.90 1578.60,1082.57"/>
    </edge>
    <edge id=":6788600558_1" function="internal">
        <lane id=":6788600558_1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="10.41" shape="1587.81,1084.90 1585.17,1083.81 1583.52,1082.14 1582.87,1079.89 1583.22,1077.05"/>
    </edge>
    <edge id=":6788600558_2" function="internal">
        <lane id=":6788600558_2_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1587.81,1084.90 1586.82,1083.79 1586.62,1082.89 1587.22,1082.19 1588.62,1081.70"/>
    </edge>
    <edge id=":6788600558_3" function="internal">
        <lane id=":6788600558_3_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="5.02" shape="1586.41,1077.91 1586.24,1079.28 1586.55,1080.37 1587.35,1081.17 1588.62,1081.70"/>
    </edge>
    <edge id=":6788600558_4" function="internal">
        <lane id=":6788600558_4_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="10.33" shape="1586.41,1077.91 1585.29,1080.53 1583.62,1082.18 1581.39,1082.86 1578.60,1082.57"/>
    </edge>
    <edge id=":6788600558_5" function="internal">
        <lane id=":6788600558_5_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1586.41,1077.91 1585.29,1078.89 1584.38,1079.07 1583.69,1078.46 1583.22,1077.05"/>
    </edge>
    <edge id=":6788600558_6" function="internal">
        <lane id=":6788600558_6_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="5.07" shape="1579.41,1079.37 1580.77,1079.51 1581.85,1079.17 1582.67,1078.35 1583.22,1077.05"/>
    </edge>
    <edge id=":6788600558_7" function="internal">
        <lane id=":6788600558_7_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="9.50" shape="1579.41,1079.37 1588.62,1081.70"/>
    </edge>
    <edge id=":6788600558_8" function="internal">
        <lane id=":6788600558_8_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="1579.41,1079.37 1580.41,1080.47 1580.61,1081.37 1580.00,1082.07 1578.60,1082.57"/>
    </edge>
    <edge id=":6871539241_0" function="internal">
        <lane id=":6871539241_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.14" shape="1762.66,998.68 1762.01,1002.77"/>
    </edge>
    <edge id=":6871539241_1" function="internal">
        <lane id=":6871539241_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="1762.66,998.68 1761.65,999.77 1760.77,1000.05"/>
    </edge>
    <edge id=":6871539241_4" function="internal">
        <lane id=":6871539241_4_0" index="0" speed="13.89" length="2.41" shape="1760.77,1000.05 1760.02,999.51 1759.40,998.16"/>
    </edge>
    <edge id=":6871539241_2" function="internal">
        <lane id=":6871539241_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="4.28" shape="1758.74,1002.38 1759.40,998.16"/>
    </edge>
    <edge id=":6871539241_3" function="internal">
        <lane id=":6871539241_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.53" shape="1758.74,1002.38 1759.70,1001.25 1760.57,1000.94 1760.67,1001.01"/>
    </edge>
    <edge id=":6871539241_5" function="internal">
        <lane id=":6871539241_5_0" index="0" speed="13.89" length="2.29" shape="1760.67,1001.01 1761.34,1001.45 1762.01,1002.77"/>
    </edge>
    <edge id=":6871539244_0" function="internal">
        <lane id=":6871539244_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.04" shape="1943.97,1058.24 1939.33,1056.28"/>
        <lane id=":6871539244_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.04" shape="1945.26,1055.20 1940.61,1053.24"/>
    </edge>
    <edge id=":6871539244_2" function="internal">
        <lane id=":6871539244_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1945.26,1055.20 1944.44,1053.96 1944.38,1053.04"/>
    </edge>
    <edge id=":6871539244_6" function="internal">
        <lane id=":6871539244_6_0" index="0" speed="27.78" length="2.41" shape="1944.38,1053.04 1945.08,1052.44 1946.55,1052.16"/>
    </edge>
    <edge id=":6871539244_3" function="internal">
        <lane id=":6871539244_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.05" shape="1943.18,1047.16 1947.83,1049.12"/>
        <lane id=":6871539244_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.05" shape="1941.90,1050.20 1946.55,1052.16"/>
    </edge>
    <edge id=":6871539244_5" function="internal">
        <lane id=":6871539244_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1941.90,1050.20 1942.72,1051.44 1942.77,1052.36"/>
    </edge>
    <edge id=":6871539244_7" function="internal">
        <lane id=":6871539244_7_0" index="0" speed="27.78" length="2.41" shape="1942.77,1052.36 1942.07,1052.96 1940.61,1053.24"/>
    </edge>
    <edge id=":6871539247_0" function="internal">
        <lane id=":6871539247_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.94" shape="1920.77,1045.74 1914.23,1043.41"/>
    </edge>
    <edge id=":6871539247_1" function="internal">
        <lane id=":6871539247_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1920.77,1045.74 1919.88,1044.55 1919.77,1043.63"/>
    </edge>
    <edge id=":6871539247_4" function="internal">
        <lane id=":6871539247_4_0" index="0" speed="27.78" length="2.41" shape="1919.77,1043.63 1920.43,1042.99 1921.87,1042.63"/>
    </edge>
    <edge id=":6871539247_2" function="internal">
        <lane id=":6871539247_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.94" shape="1915.34,1040.30 1921.87,1042.63"/>
    </edge>
    <edge id=":6871539247_3" function="internal">
        <lane id=":6871539247_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="1915.34,1040.30 1916.23,1041.49 1916.34,1042.41"/>
    </edge>
    <edge id=":6871539247_5" function="internal">
        <lane id=":6871539247_5_0" index="0" speed="27.78" length="2.41" shape="1916.34,1042.41 1915.67,1043.05 1914.23,1043.41"/>
    </edge>
    <edge id=":6871836457_0" function="internal">
        <lane id=":6871836457_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.48" shape="1922.35,1075.42 1927.16,1078.05"/>
    </edge>
    <edge id=":6871836459_0" function="internal">
        <lane id=":6871836459_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="7.15" shape="1900.10,1064.87 1906.88,1067.12"/>
        <lane id=":6871836459_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="7.15" shape="1899.06,1068.01 1905.85,1070.25"/>
    </edge>
    <edge id=":6871836464_0" function="internal">
        <lane id=":6871836464_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="4.55" shape="1848.52,1135.58 1844.47,1133.48"/>
        <lane id=":6871836464_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="4.55" shape="1850.01,1132.63 1845.97,1130.53"/>
    </edge>
    <edge id=":6871836465_0" function="internal">
        <lane id=":6871836465_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="5.27" shape="1855.18,1146.99 1852.48,1151.52"/>
    </edge>
    <edge id=":6871836465_1" function="internal">
        <lane id=":6871836465_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="1855.18,1146.99 1853.83,1147.63 1852.91,1147.57"/>
    </edge>
    <edge id=":6871836465_4" function="internal">
        <lane id=":6871836465_4_0" index="0" speed="22.22" length="2.41" shape="1852.91,1147.57 1852.42,1146.79 1852.34,1145.30"/>
    </edge>
    <edge id=":6871836465_2" function="internal">
        <lane id=":6871836465_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="5.27" shape="1849.64,1149.83 1852.34,1145.30"/>
    </edge>
    <edge id=":6871836465_3" function="internal">
        <lane id=":6871836465_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.41" shape="1849.64,1149.83 1850.98,1149.19 1851.90,1149.26"/>
    </edge>
    <edge id=":6871836465_5" function="internal">
        <lane id=":6871836465_5_0" index="0" speed="22.22" length="2.41" shape="1851.90,1149.26 1852.40,1150.04 1852.48,1151.52"/>
    </edge>
    <edge id=":6871836466_0" function="internal">
        <lane id=":6871836466_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.79" shape="1869.61,1146.96 1864.27,1144.72"/>
        <lane id=":6871836466_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.79" shape="1870.89,1143.92 1865.55,1141.68"/>
        <lane id=":6871836466_0_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="5.79" shape="1872.16,1140.88 1866.82,1138.64"/>
    </edge>
    <edge id=":6939003701_0" function="internal">
        <lane id=":6939003701_0_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.85" shape="862.53,1192.79 861.72,1191.76 860.59,1191.19 859.13,1191.08 857.35,1191.44"/>
    </edge>
    <edge id=":6939003701_1" function="internal">
        <lane id=":6939003701_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.62" shape="862.53,1192.79 858.11,1184.24"/>
    </edge>
    <edge id=":6939003701_2" function="internal">
        <lane id=":6939003701_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="862.53,1192.79 862.70,1191.31 863.24,1190.56"/>
    </edge>
    <edge id=":6939003701_9" function="internal">
        <lane id=":6939003701_9_0" index="0" speed="13.89" length="2.41" shape="863.24,1190.56 864.16,1190.55 865.46,1191.27"/>
    </edge>
    <edge id=":6939003701_3" function="internal">
        <lane id=":6939003701_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="9.62" shape="861.04,1182.73 865.46,1191.27"/>
    </edge>
    <edge id=":6939003701_4" function="internal">
        <lane id=":6939003701_4_0" index="0" allow="delivery bicycle pedestrian" speed="9.73" length="5.44" shape="861.04,1182.73 862.09,1185.74 861.85,1187.98"/>
    </edge>
    <edge id=":6939003701_5" function="internal">
        <lane id=":6939003701_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="2.41" shape="861.04,1182.73 860.88,1184.21 860.34,1184.95"/>
    </edge>
    <edge id=":6939003701_10" function="internal">
        <lane id=":6939003701_10_0" index="0" speed="9.73" length="5.87" shape="861.85,1187.98 861.82,1188.20 860.24,1190.09 857.35,1191.44"/>
    </edge>
    <edge id=":6939003701_11" function="internal">
        <lane id=":6939003701_11_0" index="0" speed="13.89" length="2.41" shape="860.34,1184.95 859.41,1184.96 858.11,1184.24"/>
    </edge>
    <edge id=":6939003701_6" function="internal">
        <lane id=":6939003701_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="5.24" shape="856.40,1188.28 857.74,1187.65 858.47,1186.78 858.60,1185.64 858.11,1184.24"/>
    </edge>
    <edge id=":6939003701_7" function="internal">
        <lane id=":6939003701_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="9.73" length="10.47" shape="856.40,1188.28 859.41,1187.73 861.92,1188.05 863.94,1189.23 865.46,1191.27"/>
    </edge>
    <edge id=":6939003701_8" function="internal">
        <lane id=":6939003701_8_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="856.40,1188.28 857.83,1188.71 858.46,1189.38 858.30,1190.29 857.35,1191.44"/>
    </edge>
    <edge id=":6939003714_0" function="internal">
        <lane id=":6939003714_0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="4.82" shape="812.87,1191.57 812.43,1192.99 811.75,1193.61 810.85,1193.45 809.71,1192.49"/>
    </edge>
    <edge id=":933982832_0" function="internal">
        <lane id=":933982832_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.87" shape="1922.05,1169.95 1919.25,1168.98"/>
        <lane id=":933982832_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.87" shape="1923.10,1166.82 1920.48,1165.91"/>
    </edge>
    <edge id=":933982832_2" function="internal">
        <lane id=":933982832_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="3.11" shape="1923.59,1165.33 1921.71,1162.85"/>
    </edge>

    <edge id="-13277551#0" from="6788600554" to="122546682" priority="4" type="highway.residential" shape="1604.55,1087.42 1608.95,1072.30 1616.34,1056.51 1624.40,1049.83 1635.49,1049.93 1664.78,1062.89 1752.72,1091.81 1787.85,1112.58 1840.25,1173.37">
        <lane id="-13277551#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="292.76" shape="1604.26,1082.51 1607.40,1071.72 1615.00,1055.48 1623.81,1048.17 1635.85,1048.28 1665.37,1061.35 1753.41,1090.30 1788.92,1111.30 1837.17,1167.26">
            <param key="origId" value="13277551"/>
        </lane>
    </edge>
    <edge id="-13277551#1" from="2817031966" to="6788600554" priority="4" type="highway.residential">
        <lane id="-13277551#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.97" shape="1601.32,1092.56 1601.59,1091.63">
            <param key="origId" value="13277551"/>
        </lane>
    </edge>
    <edge id="-13299636" from="1842086439" to="122695898" name="San Miguel Road" priority="4" type="highway.residential" shape="1739.41,328.71 1686.68,436.87 1641.66,528.51 1555.04,689.96 1456.81,880.95">
        <lane id="-13299636_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="612.31" shape="1740.89,329.43 1688.16,437.60 1643.13,529.26 1556.50,690.73 1462.00,874.47">
            <param key="origId" value="13299636"/>
        </lane>
    </edge>
    <edge id="-13338010" from="122919934" to="122919932" name="San Rafael Lane" priority="4" type="highway.residential" shape="1784.05,855.31 1867.72,869.29 1877.48,866.87">
        <lane id="-13338010_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="88.53" shape="1789.03,854.47 1867.65,867.61 1876.21,865.49">
            <param key="origId" value="13338010"/>
        </lane>
    </edge>
    <edge id="-13339874" from="1837309580" to="1837309506" name="Kenworthy Drive" priority="4" type="highway.residential" shape="1040.40,1415.88 1038.09,1395.53 1038.12,1381.68 1047.19,1359.21 1046.70,1349.54 1042.41,1342.67 1017.20,1318.41 998.25,1293.79 999.64,1282.78 1008.12,1268.05 1019.41,1256.23 1023.25,1242.08 1034.59,1206.20 1075.33,1181.79 1082.21,1163.89 1085.89,1147.35 1078.83,1126.27">
        <lane id="-13339874_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="330.87" shape="1037.80,1407.58 1036.44,1395.62 1036.47,1381.36 1045.52,1358.93 1045.07,1350.05 1041.12,1343.72 1015.97,1319.51 996.53,1294.26 998.04,1282.24 1006.79,1267.05 1017.93,1255.39 1021.67,1241.62 1033.21,1205.11 1073.99,1180.67 1080.63,1163.41 1084.18,1147.44 1078.93,1131.77">
            <param key="origId" value="13339874"/>
        </lane>
    </edge>
    <edge id="-13450866" from="1842086442" to="123382692" name="Annandale Road" priority="4" type="highway.residential" shape="1565.90,371.20 1546.92,423.98 1526.86,477.88 1336.71,847.78">
        <lane id="-13450866_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="520.58" shape="1567.45,371.76 1548.47,424.55 1528.37,478.55 1342.36,840.40">
            <param key="origId" value="13450866"/>
        </lane>
    </edge>
    <edge id="-13465345#0" from="123757727" to="123382690" name="Club Road" priority="4" type="highway.residential" shape="1638.30,828.12 1613.29,828.56 1600.16,840.26 1573.60,875.96 1552.03,925.09">
        <lane id="-13465345#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="126.80" shape="1634.40,829.84 1613.93,830.20 1601.38,841.38 1575.04,876.79 1556.79,918.36">
            <param key="origId" value="13465345"/>
        </lane>
    </edge>
    <edge id="-13465345#1" from="1842086536" to="123757727" name="Club Road" priority="4" type="highway.residential" shape="1659.89,766.52 1648.76,789.96 1638.30,828.12">
        <lane id="-13465345#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="61.29" shape="1661.38,767.23 1650.31,790.54 1640.93,824.76">
            <param key="origId" value="13465345"/>
        </lane>
    </edge>
    <edge id="-13465349" from="123382688" to="123757727" name="Club Road" priority="4" type="highway.residential" shape="1635.74,961.63 1643.27,945.65 1654.75,922.12 1659.82,904.37 1659.99,879.92 1660.64,844.66 1638.30,828.12">
        <lane id="-13465349_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="135.33" shape="1637.81,953.36 1641.78,944.94 1653.20,921.53 1658.17,904.13 1658.34,879.90 1658.97,845.48 1640.31,831.66">
            <param key="origId" value="13465349"/>
        </lane>
    </edge>
    <edge id="-16906285" from="1686591015" to="1686591002" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="-16906285_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="125.71" shape="828.68,984.82 872.55,867.01">
            <param key="origId" value="16906285"/>
        </lane>
    </edge>
    <edge id="-172887971" from="1686591002" to="25583608" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="-172887971_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="13.24" shape="872.60,866.87 876.12,854.12">
            <param key="origId" value="172887971"/>
        </lane>
    </edge>
    <edge id="-172887972#0" from="1837309580" to="1837309745" name="Patrician Way" priority="4" type="highway.residential" shape="1040.40,1415.88 1034.02,1447.72 1032.14,1457.03 1015.70,1475.65 1008.03,1498.37 996.43,1524.03 988.82,1551.76 998.23,1587.72 1002.78,1611.19 1004.69,1621.07 1009.90,1632.82 1018.27,1651.70 1018.49,1670.92 1001.53,1691.12 968.18,1732.83 963.98,1752.25 958.88,1775.83 960.34,1781.20 966.07,1802.33 981.03,1815.58 1018.83,1814.36 1032.67,1822.88 1033.65,1838.66 1005.20,1847.41 962.21,1880.29 956.66,1902.98 968.05,1927.86 965.05,1965.26 964.34,2018.96 984.98,2043.20 1010.38,2044.75 1043.35,2037.00 1055.97,2042.38 1060.05,2074.97 1073.78,2096.53 1136.33,2132.38 1150.19,2153.55 1181.71,2204.37 1194.98,2242.91 1198.81,2276.68 1197.74,2286.69">
        <lane id="-172887972#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="1141.70" shape="1041.54,1418.58 1035.64,1448.04 1033.67,1457.79 1017.16,1476.49 1009.57,1498.98 997.99,1524.59 990.53,1551.77 999.84,1587.35 1004.40,1610.88 1006.27,1620.57 1011.41,1632.15 1019.92,1651.34 1020.15,1671.51 1002.81,1692.17 969.71,1733.56 965.59,1752.60 960.58,1775.79 961.93,1780.77 967.53,1801.42 981.63,1813.91 1019.27,1812.69 1034.26,1821.92 1035.38,1839.86 1005.97,1848.90 963.67,1881.25 958.40,1902.81 969.73,1927.56 966.70,1965.34 966.00,2018.36 985.78,2041.60 1010.24,2043.09 1043.50,2035.27 1057.49,2041.23 1061.64,2074.40 1074.95,2095.30 1137.49,2131.15 1151.58,2152.66 1183.21,2203.66 1196.60,2242.54 1200.47,2276.67 1199.38,2286.87">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#1" from="176887337" to="1837309580" name="Patrician Way" priority="4" type="highway.residential" shape="1166.52,1101.05 1174.45,1116.74 1172.33,1130.13 1136.51,1170.75 1116.11,1212.23 1117.18,1241.91 1111.83,1258.26 1098.59,1280.03 1101.61,1295.98 1115.84,1308.25 1135.21,1314.61 1159.41,1326.17 1162.48,1334.19 1161.34,1355.89 1153.32,1370.99 1133.01,1375.43 1104.13,1371.03 1069.39,1384.86 1040.40,1415.88">
        <lane id="-172887972#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="453.81" shape="1169.42,1103.12 1176.16,1116.47 1173.88,1130.86 1137.89,1171.68 1117.77,1212.59 1118.84,1242.14 1113.34,1258.95 1100.33,1280.35 1103.12,1295.11 1116.67,1306.79 1135.83,1313.08 1160.72,1324.97 1164.15,1333.93 1162.97,1356.34 1154.42,1372.44 1133.06,1377.11 1104.32,1372.73 1070.34,1386.26 1047.44,1410.76">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#2" from="1837309506" to="176887337" name="Patrician Way" priority="4" type="highway.residential" shape="1078.83,1126.27 1121.11,1101.04 1138.81,1096.58 1166.52,1101.05">
        <lane id="-172887972#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="85.28" shape="1081.52,1122.74 1120.47,1099.50 1138.74,1094.90 1159.55,1098.25">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#3" from="6939003701" to="1837309506" name="Patrician Way" priority="4" type="highway.residential" shape="862.07,1188.30 870.84,1205.27 898.20,1215.75 917.71,1211.04 936.30,1194.51 958.59,1179.25 985.23,1173.15 1078.83,1126.27">
        <lane id="-172887972#3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="240.26" shape="865.46,1191.27 872.02,1203.95 898.31,1214.03 916.92,1209.53 935.28,1193.21 957.92,1177.71 984.67,1171.59 1073.40,1127.14">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#4" from="373561963" to="6939003701" name="Patrician Way" priority="4" type="highway.residential" shape="827.31,1087.32 830.13,1124.55 852.17,1169.17 862.07,1188.30">
        <lane id="-172887972#4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="96.64" shape="829.40,1093.09 831.75,1124.11 853.64,1168.43 861.04,1182.73">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#5" from="6734567643" to="373561963" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="-172887972#5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="29.50" shape="827.92,1054.00 828.84,1083.48">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#6" from="25583610" to="6734567643" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="-172887972#6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="25.84" shape="826.80,1018.49 827.61,1044.31">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-172887972#7" from="1686591015" to="25583610" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="-172887972#7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="24.15" shape="831.70,986.24 827.34,1009.99">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="-173365377" from="4077324075" to="176888378" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-173365377_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.07" shape="1879.63,1119.86 1868.02,1133.70">
            <param key="origId" value="173365377"/>
        </lane>
        <lane id="-173365377_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.07" shape="1877.10,1117.74 1865.49,1131.58">
            <param key="origId" value="173365377"/>
        </lane>
    </edge>
    <edge id="-173381921" from="176888410" to="176888372" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-173381921_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1916.15,1078.47 1916.02,1078.62">
            <param key="origId" value="173381921"/>
        </lane>
        <lane id="-173381921_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1913.71,1076.25 1913.58,1076.40">
            <param key="origId" value="173381921"/>
        </lane>
    </edge>
    <edge id="-185735864#0" from="6871539244" to="16218731" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-185735864#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.23" shape="1939.33,1056.28 1935.43,1054.64">
            <param key="origId" value="185735864"/>
        </lane>
        <lane id="-185735864#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.23" shape="1940.61,1053.24 1936.71,1051.60">
            <param key="origId" value="185735864"/>
        </lane>
    </edge>
    <edge id="-185735864#1" from="632005417" to="6871539244" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1967.08,1067.10 1960.16,1061.82 1949.70,1055.29 1944.65,1053.15">
        <lane id="-185735864#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="22.86" shape="1962.91,1070.14 1957.34,1065.90 1947.41,1059.70 1943.97,1058.24">
            <param key="origId" value="185735864"/>
        </lane>
        <lane id="-185735864#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="22.86" shape="1964.91,1067.52 1959.22,1063.18 1948.94,1056.76 1945.26,1055.20">
            <param key="origId" value="185735864"/>
        </lane>
    </edge>
    <edge id="-185735872" from="122684743" to="25583608" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1238.93,846.00 1189.21,847.75 1015.70,840.94 957.50,841.73 949.99,841.82 906.29,842.37 880.99,842.69">
        <lane id="-185735872_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="347.51" shape="1232.29,847.88 1189.21,849.40 1015.68,842.59 957.52,843.38 950.01,843.47 906.31,844.02 884.95,844.29">
            <param key="origId" value="185735872"/>
        </lane>
    </edge>
    <edge id="-185735920" from="176888378" to="25583704" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-185735920_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.52" shape="1867.95,1133.78 1867.05,1135.01">
            <param key="origId" value="185735920"/>
        </lane>
        <lane id="-185735920_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.52" shape="1865.30,1131.83 1864.39,1133.05">
            <param key="origId" value="185735920"/>
        </lane>
    </edge>
    <edge id="-405545858" from="1833689906" to="1842086571" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545858_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="17.90" shape="1779.57,1018.36 1762.25,1013.85">
            <param key="origId" value="405545858"/>
        </lane>
        <lane id="-405545858_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="17.90" shape="1780.41,1015.16 1763.08,1010.65">
            <param key="origId" value="405545858"/>
        </lane>
    </edge>
    <edge id="-405545863" from="4077282622" to="123382692" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545863_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.12" shape="1369.62,859.97 1342.13,854.02">
            <param key="origId" value="405545863"/>
        </lane>
        <lane id="-405545863_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.12" shape="1370.32,856.74 1342.83,850.79">
            <param key="origId" value="405545863"/>
        </lane>
    </edge>
    <edge id="-405545872" from="123382690" to="4077282623" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545872_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="72.07" shape="1546.98,924.59 1481.45,894.59">
            <param key="origId" value="405545872"/>
        </lane>
    </edge>
    <edge id="-405545873" from="1963997432" to="4077282622" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545873_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="40.44" shape="1412.41,867.04 1373.14,857.40">
            <param key="origId" value="405545873"/>
        </lane>
    </edge>
    <edge id="-405545875" from="123382692" to="4077282621" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545875_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.26" shape="1334.85,849.41 1298.60,849.10">
            <param key="origId" value="405545875"/>
        </lane>
    </edge>
    <edge id="-405545876" from="4077282625" to="123382688" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545876_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="14.54" shape="1652.70,973.13 1639.05,968.12">
            <param key="origId" value="405545876"/>
        </lane>
        <lane id="-405545876_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="14.54" shape="1653.84,970.03 1640.19,965.02">
            <param key="origId" value="405545876"/>
        </lane>
    </edge>
    <edge id="-405545880" from="122695898" to="1963997432" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545880_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="39.92" shape="1452.17,881.05 1414.55,867.67">
            <param key="origId" value="405545880"/>
        </lane>
    </edge>
    <edge id="-405545881" from="4077282623" to="122695898" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545881_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.18" shape="1477.29,896.29 1459.11,887.55">
            <param key="origId" value="405545881"/>
        </lane>
        <lane id="-405545881_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.18" shape="1478.72,893.31 1460.54,884.57">
            <param key="origId" value="405545881"/>
        </lane>
    </edge>
    <edge id="-405545883" from="16218732" to="632005417" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545883_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="89.62" shape="2036.50,1126.10 1967.17,1069.31">
            <param key="origId" value="405545883"/>
        </lane>
    </edge>
    <edge id="-405545885" from="4077282624" to="123382690" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545885_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="16.47" shape="1569.64,938.02 1554.50,931.53">
            <param key="origId" value="405545885"/>
        </lane>
        <lane id="-405545885_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="16.47" shape="1570.94,934.99 1555.80,928.50">
            <param key="origId" value="405545885"/>
        </lane>
    </edge>
    <edge id="-405545887" from="123382688" to="4077282624" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545887_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="62.39" shape="1630.81,961.26 1573.68,936.17">
            <param key="origId" value="405545887"/>
        </lane>
    </edge>
    <edge id="-405545891" from="4077282621" to="122684743" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545891_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="54.02" shape="1295.49,852.35 1241.49,851.01">
            <param key="origId" value="405545891"/>
        </lane>
        <lane id="-405545891_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="54.02" shape="1295.57,849.05 1241.57,847.72">
            <param key="origId" value="405545891"/>
        </lane>
    </edge>
    <edge id="-405545914" from="1842086571" to="4077282625" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1759.56,1008.03 1738.90,1002.47 1655.79,968.99">
        <lane id="-405545914_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="104.57" shape="1754.16,1008.29 1738.38,1004.04 1656.54,971.07">
            <param key="origId" value="405545914"/>
        </lane>
    </edge>
    <edge id="-405545921#0" from="6871539247" to="1833689906" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1918.05,1043.02 1882.82,1030.46 1782.07,1013.89">
        <lane id="-405545921#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="134.45" shape="1914.23,1043.41 1882.41,1032.06 1783.08,1015.73">
            <param key="origId" value="405545921"/>
        </lane>
    </edge>
    <edge id="-405545921#1" from="16218731" to="6871539247" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="-405545921#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.51" shape="1925.01,1047.25 1920.77,1045.74">
            <param key="origId" value="405545921"/>
        </lane>
    </edge>
    <edge id="-405551543" from="4077324069" to="122684743" name="Melrose Avenue" priority="6" type="highway.tertiary">
        <lane id="-405551543_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="25.77" shape="1229.93,812.16 1237.72,836.73">
            <param key="origId" value="405551543"/>
        </lane>
    </edge>
    <edge id="-405551574" from="300944203" to="300944210" name="North Figueroa Street" priority="7" type="highway.secondary" shape="542.76,1109.03 515.38,1068.38 500.05,1043.35 483.83,1009.66">
        <lane id="-405551574_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="111.61" shape="536.08,1107.97 511.21,1071.06 495.70,1045.72 479.37,1011.81">
            <param key="origId" value="405551574"/>
        </lane>
        <lane id="-405551574_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="111.61" shape="538.81,1106.12 513.99,1069.27 498.60,1044.14 482.34,1010.38">
            <param key="origId" value="405551574"/>
        </lane>
    </edge>
    <edge id="-405551582" from="176888372" to="4077324073" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-405551582_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="29.81" shape="1911.93,1083.12 1892.02,1105.30">
            <param key="origId" value="405551582"/>
        </lane>
        <lane id="-405551582_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="29.81" shape="1909.48,1080.92 1889.57,1103.10">
            <param key="origId" value="405551582"/>
        </lane>
    </edge>
    <edge id="-405551583" from="4077324073" to="4077324075" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-405551583_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.35" shape="1890.18,1107.41 1881.54,1117.59">
            <param key="origId" value="405551583"/>
        </lane>
        <lane id="-405551583_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.35" shape="1887.66,1105.28 1879.03,1115.46">
            <param key="origId" value="405551583"/>
        </lane>
    </edge>
    <edge id="-405551584" from="16218731" to="4077324072" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-405551584_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.00" shape="1931.24,1055.66 1919.76,1069.53">
            <param key="origId" value="405551584"/>
        </lane>
    </edge>
    <edge id="-405551585" from="4077324074" to="300944203" name="Scholl Canyon Road" priority="7" type="highway.secondary">
        <lane id="-405551585_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.75" shape="547.32,1122.12 541.68,1115.42">
            <param key="origId" value="405551585"/>
        </lane>
        <lane id="-405551585_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.75" shape="549.84,1119.99 544.20,1113.30">
            <param key="origId" value="405551585"/>
        </lane>
    </edge>
    <edge id="-405551586" from="300943297" to="300943712" name="Scholl Canyon Road" priority="7" type="highway.secondary">
        <lane id="-405551586_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.88" shape="575.96,1162.30 572.82,1158.56">
            <param key="origId" value="405551586"/>
        </lane>
        <lane id="-405551586_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.88" shape="578.49,1160.17 575.35,1156.44">
            <param key="origId" value="405551586"/>
        </lane>
    </edge>
    <edge id="-406492896" from="4077324072" to="176888410" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="-406492896_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1920.51,1073.70 1920.38,1073.85">
            <param key="origId" value="406492896"/>
        </lane>
        <lane id="-406492896_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1918.08,1071.47 1917.95,1071.62">
            <param key="origId" value="406492896"/>
        </lane>
    </edge>
    <edge id="-4075756" from="300944203" to="1837309537" name="North Figueroa Street" priority="4" type="highway.residential" shape="542.76,1109.03 519.99,1125.06 508.23,1133.85 498.84,1143.42 495.01,1153.70 495.14,1165.52 497.65,1177.31 503.34,1189.85 510.58,1200.00 520.97,1209.34 532.99,1221.01 541.84,1233.52 548.35,1249.19 553.31,1267.26 555.38,1300.49">
        <lane id="-4075756_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="222.38" shape="537.18,1114.98 520.96,1126.40 509.32,1135.10 500.26,1144.33 496.66,1153.99 496.79,1165.34 499.23,1176.79 504.78,1189.02 511.82,1198.89 522.10,1208.13 534.25,1219.93 543.29,1232.72 549.91,1248.65 554.95,1266.99 557.03,1300.39">
            <param key="origId" value="4075756"/>
        </lane>
    </edge>
    <edge id="-410713666#0" from="1674227127" to="300943297" name="Scholl Canyon Road" priority="6" type="highway.tertiary" shape="595.23,1177.80 587.12,1167.95 582.96,1162.93">
        <lane id="-410713666#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="13.86" shape="591.93,1176.39 585.85,1169.00 583.11,1165.70">
            <param key="origId" value="410713666"/>
        </lane>
    </edge>
    <edge id="-410713666#1" from="1674227135" to="1674227127" name="Scholl Canyon Road" priority="6" type="highway.tertiary" shape="631.49,1217.59 611.86,1198.04 599.55,1183.06 595.23,1177.80">
        <lane id="-410713666#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="49.69" shape="628.54,1216.98 610.64,1199.15 598.28,1184.11 595.13,1180.28">
            <param key="origId" value="410713666"/>
        </lane>
    </edge>
    <edge id="-410713666#2" from="4125010995" to="1674227135" name="Scholl Canyon Road" priority="6" type="highway.tertiary" shape="610.45,1404.09 623.28,1400.60 655.77,1391.75 696.56,1373.92 705.70,1360.27 710.08,1353.72 715.25,1313.59 701.19,1286.14 674.09,1257.36 645.49,1231.53 631.49,1217.59">
        <lane id="-410713666#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="278.92" shape="610.02,1402.50 622.85,1399.01 655.22,1390.19 695.46,1372.60 704.33,1359.35 708.49,1353.12 713.55,1313.89 699.83,1287.10 672.93,1258.54 644.35,1232.73 632.08,1220.51">
            <param key="origId" value="410713666"/>
        </lane>
    </edge>
    <edge id="-4263494" from="300940491" to="25583610" name="Eagle Rock View Drive" priority="4" type="highway.residential" shape="646.46,1110.19 647.17,1103.10 650.22,1093.60 656.44,1083.29 667.38,1071.34 687.76,1054.57 705.83,1043.32 727.09,1033.63 747.59,1027.08 779.17,1019.63 805.24,1015.39 825.00,1013.59">
        <lane id="-4263494_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="211.80" shape="645.03,1107.89 645.55,1102.76 648.71,1092.91 655.11,1082.30 666.24,1070.14 686.80,1053.23 705.05,1041.86 726.49,1032.09 747.15,1025.49 778.85,1018.01 805.03,1013.75 819.92,1012.40">
            <param key="origId" value="4263494"/>
        </lane>
    </edge>
    <edge id="-43070196#0" from="122919934" to="17588983" name="San Rafael Avenue" priority="4" type="highway.residential" shape="1784.05,855.31 1825.30,616.72 1833.00,572.23 1850.42,471.49 1873.31,348.59 1876.18,333.15 1885.69,282.10 1888.15,268.82 1893.57,239.73 1901.90,195.03 1903.94,184.06 1894.66,166.83 1848.80,81.58 1838.73,62.85 1889.50,0.00">
        <lane id="-43070196#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="896.60" shape="1783.24,850.33 1823.67,616.44 1831.37,571.95 1848.80,471.20 1871.69,348.29 1874.56,332.85 1884.07,281.80 1886.53,268.52 1891.95,239.43 1900.28,194.73 1902.21,184.33 1893.21,167.61 1847.35,82.36 1836.76,62.67 1888.22,-1.04">
            <param key="origId" value="43070196"/>
        </lane>
    </edge>
    <edge id="-43070196#1" from="6871539241" to="122919934" name="San Rafael Avenue" priority="4" type="highway.residential">
        <lane id="-43070196#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="140.18" shape="1759.40,998.16 1781.66,859.76">
            <param key="origId" value="43070196"/>
        </lane>
    </edge>
    <edge id="-464176091" from="2817031966" to="4593189521" priority="2" type="highway.service" shape="1602.87,1093.15 1597.12,1110.89 1592.62,1118.45 1590.08,1122.54 1580.74,1139.13 1556.75,1224.72 1554.91,1226.71 1552.21,1228.10 1545.30,1229.04">
        <lane id="-464176091_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="154.66" shape="1604.40,1093.78 1598.63,1111.57 1594.03,1119.30 1591.50,1123.38 1582.28,1139.77 1558.23,1225.55 1555.92,1228.04 1552.71,1229.70 1545.52,1230.67">
            <param key="origId" value="464176091"/>
        </lane>
    </edge>
    <edge id="-47430334" from="300943712" to="4077324074" name="Scholl Canyon Road" priority="7" type="highway.secondary">
        <lane id="-47430334_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.85" shape="568.43,1152.50 547.41,1122.24">
            <param key="origId" value="47430334"/>
        </lane>
        <lane id="-47430334_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.85" shape="571.14,1150.61 550.12,1120.35">
            <param key="origId" value="47430334"/>
        </lane>
    </edge>
    <edge id="-47449750#0" from="122546682" to="1841976571" name="San Rafael Avenue" priority="6" type="highway.tertiary" shape="1840.25,1173.37 1837.04,1190.19 1822.13,1268.33 1823.42,1315.10 1832.17,1372.85 1834.26,1421.24 1831.23,1440.48 1809.58,1500.55 1807.44,1521.89 1807.86,1547.16 1800.20,1563.93 1788.49,1574.25 1772.06,1578.68 1748.15,1598.76 1745.11,1602.86 1726.39,1626.54 1725.88,1639.52 1741.10,1645.03 1769.96,1656.88 1776.47,1668.18 1778.02,1698.74 1780.05,1747.82 1787.51,1761.37 1807.70,1771.20 1818.20,1782.45 1820.46,1804.66 1809.61,1821.34 1788.02,1828.99 1769.55,1841.78 1754.34,1860.35 1744.57,1877.28 1731.84,1903.50 1728.22,1924.58 1730.92,1956.92">
        <lane id="-47449750#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="914.78" shape="1841.30,1176.69 1838.66,1190.50 1823.78,1268.46 1825.07,1314.95 1833.81,1372.69 1835.92,1421.33 1832.84,1440.89 1811.20,1500.92 1809.09,1521.96 1809.52,1547.51 1801.55,1564.94 1789.29,1575.74 1772.84,1580.18 1749.36,1599.90 1746.42,1603.86 1728.02,1627.14 1727.58,1638.38 1741.69,1643.49 1771.11,1655.57 1778.10,1667.70 1779.67,1698.66 1781.68,1747.36 1788.70,1760.12 1808.70,1769.85 1819.79,1781.73 1822.16,1805.07 1810.69,1822.71 1788.78,1830.47 1770.68,1843.00 1755.70,1861.29 1746.03,1878.05 1733.43,1904.01 1729.88,1924.65 1732.56,1956.78">
            <param key="origId" value="47449750"/>
        </lane>
    </edge>
    <edge id="-47449750#1" from="6871836465" to="122546682" name="San Rafael Avenue" priority="6" type="highway.tertiary" shape="1852.41,1148.41 1848.09,1155.65 1840.25,1173.37">
        <lane id="-47449750#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="18.33" shape="1852.48,1151.52 1849.56,1156.41 1844.44,1167.97">
            <param key="origId" value="47449750"/>
        </lane>
    </edge>
    <edge id="-47449750#2" from="25583704" to="6871836465" name="San Rafael Avenue" priority="6" type="highway.tertiary">
        <lane id="-47449750#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.78" shape="1856.60,1144.61 1855.18,1146.99">
            <param key="origId" value="47449750"/>
        </lane>
    </edge>
    <edge id="-590328541" from="5636522802" to="176887337" priority="2" type="highway.service" shape="1149.00,1036.58 1147.32,1044.09 1147.07,1060.62 1158.03,1080.55 1166.52,1101.05">
        <lane id="-590328541_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="60.81" shape="1150.61,1036.94 1148.97,1044.28 1148.73,1060.21 1159.52,1079.83 1165.24,1093.65">
            <param key="origId" value="590328541"/>
        </lane>
    </edge>
    <edge id="-595674991" from="5676746101" to="5676746466" priority="1" type="highway.track" shape="1320.55,1308.73 1326.19,1293.77 1336.57,1271.87 1341.91,1262.81 1351.14,1248.43 1363.71,1233.52 1369.06,1225.58 1373.91,1217.40 1379.38,1209.20 1386.36,1203.22 1394.60,1198.57 1401.61,1195.66 1409.49,1192.12 1414.88,1187.88 1419.24,1180.44 1425.53,1167.94 1431.61,1159.25 1438.34,1153.26 1447.54,1146.38 1456.16,1142.71 1467.83,1135.93 1480.40,1132.09">
        <lane id="-595674991_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="244.08" shape="1319.01,1308.15 1324.67,1293.12 1335.11,1271.10 1340.50,1261.95 1349.81,1247.45 1362.39,1232.52 1367.67,1224.70 1372.51,1216.52 1378.13,1208.10 1385.41,1201.86 1393.88,1197.08 1400.96,1194.15 1408.63,1190.70 1413.61,1186.78 1417.79,1179.65 1424.11,1167.09 1430.37,1158.15 1437.30,1151.98 1446.71,1144.94 1455.42,1141.23 1467.17,1134.41 1474.98,1132.02">
            <param key="origId" value="595674991"/>
        </lane>
    </edge>
    <edge id="-595674993" from="5676746227" to="5676746254" priority="1" type="highway.track" shape="1808.65,1244.52 1810.74,1231.82 1815.21,1212.81 1815.06,1199.65 1813.52,1194.24 1808.26,1188.52 1803.58,1179.34 1800.59,1167.31 1798.25,1157.24 1792.88,1152.88 1784.85,1152.85 1780.66,1153.63 1773.73,1153.59 1768.50,1150.94 1763.86,1144.84 1759.81,1137.01 1750.60,1131.33 1744.59,1125.73 1731.74,1115.54 1722.27,1109.61 1714.69,1106.87 1704.16,1105.02 1694.88,1104.14 1687.06,1101.04 1665.63,1087.86 1647.44,1075.64 1639.11,1072.79 1631.28,1069.06">
        <lane id="-595674993_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="285.90" shape="1807.02,1244.25 1809.12,1231.50 1813.56,1212.63 1813.41,1199.89 1812.04,1195.07 1806.89,1189.47 1802.02,1179.92 1798.99,1167.70 1796.77,1158.16 1792.29,1154.53 1785.00,1154.50 1780.81,1155.28 1773.33,1155.24 1767.42,1152.24 1762.46,1145.73 1758.55,1138.17 1749.59,1132.65 1743.51,1126.98 1730.79,1116.89 1721.54,1111.10 1714.26,1108.47 1703.94,1106.66 1694.49,1105.76 1686.32,1102.52 1664.74,1089.25 1646.70,1077.13 1638.49,1074.32 1630.57,1070.55">
            <param key="origId" value="595674993"/>
        </lane>
    </edge>
    <edge id="-595674994" from="5676746255" to="5676746310" priority="1" type="highway.track" shape="1728.80,1537.91 1729.01,1534.59 1734.49,1526.89 1748.23,1517.74 1753.49,1512.15 1754.12,1502.78 1755.36,1481.97 1757.05,1467.79 1758.37,1453.00 1759.06,1415.82 1756.44,1381.76 1756.41,1368.46 1762.88,1350.79 1765.39,1342.76 1765.16,1334.15 1759.68,1319.44 1752.51,1297.85 1746.76,1281.91 1738.69,1268.72 1725.35,1248.93 1713.43,1222.47 1699.20,1188.91 1693.08,1173.22 1684.40,1160.16 1680.22,1152.20 1679.27,1144.46 1676.10,1137.59 1669.71,1130.40 1661.10,1124.48 1652.92,1122.36 1646.01,1124.03 1637.92,1129.79 1633.31,1137.48 1629.49,1149.83 1626.42,1161.80 1623.13,1177.23 1621.77,1188.20 1621.59,1194.73 1623.27,1199.75 1626.18,1205.87 1629.24,1213.97 1632.03,1231.04 1634.17,1245.42 1634.03,1254.04 1633.15,1263.65 1631.30,1275.00 1631.00,1281.28 1629.96,1287.32 1625.93,1292.42 1618.82,1297.91 1611.82,1301.56 1604.82,1305.96 1599.36,1315.00 1595.00,1323.43 1588.76,1328.79 1582.10,1330.22">
        <lane id="-595674994_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="705.46" shape="1727.15,1537.81 1727.39,1534.02 1733.32,1525.69 1747.16,1516.47 1751.88,1511.45 1752.47,1502.68 1753.72,1481.82 1755.41,1467.62 1756.72,1452.91 1757.41,1415.87 1754.79,1381.83 1754.76,1368.17 1761.32,1350.26 1763.73,1342.53 1763.52,1334.47 1758.12,1319.99 1750.95,1298.39 1745.26,1282.63 1737.30,1269.61 1723.90,1249.74 1711.92,1223.13 1697.67,1189.53 1691.61,1173.99 1682.98,1161.00 1678.62,1152.70 1677.66,1144.92 1674.70,1138.50 1668.61,1131.65 1660.40,1126.00 1652.91,1124.06 1646.71,1125.56 1639.16,1130.93 1634.83,1138.16 1631.08,1150.28 1628.03,1162.18 1624.76,1177.50 1623.42,1188.32 1623.25,1194.48 1624.80,1199.13 1627.70,1205.22 1630.84,1213.54 1633.66,1230.79 1635.82,1245.31 1635.68,1254.13 1634.79,1263.86 1632.94,1275.17 1632.64,1281.46 1631.51,1288.01 1627.10,1293.60 1619.71,1299.31 1612.64,1302.99 1606.03,1307.15 1600.80,1315.81 1596.32,1324.47 1589.52,1330.32 1582.45,1331.83">
            <param key="origId" value="595674994"/>
        </lane>
    </edge>
    <edge id="-595674995#0" from="5676746466" to="5676746311" priority="1" type="highway.track" shape="1480.40,1132.09 1481.72,1139.46 1488.52,1149.98 1490.56,1156.35 1491.39,1163.35 1490.80,1177.40 1488.55,1185.30 1484.29,1191.26 1478.29,1196.62 1473.05,1203.58 1471.29,1211.96 1468.31,1221.11 1463.22,1229.66 1460.19,1235.60 1459.74,1250.13 1458.96,1268.73 1457.19,1285.74 1449.87,1295.30 1442.20,1305.73 1442.30,1313.97 1446.82,1319.59 1455.60,1320.47 1466.71,1318.37 1492.12,1312.79 1493.16,1317.21 1493.85,1323.10 1493.05,1328.78 1504.82,1331.35 1523.06,1336.19 1527.93,1340.07 1532.59,1347.52 1533.32,1357.24 1532.30,1365.38 1532.85,1370.18 1535.65,1371.19 1537.77,1368.39 1541.56,1358.62 1543.69,1351.03 1545.36,1339.69 1545.33,1331.75 1547.15,1324.03 1550.19,1319.19 1556.79,1312.35">
        <lane id="-595674995#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="394.72" shape="1482.93,1136.88 1483.29,1138.84 1490.02,1149.27 1492.18,1156.00 1493.04,1163.29 1492.44,1177.66 1490.06,1186.03 1485.53,1192.37 1479.51,1197.74 1474.59,1204.28 1472.89,1212.39 1469.82,1221.80 1464.67,1230.46 1461.83,1236.02 1461.39,1250.19 1460.61,1268.85 1458.78,1286.37 1451.19,1296.29 1443.86,1306.26 1443.94,1313.38 1447.67,1318.02 1455.53,1318.80 1466.38,1316.75 1493.35,1310.83 1494.79,1316.92 1495.51,1323.12 1494.90,1327.49 1505.21,1329.75 1523.82,1334.68 1529.18,1338.96 1534.20,1346.99 1534.98,1357.28 1533.96,1365.39 1534.37,1368.98 1535.07,1369.23 1536.32,1367.58 1539.99,1358.10 1542.07,1350.69 1543.71,1339.57 1543.68,1331.56 1545.61,1323.38 1548.88,1318.17 1555.60,1311.20">
            <param key="origId" value="595674995"/>
        </lane>
    </edge>
    <edge id="-595674995#1" from="5676746666" to="5676746466" priority="1" type="highway.track" shape="1472.83,1076.17 1472.99,1079.62 1474.03,1084.66 1477.63,1096.18 1480.59,1106.61 1480.96,1116.83 1482.51,1122.72 1481.83,1128.02 1480.40,1132.09">
        <lane id="-595674995#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="48.10" shape="1475.35,1082.90 1475.63,1084.25 1479.21,1095.71 1482.23,1106.35 1482.60,1116.59 1484.19,1122.61 1483.44,1128.40 1483.00,1129.67">
            <param key="origId" value="595674995"/>
        </lane>
    </edge>
    <edge id="-595674995#2" from="5676746452" to="5676746666" priority="1" type="highway.track" shape="1519.52,1071.44 1511.35,1070.68 1501.69,1069.56 1495.83,1066.06 1489.27,1064.54 1480.25,1065.13 1474.97,1069.01 1472.83,1076.17">
        <lane id="-595674995#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="49.48" shape="1519.37,1073.08 1511.18,1072.32 1501.15,1071.16 1495.21,1067.61 1489.13,1066.20 1480.84,1066.75 1476.39,1070.01 1475.20,1074.02">
            <param key="origId" value="595674995"/>
        </lane>
    </edge>
    <edge id="-595674997" from="5676746666" to="5676746468" priority="1" type="highway.track" shape="1472.83,1076.17 1468.53,1078.81 1462.00,1081.47 1454.97,1082.53 1447.67,1082.37 1438.65,1082.72 1430.12,1083.55 1421.36,1085.63 1413.72,1087.07 1392.71,1088.30 1378.85,1087.84 1364.73,1085.66 1351.09,1082.74 1337.57,1079.57 1327.30,1078.34 1318.76,1078.56 1312.54,1074.45 1298.96,1066.73 1290.86,1060.91 1285.50,1056.78 1280.48,1050.94 1273.61,1044.99 1269.00,1042.08 1262.73,1034.34 1257.30,1024.80 1251.27,1017.05 1240.78,1001.78 1234.18,993.37 1230.25,990.28 1224.53,987.33 1217.37,982.85 1214.67,979.31 1213.58,975.70 1214.32,970.58 1215.63,966.38 1216.57,961.38 1215.04,957.52 1210.68,955.36 1202.22,956.19 1190.03,961.08 1183.20,963.67 1177.02,963.87 1167.54,962.62 1160.05,961.98 1152.89,962.74 1142.22,965.38 1121.43,969.68 1113.65,970.39 1106.97,970.40 1091.25,969.05 1060.27,969.03 1053.91,969.60 1045.34,971.61 1038.26,974.21 1015.48,983.64 1004.48,988.76 995.33,994.16 987.23,999.79 969.16,1014.04 948.20,1030.40 938.27,1038.64 913.22,1053.45 897.63,1063.61 891.35,1065.65 884.07,1067.09 878.53,1069.74 873.63,1073.85 863.18,1078.90 852.22,1083.58 848.28,1084.62 846.28,1082.67 846.49,1079.09 850.28,1075.98 858.38,1070.71 865.00,1064.48 875.74,1052.66 888.66,1036.75 901.58,1019.99 920.00,998.11 929.36,983.96 937.14,972.31 956.31,940.44 970.14,928.35 1039.26,916.04 1113.57,910.31 1181.13,907.87 1186.04,909.79 1189.62,914.86 1194.35,917.51 1202.00,920.61 1212.68,925.17 1224.40,928.61 1228.59,927.33 1233.29,926.66 1239.86,928.18 1249.66,931.14 1256.72,931.18 1263.64,931.24 1279.39,935.36 1307.31,943.34 1333.41,949.02 1342.92,954.13 1355.96,958.11 1390.56,966.33 1410.29,972.13 1425.23,981.20 1432.83,985.54 1448.44,988.06 1463.91,989.86 1485.32,991.33 1499.95,993.50 1514.08,996.42 1523.78,1000.98 1542.67,1009.64 1547.27,1011.92 1553.61,1014.31 1562.61,1023.07">
        <lane id="-595674997_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="1549.94" shape="1467.87,1080.86 1462.44,1083.07 1455.08,1084.18 1447.68,1084.02 1438.76,1084.37 1430.39,1085.18 1421.70,1087.24 1413.92,1088.71 1392.73,1089.95 1378.70,1089.49 1364.43,1087.28 1350.73,1084.35 1337.28,1081.20 1327.22,1079.99 1318.28,1080.22 1311.68,1075.86 1298.07,1068.12 1289.87,1062.23 1284.36,1057.98 1279.31,1052.11 1272.62,1046.32 1267.89,1043.33 1261.36,1035.27 1255.92,1025.72 1249.94,1018.02 1239.45,1002.76 1233.00,994.54 1229.35,991.67 1223.71,988.77 1216.24,984.09 1213.18,980.07 1211.89,975.83 1212.71,970.21 1214.03,965.98 1214.86,961.54 1213.74,958.72 1210.37,957.05 1202.62,957.81 1190.63,962.62 1183.53,965.31 1176.94,965.52 1167.36,964.26 1160.07,963.64 1153.18,964.37 1142.59,966.99 1121.67,971.31 1113.73,972.04 1106.90,972.05 1091.18,970.70 1060.34,970.68 1054.17,971.23 1045.81,973.19 1038.86,975.75 1016.14,985.15 1005.25,990.22 996.22,995.55 988.21,1001.12 970.18,1015.34 949.23,1031.69 939.22,1039.99 914.09,1054.85 898.35,1065.11 891.77,1067.25 884.59,1068.67 879.43,1071.14 874.53,1075.25 863.86,1080.40 852.76,1085.14 847.80,1086.45 844.59,1083.33 844.89,1078.27 849.30,1074.65 857.36,1069.41 863.82,1063.32 874.49,1051.58 887.37,1035.73 900.29,1018.95 918.68,997.12 927.99,983.05 935.75,971.43 955.03,939.37 969.40,926.81 1039.05,914.40 1113.48,908.66 1181.41,906.21 1187.10,908.43 1190.75,913.60 1195.07,916.02 1202.63,919.09 1213.24,923.61 1224.39,926.89 1228.23,925.71 1233.36,924.98 1240.28,926.58 1249.91,929.49 1256.73,929.53 1263.86,929.59 1279.83,933.77 1307.71,941.74 1333.99,947.46 1343.56,952.60 1356.39,956.52 1390.98,964.73 1410.96,970.61 1426.07,979.78 1433.39,983.96 1448.67,986.43 1464.06,988.22 1485.50,989.69 1500.24,991.87 1514.61,994.84 1524.47,999.48 1543.38,1008.15 1547.93,1010.41 1554.51,1012.89 1563.76,1021.89">
            <param key="origId" value="595674997"/>
        </lane>
    </edge>
    <edge id="-690717635" from="6480797395" to="300940491" priority="2" type="highway.service" shape="736.46,1196.07 729.20,1197.45 721.85,1201.47 691.95,1226.27 685.72,1224.20 670.10,1203.01 660.21,1183.66 657.18,1168.86 655.40,1139.90 646.46,1110.19">
        <lane id="-690717635_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="175.16" shape="736.77,1197.69 729.76,1199.02 722.78,1202.84 692.30,1228.12 684.70,1225.60 668.69,1203.88 658.64,1184.21 655.54,1169.08 653.76,1140.19 648.29,1122.00">
            <param key="origId" value="690717635"/>
        </lane>
    </edge>
    <edge id="-715690956" from="6726061784" to="122919932" priority="2" type="highway.service" shape="1934.26,861.96 1928.41,865.88 1916.11,868.56 1893.12,871.66 1877.48,866.87">
        <lane id="-715690956_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="59.77" shape="1935.18,863.33 1929.07,867.43 1916.40,870.19 1892.98,873.34 1877.86,868.71">
            <param key="origId" value="715690956"/>
        </lane>
    </edge>
    <edge id="-716689195#0" from="6731830145" to="6731830143" priority="2" type="highway.service" shape="709.41,884.12 692.84,880.42 715.25,812.76">
        <lane id="-716689195#0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="87.49" shape="704.74,884.77 690.70,881.63 713.68,812.24">
            <param key="origId" value="716689195"/>
        </lane>
    </edge>
    <edge id="-716689195#1" from="6731830152" to="6731830145" priority="2" type="highway.service" shape="813.62,840.77 812.20,852.51 811.81,871.64 810.26,878.09 804.90,880.72 798.64,880.26 779.91,881.22 738.93,884.89 709.41,884.12">
        <lane id="-716689195#1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="127.79" shape="814.28,849.03 813.85,852.63 813.46,871.85 811.68,879.23 805.23,882.40 798.62,881.91 780.03,882.87 738.98,886.54 715.28,885.92">
            <param key="origId" value="716689195"/>
        </lane>
    </edge>
    <edge id="-716689196" from="6731830153" to="6731830145" priority="2" type="highway.service">
        <lane id="-716689196_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="62.09" shape="732.93,820.28 712.88,879.05">
            <param key="origId" value="716689196"/>
        </lane>
    </edge>
    <edge id="-717048165#0" from="6734567641" to="373561963" priority="2" type="highway.service" shape="778.27,1121.27 782.28,1118.29 800.16,1102.23 811.45,1093.59 827.31,1087.32">
        <lane id="-717048165#0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="50.32" shape="780.90,1117.26 781.23,1117.01 799.11,1100.96 810.63,1092.14 821.21,1087.96">
            <param key="origId" value="717048165"/>
        </lane>
    </edge>
    <edge id="-717048165#1" from="6734567640" to="6734567641" priority="2" type="highway.service" shape="782.92,1151.77 765.27,1130.93 778.27,1121.27">
        <lane id="-717048165#1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="42.01" shape="781.66,1152.84 762.87,1130.65 773.26,1122.94">
            <param key="origId" value="717048165"/>
        </lane>
    </edge>
    <edge id="-717048166" from="6734567642" to="6734567641" priority="2" type="highway.service">
        <lane id="-717048166_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="42.31" shape="748.41,1084.52 776.22,1116.41">
            <param key="origId" value="717048166"/>
        </lane>
    </edge>
    <edge id="-717048167" from="6734567649" to="6734567643" priority="2" type="highway.service" shape="765.47,1074.02 773.77,1078.61 785.93,1069.98 793.23,1063.74 801.38,1056.80 809.68,1052.99 826.09,1048.41">
        <lane id="-717048167_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="63.73" shape="766.27,1072.58 773.66,1076.66 784.91,1068.68 792.16,1062.48 800.48,1055.40 809.11,1051.44 820.21,1048.34">
            <param key="origId" value="717048167"/>
        </lane>
    </edge>
    <edge id="-723816908#0" from="6788600558" to="6788600554" priority="2" type="highway.service">
        <lane id="-723816908#0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="11.97" shape="1588.62,1081.70 1600.23,1084.63">
            <param key="origId" value="723816908"/>
        </lane>
    </edge>
    <edge id="-723816908#1" from="6788600556" to="6788600558" priority="2" type="highway.service" shape="1573.97,1045.41 1565.01,1077.43 1583.56,1082.12">
        <lane id="-723816908#1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="41.11" shape="1574.70,1048.93 1567.05,1076.25 1579.41,1079.37">
            <param key="origId" value="723816908"/>
        </lane>
    </edge>
    <edge id="-723816908#2" from="6788600558" to="6788600556" priority="2" type="highway.service" shape="1583.56,1082.12 1592.20,1050.17 1573.97,1045.41">
        <lane id="-723816908#2_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="40.61" shape="1583.22,1077.05 1590.17,1051.35 1576.64,1047.81">
            <param key="origId" value="723816908"/>
        </lane>
    </edge>
    <edge id="-733670650" from="1842086571" to="6871539241" name="San Rafael Avenue" priority="4" type="highway.residential">
        <lane id="-733670650_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.20" shape="1758.71,1002.58 1758.74,1002.38">
            <param key="origId" value="733670650"/>
        </lane>
    </edge>
    <edge id="-741201467" from="6939003714" to="6939003701" priority="2" type="highway.service" shape="811.29,1192.03 809.61,1186.30 812.15,1177.87 815.19,1173.86 822.76,1169.17 828.65,1168.38 832.02,1169.24 835.60,1172.90 837.12,1178.94 840.52,1185.58 843.34,1190.07 848.19,1191.10 853.46,1190.88 862.07,1188.30">
        <lane id="-741201467_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="78.65" shape="809.71,1192.49 807.89,1186.29 810.66,1177.11 814.06,1172.62 822.19,1167.58 828.75,1166.70 832.88,1167.76 837.09,1172.06 838.67,1178.36 841.96,1184.76 844.37,1188.60 848.33,1189.44 853.18,1189.24 856.40,1188.28">
            <param key="origId" value="741201467"/>
        </lane>
    </edge>
    <edge id="119257908#0" from="300944379" to="300944436" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="535.67,1042.94 598.58,1008.33 656.80,977.72 707.97,954.28 754.45,935.62 797.02,920.94 834.86,908.69 894.82,891.45 942.18,880.65 985.63,873.06 1032.27,868.59 1082.11,866.44 1147.80,866.46 1200.06,868.22">
        <lane id="119257908#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="696.97" shape="532.62,1037.08 595.45,1002.52 653.89,971.79 705.36,948.21 752.14,929.43 794.93,914.68 832.93,902.38 893.17,885.06 940.88,874.18 984.75,866.51 1031.81,862.00 1081.97,859.84 1147.91,859.86 1198.87,861.58">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="696.97" shape="534.21,1039.97 597.02,1005.42 655.34,974.76 706.67,951.25 753.30,932.53 795.97,917.81 833.90,905.53 894.00,888.25 941.53,877.41 985.19,869.79 1032.04,865.30 1082.04,863.14 1147.86,863.16 1198.76,864.87">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="696.97" shape="535.81,1042.87 598.58,1008.33 656.80,977.72 707.97,954.28 754.45,935.62 797.02,920.94 834.86,908.69 894.82,891.45 942.18,880.65 985.63,873.06 1032.27,868.59 1082.11,866.44 1147.80,866.46 1198.65,868.17">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="696.97" shape="537.40,1045.76 600.14,1011.24 658.26,980.68 709.27,957.31 755.60,938.71 798.07,924.07 835.82,911.85 895.64,894.65 942.83,883.89 986.07,876.33 1032.50,871.88 1082.18,869.74 1147.74,869.76 1198.53,871.47">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="696.97" shape="538.99,1048.65 601.71,1014.14 659.71,983.65 710.58,960.35 756.76,941.81 799.11,927.20 836.79,915.00 896.47,897.84 943.48,887.12 986.51,879.61 1032.73,875.18 1082.25,873.04 1147.69,873.06 1198.42,874.77">
            <param key="origId" value="119257908"/>
        </lane>
    </edge>
    <edge id="119257908#1" from="119257908#1-AddedOnRampNode" to="119257908#1-AddedOffRampNode" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1299.52,878.09 1340.46,885.27 1513.43,934.80 1532.86,943.27">
        <lane id="119257908#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="239.68" shape="1302.14,871.85 1341.94,878.83 1515.67,928.58 1534.12,936.62">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="239.68" shape="1301.57,875.10 1341.20,882.05 1514.55,931.69 1532.81,939.65">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="239.68" shape="1301.00,878.35 1340.46,885.27 1513.43,934.80 1531.49,942.67">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="239.68" shape="1300.43,881.60 1339.72,888.49 1512.31,937.91 1530.17,945.70">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="239.68" shape="1299.86,884.85 1338.98,891.71 1511.19,941.02 1528.85,948.72">
            <param key="origId" value="119257908"/>
        </lane>
    </edge>
    <edge id="119257908#1-AddedOffRampEdge" from="119257908#1-AddedOffRampNode" to="1686591010" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1533.50,941.81 1625.17,981.77">
        <lane id="119257908#1-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.50" shape="1538.17,934.85 1628.47,974.21">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.50" shape="1536.85,937.87 1627.15,977.23">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.50" shape="1535.53,940.90 1625.83,980.26">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.50" shape="1534.21,943.92 1624.51,983.28">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOffRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.50" shape="1532.90,946.95 1623.19,986.31">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOffRampEdge_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.50" shape="1531.58,949.97 1621.87,989.33">
            <param key="origId" value="119257908"/>
        </lane>
    </edge>
    <edge id="119257908#1-AddedOnRampEdge" from="300944436" to="119257908#1-AddedOnRampNode" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1200.19,866.63 1244.57,870.05 1284.39,873.82 1299.80,876.52">
        <lane id="119257908#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.20" acceleration="1" shape="1202.27,858.52 1245.28,861.83 1285.49,865.64 1299.74,868.13">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.20" shape="1202.02,861.81 1244.99,865.12 1285.05,868.91 1299.17,871.38">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.20" shape="1201.76,865.10 1244.71,868.41 1284.61,872.18 1298.60,874.64">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.20" shape="1201.51,868.39 1244.43,871.69 1284.17,875.46 1298.04,877.89">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOnRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.20" shape="1201.25,871.68 1244.15,874.98 1283.73,878.73 1297.47,881.14">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#1-AddedOnRampEdge_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.20" shape="1201.00,874.97 1243.86,878.27 1283.29,882.00 1296.90,884.39">
            <param key="origId" value="119257908"/>
        </lane>
    </edge>
    <edge id="119257908#2" from="1686591010" to="1842086610" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1624.53,983.23 1869.78,1087.77 1994.87,1149.00 2147.59,1245.64">
        <lane id="119257908#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="576.61" shape="1632.15,979.30 1872.53,1081.77 1998.09,1143.23 2147.29,1237.64">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="576.61" shape="1630.85,982.34 1871.15,1084.77 1996.48,1146.12 2145.53,1240.43">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="576.61" shape="1629.56,985.37 1869.78,1087.77 1994.87,1149.00 2143.77,1243.22">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="576.61" shape="1628.26,988.41 1868.41,1090.77 1993.26,1151.88 2142.00,1246.01">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#2_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="576.61" shape="1626.97,991.44 1867.03,1093.77 1991.65,1154.77 2140.24,1248.80">
            <param key="origId" value="119257908"/>
        </lane>
    </edge>
    <edge id="119257908#3" from="1842086610" to="632089468" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="2148.42,1244.27 2163.41,1253.28">
        <lane id="119257908#3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5" length="17.49" acceleration="1" shape="2152.67,1237.20 2167.66,1246.21">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5" length="17.49" shape="2150.97,1240.03 2165.96,1249.04">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#3_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5" length="17.49" shape="2149.27,1242.86 2164.26,1251.87">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#3_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5" length="17.49" shape="2147.57,1245.68 2162.56,1254.70">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#3_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5" length="17.49" shape="2145.87,1248.51 2160.86,1257.52">
            <param key="origId" value="119257908"/>
        </lane>
        <lane id="119257908#3_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5" length="17.49" shape="2144.17,1251.34 2159.16,1260.35">
            <param key="origId" value="119257908"/>
        </lane>
    </edge>
    <edge id="119257914" from="300944378" to="300944379" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center">
        <lane id="119257914_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="61.28" shape="479.06,1067.69 532.26,1037.29">
            <param key="origId" value="119257914"/>
        </lane>
        <lane id="119257914_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="61.28" shape="480.69,1070.55 533.90,1040.15">
            <param key="origId" value="119257914"/>
        </lane>
        <lane id="119257914_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="61.28" shape="482.33,1073.42 535.54,1043.02">
            <param key="origId" value="119257914"/>
        </lane>
        <lane id="119257914_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="61.28" shape="483.97,1076.28 537.17,1045.88">
            <param key="origId" value="119257914"/>
        </lane>
        <lane id="119257914_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="61.28" shape="485.60,1079.15 538.81,1048.75">
            <param key="origId" value="119257914"/>
        </lane>
    </edge>
    <edge id="13277551#0" from="122546682" to="6788600554" priority="4" type="highway.residential" shape="1840.25,1173.37 1787.85,1112.58 1752.72,1091.81 1664.78,1062.89 1635.49,1049.93 1624.40,1049.83 1616.34,1056.51 1608.95,1072.30 1604.55,1087.42">
        <lane id="13277551#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="285.52" shape="1834.67,1169.42 1786.78,1113.86 1752.03,1093.32 1664.19,1064.43 1635.13,1051.58 1624.99,1051.49 1617.68,1057.54 1610.50,1072.88 1607.43,1083.43">
            <param key="origId" value="13277551"/>
        </lane>
    </edge>
    <edge id="13277551#1" from="6788600554" to="2817031966" priority="4" type="highway.residential">
        <lane id="13277551#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.97" shape="1604.76,1092.56 1604.49,1093.49">
            <param key="origId" value="13277551"/>
        </lane>
    </edge>
    <edge id="13299636" from="122695898" to="1842086439" name="San Miguel Road" priority="4" type="highway.residential" shape="1456.81,880.95 1555.04,689.96 1641.66,528.51 1686.68,436.87 1739.41,328.71">
        <lane id="13299636_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="612.24" shape="1459.07,872.96 1553.58,689.19 1640.19,527.76 1685.20,436.14 1737.93,327.99">
            <param key="origId" value="13299636"/>
        </lane>
    </edge>
    <edge id="13338010" from="122919932" to="122919934" name="San Rafael Lane" priority="4" type="highway.residential" shape="1877.48,866.87 1867.72,869.29 1784.05,855.31">
        <lane id="13338010_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="89.90" shape="1877.00,868.69 1867.79,870.97 1788.48,857.72">
            <param key="origId" value="13338010"/>
        </lane>
    </edge>
    <edge id="13339874" from="1837309506" to="1837309580" name="Kenworthy Drive" priority="4" type="highway.residential" shape="1078.83,1126.27 1085.89,1147.35 1082.21,1163.89 1075.33,1181.79 1034.59,1206.20 1023.25,1242.08 1019.41,1256.23 1008.12,1268.05 999.64,1282.78 998.25,1293.79 1017.20,1318.41 1042.41,1342.67 1046.70,1349.54 1047.19,1359.21 1038.12,1381.68 1038.09,1395.53 1040.40,1415.88">
        <lane id="13339874_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="331.50" shape="1082.06,1130.72 1087.60,1147.26 1083.79,1164.37 1076.67,1182.91 1035.97,1207.29 1024.83,1242.54 1020.89,1257.07 1009.45,1269.05 1001.24,1283.32 999.97,1293.32 1018.43,1317.31 1043.70,1341.62 1048.33,1349.03 1048.86,1359.49 1039.77,1382.00 1039.74,1395.44 1041.08,1407.20">
            <param key="origId" value="13339874"/>
        </lane>
    </edge>
    <edge id="13450866" from="123382692" to="1842086442" name="Annandale Road" priority="4" type="highway.residential" shape="1336.71,847.78 1526.86,477.88 1546.92,423.98 1565.90,371.20">
        <lane id="13450866_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="520.15" shape="1339.43,838.89 1525.35,477.21 1545.37,423.41 1564.35,370.64">
            <param key="origId" value="13450866"/>
        </lane>
    </edge>
    <edge id="13465345#0" from="123382690" to="123757727" name="Club Road" priority="4" type="highway.residential" shape="1552.03,925.09 1573.60,875.96 1600.16,840.26 1613.29,828.56 1638.30,828.12">
        <lane id="13465345#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="130.67" shape="1553.77,917.03 1572.16,875.13 1598.94,839.14 1612.65,826.92 1634.34,826.54">
            <param key="origId" value="13465345"/>
        </lane>
    </edge>
    <edge id="13465345#1" from="123757727" to="1842086536" name="Club Road" priority="4" type="highway.residential" shape="1638.30,828.12 1648.76,789.96 1659.89,766.52">
        <lane id="13465345#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="61.87" shape="1637.75,823.89 1647.21,789.38 1658.40,765.81">
            <param key="origId" value="13465345"/>
        </lane>
    </edge>
    <edge id="13465349" from="123757727" to="123382688" name="Club Road" priority="4" type="highway.residential" shape="1638.30,828.12 1660.64,844.66 1659.99,879.92 1659.82,904.37 1654.75,922.12 1643.27,945.65 1635.74,961.63">
        <lane id="13465349_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="140.13" shape="1642.28,829.01 1662.31,843.84 1661.64,879.94 1661.47,904.61 1656.30,922.71 1644.76,946.36 1640.80,954.77">
            <param key="origId" value="13465349"/>
        </lane>
    </edge>
    <edge id="154975371" from="1674227121" to="1674227135" priority="1" type="highway.footway" spreadType="center" shape="627.63,1149.82 625.38,1156.34 629.63,1178.08 638.94,1187.71 643.59,1196.62 644.37,1204.47 631.49,1217.59">
        <lane id="154975371_0" index="0" allow="pedestrian" speed="2.78" length="71.80" width="2.00" shape="626.91,1151.91 625.38,1156.34 629.63,1178.08 638.94,1187.71 643.59,1196.62 644.37,1204.47 634.82,1214.20">
            <param key="origId" value="154975371"/>
        </lane>
    </edge>
    <edge id="154975374" from="1674227127" to="1674227121" priority="1" type="highway.footway" spreadType="center" shape="595.23,1177.80 606.50,1163.87 609.63,1144.29 613.43,1140.42 618.75,1141.89 624.13,1147.04 627.63,1149.82">
        <lane id="154975374_0" index="0" allow="pedestrian" speed="2.78" length="53.38" width="2.00" shape="598.39,1173.90 606.50,1163.87 609.63,1144.29 613.43,1140.42 618.75,1141.89 624.13,1147.04 625.90,1148.45">
            <param key="origId" value="154975374"/>
        </lane>
    </edge>
    <edge id="156415534" from="300945599" to="15336477" priority="12" type="highway.motorway_link" spreadType="center" shape="521.95,1020.25 540.01,1008.22 558.07,995.41 568.23,984.26 572.07,974.76 573.50,962.14 572.58,950.34 569.27,938.55 562.84,929.17 552.45,920.63 542.10,915.23 528.62,913.03 514.38,913.98 498.33,920.51 471.55,931.77 449.11,935.99">
        <lane id="156415534_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="232.79" shape="521.95,1020.25 540.01,1008.22 558.07,995.41 568.23,984.26 572.07,974.76 573.50,962.14 572.58,950.34 569.27,938.55 562.84,929.17 552.45,920.63 542.10,915.23 528.62,913.03 514.38,913.98 498.33,920.51 471.55,931.77 455.80,934.73">
            <param key="origId" value="156415534"/>
        </lane>
    </edge>
    <edge id="16906285" from="1686591002" to="1686591015" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="16906285_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="125.71" shape="875.65,868.16 831.78,985.97">
            <param key="origId" value="16906285"/>
        </lane>
    </edge>
    <edge id="172887971" from="25583608" to="1686591002" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="172887971_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="13.24" shape="879.30,855.00 875.78,867.75">
            <param key="origId" value="172887971"/>
        </lane>
    </edge>
    <edge id="172887972#0" from="1837309745" to="1837309580" name="Patrician Way" priority="4" type="highway.residential" shape="1197.74,2286.69 1198.81,2276.68 1194.98,2242.91 1181.71,2204.37 1150.19,2153.55 1136.33,2132.38 1073.78,2096.53 1060.05,2074.97 1055.97,2042.38 1043.35,2037.00 1010.38,2044.75 984.98,2043.20 964.34,2018.96 965.05,1965.26 968.05,1927.86 956.66,1902.98 962.21,1880.29 1005.20,1847.41 1033.65,1838.66 1032.67,1822.88 1018.83,1814.36 981.03,1815.58 966.07,1802.33 960.34,1781.20 958.88,1775.83 963.98,1752.25 968.18,1732.83 1001.53,1691.12 1018.49,1670.92 1018.27,1651.70 1009.90,1632.82 1004.69,1621.07 1002.78,1611.19 998.23,1587.72 988.82,1551.76 996.43,1524.03 1008.03,1498.37 1015.70,1475.65 1032.14,1457.03 1034.02,1447.72 1040.40,1415.88">
        <lane id="172887972#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="1141.04" shape="1196.10,2286.51 1197.15,2276.69 1193.36,2243.28 1180.21,2205.08 1148.80,2154.44 1135.17,2133.61 1072.61,2097.76 1058.46,2075.54 1054.45,2043.53 1043.20,2038.73 1010.52,2046.41 984.18,2044.80 962.68,2019.56 963.40,1965.18 966.37,1928.16 954.92,1903.15 960.75,1879.33 1004.43,1845.92 1031.92,1837.46 1031.08,1823.84 1018.39,1816.03 980.43,1817.25 964.61,1803.24 958.75,1781.63 957.18,1775.87 962.37,1751.90 966.65,1732.10 1000.25,1690.07 1016.83,1670.33 1016.62,1652.06 1008.39,1633.49 1003.11,1621.57 1001.16,1611.50 996.62,1588.09 987.11,1551.75 994.87,1523.47 1006.49,1497.76 1014.24,1474.81 1030.61,1456.27 1032.40,1447.40 1038.31,1417.93">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#1" from="1837309580" to="176887337" name="Patrician Way" priority="4" type="highway.residential" shape="1040.40,1415.88 1069.39,1384.86 1104.13,1371.03 1133.01,1375.43 1153.32,1370.99 1161.34,1355.89 1162.48,1334.19 1159.41,1326.17 1135.21,1314.61 1115.84,1308.25 1101.61,1295.98 1098.59,1280.03 1111.83,1258.26 1117.18,1241.91 1116.11,1212.23 1136.51,1170.75 1172.33,1130.13 1174.45,1116.74 1166.52,1101.05">
        <lane id="172887972#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="449.59" shape="1045.03,1408.51 1068.44,1383.46 1103.94,1369.33 1132.96,1373.75 1152.22,1369.54 1159.71,1355.44 1160.81,1334.45 1158.10,1327.37 1134.59,1316.14 1115.01,1309.71 1100.10,1296.85 1096.85,1279.71 1110.32,1257.57 1115.52,1241.68 1114.45,1211.87 1135.13,1169.82 1170.78,1129.40 1172.74,1117.01 1166.47,1104.61">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#2" from="176887337" to="1837309506" name="Patrician Way" priority="4" type="highway.residential" shape="1166.52,1101.05 1138.81,1096.58 1121.11,1101.04 1078.83,1126.27">
        <lane id="172887972#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="82.95" shape="1159.03,1101.51 1138.88,1098.26 1121.75,1102.58 1083.21,1125.58">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#3" from="1837309506" to="6939003701" name="Patrician Way" priority="4" type="highway.residential" shape="1078.83,1126.27 985.23,1173.15 958.59,1179.25 936.30,1194.51 917.71,1211.04 898.20,1215.75 870.84,1205.27 862.07,1188.30">
        <lane id="172887972#3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="245.60" shape="1074.88,1130.09 985.79,1174.71 959.26,1180.79 937.32,1195.81 918.50,1212.55 898.09,1217.47 869.66,1206.59 862.53,1192.79">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#4" from="6939003701" to="373561963" name="Patrician Way" priority="4" type="highway.residential" shape="862.07,1188.30 852.17,1169.17 830.13,1124.55 827.31,1087.32">
        <lane id="172887972#4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="97.98" shape="858.11,1184.24 850.70,1169.91 828.51,1124.99 826.11,1093.34">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#5" from="373561963" to="6734567643" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="172887972#5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="29.50" shape="825.54,1083.59 824.62,1054.10">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#6" from="6734567643" to="25583610" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="172887972#6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="25.84" shape="824.31,1044.42 823.51,1018.59">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="172887972#7" from="25583610" to="1686591015" name="Patrician Way" priority="4" type="highway.residential">
        <lane id="172887972#7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="24.15" shape="824.09,1009.39 828.46,985.64">
            <param key="origId" value="172887972"/>
        </lane>
    </edge>
    <edge id="173365377" from="176888378" to="4077324075" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="173365377_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.07" shape="1857.90,1125.22 1869.52,1111.38">
            <param key="origId" value="173365377"/>
        </lane>
        <lane id="173365377_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.07" shape="1860.43,1127.34 1872.04,1113.50">
            <param key="origId" value="173365377"/>
        </lane>
        <lane id="173365377_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.07" shape="1862.96,1129.46 1874.57,1115.62">
            <param key="origId" value="173365377"/>
        </lane>
    </edge>
    <edge id="173381921" from="176888372" to="176888410" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="173381921_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1908.70,1071.96 1908.83,1071.81">
            <param key="origId" value="173381921"/>
        </lane>
        <lane id="173381921_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1911.14,1074.18 1911.27,1074.03">
            <param key="origId" value="173381921"/>
        </lane>
    </edge>
    <edge id="173381935" from="1686591010" to="4085543692" priority="12" type="highway.motorway_link" spreadType="center" shape="1628.36,974.43 1750.27,1018.97 1829.03,1043.11">
        <lane id="173381935_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="205.07" shape="1633.63,976.36 1750.27,1018.97 1827.61,1042.67">
            <param key="origId" value="173381935"/>
        </lane>
    </edge>
    <edge id="185735864#0" from="16218731" to="6871539244" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="185735864#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.23" shape="1939.27,1045.51 1943.18,1047.16">
            <param key="origId" value="185735864"/>
        </lane>
        <lane id="185735864#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.23" shape="1937.99,1048.55 1941.90,1050.20">
            <param key="origId" value="185735864"/>
        </lane>
    </edge>
    <edge id="185735864#1" from="6871539244" to="632005417" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1944.65,1053.15 1949.70,1055.29 1960.16,1061.82 1967.08,1067.10">
        <lane id="185735864#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="24.52" shape="1947.83,1049.12 1951.99,1050.88 1962.98,1057.74 1968.91,1062.27">
            <param key="origId" value="185735864"/>
        </lane>
        <lane id="185735864#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="24.52" shape="1946.55,1052.16 1950.46,1053.82 1961.10,1060.46 1966.91,1064.90">
            <param key="origId" value="185735864"/>
        </lane>
    </edge>
    <edge id="185735872" from="25583608" to="122684743" name="Colorado Boulevard" priority="9" type="highway.primary" shape="880.99,842.69 906.29,842.37 949.99,841.82 957.50,841.73 1015.70,840.94 1189.21,847.75 1238.93,846.00">
        <lane id="185735872_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="347.40" shape="884.87,837.69 906.23,837.42 949.93,836.87 957.43,836.78 1015.76,835.99 1189.22,842.80 1232.06,841.29">
            <param key="origId" value="185735872"/>
        </lane>
        <lane id="185735872_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="347.40" shape="884.91,840.99 906.27,840.72 949.97,840.17 957.48,840.08 1015.72,839.29 1189.21,846.10 1232.18,844.59">
            <param key="origId" value="185735872"/>
        </lane>
    </edge>
    <edge id="185735920" from="25583704" to="176888378" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="185735920_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.52" shape="1856.42,1127.19 1857.32,1125.96">
            <param key="origId" value="185735920"/>
        </lane>
        <lane id="185735920_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.52" shape="1859.08,1129.14 1859.98,1127.92">
            <param key="origId" value="185735920"/>
        </lane>
        <lane id="185735920_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="1.52" shape="1861.73,1131.10 1862.64,1129.87">
            <param key="origId" value="185735920"/>
        </lane>
    </edge>
    <edge id="265895045#0" from="1674227114" to="1674227130" name="Eagle Rock Canyon Trail" priority="1" type="highway.path" spreadType="center" shape="637.52,1142.22 640.13,1142.77 643.46,1139.06 646.28,1139.33 648.66,1144.66 648.71,1148.29 643.80,1155.68 642.56,1163.71 644.70,1173.63 654.45,1192.36">
        <lane id="265895045#0_0" index="0" allow="bicycle pedestrian" speed="2.78" length="64.84" width="2.00" shape="640.11,1142.77 643.46,1139.06 646.28,1139.33 648.66,1144.66 648.71,1148.29 643.80,1155.68 642.56,1163.71 644.70,1173.63 654.12,1191.73">
            <param key="origId" value="265895045"/>
        </lane>
    </edge>
    <edge id="265895045#1" from="1674227130" to="368381320" name="Eagle Rock Canyon Trail" priority="1" type="highway.path" spreadType="center" shape="655.38,1191.87 663.83,1210.12 669.51,1223.53 675.24,1233.07 687.49,1245.15 706.99,1260.62 718.63,1261.79 743.60,1264.12 755.59,1267.77 758.56,1269.56 762.55,1269.02 767.87,1268.47 766.31,1266.18 764.33,1265.30 761.60,1265.12 760.12,1264.79 758.82,1261.88 757.90,1259.87 756.19,1258.14 753.17,1257.34 751.33,1255.41 750.01,1251.25 756.68,1252.21 773.06,1255.79 777.38,1257.39 782.73,1258.69 795.57,1270.45 796.31,1268.42 793.36,1261.27 793.46,1251.51 785.59,1235.78 785.77,1233.71 794.48,1237.15 799.47,1241.94 805.17,1254.38 808.74,1264.30 814.10,1271.39 819.10,1273.86 815.23,1265.44 814.79,1257.56 814.19,1250.17 820.76,1261.53 827.35,1271.92 832.06,1281.33 831.38,1290.98 827.81,1298.78 830.13,1314.86 839.36,1325.43 846.35,1327.43 850.23,1326.94 854.37,1326.99 855.79,1332.56 847.96,1335.71 839.96,1335.37 832.90,1331.40 825.42,1321.21 821.56,1308.66 820.37,1307.65 817.15,1308.84 815.23,1315.31 815.16,1324.05 821.95,1335.52 824.20,1349.07 829.82,1357.44 830.86,1363.43 837.96,1369.14 834.97,1369.62 828.20,1367.99 820.43,1359.38 816.62,1345.69 811.94,1333.86">
        <lane id="265895045#1_0" index="0" allow="bicycle pedestrian" speed="2.78" length="622.22" width="2.00" shape="656.21,1193.67 663.83,1210.12 669.51,1223.53 675.24,1233.07 687.49,1245.15 706.99,1260.62 718.63,1261.79 743.60,1264.12 755.59,1267.77 758.56,1269.56 762.55,1269.02 767.87,1268.47 766.31,1266.18 764.33,1265.30 761.60,1265.12 760.12,1264.79 758.82,1261.88 757.90,1259.87 756.19,1258.14 753.17,1257.34 751.33,1255.41 750.01,1251.25 756.68,1252.21 773.06,1255.79 777.38,1257.39 782.73,1258.69 795.57,1270.45 796.31,1268.42 793.36,1261.27 793.46,1251.51 785.59,1235.78 785.77,1233.71 794.48,1237.15 799.47,1241.94 805.17,1254.38 808.74,1264.30 814.10,1271.39 819.10,1273.86 815.23,1265.44 814.79,1257.56 814.19,1250.17 820.76,1261.53 827.35,1271.92 832.06,1281.33 831.38,1290.98 827.81,1298.78 830.13,1314.86 839.36,1325.43 846.35,1327.43 850.23,1326.94 854.37,1326.99 855.79,1332.56 847.96,1335.71 839.96,1335.37 832.90,1331.40 825.42,1321.21 821.56,1308.66 820.37,1307.65 817.15,1308.84 815.23,1315.31 815.16,1324.05 821.95,1335.52 824.20,1349.07 829.82,1357.44 830.86,1363.43 837.96,1369.14 834.97,1369.62 828.20,1367.99 820.43,1359.38 816.62,1345.69 811.99,1333.98">
            <param key="origId" value="265895045"/>
        </lane>
    </edge>
    <edge id="265895045#2" from="368381320" to="1674227130" name="Eagle Rock Canyon Trail" priority="1" type="highway.path" spreadType="center" shape="811.94,1333.86 804.88,1324.24 802.45,1318.49 802.64,1308.14 804.65,1301.11 802.79,1301.47 799.27,1308.35 797.65,1313.06 798.07,1320.51 797.87,1326.38 808.33,1342.72 809.79,1355.72 803.58,1372.79 801.19,1377.32 803.42,1381.75 816.16,1385.77 828.30,1389.62 830.13,1391.49 828.14,1392.54 823.41,1391.58 812.96,1391.27 806.29,1391.83 795.16,1393.78 787.65,1393.60 783.58,1391.17 781.07,1388.26 779.83,1383.83 782.73,1375.76 785.74,1369.73 784.13,1368.80 781.43,1370.35 776.96,1377.41 773.14,1383.91 773.14,1386.50 775.22,1395.33 776.64,1400.17 769.01,1394.50 765.13,1385.73 763.13,1380.84 761.59,1375.76 761.91,1372.24 757.62,1376.00 755.25,1383.71 755.71,1398.26 755.37,1402.79 749.87,1397.54 749.26,1404.92 742.85,1397.91 738.56,1394.62 733.38,1390.65 726.85,1372.72 732.59,1347.57 738.67,1344.25 738.03,1339.83 733.09,1331.63 733.91,1318.71 733.40,1297.87 747.63,1286.22 753.48,1283.24 755.22,1276.86 745.44,1270.76 726.92,1268.12 709.19,1267.06 699.95,1265.22 689.39,1256.47 685.57,1251.51 678.53,1246.80 670.24,1237.50 655.94,1203.37 653.41,1192.50">
        <lane id="265895045#2_0" index="0" allow="bicycle pedestrian" speed="2.78" length="640.15" width="2.00" shape="811.86,1333.76 804.88,1324.24 802.45,1318.49 802.64,1308.14 804.65,1301.11 802.79,1301.47 799.27,1308.35 797.65,1313.06 798.07,1320.51 797.87,1326.38 808.33,1342.72 809.79,1355.72 803.58,1372.79 801.19,1377.32 803.42,1381.75 816.16,1385.77 828.30,1389.62 830.13,1391.49 828.14,1392.54 823.41,1391.58 812.96,1391.27 806.29,1391.83 795.16,1393.78 787.65,1393.60 783.58,1391.17 781.07,1388.26 779.83,1383.83 782.73,1375.76 785.74,1369.73 784.13,1368.80 781.43,1370.35 776.96,1377.41 773.14,1383.91 773.14,1386.50 775.22,1395.33 776.64,1400.17 769.01,1394.50 765.13,1385.73 763.13,1380.84 761.59,1375.76 761.91,1372.24 757.62,1376.00 755.25,1383.71 755.71,1398.26 755.37,1402.79 749.87,1397.54 749.26,1404.92 742.85,1397.91 738.56,1394.62 733.38,1390.65 726.85,1372.72 732.59,1347.57 738.67,1344.25 738.03,1339.83 733.09,1331.63 733.91,1318.71 733.40,1297.87 747.63,1286.22 753.48,1283.24 755.22,1276.86 745.44,1270.76 726.92,1268.12 709.19,1267.06 699.95,1265.22 689.39,1256.47 685.57,1251.51 678.53,1246.80 670.24,1237.50 655.94,1203.37 653.92,1194.71">
            <param key="origId" value="265895045"/>
        </lane>
    </edge>
    <edge id="27414214" from="300942901" to="300942905" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="775.48,974.77 757.27,974.19 737.45,971.27 709.65,962.92 673.86,947.57">
        <lane id="27414214_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="106.07" shape="775.48,974.77 757.27,974.19 737.45,971.27 709.65,962.92 674.00,947.63">
            <param key="origId" value="27414214"/>
        </lane>
    </edge>
    <edge id="27414215" from="300942905" to="300944928" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="27414215_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="76.76" shape="673.72,947.51 603.04,917.57">
            <param key="origId" value="27414215"/>
        </lane>
    </edge>
    <edge id="27414280" from="300944009" to="300944075" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="27414280_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="56.09" shape="551.73,1074.32 501.43,1099.14">
            <param key="origId" value="27414280"/>
        </lane>
    </edge>
    <edge id="27414281#0" from="300944028" to="300944078" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27414281#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="104.56" shape="499.87,1098.80 409.54,1151.48">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="104.56" shape="498.20,1095.95 407.88,1148.63">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="104.56" shape="496.54,1093.10 406.22,1145.77">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="104.56" shape="494.88,1090.24 404.55,1142.92">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="104.56" shape="493.22,1087.39 402.89,1140.07">
            <param key="origId" value="27414281"/>
        </lane>
    </edge>
    <edge id="27414281#1" from="27414281#1-AddedOnRampNode" to="1837309560" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27414281#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="366.45" shape="320.40,1203.12 3.31,1386.80">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="366.45" shape="318.75,1200.27 1.65,1383.95">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="366.45" shape="317.09,1197.41 0.00,1381.09">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="366.45" shape="315.44,1194.56 -1.65,1378.23">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="366.45" shape="313.78,1191.70 -3.31,1375.38">
            <param key="origId" value="27414281"/>
        </lane>
    </edge>
    <edge id="27414281#1-AddedOnRampEdge" from="300944078" to="27414281#1-AddedOnRampNode" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="405.73,1147.92 319.19,1198.04">
        <lane id="27414281#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.00" acceleration="1" shape="408.56,1155.81 324.62,1204.43">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.00" shape="406.91,1152.96 322.97,1201.57">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.00" shape="405.26,1150.10 321.31,1198.72">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.00" shape="403.60,1147.24 319.66,1195.86">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1-AddedOnRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.00" shape="401.95,1144.39 318.01,1193.00">
            <param key="origId" value="27414281"/>
        </lane>
        <lane id="27414281#1-AddedOnRampEdge_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="97.00" shape="400.30,1141.53 316.35,1190.15">
            <param key="origId" value="27414281"/>
        </lane>
    </edge>
    <edge id="27414282" from="300942514" to="300944028" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27414282_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="56.97" shape="549.32,1069.91 500.13,1098.64">
            <param key="origId" value="27414282"/>
        </lane>
        <lane id="27414282_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="56.97" shape="547.66,1067.06 498.46,1095.79">
            <param key="origId" value="27414282"/>
        </lane>
        <lane id="27414282_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="56.97" shape="545.99,1064.21 496.80,1092.94">
            <param key="origId" value="27414282"/>
        </lane>
        <lane id="27414282_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="56.97" shape="544.33,1061.36 495.14,1090.09">
            <param key="origId" value="27414282"/>
        </lane>
        <lane id="27414282_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="56.97" shape="542.66,1058.51 493.47,1087.25">
            <param key="origId" value="27414282"/>
        </lane>
    </edge>
    <edge id="27414284" from="300943712" to="300944009" priority="12" type="highway.motorway_link" spreadType="center" shape="575.74,1154.34 606.88,1109.07 620.14,1092.37 624.77,1082.87 625.48,1074.98 623.01,1067.13 618.17,1059.31 611.01,1056.25 599.13,1055.60 585.69,1057.33 574.67,1062.18 551.85,1074.26">
        <lane id="27414284_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="174.05" shape="580.90,1146.84 606.88,1109.07 620.14,1092.37 624.77,1082.87 625.48,1074.98 623.01,1067.13 618.17,1059.31 611.01,1056.25 599.13,1055.60 585.69,1057.33 574.67,1062.18 551.96,1074.20">
            <param key="origId" value="27414284"/>
        </lane>
    </edge>
    <edge id="27414342#0" from="300944442" to="300944703" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="413.45,810.37 445.29,825.75 489.06,846.51 526.42,860.26 566.15,873.99 620.13,887.54 670.12,897.99 705.00,903.10 731.11,901.96">
        <lane id="27414342#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="332.33" shape="413.45,810.37 445.29,825.75 489.06,846.51 526.42,860.26 566.15,873.99 620.13,887.54 670.12,897.99 705.00,903.10 729.68,902.02">
            <param key="origId" value="27414342"/>
        </lane>
    </edge>
    <edge id="27414342#1" from="27414342#1-AddedOnRampNode" to="300944436" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="830.10,893.26 888.38,882.06 948.41,871.13 1008.48,864.14 1074.13,861.00 1200.80,858.65">
        <lane id="27414342#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="369.92" shape="831.57,892.98 888.38,882.06 948.41,871.13 1008.48,864.14 1074.13,861.00 1198.97,858.68">
            <param key="origId" value="27414342"/>
        </lane>
    </edge>
    <edge id="27414342#1-AddedOnRampEdge" from="300944703" to="27414342#1-AddedOnRampNode" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="731.13,903.56 767.40,903.13 813.85,894.75 829.80,891.68">
        <lane id="27414342#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="96.73" acceleration="1" shape="732.60,901.89 767.24,901.48 813.55,893.13 828.01,890.34">
            <param key="origId" value="27414342"/>
        </lane>
        <lane id="27414342#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="96.73" shape="732.64,905.19 767.56,904.78 814.15,896.37 828.64,893.58">
            <param key="origId" value="27414342"/>
        </lane>
    </edge>
    <edge id="27414345" from="15336477" to="300944703" priority="12" type="highway.motorway_link" spreadType="center" shape="449.11,935.99 469.81,920.33 491.55,911.74 511.88,902.97 532.38,896.44 561.61,891.37 586.92,890.29 615.45,893.90 661.45,901.24 695.52,904.78 731.15,905.16">
        <lane id="27414345_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="284.90" shape="454.54,931.88 469.81,920.33 491.55,911.74 511.88,902.97 532.38,896.44 561.61,891.37 586.92,890.29 615.45,893.90 661.45,901.24 695.52,904.78 729.64,905.14">
            <param key="origId" value="27414345"/>
        </lane>
    </edge>
    <edge id="27414375" from="300944928" to="300944950" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="27414375_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="82.27" shape="599.63,917.91 523.99,885.57">
            <param key="origId" value="27414375"/>
        </lane>
        <lane id="27414375_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="82.27" shape="600.93,914.87 525.29,882.54">
            <param key="origId" value="27414375"/>
        </lane>
    </edge>
    <edge id="27414376" from="300944950" to="300944999" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="27414376_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="102.11" shape="523.70,885.45 430.72,843.25">
            <param key="origId" value="27414376"/>
        </lane>
        <lane id="27414376_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="102.11" shape="525.07,882.44 432.08,840.25">
            <param key="origId" value="27414376"/>
        </lane>
    </edge>
    <edge id="27414400" from="300945586" to="300945599" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="27414400_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="60.54" shape="473.29,1056.26 521.95,1020.25">
            <param key="origId" value="27414400"/>
        </lane>
    </edge>
    <edge id="299391172#0" from="176888410" to="6871836457" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="299391172#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.20" shape="1922.18,1075.33 1922.35,1075.42">
            <param key="origId" value="299391172"/>
        </lane>
    </edge>
    <edge id="299391172#1" from="6871836457" to="1842086610" priority="12" type="highway.motorway_link" spreadType="center" shape="1924.60,1076.65 1964.36,1098.40 2152.54,1237.41">
        <lane id="299391172#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="272.16" shape="1927.16,1078.05 1964.36,1098.40 2149.16,1234.91">
            <param key="origId" value="299391172"/>
        </lane>
    </edge>
    <edge id="3185339" from="300944075" to="300944078" priority="12" type="highway.motorway_link" spreadType="center" shape="501.43,1099.14 409.74,1154.84">
        <lane id="3185339_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="105.76" shape="501.43,1099.14 411.04,1154.05">
            <param key="origId" value="3185339"/>
        </lane>
    </edge>
    <edge id="32741871#0" from="1674227121" to="1674227114" priority="1" type="highway.footway" spreadType="center" shape="627.63,1149.82 631.27,1149.14 636.45,1144.51 637.52,1142.22">
        <lane id="32741871#0_0" index="0" allow="pedestrian" speed="2.78" length="8.80" width="2.00" shape="629.68,1149.44 631.27,1149.14 636.45,1144.51 636.55,1144.30">
            <param key="origId" value="32741871"/>
        </lane>
    </edge>
    <edge id="32741871#1" from="1674227114" to="300940491" priority="1" type="highway.footway" spreadType="center" shape="637.52,1142.22 638.56,1140.06 639.89,1137.23 643.85,1134.99 646.46,1110.19">
        <lane id="32741871#1_0" index="0" allow="pedestrian" speed="2.78" length="19.95" width="2.00" shape="638.72,1139.72 639.89,1137.23 643.85,1134.99 645.17,1122.41">
            <param key="origId" value="32741871"/>
        </lane>
    </edge>
    <edge id="405545858" from="1842086571" to="1833689906" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545858_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="17.90" shape="1764.75,1004.27 1782.07,1008.77">
            <param key="origId" value="405545858"/>
        </lane>
        <lane id="405545858_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="17.90" shape="1763.91,1007.46 1781.24,1011.97">
            <param key="origId" value="405545858"/>
        </lane>
    </edge>
    <edge id="405545863" from="123382692" to="4077282622" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545863_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.12" shape="1344.23,844.34 1371.71,850.29">
            <param key="origId" value="405545863"/>
        </lane>
        <lane id="405545863_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.12" shape="1343.53,847.57 1371.01,853.52">
            <param key="origId" value="405545863"/>
        </lane>
    </edge>
    <edge id="405545872" from="4077282623" to="123382690" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545872_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="72.07" shape="1482.82,891.59 1548.35,921.59">
            <param key="origId" value="405545872"/>
        </lane>
    </edge>
    <edge id="405545873" from="4077282622" to="1963997432" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545873_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="40.44" shape="1374.71,850.99 1413.98,860.63">
            <param key="origId" value="405545873"/>
        </lane>
        <lane id="405545873_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="40.44" shape="1373.92,854.19 1413.19,863.83">
            <param key="origId" value="405545873"/>
        </lane>
    </edge>
    <edge id="405545875" from="4077282621" to="123382692" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545875_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.26" shape="1298.66,842.50 1334.91,842.81">
            <param key="origId" value="405545875"/>
        </lane>
        <lane id="405545875_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.26" shape="1298.63,845.80 1334.88,846.11">
            <param key="origId" value="405545875"/>
        </lane>
    </edge>
    <edge id="405545876" from="123382688" to="4077282625" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545876_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="14.54" shape="1642.46,958.82 1656.11,963.83">
            <param key="origId" value="405545876"/>
        </lane>
        <lane id="405545876_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="14.54" shape="1641.33,961.92 1654.97,966.93">
            <param key="origId" value="405545876"/>
        </lane>
    </edge>
    <edge id="405545880" from="1963997432" to="122695898" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545880_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="39.92" shape="1415.66,864.56 1453.27,877.94">
            <param key="origId" value="405545880"/>
        </lane>
    </edge>
    <edge id="405545881" from="122695898" to="4077282623" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545881_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.18" shape="1463.40,878.62 1481.58,887.36">
            <param key="origId" value="405545881"/>
        </lane>
        <lane id="405545881_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.18" shape="1461.97,881.60 1480.15,890.34">
            <param key="origId" value="405545881"/>
        </lane>
    </edge>
    <edge id="405545883" from="632005417" to="16218732" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545883_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="89.62" shape="1969.26,1066.76 2038.60,1123.54">
            <param key="origId" value="405545883"/>
        </lane>
    </edge>
    <edge id="405545885" from="123382690" to="4077282624" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545885_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="16.47" shape="1558.40,922.43 1573.54,928.92">
            <param key="origId" value="405545885"/>
        </lane>
        <lane id="405545885_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="16.47" shape="1557.10,925.47 1572.24,931.95">
            <param key="origId" value="405545885"/>
        </lane>
    </edge>
    <edge id="405545887" from="4077282624" to="123382688" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545887_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="62.39" shape="1575.00,933.15 1632.13,958.24">
            <param key="origId" value="405545887"/>
        </lane>
    </edge>
    <edge id="405545891" from="122684743" to="4077282621" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545891_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="54.02" shape="1241.73,841.12 1295.74,842.45">
            <param key="origId" value="405545891"/>
        </lane>
        <lane id="405545891_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="54.02" shape="1241.65,844.42 1295.65,845.75">
            <param key="origId" value="405545891"/>
        </lane>
    </edge>
    <edge id="405545914" from="4077282625" to="1842086571" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1655.79,968.99 1738.90,1002.47 1759.56,1008.03">
        <lane id="405545914_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="104.18" shape="1657.78,968.01 1739.42,1000.90 1755.02,1005.10">
            <param key="origId" value="405545914"/>
        </lane>
    </edge>
    <edge id="405545916#0" from="25583608" to="6731830152" name="Colorado Boulevard" priority="9" type="highway.primary" spreadType="center" shape="880.99,842.69 867.23,848.35 813.62,840.77">
        <lane id="405545916#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="53.45" shape="872.98,851.34 867.87,853.44 817.76,846.35">
            <param key="origId" value="405545916"/>
        </lane>
        <lane id="405545916#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="53.45" shape="871.73,848.28 867.44,850.05 818.22,843.09">
            <param key="origId" value="405545916"/>
        </lane>
        <lane id="405545916#0_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="53.45" shape="870.47,845.23 867.02,846.65 818.69,839.82">
            <param key="origId" value="405545916"/>
        </lane>
        <lane id="405545916#0_3" index="3" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="53.45" shape="869.22,842.18 866.59,843.26 819.15,836.55">
            <param key="origId" value="405545916"/>
        </lane>
    </edge>
    <edge id="405545916#1" from="6731830152" to="4077282618" name="Colorado Boulevard" priority="9" type="highway.primary" spreadType="center">
        <lane id="405545916#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="12.91" shape="808.35,845.03 795.57,843.22">
            <param key="origId" value="405545916"/>
        </lane>
        <lane id="405545916#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="12.91" shape="808.81,841.76 796.03,839.95">
            <param key="origId" value="405545916"/>
        </lane>
        <lane id="405545916#1_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="12.91" shape="809.28,838.49 796.49,836.69">
            <param key="origId" value="405545916"/>
        </lane>
        <lane id="405545916#1_3" index="3" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="12.91" shape="809.74,835.22 796.95,833.42">
            <param key="origId" value="405545916"/>
        </lane>
    </edge>
    <edge id="405545921#0" from="1833689906" to="6871539247" name="Colorado Boulevard" priority="9" type="highway.primary" shape="1782.07,1013.89 1882.82,1030.46 1918.05,1043.02">
        <lane id="405545921#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="135.04" shape="1783.61,1012.47 1883.23,1028.86 1915.34,1040.30">
            <param key="origId" value="405545921"/>
        </lane>
    </edge>
    <edge id="405545921#1" from="6871539247" to="16218731" name="Colorado Boulevard" priority="9" type="highway.primary">
        <lane id="405545921#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.51" shape="1921.87,1042.63 1926.12,1044.15">
            <param key="origId" value="405545921"/>
        </lane>
    </edge>
    <edge id="405551543" from="122684743" to="4077324069" name="Melrose Avenue" priority="6" type="highway.tertiary">
        <lane id="405551543_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="25.77" shape="1234.58,837.72 1226.79,813.16">
            <param key="origId" value="405551543"/>
        </lane>
    </edge>
    <edge id="405551574" from="300944210" to="300944203" name="North Figueroa Street" priority="7" type="highway.secondary" shape="483.83,1009.66 500.05,1043.35 515.38,1068.38 542.76,1109.03">
        <lane id="405551574_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="110.66" shape="488.29,1007.51 504.40,1040.98 519.55,1065.70 544.29,1102.44">
            <param key="origId" value="405551574"/>
        </lane>
        <lane id="405551574_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="110.66" shape="485.32,1008.94 501.50,1042.56 516.77,1067.49 541.55,1104.28">
            <param key="origId" value="405551574"/>
        </lane>
    </edge>
    <edge id="405551581#0" from="567545532" to="6871836466" name="Linda Vista Avenue" priority="7" type="highway.secondary" spreadType="center">
        <lane id="405551581#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.31" shape="1888.34,1154.82 1869.61,1146.96">
            <param key="origId" value="405551581"/>
        </lane>
        <lane id="405551581#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.31" shape="1889.62,1151.78 1870.89,1143.92">
            <param key="origId" value="405551581"/>
        </lane>
        <lane id="405551581#0_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="20.31" shape="1890.89,1148.74 1872.16,1140.88">
            <param key="origId" value="405551581"/>
        </lane>
    </edge>
    <edge id="405551581#1" from="6871836466" to="25583704" name="Linda Vista Avenue" priority="7" type="highway.secondary" spreadType="center">
        <lane id="405551581#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1864.27,1144.72 1864.09,1144.65">
            <param key="origId" value="405551581"/>
        </lane>
        <lane id="405551581#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1865.55,1141.68 1865.36,1141.60">
            <param key="origId" value="405551581"/>
        </lane>
        <lane id="405551581#1_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1866.82,1138.64 1866.64,1138.56">
            <param key="origId" value="405551581"/>
        </lane>
    </edge>
    <edge id="405551582" from="4077324073" to="176888372" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="405551582_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="29.81" shape="1882.20,1096.49 1902.11,1074.30">
            <param key="origId" value="405551582"/>
        </lane>
        <lane id="405551582_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="29.81" shape="1884.66,1098.69 1904.57,1076.51">
            <param key="origId" value="405551582"/>
        </lane>
        <lane id="405551582_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="29.81" shape="1887.11,1100.90 1907.02,1078.71">
            <param key="origId" value="405551582"/>
        </lane>
    </edge>
    <edge id="405551583" from="4077324075" to="4077324073" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="405551583_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.35" shape="1873.99,1111.19 1882.63,1101.01">
            <param key="origId" value="405551583"/>
        </lane>
        <lane id="405551583_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.35" shape="1876.51,1113.32 1885.15,1103.14">
            <param key="origId" value="405551583"/>
        </lane>
    </edge>
    <edge id="405551584" from="4077324072" to="16218731" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="405551584_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.00" shape="1914.68,1065.32 1926.15,1051.46">
            <param key="origId" value="405551584"/>
        </lane>
        <lane id="405551584_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="18.00" shape="1917.22,1067.43 1928.70,1053.56">
            <param key="origId" value="405551584"/>
        </lane>
    </edge>
    <edge id="405551585" from="300944203" to="4077324074" name="Scholl Canyon Road" priority="7" type="highway.secondary">
        <lane id="405551585_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.75" shape="549.25,1109.04 554.89,1115.74">
            <param key="origId" value="405551585"/>
        </lane>
        <lane id="405551585_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.75" shape="546.72,1111.17 552.36,1117.86">
            <param key="origId" value="405551585"/>
        </lane>
    </edge>
    <edge id="405551586" from="300943712" to="300943297" name="Scholl Canyon Road" priority="7" type="highway.secondary">
        <lane id="405551586_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.88" shape="580.40,1152.19 583.54,1155.93">
            <param key="origId" value="405551586"/>
        </lane>
        <lane id="405551586_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.88" shape="577.87,1154.31 581.01,1158.05">
            <param key="origId" value="405551586"/>
        </lane>
    </edge>
    <edge id="406492896" from="176888410" to="4077324072" name="San Rafael Avenue" priority="7" type="highway.secondary">
        <lane id="406492896_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1913.09,1067.14 1913.23,1067.00">
            <param key="origId" value="406492896"/>
        </lane>
        <lane id="406492896_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.20" shape="1915.52,1069.38 1915.66,1069.23">
            <param key="origId" value="406492896"/>
        </lane>
    </edge>
    <edge id="406492897#0" from="4085543692" to="6871836459" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="406492897#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="72.82" shape="1830.96,1042.01 1900.10,1064.87">
            <param key="origId" value="406492897"/>
        </lane>
        <lane id="406492897#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="72.82" shape="1829.92,1045.14 1899.06,1068.01">
            <param key="origId" value="406492897"/>
        </lane>
    </edge>
    <edge id="406492897#1" from="6871836459" to="176888410" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="406492897#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.20" shape="1906.88,1067.12 1907.07,1067.18">
            <param key="origId" value="406492897"/>
        </lane>
        <lane id="406492897#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.20" shape="1905.85,1070.25 1906.04,1070.31">
            <param key="origId" value="406492897"/>
        </lane>
    </edge>
    <edge id="406492898" from="4085543693" to="1686590993" priority="12" type="highway.motorway_link" spreadType="center" shape="1812.39,1112.11 1774.34,1090.10 1630.37,1020.89">
        <lane id="406492898_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="193.48" shape="1811.44,1113.47 1773.57,1091.56 1638.74,1026.74">
            <param key="origId" value="406492898"/>
        </lane>
        <lane id="406492898_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="193.48" shape="1813.10,1110.61 1775.11,1088.64 1640.17,1023.77">
            <param key="origId" value="406492898"/>
        </lane>
    </edge>
    <edge id="4075756" from="1837309537" to="300944203" name="North Figueroa Street" priority="4" type="highway.residential" shape="555.38,1300.49 553.31,1267.26 548.35,1249.19 541.84,1233.52 532.99,1221.01 520.97,1209.34 510.58,1200.00 503.34,1189.85 497.65,1177.31 495.14,1165.52 495.01,1153.70 498.84,1143.42 508.23,1133.85 519.99,1125.06 542.76,1109.03">
        <lane id="4075756_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="225.79" shape="553.73,1300.59 551.67,1267.53 546.79,1249.73 540.39,1234.32 531.73,1222.09 519.84,1210.55 509.34,1201.11 501.90,1190.68 496.07,1177.83 493.49,1165.70 493.36,1153.41 497.42,1142.51 507.14,1132.60 519.02,1123.72 535.28,1112.28">
            <param key="origId" value="4075756"/>
        </lane>
    </edge>
    <edge id="410713666#0" from="300943297" to="1674227127" name="Scholl Canyon Road" priority="6" type="highway.tertiary" shape="582.96,1162.93 587.12,1167.95 595.23,1177.80">
        <lane id="410713666#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="13.87" shape="585.66,1163.60 588.39,1166.90 594.48,1174.29">
            <param key="origId" value="410713666"/>
        </lane>
    </edge>
    <edge id="410713666#1" from="1674227127" to="1674227135" name="Scholl Canyon Road" priority="6" type="highway.tertiary" shape="595.23,1177.80 599.55,1183.06 611.86,1198.04 631.49,1217.59">
        <lane id="410713666#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="49.36" shape="597.68,1178.18 600.82,1182.01 613.08,1196.93 630.87,1214.64">
            <param key="origId" value="410713666"/>
        </lane>
    </edge>
    <edge id="410713666#2" from="1674227135" to="4125010995" name="Scholl Canyon Road" priority="6" type="highway.tertiary" shape="631.49,1217.59 645.49,1231.53 674.09,1257.36 701.19,1286.14 715.25,1313.59 710.08,1353.72 705.70,1360.27 696.56,1373.92 655.77,1391.75 623.28,1400.60 610.45,1404.09">
        <lane id="410713666#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="285.97" shape="634.41,1218.17 646.63,1230.33 675.25,1256.18 702.55,1285.18 716.95,1313.29 711.67,1354.32 707.07,1361.19 697.66,1375.24 656.32,1393.31 623.71,1402.19 610.88,1405.68">
            <param key="origId" value="410713666"/>
        </lane>
    </edge>
    <edge id="4263494" from="25583610" to="300940491" name="Eagle Rock View Drive" priority="4" type="highway.residential" shape="825.00,1013.59 805.24,1015.39 779.17,1019.63 747.59,1027.08 727.09,1033.63 705.83,1043.32 687.76,1054.57 667.38,1071.34 656.44,1083.29 650.22,1093.60 647.17,1103.10 646.46,1110.19">
        <lane id="4263494_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="207.23" shape="820.22,1015.68 805.45,1017.03 779.49,1021.25 748.03,1028.67 727.69,1035.17 706.61,1044.78 688.72,1055.91 668.52,1072.54 657.77,1084.28 651.73,1094.29 648.79,1103.44 648.32,1108.22">
            <param key="origId" value="4263494"/>
        </lane>
    </edge>
    <edge id="4274167" from="300942792" to="300943297" priority="12" type="highway.motorway_link" spreadType="center" shape="818.18,974.33 807.16,975.97 774.08,989.75 741.00,1004.31 717.37,1014.05 697.70,1024.51 678.85,1037.34 664.76,1050.10 648.35,1068.41 629.66,1094.63 582.96,1162.93">
        <lane id="4274167_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="299.34" shape="814.02,974.95 807.16,975.97 774.08,989.75 741.00,1004.31 717.37,1014.05 697.70,1024.51 678.85,1037.34 664.76,1050.10 648.35,1068.41 629.66,1094.63 587.90,1155.71">
            <param key="origId" value="4274167"/>
        </lane>
    </edge>
    <edge id="43070196#0" from="17588983" to="122919934" name="San Rafael Avenue" priority="4" type="highway.residential" shape="1889.50,0.00 1838.73,62.85 1848.80,81.58 1894.66,166.83 1903.94,184.06 1901.90,195.03 1893.57,239.73 1888.15,268.82 1885.69,282.10 1876.18,333.15 1873.31,348.59 1850.42,471.49 1833.00,572.23 1825.30,616.72 1784.05,855.31">
        <lane id="43070196#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="894.50" shape="1890.78,1.04 1840.70,63.03 1850.25,80.80 1896.11,166.05 1905.67,183.79 1903.52,195.33 1895.19,240.03 1889.77,269.12 1887.31,282.40 1877.80,333.45 1874.93,348.89 1852.04,471.78 1834.63,572.51 1826.93,617.00 1786.49,850.89">
            <param key="origId" value="43070196"/>
        </lane>
    </edge>
    <edge id="43070196#1" from="122919934" to="6871539241" name="San Rafael Avenue" priority="4" type="highway.residential">
        <lane id="43070196#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="140.18" shape="1784.92,860.28 1762.66,998.68">
            <param key="origId" value="43070196"/>
        </lane>
    </edge>
    <edge id="4524726" from="300942440" to="4524726-AddedOffRampNode" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="1051.38,902.86 1013.31,907.53 971.88,916.55 926.15,930.92 910.84,936.59">
        <lane id="4524726_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="137.69" shape="1045.59,903.57 1013.31,907.53 971.88,916.55 926.15,930.92 912.24,936.07">
            <param key="origId" value="4524726"/>
        </lane>
    </edge>
    <edge id="4524726-AddedOffRampEdge" from="4524726-AddedOffRampNode" to="300942792" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="911.39,938.09 817.62,972.83">
        <lane id="4524726-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="97.01" shape="910.56,940.16 819.59,973.86">
            <param key="origId" value="4524726"/>
        </lane>
        <lane id="4524726-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="97.01" shape="909.41,937.06 818.44,970.76">
            <param key="origId" value="4524726"/>
        </lane>
    </edge>
    <edge id="464176091" from="4593189521" to="2817031966" priority="2" type="highway.service" shape="1545.30,1229.04 1552.21,1228.10 1554.91,1226.71 1556.75,1224.72 1580.74,1139.13 1590.08,1122.54 1592.62,1118.45 1597.12,1110.89 1602.87,1093.15">
        <lane id="464176091_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="150.90" shape="1545.08,1227.41 1551.71,1226.50 1553.90,1225.38 1555.27,1223.89 1579.20,1138.49 1588.66,1121.70 1591.21,1117.59 1595.61,1110.21 1601.26,1092.76">
            <param key="origId" value="464176091"/>
        </lane>
    </edge>
    <edge id="47430334" from="4077324074" to="300943712" name="Scholl Canyon Road" priority="7" type="highway.secondary">
        <lane id="47430334_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.85" shape="555.54,1116.59 576.56,1146.85">
            <param key="origId" value="47430334"/>
        </lane>
        <lane id="47430334_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.85" shape="552.83,1118.47 573.85,1148.73">
            <param key="origId" value="47430334"/>
        </lane>
    </edge>
    <edge id="47449750#0" from="1841976571" to="122546682" name="San Rafael Avenue" priority="6" type="highway.tertiary" shape="1730.92,1956.92 1728.22,1924.58 1731.84,1903.50 1744.57,1877.28 1754.34,1860.35 1769.55,1841.78 1788.02,1828.99 1809.61,1821.34 1820.46,1804.66 1818.20,1782.45 1807.70,1771.20 1787.51,1761.37 1780.05,1747.82 1778.02,1698.74 1776.47,1668.18 1769.96,1656.88 1741.10,1645.03 1725.88,1639.52 1726.39,1626.54 1745.11,1602.86 1748.15,1598.76 1772.06,1578.68 1788.49,1574.25 1800.20,1563.93 1807.86,1547.16 1807.44,1521.89 1809.58,1500.55 1831.23,1440.48 1834.26,1421.24 1832.17,1372.85 1823.42,1315.10 1822.13,1268.33 1837.04,1190.19 1840.25,1173.37">
        <lane id="47449750#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="916.11" shape="1729.28,1957.06 1726.56,1924.51 1730.25,1902.99 1743.11,1876.51 1752.98,1859.41 1768.42,1840.56 1787.26,1827.51 1808.53,1819.97 1818.76,1804.25 1816.61,1783.17 1806.70,1772.55 1786.32,1762.62 1778.42,1748.28 1776.37,1698.82 1774.84,1668.66 1768.81,1658.19 1740.51,1646.57 1724.18,1640.66 1724.76,1625.94 1743.80,1601.86 1746.94,1597.62 1771.28,1577.18 1787.69,1572.76 1798.85,1562.92 1806.20,1546.81 1805.79,1521.82 1807.96,1500.18 1829.62,1440.07 1832.60,1421.15 1830.53,1373.01 1821.77,1315.25 1820.48,1268.20 1835.42,1189.88 1838.05,1176.08">
            <param key="origId" value="47449750"/>
        </lane>
    </edge>
    <edge id="47449750#1" from="122546682" to="6871836465" name="San Rafael Avenue" priority="6" type="highway.tertiary" shape="1840.25,1173.37 1848.09,1155.65 1852.41,1148.41">
        <lane id="47449750#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="18.73" shape="1841.43,1166.63 1846.62,1154.89 1849.64,1149.83">
            <param key="origId" value="47449750"/>
        </lane>
    </edge>
    <edge id="47449750#2" from="6871836465" to="25583704" name="San Rafael Avenue" priority="6" type="highway.tertiary">
        <lane id="47449750#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="2.78" shape="1852.34,1145.30 1853.77,1142.92">
            <param key="origId" value="47449750"/>
        </lane>
    </edge>
    <edge id="49737159" from="300942440" to="300942514" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1051.05,893.27 1008.06,896.44 962.21,901.69 916.40,909.32 880.08,916.83 839.05,927.55 799.63,941.39 754.73,959.25 687.79,989.17 629.57,1018.21 546.20,1064.09">
        <lane id="49737159_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="532.32" shape="1045.27,900.31 1008.68,903.01 963.13,908.23 917.61,915.81 881.58,923.26 840.98,933.87 801.94,947.57 757.30,965.33 690.61,995.14 632.64,1024.06 549.59,1069.76">
            <param key="origId" value="49737159"/>
        </lane>
        <lane id="49737159_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="532.32" shape="1045.03,897.02 1008.37,899.73 962.67,904.96 917.01,912.56 880.83,920.04 840.02,930.71 800.79,944.48 756.01,962.29 689.20,992.15 631.10,1021.13 548.00,1066.87">
            <param key="origId" value="49737159"/>
        </lane>
        <lane id="49737159_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="532.32" shape="1044.79,893.73 1008.06,896.44 962.21,901.69 916.40,909.32 880.08,916.83 839.05,927.55 799.63,941.39 754.73,959.25 687.79,989.17 629.57,1018.21 546.41,1063.97">
            <param key="origId" value="49737159"/>
        </lane>
        <lane id="49737159_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="532.32" shape="1044.54,890.44 1007.75,893.15 961.75,898.42 915.79,906.08 879.33,913.62 838.08,924.39 798.47,938.30 753.45,956.21 686.38,986.19 628.04,1015.29 544.82,1061.08">
            <param key="origId" value="49737159"/>
        </lane>
        <lane id="49737159_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="532.32" shape="1044.30,887.15 1007.44,889.87 961.29,895.15 915.19,902.83 878.58,910.40 837.12,921.23 797.32,935.21 752.16,953.17 684.97,983.20 626.50,1012.36 543.23,1058.19">
            <param key="origId" value="49737159"/>
        </lane>
    </edge>
    <edge id="520269621" from="300942792" to="300942901" name="Colorado Freeway" priority="12" type="highway.motorway_link" spreadType="center" shape="817.06,971.33 796.36,973.70 775.48,974.77">
        <lane id="520269621_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="38.26" shape="813.60,971.73 796.36,973.70 775.48,974.77">
            <param key="origId" value="520269621"/>
        </lane>
    </edge>
    <edge id="5214242#0" from="25583704" to="6871836464" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="5214242#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.20" shape="1848.70,1135.67 1848.52,1135.58">
            <param key="origId" value="5214242"/>
        </lane>
        <lane id="5214242#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.20" shape="1850.18,1132.72 1850.01,1132.63">
            <param key="origId" value="5214242"/>
        </lane>
    </edge>
    <edge id="5214242#1" from="6871836464" to="4085543693" priority="12" type="highway.motorway_link" spreadType="center" shape="1847.71,1133.32 1845.81,1132.36 1812.39,1112.11">
        <lane id="5214242#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="38.25" shape="1844.47,1133.48 1811.65,1113.59">
            <param key="origId" value="5214242"/>
        </lane>
        <lane id="5214242#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="38.25" shape="1845.97,1130.53 1813.36,1110.77">
            <param key="origId" value="5214242"/>
        </lane>
    </edge>
    <edge id="558794557#0" from="29429912" to="1686590993" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="2170.22,1288.58 2026.13,1189.26 1968.27,1156.79 1909.32,1127.70 1634.92,1010.66">
        <lane id="558794557#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="524.95" shape="2106.05,1252.36 2022.63,1194.87 1965.19,1162.63 1906.56,1133.70 1638.84,1019.51">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="524.95" shape="2107.92,1249.65 2024.38,1192.06 1966.73,1159.71 1907.94,1130.70 1640.13,1016.47">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="524.95" shape="2109.80,1246.93 2026.13,1189.26 1968.27,1156.79 1909.32,1127.70 1641.43,1013.44">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="524.95" shape="2111.67,1244.21 2027.88,1186.46 1969.81,1153.87 1910.70,1124.70 1642.72,1010.40">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#0_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="524.95" shape="2113.54,1241.50 2029.63,1183.65 1971.35,1150.95 1912.08,1121.70 1644.02,1007.36">
            <param key="origId" value="558794557"/>
        </lane>
    </edge>
    <edge id="558794557#1" from="558794557#1-AddedOnRampNode" to="558794557#1-AddedOffRampNode" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1543.41,970.35 1499.34,951.89 1449.18,934.74 1397.57,920.08 1342.02,907.42 1298.57,900.17 1262.10,894.29 1200.97,891.20 1151.01,891.07">
        <lane id="558794557#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="400.58" shape="1539.47,975.86 1496.99,958.06 1447.21,941.04 1395.93,926.48 1340.74,913.90 1297.50,906.68 1261.41,900.86 1200.79,897.80 1152.49,897.67">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="400.58" shape="1540.75,972.81 1498.17,954.98 1448.19,937.89 1396.75,923.28 1341.38,910.66 1298.04,903.43 1261.75,897.58 1200.88,894.50 1152.50,894.37">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="400.58" shape="1542.02,969.77 1499.34,951.89 1449.18,934.74 1397.57,920.08 1342.02,907.42 1298.57,900.17 1262.10,894.29 1200.97,891.20 1152.51,891.07">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="400.58" shape="1543.30,966.73 1500.51,948.80 1450.17,931.59 1398.39,916.88 1342.66,904.18 1299.10,896.91 1262.45,891.00 1201.06,887.90 1152.52,887.77">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="400.58" shape="1544.57,963.68 1501.69,945.72 1451.15,928.44 1399.21,913.68 1343.30,900.94 1299.64,893.66 1262.79,887.72 1201.15,884.60 1152.52,884.47">
            <param key="origId" value="558794557"/>
        </lane>
    </edge>
    <edge id="558794557#1-AddedOffRampEdge" from="558794557#1-AddedOffRampNode" to="300942440" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1151.00,892.67 1116.90,892.58 1051.10,894.87">
        <lane id="558794557#1-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.44" shape="1149.48,900.92 1117.03,900.83 1051.39,903.12">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.44" shape="1149.49,897.62 1116.98,897.53 1051.27,899.82">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.44" shape="1149.50,894.32 1116.93,894.23 1051.16,896.52">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.44" shape="1149.51,891.02 1116.87,890.93 1051.04,893.22">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOffRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.44" shape="1149.52,887.72 1116.82,887.63 1050.93,889.92">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOffRampEdge_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.44" shape="1149.52,884.42 1116.77,884.33 1050.81,886.62">
            <param key="origId" value="558794557"/>
        </lane>
    </edge>
    <edge id="558794557#1-AddedOnRampEdge" from="1686590993" to="558794557#1-AddedOnRampNode" name="Ventura Freeway" priority="13" type="highway.motorway" spreadType="center" shape="1633.62,1013.58 1558.72,980.24 1542.17,973.30">
        <lane id="558794557#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" acceleration="1" shape="1629.59,1022.62 1554.79,989.33 1539.73,983.01">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" acceleration="1" shape="1630.94,1019.61 1556.10,986.30 1541.00,979.97">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" shape="1632.28,1016.59 1557.41,983.27 1542.28,976.92">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" shape="1633.62,1013.58 1558.72,980.24 1543.55,973.88">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOnRampEdge_4" index="4" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" shape="1634.96,1010.57 1560.03,977.21 1544.83,970.84">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOnRampEdge_5" index="5" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" shape="1636.30,1007.55 1561.34,974.18 1546.11,967.79">
            <param key="origId" value="558794557"/>
        </lane>
        <lane id="558794557#1-AddedOnRampEdge_6" index="6" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.06" length="98.43" shape="1637.65,1004.54 1562.65,971.15 1547.38,964.75">
            <param key="origId" value="558794557"/>
        </lane>
    </edge>
    <edge id="590328541" from="176887337" to="5636522802" priority="2" type="highway.service" shape="1166.52,1101.05 1158.03,1080.55 1147.07,1060.62 1147.32,1044.09 1149.00,1036.58">
        <lane id="590328541_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="62.87" shape="1162.19,1094.92 1156.54,1081.27 1145.41,1061.03 1145.67,1043.90 1147.39,1036.22">
            <param key="origId" value="590328541"/>
        </lane>
    </edge>
    <edge id="595674991" from="5676746466" to="5676746101" priority="1" type="highway.track" shape="1480.40,1132.09 1467.83,1135.93 1456.16,1142.71 1447.54,1146.38 1438.34,1153.26 1431.61,1159.25 1425.53,1167.94 1419.24,1180.44 1414.88,1187.88 1409.49,1192.12 1401.61,1195.66 1394.60,1198.57 1386.36,1203.22 1379.38,1209.20 1373.91,1217.40 1369.06,1225.58 1363.71,1233.52 1351.14,1248.43 1341.91,1262.81 1336.57,1271.87 1326.19,1293.77 1320.55,1308.73">
        <lane id="595674991_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="241.07" shape="1475.94,1135.18 1468.49,1137.45 1456.90,1144.19 1448.37,1147.82 1439.38,1154.54 1432.85,1160.35 1426.95,1168.79 1420.69,1181.23 1416.15,1188.98 1410.35,1193.54 1402.26,1197.17 1395.32,1200.06 1387.31,1204.58 1380.63,1210.30 1375.31,1218.28 1370.45,1226.46 1365.03,1234.52 1352.47,1249.41 1343.32,1263.67 1338.03,1272.64 1327.71,1294.42 1322.09,1309.31">
            <param key="origId" value="595674991"/>
        </lane>
    </edge>
    <edge id="595674993" from="5676746254" to="5676746227" priority="1" type="highway.track" shape="1631.28,1069.06 1639.11,1072.79 1647.44,1075.64 1665.63,1087.86 1687.06,1101.04 1694.88,1104.14 1704.16,1105.02 1714.69,1106.87 1722.27,1109.61 1731.74,1115.54 1744.59,1125.73 1750.60,1131.33 1759.81,1137.01 1763.86,1144.84 1768.50,1150.94 1773.73,1153.59 1780.66,1153.63 1784.85,1152.85 1792.88,1152.88 1798.25,1157.24 1800.59,1167.31 1803.58,1179.34 1808.26,1188.52 1813.52,1194.24 1815.06,1199.65 1815.21,1212.81 1810.74,1231.82 1808.65,1244.52">
        <lane id="595674993_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="290.34" shape="1631.99,1067.57 1639.73,1071.26 1648.18,1074.15 1666.52,1086.47 1687.80,1099.56 1695.27,1102.52 1704.38,1103.38 1715.12,1105.27 1723.00,1108.12 1732.69,1114.19 1745.67,1124.48 1751.61,1130.01 1761.07,1135.85 1765.26,1143.95 1769.58,1149.64 1774.13,1151.94 1780.51,1151.98 1784.70,1151.20 1793.47,1151.23 1799.73,1156.32 1802.19,1166.92 1805.14,1178.76 1809.63,1187.57 1815.00,1193.41 1816.71,1199.41 1816.86,1212.99 1812.36,1232.14 1810.28,1244.79">
            <param key="origId" value="595674993"/>
        </lane>
    </edge>
    <edge id="595674994" from="5676746310" to="5676746255" priority="1" type="highway.track" shape="1582.10,1330.22 1588.76,1328.79 1595.00,1323.43 1599.36,1315.00 1604.82,1305.96 1611.82,1301.56 1618.82,1297.91 1625.93,1292.42 1629.96,1287.32 1631.00,1281.28 1631.30,1275.00 1633.15,1263.65 1634.03,1254.04 1634.17,1245.42 1632.03,1231.04 1629.24,1213.97 1626.18,1205.87 1623.27,1199.75 1621.59,1194.73 1621.77,1188.20 1623.13,1177.23 1626.42,1161.80 1629.49,1149.83 1633.31,1137.48 1637.92,1129.79 1646.01,1124.03 1652.92,1122.36 1661.10,1124.48 1669.71,1130.40 1676.10,1137.59 1679.27,1144.46 1680.22,1152.20 1684.40,1160.16 1693.08,1173.22 1699.20,1188.91 1713.43,1222.47 1725.35,1248.93 1738.69,1268.72 1746.76,1281.91 1752.51,1297.85 1759.68,1319.44 1765.16,1334.15 1765.39,1342.76 1762.88,1350.79 1756.41,1368.46 1756.44,1381.76 1759.06,1415.82 1758.37,1453.00 1757.05,1467.79 1755.36,1481.97 1754.12,1502.78 1753.49,1512.15 1748.23,1517.74 1734.49,1526.89 1729.01,1534.59 1728.80,1537.91">
        <lane id="595674994_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="711.64" shape="1581.75,1328.61 1588.00,1327.26 1593.68,1322.39 1597.92,1314.19 1603.61,1304.77 1611.00,1300.13 1617.93,1296.51 1624.76,1291.24 1628.41,1286.63 1629.36,1281.10 1629.66,1274.83 1631.51,1263.44 1632.38,1253.95 1632.52,1245.53 1630.40,1231.29 1627.64,1214.40 1624.66,1206.52 1621.74,1200.37 1619.93,1194.98 1620.12,1188.08 1621.50,1176.96 1624.81,1161.42 1627.90,1149.38 1631.79,1136.80 1636.68,1128.65 1645.31,1122.50 1652.93,1120.66 1661.80,1122.96 1670.81,1129.15 1677.50,1136.68 1680.88,1144.00 1681.82,1151.70 1685.82,1159.32 1694.55,1172.45 1700.73,1188.29 1714.94,1221.81 1726.80,1248.12 1740.08,1267.83 1748.26,1281.19 1754.07,1297.31 1761.24,1318.89 1766.80,1333.83 1767.05,1342.99 1764.44,1351.32 1758.06,1368.75 1758.09,1381.69 1760.71,1415.77 1760.02,1453.09 1758.69,1467.96 1757.00,1482.12 1755.77,1502.88 1755.10,1512.85 1749.30,1519.01 1735.66,1528.09 1730.63,1535.16 1730.45,1538.01">
            <param key="origId" value="595674994"/>
        </lane>
    </edge>
    <edge id="595674995#0" from="5676746311" to="5676746466" priority="1" type="highway.track" shape="1556.79,1312.35 1550.19,1319.19 1547.15,1324.03 1545.33,1331.75 1545.36,1339.69 1543.69,1351.03 1541.56,1358.62 1537.77,1368.39 1535.65,1371.19 1532.85,1370.18 1532.30,1365.38 1533.32,1357.24 1532.59,1347.52 1527.93,1340.07 1523.06,1336.19 1504.82,1331.35 1493.05,1328.78 1493.85,1323.10 1493.16,1317.21 1492.12,1312.79 1466.71,1318.37 1455.60,1320.47 1446.82,1319.59 1442.30,1313.97 1442.20,1305.73 1449.87,1295.30 1457.19,1285.74 1458.96,1268.73 1459.74,1250.13 1460.19,1235.60 1463.22,1229.66 1468.31,1221.11 1471.29,1211.96 1473.05,1203.58 1478.29,1196.62 1484.29,1191.26 1488.55,1185.30 1490.80,1177.40 1491.39,1163.35 1490.56,1156.35 1488.52,1149.98 1481.72,1139.46 1480.40,1132.09">
        <lane id="595674995#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="403.12" shape="1557.98,1313.50 1551.50,1320.21 1548.69,1324.68 1546.98,1331.94 1547.01,1339.81 1545.31,1351.37 1543.13,1359.14 1539.22,1369.20 1536.23,1373.15 1531.33,1371.38 1530.64,1365.37 1531.66,1357.20 1530.98,1348.05 1526.68,1341.18 1522.30,1337.70 1504.43,1332.95 1491.20,1330.07 1492.19,1323.08 1491.53,1317.50 1490.89,1314.75 1467.04,1319.99 1455.67,1322.14 1445.97,1321.16 1440.66,1314.56 1440.54,1305.20 1448.55,1294.31 1455.60,1285.11 1457.31,1268.61 1458.09,1250.07 1458.55,1235.18 1461.77,1228.86 1466.80,1220.42 1469.69,1211.53 1471.51,1202.88 1477.07,1195.50 1483.05,1190.15 1487.04,1184.57 1489.16,1177.14 1489.74,1163.41 1488.94,1156.70 1487.02,1150.69 1480.15,1140.08 1479.69,1137.46">
            <param key="origId" value="595674995"/>
        </lane>
    </edge>
    <edge id="595674995#1" from="5676746466" to="5676746666" priority="1" type="highway.track" shape="1480.40,1132.09 1481.83,1128.02 1482.51,1122.72 1480.96,1116.83 1480.59,1106.61 1477.63,1096.18 1474.03,1084.66 1472.99,1079.62 1472.83,1076.17">
        <lane id="595674995#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="46.82" shape="1479.89,1128.58 1480.22,1127.64 1480.83,1122.83 1479.32,1117.07 1478.95,1106.87 1476.05,1096.65 1472.43,1085.07 1472.01,1083.06">
            <param key="origId" value="595674995"/>
        </lane>
    </edge>
    <edge id="595674995#2" from="5676746666" to="5676746452" priority="1" type="highway.track" shape="1472.83,1076.17 1474.97,1069.01 1480.25,1065.13 1489.27,1064.54 1495.83,1066.06 1501.69,1069.56 1511.35,1070.68 1519.52,1071.44">
        <lane id="595674995#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="54.14" shape="1472.03,1073.07 1473.55,1068.01 1479.66,1063.51 1489.41,1062.88 1496.45,1064.51 1502.23,1067.96 1511.52,1069.04 1519.67,1069.80">
            <param key="origId" value="595674995"/>
        </lane>
    </edge>
    <edge id="595674997" from="5676746468" to="5676746666" priority="1" type="highway.track" shape="1562.61,1023.07 1553.61,1014.31 1547.27,1011.92 1542.67,1009.64 1523.78,1000.98 1514.08,996.42 1499.95,993.50 1485.32,991.33 1463.91,989.86 1448.44,988.06 1432.83,985.54 1425.23,981.20 1410.29,972.13 1390.56,966.33 1355.96,958.11 1342.92,954.13 1333.41,949.02 1307.31,943.34 1279.39,935.36 1263.64,931.24 1256.72,931.18 1249.66,931.14 1239.86,928.18 1233.29,926.66 1228.59,927.33 1224.40,928.61 1212.68,925.17 1202.00,920.61 1194.35,917.51 1189.62,914.86 1186.04,909.79 1181.13,907.87 1113.57,910.31 1039.26,916.04 970.14,928.35 956.31,940.44 937.14,972.31 929.36,983.96 920.00,998.11 901.58,1019.99 888.66,1036.75 875.74,1052.66 865.00,1064.48 858.38,1070.71 850.28,1075.98 846.49,1079.09 846.28,1082.67 848.28,1084.62 852.22,1083.58 863.18,1078.90 873.63,1073.85 878.53,1069.74 884.07,1067.09 891.35,1065.65 897.63,1063.61 913.22,1053.45 938.27,1038.64 948.20,1030.40 969.16,1014.04 987.23,999.79 995.33,994.16 1004.48,988.76 1015.48,983.64 1038.26,974.21 1045.34,971.61 1053.91,969.60 1060.27,969.03 1091.25,969.05 1106.97,970.40 1113.65,970.39 1121.43,969.68 1142.22,965.38 1152.89,962.74 1160.05,961.98 1167.54,962.62 1177.02,963.87 1183.20,963.67 1190.03,961.08 1202.22,956.19 1210.68,955.36 1215.04,957.52 1216.57,961.38 1215.63,966.38 1214.32,970.58 1213.58,975.70 1214.67,979.31 1217.37,982.85 1224.53,987.33 1230.25,990.28 1234.18,993.37 1240.78,1001.78 1251.27,1017.05 1257.30,1024.80 1262.73,1034.34 1269.00,1042.08 1273.61,1044.99 1280.48,1050.94 1285.50,1056.78 1290.86,1060.91 1298.96,1066.73 1312.54,1074.45 1318.76,1078.56 1327.30,1078.34 1337.57,1079.57 1351.09,1082.74 1364.73,1085.66 1378.85,1087.84 1392.71,1088.30 1413.72,1087.07 1421.36,1085.63 1430.12,1083.55 1438.65,1082.72 1447.67,1082.37 1454.97,1082.53 1462.00,1081.47 1468.53,1078.81 1472.83,1076.17">
        <lane id="595674997_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="5.56" length="1534.53" shape="1561.46,1024.25 1552.71,1015.73 1546.61,1013.43 1541.96,1011.13 1523.09,1002.48 1513.55,998.00 1499.66,995.13 1485.14,992.97 1463.76,991.50 1448.21,989.69 1432.27,987.12 1424.39,982.62 1409.62,973.65 1390.14,967.93 1355.53,959.70 1342.28,955.66 1332.83,950.58 1306.91,944.94 1278.95,936.95 1263.42,932.89 1256.71,932.83 1249.41,932.79 1239.44,929.78 1233.22,928.34 1228.95,928.95 1224.41,930.33 1212.12,926.73 1201.37,922.13 1193.63,919.00 1188.49,916.12 1184.98,911.15 1180.85,909.53 1113.66,911.96 1039.47,917.68 970.88,929.89 957.59,941.51 938.53,973.19 930.73,984.87 921.32,999.10 902.87,1021.03 889.95,1037.77 876.99,1053.74 866.18,1065.64 859.40,1072.01 851.26,1077.31 848.09,1079.91 847.97,1082.01 848.76,1082.79 851.68,1082.02 862.50,1077.40 872.73,1072.45 877.63,1068.34 883.55,1065.51 890.93,1064.05 896.91,1062.11 912.35,1052.05 937.32,1037.29 947.17,1029.11 968.14,1012.74 986.25,998.46 994.44,992.77 1003.71,987.30 1014.82,982.13 1037.66,972.67 1044.87,970.03 1053.65,967.97 1060.20,967.38 1091.32,967.40 1107.04,968.75 1113.57,968.74 1121.19,968.05 1141.85,963.77 1152.60,961.11 1160.03,960.32 1167.72,960.98 1177.10,962.22 1182.87,962.03 1189.43,959.54 1201.82,954.57 1210.99,953.67 1216.34,956.32 1218.28,961.22 1217.23,966.78 1215.93,970.95 1215.27,975.57 1216.16,978.55 1218.50,981.61 1225.35,985.89 1231.15,988.89 1235.36,992.20 1242.11,1000.80 1252.60,1016.08 1258.68,1023.88 1264.10,1033.41 1270.11,1040.83 1274.60,1043.66 1281.65,1049.77 1286.64,1055.58 1291.85,1059.59 1299.85,1065.34 1313.40,1073.04 1319.24,1076.90 1327.38,1076.69 1337.86,1077.94 1351.45,1081.13 1365.03,1084.04 1379.00,1086.19 1392.69,1086.65 1413.52,1085.43 1421.02,1084.02 1429.85,1081.92 1438.54,1081.07 1447.66,1080.72 1454.86,1080.88 1461.56,1079.87 1466.12,1078.01">
            <param key="origId" value="595674997"/>
        </lane>
    </edge>
    <edge id="690717635" from="300940491" to="6480797395" priority="2" type="highway.service" shape="646.46,1110.19 655.40,1139.90 657.18,1168.86 660.21,1183.66 670.10,1203.01 685.72,1224.20 691.95,1226.27 721.85,1201.47 729.20,1197.45 736.46,1196.07">
        <lane id="690717635_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="169.94" shape="651.45,1121.05 657.04,1139.61 658.82,1168.64 661.78,1183.11 671.51,1202.14 686.74,1222.80 691.60,1224.42 720.92,1200.10 728.64,1195.88 736.15,1194.45">
            <param key="origId" value="690717635"/>
        </lane>
    </edge>
    <edge id="715690956" from="122919932" to="6726061784" priority="2" type="highway.service" shape="1877.48,866.87 1893.12,871.66 1916.11,868.56 1928.41,865.88 1934.26,861.96">
        <lane id="715690956_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="56.80" shape="1878.82,865.56 1893.26,869.98 1915.82,866.93 1927.75,864.33 1933.34,860.59">
            <param key="origId" value="715690956"/>
        </lane>
    </edge>
    <edge id="716689195#0" from="6731830143" to="6731830145" priority="2" type="highway.service" shape="715.25,812.76 692.84,880.42 709.41,884.12">
        <lane id="716689195#0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="80.19" shape="716.82,813.28 694.98,879.21 705.46,881.55">
            <param key="origId" value="716689195"/>
        </lane>
    </edge>
    <edge id="716689195#1" from="6731830145" to="6731830152" priority="2" type="highway.service" shape="709.41,884.12 738.93,884.89 779.91,881.22 798.64,880.26 804.90,880.72 810.26,878.09 811.81,871.64 812.20,852.51 813.62,840.77">
        <lane id="716689195#1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="122.67" shape="715.37,882.62 738.88,883.24 779.79,879.57 798.66,878.61 804.57,879.04 808.84,876.95 810.16,871.43 810.55,852.39 811.01,848.63">
            <param key="origId" value="716689195"/>
        </lane>
    </edge>
    <edge id="716689196" from="6731830145" to="6731830153" priority="2" type="highway.service">
        <lane id="716689196_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="62.09" shape="709.76,877.98 729.81,819.22">
            <param key="origId" value="716689196"/>
        </lane>
    </edge>
    <edge id="717048165#0" from="373561963" to="6734567641" priority="2" type="highway.service" shape="827.31,1087.32 811.45,1093.59 800.16,1102.23 782.28,1118.29 778.27,1121.27">
        <lane id="717048165#0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="49.45" shape="822.42,1091.03 812.27,1095.04 801.21,1103.50 783.33,1119.57 782.87,1119.91">
            <param key="origId" value="717048165"/>
        </lane>
    </edge>
    <edge id="717048165#1" from="6734567641" to="6734567640" priority="2" type="highway.service" shape="778.27,1121.27 765.27,1130.93 782.92,1151.77">
        <lane id="717048165#1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="34.98" shape="775.23,1125.58 767.67,1131.21 784.18,1150.70">
            <param key="origId" value="717048165"/>
        </lane>
    </edge>
    <edge id="717048166" from="6734567641" to="6734567642" priority="2" type="highway.service">
        <lane id="717048166_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="42.31" shape="773.73,1118.58 745.93,1086.68">
            <param key="origId" value="717048166"/>
        </lane>
    </edge>
    <edge id="717048167" from="6734567643" to="6734567649" priority="2" type="highway.service" shape="826.09,1048.41 809.68,1052.99 801.38,1056.80 793.23,1063.74 785.93,1069.98 773.77,1078.61 765.47,1074.02">
        <lane id="717048167_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="66.73" shape="821.10,1051.52 810.25,1054.54 802.28,1058.20 794.30,1065.00 786.95,1071.28 773.88,1080.56 764.67,1075.46">
            <param key="origId" value="717048167"/>
        </lane>
    </edge>
    <edge id="723816908#0" from="6788600554" to="6788600558" priority="2" type="highway.service">
        <lane id="723816908#0_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="11.97" shape="1599.42,1087.83 1587.81,1084.90">
            <param key="origId" value="723816908"/>
        </lane>
    </edge>
    <edge id="723816908#1" from="6788600558" to="6788600556" priority="2" type="highway.service" shape="1583.56,1082.12 1565.01,1077.43 1573.97,1045.41">
        <lane id="723816908#1_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="47.88" shape="1578.60,1082.57 1562.97,1078.61 1571.52,1048.04">
            <param key="origId" value="723816908"/>
        </lane>
    </edge>
    <edge id="723816908#2" from="6788600556" to="6788600558" priority="2" type="highway.service" shape="1573.97,1045.41 1592.20,1050.17 1583.56,1082.12">
        <lane id="723816908#2_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="47.27" shape="1577.48,1044.62 1594.23,1048.99 1586.41,1077.91">
            <param key="origId" value="723816908"/>
        </lane>
    </edge>
    <edge id="733670648#0" from="6871539214" to="6871539243" priority="1" type="highway.footway" spreadType="center" shape="2176.02,1230.21 2169.08,1213.59 2162.86,1202.60 2156.19,1193.82 2147.69,1184.32 2138.25,1176.37 2129.40,1170.06 2088.06,1145.49 2066.03,1132.32 2040.06,1116.98 2023.05,1105.61 2009.01,1094.38 1981.12,1071.69 1968.45,1062.60 1952.63,1052.25 1947.31,1049.06">
        <lane id="733670648#0_0" index="0" allow="pedestrian" speed="2.78" length="294.17" width="2.00" shape="2176.02,1230.21 2169.08,1213.59 2162.86,1202.60 2156.19,1193.82 2147.69,1184.32 2138.25,1176.37 2129.40,1170.06 2088.06,1145.49 2066.03,1132.32 2040.06,1116.98 2023.05,1105.61 2009.01,1094.38 1981.12,1071.69 1968.45,1062.60 1952.63,1052.25 1949.42,1050.33">
            <param key="origId" value="733670648"/>
        </lane>
    </edge>
    <edge id="733670648#1" from="6871539243" to="6871539246" priority="1" type="highway.footway" spreadType="center" shape="1947.31,1049.06 1943.17,1046.57 1921.71,1037.91">
        <lane id="733670648#1_0" index="0" allow="pedestrian" speed="2.78" length="23.15" width="2.00" shape="1945.14,1047.75 1943.17,1046.57 1923.83,1038.77">
            <param key="origId" value="733670648"/>
        </lane>
    </edge>
    <edge id="733670648#2" from="6871539246" to="6871539239" priority="1" type="highway.footway" spreadType="center" shape="1921.71,1037.91 1916.74,1035.91 1876.40,1024.52 1784.58,1007.79 1769.39,1003.54">
        <lane id="733670648#2_0" index="0" allow="pedestrian" speed="2.78" length="153.46" width="2.00" shape="1919.14,1036.87 1916.74,1035.91 1876.40,1024.52 1784.58,1007.79 1769.53,1003.58">
            <param key="origId" value="733670648"/>
        </lane>
    </edge>
    <edge id="733670649" from="6871539240" to="6871539238" priority="1" type="highway.footway" spreadType="center" shape="1747.58,997.77 1728.37,992.56 1649.53,960.44 1647.23,957.77 1645.48,953.41 1646.78,949.23 1650.20,943.81">
        <lane id="733670649_0" index="0" allow="pedestrian" speed="2.78" length="123.90" width="2.00" shape="1747.44,997.73 1728.37,992.56 1649.53,960.44 1647.23,957.77 1645.48,953.41 1646.78,949.23 1650.20,943.81">
            <param key="origId" value="733670649"/>
        </lane>
    </edge>
    <edge id="733670650" from="6871539241" to="1842086571" name="San Rafael Avenue" priority="4" type="highway.residential">
        <lane id="733670650_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="13.89" length="0.20" shape="1762.01,1002.77 1761.99,1002.97">
            <param key="origId" value="733670650"/>
        </lane>
    </edge>
    <edge id="733670651#0" from="6871539239" to="6871539241" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670651#0_0" index="0" allow="pedestrian" speed="2.78" length="4.09" width="2.00" shape="1769.25,1003.50 1765.30,1002.46">
            <param key="origId" value="733670651"/>
        </lane>
    </edge>
    <edge id="733670651#1" from="6871539241" to="6871539240" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670651#1_0" index="0" allow="pedestrian" speed="2.78" length="8.43" width="2.00" shape="1755.88,999.97 1747.72,997.81">
            <param key="origId" value="733670651"/>
        </lane>
    </edge>
    <edge id="733670652#0" from="6871539242" to="6871539244" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670652#0_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1940.24,1059.94 1940.35,1059.78">
            <param key="origId" value="733670652"/>
        </lane>
    </edge>
    <edge id="733670652#1" from="6871539244" to="6871539243" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670652#1_0" index="0" allow="pedestrian" speed="2.78" length="0.84" width="2.00" shape="1945.47,1051.89 1945.93,1051.19">
            <param key="origId" value="733670652"/>
        </lane>
    </edge>
    <edge id="733670653#0" from="6871539245" to="6871539247" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670653#0_0" index="0" allow="pedestrian" speed="2.78" length="2.61" width="2.00" shape="1913.53,1049.34 1915.05,1047.22">
            <param key="origId" value="733670653"/>
        </lane>
    </edge>
    <edge id="733670653#1" from="6871539247" to="6871539246" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670653#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1920.52,1039.57 1920.64,1039.41">
            <param key="origId" value="733670653"/>
        </lane>
    </edge>
    <edge id="733670654#0" from="6871539248" to="6871539250" priority="1" type="highway.footway" spreadType="center" shape="1898.14,1063.26 1904.11,1063.61 1907.93,1062.16">
        <lane id="733670654#0_0" index="0" allow="pedestrian" speed="2.78" length="4.63" width="2.00" shape="1898.14,1063.26 1902.76,1063.53">
            <param key="origId" value="733670654"/>
        </lane>
    </edge>
    <edge id="733670654#1" from="6871539250" to="6871539245" priority="1" type="highway.footway" spreadType="center" shape="1907.93,1062.16 1910.60,1059.15 1911.68,1055.18 1911.78,1051.79">
        <lane id="733670654#1_0" index="0" allow="pedestrian" speed="2.78" length="7.98" width="2.00" shape="1909.09,1060.85 1910.60,1059.15 1911.68,1055.18 1911.73,1053.59">
            <param key="origId" value="733670654"/>
        </lane>
    </edge>
    <edge id="733670654#2" from="6871539245" to="6871539253" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670654#2_0" index="0" allow="pedestrian" speed="2.78" length="0.29" width="2.00" shape="1910.20,1049.23 1910.05,1048.98">
            <param key="origId" value="733670654"/>
        </lane>
    </edge>
    <edge id="733670655#0" from="6871539254" to="6871836456" priority="1" type="highway.footway" spreadType="center" shape="1932.65,1074.88 1932.02,1069.93 1932.37,1068.11">
        <lane id="733670655#0_0" index="0" allow="pedestrian" speed="2.78" length="2.27" width="2.00" shape="1932.65,1074.88 1932.36,1072.62">
            <param key="origId" value="733670655"/>
        </lane>
    </edge>
    <edge id="733670655#1" from="6871836456" to="6871539242" priority="1" type="highway.footway" spreadType="center" shape="1932.37,1068.11 1932.69,1066.40 1935.92,1062.68 1938.76,1062.23">
        <lane id="733670655#1_0" index="0" allow="pedestrian" speed="2.78" length="5.83" width="2.00" shape="1932.71,1066.38 1935.92,1062.68 1936.84,1062.53">
            <param key="origId" value="733670655"/>
        </lane>
    </edge>
    <edge id="733670655#2" from="6871539242" to="6871539258" priority="1" type="highway.footway" spreadType="center">
        <lane id="733670655#2_0" index="0" allow="pedestrian" speed="2.78" length="0.98" width="2.00" shape="1941.91,1062.51 1942.88,1062.60">
            <param key="origId" value="733670655"/>
        </lane>
    </edge>
    <edge id="733705521#0" from="6871836455" to="6871836457" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705521#0_0" index="0" allow="pedestrian" speed="2.78" length="6.53" width="2.00" shape="1917.93,1083.99 1922.32,1079.16">
            <param key="origId" value="733705521"/>
        </lane>
    </edge>
    <edge id="733705521#1" from="6871836457" to="6871836456" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705521#1_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="2.00" shape="1926.88,1074.14 1929.39,1071.38">
            <param key="origId" value="733705521"/>
        </lane>
    </edge>
    <edge id="733705522#0" from="6871836458" to="6871836459" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705522#0_0" index="0" allow="pedestrian" speed="2.78" length="4.75" width="2.00" shape="1896.79,1075.47 1899.81,1071.79">
            <param key="origId" value="733705522"/>
        </lane>
    </edge>
    <edge id="733705522#1" from="6871836459" to="6871539250" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705522#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1905.50,1064.98 1905.63,1064.83">
            <param key="origId" value="733705522"/>
        </lane>
    </edge>
    <edge id="733705523" from="6871836460" to="6871836458" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705523_0" index="0" allow="pedestrian" speed="2.78" length="70.10" width="2.00" shape="1850.78,1128.71 1896.62,1075.67">
            <param key="origId" value="733705523"/>
        </lane>
    </edge>
    <edge id="733705524#0" from="6871836460" to="6871836464" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705524#0_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1849.97,1129.73 1849.87,1129.90">
            <param key="origId" value="733705524"/>
        </lane>
    </edge>
    <edge id="733705524#1" from="6871836464" to="6871836461" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705524#1_0" index="0" allow="pedestrian" speed="2.78" length="2.55" width="2.00" shape="1845.11,1137.43 1843.75,1139.58">
            <param key="origId" value="733705524"/>
        </lane>
    </edge>
    <edge id="733705524#2" from="6871836461" to="6871836465" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705524#2_0" index="0" allow="pedestrian" speed="2.78" length="4.48" width="2.00" shape="1844.25,1144.00 1848.19,1146.13">
            <param key="origId" value="733705524"/>
        </lane>
    </edge>
    <edge id="733705524#3" from="6871836465" to="6871836462" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705524#3_0" index="0" allow="pedestrian" speed="2.78" length="1.04" width="2.00" shape="1856.62,1150.70 1857.53,1151.19">
            <param key="origId" value="733705524"/>
        </lane>
    </edge>
    <edge id="733705524#4" from="6871836462" to="6871836466" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705524#4_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1863.45,1147.80 1863.57,1147.64">
            <param key="origId" value="733705524"/>
        </lane>
    </edge>
    <edge id="733705524#5" from="6871836466" to="6871836463" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705524#5_0" index="0" allow="pedestrian" speed="2.78" length="2.22" width="2.00" shape="1871.49,1137.02 1872.82,1135.24">
            <param key="origId" value="733705524"/>
        </lane>
    </edge>
    <edge id="733705525" from="6871836463" to="6871836455" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705525_0" index="0" allow="pedestrian" speed="2.78" length="67.98" width="2.00" shape="1872.82,1135.24 1917.74,1084.21">
            <param key="origId" value="733705525"/>
        </lane>
    </edge>
    <edge id="733705526#0" from="6871836467" to="6871836461" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705526#0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="1841.13,1145.36 1841.15,1145.26">
            <param key="origId" value="733705526"/>
        </lane>
    </edge>
    <edge id="733705526#1" from="6871836461" to="6871836468" priority="1" type="highway.footway" spreadType="center">
        <lane id="733705526#1_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="1840.80,1139.52 1840.77,1139.42">
            <param key="origId" value="733705526"/>
        </lane>
    </edge>
    <edge id="733705527#0" from="6871836469" to="6871836462" priority="1" type="highway.footway" spreadType="center" shape="2166.38,1341.84 2162.55,1332.29 2159.25,1325.67 2153.72,1317.61 2144.44,1307.01 2136.34,1300.82 2127.99,1295.51 1945.29,1183.49 1938.07,1179.75 1927.14,1174.83 1868.74,1150.39 1863.54,1150.33 1859.95,1152.50">
        <lane id="733705527#0_0" index="0" allow="pedestrian" speed="2.78" length="362.49" width="2.00" shape="2166.38,1341.84 2162.55,1332.29 2159.25,1325.67 2153.72,1317.61 2144.44,1307.01 2136.34,1300.82 2127.99,1295.51 1945.29,1183.49 1938.07,1179.75 1927.14,1174.83 1868.74,1150.39 1865.62,1150.35">
            <param key="origId" value="733705527"/>
        </lane>
    </edge>
    <edge id="733705527#1" from="6871836462" to="6871860085" priority="1" type="highway.footway" spreadType="center" shape="1859.95,1152.50 1857.17,1155.69 1847.31,1185.12 1847.19,1189.02 1848.61,1192.66 1854.48,1198.84">
        <lane id="733705527#1_0" index="0" allow="pedestrian" speed="2.78" length="48.85" width="2.00" shape="1858.14,1154.57 1857.17,1155.69 1847.31,1185.12 1847.19,1189.02 1848.61,1192.66 1854.48,1198.84">
            <param key="origId" value="733705527"/>
        </lane>
    </edge>
    <edge id="734347657#0" from="567545531" to="933982832" name="Linda Vista Avenue" priority="7" type="highway.secondary" spreadType="center" shape="1943.60,1175.40 1921.19,1167.92">
        <lane id="734347657#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="22.16" shape="1943.08,1176.97 1922.05,1169.95">
            <param key="origId" value="734347657"/>
        </lane>
        <lane id="734347657#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="22.16" shape="1944.12,1173.83 1923.10,1166.82">
            <param key="origId" value="734347657"/>
        </lane>
    </edge>
    <edge id="734347657#1" from="933982832" to="567545532" name="Linda Vista Avenue" priority="7" type="highway.secondary" spreadType="center" shape="1921.79,1166.44 1889.14,1153.32">
        <lane id="734347657#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.63" acceleration="1" shape="1919.25,1168.98 1888.04,1156.44">
            <param key="origId" value="734347657"/>
        </lane>
        <lane id="734347657#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.63" acceleration="1" shape="1920.48,1165.91 1889.27,1153.37">
            <param key="origId" value="734347657"/>
        </lane>
        <lane id="734347657#1_2" index="2" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.63" shape="1921.71,1162.85 1890.50,1150.31">
            <param key="origId" value="734347657"/>
        </lane>
    </edge>
    <edge id="741201467" from="6939003701" to="6939003714" priority="2" type="highway.service" shape="862.07,1188.30 853.46,1190.88 848.19,1191.10 843.34,1190.07 840.52,1185.58 837.12,1178.94 835.60,1172.90 832.02,1169.24 828.65,1168.38 822.76,1169.17 815.19,1173.86 812.15,1177.87 809.61,1186.30 811.29,1192.03">
        <lane id="741201467_0" index="0" allow="delivery bicycle pedestrian" speed="5.56" length="73.44" shape="857.35,1191.44 853.74,1192.52 848.05,1192.76 842.31,1191.54 839.08,1186.40 835.57,1179.52 834.11,1173.74 831.16,1170.72 828.55,1170.06 823.33,1170.76 816.32,1175.10 813.64,1178.63 811.33,1186.31 812.87,1191.57">
            <param key="origId" value="741201467"/>
        </lane>
    </edge>
    <edge id="80058502" from="29429912" to="933982832" priority="12" type="highway.motorway_link" spreadType="center" shape="2170.22,1288.58 2107.21,1256.84 2076.85,1239.71 2050.20,1224.01 2026.05,1210.50 1998.67,1195.97 1977.28,1184.48 1954.85,1175.23 1922.39,1164.95">
        <lane id="80058502_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="202.50" shape="2104.35,1255.23 2076.85,1239.71 2050.20,1224.01 2026.05,1210.50 1998.67,1195.97 1977.28,1184.48 1954.85,1175.23 1923.59,1165.33">
            <param key="origId" value="80058502"/>
        </lane>
    </edge>
    <edge id="ghost0" from="gneJ0" to="300944378" priority="1" spreadType="center">
        <lane id="ghost0_0" index="0" speed="30" length="573.08" shape="-17.02,1355.30 478.76,1067.86"/>
        <lane id="ghost0_1" index="1" speed="30" length="573.08" shape="-15.36,1358.16 480.42,1070.71"/>
        <lane id="ghost0_2" index="2" speed="30" length="573.08" shape="-13.71,1361.01 482.07,1073.56"/>
        <lane id="ghost0_3" index="3" speed="30" length="573.08" shape="-12.05,1363.86 483.73,1076.42"/>
        <lane id="ghost0_4" index="4" speed="30" length="573.08" shape="-10.40,1366.72 485.38,1079.27"/>
    </edge>

    <tlLogic id="122684743" type="static" programID="0" offset="0">
        <phase duration="33" state="GrrrrrGGGr"/>
        <phase duration="6" state="yrrrrryyyr"/>
        <phase duration="6" state="rGGrrrrrrG"/>
        <phase duration="6" state="ryyrrrrrry"/>
        <phase duration="33" state="rrrGGgGrrr"/>
        <phase duration="6" state="rrryyyyrrr"/>
    </tlLogic>
    <tlLogic id="15336477" type="static" programID="0" offset="0">
        <phase duration="80" state="G"/>
        <phase duration="5" state="y"/>
        <phase duration="5" state="r"/>
    </tlLogic>
    <tlLogic id="16218731" type="static" programID="0" offset="0">
        <phase duration="33" state="GGrGrrrrrr"/>
        <phase duration="6" state="yyryrrrrrr"/>
        <phase duration="6" state="rrGrGGrrrr"/>
        <phase duration="6" state="rryryyrrrr"/>
        <phase duration="33" state="GrrrrrGGGg"/>
        <phase duration="6" state="yrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="176888410" type="static" programID="0" offset="0">
        <phase duration="39" state="GGGgrrrGGgg"/>
        <phase duration="6" state="yyyyrrryyyy"/>
        <phase duration="39" state="rrrrGGGrrrr"/>
        <phase duration="6" state="rrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="25583704" type="static" programID="0" offset="0">
        <phase duration="33" state="rGGrrrrrrrr"/>
        <phase duration="6" state="ryyrrrrrrrr"/>
        <phase duration="6" state="grrggGggrrr"/>
        <phase duration="6" state="yrryyyyyrrr"/>
        <phase duration="33" state="GrrrrrrrGGg"/>
        <phase duration="6" state="yrrrrrrryyy"/>
    </tlLogic>

    <junction id="119257908#1-AddedOffRampNode" type="priority" x="1532.86" y="943.27" incLanes="119257908#1_0 119257908#1_1 119257908#1_2 119257908#1_3 119257908#1_4" intLanes=":119257908#1-AddedOffRampNode_0_0 :119257908#1-AddedOffRampNode_0_1 :119257908#1-AddedOffRampNode_0_2 :119257908#1-AddedOffRampNode_0_3 :119257908#1-AddedOffRampNode_0_4 :119257908#1-AddedOffRampNode_0_5" shape="1530.94,951.44 1538.81,933.38 1534.76,935.15 1528.21,950.19">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="119257908#1-AddedOnRampNode" type="priority" x="1299.52" y="878.09" incLanes="119257908#1-AddedOnRampEdge_0 119257908#1-AddedOnRampEdge_1 119257908#1-AddedOnRampEdge_2 119257908#1-AddedOnRampEdge_3 119257908#1-AddedOnRampEdge_4 119257908#1-AddedOnRampEdge_5" intLanes=":119257908#1-AddedOnRampNode_0_0 :119257908#1-AddedOnRampNode_0_1 :119257908#1-AddedOnRampNode_0_2 :119257908#1-AddedOnRampNode_0_3 :119257908#1-AddedOnRampNode_0_4 :119257908#1-AddedOnRampNode_0_5" shape="1299.58,886.43 1302.42,870.27 1300.02,866.56 1296.62,885.96">
        <request index="0" response="000000" foes="000010" cont="0"/>
        <request index="1" response="000001" foes="000001" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="122546682" type="priority" x="1840.25" y="1173.37" incLanes="-47449750#1_0 -13277551#0_0 47449750#0_0" intLanes=":122546682_0_0 :122546682_9_0 :122546682_10_0 :122546682_3_0 :122546682_4_0 :122546682_5_0 :122546682_6_0 :122546682_7_0 :122546682_11_0" shape="1845.91,1168.61 1839.96,1165.98 1839.52,1166.62 1839.26,1166.73 1838.99,1166.70 1838.69,1166.53 1838.38,1166.22 1833.45,1170.46 1835.45,1171.78 1836.08,1172.61 1836.46,1173.55 1836.59,1174.61 1836.48,1175.78 1842.87,1176.99 1843.63,1173.78 1844.02,1172.69 1844.50,1171.63 1845.11,1170.35">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="122684743" type="traffic_light" x="1238.93" y="846.00" incLanes="-405545891_0 -405545891_1 -405551543_0 185735872_0 185735872_1" intLanes=":122684743_0_0 :122684743_1_0 :122684743_2_0 :122684743_3_0 :122684743_4_0 :122684743_10_0 :122684743_6_0 :122684743_7_0 :122684743_7_1 :122684743_9_0" shape="1241.45,852.61 1241.77,839.52 1240.83,839.14 1240.39,838.68 1239.98,838.05 1239.60,837.23 1239.25,836.24 1233.05,838.21 1233.14,839.01 1233.02,839.29 1232.79,839.50 1232.45,839.63 1232.00,839.69 1232.35,849.48 1234.36,849.65 1235.78,850.19 1236.90,850.94 1238.02,851.71 1239.44,852.33">
        <request index="0" response="0000000000" foes="1000010000" cont="0"/>
        <request index="1" response="0111000000" foes="0111110000" cont="0"/>
        <request index="2" response="0110001000" foes="0110001000" cont="0"/>
        <request index="3" response="0110000000" foes="0110000100" cont="0"/>
        <request index="4" response="0110000011" foes="1110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="1"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="0000011110" cont="0"/>
        <request index="8" response="0000000000" foes="0000011110" cont="0"/>
        <request index="9" response="0000010001" foes="0000010001" cont="0"/>
    </junction>
    <junction id="122695898" type="priority" x="1456.81" y="880.95" incLanes="-405545881_0 -405545881_1 -13299636_0 405545880_0" intLanes=":122695898_0_0 :122695898_9_0 :122695898_10_0 :122695898_3_0 :122695898_4_0 :122695898_5_0 :122695898_6_0 :122695898_7_0 :122695898_11_0" shape="1458.41,888.99 1464.09,877.18 1463.41,876.67 1463.25,876.36 1463.19,876.01 1463.25,875.62 1463.42,875.20 1457.64,872.22 1456.13,874.78 1455.47,875.63 1454.86,876.19 1454.30,876.45 1453.81,876.43 1451.63,882.56 1454.41,884.47 1455.09,885.60 1455.76,886.77 1456.75,887.92">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="122919932" type="priority" x="1877.48" y="866.87" incLanes="-715690956_0 -13338010_0" intLanes=":122919932_0_0 :122919932_4_0 :122919932_2_0 :122919932_5_0" shape="1877.39,870.24 1879.29,864.03 1878.00,863.93 1877.54,863.84 1877.09,863.78 1876.55,863.80 1875.82,863.93">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="122919934" type="priority" x="1784.05" y="855.31" incLanes="13338010_0 43070196#0_0 -43070196#1_0" intLanes=":122919934_0_0 :122919934_1_0 :122919934_2_0 :122919934_3_0 :122919934_4_0 :122919934_9_0 :122919934_6_0 :122919934_10_0 :122919934_11_0" shape="1788.22,859.30 1789.29,852.89 1788.50,852.59 1788.24,852.34 1788.09,852.01 1788.03,851.62 1788.06,851.16 1781.66,850.06 1781.48,852.09 1781.28,853.58 1781.04,854.80 1780.76,856.01 1780.44,857.49 1780.08,859.50 1786.50,860.54 1786.80,859.74 1787.05,859.49 1787.37,859.33 1787.76,859.27">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="123382688" type="priority" x="1635.74" y="961.63" incLanes="-405545876_0 -405545876_1 13465349_0 405545887_0" intLanes=":123382688_0_0 :123382688_9_0 :123382688_10_0 :123382688_3_0 :123382688_4_0 :123382688_5_0 :123382688_6_0 :123382688_7_0 :123382688_11_0" shape="1638.50,969.62 1643.01,957.32 1642.30,956.88 1642.12,956.60 1642.05,956.26 1642.09,955.88 1642.25,955.45 1636.37,952.68 1635.51,955.46 1634.95,956.32 1634.31,956.82 1633.59,956.98 1632.78,956.78 1630.16,962.73 1632.15,963.87 1633.40,965.07 1634.28,966.29 1635.18,967.49 1636.46,968.61">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="123382690" type="priority" x="1552.03" y="925.09" incLanes="-405545885_0 -405545885_1 -13465345#0_0 405545872_0" intLanes=":123382690_0_0 :123382690_9_0 :123382690_10_0 :123382690_3_0 :123382690_4_0 :123382690_5_0 :123382690_6_0 :123382690_7_0 :123382690_11_0" shape="1553.87,933.00 1559.03,920.96 1558.33,920.48 1558.15,920.18 1558.07,919.83 1558.11,919.43 1558.25,919.00 1552.30,916.39 1551.41,917.82 1550.80,918.73 1550.15,919.53 1549.54,920.06 1549.02,920.14 1546.31,926.05 1548.17,927.16 1549.30,928.35 1550.07,929.57 1550.85,930.78 1552.00,931.94">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="123382692" type="priority" x="1336.71" y="847.78" incLanes="-405545863_0 -405545863_1 -13450866_0 405545875_0 405545875_1" intLanes=":123382692_0_0 :123382692_10_0 :123382692_11_0 :123382692_3_0 :123382692_4_0 :123382692_5_0 :123382692_6_0 :123382692_7_0 :123382692_7_1 :123382692_12_0" shape="1341.79,855.58 1344.56,842.78 1343.83,842.45 1343.64,842.21 1343.57,841.90 1343.62,841.54 1343.78,841.13 1338.00,838.16 1336.98,839.86 1336.47,840.46 1335.96,840.88 1335.44,841.13 1334.92,841.21 1334.84,851.01 1337.59,852.02 1338.35,852.98 1339.11,854.01 1340.15,854.94">
        <request index="0" response="0000000000" foes="1000010000" cont="0"/>
        <request index="1" response="0111000000" foes="0111110000" cont="1"/>
        <request index="2" response="0110001000" foes="0110001000" cont="1"/>
        <request index="3" response="0110000000" foes="0110000100" cont="0"/>
        <request index="4" response="0110000011" foes="1110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="0000011110" cont="0"/>
        <request index="8" response="0000000000" foes="0000011110" cont="0"/>
        <request index="9" response="0000010001" foes="0000010001" cont="1"/>
    </junction>
    <junction id="123757727" type="priority" x="1638.30" y="828.12" incLanes="-13465349_0 -13465345#1_0 13465345#0_0" intLanes=":123757727_0_0 :123757727_9_0 :123757727_10_0 :123757727_3_0 :123757727_4_0 :123757727_5_0 :123757727_6_0 :123757727_7_0 :123757727_11_0" shape="1639.36,832.95 1643.23,827.73 1642.47,825.19 1636.21,823.47 1635.82,824.27 1635.53,824.56 1635.19,824.76 1634.78,824.89 1634.31,824.94 1634.42,831.44 1636.39,831.47 1637.08,831.60 1637.73,831.86 1638.45,832.30">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="15336477" type="traffic_light" x="449.11" y="935.99" incLanes="156415534_0" intLanes=":15336477_0_0" shape="456.09,936.30 455.50,933.16 453.57,930.61 450.63,933.05 449.03,934.89 448.78,936.14 449.87,936.79 452.31,936.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="16218731" type="traffic_light" x="1934.66" y="1048.94" incLanes="-185735864#0_0 -185735864#0_1 405545921#1_0 405551584_0 405551584_1" intLanes=":16218731_0_0 :16218731_1_0 :16218731_2_0 :16218731_3_0 :16218731_4_0 :16218731_5_0 :16218731_6_0 :16218731_7_0 :16218731_8_0 :16218731_10_0" shape="1934.81,1056.11 1939.90,1044.04 1953.70,1049.97 1961.10,1053.44 1962.10,1054.44 1956.69,1052.97 1944.88,1049.04 1926.66,1042.64 1924.48,1048.76 1925.15,1049.17 1925.29,1049.43 1925.30,1049.73 1925.18,1050.06 1924.92,1050.44 1932.47,1056.68 1933.16,1056.11 1933.53,1055.96 1933.93,1055.92 1934.36,1055.96">
        <request index="0" response="0000000000" foes="1000010000" cont="0"/>
        <request index="1" response="0000000000" foes="0111110000" cont="0"/>
        <request index="2" response="0110001000" foes="0110001000" cont="0"/>
        <request index="3" response="0000000000" foes="0110000100" cont="0"/>
        <request index="4" response="0000000011" foes="1110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000010" foes="0000100010" cont="0"/>
        <request index="7" response="0000011010" foes="0000011110" cont="0"/>
        <request index="8" response="0000011010" foes="0000011110" cont="0"/>
        <request index="9" response="0000010001" foes="0000010001" cont="1"/>
    </junction>
    <junction id="16218732" type="priority" x="2037.55" y="1124.82" incLanes="405545883_0" intLanes=":16218732_0_0" shape="2037.52,1124.86 2039.61,1122.31 2037.58,1124.78">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1674227114" type="dead_end" x="637.52" y="1142.22" incLanes="32741871#0_0" intLanes="" shape="640.03,1143.77 640.23,1141.16 640.03,1140.30 639.93,1140.06 639.83,1139.96 639.73,1139.99 639.62,1140.15 637.82,1139.28 635.64,1143.87 637.46,1144.72 638.02,1144.01 638.42,1143.80 638.88,1143.69 639.42,1143.68"/>
    <junction id="1674227121" type="dead_end" x="627.63" y="1149.82" incLanes="154975374_0" intLanes="" shape="629.86,1150.42 629.49,1148.45 628.71,1148.70 628.24,1148.64 627.72,1148.44 627.15,1148.12 626.52,1147.66 625.28,1149.23 626.29,1148.70 626.51,1148.93 626.52,1149.48 626.34,1150.37 625.96,1151.58 627.86,1152.23 628.31,1151.35 628.62,1151.01 628.98,1150.74 629.39,1150.55"/>
    <junction id="1674227127" type="priority" x="595.23" y="1177.80" incLanes="-410713666#1_0 410713666#0_0" intLanes=":1674227127_0_0 :1674227127_4_0 :1674227127_2_0 :1674227127_5_0" shape="593.89,1181.29 598.92,1177.17 598.52,1176.36 598.50,1175.93 598.60,1175.48 598.83,1175.01 599.17,1174.52 597.61,1173.27 596.93,1173.73 596.61,1173.79 596.30,1173.73 596.00,1173.56 595.71,1173.28 590.70,1177.41">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="1674227130" type="right_before_left" x="654.45" y="1192.36" incLanes="265895045#2_0 265895045#0_0" intLanes=":1674227130_0_0 :1674227130_1_0" shape="652.99,1195.13 657.13,1193.26 656.26,1192.58 655.93,1192.37 655.62,1192.13 655.32,1191.79 655.01,1191.26 653.23,1192.19 653.40,1193.21 653.24,1193.61 653.06,1194.02 652.94,1194.50">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="1674227135" type="priority" x="631.49" y="1217.59" incLanes="-410713666#2_0 154975371_0 410713666#1_0" intLanes=":1674227135_0_0 :1674227135_4_0 :1674227135_2_0 :1674227135_5_0" shape="630.95,1221.64 635.54,1217.03 635.54,1214.90 634.11,1213.49 634.07,1214.63 633.80,1214.77 633.36,1214.63 632.76,1214.21 632.00,1213.51 627.41,1218.11">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="1686590993" type="priority" x="1634.92" y="1010.66" incLanes="406492898_0 406492898_1 558794557#0_0 558794557#0_1 558794557#0_2 558794557#0_3 558794557#0_4" intLanes=":1686590993_0_0 :1686590993_0_1 :1686590993_2_0 :1686590993_2_1 :1686590993_2_2 :1686590993_2_3 :1686590993_2_4" shape="1638.05,1028.19 1640.86,1022.33 1638.78,1021.32 1638.18,1021.02 1637.89,1020.87 1637.90,1020.85 1638.21,1020.98 1644.64,1005.89 1638.30,1003.07 1628.94,1024.09">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="0000000" foes="0000000" cont="0"/>
        <request index="2" response="0000000" foes="0000000" cont="0"/>
        <request index="3" response="0000000" foes="0000000" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0000000" cont="0"/>
        <request index="6" response="0000000" foes="0000000" cont="0"/>
    </junction>
    <junction id="1686591002" type="priority" x="874.15" y="867.45" incLanes="172887971_0 -16906285_0" intLanes=":1686591002_0_0 :1686591002_4_0 :1686591002_2_0 :1686591002_5_0" shape="877.32,868.18 871.05,866.45 877.15,868.72">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="1686591010" type="priority" x="1624.53" y="983.23" incLanes="119257908#1-AddedOffRampEdge_0 119257908#1-AddedOffRampEdge_1 119257908#1-AddedOffRampEdge_2 119257908#1-AddedOffRampEdge_3 119257908#1-AddedOffRampEdge_4 119257908#1-AddedOffRampEdge_5" intLanes=":1686591010_0_0 :1686591010_1_0 :1686591010_1_1 :1686591010_1_2 :1686591010_1_3 :1686591010_1_4" shape="1626.34,992.92 1632.77,977.83 1632.36,977.63 1632.34,977.61 1632.46,977.64 1632.70,977.72 1633.08,977.86 1634.18,974.85 1629.11,972.74 1621.23,990.80">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="1686591015" type="priority" x="830.13" y="985.66" incLanes="16906285_0 172887972#7_0" intLanes=":1686591015_0_0 :1686591015_4_0 :1686591015_2_0 :1686591015_5_0" shape="833.28,986.53 827.18,984.26 827.06,984.62 827.01,984.80 826.96,984.98 826.92,985.17 826.88,985.35">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="17588983" type="priority" x="1889.50" y="0.00" incLanes="-43070196#0_0" intLanes=":17588983_0_0" shape="1889.54,0.03 1886.97,-2.04 1889.46,-0.03">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="176887337" type="priority" x="1166.52" y="1101.05" incLanes="172887972#1_0 -590328541_0 -172887972#2_0" intLanes=":176887337_0_0 :176887337_1_0 :176887337_9_0 :176887337_3_0 :176887337_4_0 :176887337_5_0 :176887337_6_0 :176887337_7_0 :176887337_10_0" shape="1165.04,1105.33 1170.84,1102.40 1171.26,1100.36 1170.96,1098.88 1170.15,1097.68 1169.03,1096.49 1167.82,1095.04 1166.72,1093.04 1160.72,1095.53 1160.81,1096.26 1160.71,1096.50 1160.51,1096.64 1160.21,1096.70 1159.81,1096.68 1158.77,1103.09 1161.96,1103.74 1163.14,1104.10 1164.05,1104.49 1164.68,1104.90">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="176888372" type="priority" x="1909.25" y="1078.70" incLanes="-173381921_0 -173381921_1 405551582_0 405551582_1 405551582_2" intLanes=":176888372_0_0 :176888372_0_1 :176888372_6_0 :176888372_3_0 :176888372_3_1 :176888372_7_0" shape="1915.10,1082.01 1905.41,1073.19 1900.92,1073.24 1913.12,1084.19">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="176888378" type="priority" x="1864.09" y="1130.68" incLanes="-173365377_0 -173365377_1 185735920_0 185735920_1 185735920_2" intLanes=":176888378_0_0 :176888378_0_1 :176888378_7_0 :176888378_3_0 :176888378_3_1 :176888378_3_2 :176888378_8_0" shape="1869.24,1134.73 1856.68,1124.19 1856.46,1124.46 1856.24,1124.73 1856.03,1125.01">
        <request index="0" response="0000000" foes="1000000" cont="0"/>
        <request index="1" response="0000000" foes="1000000" cont="0"/>
        <request index="2" response="0111000" foes="0111000" cont="1"/>
        <request index="3" response="0000000" foes="0000100" cont="0"/>
        <request index="4" response="0000000" foes="0000100" cont="0"/>
        <request index="5" response="0000000" foes="0000100" cont="0"/>
        <request index="6" response="0000011" foes="0000011" cont="1"/>
    </junction>
    <junction id="176888410" type="traffic_light" x="1915.60" y="1071.73" incLanes="-406492896_0 -406492896_1 406492897#1_0 406492897#1_1 173381921_0 173381921_1" intLanes=":176888410_0_0 :176888410_1_0 :176888410_1_1 :176888410_11_0 :176888410_4_0 :176888410_5_0 :176888410_6_0 :176888410_7_0 :176888410_7_1 :176888410_12_0 :176888410_13_0" shape="1921.72,1076.90 1923.26,1074.09 1921.84,1074.62 1912.20,1065.75 1911.18,1066.21 1910.40,1066.23 1909.44,1066.11 1908.31,1065.86 1907.00,1065.47 1904.97,1071.64 1905.65,1072.03 1905.78,1072.27 1905.78,1072.55 1905.65,1072.87 1905.38,1073.22 1915.06,1082.04 1916.73,1080.27 1918.18,1078.87 1919.40,1077.83 1920.40,1077.15 1921.17,1076.84">
        <request index="0" response="00000100000" foes="01000100000" cont="0"/>
        <request index="1" response="00001100000" foes="11001100000" cont="0"/>
        <request index="2" response="00001100000" foes="11001100000" cont="0"/>
        <request index="3" response="00110010000" foes="00110010000" cont="1"/>
        <request index="4" response="00000000000" foes="00110001000" cont="0"/>
        <request index="5" response="00000000000" foes="01110000111" cont="0"/>
        <request index="6" response="00000000000" foes="11110000110" cont="0"/>
        <request index="7" response="00001110000" foes="00001111000" cont="0"/>
        <request index="8" response="00001110000" foes="00001111000" cont="0"/>
        <request index="9" response="00001100111" foes="00001100111" cont="1"/>
        <request index="10" response="00001000110" foes="00001000110" cont="1"/>
    </junction>
    <junction id="1833689906" type="priority" x="1782.07" y="1013.89" incLanes="-405545921#0_0 405545858_0 405545858_1" intLanes=":1833689906_0_0 :1833689906_0_1 :1833689906_5_0 :1833689906_3_0 :1833689906_6_0" shape="1782.82,1017.31 1783.87,1010.89 1782.47,1007.23 1779.17,1019.90">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="1"/>
    </junction>
    <junction id="1837309506" type="priority" x="1078.83" y="1126.27" incLanes="-13339874_0 172887972#2_0 -172887972#3_0" intLanes=":1837309506_0_0 :1837309506_1_0 :1837309506_2_0 :1837309506_3_0 :1837309506_4_0 :1837309506_9_0 :1837309506_6_0 :1837309506_10_0 :1837309506_11_0" shape="1077.41,1132.28 1083.58,1130.21 1083.57,1129.04 1083.54,1128.40 1083.57,1127.80 1083.71,1127.30 1084.03,1126.95 1080.70,1121.37 1072.69,1125.71 1075.60,1131.52 1076.39,1131.31 1076.72,1131.38 1077.00,1131.56 1077.23,1131.86">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1837309537" type="priority" x="555.38" y="1300.49" incLanes="-4075756_0" intLanes=":1837309537_0_0" shape="555.33,1300.49 558.62,1300.29 555.43,1300.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1837309560" type="dead_end" x="0.00" y="1381.09" incLanes="27414281#1_0 27414281#1_1 27414281#1_2 27414281#1_3 27414281#1_4" intLanes="" shape="4.11,1388.19 -4.11,1373.99"/>
    <junction id="1837309580" type="priority" x="1040.40" y="1415.88" incLanes="-172887972#1_0 13339874_0 172887972#0_0" intLanes=":1837309580_0_0 :1837309580_1_0 :1837309580_2_0 :1837309580_3_0 :1837309580_4_0 :1837309580_9_0 :1837309580_6_0 :1837309580_7_0 :1837309580_10_0" shape="1048.61,1411.86 1043.86,1407.42 1043.32,1408.30 1043.10,1408.36 1042.92,1408.17 1042.78,1407.72 1042.67,1407.02 1036.21,1407.76 1036.01,1409.84 1036.18,1411.40 1036.51,1412.70 1036.84,1413.99 1036.97,1415.54 1036.74,1417.62 1043.11,1418.89 1044.25,1415.85 1045.04,1414.96 1046.02,1414.16 1047.20,1413.21">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1837309745" type="priority" x="1197.74" y="2286.69" incLanes="-172887972#0_0" intLanes=":1837309745_0_0" shape="1197.69,2286.68 1200.97,2287.04 1197.79,2286.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1841976571" type="priority" x="1730.92" y="1956.92" incLanes="-47449750#0_0" intLanes=":1841976571_0_0" shape="1730.87,1956.92 1734.16,1956.65 1730.97,1956.92">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1842086439" type="priority" x="1739.41" y="328.71" incLanes="13299636_0" intLanes=":1842086439_0_0" shape="1739.45,328.73 1736.49,327.29 1739.37,328.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1842086442" type="priority" x="1565.90" y="371.20" incLanes="13450866_0" intLanes=":1842086442_0_0" shape="1565.95,371.22 1562.84,370.10 1565.85,371.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1842086536" type="priority" x="1659.89" y="766.52" incLanes="13465345#1_0" intLanes=":1842086536_0_0" shape="1659.94,766.54 1656.95,765.13 1659.84,766.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1842086571" type="priority" x="1759.56" y="1008.03" incLanes="-405545858_0 -405545858_1 733670650_0 405545914_0" intLanes=":1842086571_0_0 :1842086571_9_0 :1842086571_10_0 :1842086571_3_0 :1842086571_4_0 :1842086571_5_0 :1842086571_6_0 :1842086571_7_0 :1842086571_11_0" shape="1761.85,1015.39 1765.15,1002.72 1763.79,1001.69 1757.37,1000.73 1756.94,1002.47 1756.64,1003.04 1756.29,1003.41 1755.89,1003.58 1755.44,1003.55 1753.75,1009.83 1755.66,1010.60 1756.90,1011.57 1757.79,1012.63 1758.69,1013.69 1759.93,1014.64">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1842086610" type="priority" x="2147.59" y="1245.64" incLanes="299391172#1_0 119257908#2_0 119257908#2_1 119257908#2_2 119257908#2_3 119257908#2_4" intLanes=":1842086610_0_0 :1842086610_1_0 :1842086610_1_1 :1842086610_1_2 :1842086610_1_3 :1842086610_1_4" shape="2143.35,1252.71 2153.49,1235.83 2152.16,1235.00 2151.57,1234.63 2151.03,1234.27 2150.54,1233.94 2150.11,1233.63 2148.21,1236.20 2148.74,1236.61 2148.80,1236.67 2148.72,1236.64 2148.50,1236.51 2148.15,1236.29 2139.38,1250.15">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="1963997432" type="priority" x="1414.01" y="865.73" incLanes="-405545880_0 405545873_0 405545873_1" intLanes=":1963997432_0_0 :1963997432_4_0 :1963997432_2_0 :1963997432_5_0" shape="1414.02,869.18 1416.19,863.06 1407.23,859.78 1401.72,857.54 1399.69,856.35 1401.11,856.21 1406.00,857.12 1414.36,859.07 1412.03,868.59 1412.77,868.78 1413.03,868.85 1413.29,868.93 1413.60,869.03">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="25583608" type="priority" x="880.99" y="842.69" incLanes="-185735872_0 -172887971_0" intLanes=":25583608_0_0 :25583608_1_0 :25583608_1_1 :25583608_3_0 :25583608_4_0 :25583608_5_0 :25583608_6_0 :25583608_7_0 :25583608_8_0" shape="884.97,845.89 884.85,836.09 881.26,836.16 878.62,836.51 876.49,837.14 874.41,838.05 871.94,839.23 868.61,840.70 873.59,852.82 874.32,852.66 874.53,852.75 874.65,852.95 874.66,853.27 874.58,853.69 880.84,855.42 881.69,852.51 882.47,850.13 883.19,848.28 883.85,846.96 884.44,846.16">
        <request index="0" response="000000000" foes="100000000" cont="0"/>
        <request index="1" response="000000000" foes="011000000" cont="0"/>
        <request index="2" response="000000000" foes="011000000" cont="0"/>
        <request index="3" response="011000000" foes="011000000" cont="0"/>
        <request index="4" response="000000000" foes="000000000" cont="0"/>
        <request index="5" response="000000000" foes="000000000" cont="0"/>
        <request index="6" response="000000110" foes="000001110" cont="0"/>
        <request index="7" response="000000110" foes="000001110" cont="0"/>
        <request index="8" response="000000001" foes="000000001" cont="0"/>
    </junction>
    <junction id="25583610" type="priority" x="825.00" y="1013.59" incLanes="172887972#6_0 -172887972#7_0 -4263494_0" intLanes=":25583610_0_0 :25583610_1_0 :25583610_9_0 :25583610_3_0 :25583610_10_0 :25583610_11_0 :25583610_6_0 :25583610_7_0 :25583610_8_0" shape="821.91,1018.64 828.40,1018.44 828.40,1015.48 828.46,1014.10 828.57,1012.76 828.72,1011.49 828.91,1010.28 822.52,1009.10 822.09,1009.95 821.70,1010.26 821.18,1010.51 820.54,1010.69 819.78,1010.80 820.37,1017.28 821.20,1017.37 821.50,1017.55 821.71,1017.82 821.85,1018.18">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="25583704" type="traffic_light" x="1858.25" y="1138.62" incLanes="405551581#1_0 405551581#1_1 405551581#1_2 -185735920_0 -185735920_1 47449750#2_0" intLanes=":25583704_0_0 :25583704_1_0 :25583704_1_1 :25583704_3_0 :25583704_4_0 :25583704_5_0 :25583704_11_0 :25583704_12_0 :25583704_8_0 :25583704_9_0 :25583704_13_0" shape="1865.04,1146.78 1868.83,1137.75 1868.16,1137.29 1868.02,1137.01 1868.00,1136.69 1868.11,1136.34 1868.34,1135.96 1855.13,1126.24 1852.84,1129.07 1851.90,1130.00 1851.11,1130.59 1850.45,1130.86 1849.94,1130.80 1847.02,1136.61 1849.01,1137.69 1850.57,1138.71 1851.69,1139.65 1852.36,1140.54 1852.60,1141.35 1852.39,1142.10 1857.97,1145.43 1859.10,1145.01 1860.13,1145.12 1861.46,1145.46 1863.10,1146.01">
        <request index="0" response="00000000000" foes="10000100000" cont="0"/>
        <request index="1" response="00000000000" foes="01101100000" cont="0"/>
        <request index="2" response="00000000000" foes="01101100000" cont="0"/>
        <request index="3" response="00000000000" foes="01011100000" cont="0"/>
        <request index="4" response="00000000000" foes="01011100000" cont="0"/>
        <request index="5" response="00000011111" foes="10000011111" cont="0"/>
        <request index="6" response="00000011110" foes="01100011110" cont="1"/>
        <request index="7" response="01000011000" foes="01000011000" cont="1"/>
        <request index="8" response="00001000110" foes="00001000110" cont="0"/>
        <request index="9" response="00001011110" foes="00011011110" cont="0"/>
        <request index="10" response="00000100001" foes="00000100001" cont="1"/>
    </junction>
    <junction id="27414281#1-AddedOnRampNode" type="priority" x="318.39" y="1196.66" incLanes="27414281#1-AddedOnRampEdge_0 27414281#1-AddedOnRampEdge_1 27414281#1-AddedOnRampEdge_2 27414281#1-AddedOnRampEdge_3 27414281#1-AddedOnRampEdge_4 27414281#1-AddedOnRampEdge_5" intLanes=":27414281#1-AddedOnRampNode_0_0 :27414281#1-AddedOnRampNode_0_1 :27414281#1-AddedOnRampNode_0_2 :27414281#1-AddedOnRampNode_0_3 :27414281#1-AddedOnRampNode_0_4" shape="325.42,1205.81 315.55,1188.76 312.98,1190.32 321.20,1204.51">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="27414342#1-AddedOnRampNode" type="priority" x="830.10" y="893.26" incLanes="27414342#1-AddedOnRampEdge_0 27414342#1-AddedOnRampEdge_1" intLanes=":27414342#1-AddedOnRampNode_0_0" shape="831.88,894.55 831.27,891.41 827.71,888.77 828.94,895.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2817031966" type="priority" x="1602.87" y="1093.15" incLanes="13277551#1_0 464176091_0" intLanes=":2817031966_0_0 :2817031966_4_0 :2817031966_2_0 :2817031966_5_0" shape="1606.03,1093.94 1599.79,1092.11 1599.75,1092.24 1605.92,1094.28">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="29429912" type="dead_end" x="2170.22" y="1288.58" incLanes="" intLanes="" shape="2114.45,1240.18 2105.14,1253.68 2105.07,1253.80 2103.63,1256.66"/>
    <junction id="300940491" type="priority" x="646.46" y="1110.19" incLanes="-690717635_0 4263494_0 32741871#1_0" intLanes=":300940491_0_0 :300940491_4_0 :300940491_2_0 :300940491_5_0" shape="646.76,1122.46 652.98,1120.59 650.90,1117.52 650.26,1115.61 649.88,1113.45 649.76,1111.04 649.91,1108.38 643.44,1107.73 644.60,1108.71 644.84,1110.66 644.85,1113.57 644.63,1117.45 644.18,1122.30 646.17,1122.51 646.30,1121.84 646.39,1121.75 646.50,1121.83 646.62,1122.06">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="300942440" type="priority" x="1051.05" y="893.27" incLanes="558794557#1-AddedOffRampEdge_0 558794557#1-AddedOffRampEdge_1 558794557#1-AddedOffRampEdge_2 558794557#1-AddedOffRampEdge_3 558794557#1-AddedOffRampEdge_4 558794557#1-AddedOffRampEdge_5" intLanes=":300942440_0_0 :300942440_1_0 :300942440_1_1 :300942440_1_2 :300942440_1_3 :300942440_1_4" shape="1051.44,904.71 1050.76,885.03 1044.18,885.55 1045.39,901.91 1045.79,905.16 1047.87,904.91 1048.61,904.84 1049.34,904.80 1050.23,904.76">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="300942514" type="priority" x="546.20" y="1064.09" incLanes="49737159_0 49737159_1 49737159_2 49737159_3 49737159_4" intLanes=":300942514_0_0 :300942514_0_1 :300942514_0_2 :300942514_0_3 :300942514_0_4" shape="550.36,1071.16 542.46,1056.79 542.22,1056.89 542.15,1056.94 541.98,1057.05 541.86,1057.13 550.13,1071.29">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="300942792" type="priority" x="817.06" y="971.33" incLanes="4524726-AddedOffRampEdge_0 4524726-AddedOffRampEdge_1" intLanes=":300942792_0_0 :300942792_1_0" shape="820.15,975.36 817.89,969.26 816.77,969.59 816.07,969.74 815.28,969.88 814.39,970.01 813.42,970.14 813.78,973.32 814.26,976.53 816.48,976.26 817.26,976.17 818.03,976.03 818.94,975.78">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="300942901" type="priority" x="775.48" y="974.77" incLanes="520269621_0" intLanes=":300942901_0_0" shape="775.63,976.36 775.46,973.17 775.36,976.37">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="300942905" type="priority" x="673.86" y="947.57" incLanes="27414214_0" intLanes=":300942905_0_0" shape="673.37,949.10 674.63,946.16 674.52,946.12 674.41,946.06 673.10,948.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="300943297" type="priority" x="582.96" y="1162.93" incLanes="-410713666#0_0 4274167_0 405551586_0 405551586_1" intLanes=":300943297_0_0 :300943297_1_0 :300943297_2_0 :300943297_3_0 :300943297_4_0 :300943297_5_0" shape="581.88,1166.72 586.89,1162.58 586.72,1161.40 586.99,1160.51 587.50,1159.41 588.24,1158.11 589.22,1156.61 586.58,1154.81 585.88,1155.22 585.56,1155.29 585.27,1155.25 585.01,1155.12 584.76,1154.90 574.74,1163.33 577.16,1164.88 579.47,1165.16 580.65,1165.62">
        <request index="0" response="001000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="0"/>
        <request index="2" response="000000" foes="010010" cont="0"/>
        <request index="3" response="000000" foes="110001" cont="0"/>
        <request index="4" response="001100" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="0"/>
    </junction>
    <junction id="300943712" type="priority" x="575.74" y="1154.34" incLanes="-405551586_0 -405551586_1 47430334_0 47430334_1" intLanes=":300943712_0_0 :300943712_0_1 :300943712_8_0 :300943712_9_0 :300943712_4_0 :300943712_5_0 :300943712_5_1 :300943712_10_0" shape="571.60,1159.59 581.62,1151.16 581.26,1150.27 581.29,1149.73 581.46,1149.13 581.77,1148.47 582.22,1147.74 579.58,1145.93 579.45,1147.11 579.22,1147.26 578.88,1147.11 578.44,1146.67 577.88,1145.93 567.12,1153.41 568.70,1155.76 569.25,1156.58 569.83,1157.39 570.56,1158.33">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="01110000" foes="01110000" cont="1"/>
        <request index="3" response="01100000" foes="01100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000000" foes="00001100" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="1"/>
    </junction>
    <junction id="300944009" type="priority" x="551.85" y="1074.26" incLanes="27414284_0" intLanes=":300944009_0_0" shape="552.71,1075.61 551.22,1072.79 551.15,1072.77 551.12,1072.79 551.10,1072.82 551.07,1072.85 552.44,1075.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="300944028" type="priority" x="496.67" y="1093.02" incLanes="27414282_0 27414282_1 27414282_2 27414282_3 27414282_4" intLanes=":300944028_0_0 :300944028_0_1 :300944028_0_2 :300944028_0_3 :300944028_0_4" shape="500.94,1100.03 492.66,1085.86 492.45,1085.99 500.67,1100.18">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="300944075" type="priority" x="501.43" y="1099.14" incLanes="27414280_0" intLanes=":300944075_0_0" shape="502.20,1100.54 500.78,1097.67 500.66,1097.74 500.58,1097.78">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="300944078" type="priority" x="404.92" y="1146.53" incLanes="27414281#0_0 27414281#0_1 27414281#0_2 27414281#0_3 27414281#0_4 3185339_0" intLanes=":300944078_0_0 :300944078_0_1 :300944078_0_2 :300944078_0_3 :300944078_0_4 :300944078_5_0" shape="410.35,1152.86 402.08,1138.69 404.91,1137.04 406.44,1136.15 406.66,1136.01 405.57,1136.63 403.19,1138.01 399.49,1140.15 409.37,1157.20">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="300944203" type="priority" x="542.76" y="1109.03" incLanes="-405551585_0 -405551585_1 405551574_0 405551574_1 4075756_0" intLanes=":300944203_0_0 :300944203_1_0 :300944203_1_1 :300944203_11_0 :300944203_4_0 :300944203_4_1 :300944203_12_0 :300944203_13_0 :300944203_8_0 :300944203_9_0 :300944203_10_0" shape="540.45,1116.46 550.47,1108.01 548.83,1105.99 548.02,1104.93 547.21,1103.83 546.41,1102.70 545.61,1101.54 534.75,1108.86 535.07,1109.65 535.06,1110.02 534.94,1110.36 534.71,1110.67 534.36,1110.97 538.10,1116.28 538.98,1115.87 539.38,1115.84 539.76,1115.93 540.12,1116.13">
        <request index="0" response="00000000000" foes="10001000000" cont="0"/>
        <request index="1" response="00000000000" foes="01111000000" cont="0"/>
        <request index="2" response="00000000000" foes="01111000000" cont="0"/>
        <request index="3" response="01000110000" foes="01000110000" cont="1"/>
        <request index="4" response="00000000000" foes="01000001000" cont="0"/>
        <request index="5" response="00000000000" foes="01000001000" cont="0"/>
        <request index="6" response="00000000111" foes="11000000111" cont="1"/>
        <request index="7" response="00100000110" foes="00100000110" cont="1"/>
        <request index="8" response="00000000110" foes="00010000110" cont="0"/>
        <request index="9" response="00001110110" foes="00001111110" cont="0"/>
        <request index="10" response="00001000001" foes="00001000001" cont="0"/>
    </junction>
    <junction id="300944210" type="priority" x="483.83" y="1009.66" incLanes="-405551574_0 -405551574_1" intLanes=":300944210_0_0" shape="483.88,1009.64 477.93,1012.50 483.78,1009.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="300944378" type="priority" x="482.20" y="1073.49" incLanes="ghost0_0 ghost0_1 ghost0_2 ghost0_3 ghost0_4" intLanes=":300944378_0_0 :300944378_0_1 :300944378_0_2 :300944378_0_3 :300944378_0_4" shape="486.40,1080.54 478.26,1066.30 478.01,1066.44 486.18,1080.66">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="300944379" type="priority" x="535.67" y="1042.94" incLanes="119257914_0 119257914_1 119257914_2 119257914_3 119257914_4" intLanes=":300944379_0_0 :300944379_0_1 :300944379_0_2 :300944379_0_3 :300944379_0_4" shape="539.76,1050.05 531.85,1035.68 531.70,1035.74 531.65,1035.77 531.55,1035.85 539.60,1050.14">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="300944436" type="priority" x="1200.06" y="868.22" incLanes="119257908#0_0 119257908#0_1 119257908#0_2 119257908#0_3 119257908#0_4 27414342#1_0" intLanes=":300944436_0_0 :300944436_0_1 :300944436_0_2 :300944436_0_3 :300944436_0_4 :300944436_5_0" shape="1200.88,876.56 1202.39,856.92 1198.92,859.98 1198.37,876.37">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="300944442" type="dead_end" x="413.45" y="810.37" incLanes="" intLanes="" shape="412.75,811.81 414.15,808.93"/>
    <junction id="300944703" type="priority" x="731.15" y="905.16" incLanes="27414345_0 27414342#0_0" intLanes=":300944703_0_0 :300944703_1_0" shape="732.66,906.79 732.58,900.29 729.66,903.54 729.63,906.74">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="300944928" type="priority" x="601.66" y="916.98" incLanes="27414215_0" intLanes=":300944928_0_0 :300944928_0_1" shape="602.42,919.04 603.67,916.09 601.56,913.40 599.00,919.38 600.24,919.44 601.18,918.98 601.73,918.88">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="300944950" type="priority" x="524.51" y="884.00" incLanes="27414375_0 27414375_1" intLanes=":300944950_0_0 :300944950_0_1" shape="523.36,887.04 525.91,881.07 525.76,881.00 523.04,886.90">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="300944999" type="dead_end" x="431.40" y="841.75" incLanes="27414376_0 27414376_1" intLanes="" shape="430.06,844.71 432.74,838.79"/>
    <junction id="300945586" type="dead_end" x="473.29" y="1056.26" incLanes="" intLanes="" shape="474.24,1057.55 472.34,1054.97"/>
    <junction id="300945599" type="priority" x="521.95" y="1020.25" incLanes="27414400_0" intLanes=":300945599_0_0" shape="522.91,1021.53 521.14,1018.87 521.13,1018.94 521.09,1018.96 521.04,1018.97 520.98,1018.99 522.83,1021.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="368381320" type="priority" x="811.94" y="1333.86" incLanes="265895045#1_0" intLanes=":368381320_0_0" shape="811.06,1334.35 812.92,1333.61 812.98,1333.64 812.96,1333.58 812.90,1333.49 812.80,1333.35 812.67,1333.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="373561963" type="priority" x="827.31" y="1087.32" incLanes="172887972#4_0 -172887972#5_0 -717048165#0_0" intLanes=":373561963_0_0 :373561963_1_0 :373561963_9_0 :373561963_3_0 :373561963_10_0 :373561963_11_0 :373561963_6_0 :373561963_7_0 :373561963_8_0" shape="824.52,1093.46 831.00,1092.97 830.46,1091.02 830.24,1089.54 830.23,1088.29 830.33,1087.02 830.43,1085.48 830.44,1083.43 823.94,1083.64 823.59,1084.62 823.14,1085.10 822.49,1085.56 821.65,1086.02 820.62,1086.47 823.01,1092.52 823.80,1092.38 824.08,1092.48 824.30,1092.69 824.44,1093.02">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="4077282618" type="dead_end" x="796.26" y="838.32" incLanes="405545916#1_0 405545916#1_1 405545916#1_2 405545916#1_3" intLanes="" shape="795.34,844.81 797.18,831.83"/>
    <junction id="4077282621" type="priority" x="1297.12" y="847.44" incLanes="-405545875_0 405545891_0 405545891_1" intLanes=":4077282621_0_0 :4077282621_0_1 :4077282621_6_0 :4077282621_3_0 :4077282621_3_1 :4077282621_7_0" shape="1298.59,850.70 1298.67,840.90 1297.71,840.89 1296.74,840.88 1295.78,840.85 1295.45,853.95">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="4077282622" type="priority" x="1372.09" y="855.44" incLanes="-405545873_0 405545863_0 405545863_1" intLanes=":4077282622_0_0 :4077282622_0_1 :4077282622_6_0 :4077282622_3_0 :4077282622_3_1 :4077282622_7_0" shape="1372.75,858.95 1375.09,849.43 1374.07,849.19 1373.57,849.07 1373.06,848.95 1372.56,848.84 1372.05,848.73 1369.28,861.53">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="4077282623" type="priority" x="1480.78" y="892.47" incLanes="-405545872_0 405545881_0 405545881_1" intLanes=":4077282623_0_0 :4077282623_0_1 :4077282623_5_0 :4077282623_3_0 :4077282623_6_0" shape="1480.78,896.05 1483.49,890.14 1482.27,885.92 1476.60,897.73">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="1"/>
    </junction>
    <junction id="4077282624" type="priority" x="1572.97" y="934.06" incLanes="-405545887_0 405545885_0 405545885_1" intLanes=":4077282624_0_0 :4077282624_0_1 :4077282624_5_0 :4077282624_3_0 :4077282624_6_0" shape="1573.03,937.64 1575.65,931.69 1574.17,927.45 1569.01,939.49">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="1"/>
    </junction>
    <junction id="4077282625" type="priority" x="1655.79" y="968.99" incLanes="-405545914_0 405545876_0 405545876_1" intLanes=":4077282625_0_0 :4077282625_0_1 :4077282625_5_0 :4077282625_3_0 :4077282625_6_0" shape="1655.94,972.56 1658.37,966.53 1656.66,962.33 1652.15,974.63">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="1"/>
    </junction>
    <junction id="4077324069" type="priority" x="1228.36" y="812.66" incLanes="405551543_0" intLanes=":4077324069_0_0" shape="1228.41,812.64 1225.26,813.64 1228.31,812.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="4077324072" type="priority" x="1917.58" y="1069.58" incLanes="-405551584_0 406492896_0 406492896_1" intLanes=":4077324072_0_0 :4077324072_0_1 :4077324072_6_0 :4077324072_3_0 :4077324072_3_1 :4077324072_7_0" shape="1921.00,1070.55 1913.45,1064.30 1912.90,1064.95 1912.62,1065.27 1912.34,1065.59 1912.06,1065.91 1911.76,1066.23 1921.40,1075.10">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="4077324073" type="priority" x="1887.35" y="1103.10" incLanes="-405551582_0 -405551582_1 405551583_0 405551583_1" intLanes=":4077324073_0_0 :4077324073_0_1 :4077324073_7_0 :4077324073_3_0 :4077324073_3_1 :4077324073_3_2 :4077324073_8_0" shape="1893.21,1106.37 1881.01,1095.42 1881.41,1099.97 1891.40,1108.45">
        <request index="0" response="0000000" foes="1000000" cont="0"/>
        <request index="1" response="0000000" foes="1000000" cont="0"/>
        <request index="2" response="0111000" foes="0111000" cont="1"/>
        <request index="3" response="0000000" foes="0000100" cont="0"/>
        <request index="4" response="0000000" foes="0000100" cont="0"/>
        <request index="5" response="0000000" foes="0000100" cont="0"/>
        <request index="6" response="0000011" foes="0000011" cont="1"/>
    </junction>
    <junction id="4077324074" type="priority" x="551.30" y="1119.16" incLanes="-47430334_0 -47430334_1 405551585_0 405551585_1" intLanes=":4077324074_0_0 :4077324074_0_1 :4077324074_6_0 :4077324074_3_0 :4077324074_3_1 :4077324074_7_0" shape="546.10,1123.15 556.85,1115.67 556.62,1115.34 556.49,1115.18 556.37,1115.02 556.24,1114.86 556.11,1114.70">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="4077324075" type="priority" x="1876.80" y="1115.53" incLanes="-405551583_0 -405551583_1 173365377_0 173365377_1 173365377_2" intLanes=":4077324075_0_0 :4077324075_0_1 :4077324075_6_0 :4077324075_3_0 :4077324075_3_1 :4077324075_7_0" shape="1882.76,1118.63 1872.77,1110.15 1868.29,1110.35 1880.85,1120.89">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="4085543692" type="priority" x="1829.03" y="1043.11" incLanes="173381935_0" intLanes=":4085543692_0_0 :4085543692_0_1" shape="1829.42,1046.66 1831.46,1040.49 1850.79,1046.93 1862.16,1050.84 1865.58,1052.22 1861.03,1051.06 1848.53,1047.37 1828.08,1041.14 1827.14,1044.20 1828.09,1044.94 1828.48,1045.90 1828.81,1046.33">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4085543693" type="priority" x="1812.39" y="1112.11" incLanes="5214242#1_0 5214242#1_1" intLanes=":4085543693_0_0 :4085543693_0_1" shape="1810.83,1114.96 1814.19,1109.40 1813.90,1109.23 1810.64,1114.85">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4125010995" type="priority" x="610.45" y="1404.09" incLanes="410713666#2_0" intLanes=":4125010995_0_0" shape="610.44,1404.04 611.30,1407.23 610.46,1404.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="4524726-AddedOffRampNode" type="priority" x="910.84" y="936.59" incLanes="4524726_0" intLanes=":4524726-AddedOffRampNode_0_0 :4524726-AddedOffRampNode_0_1" shape="912.80,937.57 911.69,934.57 908.86,935.56 911.12,941.66">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4593189521" type="priority" x="1545.30" y="1229.04" incLanes="-464176091_0" intLanes=":4593189521_0_0" shape="1545.29,1228.99 1545.74,1232.26 1545.31,1229.09">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="558794557#1-AddedOffRampNode" type="priority" x="1151.01" y="891.07" incLanes="558794557#1_0 558794557#1_1 558794557#1_2 558794557#1_3 558794557#1_4" intLanes=":558794557#1-AddedOffRampNode_0_0 :558794557#1-AddedOffRampNode_0_1 :558794557#1-AddedOffRampNode_0_2 :558794557#1-AddedOffRampNode_0_3 :558794557#1-AddedOffRampNode_0_4 :558794557#1-AddedOffRampNode_0_5" shape="1152.49,899.27 1152.53,882.87 1151.43,882.74 1151.04,882.75 1150.64,882.78 1150.17,882.80 1149.53,882.82 1149.48,902.52">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="558794557#1-AddedOnRampNode" type="priority" x="1543.41" y="970.35" incLanes="558794557#1-AddedOnRampEdge_0 558794557#1-AddedOnRampEdge_1 558794557#1-AddedOnRampEdge_2 558794557#1-AddedOnRampEdge_3 558794557#1-AddedOnRampEdge_4 558794557#1-AddedOnRampEdge_5 558794557#1-AddedOnRampEdge_6" intLanes=":558794557#1-AddedOnRampNode_0_0 :558794557#1-AddedOnRampNode_0_1 :558794557#1-AddedOnRampNode_0_2 :558794557#1-AddedOnRampNode_0_3 :558794557#1-AddedOnRampNode_0_4" shape="1539.11,984.49 1548.00,963.28 1545.19,962.21 1538.86,977.33">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="5636522802" type="priority" x="1149.00" y="1036.58" incLanes="590328541_0" intLanes=":5636522802_0_0" shape="1149.05,1036.59 1145.83,1035.87 1148.95,1036.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="567545531" type="dead_end" x="1943.60" y="1175.40" incLanes="" intLanes="" shape="1944.63,1172.32 1942.57,1178.48"/>
    <junction id="567545532" type="priority" x="1889.74" y="1151.83" incLanes="734347657#1_0 734347657#1_1 734347657#1_2" intLanes=":567545532_0_0 :567545532_0_1 :567545532_0_2" shape="1887.45,1157.92 1891.10,1148.83 1891.51,1147.26 1887.72,1156.30">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="5676746101" type="priority" x="1320.55" y="1308.73" incLanes="595674991_0" intLanes=":5676746101_0_0" shape="1320.50,1308.71 1323.59,1309.88 1320.60,1308.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746227" type="priority" x="1808.65" y="1244.52" incLanes="595674993_0" intLanes=":5676746227_0_0" shape="1808.60,1244.51 1811.86,1245.05 1808.70,1244.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746254" type="priority" x="1631.28" y="1069.06" incLanes="-595674993_0" intLanes=":5676746254_0_0" shape="1631.30,1069.01 1629.88,1071.99 1631.26,1069.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746255" type="priority" x="1728.80" y="1537.91" incLanes="595674994_0" intLanes=":5676746255_0_0" shape="1728.75,1537.91 1732.04,1538.12 1728.85,1537.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746310" type="priority" x="1582.10" y="1330.22" incLanes="-595674994_0" intLanes=":5676746310_0_0" shape="1582.09,1330.17 1582.78,1333.40 1582.11,1330.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746311" type="priority" x="1556.79" y="1312.35" incLanes="-595674995#0_0" intLanes=":5676746311_0_0" shape="1556.83,1312.38 1554.45,1310.09 1556.75,1312.32">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746452" type="priority" x="1519.52" y="1071.44" incLanes="595674995#2_0" intLanes=":5676746452_0_0" shape="1519.52,1071.49 1519.82,1068.20 1519.52,1071.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746466" type="right_before_left" x="1480.40" y="1132.09" incLanes="595674995#0_0 -595674995#1_0 -595674991_0" intLanes=":5676746466_0_0 :5676746466_1_0 :5676746466_2_0 :5676746466_3_0 :5676746466_4_0 :5676746466_5_0 :5676746466_6_0 :5676746466_7_0 :5676746466_8_0" shape="1478.11,1137.74 1484.51,1136.60 1483.80,1134.27 1483.72,1133.40 1483.80,1132.53 1484.07,1131.51 1484.51,1130.20 1478.38,1128.05 1478.04,1128.85 1477.52,1129.26 1476.75,1129.67 1475.75,1130.08 1474.51,1130.49 1476.41,1136.71 1477.24,1136.63 1477.55,1136.75 1477.80,1136.97 1477.99,1137.31">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="5676746468" type="priority" x="1562.61" y="1023.07" incLanes="-595674997_0" intLanes=":5676746468_0_0" shape="1562.58,1023.11 1564.88,1020.74 1562.64,1023.03">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5676746666" type="right_before_left" x="1472.83" y="1076.17" incLanes="595674995#1_0 -595674995#2_0 595674997_0" intLanes=":5676746666_0_0 :5676746666_1_0 :5676746666_2_0 :5676746666_3_0 :5676746666_4_0 :5676746666_5_0 :5676746666_6_0 :5676746666_7_0 :5676746666_8_0" shape="1470.40,1083.13 1476.97,1082.82 1476.32,1079.72 1476.13,1078.61 1476.10,1077.50 1476.28,1076.20 1476.73,1074.47 1470.50,1072.61 1465.27,1076.63 1468.71,1082.25">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="632005417" type="priority" x="1967.08" y="1067.10" incLanes="-405545883_0 185735864#1_0 185735864#1_1" intLanes=":632005417_0_0 :632005417_0_1 :632005417_5_0 :632005417_3_0 :632005417_6_0" shape="1966.16,1070.55 1970.28,1065.52 1969.88,1061.00 1961.94,1071.42">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="1"/>
    </junction>
    <junction id="632089468" type="dead_end" x="2162.59" y="1254.65" incLanes="119257908#3_0 119257908#3_1 119257908#3_2 119257908#3_3 119257908#3_4 119257908#3_5" intLanes="" shape="2168.49,1244.84 2158.34,1261.72"/>
    <junction id="6480797395" type="priority" x="736.46" y="1196.07" incLanes="690717635_0" intLanes=":6480797395_0_0" shape="736.47,1196.12 735.85,1192.88 736.45,1196.02">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6726061784" type="priority" x="1934.26" y="861.96" incLanes="715690956_0" intLanes=":6726061784_0_0" shape="1934.29,862.00 1932.45,859.26 1934.23,861.92">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6731830143" type="priority" x="715.25" y="812.76" incLanes="-716689195#0_0" intLanes=":6731830143_0_0" shape="715.30,812.78 712.16,811.74 715.20,812.74">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6731830145" type="right_before_left" x="709.41" y="884.12" incLanes="-716689195#1_0 -716689196_0 716689195#0_0" intLanes=":6731830145_0_0 :6731830145_1_0 :6731830145_2_0 :6731830145_3_0 :6731830145_4_0 :6731830145_5_0 :6731830145_6_0 :6731830145_7_0 :6731830145_8_0" shape="715.24,887.52 715.41,881.03 714.55,881.09 714.31,880.92 714.21,880.61 714.24,880.16 714.40,879.57 708.25,877.47 707.54,879.01 707.15,879.52 706.73,879.85 706.29,880.01 705.81,879.99 704.39,886.33 706.67,886.82 708.36,887.14 709.77,887.32 711.19,887.41 712.92,887.47">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="6731830152" type="priority" x="813.62" y="840.77" incLanes="405545916#0_0 405545916#0_1 405545916#0_2 405545916#0_3 716689195#1_0" intLanes=":6731830152_0_0 :6731830152_1_0 :6731830152_1_1 :6731830152_1_2 :6731830152_1_3 :6731830152_5_0 :6731830152_6_0 :6731830152_7_0" shape="817.54,847.94 819.37,834.97 809.96,833.64 808.13,846.61 808.93,846.91 809.19,847.17 809.36,847.52 809.44,847.94 809.42,848.44 815.87,849.22 816.14,848.41 816.38,848.15 816.69,847.99 817.08,847.92">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="01100000" cont="0"/>
        <request index="2" response="00000000" foes="01100000" cont="0"/>
        <request index="3" response="00000000" foes="01100000" cont="0"/>
        <request index="4" response="00000000" foes="01100000" cont="0"/>
        <request index="5" response="00011110" foes="00011110" cont="0"/>
        <request index="6" response="00011110" foes="00011110" cont="0"/>
        <request index="7" response="00000001" foes="00000001" cont="0"/>
    </junction>
    <junction id="6731830153" type="priority" x="731.37" y="819.75" incLanes="716689196_0" intLanes=":6731830153_0_0" shape="731.42,819.77 728.29,818.70 731.32,819.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6734567640" type="priority" x="782.92" y="1151.77" incLanes="717048165#1_0" intLanes=":6734567640_0_0" shape="782.88,1151.80 785.40,1149.67 782.96,1151.74">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6734567641" type="right_before_left" x="778.27" y="1121.27" incLanes="717048165#0_0 -717048166_0 -717048165#1_0" intLanes=":6734567641_0_0 :6734567641_1_0 :6734567641_2_0 :6734567641_3_0 :6734567641_4_0 :6734567641_5_0 :6734567641_6_0 :6734567641_7_0 :6734567641_8_0" shape="783.83,1121.19 779.95,1115.97 779.16,1116.33 778.75,1116.30 778.32,1116.13 777.88,1115.81 777.42,1115.35 772.53,1119.63 772.94,1120.35 772.96,1120.70 772.87,1121.03 772.65,1121.35 772.31,1121.65 776.18,1126.87">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="6734567642" type="priority" x="747.17" y="1085.60" incLanes="717048166_0" intLanes=":6734567642_0_0" shape="747.21,1085.57 744.72,1087.74 747.13,1085.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6734567643" type="priority" x="826.09" y="1048.41" incLanes="172887972#5_0 -172887972#6_0 -717048167_0" intLanes=":6734567643_0_0 :6734567643_1_0 :6734567643_9_0 :6734567643_3_0 :6734567643_10_0 :6734567643_11_0 :6734567643_6_0 :6734567643_7_0 :6734567643_8_0" shape="823.02,1054.15 829.52,1053.95 829.21,1044.26 822.71,1044.47 822.41,1045.39 822.00,1045.80 821.43,1046.17 820.69,1046.50 819.78,1046.80 821.53,1053.06 822.33,1053.00 822.62,1053.13 822.83,1053.37 822.96,1053.71">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="6734567649" type="priority" x="765.47" y="1074.02" incLanes="717048167_0" intLanes=":6734567649_0_0" shape="765.49,1073.98 763.90,1076.86 765.45,1074.06">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6788600554" type="priority" x="1604.55" y="1087.42" incLanes="13277551#0_0 -723816908#0_0 -13277551#1_0" intLanes=":6788600554_0_0 :6788600554_9_0 :6788600554_10_0 :6788600554_3_0 :6788600554_4_0 :6788600554_5_0 :6788600554_6_0 :6788600554_7_0 :6788600554_11_0" shape="1608.97,1083.88 1602.72,1082.06 1600.62,1083.08 1599.03,1089.38 1599.79,1089.74 1600.01,1090.01 1600.13,1090.34 1600.15,1090.73 1600.06,1091.18 1606.30,1093.01">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="6788600556" type="priority" x="1573.97" y="1045.41" incLanes="-723816908#2_0 723816908#1_0" intLanes=":6788600556_0_0 :6788600556_4_0 :6788600556_2_0 :6788600556_5_0" shape="1576.24,1049.36 1577.88,1043.07 1574.26,1042.86 1572.82,1043.40 1571.62,1044.37 1570.68,1045.78 1569.98,1047.61">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="6788600558" type="right_before_left" x="1583.56" y="1082.12" incLanes="723816908#0_0 723816908#2_0 -723816908#1_0" intLanes=":6788600558_0_0 :6788600558_1_0 :6788600558_2_0 :6788600558_3_0 :6788600558_4_0 :6788600558_5_0 :6788600558_6_0 :6788600558_7_0 :6788600558_8_0" shape="1587.42,1086.45 1589.01,1080.15 1588.25,1079.78 1588.02,1079.51 1587.90,1079.18 1587.87,1078.78 1587.95,1078.33 1581.68,1076.63 1581.28,1077.45 1581.00,1077.71 1580.66,1077.85 1580.26,1077.89 1579.80,1077.82 1578.21,1084.12">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="6871539214" type="dead_end" x="2176.02" y="1230.21" incLanes="" intLanes="" shape="2176.94,1229.82 2175.10,1230.60"/>
    <junction id="6871539238" type="dead_end" x="1650.20" y="943.81" incLanes="733670649_0" intLanes="" shape="1649.35,943.28 1651.05,944.34"/>
    <junction id="6871539239" type="dead_end" x="1769.39" y="1003.54" incLanes="733670648#2_0" intLanes="" shape="1769.26,1004.54 1769.80,1002.62 1769.51,1002.54 1768.99,1004.47"/>
    <junction id="6871539240" type="dead_end" x="1747.58" y="997.77" incLanes="733670651#1_0" intLanes="" shape="1747.47,998.77 1747.98,996.84 1747.74,996.78 1747.17,998.70"/>
    <junction id="6871539241" type="priority" x="1760.58" y="1001.21" incLanes="733670651#0_0 43070196#1_0 -733670650_0" intLanes=":6871539241_0_0 :6871539241_4_0 :6871539241_2_0 :6871539241_5_0" shape="1765.04,1003.42 1765.55,1001.49 1764.67,1001.01 1764.40,1000.63 1764.23,1000.16 1764.18,999.59 1764.24,998.93 1757.82,997.90 1757.53,998.68 1757.28,998.92 1756.96,999.05 1756.58,999.07 1756.13,999.00 1755.62,1000.93 1756.50,1001.42 1756.78,1001.81 1756.94,1002.30 1757.00,1002.88 1756.94,1003.56 1763.37,1004.52 1763.65,1003.74 1763.90,1003.51 1764.21,1003.38 1764.59,1003.35">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="6871539242" type="dead_end" x="1938.76" y="1062.23" incLanes="733670655#1_0" intLanes="" shape="1941.82,1063.51 1942.00,1061.52 1941.26,1061.30 1941.08,1061.10 1941.03,1060.84 1941.11,1060.51 1941.32,1060.12 1939.64,1059.04 1938.66,1060.33 1938.16,1060.80 1937.67,1061.16 1937.18,1061.41 1936.68,1061.55 1936.99,1063.52 1938.77,1063.30 1939.40,1063.29 1940.03,1063.33"/>
    <junction id="6871539243" type="dead_end" x="1947.31" y="1049.06" incLanes="733670648#0_0 733670652#1_0" intLanes="" shape="1948.91,1051.18 1949.94,1049.47 1948.41,1048.43 1947.85,1048.11 1947.27,1047.80 1946.57,1047.43 1945.65,1046.90 1944.62,1048.61 1945.24,1049.18 1945.38,1049.50 1945.40,1049.86 1945.30,1050.23 1945.09,1050.64 1946.77,1051.73 1947.38,1051.08 1947.73,1050.94 1948.10,1050.90 1948.49,1050.99"/>
    <junction id="6871539244" type="priority" x="1944.65" y="1053.15" incLanes="-185735864#1_0 -185735864#1_1 185735864#0_0 185735864#0_1 733670652#0_0" intLanes=":6871539244_0_0 :6871539244_0_1 :6871539244_6_0 :6871539244_3_0 :6871539244_3_1 :6871539244_7_0" shape="1943.35,1059.71 1948.46,1047.65 1946.31,1052.44 1944.63,1051.35 1945.74,1048.86 1945.78,1047.85 1945.47,1046.98 1944.81,1046.26 1943.80,1045.68 1938.71,1057.75 1939.39,1058.22 1939.54,1058.51 1939.58,1058.83 1939.49,1059.20 1939.28,1059.60 1940.95,1060.68 1941.67,1059.88 1942.06,1059.66 1942.47,1059.56 1942.90,1059.58">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="6871539245" type="dead_end" x="1911.78" y="1051.79" incLanes="733670654#1_0" intLanes="" shape="1914.34,1049.93 1912.71,1048.76 1912.14,1049.30 1911.86,1049.36 1911.59,1049.28 1911.32,1049.06 1911.06,1048.71 1909.35,1049.75 1910.14,1051.20 1910.41,1051.86 1910.59,1052.47 1910.70,1053.04 1910.73,1053.56 1912.73,1053.62 1912.91,1052.13 1913.12,1051.63 1913.41,1051.17 1913.82,1050.63"/>
    <junction id="6871539246" type="dead_end" x="1921.71" y="1037.91" incLanes="733670648#1_0 733670653#1_0" intLanes="" shape="1923.46,1039.69 1924.20,1037.84 1919.51,1035.95 1918.76,1037.80 1919.51,1038.15 1919.67,1038.42 1919.68,1038.74 1919.56,1039.13 1919.28,1039.58 1920.91,1040.75 1921.71,1039.91 1922.12,1039.68 1922.55,1039.56 1923.00,1039.57"/>
    <junction id="6871539247" type="priority" x="1918.05" y="1043.02" incLanes="-405545921#1_0 405545921#0_0 733670653#0_0" intLanes=":6871539247_0_0 :6871539247_4_0 :6871539247_2_0 :6871539247_5_0" shape="1920.23,1047.25 1922.41,1041.12 1921.72,1040.71 1921.57,1040.44 1921.54,1040.13 1921.64,1039.79 1921.87,1039.40 1920.25,1038.24 1919.22,1039.05 1918.55,1039.22 1917.77,1039.23 1916.87,1039.09 1915.87,1038.79 1913.69,1044.92 1914.38,1045.33 1914.53,1045.60 1914.56,1045.91 1914.46,1046.25 1914.23,1046.64 1915.86,1047.80 1916.88,1046.99 1917.55,1046.82 1918.34,1046.81 1919.23,1046.95">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="6871539248" type="dead_end" x="1898.14" y="1063.26" incLanes="" intLanes="" shape="1898.08,1064.26 1898.20,1062.26"/>
    <junction id="6871539250" type="dead_end" x="1907.93" y="1062.16" incLanes="733670654#0_0 733705522#1_0" intLanes="" shape="1909.84,1061.52 1908.34,1060.19 1902.39,1062.51 1903.13,1064.55 1903.62,1065.63 1905.14,1066.94"/>
    <junction id="6871539253" type="dead_end" x="1910.05" y="1048.98" incLanes="733670654#2_0" intLanes="" shape="1909.20,1049.50 1910.90,1048.46"/>
    <junction id="6871539254" type="dead_end" x="1932.65" y="1074.88" incLanes="" intLanes="" shape="1933.64,1074.75 1931.66,1075.01"/>
    <junction id="6871539258" type="dead_end" x="1942.88" y="1062.60" incLanes="733670655#2_0" intLanes="" shape="1942.97,1061.60 1942.79,1063.60"/>
    <junction id="6871836455" type="dead_end" x="1917.83" y="1084.10" incLanes="733705525_0" intLanes="" shape="1918.67,1084.67 1917.19,1083.32 1917.02,1083.51 1918.49,1084.87"/>
    <junction id="6871836456" type="dead_end" x="1932.37" y="1068.11" incLanes="733705521#1_0 733670655#0_0" intLanes="" shape="1933.83,1066.61 1931.72,1066.17 1930.55,1067.83 1930.22,1068.47 1929.88,1069.10 1929.40,1069.82 1928.65,1070.71 1930.13,1072.06 1930.71,1071.60 1930.94,1071.60 1931.11,1071.73 1931.24,1072.01 1931.33,1072.43 1933.40,1072.82"/>
    <junction id="6871836457" type="priority" x="1924.60" y="1076.65" incLanes="299391172#0_0 733705521#0_0" intLanes=":6871836457_0_0" shape="1926.39,1079.45 1927.93,1076.65 1927.31,1076.12 1927.19,1075.83 1927.21,1075.51 1927.35,1075.18 1927.62,1074.82 1926.14,1073.47 1925.18,1074.16 1924.64,1074.30 1924.07,1074.29 1923.46,1074.14 1922.81,1073.85 1921.27,1076.66 1921.89,1077.18 1922.01,1077.47 1922.00,1077.79 1921.85,1078.13 1921.58,1078.48 1923.06,1079.83 1924.02,1079.14 1924.56,1079.00 1925.13,1079.01 1925.74,1079.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6871836458" type="dead_end" x="1896.71" y="1075.57" incLanes="733705523_0" intLanes="" shape="1897.57,1076.10 1896.02,1074.83 1895.89,1074.99 1897.38,1076.32"/>
    <junction id="6871836459" type="priority" x="1903.21" y="1067.64" incLanes="406492897#0_0 406492897#0_1 733705522#0_0" intLanes=":6871836459_0_0 :6871836459_0_1" shape="1905.92,1071.96 1907.96,1065.78 1907.27,1065.40 1907.13,1065.15 1907.13,1064.86 1907.25,1064.54 1907.51,1064.18 1906.00,1062.87 1904.72,1063.71 1903.89,1063.87 1902.92,1063.87 1901.83,1063.70 1900.60,1063.35 1898.56,1069.53 1899.25,1069.92 1899.39,1070.17 1899.40,1070.46 1899.29,1070.79 1899.03,1071.16 1900.58,1072.42 1901.81,1071.59 1902.64,1071.43 1903.59,1071.44 1904.69,1071.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6871836460" type="dead_end" x="1850.17" y="1129.42" incLanes="" intLanes="" shape="1851.54,1129.36 1850.03,1128.06 1849.60,1128.58 1849.39,1128.85 1849.20,1129.12 1849.01,1129.40 1848.82,1129.68 1850.51,1130.75 1850.86,1130.21 1850.99,1130.03 1851.13,1129.85 1851.30,1129.64"/>
    <junction id="6871836461" type="dead_end" x="1841.80" y="1142.67" incLanes="733705524#1_0 733705526#0_0" intLanes="" shape="1843.78,1144.88 1844.73,1143.12 1844.04,1142.42 1843.94,1141.96 1844.00,1141.42 1844.22,1140.81 1844.60,1140.12 1842.91,1139.05 1841.72,1139.12 1839.82,1139.72 1840.16,1145.12 1842.10,1145.60"/>
    <junction id="6871836462" type="dead_end" x="1859.95" y="1152.50" incLanes="733705527#0_0 733705524#3_0" intLanes="" shape="1866.18,1151.36 1865.06,1149.35 1864.53,1148.93 1864.39,1148.72 1864.33,1148.52 1864.35,1148.32 1864.46,1148.13 1862.85,1146.93 1860.90,1149.21 1860.05,1149.91 1859.28,1150.33 1858.61,1150.47 1858.01,1150.31 1857.06,1152.07 1857.68,1152.59 1857.80,1152.89 1857.79,1153.21 1857.66,1153.55 1857.39,1153.91 1858.90,1155.23"/>
    <junction id="6871836463" type="dead_end" x="1872.82" y="1135.24" incLanes="733705524#5_0" intLanes="" shape="1873.60,1135.87 1872.10,1134.55 1872.01,1134.65"/>
    <junction id="6871836464" type="priority" x="1847.71" y="1133.32" incLanes="5214242#0_0 5214242#0_1 733705524#0_0" intLanes=":6871836464_0_0 :6871836464_0_1" shape="1848.77,1137.49 1851.69,1131.68 1851.02,1129.95 1849.32,1128.89 1846.69,1129.09 1843.75,1134.91 1844.27,1136.89 1845.96,1137.96 1846.67,1137.27 1847.11,1137.13 1847.61,1137.12 1848.16,1137.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6871836465" type="priority" x="1852.41" y="1148.41" incLanes="-47449750#2_0 733705524#2_0 47449750#1_0" intLanes=":6871836465_0_0 :6871836465_4_0 :6871836465_2_0 :6871836465_5_0" shape="1856.15,1151.57 1857.10,1149.82 1856.45,1149.28 1856.30,1148.96 1856.27,1148.61 1856.35,1148.23 1856.55,1147.81 1850.97,1144.48 1850.31,1145.24 1849.94,1145.43 1849.54,1145.50 1849.12,1145.44 1848.67,1145.25 1847.72,1147.01 1848.36,1147.55 1848.51,1147.87 1848.55,1148.21 1848.47,1148.60 1848.27,1149.01 1853.85,1152.34 1854.51,1151.58 1854.88,1151.39 1855.27,1151.32 1855.70,1151.39">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="6871836466" type="priority" x="1867.43" y="1142.47" incLanes="405551581#0_0 405551581#0_1 405551581#0_2 733705524#4_0" intLanes=":6871836466_0_0 :6871836466_0_1 :6871836466_0_2" shape="1868.99,1148.44 1872.78,1139.40 1872.11,1138.95 1871.97,1138.67 1871.95,1138.35 1872.06,1138.00 1872.29,1137.62 1870.69,1136.42 1869.62,1137.14 1868.89,1137.24 1868.02,1137.17 1867.01,1136.92 1865.87,1136.50 1862.08,1145.54 1862.75,1145.99 1862.89,1146.27 1862.91,1146.59 1862.80,1146.94 1862.56,1147.32 1864.17,1148.52 1865.23,1147.80 1865.97,1147.70 1866.84,1147.77 1867.85,1148.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="6871836467" type="dead_end" x="1841.13" y="1145.36" incLanes="" intLanes="" shape="1842.10,1145.60 1840.16,1145.12"/>
    <junction id="6871836468" type="dead_end" x="1840.77" y="1139.42" incLanes="733705526#1_0" intLanes="" shape="1839.82,1139.72 1841.72,1139.12"/>
    <junction id="6871836469" type="dead_end" x="2166.38" y="1341.84" incLanes="" intLanes="" shape="2167.31,1341.47 2165.45,1342.21"/>
    <junction id="6871860085" type="dead_end" x="1854.48" y="1198.84" incLanes="733705527#1_0" intLanes="" shape="1855.21,1198.15 1853.75,1199.53"/>
    <junction id="6939003701" type="priority" x="862.07" y="1188.30" incLanes="172887972#3_0 -172887972#4_0 -741201467_0" intLanes=":6939003701_0_0 :6939003701_1_0 :6939003701_9_0 :6939003701_3_0 :6939003701_10_0 :6939003701_11_0 :6939003701_6_0 :6939003701_7_0 :6939003701_8_0" shape="861.11,1193.52 866.88,1190.54 865.40,1188.59 864.48,1186.66 863.60,1184.64 862.88,1182.95 862.47,1181.99 856.69,1184.98 856.91,1185.77 856.84,1186.09 856.66,1186.36 856.36,1186.58 855.94,1186.74 857.81,1192.97 859.34,1192.68 859.94,1192.72 860.44,1192.87 860.83,1193.13">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="6939003714" type="priority" x="811.29" y="1192.03" incLanes="741201467_0" intLanes=":6939003714_0_0" shape="811.24,1192.04 814.41,1191.12 811.34,1192.02">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="933982832" type="priority" x="1922.39" y="1164.95" incLanes="734347657#0_0 734347657#0_1 80058502_0" intLanes=":933982832_0_0 :933982832_0_1 :933982832_2_0" shape="1921.55,1171.47 1923.60,1165.30 1937.49,1169.84 1945.74,1172.30 1948.34,1172.68 1945.30,1170.99 1936.63,1167.22 1922.31,1161.37 1918.65,1170.46">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ0" type="dead_end" x="-13.71" y="1361.01" incLanes="" intLanes="" shape="-9.59,1368.10 -17.82,1353.92"/>

    <junction id=":122546682_9_0" type="internal" x="1840.68" y="1172.24" incLanes=":122546682_1_0 47449750#0_0" intLanes=":122546682_4_0 :122546682_5_0 :122546682_6_0 :122546682_7_0"/>
    <junction id=":122546682_10_0" type="internal" x="1842.27" y="1168.81" incLanes=":122546682_2_0 -13277551#0_0 47449750#0_0" intLanes=":122546682_3_0 :122546682_7_0"/>
    <junction id=":122546682_11_0" type="internal" x="1840.07" y="1174.83" incLanes=":122546682_8_0 -13277551#0_0 -47449750#1_0" intLanes=":122546682_0_0 :122546682_4_0"/>
    <junction id=":122684743_10_0" type="internal" x="1236.37" y="838.75" incLanes=":122684743_5_0 -405545891_1 185735872_0" intLanes=":122684743_1_0 :122684743_6_0"/>
    <junction id=":122695898_9_0" type="internal" x="1457.62" y="881.32" incLanes=":122695898_1_0 405545880_0" intLanes=":122695898_4_0 :122695898_5_0 :122695898_6_0 :122695898_7_0"/>
    <junction id=":122695898_10_0" type="internal" x="1459.76" y="882.37" incLanes=":122695898_2_0 -13299636_0 405545880_0" intLanes=":122695898_3_0 :122695898_7_0"/>
    <junction id=":122695898_11_0" type="internal" x="1454.02" y="880.29" incLanes=":122695898_8_0 -13299636_0 -405545881_0" intLanes=":122695898_0_0 :122695898_4_0"/>
    <junction id=":122919932_4_0" type="internal" x="1876.82" y="866.99" incLanes=":122919932_1_0 -13338010_0" intLanes=":122919932_2_0"/>
    <junction id=":122919932_5_0" type="internal" x="1878.11" y="867.12" incLanes=":122919932_3_0 -715690956_0" intLanes=":122919932_0_0"/>
    <junction id=":122919934_9_0" type="internal" x="1784.58" y="852.24" incLanes=":122919934_5_0 -43070196#1_0 13338010_0" intLanes=":122919934_1_0 :122919934_6_0"/>
    <junction id=":122919934_10_0" type="internal" x="1784.15" y="855.21" incLanes=":122919934_7_0 43070196#0_0" intLanes=":122919934_1_0 :122919934_2_0 :122919934_3_0 :122919934_4_0"/>
    <junction id=":122919934_11_0" type="internal" x="1783.55" y="858.39" incLanes=":122919934_8_0 13338010_0 43070196#0_0" intLanes=":122919934_0_0 :122919934_4_0"/>
    <junction id=":123382688_9_0" type="internal" x="1636.72" y="961.80" incLanes=":123382688_1_0 405545887_0" intLanes=":123382688_4_0 :123382688_5_0 :123382688_6_0 :123382688_7_0"/>
    <junction id=":123382688_10_0" type="internal" x="1639.29" y="962.83" incLanes=":123382688_2_0 13465349_0 405545887_0" intLanes=":123382688_3_0 :123382688_7_0"/>
    <junction id=":123382688_11_0" type="internal" x="1632.73" y="960.62" incLanes=":123382688_8_0 -405545876_0 13465349_0" intLanes=":123382688_0_0 :123382688_4_0"/>
    <junction id=":123382690_9_0" type="internal" x="1552.74" y="925.28" incLanes=":123382690_1_0 405545872_0" intLanes=":123382690_4_0 :123382690_5_0 :123382690_6_0 :123382690_7_0"/>
    <junction id=":123382690_10_0" type="internal" x="1554.93" y="926.33" incLanes=":123382690_2_0 -13465345#0_0 405545872_0" intLanes=":123382690_3_0 :123382690_7_0"/>
    <junction id=":123382690_11_0" type="internal" x="1548.91" y="923.98" incLanes=":123382690_8_0 -13465345#0_0 -405545885_0" intLanes=":123382690_0_0 :123382690_4_0"/>
    <junction id=":123382692_10_0" type="internal" x="1338.47" y="848.00" incLanes=":123382692_1_0 405545875_0 405545875_1" intLanes=":123382692_4_0 :123382692_5_0 :123382692_6_0 :123382692_7_0 :123382692_7_1"/>
    <junction id=":123382692_11_0" type="internal" x="1341.57" y="848.83" incLanes=":123382692_2_0 -13450866_0 405545875_0 405545875_1" intLanes=":123382692_3_0 :123382692_7_0 :123382692_7_1"/>
    <junction id=":123382692_12_0" type="internal" x="1336.33" y="848.14" incLanes=":123382692_9_0 -13450866_0 -405545863_0" intLanes=":123382692_0_0 :123382692_4_0"/>
    <junction id=":123757727_9_0" type="internal" x="1637.72" y="828.28" incLanes=":123757727_1_0 13465345#0_0" intLanes=":123757727_4_0 :123757727_5_0 :123757727_6_0 :123757727_7_0"/>
    <junction id=":123757727_10_0" type="internal" x="1639.97" y="829.36" incLanes=":123757727_2_0 -13465345#1_0 13465345#0_0" intLanes=":123757727_3_0 :123757727_7_0"/>
    <junction id=":123757727_11_0" type="internal" x="1636.02" y="828.16" incLanes=":123757727_8_0 -13465345#1_0 -13465349_0" intLanes=":123757727_0_0 :123757727_4_0"/>
    <junction id=":16218731_10_0" type="internal" x="1931.13" y="1053.58" incLanes=":16218731_9_0 -185735864#0_0 405545921#1_0" intLanes=":16218731_0_0 :16218731_4_0"/>
    <junction id=":1674227127_4_0" type="internal" x="595.36" y="1177.96" incLanes=":1674227127_1_0 410713666#0_0" intLanes=":1674227127_2_0"/>
    <junction id=":1674227127_5_0" type="internal" x="594.25" y="1176.61" incLanes=":1674227127_3_0 -410713666#1_0" intLanes=":1674227127_0_0"/>
    <junction id=":1674227135_4_0" type="internal" x="632.08" y="1218.17" incLanes=":1674227135_1_0 410713666#1_0" intLanes=":1674227135_2_0"/>
    <junction id=":1674227135_5_0" type="internal" x="630.87" y="1216.97" incLanes=":1674227135_3_0 -410713666#2_0" intLanes=":1674227135_0_0"/>
    <junction id=":1686591002_4_0" type="internal" x="873.75" y="868.90" incLanes=":1686591002_1_0 -16906285_0" intLanes=":1686591002_2_0"/>
    <junction id=":1686591002_5_0" type="internal" x="874.68" y="866.04" incLanes=":1686591002_3_0 172887971_0" intLanes=":1686591002_0_0"/>
    <junction id=":1686591015_4_0" type="internal" x="829.65" y="986.94" incLanes=":1686591015_1_0 172887972#7_0" intLanes=":1686591015_2_0"/>
    <junction id=":1686591015_5_0" type="internal" x="830.38" y="984.32" incLanes=":1686591015_3_0 16906285_0" intLanes=":1686591015_0_0"/>
    <junction id=":176887337_9_0" type="internal" x="1167.00" y="1102.66" incLanes=":176887337_2_0 -172887972#2_0 -590328541_0" intLanes=":176887337_3_0 :176887337_7_0"/>
    <junction id=":176887337_10_0" type="internal" x="1160.85" y="1100.25" incLanes=":176887337_8_0 -590328541_0 172887972#1_0" intLanes=":176887337_0_0 :176887337_4_0"/>
    <junction id=":176888372_6_0" type="internal" x="1911.09" y="1076.11" incLanes=":176888372_2_0 405551582_0 405551582_1" intLanes=":176888372_3_0 :176888372_3_1"/>
    <junction id=":176888372_7_0" type="internal" x="1909.35" y="1078.59" incLanes=":176888372_5_0 -173381921_0 -173381921_1" intLanes=":176888372_0_0 :176888372_0_1"/>
    <junction id=":176888378_7_0" type="internal" x="1863.16" y="1131.78" incLanes=":176888378_2_0 185735920_0 185735920_1 185735920_2" intLanes=":176888378_3_0 :176888378_3_1 :176888378_3_2"/>
    <junction id=":176888378_8_0" type="internal" x="1864.94" y="1129.52" incLanes=":176888378_6_0 -173365377_0 -173365377_1" intLanes=":176888378_0_0 :176888378_0_1"/>
    <junction id=":176888410_11_0" type="internal" x="1915.62" y="1071.71" incLanes=":176888410_3_0 173381921_0 173381921_1 406492897#1_0" intLanes=":176888410_4_0 :176888410_7_0 :176888410_7_1"/>
    <junction id=":176888410_12_0" type="internal" x="1914.66" y="1072.84" incLanes=":176888410_9_0 -406492896_0 -406492896_1" intLanes=":176888410_0_0 :176888410_1_0 :176888410_1_1 :176888410_5_0 :176888410_6_0"/>
    <junction id=":176888410_13_0" type="internal" x="1913.60" y="1073.92" incLanes=":176888410_10_0 -406492896_0 -406492896_1 406492897#1_1" intLanes=":176888410_1_0 :176888410_1_1 :176888410_6_0"/>
    <junction id=":1833689906_5_0" type="internal" x="1781.71" y="1013.83" incLanes=":1833689906_2_0 405545858_0" intLanes=":1833689906_3_0"/>
    <junction id=":1833689906_6_0" type="internal" x="1782.42" y="1013.98" incLanes=":1833689906_4_0 -405545921#0_0" intLanes=":1833689906_0_0 :1833689906_0_1"/>
    <junction id=":1837309506_9_0" type="internal" x="1080.94" y="1124.88" incLanes=":1837309506_5_0 -13339874_0 -172887972#3_0" intLanes=":1837309506_1_0 :1837309506_6_0"/>
    <junction id=":1837309506_10_0" type="internal" x="1078.35" y="1126.39" incLanes=":1837309506_7_0 172887972#2_0" intLanes=":1837309506_1_0 :1837309506_2_0 :1837309506_3_0 :1837309506_4_0"/>
    <junction id=":1837309506_11_0" type="internal" x="1075.62" y="1127.88" incLanes=":1837309506_8_0 -13339874_0 172887972#2_0" intLanes=":1837309506_0_0 :1837309506_4_0"/>
    <junction id=":1837309580_9_0" type="internal" x="1039.62" y="1409.03" incLanes=":1837309580_5_0 -172887972#1_0 172887972#0_0" intLanes=":1837309580_1_0 :1837309580_6_0"/>
    <junction id=":1837309580_10_0" type="internal" x="1040.25" y="1416.64" incLanes=":1837309580_8_0 -172887972#1_0 13339874_0" intLanes=":1837309580_0_0 :1837309580_4_0"/>
    <junction id=":1842086571_9_0" type="internal" x="1759.30" y="1007.93" incLanes=":1842086571_1_0 405545914_0" intLanes=":1842086571_4_0 :1842086571_5_0 :1842086571_6_0 :1842086571_7_0"/>
    <junction id=":1842086571_10_0" type="internal" x="1761.90" y="1008.64" incLanes=":1842086571_2_0 405545914_0 733670650_0" intLanes=":1842086571_3_0 :1842086571_7_0"/>
    <junction id=":1842086571_11_0" type="internal" x="1755.96" y="1007.37" incLanes=":1842086571_8_0 -405545858_0 733670650_0" intLanes=":1842086571_0_0 :1842086571_4_0"/>
    <junction id=":1963997432_4_0" type="internal" x="1414.11" y="865.02" incLanes=":1963997432_1_0 405545873_0" intLanes=":1963997432_2_0"/>
    <junction id=":1963997432_5_0" type="internal" x="1414.34" y="865.91" incLanes=":1963997432_3_0 -405545880_0" intLanes=":1963997432_0_0"/>
    <junction id=":25583610_9_0" type="internal" x="825.10" y="1016.89" incLanes=":25583610_2_0 -172887972#7_0 -4263494_0" intLanes=":25583610_3_0 :25583610_7_0"/>
    <junction id=":25583610_10_0" type="internal" x="825.09" y="1013.98" incLanes=":25583610_4_0 172887972#6_0" intLanes=":25583610_0_0 :25583610_1_0 :25583610_7_0 :25583610_8_0"/>
    <junction id=":25583610_11_0" type="internal" x="825.42" y="1011.31" incLanes=":25583610_5_0 -4263494_0 172887972#6_0" intLanes=":25583610_1_0 :25583610_6_0"/>
    <junction id=":25583704_11_0" type="internal" x="1862.94" y="1134.24" incLanes=":25583704_6_0 405551581#1_2" intLanes=":25583704_1_0 :25583704_1_1 :25583704_3_0 :25583704_4_0 :25583704_8_0 :25583704_9_0"/>
    <junction id=":25583704_12_0" type="internal" x="1862.67" y="1133.51" incLanes=":25583704_7_0 405551581#1_2 47449750#2_0" intLanes=":25583704_3_0 :25583704_4_0 :25583704_9_0"/>
    <junction id=":25583704_13_0" type="internal" x="1856.28" y="1142.74" incLanes=":25583704_10_0 -185735920_0 405551581#1_0" intLanes=":25583704_0_0 :25583704_5_0"/>
    <junction id=":2817031966_4_0" type="internal" x="1602.44" y="1094.61" incLanes=":2817031966_1_0 464176091_0" intLanes=":2817031966_2_0"/>
    <junction id=":2817031966_5_0" type="internal" x="1603.34" y="1091.70" incLanes=":2817031966_3_0 13277551#1_0" intLanes=":2817031966_0_0"/>
    <junction id=":300940491_4_0" type="internal" x="649.39" y="1119.94" incLanes=":300940491_1_0 4263494_0" intLanes=":300940491_2_0"/>
    <junction id=":300940491_5_0" type="internal" x="646.68" y="1109.63" incLanes=":300940491_3_0 -690717635_0" intLanes=":300940491_0_0"/>
    <junction id=":300943712_8_0" type="internal" x="575.98" y="1154.52" incLanes=":300943712_2_0 47430334_0 47430334_1" intLanes=":300943712_4_0 :300943712_5_0 :300943712_5_1"/>
    <junction id=":300943712_9_0" type="internal" x="575.55" y="1154.11" incLanes=":300943712_3_0 47430334_0 47430334_1" intLanes=":300943712_5_0 :300943712_5_1"/>
    <junction id=":300943712_10_0" type="internal" x="573.44" y="1151.03" incLanes=":300943712_7_0 -405551586_0 -405551586_1" intLanes=":300943712_0_0 :300943712_0_1"/>
    <junction id=":300944203_11_0" type="internal" x="544.40" y="1110.97" incLanes=":300944203_3_0 405551574_0 405551574_1 4075756_0" intLanes=":300944203_4_0 :300944203_4_1 :300944203_9_0"/>
    <junction id=":300944203_12_0" type="internal" x="542.36" y="1108.46" incLanes=":300944203_6_0 -405551585_0 -405551585_1" intLanes=":300944203_0_0 :300944203_1_0 :300944203_1_1 :300944203_9_0 :300944203_10_0"/>
    <junction id=":300944203_13_0" type="internal" x="541.10" y="1106.57" incLanes=":300944203_7_0 -405551585_0 -405551585_1 4075756_0" intLanes=":300944203_1_0 :300944203_1_1 :300944203_8_0"/>
    <junction id=":373561963_9_0" type="internal" x="827.63" y="1091.57" incLanes=":373561963_2_0 -172887972#5_0 -717048165#0_0" intLanes=":373561963_3_0 :373561963_7_0"/>
    <junction id=":373561963_10_0" type="internal" x="827.39" y="1087.72" incLanes=":373561963_4_0 172887972#4_0" intLanes=":373561963_0_0 :373561963_1_0 :373561963_7_0 :373561963_8_0"/>
    <junction id=":373561963_11_0" type="internal" x="827.24" y="1085.19" incLanes=":373561963_5_0 -717048165#0_0 172887972#4_0" intLanes=":373561963_1_0 :373561963_6_0"/>
    <junction id=":4077282621_6_0" type="internal" x="1296.96" y="847.44" incLanes=":4077282621_2_0 405545891_0 405545891_1" intLanes=":4077282621_3_0 :4077282621_3_1"/>
    <junction id=":4077282621_7_0" type="internal" x="1297.26" y="847.44" incLanes=":4077282621_5_0 -405545875_0" intLanes=":4077282621_0_0 :4077282621_0_1"/>
    <junction id=":4077282622_6_0" type="internal" x="1371.93" y="855.40" incLanes=":4077282622_2_0 405545863_0 405545863_1" intLanes=":4077282622_3_0 :4077282622_3_1"/>
    <junction id=":4077282622_7_0" type="internal" x="1372.28" y="855.48" incLanes=":4077282622_5_0 -405545873_0" intLanes=":4077282622_0_0 :4077282622_0_1"/>
    <junction id=":4077282623_5_0" type="internal" x="1481.25" y="891.91" incLanes=":4077282623_2_0 405545881_0" intLanes=":4077282623_3_0"/>
    <junction id=":4077282623_6_0" type="internal" x="1480.92" y="892.54" incLanes=":4077282623_4_0 -405545872_0" intLanes=":4077282623_0_0 :4077282623_0_1"/>
    <junction id=":4077282624_5_0" type="internal" x="1573.43" y="933.50" incLanes=":4077282624_2_0 405545885_0" intLanes=":4077282624_3_0"/>
    <junction id=":4077282624_6_0" type="internal" x="1573.11" y="934.12" incLanes=":4077282624_4_0 -405545887_0" intLanes=":4077282624_0_0 :4077282624_0_1"/>
    <junction id=":4077282625_5_0" type="internal" x="1656.21" y="968.41" incLanes=":4077282625_2_0 405545876_0" intLanes=":4077282625_3_0"/>
    <junction id=":4077282625_6_0" type="internal" x="1655.95" y="969.05" incLanes=":4077282625_4_0 -405545914_0" intLanes=":4077282625_0_0 :4077282625_0_1"/>
    <junction id=":4077324072_6_0" type="internal" x="1917.44" y="1069.75" incLanes=":4077324072_2_0 406492896_0 406492896_1" intLanes=":4077324072_3_0 :4077324072_3_1"/>
    <junction id=":4077324072_7_0" type="internal" x="1917.99" y="1069.14" incLanes=":4077324072_5_0 -405551584_0" intLanes=":4077324072_0_0 :4077324072_0_1"/>
    <junction id=":4077324073_7_0" type="internal" x="1887.24" y="1103.23" incLanes=":4077324073_2_0 405551583_0 405551583_1" intLanes=":4077324073_3_0 :4077324073_3_1 :4077324073_3_2"/>
    <junction id=":4077324073_8_0" type="internal" x="1887.47" y="1102.95" incLanes=":4077324073_6_0 -405551582_0 -405551582_1" intLanes=":4077324073_0_0 :4077324073_0_1"/>
    <junction id=":4077324074_6_0" type="internal" x="550.53" y="1118.06" incLanes=":4077324074_2_0 405551585_0 405551585_1" intLanes=":4077324074_3_0 :4077324074_3_1"/>
    <junction id=":4077324074_7_0" type="internal" x="552.17" y="1120.19" incLanes=":4077324074_5_0 -47430334_0 -47430334_1" intLanes=":4077324074_0_0 :4077324074_0_1"/>
    <junction id=":4077324075_6_0" type="internal" x="1876.39" y="1114.93" incLanes=":4077324075_2_0 173365377_0 173365377_1" intLanes=":4077324075_3_0 :4077324075_3_1"/>
    <junction id=":4077324075_7_0" type="internal" x="1876.90" y="1115.41" incLanes=":4077324075_5_0 -405551583_0 -405551583_1" intLanes=":4077324075_0_0 :4077324075_0_1"/>
    <junction id=":632005417_5_0" type="internal" x="1967.65" y="1066.67" incLanes=":632005417_2_0 185735864#1_0" intLanes=":632005417_3_0"/>
    <junction id=":632005417_6_0" type="internal" x="1967.22" y="1067.21" incLanes=":632005417_4_0 -405545883_0" intLanes=":632005417_0_0 :632005417_0_1"/>
    <junction id=":6734567643_9_0" type="internal" x="826.22" y="1052.40" incLanes=":6734567643_2_0 -172887972#6_0 -717048167_0" intLanes=":6734567643_3_0 :6734567643_7_0"/>
    <junction id=":6734567643_10_0" type="internal" x="826.07" y="1048.78" incLanes=":6734567643_4_0 172887972#5_0" intLanes=":6734567643_0_0 :6734567643_1_0 :6734567643_7_0 :6734567643_8_0"/>
    <junction id=":6734567643_11_0" type="internal" x="826.01" y="1046.01" incLanes=":6734567643_5_0 -717048167_0 172887972#5_0" intLanes=":6734567643_1_0 :6734567643_6_0"/>
    <junction id=":6788600554_9_0" type="internal" x="1604.46" y="1087.55" incLanes=":6788600554_1_0 -13277551#1_0" intLanes=":6788600554_4_0 :6788600554_5_0 :6788600554_6_0 :6788600554_7_0"/>
    <junction id=":6788600554_10_0" type="internal" x="1605.38" y="1084.55" incLanes=":6788600554_2_0 -13277551#1_0 -723816908#0_0" intLanes=":6788600554_3_0 :6788600554_7_0"/>
    <junction id=":6788600554_11_0" type="internal" x="1603.64" y="1090.52" incLanes=":6788600554_8_0 -723816908#0_0 13277551#0_0" intLanes=":6788600554_0_0 :6788600554_4_0"/>
    <junction id=":6788600556_4_0" type="internal" x="1575.51" y="1046.01" incLanes=":6788600556_1_0 723816908#1_0" intLanes=":6788600556_2_0"/>
    <junction id=":6788600556_5_0" type="internal" x="1573.85" y="1047.16" incLanes=":6788600556_3_0 -723816908#2_0" intLanes=":6788600556_0_0"/>
    <junction id=":6871539241_4_0" type="internal" x="1760.77" y="1000.05" incLanes=":6871539241_1_0 -733670650_0" intLanes=":6871539241_2_0"/>
    <junction id=":6871539241_5_0" type="internal" x="1760.67" y="1001.01" incLanes=":6871539241_3_0 43070196#1_0" intLanes=":6871539241_0_0"/>
    <junction id=":6871539244_6_0" type="internal" x="1944.38" y="1053.04" incLanes=":6871539244_2_0 185735864#0_0 185735864#0_1" intLanes=":6871539244_3_0 :6871539244_3_1"/>
    <junction id=":6871539244_7_0" type="internal" x="1942.77" y="1052.36" incLanes=":6871539244_5_0 -185735864#1_0 -185735864#1_1" intLanes=":6871539244_0_0 :6871539244_0_1"/>
    <junction id=":6871539247_4_0" type="internal" x="1919.77" y="1043.63" incLanes=":6871539247_1_0 405545921#0_0" intLanes=":6871539247_2_0"/>
    <junction id=":6871539247_5_0" type="internal" x="1916.34" y="1042.41" incLanes=":6871539247_3_0 -405545921#1_0" intLanes=":6871539247_0_0"/>
    <junction id=":6871836465_4_0" type="internal" x="1852.91" y="1147.57" incLanes=":6871836465_1_0 47449750#1_0" intLanes=":6871836465_2_0"/>
    <junction id=":6871836465_5_0" type="internal" x="1851.90" y="1149.26" incLanes=":6871836465_3_0 -47449750#2_0" intLanes=":6871836465_0_0"/>
    <junction id=":6939003701_9_0" type="internal" x="863.24" y="1190.56" incLanes=":6939003701_2_0 -172887972#4_0 -741201467_0" intLanes=":6939003701_3_0 :6939003701_7_0"/>
    <junction id=":6939003701_10_0" type="internal" x="861.85" y="1187.98" incLanes=":6939003701_4_0 172887972#3_0" intLanes=":6939003701_0_0 :6939003701_1_0 :6939003701_7_0 :6939003701_8_0"/>
    <junction id=":6939003701_11_0" type="internal" x="860.34" y="1184.95" incLanes=":6939003701_5_0 -741201467_0 172887972#3_0" intLanes=":6939003701_1_0 :6939003701_6_0"/>

    <connection from="-13277551#0" to="47449750#1" fromLane="0" toLane="0" via=":122546682_3_0" dir="r" state="m"/>
    <connection from="-13277551#0" to="-47449750#0" fromLane="0" toLane="0" via=":122546682_4_0" dir="l" state="m"/>
    <connection from="-13277551#0" to="13277551#0" fromLane="0" toLane="0" via=":122546682_5_0" dir="t" state="m"/>
    <connection from="-13277551#1" to="723816908#0" fromLane="0" toLane="0" via=":6788600554_6_0" dir="r" state="M"/>
    <connection from="-13277551#1" to="-13277551#0" fromLane="0" toLane="0" via=":6788600554_7_0" dir="s" state="M"/>
    <connection from="-13277551#1" to="13277551#1" fromLane="0" toLane="0" via=":6788600554_8_0" dir="t" state="m"/>
    <connection from="-13299636" to="405545881" fromLane="0" toLane="0" via=":122695898_3_0" dir="r" state="m"/>
    <connection from="-13299636" to="-405545880" fromLane="0" toLane="0" via=":122695898_4_0" dir="l" state="m"/>
    <connection from="-13299636" to="13299636" fromLane="0" toLane="0" via=":122695898_5_0" dir="t" state="m"/>
    <connection from="-13338010" to="715690956" fromLane="0" toLane="0" via=":122919932_2_0" dir="s" state="M"/>
    <connection from="-13338010" to="13338010" fromLane="0" toLane="0" via=":122919932_3_0" dir="t" state="m"/>
    <connection from="-13339874" to="172887972#3" fromLane="0" toLane="0" via=":1837309506_0_0" dir="r" state="m"/>
    <connection from="-13339874" to="-172887972#2" fromLane="0" toLane="0" via=":1837309506_1_0" dir="l" state="m"/>
    <connection from="-13339874" to="13339874" fromLane="0" toLane="0" via=":1837309506_2_0" dir="t" state="m"/>
    <connection from="-13450866" to="405545863" fromLane="0" toLane="0" via=":123382692_3_0" dir="r" state="m"/>
    <connection from="-13450866" to="-405545875" fromLane="0" toLane="0" via=":123382692_4_0" dir="l" state="m"/>
    <connection from="-13450866" to="13450866" fromLane="0" toLane="0" via=":123382692_5_0" dir="t" state="m"/>
    <connection from="-13465345#0" to="405545885" fromLane="0" toLane="0" via=":123382690_3_0" dir="r" state="m"/>
    <connection from="-13465345#0" to="-405545872" fromLane="0" toLane="0" via=":123382690_4_0" dir="l" state="m"/>
    <connection from="-13465345#0" to="13465345#0" fromLane="0" toLane="0" via=":123382690_5_0" dir="t" state="m"/>
    <connection from="-13465345#1" to="13465349" fromLane="0" toLane="0" via=":123757727_3_0" dir="r" state="m"/>
    <connection from="-13465345#1" to="-13465345#0" fromLane="0" toLane="0" via=":123757727_4_0" dir="l" state="m"/>
    <connection from="-13465345#1" to="13465345#1" fromLane="0" toLane="0" via=":123757727_5_0" dir="t" state="m"/>
    <connection from="-13465349" to="-13465345#0" fromLane="0" toLane="0" via=":123757727_0_0" dir="s" state="M"/>
    <connection from="-13465349" to="13465345#1" fromLane="0" toLane="0" via=":123757727_1_0" dir="l" state="m"/>
    <connection from="-13465349" to="13465349" fromLane="0" toLane="0" via=":123757727_2_0" dir="t" state="m"/>
    <connection from="-16906285" to="-172887971" fromLane="0" toLane="0" via=":1686591002_2_0" dir="s" state="M"/>
    <connection from="-16906285" to="16906285" fromLane="0" toLane="0" via=":1686591002_3_0" dir="t" state="m"/>
    <connection from="-172887971" to="405545916#0" fromLane="0" toLane="0" via=":25583608_4_0" dir="r" state="M"/>
    <connection from="-172887971" to="405545916#0" fromLane="0" toLane="1" via=":25583608_5_0" dir="r" state="M"/>
    <connection from="-172887971" to="185735872" fromLane="0" toLane="0" via=":25583608_6_0" dir="l" state="m"/>
    <connection from="-172887971" to="185735872" fromLane="0" toLane="1" via=":25583608_7_0" dir="l" state="m"/>
    <connection from="-172887971" to="172887971" fromLane="0" toLane="0" via=":25583608_8_0" dir="t" state="m"/>
    <connection from="-172887972#0" to="172887972#0" fromLane="0" toLane="0" via=":1837309745_0_0" dir="t" state="M"/>
    <connection from="-172887972#1" to="-172887972#0" fromLane="0" toLane="0" via=":1837309580_0_0" dir="s" state="m"/>
    <connection from="-172887972#1" to="-13339874" fromLane="0" toLane="0" via=":1837309580_1_0" dir="l" state="m"/>
    <connection from="-172887972#1" to="172887972#1" fromLane="0" toLane="0" via=":1837309580_2_0" dir="t" state="m"/>
    <connection from="-172887972#2" to="590328541" fromLane="0" toLane="0" via=":176887337_6_0" dir="r" state="M"/>
    <connection from="-172887972#2" to="-172887972#1" fromLane="0" toLane="0" via=":176887337_7_0" dir="l" state="M"/>
    <connection from="-172887972#2" to="172887972#2" fromLane="0" toLane="0" via=":176887337_8_0" dir="t" state="m"/>
    <connection from="-172887972#3" to="-172887972#2" fromLane="0" toLane="0" via=":1837309506_6_0" dir="s" state="M"/>
    <connection from="-172887972#3" to="13339874" fromLane="0" toLane="0" via=":1837309506_7_0" dir="l" state="m"/>
    <connection from="-172887972#3" to="172887972#3" fromLane="0" toLane="0" via=":1837309506_8_0" dir="t" state="m"/>
    <connection from="-172887972#4" to="-172887972#3" fromLane="0" toLane="0" via=":6939003701_3_0" dir="s" state="M"/>
    <connection from="-172887972#4" to="741201467" fromLane="0" toLane="0" via=":6939003701_4_0" dir="l" state="m"/>
    <connection from="-172887972#4" to="172887972#4" fromLane="0" toLane="0" via=":6939003701_5_0" dir="t" state="m"/>
    <connection from="-172887972#5" to="-172887972#4" fromLane="0" toLane="0" via=":373561963_3_0" dir="s" state="M"/>
    <connection from="-172887972#5" to="717048165#0" fromLane="0" toLane="0" via=":373561963_4_0" dir="l" state="m"/>
    <connection from="-172887972#5" to="172887972#5" fromLane="0" toLane="0" via=":373561963_5_0" dir="t" state="m"/>
    <connection from="-172887972#6" to="-172887972#5" fromLane="0" toLane="0" via=":6734567643_3_0" dir="s" state="M"/>
    <connection from="-172887972#6" to="717048167" fromLane="0" toLane="0" via=":6734567643_4_0" dir="l" state="m"/>
    <connection from="-172887972#6" to="172887972#6" fromLane="0" toLane="0" via=":6734567643_5_0" dir="t" state="m"/>
    <connection from="-172887972#7" to="-172887972#6" fromLane="0" toLane="0" via=":25583610_3_0" dir="s" state="M"/>
    <connection from="-172887972#7" to="4263494" fromLane="0" toLane="0" via=":25583610_4_0" dir="l" state="m"/>
    <connection from="-172887972#7" to="172887972#7" fromLane="0" toLane="0" via=":25583610_5_0" dir="t" state="m"/>
    <connection from="-173365377" to="-185735920" fromLane="0" toLane="0" via=":176888378_0_0" dir="s" state="M"/>
    <connection from="-173365377" to="-185735920" fromLane="1" toLane="1" via=":176888378_0_1" dir="s" state="M"/>
    <connection from="-173365377" to="173365377" fromLane="1" toLane="2" via=":176888378_2_0" dir="t" state="m"/>
    <connection from="-173381921" to="-405551582" fromLane="0" toLane="0" via=":176888372_0_0" dir="s" state="M"/>
    <connection from="-173381921" to="-405551582" fromLane="1" toLane="1" via=":176888372_0_1" dir="s" state="M"/>
    <connection from="-173381921" to="173381921" fromLane="1" toLane="1" via=":176888372_2_0" dir="t" state="m"/>
    <connection from="-185735864#0" to="-405551584" fromLane="0" toLane="0" via=":16218731_0_0" tl="16218731" linkIndex="0" dir="r" state="o"/>
    <connection from="-185735864#0" to="-405545921#1" fromLane="0" toLane="0" via=":16218731_1_0" tl="16218731" linkIndex="1" dir="s" state="o"/>
    <connection from="-185735864#0" to="185735864#0" fromLane="1" toLane="1" via=":16218731_2_0" tl="16218731" linkIndex="2" dir="t" state="o"/>
    <connection from="-185735864#1" to="-185735864#0" fromLane="0" toLane="0" via=":6871539244_0_0" dir="s" state="M"/>
    <connection from="-185735864#1" to="-185735864#0" fromLane="1" toLane="1" via=":6871539244_0_1" dir="s" state="M"/>
    <connection from="-185735864#1" to="185735864#1" fromLane="1" toLane="1" via=":6871539244_2_0" dir="t" state="m"/>
    <connection from="-185735872" to="172887971" fromLane="0" toLane="0" via=":25583608_0_0" dir="r" state="M"/>
    <connection from="-185735872" to="405545916#0" fromLane="0" toLane="2" via=":25583608_1_0" dir="s" state="M"/>
    <connection from="-185735872" to="405545916#0" fromLane="0" toLane="3" via=":25583608_1_1" dir="s" state="M"/>
    <connection from="-185735872" to="185735872" fromLane="0" toLane="1" via=":25583608_3_0" dir="t" state="m"/>
    <connection from="-185735920" to="-47449750#2" fromLane="0" toLane="0" via=":25583704_5_0" tl="25583704" linkIndex="5" dir="s" state="o"/>
    <connection from="-185735920" to="5214242#0" fromLane="1" toLane="1" via=":25583704_6_0" tl="25583704" linkIndex="6" dir="l" state="o"/>
    <connection from="-185735920" to="185735920" fromLane="1" toLane="2" via=":25583704_7_0" tl="25583704" linkIndex="7" dir="t" state="o"/>
    <connection from="-405545858" to="-405545914" fromLane="0" toLane="0" via=":1842086571_0_0" dir="s" state="M"/>
    <connection from="-405545858" to="-733670650" fromLane="1" toLane="0" via=":1842086571_1_0" dir="l" state="m"/>
    <connection from="-405545858" to="405545858" fromLane="1" toLane="1" via=":1842086571_2_0" dir="t" state="m"/>
    <connection from="-405545863" to="-405545875" fromLane="0" toLane="0" via=":123382692_0_0" dir="s" state="M"/>
    <connection from="-405545863" to="13450866" fromLane="1" toLane="0" via=":123382692_1_0" dir="l" state="m"/>
    <connection from="-405545863" to="405545863" fromLane="1" toLane="1" via=":123382692_2_0" dir="t" state="m"/>
    <connection from="-405545872" to="-405545881" fromLane="0" toLane="0" via=":4077282623_0_0" dir="s" state="M"/>
    <connection from="-405545872" to="-405545881" fromLane="0" toLane="1" via=":4077282623_0_1" dir="s" state="M"/>
    <connection from="-405545872" to="405545872" fromLane="0" toLane="0" via=":4077282623_2_0" dir="t" state="m"/>
    <connection from="-405545873" to="-405545863" fromLane="0" toLane="0" via=":4077282622_0_0" dir="s" state="M"/>
    <connection from="-405545873" to="-405545863" fromLane="0" toLane="1" via=":4077282622_0_1" dir="s" state="M"/>
    <connection from="-405545873" to="405545873" fromLane="0" toLane="1" via=":4077282622_2_0" dir="t" state="m"/>
    <connection from="-405545875" to="-405545891" fromLane="0" toLane="0" via=":4077282621_0_0" dir="s" state="M"/>
    <connection from="-405545875" to="-405545891" fromLane="0" toLane="1" via=":4077282621_0_1" dir="s" state="M"/>
    <connection from="-405545875" to="405545875" fromLane="0" toLane="1" via=":4077282621_2_0" dir="t" state="m"/>
    <connection from="-405545876" to="-405545887" fromLane="0" toLane="0" via=":123382688_0_0" dir="s" state="M"/>
    <connection from="-405545876" to="-13465349" fromLane="1" toLane="0" via=":123382688_1_0" dir="l" state="m"/>
    <connection from="-405545876" to="405545876" fromLane="1" toLane="1" via=":123382688_2_0" dir="t" state="m"/>
    <connection from="-405545880" to="-405545873" fromLane="0" toLane="0" via=":1963997432_0_0" dir="s" state="M"/>
    <connection from="-405545880" to="405545880" fromLane="0" toLane="0" via=":1963997432_1_0" dir="t" state="m"/>
    <connection from="-405545881" to="-405545880" fromLane="0" toLane="0" via=":122695898_0_0" dir="s" state="M"/>
    <connection from="-405545881" to="13299636" fromLane="1" toLane="0" via=":122695898_1_0" dir="l" state="m"/>
    <connection from="-405545881" to="405545881" fromLane="1" toLane="1" via=":122695898_2_0" dir="t" state="m"/>
    <connection from="-405545883" to="-185735864#1" fromLane="0" toLane="0" via=":632005417_0_0" dir="s" state="M"/>
    <connection from="-405545883" to="-185735864#1" fromLane="0" toLane="1" via=":632005417_0_1" dir="s" state="M"/>
    <connection from="-405545883" to="405545883" fromLane="0" toLane="0" via=":632005417_2_0" dir="t" state="m"/>
    <connection from="-405545885" to="-405545872" fromLane="0" toLane="0" via=":123382690_0_0" dir="s" state="M"/>
    <connection from="-405545885" to="13465345#0" fromLane="1" toLane="0" via=":123382690_1_0" dir="l" state="m"/>
    <connection from="-405545885" to="405545885" fromLane="1" toLane="1" via=":123382690_2_0" dir="t" state="m"/>
    <connection from="-405545887" to="-405545885" fromLane="0" toLane="0" via=":4077282624_0_0" dir="s" state="M"/>
    <connection from="-405545887" to="-405545885" fromLane="0" toLane="1" via=":4077282624_0_1" dir="s" state="M"/>
    <connection from="-405545887" to="405545887" fromLane="0" toLane="0" via=":4077282624_2_0" dir="t" state="m"/>
    <connection from="-405545891" to="-185735872" fromLane="0" toLane="0" via=":122684743_0_0" tl="122684743" linkIndex="0" dir="s" state="o"/>
    <connection from="-405545891" to="405551543" fromLane="1" toLane="0" via=":122684743_1_0" tl="122684743" linkIndex="1" dir="l" state="o"/>
    <connection from="-405545891" to="405545891" fromLane="1" toLane="1" via=":122684743_2_0" tl="122684743" linkIndex="2" dir="t" state="o"/>
    <connection from="-405545914" to="-405545876" fromLane="0" toLane="0" via=":4077282625_0_0" dir="s" state="M"/>
    <connection from="-405545914" to="-405545876" fromLane="0" toLane="1" via=":4077282625_0_1" dir="s" state="M"/>
    <connection from="-405545914" to="405545914" fromLane="0" toLane="0" via=":4077282625_2_0" dir="t" state="m"/>
    <connection from="-405545921#0" to="-405545858" fromLane="0" toLane="0" via=":1833689906_0_0" dir="s" state="M"/>
    <connection from="-405545921#0" to="-405545858" fromLane="0" toLane="1" via=":1833689906_0_1" dir="s" state="M"/>
    <connection from="-405545921#0" to="405545921#0" fromLane="0" toLane="0" via=":1833689906_2_0" dir="t" state="m"/>
    <connection from="-405545921#1" to="-405545921#0" fromLane="0" toLane="0" via=":6871539247_0_0" dir="s" state="M"/>
    <connection from="-405545921#1" to="405545921#1" fromLane="0" toLane="0" via=":6871539247_1_0" dir="t" state="m"/>
    <connection from="-405551543" to="405545891" fromLane="0" toLane="0" via=":122684743_3_0" tl="122684743" linkIndex="3" dir="r" state="o"/>
    <connection from="-405551543" to="-185735872" fromLane="0" toLane="0" via=":122684743_4_0" tl="122684743" linkIndex="4" dir="l" state="o"/>
    <connection from="-405551543" to="405551543" fromLane="0" toLane="0" via=":122684743_5_0" tl="122684743" linkIndex="5" dir="t" state="o"/>
    <connection from="-405551574" to="405551574" fromLane="1" toLane="1" via=":300944210_0_0" dir="t" state="M"/>
    <connection from="-405551582" to="-405551583" fromLane="0" toLane="0" via=":4077324073_0_0" dir="s" state="M"/>
    <connection from="-405551582" to="-405551583" fromLane="1" toLane="1" via=":4077324073_0_1" dir="s" state="M"/>
    <connection from="-405551582" to="405551582" fromLane="1" toLane="2" via=":4077324073_2_0" dir="t" state="m"/>
    <connection from="-405551583" to="-173365377" fromLane="0" toLane="0" via=":4077324075_0_0" dir="s" state="M"/>
    <connection from="-405551583" to="-173365377" fromLane="1" toLane="1" via=":4077324075_0_1" dir="s" state="M"/>
    <connection from="-405551583" to="405551583" fromLane="1" toLane="1" via=":4077324075_2_0" dir="t" state="m"/>
    <connection from="-405551584" to="-406492896" fromLane="0" toLane="0" via=":4077324072_0_0" dir="s" state="M"/>
    <connection from="-405551584" to="-406492896" fromLane="0" toLane="1" via=":4077324072_0_1" dir="s" state="M"/>
    <connection from="-405551584" to="405551584" fromLane="0" toLane="1" via=":4077324072_2_0" dir="t" state="m"/>
    <connection from="-405551585" to="-4075756" fromLane="0" toLane="0" via=":300944203_0_0" dir="r" state="M"/>
    <connection from="-405551585" to="-405551574" fromLane="0" toLane="0" via=":300944203_1_0" dir="s" state="M"/>
    <connection from="-405551585" to="-405551574" fromLane="1" toLane="1" via=":300944203_1_1" dir="s" state="M"/>
    <connection from="-405551585" to="405551585" fromLane="1" toLane="1" via=":300944203_3_0" dir="t" state="m"/>
    <connection from="-405551586" to="-47430334" fromLane="0" toLane="0" via=":300943712_0_0" dir="s" state="M"/>
    <connection from="-405551586" to="-47430334" fromLane="1" toLane="1" via=":300943712_0_1" dir="s" state="M"/>
    <connection from="-405551586" to="27414284" fromLane="1" toLane="0" via=":300943712_2_0" dir="l" state="m"/>
    <connection from="-405551586" to="405551586" fromLane="1" toLane="1" via=":300943712_3_0" dir="t" state="m"/>
    <connection from="-406492896" to="299391172#0" fromLane="0" toLane="0" via=":176888410_0_0" tl="176888410" linkIndex="0" dir="r" state="o"/>
    <connection from="-406492896" to="-173381921" fromLane="0" toLane="0" via=":176888410_1_0" tl="176888410" linkIndex="1" dir="s" state="o"/>
    <connection from="-406492896" to="-173381921" fromLane="1" toLane="1" via=":176888410_1_1" tl="176888410" linkIndex="2" dir="s" state="o"/>
    <connection from="-406492896" to="406492896" fromLane="1" toLane="1" via=":176888410_3_0" tl="176888410" linkIndex="3" dir="t" state="o"/>
    <connection from="-4075756" to="4075756" fromLane="0" toLane="0" via=":1837309537_0_0" dir="t" state="M"/>
    <connection from="-410713666#0" to="-405551586" fromLane="0" toLane="0" via=":300943297_0_0" dir="s" state="m"/>
    <connection from="-410713666#0" to="410713666#0" fromLane="0" toLane="0" via=":300943297_1_0" dir="t" state="m"/>
    <connection from="-410713666#1" to="-410713666#0" fromLane="0" toLane="0" via=":1674227127_0_0" dir="s" state="M"/>
    <connection from="-410713666#1" to="410713666#1" fromLane="0" toLane="0" via=":1674227127_1_0" dir="t" state="m"/>
    <connection from="-410713666#2" to="-410713666#1" fromLane="0" toLane="0" via=":1674227135_0_0" dir="s" state="M"/>
    <connection from="-410713666#2" to="410713666#2" fromLane="0" toLane="0" via=":1674227135_1_0" dir="t" state="m"/>
    <connection from="-4263494" to="172887972#7" fromLane="0" toLane="0" via=":25583610_6_0" dir="r" state="m"/>
    <connection from="-4263494" to="-172887972#6" fromLane="0" toLane="0" via=":25583610_7_0" dir="l" state="m"/>
    <connection from="-4263494" to="4263494" fromLane="0" toLane="0" via=":25583610_8_0" dir="t" state="m"/>
    <connection from="-43070196#0" to="43070196#0" fromLane="0" toLane="0" via=":17588983_0_0" dir="t" state="M"/>
    <connection from="-43070196#1" to="-43070196#0" fromLane="0" toLane="0" via=":122919934_6_0" dir="s" state="M"/>
    <connection from="-43070196#1" to="-13338010" fromLane="0" toLane="0" via=":122919934_7_0" dir="l" state="m"/>
    <connection from="-43070196#1" to="43070196#1" fromLane="0" toLane="0" via=":122919934_8_0" dir="t" state="m"/>
    <connection from="-464176091" to="464176091" fromLane="0" toLane="0" via=":4593189521_0_0" dir="t" state="M"/>
    <connection from="-47430334" to="-405551585" fromLane="0" toLane="0" via=":4077324074_0_0" dir="s" state="M"/>
    <connection from="-47430334" to="-405551585" fromLane="1" toLane="1" via=":4077324074_0_1" dir="s" state="M"/>
    <connection from="-47430334" to="47430334" fromLane="1" toLane="1" via=":4077324074_2_0" dir="t" state="m"/>
    <connection from="-47449750#0" to="47449750#0" fromLane="0" toLane="0" via=":1841976571_0_0" dir="t" state="M"/>
    <connection from="-47449750#1" to="-47449750#0" fromLane="0" toLane="0" via=":122546682_0_0" dir="s" state="M"/>
    <connection from="-47449750#1" to="13277551#0" fromLane="0" toLane="0" via=":122546682_1_0" dir="l" state="m"/>
    <connection from="-47449750#1" to="47449750#1" fromLane="0" toLane="0" via=":122546682_2_0" dir="t" state="m"/>
    <connection from="-47449750#2" to="-47449750#1" fromLane="0" toLane="0" via=":6871836465_0_0" dir="s" state="M"/>
    <connection from="-47449750#2" to="47449750#2" fromLane="0" toLane="0" via=":6871836465_1_0" dir="t" state="m"/>
    <connection from="-590328541" to="-172887972#1" fromLane="0" toLane="0" via=":176887337_3_0" dir="s" state="m"/>
    <connection from="-590328541" to="172887972#2" fromLane="0" toLane="0" via=":176887337_4_0" dir="l" state="m"/>
    <connection from="-590328541" to="590328541" fromLane="0" toLane="0" via=":176887337_5_0" dir="t" state="m"/>
    <connection from="-595674991" to="595674995#1" fromLane="0" toLane="0" via=":5676746466_6_0" dir="r" state="="/>
    <connection from="-595674991" to="-595674995#0" fromLane="0" toLane="0" via=":5676746466_7_0" dir="l" state="="/>
    <connection from="-595674991" to="595674991" fromLane="0" toLane="0" via=":5676746466_8_0" dir="t" state="="/>
    <connection from="-595674993" to="595674993" fromLane="0" toLane="0" via=":5676746254_0_0" dir="t" state="M"/>
    <connection from="-595674994" to="595674994" fromLane="0" toLane="0" via=":5676746310_0_0" dir="t" state="M"/>
    <connection from="-595674995#0" to="595674995#0" fromLane="0" toLane="0" via=":5676746311_0_0" dir="t" state="M"/>
    <connection from="-595674995#1" to="-595674995#0" fromLane="0" toLane="0" via=":5676746466_3_0" dir="s" state="="/>
    <connection from="-595674995#1" to="595674991" fromLane="0" toLane="0" via=":5676746466_4_0" dir="l" state="="/>
    <connection from="-595674995#1" to="595674995#1" fromLane="0" toLane="0" via=":5676746466_5_0" dir="t" state="="/>
    <connection from="-595674995#2" to="-595674995#1" fromLane="0" toLane="0" via=":5676746666_3_0" dir="s" state="="/>
    <connection from="-595674995#2" to="-595674997" fromLane="0" toLane="0" via=":5676746666_4_0" dir="s" state="="/>
    <connection from="-595674995#2" to="595674995#2" fromLane="0" toLane="0" via=":5676746666_5_0" dir="t" state="="/>
    <connection from="-595674997" to="595674997" fromLane="0" toLane="0" via=":5676746468_0_0" dir="t" state="M"/>
    <connection from="-690717635" to="-4263494" fromLane="0" toLane="0" via=":300940491_0_0" dir="s" state="M"/>
    <connection from="-690717635" to="690717635" fromLane="0" toLane="0" via=":300940491_1_0" dir="t" state="m"/>
    <connection from="-715690956" to="13338010" fromLane="0" toLane="0" via=":122919932_0_0" dir="s" state="M"/>
    <connection from="-715690956" to="715690956" fromLane="0" toLane="0" via=":122919932_1_0" dir="t" state="m"/>
    <connection from="-716689195#0" to="716689195#0" fromLane="0" toLane="0" via=":6731830143_0_0" dir="t" state="M"/>
    <connection from="-716689195#1" to="-716689195#0" fromLane="0" toLane="0" via=":6731830145_0_0" dir="s" state="="/>
    <connection from="-716689195#1" to="716689196" fromLane="0" toLane="0" via=":6731830145_1_0" dir="l" state="="/>
    <connection from="-716689195#1" to="716689195#1" fromLane="0" toLane="0" via=":6731830145_2_0" dir="t" state="="/>
    <connection from="-716689196" to="716689195#1" fromLane="0" toLane="0" via=":6731830145_3_0" dir="r" state="="/>
    <connection from="-716689196" to="-716689195#0" fromLane="0" toLane="0" via=":6731830145_4_0" dir="l" state="="/>
    <connection from="-716689196" to="716689196" fromLane="0" toLane="0" via=":6731830145_5_0" dir="t" state="="/>
    <connection from="-717048165#0" to="172887972#5" fromLane="0" toLane="0" via=":373561963_6_0" dir="r" state="m"/>
    <connection from="-717048165#0" to="-172887972#4" fromLane="0" toLane="0" via=":373561963_7_0" dir="l" state="m"/>
    <connection from="-717048165#0" to="717048165#0" fromLane="0" toLane="0" via=":373561963_8_0" dir="t" state="m"/>
    <connection from="-717048165#1" to="717048166" fromLane="0" toLane="0" via=":6734567641_6_0" dir="r" state="="/>
    <connection from="-717048165#1" to="-717048165#0" fromLane="0" toLane="0" via=":6734567641_7_0" dir="s" state="="/>
    <connection from="-717048165#1" to="717048165#1" fromLane="0" toLane="0" via=":6734567641_8_0" dir="t" state="="/>
    <connection from="-717048166" to="-717048165#0" fromLane="0" toLane="0" via=":6734567641_3_0" dir="r" state="="/>
    <connection from="-717048166" to="717048165#1" fromLane="0" toLane="0" via=":6734567641_4_0" dir="l" state="="/>
    <connection from="-717048166" to="717048166" fromLane="0" toLane="0" via=":6734567641_5_0" dir="t" state="="/>
    <connection from="-717048167" to="172887972#6" fromLane="0" toLane="0" via=":6734567643_6_0" dir="r" state="m"/>
    <connection from="-717048167" to="-172887972#5" fromLane="0" toLane="0" via=":6734567643_7_0" dir="l" state="m"/>
    <connection from="-717048167" to="717048167" fromLane="0" toLane="0" via=":6734567643_8_0" dir="t" state="m"/>
    <connection from="-723816908#0" to="-13277551#0" fromLane="0" toLane="0" via=":6788600554_3_0" dir="r" state="m"/>
    <connection from="-723816908#0" to="13277551#1" fromLane="0" toLane="0" via=":6788600554_4_0" dir="l" state="m"/>
    <connection from="-723816908#0" to="723816908#0" fromLane="0" toLane="0" via=":6788600554_5_0" dir="t" state="m"/>
    <connection from="-723816908#1" to="-723816908#2" fromLane="0" toLane="0" via=":6788600558_6_0" dir="r" state="="/>
    <connection from="-723816908#1" to="-723816908#0" fromLane="0" toLane="0" via=":6788600558_7_0" dir="s" state="="/>
    <connection from="-723816908#1" to="723816908#1" fromLane="0" toLane="0" via=":6788600558_8_0" dir="t" state="="/>
    <connection from="-723816908#2" to="-723816908#1" fromLane="0" toLane="0" via=":6788600556_0_0" dir="r" state="M"/>
    <connection from="-723816908#2" to="723816908#2" fromLane="0" toLane="0" via=":6788600556_1_0" dir="t" state="m"/>
    <connection from="-733670650" to="-43070196#1" fromLane="0" toLane="0" via=":6871539241_2_0" dir="s" state="M"/>
    <connection from="-733670650" to="733670650" fromLane="0" toLane="0" via=":6871539241_3_0" dir="t" state="m"/>
    <connection from="-741201467" to="172887972#4" fromLane="0" toLane="0" via=":6939003701_6_0" dir="r" state="m"/>
    <connection from="-741201467" to="-172887972#3" fromLane="0" toLane="0" via=":6939003701_7_0" dir="l" state="m"/>
    <connection from="-741201467" to="741201467" fromLane="0" toLane="0" via=":6939003701_8_0" dir="t" state="m"/>
    <connection from="119257908#0" to="119257908#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":300944436_0_0" dir="s" state="M"/>
    <connection from="119257908#0" to="119257908#1-AddedOnRampEdge" fromLane="1" toLane="2" via=":300944436_0_1" dir="s" state="M"/>
    <connection from="119257908#0" to="119257908#1-AddedOnRampEdge" fromLane="2" toLane="3" via=":300944436_0_2" dir="s" state="M"/>
    <connection from="119257908#0" to="119257908#1-AddedOnRampEdge" fromLane="3" toLane="4" via=":300944436_0_3" dir="s" state="M"/>
    <connection from="119257908#0" to="119257908#1-AddedOnRampEdge" fromLane="4" toLane="5" via=":300944436_0_4" dir="s" state="M"/>
    <connection from="119257908#1" to="119257908#1-AddedOffRampEdge" fromLane="0" toLane="0" via=":119257908#1-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="119257908#1" to="119257908#1-AddedOffRampEdge" fromLane="0" toLane="1" via=":119257908#1-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="119257908#1" to="119257908#1-AddedOffRampEdge" fromLane="1" toLane="2" via=":119257908#1-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="119257908#1" to="119257908#1-AddedOffRampEdge" fromLane="2" toLane="3" via=":119257908#1-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="119257908#1" to="119257908#1-AddedOffRampEdge" fromLane="3" toLane="4" via=":119257908#1-AddedOffRampNode_0_4" dir="s" state="M"/>
    <connection from="119257908#1" to="119257908#1-AddedOffRampEdge" fromLane="4" toLane="5" via=":119257908#1-AddedOffRampNode_0_5" dir="s" state="M"/>
    <connection from="119257908#1-AddedOffRampEdge" to="173381935" fromLane="0" toLane="0" via=":1686591010_0_0" dir="s" state="M"/>
    <connection from="119257908#1-AddedOffRampEdge" to="119257908#2" fromLane="1" toLane="0" via=":1686591010_1_0" dir="s" state="M"/>
    <connection from="119257908#1-AddedOffRampEdge" to="119257908#2" fromLane="2" toLane="1" via=":1686591010_1_1" dir="s" state="M"/>
    <connection from="119257908#1-AddedOffRampEdge" to="119257908#2" fromLane="3" toLane="2" via=":1686591010_1_2" dir="s" state="M"/>
    <connection from="119257908#1-AddedOffRampEdge" to="119257908#2" fromLane="4" toLane="3" via=":1686591010_1_3" dir="s" state="M"/>
    <connection from="119257908#1-AddedOffRampEdge" to="119257908#2" fromLane="5" toLane="4" via=":1686591010_1_4" dir="s" state="M"/>
    <connection from="119257908#1-AddedOnRampEdge" to="119257908#1" fromLane="0" toLane="0" via=":119257908#1-AddedOnRampNode_0_0" dir="s" state="m"/>
    <connection from="119257908#1-AddedOnRampEdge" to="119257908#1" fromLane="1" toLane="0" via=":119257908#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="119257908#1-AddedOnRampEdge" to="119257908#1" fromLane="2" toLane="1" via=":119257908#1-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="119257908#1-AddedOnRampEdge" to="119257908#1" fromLane="3" toLane="2" via=":119257908#1-AddedOnRampNode_0_3" dir="s" state="M"/>
    <connection from="119257908#1-AddedOnRampEdge" to="119257908#1" fromLane="4" toLane="3" via=":119257908#1-AddedOnRampNode_0_4" dir="s" state="M"/>
    <connection from="119257908#1-AddedOnRampEdge" to="119257908#1" fromLane="5" toLane="4" via=":119257908#1-AddedOnRampNode_0_5" dir="s" state="M"/>
    <connection from="119257908#2" to="119257908#3" fromLane="0" toLane="1" via=":1842086610_1_0" dir="s" state="M"/>
    <connection from="119257908#2" to="119257908#3" fromLane="1" toLane="2" via=":1842086610_1_1" dir="s" state="M"/>
    <connection from="119257908#2" to="119257908#3" fromLane="2" toLane="3" via=":1842086610_1_2" dir="s" state="M"/>
    <connection from="119257908#2" to="119257908#3" fromLane="3" toLane="4" via=":1842086610_1_3" dir="s" state="M"/>
    <connection from="119257908#2" to="119257908#3" fromLane="4" toLane="5" via=":1842086610_1_4" dir="s" state="M"/>
    <connection from="119257914" to="119257908#0" fromLane="0" toLane="0" via=":300944379_0_0" dir="s" state="M"/>
    <connection from="119257914" to="119257908#0" fromLane="1" toLane="1" via=":300944379_0_1" dir="s" state="M"/>
    <connection from="119257914" to="119257908#0" fromLane="2" toLane="2" via=":300944379_0_2" dir="s" state="M"/>
    <connection from="119257914" to="119257908#0" fromLane="3" toLane="3" via=":300944379_0_3" dir="s" state="M"/>
    <connection from="119257914" to="119257908#0" fromLane="4" toLane="4" via=":300944379_0_4" dir="s" state="M"/>
    <connection from="13277551#0" to="13277551#1" fromLane="0" toLane="0" via=":6788600554_0_0" dir="s" state="M"/>
    <connection from="13277551#0" to="723816908#0" fromLane="0" toLane="0" via=":6788600554_1_0" dir="l" state="m"/>
    <connection from="13277551#0" to="-13277551#0" fromLane="0" toLane="0" via=":6788600554_2_0" dir="t" state="m"/>
    <connection from="13277551#1" to="-464176091" fromLane="0" toLane="0" via=":2817031966_0_0" dir="s" state="M"/>
    <connection from="13277551#1" to="-13277551#1" fromLane="0" toLane="0" via=":2817031966_1_0" dir="t" state="m"/>
    <connection from="13299636" to="-13299636" fromLane="0" toLane="0" via=":1842086439_0_0" dir="t" state="M"/>
    <connection from="13338010" to="43070196#1" fromLane="0" toLane="0" via=":122919934_0_0" dir="r" state="m"/>
    <connection from="13338010" to="-43070196#0" fromLane="0" toLane="0" via=":122919934_1_0" dir="l" state="m"/>
    <connection from="13338010" to="-13338010" fromLane="0" toLane="0" via=":122919934_2_0" dir="t" state="m"/>
    <connection from="13339874" to="172887972#1" fromLane="0" toLane="0" via=":1837309580_3_0" dir="r" state="M"/>
    <connection from="13339874" to="-172887972#0" fromLane="0" toLane="0" via=":1837309580_4_0" dir="s" state="M"/>
    <connection from="13339874" to="-13339874" fromLane="0" toLane="0" via=":1837309580_5_0" dir="t" state="m"/>
    <connection from="13450866" to="-13450866" fromLane="0" toLane="0" via=":1842086442_0_0" dir="t" state="M"/>
    <connection from="13465345#0" to="13465345#1" fromLane="0" toLane="0" via=":123757727_6_0" dir="r" state="M"/>
    <connection from="13465345#0" to="13465349" fromLane="0" toLane="0" via=":123757727_7_0" dir="s" state="M"/>
    <connection from="13465345#0" to="-13465345#0" fromLane="0" toLane="0" via=":123757727_8_0" dir="t" state="m"/>
    <connection from="13465345#1" to="-13465345#1" fromLane="0" toLane="0" via=":1842086536_0_0" dir="t" state="M"/>
    <connection from="13465349" to="405545876" fromLane="0" toLane="0" via=":123382688_3_0" dir="r" state="m"/>
    <connection from="13465349" to="-405545887" fromLane="0" toLane="0" via=":123382688_4_0" dir="l" state="m"/>
    <connection from="13465349" to="-13465349" fromLane="0" toLane="0" via=":123382688_5_0" dir="t" state="m"/>
    <connection from="156415534" to="27414345" fromLane="0" toLane="0" via=":15336477_0_0" tl="15336477" linkIndex="0" dir="l" state="o"/>
    <connection from="16906285" to="-172887972#7" fromLane="0" toLane="0" via=":1686591015_0_0" dir="s" state="M"/>
    <connection from="16906285" to="-16906285" fromLane="0" toLane="0" via=":1686591015_1_0" dir="t" state="m"/>
    <connection from="172887971" to="16906285" fromLane="0" toLane="0" via=":1686591002_0_0" dir="s" state="M"/>
    <connection from="172887971" to="-172887971" fromLane="0" toLane="0" via=":1686591002_1_0" dir="t" state="m"/>
    <connection from="172887972#0" to="-13339874" fromLane="0" toLane="0" via=":1837309580_6_0" dir="s" state="M"/>
    <connection from="172887972#0" to="172887972#1" fromLane="0" toLane="0" via=":1837309580_7_0" dir="s" state="m"/>
    <connection from="172887972#0" to="-172887972#0" fromLane="0" toLane="0" via=":1837309580_8_0" dir="t" state="m"/>
    <connection from="172887972#1" to="172887972#2" fromLane="0" toLane="0" via=":176887337_0_0" dir="r" state="M"/>
    <connection from="172887972#1" to="590328541" fromLane="0" toLane="0" via=":176887337_1_0" dir="s" state="m"/>
    <connection from="172887972#1" to="-172887972#1" fromLane="0" toLane="0" via=":176887337_2_0" dir="t" state="m"/>
    <connection from="172887972#2" to="13339874" fromLane="0" toLane="0" via=":1837309506_3_0" dir="r" state="M"/>
    <connection from="172887972#2" to="172887972#3" fromLane="0" toLane="0" via=":1837309506_4_0" dir="s" state="M"/>
    <connection from="172887972#2" to="-172887972#2" fromLane="0" toLane="0" via=":1837309506_5_0" dir="t" state="m"/>
    <connection from="172887972#3" to="741201467" fromLane="0" toLane="0" via=":6939003701_0_0" dir="r" state="M"/>
    <connection from="172887972#3" to="172887972#4" fromLane="0" toLane="0" via=":6939003701_1_0" dir="s" state="M"/>
    <connection from="172887972#3" to="-172887972#3" fromLane="0" toLane="0" via=":6939003701_2_0" dir="t" state="m"/>
    <connection from="172887972#4" to="717048165#0" fromLane="0" toLane="0" via=":373561963_0_0" dir="r" state="M"/>
    <connection from="172887972#4" to="172887972#5" fromLane="0" toLane="0" via=":373561963_1_0" dir="s" state="M"/>
    <connection from="172887972#4" to="-172887972#4" fromLane="0" toLane="0" via=":373561963_2_0" dir="t" state="m"/>
    <connection from="172887972#5" to="717048167" fromLane="0" toLane="0" via=":6734567643_0_0" dir="r" state="M"/>
    <connection from="172887972#5" to="172887972#6" fromLane="0" toLane="0" via=":6734567643_1_0" dir="s" state="M"/>
    <connection from="172887972#5" to="-172887972#5" fromLane="0" toLane="0" via=":6734567643_2_0" dir="t" state="m"/>
    <connection from="172887972#6" to="4263494" fromLane="0" toLane="0" via=":25583610_0_0" dir="r" state="M"/>
    <connection from="172887972#6" to="172887972#7" fromLane="0" toLane="0" via=":25583610_1_0" dir="s" state="M"/>
    <connection from="172887972#6" to="-172887972#6" fromLane="0" toLane="0" via=":25583610_2_0" dir="t" state="m"/>
    <connection from="172887972#7" to="-16906285" fromLane="0" toLane="0" via=":1686591015_2_0" dir="s" state="M"/>
    <connection from="172887972#7" to="-172887972#7" fromLane="0" toLane="0" via=":1686591015_3_0" dir="t" state="m"/>
    <connection from="173365377" to="405551583" fromLane="0" toLane="0" via=":4077324075_3_0" dir="s" state="M"/>
    <connection from="173365377" to="405551583" fromLane="1" toLane="1" via=":4077324075_3_1" dir="s" state="M"/>
    <connection from="173365377" to="-173365377" fromLane="2" toLane="1" via=":4077324075_5_0" dir="t" state="m"/>
    <connection from="173381921" to="406492896" fromLane="0" toLane="0" via=":176888410_7_0" tl="176888410" linkIndex="7" dir="s" state="o"/>
    <connection from="173381921" to="406492896" fromLane="1" toLane="1" via=":176888410_7_1" tl="176888410" linkIndex="8" dir="s" state="o"/>
    <connection from="173381921" to="299391172#0" fromLane="1" toLane="0" via=":176888410_9_0" tl="176888410" linkIndex="9" dir="l" state="o"/>
    <connection from="173381921" to="-173381921" fromLane="1" toLane="1" via=":176888410_10_0" tl="176888410" linkIndex="10" dir="t" state="o"/>
    <connection from="173381935" to="406492897#0" fromLane="0" toLane="0" via=":4085543692_0_0" dir="s" state="M"/>
    <connection from="173381935" to="406492897#0" fromLane="0" toLane="1" via=":4085543692_0_1" dir="s" state="M"/>
    <connection from="185735864#0" to="185735864#1" fromLane="0" toLane="0" via=":6871539244_3_0" dir="s" state="M"/>
    <connection from="185735864#0" to="185735864#1" fromLane="1" toLane="1" via=":6871539244_3_1" dir="s" state="M"/>
    <connection from="185735864#0" to="-185735864#0" fromLane="1" toLane="1" via=":6871539244_5_0" dir="t" state="m"/>
    <connection from="185735864#1" to="405545883" fromLane="0" toLane="0" via=":632005417_3_0" dir="s" state="M"/>
    <connection from="185735864#1" to="-185735864#1" fromLane="1" toLane="1" via=":632005417_4_0" dir="t" state="m"/>
    <connection from="185735872" to="405551543" fromLane="0" toLane="0" via=":122684743_6_0" tl="122684743" linkIndex="6" dir="r" state="o"/>
    <connection from="185735872" to="405545891" fromLane="0" toLane="0" via=":122684743_7_0" tl="122684743" linkIndex="7" dir="s" state="o"/>
    <connection from="185735872" to="405545891" fromLane="1" toLane="1" via=":122684743_7_1" tl="122684743" linkIndex="8" dir="s" state="o"/>
    <connection from="185735872" to="-185735872" fromLane="1" toLane="0" via=":122684743_9_0" tl="122684743" linkIndex="9" dir="t" state="o"/>
    <connection from="185735920" to="173365377" fromLane="0" toLane="0" via=":176888378_3_0" dir="s" state="M"/>
    <connection from="185735920" to="173365377" fromLane="1" toLane="1" via=":176888378_3_1" dir="s" state="M"/>
    <connection from="185735920" to="173365377" fromLane="2" toLane="2" via=":176888378_3_2" dir="s" state="M"/>
    <connection from="185735920" to="-185735920" fromLane="2" toLane="1" via=":176888378_6_0" dir="t" state="m"/>
    <connection from="265895045#0" to="265895045#1" fromLane="0" toLane="0" via=":1674227130_1_0" dir="s" state="="/>
    <connection from="265895045#1" to="265895045#2" fromLane="0" toLane="0" via=":368381320_0_0" dir="s" state="M"/>
    <connection from="265895045#2" to="265895045#1" fromLane="0" toLane="0" via=":1674227130_0_0" dir="t" state="="/>
    <connection from="27414214" to="27414215" fromLane="0" toLane="0" via=":300942905_0_0" dir="s" state="M"/>
    <connection from="27414215" to="27414375" fromLane="0" toLane="0" via=":300944928_0_0" dir="s" state="M"/>
    <connection from="27414215" to="27414375" fromLane="0" toLane="1" via=":300944928_0_1" dir="s" state="M"/>
    <connection from="27414280" to="3185339" fromLane="0" toLane="0" via=":300944075_0_0" dir="s" state="M"/>
    <connection from="27414281#0" to="27414281#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":300944078_0_0" dir="s" state="M"/>
    <connection from="27414281#0" to="27414281#1-AddedOnRampEdge" fromLane="1" toLane="2" via=":300944078_0_1" dir="s" state="M"/>
    <connection from="27414281#0" to="27414281#1-AddedOnRampEdge" fromLane="2" toLane="3" via=":300944078_0_2" dir="s" state="M"/>
    <connection from="27414281#0" to="27414281#1-AddedOnRampEdge" fromLane="3" toLane="4" via=":300944078_0_3" dir="s" state="M"/>
    <connection from="27414281#0" to="27414281#1-AddedOnRampEdge" fromLane="4" toLane="5" via=":300944078_0_4" dir="s" state="M"/>
    <connection from="27414281#1-AddedOnRampEdge" to="27414281#1" fromLane="1" toLane="0" via=":27414281#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="27414281#1-AddedOnRampEdge" to="27414281#1" fromLane="2" toLane="1" via=":27414281#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="27414281#1-AddedOnRampEdge" to="27414281#1" fromLane="3" toLane="2" via=":27414281#1-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="27414281#1-AddedOnRampEdge" to="27414281#1" fromLane="4" toLane="3" via=":27414281#1-AddedOnRampNode_0_3" dir="s" state="M"/>
    <connection from="27414281#1-AddedOnRampEdge" to="27414281#1" fromLane="5" toLane="4" via=":27414281#1-AddedOnRampNode_0_4" dir="s" state="M"/>
    <connection from="27414282" to="27414281#0" fromLane="0" toLane="0" via=":300944028_0_0" dir="s" state="M"/>
    <connection from="27414282" to="27414281#0" fromLane="1" toLane="1" via=":300944028_0_1" dir="s" state="M"/>
    <connection from="27414282" to="27414281#0" fromLane="2" toLane="2" via=":300944028_0_2" dir="s" state="M"/>
    <connection from="27414282" to="27414281#0" fromLane="3" toLane="3" via=":300944028_0_3" dir="s" state="M"/>
    <connection from="27414282" to="27414281#0" fromLane="4" toLane="4" via=":300944028_0_4" dir="s" state="M"/>
    <connection from="27414284" to="27414280" fromLane="0" toLane="0" via=":300944009_0_0" dir="s" state="M"/>
    <connection from="27414342#0" to="27414342#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":300944703_1_0" dir="s" state="M"/>
    <connection from="27414342#1" to="119257908#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":300944436_5_0" dir="s" state="M"/>
    <connection from="27414342#1-AddedOnRampEdge" to="27414342#1" fromLane="1" toLane="0" via=":27414342#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="27414345" to="27414342#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":300944703_0_0" dir="s" state="M"/>
    <connection from="27414375" to="27414376" fromLane="0" toLane="0" via=":300944950_0_0" dir="s" state="M"/>
    <connection from="27414375" to="27414376" fromLane="1" toLane="1" via=":300944950_0_1" dir="s" state="M"/>
    <connection from="27414400" to="156415534" fromLane="0" toLane="0" via=":300945599_0_0" dir="s" state="M"/>
    <connection from="299391172#0" to="299391172#1" fromLane="0" toLane="0" via=":6871836457_0_0" dir="s" state="M"/>
    <connection from="299391172#1" to="119257908#3" fromLane="0" toLane="0" via=":1842086610_0_0" dir="s" state="M"/>
    <connection from="3185339" to="27414281#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":300944078_5_0" dir="s" state="M"/>
    <connection from="405545858" to="405545921#0" fromLane="0" toLane="0" via=":1833689906_3_0" dir="s" state="M"/>
    <connection from="405545858" to="-405545858" fromLane="1" toLane="1" via=":1833689906_4_0" dir="t" state="m"/>
    <connection from="405545863" to="405545873" fromLane="0" toLane="0" via=":4077282622_3_0" dir="s" state="M"/>
    <connection from="405545863" to="405545873" fromLane="1" toLane="1" via=":4077282622_3_1" dir="s" state="M"/>
    <connection from="405545863" to="-405545863" fromLane="1" toLane="1" via=":4077282622_5_0" dir="t" state="m"/>
    <connection from="405545872" to="13465345#0" fromLane="0" toLane="0" via=":123382690_6_0" dir="r" state="M"/>
    <connection from="405545872" to="405545885" fromLane="0" toLane="1" via=":123382690_7_0" dir="s" state="M"/>
    <connection from="405545872" to="-405545872" fromLane="0" toLane="0" via=":123382690_8_0" dir="t" state="m"/>
    <connection from="405545873" to="405545880" fromLane="0" toLane="0" via=":1963997432_2_0" dir="s" state="M"/>
    <connection from="405545873" to="-405545873" fromLane="1" toLane="0" via=":1963997432_3_0" dir="t" state="m"/>
    <connection from="405545875" to="13450866" fromLane="0" toLane="0" via=":123382692_6_0" dir="r" state="M"/>
    <connection from="405545875" to="405545863" fromLane="0" toLane="0" via=":123382692_7_0" dir="s" state="M"/>
    <connection from="405545875" to="405545863" fromLane="1" toLane="1" via=":123382692_7_1" dir="s" state="M"/>
    <connection from="405545875" to="-405545875" fromLane="1" toLane="0" via=":123382692_9_0" dir="t" state="m"/>
    <connection from="405545876" to="405545914" fromLane="0" toLane="0" via=":4077282625_3_0" dir="s" state="M"/>
    <connection from="405545876" to="-405545876" fromLane="1" toLane="1" via=":4077282625_4_0" dir="t" state="m"/>
    <connection from="405545880" to="13299636" fromLane="0" toLane="0" via=":122695898_6_0" dir="r" state="M"/>
    <connection from="405545880" to="405545881" fromLane="0" toLane="1" via=":122695898_7_0" dir="s" state="M"/>
    <connection from="405545880" to="-405545880" fromLane="0" toLane="0" via=":122695898_8_0" dir="t" state="m"/>
    <connection from="405545881" to="405545872" fromLane="0" toLane="0" via=":4077282623_3_0" dir="s" state="M"/>
    <connection from="405545881" to="-405545881" fromLane="1" toLane="1" via=":4077282623_4_0" dir="t" state="m"/>
    <connection from="405545883" to="-405545883" fromLane="0" toLane="0" via=":16218732_0_0" dir="t" state="M"/>
    <connection from="405545885" to="405545887" fromLane="0" toLane="0" via=":4077282624_3_0" dir="s" state="M"/>
    <connection from="405545885" to="-405545885" fromLane="1" toLane="1" via=":4077282624_4_0" dir="t" state="m"/>
    <connection from="405545887" to="-13465349" fromLane="0" toLane="0" via=":123382688_6_0" dir="r" state="M"/>
    <connection from="405545887" to="405545876" fromLane="0" toLane="1" via=":123382688_7_0" dir="s" state="M"/>
    <connection from="405545887" to="-405545887" fromLane="0" toLane="0" via=":123382688_8_0" dir="t" state="m"/>
    <connection from="405545891" to="405545875" fromLane="0" toLane="0" via=":4077282621_3_0" dir="s" state="M"/>
    <connection from="405545891" to="405545875" fromLane="1" toLane="1" via=":4077282621_3_1" dir="s" state="M"/>
    <connection from="405545891" to="-405545891" fromLane="1" toLane="1" via=":4077282621_5_0" dir="t" state="m"/>
    <connection from="405545914" to="-733670650" fromLane="0" toLane="0" via=":1842086571_6_0" dir="r" state="M"/>
    <connection from="405545914" to="405545858" fromLane="0" toLane="1" via=":1842086571_7_0" dir="s" state="M"/>
    <connection from="405545914" to="-405545914" fromLane="0" toLane="0" via=":1842086571_8_0" dir="t" state="m"/>
    <connection from="405545916#0" to="-716689195#1" fromLane="0" toLane="0" via=":6731830152_0_0" dir="r" state="M"/>
    <connection from="405545916#0" to="405545916#1" fromLane="0" toLane="0" via=":6731830152_1_0" dir="s" state="M"/>
    <connection from="405545916#0" to="405545916#1" fromLane="1" toLane="1" via=":6731830152_1_1" dir="s" state="M"/>
    <connection from="405545916#0" to="405545916#1" fromLane="2" toLane="2" via=":6731830152_1_2" dir="s" state="M"/>
    <connection from="405545916#0" to="405545916#1" fromLane="3" toLane="3" via=":6731830152_1_3" dir="s" state="M"/>
    <connection from="405545921#0" to="405545921#1" fromLane="0" toLane="0" via=":6871539247_2_0" dir="s" state="M"/>
    <connection from="405545921#0" to="-405545921#0" fromLane="0" toLane="0" via=":6871539247_3_0" dir="t" state="m"/>
    <connection from="405545921#1" to="185735864#0" fromLane="0" toLane="0" via=":16218731_3_0" tl="16218731" linkIndex="3" dir="s" state="o"/>
    <connection from="405545921#1" to="-405551584" fromLane="0" toLane="0" via=":16218731_4_0" tl="16218731" linkIndex="4" dir="l" state="o"/>
    <connection from="405545921#1" to="-405545921#1" fromLane="0" toLane="0" via=":16218731_5_0" tl="16218731" linkIndex="5" dir="t" state="o"/>
    <connection from="405551543" to="-405551543" fromLane="0" toLane="0" via=":4077324069_0_0" dir="t" state="M"/>
    <connection from="405551574" to="405551585" fromLane="0" toLane="0" via=":300944203_4_0" dir="s" state="M"/>
    <connection from="405551574" to="405551585" fromLane="1" toLane="1" via=":300944203_4_1" dir="s" state="M"/>
    <connection from="405551574" to="-4075756" fromLane="1" toLane="0" via=":300944203_6_0" dir="l" state="m"/>
    <connection from="405551574" to="-405551574" fromLane="1" toLane="1" via=":300944203_7_0" dir="t" state="m"/>
    <connection from="405551581#0" to="405551581#1" fromLane="0" toLane="0" via=":6871836466_0_0" dir="s" state="M"/>
    <connection from="405551581#0" to="405551581#1" fromLane="1" toLane="1" via=":6871836466_0_1" dir="s" state="M"/>
    <connection from="405551581#0" to="405551581#1" fromLane="2" toLane="2" via=":6871836466_0_2" dir="s" state="M"/>
    <connection from="405551581#1" to="-47449750#2" fromLane="0" toLane="0" via=":25583704_0_0" tl="25583704" linkIndex="0" dir="r" state="o"/>
    <connection from="405551581#1" to="5214242#0" fromLane="0" toLane="0" via=":25583704_1_0" tl="25583704" linkIndex="1" dir="s" state="o"/>
    <connection from="405551581#1" to="5214242#0" fromLane="1" toLane="1" via=":25583704_1_1" tl="25583704" linkIndex="2" dir="s" state="o"/>
    <connection from="405551581#1" to="185735920" fromLane="2" toLane="1" via=":25583704_3_0" tl="25583704" linkIndex="3" dir="l" state="o"/>
    <connection from="405551581#1" to="185735920" fromLane="2" toLane="2" via=":25583704_4_0" tl="25583704" linkIndex="4" dir="l" state="o"/>
    <connection from="405551582" to="173381921" fromLane="0" toLane="0" via=":176888372_3_0" dir="s" state="M"/>
    <connection from="405551582" to="173381921" fromLane="1" toLane="1" via=":176888372_3_1" dir="s" state="M"/>
    <connection from="405551582" to="-405551582" fromLane="2" toLane="1" via=":176888372_5_0" dir="t" state="m"/>
    <connection from="405551583" to="405551582" fromLane="0" toLane="0" via=":4077324073_3_0" dir="s" state="M"/>
    <connection from="405551583" to="405551582" fromLane="1" toLane="1" via=":4077324073_3_1" dir="s" state="M"/>
    <connection from="405551583" to="405551582" fromLane="1" toLane="2" via=":4077324073_3_2" dir="s" state="M"/>
    <connection from="405551583" to="-405551583" fromLane="1" toLane="1" via=":4077324073_6_0" dir="t" state="m"/>
    <connection from="405551584" to="-405545921#1" fromLane="0" toLane="0" via=":16218731_6_0" tl="16218731" linkIndex="6" dir="r" state="o"/>
    <connection from="405551584" to="185735864#0" fromLane="0" toLane="0" via=":16218731_7_0" tl="16218731" linkIndex="7" dir="l" state="o"/>
    <connection from="405551584" to="185735864#0" fromLane="1" toLane="1" via=":16218731_8_0" tl="16218731" linkIndex="8" dir="l" state="o"/>
    <connection from="405551584" to="-405551584" fromLane="1" toLane="0" via=":16218731_9_0" tl="16218731" linkIndex="9" dir="t" state="o"/>
    <connection from="405551585" to="47430334" fromLane="0" toLane="0" via=":4077324074_3_0" dir="s" state="M"/>
    <connection from="405551585" to="47430334" fromLane="1" toLane="1" via=":4077324074_3_1" dir="s" state="M"/>
    <connection from="405551585" to="-405551585" fromLane="1" toLane="1" via=":4077324074_5_0" dir="t" state="m"/>
    <connection from="405551586" to="410713666#0" fromLane="0" toLane="0" via=":300943297_4_0" dir="s" state="m"/>
    <connection from="405551586" to="-405551586" fromLane="1" toLane="1" via=":300943297_5_0" dir="t" state="m"/>
    <connection from="406492896" to="405551584" fromLane="0" toLane="0" via=":4077324072_3_0" dir="s" state="M"/>
    <connection from="406492896" to="405551584" fromLane="1" toLane="1" via=":4077324072_3_1" dir="s" state="M"/>
    <connection from="406492896" to="-406492896" fromLane="1" toLane="1" via=":4077324072_5_0" dir="t" state="m"/>
    <connection from="406492897#0" to="406492897#1" fromLane="0" toLane="0" via=":6871836459_0_0" dir="s" state="M"/>
    <connection from="406492897#0" to="406492897#1" fromLane="1" toLane="1" via=":6871836459_0_1" dir="s" state="M"/>
    <connection from="406492897#1" to="406492896" fromLane="0" toLane="0" via=":176888410_4_0" tl="176888410" linkIndex="4" dir="r" state="o"/>
    <connection from="406492897#1" to="299391172#0" fromLane="0" toLane="0" via=":176888410_5_0" tl="176888410" linkIndex="5" dir="s" state="o"/>
    <connection from="406492897#1" to="-173381921" fromLane="1" toLane="1" via=":176888410_6_0" tl="176888410" linkIndex="6" dir="l" state="o"/>
    <connection from="406492898" to="558794557#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":1686590993_0_0" dir="s" state="M"/>
    <connection from="406492898" to="558794557#1-AddedOnRampEdge" fromLane="1" toLane="1" via=":1686590993_0_1" dir="s" state="M"/>
    <connection from="4075756" to="-405551574" fromLane="0" toLane="0" via=":300944203_8_0" dir="r" state="m"/>
    <connection from="4075756" to="405551585" fromLane="0" toLane="1" via=":300944203_9_0" dir="l" state="m"/>
    <connection from="4075756" to="-4075756" fromLane="0" toLane="0" via=":300944203_10_0" dir="t" state="m"/>
    <connection from="410713666#0" to="410713666#1" fromLane="0" toLane="0" via=":1674227127_2_0" dir="s" state="M"/>
    <connection from="410713666#0" to="-410713666#0" fromLane="0" toLane="0" via=":1674227127_3_0" dir="t" state="m"/>
    <connection from="410713666#1" to="410713666#2" fromLane="0" toLane="0" via=":1674227135_2_0" dir="s" state="M"/>
    <connection from="410713666#1" to="-410713666#1" fromLane="0" toLane="0" via=":1674227135_3_0" dir="t" state="m"/>
    <connection from="410713666#2" to="-410713666#2" fromLane="0" toLane="0" via=":4125010995_0_0" dir="t" state="M"/>
    <connection from="4263494" to="690717635" fromLane="0" toLane="0" via=":300940491_2_0" dir="s" state="M"/>
    <connection from="4263494" to="-4263494" fromLane="0" toLane="0" via=":300940491_3_0" dir="t" state="m"/>
    <connection from="4274167" to="410713666#0" fromLane="0" toLane="0" via=":300943297_2_0" dir="r" state="M"/>
    <connection from="4274167" to="-405551586" fromLane="0" toLane="1" via=":300943297_3_0" dir="l" state="M"/>
    <connection from="43070196#0" to="-13338010" fromLane="0" toLane="0" via=":122919934_3_0" dir="r" state="M"/>
    <connection from="43070196#0" to="43070196#1" fromLane="0" toLane="0" via=":122919934_4_0" dir="s" state="M"/>
    <connection from="43070196#0" to="-43070196#0" fromLane="0" toLane="0" via=":122919934_5_0" dir="t" state="m"/>
    <connection from="43070196#1" to="733670650" fromLane="0" toLane="0" via=":6871539241_0_0" dir="s" state="M"/>
    <connection from="43070196#1" to="-43070196#1" fromLane="0" toLane="0" via=":6871539241_1_0" dir="t" state="m"/>
    <connection from="4524726" to="4524726-AddedOffRampEdge" fromLane="0" toLane="0" via=":4524726-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="4524726" to="4524726-AddedOffRampEdge" fromLane="0" toLane="1" via=":4524726-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="4524726-AddedOffRampEdge" to="4274167" fromLane="0" toLane="0" via=":300942792_0_0" dir="s" state="M"/>
    <connection from="4524726-AddedOffRampEdge" to="520269621" fromLane="1" toLane="0" via=":300942792_1_0" dir="s" state="M"/>
    <connection from="464176091" to="-13277551#1" fromLane="0" toLane="0" via=":2817031966_2_0" dir="s" state="M"/>
    <connection from="464176091" to="-464176091" fromLane="0" toLane="0" via=":2817031966_3_0" dir="t" state="m"/>
    <connection from="47430334" to="27414284" fromLane="0" toLane="0" via=":300943712_4_0" dir="r" state="M"/>
    <connection from="47430334" to="405551586" fromLane="0" toLane="0" via=":300943712_5_0" dir="s" state="M"/>
    <connection from="47430334" to="405551586" fromLane="1" toLane="1" via=":300943712_5_1" dir="s" state="M"/>
    <connection from="47430334" to="-47430334" fromLane="1" toLane="1" via=":300943712_7_0" dir="t" state="m"/>
    <connection from="47449750#0" to="13277551#0" fromLane="0" toLane="0" via=":122546682_6_0" dir="r" state="M"/>
    <connection from="47449750#0" to="47449750#1" fromLane="0" toLane="0" via=":122546682_7_0" dir="s" state="M"/>
    <connection from="47449750#0" to="-47449750#0" fromLane="0" toLane="0" via=":122546682_8_0" dir="t" state="m"/>
    <connection from="47449750#1" to="47449750#2" fromLane="0" toLane="0" via=":6871836465_2_0" dir="s" state="M"/>
    <connection from="47449750#1" to="-47449750#1" fromLane="0" toLane="0" via=":6871836465_3_0" dir="t" state="m"/>
    <connection from="47449750#2" to="5214242#0" fromLane="0" toLane="0" via=":25583704_8_0" tl="25583704" linkIndex="8" dir="r" state="o"/>
    <connection from="47449750#2" to="185735920" fromLane="0" toLane="0" via=":25583704_9_0" tl="25583704" linkIndex="9" dir="s" state="o"/>
    <connection from="47449750#2" to="-47449750#2" fromLane="0" toLane="0" via=":25583704_10_0" tl="25583704" linkIndex="10" dir="t" state="o"/>
    <connection from="49737159" to="27414282" fromLane="0" toLane="0" via=":300942514_0_0" dir="s" state="M"/>
    <connection from="49737159" to="27414282" fromLane="1" toLane="1" via=":300942514_0_1" dir="s" state="M"/>
    <connection from="49737159" to="27414282" fromLane="2" toLane="2" via=":300942514_0_2" dir="s" state="M"/>
    <connection from="49737159" to="27414282" fromLane="3" toLane="3" via=":300942514_0_3" dir="s" state="M"/>
    <connection from="49737159" to="27414282" fromLane="4" toLane="4" via=":300942514_0_4" dir="s" state="M"/>
    <connection from="520269621" to="27414214" fromLane="0" toLane="0" via=":300942901_0_0" dir="s" state="M"/>
    <connection from="5214242#0" to="5214242#1" fromLane="0" toLane="0" via=":6871836464_0_0" dir="s" state="M"/>
    <connection from="5214242#0" to="5214242#1" fromLane="1" toLane="1" via=":6871836464_0_1" dir="s" state="M"/>
    <connection from="5214242#1" to="406492898" fromLane="0" toLane="0" via=":4085543693_0_0" dir="s" state="M"/>
    <connection from="5214242#1" to="406492898" fromLane="1" toLane="1" via=":4085543693_0_1" dir="s" state="M"/>
    <connection from="558794557#0" to="558794557#1-AddedOnRampEdge" fromLane="0" toLane="2" via=":1686590993_2_0" dir="s" state="M"/>
    <connection from="558794557#0" to="558794557#1-AddedOnRampEdge" fromLane="1" toLane="3" via=":1686590993_2_1" dir="s" state="M"/>
    <connection from="558794557#0" to="558794557#1-AddedOnRampEdge" fromLane="2" toLane="4" via=":1686590993_2_2" dir="s" state="M"/>
    <connection from="558794557#0" to="558794557#1-AddedOnRampEdge" fromLane="3" toLane="5" via=":1686590993_2_3" dir="s" state="M"/>
    <connection from="558794557#0" to="558794557#1-AddedOnRampEdge" fromLane="4" toLane="6" via=":1686590993_2_4" dir="s" state="M"/>
    <connection from="558794557#1" to="558794557#1-AddedOffRampEdge" fromLane="0" toLane="0" via=":558794557#1-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="558794557#1" to="558794557#1-AddedOffRampEdge" fromLane="0" toLane="1" via=":558794557#1-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="558794557#1" to="558794557#1-AddedOffRampEdge" fromLane="1" toLane="2" via=":558794557#1-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="558794557#1" to="558794557#1-AddedOffRampEdge" fromLane="2" toLane="3" via=":558794557#1-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="558794557#1" to="558794557#1-AddedOffRampEdge" fromLane="3" toLane="4" via=":558794557#1-AddedOffRampNode_0_4" dir="s" state="M"/>
    <connection from="558794557#1" to="558794557#1-AddedOffRampEdge" fromLane="4" toLane="5" via=":558794557#1-AddedOffRampNode_0_5" dir="s" state="M"/>
    <connection from="558794557#1-AddedOffRampEdge" to="4524726" fromLane="0" toLane="0" via=":300942440_0_0" dir="s" state="M"/>
    <connection from="558794557#1-AddedOffRampEdge" to="49737159" fromLane="1" toLane="0" via=":300942440_1_0" dir="s" state="M"/>
    <connection from="558794557#1-AddedOffRampEdge" to="49737159" fromLane="2" toLane="1" via=":300942440_1_1" dir="s" state="M"/>
    <connection from="558794557#1-AddedOffRampEdge" to="49737159" fromLane="3" toLane="2" via=":300942440_1_2" dir="s" state="M"/>
    <connection from="558794557#1-AddedOffRampEdge" to="49737159" fromLane="4" toLane="3" via=":300942440_1_3" dir="s" state="M"/>
    <connection from="558794557#1-AddedOffRampEdge" to="49737159" fromLane="5" toLane="4" via=":300942440_1_4" dir="s" state="M"/>
    <connection from="558794557#1-AddedOnRampEdge" to="558794557#1" fromLane="2" toLane="0" via=":558794557#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="558794557#1-AddedOnRampEdge" to="558794557#1" fromLane="3" toLane="1" via=":558794557#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="558794557#1-AddedOnRampEdge" to="558794557#1" fromLane="4" toLane="2" via=":558794557#1-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="558794557#1-AddedOnRampEdge" to="558794557#1" fromLane="5" toLane="3" via=":558794557#1-AddedOnRampNode_0_3" dir="s" state="M"/>
    <connection from="558794557#1-AddedOnRampEdge" to="558794557#1" fromLane="6" toLane="4" via=":558794557#1-AddedOnRampNode_0_4" dir="s" state="M"/>
    <connection from="590328541" to="-590328541" fromLane="0" toLane="0" via=":5636522802_0_0" dir="t" state="M"/>
    <connection from="595674991" to="-595674991" fromLane="0" toLane="0" via=":5676746101_0_0" dir="t" state="M"/>
    <connection from="595674993" to="-595674993" fromLane="0" toLane="0" via=":5676746227_0_0" dir="t" state="M"/>
    <connection from="595674994" to="-595674994" fromLane="0" toLane="0" via=":5676746255_0_0" dir="t" state="M"/>
    <connection from="595674995#0" to="595674991" fromLane="0" toLane="0" via=":5676746466_0_0" dir="r" state="="/>
    <connection from="595674995#0" to="595674995#1" fromLane="0" toLane="0" via=":5676746466_1_0" dir="s" state="="/>
    <connection from="595674995#0" to="-595674995#0" fromLane="0" toLane="0" via=":5676746466_2_0" dir="t" state="="/>
    <connection from="595674995#1" to="-595674997" fromLane="0" toLane="0" via=":5676746666_0_0" dir="r" state="="/>
    <connection from="595674995#1" to="595674995#2" fromLane="0" toLane="0" via=":5676746666_1_0" dir="s" state="="/>
    <connection from="595674995#1" to="-595674995#1" fromLane="0" toLane="0" via=":5676746666_2_0" dir="t" state="="/>
    <connection from="595674995#2" to="-595674995#2" fromLane="0" toLane="0" via=":5676746452_0_0" dir="t" state="M"/>
    <connection from="595674997" to="595674995#2" fromLane="0" toLane="0" via=":5676746666_6_0" dir="s" state="="/>
    <connection from="595674997" to="-595674995#1" fromLane="0" toLane="0" via=":5676746666_7_0" dir="l" state="="/>
    <connection from="595674997" to="-595674997" fromLane="0" toLane="0" via=":5676746666_8_0" dir="t" state="="/>
    <connection from="690717635" to="-690717635" fromLane="0" toLane="0" via=":6480797395_0_0" dir="t" state="M"/>
    <connection from="715690956" to="-715690956" fromLane="0" toLane="0" via=":6726061784_0_0" dir="t" state="M"/>
    <connection from="716689195#0" to="716689196" fromLane="0" toLane="0" via=":6731830145_6_0" dir="r" state="="/>
    <connection from="716689195#0" to="716689195#1" fromLane="0" toLane="0" via=":6731830145_7_0" dir="s" state="="/>
    <connection from="716689195#0" to="-716689195#0" fromLane="0" toLane="0" via=":6731830145_8_0" dir="t" state="="/>
    <connection from="716689195#1" to="405545916#1" fromLane="0" toLane="0" via=":6731830152_5_0" dir="r" state="m"/>
    <connection from="716689195#1" to="405545916#1" fromLane="0" toLane="1" via=":6731830152_6_0" dir="r" state="m"/>
    <connection from="716689195#1" to="-716689195#1" fromLane="0" toLane="0" via=":6731830152_7_0" dir="t" state="m"/>
    <connection from="716689196" to="-716689196" fromLane="0" toLane="0" via=":6731830153_0_0" dir="t" state="M"/>
    <connection from="717048165#0" to="717048165#1" fromLane="0" toLane="0" via=":6734567641_0_0" dir="s" state="="/>
    <connection from="717048165#0" to="717048166" fromLane="0" toLane="0" via=":6734567641_1_0" dir="l" state="="/>
    <connection from="717048165#0" to="-717048165#0" fromLane="0" toLane="0" via=":6734567641_2_0" dir="t" state="="/>
    <connection from="717048165#1" to="-717048165#1" fromLane="0" toLane="0" via=":6734567640_0_0" dir="t" state="M"/>
    <connection from="717048166" to="-717048166" fromLane="0" toLane="0" via=":6734567642_0_0" dir="t" state="M"/>
    <connection from="717048167" to="-717048167" fromLane="0" toLane="0" via=":6734567649_0_0" dir="t" state="M"/>
    <connection from="723816908#0" to="723816908#1" fromLane="0" toLane="0" via=":6788600558_0_0" dir="s" state="="/>
    <connection from="723816908#0" to="-723816908#2" fromLane="0" toLane="0" via=":6788600558_1_0" dir="l" state="="/>
    <connection from="723816908#0" to="-723816908#0" fromLane="0" toLane="0" via=":6788600558_2_0" dir="t" state="="/>
    <connection from="723816908#1" to="723816908#2" fromLane="0" toLane="0" via=":6788600556_2_0" dir="l" state="M"/>
    <connection from="723816908#1" to="-723816908#1" fromLane="0" toLane="0" via=":6788600556_3_0" dir="t" state="m"/>
    <connection from="723816908#2" to="-723816908#0" fromLane="0" toLane="0" via=":6788600558_3_0" dir="r" state="="/>
    <connection from="723816908#2" to="723816908#1" fromLane="0" toLane="0" via=":6788600558_4_0" dir="l" state="="/>
    <connection from="723816908#2" to="-723816908#2" fromLane="0" toLane="0" via=":6788600558_5_0" dir="t" state="="/>
    <connection from="733670650" to="405545858" fromLane="0" toLane="0" via=":1842086571_3_0" dir="r" state="m"/>
    <connection from="733670650" to="-405545914" fromLane="0" toLane="0" via=":1842086571_4_0" dir="l" state="m"/>
    <connection from="733670650" to="-733670650" fromLane="0" toLane="0" via=":1842086571_5_0" dir="t" state="m"/>
    <connection from="734347657#0" to="734347657#1" fromLane="0" toLane="0" via=":933982832_0_0" dir="s" state="M"/>
    <connection from="734347657#0" to="734347657#1" fromLane="1" toLane="1" via=":933982832_0_1" dir="s" state="M"/>
    <connection from="734347657#1" to="405551581#0" fromLane="0" toLane="0" via=":567545532_0_0" dir="s" state="M"/>
    <connection from="734347657#1" to="405551581#0" fromLane="1" toLane="1" via=":567545532_0_1" dir="s" state="M"/>
    <connection from="734347657#1" to="405551581#0" fromLane="2" toLane="2" via=":567545532_0_2" dir="s" state="M"/>
    <connection from="741201467" to="-741201467" fromLane="0" toLane="0" via=":6939003714_0_0" dir="t" state="M"/>
    <connection from="80058502" to="734347657#1" fromLane="0" toLane="2" via=":933982832_2_0" dir="s" state="M"/>
    <connection from="ghost0" to="119257914" fromLane="0" toLane="0" via=":300944378_0_0" dir="s" state="M"/>
    <connection from="ghost0" to="119257914" fromLane="1" toLane="1" via=":300944378_0_1" dir="s" state="M"/>
    <connection from="ghost0" to="119257914" fromLane="2" toLane="2" via=":300944378_0_2" dir="s" state="M"/>
    <connection from="ghost0" to="119257914" fromLane="3" toLane="3" via=":300944378_0_3" dir="s" state="M"/>
    <connection from="ghost0" to="119257914" fromLane="4" toLane="4" via=":300944378_0_4" dir="s" state="M"/>

    <connection from=":119257908#1-AddedOffRampNode_0" to="119257908#1-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOffRampNode_0" to="119257908#1-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOffRampNode_0" to="119257908#1-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOffRampNode_0" to="119257908#1-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOffRampNode_0" to="119257908#1-AddedOffRampEdge" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOffRampNode_0" to="119257908#1-AddedOffRampEdge" fromLane="5" toLane="5" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOnRampNode_0" to="119257908#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOnRampNode_0" to="119257908#1" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOnRampNode_0" to="119257908#1" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOnRampNode_0" to="119257908#1" fromLane="3" toLane="2" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOnRampNode_0" to="119257908#1" fromLane="4" toLane="3" dir="s" state="M"/>
    <connection from=":119257908#1-AddedOnRampNode_0" to="119257908#1" fromLane="5" toLane="4" dir="s" state="M"/>
    <connection from=":122546682_0" to="-47449750#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122546682_1" to="13277551#0" fromLane="0" toLane="0" via=":122546682_9_0" dir="l" state="m"/>
    <connection from=":122546682_9" to="13277551#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122546682_2" to="47449750#1" fromLane="0" toLane="0" via=":122546682_10_0" dir="t" state="m"/>
    <connection from=":122546682_10" to="47449750#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122546682_3" to="47449750#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122546682_4" to="-47449750#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122546682_5" to="13277551#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122546682_6" to="13277551#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122546682_7" to="47449750#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122546682_8" to="-47449750#0" fromLane="0" toLane="0" via=":122546682_11_0" dir="t" state="m"/>
    <connection from=":122546682_11" to="-47449750#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122684743_0" to="-185735872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122684743_1" to="405551543" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122684743_2" to="405545891" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":122684743_3" to="405545891" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122684743_4" to="-185735872" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122684743_5" to="405551543" fromLane="0" toLane="0" via=":122684743_10_0" dir="t" state="m"/>
    <connection from=":122684743_10" to="405551543" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122684743_6" to="405551543" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122684743_7" to="405545891" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122684743_7" to="405545891" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":122684743_9" to="-185735872" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122695898_0" to="-405545880" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122695898_1" to="13299636" fromLane="0" toLane="0" via=":122695898_9_0" dir="l" state="m"/>
    <connection from=":122695898_9" to="13299636" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122695898_2" to="405545881" fromLane="0" toLane="1" via=":122695898_10_0" dir="t" state="m"/>
    <connection from=":122695898_10" to="405545881" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":122695898_3" to="405545881" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122695898_4" to="-405545880" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122695898_5" to="13299636" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122695898_6" to="13299636" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122695898_7" to="405545881" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":122695898_8" to="-405545880" fromLane="0" toLane="0" via=":122695898_11_0" dir="t" state="m"/>
    <connection from=":122695898_11" to="-405545880" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122919932_0" to="13338010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122919932_1" to="715690956" fromLane="0" toLane="0" via=":122919932_4_0" dir="t" state="m"/>
    <connection from=":122919932_4" to="715690956" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122919932_2" to="715690956" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122919932_3" to="13338010" fromLane="0" toLane="0" via=":122919932_5_0" dir="t" state="m"/>
    <connection from=":122919932_5" to="13338010" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122919934_0" to="43070196#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122919934_1" to="-43070196#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122919934_2" to="-13338010" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122919934_3" to="-13338010" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122919934_4" to="43070196#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122919934_5" to="-43070196#0" fromLane="0" toLane="0" via=":122919934_9_0" dir="t" state="m"/>
    <connection from=":122919934_9" to="-43070196#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":122919934_6" to="-43070196#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122919934_7" to="-13338010" fromLane="0" toLane="0" via=":122919934_10_0" dir="l" state="m"/>
    <connection from=":122919934_10" to="-13338010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122919934_8" to="43070196#1" fromLane="0" toLane="0" via=":122919934_11_0" dir="t" state="m"/>
    <connection from=":122919934_11" to="43070196#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123382688_0" to="-405545887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123382688_1" to="-13465349" fromLane="0" toLane="0" via=":123382688_9_0" dir="l" state="m"/>
    <connection from=":123382688_9" to="-13465349" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123382688_2" to="405545876" fromLane="0" toLane="1" via=":123382688_10_0" dir="t" state="m"/>
    <connection from=":123382688_10" to="405545876" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":123382688_3" to="405545876" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123382688_4" to="-405545887" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123382688_5" to="-13465349" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123382688_6" to="-13465349" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123382688_7" to="405545876" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123382688_8" to="-405545887" fromLane="0" toLane="0" via=":123382688_11_0" dir="t" state="m"/>
    <connection from=":123382688_11" to="-405545887" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123382690_0" to="-405545872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123382690_1" to="13465345#0" fromLane="0" toLane="0" via=":123382690_9_0" dir="l" state="m"/>
    <connection from=":123382690_9" to="13465345#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123382690_2" to="405545885" fromLane="0" toLane="1" via=":123382690_10_0" dir="t" state="m"/>
    <connection from=":123382690_10" to="405545885" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":123382690_3" to="405545885" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123382690_4" to="-405545872" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123382690_5" to="13465345#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123382690_6" to="13465345#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123382690_7" to="405545885" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":123382690_8" to="-405545872" fromLane="0" toLane="0" via=":123382690_11_0" dir="t" state="m"/>
    <connection from=":123382690_11" to="-405545872" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123382692_0" to="-405545875" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123382692_1" to="13450866" fromLane="0" toLane="0" via=":123382692_10_0" dir="l" state="m"/>
    <connection from=":123382692_10" to="13450866" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123382692_2" to="405545863" fromLane="0" toLane="1" via=":123382692_11_0" dir="t" state="m"/>
    <connection from=":123382692_11" to="405545863" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":123382692_3" to="405545863" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123382692_4" to="-405545875" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123382692_5" to="13450866" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123382692_6" to="13450866" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123382692_7" to="405545863" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123382692_7" to="405545863" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":123382692_9" to="-405545875" fromLane="0" toLane="0" via=":123382692_12_0" dir="t" state="m"/>
    <connection from=":123382692_12" to="-405545875" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123757727_0" to="-13465345#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123757727_1" to="13465345#1" fromLane="0" toLane="0" via=":123757727_9_0" dir="l" state="m"/>
    <connection from=":123757727_9" to="13465345#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123757727_2" to="13465349" fromLane="0" toLane="0" via=":123757727_10_0" dir="t" state="m"/>
    <connection from=":123757727_10" to="13465349" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123757727_3" to="13465349" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123757727_4" to="-13465345#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123757727_5" to="13465345#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":123757727_6" to="13465345#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123757727_7" to="13465349" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123757727_8" to="-13465345#0" fromLane="0" toLane="0" via=":123757727_11_0" dir="t" state="m"/>
    <connection from=":123757727_11" to="-13465345#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":15336477_0" to="27414345" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16218731_0" to="-405551584" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16218731_1" to="-405545921#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16218731_2" to="185735864#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":16218731_3" to="185735864#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16218731_4" to="-405551584" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16218731_5" to="-405545921#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16218731_6" to="-405545921#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16218731_7" to="185735864#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16218731_8" to="185735864#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16218731_9" to="-405551584" fromLane="0" toLane="0" via=":16218731_10_0" dir="t" state="m"/>
    <connection from=":16218731_10" to="-405551584" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16218732_0" to="-405545883" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1674227127_0" to="-410713666#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1674227127_1" to="410713666#1" fromLane="0" toLane="0" via=":1674227127_4_0" dir="t" state="m"/>
    <connection from=":1674227127_4" to="410713666#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1674227127_2" to="410713666#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1674227127_3" to="-410713666#0" fromLane="0" toLane="0" via=":1674227127_5_0" dir="t" state="m"/>
    <connection from=":1674227127_5" to="-410713666#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1674227130_0" to="265895045#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1674227130_1" to="265895045#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1674227135_0" to="-410713666#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1674227135_1" to="410713666#2" fromLane="0" toLane="0" via=":1674227135_4_0" dir="t" state="m"/>
    <connection from=":1674227135_4" to="410713666#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1674227135_2" to="410713666#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1674227135_3" to="-410713666#1" fromLane="0" toLane="0" via=":1674227135_5_0" dir="t" state="m"/>
    <connection from=":1674227135_5" to="-410713666#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1686590993_0" to="558794557#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686590993_0" to="558794557#1-AddedOnRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1686590993_2" to="558794557#1-AddedOnRampEdge" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":1686590993_2" to="558794557#1-AddedOnRampEdge" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":1686590993_2" to="558794557#1-AddedOnRampEdge" fromLane="2" toLane="4" dir="s" state="M"/>
    <connection from=":1686590993_2" to="558794557#1-AddedOnRampEdge" fromLane="3" toLane="5" dir="s" state="M"/>
    <connection from=":1686590993_2" to="558794557#1-AddedOnRampEdge" fromLane="4" toLane="6" dir="s" state="M"/>
    <connection from=":1686591002_0" to="16906285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686591002_1" to="-172887971" fromLane="0" toLane="0" via=":1686591002_4_0" dir="t" state="m"/>
    <connection from=":1686591002_4" to="-172887971" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1686591002_2" to="-172887971" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686591002_3" to="16906285" fromLane="0" toLane="0" via=":1686591002_5_0" dir="t" state="m"/>
    <connection from=":1686591002_5" to="16906285" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1686591010_0" to="173381935" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686591010_1" to="119257908#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686591010_1" to="119257908#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1686591010_1" to="119257908#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1686591010_1" to="119257908#2" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1686591010_1" to="119257908#2" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":1686591015_0" to="-172887972#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686591015_1" to="-16906285" fromLane="0" toLane="0" via=":1686591015_4_0" dir="t" state="m"/>
    <connection from=":1686591015_4" to="-16906285" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1686591015_2" to="-16906285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1686591015_3" to="-172887972#7" fromLane="0" toLane="0" via=":1686591015_5_0" dir="t" state="m"/>
    <connection from=":1686591015_5" to="-172887972#7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":17588983_0" to="43070196#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":176887337_0" to="172887972#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":176887337_1" to="590328541" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176887337_2" to="-172887972#1" fromLane="0" toLane="0" via=":176887337_9_0" dir="t" state="m"/>
    <connection from=":176887337_9" to="-172887972#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":176887337_3" to="-172887972#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176887337_4" to="172887972#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":176887337_5" to="590328541" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":176887337_6" to="590328541" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":176887337_7" to="-172887972#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":176887337_8" to="172887972#2" fromLane="0" toLane="0" via=":176887337_10_0" dir="t" state="m"/>
    <connection from=":176887337_10" to="172887972#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":176888372_0" to="-405551582" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888372_0" to="-405551582" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176888372_2" to="173381921" fromLane="0" toLane="1" via=":176888372_6_0" dir="t" state="m"/>
    <connection from=":176888372_6" to="173381921" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":176888372_3" to="173381921" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888372_3" to="173381921" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176888372_5" to="-405551582" fromLane="0" toLane="1" via=":176888372_7_0" dir="t" state="m"/>
    <connection from=":176888372_7" to="-405551582" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":176888378_0" to="-185735920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888378_0" to="-185735920" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176888378_2" to="173365377" fromLane="0" toLane="2" via=":176888378_7_0" dir="t" state="m"/>
    <connection from=":176888378_7" to="173365377" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":176888378_3" to="173365377" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888378_3" to="173365377" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176888378_3" to="173365377" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":176888378_6" to="-185735920" fromLane="0" toLane="1" via=":176888378_8_0" dir="t" state="m"/>
    <connection from=":176888378_8" to="-185735920" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":176888410_0" to="299391172#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":176888410_1" to="-173381921" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888410_1" to="-173381921" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176888410_3" to="406492896" fromLane="0" toLane="1" via=":176888410_11_0" dir="t" state="m"/>
    <connection from=":176888410_11" to="406492896" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":176888410_4" to="406492896" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":176888410_5" to="299391172#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888410_6" to="-173381921" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":176888410_7" to="406492896" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176888410_7" to="406492896" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176888410_9" to="299391172#0" fromLane="0" toLane="0" via=":176888410_12_0" dir="l" state="m"/>
    <connection from=":176888410_12" to="299391172#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":176888410_10" to="-173381921" fromLane="0" toLane="1" via=":176888410_13_0" dir="t" state="m"/>
    <connection from=":176888410_13" to="-173381921" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1833689906_0" to="-405545858" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1833689906_0" to="-405545858" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1833689906_2" to="405545921#0" fromLane="0" toLane="0" via=":1833689906_5_0" dir="t" state="m"/>
    <connection from=":1833689906_5" to="405545921#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1833689906_3" to="405545921#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1833689906_4" to="-405545858" fromLane="0" toLane="1" via=":1833689906_6_0" dir="t" state="m"/>
    <connection from=":1833689906_6" to="-405545858" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1837309506_0" to="172887972#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1837309506_1" to="-172887972#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1837309506_2" to="13339874" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309506_3" to="13339874" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1837309506_4" to="172887972#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1837309506_5" to="-172887972#2" fromLane="0" toLane="0" via=":1837309506_9_0" dir="t" state="m"/>
    <connection from=":1837309506_9" to="-172887972#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309506_6" to="-172887972#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1837309506_7" to="13339874" fromLane="0" toLane="0" via=":1837309506_10_0" dir="l" state="m"/>
    <connection from=":1837309506_10" to="13339874" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1837309506_8" to="172887972#3" fromLane="0" toLane="0" via=":1837309506_11_0" dir="t" state="m"/>
    <connection from=":1837309506_11" to="172887972#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309537_0" to="4075756" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309580_0" to="-172887972#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1837309580_1" to="-13339874" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1837309580_2" to="172887972#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309580_3" to="172887972#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1837309580_4" to="-172887972#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1837309580_5" to="-13339874" fromLane="0" toLane="0" via=":1837309580_9_0" dir="t" state="m"/>
    <connection from=":1837309580_9" to="-13339874" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309580_6" to="-13339874" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1837309580_7" to="172887972#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1837309580_8" to="-172887972#0" fromLane="0" toLane="0" via=":1837309580_10_0" dir="t" state="m"/>
    <connection from=":1837309580_10" to="-172887972#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1837309745_0" to="172887972#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1841976571_0" to="47449750#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1842086439_0" to="-13299636" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1842086442_0" to="-13450866" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1842086536_0" to="-13465345#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1842086571_0" to="-405545914" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1842086571_1" to="-733670650" fromLane="0" toLane="0" via=":1842086571_9_0" dir="l" state="m"/>
    <connection from=":1842086571_9" to="-733670650" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1842086571_2" to="405545858" fromLane="0" toLane="1" via=":1842086571_10_0" dir="t" state="m"/>
    <connection from=":1842086571_10" to="405545858" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1842086571_3" to="405545858" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1842086571_4" to="-405545914" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1842086571_5" to="-733670650" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1842086571_6" to="-733670650" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1842086571_7" to="405545858" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1842086571_8" to="-405545914" fromLane="0" toLane="0" via=":1842086571_11_0" dir="t" state="m"/>
    <connection from=":1842086571_11" to="-405545914" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1842086610_0" to="119257908#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1842086610_1" to="119257908#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1842086610_1" to="119257908#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1842086610_1" to="119257908#3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1842086610_1" to="119257908#3" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":1842086610_1" to="119257908#3" fromLane="4" toLane="5" dir="s" state="M"/>
    <connection from=":1963997432_0" to="-405545873" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1963997432_1" to="405545880" fromLane="0" toLane="0" via=":1963997432_4_0" dir="t" state="m"/>
    <connection from=":1963997432_4" to="405545880" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1963997432_2" to="405545880" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1963997432_3" to="-405545873" fromLane="0" toLane="0" via=":1963997432_5_0" dir="t" state="m"/>
    <connection from=":1963997432_5" to="-405545873" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":25583608_0" to="172887971" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25583608_1" to="405545916#0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":25583608_1" to="405545916#0" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":25583608_3" to="185735872" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":25583608_4" to="405545916#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25583608_5" to="405545916#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":25583608_6" to="185735872" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25583608_7" to="185735872" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":25583608_8" to="172887971" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":25583610_0" to="4263494" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25583610_1" to="172887972#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25583610_2" to="-172887972#6" fromLane="0" toLane="0" via=":25583610_9_0" dir="t" state="m"/>
    <connection from=":25583610_9" to="-172887972#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":25583610_3" to="-172887972#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25583610_4" to="4263494" fromLane="0" toLane="0" via=":25583610_10_0" dir="l" state="m"/>
    <connection from=":25583610_10" to="4263494" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25583610_5" to="172887972#7" fromLane="0" toLane="0" via=":25583610_11_0" dir="t" state="m"/>
    <connection from=":25583610_11" to="172887972#7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":25583610_6" to="172887972#7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25583610_7" to="-172887972#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25583610_8" to="4263494" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":25583704_0" to="-47449750#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25583704_1" to="5214242#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25583704_1" to="5214242#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":25583704_3" to="185735920" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":25583704_4" to="185735920" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":25583704_5" to="-47449750#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25583704_6" to="5214242#0" fromLane="0" toLane="1" via=":25583704_11_0" dir="l" state="m"/>
    <connection from=":25583704_11" to="5214242#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":25583704_7" to="185735920" fromLane="0" toLane="2" via=":25583704_12_0" dir="t" state="m"/>
    <connection from=":25583704_12" to="185735920" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":25583704_8" to="5214242#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25583704_9" to="185735920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25583704_10" to="-47449750#2" fromLane="0" toLane="0" via=":25583704_13_0" dir="t" state="m"/>
    <connection from=":25583704_13" to="-47449750#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":27414281#1-AddedOnRampNode_0" to="27414281#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27414281#1-AddedOnRampNode_0" to="27414281#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":27414281#1-AddedOnRampNode_0" to="27414281#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":27414281#1-AddedOnRampNode_0" to="27414281#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":27414281#1-AddedOnRampNode_0" to="27414281#1" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":27414342#1-AddedOnRampNode_0" to="27414342#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2817031966_0" to="-464176091" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2817031966_1" to="-13277551#1" fromLane="0" toLane="0" via=":2817031966_4_0" dir="t" state="m"/>
    <connection from=":2817031966_4" to="-13277551#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2817031966_2" to="-13277551#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2817031966_3" to="-464176091" fromLane="0" toLane="0" via=":2817031966_5_0" dir="t" state="m"/>
    <connection from=":2817031966_5" to="-464176091" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":300940491_0" to="-4263494" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300940491_1" to="690717635" fromLane="0" toLane="0" via=":300940491_4_0" dir="t" state="m"/>
    <connection from=":300940491_4" to="690717635" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":300940491_2" to="690717635" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300940491_3" to="-4263494" fromLane="0" toLane="0" via=":300940491_5_0" dir="t" state="m"/>
    <connection from=":300940491_5" to="-4263494" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":300942440_0" to="4524726" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300942440_1" to="49737159" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300942440_1" to="49737159" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300942440_1" to="49737159" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":300942440_1" to="49737159" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":300942440_1" to="49737159" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":300942514_0" to="27414282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300942514_0" to="27414282" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300942514_0" to="27414282" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":300942514_0" to="27414282" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":300942514_0" to="27414282" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":300942792_0" to="4274167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300942792_1" to="520269621" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300942901_0" to="27414214" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300942905_0" to="27414215" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300943297_0" to="-405551586" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300943297_1" to="410713666#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":300943297_2" to="410713666#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300943297_3" to="-405551586" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":300943297_4" to="410713666#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300943297_5" to="-405551586" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":300943712_0" to="-47430334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300943712_0" to="-47430334" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300943712_2" to="27414284" fromLane="0" toLane="0" via=":300943712_8_0" dir="l" state="m"/>
    <connection from=":300943712_8" to="27414284" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":300943712_3" to="405551586" fromLane="0" toLane="1" via=":300943712_9_0" dir="t" state="m"/>
    <connection from=":300943712_9" to="405551586" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":300943712_4" to="27414284" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300943712_5" to="405551586" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300943712_5" to="405551586" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300943712_7" to="-47430334" fromLane="0" toLane="1" via=":300943712_10_0" dir="t" state="m"/>
    <connection from=":300943712_10" to="-47430334" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":300944009_0" to="27414280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944028_0" to="27414281#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944028_0" to="27414281#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300944028_0" to="27414281#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":300944028_0" to="27414281#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":300944028_0" to="27414281#0" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":300944075_0" to="3185339" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944078_0" to="27414281#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":300944078_0" to="27414281#1-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":300944078_0" to="27414281#1-AddedOnRampEdge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":300944078_0" to="27414281#1-AddedOnRampEdge" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":300944078_0" to="27414281#1-AddedOnRampEdge" fromLane="4" toLane="5" dir="s" state="M"/>
    <connection from=":300944078_5" to="27414281#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944203_0" to="-4075756" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300944203_1" to="-405551574" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944203_1" to="-405551574" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300944203_3" to="405551585" fromLane="0" toLane="1" via=":300944203_11_0" dir="t" state="m"/>
    <connection from=":300944203_11" to="405551585" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":300944203_4" to="405551585" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944203_4" to="405551585" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300944203_6" to="-4075756" fromLane="0" toLane="0" via=":300944203_12_0" dir="l" state="m"/>
    <connection from=":300944203_12" to="-4075756" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":300944203_7" to="-405551574" fromLane="0" toLane="1" via=":300944203_13_0" dir="t" state="m"/>
    <connection from=":300944203_13" to="-405551574" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":300944203_8" to="-405551574" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300944203_9" to="405551585" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":300944203_10" to="-4075756" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":300944210_0" to="405551574" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":300944378_0" to="119257914" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944378_0" to="119257914" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300944378_0" to="119257914" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":300944378_0" to="119257914" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":300944378_0" to="119257914" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":300944379_0" to="119257908#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944379_0" to="119257908#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300944379_0" to="119257908#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":300944379_0" to="119257908#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":300944379_0" to="119257908#0" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":300944436_0" to="119257908#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":300944436_0" to="119257908#1-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":300944436_0" to="119257908#1-AddedOnRampEdge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":300944436_0" to="119257908#1-AddedOnRampEdge" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":300944436_0" to="119257908#1-AddedOnRampEdge" fromLane="4" toLane="5" dir="s" state="M"/>
    <connection from=":300944436_5" to="119257908#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944703_0" to="27414342#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":300944703_1" to="27414342#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944928_0" to="27414375" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944928_0" to="27414375" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300944950_0" to="27414376" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":300944950_0" to="27414376" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":300945599_0" to="156415534" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":368381320_0" to="265895045#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":373561963_0" to="717048165#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":373561963_1" to="172887972#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":373561963_2" to="-172887972#4" fromLane="0" toLane="0" via=":373561963_9_0" dir="t" state="m"/>
    <connection from=":373561963_9" to="-172887972#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":373561963_3" to="-172887972#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":373561963_4" to="717048165#0" fromLane="0" toLane="0" via=":373561963_10_0" dir="l" state="m"/>
    <connection from=":373561963_10" to="717048165#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":373561963_5" to="172887972#5" fromLane="0" toLane="0" via=":373561963_11_0" dir="t" state="m"/>
    <connection from=":373561963_11" to="172887972#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":373561963_6" to="172887972#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":373561963_7" to="-172887972#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":373561963_8" to="717048165#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4077282621_0" to="-405545891" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282621_0" to="-405545891" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282621_2" to="405545875" fromLane="0" toLane="1" via=":4077282621_6_0" dir="t" state="m"/>
    <connection from=":4077282621_6" to="405545875" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077282621_3" to="405545875" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282621_3" to="405545875" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282621_5" to="-405545891" fromLane="0" toLane="1" via=":4077282621_7_0" dir="t" state="m"/>
    <connection from=":4077282621_7" to="-405545891" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077282622_0" to="-405545863" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282622_0" to="-405545863" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282622_2" to="405545873" fromLane="0" toLane="1" via=":4077282622_6_0" dir="t" state="m"/>
    <connection from=":4077282622_6" to="405545873" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077282622_3" to="405545873" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282622_3" to="405545873" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282622_5" to="-405545863" fromLane="0" toLane="1" via=":4077282622_7_0" dir="t" state="m"/>
    <connection from=":4077282622_7" to="-405545863" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077282623_0" to="-405545881" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282623_0" to="-405545881" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282623_2" to="405545872" fromLane="0" toLane="0" via=":4077282623_5_0" dir="t" state="m"/>
    <connection from=":4077282623_5" to="405545872" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4077282623_3" to="405545872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282623_4" to="-405545881" fromLane="0" toLane="1" via=":4077282623_6_0" dir="t" state="m"/>
    <connection from=":4077282623_6" to="-405545881" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077282624_0" to="-405545885" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282624_0" to="-405545885" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282624_2" to="405545887" fromLane="0" toLane="0" via=":4077282624_5_0" dir="t" state="m"/>
    <connection from=":4077282624_5" to="405545887" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4077282624_3" to="405545887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282624_4" to="-405545885" fromLane="0" toLane="1" via=":4077282624_6_0" dir="t" state="m"/>
    <connection from=":4077282624_6" to="-405545885" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077282625_0" to="-405545876" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282625_0" to="-405545876" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077282625_2" to="405545914" fromLane="0" toLane="0" via=":4077282625_5_0" dir="t" state="m"/>
    <connection from=":4077282625_5" to="405545914" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4077282625_3" to="405545914" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077282625_4" to="-405545876" fromLane="0" toLane="1" via=":4077282625_6_0" dir="t" state="m"/>
    <connection from=":4077282625_6" to="-405545876" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324069_0" to="-405551543" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4077324072_0" to="-406492896" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324072_0" to="-406492896" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324072_2" to="405551584" fromLane="0" toLane="1" via=":4077324072_6_0" dir="t" state="m"/>
    <connection from=":4077324072_6" to="405551584" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324072_3" to="405551584" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324072_3" to="405551584" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324072_5" to="-406492896" fromLane="0" toLane="1" via=":4077324072_7_0" dir="t" state="m"/>
    <connection from=":4077324072_7" to="-406492896" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324073_0" to="-405551583" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324073_0" to="-405551583" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324073_2" to="405551582" fromLane="0" toLane="2" via=":4077324073_7_0" dir="t" state="m"/>
    <connection from=":4077324073_7" to="405551582" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":4077324073_3" to="405551582" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324073_3" to="405551582" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324073_3" to="405551582" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":4077324073_6" to="-405551583" fromLane="0" toLane="1" via=":4077324073_8_0" dir="t" state="m"/>
    <connection from=":4077324073_8" to="-405551583" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324074_0" to="-405551585" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324074_0" to="-405551585" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324074_2" to="47430334" fromLane="0" toLane="1" via=":4077324074_6_0" dir="t" state="m"/>
    <connection from=":4077324074_6" to="47430334" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324074_3" to="47430334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324074_3" to="47430334" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324074_5" to="-405551585" fromLane="0" toLane="1" via=":4077324074_7_0" dir="t" state="m"/>
    <connection from=":4077324074_7" to="-405551585" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324075_0" to="-173365377" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324075_0" to="-173365377" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324075_2" to="405551583" fromLane="0" toLane="1" via=":4077324075_6_0" dir="t" state="m"/>
    <connection from=":4077324075_6" to="405551583" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4077324075_3" to="405551583" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4077324075_3" to="405551583" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4077324075_5" to="-173365377" fromLane="0" toLane="1" via=":4077324075_7_0" dir="t" state="m"/>
    <connection from=":4077324075_7" to="-173365377" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4085543692_0" to="406492897#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4085543692_0" to="406492897#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4085543693_0" to="406492898" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4085543693_0" to="406492898" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4125010995_0" to="-410713666#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4524726-AddedOffRampNode_0" to="4524726-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4524726-AddedOffRampNode_0" to="4524726-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4593189521_0" to="464176091" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":558794557#1-AddedOffRampNode_0" to="558794557#1-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOffRampNode_0" to="558794557#1-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOffRampNode_0" to="558794557#1-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOffRampNode_0" to="558794557#1-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOffRampNode_0" to="558794557#1-AddedOffRampEdge" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOffRampNode_0" to="558794557#1-AddedOffRampEdge" fromLane="5" toLane="5" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOnRampNode_0" to="558794557#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOnRampNode_0" to="558794557#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOnRampNode_0" to="558794557#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOnRampNode_0" to="558794557#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":558794557#1-AddedOnRampNode_0" to="558794557#1" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":5636522802_0" to="-590328541" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":567545532_0" to="405551581#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":567545532_0" to="405551581#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":567545532_0" to="405551581#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":5676746101_0" to="-595674991" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746227_0" to="-595674993" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746254_0" to="595674993" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746255_0" to="-595674994" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746310_0" to="595674994" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746311_0" to="595674995#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746452_0" to="-595674995#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746466_0" to="595674991" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5676746466_1" to="595674995#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5676746466_2" to="-595674995#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746466_3" to="-595674995#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5676746466_4" to="595674991" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5676746466_5" to="595674995#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746466_6" to="595674995#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5676746466_7" to="-595674995#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5676746466_8" to="595674991" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746468_0" to="595674997" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746666_0" to="-595674997" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5676746666_1" to="595674995#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5676746666_2" to="-595674995#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746666_3" to="-595674995#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5676746666_4" to="-595674997" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5676746666_5" to="595674995#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5676746666_6" to="595674995#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5676746666_7" to="-595674995#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5676746666_8" to="-595674997" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":632005417_0" to="-185735864#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":632005417_0" to="-185735864#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":632005417_2" to="405545883" fromLane="0" toLane="0" via=":632005417_5_0" dir="t" state="m"/>
    <connection from=":632005417_5" to="405545883" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":632005417_3" to="405545883" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":632005417_4" to="-185735864#1" fromLane="0" toLane="1" via=":632005417_6_0" dir="t" state="m"/>
    <connection from=":632005417_6" to="-185735864#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6480797395_0" to="-690717635" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6726061784_0" to="-715690956" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6731830143_0" to="716689195#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6731830145_0" to="-716689195#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6731830145_1" to="716689196" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6731830145_2" to="716689195#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6731830145_3" to="716689195#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6731830145_4" to="-716689195#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6731830145_5" to="716689196" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6731830145_6" to="716689196" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6731830145_7" to="716689195#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6731830145_8" to="-716689195#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6731830152_0" to="-716689195#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6731830152_1" to="405545916#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6731830152_1" to="405545916#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6731830152_1" to="405545916#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":6731830152_1" to="405545916#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":6731830152_5" to="405545916#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6731830152_6" to="405545916#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6731830152_7" to="-716689195#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6731830153_0" to="-716689196" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567640_0" to="-717048165#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567641_0" to="717048165#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6734567641_1" to="717048166" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6734567641_2" to="-717048165#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567641_3" to="-717048165#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6734567641_4" to="717048165#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6734567641_5" to="717048166" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567641_6" to="717048166" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6734567641_7" to="-717048165#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6734567641_8" to="717048165#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567642_0" to="-717048166" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567643_0" to="717048167" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6734567643_1" to="172887972#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6734567643_2" to="-172887972#5" fromLane="0" toLane="0" via=":6734567643_9_0" dir="t" state="m"/>
    <connection from=":6734567643_9" to="-172887972#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567643_3" to="-172887972#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6734567643_4" to="717048167" fromLane="0" toLane="0" via=":6734567643_10_0" dir="l" state="m"/>
    <connection from=":6734567643_10" to="717048167" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6734567643_5" to="172887972#6" fromLane="0" toLane="0" via=":6734567643_11_0" dir="t" state="m"/>
    <connection from=":6734567643_11" to="172887972#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567643_6" to="172887972#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6734567643_7" to="-172887972#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6734567643_8" to="717048167" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6734567649_0" to="-717048167" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600554_0" to="13277551#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6788600554_1" to="723816908#0" fromLane="0" toLane="0" via=":6788600554_9_0" dir="l" state="m"/>
    <connection from=":6788600554_9" to="723816908#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6788600554_2" to="-13277551#0" fromLane="0" toLane="0" via=":6788600554_10_0" dir="t" state="m"/>
    <connection from=":6788600554_10" to="-13277551#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600554_3" to="-13277551#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6788600554_4" to="13277551#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6788600554_5" to="723816908#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600554_6" to="723816908#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6788600554_7" to="-13277551#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6788600554_8" to="13277551#1" fromLane="0" toLane="0" via=":6788600554_11_0" dir="t" state="m"/>
    <connection from=":6788600554_11" to="13277551#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600556_0" to="-723816908#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6788600556_1" to="723816908#2" fromLane="0" toLane="0" via=":6788600556_4_0" dir="t" state="m"/>
    <connection from=":6788600556_4" to="723816908#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600556_2" to="723816908#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6788600556_3" to="-723816908#1" fromLane="0" toLane="0" via=":6788600556_5_0" dir="t" state="m"/>
    <connection from=":6788600556_5" to="-723816908#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600558_0" to="723816908#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6788600558_1" to="-723816908#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6788600558_2" to="-723816908#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600558_3" to="-723816908#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6788600558_4" to="723816908#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6788600558_5" to="-723816908#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6788600558_6" to="-723816908#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6788600558_7" to="-723816908#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6788600558_8" to="723816908#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871539241_0" to="733670650" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871539241_1" to="-43070196#1" fromLane="0" toLane="0" via=":6871539241_4_0" dir="t" state="m"/>
    <connection from=":6871539241_4" to="-43070196#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871539241_2" to="-43070196#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871539241_3" to="733670650" fromLane="0" toLane="0" via=":6871539241_5_0" dir="t" state="m"/>
    <connection from=":6871539241_5" to="733670650" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871539244_0" to="-185735864#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871539244_0" to="-185735864#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6871539244_2" to="185735864#1" fromLane="0" toLane="1" via=":6871539244_6_0" dir="t" state="m"/>
    <connection from=":6871539244_6" to="185735864#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6871539244_3" to="185735864#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871539244_3" to="185735864#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6871539244_5" to="-185735864#0" fromLane="0" toLane="1" via=":6871539244_7_0" dir="t" state="m"/>
    <connection from=":6871539244_7" to="-185735864#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6871539247_0" to="-405545921#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871539247_1" to="405545921#1" fromLane="0" toLane="0" via=":6871539247_4_0" dir="t" state="m"/>
    <connection from=":6871539247_4" to="405545921#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871539247_2" to="405545921#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871539247_3" to="-405545921#0" fromLane="0" toLane="0" via=":6871539247_5_0" dir="t" state="m"/>
    <connection from=":6871539247_5" to="-405545921#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871836457_0" to="299391172#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871836459_0" to="406492897#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871836459_0" to="406492897#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6871836464_0" to="5214242#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871836464_0" to="5214242#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6871836465_0" to="-47449750#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871836465_1" to="47449750#2" fromLane="0" toLane="0" via=":6871836465_4_0" dir="t" state="m"/>
    <connection from=":6871836465_4" to="47449750#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871836465_2" to="47449750#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871836465_3" to="-47449750#1" fromLane="0" toLane="0" via=":6871836465_5_0" dir="t" state="m"/>
    <connection from=":6871836465_5" to="-47449750#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6871836466_0" to="405551581#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6871836466_0" to="405551581#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6871836466_0" to="405551581#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":6939003701_0" to="741201467" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6939003701_1" to="172887972#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6939003701_2" to="-172887972#3" fromLane="0" toLane="0" via=":6939003701_9_0" dir="t" state="m"/>
    <connection from=":6939003701_9" to="-172887972#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6939003701_3" to="-172887972#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6939003701_4" to="741201467" fromLane="0" toLane="0" via=":6939003701_10_0" dir="l" state="m"/>
    <connection from=":6939003701_10" to="741201467" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6939003701_5" to="172887972#4" fromLane="0" toLane="0" via=":6939003701_11_0" dir="t" state="m"/>
    <connection from=":6939003701_11" to="172887972#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6939003701_6" to="172887972#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6939003701_7" to="-172887972#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6939003701_8" to="741201467" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":6939003714_0" to="-741201467" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":933982832_0" to="734347657#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":933982832_0" to="734347657#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":933982832_2" to="734347657#1" fromLane="0" toLane="2" dir="s" state="M"/>

</net>
