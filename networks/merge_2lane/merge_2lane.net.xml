<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T22:20:56.166870+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="networks/merge_2lane/merge_2lane.nod.xml"/>
        <edge-files value="networks/merge_2lane/merge_2lane.edg.xml"/>
        <connection-files value="networks/merge_2lane/merge_2lane.con.xml"/>
    </input>

    <output>
        <output-file value="networks/merge_2lane/merge_2lane.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="false"/>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="0"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-14.50,465.50,2.00" origBoundary="0.00,-14.50,465.50,2.00" projParameter="!"/>

    <edge id=":merge_0" function="internal">
        <lane id=":merge_0_0" index="0" speed="40.00" length="3.00" width="4.00" shape="228.50,-8.01 231.50,-8.00"/>
    </edge>
    <edge id=":merge_1" function="internal">
        <lane id=":merge_1_0" index="0" speed="40.00" length="3.00" width="4.00" shape="228.50,-4.00 231.50,-4.00"/>
        <lane id=":merge_1_1" index="1" speed="40.00" length="3.00" width="4.00" shape="228.50,0.00 231.50,0.00"/>
    </edge>
    <edge id=":merge_end_0" function="internal">
        <lane id=":merge_end_0_0" index="0" speed="40.00" length="8.00" width="4.00" shape="311.50,-4.00 319.50,-4.00"/>
        <lane id=":merge_end_0_1" index="1" speed="40.00" length="8.00" width="4.00" shape="311.50,0.00 319.50,0.00"/>
    </edge>

    <edge id="main_in" from="start" to="merge" priority="-1">
        <lane id="main_in_0" index="0" speed="40.00" length="228.50" width="4.00" shape="0.00,-4.00 228.50,-4.00"/>
        <lane id="main_in_1" index="1" speed="40.00" length="228.50" width="4.00" shape="0.00,0.00 228.50,0.00"/>
    </edge>
    <edge id="main_merge" from="merge" to="merge_end" priority="-1">
        <lane id="main_merge_0" index="0" speed="40.00" length="80.00" width="4.00" acceleration="1" shape="231.50,-8.00 311.50,-8.00"/>
        <lane id="main_merge_1" index="1" speed="40.00" length="80.00" width="4.00" shape="231.50,-4.00 311.50,-4.00"/>
        <lane id="main_merge_2" index="2" speed="40.00" length="80.00" width="4.00" shape="231.50,0.00 311.50,0.00"/>
    </edge>
    <edge id="main_out" from="merge_end" to="end" priority="-1">
        <lane id="main_out_0" index="0" speed="40.00" length="146.00" width="4.00" shape="319.50,-4.00 465.50,-4.00"/>
        <lane id="main_out_1" index="1" speed="40.00" length="146.00" width="4.00" shape="319.50,0.00 465.50,0.00"/>
    </edge>
    <edge id="ramp" from="ramp_start" to="merge" priority="-1" spreadType="center" shape="0.00,-14.50 150.00,-14.50 153.33,-14.47 156.67,-14.39 160.00,-14.25 163.33,-14.06 166.67,-13.83 170.00,-13.55 173.33,-13.23 176.67,-12.88 180.00,-12.49 183.33,-12.09 186.67,-11.67 190.00,-11.25 193.33,-10.83 196.67,-10.41 200.00,-10.01 203.33,-9.62 206.67,-9.27 210.00,-8.95 213.33,-8.67 216.67,-8.44 220.00,-8.25 223.33,-8.11 226.67,-8.03 230.00,-8.00">
        <lane id="ramp_0" index="0" speed="40.00" length="228.82" width="4.00" shape="0.00,-14.50 150.00,-14.50 153.33,-14.47 156.67,-14.39 160.00,-14.25 163.33,-14.06 166.67,-13.83 170.00,-13.55 173.33,-13.23 176.67,-12.88 180.00,-12.49 183.33,-12.09 186.67,-11.67 190.00,-11.25 193.33,-10.83 196.67,-10.41 200.00,-10.01 203.33,-9.62 206.67,-9.27 210.00,-8.95 213.33,-8.67 216.67,-8.44 220.00,-8.25 223.33,-8.11 226.67,-8.03 228.50,-8.01"/>
    </edge>

    <junction id="end" type="dead_end" x="465.50" y="2.00" incLanes="main_out_0 main_out_1" intLanes="" shape="465.50,-6.00 465.50,2.00"/>
    <junction id="merge" type="priority" x="230.00" y="2.00" incLanes="ramp_0 main_in_0 main_in_1" intLanes=":merge_0_0 :merge_1_0 :merge_1_1" shape="231.50,2.00 231.50,-10.00 228.50,-10.01 228.50,2.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="merge_end" type="priority" x="315.50" y="2.00" incLanes="main_merge_0 main_merge_1 main_merge_2" intLanes=":merge_end_0_0 :merge_end_0_1" shape="319.50,2.00 319.50,-6.00 311.50,-10.00 311.50,2.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ramp_start" type="dead_end" x="0.00" y="-14.50" incLanes="" intLanes="" shape="0.00,-12.50 -0.00,-16.50"/>
    <junction id="start" type="dead_end" x="0.00" y="2.00" incLanes="" intLanes="" shape="0.00,2.00 0.00,-6.00"/>

    <connection from="main_in" to="main_merge" fromLane="0" toLane="1" via=":merge_1_0" dir="s" state="M"/>
    <connection from="main_in" to="main_merge" fromLane="1" toLane="2" via=":merge_1_1" dir="s" state="M"/>
    <connection from="main_merge" to="main_out" fromLane="1" toLane="0" via=":merge_end_0_0" dir="s" state="M"/>
    <connection from="main_merge" to="main_out" fromLane="2" toLane="1" via=":merge_end_0_1" dir="s" state="M"/>
    <connection from="ramp" to="main_merge" fromLane="0" toLane="0" via=":merge_0_0" dir="s" state="M"/>

    <connection from=":merge_0" to="main_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_1" to="main_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":merge_1" to="main_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
