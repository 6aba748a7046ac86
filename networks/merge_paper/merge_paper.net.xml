<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T22:20:56.065622+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="networks/merge_paper/merge_paper.nod.xml"/>
        <edge-files value="networks/merge_paper/merge_paper.edg.xml"/>
        <connection-files value="networks/merge_paper/merge_paper.con.xml"/>
    </input>

    <output>
        <output-file value="networks/merge_paper/merge_paper.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-10.50,1435.50,2.00" origBoundary="0.00,-10.50,1435.50,2.00" projParameter="!"/>

    <edge id=":merge_0" function="internal">
        <lane id=":merge_0_0" index="0" speed="40.00" length="3.00" width="4.00" shape="218.50,-4.01 221.50,-4.00"/>
    </edge>
    <edge id=":merge_1" function="internal">
        <lane id=":merge_1_0" index="0" speed="40.00" length="3.00" width="4.00" shape="218.50,0.00 221.50,0.00"/>
    </edge>
    <edge id=":merge_end_0" function="internal">
        <lane id=":merge_end_0_0" index="0" speed="40.00" length="8.00" width="4.00" shape="331.50,0.00 339.50,0.00"/>
    </edge>

    <edge id="main_in" from="start" to="merge" priority="-1">
        <lane id="main_in_0" index="0" speed="40.00" length="218.50" width="4.00" shape="0.00,0.00 218.50,0.00"/>
    </edge>
    <edge id="main_merge" from="merge" to="merge_end" priority="-1">
        <lane id="main_merge_0" index="0" speed="40.00" length="110.00" width="4.00" acceleration="1" shape="221.50,-4.00 331.50,-4.00"/>
        <lane id="main_merge_1" index="1" speed="40.00" length="110.00" width="4.00" shape="221.50,0.00 331.50,0.00"/>
    </edge>
    <edge id="main_out" from="merge_end" to="end" priority="-1">
        <lane id="main_out_0" index="0" speed="40.00" length="1096.00" width="4.00" shape="339.50,0.00 1435.50,0.00"/>
    </edge>
    <edge id="ramp" from="ramp_start" to="merge" priority="-1" spreadType="center" shape="0.00,-10.50 100.00,-10.50 105.00,-10.47 110.00,-10.39 115.00,-10.25 120.00,-10.06 125.00,-9.83 130.00,-9.55 135.00,-9.23 140.00,-8.88 145.00,-8.49 150.00,-8.09 155.00,-7.67 160.00,-7.25 165.00,-6.83 170.00,-6.41 175.00,-6.01 180.00,-5.62 185.00,-5.27 190.00,-4.95 195.00,-4.67 200.00,-4.43 205.00,-4.25 210.00,-4.11 215.00,-4.03 220.00,-4.00">
        <lane id="ramp_0" index="0" speed="40.00" length="218.72" width="4.00" shape="-0.00,-10.50 100.00,-10.50 105.00,-10.47 110.00,-10.39 115.00,-10.25 120.00,-10.06 125.00,-9.83 130.00,-9.55 135.00,-9.23 140.00,-8.88 145.00,-8.49 150.00,-8.09 155.00,-7.67 160.00,-7.25 165.00,-6.83 170.00,-6.41 175.00,-6.01 180.00,-5.62 185.00,-5.27 190.00,-4.95 195.00,-4.67 200.00,-4.43 205.00,-4.25 210.00,-4.11 215.00,-4.03 218.50,-4.01"/>
    </edge>

    <junction id="end" type="dead_end" x="1435.50" y="2.00" incLanes="main_out_0" intLanes="" shape="1435.50,-2.00 1435.50,2.00"/>
    <junction id="merge" type="priority" x="220.00" y="2.00" incLanes="ramp_0 main_in_0" intLanes=":merge_0_0 :merge_1_0" shape="221.50,2.00 221.50,-6.00 218.50,-6.01 218.50,2.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="merge_end" type="priority" x="335.50" y="2.00" incLanes="main_merge_0 main_merge_1" intLanes=":merge_end_0_0" shape="339.50,2.00 339.50,-2.00 331.50,-6.00 331.50,2.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ramp_start" type="dead_end" x="0.00" y="-10.50" incLanes="" intLanes="" shape="0.00,-8.50 -0.00,-12.50"/>
    <junction id="start" type="dead_end" x="0.00" y="2.00" incLanes="" intLanes="" shape="0.00,2.00 0.00,-2.00"/>

    <connection from="main_in" to="main_merge" fromLane="0" toLane="1" via=":merge_1_0" dir="s" state="M"/>
    <connection from="main_merge" to="main_out" fromLane="1" toLane="0" via=":merge_end_0_0" dir="s" state="M"/>
    <connection from="ramp" to="main_merge" fromLane="0" toLane="0" via=":merge_0_0" dir="s" state="M"/>

    <connection from=":merge_0" to="main_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_1" to="main_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
