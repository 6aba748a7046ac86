<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T10:38:58.557930+00:00 by Eclipse SUMO netconvert 1.29.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="BadHersfeld/osm/osm_edited.net.xml.gz"/>
    </input>

    <output>
        <output-file value="de_bad_hersfeld_a4.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.in-boundary value="6700,5400,8700,7000"/>
        <keep-edges.by-type value="highway.motorway,highway.motorway_link"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <walkingareas value="1"/>
    </pedestrian>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-543074.33,-5627577.65" convBoundary="6383.51,6076.22,13220.36,9344.51" origBoundary="9.611217,50.723113,9.826982,50.917305" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="27.78" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="16.67" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1672438096_0" function="internal">
        <lane id=":1672438096_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="3.30" shape="7692.71,6215.75 7691.74,6215.69 7691.06,6215.68 7690.40,6215.73 7689.42,6215.85"/>
    </edge>
    <edge id=":1672438096_1" function="internal">
        <lane id=":1672438096_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.32" shape="7692.93,6212.56 7689.63,6212.35"/>
        <lane id=":1672438096_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.32" shape="7693.14,6209.37 7689.81,6209.15"/>
    </edge>
    <edge id=":1672439076_0" function="internal">
        <lane id=":1672439076_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="3.13" shape="7525.95,6206.54 7522.84,6206.17"/>
    </edge>
    <edge id=":1672439076_1" function="internal">
        <lane id=":1672439076_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.51" shape="7526.62,6203.22 7523.08,6202.98"/>
        <lane id=":1672439076_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.51" shape="7526.80,6200.03 7523.33,6199.79"/>
    </edge>
    <edge id=":1672507080_0" function="internal">
        <lane id=":1672507080_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="12.64" shape="7904.31,6208.41,9.84 7912.28,6208.90"/>
        <lane id=":1672507080_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="12.64" shape="7904.16,6211.61,9.83 7912.04,6212.09"/>
    </edge>
    <edge id=":1672507083_0" function="internal">
        <lane id=":1672507083_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.26" shape="7883.85,6223.66 7881.37,6224.00 7879.79,6225.01 7878.20,6226.03 7875.72,6226.41"/>
        <lane id=":1672507083_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.26" shape="7883.85,6223.66 7875.88,6223.21"/>
        <lane id=":1672507083_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.26" shape="7884.05,6220.47 7876.04,6220.02"/>
    </edge>
    <edge id=":1909930939_0" function="internal">
        <lane id=":1909930939_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.27" shape="6901.59,6170.88 6901.28,6170.88"/>
        <lane id=":1909930939_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.27" shape="6901.58,6167.68 6901.35,6167.68"/>
    </edge>
    <edge id=":2365400027_0" function="internal">
        <lane id=":2365400027_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.50" length="8.96" shape="7762.23,6093.86 7760.19,6092.11 7758.79,6090.82 7757.23,6089.92 7754.71,6089.39"/>
    </edge>
    <edge id=":2365400027_1" function="internal">
        <lane id=":2365400027_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="8.96" shape="7763.63,6090.21 7754.71,6089.39"/>
    </edge>
    <edge id=":25418736_0" function="internal">
        <lane id=":25418736_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="6.92" shape="7638.85,6312.35 7637.36,6310.97 7636.60,6309.76 7635.83,6308.54 7634.34,6307.18"/>
    </edge>
    <edge id=":25418736_1" function="internal">
        <lane id=":25418736_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="12.22" length="6.23" shape="7637.28,6304.70 7638.02,6306.40 7638.56,6307.59 7639.32,6308.59 7640.72,6309.75"/>
    </edge>
    <edge id=":25418740_0" function="internal">
        <lane id=":25418740_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="7.78" shape="7682.78,6330.98 7680.49,6330.74 7678.92,6330.53 7677.36,6330.26 7675.10,6329.81"/>
    </edge>
    <edge id=":25418740_1" function="internal">
        <lane id=":25418740_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="7.83" shape="7675.73,6326.68 7678.02,6326.63 7679.56,6325.78 7681.11,6324.87 7683.44,6324.61"/>
        <lane id=":25418740_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="7.83" shape="7675.73,6326.68 7677.90,6327.11 7679.40,6327.37 7680.90,6327.56 7683.11,6327.79"/>
    </edge>
    <edge id=":2675499058_0" function="internal">
        <lane id=":2675499058_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.27" shape="7249.43,6169.43 7251.92,6169.06 7253.51,6168.04 7255.10,6167.02 7257.59,6166.65"/>
        <lane id=":2675499058_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.27" shape="7249.43,6169.43 7257.42,6169.85"/>
        <lane id=":2675499058_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.27" shape="7249.26,6172.62 7257.25,6173.04"/>
    </edge>
    <edge id=":2675499060_0" function="internal">
        <lane id=":2675499060_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="7354.55,6192.30 7346.57,6191.79"/>
        <lane id=":2675499060_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="7354.75,6189.11 7346.78,6188.59"/>
    </edge>
    <edge id=":286944681_0" function="internal">
        <lane id=":286944681_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.39" shape="7524.26,6183.39 7525.26,6183.44 7525.95,6183.43 7526.64,6183.35 7527.63,6183.16"/>
    </edge>
    <edge id=":286944681_1" function="internal">
        <lane id=":286944681_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.37" shape="7524.07,6186.58 7527.45,6186.79"/>
        <lane id=":286944681_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.37" shape="7523.89,6189.78 7527.24,6189.98"/>
    </edge>
    <edge id=":6964544431_0" function="internal">
        <lane id=":6964544431_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.55" length="0.30" shape="7082.42,6160.38 7082.71,6160.40"/>
        <lane id=":6964544431_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.55" length="0.30" shape="7082.23,6163.58 7082.53,6163.60"/>
    </edge>
    <edge id=":76471701_0" function="internal">
        <lane id=":76471701_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.42" shape="7694.08,6193.22 7695.05,6193.54 7695.72,6193.71 7696.41,6193.80 7697.42,6193.87"/>
    </edge>
    <edge id=":76471701_1" function="internal">
        <lane id=":76471701_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.43" shape="7693.81,6196.86 7697.23,6197.06"/>
        <lane id=":76471701_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.43" shape="7693.61,6200.05 7697.05,6200.25"/>
    </edge>
    <edge id=":835729234_0" function="internal">
        <lane id=":835729234_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.59" length="17.28" shape="7725.93,6341.19 7722.63,6338.73 7718.67,6336.47 7714.49,6334.74 7710.51,6333.83"/>
    </edge>
    <edge id=":835729234_1" function="internal">
        <lane id=":835729234_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="17.43" shape="7727.80,6335.98 7710.51,6333.83"/>
    </edge>
    <edge id=":835729234_2" function="internal">
        <lane id=":835729234_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5.82" length="2.66" shape="7727.80,6335.98 7725.36,6334.94"/>
    </edge>
    <edge id=":835729234_5" function="internal">
        <lane id=":835729234_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5.82" length="10.26" shape="7725.36,6334.94 7724.45,6334.55 7722.55,6331.90 7722.55,6329.04 7724.92,6326.96"/>
    </edge>
    <edge id=":835729234_3" function="internal">
        <lane id=":835729234_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="13.92" shape="7711.17,6327.46 7715.54,6327.92 7718.85,6328.12 7721.75,6327.86 7724.92,6326.96"/>
    </edge>
    <edge id=":835729234_4" function="internal">
        <lane id=":835729234_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="17.49" shape="7710.84,6330.65 7728.20,6332.81"/>
    </edge>
    <edge id=":835729239_0" function="internal">
        <lane id=":835729239_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="8.86" shape="7688.59,6078.12 7691.17,6077.20 7692.79,6075.92 7694.41,6074.83 7697.03,6074.46"/>
        <lane id=":835729239_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="8.86" shape="7688.59,6078.12 7691.03,6077.73 7692.71,6077.56 7694.40,6077.55 7696.87,6077.65"/>
    </edge>

    <edge id="-244477227" from="25418740" to="835729234" priority="9" type="highway.motorway_link">
        <lane id="-244477227_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="27.87" shape="7683.44,6324.61 7711.17,6327.46">
            <param key="origId" value="244477227"/>
        </lane>
        <lane id="-244477227_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="27.87" shape="7683.11,6327.79 7710.84,6330.65">
            <param key="origId" value="244477227"/>
        </lane>
    </edge>
    <edge id="-244477229#1" from="835729234" to="cluster_1672439092_1672439108" priority="9" type="highway.motorway_link" shape="7710.49,6332.22 7735.36,6335.31 7742.81,6336.24">
        <lane id="-244477229#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="20.68" shape="7728.20,6332.81 7735.56,6333.72 7748.72,6335.37">
            <param key="origId" value="244477229"/>
        </lane>
        <param key="origTo" value="1672439092"/>
    </edge>
    <edge id="-244477230" from="25418736" to="25418740" priority="9" type="highway.motorway_link" shape="7640.62,6311.65 7652.76,6320.39 7665.07,6326.18 7679.19,6329.00">
        <lane id="-244477230_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="39.45" shape="7640.72,6309.75 7653.57,6319.01 7665.57,6324.65 7675.73,6326.68">
            <param key="origId" value="244477230"/>
        </lane>
    </edge>
    <edge id="154751812" from="1672439076" to="2675499060" priority="14" type="highway.motorway" spreadType="center" shape="7524.77,6203.11 7511.51,6202.10 7350.56,6192.05">
        <lane id="154751812_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="168.87" acceleration="1" shape="7522.84,6206.17 7511.29,6205.29 7354.35,6195.49" changeRight="authority">
            <param key="origId" value="154751812 482098871"/>
        </lane>
        <lane id="154751812_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="168.87" shape="7523.08,6202.98 7511.51,6202.10 7354.55,6192.30" changeRight="authority">
            <param key="origId" value="154751812 482098871"/>
        </lane>
        <lane id="154751812_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="168.87" shape="7523.33,6199.79 7511.73,6198.91 7354.75,6189.11">
            <param key="origId" value="154751812 482098871"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="154751819" from="1672438984" to="6964544431" priority="14" type="highway.motorway" spreadType="center" shape="6406.02,6148.42 6439.05,6149.35 6470.12,6149.99 6510.35,6150.23 6638.26,6151.51 6769.93,6153.54 6833.30,6154.53 6859.68,6154.91 6964.10,6157.13 7025.95,6158.60 7082.47,6161.99">
        <lane id="154751819_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="676.50" shape="6406.07,6146.82 6439.09,6147.75 6470.14,6148.39 6510.36,6148.63 6638.28,6149.91 6769.95,6151.94 6833.32,6152.93 6859.71,6153.31 6964.14,6155.53 7026.02,6157.00 7082.42,6160.38">
            <param key="origId" value="154751819 154751778 154751836 34160112 37933507 37933506"/>
        </lane>
        <lane id="154751819_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="676.50" shape="6405.97,6150.02 6439.01,6150.95 6470.10,6151.59 6510.34,6151.83 6638.24,6153.11 6769.91,6155.14 6833.28,6156.13 6859.65,6156.51 6964.06,6158.73 7025.88,6160.20 7082.23,6163.58">
            <param key="origId" value="154751819 154751778 154751836 34160112 37933507 37933506"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="154751823" from="286944681" to="76471701" priority="14" type="highway.motorway" spreadType="center" shape="7525.66,6188.28 7556.60,6190.25 7637.46,6194.94 7695.41,6198.56">
        <lane id="154751823_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.67" shape="7527.45,6186.79 7556.70,6188.65 7637.56,6193.34 7693.81,6196.86">
            <param key="origId" value="154751823 154751851"/>
        </lane>
        <lane id="154751823_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.67" shape="7527.24,6189.98 7556.50,6191.85 7637.36,6196.54 7693.61,6200.05">
            <param key="origId" value="154751823 154751851"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="154751884" from="25418736" to="1672439076" priority="9" type="highway.motorway_link" spreadType="center" shape="7640.62,6311.65 7631.22,6304.96 7614.29,6279.69 7601.89,6252.89 7590.80,6237.94 7582.56,6229.98 7570.11,6221.09 7556.20,6214.52 7543.68,6209.36 7524.52,6206.31">
        <lane id="154751884_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="156.02" shape="7634.34,6307.18 7631.22,6304.96 7614.29,6279.69 7601.89,6252.89 7590.80,6237.94 7582.56,6229.98 7570.11,6221.09 7556.20,6214.52 7543.68,6209.36 7525.95,6206.54">
            <param key="origId" value="154751884 26205482"/>
        </lane>
    </edge>
    <edge id="154751888" from="1672438096" to="25418736" priority="9" type="highway.motorway_link" spreadType="center" shape="7691.08,6215.64 7675.88,6217.53 7668.03,6219.87 7655.95,6225.41 7643.32,6234.66 7632.97,6251.82 7629.26,6265.51 7629.62,6281.77 7633.46,6296.76 7640.62,6311.65">
        <lane id="154751888_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="125.55" shape="7689.42,6215.85 7675.88,6217.53 7668.03,6219.87 7655.95,6225.41 7643.32,6234.66 7632.97,6251.82 7629.26,6265.51 7629.62,6281.77 7633.46,6296.76 7637.28,6304.70">
            <param key="origId" value="154751888"/>
        </lane>
    </edge>
    <edge id="154765698" from="1672507083" to="1672438096" priority="14" type="highway.motorway" spreadType="center" shape="7879.87,6223.41 7787.10,6218.84 7747.26,6216.18 7691.29,6212.45">
        <lane id="154765698_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="183.27" shape="7875.72,6226.41 7786.91,6222.03 7747.05,6219.37 7692.71,6215.75">
            <param key="origId" value="154765698 154751813 154751850"/>
        </lane>
        <lane id="154765698_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="183.27" shape="7875.88,6223.21 7787.10,6218.84 7747.26,6216.18 7692.93,6212.56">
            <param key="origId" value="154765698 154751813 154751850"/>
        </lane>
        <lane id="154765698_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="183.27" shape="7876.04,6220.02 7787.29,6215.65 7747.47,6212.99 7693.14,6209.37">
            <param key="origId" value="154765698 154751813 154751850"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="154765708" from="1672507080" to="1672507680" priority="14" type="highway.motorway" spreadType="center" shape="7908.21,6210.20 7929.41,6211.79 7944.78,6212.33 8085.56,6222.61 8121.40,6227.13 8175.24,6238.92 8210.64,6249.66 8252.13,6264.73 8276.48,6275.37 8316.93,6295.26 8352.99,6317.81 8417.03,6363.09 8516.06,6436.95 8541.29,6454.73 8556.06,6465.13 8588.20,6483.47 8633.48,6505.41 8686.84,6525.27 8731.26,6537.82 8769.10,6546.78 8817.75,6552.77 8863.85,6555.41 8909.89,6554.53 8956.94,6549.33 9001.60,6541.98 9047.25,6529.57 9183.53,6487.22 9270.07,6459.98 9339.95,6438.04 9374.14,6428.34 9409.74,6420.99 9446.28,6414.38 9482.20,6409.01 9554.39,6403.99 9627.71,6407.14 9709.25,6417.74 9786.83,6435.13 9837.62,6451.53 9889.62,6471.59 10002.17,6527.43 10065.91,6559.12 10126.46,6588.90 10163.90,6605.08 10191.97,6615.20 10227.19,6625.37 10265.31,6634.15 10300.25,6638.91 10334.04,6642.68 10369.09,6644.18 10402.43,6642.87 10437.48,6640.96 10514.43,6636.48 10634.29,6629.54 10674.96,6630.06 10710.92,6632.13 10757.63,6637.89 10798.81,6645.24 10828.35,6652.68 10862.63,6663.74 10895.15,6674.64 10927.71,6687.29 10965.95,6705.28 11002.60,6724.29 11040.14,6747.97 11084.39,6779.94 11126.26,6815.63 11155.67,6843.55 11190.66,6883.06 11225.29,6924.29 11347.89,7073.59 11385.84,7120.19 11418.12,7156.41 11457.00,7192.38 11498.56,7225.49 11543.81,7254.98 11576.17,7273.36 11627.30,7295.10 11710.95,7323.37 11793.88,7349.96 11887.85,7380.60 11922.93,7397.05 11955.51,7413.76 12004.37,7443.69 12045.57,7473.97 12076.94,7501.65 12108.16,7533.72 12138.53,7569.84 12165.91,7606.93 12188.34,7642.70 12203.69,7670.18 12221.83,7707.58 12242.01,7763.49 12251.75,7797.39 12260.59,7843.00 12264.62,7868.84 12268.01,7901.34 12269.33,7931.09 12268.70,7962.39 12268.06,7994.66 12265.32,8074.18 12263.51,8126.82 12265.02,8185.40 12267.78,8221.64 12274.93,8270.37 12286.70,8319.47 12300.02,8360.45 12312.62,8394.40 12326.73,8426.47 12342.97,8459.02 12360.75,8490.45 12389.99,8536.30 12418.59,8574.85 12456.25,8621.36 12538.26,8727.45 12621.15,8834.16 12709.77,8944.58 12730.44,8967.81 12750.92,8989.66 12777.08,9014.40 12806.97,9039.67 12841.15,9066.30 12899.33,9106.35 13046.28,9207.86 13189.80,9307.66">
        <lane id="154765708_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6848.57" shape="7912.28,6208.90 7929.50,6210.19 7944.87,6210.73 8085.72,6221.02 8121.67,6225.55 8175.64,6237.37 8211.15,6248.14 8252.72,6263.24 8277.15,6273.92 8317.71,6293.86 8353.88,6316.48 8417.97,6361.80 8517.00,6435.65 8542.21,6453.42 8556.92,6463.78 8588.95,6482.05 8634.11,6503.94 8687.34,6523.75 8731.66,6536.27 8769.38,6545.20 8817.89,6551.18 8863.88,6553.81 8909.79,6552.93 8956.72,6547.74 9001.26,6540.41 9046.80,6528.03 9183.05,6485.69 9269.59,6458.45 9339.49,6436.51 9373.76,6426.78 9409.44,6419.42 9446.02,6412.80 9482.03,6407.42 9554.37,6402.39 9627.85,6405.54 9709.53,6416.16 9787.25,6433.58 9838.15,6450.02 9890.26,6470.12 10002.88,6526.00 10066.62,6557.69 10127.13,6587.45 10164.49,6603.59 10192.46,6613.68 10227.59,6623.82 10265.60,6632.57 10300.45,6637.32 10334.16,6641.08 10369.09,6642.58 10402.36,6641.27 10437.39,6639.36 10514.34,6634.88 10634.25,6627.94 10675.02,6628.46 10711.06,6630.54 10757.87,6636.31 10799.15,6643.67 10828.79,6651.14 10863.13,6662.22 10895.69,6673.13 10928.34,6685.82 10966.66,6703.85 11003.40,6722.90 11041.04,6746.64 11085.38,6778.68 11127.33,6814.44 11156.82,6842.44 11191.87,6882.01 11226.52,6923.27 11349.13,7072.58 11387.06,7119.15 11419.26,7155.29 11458.04,7191.17 11499.50,7224.19 11544.64,7253.61 11576.88,7271.92 11627.87,7293.60 11711.45,7321.85 11794.37,7348.44 11888.44,7379.11 11923.63,7395.61 11956.29,7412.36 12005.26,7442.36 12046.58,7472.72 12078.04,7500.49 12109.35,7532.65 12139.79,7568.85 12167.23,7606.03 12189.72,7641.88 12205.11,7669.44 12223.31,7706.96 12243.53,7763.00 12253.31,7797.02 12262.17,7842.72 12266.21,7868.63 12269.61,7901.22 12270.93,7931.07 12270.30,7962.42 12269.66,7994.70 12266.92,8074.24 12265.11,8126.83 12266.62,8185.32 12269.37,8221.46 12276.50,8270.07 12288.24,8319.04 12301.53,8359.92 12314.10,8393.80 12328.18,8425.79 12344.38,8458.27 12362.12,8489.63 12391.31,8535.39 12419.85,8573.87 12457.50,8620.37 12539.52,8726.47 12622.41,8833.17 12710.99,8943.55 12731.62,8966.73 12752.05,8988.53 12778.15,9013.21 12807.98,9038.43 12842.10,9065.01 12900.24,9105.03 13047.19,9206.54 13190.71,9306.35">
            <param key="origId" value="154765708 482098860 154765738 878418651 154765752 154765691 154765704 154765717 154765770 154765696 154765718"/>
        </lane>
        <lane id="154765708_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="6848.57" shape="7912.04,6212.09 7929.32,6213.39 7944.69,6213.93 8085.40,6224.20 8121.13,6228.71 8174.84,6240.47 8210.13,6251.18 8251.54,6266.22 8275.81,6276.82 8316.15,6296.66 8352.10,6319.14 8416.09,6364.38 8515.12,6438.25 8540.37,6456.04 8555.20,6466.48 8587.45,6484.89 8632.85,6506.88 8686.34,6526.79 8730.86,6539.37 8768.82,6548.36 8817.61,6554.36 8863.82,6557.01 8909.99,6556.13 8957.16,6550.92 9001.94,6543.55 9047.70,6531.11 9184.01,6488.75 9270.55,6461.51 9340.41,6439.57 9374.52,6429.90 9410.04,6422.56 9446.54,6415.96 9482.37,6410.60 9554.41,6405.59 9627.57,6408.74 9708.97,6419.32 9786.41,6436.68 9837.09,6453.04 9888.98,6473.06 10001.46,6528.86 10065.20,6560.55 10125.79,6590.35 10163.31,6606.57 10191.48,6616.72 10226.79,6626.92 10265.02,6635.73 10300.05,6640.50 10333.92,6644.28 10369.09,6645.78 10402.50,6644.47 10437.57,6642.56 10514.52,6638.08 10634.33,6631.14 10674.90,6631.66 10710.78,6633.72 10757.39,6639.47 10798.47,6646.81 10827.91,6654.22 10862.13,6665.26 10894.61,6676.15 10927.08,6688.76 10965.24,6706.71 11001.80,6725.68 11039.24,6749.30 11083.40,6781.20 11125.19,6816.82 11154.52,6844.66 11189.45,6884.11 11224.06,6925.31 11346.65,7074.60 11384.62,7121.23 11416.98,7157.53 11455.96,7193.59 11497.62,7226.79 11542.98,7256.35 11575.46,7274.80 11626.73,7296.60 11710.45,7324.89 11793.39,7351.48 11887.26,7382.09 11922.23,7398.49 11954.73,7415.16 12003.48,7445.02 12044.56,7475.22 12075.84,7502.81 12106.97,7534.79 12137.27,7570.83 12164.59,7607.83 12186.96,7643.52 12202.27,7670.92 12220.35,7708.20 12240.49,7763.98 12250.19,7797.76 12259.01,7843.28 12263.03,7869.05 12266.41,7901.46 12267.73,7931.11 12267.10,7962.36 12266.46,7994.62 12263.72,8074.12 12261.91,8126.81 12263.42,8185.48 12266.19,8221.82 12273.36,8270.67 12285.16,8319.90 12298.51,8360.98 12311.14,8395.00 12325.28,8427.15 12341.56,8459.77 12359.38,8491.27 12388.67,8537.21 12417.33,8575.83 12455.00,8622.35 12537.00,8728.43 12619.89,8835.15 12708.55,8945.61 12729.26,8968.89 12749.79,8990.79 12776.01,9015.59 12805.96,9040.91 12840.20,9067.59 12898.42,9107.67 13045.37,9209.18 13188.89,9308.97">
            <param key="origId" value="154765708 482098860 154765738 878418651 154765752 154765691 154765704 154765717 154765770 154765696 154765718"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="227910516#0" from="cluster_2517924762_2517924766_76471700_76471702" to="2365400027" priority="9" type="highway.motorway_link" spreadType="center" shape="7780.55,6091.46 7773.98,6091.10 7756.64,6089.61">
        <lane id="227910516#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="23.61" shape="7787.18,6091.82 7773.98,6091.10 7763.63,6090.21">
            <param key="origId" value="227910516"/>
        </lane>
        <param key="origFrom" value="76471702"/>
    </edge>
    <edge id="227910516#1" from="2365400027" to="76471701" priority="9" type="highway.motorway_link" spreadType="center" shape="7756.64,6089.61 7718.59,6085.35 7688.45,6085.05 7674.76,6087.56 7657.74,6096.34 7644.20,6110.66 7638.02,6125.05 7637.44,6146.31 7643.71,6163.04 7655.34,6175.56 7674.14,6186.53 7695.69,6193.76">
        <lane id="227910516#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="233.95" shape="7754.71,6089.39 7718.59,6085.35 7688.45,6085.05 7674.76,6087.56 7657.74,6096.34 7644.20,6110.66 7638.02,6125.05 7637.44,6146.31 7643.71,6163.04 7655.34,6175.56 7674.14,6186.53 7694.08,6193.22">
            <param key="origId" value="227910516"/>
        </lane>
    </edge>
    <edge id="227910518" from="2365400035" to="2365400027" priority="9" type="highway.motorway_link" spreadType="center" shape="7776.42,6118.63 7772.50,6105.54 7767.08,6097.55 7756.64,6089.61">
        <lane id="227910518_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="29.42" shape="7776.42,6118.63 7772.50,6105.54 7767.08,6097.55 7762.23,6093.86">
            <param key="origId" value="227910518"/>
        </lane>
    </edge>
    <edge id="244477227" from="835729234" to="25418740" priority="9" type="highway.motorway_link">
        <lane id="244477227_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="27.87" shape="7710.51,6333.83 7682.78,6330.98">
            <param key="origId" value="244477227"/>
        </lane>
    </edge>
    <edge id="244477228" from="835729234" to="2517924778" priority="9" type="highway.motorway_link" spreadType="center" shape="7710.49,6332.22 7727.20,6326.13 7736.51,6321.95 7742.33,6317.07 7746.55,6311.04">
        <lane id="244477228_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="27.59" shape="7724.92,6326.96 7727.20,6326.13 7736.51,6321.95 7742.33,6317.07 7746.55,6311.04">
            <param key="origId" value="244477228"/>
        </lane>
    </edge>
    <edge id="244477229#0" from="cluster_1672439092_1672439108" to="835729234" priority="9" type="highway.motorway_link" shape="7742.81,6336.24 7735.36,6335.31 7710.49,6332.22">
        <lane id="244477229#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="20.68" shape="7748.32,6338.54 7735.16,6336.90 7727.80,6335.98">
            <param key="origId" value="244477229"/>
        </lane>
        <param key="origFrom" value="1672439092"/>
    </edge>
    <edge id="244477230" from="25418740" to="25418736" priority="9" type="highway.motorway_link" shape="7679.19,6329.00 7665.07,6326.18 7652.76,6320.39 7640.62,6311.65">
        <lane id="244477230_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="40.83" shape="7675.10,6329.81 7664.57,6327.71 7651.95,6321.77 7638.85,6312.35" changeLeft="authority" changeRight="authority">
            <param key="origId" value="244477230"/>
        </lane>
    </edge>
    <edge id="248645888" from="1672438096" to="1672439076" priority="14" type="highway.motorway" spreadType="center" shape="7691.40,6210.85 7634.90,6207.53 7556.38,6203.32 7524.89,6201.52">
        <lane id="248645888_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="163.27" shape="7689.63,6212.35 7634.81,6209.13 7556.29,6204.92 7526.62,6203.22">
            <param key="origId" value="248645888 154751809"/>
        </lane>
        <lane id="248645888_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="163.27" shape="7689.81,6209.15 7634.99,6205.93 7556.47,6201.72 7526.80,6200.03">
            <param key="origId" value="248645888 154751809"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="261919656" from="2675499060" to="1909930939" priority="14" type="highway.motorway" spreadType="center" shape="7350.66,6190.45 7305.68,6187.51 7279.93,6185.84 7151.20,6178.23 7025.95,6171.21 6965.43,6169.05 6901.45,6169.28">
        <lane id="261919656_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="445.69" shape="7346.57,6191.79 7305.58,6189.11 7279.83,6187.44 7151.11,6179.83 7025.88,6172.81 6965.40,6170.65 6901.59,6170.88">
            <param key="origId" value="261919656 154751793 35980408"/>
        </lane>
        <lane id="261919656_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="445.69" shape="7346.78,6188.59 7305.78,6185.91 7280.03,6184.24 7151.29,6176.63 7026.02,6169.61 6965.46,6167.45 6901.58,6167.68">
            <param key="origId" value="261919656 154751793 35980408"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="261919657" from="2675499058" to="286944681" priority="14" type="highway.motorway" spreadType="center" shape="7253.43,6169.64 7281.47,6171.10 7307.13,6172.44 7498.71,6185.10 7525.75,6186.68">
        <lane id="261919657_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="267.18" shape="7257.59,6166.65 7281.64,6167.90 7307.32,6169.25 7498.91,6181.91 7524.26,6183.39">
            <param key="origId" value="261919657 154751803 154751846 482098865"/>
        </lane>
        <lane id="261919657_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="267.18" shape="7257.42,6169.85 7281.47,6171.10 7307.13,6172.44 7498.71,6185.10 7524.07,6186.58">
            <param key="origId" value="261919657 154751803 154751846 482098865"/>
        </lane>
        <lane id="261919657_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="267.18" shape="7257.25,6173.04 7281.30,6174.30 7306.94,6175.63 7498.51,6188.29 7523.89,6189.78">
            <param key="origId" value="261919657 154751803 154751846 482098865"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="261919658" from="76471701" to="1672507080" priority="14" type="highway.motorway" spreadType="center" shape="7695.51,6196.96 7732.41,6199.11 7750.31,6200.10 7788.98,6202.25 7819.98,6204.42,218.36 7908.29,6208.60">
        <lane id="261919658_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="537.42" acceleration="1" shape="7697.42,6193.87 7732.59,6195.92 7750.49,6196.90 7789.18,6199.06 7820.17,6201.23,218.36 7904.46,6205.22,9.84" changeRight="authority">
            <param key="origId" value="261919658 482098852 154751771 154751843"/>
        </lane>
        <lane id="261919658_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="537.42" shape="7697.23,6197.06 7732.41,6199.11 7750.31,6200.10 7788.98,6202.25 7819.98,6204.42,218.36 7904.31,6208.41,9.84" changeRight="authority">
            <param key="origId" value="261919658 482098852 154751771 154751843"/>
        </lane>
        <lane id="261919658_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="537.42" shape="7697.05,6200.25 7732.23,6202.30 7750.13,6203.30 7788.78,6205.44 7819.79,6207.61,218.36 7904.16,6211.61,9.83">
            <param key="origId" value="261919658 482098852 154751771 154751843"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="261919662#0" from="835729239" to="cluster_2517924762_2517924766_76471700_76471702" priority="9" type="highway.motorway_link" spreadType="center" shape="7700.24,6076.22 7770.78,6079.73 7781.87,6080.57">
        <lane id="261919662#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.09" shape="7697.03,6074.46 7770.88,6078.13 7788.01,6079.43">
            <param key="origId" value="261919662"/>
        </lane>
        <lane id="261919662#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.09" shape="7696.87,6077.65 7770.68,6081.33 7787.77,6082.62">
            <param key="origId" value="261919662"/>
        </lane>
        <param key="origTo" value="76471700"/>
    </edge>
    <edge id="26205488" from="286944681" to="835729239" priority="9" type="highway.motorway_link" spreadType="center" shape="7525.94,6183.49 7540.79,6180.60 7556.81,6177.68 7573.00,6171.96 7585.69,6165.88 7605.09,6150.83 7618.05,6133.10 7632.76,6110.58 7645.36,6097.21 7660.48,6087.30 7680.95,6079.36 7700.24,6076.22">
        <lane id="26205488_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="200.49" shape="7527.63,6183.16 7540.79,6180.60 7556.81,6177.68 7573.00,6171.96 7585.69,6165.88 7605.09,6150.83 7618.05,6133.10 7632.76,6110.58 7645.36,6097.21 7660.48,6087.30 7680.95,6079.36 7688.59,6078.12">
            <param key="origId" value="26205488 26205487"/>
        </lane>
    </edge>
    <edge id="317450988" from="1672507683" to="1672507083" priority="14" type="highway.motorway" spreadType="center" shape="13220.36,9344.51 13156.23,9300.12 13040.63,9218.95 12891.97,9115.77 12836.10,9077.46 12799.58,9049.66 12769.19,9023.30 12743.14,8998.66 12722.09,8976.75 12700.59,8952.94 12614.62,8845.63 12527.95,8734.90 12443.45,8626.30 12410.17,8583.88 12384.63,8551.19 12357.48,8510.08 12336.57,8474.75 12321.64,8444.91 12298.65,8392.72 12280.35,8339.91 12271.04,8304.40 12260.85,8256.70 12255.73,8221.91 12252.13,8183.74 12250.90,8130.99 12252.77,8068.54 12254.64,8023.56 12255.91,7993.00 12256.31,7960.07 12256.23,7927.03 12255.48,7901.87 12252.49,7872.00 12246.27,7836.00 12238.89,7801.05 12229.24,7765.36 12210.39,7713.45 12191.54,7673.58 12177.93,7648.51 12152.11,7608.41 12129.36,7577.20 12098.26,7540.58 12067.44,7510.34 12037.61,7484.02 12004.23,7458.22 11948.94,7424.10 11915.84,7407.49 11878.56,7390.54 11791.50,7362.73 11705.62,7334.84 11624.19,7307.48 11570.51,7283.77 11528.12,7259.63 11488.80,7233.84 11450.95,7203.34 11414.88,7170.04 11378.28,7130.12 11340.06,7083.91 11217.80,6934.63 11183.02,6893.49 11148.87,6853.38 11117.84,6824.16 11074.58,6787.86 11036.64,6760.48 10994.38,6733.84 10958.47,6714.96 10919.80,6697.22 10889.99,6684.98 10858.45,6674.61 10823.97,6664.79 10788.60,6656.18 10753.25,6650.00 10716.64,6645.17 10675.39,6642.86 10627.83,6642.33 10518.04,6648.77 10484.66,6650.82 10440.56,6653.53 10404.14,6655.94 10368.11,6656.57 10332.63,6655.08 10302.27,6652.49 10265.17,6646.55 10225.93,6638.15 10191.06,6628.38 10161.84,6617.99 10124.53,6602.22 10063.29,6572.01 9999.63,6540.58 9966.95,6524.53 9887.03,6485.30 9821.55,6459.22 9785.44,6447.96 9710.29,6430.34 9625.91,6419.71 9580.84,6417.84 9527.92,6418.65 9481.19,6421.96 9446.00,6426.53 9411.50,6433.19 9375.78,6440.51 9341.70,6449.81 9271.08,6472.14 9182.27,6501.14 9026.59,6548.80 8979.72,6559.29 8935.14,6565.29 8885.74,6568.20 8816.59,6565.96 8748.33,6555.92 8694.70,6540.99 8662.52,6529.83 8617.56,6511.79 8590.73,6499.18 8553.64,6477.65 8511.65,6447.89 8376.53,6349.58 8341.61,6326.60 8297.67,6299.97 8260.00,6281.82 8213.66,6263.43 8179.99,6253.48 8142.76,6243.98 8100.79,6237.53 8051.13,6233.38 7943.59,6225.77 7927.22,6224.79 7879.95,6221.81">
        <lane id="317450988_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="6915.01" shape="13219.45,9345.83 13155.31,9301.43 13039.71,9220.26 12891.06,9117.09 12835.16,9078.76 12798.57,9050.90 12768.12,9024.49 12742.01,8999.80 12720.92,8977.84 12699.37,8953.98 12613.37,8846.62 12526.69,8735.88 12442.19,8627.29 12408.91,8584.87 12383.33,8552.12 12356.12,8510.93 12335.16,8475.52 12320.19,8445.59 12297.16,8393.31 12278.82,8340.38 12269.48,8304.77 12259.27,8256.98 12254.14,8222.10 12250.53,8183.83 12249.30,8130.98 12251.17,8068.48 12253.04,8023.49 12254.31,7992.96 12254.71,7960.06 12254.63,7927.06 12253.88,7901.97 12250.90,7872.22 12244.70,7836.30 12237.33,7801.42 12227.71,7765.84 12208.91,7714.07 12190.11,7674.30 12176.55,7649.33 12150.79,7609.32 12128.10,7578.19 12097.09,7541.67 12066.35,7511.51 12036.59,7485.25 12003.32,7459.54 11948.16,7425.50 11915.15,7408.93 11877.98,7392.04 11791.01,7364.25 11705.12,7336.36 11623.61,7308.97 11569.79,7285.20 11527.28,7261.00 11487.86,7235.13 11449.90,7204.55 11413.75,7171.17 11377.07,7131.17 11338.82,7084.93 11216.57,6935.65 11181.80,6894.53 11147.71,6854.48 11116.78,6825.36 11073.60,6789.12 11035.74,6761.81 10993.58,6735.23 10957.76,6716.40 10919.16,6698.69 10889.44,6686.48 10857.98,6676.14 10823.56,6666.34 10788.27,6657.75 10753.01,6651.58 10716.49,6646.76 10675.34,6644.46 10627.87,6643.93 10518.13,6650.37 10484.76,6652.42 10440.66,6655.13 10404.21,6657.54 10368.09,6658.17 10332.53,6656.68 10302.08,6654.08 10264.88,6648.12 10225.55,6639.70 10190.58,6629.91 10161.26,6619.48 10123.86,6603.68 10062.58,6573.44 9998.92,6542.02 9966.24,6525.97 9886.38,6486.76 9821.02,6460.73 9785.02,6449.50 9710.01,6431.92 9625.78,6421.31 9580.82,6419.44 9527.99,6420.25 9481.35,6423.55 9446.25,6428.11 9411.81,6434.76 9376.15,6442.07 9342.15,6451.35 9271.57,6473.66 9182.75,6502.67 9027.00,6550.35 8980.00,6560.87 8935.29,6566.88 8885.76,6569.80 8816.45,6567.56 8748.00,6557.49 8694.22,6542.52 8661.96,6531.33 8616.92,6513.26 8589.99,6500.60 8552.77,6479.00 8510.72,6449.19 8375.62,6350.90 8340.76,6327.95 8296.91,6301.38 8259.36,6283.29 8213.14,6264.94 8179.57,6255.02 8142.44,6245.55 8100.60,6239.12 8051.01,6234.98 7943.49,6227.37 7927.12,6226.39 7883.85,6223.66">
            <param key="origId" value="317450988 154765712 154765716 154765769 154765709 154765700 154765715 154765757 881119907 154765697 482098856"/>
        </lane>
        <lane id="317450988_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="6915.01" shape="13221.27,9343.19 13157.15,9298.81 13041.55,9217.64 12892.88,9114.45 12837.04,9076.16 12800.59,9048.42 12770.26,9022.11 12744.27,8997.52 12723.26,8975.66 12701.81,8951.90 12615.87,8844.64 12529.21,8733.92 12444.71,8625.31 12411.43,8582.89 12385.93,8550.26 12358.84,8509.23 12337.98,8473.98 12323.09,8444.23 12300.14,8392.13 12281.88,8339.44 12272.60,8304.03 12262.43,8256.42 12257.32,8221.72 12253.73,8183.65 12252.50,8131.00 12254.37,8068.60 12256.24,8023.63 12257.51,7993.04 12257.91,7960.08 12257.83,7927.00 12257.08,7901.77 12254.08,7871.78 12247.84,7835.70 12240.45,7800.68 12230.77,7764.88 12211.87,7712.83 12192.97,7672.86 12179.31,7647.69 12153.43,7607.50 12130.62,7576.21 12099.43,7539.49 12068.53,7509.17 12038.63,7482.79 12005.14,7456.90 11949.72,7422.70 11916.53,7406.05 11879.14,7389.04 11791.99,7361.21 11706.12,7333.32 11624.77,7305.99 11571.23,7282.34 11528.96,7258.26 11489.74,7232.55 11452.00,7202.13 11416.01,7168.91 11379.49,7129.07 11341.30,7082.89 11219.03,6933.61 11184.24,6892.45 11150.03,6852.28 11118.90,6822.96 11075.56,6786.60 11037.54,6759.15 10995.18,6732.45 10959.18,6713.52 10920.44,6695.75 10890.54,6683.48 10858.92,6673.08 10824.38,6663.24 10788.93,6654.61 10753.49,6648.42 10716.79,6643.58 10675.44,6641.26 10627.79,6640.73 10517.95,6647.17 10484.56,6649.22 10440.46,6651.93 10404.07,6654.34 10368.13,6654.97 10332.73,6653.48 10302.46,6650.90 10265.46,6644.98 10226.31,6636.60 10191.54,6626.85 10162.42,6616.50 10125.20,6600.76 10064.00,6570.58 10000.34,6539.14 9967.66,6523.09 9887.68,6483.84 9822.08,6457.71 9785.86,6446.42 9710.57,6428.76 9626.04,6418.11 9580.86,6416.24 9527.85,6417.05 9481.03,6420.37 9445.75,6424.95 9411.19,6431.62 9375.41,6438.95 9341.25,6448.27 9270.59,6470.62 9181.79,6499.61 9026.18,6547.25 8979.44,6557.71 8934.99,6563.70 8885.72,6566.60 8816.73,6564.36 8748.66,6554.35 8695.18,6539.46 8663.08,6528.33 8618.20,6510.32 8591.47,6497.76 8554.51,6476.30 8512.58,6446.59 8377.44,6348.26 8342.46,6325.25 8298.43,6298.56 8260.64,6280.35 8214.18,6261.92 8180.41,6251.94 8143.08,6242.41 8100.98,6235.94 8051.25,6231.78 7943.69,6224.17 7927.32,6223.19 7884.05,6220.47">
            <param key="origId" value="317450988 154765712 154765716 154765769 154765709 154765700 154765715 154765757 881119907 154765697 482098856"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="35980408#1" from="1909930939" to="1880712988" priority="14" type="highway.motorway" spreadType="center" shape="6901.45,6169.28 6859.33,6168.41 6833.24,6167.87 6775.36,6166.68 6636.44,6164.67 6502.82,6162.34 6463.37,6161.93 6439.70,6161.86 6404.53,6160.45 6383.51,6159.56">
        <lane id="35980408#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="517.92" shape="6901.28,6170.88 6859.30,6170.01 6833.21,6169.47 6775.33,6168.28 6636.41,6166.27 6502.80,6163.94 6463.36,6163.53 6439.67,6163.46 6404.46,6162.05 6383.44,6161.16">
            <param key="origId" value="35980408 37933509 154751777 325157642 154751789 154751834 154751835 154751852"/>
        </lane>
        <lane id="35980408#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="517.92" shape="6901.35,6167.68 6859.36,6166.81 6833.27,6166.27 6775.39,6165.08 6636.47,6163.07 6502.84,6160.74 6463.38,6160.33 6439.73,6160.26 6404.60,6158.85 6383.58,6157.96">
            <param key="origId" value="35980408 37933509 154751777 325157642 154751789 154751834 154751835 154751852"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="69918207" from="835729244" to="835729234" priority="9" type="highway.motorway_link" spreadType="center" shape="7738.00,6369.91 7730.26,6346.55 7727.77,6342.79 7721.89,6337.68 7710.49,6332.22">
        <lane id="69918207_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="31.55" shape="7738.00,6369.91 7730.26,6346.55 7727.77,6342.79 7725.93,6341.19">
            <param key="origId" value="69918207"/>
        </lane>
    </edge>
    <edge id="744142989" from="6964544431" to="2675499058" priority="14" type="highway.motorway" spreadType="center">
        <lane id="744142989_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.97" shape="7082.71,6160.40 7249.43,6169.43">
            <param key="origId" value="744142989"/>
        </lane>
        <lane id="744142989_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="166.97" shape="7082.53,6163.60 7249.26,6172.62">
            <param key="origId" value="744142989"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>

    <junction id="1672438096" type="priority" x="7691.40" y="6210.85" incLanes="154765698_0 154765698_1 154765698_2" intLanes=":1672438096_0_0 :1672438096_1_0 :1672438096_1_1" shape="7692.61,6217.35 7693.24,6207.77 7689.91,6207.56 7689.53,6213.95 7689.23,6214.26 7689.62,6217.43 7690.72,6217.31 7691.11,6217.28 7691.50,6217.29 7691.97,6217.31">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1672438984" type="dead_end" x="6406.02" y="6148.42" incLanes="" intLanes="" shape="6405.93,6151.62 6406.11,6145.22"/>
    <junction id="1672439076" type="priority" x="7524.89" y="6201.52" incLanes="154751884_0 248645888_0 248645888_1" intLanes=":1672439076_0_0 :1672439076_1_0 :1672439076_1_1" shape="7525.70,6208.12 7526.20,6204.96 7526.52,6204.82 7526.89,6198.43 7523.45,6198.20 7522.72,6207.77">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1672507080" type="priority" x="7908.21" y="6210.20" incLanes="261919658_0 261919658_1 261919658_2" intLanes=":1672507080_0_0 :1672507080_0_1" shape="7911.92,6213.69 7912.40,6207.31 7909.40,6206.25 7908.47,6205.42 7907.54,6204.59 7906.33,6203.94 7904.54,6203.62 7904.08,6213.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1672507083" type="priority" x="7879.95" y="6221.81" incLanes="317450988_0 317450988_1" intLanes=":1672507083_0_0 :1672507083_0_1 :1672507083_0_2" shape="7883.75,6225.26 7884.15,6218.87 7876.12,6218.42 7875.64,6228.01 7878.69,6227.33 7879.70,6226.61 7880.70,6225.90 7881.96,6225.38">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1672507680" type="dead_end" x="13189.80" y="9307.66" incLanes="154765708_0 154765708_1" intLanes="" shape="13191.63,9305.03 13187.97,9310.29"/>
    <junction id="1672507683" type="dead_end" x="13220.36" y="9344.51" incLanes="" intLanes="" shape="13222.18,9341.88 13218.54,9347.14"/>
    <junction id="1880712988" type="dead_end" x="6383.51" y="6159.56" incLanes="35980408#1_0 35980408#1_1" intLanes="" shape="6383.37,6162.76 6383.65,6156.36"/>
    <junction id="1909930939" type="priority" x="6901.45" y="6169.28" incLanes="261919656_0 261919656_1" intLanes=":1909930939_0_0 :1909930939_0_1" shape="6901.60,6172.48 6901.57,6166.08 6901.38,6166.08 6901.25,6172.48">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2365400027" type="priority" x="7756.64" y="6089.61" incLanes="227910518_0 227910516#0_0" intLanes=":2365400027_0_0 :2365400027_1_0" shape="7761.26,6095.13 7763.19,6092.58 7763.49,6091.80 7763.77,6088.62 7754.89,6087.80 7754.53,6090.98 7757.32,6091.72 7758.19,6092.33 7758.99,6093.09 7759.94,6094.02">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="2365400035" type="dead_end" x="7776.42" y="6118.63" incLanes="" intLanes="" shape="7777.95,6118.17 7774.89,6119.09"/>
    <junction id="2517924778" type="dead_end" x="7746.55" y="6311.04" incLanes="244477228_0" intLanes="" shape="7745.24,6310.12 7747.86,6311.96"/>
    <junction id="25418736" type="priority" x="7640.62" y="6311.65" incLanes="244477230_0 154751888_0" intLanes=":25418736_0_0 :25418736_1_0" shape="7637.91,6313.64 7641.65,6308.45 7640.19,6307.14 7639.81,6306.54 7639.51,6305.88 7639.19,6305.06 7638.72,6304.00 7635.84,6305.39 7635.26,6305.87 7633.41,6308.48 7635.20,6310.26 7636.13,6311.86 7636.81,6312.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25418740" type="priority" x="7679.19" y="6329.00" incLanes="244477227_0 -244477230_0" intLanes=":25418740_0_0 :25418740_1_0 :25418740_1_1" shape="7682.62,6332.57 7683.60,6323.02 7680.76,6323.55 7679.80,6324.20 7678.84,6324.82 7677.66,6325.19 7676.04,6325.11 7674.79,6331.38 7677.67,6331.95 7678.68,6332.12 7679.70,6332.25 7680.94,6332.39">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2675499058" type="priority" x="7253.34" y="6171.24" incLanes="744142989_0 744142989_1" intLanes=":2675499058_0_0 :2675499058_0_1 :2675499058_0_2" shape="7257.17,6174.64 7257.67,6165.05 7254.60,6165.73 7252.59,6167.16 7251.32,6167.69 7249.52,6167.83 7249.17,6174.22">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2675499060" type="priority" x="7350.66" y="6190.45" incLanes="154751812_0 154751812_1 154751812_2" intLanes=":2675499060_0_0 :2675499060_0_1" shape="7354.25,6197.09 7354.85,6187.51 7346.88,6187.00 7346.46,6193.38 7349.44,6194.41 7351.28,6196.07 7352.48,6196.74">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="286944681" type="priority" x="7525.66" y="6188.28" incLanes="261919657_0 261919657_1 261919657_2" intLanes=":286944681_0_0 :286944681_1_0 :286944681_1_1" shape="7527.14,6191.58 7527.55,6185.19 7527.93,6184.73 7527.32,6181.59 7526.23,6181.79 7525.85,6181.83 7525.46,6181.84 7524.99,6181.83 7524.35,6181.79 7523.79,6191.37">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="6964544431" type="priority" x="7082.47" y="6161.99" incLanes="154751819_0 154751819_1" intLanes=":6964544431_0_0 :6964544431_0_1" shape="7082.45,6165.19 7082.79,6158.80 7082.51,6158.79 7082.13,6165.18">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="76471701" type="priority" x="7695.41" y="6198.56" incLanes="227910516#1_0 154751823_0 154751823_1" intLanes=":76471701_0_0 :76471701_1_0 :76471701_1_1" shape="7696.95,6201.85 7697.51,6192.27 7696.41,6192.19 7696.02,6192.13 7695.65,6192.04 7695.20,6191.90 7694.59,6191.70 7693.57,6194.74 7693.91,6195.26 7693.51,6201.65">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="835729234" type="priority" x="7710.49" y="6332.22" incLanes="69918207_0 244477229#0_0 -244477227_0 -244477227_1" intLanes=":835729234_0_0 :835729234_1_0 :835729234_5_0 :835729234_3_0 :835729234_4_0" shape="7725.21,6342.68 7726.66,6339.70 7725.42,6338.30 7725.38,6337.86 7725.74,6337.59 7726.48,6337.49 7727.61,6337.57 7728.40,6331.22 7726.14,6330.87 7724.59,6330.48 7723.75,6330.05 7723.62,6329.56 7724.19,6329.04 7725.47,6328.46 7724.37,6325.46 7721.73,6326.31 7719.71,6326.71 7717.99,6326.75 7716.23,6326.56 7714.12,6326.23 7711.33,6325.87 7710.35,6335.42 7713.87,6335.88 7716.47,6336.48 7718.52,6337.34 7720.41,6338.58 7722.51,6340.32">
        <request index="0" response="00010" foes="00010" cont="0"/>
        <request index="1" response="00000" foes="00001" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00000" foes="00100" cont="0"/>
    </junction>
    <junction id="835729239" type="priority" x="7700.24" y="6076.22" incLanes="26205488_0" intLanes=":835729239_0_0 :835729239_0_1" shape="7696.79,6079.25 7697.11,6072.86 7693.76,6073.54 7692.70,6074.32 7691.64,6075.19 7690.28,6075.98 7688.33,6076.54 7688.84,6079.70 7691.77,6079.25 7692.80,6079.16 7693.83,6079.14 7695.09,6079.17">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="835729244" type="dead_end" x="7738.00" y="6369.91" incLanes="" intLanes="" shape="7739.52,6369.41 7736.48,6370.41"/>
    <junction id="cluster_1672439092_1672439108" type="dead_end" x="7748.52" y="6336.95" incLanes="-244477229#1_0" intLanes="" shape="7748.52,6336.95 7748.92,6333.78 7748.52,6336.95"/>
    <junction id="cluster_2517924762_2517924766_76471700_76471702" type="dead_end" x="7787.45" y="6086.89" incLanes="261919662#0_0 261919662#0_1" intLanes="" shape="7787.27,6090.23 7787.09,6093.42 7788.14,6077.84 7787.65,6084.22"/>

    <junction id=":835729234_5_0" type="internal" x="7725.36" y="6334.94" incLanes=":835729234_2_0 -244477227_0 -244477227_1" intLanes=":835729234_3_0 :835729234_4_0"/>

    <connection from="-244477227" to="244477228" fromLane="0" toLane="0" via=":835729234_3_0" dir="R" state="M"/>
    <connection from="-244477227" to="-244477229#1" fromLane="1" toLane="0" via=":835729234_4_0" dir="s" state="M"/>
    <connection from="-244477230" to="-244477227" fromLane="0" toLane="0" via=":25418740_1_0" dir="s" state="M"/>
    <connection from="-244477230" to="-244477227" fromLane="0" toLane="1" via=":25418740_1_1" dir="s" state="M"/>
    <connection from="154751812" to="261919656" fromLane="1" toLane="0" via=":2675499060_0_0" dir="s" state="M"/>
    <connection from="154751812" to="261919656" fromLane="2" toLane="1" via=":2675499060_0_1" dir="s" state="M"/>
    <connection from="154751819" to="744142989" fromLane="0" toLane="0" via=":6964544431_0_0" dir="s" state="M"/>
    <connection from="154751819" to="744142989" fromLane="1" toLane="1" via=":6964544431_0_1" dir="s" state="M"/>
    <connection from="154751823" to="261919658" fromLane="0" toLane="1" via=":76471701_1_0" dir="s" state="M"/>
    <connection from="154751823" to="261919658" fromLane="1" toLane="2" via=":76471701_1_1" dir="s" state="M"/>
    <connection from="154751884" to="154751812" fromLane="0" toLane="0" via=":1672439076_0_0" dir="s" state="M"/>
    <connection from="154751888" to="-244477230" fromLane="0" toLane="0" via=":25418736_1_0" dir="s" state="M"/>
    <connection from="154765698" to="154751888" fromLane="0" toLane="0" via=":1672438096_0_0" dir="R" state="M"/>
    <connection from="154765698" to="248645888" fromLane="1" toLane="0" via=":1672438096_1_0" dir="s" state="M"/>
    <connection from="154765698" to="248645888" fromLane="2" toLane="1" via=":1672438096_1_1" dir="s" state="M"/>
    <connection from="227910516#0" to="227910516#1" fromLane="0" toLane="0" via=":2365400027_1_0" dir="s" state="m"/>
    <connection from="227910516#1" to="261919658" fromLane="0" toLane="0" via=":76471701_0_0" dir="s" state="M"/>
    <connection from="227910518" to="227910516#1" fromLane="0" toLane="0" via=":2365400027_0_0" dir="s" state="M"/>
    <connection from="244477227" to="244477230" fromLane="0" toLane="0" via=":25418740_0_0" dir="s" state="M"/>
    <connection from="244477229#0" to="244477227" fromLane="0" toLane="0" via=":835729234_1_0" dir="s" state="M"/>
    <connection from="244477229#0" to="244477228" fromLane="0" toLane="0" via=":835729234_2_0" dir="l" state="m"/>
    <connection from="244477230" to="154751884" fromLane="0" toLane="0" via=":25418736_0_0" dir="s" state="M"/>
    <connection from="248645888" to="154751812" fromLane="0" toLane="1" via=":1672439076_1_0" dir="s" state="M"/>
    <connection from="248645888" to="154751812" fromLane="1" toLane="2" via=":1672439076_1_1" dir="s" state="M"/>
    <connection from="261919656" to="35980408#1" fromLane="0" toLane="0" via=":1909930939_0_0" dir="s" state="M"/>
    <connection from="261919656" to="35980408#1" fromLane="1" toLane="1" via=":1909930939_0_1" dir="s" state="M"/>
    <connection from="261919657" to="26205488" fromLane="0" toLane="0" via=":286944681_0_0" dir="R" state="M"/>
    <connection from="261919657" to="154751823" fromLane="1" toLane="0" via=":286944681_1_0" dir="s" state="M"/>
    <connection from="261919657" to="154751823" fromLane="2" toLane="1" via=":286944681_1_1" dir="s" state="M"/>
    <connection from="261919658" to="154765708" fromLane="1" toLane="0" via=":1672507080_0_0" dir="s" state="M"/>
    <connection from="261919658" to="154765708" fromLane="2" toLane="1" via=":1672507080_0_1" dir="s" state="M"/>
    <connection from="26205488" to="261919662#0" fromLane="0" toLane="0" via=":835729239_0_0" dir="s" state="M"/>
    <connection from="26205488" to="261919662#0" fromLane="0" toLane="1" via=":835729239_0_1" dir="s" state="M"/>
    <connection from="317450988" to="154765698" fromLane="0" toLane="0" via=":1672507083_0_0" dir="s" state="M"/>
    <connection from="317450988" to="154765698" fromLane="0" toLane="1" via=":1672507083_0_1" dir="s" state="M"/>
    <connection from="317450988" to="154765698" fromLane="1" toLane="2" via=":1672507083_0_2" dir="s" state="M"/>
    <connection from="69918207" to="244477227" fromLane="0" toLane="0" via=":835729234_0_0" dir="s" state="m"/>
    <connection from="744142989" to="261919657" fromLane="0" toLane="0" via=":2675499058_0_0" dir="s" state="M"/>
    <connection from="744142989" to="261919657" fromLane="0" toLane="1" via=":2675499058_0_1" dir="s" state="M"/>
    <connection from="744142989" to="261919657" fromLane="1" toLane="2" via=":2675499058_0_2" dir="s" state="M"/>

    <connection from=":1672438096_0" to="154751888" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1672438096_1" to="248645888" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672438096_1" to="248645888" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1672439076_0" to="154751812" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672439076_1" to="154751812" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1672439076_1" to="154751812" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1672507080_0" to="154765708" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672507080_0" to="154765708" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1672507083_0" to="154765698" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672507083_0" to="154765698" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1672507083_0" to="154765698" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1909930939_0" to="35980408#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1909930939_0" to="35980408#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2365400027_0" to="227910516#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2365400027_1" to="227910516#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25418736_0" to="154751884" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25418736_1" to="-244477230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25418740_0" to="244477230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25418740_1" to="-244477227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25418740_1" to="-244477227" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2675499058_0" to="261919657" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2675499058_0" to="261919657" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2675499058_0" to="261919657" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2675499060_0" to="261919656" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2675499060_0" to="261919656" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":286944681_0" to="26205488" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":286944681_1" to="154751823" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":286944681_1" to="154751823" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6964544431_0" to="744142989" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6964544431_0" to="744142989" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":76471701_0" to="261919658" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":76471701_1" to="261919658" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":76471701_1" to="261919658" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":835729234_0" to="244477227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835729234_1" to="244477227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835729234_2" to="244477228" fromLane="0" toLane="0" via=":835729234_5_0" dir="l" state="m"/>
    <connection from=":835729234_5" to="244477228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":835729234_3" to="244477228" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":835729234_4" to="-244477229#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835729239_0" to="261919662#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":835729239_0" to="261919662#0" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
