<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T10:38:59.302841+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="tests/src/leeds_cycleway/input.osm"/>
    </input>

    <output>
        <output-file value="uk_leeds_inner_ring.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <processing>
        <geometry.remove value="true"/>
        <lefthand value="true"/>
    </processing>

    <ramp_guessing>
        <ramps.guess value="true"/>
    </ramp_guessing>

    <edge_removal>
        <keep-edges.by-type value="highway.motorway,highway.motorway_link,highway.trunk,highway.trunk_link"/>
    </edge_removal>

    <junctions>
        <junctions.join value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-596401.61,-5961766.12" convBoundary="0.00,-0.00,507.34,534.24" origBoundary="-1.540848,53.793208,-1.528456,53.806265" projParameter="+proj=utm +zone=30 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.trunk" priority="13" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.trunk_link" priority="8" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":1022749752_0" function="internal">
        <lane id=":1022749752_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.07" shape="57.46,325.04 57.49,324.08 57.51,323.43 57.57,322.78 57.71,321.83"/>
        <lane id=":1022749752_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.07" shape="54.29,324.26 54.32,323.39 54.35,322.80 54.42,322.21 54.54,321.35"/>
    </edge>
    <edge id=":1022749752_2" function="internal">
        <lane id=":1022749752_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.80" shape="57.12,324.67 57.33,323.84 57.46,323.26 57.57,322.68 57.71,321.83"/>
        <lane id=":1022749752_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.80" shape="53.99,323.99 54.19,323.21 54.31,322.68 54.42,322.14 54.54,321.35"/>
    </edge>
    <edge id=":11084375045_0" function="internal">
        <lane id=":11084375045_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="43.74,366.89 43.96,366.71"/>
        <lane id=":11084375045_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="41.73,364.39 41.97,364.21"/>
        <lane id=":11084375045_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="39.73,361.90 39.98,361.70"/>
    </edge>
    <edge id=":11084375047_0" function="internal">
        <lane id=":11084375047_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="40.11,319.07 39.87,318.93"/>
        <lane id=":11084375047_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="38.55,321.86 38.29,321.72"/>
        <lane id=":11084375047_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="36.99,324.65 36.71,324.50"/>
    </edge>
    <edge id=":1152092781_0" function="internal">
        <lane id=":1152092781_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.04" shape="139.82,452.96 139.47,452.54 139.22,452.27 138.95,452.01 138.54,451.66"/>
        <lane id=":1152092781_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.04" shape="137.36,455.01 137.11,454.71 136.94,454.51 136.74,454.33 136.45,454.08"/>
        <lane id=":1152092781_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.04" shape="134.91,457.06 134.76,456.88 134.65,456.76 134.53,456.65 134.36,456.50"/>
        <lane id=":1152092781_0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.04" shape="132.45,459.11 132.40,459.05 132.36,459.01 132.33,458.97 132.27,458.92"/>
    </edge>
    <edge id=":1152092841_0" function="internal">
        <lane id=":1152092841_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="0.30" shape="142.06,442.72 141.98,442.69 141.92,442.66 141.86,442.64 141.77,442.62"/>
    </edge>
    <edge id=":1152092910_0" function="internal">
        <lane id=":1152092910_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.81" length="0.26" shape="194.02,458.12 193.78,458.19"/>
    </edge>
    <edge id=":1284137007_0" function="internal">
        <lane id=":1284137007_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.24" shape="156.66,511.82 156.78,512.15"/>
        <lane id=":1284137007_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.24" shape="159.69,510.80 159.73,510.91"/>
    </edge>
    <edge id=":1284137095_0" function="internal">
        <lane id=":1284137095_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.21" shape="171.42,509.52 171.88,511.66"/>
        <lane id=":1284137095_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.21" shape="168.28,510.15 168.75,512.33"/>
    </edge>
    <edge id=":1359853707_0" function="internal">
        <lane id=":1359853707_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="0.57" shape="176.66,460.21 176.49,460.20 176.37,460.19 176.26,460.15 176.10,460.09"/>
    </edge>
    <edge id=":1591373175_0" function="internal">
        <lane id=":1591373175_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.29" shape="146.45,515.31 146.53,515.34 146.59,515.35 146.64,515.37 146.72,515.41"/>
    </edge>
    <edge id=":2014304862_0" function="internal">
        <lane id=":2014304862_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.38" shape="37.53,317.61 36.93,317.28 36.51,317.08 36.06,316.94 35.40,316.78"/>
        <lane id=":2014304862_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.38" shape="35.95,320.39 35.60,320.19 35.34,320.07 35.07,319.99 34.68,319.89"/>
        <lane id=":2014304862_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.38" shape="34.37,323.18 34.26,323.11 34.17,323.07 34.08,323.04 33.95,323.01"/>
    </edge>
    <edge id=":2014304908_0" function="internal">
        <lane id=":2014304908_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.21" shape="4.79,364.37 5.16,364.84 5.43,365.15 5.74,365.42 6.20,365.79"/>
        <lane id=":2014304908_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.21" shape="7.32,362.41 7.54,362.69 7.70,362.88 7.89,363.04 8.17,363.26"/>
        <lane id=":2014304908_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.21" shape="9.85,360.45 9.92,360.54 9.98,360.61 10.04,360.66 10.13,360.73"/>
    </edge>
    <edge id=":250348721_0" function="internal">
        <lane id=":250348721_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.36" shape="45.92,365.15 46.21,365.25"/>
        <lane id=":250348721_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.36" shape="43.93,362.65 43.35,363.74"/>
        <lane id=":250348721_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.36" shape="41.94,360.14 40.49,362.23"/>
    </edge>
    <edge id=":250348728_0" function="internal">
        <lane id=":250348728_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.40" shape="-0.16,357.45 0.10,358.09 0.30,358.52 0.56,358.92 0.98,359.47"/>
        <lane id=":250348728_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.40" shape="2.83,356.29 2.98,356.68 3.10,356.94 3.26,357.18 3.51,357.50"/>
        <lane id=":250348728_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.40" shape="5.81,355.14 5.86,355.27 5.90,355.35 5.95,355.43 6.04,355.54"/>
    </edge>
    <edge id=":26298420_0" function="internal">
        <lane id=":26298420_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.71" shape="54.64,345.45 54.89,339.25 55.12,334.96 55.72,330.78 57.05,324.94"/>
        <lane id=":26298420_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="21.43" shape="54.64,345.45 54.41,339.00 53.57,334.46 53.10,330.10 53.94,324.18"/>
    </edge>
    <edge id=":26298420_2" function="internal">
        <lane id=":26298420_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="21.47" shape="54.64,345.45 54.42,339.39 53.13,333.94 50.78,329.09 47.36,324.85"/>
        <lane id=":26298420_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="21.47" shape="51.44,345.29 51.18,339.84 49.82,334.79 47.38,330.13 43.86,325.88"/>
        <lane id=":26298420_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="21.47" shape="48.25,345.14 47.93,340.29 46.52,335.64 43.99,331.17 40.36,326.90"/>
    </edge>
    <edge id=":26298432_0" function="internal">
        <lane id=":26298432_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.02" shape="65.58,382.98 64.65,380.46 64.87,378.49 65.32,376.43 65.07,373.62"/>
        <lane id=":26298432_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.02" shape="62.84,384.63 61.78,381.88 61.91,379.74 62.29,377.50 61.98,374.44"/>
    </edge>
    <edge id=":26661422_0" function="internal">
        <lane id=":26661422_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.38" shape="112.65,180.60 112.63,180.65 112.61,180.68 112.59,180.72 112.56,180.77"/>
        <lane id=":26661422_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.38" shape="115.53,182.00 115.46,182.15 115.40,182.25 115.34,182.35 115.25,182.49"/>
    </edge>
    <edge id=":26661432_0" function="internal">
        <lane id=":26661432_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.86" shape="129.25,178.45 130.56,176.75 131.72,175.75 132.79,174.72 133.81,172.86"/>
        <lane id=":26661432_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.86" shape="126.51,176.79 127.74,175.22 128.86,174.33 129.88,173.39 130.84,171.68"/>
        <lane id=":26661432_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.86" shape="126.51,176.79 127.25,175.06 127.36,173.73 127.38,172.35 127.86,170.49"/>
    </edge>
    <edge id=":26661443_0" function="internal">
        <lane id=":26661443_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.25" shape="149.41,18.91 149.42,19.28"/>
        <lane id=":26661443_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.25" shape="152.61,18.98 152.61,19.11"/>
    </edge>
    <edge id=":301689312_0" function="internal">
        <lane id=":301689312_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.94" length="0.47" shape="116.94,122.28 117.05,122.37 117.12,122.44 117.19,122.51 117.27,122.62"/>
    </edge>
    <edge id=":301689321_0" function="internal">
        <lane id=":301689321_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="7.12" shape="128.64,138.65 127.85,140.67 127.26,142.03 126.74,143.42 126.18,145.51"/>
        <lane id=":301689321_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="7.12" shape="131.65,139.73 130.90,141.65 130.33,142.94 129.83,144.26 129.30,146.24"/>
    </edge>
    <edge id=":301689321_2" function="internal">
        <lane id=":301689321_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.31" length="7.14" shape="124.56,138.79 125.51,140.70 126.19,142.07 126.46,143.48 126.18,145.51"/>
    </edge>
    <edge id=":3381506666_0" function="internal">
        <lane id=":3381506666_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.33" shape="171.83,511.46 172.13,508.43 173.60,506.28 174.76,504.25 174.12,501.60"/>
        <lane id=":3381506666_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.33" shape="168.70,512.13 171.42,503.32"/>
        <lane id=":3381506666_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.33" shape="168.70,512.13 168.66,509.98 169.15,508.41 169.42,506.92 168.72,505.04"/>
        <lane id=":3381506666_0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.33" shape="168.70,512.13 168.25,510.41 167.73,509.30 167.04,508.26 166.02,506.77"/>
    </edge>
    <edge id=":342628235_0" function="internal">
        <lane id=":342628235_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.67" length="6.70" shape="151.84,115.58 152.66,114.35 153.88,114.11 155.35,114.03 156.90,113.26"/>
        <lane id=":342628235_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.92" length="6.70" shape="148.76,114.71 149.73,113.00 151.13,112.41 152.84,112.01 154.76,110.88"/>
    </edge>
    <edge id=":358204009_0" function="internal">
        <lane id=":358204009_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="34.47" shape="163.68,491.50 171.70,489.93 180.67,488.95 189.70,488.26 197.88,487.56"/>
        <lane id=":358204009_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="34.63" shape="163.68,491.50 171.64,489.44 180.50,487.36 189.41,485.58 197.54,484.38"/>
    </edge>
    <edge id=":358204009_2" function="internal">
        <lane id=":358204009_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="34.70" shape="163.68,491.50 196.81,480.97"/>
        <lane id=":358204009_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="34.70" shape="162.84,488.41 195.84,477.92"/>
    </edge>
    <edge id=":370191920_0" function="internal">
        <lane id=":370191920_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="36.08" shape="58.76,507.55 49.88,509.73 39.32,511.82 29.64,513.56 23.39,514.67"/>
    </edge>
    <edge id=":370191920_1" function="internal">
        <lane id=":370191920_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="36.08" shape="58.76,507.55 24.26,518.19"/>
        <lane id=":370191920_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="36.08" shape="59.66,510.62 25.20,521.25"/>
    </edge>
    <edge id=":5452444914_0" function="internal">
        <lane id=":5452444914_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.25" shape="60.72,355.14 60.69,354.94"/>
        <lane id=":5452444914_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.25" shape="57.57,355.69 57.52,355.39"/>
    </edge>
    <edge id=":5728993707_0" function="internal">
        <lane id=":5728993707_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="7.91" shape="157.03,108.83 158.90,107.48 160.42,106.90 161.97,106.36 163.97,105.16"/>
    </edge>
    <edge id=":5728993827_0" function="internal">
        <lane id=":5728993827_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.24" shape="140.93,91.70 140.86,91.99"/>
        <lane id=":5728993827_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.24" shape="144.01,92.57 143.97,92.75"/>
    </edge>
    <edge id=":6211583013_0" function="internal">
        <lane id=":6211583013_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.53" shape="54.33,365.83 53.42,359.97 53.51,355.86 54.08,351.68 54.63,345.65"/>
        <lane id=":6211583013_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.53" shape="51.11,366.09 50.20,360.19 50.30,355.98 50.88,351.68 51.44,345.49"/>
    </edge>
    <edge id=":6211583013_2" function="internal">
        <lane id=":6211583013_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.29" shape="46.32,365.09 50.18,359.93 52.62,356.12 53.99,351.94 54.63,345.65"/>
        <lane id=":6211583013_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.29" shape="43.46,363.58 47.10,358.77 49.45,355.24 50.81,351.36 51.44,345.49"/>
        <lane id=":6211583013_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.29" shape="40.60,362.07 44.02,357.61 46.29,354.36 47.62,350.78 48.24,345.34"/>
    </edge>
    <edge id=":6211583019_0" function="internal">
        <lane id=":6211583019_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.58" shape="56.69,374.62 56.65,374.55 56.63,374.49 56.61,374.44 56.59,374.35"/>
        <lane id=":6211583019_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.58" shape="53.83,376.06 53.71,375.82 53.64,375.66 53.59,375.49 53.51,375.25"/>
    </edge>
    <edge id=":6309394777_0" function="internal">
        <lane id=":6309394777_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="69.24,282.90 69.35,282.62"/>
        <lane id=":6309394777_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="66.29,281.66 66.40,281.39"/>
    </edge>
    <edge id=":643906_0" function="internal">
        <lane id=":643906_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.22" shape="130.84,132.50 130.81,132.61"/>
        <lane id=":643906_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.22" shape="133.92,133.37 133.82,133.69"/>
    </edge>
    <edge id=":643907_0" function="internal">
        <lane id=":643907_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.91" shape="26.96,309.34 25.04,311.65 23.75,313.37 22.20,314.66 19.52,315.68"/>
        <lane id=":643907_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.91" shape="29.28,311.55 27.00,314.22 25.41,316.16 23.53,317.60 20.35,318.77"/>
    </edge>
    <edge id=":643907_2" function="internal">
        <lane id=":643907_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.04" shape="30.97,315.74 27.61,314.98 25.23,314.67 22.86,314.89 19.52,315.68"/>
        <lane id=":643907_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.04" shape="31.18,319.08 28.00,318.32 25.75,317.94 23.51,318.06 20.35,318.77"/>
        <lane id=":643907_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.04" shape="31.39,322.41 28.39,321.65 26.27,321.21 24.16,321.23 21.18,321.87"/>
    </edge>
    <edge id=":643945_0" function="internal">
        <lane id=":643945_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="14.67" shape="13.92,370.72 17.63,372.84 19.81,374.84 21.59,377.33 24.11,380.90"/>
        <lane id=":643945_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="15.47" shape="13.92,370.72 18.14,372.57 21.13,373.83 23.70,375.60 26.66,378.97"/>
    </edge>
    <edge id=":643945_2" function="internal">
        <lane id=":643945_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="15.46" shape="13.92,370.72 18.30,372.72 21.56,373.60 24.94,373.59 29.73,372.88"/>
        <lane id=":643945_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="15.46" shape="15.31,367.84 19.44,369.67 22.52,370.39 25.72,370.27 30.23,369.55"/>
        <lane id=":643945_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="15.46" shape="16.70,364.96 20.59,366.63 23.48,367.19 26.50,366.95 30.74,366.23"/>
    </edge>
    <edge id=":643950_0" function="internal">
        <lane id=":643950_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.49" shape="122.67,459.97 122.72,460.02 122.76,460.06 122.79,460.09 122.83,460.15"/>
        <lane id=":643950_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.49" shape="124.83,457.61 124.99,457.76 125.10,457.87 125.20,457.98 125.33,458.15"/>
    </edge>
    <edge id=":643951_0" function="internal">
        <lane id=":643951_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.84" length="10.91" shape="131.15,440.19 127.98,440.38 125.59,440.59 123.39,440.17 120.80,438.46"/>
    </edge>
    <edge id=":643951_1" function="internal">
        <lane id=":643951_1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.45" shape="129.63,443.96 127.15,442.15 125.22,441.21 123.29,440.27 120.80,438.46"/>
        <lane id=":643951_1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.45" shape="127.54,446.39 125.05,444.57 123.13,443.63 121.20,442.70 118.71,440.88"/>
        <lane id=":643951_1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="10.45" shape="125.45,448.81 122.96,446.99 121.03,446.05 119.11,445.12 116.62,443.30"/>
    </edge>
    <edge id=":659971029_0" function="internal">
        <lane id=":659971029_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.16" shape="103.63,423.61 97.81,418.13"/>
        <lane id=":659971029_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.16" shape="101.53,426.03 95.59,420.44"/>
        <lane id=":659971029_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.16" shape="99.44,428.45 93.37,422.74"/>
    </edge>
    <edge id=":659971029_3" function="internal">
        <lane id=":659971029_3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="9.42" shape="99.44,428.45 97.99,426.23 97.83,424.04 97.57,422.00 95.83,420.19"/>
        <lane id=":659971029_3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.40" shape="99.44,428.45 97.70,426.67 96.67,425.25 95.55,423.97 93.54,422.56"/>
    </edge>
    <edge id=":8174077585_0" function="internal">
        <lane id=":8174077585_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="83.63,255.55 83.77,255.31"/>
        <lane id=":8174077585_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.30" shape="80.88,253.90 81.04,253.64"/>
    </edge>
    <edge id=":8174077586_0" function="internal">
        <lane id=":8174077586_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.48" shape="73.93,271.64 73.96,271.57 73.98,271.53 74.01,271.49 74.04,271.42"/>
        <lane id=":8174077586_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.48" shape="70.98,270.41 71.06,270.21 71.13,270.08 71.20,269.95 71.31,269.76"/>
    </edge>
    <edge id=":cluster_11084375044_682218116_0" function="internal">
        <lane id=":cluster_11084375044_682218116_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="5.82" shape="63.21,366.55 61.76,361.05"/>
        <lane id=":cluster_11084375044_682218116_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="5.82" shape="60.11,367.37 58.60,361.61"/>
    </edge>
    <edge id=":cluster_11084375046_2014304856_0" function="internal">
        <lane id=":cluster_11084375046_2014304856_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="4.53" shape="36.11,300.01 32.80,303.21"/>
        <lane id=":cluster_11084375046_2014304856_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="4.53" shape="38.33,302.31 35.12,305.41"/>
    </edge>
    <edge id=":cluster_11084375048_2014304851_0" function="internal">
        <lane id=":cluster_11084375048_2014304851_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.07" shape="61.56,264.06 61.09,264.95"/>
        <lane id=":cluster_11084375048_2014304851_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="1.07" shape="64.40,265.54 63.87,266.55"/>
    </edge>
    <edge id=":cluster_1606819557_7237437075_0" function="internal">
        <lane id=":cluster_1606819557_7237437075_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="4.32" shape="33.84,389.43 37.40,392.04"/>
        <lane id=":cluster_1606819557_7237437075_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="4.32" shape="35.88,386.97 39.28,389.46"/>
    </edge>
    <edge id=":cluster_6211583020_6211583022_0" function="internal">
        <lane id=":cluster_6211583020_6211583022_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.28" shape="55.01,368.91 54.37,366.03"/>
        <lane id=":cluster_6211583020_6211583022_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.28" shape="51.93,369.81 51.15,366.29"/>
    </edge>
    <edge id=":cluster_643852_6905278502_0" function="internal">
        <lane id=":cluster_643852_6905278502_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.06" shape="150.29,131.61 150.68,130.68 150.96,130.05 151.21,129.41 151.51,128.45"/>
        <lane id=":cluster_643852_6905278502_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.06" shape="147.32,130.42 147.67,129.58 147.93,129.02 148.16,128.44 148.43,127.57"/>
        <lane id=":cluster_643852_6905278502_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.06" shape="144.35,129.23 144.67,128.49 144.90,127.98 145.11,127.47 145.35,126.70"/>
    </edge>

    <edge id="145796715#0" from="3381506666" to="1152092781" priority="13" type="highway.trunk" spreadType="center" shape="167.93,500.83 165.69,497.32 149.88,472.50 135.80,455.63">
        <lane id="145796715#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="59.02" shape="174.12,501.60 169.74,494.74 153.76,469.66 139.82,452.96"/>
        <lane id="145796715#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="59.02" shape="171.42,503.32 167.04,496.46 151.17,471.55 137.36,455.01"/>
        <lane id="145796715#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="59.02" shape="168.72,505.04 164.34,498.18 148.59,473.45 134.91,457.06"/>
        <lane id="145796715#0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="59.02" shape="166.02,506.77 161.64,499.90 146.00,475.34 132.45,459.11"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="145796715#1" from="1152092781" to="643951" priority="13" type="highway.trunk" spreadType="center">
        <lane id="145796715#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.77" shape="138.54,451.66 129.63,443.96"/>
        <lane id="145796715#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.77" shape="136.45,454.08 127.54,446.39"/>
        <lane id="145796715#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.77" shape="134.36,456.50 125.45,448.81"/>
        <lane id="145796715#1_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.77" shape="132.27,458.92 123.36,451.23"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="145796724#0" from="1591373171" to="1591373175" priority="8" type="highway.trunk_link" spreadType="center">
        <lane id="145796724#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="20.69" shape="126.38,510.30 146.45,515.31"/>
    </edge>
    <edge id="145796724#1" from="1591373175" to="1591373192" priority="8" type="highway.trunk_link" spreadType="center" shape="146.59,515.35 156.51,519.84 162.99,522.78">
        <lane id="145796724#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="9.92" shape="146.72,515.41 155.76,519.50"/>
    </edge>
    <edge id="147479103#0" from="26661432" to="cluster_643852_6905278502" priority="13" type="highway.trunk" spreadType="center" shape="129.60,174.77 147.32,130.42">
        <lane id="147479103#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="44.43" shape="133.81,172.86 150.29,131.61"/>
        <lane id="147479103#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="44.43" shape="130.84,171.68 147.32,130.42"/>
        <lane id="147479103#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="44.43" shape="127.86,170.49 144.35,129.23"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="147479103#2" from="cluster_643852_6905278502" to="342628235" priority="13" type="highway.trunk" spreadType="center" shape="148.38,127.75 150.00,122.07 151.80,115.71">
        <lane id="147479103#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.46" shape="151.51,128.45 153.08,122.94 154.91,116.46"/>
        <lane id="147479103#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.46" shape="148.43,127.57 150.00,122.07 151.84,115.58"/>
        <lane id="147479103#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.46" shape="145.35,126.70 146.92,121.20 148.76,114.71"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="206817419" from="370191920" to="50021952" priority="14" type="highway.motorway" spreadType="center">
        <lane id="206817419_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="6.40" shape="24.26,518.19 18.14,520.06"/>
        <lane id="206817419_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="6.40" shape="25.20,521.25 19.08,523.12"/>
        <param key="ref" value="A64(M)"/>
    </edge>
    <edge id="27478791#0" from="643911" to="301689312" priority="8" type="highway.trunk_link" spreadType="center">
        <lane id="27478791#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.94" length="20.22" shape="100.94,109.92 116.94,122.28"/>
    </edge>
    <edge id="27478791#1" from="301689312" to="301689321" priority="8" type="highway.trunk_link" spreadType="center" shape="117.13,122.43 121.42,128.46 122.36,131.63 124.40,138.44 127.72,145.95">
        <lane id="27478791#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.94" length="17.97" shape="117.27,122.62 121.42,128.46 122.36,131.63 124.40,138.44 124.56,138.79"/>
    </edge>
    <edge id="31972740" from="358204009" to="5335915830" priority="9" type="highway.motorway_link" spreadType="center" shape="164.95,489.50 199.36,485.79 221.37,481.43 255.45,472.55 279.69,464.31">
        <lane id="31972740_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="84.92" shape="197.88,487.56 199.60,487.37 221.73,482.99 255.91,474.08 280.20,465.82"/>
        <lane id="31972740_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="84.92" shape="197.54,484.38 199.12,484.21 221.01,479.87 254.99,471.02 279.18,462.80"/>
        <param key="ref" value="A64(M)"/>
    </edge>
    <edge id="38732418#2" from="cluster_11084375048_2014304851" to="cluster_11084375046_2014304856" priority="13" type="highway.trunk" spreadType="center" shape="62.48,265.75 55.82,277.28 47.94,289.36 40.50,298.00 37.22,301.16">
        <lane id="38732418#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="43.69" shape="61.09,264.95 54.46,276.44 46.66,288.40 39.34,296.90 36.11,300.01"/>
        <lane id="38732418#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="43.69" shape="63.87,266.55 57.18,278.12 49.22,290.32 41.66,299.10 38.33,302.31"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="38732418#5" from="cluster_11084375046_2014304856" to="643907" priority="13" type="highway.trunk" spreadType="center" shape="33.96,304.31 20.14,318.83">
        <lane id="38732418#5_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.47" shape="32.80,303.21 26.96,309.34"/>
        <lane id="38732418#5_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.47" shape="35.12,305.41 29.28,311.55"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="38732625#0" from="301689321" to="26661422" priority="13" type="highway.trunk" spreadType="center" shape="127.72,145.95 124.39,160.10 114.01,181.47">
        <lane id="38732625#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="38.18" shape="126.18,145.51 122.87,159.56 112.65,180.60"/>
        <lane id="38732625#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="38.18" shape="129.30,146.24 125.91,160.64 115.53,182.00"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="38732625#1" from="26661422" to="cluster_11084375048_2014304851" priority="13" type="highway.trunk" spreadType="center" shape="114.01,181.47 105.51,194.71 98.13,205.86 82.73,229.84 75.49,242.51 70.75,249.90 62.98,264.80">
        <lane id="38732625#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="97.59" shape="112.56,180.77 104.17,193.84 96.79,204.99 81.36,229.01 74.12,241.68 69.36,249.10 61.56,264.06"/>
        <lane id="38732625#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="97.59" shape="115.25,182.49 106.85,195.58 99.47,206.73 84.10,230.67 76.86,243.34 72.14,250.70 64.40,265.54"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="39173305" from="370191920" to="1152092921" priority="9" type="highway.motorway_link" spreadType="center">
        <lane id="39173305_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="5.38" shape="23.39,514.67 18.11,515.67"/>
        <param key="ref" value="A64(M)"/>
    </edge>
    <edge id="400349312" from="358204009" to="3174228063" priority="14" type="highway.motorway" spreadType="center" shape="164.95,489.50 196.52,479.38 275.86,453.39 507.34,379.82">
        <lane id="400349312_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="326.58" shape="196.81,480.97 197.01,480.90 276.35,454.91 507.82,381.34"/>
        <lane id="400349312_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="326.58" shape="195.84,477.92 196.03,477.86 275.37,451.87 506.86,378.30"/>
        <param key="ref" value="A64(M)"/>
    </edge>
    <edge id="4371997#0" from="643945" to="cluster_1606819557_7237437075" priority="13" type="highway.trunk" spreadType="center" shape="16.79,368.56 26.22,381.04 35.02,388.33">
        <lane id="4371997#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.60" shape="24.11,380.90 25.06,382.15 33.84,389.43"/>
        <lane id="4371997#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.60" shape="26.66,378.97 27.38,379.93 35.88,386.97"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="4371997#2" from="cluster_1606819557_7237437075" to="643950" priority="13" type="highway.trunk" spreadType="center" shape="38.34,390.75 44.93,395.57 64.41,409.84 83.44,423.79 114.18,450.01 123.93,458.96">
        <lane id="4371997#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="109.30" shape="37.40,392.04 43.98,396.86 63.46,411.13 82.45,425.05 113.12,451.21 122.67,459.97"/>
        <lane id="4371997#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="109.30" shape="39.28,389.46 45.88,394.28 65.36,408.55 84.43,422.53 115.24,448.81 124.83,457.61"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="4372129#1" from="643906" to="301689321" priority="13" type="highway.trunk" spreadType="center">
        <lane id="4372129#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.42" shape="130.81,132.61 128.64,138.65"/>
        <lane id="4372129#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.42" shape="133.82,133.69 131.65,139.73"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="4372130" from="26298420" to="1022749752" priority="13" type="highway.trunk" spreadType="center" shape="51.63,341.46 53.95,330.74 55.94,322.79">
        <lane id="4372130_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.23" shape="57.05,324.94 57.12,324.67"/>
        <lane id="4372130_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.23" shape="53.94,324.18 53.99,323.99"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="48477918" from="9823073" to="1152092910" priority="8" type="highway.trunk_link" spreadType="center" shape="313.72,433.22 275.94,436.44 193.90,458.15">
        <lane id="48477918_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="97.82" shape="288.97,435.33 275.94,436.44 194.02,458.12"/>
    </edge>
    <edge id="491178797#0" from="1591373207" to="1284137095" priority="13" type="highway.trunk" spreadType="center">
        <lane id="491178797#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="24.89" shape="176.28,533.93 171.42,509.52"/>
        <lane id="491178797#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="24.89" shape="173.14,534.55 168.28,510.15"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="491178797#1" from="1284137095" to="3381506666" priority="13" type="highway.trunk" spreadType="center">
        <lane id="491178797#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="171.88,511.66 171.83,511.46"/>
        <lane id="491178797#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="168.75,512.33 168.70,512.13"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="491178799#0" from="cluster_11084375044_682218116" to="5452444914" priority="13" type="highway.trunk" spreadType="center" shape="60.18,361.33 59.12,355.29">
        <lane id="491178799#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.01" shape="61.76,361.05 60.72,355.14"/>
        <lane id="491178799#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.01" shape="58.60,361.61 57.57,355.69"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="491178799#1" from="5452444914" to="1022749752" priority="13" type="highway.trunk" spreadType="center" shape="59.12,355.29 58.60,351.65 56.89,344.18 55.49,336.07 55.94,322.79">
        <lane id="491178799#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="30.87" shape="60.69,354.94 60.17,351.36 58.46,343.87 57.09,335.96 57.46,325.04"/>
        <lane id="491178799#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="30.87" shape="57.52,355.39 57.03,351.94 55.32,344.49 53.89,336.18 54.29,324.26"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="491178801#1" from="643950" to="1284137007" priority="13" type="highway.trunk" spreadType="center" shape="123.93,458.96 134.41,472.07 146.47,488.99 153.81,501.16 155.62,503.71 158.21,511.42">
        <lane id="491178801#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="62.67" shape="122.83,460.15 133.13,473.03 145.13,489.87 152.47,502.04 154.18,504.44 156.66,511.82"/>
        <lane id="491178801#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="62.67" shape="125.33,458.15 135.69,471.11 147.81,488.11 155.15,500.28 157.06,502.98 159.69,510.80"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="491178801#3" from="1284137007" to="1591373192" priority="13" type="highway.trunk" spreadType="center">
        <lane id="491178801#3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="4.89" shape="156.78,512.15 158.68,516.66"/>
        <lane id="491178801#3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="4.89" shape="159.73,510.91 161.63,515.42"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="51704587" from="643951" to="659971029" priority="13" type="highway.trunk" spreadType="center">
        <lane id="51704587_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="22.71" shape="120.80,438.46 103.63,423.61"/>
        <lane id="51704587_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="22.71" shape="118.71,440.88 101.53,426.03"/>
        <lane id="51704587_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="22.71" shape="116.62,443.30 99.44,428.45"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="54108084#0" from="682264890" to="26661443" priority="13" type="highway.trunk" spreadType="center">
        <lane id="54108084#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="18.95" shape="149.83,-0.04 149.41,18.91"/>
        <lane id="54108084#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="18.95" shape="153.03,0.04 152.61,18.98"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="54108084#1" from="26661443" to="5728993827" priority="13" type="highway.trunk" spreadType="center" shape="151.01,19.07 152.32,42.39 151.44,52.40 151.36,53.15 149.97,65.50 142.44,92.25">
        <lane id="54108084#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="74.13" shape="149.42,19.28 150.72,42.36 149.85,52.26 149.77,52.97 148.39,65.19 140.93,91.70"/>
        <lane id="54108084#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="74.13" shape="152.61,19.11 153.92,42.42 153.03,52.54 152.95,53.33 151.55,65.81 144.01,92.57"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="54108084#3" from="5728993827" to="643906" priority="13" type="highway.trunk" spreadType="center" shape="142.44,92.25 139.93,102.50 137.80,113.68 132.35,133.04">
        <lane id="54108084#3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="41.81" shape="140.86,91.99 138.37,102.16 136.24,113.31 130.84,132.50"/>
        <lane id="54108084#3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="41.81" shape="143.97,92.75 141.49,102.84 139.36,114.05 133.92,133.37"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="583053006#0" from="1152092910" to="1359853707" priority="8" type="highway.trunk_link" spreadType="center" shape="193.90,458.15 188.53,459.74 183.56,460.34 176.37,460.20">
        <lane id="583053006#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="17.38" shape="193.78,458.19 188.53,459.74 183.56,460.34 176.66,460.21"/>
    </edge>
    <edge id="583053006#1" from="1359853707" to="1152092841" priority="8" type="highway.trunk_link" spreadType="center" shape="176.37,460.20 173.17,458.94 165.70,455.71 159.95,452.88 154.99,448.85 141.92,442.66">
        <lane id="583053006#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="38.40" shape="176.10,460.09 173.17,458.94 165.70,455.71 159.95,452.88 154.99,448.85 142.06,442.72"/>
    </edge>
    <edge id="603499175" from="342628235" to="5728993707" priority="13" type="highway.trunk" spreadType="center">
        <lane id="603499175_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.06" shape="156.90,113.26 159.17,111.20"/>
        <lane id="603499175_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.06" shape="154.76,110.88 157.03,108.83"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="636647073" from="21099344" to="358204009" priority="14" type="highway.motorway" spreadType="center" shape="21.20,530.72 139.59,496.37 164.95,489.50">
        <lane id="636647073_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="147.79" shape="21.65,532.26 140.02,497.91 163.68,491.50"/>
        <lane id="636647073_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="147.79" shape="20.75,529.18 139.16,494.83 162.84,488.41"/>
        <param key="ref" value="A64(M)"/>
    </edge>
    <edge id="663639113#0" from="1022749752" to="6309394777" priority="13" type="highway.trunk" spreadType="center" shape="55.94,322.79 57.22,314.44 59.53,305.39 63.26,293.95 66.45,285.40 67.82,282.14">
        <lane id="663639113#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="41.12" shape="57.71,321.83 58.79,314.76 61.07,305.84 64.77,294.48 67.94,285.99 69.24,282.90"/>
        <lane id="663639113#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="41.12" shape="54.54,321.35 55.65,314.12 57.99,304.94 61.75,293.42 64.96,284.81 66.29,281.66"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639113#2" from="6309394777" to="8174077586" priority="13" type="highway.trunk" spreadType="center">
        <lane id="663639113#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.90" shape="69.35,282.62 73.93,271.64"/>
        <lane id="663639113#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="11.90" shape="66.40,281.39 70.98,270.41"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639113#3" from="8174077586" to="8174077585" priority="13" type="highway.trunk" spreadType="center" shape="72.55,270.80 77.72,262.29 82.33,254.60">
        <lane id="663639113#3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="18.53" shape="74.04,271.42 79.09,263.12 83.63,255.55"/>
        <lane id="663639113#3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="18.53" shape="71.31,269.76 76.35,261.46 80.88,253.90"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639113#4" from="8174077585" to="26661432" priority="13" type="highway.trunk" spreadType="center" shape="82.33,254.60 82.85,253.75 89.32,242.97 103.71,220.01 105.65,216.92 120.07,190.53 129.60,174.77">
        <lane id="663639113#4_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="89.33" shape="83.77,255.31 84.22,254.58 90.68,243.81 105.07,220.86 107.03,217.73 121.46,191.33 129.25,178.45"/>
        <lane id="663639113#4_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="89.33" shape="81.04,253.64 81.48,252.92 87.96,242.13 102.35,219.16 104.27,216.11 118.68,189.73 126.51,176.79"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639115#0" from="26298432" to="cluster_11084375044_682218116" priority="13" type="highway.trunk" spreadType="center" shape="66.12,383.88 61.66,366.96">
        <lane id="663639115#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="7.31" shape="65.07,373.62 63.21,366.55"/>
        <lane id="663639115#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="7.31" shape="61.98,374.44 60.11,367.37"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639116#0" from="659971029" to="6211583019" priority="13" type="highway.trunk" spreadType="center" shape="98.91,423.76 84.46,415.60 79.60,411.45 67.17,397.89 59.91,384.64 55.13,375.08">
        <lane id="663639116#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="62.04" shape="95.83,420.19 85.38,414.28 80.71,410.30 68.48,396.95 61.33,383.90 56.69,374.62"/>
        <lane id="663639116#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="62.04" shape="93.54,422.56 83.54,416.92 78.49,412.60 65.86,398.83 58.49,385.38 53.83,376.06"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639116#1" from="6211583019" to="cluster_6211583020_6211583022" priority="13" type="highway.trunk" spreadType="center" shape="55.13,375.08 53.47,369.36">
        <lane id="663639116#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="5.67" shape="56.59,374.35 55.01,368.91"/>
        <lane id="663639116#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="5.67" shape="53.51,375.25 51.93,369.81"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639116#3" from="cluster_6211583020_6211583022" to="6211583013" priority="13" type="highway.trunk" spreadType="center" shape="52.29,363.97 50.83,357.17 51.25,349.33">
        <lane id="663639116#3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="54.37,366.03 54.33,365.83"/>
        <lane id="663639116#3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="51.15,366.29 51.11,366.09"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="663639118" from="659971029" to="26298432" priority="13" type="highway.trunk" spreadType="center" shape="98.91,423.76 76.71,401.52 66.12,383.88">
        <lane id="663639118_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="48.35" shape="97.81,418.13 79.25,399.54 68.32,381.33"/>
        <lane id="663639118_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="48.35" shape="95.59,420.44 76.71,401.52 65.58,382.98"/>
        <lane id="663639118_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="48.35" shape="93.37,422.74 74.17,403.50 62.84,384.63"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="673667995#0" from="643945" to="11084375045" priority="13" type="highway.trunk" spreadType="center" shape="16.79,368.56 26.68,370.14 33.21,369.06 39.27,366.37 41.85,364.30">
        <lane id="673667995#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.81" shape="29.73,372.88 34.14,372.15 40.95,369.13 43.74,366.89"/>
        <lane id="673667995#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.81" shape="30.23,369.55 33.21,369.06 39.27,366.37 41.73,364.39"/>
        <lane id="673667995#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="12.81" shape="30.74,366.23 32.28,365.97 37.59,363.61 39.73,361.90"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="673667995#1" from="11084375045" to="250348721" priority="13" type="highway.trunk" spreadType="center">
        <lane id="673667995#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.51" shape="43.96,366.71 45.92,365.15"/>
        <lane id="673667995#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.51" shape="41.97,364.21 43.93,362.65"/>
        <lane id="673667995#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.51" shape="39.98,361.70 41.94,360.14"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="673667995#2" from="250348721" to="6211583013" priority="13" type="highway.trunk" spreadType="center" shape="44.44,362.24 48.78,356.28 51.25,349.33">
        <lane id="673667995#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="46.21,365.25 46.32,365.09"/>
        <lane id="673667995#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="43.35,363.74 43.46,363.58"/>
        <lane id="673667995#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="40.49,362.23 40.60,362.07"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="673731116" from="5728993707" to="1020737673" priority="8" type="highway.trunk_link" spreadType="center" shape="160.93,107.46 167.48,102.50 172.16,95.98 177.27,80.36 181.40,70.31 186.08,64.46 194.71,57.01">
        <lane id="673731116_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="58.62" shape="163.97,105.16 167.48,102.50 172.16,95.98 177.27,80.36 181.40,70.31 186.08,64.46 194.71,57.01"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="812851864" from="9823073" to="370191920" priority="14" type="highway.motorway" spreadType="center" shape="313.72,433.22 280.33,443.21 192.27,469.82 130.81,487.98 70.70,505.70">
        <lane id="812851864_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="240.91" shape="289.63,438.76 279.87,441.68 191.81,468.29 130.36,486.45 58.76,507.55"/>
        <lane id="812851864_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="17.88" length="240.91" shape="290.54,441.82 280.79,444.74 192.73,471.35 131.26,489.51 59.66,510.62"/>
        <param key="ref" value="A64(M)"/>
    </edge>
    <edge id="823888306#1" from="1152092841" to="643951" priority="8" type="highway.trunk_link" spreadType="center" shape="141.92,442.66 132.43,440.20 128.14,440.16 117.06,439.45">
        <lane id="823888306#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="10.94" shape="141.77,442.62 132.43,440.20 131.15,440.19"/>
    </edge>
    <edge id="845622686#0" from="26298420" to="11084375047" priority="13" type="highway.trunk" spreadType="center" shape="51.63,341.46 49.94,334.62 46.48,328.49 41.49,323.51 38.42,321.79">
        <lane id="845622686#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.72" shape="47.36,324.85 43.44,320.93 40.11,319.07"/>
        <lane id="845622686#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.72" shape="43.86,325.88 41.49,323.51 38.55,321.86"/>
        <lane id="845622686#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.72" shape="40.36,326.90 39.54,326.09 36.99,324.65"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="845622686#1" from="11084375047" to="2014304862" priority="13" type="highway.trunk" spreadType="center">
        <lane id="845622686#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.69" shape="39.87,318.93 37.53,317.61"/>
        <lane id="845622686#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.69" shape="38.29,321.72 35.95,320.39"/>
        <lane id="845622686#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="2.69" shape="36.71,324.50 34.37,323.18"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="845622686#2" from="2014304862" to="643907" priority="13" type="highway.trunk" spreadType="center" shape="35.35,320.05 27.84,318.30 20.14,318.83">
        <lane id="845622686#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.59" shape="35.40,316.78 30.97,315.74"/>
        <lane id="845622686#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.59" shape="34.68,319.89 31.18,319.08"/>
        <lane id="845622686#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="3.59" shape="33.95,323.01 31.39,322.41"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="845622687" from="6211583013" to="26298420" priority="13" type="highway.trunk" spreadType="center">
        <lane id="845622687_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="54.63,345.65 54.64,345.45"/>
        <lane id="845622687_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="51.44,345.49 51.44,345.29"/>
        <lane id="845622687_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="0.20" shape="48.24,345.34 48.25,345.14"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="845622689#2" from="250348728" to="2014304908" priority="13" type="highway.trunk" spreadType="center">
        <lane id="845622689#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.21" shape="0.98,359.47 4.79,364.37"/>
        <lane id="845622689#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.21" shape="3.51,357.50 7.32,362.41"/>
        <lane id="845622689#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="6.21" shape="6.04,355.54 9.85,360.45"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="845622689#3" from="2014304908" to="643945" priority="13" type="highway.trunk" spreadType="center" shape="7.69,362.89 11.94,366.19 15.88,368.12 16.79,368.56">
        <lane id="845622689#3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.53" shape="6.20,365.79 10.24,368.92 13.92,370.72"/>
        <lane id="845622689#3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.53" shape="8.17,363.26 11.94,366.19 15.31,367.84"/>
        <lane id="845622689#3_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="8.53" shape="10.13,360.73 13.64,363.46 16.70,364.96"/>
        <param key="ref" value="A61"/>
    </edge>
    <edge id="845622691#0" from="643907" to="250348728" priority="13" type="highway.trunk" spreadType="center" shape="20.14,318.83 17.86,319.44 13.76,321.13 10.01,323.49 6.72,326.46 2.33,332.85 0.02,340.25 0.00,347.99 0.37,349.95 3.08,356.95">
        <lane id="845622691#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="47.92" shape="19.52,315.68 16.83,316.40 12.29,318.28 8.07,320.93 4.30,324.34 -0.58,331.44 -3.18,339.76 -3.20,348.29 -2.72,350.83 -0.16,357.45"/>
        <lane id="845622691#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="47.92" shape="20.35,318.77 17.86,319.44 13.76,321.13 10.01,323.49 6.72,326.46 2.33,332.85 0.02,340.25 0.00,347.99 0.37,349.95 2.83,356.29"/>
        <lane id="845622691#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.41" length="47.92" shape="21.18,321.87 18.89,322.48 15.23,323.98 11.95,326.05 9.14,328.58 5.24,334.26 3.22,340.74 3.20,347.69 3.46,349.07 5.81,355.14"/>
        <param key="ref" value="A61"/>
    </edge>

    <tlLogic id="11084375045" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="11084375047" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="1152092781" type="static" programID="0" offset="0">
        <phase duration="82" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="5"  state="rrrr"/>
    </tlLogic>
    <tlLogic id="1152092841" type="static" programID="0" offset="0">
        <phase duration="80" state="G"/>
        <phase duration="5"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="1284137007" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="1284137095" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="1359853707" type="static" programID="0" offset="0">
        <phase duration="80" state="G"/>
        <phase duration="5"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="1591373175" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="2014304862" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="2014304908" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="250348721" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="250348728" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="26661422" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="26661443" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="301689312" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="5452444914" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="5728993827" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="6211583019" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="6309394777" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="643906" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="643950" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="643951" type="static" programID="0" offset="0">
        <phase duration="40" state="Grrr"/>
        <phase duration="5"  state="yrrr"/>
        <phase duration="40" state="rGGG"/>
        <phase duration="5"  state="ryyy"/>
    </tlLogic>
    <tlLogic id="8174077585" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="8174077586" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="cluster_11084375044_682218116" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="cluster_11084375046_2014304856" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="cluster_11084375048_2014304851" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="cluster_1606819557_7237437075" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="cluster_6211583020_6211583022" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="cluster_643852_6905278502" type="static" programID="0" offset="0">
        <phase duration="82" state="GGG"/>
        <phase duration="3"  state="yyy"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>

    <junction id="1020737673" type="dead_end" x="194.71" y="57.01" incLanes="673731116_0" intLanes="" shape="195.76,58.22 193.66,55.80"/>
    <junction id="1022749752" type="right_before_left" x="55.94" y="322.79" incLanes="491178799#1_0 491178799#1_1 4372130_0 4372130_1" intLanes=":1022749752_0_0 :1022749752_0_1 :1022749752_2_0 :1022749752_2_1" shape="52.96,321.10 59.29,322.07 59.13,323.31 59.10,323.74 59.08,324.18 59.07,324.71 59.05,325.42 52.39,323.80 52.64,322.81 52.72,322.46 52.79,322.11 52.87,321.68">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="11084375045" type="traffic_light" x="41.85" y="364.30" incLanes="673667995#0_0 673667995#0_1 673667995#0_2" intLanes=":11084375045_0_0 :11084375045_0_1 :11084375045_0_2" shape="38.98,360.45 44.95,367.96 44.74,368.14 38.73,360.65">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="11084375047" type="traffic_light" x="38.42" y="321.79" incLanes="845622686#0_0 845622686#0_1 845622686#0_2" intLanes=":11084375047_0_0 :11084375047_0_1 :11084375047_0_2" shape="40.90,317.68 36.20,326.05 35.92,325.89 40.66,317.54">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1152092781" type="traffic_light" x="135.80" y="455.63" incLanes="145796715#0_0 145796715#0_1 145796715#0_2 145796715#0_3" intLanes=":1152092781_0_0 :1152092781_0_1 :1152092781_0_2 :1152092781_0_3" shape="141.05,451.93 131.22,460.13 139.59,450.44 140.17,450.95 140.36,451.14 140.55,451.34 140.76,451.59">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1152092841" type="traffic_light" x="141.92" y="442.66" incLanes="583053006#1_0" intLanes=":1152092841_0_0" shape="142.74,441.28 141.37,444.17 142.17,441.07 142.39,441.13 142.47,441.16 142.54,441.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1152092910" type="priority" x="193.90" y="458.15" incLanes="48477918_0" intLanes=":1152092910_0_0" shape="193.62,456.57 194.43,459.66 194.23,459.72 193.32,456.65">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1152092921" type="dead_end" x="18.11" y="515.67" incLanes="39173305_0" intLanes="" shape="17.81,514.10 18.41,517.24"/>
    <junction id="1284137007" type="traffic_light" x="158.21" y="511.42" incLanes="491178801#1_0 491178801#1_1" intLanes=":1284137007_0_0 :1284137007_0_1" shape="161.21,510.29 155.31,512.77 155.14,512.33">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1284137095" type="traffic_light" x="169.82" y="509.69" incLanes="491178797#0_0 491178797#0_1" intLanes=":1284137095_0_0 :1284137095_0_1" shape="172.99,509.21 166.71,510.46 166.66,510.22 172.92,508.88">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1359853707" type="traffic_light" x="176.37" y="460.20" incLanes="583053006#0_0" intLanes=":1359853707_0_0" shape="176.69,458.61 176.63,461.81 176.20,461.79 176.06,461.77 175.91,461.73 175.74,461.67 175.52,461.58">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1591373171" type="dead_end" x="126.38" y="510.30" incLanes="" intLanes="" shape="126.77,508.75 125.99,511.85"/>
    <junction id="1591373175" type="traffic_light" x="146.59" y="515.35" incLanes="145796724#0_0" intLanes=":1591373175_0_0" shape="147.38,513.95 146.06,516.87 146.84,513.76 147.04,513.82 147.12,513.84 147.19,513.87">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1591373192" type="dead_end" x="162.99" y="522.78" incLanes="145796724#1_0 491178801#3_0 491178801#3_1" intLanes="" shape="155.10,520.96 156.42,518.04 157.11,518.23 157.30,518.16 157.37,517.98 157.34,517.68 157.20,517.28 163.10,514.80 164.29,518.32 164.47,520.85 163.64,522.38 161.80,522.91 158.96,522.43"/>
    <junction id="1591373207" type="dead_end" x="174.71" y="534.24" incLanes="" intLanes="" shape="171.57,534.87 177.85,533.61"/>
    <junction id="2014304862" type="traffic_light" x="35.35" y="320.05" incLanes="845622686#1_0 845622686#1_1 845622686#1_2" intLanes=":2014304862_0_0 :2014304862_0_1 :2014304862_0_2" shape="38.32,316.22 33.59,324.57 35.76,315.22 36.76,315.46 37.10,315.58 37.42,315.73 37.81,315.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2014304908" type="traffic_light" x="7.69" y="362.89" incLanes="845622689#2_0 845622689#2_1 845622689#2_2" intLanes=":2014304908_0_0 :2014304908_0_1 :2014304908_0_2" shape="11.11,359.47 5.22,367.05 4.53,366.50 4.30,366.28 4.08,366.05 3.84,365.76 3.53,365.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="21099344" type="dead_end" x="21.20" y="530.72" incLanes="" intLanes="" shape="20.31,527.65 22.09,533.79"/>
    <junction id="250348721" type="traffic_light" x="44.44" y="362.24" incLanes="673667995#1_0 673667995#1_1 673667995#1_2" intLanes=":250348721_0_0 :250348721_0_1 :250348721_0_2" shape="40.94,358.89 48.70,364.54 48.13,365.31 47.90,365.56 47.66,365.79 47.35,366.06 46.92,366.40">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="250348728" type="traffic_light" x="3.08" y="356.95" incLanes="845622691#0_0 845622691#0_1 845622691#0_2" intLanes=":250348728_0_0 :250348728_0_1 :250348728_0_2" shape="7.30,354.56 -0.28,360.45 -0.90,359.62 -1.10,359.31 -1.26,358.99 -1.43,358.58 -1.65,358.03">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="26298420" type="priority" x="51.63" y="341.46" incLanes="845622687_0 845622687_1 845622687_2" intLanes=":26298420_0_0 :26298420_0_1 :26298420_2_0 :26298420_2_1 :26298420_2_2" shape="52.42,323.66 58.68,325.01 57.63,329.47 56.99,332.80 56.66,335.58 56.49,338.39 56.38,341.80 56.20,346.39 46.61,345.93 46.57,341.61 46.01,337.79 44.93,334.45 43.33,331.60 41.21,329.24 38.61,327.42 49.11,324.34 50.60,325.38 51.20,325.42 51.70,325.15 52.11,324.56">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="26298432" type="priority" x="66.12" y="383.88" incLanes="663639118_0 663639118_1 663639118_2" intLanes=":26298432_0_0 :26298432_0_1" shape="69.70,380.51 61.47,385.45 60.53,383.44 60.28,381.82 60.43,380.37 60.69,378.87 60.79,377.10 60.43,374.85 66.62,373.21 67.41,376.05 67.77,377.03 68.22,377.96 68.83,379.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26661422" type="traffic_light" x="114.01" y="181.47" incLanes="38732625#0_0 38732625#0_1" intLanes=":26661422_0_0 :26661422_0_1" shape="111.21,179.90 116.97,182.70 116.85,182.95 116.80,183.04 116.75,183.12 116.60,183.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26661432" type="priority" x="129.60" y="174.77" incLanes="663639113#4_0 663639113#4_1" intLanes=":26661432_0_0 :26661432_0_1 :26661432_0_2" shape="126.38,169.90 135.29,173.46 133.89,175.80 133.16,176.47 132.38,177.12 131.54,177.98 130.61,179.28 125.14,175.96 125.92,173.85 125.93,173.01 125.90,172.16 126.00,171.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="26661443" type="traffic_light" x="151.01" y="19.07" incLanes="54108084#0_0 54108084#0_1" intLanes=":26661443_0_0 :26661443_0_1" shape="147.81,18.87 154.21,19.02 147.82,19.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="301689312" type="traffic_light" x="117.13" y="122.43" incLanes="27478791#0_0" intLanes=":301689312_0_0" shape="118.57,121.70 115.96,123.55 117.92,121.02 118.19,121.24 118.28,121.32 118.36,121.41 118.45,121.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="301689321" type="priority" x="127.72" y="145.95" incLanes="4372129#1_0 4372129#1_1 27478791#1_0" intLanes=":301689321_0_0 :301689321_0_1 :301689321_2_0" shape="127.13,138.11 133.16,140.27 132.23,142.59 131.87,143.40 131.54,144.21 131.21,145.22 130.85,146.61 124.62,145.14 124.79,142.99 124.56,142.23 124.17,141.48 123.67,140.60 123.09,139.44 126.02,138.15 126.41,138.75 126.60,138.82 126.78,138.74 126.96,138.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="3174228063" type="dead_end" x="507.34" y="379.82" incLanes="400349312_0 400349312_1" intLanes="" shape="508.31,382.87 506.37,376.77"/>
    <junction id="3381506666" type="priority" x="167.93" y="500.83" incLanes="491178797#1_0 491178797#1_1" intLanes=":3381506666_0_0 :3381506666_0_1 :3381506666_0_2 :3381506666_0_3" shape="173.92,513.58 167.66,514.91 164.68,507.63 175.47,500.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="342628235" type="priority" x="151.80" y="115.71" incLanes="147479103#2_0 147479103#2_1 147479103#2_2" intLanes=":342628235_0_0 :342628235_0_1" shape="153.68,109.69 157.98,114.44 157.19,115.20 156.96,115.51 156.79,115.85 156.63,116.30 156.45,116.89 147.22,114.28 148.72,111.98 149.75,111.55 150.94,111.22 152.26,110.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="358204009" type="priority" x="164.95" y="489.50" incLanes="636647073_0 636647073_1" intLanes=":358204009_0_0 :358204009_0_1 :358204009_2_0 :358204009_2_1" shape="195.35,476.39 197.30,482.49 197.37,482.79 198.05,489.15 190.78,489.76 185.36,489.98 180.89,490.11 176.45,490.46 171.16,491.33 164.10,493.05 162.42,486.87">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="370191920" type="priority" x="70.70" y="505.70" incLanes="812851864_0 812851864_1" intLanes=":370191920_0_0 :370191920_1_0 :370191920_1_1" shape="58.31,506.02 60.12,512.16 25.66,522.78 23.80,516.66 23.69,516.24 23.10,513.10 30.63,511.76 36.24,510.90 40.86,510.21 45.44,509.37 50.94,508.07">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="50021952" type="dead_end" x="18.61" y="521.59" incLanes="206817419_0 206817419_1" intLanes="" shape="17.68,518.53 19.54,524.65"/>
    <junction id="5335915830" type="dead_end" x="279.69" y="464.31" incLanes="31972740_0 31972740_1" intLanes="" shape="280.72,467.34 278.66,461.28"/>
    <junction id="5452444914" type="traffic_light" x="59.12" y="355.29" incLanes="491178799#0_0 491178799#0_1" intLanes=":5452444914_0_0 :5452444914_0_1" shape="62.29,354.86 55.99,355.97 55.93,355.62 62.27,354.71">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5728993707" type="priority" x="160.93" y="107.46" incLanes="603499175_0 603499175_1" intLanes=":5728993707_0_0" shape="163.00,103.88 164.94,106.43 163.00,108.43 162.51,109.32 162.04,110.23 161.36,111.23 160.25,112.39 155.96,107.64 158.39,106.01 159.40,105.66 160.42,105.33 161.58,104.81">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5728993827" type="traffic_light" x="142.44" y="92.25" incLanes="54108084#1_0 54108084#1_1" intLanes=":5728993827_0_0 :5728993827_0_1" shape="139.39,91.27 145.55,93.00 145.52,93.13 139.30,91.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6211583013" type="priority" x="51.25" y="349.33" incLanes="663639116#3_0 663639116#3_1 673667995#2_0 673667995#2_1 673667995#2_2" intLanes=":6211583013_0_0 :6211583013_0_1 :6211583013_2_0 :6211583013_2_1 :6211583013_2_2" shape="46.68,344.40 56.27,344.86 56.50,368.31 49.88,367.99 46.69,367.31 37.29,363.91">
        <request index="0" response="00100" foes="00100" cont="0"/>
        <request index="1" response="01100" foes="01100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="6211583019" type="traffic_light" x="55.13" y="375.08" incLanes="663639116#0_0 663639116#0_1" intLanes=":6211583019_0_0 :6211583019_0_1" shape="58.12,373.91 52.40,376.77 52.21,376.38 52.15,376.25 52.10,376.10 52.05,375.93 51.98,375.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6309394777" type="traffic_light" x="67.82" y="282.14" incLanes="663639113#0_0 663639113#0_1" intLanes=":6309394777_0_0 :6309394777_0_1" shape="64.92,280.77 70.83,283.23 70.71,283.52 64.81,281.04">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="643906" type="traffic_light" x="132.35" y="133.04" incLanes="54108084#3_0 54108084#3_1" intLanes=":643906_0_0 :643906_0_1" shape="129.30,132.07 135.46,133.80 135.32,134.23">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="643907" type="priority" x="20.14" y="318.83" incLanes="38732418#5_0 38732418#5_1 845622686#2_0 845622686#2_1 845622686#2_2" intLanes=":643907_0_0 :643907_0_1 :643907_2_0 :643907_2_1 :643907_2_2" shape="25.80,308.24 30.44,312.65 30.03,313.29 30.03,313.55 30.17,313.77 30.45,313.94 30.87,314.08 31.49,324.08 29.41,323.55 27.84,323.12 26.53,322.84 25.21,322.76 23.65,322.94 21.59,323.41 19.11,314.14 22.08,312.81 22.92,311.97 23.66,310.95 24.54,309.72">
        <request index="0" response="00100" foes="00100" cont="0"/>
        <request index="1" response="01100" foes="01100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="643911" type="dead_end" x="100.94" y="109.92" incLanes="" intLanes="" shape="101.92,108.65 99.96,111.19"/>
    <junction id="643945" type="priority" x="16.79" y="368.56" incLanes="845622689#3_0 845622689#3_1 845622689#3_2" intLanes=":643945_0_0 :643945_0_1 :643945_2_0 :643945_2_1 :643945_2_2" shape="30.99,364.56 29.48,374.54 27.66,375.20 27.25,375.71 27.15,376.35 27.38,377.12 27.94,378.01 22.83,381.87 21.12,379.46 19.87,377.60 18.78,376.10 17.52,374.80 15.77,373.55 13.22,372.16 17.40,363.52 20.06,364.71 22.15,365.37 23.97,365.58 25.84,365.45 28.07,365.08">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="643950" type="traffic_light" x="123.93" y="458.96" incLanes="4371997#2_0 4371997#2_1" intLanes=":643950_0_0 :643950_0_1" shape="126.58,457.15 121.58,461.15 125.91,456.44 126.18,456.68 126.27,456.78 126.35,456.87 126.45,456.99">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="643951" type="traffic_light" x="117.06" y="439.45" incLanes="823888306#1_0 145796715#1_0 145796715#1_1 145796715#1_2 145796715#1_3" intLanes=":643951_0_0 :643951_1_0 :643951_1_1 :643951_1_2" shape="131.25,438.59 131.04,441.79 130.34,441.89 130.20,442.02 130.22,442.21 130.37,442.45 130.68,442.75 122.31,452.44 120.72,450.91 119.69,449.63 118.19,447.32 117.16,446.04 115.57,444.51 121.85,437.25 124.83,438.96 126.12,439.06 127.50,438.91 129.15,438.69">
        <request index="0" response="1110" foes="1110" cont="0"/>
        <request index="1" response="0000" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="659971029" type="priority" x="98.91" y="423.76" incLanes="51704587_0 51704587_1 51704587_2" intLanes=":659971029_0_0 :659971029_0_1 :659971029_0_2 :659971029_3_0 :659971029_3_1" shape="104.67,422.40 98.39,429.66 96.24,427.36 95.57,426.45 94.87,425.59 93.89,424.72 92.39,423.75 98.93,416.98">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="682264890" type="dead_end" x="151.43" y="-0.00" incLanes="" intLanes="" shape="154.63,0.07 148.23,-0.07"/>
    <junction id="8174077585" type="traffic_light" x="82.33" y="254.60" incLanes="663639113#3_0 663639113#3_1" intLanes=":8174077585_0_0 :8174077585_0_1" shape="79.68,252.80 85.14,256.14 85.00,256.37 79.51,253.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="8174077586" type="traffic_light" x="72.55" y="270.80" incLanes="663639113#2_0 663639113#2_1" intLanes=":8174077586_0_0 :8174077586_0_1" shape="69.94,268.93 75.41,272.25 69.50,269.79 69.64,269.46 69.70,269.35 69.76,269.24 69.83,269.11">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="9823073" type="dead_end" x="313.72" y="433.22" incLanes="" intLanes="" shape="291.00,443.36 289.17,437.23 289.11,436.92 288.84,433.73 302.23,432.87 310.41,432.99 313.38,434.10 311.13,436.19 303.67,439.28"/>
    <junction id="cluster_11084375044_682218116" type="traffic_light" x="60.92" y="364.15" incLanes="663639115#0_0 663639115#0_1" intLanes=":cluster_11084375044_682218116_0_0 :cluster_11084375044_682218116_0_1" shape="64.75,366.14 58.57,367.78 57.01,361.80 63.32,360.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_11084375046_2014304856" type="traffic_light" x="35.59" y="302.74" incLanes="38732418#2_0 38732418#2_1" intLanes=":cluster_11084375046_2014304856_0_0 :cluster_11084375046_2014304856_0_1" shape="35.00,298.86 39.44,303.46 36.28,306.52 31.64,302.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_11084375048_2014304851" type="traffic_light" x="62.73" y="265.27" incLanes="38732625#1_0 38732625#1_1" intLanes=":cluster_11084375048_2014304851_0_0 :cluster_11084375048_2014304851_0_1" shape="60.14,263.32 65.82,266.28 65.25,267.35 59.71,264.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_1606819557_7237437075" type="traffic_light" x="36.68" y="389.54" incLanes="4371997#0_0 4371997#0_1" intLanes=":cluster_1606819557_7237437075_0_0 :cluster_1606819557_7237437075_0_1" shape="40.23,388.17 36.45,393.33 32.82,390.66 36.90,385.73">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_6211583020_6211583022" type="traffic_light" x="52.88" y="366.67" incLanes="663639116#1_0 663639116#1_1" intLanes=":cluster_6211583020_6211583022_0_0 :cluster_6211583020_6211583022_0_1" shape="56.54,368.47 50.40,370.25 49.16,364.64 55.42,363.30">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_643852_6905278502" type="traffic_light" x="147.85" y="129.08" incLanes="147479103#0_0 147479103#0_1 147479103#0_2" intLanes=":cluster_643852_6905278502_0_0 :cluster_643852_6905278502_0_1 :cluster_643852_6905278502_0_2" shape="143.81,126.26 153.05,128.89 152.65,130.14 152.48,130.57 152.07,131.50 151.78,132.20 142.86,128.64 143.24,127.77 143.39,127.46 143.52,127.16 143.65,126.78">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <connection from="145796715#0" to="145796715#1" fromLane="0" toLane="0" via=":1152092781_0_0" tl="1152092781" linkIndex="0" dir="s" state="O"/>
    <connection from="145796715#0" to="145796715#1" fromLane="1" toLane="1" via=":1152092781_0_1" tl="1152092781" linkIndex="1" dir="s" state="O"/>
    <connection from="145796715#0" to="145796715#1" fromLane="2" toLane="2" via=":1152092781_0_2" tl="1152092781" linkIndex="2" dir="s" state="O"/>
    <connection from="145796715#0" to="145796715#1" fromLane="3" toLane="3" via=":1152092781_0_3" tl="1152092781" linkIndex="3" dir="s" state="O"/>
    <connection from="145796715#1" to="51704587" fromLane="0" toLane="0" via=":643951_1_0" tl="643951" linkIndex="1" dir="s" state="O"/>
    <connection from="145796715#1" to="51704587" fromLane="1" toLane="1" via=":643951_1_1" tl="643951" linkIndex="2" dir="s" state="O"/>
    <connection from="145796715#1" to="51704587" fromLane="2" toLane="2" via=":643951_1_2" tl="643951" linkIndex="3" dir="s" state="O"/>
    <connection from="145796724#0" to="145796724#1" fromLane="0" toLane="0" via=":1591373175_0_0" tl="1591373175" linkIndex="0" dir="s" state="O"/>
    <connection from="147479103#0" to="147479103#2" fromLane="0" toLane="0" via=":cluster_643852_6905278502_0_0" tl="cluster_643852_6905278502" linkIndex="0" dir="s" state="O"/>
    <connection from="147479103#0" to="147479103#2" fromLane="1" toLane="1" via=":cluster_643852_6905278502_0_1" tl="cluster_643852_6905278502" linkIndex="1" dir="s" state="O"/>
    <connection from="147479103#0" to="147479103#2" fromLane="2" toLane="2" via=":cluster_643852_6905278502_0_2" tl="cluster_643852_6905278502" linkIndex="2" dir="s" state="O"/>
    <connection from="147479103#2" to="603499175" fromLane="1" toLane="0" via=":342628235_0_0" dir="s" state="M"/>
    <connection from="147479103#2" to="603499175" fromLane="2" toLane="1" via=":342628235_0_1" dir="s" state="M"/>
    <connection from="27478791#0" to="27478791#1" fromLane="0" toLane="0" via=":301689312_0_0" tl="301689312" linkIndex="0" dir="s" state="O"/>
    <connection from="27478791#1" to="38732625#0" fromLane="0" toLane="0" via=":301689321_2_0" dir="s" state="m"/>
    <connection from="38732418#2" to="38732418#5" fromLane="0" toLane="0" via=":cluster_11084375046_2014304856_0_0" tl="cluster_11084375046_2014304856" linkIndex="0" dir="s" state="O"/>
    <connection from="38732418#2" to="38732418#5" fromLane="1" toLane="1" via=":cluster_11084375046_2014304856_0_1" tl="cluster_11084375046_2014304856" linkIndex="1" dir="s" state="O"/>
    <connection from="38732418#5" to="845622691#0" fromLane="0" toLane="0" via=":643907_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="38732418#5" to="845622691#0" fromLane="1" toLane="1" via=":643907_0_1" dir="s" state="m" visibility="9.00"/>
    <connection from="38732625#0" to="38732625#1" fromLane="0" toLane="0" via=":26661422_0_0" tl="26661422" linkIndex="0" dir="s" state="O"/>
    <connection from="38732625#0" to="38732625#1" fromLane="1" toLane="1" via=":26661422_0_1" tl="26661422" linkIndex="1" dir="s" state="O"/>
    <connection from="38732625#1" to="38732418#2" fromLane="0" toLane="0" via=":cluster_11084375048_2014304851_0_0" tl="cluster_11084375048_2014304851" linkIndex="0" dir="s" state="O"/>
    <connection from="38732625#1" to="38732418#2" fromLane="1" toLane="1" via=":cluster_11084375048_2014304851_0_1" tl="cluster_11084375048_2014304851" linkIndex="1" dir="s" state="O"/>
    <connection from="4371997#0" to="4371997#2" fromLane="0" toLane="0" via=":cluster_1606819557_7237437075_0_0" tl="cluster_1606819557_7237437075" linkIndex="0" dir="s" state="O"/>
    <connection from="4371997#0" to="4371997#2" fromLane="1" toLane="1" via=":cluster_1606819557_7237437075_0_1" tl="cluster_1606819557_7237437075" linkIndex="1" dir="s" state="O"/>
    <connection from="4371997#2" to="491178801#1" fromLane="0" toLane="0" via=":643950_0_0" tl="643950" linkIndex="0" dir="s" state="O"/>
    <connection from="4371997#2" to="491178801#1" fromLane="1" toLane="1" via=":643950_0_1" tl="643950" linkIndex="1" dir="s" state="O"/>
    <connection from="4372129#1" to="38732625#0" fromLane="0" toLane="0" via=":301689321_0_0" dir="s" state="M"/>
    <connection from="4372129#1" to="38732625#0" fromLane="1" toLane="1" via=":301689321_0_1" dir="s" state="M"/>
    <connection from="4372130" to="663639113#0" fromLane="0" toLane="0" via=":1022749752_2_0" dir="s" state="="/>
    <connection from="4372130" to="663639113#0" fromLane="1" toLane="1" via=":1022749752_2_1" dir="s" state="="/>
    <connection from="48477918" to="583053006#0" fromLane="0" toLane="0" via=":1152092910_0_0" dir="s" state="M"/>
    <connection from="491178797#0" to="491178797#1" fromLane="0" toLane="0" via=":1284137095_0_0" tl="1284137095" linkIndex="0" dir="s" state="O"/>
    <connection from="491178797#0" to="491178797#1" fromLane="1" toLane="1" via=":1284137095_0_1" tl="1284137095" linkIndex="1" dir="s" state="O"/>
    <connection from="491178797#1" to="145796715#0" fromLane="0" toLane="0" via=":3381506666_0_0" dir="s" state="M"/>
    <connection from="491178797#1" to="145796715#0" fromLane="1" toLane="1" via=":3381506666_0_1" dir="s" state="M"/>
    <connection from="491178797#1" to="145796715#0" fromLane="1" toLane="2" via=":3381506666_0_2" dir="s" state="M"/>
    <connection from="491178797#1" to="145796715#0" fromLane="1" toLane="3" via=":3381506666_0_3" dir="s" state="M"/>
    <connection from="491178799#0" to="491178799#1" fromLane="0" toLane="0" via=":5452444914_0_0" tl="5452444914" linkIndex="0" dir="s" state="O"/>
    <connection from="491178799#0" to="491178799#1" fromLane="1" toLane="1" via=":5452444914_0_1" tl="5452444914" linkIndex="1" dir="s" state="O"/>
    <connection from="491178799#1" to="663639113#0" fromLane="0" toLane="0" via=":1022749752_0_0" dir="s" state="M"/>
    <connection from="491178799#1" to="663639113#0" fromLane="1" toLane="1" via=":1022749752_0_1" dir="s" state="M"/>
    <connection from="491178801#1" to="491178801#3" fromLane="0" toLane="0" via=":1284137007_0_0" tl="1284137007" linkIndex="0" dir="s" state="O"/>
    <connection from="491178801#1" to="491178801#3" fromLane="1" toLane="1" via=":1284137007_0_1" tl="1284137007" linkIndex="1" dir="s" state="O"/>
    <connection from="51704587" to="663639118" fromLane="0" toLane="0" via=":659971029_0_0" dir="s" state="M"/>
    <connection from="51704587" to="663639118" fromLane="1" toLane="1" via=":659971029_0_1" dir="s" state="M"/>
    <connection from="51704587" to="663639118" fromLane="2" toLane="2" via=":659971029_0_2" dir="s" state="M"/>
    <connection from="51704587" to="663639116#0" fromLane="2" toLane="0" via=":659971029_3_0" dir="R" state="M"/>
    <connection from="51704587" to="663639116#0" fromLane="2" toLane="1" via=":659971029_3_1" dir="R" state="M"/>
    <connection from="54108084#0" to="54108084#1" fromLane="0" toLane="0" via=":26661443_0_0" tl="26661443" linkIndex="0" dir="s" state="O"/>
    <connection from="54108084#0" to="54108084#1" fromLane="1" toLane="1" via=":26661443_0_1" tl="26661443" linkIndex="1" dir="s" state="O"/>
    <connection from="54108084#1" to="54108084#3" fromLane="0" toLane="0" via=":5728993827_0_0" tl="5728993827" linkIndex="0" dir="s" state="O"/>
    <connection from="54108084#1" to="54108084#3" fromLane="1" toLane="1" via=":5728993827_0_1" tl="5728993827" linkIndex="1" dir="s" state="O"/>
    <connection from="54108084#3" to="4372129#1" fromLane="0" toLane="0" via=":643906_0_0" tl="643906" linkIndex="0" dir="s" state="O"/>
    <connection from="54108084#3" to="4372129#1" fromLane="1" toLane="1" via=":643906_0_1" tl="643906" linkIndex="1" dir="s" state="O"/>
    <connection from="583053006#0" to="583053006#1" fromLane="0" toLane="0" via=":1359853707_0_0" tl="1359853707" linkIndex="0" dir="s" state="O"/>
    <connection from="583053006#1" to="823888306#1" fromLane="0" toLane="0" via=":1152092841_0_0" tl="1152092841" linkIndex="0" dir="s" state="O"/>
    <connection from="603499175" to="673731116" fromLane="1" toLane="0" via=":5728993707_0_0" dir="s" state="M"/>
    <connection from="636647073" to="31972740" fromLane="0" toLane="0" via=":358204009_0_0" dir="L" state="M"/>
    <connection from="636647073" to="31972740" fromLane="0" toLane="1" via=":358204009_0_1" dir="L" state="M"/>
    <connection from="636647073" to="400349312" fromLane="0" toLane="0" via=":358204009_2_0" dir="s" state="M"/>
    <connection from="636647073" to="400349312" fromLane="1" toLane="1" via=":358204009_2_1" dir="s" state="M"/>
    <connection from="663639113#0" to="663639113#2" fromLane="0" toLane="0" via=":6309394777_0_0" tl="6309394777" linkIndex="0" dir="s" state="O"/>
    <connection from="663639113#0" to="663639113#2" fromLane="1" toLane="1" via=":6309394777_0_1" tl="6309394777" linkIndex="1" dir="s" state="O"/>
    <connection from="663639113#2" to="663639113#3" fromLane="0" toLane="0" via=":8174077586_0_0" tl="8174077586" linkIndex="0" dir="s" state="O"/>
    <connection from="663639113#2" to="663639113#3" fromLane="1" toLane="1" via=":8174077586_0_1" tl="8174077586" linkIndex="1" dir="s" state="O"/>
    <connection from="663639113#3" to="663639113#4" fromLane="0" toLane="0" via=":8174077585_0_0" tl="8174077585" linkIndex="0" dir="s" state="O"/>
    <connection from="663639113#3" to="663639113#4" fromLane="1" toLane="1" via=":8174077585_0_1" tl="8174077585" linkIndex="1" dir="s" state="O"/>
    <connection from="663639113#4" to="147479103#0" fromLane="0" toLane="0" via=":26661432_0_0" dir="s" state="M"/>
    <connection from="663639113#4" to="147479103#0" fromLane="1" toLane="1" via=":26661432_0_1" dir="s" state="M"/>
    <connection from="663639113#4" to="147479103#0" fromLane="1" toLane="2" via=":26661432_0_2" dir="s" state="M"/>
    <connection from="663639115#0" to="491178799#0" fromLane="0" toLane="0" via=":cluster_11084375044_682218116_0_0" tl="cluster_11084375044_682218116" linkIndex="0" dir="s" state="O"/>
    <connection from="663639115#0" to="491178799#0" fromLane="1" toLane="1" via=":cluster_11084375044_682218116_0_1" tl="cluster_11084375044_682218116" linkIndex="1" dir="s" state="O"/>
    <connection from="663639116#0" to="663639116#1" fromLane="0" toLane="0" via=":6211583019_0_0" tl="6211583019" linkIndex="0" dir="s" state="O"/>
    <connection from="663639116#0" to="663639116#1" fromLane="1" toLane="1" via=":6211583019_0_1" tl="6211583019" linkIndex="1" dir="s" state="O"/>
    <connection from="663639116#1" to="663639116#3" fromLane="0" toLane="0" via=":cluster_6211583020_6211583022_0_0" tl="cluster_6211583020_6211583022" linkIndex="0" dir="s" state="O"/>
    <connection from="663639116#1" to="663639116#3" fromLane="1" toLane="1" via=":cluster_6211583020_6211583022_0_1" tl="cluster_6211583020_6211583022" linkIndex="1" dir="s" state="O"/>
    <connection from="663639116#3" to="845622687" fromLane="0" toLane="0" via=":6211583013_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="663639116#3" to="845622687" fromLane="1" toLane="1" via=":6211583013_0_1" dir="s" state="m" visibility="9.00"/>
    <connection from="663639118" to="663639115#0" fromLane="1" toLane="0" via=":26298432_0_0" dir="s" state="M"/>
    <connection from="663639118" to="663639115#0" fromLane="2" toLane="1" via=":26298432_0_1" dir="s" state="M"/>
    <connection from="673667995#0" to="673667995#1" fromLane="0" toLane="0" via=":11084375045_0_0" tl="11084375045" linkIndex="0" dir="s" state="O"/>
    <connection from="673667995#0" to="673667995#1" fromLane="1" toLane="1" via=":11084375045_0_1" tl="11084375045" linkIndex="1" dir="s" state="O"/>
    <connection from="673667995#0" to="673667995#1" fromLane="2" toLane="2" via=":11084375045_0_2" tl="11084375045" linkIndex="2" dir="s" state="O"/>
    <connection from="673667995#1" to="673667995#2" fromLane="0" toLane="0" via=":250348721_0_0" tl="250348721" linkIndex="0" dir="s" state="O"/>
    <connection from="673667995#1" to="673667995#2" fromLane="1" toLane="1" via=":250348721_0_1" tl="250348721" linkIndex="1" dir="s" state="O"/>
    <connection from="673667995#1" to="673667995#2" fromLane="2" toLane="2" via=":250348721_0_2" tl="250348721" linkIndex="2" dir="s" state="O"/>
    <connection from="673667995#2" to="845622687" fromLane="0" toLane="0" via=":6211583013_2_0" dir="s" state="M"/>
    <connection from="673667995#2" to="845622687" fromLane="1" toLane="1" via=":6211583013_2_1" dir="s" state="M"/>
    <connection from="673667995#2" to="845622687" fromLane="2" toLane="2" via=":6211583013_2_2" dir="s" state="M"/>
    <connection from="812851864" to="39173305" fromLane="0" toLane="0" via=":370191920_0_0" dir="s" state="M"/>
    <connection from="812851864" to="206817419" fromLane="0" toLane="0" via=":370191920_1_0" dir="s" state="M"/>
    <connection from="812851864" to="206817419" fromLane="1" toLane="1" via=":370191920_1_1" dir="s" state="M"/>
    <connection from="823888306#1" to="51704587" fromLane="0" toLane="0" via=":643951_0_0" tl="643951" linkIndex="0" dir="s" state="o"/>
    <connection from="845622686#0" to="845622686#1" fromLane="0" toLane="0" via=":11084375047_0_0" tl="11084375047" linkIndex="0" dir="s" state="O"/>
    <connection from="845622686#0" to="845622686#1" fromLane="1" toLane="1" via=":11084375047_0_1" tl="11084375047" linkIndex="1" dir="s" state="O"/>
    <connection from="845622686#0" to="845622686#1" fromLane="2" toLane="2" via=":11084375047_0_2" tl="11084375047" linkIndex="2" dir="s" state="O"/>
    <connection from="845622686#1" to="845622686#2" fromLane="0" toLane="0" via=":2014304862_0_0" tl="2014304862" linkIndex="0" dir="s" state="O"/>
    <connection from="845622686#1" to="845622686#2" fromLane="1" toLane="1" via=":2014304862_0_1" tl="2014304862" linkIndex="1" dir="s" state="O"/>
    <connection from="845622686#1" to="845622686#2" fromLane="2" toLane="2" via=":2014304862_0_2" tl="2014304862" linkIndex="2" dir="s" state="O"/>
    <connection from="845622686#2" to="845622691#0" fromLane="0" toLane="0" via=":643907_2_0" dir="s" state="M"/>
    <connection from="845622686#2" to="845622691#0" fromLane="1" toLane="1" via=":643907_2_1" dir="s" state="M"/>
    <connection from="845622686#2" to="845622691#0" fromLane="2" toLane="2" via=":643907_2_2" dir="s" state="M"/>
    <connection from="845622687" to="4372130" fromLane="0" toLane="0" via=":26298420_0_0" dir="s" state="M"/>
    <connection from="845622687" to="4372130" fromLane="0" toLane="1" via=":26298420_0_1" dir="s" state="M"/>
    <connection from="845622687" to="845622686#0" fromLane="0" toLane="0" via=":26298420_2_0" dir="s" state="M"/>
    <connection from="845622687" to="845622686#0" fromLane="1" toLane="1" via=":26298420_2_1" dir="s" state="M"/>
    <connection from="845622687" to="845622686#0" fromLane="2" toLane="2" via=":26298420_2_2" dir="s" state="M"/>
    <connection from="845622689#2" to="845622689#3" fromLane="0" toLane="0" via=":2014304908_0_0" tl="2014304908" linkIndex="0" dir="s" state="O"/>
    <connection from="845622689#2" to="845622689#3" fromLane="1" toLane="1" via=":2014304908_0_1" tl="2014304908" linkIndex="1" dir="s" state="O"/>
    <connection from="845622689#2" to="845622689#3" fromLane="2" toLane="2" via=":2014304908_0_2" tl="2014304908" linkIndex="2" dir="s" state="O"/>
    <connection from="845622689#3" to="4371997#0" fromLane="0" toLane="0" via=":643945_0_0" dir="L" state="M"/>
    <connection from="845622689#3" to="4371997#0" fromLane="0" toLane="1" via=":643945_0_1" dir="L" state="M"/>
    <connection from="845622689#3" to="673667995#0" fromLane="0" toLane="0" via=":643945_2_0" dir="s" state="M"/>
    <connection from="845622689#3" to="673667995#0" fromLane="1" toLane="1" via=":643945_2_1" dir="s" state="M"/>
    <connection from="845622689#3" to="673667995#0" fromLane="2" toLane="2" via=":643945_2_2" dir="s" state="M"/>
    <connection from="845622691#0" to="845622689#2" fromLane="0" toLane="0" via=":250348728_0_0" tl="250348728" linkIndex="0" dir="s" state="O"/>
    <connection from="845622691#0" to="845622689#2" fromLane="1" toLane="1" via=":250348728_0_1" tl="250348728" linkIndex="1" dir="s" state="O"/>
    <connection from="845622691#0" to="845622689#2" fromLane="2" toLane="2" via=":250348728_0_2" tl="250348728" linkIndex="2" dir="s" state="O"/>

    <connection from=":1022749752_0" to="663639113#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1022749752_0" to="663639113#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1022749752_2" to="663639113#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1022749752_2" to="663639113#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":11084375045_0" to="673667995#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11084375045_0" to="673667995#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":11084375045_0" to="673667995#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":11084375047_0" to="845622686#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11084375047_0" to="845622686#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":11084375047_0" to="845622686#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1152092781_0" to="145796715#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152092781_0" to="145796715#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1152092781_0" to="145796715#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1152092781_0" to="145796715#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1152092841_0" to="823888306#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1152092910_0" to="583053006#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1284137007_0" to="491178801#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1284137007_0" to="491178801#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1284137095_0" to="491178797#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1284137095_0" to="491178797#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1359853707_0" to="583053006#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1591373175_0" to="145796724#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2014304862_0" to="845622686#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2014304862_0" to="845622686#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2014304862_0" to="845622686#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2014304908_0" to="845622689#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2014304908_0" to="845622689#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2014304908_0" to="845622689#3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":250348721_0" to="673667995#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250348721_0" to="673667995#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":250348721_0" to="673667995#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":250348728_0" to="845622689#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":250348728_0" to="845622689#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":250348728_0" to="845622689#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":26298420_0" to="4372130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26298420_0" to="4372130" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26298420_2" to="845622686#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26298420_2" to="845622686#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26298420_2" to="845622686#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":26298432_0" to="663639115#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26298432_0" to="663639115#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26661422_0" to="38732625#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26661422_0" to="38732625#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26661432_0" to="147479103#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26661432_0" to="147479103#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26661432_0" to="147479103#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":26661443_0" to="54108084#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26661443_0" to="54108084#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":301689312_0" to="27478791#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":301689321_0" to="38732625#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":301689321_0" to="38732625#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":301689321_2" to="38732625#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3381506666_0" to="145796715#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3381506666_0" to="145796715#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3381506666_0" to="145796715#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":3381506666_0" to="145796715#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":342628235_0" to="603499175" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":342628235_0" to="603499175" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":358204009_0" to="31972740" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":358204009_0" to="31972740" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":358204009_2" to="400349312" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":358204009_2" to="400349312" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":370191920_0" to="39173305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370191920_1" to="206817419" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":370191920_1" to="206817419" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5452444914_0" to="491178799#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5452444914_0" to="491178799#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5728993707_0" to="673731116" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5728993827_0" to="54108084#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5728993827_0" to="54108084#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6211583013_0" to="845622687" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6211583013_0" to="845622687" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6211583013_2" to="845622687" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6211583013_2" to="845622687" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6211583013_2" to="845622687" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":6211583019_0" to="663639116#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6211583019_0" to="663639116#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6309394777_0" to="663639113#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6309394777_0" to="663639113#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643906_0" to="4372129#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643906_0" to="4372129#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643907_0" to="845622691#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643907_0" to="845622691#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643907_2" to="845622691#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643907_2" to="845622691#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643907_2" to="845622691#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":643945_0" to="4371997#0" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":643945_0" to="4371997#0" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":643945_2" to="673667995#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643945_2" to="673667995#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643945_2" to="673667995#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":643950_0" to="491178801#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643950_0" to="491178801#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643951_0" to="51704587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643951_1" to="51704587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":643951_1" to="51704587" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":643951_1" to="51704587" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":659971029_0" to="663639118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":659971029_0" to="663639118" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":659971029_0" to="663639118" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":659971029_3" to="663639116#0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":659971029_3" to="663639116#0" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":8174077585_0" to="663639113#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8174077585_0" to="663639113#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8174077586_0" to="663639113#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8174077586_0" to="663639113#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_11084375044_682218116_0" to="491178799#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_11084375044_682218116_0" to="491178799#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_11084375046_2014304856_0" to="38732418#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_11084375046_2014304856_0" to="38732418#5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_11084375048_2014304851_0" to="38732418#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_11084375048_2014304851_0" to="38732418#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1606819557_7237437075_0" to="4371997#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1606819557_7237437075_0" to="4371997#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_6211583020_6211583022_0" to="663639116#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_6211583020_6211583022_0" to="663639116#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_643852_6905278502_0" to="147479103#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_643852_6905278502_0" to="147479103#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_643852_6905278502_0" to="147479103#2" fromLane="2" toLane="2" dir="s" state="M"/>

    <roundabout nodes="11084375045 11084375047 2014304862 2014304908 250348721 250348728 26298420 6211583013 643907 643945" edges="673667995#0 673667995#1 673667995#2 845622686#0 845622686#1 845622686#2 845622687 845622689#2 845622689#3 845622691#0"/>

</net>
