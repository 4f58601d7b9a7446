<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T20:08:57.765972+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="range.nod.xml"/>
        <edge-files value="range.edg.xml"/>
    </input>

    <output>
        <output-file value="range.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,3000.00" origBoundary="0.00,0.00,2000.00,3000.00" projParameter="!"/>

    <edge id=":m_0" function="internal">
        <lane id=":m_0_0" index="0" allow="passenger delivery bicycle scooter" speed="7.25" length="16.07" shape="1005.89,859.03 1002.94,862.85 1000.00,864.13 997.06,862.85 994.11,859.03"/>
    </edge>
    <edge id=":m_1" function="internal">
        <lane id=":m_1_0" index="0" allow="passenger delivery bicycle scooter" speed="5.47" length="8.51" shape="996.88,857.43 998.44,859.45 1000.00,860.13 1001.56,859.45 1003.12,857.43"/>
    </edge>
    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="0.00,1.60 -1.20,0.80 -1.60,0.00 -1.20,-0.80 0.00,-1.60"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="passenger delivery bicycle scooter" speed="9.79" length="13.07" shape="504.12,10.33 501.66,6.51 499.32,3.78 497.10,2.15 495.00,1.60"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="passenger delivery bicycle scooter" speed="7.80" length="3.73" shape="504.12,10.33 502.70,6.88"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="504.12,10.33 504.21,8.89"/>
    </edge>
    <edge id=":n1_9" function="internal">
        <lane id=":n1_9_0" index="0" allow="passenger delivery bicycle scooter" speed="7.80" length="15.07" shape="502.70,6.88 501.96,5.11 502.40,1.38 505.41,-0.85 511.01,-1.60"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="504.21,8.89 504.70,8.15 505.60,8.09 506.89,8.73"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.17" length="11.24" shape="511.01,1.60 507.66,2.05 505.86,3.38 505.60,5.61 506.89,8.73"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="passenger delivery bicycle scooter" speed="7.95" length="16.01" shape="511.01,1.60 495.00,1.60"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="passenger delivery bicycle scooter" speed="2.00" length="4.67" shape="511.01,1.60 509.81,0.80 509.41,0.00 509.81,-0.80 511.01,-1.60"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="passenger delivery bicycle scooter" speed="7.95" length="16.01" shape="495.00,-1.60 511.01,-1.60"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="passenger delivery bicycle scooter" speed="10.92" length="16.39" shape="495.00,-1.60 497.96,-0.95 500.93,0.98 503.91,4.21 506.89,8.73"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="495.00,-1.60 496.20,-0.80"/>
    </edge>
    <edge id=":n1_11" function="internal">
        <lane id=":n1_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="496.20,-0.80 496.60,0.00 496.20,0.80 495.00,1.60"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="passenger delivery bicycle scooter" speed="9.79" length="13.07" shape="1505.00,1.60 1502.90,2.15 1500.68,3.78 1498.34,6.51 1495.88,10.33"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="passenger delivery bicycle scooter" speed="7.95" length="16.01" shape="1505.00,1.60 1488.99,1.60"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.24" shape="1505.00,1.60 1503.97,0.91"/>
    </edge>
    <edge id=":n2_9" function="internal">
        <lane id=":n2_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.43" shape="1503.97,0.91 1503.80,0.80 1503.40,0.00 1503.80,-0.80 1505.00,-1.60"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" allow="passenger delivery bicycle scooter" speed="7.95" length="16.01" shape="1488.99,-1.60 1505.00,-1.60"/>
    </edge>
    <edge id=":n2_4" function="internal">
        <lane id=":n2_4_0" index="0" allow="passenger delivery bicycle scooter" speed="7.80" length="18.80" shape="1488.99,-1.60 1494.59,-0.85 1497.60,1.38 1498.04,5.11 1495.88,10.33"/>
    </edge>
    <edge id=":n2_5" function="internal">
        <lane id=":n2_5_0" index="0" allow="passenger delivery bicycle scooter" speed="2.00" length="4.67" shape="1488.99,-1.60 1490.19,-0.80 1490.59,0.00 1490.19,0.80 1488.99,1.60"/>
    </edge>
    <edge id=":n2_6" function="internal">
        <lane id=":n2_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.17" length="11.24" shape="1493.11,8.73 1494.40,5.61 1494.14,3.38 1492.34,2.05 1488.99,1.60"/>
    </edge>
    <edge id=":n2_7" function="internal">
        <lane id=":n2_7_0" index="0" allow="passenger delivery bicycle scooter" speed="10.92" length="16.39" shape="1493.11,8.73 1496.09,4.21 1499.07,0.98 1502.04,-0.95 1505.00,-1.60"/>
    </edge>
    <edge id=":n2_8" function="internal">
        <lane id=":n2_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="1493.11,8.73 1494.40,8.09"/>
    </edge>
    <edge id=":n2_10" function="internal">
        <lane id=":n2_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="1494.40,8.09 1495.30,8.15 1495.79,8.89 1495.88,10.33"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="2000.00,-1.60 2001.20,-0.80 2001.60,0.00 2001.20,0.80 2000.00,1.60"/>
    </edge>

    <edge id="-d1" from="m" to="n1" priority="-1">
        <lane id="-d1_0" index="0" allow="pedestrian" speed="13.89" length="979.99" width="2.00" shape="991.86,860.33 501.87,11.63"/>
        <lane id="-d1_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="979.99" shape="994.11,859.03 504.12,10.33"/>
    </edge>
    <edge id="-d2" from="n2" to="m" priority="-1">
        <lane id="-d2_0" index="0" allow="pedestrian" speed="13.89" length="979.99" width="2.00" shape="1498.13,11.63 1008.14,860.33"/>
        <lane id="-d2_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="979.99" shape="1495.88,10.33 1005.89,859.03"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="-1">
        <lane id="-e0_0" index="0" allow="pedestrian" speed="13.89" length="495.00" width="2.00" shape="495.00,4.20 0.00,4.20"/>
        <lane id="-e0_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="495.00" shape="495.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="-e1" from="n2" to="n1" priority="-1">
        <lane id="-e1_0" index="0" allow="pedestrian" speed="2.00" length="977.99" width="2.00" shape="1488.99,4.20 511.01,4.20"/>
        <lane id="-e1_1" index="1" allow="passenger delivery bicycle scooter" speed="2.00" length="977.99" shape="1488.99,1.60 511.01,1.60"/>
    </edge>
    <edge id="-e2" from="n3" to="n2" priority="-1">
        <lane id="-e2_0" index="0" allow="pedestrian" speed="13.89" length="495.00" width="2.00" shape="2000.00,4.20 1505.00,4.20"/>
        <lane id="-e2_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="495.00" shape="2000.00,1.60 1505.00,1.60"/>
    </edge>
    <edge id="-z" from="z1" to="z0" priority="-1">
        <lane id="-z_0" index="0" allow="pedestrian" speed="5.00" length="100.00" shape="100.00,3001.60 0.00,3001.60"/>
    </edge>
    <edge id="d1" from="n1" to="m" priority="-1">
        <lane id="d1_0" index="0" allow="pedestrian" speed="13.89" length="979.99" width="2.00" shape="509.14,7.43 999.13,856.13"/>
        <lane id="d1_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="979.99" shape="506.89,8.73 996.88,857.43"/>
    </edge>
    <edge id="d2" from="m" to="n2" priority="-1">
        <lane id="d2_0" index="0" allow="pedestrian" speed="13.89" length="979.99" width="2.00" shape="1000.87,856.13 1490.86,7.43"/>
        <lane id="d2_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="979.99" shape="1003.12,857.43 1493.11,8.73"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="-1">
        <lane id="e0_0" index="0" allow="pedestrian" speed="13.89" length="495.00" width="2.00" shape="0.00,-4.20 495.00,-4.20"/>
        <lane id="e0_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="495.00" shape="0.00,-1.60 495.00,-1.60"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="-1">
        <lane id="e1_0" index="0" allow="pedestrian" speed="2.00" length="977.99" width="2.00" shape="511.01,-4.20 1488.99,-4.20"/>
        <lane id="e1_1" index="1" allow="passenger delivery bicycle scooter" speed="2.00" length="977.99" shape="511.01,-1.60 1488.99,-1.60"/>
    </edge>
    <edge id="e2" from="n2" to="n3" priority="-1">
        <lane id="e2_0" index="0" allow="pedestrian" speed="13.89" length="495.00" width="2.00" shape="1505.00,-4.20 2000.00,-4.20"/>
        <lane id="e2_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="495.00" shape="1505.00,-1.60 2000.00,-1.60"/>
    </edge>
    <edge id="z" from="z0" to="z1" priority="-1">
        <lane id="z_0" index="0" allow="pedestrian" speed="5.00" length="100.00" shape="0.00,2998.40 100.00,2998.40"/>
    </edge>

    <junction id="m" type="priority" x="1000.00" y="866.03" incLanes="-d2_0 -d2_1 d1_0 d1_1" intLanes=":m_0_0 :m_1_0" shape="1009.01,860.83 1000.00,855.63 990.99,860.83 994.00,865.16 997.00,867.76 1000.00,868.63 1003.00,867.76 1006.00,865.16">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n0" type="priority" x="0.00" y="0.00" incLanes="-e0_0 -e0_1" intLanes=":n0_0_0" shape="0.00,0.00 0.00,5.20 0.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="500.00" y="0.00" incLanes="-d1_0 -d1_1 -e1_0 -e1_1 e0_0 e0_1" intLanes=":n1_0_0 :n1_9_0 :n1_10_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_11_0" shape="501.00,12.13 510.01,6.93 509.67,5.97 509.76,5.63 510.01,5.39 510.42,5.25 511.01,5.20 511.01,-5.20 495.00,-5.20 495.00,5.20 496.55,5.97 497.50,6.93 498.55,8.28 499.72,10.01">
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
    <junction id="n2" type="priority" x="1500.00" y="0.00" incLanes="-e2_0 -e2_1 e1_0 e1_1 d2_0 d2_1" intLanes=":n2_0_0 :n2_1_0 :n2_9_0 :n2_3_0 :n2_4_0 :n2_5_0 :n2_6_0 :n2_7_0 :n2_10_0" shape="1505.00,5.20 1505.00,-5.20 1488.99,-5.20 1488.99,5.20 1489.99,5.39 1490.24,5.63 1490.33,5.97 1490.24,6.40 1489.99,6.93 1499.00,12.13 1500.28,10.01 1501.45,8.28 1502.50,6.93 1503.45,5.97 1504.28,5.39">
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
    <junction id="n3" type="priority" x="2000.00" y="0.00" incLanes="e2_0 e2_1" intLanes=":n3_0_0" shape="2000.00,0.00 2000.00,-5.20 2000.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="z0" type="dead_end" x="0.00" y="3000.00" incLanes="-z_0" intLanes="" shape="0.00,3000.00 0.00,3003.20 0.00,3000.00"/>
    <junction id="z1" type="dead_end" x="100.00" y="3000.00" incLanes="z_0" intLanes="" shape="100.00,3000.00 100.00,2996.80 100.00,3000.00"/>

    <junction id=":n1_9_0" type="internal" x="502.70" y="6.88" incLanes=":n1_1_0 e0_1" intLanes=":n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0"/>
    <junction id=":n1_10_0" type="internal" x="504.21" y="8.89" incLanes=":n1_2_0 -e1_1 e0_1" intLanes=":n1_3_0 :n1_7_0"/>
    <junction id=":n1_11_0" type="internal" x="496.20" y="-0.80" incLanes=":n1_8_0 -d1_1 -e1_1" intLanes=":n1_0_0 :n1_4_0"/>
    <junction id=":n2_9_0" type="internal" x="1503.97" y="0.91" incLanes=":n2_2_0 d2_1 e1_1" intLanes=":n2_3_0 :n2_7_0"/>
    <junction id=":n2_10_0" type="internal" x="1494.40" y="8.09" incLanes=":n2_8_0 -e2_1 e1_1" intLanes=":n2_0_0 :n2_4_0"/>

    <connection from="-d1" to="-e0" fromLane="1" toLane="1" via=":n1_0_0" dir="r" state="M"/>
    <connection from="-d1" to="e1" fromLane="1" toLane="1" via=":n1_1_0" dir="l" state="m"/>
    <connection from="-d1" to="d1" fromLane="1" toLane="1" via=":n1_2_0" dir="t" state="m"/>
    <connection from="-d2" to="-d1" fromLane="1" toLane="1" via=":m_0_0" dir="l" state="M"/>
    <connection from="-e0" to="e0" fromLane="1" toLane="1" via=":n0_0_0" dir="t" state="M"/>
    <connection from="-e1" to="d1" fromLane="1" toLane="1" via=":n1_3_0" dir="r" state="m"/>
    <connection from="-e1" to="-e0" fromLane="1" toLane="1" via=":n1_4_0" dir="s" state="m"/>
    <connection from="-e1" to="e1" fromLane="1" toLane="1" via=":n1_5_0" dir="t" state="m"/>
    <connection from="-e2" to="-d2" fromLane="1" toLane="1" via=":n2_0_0" dir="r" state="M"/>
    <connection from="-e2" to="-e1" fromLane="1" toLane="1" via=":n2_1_0" dir="s" state="m"/>
    <connection from="-e2" to="e2" fromLane="1" toLane="1" via=":n2_2_0" dir="t" state="m"/>
    <connection from="d1" to="d2" fromLane="1" toLane="1" via=":m_1_0" dir="r" state="M"/>
    <connection from="d2" to="-e1" fromLane="1" toLane="1" via=":n2_6_0" dir="r" state="M"/>
    <connection from="d2" to="e2" fromLane="1" toLane="1" via=":n2_7_0" dir="l" state="M"/>
    <connection from="d2" to="-d2" fromLane="1" toLane="1" via=":n2_8_0" dir="t" state="m"/>
    <connection from="e0" to="e1" fromLane="1" toLane="1" via=":n1_6_0" dir="s" state="M"/>
    <connection from="e0" to="d1" fromLane="1" toLane="1" via=":n1_7_0" dir="l" state="M"/>
    <connection from="e0" to="-e0" fromLane="1" toLane="1" via=":n1_8_0" dir="t" state="m"/>
    <connection from="e1" to="e2" fromLane="1" toLane="1" via=":n2_3_0" dir="s" state="m"/>
    <connection from="e1" to="-d2" fromLane="1" toLane="1" via=":n2_4_0" dir="l" state="m"/>
    <connection from="e1" to="-e1" fromLane="1" toLane="1" via=":n2_5_0" dir="t" state="m"/>
    <connection from="e2" to="-e2" fromLane="1" toLane="1" via=":n3_0_0" dir="t" state="M"/>

    <connection from=":m_0" to="-d1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m_1" to="d2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n0_0" to="e0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n1_0" to="-e0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_1" to="e1" fromLane="0" toLane="1" via=":n1_9_0" dir="l" state="m"/>
    <connection from=":n1_9" to="e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_2" to="d1" fromLane="0" toLane="1" via=":n1_10_0" dir="t" state="m"/>
    <connection from=":n1_10" to="d1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n1_3" to="d1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_4" to="-e0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_5" to="e1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n1_6" to="e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_7" to="d1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_8" to="-e0" fromLane="0" toLane="1" via=":n1_11_0" dir="t" state="m"/>
    <connection from=":n1_11" to="-e0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n2_0" to="-d2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n2_1" to="-e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2" to="e2" fromLane="0" toLane="1" via=":n2_9_0" dir="t" state="m"/>
    <connection from=":n2_9" to="e2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n2_3" to="e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_4" to="-d2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_5" to="-e1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n2_6" to="-e1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n2_7" to="e2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_8" to="-d2" fromLane="0" toLane="1" via=":n2_10_0" dir="t" state="m"/>
    <connection from=":n2_10" to="-d2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n3_0" to="-e2" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
