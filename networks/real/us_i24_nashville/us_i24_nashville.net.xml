<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 3/8/2020 4:47:52 PM by Netedit Version 0.32.0
<?xml version="1.0" encoding="UTF-8"?>

<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\barbouww\Downloads\i24.net.xml"/>
    </input>

    <output>
        <output-file value="H:\I24_topography\i24_trim.net.xml"/>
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

    <location netOffset="-523953.70,-3968336.93" convBoundary="2925.77,3890.66,22461.10,24784.71" origBoundary="-86.734568,35.858761,-86.485704,36.081923" projParameter="+proj=utm +zone=16 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="8.33" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="1.00"/>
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

    <edge id=":1241354554_0" function="internal">
        <lane id=":1241354554_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.48" shape="14866.51,13048.23 14865.01,13047.83 14863.73,13047.96 14862.69,13048.60 14861.88,13049.77"/>
    </edge>
    <edge id=":1241354554_1" function="internal">
        <lane id=":1241354554_1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="6.63" shape="14866.51,13048.23 14860.35,13045.65"/>
        <lane id=":1241354554_1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="6.63" shape="14867.75,13045.17 14861.67,13042.63"/>
    </edge>
    <edge id=":1241354554_3" function="internal">
        <lane id=":1241354554_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="9.73" shape="14866.21,13041.06 14861.88,13049.77"/>
    </edge>
    <edge id=":1241354554_4" function="internal">
        <lane id=":1241354554_4_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="5.41" shape="14866.21,13041.06 14865.38,13042.25 14864.34,13042.90 14863.10,13043.03 14861.67,13042.63"/>
    </edge>
    <edge id=":1241354682_0" function="internal">
        <lane id=":1241354682_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="15.11" shape="8104.16,19588.21 8107.17,19586.64 8109.96,19585.32 8112.85,19583.48 8116.15,19580.38"/>
        <lane id=":1241354682_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="15.11" shape="8104.16,19588.21 8107.49,19587.05 8111.04,19586.59 8114.75,19585.53 8118.59,19582.60"/>
    </edge>
    <edge id=":1241354682_2" function="internal">
        <lane id=":1241354682_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="14.39" shape="8106.45,19590.99 8116.15,19580.38"/>
        <lane id=":1241354682_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="14.39" shape="8108.89,19593.21 8118.59,19582.60"/>
        <lane id=":1241354682_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="14.39" shape="8111.33,19595.43 8121.04,19584.81"/>
        <lane id=":1241354682_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="14.39" shape="8113.77,19597.65 8123.49,19587.03"/>
    </edge>
    <edge id=":1241354761_0" function="internal">
        <lane id=":1241354761_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="8.84" shape="6713.88,20617.03 6722.69,20616.48"/>
    </edge>
    <edge id=":1241354761_1" function="internal">
        <lane id=":1241354761_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="8.75" shape="6715.53,20621.04 6717.19,20619.16 6718.93,20617.77 6720.77,20616.88 6722.69,20616.48"/>
    </edge>
    <edge id=":1241354935_0" function="internal">
        <lane id=":1241354935_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.10" shape="7648.33,20011.17 7648.33,20011.17"/>
    </edge>
    <edge id=":1241355114_0" function="internal">
        <lane id=":1241355114_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.26" shape="14704.28,12970.79 14703.99,12970.62"/>
        <lane id=":1241355114_0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.26" shape="14705.83,12967.87 14705.67,12967.78"/>
    </edge>
    <edge id=":1241355233_0" function="internal">
        <lane id=":1241355233_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.28" shape="7658.15,20098.96 7658.18,20099.24"/>
    </edge>
    <edge id=":1241355254_0" function="internal">
        <lane id=":1241355254_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.41" shape="10230.86,17224.22 10230.78,17223.75"/>
        <lane id=":1241355254_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.41" shape="10234.10,17223.56 10234.04,17223.24"/>
    </edge>
    <edge id=":1241355254_2" function="internal">
        <lane id=":1241355254_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="10234.10,17223.56 10234.66,17222.19 10235.39,17221.62"/>
    </edge>
    <edge id=":1241355254_6" function="internal">
        <lane id=":1241355254_6_0" index="0" speed="27.78" length="2.41" shape="10235.39,17221.62 10236.28,17221.86 10237.33,17222.91"/>
    </edge>
    <edge id=":1241355254_3" function="internal">
        <lane id=":1241355254_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.14" shape="10240.56,17222.21 10240.57,17222.25"/>
        <lane id=":1241355254_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.14" shape="10237.30,17222.73 10237.33,17222.91"/>
    </edge>
    <edge id=":1241355254_5" function="internal">
        <lane id=":1241355254_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="10237.30,17222.73 10236.68,17224.08 10235.93,17224.61"/>
    </edge>
    <edge id=":1241355254_7" function="internal">
        <lane id=":1241355254_7_0" index="0" speed="27.78" length="2.41" shape="10235.93,17224.61 10235.05,17224.33 10234.04,17223.24"/>
    </edge>
    <edge id=":1241355371_0" function="internal">
        <lane id=":1241355371_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="19.58" shape="18499.89,8254.08 18495.87,8259.10 18493.24,8263.45 18491.36,8267.26 18489.59,8270.64"/>
    </edge>
    <edge id=":1241355371_1" function="internal">
        <lane id=":1241355371_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.54" shape="18499.89,8254.08 18486.80,8268.57"/>
        <lane id=":1241355371_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.54" shape="18497.45,8251.85 18484.35,8266.35"/>
        <lane id=":1241355371_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.54" shape="18495.01,8249.63 18481.91,8264.13"/>
        <lane id=":1241355371_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.54" shape="18492.57,8247.41 18479.47,8261.92"/>
    </edge>
    <edge id=":1241355386_0" function="internal">
        <lane id=":1241355386_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.25" shape="14635.18,12929.92 14634.86,12929.72"/>
        <lane id=":1241355386_0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.25" shape="14636.86,12927.08 14636.75,12927.02"/>
    </edge>
    <edge id=":1241355409_0" function="internal">
        <lane id=":1241355409_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.29" shape="7567.57,20469.63 7567.45,20469.89"/>
    </edge>
    <edge id=":1241355410_0" function="internal">
        <lane id=":1241355410_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="5.91" shape="14528.92,12855.71 14527.67,12854.53 14527.06,12853.45 14526.45,12852.38 14525.16,12851.24"/>
    </edge>
    <edge id=":1241355410_1" function="internal">
        <lane id=":1241355410_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="4.41" shape="14530.81,12853.01 14529.97,12852.27 14529.37,12851.39 14529.02,12850.38 14528.90,12849.23"/>
    </edge>
    <edge id=":1241355485_0" function="internal">
        <lane id=":1241355485_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="12390.44,15201.06 12390.41,15200.76"/>
        <lane id=":1241355485_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="12393.73,15200.71 12393.69,15200.41"/>
    </edge>
    <edge id=":1241355485_2" function="internal">
        <lane id=":1241355485_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12393.73,15200.71 12394.41,15199.39 12395.19,15198.89"/>
    </edge>
    <edge id=":1241355485_6" function="internal">
        <lane id=":1241355485_6_0" index="0" speed="27.78" length="2.41" shape="12395.19,15198.89 12396.05,15199.21 12397.01,15200.35"/>
    </edge>
    <edge id=":1241355485_3" function="internal">
        <lane id=":1241355485_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="12400.26,15199.70 12400.29,15200.00"/>
        <lane id=":1241355485_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="12396.97,15200.05 12397.01,15200.35"/>
    </edge>
    <edge id=":1241355485_5" function="internal">
        <lane id=":1241355485_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12396.97,15200.05 12396.29,15201.37 12395.51,15201.87"/>
    </edge>
    <edge id=":1241355485_7" function="internal">
        <lane id=":1241355485_7_0" index="0" speed="27.78" length="2.41" shape="12395.51,15201.87 12394.65,15201.55 12393.69,15200.41"/>
    </edge>
    <edge id=":1241356094_0" function="internal">
        <lane id=":1241356094_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="34.33" shape="12847.13,14791.91 12851.49,14789.38 12857.99,14785.63 12866.22,14780.43 12875.79,14773.55"/>
        <lane id=":1241356094_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="34.33" shape="12847.13,14791.91 12851.78,14789.80 12858.93,14786.98 12867.84,14782.69 12877.80,14776.16"/>
    </edge>
    <edge id=":1241356094_2" function="internal">
        <lane id=":1241356094_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.04" shape="12849.05,14794.64 12875.79,14773.55"/>
        <lane id=":1241356094_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.04" shape="12851.08,14797.25 12877.80,14776.16"/>
        <lane id=":1241356094_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.04" shape="12853.10,14799.85 12879.82,14778.77"/>
        <lane id=":1241356094_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.04" shape="12855.13,14802.45 12881.84,14781.38"/>
    </edge>
    <edge id=":1241356304_0" function="internal">
        <lane id=":1241356304_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="12355.63,14794.96 12356.33,14793.65 12357.11,14793.16 12357.97,14793.49 12358.91,14794.64"/>
    </edge>
    <edge id=":1241356401_0" function="internal">
        <lane id=":1241356401_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="18.79" shape="12482.89,15078.39 12487.51,15074.33 12490.71,15070.71 12493.13,15067.45 12495.44,15064.50"/>
    </edge>
    <edge id=":1241356401_1" function="internal">
        <lane id=":1241356401_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="18.74" shape="12482.89,15078.39 12497.82,15067.04"/>
        <lane id=":1241356401_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="18.74" shape="12484.92,15081.00 12499.84,15069.65"/>
        <lane id=":1241356401_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="18.74" shape="12486.94,15083.61 12501.85,15072.27"/>
        <lane id=":1241356401_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="18.74" shape="12488.96,15086.21 12503.86,15074.88"/>
    </edge>
    <edge id=":1241357374_0" function="internal">
        <lane id=":1241357374_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="6856.31,20768.88 6856.64,20770.33 6856.37,20771.22 6855.50,20771.53 6854.03,20771.28"/>
    </edge>
    <edge id=":1844867707_0" function="internal">
        <lane id=":1844867707_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="34.53" shape="14693.77,12887.22 14699.57,12876.78 14703.63,12867.77 14706.44,12860.68 14708.47,12856.02"/>
    </edge>
    <edge id=":1844867707_1" function="internal">
        <lane id=":1844867707_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.58" shape="14693.77,12887.22 14711.37,12857.52"/>
        <lane id=":1844867707_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.58" shape="14696.57,12888.96 14714.19,12859.24"/>
        <lane id=":1844867707_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.58" shape="14699.37,12890.71 14717.01,12860.95"/>
        <lane id=":1844867707_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="34.58" shape="14702.17,12892.45 14719.83,12862.66"/>
    </edge>
    <edge id=":1844867715_0" function="internal">
        <lane id=":1844867715_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="26.08" shape="14793.49,13136.36 14769.24,13145.93"/>
    </edge>
    <edge id=":1844867715_1" function="internal">
        <lane id=":1844867715_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="26.07" shape="14792.01,13133.30 14787.29,13136.09 14780.78,13139.95 14774.19,13143.64 14769.24,13145.93"/>
    </edge>
    <edge id=":1844867719_0" function="internal">
        <lane id=":1844867719_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="25.82" shape="14366.31,13348.57 14371.35,13341.44 14374.80,13335.25 14377.21,13330.14 14379.12,13326.23"/>
    </edge>
    <edge id=":1844867719_1" function="internal">
        <lane id=":1844867719_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.79" shape="14366.31,13348.57 14381.97,13328.12"/>
        <lane id=":1844867719_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.79" shape="14368.90,13350.62 14384.57,13330.15"/>
        <lane id=":1844867719_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.79" shape="14371.48,13352.67 14387.17,13332.18"/>
        <lane id=":1844867719_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="25.79" shape="14374.07,13354.73 14389.77,13334.21"/>
    </edge>
    <edge id=":1844879372_0" function="internal">
        <lane id=":1844879372_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18548.93,8098.84 18549.15,8098.59"/>
        <lane id=":1844879372_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18551.37,8101.06 18551.58,8100.83"/>
        <lane id=":1844879372_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18553.81,8103.28 18554.00,8103.07"/>
        <lane id=":1844879372_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18556.25,8105.50 18556.43,8105.31"/>
    </edge>
    <edge id=":1844879374_0" function="internal">
        <lane id=":1844879374_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18599.09,8145.97 18598.88,8146.20"/>
        <lane id=":1844879374_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18596.67,8143.74 18596.46,8143.96"/>
        <lane id=":1844879374_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18594.24,8141.50 18594.04,8141.72"/>
        <lane id=":1844879374_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18591.81,8139.27 18591.62,8139.48"/>
    </edge>
    <edge id=":1844879375_0" function="internal">
        <lane id=":1844879375_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18558.27,8190.04 18558.10,8190.23"/>
        <lane id=":1844879375_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18555.85,8187.80 18555.66,8188.01"/>
        <lane id=":1844879375_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18553.43,8185.56 18553.22,8185.79"/>
        <lane id=":1844879375_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18551.01,8183.32 18550.78,8183.56"/>
    </edge>
    <edge id=":1844879378_0" function="internal">
        <lane id=":1844879378_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18279.39,8495.26 18279.20,8495.47"/>
        <lane id=":1844879378_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18276.96,8493.03 18276.76,8493.25"/>
        <lane id=":1844879378_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18274.52,8490.80 18274.32,8491.03"/>
        <lane id=":1844879378_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18272.09,8488.58 18271.87,8488.81"/>
    </edge>
    <edge id=":1844879381_0" function="internal">
        <lane id=":1844879381_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="22.74" shape="17976.47,8728.83 17981.32,8722.94 17984.77,8717.91 17987.33,8713.68 17989.48,8710.22"/>
    </edge>
    <edge id=":1844879381_1" function="internal">
        <lane id=":1844879381_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.70" shape="17976.47,8728.83 17992.15,8712.34"/>
        <lane id=":1844879381_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.70" shape="17978.93,8731.04 17994.58,8714.57"/>
        <lane id=":1844879381_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.70" shape="17981.38,8733.24 17997.01,8716.81"/>
        <lane id=":1844879381_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.70" shape="17983.83,8735.45 17999.43,8719.04"/>
    </edge>
    <edge id=":1844879421_0" function="internal">
        <lane id=":1844879421_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="4.31" shape="14986.04,12369.89 14983.10,12365.20"/>
        <lane id=":1844879421_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="4.31" shape="14986.04,12369.89 14985.98,12366.80"/>
    </edge>
    <edge id=":1844879421_2" function="internal">
        <lane id=":1844879421_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.69" shape="14981.99,12367.21 14983.10,12365.20"/>
        <lane id=":1844879421_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.69" shape="14984.75,12369.04 14985.98,12366.80"/>
        <lane id=":1844879421_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.69" shape="14987.51,12370.86 14988.87,12368.39"/>
        <lane id=":1844879421_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.69" shape="14990.27,12372.69 14991.76,12369.99"/>
    </edge>
    <edge id=":1844879453_0" function="internal">
        <lane id=":1844879453_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="26.03" shape="12359.63,14872.64 12359.45,14865.08 12359.92,14857.78 12360.47,14851.41 12360.55,14846.65"/>
    </edge>
    <edge id=":1844879453_1" function="internal">
        <lane id=":1844879453_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12362.91,14872.34 12363.62,14871.03 12364.40,14870.54"/>
    </edge>
    <edge id=":1844879453_6" function="internal">
        <lane id=":1844879453_6_0" index="0" speed="27.78" length="2.41" shape="12364.40,14870.54 12365.26,14870.88 12366.20,14872.03"/>
    </edge>
    <edge id=":1844879453_2" function="internal">
        <lane id=":1844879453_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="26.25" shape="12363.83,14846.34 12365.21,14851.62 12367.90,14858.74 12370.84,14865.80 12372.98,14870.90"/>
    </edge>
    <edge id=":1844879453_3" function="internal">
        <lane id=":1844879453_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="25.92" shape="12363.83,14846.34 12364.79,14851.00 12366.49,14857.16 12368.28,14864.26 12369.49,14871.73"/>
        <lane id=":1844879453_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="25.92" shape="12363.83,14846.34 12366.20,14872.03"/>
    </edge>
    <edge id=":1844879453_5" function="internal">
        <lane id=":1844879453_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.65" shape="12363.83,14846.34 12363.13,14847.65 12362.35,14848.13 12362.13,14848.05"/>
    </edge>
    <edge id=":1844879453_7" function="internal">
        <lane id=":1844879453_7_0" index="0" speed="27.78" length="2.17" shape="12362.13,14848.05 12361.49,14847.80 12360.55,14846.65"/>
    </edge>
    <edge id=":1844879458_0" function="internal">
        <lane id=":1844879458_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.36" shape="12402.57,14899.34 12406.49,14900.01 12410.66,14900.76 12414.83,14901.29 12418.77,14901.28"/>
    </edge>
    <edge id=":1844879458_1" function="internal">
        <lane id=":1844879458_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.36" shape="12402.49,14902.87 12418.77,14901.28"/>
    </edge>
    <edge id=":1844879476_0" function="internal">
        <lane id=":1844879476_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="11553.83,15868.08 11553.69,15868.22"/>
        <lane id=":1844879476_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="11551.54,15865.70 11551.35,15865.89"/>
        <lane id=":1844879476_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="11549.25,15863.33 11549.02,15863.56"/>
        <lane id=":1844879476_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="11546.96,15860.95 11546.68,15861.23"/>
    </edge>
    <edge id=":1913883938_0" function="internal">
        <lane id=":1913883938_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.20" shape="12363.06,14909.77 12362.49,14903.61"/>
        <lane id=":1913883938_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.20" shape="12366.35,14909.47 12365.78,14903.30"/>
    </edge>
    <edge id=":1913883938_2" function="internal">
        <lane id=":1913883938_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="2.71" shape="12366.35,14909.47 12366.83,14908.08 12367.86,14907.41"/>
    </edge>
    <edge id=":1913883938_3" function="internal">
        <lane id=":1913883938_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12366.35,14909.47 12367.06,14908.16 12367.84,14907.68"/>
    </edge>
    <edge id=":1913883938_8" function="internal">
        <lane id=":1913883938_8_0" index="0" speed="25.00" length="8.17" shape="12367.86,14907.41 12368.55,14906.95 12371.52,14906.09 12375.73,14905.49"/>
    </edge>
    <edge id=":1913883938_9" function="internal">
        <lane id=":1913883938_9_0" index="0" speed="27.78" length="2.41" shape="12367.84,14907.68 12368.70,14908.01 12369.63,14909.17"/>
    </edge>
    <edge id=":1913883938_4" function="internal">
        <lane id=":1913883938_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.01" shape="12372.35,14902.69 12372.67,14904.03 12373.34,14904.94 12374.36,14905.43 12375.73,14905.49"/>
    </edge>
    <edge id=":1913883938_5" function="internal">
        <lane id=":1913883938_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.20" shape="12372.35,14902.69 12372.92,14908.87"/>
        <lane id=":1913883938_5_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.20" shape="12369.06,14903.00 12369.63,14909.17"/>
    </edge>
    <edge id=":1913883938_7" function="internal">
        <lane id=":1913883938_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12369.06,14903.00 12368.36,14904.31 12367.57,14904.79"/>
    </edge>
    <edge id=":1913883938_10" function="internal">
        <lane id=":1913883938_10_0" index="0" speed="27.78" length="2.41" shape="12367.57,14904.79 12366.71,14904.46 12365.78,14903.30"/>
    </edge>
    <edge id=":1913883940_0" function="internal">
        <lane id=":1913883940_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="4.50" shape="10661.29,16799.80 10659.59,16794.43"/>
        <lane id=":1913883940_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="4.50" shape="10661.29,16799.80 10661.74,16799.00 10661.69,16798.25 10661.62,16797.49 10662.03,16796.65"/>
    </edge>
    <edge id=":1913883940_2" function="internal">
        <lane id=":1913883940_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.83" shape="10657.87,16796.32 10659.59,16794.43"/>
        <lane id=":1913883940_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.83" shape="10660.19,16798.68 10662.03,16796.65"/>
        <lane id=":1913883940_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.83" shape="10662.50,16801.04 10664.47,16798.87"/>
        <lane id=":1913883940_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.83" shape="10664.81,16803.40 10666.92,16801.09"/>
    </edge>
    <edge id=":1913883944_0" function="internal">
        <lane id=":1913883944_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="5.69" shape="10499.33,17015.46 10493.73,17014.42"/>
    </edge>
    <edge id=":1913883944_1" function="internal">
        <lane id=":1913883944_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.00" shape="10499.33,17015.46 10497.30,17017.67"/>
        <lane id=":1913883944_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.00" shape="10496.89,17013.24 10494.87,17015.45"/>
        <lane id=":1913883944_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.00" shape="10494.45,17011.01 10492.43,17013.23"/>
        <lane id=":1913883944_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="3.00" shape="10492.02,17008.78 10489.99,17011.00"/>
    </edge>
    <edge id=":1913883946_0" function="internal">
        <lane id=":1913883946_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.59" shape="10211.08,17116.09 10209.33,17104.63"/>
        <lane id=":1913883946_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.59" shape="10214.34,17115.54 10212.58,17104.08"/>
    </edge>
    <edge id=":1913883946_2" function="internal">
        <lane id=":1913883946_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="11.66" shape="10207.39,17115.96 10208.25,17112.92 10209.09,17110.59 10209.57,17108.10 10209.33,17104.63"/>
    </edge>
    <edge id=":1913883961_0" function="internal">
        <lane id=":1913883961_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="13.06" shape="10273.41,17141.00 10276.91,17140.95 10280.05,17140.97 10283.08,17140.59 10286.21,17139.35"/>
    </edge>
    <edge id=":1913883961_1" function="internal">
        <lane id=":1913883961_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="13.06" shape="10274.24,17144.55 10277.45,17143.27 10280.33,17142.15 10283.15,17140.92 10286.21,17139.35"/>
    </edge>
    <edge id=":1913883980_0" function="internal">
        <lane id=":1913883980_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="20.21" shape="10179.07,17201.28 10186.67,17182.56"/>
    </edge>
    <edge id=":1913883980_1" function="internal">
        <lane id=":1913883980_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="20.20" shape="10179.07,17201.28 10181.15,17197.24 10184.10,17192.56 10187.20,17187.95 10189.74,17184.16"/>
    </edge>
    <edge id=":1913883984_0" function="internal">
        <lane id=":1913883984_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.18" shape="10298.62,17336.28 10295.24,17346.93"/>
    </edge>
    <edge id=":1913883984_1" function="internal">
        <lane id=":1913883984_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="11.19" shape="10298.62,17336.28 10297.33,17339.12 10295.88,17341.05 10294.13,17342.81 10291.97,17345.14"/>
    </edge>
    <edge id=":1913884005_0" function="internal">
        <lane id=":1913884005_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.44" shape="10217.73,17377.94 10213.57,17378.06 10208.96,17378.50 10204.49,17379.44 10200.74,17381.02"/>
    </edge>
    <edge id=":1913884005_1" function="internal">
        <lane id=":1913884005_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.33" shape="10216.69,17374.30 10212.84,17375.77 10208.57,17377.38 10204.38,17379.13 10200.74,17381.02"/>
    </edge>
    <edge id=":1913884026_0" function="internal">
        <lane id=":1913884026_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="7.29" shape="10264.24,17404.77 10263.55,17402.78 10262.72,17401.57 10261.60,17400.52 10260.03,17399.01"/>
    </edge>
    <edge id=":1913884026_1" function="internal">
        <lane id=":1913884026_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.58" shape="10267.43,17403.94 10266.50,17401.85 10265.37,17400.62 10264.29,17399.38 10263.55,17397.25"/>
        <lane id=":1913884026_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.58" shape="10267.43,17403.94 10267.03,17401.83 10267.00,17400.34 10267.03,17398.84 10266.80,17396.69"/>
    </edge>
    <edge id=":1913884026_3" function="internal">
        <lane id=":1913884026_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.88" shape="10273.30,17395.58 10273.50,17397.56 10273.45,17398.94 10273.46,17400.32 10273.82,17402.27"/>
        <lane id=":1913884026_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.88" shape="10270.05,17396.13 10270.26,17398.20 10270.23,17399.64 10270.24,17401.07 10270.62,17403.10"/>
    </edge>
    <edge id=":1913884047_0" function="internal">
        <lane id=":1913884047_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="35.03" shape="10279.30,17408.71 10276.46,17421.30 10273.30,17426.00 10269.83,17422.79 10266.05,17411.68"/>
    </edge>
    <edge id=":1913884047_1" function="internal">
        <lane id=":1913884047_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="26.52" shape="10279.30,17408.71 10277.15,17418.24 10274.76,17421.79 10272.13,17419.36 10269.26,17410.94"/>
    </edge>
    <edge id=":1913884047_2" function="internal">
        <lane id=":1913884047_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.83" shape="10272.41,17409.91 10272.01,17411.35 10271.35,17412.00 10270.44,17411.86 10269.26,17410.94"/>
    </edge>
    <edge id=":1913884051_0" function="internal">
        <lane id=":1913884051_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="4.54" shape="9851.47,17717.99 9853.13,17723.41"/>
        <lane id=":1913884051_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="4.54" shape="9851.47,17717.99 9851.02,17718.81 9851.06,17719.57 9851.12,17720.34 9850.70,17721.19"/>
    </edge>
    <edge id=":1913884051_2" function="internal">
        <lane id=":1913884051_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.89" shape="9854.92,17721.46 9853.13,17723.41"/>
        <lane id=":1913884051_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.89" shape="9852.59,17719.12 9850.70,17721.19"/>
        <lane id=":1913884051_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.89" shape="9850.26,17716.77 9848.26,17718.96"/>
        <lane id=":1913884051_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2.89" shape="9847.93,17714.43 9845.82,17716.74"/>
    </edge>
    <edge id=":1913922187_0" function="internal">
        <lane id=":1913922187_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.45" shape="6600.51,20638.58 6597.57,20635.33"/>
        <lane id=":1913922187_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.45" shape="6600.65,20635.28 6597.52,20632.03"/>
    </edge>
    <edge id=":1913922187_2" function="internal">
        <lane id=":1913922187_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="47.32" shape="6600.65,20635.28 6583.05,20633.22 6577.21,20630.85 6583.11,20628.17 6599.68,20625.36"/>
    </edge>
    <edge id=":1913922187_3" function="internal">
        <lane id=":1913922187_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.17" shape="6600.65,20635.28 6599.45,20634.40 6599.07,20633.56 6599.43,20632.90"/>
    </edge>
    <edge id=":1913922187_8" function="internal">
        <lane id=":1913922187_8_0" index="0" speed="25.00" length="1.10" shape="6599.68,20625.36 6600.76,20625.17"/>
    </edge>
    <edge id=":1913922187_9" function="internal">
        <lane id=":1913922187_9_0" index="0" speed="27.78" length="1.65" shape="6599.43,20632.90 6599.51,20632.75 6600.78,20631.98"/>
    </edge>
    <edge id=":1913922187_4" function="internal">
        <lane id=":1913922187_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.37" shape="6597.41,20625.44 6598.41,20625.41 6599.09,20625.38 6599.77,20625.31 6600.76,20625.17"/>
    </edge>
    <edge id=":1913922187_5" function="internal">
        <lane id=":1913922187_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.71" shape="6597.41,20625.44 6600.92,20628.68"/>
        <lane id=":1913922187_5_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.71" shape="6597.46,20628.74 6600.78,20631.98"/>
    </edge>
    <edge id=":1913922187_7" function="internal">
        <lane id=":1913922187_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="6597.46,20628.74 6598.71,20629.54 6599.14,20630.36 6598.80,20631.06"/>
    </edge>
    <edge id=":1913922187_10" function="internal">
        <lane id=":1913922187_10_0" index="0" speed="27.78" length="1.63" shape="6598.80,20631.06 6598.74,20631.19 6597.52,20632.03"/>
    </edge>
    <edge id=":202177572_0" function="internal">
        <lane id=":202177572_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="6.32" shape="7832.45,19934.85 7831.16,19936.22 7830.27,19937.14 7829.44,19938.12 7828.31,19939.61"/>
    </edge>
    <edge id=":202177572_1" function="internal">
        <lane id=":202177572_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4.57" shape="7832.45,19934.85 7827.70,19934.79"/>
        <lane id=":202177572_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4.57" shape="7830.03,19932.61 7825.40,19932.42"/>
        <lane id=":202177572_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4.57" shape="7827.60,19930.38 7823.10,19930.06"/>
        <lane id=":202177572_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4.57" shape="7825.17,19928.14 7820.79,19927.70"/>
    </edge>
    <edge id=":202177579_0" function="internal">
        <lane id=":202177579_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="15.44" shape="7610.38,20341.76 7611.71,20338.19 7612.78,20334.44 7613.74,20330.65 7614.69,20326.95"/>
    </edge>
    <edge id=":202177579_1" function="internal">
        <lane id=":202177579_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="15.44" shape="7610.38,20341.76 7612.05,20338.33 7613.98,20334.94 7616.00,20331.60 7617.97,20328.32"/>
    </edge>
    <edge id=":202185444_0" function="internal">
        <lane id=":202185444_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="29.03" shape="7431.04,20241.72 7426.88,20243.67 7421.17,20246.31 7414.10,20250.06 7405.87,20255.37"/>
        <lane id=":202185444_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="29.03" shape="7431.04,20241.72 7426.62,20243.23 7420.30,20244.90 7412.58,20247.72 7403.95,20252.68"/>
    </edge>
    <edge id=":202185444_2" function="internal">
        <lane id=":202185444_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="28.65" shape="7429.26,20238.84 7405.87,20255.37"/>
        <lane id=":202185444_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="28.65" shape="7427.35,20236.15 7403.95,20252.68"/>
        <lane id=":202185444_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="28.65" shape="7425.44,20233.46 7402.04,20249.99"/>
        <lane id=":202185444_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="28.65" shape="7423.53,20230.77 7400.12,20247.31"/>
    </edge>
    <edge id=":202186118_0" function="internal">
        <lane id=":202186118_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="16.41" shape="6579.50,20805.02 6583.58,20801.68 6586.31,20798.66 6588.40,20795.82 6590.60,20793.03"/>
    </edge>
    <edge id=":202186118_1" function="internal">
        <lane id=":202186118_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.36" shape="6579.50,20805.02 6592.95,20795.66"/>
        <lane id=":202186118_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.36" shape="6581.42,20807.71 6594.85,20798.36"/>
        <lane id=":202186118_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.36" shape="6583.33,20810.40 6596.75,20801.06"/>
        <lane id=":202186118_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.36" shape="6585.24,20813.09 6598.65,20803.76"/>
    </edge>
    <edge id=":202186124_0" function="internal">
        <lane id=":202186124_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.80" shape="6695.49,20657.87 6691.84,20656.24 6689.26,20655.30 6686.61,20654.57 6682.73,20653.56"/>
        <lane id=":202186124_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="13.80" shape="6696.89,20654.88 6693.08,20653.18 6690.39,20652.19 6687.63,20651.42 6683.58,20650.37"/>
    </edge>
    <edge id=":202186124_2" function="internal">
        <lane id=":202186124_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="12.37" shape="6696.89,20654.88 6695.00,20653.31 6694.53,20651.02 6695.48,20648.01 6697.87,20644.30"/>
    </edge>
    <edge id=":202186124_3" function="internal">
        <lane id=":202186124_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="6696.89,20654.88 6696.12,20653.61 6696.09,20652.69 6696.82,20652.12 6698.29,20651.89"/>
    </edge>
    <edge id=":202186124_4" function="internal">
        <lane id=":202186124_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="13.01" shape="6685.28,20644.00 6690.06,20645.08 6693.75,20645.49 6696.35,20645.23 6697.87,20644.30"/>
    </edge>
    <edge id=":202186124_5" function="internal">
        <lane id=":202186124_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="14.97" shape="6685.28,20644.00 6689.66,20645.14 6692.66,20645.98 6695.56,20647.05 6699.69,20648.91"/>
        <lane id=":202186124_5_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="14.97" shape="6684.43,20647.18 6688.64,20648.28 6691.52,20649.08 6694.32,20650.11 6698.29,20651.89"/>
    </edge>
    <edge id=":202186124_7" function="internal">
        <lane id=":202186124_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="6684.43,20647.18 6685.41,20648.30 6685.60,20649.20 6684.99,20649.89 6683.58,20650.37"/>
    </edge>
    <edge id=":202186124_8" function="internal">
        <lane id=":202186124_8_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="5.47" shape="6684.24,20657.63 6684.94,20656.22 6684.92,20655.06 6684.18,20654.18 6682.73,20653.56"/>
    </edge>
    <edge id=":202186124_9" function="internal">
        <lane id=":202186124_9_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="18.71" shape="6686.96,20659.50 6697.87,20644.30"/>
    </edge>
    <edge id=":202186124_10" function="internal">
        <lane id=":202186124_10_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="13.03" shape="6689.69,20661.36 6692.84,20656.93 6695.33,20653.88 6697.14,20652.20 6698.29,20651.89"/>
    </edge>
    <edge id=":202186134_0" function="internal">
        <lane id=":202186134_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="19.85" shape="7088.11,20438.47 7091.64,20437.07 7095.56,20435.60 7100.11,20433.48 7105.51,20430.11"/>
        <lane id=":202186134_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="19.85" shape="7088.11,20438.47 7091.89,20437.52 7096.39,20437.03 7101.58,20435.85 7107.42,20432.80"/>
    </edge>
    <edge id=":202186134_2" function="internal">
        <lane id=":202186134_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.32" shape="7089.86,20441.47 7105.51,20430.11"/>
        <lane id=":202186134_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.32" shape="7091.78,20444.15 7107.42,20432.80"/>
        <lane id=":202186134_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.32" shape="7093.70,20446.83 7109.33,20435.49"/>
        <lane id=":202186134_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="19.32" shape="7095.62,20449.52 7111.24,20438.19"/>
    </edge>
    <edge id=":202192528_0" function="internal">
        <lane id=":202192528_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="17.51" shape="6628.01,20810.67 6624.62,20811.85 6621.14,20812.95 6617.24,20814.61 6612.57,20817.46"/>
        <lane id=":202192528_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="17.51" shape="6628.01,20810.67 6624.37,20811.39 6620.33,20811.50 6615.79,20812.22 6610.66,20814.77"/>
    </edge>
    <edge id=":202192528_2" function="internal">
        <lane id=":202192528_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.90" shape="6626.31,20807.59 6612.57,20817.46"/>
        <lane id=":202192528_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.90" shape="6624.39,20804.91 6610.66,20814.77"/>
        <lane id=":202192528_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.90" shape="6622.47,20802.22 6608.75,20812.07"/>
        <lane id=":202192528_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="16.90" shape="6620.56,20799.53 6606.84,20809.38"/>
    </edge>
    <edge id=":202192538_0" function="internal">
        <lane id=":202192538_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="6.47" shape="6808.18,20732.27 6806.66,20731.14 6805.20,20730.65 6803.77,20730.81 6802.39,20731.63"/>
    </edge>
    <edge id=":202192538_1" function="internal">
        <lane id=":202192538_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.86" shape="6808.18,20732.27 6806.51,20730.70 6805.34,20729.66 6804.13,20728.67 6802.33,20727.25"/>
        <lane id=":202192538_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.86" shape="6810.45,20729.88 6808.72,20728.25 6807.50,20727.17 6806.24,20726.14 6804.38,20724.66"/>
    </edge>
    <edge id=":202192538_3" function="internal">
        <lane id=":202192538_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="6810.45,20729.88 6810.12,20728.43 6810.39,20727.55 6811.26,20727.23 6812.72,20727.49"/>
    </edge>
    <edge id=":202192538_4" function="internal">
        <lane id=":202192538_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="5.11" shape="6815.07,20720.71 6814.16,20721.79 6813.84,20722.88 6814.12,20723.98 6815.00,20725.09"/>
    </edge>
    <edge id=":202192538_5" function="internal">
        <lane id=":202192538_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.73" shape="6815.07,20720.71 6802.39,20731.63"/>
    </edge>
    <edge id=":202192538_6" function="internal">
        <lane id=":202192538_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="12.19" shape="6815.07,20720.71 6811.63,20723.41 6808.70,20724.97 6806.28,20725.39 6804.38,20724.66"/>
    </edge>
    <edge id=":202192538_7" function="internal">
        <lane id=":202192538_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.46" shape="6808.47,20719.49 6810.48,20721.07 6811.83,20722.18 6813.14,20723.34 6815.00,20725.09"/>
        <lane id=":202192538_7_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.46" shape="6806.43,20722.07 6808.36,20723.60 6809.67,20724.67 6810.93,20725.80 6812.72,20727.49"/>
    </edge>
    <edge id=":202192538_9" function="internal">
        <lane id=":202192538_9_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="11.81" shape="6806.43,20722.07 6807.59,20723.79 6807.31,20725.96 6805.58,20728.57 6802.39,20731.63"/>
    </edge>
    <edge id=":202192538_10" function="internal">
        <lane id=":202192538_10_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="6806.43,20722.07 6806.89,20723.49 6806.70,20724.39 6805.86,20724.78 6804.38,20724.66"/>
    </edge>
    <edge id=":202192541_0" function="internal">
        <lane id=":202192541_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="22.80" shape="6952.70,20578.49 6946.69,20583.20 6942.24,20587.40 6938.83,20591.00 6935.99,20593.93"/>
    </edge>
    <edge id=":202192541_1" function="internal">
        <lane id=":202192541_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.75" shape="6952.70,20578.49 6933.84,20591.28"/>
        <lane id=":202192541_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.75" shape="6950.79,20575.80 6931.95,20588.58"/>
        <lane id=":202192541_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.75" shape="6948.87,20573.11 6930.06,20585.87"/>
        <lane id=":202192541_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="22.75" shape="6946.95,20570.43 6928.16,20583.17"/>
    </edge>
    <edge id=":202226927_0" function="internal">
        <lane id=":202226927_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.45" shape="10221.56,17165.03 10221.37,17155.58"/>
    </edge>
    <edge id=":202226927_1" function="internal">
        <lane id=":202226927_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="11.23" shape="10224.82,17164.51 10225.16,17162.85 10226.74,17161.33 10229.55,17159.97 10233.59,17158.76"/>
    </edge>
    <edge id=":202226927_2" function="internal">
        <lane id=":202226927_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="10224.82,17164.51 10225.44,17163.16 10226.19,17162.63 10227.07,17162.91 10228.08,17164.00"/>
    </edge>
    <edge id=":202226927_3" function="internal">
        <lane id=":202226927_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="6.91" shape="10229.95,17155.77 10229.42,17157.59 10229.85,17158.70 10231.24,17159.09 10233.59,17158.76"/>
    </edge>
    <edge id=":202226927_4" function="internal">
        <lane id=":202226927_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.09" shape="10229.95,17155.77 10229.39,17157.93 10229.80,17159.51 10230.63,17161.15 10231.34,17163.49"/>
        <lane id=":202226927_4_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.09" shape="10226.95,17154.38 10226.17,17157.07 10226.47,17159.05 10227.30,17161.10 10228.08,17164.00"/>
    </edge>
    <edge id=":202226927_6" function="internal">
        <lane id=":202226927_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.78" shape="10226.95,17154.38 10225.95,17155.88 10224.68,17156.58 10223.16,17156.48 10221.37,17155.58"/>
    </edge>
    <edge id=":202226927_7" function="internal">
        <lane id=":202226927_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="7.02" shape="10217.91,17162.60 10220.19,17161.79 10221.22,17160.81 10220.99,17159.65 10219.52,17158.30"/>
    </edge>
    <edge id=":202226927_8" function="internal">
        <lane id=":202226927_8_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.15" shape="10217.91,17162.60 10233.59,17158.76"/>
    </edge>
    <edge id=":202226927_9" function="internal">
        <lane id=":202226927_9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="11.24" shape="10217.91,17162.60 10222.14,17161.80 10225.24,17161.77 10227.22,17162.51 10228.08,17164.00"/>
    </edge>
    <edge id=":202229773_0" function="internal">
        <lane id=":202229773_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.06" shape="10257.87,17364.15 10257.44,17362.82 10256.69,17361.97 10255.62,17361.60 10254.23,17361.71"/>
    </edge>
    <edge id=":202229773_1" function="internal">
        <lane id=":202229773_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.93" shape="10257.87,17364.15 10256.71,17357.32"/>
        <lane id=":202229773_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.93" shape="10261.12,17363.59 10259.96,17356.76"/>
    </edge>
    <edge id=":202229773_3" function="internal">
        <lane id=":202229773_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="10261.12,17363.59 10261.73,17362.23 10262.47,17361.68 10263.36,17361.95 10264.38,17363.03"/>
    </edge>
    <edge id=":202229773_4" function="internal">
        <lane id=":202229773_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="5.67" shape="10270.12,17358.09 10268.79,17358.63 10267.94,17359.55 10267.55,17360.83 10267.63,17362.47"/>
    </edge>
    <edge id=":202229773_5" function="internal">
        <lane id=":202229773_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.29" shape="10270.12,17358.09 10254.23,17361.71"/>
    </edge>
    <edge id=":202229773_6" function="internal">
        <lane id=":202229773_6_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="11.13" shape="10270.12,17358.09 10265.90,17358.83 10262.80,17358.86 10260.82,17358.17 10259.96,17356.76"/>
    </edge>
    <edge id=":202229773_7" function="internal">
        <lane id=":202229773_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.92" shape="10266.47,17355.66 10267.63,17362.47"/>
        <lane id=":202229773_7_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.92" shape="10263.21,17356.21 10264.38,17363.03"/>
    </edge>
    <edge id=":202229773_9" function="internal">
        <lane id=":202229773_9_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="11.27" shape="10263.21,17356.21 10262.87,17357.81 10261.25,17359.26 10258.37,17360.56 10254.23,17361.71"/>
    </edge>
    <edge id=":202229773_10" function="internal">
        <lane id=":202229773_10_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="10263.21,17356.21 10262.61,17357.57 10261.86,17358.11 10260.98,17357.84 10259.96,17356.76"/>
    </edge>
    <edge id=":202236780_0" function="internal">
        <lane id=":202236780_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="48.89" shape="7669.73,20028.35 7681.73,20018.80 7692.56,20008.89 7701.04,20000.52 7705.98,19995.63"/>
    </edge>
    <edge id=":202236780_1" function="internal">
        <lane id=":202236780_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="48.86" shape="7669.73,20028.35 7708.05,19998.15"/>
        <lane id=":202236780_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="48.86" shape="7671.65,20031.04 7710.01,20000.81"/>
        <lane id=":202236780_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="48.86" shape="7673.57,20033.72 7711.97,20003.48"/>
        <lane id=":202236780_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="48.86" shape="7675.49,20036.40 7713.93,20006.14"/>
    </edge>
    <edge id=":202258994_0" function="internal">
        <lane id=":202258994_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="6535.94,20633.03 6534.69,20632.22 6534.26,20631.41 6534.66,20630.58 6535.88,20629.73"/>
    </edge>
    <edge id=":202300823_0" function="internal">
        <lane id=":202300823_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="9.75" shape="10196.87,17033.78 10206.56,17032.63"/>
    </edge>
    <edge id=":202300823_1" function="internal">
        <lane id=":202300823_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="3.19" shape="10200.45,17035.02 10203.62,17034.64"/>
    </edge>
    <edge id=":202376276_0" function="internal">
        <lane id=":202376276_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.28" shape="7554.16,20470.73 7554.28,20470.47"/>
    </edge>
    <edge id=":202408520_0" function="internal">
        <lane id=":202408520_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="7640.32,20016.59 7640.28,20016.29"/>
    </edge>
    <edge id=":202408525_0" function="internal">
        <lane id=":202408525_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="0.30" shape="7650.01,20105.99 7649.97,20105.69"/>
    </edge>
    <edge id=":202476620_0" function="internal">
        <lane id=":202476620_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10938.69,16488.27 10938.90,16488.04"/>
        <lane id=":202476620_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10941.14,16490.48 10941.34,16490.26"/>
        <lane id=":202476620_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10943.58,16492.70 10943.78,16492.48"/>
        <lane id=":202476620_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10946.03,16494.91 10946.23,16494.70"/>
    </edge>
    <edge id=":202476638_0" function="internal">
        <lane id=":202476638_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="38.88" shape="9945.18,17576.87 9953.97,17566.56 9960.75,17557.55 9965.64,17550.48 9968.75,17545.99"/>
    </edge>
    <edge id=":202476638_1" function="internal">
        <lane id=":202476638_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="38.86" shape="9945.18,17576.87 9971.31,17548.12"/>
        <lane id=":202476638_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="38.86" shape="9947.62,17579.10 9973.75,17550.35"/>
        <lane id=":202476638_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="38.86" shape="9950.05,17581.33 9976.19,17552.57"/>
        <lane id=":202476638_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="38.86" shape="9952.49,17583.55 9978.62,17554.80"/>
    </edge>
    <edge id=":202476666_0" function="internal">
        <lane id=":202476666_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5798.17,21359.66 5798.45,21359.46"/>
        <lane id=":202476666_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5800.10,21362.33 5800.36,21362.15"/>
        <lane id=":202476666_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5802.04,21365.00 5802.27,21364.84"/>
        <lane id=":202476666_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5803.98,21367.67 5804.18,21367.53"/>
    </edge>
    <edge id=":202476669_0" function="internal">
        <lane id=":202476669_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5743.96,21398.95 5744.17,21398.79"/>
        <lane id=":202476669_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5745.87,21401.63 5746.10,21401.47"/>
        <lane id=":202476669_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5747.79,21404.32 5748.04,21404.14"/>
        <lane id=":202476669_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5749.70,21407.01 5749.98,21406.81"/>
    </edge>
    <edge id=":202477466_0" function="internal">
        <lane id=":202477466_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5812.36,21385.43 5812.10,21385.61"/>
        <lane id=":202477466_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5810.45,21382.74 5810.20,21382.91"/>
        <lane id=":202477466_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5808.54,21380.05 5808.30,21380.22"/>
        <lane id=":202477466_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5806.63,21377.36 5806.39,21377.52"/>
    </edge>
    <edge id=":202477470_0" function="internal">
        <lane id=":202477470_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5756.69,21424.76 5756.48,21424.90"/>
        <lane id=":202477470_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5754.78,21422.06 5754.55,21422.23"/>
        <lane id=":202477470_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5752.88,21419.37 5752.63,21419.55"/>
        <lane id=":202477470_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="5750.97,21416.67 5750.70,21416.87"/>
    </edge>
    <edge id=":203433320_0" function="internal">
        <lane id=":203433320_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.47" shape="12367.49,14967.21 12366.96,14958.72"/>
        <lane id=":203433320_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.47" shape="12370.78,14966.90 12370.25,14958.48"/>
    </edge>
    <edge id=":203433320_2" function="internal">
        <lane id=":203433320_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12370.78,14966.90 12371.48,14965.59 12372.27,14965.11"/>
    </edge>
    <edge id=":203433320_8" function="internal">
        <lane id=":203433320_8_0" index="0" speed="27.78" length="2.41" shape="12372.27,14965.11 12373.13,14965.44 12374.06,14966.59"/>
    </edge>
    <edge id=":203433320_3" function="internal">
        <lane id=":203433320_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="8.29" shape="12380.71,14959.06 12379.18,14961.01 12378.04,14962.41 12377.40,14963.94 12377.35,14966.28"/>
    </edge>
    <edge id=":203433320_4" function="internal">
        <lane id=":203433320_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="11.64" shape="12380.71,14959.06 12376.52,14964.15 12373.38,14965.74 12372.25,14964.72"/>
    </edge>
    <edge id=":203433320_9" function="internal">
        <lane id=":203433320_9_0" index="0" speed="25.00" length="6.76" shape="12372.25,14964.72 12371.29,14963.86 12370.25,14958.48"/>
    </edge>
    <edge id=":203433320_5" function="internal">
        <lane id=":203433320_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.33" shape="12376.83,14958.00 12377.35,14966.28"/>
        <lane id=":203433320_5_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="8.33" shape="12373.54,14958.24 12374.06,14966.59"/>
    </edge>
    <edge id=":203433320_7" function="internal">
        <lane id=":203433320_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="12373.54,14958.24 12372.81,14959.54 12372.02,14960.01 12371.16,14959.66 12370.25,14958.48"/>
    </edge>
    <edge id=":203433325_0" function="internal">
        <lane id=":203433325_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.42" shape="12440.24,14921.64 12436.39,14921.70 12432.36,14922.88 12428.36,14924.53 12424.61,14926.04"/>
    </edge>
    <edge id=":203433325_1" function="internal">
        <lane id=":203433325_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.45" shape="12440.24,14921.64 12436.31,14921.33 12432.08,14921.59 12427.84,14922.11 12423.87,14922.58"/>
    </edge>
    <edge id=":203433363_0" function="internal">
        <lane id=":203433363_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.01" shape="12364.94,14930.79 12364.45,14924.83"/>
        <lane id=":203433363_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.01" shape="12368.23,14930.55 12367.73,14924.53"/>
    </edge>
    <edge id=":203433363_2" function="internal">
        <lane id=":203433363_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12368.23,14930.55 12368.96,14929.25 12369.76,14928.78"/>
    </edge>
    <edge id=":203433363_8" function="internal">
        <lane id=":203433363_8_0" index="0" speed="27.78" length="2.41" shape="12369.76,14928.78 12370.61,14929.14 12371.52,14930.31"/>
    </edge>
    <edge id=":203433363_3" function="internal">
        <lane id=":203433363_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="5.00" shape="12377.67,14926.73 12376.34,14927.04 12375.42,14927.70 12374.91,14928.71 12374.81,14930.07"/>
    </edge>
    <edge id=":203433363_4" function="internal">
        <lane id=":203433363_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="10.87" shape="12377.67,14926.73 12373.43,14926.92 12370.36,14926.61 12368.46,14925.82 12367.73,14924.53"/>
    </edge>
    <edge id=":203433363_5" function="internal">
        <lane id=":203433363_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.14" shape="12374.31,14923.92 12374.81,14930.07"/>
        <lane id=":203433363_5_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.14" shape="12371.02,14924.23 12371.52,14930.31"/>
    </edge>
    <edge id=":203433363_7" function="internal">
        <lane id=":203433363_7_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12371.02,14924.23 12370.31,14925.53 12369.53,14926.02"/>
    </edge>
    <edge id=":203433363_9" function="internal">
        <lane id=":203433363_9_0" index="0" speed="27.78" length="2.41" shape="12369.53,14926.02 12368.67,14925.69 12367.73,14924.53"/>
    </edge>
    <edge id=":203434361_0" function="internal">
        <lane id=":203434361_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="37.12" shape="12047.20,15459.78 12042.62,15462.42 12035.56,15466.46 12026.55,15472.11 12016.15,15479.58"/>
        <lane id=":203434361_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="37.12" shape="12047.20,15459.78 12042.33,15461.99 12034.61,15465.10 12024.93,15469.85 12014.13,15476.96"/>
    </edge>
    <edge id=":203434361_2" function="internal">
        <lane id=":203434361_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="36.83" shape="12045.29,15457.05 12016.15,15479.58"/>
        <lane id=":203434361_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="36.83" shape="12043.27,15454.44 12014.13,15476.96"/>
        <lane id=":203434361_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="36.83" shape="12041.25,15451.82 12012.11,15474.35"/>
        <lane id=":203434361_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="36.83" shape="12039.24,15449.21 12010.10,15471.74"/>
    </edge>
    <edge id=":203434370_0" function="internal">
        <lane id=":203434370_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="16.97" shape="12420.86,15357.47 12417.17,15359.15 12413.00,15360.66 12408.74,15361.85 12404.75,15362.56"/>
    </edge>
    <edge id=":203434370_1" function="internal">
        <lane id=":203434370_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="16.42" shape="12420.86,15357.47 12415.19,15359.89 12411.03,15360.53 12408.36,15359.39 12407.20,15356.48"/>
    </edge>
    <edge id=":203434370_2" function="internal">
        <lane id=":203434370_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="25.00" length="12.73" shape="12420.86,15357.47 12416.58,15359.26 12413.42,15359.63 12411.39,15358.59 12410.48,15356.12"/>
    </edge>
    <edge id=":203434370_3" function="internal">
        <lane id=":203434370_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="15.57" shape="12417.05,15355.42 12416.51,15358.00 12414.28,15360.05 12410.36,15361.57 12404.75,15362.56"/>
    </edge>
    <edge id=":203434370_4" function="internal">
        <lane id=":203434370_4_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="4.82" shape="12413.76,15355.77 12413.08,15357.09 12412.30,15357.59 12411.44,15357.27 12410.48,15356.12"/>
    </edge>
    <edge id=":203434375_0" function="internal">
        <lane id=":203434375_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="26.82" shape="12759.87,14902.95 12752.95,14908.87 12747.81,14914.20 12744.02,14918.68 12741.11,14922.04"/>
    </edge>
    <edge id=":203434375_1" function="internal">
        <lane id=":203434375_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.79" shape="12759.87,14902.95 12738.84,14919.51"/>
        <lane id=":203434375_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.79" shape="12757.86,14900.33 12736.81,14916.90"/>
        <lane id=":203434375_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.79" shape="12755.84,14897.71 12734.79,14914.30"/>
        <lane id=":203434375_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.79" shape="12753.83,14895.10 12732.76,14911.69"/>
    </edge>
    <edge id=":203437520_0" function="internal">
        <lane id=":203437520_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="10.82" shape="14609.38,12880.68 14611.25,12883.11 14612.55,12884.96 14614.10,12886.62 14616.71,12888.50"/>
    </edge>
    <edge id=":203437520_1" function="internal">
        <lane id=":203437520_1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="11.39" shape="14606.98,12883.28 14609.26,12885.34 14610.69,12887.26 14612.26,12889.20 14614.97,12891.31"/>
    </edge>
    <edge id=":203439574_0" function="internal">
        <lane id=":203439574_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="17.80" shape="17964.95,8848.05 17961.92,8850.02 17958.75,8851.96 17955.25,8854.54 17951.22,8858.42"/>
        <lane id=":203439574_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="17.80" shape="17964.95,8848.05 17961.58,8849.62 17957.65,8850.72 17953.33,8852.52 17948.79,8856.19"/>
    </edge>
    <edge id=":203439574_2" function="internal">
        <lane id=":203439574_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="17.22" shape="17962.61,8845.45 17951.22,8858.42"/>
        <lane id=":203439574_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="17.22" shape="17960.16,8843.24 17948.79,8856.19"/>
        <lane id=":203439574_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="17.22" shape="17957.71,8841.03 17946.36,8853.96"/>
        <lane id=":203439574_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="17.22" shape="17955.26,8838.82 17943.93,8851.73"/>
    </edge>
    <edge id=":203439585_0" function="internal">
        <lane id=":203439585_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="14.51" shape="18276.73,8595.69 18273.17,8596.71 18269.69,8597.65 18266.33,8598.86 18263.17,8600.65"/>
    </edge>
    <edge id=":203439585_1" function="internal">
        <lane id=":203439585_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="14.51" shape="18275.15,8592.47 18263.17,8600.65"/>
    </edge>
    <edge id=":203448121_0" function="internal">
        <lane id=":203448121_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="9.00" shape="14550.97,12781.62 14553.38,12780.45 14555.09,12779.69 14556.61,12778.69 14558.44,12776.81"/>
    </edge>
    <edge id=":203448121_1" function="internal">
        <lane id=":203448121_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="8.99" shape="14553.69,12784.41 14554.97,12782.06 14555.82,12780.43 14556.79,12778.89 14558.44,12776.81"/>
    </edge>
    <edge id=":203448150_0" function="internal">
        <lane id=":203448150_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="5.07" shape="14526.27,12825.62 14527.54,12826.21 14528.67,12826.23 14529.67,12825.70 14530.53,12824.60"/>
    </edge>
    <edge id=":203448150_1" function="internal">
        <lane id=":203448150_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="7.80" shape="14526.27,12825.62 14532.69,12830.04"/>
    </edge>
    <edge id=":203448150_2" function="internal">
        <lane id=":203448150_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="7.70" shape="14528.93,12831.97 14528.92,12829.68 14529.03,12828.09 14529.49,12826.60 14530.53,12824.60"/>
    </edge>
    <edge id=":203448150_3" function="internal">
        <lane id=":203448150_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="6.07" shape="14528.93,12831.97 14529.17,12830.12 14529.87,12829.18 14531.05,12829.16 14532.69,12830.04"/>
    </edge>
    <edge id=":203448329_0" function="internal">
        <lane id=":203448329_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="9.13" shape="14913.12,12918.62 14913.37,12921.31 14913.66,12923.14 14914.04,12924.96 14914.58,12927.62"/>
    </edge>
    <edge id=":203448329_1" function="internal">
        <lane id=":203448329_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="9.14" shape="14913.12,12918.62 14913.10,12921.27 14912.62,12923.05 14911.79,12924.78 14910.71,12927.28"/>
    </edge>
    <edge id=":203448348_0" function="internal">
        <lane id=":203448348_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="24.28" shape="14914.79,12556.05 14911.14,12563.38 14908.60,12569.47 14906.78,12574.43 14905.30,12578.36"/>
    </edge>
    <edge id=":203448348_1" function="internal">
        <lane id=":203448348_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="24.24" shape="14914.79,12556.05 14902.27,12576.89"/>
        <lane id=":203448348_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="24.24" shape="14911.89,12554.47 14899.40,12575.27"/>
        <lane id=":203448348_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="24.24" shape="14908.99,12552.90 14896.52,12573.66"/>
        <lane id=":203448348_1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="24.24" shape="14906.09,12551.33 14893.64,12572.04"/>
    </edge>
    <edge id=":203448351_0" function="internal">
        <lane id=":203448351_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="14880.84,12615.09 14880.73,12615.28"/>
        <lane id=":203448351_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="14877.96,12613.47 14877.83,12613.71"/>
        <lane id=":203448351_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="14875.08,12611.86 14874.93,12612.13"/>
        <lane id=":203448351_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="14872.20,12610.24 14872.03,12610.55"/>
    </edge>
    <edge id=":203453538_0" function="internal">
        <lane id=":203453538_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="15.90" shape="18179.70,8405.63 18178.72,8402.92 18179.59,8399.97 18182.31,8396.77 18186.90,8393.33"/>
    </edge>
    <edge id=":203453538_1" function="internal">
        <lane id=":203453538_1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="4.82" shape="18182.35,8403.67 18182.28,8402.18 18182.70,8401.36 18183.61,8401.20 18185.01,8401.71"/>
    </edge>
    <edge id=":203453538_2" function="internal">
        <lane id=":203453538_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.15" shape="18175.39,8405.88 18177.64,8402.47 18180.50,8399.00 18183.68,8395.83 18186.90,8393.33"/>
    </edge>
    <edge id=":203453538_3" function="internal">
        <lane id=":203453538_3_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="16.81" shape="18175.39,8405.88 18178.91,8400.69 18182.13,8397.94 18185.04,8397.62 18187.66,8399.75"/>
    </edge>
    <edge id=":203453538_4" function="internal">
        <lane id=":203453538_4_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="13.03" shape="18175.39,8405.88 18178.07,8401.99 18180.57,8399.99 18182.88,8399.90 18185.01,8401.71"/>
    </edge>
    <edge id=":203464511_0" function="internal">
        <lane id=":203464511_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="31.99" shape="14428.56,13323.85 14424.98,13327.12 14419.80,13331.77 14413.44,13338.09 14406.34,13346.35"/>
        <lane id=":203464511_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="31.99" shape="14428.56,13323.85 14424.60,13326.77 14418.57,13330.67 14411.33,13336.28 14403.75,13344.30"/>
    </edge>
    <edge id=":203464511_2" function="internal">
        <lane id=":203464511_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="31.69" shape="14426.09,13321.58 14406.34,13346.35"/>
        <lane id=":203464511_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="31.69" shape="14423.50,13319.53 14403.75,13344.30"/>
        <lane id=":203464511_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="31.69" shape="14420.91,13317.48 14401.15,13342.26"/>
        <lane id=":203464511_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="31.69" shape="14418.33,13315.43 14398.56,13340.22"/>
    </edge>
    <edge id=":203464602_0" function="internal">
        <lane id=":203464602_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="5.07" shape="14875.63,13021.36 14875.32,13022.73 14875.51,13023.87 14876.21,13024.78 14877.39,13025.45"/>
    </edge>
    <edge id=":203464602_1" function="internal">
        <lane id=":203464602_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="9.69" shape="14875.63,13021.36 14874.62,13024.05 14873.87,13025.87 14873.03,13027.65 14871.74,13030.22"/>
    </edge>
    <edge id=":203464602_2" function="internal">
        <lane id=":203464602_2_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="6.37" shape="14871.56,13023.06 14877.39,13025.45"/>
        <lane id=":203464602_2_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="6.37" shape="14870.25,13026.09 14876.21,13028.53"/>
    </edge>
    <edge id=":203464602_4" function="internal">
        <lane id=":203464602_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.08" shape="14870.25,13026.09 14871.45,13026.83 14872.09,13027.76 14872.19,13028.89 14871.74,13030.22"/>
    </edge>
    <edge id=":203491129_0" function="internal">
        <lane id=":203491129_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.27" shape="14645.74,12906.57 14645.94,12906.69"/>
        <lane id=":203491129_0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.27" shape="14643.99,12909.37 14644.26,12909.53"/>
    </edge>
    <edge id=":203491134_0" function="internal">
        <lane id=":203491134_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.27" shape="14721.69,12951.37 14721.89,12951.48"/>
        <lane id=":203491134_0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.27" shape="14720.02,12954.21 14720.29,12954.37"/>
    </edge>
    <edge id=":203502847_0" function="internal">
        <lane id=":203502847_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.34" shape="12383.54,15137.35 12383.51,15136.99"/>
        <lane id=":203502847_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.34" shape="12386.83,15136.99 12386.79,15136.68"/>
    </edge>
    <edge id=":203502847_2" function="internal">
        <lane id=":203502847_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12386.83,15136.99 12387.51,15135.67 12388.29,15135.17"/>
    </edge>
    <edge id=":203502847_6" function="internal">
        <lane id=":203502847_6_0" index="0" speed="27.78" length="2.41" shape="12388.29,15135.17 12389.15,15135.50 12390.11,15136.64"/>
    </edge>
    <edge id=":203502847_3" function="internal">
        <lane id=":203502847_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.24" shape="12393.36,15136.06 12393.39,15136.28"/>
        <lane id=":203502847_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.24" shape="12390.08,15136.37 12390.11,15136.64"/>
    </edge>
    <edge id=":203502847_5" function="internal">
        <lane id=":203502847_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="12390.08,15136.37 12389.37,15137.68 12388.59,15138.17"/>
    </edge>
    <edge id=":203502847_7" function="internal">
        <lane id=":203502847_7_0" index="0" speed="27.78" length="2.41" shape="12388.59,15138.17 12387.73,15137.83 12386.79,15136.68"/>
    </edge>
    <edge id=":203505444_0" function="internal">
        <lane id=":203505444_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="5.21" shape="18303.45,8573.79 18302.53,8572.70 18301.52,8572.31 18300.44,8572.64 18299.27,8573.67"/>
    </edge>
    <edge id=":203505444_1" function="internal">
        <lane id=":203505444_1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="8.65" shape="18303.45,8573.79 18302.09,8571.56 18301.14,8570.05 18300.11,8568.58 18298.57,8566.47"/>
        <lane id=":203505444_1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="8.65" shape="18305.96,8571.57 18304.64,8569.41 18303.71,8567.96 18302.72,8566.54 18301.22,8564.51"/>
    </edge>
    <edge id=":203505444_3" function="internal">
        <lane id=":203505444_3_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="5.94" shape="18305.96,8571.57 18305.71,8569.75 18306.13,8568.69 18307.23,8568.40 18309.00,8568.86"/>
    </edge>
    <edge id=":203505444_4" function="internal">
        <lane id=":203505444_4_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="6.52" shape="18310.90,8560.86 18310.04,8562.16 18309.85,8563.57 18310.33,8565.07 18311.47,8566.67"/>
    </edge>
    <edge id=":203505444_5" function="internal">
        <lane id=":203505444_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.31" shape="18310.90,8560.86 18299.27,8573.67"/>
    </edge>
    <edge id=":203505444_6" function="internal">
        <lane id=":203505444_6_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="25.00" length="11.67" shape="18310.90,8560.86 18307.69,8563.84 18305.01,8565.44 18302.85,8565.66 18301.22,8564.51"/>
    </edge>
    <edge id=":203505444_7" function="internal">
        <lane id=":203505444_7_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="7.99" shape="18306.53,8560.59 18307.92,8562.46 18308.89,8563.72 18309.92,8564.93 18311.47,8566.67"/>
        <lane id=":203505444_7_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="7.99" shape="18303.88,8562.55 18305.32,8564.49 18306.33,8565.80 18307.40,8567.06 18309.00,8568.86"/>
    </edge>
    <edge id=":203505444_9" function="internal">
        <lane id=":203505444_9_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="12.73" shape="18303.88,8562.55 18304.46,8564.43 18303.89,8566.91 18302.16,8569.99 18299.27,8573.67"/>
    </edge>
    <edge id=":203505444_10" function="internal">
        <lane id=":203505444_10_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="4.82" shape="18303.88,8562.55 18303.95,8564.04 18303.53,8564.86 18302.62,8565.02 18301.22,8564.51"/>
    </edge>
    <edge id=":203505448_0" function="internal">
        <lane id=":203505448_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="10.24" shape="18327.27,8614.88 18325.31,8612.55 18323.80,8611.09 18322.20,8609.74 18319.95,8607.76"/>
    </edge>
    <edge id=":203505448_1" function="internal">
        <lane id=":203505448_1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="10.29" shape="18327.27,8614.88 18325.58,8612.31 18324.81,8610.32 18324.12,8608.26 18322.72,8605.49"/>
        <lane id=":203505448_1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="10.29" shape="18329.86,8612.85 18328.25,8610.37 18327.52,8608.44 18326.88,8606.45 18325.54,8603.78"/>
    </edge>
    <edge id=":203574939_0" function="internal">
        <lane id=":203574939_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15136.42,12148.77 15136.29,12149.01"/>
        <lane id=":203574939_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15133.54,12147.17 15133.40,12147.42"/>
        <lane id=":203574939_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15130.65,12145.57 15130.50,12145.84"/>
        <lane id=":203574939_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15127.76,12143.97 15127.61,12144.25"/>
    </edge>
    <edge id=":203575298_0" function="internal">
        <lane id=":203575298_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10982.94,16485.92 10982.74,16486.14"/>
        <lane id=":203575298_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10980.50,16483.69 10980.30,16483.91"/>
        <lane id=":203575298_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10978.06,16481.47 10977.86,16481.69"/>
        <lane id=":203575298_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="10975.63,16479.24 10975.42,16479.46"/>
    </edge>
    <edge id=":203575576_0" function="internal">
        <lane id=":203575576_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18229.11,8550.65 18228.90,8550.87"/>
        <lane id=":203575576_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18226.66,8548.43 18226.46,8548.65"/>
        <lane id=":203575576_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18224.22,8546.21 18224.02,8546.43"/>
        <lane id=":203575576_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18221.78,8543.99 18221.58,8544.21"/>
    </edge>
    <edge id=":203575669_0" function="internal">
        <lane id=":203575669_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15171.13,12086.21 15170.99,12086.46"/>
        <lane id=":203575669_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15168.24,12084.60 15168.10,12084.86"/>
        <lane id=":203575669_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15165.36,12083.00 15165.21,12083.26"/>
        <lane id=":203575669_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15162.48,12081.39 15162.33,12081.66"/>
    </edge>
    <edge id=":306535019_0" function="internal">
        <lane id=":306535019_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6734.14,20696.34 6734.34,20696.19"/>
        <lane id=":306535019_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6736.04,20699.04 6736.27,20698.87"/>
        <lane id=":306535019_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6737.94,20701.73 6738.19,20701.55"/>
        <lane id=":306535019_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6739.84,20704.43 6740.12,20704.23"/>
    </edge>
    <edge id=":306535020_0" function="internal">
        <lane id=":306535020_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6776.06,20666.22 6776.31,20666.04"/>
        <lane id=":306535020_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6777.99,20668.90 6778.23,20668.72"/>
        <lane id=":306535020_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6779.91,20671.58 6780.15,20671.40"/>
        <lane id=":306535020_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6781.84,20674.26 6782.07,20674.09"/>
    </edge>
    <edge id=":306535021_0" function="internal">
        <lane id=":306535021_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6798.13,20686.15 6797.85,20686.35"/>
        <lane id=":306535021_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6796.24,20683.45 6795.98,20683.62"/>
        <lane id=":306535021_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6794.35,20680.74 6794.12,20680.90"/>
        <lane id=":306535021_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="6792.46,20678.04 6792.25,20678.18"/>
    </edge>
    <edge id=":306535022_0" function="internal">
        <lane id=":306535022_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6756.61,20714.61 6756.45,20714.72"/>
        <lane id=":306535022_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6754.74,20711.89 6754.53,20712.04"/>
        <lane id=":306535022_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6752.87,20709.17 6752.62,20709.35"/>
        <lane id=":306535022_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="6751.01,20706.45 6750.70,20706.66"/>
    </edge>
    <edge id=":306535322_0" function="internal">
        <lane id=":306535322_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="22.01" shape="7640.03,20312.91 7630.00,20332.49"/>
    </edge>
    <edge id=":306535322_1" function="internal">
        <lane id=":306535322_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="22.00" shape="7636.85,20311.59 7635.43,20316.23 7633.63,20322.12 7631.73,20327.98 7630.00,20332.49"/>
    </edge>
    <edge id=":502879831_0" function="internal">
        <lane id=":502879831_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="18188.69,8496.81 18188.92,8496.55"/>
        <lane id=":502879831_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="18191.14,8499.01 18191.35,8498.78"/>
        <lane id=":502879831_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="18193.60,8501.21 18193.78,8501.01"/>
        <lane id=":502879831_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.29" shape="18196.06,8503.41 18196.22,8503.24"/>
    </edge>
    <edge id=":502879835_0" function="internal">
        <lane id=":502879835_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18237.30,8443.82 18237.49,8443.61"/>
        <lane id=":502879835_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18239.73,8446.05 18239.93,8445.84"/>
        <lane id=":502879835_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18242.16,8448.29 18242.37,8448.06"/>
        <lane id=":502879835_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="18244.60,8450.52 18244.81,8450.29"/>
    </edge>
    <edge id=":502881639_0" function="internal">
        <lane id=":502881639_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15150.06,12061.22 15150.21,12060.94"/>
        <lane id=":502881639_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15152.95,12062.81 15153.10,12062.54"/>
        <lane id=":502881639_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15155.84,12064.40 15155.99,12064.14"/>
        <lane id=":502881639_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15158.74,12065.98 15158.87,12065.74"/>
    </edge>
    <edge id=":502881723_0" function="internal">
        <lane id=":502881723_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15114.85,12125.33 15115.00,12125.05"/>
        <lane id=":502881723_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15117.75,12126.90 15117.90,12126.63"/>
        <lane id=":502881723_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15120.65,12128.48 15120.79,12128.22"/>
        <lane id=":502881723_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="0.30" shape="15123.55,12130.05 15123.68,12129.81"/>
    </edge>
    <edge id=":503511124_0" function="internal">
        <lane id=":503511124_0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.23" shape="18358.84,8619.41 18359.03,8619.63"/>
        <lane id=":503511124_0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="0.23" shape="18356.39,8621.62 18356.50,8621.74"/>
    </edge>
    <edge id=":503511149_0" function="internal">
        <lane id=":503511149_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="26.58" shape="18453.63,8199.97 18457.00,8197.17 18461.45,8193.55 18466.84,8188.74 18473.08,8182.36"/>
        <lane id=":503511149_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.75" length="26.58" shape="18453.63,8199.97 18457.36,8197.55 18462.60,8194.74 18468.83,8190.69 18475.52,8184.57"/>
    </edge>
    <edge id=":503511149_2" function="internal">
        <lane id=":503511149_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.22" shape="18456.02,8202.34 18473.08,8182.36"/>
        <lane id=":503511149_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.22" shape="18458.48,8204.53 18475.52,8184.57"/>
        <lane id=":503511149_2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.22" shape="18460.95,8206.73 18477.97,8186.79"/>
        <lane id=":503511149_2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="26.22" shape="18463.42,8208.92 18480.41,8189.01"/>
    </edge>
    <edge id=":518264526_0" function="internal">
        <lane id=":518264526_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.15" shape="10250.60,17321.35 10250.58,17321.26"/>
        <lane id=":518264526_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.15" shape="10253.85,17320.80 10253.82,17320.61"/>
    </edge>
    <edge id=":518264526_2" function="internal">
        <lane id=":518264526_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="10253.85,17320.80 10254.46,17319.44 10255.20,17318.90"/>
    </edge>
    <edge id=":518264526_6" function="internal">
        <lane id=":518264526_6_0" index="0" speed="27.78" length="2.41" shape="10255.20,17318.90 10256.09,17319.16 10257.11,17320.25"/>
    </edge>
    <edge id=":518264526_3" function="internal">
        <lane id=":518264526_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.35" shape="10260.29,17319.29 10260.36,17319.69"/>
        <lane id=":518264526_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.35" shape="10257.05,17319.95 10257.11,17320.25"/>
    </edge>
    <edge id=":518264526_5" function="internal">
        <lane id=":518264526_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="10257.05,17319.95 10256.49,17321.33 10255.76,17321.90"/>
    </edge>
    <edge id=":518264526_7" function="internal">
        <lane id=":518264526_7_0" index="0" speed="27.78" length="2.41" shape="10255.76,17321.90 10254.87,17321.66 10253.82,17320.61"/>
    </edge>
    <edge id=":5550966522_0" function="internal">
        <lane id=":5550966522_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.96" shape="6641.13,20726.61 6640.07,20722.27"/>
        <lane id=":5550966522_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.96" shape="6641.13,20726.61 6642.79,20724.13"/>
        <lane id=":5550966522_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.96" shape="6641.13,20726.61 6645.52,20725.99"/>
    </edge>
    <edge id=":6403575874_0" function="internal">
        <lane id=":6403575874_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="6.33" shape="10223.94,17115.73 10224.61,17117.33 10225.64,17118.08 10226.94,17118.71 10228.40,17119.91"/>
    </edge>
    <edge id=":6403575874_1" function="internal">
        <lane id=":6403575874_1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.82" shape="10223.94,17115.73 10225.30,17122.41"/>
        <lane id=":6403575874_1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="6.82" shape="10220.71,17116.39 10222.06,17123.07"/>
    </edge>
    <edge id=":7134819699_0" function="internal">
        <lane id=":7134819699_0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="6793.19,20720.02 6792.96,20719.83"/>
        <lane id=":7134819699_0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="6795.23,20717.43 6795.00,20717.24"/>
    </edge>
    <edge id=":7134819699_2" function="internal">
        <lane id=":7134819699_2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="6795.23,20717.43 6794.78,20716.01 6794.96,20715.11"/>
    </edge>
    <edge id=":7134819699_6" function="internal">
        <lane id=":7134819699_6_0" index="0" speed="27.78" length="2.41" shape="6794.96,20715.11 6795.80,20714.72 6797.28,20714.84"/>
    </edge>
    <edge id=":7134819699_3" function="internal">
        <lane id=":7134819699_3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="6799.09,20712.06 6799.33,20712.25"/>
        <lane id=":7134819699_3_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="0.30" shape="6797.04,20714.65 6797.28,20714.84"/>
    </edge>
    <edge id=":7134819699_5" function="internal">
        <lane id=":7134819699_5_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="2.41" shape="6797.04,20714.65 6797.50,20716.07 6797.32,20716.97"/>
    </edge>
    <edge id=":7134819699_7" function="internal">
        <lane id=":7134819699_7_0" index="0" speed="27.78" length="2.41" shape="6797.32,20716.97 6796.48,20717.36 6795.00,20717.24"/>
    </edge>

    <edge id="-108162433" from="518264526" to="1241355254" priority="7" type="highway.secondary">
        <lane id="-108162433_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="99.03" shape="10250.58,17321.26 10230.86,17224.22"/>
        <lane id="-108162433_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="99.03" shape="10253.82,17320.61 10234.10,17223.56"/>
    </edge>
    <edge id="-111322821" from="203505444" to="203453538" priority="11" type="highway.trunk">
        <lane id="-111322821_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="200.00" shape="18298.57,8566.47 18179.70,8405.63"/>
        <lane id="-111322821_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="200.00" shape="18301.22,8564.51 18182.35,8403.67"/>
    </edge>
    <edge id="-111475251" from="1241355254" to="202226927" priority="7" type="highway.secondary">
        <lane id="-111475251_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="59.44" shape="10230.78,17223.75 10221.56,17165.03"/>
        <lane id="-111475251_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="59.44" shape="10234.04,17223.24 10224.82,17164.51"/>
    </edge>
    <edge id="-159936721" from="1241355485" to="203502847" priority="7" type="highway.secondary">
        <lane id="-159936721_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="63.79" shape="12390.41,15200.76 12383.54,15137.35"/>
        <lane id="-159936721_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="63.79" shape="12393.69,15200.41 12386.83,15136.99"/>
    </edge>
    <edge id="-240000838#40" from="1844879453" to="1241356304" priority="7" type="highway.secondary">
        <lane id="-240000838#40_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="51.93" shape="12360.55,14846.65 12355.63,14794.96"/>
    </edge>
    <edge id="-246744934#0" from="1913883938" to="1844879453" priority="7" type="highway.secondary">
        <lane id="-246744934#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="31.10" shape="12362.49,14903.61 12359.63,14872.64"/>
        <lane id="-246744934#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="31.10" shape="12365.78,14903.30 12362.91,14872.34"/>
    </edge>
    <edge id="-246744934#1" from="203433363" to="1913883938" priority="7" type="highway.secondary">
        <lane id="-246744934#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.12" shape="12364.45,14924.83 12363.06,14909.77"/>
        <lane id="-246744934#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.12" shape="12367.73,14924.53 12366.35,14909.47"/>
    </edge>
    <edge id="-246744934#2" from="203433320" to="203433363" priority="7" type="highway.secondary">
        <lane id="-246744934#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.01" shape="12366.96,14958.72 12364.94,14930.79"/>
        <lane id="-246744934#2_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.01" shape="12370.25,14958.48 12368.23,14930.55"/>
    </edge>
    <edge id="-373354004#12" from="1913922187" to="202258994" priority="9" type="highway.primary">
        <lane id="-373354004#12_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="61.59" shape="6597.57,20635.33 6535.99,20636.33"/>
        <lane id="-373354004#12_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="61.59" shape="6597.52,20632.03 6535.94,20633.03"/>
    </edge>
    <edge id="-373354004#13" from="202186124" to="1913922187" priority="9" type="highway.primary" shape="6692.70,20651.10 6654.56,20640.92 6611.82,20634.53 6580.86,20632.02 6556.95,20631.04">
        <lane id="-373354004#13_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="84.10" shape="6682.73,20653.56 6653.55,20645.77 6611.25,20639.45 6600.51,20638.58"/>
        <lane id="-373354004#13_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="84.10" shape="6683.58,20650.37 6654.22,20642.54 6611.63,20636.17 6600.65,20635.28"/>
    </edge>
    <edge id="-437517618#9" from="1913884026" to="1913884047" priority="7" type="highway.secondary">
        <lane id="-437517618#9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.04" shape="10273.82,17402.27 10275.60,17409.08"/>
        <lane id="-437517618#9_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.04" shape="10270.62,17403.10 10272.41,17409.91"/>
    </edge>
    <edge id="-634155178#0" from="1241357374" to="202192538" priority="9" type="highway.primary">
        <lane id="-634155178#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="60.11" shape="6851.76,20773.67 6808.18,20732.27"/>
        <lane id="-634155178#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="60.11" shape="6854.03,20771.28 6810.45,20729.88"/>
    </edge>
    <edge id="-634155182" from="7134819699" to="202186124" priority="9" type="highway.primary" shape="6796.14,20716.04 6783.60,20706.14 6758.13,20687.09 6726.03,20666.72 6712.75,20660.49 6692.70,20651.10">
        <lane id="-634155182_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="116.30" shape="6792.96,20719.83 6780.58,20710.07 6755.32,20691.17 6723.64,20671.07 6710.65,20664.97 6695.49,20657.87"/>
        <lane id="-634155182_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="116.30" shape="6795.00,20717.24 6782.59,20707.45 6757.19,20688.45 6725.23,20668.17 6712.05,20661.98 6696.89,20654.88"/>
    </edge>
    <edge id="-635462233" from="203502847" to="203433320" priority="7" type="highway.secondary">
        <lane id="-635462233_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="170.53" shape="12383.51,15136.99 12367.49,14967.21"/>
        <lane id="-635462233_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="170.53" shape="12386.79,15136.68 12370.78,14966.90"/>
    </edge>
    <edge id="-635462236" from="203434370" to="1241355485" priority="7" type="highway.secondary">
        <lane id="-635462236_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="156.32" shape="12407.20,15356.48 12390.44,15201.06"/>
        <lane id="-635462236_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="156.32" shape="12410.48,15356.12 12393.73,15200.71"/>
    </edge>
    <edge id="-743244154#0" from="202229773" to="1913884026" priority="7" type="highway.secondary">
        <lane id="-743244154#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.58" shape="10267.63,17362.47 10273.30,17395.58"/>
        <lane id="-743244154#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.58" shape="10264.38,17363.03 10270.05,17396.13"/>
    </edge>
    <edge id="-743244154#1" from="518264526" to="202229773" priority="7" type="highway.secondary">
        <lane id="-743244154#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.48" shape="10260.36,17319.69 10266.47,17355.66"/>
        <lane id="-743244154#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.48" shape="10257.11,17320.25 10263.21,17356.21"/>
    </edge>
    <edge id="-763526298" from="202192538" to="7134819699" priority="9" type="highway.primary">
        <lane id="-763526298_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.66" shape="6802.33,20727.25 6793.19,20720.02"/>
        <lane id="-763526298_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.66" shape="6804.38,20724.66 6795.23,20717.43"/>
    </edge>
    <edge id="108161914#0" from="306535020" to="202186134" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108161914#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="385.67" shape="6776.31,20666.04 7089.86,20441.47"/>
        <lane id="108161914#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="385.67" shape="6778.23,20668.72 7091.78,20444.15"/>
        <lane id="108161914#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="385.67" shape="6780.15,20671.40 7093.70,20446.83"/>
        <lane id="108161914#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="385.67" shape="6782.07,20674.09 7095.62,20449.52"/>
    </edge>
    <edge id="108161914#1" from="202186134" to="202236780" priority="13" type="highway.motorway" spreadType="center" shape="7128.64,20419.78 7237.01,20342.93 7405.33,20223.73 7639.63,20055.99">
        <lane id="108161914#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="692.66" shape="7105.51,20430.11 7234.15,20338.89 7402.46,20219.70 7669.73,20028.35"/>
        <lane id="108161914#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="692.66" shape="7107.42,20432.80 7236.06,20341.58 7404.37,20222.39 7671.65,20031.04"/>
        <lane id="108161914#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="692.66" shape="7109.33,20435.49 7237.96,20344.28 7406.29,20225.07 7673.57,20033.72"/>
        <lane id="108161914#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="692.66" shape="7111.24,20438.19 7239.87,20346.97 7408.20,20227.76 7675.49,20036.40"/>
    </edge>
    <edge id="108161914#2" from="202236780" to="1241354682" priority="13" type="highway.motorway" spreadType="center" shape="7639.63,20055.99 7696.85,20013.86 7742.41,19976.11 7803.84,19920.95 7865.22,19860.66 7964.39,19754.56 8129.72,19572.76">
        <lane id="108161914#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="571.22" shape="7708.05,19998.15 7739.18,19972.36 7800.45,19917.34 7861.68,19857.20 7960.75,19751.20 8106.45,19590.99"/>
        <lane id="108161914#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="571.22" shape="7710.01,20000.81 7741.33,19974.86 7802.71,19919.75 7864.04,19859.51 7963.18,19753.44 8108.89,19593.21"/>
        <lane id="108161914#2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="571.22" shape="7711.97,20003.48 7743.49,19977.36 7804.97,19922.15 7866.40,19861.81 7965.60,19755.68 8111.33,19595.43"/>
        <lane id="108161914#2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="571.22" shape="7713.93,20006.14 7745.64,19979.86 7807.23,19924.56 7868.76,19864.12 7968.03,19757.92 8113.77,19597.65"/>
    </edge>
    <edge id="108161914#3" from="1241354682" to="202476638" priority="13" type="highway.motorway" spreadType="center" shape="8129.72,19572.76 8503.68,19159.42 9914.09,17618.18">
        <lane id="108161914#3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2712.81" shape="8116.15,19580.38 8500.02,19156.09 9945.18,17576.87"/>
        <lane id="108161914#3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2712.81" shape="8118.59,19582.60 8502.46,19158.31 9947.62,17579.10"/>
        <lane id="108161914#3_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2712.81" shape="8121.04,19584.81 8504.90,19160.53 9950.05,17581.33"/>
        <lane id="108161914#3_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2712.81" shape="8123.49,19587.03 8507.34,19162.75 9952.49,17583.55"/>
    </edge>
    <edge id="108161914#4" from="202476638" to="1913883940" priority="13" type="highway.motorway" spreadType="center" shape="9914.09,17618.18 10329.87,17162.48 10662.30,16798.81">
        <lane id="108161914#4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="1017.85" shape="9971.31,17548.12 10326.21,17159.14 10657.87,16796.32"/>
        <lane id="108161914#4_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="1017.85" shape="9973.75,17550.35 10328.65,17161.37 10660.19,16798.68"/>
        <lane id="108161914#4_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="1017.85" shape="9976.19,17552.57 10331.09,17163.59 10662.50,16801.04"/>
        <lane id="108161914#4_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="1017.85" shape="9978.62,17554.80 10333.53,17165.82 10664.81,16803.40"/>
    </edge>
    <edge id="108161914#5" from="1913883940" to="202476620" priority="13" type="highway.motorway" spreadType="center" shape="10662.30,16798.81 10719.98,16735.32 10883.32,16556.83 10942.46,16491.48">
        <lane id="108161914#5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="414.30" shape="10659.59,16794.43 10716.32,16731.98 10879.66,16553.50 10938.69,16488.27"/>
        <lane id="108161914#5_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="414.30" shape="10662.03,16796.65 10718.76,16734.21 10882.10,16555.72 10941.14,16490.48"/>
        <lane id="108161914#5_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="414.30" shape="10664.47,16798.87 10721.20,16736.43 10884.54,16557.94 10943.58,16492.70"/>
        <lane id="108161914#5_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="414.30" shape="10666.92,16801.09 10723.64,16738.66 10886.98,16560.16 10946.03,16494.91"/>
    </edge>
    <edge id="108161916" from="306535021" to="306535022" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108161916_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="50.00" shape="6797.85,20686.35 6756.61,20714.61"/>
        <lane id="108161916_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="50.00" shape="6795.98,20683.62 6754.74,20711.89"/>
        <lane id="108161916_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="50.00" shape="6794.12,20680.90 6752.87,20709.17"/>
        <lane id="108161916_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="50.00" shape="6792.25,20678.18 6751.01,20706.45"/>
    </edge>
    <edge id="108162000" from="202236780" to="1241354935" priority="12" type="highway.motorway_link" spreadType="center" shape="7639.63,20055.99 7725.58,19977.79 7777.79,19930.74 7796.63,19909.80 7814.34,19879.36 7821.73,19850.75 7822.46,19824.08 7819.66,19804.36 7811.17,19777.09 7791.97,19754.73 7776.13,19742.23 7760.02,19734.90 7738.94,19729.64 7718.36,19729.05 7693.35,19733.62 7665.42,19750.12 7645.81,19770.80 7634.26,19795.64 7630.00,19822.08 7631.68,19862.80 7648.33,20011.17">
        <lane id="108162000_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="705.14" shape="7705.98,19995.63 7725.58,19977.79 7777.79,19930.74 7796.63,19909.80 7814.34,19879.36 7821.73,19850.75 7822.46,19824.08 7819.66,19804.36 7811.17,19777.09 7791.97,19754.73 7776.13,19742.23 7760.02,19734.90 7738.94,19729.64 7718.36,19729.05 7693.35,19733.62 7665.42,19750.12 7645.81,19770.80 7634.26,19795.64 7630.00,19822.08 7631.68,19862.80 7648.33,20011.17"/>
    </edge>
    <edge id="108162005" from="1241355114" to="1241355386" priority="11" type="highway.trunk" spreadType="center">
        <lane id="108162005_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="79.95" shape="14703.99,12970.62 14635.18,12929.92"/>
        <lane id="108162005_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="79.95" shape="14705.67,12967.78 14636.86,12927.08"/>
    </edge>
    <edge id="108162054" from="306535019" to="306535020" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108162054_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="51.37" shape="6734.34,20696.19 6776.06,20666.22"/>
        <lane id="108162054_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="51.37" shape="6736.27,20698.87 6777.99,20668.90"/>
        <lane id="108162054_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="51.37" shape="6738.19,20701.55 6779.91,20671.58"/>
        <lane id="108162054_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="51.37" shape="6740.12,20704.23 6781.84,20674.26"/>
    </edge>
    <edge id="108162065" from="202477470" to="202195332" priority="13" type="highway.motorway" spreadType="center" shape="5753.71,21420.80 5653.97,21492.66 5594.42,21539.93 5545.86,21581.31 5499.42,21624.11 5454.02,21668.63 5390.96,21736.76 5334.51,21803.19 5236.42,21919.08 4981.15,22219.81 4848.87,22375.92 4628.81,22634.79 4445.69,22850.61 4252.97,23078.24 4208.44,23130.70 4069.53,23297.43">
        <lane id="108162065_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2527.16" shape="5756.48,21424.90 5656.96,21496.61 5597.56,21543.75 5549.14,21585.02 5502.83,21627.70 5457.57,21672.08 5394.66,21740.05 5338.29,21806.39 5240.20,21922.28 4984.93,22223.01 4852.64,22379.12 4632.58,22637.99 4449.47,22853.81 4256.75,23081.44 4212.23,23133.89 4073.33,23300.60"/>
        <lane id="108162065_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2527.16" shape="5754.55,21422.23 5654.97,21493.98 5595.47,21541.20 5546.95,21582.55 5500.56,21625.31 5455.20,21669.78 5392.19,21737.86 5335.77,21804.26 5237.68,21920.15 4982.41,22220.88 4850.13,22376.99 4630.07,22635.86 4446.95,22851.68 4254.23,23079.31 4209.70,23131.76 4070.80,23298.49"/>
        <lane id="108162065_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2527.16" shape="5752.63,21419.55 5652.97,21491.34 5593.37,21538.66 5544.77,21580.07 5498.28,21622.91 5452.84,21667.48 5389.73,21735.66 5333.25,21802.12 5235.16,21918.01 4979.89,22218.74 4847.61,22374.85 4627.55,22633.72 4444.43,22849.54 4251.71,23077.17 4207.18,23129.64 4068.26,23296.37"/>
        <lane id="108162065_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2527.16" shape="5750.70,21416.87 5650.98,21488.71 5591.28,21536.11 5542.58,21577.60 5496.01,21620.52 5450.47,21665.18 5387.26,21733.47 5330.73,21799.99 5232.64,21915.88 4977.37,22216.61 4845.10,22372.72 4625.04,22631.59 4441.91,22847.41 4249.19,23075.04 4204.65,23127.51 4065.73,23294.26"/>
    </edge>
    <edge id="108162153" from="202376276" to="202177579" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="108162153_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="140.41" shape="7554.28,20470.47 7610.38,20341.76"/>
    </edge>
    <edge id="108162173" from="202477466" to="202477470" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108162173_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.85" shape="5812.10,21385.61 5756.69,21424.76"/>
        <lane id="108162173_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.85" shape="5810.20,21382.91 5754.78,21422.06"/>
        <lane id="108162173_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.85" shape="5808.30,21380.22 5752.88,21419.37"/>
        <lane id="108162173_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="67.85" shape="5806.39,21377.52 5750.97,21416.67"/>
    </edge>
    <edge id="108162196" from="1241355233" to="306535322" priority="12" type="highway.motorway_link" spreadType="center" shape="7658.17,20099.10 7662.44,20144.49 7663.87,20180.28 7662.17,20218.91 7652.88,20265.02 7639.72,20302.58 7630.66,20331.04">
        <lane id="108162196_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="216.22" shape="7658.18,20099.24 7662.44,20144.49 7663.87,20180.28 7662.17,20218.91 7652.88,20265.02 7639.72,20302.58 7636.85,20311.59"/>
    </edge>
    <edge id="108162204" from="1241355409" to="1241355834" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="108162204_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="62.44" shape="7567.45,20469.89 7540.79,20526.36"/>
    </edge>
    <edge id="108162272" from="203491129" to="203491134" priority="11" type="highway.trunk" spreadType="center">
        <lane id="108162272_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="87.95" shape="14645.94,12906.69 14721.69,12951.37"/>
        <lane id="108162272_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="87.95" shape="14644.26,12909.53 14720.02,12954.21"/>
    </edge>
    <edge id="108162275" from="1241357499" to="202376276" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="108162275_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="66.29" shape="7526.37,20530.91 7554.16,20470.73"/>
    </edge>
    <edge id="108162277#2" from="203448111" to="203448150" priority="6" type="highway.tertiary" spreadType="center">
        <lane id="108162277#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="51.22" shape="14483.34,12797.67 14526.27,12825.62"/>
    </edge>
    <edge id="108162277#3" from="203448150" to="203437520" priority="6" type="highway.tertiary" spreadType="center">
        <lane id="108162277#3_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="91.40" shape="14532.69,12830.04 14606.98,12883.28"/>
    </edge>
    <edge id="108162303" from="202476666" to="202186118" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108162303_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="957.84" shape="5798.45,21359.46 6579.50,20805.02"/>
        <lane id="108162303_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="957.84" shape="5800.36,21362.15 6581.42,20807.71"/>
        <lane id="108162303_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="957.84" shape="5802.27,21364.84 6583.33,20810.40"/>
        <lane id="108162303_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="957.84" shape="5804.18,21367.53 6585.24,20813.09"/>
    </edge>
    <edge id="108162324" from="1241354935" to="1241355233" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="108162324_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="88.34" shape="7648.33,20011.17 7658.15,20098.96"/>
    </edge>
    <edge id="108162337" from="306535322" to="1241355409" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="108162337_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="150.68" shape="7630.00,20332.49 7567.57,20469.63"/>
    </edge>
    <edge id="108162396" from="202476669" to="202476666" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108162396_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="66.69" shape="5744.17,21398.79 5798.17,21359.66"/>
        <lane id="108162396_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="66.69" shape="5746.10,21401.47 5800.10,21362.33"/>
        <lane id="108162396_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="66.69" shape="5748.04,21404.14 5802.04,21365.00"/>
        <lane id="108162396_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="66.69" shape="5749.98,21406.81 5803.98,21367.67"/>
    </edge>
    <edge id="108162413" from="202408520" to="1241354682" priority="12" type="highway.motorway_link" spreadType="center" shape="7640.30,20016.44 7621.09,19843.07 7622.44,19809.47 7631.55,19777.23 7646.69,19757.43 7664.65,19741.29 7696.04,19725.61 7722.51,19719.63 7756.69,19720.15 7877.28,19725.72 7899.60,19725.21 7925.86,19721.12 7954.88,19711.87 7983.68,19698.91 8009.80,19679.09 8038.81,19653.96 8096.08,19593.10 8129.72,19572.76">
        <lane id="108162413_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="782.74" shape="7640.28,20016.29 7621.09,19843.07 7622.44,19809.47 7631.55,19777.23 7646.69,19757.43 7664.65,19741.29 7696.04,19725.61 7722.51,19719.63 7756.69,19720.15 7877.28,19725.72 7899.60,19725.21 7925.86,19721.12 7954.88,19711.87 7983.68,19698.91 8009.80,19679.09 8038.81,19653.96 8096.08,19593.10 8104.16,19588.21"/>
    </edge>
    <edge id="108162433" from="1241355254" to="518264526" priority="7" type="highway.secondary">
        <lane id="108162433_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="99.03" shape="10240.57,17222.25 10260.29,17319.29"/>
        <lane id="108162433_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="99.03" shape="10237.33,17222.91 10257.05,17319.95"/>
    </edge>
    <edge id="108162443" from="202476693" to="202476669" priority="13" type="highway.motorway" spreadType="center" shape="4035.66,23303.15 4248.05,23053.48 4382.52,22893.55 4460.31,22802.11 4582.04,22658.39 4899.38,22284.70 5015.99,22147.66 5223.83,21903.11 5346.14,21758.29 5406.92,21689.62 5455.23,21637.91 5500.07,21595.85 5558.93,21542.95 5619.25,21493.91 5746.95,21402.89">
        <lane id="108162443_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2563.32" shape="4031.89,23299.94 4244.27,23050.28 4378.74,22890.35 4456.54,22798.91 4578.26,22655.19 4895.61,22281.49 5012.22,22144.45 5220.05,21899.91 5342.40,21755.05 5403.26,21686.29 5451.72,21634.41 5496.72,21592.20 5555.71,21539.19 5616.25,21489.97 5743.96,21398.95"/>
        <lane id="108162443_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2563.32" shape="4034.40,23302.08 4246.79,23052.41 4381.26,22892.48 4459.05,22801.04 4580.78,22657.32 4898.12,22283.63 5014.73,22146.59 5222.57,21902.04 5344.89,21757.21 5405.70,21688.51 5454.06,21636.74 5498.95,21594.63 5557.86,21541.70 5618.25,21492.60 5745.87,21401.63"/>
        <lane id="108162443_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2563.32" shape="4036.92,23304.22 4249.31,23054.55 4383.78,22894.62 4461.57,22803.18 4583.30,22659.46 4900.64,22285.77 5017.25,22148.73 5225.09,21904.18 5347.39,21759.37 5408.14,21690.73 5456.40,21639.08 5501.19,21597.07 5560.00,21544.20 5620.25,21495.22 5747.79,21404.32"/>
        <lane id="108162443_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2563.32" shape="4039.43,23306.36 4251.83,23056.68 4386.30,22896.75 4464.08,22805.31 4585.82,22661.59 4903.15,22287.91 5019.76,22150.87 5227.61,21906.31 5349.88,21761.53 5410.58,21692.95 5458.74,21641.41 5503.42,21599.50 5562.15,21546.71 5622.25,21497.85 5749.70,21407.01"/>
    </edge>
    <edge id="108162452" from="202408525" to="202408520" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="108162452_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="89.63" shape="7649.97,20105.69 7640.32,20016.59"/>
    </edge>
    <edge id="108162464" from="306535022" to="202192528" priority="13" type="highway.motorway" spreadType="center">
        <lane id="108162464_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="159.88" shape="6756.45,20714.72 6626.31,20807.59"/>
        <lane id="108162464_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="159.88" shape="6754.53,20712.04 6624.39,20804.91"/>
        <lane id="108162464_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="159.88" shape="6752.62,20709.35 6622.47,20802.22"/>
        <lane id="108162464_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="159.88" shape="6750.70,20706.66 6620.56,20799.53"/>
    </edge>
    <edge id="108162495" from="202177579" to="202408525" priority="12" type="highway.motorway_link" spreadType="center" shape="7611.02,20340.28 7621.28,20322.63 7632.61,20299.65 7643.77,20267.53 7651.19,20232.09 7655.55,20192.71 7654.83,20147.68 7649.99,20105.84">
        <lane id="108162495_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="229.05" shape="7617.97,20328.32 7621.28,20322.63 7632.61,20299.65 7643.77,20267.53 7651.19,20232.09 7655.55,20192.71 7654.83,20147.68 7650.01,20105.99"/>
    </edge>
    <edge id="108162496" from="1241355386" to="1241355410" priority="11" type="highway.trunk" spreadType="center">
        <lane id="108162496_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="129.24" shape="14634.86,12929.72 14528.92,12855.71"/>
        <lane id="108162496_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="129.24" shape="14636.75,12927.02 14530.81,12853.01"/>
    </edge>
    <edge id="108269525#1" from="1241354864" to="1241354554" priority="11" type="highway.trunk" spreadType="center" shape="15048.64,13106.90 14963.95,13082.87 14905.01,13062.02 14863.99,13045.43">
        <lane id="108269525#1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="166.37" shape="15024.10,13101.65 14963.45,13084.44 14904.43,13063.56 14866.51,13048.23"/>
        <lane id="108269525#1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="166.37" shape="15025.00,13098.48 14964.45,13081.30 14905.59,13060.48 14867.75,13045.17"/>
    </edge>
    <edge id="108269525#2" from="1241354554" to="1241355114" priority="11" type="highway.trunk" spreadType="center" shape="14863.99,13045.43 14796.67,13016.28 14749.28,12992.77 14704.94,12969.27">
        <lane id="108269525#2_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="173.06" shape="14860.35,13045.65 14795.98,13017.78 14748.53,12994.24 14704.28,12970.79"/>
        <lane id="108269525#2_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="173.06" shape="14861.67,13042.63 14797.36,13014.78 14750.03,12991.30 14705.83,12967.87"/>
    </edge>
    <edge id="111322763#0" from="1241355410" to="1241354459" priority="6" type="highway.tertiary" spreadType="center">
        <lane id="111322763#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="22.22" length="61.28" shape="14525.16,12851.24 14473.88,12817.71"/>
    </edge>
    <edge id="111322821" from="203453538" to="203505444" priority="11" type="highway.trunk">
        <lane id="111322821_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="200.00" shape="18187.66,8399.75 18306.53,8560.59"/>
        <lane id="111322821_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="200.00" shape="18185.01,8401.71 18303.88,8562.55"/>
    </edge>
    <edge id="111322887" from="203437520" to="203491129" priority="11" type="highway.trunk" spreadType="center">
        <lane id="111322887_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="34.19" shape="14616.71,12888.50 14645.74,12906.57"/>
        <lane id="111322887_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="34.19" shape="14614.97,12891.31 14643.99,12909.37"/>
    </edge>
    <edge id="111475251" from="202226927" to="1241355254" priority="7" type="highway.secondary">
        <lane id="111475251_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="59.44" shape="10231.34,17163.49 10240.56,17222.21"/>
        <lane id="111475251_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="59.44" shape="10228.08,17164.00 10237.30,17222.73"/>
    </edge>
    <edge id="159936721" from="203502847" to="1241355485" priority="7" type="highway.secondary">
        <lane id="159936721_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="63.79" shape="12393.39,15136.28 12400.26,15199.70"/>
        <lane id="159936721_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="63.79" shape="12390.11,15136.64 12396.97,15200.05"/>
    </edge>
    <edge id="173719160" from="1844867707" to="203437520" priority="12" type="highway.motorway_link" spreadType="center" shape="14681.22,12916.72 14704.24,12863.68 14716.99,12840.62 14719.46,12832.33 14720.91,12823.81 14721.30,12815.17 14720.63,12806.55 14718.92,12798.08 14716.19,12789.87 14712.47,12782.05 14707.82,12774.75 14702.33,12768.06 14696.05,12762.08 14689.09,12756.91 14681.55,12752.61 14673.54,12749.27 14665.18,12746.92 14656.60,12745.59 14647.92,12745.32 14639.27,12746.10 14630.78,12747.92 14622.57,12750.75 14614.78,12754.56 14607.50,12759.28 14600.86,12764.84 14594.94,12771.17 14589.84,12778.17 14585.64,12785.73 14582.38,12793.75 14580.13,12802.10 14578.92,12810.66 14578.75,12819.31 14579.43,12827.31 14580.96,12835.21 14583.30,12842.89 14586.45,12850.29 14590.36,12857.33 14594.99,12863.91 14600.30,12869.96 14618.71,12891.69">
        <lane id="173719160_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="339.18" shape="14708.47,12856.02 14716.99,12840.62 14719.46,12832.33 14720.91,12823.81 14721.30,12815.17 14720.63,12806.55 14718.92,12798.08 14716.19,12789.87 14712.47,12782.05 14707.82,12774.75 14702.33,12768.06 14696.05,12762.08 14689.09,12756.91 14681.55,12752.61 14673.54,12749.27 14665.18,12746.92 14656.60,12745.59 14647.92,12745.32 14639.27,12746.10 14630.78,12747.92 14622.57,12750.75 14614.78,12754.56 14607.50,12759.28 14600.86,12764.84 14594.94,12771.17 14589.84,12778.17 14585.64,12785.73 14582.38,12793.75 14580.13,12802.10 14578.92,12810.66 14578.75,12819.31 14579.43,12827.31 14580.96,12835.21 14583.30,12842.89 14586.45,12850.29 14590.36,12857.33 14594.99,12863.91 14600.30,12869.96 14609.38,12880.68"/>
    </edge>
    <edge id="173719161" from="1241354864" to="1844867715" priority="12" type="highway.motorway_link" spreadType="center" shape="15048.64,13106.90 14988.80,13102.59 14940.72,13098.28 14912.55,13100.20 14873.34,13108.93 14842.78,13116.69 14770.81,13145.41">
        <lane id="173719161_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="236.06" shape="15023.50,13105.09 14988.80,13102.59 14940.72,13098.28 14912.55,13100.20 14873.34,13108.93 14842.78,13116.69 14793.49,13136.36"/>
    </edge>
    <edge id="173720350" from="502879831" to="502879835" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720350_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.56" shape="18188.92,8496.55 18237.30,8443.82"/>
        <lane id="173720350_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.56" shape="18191.35,8498.78 18239.73,8446.05"/>
        <lane id="173720350_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.56" shape="18193.78,8501.01 18242.16,8448.29"/>
        <lane id="173720350_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.56" shape="18196.22,8503.24 18244.60,8450.52"/>
    </edge>
    <edge id="173720351" from="502881723" to="502881639" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720351_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="72.82" shape="15115.00,12125.05 15150.06,12061.22"/>
        <lane id="173720351_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="72.82" shape="15117.90,12126.63 15152.95,12062.81"/>
        <lane id="173720351_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="72.82" shape="15120.79,12128.22 15155.84,12064.40"/>
        <lane id="173720351_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="72.82" shape="15123.68,12129.81 15158.74,12065.98"/>
    </edge>
    <edge id="173720352" from="1844879374" to="1844879375" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720352_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.76" shape="18598.88,8146.20 18558.27,8190.04"/>
        <lane id="173720352_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.76" shape="18596.46,8143.96 18555.85,8187.80"/>
        <lane id="173720352_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.76" shape="18594.04,8141.72 18553.43,8185.56"/>
        <lane id="173720352_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="59.76" shape="18591.62,8139.48 18551.01,8183.32"/>
    </edge>
    <edge id="173720353" from="1844879378" to="203575576" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720353_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="74.53" shape="18279.20,8495.47 18229.11,8550.65"/>
        <lane id="173720353_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="74.53" shape="18276.76,8493.25 18226.66,8548.43"/>
        <lane id="173720353_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="74.53" shape="18274.32,8491.03 18224.22,8546.21"/>
        <lane id="173720353_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="74.53" shape="18271.87,8488.81 18221.78,8543.99"/>
    </edge>
    <edge id="173720354" from="503511149" to="1844879372" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720354_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="112.81" shape="18473.08,8182.36 18548.93,8098.84"/>
        <lane id="173720354_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="112.81" shape="18475.52,8184.57 18551.37,8101.06"/>
        <lane id="173720354_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="112.81" shape="18477.97,8186.79 18553.81,8103.28"/>
        <lane id="173720354_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="112.81" shape="18480.41,8189.01 18556.25,8105.50"/>
    </edge>
    <edge id="173720355" from="203575669" to="203574939" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720355_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.25" shape="15170.99,12086.46 15136.42,12148.77"/>
        <lane id="173720355_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.25" shape="15168.10,12084.86 15133.54,12147.17"/>
        <lane id="173720355_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.25" shape="15165.21,12083.26 15130.65,12145.57"/>
        <lane id="173720355_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="71.25" shape="15162.33,12081.66 15127.76,12143.97"/>
    </edge>
    <edge id="173720356#0" from="203575576" to="203439574" priority="13" type="highway.motorway" spreadType="center" shape="18225.34,8547.43 18111.25,8673.03 17932.16,8871.86">
        <lane id="173720356#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="397.12" shape="18228.90,8550.87 18114.92,8676.35 17962.61,8845.45"/>
        <lane id="173720356#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="397.12" shape="18226.46,8548.65 18112.47,8674.14 17960.16,8843.24"/>
        <lane id="173720356#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="397.12" shape="18224.02,8546.43 18110.03,8671.92 17957.71,8841.03"/>
        <lane id="173720356#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="397.12" shape="18221.58,8544.21 18107.58,8669.71 17955.26,8838.82"/>
    </edge>
    <edge id="173720356#1" from="203439574" to="203575669" priority="13" type="highway.motorway" spreadType="center" shape="17932.16,8871.86 17769.79,9048.65 17599.78,9234.56 17435.20,9416.71 17271.45,9595.87 17095.02,9788.93 16929.27,9970.68 16755.67,10160.56 16593.74,10338.53 16433.96,10513.66 16257.16,10706.90 16089.62,10891.88 15919.86,11077.28 15770.81,11240.66 15688.55,11331.29 15584.26,11452.57 15463.32,11607.00 15384.59,11717.81 15324.94,11810.18 15242.70,11947.66 15166.73,12083.93">
        <lane id="173720356#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4269.90" shape="17951.22,8858.42 17773.44,9051.99 17603.44,9237.89 17438.86,9420.04 17275.10,9599.21 17098.68,9792.27 16932.93,9974.02 16759.33,10163.90 16597.40,10341.86 16437.61,10517.00 16260.82,10710.23 16093.28,10895.21 15923.51,11080.62 15774.47,11243.99 15692.26,11334.57 15588.09,11455.71 15467.29,11609.96 15388.69,11720.59 15329.14,11812.79 15246.99,11950.14 15171.13,12086.21"/>
        <lane id="173720356#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4269.90" shape="17948.79,8856.19 17771.01,9049.76 17601.00,9235.67 17436.42,9417.82 17272.67,9596.98 17096.24,9790.04 16930.49,9971.79 16756.89,10161.67 16594.96,10339.64 16435.18,10514.77 16258.38,10708.01 16090.84,10892.99 15921.08,11078.39 15772.03,11241.77 15689.79,11332.38 15585.54,11453.62 15464.64,11607.99 15385.96,11718.74 15326.34,11811.05 15244.13,11948.49 15168.24,12084.60"/>
        <lane id="173720356#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4269.90" shape="17946.36,8853.96 17768.57,9047.54 17598.56,9233.45 17433.98,9415.60 17270.23,9594.76 17093.80,9787.82 16928.05,9969.57 16754.45,10159.45 16592.52,10337.42 16432.74,10512.55 16255.94,10705.79 16088.40,10890.77 15918.64,11076.17 15769.59,11239.55 15687.31,11330.20 15582.98,11451.52 15462.00,11606.01 15383.22,11716.88 15323.54,11809.31 15241.27,11946.83 15165.36,12083.00"/>
        <lane id="173720356#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4269.90" shape="17943.93,8851.73 17766.14,9045.31 17596.12,9231.23 17431.54,9413.38 17267.80,9592.53 17091.36,9785.59 16925.61,9967.34 16752.01,10157.22 16590.08,10335.20 16430.31,10510.32 16253.50,10703.57 16085.96,10888.55 15916.21,11073.94 15767.15,11237.33 15684.84,11328.01 15580.43,11449.43 15459.35,11604.04 15380.49,11715.03 15320.74,11807.57 15238.41,11945.18 15162.48,12081.39"/>
    </edge>
    <edge id="173720357#0" from="203464511" to="203434375" priority="13" type="highway.motorway" spreadType="center" shape="14383.01,13367.97 14202.62,13597.04 14050.76,13788.61 13997.46,13855.57 13899.66,13967.83 13851.83,14018.50 13787.33,14082.93 13723.10,14142.81 13648.94,14206.82 13592.79,14252.51 13406.09,14397.73 13203.49,14554.52 13008.79,14705.21 12781.98,14879.69">
        <lane id="173720357#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2277.71" shape="14406.34,13346.35 14206.50,13600.11 14054.64,13791.69 14001.26,13858.74 13903.33,13971.16 13855.38,14021.95 13790.77,14086.49 13726.41,14146.50 13652.12,14210.61 13595.87,14256.38 13409.12,14401.64 13206.52,14558.43 13011.81,14709.13 12759.87,14902.95"/>
        <lane id="173720357#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2277.71" shape="14403.75,13344.30 14203.91,13598.06 14052.05,13789.64 13998.73,13856.63 13900.88,13968.94 13853.01,14019.65 13788.48,14084.12 13724.20,14144.04 13650.00,14208.08 13593.82,14253.80 13407.10,14399.03 13204.50,14555.82 13009.80,14706.52 12757.86,14900.33"/>
        <lane id="173720357#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2277.71" shape="14401.15,13342.26 14201.33,13596.02 14049.47,13787.58 13996.19,13854.51 13898.44,13966.72 13850.65,14017.35 13786.18,14081.74 13722.00,14141.58 13647.88,14205.56 13591.76,14251.22 13405.08,14396.43 13202.48,14553.22 13007.78,14703.90 12755.84,14897.71"/>
        <lane id="173720357#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2277.71" shape="14398.56,13340.22 14198.74,13593.97 14046.88,13785.53 13993.66,13852.40 13895.99,13964.50 13848.28,14015.05 13783.89,14079.37 13719.79,14139.12 13645.76,14203.03 13589.71,14248.64 13403.06,14393.82 13200.46,14550.61 13005.77,14701.29 12753.83,14895.10"/>
    </edge>
    <edge id="173720357#1" from="203434375" to="203434361" priority="13" type="highway.motorway" spreadType="center" shape="12781.98,14879.69 12619.04,15006.38 12415.24,15164.04 12210.76,15322.90 11973.03,15506.64">
        <lane id="173720357#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="877.46" shape="12738.84,14919.51 12622.07,15010.29 12418.27,15167.95 12213.79,15326.81 12045.29,15457.05"/>
        <lane id="173720357#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="877.46" shape="12736.81,14916.90 12620.05,15007.68 12416.25,15165.34 12211.77,15324.20 12043.27,15454.44"/>
        <lane id="173720357#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="877.46" shape="12734.79,14914.30 12618.03,15005.08 12414.23,15162.74 12209.75,15321.60 12041.25,15451.82"/>
        <lane id="173720357#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="877.46" shape="12732.76,14911.69 12616.01,15002.47 12412.21,15160.13 12207.73,15318.99 12039.24,15449.21"/>
    </edge>
    <edge id="173720358#0" from="502881639" to="1844879381" priority="13" type="highway.motorway" spreadType="center" shape="15154.47,12063.47 15227.41,11931.95 15347.73,11713.54 15377.43,11659.61 15457.80,11532.86 15522.67,11445.11 15600.76,11346.24 15669.76,11264.48 15838.68,11079.16 16002.78,10899.60 16169.10,10717.07 16335.24,10535.32 16515.85,10337.91 16676.57,10161.71 16843.31,9979.57 17010.88,9795.64 17181.88,9608.14 17354.68,9418.25 17522.67,9235.52 17691.47,9049.80 17831.30,8897.02 17887.24,8835.31 17956.36,8758.56">
        <lane id="173720358#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4381.28" shape="15150.21,12060.94 15223.08,11929.56 15343.39,11711.15 15373.17,11657.09 15453.71,11530.06 15518.74,11442.10 15596.93,11343.11 15666.04,11261.22 15835.02,11075.82 15999.12,10896.26 16165.44,10713.73 16331.59,10531.98 16512.20,10334.57 16672.92,10158.37 16839.65,9976.23 17007.22,9792.31 17178.22,9604.81 17351.03,9414.91 17519.02,9232.18 17687.81,9046.46 17827.64,8893.69 17883.57,8831.99 17976.47,8728.83"/>
        <lane id="173720358#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4381.28" shape="15153.10,12062.54 15225.97,11931.15 15346.28,11712.74 15376.01,11658.77 15456.44,11531.93 15521.36,11444.11 15599.48,11345.20 15668.52,11263.39 15837.46,11078.05 16001.56,10898.49 16167.88,10715.96 16334.02,10534.21 16514.63,10336.80 16675.35,10160.60 16842.09,9978.46 17009.66,9794.53 17180.66,9607.03 17353.46,9417.14 17521.45,9234.41 17690.25,9048.69 17830.08,8895.91 17886.02,8834.20 17978.93,8731.04"/>
        <lane id="173720358#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4381.28" shape="15155.99,12064.14 15228.85,11932.75 15349.18,11714.34 15378.85,11660.45 15459.16,11533.79 15523.98,11446.11 15602.04,11347.28 15671.00,11265.57 15839.90,11080.27 16004.00,10900.71 16170.32,10718.18 16336.46,10536.43 16517.07,10339.02 16677.79,10162.82 16844.53,9980.68 17012.10,9796.75 17183.10,9609.25 17355.90,9419.36 17523.89,9236.63 17692.69,9050.91 17832.52,8898.13 17888.46,8836.42 17981.38,8733.24"/>
        <lane id="173720358#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="4381.28" shape="15158.87,12065.74 15231.74,11934.34 15352.07,11715.93 15381.69,11662.13 15461.89,11535.66 15526.60,11448.12 15604.59,11349.37 15673.48,11267.74 15842.34,11082.50 16006.44,10902.94 16172.76,10720.41 16338.89,10538.66 16519.50,10341.25 16680.22,10165.05 16846.97,9982.91 17014.54,9798.97 17185.54,9611.47 17358.33,9421.59 17526.32,9238.86 17695.13,9053.14 17834.96,8900.35 17890.91,8838.63 17983.83,8735.45"/>
    </edge>
    <edge id="173720358#1" from="1844879381" to="502879831" priority="13" type="highway.motorway" spreadType="center" shape="17956.36,8758.56 18128.49,8571.42 18192.47,8500.00">
        <lane id="173720358#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="291.76" shape="17992.15,8712.34 18124.82,8568.09 18188.69,8496.81"/>
        <lane id="173720358#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="291.76" shape="17994.58,8714.57 18127.27,8570.31 18191.14,8499.01"/>
        <lane id="173720358#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="291.76" shape="17997.01,8716.81 18129.71,8572.53 18193.60,8501.21"/>
        <lane id="173720358#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="291.76" shape="17999.43,8719.04 18132.16,8574.75 18196.06,8503.41"/>
    </edge>
    <edge id="173720359" from="1837636032" to="1844879374" priority="13" type="highway.motorway" spreadType="center" shape="22461.10,3908.20 22311.83,4071.86 22204.66,4189.52 21975.46,4441.15 21642.95,4804.68 21473.37,4990.41 21305.63,5174.16 21096.00,5403.55 20956.45,5557.33 20798.79,5729.57 20625.03,5920.27 20460.33,6101.03 20293.43,6283.78 20116.06,6478.24 19958.65,6650.07 19790.56,6834.21 19624.08,7016.57 19454.27,7203.14 19285.97,7387.46 18946.32,7760.00 18781.52,7940.73 18681.35,8049.32 18595.35,8142.73">
        <lane id="173720359_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5733.55" shape="22464.76,3911.54 22315.49,4075.19 22208.32,4192.85 21979.12,4444.49 21646.60,4808.02 21477.03,4993.75 21309.28,5177.50 21099.66,5406.88 20960.11,5560.66 20802.45,5732.91 20628.69,5923.60 20463.99,6104.37 20297.09,6287.12 20119.71,6481.58 19962.30,6653.41 19794.22,6837.55 19627.74,7019.90 19457.93,7206.47 19289.63,7390.80 18949.98,7763.34 18785.17,7944.08 18684.99,8052.67 18599.09,8145.97"/>
        <lane id="173720359_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5733.55" shape="22462.32,3909.31 22313.05,4072.97 22205.88,4190.63 21976.68,4442.26 21644.17,4805.79 21474.59,4991.52 21306.85,5175.27 21097.22,5404.66 20957.67,5558.44 20800.01,5730.68 20626.25,5921.38 20461.55,6102.14 20294.65,6284.89 20117.28,6479.35 19959.87,6651.18 19791.78,6835.32 19625.30,7017.68 19455.49,7204.25 19287.19,7388.57 18947.54,7761.11 18782.74,7941.85 18682.56,8050.44 18596.67,8143.74"/>
        <lane id="173720359_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5733.55" shape="22459.88,3907.09 22310.61,4070.75 22203.44,4188.41 21974.24,4440.04 21641.73,4803.57 21472.15,4989.30 21304.41,5173.05 21094.78,5402.44 20955.23,5556.22 20797.57,5728.46 20623.81,5919.16 20459.11,6099.92 20292.21,6282.67 20114.84,6477.13 19957.43,6648.96 19789.34,6833.10 19622.86,7015.46 19453.05,7202.03 19284.75,7386.35 18945.10,7758.89 18780.30,7939.61 18680.14,8048.20 18594.24,8141.50"/>
        <lane id="173720359_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5733.55" shape="22457.44,3904.86 22308.17,4068.53 22201.00,4186.19 21971.80,4437.81 21639.30,4801.34 21469.71,4987.07 21301.98,5170.82 21092.34,5400.22 20952.79,5554.00 20795.13,5726.23 20621.37,5916.94 20456.67,6097.69 20289.77,6280.44 20112.41,6474.90 19955.00,6646.73 19786.90,6830.87 19620.42,7013.24 19450.61,7199.81 19282.31,7384.12 18942.66,7756.66 18777.87,7937.38 18677.71,8045.97 18591.81,8139.27"/>
    </edge>
    <edge id="173720360" from="1844879372" to="1837636030" priority="13" type="highway.motorway" spreadType="center" shape="18552.69,8102.06 18745.32,7893.49 18906.14,7716.51 19072.80,7534.29 19245.09,7345.74 19423.50,7149.82 19567.54,6993.90 19630.15,6928.73 19788.35,6770.70 19869.69,6688.18 20065.16,6478.67 20234.57,6292.19 20402.73,6108.51 20572.34,5923.20 20741.48,5737.65 20910.62,5552.72 21067.89,5380.28 21408.81,5006.62 21579.39,4819.10 21748.96,4634.57 21911.69,4456.57 22081.08,4270.04 22176.56,4165.85 22254.70,4080.13 22427.37,3890.66">
        <lane id="173720360_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5722.87" shape="18549.15,8098.59 18741.67,7890.15 18902.48,7713.18 19069.15,7530.95 19241.43,7342.40 19419.85,7146.47 19563.94,6990.51 19626.62,6925.26 19784.84,6767.21 19866.12,6684.75 20061.52,6475.32 20230.91,6288.85 20399.08,6105.17 20568.69,5919.86 20737.82,5734.31 20906.97,5549.38 21064.23,5376.94 21405.15,5003.29 21575.74,4815.76 21745.31,4631.23 21908.03,4453.24 22077.42,4266.70 22172.91,4162.51 22251.04,4076.80 22423.71,3887.33"/>
        <lane id="173720360_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5722.87" shape="18551.58,8100.83 18744.10,7892.38 18904.92,7715.40 19071.58,7533.18 19243.87,7344.63 19422.28,7148.70 19566.34,6992.77 19628.97,6927.57 19787.18,6769.54 19868.50,6687.04 20063.95,6477.55 20233.35,6291.08 20401.51,6107.40 20571.12,5922.09 20740.26,5736.54 20909.40,5551.61 21066.67,5379.17 21407.59,5005.51 21578.17,4817.99 21747.74,4633.46 21910.47,4455.46 22079.86,4268.93 22175.34,4164.74 22253.48,4079.02 22426.15,3889.55"/>
        <lane id="173720360_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5722.87" shape="18554.00,8103.07 18746.54,7894.60 18907.36,7717.62 19074.02,7535.40 19246.31,7346.85 19424.72,7150.94 19568.74,6995.03 19631.33,6929.89 19789.52,6771.86 19870.88,6689.32 20066.37,6479.79 20235.79,6293.30 20403.95,6109.62 20573.56,5924.31 20742.70,5738.76 20911.84,5553.83 21069.11,5381.39 21410.03,5007.73 21580.61,4820.21 21750.18,4635.68 21912.91,4457.68 22082.30,4271.15 22177.78,4166.96 22255.92,4081.24 22428.59,3891.77"/>
        <lane id="173720360_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="5722.87" shape="18556.43,8105.31 18748.97,7896.83 18909.80,7719.84 19076.45,7537.63 19248.75,7349.08 19427.15,7153.17 19571.14,6997.29 19633.68,6932.20 19791.86,6774.19 19873.26,6691.61 20068.80,6482.02 20238.23,6295.53 20406.38,6111.85 20575.99,5926.54 20745.14,5740.99 20914.27,5556.06 21071.55,5383.62 21412.47,5009.95 21583.04,4822.44 21752.61,4637.91 21915.35,4459.90 22084.74,4273.38 22180.21,4169.19 22258.36,4083.46 22431.03,3893.99"/>
    </edge>
    <edge id="173720361" from="502879835" to="503511149" priority="13" type="highway.motorway" spreadType="center" shape="18241.05,8447.06 18400.08,8272.79 18507.59,8151.72">
        <lane id="173720361_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="325.59" shape="18237.49,8443.61 18396.40,8269.48 18456.02,8202.34"/>
        <lane id="173720361_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="325.59" shape="18239.93,8445.84 18398.85,8271.69 18458.48,8204.53"/>
        <lane id="173720361_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="325.59" shape="18242.37,8448.06 18401.31,8273.89 18460.95,8206.73"/>
        <lane id="173720361_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="325.59" shape="18244.81,8450.29 18403.76,8276.10 18463.42,8208.92"/>
    </edge>
    <edge id="173720363#0" from="1241356401" to="1241356094" priority="13" type="highway.motorway" spreadType="center" shape="12467.22,15096.83 12620.07,14979.22 12920.14,14745.56">
        <lane id="173720363#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="444.50" shape="12497.82,15067.04 12617.04,14975.31 12849.05,14794.64"/>
        <lane id="173720363#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="444.50" shape="12499.84,15069.65 12619.06,14977.92 12851.08,14797.25"/>
        <lane id="173720363#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="444.50" shape="12501.85,15072.27 12621.08,14980.52 12853.10,14799.85"/>
        <lane id="173720363#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="444.50" shape="12503.86,15074.88 12623.10,14983.13 12855.13,14802.45"/>
    </edge>
    <edge id="173720363#1" from="1241356094" to="1844867719" priority="13" type="highway.motorway" spreadType="center" shape="12920.14,14745.56 13082.76,14620.02 13314.13,14441.35 13397.77,14377.28 13488.92,14306.49 13559.37,14252.88 13606.46,14215.00 13656.03,14173.51 13697.52,14137.23 13748.99,14090.22 13793.12,14047.71 13847.77,13992.55 13915.23,13919.81 13977.23,13847.42 14075.10,13723.89 14239.65,13516.01 14352.23,13374.26">
        <lane id="173720363#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2075.24" shape="12875.79,14773.55 13079.73,14616.10 13311.11,14437.43 13394.75,14373.36 13485.90,14302.57 13556.32,14248.98 13603.32,14211.17 13652.81,14169.75 13694.22,14133.54 13745.60,14086.61 13789.64,14044.19 13844.20,13989.12 13911.53,13916.52 13973.41,13844.27 14071.22,13720.82 14235.77,13512.93 14366.31,13348.57"/>
        <lane id="173720363#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2075.24" shape="12877.80,14776.16 13081.75,14618.71 13313.12,14440.04 13396.76,14375.97 13487.91,14305.18 13558.35,14251.58 13605.41,14213.72 13654.96,14172.26 13696.42,14136.00 13747.86,14089.02 13791.96,14046.54 13846.58,13991.41 13914.00,13918.71 13975.96,13846.37 14073.81,13722.87 14238.36,13514.98 14368.90,13350.62"/>
        <lane id="173720363#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2075.24" shape="12879.82,14778.77 13083.77,14621.33 13315.14,14442.66 13398.78,14378.59 13489.93,14307.80 13560.39,14254.18 13607.51,14216.28 13657.10,14174.76 13698.62,14138.46 13750.12,14091.42 13794.28,14048.88 13848.96,13993.69 13916.46,13920.91 13978.50,13848.47 14076.39,13724.91 14240.94,13517.04 14371.48,13352.67"/>
        <lane id="173720363#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2075.24" shape="12881.84,14781.38 13085.79,14623.94 13317.15,14445.27 13400.79,14381.20 13491.94,14310.41 13562.42,14256.78 13609.60,14218.83 13659.25,14177.27 13700.82,14140.92 13752.38,14093.83 13796.60,14051.23 13851.34,13995.98 13918.93,13923.10 13981.05,13850.57 14078.98,13726.96 14243.53,13519.09 14374.07,13354.73"/>
    </edge>
    <edge id="173720363#2" from="1844867719" to="1844867707" priority="13" type="highway.motorway" spreadType="center" shape="14352.23,13374.26 14394.64,13319.93 14463.64,13232.85 14513.33,13167.11 14559.11,13103.22 14628.63,13001.15 14681.22,12916.72">
        <lane id="173720363#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="541.01" shape="14381.97,13328.12 14390.75,13316.87 14459.73,13229.82 14509.34,13164.18 14555.05,13100.38 14624.48,12998.45 14693.77,12887.22"/>
        <lane id="173720363#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="541.01" shape="14384.57,13330.15 14393.34,13318.91 14462.34,13231.84 14512.00,13166.13 14557.76,13102.27 14627.25,13000.25 14696.57,12888.96"/>
        <lane id="173720363#2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="541.01" shape="14387.17,13332.18 14395.94,13320.95 14464.94,13233.86 14514.66,13168.09 14560.46,13104.17 14630.01,13002.05 14699.37,12890.71"/>
        <lane id="173720363#2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="541.01" shape="14389.77,13334.21 14398.53,13322.99 14467.55,13235.88 14517.32,13170.04 14563.17,13106.06 14632.78,13003.85 14702.17,12892.45"/>
    </edge>
    <edge id="173720363#3" from="1844867707" to="1844879421" priority="13" type="highway.motorway" spreadType="center" shape="14681.22,12916.72 14720.10,12852.68 14748.36,12802.61 14866.47,12587.17 14986.78,12368.77">
        <lane id="173720363#3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="559.86" shape="14711.37,12857.52 14715.83,12850.18 14744.03,12800.20 14862.13,12584.79 14981.99,12367.21"/>
        <lane id="173720363#3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="559.86" shape="14714.19,12859.24 14718.68,12851.85 14746.92,12801.81 14865.02,12586.38 14984.75,12369.04"/>
        <lane id="173720363#3_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="559.86" shape="14717.01,12860.95 14721.52,12853.51 14749.80,12803.41 14867.92,12587.96 14987.51,12370.86"/>
        <lane id="173720363#3_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="559.86" shape="14719.83,12862.66 14724.37,12855.18 14752.69,12805.02 14870.81,12589.55 14990.27,12372.69"/>
    </edge>
    <edge id="173720363#4" from="1844879421" to="502881723" priority="13" type="highway.motorway" spreadType="center" shape="14986.78,12368.77 15074.24,12210.43 15119.27,12127.56">
        <lane id="173720363#4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="273.71" shape="14983.10,12365.20 15069.90,12208.05 15114.85,12125.33"/>
        <lane id="173720363#4_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="273.71" shape="14985.98,12366.80 15072.79,12209.64 15117.75,12126.90"/>
        <lane id="173720363#4_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="273.71" shape="14988.87,12368.39 15075.69,12211.22 15120.65,12128.48"/>
        <lane id="173720363#4_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="273.71" shape="14991.76,12369.99 15078.58,12212.81 15123.55,12130.05"/>
    </edge>
    <edge id="173720365#0" from="1844879375" to="1241355371" priority="13" type="highway.motorway" spreadType="center">
        <lane id="173720365#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="86.40" shape="18558.10,8190.23 18499.89,8254.08"/>
        <lane id="173720365#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="86.40" shape="18555.66,8188.01 18497.45,8251.85"/>
        <lane id="173720365#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="86.40" shape="18553.22,8185.79 18495.01,8249.63"/>
        <lane id="173720365#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="86.40" shape="18550.78,8183.56 18492.57,8247.41"/>
    </edge>
    <edge id="173720365#1" from="1241355371" to="1844879378" priority="13" type="highway.motorway" spreadType="center" shape="18511.55,8233.94 18445.05,8307.19 18275.64,8492.03">
        <lane id="173720365#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="307.23" shape="18486.80,8268.57 18448.71,8310.53 18279.39,8495.26"/>
        <lane id="173720365#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="307.23" shape="18484.35,8266.35 18446.27,8308.30 18276.96,8493.03"/>
        <lane id="173720365#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="307.23" shape="18481.91,8264.13 18443.83,8306.08 18274.52,8490.80"/>
        <lane id="173720365#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="307.23" shape="18479.47,8261.92 18441.39,8303.85 18272.09,8488.58"/>
    </edge>
    <edge id="173720368" from="1844879476" to="203575298" priority="13" type="highway.motorway" spreadType="center" shape="11550.29,15864.62 11477.61,15937.51 11361.70,16063.24 11195.74,16245.52 11072.32,16380.71 10979.18,16482.69">
        <lane id="173720368_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="841.32" shape="11553.69,15868.22 11481.18,15940.94 11365.35,16066.58 11199.40,16248.85 11075.98,16384.05 10982.94,16485.92"/>
        <lane id="173720368_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="841.32" shape="11551.35,15865.89 11478.80,15938.65 11362.92,16064.35 11196.96,16246.63 11073.54,16381.82 10980.50,16483.69"/>
        <lane id="173720368_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="841.32" shape="11549.02,15863.56 11476.42,15936.37 11360.48,16062.13 11194.52,16244.41 11071.10,16379.60 10978.06,16481.47"/>
        <lane id="173720368_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="841.32" shape="11546.68,15861.23 11474.04,15934.08 11358.05,16059.90 11192.08,16242.19 11068.66,16377.37 10975.63,16479.24"/>
    </edge>
    <edge id="173720376" from="1844879453" to="1844879458" priority="12" type="highway.motorway_link" spreadType="center" shape="12361.81,14842.49 12376.18,14879.04 12383.10,14891.30 12392.49,14897.87 12417.08,14901.45">
        <lane id="173720376_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="44.47" shape="12372.98,14870.90 12376.18,14879.04 12383.10,14891.30 12392.49,14897.87 12402.57,14899.34"/>
    </edge>
    <edge id="173720379" from="203434370" to="203434361" priority="12" type="highway.motorway_link" spreadType="center" shape="12412.74,15361.66 12213.13,15384.04 12140.60,15403.58 12078.85,15439.79 11973.03,15506.64">
        <lane id="173720379_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="376.95" shape="12404.75,15362.56 12213.13,15384.04 12140.60,15403.58 12078.85,15439.79 12047.20,15459.78"/>
    </edge>
    <edge id="180933344" from="1913883980" to="202226927" priority="12" type="highway.motorway_link" spreadType="center" shape="10179.69,17199.75 10196.57,17173.57 10208.43,17164.92 10225.88,17160.64">
        <lane id="180933344_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="37.03" shape="10189.74,17184.16 10196.57,17173.57 10208.43,17164.92 10217.91,17162.60"/>
    </edge>
    <edge id="180933346#0" from="1913883984" to="202229773" priority="12" type="highway.motorway_link" spreadType="center" shape="10298.02,17337.97 10285.60,17352.69 10278.56,17356.15 10262.17,17359.92">
        <lane id="180933346#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="26.38" shape="10291.97,17345.14 10285.60,17352.69 10278.56,17356.15 10270.12,17358.09"/>
    </edge>
    <edge id="180933346#1" from="202229773" to="1913884005" priority="12" type="highway.motorway_link" spreadType="center" shape="10262.17,17359.92 10242.88,17364.26 10225.10,17370.93 10202.25,17380.09">
        <lane id="180933346#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="39.68" shape="10254.23,17361.71 10242.88,17364.26 10225.10,17370.93 10216.69,17374.30"/>
    </edge>
    <edge id="180933346#2" from="1913884005" to="1913884051" priority="12" type="highway.motorway_link" spreadType="center" shape="10202.25,17380.09 10179.94,17393.74 10159.31,17411.90 10071.92,17498.78 9850.45,17719.01">
        <lane id="180933346#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="485.98" shape="10200.74,17381.02 10179.94,17393.74 10159.31,17411.90 10071.92,17498.78 9851.47,17717.99"/>
    </edge>
    <edge id="180933381" from="1913884026" to="1913884005" priority="12" type="highway.motorway_link" spreadType="center" shape="10270.81,17410.33 10255.07,17393.81 10248.29,17387.56 10239.56,17382.46 10222.82,17377.93 10212.32,17377.95 10202.25,17380.09">
        <lane id="180933381_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="48.95" shape="10260.03,17399.01 10255.07,17393.81 10248.29,17387.56 10239.56,17382.46 10222.82,17377.93 10217.73,17377.94"/>
    </edge>
    <edge id="180933386" from="6403575874" to="1913883961" priority="12" type="highway.motorway_link" spreadType="center" shape="10222.58,17117.33 10228.02,17119.48 10236.74,17129.42 10250.51,17138.16 10264.58,17141.58 10284.59,17140.26">
        <lane id="180933386_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="52.30" shape="10228.40,17119.91 10236.74,17129.42 10250.51,17138.16 10264.58,17141.58 10273.41,17141.00"/>
    </edge>
    <edge id="180933392#0" from="1913883938" to="1844879458" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="180933392#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="26.88" shape="12375.73,14905.49 12402.49,14902.87"/>
    </edge>
    <edge id="180933392#1" from="1844879458" to="1241356094" priority="12" type="highway.motorway_link" spreadType="center" shape="12417.08,14901.45 12652.41,14878.22 12703.87,14867.87 12747.57,14851.81 12785.95,14830.75 12920.14,14745.56">
        <lane id="180933392#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="450.07" shape="12418.77,14901.28 12652.41,14878.22 12703.87,14867.87 12747.57,14851.81 12785.95,14830.75 12847.13,14791.91"/>
    </edge>
    <edge id="180933397#0" from="1913883944" to="1913883984" priority="12" type="highway.motorway_link" spreadType="center" shape="10494.66,17013.23 10403.24,17130.41 10361.31,17190.55 10339.47,17228.61 10319.57,17277.05 10298.02,17337.97">
        <lane id="180933397#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="379.51" shape="10493.73,17014.42 10403.24,17130.41 10361.31,17190.55 10339.47,17228.61 10319.57,17277.05 10298.62,17336.28"/>
    </edge>
    <edge id="180933397#1" from="1913883984" to="1913884047" priority="12" type="highway.motorway_link" spreadType="center" shape="10298.02,17337.97 10282.79,17387.13 10275.89,17429.73">
        <lane id="180933397#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="63.94" shape="10295.24,17346.93 10282.79,17387.13 10279.30,17408.71"/>
    </edge>
    <edge id="180933400" from="202476638" to="1913883980" priority="12" type="highway.motorway_link" spreadType="center" shape="9914.09,17618.18 10074.82,17405.89 10100.02,17370.08 10133.48,17313.56 10179.69,17199.75">
        <lane id="180933400_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="406.38" shape="9968.75,17545.99 10074.82,17405.89 10100.02,17370.08 10133.48,17313.56 10179.07,17201.28"/>
    </edge>
    <edge id="180935178" from="1913922187" to="1241354761" priority="12" type="highway.motorway_link" spreadType="center" shape="6556.95,20631.04 6621.41,20622.41 6720.74,20616.63">
        <lane id="180935178_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="113.45" shape="6600.76,20625.17 6621.41,20622.41 6713.88,20617.03"/>
    </edge>
    <edge id="19440902" from="202177572" to="306535322" priority="12" type="highway.motorway_link" spreadType="center" shape="7870.93,19885.77 7829.63,19937.79 7798.49,19980.73 7760.46,20054.23 7675.06,20239.34 7644.19,20304.86 7630.66,20331.04">
        <lane id="19440902_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="418.89" shape="7828.31,19939.61 7798.49,19980.73 7760.46,20054.23 7675.06,20239.34 7644.19,20304.86 7640.03,20312.91"/>
    </edge>
    <edge id="19441652" from="202177579" to="202185444" priority="12" type="highway.motorway_link" spreadType="center" shape="7611.02,20340.28 7621.47,20302.29 7619.87,20269.74 7611.65,20249.89 7604.72,20239.10 7591.62,20227.49 7567.69,20216.64 7542.31,20210.95 7519.38,20210.22 7505.08,20211.79 7485.73,20216.34 7458.63,20227.01 7373.40,20272.44">
        <lane id="19441652_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="279.86" shape="7614.69,20326.95 7621.47,20302.29 7619.87,20269.74 7611.65,20249.89 7604.72,20239.10 7591.62,20227.49 7567.69,20216.64 7542.31,20210.95 7519.38,20210.22 7505.08,20211.79 7485.73,20216.34 7458.63,20227.01 7431.04,20241.72"/>
    </edge>
    <edge id="19441728" from="202186118" to="5550966522" priority="12" type="highway.motorway_link" spreadType="center" shape="6566.54,20820.29 6617.59,20762.44 6641.95,20725.36">
        <lane id="19441728_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="83.67" shape="6590.60,20793.03 6617.59,20762.44 6641.13,20726.61"/>
    </edge>
    <edge id="19442635" from="202192541" to="202192538" priority="12" type="highway.motorway_link" spreadType="center" shape="6977.97,20554.39 6914.96,20613.73 6882.57,20659.50 6867.32,20675.10 6840.07,20698.61 6808.92,20726.15">
        <lane id="19442635_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="176.13" shape="6935.99,20593.93 6914.96,20613.73 6882.57,20659.50 6867.32,20675.10 6840.07,20698.61 6815.07,20720.71"/>
    </edge>
    <edge id="19591000#0" from="1241356401" to="203433325" priority="12" type="highway.motorway_link" spreadType="center" shape="12467.22,15096.83 12504.31,15054.34 12515.00,15038.84 12523.28,15016.82 12524.03,14992.06 12514.76,14966.35 12497.94,14945.51 12466.68,14926.65 12438.35,14921.28">
        <lane id="19591000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="198.14" shape="12495.44,15064.50 12504.31,15054.34 12515.00,15038.84 12523.28,15016.82 12524.03,14992.06 12514.76,14966.35 12497.94,14945.51 12466.68,14926.65 12440.24,14921.64"/>
    </edge>
    <edge id="19591000#1" from="203433325" to="203433320" priority="12" type="highway.motorway_link" spreadType="center" shape="12438.35,14921.28 12409.51,14931.28 12390.51,14944.85 12372.78,14970.55">
        <lane id="19591000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="56.60" shape="12424.61,14926.04 12409.51,14931.28 12390.51,14944.85 12380.71,14959.06"/>
    </edge>
    <edge id="19591003" from="203433325" to="203433363" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="19591003_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="46.38" shape="12423.87,14922.58 12377.67,14926.73"/>
    </edge>
    <edge id="19591150" from="203434375" to="203434370" priority="12" type="highway.motorway_link" spreadType="center" shape="12781.98,14879.69 12663.02,15002.96 12610.89,15075.86 12442.83,15346.14 12412.74,15361.66">
        <lane id="19591150_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="545.06" shape="12741.11,14922.04 12663.02,15002.96 12610.89,15075.86 12442.83,15346.14 12420.86,15357.47"/>
    </edge>
    <edge id="19591627#0" from="203505448" to="203439585" priority="12" type="highway.motorway_link" spreadType="center" shape="18333.86,8620.63 18312.59,8600.95 18296.38,8594.67 18282.64,8593.77 18264.59,8599.63">
        <lane id="19591627#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="47.40" shape="18319.95,8607.76 18312.59,8600.95 18296.38,8594.67 18282.64,8593.77 18276.73,8595.69"/>
    </edge>
    <edge id="19591627#1" from="203439585" to="203439574" priority="12" type="highway.motorway_link" spreadType="center" shape="18264.59,8599.63 18105.05,8714.62 18076.50,8736.34 17967.41,8846.26 17932.16,8871.86">
        <lane id="19591627#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="388.69" shape="18263.17,8600.65 18105.05,8714.62 18076.50,8736.34 17967.41,8846.26 17964.95,8848.05"/>
    </edge>
    <edge id="19592273#0" from="203448111" to="203448121" priority="12" type="highway.motorway_link" spreadType="center" shape="14442.86,12771.30 14481.53,12793.41 14502.32,12799.61 14520.43,12798.29 14557.28,12778.18">
        <lane id="19592273#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="70.81" shape="14485.21,12794.51 14502.32,12799.61 14520.43,12798.29 14550.97,12781.62"/>
    </edge>
    <edge id="19592273#1" from="203448121" to="1844879421" priority="12" type="highway.motorway_link" spreadType="center" shape="14557.28,12778.18 14579.94,12751.58 14600.95,12728.21 14629.79,12715.45 14732.11,12685.65 14788.33,12658.98 14816.63,12632.39 14840.90,12604.44 14932.96,12450.18 14986.78,12368.77">
        <lane id="19592273#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="616.65" shape="14558.44,12776.81 14579.94,12751.58 14600.95,12728.21 14629.79,12715.45 14732.11,12685.65 14788.33,12658.98 14816.63,12632.39 14840.90,12604.44 14932.96,12450.18 14986.04,12369.89"/>
    </edge>
    <edge id="19592274#0" from="1241355410" to="203448150" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="19592274#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="17.26" shape="14528.90,12849.23 14528.93,12831.97"/>
    </edge>
    <edge id="19592274#1" from="203448150" to="203448121" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="19592274#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="46.38" shape="14530.53,12824.60 14553.69,12784.41"/>
    </edge>
    <edge id="19592287#0" from="203448348" to="203448329" priority="12" type="highway.motorway_link" spreadType="center" shape="14933.01,12512.00 14894.81,12603.49 14871.12,12680.01 14872.19,12746.37 14886.99,12820.31 14911.55,12896.05 14913.25,12920.46">
        <lane id="19592287#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="351.35" shape="14905.30,12578.36 14894.81,12603.49 14871.12,12680.01 14872.19,12746.37 14886.99,12820.31 14911.55,12896.05 14913.12,12918.62"/>
    </edge>
    <edge id="19592287#1" from="203448329" to="203448312" priority="12" type="highway.motorway_link" spreadType="center" shape="14913.25,12920.46 14917.12,12941.32 14929.87,12995.06 14940.56,13024.84 14969.33,13050.07 15015.81,13074.66">
        <lane id="19592287#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="165.82" shape="14914.58,12927.62 14917.12,12941.32 14929.87,12995.06 14940.56,13024.84 14969.33,13050.07 14992.97,13062.58"/>
    </edge>
    <edge id="19593892#0" from="1241354554" to="1844867715" priority="12" type="highway.motorway_link" spreadType="center" shape="14863.99,13045.43 14841.12,13092.37 14818.33,13118.26 14770.81,13145.41">
        <lane id="19593892#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="112.19" shape="14861.88,13049.77 14841.12,13092.37 14818.33,13118.26 14792.01,13133.30"/>
    </edge>
    <edge id="19593892#1" from="1844867715" to="203464511" priority="12" type="highway.motorway_link" spreadType="center" shape="14770.81,13145.41 14661.41,13181.86 14603.20,13200.17 14530.90,13230.87 14499.79,13251.98 14455.93,13296.11 14411.16,13341.48 14383.01,13367.97">
        <lane id="19593892#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="392.00" shape="14769.24,13145.93 14661.41,13181.86 14603.20,13200.17 14530.90,13230.87 14499.79,13251.98 14455.93,13296.11 14428.56,13323.85"/>
    </edge>
    <edge id="19593901#0" from="203448329" to="203464602" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="19593901#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="100.41" shape="14910.71,12927.28 14875.63,13021.36"/>
    </edge>
    <edge id="19593901#1" from="203464602" to="1241354554" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="19593901#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="12.17" shape="14871.74,13030.22 14866.21,13041.06"/>
    </edge>
    <edge id="19596001#0" from="203491134" to="203464602" priority="11" type="highway.trunk" spreadType="center" shape="14720.97,12952.86 14776.47,12983.70 14873.94,13025.89">
        <lane id="19596001#0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="166.26" shape="14721.89,12951.48 14777.20,12982.22 14871.56,13023.06"/>
        <lane id="19596001#0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="166.26" shape="14720.29,12954.37 14775.74,12985.18 14870.25,13026.09"/>
    </edge>
    <edge id="19596001#1" from="203464602" to="203448312" priority="11" type="highway.trunk" spreadType="center" shape="14873.94,13025.89 14950.87,13055.47 15015.81,13074.66">
        <lane id="19596001#1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="121.40" shape="14877.39,13025.45 14951.40,13053.91 14991.66,13065.80"/>
        <lane id="19596001#1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="121.40" shape="14876.21,13028.53 14950.34,13057.03 14990.72,13068.97"/>
    </edge>
    <edge id="19603466#0" from="203574939" to="203448348" priority="13" type="highway.motorway" spreadType="center" shape="15132.02,12146.50 15037.32,12319.34 14933.01,12512.00">
        <lane id="19603466#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="463.43" shape="15136.29,12149.01 15041.67,12321.71 14914.79,12556.05"/>
        <lane id="19603466#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="463.43" shape="15133.40,12147.42 15038.77,12320.13 14911.89,12554.47"/>
        <lane id="19603466#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="463.43" shape="15130.50,12145.84 15035.87,12318.55 14908.99,12552.90"/>
        <lane id="19603466#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="463.43" shape="15127.61,12144.25 15032.97,12316.97 14906.09,12551.33"/>
    </edge>
    <edge id="19603466#1" from="203448348" to="203448351" priority="13" type="highway.motorway" spreadType="center">
        <lane id="19603466#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="43.80" shape="14902.27,12576.89 14880.84,12615.09"/>
        <lane id="19603466#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="43.80" shape="14899.40,12575.27 14877.96,12613.47"/>
        <lane id="19603466#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="43.80" shape="14896.52,12573.66 14875.08,12611.86"/>
        <lane id="19603466#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="43.80" shape="14893.64,12572.04 14872.20,12610.24"/>
    </edge>
    <edge id="19603480" from="203448351" to="203464511" priority="13" type="highway.motorway" spreadType="center" shape="14876.45,12612.79 14793.45,12765.41 14718.31,12896.20 14656.05,12998.35 14559.60,13139.95 14498.68,13222.00 14383.01,13367.97">
        <lane id="19603480_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="840.70" shape="14880.73,12615.28 14797.77,12767.83 14722.57,12898.72 14660.21,13001.03 14563.63,13142.82 14502.61,13225.01 14426.09,13321.58"/>
        <lane id="19603480_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="840.70" shape="14877.83,12613.71 14794.89,12766.22 14719.73,12897.04 14657.44,12999.24 14560.94,13140.91 14499.99,13223.00 14423.50,13319.53"/>
        <lane id="19603480_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="840.70" shape="14874.93,12612.13 14792.01,12764.60 14716.89,12895.36 14654.66,12997.46 14558.26,13138.99 14497.37,13221.00 14420.91,13317.48"/>
        <lane id="19603480_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="840.70" shape="14872.03,12610.55 14789.13,12762.99 14714.05,12893.68 14651.89,12995.67 14555.57,13137.08 14494.75,13218.99 14418.33,13315.43"/>
    </edge>
    <edge id="240000838#40" from="1241356304" to="1844879453" priority="7" type="highway.secondary">
        <lane id="240000838#40_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="51.93" shape="12358.91,14794.64 12363.83,14846.34"/>
    </edge>
    <edge id="246744934#0" from="1844879453" to="1913883938" priority="7" type="highway.secondary">
        <lane id="246744934#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="31.10" shape="12369.49,14871.73 12372.35,14902.69"/>
        <lane id="246744934#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="31.10" shape="12366.20,14872.03 12369.06,14903.00"/>
    </edge>
    <edge id="246744934#1" from="1913883938" to="203433363" priority="7" type="highway.secondary">
        <lane id="246744934#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.12" shape="12372.92,14908.87 12374.31,14923.92"/>
        <lane id="246744934#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="15.12" shape="12369.63,14909.17 12371.02,14924.23"/>
    </edge>
    <edge id="246744934#2" from="203433363" to="203433320" priority="7" type="highway.secondary">
        <lane id="246744934#2_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.01" shape="12374.81,14930.07 12376.83,14958.00"/>
        <lane id="246744934#2_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="28.01" shape="12371.52,14930.31 12373.54,14958.24"/>
    </edge>
    <edge id="277208926" from="202192538" to="202192528" priority="12" type="highway.motorway_link" spreadType="center" shape="6808.92,20726.15 6776.05,20753.73 6766.29,20761.62 6755.52,20768.01 6739.95,20774.24 6651.99,20800.77 6593.49,20824.93">
        <lane id="277208926_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="194.05" shape="6802.39,20731.63 6776.05,20753.73 6766.29,20761.62 6755.52,20768.01 6739.95,20774.24 6651.99,20800.77 6628.01,20810.67"/>
    </edge>
    <edge id="277208927#0" from="202186124" to="1241354761" priority="12" type="highway.motorway_link" spreadType="center" shape="6692.70,20651.10 6716.48,20619.78 6720.74,20616.63">
        <lane id="277208927#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="29.20" shape="6697.87,20644.30 6715.53,20621.04"/>
    </edge>
    <edge id="277208927#1" from="1241354761" to="202186134" priority="12" type="highway.motorway_link" spreadType="center" shape="6720.74,20616.63 6768.99,20612.95 6807.09,20608.05 6841.49,20598.09 6871.64,20583.87 6913.15,20556.85 7084.23,20440.26 7128.64,20419.78">
        <lane id="277208927#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="414.83" shape="6722.69,20616.48 6768.99,20612.95 6807.09,20608.05 6841.49,20598.09 6871.64,20583.87 6913.15,20556.85 7084.23,20440.26 7088.11,20438.47"/>
    </edge>
    <edge id="27828382#0" from="203575298" to="1913883944" priority="13" type="highway.motorway" spreadType="center" shape="10979.18,16482.69 10703.75,16784.51 10494.66,17013.23">
        <lane id="27828382#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="716.84" shape="10982.74,16486.14 10707.40,16787.85 10499.33,17015.46"/>
        <lane id="27828382#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="716.84" shape="10980.30,16483.91 10704.97,16785.62 10496.89,17013.24"/>
        <lane id="27828382#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="716.84" shape="10977.86,16481.69 10702.53,16783.40 10494.45,17011.01"/>
        <lane id="27828382#0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="716.84" shape="10975.42,16479.46 10700.10,16781.17 10492.02,17008.78"/>
    </edge>
    <edge id="27828382#1" from="1913883944" to="1913884051" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27828382#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="952.64" shape="10497.30,17017.67 9854.92,17721.46"/>
        <lane id="27828382#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="952.64" shape="10494.87,17015.45 9852.59,17719.12"/>
        <lane id="27828382#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="952.64" shape="10492.43,17013.23 9850.26,17716.77"/>
        <lane id="27828382#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="952.64" shape="10489.99,17011.00 9847.93,17714.43"/>
    </edge>
    <edge id="27828382#2" from="1913884051" to="202177572" priority="13" type="highway.motorway" spreadType="center" shape="9850.45,17719.01 9056.49,18588.43 8514.02,19183.08 8061.26,19679.13 7870.93,19885.77">
        <lane id="27828382#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2995.58" shape="9853.13,17723.41 9060.15,18591.77 8517.68,19186.42 8064.91,19682.48 7832.45,19934.85"/>
        <lane id="27828382#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2995.58" shape="9850.70,17721.19 9057.71,18589.54 8515.24,19184.19 8062.48,19680.25 7830.03,19932.61"/>
        <lane id="27828382#2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2995.58" shape="9848.26,17718.96 9055.27,18587.32 8512.80,19181.97 8060.04,19678.01 7827.60,19930.38"/>
        <lane id="27828382#2_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2995.58" shape="9845.82,17716.74 9052.83,18585.09 8510.36,19179.74 8057.61,19675.78 7825.17,19928.14"/>
    </edge>
    <edge id="27828382#3" from="202177572" to="202185444" priority="13" type="highway.motorway" spreadType="center" shape="7870.93,19885.77 7821.22,19934.19 7758.31,19990.98 7698.42,20040.02 7638.99,20083.15 7536.91,20156.47 7449.57,20218.34 7373.40,20272.44">
        <lane id="27828382#3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="500.96" shape="7827.70,19934.79 7824.61,19937.80 7761.54,19994.73 7701.44,20043.94 7641.89,20087.16 7539.78,20160.50 7452.43,20222.38 7429.26,20238.84"/>
        <lane id="27828382#3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="500.96" shape="7825.40,19932.42 7822.35,19935.39 7759.39,19992.23 7699.43,20041.33 7639.96,20084.49 7537.87,20157.81 7450.52,20219.69 7427.35,20236.15"/>
        <lane id="27828382#3_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="500.96" shape="7823.10,19930.06 7820.09,19932.99 7757.23,19989.73 7697.41,20038.71 7638.02,20081.81 7535.95,20155.13 7448.62,20216.99 7425.44,20233.46"/>
        <lane id="27828382#3_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="500.96" shape="7820.79,19927.70 7817.83,19930.58 7755.08,19987.23 7695.40,20036.10 7636.09,20079.14 7534.04,20152.44 7446.71,20214.30 7423.53,20230.77"/>
    </edge>
    <edge id="27828382#4" from="202185444" to="202192541" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27828382#4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="556.57" shape="7405.87,20255.37 6952.70,20578.49"/>
        <lane id="27828382#4_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="556.57" shape="7403.95,20252.68 6950.79,20575.80"/>
        <lane id="27828382#4_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="556.57" shape="7402.04,20249.99 6948.87,20573.11"/>
        <lane id="27828382#4_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="556.57" shape="7400.12,20247.31 6946.95,20570.43"/>
    </edge>
    <edge id="27828382#5" from="202192541" to="306535021" priority="13" type="highway.motorway" spreadType="center">
        <lane id="27828382#5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.58" shape="6933.84,20591.28 6798.13,20686.15"/>
        <lane id="27828382#5_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.58" shape="6931.95,20588.58 6796.24,20683.45"/>
        <lane id="27828382#5_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.58" shape="6930.06,20585.87 6794.35,20680.74"/>
        <lane id="27828382#5_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="165.58" shape="6928.16,20583.17 6792.46,20678.04"/>
    </edge>
    <edge id="373354004#12" from="202258994" to="1913922187" priority="9" type="highway.primary">
        <lane id="373354004#12_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="61.59" shape="6535.83,20626.43 6597.41,20625.44"/>
        <lane id="373354004#12_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="61.59" shape="6535.88,20629.73 6597.46,20628.74"/>
    </edge>
    <edge id="373354004#13" from="1913922187" to="202186124" priority="9" type="highway.primary" shape="6556.95,20631.04 6580.86,20632.02 6611.82,20634.53 6654.56,20640.92 6692.70,20651.10">
        <lane id="373354004#13_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="85.55" shape="6600.92,20628.68 6612.39,20629.61 6655.57,20636.07 6685.28,20644.00"/>
        <lane id="373354004#13_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="85.55" shape="6600.78,20631.98 6612.01,20632.89 6654.90,20639.30 6684.43,20647.18"/>
    </edge>
    <edge id="41209660#0" from="203505444" to="503511124" priority="11" type="highway.trunk" spreadType="center" shape="18307.45,8564.67 18357.69,8620.60">
        <lane id="41209660#0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="70.90" shape="18311.47,8566.67 18358.84,8619.41"/>
        <lane id="41209660#0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="70.90" shape="18309.00,8568.86 18356.39,8621.62"/>
    </edge>
    <edge id="41209660#1" from="503511124" to="7003002109" priority="11" type="highway.trunk" spreadType="center">
        <lane id="41209660#1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="82.96" shape="18359.03,8619.63 18412.13,8683.37"/>
        <lane id="41209660#1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="82.96" shape="18356.50,8621.74 18409.59,8685.49"/>
    </edge>
    <edge id="41209661" from="1241355371" to="203505444" priority="12" type="highway.motorway_link" spreadType="center" shape="18511.55,8233.94 18479.52,8287.48 18452.51,8328.60 18355.44,8493.75 18314.31,8557.26 18305.10,8566.98">
        <lane id="41209661_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="341.00" shape="18489.59,8270.64 18479.52,8287.48 18452.51,8328.60 18355.44,8493.75 18314.31,8557.26 18310.90,8560.86"/>
    </edge>
    <edge id="41209666" from="1844879381" to="203453538" priority="12" type="highway.motorway_link" spreadType="center" shape="17956.36,8758.56 18018.28,8668.19 18059.92,8607.48 18180.04,8397.76">
        <lane id="41209666_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="356.89" shape="17989.48,8710.22 18018.28,8668.19 18059.92,8607.48 18175.39,8405.88"/>
    </edge>
    <edge id="41888573" from="1844867719" to="1241354459" priority="12" type="highway.motorway_link" spreadType="center" shape="14352.23,13374.26 14421.35,13250.79 14434.87,13210.40 14441.60,13179.54 14445.67,13140.19 14444.55,13104.51 14442.71,13064.04 14443.87,13028.90 14451.73,12994.67 14487.98,12906.97 14494.65,12878.34 14492.39,12853.94 14466.47,12812.87">
        <lane id="41888573_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="535.20" shape="14379.12,13326.23 14421.35,13250.79 14434.87,13210.40 14441.60,13179.54 14445.67,13140.19 14444.55,13104.51 14442.71,13064.04 14443.87,13028.90 14451.73,12994.67 14487.98,12906.97 14494.65,12878.34 14492.39,12853.94 14471.19,12820.35"/>
    </edge>
    <edge id="437517618#9" from="1913884047" to="1913884026" priority="7" type="highway.secondary">
        <lane id="437517618#9_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.19" shape="10266.05,17411.68 10264.24,17404.77"/>
        <lane id="437517618#9_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="7.19" shape="10269.26,17410.94 10267.43,17403.94"/>
    </edge>
    <edge id="561350062" from="203505444" to="203439585" priority="12" type="highway.motorway_link" spreadType="center" shape="18305.10,8566.98 18294.09,8579.61 18264.59,8599.63">
        <lane id="561350062_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="30.77" shape="18299.27,8573.67 18294.09,8579.61 18275.15,8592.47"/>
    </edge>
    <edge id="561350063" from="203453538" to="503511149" priority="12" type="highway.motorway_link" spreadType="center" shape="18180.04,8397.76 18373.00,8273.10 18412.56,8236.69 18507.59,8151.72">
        <lane id="561350063_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="330.42" shape="18186.90,8393.33 18373.00,8273.10 18412.56,8236.69 18453.63,8199.97"/>
    </edge>
    <edge id="579607523" from="1913883980" to="1913883946" priority="12" type="highway.motorway_link" spreadType="center" shape="10179.69,17199.75 10200.90,17147.50 10207.48,17115.51 10210.61,17102.29">
        <lane id="579607523_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="70.03" shape="10186.67,17182.56 10200.90,17147.50 10207.39,17115.96"/>
    </edge>
    <edge id="579664791" from="5550966522" to="202186124" priority="12" type="highway.motorway_link" spreadType="center">
        <lane id="579664791_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="78.28" shape="6640.07,20722.27 6684.24,20657.63"/>
        <lane id="579664791_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="78.28" shape="6642.79,20724.13 6686.96,20659.50"/>
        <lane id="579664791_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="78.28" shape="6645.52,20725.99 6689.69,20661.36"/>
    </edge>
    <edge id="634155175" from="202192528" to="202477466" priority="13" type="highway.motorway" spreadType="center">
        <lane id="634155175_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="981.29" shape="6612.57,20817.46 5812.36,21385.43"/>
        <lane id="634155175_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="981.29" shape="6610.66,20814.77 5810.45,21382.74"/>
        <lane id="634155175_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="981.29" shape="6608.75,20812.07 5808.54,21380.05"/>
        <lane id="634155175_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="981.29" shape="6606.84,20809.38 5806.63,21377.36"/>
    </edge>
    <edge id="634155178#0" from="202192538" to="1241357374" priority="9" type="highway.primary">
        <lane id="634155178#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="60.11" shape="6815.00,20725.09 6858.58,20766.49"/>
        <lane id="634155178#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="60.11" shape="6812.72,20727.49 6856.31,20768.88"/>
    </edge>
    <edge id="634155182" from="202186124" to="7134819699" priority="9" type="highway.primary" shape="6692.70,20651.10 6712.75,20660.49 6726.03,20666.72 6758.13,20687.09 6783.60,20706.14 6796.14,20716.04">
        <lane id="634155182_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="117.82" shape="6699.69,20648.91 6714.85,20656.01 6728.42,20662.37 6760.94,20683.01 6786.62,20702.21 6799.09,20712.06"/>
        <lane id="634155182_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="117.82" shape="6698.29,20651.89 6713.45,20659.00 6726.83,20665.27 6759.07,20685.73 6784.61,20704.83 6797.04,20714.65"/>
    </edge>
    <edge id="634155184" from="202186118" to="306535019" priority="13" type="highway.motorway" spreadType="center">
        <lane id="634155184_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="172.63" shape="6592.95,20795.66 6734.14,20696.34"/>
        <lane id="634155184_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="172.63" shape="6594.85,20798.36 6736.04,20699.04"/>
        <lane id="634155184_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="172.63" shape="6596.75,20801.06 6737.94,20701.73"/>
        <lane id="634155184_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="172.63" shape="6598.65,20803.76 6739.84,20704.43"/>
    </edge>
    <edge id="635462233" from="203433320" to="203502847" priority="7" type="highway.secondary">
        <lane id="635462233_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="170.53" shape="12377.35,14966.28 12393.36,15136.06"/>
        <lane id="635462233_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="170.53" shape="12374.06,14966.59 12390.08,15136.37"/>
    </edge>
    <edge id="635462234" from="202476620" to="1241356401" priority="13" type="highway.motorway" spreadType="center" shape="10942.46,16491.48 11196.27,16212.02 11443.92,15942.75 11507.30,15877.38 11568.92,15817.57 11641.37,15749.65 11698.24,15699.19 11777.85,15632.33 11851.14,15574.12 12043.73,15424.58 12243.49,15270.55 12467.22,15096.83">
        <lane id="635462234_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2096.04" shape="10938.90,16488.04 11192.62,16208.68 11440.32,15939.35 11503.80,15873.88 11565.50,15813.99 11638.03,15745.99 11695.01,15695.44 11774.72,15628.50 11848.08,15570.23 12040.70,15420.67 12240.46,15266.64 12482.89,15078.39"/>
        <lane id="635462234_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2096.04" shape="10941.34,16490.26 11195.05,16210.91 11442.72,15941.62 11506.13,15876.21 11567.78,15816.38 11640.26,15748.43 11697.16,15697.94 11776.81,15631.05 11850.12,15572.82 12042.72,15423.28 12242.48,15269.25 12484.92,15081.00"/>
        <lane id="635462234_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2096.04" shape="10943.78,16492.48 11197.49,16213.13 11445.12,15943.88 11508.47,15878.55 11570.06,15818.76 11642.48,15750.87 11699.32,15700.44 11778.89,15633.61 11852.16,15575.42 12044.74,15425.88 12244.50,15271.85 12486.94,15083.61"/>
        <lane id="635462234_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="2096.04" shape="10946.23,16494.70 11199.92,16215.36 11447.52,15946.15 11510.80,15880.88 11572.34,15821.15 11644.71,15753.31 11701.47,15702.94 11780.98,15636.16 11854.20,15578.01 12046.76,15428.49 12246.52,15274.46 12488.96,15086.21"/>
    </edge>
    <edge id="635462235" from="203434361" to="1844879476" priority="13" type="highway.motorway" spreadType="center" shape="11973.03,15506.64 11840.28,15609.22 11747.20,15685.39 11652.27,15767.70 11591.01,15825.38 11550.29,15864.62">
        <lane id="635462235_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="604.89" shape="12016.15,15479.58 11843.36,15613.09 11750.39,15689.18 11655.59,15771.37 11594.42,15828.96 11553.83,15868.08"/>
        <lane id="635462235_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="604.89" shape="12014.13,15476.96 11841.31,15610.51 11748.26,15686.65 11653.38,15768.92 11592.15,15826.57 11551.54,15865.70"/>
        <lane id="635462235_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="604.89" shape="12012.11,15474.35 11839.25,15607.93 11746.14,15684.13 11651.16,15766.48 11589.87,15824.19 11549.25,15863.33"/>
        <lane id="635462235_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="31.29" length="604.89" shape="12010.10,15471.74 11837.20,15605.35 11744.01,15681.60 11648.95,15764.03 11587.60,15821.80 11546.96,15860.95"/>
    </edge>
    <edge id="635462236" from="1241355485" to="203434370" priority="7" type="highway.secondary">
        <lane id="635462236_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="156.32" shape="12400.29,15200.00 12417.05,15355.42"/>
        <lane id="635462236_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="156.32" shape="12397.01,15200.35 12413.76,15355.77"/>
    </edge>
    <edge id="683657785#0" from="202300823" to="6403575874" priority="7" type="highway.secondary" spreadType="center" shape="10194.79,16996.73 10198.02,17001.30 10200.21,17011.06 10210.38,17058.14 10215.34,17082.01 10220.68,17108.00 10222.58,17117.33">
        <lane id="683657785#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="84.21" shape="10206.56,17032.63 10211.99,17057.80 10216.96,17081.68 10222.30,17107.67 10223.94,17115.73"/>
        <lane id="683657785#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="84.21" shape="10203.62,17034.64 10208.77,17058.48 10213.72,17082.34 10219.06,17108.33 10220.71,17116.39"/>
    </edge>
    <edge id="683657785#1" from="6403575874" to="202226927" priority="7" type="highway.secondary" spreadType="center" shape="10222.58,17117.33 10229.70,17152.37 10225.88,17160.64">
        <lane id="683657785#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.21" shape="10225.30,17122.41 10231.42,17152.57 10229.95,17155.77"/>
        <lane id="683657785#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.21" shape="10222.06,17123.07 10227.98,17152.17 10226.95,17154.38"/>
    </edge>
    <edge id="683657786#0" from="202226927" to="1913883961" priority="12" type="highway.motorway_link" spreadType="center" shape="10225.88,17160.64 10249.04,17154.99 10284.59,17140.26">
        <lane id="683657786#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="43.18" shape="10233.59,17158.76 10249.04,17154.99 10274.24,17144.55"/>
    </edge>
    <edge id="683657786#1" from="1913883961" to="1913883940" priority="12" type="highway.motorway_link" spreadType="center" shape="10284.59,17140.26 10314.80,17123.26 10350.96,17097.04 10384.04,17069.12 10474.81,16982.53 10662.30,16798.81">
        <lane id="683657786#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="507.28" shape="10286.21,17139.35 10314.80,17123.26 10350.96,17097.04 10384.04,17069.12 10474.81,16982.53 10661.29,16799.80"/>
    </edge>
    <edge id="683657787#0" from="202226927" to="1913883946" priority="7" type="highway.secondary" spreadType="center" shape="10225.88,17160.64 10218.80,17155.82 10211.03,17104.80 10210.61,17102.29">
        <lane id="683657787#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="42.46" shape="10219.52,17158.30 10217.28,17156.78 10211.08,17116.09"/>
        <lane id="683657787#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="42.46" shape="10221.37,17155.58 10220.32,17154.86 10214.34,17115.54"/>
    </edge>
    <edge id="683657787#1" from="1913883946" to="202300823" priority="7" type="highway.secondary" spreadType="center" shape="10210.61,17102.29 10205.22,17070.14 10192.73,17002.07 10194.79,16996.73">
        <lane id="683657787#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="71.03" shape="10209.33,17104.63 10203.59,17070.43 10196.87,17033.78"/>
        <lane id="683657787#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="71.03" shape="10212.58,17104.08 10206.85,17069.85 10200.45,17035.02"/>
    </edge>
    <edge id="702197045#0" from="7003002108" to="203505448" priority="11" type="highway.trunk" spreadType="center" shape="18396.00,8697.60 18374.57,8672.64 18333.86,8620.63">
        <lane id="702197045#0_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="107.54" shape="18394.75,8698.67 18373.29,8673.69 18327.27,8614.88"/>
        <lane id="702197045#0_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="107.54" shape="18397.25,8696.53 18375.85,8671.59 18329.86,8612.85"/>
    </edge>
    <edge id="702197045#1" from="203505448" to="203505444" priority="11" type="highway.trunk" spreadType="center" shape="18333.86,8620.63 18302.19,8568.54">
        <lane id="702197045#1_0" index="0" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="37.40" shape="18322.72,8605.49 18303.45,8573.79"/>
        <lane id="702197045#1_1" index="1" disallow="tram rail_urban rail rail_electric bicycle pedestrian ship" speed="27.78" length="37.40" shape="18325.54,8603.78 18305.96,8571.57"/>
    </edge>
    <edge id="743244154#0" from="1913884026" to="202229773" priority="7" type="highway.secondary">
        <lane id="743244154#0_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.58" shape="10263.55,17397.25 10257.87,17364.15"/>
        <lane id="743244154#0_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="33.58" shape="10266.80,17396.69 10261.12,17363.59"/>
    </edge>
    <edge id="743244154#1" from="202229773" to="518264526" priority="7" type="highway.secondary">
        <lane id="743244154#1_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.48" shape="10256.71,17357.32 10250.60,17321.35"/>
        <lane id="743244154#1_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="36.48" shape="10259.96,17356.76 10253.85,17320.80"/>
    </edge>
    <edge id="763526298" from="7134819699" to="202192538" priority="9" type="highway.primary">
        <lane id="763526298_0" index="0" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.66" shape="6799.33,20712.25 6808.47,20719.49"/>
        <lane id="763526298_1" index="1" disallow="tram rail_urban rail rail_electric ship" speed="27.78" length="11.66" shape="6797.28,20714.84 6806.43,20722.07"/>
    </edge>

    <tlLogic id="1913883938" type="static" programID="0" offset="0">
        <phase duration="72" state="GGggGGGg"/>
        <phase duration="6" state="yyggyyyg"/>
        <phase duration="6" state="rrGGrrrG"/>
        <phase duration="6" state="rryyrrry"/>
    </tlLogic>
    <tlLogic id="203433363" type="static" programID="0" offset="0">
        <phase duration="39" state="GGgrrGGg"/>
        <phase duration="6" state="yyyrryyy"/>
        <phase duration="39" state="rrrGGrrr"/>
        <phase duration="6" state="rrryyrrr"/>
    </tlLogic>
    <tlLogic id="203434370" type="static" programID="0" offset="0">
        <phase duration="39" state="GGGrr"/>
        <phase duration="6" state="yyyrr"/>
        <phase duration="39" state="rrrGG"/>
        <phase duration="6" state="rrryy"/>
    </tlLogic>

    <junction id="1241354459" type="dead_end" x="14466.47" y="12812.87" incLanes="41888573_0 111322763#0_0" intLanes="" shape="14469.84,12821.21 14472.55,12819.50 14473.00,12819.05 14474.75,12816.37"/>
    <junction id="1241354554" type="priority" x="14863.99" y="13045.43" incLanes="108269525#1_0 108269525#1_1 19593901#1_0" intLanes=":1241354554_0_0 :1241354554_1_0 :1241354554_1_1 :1241354554_3_0 :1241354554_4_0" shape="14865.91,13049.71 14868.35,13043.69 14867.64,13041.79 14864.79,13040.34 14862.30,13041.16 14859.72,13047.12 14860.44,13049.07 14863.32,13050.47">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="0"/>
        <request index="3" response="00000" foes="00111" cont="0"/>
        <request index="4" response="00000" foes="00110" cont="0"/>
    </junction>
    <junction id="1241354682" type="priority" x="8129.72" y="19572.76" incLanes="108162413_0 108161914#2_0 108161914#2_1 108161914#2_2 108161914#2_3" intLanes=":1241354682_0_0 :1241354682_0_1 :1241354682_2_0 :1241354682_2_1 :1241354682_2_2 :1241354682_2_3" shape="8124.68,19588.10 8114.96,19579.31 8103.34,19586.84 8104.99,19589.58 8105.27,19589.92 8114.96,19598.73">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="1241354761" type="priority" x="6720.74" y="20616.63" incLanes="180935178_0 277208927#0_0" intLanes=":1241354761_0_0 :1241354761_1_0" shape="6722.82,20618.08 6722.57,20614.89 6713.78,20615.43 6713.97,20618.63 6714.53,20619.70 6716.52,20622.37">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1241354864" type="dead_end" x="15048.64" y="13106.90" incLanes="" intLanes="" shape="15025.44,13096.94 15023.66,13103.19 15023.61,13103.49 15023.38,13106.68"/>
    <junction id="1241354935" type="priority" x="7648.33" y="20011.17" incLanes="108162000_0" intLanes=":1241354935_0_0" shape="7646.74,20011.35 7649.92,20010.99 7646.74,20011.35">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1241355114" type="priority" x="14704.94" y="12969.27" incLanes="108269525#2_0 108269525#2_1" intLanes=":1241355114_0_0 :1241355114_0_1" shape="14703.54,12972.20 14706.58,12966.46 14706.48,12966.41 14703.17,12972.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1241355233" type="priority" x="7658.17" y="20099.10" incLanes="108162324_0" intLanes=":1241355233_0_0" shape="7656.59,20099.39 7659.78,20099.09 7659.74,20098.78 7656.56,20099.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1241355254" type="priority" x="10235.69" y="17223.11" incLanes="-108162433_0 -108162433_1 111475251_0 111475251_1" intLanes=":1241355254_0_0 :1241355254_0_1 :1241355254_6_0 :1241355254_3_0 :1241355254_3_1 :1241355254_7_0" shape="10229.30,17224.54 10242.13,17221.93 10229.20,17224.00">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="1241355371" type="priority" x="18511.55" y="8233.94" incLanes="173720365#0_0 173720365#0_1 173720365#0_2 173720365#0_3" intLanes=":1241355371_0_0 :1241355371_1_0 :1241355371_1_1 :1241355371_1_2 :1241355371_1_3" shape="18501.07,8255.16 18491.39,8246.33 18478.28,8260.84 18487.98,8269.65 18488.22,8269.82 18490.96,8271.47">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1241355386" type="priority" x="14635.91" y="12928.44" incLanes="108162005_0 108162005_1" intLanes=":1241355386_0_0 :1241355386_0_1" shape="14634.36,12931.30 14637.67,12925.71 14633.95,12931.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1241355409" type="priority" x="7567.51" y="20469.76" incLanes="108162337_0" intLanes=":1241355409_0_0" shape="7569.03,20470.29 7566.11,20468.96 7566.00,20469.21 7568.89,20470.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1241355410" type="priority" x="14528.89" y="12853.68" incLanes="108162496_0 108162496_1" intLanes=":1241355410_0_0 :1241355410_1_0" shape="14528.00,12857.02 14531.73,12851.70 14530.50,12849.23 14527.30,12849.23 14526.04,12849.91 14524.29,12852.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1241355485" type="priority" x="12395.35" y="15200.38" incLanes="-635462236_0 -635462236_1 159936721_0 159936721_1" intLanes=":1241355485_0_0 :1241355485_0_1 :1241355485_6_0 :1241355485_3_0 :1241355485_3_1 :1241355485_7_0" shape="12388.85,15201.23 12401.88,15199.83 12401.85,15199.53 12388.82,15200.94">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="1241355834" type="dead_end" x="7540.79" y="20526.36" incLanes="108162204_0" intLanes="" shape="7542.24,20527.04 7539.34,20525.68"/>
    <junction id="1241356094" type="priority" x="12920.14" y="14745.56" incLanes="180933392#1_0 173720363#0_0 173720363#0_1 173720363#0_2 173720363#0_3" intLanes=":1241356094_0_0 :1241356094_0_1 :1241356094_2_0 :1241356094_2_1 :1241356094_2_2 :1241356094_2_3" shape="12882.81,14782.65 12874.81,14772.28 12846.27,14790.56 12847.98,14793.26 12848.07,14793.38 12856.11,14803.72">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="1241356304" type="priority" x="12357.27" y="14794.80" incLanes="-240000838#40_0" intLanes=":1241356304_0_0" shape="12357.32,14794.80 12354.03,14795.11 12357.22,14794.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1241356401" type="priority" x="12467.22" y="15096.83" incLanes="635462234_0 635462234_1 635462234_2 635462234_3" intLanes=":1241356401_0_0 :1241356401_1_0 :1241356401_1_1 :1241356401_1_2 :1241356401_1_3" shape="12504.84,15076.15 12496.85,15065.77 12496.65,15065.55 12494.24,15063.45 12481.91,15077.13 12489.94,15087.48">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1241357374" type="priority" x="6855.17" y="20770.08" incLanes="634155178#0_0 634155178#0_1" intLanes=":1241357374_0_0" shape="6855.14,20770.12 6859.68,20765.33 6855.20,20770.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1241357499" type="dead_end" x="7526.37" y="20530.91" incLanes="" intLanes="" shape="7527.82,20531.58 7524.92,20530.24"/>
    <junction id="1837636030" type="dead_end" x="22427.37" y="3890.66" incLanes="173720360_0 173720360_1 173720360_2 173720360_3" intLanes="" shape="22422.53,3886.25 22432.21,3895.07"/>
    <junction id="1837636032" type="dead_end" x="22461.10" y="3908.20" incLanes="" intLanes="" shape="22456.26,3903.79 22465.94,3912.61"/>
    <junction id="1844867707" type="priority" x="14681.22" y="12916.72" incLanes="173720363#2_0 173720363#2_1 173720363#2_2 173720363#2_3" intLanes=":1844867707_0_0 :1844867707_1_0 :1844867707_1_1 :1844867707_1_2 :1844867707_1_3" shape="14721.20,12863.49 14710.00,12856.69 14707.00,12855.38 14692.41,12886.37 14703.53,12893.30">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1844867715" type="priority" x="14770.81" y="13145.41" incLanes="173719161_0 19593892#0_0" intLanes=":1844867715_0_0 :1844867715_1_0" shape="14794.08,13137.84 14792.90,13134.87 14792.81,13134.68 14791.22,13131.91 14768.73,13144.42 14769.74,13147.45">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1844867719" type="priority" x="14352.23" y="13374.26" incLanes="173720363#1_0 173720363#1_1 173720363#1_2 173720363#1_3" intLanes=":1844867719_0_0 :1844867719_1_0 :1844867719_1_1 :1844867719_1_2 :1844867719_1_3" shape="14391.03,13335.20 14380.70,13327.14 14380.51,13327.01 14377.72,13325.45 14365.06,13347.57 14375.32,13355.72">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1844879372" type="priority" x="18552.69" y="8102.06" incLanes="173720354_0 173720354_1 173720354_2 173720354_3" intLanes=":1844879372_0_0 :1844879372_0_1 :1844879372_0_2 :1844879372_0_3" shape="18557.60,8106.40 18547.98,8097.51 18547.74,8097.77 18557.44,8106.57">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1844879374" type="priority" x="18595.35" y="8142.73" incLanes="173720359_0 173720359_1 173720359_2 173720359_3" intLanes=":1844879374_0_0 :1844879374_0_1 :1844879374_0_2 :1844879374_0_3" shape="18600.27,8147.06 18590.63,8138.18 18590.44,8138.39 18600.05,8147.29">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1844879375" type="priority" x="18554.54" y="8186.79" incLanes="173720352_0 173720352_1 173720352_2 173720352_3" intLanes=":1844879375_0_0 :1844879375_0_1 :1844879375_0_2 :1844879375_0_3" shape="18559.45,8191.13 18549.84,8182.23 18549.60,8182.49 18559.28,8191.31">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1844879378" type="priority" x="18275.64" y="8492.03" incLanes="173720365#1_0 173720365#1_1 173720365#1_2 173720365#1_3" intLanes=":1844879378_0_0 :1844879378_0_1 :1844879378_0_2 :1844879378_0_3" shape="18280.57,8496.35 18270.91,8487.49 18270.69,8487.74 18280.39,8496.54">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1844879381" type="priority" x="17956.36" y="8758.56" incLanes="173720358#0_0 173720358#0_1 173720358#0_2 173720358#0_3" intLanes=":1844879381_0_0 :1844879381_1_0 :1844879381_1_1 :1844879381_1_2 :1844879381_1_3" shape="18000.61,8720.12 17990.97,8711.26 17990.80,8711.12 17988.16,8709.31 17975.29,8727.76 17985.02,8736.52">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1844879421" type="priority" x="14986.78" y="12368.77" incLanes="19592273#1_0 173720363#3_0 173720363#3_1 173720363#3_2 173720363#3_3" intLanes=":1844879421_0_0 :1844879421_0_1 :1844879421_2_0 :1844879421_2_1 :1844879421_2_2 :1844879421_2_3" shape="14993.16,12370.76 14981.70,12364.43 14984.71,12369.01 14987.37,12370.77">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="1844879453" type="priority" x="12361.81" y="14842.49" incLanes="-246744934#0_0 -246744934#0_1 240000838#40_0" intLanes=":1844879453_0_0 :1844879453_6_0 :1844879453_2_0 :1844879453_3_0 :1844879453_3_1 :1844879453_7_0" shape="12358.03,14872.79 12371.08,14871.58 12371.49,14871.48 12374.47,14870.31 12365.43,14846.18 12358.96,14846.80">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="1"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000001" foes="000001" cont="1"/>
    </junction>
    <junction id="1844879458" type="priority" x="12417.08" y="14901.45" incLanes="173720376_0 180933392#0_0" intLanes=":1844879458_0_0 :1844879458_1_0" shape="12418.92,14902.88 12418.61,14899.69 12402.80,14897.75 12402.34,14900.92 12402.33,14901.28 12402.64,14904.47">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1844879476" type="priority" x="11550.29" y="15864.62" incLanes="635462235_0 635462235_1 635462235_2 635462235_3" intLanes=":1844879476_0_0 :1844879476_0_1 :1844879476_0_2 :1844879476_0_3" shape="11554.94,15869.23 11545.85,15859.80 11545.55,15860.10 11554.82,15869.35">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1913883938" type="traffic_light" x="12367.71" y="14906.27" incLanes="-246744934#1_0 -246744934#1_1 246744934#0_0 246744934#0_1" intLanes=":1913883938_0_0 :1913883938_0_1 :1913883938_8_0 :1913883938_9_0 :1913883938_4_0 :1913883938_5_0 :1913883938_5_1 :1913883938_10_0" shape="12361.47,14909.92 12374.51,14908.72 12375.89,14907.08 12375.57,14903.89 12373.94,14902.55 12360.90,14903.75">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="01110000" foes="01110000" cont="1"/>
        <request index="3" response="01100000" foes="01100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000000" foes="00001100" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="1"/>
    </junction>
    <junction id="1913883940" type="priority" x="10662.30" y="16798.81" incLanes="683657786#1_0 108161914#4_0 108161914#4_1 108161914#4_2 108161914#4_3" intLanes=":1913883940_0_0 :1913883940_0_1 :1913883940_2_0 :1913883940_2_1 :1913883940_2_2 :1913883940_2_3" shape="10668.10,16802.17 10658.40,16793.36 10660.17,16798.66 10662.41,16800.94">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="1913883944" type="priority" x="10494.66" y="17013.23" incLanes="27828382#0_0 27828382#0_1 27828382#0_2 27828382#0_3" intLanes=":1913883944_0_0 :1913883944_1_0 :1913883944_1_1 :1913883944_1_2 :1913883944_1_3" shape="10500.51,17016.54 10490.84,17007.70 10488.81,17009.92 10498.49,17018.75">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1913883946" type="priority" x="10210.61" y="17102.29" incLanes="683657787#0_0 683657787#0_1 579607523_0" intLanes=":1913883946_0_0 :1913883946_0_1 :1913883946_2_0" shape="10209.50,17116.35 10215.91,17115.28 10214.16,17103.82 10207.75,17104.89 10205.83,17115.59 10208.94,17116.33">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="1913883961" type="priority" x="10284.59" y="17140.26" incLanes="180933386_0 683657786#0_0" intLanes=":1913883961_0_0 :1913883961_1_0" shape="10287.00,17140.74 10285.43,17137.95 10273.31,17139.40 10273.52,17142.59 10273.63,17143.07 10274.86,17146.03">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1913883980" type="priority" x="10179.69" y="17199.75" incLanes="180933400_0" intLanes=":1913883980_0_0 :1913883980_1_0" shape="10191.09,17185.02 10188.40,17183.29 10188.15,17183.16 10185.19,17181.96 10177.59,17200.68 10180.55,17201.88">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1913883984" type="priority" x="10298.02" y="17337.97" incLanes="180933397#0_0" intLanes=":1913883984_0_0 :1913883984_1_0" shape="10300.13,17336.81 10297.11,17335.75 10290.75,17344.11 10293.19,17346.17 10293.71,17346.46 10296.77,17347.41">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1913884005" type="priority" x="10202.25" y="17380.09" incLanes="180933381_0 180933346#1_0" intLanes=":1913884005_0_0 :1913884005_1_0" shape="10218.07,17379.54 10217.40,17376.34 10217.29,17375.79 10216.10,17372.81 10199.90,17379.65 10201.57,17382.38">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1913884026" type="priority" x="10270.81" y="17410.33" incLanes="437517618#9_0 437517618#9_1 -743244154#0_0 -743244154#0_1" intLanes=":1913884026_0_0 :1913884026_1_0 :1913884026_1_1 :1913884026_3_0 :1913884026_3_1" shape="10262.69,17405.18 10275.36,17401.86 10274.88,17395.31 10261.97,17397.52 10261.19,17397.91 10258.87,17400.12">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1913884047" type="priority" x="10275.89" y="17429.73" incLanes="180933397#1_0 -437517618#9_0 -437517618#9_1" intLanes=":1913884047_0_0 :1913884047_1_0 :1913884047_2_0" shape="10280.87,17408.96 10277.72,17408.45 10277.15,17408.67 10264.47,17411.99">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1913884051" type="priority" x="9850.45" y="17719.01" incLanes="180933346#2_0 27828382#1_0 27828382#1_1 27828382#1_2 27828382#1_3" intLanes=":1913884051_0_0 :1913884051_0_1 :1913884051_2_0 :1913884051_2_1 :1913884051_2_2 :1913884051_2_3" shape="9852.60,17719.13 9850.34,17716.86 9844.64,17715.66 9854.31,17724.49">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="1913922187" type="priority" x="6556.95" y="20631.04" incLanes="-373354004#13_0 -373354004#13_1 373354004#12_0 373354004#12_1" intLanes=":1913922187_0_0 :1913922187_0_1 :1913922187_8_0 :1913922187_9_0 :1913922187_4_0 :1913922187_5_0 :1913922187_5_1 :1913922187_10_0" shape="6600.45,20640.18 6600.99,20627.08 6600.98,20626.76 6600.55,20623.59 6597.38,20623.84 6597.60,20636.93">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="01110000" foes="01110000" cont="1"/>
        <request index="3" response="01100000" foes="01100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000000" foes="00001100" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="1"/>
    </junction>
    <junction id="202177572" type="priority" x="7870.93" y="19885.77" incLanes="27828382#2_0 27828382#2_1 27828382#2_2 27828382#2_3" intLanes=":202177572_0_0 :202177572_1_0 :202177572_1_1 :202177572_1_2 :202177572_1_3" shape="7833.63,19935.93 7823.99,19927.06 7819.68,19926.55 7828.82,19935.93 7827.05,19938.62 7829.56,19940.61">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="202177579" type="priority" x="7611.02" y="20340.28" incLanes="108162153_0" intLanes=":202177579_0_0 :202177579_1_0" shape="7619.35,20329.13 7616.59,20327.52 7616.23,20327.37 7613.14,20326.52 7608.91,20341.12 7611.84,20342.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="202185444" type="priority" x="7373.40" y="20272.44" incLanes="19441652_0 27828382#3_0 27828382#3_1 27828382#3_2 27828382#3_3" intLanes=":202185444_0_0 :202185444_0_1 :202185444_2_0 :202185444_2_1 :202185444_2_2 :202185444_2_3" shape="7431.79,20243.13 7430.29,20240.30 7430.19,20240.14 7422.60,20229.46 7399.19,20246.00 7406.80,20256.67">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="202186118" type="priority" x="6566.54" y="20820.29" incLanes="108162303_0 108162303_1 108162303_2 108162303_3" intLanes=":202186118_0_0 :202186118_1_0 :202186118_1_1 :202186118_1_2 :202186118_1_3" shape="6599.57,20805.07 6592.03,20794.35 6591.79,20794.09 6589.40,20791.97 6578.58,20803.71 6586.16,20814.39">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="202186124" type="priority" x="6692.70" y="20651.10" incLanes="-634155182_0 -634155182_1 373354004#13_0 373354004#13_1 579664791_0 579664791_1 579664791_2" intLanes=":202186124_0_0 :202186124_0_1 :202186124_2_0 :202186124_3_0 :202186124_4_0 :202186124_5_0 :202186124_5_1 :202186124_7_0 :202186124_8_0 :202186124_9_0 :202186124_10_0" shape="6694.81,20659.32 6700.37,20647.46 6699.14,20645.26 6696.59,20643.33 6685.69,20642.45 6682.31,20655.11 6682.92,20656.73 6691.01,20662.26">
        <request index="0" response="11100000000" foes="11110000000" cont="0"/>
        <request index="1" response="11100000000" foes="11110000000" cont="0"/>
        <request index="2" response="11001110000" foes="11001110000" cont="0"/>
        <request index="3" response="10001100000" foes="10001100000" cont="0"/>
        <request index="4" response="01000000000" foes="01000000100" cont="0"/>
        <request index="5" response="11000000000" foes="11000001100" cont="0"/>
        <request index="6" response="11000000000" foes="11000001100" cont="0"/>
        <request index="7" response="00100000011" foes="00100000011" cont="0"/>
        <request index="8" response="00000000000" foes="00010000011" cont="0"/>
        <request index="9" response="00000000000" foes="00001110111" cont="0"/>
        <request index="10" response="00000000000" foes="00001101111" cont="0"/>
    </junction>
    <junction id="202186134" type="priority" x="7128.64" y="20419.78" incLanes="277208927#1_0 108161914#0_0 108161914#0_1 108161914#0_2 108161914#0_3" intLanes=":202186134_0_0 :202186134_0_1 :202186134_2_0 :202186134_2_1 :202186134_2_2 :202186134_2_3" shape="7112.17,20439.49 7104.59,20428.81 7087.44,20437.02 7088.78,20439.92 7088.93,20440.17 7096.55,20450.82">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="202192528" type="priority" x="6593.49" y="20824.93" incLanes="277208926_0 108162464_0 108162464_1 108162464_2 108162464_3" intLanes=":202192528_0_0 :202192528_0_1 :202192528_2_0 :202192528_2_1 :202192528_2_2 :202192528_2_3" shape="6628.62,20812.15 6627.40,20809.19 6627.24,20808.89 6619.63,20798.23 6605.92,20808.08 6613.50,20818.76">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="202192538" type="priority" x="6808.92" y="20726.15" incLanes="-634155178#0_0 -634155178#0_1 19442635_0 763526298_0 763526298_1" intLanes=":202192538_0_0 :202192538_1_0 :202192538_1_1 :202192538_3_0 :202192538_4_0 :202192538_5_0 :202192538_6_0 :202192538_7_0 :202192538_7_1 :202192538_9_0 :202192538_10_0" shape="6807.08,20733.43 6816.10,20723.93 6816.13,20721.91 6814.01,20719.51 6809.47,20718.23 6801.34,20728.50 6801.37,20730.40 6803.42,20732.85">
        <request index="0" response="00000100000" foes="01000100000" cont="0"/>
        <request index="1" response="00001100000" foes="11001100000" cont="0"/>
        <request index="2" response="00001100000" foes="11001100000" cont="0"/>
        <request index="3" response="00110010000" foes="00110010000" cont="0"/>
        <request index="4" response="00000000000" foes="00110001000" cont="0"/>
        <request index="5" response="00000000000" foes="01110000111" cont="0"/>
        <request index="6" response="00000000000" foes="11110000110" cont="0"/>
        <request index="7" response="00001110000" foes="00001111000" cont="0"/>
        <request index="8" response="00001110000" foes="00001111000" cont="0"/>
        <request index="9" response="00001100111" foes="00001100111" cont="0"/>
        <request index="10" response="00001000110" foes="00001000110" cont="0"/>
    </junction>
    <junction id="202192541" type="priority" x="6977.97" y="20554.39" incLanes="27828382#4_0 27828382#4_1 27828382#4_2 27828382#4_3" intLanes=":202192541_0_0 :202192541_1_0 :202192541_1_1 :202192541_1_2 :202192541_1_3" shape="6953.63,20579.79 6946.03,20569.12 6927.25,20581.86 6934.75,20592.59 6934.89,20592.76 6937.08,20595.09">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="202195332" type="dead_end" x="4069.53" y="23297.43" incLanes="108162065_0 108162065_1 108162065_2 108162065_3" intLanes="" shape="4074.56,23301.62 4064.50,23293.24"/>
    <junction id="202226927" type="priority" x="10225.88" y="17160.64" incLanes="-111475251_0 -111475251_1 683657785#1_0 683657785#1_1 180933344_0" intLanes=":202226927_0_0 :202226927_1_0 :202226927_2_0 :202226927_3_0 :202226927_4_0 :202226927_4_1 :202226927_6_0 :202226927_7_0 :202226927_8_0 :202226927_9_0" shape="10219.98,17165.27 10232.92,17163.24 10233.97,17160.31 10233.21,17157.20 10231.40,17156.44 10225.50,17153.71 10222.27,17154.25 10218.62,17159.63 10217.53,17161.04 10218.29,17164.15">
        <request index="0" response="1110000000" foes="1111000000" cont="0"/>
        <request index="1" response="1100111000" foes="1100111000" cont="0"/>
        <request index="2" response="1000110000" foes="1000110000" cont="0"/>
        <request index="3" response="0100000000" foes="0100000010" cont="0"/>
        <request index="4" response="1100000000" foes="1100000110" cont="0"/>
        <request index="5" response="1100000000" foes="1100000110" cont="0"/>
        <request index="6" response="0010000001" foes="0010000001" cont="0"/>
        <request index="7" response="0000000000" foes="0001000001" cont="0"/>
        <request index="8" response="0000000000" foes="0000111011" cont="0"/>
        <request index="9" response="0000000000" foes="0000110111" cont="0"/>
    </junction>
    <junction id="202229773" type="priority" x="10262.17" y="17359.92" incLanes="743244154#0_0 743244154#0_1 180933346#0_0 -743244154#1_0 -743244154#1_1" intLanes=":202229773_0_0 :202229773_1_0 :202229773_1_1 :202229773_3_0 :202229773_4_0 :202229773_5_0 :202229773_6_0 :202229773_7_0 :202229773_7_1 :202229773_9_0 :202229773_10_0" shape="10256.30,17364.42 10269.21,17362.20 10270.47,17359.65 10269.76,17356.53 10268.04,17355.39 10255.13,17357.58 10253.88,17360.15 10254.58,17363.27">
        <request index="0" response="00000100000" foes="01000100000" cont="0"/>
        <request index="1" response="00001100000" foes="11001100000" cont="0"/>
        <request index="2" response="00001100000" foes="11001100000" cont="0"/>
        <request index="3" response="00110010000" foes="00110010000" cont="0"/>
        <request index="4" response="00000000000" foes="00110001000" cont="0"/>
        <request index="5" response="00000000000" foes="01110000111" cont="0"/>
        <request index="6" response="00000000000" foes="11110000110" cont="0"/>
        <request index="7" response="00001110000" foes="00001111000" cont="0"/>
        <request index="8" response="00001110000" foes="00001111000" cont="0"/>
        <request index="9" response="00001100111" foes="00001100111" cont="0"/>
        <request index="10" response="00001000110" foes="00001000110" cont="0"/>
    </junction>
    <junction id="202236780" type="priority" x="7639.63" y="20055.99" incLanes="108161914#1_0 108161914#1_1 108161914#1_2 108161914#1_3" intLanes=":202236780_0_0 :202236780_1_0 :202236780_1_1 :202236780_1_2 :202236780_1_3" shape="7714.88,20007.43 7707.10,19996.86 7704.90,19994.44 7668.80,20027.05 7676.42,20037.70">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="202258994" type="priority" x="6535.91" y="20631.38" incLanes="-373354004#12_0 -373354004#12_1" intLanes=":202258994_0_0" shape="6535.91,20631.33 6536.02,20637.93 6535.91,20631.43">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="202300823" type="priority" x="10194.79" y="16996.73" incLanes="683657787#1_0 683657787#1_1" intLanes=":202300823_0_0 :202300823_1_0" shape="10202.19,17035.62 10207.98,17031.65 10195.13,17033.18">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="202312700" type="dead_end" x="13070.08" y="23699.45" incLanes="" intLanes="" shape="13070.08,23699.45"/>
    <junction id="202360015" type="dead_end" x="4890.83" y="23866.58" incLanes="" intLanes="" shape="4890.83,23866.58"/>
    <junction id="202376276" type="priority" x="7554.22" y="20470.60" incLanes="108162275_0" intLanes=":202376276_0_0" shape="7555.74,20471.11 7552.81,20469.83 7552.71,20470.05 7555.61,20471.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="202401179" type="dead_end" x="15017.50" y="24784.71" incLanes="" intLanes="" shape="15017.50,24784.71"/>
    <junction id="202408520" type="priority" x="7640.30" y="20016.44" incLanes="108162452_0" intLanes=":202408520_0_0" shape="7638.73,20016.76 7641.91,20016.42 7641.87,20016.11 7638.69,20016.47">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="202408525" type="priority" x="7649.99" y="20105.84" incLanes="108162495_0" intLanes=":202408525_0_0" shape="7648.42,20106.17 7651.60,20105.80 7651.56,20105.52 7648.38,20105.86">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="202436429" type="dead_end" x="2925.77" y="20489.99" incLanes="" intLanes="" shape="2925.77,20489.99"/>
    <junction id="202476620" type="priority" x="10942.46" y="16491.48" incLanes="108161914#5_0 108161914#5_1 108161914#5_2 108161914#5_3" intLanes=":202476620_0_0 :202476620_0_1 :202476620_0_2 :202476620_0_3" shape="10947.41,16495.77 10937.71,16486.97 10937.50,16487.20 10947.22,16495.99">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="202476638" type="priority" x="9914.09" y="17618.18" incLanes="108161914#3_0 108161914#3_1 108161914#3_2 108161914#3_3" intLanes=":202476638_0_0 :202476638_1_0 :202476638_1_1 :202476638_1_2 :202476638_1_3" shape="9979.81,17555.87 9970.13,17547.04 9970.02,17546.96 9967.47,17545.02 9944.00,17575.79 9953.67,17584.64">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="202476666" type="priority" x="5801.19" y="21363.58" incLanes="108162396_0 108162396_1 108162396_2 108162396_3" intLanes=":202476666_0_0 :202476666_0_1 :202476666_0_2 :202476666_0_3" shape="5805.10,21368.84 5797.52,21358.15 5797.23,21358.36 5804.91,21368.97">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="202476669" type="priority" x="5746.95" y="21402.89" incLanes="108162443_0 108162443_1 108162443_2 108162443_3" intLanes=":202476669_0_0 :202476669_0_1 :202476669_0_2 :202476669_0_3" shape="5750.91,21408.11 5743.23,21397.50 5743.03,21397.64 5750.63,21408.31">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="202476693" type="dead_end" x="4035.66" y="23303.15" incLanes="" intLanes="" shape="4040.65,23307.39 4030.67,23298.91"/>
    <junction id="202477466" type="priority" x="5809.37" y="21381.48" incLanes="634155175_0 634155175_1 634155175_2 634155175_3" intLanes=":202477466_0_0 :202477466_0_1 :202477466_0_2 :202477466_0_3" shape="5813.28,21386.73 5805.70,21376.05 5805.47,21376.22 5813.03,21386.92">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="202477470" type="priority" x="5753.71" y="21420.80" incLanes="108162173_0 108162173_1 108162173_2 108162173_3" intLanes=":202477470_0_0 :202477470_0_1 :202477470_0_2 :202477470_0_3" shape="5757.61,21426.06 5750.05,21415.36 5749.76,21415.57 5757.42,21426.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="203433320" type="priority" x="12372.78" y="14970.55" incLanes="-635462233_0 -635462233_1 19591000#1_0 246744934#2_0 246744934#2_1" intLanes=":203433320_0_0 :203433320_0_1 :203433320_8_0 :203433320_3_0 :203433320_9_0 :203433320_5_0 :203433320_5_1 :203433320_7_0" shape="12365.90,14967.36 12378.94,14966.13 12382.02,14959.97 12379.39,14958.15 12378.43,14957.89 12365.36,14958.83">
        <request index="0" response="00000000" foes="10010000" cont="0"/>
        <request index="1" response="00000000" foes="10010000" cont="0"/>
        <request index="2" response="01101000" foes="01101000" cont="1"/>
        <request index="3" response="00000000" foes="01100100" cont="0"/>
        <request index="4" response="00000011" foes="11100011" cont="1"/>
        <request index="5" response="00011000" foes="00011100" cont="0"/>
        <request index="6" response="00011000" foes="00011100" cont="0"/>
        <request index="7" response="00010011" foes="00010011" cont="0"/>
    </junction>
    <junction id="203433325" type="priority" x="12438.35" y="14921.28" incLanes="19591000#0_0" intLanes=":203433325_0_0 :203433325_1_0" shape="12439.94,14923.21 12440.54,14920.07 12423.73,14920.99 12424.01,14924.17 12424.09,14924.53 12425.14,14927.55">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="203433363" type="traffic_light" x="12369.66" y="14927.45" incLanes="-246744934#2_0 -246744934#2_1 19591003_0 246744934#1_0 246744934#1_1" intLanes=":203433363_0_0 :203433363_0_1 :203433363_8_0 :203433363_3_0 :203433363_4_0 :203433363_5_0 :203433363_5_1 :203433363_9_0" shape="12363.34,14930.90 12376.41,14929.96 12377.82,14928.32 12377.53,14925.14 12375.90,14923.78 12362.85,14924.98">
        <request index="0" response="00010000" foes="10010000" cont="0"/>
        <request index="1" response="00010000" foes="10010000" cont="0"/>
        <request index="2" response="01101000" foes="01101000" cont="1"/>
        <request index="3" response="00000000" foes="01100100" cont="0"/>
        <request index="4" response="00000000" foes="11100011" cont="0"/>
        <request index="5" response="00011000" foes="00011100" cont="0"/>
        <request index="6" response="00011000" foes="00011100" cont="0"/>
        <request index="7" response="00010011" foes="00010011" cont="1"/>
    </junction>
    <junction id="203434361" type="priority" x="11973.03" y="15506.64" incLanes="173720379_0 173720357#1_0 173720357#1_1 173720357#1_2 173720357#1_3" intLanes=":203434361_0_0 :203434361_0_1 :203434361_2_0 :203434361_2_1 :203434361_2_2 :203434361_2_3" shape="12048.06,15461.13 12046.35,15458.43 12046.27,15458.31 12038.26,15447.95 12009.12,15470.48 12017.13,15480.84">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="203434370" type="traffic_light" x="12412.74" y="15361.66" incLanes="19591150_0 635462236_0 635462236_1" intLanes=":203434370_0_0 :203434370_1_0 :203434370_2_0 :203434370_3_0 :203434370_4_0" shape="12421.60,15358.89 12420.13,15356.05 12418.64,15355.24 12405.61,15356.65 12404.57,15360.97 12404.93,15364.15">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00110" foes="00110" cont="0"/>
    </junction>
    <junction id="203434375" type="priority" x="12781.98" y="14879.69" incLanes="173720357#0_0 173720357#0_1 173720357#0_2 173720357#0_3" intLanes=":203434375_0_0 :203434375_1_0 :203434375_1_1 :203434375_1_2 :203434375_1_3" shape="12760.84,14904.21 12752.86,14893.83 12731.78,14910.43 12739.82,14920.77 12739.96,14920.93 12742.26,14923.15">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="203437520" type="priority" x="14618.71" y="12891.69" incLanes="173719160_0 108162277#3_0" intLanes=":203437520_0_0 :203437520_1_0" shape="14614.12,12892.66 14617.56,12887.15 14610.60,12879.64 14608.16,12881.71 14607.91,12881.98 14606.04,12884.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="203439574" type="priority" x="17932.16" y="8871.86" incLanes="19591627#1_0 173720356#0_0 173720356#0_1 173720356#0_2 173720356#0_3" intLanes=":203439574_0_0 :203439574_0_1 :203439574_2_0 :203439574_2_1 :203439574_2_2 :203439574_2_3" shape="17965.89,8849.34 17964.01,8846.75 17963.80,8846.52 17954.07,8837.75 17942.75,8850.65 17952.40,8859.51">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="203439585" type="priority" x="18264.59" y="8599.63" incLanes="19591627#0_0 561350062_0" intLanes=":203439585_0_0 :203439585_1_0" shape="18277.22,8597.21 18276.23,8594.17 18276.05,8593.79 18274.25,8591.14 18262.23,8599.36 18264.11,8601.95">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="203448111" type="dead_end" x="14442.86" y="12771.30" incLanes="" intLanes="" shape="14482.47,12799.01 14484.22,12796.32 14484.40,12795.93 14486.02,12793.08"/>
    <junction id="203448121" type="priority" x="14557.28" y="12778.18" incLanes="19592273#0_0 19592274#1_0" intLanes=":203448121_0_0 :203448121_1_0" shape="14559.66,12777.85 14557.23,12775.78 14550.20,12780.22 14551.74,12783.03 14552.31,12783.61 14555.08,12785.21">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="203448150" type="priority" x="14528.94" y="12827.36" incLanes="108162277#2_0 19592274#0_0" intLanes=":203448150_0_0 :203448150_1_0 :203448150_2_0 :203448150_3_0" shape="14531.75,12831.34 14533.62,12828.74 14531.92,12825.40 14529.15,12823.80 14527.14,12824.28 14525.39,12826.96 14527.33,12831.96 14530.53,12831.97">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="203448312" type="dead_end" x="15015.81" y="13074.66" incLanes="19592287#1_0 19596001#1_0 19596001#1_1" intLanes="" shape="14993.72,13061.16 14992.22,13063.99 14992.11,13064.27 14990.27,13070.50"/>
    <junction id="203448329" type="priority" x="14913.25" y="12920.46" incLanes="19592287#0_0" intLanes=":203448329_0_0 :203448329_1_0" shape="14913.00,12927.91 14916.15,12927.32 14914.72,12918.51 14911.53,12918.73 14909.21,12926.72 14912.21,12927.84">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="203448348" type="priority" x="14933.01" y="12512.00" incLanes="19603466#0_0 19603466#0_1 19603466#0_2 19603466#0_3" intLanes=":203448348_0_0 :203448348_1_0 :203448348_1_1 :203448348_1_2 :203448348_1_3" shape="14916.20,12556.81 14904.68,12550.57 14892.24,12571.26 14903.67,12577.67 14903.82,12577.75 14906.78,12578.98">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="203448351" type="priority" x="14876.45" y="12612.79" incLanes="19603466#1_0 19603466#1_1 19603466#1_2 19603466#1_3" intLanes=":203448351_0_0 :203448351_0_1 :203448351_0_2 :203448351_0_3" shape="14882.23,12615.87 14870.81,12609.46 14870.63,12609.79 14882.13,12616.05">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="203453538" type="priority" x="18180.04" y="8397.76" incLanes="-111322821_0 -111322821_1 41209666_0" intLanes=":203453538_0_0 :203453538_1_0 :203453538_2_0 :203453538_3_0 :203453538_4_0" shape="18178.41,8406.58 18188.95,8398.79 18187.77,8394.67 18186.03,8391.99 18174.00,8405.09 18176.78,8406.68">
        <request index="0" response="11100" foes="11100" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="203464511" type="priority" x="14383.01" y="13367.97" incLanes="19593892#1_0 19603480_0 19603480_1 19603480_2 19603480_3" intLanes=":203464511_0_0 :203464511_0_1 :203464511_2_0 :203464511_2_1 :203464511_2_2 :203464511_2_3" shape="14429.66,13325.01 14427.46,13322.68 14427.34,13322.57 14417.07,13314.44 14397.30,13339.23 14407.60,13347.34">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="203464602" type="priority" x="14873.94" y="13025.89" incLanes="19593901#0_0 19596001#0_0 19596001#0_1" intLanes=":203464602_0_0 :203464602_1_0 :203464602_2_0 :203464602_2_1 :203464602_4_0" shape="14875.64,13030.02 14877.97,13023.96 14877.13,13021.92 14874.13,13020.80 14872.20,13021.59 14869.61,13027.56 14870.31,13029.49 14873.16,13030.94">
        <request index="0" response="00000" foes="01100" cont="0"/>
        <request index="1" response="00000" foes="11100" cont="0"/>
        <request index="2" response="00011" foes="00011" cont="0"/>
        <request index="3" response="00011" foes="00011" cont="0"/>
        <request index="4" response="00010" foes="00010" cont="0"/>
    </junction>
    <junction id="203491129" type="priority" x="14644.98" y="12908.04" incLanes="111322887_0 111322887_1" intLanes=":203491129_0_0 :203491129_0_1" shape="14643.45,12910.91 14646.75,12905.31 14646.58,12905.21 14643.15,12910.73">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="203491134" type="priority" x="14720.97" y="12952.86" incLanes="108162272_0 108162272_1" intLanes=":203491134_0_0 :203491134_0_1" shape="14719.51,12955.77 14722.67,12950.08 14722.51,12949.99 14719.20,12955.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="203502847" type="priority" x="12388.45" y="15136.67" incLanes="-159936721_0 -159936721_1 635462233_0 635462233_1" intLanes=":203502847_0_0 :203502847_0_1 :203502847_6_0 :203502847_3_0 :203502847_3_1 :203502847_7_0" shape="12381.95,15137.52 12394.98,15136.11 12394.96,15135.91 12381.92,15137.14">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="203505444" type="priority" x="18305.10" y="8566.98" incLanes="702197045#1_0 702197045#1_1 41209661_0 111322821_0 111322821_1" intLanes=":203505444_0_0 :203505444_1_0 :203505444_1_1 :203505444_3_0 :203505444_4_0 :203505444_5_0 :203505444_6_0 :203505444_7_0 :203505444_7_1 :203505444_9_0 :203505444_10_0" shape="18302.24,8574.87 18312.66,8565.61 18312.06,8561.96 18309.74,8559.76 18307.82,8559.64 18297.28,8567.42 18298.06,8572.62 18300.47,8574.72">
        <request index="0" response="00000100000" foes="01000100000" cont="0"/>
        <request index="1" response="00001100000" foes="11001100000" cont="0"/>
        <request index="2" response="00001100000" foes="11001100000" cont="0"/>
        <request index="3" response="00110010000" foes="00110010000" cont="0"/>
        <request index="4" response="00000000000" foes="00110001000" cont="0"/>
        <request index="5" response="00000000000" foes="01110000111" cont="0"/>
        <request index="6" response="00000000000" foes="11110000110" cont="0"/>
        <request index="7" response="00001110000" foes="00001111000" cont="0"/>
        <request index="8" response="00001110000" foes="00001111000" cont="0"/>
        <request index="9" response="00001100111" foes="00001100111" cont="0"/>
        <request index="10" response="00001000110" foes="00001000110" cont="0"/>
    </junction>
    <junction id="203505448" type="priority" x="18333.86" y="8620.63" incLanes="702197045#0_0 702197045#0_1" intLanes=":203505448_0_0 :203505448_1_0 :203505448_1_1" shape="18326.01,8615.87 18331.12,8611.86 18326.91,8602.94 18321.36,8606.32 18321.03,8606.58 18318.86,8608.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="203574939" type="priority" x="15132.02" y="12146.50" incLanes="173720355_0 173720355_1 173720355_2 173720355_3" intLanes=":203574939_0_0 :203574939_0_1 :203574939_0_2 :203574939_0_3" shape="15137.82,12149.55 15126.36,12143.19 15126.20,12143.48 15137.69,12149.78">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="203575298" type="priority" x="10979.18" y="16482.69" incLanes="173720368_0 173720368_1 173720368_2 173720368_3" intLanes=":203575298_0_0 :203575298_0_1 :203575298_0_2 :203575298_0_3" shape="10984.12,16487.00 10974.44,16478.16 10974.24,16478.39 10983.92,16487.22">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="203575576" type="priority" x="18225.34" y="8547.43" incLanes="173720353_0 173720353_1 173720353_2 173720353_3" intLanes=":203575576_0_0 :203575576_0_1 :203575576_0_2 :203575576_0_3" shape="18230.29,8551.72 18220.59,8542.92 18220.39,8543.14 18230.09,8551.95">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="203575669" type="priority" x="15166.73" y="12083.93" incLanes="173720356#1_0 173720356#1_1 173720356#1_2 173720356#1_3" intLanes=":203575669_0_0 :203575669_0_1 :203575669_0_2 :203575669_0_3" shape="15172.52,12086.99 15161.08,12080.61 15160.93,12080.88 15172.39,12087.24">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="306535019" type="priority" x="6737.11" y="20700.30" incLanes="634155184_0 634155184_1 634155184_2 634155184_3" intLanes=":306535019_0_0 :306535019_0_1 :306535019_0_2 :306535019_0_3" shape="6741.05,20705.53 6733.41,20694.89 6733.22,20695.03 6740.76,20705.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="306535020" type="priority" x="6779.07" y="20670.15" incLanes="108162054_0 108162054_1 108162054_2 108162054_3" intLanes=":306535020_0_0 :306535020_0_1 :306535020_0_2 :306535020_0_3" shape="6783.01,20675.39 6775.38,20664.74 6775.13,20664.92 6782.77,20675.56">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="306535021" type="priority" x="6795.17" y="20682.18" incLanes="27828382#5_0 27828382#5_1 27828382#5_2 27828382#5_3" intLanes=":306535021_0_0 :306535021_0_1 :306535021_0_2 :306535021_0_3" shape="6799.04,20687.46 6791.54,20676.73 6791.35,20676.86 6798.75,20687.67">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="306535022" type="priority" x="6753.69" y="20710.61" incLanes="108161916_0 108161916_1 108161916_2 108161916_3" intLanes=":306535022_0_0 :306535022_0_1 :306535022_0_2 :306535022_0_3" shape="6757.51,20715.93 6750.10,20705.13 6749.77,20705.36 6757.38,20716.02">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="306535322" type="priority" x="7630.66" y="20331.04" incLanes="19440902_0 108162196_0" intLanes=":306535322_0_0 :306535322_1_0" shape="7641.45,20313.64 7638.61,20312.17 7638.38,20312.08 7635.33,20311.10 7628.54,20331.83 7631.46,20333.15">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="502879831" type="priority" x="18192.47" y="8500.00" incLanes="173720358#1_0 173720358#1_1 173720358#1_2 173720358#1_3" intLanes=":502879831_0_0 :502879831_0_1 :502879831_0_2 :502879831_0_3" shape="18197.40,8504.32 18187.74,8495.46 18187.49,8495.74 18197.25,8504.48">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="502879835" type="priority" x="18241.05" y="8447.06" incLanes="173720350_0 173720350_1 173720350_2 173720350_3" intLanes=":502879835_0_0 :502879835_0_1 :502879835_0_2 :502879835_0_3" shape="18245.99,8451.36 18236.31,8442.53 18236.12,8442.74 18245.77,8451.60">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="502881639" type="priority" x="15154.47" y="12063.47" incLanes="173720351_0 173720351_1 173720351_2 173720351_3" intLanes=":502881639_0_0 :502881639_0_1 :502881639_0_2 :502881639_0_3" shape="15160.27,12066.52 15148.81,12060.16 15148.66,12060.45 15160.14,12066.75">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="502881723" type="priority" x="15119.27" y="12127.56" incLanes="173720363#4_0 173720363#4_1 173720363#4_2 173720363#4_3" intLanes=":502881723_0_0 :502881723_0_1 :502881723_0_2 :502881723_0_3" shape="15125.08,12130.58 15113.60,12124.28 15113.44,12124.56 15124.95,12130.82">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="503511124" type="priority" x="18357.69" y="8620.60" incLanes="41209660#0_0 41209660#0_1" intLanes=":503511124_0_0 :503511124_0_1" shape="18355.27,8622.77 18360.26,8618.61 18360.03,8618.34 18355.20,8622.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="503511149" type="priority" x="18507.59" y="8151.72" incLanes="561350063_0 173720361_0 173720361_1 173720361_2 173720361_3" intLanes=":503511149_0_0 :503511149_0_1 :503511149_2_0 :503511149_2_1 :503511149_2_2 :503511149_2_3" shape="18481.59,8190.09 18471.90,8181.28 18452.57,8198.77 18454.70,8201.16 18454.82,8201.28 18464.62,8209.98">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="518264526" type="priority" x="10255.46" y="17320.40" incLanes="743244154#1_0 743244154#1_1 108162433_0 108162433_1" intLanes=":518264526_0_0 :518264526_0_1 :518264526_6_0 :518264526_3_0 :518264526_3_1 :518264526_7_0" shape="10249.02,17321.62 10261.94,17319.43 10261.85,17318.97 10249.02,17321.58">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="5550966522" type="priority" x="6641.95" y="20725.36" incLanes="19441728_0" intLanes=":5550966522_0_0 :5550966522_0_1 :5550966522_0_2" shape="6646.84,20726.89 6638.75,20721.36 6639.79,20725.73 6642.47,20727.49">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="6403575874" type="priority" x="10222.58" y="17117.33" incLanes="683657785#0_0 683657785#0_1" intLanes=":6403575874_0_0 :6403575874_1_0 :6403575874_1_1" shape="10220.49,17123.39 10226.86,17122.10 10227.70,17121.54 10229.09,17118.27 10225.51,17115.41 10219.14,17116.71">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="6687266611" type="dead_end" x="5502.18" y="15457.15" incLanes="" intLanes="" shape="5502.18,15457.15"/>
    <junction id="6690910255" type="dead_end" x="12371.93" y="13135.29" incLanes="" intLanes="" shape="12371.93,13135.29"/>
    <junction id="6956868784" type="dead_end" x="4548.43" y="21464.33" incLanes="" intLanes="" shape="4548.43,21464.33"/>
    <junction id="7003002108" type="dead_end" x="18396.00" y="8697.60" incLanes="" intLanes="" shape="18398.47,8695.48 18393.53,8699.72"/>
    <junction id="7003002109" type="dead_end" x="18410.86" y="8684.43" incLanes="41209660#1_0 41209660#1_1" intLanes="" shape="18413.36,8682.35 18408.36,8686.51"/>
    <junction id="7019633480" type="dead_end" x="12414.25" y="13115.65" incLanes="" intLanes="" shape="12414.25,13115.65"/>
    <junction id="7078861320" type="dead_end" x="5239.81" y="15492.03" incLanes="" intLanes="" shape="5239.81,15492.03"/>
    <junction id="7134819699" type="priority" x="6796.14" y="20716.04" incLanes="-763526298_0 -763526298_1 634155182_0 634155182_1" intLanes=":7134819699_0_0 :7134819699_0_1 :7134819699_6_0 :7134819699_3_0 :7134819699_3_1 :7134819699_7_0" shape="6792.19,20721.27 6800.32,20711.00 6800.08,20710.81 6791.96,20721.09">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>

    <junction id=":1241355254_6_0" type="internal" x="10235.39" y="17221.62" incLanes=":1241355254_2_0 111475251_0 111475251_1" intLanes=":1241355254_3_0 :1241355254_3_1"/>
    <junction id=":1241355254_7_0" type="internal" x="10235.93" y="17224.61" incLanes=":1241355254_5_0 -108162433_0 -108162433_1" intLanes=":1241355254_0_0 :1241355254_0_1"/>
    <junction id=":1241355485_6_0" type="internal" x="12395.19" y="15198.89" incLanes=":1241355485_2_0 159936721_0 159936721_1" intLanes=":1241355485_3_0 :1241355485_3_1"/>
    <junction id=":1241355485_7_0" type="internal" x="12395.51" y="15201.87" incLanes=":1241355485_5_0 -635462236_0 -635462236_1" intLanes=":1241355485_0_0 :1241355485_0_1"/>
    <junction id=":1844879453_6_0" type="internal" x="12364.40" y="14870.54" incLanes=":1844879453_1_0 240000838#40_0" intLanes=":1844879453_3_0 :1844879453_3_1"/>
    <junction id=":1844879453_7_0" type="internal" x="12362.13" y="14848.05" incLanes=":1844879453_5_0 -246744934#0_0" intLanes=":1844879453_0_0"/>
    <junction id=":1913883938_8_0" type="internal" x="12367.86" y="14907.41" incLanes=":1913883938_2_0 246744934#0_0 246744934#0_1" intLanes=":1913883938_4_0 :1913883938_5_0 :1913883938_5_1"/>
    <junction id=":1913883938_9_0" type="internal" x="12367.84" y="14907.68" incLanes=":1913883938_3_0 246744934#0_0 246744934#0_1" intLanes=":1913883938_5_0 :1913883938_5_1"/>
    <junction id=":1913883938_10_0" type="internal" x="12367.57" y="14904.79" incLanes=":1913883938_7_0 -246744934#1_0 -246744934#1_1" intLanes=":1913883938_0_0 :1913883938_0_1"/>
    <junction id=":1913922187_8_0" type="internal" x="6599.68" y="20625.36" incLanes=":1913922187_2_0 373354004#12_0 373354004#12_1" intLanes=":1913922187_4_0 :1913922187_5_0 :1913922187_5_1"/>
    <junction id=":1913922187_9_0" type="internal" x="6599.43" y="20632.90" incLanes=":1913922187_3_0 373354004#12_0 373354004#12_1" intLanes=":1913922187_5_0 :1913922187_5_1"/>
    <junction id=":1913922187_10_0" type="internal" x="6598.80" y="20631.06" incLanes=":1913922187_7_0 -373354004#13_0 -373354004#13_1" intLanes=":1913922187_0_0 :1913922187_0_1"/>
    <junction id=":203433320_8_0" type="internal" x="12372.27" y="14965.11" incLanes=":203433320_2_0 19591000#1_0 246744934#2_0 246744934#2_1" intLanes=":203433320_3_0 :203433320_5_0 :203433320_5_1"/>
    <junction id=":203433320_9_0" type="internal" x="12372.25" y="14964.72" incLanes=":203433320_4_0 -635462233_0 -635462233_1" intLanes=":203433320_0_0 :203433320_0_1 :203433320_5_0 :203433320_5_1 :203433320_7_0"/>
    <junction id=":203433363_8_0" type="internal" x="12369.76" y="14928.78" incLanes=":203433363_2_0 19591003_0 246744934#1_0 246744934#1_1" intLanes=":203433363_3_0 :203433363_5_0 :203433363_5_1"/>
    <junction id=":203433363_9_0" type="internal" x="12369.53" y="14926.02" incLanes=":203433363_7_0 -246744934#2_0 -246744934#2_1 19591003_0" intLanes=":203433363_0_0 :203433363_0_1 :203433363_4_0"/>
    <junction id=":203502847_6_0" type="internal" x="12388.29" y="15135.17" incLanes=":203502847_2_0 635462233_0 635462233_1" intLanes=":203502847_3_0 :203502847_3_1"/>
    <junction id=":203502847_7_0" type="internal" x="12388.59" y="15138.17" incLanes=":203502847_5_0 -159936721_0 -159936721_1" intLanes=":203502847_0_0 :203502847_0_1"/>
    <junction id=":518264526_6_0" type="internal" x="10255.20" y="17318.90" incLanes=":518264526_2_0 108162433_0 108162433_1" intLanes=":518264526_3_0 :518264526_3_1"/>
    <junction id=":518264526_7_0" type="internal" x="10255.76" y="17321.90" incLanes=":518264526_5_0 743244154#1_0 743244154#1_1" intLanes=":518264526_0_0 :518264526_0_1"/>
    <junction id=":7134819699_6_0" type="internal" x="6794.96" y="20715.11" incLanes=":7134819699_2_0 634155182_0 634155182_1" intLanes=":7134819699_3_0 :7134819699_3_1"/>
    <junction id=":7134819699_7_0" type="internal" x="6797.32" y="20716.97" incLanes=":7134819699_5_0 -763526298_0 -763526298_1" intLanes=":7134819699_0_0 :7134819699_0_1"/>

    <connection from="-108162433" to="-111475251" fromLane="0" toLane="0" via=":1241355254_0_0" dir="s" state="M"/>
    <connection from="-108162433" to="-111475251" fromLane="1" toLane="1" via=":1241355254_0_1" dir="s" state="M"/>
    <connection from="-108162433" to="108162433" fromLane="1" toLane="1" via=":1241355254_2_0" dir="t" state="m"/>
    <connection from="-111322821" to="561350063" fromLane="0" toLane="0" via=":203453538_0_0" dir="l" state="m"/>
    <connection from="-111322821" to="111322821" fromLane="1" toLane="1" via=":203453538_1_0" dir="t" state="m"/>
    <connection from="-111475251" to="683657787#0" fromLane="0" toLane="1" via=":202226927_0_0" dir="r" state="m"/>
    <connection from="-111475251" to="683657786#0" fromLane="1" toLane="0" via=":202226927_1_0" dir="l" state="m"/>
    <connection from="-111475251" to="111475251" fromLane="1" toLane="1" via=":202226927_2_0" dir="t" state="m"/>
    <connection from="-159936721" to="-635462233" fromLane="0" toLane="0" via=":203502847_0_0" dir="s" state="M"/>
    <connection from="-159936721" to="-635462233" fromLane="1" toLane="1" via=":203502847_0_1" dir="s" state="M"/>
    <connection from="-159936721" to="159936721" fromLane="1" toLane="1" via=":203502847_2_0" dir="t" state="m"/>
    <connection from="-240000838#40" to="240000838#40" fromLane="0" toLane="0" via=":1241356304_0_0" dir="t" state="M"/>
    <connection from="-246744934#0" to="-240000838#40" fromLane="0" toLane="0" via=":1844879453_0_0" dir="s" state="M"/>
    <connection from="-246744934#0" to="246744934#0" fromLane="1" toLane="1" via=":1844879453_1_0" dir="t" state="m"/>
    <connection from="-246744934#1" to="-246744934#0" fromLane="0" toLane="0" via=":1913883938_0_0" tl="1913883938" linkIndex="0" dir="s" state="o"/>
    <connection from="-246744934#1" to="-246744934#0" fromLane="1" toLane="1" via=":1913883938_0_1" tl="1913883938" linkIndex="1" dir="s" state="o"/>
    <connection from="-246744934#1" to="180933392#0" fromLane="1" toLane="0" via=":1913883938_2_0" tl="1913883938" linkIndex="2" dir="l" state="o"/>
    <connection from="-246744934#1" to="246744934#1" fromLane="1" toLane="1" via=":1913883938_3_0" tl="1913883938" linkIndex="3" dir="t" state="o"/>
    <connection from="-246744934#2" to="-246744934#1" fromLane="0" toLane="0" via=":203433363_0_0" tl="203433363" linkIndex="0" dir="s" state="o"/>
    <connection from="-246744934#2" to="-246744934#1" fromLane="1" toLane="1" via=":203433363_0_1" tl="203433363" linkIndex="1" dir="s" state="o"/>
    <connection from="-246744934#2" to="246744934#2" fromLane="1" toLane="1" via=":203433363_2_0" tl="203433363" linkIndex="2" dir="t" state="o"/>
    <connection from="-373354004#12" to="373354004#12" fromLane="1" toLane="1" via=":202258994_0_0" dir="t" state="M"/>
    <connection from="-373354004#13" to="-373354004#12" fromLane="0" toLane="0" via=":1913922187_0_0" dir="s" state="M"/>
    <connection from="-373354004#13" to="-373354004#12" fromLane="1" toLane="1" via=":1913922187_0_1" dir="s" state="M"/>
    <connection from="-373354004#13" to="180935178" fromLane="1" toLane="0" via=":1913922187_2_0" dir="l" state="m"/>
    <connection from="-373354004#13" to="373354004#13" fromLane="1" toLane="1" via=":1913922187_3_0" dir="t" state="m"/>
    <connection from="-437517618#9" to="437517618#9" fromLane="1" toLane="1" via=":1913884047_2_0" dir="t" state="m"/>
    <connection from="-634155178#0" to="277208926" fromLane="0" toLane="0" via=":202192538_0_0" dir="r" state="m"/>
    <connection from="-634155178#0" to="-763526298" fromLane="0" toLane="0" via=":202192538_1_0" dir="s" state="m"/>
    <connection from="-634155178#0" to="-763526298" fromLane="1" toLane="1" via=":202192538_1_1" dir="s" state="m"/>
    <connection from="-634155178#0" to="634155178#0" fromLane="1" toLane="1" via=":202192538_3_0" dir="t" state="m"/>
    <connection from="-634155182" to="-373354004#13" fromLane="0" toLane="0" via=":202186124_0_0" dir="s" state="m"/>
    <connection from="-634155182" to="-373354004#13" fromLane="1" toLane="1" via=":202186124_0_1" dir="s" state="m"/>
    <connection from="-634155182" to="277208927#0" fromLane="1" toLane="0" via=":202186124_2_0" dir="l" state="m"/>
    <connection from="-634155182" to="634155182" fromLane="1" toLane="1" via=":202186124_3_0" dir="t" state="m"/>
    <connection from="-635462233" to="-246744934#2" fromLane="0" toLane="0" via=":203433320_0_0" dir="s" state="M"/>
    <connection from="-635462233" to="-246744934#2" fromLane="1" toLane="1" via=":203433320_0_1" dir="s" state="M"/>
    <connection from="-635462233" to="635462233" fromLane="1" toLane="1" via=":203433320_2_0" dir="t" state="m"/>
    <connection from="-635462236" to="-159936721" fromLane="0" toLane="0" via=":1241355485_0_0" dir="s" state="M"/>
    <connection from="-635462236" to="-159936721" fromLane="1" toLane="1" via=":1241355485_0_1" dir="s" state="M"/>
    <connection from="-635462236" to="635462236" fromLane="1" toLane="1" via=":1241355485_2_0" dir="t" state="m"/>
    <connection from="-743244154#0" to="-437517618#9" fromLane="0" toLane="0" via=":1913884026_3_0" dir="s" state="M"/>
    <connection from="-743244154#0" to="-437517618#9" fromLane="1" toLane="1" via=":1913884026_3_1" dir="s" state="M"/>
    <connection from="-743244154#1" to="-743244154#0" fromLane="0" toLane="0" via=":202229773_7_0" dir="s" state="m"/>
    <connection from="-743244154#1" to="-743244154#0" fromLane="1" toLane="1" via=":202229773_7_1" dir="s" state="m"/>
    <connection from="-743244154#1" to="180933346#1" fromLane="1" toLane="0" via=":202229773_9_0" dir="l" state="m"/>
    <connection from="-743244154#1" to="743244154#1" fromLane="1" toLane="1" via=":202229773_10_0" dir="t" state="m"/>
    <connection from="-763526298" to="-634155182" fromLane="0" toLane="0" via=":7134819699_0_0" dir="s" state="M"/>
    <connection from="-763526298" to="-634155182" fromLane="1" toLane="1" via=":7134819699_0_1" dir="s" state="M"/>
    <connection from="-763526298" to="763526298" fromLane="1" toLane="1" via=":7134819699_2_0" dir="t" state="m"/>
    <connection from="108161914#0" to="108161914#1" fromLane="0" toLane="0" via=":202186134_2_0" dir="s" state="M"/>
    <connection from="108161914#0" to="108161914#1" fromLane="1" toLane="1" via=":202186134_2_1" dir="s" state="M"/>
    <connection from="108161914#0" to="108161914#1" fromLane="2" toLane="2" via=":202186134_2_2" dir="s" state="M"/>
    <connection from="108161914#0" to="108161914#1" fromLane="3" toLane="3" via=":202186134_2_3" dir="s" state="M"/>
    <connection from="108161914#1" to="108162000" fromLane="0" toLane="0" via=":202236780_0_0" dir="s" state="M"/>
    <connection from="108161914#1" to="108161914#2" fromLane="0" toLane="0" via=":202236780_1_0" dir="s" state="M"/>
    <connection from="108161914#1" to="108161914#2" fromLane="1" toLane="1" via=":202236780_1_1" dir="s" state="M"/>
    <connection from="108161914#1" to="108161914#2" fromLane="2" toLane="2" via=":202236780_1_2" dir="s" state="M"/>
    <connection from="108161914#1" to="108161914#2" fromLane="3" toLane="3" via=":202236780_1_3" dir="s" state="M"/>
    <connection from="108161914#2" to="108161914#3" fromLane="0" toLane="0" via=":1241354682_2_0" dir="s" state="M"/>
    <connection from="108161914#2" to="108161914#3" fromLane="1" toLane="1" via=":1241354682_2_1" dir="s" state="M"/>
    <connection from="108161914#2" to="108161914#3" fromLane="2" toLane="2" via=":1241354682_2_2" dir="s" state="M"/>
    <connection from="108161914#2" to="108161914#3" fromLane="3" toLane="3" via=":1241354682_2_3" dir="s" state="M"/>
    <connection from="108161914#3" to="180933400" fromLane="0" toLane="0" via=":202476638_0_0" dir="s" state="M"/>
    <connection from="108161914#3" to="108161914#4" fromLane="0" toLane="0" via=":202476638_1_0" dir="s" state="M"/>
    <connection from="108161914#3" to="108161914#4" fromLane="1" toLane="1" via=":202476638_1_1" dir="s" state="M"/>
    <connection from="108161914#3" to="108161914#4" fromLane="2" toLane="2" via=":202476638_1_2" dir="s" state="M"/>
    <connection from="108161914#3" to="108161914#4" fromLane="3" toLane="3" via=":202476638_1_3" dir="s" state="M"/>
    <connection from="108161914#4" to="108161914#5" fromLane="0" toLane="0" via=":1913883940_2_0" dir="s" state="M"/>
    <connection from="108161914#4" to="108161914#5" fromLane="1" toLane="1" via=":1913883940_2_1" dir="s" state="M"/>
    <connection from="108161914#4" to="108161914#5" fromLane="2" toLane="2" via=":1913883940_2_2" dir="s" state="M"/>
    <connection from="108161914#4" to="108161914#5" fromLane="3" toLane="3" via=":1913883940_2_3" dir="s" state="M"/>
    <connection from="108161914#5" to="635462234" fromLane="0" toLane="0" via=":202476620_0_0" dir="s" state="M"/>
    <connection from="108161914#5" to="635462234" fromLane="1" toLane="1" via=":202476620_0_1" dir="s" state="M"/>
    <connection from="108161914#5" to="635462234" fromLane="2" toLane="2" via=":202476620_0_2" dir="s" state="M"/>
    <connection from="108161914#5" to="635462234" fromLane="3" toLane="3" via=":202476620_0_3" dir="s" state="M"/>
    <connection from="108161916" to="108162464" fromLane="0" toLane="0" via=":306535022_0_0" dir="s" state="M"/>
    <connection from="108161916" to="108162464" fromLane="1" toLane="1" via=":306535022_0_1" dir="s" state="M"/>
    <connection from="108161916" to="108162464" fromLane="2" toLane="2" via=":306535022_0_2" dir="s" state="M"/>
    <connection from="108161916" to="108162464" fromLane="3" toLane="3" via=":306535022_0_3" dir="s" state="M"/>
    <connection from="108162000" to="108162324" fromLane="0" toLane="0" via=":1241354935_0_0" dir="s" state="M"/>
    <connection from="108162005" to="108162496" fromLane="0" toLane="0" via=":1241355386_0_0" dir="s" state="M"/>
    <connection from="108162005" to="108162496" fromLane="1" toLane="1" via=":1241355386_0_1" dir="s" state="M"/>
    <connection from="108162054" to="108161914#0" fromLane="0" toLane="0" via=":306535020_0_0" dir="s" state="M"/>
    <connection from="108162054" to="108161914#0" fromLane="1" toLane="1" via=":306535020_0_1" dir="s" state="M"/>
    <connection from="108162054" to="108161914#0" fromLane="2" toLane="2" via=":306535020_0_2" dir="s" state="M"/>
    <connection from="108162054" to="108161914#0" fromLane="3" toLane="3" via=":306535020_0_3" dir="s" state="M"/>
    <connection from="108162153" to="19441652" fromLane="0" toLane="0" via=":202177579_0_0" dir="s" state="M"/>
    <connection from="108162153" to="108162495" fromLane="0" toLane="0" via=":202177579_1_0" dir="s" state="M"/>
    <connection from="108162173" to="108162065" fromLane="0" toLane="0" via=":202477470_0_0" dir="s" state="M"/>
    <connection from="108162173" to="108162065" fromLane="1" toLane="1" via=":202477470_0_1" dir="s" state="M"/>
    <connection from="108162173" to="108162065" fromLane="2" toLane="2" via=":202477470_0_2" dir="s" state="M"/>
    <connection from="108162173" to="108162065" fromLane="3" toLane="3" via=":202477470_0_3" dir="s" state="M"/>
    <connection from="108162196" to="108162337" fromLane="0" toLane="0" via=":306535322_1_0" dir="s" state="m"/>
    <connection from="108162272" to="19596001#0" fromLane="0" toLane="0" via=":203491134_0_0" dir="s" state="M"/>
    <connection from="108162272" to="19596001#0" fromLane="1" toLane="1" via=":203491134_0_1" dir="s" state="M"/>
    <connection from="108162275" to="108162153" fromLane="0" toLane="0" via=":202376276_0_0" dir="s" state="M"/>
    <connection from="108162277#2" to="19592274#1" fromLane="0" toLane="0" via=":203448150_0_0" dir="r" state="m"/>
    <connection from="108162277#2" to="108162277#3" fromLane="0" toLane="0" via=":203448150_1_0" dir="s" state="m"/>
    <connection from="108162277#3" to="111322887" fromLane="0" toLane="1" via=":203437520_1_0" dir="s" state="M"/>
    <connection from="108162303" to="19441728" fromLane="0" toLane="0" via=":202186118_0_0" dir="s" state="M"/>
    <connection from="108162303" to="634155184" fromLane="0" toLane="0" via=":202186118_1_0" dir="s" state="M"/>
    <connection from="108162303" to="634155184" fromLane="1" toLane="1" via=":202186118_1_1" dir="s" state="M"/>
    <connection from="108162303" to="634155184" fromLane="2" toLane="2" via=":202186118_1_2" dir="s" state="M"/>
    <connection from="108162303" to="634155184" fromLane="3" toLane="3" via=":202186118_1_3" dir="s" state="M"/>
    <connection from="108162324" to="108162196" fromLane="0" toLane="0" via=":1241355233_0_0" dir="s" state="M"/>
    <connection from="108162337" to="108162204" fromLane="0" toLane="0" via=":1241355409_0_0" dir="s" state="M"/>
    <connection from="108162396" to="108162303" fromLane="0" toLane="0" via=":202476666_0_0" dir="s" state="M"/>
    <connection from="108162396" to="108162303" fromLane="1" toLane="1" via=":202476666_0_1" dir="s" state="M"/>
    <connection from="108162396" to="108162303" fromLane="2" toLane="2" via=":202476666_0_2" dir="s" state="M"/>
    <connection from="108162396" to="108162303" fromLane="3" toLane="3" via=":202476666_0_3" dir="s" state="M"/>
    <connection from="108162413" to="108161914#3" fromLane="0" toLane="0" via=":1241354682_0_0" dir="s" state="m"/>
    <connection from="108162413" to="108161914#3" fromLane="0" toLane="1" via=":1241354682_0_1" dir="s" state="m"/>
    <connection from="108162433" to="-743244154#1" fromLane="0" toLane="0" via=":518264526_3_0" dir="s" state="M"/>
    <connection from="108162433" to="-743244154#1" fromLane="1" toLane="1" via=":518264526_3_1" dir="s" state="M"/>
    <connection from="108162433" to="-108162433" fromLane="1" toLane="1" via=":518264526_5_0" dir="t" state="m"/>
    <connection from="108162443" to="108162396" fromLane="0" toLane="0" via=":202476669_0_0" dir="s" state="M"/>
    <connection from="108162443" to="108162396" fromLane="1" toLane="1" via=":202476669_0_1" dir="s" state="M"/>
    <connection from="108162443" to="108162396" fromLane="2" toLane="2" via=":202476669_0_2" dir="s" state="M"/>
    <connection from="108162443" to="108162396" fromLane="3" toLane="3" via=":202476669_0_3" dir="s" state="M"/>
    <connection from="108162452" to="108162413" fromLane="0" toLane="0" via=":202408520_0_0" dir="s" state="M"/>
    <connection from="108162464" to="634155175" fromLane="0" toLane="0" via=":202192528_2_0" dir="s" state="M"/>
    <connection from="108162464" to="634155175" fromLane="1" toLane="1" via=":202192528_2_1" dir="s" state="M"/>
    <connection from="108162464" to="634155175" fromLane="2" toLane="2" via=":202192528_2_2" dir="s" state="M"/>
    <connection from="108162464" to="634155175" fromLane="3" toLane="3" via=":202192528_2_3" dir="s" state="M"/>
    <connection from="108162495" to="108162452" fromLane="0" toLane="0" via=":202408525_0_0" dir="s" state="M"/>
    <connection from="108162496" to="111322763#0" fromLane="0" toLane="0" via=":1241355410_0_0" dir="s" state="M"/>
    <connection from="108162496" to="19592274#0" fromLane="1" toLane="0" via=":1241355410_1_0" dir="l" state="M"/>
    <connection from="108269525#1" to="19593892#0" fromLane="0" toLane="0" via=":1241354554_0_0" dir="r" state="m"/>
    <connection from="108269525#1" to="108269525#2" fromLane="0" toLane="0" via=":1241354554_1_0" dir="s" state="m"/>
    <connection from="108269525#1" to="108269525#2" fromLane="1" toLane="1" via=":1241354554_1_1" dir="s" state="m"/>
    <connection from="108269525#2" to="108162005" fromLane="0" toLane="0" via=":1241355114_0_0" dir="s" state="M"/>
    <connection from="108269525#2" to="108162005" fromLane="1" toLane="1" via=":1241355114_0_1" dir="s" state="M"/>
    <connection from="111322821" to="41209660#0" fromLane="0" toLane="0" via=":203505444_7_0" dir="s" state="m"/>
    <connection from="111322821" to="41209660#0" fromLane="1" toLane="1" via=":203505444_7_1" dir="s" state="m"/>
    <connection from="111322821" to="561350062" fromLane="1" toLane="0" via=":203505444_9_0" dir="l" state="m"/>
    <connection from="111322821" to="-111322821" fromLane="1" toLane="1" via=":203505444_10_0" dir="t" state="m"/>
    <connection from="111322887" to="108162272" fromLane="0" toLane="0" via=":203491129_0_0" dir="s" state="M"/>
    <connection from="111322887" to="108162272" fromLane="1" toLane="1" via=":203491129_0_1" dir="s" state="M"/>
    <connection from="111475251" to="108162433" fromLane="0" toLane="0" via=":1241355254_3_0" dir="s" state="M"/>
    <connection from="111475251" to="108162433" fromLane="1" toLane="1" via=":1241355254_3_1" dir="s" state="M"/>
    <connection from="111475251" to="-111475251" fromLane="1" toLane="1" via=":1241355254_5_0" dir="t" state="m"/>
    <connection from="159936721" to="635462236" fromLane="0" toLane="0" via=":1241355485_3_0" dir="s" state="M"/>
    <connection from="159936721" to="635462236" fromLane="1" toLane="1" via=":1241355485_3_1" dir="s" state="M"/>
    <connection from="159936721" to="-159936721" fromLane="1" toLane="1" via=":1241355485_5_0" dir="t" state="m"/>
    <connection from="173719160" to="111322887" fromLane="0" toLane="0" via=":203437520_0_0" dir="s" state="M"/>
    <connection from="173719161" to="19593892#1" fromLane="0" toLane="0" via=":1844867715_0_0" dir="s" state="M"/>
    <connection from="173720350" to="173720361" fromLane="0" toLane="0" via=":502879835_0_0" dir="s" state="M"/>
    <connection from="173720350" to="173720361" fromLane="1" toLane="1" via=":502879835_0_1" dir="s" state="M"/>
    <connection from="173720350" to="173720361" fromLane="2" toLane="2" via=":502879835_0_2" dir="s" state="M"/>
    <connection from="173720350" to="173720361" fromLane="3" toLane="3" via=":502879835_0_3" dir="s" state="M"/>
    <connection from="173720351" to="173720358#0" fromLane="0" toLane="0" via=":502881639_0_0" dir="s" state="M"/>
    <connection from="173720351" to="173720358#0" fromLane="1" toLane="1" via=":502881639_0_1" dir="s" state="M"/>
    <connection from="173720351" to="173720358#0" fromLane="2" toLane="2" via=":502881639_0_2" dir="s" state="M"/>
    <connection from="173720351" to="173720358#0" fromLane="3" toLane="3" via=":502881639_0_3" dir="s" state="M"/>
    <connection from="173720352" to="173720365#0" fromLane="0" toLane="0" via=":1844879375_0_0" dir="s" state="M"/>
    <connection from="173720352" to="173720365#0" fromLane="1" toLane="1" via=":1844879375_0_1" dir="s" state="M"/>
    <connection from="173720352" to="173720365#0" fromLane="2" toLane="2" via=":1844879375_0_2" dir="s" state="M"/>
    <connection from="173720352" to="173720365#0" fromLane="3" toLane="3" via=":1844879375_0_3" dir="s" state="M"/>
    <connection from="173720353" to="173720356#0" fromLane="0" toLane="0" via=":203575576_0_0" dir="s" state="M"/>
    <connection from="173720353" to="173720356#0" fromLane="1" toLane="1" via=":203575576_0_1" dir="s" state="M"/>
    <connection from="173720353" to="173720356#0" fromLane="2" toLane="2" via=":203575576_0_2" dir="s" state="M"/>
    <connection from="173720353" to="173720356#0" fromLane="3" toLane="3" via=":203575576_0_3" dir="s" state="M"/>
    <connection from="173720354" to="173720360" fromLane="0" toLane="0" via=":1844879372_0_0" dir="s" state="M"/>
    <connection from="173720354" to="173720360" fromLane="1" toLane="1" via=":1844879372_0_1" dir="s" state="M"/>
    <connection from="173720354" to="173720360" fromLane="2" toLane="2" via=":1844879372_0_2" dir="s" state="M"/>
    <connection from="173720354" to="173720360" fromLane="3" toLane="3" via=":1844879372_0_3" dir="s" state="M"/>
    <connection from="173720355" to="19603466#0" fromLane="0" toLane="0" via=":203574939_0_0" dir="s" state="M"/>
    <connection from="173720355" to="19603466#0" fromLane="1" toLane="1" via=":203574939_0_1" dir="s" state="M"/>
    <connection from="173720355" to="19603466#0" fromLane="2" toLane="2" via=":203574939_0_2" dir="s" state="M"/>
    <connection from="173720355" to="19603466#0" fromLane="3" toLane="3" via=":203574939_0_3" dir="s" state="M"/>
    <connection from="173720356#0" to="173720356#1" fromLane="0" toLane="0" via=":203439574_2_0" dir="s" state="M"/>
    <connection from="173720356#0" to="173720356#1" fromLane="1" toLane="1" via=":203439574_2_1" dir="s" state="M"/>
    <connection from="173720356#0" to="173720356#1" fromLane="2" toLane="2" via=":203439574_2_2" dir="s" state="M"/>
    <connection from="173720356#0" to="173720356#1" fromLane="3" toLane="3" via=":203439574_2_3" dir="s" state="M"/>
    <connection from="173720356#1" to="173720355" fromLane="0" toLane="0" via=":203575669_0_0" dir="s" state="M"/>
    <connection from="173720356#1" to="173720355" fromLane="1" toLane="1" via=":203575669_0_1" dir="s" state="M"/>
    <connection from="173720356#1" to="173720355" fromLane="2" toLane="2" via=":203575669_0_2" dir="s" state="M"/>
    <connection from="173720356#1" to="173720355" fromLane="3" toLane="3" via=":203575669_0_3" dir="s" state="M"/>
    <connection from="173720357#0" to="19591150" fromLane="0" toLane="0" via=":203434375_0_0" dir="s" state="M"/>
    <connection from="173720357#0" to="173720357#1" fromLane="0" toLane="0" via=":203434375_1_0" dir="s" state="M"/>
    <connection from="173720357#0" to="173720357#1" fromLane="1" toLane="1" via=":203434375_1_1" dir="s" state="M"/>
    <connection from="173720357#0" to="173720357#1" fromLane="2" toLane="2" via=":203434375_1_2" dir="s" state="M"/>
    <connection from="173720357#0" to="173720357#1" fromLane="3" toLane="3" via=":203434375_1_3" dir="s" state="M"/>
    <connection from="173720357#1" to="635462235" fromLane="0" toLane="0" via=":203434361_2_0" dir="s" state="M"/>
    <connection from="173720357#1" to="635462235" fromLane="1" toLane="1" via=":203434361_2_1" dir="s" state="M"/>
    <connection from="173720357#1" to="635462235" fromLane="2" toLane="2" via=":203434361_2_2" dir="s" state="M"/>
    <connection from="173720357#1" to="635462235" fromLane="3" toLane="3" via=":203434361_2_3" dir="s" state="M"/>
    <connection from="173720358#0" to="41209666" fromLane="0" toLane="0" via=":1844879381_0_0" dir="s" state="M"/>
    <connection from="173720358#0" to="173720358#1" fromLane="0" toLane="0" via=":1844879381_1_0" dir="s" state="M"/>
    <connection from="173720358#0" to="173720358#1" fromLane="1" toLane="1" via=":1844879381_1_1" dir="s" state="M"/>
    <connection from="173720358#0" to="173720358#1" fromLane="2" toLane="2" via=":1844879381_1_2" dir="s" state="M"/>
    <connection from="173720358#0" to="173720358#1" fromLane="3" toLane="3" via=":1844879381_1_3" dir="s" state="M"/>
    <connection from="173720358#1" to="173720350" fromLane="0" toLane="0" via=":502879831_0_0" dir="s" state="M"/>
    <connection from="173720358#1" to="173720350" fromLane="1" toLane="1" via=":502879831_0_1" dir="s" state="M"/>
    <connection from="173720358#1" to="173720350" fromLane="2" toLane="2" via=":502879831_0_2" dir="s" state="M"/>
    <connection from="173720358#1" to="173720350" fromLane="3" toLane="3" via=":502879831_0_3" dir="s" state="M"/>
    <connection from="173720359" to="173720352" fromLane="0" toLane="0" via=":1844879374_0_0" dir="s" state="M"/>
    <connection from="173720359" to="173720352" fromLane="1" toLane="1" via=":1844879374_0_1" dir="s" state="M"/>
    <connection from="173720359" to="173720352" fromLane="2" toLane="2" via=":1844879374_0_2" dir="s" state="M"/>
    <connection from="173720359" to="173720352" fromLane="3" toLane="3" via=":1844879374_0_3" dir="s" state="M"/>
    <connection from="173720361" to="173720354" fromLane="0" toLane="0" via=":503511149_2_0" dir="s" state="M"/>
    <connection from="173720361" to="173720354" fromLane="1" toLane="1" via=":503511149_2_1" dir="s" state="M"/>
    <connection from="173720361" to="173720354" fromLane="2" toLane="2" via=":503511149_2_2" dir="s" state="M"/>
    <connection from="173720361" to="173720354" fromLane="3" toLane="3" via=":503511149_2_3" dir="s" state="M"/>
    <connection from="173720363#0" to="173720363#1" fromLane="0" toLane="0" via=":1241356094_2_0" dir="s" state="M"/>
    <connection from="173720363#0" to="173720363#1" fromLane="1" toLane="1" via=":1241356094_2_1" dir="s" state="M"/>
    <connection from="173720363#0" to="173720363#1" fromLane="2" toLane="2" via=":1241356094_2_2" dir="s" state="M"/>
    <connection from="173720363#0" to="173720363#1" fromLane="3" toLane="3" via=":1241356094_2_3" dir="s" state="M"/>
    <connection from="173720363#1" to="41888573" fromLane="0" toLane="0" via=":1844867719_0_0" dir="s" state="M"/>
    <connection from="173720363#1" to="173720363#2" fromLane="0" toLane="0" via=":1844867719_1_0" dir="s" state="M"/>
    <connection from="173720363#1" to="173720363#2" fromLane="1" toLane="1" via=":1844867719_1_1" dir="s" state="M"/>
    <connection from="173720363#1" to="173720363#2" fromLane="2" toLane="2" via=":1844867719_1_2" dir="s" state="M"/>
    <connection from="173720363#1" to="173720363#2" fromLane="3" toLane="3" via=":1844867719_1_3" dir="s" state="M"/>
    <connection from="173720363#2" to="173719160" fromLane="0" toLane="0" via=":1844867707_0_0" dir="s" state="M"/>
    <connection from="173720363#2" to="173720363#3" fromLane="0" toLane="0" via=":1844867707_1_0" dir="s" state="M"/>
    <connection from="173720363#2" to="173720363#3" fromLane="1" toLane="1" via=":1844867707_1_1" dir="s" state="M"/>
    <connection from="173720363#2" to="173720363#3" fromLane="2" toLane="2" via=":1844867707_1_2" dir="s" state="M"/>
    <connection from="173720363#2" to="173720363#3" fromLane="3" toLane="3" via=":1844867707_1_3" dir="s" state="M"/>
    <connection from="173720363#3" to="173720363#4" fromLane="0" toLane="0" via=":1844879421_2_0" dir="s" state="M"/>
    <connection from="173720363#3" to="173720363#4" fromLane="1" toLane="1" via=":1844879421_2_1" dir="s" state="M"/>
    <connection from="173720363#3" to="173720363#4" fromLane="2" toLane="2" via=":1844879421_2_2" dir="s" state="M"/>
    <connection from="173720363#3" to="173720363#4" fromLane="3" toLane="3" via=":1844879421_2_3" dir="s" state="M"/>
    <connection from="173720363#4" to="173720351" fromLane="0" toLane="0" via=":502881723_0_0" dir="s" state="M"/>
    <connection from="173720363#4" to="173720351" fromLane="1" toLane="1" via=":502881723_0_1" dir="s" state="M"/>
    <connection from="173720363#4" to="173720351" fromLane="2" toLane="2" via=":502881723_0_2" dir="s" state="M"/>
    <connection from="173720363#4" to="173720351" fromLane="3" toLane="3" via=":502881723_0_3" dir="s" state="M"/>
    <connection from="173720365#0" to="41209661" fromLane="0" toLane="0" via=":1241355371_0_0" dir="s" state="M"/>
    <connection from="173720365#0" to="173720365#1" fromLane="0" toLane="0" via=":1241355371_1_0" dir="s" state="M"/>
    <connection from="173720365#0" to="173720365#1" fromLane="1" toLane="1" via=":1241355371_1_1" dir="s" state="M"/>
    <connection from="173720365#0" to="173720365#1" fromLane="2" toLane="2" via=":1241355371_1_2" dir="s" state="M"/>
    <connection from="173720365#0" to="173720365#1" fromLane="3" toLane="3" via=":1241355371_1_3" dir="s" state="M"/>
    <connection from="173720365#1" to="173720353" fromLane="0" toLane="0" via=":1844879378_0_0" dir="s" state="M"/>
    <connection from="173720365#1" to="173720353" fromLane="1" toLane="1" via=":1844879378_0_1" dir="s" state="M"/>
    <connection from="173720365#1" to="173720353" fromLane="2" toLane="2" via=":1844879378_0_2" dir="s" state="M"/>
    <connection from="173720365#1" to="173720353" fromLane="3" toLane="3" via=":1844879378_0_3" dir="s" state="M"/>
    <connection from="173720368" to="27828382#0" fromLane="0" toLane="0" via=":203575298_0_0" dir="s" state="M"/>
    <connection from="173720368" to="27828382#0" fromLane="1" toLane="1" via=":203575298_0_1" dir="s" state="M"/>
    <connection from="173720368" to="27828382#0" fromLane="2" toLane="2" via=":203575298_0_2" dir="s" state="M"/>
    <connection from="173720368" to="27828382#0" fromLane="3" toLane="3" via=":203575298_0_3" dir="s" state="M"/>
    <connection from="173720376" to="180933392#1" fromLane="0" toLane="0" via=":1844879458_0_0" dir="s" state="M"/>
    <connection from="173720379" to="635462235" fromLane="0" toLane="0" via=":203434361_0_0" dir="s" state="m"/>
    <connection from="173720379" to="635462235" fromLane="0" toLane="1" via=":203434361_0_1" dir="s" state="m"/>
    <connection from="180933344" to="683657787#0" fromLane="0" toLane="0" via=":202226927_7_0" dir="r" state="M"/>
    <connection from="180933344" to="683657786#0" fromLane="0" toLane="0" via=":202226927_8_0" dir="s" state="M"/>
    <connection from="180933344" to="111475251" fromLane="0" toLane="1" via=":202226927_9_0" dir="l" state="M"/>
    <connection from="180933346#0" to="-743244154#0" fromLane="0" toLane="0" via=":202229773_4_0" dir="r" state="M"/>
    <connection from="180933346#0" to="180933346#1" fromLane="0" toLane="0" via=":202229773_5_0" dir="s" state="M"/>
    <connection from="180933346#0" to="743244154#1" fromLane="0" toLane="1" via=":202229773_6_0" dir="l" state="M"/>
    <connection from="180933346#1" to="180933346#2" fromLane="0" toLane="0" via=":1913884005_1_0" dir="s" state="m"/>
    <connection from="180933346#2" to="27828382#2" fromLane="0" toLane="0" via=":1913884051_0_0" dir="s" state="m"/>
    <connection from="180933346#2" to="27828382#2" fromLane="0" toLane="1" via=":1913884051_0_1" dir="s" state="m"/>
    <connection from="180933381" to="180933346#2" fromLane="0" toLane="0" via=":1913884005_0_0" dir="s" state="M"/>
    <connection from="180933386" to="683657786#1" fromLane="0" toLane="0" via=":1913883961_0_0" dir="s" state="M"/>
    <connection from="180933392#0" to="180933392#1" fromLane="0" toLane="0" via=":1844879458_1_0" dir="s" state="m"/>
    <connection from="180933392#1" to="173720363#1" fromLane="0" toLane="0" via=":1241356094_0_0" dir="s" state="m"/>
    <connection from="180933392#1" to="173720363#1" fromLane="0" toLane="1" via=":1241356094_0_1" dir="s" state="m"/>
    <connection from="180933397#0" to="180933397#1" fromLane="0" toLane="0" via=":1913883984_0_0" dir="s" state="M"/>
    <connection from="180933397#0" to="180933346#0" fromLane="0" toLane="0" via=":1913883984_1_0" dir="s" state="M"/>
    <connection from="180933397#1" to="437517618#9" fromLane="0" toLane="0" via=":1913884047_0_0" dir="l" state="M"/>
    <connection from="180933397#1" to="437517618#9" fromLane="0" toLane="1" via=":1913884047_1_0" dir="l" state="M"/>
    <connection from="180933400" to="579607523" fromLane="0" toLane="0" via=":1913883980_0_0" dir="s" state="M"/>
    <connection from="180933400" to="180933344" fromLane="0" toLane="0" via=":1913883980_1_0" dir="s" state="M"/>
    <connection from="180935178" to="277208927#1" fromLane="0" toLane="0" via=":1241354761_0_0" dir="s" state="M"/>
    <connection from="19440902" to="108162337" fromLane="0" toLane="0" via=":306535322_0_0" dir="s" state="M"/>
    <connection from="19441652" to="27828382#4" fromLane="0" toLane="0" via=":202185444_0_0" dir="s" state="m"/>
    <connection from="19441652" to="27828382#4" fromLane="0" toLane="1" via=":202185444_0_1" dir="s" state="m"/>
    <connection from="19441728" to="579664791" fromLane="0" toLane="0" via=":5550966522_0_0" dir="s" state="M"/>
    <connection from="19441728" to="579664791" fromLane="0" toLane="1" via=":5550966522_0_1" dir="s" state="M"/>
    <connection from="19441728" to="579664791" fromLane="0" toLane="2" via=":5550966522_0_2" dir="s" state="M"/>
    <connection from="19442635" to="634155178#0" fromLane="0" toLane="0" via=":202192538_4_0" dir="r" state="M"/>
    <connection from="19442635" to="277208926" fromLane="0" toLane="0" via=":202192538_5_0" dir="s" state="M"/>
    <connection from="19442635" to="-763526298" fromLane="0" toLane="1" via=":202192538_6_0" dir="l" state="M"/>
    <connection from="19591000#0" to="19591000#1" fromLane="0" toLane="0" via=":203433325_0_0" dir="s" state="M"/>
    <connection from="19591000#0" to="19591003" fromLane="0" toLane="0" via=":203433325_1_0" dir="s" state="M"/>
    <connection from="19591000#1" to="635462233" fromLane="0" toLane="0" via=":203433320_3_0" dir="s" state="M"/>
    <connection from="19591000#1" to="-246744934#2" fromLane="0" toLane="1" via=":203433320_4_0" dir="l" state="m"/>
    <connection from="19591003" to="246744934#2" fromLane="0" toLane="0" via=":203433363_3_0" tl="203433363" linkIndex="3" dir="r" state="o"/>
    <connection from="19591003" to="-246744934#1" fromLane="0" toLane="1" via=":203433363_4_0" tl="203433363" linkIndex="4" dir="l" state="o"/>
    <connection from="19591150" to="173720379" fromLane="0" toLane="0" via=":203434370_0_0" tl="203434370" linkIndex="0" dir="s" state="o"/>
    <connection from="19591150" to="-635462236" fromLane="0" toLane="0" via=":203434370_1_0" tl="203434370" linkIndex="1" dir="l" state="o"/>
    <connection from="19591150" to="-635462236" fromLane="0" toLane="1" via=":203434370_2_0" tl="203434370" linkIndex="2" dir="l" state="o"/>
    <connection from="19591627#0" to="19591627#1" fromLane="0" toLane="0" via=":203439585_0_0" dir="s" state="M"/>
    <connection from="19591627#1" to="173720356#1" fromLane="0" toLane="0" via=":203439574_0_0" dir="s" state="m"/>
    <connection from="19591627#1" to="173720356#1" fromLane="0" toLane="1" via=":203439574_0_1" dir="s" state="m"/>
    <connection from="19592273#0" to="19592273#1" fromLane="0" toLane="0" via=":203448121_0_0" dir="s" state="M"/>
    <connection from="19592273#1" to="173720363#4" fromLane="0" toLane="0" via=":1844879421_0_0" dir="s" state="m"/>
    <connection from="19592273#1" to="173720363#4" fromLane="0" toLane="1" via=":1844879421_0_1" dir="s" state="m"/>
    <connection from="19592274#0" to="19592274#1" fromLane="0" toLane="0" via=":203448150_2_0" dir="s" state="M"/>
    <connection from="19592274#0" to="108162277#3" fromLane="0" toLane="0" via=":203448150_3_0" dir="l" state="M"/>
    <connection from="19592274#1" to="19592273#1" fromLane="0" toLane="0" via=":203448121_1_0" dir="s" state="m"/>
    <connection from="19592287#0" to="19592287#1" fromLane="0" toLane="0" via=":203448329_0_0" dir="s" state="M"/>
    <connection from="19592287#0" to="19593901#0" fromLane="0" toLane="0" via=":203448329_1_0" dir="s" state="M"/>
    <connection from="19593892#0" to="19593892#1" fromLane="0" toLane="0" via=":1844867715_1_0" dir="s" state="m"/>
    <connection from="19593892#1" to="173720357#0" fromLane="0" toLane="0" via=":203464511_0_0" dir="s" state="m"/>
    <connection from="19593892#1" to="173720357#0" fromLane="0" toLane="1" via=":203464511_0_1" dir="s" state="m"/>
    <connection from="19593901#0" to="19596001#1" fromLane="0" toLane="0" via=":203464602_0_0" dir="r" state="M"/>
    <connection from="19593901#0" to="19593901#1" fromLane="0" toLane="0" via=":203464602_1_0" dir="s" state="M"/>
    <connection from="19593901#1" to="19593892#0" fromLane="0" toLane="0" via=":1241354554_3_0" dir="s" state="M"/>
    <connection from="19593901#1" to="108269525#2" fromLane="0" toLane="1" via=":1241354554_4_0" dir="l" state="M"/>
    <connection from="19596001#0" to="19596001#1" fromLane="0" toLane="0" via=":203464602_2_0" dir="s" state="m"/>
    <connection from="19596001#0" to="19596001#1" fromLane="1" toLane="1" via=":203464602_2_1" dir="s" state="m"/>
    <connection from="19596001#0" to="19593901#1" fromLane="1" toLane="0" via=":203464602_4_0" dir="l" state="m"/>
    <connection from="19603466#0" to="19592287#0" fromLane="0" toLane="0" via=":203448348_0_0" dir="s" state="M"/>
    <connection from="19603466#0" to="19603466#1" fromLane="0" toLane="0" via=":203448348_1_0" dir="s" state="M"/>
    <connection from="19603466#0" to="19603466#1" fromLane="1" toLane="1" via=":203448348_1_1" dir="s" state="M"/>
    <connection from="19603466#0" to="19603466#1" fromLane="2" toLane="2" via=":203448348_1_2" dir="s" state="M"/>
    <connection from="19603466#0" to="19603466#1" fromLane="3" toLane="3" via=":203448348_1_3" dir="s" state="M"/>
    <connection from="19603466#1" to="19603480" fromLane="0" toLane="0" via=":203448351_0_0" dir="s" state="M"/>
    <connection from="19603466#1" to="19603480" fromLane="1" toLane="1" via=":203448351_0_1" dir="s" state="M"/>
    <connection from="19603466#1" to="19603480" fromLane="2" toLane="2" via=":203448351_0_2" dir="s" state="M"/>
    <connection from="19603466#1" to="19603480" fromLane="3" toLane="3" via=":203448351_0_3" dir="s" state="M"/>
    <connection from="19603480" to="173720357#0" fromLane="0" toLane="0" via=":203464511_2_0" dir="s" state="M"/>
    <connection from="19603480" to="173720357#0" fromLane="1" toLane="1" via=":203464511_2_1" dir="s" state="M"/>
    <connection from="19603480" to="173720357#0" fromLane="2" toLane="2" via=":203464511_2_2" dir="s" state="M"/>
    <connection from="19603480" to="173720357#0" fromLane="3" toLane="3" via=":203464511_2_3" dir="s" state="M"/>
    <connection from="240000838#40" to="173720376" fromLane="0" toLane="0" via=":1844879453_2_0" dir="s" state="M"/>
    <connection from="240000838#40" to="246744934#0" fromLane="0" toLane="0" via=":1844879453_3_0" dir="s" state="M"/>
    <connection from="240000838#40" to="246744934#0" fromLane="0" toLane="1" via=":1844879453_3_1" dir="s" state="M"/>
    <connection from="240000838#40" to="-240000838#40" fromLane="0" toLane="0" via=":1844879453_5_0" dir="t" state="m"/>
    <connection from="246744934#0" to="180933392#0" fromLane="0" toLane="0" via=":1913883938_4_0" tl="1913883938" linkIndex="4" dir="r" state="o"/>
    <connection from="246744934#0" to="246744934#1" fromLane="0" toLane="0" via=":1913883938_5_0" tl="1913883938" linkIndex="5" dir="s" state="o"/>
    <connection from="246744934#0" to="246744934#1" fromLane="1" toLane="1" via=":1913883938_5_1" tl="1913883938" linkIndex="6" dir="s" state="o"/>
    <connection from="246744934#0" to="-246744934#0" fromLane="1" toLane="1" via=":1913883938_7_0" tl="1913883938" linkIndex="7" dir="t" state="o"/>
    <connection from="246744934#1" to="246744934#2" fromLane="0" toLane="0" via=":203433363_5_0" tl="203433363" linkIndex="5" dir="s" state="o"/>
    <connection from="246744934#1" to="246744934#2" fromLane="1" toLane="1" via=":203433363_5_1" tl="203433363" linkIndex="6" dir="s" state="o"/>
    <connection from="246744934#1" to="-246744934#1" fromLane="1" toLane="1" via=":203433363_7_0" tl="203433363" linkIndex="7" dir="t" state="o"/>
    <connection from="246744934#2" to="635462233" fromLane="0" toLane="0" via=":203433320_5_0" dir="s" state="m"/>
    <connection from="246744934#2" to="635462233" fromLane="1" toLane="1" via=":203433320_5_1" dir="s" state="m"/>
    <connection from="246744934#2" to="-246744934#2" fromLane="1" toLane="1" via=":203433320_7_0" dir="t" state="m"/>
    <connection from="277208926" to="634155175" fromLane="0" toLane="0" via=":202192528_0_0" dir="s" state="m"/>
    <connection from="277208926" to="634155175" fromLane="0" toLane="1" via=":202192528_0_1" dir="s" state="m"/>
    <connection from="277208927#0" to="277208927#1" fromLane="0" toLane="0" via=":1241354761_1_0" dir="s" state="m"/>
    <connection from="277208927#1" to="108161914#1" fromLane="0" toLane="0" via=":202186134_0_0" dir="s" state="m"/>
    <connection from="277208927#1" to="108161914#1" fromLane="0" toLane="1" via=":202186134_0_1" dir="s" state="m"/>
    <connection from="27828382#0" to="180933397#0" fromLane="0" toLane="0" via=":1913883944_0_0" dir="s" state="M"/>
    <connection from="27828382#0" to="27828382#1" fromLane="0" toLane="0" via=":1913883944_1_0" dir="s" state="M"/>
    <connection from="27828382#0" to="27828382#1" fromLane="1" toLane="1" via=":1913883944_1_1" dir="s" state="M"/>
    <connection from="27828382#0" to="27828382#1" fromLane="2" toLane="2" via=":1913883944_1_2" dir="s" state="M"/>
    <connection from="27828382#0" to="27828382#1" fromLane="3" toLane="3" via=":1913883944_1_3" dir="s" state="M"/>
    <connection from="27828382#1" to="27828382#2" fromLane="0" toLane="0" via=":1913884051_2_0" dir="s" state="M"/>
    <connection from="27828382#1" to="27828382#2" fromLane="1" toLane="1" via=":1913884051_2_1" dir="s" state="M"/>
    <connection from="27828382#1" to="27828382#2" fromLane="2" toLane="2" via=":1913884051_2_2" dir="s" state="M"/>
    <connection from="27828382#1" to="27828382#2" fromLane="3" toLane="3" via=":1913884051_2_3" dir="s" state="M"/>
    <connection from="27828382#2" to="19440902" fromLane="0" toLane="0" via=":202177572_0_0" dir="s" state="M"/>
    <connection from="27828382#2" to="27828382#3" fromLane="0" toLane="0" via=":202177572_1_0" dir="s" state="M"/>
    <connection from="27828382#2" to="27828382#3" fromLane="1" toLane="1" via=":202177572_1_1" dir="s" state="M"/>
    <connection from="27828382#2" to="27828382#3" fromLane="2" toLane="2" via=":202177572_1_2" dir="s" state="M"/>
    <connection from="27828382#2" to="27828382#3" fromLane="3" toLane="3" via=":202177572_1_3" dir="s" state="M"/>
    <connection from="27828382#3" to="27828382#4" fromLane="0" toLane="0" via=":202185444_2_0" dir="s" state="M"/>
    <connection from="27828382#3" to="27828382#4" fromLane="1" toLane="1" via=":202185444_2_1" dir="s" state="M"/>
    <connection from="27828382#3" to="27828382#4" fromLane="2" toLane="2" via=":202185444_2_2" dir="s" state="M"/>
    <connection from="27828382#3" to="27828382#4" fromLane="3" toLane="3" via=":202185444_2_3" dir="s" state="M"/>
    <connection from="27828382#4" to="19442635" fromLane="0" toLane="0" via=":202192541_0_0" dir="s" state="M"/>
    <connection from="27828382#4" to="27828382#5" fromLane="0" toLane="0" via=":202192541_1_0" dir="s" state="M"/>
    <connection from="27828382#4" to="27828382#5" fromLane="1" toLane="1" via=":202192541_1_1" dir="s" state="M"/>
    <connection from="27828382#4" to="27828382#5" fromLane="2" toLane="2" via=":202192541_1_2" dir="s" state="M"/>
    <connection from="27828382#4" to="27828382#5" fromLane="3" toLane="3" via=":202192541_1_3" dir="s" state="M"/>
    <connection from="27828382#5" to="108161916" fromLane="0" toLane="0" via=":306535021_0_0" dir="s" state="M"/>
    <connection from="27828382#5" to="108161916" fromLane="1" toLane="1" via=":306535021_0_1" dir="s" state="M"/>
    <connection from="27828382#5" to="108161916" fromLane="2" toLane="2" via=":306535021_0_2" dir="s" state="M"/>
    <connection from="27828382#5" to="108161916" fromLane="3" toLane="3" via=":306535021_0_3" dir="s" state="M"/>
    <connection from="373354004#12" to="180935178" fromLane="0" toLane="0" via=":1913922187_4_0" dir="s" state="M"/>
    <connection from="373354004#12" to="373354004#13" fromLane="0" toLane="0" via=":1913922187_5_0" dir="s" state="M"/>
    <connection from="373354004#12" to="373354004#13" fromLane="1" toLane="1" via=":1913922187_5_1" dir="s" state="M"/>
    <connection from="373354004#12" to="-373354004#12" fromLane="1" toLane="1" via=":1913922187_7_0" dir="t" state="m"/>
    <connection from="373354004#13" to="277208927#0" fromLane="0" toLane="0" via=":202186124_4_0" dir="r" state="m"/>
    <connection from="373354004#13" to="634155182" fromLane="0" toLane="0" via=":202186124_5_0" dir="s" state="m"/>
    <connection from="373354004#13" to="634155182" fromLane="1" toLane="1" via=":202186124_5_1" dir="s" state="m"/>
    <connection from="373354004#13" to="-373354004#13" fromLane="1" toLane="1" via=":202186124_7_0" dir="t" state="m"/>
    <connection from="41209660#0" to="41209660#1" fromLane="0" toLane="0" via=":503511124_0_0" dir="s" state="M"/>
    <connection from="41209660#0" to="41209660#1" fromLane="1" toLane="1" via=":503511124_0_1" dir="s" state="M"/>
    <connection from="41209661" to="41209660#0" fromLane="0" toLane="0" via=":203505444_4_0" dir="r" state="M"/>
    <connection from="41209661" to="561350062" fromLane="0" toLane="0" via=":203505444_5_0" dir="s" state="M"/>
    <connection from="41209661" to="-111322821" fromLane="0" toLane="1" via=":203505444_6_0" dir="l" state="M"/>
    <connection from="41209666" to="561350063" fromLane="0" toLane="0" via=":203453538_2_0" dir="s" state="M"/>
    <connection from="41209666" to="111322821" fromLane="0" toLane="0" via=":203453538_3_0" dir="l" state="M"/>
    <connection from="41209666" to="111322821" fromLane="0" toLane="1" via=":203453538_4_0" dir="l" state="M"/>
    <connection from="437517618#9" to="180933381" fromLane="0" toLane="0" via=":1913884026_0_0" dir="s" state="M"/>
    <connection from="437517618#9" to="743244154#0" fromLane="1" toLane="0" via=":1913884026_1_0" dir="s" state="M"/>
    <connection from="437517618#9" to="743244154#0" fromLane="1" toLane="1" via=":1913884026_1_1" dir="s" state="M"/>
    <connection from="561350062" to="19591627#1" fromLane="0" toLane="0" via=":203439585_1_0" dir="s" state="m"/>
    <connection from="561350063" to="173720354" fromLane="0" toLane="0" via=":503511149_0_0" dir="s" state="m"/>
    <connection from="561350063" to="173720354" fromLane="0" toLane="1" via=":503511149_0_1" dir="s" state="m"/>
    <connection from="579607523" to="683657787#1" fromLane="0" toLane="0" via=":1913883946_2_0" dir="s" state="M"/>
    <connection from="579664791" to="-373354004#13" fromLane="0" toLane="0" via=":202186124_8_0" dir="r" state="M"/>
    <connection from="579664791" to="277208927#0" fromLane="1" toLane="0" via=":202186124_9_0" dir="s" state="M"/>
    <connection from="579664791" to="634155182" fromLane="2" toLane="1" via=":202186124_10_0" dir="l" state="M"/>
    <connection from="634155175" to="108162173" fromLane="0" toLane="0" via=":202477466_0_0" dir="s" state="M"/>
    <connection from="634155175" to="108162173" fromLane="1" toLane="1" via=":202477466_0_1" dir="s" state="M"/>
    <connection from="634155175" to="108162173" fromLane="2" toLane="2" via=":202477466_0_2" dir="s" state="M"/>
    <connection from="634155175" to="108162173" fromLane="3" toLane="3" via=":202477466_0_3" dir="s" state="M"/>
    <connection from="634155178#0" to="-634155178#0" fromLane="1" toLane="1" via=":1241357374_0_0" dir="t" state="M"/>
    <connection from="634155182" to="763526298" fromLane="0" toLane="0" via=":7134819699_3_0" dir="s" state="M"/>
    <connection from="634155182" to="763526298" fromLane="1" toLane="1" via=":7134819699_3_1" dir="s" state="M"/>
    <connection from="634155182" to="-634155182" fromLane="1" toLane="1" via=":7134819699_5_0" dir="t" state="m"/>
    <connection from="634155184" to="108162054" fromLane="0" toLane="0" via=":306535019_0_0" dir="s" state="M"/>
    <connection from="634155184" to="108162054" fromLane="1" toLane="1" via=":306535019_0_1" dir="s" state="M"/>
    <connection from="634155184" to="108162054" fromLane="2" toLane="2" via=":306535019_0_2" dir="s" state="M"/>
    <connection from="634155184" to="108162054" fromLane="3" toLane="3" via=":306535019_0_3" dir="s" state="M"/>
    <connection from="635462233" to="159936721" fromLane="0" toLane="0" via=":203502847_3_0" dir="s" state="M"/>
    <connection from="635462233" to="159936721" fromLane="1" toLane="1" via=":203502847_3_1" dir="s" state="M"/>
    <connection from="635462233" to="-635462233" fromLane="1" toLane="1" via=":203502847_5_0" dir="t" state="m"/>
    <connection from="635462234" to="19591000#0" fromLane="0" toLane="0" via=":1241356401_0_0" dir="s" state="M"/>
    <connection from="635462234" to="173720363#0" fromLane="0" toLane="0" via=":1241356401_1_0" dir="s" state="M"/>
    <connection from="635462234" to="173720363#0" fromLane="1" toLane="1" via=":1241356401_1_1" dir="s" state="M"/>
    <connection from="635462234" to="173720363#0" fromLane="2" toLane="2" via=":1241356401_1_2" dir="s" state="M"/>
    <connection from="635462234" to="173720363#0" fromLane="3" toLane="3" via=":1241356401_1_3" dir="s" state="M"/>
    <connection from="635462235" to="173720368" fromLane="0" toLane="0" via=":1844879476_0_0" dir="s" state="M"/>
    <connection from="635462235" to="173720368" fromLane="1" toLane="1" via=":1844879476_0_1" dir="s" state="M"/>
    <connection from="635462235" to="173720368" fromLane="2" toLane="2" via=":1844879476_0_2" dir="s" state="M"/>
    <connection from="635462235" to="173720368" fromLane="3" toLane="3" via=":1844879476_0_3" dir="s" state="M"/>
    <connection from="635462236" to="173720379" fromLane="0" toLane="0" via=":203434370_3_0" tl="203434370" linkIndex="3" dir="l" state="o"/>
    <connection from="635462236" to="-635462236" fromLane="1" toLane="1" via=":203434370_4_0" tl="203434370" linkIndex="4" dir="t" state="o"/>
    <connection from="683657785#0" to="180933386" fromLane="0" toLane="0" via=":6403575874_0_0" dir="r" state="M"/>
    <connection from="683657785#0" to="683657785#1" fromLane="0" toLane="0" via=":6403575874_1_0" dir="s" state="M"/>
    <connection from="683657785#0" to="683657785#1" fromLane="1" toLane="1" via=":6403575874_1_1" dir="s" state="M"/>
    <connection from="683657785#1" to="683657786#0" fromLane="0" toLane="0" via=":202226927_3_0" dir="r" state="m"/>
    <connection from="683657785#1" to="111475251" fromLane="0" toLane="0" via=":202226927_4_0" dir="s" state="m"/>
    <connection from="683657785#1" to="111475251" fromLane="1" toLane="1" via=":202226927_4_1" dir="s" state="m"/>
    <connection from="683657785#1" to="683657787#0" fromLane="1" toLane="1" via=":202226927_6_0" dir="l" state="m"/>
    <connection from="683657786#0" to="683657786#1" fromLane="0" toLane="0" via=":1913883961_1_0" dir="s" state="m"/>
    <connection from="683657786#1" to="108161914#5" fromLane="0" toLane="0" via=":1913883940_0_0" dir="s" state="m"/>
    <connection from="683657786#1" to="108161914#5" fromLane="0" toLane="1" via=":1913883940_0_1" dir="s" state="m"/>
    <connection from="683657787#0" to="683657787#1" fromLane="0" toLane="0" via=":1913883946_0_0" dir="s" state="m"/>
    <connection from="683657787#0" to="683657787#1" fromLane="1" toLane="1" via=":1913883946_0_1" dir="s" state="m"/>
    <connection from="683657787#1" to="683657785#0" fromLane="0" toLane="0" via=":202300823_0_0" dir="l" state="M"/>
    <connection from="683657787#1" to="683657785#0" fromLane="1" toLane="1" via=":202300823_1_0" dir="l" state="M"/>
    <connection from="702197045#0" to="19591627#0" fromLane="0" toLane="0" via=":203505448_0_0" dir="s" state="M"/>
    <connection from="702197045#0" to="702197045#1" fromLane="0" toLane="0" via=":203505448_1_0" dir="s" state="M"/>
    <connection from="702197045#0" to="702197045#1" fromLane="1" toLane="1" via=":203505448_1_1" dir="s" state="M"/>
    <connection from="702197045#1" to="561350062" fromLane="0" toLane="0" via=":203505444_0_0" dir="r" state="m"/>
    <connection from="702197045#1" to="-111322821" fromLane="0" toLane="0" via=":203505444_1_0" dir="s" state="m"/>
    <connection from="702197045#1" to="-111322821" fromLane="1" toLane="1" via=":203505444_1_1" dir="s" state="m"/>
    <connection from="702197045#1" to="41209660#0" fromLane="1" toLane="1" via=":203505444_3_0" dir="t" state="m"/>
    <connection from="743244154#0" to="180933346#1" fromLane="0" toLane="0" via=":202229773_0_0" dir="r" state="m"/>
    <connection from="743244154#0" to="743244154#1" fromLane="0" toLane="0" via=":202229773_1_0" dir="s" state="m"/>
    <connection from="743244154#0" to="743244154#1" fromLane="1" toLane="1" via=":202229773_1_1" dir="s" state="m"/>
    <connection from="743244154#0" to="-743244154#0" fromLane="1" toLane="1" via=":202229773_3_0" dir="t" state="m"/>
    <connection from="743244154#1" to="-108162433" fromLane="0" toLane="0" via=":518264526_0_0" dir="s" state="M"/>
    <connection from="743244154#1" to="-108162433" fromLane="1" toLane="1" via=":518264526_0_1" dir="s" state="M"/>
    <connection from="743244154#1" to="-743244154#1" fromLane="1" toLane="1" via=":518264526_2_0" dir="t" state="m"/>
    <connection from="763526298" to="634155178#0" fromLane="0" toLane="0" via=":202192538_7_0" dir="s" state="m"/>
    <connection from="763526298" to="634155178#0" fromLane="1" toLane="1" via=":202192538_7_1" dir="s" state="m"/>
    <connection from="763526298" to="277208926" fromLane="1" toLane="0" via=":202192538_9_0" dir="l" state="m"/>
    <connection from="763526298" to="-763526298" fromLane="1" toLane="1" via=":202192538_10_0" dir="t" state="m"/>

    <connection from=":1241354554_0" to="19593892#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1241354554_1" to="108269525#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241354554_1" to="108269525#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241354554_3" to="19593892#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241354554_4" to="108269525#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1241354682_0" to="108161914#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241354682_0" to="108161914#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241354682_2" to="108161914#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241354682_2" to="108161914#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241354682_2" to="108161914#3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1241354682_2" to="108161914#3" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1241354761_0" to="277208927#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241354761_1" to="277208927#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241354935_0" to="108162324" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355114_0" to="108162005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355114_0" to="108162005" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355233_0" to="108162196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355254_0" to="-111475251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355254_0" to="-111475251" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355254_2" to="108162433" fromLane="0" toLane="1" via=":1241355254_6_0" dir="t" state="m"/>
    <connection from=":1241355254_6" to="108162433" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1241355254_3" to="108162433" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355254_3" to="108162433" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355254_5" to="-111475251" fromLane="0" toLane="1" via=":1241355254_7_0" dir="t" state="m"/>
    <connection from=":1241355254_7" to="-111475251" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1241355371_0" to="41209661" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355371_1" to="173720365#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355371_1" to="173720365#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355371_1" to="173720365#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1241355371_1" to="173720365#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1241355386_0" to="108162496" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355386_0" to="108162496" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355409_0" to="108162204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355410_0" to="111322763#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355410_1" to="19592274#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1241355485_0" to="-159936721" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355485_0" to="-159936721" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355485_2" to="635462236" fromLane="0" toLane="1" via=":1241355485_6_0" dir="t" state="m"/>
    <connection from=":1241355485_6" to="635462236" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1241355485_3" to="635462236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241355485_3" to="635462236" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241355485_5" to="-159936721" fromLane="0" toLane="1" via=":1241355485_7_0" dir="t" state="m"/>
    <connection from=":1241355485_7" to="-159936721" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1241356094_0" to="173720363#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241356094_0" to="173720363#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241356094_2" to="173720363#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241356094_2" to="173720363#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241356094_2" to="173720363#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1241356094_2" to="173720363#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1241356304_0" to="240000838#40" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1241356401_0" to="19591000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241356401_1" to="173720363#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1241356401_1" to="173720363#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1241356401_1" to="173720363#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1241356401_1" to="173720363#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1241357374_0" to="-634155178#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1844867707_0" to="173719160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844867707_1" to="173720363#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844867707_1" to="173720363#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844867707_1" to="173720363#3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844867707_1" to="173720363#3" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844867715_0" to="19593892#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844867715_1" to="19593892#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844867719_0" to="41888573" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844867719_1" to="173720363#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844867719_1" to="173720363#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844867719_1" to="173720363#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844867719_1" to="173720363#2" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879372_0" to="173720360" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879372_0" to="173720360" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879372_0" to="173720360" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879372_0" to="173720360" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879374_0" to="173720352" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879374_0" to="173720352" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879374_0" to="173720352" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879374_0" to="173720352" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879375_0" to="173720365#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879375_0" to="173720365#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879375_0" to="173720365#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879375_0" to="173720365#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879378_0" to="173720353" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879378_0" to="173720353" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879378_0" to="173720353" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879378_0" to="173720353" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879381_0" to="41209666" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879381_1" to="173720358#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879381_1" to="173720358#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879381_1" to="173720358#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879381_1" to="173720358#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879421_0" to="173720363#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879421_0" to="173720363#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879421_2" to="173720363#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879421_2" to="173720363#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879421_2" to="173720363#4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879421_2" to="173720363#4" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1844879453_0" to="-240000838#40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879453_1" to="246744934#0" fromLane="0" toLane="1" via=":1844879453_6_0" dir="t" state="m"/>
    <connection from=":1844879453_6" to="246744934#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1844879453_2" to="173720376" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879453_3" to="246744934#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879453_3" to="246744934#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879453_5" to="-240000838#40" fromLane="0" toLane="0" via=":1844879453_7_0" dir="t" state="m"/>
    <connection from=":1844879453_7" to="-240000838#40" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1844879458_0" to="180933392#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879458_1" to="180933392#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879476_0" to="173720368" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1844879476_0" to="173720368" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1844879476_0" to="173720368" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1844879476_0" to="173720368" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1913883938_0" to="-246744934#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883938_0" to="-246744934#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913883938_2" to="180933392#0" fromLane="0" toLane="0" via=":1913883938_8_0" dir="l" state="m"/>
    <connection from=":1913883938_8" to="180933392#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1913883938_3" to="246744934#1" fromLane="0" toLane="1" via=":1913883938_9_0" dir="t" state="m"/>
    <connection from=":1913883938_9" to="246744934#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1913883938_4" to="180933392#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1913883938_5" to="246744934#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883938_5" to="246744934#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913883938_7" to="-246744934#0" fromLane="0" toLane="1" via=":1913883938_10_0" dir="t" state="m"/>
    <connection from=":1913883938_10" to="-246744934#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1913883940_0" to="108161914#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883940_0" to="108161914#5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913883940_2" to="108161914#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883940_2" to="108161914#5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913883940_2" to="108161914#5" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1913883940_2" to="108161914#5" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1913883944_0" to="180933397#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883944_1" to="27828382#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883944_1" to="27828382#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913883944_1" to="27828382#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1913883944_1" to="27828382#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1913883946_0" to="683657787#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883946_0" to="683657787#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913883946_2" to="683657787#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883961_0" to="683657786#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883961_1" to="683657786#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883980_0" to="579607523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883980_1" to="180933344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883984_0" to="180933397#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913883984_1" to="180933346#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884005_0" to="180933346#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884005_1" to="180933346#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884026_0" to="180933381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884026_1" to="743244154#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884026_1" to="743244154#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913884026_3" to="-437517618#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884026_3" to="-437517618#9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913884047_0" to="437517618#9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1913884047_1" to="437517618#9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1913884047_2" to="437517618#9" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1913884051_0" to="27828382#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884051_0" to="27828382#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913884051_2" to="27828382#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913884051_2" to="27828382#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913884051_2" to="27828382#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1913884051_2" to="27828382#2" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1913922187_0" to="-373354004#12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913922187_0" to="-373354004#12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913922187_2" to="180935178" fromLane="0" toLane="0" via=":1913922187_8_0" dir="l" state="m"/>
    <connection from=":1913922187_8" to="180935178" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1913922187_3" to="373354004#13" fromLane="0" toLane="1" via=":1913922187_9_0" dir="t" state="m"/>
    <connection from=":1913922187_9" to="373354004#13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1913922187_4" to="180935178" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913922187_5" to="373354004#13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1913922187_5" to="373354004#13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1913922187_7" to="-373354004#12" fromLane="0" toLane="1" via=":1913922187_10_0" dir="t" state="m"/>
    <connection from=":1913922187_10" to="-373354004#12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202177572_0" to="19440902" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202177572_1" to="27828382#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202177572_1" to="27828382#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202177572_1" to="27828382#3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202177572_1" to="27828382#3" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202177579_0" to="19441652" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202177579_1" to="108162495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202185444_0" to="27828382#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202185444_0" to="27828382#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202185444_2" to="27828382#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202185444_2" to="27828382#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202185444_2" to="27828382#4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202185444_2" to="27828382#4" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202186118_0" to="19441728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186118_1" to="634155184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186118_1" to="634155184" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202186118_1" to="634155184" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202186118_1" to="634155184" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202186124_0" to="-373354004#13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186124_0" to="-373354004#13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202186124_2" to="277208927#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":202186124_3" to="634155182" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202186124_4" to="277208927#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202186124_5" to="634155182" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186124_5" to="634155182" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202186124_7" to="-373354004#13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202186124_8" to="-373354004#13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202186124_9" to="277208927#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186124_10" to="634155182" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":202186134_0" to="108161914#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186134_0" to="108161914#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202186134_2" to="108161914#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202186134_2" to="108161914#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202186134_2" to="108161914#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202186134_2" to="108161914#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202192528_0" to="634155175" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192528_0" to="634155175" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202192528_2" to="634155175" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192528_2" to="634155175" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202192528_2" to="634155175" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202192528_2" to="634155175" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202192538_0" to="277208926" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202192538_1" to="-763526298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192538_1" to="-763526298" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202192538_3" to="634155178#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202192538_4" to="634155178#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202192538_5" to="277208926" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192538_6" to="-763526298" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":202192538_7" to="634155178#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192538_7" to="634155178#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202192538_9" to="277208926" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":202192538_10" to="-763526298" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202192541_0" to="19442635" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192541_1" to="27828382#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202192541_1" to="27828382#5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202192541_1" to="27828382#5" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202192541_1" to="27828382#5" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202226927_0" to="683657787#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":202226927_1" to="683657786#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":202226927_2" to="111475251" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202226927_3" to="683657786#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202226927_4" to="111475251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202226927_4" to="111475251" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202226927_6" to="683657787#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":202226927_7" to="683657787#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202226927_8" to="683657786#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202226927_9" to="111475251" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":202229773_0" to="180933346#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202229773_1" to="743244154#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202229773_1" to="743244154#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202229773_3" to="-743244154#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202229773_4" to="-743244154#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":202229773_5" to="180933346#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202229773_6" to="743244154#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":202229773_7" to="-743244154#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202229773_7" to="-743244154#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202229773_9" to="180933346#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":202229773_10" to="743244154#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202236780_0" to="108162000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202236780_1" to="108161914#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202236780_1" to="108161914#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202236780_1" to="108161914#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202236780_1" to="108161914#2" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202258994_0" to="373354004#12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":202300823_0" to="683657785#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":202300823_1" to="683657785#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":202376276_0" to="108162153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202408520_0" to="108162413" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202408525_0" to="108162452" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202476620_0" to="635462234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202476620_0" to="635462234" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202476620_0" to="635462234" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202476620_0" to="635462234" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202476638_0" to="180933400" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202476638_1" to="108161914#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202476638_1" to="108161914#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202476638_1" to="108161914#4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202476638_1" to="108161914#4" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202476666_0" to="108162303" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202476666_0" to="108162303" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202476666_0" to="108162303" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202476666_0" to="108162303" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202476669_0" to="108162396" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202476669_0" to="108162396" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202476669_0" to="108162396" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202476669_0" to="108162396" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202477466_0" to="108162173" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202477466_0" to="108162173" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202477466_0" to="108162173" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202477466_0" to="108162173" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":202477470_0" to="108162065" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":202477470_0" to="108162065" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":202477470_0" to="108162065" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":202477470_0" to="108162065" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203433320_0" to="-246744934#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433320_0" to="-246744934#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203433320_2" to="635462233" fromLane="0" toLane="1" via=":203433320_8_0" dir="t" state="m"/>
    <connection from=":203433320_8" to="635462233" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203433320_3" to="635462233" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433320_4" to="-246744934#2" fromLane="0" toLane="1" via=":203433320_9_0" dir="l" state="m"/>
    <connection from=":203433320_9" to="-246744934#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":203433320_5" to="635462233" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433320_5" to="635462233" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203433320_7" to="-246744934#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203433325_0" to="19591000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433325_1" to="19591003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433363_0" to="-246744934#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433363_0" to="-246744934#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203433363_2" to="246744934#2" fromLane="0" toLane="1" via=":203433363_8_0" dir="t" state="m"/>
    <connection from=":203433363_8" to="246744934#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203433363_3" to="246744934#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203433363_4" to="-246744934#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":203433363_5" to="246744934#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203433363_5" to="246744934#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203433363_7" to="-246744934#1" fromLane="0" toLane="1" via=":203433363_9_0" dir="t" state="m"/>
    <connection from=":203433363_9" to="-246744934#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203434361_0" to="635462235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203434361_0" to="635462235" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203434361_2" to="635462235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203434361_2" to="635462235" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203434361_2" to="635462235" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203434361_2" to="635462235" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203434370_0" to="173720379" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203434370_1" to="-635462236" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203434370_2" to="-635462236" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":203434370_3" to="173720379" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203434370_4" to="-635462236" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203434375_0" to="19591150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203434375_1" to="173720357#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203434375_1" to="173720357#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203434375_1" to="173720357#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203434375_1" to="173720357#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203437520_0" to="111322887" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203437520_1" to="111322887" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":203439574_0" to="173720356#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203439574_0" to="173720356#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203439574_2" to="173720356#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203439574_2" to="173720356#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203439574_2" to="173720356#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203439574_2" to="173720356#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203439585_0" to="19591627#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203439585_1" to="19591627#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448121_0" to="19592273#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448121_1" to="19592273#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448150_0" to="19592274#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203448150_1" to="108162277#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448150_2" to="19592274#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448150_3" to="108162277#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203448329_0" to="19592287#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448329_1" to="19593901#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448348_0" to="19592287#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448348_1" to="19603466#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448348_1" to="19603466#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203448348_1" to="19603466#1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203448348_1" to="19603466#1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203448351_0" to="19603480" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203448351_0" to="19603480" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203448351_0" to="19603480" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203448351_0" to="19603480" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203453538_0" to="561350063" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203453538_1" to="111322821" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203453538_2" to="561350063" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203453538_3" to="111322821" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203453538_4" to="111322821" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":203464511_0" to="173720357#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203464511_0" to="173720357#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203464511_2" to="173720357#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203464511_2" to="173720357#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203464511_2" to="173720357#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203464511_2" to="173720357#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203464602_0" to="19596001#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203464602_1" to="19593901#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203464602_2" to="19596001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203464602_2" to="19596001#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203464602_4" to="19593901#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203491129_0" to="108162272" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203491129_0" to="108162272" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203491134_0" to="19596001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203491134_0" to="19596001#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203502847_0" to="-635462233" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203502847_0" to="-635462233" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203502847_2" to="159936721" fromLane="0" toLane="1" via=":203502847_6_0" dir="t" state="m"/>
    <connection from=":203502847_6" to="159936721" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203502847_3" to="159936721" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203502847_3" to="159936721" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203502847_5" to="-635462233" fromLane="0" toLane="1" via=":203502847_7_0" dir="t" state="m"/>
    <connection from=":203502847_7" to="-635462233" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203505444_0" to="561350062" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203505444_1" to="-111322821" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203505444_1" to="-111322821" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203505444_3" to="41209660#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203505444_4" to="41209660#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":203505444_5" to="561350062" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203505444_6" to="-111322821" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":203505444_7" to="41209660#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203505444_7" to="41209660#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203505444_9" to="561350062" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":203505444_10" to="-111322821" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":203505448_0" to="19591627#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203505448_1" to="702197045#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203505448_1" to="702197045#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203574939_0" to="19603466#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203574939_0" to="19603466#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203574939_0" to="19603466#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203574939_0" to="19603466#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203575298_0" to="27828382#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203575298_0" to="27828382#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203575298_0" to="27828382#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203575298_0" to="27828382#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203575576_0" to="173720356#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203575576_0" to="173720356#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203575576_0" to="173720356#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203575576_0" to="173720356#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":203575669_0" to="173720355" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203575669_0" to="173720355" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":203575669_0" to="173720355" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":203575669_0" to="173720355" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":306535019_0" to="108162054" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306535019_0" to="108162054" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":306535019_0" to="108162054" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":306535019_0" to="108162054" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":306535020_0" to="108161914#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306535020_0" to="108161914#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":306535020_0" to="108161914#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":306535020_0" to="108161914#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":306535021_0" to="108161916" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306535021_0" to="108161916" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":306535021_0" to="108161916" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":306535021_0" to="108161916" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":306535022_0" to="108162464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306535022_0" to="108162464" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":306535022_0" to="108162464" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":306535022_0" to="108162464" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":306535322_0" to="108162337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306535322_1" to="108162337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502879831_0" to="173720350" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502879831_0" to="173720350" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":502879831_0" to="173720350" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":502879831_0" to="173720350" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":502879835_0" to="173720361" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502879835_0" to="173720361" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":502879835_0" to="173720361" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":502879835_0" to="173720361" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":502881639_0" to="173720358#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502881639_0" to="173720358#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":502881639_0" to="173720358#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":502881639_0" to="173720358#0" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":502881723_0" to="173720351" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502881723_0" to="173720351" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":502881723_0" to="173720351" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":502881723_0" to="173720351" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":503511124_0" to="41209660#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503511124_0" to="41209660#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":503511149_0" to="173720354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503511149_0" to="173720354" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":503511149_2" to="173720354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":503511149_2" to="173720354" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":503511149_2" to="173720354" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":503511149_2" to="173720354" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":518264526_0" to="-108162433" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518264526_0" to="-108162433" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":518264526_2" to="-743244154#1" fromLane="0" toLane="1" via=":518264526_6_0" dir="t" state="m"/>
    <connection from=":518264526_6" to="-743244154#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":518264526_3" to="-743244154#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":518264526_3" to="-743244154#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":518264526_5" to="-108162433" fromLane="0" toLane="1" via=":518264526_7_0" dir="t" state="m"/>
    <connection from=":518264526_7" to="-108162433" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":5550966522_0" to="579664791" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5550966522_0" to="579664791" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5550966522_0" to="579664791" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":6403575874_0" to="180933386" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6403575874_1" to="683657785#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6403575874_1" to="683657785#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7134819699_0" to="-634155182" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7134819699_0" to="-634155182" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7134819699_2" to="763526298" fromLane="0" toLane="1" via=":7134819699_6_0" dir="t" state="m"/>
    <connection from=":7134819699_6" to="763526298" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":7134819699_3" to="763526298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7134819699_3" to="763526298" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7134819699_5" to="-634155182" fromLane="0" toLane="1" via=":7134819699_7_0" dir="t" state="m"/>
    <connection from=":7134819699_7" to="-634155182" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
