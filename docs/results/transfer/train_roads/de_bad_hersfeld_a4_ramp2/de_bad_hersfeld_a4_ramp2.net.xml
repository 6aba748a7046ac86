<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T19:01:33.308921+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="converted.net.xml"/>
    </input>

    <output>
        <output-file value="de_bad_hersfeld_a4_ramp2.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.explicit value="317450988,154765698,248645888,154751812,261919656,35980408#1,244477229#0,244477227,244477230,154751884"/>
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

    <location netOffset="-549457.84,-5633653.87" convBoundary="0.00,83.34,6836.85,3268.29" origBoundary="9.611217,50.723113,9.826982,50.917305" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="27.78" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="16.67" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1672438096_0" function="internal">
        <lane id=":1672438096_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="1311.77,136.50 1303.80,135.99"/>
        <lane id=":1672438096_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="1311.98,133.30 1303.98,132.80"/>
    </edge>
    <edge id=":1672439076_0" function="internal">
        <lane id=":1672439076_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="3.13" shape="1142.58,130.33 1139.47,129.96"/>
    </edge>
    <edge id=":1672439076_1" function="internal">
        <lane id=":1672439076_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.37" shape="1143.11,127.00 1139.71,126.77"/>
        <lane id=":1672439076_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.37" shape="1143.29,123.81 1139.96,123.58"/>
    </edge>
    <edge id=":1672507083_0" function="internal">
        <lane id=":1672507083_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.26" shape="1500.34,147.44 1497.86,147.78 1496.28,148.79 1494.69,149.81 1492.21,150.19"/>
        <lane id=":1672507083_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.26" shape="1500.34,147.44 1492.37,146.99"/>
        <lane id=":1672507083_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.26" shape="1500.54,144.25 1492.53,143.80"/>
    </edge>
    <edge id=":1909930939_0" function="internal">
        <lane id=":1909930939_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.27" shape="518.08,94.66 517.77,94.66"/>
        <lane id=":1909930939_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.27" shape="518.07,91.46 517.84,91.46"/>
    </edge>
    <edge id=":25418736_0" function="internal">
        <lane id=":25418736_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="1.63" shape="1256.30,236.82 1256.98,235.34"/>
    </edge>
    <edge id=":25418740_0" function="internal">
        <lane id=":25418740_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.15" shape="1295.52,254.37 1295.47,254.37 1295.44,254.36 1295.41,254.36 1295.37,254.35"/>
    </edge>
    <edge id=":2675499060_0" function="internal">
        <lane id=":2675499060_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="971.04,116.08 963.06,115.57"/>
        <lane id=":2675499060_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="971.24,112.89 963.27,112.37"/>
    </edge>
    <edge id=":835729234_0" function="internal">
        <lane id=":835729234_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="0.28" shape="1326.94,257.61 1326.66,257.58"/>
    </edge>

    <edge id="154751812" from="1672439076" to="2675499060" priority="14" type="highway.motorway" spreadType="center" shape="1141.26,126.89 1128.00,125.88 967.05,115.83">
        <lane id="154751812_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="169.01" acceleration="1" shape="1139.47,129.96 1127.78,129.07 970.84,119.27" changeRight="authority">
            <param key="origId" value="154751812 482098871"/>
        </lane>
        <lane id="154751812_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="169.01" shape="1139.71,126.77 1128.00,125.88 971.04,116.08" changeRight="authority">
            <param key="origId" value="154751812 482098871"/>
        </lane>
        <lane id="154751812_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="169.01" shape="1139.96,123.58 1128.22,122.69 971.24,112.89">
            <param key="origId" value="154751812 482098871"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="154751884" from="25418736" to="1672439076" priority="9" type="highway.motorway_link" spreadType="center" shape="1257.11,235.43 1247.71,228.74 1230.78,203.47 1218.38,176.67 1207.29,161.72 1199.05,153.76 1186.60,144.87 1172.69,138.30 1160.17,133.14 1141.02,130.08">
        <lane id="154751884_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="163.44" shape="1256.98,235.34 1247.71,228.74 1230.78,203.47 1218.38,176.67 1207.29,161.72 1199.05,153.76 1186.60,144.87 1172.69,138.30 1160.17,133.14 1142.58,130.33">
            <param key="origId" value="154751884 26205482"/>
        </lane>
    </edge>
    <edge id="154765698" from="1672507083" to="1672438096" priority="14" type="highway.motorway" spreadType="center" shape="1496.36,147.19 1403.59,142.62 1363.75,139.96 1307.78,136.23">
        <lane id="154765698_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="180.91" shape="1492.21,150.19 1403.40,145.81 1363.54,143.15 1311.56,139.69">
            <param key="origId" value="154765698 154751813 154751850"/>
        </lane>
        <lane id="154765698_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="180.91" shape="1492.37,146.99 1403.59,142.62 1363.75,139.96 1311.77,136.50">
            <param key="origId" value="154765698 154751813 154751850"/>
        </lane>
        <lane id="154765698_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="180.91" shape="1492.53,143.80 1403.78,139.43 1363.96,136.77 1311.98,133.30">
            <param key="origId" value="154765698 154751813 154751850"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="244477227" from="835729234" to="25418740" priority="9" type="highway.motorway_link">
        <lane id="244477227_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="31.31" shape="1326.66,257.58 1295.52,254.37">
            <param key="origId" value="244477227"/>
        </lane>
    </edge>
    <edge id="244477229#0" from="cluster_1672439092_1672439108" to="835729234" priority="9" type="highway.motorway_link" shape="1359.30,260.02 1351.85,259.09 1326.98,256.00">
        <lane id="244477229#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="38.17" shape="1364.81,262.32 1351.65,260.68 1326.94,257.61">
            <param key="origId" value="244477229"/>
        </lane>
        <param key="origFrom" value="1672439092"/>
    </edge>
    <edge id="244477230" from="25418740" to="25418736" priority="9" type="highway.motorway_link" shape="1295.68,252.78 1281.56,249.96 1269.25,244.17 1257.11,235.43">
        <lane id="244477230_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="43.50" shape="1295.37,254.35 1281.06,251.49 1268.44,245.55 1256.30,236.82" changeLeft="authority" changeRight="authority">
            <param key="origId" value="244477230"/>
        </lane>
    </edge>
    <edge id="248645888" from="1672438096" to="1672439076" priority="14" type="highway.motorway" spreadType="center" shape="1307.89,134.63 1251.39,131.31 1172.87,127.10 1141.38,125.30">
        <lane id="248645888_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="160.95" shape="1303.80,135.99 1251.30,132.91 1172.78,128.70 1143.11,127.00">
            <param key="origId" value="248645888 154751809"/>
        </lane>
        <lane id="248645888_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="160.95" shape="1303.98,132.80 1251.48,129.71 1172.96,125.50 1143.29,123.81">
            <param key="origId" value="248645888 154751809"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="261919656" from="2675499060" to="1909930939" priority="14" type="highway.motorway" spreadType="center" shape="967.15,114.23 922.17,111.29 896.42,109.62 767.69,102.01 642.44,94.99 581.92,92.83 517.94,93.06">
        <lane id="261919656_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="445.69" shape="963.06,115.57 922.07,112.89 896.32,111.22 767.60,103.61 642.37,96.59 581.89,94.43 518.08,94.66">
            <param key="origId" value="261919656 154751793 35980408"/>
        </lane>
        <lane id="261919656_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="445.69" shape="963.27,112.37 922.27,109.69 896.52,108.02 767.78,100.41 642.51,93.39 581.95,91.23 518.07,91.46">
            <param key="origId" value="261919656 154751793 35980408"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="317450988" from="1672507683" to="1672507083" priority="14" type="highway.motorway" spreadType="center" shape="6836.85,3268.29 6772.72,3223.90 6657.12,3142.73 6508.46,3039.55 6452.59,3001.24 6416.07,2973.44 6385.68,2947.08 6359.63,2922.44 6338.58,2900.53 6317.08,2876.72 6231.11,2769.41 6144.44,2658.68 6059.94,2550.08 6026.66,2507.66 6001.12,2474.97 5973.97,2433.86 5953.06,2398.53 5938.13,2368.69 5915.14,2316.50 5896.84,2263.69 5887.53,2228.18 5877.34,2180.48 5872.22,2145.69 5868.62,2107.52 5867.39,2054.77 5869.26,1992.32 5871.13,1947.34 5872.40,1916.78 5872.80,1883.85 5872.72,1850.81 5871.97,1825.65 5868.98,1795.78 5862.76,1759.78 5855.38,1724.83 5845.73,1689.14 5826.88,1637.23 5808.03,1597.36 5794.42,1572.29 5768.60,1532.19 5745.85,1500.98 5714.75,1464.36 5683.93,1434.12 5654.10,1407.80 5620.72,1382.00 5565.43,1347.88 5532.33,1331.27 5495.05,1314.32 5407.99,1286.51 5322.11,1258.62 5240.68,1231.26 5187.00,1207.55 5144.61,1183.41 5105.29,1157.62 5067.44,1127.12 5031.37,1093.82 4994.77,1053.90 4956.55,1007.69 4834.29,858.41 4799.51,817.27 4765.36,777.16 4734.33,747.94 4691.07,711.64 4653.13,684.26 4610.87,657.62 4574.96,638.74 4536.29,621.00 4506.48,608.76 4474.94,598.39 4440.46,588.57 4405.09,579.96 4369.74,573.78 4333.13,568.95 4291.88,566.64 4244.32,566.11 4134.53,572.55 4101.15,574.60 4057.05,577.31 4020.63,579.72 3984.60,580.35 3949.12,578.86 3918.76,576.27 3881.66,570.33 3842.42,561.93 3807.55,552.16 3778.33,541.77 3741.02,526.00 3679.78,495.79 3616.12,464.36 3583.44,448.31 3503.52,409.08 3438.04,383.00 3401.93,371.74 3326.78,354.12 3242.40,343.49 3197.33,341.62 3144.41,342.43 3097.68,345.74 3062.49,350.31 3027.99,356.97 2992.27,364.29 2958.19,373.59 2887.57,395.92 2798.76,424.92 2643.08,472.58 2596.21,483.07 2551.63,489.07 2502.23,491.98 2433.08,489.74 2364.82,479.70 2311.19,464.77 2279.01,453.61 2234.05,435.57 2207.22,422.96 2170.13,401.43 2128.14,371.67 1993.02,273.36 1958.10,250.38 1914.16,223.75 1876.49,205.60 1830.15,187.21 1796.48,177.26 1759.25,167.76 1717.28,161.31 1667.62,157.16 1560.08,149.55 1543.71,148.57 1496.44,145.59">
        <lane id="317450988_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="6915.01" shape="6835.94,3269.61 6771.80,3225.21 6656.20,3144.04 6507.55,3040.87 6451.65,3002.54 6415.06,2974.68 6384.61,2948.27 6358.50,2923.58 6337.41,2901.62 6315.86,2877.76 6229.86,2770.40 6143.18,2659.66 6058.68,2551.07 6025.40,2508.65 5999.82,2475.90 5972.61,2434.71 5951.65,2399.30 5936.68,2369.37 5913.65,2317.09 5895.31,2264.16 5885.97,2228.55 5875.76,2180.76 5870.63,2145.88 5867.02,2107.61 5865.79,2054.76 5867.66,1992.26 5869.53,1947.27 5870.80,1916.74 5871.20,1883.84 5871.12,1850.84 5870.37,1825.75 5867.39,1796.00 5861.19,1760.08 5853.82,1725.20 5844.20,1689.62 5825.40,1637.85 5806.60,1598.08 5793.04,1573.11 5767.28,1533.10 5744.59,1501.97 5713.58,1465.45 5682.84,1435.29 5653.08,1409.03 5619.81,1383.32 5564.65,1349.28 5531.64,1332.71 5494.47,1315.82 5407.50,1288.03 5321.61,1260.14 5240.10,1232.75 5186.28,1208.98 5143.77,1184.78 5104.35,1158.91 5066.39,1128.33 5030.24,1094.95 4993.56,1054.95 4955.31,1008.71 4833.06,859.43 4798.29,818.31 4764.20,778.26 4733.27,749.14 4690.09,712.90 4652.23,685.59 4610.07,659.01 4574.25,640.18 4535.65,622.47 4505.93,610.26 4474.47,599.92 4440.05,590.12 4404.76,581.53 4369.50,575.36 4332.98,570.54 4291.83,568.24 4244.36,567.71 4134.62,574.15 4101.25,576.20 4057.15,578.91 4020.70,581.32 3984.58,581.95 3949.02,580.46 3918.57,577.86 3881.37,571.90 3842.04,563.48 3807.07,553.69 3777.75,543.26 3740.35,527.46 3679.07,497.22 3615.41,465.80 3582.73,449.75 3502.87,410.54 3437.51,384.51 3401.51,373.28 3326.50,355.70 3242.27,345.09 3197.31,343.22 3144.48,344.03 3097.84,347.33 3062.74,351.89 3028.30,358.54 2992.64,365.85 2958.64,375.13 2888.06,397.44 2799.24,426.45 2643.49,474.13 2596.49,484.65 2551.78,490.66 2502.25,493.58 2432.94,491.34 2364.49,481.27 2310.71,466.30 2278.45,455.11 2233.41,437.04 2206.48,424.38 2169.26,402.78 2127.21,372.97 1992.11,274.68 1957.25,251.73 1913.40,225.16 1875.85,207.07 1829.63,188.72 1796.06,178.80 1758.93,169.33 1717.09,162.90 1667.50,158.76 1559.98,151.15 1543.61,150.17 1500.34,147.44">
            <param key="origId" value="317450988 154765712 154765716 154765769 154765709 154765700 154765715 154765757 881119907 154765697 482098856"/>
        </lane>
        <lane id="317450988_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="6915.01" shape="6837.76,3266.97 6773.64,3222.59 6658.04,3141.42 6509.37,3038.23 6453.53,2999.94 6417.08,2972.20 6386.75,2945.89 6360.76,2921.30 6339.75,2899.44 6318.30,2875.68 6232.36,2768.42 6145.70,2657.70 6061.20,2549.09 6027.92,2506.67 6002.42,2474.04 5975.33,2433.01 5954.47,2397.76 5939.58,2368.01 5916.63,2315.91 5898.37,2263.22 5889.09,2227.81 5878.92,2180.20 5873.81,2145.50 5870.22,2107.43 5868.99,2054.78 5870.86,1992.38 5872.73,1947.41 5874.00,1916.82 5874.40,1883.86 5874.32,1850.78 5873.57,1825.55 5870.57,1795.56 5864.33,1759.48 5856.94,1724.46 5847.26,1688.66 5828.36,1636.61 5809.46,1596.64 5795.80,1571.47 5769.92,1531.28 5747.11,1499.99 5715.92,1463.27 5685.02,1432.95 5655.12,1406.57 5621.63,1380.68 5566.21,1346.48 5533.02,1329.83 5495.63,1312.82 5408.48,1284.99 5322.61,1257.10 5241.26,1229.77 5187.72,1206.12 5145.45,1182.04 5106.23,1156.33 5068.49,1125.91 5032.50,1092.69 4995.98,1052.85 4957.79,1006.67 4835.52,857.39 4800.73,816.23 4766.52,776.06 4735.39,746.74 4692.05,710.38 4654.03,682.93 4611.67,656.23 4575.67,637.30 4536.93,619.53 4507.03,607.26 4475.41,596.86 4440.87,587.02 4405.42,578.39 4369.98,572.20 4333.28,567.36 4291.93,565.04 4244.28,564.51 4134.44,570.95 4101.05,573.00 4056.95,575.71 4020.56,578.12 3984.62,578.75 3949.22,577.26 3918.95,574.68 3881.95,568.76 3842.80,560.38 3808.03,550.63 3778.91,540.28 3741.69,524.54 3680.49,494.36 3616.83,462.92 3584.15,446.87 3504.17,407.62 3438.57,381.49 3402.35,370.20 3327.06,352.54 3242.53,341.89 3197.35,340.02 3144.34,340.83 3097.52,344.15 3062.24,348.73 3027.68,355.40 2991.90,362.73 2957.74,372.05 2887.08,394.40 2798.28,423.39 2642.67,471.03 2595.93,481.49 2551.48,487.48 2502.21,490.38 2433.22,488.14 2365.15,478.13 2311.67,463.24 2279.57,452.11 2234.69,434.10 2207.96,421.54 2171.00,400.08 2129.07,370.37 1993.93,272.04 1958.95,249.03 1914.92,222.34 1877.13,204.13 1830.67,185.70 1796.90,175.72 1759.57,166.19 1717.47,159.72 1667.74,155.56 1560.18,147.95 1543.81,146.97 1500.54,144.25">
            <param key="origId" value="317450988 154765712 154765716 154765769 154765709 154765700 154765715 154765757 881119907 154765697 482098856"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>
    <edge id="35980408#1" from="1909930939" to="1880712988" priority="14" type="highway.motorway" spreadType="center" shape="517.94,93.06 475.82,92.19 449.73,91.65 391.85,90.46 252.93,88.45 119.31,86.12 79.86,85.71 56.19,85.64 21.02,84.23 0.00,83.34">
        <lane id="35980408#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="517.92" shape="517.77,94.66 475.79,93.79 449.70,93.25 391.82,92.06 252.90,90.05 119.29,87.72 79.85,87.31 56.16,87.24 20.95,85.83 -0.07,84.94">
            <param key="origId" value="35980408 37933509 154751777 325157642 154751789 154751834 154751835 154751852"/>
        </lane>
        <lane id="35980408#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="517.92" shape="517.84,91.46 475.85,90.59 449.76,90.05 391.88,88.86 252.96,86.85 119.33,84.52 79.87,84.11 56.22,84.04 21.09,82.63 0.07,81.74">
            <param key="origId" value="35980408 37933509 154751777 325157642 154751789 154751834 154751835 154751852"/>
        </lane>
        <param key="ref" value="A 4"/>
    </edge>

    <junction id="1672438096" type="priority" x="1307.89" y="134.63" incLanes="154765698_0 154765698_1 154765698_2" intLanes=":1672438096_0_0 :1672438096_0_1" shape="1311.45,141.29 1312.09,131.71 1304.08,131.20 1303.70,137.59 1306.66,138.60 1307.58,139.42 1308.49,140.26 1309.69,140.93">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1672439076" type="priority" x="1141.38" y="125.30" incLanes="154751884_0 248645888_0 248645888_1" intLanes=":1672439076_0_0 :1672439076_1_0 :1672439076_1_1" shape="1142.33,131.91 1142.83,128.75 1143.01,128.60 1143.38,122.21 1140.08,121.99 1139.35,131.56">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1672507083" type="priority" x="1496.44" y="145.59" incLanes="317450988_0 317450988_1" intLanes=":1672507083_0_0 :1672507083_0_1 :1672507083_0_2" shape="1500.24,149.04 1500.64,142.65 1492.61,142.20 1492.13,151.79 1495.18,151.11 1496.19,150.39 1497.19,149.68 1498.45,149.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1672507683" type="dead_end" x="6836.85" y="3268.29" incLanes="" intLanes="" shape="6838.67,3265.66 6835.03,3270.92"/>
    <junction id="1880712988" type="dead_end" x="0.00" y="83.34" incLanes="35980408#1_0 35980408#1_1" intLanes="" shape="-0.14,86.54 0.14,80.14"/>
    <junction id="1909930939" type="priority" x="517.94" y="93.06" incLanes="261919656_0 261919656_1" intLanes=":1909930939_0_0 :1909930939_0_1" shape="518.09,96.26 518.06,89.86 517.87,89.86 517.74,96.26">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25418736" type="priority" x="1257.11" y="235.43" incLanes="244477230_0" intLanes=":25418736_0_0" shape="1255.36,238.11 1257.23,235.52 1257.91,234.04 1256.06,236.64">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="25418740" type="priority" x="1295.68" y="252.78" incLanes="244477227_0" intLanes=":25418740_0_0" shape="1295.35,255.96 1295.68,252.78 1295.05,255.92 1295.20,255.95">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2675499060" type="priority" x="967.15" y="114.23" incLanes="154751812_0 154751812_1 154751812_2" intLanes=":2675499060_0_0 :2675499060_0_1" shape="970.74,120.87 971.34,111.29 963.37,110.78 962.95,117.16 965.93,118.19 967.77,119.85 968.97,120.52">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="835729234" type="priority" x="1326.98" y="256.00" incLanes="244477229#0_0" intLanes=":835729234_0_0" shape="1326.74,259.19 1327.13,256.02 1326.83,255.98 1326.50,259.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_1672439092_1672439108" type="dead_end" x="1365.01" y="260.73" incLanes="" intLanes="" shape="1365.01,260.73 1364.61,263.91"/>

    <connection from="154751812" to="261919656" fromLane="1" toLane="0" via=":2675499060_0_0" dir="s" state="M"/>
    <connection from="154751812" to="261919656" fromLane="2" toLane="1" via=":2675499060_0_1" dir="s" state="M"/>
    <connection from="154751884" to="154751812" fromLane="0" toLane="0" via=":1672439076_0_0" dir="s" state="M"/>
    <connection from="154765698" to="248645888" fromLane="1" toLane="0" via=":1672438096_0_0" dir="s" state="M"/>
    <connection from="154765698" to="248645888" fromLane="2" toLane="1" via=":1672438096_0_1" dir="s" state="M"/>
    <connection from="244477227" to="244477230" fromLane="0" toLane="0" via=":25418740_0_0" dir="s" state="M"/>
    <connection from="244477229#0" to="244477227" fromLane="0" toLane="0" via=":835729234_0_0" dir="s" state="M"/>
    <connection from="244477230" to="154751884" fromLane="0" toLane="0" via=":25418736_0_0" dir="s" state="M"/>
    <connection from="248645888" to="154751812" fromLane="0" toLane="1" via=":1672439076_1_0" dir="s" state="M"/>
    <connection from="248645888" to="154751812" fromLane="1" toLane="2" via=":1672439076_1_1" dir="s" state="M"/>
    <connection from="261919656" to="35980408#1" fromLane="0" toLane="0" via=":1909930939_0_0" dir="s" state="M"/>
    <connection from="261919656" to="35980408#1" fromLane="1" toLane="1" via=":1909930939_0_1" dir="s" state="M"/>
    <connection from="317450988" to="154765698" fromLane="0" toLane="0" via=":1672507083_0_0" dir="s" state="M"/>
    <connection from="317450988" to="154765698" fromLane="0" toLane="1" via=":1672507083_0_1" dir="s" state="M"/>
    <connection from="317450988" to="154765698" fromLane="1" toLane="2" via=":1672507083_0_2" dir="s" state="M"/>

    <connection from=":1672438096_0" to="248645888" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672438096_0" to="248645888" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1672439076_0" to="154751812" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672439076_1" to="154751812" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1672439076_1" to="154751812" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1672507083_0" to="154765698" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1672507083_0" to="154765698" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1672507083_0" to="154765698" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1909930939_0" to="35980408#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1909930939_0" to="35980408#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":25418736_0" to="154751884" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25418740_0" to="244477230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2675499060_0" to="261919656" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2675499060_0" to="261919656" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":835729234_0" to="244477227" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
