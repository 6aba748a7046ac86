<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 01/08/2018 18:39:36 by Netedit Version 0.32.0
<?xml version="1.0" encoding="UTF-8"?>

<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\uwicore\Documents\JUANJE\SUMO\SIMULACIONES\LEVANTE\ESCENARIOS\Alicante-Murcia\Alicante-Murcia_MW_LIMPIO_GR_CRECIENTE_beforeApril16.net.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\uwicore\Documents\JUANJE\SUMO\SIMULACIONES\LEVANTE\ESCENARIOS\Alicante-Murcia\Alicante-Murcia_MW_LIMPIO_GR_CRECIENTE_beforeApril16.net.xml"/>
    </output>

    <processing>
        <no-turnarounds value="true"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="false"/>
        <junctions.corner-detail value="0"/>
        <rectangular-lane-cut value="false"/>
        <walkingareas value="false"/>
    </processing>

</configuration>
-->

<net version="0.27" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-599364.56,-4150651.08" convBoundary="45458.45,44428.19,115832.23,97435.12" origBoundary="-1.870182,37.497160,-0.376788,38.482161" projParameter="+proj=utm +zone=30 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="8.33" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="0"/>
    <type id="highway.living_street" priority="3" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1">
	<restriction vClass="trailer" speed="25"/>
	</type>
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
    <type id="highway.services" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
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

    <edge id=":13829319_0" function="internal">
        <lane id=":13829319_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.55" shape="62930.80,60486.66 62929.94,60486.19 62929.15,60486.21 62928.36,60486.24 62927.49,60485.77"/>
        <lane id=":13829319_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.55" shape="62930.80,60486.66 62930.29,60485.82 62930.29,60485.03 62930.29,60484.24 62929.78,60483.39"/>
        <lane id=":13829319_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.55" shape="62933.08,60484.28 62932.58,60483.43 62932.58,60482.65 62932.57,60481.86 62932.07,60481.01"/>
    </edge>
    <edge id=":13829322_0" function="internal">
        <lane id=":13829322_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="5.55" shape="65372.18,62226.37 65370.75,62225.68 65369.57,62225.61 65368.39,62225.55 65366.93,62224.89"/>
    </edge>
    <edge id=":13829322_1" function="internal">
        <lane id=":13829322_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.57" shape="65374.13,62223.71 65372.44,62222.80 65371.10,62222.55 65369.75,62222.29 65368.06,62221.40"/>
        <lane id=":13829322_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.57" shape="65376.07,62221.04 65374.38,62220.14 65373.03,62219.87 65371.68,62219.62 65369.98,62218.72"/>
    </edge>
    <edge id=":13829363_0" function="internal">
        <lane id=":13829363_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="5.78" shape="72545.99,68073.60 72544.69,68072.53 72544.04,68071.50 72543.38,68070.48 72542.04,68069.48"/>
    </edge>
    <edge id=":13829363_1" function="internal">
        <lane id=":13829363_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.83" shape="72548.44,68071.23 72546.87,68070.03 72546.03,68068.88 72545.20,68067.73 72543.60,68066.57"/>
        <lane id=":13829363_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.83" shape="72550.06,68068.35 72548.46,68067.15 72547.62,68065.98 72546.77,68064.83 72545.16,68063.66"/>
    </edge>
    <edge id=":13830113_0" function="internal">
        <lane id=":13830113_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="21.26" shape="73167.80,68491.45 73162.40,68487.35 73157.38,68484.73 73152.99,68482.80 73149.49,68480.81"/>
    </edge>
    <edge id=":13830113_1" function="internal">
        <lane id=":13830113_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="21.28" shape="73167.80,68491.45 73151.39,68478.03"/>
        <lane id=":13830113_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="21.28" shape="73170.04,68489.03 73153.51,68475.50"/>
    </edge>
    <edge id=":13832113_0" function="internal">
        <lane id=":13832113_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.22" shape="64849.45,61869.91 64849.36,61869.85"/>
        <lane id=":13832113_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.22" shape="64851.27,61867.15 64850.99,61866.98"/>
    </edge>
    <edge id=":13832323_0" function="internal">
        <lane id=":13832323_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="65013.58,61976.41 65012.66,61976.09 65011.89,61976.25 65011.13,61976.42 65010.20,61976.12"/>
        <lane id=":13832323_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="65015.45,61973.69 65014.52,61973.36 65013.74,61973.52 65012.96,61973.68 65012.02,61973.36"/>
    </edge>
    <edge id=":13832464_0" function="internal">
        <lane id=":13832464_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="3.16" shape="104257.72,90853.97 104256.85,90853.62 104256.25,90853.40 104255.63,90853.20 104254.74,90852.94"/>
    </edge>
    <edge id=":13832464_1" function="internal">
        <lane id=":13832464_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.39" shape="104257.88,90850.49 104255.66,90849.77"/>
        <lane id=":13832464_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.39" shape="104258.91,90847.35 104256.58,90846.60"/>
    </edge>
    <edge id=":13832493_0" function="internal">
        <lane id=":13832493_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="9.83" shape="88262.03,77068.44 88260.07,77066.31 88258.47,77065.10 88256.83,77063.91 88254.78,77061.86"/>
    </edge>
    <edge id=":13832493_1" function="internal">
        <lane id=":13832493_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="10.15" shape="88264.63,77066.41 88262.59,77064.21 88260.91,77062.96 88259.25,77061.71 88257.23,77059.50"/>
        <lane id=":13832493_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="10.15" shape="88267.23,77064.37 88265.20,77062.19 88263.52,77060.94 88261.86,77059.70 88259.85,77057.49"/>
    </edge>
    <edge id=":204897487_0" function="internal">
        <lane id=":204897487_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.92" shape="115351.15,95946.28 115348.50,95940.99"/>
    </edge>
    <edge id=":204897487_1" function="internal">
        <lane id=":204897487_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.85" shape="115354.17,95944.97 115352.03,95939.57"/>
        <lane id=":204897487_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.85" shape="115357.20,95943.65 115355.01,95938.17"/>
    </edge>
    <edge id=":231212829_0" function="internal">
        <lane id=":231212829_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="4.66" shape="115203.83,95681.32 115203.28,95680.41 115202.83,95679.81 115202.29,95679.31 115201.43,95678.67"/>
        <lane id=":231212829_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="4.66" shape="115206.68,95679.64 115205.59,95678.74 115204.35,95678.89 115202.97,95679.16 115201.43,95678.67"/>
    </edge>
    <edge id=":231212829_2" function="internal">
        <lane id=":231212829_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.05" shape="115206.68,95679.64 115205.27,95676.94"/>
        <lane id=":231212829_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.05" shape="115209.52,95677.97 115208.11,95675.26"/>
    </edge>
    <edge id=":241897724_0" function="internal">
        <lane id=":241897724_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="0.10" shape="112863.51,92206.31 112863.51,92206.31"/>
    </edge>
    <edge id=":2433743181_0" function="internal">
        <lane id=":2433743181_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="51104.28,48205.72 51103.43,48205.22 51102.64,48205.23 51101.85,48205.24 51101.00,48204.74"/>
        <lane id=":2433743181_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="51106.63,48203.40 51105.78,48202.90 51104.99,48202.91 51104.20,48202.92 51103.35,48202.42"/>
    </edge>
    <edge id=":2433743243_0" function="internal">
        <lane id=":2433743243_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.46" shape="53233.53,50825.79 53232.64,50825.37 53231.85,50825.43 53231.07,50825.50 53230.19,50825.06"/>
        <lane id=":2433743243_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.46" shape="53235.68,50823.28 53232.38,50822.60"/>
    </edge>
    <edge id=":2433743304_0" function="internal">
        <lane id=":2433743304_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.51" shape="59462.71,56570.27 59461.80,56570.02 59461.06,56570.25 59460.32,56570.48 59459.39,56570.27"/>
        <lane id=":2433743304_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.51" shape="59464.41,56567.44 59463.46,56567.17 59462.70,56567.38 59461.93,56567.61 59460.97,56567.37"/>
    </edge>
    <edge id=":2433743491_0" function="internal">
        <lane id=":2433743491_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="55622.46,56317.02 55619.22,56316.00"/>
        <lane id=":2433743491_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="55624.82,56314.72 55621.65,56313.77"/>
    </edge>
    <edge id=":2433743499_0" function="internal">
        <lane id=":2433743499_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="54560.00,53990.29 54559.45,53989.47 54558.74,53989.13 54558.03,53988.79 54557.48,53987.97"/>
        <lane id=":2433743499_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="54563.13,53989.24 54562.58,53988.42 54561.87,53988.08 54561.15,53987.74 54560.61,53986.92"/>
    </edge>
    <edge id=":2442968027_0" function="internal">
        <lane id=":2442968027_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.67" shape="67756.92,65086.25 67754.17,65085.57"/>
        <lane id=":2442968027_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.67" shape="67759.29,65083.96 67756.80,65083.58"/>
    </edge>
    <edge id=":2442968046_0" function="internal">
        <lane id=":2442968046_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.34" shape="70376.70,67313.14 70373.43,67314.04"/>
        <lane id=":2442968046_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.34" shape="70377.42,67309.92 70374.27,67310.85"/>
    </edge>
    <edge id=":2450600561_0" function="internal">
        <lane id=":2450600561_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="9.17" shape="80392.03,71836.28 80389.71,71834.93 80387.96,71834.32 80386.10,71833.97 80383.43,71833.36"/>
    </edge>
    <edge id=":2450600561_1" function="internal">
        <lane id=":2450600561_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="9.66" shape="80393.87,71833.54 80391.36,71832.23 80389.43,71831.76 80387.48,71831.32 80384.91,71830.10"/>
        <lane id=":2450600561_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="9.66" shape="80395.70,71830.79 80393.19,71829.48 80391.26,71829.01 80389.31,71828.57 80386.75,71827.35"/>
    </edge>
    <edge id=":2450600835_0" function="internal">
        <lane id=":2450600835_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.54" shape="78497.92,70563.62 78496.77,70562.05 78496.11,70560.85 78495.34,70559.77 78493.88,70558.54"/>
    </edge>
    <edge id=":2450600835_1" function="internal">
        <lane id=":2450600835_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.14" shape="78500.61,70561.03 78499.02,70559.66 78498.18,70558.44 78497.34,70557.22 78495.76,70555.83"/>
        <lane id=":2450600835_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.14" shape="78502.46,70558.29 78500.88,70556.93 78500.04,70555.72 78499.21,70554.50 78497.64,70553.12"/>
    </edge>
    <edge id=":2451789700_0" function="internal">
        <lane id=":2451789700_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="7.39" shape="91338.13,81255.03 91337.33,81252.98 91336.80,81251.53 91336.04,81250.24 91334.57,81248.66"/>
    </edge>
    <edge id=":2451789700_1" function="internal">
        <lane id=":2451789700_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.03" shape="91341.19,81252.91 91339.71,81251.09 91339.03,81249.57 91338.34,81248.06 91336.84,81246.26"/>
        <lane id=":2451789700_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.03" shape="91343.49,81250.55 91342.00,81248.71 91341.31,81247.19 91340.61,81245.67 91339.11,81243.86"/>
    </edge>
    <edge id=":2451789804_0" function="internal">
        <lane id=":2451789804_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="13.60" shape="85604.69,75071.77 85602.15,75069.68 85599.98,75067.81 85597.42,75065.92 85593.72,75063.82"/>
    </edge>
    <edge id=":2451789804_1" function="internal">
        <lane id=":2451789804_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="13.95" shape="85606.55,75068.86 85603.04,75066.72 85600.88,75064.85 85598.72,75062.99 85595.20,75060.87"/>
        <lane id=":2451789804_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="13.95" shape="85608.09,75065.94 85604.56,75063.79 85602.39,75061.92 85600.22,75060.05 85596.68,75057.93"/>
    </edge>
    <edge id=":2451789953_0" function="internal">
        <lane id=":2451789953_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.51" shape="85328.36,74923.30 85327.33,74921.66 85326.61,74920.51 85325.71,74919.55 85324.14,74918.48"/>
    </edge>
    <edge id=":2451789953_1" function="internal">
        <lane id=":2451789953_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.13" shape="85330.95,74920.54 85329.29,74919.27 85328.39,74918.10 85327.49,74916.92 85325.83,74915.64"/>
        <lane id=":2451789953_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.13" shape="85332.62,74917.70 85330.97,74916.44 85330.07,74915.26 85329.17,74914.09 85327.53,74912.81"/>
    </edge>
    <edge id=":2451790311_0" function="internal">
        <lane id=":2451790311_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="0.10" shape="85723.62,75143.11 85723.62,75143.11"/>
    </edge>
    <edge id=":2451790562_0" function="internal">
        <lane id=":2451790562_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="0.10" shape="88182.64,76997.24 88182.64,76997.24"/>
    </edge>
    <edge id=":2452567914_0" function="internal">
        <lane id=":2452567914_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="1.12" shape="94072.71,83217.27 94072.73,83216.15"/>
    </edge>
    <edge id=":2452567914_1" function="internal">
        <lane id=":2452567914_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.56" shape="94075.64,83215.76 94075.98,83215.27"/>
        <lane id=":2452567914_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.56" shape="94078.58,83214.24 94078.94,83213.82"/>
        <lane id=":2452567914_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.56" shape="94081.51,83212.73 94081.90,83212.37"/>
    </edge>
    <edge id=":2461520220_0" function="internal">
        <lane id=":2461520220_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.55" shape="98114.99,88611.10 98113.46,88608.72"/>
        <lane id=":2461520220_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.55" shape="98117.63,88609.12 98116.26,88606.97"/>
        <lane id=":2461520220_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.55" shape="98120.27,88607.14 98119.06,88605.22"/>
    </edge>
    <edge id=":2461520558_0" function="internal">
        <lane id=":2461520558_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="2.89" shape="100121.98,89417.64 100119.57,89416.04"/>
    </edge>
    <edge id=":2461520558_1" function="internal">
        <lane id=":2461520558_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="100123.97,89415.00 100121.68,89413.14"/>
        <lane id=":2461520558_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="100125.96,89412.37 100123.63,89410.47"/>
        <lane id=":2461520558_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="100127.95,89409.74 100125.57,89407.81"/>
    </edge>
    <edge id=":2462939999_0" function="internal">
        <lane id=":2462939999_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.66" length="3.78" shape="104389.21,90901.32 104388.12,90901.07 104387.36,90900.94 104386.60,90900.86 104385.48,90900.77"/>
    </edge>
    <edge id=":2462939999_1" function="internal">
        <lane id=":2462939999_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.77" shape="104389.98,90898.11 104388.31,90897.73 104387.16,90897.47 104386.04,90897.15 104384.43,90896.57"/>
    </edge>
    <edge id=":2462940276_0" function="internal">
        <lane id=":2462940276_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.28" shape="102091.29,90218.55 102090.95,90218.46"/>
        <lane id=":2462940276_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.28" shape="102092.08,90215.34 102091.82,90215.27"/>
        <lane id=":2462940276_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.28" shape="102092.88,90212.14 102092.68,90212.09"/>
    </edge>
    <edge id=":2462940312_0" function="internal">
        <lane id=":2462940312_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.00" shape="103670.11,90675.31 103667.39,90674.05"/>
        <lane id=":2462940312_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.00" shape="103671.23,90672.20 103668.50,90670.94"/>
    </edge>
    <edge id=":2462940312_2" function="internal">
        <lane id=":2462940312_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.03" shape="103672.52,90668.62 103669.60,90667.83"/>
        <lane id=":2462940312_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.03" shape="103673.64,90665.51 103670.70,90664.72"/>
    </edge>
    <edge id=":2463817134_0" function="internal">
        <lane id=":2463817134_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.01" shape="114914.06,95346.88 114911.62,95345.16"/>
        <lane id=":2463817134_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.01" shape="114916.11,95344.30 114913.64,95342.55"/>
    </edge>
    <edge id=":28923951_0" function="internal">
        <lane id=":28923951_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.98" shape="61453.42,57903.31 61452.87,57899.93 61451.93,57897.68 61451.11,57895.43 61450.92,57892.05"/>
        <lane id=":28923951_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.98" shape="61456.71,57903.17 61456.17,57899.58 61455.25,57897.17 61454.45,57894.77 61454.29,57891.19"/>
    </edge>
    <edge id=":28923951_2" function="internal">
        <lane id=":28923951_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.93" shape="61456.71,57903.17 61456.68,57899.52 61456.89,57897.02 61457.24,57894.53 61457.63,57890.89"/>
        <lane id=":28923951_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.93" shape="61460.01,57903.03 61459.98,57899.50 61460.19,57897.08 61460.54,57894.67 61460.92,57891.15"/>
        <lane id=":28923951_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.93" shape="61463.31,57902.89 61463.28,57899.48 61463.49,57897.15 61463.84,57894.82 61464.21,57891.42"/>
    </edge>
    <edge id=":28923985_0" function="internal">
        <lane id=":28923985_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="60167.82,57005.70 60166.83,57005.66 60166.13,57006.03 60165.42,57006.40 60164.44,57006.34"/>
        <lane id=":28923985_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="60167.82,57005.70 60167.00,57005.17 60166.64,57004.47 60166.30,57003.76 60165.47,57003.21"/>
        <lane id=":28923985_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="60168.81,57002.55 60167.99,57002.03 60167.65,57001.32 60167.32,57000.62 60166.51,57000.08"/>
    </edge>
    <edge id=":28926579_0" function="internal">
        <lane id=":28926579_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.20" shape="62350.65,60009.04 62349.50,60007.60 62348.95,60006.37 62348.31,60005.28 62346.87,60004.29"/>
    </edge>
    <edge id=":28926579_1" function="internal">
        <lane id=":28926579_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="7.64" shape="62353.49,60006.37 62351.79,60005.05 62350.91,60003.74 62350.01,60002.48 62348.24,60001.29"/>
        <lane id=":28926579_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="7.64" shape="62355.08,60003.47 62353.31,60002.12 62352.39,60000.79 62351.44,59999.51 62349.61,59998.29"/>
        <lane id=":28926579_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="7.64" shape="62356.66,60000.58 62354.84,59999.19 62353.87,59997.84 62352.88,59996.53 62350.98,59995.29"/>
    </edge>
    <edge id=":28926611_0" function="internal">
        <lane id=":28926611_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="7.33" shape="61880.47,59783.89 61878.73,59782.63 61877.75,59781.49 61876.81,59780.30 61875.17,59778.89"/>
    </edge>
    <edge id=":28926611_1" function="internal">
        <lane id=":28926611_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.78" shape="61882.14,59781.05 61880.44,59779.96 61879.43,59778.97 61878.73,59777.71 61877.99,59775.81"/>
        <lane id=":28926611_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.78" shape="61883.81,59778.20 61882.68,59777.46 61882.02,59776.78 61881.57,59775.92 61881.08,59774.64"/>
    </edge>
    <edge id=":28926614_0" function="internal">
        <lane id=":28926614_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.25" shape="61761.89,59619.67 61761.73,59619.34"/>
        <lane id=":28926614_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.25" shape="61764.80,59618.12 61764.75,59618.01"/>
    </edge>
    <edge id=":28926617_0" function="internal">
        <lane id=":28926617_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.87" shape="61701.98,59324.55 61702.00,59322.55 61702.41,59321.18 61702.82,59319.81 61702.82,59317.81"/>
        <lane id=":28926617_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.87" shape="61705.25,59324.14 61705.27,59322.13 61705.68,59320.75 61706.09,59319.37 61706.09,59317.37"/>
    </edge>
    <edge id=":28926617_2" function="internal">
        <lane id=":28926617_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.66" shape="61698.61,59323.78 61698.79,59322.12 61699.21,59321.01 61699.55,59319.90 61699.55,59318.26"/>
    </edge>
    <edge id=":28926618_0" function="internal">
        <lane id=":28926618_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.54" shape="61666.53,59008.54 61666.17,59007.62 61665.54,59007.14 61664.92,59006.66 61664.55,59005.74"/>
        <lane id=":28926618_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.54" shape="61669.81,59008.16 61669.45,59007.25 61668.82,59006.77 61668.19,59006.29 61667.83,59005.38"/>
    </edge>
    <edge id=":297842965_0" function="internal">
        <lane id=":297842965_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.53" shape="70965.76,67395.41 70964.79,67395.51 70964.17,67395.97 70963.55,67396.45 70962.58,67396.56"/>
        <lane id=":297842965_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.53" shape="70965.76,67395.41 70964.87,67395.00 70964.43,67394.34 70963.98,67393.70 70963.10,67393.30"/>
        <lane id=":297842965_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.53" shape="70966.33,67392.16 70965.42,67391.74 70964.97,67391.09 70964.51,67390.44 70963.61,67390.04"/>
    </edge>
    <edge id=":311066556_0" function="internal">
        <lane id=":311066556_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.53" shape="61465.75,57441.55 61464.92,57441.04 61464.13,57441.03 61463.34,57441.03 61462.49,57440.53"/>
    </edge>
    <edge id=":40116658_0" function="internal">
        <lane id=":40116658_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="48623.75,46367.89 48622.84,46367.50 48622.06,46367.61 48621.28,46367.72 48620.37,46367.34"/>
        <lane id=":40116658_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="48625.79,46365.30 48624.88,46364.91 48624.10,46365.01 48623.31,46365.12 48622.40,46364.74"/>
    </edge>
    <edge id=":407837860_0" function="internal">
        <lane id=":407837860_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="15.95" shape="96469.22,85877.01 96466.29,85874.47 96462.98,85872.09 96459.57,85869.83 96456.33,85867.65"/>
    </edge>
    <edge id=":407837860_1" function="internal">
        <lane id=":407837860_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="15.95" shape="96469.22,85877.01 96458.71,85865.02"/>
    </edge>
    <edge id=":409724018_0" function="internal">
        <lane id=":409724018_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.89" shape="105205.27,91065.29 105199.38,91065.07"/>
    </edge>
    <edge id=":409724018_1" function="internal">
        <lane id=":409724018_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="9.81" shape="105205.51,91062.00 105195.70,91061.23"/>
        <lane id=":409724018_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="9.81" shape="105205.76,91058.71 105196.02,91057.95"/>
    </edge>
    <edge id=":409724052_0" function="internal">
        <lane id=":409724052_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.28" shape="104921.80,91025.86 104918.63,91025.03"/>
    </edge>
    <edge id=":409724052_1" function="internal">
        <lane id=":409724052_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.31" shape="104924.53,91022.83 104919.32,91021.81"/>
    </edge>
    <edge id=":4468994350_0" function="internal">
        <lane id=":4468994350_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.15" shape="79988.73,71554.80 79988.22,71553.04 79987.83,71551.80 79987.19,71550.74 79985.90,71549.51"/>
    </edge>
    <edge id=":4468994350_1" function="internal">
        <lane id=":4468994350_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.03" shape="79992.00,71552.60 79990.60,71551.13 79989.98,71549.81 79989.36,71548.47 79988.00,71546.96"/>
        <lane id=":4468994350_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.03" shape="79994.15,71550.10 79992.74,71548.62 79992.10,71547.28 79991.48,71545.94 79990.09,71544.41"/>
    </edge>
    <edge id=":4468994369_0" function="internal">
        <lane id=":4468994369_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="5.48" shape="83307.03,74076.86 83305.56,74077.43 83304.70,74078.16 83303.87,74078.96 83302.47,74079.78"/>
    </edge>
    <edge id=":4468994369_1" function="internal">
        <lane id=":4468994369_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.49" shape="83306.26,74073.65 83304.50,74074.34 83303.44,74075.19 83302.38,74076.03 83300.62,74076.71"/>
        <lane id=":4468994369_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.49" shape="83305.49,74070.44 83303.73,74071.13 83302.67,74071.98 83301.61,74072.82 83299.85,74073.50"/>
    </edge>
    <edge id=":504667728_0" function="internal">
        <lane id=":504667728_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="11.44" shape="91723.54,81576.95 91720.66,81575.00 91718.48,81573.79 91716.34,81572.78 91713.57,81571.40"/>
    </edge>
    <edge id=":504667728_1" function="internal">
        <lane id=":504667728_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="54.02" shape="91723.54,81576.95 91680.02,81544.96"/>
    </edge>
    <edge id=":504667728_2" function="internal">
        <lane id=":504667728_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="54.04" shape="91725.48,81574.29 91681.94,81542.25"/>
        <lane id=":504667728_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="54.04" shape="91727.43,81571.62 91683.92,81539.61"/>
    </edge>
    <edge id=":504667734_0" function="internal">
        <lane id=":504667734_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="7.32" shape="85789.40,75158.30 85787.39,75157.53 85785.94,75157.18 85784.45,75157.00 85782.29,75156.69"/>
    </edge>
    <edge id=":504667734_1" function="internal">
        <lane id=":504667734_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.60" shape="85790.71,75155.27 85788.57,75154.55 85787.02,75154.31 85785.47,75154.06 85783.36,75153.28"/>
        <lane id=":504667734_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.60" shape="85792.02,75152.24 85789.91,75151.53 85788.37,75151.30 85786.84,75151.06 85784.76,75150.29"/>
    </edge>
    <edge id=":553497178_0" function="internal">
        <lane id=":553497178_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="5.61" shape="61058.08,57160.69 61056.58,57159.96 61055.58,57159.41 61054.56,57158.90 61053.01,57158.29"/>
    </edge>
    <edge id=":553497178_1" function="internal">
        <lane id=":553497178_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="5.74" shape="61059.29,57157.60 61054.09,57155.18"/>
    </edge>
    <edge id=":673442096_0" function="internal">
        <lane id=":673442096_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="3.53" shape="49246.27,46925.10 49245.39,46924.64 49244.59,46924.67 49243.80,46924.69 49242.93,46924.21"/>
        <lane id=":673442096_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.53" shape="49246.27,46925.10 49245.75,46924.27 49245.74,46923.48 49245.74,46922.69 49245.23,46921.84"/>
        <lane id=":673442096_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.53" shape="49248.51,46922.68 49248.01,46921.86 49248.01,46921.09 49248.02,46920.31 49247.53,46919.47"/>
    </edge>
    <edge id=":703328270_0" function="internal">
        <lane id=":703328270_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="3.74" shape="115289.83,95828.59 115289.75,95827.48 115289.61,95826.73 115289.31,95826.02 115288.76,95825.06"/>
    </edge>
    <edge id=":703328270_1" function="internal">
        <lane id=":703328270_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.76" shape="115293.45,95826.69 115291.61,95823.39"/>
        <lane id=":703328270_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.76" shape="115296.27,95824.97 115294.45,95821.71"/>
    </edge>
    <edge id=":721619926_0" function="internal">
        <lane id=":721619926_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="3.47" shape="53976.39,51726.62 53975.80,51725.88 53975.07,51725.62 53974.33,51725.37 53973.71,51724.64"/>
        <lane id=":721619926_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.47" shape="53976.39,51726.62 53976.71,51723.26"/>
        <lane id=":721619926_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.47" shape="53979.43,51725.33 53979.29,51724.34 53979.59,51723.60 53979.88,51722.86 53979.71,51721.89"/>
    </edge>
    <edge id=":721620146_0" function="internal">
        <lane id=":721620146_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="3.35" shape="56513.85,56845.44 56510.54,56846.24"/>
        <lane id=":721620146_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="56513.85,56845.44 56513.03,56844.97 56512.67,56844.30 56512.31,56843.60 56511.50,56843.09"/>
        <lane id=":721620146_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="56514.63,56842.23 56512.46,56839.93"/>
    </edge>
    <edge id=":787979809_0" function="internal">
        <lane id=":787979809_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="18.06" length="13.56" shape="54690.32,54373.93 54688.80,54370.78 54686.93,54368.14 54684.78,54365.67 54682.39,54363.04"/>
    </edge>
    <edge id=":787979809_1" function="internal">
        <lane id=":787979809_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="13.44" shape="54690.32,54373.93 54685.71,54361.30"/>
    </edge>
    <edge id=":787979812_0" function="internal">
        <lane id=":787979812_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="14.08" shape="54734.07,54498.73 54733.86,54495.11 54733.71,54491.66 54733.30,54488.26 54732.35,54484.81"/>
    </edge>
    <edge id=":787979812_1" function="internal">
        <lane id=":787979812_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="14.08" shape="54737.57,54497.88 54732.35,54484.81"/>
    </edge>
    <edge id=":787979816_0" function="internal">
        <lane id=":787979816_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="18.06" length="13.27" shape="54801.44,54656.44 54799.79,54653.42 54797.85,54650.95 54795.68,54648.62 54793.33,54646.02"/>
    </edge>
    <edge id=":787979816_1" function="internal">
        <lane id=":787979816_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="13.27" shape="54801.44,54656.44 54796.44,54644.15"/>
    </edge>
    <edge id=":787979824_0" function="internal">
        <lane id=":787979824_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.53" shape="54898.95,54874.85 54898.32,54874.08 54897.58,54873.79 54896.84,54873.50 54896.23,54872.72"/>
        <lane id=":787979824_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.53" shape="54898.95,54874.85 54898.80,54873.88 54899.10,54873.15 54899.41,54872.43 54899.28,54871.45"/>
        <lane id=":787979824_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.53" shape="54901.96,54873.51 54901.82,54872.56 54902.13,54871.85 54902.44,54871.13 54902.32,54870.18"/>
    </edge>
    <edge id=":787987523_0" function="internal">
        <lane id=":787987523_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="12.83" shape="54632.75,54226.04 54632.82,54222.60 54632.96,54219.57 54632.79,54216.59 54631.97,54213.32"/>
    </edge>
    <edge id=":787987523_1" function="internal">
        <lane id=":787987523_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="12.82" shape="54636.34,54225.38 54631.97,54213.32"/>
    </edge>
    <edge id=":829440931_0" function="internal">
        <lane id=":829440931_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.66" length="17.78" shape="104553.34,90943.29 104547.65,90942.26 104543.15,90942.05 104539.32,90942.19 104535.66,90942.24"/>
    </edge>
    <edge id=":829440931_1" function="internal">
        <lane id=":829440931_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.73" shape="104553.34,90943.29 104536.18,90938.78"/>
        <lane id=":829440931_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.73" shape="104554.13,90940.09 104537.00,90935.59"/>
    </edge>
    <edge id=":880781293_0" function="internal">
        <lane id=":880781293_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="10.52" shape="96391.36,85785.29 96391.01,85782.21 96390.86,85779.95 96390.31,85777.86 96388.78,85775.29"/>
    </edge>
    <edge id=":880781293_1" function="internal">
        <lane id=":880781293_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="10.49" shape="96394.85,85783.84 96388.78,85775.29"/>
    </edge>
    <edge id=":880781341_0" function="internal">
        <lane id=":880781341_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="19.76" shape="96297.61,85639.31 96294.73,85635.87 96290.83,85632.15 96286.63,85628.77 96282.85,85626.34"/>
    </edge>
    <edge id=":880781341_1" function="internal">
        <lane id=":880781341_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="19.71" shape="96297.61,85639.31 96285.38,85623.85"/>
    </edge>
    <edge id=":gneJ100_0" function="internal">
        <lane id=":gneJ100_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.54" shape="83433.36,74045.40 83432.50,74045.86 83432.09,74046.53 83431.69,74047.21 83430.82,74047.67"/>
        <lane id=":gneJ100_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="83433.36,74045.40 83432.38,74045.36 83431.72,74044.93 83431.06,74044.50 83430.08,74044.46"/>
        <lane id=":gneJ100_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="83432.64,74042.18 83431.65,74042.14 83430.99,74041.71 83430.32,74041.28 83429.34,74041.24"/>
    </edge>
    <edge id=":gneJ102_0" function="internal">
        <lane id=":gneJ102_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.38" shape="83150.68,74100.23 83148.92,74099.54 83147.72,74098.95 83146.49,74098.56 83144.64,74098.47"/>
    </edge>
    <edge id=":gneJ102_1" function="internal">
        <lane id=":gneJ102_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.07" shape="83151.40,74096.50 83149.35,74096.40 83147.97,74095.90 83146.58,74095.37 83144.52,74095.17"/>
        <lane id=":gneJ102_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.07" shape="83151.29,74093.20 83149.24,74093.10 83147.86,74092.60 83146.47,74092.07 83144.41,74091.87"/>
    </edge>
    <edge id=":gneJ104_0" function="internal">
        <lane id=":gneJ104_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.42" shape="82889.29,74069.15 82888.31,74069.20 82887.65,74069.64 82886.99,74070.06 82886.02,74070.09"/>
        <lane id=":gneJ104_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.42" shape="82889.99,74065.92 82886.82,74066.88"/>
    </edge>
    <edge id=":gneJ108_0" function="internal">
        <lane id=":gneJ108_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.55" shape="80540.03,71935.82 80539.10,71935.47 80538.32,71935.61 80537.54,71935.74 80536.62,71935.39"/>
        <lane id=":gneJ108_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="80540.03,71935.82 80539.41,71935.06 80539.30,71934.28 80539.19,71933.49 80538.57,71932.72"/>
        <lane id=":gneJ108_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="80541.96,71933.15 80541.35,71932.39 80541.24,71931.61 80541.13,71930.83 80540.52,71930.06"/>
    </edge>
    <edge id=":gneJ110_0" function="internal">
        <lane id=":gneJ110_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="79794.31,71391.21 79793.40,71390.83 79792.61,71390.94 79791.83,71391.05 79790.92,71390.68"/>
        <lane id=":gneJ110_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="79796.33,71388.60 79795.42,71388.22 79794.64,71388.33 79793.85,71388.44 79792.95,71388.07"/>
    </edge>
    <edge id=":gneJ113_0" function="internal">
        <lane id=":gneJ113_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="78289.06,70427.17 78288.10,70426.98 78287.35,70427.24 78286.61,70427.51 78285.65,70427.32"/>
        <lane id=":gneJ113_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="78290.54,70424.22 78289.57,70424.03 78288.82,70424.29 78288.08,70424.55 78287.11,70424.36"/>
    </edge>
    <edge id=":gneJ115_0" function="internal">
        <lane id=":gneJ115_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="72425.32,68003.35 72424.36,68003.13 72423.61,68003.37 72422.86,68003.61 72421.90,68003.39"/>
        <lane id=":gneJ115_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="72426.88,68000.44 72425.92,68000.22 72425.17,68000.46 72424.41,68000.70 72423.46,68000.48"/>
    </edge>
    <edge id=":gneJ118_0" function="internal">
        <lane id=":gneJ118_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="5.57" shape="70871.91,67383.19 70870.31,67383.28 70869.24,67383.77 70868.17,67384.27 70866.57,67384.40"/>
    </edge>
    <edge id=":gneJ118_1" function="internal">
        <lane id=":gneJ118_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.52" shape="70872.29,67379.91 70870.39,67379.95 70869.09,67380.37 70867.80,67380.79 70865.90,67380.83"/>
        <lane id=":gneJ118_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.52" shape="70872.67,67376.63 70870.77,67376.67 70869.47,67377.09 70868.18,67377.51 70866.28,67377.55"/>
    </edge>
    <edge id=":gneJ12_0" function="internal">
        <lane id=":gneJ12_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="4.70" shape="115442.08,96196.15 115441.90,96194.77 115441.78,96193.82 115441.59,96192.88 115441.24,96191.53"/>
    </edge>
    <edge id=":gneJ12_1" function="internal">
        <lane id=":gneJ12_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.49" shape="115445.53,96194.96 115444.42,96190.65"/>
        <lane id=":gneJ12_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.49" shape="115448.73,96194.16 115447.60,96189.77"/>
    </edge>
    <edge id=":gneJ121_0" function="internal">
        <lane id=":gneJ121_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="4.75" shape="70564.12,67354.40 70562.80,67354.00 70562.00,67353.41 70561.19,67352.81 70559.88,67352.38"/>
    </edge>
    <edge id=":gneJ121_1" function="internal">
        <lane id=":gneJ121_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.76" shape="70565.75,67351.34 70564.11,67350.92 70563.07,67350.28 70562.05,67349.62 70560.42,67349.13"/>
        <lane id=":gneJ121_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.76" shape="70566.14,67348.06 70564.54,67347.64 70563.54,67347.01 70562.54,67346.36 70560.95,67345.87"/>
    </edge>
    <edge id=":gneJ124_0" function="internal">
        <lane id=":gneJ124_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="20.34" shape="68290.94,65507.19 68285.49,65503.40 68280.61,65501.32 68276.31,65500.09 68272.57,65498.90"/>
    </edge>
    <edge id=":gneJ124_1" function="internal">
        <lane id=":gneJ124_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="20.39" shape="68290.94,65507.19 68285.60,65503.03 68281.11,65500.11 68277.34,65497.83 68274.18,65495.62"/>
    </edge>
    <edge id=":gneJ124_2" function="internal">
        <lane id=":gneJ124_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="15.30" shape="68293.08,65504.68 68289.48,65501.95 68286.77,65500.40 68284.05,65498.88 68280.40,65496.20"/>
        <lane id=":gneJ124_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="15.30" shape="68295.23,65502.18 68291.63,65499.44 68288.91,65497.89 68286.19,65496.36 68282.53,65493.68"/>
    </edge>
    <edge id=":gneJ125_0" function="internal">
        <lane id=":gneJ125_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.46" shape="68376.84,65578.63 68375.99,65578.21 68375.23,65578.29 68374.46,65578.37 68373.59,65577.97"/>
        <lane id=":gneJ125_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.46" shape="68376.84,65578.63 68375.74,65575.46"/>
        <lane id=":gneJ125_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.46" shape="68379.06,65576.20 68378.52,65575.36 68378.49,65574.56 68378.44,65573.77 68377.89,65572.95"/>
    </edge>
    <edge id=":gneJ129_0" function="internal">
        <lane id=":gneJ129_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.40" shape="67892.87,65214.29 67891.33,65212.82 67890.66,65211.43 67890.01,65210.00 67888.55,65208.42"/>
    </edge>
    <edge id=":gneJ129_1" function="internal">
        <lane id=":gneJ129_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.95" shape="67895.63,65211.86 67893.89,65210.34 67893.04,65208.93 67892.22,65207.48 67890.58,65205.82"/>
        <lane id=":gneJ129_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.95" shape="67897.66,65209.26 67895.93,65207.73 67895.08,65206.33 67894.25,65204.88 67892.61,65203.22"/>
    </edge>
    <edge id=":gneJ138_0" function="internal">
        <lane id=":gneJ138_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.12" shape="65438.81,62273.14 65435.85,62272.90"/>
        <lane id=":gneJ138_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.12" shape="65438.81,62273.14 65437.80,62270.23"/>
        <lane id=":gneJ138_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.12" shape="65440.97,62270.64 65439.75,62267.57"/>
    </edge>
    <edge id=":gneJ140_0" function="internal">
        <lane id=":gneJ140_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="5.50" shape="65109.50,62048.35 65108.41,62047.16 65107.86,62046.14 65107.29,62045.15 65106.11,62044.09"/>
    </edge>
    <edge id=":gneJ140_1" function="internal">
        <lane id=":gneJ140_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.40" shape="65112.19,62046.10 65110.78,62044.87 65110.07,62043.74 65109.36,62042.60 65107.96,62041.36"/>
        <lane id=":gneJ140_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.40" shape="65114.01,62043.34 65112.61,62042.12 65111.90,62041.00 65111.20,62039.87 65109.81,62038.63"/>
    </edge>
    <edge id=":gneJ148_0" function="internal">
        <lane id=":gneJ148_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.10" shape="62777.28,60336.48 62777.28,60336.48"/>
        <lane id=":gneJ148_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.10" shape="62779.58,60334.12 62779.58,60334.12"/>
    </edge>
    <edge id=":gneJ149_0" function="internal">
        <lane id=":gneJ149_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.29" shape="62669.68,60236.11 62669.48,60235.92"/>
        <lane id=":gneJ149_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.29" shape="62671.91,60233.67 62671.68,60233.46"/>
    </edge>
    <edge id=":gneJ150_0" function="internal">
        <lane id=":gneJ150_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.29" shape="62627.81,60199.89 62627.57,60199.69"/>
        <lane id=":gneJ150_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.29" shape="62629.91,60197.35 62629.71,60197.18"/>
    </edge>
    <edge id=":gneJ151_0" function="internal">
        <lane id=":gneJ151_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="20.20" shape="62493.54,60098.07 62489.82,60095.28 62485.22,60092.00 62480.45,60089.26 62476.20,60088.12"/>
    </edge>
    <edge id=":gneJ151_1" function="internal">
        <lane id=":gneJ151_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="21.19" shape="62493.54,60098.07 62477.40,60084.34"/>
    </edge>
    <edge id=":gneJ151_2" function="internal">
        <lane id=":gneJ151_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="22.06" shape="62496.29,60095.72 62479.30,60081.65"/>
        <lane id=":gneJ151_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="22.06" shape="62498.19,60093.03 62481.21,60078.95"/>
    </edge>
    <edge id=":gneJ160_0" function="internal">
        <lane id=":gneJ160_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="12.87" shape="61602.99,58631.39 61602.31,58627.67 61602.30,58625.04 61602.25,58622.41 61601.46,58618.73"/>
        <lane id=":gneJ160_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="12.87" shape="61606.18,58630.54 61605.49,58626.79 61605.47,58624.13 61605.41,58621.48 61604.61,58617.77"/>
    </edge>
    <edge id=":gneJ160_2" function="internal">
        <lane id=":gneJ160_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.99" shape="61599.71,58631.56 61599.21,58628.46 61599.19,58625.95 61599.08,58623.27 61598.30,58619.69"/>
    </edge>
    <edge id=":gneJ162_0" function="internal">
        <lane id=":gneJ162_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="61461.98,58032.40 61461.63,58031.47 61461.02,58030.97 61460.41,58030.48 61460.07,58029.55"/>
        <lane id=":gneJ162_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="61461.98,58032.40 61462.15,58031.43 61462.66,58030.83 61463.18,58030.23 61463.35,58029.26"/>
        <lane id=":gneJ162_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="61465.26,58032.10 61465.44,58031.13 61465.95,58030.54 61466.47,58029.94 61466.64,58028.97"/>
        <lane id=":gneJ162_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="61468.55,58031.81 61468.72,58030.84 61469.24,58030.25 61469.76,58029.65 61469.93,58028.68"/>
    </edge>
    <edge id=":gneJ164_0" function="internal">
        <lane id=":gneJ164_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="61169.27,57211.09 61168.31,57210.85 61167.56,57211.07 61166.80,57211.30 61165.84,57211.05"/>
    </edge>
    <edge id=":gneJ170_0" function="internal">
        <lane id=":gneJ170_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="6.36" shape="59962.09,56920.38 59960.37,56919.71 59959.07,56919.61 59957.74,56919.58 59955.91,56919.16"/>
    </edge>
    <edge id=":gneJ170_1" function="internal">
        <lane id=":gneJ170_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.10" shape="59963.63,56917.46 59961.69,56916.72 59960.23,56916.59 59958.76,56916.45 59956.82,56915.72"/>
        <lane id=":gneJ170_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.10" shape="59965.17,56914.54 59963.23,56913.81 59961.77,56913.67 59960.30,56913.54 59958.36,56912.80"/>
    </edge>
    <edge id=":gneJ171_0" function="internal">
        <lane id=":gneJ171_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.89" shape="59743.32,56784.01 59742.28,56782.24 59741.63,56780.97 59740.82,56779.83 59739.32,56778.49"/>
    </edge>
    <edge id=":gneJ171_1" function="internal">
        <lane id=":gneJ171_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.53" shape="59746.08,56781.66 59744.51,56780.11 59743.71,56778.77 59742.91,56777.43 59741.34,56775.88"/>
        <lane id=":gneJ171_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.53" shape="59748.11,56779.06 59746.54,56777.51 59745.74,56776.17 59744.94,56774.83 59743.37,56773.28"/>
    </edge>
    <edge id=":gneJ178_0" function="internal">
        <lane id=":gneJ178_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="18.06" length="8.08" shape="56208.90,56737.74 56206.71,56736.85 56205.10,56736.52 56203.45,56736.32 56201.10,56735.81"/>
    </edge>
    <edge id=":gneJ178_1" function="internal">
        <lane id=":gneJ178_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="9.07" shape="56210.35,56734.78 56207.85,56733.85 56206.00,56733.58 56204.15,56733.32 56201.65,56732.39"/>
        <lane id=":gneJ178_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="9.07" shape="56211.79,56731.81 56209.29,56730.88 56207.45,56730.61 56205.60,56730.35 56203.10,56729.42"/>
    </edge>
    <edge id=":gneJ18_0" function="internal">
        <lane id=":gneJ18_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="4.78" shape="115035.74,95465.56 115032.79,95461.79"/>
    </edge>
    <edge id=":gneJ18_1" function="internal">
        <lane id=":gneJ18_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.77" shape="115038.39,95463.10 115035.27,95459.61"/>
        <lane id=":gneJ18_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.77" shape="115040.97,95461.06 115037.75,95457.43"/>
    </edge>
    <edge id=":gneJ180_0" function="internal">
        <lane id=":gneJ180_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="5.56" shape="55940.72,56590.27 55939.58,56589.13 55939.05,56588.08 55938.51,56587.05 55937.32,56585.98"/>
    </edge>
    <edge id=":gneJ180_1" function="internal">
        <lane id=":gneJ180_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.53" shape="55943.46,56587.99 55942.02,56586.75 55941.29,56585.60 55940.55,56584.45 55939.11,56583.21"/>
        <lane id=":gneJ180_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.53" shape="55945.25,56585.22 55943.81,56583.98 55943.08,56582.83 55942.35,56581.68 55940.91,56580.44"/>
    </edge>
    <edge id=":gneJ187_0" function="internal">
        <lane id=":gneJ187_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.39" length="5.74" shape="54869.00,54807.56 54868.25,54806.07 54867.49,54805.20 54866.50,54804.51 54865.05,54803.60"/>
    </edge>
    <edge id=":gneJ187_1" function="internal">
        <lane id=":gneJ187_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="6.59" shape="54872.04,54806.29 54871.07,54804.63 54870.06,54803.69 54869.06,54802.76 54868.09,54801.10"/>
        <lane id=":gneJ187_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="6.59" shape="54875.09,54805.01 54874.11,54803.36 54873.11,54802.42 54872.10,54801.49 54871.13,54799.83"/>
    </edge>
    <edge id=":gneJ189_0" function="internal">
        <lane id=":gneJ189_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="7.15" shape="54600.92,54114.77 54600.52,54112.74 54600.65,54111.25 54600.77,54109.78 54600.34,54107.75"/>
        <lane id=":gneJ189_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="7.15" shape="54604.04,54113.71 54603.63,54111.66 54603.76,54110.16 54603.88,54108.68 54603.44,54106.63"/>
    </edge>
    <edge id=":gneJ189_2" function="internal">
        <lane id=":gneJ189_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="6.32" shape="54597.07,54115.05 54597.48,54113.21 54597.76,54111.91 54597.73,54110.63 54597.23,54108.87"/>
    </edge>
    <edge id=":gneJ195_0" function="internal">
        <lane id=":gneJ195_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="7.27" shape="53887.04,51553.91 53885.85,51552.15 53884.74,51551.17 53883.55,51550.22 53882.14,51548.61"/>
    </edge>
    <edge id=":gneJ195_1" function="internal">
        <lane id=":gneJ195_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.17" shape="53889.94,51552.33 53888.57,51550.38 53887.28,51549.29 53885.99,51548.20 53884.59,51546.26"/>
        <lane id=":gneJ195_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.17" shape="53892.84,51550.75 53891.46,51548.79 53890.17,51547.69 53888.88,51546.60 53887.47,51544.65"/>
    </edge>
    <edge id=":gneJ20_0" function="internal">
        <lane id=":gneJ20_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.12" shape="112984.74,92231.00 112979.93,92229.25"/>
    </edge>
    <edge id=":gneJ20_1" function="internal">
        <lane id=":gneJ20_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.83" shape="112986.00,92227.95 112981.61,92226.09"/>
        <lane id=":gneJ20_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.83" shape="112987.25,92224.89 112982.75,92222.99"/>
    </edge>
    <edge id=":gneJ201_0" function="internal">
        <lane id=":gneJ201_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="5.18" shape="53330.47,50916.16 53330.28,50914.63 53330.04,50913.57 53329.51,50912.66 53328.44,50911.61"/>
    </edge>
    <edge id=":gneJ201_1" function="internal">
        <lane id=":gneJ201_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.25" shape="53334.04,50914.24 53332.84,50912.87 53332.32,50911.67 53331.79,50910.47 53330.60,50909.11"/>
        <lane id=":gneJ201_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.25" shape="53336.19,50911.73 53334.99,50910.36 53334.47,50909.17 53333.94,50907.97 53332.75,50906.60"/>
    </edge>
    <edge id=":gneJ204_0" function="internal">
        <lane id=":gneJ204_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="6.10" shape="52002.22,49107.76 52001.24,49106.25 52000.81,49105.04 52000.32,49103.89 51999.17,49102.55"/>
    </edge>
    <edge id=":gneJ204_1" function="internal">
        <lane id=":gneJ204_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.89" shape="52005.22,49105.72 52003.90,49104.20 52003.29,49102.90 52002.68,49101.60 52001.36,49100.09"/>
        <lane id=":gneJ204_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.89" shape="52007.41,49103.25 52006.09,49101.73 52005.48,49100.43 52004.87,49099.13 52003.55,49097.62"/>
    </edge>
    <edge id=":gneJ206_0" function="internal">
        <lane id=":gneJ206_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="18.06" length="5.60" shape="51577.38,48706.62 51576.16,48705.54 51575.16,48705.01 51574.02,48704.73 51572.38,48704.41"/>
    </edge>
    <edge id=":gneJ206_1" function="internal">
        <lane id=":gneJ206_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.41" shape="51579.73,48704.30 51578.25,48703.15 51577.00,48702.66 51575.76,48702.16 51574.30,48700.98"/>
        <lane id=":gneJ206_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.41" shape="51582.08,48701.99 51580.61,48700.85 51579.36,48700.36 51578.13,48699.87 51576.68,48698.70"/>
    </edge>
    <edge id=":gneJ212_0" function="internal">
        <lane id=":gneJ212_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.72" shape="51259.06,48371.55 51258.10,48369.82 51257.66,48368.49 51257.15,48367.22 51255.98,48365.64"/>
    </edge>
    <edge id=":gneJ212_1" function="internal">
        <lane id=":gneJ212_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.29" shape="51262.11,48369.64 51260.83,48367.93 51260.24,48366.54 51259.67,48365.14 51258.40,48363.41"/>
        <lane id=":gneJ212_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.29" shape="51264.51,48367.38 51263.23,48365.68 51262.66,48364.29 51262.09,48362.89 51260.83,48361.17"/>
    </edge>
    <edge id=":gneJ218_0" function="internal">
        <lane id=":gneJ218_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="5.28" shape="49159.70,46843.54 49158.46,46842.71 49157.37,46842.51 49156.24,46842.37 49154.87,46841.70"/>
    </edge>
    <edge id=":gneJ218_1" function="internal">
        <lane id=":gneJ218_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.27" shape="49162.00,46841.17 49160.52,46840.09 49159.29,46839.65 49158.05,46839.20 49156.59,46838.11"/>
        <lane id=":gneJ218_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.27" shape="49164.30,46838.80 49162.83,46837.73 49161.60,46837.29 49160.37,46836.85 49158.91,46835.76"/>
    </edge>
    <edge id=":gneJ22_0" function="internal">
        <lane id=":gneJ22_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.41" shape="113321.83,92484.87 113317.64,92484.41"/>
        <lane id=":gneJ22_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.41" shape="113321.83,92484.87 113320.22,92482.36"/>
        <lane id=":gneJ22_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.41" shape="113324.46,92482.87 113322.81,92480.31"/>
    </edge>
    <edge id=":gneJ224_0" function="internal">
        <lane id=":gneJ224_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="6.16" shape="48814.55,46528.24 48813.53,46526.73 48813.04,46525.53 48812.46,46524.41 48811.22,46523.13"/>
    </edge>
    <edge id=":gneJ224_1" function="internal">
        <lane id=":gneJ224_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.93" shape="48817.44,46526.05 48816.04,46524.58 48815.37,46523.31 48814.70,46522.04 48813.30,46520.57"/>
        <lane id=":gneJ224_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.93" shape="48819.52,46523.48 48818.12,46522.02 48817.45,46520.75 48816.78,46519.47 48815.38,46518.01"/>
    </edge>
    <edge id=":gneJ230_0" function="internal">
        <lane id=":gneJ230_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="5.48" shape="46704.04,44701.83 46702.64,44701.10 46701.56,44700.85 46700.40,44700.92 46698.79,44701.11"/>
    </edge>
    <edge id=":gneJ230_1" function="internal">
        <lane id=":gneJ230_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.41" shape="46705.77,44699.01 46704.05,44698.27 46702.72,44698.12 46701.39,44697.97 46699.68,44697.22"/>
        <lane id=":gneJ230_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.41" shape="46707.49,44696.20 46705.77,44695.45 46704.44,44695.30 46703.11,44695.15 46701.40,44694.41"/>
    </edge>
    <edge id=":gneJ231_0" function="internal">
        <lane id=":gneJ231_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="3.55" shape="46811.00,44780.82 46810.12,44780.38 46809.34,44780.44 46808.55,44780.51 46807.67,44780.07"/>
        <lane id=":gneJ231_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="46811.00,44780.82 46810.46,44779.99 46810.43,44779.21 46810.40,44778.42 46809.86,44777.60"/>
        <lane id=":gneJ231_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="46813.20,44778.36 46812.66,44777.53 46812.62,44776.74 46812.58,44775.95 46812.04,44775.12"/>
    </edge>
    <edge id=":gneJ235_0" function="internal">
        <lane id=":gneJ235_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="4.98" shape="46546.81,44626.02 46545.71,44625.04 46545.10,44624.15 46544.44,44623.38 46543.17,44622.75"/>
    </edge>
    <edge id=":gneJ235_1" function="internal">
        <lane id=":gneJ235_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.19" shape="46549.30,44622.93 46547.68,44622.15 46546.73,44621.27 46545.79,44620.38 46544.17,44619.60"/>
        <lane id=":gneJ235_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="6.19" shape="46550.28,44619.78 46548.66,44619.01 46547.72,44618.12 46546.78,44617.23 46545.16,44616.45"/>
    </edge>
    <edge id=":gneJ237_0" function="internal">
        <lane id=":gneJ237_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="46397.52,44578.37 46396.53,44578.43 46395.88,44578.87 46395.22,44579.31 46394.24,44579.36"/>
        <lane id=":gneJ237_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="46398.20,44575.14 46397.22,44575.20 46396.56,44575.64 46395.91,44576.08 46394.93,44576.13"/>
    </edge>
    <edge id=":gneJ242_0" function="internal">
        <lane id=":gneJ242_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="4.56" shape="110253.86,92181.12 110252.55,92181.31 110251.71,92181.71 110250.89,92182.21 110249.63,92182.70"/>
    </edge>
    <edge id=":gneJ242_1" function="internal">
        <lane id=":gneJ242_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.76" shape="110253.76,92177.82 110252.08,92178.11 110250.99,92178.65 110249.89,92179.17 110248.21,92179.39"/>
        <lane id=":gneJ242_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5.76" shape="110253.66,92174.53 110252.02,92174.81 110250.95,92175.35 110249.88,92175.87 110248.24,92176.09"/>
    </edge>
    <edge id=":gneJ243_0" function="internal">
        <lane id=":gneJ243_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.52" shape="110406.38,92171.26 110405.45,92171.62 110404.94,92172.23 110404.44,92172.84 110403.50,92173.17"/>
        <lane id=":gneJ243_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.52" shape="110406.38,92171.26 110405.42,92171.10 110404.82,92170.59 110404.23,92170.07 110403.26,92169.88"/>
        <lane id=":gneJ243_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.52" shape="110406.05,92167.98 110405.11,92167.82 110404.54,92167.30 110403.96,92166.78 110403.02,92166.59"/>
    </edge>
    <edge id=":gneJ251_0" function="internal">
        <lane id=":gneJ251_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="5.39" shape="109734.03,92115.43 109732.76,92114.45 109731.96,92113.64 109731.09,92112.99 109729.63,92112.44"/>
    </edge>
    <edge id=":gneJ251_1" function="internal">
        <lane id=":gneJ251_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.39" shape="109735.96,92112.38 109734.24,92111.67 109733.21,92110.81 109732.18,92109.96 109730.46,92109.25"/>
        <lane id=":gneJ251_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6.39" shape="109736.79,92109.19 109735.07,92108.47 109734.04,92107.62 109733.01,92106.77 109731.29,92106.05"/>
    </edge>
    <edge id=":gneJ255_0" function="internal">
        <lane id=":gneJ255_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="109560.69,92053.93 109559.71,92053.80 109558.98,92054.11 109558.26,92054.42 109557.28,92054.30"/>
        <lane id=":gneJ255_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="109561.95,92050.88 109560.98,92050.75 109560.25,92051.06 109559.52,92051.38 109558.55,92051.25"/>
    </edge>
    <edge id=":gneJ26_0" function="internal">
        <lane id=":gneJ26_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="2.96" shape="112650.89,92107.90 112650.15,92107.43 112649.71,92107.02 112649.26,92106.61 112648.51,92106.17"/>
    </edge>
    <edge id=":gneJ26_1" function="internal">
        <lane id=":gneJ26_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.06" shape="112652.63,92104.57 112649.95,92103.20"/>
        <lane id=":gneJ26_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.06" shape="112654.17,92101.65 112651.40,92100.23"/>
    </edge>
    <edge id=":gneJ262_0" function="internal">
        <lane id=":gneJ262_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="0.10" shape="110327.09,92178.11 110327.09,92178.11"/>
        <lane id=":gneJ262_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="110326.93,92174.81 110326.93,92174.81"/>
        <lane id=":gneJ262_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="110326.77,92171.51 110326.77,92171.51"/>
    </edge>
    <edge id=":gneJ263_0" function="internal">
        <lane id=":gneJ263_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.28" shape="105090.68,91054.65 105090.40,91054.60"/>
    </edge>
    <edge id=":gneJ264_0" function="internal">
        <lane id=":gneJ264_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="0.56" shape="100157.34,89444.37 100157.23,89444.28"/>
        <lane id=":gneJ264_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.56" shape="100159.55,89441.91 100159.22,89441.65"/>
        <lane id=":gneJ264_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.56" shape="100161.75,89439.46 100161.21,89439.01"/>
        <lane id=":gneJ264_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.56" shape="100163.96,89437.01 100163.20,89436.38"/>
    </edge>
    <edge id=":gneJ265_0" function="internal">
        <lane id=":gneJ265_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="0.26" shape="91530.66,81432.30 91530.59,81432.27 91530.54,81432.25 91530.49,81432.24 91530.42,81432.22"/>
    </edge>
    <edge id=":gneJ266_0" function="internal">
        <lane id=":gneJ266_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="0.30" shape="83272.43,74096.92 83272.19,74097.10"/>
    </edge>
    <edge id=":gneJ267_0" function="internal">
        <lane id=":gneJ267_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="73066.00,68416.85 73066.00,68416.85"/>
    </edge>
    <edge id=":gneJ268_0" function="internal">
        <lane id=":gneJ268_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="0.10" shape="70779.97,67391.12 70779.97,67391.12"/>
    </edge>
    <edge id=":gneJ269_0" function="internal">
        <lane id=":gneJ269_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="0.30" shape="65278.93,62164.23 65278.69,62164.05"/>
    </edge>
    <edge id=":gneJ270_0" function="internal">
        <lane id=":gneJ270_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.39" length="0.46" shape="62401.65,60032.76 62401.39,60032.61"/>
        <lane id=":gneJ270_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.39" length="0.46" shape="62403.38,60029.95 62402.98,60029.72"/>
        <lane id=":gneJ270_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.39" length="0.46" shape="62405.10,60027.14 62404.56,60026.83"/>
    </edge>
    <edge id=":gneJ271_0" function="internal">
        <lane id=":gneJ271_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.66" length="3.55" shape="61852.54,59761.35 61851.62,59761.01 61850.84,59761.15 61850.07,59761.30 61849.14,59760.96"/>
        <lane id=":gneJ271_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.66" length="3.55" shape="61852.54,59761.35 61851.92,59760.59 61851.80,59759.81 61851.68,59759.03 61851.05,59758.27"/>
    </edge>
    <edge id=":gneJ274_0" function="internal">
        <lane id=":gneJ274_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.29" shape="55106.31,55380.00 55106.22,55379.75"/>
        <lane id=":gneJ274_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.29" shape="55109.41,55378.87 55109.30,55378.58"/>
    </edge>
    <edge id=":gneJ275_0" function="internal">
        <lane id=":gneJ275_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.10" shape="47119.04,45056.79 47119.04,45056.79"/>
        <lane id=":gneJ275_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="0.10" shape="47121.24,45054.33 47121.24,45054.33"/>
    </edge>
    <edge id=":gneJ276_0" function="internal">
        <lane id=":gneJ276_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="0.30" shape="47018.68,44966.51 47018.46,44966.31"/>
        <lane id=":gneJ276_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="0.30" shape="47020.88,44964.05 47020.66,44963.85"/>
    </edge>
    <edge id=":gneJ277_0" function="internal">
        <lane id=":gneJ277_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="115501.68,96599.94 115501.63,96599.65"/>
        <lane id=":gneJ277_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="115504.93,96599.35 115504.88,96599.06"/>
    </edge>
    <edge id=":gneJ278_0" function="internal">
        <lane id=":gneJ278_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.10" shape="115115.22,95859.45 115115.22,95859.45"/>
    </edge>
    <edge id=":gneJ279_0" function="internal">
        <lane id=":gneJ279_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.44" shape="115164.06,95837.65 115164.04,95837.78 115164.04,95837.87 115164.04,95837.96 115164.06,95838.09"/>
    </edge>
    <edge id=":gneJ28_0" function="internal">
        <lane id=":gneJ28_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.99" shape="112494.57,92028.54 112491.96,92027.15"/>
        <lane id=":gneJ28_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.99" shape="112495.99,92025.57 112493.31,92024.14"/>
    </edge>
    <edge id=":gneJ280_0" function="internal">
        <lane id=":gneJ280_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="115134.68,95778.42 115134.90,95778.62"/>
    </edge>
    <edge id=":gneJ281_0" function="internal">
        <lane id=":gneJ281_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.10" shape="115126.21,95652.63 115126.21,95652.63"/>
    </edge>
    <edge id=":gneJ282_0" function="internal">
        <lane id=":gneJ282_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="114555.14,95062.66 114555.14,95062.66"/>
        <lane id=":gneJ282_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="114557.46,95060.32 114557.46,95060.32"/>
    </edge>
    <edge id=":gneJ283_0" function="internal">
        <lane id=":gneJ283_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="112695.55,92160.32 112695.53,92160.02"/>
    </edge>
    <edge id=":gneJ284_0" function="internal">
        <lane id=":gneJ284_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="112432.45,92001.26 112432.45,92001.26"/>
        <lane id=":gneJ284_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="112433.75,91998.22 112433.75,91998.22"/>
    </edge>
    <edge id=":gneJ285_0" function="internal">
        <lane id=":gneJ285_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.30" shape="104465.89,90964.57 104465.63,90964.73"/>
    </edge>
    <edge id=":gneJ286_0" function="internal">
        <lane id=":gneJ286_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="104344.61,91134.45 104344.54,91134.16"/>
        <lane id=":gneJ286_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="104347.84,91133.77 104347.77,91133.47"/>
    </edge>
    <edge id=":gneJ287_0" function="internal">
        <lane id=":gneJ287_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.23" shape="99906.63,89361.64 99906.41,89361.70"/>
    </edge>
    <edge id=":gneJ288_0" function="internal">
        <lane id=":gneJ288_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="99685.83,89233.81 99685.53,89233.75"/>
        <lane id=":gneJ288_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="99686.56,89230.59 99686.26,89230.53"/>
        <lane id=":gneJ288_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="99687.28,89227.37 99686.99,89227.31"/>
    </edge>
    <edge id=":gneJ289_0" function="internal">
        <lane id=":gneJ289_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="99519.48,89216.19 99519.48,89216.19"/>
    </edge>
    <edge id=":gneJ29_0" function="internal">
        <lane id=":gneJ29_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.49" shape="105371.40,91063.81 105368.60,91067.34"/>
        <lane id=":gneJ29_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.49" shape="105371.40,91063.81 105368.41,91064.04"/>
        <lane id=":gneJ29_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.49" shape="105371.19,91060.52 105368.22,91060.75"/>
    </edge>
    <edge id=":gneJ290_0" function="internal">
        <lane id=":gneJ290_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.30" shape="96401.59,85844.64 96401.29,85844.58"/>
    </edge>
    <edge id=":gneJ291_0" function="internal">
        <lane id=":gneJ291_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="96375.78,85820.75 96376.06,85820.65"/>
    </edge>
    <edge id=":gneJ292_0" function="internal">
        <lane id=":gneJ292_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.10" shape="96244.18,85618.52 96244.18,85618.52"/>
    </edge>
    <edge id=":gneJ293_0" function="internal">
        <lane id=":gneJ293_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="96425.42,85811.41 96425.24,85811.18"/>
        <lane id=":gneJ293_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="96428.01,85809.37 96427.83,85809.13"/>
        <lane id=":gneJ293_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="96430.60,85807.32 96430.42,85807.09"/>
    </edge>
    <edge id=":gneJ294_0" function="internal">
        <lane id=":gneJ294_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="92472.45,82121.40 92472.45,82121.40"/>
        <lane id=":gneJ294_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="92473.39,82118.24 92473.39,82118.24"/>
    </edge>
    <edge id=":gneJ295_0" function="internal">
        <lane id=":gneJ295_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="92423.36,82013.39 92423.36,82013.39"/>
        <lane id=":gneJ295_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="92424.84,82010.43 92424.84,82010.43"/>
    </edge>
    <edge id=":gneJ296_0" function="internal">
        <lane id=":gneJ296_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.10" shape="91630.49,81548.90 91630.49,81548.90"/>
    </edge>
    <edge id=":gneJ297_0" function="internal">
        <lane id=":gneJ297_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.10" shape="91488.24,81441.41 91488.24,81441.41"/>
    </edge>
    <edge id=":gneJ298_0" function="internal">
        <lane id=":gneJ298_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="91440.46,81391.78 91440.46,81391.78"/>
    </edge>
    <edge id=":gneJ299_0" function="internal">
        <lane id=":gneJ299_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="91535.66,81425.20 91535.66,81425.20"/>
        <lane id=":gneJ299_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="91537.74,81422.64 91537.74,81422.64"/>
    </edge>
    <edge id=":gneJ300_0" function="internal">
        <lane id=":gneJ300_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="88149.18,76912.17 88149.18,76912.17"/>
        <lane id=":gneJ300_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="88151.86,76910.25 88151.86,76910.25"/>
    </edge>
    <edge id=":gneJ301_0" function="internal">
        <lane id=":gneJ301_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.10" shape="88154.63,76982.82 88154.63,76982.82"/>
    </edge>
    <edge id=":gneJ302_0" function="internal">
        <lane id=":gneJ302_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="88075.45,76876.87 88075.47,76876.57"/>
    </edge>
    <edge id=":gneJ303_0" function="internal">
        <lane id=":gneJ303_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.30" shape="83258.08,74114.56 83257.92,74114.82"/>
    </edge>
    <edge id=":gneJ304_0" function="internal">
        <lane id=":gneJ304_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="83203.02,74120.53 83202.78,74120.35"/>
    </edge>
    <edge id=":gneJ305_0" function="internal">
        <lane id=":gneJ305_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="83213.83,74090.63 83213.83,74090.63"/>
        <lane id=":gneJ305_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="83213.43,74087.35 83213.43,74087.35"/>
    </edge>
    <edge id=":gneJ306_0" function="internal">
        <lane id=":gneJ306_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="80294.82,71773.43 80294.58,71773.26"/>
        <lane id=":gneJ306_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="80296.69,71770.70 80296.44,71770.53"/>
    </edge>
    <edge id=":gneJ307_0" function="internal">
        <lane id=":gneJ307_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.30" shape="80265.87,71802.90 80265.57,71802.96"/>
    </edge>
    <edge id=":gneJ308_0" function="internal">
        <lane id=":gneJ308_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="80050.57,71639.63 80050.57,71639.63"/>
    </edge>
    <edge id=":gneJ309_0" function="internal">
        <lane id=":gneJ309_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="78562.08,70654.65 78562.08,70654.65"/>
    </edge>
    <edge id=":gneJ310_0" function="internal">
        <lane id=":gneJ310_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="78759.25,70740.28 78758.99,70740.12"/>
        <lane id=":gneJ310_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.30" shape="78761.03,70737.50 78760.77,70737.34"/>
    </edge>
    <edge id=":gneJ311_0" function="internal">
        <lane id=":gneJ311_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.30" shape="70771.24,67402.03 70771.10,67402.29"/>
    </edge>
    <edge id=":gneJ312_0" function="internal">
        <lane id=":gneJ312_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="70810.29,67374.37 70810.29,67374.37"/>
        <lane id=":gneJ312_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="70810.67,67371.09 70810.67,67371.09"/>
    </edge>
    <edge id=":gneJ313_0" function="internal">
        <lane id=":gneJ313_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="70707.39,67387.51 70707.15,67387.35"/>
    </edge>
    <edge id=":gneJ314_0" function="internal">
        <lane id=":gneJ314_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.30" shape="68232.87,65490.34 68232.57,65490.32"/>
    </edge>
    <edge id=":gneJ315_0" function="internal">
        <lane id=":gneJ315_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="68188.16,65455.47 68188.16,65455.17"/>
    </edge>
    <edge id=":gneJ316_0" function="internal">
        <lane id=":gneJ316_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="8.33" length="0.10" shape="68027.36,65343.78 68027.36,65343.78"/>
    </edge>
    <edge id=":gneJ317_0" function="internal">
        <lane id=":gneJ317_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.21" shape="67984.15,65300.35 67984.14,65300.28 67984.13,65300.24 67984.11,65300.20 67984.09,65300.14"/>
    </edge>
    <edge id=":gneJ318_0" function="internal">
        <lane id=":gneJ318_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="68087.55,65344.72 68087.55,65344.72"/>
        <lane id=":gneJ318_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="68089.49,65342.06 68089.49,65342.06"/>
    </edge>
    <edge id=":gneJ319_0" function="internal">
        <lane id=":gneJ319_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="65469.23,62299.38 65469.23,62299.38"/>
        <lane id=":gneJ319_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="65471.39,62296.88 65471.39,62296.88"/>
    </edge>
    <edge id=":gneJ320_0" function="internal">
        <lane id=":gneJ320_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.30" shape="65220.58,62165.96 65220.34,62166.14"/>
    </edge>
    <edge id=":gneJ321_0" function="internal">
        <lane id=":gneJ321_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="65182.27,62134.50 65182.15,62134.22"/>
    </edge>
    <edge id=":gneJ322_0" function="internal">
        <lane id=":gneJ322_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="0.10" shape="62441.89,60307.04 62441.89,60307.04"/>
    </edge>
    <edge id=":gneJ323_0" function="internal">
        <lane id=":gneJ323_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="62504.21,60279.59 62504.33,60279.87"/>
    </edge>
    <edge id=":gneJ324_0" function="internal">
        <lane id=":gneJ324_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.10" shape="62430.96,60207.19 62430.96,60207.19"/>
    </edge>
    <edge id=":gneJ325_0" function="internal">
        <lane id=":gneJ325_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="62378.32,60262.07 62378.32,60262.07"/>
    </edge>
    <edge id=":gneJ326_0" function="internal">
        <lane id=":gneJ326_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="62266.88,59964.11 62265.93,59963.96 62265.20,59964.25 62264.48,59964.55 62263.51,59964.41"/>
        <lane id=":gneJ326_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="62268.26,59961.11 62267.29,59960.95 62266.55,59961.24 62265.82,59961.54 62264.84,59961.39"/>
        <lane id=":gneJ326_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.55" shape="62269.63,59958.11 62268.64,59957.94 62267.90,59958.23 62267.16,59958.52 62266.17,59958.37"/>
    </edge>
    <edge id=":gneJ332_0" function="internal">
        <lane id=":gneJ332_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.61" length="4.97" shape="62833.89,60395.71 62832.70,60394.92 62831.66,60394.71 62830.62,60394.50 62829.44,60393.71"/>
    </edge>
    <edge id=":gneJ332_1" function="internal">
        <lane id=":gneJ332_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="5.74" shape="62836.18,60393.33 62834.81,60392.31 62833.69,60391.84 62832.58,60391.36 62831.28,60390.28"/>
        <lane id=":gneJ332_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="5.74" shape="62838.47,60390.95 62837.14,60389.96 62836.04,60389.53 62834.96,60389.07 62833.69,60388.02"/>
    </edge>
    <edge id=":gneJ334_0" function="internal">
        <lane id=":gneJ334_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="13.81" shape="62774.83,60339.82 62772.07,60337.64 62769.12,60336.10 62766.00,60334.82 62762.70,60333.40"/>
    </edge>
    <edge id=":gneJ334_1" function="internal">
        <lane id=":gneJ334_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="13.81" shape="62774.83,60339.82 62764.73,60330.41"/>
    </edge>
    <edge id=":gneJ335_0" function="internal">
        <lane id=":gneJ335_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="5.65" shape="62667.47,60245.61 62667.19,60243.95 62666.93,60242.78 62666.37,60241.78 62665.22,60240.63"/>
    </edge>
    <edge id=":gneJ335_1" function="internal">
        <lane id=":gneJ335_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="6.68" shape="62670.95,60243.68 62669.72,60242.17 62669.19,60240.87 62668.65,60239.59 62667.37,60238.12"/>
    </edge>
    <edge id=":gneJ337_0" function="internal">
        <lane id=":gneJ337_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="3.54" shape="62625.92,60202.45 62625.03,60202.02 62624.25,60202.09 62623.46,60202.16 62622.58,60201.73"/>
    </edge>
    <edge id=":gneJ339_0" function="internal">
        <lane id=":gneJ339_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61533.33,58429.94 61533.33,58429.94"/>
        <lane id=":gneJ339_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61536.46,58428.91 61536.46,58428.91"/>
        <lane id=":gneJ339_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61539.59,58427.88 61539.59,58427.88"/>
    </edge>
    <edge id=":gneJ34_0" function="internal">
        <lane id=":gneJ34_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" shape="103998.18,90774.33 103995.33,90773.44"/>
        <lane id=":gneJ34_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" shape="103999.20,90771.19 103996.32,90770.29"/>
    </edge>
    <edge id=":gneJ340_0" function="internal">
        <lane id=":gneJ340_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61456.96,57517.49 61456.96,57517.49"/>
        <lane id=":gneJ340_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61460.10,57516.49 61460.10,57516.49"/>
    </edge>
    <edge id=":gneJ341_0" function="internal">
        <lane id=":gneJ341_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61519.07,57505.36 61519.07,57505.36"/>
        <lane id=":gneJ341_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="61521.57,57503.20 61521.57,57503.20"/>
    </edge>
    <edge id=":gneJ342_0" function="internal">
        <lane id=":gneJ342_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.21" shape="60913.22,57112.85 60913.12,57112.83"/>
        <lane id=":gneJ342_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.21" shape="60913.99,57109.64 60913.67,57109.58"/>
    </edge>
    <edge id=":gneJ343_0" function="internal">
        <lane id=":gneJ343_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.10" shape="59834.33,56893.84 59834.33,56893.84"/>
    </edge>
    <edge id=":gneJ344_0" function="internal">
        <lane id=":gneJ344_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="59767.85,56830.07 59767.79,56829.77"/>
    </edge>
    <edge id=":gneJ345_0" function="internal">
        <lane id=":gneJ345_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="57673.12,56808.16 57673.12,56808.16"/>
        <lane id=":gneJ345_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="57672.38,56804.94 57672.38,56804.94"/>
    </edge>
    <edge id=":gneJ346_0" function="internal">
        <lane id=":gneJ346_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.10" shape="56104.93,56732.54 56104.93,56732.54"/>
    </edge>
    <edge id=":gneJ347_0" function="internal">
        <lane id=":gneJ347_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="56036.72,56683.54 56036.72,56683.54"/>
    </edge>
    <edge id=":gneJ348_0" function="internal">
        <lane id=":gneJ348_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="55283.14,55831.73 55283.14,55831.73"/>
        <lane id=":gneJ348_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="55286.14,55830.35 55286.14,55830.35"/>
    </edge>
    <edge id=":gneJ349_0" function="internal">
        <lane id=":gneJ349_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.30" shape="54742.03,54595.55 54741.77,54595.39"/>
    </edge>
    <edge id=":gneJ350_0" function="internal">
        <lane id=":gneJ350_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="54720.85,54533.91 54721.01,54533.67"/>
    </edge>
    <edge id=":gneJ351_0" function="internal">
        <lane id=":gneJ351_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.64" shape="54643.65,54346.66 54643.46,54346.64 54643.33,54346.64 54643.20,54346.66 54643.02,54346.71"/>
    </edge>
    <edge id=":gneJ352_0" function="internal">
        <lane id=":gneJ352_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="54631.48,54284.54 54631.50,54284.24"/>
    </edge>
    <edge id=":gneJ353_0" function="internal">
        <lane id=":gneJ353_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="54189.50,52520.22 54189.50,52520.22"/>
        <lane id=":gneJ353_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="54192.74,52519.62 54192.74,52519.62"/>
    </edge>
    <edge id=":gneJ354_0" function="internal">
        <lane id=":gneJ354_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.10" shape="53730.27,51378.44 53730.27,51378.44"/>
    </edge>
    <edge id=":gneJ355_0" function="internal">
        <lane id=":gneJ355_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="53521.76,51138.90 53521.76,51138.90"/>
    </edge>
    <edge id=":gneJ356_0" function="internal">
        <lane id=":gneJ356_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="47557.47,45437.78 47557.47,45437.78"/>
        <lane id=":gneJ356_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.10" shape="47559.59,45435.26 47559.59,45435.26"/>
    </edge>
    <edge id=":gneJ357_0" function="internal">
        <lane id=":gneJ357_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="0.30" shape="46610.62,44691.84 46610.32,44691.92"/>
    </edge>
    <edge id=":gneJ358_0" function="internal">
        <lane id=":gneJ358_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="46574.05,44659.34 46573.93,44659.06"/>
    </edge>
    <edge id=":gneJ366_0" function="internal">
        <lane id=":gneJ366_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="13.28" shape="68180.50,65423.87 68178.73,65420.83 68177.18,65418.04 68175.38,65415.47 68172.86,65413.13"/>
    </edge>
    <edge id=":gneJ366_1" function="internal">
        <lane id=":gneJ366_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="13.27" shape="68183.21,65421.45 68172.86,65413.13"/>
    </edge>
    <edge id=":gneJ367_0" function="internal">
        <lane id=":gneJ367_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="12.50" length="12.47" shape="68072.92,65339.36 68070.07,65337.67 68067.37,65336.74 68064.53,65336.09 68061.25,65335.27"/>
    </edge>
    <edge id=":gneJ367_1" function="internal">
        <lane id=":gneJ367_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="12.46" shape="68072.92,65339.36 68062.88,65331.99"/>
    </edge>
    <edge id=":gneJ370_0" function="internal">
        <lane id=":gneJ370_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="11.84" shape="67965.97,65268.60 67964.21,65265.83 67962.82,65263.52 67961.19,65261.44 67958.72,65259.38"/>
    </edge>
    <edge id=":gneJ370_1" function="internal">
        <lane id=":gneJ370_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="29.16" length="11.83" shape="67968.56,65265.96 67958.72,65259.38"/>
    </edge>
    <edge id=":gneJ39_0" function="internal">
        <lane id=":gneJ39_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" shape="103570.05,90636.02 103567.22,90635.07"/>
        <lane id=":gneJ39_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" shape="103571.16,90632.91 103568.31,90631.96"/>
        <lane id=":gneJ39_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" shape="103572.26,90629.80 103569.40,90628.85"/>
    </edge>
    <edge id=":gneJ41_0" function="internal">
        <lane id=":gneJ41_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.43" shape="100260.90,89541.24 100256.12,89541.68"/>
        <lane id=":gneJ41_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.43" shape="100260.90,89541.24 100260.21,89540.66 100259.68,89540.32 100259.15,89539.98 100258.48,89539.37"/>
        <lane id=":gneJ41_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.43" shape="100263.20,89538.88 100262.53,89538.31 100262.01,89537.99 100261.50,89537.66 100260.84,89537.07"/>
        <lane id=":gneJ41_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.43" shape="100265.50,89536.51 100264.85,89535.96 100264.34,89535.65 100263.84,89535.33 100263.21,89534.77"/>
    </edge>
    <edge id=":gneJ45_0" function="internal">
        <lane id=":gneJ45_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="3.26" shape="98758.11,88945.50 98757.20,88945.17 98756.57,88944.97 98755.93,88944.82 98754.98,88944.64"/>
    </edge>
    <edge id=":gneJ45_1" function="internal">
        <lane id=":gneJ45_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="4.12" shape="98759.35,88942.21 98755.60,88941.39"/>
        <lane id=":gneJ45_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="4.12" shape="98760.25,88939.04 98756.22,88938.15"/>
        <lane id=":gneJ45_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="4.12" shape="98761.14,88935.86 98756.84,88934.91"/>
    </edge>
    <edge id=":gneJ48_0" function="internal">
        <lane id=":gneJ48_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="96952.03,86396.86 96947.62,86395.43"/>
        <lane id=":gneJ48_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="96952.03,86396.86 96951.76,86396.11 96951.44,86395.66 96951.09,86395.21 96950.78,86394.48"/>
        <lane id=":gneJ48_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="96955.25,86396.11 96954.96,86395.30 96954.63,86394.81 96954.27,86394.31 96953.93,86393.52"/>
        <lane id=":gneJ48_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.35" shape="96958.46,86395.36 96958.16,86394.49 96957.81,86393.95 96957.45,86393.42 96957.09,86392.56"/>
    </edge>
    <edge id=":gneJ50_0" function="internal">
        <lane id=":gneJ50_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.10" shape="96884.64,86255.34 96880.42,86248.42"/>
    </edge>
    <edge id=":gneJ50_1" function="internal">
        <lane id=":gneJ50_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.70" shape="96887.37,86253.48 96883.27,86246.70"/>
        <lane id=":gneJ50_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.70" shape="96890.10,86251.63 96886.12,86245.04"/>
        <lane id=":gneJ50_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="7.70" shape="96892.83,86249.77 96888.97,86243.37"/>
    </edge>
    <edge id=":gneJ56_0" function="internal">
        <lane id=":gneJ56_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.54" shape="96033.20,85380.42 96030.81,85377.82"/>
    </edge>
    <edge id=":gneJ56_1" function="internal">
        <lane id=":gneJ56_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.34" shape="96033.57,85375.76 96033.45,85375.67 96033.36,85375.63 96033.27,85375.59 96033.16,85375.51"/>
        <lane id=":gneJ56_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.34" shape="96035.82,85373.34 96035.74,85373.29 96035.66,85373.27 96035.60,85373.25 96035.52,85373.19"/>
        <lane id=":gneJ56_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="0.34" shape="96038.07,85370.93 96037.87,85370.88"/>
    </edge>
    <edge id=":gneJ58_0" function="internal">
        <lane id=":gneJ58_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.81" shape="95856.14,85187.22 95854.33,85184.85"/>
        <lane id=":gneJ58_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.81" shape="95858.61,85185.03 95856.91,85182.79"/>
        <lane id=":gneJ58_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.81" shape="95861.07,85182.84 95859.49,85180.73"/>
    </edge>
    <edge id=":gneJ62_0" function="internal">
        <lane id=":gneJ62_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.31" shape="94168.21,83394.79 94164.07,83393.53"/>
        <lane id=":gneJ62_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.31" shape="94168.21,83394.79 94166.99,83392.01"/>
        <lane id=":gneJ62_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.31" shape="94171.11,83393.20 94170.72,83392.41 94170.50,83391.85 94170.29,83391.28 94169.92,83390.48"/>
        <lane id=":gneJ62_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.31" shape="94174.00,83391.62 94173.62,83390.84 94173.41,83390.29 94173.21,83389.73 94172.84,83388.95"/>
    </edge>
    <edge id=":gneJ63_0" function="internal">
        <lane id=":gneJ63_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="2.85" shape="93926.10,82917.21 93924.42,82914.91"/>
    </edge>
    <edge id=":gneJ63_1" function="internal">
        <lane id=":gneJ63_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.14" shape="93929.18,82915.28 93928.63,82914.57 93928.17,82914.16 93927.70,82913.75 93927.15,82913.05"/>
        <lane id=":gneJ63_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.14" shape="93931.97,82913.52 93931.41,82912.79 93930.93,82912.35 93930.45,82911.92 93929.87,82911.20"/>
        <lane id=":gneJ63_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.14" shape="93934.77,82911.76 93934.18,82911.00 93933.69,82910.55 93933.20,82910.10 93932.60,82909.34"/>
    </edge>
    <edge id=":gneJ67_0" function="internal">
        <lane id=":gneJ67_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.10" shape="93002.76,82274.34 93001.74,82273.79 93001.02,82273.44 93000.29,82273.13 92999.22,82272.70"/>
        <lane id=":gneJ67_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4.10" shape="93004.35,82271.44 93003.23,82270.84 93002.44,82270.46 93001.64,82270.12 93000.46,82269.64"/>
    </edge>
    <edge id=":gneJ67_2" function="internal">
        <lane id=":gneJ67_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.95" shape="93005.93,82268.55 93004.98,82267.95 93004.38,82267.46 93003.76,82267.01 93002.76,82266.51"/>
        <lane id=":gneJ67_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.95" shape="93007.52,82265.65 93006.48,82265.01 93005.81,82264.49 93005.13,82264.01 93004.04,82263.47"/>
    </edge>
    <edge id=":gneJ74_0" function="internal">
        <lane id=":gneJ74_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.54" shape="91811.73,81639.13 91810.79,81638.79 91810.01,81638.93 91809.23,81639.06 91808.30,81638.71"/>
        <lane id=":gneJ74_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="91811.73,81639.13 91811.10,81638.37 91810.98,81637.60 91810.86,81636.81 91810.25,81636.04"/>
        <lane id=":gneJ74_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="91813.62,81636.42 91813.00,81635.68 91812.89,81634.91 91812.79,81634.13 91812.19,81633.38"/>
    </edge>
    <edge id=":gneJ76_0" function="internal">
        <lane id=":gneJ76_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="91192.70,81105.89 91191.85,81105.39 91191.06,81105.39 91190.27,81105.38 91189.43,81104.87"/>
        <lane id=":gneJ76_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.54" shape="91195.07,81103.60 91194.23,81103.10 91193.44,81103.10 91192.66,81103.10 91191.82,81102.60"/>
    </edge>
    <edge id=":gneJ78_0" function="internal">
        <lane id=":gneJ78_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.49" shape="88312.73,77130.41 88311.91,77129.85 88311.12,77129.78 88310.33,77129.71 88309.54,77129.12"/>
        <lane id=":gneJ78_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.49" shape="88312.73,77130.41 88312.32,77129.53 88312.41,77128.76 88312.52,77127.98 88312.14,77127.08"/>
        <lane id=":gneJ78_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.49" shape="88315.24,77128.27 88314.86,77127.42 88314.97,77126.67 88315.09,77125.92 88314.74,77125.05"/>
    </edge>
    <edge id=":gneJ90_0" function="internal">
        <lane id=":gneJ90_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="10.35" shape="88058.70,76798.32 88057.55,76795.53 88056.80,76793.52 88055.84,76791.62 88054.04,76789.15"/>
    </edge>
    <edge id=":gneJ90_1" function="internal">
        <lane id=":gneJ90_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="10.88" shape="88061.74,76796.57 88060.02,76793.87 88059.21,76791.79 88058.37,76789.72 88056.60,76787.06"/>
        <lane id=":gneJ90_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="10.88" shape="88064.33,76794.52 88062.60,76791.81 88061.78,76789.72 88060.94,76787.65 88059.16,76784.98"/>
    </edge>
    <edge id=":gneJ92_0" function="internal">
        <lane id=":gneJ92_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="87897.85,76596.73 87897.03,76596.18 87896.24,76596.14 87895.45,76596.10 87894.63,76595.55"/>
        <lane id=":gneJ92_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="87900.33,76594.55 87899.51,76594.01 87898.72,76593.97 87897.94,76593.93 87897.12,76593.39"/>
    </edge>
    <edge id=":gneJ93_0" function="internal">
        <lane id=":gneJ93_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.55" shape="85881.88,75196.44 85880.90,75196.30 85880.17,75196.60 85879.44,75196.91 85878.46,75196.77"/>
        <lane id=":gneJ93_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="85881.88,75196.44 85881.11,75195.83 85880.83,75195.09 85880.54,75194.35 85879.77,75193.74"/>
        <lane id=":gneJ93_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.55" shape="85883.18,75193.40 85882.41,75192.79 85882.13,75192.06 85881.85,75191.32 85881.08,75190.71"/>
    </edge>
    <edge id=":gneJ95_0" function="internal">
        <lane id=":gneJ95_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.33" shape="85493.10,75009.52 85489.72,75009.60"/>
        <lane id=":gneJ95_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.33" shape="85494.59,75006.57 85491.32,75006.71"/>
    </edge>
    <edge id=":gneJ97_0" function="internal">
        <lane id=":gneJ97_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.53" shape="85177.97,74826.36 85177.02,74826.08 85176.25,74826.26 85175.49,74826.44 85174.55,74826.15"/>
        <lane id=":gneJ97_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.53" shape="85179.72,74823.56 85178.78,74823.28 85178.02,74823.48 85177.26,74823.66 85176.34,74823.37"/>
    </edge>

    <edge id="101506373#1.0" from="2451789804" to="gneJ95" priority="13" type="highway.motorway" spreadType="center">
        <lane id="101506373#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="114.28" shape="85593.72,75063.82 85491.62,75012.46"/>
        <lane id="101506373#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="114.28" shape="85595.20,75060.87 85493.10,75009.52"/>
        <lane id="101506373#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="114.28" shape="85596.68,75057.93 85494.59,75006.57"/>
    </edge>
    <edge id="101506373#1.63" from="gneJ95" to="2451789953" priority="13" type="highway.motorway" spreadType="center" shape="85491.80,75008.86 85463.52,74993.19 85388.21,74951.55 85343.19,74925.82 85334.42,74920.68 85321.36,74912.97">
        <lane id="101506373#1.63_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="182.01" shape="85489.72,75009.60 85462.72,74994.63 85387.40,74952.99 85342.36,74927.25 85333.58,74922.10 85330.95,74920.54"/>
        <lane id="101506373#1.63_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="182.01" shape="85491.32,75006.71 85464.32,74991.75 85389.02,74950.11 85344.02,74924.39 85335.26,74919.26 85332.62,74917.70"/>
    </edge>
    <edge id="101506373#2.0" from="2451789953" to="gneJ97" priority="13" type="highway.motorway" spreadType="center" shape="85321.36,74912.97 85213.02,74848.25 85176.70,74825.57">
        <lane id="101506373#2.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="172.73" shape="85324.14,74918.48 85211.30,74851.07 85176.22,74829.16"/>
        <lane id="101506373#2.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="172.73" shape="85325.83,74915.64 85213.02,74848.25 85177.97,74826.36"/>
        <lane id="101506373#2.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="172.73" shape="85327.53,74912.81 85214.74,74845.43 85179.72,74823.56"/>
    </edge>
    <edge id="101506373#2.150" from="gneJ97" to="gneJ100" priority="13" type="highway.motorway" spreadType="center" shape="85176.70,74825.57 85162.72,74816.57 85052.88,74745.23 85000.55,74709.39 84959.33,74681.04 84927.42,74657.85 84881.83,74625.44 84848.77,74600.33 84774.32,74544.32 84741.50,74518.74 84710.33,74493.45 84673.37,74464.52 84644.05,74440.18 84617.50,74418.28 84571.82,74379.79 84527.96,74343.67 84491.00,74314.02 84452.36,74286.21 84402.35,74251.82 84348.52,74219.46 84303.96,74193.64 84271.19,74176.51 84234.24,74157.40 84184.42,74134.97 84141.55,74117.13 84094.69,74098.51 84036.11,74079.17 83991.27,74065.73 83940.78,74052.42 83889.06,74041.19 83828.86,74029.77 83780.57,74023.75 83740.24,74018.99 83710.05,74016.89 83673.96,74016.43 83643.99,74016.11 83607.03,74017.85 83564.85,74021.81 83518.75,74026.98 83485.21,74033.48 83463.15,74037.08 83431.54,74044.12">
        <lane id="101506373#2.150_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1981.12" shape="85174.55,74826.15 85161.82,74817.96 85051.96,74746.60 84999.62,74710.75 84958.38,74682.39 84926.46,74659.19 84880.85,74626.77 84847.78,74601.65 84773.32,74545.63 84740.47,74520.03 84709.30,74494.74 84672.33,74465.80 84643.00,74441.45 84616.44,74419.55 84570.76,74381.06 84526.92,74344.95 84490.00,74315.33 84451.41,74287.56 84401.46,74253.21 84347.68,74220.88 84303.16,74195.09 84270.43,74177.97 84233.52,74158.89 84183.76,74136.48 84140.93,74118.66 84094.13,74100.06 84035.61,74080.74 83990.82,74067.32 83940.39,74054.02 83888.73,74042.81 83828.60,74031.40 83780.37,74025.39 83740.09,74020.63 83709.98,74018.54 83673.94,74018.08 83644.02,74017.76 83607.15,74019.50 83565.02,74023.45 83519.00,74028.61 83485.50,74035.10 83463.46,74038.70 83433.36,74045.40"/>
        <lane id="101506373#2.150_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1981.12" shape="85176.34,74823.37 85163.62,74815.18 85053.80,74743.86 85001.48,74708.03 84960.28,74679.69 84928.38,74656.51 84882.81,74624.11 84849.76,74599.01 84775.32,74543.01 84742.53,74517.45 84711.36,74492.16 84674.41,74463.24 84645.10,74438.91 84618.56,74417.01 84572.88,74378.52 84529.00,74342.39 84492.00,74312.71 84453.31,74284.86 84403.24,74250.43 84349.36,74218.04 84304.76,74192.19 84271.95,74175.05 84234.96,74155.91 84185.08,74133.46 84142.17,74115.60 84095.25,74096.96 84036.61,74077.60 83991.72,74064.14 83941.17,74050.82 83889.39,74039.57 83829.12,74028.14 83780.77,74022.11 83740.39,74017.35 83710.12,74015.24 83673.98,74014.78 83643.96,74014.46 83606.91,74016.20 83564.68,74020.17 83518.50,74025.35 83484.92,74031.86 83462.84,74035.46 83432.64,74042.18"/>
    </edge>
    <edge id="101506373#2.2143" from="gneJ100" to="4468994369" priority="13" type="highway.motorway" spreadType="center" shape="83431.54,74044.12 83373.60,74057.53 83308.68,74073.07">
        <lane id="101506373#2.2143_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="127.21" shape="83430.82,74047.67 83374.36,74060.74 83307.03,74076.86"/>
        <lane id="101506373#2.2143_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.21" shape="83430.08,74044.46 83373.60,74057.53 83306.26,74073.65"/>
        <lane id="101506373#2.2143_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.21" shape="83429.34,74041.24 83372.84,74054.32 83305.49,74070.44"/>
    </edge>
    <edge id="106187860.0.0" from="1172050849" to="gneJ304" priority="12" type="highway.motorway_link" spreadType="center" shape="83522.09,74219.82 83498.66,74209.19 83486.13,74201.65 83465.64,74192.52 83456.30,74189.51 83442.93,74187.56 83426.99,74185.79 83416.40,74186.02 83395.40,74189.07 83367.80,74193.13 83342.78,74197.02 83323.98,74196.60 83309.68,74194.40 83282.87,74184.67 83262.70,74171.32 83249.78,74160.26 83235.71,74148.24 83218.66,74132.40 83202.90,74120.44">
        <lane id="106187860.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="351.58" shape="83522.09,74219.82 83498.66,74209.19 83486.13,74201.65 83465.64,74192.52 83456.30,74189.51 83442.93,74187.56 83426.99,74185.79 83416.40,74186.02 83395.40,74189.07 83367.80,74193.13 83342.78,74197.02 83323.98,74196.60 83309.68,74194.40 83282.87,74184.67 83262.70,74171.32 83249.78,74160.26 83235.71,74148.24 83218.66,74132.40 83203.02,74120.53"/>
    </edge>
    <edge id="106187860.0.351" from="gneJ304" to="gneJ102" priority="12" type="highway.motorway_link" spreadType="center" shape="83202.90,74120.44 83200.86,74118.89 83187.37,74112.03 83150.05,74100.03 83139.81,74095.33">
        <lane id="106187860.0.351_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="56.08" shape="83202.78,74120.35 83200.86,74118.89 83187.37,74112.03 83150.68,74100.23"/>
    </edge>
    <edge id="122719876" from="703328270" to="231212829" priority="13" type="highway.motorway" spreadType="center">
        <lane id="122719876_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.96" shape="115288.76,95825.06 115203.83,95681.32"/>
        <lane id="122719876_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.96" shape="115291.61,95823.39 115206.68,95679.64"/>
        <lane id="122719876_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.96" shape="115294.45,95821.71 115209.52,95677.97"/>
    </edge>
    <edge id="136460610" from="787979809" to="787987523" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="136460610_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="144.62" shape="54685.71,54361.30 54636.34,54225.38"/>
    </edge>
    <edge id="136460611#0.69" from="gneJ187" to="787979816" priority="12" type="highway.motorway_link" spreadType="center" shape="54873.20,54809.06 54864.68,54803.35 54800.75,54654.85">
        <lane id="136460611#0.69_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="160.39" shape="54865.05,54803.60 54864.68,54803.35 54801.44,54656.44"/>
    </edge>
    <edge id="136460611#1" from="787979816" to="787979812" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="136460611#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="157.67" shape="54796.44,54644.15 54737.57,54497.88"/>
    </edge>
    <edge id="136460612.0" from="787979809" to="gneJ351" priority="12" type="highway.motorway_link" spreadType="center" shape="54689.72,54372.35 54686.73,54367.95 54670.50,54349.61 54643.33,54346.62">
        <lane id="136460612.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="44.95" shape="54682.39,54363.04 54670.50,54349.61 54643.65,54346.66"/>
    </edge>
    <edge id="136460612.57" from="gneJ351" to="185779485" priority="12" type="highway.motorway_link" spreadType="center" shape="54643.33,54346.62 54618.60,54353.99 54601.81,54375.36 54597.83,54403.83 54605.16,54426.72 54617.85,54440.27 54640.15,54446.72 54695.16,54438.34">
        <lane id="136460612.57_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="202.86" shape="54643.02,54346.71 54618.60,54353.99 54601.81,54375.36 54597.83,54403.83 54605.16,54426.72 54617.85,54440.27 54640.15,54446.72 54695.16,54438.34"/>
    </edge>
    <edge id="139457434#1" from="13830113" to="13829363" priority="13" type="highway.motorway" spreadType="center" shape="73172.55,68493.59 73138.77,68465.31 73097.45,68430.04 73036.29,68381.07 72995.00,68348.96 72954.35,68318.69 72895.69,68277.33 72838.89,68239.04 72761.97,68191.60 72688.31,68147.69 72541.21,68065.29">
        <lane id="139457434#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="729.30" shape="73151.39,68478.03 73137.70,68466.57 73096.40,68431.31 73035.27,68382.37 72994.00,68350.27 72953.38,68320.03 72894.75,68278.69 72838.00,68240.43 72761.11,68193.01 72687.48,68149.12 72548.44,68071.23"/>
        <lane id="139457434#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="729.30" shape="73153.51,68475.50 73139.84,68464.05 73098.50,68428.77 73037.31,68379.77 72996.00,68347.65 72955.32,68317.35 72896.63,68275.97 72839.78,68237.65 72762.83,68190.19 72689.14,68146.26 72550.06,68068.35"/>
    </edge>
    <edge id="139457434#2.0" from="13829363" to="gneJ115" priority="13" type="highway.motorway" spreadType="center">
        <lane id="139457434#2.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="134.11" shape="72542.04,68069.48 72423.77,68006.26"/>
        <lane id="139457434#2.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="134.11" shape="72543.60,68066.57 72425.32,68003.35"/>
        <lane id="139457434#2.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="134.11" shape="72545.16,68063.66 72426.88,68000.44"/>
    </edge>
    <edge id="139457434#2.132" from="gneJ115" to="297842965" priority="13" type="highway.motorway" spreadType="center" shape="72424.00,68002.64 72366.24,67971.76 72260.53,67917.03 72247.84,67910.46 72197.30,67884.30 72026.59,67801.97 71823.74,67708.47 71562.56,67595.73 71389.98,67526.42 71311.63,67495.64 71232.54,67465.52 71173.63,67445.41 71115.67,67428.01 71067.37,67414.24 71019.75,67403.19 70964.57,67393.53">
        <lane id="139457434#2.132_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1582.78" shape="72421.90,68003.39 72365.47,67973.22 72259.77,67918.50 72247.08,67911.93 72196.56,67885.78 72025.89,67803.46 71823.07,67709.98 71561.93,67597.25 71389.37,67527.95 71311.03,67497.18 71231.98,67467.07 71173.13,67446.98 71115.21,67429.59 71066.96,67415.84 71019.42,67404.81 70965.76,67395.41"/>
        <lane id="139457434#2.132_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1582.78" shape="72423.46,68000.48 72367.01,67970.30 72261.29,67915.56 72248.60,67908.99 72198.04,67882.82 72027.29,67800.48 71824.41,67706.96 71563.19,67594.21 71390.59,67524.89 71312.23,67494.10 71233.10,67463.97 71174.13,67443.84 71116.13,67426.43 71067.78,67412.64 71020.08,67401.57 70966.33,67392.16"/>
    </edge>
    <edge id="142258377.0" from="2148885169" to="gneJ160" priority="12" type="highway.motorway_link" spreadType="center" shape="61613.87,58864.59 61619.15,58856.37 61620.70,58849.84 61616.55,58773.07 61616.17,58756.86 61615.61,58708.83 61614.46,58689.48 61598.17,58625.52 61600.07,58614.17">
        <lane id="142258377.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="236.77" shape="61613.87,58864.59 61619.15,58856.37 61620.70,58849.84 61616.55,58773.07 61616.17,58756.86 61615.61,58708.83 61614.46,58689.48 61599.71,58631.56"/>
    </edge>
    <edge id="151555051" from="1643711697" to="28926617" priority="12" type="highway.motorway_link" spreadType="center" shape="61630.13,59582.71 61658.42,59534.98 61680.18,59493.45 61693.77,59453.44 61699.98,59425.51 61698.59,59322.19 61702.60,59316.23">
        <lane id="151555051_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="274.98" shape="61630.13,59582.71 61658.42,59534.98 61680.18,59493.45 61693.77,59453.44 61699.98,59425.51 61698.61,59323.78"/>
    </edge>
    <edge id="183200204" from="241897724" to="241897732" priority="12" type="highway.motorway_link" spreadType="center" shape="112863.51,92206.31 112819.25,92207.32 112794.21,92209.80 112736.59,92217.77 112713.43,92219.26 112688.83,92217.68 112667.69,92213.62 112648.09,92208.54 112628.67,92200.60 112617.25,92195.00 112601.27,92184.87 112584.93,92171.47 112568.68,92154.10 112561.48,92144.71 112554.78,92134.90 112548.39,92124.91 112542.77,92114.10 112537.36,92101.15 112533.01,92086.91">
        <lane id="183200204_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="391.45" shape="112863.51,92206.31 112819.25,92207.32 112794.21,92209.80 112736.59,92217.77 112713.43,92219.26 112688.83,92217.68 112667.69,92213.62 112648.09,92208.54 112628.67,92200.60 112617.25,92195.00 112601.27,92184.87 112584.93,92171.47 112568.68,92154.10 112561.48,92144.71 112554.78,92134.90 112548.39,92124.91 112542.77,92114.10 112537.36,92101.15 112533.01,92086.91"/>
    </edge>
    <edge id="183367482.0.0" from="29096449" to="gneJ325" priority="12" type="highway.motorway_link" spreadType="center" shape="62222.86,60453.05 62244.71,60415.18 62277.50,60376.64 62337.52,60319.95 62372.95,60277.99 62378.32,60262.07">
        <lane id="183367482.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="248.60" shape="62222.86,60453.05 62244.71,60415.18 62277.50,60376.64 62337.52,60319.95 62372.95,60277.99 62378.32,60262.07"/>
    </edge>
    <edge id="183367482.0.248" from="gneJ325" to="28926579" priority="12" type="highway.motorway_link" spreadType="center" shape="62378.32,60262.07 62385.33,60241.29 62392.37,60190.74 62397.25,60118.24 62396.96,60089.89 62389.61,60068.69 62380.58,60045.75 62368.40,60025.40 62350.51,60008.91 62345.55,59998.25">
        <lane id="183367482.0.248_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="268.94" shape="62378.32,60262.07 62385.33,60241.29 62392.37,60190.74 62397.25,60118.24 62396.96,60089.89 62389.61,60068.69 62380.58,60045.75 62368.40,60025.40 62350.65,60009.04"/>
    </edge>
    <edge id="18801874.0" from="2461520558" to="gneJ287" priority="12" type="highway.motorway_link" spreadType="center" shape="100120.35,89416.59 100086.08,89392.50 100068.71,89381.80 100051.77,89373.07 100030.91,89363.10 100011.11,89356.77 99989.61,89352.73 99969.91,89352.25 99950.63,89353.17 99931.09,89355.50 99906.52,89361.67">
        <lane id="18801874.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="230.08" shape="100119.57,89416.04 100086.08,89392.50 100068.71,89381.80 100051.77,89373.07 100030.91,89363.10 100011.11,89356.77 99989.61,89352.73 99969.91,89352.25 99950.63,89353.17 99931.09,89355.50 99906.63,89361.64"/>
    </edge>
    <edge id="18801874.231" from="gneJ287" to="2461520608" priority="12" type="highway.motorway_link" spreadType="center" shape="99906.52,89361.67 99879.80,89369.42 99840.03,89381.87">
        <lane id="18801874.231_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="69.38" shape="99906.41,89361.70 99879.80,89369.42 99840.03,89381.87"/>
    </edge>
    <edge id="194551189.0" from="672991499" to="gneJ212" priority="12" type="highway.motorway_link" spreadType="center" shape="51292.35,48438.34 51291.95,48428.50 51285.51,48410.02 51258.75,48371.10 51254.13,48358.77">
        <lane id="194551189.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="76.10" shape="51292.35,48438.34 51291.95,48428.50 51285.51,48410.02 51259.06,48371.55"/>
    </edge>
    <edge id="19632621.0" from="204897487" to="gneJ278" priority="12" type="highway.motorway_link" spreadType="center" shape="115348.50,95940.99 115340.35,95925.44 115336.11,95916.51 115324.07,95893.05 115316.84,95882.34 115308.84,95874.89 115301.89,95871.43 115292.09,95869.07 115276.83,95869.59 115258.47,95872.15 115240.80,95874.71 115220.80,95876.75 115208.40,95875.72 115196.72,95874.00 115180.64,95869.61 115166.21,95865.25 115152.47,95861.38 115139.63,95859.17 115127.92,95858.39 115115.22,95859.45">
        <lane id="19632621.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="275.05" shape="115348.50,95940.99 115340.35,95925.44 115336.11,95916.51 115324.07,95893.05 115316.84,95882.34 115308.84,95874.89 115301.89,95871.43 115292.09,95869.07 115276.83,95869.59 115258.47,95872.15 115240.80,95874.71 115220.80,95876.75 115208.40,95875.72 115196.72,95874.00 115180.64,95869.61 115166.21,95865.25 115152.47,95861.38 115139.63,95859.17 115127.92,95858.39 115115.22,95859.45"/>
    </edge>
    <edge id="19632621.275" from="gneJ278" to="703328266" priority="12" type="highway.motorway_link" spreadType="center" shape="115115.22,95859.45 115100.13,95862.09 115084.77,95866.59 115070.99,95872.77 115060.50,95879.27 115035.07,95900.31 115014.85,95919.87 115002.47,95923.78">
        <lane id="19632621.275_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="132.89" shape="115115.22,95859.45 115100.13,95862.09 115084.77,95866.59 115070.99,95872.77 115060.50,95879.27 115035.07,95900.31 115014.85,95919.87 115002.47,95923.78"/>
    </edge>
    <edge id="22567077.43" from="gneJ20" to="241897724" priority="12" type="highway.motorway_link" spreadType="center" shape="112979.93,92229.25 112951.65,92219.56 112928.56,92214.16 112896.67,92208.76 112870.20,92206.56 112863.51,92206.31">
        <lane id="22567077.43_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="119.21" shape="112979.93,92229.25 112951.65,92219.56 112928.56,92214.16 112896.67,92208.76 112870.20,92206.56 112863.51,92206.31"/>
    </edge>
    <edge id="22567079.0.0" from="13831448" to="gneJ283" priority="12" type="highway.motorway_link" spreadType="center" shape="112537.14,92085.99 112541.48,92099.50 112546.95,92112.20 112552.11,92123.02 112558.03,92133.02 112564.86,92142.63 112572.26,92152.04 112588.42,92168.83 112603.13,92180.55 112618.66,92190.60 112635.01,92198.09 112649.29,92201.74 112660.85,92201.58 112671.49,92198.76 112679.31,92193.59 112686.47,92186.70 112691.50,92178.61 112694.47,92170.32 112695.62,92162.41 112695.54,92160.17">
        <lane id="22567079.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="239.02" shape="112537.14,92085.99 112541.48,92099.50 112546.95,92112.20 112552.11,92123.02 112558.03,92133.02 112564.86,92142.63 112572.26,92152.04 112588.42,92168.83 112603.13,92180.55 112618.66,92190.60 112635.01,92198.09 112649.29,92201.74 112660.85,92201.58 112671.49,92198.76 112679.31,92193.59 112686.47,92186.70 112691.50,92178.61 112694.47,92170.32 112695.62,92162.41 112695.55,92160.32"/>
    </edge>
    <edge id="22567079.0.239" from="gneJ283" to="gneJ26" priority="12" type="highway.motorway_link" spreadType="center" shape="112695.54,92160.17 112695.35,92154.63 112693.27,92146.86 112689.49,92138.82 112683.32,92130.53 112676.21,92123.74 112666.56,92116.13 112649.70,92107.28">
        <lane id="22567079.0.239_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="72.48" shape="112695.53,92160.02 112695.35,92154.63 112693.27,92146.86 112689.49,92138.82 112683.32,92130.53 112676.21,92123.74 112666.56,92116.13 112650.89,92107.90"/>
    </edge>
    <edge id="22721825.26.0.0" from="gneJ80" to="gneJ302" priority="12" type="highway.motorway_link" spreadType="center" shape="88004.40,76953.49 88012.16,76951.30 88032.88,76940.77 88047.46,76928.73 88059.82,76915.52 88070.04,76897.01 88075.37,76878.38 88075.46,76876.72">
        <lane id="22721825.26.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="110.34" shape="88004.40,76953.49 88012.16,76951.30 88032.88,76940.77 88047.46,76928.73 88059.82,76915.52 88070.04,76897.01 88075.37,76878.38 88075.45,76876.87"/>
    </edge>
    <edge id="22721825.26.0.110" from="gneJ302" to="gneJ90" priority="12" type="highway.motorway_link" spreadType="center" shape="88075.46,76876.72 88076.56,76857.12 88074.98,76844.70 88071.37,76827.99 88064.92,76811.92 88055.17,76790.60 88051.27,76780.51">
        <lane id="22721825.26.0.110_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="81.37" shape="88075.47,76876.57 88076.56,76857.12 88074.98,76844.70 88071.37,76827.99 88064.92,76811.92 88058.70,76798.32"/>
    </edge>
    <edge id="22721826.0.0" from="2451790562" to="gneJ301" priority="12" type="highway.motorway_link" spreadType="center" shape="88182.64,76997.24 88164.53,76987.45 88154.63,76982.82">
        <lane id="22721826.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="31.52" shape="88182.64,76997.24 88164.53,76987.45 88154.63,76982.82"/>
    </edge>
    <edge id="22721826.0.31" from="gneJ301" to="gneJ79" priority="12" type="highway.motorway_link" spreadType="center" shape="88154.63,76982.82 88140.35,76976.14 88113.74,76967.55 88087.54,76961.79 88061.04,76959.08 88032.82,76959.83 88022.56,76960.62">
        <lane id="22721826.0.31_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="135.71" shape="88154.63,76982.82 88140.35,76976.14 88113.74,76967.55 88087.54,76961.79 88061.04,76959.08 88032.82,76959.83 88022.56,76960.62"/>
    </edge>
    <edge id="22722047.102.0.0" from="gneJ67" to="gneJ295" priority="13" type="highway.motorway" spreadType="center" shape="93003.40,82264.99 92967.48,82249.93 92880.90,82215.55 92799.70,82184.19 92689.07,82137.17 92599.79,82097.32 92500.94,82050.37 92424.10,82011.91">
        <lane id="22722047.102.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="632.49" shape="93002.76,82266.51 92966.86,82251.46 92880.30,82217.09 92799.08,82185.72 92688.41,82138.68 92599.10,82098.82 92500.22,82051.85 92423.36,82013.39"/>
        <lane id="22722047.102.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="632.49" shape="93004.04,82263.47 92968.10,82248.40 92881.50,82214.01 92800.32,82182.66 92689.73,82135.66 92600.48,82095.82 92501.66,82048.89 92424.84,82010.43"/>
    </edge>
    <edge id="22722047.102.0.632" from="gneJ295" to="gneJ74" priority="13" type="highway.motorway" spreadType="center" shape="92424.10,82011.91 92404.77,82002.23 92292.44,81942.17 92175.40,81875.55 92073.96,81813.37 92052.21,81799.15 92019.55,81779.18 91949.90,81733.43 91811.45,81636.92">
        <lane id="22722047.102.0.632_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="717.53" shape="92423.36,82013.39 92404.01,82003.70 92291.64,81943.61 92174.56,81876.97 92073.08,81814.76 92051.33,81800.54 92018.67,81780.57 91948.98,81734.80 91811.73,81639.13"/>
        <lane id="22722047.102.0.632_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="717.53" shape="92424.84,82010.43 92405.53,82000.76 92293.24,81940.73 92176.24,81874.13 92074.84,81811.98 92053.09,81797.76 92020.43,81777.79 91950.82,81732.06 91813.62,81636.42"/>
    </edge>
    <edge id="22722047.102.1339" from="gneJ74" to="504667728" priority="13" type="highway.motorway" spreadType="center">
        <lane id="22722047.102.1339_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="104.88" shape="91808.30,81638.71 91723.54,81576.95"/>
        <lane id="22722047.102.1339_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="104.88" shape="91810.25,81636.04 91725.48,81574.29"/>
        <lane id="22722047.102.1339_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="104.88" shape="91812.19,81633.38 91727.43,81571.62"/>
    </edge>
    <edge id="22722048#1.0" from="504667728" to="gneJ299" priority="13" type="highway.motorway" spreadType="center" shape="91742.96,81587.02 91712.92,81564.53 91640.61,81507.63 91603.35,81478.67 91571.41,81452.08 91536.70,81423.92">
        <lane id="22722048#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="187.29" shape="91681.94,81542.25 91639.59,81508.93 91602.32,81479.96 91570.36,81453.35 91535.66,81425.20"/>
        <lane id="22722048#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="187.29" shape="91683.92,81539.61 91641.63,81506.33 91604.38,81477.38 91572.46,81450.81 91537.74,81422.64"/>
    </edge>
    <edge id="22722048#1.262" from="gneJ299" to="2451789700" priority="13" type="highway.motorway" spreadType="center" shape="91536.70,81423.92 91521.62,81411.69 91488.23,81383.30 91440.78,81342.87 91405.84,81309.99 91357.51,81266.49 91332.54,81242.20">
        <lane id="22722048#1.262_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="259.75" shape="91535.66,81425.20 91520.57,81412.96 91487.16,81384.56 91439.68,81344.10 91404.72,81311.20 91356.38,81267.70 91341.19,81252.91"/>
        <lane id="22722048#1.262_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="259.75" shape="91537.74,81422.64 91522.67,81410.42 91489.30,81382.04 91441.88,81341.64 91406.96,81308.78 91358.64,81265.28 91343.49,81250.55"/>
    </edge>
    <edge id="23024319#1.0.0" from="4468994369" to="gneJ305" priority="13" type="highway.motorway" spreadType="center" shape="83308.68,74073.07 83301.50,74074.81 83294.23,74076.50 83255.02,74084.04 83213.63,74088.99">
        <lane id="23024319#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="87.78" shape="83300.62,74076.71 83294.57,74078.11 83255.27,74085.67 83213.83,74090.63"/>
        <lane id="23024319#1.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="87.78" shape="83299.85,74073.50 83293.89,74074.89 83254.77,74082.41 83213.43,74087.35"/>
    </edge>
    <edge id="23024319#1.0.96" from="gneJ305" to="gneJ102" priority="13" type="highway.motorway" spreadType="center" shape="83213.63,74088.99 83194.79,74091.24 83149.43,74095.01 83139.81,74095.33">
        <lane id="23024319#1.0.96_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="62.57" shape="83213.83,74090.63 83194.96,74092.88 83151.40,74096.50"/>
        <lane id="23024319#1.0.96_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="62.57" shape="83213.43,74087.35 83194.62,74089.60 83151.29,74093.20"/>
    </edge>
    <edge id="23024319#1.170" from="gneJ102" to="gneJ104" priority="13" type="highway.motorway" spreadType="center" shape="83139.81,74095.33 83131.19,74095.62 83109.14,74095.75 83054.20,74094.52 83019.92,74091.87 82976.29,74086.92 82950.19,74082.24 82887.85,74068.84">
        <lane id="23024319#1.170_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="257.44" shape="83144.64,74098.47 83131.26,74098.92 83109.11,74099.05 83054.04,74097.82 83019.61,74095.16 82975.81,74090.19 82949.55,74085.48 82888.60,74072.38"/>
        <lane id="23024319#1.170_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="257.44" shape="83144.52,74095.17 83131.19,74095.62 83109.14,74095.75 83054.20,74094.52 83019.92,74091.87 82976.29,74086.92 82950.19,74082.24 82889.29,74069.15"/>
        <lane id="23024319#1.170_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="257.44" shape="83144.41,74091.87 83131.12,74092.32 83109.17,74092.45 83054.36,74091.22 83020.23,74088.58 82976.77,74083.65 82950.83,74079.00 82889.99,74065.92"/>
    </edge>
    <edge id="23024319#1.3604" from="gneJ108" to="2450600561" priority="13" type="highway.motorway" spreadType="center" shape="80539.78,71933.61 80500.89,71905.10 80400.57,71838.02">
        <lane id="23024319#1.3604_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="175.47" shape="80536.62,71935.39 80499.00,71907.80 80392.03,71836.28"/>
        <lane id="23024319#1.3604_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="175.47" shape="80538.57,71932.72 80500.89,71905.10 80393.87,71833.54"/>
        <lane id="23024319#1.3604_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="175.47" shape="80540.52,71930.06 80502.78,71902.40 80395.70,71830.79"/>
    </edge>
    <edge id="23024319#1.397" from="gneJ104" to="gneJ108" priority="13" type="highway.motorway" spreadType="center" shape="82887.85,74068.84 82874.61,74065.55 82858.77,74061.03 82839.80,74055.63 82793.23,74039.49 82747.92,74021.02 82725.34,74010.44 82690.69,73993.28 82647.55,73971.12 82618.10,73952.66 82594.23,73936.90 82565.45,73915.53 82539.20,73894.91 82501.12,73863.16 82480.05,73843.37 82452.44,73816.05 82410.10,73768.83 82372.71,73726.55 82321.98,73671.08 82288.33,73635.56 82233.47,73580.11 82190.78,73539.00 82150.91,73502.51 82112.27,73468.04 82071.63,73432.94 82033.71,73401.06 81965.08,73346.37 81909.35,73304.13 81857.96,73266.92 81813.42,73233.48 81776.81,73203.98 81720.24,73157.29 81682.26,73124.71 81633.36,73081.93 81598.12,73048.34 81547.23,72999.67 81514.34,72966.16 81453.89,72903.45 81400.29,72844.52 81335.89,72768.61 81300.74,72725.32 81253.77,72664.66 81217.46,72615.37 81188.37,72574.78 81163.23,72541.90 81136.50,72506.65 81100.56,72462.06 81039.60,72389.48 80992.55,72336.91 80943.05,72284.41 80901.76,72241.91 80868.04,72209.20 80818.15,72161.58 80761.80,72110.34 80687.23,72046.84 80627.70,71999.27 80587.00,71967.68 80549.50,71940.62 80539.78,71933.61">
        <lane id="23024319#1.397_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3201.26" shape="82886.02,74070.09 82874.18,74067.14 82858.32,74062.62 82839.30,74057.20 82792.65,74041.03 82747.26,74022.53 82724.62,74011.93 82689.95,73994.75 82646.73,73972.56 82617.21,73954.05 82593.28,73938.25 82564.45,73916.84 82538.16,73896.19 82500.03,73864.40 82478.90,73844.56 82451.24,73817.19 82408.87,73769.93 82371.48,73727.65 82320.77,73672.20 82287.14,73636.71 82232.31,73581.28 82189.65,73540.20 82149.80,73503.73 82111.18,73469.28 82070.56,73434.20 82032.66,73402.34 81964.07,73347.67 81908.37,73305.46 81856.98,73268.25 81812.41,73234.78 81775.77,73205.26 81719.18,73158.55 81681.18,73125.96 81632.25,73083.15 81596.98,73049.53 81546.07,73000.84 81513.16,72967.31 81452.69,72904.58 81399.05,72845.61 81334.62,72769.66 81299.45,72726.35 81252.45,72665.65 81216.13,72616.34 81187.04,72575.76 81161.92,72542.90 81135.20,72507.67 81099.29,72463.11 81038.35,72390.56 80991.33,72338.03 80941.86,72285.55 80900.59,72243.08 80866.90,72210.39 80817.03,72162.79 80760.71,72111.58 80686.18,72048.11 80626.68,72000.57 80586.01,71969.00 80548.53,71941.96 80540.03,71935.82"/>
        <lane id="23024319#1.397_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3201.26" shape="82886.82,74066.88 82875.04,74063.96 82859.22,74059.44 82840.30,74054.06 82793.81,74037.95 82748.58,74019.51 82726.06,74008.95 82691.43,73991.81 82648.37,73969.68 82618.99,73951.27 82595.18,73935.55 82566.45,73914.22 82540.24,73893.63 82502.21,73861.92 82481.20,73842.18 82453.64,73814.91 82411.33,73767.73 82373.94,73725.45 82323.19,73669.96 82289.52,73634.41 82234.63,73578.94 82191.91,73537.80 82152.02,73501.29 82113.36,73466.80 82072.70,73431.68 82034.76,73399.78 81966.09,73345.07 81910.33,73302.80 81858.94,73265.59 81814.43,73232.18 81777.85,73202.70 81721.30,73156.03 81683.34,73123.46 81634.47,73080.71 81599.26,73047.15 81548.39,72998.50 81515.52,72965.01 81455.09,72902.32 81401.53,72843.43 81337.16,72767.56 81302.03,72724.29 81255.09,72663.67 81218.79,72614.40 81189.70,72573.80 81164.54,72540.90 81137.80,72505.63 81101.83,72461.01 81040.85,72388.40 80993.77,72335.79 80944.24,72283.27 80902.93,72240.74 80869.18,72208.01 80819.27,72160.37 80762.89,72109.10 80688.28,72045.57 80628.72,71997.97 80587.99,71966.36 80550.47,71939.28 80541.96,71933.15"/>
    </edge>
    <edge id="23108912.0" from="28923951" to="gneJ165" priority="13" type="highway.motorway" spreadType="center" shape="61458.91,57916.08 61466.76,57818.63 61475.50,57745.28 61490.48,57673.60 61494.83,57649.42 61514.27,57582.68 61542.26,57513.66 61562.32,57462.93 61587.57,57415.80 61631.40,57343.46 61656.21,57307.07">
        <lane id="23108912.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="625.06" shape="61457.63,57890.89 61463.48,57818.30 61472.24,57744.75 61487.24,57672.97 61491.61,57648.66 61511.15,57581.60 61539.20,57512.43 61559.32,57461.54 61584.70,57414.16 61628.62,57341.67 61653.48,57305.21"/>
        <lane id="23108912.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="625.06" shape="61460.92,57891.15 61466.76,57818.63 61475.50,57745.28 61490.48,57673.60 61494.83,57649.42 61514.27,57582.68 61542.26,57513.66 61562.32,57462.93 61587.57,57415.80 61631.40,57343.46 61656.21,57307.07"/>
        <lane id="23108912.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="625.06" shape="61464.21,57891.42 61470.04,57818.96 61478.76,57745.81 61493.72,57674.23 61498.05,57650.18 61517.39,57583.76 61545.32,57514.89 61565.32,57464.32 61590.44,57417.44 61634.18,57345.25 61658.94,57308.93"/>
    </edge>
    <edge id="23115074.0" from="231212829" to="gneJ18" priority="13" type="highway.motorway" spreadType="center" shape="115207.23,95677.02 115203.92,95671.41 115185.20,95645.48 115178.86,95636.69 115146.54,95590.43 115107.03,95540.78 115085.64,95515.91 115053.30,95479.30 115039.68,95462.08">
        <lane id="23115074.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="271.76" shape="115205.27,95676.94 115202.54,95672.31 115183.86,95646.45 115177.51,95637.65 115145.22,95591.42 115105.76,95541.83 115084.40,95516.99 115052.03,95480.36 115038.39,95463.10"/>
        <lane id="23115074.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="271.76" shape="115208.11,95675.26 115205.30,95670.51 115186.54,95644.51 115180.21,95635.73 115147.86,95589.44 115108.30,95539.73 115086.88,95514.83 115054.57,95478.24 115040.97,95461.06"/>
    </edge>
    <edge id="23115074.312" from="gneJ18" to="2463817134" priority="13" type="highway.motorway" spreadType="center" shape="115038.18,95462.92 115022.01,95444.53 114995.93,95419.54 114963.72,95389.06 114935.07,95363.53 114912.96,95346.01">
        <lane id="23115074.312_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="165.73" shape="115032.79,95461.79 115019.62,95446.82 114993.65,95421.93 114961.49,95391.49 114932.95,95366.06 114912.01,95349.47"/>
        <lane id="23115074.312_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="165.73" shape="115035.27,95459.61 115022.01,95444.53 114995.93,95419.54 114963.72,95389.06 114935.07,95363.53 114914.06,95346.88"/>
        <lane id="23115074.312_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="165.73" shape="115037.75,95457.43 115024.40,95442.24 114998.21,95417.15 114965.95,95386.63 114937.19,95361.00 114916.11,95344.30"/>
    </edge>
    <edge id="23159399#2" from="204897487" to="703328270" priority="13" type="highway.motorway" spreadType="center" shape="115353.52,95938.87 115318.63,95864.77 115294.44,95825.14">
        <lane id="23159399#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.52" shape="115352.03,95939.57 115317.18,95865.55 115293.45,95826.69"/>
        <lane id="23159399#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.52" shape="115355.01,95938.17 115320.08,95863.99 115296.27,95824.97"/>
    </edge>
    <edge id="23384388.0" from="253194319" to="gneJ12" priority="12" type="highway.motorway_link" spreadType="center" shape="115413.92,96146.25 115398.71,96147.37 115384.00,96153.52 115377.24,96160.58 115372.10,96168.85 115369.77,96176.74 115369.24,96187.93 115369.83,96198.64 115374.90,96213.32 115380.04,96223.27 115389.98,96234.68 115398.52,96239.82 115407.14,96242.15 115417.91,96242.90 115425.53,96241.53 115433.62,96237.31 115439.67,96230.00 115442.17,96224.46 115443.80,96215.85 115443.76,96208.61 115442.08,96196.15">
        <lane id="23384388.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="213.43" shape="115413.92,96146.25 115398.71,96147.37 115384.00,96153.52 115377.24,96160.58 115372.10,96168.85 115369.77,96176.74 115369.24,96187.93 115369.83,96198.64 115374.90,96213.32 115380.04,96223.27 115389.98,96234.68 115398.52,96239.82 115407.14,96242.15 115417.91,96242.90 115425.53,96241.53 115433.62,96237.31 115439.67,96230.00 115442.17,96224.46 115443.80,96215.85 115443.76,96208.61 115442.08,96196.15"/>
    </edge>
    <edge id="235292745#1.0" from="721619926" to="gneJ195" priority="13" type="highway.motorway" spreadType="center" shape="53977.33,51724.61 53969.00,51706.46 53940.62,51648.18 53921.99,51611.20 53891.71,51555.58">
        <lane id="235292745#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="191.75" shape="53973.71,51724.64 53966.02,51707.87 53937.66,51649.64 53919.07,51612.73 53887.04,51553.91"/>
        <lane id="235292745#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="191.75" shape="53976.71,51723.26 53969.00,51706.46 53940.62,51648.18 53921.99,51611.20 53889.94,51552.33"/>
        <lane id="235292745#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="191.75" shape="53979.71,51721.89 53971.98,51705.05 53943.58,51646.72 53924.91,51609.67 53892.84,51550.75"/>
    </edge>
    <edge id="235292745#1.1024" from="gneJ201" to="2433743243" priority="13" type="highway.motorway" spreadType="center" shape="53329.39,50908.07 53254.76,50843.95 53232.40,50824.82">
        <lane id="235292745#1.1024_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.92" shape="53328.44,50911.61 53252.61,50846.45 53231.39,50828.30"/>
        <lane id="235292745#1.1024_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.92" shape="53330.60,50909.11 53254.76,50843.95 53233.53,50825.79"/>
        <lane id="235292745#1.1024_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="127.92" shape="53332.75,50906.60 53256.91,50841.45 53235.68,50823.28"/>
    </edge>
    <edge id="235292745#1.162" from="gneJ195" to="gneJ201" priority="13" type="highway.motorway" spreadType="center" shape="53891.71,51555.58 53870.92,51518.51 53848.75,51480.94 53820.81,51437.52 53770.53,51365.39 53709.54,51285.66 53635.71,51199.53 53576.32,51135.90 53517.06,51076.81 53394.90,50965.12 53342.47,50919.30 53329.39,50908.07">
        <lane id="235292745#1.162_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="843.48" shape="53884.59,51546.26 53869.49,51519.33 53847.35,51481.81 53819.44,51438.44 53769.20,51366.36 53708.26,51286.70 53634.48,51200.63 53575.13,51137.05 53515.92,51078.00 53393.80,50966.35 53341.39,50920.55 53334.04,50914.24"/>
        <lane id="235292745#1.162_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="843.48" shape="53887.47,51544.65 53872.35,51517.69 53850.15,51480.07 53822.18,51436.60 53771.86,51364.42 53710.82,51284.62 53636.94,51198.43 53577.51,51134.75 53518.20,51075.62 53396.00,50963.89 53343.55,50918.05 53336.19,50911.73"/>
    </edge>
    <edge id="235292745#2.0" from="2433743243" to="gneJ204" priority="13" type="highway.motorway" spreadType="center" shape="53232.40,50824.82 53187.02,50784.46 53143.18,50746.14 53101.00,50706.79 53057.59,50663.62 52986.51,50589.88 52944.90,50541.22 52905.89,50493.81 52873.12,50451.39 52813.30,50366.96 52743.70,50257.42 52712.27,50198.96 52679.41,50135.12 52640.70,50049.12 52619.17,49996.91 52580.76,49891.64 52507.51,49683.71 52478.44,49622.71 52443.42,49556.04 52405.77,49498.50 52365.97,49445.48 52314.35,49386.90 52256.31,49328.40 52125.18,49209.93 51998.33,49097.40">
        <lane id="235292745#2.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2146.59" shape="53230.19,50825.06 53185.93,50785.70 53142.07,50747.36 53099.86,50707.98 53056.41,50664.78 52985.29,50590.99 52943.64,50542.28 52904.60,50494.84 52871.79,50452.37 52811.93,50367.88 52742.28,50258.25 52710.81,50199.73 52677.92,50135.84 52639.18,50049.77 52617.63,49997.51 52579.21,49892.20 52505.98,49684.34 52476.96,49623.45 52442.00,49556.88 52404.42,49499.45 52364.69,49446.52 52313.14,49388.03 52255.17,49329.59 52124.08,49211.16 52005.22,49105.72"/>
        <lane id="235292745#2.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2146.59" shape="53232.38,50822.60 53188.11,50783.22 53144.29,50744.92 53102.14,50705.60 53058.77,50662.46 52987.73,50588.77 52946.16,50540.16 52907.18,50492.78 52874.45,50450.41 52814.67,50366.04 52745.12,50256.59 52713.73,50198.19 52680.90,50134.40 52642.22,50048.47 52620.71,49996.31 52582.31,49891.08 52509.04,49683.08 52479.92,49621.97 52444.84,49555.20 52407.12,49497.55 52367.25,49444.44 52315.56,49385.77 52257.45,49327.21 52126.28,49208.70 52007.41,49103.25"/>
    </edge>
    <edge id="235292745#2.2158" from="gneJ204" to="gneJ206" priority="13" type="highway.motorway" spreadType="center" shape="51998.33,49097.40 51788.44,48911.20 51736.97,48861.60 51647.66,48773.32 51581.91,48706.52">
        <lane id="235292745#2.2158_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="578.52" shape="51999.17,49102.55 51786.20,48913.62 51734.67,48863.96 51645.32,48775.65 51577.38,48706.62"/>
        <lane id="235292745#2.2158_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="578.52" shape="52001.36,49100.09 51788.44,48911.20 51736.97,48861.60 51647.66,48773.32 51579.73,48704.30"/>
        <lane id="235292745#2.2158_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="578.52" shape="52003.55,49097.62 51790.68,48908.78 51739.27,48859.24 51650.00,48770.99 51582.08,48701.99"/>
    </edge>
    <edge id="235292746#1.0" from="28923985" to="gneJ170" priority="13" type="highway.motorway" spreadType="center" shape="60166.89,57003.68 60118.90,56987.81 60087.36,56974.30 60007.24,56938.48 59976.43,56924.21 59967.79,56919.65">
        <lane id="235292746#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="219.55" shape="60164.44,57006.34 60117.73,56990.90 60086.04,56977.32 60005.87,56941.48 59974.97,56927.17 59962.09,56920.38"/>
        <lane id="235292746#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="219.55" shape="60165.47,57003.21 60118.90,56987.81 60087.36,56974.30 60007.24,56938.48 59976.43,56924.21 59963.63,56917.46"/>
        <lane id="235292746#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="219.55" shape="60166.51,57000.08 60120.07,56984.72 60088.68,56971.28 60008.61,56935.48 59977.89,56921.25 59965.17,56914.54"/>
    </edge>
    <edge id="235292746#1.216" from="gneJ170" to="gneJ171" priority="13" type="highway.motorway" spreadType="center" shape="59967.79,56919.65 59945.64,56907.95 59909.05,56887.70 59874.34,56867.37 59833.83,56842.65 59783.01,56808.29 59736.99,56772.50">
        <lane id="235292746#1.216_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="249.86" shape="59956.82,56915.72 59944.86,56909.40 59908.23,56889.13 59873.49,56868.79 59832.94,56844.04 59782.04,56809.63 59746.08,56781.66"/>
        <lane id="235292746#1.216_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="249.86" shape="59958.36,56912.80 59946.42,56906.50 59909.87,56886.27 59875.19,56865.95 59834.72,56841.26 59783.98,56806.95 59748.11,56779.06"/>
    </edge>
    <edge id="235292746#1.490" from="gneJ171" to="2433743304" priority="13" type="highway.motorway" spreadType="center" shape="59736.99,56772.50 59677.99,56726.63 59664.97,56716.37 59607.23,56670.58 59504.97,56595.54 59461.46,56569.52">
        <lane id="235292746#1.490_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="346.59" shape="59739.32,56778.49 59675.96,56729.23 59662.92,56718.96 59605.23,56673.20 59503.14,56598.29 59461.02,56573.10"/>
        <lane id="235292746#1.490_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="346.59" shape="59741.34,56775.88 59677.99,56726.63 59664.97,56716.37 59607.23,56670.58 59504.97,56595.54 59462.71,56570.27"/>
        <lane id="235292746#1.490_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="346.59" shape="59743.37,56773.28 59680.02,56724.03 59667.02,56713.78 59609.23,56667.96 59506.80,56592.79 59464.41,56567.44"/>
    </edge>
    <edge id="237111029#1.0" from="2450600835" to="gneJ113" priority="13" type="highway.motorway" spreadType="center" shape="78491.00,70552.53 78415.62,70500.30 78363.62,70468.26 78301.24,70433.28 78287.72,70426.50">
        <lane id="237111029#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="243.72" shape="78493.88,70558.54 78413.81,70503.06 78361.95,70471.11 78299.69,70436.20 78287.58,70430.12"/>
        <lane id="237111029#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="243.72" shape="78495.76,70555.83 78415.62,70500.30 78363.62,70468.26 78301.24,70433.28 78289.06,70427.17"/>
        <lane id="237111029#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="243.72" shape="78497.64,70553.12 78417.43,70497.54 78365.29,70465.41 78302.79,70430.36 78290.54,70424.22"/>
    </edge>
    <edge id="237111029#1.254" from="gneJ113" to="13830113" priority="13" type="highway.motorway" spreadType="center" shape="78287.72,70426.50 78244.55,70405.21 78193.55,70381.61 78142.50,70359.87 78093.01,70342.39 78029.87,70320.06 77980.89,70305.50 77945.92,70296.43 77897.10,70285.63 77828.00,70271.71 77758.84,70260.84 77659.85,70247.44 77582.44,70237.08 77524.93,70231.14 77462.95,70225.11 77379.34,70218.84 77329.20,70215.31 77276.18,70213.34 77224.25,70210.57 77137.65,70206.93 77088.27,70206.09 77043.67,70205.95 77022.97,70206.72 76991.92,70205.76 76947.45,70205.97 76881.78,70207.58 76842.23,70208.83 76783.01,70211.66 76732.94,70214.67 76693.89,70214.75 76647.54,70215.16 76607.10,70213.81 76546.01,70210.38 76502.58,70206.16 76459.63,70201.25 76407.00,70193.45 76365.03,70186.68 76322.03,70178.38 76281.53,70168.84 76237.09,70157.10 76180.97,70141.36 76134.23,70126.75 76069.56,70103.80 76038.75,70092.36 75997.39,70074.73 75930.64,70044.13 75898.75,70028.21 75863.39,70009.64 75816.44,69982.86 75760.20,69950.73 75679.97,69907.29 75603.20,69866.97 75577.46,69854.15 75555.51,69842.99 75464.93,69798.17 75393.40,69765.20 75339.56,69741.32 75287.36,69719.06 75256.91,69706.34 75118.26,69649.68 74930.30,69581.14 74780.09,69533.03 74497.02,69453.59 74349.43,69409.37 74131.61,69334.04 74012.57,69284.40 73931.68,69247.01 73873.15,69211.36 73843.45,69191.45 73788.75,69153.09 73738.82,69111.43 73690.39,69065.28 73652.22,69023.50 73611.13,68975.06 73529.93,68870.21 73471.13,68798.15 73435.51,68757.70 73400.56,68718.68 73325.09,68639.08 73257.89,68572.40 73172.55,68493.59">
        <lane id="237111029#1.254_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5651.43" shape="78285.65,70427.32 78243.84,70406.70 78192.88,70383.12 78141.90,70361.41 78092.46,70343.95 78029.36,70321.63 77980.45,70307.09 77945.53,70298.03 77896.76,70287.24 77827.71,70273.33 77758.60,70262.47 77659.63,70249.08 77582.25,70238.72 77524.77,70232.78 77462.81,70226.75 77379.22,70220.49 77329.11,70216.96 77276.11,70214.99 77224.17,70212.22 77137.60,70208.58 77088.25,70207.74 77043.70,70207.60 77022.98,70208.37 76991.90,70207.41 76947.47,70207.62 76881.83,70209.23 76842.30,70210.48 76783.10,70213.31 76732.99,70216.32 76693.90,70216.40 76647.52,70216.81 76607.03,70215.46 76545.88,70212.03 76502.41,70207.80 76459.42,70202.89 76406.75,70195.08 76364.74,70188.30 76321.68,70179.99 76281.13,70170.44 76236.66,70158.69 76180.50,70142.94 76133.71,70128.32 76069.00,70105.35 76038.14,70093.89 75996.72,70076.24 75929.93,70045.62 75898.00,70029.68 75862.60,70011.09 75815.62,69984.29 75759.40,69952.17 75679.19,69908.75 75602.45,69868.44 75576.72,69855.62 75554.77,69844.46 75464.22,69799.66 75392.72,69766.70 75338.90,69742.83 75286.72,69720.58 75256.28,69707.86 75117.67,69651.22 74929.77,69582.70 74779.62,69534.61 74496.56,69455.17 74348.92,69410.94 74131.02,69335.58 74011.91,69285.91 73930.90,69248.47 73872.26,69212.75 73842.52,69192.81 73787.75,69154.40 73737.72,69112.66 73689.21,69066.44 73650.98,69024.59 73609.85,68976.10 73528.64,68871.24 73469.87,68799.22 73434.28,68758.80 73399.35,68719.80 73323.91,68640.23 73256.75,68573.59 73167.80,68491.45"/>
        <lane id="237111029#1.254_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="5651.43" shape="78287.11,70424.36 78245.26,70403.72 78194.22,70380.10 78143.10,70358.33 78093.56,70340.83 78030.38,70318.49 77981.33,70303.91 77946.31,70294.83 77897.44,70284.02 77828.29,70270.09 77759.08,70259.21 77660.07,70245.80 77582.63,70235.44 77525.09,70229.50 77463.09,70223.47 77379.46,70217.19 77329.29,70213.66 77276.25,70211.69 77224.33,70208.92 77137.70,70205.28 77088.29,70204.44 77043.64,70204.30 77022.96,70205.07 76991.94,70204.11 76947.43,70204.32 76881.73,70205.93 76842.16,70207.18 76782.92,70210.01 76732.89,70213.02 76693.88,70213.10 76647.56,70213.51 76607.17,70212.16 76546.14,70208.73 76502.75,70204.52 76459.84,70199.61 76407.25,70191.82 76365.32,70185.06 76322.38,70176.77 76281.93,70167.24 76237.52,70155.51 76181.44,70139.78 76134.75,70125.18 76070.12,70102.25 76039.36,70090.83 75998.06,70073.22 75931.35,70042.64 75899.50,70026.74 75864.18,70008.19 75817.26,69981.43 75761.00,69949.29 75680.75,69905.83 75603.95,69865.50 75578.20,69852.68 75556.25,69841.52 75465.64,69796.68 75394.08,69763.70 75340.22,69739.81 75288.00,69717.54 75257.54,69704.82 75118.85,69648.14 74930.83,69579.58 74780.56,69531.45 74497.48,69452.01 74349.94,69407.80 74132.20,69332.50 74013.23,69282.89 73932.46,69245.55 73874.04,69209.97 73844.38,69190.09 73789.75,69151.78 73739.92,69110.20 73691.57,69064.12 73653.46,69022.41 73612.41,68974.02 73531.22,68869.18 73472.39,68797.08 73436.74,68756.60 73401.77,68717.56 73326.27,68637.93 73259.03,68571.21 73170.04,68489.03"/>
    </edge>
    <edge id="237111039#1.0" from="2450600561" to="gneJ306" priority="13" type="highway.motorway" spreadType="center" shape="80400.57,71838.02 80396.02,71834.98 80348.32,71805.69 80297.75,71773.43 80295.63,71771.98">
        <lane id="237111039#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="106.42" shape="80384.91,71830.10 80347.44,71807.09 80296.86,71774.82 80294.82,71773.43"/>
        <lane id="237111039#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="106.42" shape="80386.75,71827.35 80349.20,71804.29 80298.64,71772.04 80296.69,71770.70"/>
    </edge>
    <edge id="237111039#1.123" from="gneJ306" to="4468994350" priority="13" type="highway.motorway" spreadType="center" shape="80295.63,71771.98 80250.94,71741.47 80201.59,71707.59 80161.06,71678.81 80125.07,71652.84 80084.11,71622.19 80023.99,71575.41 79992.18,71550.65 79985.53,71544.93">
        <lane id="237111039#1.123_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="374.42" shape="80294.58,71773.26 80250.01,71742.83 80200.65,71708.94 80160.10,71680.15 80124.09,71654.17 80083.11,71623.50 80022.98,71576.71 79992.00,71552.60"/>
        <lane id="237111039#1.123_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="374.42" shape="80296.44,71770.53 80251.87,71740.11 80202.53,71706.24 80162.02,71677.47 80126.05,71651.51 80085.11,71620.88 80025.00,71574.11 79994.15,71550.10"/>
    </edge>
    <edge id="237111040#1.0" from="4468994350" to="gneJ110" priority="13" type="highway.motorway" spreadType="center" shape="79985.53,71544.93 79911.44,71483.92 79863.26,71444.55 79793.12,71390.29">
        <lane id="237111040#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="248.57" shape="79985.90,71549.51 79909.35,71486.47 79861.21,71447.13 79792.29,71393.82"/>
        <lane id="237111040#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="248.57" shape="79988.00,71546.96 79911.44,71483.92 79863.26,71444.55 79794.31,71391.21"/>
        <lane id="237111040#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="248.57" shape="79990.09,71544.41 79913.53,71481.37 79865.31,71441.97 79796.33,71388.60"/>
    </edge>
    <edge id="237111040#1.236.0" from="gneJ110" to="gneJ310" priority="13" type="highway.motorway" spreadType="center" shape="79793.12,71390.29 79765.01,71368.50 79735.36,71345.69 79638.91,71275.41 79542.20,71207.91 79482.63,71167.95 79397.95,71114.32 79288.63,71047.26 79247.27,71023.62 79160.05,70973.57 79114.12,70948.54 79041.12,70909.21 78966.91,70866.49 78922.54,70840.92 78853.93,70799.46 78815.18,70774.72 78764.05,70741.40 78760.01,70738.81">
        <lane id="237111040#1.236.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1221.05" shape="79790.92,71390.68 79764.00,71369.81 79734.37,71347.01 79637.95,71276.75 79541.27,71209.27 79481.73,71169.33 79397.08,71115.72 79287.79,71048.68 79246.45,71025.05 79159.24,70975.01 79113.33,70949.99 79040.32,70910.65 78966.09,70867.92 78921.70,70842.34 78853.06,70800.86 78814.29,70776.11 78763.15,70742.78 78759.25,70740.28"/>
        <lane id="237111040#1.236.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1221.05" shape="79792.95,71388.07 79766.02,71367.19 79736.35,71344.37 79639.87,71274.07 79543.13,71206.55 79483.53,71166.57 79398.82,71112.92 79289.47,71045.84 79248.09,71022.19 79160.86,70972.13 79114.91,70947.09 79041.92,70907.77 78967.73,70865.06 78923.38,70839.50 78854.80,70798.06 78816.07,70773.33 78764.95,70740.02 78761.03,70737.50"/>
    </edge>
    <edge id="237111040#1.236.1222" from="gneJ310" to="2450600835" priority="13" type="highway.motorway" spreadType="center" shape="78760.01,70738.81 78721.01,70713.87 78678.57,70685.53 78628.28,70651.38 78576.28,70614.53 78503.22,70560.80 78491.00,70552.53">
        <lane id="237111040#1.236.1222_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="314.42" shape="78758.99,70740.12 78720.11,70715.25 78677.65,70686.90 78627.34,70652.74 78575.31,70615.87 78502.27,70562.15 78500.61,70561.03"/>
        <lane id="237111040#1.236.1222_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="314.42" shape="78760.77,70737.34 78721.91,70712.49 78679.49,70684.16 78629.22,70650.02 78577.25,70613.19 78504.17,70559.45 78502.46,70558.29"/>
    </edge>
    <edge id="237240602#1.0" from="2451789700" to="gneJ76" priority="13" type="highway.motorway" spreadType="center" shape="91332.54,81242.20 91263.28,81176.76 91204.98,81118.54 91191.66,81104.82">
        <lane id="237240602#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="201.22" shape="91334.57,81248.66 91260.98,81179.13 91202.63,81120.86 91190.34,81108.19"/>
        <lane id="237240602#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="201.22" shape="91336.84,81246.26 91263.28,81176.76 91204.98,81118.54 91192.70,81105.89"/>
        <lane id="237240602#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="201.22" shape="91339.11,81243.86 91265.58,81174.39 91207.33,81116.22 91195.07,81103.60"/>
    </edge>
    <edge id="237240602#1.205" from="gneJ76" to="gneJ78" priority="13" type="highway.motorway" spreadType="center" shape="91191.66,81104.82 91165.06,81076.88 91121.47,81031.86 91079.48,80986.82 91039.01,80941.48 91015.67,80914.94 90984.56,80879.12 90945.67,80833.98 90909.17,80787.02 90852.02,80709.15 90804.80,80638.07 90780.07,80600.51 90761.52,80570.36 90753.61,80556.37 90727.04,80507.08 90709.25,80473.65 90686.17,80425.60 90670.06,80391.77 90646.89,80337.63 90621.59,80273.86 90603.69,80225.22 90585.42,80172.37 90573.04,80129.26 90561.52,80089.68 90547.54,80033.89 90535.60,79981.88 90526.63,79943.76 90516.29,79903.73 90504.42,79858.27 90494.62,79825.29 90475.42,79772.42 90460.51,79736.73 90443.05,79699.34 90420.81,79655.52 90406.47,79625.46 90382.21,79577.85 90362.05,79535.25 90338.58,79483.68 90310.43,79420.28 90289.62,79376.28 90274.54,79347.60 90249.04,79302.54 90226.40,79265.73 90203.41,79233.35 90181.98,79205.25 90149.76,79166.11 90127.78,79141.25 90095.42,79107.25 90068.52,79081.57 90028.43,79047.64 89982.04,79010.51 89935.84,78976.67 89854.24,78917.89 89799.30,78874.47 89748.34,78833.26 89715.38,78804.88 89687.51,78780.82 89660.10,78756.06 89614.53,78714.51 89581.89,78683.56 89547.86,78650.93 89506.74,78609.47 89474.22,78573.38 89443.26,78540.36 89411.19,78504.27 89390.81,78480.38 89367.26,78452.69 89330.95,78406.91 89295.81,78361.61 89244.97,78293.72 89215.12,78252.75 89185.80,78209.48 89166.29,78179.76 89137.91,78136.50 89104.62,78081.88 89061.83,78011.35 89011.02,77932.70 88975.58,77879.45 88954.19,77849.22 88917.98,77798.53 88878.97,77747.99 88836.94,77695.05 88775.90,77620.60 88736.22,77577.28 88701.41,77538.34 88662.63,77497.41 88607.46,77442.98 88517.14,77354.52 88463.83,77299.66 88429.02,77261.64 88363.77,77188.31 88348.51,77169.88 88313.04,77128.23">
        <lane id="237240602#1.205_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4986.64" shape="91189.43,81104.87 91163.87,81078.02 91120.27,81033.00 91078.26,80987.93 91037.77,80942.57 91014.43,80916.03 90983.31,80880.20 90944.39,80835.03 90907.85,80788.01 90850.67,80710.10 90803.42,80638.98 90778.68,80601.40 90760.10,80571.20 90752.17,80557.17 90725.59,80507.86 90707.78,80474.40 90684.68,80426.31 90668.56,80392.45 90645.36,80338.26 90620.05,80274.45 90602.14,80225.77 90583.85,80172.87 90571.45,80129.72 90559.93,80090.11 90545.94,80034.28 90533.99,79982.25 90525.03,79944.16 90514.69,79904.14 90502.83,79858.71 90493.05,79825.81 90473.88,79773.02 90459.00,79737.40 90441.57,79700.06 90419.33,79656.25 90404.99,79626.19 90380.73,79578.58 90360.55,79535.94 90337.08,79484.36 90308.93,79420.97 90288.14,79377.02 90273.09,79348.39 90247.62,79303.38 90225.02,79266.64 90202.08,79234.33 90180.69,79206.27 90148.50,79167.18 90126.56,79142.37 90094.25,79108.42 90067.42,79082.80 90027.38,79048.91 89981.04,79011.82 89934.87,78978.00 89853.25,78919.21 89798.27,78875.76 89747.28,78834.53 89714.30,78806.13 89686.42,78782.06 89658.99,78757.28 89613.41,78715.72 89580.75,78684.75 89546.70,78652.11 89505.54,78610.60 89473.01,78574.50 89442.04,78541.47 89409.95,78505.35 89389.55,78481.45 89365.98,78453.74 89329.65,78407.93 89294.50,78362.61 89243.64,78294.70 89213.77,78253.70 89184.43,78210.40 89164.91,78180.67 89136.52,78137.38 89103.21,78082.74 89060.43,78012.23 89009.64,77933.60 88974.22,77880.38 88952.85,77850.18 88916.66,77799.51 88877.67,77749.01 88835.66,77696.09 88774.65,77621.68 88735.00,77578.39 88700.20,77539.46 88661.45,77498.57 88606.30,77444.16 88515.97,77355.68 88462.63,77300.79 88427.80,77262.75 88362.52,77189.38 88347.25,77170.94 88312.73,77130.41"/>
        <lane id="237240602#1.205_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4986.64" shape="91191.82,81102.60 91166.25,81075.74 91122.67,81030.72 91080.70,80985.71 91040.25,80940.39 91016.91,80913.85 90985.81,80878.04 90946.95,80832.93 90910.49,80786.03 90853.37,80708.20 90806.18,80637.16 90781.46,80599.62 90762.94,80569.52 90755.05,80555.57 90728.49,80506.30 90710.72,80472.90 90687.66,80424.89 90671.56,80391.09 90648.42,80337.00 90623.13,80273.27 90605.24,80224.67 90586.99,80171.87 90574.63,80128.80 90563.11,80089.25 90549.14,80033.50 90537.21,79981.51 90528.23,79943.36 90517.89,79903.32 90506.01,79857.83 90496.19,79824.77 90476.96,79771.82 90462.02,79736.06 90444.53,79698.62 90422.29,79654.79 90407.95,79624.73 90383.69,79577.12 90363.55,79534.56 90340.08,79483.00 90311.93,79419.59 90291.10,79375.54 90275.99,79346.81 90250.46,79301.70 90227.78,79264.82 90204.74,79232.37 90183.27,79204.23 90151.02,79165.04 90129.00,79140.13 90096.59,79106.08 90069.62,79080.34 90029.48,79046.37 89983.04,79009.20 89936.81,78975.34 89855.23,78916.57 89800.33,78873.18 89749.40,78831.99 89716.46,78803.63 89688.60,78779.58 89661.21,78754.84 89615.65,78713.30 89583.03,78682.37 89549.02,78649.75 89507.94,78608.34 89475.43,78572.26 89444.48,78539.25 89412.43,78503.19 89392.07,78479.31 89368.54,78451.64 89332.25,78405.89 89297.12,78360.61 89246.30,78292.74 89216.47,78251.80 89187.17,78208.56 89167.67,78178.85 89139.30,78135.62 89106.03,78081.02 89063.23,78010.47 89012.40,77931.80 88976.94,77878.52 88955.53,77848.26 88919.30,77797.55 88880.27,77746.97 88838.22,77694.01 88777.15,77619.52 88737.44,77576.17 88702.62,77537.22 88663.81,77496.25 88608.62,77441.80 88518.31,77353.36 88465.03,77298.53 88430.24,77260.53 88365.02,77187.24 88349.77,77168.82 88315.24,77128.27"/>
    </edge>
    <edge id="237240602#1.5194" from="gneJ78" to="13832493" priority="13" type="highway.motorway" spreadType="center">
        <lane id="237240602#1.5194_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="77.06" shape="88309.54,77129.12 88262.03,77068.44"/>
        <lane id="237240602#1.5194_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="77.06" shape="88312.14,77127.08 88264.63,77066.41"/>
        <lane id="237240602#1.5194_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="77.06" shape="88314.74,77125.05 88267.23,77064.37"/>
    </edge>
    <edge id="237240608#1.0.0" from="13832493" to="gneJ300" priority="13" type="highway.motorway" spreadType="center" shape="88263.23,77064.62 88248.31,77045.12 88203.15,76984.72 88150.52,76911.21">
        <lane id="237240608#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="182.66" shape="88257.23,77059.50 88246.99,77046.12 88201.82,76985.69 88149.18,76912.17"/>
        <lane id="237240608#1.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="182.66" shape="88259.85,77057.49 88249.63,77044.12 88204.48,76983.75 88151.86,76910.25"/>
    </edge>
    <edge id="237240608#1.0.190" from="gneJ300" to="gneJ90" priority="13" type="highway.motorway" spreadType="center" shape="88150.52,76911.21 88137.80,76893.44 88097.42,76840.06 88057.47,76788.34 88051.27,76780.51">
        <lane id="237240608#1.0.190_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="145.03" shape="88149.18,76912.17 88136.47,76894.42 88096.11,76841.06 88061.74,76796.57"/>
        <lane id="237240608#1.0.190_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="145.03" shape="88151.86,76910.25 88139.13,76892.46 88098.73,76839.06 88064.33,76794.52"/>
    </edge>
    <edge id="237240608#1.359" from="gneJ90" to="gneJ92" priority="13" type="highway.motorway" spreadType="center" shape="88051.27,76780.51 87989.57,76704.58 87941.96,76647.08 87896.86,76595.60">
        <lane id="237240608#1.359_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="247.88" shape="88054.04,76789.15 87987.02,76706.67 87939.45,76649.22 87895.37,76598.90"/>
        <lane id="237240608#1.359_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="247.88" shape="88056.60,76787.06 87989.57,76704.58 87941.96,76647.08 87897.85,76596.73"/>
        <lane id="237240608#1.359_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="247.88" shape="88059.16,76784.98 87992.12,76702.49 87944.47,76644.94 87900.33,76594.55"/>
    </edge>
    <edge id="237240608#2.114" from="gneJ92" to="gneJ93" priority="13" type="highway.motorway" spreadType="center" shape="87896.86,76595.60 87841.22,76531.65 87733.17,76415.63 87679.20,76360.30 87627.59,76309.24 87572.30,76255.17 87519.11,76206.05 87458.09,76150.09 87384.56,76085.88 87335.46,76044.08 87286.55,76003.45 87219.60,75949.82 87178.08,75917.63 87120.72,75873.56 87069.14,75835.83 87028.67,75807.05 86949.76,75751.86 86869.74,75698.74 86813.35,75661.39 86740.79,75616.53 86676.45,75577.51 86612.92,75540.61 86539.91,75499.35 86420.11,75435.79 86309.55,75380.34 86253.29,75353.30 86209.53,75333.34 86116.19,75292.10 86024.28,75252.82 85930.60,75215.47 85881.15,75194.33">
        <lane id="237240608#2.114_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2476.95" shape="87894.63,76595.55 87839.99,76532.75 87731.98,76416.77 87678.03,76361.46 87626.43,76310.42 87571.16,76256.37 87517.99,76207.26 87456.99,76151.32 87383.48,76087.13 87334.40,76045.34 87285.51,76004.73 87218.58,75951.12 87177.07,75918.94 87119.73,75874.88 87068.17,75837.17 87027.72,75808.40 86948.83,75753.22 86868.83,75700.12 86812.46,75662.78 86739.93,75617.94 86675.61,75578.93 86612.10,75542.04 86539.12,75500.80 86419.35,75437.26 86308.82,75381.82 86252.59,75354.79 86208.85,75334.85 86115.53,75293.61 86023.65,75254.35 85929.97,75217.00 85881.88,75196.44"/>
        <lane id="237240608#2.114_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2476.95" shape="87897.12,76593.39 87842.45,76530.55 87734.36,76414.49 87680.37,76359.14 87628.75,76308.06 87573.44,76253.97 87520.23,76204.84 87459.19,76148.86 87385.64,76084.63 87336.52,76042.82 87287.59,76002.17 87220.62,75948.52 87179.09,75916.32 87121.71,75872.24 87070.11,75834.49 87029.62,75805.70 86950.69,75750.50 86870.65,75697.36 86814.24,75660.00 86741.65,75615.12 86677.29,75576.09 86613.74,75539.18 86540.70,75497.90 86420.87,75434.32 86310.28,75378.86 86253.99,75351.81 86210.21,75331.83 86116.85,75290.59 86024.91,75251.29 85931.23,75213.94 85883.18,75193.40"/>
    </edge>
    <edge id="237240608#2.2575" from="gneJ93" to="504667734" priority="13" type="highway.motorway" spreadType="center">
        <lane id="237240608#2.2575_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="97.01" shape="85878.46,75196.77 85789.40,75158.30"/>
        <lane id="237240608#2.2575_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="97.01" shape="85879.77,75193.74 85790.71,75155.27"/>
        <lane id="237240608#2.2575_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="97.01" shape="85881.08,75190.71 85792.02,75152.24"/>
    </edge>
    <edge id="238306258#1.0.0" from="2461520722" to="gneJ289" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="238306258#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="46.77" shape="99565.68,89223.49 99519.48,89216.19"/>
    </edge>
    <edge id="238306258#1.0.46" from="gneJ289" to="gneJ45" priority="12" type="highway.motorway_link" spreadType="center" shape="99519.48,89216.19 99471.29,89208.58 99405.30,89199.94 99364.60,89194.03 99334.50,89189.07 99323.07,89186.92 99294.43,89179.93 99255.49,89168.55 99224.34,89159.19 99187.58,89146.65 99152.71,89133.17 99078.53,89099.63 99054.93,89086.42 98911.83,89006.73 98879.77,88992.33 98849.06,88979.13 98800.77,88961.12 98755.62,88944.59">
        <lane id="238306258#1.0.46_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="815.19" shape="99519.48,89216.19 99471.29,89208.58 99405.30,89199.94 99364.60,89194.03 99334.50,89189.07 99323.07,89186.92 99294.43,89179.93 99255.49,89168.55 99224.34,89159.19 99187.58,89146.65 99152.71,89133.17 99078.53,89099.63 99054.93,89086.42 98911.83,89006.73 98879.77,88992.33 98849.06,88979.13 98800.77,88961.12 98758.11,88945.50"/>
    </edge>
    <edge id="238306266.0" from="2461520220" to="gneJ48" priority="13" type="highway.motorway" spreadType="center" shape="98117.12,88608.35 98035.27,88477.13 98026.53,88459.00 98014.99,88432.92 97999.46,88394.75 97985.60,88356.53 97970.68,88314.69 97958.63,88279.55 97942.38,88233.56 97922.05,88182.05 97914.05,88162.96 97909.16,88151.62 97894.15,88120.95 97876.83,88090.51 97859.35,88065.16 97852.35,88054.84 97826.65,88011.19 97794.12,87958.72 97754.10,87885.73 97741.66,87857.14 97731.22,87831.48 97700.40,87757.68 97669.80,87674.17 97637.33,87599.95 97617.80,87562.76 97594.86,87520.68 97579.32,87494.48 97548.76,87447.43 97514.09,87404.36 97478.29,87361.77 97430.41,87312.67 97380.36,87266.09 97330.51,87220.45 97304.12,87195.02 97267.17,87159.98 97227.64,87114.82 97198.05,87076.45 97169.11,87039.12 97152.79,87016.18 97125.20,86972.49 97110.97,86949.23 97089.87,86908.23 97078.03,86884.12 97061.15,86844.42 97046.98,86809.23 97030.35,86758.78 97022.53,86733.11 97013.47,86699.67 97003.31,86653.83 96993.67,86596.30 96983.00,86532.66 96972.35,86469.51 96955.00,86395.05">
        <lane id="238306266.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2539.38" shape="98113.46,88608.72 98032.38,88478.72 98023.53,88460.38 98011.95,88434.21 97996.38,88395.93 97982.49,88357.65 97967.56,88315.78 97955.51,88280.63 97939.29,88234.72 97918.99,88183.29 97911.01,88164.25 97906.16,88153.00 97891.23,88122.49 97874.03,88092.27 97856.63,88067.03 97849.56,88056.61 97823.83,88012.90 97791.27,87960.38 97751.13,87887.18 97738.62,87858.42 97728.17,87832.74 97697.33,87758.88 97666.74,87675.40 97634.35,87601.38 97614.89,87564.32 97591.99,87522.31 97576.52,87496.22 97546.08,87449.37 97511.54,87406.46 97475.84,87363.99 97428.10,87315.03 97378.12,87268.51 97328.25,87222.86 97301.84,87197.41 97264.79,87162.27 97225.09,87116.92 97195.44,87078.47 97166.46,87041.09 97150.05,87018.02 97122.40,86974.23 97108.09,86950.85 97086.92,86909.71 97075.03,86885.49 97058.10,86845.68 97043.88,86810.36 97027.20,86759.78 97019.36,86734.02 97010.26,86700.46 97000.07,86654.46 96990.42,86596.85 96979.75,86533.21 96969.11,86470.16 96952.03,86396.86"/>
        <lane id="238306266.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2539.38" shape="98116.26,88606.97 98035.27,88477.13 98026.53,88459.00 98014.99,88432.92 97999.46,88394.75 97985.60,88356.53 97970.68,88314.69 97958.63,88279.55 97942.38,88233.56 97922.05,88182.05 97914.05,88162.96 97909.16,88151.62 97894.15,88120.95 97876.83,88090.51 97859.35,88065.16 97852.35,88054.84 97826.65,88011.19 97794.12,87958.72 97754.10,87885.73 97741.66,87857.14 97731.22,87831.48 97700.40,87757.68 97669.80,87674.17 97637.33,87599.95 97617.80,87562.76 97594.86,87520.68 97579.32,87494.48 97548.76,87447.43 97514.09,87404.36 97478.29,87361.77 97430.41,87312.67 97380.36,87266.09 97330.51,87220.45 97304.12,87195.02 97267.17,87159.98 97227.64,87114.82 97198.05,87076.45 97169.11,87039.12 97152.79,87016.18 97125.20,86972.49 97110.97,86949.23 97089.87,86908.23 97078.03,86884.12 97061.15,86844.42 97046.98,86809.23 97030.35,86758.78 97022.53,86733.11 97013.47,86699.67 97003.31,86653.83 96993.67,86596.30 96983.00,86532.66 96972.35,86469.51 96955.25,86396.11"/>
        <lane id="238306266.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2539.38" shape="98119.06,88605.22 98038.16,88475.54 98029.53,88457.62 98018.03,88431.63 98002.54,88393.57 97988.71,88355.41 97973.80,88313.60 97961.75,88278.47 97945.47,88232.40 97925.11,88180.81 97917.09,88161.67 97912.16,88150.24 97897.07,88119.41 97879.63,88088.75 97862.07,88063.29 97855.14,88053.07 97829.47,88009.48 97796.97,87957.06 97757.07,87884.28 97744.70,87855.86 97734.27,87830.22 97703.47,87756.48 97672.86,87672.94 97640.31,87598.52 97620.71,87561.20 97597.73,87519.05 97582.12,87492.74 97551.44,87445.49 97516.64,87402.26 97480.74,87359.55 97432.72,87310.31 97382.60,87263.67 97332.77,87218.04 97306.40,87192.63 97269.55,87157.69 97230.19,87112.72 97200.66,87074.43 97171.76,87037.15 97155.53,87014.34 97128.00,86970.75 97113.85,86947.61 97092.82,86906.75 97081.03,86882.75 97064.20,86843.16 97050.08,86808.10 97033.50,86757.78 97025.70,86732.20 97016.68,86698.88 97006.55,86653.20 96996.92,86595.75 96986.25,86532.11 96975.59,86468.86 96958.46,86395.36"/>
    </edge>
    <edge id="238306266.2533" from="gneJ48" to="gneJ50" priority="13" type="highway.motorway" spreadType="center" shape="96952.65,86394.97 96942.30,86360.81 96921.60,86310.39 96901.41,86271.22 96884.47,86246.27">
        <lane id="238306266.2533_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="155.81" shape="96947.62,86395.43 96937.63,86362.47 96917.10,86312.47 96897.15,86273.75 96884.64,86255.34"/>
        <lane id="238306266.2533_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="155.81" shape="96950.78,86394.48 96940.74,86361.36 96920.10,86311.08 96899.99,86272.06 96887.37,86253.48"/>
        <lane id="238306266.2533_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="155.81" shape="96953.93,86393.52 96943.86,86360.26 96923.10,86309.70 96902.83,86270.38 96890.10,86251.63"/>
        <lane id="238306266.2533_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="155.81" shape="96957.09,86392.56 96946.97,86359.15 96926.10,86308.31 96905.67,86268.69 96892.83,86249.77"/>
    </edge>
    <edge id="238306269" from="gneJ45" to="2461520220" priority="13" type="highway.motorway" spreadType="center" shape="98756.31,88939.85 98597.76,88909.48 98553.42,88899.88 98508.43,88885.79 98449.80,88864.85 98416.60,88849.78 98357.22,88819.19 98324.16,88799.35 98277.96,88768.30 98239.94,88738.85 98186.03,88687.26 98160.85,88661.16 98130.91,88629.55 98115.29,88608.75">
        <lane id="238306269_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="740.10" shape="98754.98,88944.64 98596.77,88914.33 98552.15,88904.67 98506.86,88890.48 98447.94,88869.44 98414.44,88854.24 98354.81,88823.52 98321.50,88803.53 98275.06,88772.32 98236.70,88742.61 98182.54,88690.77 98157.27,88664.58 98127.12,88632.75 98112.35,88613.08"/>
        <lane id="238306269_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="740.10" shape="98755.60,88941.39 98597.43,88911.10 98553.00,88901.48 98507.91,88887.35 98449.18,88866.38 98415.88,88851.27 98356.42,88820.63 98323.27,88800.74 98276.99,88769.64 98238.86,88740.10 98184.87,88688.43 98159.66,88662.30 98129.65,88630.62 98114.99,88611.10"/>
        <lane id="238306269_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="740.10" shape="98756.22,88938.15 98598.09,88907.86 98553.84,88898.28 98508.95,88884.23 98450.42,88863.32 98417.32,88848.29 98358.02,88817.75 98325.05,88797.96 98278.93,88766.96 98241.02,88737.60 98187.19,88686.09 98162.04,88660.02 98132.17,88628.48 98117.63,88609.12"/>
        <lane id="238306269_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="740.10" shape="98756.84,88934.91 98598.75,88904.63 98554.69,88895.09 98510.00,88881.10 98451.66,88860.26 98418.76,88845.32 98359.63,88814.86 98326.82,88795.17 98280.86,88764.28 98243.18,88735.09 98189.52,88683.75 98164.43,88657.74 98134.70,88626.35 98120.27,88607.14"/>
    </edge>
    <edge id="238306272#0.33" from="gneJ50" to="407837860" priority="12" type="highway.motorway_link" spreadType="center" shape="96880.42,86248.42 96851.16,86206.83 96815.02,86163.07 96759.27,86105.94 96699.94,86056.42 96623.58,86003.76 96555.67,85955.45 96501.53,85909.04 96468.06,85875.86">
        <lane id="238306272#0.33_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="557.61" shape="96880.42,86248.42 96851.16,86206.83 96815.02,86163.07 96759.27,86105.94 96699.94,86056.42 96623.58,86003.76 96555.67,85955.45 96501.53,85909.04 96469.22,85877.01"/>
    </edge>
    <edge id="238306272#1" from="407837860" to="880781293" priority="12" type="highway.motorway_link" spreadType="center" shape="96468.06,85875.86 96437.57,85840.51 96407.61,85801.94 96389.89,85776.80">
        <lane id="238306272#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="103.35" shape="96458.71,85865.02 96437.57,85840.51 96407.61,85801.94 96394.85,85783.84"/>
    </edge>
    <edge id="238306272#2" from="880781293" to="880781341" priority="12" type="highway.motorway_link" spreadType="center" shape="96389.89,85776.80 96385.56,85770.91 96341.58,85703.53 96296.64,85637.89">
        <lane id="238306272#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="163.73" shape="96388.78,85775.29 96385.56,85770.91 96341.58,85703.53 96297.61,85639.31"/>
    </edge>
    <edge id="238306276#1.0.0" from="2461520558" to="gneJ288" priority="13" type="highway.motorway" spreadType="center" shape="100124.83,89411.35 100097.81,89391.64 100067.75,89372.28 100016.86,89341.58 99979.30,89323.48 99934.44,89305.31 99884.67,89286.55 99838.34,89270.68 99771.67,89251.51 99739.70,89242.62 99686.41,89230.56">
        <lane id="238306276#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="476.44" shape="100121.68,89413.14 100095.94,89394.36 100066.00,89375.08 100015.29,89344.49 99977.96,89326.50 99933.24,89308.38 99883.55,89289.66 99837.35,89273.83 99770.77,89254.69 99738.89,89245.82 99685.83,89233.81"/>
        <lane id="238306276#1.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="476.44" shape="100123.63,89410.47 100097.81,89391.64 100067.75,89372.28 100016.86,89341.58 99979.30,89323.48 99934.44,89305.31 99884.67,89286.55 99838.34,89270.68 99771.67,89251.51 99739.70,89242.62 99686.56,89230.59"/>
        <lane id="238306276#1.0.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="476.44" shape="100125.57,89407.81 100099.68,89388.92 100069.50,89369.48 100018.43,89338.67 99980.64,89320.46 99935.64,89302.24 99885.79,89283.44 99839.33,89267.53 99772.57,89248.33 99740.51,89239.42 99687.28,89227.37"/>
    </edge>
    <edge id="238306276#1.0.478" from="gneJ288" to="gneJ45" priority="13" type="highway.motorway" spreadType="center" shape="99686.41,89230.56 99677.86,89228.62 99623.89,89217.94 99567.54,89208.60 99520.52,89201.84 99478.15,89196.82 99415.19,89189.20 99377.76,89183.84 99339.21,89176.10 99301.62,89167.69 99258.44,89156.69 99221.58,89145.20 99180.82,89130.78 99145.01,89116.91 99083.88,89088.15 99059.50,89074.41 99026.16,89056.43 98977.51,89029.98 98923.77,88999.53 98874.11,88976.47 98839.20,88963.09 98802.40,88950.96 98757.18,88938.17">
        <lane id="238306276#1.0.478_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="980.06" shape="99685.53,89233.75 99677.17,89231.85 99623.30,89221.19 99567.04,89211.86 99520.09,89205.11 99477.76,89200.10 99414.76,89192.47 99377.20,89187.09 99338.52,89179.33 99300.85,89170.90 99257.54,89159.87 99220.54,89148.33 99179.67,89133.87 99143.71,89119.95 99082.37,89091.08 99057.91,89077.30 99024.59,89059.33 98975.91,89032.87 98922.26,89002.47 98872.82,88979.51 98838.09,88966.20 98801.43,88954.12 98759.35,88942.21"/>
        <lane id="238306276#1.0.478_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="980.06" shape="99686.26,89230.53 99677.86,89228.62 99623.89,89217.94 99567.54,89208.60 99520.52,89201.84 99478.15,89196.82 99415.19,89189.20 99377.76,89183.84 99339.21,89176.10 99301.62,89167.69 99258.44,89156.69 99221.58,89145.20 99180.82,89130.78 99145.01,89116.91 99083.88,89088.15 99059.50,89074.41 99026.16,89056.43 98977.51,89029.98 98923.77,88999.53 98874.11,88976.47 98839.20,88963.09 98802.40,88950.96 98760.25,88939.04"/>
        <lane id="238306276#1.0.478_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="980.06" shape="99686.99,89227.31 99678.55,89225.39 99624.48,89214.69 99568.04,89205.34 99520.95,89198.57 99478.54,89193.54 99415.62,89185.93 99378.32,89180.59 99339.90,89172.87 99302.39,89164.48 99259.34,89153.51 99222.62,89142.07 99181.97,89127.69 99146.31,89113.87 99085.39,89085.22 99061.09,89071.52 99027.73,89053.53 98979.11,89027.09 98925.28,88996.59 98875.40,88973.43 98840.31,88959.98 98803.37,88947.80 98761.14,88935.86"/>
    </edge>
    <edge id="238459506.0" from="2462940312" to="gneJ39" priority="13" type="highway.motorway" spreadType="center" shape="103670.43,90669.88 103569.30,90634.00">
        <lane id="238459506.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="104.45" shape="103667.39,90674.05 103568.95,90639.13"/>
        <lane id="238459506.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="104.45" shape="103668.50,90670.94 103570.05,90636.02"/>
        <lane id="238459506.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="104.45" shape="103669.60,90667.83 103571.16,90632.91"/>
        <lane id="238459506.0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="104.45" shape="103670.70,90664.72 103572.26,90629.80"/>
    </edge>
    <edge id="238459506.6" from="gneJ39" to="2462940276" priority="13" type="highway.motorway" spreadType="center" shape="103569.62,90632.42 103518.14,90614.32 103386.75,90565.21 103350.03,90550.73 103297.66,90530.22 103235.61,90505.05 103141.47,90467.33 103093.46,90447.31 103077.27,90441.04 103037.96,90423.92 103004.43,90409.73 102971.23,90395.34 102946.40,90383.97 102919.35,90369.99 102889.58,90356.13 102851.57,90336.48 102833.57,90327.17 102805.67,90313.82 102775.30,90301.17 102754.21,90292.44 102735.82,90285.90 102711.99,90277.66 102690.38,90270.75 102670.15,90264.97 102636.67,90256.77 102604.19,90251.04 102580.82,90246.72 102549.76,90243.16 102524.63,90240.88 102498.21,90239.54 102466.23,90238.71 102436.87,90239.49 102400.24,90240.71 102384.53,90241.41 102364.49,90242.49 102302.10,90243.76 102265.65,90243.06 102245.46,90242.03 102238.93,90241.69 102210.65,90239.60 102174.79,90234.24 102145.21,90228.37 102127.93,90224.21 102091.95,90215.31">
        <lane id="238459506.6_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1554.21" shape="103567.22,90635.07 103517.01,90617.42 103385.57,90568.29 103348.82,90553.80 103296.44,90533.29 103234.38,90508.11 103140.22,90470.38 103092.23,90450.37 103076.01,90444.09 103036.66,90426.95 103003.13,90412.76 102969.89,90398.35 102944.95,90386.94 102917.90,90372.95 102888.13,90359.09 102850.05,90339.41 102832.10,90330.12 102804.32,90316.83 102774.03,90304.22 102753.03,90295.52 102734.73,90289.01 102710.95,90280.79 102689.42,90273.91 102669.30,90268.16 102635.99,90260.00 102603.60,90254.29 102580.33,90249.99 102549.42,90246.44 102524.40,90244.17 102498.08,90242.84 102466.23,90242.01 102436.97,90242.79 102400.37,90244.01 102384.69,90244.71 102364.61,90245.79 102302.10,90247.06 102265.53,90246.36 102245.29,90245.33 102238.72,90244.98 102210.28,90242.88 102174.22,90237.49 102144.50,90231.59 102127.15,90227.42 102091.29,90218.55"/>
        <lane id="238459506.6_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1554.21" shape="103568.31,90631.96 103518.14,90614.32 103386.75,90565.21 103350.03,90550.73 103297.66,90530.22 103235.61,90505.05 103141.47,90467.33 103093.46,90447.31 103077.27,90441.04 103037.96,90423.92 103004.43,90409.73 102971.23,90395.34 102946.40,90383.97 102919.35,90369.99 102889.58,90356.13 102851.57,90336.48 102833.57,90327.17 102805.67,90313.82 102775.30,90301.17 102754.21,90292.44 102735.82,90285.90 102711.99,90277.66 102690.38,90270.75 102670.15,90264.97 102636.67,90256.77 102604.19,90251.04 102580.82,90246.72 102549.76,90243.16 102524.63,90240.88 102498.21,90239.54 102466.23,90238.71 102436.87,90239.49 102400.24,90240.71 102384.53,90241.41 102364.49,90242.49 102302.10,90243.76 102265.65,90243.06 102245.46,90242.03 102238.93,90241.69 102210.65,90239.60 102174.79,90234.24 102145.21,90228.37 102127.93,90224.21 102092.08,90215.34"/>
        <lane id="238459506.6_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1554.21" shape="103569.40,90628.85 103519.27,90611.22 103387.93,90562.13 103351.24,90547.66 103298.88,90527.15 103236.84,90501.99 103142.72,90464.28 103094.69,90444.25 103078.53,90437.99 103039.26,90420.89 103005.73,90406.70 102972.57,90392.33 102947.85,90381.00 102920.80,90367.03 102891.03,90353.17 102853.09,90333.55 102835.04,90324.22 102807.02,90310.81 102776.57,90298.12 102755.39,90289.36 102736.91,90282.79 102713.03,90274.53 102691.34,90267.59 102671.00,90261.78 102637.35,90253.54 102604.78,90247.79 102581.31,90243.45 102550.10,90239.88 102524.86,90237.59 102498.34,90236.24 102466.23,90235.41 102436.77,90236.19 102400.11,90237.41 102384.37,90238.11 102364.37,90239.19 102302.10,90240.46 102265.77,90239.76 102245.63,90238.73 102239.14,90238.40 102211.02,90236.32 102175.36,90230.99 102145.92,90225.15 102128.71,90221.00 102092.88,90212.14"/>
    </edge>
    <edge id="238459509.0" from="2462940276" to="gneJ41" priority="13" type="highway.motorway" spreadType="center" shape="102091.95,90215.31 102070.25,90209.43 102048.45,90201.90 102019.11,90192.05 102000.22,90184.54 101971.18,90172.14 101939.87,90156.85 101899.11,90137.63 101862.61,90120.57 101815.95,90102.13 101783.56,90090.09 101738.27,90077.52 101710.85,90071.23 101679.46,90065.75 101655.19,90062.83 101609.55,90057.48 101582.64,90054.25 101553.09,90050.22 101530.63,90047.32 101505.10,90044.58 101473.33,90038.88 101448.35,90033.12 101422.02,90025.22 101395.15,90016.33 101362.02,90003.12 101334.05,89990.57 101305.83,89975.38 101268.41,89953.92 101206.32,89908.61 101187.13,89892.00 101135.84,89849.35 101112.99,89830.76 101089.49,89812.88 101072.25,89800.78 101052.30,89788.35 101028.53,89774.69 101003.43,89761.65 100964.86,89745.49 100935.32,89734.71 100917.92,89728.93 100899.05,89723.32 100871.75,89716.57 100849.74,89711.32 100824.56,89707.68 100796.69,89704.88 100765.96,89703.65 100731.55,89702.55 100683.02,89702.88 100633.67,89701.78 100598.18,89700.90 100564.02,89696.31 100523.15,89687.83 100486.76,89678.51 100448.12,89665.40 100415.60,89651.50 100375.29,89628.86 100351.74,89613.92 100315.77,89586.48 100283.62,89558.00 100272.99,89548.41 100262.45,89538.15">
        <lane id="238459509.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1993.55" shape="102090.95,90218.46 102069.28,90212.59 102047.39,90205.02 102017.97,90195.15 101998.96,90187.59 101969.81,90175.14 101938.44,90159.83 101897.71,90140.62 101861.30,90123.60 101814.77,90105.21 101782.54,90093.23 101737.46,90080.72 101710.20,90074.47 101678.98,90069.02 101654.80,90066.11 101609.16,90060.76 101582.22,90057.52 101552.66,90053.49 101530.24,90050.60 101504.63,90047.85 101472.67,90042.11 101447.50,90036.31 101421.03,90028.37 101394.02,90019.43 101360.73,90006.16 101332.59,89993.53 101304.23,89978.26 101266.61,89956.69 101204.26,89911.19 101184.99,89894.52 101133.74,89851.90 101110.95,89833.35 101087.54,89815.54 101070.43,89803.53 101050.60,89791.18 101026.95,89777.59 101002.03,89764.64 100963.66,89748.56 100934.23,89737.83 100916.93,89732.08 100898.18,89726.51 100870.97,89719.78 100849.12,89714.56 100824.16,89710.96 100796.46,89708.17 100765.84,89706.95 100731.51,89705.85 100682.99,89706.18 100633.59,89705.08 100597.92,89704.19 100563.46,89699.56 100522.41,89691.05 100485.82,89681.68 100446.94,89668.48 100414.14,89654.46 100373.60,89631.69 100349.85,89616.63 100313.67,89589.03 100281.42,89560.46 100270.73,89550.82 100260.90,89541.24"/>
        <lane id="238459509.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1993.55" shape="102091.82,90215.27 102070.25,90209.43 102048.45,90201.90 102019.11,90192.05 102000.22,90184.54 101971.18,90172.14 101939.87,90156.85 101899.11,90137.63 101862.61,90120.57 101815.95,90102.13 101783.56,90090.09 101738.27,90077.52 101710.85,90071.23 101679.46,90065.75 101655.19,90062.83 101609.55,90057.48 101582.64,90054.25 101553.09,90050.22 101530.63,90047.32 101505.10,90044.58 101473.33,90038.88 101448.35,90033.12 101422.02,90025.22 101395.15,90016.33 101362.02,90003.12 101334.05,89990.57 101305.83,89975.38 101268.41,89953.92 101206.32,89908.61 101187.13,89892.00 101135.84,89849.35 101112.99,89830.76 101089.49,89812.88 101072.25,89800.78 101052.30,89788.35 101028.53,89774.69 101003.43,89761.65 100964.86,89745.49 100935.32,89734.71 100917.92,89728.93 100899.05,89723.32 100871.75,89716.57 100849.74,89711.32 100824.56,89707.68 100796.69,89704.88 100765.96,89703.65 100731.55,89702.55 100683.02,89702.88 100633.67,89701.78 100598.18,89700.90 100564.02,89696.31 100523.15,89687.83 100486.76,89678.51 100448.12,89665.40 100415.60,89651.50 100375.29,89628.86 100351.74,89613.92 100315.77,89586.48 100283.62,89558.00 100272.99,89548.41 100263.20,89538.88"/>
        <lane id="238459509.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1993.55" shape="102092.68,90212.09 102071.22,90206.27 102049.51,90198.78 102020.25,90188.95 102001.48,90181.49 101972.55,90169.14 101941.30,90153.87 101900.51,90134.64 101863.92,90117.54 101817.13,90099.05 101784.58,90086.95 101739.08,90074.32 101711.50,90067.99 101679.94,90062.48 101655.58,90059.55 101609.94,90054.20 101583.06,90050.98 101553.52,90046.95 101531.02,90044.04 101505.57,90041.31 101473.99,90035.65 101449.20,90029.93 101423.01,90022.07 101396.28,90013.23 101363.31,90000.08 101335.51,89987.61 101307.43,89972.50 101270.21,89951.15 101208.38,89906.03 101189.27,89889.48 101137.94,89846.80 101115.03,89828.17 101091.44,89810.22 101074.07,89798.03 101054.00,89785.52 101030.11,89771.79 101004.83,89758.66 100966.06,89742.42 100936.41,89731.59 100918.91,89725.78 100899.92,89720.13 100872.53,89713.36 100850.36,89708.08 100824.96,89704.40 100796.92,89701.59 100766.08,89700.35 100731.59,89699.25 100683.05,89699.58 100633.75,89698.48 100598.44,89697.61 100564.58,89693.06 100523.89,89684.61 100487.70,89675.34 100449.30,89662.32 100417.06,89648.54 100376.98,89626.03 100353.63,89611.21 100317.87,89583.93 100285.82,89555.54 100275.25,89546.00 100265.50,89536.51"/>
    </edge>
    <edge id="238459509.2049.0" from="gneJ41" to="gneJ264" priority="13" type="highway.motorway" spreadType="center" shape="100260.41,89538.99 100192.62,89469.49 100160.44,89440.50">
        <lane id="238459509.2049.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="139.04" shape="100256.12,89541.68 100189.19,89473.06 100157.34,89444.37"/>
        <lane id="238459509.2049.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="139.04" shape="100258.48,89539.37 100191.48,89470.68 100159.55,89441.91"/>
        <lane id="238459509.2049.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="139.04" shape="100260.84,89537.07 100193.76,89468.30 100161.75,89439.46"/>
        <lane id="238459509.2049.0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="139.04" shape="100263.21,89534.77 100196.05,89465.92 100163.96,89437.01"/>
    </edge>
    <edge id="238459509.2049.140" from="gneJ264" to="2461520558" priority="13" type="highway.motorway" spreadType="center">
        <lane id="238459509.2049.140_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="44.19" shape="100157.23,89444.28 100121.98,89417.64"/>
        <lane id="238459509.2049.140_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="44.19" shape="100159.22,89441.65 100123.97,89415.00"/>
        <lane id="238459509.2049.140_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="44.19" shape="100161.21,89439.01 100125.96,89412.37"/>
        <lane id="238459509.2049.140_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="44.19" shape="100163.20,89436.38 100127.95,89409.74"/>
    </edge>
    <edge id="238459511.0" from="2462939999" to="13832464" priority="12" type="highway.motorway_link" spreadType="center" shape="104398.19,90901.78 104381.67,90895.53 104344.83,90885.71 104303.86,90872.53 104254.68,90852.75">
        <lane id="238459511.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="133.85" shape="104384.43,90896.57 104381.67,90895.53 104344.83,90885.71 104303.86,90872.53 104257.72,90853.97"/>
    </edge>
    <edge id="238459514#1" from="409724018" to="13832464" priority="13" type="highway.motorway" spreadType="center" shape="105199.63,91059.96 105167.68,91056.81 105102.87,91046.26 104998.19,91026.91 104865.91,90999.71 104839.48,90994.04 104768.23,90977.95 104701.00,90963.17 104654.18,90951.96 104585.04,90935.69 104524.85,90920.86 104465.40,90904.86 104438.58,90898.11 104392.01,90886.20 104341.40,90873.00 104294.32,90859.66 104277.93,90855.33 104255.81,90848.07">
        <lane id="238459514#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="961.60" shape="105195.70,91061.23 105167.47,91058.45 105102.59,91047.89 104997.87,91028.53 104865.57,91001.32 104839.13,90995.65 104767.87,90979.56 104700.63,90964.78 104653.80,90953.57 104584.65,90937.29 104524.44,90922.46 104464.98,90906.46 104438.17,90899.71 104391.60,90887.80 104340.97,90874.59 104293.88,90861.25 104277.46,90856.91 104257.88,90850.49"/>
        <lane id="238459514#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="961.60" shape="105196.02,91057.95 105167.89,91055.17 105103.15,91044.63 104998.51,91025.29 104866.25,90998.10 104839.83,90992.43 104768.59,90976.34 104701.37,90961.56 104654.56,90950.35 104585.43,90934.09 104525.26,90919.26 104465.82,90903.26 104438.99,90896.51 104392.42,90884.60 104341.83,90871.41 104294.76,90858.07 104278.40,90853.75 104258.91,90847.35"/>
    </edge>
    <edge id="238459528#1.0" from="13832464" to="gneJ34" priority="13" type="highway.motorway" spreadType="center" shape="104255.17,90849.63 104163.80,90823.02 104108.74,90807.09 104009.88,90778.15 103996.96,90773.93">
        <lane id="238459528#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="268.31" shape="104254.74,90852.94 104162.88,90826.19 104107.82,90810.26 104008.90,90781.30 103997.15,90777.46"/>
        <lane id="238459528#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="268.31" shape="104255.66,90849.77 104163.80,90823.02 104108.74,90807.09 104009.88,90778.15 103998.18,90774.33"/>
        <lane id="238459528#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="268.31" shape="104256.58,90846.60 104164.72,90819.85 104109.66,90803.92 104010.86,90775.00 103999.20,90771.19"/>
    </edge>
    <edge id="238459528#1.269" from="gneJ34" to="2462940312" priority="13" type="highway.motorway" spreadType="center" shape="103997.05,90772.25 103854.65,90727.41 103756.72,90696.23 103727.97,90686.48 103671.82,90666.62">
        <lane id="238459528#1.269_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="339.36" shape="103995.33,90773.44 103854.15,90728.98 103756.20,90697.80 103727.43,90688.04 103672.52,90668.62"/>
        <lane id="238459528#1.269_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="339.36" shape="103996.32,90770.29 103855.15,90725.84 103757.24,90694.66 103728.51,90684.92 103673.64,90665.51"/>
    </edge>
    <edge id="238459542" from="409724052" to="829440931" priority="12" type="highway.motorway_link" spreadType="center" shape="104897.00,91018.67 104866.38,91012.05 104840.49,91006.52 104805.47,90999.53 104769.54,90991.21 104605.20,90954.39 104559.97,90943.23">
        <lane id="238459542_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="374.30" shape="104918.63,91025.03 104866.03,91013.66 104840.16,91008.14 104805.12,91001.14 104769.17,90992.82 104604.82,90956.00 104553.34,90943.29"/>
        <lane id="238459542_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="374.30" shape="104919.32,91021.81 104866.73,91010.44 104840.82,91004.90 104805.82,90997.92 104769.91,90989.60 104605.58,90952.78 104554.13,90940.09"/>
    </edge>
    <edge id="238459551.0" from="2462940214" to="gneJ286" priority="13" type="highway.motorway" spreadType="center" shape="104369.04,91536.14 104364.64,91530.87 104362.72,91516.82 104360.09,91487.98 104357.28,91453.34 104356.24,91417.05 104356.57,91369.88 104357.46,91322.19 104359.05,91271.29 104359.52,91243.25 104358.09,91213.74 104355.89,91191.98 104352.98,91168.06 104348.97,91147.13 104346.19,91133.96">
        <lane id="238459551.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="405.04" shape="104367.77,91537.20 104363.07,91531.56 104361.08,91517.01 104358.45,91488.12 104355.63,91453.43 104354.59,91417.07 104354.92,91369.86 104355.81,91322.15 104357.40,91271.25 104357.87,91243.28 104356.44,91213.86 104354.25,91192.16 104351.35,91168.32 104347.35,91147.46 104344.61,91134.45"/>
        <lane id="238459551.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="405.04" shape="104370.31,91535.08 104366.21,91530.18 104364.36,91516.63 104361.73,91487.84 104358.93,91453.25 104357.89,91417.03 104358.22,91369.90 104359.11,91322.23 104360.70,91271.33 104361.17,91243.22 104359.74,91213.62 104357.53,91191.80 104354.61,91167.80 104350.59,91146.80 104347.84,91133.77"/>
    </edge>
    <edge id="238459551.405" from="gneJ286" to="2462940312" priority="13" type="highway.motorway" spreadType="center" shape="104346.19,91133.96 104345.05,91128.58 104338.40,91103.64 104327.55,91075.06 104317.60,91053.57 104304.61,91025.87 104290.48,91000.03 104276.75,90976.55 104261.19,90954.20 104253.01,90943.71 104238.30,90928.13 104221.67,90911.13 104206.99,90897.66 104191.14,90883.72 104165.01,90865.21 104148.38,90854.74 104122.68,90840.49 104098.30,90829.80 104083.91,90823.48 104061.14,90814.26 104025.31,90801.44 103976.30,90783.86 103902.01,90757.43 103861.08,90742.37 103796.94,90719.51 103733.49,90696.36 103669.30,90673.26">
        <lane id="238459551.405_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="862.38" shape="104344.54,91134.16 104343.44,91128.96 104336.83,91104.15 104326.03,91075.70 104316.10,91054.27 104303.14,91026.62 104289.04,91000.84 104275.36,90977.44 104259.86,90955.18 104251.76,90944.79 104237.11,90929.27 104220.52,90912.32 104205.89,90898.89 104190.12,90885.02 104164.09,90866.58 104147.54,90856.16 104121.95,90841.97 104097.64,90831.31 104083.27,90825.00 104060.55,90815.80 104024.75,90802.99 103975.74,90785.41 103901.45,90758.98 103860.52,90743.92 103796.38,90721.06 103732.93,90697.91 103670.11,90675.31"/>
        <lane id="238459551.405_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="862.38" shape="104347.77,91133.47 104346.66,91128.20 104339.97,91103.13 104329.07,91074.42 104319.10,91052.87 104306.08,91025.12 104291.92,90999.22 104278.14,90975.66 104262.52,90953.22 104254.26,90942.63 104239.49,90926.99 104222.82,90909.94 104208.09,90896.43 104192.16,90882.42 104165.93,90863.84 104149.22,90853.32 104123.41,90839.01 104098.96,90828.29 104084.55,90821.96 104061.73,90812.72 104025.87,90799.89 103976.86,90782.31 103902.57,90755.88 103861.64,90740.82 103797.50,90717.96 103734.05,90694.81 103671.23,90672.20"/>
    </edge>
    <edge id="238551815.0.0.0" from="gneJ242" to="gneJ257" priority="12" type="highway.motorway_link" spreadType="center" shape="110254.55,92177.80 110250.58,92182.44 110100.11,92224.09">
        <lane id="238551815.0.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="155.14" shape="110249.63,92182.70 110100.11,92224.09"/>
    </edge>
    <edge id="238551815.0.0.193" from="gneJ256" to="gneJ251" priority="12" type="highway.motorway_link" spreadType="center" shape="109860.41,92197.70 109733.04,92114.79 109728.25,92108.67">
        <lane id="238551815.0.0.193_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="150.80" shape="109860.41,92197.70 109734.03,92115.43"/>
    </edge>
    <edge id="238559090.103.0.0" from="gneJ0" to="gneJ281" priority="12" type="highway.motorway_link" spreadType="center" shape="115123.72,95675.15 115125.53,95663.40 115126.21,95652.63">
        <lane id="238559090.103.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="22.68" shape="115123.72,95675.15 115125.53,95663.40 115126.21,95652.63"/>
    </edge>
    <edge id="238559090.103.0.22" from="gneJ281" to="gneJ18" priority="12" type="highway.motorway_link" spreadType="center" shape="115126.21,95652.63 115126.44,95649.00 115124.68,95633.25 115122.37,95614.49 115117.58,95594.32 115110.52,95574.92 115099.80,95554.08 115088.14,95534.31 115047.83,95481.95 115035.74,95465.56">
        <lane id="238559090.103.0.22_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="212.60" shape="115126.21,95652.63 115126.44,95649.00 115124.68,95633.25 115122.37,95614.49 115117.58,95594.32 115110.52,95574.92 115099.80,95554.08 115088.14,95534.31 115047.83,95481.95 115035.74,95465.56"/>
    </edge>
    <edge id="238559101#1.0.0" from="2463817134" to="gneJ282" priority="13" type="highway.motorway" spreadType="center" shape="114913.75,95344.72 114832.98,95282.49 114785.18,95247.17 114738.43,95214.15 114704.40,95188.01 114671.51,95163.07 114643.02,95140.11 114611.83,95113.12 114588.23,95091.93 114563.21,95068.31 114556.30,95061.49">
        <lane id="238559101#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="455.07" shape="114911.62,95345.16 114831.99,95283.81 114784.21,95248.51 114737.45,95215.48 114703.40,95189.32 114670.49,95164.37 114641.96,95141.38 114610.74,95114.36 114587.11,95093.14 114562.06,95069.50 114555.14,95062.66"/>
        <lane id="238559101#1.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="455.07" shape="114913.64,95342.55 114833.97,95281.17 114786.15,95245.83 114739.41,95212.82 114705.40,95186.70 114672.53,95161.77 114644.08,95138.84 114612.92,95111.88 114589.35,95090.72 114564.36,95067.12 114557.46,95060.32"/>
    </edge>
    <edge id="238559101#1.0.456" from="gneJ282" to="gneJ22" priority="13" type="highway.motorway" spreadType="center" shape="114556.30,95061.49 114532.80,95038.29 114507.70,95011.46 114481.95,94982.27 114458.82,94952.57 114429.35,94914.62 114369.64,94829.13 114355.42,94807.64 114339.02,94780.33 114323.34,94752.12 114305.25,94717.75 114292.19,94690.35 114273.31,94647.51 114260.30,94616.31 114249.55,94588.22 114236.89,94554.76 114226.89,94524.82 114212.44,94476.53 114204.03,94445.88 114195.46,94406.16 114187.59,94366.69 114183.59,94343.51 114177.09,94305.01 114172.09,94263.52 114166.89,94217.99 114161.56,94171.10 114155.21,94120.99 114148.46,94071.91 114141.28,94023.81 114135.87,93991.47 114126.42,93941.08 114122.32,93920.61 114113.04,93880.28 114103.75,93845.68 114096.50,93818.15 114082.52,93768.29 114070.07,93728.73 114057.47,93690.62 114028.98,93613.74 113998.09,93539.42 113980.01,93499.91 113968.23,93477.29 113950.58,93439.60 113920.74,93382.57 113908.32,93360.32 113874.67,93303.44 113855.81,93273.09 113835.40,93241.76 113799.31,93189.22 113773.54,93153.83 113756.60,93131.42 113724.77,93090.43 113692.31,93050.78 113658.99,93009.87 113632.90,92978.10 113606.15,92944.97 113590.49,92925.15 113569.66,92898.19 113545.22,92863.36 113538.86,92853.45 113530.22,92840.30 113518.74,92822.00 113505.54,92800.20 113492.30,92776.72 113481.16,92754.23 113466.88,92726.03 113451.72,92695.94 113437.17,92666.53 113421.18,92634.61 113402.85,92599.77 113390.18,92579.04 113374.86,92554.80 113356.12,92526.73 113345.90,92513.83 113322.34,92482.81">
        <lane id="238559101#1.0.456_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2908.75" shape="114555.14,95062.66 114531.62,95039.44 114506.48,95012.57 114480.68,94983.32 114457.52,94953.58 114428.02,94915.60 114368.28,94830.06 114354.02,94808.52 114337.59,94781.16 114321.89,94752.91 114303.77,94718.49 114290.69,94691.04 114271.79,94648.16 114258.77,94616.92 114248.01,94588.81 114235.34,94555.31 114225.32,94525.32 114210.85,94476.98 114202.43,94446.27 114193.84,94406.50 114185.97,94366.99 114181.96,94343.79 114175.46,94305.25 114170.45,94263.71 114165.25,94218.18 114159.92,94171.30 114153.57,94121.21 114146.83,94072.14 114139.65,94024.07 114134.25,93991.76 114124.80,93941.39 114120.71,93920.96 114111.44,93880.68 114102.16,93846.10 114094.91,93818.58 114080.94,93768.76 114068.50,93729.24 114055.91,93691.17 114027.44,93614.34 113996.58,93540.08 113978.53,93500.63 113966.75,93478.02 113949.10,93440.33 113919.29,93383.35 113906.89,93361.14 113873.26,93304.30 113854.42,93273.98 113834.03,93242.68 113797.96,93190.17 113772.21,93154.81 113755.29,93132.42 113723.48,93091.46 113691.03,93051.82 113657.71,93010.91 113631.62,92979.14 113604.86,92946.00 113589.19,92926.17 113568.33,92899.17 113543.85,92864.28 113537.48,92854.35 113528.83,92841.19 113517.34,92822.87 113504.12,92801.03 113490.84,92777.49 113479.68,92754.97 113465.41,92726.77 113450.24,92696.68 113435.69,92667.27 113419.71,92635.36 113401.41,92600.59 113388.78,92579.91 113373.48,92555.70 113354.78,92527.70 113344.60,92514.84 113321.83,92484.87"/>
        <lane id="238559101#1.0.456_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2908.75" shape="114557.46,95060.32 114533.98,95037.14 114508.92,95010.35 114483.22,94981.22 114460.12,94951.56 114430.68,94913.64 114371.00,94828.20 114356.82,94806.76 114340.45,94779.50 114324.79,94751.33 114306.73,94717.01 114293.69,94689.66 114274.83,94646.86 114261.83,94615.70 114251.09,94587.63 114238.44,94554.21 114228.46,94524.32 114214.03,94476.08 114205.63,94445.49 114197.08,94405.82 114189.21,94366.39 114185.22,94343.23 114178.72,94304.77 114173.73,94263.33 114168.53,94217.80 114163.20,94170.90 114156.85,94120.77 114150.09,94071.68 114142.91,94023.55 114137.49,93991.18 114128.04,93940.77 114123.93,93920.26 114114.64,93879.88 114105.34,93845.26 114098.09,93817.72 114084.10,93767.82 114071.64,93728.22 114059.03,93690.07 114030.52,93613.14 113999.60,93538.76 113981.49,93499.19 113969.71,93476.56 113952.06,93438.87 113922.19,93381.79 113909.75,93359.50 113876.08,93302.58 113857.20,93272.20 113836.77,93240.84 113800.66,93188.27 113774.87,93152.85 113757.91,93130.42 113726.06,93089.40 113693.59,93049.74 113660.27,93008.83 113634.18,92977.06 113607.44,92943.94 113591.79,92924.13 113570.99,92897.21 113546.59,92862.44 113540.24,92852.55 113531.61,92839.41 113520.14,92821.13 113506.96,92799.37 113493.76,92775.95 113482.64,92753.49 113468.35,92725.29 113453.20,92695.20 113438.65,92665.79 113422.65,92633.86 113404.29,92598.95 113391.58,92578.17 113376.24,92553.90 113357.46,92525.76 113347.20,92512.82 113324.46,92482.87"/>
    </edge>
    <edge id="238559101#1.3366" from="gneJ22" to="gneJ20" priority="13" type="highway.motorway" spreadType="center" shape="113321.04,92483.39 113304.15,92462.07 113280.43,92435.73 113261.87,92416.02 113240.64,92395.90 113215.67,92373.03 113191.73,92352.00 113166.89,92332.65 113144.56,92316.40 113117.60,92297.45 113089.86,92280.68 113051.88,92259.83 113017.07,92241.81 113001.07,92234.14 112981.85,92226.24">
        <lane id="238559101#1.3366_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="424.42" shape="113317.64,92484.41 113301.63,92464.20 113278.00,92437.97 113259.53,92418.35 113238.39,92398.31 113213.47,92375.49 113189.63,92354.54 113164.90,92335.29 113142.64,92319.08 113115.80,92300.22 113088.21,92283.54 113050.33,92262.74 113015.60,92244.76 112999.73,92237.16 112984.74,92231.00"/>
        <lane id="238559101#1.3366_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="424.42" shape="113320.22,92482.36 113304.15,92462.07 113280.43,92435.73 113261.87,92416.02 113240.64,92395.90 113215.67,92373.03 113191.73,92352.00 113166.89,92332.65 113144.56,92316.40 113117.60,92297.45 113089.86,92280.68 113051.88,92259.83 113017.07,92241.81 113001.07,92234.14 112986.00,92227.95"/>
        <lane id="238559101#1.3366_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="424.42" shape="113322.81,92480.31 113306.67,92459.94 113282.86,92433.49 113264.21,92413.69 113242.89,92393.49 113217.87,92370.57 113193.83,92349.46 113168.88,92330.01 113146.48,92313.72 113119.40,92294.68 113091.51,92277.82 113053.43,92256.92 113018.54,92238.86 113002.41,92231.12 112987.25,92224.89"/>
    </edge>
    <edge id="238559118#1.0.0" from="231212829" to="gneJ280" priority="12" type="highway.motorway_link" spreadType="center" shape="115202.66,95679.57 115195.86,95674.59 115179.51,95676.36 115165.54,95685.55 115154.30,95699.94 115141.06,95716.88 115130.50,95736.07 115129.30,95740.86 115124.85,95749.72 115126.42,95766.75 115131.73,95775.57 115134.79,95778.52">
        <lane id="238559118#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="148.08" shape="115201.43,95678.67 115195.86,95674.59 115179.51,95676.36 115165.54,95685.55 115154.30,95699.94 115141.06,95716.88 115130.50,95736.07 115129.30,95740.86 115124.85,95749.72 115126.42,95766.75 115131.73,95775.57 115134.68,95778.42"/>
    </edge>
    <edge id="238559118#1.0.169" from="gneJ280" to="gneJ2" priority="12" type="highway.motorway_link" spreadType="center" shape="115134.79,95778.52 115138.59,95782.19 115152.56,95787.52 115160.55,95787.16">
        <lane id="238559118#1.0.169_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="28.08" shape="115134.90,95778.62 115138.59,95782.19 115152.56,95787.52 115160.55,95787.16"/>
    </edge>
    <edge id="24384582.0" from="1155340687" to="gneJ323" priority="12" type="highway.motorway_link" spreadType="center" shape="62517.44,60219.23 62508.45,60231.92 62503.10,60243.73 62500.09,60257.17 62500.68,60272.16 62504.27,60279.73">
        <lane id="24384582.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="65.52" shape="62517.44,60219.23 62508.45,60231.92 62503.10,60243.73 62500.09,60257.17 62500.68,60272.16 62504.21,60279.59"/>
    </edge>
    <edge id="24384582.65" from="gneJ323" to="gneJ335" priority="12" type="highway.motorway_link" spreadType="center" shape="62504.27,60279.73 62509.69,60291.14 62520.90,60305.58 62536.69,60316.37 62556.49,60325.36 62574.29,60330.06 62591.78,60331.80 62615.16,60328.31 62638.93,60319.56 62653.88,60306.42 62664.17,60293.30 62668.61,60276.35 62670.37,60260.97 62666.29,60239.37">
        <lane id="24384582.65_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="241.80" shape="62504.33,60279.87 62509.69,60291.14 62520.90,60305.58 62536.69,60316.37 62556.49,60325.36 62574.29,60330.06 62591.78,60331.80 62615.16,60328.31 62638.93,60319.56 62653.88,60306.42 62664.17,60293.30 62668.61,60276.35 62670.37,60260.97 62667.47,60245.61"/>
    </edge>
    <edge id="24423567.0" from="13830113" to="gneJ267" priority="12" type="highway.motorway_link" spreadType="center" shape="73172.55,68493.59 73150.05,68481.24 73066.00,68416.85">
        <lane id="24423567.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="105.17" shape="73149.49,68480.81 73066.00,68416.85"/>
    </edge>
    <edge id="24423567.131" from="gneJ267" to="265395311" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="24423567.131_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="72.71" shape="73066.00,68416.85 73004.42,68378.18"/>
    </edge>
    <edge id="246591992" from="829440931" to="2462939999" priority="12" type="highway.motorway_link" spreadType="center" shape="104559.97,90943.23 104516.12,90931.89 104460.38,90917.47 104435.44,90910.72 104398.19,90901.78">
        <lane id="246591992_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="151.70" shape="104536.18,90938.78 104515.71,90933.49 104459.96,90919.07 104435.03,90912.32 104389.21,90901.32"/>
        <lane id="246591992_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="151.70" shape="104537.00,90935.59 104516.53,90930.29 104460.80,90915.87 104435.85,90909.12 104389.98,90898.11"/>
    </edge>
    <edge id="259277047#1.0.0" from="721619894" to="gneJ355" priority="12" type="highway.motorway_link" spreadType="center" shape="53608.15,51261.76 53584.39,51233.55 53550.17,51184.95 53521.76,51138.90">
        <lane id="259277047#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="150.43" shape="53608.15,51261.76 53584.39,51233.55 53550.17,51184.95 53521.76,51138.90"/>
    </edge>
    <edge id="259277047#1.0.150" from="gneJ355" to="gneJ201" priority="12" type="highway.motorway_link" spreadType="center" shape="53521.76,51138.90 53518.82,51134.13 53486.47,51086.34 53457.96,51047.53 53436.51,51022.31 53406.48,50989.05 53330.53,50916.62 53329.39,50908.07">
        <lane id="259277047#1.0.150_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="294.80" shape="53521.76,51138.90 53518.82,51134.13 53486.47,51086.34 53457.96,51047.53 53436.51,51022.31 53406.48,50989.05 53330.53,50916.62 53330.47,50916.16"/>
    </edge>
    <edge id="27146140#1.0" from="13829322" to="gneJ140" priority="13" type="highway.motorway" spreadType="center" shape="65376.13,62225.17 65261.58,62142.91 65105.45,62039.66">
        <lane id="27146140#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="310.28" shape="65368.06,62221.40 65260.64,62144.27 65112.19,62046.10"/>
        <lane id="27146140#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="310.28" shape="65369.98,62218.72 65262.52,62141.55 65114.01,62043.34"/>
    </edge>
    <edge id="27146140#1.301" from="gneJ140" to="13832323" priority="13" type="highway.motorway" spreadType="center" shape="65105.45,62039.66 65088.59,62028.24 65012.35,61975.56">
        <lane id="27146140#1.301_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="114.57" shape="65106.11,62044.09 65086.73,62030.96 65011.70,61979.12"/>
        <lane id="27146140#1.301_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="114.57" shape="65107.96,62041.36 65088.59,62028.24 65013.58,61976.41"/>
        <lane id="27146140#1.301_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="114.57" shape="65109.81,62038.63 65090.45,62025.52 65015.45,61973.69"/>
    </edge>
    <edge id="27146140#2" from="13832323" to="13832113" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27146140#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="192.67" shape="65010.20,61976.12 64849.45,61869.91"/>
        <lane id="27146140#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="192.67" shape="65012.02,61973.36 64851.27,61867.15"/>
    </edge>
    <edge id="27146230.101.0" from="gneJ118" to="gneJ268" priority="12" type="highway.motorway_link" spreadType="center" shape="70875.06,67380.23 70867.11,67384.45 70811.53,67379.09 70795.51,67380.73 70785.09,67387.05 70779.97,67391.12">
        <lane id="27146230.101.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="90.12" shape="70866.57,67384.40 70811.53,67379.09 70795.51,67380.73 70785.09,67387.05 70779.97,67391.12"/>
    </edge>
    <edge id="27146230.101.99.0" from="gneJ268" to="gneJ311" priority="12" type="highway.motorway_link" spreadType="center" shape="70779.97,67391.12 70775.45,67394.71 70771.17,67402.16">
        <lane id="27146230.101.99.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="14.21" shape="70779.97,67391.12 70775.45,67394.71 70771.24,67402.03"/>
    </edge>
    <edge id="27146230.101.99.14" from="gneJ311" to="297842936" priority="12" type="highway.motorway_link" spreadType="center" shape="70771.17,67402.16 70768.17,67407.40 70766.01,67418.08 70768.36,67429.65 70771.84,67437.01 70777.37,67444.15 70783.92,67448.63 70791.54,67451.58 70803.63,67453.36 70816.35,67450.60 70827.86,67444.24 70840.87,67434.10">
        <lane id="27146230.101.99.14_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="116.75" shape="70771.10,67402.29 70768.17,67407.40 70766.01,67418.08 70768.36,67429.65 70771.84,67437.01 70777.37,67444.15 70783.92,67448.63 70791.54,67451.58 70803.63,67453.36 70816.35,67450.60 70827.86,67444.24 70840.87,67434.10"/>
    </edge>
    <edge id="27146231#1.0" from="297842965" to="gneJ118" priority="13" type="highway.motorway" spreadType="center" shape="70964.57,67393.53 70894.65,67382.50 70875.06,67380.23">
        <lane id="27146231#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="91.80" shape="70962.58,67396.56 70894.20,67385.77 70871.91,67383.19"/>
        <lane id="27146231#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="91.80" shape="70963.10,67393.30 70894.65,67382.50 70872.29,67379.91"/>
        <lane id="27146231#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="91.80" shape="70963.61,67390.04 70895.10,67379.23 70872.67,67376.63"/>
    </edge>
    <edge id="27146231#1.389" from="gneJ121" to="2442968046" priority="13" type="highway.motorway" spreadType="center" shape="70558.61,67348.83 70510.37,67340.89 70431.44,67325.41 70375.27,67312.82">
        <lane id="27146231#1.389_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="187.25" shape="70559.88,67352.38 70509.78,67344.14 70430.76,67328.64 70375.98,67316.36"/>
        <lane id="27146231#1.389_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="187.25" shape="70560.42,67349.13 70510.37,67340.89 70431.44,67325.41 70376.70,67313.14"/>
        <lane id="27146231#1.389_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="187.25" shape="70560.95,67345.87 70510.96,67337.64 70432.12,67322.18 70377.42,67309.92"/>
    </edge>
    <edge id="27146231#1.90.0" from="gneJ118" to="gneJ312" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27146231#1.90.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="55.98" shape="70865.90,67380.83 70810.29,67374.37"/>
        <lane id="27146231#1.90.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="55.98" shape="70866.28,67377.55 70810.67,67371.09"/>
    </edge>
    <edge id="27146231#1.90.65" from="gneJ312" to="gneJ121" priority="13" type="highway.motorway" spreadType="center" shape="70810.48,67372.73 70774.51,67368.55 70645.94,67359.20 70558.61,67348.83">
        <lane id="27146231#1.90.65_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="245.68" shape="70810.29,67374.37 70774.35,67370.19 70645.78,67360.84 70565.75,67351.34"/>
        <lane id="27146231#1.90.65_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="245.68" shape="70810.67,67371.09 70774.67,67366.91 70646.10,67357.56 70566.14,67348.06"/>
    </edge>
    <edge id="27146231#2.0" from="2442968046" to="gneJ125" priority="13" type="highway.motorway" spreadType="center" shape="70375.27,67312.82 70277.56,67287.08 70191.51,67258.82 70114.29,67230.31 70050.96,67204.31 69984.60,67175.06 69892.67,67127.75 69796.78,67072.51 69714.47,67019.61 69624.76,66955.00 69531.60,66878.44 69454.07,66808.81 69363.16,66714.14 69318.62,66664.03 69273.79,66610.24 69204.63,66517.92 69177.62,66481.02 69144.51,66432.27 69092.94,66360.86 69055.24,66310.64 69019.48,66262.86 68916.84,66134.20 68891.40,66103.08 68739.43,65931.44 68693.93,65882.13 68638.93,65824.43 68513.01,65700.57 68376.86,65576.42">
        <lane id="27146231#2.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2699.82" shape="70373.43,67314.04 70277.09,67288.66 70190.97,67260.38 70113.69,67231.85 70050.31,67205.83 69983.89,67176.55 69891.88,67129.20 69795.92,67073.92 69713.54,67020.97 69623.75,66956.31 69530.52,66879.69 69452.92,66810.00 69361.95,66715.26 69317.37,66665.11 69272.50,66611.26 69203.30,66518.90 69176.27,66481.97 69143.16,66433.22 69091.61,66361.84 69053.92,66311.63 69018.17,66263.87 68915.56,66135.24 68890.14,66104.15 68738.21,65932.55 68692.73,65883.26 68637.75,65825.59 68511.88,65701.77 68376.84,65578.63"/>
        <lane id="27146231#2.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2699.82" shape="70374.27,67310.85 70278.03,67285.50 70192.05,67257.26 70114.89,67228.77 70051.61,67202.79 69985.31,67173.57 69893.46,67126.30 69797.64,67071.10 69715.40,67018.25 69625.77,66953.69 69532.68,66877.19 69455.22,66807.62 69364.37,66713.02 69319.87,66662.95 69275.08,66609.22 69205.96,66516.94 69178.97,66480.07 69145.86,66431.32 69094.27,66359.88 69056.56,66309.65 69020.79,66261.85 68918.12,66133.16 68892.66,66102.01 68740.65,65930.33 68695.13,65881.00 68640.11,65823.27 68514.14,65699.37 68379.06,65576.20"/>
    </edge>
    <edge id="27146231#2.2698" from="gneJ125" to="gneJ124" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27146231#2.2698_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="108.82" shape="68373.59,65577.97 68290.94,65507.19"/>
        <lane id="27146231#2.2698_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="108.82" shape="68375.74,65575.46 68293.08,65504.68"/>
        <lane id="27146231#2.2698_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="108.82" shape="68377.89,65572.95 68295.23,65502.18"/>
    </edge>
    <edge id="27146255.0" from="297843375" to="gneJ317" priority="12" type="highway.motorway_link" spreadType="center" shape="68048.85,65542.14 68050.10,65496.56 68046.58,65472.15 68042.40,65457.53 68031.99,65438.52 68017.86,65416.20 68007.85,65398.23 67997.50,65376.17 67992.17,65348.64 67990.33,65335.47 67986.15,65309.60 67984.13,65300.24">
        <lane id="27146255.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="255.51" shape="68048.85,65542.14 68050.10,65496.56 68046.58,65472.15 68042.40,65457.53 68031.99,65438.52 68017.86,65416.20 68007.85,65398.23 67997.50,65376.17 67992.17,65348.64 67990.33,65335.47 67986.15,65309.60 67984.15,65300.35"/>
    </edge>
    <edge id="27146255.255.0" from="gneJ317" to="gneJ370" priority="12" type="highway.motorway_link" spreadType="center" shape="67984.13,65300.24 67979.87,65288.45 67973.97,65279.98 67960.20,65260.39">
        <lane id="27146255.255.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="36.66" shape="67984.09,65300.14 67979.87,65288.45 67973.97,65279.98 67965.97,65268.60"/>
    </edge>
    <edge id="27146256.0" from="gneJ124" to="gneJ314" priority="12" type="highway.motorway_link" spreadType="center" shape="68299.56,65510.23 68269.35,65497.55 68258.42,65494.56 68241.59,65491.17 68232.72,65490.33">
        <lane id="27146256.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="40.75" shape="68272.57,65498.90 68269.35,65497.55 68258.42,65494.56 68241.59,65491.17 68232.87,65490.34"/>
    </edge>
    <edge id="27146256.70" from="gneJ314" to="297843378" priority="12" type="highway.motorway_link" spreadType="center" shape="68232.72,65490.33 68220.46,65489.16 68189.19,65488.84 68161.96,65491.73 68134.32,65499.03 68100.52,65514.07 68070.43,65533.27 68053.71,65547.71 68034.41,65575.18">
        <lane id="27146256.70_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="227.76" shape="68232.57,65490.32 68220.46,65489.16 68189.19,65488.84 68161.96,65491.73 68134.32,65499.03 68100.52,65514.07 68070.43,65533.27 68053.71,65547.71 68034.41,65575.18"/>
    </edge>
    <edge id="27146259.0.16" from="gneJ367" to="gneJ316" priority="12" type="highway.motorway_link" spreadType="center" shape="68071.50,65338.31 68054.43,65333.25 68044.40,65334.62 68034.58,65338.35 68027.36,65343.78">
        <lane id="27146259.0.16_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="8.33" length="36.77" shape="68061.25,65335.27 68054.43,65333.25 68044.40,65334.62 68034.58,65338.35 68027.36,65343.78"/>
    </edge>
    <edge id="27146259.50" from="gneJ316" to="2442968139" priority="12" type="highway.motorway_link" spreadType="center" shape="68027.36,65343.78 68025.75,65344.99 68019.89,65351.32 68014.30,65359.87 68011.99,65368.31 68014.09,65381.89 68025.09,65407.44 68035.41,65420.78 68047.26,65428.52 68056.36,65431.56 68065.06,65431.51 68071.23,65430.42 68080.50,65425.92 68090.26,65419.37 68102.40,65408.30">
        <lane id="27146259.50_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="8.33" length="165.23" shape="68027.36,65343.78 68025.75,65344.99 68019.89,65351.32 68014.30,65359.87 68011.99,65368.31 68014.09,65381.89 68025.09,65407.44 68035.41,65420.78 68047.26,65428.52 68056.36,65431.56 68065.06,65431.51 68071.23,65430.42 68080.50,65425.92 68090.26,65419.37 68102.40,65408.30"/>
    </edge>
    <edge id="27146260.0" from="2442968037" to="gneJ315" priority="12" type="highway.motorway_link" spreadType="center" shape="68091.75,65433.42 68092.81,65457.35 68098.67,65468.54 68105.12,65476.60 68113.91,65483.57 68122.32,65485.90 68135.01,65487.99 68149.36,65487.15 68163.37,65482.48 68176.46,65475.48 68182.94,65468.39 68188.07,65459.12 68188.16,65455.32">
        <lane id="27146260.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="147.55" shape="68091.75,65433.42 68092.81,65457.35 68098.67,65468.54 68105.12,65476.60 68113.91,65483.57 68122.32,65485.90 68135.01,65487.99 68149.36,65487.15 68163.37,65482.48 68176.46,65475.48 68182.94,65468.39 68188.07,65459.12 68188.16,65455.47"/>
    </edge>
    <edge id="27146260.147.0" from="gneJ315" to="gneJ366" priority="12" type="highway.motorway_link" spreadType="center" shape="68188.16,65455.32 68188.25,65451.11 68187.96,65441.54 68183.77,65428.99 68174.31,65414.20">
        <lane id="27146260.147.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="32.94" shape="68188.16,65455.17 68188.25,65451.11 68187.96,65441.54 68183.77,65428.99 68180.50,65423.87"/>
    </edge>
    <edge id="27600121.0.32.0" from="gneJ184" to="gneJ347" priority="12" type="highway.motorway_link" spreadType="center" shape="56082.37,56792.00 56077.79,56784.58 56073.13,56767.67 56069.85,56755.75 56064.61,56734.08 56052.99,56711.33 56038.38,56686.28 56036.72,56683.54">
        <lane id="27600121.0.32.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="118.67" shape="56082.37,56792.00 56077.79,56784.58 56073.13,56767.67 56069.85,56755.75 56064.61,56734.08 56052.99,56711.33 56038.38,56686.28 56036.72,56683.54"/>
    </edge>
    <edge id="27600121.0.32.118" from="gneJ347" to="gneJ180" priority="12" type="highway.motorway_link" spreadType="center" shape="56036.72,56683.54 56025.95,56665.77 55988.51,56625.07 55940.15,56589.86 55936.79,56581.70">
        <lane id="27600121.0.32.118_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="135.20" shape="56036.72,56683.54 56025.95,56665.77 55988.51,56625.07 55940.72,56590.27"/>
    </edge>
    <edge id="27600170.295.0.0" from="gneJ178" to="gneJ346" priority="12" type="highway.motorway_link" spreadType="center" shape="56212.78,56735.96 56205.71,56737.09 56152.95,56722.42 56139.09,56720.74 56125.86,56722.13 56115.19,56725.92 56107.33,56730.46 56104.93,56732.54">
        <lane id="27600170.295.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="100.82" shape="56201.10,56735.81 56152.95,56722.42 56139.09,56720.74 56125.86,56722.13 56115.19,56725.92 56107.33,56730.46 56104.93,56732.54"/>
    </edge>
    <edge id="27600170.295.0.112" from="gneJ346" to="gneJ183" priority="12" type="highway.motorway_link" spreadType="center" shape="56104.93,56732.54 56099.91,56736.89 56093.15,56745.27 56087.49,56757.77 56085.35,56770.86 56087.90,56785.46 56091.00,56796.31 56094.77,56801.67">
        <lane id="27600170.295.0.112_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="77.05" shape="56104.93,56732.54 56099.91,56736.89 56093.15,56745.27 56087.49,56757.77 56085.35,56770.86 56087.90,56785.46 56091.00,56796.31 56094.77,56801.67"/>
    </edge>
    <edge id="28070893.0" from="308231247" to="gneJ204" priority="12" type="highway.motorway_link" spreadType="center" shape="52151.87,49286.33 52001.82,49107.28 51998.33,49097.40">
        <lane id="28070893.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="232.99" shape="52151.87,49286.33 52002.22,49107.76"/>
    </edge>
    <edge id="28129993.16.0.0" from="gneJ9" to="gneJ358" priority="12" type="highway.motorway_link" spreadType="center" shape="46557.62,44702.48 46565.96,44696.90 46573.57,44680.26 46574.63,44660.60 46573.99,44659.20">
        <lane id="28129993.16.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="49.41" shape="46557.62,44702.48 46565.96,44696.90 46573.57,44680.26 46574.63,44660.60 46574.05,44659.34"/>
    </edge>
    <edge id="28129993.16.0.49" from="gneJ358" to="gneJ235" priority="12" type="highway.motorway_link" spreadType="center" shape="46573.99,44659.20 46564.17,44637.60 46546.62,44625.90 46542.83,44619.18">
        <lane id="28129993.16.0.49_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="44.45" shape="46573.93,44659.06 46564.17,44637.60 46546.81,44626.02"/>
    </edge>
    <edge id="28129995.0.63.0" from="gneJ230" to="gneJ357" priority="12" type="highway.motorway_link" spreadType="center" shape="46707.77,44700.24 46698.55,44701.13 46650.12,44685.80 46624.94,44688.31 46610.47,44691.88">
        <lane id="28129995.0.63.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="91.09" shape="46698.79,44701.11 46698.55,44701.13 46650.12,44685.80 46624.94,44688.31 46610.62,44691.84"/>
    </edge>
    <edge id="28129995.0.63.100" from="gneJ357" to="gneJ10" priority="12" type="highway.motorway_link" spreadType="center" shape="46610.47,44691.88 46595.03,44695.68 46567.83,44706.05">
        <lane id="28129995.0.63.100_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="44.86" shape="46610.32,44691.92 46595.03,44695.68 46567.83,44706.05"/>
    </edge>
    <edge id="282755056.0.0" from="553497178" to="gneJ342" priority="13" type="highway.motorway" spreadType="center" shape="61046.10,57154.15 60942.06,57118.03 60913.50,57111.22">
        <lane id="282755056.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="147.27" shape="61053.01,57158.29 60941.60,57119.62 60913.22,57112.85"/>
        <lane id="282755056.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="147.27" shape="61054.09,57155.18 60942.52,57116.44 60913.99,57109.64"/>
    </edge>
    <edge id="282755056.0.139" from="gneJ342" to="28923985" priority="13" type="highway.motorway" spreadType="center" shape="60913.50,57111.22 60846.36,57099.83 60825.93,57096.85 60786.67,57092.56 60741.96,57089.40 60702.43,57086.98 60659.11,57085.42 60609.91,57083.52 60568.25,57081.53 60494.86,57074.93 60441.97,57068.91 60389.12,57060.61 60345.45,57053.18 60307.22,57044.22 60269.01,57034.33 60210.45,57017.29 60166.89,57003.68">
        <lane id="282755056.0.139_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="755.43" shape="60913.12,57112.83 60846.10,57101.46 60825.72,57098.49 60786.52,57094.20 60741.85,57091.05 60702.35,57088.63 60659.05,57087.07 60609.84,57085.17 60568.14,57083.18 60494.69,57076.57 60441.75,57070.55 60388.85,57062.24 60345.12,57054.80 60306.82,57045.82 60268.57,57035.92 60209.97,57018.87 60167.82,57005.70"/>
        <lane id="282755056.0.139_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="755.43" shape="60913.67,57109.58 60846.62,57098.20 60826.14,57095.21 60786.82,57090.92 60742.07,57087.75 60702.51,57085.33 60659.17,57083.77 60609.98,57081.87 60568.36,57079.88 60495.03,57073.29 60442.19,57067.27 60389.39,57058.98 60345.78,57051.56 60307.62,57042.62 60269.45,57032.74 60210.93,57015.71 60168.81,57002.55"/>
    </edge>
    <edge id="28323355#0.0" from="185779496" to="gneJ352" priority="11" type="highway.motorway_link" spreadType="center" shape="54468.58,54498.13 54536.80,54469.91 54554.31,54453.82 54568.25,54436.23 54579.49,54410.03 54586.42,54384.48 54592.88,54364.82 54608.70,54343.52 54624.02,54312.83 54631.07,54288.57 54631.49,54284.39">
        <lane id="28323355#0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="285.88" shape="54468.58,54498.13 54536.80,54469.91 54554.31,54453.82 54568.25,54436.23 54579.49,54410.03 54586.42,54384.48 54592.88,54364.82 54608.70,54343.52 54624.02,54312.83 54631.07,54288.57 54631.48,54284.54"/>
    </edge>
    <edge id="28323355#0.286" from="gneJ352" to="787987523" priority="11" type="highway.motorway_link" spreadType="center" shape="54631.49,54284.39 54633.40,54265.14 54632.56,54214.98">
        <lane id="28323355#0.286_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="58.30" shape="54631.50,54284.24 54633.40,54265.14 54632.75,54226.04"/>
    </edge>
    <edge id="28323355#1.0" from="787987523" to="gneJ189" priority="12" type="highway.motorway_link" spreadType="center" shape="54632.56,54214.98 54596.99,54115.48 54599.09,54104.29">
        <lane id="28323355#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="104.34" shape="54631.97,54213.32 54596.99,54115.48 54597.07,54115.05"/>
    </edge>
    <edge id="28323356.0" from="787979816" to="gneJ349" priority="12" type="highway.motorway_link" spreadType="center" shape="54800.75,54654.85 54776.19,54625.63 54757.54,54604.67 54741.90,54595.47">
        <lane id="28323356.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="72.69" shape="54793.33,54646.02 54776.19,54625.63 54757.54,54604.67 54742.03,54595.55"/>
    </edge>
    <edge id="28323356.84" from="gneJ349" to="185710742" priority="12" type="highway.motorway_link" spreadType="center" shape="54741.90,54595.47 54720.40,54582.84 54695.52,54574.79 54664.69,54563.90 54640.49,54548.82 54626.63,54533.93 54600.87,54513.93 54578.73,54505.37 54555.96,54500.61 54527.63,54502.25 54426.88,54524.69">
        <lane id="28323356.84_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="343.70" shape="54741.77,54595.39 54720.40,54582.84 54695.52,54574.79 54664.69,54563.90 54640.49,54548.82 54626.63,54533.93 54600.87,54513.93 54578.73,54505.37 54555.96,54500.61 54527.63,54502.25 54426.88,54524.69"/>
    </edge>
    <edge id="28323363#1.0" from="2433743499" to="gneJ353" priority="13" type="highway.motorway" spreadType="center" shape="54559.52,53988.87 54542.21,53937.19 54482.82,53749.34 54475.57,53724.23 54470.50,53707.33 54450.76,53641.71 54422.03,53540.01 54396.41,53448.69 54365.41,53329.82 54331.42,53194.92 54299.52,53061.47 54281.32,52976.40 54232.86,52744.75 54191.12,52519.92">
        <lane id="28323363#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1514.35" shape="54557.48,53987.97 54540.64,53937.70 54481.24,53749.82 54473.99,53724.70 54468.92,53707.81 54449.18,53642.17 54420.44,53540.46 54394.82,53449.12 54363.81,53330.23 54329.82,53195.31 54297.91,53061.83 54279.71,52976.74 54231.24,52745.07 54189.50,52520.22"/>
        <lane id="28323363#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1514.35" shape="54560.61,53986.92 54543.78,53936.68 54484.40,53748.86 54477.15,53723.76 54472.08,53706.85 54452.34,53641.25 54423.62,53539.56 54398.00,53448.26 54367.01,53329.41 54333.02,53194.53 54301.13,53061.11 54282.93,52976.06 54234.48,52744.43 54192.74,52519.62"/>
    </edge>
    <edge id="28323363#1.1515" from="gneJ353" to="721619926" priority="13" type="highway.motorway" spreadType="center" shape="54191.12,52519.92 54184.27,52483.05 54147.60,52301.61 54120.55,52173.17 54095.78,52073.65 54059.74,51946.20 54028.49,51852.94 53997.48,51771.78 53977.33,51724.61">
        <lane id="28323363#1.1515_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="823.92" shape="54189.50,52520.22 54182.65,52483.36 54145.98,52301.94 54118.94,52173.54 54094.19,52074.07 54058.16,51946.69 54026.94,51853.50 53995.95,51772.40 53976.39,51726.62"/>
        <lane id="28323363#1.1515_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="823.92" shape="54192.74,52519.62 54185.89,52482.74 54149.22,52301.28 54122.16,52172.80 54097.37,52073.23 54061.32,51945.71 54030.04,51852.38 53999.01,51771.16 53979.43,51725.33"/>
    </edge>
    <edge id="28323483.0" from="185710725" to="gneJ350" priority="11" type="highway.motorway_link" spreadType="center" shape="54704.77,54446.44 54668.41,54463.07 54651.27,54476.14 54642.72,54493.24 54643.99,54517.44 54651.88,54535.71 54669.42,54547.70 54682.82,54549.67 54709.34,54545.43 54719.94,54535.27 54720.93,54533.79">
        <lane id="28323483.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="202.75" shape="54704.77,54446.44 54668.41,54463.07 54651.27,54476.14 54642.72,54493.24 54643.99,54517.44 54651.88,54535.71 54669.42,54547.70 54682.82,54549.67 54709.34,54545.43 54719.94,54535.27 54720.85,54533.91"/>
    </edge>
    <edge id="28323483.202" from="gneJ350" to="787979812" priority="11" type="highway.motorway_link" spreadType="center" shape="54720.93,54533.79 54730.19,54519.92 54734.53,54503.82 54732.96,54486.42">
        <lane id="28323483.202_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="38.32" shape="54721.01,54533.67 54730.19,54519.92 54734.53,54503.82 54734.07,54498.73"/>
    </edge>
    <edge id="28323646.219.0" from="gneJ170" to="gneJ343" priority="12" type="highway.motorway_link" spreadType="center" shape="59967.79,56919.65 59956.64,56919.42 59902.32,56900.46 59862.28,56894.19 59834.33,56893.84">
        <lane id="28323646.219.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="125.24" shape="59955.91,56919.16 59902.32,56900.46 59862.28,56894.19 59834.33,56893.84"/>
    </edge>
    <edge id="28323646.219.137.0" from="gneJ343" to="gneJ372" priority="12" type="highway.motorway_link" spreadType="center" shape="59834.33,56893.84 59791.54,56893.31 59736.16,56902.23 59718.86,56900.17">
        <lane id="28323646.219.137.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="116.31" shape="59834.33,56893.84 59791.54,56893.31 59736.16,56902.23 59718.86,56900.17"/>
    </edge>
    <edge id="28323648.0.0.16" from="gneJ371" to="gneJ344" priority="12" type="highway.motorway_link" spreadType="center" shape="59710.81,56894.61 59729.79,56895.41 59750.41,56888.26 59763.58,56874.54 59771.26,56849.77 59767.82,56829.92">
        <lane id="28323648.0.0.16_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="105.77" shape="59710.81,56894.61 59729.79,56895.41 59750.41,56888.26 59763.58,56874.54 59771.26,56849.77 59767.85,56830.07"/>
    </edge>
    <edge id="28323648.0.122" from="gneJ344" to="gneJ171" priority="12" type="highway.motorway_link" spreadType="center" shape="59767.82,56829.92 59765.80,56818.31 59742.19,56782.29 59736.99,56772.50">
        <lane id="28323648.0.122_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="52.64" shape="59767.79,56829.77 59765.80,56818.31 59743.32,56784.01"/>
    </edge>
    <edge id="28809717.0" from="28926618" to="gneJ160" priority="13" type="highway.motorway" spreadType="center" shape="61666.36,59007.05 61662.50,58972.39 61654.40,58898.45 61648.26,58850.60 61642.95,58805.44 61633.32,58737.95 61600.07,58614.17">
        <lane id="28809717.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="380.42" shape="61664.55,59005.74 61660.86,58972.57 61652.76,58898.64 61646.62,58850.80 61641.31,58805.65 61631.70,58738.28 61602.99,58631.39"/>
        <lane id="28809717.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="380.42" shape="61667.83,59005.38 61664.14,58972.21 61656.04,58898.26 61649.90,58850.40 61644.59,58805.23 61634.94,58737.62 61606.18,58630.54"/>
    </edge>
    <edge id="28809717.374.0" from="gneJ160" to="gneJ339" priority="13" type="highway.motorway" spreadType="center" shape="61600.07,58614.17 61595.97,58600.70 61570.41,58531.97 61559.56,58499.00 61536.46,58428.91">
        <lane id="28809717.374.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="200.68" shape="61598.30,58619.69 61592.84,58601.76 61567.30,58533.06 61556.43,58500.03 61533.33,58429.94"/>
        <lane id="28809717.374.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="200.68" shape="61601.46,58618.73 61595.97,58600.70 61570.41,58531.97 61559.56,58499.00 61536.46,58428.91"/>
        <lane id="28809717.374.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="200.68" shape="61604.61,58617.77 61599.10,58599.64 61573.52,58530.88 61562.69,58497.97 61539.59,58427.88"/>
    </edge>
    <edge id="28809717.374.195" from="gneJ339" to="gneJ162" priority="13" type="highway.motorway" spreadType="center" shape="61536.46,58428.91 61530.32,58410.29 61510.49,58339.75 61492.64,58263.56 61480.92,58191.93 61473.40,58123.96 61465.13,58030.61">
        <lane id="28809717.374.195_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="404.32" shape="61533.33,58429.94 61527.16,58411.25 61507.29,58340.57 61489.40,58264.20 61477.65,58192.38 61470.12,58124.29 61461.98,58032.40"/>
        <lane id="28809717.374.195_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="404.32" shape="61536.46,58428.91 61530.32,58410.29 61510.49,58339.75 61492.64,58263.56 61480.92,58191.93 61473.40,58123.96 61465.26,58032.10"/>
        <lane id="28809717.374.195_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="404.32" shape="61539.59,58427.88 61533.48,58409.33 61513.69,58338.93 61495.88,58262.92 61484.19,58191.48 61476.68,58123.63 61468.55,58031.81"/>
    </edge>
    <edge id="28809717.975" from="gneJ162" to="28923951" priority="13" type="highway.motorway" spreadType="center" shape="61465.13,58030.61 61464.07,58018.66 61462.10,57991.70 61458.91,57916.08">
        <lane id="28809717.975_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="126.21" shape="61460.07,58029.55 61459.14,58019.06 61457.16,57991.98 61453.42,57903.31"/>
        <lane id="28809717.975_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="126.21" shape="61463.35,58029.26 61462.43,58018.79 61460.45,57991.79 61456.71,57903.17"/>
        <lane id="28809717.975_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="126.21" shape="61466.64,58028.97 61465.71,58018.53 61463.75,57991.61 61460.01,57903.03"/>
        <lane id="28809717.975_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="126.21" shape="61469.93,58028.68 61469.00,58018.26 61467.04,57991.42 61463.31,57902.89"/>
    </edge>
    <edge id="28809776#1" from="28926617" to="28926618" priority="13" type="highway.motorway" spreadType="center" shape="61702.60,59316.23 61701.86,59310.80 61666.36,59007.05">
        <lane id="28809776#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="311.39" shape="61699.55,59318.26 61698.59,59311.21 61663.26,59008.92"/>
        <lane id="28809776#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="311.39" shape="61702.82,59317.81 61701.86,59310.80 61666.53,59008.54"/>
        <lane id="28809776#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="311.39" shape="61706.09,59317.37 61705.13,59310.39 61669.81,59008.16"/>
    </edge>
    <edge id="28809881.0" from="28926611" to="gneJ271" priority="12" type="highway.motorway_link" spreadType="center" shape="61881.63,59780.75 61875.24,59778.94 61866.03,59772.38 61858.18,59765.35 61851.32,59760.48">
        <lane id="28809881.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="28.67" shape="61875.17,59778.89 61866.03,59772.38 61858.18,59765.35 61852.54,59761.35"/>
    </edge>
    <edge id="28809881.36" from="gneJ271" to="316746224" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="28809881.36_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="112.12" shape="61849.14,59760.96 61757.69,59696.11"/>
        <lane id="28809881.36_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="112.12" shape="61851.05,59758.27 61759.59,59693.41"/>
    </edge>
    <edge id="303161857#0.0" from="28926579" to="gneJ326" priority="13" type="highway.motorway" spreadType="center">
        <lane id="303161857#0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="89.45" shape="62346.87,60004.29 62265.51,59967.11"/>
        <lane id="303161857#0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="89.45" shape="62348.24,60001.29 62266.88,59964.11"/>
        <lane id="303161857#0.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="89.45" shape="62349.61,59998.29 62268.26,59961.11"/>
        <lane id="303161857#0.0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="89.45" shape="62350.98,59995.29 62269.63,59958.11"/>
    </edge>
    <edge id="303161857#0.60" from="gneJ326" to="28926611" priority="13" type="highway.motorway" spreadType="center" shape="62266.21,59961.99 62108.73,59892.79 62023.74,59857.43 61960.94,59827.34 61881.63,59780.75">
        <lane id="303161857#0.60_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="423.60" shape="62263.51,59964.41 62107.43,59895.82 62022.39,59860.44 61959.39,59830.26 61880.47,59783.89"/>
        <lane id="303161857#0.60_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="423.60" shape="62264.84,59961.39 62108.73,59892.79 62023.74,59857.43 61960.94,59827.34 61882.14,59781.05"/>
        <lane id="303161857#0.60_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="423.60" shape="62266.17,59958.37 62110.03,59889.76 62025.09,59854.42 61962.49,59824.42 61883.81,59778.20"/>
    </edge>
    <edge id="303161857#1" from="28926611" to="28926614" priority="13" type="highway.motorway" spreadType="center" shape="61881.63,59780.75 61879.00,59773.82 61839.79,59733.98 61800.07,59682.64 61779.56,59649.38 61763.29,59618.79">
        <lane id="303161857#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="195.91" shape="61877.99,59775.81 61877.58,59774.73 61838.55,59735.07 61798.71,59683.58 61778.13,59650.20 61761.89,59619.67"/>
        <lane id="303161857#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="195.91" shape="61881.08,59774.64 61880.42,59772.91 61841.03,59732.89 61801.43,59681.70 61780.99,59648.56 61764.80,59618.12"/>
    </edge>
    <edge id="304662733.13" from="gneJ334" to="gneJ322" priority="12" type="highway.motorway_link" spreadType="center" shape="62773.57,60338.58 62761.66,60332.90 62741.64,60331.61 62714.28,60329.20 62692.97,60330.93 62675.00,60336.11 62655.05,60343.73 62628.47,60352.77 62607.16,60355.64 62580.72,60355.41 62565.22,60353.84 62549.34,60348.47 62533.31,60339.20 62488.43,60314.49 62477.57,60309.92 62469.08,60308.33 62453.45,60306.16 62441.89,60307.04">
        <lane id="304662733.13_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="336.03" shape="62762.70,60333.40 62761.66,60332.90 62741.64,60331.61 62714.28,60329.20 62692.97,60330.93 62675.00,60336.11 62655.05,60343.73 62628.47,60352.77 62607.16,60355.64 62580.72,60355.41 62565.22,60353.84 62549.34,60348.47 62533.31,60339.20 62488.43,60314.49 62477.57,60309.92 62469.08,60308.33 62453.45,60306.16 62441.89,60307.04"/>
    </edge>
    <edge id="304662733.351" from="gneJ322" to="30037973" priority="12" type="highway.motorway_link" spreadType="center" shape="62441.89,60307.04 62433.01,60307.72 62408.30,60311.36 62384.72,60322.62 62365.75,60333.45 62339.86,60355.69 62293.34,60389.09">
        <lane id="304662733.351_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="173.26" shape="62441.89,60307.04 62433.01,60307.72 62408.30,60311.36 62384.72,60322.62 62365.75,60333.45 62339.86,60355.69 62293.34,60389.09"/>
    </edge>
    <edge id="315895700" from="265395321" to="13829363" priority="12" type="highway.motorway_link" spreadType="center" shape="72779.08,68248.78 72749.97,68211.23 72722.22,68184.61 72658.18,68140.78 72545.18,68073.12 72541.21,68065.29">
        <lane id="315895700_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="294.34" shape="72779.08,68248.78 72749.97,68211.23 72722.22,68184.61 72658.18,68140.78 72545.99,68073.60"/>
    </edge>
    <edge id="315895702.0.0" from="258621733" to="gneJ313" priority="12" type="highway.motorway_link" spreadType="center" shape="70725.94,67401.96 70712.20,67390.73 70707.27,67387.43">
        <lane id="315895702.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="23.53" shape="70725.94,67401.96 70712.20,67390.73 70707.39,67387.51"/>
    </edge>
    <edge id="315895702.0.23" from="gneJ313" to="gneJ121" priority="12" type="highway.motorway_link" spreadType="center" shape="70707.27,67387.43 70697.72,67381.05 70668.09,67369.07 70563.27,67354.28 70558.61,67348.83">
        <lane id="315895702.0.23_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="148.30" shape="70707.15,67387.35 70697.72,67381.05 70668.09,67369.07 70564.12,67354.40"/>
    </edge>
    <edge id="34167770.0" from="391936324" to="gneJ309" priority="12" type="highway.motorway_link" spreadType="center" shape="78458.28,70908.52 78496.53,70881.44 78518.59,70862.48 78548.39,70828.52 78562.26,70807.27 78574.08,70783.17 78581.50,70755.92 78581.82,70730.63 78576.81,70701.47 78569.22,70672.02 78562.08,70654.65">
        <lane id="34167770.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="305.67" shape="78458.28,70908.52 78496.53,70881.44 78518.59,70862.48 78548.39,70828.52 78562.26,70807.27 78574.08,70783.17 78581.50,70755.92 78581.82,70730.63 78576.81,70701.47 78569.22,70672.02 78562.08,70654.65"/>
    </edge>
    <edge id="34167770.305" from="gneJ309" to="2450600835" priority="12" type="highway.motorway_link" spreadType="center" shape="78562.08,70654.65 78558.73,70646.49 78542.41,70618.02 78521.82,70591.33 78497.83,70563.51 78491.00,70552.53">
        <lane id="34167770.305_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="111.94" shape="78562.08,70654.65 78558.73,70646.49 78542.41,70618.02 78521.82,70591.33 78497.92,70563.62"/>
    </edge>
    <edge id="34853034.1305" from="gneJ56" to="gneJ58" priority="13" type="highway.motorway" spreadType="center" shape="96035.97,85376.01 95993.51,85332.78 95956.38,85294.69 95926.66,85262.37 95885.66,85217.90 95856.54,85185.19">
        <lane id="34853034.1305_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="258.39" shape="96030.81,85377.82 95989.97,85336.24 95952.79,85298.09 95923.02,85265.72 95881.99,85221.22 95853.68,85189.42"/>
        <lane id="34853034.1305_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="258.39" shape="96033.16,85375.51 95992.33,85333.93 95955.18,85295.82 95925.45,85263.49 95884.44,85219.01 95856.14,85187.22"/>
        <lane id="34853034.1305_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="258.39" shape="96035.52,85373.19 95994.69,85331.63 95957.58,85293.56 95927.87,85261.25 95886.88,85216.79 95858.61,85185.03"/>
        <lane id="34853034.1305_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="258.39" shape="96037.87,85370.88 95997.05,85329.32 95959.97,85291.29 95930.30,85259.02 95889.33,85214.58 95861.07,85182.84"/>
    </edge>
    <edge id="34853034.74.0" from="gneJ50" to="gneJ293" priority="13" type="highway.motorway" spreadType="center" shape="96886.07,86244.95 96876.26,86228.16 96867.87,86215.55 96855.16,86196.86 96840.40,86176.99 96813.25,86143.83 96787.83,86117.26 96754.57,86085.93 96726.03,86061.26 96698.67,86039.72 96577.55,85953.15 96506.42,85896.26 96465.80,85855.82 96444.17,85829.81 96427.92,85809.25">
        <lane id="34853034.74.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="637.08" shape="96883.27,86246.70 96873.46,86229.91 96865.13,86217.39 96852.47,86198.77 96837.80,86179.02 96810.78,86146.02 96785.50,86119.60 96752.36,86088.38 96723.93,86063.81 96696.69,86042.36 96575.56,85955.78 96504.22,85898.73 96463.36,85858.05 96441.61,85831.89 96425.42,85811.41"/>
        <lane id="34853034.74.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="637.08" shape="96886.12,86245.04 96876.26,86228.16 96867.87,86215.55 96855.16,86196.86 96840.40,86176.99 96813.25,86143.83 96787.83,86117.26 96754.57,86085.93 96726.03,86061.26 96698.67,86039.72 96577.55,85953.15 96506.42,85896.26 96465.80,85855.82 96444.17,85829.81 96428.01,85809.37"/>
        <lane id="34853034.74.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="637.08" shape="96888.97,86243.37 96879.06,86226.41 96870.61,86213.71 96857.85,86194.95 96843.00,86174.96 96815.72,86141.64 96790.16,86114.92 96756.78,86083.48 96728.13,86058.71 96700.65,86037.08 96579.54,85950.52 96508.62,85893.79 96468.24,85853.59 96446.73,85827.73 96430.60,85807.32"/>
    </edge>
    <edge id="34853034.74.637" from="gneJ293" to="gneJ56" priority="13" type="highway.motorway" spreadType="center" shape="96427.92,85809.25 96418.08,85796.79 96402.75,85774.33 96357.50,85706.15 96299.59,85622.47 96280.05,85596.25 96258.80,85571.88 96236.76,85549.85 96207.63,85522.00 96184.37,85501.35 96151.26,85473.86 96104.28,85434.83 96065.07,85400.67 96047.80,85384.50 96037.90,85375.28">
        <lane id="34853034.74.637_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="590.26" shape="96425.24,85811.18 96415.42,85798.75 96400.01,85776.17 96354.77,85708.00 96296.91,85624.40 96277.48,85598.32 96256.39,85574.13 96234.45,85552.21 96205.39,85524.43 96182.22,85503.85 96149.15,85476.40 96102.14,85437.34 96062.86,85403.12 96045.55,85386.91 96033.57,85375.76"/>
        <lane id="34853034.74.637_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="590.26" shape="96427.83,85809.13 96418.08,85796.79 96402.75,85774.33 96357.50,85706.15 96299.59,85622.47 96280.05,85596.25 96258.80,85571.88 96236.76,85549.85 96207.63,85522.00 96184.37,85501.35 96151.26,85473.86 96104.28,85434.83 96065.07,85400.67 96047.80,85384.50 96035.82,85373.34"/>
        <lane id="34853034.74.637_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="590.26" shape="96430.42,85807.09 96420.74,85794.83 96405.49,85772.49 96360.23,85704.30 96302.27,85620.54 96282.62,85594.18 96261.21,85569.63 96239.07,85547.49 96209.87,85519.57 96186.52,85498.85 96153.37,85471.32 96106.42,85432.32 96067.28,85398.22 96050.05,85382.09 96038.07,85370.93"/>
    </edge>
    <edge id="34919801.0" from="409724018" to="gneJ263" priority="12" type="highway.motorway_link" spreadType="center" shape="105199.38,91065.07 105173.12,91064.44 105132.31,91061.67 105090.54,91054.63">
        <lane id="34919801.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="109.39" shape="105199.38,91065.07 105173.12,91064.44 105132.31,91061.67 105090.68,91054.65"/>
    </edge>
    <edge id="34919801.124" from="gneJ263" to="409724052" priority="12" type="highway.motorway_link" spreadType="center" shape="105090.54,91054.63 104991.44,91035.70 104932.37,91024.02 104897.00,91018.67">
        <lane id="34919801.124_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="168.90" shape="105090.40,91054.60 104991.44,91035.70 104932.37,91024.02 104924.53,91022.83"/>
    </edge>
    <edge id="34919803" from="2463730099" to="409724052" priority="12" type="highway.motorway_link" spreadType="center" shape="104856.58,91070.94 104861.20,91082.24 104863.86,91088.39 104868.30,91098.32 104874.54,91108.74 104881.47,91115.72 104888.76,91121.72 104896.71,91125.69 104903.47,91127.73 104913.75,91129.40 104919.87,91128.84 104928.11,91128.12 104941.83,91123.79 104949.73,91117.45 104956.73,91110.14 104960.82,91103.21 104964.61,91095.15 104967.75,91082.60 104967.09,91071.60 104965.88,91063.62 104962.75,91055.11 104959.21,91048.96 104952.61,91041.08 104944.48,91035.00 104934.29,91029.60 104919.84,91025.27 104897.00,91018.67">
        <lane id="34919803_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="246.77" shape="104856.58,91070.94 104861.20,91082.24 104863.86,91088.39 104868.30,91098.32 104874.54,91108.74 104881.47,91115.72 104888.76,91121.72 104896.71,91125.69 104903.47,91127.73 104913.75,91129.40 104919.87,91128.84 104928.11,91128.12 104941.83,91123.79 104949.73,91117.45 104956.73,91110.14 104960.82,91103.21 104964.61,91095.15 104967.75,91082.60 104967.09,91071.60 104965.88,91063.62 104962.75,91055.11 104959.21,91048.96 104952.61,91041.08 104944.48,91035.00 104934.29,91029.60 104921.80,91025.86"/>
    </edge>
    <edge id="41278399" from="2452567914" to="406517244" priority="12" type="highway.motorway_link" spreadType="center" shape="94072.73,83216.15 94066.06,83204.01 94061.33,83198.75 94048.82,83180.32 94035.11,83164.09 94017.31,83151.96 93999.90,83143.36 93979.58,83139.58 93963.08,83140.61 93948.47,83144.21 93933.02,83151.57 93904.45,83166.73">
        <lane id="41278399_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="207.11" shape="94072.73,83216.15 94066.06,83204.01 94061.33,83198.75 94048.82,83180.32 94035.11,83164.09 94017.31,83151.96 93999.90,83143.36 93979.58,83139.58 93963.08,83140.61 93948.47,83144.21 93933.02,83151.57 93904.45,83166.73"/>
    </edge>
    <edge id="41278400.0" from="504667728" to="gneJ296" priority="12" type="highway.motorway_link" spreadType="center" shape="91742.96,81587.02 91697.34,81562.77 91685.74,81556.65 91672.49,81550.97 91659.16,81548.07 91639.20,81547.60 91630.49,81548.90">
        <lane id="41278400.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="88.32" shape="91713.57,81571.40 91697.34,81562.77 91685.74,81556.65 91672.49,81550.97 91659.16,81548.07 91639.20,81547.60 91630.49,81548.90"/>
    </edge>
    <edge id="41278400.121" from="gneJ296" to="2451789443" priority="12" type="highway.motorway_link" spreadType="center" shape="91630.49,81548.90 91622.93,81550.03 91606.35,81555.48 91590.41,81564.24 91577.22,81574.92 91565.16,81588.44 91560.02,81597.46 91552.46,81609.68">
        <lane id="41278400.121_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="103.13" shape="91630.49,81548.90 91622.93,81550.03 91606.35,81555.48 91590.41,81564.24 91577.22,81574.92 91565.16,81588.44 91560.02,81597.46 91552.46,81609.68"/>
    </edge>
    <edge id="41278401" from="2451790311" to="528114537" priority="12" type="highway.motorway_link" spreadType="center" shape="85723.62,75143.11 85706.48,75142.01 85688.12,75142.53 85674.67,75144.57 85659.06,75149.15 85642.13,75158.81 85625.39,75171.31 85607.78,75190.81 85597.25,75209.30 85590.27,75227.19 85587.31,75243.27 85589.15,75265.31 85595.75,75284.27">
        <lane id="41278401_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="231.10" shape="85723.62,75143.11 85706.48,75142.01 85688.12,75142.53 85674.67,75144.57 85659.06,75149.15 85642.13,75158.81 85625.39,75171.31 85607.78,75190.81 85597.25,75209.30 85590.27,75227.19 85587.31,75243.27 85589.15,75265.31 85595.75,75284.27"/>
    </edge>
    <edge id="41473809.0" from="2450600561" to="gneJ307" priority="12" type="highway.motorway_link" spreadType="center" shape="80400.57,71838.02 80379.56,71832.31 80354.30,71817.42 80339.15,71810.76 80317.06,71804.29 80294.79,71800.99 80273.61,71801.45 80265.72,71802.93">
        <lane id="41473809.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="124.48" shape="80383.43,71833.36 80379.56,71832.31 80354.30,71817.42 80339.15,71810.76 80317.06,71804.29 80294.79,71800.99 80273.61,71801.45 80265.87,71802.90"/>
    </edge>
    <edge id="41473809.142" from="gneJ307" to="2450632584" priority="12" type="highway.motorway_link" spreadType="center" shape="80265.72,71802.93 80255.66,71804.81 80236.00,71810.70 80218.66,71818.51 80202.45,71828.22 80188.23,71839.04 80172.70,71854.76 80158.45,71871.54 80146.14,71885.79 80131.72,71899.52 80114.49,71913.19 80106.19,71922.51">
        <lane id="41473809.142_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="203.72" shape="80265.57,71802.96 80255.66,71804.81 80236.00,71810.70 80218.66,71818.51 80202.45,71828.22 80188.23,71839.04 80172.70,71854.76 80158.45,71871.54 80146.14,71885.79 80131.72,71899.52 80114.49,71913.19 80106.19,71922.51"/>
    </edge>
    <edge id="41473810.13" from="gneJ151" to="gneJ324" priority="12" type="highway.motorway_link" spreadType="center" shape="62488.35,60088.08 62471.67,60088.14 62448.64,60089.00 62431.65,60097.43 62422.27,60107.26 62413.49,60119.24 62407.82,60134.20 62407.79,60160.45 62411.73,60182.89 62422.58,60202.08 62430.96,60207.19">
        <lane id="41473810.13_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="171.87" shape="62476.20,60088.12 62471.67,60088.14 62448.64,60089.00 62431.65,60097.43 62422.27,60107.26 62413.49,60119.24 62407.82,60134.20 62407.79,60160.45 62411.73,60182.89 62422.58,60202.08 62430.96,60207.19"/>
    </edge>
    <edge id="41473810.184" from="gneJ324" to="507394612" priority="12" type="highway.motorway_link" spreadType="center" shape="62430.96,60207.19 62442.37,60214.14 62461.73,60214.93 62479.11,60211.09 62504.46,60199.82">
        <lane id="41473810.184_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="78.28" shape="62430.96,60207.19 62442.37,60214.14 62461.73,60214.93 62479.11,60211.09 62504.46,60199.82"/>
    </edge>
    <edge id="42319007" from="1449548071" to="2451789953" priority="12" type="highway.motorway_link" spreadType="center" shape="85572.43,75217.22 85561.27,75180.34 85544.99,75137.12 85505.98,75073.14 85457.05,75015.49 85412.53,74977.73 85383.15,74956.45 85330.41,74926.33 85321.36,74912.97">
        <lane id="42319007_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="394.32" shape="85572.43,75217.22 85561.27,75180.34 85544.99,75137.12 85505.98,75073.14 85457.05,75015.49 85412.53,74977.73 85383.15,74956.45 85330.41,74926.33 85328.36,74923.30"/>
    </edge>
    <edge id="42319008" from="528114503" to="2451789804" priority="12" type="highway.motorway_link" spreadType="center" shape="85559.04,75096.49 85567.20,75124.56 85572.39,75134.28 85582.20,75147.86 85591.67,75154.85 85600.75,75158.81 85611.09,75159.04 85620.30,75158.09 85629.30,75154.54 85636.76,75147.69 85642.10,75139.61 85644.86,75132.66 85645.99,75124.01 85645.06,75113.22 85640.80,75103.98 85630.24,75091.05 85612.02,75077.35 85606.23,75072.94 85580.74,75053.60">
        <lane id="42319008_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="213.68" shape="85559.04,75096.49 85567.20,75124.56 85572.39,75134.28 85582.20,75147.86 85591.67,75154.85 85600.75,75158.81 85611.09,75159.04 85620.30,75158.09 85629.30,75154.54 85636.76,75147.69 85642.10,75139.61 85644.86,75132.66 85645.99,75124.01 85645.06,75113.22 85640.80,75103.98 85630.24,75091.05 85612.02,75077.35 85606.23,75072.94 85604.69,75071.77"/>
    </edge>
    <edge id="43734919#1.0" from="721620146" to="gneJ178" priority="13" type="highway.motorway" spreadType="center" shape="56512.86,56843.50 56399.52,56809.07 56331.89,56783.50 56240.37,56748.72 56225.38,56742.09 56212.78,56735.96">
        <lane id="43734919#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="320.35" shape="56510.54,56846.24 56398.46,56812.20 56330.72,56786.59 56239.12,56751.77 56223.99,56745.08 56208.90,56737.74"/>
        <lane id="43734919#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="320.35" shape="56511.50,56843.09 56399.52,56809.07 56331.89,56783.50 56240.37,56748.72 56225.38,56742.09 56210.35,56734.78"/>
        <lane id="43734919#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="320.35" shape="56512.46,56839.93 56400.58,56805.94 56333.06,56780.41 56241.62,56745.67 56226.77,56739.10 56211.79,56731.81"/>
    </edge>
    <edge id="43734919#1.292" from="gneJ178" to="gneJ180" priority="13" type="highway.motorway" spreadType="center" shape="56212.78,56735.96 56189.20,56724.50 56136.22,56698.31 56109.50,56684.19 56069.88,56663.27 55990.17,56616.31 55936.79,56581.70">
        <lane id="43734919#1.292_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="295.89" shape="56201.65,56732.39 56188.47,56725.98 56135.47,56699.78 56108.73,56685.65 56069.08,56664.71 55989.30,56617.71 55943.46,56587.99"/>
        <lane id="43734919#1.292_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="295.89" shape="56203.10,56729.42 56189.93,56723.02 56136.97,56696.84 56110.27,56682.73 56070.68,56661.83 55991.04,56614.91 55945.25,56585.22"/>
    </edge>
    <edge id="43734919#1.608" from="gneJ180" to="2433743491" priority="13" type="highway.motorway" spreadType="center" shape="55936.79,56581.70 55926.51,56575.04 55859.59,56527.67 55784.81,56468.54 55740.97,56431.49 55670.38,56365.99 55621.43,56315.97">
        <lane id="43734919#1.608_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="414.55" shape="55937.32,56585.98 55924.66,56577.77 55857.61,56530.31 55782.72,56471.10 55738.78,56433.96 55668.08,56368.35 55620.10,56319.33"/>
        <lane id="43734919#1.608_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="414.55" shape="55939.11,56583.21 55926.51,56575.04 55859.59,56527.67 55784.81,56468.54 55740.97,56431.49 55670.38,56365.99 55622.46,56317.02"/>
        <lane id="43734919#1.608_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="414.55" shape="55940.91,56580.44 55928.36,56572.31 55861.57,56525.03 55786.90,56465.98 55743.16,56429.02 55672.68,56363.63 55624.82,56314.72"/>
    </edge>
    <edge id="43734938#1.0.0" from="2433743491" to="gneJ348" priority="13" type="highway.motorway" spreadType="center" shape="55621.43,56315.97 55559.17,56248.06 55504.38,56181.78 55468.14,56134.75 55434.49,56086.71 55401.84,56039.37 55358.67,55968.47 55297.11,55858.25 55284.64,55831.04">
        <lane id="43734938#1.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="591.37" shape="55619.22,56316.00 55557.93,56249.14 55503.09,56182.81 55466.81,56135.73 55433.14,56087.65 55400.46,56040.27 55357.24,55969.30 55295.64,55859.00 55283.14,55831.73"/>
        <lane id="43734938#1.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="591.37" shape="55621.65,56313.77 55560.41,56246.98 55505.67,56180.75 55469.47,56133.77 55435.84,56085.77 55403.22,56038.47 55360.10,55967.64 55298.58,55857.50 55286.14,55830.35"/>
    </edge>
    <edge id="43734938#1.0.592" from="gneJ348" to="gneJ274" priority="13" type="highway.motorway" spreadType="center" shape="55284.64,55831.04 55264.42,55786.90 55246.41,55747.58 55210.75,55659.81 55155.00,55507.97 55110.38,55386.41 55107.81,55379.30">
        <lane id="43734938#1.0.592_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="485.20" shape="55283.14,55831.73 55262.92,55787.59 55244.89,55748.23 55209.21,55660.41 55153.45,55508.54 55108.83,55386.98 55106.31,55380.00"/>
        <lane id="43734938#1.0.592_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="485.20" shape="55286.14,55830.35 55265.92,55786.21 55247.93,55746.93 55212.29,55659.21 55156.55,55507.40 55111.93,55385.84 55109.41,55378.87"/>
    </edge>
    <edge id="43734938#1.1110" from="gneJ274" to="787979824" priority="13" type="highway.motorway" spreadType="center" shape="55107.81,55379.30 55062.47,55259.95 55026.81,55170.80 54952.72,54991.60 54899.85,54872.82">
        <lane id="43734938#1.1110_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="545.99" shape="55106.22,55379.75 55060.93,55260.55 55025.28,55171.42 54951.20,54992.25 54898.95,54874.85"/>
        <lane id="43734938#1.1110_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="545.99" shape="55109.30,55378.58 55064.01,55259.35 55028.34,55170.18 54954.24,54990.95 54901.96,54873.51"/>
    </edge>
    <edge id="43734938#2.0" from="787979824" to="gneJ187" priority="13" type="highway.motorway" spreadType="center">
        <lane id="43734938#2.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="70.63" shape="54896.23,54872.72 54869.00,54807.56"/>
        <lane id="43734938#2.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="70.63" shape="54899.28,54871.45 54872.04,54806.29"/>
        <lane id="43734938#2.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="70.63" shape="54902.32,54870.18 54875.09,54805.01"/>
    </edge>
    <edge id="43734938#2.69" from="gneJ187" to="gneJ189" priority="13" type="highway.motorway" spreadType="center" shape="54873.20,54809.06 54834.26,54715.92 54788.91,54608.42 54738.91,54483.22 54714.18,54421.14 54658.09,54268.39 54618.67,54161.76 54599.09,54104.29">
        <lane id="43734938#2.69_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="736.56" shape="54868.09,54801.10 54832.74,54716.56 54787.38,54609.05 54737.38,54483.83 54712.64,54421.73 54656.54,54268.96 54617.12,54162.31 54600.92,54114.77"/>
        <lane id="43734938#2.69_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="736.56" shape="54871.13,54799.83 54835.78,54715.28 54790.44,54607.79 54740.44,54482.61 54715.72,54420.55 54659.64,54267.82 54620.22,54161.21 54604.04,54113.71"/>
    </edge>
    <edge id="43734938#2.817" from="gneJ189" to="2433743499" priority="13" type="highway.motorway" spreadType="center" shape="54599.09,54104.29 54586.23,54068.60 54559.52,53988.87">
        <lane id="43734938#2.817_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="124.20" shape="54597.23,54108.87 54583.11,54069.68 54556.87,53991.34"/>
        <lane id="43734938#2.817_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="124.20" shape="54600.34,54107.75 54586.23,54068.60 54560.00,53990.29"/>
        <lane id="43734938#2.817_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="124.20" shape="54603.44,54106.63 54589.35,54067.52 54563.13,53989.24"/>
    </edge>
    <edge id="43734945#1.0" from="2433743304" to="gneJ345" priority="13" type="highway.motorway" spreadType="center" shape="59461.46,56569.52 59414.61,56543.93 59349.17,56516.77 59301.06,56499.33 59259.27,56486.77 59204.49,56472.42 59164.72,56465.91 59131.59,56461.28 59102.66,56458.42 59069.73,56455.44 59040.99,56455.35 59012.49,56455.04 58983.03,56455.40 58951.08,56458.18 58893.52,56465.20 58827.29,56477.46 58767.54,56493.78 58715.15,56510.73 58536.47,56571.46 58268.87,56652.56 58101.40,56699.99 58007.88,56724.61 57871.16,56759.83 57721.22,56795.46 57672.75,56806.55">
        <lane id="43734945#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1855.34" shape="59459.39,56570.27 59413.90,56545.42 59348.57,56518.31 59300.54,56500.90 59258.82,56488.36 59204.15,56474.04 59164.47,56467.54 59131.39,56462.92 59102.50,56460.06 59069.65,56457.09 59040.98,56457.00 59012.49,56456.69 58983.11,56457.05 58951.25,56459.82 58893.77,56466.83 58827.66,56479.07 58768.01,56495.36 58715.67,56512.30 58536.97,56573.03 58269.33,56654.14 58101.83,56701.58 58008.30,56726.21 57871.56,56761.43 57721.59,56797.07 57673.12,56808.16"/>
        <lane id="43734945#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1855.34" shape="59460.97,56567.37 59415.32,56542.44 59349.77,56515.23 59301.58,56497.76 59259.72,56485.18 59204.83,56470.80 59164.97,56464.28 59131.79,56459.64 59102.82,56456.78 59069.81,56453.79 59041.00,56453.70 59012.49,56453.39 58982.95,56453.75 58950.91,56456.54 58893.27,56463.57 58826.92,56475.85 58767.07,56492.20 58714.63,56509.16 58535.97,56569.89 58268.41,56650.98 58100.97,56698.40 58007.46,56723.01 57870.76,56758.23 57720.85,56793.85 57672.38,56804.94"/>
    </edge>
    <edge id="43734945#1.1856" from="gneJ345" to="721620146" priority="13" type="highway.motorway" spreadType="center" shape="57672.75,56806.55 57584.32,56826.78 57542.25,56835.71 57335.53,56876.86 57243.69,56890.76 57157.80,56900.21 57093.14,56904.56 57029.25,56906.71 56907.04,56904.07 56834.23,56899.04 56792.25,56895.08 56735.13,56887.96 56705.08,56883.20 56673.94,56878.75 56592.27,56862.30 56528.09,56847.22 56512.86,56843.50">
        <lane id="43734945#1.1856_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1172.85" shape="57673.12,56808.16 57584.68,56828.39 57542.58,56837.33 57335.81,56878.49 57243.90,56892.40 57157.95,56901.85 57093.22,56906.21 57029.26,56908.36 56906.97,56905.72 56834.10,56900.68 56792.07,56896.72 56734.90,56889.59 56704.83,56884.83 56673.66,56880.38 56591.92,56863.91 56527.71,56848.82 56513.85,56845.44"/>
        <lane id="43734945#1.1856_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1172.85" shape="57672.38,56804.94 57583.96,56825.17 57541.92,56834.09 57335.25,56875.23 57243.48,56889.12 57157.65,56898.57 57093.06,56902.91 57029.24,56905.06 56907.11,56902.42 56834.36,56897.40 56792.43,56893.44 56735.36,56886.33 56705.33,56881.57 56674.22,56877.12 56592.62,56860.69 56528.47,56845.62 56514.63,56842.23"/>
    </edge>
    <edge id="449451988#1.38" from="gneJ20" to="gneJ26" priority="13" type="highway.motorway" spreadType="center" shape="112982.18,92224.54 112956.82,92215.24 112926.86,92203.94 112904.19,92195.98 112783.15,92157.38 112746.99,92144.27 112711.77,92130.84 112684.29,92119.13 112652.42,92102.60">
        <lane id="449451988#1.38_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="350.93" shape="112981.61,92226.09 112956.24,92216.79 112926.30,92205.49 112903.67,92197.54 112782.62,92158.94 112746.41,92145.82 112711.15,92132.37 112683.59,92120.62 112652.63,92104.57"/>
        <lane id="449451988#1.38_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="350.93" shape="112982.75,92222.99 112957.40,92213.69 112927.42,92202.39 112904.71,92194.42 112783.68,92155.82 112747.57,92142.72 112712.39,92129.31 112684.99,92117.64 112654.17,92101.65"/>
    </edge>
    <edge id="449451988#1.394" from="gneJ26" to="gneJ28" priority="13" type="highway.motorway" spreadType="center" shape="112651.21,92103.81 112613.72,92085.56 112493.45,92028.01">
        <lane id="449451988#1.394_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="172.39" shape="112648.51,92106.17 112612.29,92088.53 112493.14,92031.52"/>
        <lane id="449451988#1.394_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="172.39" shape="112649.95,92103.20 112613.72,92085.56 112494.57,92028.54"/>
        <lane id="449451988#1.394_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="172.39" shape="112651.40,92100.23 112615.15,92082.59 112495.99,92025.57"/>
    </edge>
    <edge id="449451988#1.564.0.0" from="gneJ28" to="gneJ284" priority="13" type="highway.motorway" spreadType="center" shape="112493.79,92026.16 112467.67,92014.46 112433.10,91999.74">
        <lane id="449451988#1.564.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="64.93" shape="112491.96,92027.15 112467.01,92015.97 112432.45,92001.26"/>
        <lane id="449451988#1.564.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="64.93" shape="112493.31,92024.14 112468.33,92012.95 112433.75,91998.22"/>
    </edge>
    <edge id="449451988#1.564.0.66" from="gneJ284" to="gneJ243" priority="13" type="highway.motorway" spreadType="center" shape="112433.10,91999.74 112427.30,91997.27 112404.43,91987.56 112371.69,91974.31 112343.78,91964.46 112308.65,91952.56 112274.44,91941.38 112248.66,91934.39 112208.81,91923.76 112174.04,91915.83 112139.41,91908.39 112096.66,91900.25 112058.31,91894.58 112015.98,91889.26 111951.35,91882.43 111923.61,91879.72 111872.05,91876.38 111817.65,91874.26 111771.57,91873.52 111724.60,91874.62 111684.91,91875.46 111652.95,91876.96 111616.28,91879.28 111587.09,91882.26 111556.25,91885.65 111515.85,91890.45 111475.33,91896.17 111424.43,91903.96 111385.03,91911.81 111343.73,91920.09 111307.36,91928.95 111266.02,91939.09 111229.87,91948.20 111200.93,91956.10 111157.52,91968.75 111126.28,91978.45 111080.62,91992.23 111039.89,92005.89 110994.15,92022.70 110946.06,92039.91 110917.86,92050.40 110884.81,92063.09 110852.92,92074.41 110825.69,92083.52 110790.10,92094.76 110754.95,92105.29 110729.18,92112.11 110704.27,92118.93 110669.18,92127.14 110633.77,92135.10 110608.51,92140.52 110573.79,92147.10 110536.96,92153.64 110491.61,92159.93 110452.94,92164.89 110404.74,92169.77">
        <lane id="449451988#1.564.0.66_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2082.23" shape="112432.45,92001.26 112426.65,91998.79 112403.80,91989.08 112371.11,91975.85 112343.24,91966.02 112308.13,91954.13 112273.97,91942.96 112248.23,91935.98 112208.41,91925.36 112173.68,91917.44 112139.08,91910.01 112096.38,91901.88 112058.09,91896.21 112015.79,91890.90 111951.18,91884.07 111923.48,91881.36 111871.96,91878.03 111817.60,91875.91 111771.58,91875.17 111724.64,91876.27 111684.97,91877.11 111653.04,91878.61 111616.42,91880.92 111587.26,91883.90 111556.44,91887.29 111516.06,91892.09 111475.57,91897.80 111424.72,91905.59 111385.35,91913.43 111344.09,91921.70 111307.75,91930.55 111266.42,91940.69 111230.29,91949.80 111201.38,91957.69 111158.00,91970.33 111126.76,91980.03 111081.12,91993.80 111040.44,92007.45 110994.71,92024.25 110946.63,92041.46 110918.44,92051.94 110885.38,92064.64 110853.46,92075.97 110826.20,92085.09 110790.59,92096.34 110755.40,92106.88 110729.61,92113.70 110704.68,92120.53 110669.55,92128.75 110634.12,92136.71 110608.84,92142.14 110574.09,92148.72 110537.22,92155.27 110491.83,92161.57 110453.13,92166.53 110406.38,92171.26"/>
        <lane id="449451988#1.564.0.66_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2082.23" shape="112433.75,91998.22 112427.95,91995.75 112405.06,91986.04 112372.27,91972.77 112344.32,91962.90 112309.17,91950.99 112274.91,91939.80 112249.09,91932.80 112209.21,91922.16 112174.40,91914.22 112139.74,91906.77 112096.94,91898.62 112058.53,91892.95 112016.17,91887.62 111951.52,91880.79 111923.74,91878.08 111872.14,91874.73 111817.70,91872.61 111771.56,91871.87 111724.56,91872.97 111684.85,91873.81 111652.86,91875.31 111616.14,91877.64 111586.92,91880.62 111556.06,91884.01 111515.64,91888.81 111475.09,91894.54 111424.14,91902.33 111384.71,91910.19 111343.37,91918.48 111306.97,91927.35 111265.62,91937.49 111229.45,91946.60 111200.48,91954.51 111157.04,91967.17 111125.80,91976.87 111080.12,91990.66 111039.34,92004.33 110993.59,92021.15 110945.49,92038.36 110917.28,92048.86 110884.24,92061.54 110852.38,92072.85 110825.18,92081.95 110789.61,92093.18 110754.50,92103.70 110728.75,92110.52 110703.86,92117.33 110668.81,92125.53 110633.42,92133.49 110608.18,92138.90 110573.49,92145.48 110536.70,92152.01 110491.39,92158.29 110452.75,92163.25 110406.05,92167.98"/>
    </edge>
    <edge id="449451988#1.564.2149" from="gneJ243" to="gneJ262" priority="13" type="highway.motorway" spreadType="center" shape="110404.74,92169.77 110354.17,92173.47 110326.93,92174.81">
        <lane id="449451988#1.564.2149_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="76.50" shape="110403.50,92173.17 110354.37,92176.76 110327.09,92178.11"/>
        <lane id="449451988#1.564.2149_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="76.50" shape="110403.26,92169.88 110354.17,92173.47 110326.93,92174.81"/>
        <lane id="449451988#1.564.2149_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="76.50" shape="110403.02,92166.59 110353.97,92170.18 110326.77,92171.51"/>
    </edge>
    <edge id="449451988#1.564.2226" from="gneJ262" to="gneJ242" priority="13" type="highway.motorway" spreadType="center" shape="110326.93,92174.81 110284.33,92176.90 110254.55,92177.80">
        <lane id="449451988#1.564.2226_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="73.24" shape="110327.09,92178.11 110284.46,92180.20 110253.86,92181.12"/>
        <lane id="449451988#1.564.2226_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="73.24" shape="110326.93,92174.81 110284.33,92176.90 110253.76,92177.82"/>
        <lane id="449451988#1.564.2226_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="73.24" shape="110326.77,92171.51 110284.20,92173.60 110253.66,92174.53"/>
    </edge>
    <edge id="449451988#1.564.2313" from="gneJ242" to="gneJ251" priority="13" type="highway.motorway" spreadType="center" shape="110254.55,92177.80 110211.60,92177.42 110168.68,92176.54 110127.66,92174.54 110083.77,92170.84 110037.73,92166.84 109993.25,92162.17 109947.79,92155.85 109931.99,92153.35 109907.14,92148.73 109876.54,92142.79 109849.56,92137.18 109822.95,92131.59 109784.43,92123.35 109743.78,92112.71 109728.25,92108.67">
        <lane id="449451988#1.564.2313_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="517.77" shape="110248.21,92179.39 110211.58,92179.07 110168.62,92178.19 110127.55,92176.19 110083.63,92172.48 110037.57,92168.48 109993.05,92163.81 109947.55,92157.48 109931.71,92154.98 109906.83,92150.35 109876.21,92144.41 109849.22,92138.80 109822.61,92133.20 109784.05,92124.96 109743.36,92114.31 109735.96,92112.38"/>
        <lane id="449451988#1.564.2313_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="517.77" shape="110248.24,92176.09 110211.62,92175.77 110168.74,92174.89 110127.77,92172.89 110083.91,92169.20 110037.89,92165.20 109993.45,92160.53 109948.03,92154.22 109932.27,92151.72 109907.45,92147.11 109876.87,92141.17 109849.90,92135.56 109823.29,92129.98 109784.81,92121.74 109744.20,92111.11 109736.79,92109.19"/>
    </edge>
    <edge id="449451988#1.564.2845" from="gneJ251" to="gneJ255" priority="13" type="highway.motorway" spreadType="center" shape="109728.25,92108.67 109707.88,92103.36 109663.62,92090.53 109630.45,92078.93 109603.14,92069.34 109565.00,92055.72 109559.30,92053.35">
        <lane id="449451988#1.564.2845_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="178.67" shape="109729.63,92112.44 109707.00,92106.54 109662.62,92093.67 109629.36,92082.04 109602.04,92072.45 109563.81,92058.80 109559.42,92056.97"/>
        <lane id="449451988#1.564.2845_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="178.67" shape="109730.46,92109.25 109707.88,92103.36 109663.62,92090.53 109630.45,92078.93 109603.14,92069.34 109565.00,92055.72 109560.69,92053.93"/>
        <lane id="449451988#1.564.2845_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="178.67" shape="109731.29,92106.05 109708.76,92100.18 109664.62,92087.39 109631.54,92075.82 109604.24,92066.23 109566.19,92052.64 109561.95,92050.88"/>
    </edge>
    <edge id="449451988#1.564.3022" from="gneJ255" to="gneJ29" priority="13" type="highway.motorway" spreadType="center" shape="109559.30,92053.35 109520.65,92037.28 109466.68,92012.98 109414.13,91990.35 109395.10,91981.91 109349.11,91958.05 109306.18,91935.20 109274.81,91917.80 109242.35,91898.72 109210.92,91879.44 109179.07,91858.52 109142.50,91833.27 109100.64,91805.54 109062.49,91783.06 109014.38,91755.17 108970.25,91731.83 108937.47,91715.79 108890.41,91693.53 108850.93,91677.09 108814.92,91662.37 108771.46,91646.06 108737.49,91634.20 108691.49,91619.69 108651.09,91608.13 108612.62,91597.79 108577.71,91589.88 108547.61,91582.79 108521.83,91577.91 108486.56,91571.17 108459.54,91566.74 108429.74,91562.70 108390.29,91557.94 108358.84,91554.09 108314.95,91548.28 108272.44,91540.65 108241.03,91535.17 108204.60,91528.16 108172.25,91520.76 108146.40,91514.36 108134.57,91511.41 108094.37,91500.90 108050.51,91487.84 108006.72,91473.76 107955.40,91455.30 107925.17,91444.54 107894.05,91431.83 107864.02,91418.20 107826.41,91402.28 107793.45,91387.64 107753.88,91369.32 107714.67,91351.49 107686.10,91339.54 107645.53,91325.18 107619.90,91318.20 107592.37,91311.65 107565.37,91306.29 107522.70,91300.75 107491.52,91299.25 107459.21,91299.59 107436.67,91299.96 107405.76,91302.67 107370.78,91306.68 107320.38,91313.11 107295.32,91316.21 107256.75,91319.20 107227.47,91320.78 107207.99,91320.52 107182.68,91319.17 107155.65,91316.85 107134.84,91313.74 107107.59,91309.07 107070.17,91300.17 107047.57,91293.27 107020.69,91283.70 106988.53,91270.50 106964.51,91259.37 106929.32,91240.00 106897.52,91222.35 106852.47,91198.06 106813.41,91179.54 106788.40,91170.02 106760.83,91161.13 106733.32,91153.89 106714.75,91149.44 106688.01,91145.25 106668.20,91142.88 106647.81,91141.89 106628.96,91140.71 106602.52,91141.20 106576.20,91142.63 106544.56,91146.03 106525.72,91148.83 106474.13,91155.70 106442.36,91159.32 106415.06,91161.90 106387.56,91163.54 106360.18,91163.78 106331.12,91162.11 106312.77,91159.99 106292.29,91156.91 106265.58,91151.32 106246.31,91146.62 106225.71,91140.72 106205.54,91134.60 106185.31,91127.07 106160.12,91117.07 106131.16,91105.59 106092.97,91090.36 106054.34,91076.75 106027.34,91068.11 106002.06,91059.53 105975.96,91052.31 105956.75,91047.15 105931.63,91041.84 105900.33,91035.67 105875.46,91031.55 105846.22,91027.67 105787.64,91023.29 105705.56,91020.54 105651.86,91022.57 105620.02,91025.24 105585.25,91029.29 105542.75,91036.37 105506.80,91042.47 105448.04,91052.93 105414.94,91057.84 105391.35,91060.84 105370.04,91062.25">
        <lane id="449451988#1.564.3022_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4401.17" shape="109557.28,92054.30 109519.99,92038.79 109466.01,92014.49 109413.47,91991.86 109394.38,91983.40 109348.34,91959.51 109305.39,91936.65 109273.99,91919.23 109241.50,91900.13 109210.04,91880.83 109178.15,91859.89 109141.58,91834.64 109099.76,91806.94 109061.66,91784.48 109013.58,91756.61 108969.50,91733.30 108936.75,91717.28 108889.74,91695.04 108850.30,91678.62 108814.32,91663.91 108770.90,91647.61 108736.97,91635.77 108691.01,91621.27 108650.65,91609.72 108612.22,91599.39 108577.34,91591.49 108547.27,91584.40 108521.52,91579.53 108486.27,91572.79 108459.30,91568.37 108429.53,91564.34 108390.09,91559.58 108358.63,91555.73 108314.70,91549.91 108272.15,91542.27 108240.73,91536.79 108204.26,91529.77 108171.87,91522.37 108146.00,91515.96 108134.16,91513.01 108093.93,91502.49 108050.02,91489.42 108006.19,91475.32 107954.84,91456.85 107924.58,91446.08 107893.40,91433.35 107863.36,91419.71 107825.75,91403.79 107792.77,91389.14 107753.19,91370.82 107714.01,91353.00 107685.51,91341.08 107645.04,91326.76 107619.49,91319.80 107592.02,91313.26 107565.10,91307.92 107522.55,91302.39 107491.49,91300.90 107459.23,91301.24 107436.76,91301.61 107405.93,91304.31 107370.98,91308.32 107320.59,91314.75 107295.49,91317.85 107256.86,91320.85 107227.50,91322.43 107207.94,91322.17 107182.57,91320.82 107155.46,91318.49 107134.58,91315.37 107107.26,91310.69 107069.74,91301.76 107047.05,91294.84 107020.10,91285.24 106987.87,91272.01 106963.76,91260.84 106928.52,91241.44 106896.73,91223.80 106851.72,91199.53 106812.76,91181.06 106787.85,91171.58 106760.37,91162.71 106732.92,91155.49 106714.43,91151.06 106687.78,91146.88 106668.06,91144.53 106647.72,91143.54 106628.92,91142.36 106602.58,91142.85 106576.33,91144.28 106544.77,91147.67 106525.95,91150.46 106474.33,91157.34 106442.53,91160.96 106415.19,91163.55 106387.62,91165.19 106360.14,91165.43 106330.98,91163.75 106312.55,91161.63 106292.00,91158.53 106265.22,91152.93 106245.89,91148.22 106225.24,91142.30 106205.01,91136.16 106184.72,91128.61 106159.51,91118.60 106130.55,91107.12 106092.39,91091.91 106053.81,91078.31 106026.82,91069.68 106001.57,91061.11 105975.53,91053.90 105956.37,91048.76 105931.30,91043.46 105900.04,91037.29 105875.22,91033.18 105846.05,91029.31 105787.55,91024.94 105705.56,91022.19 105651.96,91024.22 105620.18,91026.88 105585.48,91030.92 105543.02,91038.00 105507.08,91044.10 105448.31,91054.56 105415.17,91059.47 105391.51,91062.48 105371.40,91063.81"/>
        <lane id="449451988#1.564.3022_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="4401.17" shape="109558.55,92051.25 109521.31,92035.77 109467.35,92011.47 109414.79,91988.84 109395.82,91980.42 109349.88,91956.59 109306.97,91933.75 109275.63,91916.37 109243.20,91897.31 109211.80,91878.05 109179.99,91857.15 109143.42,91831.90 109101.52,91804.14 109063.32,91781.64 109015.18,91753.73 108971.00,91730.36 108938.19,91714.30 108891.08,91692.02 108851.56,91675.56 108815.52,91660.83 108772.02,91644.51 108738.01,91632.63 108691.97,91618.11 108651.53,91606.54 108613.02,91596.19 108578.08,91588.27 108547.95,91581.18 108522.14,91576.29 108486.85,91569.55 108459.78,91565.11 108429.95,91561.06 108390.49,91556.30 108359.05,91552.45 108315.20,91546.65 108272.73,91539.03 108241.33,91533.55 108204.94,91526.55 108172.63,91519.15 108146.80,91512.76 108134.98,91509.81 108094.81,91499.31 108051.00,91486.26 108007.25,91472.20 107955.96,91453.75 107925.76,91443.00 107894.70,91430.31 107864.68,91416.69 107827.07,91400.77 107794.13,91386.14 107754.57,91367.82 107715.33,91349.98 107686.69,91338.00 107646.02,91323.60 107620.31,91316.60 107592.72,91310.04 107565.64,91304.66 107522.85,91299.11 107491.55,91297.60 107459.19,91297.94 107436.58,91298.31 107405.59,91301.03 107370.58,91305.04 107320.17,91311.47 107295.15,91314.57 107256.64,91317.55 107227.44,91319.13 107208.04,91318.87 107182.79,91317.52 107155.84,91315.21 107135.10,91312.11 107107.92,91307.45 107070.60,91298.58 107048.09,91291.70 107021.28,91282.16 106989.19,91268.99 106965.26,91257.90 106930.12,91238.56 106898.31,91220.90 106853.22,91196.59 106814.06,91178.02 106788.95,91168.46 106761.29,91159.55 106733.72,91152.29 106715.07,91147.82 106688.24,91143.62 106668.34,91141.23 106647.90,91140.24 106629.00,91139.06 106602.46,91139.55 106576.07,91140.98 106544.35,91144.39 106525.49,91147.20 106473.93,91154.06 106442.19,91157.68 106414.93,91160.25 106387.50,91161.89 106360.22,91162.13 106331.26,91160.47 106312.99,91158.35 106292.58,91155.29 106265.94,91149.71 106246.73,91145.02 106226.18,91139.14 106206.07,91133.04 106185.90,91125.53 106160.73,91115.54 106131.77,91104.06 106093.55,91088.81 106054.87,91075.19 106027.86,91066.54 106002.55,91057.95 105976.39,91050.72 105957.13,91045.54 105931.96,91040.22 105900.62,91034.05 105875.70,91029.92 105846.39,91026.03 105787.73,91021.64 105705.56,91018.89 105651.76,91020.92 105619.86,91023.60 105585.02,91027.66 105542.48,91034.74 105506.52,91040.84 105447.77,91051.30 105414.71,91056.21 105391.19,91059.20 105371.19,91060.52"/>
    </edge>
    <edge id="449451988#1.8008" from="gneJ29" to="409724018" priority="13" type="highway.motorway" spreadType="center" shape="105369.67,91063.97 105317.88,91066.94 105267.42,91066.60 105200.03,91061.59">
        <lane id="449451988#1.8008_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="163.15" shape="105368.60,91067.34 105317.96,91070.24 105267.29,91069.90 105205.27,91065.29"/>
        <lane id="449451988#1.8008_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="163.15" shape="105368.41,91064.04 105317.88,91066.94 105267.42,91066.60 105205.51,91062.00"/>
        <lane id="449451988#1.8008_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="163.15" shape="105368.22,91060.75 105317.80,91063.64 105267.55,91063.30 105205.76,91058.71"/>
    </edge>
    <edge id="449605652#1.218" from="gneJ58" to="gneJ62" priority="13" type="highway.motorway" spreadType="center" shape="95857.66,85183.73 95823.43,85140.84 95800.18,85109.88 95757.62,85055.28 95711.58,84995.72 95671.61,84950.05 95640.94,84915.19 95602.73,84872.86 95555.84,84822.12 95485.91,84751.20 95390.52,84663.08 95329.12,84609.66 95308.59,84592.58 95274.74,84566.01 95250.94,84548.39 95220.90,84529.16 95189.37,84511.80 95168.47,84500.32 95121.08,84478.36 95068.14,84452.77 95026.65,84431.40 94990.15,84408.91 94968.16,84393.78 94950.09,84380.23 94919.23,84354.23 94885.52,84321.82 94863.30,84296.98 94845.28,84274.56 94824.18,84245.01 94805.60,84216.50 94768.99,84154.83 94760.13,84139.03 94725.43,84082.18 94703.29,84045.85 94684.76,84018.54 94668.72,83996.63 94641.92,83963.23 94619.79,83937.18 94596.74,83912.33 94542.39,83857.46 94516.67,83832.75 94484.08,83800.62 94458.87,83774.51 94431.18,83745.29 94404.63,83716.12 94365.29,83670.05 94334.78,83630.92 94298.72,83585.17 94269.59,83546.34 94241.65,83506.38 94216.26,83469.25 94184.15,83417.01 94170.57,83392.22">
        <lane id="449605652#1.218_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2489.13" shape="95854.33,85184.85 95820.82,85142.86 95797.56,85111.89 95755.01,85057.30 95709.03,84997.82 95669.13,84952.23 95638.48,84917.39 95600.29,84875.09 95553.45,84824.40 95483.61,84753.57 95388.32,84665.54 95326.98,84612.17 95306.52,84595.15 95272.74,84568.63 95249.07,84551.11 95219.21,84532.00 95187.78,84514.69 95166.98,84503.27 95119.67,84481.34 95066.67,84455.72 95025.03,84434.28 94988.35,84411.68 94966.23,84396.46 94948.04,84382.81 94917.02,84356.68 94883.14,84324.11 94860.78,84299.12 94842.65,84276.55 94821.45,84246.87 94802.80,84218.24 94766.13,84156.48 94757.28,84140.70 94722.61,84083.90 94700.51,84047.64 94682.06,84020.44 94666.10,83998.64 94639.38,83965.33 94617.32,83939.37 94594.36,83914.61 94540.07,83859.81 94514.37,83835.11 94481.73,83802.94 94456.49,83776.79 94428.76,83747.54 94402.15,83718.30 94362.73,83672.14 94332.18,83632.96 94296.10,83587.18 94266.92,83548.28 94238.94,83508.26 94213.49,83471.05 94181.30,83418.67 94168.21,83394.79"/>
        <lane id="449605652#1.218_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2489.13" shape="95856.91,85182.79 95823.43,85140.84 95800.18,85109.88 95757.62,85055.28 95711.58,84995.72 95671.61,84950.05 95640.94,84915.19 95602.73,84872.86 95555.84,84822.12 95485.91,84751.20 95390.52,84663.08 95329.12,84609.66 95308.59,84592.58 95274.74,84566.01 95250.94,84548.39 95220.90,84529.16 95189.37,84511.80 95168.47,84500.32 95121.08,84478.36 95068.14,84452.77 95026.65,84431.40 94990.15,84408.91 94968.16,84393.78 94950.09,84380.23 94919.23,84354.23 94885.52,84321.82 94863.30,84296.98 94845.28,84274.56 94824.18,84245.01 94805.60,84216.50 94768.99,84154.83 94760.13,84139.03 94725.43,84082.18 94703.29,84045.85 94684.76,84018.54 94668.72,83996.63 94641.92,83963.23 94619.79,83937.18 94596.74,83912.33 94542.39,83857.46 94516.67,83832.75 94484.08,83800.62 94458.87,83774.51 94431.18,83745.29 94404.63,83716.12 94365.29,83670.05 94334.78,83630.92 94298.72,83585.17 94269.59,83546.34 94241.65,83506.38 94216.26,83469.25 94184.15,83417.01 94171.11,83393.20"/>
        <lane id="449605652#1.218_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2489.13" shape="95859.49,85180.73 95826.04,85138.82 95802.80,85107.87 95760.23,85053.26 95714.13,84993.62 95674.09,84947.87 95643.40,84912.99 95605.17,84870.63 95558.23,84819.84 95488.21,84748.83 95392.72,84660.62 95331.26,84607.15 95310.66,84590.01 95276.74,84563.39 95252.81,84545.67 95222.59,84526.32 95190.96,84508.91 95169.96,84497.37 95122.49,84475.38 95069.61,84449.82 95028.27,84428.52 94991.95,84406.14 94970.09,84391.10 94952.14,84377.65 94921.44,84351.78 94887.90,84319.53 94865.82,84294.84 94847.91,84272.57 94826.91,84243.15 94808.40,84214.76 94771.85,84153.18 94762.98,84137.36 94728.25,84080.46 94706.07,84044.06 94687.46,84016.64 94671.34,83994.62 94644.46,83961.13 94622.26,83934.99 94599.12,83910.05 94544.71,83855.11 94518.97,83830.39 94486.43,83798.30 94461.25,83772.23 94433.60,83743.04 94407.11,83713.94 94367.85,83667.96 94337.38,83628.88 94301.34,83583.16 94272.26,83544.40 94244.36,83504.50 94219.03,83467.45 94187.00,83415.35 94174.00,83391.62"/>
    </edge>
    <edge id="449605652#1.2732" from="gneJ62" to="2452567914" priority="13" type="highway.motorway" spreadType="center" shape="94168.98,83392.25 94125.62,83309.20 94077.11,83215.00">
        <lane id="449605652#1.2732_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="198.51" shape="94164.07,83393.53 94121.23,83311.48 94072.71,83217.27"/>
        <lane id="449605652#1.2732_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="198.51" shape="94166.99,83392.01 94124.16,83309.96 94075.64,83215.76"/>
        <lane id="449605652#1.2732_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="198.51" shape="94169.92,83390.48 94127.08,83308.44 94078.58,83214.24"/>
        <lane id="449605652#1.2732_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="198.51" shape="94172.84,83388.95 94130.01,83306.92 94081.51,83212.73"/>
    </edge>
    <edge id="449605654#1.0" from="2452567914" to="gneJ63" priority="13" type="highway.motorway" spreadType="center" shape="94078.78,83213.49 94071.49,83198.58 94065.39,83184.70 94045.79,83140.01 94034.15,83112.58 94015.70,83066.01 94007.39,83046.22 93989.47,83009.29 93974.42,82980.63 93950.49,82941.43 93931.24,82912.41">
        <lane id="449605654#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="335.12" shape="94075.98,83215.27 94068.50,83199.97 94062.37,83186.03 94042.76,83141.32 94031.10,83113.83 94012.64,83067.26 94004.38,83047.58 93986.52,83010.78 93971.55,82982.26 93947.71,82943.20 93929.18,82915.28"/>
        <lane id="449605654#1.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="335.12" shape="94078.94,83213.82 94071.49,83198.58 94065.39,83184.70 94045.79,83140.01 94034.15,83112.58 94015.70,83066.01 94007.39,83046.22 93989.47,83009.29 93974.42,82980.63 93950.49,82941.43 93931.97,82913.52"/>
        <lane id="449605654#1.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="335.12" shape="94081.90,83212.37 94074.48,83197.19 94068.41,83183.37 94048.82,83138.70 94037.20,83111.33 94018.76,83064.76 94010.40,83044.86 93992.42,83007.80 93977.29,82979.00 93953.27,82939.66 93934.77,82911.76"/>
    </edge>
    <edge id="449605654#1.342" from="gneJ63" to="gneJ67" priority="13" type="highway.motorway" spreadType="center" shape="93929.11,82913.01 93898.63,82868.16 93864.28,82831.07 93842.30,82808.83 93805.04,82774.89 93776.05,82748.93 93739.55,82721.65 93712.25,82703.92 93679.61,82683.72 93633.72,82658.74 93582.14,82633.19 93540.84,82613.00 93492.14,82586.11 93454.56,82564.41 93410.10,82538.54 93346.46,82497.71 93304.47,82468.60 93149.22,82353.25 93109.26,82327.03 93002.06,82268.31">
        <lane id="449605654#1.342_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1133.68" shape="93924.42,82914.91 93894.75,82871.25 93860.70,82834.49 93838.87,82812.40 93801.72,82778.56 93772.91,82752.76 93736.72,82725.71 93709.60,82708.10 93677.12,82688.00 93631.44,82663.13 93579.95,82637.63 93538.56,82617.39 93489.71,82590.42 93452.08,82568.69 93407.52,82542.76 93343.71,82501.83 93301.58,82472.62 93146.38,82357.31 93106.71,82331.28 93002.76,82274.34"/>
        <lane id="449605654#1.342_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1133.68" shape="93927.15,82913.05 93897.34,82869.19 93863.09,82832.21 93841.16,82810.02 93803.93,82776.11 93775.00,82750.21 93738.61,82723.00 93711.37,82705.31 93678.78,82685.15 93632.96,82660.20 93581.41,82634.67 93540.08,82614.46 93491.33,82587.55 93453.73,82565.84 93409.24,82539.95 93345.54,82499.08 93303.51,82469.94 93148.27,82354.60 93108.41,82328.45 93004.35,82271.44"/>
        <lane id="449605654#1.342_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1133.68" shape="93929.87,82911.20 93899.92,82867.13 93865.47,82829.93 93843.44,82807.64 93806.15,82773.67 93777.10,82747.65 93740.49,82720.30 93713.13,82702.53 93680.44,82682.29 93634.48,82657.28 93582.87,82631.71 93541.60,82611.54 93492.95,82584.67 93455.39,82562.98 93410.96,82537.13 93347.38,82496.34 93305.43,82467.26 93150.17,82351.90 93110.11,82325.61 93005.93,82268.55"/>
        <lane id="449605654#1.342_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1133.68" shape="93932.60,82909.34 93902.51,82865.07 93867.86,82827.65 93845.73,82805.26 93808.36,82771.22 93779.19,82745.10 93742.38,82717.59 93714.90,82699.74 93682.10,82679.44 93636.00,82654.35 93584.33,82628.75 93543.12,82608.61 93494.57,82581.80 93457.04,82560.13 93412.68,82534.32 93349.21,82493.59 93307.36,82464.58 93152.06,82349.19 93111.81,82322.78 93007.52,82265.65"/>
    </edge>
    <edge id="449751531" from="13832493" to="2451790562" priority="12" type="highway.motorway_link" spreadType="center" shape="88259.90,77066.22 88255.23,77062.38 88237.11,77041.22 88222.14,77027.65 88201.84,77010.79 88182.64,76997.24">
        <lane id="449751531_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="97.26" shape="88254.78,77061.86 88237.11,77041.22 88222.14,77027.65 88201.84,77010.79 88182.64,76997.24"/>
    </edge>
    <edge id="449759660#1" from="504667734" to="2451789804" priority="13" type="highway.motorway" spreadType="center" shape="85801.54,75159.95 85767.41,75144.01 85675.79,75102.35 85594.35,75060.78 85580.74,75053.60">
        <lane id="449759660#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="195.90" shape="85783.36,75153.28 85766.72,75145.51 85675.07,75103.84 85606.55,75068.86"/>
        <lane id="449759660#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="195.90" shape="85784.76,75150.29 85768.10,75142.51 85676.51,75100.86 85608.09,75065.94"/>
    </edge>
    <edge id="449759664" from="504667734" to="2451790311" priority="12" type="highway.motorway_link" spreadType="center" shape="85801.54,75159.95 85780.22,75156.34 85763.40,75151.27 85743.99,75146.38 85723.62,75143.11">
        <lane id="449759664_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="60.32" shape="85782.29,75156.69 85780.22,75156.34 85763.40,75151.27 85743.99,75146.38 85723.62,75143.11"/>
    </edge>
    <edge id="449981827.0" from="4468994369" to="gneJ266" priority="12" type="highway.motorway_link" spreadType="center" shape="83308.68,74073.07 83303.27,74079.44 83296.10,74082.51 83280.98,74090.72 83272.31,74097.01">
        <lane id="449981827.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="34.70" shape="83302.47,74079.78 83296.10,74082.51 83280.98,74090.72 83272.43,74096.92"/>
    </edge>
    <edge id="449981827.44.0" from="gneJ266" to="gneJ303" priority="12" type="highway.motorway_link" spreadType="center" shape="83272.31,74097.01 83268.79,74099.57 83261.77,74108.32 83258.00,74114.69">
        <lane id="449981827.44.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="22.67" shape="83272.19,74097.10 83268.79,74099.57 83261.77,74108.32 83258.08,74114.56"/>
    </edge>
    <edge id="449981827.44.22" from="gneJ303" to="gneJ6" priority="12" type="highway.motorway_link" spreadType="center" shape="83258.00,74114.69 83257.12,74116.18 83254.54,74126.64 83254.35,74134.83 83257.83,74147.56 83263.51,74156.36 83273.14,74167.11 83286.12,74175.60 83298.48,74180.33 83315.77,74185.41 83330.79,74186.45 83350.80,74185.72 83366.91,74180.45 83377.66,74172.97 83388.03,74161.02 83392.11,74147.54 83391.64,74136.76 83389.31,74128.83">
        <lane id="449981827.44.22_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="219.50" shape="83257.92,74114.82 83257.12,74116.18 83254.54,74126.64 83254.35,74134.83 83257.83,74147.56 83263.51,74156.36 83273.14,74167.11 83286.12,74175.60 83298.48,74180.33 83315.77,74185.41 83330.79,74186.45 83350.80,74185.72 83366.91,74180.45 83377.66,74172.97 83388.03,74161.02 83392.11,74147.54 83391.64,74136.76 83389.31,74128.83"/>
    </edge>
    <edge id="46916747#1.0" from="598930371" to="gneJ298" priority="12" type="highway.motorway_link" spreadType="center" shape="91476.18,81528.58 91468.80,81510.36 91457.66,81473.59 91450.49,81439.74 91442.43,81401.86 91440.46,81391.78">
        <lane id="46916747#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="141.68" shape="91476.18,81528.58 91468.80,81510.36 91457.66,81473.59 91450.49,81439.74 91442.43,81401.86 91440.46,81391.78"/>
    </edge>
    <edge id="46916747#1.141" from="gneJ298" to="2451789700" priority="12" type="highway.motorway_link" spreadType="center" shape="91440.46,81391.78 91438.66,81382.58 91430.43,81362.74 91422.57,81348.06 91413.51,81333.57 91397.55,81312.61 91375.52,81290.33 91347.45,81264.63 91338.26,81255.33 91332.54,81242.20">
        <lane id="46916747#1.141_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="173.73" shape="91440.46,81391.78 91438.66,81382.58 91430.43,81362.74 91422.57,81348.06 91413.51,81333.57 91397.55,81312.61 91375.52,81290.33 91347.45,81264.63 91338.26,81255.33 91338.13,81255.03"/>
    </edge>
    <edge id="46916758.0" from="504667728" to="gneJ265" priority="12" type="highway.motorway_link" spreadType="center" shape="91742.96,81587.02 91669.27,81537.77 91601.44,81483.94 91570.76,81459.78 91539.85,81436.22 91530.54,81432.25">
        <lane id="46916758.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="187.43" shape="91680.02,81544.96 91669.27,81537.77 91601.44,81483.94 91570.76,81459.78 91539.85,81436.22 91530.66,81432.30"/>
    </edge>
    <edge id="46916758.263.0" from="gneJ265" to="gneJ297" priority="12" type="highway.motorway_link" spreadType="center" shape="91530.54,81432.25 91523.30,81430.45 91515.07,81430.49 91506.84,81430.99 91494.73,81436.32 91488.24,81441.41">
        <lane id="46916758.263.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="45.29" shape="91530.42,81432.22 91523.30,81430.45 91515.07,81430.49 91506.84,81430.99 91494.73,81436.32 91488.24,81441.41"/>
    </edge>
    <edge id="46916758.263.45" from="gneJ297" to="2451789619" priority="12" type="highway.motorway_link" spreadType="center" shape="91488.24,81441.41 91483.71,81444.96 91477.60,81455.82 91474.26,81467.68 91473.16,81484.48 91478.54,81504.98 91483.19,81517.24 91492.25,81532.21 91500.97,81540.36 91511.20,81545.05 91521.30,81545.29 91532.63,81543.46 91547.51,81540.30 91553.72,81536.00 91562.58,81528.72 91568.17,81520.67 91573.55,81511.10">
        <lane id="46916758.263.45_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="198.96" shape="91488.24,81441.41 91483.71,81444.96 91477.60,81455.82 91474.26,81467.68 91473.16,81484.48 91478.54,81504.98 91483.19,81517.24 91492.25,81532.21 91500.97,81540.36 91511.20,81545.05 91521.30,81545.29 91532.63,81543.46 91547.51,81540.30 91553.72,81536.00 91562.58,81528.72 91568.17,81520.67 91573.55,81511.10"/>
    </edge>
    <edge id="53187988.95" from="gneJ206" to="676652360" priority="12" type="highway.motorway_link" spreadType="center" shape="51581.91,48706.52 51570.42,48703.98 51525.50,48666.42 51480.79,48634.08">
        <lane id="53187988.95_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="115.74" shape="51572.38,48704.41 51570.42,48703.98 51525.50,48666.42 51480.79,48634.08"/>
    </edge>
    <edge id="53209268#0.130" from="gneJ218" to="673443139" priority="12" type="highway.motorway_link" spreadType="center" shape="49163.70,46842.82 49154.87,46841.70 49095.01,46798.23 49003.24,46736.76 48969.25,46712.20">
        <lane id="53209268#0.130_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="226.36" shape="49154.87,46841.70 49095.01,46798.23 49003.24,46736.76 48969.25,46712.20"/>
    </edge>
    <edge id="5488608#1.0" from="673443163" to="gneJ224" priority="12" type="highway.motorway_link" spreadType="center" shape="48946.20,46685.32 48814.11,46527.72 48810.01,46517.90">
        <lane id="5488608#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="204.95" shape="48946.20,46685.32 48814.55,46528.24"/>
    </edge>
    <edge id="5547191.117.0" from="gneJ67" to="gneJ294" priority="13" type="highway.motorway" spreadType="center" shape="92999.84,82271.17 92942.61,82247.85 92879.02,82225.06 92834.95,82211.39 92784.52,82197.79 92733.38,82184.41 92682.23,82171.72 92628.70,82159.45 92591.33,82150.63 92549.27,82140.49 92490.44,82125.07 92472.92,82119.82">
        <lane id="5547191.117.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="548.97" shape="92999.22,82272.70 92942.02,82249.39 92878.50,82226.63 92834.49,82212.98 92784.10,82199.38 92732.97,82186.01 92681.85,82173.32 92628.33,82161.06 92590.95,82152.23 92548.87,82142.09 92489.99,82126.66 92472.45,82121.40"/>
        <lane id="5547191.117.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="548.97" shape="93000.46,82269.64 92943.20,82246.31 92879.54,82223.49 92835.41,82209.80 92784.94,82196.20 92733.79,82182.81 92682.61,82170.12 92629.07,82157.84 92591.71,82149.03 92549.67,82138.89 92490.89,82123.48 92473.39,82118.24"/>
    </edge>
    <edge id="5547191.117.548" from="gneJ294" to="1449563811" priority="13" type="highway.motorway" spreadType="center" shape="92472.92,82119.82 92462.44,82116.68 92416.49,82102.02 92368.67,82084.47 92319.35,82062.59 92301.47,82053.75 92272.58,82038.47 92229.86,82013.04 92180.02,81978.53 92141.89,81947.44 92096.11,81906.35 92076.05,81885.17 92046.88,81852.07 92013.58,81809.63 91989.06,81773.02 91934.04,81675.09 91889.20,81573.88 91852.53,81479.97 91800.97,81319.65 91775.24,81220.61 91765.07,81173.80 91754.40,81122.71 91741.49,81047.65 91732.70,80977.22 91720.74,80850.17 91716.75,80749.87 91716.55,80670.18 91718.78,80593.18 91725.72,80500.73 91733.59,80423.79 91746.31,80339.46 91760.34,80258.34">
        <lane id="5547191.117.548_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2173.23" shape="92472.45,82121.40 92461.95,82118.26 92415.95,82103.58 92368.05,82086.00 92318.65,82064.08 92300.72,82055.22 92271.77,82039.91 92228.97,82014.43 92179.03,81979.85 92140.82,81948.69 92094.96,81907.53 92074.83,81886.28 92045.61,81853.13 92012.24,81810.60 91987.65,81773.88 91932.56,81675.83 91887.68,81574.51 91850.97,81480.52 91799.38,81320.11 91773.63,81220.99 91763.46,81174.14 91752.78,81123.02 91739.86,81047.89 91731.06,80977.40 91719.09,80850.28 91715.10,80749.90 91714.90,80670.16 91717.13,80593.09 91724.08,80500.58 91731.95,80423.58 91744.68,80339.20 91758.71,80258.06"/>
        <lane id="5547191.117.548_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2173.23" shape="92473.39,82118.24 92462.93,82115.10 92417.03,82100.46 92369.29,82082.94 92320.05,82061.10 92302.22,82052.28 92273.39,82037.03 92230.75,82011.65 92181.01,81977.21 92142.96,81946.19 92097.26,81905.17 92077.27,81884.06 92048.15,81851.01 92014.92,81808.66 91990.47,81772.16 91935.52,81674.35 91890.72,81573.25 91854.09,81479.42 91802.56,81319.19 91776.85,81220.23 91766.68,81173.46 91756.02,81122.40 91743.12,81047.41 91734.34,80977.04 91722.39,80850.06 91718.40,80749.84 91718.20,80670.20 91720.43,80593.27 91727.36,80500.88 91735.23,80424.00 91747.94,80339.72 91761.97,80258.62"/>
    </edge>
    <edge id="56029312#0.0" from="703328269" to="gneJ279" priority="12" type="highway.motorway_link" spreadType="center" shape="115203.21,95791.39 115197.78,95798.57 115174.68,95811.73 115169.56,95818.62 115166.59,95824.37 115164.75,95832.27 115164.03,95837.87">
        <lane id="56029312#0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="64.18" shape="115203.21,95791.39 115197.78,95798.57 115174.68,95811.73 115169.56,95818.62 115166.59,95824.37 115164.75,95832.27 115164.06,95837.65"/>
    </edge>
    <edge id="56029312#0.64" from="gneJ279" to="703328270" priority="12" type="highway.motorway_link" spreadType="center" shape="115164.03,95837.87 115165.30,95846.53 115168.40,95853.39 115173.15,95860.29 115182.16,95865.44 115191.47,95868.25 115200.80,95870.61 115216.22,95872.89 115227.05,95871.54 115238.10,95870.21 115248.73,95867.45 115259.19,95863.69 115266.60,95859.16 115276.07,95851.48 115281.49,95845.95 115284.81,95841.64 115287.97,95836.16 115289.96,95831.18 115289.77,95827.51">
        <lane id="56029312#0.64_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="162.24" shape="115164.06,95838.09 115165.30,95846.53 115168.40,95853.39 115173.15,95860.29 115182.16,95865.44 115191.47,95868.25 115200.80,95870.61 115216.22,95872.89 115227.05,95871.54 115238.10,95870.21 115248.73,95867.45 115259.19,95863.69 115266.60,95859.16 115276.07,95851.48 115281.49,95845.95 115284.81,95841.64 115287.97,95836.16 115289.96,95831.18 115289.83,95828.59"/>
    </edge>
    <edge id="56250003#0" from="13832113" to="13829319" priority="13" type="highway.motorway" spreadType="center" shape="64850.27,61868.47 64730.83,61800.56 64377.37,61632.78 64215.28,61550.27 64134.26,61506.70 64076.31,61472.08 63976.02,61409.98 63899.52,61357.76 63814.66,61296.56 63749.86,61246.34 63681.29,61190.04 63649.49,61163.80 63616.86,61136.25 63554.17,61081.48 63439.38,60976.70 63320.14,60864.38 63085.51,60634.60 63029.07,60579.52 62990.74,60541.84 62930.86,60484.43">
        <lane id="56250003#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="2384.72" shape="64849.36,61869.85 64730.07,61802.02 64376.64,61634.26 64214.51,61551.73 64133.45,61508.14 64075.45,61473.49 63975.12,61411.36 63898.57,61359.11 63813.67,61297.88 63748.83,61247.63 63680.24,61191.31 63648.43,61165.07 63615.78,61137.50 63553.07,61082.71 63438.26,60977.91 63319.00,60865.57 63084.36,60635.78 63027.92,60580.70 62989.59,60543.02 62930.80,60486.66"/>
        <lane id="56250003#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="2384.72" shape="64850.99,61866.98 64731.59,61799.10 64378.10,61631.30 64216.05,61548.81 64135.07,61505.26 64077.17,61470.67 63976.92,61408.60 63900.47,61356.41 63815.65,61295.24 63750.89,61245.05 63682.34,61188.77 63650.55,61162.53 63617.94,61135.00 63555.27,61080.25 63440.50,60975.49 63321.28,60863.19 63086.66,60633.42 63030.22,60578.34 62991.89,60540.66 62933.08,60484.28"/>
    </edge>
    <edge id="56250003#1.0.103.0" from="gneJ332" to="gneJ334" priority="13" type="highway.motorway" spreadType="center" shape="62838.31,60395.38 62829.55,60393.81 62773.57,60338.58">
        <lane id="56250003#1.0.103.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="76.72" shape="62829.44,60393.71 62774.83,60339.82"/>
    </edge>
    <edge id="56250003#1.0.103.203" from="gneJ335" to="gneJ337" priority="13" type="highway.motorway" spreadType="center">
        <lane id="56250003#1.0.103.203_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="54.69" shape="62665.22,60240.63 62623.77,60204.95"/>
        <lane id="56250003#1.0.103.203_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="54.69" shape="62667.37,60238.12 62625.92,60202.45"/>
    </edge>
    <edge id="56250003#1.0.103.260" from="gneJ337" to="gneJ151" priority="13" type="highway.motorway" spreadType="center" shape="62623.71,60202.72 62551.10,60139.20 62530.04,60124.36 62493.17,60097.81 62488.35,60088.08">
        <lane id="56250003#1.0.103.260_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="165.72" shape="62622.58,60201.73 62551.10,60139.20 62530.04,60124.36 62493.54,60098.07"/>
    </edge>
    <edge id="56250003#1.0.103.77" from="gneJ334" to="gneJ335" priority="13" type="highway.motorway" spreadType="center">
        <lane id="56250003#1.0.103.77_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="127.74" shape="62764.73,60330.41 62670.95,60243.68"/>
    </edge>
    <edge id="56250003#1.0.63.0" from="13829319" to="gneJ332" priority="13" type="highway.motorway" spreadType="center">
        <lane id="56250003#1.0.63.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="129.89" shape="62927.49,60485.77 62833.89,60395.71"/>
        <lane id="56250003#1.0.63.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="129.89" shape="62929.78,60483.39 62836.18,60393.33"/>
        <lane id="56250003#1.0.63.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="129.89" shape="62932.07,60481.01 62838.47,60390.95"/>
    </edge>
    <edge id="56250003#1.0.63.85" from="gneJ332" to="gneJ148" priority="13" type="highway.motorway" spreadType="center" shape="62838.31,60395.38 62821.04,60376.93 62778.43,60335.30">
        <lane id="56250003#1.0.63.85_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="76.31" shape="62831.28,60390.28 62819.86,60378.08 62777.28,60336.48"/>
        <lane id="56250003#1.0.63.85_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="76.31" shape="62833.69,60388.02 62822.22,60375.78 62779.58,60334.12"/>
    </edge>
    <edge id="56250003#1.213" from="gneJ148" to="gneJ149" priority="13" type="highway.motorway" spreadType="center" shape="62778.43,60335.30 62747.20,60304.79 62670.69,60234.79">
        <lane id="56250003#1.213_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="147.21" shape="62777.28,60336.48 62746.07,60305.99 62669.68,60236.11"/>
        <lane id="56250003#1.213_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="147.21" shape="62779.58,60334.12 62748.33,60303.59 62671.91,60233.67"/>
    </edge>
    <edge id="56250003#1.371" from="gneJ149" to="gneJ150" priority="13" type="highway.motorway" spreadType="center" shape="62670.69,60234.79 62646.59,60213.26 62628.75,60198.53">
        <lane id="56250003#1.371_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="55.16" shape="62669.48,60235.92 62645.51,60214.51 62627.81,60199.89"/>
        <lane id="56250003#1.371_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="55.16" shape="62671.68,60233.46 62647.67,60212.01 62629.91,60197.35"/>
    </edge>
    <edge id="56250003#1.421" from="gneJ150" to="gneJ151" priority="13" type="highway.motorway" spreadType="center" shape="62628.75,60198.53 62555.36,60135.79 62532.70,60119.48 62488.35,60088.08">
        <lane id="56250003#1.421_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="167.78" shape="62627.57,60199.69 62554.34,60137.09 62531.74,60120.82 62496.29,60095.72"/>
        <lane id="56250003#1.421_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="167.78" shape="62629.71,60197.18 62556.38,60134.49 62533.66,60118.14 62498.19,60093.03"/>
    </edge>
    <edge id="56250003#1.599.0" from="gneJ151" to="gneJ270" priority="13" type="highway.motorway" spreadType="center" shape="62488.35,60088.08 62485.03,60085.73 62427.31,60044.60 62403.18,60029.83">
        <lane id="56250003#1.599.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="91.90" shape="62477.40,60084.34 62425.49,60047.35 62401.65,60032.76"/>
        <lane id="56250003#1.599.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="91.90" shape="62479.30,60081.65 62427.31,60044.60 62403.38,60029.95"/>
        <lane id="56250003#1.599.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="91.90" shape="62481.21,60078.95 62429.13,60041.85 62405.10,60027.14"/>
    </edge>
    <edge id="56250003#1.599.103" from="gneJ270" to="28926579" priority="13" type="highway.motorway" spreadType="center">
        <lane id="56250003#1.599.103_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="54.62" shape="62401.39,60032.61 62353.49,60006.37"/>
        <lane id="56250003#1.599.103_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="54.62" shape="62402.98,60029.72 62355.08,60003.47"/>
        <lane id="56250003#1.599.103_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="54.62" shape="62404.56,60026.83 62356.66,60000.58"/>
    </edge>
    <edge id="57377947#1.0" from="713363049" to="gneJ63" priority="12" type="highway.motorway_link" spreadType="center" shape="93927.66,83096.28 93935.48,83087.76 93946.45,83069.79 93955.34,83051.29 93960.45,83034.34 93962.91,83019.65 93962.42,83001.16 93958.88,82981.89 93952.74,82963.50 93946.04,82949.06 93935.22,82931.70 93925.58,82916.38">
        <lane id="57377947#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="196.71" shape="93927.66,83096.28 93935.48,83087.76 93946.45,83069.79 93955.34,83051.29 93960.45,83034.34 93962.91,83019.65 93962.42,83001.16 93958.88,82981.89 93952.74,82963.50 93946.04,82949.06 93935.22,82931.70 93926.10,82917.21"/>
    </edge>
    <edge id="57377951.0.0" from="204897379" to="gneJ277" priority="13" type="highway.motorway" spreadType="center" shape="115832.23,97435.12 115825.92,97418.28 115811.67,97376.23 115791.29,97322.19 115779.40,97290.74 115769.87,97261.05 115759.03,97227.82 115736.59,97162.99 115720.22,97116.99 115709.21,97084.06 115696.18,97051.18 115683.66,97021.70 115670.18,96990.97 115657.42,96965.11 115638.74,96929.39 115626.48,96906.98 115611.00,96878.66 115588.57,96837.83 115572.50,96806.79 115559.84,96780.05 115546.81,96749.81 115534.09,96716.53 115523.79,96683.14 115511.85,96637.96 115504.84,96608.04 115503.28,96599.50">
        <lane id="57377951.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="900.58" shape="115830.68,97435.70 115824.37,97418.83 115810.12,97376.79 115789.75,97322.77 115777.84,97291.28 115768.30,97261.56 115757.47,97228.35 115735.03,97163.54 115718.66,97117.53 115707.66,97084.63 115694.65,97051.81 115682.15,97022.35 115668.68,96991.67 115655.95,96965.86 115637.29,96930.17 115625.03,96907.77 115609.55,96879.45 115587.11,96838.61 115571.02,96807.52 115558.34,96780.73 115545.28,96750.43 115532.53,96717.07 115522.20,96683.59 115510.25,96638.36 115503.22,96608.38 115501.68,96599.94"/>
        <lane id="57377951.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="900.58" shape="115833.78,97434.54 115827.47,97417.73 115813.22,97375.67 115792.83,97321.61 115780.96,97290.20 115771.44,97260.54 115760.59,97227.29 115738.15,97162.44 115721.78,97116.45 115710.76,97083.49 115697.71,97050.55 115685.17,97021.05 115671.68,96990.27 115658.89,96964.36 115640.19,96928.61 115627.93,96906.19 115612.45,96877.87 115590.03,96837.05 115573.98,96806.06 115561.34,96779.37 115548.34,96749.19 115535.65,96715.99 115525.38,96682.69 115513.45,96637.56 115506.46,96607.70 115504.93,96599.35"/>
    </edge>
    <edge id="57377951.0.900" from="gneJ277" to="gneJ12" priority="13" type="highway.motorway" spreadType="center" shape="115503.28,96599.50 115498.56,96573.59 115495.13,96549.84 115492.07,96517.82 115488.03,96466.78 115486.32,96442.67 115483.02,96396.97 115480.25,96368.63 115476.59,96338.86 115473.08,96314.76 115467.52,96285.64 115464.84,96269.15 115458.08,96240.94 115452.09,96214.24 115447.13,96194.56">
        <lane id="57377951.0.900_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="409.38" shape="115501.63,96599.65 115496.93,96573.86 115493.49,96550.04 115490.43,96517.96 115486.38,96466.90 115484.67,96442.79 115481.38,96397.11 115478.61,96368.81 115474.95,96339.08 115471.45,96315.03 115465.90,96285.93 115463.22,96269.48 115456.47,96241.31 115450.48,96214.62 115445.53,96194.96"/>
        <lane id="57377951.0.900_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="409.38" shape="115504.88,96599.06 115500.19,96573.32 115496.77,96549.64 115493.71,96517.68 115489.68,96466.66 115487.97,96442.55 115484.66,96396.83 115481.89,96368.45 115478.23,96338.64 115474.71,96314.49 115469.14,96285.35 115466.46,96268.82 115459.69,96240.57 115453.70,96213.86 115448.73,96194.16"/>
    </edge>
    <edge id="57377951.1310" from="gneJ12" to="204897487" priority="13" type="highway.motorway" spreadType="center" shape="115445.57,96194.81 115437.62,96166.16 115424.64,96123.13 115402.43,96060.68 115380.99,96006.57 115351.92,95939.79">
        <lane id="57377951.1310_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="262.03" shape="115441.24,96191.53 115434.45,96167.08 115421.50,96124.16 115399.34,96061.84 115377.94,96007.84 115351.15,95946.28"/>
        <lane id="57377951.1310_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="262.03" shape="115444.42,96190.65 115437.62,96166.16 115424.64,96123.13 115402.43,96060.68 115380.99,96006.57 115354.17,95944.97"/>
        <lane id="57377951.1310_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="262.03" shape="115447.60,96189.77 115440.79,96165.24 115427.78,96122.10 115405.52,96059.52 115384.04,96005.30 115357.20,95943.65"/>
    </edge>
    <edge id="57379607.0.0" from="28923951" to="gneJ340" priority="13" type="highway.motorway" spreadType="center" shape="61458.91,57916.08 61452.56,57892.29 61459.85,57787.04 61472.75,57704.47 61476.22,57671.95 61477.76,57623.92 61475.08,57586.67 61465.04,57537.43 61458.53,57516.99">
        <lane id="57379607.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="378.21" shape="61450.92,57892.05 61458.21,57786.86 61471.11,57704.25 61474.57,57671.84 61476.11,57623.95 61473.44,57586.89 61463.44,57537.85 61456.96,57517.49"/>
        <lane id="57379607.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="378.21" shape="61454.29,57891.19 61461.49,57787.22 61474.39,57704.69 61477.87,57672.06 61479.41,57623.89 61476.72,57586.45 61466.64,57537.01 61460.10,57516.49"/>
    </edge>
    <edge id="57379607.0.403" from="gneJ340" to="gneJ164" priority="13" type="highway.motorway" spreadType="center" shape="61458.53,57516.99 61448.74,57486.23 61431.80,57450.54 61405.79,57407.87 61389.29,57385.52 61365.01,57357.87 61336.61,57329.77 61278.88,57281.76 61228.46,57246.37 61167.15,57211.79">
        <lane id="57379607.0.403_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="431.86" shape="61456.96,57517.49 61447.20,57486.84 61430.35,57451.33 61404.42,57408.79 61388.00,57386.56 61363.81,57359.00 61335.50,57330.99 61277.88,57283.07 61227.58,57247.77 61167.65,57213.96"/>
        <lane id="57379607.0.403_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="431.86" shape="61460.10,57516.49 61450.28,57485.62 61433.25,57449.75 61407.16,57406.95 61390.58,57384.48 61366.21,57356.74 61337.72,57328.55 61279.88,57280.45 61229.34,57244.97 61169.27,57211.09"/>
    </edge>
    <edge id="57379607.836" from="gneJ164" to="553497178" priority="13" type="highway.motorway" spreadType="center" shape="61167.15,57211.79 61149.26,57201.70 61057.17,57160.28 61046.10,57154.15">
        <lane id="57379607.836_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="119.02" shape="61165.84,57211.05 61149.26,57201.70 61058.08,57160.69"/>
    </edge>
    <edge id="58177295#0.198.0" from="gneJ195" to="gneJ354" priority="12" type="highway.motorway_link" spreadType="center" shape="53891.71,51555.58 53883.68,51550.74 53848.28,51501.70 53817.33,51462.12 53777.81,51421.15 53735.65,51383.15 53730.27,51378.44">
        <lane id="58177295#0.198.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="228.93" shape="53882.14,51548.61 53848.28,51501.70 53817.33,51462.12 53777.81,51421.15 53735.65,51383.15 53730.27,51378.44"/>
    </edge>
    <edge id="58177295#0.198.240" from="gneJ354" to="721619896" priority="12" type="highway.motorway_link" spreadType="center" shape="53730.27,51378.44 53689.66,51342.89 53640.01,51298.51">
        <lane id="58177295#0.198.240_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="120.57" shape="53730.27,51378.44 53689.66,51342.89 53640.01,51298.51"/>
    </edge>
    <edge id="58177305#2.603" from="gneJ212" to="2433743181" priority="13" type="highway.motorway" spreadType="center" shape="51254.13,48358.77 51218.12,48319.69 51171.97,48274.24 51103.23,48204.65">
        <lane id="58177305#2.603_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="220.54" shape="51255.98,48365.64 51215.75,48321.99 51169.64,48276.58 51101.94,48208.04"/>
        <lane id="58177305#2.603_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="220.54" shape="51258.40,48363.41 51218.12,48319.69 51171.97,48274.24 51104.28,48205.72"/>
        <lane id="58177305#2.603_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="220.54" shape="51260.83,48361.17 51220.49,48317.39 51174.30,48271.90 51106.63,48203.40"/>
    </edge>
    <edge id="58177305#2.82" from="gneJ206" to="gneJ212" priority="13" type="highway.motorway" spreadType="center" shape="51581.91,48706.52 51575.55,48699.90 51254.13,48358.77">
        <lane id="58177305#2.82_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="455.23" shape="51574.30,48700.98 51262.11,48369.64"/>
        <lane id="58177305#2.82_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="455.23" shape="51576.68,48698.70 51264.51,48367.38"/>
    </edge>
    <edge id="58177305#3" from="2433743181" to="673442096" priority="13" type="highway.motorway" spreadType="center" shape="51103.23,48204.65 50920.33,48019.48 50860.62,47967.87 50790.51,47918.62 50728.16,47883.48 50634.07,47839.70 50538.98,47809.20 50351.33,47763.16 50260.21,47738.40 50197.24,47716.53 50131.12,47690.26 50087.27,47669.30 50053.16,47650.64 50008.31,47624.18 49960.12,47592.22 49922.98,47564.11 49861.36,47511.02 49778.24,47432.97 49613.24,47272.40 49291.07,46964.42 49246.30,46922.88">
        <lane id="58177305#3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2298.86" shape="51101.00,48204.74 50919.20,48020.69 50859.60,47969.17 50789.63,47920.02 50727.41,47884.95 50633.47,47841.24 50538.53,47810.79 50350.92,47764.76 50259.72,47739.98 50196.66,47718.08 50130.46,47691.77 50086.52,47670.77 50052.34,47652.07 50007.43,47625.58 49959.17,47593.57 49921.94,47565.39 49860.26,47512.25 49777.10,47434.16 49612.09,47273.59 49289.94,46965.62 49246.27,46925.10"/>
        <lane id="58177305#3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2298.86" shape="51103.35,48202.42 50921.46,48018.27 50861.64,47966.57 50791.39,47917.22 50728.91,47882.01 50634.67,47838.16 50539.43,47807.61 50351.74,47761.56 50260.70,47736.82 50197.82,47714.98 50131.78,47688.75 50088.02,47667.83 50053.98,47649.21 50009.19,47622.78 49961.07,47590.87 49924.02,47562.83 49862.46,47509.79 49779.38,47431.78 49614.39,47271.21 49292.20,46963.22 49248.51,46922.68"/>
    </edge>
    <edge id="58177305#4.0" from="673442096" to="gneJ218" priority="13" type="highway.motorway" spreadType="center">
        <lane id="58177305#4.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="115.91" shape="49242.93,46924.21 49159.70,46843.54"/>
        <lane id="58177305#4.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="115.91" shape="49245.23,46921.84 49162.00,46841.17"/>
        <lane id="58177305#4.0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="115.91" shape="49247.53,46919.47 49164.30,46838.80"/>
    </edge>
    <edge id="58177305#4.130" from="gneJ218" to="gneJ224" priority="13" type="highway.motorway" spreadType="center" shape="49163.70,46842.82 49133.44,46812.88 48964.23,46650.59 48822.62,46528.12 48810.01,46517.90">
        <lane id="58177305#4.130_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="461.20" shape="49156.59,46838.11 49132.29,46814.06 48963.12,46651.81 48821.56,46529.39 48817.44,46526.05"/>
        <lane id="58177305#4.130_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="461.20" shape="49158.91,46835.76 49134.59,46811.70 48965.34,46649.37 48823.68,46526.85 48819.52,46523.48"/>
    </edge>
    <edge id="58177305#4.618" from="gneJ224" to="40116658" priority="13" type="highway.motorway" spreadType="center" shape="48810.01,46517.90 48675.56,46408.72 48622.57,46366.96">
        <lane id="58177305#4.618_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="243.40" shape="48811.22,46523.13 48673.50,46411.30 48621.70,46370.48"/>
        <lane id="58177305#4.618_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="243.40" shape="48813.30,46520.57 48675.56,46408.72 48623.75,46367.89"/>
        <lane id="58177305#4.618_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="243.40" shape="48815.38,46518.01 48677.62,46406.14 48625.79,46365.30"/>
    </edge>
    <edge id="58177305#5.0.0.0" from="40116658" to="gneJ356" priority="13" type="highway.motorway" spreadType="center" shape="48622.57,46366.96 48527.40,46293.00 48423.49,46218.17 48272.71,46118.51 48212.36,46077.62 48158.90,46037.97 48120.65,46005.89 48096.69,45983.75 48058.11,45947.02 48007.56,45893.05 47970.99,45849.54 47899.57,45758.31 47823.29,45664.17 47724.65,45575.98 47558.53,45436.52">
        <lane id="58177305#5.0.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1420.11" shape="48620.37,46367.34 48526.41,46294.32 48422.55,46219.53 48271.79,46119.88 48211.41,46078.97 48157.88,46039.27 48119.56,46007.13 48095.56,45984.95 48056.94,45948.18 48006.33,45894.15 47969.71,45850.58 47898.28,45759.34 47822.09,45665.31 47723.57,45577.23 47557.47,45437.78"/>
        <lane id="58177305#5.0.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1420.11" shape="48622.40,46364.74 48528.39,46291.68 48424.43,46216.81 48273.63,46117.14 48213.31,46076.27 48159.92,46036.67 48121.74,46004.65 48097.82,45982.55 48059.28,45945.86 48008.79,45891.95 47972.27,45848.50 47900.86,45757.28 47824.49,45663.03 47725.73,45574.73 47559.59,45435.26"/>
    </edge>
    <edge id="58177305#5.0.0.1421" from="gneJ356" to="gneJ275" priority="13" type="highway.motorway" spreadType="center" shape="47558.53,45436.52 47538.61,45419.79 47371.25,45281.46 47120.14,45055.56">
        <lane id="58177305#5.0.0.1421_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="580.91" shape="47557.47,45437.78 47537.55,45421.06 47370.17,45282.71 47119.04,45056.79"/>
        <lane id="58177305#5.0.0.1421_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="580.91" shape="47559.59,45435.26 47539.67,45418.52 47372.33,45280.21 47121.24,45054.33"/>
    </edge>
    <edge id="58177305#5.0.2002" from="gneJ275" to="gneJ276" priority="13" type="highway.motorway" spreadType="center">
        <lane id="58177305#5.0.2002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="134.99" shape="47119.04,45056.79 47018.68,44966.51"/>
        <lane id="58177305#5.0.2002_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="134.99" shape="47121.24,45054.33 47020.88,44964.05"/>
    </edge>
    <edge id="58177305#5.0.2137" from="gneJ276" to="gneJ231" priority="13" type="highway.motorway" spreadType="center">
        <lane id="58177305#5.0.2137_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="278.29" shape="47018.46,44966.31 46811.00,44780.82"/>
        <lane id="58177305#5.0.2137_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="278.29" shape="47020.66,44963.85 46813.20,44778.36"/>
    </edge>
    <edge id="58177305#5.2434" from="gneJ231" to="gneJ230" priority="13" type="highway.motorway" spreadType="center" shape="46810.98,44778.59 46754.63,44728.90 46707.77,44700.24">
        <lane id="58177305#5.2434_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.91" shape="46807.67,44780.07 46752.66,44731.57 46704.04,44701.83"/>
        <lane id="58177305#5.2434_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="130.91" shape="46809.86,44777.60 46754.63,44728.90 46705.77,44699.01"/>
        <lane id="58177305#5.2434_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="130.91" shape="46812.04,44775.12 46756.60,44726.23 46707.49,44696.20"/>
    </edge>
    <edge id="58177305#6.243" from="gneJ235" to="gneJ237" priority="13" type="highway.motorway" spreadType="center" shape="46542.83,44619.18 46487.68,44601.77 46441.68,44587.76 46396.05,44578.06">
        <lane id="58177305#6.243_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="152.47" shape="46543.17,44622.75 46486.70,44604.92 46440.85,44590.96 46396.83,44581.60"/>
        <lane id="58177305#6.243_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="152.47" shape="46544.17,44619.60 46487.68,44601.77 46441.68,44587.76 46397.52,44578.37"/>
        <lane id="58177305#6.243_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="152.47" shape="46545.16,44616.45 46488.66,44598.62 46442.51,44584.56 46398.20,44575.14"/>
    </edge>
    <edge id="58177305#6.54" from="gneJ230" to="gneJ235" priority="13" type="highway.motorway" spreadType="center" shape="46707.77,44700.24 46637.91,44657.50 46560.40,44624.67 46542.83,44619.18">
        <lane id="58177305#6.54_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="168.71" shape="46699.68,44697.22 46637.15,44658.97 46559.83,44626.22 46549.30,44622.93"/>
        <lane id="58177305#6.54_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="168.71" shape="46701.40,44694.41 46638.67,44656.03 46560.97,44623.12 46550.28,44619.78"/>
    </edge>
    <edge id="58177305#7.94" from="gneJ237" to="28924109" priority="13" type="highway.motorway" spreadType="center" shape="46396.05,44578.06 46365.76,44571.62 46236.23,44558.56 46035.74,44541.97 45813.22,44522.67 45727.15,44510.95 45645.13,44494.93 45564.30,44471.40 45507.04,44450.14 45458.45,44428.19">
        <lane id="58177305#7.94_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="953.20" shape="46394.24,44579.36 46365.50,44573.25 46236.08,44560.20 46035.60,44543.61 45813.04,44524.31 45726.88,44512.58 45644.74,44496.54 45563.78,44472.97 45506.41,44451.67 45457.77,44429.69"/>
        <lane id="58177305#7.94_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="953.20" shape="46394.93,44576.13 46366.02,44569.99 46236.38,44556.92 46035.88,44540.33 45813.40,44521.03 45727.42,44509.32 45645.52,44493.32 45564.82,44469.83 45507.67,44448.61 45459.13,44426.69"/>
    </edge>
    <edge id="62830645#1.119" from="gneJ124" to="gneJ318" priority="13" type="highway.motorway" spreadType="center" shape="68299.56,65510.23 68283.21,65496.38 68178.72,65410.12 68170.87,65403.64 68152.45,65390.16 68088.52,65343.39">
        <lane id="62830645#1.119_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="245.45" shape="68280.40,65496.20 68177.67,65411.39 68169.86,65404.94 68151.48,65391.49 68087.55,65344.72"/>
        <lane id="62830645#1.119_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="245.45" shape="68282.53,65493.68 68179.77,65408.85 68171.88,65402.34 68153.42,65388.83 68089.49,65342.06"/>
    </edge>
    <edge id="62830645#1.275.0.48.0" from="gneJ124" to="gneJ366" priority="13" type="highway.motorway" spreadType="center" shape="68299.56,65510.23 68278.41,65499.07 68174.31,65414.20">
        <lane id="62830645#1.275.0.48.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="117.37" shape="68274.18,65495.62 68183.21,65421.45"/>
    </edge>
    <edge id="62830645#1.275.0.48.157" from="gneJ366" to="gneJ367" priority="13" type="highway.motorway" spreadType="center" shape="68174.31,65414.20 68071.50,65338.31">
        <lane id="62830645#1.275.0.48.157_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="124.22" shape="68172.86,65413.13 68072.92,65339.36"/>
    </edge>
    <edge id="62830645#1.275.0.48.287" from="gneJ367" to="gneJ370" priority="13" type="highway.motorway" spreadType="center" shape="68071.50,65338.31 68015.55,65297.28 67960.20,65260.39">
        <lane id="62830645#1.275.0.48.287_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="115.16" shape="68062.88,65331.99 68015.55,65297.28 67968.56,65265.96"/>
    </edge>
    <edge id="62830645#1.275.0.48.421" from="gneJ370" to="gneJ129" priority="13" type="highway.motorway" spreadType="center" shape="67960.20,65260.39 67892.85,65214.28 67885.13,65201.56">
        <lane id="62830645#1.275.0.48.421_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="79.81" shape="67958.72,65259.38 67892.87,65214.29"/>
    </edge>
    <edge id="62830645#1.275.112" from="gneJ318" to="gneJ129" priority="13" type="highway.motorway" spreadType="center" shape="68088.52,65343.39 68075.53,65333.89 68019.61,65292.98 67963.96,65255.66 67926.89,65230.80 67896.60,65210.53 67885.13,65201.56">
        <lane id="62830645#1.275.112_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="233.41" shape="68087.55,65344.72 68074.56,65335.22 68018.66,65294.33 67963.04,65257.03 67925.97,65232.17 67895.63,65211.86"/>
        <lane id="62830645#1.275.112_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="233.41" shape="68089.49,65342.06 68076.50,65332.56 68020.56,65291.63 67964.88,65254.29 67927.81,65229.43 67897.66,65209.26"/>
    </edge>
    <edge id="62830645#1.634" from="gneJ129" to="2442968027" priority="13" type="highway.motorway" spreadType="center" shape="67885.13,65201.56 67836.61,65163.65 67789.23,65119.55 67756.15,65085.46">
        <lane id="62830645#1.634_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="179.62" shape="67888.55,65208.42 67834.47,65166.16 67786.92,65121.91 67754.55,65088.55"/>
        <lane id="62830645#1.634_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="179.62" shape="67890.58,65205.82 67836.61,65163.65 67789.23,65119.55 67756.92,65086.25"/>
        <lane id="62830645#1.634_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="179.62" shape="67892.61,65203.22 67838.75,65161.14 67791.54,65117.19 67759.29,65083.96"/>
    </edge>
    <edge id="62830645#2.0.0" from="2442968027" to="gneJ319" priority="13" type="highway.motorway" spreadType="center" shape="67756.15,65085.46 67740.15,65064.18 67719.58,65039.90 67695.64,65005.15 67663.46,64955.55 67635.37,64902.23 67619.27,64866.69 67602.37,64826.08 67559.36,64706.52 67527.56,64634.28 67496.13,64572.30 67454.21,64508.84 67404.62,64449.42 67395.07,64440.39 67333.67,64382.34 67293.52,64349.88 67222.20,64303.10 67178.74,64277.77 67098.70,64242.52 67022.29,64214.65 66984.58,64200.89 66922.82,64176.09 66887.74,64158.85 66862.96,64144.69 66822.85,64119.63 66781.29,64090.82 66733.54,64053.33 66686.68,64009.42 66636.52,63955.11 66588.78,63890.69 66575.43,63868.20 66562.40,63844.39 66552.95,63826.69 66546.87,63815.19 66510.99,63753.82 66478.44,63702.39 66463.74,63678.35 66442.73,63649.37 66398.34,63592.14 66340.82,63528.27 66282.00,63473.53 66247.18,63444.36 66186.59,63399.70 66107.77,63336.92 66068.56,63302.62 66028.32,63263.39 65997.26,63228.50 65971.95,63200.39 65939.61,63155.99 65909.48,63112.35 65885.18,63071.43 65863.85,63030.76 65848.84,62998.81 65815.61,62922.87 65799.92,62879.44 65784.17,62829.42 65763.79,62763.81 65734.14,62671.33 65699.13,62594.24 65670.11,62539.95 65641.22,62491.04 65597.21,62430.70 65559.07,62383.21 65518.06,62339.33 65470.31,62298.13">
        <lane id="62830645#2.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3716.93" shape="67754.17,65085.57 67738.86,65065.21 67718.27,65040.90 67694.27,65006.07 67662.04,64956.39 67633.89,64902.96 67617.76,64867.35 67600.83,64826.68 67557.83,64707.13 67526.07,64634.99 67494.70,64573.13 67452.88,64509.83 67403.42,64450.55 67393.94,64441.59 67332.58,64383.58 67292.55,64351.21 67221.33,64304.50 67177.99,64279.24 67098.08,64244.05 67021.72,64216.20 66983.99,64202.43 66922.15,64177.60 66886.97,64160.31 66862.11,64146.11 66821.94,64121.01 66780.31,64092.15 66732.46,64054.58 66685.51,64010.58 66635.25,63956.16 66587.40,63891.60 66574.00,63869.02 66560.95,63845.17 66551.49,63827.46 66545.43,63815.99 66509.58,63754.68 66477.04,63703.26 66462.37,63679.27 66441.41,63650.36 66397.07,63593.20 66339.64,63529.43 66280.91,63474.77 66246.16,63445.66 66185.59,63401.01 66106.71,63338.19 66067.44,63303.83 66027.13,63264.53 65996.03,63229.60 65970.67,63201.43 65938.26,63156.94 65908.09,63113.24 65883.74,63072.23 65862.37,63031.49 65847.34,62999.49 65814.08,62923.48 65798.36,62879.97 65782.60,62829.91 65762.22,62764.31 65732.60,62671.93 65697.65,62594.97 65668.67,62540.76 65639.84,62491.95 65595.90,62431.70 65557.82,62384.29 65516.92,62340.52 65469.23,62299.38"/>
        <lane id="62830645#2.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3716.93" shape="67756.80,65083.58 67741.44,65063.15 67720.89,65038.90 67697.01,65004.23 67664.88,64954.71 67636.85,64901.50 67620.78,64866.03 67603.91,64825.48 67560.89,64705.91 67529.05,64633.57 67497.56,64571.47 67455.54,64507.85 67405.82,64448.29 67396.20,64439.19 67334.76,64381.10 67294.49,64348.55 67223.07,64301.70 67179.49,64276.30 67099.32,64240.99 67022.86,64213.10 66985.17,64199.35 66923.49,64174.58 66888.51,64157.39 66863.81,64143.27 66823.76,64118.25 66782.27,64089.49 66734.62,64052.08 66687.85,64008.26 66637.79,63954.06 66590.16,63889.78 66576.86,63867.38 66563.85,63843.61 66554.41,63825.92 66548.31,63814.39 66512.40,63752.96 66479.84,63701.52 66465.11,63677.43 66444.05,63648.38 66399.61,63591.08 66342.00,63527.11 66283.09,63472.29 66248.20,63443.06 66187.59,63398.39 66108.83,63335.65 66069.68,63301.41 66029.51,63262.25 65998.49,63227.40 65973.23,63199.35 65940.96,63155.04 65910.87,63111.46 65886.62,63070.63 65865.33,63030.03 65850.34,62998.13 65817.14,62922.26 65801.48,62878.91 65785.74,62828.93 65765.36,62763.31 65735.68,62670.73 65700.61,62593.51 65671.55,62539.14 65642.60,62490.13 65598.52,62429.70 65560.32,62382.13 65519.20,62338.14 65471.39,62296.88"/>
    </edge>
    <edge id="62830645#2.0.3718" from="gneJ319" to="gneJ138" priority="13" type="highway.motorway" spreadType="center">
        <lane id="62830645#2.0.3718_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="40.17" shape="65469.23,62299.38 65438.81,62273.14"/>
        <lane id="62830645#2.0.3718_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="40.17" shape="65471.39,62296.88 65440.97,62270.64"/>
    </edge>
    <edge id="62830645#2.3770" from="gneJ138" to="13829322" priority="13" type="highway.motorway" spreadType="center">
        <lane id="62830645#2.3770_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="78.86" shape="65435.85,62272.90 65372.18,62226.37"/>
        <lane id="62830645#2.3770_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="78.86" shape="65437.80,62270.23 65374.13,62223.71"/>
        <lane id="62830645#2.3770_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="78.86" shape="65439.75,62267.57 65376.07,62221.04"/>
    </edge>
    <edge id="63073289.0" from="13829322" to="gneJ269" priority="12" type="highway.motorway_link" spreadType="center" shape="65376.13,62225.17 65367.35,62225.18 65278.81,62164.14">
        <lane id="63073289.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="106.89" shape="65366.93,62224.89 65278.93,62164.23"/>
    </edge>
    <edge id="63073289.116.0" from="gneJ269" to="gneJ320" priority="12" type="highway.motorway_link" spreadType="center" shape="65278.81,62164.14 65273.48,62160.47 65262.28,62156.45 65252.44,62153.90 65239.47,62155.28 65230.21,62159.08 65220.46,62166.05">
        <lane id="63073289.116.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="63.27" shape="65278.69,62164.05 65273.48,62160.47 65262.28,62156.45 65252.44,62153.90 65239.47,62155.28 65230.21,62159.08 65220.58,62165.96"/>
    </edge>
    <edge id="63073289.116.63" from="gneJ320" to="2442968067" priority="12" type="highway.motorway_link" spreadType="center" shape="65220.46,62166.05 65218.73,62167.29 65212.21,62175.83 65207.11,62183.47 65203.88,62191.85 65203.69,62196.31 65203.99,62202.98 65205.07,62214.38 65214.04,62236.84 65223.09,62253.72 65230.45,62263.43 65238.85,62267.36 65255.52,62273.62">
        <lane id="63073289.116.63_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="136.08" shape="65220.34,62166.14 65218.73,62167.29 65212.21,62175.83 65207.11,62183.47 65203.88,62191.85 65203.69,62196.31 65203.99,62202.98 65205.07,62214.38 65214.04,62236.84 65223.09,62253.72 65230.45,62263.43 65238.85,62267.36 65255.52,62273.62"/>
    </edge>
    <edge id="63073290.0.0" from="3023712055" to="gneJ321" priority="12" type="highway.motorway_link" spreadType="center" shape="65241.56,62296.03 65239.21,62287.35 65236.30,62277.59 65215.65,62248.63 65200.30,62217.05 65190.89,62168.89 65184.44,62139.64 65182.21,62134.36">
        <lane id="63073290.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="174.46" shape="65241.56,62296.03 65239.21,62287.35 65236.30,62277.59 65215.65,62248.63 65200.30,62217.05 65190.89,62168.89 65184.44,62139.64 65182.27,62134.50"/>
    </edge>
    <edge id="63073290.0.174" from="gneJ321" to="gneJ140" priority="12" type="highway.motorway_link" spreadType="center" shape="65182.21,62134.36 65175.23,62117.87 65165.00,62100.08 65152.60,62084.12 65108.81,62047.77 65105.45,62039.66">
        <lane id="63073290.0.174_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="114.50" shape="65182.15,62134.22 65175.23,62117.87 65165.00,62100.08 65152.60,62084.12 65109.50,62048.35"/>
    </edge>
    <edge id="63717386" from="787979812" to="787979809" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="63717386_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="118.58" shape="54732.35,54484.81 54690.32,54373.93"/>
    </edge>
    <edge id="69146153.0" from="2462939999" to="gneJ4" priority="12" type="highway.motorway_link" spreadType="center" shape="104398.19,90901.78 104376.63,90900.07 104366.74,90901.22 104359.87,90903.86 104354.16,90906.99 104346.72,90913.35 104342.80,90919.79 104340.31,90925.58 104338.50,90932.31 104338.32,90939.32 104338.63,90945.63 104340.54,90953.63 104343.68,90959.55 104347.26,90966.65 104352.24,90973.80 104358.81,90980.48 104368.77,90988.24 104377.83,90992.21 104388.82,90993.89 104398.49,90992.25 104409.14,90988.56 104416.55,90983.12 104421.63,90977.18 104424.03,90971.55">
        <lane id="69146153.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="195.44" shape="104385.48,90900.77 104376.63,90900.07 104366.74,90901.22 104359.87,90903.86 104354.16,90906.99 104346.72,90913.35 104342.80,90919.79 104340.31,90925.58 104338.50,90932.31 104338.32,90939.32 104338.63,90945.63 104340.54,90953.63 104343.68,90959.55 104347.26,90966.65 104352.24,90973.80 104358.81,90980.48 104368.77,90988.24 104377.83,90992.21 104388.82,90993.89 104398.49,90992.25 104409.14,90988.56 104416.55,90983.12 104421.63,90977.18 104424.03,90971.55"/>
    </edge>
    <edge id="69146156.0" from="829440931" to="gneJ285" priority="12" type="highway.motorway_link" spreadType="center" shape="104559.97,90943.23 104532.13,90942.10 104517.07,90943.83 104502.21,90946.72 104492.50,90949.98 104483.00,90954.18 104474.20,90959.10 104465.76,90964.65">
        <lane id="69146156.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="74.50" shape="104535.66,90942.24 104532.13,90942.10 104517.07,90943.83 104502.21,90946.72 104492.50,90949.98 104483.00,90954.18 104474.20,90959.10 104465.89,90964.57"/>
    </edge>
    <edge id="69146156.98" from="gneJ285" to="409723905" priority="12" type="highway.motorway_link" spreadType="center" shape="104465.76,90964.65 104463.93,90965.85 104454.53,90975.44 104442.45,90989.16 104435.61,90999.97 104429.86,91013.62 104423.79,91031.47 104416.94,91048.63">
        <lane id="69146156.98_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="98.68" shape="104465.63,90964.73 104463.93,90965.85 104454.53,90975.44 104442.45,90989.16 104435.61,90999.97 104429.86,91013.62 104423.79,91031.47 104416.94,91048.63"/>
    </edge>
    <edge id="73434621.0.0" from="495554246" to="gneJ308" priority="12" type="highway.motorway_link" spreadType="center" shape="80042.82,71866.64 80053.86,71856.82 80066.92,71840.94 80075.29,71824.25 80080.08,71809.37 80081.58,71795.11 80082.38,71779.90 80082.57,71760.70 80080.92,71739.35 80075.23,71709.48 80068.99,71683.34 80060.06,71661.36 80052.01,71642.20 80050.57,71639.63">
        <lane id="73434621.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="244.56" shape="80042.82,71866.64 80053.86,71856.82 80066.92,71840.94 80075.29,71824.25 80080.08,71809.37 80081.58,71795.11 80082.38,71779.90 80082.57,71760.70 80080.92,71739.35 80075.23,71709.48 80068.99,71683.34 80060.06,71661.36 80052.01,71642.20 80050.57,71639.63"/>
    </edge>
    <edge id="73434621.0.244" from="gneJ308" to="4468994350" priority="12" type="highway.motorway_link" spreadType="center" shape="80050.57,71639.63 80039.12,71619.19 80024.79,71596.85 79997.99,71564.64 79989.53,71557.28 79985.53,71544.93">
        <lane id="73434621.0.244_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="105.69" shape="80050.57,71639.63 80039.12,71619.19 80024.79,71596.85 79997.99,71564.64 79989.53,71557.28 79988.73,71554.80"/>
    </edge>
    <edge id="74527714#1.0" from="880781341" to="gneJ56" priority="12" type="highway.motorway_link" spreadType="center" shape="96296.64,85637.89 96263.71,85596.82 96208.91,85540.72 96142.77,85482.81 96071.49,85418.37 96059.36,85407.00 96042.37,85390.92 96033.20,85380.42">
        <lane id="74527714#1.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="351.03" shape="96285.38,85623.85 96263.71,85596.82 96208.91,85540.72 96142.77,85482.81 96071.49,85418.37 96059.36,85407.00 96042.37,85390.92 96033.20,85380.42"/>
    </edge>
    <edge id="74527717.0" from="880781341" to="gneJ292" priority="12" type="highway.motorway_link" spreadType="center" shape="96296.64,85637.89 96283.16,85626.50 96271.56,85620.38 96258.26,85617.02 96246.62,85617.56 96244.18,85618.52">
        <lane id="74527717.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="40.76" shape="96282.85,85626.34 96271.56,85620.38 96258.26,85617.02 96246.62,85617.56 96244.18,85618.52"/>
    </edge>
    <edge id="74527717.58" from="gneJ292" to="1111511900" priority="12" type="highway.motorway_link" spreadType="center" shape="96244.18,85618.52 96237.96,85620.97 96230.21,85626.05 96222.49,85634.17 96217.91,85643.99 96215.94,85652.95 96216.31,85661.84 96218.80,85670.32 96223.40,85679.09 96228.54,85685.41 96237.91,85691.25 96251.75,85696.85 96276.58,85703.98">
        <lane id="74527717.58_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="11.11" length="134.75" shape="96244.18,85618.52 96237.96,85620.97 96230.21,85626.05 96222.49,85634.17 96217.91,85643.99 96215.94,85652.95 96216.31,85661.84 96218.80,85670.32 96223.40,85679.09 96228.54,85685.41 96237.91,85691.25 96251.75,85696.85 96276.58,85703.98"/>
    </edge>
    <edge id="74527729.0" from="407837860" to="gneJ290" priority="12" type="highway.motorway_link" spreadType="center" shape="96468.06,85875.86 96449.36,85862.77 96433.71,85854.21 96412.75,85846.80 96401.44,85844.61">
        <lane id="74527729.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="59.95" shape="96456.33,85867.65 96449.36,85862.77 96433.71,85854.21 96412.75,85846.80 96401.59,85844.64"/>
    </edge>
    <edge id="74527729.74" from="gneJ290" to="248033161" priority="12" type="highway.motorway_link" spreadType="center" shape="96401.44,85844.61 96391.36,85842.65 96364.54,85839.91 96345.35,85836.87 96331.14,85832.31 96316.29,85824.83 96304.27,85816.82 96295.20,85808.29 96283.59,85793.28 96264.16,85763.42 96251.61,85746.31 96240.17,85733.99 96229.19,85726.24 96217.26,85719.41 96203.67,85713.35 96165.20,85701.08">
        <lane id="74527729.74_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="290.03" shape="96401.29,85844.58 96391.36,85842.65 96364.54,85839.91 96345.35,85836.87 96331.14,85832.31 96316.29,85824.83 96304.27,85816.82 96295.20,85808.29 96283.59,85793.28 96264.16,85763.42 96251.61,85746.31 96240.17,85733.99 96229.19,85726.24 96217.26,85719.41 96203.67,85713.35 96165.20,85701.08"/>
    </edge>
    <edge id="95932353#1.331.0" from="gneJ5" to="gneJ291" priority="12" type="highway.motorway_link" spreadType="center" shape="96322.31,85745.84 96315.82,85747.36 96304.64,85753.41 96298.06,85762.96 96295.39,85771.78 96294.74,85783.58 96299.28,85795.38 96307.49,85805.28 96318.55,85813.97 96334.68,85821.84 96350.81,85825.04 96364.92,85824.68 96375.92,85820.70">
        <lane id="95932353#1.331.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="151.63" shape="96322.31,85745.84 96315.82,85747.36 96304.64,85753.41 96298.06,85762.96 96295.39,85771.78 96294.74,85783.58 96299.28,85795.38 96307.49,85805.28 96318.55,85813.97 96334.68,85821.84 96350.81,85825.04 96364.92,85824.68 96375.78,85820.75"/>
    </edge>
    <edge id="95932353#1.331.151" from="gneJ291" to="880781293" priority="12" type="highway.motorway_link" spreadType="center" shape="96375.92,85820.70 96378.89,85819.63 96386.33,85813.27 96390.45,85803.19 96392.69,85792.96 96389.89,85776.80">
        <lane id="95932353#1.331.151_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="41.94" shape="96376.06,85820.65 96378.89,85819.63 96386.33,85813.27 96390.45,85803.19 96392.69,85792.96 96391.36,85785.29"/>
    </edge>
    <edge id="99942330.0.0" from="553497237" to="gneJ341" priority="12" type="highway.motorway_link" spreadType="center" shape="61495.82,57774.54 61500.97,57790.41 61513.51,57807.24 61528.38,57818.60 61546.64,57825.29 61564.31,57826.24 61586.46,57821.64 61604.67,57807.24 61617.75,57789.90 61626.83,57760.75 61629.27,57731.73 61628.52,57699.40 61620.37,57659.10 61606.25,57621.94 61588.02,57590.34 61564.04,57557.12 61524.79,57509.48 61520.32,57504.28">
        <lane id="99942330.0.0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="479.98" shape="61497.39,57774.03 61502.46,57789.64 61514.70,57806.07 61529.18,57817.14 61546.98,57823.66 61564.18,57824.58 61585.74,57820.10 61603.48,57806.08 61616.26,57789.14 61625.20,57760.43 61627.62,57731.68 61626.87,57699.58 61618.78,57659.56 61604.75,57622.65 61586.63,57591.24 61562.73,57558.13 61523.53,57510.54 61519.07,57505.36"/>
        <lane id="99942330.0.0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="479.98" shape="61494.25,57775.05 61499.48,57791.18 61512.32,57808.41 61527.58,57820.06 61546.30,57826.92 61564.44,57827.90 61587.18,57823.18 61605.86,57808.40 61619.24,57790.66 61628.46,57761.07 61630.92,57731.78 61630.17,57699.22 61621.96,57658.64 61607.75,57621.23 61589.41,57589.44 61565.35,57556.11 61526.05,57508.42 61521.57,57503.20"/>
    </edge>
    <edge id="99942330.0.479" from="gneJ341" to="311066556" priority="12" type="highway.motorway_link" spreadType="center" shape="61520.32,57504.28 61502.17,57483.17 61463.53,57441.59">
        <lane id="99942330.0.479_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="83.12" shape="61519.07,57505.36 61500.94,57484.27 61463.33,57443.80"/>
        <lane id="99942330.0.479_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="83.12" shape="61521.57,57503.20 61503.40,57482.07 61465.75,57441.55"/>
    </edge>
    <edge id="99942334" from="28926614" to="28926617" priority="13" type="highway.motorway" spreadType="center" shape="61763.29,59618.79 61751.27,59591.33 61740.65,59558.79 61730.08,59521.60 61722.43,59478.94 61717.83,59437.86 61702.60,59316.23">
        <lane id="99942334_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="301.83" shape="61761.73,59619.34 61749.73,59591.92 61739.07,59559.27 61728.47,59521.97 61720.80,59479.18 61716.19,59438.05 61701.98,59324.55"/>
        <lane id="99942334_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="301.83" shape="61764.75,59618.01 61752.81,59590.74 61742.23,59558.31 61731.69,59521.23 61724.06,59478.70 61719.47,59437.67 61705.25,59324.14"/>
    </edge>
    <edge id="99942369" from="311066556" to="553497178" priority="12" type="highway.motorway_link" spreadType="center" shape="61463.53,57441.59 61378.65,57355.26 61309.01,57296.55 61234.51,57243.62 61161.56,57201.17 61058.36,57157.20 61046.10,57154.15">
        <lane id="99942369_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="497.63" shape="61462.49,57440.53 61378.65,57355.26 61309.01,57296.55 61234.51,57243.62 61161.56,57201.17 61059.29,57157.60"/>
    </edge>

    <junction id="1111511900" type="dead_end" x="96276.58" y="85703.98" incLanes="74527717.58_0" intLanes="" shape="96277.02,85702.44 96276.14,85705.52"/>
    <junction id="1155340687" type="dead_end" x="62517.44" y="60219.23" incLanes="" intLanes="" shape="62516.13,60218.31 62518.75,60220.15"/>
    <junction id="1172050849" type="dead_end" x="83522.09" y="74219.82" incLanes="" intLanes="" shape="83522.75,74218.36 83521.43,74221.28"/>
    <junction id="13829319" type="priority" x="62930.86" y="60484.43" incLanes="56250003#0_0 56250003#0_1" intLanes=":13829319_0_0 :13829319_0_1 :13829319_0_2" shape="62929.69,60487.81 62934.19,60483.12 62933.18,60479.86 62926.38,60486.92">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="13829322" type="zipper" x="65376.13" y="62225.17" incLanes="62830645#2.3770_0 62830645#2.3770_1 62830645#2.3770_2" intLanes=":13829322_0_0 :13829322_1_0 :13829322_1_1" shape="65371.23,62227.66 65377.02,62219.75 65370.92,62217.42 65367.12,62222.70 65367.02,62223.01 65366.85,62226.78">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="13829363" type="priority" x="72541.21" y="68065.29" incLanes="315895700_0 139457434#1_0 139457434#1_1" intLanes=":13829363_0_0 :13829363_1_0 :13829363_1_1" shape="72544.37,68074.50 72547.60,68072.70 72550.84,68066.96 72545.91,68062.25 72541.29,68070.89">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="13830113" type="zipper" x="73172.55" y="68493.59" incLanes="237111029#1.254_0 237111029#1.254_1" intLanes=":13830113_0_0 :13830113_1_0 :13830113_1_1" shape="73166.71,68492.63 73171.12,68487.85 73154.54,68474.27 73150.37,68479.26 73150.27,68479.39 73148.71,68482.23">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="13831448" type="dead_end" x="112537.14" y="92085.99" incLanes="" intLanes="" shape="112535.62,92086.48 112538.66,92085.50"/>
    <junction id="13832113" type="priority" x="64850.27" y="61868.47" incLanes="27146140#2_0 27146140#2_1" intLanes=":13832113_0_0 :13832113_0_1" shape="64848.57,61871.24 64852.15,61865.82 64851.78,61865.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="13832323" type="zipper" x="65012.35" y="61975.56" incLanes="27146140#1.301_0 27146140#1.301_1 27146140#1.301_2" intLanes=":13832323_0_0 :13832323_0_1" shape="65010.79,61980.44 65016.36,61972.38 65012.90,61972.03 65009.32,61977.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="13832464" type="priority" x="104255.17" y="90849.63" incLanes="238459511.0_0 238459514#1_0 238459514#1_1" intLanes=":13832464_0_0 :13832464_1_0 :13832464_1_1" shape="104257.12,90855.46 104258.31,90852.49 104257.38,90852.01 104259.41,90845.83 104257.03,90845.07 104254.29,90854.48">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="13832493" type="zipper" x="88263.23" y="77064.62" incLanes="237240602#1.5194_0 237240602#1.5194_1 237240602#1.5194_2" intLanes=":13832493_0_0 :13832493_1_0 :13832493_1_1" shape="88260.77,77069.43 88268.49,77063.39 88261.12,77056.52 88255.96,77060.47 88255.81,77060.60 88253.75,77063.11">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1449548071" type="dead_end" x="85572.43" y="75217.22" incLanes="" intLanes="" shape="85573.96,75216.76 85570.90,75217.68"/>
    <junction id="1449563811" type="dead_end" x="91760.34" y="80258.34" incLanes="5547191.117.548_0 5547191.117.548_1" intLanes="" shape="91757.14,80257.79 91763.54,80258.89"/>
    <junction id="1643711697" type="dead_end" x="61630.13" y="59582.71" incLanes="" intLanes="" shape="61631.51,59583.53 61628.75,59581.89"/>
    <junction id="185710725" type="dead_end" x="54704.77" y="54446.44" incLanes="" intLanes="" shape="54704.10,54444.98 54705.44,54447.90"/>
    <junction id="185710742" type="dead_end" x="54426.88" y="54524.69" incLanes="28323356.84_0" intLanes="" shape="54427.23,54526.25 54426.53,54523.13"/>
    <junction id="185779485" type="dead_end" x="54695.16" y="54438.34" incLanes="136460612.57_0" intLanes="" shape="54694.92,54436.76 54695.40,54439.92"/>
    <junction id="185779496" type="dead_end" x="54468.58" y="54498.13" incLanes="" intLanes="" shape="54469.19,54499.61 54467.97,54496.65"/>
    <junction id="204897379" type="dead_end" x="115832.23" y="97435.12" incLanes="" intLanes="" shape="115835.27,97433.98 115829.19,97436.26"/>
    <junction id="204897487" type="zipper" x="115351.92" y="95939.79" incLanes="57377951.1310_0 57377951.1310_1 57377951.1310_2" intLanes=":204897487_0_0 :204897487_1_0 :204897487_1_1" shape="115349.68,95946.92 115358.67,95943.01 115356.46,95937.49 115350.58,95940.25 115349.92,95940.25 115347.08,95941.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2148885169" type="dead_end" x="61613.87" y="58864.59" incLanes="" intLanes="" shape="61615.22,58865.45 61612.52,58863.73"/>
    <junction id="231212829" type="priority" x="115205.81" y="95678.18" incLanes="122719876_0 122719876_1 122719876_2" intLanes=":231212829_0_0 :231212829_0_1 :231212829_2_0 :231212829_2_1" shape="115202.46,95682.14 115210.89,95677.15 115209.49,95674.45 115203.89,95677.75 115202.37,95677.38 115200.48,95679.96">
        <request index="0" response="0000" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="241897724" type="priority" x="112863.51" y="92206.31" incLanes="22567077.43_0" intLanes=":241897724_0_0" shape="112863.50,92207.91 112863.62,92204.71 112863.43,92204.71">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="241897732" type="dead_end" x="112533.01" y="92086.91" incLanes="183200204_0" intLanes="" shape="112531.48,92087.38 112534.54,92086.44"/>
    <junction id="2433743181" type="zipper" x="51103.23" y="48204.65" incLanes="58177305#2.603_0 58177305#2.603_1 58177305#2.603_2" intLanes=":2433743181_0_0 :2433743181_0_1" shape="51100.80,48209.16 51107.77,48202.27 51104.49,48201.30 51099.86,48205.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2433743243" type="zipper" x="53232.40" y="50824.82" incLanes="235292745#1.1024_0 235292745#1.1024_1 235292745#1.1024_2" intLanes=":2433743243_0_0 :2433743243_0_1" shape="53230.35,50829.51 53236.72,50822.07 53233.45,50821.40 53229.13,50826.26">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2433743304" type="zipper" x="59461.46" y="56569.52" incLanes="235292746#1.490_0 235292746#1.490_1 235292746#1.490_2" intLanes=":2433743304_0_0 :2433743304_0_1" shape="59460.20,56574.48 59465.23,56566.06 59461.73,56565.97 59458.62,56571.67">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2433743491" type="zipper" x="55621.43" y="56315.97" incLanes="43734919#1.608_0 43734919#1.608_1 43734919#1.608_2" intLanes=":2433743491_0_0 :2433743491_0_1" shape="55618.96,56320.45 55625.96,56313.60 55622.83,56312.69 55618.04,56317.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2433743499" type="zipper" x="54559.52" y="53988.87" incLanes="43734938#2.817_0 43734938#2.817_1 43734938#2.817_2" intLanes=":2433743499_0_0 :2433743499_0_1" shape="54555.35,53991.85 54564.64,53988.74 54562.13,53986.42 54555.96,53988.48">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2442968027" type="zipper" x="67756.15" y="65085.46" incLanes="62830645#1.634_0 62830645#1.634_1 62830645#1.634_2" intLanes=":2442968027_0_0 :2442968027_0_1" shape="67753.40,65089.67 67760.44,65082.84 67758.08,65082.62 67752.89,65086.53">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2442968037" type="dead_end" x="68091.75" y="65433.42" incLanes="" intLanes="" shape="68090.15,65433.49 68093.35,65433.35"/>
    <junction id="2442968046" type="zipper" x="70375.27" y="67312.82" incLanes="27146231#1.389_0 27146231#1.389_1 27146231#1.389_2" intLanes=":2442968046_0_0 :2442968046_0_1" shape="70375.63,67317.92 70377.77,67308.36 70374.68,67309.30 70373.02,67315.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2442968067" type="dead_end" x="65255.52" y="62273.62" incLanes="63073289.116.63_0" intLanes="" shape="65256.08,62272.12 65254.96,62275.12"/>
    <junction id="2442968139" type="dead_end" x="68102.40" y="65408.30" incLanes="27146259.50_0" intLanes="" shape="68101.32,65407.12 68103.48,65409.48"/>
    <junction id="2450600561" type="zipper" x="80400.57" y="71838.02" incLanes="23024319#1.3604_0 23024319#1.3604_1 23024319#1.3604_2" intLanes=":2450600561_0_0 :2450600561_1_0 :2450600561_1_1" shape="80391.14,71837.61 80396.59,71829.46 80387.64,71826.02 80384.02,71831.43 80383.85,71831.82 80383.02,71834.91">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2450600835" type="priority" x="78491.00" y="70552.53" incLanes="34167770.305_0 237111040#1.236.1222_0 237111040#1.236.1222_1" intLanes=":2450600835_0_0 :2450600835_1_0 :2450600835_1_1" shape="78496.55,70564.47 78499.30,70562.76 78499.71,70562.35 78503.36,70556.97 78498.55,70551.80 78492.97,70559.86">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2450632584" type="dead_end" x="80106.19" y="71922.51" incLanes="41473809.142_0" intLanes="" shape="80107.38,71923.57 80105.00,71921.45"/>
    <junction id="2451789443" type="dead_end" x="91552.46" y="81609.68" incLanes="41278400.121_0" intLanes="" shape="91553.82,81610.52 91551.10,81608.84"/>
    <junction id="2451789619" type="dead_end" x="91573.55" y="81511.10" incLanes="46916758.263.45_0" intLanes="" shape="91572.16,81510.32 91574.94,81511.88"/>
    <junction id="2451789700" type="priority" x="91332.54" y="81242.20" incLanes="46916747#1.141_0 22722048#1.262_0 22722048#1.262_1" intLanes=":2451789700_0_0 :2451789700_1_0 :2451789700_1_1" shape="91336.66,81255.67 91339.60,81254.39 91340.07,81254.06 91344.60,81249.40 91340.21,81242.70 91333.47,81249.82">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2451789804" type="priority" x="85580.74" y="75053.60" incLanes="42319008_0 449759660#1_0 449759660#1_1" intLanes=":2451789804_0_0 :2451789804_1_0 :2451789804_1_1" shape="85603.72,75073.05 85605.66,75070.50 85605.80,75070.27 85608.83,75064.52 85597.40,75056.50 85593.00,75065.25">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2451789953" type="priority" x="85321.36" y="74912.97" incLanes="42319007_0 101506373#1.63_0 101506373#1.63_1" intLanes=":2451789953_0_0 :2451789953_1_0 :2451789953_1_1" shape="85327.03,74924.20 85329.68,74922.40 85330.13,74921.92 85333.44,74916.33 85328.35,74911.44 85323.32,74919.85">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2451790311" type="priority" x="85723.62" y="75143.11" incLanes="449759664_0" intLanes=":2451790311_0_0" shape="85723.44,75144.70 85723.95,75141.54 85723.65,75141.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2451790562" type="priority" x="88182.64" y="76997.24" incLanes="449751531_0" intLanes=":2451790562_0_0" shape="88181.80,76998.60 88183.64,76995.99 88183.32,76995.79">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2452567914" type="zipper" x="94078.78" y="83213.49" incLanes="449605652#1.2732_0 449605652#1.2732_1 449605652#1.2732_2 449605652#1.2732_3" intLanes=":2452567914_0_0 :2452567914_1_0 :2452567914_1_1 :2452567914_1_2" shape="94071.29,83218.00 94082.93,83212.00 94083.34,83211.67 94074.54,83215.97 94074.13,83215.38 94071.33,83216.92">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="2461520220" type="zipper" x="98117.12" y="88608.35" incLanes="238306269_0 238306269_1 238306269_2 238306269_3" intLanes=":2461520220_0_0 :2461520220_0_1 :2461520220_0_2" shape="98111.08,88614.04 98121.55,88606.18 98120.42,88604.38 98112.10,88609.56">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2461520558" type="zipper" x="100123.79" y="89412.80" incLanes="238459509.2049.140_0 238459509.2049.140_1 238459509.2049.140_2 238459509.2049.140_3" intLanes=":2461520558_0_0 :2461520558_1_0 :2461520558_1_1 :2461520558_1_2" shape="100121.01,89418.91 100128.91,89408.46 100126.52,89406.52 100120.74,89414.43">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="2461520608" type="dead_end" x="99840.03" y="89381.87" incLanes="18801874.231_0" intLanes="" shape="99840.51,89383.40 99839.55,89380.34"/>
    <junction id="2461520722" type="dead_end" x="99565.68" y="89223.49" incLanes="" intLanes="" shape="99565.93,89221.91 99565.43,89225.07"/>
    <junction id="2462939999" type="priority" x="104398.19" y="90901.78" incLanes="246591992_0 246591992_1" intLanes=":2462939999_0_0 :2462939999_1_0" shape="104388.84,90902.88 104390.35,90896.56 104384.99,90895.08 104383.86,90898.07 104385.61,90899.18 104385.35,90902.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2462940214" type="dead_end" x="104369.04" y="91536.14" incLanes="" intLanes="" shape="104371.53,91534.06 104366.55,91538.22"/>
    <junction id="2462940276" type="priority" x="102091.95" y="90215.31" incLanes="238459506.6_0 238459506.6_1 238459506.6_2" intLanes=":2462940276_0_0 :2462940276_0_1 :2462940276_0_2" shape="102090.91,90220.10 102093.26,90210.59 102093.10,90210.54 102090.54,90220.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2462940312" type="priority" x="103670.43" y="90669.88" incLanes="238459551.405_0 238459551.405_1 238459528#1.269_0 238459528#1.269_1" intLanes=":2462940312_0_0 :2462940312_0_1 :2462940312_2_0 :2462940312_2_1" shape="103669.57,90676.81 103671.77,90670.70 103671.24,90663.22 103666.86,90675.56">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="2463730099" type="dead_end" x="104856.58" y="91070.94" incLanes="" intLanes="" shape="104855.10,91071.55 104858.06,91070.33"/>
    <junction id="2463817134" type="zipper" x="114912.96" y="95346.01" incLanes="23115074.312_0 23115074.312_1 23115074.312_2" intLanes=":2463817134_0_0 :2463817134_0_1" shape="114911.02,95350.72 114917.10,95343.04 114914.61,95341.28 114910.65,95346.43">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="248033161" type="dead_end" x="96165.20" y="85701.08" incLanes="74527729.74_0" intLanes="" shape="96164.71,85702.60 96165.69,85699.56"/>
    <junction id="253194319" type="dead_end" x="115413.92" y="96146.25" incLanes="" intLanes="" shape="115413.80,96144.65 115414.04,96147.85"/>
    <junction id="258621733" type="dead_end" x="70725.94" y="67401.96" incLanes="" intLanes="" shape="70726.95,67400.72 70724.93,67403.20"/>
    <junction id="265395311" type="dead_end" x="73004.42" y="68378.18" incLanes="24423567.131_0" intLanes="" shape="73003.57,68379.53 73005.27,68376.83"/>
    <junction id="265395321" type="dead_end" x="72779.08" y="68248.78" incLanes="" intLanes="" shape="72780.34,68247.80 72777.82,68249.76"/>
    <junction id="28923951" type="zipper" x="61458.91" y="57916.08" incLanes="28809717.975_0 28809717.975_1 28809717.975_2 28809717.975_3" intLanes=":28923951_0_0 :28923951_0_1 :28923951_2_0 :28923951_2_1 :28923951_2_2" shape="61451.82,57903.38 61464.91,57902.82 61465.80,57891.54 61456.03,57890.76 61455.92,57890.76 61449.29,57892.47">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="28923985" type="priority" x="60166.89" y="57003.68" incLanes="282755056.0.139_0 282755056.0.139_1" intLanes=":28923985_0_0 :28923985_0_1 :28923985_0_2" shape="60167.35,57007.23 60169.28,57001.02 60167.01,56998.56 60163.93,57007.86">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="28924109" type="dead_end" x="45458.45" y="44428.19" incLanes="58177305#7.94_0 58177305#7.94_1" intLanes="" shape="45457.11,44431.15 45459.79,44425.23"/>
    <junction id="28926579" type="priority" x="62345.55" y="59998.25" incLanes="183367482.0.248_0 56250003#1.599.103_0 56250003#1.599.103_1 56250003#1.599.103_2" intLanes=":28926579_0_0 :28926579_1_0 :28926579_1_1 :28926579_1_2" shape="62349.14,60009.76 62352.20,60008.29 62352.72,60007.77 62357.43,59999.17 62351.65,59993.83 62346.20,60005.75">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="28926611" type="zipper" x="61881.63" y="59780.75" incLanes="303161857#0.60_0 303161857#0.60_1 303161857#0.60_2" intLanes=":28926611_0_0 :28926611_1_0 :28926611_1_1" shape="61879.66,59785.27 61884.62,59776.82 61882.57,59774.07 61876.50,59776.38 61875.64,59777.26 61874.71,59780.45">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="28926614" type="priority" x="61763.29" y="59618.79" incLanes="303161857#1_0 303161857#1_1" intLanes=":28926614_0_0 :28926614_0_1" shape="61760.48,59620.43 61766.22,59617.37 61760.26,59619.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="28926617" type="priority" x="61702.60" y="59316.23" incLanes="99942334_0 99942334_1 151555051_0" intLanes=":28926617_0_0 :28926617_0_1 :28926617_2_0" shape="61700.39,59324.75 61706.84,59323.94 61707.67,59317.15 61697.96,59318.47 61697.00,59322.80 61700.22,59324.76">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="28926618" type="zipper" x="61666.36" y="59007.05" incLanes="28809776#1_0 28809776#1_1 28809776#1_2" intLanes=":28926618_0_0 :28926618_0_1" shape="61661.67,59009.11 61671.40,59007.97 61669.42,59005.20 61662.96,59005.92">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="29096449" type="dead_end" x="62222.86" y="60453.05" incLanes="" intLanes="" shape="62224.25,60453.85 62221.47,60452.25"/>
    <junction id="297842936" type="dead_end" x="70840.87" y="67434.10" incLanes="27146230.101.99.14_0" intLanes="" shape="70839.89,67432.84 70841.85,67435.36"/>
    <junction id="297842965" type="priority" x="70964.57" y="67393.53" incLanes="139457434#2.132_0 139457434#2.132_1" intLanes=":297842965_0_0 :297842965_0_1 :297842965_0_2" shape="70965.48,67396.99 70966.60,67390.59 70963.86,67388.46 70962.33,67398.14">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="297843375" type="dead_end" x="68048.85" y="65542.14" incLanes="" intLanes="" shape="68050.45,65542.18 68047.25,65542.10"/>
    <junction id="297843378" type="dead_end" x="68034.41" y="65575.18" incLanes="27146256.70_0" intLanes="" shape="68035.72,65576.10 68033.10,65574.26"/>
    <junction id="30037973" type="dead_end" x="62293.34" y="60389.09" incLanes="304662733.351_0" intLanes="" shape="62294.27,60390.39 62292.41,60387.79"/>
    <junction id="3023712055" type="dead_end" x="65241.56" y="62296.03" incLanes="" intLanes="" shape="65243.10,62295.61 65240.02,62296.45"/>
    <junction id="308231247" type="dead_end" x="52151.87" y="49286.33" incLanes="" intLanes="" shape="52153.10,49285.30 52150.64,49287.36"/>
    <junction id="311066556" type="zipper" x="61463.53" y="57441.59" incLanes="99942330.0.479_0 99942330.0.479_1" intLanes=":311066556_0_0" shape="61462.16,57444.89 61466.92,57440.46 61463.63,57439.41 61461.35,57441.66">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="316746224" type="dead_end" x="61758.64" y="59694.76" incLanes="28809881.36_0 28809881.36_1" intLanes="" shape="61756.76,59697.41 61760.52,59692.11"/>
    <junction id="391936324" type="dead_end" x="78458.28" y="70908.52" incLanes="" intLanes="" shape="78459.20,70909.83 78457.36,70907.21"/>
    <junction id="40116658" type="zipper" x="48622.57" y="46366.96" incLanes="58177305#4.618_0 58177305#4.618_1 58177305#4.618_2" intLanes=":40116658_0_0 :40116658_0_1" shape="48620.71,46371.74 48626.78,46364.04 48623.38,46363.47 48619.39,46368.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="406517244" type="dead_end" x="93904.45" y="83166.73" incLanes="41278399_0" intLanes="" shape="93905.20,83168.14 93903.70,83165.32"/>
    <junction id="407837860" type="priority" x="96468.06" y="85875.86" incLanes="238306272#0.33_0" intLanes=":407837860_0_0 :407837860_1_0" shape="96468.10,85878.15 96470.35,85875.88 96459.92,85863.97 96457.50,85866.06 96457.25,85866.34 96455.41,85868.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="409723905" type="dead_end" x="104416.94" y="91048.63" incLanes="69146156.98_0" intLanes="" shape="104418.43,91049.22 104415.45,91048.04"/>
    <junction id="409724018" type="zipper" x="105200.03" y="91061.59" incLanes="449451988#1.8008_0 449451988#1.8008_1 449451988#1.8008_2" intLanes=":409724018_0_0 :409724018_1_0 :409724018_1_1" shape="105205.15,91066.88 105205.88,91057.11 105196.18,91056.35 105195.54,91062.82 105199.42,91063.47 105199.34,91066.67">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="409724052" type="priority" x="104897.00" y="91018.67" incLanes="34919803_0 34919801.124_0" intLanes=":409724052_0_0 :409724052_1_0" shape="104921.35,91027.39 104922.24,91024.32 104924.29,91024.42 104924.77,91021.25 104919.66,91020.24 104918.29,91026.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4468994350" type="priority" x="79985.53" y="71544.93" incLanes="73434621.0.244_0 237111039#1.123_0 237111039#1.123_1" intLanes=":4468994350_0_0 :4468994350_1_0 :4468994350_1_1" shape="79987.20,71555.29 79990.25,71554.30 79990.96,71553.82 79995.20,71548.88 79991.11,71543.18 79984.88,71550.74">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="4468994369" type="zipper" x="83308.68" y="74073.07" incLanes="101506373#2.2143_0 101506373#2.2143_1 101506373#2.2143_2" intLanes=":4468994369_0_0 :4468994369_1_0 :4468994369_1_1" shape="83307.40,74078.41 83305.12,74068.88 83299.47,74071.95 83301.00,74078.26 83301.15,74078.61 83303.80,74080.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="495554246" type="dead_end" x="80042.82" y="71866.64" incLanes="" intLanes="" shape="80043.88,71867.84 80041.76,71865.44"/>
    <junction id="504667728" type="zipper" x="91742.96" y="81587.02" incLanes="22722047.102.1339_0 22722047.102.1339_1 22722047.102.1339_2" intLanes=":504667728_0_0 :504667728_1_0 :504667728_2_0 :504667728_2_1" shape="91722.60,81578.25 91728.37,81570.33 91684.87,81538.33 91680.98,81543.53 91680.91,81543.62 91679.13,81546.29 91714.32,81569.98 91712.82,81572.81">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="504667734" type="zipper" x="85801.54" y="75159.95" incLanes="237240608#2.2575_0 237240608#2.2575_1 237240608#2.2575_2" intLanes=":504667734_0_0 :504667734_1_0 :504667734_1_1" shape="85788.77,75159.77 85792.65,75150.77 85785.43,75148.84 85782.68,75154.73 85782.56,75155.11 85782.03,75158.27">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="507394612" type="dead_end" x="62504.46" y="60199.82" incLanes="41473810.184_0" intLanes="" shape="62503.81,60198.36 62505.11,60201.28"/>
    <junction id="528114503" type="dead_end" x="85559.04" y="75096.49" incLanes="" intLanes="" shape="85557.50,75096.94 85560.58,75096.04"/>
    <junction id="528114537" type="dead_end" x="85595.75" y="75284.27" incLanes="41278401_0" intLanes="" shape="85597.26,75283.74 85594.24,75284.80"/>
    <junction id="553497178" type="priority" x="61046.10" y="57154.15" incLanes="57379607.836_0 99942369_0" intLanes=":553497178_0_0 :553497178_1_0" shape="61057.30,57162.09 61058.86,57159.28 61058.90,57159.17 61059.69,57156.03 61054.62,57153.67 61052.48,57159.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="553497237" type="dead_end" x="61495.82" y="57774.54" incLanes="" intLanes="" shape="61492.73,57775.54 61498.91,57773.54"/>
    <junction id="598930371" type="dead_end" x="91476.18" y="81528.58" incLanes="" intLanes="" shape="91477.66,81527.98 91474.70,81529.18"/>
    <junction id="672991499" type="dead_end" x="51292.35" y="48438.34" incLanes="" intLanes="" shape="51293.95,48438.28 51290.75,48438.40"/>
    <junction id="673442096" type="priority" x="49246.30" y="46922.88" incLanes="58177305#3_0 58177305#3_1" intLanes=":673442096_0_0 :673442096_0_1 :673442096_0_2" shape="49245.18,46926.27 49249.60,46921.51 49248.64,46918.33 49241.82,46925.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="673443139" type="dead_end" x="48969.25" y="46712.20" incLanes="53209268#0.130_0" intLanes="" shape="48968.31,46713.50 48970.19,46710.90"/>
    <junction id="673443163" type="dead_end" x="48946.20" y="46685.32" incLanes="" intLanes="" shape="48947.43,46684.29 48944.97,46686.35"/>
    <junction id="676652360" type="dead_end" x="51480.79" y="48634.08" incLanes="53187988.95_0" intLanes="" shape="51479.85,48635.38 51481.73,48632.78"/>
    <junction id="703328266" type="dead_end" x="115002.47" y="95923.78" incLanes="19632621.275_0" intLanes="" shape="115002.95,95925.31 115001.99,95922.25"/>
    <junction id="703328269" type="dead_end" x="115203.21" y="95791.39" incLanes="" intLanes="" shape="115201.93,95790.42 115204.49,95792.36"/>
    <junction id="703328270" type="priority" x="115292.79" y="95825.39" incLanes="56029312#0.64_0 23159399#2_0 23159399#2_1" intLanes=":703328270_0_0 :703328270_1_0 :703328270_1_1" shape="115288.23,95828.67 115291.42,95828.50 115292.09,95827.52 115297.64,95824.14 115295.82,95820.89 115287.39,95825.88">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="713363049" type="dead_end" x="93927.66" y="83096.28" incLanes="" intLanes="" shape="93928.84,83097.36 93926.48,83095.20"/>
    <junction id="721619894" type="dead_end" x="53608.15" y="51261.76" incLanes="" intLanes="" shape="53609.37,51260.73 53606.93,51262.79"/>
    <junction id="721619896" type="dead_end" x="53640.01" y="51298.51" incLanes="58177295#0.198.240_0" intLanes="" shape="53638.94,51299.70 53641.08,51297.32"/>
    <junction id="721619926" type="priority" x="53977.33" y="51724.61" incLanes="28323363#1.1515_0 28323363#1.1515_1" intLanes=":721619926_0_0 :721619926_0_1 :721619926_0_2" shape="53974.92,51727.25 53980.90,51724.70 53981.17,51721.22 53972.26,51725.31">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="721620146" type="priority" x="56512.86" y="56843.50" incLanes="43734945#1.1856_0 43734945#1.1856_1" intLanes=":721620146_0_0 :721620146_0_1 :721620146_0_2" shape="56513.47,56846.99 56515.01,56840.68 56512.92,56838.40 56510.07,56847.77">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="787979809" type="priority" x="54689.72" y="54372.35" incLanes="63717386_0" intLanes=":787979809_0_0 :787979809_1_0" shape="54688.82,54374.50 54691.81,54373.36 54687.21,54360.76 54684.20,54361.85 54683.72,54362.14 54681.05,54363.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="787979812" type="priority" x="54732.96" y="54486.42" incLanes="28323483.202_0 136460611#1_0" intLanes=":787979812_0_0 :787979812_1_0" shape="54732.48,54498.87 54735.66,54498.58 54736.09,54498.48 54739.06,54497.29 54733.85,54484.25 54730.85,54485.38">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="787979816" type="priority" x="54800.75" y="54654.85" incLanes="136460611#0.69_0" intLanes=":787979816_0_0 :787979816_1_0" shape="54799.97,54657.08 54802.91,54655.81 54797.93,54643.55 54794.96,54644.75 54794.55,54644.99 54792.11,54647.05">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="787979824" type="priority" x="54899.85" y="54872.82" incLanes="43734938#1.1110_0 43734938#1.1110_1" intLanes=":787979824_0_0 :787979824_0_1 :787979824_0_2" shape="54897.49,54875.50 54903.42,54872.86 54903.80,54869.56 54894.76,54873.34">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="787987523" type="priority" x="54632.56" y="54214.98" incLanes="28323355#0.286_0 136460610_0" intLanes=":787987523_0_0 :787987523_1_0" shape="54631.15,54226.07 54634.34,54226.01 54634.83,54225.92 54637.84,54224.83 54633.47,54212.78 54630.46,54213.86">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="829440931" type="zipper" x="104559.97" y="90943.23" incLanes="238459542_0 238459542_1" intLanes=":829440931_0_0 :829440931_1_0 :829440931_1_1" shape="104552.96,90944.85 104554.51,90938.54 104537.40,90934.04 104535.78,90940.33 104535.73,90940.64 104535.60,90943.84">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="880781293" type="priority_stop" x="96389.89" y="85776.80" incLanes="95932353#1.331.151_0 238306272#1_0" intLanes=":880781293_0_0 :880781293_1_0" shape="96389.78,85785.56 96392.94,85785.02 96393.55,85784.76 96396.16,85782.92 96390.07,85774.34 96387.49,85776.24">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="880781341" type="priority" x="96296.64" y="85637.89" incLanes="238306272#2_0" intLanes=":880781341_0_0 :880781341_1_0" shape="96296.29,85640.21 96298.93,85638.40 96286.63,85622.85 96284.14,85624.85 96283.91,85625.09 96281.80,85627.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ0" type="dead_end" x="115123.72" y="95675.15" incLanes="" intLanes="" shape="115125.30,95675.39 115122.14,95674.91"/>
    <junction id="gneJ10" type="dead_end" x="46567.83" y="44706.05" incLanes="28129995.0.63.100_0" intLanes="" shape="46568.40,44707.55 46567.26,44704.55"/>
    <junction id="gneJ100" type="priority" x="83431.54" y="74044.12" incLanes="101506373#2.150_0 101506373#2.150_1" intLanes=":gneJ100_0_0 :gneJ100_0_1 :gneJ100_0_2" shape="83433.71,74046.97 83432.30,74040.62 83428.98,74039.68 83431.19,74049.23">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ102" type="priority" x="83139.81" y="74095.33" incLanes="106187860.0.351_0 23024319#1.0.96_0 23024319#1.0.96_1" intLanes=":gneJ102_0_0 :gneJ102_1_0 :gneJ102_1_1" shape="83150.01,74101.70 83151.35,74098.77 83151.45,74098.10 83151.24,74091.60 83144.36,74090.27 83144.69,74100.07">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ104" type="zipper" x="82887.85" y="74068.84" incLanes="23024319#1.170_0 23024319#1.170_1 23024319#1.170_2" intLanes=":gneJ104_0_0 :gneJ104_0_1" shape="82888.26,74073.94 82890.32,74064.36 82887.20,74065.33 82885.64,74071.64">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ108" type="priority" x="80539.78" y="71933.61" incLanes="23024319#1.397_0 23024319#1.397_1" intLanes=":gneJ108_0_0 :gneJ108_0_1 :gneJ108_0_2" shape="80539.09,71937.12 80542.90,71931.85 80541.47,71928.77 80535.67,71936.68">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ110" type="zipper" x="79793.12" y="71390.29" incLanes="237111040#1.0_0 237111040#1.0_1 237111040#1.0_2" intLanes=":gneJ110_0_0 :gneJ110_0_1" shape="79791.31,71395.08 79797.30,71387.33 79793.93,71386.80 79789.94,71391.94">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ113" type="zipper" x="78287.72" y="70426.50" incLanes="237111029#1.0_0 237111029#1.0_1 237111029#1.0_2" intLanes=":gneJ113_0_0 :gneJ113_0_1" shape="78286.86,70431.55 78291.26,70422.79 78287.81,70422.92 78284.94,70428.75">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ115" type="zipper" x="72424.00" y="68002.64" incLanes="139457434#2.0_0 139457434#2.0_1 139457434#2.0_2" intLanes=":gneJ115_0_0 :gneJ115_0_1" shape="72423.01,68007.67 72427.63,67999.03 72424.21,67999.07 72421.14,68004.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ118" type="zipper" x="70875.06" y="67380.23" incLanes="27146231#1.0_0 27146231#1.0_1 27146231#1.0_2" intLanes=":gneJ118_0_0 :gneJ118_1_0 :gneJ118_1_1" shape="70871.72,67384.78 70872.85,67375.04 70866.46,67375.96 70865.71,67382.42 70865.76,67382.71 70867.37,67386.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ12" type="priority" x="115445.57" y="96194.81" incLanes="23384388.0_0 57377951.0.900_0 57377951.0.900_1" intLanes=":gneJ12_0_0 :gneJ12_1_0 :gneJ12_1_1" shape="115440.49,96196.36 115443.67,96195.94 115443.98,96195.35 115450.28,96193.77 115449.14,96189.34 115439.69,96191.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ121" type="priority" x="70558.61" y="67348.83" incLanes="315895702.0.23_0 27146231#1.90.65_0 27146231#1.90.65_1" intLanes=":gneJ121_0_0 :gneJ121_1_0 :gneJ121_1_1" shape="70562.70,67355.81 70565.54,67352.98 70566.32,67346.47 70561.21,67344.29 70559.62,67353.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ124" type="zipper" x="68299.56" y="65510.23" incLanes="27146231#2.2698_0 27146231#2.2698_1 27146231#2.2698_2" intLanes=":gneJ124_0_0 :gneJ124_1_0 :gneJ124_2_0 :gneJ124_2_1" shape="68289.90,65508.41 68296.27,65500.96 68283.57,65492.46 68279.37,65497.42 68274.94,65494.18 68273.41,65497.06 68273.19,65497.43 68271.95,65500.38">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ125" type="priority" x="68376.86" y="65576.42" incLanes="27146231#2.0_0 27146231#2.0_1" intLanes=":gneJ125_0_0 :gneJ125_0_1 :gneJ125_0_2" shape="68375.76,65579.82 68380.14,65575.01 68378.93,65571.74 68372.55,65579.18">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ129" type="priority" x="67885.13" y="65201.56" incLanes="62830645#1.275.0.48.421_0 62830645#1.275.112_0 62830645#1.275.112_1" intLanes=":gneJ129_0_0 :gneJ129_1_0 :gneJ129_1_1" shape="67891.50,65215.14 67894.35,65213.37 67894.64,65213.12 67898.65,65207.99 67893.60,65201.96 67887.57,65209.68">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ138" type="priority" x="65438.88" y="62271.02" incLanes="62830645#2.0.3718_0 62830645#2.0.3718_1" intLanes=":gneJ138_0_0 :gneJ138_0_1 :gneJ138_0_2" shape="65437.77,62274.35 65442.02,62269.43 65440.69,62266.27 65434.91,62274.19">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ140" type="priority" x="65105.45" y="62039.66" incLanes="63073290.0.174_0 27146140#1.0_0 27146140#1.0_1" intLanes=":gneJ140_0_0 :gneJ140_1_0 :gneJ140_1_1" shape="65107.87,62049.07 65111.13,62047.62 65111.31,62047.43 65114.90,62042.01 65110.70,62037.30 65105.21,62045.42">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ148" type="zipper" x="62778.43" y="60335.30" incLanes="56250003#1.0.63.85_0 56250003#1.0.63.85_1" intLanes=":gneJ148_0_0 :gneJ148_0_1" shape="62776.16,60337.62 62780.70,60332.98 62776.16,60337.62">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ149" type="priority" x="62670.69" y="60234.79" incLanes="56250003#1.213_0 56250003#1.213_1" intLanes=":gneJ149_0_0 :gneJ149_0_1" shape="62668.60,60237.29 62672.99,60232.49 62672.75,60232.27 62668.42,60237.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ150" type="zipper" x="62628.75" y="60198.53" incLanes="56250003#1.371_0 56250003#1.371_1" intLanes=":gneJ150_0_0 :gneJ150_0_1" shape="62626.79,60201.13 62630.93,60196.11 62630.75,60195.97 62626.53,60200.91">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ151" type="zipper" x="62488.35" y="60088.08" incLanes="56250003#1.0.103.260_0 56250003#1.421_0 56250003#1.421_1" intLanes=":gneJ151_0_0 :gneJ151_1_0 :gneJ151_2_0 :gneJ151_2_1" shape="62491.96,60098.91 62495.12,60097.24 62495.36,60097.03 62499.12,60091.72 62482.13,60077.65 62476.47,60085.65 62476.19,60086.52 62476.20,60089.72">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ160" type="priority" x="61600.07" y="58614.17" incLanes="28809717.0_0 28809717.0_1 142258377.0_0" intLanes=":gneJ160_0_0 :gneJ160_0_1 :gneJ160_2_0" shape="61607.72,58630.12 61606.14,58617.30 61596.77,58620.15 61597.99,58631.30 61601.42,58631.81">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ162" type="priority" x="61465.13" y="58030.61" incLanes="28809717.374.195_0 28809717.374.195_1 28809717.374.195_2" intLanes=":gneJ162_0_0 :gneJ162_0_1 :gneJ162_0_2 :gneJ162_0_3" shape="61460.38,58032.54 61470.14,58031.67 61471.52,58028.54 61458.47,58029.69">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ164" type="zipper" x="61167.15" y="57211.79" incLanes="57379607.0.403_0 57379607.0.403_1" intLanes=":gneJ164_0_0" shape="61166.86,57215.36 61170.05,57209.70 61166.63,57209.66 61165.06,57212.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ165" type="dead_end" x="61656.21" y="57307.07" incLanes="23108912.0_0 23108912.0_1 23108912.0_2" intLanes="" shape="61652.16,57304.31 61660.26,57309.83"/>
    <junction id="gneJ170" type="zipper" x="59967.79" y="56919.65" incLanes="235292746#1.0_0 235292746#1.0_1 235292746#1.0_2" intLanes=":gneJ170_0_0 :gneJ170_1_0 :gneJ170_1_1" shape="59961.35,56921.79 59965.92,56913.12 59959.11,56911.39 59956.07,56917.13 59955.95,56917.49 59955.86,56920.84">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ171" type="priority" x="59736.99" y="56772.50" incLanes="28323648.0.122_0 235292746#1.216_0 235292746#1.216_1" intLanes=":gneJ171_0_0 :gneJ171_1_0 :gneJ171_1_1" shape="59741.90,56784.76 59744.74,56783.26 59745.10,56782.92 59749.09,56777.79 59744.35,56772.02 59738.34,56779.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ178" type="zipper" x="56212.78" y="56735.96" incLanes="43734919#1.0_0 43734919#1.0_1 43734919#1.0_2" intLanes=":gneJ178_0_0 :gneJ178_1_0 :gneJ178_1_1" shape="56208.20,56739.18 56212.49,56730.37 56203.80,56727.98 56200.96,56733.83 56200.86,56734.08 56201.35,56737.54">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ18" type="priority" x="115038.18" y="95462.92" incLanes="238559090.103.0.22_0 23115074.0_0 23115074.0_1" intLanes=":gneJ18_0_0 :gneJ18_1_0 :gneJ18_1_1" shape="115034.45,95466.51 115037.03,95464.61 115037.13,95464.10 115042.23,95460.06 115038.95,95456.38 115031.59,95462.85">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ180" type="priority" x="55936.79" y="56581.70" incLanes="27600121.0.32.118_0 43734919#1.292_0 43734919#1.292_1" intLanes=":gneJ180_0_0 :gneJ180_1_0 :gneJ180_1_1" shape="55939.05,56591.04 55942.39,56589.51 55942.58,56589.33 55946.12,56583.88 55941.78,56579.09 55936.45,56587.32">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ183" type="dead_end" x="56094.77" y="56801.67" incLanes="27600170.295.0.112_0" intLanes="" shape="56096.08,56800.75 56093.46,56802.59"/>
    <junction id="gneJ184" type="dead_end" x="56082.37" y="56792.00" incLanes="" intLanes="" shape="56083.73,56791.16 56081.01,56792.84"/>
    <junction id="gneJ187" type="zipper" x="54873.20" y="54809.06" incLanes="43734938#2.0_0 43734938#2.0_1 43734938#2.0_2" intLanes=":gneJ187_0_0 :gneJ187_1_0 :gneJ187_1_1" shape="54867.52,54808.18 54876.56,54804.40 54872.61,54799.21 54866.61,54801.72 54865.95,54802.26 54864.16,54804.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ189" type="priority" x="54599.09" y="54104.29" incLanes="43734938#2.69_0 43734938#2.69_1 28323355#1.0_0" intLanes=":gneJ189_0_0 :gneJ189_0_1 :gneJ189_2_0" shape="54599.40,54115.29 54605.56,54113.19 54604.95,54106.09 54595.73,54109.41 54595.50,54114.75 54598.64,54115.34">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ195" type="zipper" x="53891.71" y="51555.58" incLanes="235292745#1.0_0 235292745#1.0_1 235292745#1.0_2" intLanes=":gneJ195_0_0 :gneJ195_1_0 :gneJ195_1_1" shape="53885.64,51554.67 53894.24,51549.99 53888.87,51543.87 53883.20,51547.05 53883.05,51547.14 53881.22,51550.07">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ2" type="dead_end" x="115160.55" y="95787.16" incLanes="238559118#1.0.169_0" intLanes="" shape="115160.48,95785.56 115160.62,95788.76"/>
    <junction id="gneJ20" type="zipper" x="112981.85" y="92226.24" incLanes="238559101#1.3366_0 238559101#1.3366_1 238559101#1.3366_2" intLanes=":gneJ20_0_0 :gneJ20_1_0 :gneJ20_1_1" shape="112984.14,92232.48 112987.86,92223.41 112983.30,92221.49 112981.06,92227.59 112980.45,92227.74 112979.41,92230.76">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ201" type="priority" x="53329.39" y="50908.07" incLanes="259277047#1.0.150_0 235292745#1.162_0 235292745#1.162_1" intLanes=":gneJ201_0_0 :gneJ201_1_0 :gneJ201_1_1" shape="53328.88,50916.38 53332.12,50915.93 53333.00,50915.45 53337.23,50910.52 53333.79,50905.39 53327.40,50912.82">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ204" type="priority" x="51998.33" y="49097.40" incLanes="28070893.0_0 235292745#2.0_0 235292745#2.0_1" intLanes=":gneJ204_0_0 :gneJ204_1_0 :gneJ204_1_1" shape="52000.62,49108.34 52003.82,49107.17 52004.16,49106.91 52008.47,49102.05 52004.61,49096.42 51998.11,49103.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ206" type="zipper" x="51581.91" y="48706.52" incLanes="235292745#2.2158_0 235292745#2.2158_1 235292745#2.2158_2" intLanes=":gneJ206_0_0 :gneJ206_1_0 :gneJ206_1_1" shape="51576.24,48707.74 51583.22,48700.87 51577.84,48697.59 51573.15,48702.09 51572.72,48702.85 51572.03,48705.98">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ212" type="priority" x="51254.13" y="48358.77" incLanes="194551189.0_0 58177305#2.82_0 58177305#2.82_1" intLanes=":gneJ212_0_0 :gneJ212_1_0 :gneJ212_1_1" shape="51257.52,48372.14 51260.60,48370.97 51260.94,48370.74 51265.67,48366.28 51262.01,48360.09 51254.80,48366.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ218" type="zipper" x="49163.70" y="46842.82" incLanes="58177305#4.0_0 58177305#4.0_1 58177305#4.0_2" intLanes=":gneJ218_0_0 :gneJ218_1_0 :gneJ218_1_1" shape="49158.59,46844.69 49165.41,46837.66 49160.04,46834.62 49155.46,46839.24 49155.12,46839.91 49154.64,46843.28">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ22" type="priority" x="113321.04" y="92483.39" incLanes="238559101#1.0.456_0 238559101#1.0.456_1" intLanes=":gneJ22_0_0 :gneJ22_0_1 :gneJ22_0_2" shape="113320.55,92485.83 113325.73,92481.90 113324.07,92479.32 113316.38,92485.40">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ224" type="priority" x="48810.01" y="46517.90" incLanes="5488608#1.0_0 58177305#4.130_0 58177305#4.130_1" intLanes=":gneJ224_0_0 :gneJ224_1_0 :gneJ224_1_1" shape="48813.01,46528.90 48816.09,46527.59 48816.44,46527.29 48820.53,46522.24 48816.39,46516.77 48810.21,46524.37">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ230" type="zipper" x="46707.77" y="44700.24" incLanes="58177305#5.2434_0 58177305#5.2434_1 58177305#5.2434_2" intLanes=":gneJ230_0_0 :gneJ230_1_0 :gneJ230_1_1" shape="46703.21,44703.19 46708.32,44694.83 46702.23,44693.04 46698.84,44698.59 46698.63,44699.48 46698.94,44702.70">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ231" type="priority" x="46810.98" y="44778.59" incLanes="58177305#5.0.2137_0 58177305#5.0.2137_1" intLanes=":gneJ231_0_0 :gneJ231_0_1 :gneJ231_0_2" shape="46809.93,44782.01 46814.26,44777.17 46813.10,44773.92 46806.62,44781.27">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ235" type="priority" x="46542.83" y="44619.18" incLanes="28129993.16.0.49_0 58177305#6.54_0 58177305#6.54_1" intLanes=":gneJ235_0_0 :gneJ235_1_0 :gneJ235_1_1" shape="46545.34,44626.89 46548.34,44625.12 46548.82,44624.46 46550.76,44618.25 46545.64,44614.93 46542.69,44624.27">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ237" type="zipper" x="46396.05" y="44578.06" incLanes="58177305#6.243_0 58177305#6.243_1 58177305#6.243_2" intLanes=":gneJ237_0_0 :gneJ237_0_1" shape="46396.50,44583.16 46398.54,44573.58 46395.26,44574.57 46393.91,44580.93">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ242" type="zipper" x="110254.55" y="92177.80" incLanes="449451988#1.564.2226_0 449451988#1.564.2226_1 449451988#1.564.2226_2" intLanes=":gneJ242_0_0 :gneJ242_1_0 :gneJ242_1_1" shape="110253.91,92182.72 110253.61,92172.93 110248.26,92174.49 110248.20,92180.99 110248.26,92181.42 110251.00,92183.98">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ243" type="priority" x="110404.74" y="92169.77" incLanes="449451988#1.564.0.66_0 449451988#1.564.0.66_1" intLanes=":gneJ243_0_0 :gneJ243_0_1 :gneJ243_0_2" shape="110406.54,92172.85 110405.89,92166.39 110402.91,92164.99 110403.62,92174.76">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ251" type="priority" x="109728.25" y="92108.67" incLanes="238551815.0.0.193_0 449451988#1.564.2313_0 449451988#1.564.2313_1" intLanes=":gneJ251_0_0 :gneJ251_1_0 :gneJ251_1_1" shape="109732.71,92116.48 109735.35,92114.38 109735.55,92113.93 109737.19,92107.64 109731.70,92104.50 109729.23,92113.99">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ255" type="zipper" x="109559.30" y="92053.35" incLanes="449451988#1.564.2845_0 449451988#1.564.2845_1 449451988#1.564.2845_2" intLanes=":gneJ255_0_0 :gneJ255_0_1" shape="109558.80,92058.45 109562.57,92049.40 109559.16,92049.77 109556.67,92055.78">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ256" type="dead_end" x="109860.41" y="92197.70" incLanes="" intLanes="" shape="109861.28,92196.36 109859.54,92199.04"/>
    <junction id="gneJ257" type="dead_end" x="110100.11" y="92224.09" incLanes="238551815.0.0.0_0" intLanes="" shape="110100.54,92225.63 110099.68,92222.55"/>
    <junction id="gneJ26" type="priority" x="112651.21" y="92103.81" incLanes="22567079.0.239_0 449451988#1.38_0 449451988#1.38_1" intLanes=":gneJ26_0_0 :gneJ26_1_0 :gneJ26_1_1" shape="112650.14,92109.32 112651.63,92106.49 112652.10,92098.79 112647.81,92107.60">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ262" type="priority" x="110326.93" y="92174.81" incLanes="449451988#1.564.2149_0 449451988#1.564.2149_1 449451988#1.564.2149_2" intLanes=":gneJ262_0_0 :gneJ262_0_1 :gneJ262_0_2" shape="110327.17,92179.70 110326.69,92169.92 110327.17,92179.70">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ263" type="priority" x="105090.54" y="91054.63" incLanes="34919801.0_0" intLanes=":gneJ263_0_0" shape="105090.41,91056.23 105090.94,91053.08 105090.70,91053.03 105090.10,91056.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ264" type="priority" x="100160.44" y="89440.50" incLanes="238459509.2049.0_0 238459509.2049.0_1 238459509.2049.0_2 238459509.2049.0_3" intLanes=":gneJ264_0_0 :gneJ264_0_1 :gneJ264_0_2 :gneJ264_0_3" shape="100156.27,89445.56 100165.03,89435.82 100164.16,89435.10">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ265" type="priority" x="91530.54" y="81432.25" incLanes="46916758.0_0" intLanes=":gneJ265_0_0" shape="91530.03,81433.77 91531.29,81430.83 91530.80,81430.67">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ266" type="priority" x="83272.31" y="74097.01" incLanes="449981827.0_0" intLanes=":gneJ266_0_0" shape="83273.37,74098.22 83271.49,74095.63 83271.25,74095.80 83273.13,74098.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ267" type="priority" x="73066.00" y="68416.85" incLanes="24423567.0_0" intLanes=":gneJ267_0_0" shape="73065.09,68418.17 73067.03,68415.63 73066.79,68415.46">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ268" type="priority" x="70779.97" y="67391.12" incLanes="27146230.101.0_0" intLanes=":gneJ268_0_0" shape="70780.97,67392.37 70778.98,67389.87 70780.96,67392.37">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ269" type="priority" x="65278.81" y="62164.14" incLanes="63073289.0_0" intLanes=":gneJ269_0_0" shape="65278.03,62165.54 65279.84,62162.91 65279.59,62162.74 65277.78,62165.37">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ270" type="priority" x="62403.18" y="60029.83" incLanes="56250003#1.599.0_0 56250003#1.599.0_1 56250003#1.599.0_2" intLanes=":gneJ270_0_0 :gneJ270_0_1 :gneJ270_0_2" shape="62400.82,60034.13 62405.93,60025.77 62405.33,60025.42 62400.62,60034.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ271" type="priority" x="61851.32" y="59760.48" incLanes="28809881.0_0" intLanes=":gneJ271_0_0 :gneJ271_0_1" shape="61851.62,59762.65 61853.47,59760.04 61851.98,59756.96 61848.22,59762.26">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ274" type="priority" x="55107.81" y="55379.30" incLanes="43734938#1.0.592_0 43734938#1.0.592_1" intLanes=":gneJ274_0_0 :gneJ274_0_1" shape="55104.80,55380.54 55110.92,55378.33 55110.80,55378.01 55104.72,55380.32">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ275" type="priority" x="47120.14" y="45055.56" incLanes="58177305#5.0.0.1421_0 58177305#5.0.0.1421_1" intLanes=":gneJ275_0_0 :gneJ275_0_1" shape="47117.97,45057.98 47122.31,45053.14 47117.97,45057.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ276" type="priority" x="47019.67" y="44965.18" incLanes="58177305#5.0.2002_0 58177305#5.0.2002_1" intLanes=":gneJ276_0_0 :gneJ276_0_1" shape="47017.61,44967.70 47021.95,44962.86 47021.72,44962.66 47017.39,44967.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ277" type="priority" x="115503.28" y="96599.50" incLanes="57377951.0.0_0 57377951.0.0_1" intLanes=":gneJ277_0_0 :gneJ277_0_1" shape="115500.11,96600.23 115506.50,96599.06 115506.45,96598.77 115500.06,96599.93">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ278" type="priority" x="115115.22" y="95859.45" incLanes="19632621.0_0" intLanes=":gneJ278_0_0" shape="115115.42,95861.04 115115.16,95857.85 115114.87,95857.89">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ279" type="priority" x="115164.03" y="95837.87" incLanes="56029312#0.0_0" intLanes=":gneJ279_0_0" shape="115162.48,95838.32 115165.65,95837.86 115162.47,95837.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ28" type="zipper" x="112493.45" y="92028.01" incLanes="449451988#1.394_0 449451988#1.394_1 449451988#1.394_2" intLanes=":gneJ28_0_0 :gneJ28_0_1" shape="112492.45,92032.96 112496.68,92024.12 112493.97,92022.68 112491.31,92028.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ280" type="priority" x="115134.79" y="95778.52" incLanes="238559118#1.0.0_0" intLanes=":gneJ280_0_0" shape="115133.79,95779.78 115136.01,95777.47 115135.79,95777.26 115133.57,95779.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ281" type="priority" x="115126.21" y="95652.63" incLanes="238559090.103.0.0_0" intLanes=":gneJ281_0_0" shape="115127.81,95652.73 115124.61,95652.53 115127.81,95652.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ282" type="priority" x="114556.30" y="95061.49" incLanes="238559101#1.0.0_0 238559101#1.0.0_1" intLanes=":gneJ282_0_0 :gneJ282_0_1" shape="114554.02,95063.80 114558.58,95059.18 114554.02,95063.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ283" type="priority" x="112695.54" y="92160.17" incLanes="22567079.0.0_0" intLanes=":gneJ283_0_0" shape="112693.95,92160.38 112697.14,92160.26 112697.13,92159.97 112693.94,92160.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ284" type="priority" x="112433.10" y="91999.74" incLanes="449451988#1.564.0.0_0 449451988#1.564.0.0_1" intLanes=":gneJ284_0_0 :gneJ284_0_1" shape="112431.83,92002.73 112434.37,91996.75 112431.83,92002.73">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ285" type="priority" x="104465.76" y="90964.65" incLanes="69146156.0_0" intLanes=":gneJ285_0_0" shape="104466.76,90965.90 104465.01,90963.23 104464.76,90963.39 104466.51,90966.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ286" type="priority" x="104346.19" y="91133.96" incLanes="238459551.0_0 238459551.0_1" intLanes=":gneJ286_0_0 :gneJ286_0_1" shape="104343.04,91134.78 104349.40,91133.44 104349.34,91133.14 104342.98,91134.49">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ287" type="priority" x="99906.52" y="89361.67" incLanes="18801874.0_0" intLanes=":gneJ287_0_0" shape="99907.02,89363.19 99906.24,89360.09 99905.96,89360.17 99906.85,89363.24">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ288" type="priority" x="99686.41" y="89230.56" incLanes="238306276#1.0.0_0 238306276#1.0.0_1 238306276#1.0.0_2" intLanes=":gneJ288_0_0 :gneJ288_0_1 :gneJ288_0_2" shape="99685.47,89235.37 99687.64,89225.81 99687.35,89225.75 99685.18,89235.31">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ289" type="priority" x="99519.48" y="89216.19" incLanes="238306258#1.0.0_0" intLanes=":gneJ289_0_0" shape="99519.23,89217.77 99519.73,89214.61 99519.23,89217.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ29" type="priority" x="105369.67" y="91063.97" incLanes="449451988#1.564.3022_0 449451988#1.564.3022_1" intLanes=":gneJ29_0_0 :gneJ29_0_1 :gneJ29_0_2" shape="105371.51,91065.41 105371.08,91058.92 105368.13,91059.15 105368.69,91068.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ290" type="priority" x="96401.44" y="85844.61" incLanes="74527729.0_0" intLanes=":gneJ290_0_0" shape="96401.28,85846.21 96401.89,85843.07 96401.60,85843.01 96400.99,85846.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ291" type="priority" x="96375.92" y="85820.70" incLanes="95932353#1.331.0_0" intLanes=":gneJ291_0_0" shape="96376.60,85822.15 96375.52,85819.14 96375.23,85819.25 96376.32,85822.26">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ292" type="priority" x="96244.18" y="85618.52" incLanes="74527717.0_0" intLanes=":gneJ292_0_0" shape="96244.77,85620.01 96243.59,85617.03 96244.77,85620.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ293" type="priority" x="96427.92" y="85809.25" incLanes="34853034.74.0_0 34853034.74.0_1 34853034.74.0_2" intLanes=":gneJ293_0_0 :gneJ293_0_1 :gneJ293_0_2" shape="96424.17,85812.41 96431.86,85806.33 96431.67,85806.10 96423.98,85812.17">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ294" type="priority" x="92472.92" y="82119.82" incLanes="5547191.117.0_0 5547191.117.0_1" intLanes=":gneJ294_0_0 :gneJ294_0_1" shape="92471.99,82122.93 92473.85,82116.71 92471.99,82122.93">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ295" type="priority" x="92424.10" y="82011.91" incLanes="22722047.102.0.0_0 22722047.102.0.0_1" intLanes=":gneJ295_0_0 :gneJ295_0_1" shape="92422.65,82014.82 92425.56,82009.00 92422.64,82014.82">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ296" type="priority" x="91630.49" y="81548.90" incLanes="41278400.0_0" intLanes=":gneJ296_0_0" shape="91630.73,81550.48 91630.25,81547.32 91630.73,81550.48">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ297" type="priority" x="91488.24" y="81441.41" incLanes="46916758.263.0_0" intLanes=":gneJ297_0_0" shape="91489.23,81442.67 91487.25,81440.15 91489.23,81442.67">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ298" type="priority" x="91440.46" y="81391.78" incLanes="46916747#1.0_0" intLanes=":gneJ298_0_0" shape="91438.89,81392.09 91442.03,81391.47 91438.89,81392.09">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ299" type="priority" x="91536.70" y="81423.92" incLanes="22722048#1.0_0 22722048#1.0_1" intLanes=":gneJ299_0_0 :gneJ299_0_1" shape="91534.65,81426.44 91538.75,81421.40 91534.65,81426.44">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ300" type="priority" x="88150.52" y="76911.21" incLanes="237240608#1.0.0_0 237240608#1.0.0_1" intLanes=":gneJ300_0_0 :gneJ300_0_1" shape="88147.88,76913.10 88153.16,76909.32 88147.88,76913.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ301" type="priority" x="88154.63" y="76982.82" incLanes="22721826.0.0_0" intLanes=":gneJ301_0_0" shape="88153.95,76984.27 88155.31,76981.37 88153.95,76984.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ302" type="priority" x="88075.46" y="76876.72" incLanes="22721825.26.0.0_0" intLanes=":gneJ302_0_0" shape="88077.07,76876.66 88073.87,76876.48 88073.85,76876.78 88077.05,76876.96">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ303" type="priority" x="83258.00" y="74114.69" incLanes="449981827.44.0_0" intLanes=":gneJ303_0_0" shape="83259.45,74115.38 83256.70,74113.75 83256.55,74114.01 83259.30,74115.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ304" type="priority" x="83202.90" y="74120.44" incLanes="106187860.0.0_0" intLanes=":gneJ304_0_0" shape="83202.05,74121.81 83203.99,74119.26 83203.75,74119.08 83201.81,74121.62">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ305" type="priority" x="83213.63" y="74088.99" incLanes="23024319#1.0.0_0 23024319#1.0.0_1" intLanes=":gneJ305_0_0 :gneJ305_0_1" shape="83214.02,74092.22 83213.24,74085.76 83214.01,74092.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ306" type="priority" x="80295.63" y="71771.98" incLanes="237111039#1.0_0 237111039#1.0_1" intLanes=":gneJ306_0_0 :gneJ306_0_1" shape="80293.92,71774.75 80297.59,71769.38 80297.34,71769.21 80293.67,71774.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ307" type="priority" x="80265.72" y="71802.93" incLanes="41473809.0_0" intLanes=":gneJ307_0_0" shape="80266.16,71804.47 80265.57,71801.33 80265.28,71801.38 80265.87,71804.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ308" type="priority" x="80050.57" y="71639.63" incLanes="73434621.0.0_0" intLanes=":gneJ308_0_0" shape="80049.17,71640.41 80051.97,71638.85 80049.17,71640.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ309" type="priority" x="78562.08" y="70654.65" incLanes="34167770.0_0" intLanes=":gneJ309_0_0" shape="78560.60,70655.26 78563.56,70654.04 78560.60,70655.26">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ310" type="priority" x="78760.01" y="70738.81" incLanes="237111040#1.236.0_0 237111040#1.236.0_1" intLanes=":gneJ310_0_0 :gneJ310_0_1" shape="78758.38,70741.63 78761.89,70736.15 78761.63,70735.99 78758.13,70741.47">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ311" type="priority" x="70771.17" y="67402.16" incLanes="27146230.101.99.0_0" intLanes=":gneJ311_0_0" shape="70772.63,67402.83 70769.86,67401.23 70769.71,67401.50 70772.48,67403.09">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ312" type="priority" x="70810.48" y="67372.73" incLanes="27146231#1.90.0_0 27146231#1.90.0_1" intLanes=":gneJ312_0_0 :gneJ312_0_1" shape="70810.11,67375.96 70810.86,67369.50 70810.10,67375.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ313" type="priority" x="70707.27" y="67387.43" incLanes="315895702.0.0_0" intLanes=":gneJ313_0_0" shape="70706.50,67388.84 70708.28,67386.18 70708.03,67386.02 70706.26,67388.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ314" type="priority" x="68232.72" y="65490.33" incLanes="27146256.0_0" intLanes=":gneJ314_0_0" shape="68232.72,65491.94 68233.02,65488.75 68232.72,65488.72 68232.42,65491.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ315" type="priority" x="68188.16" y="65455.32" incLanes="27146260.0_0" intLanes=":gneJ315_0_0" shape="68189.76,65455.20 68186.56,65455.14 68186.56,65455.43 68189.76,65455.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ316" type="priority" x="68027.36" y="65343.78" incLanes="27146259.0.16_0" intLanes=":gneJ316_0_0" shape="68028.32,65345.06 68026.40,65342.50 68028.32,65345.06">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ317" type="priority" x="67984.13" y="65300.24" incLanes="27146255.0_0" intLanes=":gneJ317_0_0" shape="67982.59,65300.68 67985.72,65300.01 67985.60,65299.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ318" type="priority" x="68088.52" y="65343.39" incLanes="62830645#1.119_0 62830645#1.119_1" intLanes=":gneJ318_0_0 :gneJ318_0_1" shape="68086.60,65346.01 68090.44,65340.77 68086.60,65346.01">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ319" type="priority" x="65470.31" y="62298.13" incLanes="62830645#2.0.0_0 62830645#2.0.0_1" intLanes=":gneJ319_0_0 :gneJ319_0_1" shape="65468.19,62300.59 65472.43,62295.67 65468.19,62300.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ320" type="priority" x="65220.46" y="62166.05" incLanes="63073289.116.0_0" intLanes=":gneJ320_0_0" shape="65221.51,62167.26 65219.65,62164.66 65219.41,62164.84 65221.27,62167.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ321" type="priority" x="65182.21" y="62134.36" incLanes="63073290.0.0_0" intLanes=":gneJ321_0_0" shape="65180.79,62135.12 65183.74,62133.88 65183.62,62133.60 65180.68,62134.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ322" type="priority" x="62441.89" y="60307.04" incLanes="304662733.13_0" intLanes=":gneJ322_0_0" shape="62442.01,60308.64 62441.77,60305.44 62442.01,60308.64">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ323" type="priority" x="62504.27" y="60279.73" incLanes="24384582.0_0" intLanes=":gneJ323_0_0" shape="62502.89,60280.55 62505.78,60279.18 62505.65,60278.91 62502.76,60280.28">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ324" type="priority" x="62430.96" y="60207.19" incLanes="41473810.13_0" intLanes=":gneJ324_0_0" shape="62430.13,60208.56 62431.79,60205.82 62430.13,60208.56">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ325" type="priority" x="62378.32" y="60262.07" incLanes="183367482.0.0_0" intLanes=":gneJ325_0_0" shape="62379.84,60262.58 62376.80,60261.56 62379.84,60262.58">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ326" type="zipper" x="62266.21" y="59961.99" incLanes="303161857#0.0_0 303161857#0.0_1 303161857#0.0_2 303161857#0.0_3" intLanes=":gneJ326_0_0 :gneJ326_0_1 :gneJ326_0_2" shape="62264.85,59968.57 62270.29,59956.65 62266.81,59956.90 62262.87,59965.87">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ332" type="priority" x="62838.31" y="60395.38" incLanes="56250003#1.0.63.0_0 56250003#1.0.63.0_1 56250003#1.0.63.0_2" intLanes=":gneJ332_0_0 :gneJ332_1_0 :gneJ332_1_1" shape="62832.78,60396.86 62839.58,60389.80 62834.85,60386.93 62830.11,60391.37 62829.84,60391.85 62829.09,60395.35">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ334" type="priority" x="62773.57" y="60338.58" incLanes="56250003#1.0.103.0_0" intLanes=":gneJ334_0_0 :gneJ334_1_0" shape="62773.71,60340.96 62775.95,60338.68 62765.82,60329.23 62763.64,60331.58 62763.39,60331.95 62762.01,60334.84">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ335" type="priority" x="62666.29" y="60239.37" incLanes="24384582.65_0 56250003#1.0.103.77_0" intLanes=":gneJ335_0_0 :gneJ335_1_0" shape="62665.90,60245.90 62669.04,60245.31 62669.86,60244.85 62672.04,60242.50 62668.42,60236.91 62664.18,60241.84">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ337" type="priority" x="62623.71" y="60202.72" incLanes="56250003#1.0.103.203_0 56250003#1.0.103.203_1" intLanes=":gneJ337_0_0" shape="62622.73,60206.16 62626.97,60201.23 62623.64,60200.53 62621.53,60202.94">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ339" type="priority" x="61536.46" y="58428.91" incLanes="28809717.374.0_0 28809717.374.0_1 28809717.374.0_2" intLanes=":gneJ339_0_0 :gneJ339_0_1 :gneJ339_0_2" shape="61531.81,58430.44 61541.11,58427.38 61531.81,58430.44">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ34" type="zipper" x="103996.96" y="90773.93" incLanes="238459528#1.0_0 238459528#1.0_1 238459528#1.0_2" intLanes=":gneJ34_0_0 :gneJ34_0_1" shape="103996.65,90778.98 103999.70,90769.67 103996.80,90768.76 103994.85,90774.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ340" type="priority" x="61458.53" y="57516.99" incLanes="57379607.0.0_0 57379607.0.0_1" intLanes=":gneJ340_0_0 :gneJ340_0_1" shape="61455.43,57517.98 61461.63,57516.00 61455.43,57517.97">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ341" type="priority" x="61520.32" y="57504.28" incLanes="99942330.0.0_0 99942330.0.0_1" intLanes=":gneJ341_0_0 :gneJ341_0_1" shape="61517.86,57506.40 61522.78,57502.16 61517.86,57506.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ342" type="priority" x="60913.50" y="57111.22" incLanes="282755056.0.0_0 282755056.0.0_1" intLanes=":gneJ342_0_0 :gneJ342_0_1" shape="60912.85,57114.41 60914.36,57108.08 60913.94,57108.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ343" type="priority" x="59834.33" y="56893.84" incLanes="28323646.219.0_0" intLanes=":gneJ343_0_0" shape="59834.31,56895.44 59834.35,56892.24 59834.31,56895.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ344" type="priority" x="59767.82" y="56829.92" incLanes="28323648.0.0.16_0" intLanes=":gneJ344_0_0" shape="59766.27,56830.34 59769.42,56829.79 59769.37,56829.50 59766.22,56830.05">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ345" type="priority" x="57672.75" y="56806.55" incLanes="43734945#1.0_0 43734945#1.0_1" intLanes=":gneJ345_0_0 :gneJ345_0_1" shape="57673.47,56809.72 57672.03,56803.38 57673.47,56809.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ346" type="priority" x="56104.93" y="56732.54" incLanes="27600170.295.0.0_0" intLanes=":gneJ346_0_0" shape="56105.98,56733.75 56103.88,56731.33 56105.98,56733.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ347" type="priority" x="56036.72" y="56683.54" incLanes="27600121.0.32.0_0" intLanes=":gneJ347_0_0" shape="56035.35,56684.37 56038.09,56682.71 56035.35,56684.37">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ348" type="priority" x="55284.64" y="55831.04" incLanes="43734938#1.0.0_0 43734938#1.0.0_1" intLanes=":gneJ348_0_0 :gneJ348_0_1" shape="55281.69,55832.39 55287.59,55829.69 55281.68,55832.39">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ349" type="priority" x="54741.90" y="54595.47" incLanes="28323356.0_0" intLanes=":gneJ349_0_0" shape="54741.22,54596.93 54742.84,54594.17 54742.58,54594.01 54740.96,54596.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ350" type="priority" x="54720.93" y="54533.79" incLanes="28323483.0_0" intLanes=":gneJ350_0_0" shape="54722.34,54534.55 54719.68,54532.78 54719.52,54533.03 54722.18,54534.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ351" type="priority" x="54643.33" y="54346.62" incLanes="136460612.0_0" intLanes=":gneJ351_0_0" shape="54643.48,54348.25 54643.83,54345.07 54642.56,54345.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ352" type="priority" x="54631.49" y="54284.39" incLanes="28323355#0.0_0" intLanes=":gneJ352_0_0" shape="54633.10,54284.40 54629.91,54284.08 54629.88,54284.38 54633.07,54284.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ353" type="priority" x="54191.12" y="52519.92" incLanes="28323363#1.0_0 28323363#1.0_1" intLanes=":gneJ353_0_0 :gneJ353_0_1" shape="54187.92,52520.51 54194.32,52519.33 54187.92,52520.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ354" type="priority" x="53730.27" y="51378.44" incLanes="58177295#0.198.0_0" intLanes=":gneJ354_0_0" shape="53729.22,51379.64 53731.32,51377.24 53729.22,51379.64">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ355" type="priority" x="53521.76" y="51138.90" incLanes="259277047#1.0.0_0" intLanes=":gneJ355_0_0" shape="53520.40,51139.74 53523.12,51138.06 53520.40,51139.74">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ356" type="priority" x="47558.53" y="45436.52" incLanes="58177305#5.0.0.0_0 58177305#5.0.0.0_1" intLanes=":gneJ356_0_0 :gneJ356_0_1" shape="47556.44,45439.01 47560.62,45434.03 47556.44,45439.01">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ357" type="priority" x="46610.47" y="44691.88" incLanes="28129995.0.63.0_0" intLanes=":gneJ357_0_0" shape="46611.00,44693.40 46610.23,44690.29 46609.94,44690.36 46610.71,44693.47">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ358" type="priority" x="46573.99" y="44659.20" incLanes="28129993.16.0.0_0" intLanes=":gneJ358_0_0" shape="46572.60,44660.00 46575.51,44658.67 46575.38,44658.40 46572.47,44659.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="gneJ366" type="priority" x="68174.31" y="65414.20" incLanes="27146260.147.0_0 62830645#1.275.0.48.0_0" intLanes=":gneJ366_0_0 :gneJ366_1_0" shape="68179.15,65424.73 68181.84,65423.01 68182.20,65422.69 68184.22,65420.21 68173.82,65411.85 68171.91,65414.42">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="gneJ367" type="priority" x="68071.50" y="65338.31" incLanes="62830645#1.275.0.48.157_0" intLanes=":gneJ367_0_0 :gneJ367_1_0" shape="68071.97,65340.65 68073.87,65338.08 68063.82,65330.70 68061.93,65333.28 68061.70,65333.74 68060.79,65336.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ370" type="priority" x="67960.20" y="65260.39" incLanes="27146255.255.0_0 62830645#1.275.0.48.287_0" intLanes=":gneJ370_0_0 :gneJ370_1_0" shape="67964.66,65269.52 67967.28,65267.68 67967.67,65267.29 67969.44,65264.63 67959.63,65258.06 67957.82,65260.70">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="gneJ371" type="dead_end" x="59710.81" y="56894.61" incLanes="" intLanes="" shape="59710.75,56896.21 59710.88,56893.01"/>
    <junction id="gneJ372" type="dead_end" x="59718.86" y="56900.17" incLanes="28323646.219.137.0_0" intLanes="" shape="59718.68,56901.76 59719.05,56898.58"/>
    <junction id="gneJ39" type="zipper" x="103569.62" y="90632.42" incLanes="238459506.0_0 238459506.0_1 238459506.0_2 238459506.0_3" intLanes=":gneJ39_0_0 :gneJ39_0_1 :gneJ39_0_2" shape="103568.42,90640.64 103572.80,90628.29 103569.94,90627.34 103566.68,90636.58">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ4" type="dead_end" x="104424.03" y="90971.55" incLanes="69146153.0_0" intLanes="" shape="104422.56,90970.92 104425.50,90972.18"/>
    <junction id="gneJ41" type="priority" x="100262.45" y="89538.15" incLanes="238459509.0_0 238459509.0_1 238459509.0_2" intLanes=":gneJ41_0_0 :gneJ41_0_1 :gneJ41_0_2 :gneJ41_0_3" shape="100259.78,89542.39 100266.62,89535.37 100264.35,89533.65 100254.97,89542.80">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ45" type="priority" x="98757.18" y="88938.17" incLanes="238306258#1.0.46_0 238306276#1.0.478_0 238306276#1.0.478_1 238306276#1.0.478_2" intLanes=":gneJ45_0_0 :gneJ45_1_0 :gneJ45_1_1 :gneJ45_1_2" shape="98757.56,88947.00 98758.66,88944.00 98758.91,88943.75 98761.58,88934.32 98757.14,88933.34 98754.68,88946.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ48" type="priority" x="96955.00" y="86395.05" incLanes="238306266.0_0 238306266.0_1 238306266.0_2" intLanes=":gneJ48_0_0 :gneJ48_0_1 :gneJ48_0_2 :gneJ48_0_3" shape="96950.47,86397.22 96960.02,86395.00 96958.62,86392.10 96946.09,86395.90">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ5" type="dead_end" x="96322.31" y="85745.84" incLanes="" intLanes="" shape="96321.95,85744.28 96322.67,85747.40"/>
    <junction id="gneJ50" type="zipper" x="96886.07" y="86244.95" incLanes="238306266.2533_0 238306266.2533_1 238306266.2533_2 238306266.2533_3" intLanes=":gneJ50_0_0 :gneJ50_1_0 :gneJ50_1_1 :gneJ50_1_2" shape="96883.32,86256.23 96894.16,86248.88 96890.35,86242.57 96881.89,86247.51 96881.73,86247.50 96879.11,86249.34">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ56" type="priority" x="96037.90" y="85375.28" incLanes="74527714#1.0_0 34853034.74.637_0 34853034.74.637_1 34853034.74.637_2" intLanes=":gneJ56_0_0 :gneJ56_1_0 :gneJ56_1_1 :gneJ56_1_2" shape="96031.99,85381.47 96034.41,85379.37 96032.48,85376.93 96039.16,85369.75 96039.01,85369.76 96029.67,85378.94">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ58" type="zipper" x="95857.66" y="85183.73" incLanes="34853034.1305_0 34853034.1305_1 34853034.1305_2 34853034.1305_3" intLanes=":gneJ58_0_0 :gneJ58_0_1 :gneJ58_0_2" shape="95852.48,85190.48 95862.27,85181.77 95860.74,85179.73 95853.08,85185.84">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ6" type="dead_end" x="83389.31" y="74128.83" incLanes="449981827.44.22_0" intLanes="" shape="83387.77,74129.28 83390.85,74128.38"/>
    <junction id="gneJ62" type="priority" x="94170.57" y="83392.22" incLanes="449605652#1.218_0 449605652#1.218_1 449605652#1.218_2" intLanes=":gneJ62_0_0 :gneJ62_0_1 :gneJ62_0_2 :gneJ62_0_3" shape="94166.81,83395.56 94175.41,83390.85 94174.26,83388.21 94162.65,83394.27">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ63" type="priority" x="93931.24" y="82912.41" incLanes="57377947#1.0_0 449605654#1.0_0 449605654#1.0_1 449605654#1.0_2" intLanes=":gneJ63_0_0 :gneJ63_1_0 :gneJ63_1_1 :gneJ63_1_2" shape="93924.75,82918.06 93927.46,82916.36 93933.93,82908.45 93923.09,82915.81">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ67" type="zipper" x="93002.06" y="82268.31" incLanes="449605654#1.342_0 449605654#1.342_1 449605654#1.342_2 449605654#1.342_3" intLanes=":gneJ67_0_0 :gneJ67_0_1 :gneJ67_2_0 :gneJ67_2_1" shape="93001.99,82275.74 93008.28,82264.25 93004.66,82261.99 93002.14,82267.99 93001.07,82268.16 92998.61,82274.18">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ74" type="priority" x="91811.45" y="81636.92" incLanes="22722047.102.0.632_0 22722047.102.0.632_1" intLanes=":gneJ74_0_0 :gneJ74_0_1 :gneJ74_0_2" shape="91810.81,81640.44 91814.53,81635.11 91813.13,81632.08 91807.36,81640.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ76" type="zipper" x="91191.66" y="81104.82" incLanes="237240602#1.0_0 237240602#1.0_1 237240602#1.0_2" intLanes=":gneJ76_0_0 :gneJ76_0_1" shape="91189.19,81109.31 91196.22,81102.48 91192.98,81101.49 91188.27,81105.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ78" type="priority" x="88313.04" y="77128.23" incLanes="237240602#1.205_0 237240602#1.205_1" intLanes=":gneJ78_0_0 :gneJ78_0_1 :gneJ78_0_2" shape="88311.51,77131.45 88316.46,77127.23 88316.00,77124.06 88308.28,77130.10">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ79" type="dead_end" x="88022.56" y="76960.62" incLanes="22721826.0.31_0" intLanes="" shape="88022.68,76962.22 88022.44,76959.02"/>
    <junction id="gneJ80" type="dead_end" x="88004.40" y="76953.49" incLanes="" intLanes="" shape="88004.83,76955.03 88003.97,76951.95"/>
    <junction id="gneJ9" type="dead_end" x="46557.62" y="44702.48" incLanes="" intLanes="" shape="46558.51,44703.81 46556.73,44701.15"/>
    <junction id="gneJ90" type="priority" x="88051.27" y="76780.51" incLanes="22721825.26.0.110_0 237240608#1.0.190_0 237240608#1.0.190_1" intLanes=":gneJ90_0_0 :gneJ90_1_0 :gneJ90_1_1" shape="88057.20,76798.90 88060.20,76797.74 88060.49,76797.56 88065.58,76793.53 88060.40,76783.97 88052.79,76790.15">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ92" type="zipper" x="87896.86" y="76595.60" incLanes="237240608#1.359_0 237240608#1.359_1 237240608#1.359_2" intLanes=":gneJ92_0_0 :gneJ92_0_1" shape="87894.16,76599.96 87901.53,76593.50 87898.33,76592.34 87893.42,76596.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ93" type="priority" x="85881.15" y="75194.33" incLanes="237240608#2.114_0 237240608#2.114_1" intLanes=":gneJ93_0_0 :gneJ93_0_1 :gneJ93_0_2" shape="85881.25,75197.91 85883.81,75191.93 85881.72,75189.24 85877.83,75198.23">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ95" type="zipper" x="85491.80" y="75008.86" incLanes="101506373#1.0_0 101506373#1.0_1 101506373#1.0_2" intLanes=":gneJ95_0_0 :gneJ95_0_1" shape="85490.90,75013.89 85495.31,75005.14 85492.10,75005.31 85488.95,75011.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ97" type="zipper" x="85176.70" y="74825.57" incLanes="101506373#2.0_0 101506373#2.0_1 101506373#2.0_2" intLanes=":gneJ97_0_0 :gneJ97_0_1" shape="85175.37,74830.52 85180.56,74822.21 85177.20,74822.03 85173.68,74827.49">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="101506373#1.0" to="101506373#1.63" fromLane="1" toLane="0" via=":gneJ95_0_0" dir="s" state="M"/>
    <connection from="101506373#1.0" to="101506373#1.63" fromLane="2" toLane="1" via=":gneJ95_0_1" dir="s" state="M"/>
    <connection from="101506373#1.63" to="101506373#2.0" fromLane="0" toLane="1" via=":2451789953_1_0" dir="s" state="M"/>
    <connection from="101506373#1.63" to="101506373#2.0" fromLane="1" toLane="2" via=":2451789953_1_1" dir="s" state="M"/>
    <connection from="101506373#2.0" to="101506373#2.150" fromLane="1" toLane="0" via=":gneJ97_0_0" dir="s" state="M"/>
    <connection from="101506373#2.0" to="101506373#2.150" fromLane="2" toLane="1" via=":gneJ97_0_1" dir="s" state="M"/>
    <connection from="101506373#2.150" to="101506373#2.2143" fromLane="0" toLane="0" via=":gneJ100_0_0" dir="s" state="M"/>
    <connection from="101506373#2.150" to="101506373#2.2143" fromLane="0" toLane="1" via=":gneJ100_0_1" dir="s" state="M"/>
    <connection from="101506373#2.150" to="101506373#2.2143" fromLane="1" toLane="2" via=":gneJ100_0_2" dir="s" state="M"/>
    <connection from="101506373#2.2143" to="449981827.0" fromLane="0" toLane="0" via=":4468994369_0_0" dir="s" state="M"/>
    <connection from="101506373#2.2143" to="23024319#1.0.0" fromLane="1" toLane="0" via=":4468994369_1_0" dir="s" state="M"/>
    <connection from="101506373#2.2143" to="23024319#1.0.0" fromLane="2" toLane="1" via=":4468994369_1_1" dir="s" state="M"/>
    <connection from="106187860.0.0" to="106187860.0.351" fromLane="0" toLane="0" via=":gneJ304_0_0" dir="s" state="M"/>
    <connection from="106187860.0.351" to="23024319#1.170" fromLane="0" toLane="0" via=":gneJ102_0_0" dir="s" state="M"/>
    <connection from="122719876" to="238559118#1.0.0" fromLane="0" toLane="0" via=":231212829_0_0" dir="s" state="M"/>
    <connection from="122719876" to="238559118#1.0.0" fromLane="1" toLane="0" via=":231212829_0_1" dir="s" state="m"/>
    <connection from="122719876" to="23115074.0" fromLane="1" toLane="0" via=":231212829_2_0" dir="s" state="M"/>
    <connection from="122719876" to="23115074.0" fromLane="2" toLane="1" via=":231212829_2_1" dir="s" state="M"/>
    <connection from="136460610" to="28323355#1.0" fromLane="0" toLane="0" via=":787987523_1_0" dir="s" state="M"/>
    <connection from="136460611#0.69" to="28323356.0" fromLane="0" toLane="0" via=":787979816_0_0" dir="s" state="M"/>
    <connection from="136460611#0.69" to="136460611#1" fromLane="0" toLane="0" via=":787979816_1_0" dir="s" state="M"/>
    <connection from="136460611#1" to="63717386" fromLane="0" toLane="0" via=":787979812_1_0" dir="s" state="M"/>
    <connection from="136460612.0" to="136460612.57" fromLane="0" toLane="0" via=":gneJ351_0_0" dir="s" state="M"/>
    <connection from="139457434#1" to="139457434#2.0" fromLane="0" toLane="1" via=":13829363_1_0" dir="s" state="M"/>
    <connection from="139457434#1" to="139457434#2.0" fromLane="1" toLane="2" via=":13829363_1_1" dir="s" state="M"/>
    <connection from="139457434#2.0" to="139457434#2.132" fromLane="1" toLane="0" via=":gneJ115_0_0" dir="s" state="M"/>
    <connection from="139457434#2.0" to="139457434#2.132" fromLane="2" toLane="1" via=":gneJ115_0_1" dir="s" state="M"/>
    <connection from="139457434#2.132" to="27146231#1.0" fromLane="0" toLane="0" via=":297842965_0_0" dir="s" state="M"/>
    <connection from="139457434#2.132" to="27146231#1.0" fromLane="0" toLane="1" via=":297842965_0_1" dir="s" state="M"/>
    <connection from="139457434#2.132" to="27146231#1.0" fromLane="1" toLane="2" via=":297842965_0_2" dir="s" state="M"/>
    <connection from="142258377.0" to="28809717.374.0" fromLane="0" toLane="0" via=":gneJ160_2_0" dir="s" state="M"/>
    <connection from="151555051" to="28809776#1" fromLane="0" toLane="0" via=":28926617_2_0" dir="s" state="M"/>
    <connection from="183367482.0.0" to="183367482.0.248" fromLane="0" toLane="0" via=":gneJ325_0_0" dir="s" state="M"/>
    <connection from="183367482.0.248" to="303161857#0.0" fromLane="0" toLane="0" via=":28926579_0_0" dir="s" state="M"/>
    <connection from="18801874.0" to="18801874.231" fromLane="0" toLane="0" via=":gneJ287_0_0" dir="s" state="M"/>
    <connection from="194551189.0" to="58177305#2.603" fromLane="0" toLane="0" via=":gneJ212_0_0" dir="s" state="M"/>
    <connection from="19632621.0" to="19632621.275" fromLane="0" toLane="0" via=":gneJ278_0_0" dir="s" state="M"/>
    <connection from="22567077.43" to="183200204" fromLane="0" toLane="0" via=":241897724_0_0" dir="s" state="M"/>
    <connection from="22567079.0.0" to="22567079.0.239" fromLane="0" toLane="0" via=":gneJ283_0_0" dir="s" state="M"/>
    <connection from="22567079.0.239" to="449451988#1.394" fromLane="0" toLane="0" via=":gneJ26_0_0" dir="s" state="M"/>
    <connection from="22721825.26.0.0" to="22721825.26.0.110" fromLane="0" toLane="0" via=":gneJ302_0_0" dir="s" state="M"/>
    <connection from="22721825.26.0.110" to="237240608#1.359" fromLane="0" toLane="0" via=":gneJ90_0_0" dir="s" state="M"/>
    <connection from="22721826.0.0" to="22721826.0.31" fromLane="0" toLane="0" via=":gneJ301_0_0" dir="s" state="M"/>
    <connection from="22722047.102.0.0" to="22722047.102.0.632" fromLane="0" toLane="0" via=":gneJ295_0_0" dir="s" state="M"/>
    <connection from="22722047.102.0.0" to="22722047.102.0.632" fromLane="1" toLane="1" via=":gneJ295_0_1" dir="s" state="M"/>
    <connection from="22722047.102.0.632" to="22722047.102.1339" fromLane="0" toLane="0" via=":gneJ74_0_0" dir="s" state="M"/>
    <connection from="22722047.102.0.632" to="22722047.102.1339" fromLane="0" toLane="1" via=":gneJ74_0_1" dir="s" state="M"/>
    <connection from="22722047.102.0.632" to="22722047.102.1339" fromLane="1" toLane="2" via=":gneJ74_0_2" dir="s" state="M"/>
    <connection from="22722047.102.1339" to="41278400.0" fromLane="0" toLane="0" via=":504667728_0_0" dir="s" state="M"/>
    <connection from="22722047.102.1339" to="46916758.0" fromLane="0" toLane="0" via=":504667728_1_0" dir="s" state="M"/>
    <connection from="22722047.102.1339" to="22722048#1.0" fromLane="1" toLane="0" via=":504667728_2_0" dir="s" state="M"/>
    <connection from="22722047.102.1339" to="22722048#1.0" fromLane="2" toLane="1" via=":504667728_2_1" dir="s" state="M"/>
    <connection from="22722048#1.0" to="22722048#1.262" fromLane="0" toLane="0" via=":gneJ299_0_0" dir="s" state="M"/>
    <connection from="22722048#1.0" to="22722048#1.262" fromLane="1" toLane="1" via=":gneJ299_0_1" dir="s" state="M"/>
    <connection from="22722048#1.262" to="237240602#1.0" fromLane="0" toLane="1" via=":2451789700_1_0" dir="s" state="M"/>
    <connection from="22722048#1.262" to="237240602#1.0" fromLane="1" toLane="2" via=":2451789700_1_1" dir="s" state="M"/>
    <connection from="23024319#1.0.0" to="23024319#1.0.96" fromLane="0" toLane="0" via=":gneJ305_0_0" dir="s" state="M"/>
    <connection from="23024319#1.0.0" to="23024319#1.0.96" fromLane="1" toLane="1" via=":gneJ305_0_1" dir="s" state="M"/>
    <connection from="23024319#1.0.96" to="23024319#1.170" fromLane="0" toLane="1" via=":gneJ102_1_0" dir="s" state="M"/>
    <connection from="23024319#1.0.96" to="23024319#1.170" fromLane="1" toLane="2" via=":gneJ102_1_1" dir="s" state="M"/>
    <connection from="23024319#1.170" to="23024319#1.397" fromLane="1" toLane="0" via=":gneJ104_0_0" dir="s" state="M"/>
    <connection from="23024319#1.170" to="23024319#1.397" fromLane="2" toLane="1" via=":gneJ104_0_1" dir="s" state="M"/>
    <connection from="23024319#1.3604" to="41473809.0" fromLane="0" toLane="0" via=":2450600561_0_0" dir="s" state="M"/>
    <connection from="23024319#1.3604" to="237111039#1.0" fromLane="1" toLane="0" via=":2450600561_1_0" dir="s" state="M"/>
    <connection from="23024319#1.3604" to="237111039#1.0" fromLane="2" toLane="1" via=":2450600561_1_1" dir="s" state="M"/>
    <connection from="23024319#1.397" to="23024319#1.3604" fromLane="0" toLane="0" via=":gneJ108_0_0" dir="s" state="M"/>
    <connection from="23024319#1.397" to="23024319#1.3604" fromLane="0" toLane="1" via=":gneJ108_0_1" dir="s" state="M"/>
    <connection from="23024319#1.397" to="23024319#1.3604" fromLane="1" toLane="2" via=":gneJ108_0_2" dir="s" state="M"/>
    <connection from="23115074.0" to="23115074.312" fromLane="0" toLane="1" via=":gneJ18_1_0" dir="s" state="M"/>
    <connection from="23115074.0" to="23115074.312" fromLane="1" toLane="2" via=":gneJ18_1_1" dir="s" state="M"/>
    <connection from="23115074.312" to="238559101#1.0.0" fromLane="1" toLane="0" via=":2463817134_0_0" dir="s" state="M"/>
    <connection from="23115074.312" to="238559101#1.0.0" fromLane="2" toLane="1" via=":2463817134_0_1" dir="s" state="M"/>
    <connection from="23159399#2" to="122719876" fromLane="0" toLane="1" via=":703328270_1_0" dir="s" state="M"/>
    <connection from="23159399#2" to="122719876" fromLane="1" toLane="2" via=":703328270_1_1" dir="s" state="M"/>
    <connection from="23384388.0" to="57377951.1310" fromLane="0" toLane="0" via=":gneJ12_0_0" dir="s" state="M"/>
    <connection from="235292745#1.0" to="58177295#0.198.0" fromLane="0" toLane="0" via=":gneJ195_0_0" dir="s" state="M"/>
    <connection from="235292745#1.0" to="235292745#1.162" fromLane="1" toLane="0" via=":gneJ195_1_0" dir="s" state="M"/>
    <connection from="235292745#1.0" to="235292745#1.162" fromLane="2" toLane="1" via=":gneJ195_1_1" dir="s" state="M"/>
    <connection from="235292745#1.1024" to="235292745#2.0" fromLane="1" toLane="0" via=":2433743243_0_0" dir="s" state="M"/>
    <connection from="235292745#1.1024" to="235292745#2.0" fromLane="2" toLane="1" via=":2433743243_0_1" dir="s" state="M"/>
    <connection from="235292745#1.162" to="235292745#1.1024" fromLane="0" toLane="1" via=":gneJ201_1_0" dir="s" state="M"/>
    <connection from="235292745#1.162" to="235292745#1.1024" fromLane="1" toLane="2" via=":gneJ201_1_1" dir="s" state="M"/>
    <connection from="235292745#2.0" to="235292745#2.2158" fromLane="0" toLane="1" via=":gneJ204_1_0" dir="s" state="M"/>
    <connection from="235292745#2.0" to="235292745#2.2158" fromLane="1" toLane="2" via=":gneJ204_1_1" dir="s" state="M"/>
    <connection from="235292745#2.2158" to="53187988.95" fromLane="0" toLane="0" via=":gneJ206_0_0" dir="s" state="M"/>
    <connection from="235292745#2.2158" to="58177305#2.82" fromLane="1" toLane="0" via=":gneJ206_1_0" dir="s" state="M"/>
    <connection from="235292745#2.2158" to="58177305#2.82" fromLane="2" toLane="1" via=":gneJ206_1_1" dir="s" state="M"/>
    <connection from="235292746#1.0" to="28323646.219.0" fromLane="0" toLane="0" via=":gneJ170_0_0" dir="s" state="M"/>
    <connection from="235292746#1.0" to="235292746#1.216" fromLane="1" toLane="0" via=":gneJ170_1_0" dir="s" state="M"/>
    <connection from="235292746#1.0" to="235292746#1.216" fromLane="2" toLane="1" via=":gneJ170_1_1" dir="s" state="M"/>
    <connection from="235292746#1.216" to="235292746#1.490" fromLane="0" toLane="1" via=":gneJ171_1_0" dir="s" state="M"/>
    <connection from="235292746#1.216" to="235292746#1.490" fromLane="1" toLane="2" via=":gneJ171_1_1" dir="s" state="M"/>
    <connection from="235292746#1.490" to="43734945#1.0" fromLane="1" toLane="0" via=":2433743304_0_0" dir="s" state="M"/>
    <connection from="235292746#1.490" to="43734945#1.0" fromLane="2" toLane="1" via=":2433743304_0_1" dir="s" state="M"/>
    <connection from="237111029#1.0" to="237111029#1.254" fromLane="1" toLane="0" via=":gneJ113_0_0" dir="s" state="M"/>
    <connection from="237111029#1.0" to="237111029#1.254" fromLane="2" toLane="1" via=":gneJ113_0_1" dir="s" state="M"/>
    <connection from="237111029#1.254" to="24423567.0" fromLane="0" toLane="0" via=":13830113_0_0" dir="s" state="M"/>
    <connection from="237111029#1.254" to="139457434#1" fromLane="0" toLane="0" via=":13830113_1_0" dir="s" state="M"/>
    <connection from="237111029#1.254" to="139457434#1" fromLane="1" toLane="1" via=":13830113_1_1" dir="s" state="M"/>
    <connection from="237111039#1.0" to="237111039#1.123" fromLane="0" toLane="0" via=":gneJ306_0_0" dir="s" state="M"/>
    <connection from="237111039#1.0" to="237111039#1.123" fromLane="1" toLane="1" via=":gneJ306_0_1" dir="s" state="M"/>
    <connection from="237111039#1.123" to="237111040#1.0" fromLane="0" toLane="1" via=":4468994350_1_0" dir="s" state="M"/>
    <connection from="237111039#1.123" to="237111040#1.0" fromLane="1" toLane="2" via=":4468994350_1_1" dir="s" state="M"/>
    <connection from="237111040#1.0" to="237111040#1.236.0" fromLane="1" toLane="0" via=":gneJ110_0_0" dir="s" state="M"/>
    <connection from="237111040#1.0" to="237111040#1.236.0" fromLane="2" toLane="1" via=":gneJ110_0_1" dir="s" state="M"/>
    <connection from="237111040#1.236.0" to="237111040#1.236.1222" fromLane="0" toLane="0" via=":gneJ310_0_0" dir="s" state="M"/>
    <connection from="237111040#1.236.0" to="237111040#1.236.1222" fromLane="1" toLane="1" via=":gneJ310_0_1" dir="s" state="M"/>
    <connection from="237111040#1.236.1222" to="237111029#1.0" fromLane="0" toLane="1" via=":2450600835_1_0" dir="s" state="M"/>
    <connection from="237111040#1.236.1222" to="237111029#1.0" fromLane="1" toLane="2" via=":2450600835_1_1" dir="s" state="M"/>
    <connection from="237240602#1.0" to="237240602#1.205" fromLane="1" toLane="0" via=":gneJ76_0_0" dir="s" state="M"/>
    <connection from="237240602#1.0" to="237240602#1.205" fromLane="2" toLane="1" via=":gneJ76_0_1" dir="s" state="M"/>
    <connection from="237240602#1.205" to="237240602#1.5194" fromLane="0" toLane="0" via=":gneJ78_0_0" dir="s" state="M"/>
    <connection from="237240602#1.205" to="237240602#1.5194" fromLane="0" toLane="1" via=":gneJ78_0_1" dir="s" state="M"/>
    <connection from="237240602#1.205" to="237240602#1.5194" fromLane="1" toLane="2" via=":gneJ78_0_2" dir="s" state="M"/>
    <connection from="237240602#1.5194" to="449751531" fromLane="0" toLane="0" via=":13832493_0_0" dir="s" state="M"/>
    <connection from="237240602#1.5194" to="237240608#1.0.0" fromLane="1" toLane="0" via=":13832493_1_0" dir="s" state="M"/>
    <connection from="237240602#1.5194" to="237240608#1.0.0" fromLane="2" toLane="1" via=":13832493_1_1" dir="s" state="M"/>
    <connection from="237240608#1.0.0" to="237240608#1.0.190" fromLane="0" toLane="0" via=":gneJ300_0_0" dir="s" state="M"/>
    <connection from="237240608#1.0.0" to="237240608#1.0.190" fromLane="1" toLane="1" via=":gneJ300_0_1" dir="s" state="M"/>
    <connection from="237240608#1.0.190" to="237240608#1.359" fromLane="0" toLane="1" via=":gneJ90_1_0" dir="s" state="M"/>
    <connection from="237240608#1.0.190" to="237240608#1.359" fromLane="1" toLane="2" via=":gneJ90_1_1" dir="s" state="M"/>
    <connection from="237240608#1.359" to="237240608#2.114" fromLane="1" toLane="0" via=":gneJ92_0_0" dir="s" state="M"/>
    <connection from="237240608#1.359" to="237240608#2.114" fromLane="2" toLane="1" via=":gneJ92_0_1" dir="s" state="M"/>
    <connection from="237240608#2.114" to="237240608#2.2575" fromLane="0" toLane="0" via=":gneJ93_0_0" dir="s" state="M"/>
    <connection from="237240608#2.114" to="237240608#2.2575" fromLane="0" toLane="1" via=":gneJ93_0_1" dir="s" state="M"/>
    <connection from="237240608#2.114" to="237240608#2.2575" fromLane="1" toLane="2" via=":gneJ93_0_2" dir="s" state="M"/>
    <connection from="237240608#2.2575" to="449759664" fromLane="0" toLane="0" via=":504667734_0_0" dir="s" state="M"/>
    <connection from="237240608#2.2575" to="449759660#1" fromLane="1" toLane="0" via=":504667734_1_0" dir="s" state="M"/>
    <connection from="237240608#2.2575" to="449759660#1" fromLane="2" toLane="1" via=":504667734_1_1" dir="s" state="M"/>
    <connection from="238306258#1.0.0" to="238306258#1.0.46" fromLane="0" toLane="0" via=":gneJ289_0_0" dir="s" state="M"/>
    <connection from="238306258#1.0.46" to="238306269" fromLane="0" toLane="0" via=":gneJ45_0_0" dir="s" state="M"/>
    <connection from="238306266.0" to="238306266.2533" fromLane="0" toLane="0" via=":gneJ48_0_0" dir="s" state="M"/>
    <connection from="238306266.0" to="238306266.2533" fromLane="0" toLane="1" via=":gneJ48_0_1" dir="s" state="M"/>
    <connection from="238306266.0" to="238306266.2533" fromLane="1" toLane="2" via=":gneJ48_0_2" dir="s" state="M"/>
    <connection from="238306266.0" to="238306266.2533" fromLane="2" toLane="3" via=":gneJ48_0_3" dir="s" state="M"/>
    <connection from="238306266.2533" to="238306272#0.33" fromLane="0" toLane="0" via=":gneJ50_0_0" dir="s" state="M"/>
    <connection from="238306266.2533" to="34853034.74.0" fromLane="1" toLane="0" via=":gneJ50_1_0" dir="s" state="M"/>
    <connection from="238306266.2533" to="34853034.74.0" fromLane="2" toLane="1" via=":gneJ50_1_1" dir="s" state="M"/>
    <connection from="238306266.2533" to="34853034.74.0" fromLane="3" toLane="2" via=":gneJ50_1_2" dir="s" state="M"/>
    <connection from="238306269" to="238306266.0" fromLane="1" toLane="0" via=":2461520220_0_0" dir="s" state="M"/>
    <connection from="238306269" to="238306266.0" fromLane="2" toLane="1" via=":2461520220_0_1" dir="s" state="M"/>
    <connection from="238306269" to="238306266.0" fromLane="3" toLane="2" via=":2461520220_0_2" dir="s" state="M"/>
    <connection from="238306272#0.33" to="74527729.0" fromLane="0" toLane="0" via=":407837860_0_0" dir="s" state="M"/>
    <connection from="238306272#0.33" to="238306272#1" fromLane="0" toLane="0" via=":407837860_1_0" dir="s" state="M"/>
    <connection from="238306272#1" to="238306272#2" fromLane="0" toLane="0" via=":880781293_1_0" dir="s" state="M"/>
    <connection from="238306272#2" to="74527717.0" fromLane="0" toLane="0" via=":880781341_0_0" dir="s" state="M"/>
    <connection from="238306272#2" to="74527714#1.0" fromLane="0" toLane="0" via=":880781341_1_0" dir="s" state="M"/>
    <connection from="238306276#1.0.0" to="238306276#1.0.478" fromLane="0" toLane="0" via=":gneJ288_0_0" dir="s" state="M"/>
    <connection from="238306276#1.0.0" to="238306276#1.0.478" fromLane="1" toLane="1" via=":gneJ288_0_1" dir="s" state="M"/>
    <connection from="238306276#1.0.0" to="238306276#1.0.478" fromLane="2" toLane="2" via=":gneJ288_0_2" dir="s" state="M"/>
    <connection from="238306276#1.0.478" to="238306269" fromLane="0" toLane="1" via=":gneJ45_1_0" dir="s" state="M"/>
    <connection from="238306276#1.0.478" to="238306269" fromLane="1" toLane="2" via=":gneJ45_1_1" dir="s" state="M"/>
    <connection from="238306276#1.0.478" to="238306269" fromLane="2" toLane="3" via=":gneJ45_1_2" dir="s" state="M"/>
    <connection from="238459506.0" to="238459506.6" fromLane="1" toLane="0" via=":gneJ39_0_0" dir="s" state="M"/>
    <connection from="238459506.0" to="238459506.6" fromLane="2" toLane="1" via=":gneJ39_0_1" dir="s" state="M"/>
    <connection from="238459506.0" to="238459506.6" fromLane="3" toLane="2" via=":gneJ39_0_2" dir="s" state="M"/>
    <connection from="238459506.6" to="238459509.0" fromLane="0" toLane="0" via=":2462940276_0_0" dir="s" state="M"/>
    <connection from="238459506.6" to="238459509.0" fromLane="1" toLane="1" via=":2462940276_0_1" dir="s" state="M"/>
    <connection from="238459506.6" to="238459509.0" fromLane="2" toLane="2" via=":2462940276_0_2" dir="s" state="M"/>
    <connection from="238459509.0" to="238459509.2049.0" fromLane="0" toLane="0" via=":gneJ41_0_0" dir="s" state="M"/>
    <connection from="238459509.0" to="238459509.2049.0" fromLane="0" toLane="1" via=":gneJ41_0_1" dir="s" state="M"/>
    <connection from="238459509.0" to="238459509.2049.0" fromLane="1" toLane="2" via=":gneJ41_0_2" dir="s" state="M"/>
    <connection from="238459509.0" to="238459509.2049.0" fromLane="2" toLane="3" via=":gneJ41_0_3" dir="s" state="M"/>
    <connection from="238459509.2049.0" to="238459509.2049.140" fromLane="0" toLane="0" via=":gneJ264_0_0" dir="s" state="M"/>
    <connection from="238459509.2049.0" to="238459509.2049.140" fromLane="1" toLane="1" via=":gneJ264_0_1" dir="s" state="M"/>
    <connection from="238459509.2049.0" to="238459509.2049.140" fromLane="2" toLane="2" via=":gneJ264_0_2" dir="s" state="M"/>
    <connection from="238459509.2049.0" to="238459509.2049.140" fromLane="3" toLane="3" via=":gneJ264_0_3" dir="s" state="M"/>
    <connection from="238459509.2049.140" to="18801874.0" fromLane="0" toLane="0" via=":2461520558_0_0" dir="s" state="M"/>
    <connection from="238459509.2049.140" to="238306276#1.0.0" fromLane="1" toLane="0" via=":2461520558_1_0" dir="s" state="M"/>
    <connection from="238459509.2049.140" to="238306276#1.0.0" fromLane="2" toLane="1" via=":2461520558_1_1" dir="s" state="M"/>
    <connection from="238459509.2049.140" to="238306276#1.0.0" fromLane="3" toLane="2" via=":2461520558_1_2" dir="s" state="M"/>
    <connection from="238459511.0" to="238459528#1.0" fromLane="0" toLane="0" via=":13832464_0_0" dir="s" state="M"/>
    <connection from="238459514#1" to="238459528#1.0" fromLane="0" toLane="1" via=":13832464_1_0" dir="s" state="M"/>
    <connection from="238459514#1" to="238459528#1.0" fromLane="1" toLane="2" via=":13832464_1_1" dir="s" state="M"/>
    <connection from="238459528#1.0" to="238459528#1.269" fromLane="1" toLane="0" via=":gneJ34_0_0" dir="s" state="M"/>
    <connection from="238459528#1.0" to="238459528#1.269" fromLane="2" toLane="1" via=":gneJ34_0_1" dir="s" state="M"/>
    <connection from="238459528#1.269" to="238459506.0" fromLane="0" toLane="2" via=":2462940312_2_0" dir="s" state="M"/>
    <connection from="238459528#1.269" to="238459506.0" fromLane="1" toLane="3" via=":2462940312_2_1" dir="s" state="M"/>
    <connection from="238459542" to="69146156.0" fromLane="0" toLane="0" via=":829440931_0_0" dir="s" state="M"/>
    <connection from="238459542" to="246591992" fromLane="0" toLane="0" via=":829440931_1_0" dir="s" state="M"/>
    <connection from="238459542" to="246591992" fromLane="1" toLane="1" via=":829440931_1_1" dir="s" state="M"/>
    <connection from="238459551.0" to="238459551.405" fromLane="0" toLane="0" via=":gneJ286_0_0" dir="s" state="M"/>
    <connection from="238459551.0" to="238459551.405" fromLane="1" toLane="1" via=":gneJ286_0_1" dir="s" state="M"/>
    <connection from="238459551.405" to="238459506.0" fromLane="0" toLane="0" via=":2462940312_0_0" dir="s" state="M"/>
    <connection from="238459551.405" to="238459506.0" fromLane="1" toLane="1" via=":2462940312_0_1" dir="s" state="M"/>
    <connection from="238551815.0.0.193" to="449451988#1.564.2845" fromLane="0" toLane="0" via=":gneJ251_0_0" dir="s" state="M"/>
    <connection from="238559090.103.0.0" to="238559090.103.0.22" fromLane="0" toLane="0" via=":gneJ281_0_0" dir="s" state="M"/>
    <connection from="238559090.103.0.22" to="23115074.312" fromLane="0" toLane="0" via=":gneJ18_0_0" dir="s" state="M"/>
    <connection from="238559101#1.0.0" to="238559101#1.0.456" fromLane="0" toLane="0" via=":gneJ282_0_0" dir="s" state="M"/>
    <connection from="238559101#1.0.0" to="238559101#1.0.456" fromLane="1" toLane="1" via=":gneJ282_0_1" dir="s" state="M"/>
    <connection from="238559101#1.0.456" to="238559101#1.3366" fromLane="0" toLane="0" via=":gneJ22_0_0" dir="s" state="M"/>
    <connection from="238559101#1.0.456" to="238559101#1.3366" fromLane="0" toLane="1" via=":gneJ22_0_1" dir="s" state="M"/>
    <connection from="238559101#1.0.456" to="238559101#1.3366" fromLane="1" toLane="2" via=":gneJ22_0_2" dir="s" state="M"/>
    <connection from="238559101#1.3366" to="22567077.43" fromLane="0" toLane="0" via=":gneJ20_0_0" dir="s" state="M"/>
    <connection from="238559101#1.3366" to="449451988#1.38" fromLane="1" toLane="0" via=":gneJ20_1_0" dir="s" state="M"/>
    <connection from="238559101#1.3366" to="449451988#1.38" fromLane="2" toLane="1" via=":gneJ20_1_1" dir="s" state="M"/>
    <connection from="238559118#1.0.0" to="238559118#1.0.169" fromLane="0" toLane="0" via=":gneJ280_0_0" dir="s" state="M"/>
    <connection from="24384582.0" to="24384582.65" fromLane="0" toLane="0" via=":gneJ323_0_0" dir="s" state="M"/>
    <connection from="24384582.65" to="56250003#1.0.103.203" fromLane="0" toLane="0" via=":gneJ335_0_0" dir="s" state="M"/>
    <connection from="24423567.0" to="24423567.131" fromLane="0" toLane="0" via=":gneJ267_0_0" dir="s" state="M"/>
    <connection from="246591992" to="69146153.0" fromLane="0" toLane="0" via=":2462939999_0_0" dir="s" state="M"/>
    <connection from="246591992" to="238459511.0" fromLane="1" toLane="0" via=":2462939999_1_0" dir="s" state="M"/>
    <connection from="259277047#1.0.0" to="259277047#1.0.150" fromLane="0" toLane="0" via=":gneJ355_0_0" dir="s" state="M"/>
    <connection from="259277047#1.0.150" to="235292745#1.1024" fromLane="0" toLane="0" via=":gneJ201_0_0" dir="s" state="M"/>
    <connection from="27146140#1.0" to="27146140#1.301" fromLane="0" toLane="1" via=":gneJ140_1_0" dir="s" state="M"/>
    <connection from="27146140#1.0" to="27146140#1.301" fromLane="1" toLane="2" via=":gneJ140_1_1" dir="s" state="M"/>
    <connection from="27146140#1.301" to="27146140#2" fromLane="1" toLane="0" via=":13832323_0_0" dir="s" state="M"/>
    <connection from="27146140#1.301" to="27146140#2" fromLane="2" toLane="1" via=":13832323_0_1" dir="s" state="M"/>
    <connection from="27146140#2" to="56250003#0" fromLane="0" toLane="0" via=":13832113_0_0" dir="s" state="M"/>
    <connection from="27146140#2" to="56250003#0" fromLane="1" toLane="1" via=":13832113_0_1" dir="s" state="M"/>
    <connection from="27146230.101.0" to="27146230.101.99.0" fromLane="0" toLane="0" via=":gneJ268_0_0" dir="s" state="M"/>
    <connection from="27146230.101.99.0" to="27146230.101.99.14" fromLane="0" toLane="0" via=":gneJ311_0_0" dir="s" state="M"/>
    <connection from="27146231#1.0" to="27146230.101.0" fromLane="0" toLane="0" via=":gneJ118_0_0" dir="s" state="M"/>
    <connection from="27146231#1.0" to="27146231#1.90.0" fromLane="1" toLane="0" via=":gneJ118_1_0" dir="s" state="M"/>
    <connection from="27146231#1.0" to="27146231#1.90.0" fromLane="2" toLane="1" via=":gneJ118_1_1" dir="s" state="M"/>
    <connection from="27146231#1.389" to="27146231#2.0" fromLane="1" toLane="0" via=":2442968046_0_0" dir="s" state="M"/>
    <connection from="27146231#1.389" to="27146231#2.0" fromLane="2" toLane="1" via=":2442968046_0_1" dir="s" state="M"/>
    <connection from="27146231#1.90.0" to="27146231#1.90.65" fromLane="0" toLane="0" via=":gneJ312_0_0" dir="s" state="M"/>
    <connection from="27146231#1.90.0" to="27146231#1.90.65" fromLane="1" toLane="1" via=":gneJ312_0_1" dir="s" state="M"/>
    <connection from="27146231#1.90.65" to="27146231#1.389" fromLane="0" toLane="1" via=":gneJ121_1_0" dir="s" state="M"/>
    <connection from="27146231#1.90.65" to="27146231#1.389" fromLane="1" toLane="2" via=":gneJ121_1_1" dir="s" state="M"/>
    <connection from="27146231#2.0" to="27146231#2.2698" fromLane="0" toLane="0" via=":gneJ125_0_0" dir="s" state="M"/>
    <connection from="27146231#2.0" to="27146231#2.2698" fromLane="0" toLane="1" via=":gneJ125_0_1" dir="s" state="M"/>
    <connection from="27146231#2.0" to="27146231#2.2698" fromLane="1" toLane="2" via=":gneJ125_0_2" dir="s" state="M"/>
    <connection from="27146231#2.2698" to="27146256.0" fromLane="0" toLane="0" via=":gneJ124_0_0" dir="s" state="M"/>
    <connection from="27146231#2.2698" to="62830645#1.275.0.48.0" fromLane="0" toLane="0" via=":gneJ124_1_0" dir="s" state="M"/>
    <connection from="27146231#2.2698" to="62830645#1.119" fromLane="1" toLane="0" via=":gneJ124_2_0" dir="s" state="M"/>
    <connection from="27146231#2.2698" to="62830645#1.119" fromLane="2" toLane="1" via=":gneJ124_2_1" dir="s" state="M"/>
    <connection from="27146255.0" to="27146255.255.0" fromLane="0" toLane="0" via=":gneJ317_0_0" dir="s" state="M"/>
    <connection from="27146255.255.0" to="62830645#1.275.0.48.421" fromLane="0" toLane="0" via=":gneJ370_0_0" dir="s" state="m"/>
    <connection from="27146256.0" to="27146256.70" fromLane="0" toLane="0" via=":gneJ314_0_0" dir="s" state="M"/>
    <connection from="27146259.0.16" to="27146259.50" fromLane="0" toLane="0" via=":gneJ316_0_0" dir="s" state="M"/>
    <connection from="27146260.0" to="27146260.147.0" fromLane="0" toLane="0" via=":gneJ315_0_0" dir="s" state="M"/>
    <connection from="27146260.147.0" to="62830645#1.275.0.48.157" fromLane="0" toLane="0" via=":gneJ366_0_0" dir="s" state="m"/>
    <connection from="27600121.0.32.0" to="27600121.0.32.118" fromLane="0" toLane="0" via=":gneJ347_0_0" dir="s" state="M"/>
    <connection from="27600121.0.32.118" to="43734919#1.608" fromLane="0" toLane="0" via=":gneJ180_0_0" dir="s" state="M"/>
    <connection from="27600170.295.0.0" to="27600170.295.0.112" fromLane="0" toLane="0" via=":gneJ346_0_0" dir="s" state="M"/>
    <connection from="28070893.0" to="235292745#2.2158" fromLane="0" toLane="0" via=":gneJ204_0_0" dir="s" state="M"/>
    <connection from="28129993.16.0.0" to="28129993.16.0.49" fromLane="0" toLane="0" via=":gneJ358_0_0" dir="s" state="M"/>
    <connection from="28129993.16.0.49" to="58177305#6.243" fromLane="0" toLane="0" via=":gneJ235_0_0" dir="s" state="M"/>
    <connection from="28129995.0.63.0" to="28129995.0.63.100" fromLane="0" toLane="0" via=":gneJ357_0_0" dir="s" state="M"/>
    <connection from="282755056.0.0" to="282755056.0.139" fromLane="0" toLane="0" via=":gneJ342_0_0" dir="s" state="M"/>
    <connection from="282755056.0.0" to="282755056.0.139" fromLane="1" toLane="1" via=":gneJ342_0_1" dir="s" state="M"/>
    <connection from="282755056.0.139" to="235292746#1.0" fromLane="0" toLane="0" via=":28923985_0_0" dir="s" state="M"/>
    <connection from="282755056.0.139" to="235292746#1.0" fromLane="0" toLane="1" via=":28923985_0_1" dir="s" state="M"/>
    <connection from="282755056.0.139" to="235292746#1.0" fromLane="1" toLane="2" via=":28923985_0_2" dir="s" state="M"/>
    <connection from="28323355#0.0" to="28323355#0.286" fromLane="0" toLane="0" via=":gneJ352_0_0" dir="s" state="M"/>
    <connection from="28323355#0.286" to="28323355#1.0" fromLane="0" toLane="0" via=":787987523_0_0" dir="s" state="m"/>
    <connection from="28323355#1.0" to="43734938#2.817" fromLane="0" toLane="0" via=":gneJ189_2_0" dir="s" state="M"/>
    <connection from="28323356.0" to="28323356.84" fromLane="0" toLane="0" via=":gneJ349_0_0" dir="s" state="M"/>
    <connection from="28323363#1.0" to="28323363#1.1515" fromLane="0" toLane="0" via=":gneJ353_0_0" dir="s" state="M"/>
    <connection from="28323363#1.0" to="28323363#1.1515" fromLane="1" toLane="1" via=":gneJ353_0_1" dir="s" state="M"/>
    <connection from="28323363#1.1515" to="235292745#1.0" fromLane="0" toLane="0" via=":721619926_0_0" dir="s" state="M"/>
    <connection from="28323363#1.1515" to="235292745#1.0" fromLane="0" toLane="1" via=":721619926_0_1" dir="s" state="M"/>
    <connection from="28323363#1.1515" to="235292745#1.0" fromLane="1" toLane="2" via=":721619926_0_2" dir="s" state="M"/>
    <connection from="28323483.0" to="28323483.202" fromLane="0" toLane="0" via=":gneJ350_0_0" dir="s" state="M"/>
    <connection from="28323483.202" to="63717386" fromLane="0" toLane="0" via=":787979812_0_0" dir="s" state="m"/>
    <connection from="28323646.219.0" to="28323646.219.137.0" fromLane="0" toLane="0" via=":gneJ343_0_0" dir="s" state="M"/>
    <connection from="28323648.0.0.16" to="28323648.0.122" fromLane="0" toLane="0" via=":gneJ344_0_0" dir="s" state="M"/>
    <connection from="28323648.0.122" to="235292746#1.490" fromLane="0" toLane="0" via=":gneJ171_0_0" dir="s" state="M"/>
    <connection from="28809717.0" to="28809717.374.0" fromLane="0" toLane="1" via=":gneJ160_0_0" dir="s" state="M"/>
    <connection from="28809717.0" to="28809717.374.0" fromLane="1" toLane="2" via=":gneJ160_0_1" dir="s" state="M"/>
    <connection from="28809717.374.0" to="28809717.374.195" fromLane="0" toLane="0" via=":gneJ339_0_0" dir="s" state="M"/>
    <connection from="28809717.374.0" to="28809717.374.195" fromLane="1" toLane="1" via=":gneJ339_0_1" dir="s" state="M"/>
    <connection from="28809717.374.0" to="28809717.374.195" fromLane="2" toLane="2" via=":gneJ339_0_2" dir="s" state="M"/>
    <connection from="28809717.374.195" to="28809717.975" fromLane="0" toLane="0" via=":gneJ162_0_0" dir="s" state="M"/>
    <connection from="28809717.374.195" to="28809717.975" fromLane="0" toLane="1" via=":gneJ162_0_1" dir="s" state="M"/>
    <connection from="28809717.374.195" to="28809717.975" fromLane="1" toLane="2" via=":gneJ162_0_2" dir="s" state="M"/>
    <connection from="28809717.374.195" to="28809717.975" fromLane="2" toLane="3" via=":gneJ162_0_3" dir="s" state="M"/>
    <connection from="28809717.975" to="57379607.0.0" fromLane="0" toLane="0" via=":28923951_0_0" dir="s" state="M"/>
    <connection from="28809717.975" to="57379607.0.0" fromLane="1" toLane="1" via=":28923951_0_1" dir="s" state="M"/>
    <connection from="28809717.975" to="23108912.0" fromLane="1" toLane="0" via=":28923951_2_0" dir="s" state="M"/>
    <connection from="28809717.975" to="23108912.0" fromLane="2" toLane="1" via=":28923951_2_1" dir="s" state="M"/>
    <connection from="28809717.975" to="23108912.0" fromLane="3" toLane="2" via=":28923951_2_2" dir="s" state="M"/>
    <connection from="28809776#1" to="28809717.0" fromLane="1" toLane="0" via=":28926618_0_0" dir="s" state="M"/>
    <connection from="28809776#1" to="28809717.0" fromLane="2" toLane="1" via=":28926618_0_1" dir="s" state="M"/>
    <connection from="28809881.0" to="28809881.36" fromLane="0" toLane="0" via=":gneJ271_0_0" dir="s" state="M"/>
    <connection from="28809881.0" to="28809881.36" fromLane="0" toLane="1" via=":gneJ271_0_1" dir="s" state="M"/>
    <connection from="303161857#0.0" to="303161857#0.60" fromLane="1" toLane="0" via=":gneJ326_0_0" dir="s" state="M"/>
    <connection from="303161857#0.0" to="303161857#0.60" fromLane="2" toLane="1" via=":gneJ326_0_1" dir="s" state="M"/>
    <connection from="303161857#0.0" to="303161857#0.60" fromLane="3" toLane="2" via=":gneJ326_0_2" dir="s" state="M"/>
    <connection from="303161857#0.60" to="28809881.0" fromLane="0" toLane="0" via=":28926611_0_0" dir="s" state="M"/>
    <connection from="303161857#0.60" to="303161857#1" fromLane="1" toLane="0" via=":28926611_1_0" dir="s" state="M"/>
    <connection from="303161857#0.60" to="303161857#1" fromLane="2" toLane="1" via=":28926611_1_1" dir="s" state="M"/>
    <connection from="303161857#1" to="99942334" fromLane="0" toLane="0" via=":28926614_0_0" dir="s" state="M"/>
    <connection from="303161857#1" to="99942334" fromLane="1" toLane="1" via=":28926614_0_1" dir="s" state="M"/>
    <connection from="304662733.13" to="304662733.351" fromLane="0" toLane="0" via=":gneJ322_0_0" dir="s" state="M"/>
    <connection from="315895700" to="139457434#2.0" fromLane="0" toLane="0" via=":13829363_0_0" dir="s" state="M"/>
    <connection from="315895702.0.0" to="315895702.0.23" fromLane="0" toLane="0" via=":gneJ313_0_0" dir="s" state="M"/>
    <connection from="315895702.0.23" to="27146231#1.389" fromLane="0" toLane="0" via=":gneJ121_0_0" dir="s" state="M"/>
    <connection from="34167770.0" to="34167770.305" fromLane="0" toLane="0" via=":gneJ309_0_0" dir="s" state="M"/>
    <connection from="34167770.305" to="237111029#1.0" fromLane="0" toLane="0" via=":2450600835_0_0" dir="s" state="M"/>
    <connection from="34853034.1305" to="449605652#1.218" fromLane="1" toLane="0" via=":gneJ58_0_0" dir="s" state="M"/>
    <connection from="34853034.1305" to="449605652#1.218" fromLane="2" toLane="1" via=":gneJ58_0_1" dir="s" state="M"/>
    <connection from="34853034.1305" to="449605652#1.218" fromLane="3" toLane="2" via=":gneJ58_0_2" dir="s" state="M"/>
    <connection from="34853034.74.0" to="34853034.74.637" fromLane="0" toLane="0" via=":gneJ293_0_0" dir="s" state="M"/>
    <connection from="34853034.74.0" to="34853034.74.637" fromLane="1" toLane="1" via=":gneJ293_0_1" dir="s" state="M"/>
    <connection from="34853034.74.0" to="34853034.74.637" fromLane="2" toLane="2" via=":gneJ293_0_2" dir="s" state="M"/>
    <connection from="34853034.74.637" to="34853034.1305" fromLane="0" toLane="1" via=":gneJ56_1_0" dir="s" state="M"/>
    <connection from="34853034.74.637" to="34853034.1305" fromLane="1" toLane="2" via=":gneJ56_1_1" dir="s" state="M"/>
    <connection from="34853034.74.637" to="34853034.1305" fromLane="2" toLane="3" via=":gneJ56_1_2" dir="s" state="M"/>
    <connection from="34919801.0" to="34919801.124" fromLane="0" toLane="0" via=":gneJ263_0_0" dir="s" state="M"/>
    <connection from="34919801.124" to="238459542" fromLane="0" toLane="1" via=":409724052_1_0" dir="s" state="M"/>
    <connection from="34919803" to="238459542" fromLane="0" toLane="0" via=":409724052_0_0" dir="s" state="M"/>
    <connection from="41278400.0" to="41278400.121" fromLane="0" toLane="0" via=":gneJ296_0_0" dir="s" state="M"/>
    <connection from="41473809.0" to="41473809.142" fromLane="0" toLane="0" via=":gneJ307_0_0" dir="s" state="M"/>
    <connection from="41473810.13" to="41473810.184" fromLane="0" toLane="0" via=":gneJ324_0_0" dir="s" state="M"/>
    <connection from="42319007" to="101506373#2.0" fromLane="0" toLane="0" via=":2451789953_0_0" dir="s" state="M"/>
    <connection from="42319008" to="101506373#1.0" fromLane="0" toLane="0" via=":2451789804_0_0" dir="s" state="M"/>
    <connection from="43734919#1.0" to="27600170.295.0.0" fromLane="0" toLane="0" via=":gneJ178_0_0" dir="s" state="M"/>
    <connection from="43734919#1.0" to="43734919#1.292" fromLane="1" toLane="0" via=":gneJ178_1_0" dir="s" state="M"/>
    <connection from="43734919#1.0" to="43734919#1.292" fromLane="2" toLane="1" via=":gneJ178_1_1" dir="s" state="M"/>
    <connection from="43734919#1.292" to="43734919#1.608" fromLane="0" toLane="1" via=":gneJ180_1_0" dir="s" state="M"/>
    <connection from="43734919#1.292" to="43734919#1.608" fromLane="1" toLane="2" via=":gneJ180_1_1" dir="s" state="M"/>
    <connection from="43734919#1.608" to="43734938#1.0.0" fromLane="1" toLane="0" via=":2433743491_0_0" dir="s" state="M"/>
    <connection from="43734919#1.608" to="43734938#1.0.0" fromLane="2" toLane="1" via=":2433743491_0_1" dir="s" state="M"/>
    <connection from="43734938#1.0.0" to="43734938#1.0.592" fromLane="0" toLane="0" via=":gneJ348_0_0" dir="s" state="M"/>
    <connection from="43734938#1.0.0" to="43734938#1.0.592" fromLane="1" toLane="1" via=":gneJ348_0_1" dir="s" state="M"/>
    <connection from="43734938#1.0.592" to="43734938#1.1110" fromLane="0" toLane="0" via=":gneJ274_0_0" dir="s" state="M"/>
    <connection from="43734938#1.0.592" to="43734938#1.1110" fromLane="1" toLane="1" via=":gneJ274_0_1" dir="s" state="M"/>
    <connection from="43734938#1.1110" to="43734938#2.0" fromLane="0" toLane="0" via=":787979824_0_0" dir="s" state="M"/>
    <connection from="43734938#1.1110" to="43734938#2.0" fromLane="0" toLane="1" via=":787979824_0_1" dir="s" state="M"/>
    <connection from="43734938#1.1110" to="43734938#2.0" fromLane="1" toLane="2" via=":787979824_0_2" dir="s" state="M"/>
    <connection from="43734938#2.0" to="136460611#0.69" fromLane="0" toLane="0" via=":gneJ187_0_0" dir="s" state="M"/>
    <connection from="43734938#2.0" to="43734938#2.69" fromLane="1" toLane="0" via=":gneJ187_1_0" dir="s" state="M"/>
    <connection from="43734938#2.0" to="43734938#2.69" fromLane="2" toLane="1" via=":gneJ187_1_1" dir="s" state="M"/>
    <connection from="43734938#2.69" to="43734938#2.817" fromLane="0" toLane="1" via=":gneJ189_0_0" dir="s" state="M"/>
    <connection from="43734938#2.69" to="43734938#2.817" fromLane="1" toLane="2" via=":gneJ189_0_1" dir="s" state="M"/>
    <connection from="43734938#2.817" to="28323363#1.0" fromLane="1" toLane="0" via=":2433743499_0_0" dir="s" state="M"/>
    <connection from="43734938#2.817" to="28323363#1.0" fromLane="2" toLane="1" via=":2433743499_0_1" dir="s" state="M"/>
    <connection from="43734945#1.0" to="43734945#1.1856" fromLane="0" toLane="0" via=":gneJ345_0_0" dir="s" state="M"/>
    <connection from="43734945#1.0" to="43734945#1.1856" fromLane="1" toLane="1" via=":gneJ345_0_1" dir="s" state="M"/>
    <connection from="43734945#1.1856" to="43734919#1.0" fromLane="0" toLane="0" via=":721620146_0_0" dir="s" state="M"/>
    <connection from="43734945#1.1856" to="43734919#1.0" fromLane="0" toLane="1" via=":721620146_0_1" dir="s" state="M"/>
    <connection from="43734945#1.1856" to="43734919#1.0" fromLane="1" toLane="2" via=":721620146_0_2" dir="s" state="M"/>
    <connection from="449451988#1.38" to="449451988#1.394" fromLane="0" toLane="1" via=":gneJ26_1_0" dir="s" state="M"/>
    <connection from="449451988#1.38" to="449451988#1.394" fromLane="1" toLane="2" via=":gneJ26_1_1" dir="s" state="M"/>
    <connection from="449451988#1.394" to="449451988#1.564.0.0" fromLane="1" toLane="0" via=":gneJ28_0_0" dir="s" state="M"/>
    <connection from="449451988#1.394" to="449451988#1.564.0.0" fromLane="2" toLane="1" via=":gneJ28_0_1" dir="s" state="M"/>
    <connection from="449451988#1.564.0.0" to="449451988#1.564.0.66" fromLane="0" toLane="0" via=":gneJ284_0_0" dir="s" state="M"/>
    <connection from="449451988#1.564.0.0" to="449451988#1.564.0.66" fromLane="1" toLane="1" via=":gneJ284_0_1" dir="s" state="M"/>
    <connection from="449451988#1.564.0.66" to="449451988#1.564.2149" fromLane="0" toLane="0" via=":gneJ243_0_0" dir="s" state="M"/>
    <connection from="449451988#1.564.0.66" to="449451988#1.564.2149" fromLane="0" toLane="1" via=":gneJ243_0_1" dir="s" state="M"/>
    <connection from="449451988#1.564.0.66" to="449451988#1.564.2149" fromLane="1" toLane="2" via=":gneJ243_0_2" dir="s" state="M"/>
    <connection from="449451988#1.564.2149" to="449451988#1.564.2226" fromLane="0" toLane="0" via=":gneJ262_0_0" dir="s" state="M"/>
    <connection from="449451988#1.564.2149" to="449451988#1.564.2226" fromLane="1" toLane="1" via=":gneJ262_0_1" dir="s" state="M"/>
    <connection from="449451988#1.564.2149" to="449451988#1.564.2226" fromLane="2" toLane="2" via=":gneJ262_0_2" dir="s" state="M"/>
    <connection from="449451988#1.564.2226" to="238551815.0.0.0" fromLane="0" toLane="0" via=":gneJ242_0_0" dir="r" state="M"/>
    <connection from="449451988#1.564.2226" to="449451988#1.564.2313" fromLane="1" toLane="0" via=":gneJ242_1_0" dir="s" state="M"/>
    <connection from="449451988#1.564.2226" to="449451988#1.564.2313" fromLane="2" toLane="1" via=":gneJ242_1_1" dir="s" state="M"/>
    <connection from="449451988#1.564.2313" to="449451988#1.564.2845" fromLane="0" toLane="1" via=":gneJ251_1_0" dir="s" state="M"/>
    <connection from="449451988#1.564.2313" to="449451988#1.564.2845" fromLane="1" toLane="2" via=":gneJ251_1_1" dir="s" state="M"/>
    <connection from="449451988#1.564.2845" to="449451988#1.564.3022" fromLane="1" toLane="0" via=":gneJ255_0_0" dir="s" state="M"/>
    <connection from="449451988#1.564.2845" to="449451988#1.564.3022" fromLane="2" toLane="1" via=":gneJ255_0_1" dir="s" state="M"/>
    <connection from="449451988#1.564.3022" to="449451988#1.8008" fromLane="0" toLane="0" via=":gneJ29_0_0" dir="s" state="M"/>
    <connection from="449451988#1.564.3022" to="449451988#1.8008" fromLane="0" toLane="1" via=":gneJ29_0_1" dir="s" state="M"/>
    <connection from="449451988#1.564.3022" to="449451988#1.8008" fromLane="1" toLane="2" via=":gneJ29_0_2" dir="s" state="M"/>
    <connection from="449451988#1.8008" to="34919801.0" fromLane="0" toLane="0" via=":409724018_0_0" dir="s" state="M"/>
    <connection from="449451988#1.8008" to="238459514#1" fromLane="1" toLane="0" via=":409724018_1_0" dir="s" state="M"/>
    <connection from="449451988#1.8008" to="238459514#1" fromLane="2" toLane="1" via=":409724018_1_1" dir="s" state="M"/>
    <connection from="449605652#1.218" to="449605652#1.2732" fromLane="0" toLane="0" via=":gneJ62_0_0" dir="s" state="M"/>
    <connection from="449605652#1.218" to="449605652#1.2732" fromLane="0" toLane="1" via=":gneJ62_0_1" dir="s" state="M"/>
    <connection from="449605652#1.218" to="449605652#1.2732" fromLane="1" toLane="2" via=":gneJ62_0_2" dir="s" state="M"/>
    <connection from="449605652#1.218" to="449605652#1.2732" fromLane="2" toLane="3" via=":gneJ62_0_3" dir="s" state="M"/>
    <connection from="449605652#1.2732" to="41278399" fromLane="0" toLane="0" via=":2452567914_0_0" dir="s" state="M"/>
    <connection from="449605652#1.2732" to="449605654#1.0" fromLane="1" toLane="0" via=":2452567914_1_0" dir="s" state="M"/>
    <connection from="449605652#1.2732" to="449605654#1.0" fromLane="2" toLane="1" via=":2452567914_1_1" dir="s" state="M"/>
    <connection from="449605652#1.2732" to="449605654#1.0" fromLane="3" toLane="2" via=":2452567914_1_2" dir="s" state="M"/>
    <connection from="449605654#1.0" to="449605654#1.342" fromLane="0" toLane="1" via=":gneJ63_1_0" dir="s" state="M"/>
    <connection from="449605654#1.0" to="449605654#1.342" fromLane="1" toLane="2" via=":gneJ63_1_1" dir="s" state="M"/>
    <connection from="449605654#1.0" to="449605654#1.342" fromLane="2" toLane="3" via=":gneJ63_1_2" dir="s" state="M"/>
    <connection from="449605654#1.342" to="5547191.117.0" fromLane="0" toLane="0" via=":gneJ67_0_0" dir="s" state="M"/>
    <connection from="449605654#1.342" to="5547191.117.0" fromLane="1" toLane="1" via=":gneJ67_0_1" dir="s" state="M"/>
    <connection from="449605654#1.342" to="22722047.102.0.0" fromLane="2" toLane="0" via=":gneJ67_2_0" dir="s" state="M"/>
    <connection from="449605654#1.342" to="22722047.102.0.0" fromLane="3" toLane="1" via=":gneJ67_2_1" dir="s" state="M"/>
    <connection from="449751531" to="22721826.0.0" fromLane="0" toLane="0" via=":2451790562_0_0" dir="s" state="M"/>
    <connection from="449759660#1" to="101506373#1.0" fromLane="0" toLane="1" via=":2451789804_1_0" dir="s" state="M"/>
    <connection from="449759660#1" to="101506373#1.0" fromLane="1" toLane="2" via=":2451789804_1_1" dir="s" state="M"/>
    <connection from="449759664" to="41278401" fromLane="0" toLane="0" via=":2451790311_0_0" dir="s" state="M"/>
    <connection from="449981827.0" to="449981827.44.0" fromLane="0" toLane="0" via=":gneJ266_0_0" dir="s" state="M"/>
    <connection from="449981827.44.0" to="449981827.44.22" fromLane="0" toLane="0" via=":gneJ303_0_0" dir="s" state="M"/>
    <connection from="46916747#1.0" to="46916747#1.141" fromLane="0" toLane="0" via=":gneJ298_0_0" dir="s" state="M"/>
    <connection from="46916747#1.141" to="237240602#1.0" fromLane="0" toLane="0" via=":2451789700_0_0" dir="s" state="M"/>
    <connection from="46916758.0" to="46916758.263.0" fromLane="0" toLane="0" via=":gneJ265_0_0" dir="s" state="M"/>
    <connection from="46916758.263.0" to="46916758.263.45" fromLane="0" toLane="0" via=":gneJ297_0_0" dir="s" state="M"/>
    <connection from="5488608#1.0" to="58177305#4.618" fromLane="0" toLane="0" via=":gneJ224_0_0" dir="s" state="M"/>
    <connection from="5547191.117.0" to="5547191.117.548" fromLane="0" toLane="0" via=":gneJ294_0_0" dir="s" state="M"/>
    <connection from="5547191.117.0" to="5547191.117.548" fromLane="1" toLane="1" via=":gneJ294_0_1" dir="s" state="M"/>
    <connection from="56029312#0.0" to="56029312#0.64" fromLane="0" toLane="0" via=":gneJ279_0_0" dir="s" state="M"/>
    <connection from="56029312#0.64" to="122719876" fromLane="0" toLane="0" via=":703328270_0_0" dir="s" state="M"/>
    <connection from="56250003#0" to="56250003#1.0.63.0" fromLane="0" toLane="0" via=":13829319_0_0" dir="s" state="M"/>
    <connection from="56250003#0" to="56250003#1.0.63.0" fromLane="0" toLane="1" via=":13829319_0_1" dir="s" state="M"/>
    <connection from="56250003#0" to="56250003#1.0.63.0" fromLane="1" toLane="2" via=":13829319_0_2" dir="s" state="M"/>
    <connection from="56250003#1.0.103.0" to="304662733.13" fromLane="0" toLane="0" via=":gneJ334_0_0" dir="s" state="M"/>
    <connection from="56250003#1.0.103.0" to="56250003#1.0.103.77" fromLane="0" toLane="0" via=":gneJ334_1_0" dir="s" state="M"/>
    <connection from="56250003#1.0.103.203" to="56250003#1.0.103.260" fromLane="1" toLane="0" via=":gneJ337_0_0" dir="s" state="M"/>
    <connection from="56250003#1.0.103.260" to="41473810.13" fromLane="0" toLane="0" via=":gneJ151_0_0" dir="r" state="Z"/>
    <connection from="56250003#1.0.103.260" to="56250003#1.599.0" fromLane="0" toLane="0" via=":gneJ151_1_0" dir="s" state="Z"/>
    <connection from="56250003#1.0.103.77" to="56250003#1.0.103.203" fromLane="0" toLane="1" via=":gneJ335_1_0" dir="s" state="M"/>
    <connection from="56250003#1.0.63.0" to="56250003#1.0.103.0" fromLane="0" toLane="0" via=":gneJ332_0_0" dir="s" state="M"/>
    <connection from="56250003#1.0.63.0" to="56250003#1.0.63.85" fromLane="1" toLane="0" via=":gneJ332_1_0" dir="s" state="M"/>
    <connection from="56250003#1.0.63.0" to="56250003#1.0.63.85" fromLane="2" toLane="1" via=":gneJ332_1_1" dir="s" state="M"/>
    <connection from="56250003#1.0.63.85" to="56250003#1.213" fromLane="0" toLane="0" via=":gneJ148_0_0" dir="s" state="M"/>
    <connection from="56250003#1.0.63.85" to="56250003#1.213" fromLane="1" toLane="1" via=":gneJ148_0_1" dir="s" state="M"/>
    <connection from="56250003#1.213" to="56250003#1.371" fromLane="0" toLane="0" via=":gneJ149_0_0" dir="s" state="M"/>
    <connection from="56250003#1.213" to="56250003#1.371" fromLane="1" toLane="1" via=":gneJ149_0_1" dir="s" state="M"/>
    <connection from="56250003#1.371" to="56250003#1.421" fromLane="0" toLane="0" via=":gneJ150_0_0" dir="s" state="M"/>
    <connection from="56250003#1.371" to="56250003#1.421" fromLane="1" toLane="1" via=":gneJ150_0_1" dir="s" state="M"/>
    <connection from="56250003#1.421" to="56250003#1.599.0" fromLane="0" toLane="1" via=":gneJ151_2_0" dir="s" state="M"/>
    <connection from="56250003#1.421" to="56250003#1.599.0" fromLane="1" toLane="2" via=":gneJ151_2_1" dir="s" state="M"/>
    <connection from="56250003#1.599.0" to="56250003#1.599.103" fromLane="0" toLane="0" via=":gneJ270_0_0" dir="s" state="M"/>
    <connection from="56250003#1.599.0" to="56250003#1.599.103" fromLane="1" toLane="1" via=":gneJ270_0_1" dir="s" state="M"/>
    <connection from="56250003#1.599.0" to="56250003#1.599.103" fromLane="2" toLane="2" via=":gneJ270_0_2" dir="s" state="M"/>
    <connection from="56250003#1.599.103" to="303161857#0.0" fromLane="0" toLane="1" via=":28926579_1_0" dir="s" state="M"/>
    <connection from="56250003#1.599.103" to="303161857#0.0" fromLane="1" toLane="2" via=":28926579_1_1" dir="s" state="M"/>
    <connection from="56250003#1.599.103" to="303161857#0.0" fromLane="2" toLane="3" via=":28926579_1_2" dir="s" state="M"/>
    <connection from="57377947#1.0" to="449605654#1.342" fromLane="0" toLane="0" via=":gneJ63_0_0" dir="s" state="M"/>
    <connection from="57377951.0.0" to="57377951.0.900" fromLane="0" toLane="0" via=":gneJ277_0_0" dir="s" state="M"/>
    <connection from="57377951.0.0" to="57377951.0.900" fromLane="1" toLane="1" via=":gneJ277_0_1" dir="s" state="M"/>
    <connection from="57377951.0.900" to="57377951.1310" fromLane="0" toLane="1" via=":gneJ12_1_0" dir="s" state="M"/>
    <connection from="57377951.0.900" to="57377951.1310" fromLane="1" toLane="2" via=":gneJ12_1_1" dir="s" state="M"/>
    <connection from="57377951.1310" to="19632621.0" fromLane="0" toLane="0" via=":204897487_0_0" dir="s" state="M"/>
    <connection from="57377951.1310" to="23159399#2" fromLane="1" toLane="0" via=":204897487_1_0" dir="s" state="M"/>
    <connection from="57377951.1310" to="23159399#2" fromLane="2" toLane="1" via=":204897487_1_1" dir="s" state="M"/>
    <connection from="57379607.0.0" to="57379607.0.403" fromLane="0" toLane="0" via=":gneJ340_0_0" dir="s" state="M"/>
    <connection from="57379607.0.0" to="57379607.0.403" fromLane="1" toLane="1" via=":gneJ340_0_1" dir="s" state="M"/>
    <connection from="57379607.0.403" to="57379607.836" fromLane="1" toLane="0" via=":gneJ164_0_0" dir="s" state="M"/>
    <connection from="57379607.836" to="282755056.0.0" fromLane="0" toLane="0" via=":553497178_0_0" dir="s" state="M"/>
    <connection from="58177295#0.198.0" to="58177295#0.198.240" fromLane="0" toLane="0" via=":gneJ354_0_0" dir="s" state="M"/>
    <connection from="58177305#2.603" to="58177305#3" fromLane="1" toLane="0" via=":2433743181_0_0" dir="s" state="M"/>
    <connection from="58177305#2.603" to="58177305#3" fromLane="2" toLane="1" via=":2433743181_0_1" dir="s" state="M"/>
    <connection from="58177305#2.82" to="58177305#2.603" fromLane="0" toLane="1" via=":gneJ212_1_0" dir="s" state="M"/>
    <connection from="58177305#2.82" to="58177305#2.603" fromLane="1" toLane="2" via=":gneJ212_1_1" dir="s" state="M"/>
    <connection from="58177305#3" to="58177305#4.0" fromLane="0" toLane="0" via=":673442096_0_0" dir="s" state="M"/>
    <connection from="58177305#3" to="58177305#4.0" fromLane="0" toLane="1" via=":673442096_0_1" dir="s" state="M"/>
    <connection from="58177305#3" to="58177305#4.0" fromLane="1" toLane="2" via=":673442096_0_2" dir="s" state="M"/>
    <connection from="58177305#4.0" to="53209268#0.130" fromLane="0" toLane="0" via=":gneJ218_0_0" dir="s" state="M"/>
    <connection from="58177305#4.0" to="58177305#4.130" fromLane="1" toLane="0" via=":gneJ218_1_0" dir="s" state="M"/>
    <connection from="58177305#4.0" to="58177305#4.130" fromLane="2" toLane="1" via=":gneJ218_1_1" dir="s" state="M"/>
    <connection from="58177305#4.130" to="58177305#4.618" fromLane="0" toLane="1" via=":gneJ224_1_0" dir="s" state="M"/>
    <connection from="58177305#4.130" to="58177305#4.618" fromLane="1" toLane="2" via=":gneJ224_1_1" dir="s" state="M"/>
    <connection from="58177305#4.618" to="58177305#5.0.0.0" fromLane="1" toLane="0" via=":40116658_0_0" dir="s" state="M"/>
    <connection from="58177305#4.618" to="58177305#5.0.0.0" fromLane="2" toLane="1" via=":40116658_0_1" dir="s" state="M"/>
    <connection from="58177305#5.0.0.0" to="58177305#5.0.0.1421" fromLane="0" toLane="0" via=":gneJ356_0_0" dir="s" state="M"/>
    <connection from="58177305#5.0.0.0" to="58177305#5.0.0.1421" fromLane="1" toLane="1" via=":gneJ356_0_1" dir="s" state="M"/>
    <connection from="58177305#5.0.0.1421" to="58177305#5.0.2002" fromLane="0" toLane="0" via=":gneJ275_0_0" dir="s" state="M"/>
    <connection from="58177305#5.0.0.1421" to="58177305#5.0.2002" fromLane="1" toLane="1" via=":gneJ275_0_1" dir="s" state="M"/>
    <connection from="58177305#5.0.2002" to="58177305#5.0.2137" fromLane="0" toLane="0" via=":gneJ276_0_0" dir="s" state="M"/>
    <connection from="58177305#5.0.2002" to="58177305#5.0.2137" fromLane="1" toLane="1" via=":gneJ276_0_1" dir="s" state="M"/>
    <connection from="58177305#5.0.2137" to="58177305#5.2434" fromLane="0" toLane="0" via=":gneJ231_0_0" dir="s" state="M"/>
    <connection from="58177305#5.0.2137" to="58177305#5.2434" fromLane="0" toLane="1" via=":gneJ231_0_1" dir="s" state="M"/>
    <connection from="58177305#5.0.2137" to="58177305#5.2434" fromLane="1" toLane="2" via=":gneJ231_0_2" dir="s" state="M"/>
    <connection from="58177305#5.2434" to="28129995.0.63.0" fromLane="0" toLane="0" via=":gneJ230_0_0" dir="s" state="M"/>
    <connection from="58177305#5.2434" to="58177305#6.54" fromLane="1" toLane="0" via=":gneJ230_1_0" dir="s" state="M"/>
    <connection from="58177305#5.2434" to="58177305#6.54" fromLane="2" toLane="1" via=":gneJ230_1_1" dir="s" state="M"/>
    <connection from="58177305#6.243" to="58177305#7.94" fromLane="1" toLane="0" via=":gneJ237_0_0" dir="s" state="M"/>
    <connection from="58177305#6.243" to="58177305#7.94" fromLane="2" toLane="1" via=":gneJ237_0_1" dir="s" state="M"/>
    <connection from="58177305#6.54" to="58177305#6.243" fromLane="0" toLane="1" via=":gneJ235_1_0" dir="s" state="M"/>
    <connection from="58177305#6.54" to="58177305#6.243" fromLane="1" toLane="2" via=":gneJ235_1_1" dir="s" state="M"/>
    <connection from="62830645#1.119" to="62830645#1.275.112" fromLane="0" toLane="0" via=":gneJ318_0_0" dir="s" state="M"/>
    <connection from="62830645#1.119" to="62830645#1.275.112" fromLane="1" toLane="1" via=":gneJ318_0_1" dir="s" state="M"/>
    <connection from="62830645#1.275.0.48.0" to="62830645#1.275.0.48.157" fromLane="0" toLane="0" via=":gneJ366_1_0" dir="s" state="M"/>
    <connection from="62830645#1.275.0.48.157" to="27146259.0.16" fromLane="0" toLane="0" via=":gneJ367_0_0" dir="s" state="M"/>
    <connection from="62830645#1.275.0.48.157" to="62830645#1.275.0.48.287" fromLane="0" toLane="0" via=":gneJ367_1_0" dir="s" state="M"/>
    <connection from="62830645#1.275.0.48.287" to="62830645#1.275.0.48.421" fromLane="0" toLane="0" via=":gneJ370_1_0" dir="s" state="M"/>
    <connection from="62830645#1.275.0.48.421" to="62830645#1.634" fromLane="0" toLane="0" via=":gneJ129_0_0" dir="s" state="M"/>
    <connection from="62830645#1.275.112" to="62830645#1.634" fromLane="0" toLane="1" via=":gneJ129_1_0" dir="s" state="M"/>
    <connection from="62830645#1.275.112" to="62830645#1.634" fromLane="1" toLane="2" via=":gneJ129_1_1" dir="s" state="M"/>
    <connection from="62830645#1.634" to="62830645#2.0.0" fromLane="1" toLane="0" via=":2442968027_0_0" dir="s" state="M"/>
    <connection from="62830645#1.634" to="62830645#2.0.0" fromLane="2" toLane="1" via=":2442968027_0_1" dir="s" state="M"/>
    <connection from="62830645#2.0.0" to="62830645#2.0.3718" fromLane="0" toLane="0" via=":gneJ319_0_0" dir="s" state="M"/>
    <connection from="62830645#2.0.0" to="62830645#2.0.3718" fromLane="1" toLane="1" via=":gneJ319_0_1" dir="s" state="M"/>
    <connection from="62830645#2.0.3718" to="62830645#2.3770" fromLane="0" toLane="0" via=":gneJ138_0_0" dir="s" state="M"/>
    <connection from="62830645#2.0.3718" to="62830645#2.3770" fromLane="0" toLane="1" via=":gneJ138_0_1" dir="s" state="M"/>
    <connection from="62830645#2.0.3718" to="62830645#2.3770" fromLane="1" toLane="2" via=":gneJ138_0_2" dir="s" state="M"/>
    <connection from="62830645#2.3770" to="63073289.0" fromLane="0" toLane="0" via=":13829322_0_0" dir="s" state="M"/>
    <connection from="62830645#2.3770" to="27146140#1.0" fromLane="1" toLane="0" via=":13829322_1_0" dir="s" state="M"/>
    <connection from="62830645#2.3770" to="27146140#1.0" fromLane="2" toLane="1" via=":13829322_1_1" dir="s" state="M"/>
    <connection from="63073289.0" to="63073289.116.0" fromLane="0" toLane="0" via=":gneJ269_0_0" dir="s" state="M"/>
    <connection from="63073289.116.0" to="63073289.116.63" fromLane="0" toLane="0" via=":gneJ320_0_0" dir="s" state="M"/>
    <connection from="63073290.0.0" to="63073290.0.174" fromLane="0" toLane="0" via=":gneJ321_0_0" dir="s" state="M"/>
    <connection from="63073290.0.174" to="27146140#1.301" fromLane="0" toLane="0" via=":gneJ140_0_0" dir="s" state="M"/>
    <connection from="63717386" to="136460612.0" fromLane="0" toLane="0" via=":787979809_0_0" dir="s" state="M"/>
    <connection from="63717386" to="136460610" fromLane="0" toLane="0" via=":787979809_1_0" dir="s" state="M"/>
    <connection from="69146156.0" to="69146156.98" fromLane="0" toLane="0" via=":gneJ285_0_0" dir="s" state="M"/>
    <connection from="73434621.0.0" to="73434621.0.244" fromLane="0" toLane="0" via=":gneJ308_0_0" dir="s" state="M"/>
    <connection from="73434621.0.244" to="237111040#1.0" fromLane="0" toLane="0" via=":4468994350_0_0" dir="s" state="M"/>
    <connection from="74527714#1.0" to="34853034.1305" fromLane="0" toLane="0" via=":gneJ56_0_0" dir="s" state="M"/>
    <connection from="74527717.0" to="74527717.58" fromLane="0" toLane="0" via=":gneJ292_0_0" dir="s" state="M"/>
    <connection from="74527729.0" to="74527729.74" fromLane="0" toLane="0" via=":gneJ290_0_0" dir="s" state="M"/>
    <connection from="95932353#1.331.0" to="95932353#1.331.151" fromLane="0" toLane="0" via=":gneJ291_0_0" dir="s" state="M"/>
    <connection from="95932353#1.331.151" to="238306272#2" fromLane="0" toLane="0" via=":880781293_0_0" dir="s" state="s"/>
    <connection from="99942330.0.0" to="99942330.0.479" fromLane="0" toLane="0" via=":gneJ341_0_0" dir="s" state="M"/>
    <connection from="99942330.0.0" to="99942330.0.479" fromLane="1" toLane="1" via=":gneJ341_0_1" dir="s" state="M"/>
    <connection from="99942330.0.479" to="99942369" fromLane="1" toLane="0" via=":311066556_0_0" dir="s" state="M"/>
    <connection from="99942334" to="28809776#1" fromLane="0" toLane="1" via=":28926617_0_0" dir="s" state="M"/>
    <connection from="99942334" to="28809776#1" fromLane="1" toLane="2" via=":28926617_0_1" dir="s" state="M"/>
    <connection from="99942369" to="282755056.0.0" fromLane="0" toLane="1" via=":553497178_1_0" dir="s" state="M"/>

    <connection from=":13829319_0" to="56250003#1.0.63.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13829319_0" to="56250003#1.0.63.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13829319_0" to="56250003#1.0.63.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":13829322_0" to="63073289.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13829322_1" to="27146140#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13829322_1" to="27146140#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13829363_0" to="139457434#2.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13829363_1" to="139457434#2.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":13829363_1" to="139457434#2.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":13830113_0" to="24423567.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13830113_1" to="139457434#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13830113_1" to="139457434#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13832113_0" to="56250003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13832113_0" to="56250003#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13832323_0" to="27146140#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13832323_0" to="27146140#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":13832464_0" to="238459528#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13832464_1" to="238459528#1.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":13832464_1" to="238459528#1.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":13832493_0" to="449751531" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13832493_1" to="237240608#1.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13832493_1" to="237240608#1.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":204897487_0" to="19632621.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204897487_1" to="23159399#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204897487_1" to="23159399#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":231212829_0" to="238559118#1.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231212829_0" to="238559118#1.0.0" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":231212829_2" to="23115074.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231212829_2" to="23115074.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":241897724_0" to="183200204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2433743181_0" to="58177305#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2433743181_0" to="58177305#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2433743243_0" to="235292745#2.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2433743243_0" to="235292745#2.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2433743304_0" to="43734945#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2433743304_0" to="43734945#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2433743491_0" to="43734938#1.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2433743491_0" to="43734938#1.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2433743499_0" to="28323363#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2433743499_0" to="28323363#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2442968027_0" to="62830645#2.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2442968027_0" to="62830645#2.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2442968046_0" to="27146231#2.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2442968046_0" to="27146231#2.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2450600561_0" to="41473809.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2450600561_1" to="237111039#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2450600561_1" to="237111039#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2450600835_0" to="237111029#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2450600835_1" to="237111029#1.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2450600835_1" to="237111029#1.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2451789700_0" to="237240602#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2451789700_1" to="237240602#1.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2451789700_1" to="237240602#1.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2451789804_0" to="101506373#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2451789804_1" to="101506373#1.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2451789804_1" to="101506373#1.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2451789953_0" to="101506373#2.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2451789953_1" to="101506373#2.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2451789953_1" to="101506373#2.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2451790311_0" to="41278401" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2451790562_0" to="22721826.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2452567914_0" to="41278399" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2452567914_1" to="449605654#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2452567914_1" to="449605654#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2452567914_1" to="449605654#1.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2461520220_0" to="238306266.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2461520220_0" to="238306266.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2461520220_0" to="238306266.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2461520558_0" to="18801874.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2461520558_1" to="238306276#1.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2461520558_1" to="238306276#1.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2461520558_1" to="238306276#1.0.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2462939999_0" to="69146153.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2462939999_1" to="238459511.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2462940276_0" to="238459509.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2462940276_0" to="238459509.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2462940276_0" to="238459509.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2462940312_0" to="238459506.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2462940312_0" to="238459506.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2462940312_2" to="238459506.0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":2462940312_2" to="238459506.0" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":2463817134_0" to="238559101#1.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2463817134_0" to="238559101#1.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28923951_0" to="57379607.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28923951_0" to="57379607.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28923951_2" to="23108912.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28923951_2" to="23108912.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28923951_2" to="23108912.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":28923985_0" to="235292746#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28923985_0" to="235292746#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28923985_0" to="235292746#1.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":28926579_0" to="303161857#0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28926579_1" to="303161857#0.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28926579_1" to="303161857#0.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":28926579_1" to="303161857#0.0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":28926611_0" to="28809881.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28926611_1" to="303161857#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28926611_1" to="303161857#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28926614_0" to="99942334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28926614_0" to="99942334" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":28926617_0" to="28809776#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28926617_0" to="28809776#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":28926617_2" to="28809776#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28926618_0" to="28809717.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28926618_0" to="28809717.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":297842965_0" to="27146231#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":297842965_0" to="27146231#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":297842965_0" to="27146231#1.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":311066556_0" to="99942369" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40116658_0" to="58177305#5.0.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40116658_0" to="58177305#5.0.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":407837860_0" to="74527729.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":407837860_1" to="238306272#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409724018_0" to="34919801.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409724018_1" to="238459514#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409724018_1" to="238459514#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":409724052_0" to="238459542" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409724052_1" to="238459542" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4468994350_0" to="237111040#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4468994350_1" to="237111040#1.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4468994350_1" to="237111040#1.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4468994369_0" to="449981827.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4468994369_1" to="23024319#1.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4468994369_1" to="23024319#1.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":504667728_0" to="41278400.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":504667728_1" to="46916758.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":504667728_2" to="22722048#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":504667728_2" to="22722048#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":504667734_0" to="449759664" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":504667734_1" to="449759660#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":504667734_1" to="449759660#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":553497178_0" to="282755056.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":553497178_1" to="282755056.0.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":673442096_0" to="58177305#4.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":673442096_0" to="58177305#4.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":673442096_0" to="58177305#4.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":703328270_0" to="122719876" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":703328270_1" to="122719876" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":703328270_1" to="122719876" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":721619926_0" to="235292745#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721619926_0" to="235292745#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":721619926_0" to="235292745#1.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":721620146_0" to="43734919#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721620146_0" to="43734919#1.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":721620146_0" to="43734919#1.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":787979809_0" to="136460612.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979809_1" to="136460610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979812_0" to="63717386" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979812_1" to="63717386" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979816_0" to="28323356.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979816_1" to="136460611#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979824_0" to="43734938#2.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787979824_0" to="43734938#2.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":787979824_0" to="43734938#2.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":787987523_0" to="28323355#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":787987523_1" to="28323355#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":829440931_0" to="69146156.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":829440931_1" to="246591992" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":829440931_1" to="246591992" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":880781293_0" to="238306272#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":880781293_1" to="238306272#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":880781341_0" to="74527717.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":880781341_1" to="74527714#1.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ100_0" to="101506373#2.2143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ100_0" to="101506373#2.2143" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ100_0" to="101506373#2.2143" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ102_0" to="23024319#1.170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ102_1" to="23024319#1.170" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ102_1" to="23024319#1.170" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ104_0" to="23024319#1.397" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ104_0" to="23024319#1.397" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ108_0" to="23024319#1.3604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ108_0" to="23024319#1.3604" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ108_0" to="23024319#1.3604" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ110_0" to="237111040#1.236.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ110_0" to="237111040#1.236.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ113_0" to="237111029#1.254" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ113_0" to="237111029#1.254" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ115_0" to="139457434#2.132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ115_0" to="139457434#2.132" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ118_0" to="27146230.101.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ118_1" to="27146231#1.90.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ118_1" to="27146231#1.90.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ12_0" to="57377951.1310" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ12_1" to="57377951.1310" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ12_1" to="57377951.1310" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ121_0" to="27146231#1.389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ121_1" to="27146231#1.389" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ121_1" to="27146231#1.389" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ124_0" to="27146256.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ124_1" to="62830645#1.275.0.48.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ124_2" to="62830645#1.119" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ124_2" to="62830645#1.119" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ125_0" to="27146231#2.2698" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ125_0" to="27146231#2.2698" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ125_0" to="27146231#2.2698" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ129_0" to="62830645#1.634" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ129_1" to="62830645#1.634" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ129_1" to="62830645#1.634" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ138_0" to="62830645#2.3770" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ138_0" to="62830645#2.3770" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ138_0" to="62830645#2.3770" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ140_0" to="27146140#1.301" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ140_1" to="27146140#1.301" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ140_1" to="27146140#1.301" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ148_0" to="56250003#1.213" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ148_0" to="56250003#1.213" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ149_0" to="56250003#1.371" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ149_0" to="56250003#1.371" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ150_0" to="56250003#1.421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ150_0" to="56250003#1.421" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ151_0" to="41473810.13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":gneJ151_1" to="56250003#1.599.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ151_2" to="56250003#1.599.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ151_2" to="56250003#1.599.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ160_0" to="28809717.374.0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ160_0" to="28809717.374.0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ160_2" to="28809717.374.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ162_0" to="28809717.975" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ162_0" to="28809717.975" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ162_0" to="28809717.975" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ162_0" to="28809717.975" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ164_0" to="57379607.836" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ170_0" to="28323646.219.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ170_1" to="235292746#1.216" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ170_1" to="235292746#1.216" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ171_0" to="235292746#1.490" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ171_1" to="235292746#1.490" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ171_1" to="235292746#1.490" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ178_0" to="27600170.295.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ178_1" to="43734919#1.292" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ178_1" to="43734919#1.292" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ18_0" to="23115074.312" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ18_1" to="23115074.312" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ18_1" to="23115074.312" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ180_0" to="43734919#1.608" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ180_1" to="43734919#1.608" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ180_1" to="43734919#1.608" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ187_0" to="136460611#0.69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ187_1" to="43734938#2.69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ187_1" to="43734938#2.69" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ189_0" to="43734938#2.817" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ189_0" to="43734938#2.817" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ189_2" to="43734938#2.817" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ195_0" to="58177295#0.198.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ195_1" to="235292745#1.162" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ195_1" to="235292745#1.162" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ20_0" to="22567077.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ20_1" to="449451988#1.38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ20_1" to="449451988#1.38" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ201_0" to="235292745#1.1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ201_1" to="235292745#1.1024" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ201_1" to="235292745#1.1024" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ204_0" to="235292745#2.2158" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ204_1" to="235292745#2.2158" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ204_1" to="235292745#2.2158" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ206_0" to="53187988.95" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ206_1" to="58177305#2.82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ206_1" to="58177305#2.82" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ212_0" to="58177305#2.603" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ212_1" to="58177305#2.603" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ212_1" to="58177305#2.603" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ218_0" to="53209268#0.130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ218_1" to="58177305#4.130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ218_1" to="58177305#4.130" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ22_0" to="238559101#1.3366" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ22_0" to="238559101#1.3366" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ22_0" to="238559101#1.3366" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ224_0" to="58177305#4.618" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ224_1" to="58177305#4.618" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ224_1" to="58177305#4.618" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ230_0" to="28129995.0.63.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ230_1" to="58177305#6.54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ230_1" to="58177305#6.54" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ231_0" to="58177305#5.2434" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ231_0" to="58177305#5.2434" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ231_0" to="58177305#5.2434" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ235_0" to="58177305#6.243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ235_1" to="58177305#6.243" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ235_1" to="58177305#6.243" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ237_0" to="58177305#7.94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ237_0" to="58177305#7.94" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ242_0" to="238551815.0.0.0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":gneJ242_1" to="449451988#1.564.2313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ242_1" to="449451988#1.564.2313" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ243_0" to="449451988#1.564.2149" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ243_0" to="449451988#1.564.2149" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ243_0" to="449451988#1.564.2149" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ251_0" to="449451988#1.564.2845" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ251_1" to="449451988#1.564.2845" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ251_1" to="449451988#1.564.2845" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ255_0" to="449451988#1.564.3022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ255_0" to="449451988#1.564.3022" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ26_0" to="449451988#1.394" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ26_1" to="449451988#1.394" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ26_1" to="449451988#1.394" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ262_0" to="449451988#1.564.2226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ262_0" to="449451988#1.564.2226" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ262_0" to="449451988#1.564.2226" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ263_0" to="34919801.124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ264_0" to="238459509.2049.140" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ264_0" to="238459509.2049.140" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ264_0" to="238459509.2049.140" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ264_0" to="238459509.2049.140" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ265_0" to="46916758.263.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ266_0" to="449981827.44.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ267_0" to="24423567.131" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ268_0" to="27146230.101.99.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ269_0" to="63073289.116.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ270_0" to="56250003#1.599.103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ270_0" to="56250003#1.599.103" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ270_0" to="56250003#1.599.103" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ271_0" to="28809881.36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ271_0" to="28809881.36" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ274_0" to="43734938#1.1110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ274_0" to="43734938#1.1110" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ275_0" to="58177305#5.0.2002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ275_0" to="58177305#5.0.2002" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ276_0" to="58177305#5.0.2137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ276_0" to="58177305#5.0.2137" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ277_0" to="57377951.0.900" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ277_0" to="57377951.0.900" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ278_0" to="19632621.275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ279_0" to="56029312#0.64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ28_0" to="449451988#1.564.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ28_0" to="449451988#1.564.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ280_0" to="238559118#1.0.169" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ281_0" to="238559090.103.0.22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ282_0" to="238559101#1.0.456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ282_0" to="238559101#1.0.456" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ283_0" to="22567079.0.239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ284_0" to="449451988#1.564.0.66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ284_0" to="449451988#1.564.0.66" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ285_0" to="69146156.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ286_0" to="238459551.405" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ286_0" to="238459551.405" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ287_0" to="18801874.231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ288_0" to="238306276#1.0.478" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ288_0" to="238306276#1.0.478" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ288_0" to="238306276#1.0.478" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ289_0" to="238306258#1.0.46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ29_0" to="449451988#1.8008" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ29_0" to="449451988#1.8008" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ29_0" to="449451988#1.8008" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ290_0" to="74527729.74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ291_0" to="95932353#1.331.151" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ292_0" to="74527717.58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ293_0" to="34853034.74.637" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ293_0" to="34853034.74.637" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ293_0" to="34853034.74.637" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ294_0" to="5547191.117.548" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ294_0" to="5547191.117.548" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ295_0" to="22722047.102.0.632" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ295_0" to="22722047.102.0.632" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ296_0" to="41278400.121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ297_0" to="46916758.263.45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ298_0" to="46916747#1.141" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ299_0" to="22722048#1.262" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ299_0" to="22722048#1.262" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ300_0" to="237240608#1.0.190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ300_0" to="237240608#1.0.190" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ301_0" to="22721826.0.31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ302_0" to="22721825.26.0.110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ303_0" to="449981827.44.22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ304_0" to="106187860.0.351" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ305_0" to="23024319#1.0.96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ305_0" to="23024319#1.0.96" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ306_0" to="237111039#1.123" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ306_0" to="237111039#1.123" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ307_0" to="41473809.142" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ308_0" to="73434621.0.244" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ309_0" to="34167770.305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ310_0" to="237111040#1.236.1222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ310_0" to="237111040#1.236.1222" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ311_0" to="27146230.101.99.14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ312_0" to="27146231#1.90.65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ312_0" to="27146231#1.90.65" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ313_0" to="315895702.0.23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ314_0" to="27146256.70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ315_0" to="27146260.147.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ316_0" to="27146259.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ317_0" to="27146255.255.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ318_0" to="62830645#1.275.112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ318_0" to="62830645#1.275.112" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ319_0" to="62830645#2.0.3718" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ319_0" to="62830645#2.0.3718" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ320_0" to="63073289.116.63" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ321_0" to="63073290.0.174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ322_0" to="304662733.351" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ323_0" to="24384582.65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ324_0" to="41473810.184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ325_0" to="183367482.0.248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ326_0" to="303161857#0.60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ326_0" to="303161857#0.60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ326_0" to="303161857#0.60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ332_0" to="56250003#1.0.103.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ332_1" to="56250003#1.0.63.85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ332_1" to="56250003#1.0.63.85" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ334_0" to="304662733.13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ334_1" to="56250003#1.0.103.77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ335_0" to="56250003#1.0.103.203" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ335_1" to="56250003#1.0.103.203" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ337_0" to="56250003#1.0.103.260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ339_0" to="28809717.374.195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ339_0" to="28809717.374.195" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ339_0" to="28809717.374.195" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ34_0" to="238459528#1.269" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ34_0" to="238459528#1.269" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ340_0" to="57379607.0.403" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ340_0" to="57379607.0.403" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ341_0" to="99942330.0.479" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ341_0" to="99942330.0.479" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ342_0" to="282755056.0.139" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ342_0" to="282755056.0.139" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ343_0" to="28323646.219.137.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ344_0" to="28323648.0.122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ345_0" to="43734945#1.1856" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ345_0" to="43734945#1.1856" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ346_0" to="27600170.295.0.112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ347_0" to="27600121.0.32.118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ348_0" to="43734938#1.0.592" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ348_0" to="43734938#1.0.592" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ349_0" to="28323356.84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ350_0" to="28323483.202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ351_0" to="136460612.57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ352_0" to="28323355#0.286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ353_0" to="28323363#1.1515" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ353_0" to="28323363#1.1515" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ354_0" to="58177295#0.198.240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ355_0" to="259277047#1.0.150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ356_0" to="58177305#5.0.0.1421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ356_0" to="58177305#5.0.0.1421" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ357_0" to="28129995.0.63.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ358_0" to="28129993.16.0.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ366_0" to="62830645#1.275.0.48.157" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ366_1" to="62830645#1.275.0.48.157" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ367_0" to="27146259.0.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ367_1" to="62830645#1.275.0.48.287" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ370_0" to="62830645#1.275.0.48.421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ370_1" to="62830645#1.275.0.48.421" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ39_0" to="238459506.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ39_0" to="238459506.6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ39_0" to="238459506.6" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ41_0" to="238459509.2049.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ41_0" to="238459509.2049.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ41_0" to="238459509.2049.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ41_0" to="238459509.2049.0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ45_0" to="238306269" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ45_1" to="238306269" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ45_1" to="238306269" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ45_1" to="238306269" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ48_0" to="238306266.2533" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ48_0" to="238306266.2533" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ48_0" to="238306266.2533" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ48_0" to="238306266.2533" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ50_0" to="238306272#0.33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ50_1" to="34853034.74.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ50_1" to="34853034.74.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ50_1" to="34853034.74.0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ56_0" to="34853034.1305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ56_1" to="34853034.1305" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ56_1" to="34853034.1305" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ56_1" to="34853034.1305" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ58_0" to="449605652#1.218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ58_0" to="449605652#1.218" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ58_0" to="449605652#1.218" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ62_0" to="449605652#1.2732" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ62_0" to="449605652#1.2732" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ62_0" to="449605652#1.2732" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ62_0" to="449605652#1.2732" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ63_0" to="449605654#1.342" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ63_1" to="449605654#1.342" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ63_1" to="449605654#1.342" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ63_1" to="449605654#1.342" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ67_0" to="5547191.117.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ67_0" to="5547191.117.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ67_2" to="22722047.102.0.0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ67_2" to="22722047.102.0.0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ74_0" to="22722047.102.1339" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ74_0" to="22722047.102.1339" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ74_0" to="22722047.102.1339" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ76_0" to="237240602#1.205" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ76_0" to="237240602#1.205" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ78_0" to="237240602#1.5194" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ78_0" to="237240602#1.5194" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ78_0" to="237240602#1.5194" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ90_0" to="237240608#1.359" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ90_1" to="237240608#1.359" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ90_1" to="237240608#1.359" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ92_0" to="237240608#2.114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ92_0" to="237240608#2.114" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ93_0" to="237240608#2.2575" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ93_0" to="237240608#2.2575" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ93_0" to="237240608#2.2575" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ95_0" to="101506373#1.63" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ95_0" to="101506373#1.63" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ97_0" to="101506373#2.150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ97_0" to="101506373#2.150" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
