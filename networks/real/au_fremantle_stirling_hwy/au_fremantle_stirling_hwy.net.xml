<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T10:38:59.738353+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="tests/src/fremantle_placement/input.osm"/>
    </input>

    <output>
        <output-file value="au_fremantle_stirling_hwy.net.xml"/>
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

    <location netOffset="-382426.22,3545317.54" convBoundary="0.00,-0.00,298.12,279.16" origBoundary="115.753361,-32.037991,115.757932,-32.034321" projParameter="+proj=utm +zone=50 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.trunk" priority="13" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.trunk_link" priority="8" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":2955383906_0" function="internal">
        <lane id=":2955383906_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="19.45" length="3.22" shape="67.60,206.21 67.01,206.96 66.59,207.47 66.14,207.94 65.46,208.61"/>
    </edge>
    <edge id=":2955383906_1" function="internal">
        <lane id=":2955383906_1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.14" shape="69.99,208.70 67.69,210.90"/>
        <lane id=":2955383906_1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.14" shape="72.17,211.04 69.92,213.19"/>
    </edge>
    <edge id=":3022414624_0" function="internal">
        <lane id=":3022414624_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="8.74" shape="106.28,202.70 108.43,201.40 110.31,201.15 112.17,200.88 114.27,199.53"/>
        <lane id=":3022414624_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="8.74" shape="104.12,200.35 106.25,199.06 108.11,198.83 109.95,198.57 112.03,197.24"/>
    </edge>
    <edge id=":3022414627_0" function="internal">
        <lane id=":3022414627_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="8.81" shape="90.28,193.40 88.19,194.79 86.32,195.10 84.46,195.41 82.36,196.80"/>
        <lane id=":3022414627_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="8.81" shape="92.55,195.66 90.46,197.05 88.59,197.36 86.72,197.67 84.63,199.06"/>
    </edge>
    <edge id=":9635256628_0" function="internal">
        <lane id=":9635256628_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="19.45" length="3.44" shape="120.15,150.44 119.41,151.14 118.87,151.59 118.28,151.96 117.38,152.45"/>
        <lane id=":9635256628_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="19.45" length="4.35" shape="122.37,152.74 121.44,153.63 120.76,154.19 120.01,154.67 118.87,155.28"/>
    </edge>
    <edge id=":9635256628_2" function="internal">
        <lane id=":9635256628_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.90" shape="124.60,155.04 121.79,157.76"/>
        <lane id=":9635256628_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.90" shape="126.82,157.34 124.02,160.05"/>
        <lane id=":9635256628_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.90" shape="129.04,159.64 126.25,162.35"/>
    </edge>
    <edge id=":cluster_2955383912_2957153643_0" function="internal">
        <lane id=":cluster_2955383912_2957153643_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="19.45" length="3.22" shape="84.40,232.39 85.09,231.73 85.57,231.29 86.08,230.88 86.85,230.31"/>
    </edge>
    <edge id=":cluster_2955383912_2957153643_1" function="internal">
        <lane id=":cluster_2955383912_2957153643_1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="19.88" shape="82.16,230.11 96.29,216.25"/>
        <lane id=":cluster_2955383912_2957153643_1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="19.88" shape="79.93,227.82 94.12,213.89"/>
        <lane id=":cluster_2955383912_2957153643_1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="19.88" shape="77.69,225.53 91.95,211.53"/>
    </edge>
    <edge id=":cluster_3022414631_3022414632_60333631_0" function="internal">
        <lane id=":cluster_3022414631_3022414632_60333631_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="13.42" shape="105.12,174.00 101.45,177.07 98.32,178.62 95.72,178.64 93.66,177.15"/>
        <lane id=":cluster_3022414631_3022414632_60333631_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="16.49" shape="105.12,174.00 100.43,178.03 96.54,180.24 93.45,180.60 91.15,179.14"/>
    </edge>
    <edge id=":cluster_3022414631_3022414632_60333631_2" function="internal">
        <lane id=":cluster_3022414631_3022414632_60333631_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="19.60" shape="105.12,174.00 91.24,187.91"/>
        <lane id=":cluster_3022414631_3022414632_60333631_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="19.60" shape="107.35,176.29 93.51,190.17"/>
        <lane id=":cluster_3022414631_3022414632_60333631_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="19.60" shape="109.58,178.58 95.77,192.43"/>
    </edge>

    <edge id="1047823846" from="6285580942" to="9635256628" priority="13" type="highway.trunk" spreadType="center" shape="153.34,127.25 123.19,156.40">
        <lane id="1047823846_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="39.98" shape="148.89,122.65 120.15,150.44"/>
        <lane id="1047823846_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="39.98" shape="151.12,124.95 122.37,152.74"/>
        <lane id="1047823846_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="39.98" shape="153.34,127.25 124.60,155.04"/>
        <lane id="1047823846_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="39.98" shape="155.56,129.55 126.82,157.34"/>
        <lane id="1047823846_4" index="4" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="39.98" shape="157.79,131.85 129.04,159.64"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="292025661#0" from="25647198" to="2955383906" priority="8" type="highway.trunk_link" spreadType="center" shape="66.53,176.66 70.03,187.29 70.91,191.37 71.51,196.47 71.32,201.42 66.61,207.48">
        <lane id="292025661#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="31.52" shape="66.53,176.66 70.03,187.29 70.91,191.37 71.51,196.47 71.32,201.42 67.60,206.21"/>
    </edge>
    <edge id="292025662#0" from="3022414627" to="2955383906" priority="13" type="highway.trunk" spreadType="center" shape="86.32,195.10 81.58,199.85 78.53,202.91 69.96,210.92">
        <lane id="292025662#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="17.23" shape="82.36,196.80 80.45,198.72 77.42,201.76 69.99,208.70"/>
        <lane id="292025662#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="17.23" shape="84.63,199.06 82.71,200.98 79.64,204.06 72.17,211.04"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="292025666" from="cluster_2955383912_2957153643" to="2955383914" priority="8" type="highway.trunk_link" spreadType="center" shape="85.55,231.27 97.09,222.79 106.31,221.81 110.93,221.61">
        <lane id="292025666_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="26.60" shape="86.85,230.31 97.09,222.79 106.31,221.81 110.93,221.61"/>
    </edge>
    <edge id="298328321" from="cluster_3022414631_3022414632_60333631" to="3022414627" priority="13" type="highway.trunk" spreadType="center" shape="98.18,185.49 87.46,196.23">
        <lane id="298328321_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="4.56" shape="91.24,187.91 88.02,191.14"/>
        <lane id="298328321_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="4.56" shape="93.51,190.17 90.28,193.40"/>
        <lane id="298328321_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="4.56" shape="95.77,192.43 92.55,195.66"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="298328336" from="3022414624" to="3022417552" priority="13" type="highway.trunk" spreadType="center" shape="110.29,201.18 166.54,146.19 215.82,92.09 245.61,55.25 270.60,27.59 298.12,0.00">
        <lane id="298328336_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="271.47" shape="114.27,199.53 167.69,147.30 217.03,93.13 246.83,56.29 271.76,28.69 299.25,1.13"/>
        <lane id="298328336_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="271.47" shape="112.03,197.24 165.39,145.08 214.61,91.05 244.39,54.21 269.44,26.49 296.99,-1.13"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="298328362#1" from="cluster_3022414631_3022414632_60333631" to="3022417534" priority="13" type="highway.trunk" spreadType="center" shape="92.69,178.50 90.31,175.51">
        <lane id="298328362#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.37" shape="93.66,177.15 91.56,174.51"/>
        <lane id="298328362#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="3.37" shape="91.15,179.14 89.06,176.51"/>
        <param key="ref" value="204"/>
    </edge>
    <edge id="319289839#0" from="6285601383" to="cluster_2955383912_2957153643" priority="13" type="highway.trunk" spreadType="center" shape="51.53,257.80 82.20,227.83">
        <lane id="319289839#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="41.27" shape="54.88,261.24 84.40,232.39"/>
        <lane id="319289839#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="41.27" shape="52.65,258.95 82.16,230.11"/>
        <lane id="319289839#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="41.27" shape="50.41,256.66 79.93,227.82"/>
        <lane id="319289839#0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="41.27" shape="48.17,254.37 77.69,225.53"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="319289839#2" from="cluster_2955383912_2957153643" to="3022414624" priority="13" type="highway.trunk" spreadType="center" shape="94.12,213.89 95.24,212.86 99.27,209.15 109.21,200.01">
        <lane id="319289839#2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="16.53" shape="96.29,216.25 97.41,215.21 101.44,211.51 108.45,205.06"/>
        <lane id="319289839#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="16.53" shape="94.12,213.89 95.24,212.86 99.27,209.15 106.28,202.70"/>
        <lane id="319289839#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="16.53" shape="91.95,211.53 93.07,210.51 97.10,206.79 104.12,200.35"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="671208478#1" from="2955383906" to="6285580941" priority="13" type="highway.trunk" spreadType="center" shape="68.84,209.77 -1.12,278.01">
        <lane id="671208478#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="96.12" acceleration="1" shape="65.46,208.61 -3.35,275.72"/>
        <lane id="671208478#1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="96.12" shape="67.69,210.90 -1.12,278.01"/>
        <lane id="671208478#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="96.12" shape="69.92,213.19 1.12,280.31"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="671208480#0" from="9635256628" to="cluster_3022414631_3022414632_60333631" priority="13" type="highway.trunk" spreadType="center" shape="125.41,158.70 107.35,176.29">
        <lane id="671208480#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="23.27" shape="121.79,157.76 105.12,174.00"/>
        <lane id="671208480#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="23.27" shape="124.02,160.05 107.35,176.29"/>
        <lane id="671208480#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.67" length="23.27" shape="126.25,162.35 109.58,178.58"/>
        <param key="ref" value="5"/>
    </edge>
    <edge id="8067058#0" from="9635256628" to="25647208" priority="8" type="highway.trunk_link" spreadType="center" shape="119.85,152.95 102.52,162.09 97.26,162.57 90.62,162.21 81.16,160.29 65.67,154.26">
        <lane id="8067058#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="55.85" shape="117.38,152.45 102.06,160.53 97.23,160.97 90.82,160.62 81.61,158.75 66.25,152.77"/>
        <lane id="8067058#0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="22.22" length="55.85" shape="118.87,155.28 102.98,163.65 97.29,164.17 90.42,163.80 80.71,161.83 65.09,155.75"/>
    </edge>

    <tlLogic id="cluster_2955383912_2957153643" type="static" programID="0" offset="0">
        <phase duration="81" state="GGGG"/>
        <phase duration="4"  state="yyyy"/>
        <phase duration="5"  state="rrrr"/>
    </tlLogic>
    <tlLogic id="cluster_3022414631_3022414632_60333631" type="static" programID="0" offset="0">
        <phase duration="81" state="GGGGG"/>
        <phase duration="4"  state="yyyyy"/>
        <phase duration="5"  state="rrrrr"/>
    </tlLogic>

    <junction id="25647198" type="dead_end" x="66.53" y="176.66" incLanes="" intLanes="" shape="68.05,176.16 65.01,177.16"/>
    <junction id="25647208" type="dead_end" x="65.67" y="154.26" incLanes="8067058#0_0 8067058#0_1" intLanes="" shape="66.83,151.28 64.51,157.24"/>
    <junction id="2955383906" type="priority" x="69.96" y="210.92" incLanes="292025661#0_0 292025662#0_0 292025662#0_1" intLanes=":2955383906_0_0 :2955383906_1_0 :2955383906_1_1" shape="66.33,205.23 68.86,207.19 68.90,207.53 73.27,212.21 71.04,214.33 64.34,207.46 65.13,206.68 65.39,206.40 65.65,206.10 65.94,205.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2955383914" type="dead_end" x="110.93" y="221.61" incLanes="292025666_0" intLanes="" shape="111.00,223.21 110.86,220.01"/>
    <junction id="3022414624" type="priority" x="110.29" y="201.18" incLanes="319289839#2_0 319289839#2_1 319289839#2_2" intLanes=":3022414624_0_0 :3022414624_0_1" shape="110.91,196.10 115.39,200.67 109.53,206.23 103.03,199.17 105.79,197.76 107.01,197.67 108.22,197.57 109.50,197.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3022414627" type="priority" x="86.32" y="195.10" incLanes="298328321_0 298328321_1 298328321_2" intLanes=":3022414627_0_0 :3022414627_0_1" shape="86.89,190.01 93.68,196.79 90.95,198.35 88.49,198.63 87.19,199.09 85.76,200.19 81.23,195.67">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3022417534" type="dead_end" x="90.31" y="175.51" incLanes="298328362#1_0 298328362#1_1" intLanes="" shape="92.81,173.52 87.81,177.50"/>
    <junction id="3022417552" type="dead_end" x="298.12" y="-0.00" incLanes="298328336_0 298328336_1" intLanes="" shape="300.39,2.26 295.85,-2.26"/>
    <junction id="6285580941" type="dead_end" x="0.00" y="279.16" incLanes="671208478#1_0 671208478#1_1 671208478#1_2" intLanes="" shape="-4.47,274.58 2.23,281.45"/>
    <junction id="6285580942" type="dead_end" x="154.45" y="128.40" incLanes="" intLanes="" shape="158.90,133.00 147.78,121.50"/>
    <junction id="6285601383" type="dead_end" x="51.53" y="257.80" incLanes="" intLanes="" shape="47.06,253.22 56.00,262.38"/>
    <junction id="9635256628" type="priority" x="124.30" y="157.55" incLanes="1047823846_0 1047823846_1 1047823846_2 1047823846_3 1047823846_4" intLanes=":9635256628_0_0 :9635256628_0_1 :9635256628_2_0 :9635256628_2_1 :9635256628_2_2" shape="119.04,149.29 130.16,160.79 127.37,163.49 120.67,156.62 119.62,156.69 116.63,151.03 117.60,150.50 117.93,150.29 118.23,150.05 118.58,149.73">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="cluster_2955383912_2957153643" type="traffic_light" x="88.70" y="221.45" incLanes="319289839#0_0 319289839#0_1 319289839#0_2 319289839#0_3" intLanes=":cluster_2955383912_2957153643_0_0 :cluster_2955383912_2957153643_1_0 :cluster_2955383912_2957153643_1_1 :cluster_2955383912_2957153643_1_2" shape="90.87,210.36 97.37,217.42 93.87,220.66 90.37,223.93 87.35,226.84 85.28,228.94 84.64,229.81 85.90,229.02 87.80,231.60 86.91,232.27 86.61,232.51 86.32,232.77 85.97,233.09 85.52,233.54 76.57,224.38">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cluster_3022414631_3022414632_60333631" type="traffic_light" x="98.66" y="179.33" incLanes="671208480#0_0 671208480#0_1 671208480#0_2" intLanes=":cluster_3022414631_3022414632_60333631_0_0 :cluster_3022414631_3022414632_60333631_0_1 :cluster_3022414631_3022414632_60333631_2_0 :cluster_3022414631_3022414632_60333631_2_1 :cluster_3022414631_3022414632_60333631_2_2" shape="104.00,172.85 110.70,179.73 96.91,193.56 90.11,186.78 91.34,184.78 91.47,183.70 91.27,182.57 90.75,181.38 89.90,180.14 94.91,176.15 97.03,177.17 98.43,176.89 100.06,176.08 101.92,174.73">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>

    <connection from="1047823846" to="8067058#0" fromLane="0" toLane="0" via=":9635256628_0_0" dir="L" state="M"/>
    <connection from="1047823846" to="8067058#0" fromLane="1" toLane="1" via=":9635256628_0_1" dir="L" state="M"/>
    <connection from="1047823846" to="671208480#0" fromLane="2" toLane="0" via=":9635256628_2_0" dir="s" state="M"/>
    <connection from="1047823846" to="671208480#0" fromLane="3" toLane="1" via=":9635256628_2_1" dir="s" state="M"/>
    <connection from="1047823846" to="671208480#0" fromLane="4" toLane="2" via=":9635256628_2_2" dir="s" state="M"/>
    <connection from="292025661#0" to="671208478#1" fromLane="0" toLane="0" via=":2955383906_0_0" dir="s" state="M"/>
    <connection from="292025662#0" to="671208478#1" fromLane="0" toLane="1" via=":2955383906_1_0" dir="s" state="M"/>
    <connection from="292025662#0" to="671208478#1" fromLane="1" toLane="2" via=":2955383906_1_1" dir="s" state="M"/>
    <connection from="298328321" to="292025662#0" fromLane="1" toLane="0" via=":3022414627_0_0" dir="s" state="M"/>
    <connection from="298328321" to="292025662#0" fromLane="2" toLane="1" via=":3022414627_0_1" dir="s" state="M"/>
    <connection from="319289839#0" to="292025666" fromLane="0" toLane="0" via=":cluster_2955383912_2957153643_0_0" tl="cluster_2955383912_2957153643" linkIndex="0" dir="L" state="O"/>
    <connection from="319289839#0" to="319289839#2" fromLane="1" toLane="0" via=":cluster_2955383912_2957153643_1_0" tl="cluster_2955383912_2957153643" linkIndex="1" dir="s" state="O"/>
    <connection from="319289839#0" to="319289839#2" fromLane="2" toLane="1" via=":cluster_2955383912_2957153643_1_1" tl="cluster_2955383912_2957153643" linkIndex="2" dir="s" state="O"/>
    <connection from="319289839#0" to="319289839#2" fromLane="3" toLane="2" via=":cluster_2955383912_2957153643_1_2" tl="cluster_2955383912_2957153643" linkIndex="3" dir="s" state="O"/>
    <connection from="319289839#2" to="298328336" fromLane="1" toLane="0" via=":3022414624_0_0" dir="s" state="M"/>
    <connection from="319289839#2" to="298328336" fromLane="2" toLane="1" via=":3022414624_0_1" dir="s" state="M"/>
    <connection from="671208480#0" to="298328362#1" fromLane="0" toLane="0" via=":cluster_3022414631_3022414632_60333631_0_0" tl="cluster_3022414631_3022414632_60333631" linkIndex="0" dir="l" state="O"/>
    <connection from="671208480#0" to="298328362#1" fromLane="0" toLane="1" via=":cluster_3022414631_3022414632_60333631_0_1" tl="cluster_3022414631_3022414632_60333631" linkIndex="1" dir="l" state="O"/>
    <connection from="671208480#0" to="298328321" fromLane="0" toLane="0" via=":cluster_3022414631_3022414632_60333631_2_0" tl="cluster_3022414631_3022414632_60333631" linkIndex="2" dir="s" state="O"/>
    <connection from="671208480#0" to="298328321" fromLane="1" toLane="1" via=":cluster_3022414631_3022414632_60333631_2_1" tl="cluster_3022414631_3022414632_60333631" linkIndex="3" dir="s" state="O"/>
    <connection from="671208480#0" to="298328321" fromLane="2" toLane="2" via=":cluster_3022414631_3022414632_60333631_2_2" tl="cluster_3022414631_3022414632_60333631" linkIndex="4" dir="s" state="O"/>

    <connection from=":2955383906_0" to="671208478#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2955383906_1" to="671208478#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2955383906_1" to="671208478#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":3022414624_0" to="298328336" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3022414624_0" to="298328336" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3022414627_0" to="292025662#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3022414627_0" to="292025662#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9635256628_0" to="8067058#0" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":9635256628_0" to="8067058#0" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":9635256628_2" to="671208480#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9635256628_2" to="671208480#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9635256628_2" to="671208480#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_2955383912_2957153643_0" to="292025666" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":cluster_2955383912_2957153643_1" to="319289839#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2955383912_2957153643_1" to="319289839#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_2955383912_2957153643_1" to="319289839#2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_3022414631_3022414632_60333631_0" to="298328362#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_3022414631_3022414632_60333631_0" to="298328362#1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_3022414631_3022414632_60333631_2" to="298328321" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_3022414631_3022414632_60333631_2" to="298328321" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_3022414631_3022414632_60333631_2" to="298328321" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
