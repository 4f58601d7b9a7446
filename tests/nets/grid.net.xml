<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T20:08:57.950130+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="grid.nod.xml"/>
        <edge-files value="grid.edg.xml"/>
    </input>

    <output>
        <output-file value="grid.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-681718.32,-5913568.39" convBoundary="0.00,0.00,831.93,835.57" origBoundary="-6.270000,53.340000,-6.257964,53.347237" projParameter="+proj=utm +zone=29 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":j00_0" function="internal">
        <lane id=":j00_0_0" index="0" allow="passenger delivery bicycle scooter" speed="5.37" length="5.81" shape="35.93,1.80 34.34,1.96 33.19,2.59 32.48,3.69 32.19,5.26"/>
    </edge>
    <edge id=":j00_1" function="internal">
        <lane id=":j00_1_0" index="0" allow="passenger delivery bicycle scooter" speed="7.10" length="10.97" shape="28.99,5.14 29.53,2.18 30.89,0.10 33.06,-1.09 36.05,-1.40"/>
    </edge>
    <edge id=":j01_0" function="internal">
        <lane id=":j01_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="30.22,203.09 27.76,203.35 25.97,204.33 24.86,206.04 24.41,208.48"/>
    </edge>
    <edge id=":j01_1" function="internal">
        <lane id=":j01_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="30.22,203.09 26.40,202.40 23.71,200.64 22.17,197.83 21.77,193.96"/>
    </edge>
    <edge id=":j01_2" function="internal">
        <lane id=":j01_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="30.22,203.09 29.06,202.25 28.69,201.43 29.12,200.65 30.35,199.90"/>
    </edge>
    <edge id=":j01_3" function="internal">
        <lane id=":j01_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="24.96,194.09 25.22,196.55 26.20,198.34 27.91,199.45 30.35,199.90"/>
    </edge>
    <edge id=":j01_4" function="internal">
        <lane id=":j01_4_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="24.96,194.09 24.41,208.48"/>
    </edge>
    <edge id=":j01_5" function="internal">
        <lane id=":j01_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="24.96,194.09 24.12,195.25"/>
    </edge>
    <edge id=":j01_9" function="internal">
        <lane id=":j01_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="24.12,195.25 23.30,195.62 22.52,195.19 21.77,193.96"/>
    </edge>
    <edge id=":j01_6" function="internal">
        <lane id=":j01_6_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="21.22,208.35 21.77,193.96"/>
    </edge>
    <edge id=":j01_7" function="internal">
        <lane id=":j01_7_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="21.22,208.35 21.91,204.53 22.01,204.38"/>
    </edge>
    <edge id=":j01_8" function="internal">
        <lane id=":j01_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="21.22,208.35 22.06,207.18"/>
    </edge>
    <edge id=":j01_10" function="internal">
        <lane id=":j01_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="22.01,204.38 23.67,201.84 26.48,200.30 30.35,199.90"/>
    </edge>
    <edge id=":j01_11" function="internal">
        <lane id=":j01_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="22.06,207.18 22.88,206.82 23.66,207.25 24.41,208.48"/>
    </edge>
    <edge id=":j02_0" function="internal">
        <lane id=":j02_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="22.52,404.30 20.06,404.56 18.27,405.54 17.16,407.25 16.71,409.69"/>
    </edge>
    <edge id=":j02_1" function="internal">
        <lane id=":j02_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="22.52,404.30 18.70,403.61 16.01,401.85 14.47,399.04 14.07,395.17"/>
    </edge>
    <edge id=":j02_2" function="internal">
        <lane id=":j02_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="22.52,404.30 21.36,403.46 20.99,402.64 21.42,401.86 22.65,401.11"/>
    </edge>
    <edge id=":j02_3" function="internal">
        <lane id=":j02_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="17.26,395.30 17.52,397.76 18.50,399.55 20.21,400.66 22.65,401.11"/>
    </edge>
    <edge id=":j02_4" function="internal">
        <lane id=":j02_4_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="17.26,395.30 16.71,409.69"/>
    </edge>
    <edge id=":j02_5" function="internal">
        <lane id=":j02_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="17.26,395.30 16.42,396.47"/>
    </edge>
    <edge id=":j02_9" function="internal">
        <lane id=":j02_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="16.42,396.47 15.60,396.83 14.82,396.40 14.07,395.17"/>
    </edge>
    <edge id=":j02_6" function="internal">
        <lane id=":j02_6_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="13.52,409.56 14.07,395.17"/>
    </edge>
    <edge id=":j02_7" function="internal">
        <lane id=":j02_7_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="13.52,409.56 14.21,405.74 14.31,405.59"/>
    </edge>
    <edge id=":j02_8" function="internal">
        <lane id=":j02_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="13.52,409.56 14.36,408.40"/>
    </edge>
    <edge id=":j02_10" function="internal">
        <lane id=":j02_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="14.31,405.59 15.97,403.05 18.78,401.51 22.65,401.11"/>
    </edge>
    <edge id=":j02_11" function="internal">
        <lane id=":j02_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="14.36,408.40 15.18,408.03 15.96,408.46 16.71,409.69"/>
    </edge>
    <edge id=":j03_0" function="internal">
        <lane id=":j03_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="14.83,605.52 12.37,605.78 10.58,606.76 9.47,608.47 9.02,610.91"/>
    </edge>
    <edge id=":j03_1" function="internal">
        <lane id=":j03_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="14.83,605.52 11.01,604.83 8.32,603.07 6.78,600.26 6.38,596.39"/>
    </edge>
    <edge id=":j03_2" function="internal">
        <lane id=":j03_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="14.83,605.52 13.66,604.68 13.30,603.86 13.73,603.08 14.96,602.33"/>
    </edge>
    <edge id=":j03_3" function="internal">
        <lane id=":j03_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="9.57,596.52 9.83,598.98 10.81,600.77 12.52,601.88 14.96,602.33"/>
    </edge>
    <edge id=":j03_4" function="internal">
        <lane id=":j03_4_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="9.57,596.52 9.02,610.91"/>
    </edge>
    <edge id=":j03_5" function="internal">
        <lane id=":j03_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="9.57,596.52 8.73,597.69"/>
    </edge>
    <edge id=":j03_9" function="internal">
        <lane id=":j03_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="8.73,597.69 7.91,598.05 7.13,597.62 6.38,596.39"/>
    </edge>
    <edge id=":j03_6" function="internal">
        <lane id=":j03_6_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="5.83,610.78 6.38,596.39"/>
    </edge>
    <edge id=":j03_7" function="internal">
        <lane id=":j03_7_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="5.83,610.78 6.52,606.96 6.62,606.81"/>
    </edge>
    <edge id=":j03_8" function="internal">
        <lane id=":j03_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="5.83,610.78 6.67,609.61"/>
    </edge>
    <edge id=":j03_10" function="internal">
        <lane id=":j03_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="6.62,606.81 8.28,604.27 11.09,602.73 14.96,602.33"/>
    </edge>
    <edge id=":j03_11" function="internal">
        <lane id=":j03_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="6.67,609.61 7.49,609.25 8.27,609.68 9.02,610.91"/>
    </edge>
    <edge id=":j04_0" function="internal">
        <lane id=":j04_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="1.87,797.73 2.13,800.19 3.11,801.98 4.82,803.09 7.26,803.54"/>
    </edge>
    <edge id=":j04_1" function="internal">
        <lane id=":j04_1_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="1.87,797.73 1.03,798.90 0.21,799.26 -0.57,798.83 -1.32,797.60"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="238.21,9.54 235.75,9.80 233.96,10.78 232.85,12.49 232.40,14.93"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="238.21,9.54 223.82,8.99"/>
    </edge>
    <edge id=":j10_2" function="internal">
        <lane id=":j10_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="238.21,9.54 237.04,8.70"/>
    </edge>
    <edge id=":j10_9" function="internal">
        <lane id=":j10_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="237.04,8.70 236.68,7.88 237.11,7.10 238.34,6.35"/>
    </edge>
    <edge id=":j10_3" function="internal">
        <lane id=":j10_3_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="223.95,5.80 238.34,6.35"/>
    </edge>
    <edge id=":j10_4" function="internal">
        <lane id=":j10_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="223.95,5.80 227.77,6.49 227.92,6.59"/>
    </edge>
    <edge id=":j10_5" function="internal">
        <lane id=":j10_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="223.95,5.80 225.11,6.64"/>
    </edge>
    <edge id=":j10_10" function="internal">
        <lane id=":j10_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="227.92,6.59 230.46,8.25 232.00,11.06 232.40,14.93"/>
    </edge>
    <edge id=":j10_11" function="internal">
        <lane id=":j10_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="225.11,6.64 225.48,7.46 225.05,8.24 223.82,8.99"/>
    </edge>
    <edge id=":j10_6" function="internal">
        <lane id=":j10_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="229.21,14.80 228.95,12.34 227.97,10.55 226.26,9.44 223.82,8.99"/>
    </edge>
    <edge id=":j10_7" function="internal">
        <lane id=":j10_7_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="229.21,14.80 229.90,10.98 231.66,8.29 234.47,6.75 238.34,6.35"/>
    </edge>
    <edge id=":j10_8" function="internal">
        <lane id=":j10_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="229.21,14.80 230.05,13.64 230.87,13.27 231.65,13.70 232.40,14.93"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="230.50,210.75 228.04,211.01 226.25,211.99 225.14,213.70 224.69,216.14"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="230.50,210.75 216.11,210.20"/>
    </edge>
    <edge id=":j11_2" function="internal">
        <lane id=":j11_2_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="230.50,210.75 226.68,210.06 223.99,208.30 222.45,205.49 222.05,201.62"/>
    </edge>
    <edge id=":j11_3" function="internal">
        <lane id=":j11_3_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="230.50,210.75 229.34,209.91 228.97,209.09 229.40,208.31 230.63,207.56"/>
    </edge>
    <edge id=":j11_4" function="internal">
        <lane id=":j11_4_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="225.24,201.75 225.50,204.21 226.48,206.00 228.19,207.11 230.63,207.56"/>
    </edge>
    <edge id=":j11_5" function="internal">
        <lane id=":j11_5_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="225.24,201.75 224.69,216.14"/>
    </edge>
    <edge id=":j11_6" function="internal">
        <lane id=":j11_6_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="225.24,201.75 224.55,205.57 224.45,205.72"/>
    </edge>
    <edge id=":j11_7" function="internal">
        <lane id=":j11_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="225.24,201.75 224.40,202.91"/>
    </edge>
    <edge id=":j11_16" function="internal">
        <lane id=":j11_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="224.45,205.72 222.79,208.26 219.98,209.80 216.11,210.20"/>
    </edge>
    <edge id=":j11_17" function="internal">
        <lane id=":j11_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="224.40,202.91 223.58,203.28 222.80,202.85 222.05,201.62"/>
    </edge>
    <edge id=":j11_8" function="internal">
        <lane id=":j11_8_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="216.24,207.01 218.70,206.75 220.49,205.77 221.60,204.06 222.05,201.62"/>
    </edge>
    <edge id=":j11_9" function="internal">
        <lane id=":j11_9_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="216.24,207.01 230.63,207.56"/>
    </edge>
    <edge id=":j11_10" function="internal">
        <lane id=":j11_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="216.24,207.01 220.06,207.70 222.75,209.46 224.29,212.27 224.69,216.14"/>
    </edge>
    <edge id=":j11_11" function="internal">
        <lane id=":j11_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="216.24,207.01 217.40,207.85 217.77,208.67 217.34,209.45 216.11,210.20"/>
    </edge>
    <edge id=":j11_12" function="internal">
        <lane id=":j11_12_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="221.50,216.01 221.24,213.55 220.26,211.76 218.55,210.65 216.11,210.20"/>
    </edge>
    <edge id=":j11_13" function="internal">
        <lane id=":j11_13_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="221.50,216.01 222.05,201.62"/>
    </edge>
    <edge id=":j11_14" function="internal">
        <lane id=":j11_14_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="221.50,216.01 222.19,212.19 222.29,212.04"/>
    </edge>
    <edge id=":j11_15" function="internal">
        <lane id=":j11_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="221.50,216.01 222.34,214.85"/>
    </edge>
    <edge id=":j11_18" function="internal">
        <lane id=":j11_18_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="222.29,212.04 223.95,209.50 226.76,207.96 230.63,207.56"/>
    </edge>
    <edge id=":j11_19" function="internal">
        <lane id=":j11_19_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="222.34,214.85 223.16,214.48 223.94,214.91 224.69,216.14"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" allow="bicycle scooter" speed="6.51" length="9.03" shape="222.79,411.97 220.33,412.23 218.54,413.21 217.43,414.92 216.98,417.36"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" allow="bicycle scooter" speed="9.45" length="14.40" shape="222.79,411.97 208.40,411.42"/>
    </edge>
    <edge id=":j12_2" function="internal">
        <lane id=":j12_2_0" index="0" allow="bicycle scooter" speed="8.00" length="14.19" shape="222.79,411.97 218.97,411.28 216.28,409.52 214.74,406.71 214.34,402.84"/>
    </edge>
    <edge id=":j12_3" function="internal">
        <lane id=":j12_3_0" index="0" allow="pedestrian bicycle scooter" speed="3.65" length="4.67" shape="222.79,411.97 221.63,411.13 221.26,410.31 221.69,409.53 222.92,408.78"/>
    </edge>
    <edge id=":j12_4" function="internal">
        <lane id=":j12_4_0" index="0" allow="bicycle scooter" speed="6.51" length="9.03" shape="217.53,402.97 217.79,405.43 218.77,407.22 220.48,408.33 222.92,408.78"/>
    </edge>
    <edge id=":j12_5" function="internal">
        <lane id=":j12_5_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="217.53,402.97 216.98,417.36"/>
    </edge>
    <edge id=":j12_6" function="internal">
        <lane id=":j12_6_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="217.53,402.97 216.84,406.79 216.74,406.94"/>
    </edge>
    <edge id=":j12_7" function="internal">
        <lane id=":j12_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="217.53,402.97 216.69,404.14"/>
    </edge>
    <edge id=":j12_16" function="internal">
        <lane id=":j12_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="216.74,406.94 215.08,409.48 212.27,411.02 208.40,411.42"/>
    </edge>
    <edge id=":j12_17" function="internal">
        <lane id=":j12_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="216.69,404.14 215.87,404.50 215.09,404.07 214.34,402.84"/>
    </edge>
    <edge id=":j12_8" function="internal">
        <lane id=":j12_8_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="208.53,408.23 210.99,407.97 212.78,406.99 213.89,405.28 214.34,402.84"/>
    </edge>
    <edge id=":j12_9" function="internal">
        <lane id=":j12_9_0" index="0" allow="bicycle scooter" speed="9.45" length="14.40" shape="208.53,408.23 222.92,408.78"/>
    </edge>
    <edge id=":j12_10" function="internal">
        <lane id=":j12_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="208.53,408.23 212.35,408.92 215.04,410.68 216.58,413.49 216.98,417.36"/>
    </edge>
    <edge id=":j12_11" function="internal">
        <lane id=":j12_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="208.53,408.23 209.70,409.07 210.06,409.89 209.63,410.67 208.40,411.42"/>
    </edge>
    <edge id=":j12_12" function="internal">
        <lane id=":j12_12_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="213.79,417.23 213.53,414.77 212.55,412.98 210.84,411.87 208.40,411.42"/>
    </edge>
    <edge id=":j12_13" function="internal">
        <lane id=":j12_13_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="213.79,417.23 214.34,402.84"/>
    </edge>
    <edge id=":j12_14" function="internal">
        <lane id=":j12_14_0" index="0" allow="bicycle scooter" speed="8.00" length="4.07" shape="213.79,417.23 214.48,413.41 214.58,413.26"/>
    </edge>
    <edge id=":j12_15" function="internal">
        <lane id=":j12_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="213.79,417.23 214.63,416.06"/>
    </edge>
    <edge id=":j12_18" function="internal">
        <lane id=":j12_18_0" index="0" allow="bicycle scooter" speed="8.00" length="10.13" shape="214.58,413.26 216.24,410.72 219.05,409.18 222.92,408.78"/>
    </edge>
    <edge id=":j12_19" function="internal">
        <lane id=":j12_19_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="214.63,416.06 215.45,415.70 216.23,416.13 216.98,417.36"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="215.09,613.18 212.63,613.44 210.84,614.42 209.73,616.13 209.28,618.57"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="215.09,613.18 200.70,612.63"/>
    </edge>
    <edge id=":j13_2" function="internal">
        <lane id=":j13_2_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="215.09,613.18 211.27,612.49 208.58,610.73 207.04,607.92 206.64,604.05"/>
    </edge>
    <edge id=":j13_3" function="internal">
        <lane id=":j13_3_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="215.09,613.18 213.93,612.34 213.56,611.52 213.99,610.74 215.22,609.99"/>
    </edge>
    <edge id=":j13_4" function="internal">
        <lane id=":j13_4_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="209.83,604.18 210.09,606.64 211.07,608.43 212.78,609.54 215.22,609.99"/>
    </edge>
    <edge id=":j13_5" function="internal">
        <lane id=":j13_5_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="209.83,604.18 209.28,618.57"/>
    </edge>
    <edge id=":j13_6" function="internal">
        <lane id=":j13_6_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="209.83,604.18 209.14,608.00 209.04,608.15"/>
    </edge>
    <edge id=":j13_7" function="internal">
        <lane id=":j13_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="209.83,604.18 208.99,605.35"/>
    </edge>
    <edge id=":j13_16" function="internal">
        <lane id=":j13_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="209.04,608.15 207.38,610.69 204.57,612.23 200.70,612.63"/>
    </edge>
    <edge id=":j13_17" function="internal">
        <lane id=":j13_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="208.99,605.35 208.17,605.71 207.39,605.28 206.64,604.05"/>
    </edge>
    <edge id=":j13_8" function="internal">
        <lane id=":j13_8_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="200.83,609.44 203.29,609.18 205.08,608.20 206.19,606.49 206.64,604.05"/>
    </edge>
    <edge id=":j13_9" function="internal">
        <lane id=":j13_9_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="200.83,609.44 215.22,609.99"/>
    </edge>
    <edge id=":j13_10" function="internal">
        <lane id=":j13_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="200.83,609.44 204.65,610.13 207.34,611.89 208.88,614.70 209.28,618.57"/>
    </edge>
    <edge id=":j13_11" function="internal">
        <lane id=":j13_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="200.83,609.44 201.99,610.28 202.36,611.10 201.93,611.88 200.70,612.63"/>
    </edge>
    <edge id=":j13_12" function="internal">
        <lane id=":j13_12_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="206.09,618.44 205.83,615.98 204.85,614.19 203.14,613.08 200.70,612.63"/>
    </edge>
    <edge id=":j13_13" function="internal">
        <lane id=":j13_13_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="206.09,618.44 206.64,604.05"/>
    </edge>
    <edge id=":j13_14" function="internal">
        <lane id=":j13_14_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="206.09,618.44 206.78,614.62 206.88,614.47"/>
    </edge>
    <edge id=":j13_15" function="internal">
        <lane id=":j13_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="206.09,618.44 206.93,617.28"/>
    </edge>
    <edge id=":j13_18" function="internal">
        <lane id=":j13_18_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="206.88,614.47 208.54,611.93 211.35,610.39 215.22,609.99"/>
    </edge>
    <edge id=":j13_19" function="internal">
        <lane id=":j13_19_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="206.93,617.28 207.75,616.91 208.53,617.34 209.28,618.57"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="202.12,805.40 202.38,807.86 203.36,809.65 205.07,810.76 207.51,811.21"/>
    </edge>
    <edge id=":j14_1" function="internal">
        <lane id=":j14_1_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="202.12,805.40 201.28,806.56 200.46,806.93 199.68,806.50 198.93,805.27"/>
    </edge>
    <edge id=":j14_2" function="internal">
        <lane id=":j14_2_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="193.12,810.66 195.58,810.40 197.37,809.42 198.48,807.71 198.93,805.27"/>
    </edge>
    <edge id=":j14_3" function="internal">
        <lane id=":j14_3_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="193.12,810.66 207.51,811.21"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" allow="passenger delivery bicycle scooter" speed="5.55" length="9.03" shape="438.49,17.21 436.03,17.47 434.24,18.45 433.13,20.16 432.68,22.60"/>
    </edge>
    <edge id=":j20_1" function="internal">
        <lane id=":j20_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.34" length="14.40" shape="438.49,17.21 424.10,16.66"/>
    </edge>
    <edge id=":j20_2" function="internal">
        <lane id=":j20_2_0" index="0" allow="passenger delivery bicycle scooter" speed="2.78" length="1.44" shape="438.49,17.21 437.33,16.37"/>
    </edge>
    <edge id=":j20_9" function="internal">
        <lane id=":j20_9_0" index="0" allow="passenger delivery bicycle scooter" speed="2.78" length="3.23" shape="437.33,16.37 436.96,15.55 437.39,14.77 438.62,14.02"/>
    </edge>
    <edge id=":j20_3" function="internal">
        <lane id=":j20_3_0" index="0" allow="passenger delivery bicycle scooter" speed="8.34" length="14.40" shape="424.23,13.47 438.62,14.02"/>
    </edge>
    <edge id=":j20_4" function="internal">
        <lane id=":j20_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="424.23,13.47 428.05,14.16 428.20,14.26"/>
    </edge>
    <edge id=":j20_5" function="internal">
        <lane id=":j20_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="424.23,13.47 425.39,14.31"/>
    </edge>
    <edge id=":j20_10" function="internal">
        <lane id=":j20_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="428.20,14.26 430.74,15.92 432.28,18.73 432.68,22.60"/>
    </edge>
    <edge id=":j20_11" function="internal">
        <lane id=":j20_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="425.39,14.31 425.76,15.13 425.33,15.91 424.10,16.66"/>
    </edge>
    <edge id=":j20_6" function="internal">
        <lane id=":j20_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="429.49,22.47 429.23,20.01 428.25,18.22 426.54,17.11 424.10,16.66"/>
    </edge>
    <edge id=":j20_7" function="internal">
        <lane id=":j20_7_0" index="0" allow="passenger delivery bicycle scooter" speed="5.55" length="14.19" shape="429.49,22.47 430.18,18.65 431.94,15.96 434.75,14.42 438.62,14.02"/>
    </edge>
    <edge id=":j20_8" function="internal">
        <lane id=":j20_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="429.49,22.47 430.33,21.31 431.15,20.94 431.93,21.37 432.68,22.60"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="430.78,218.43 428.32,218.68 426.53,219.66 425.42,221.37 424.97,223.81"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="430.78,218.43 416.39,217.87"/>
    </edge>
    <edge id=":j21_2" function="internal">
        <lane id=":j21_2_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="430.78,218.43 426.96,217.73 426.81,217.63"/>
    </edge>
    <edge id=":j21_3" function="internal">
        <lane id=":j21_3_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="430.78,218.43 429.62,217.58"/>
    </edge>
    <edge id=":j21_16" function="internal">
        <lane id=":j21_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="426.81,217.63 424.27,215.97 422.73,213.16 422.33,209.29"/>
    </edge>
    <edge id=":j21_17" function="internal">
        <lane id=":j21_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="429.62,217.58 429.25,216.76 429.68,215.98 430.91,215.23"/>
    </edge>
    <edge id=":j21_4" function="internal">
        <lane id=":j21_4_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="425.52,209.42 425.78,211.88 426.76,213.67 428.47,214.78 430.91,215.23"/>
    </edge>
    <edge id=":j21_5" function="internal">
        <lane id=":j21_5_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="425.52,209.42 424.97,223.81"/>
    </edge>
    <edge id=":j21_6" function="internal">
        <lane id=":j21_6_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="425.52,209.42 424.83,213.24 423.07,215.93 420.26,217.47 416.39,217.87"/>
    </edge>
    <edge id=":j21_7" function="internal">
        <lane id=":j21_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="425.52,209.42 424.68,210.59 423.86,210.95 423.08,210.52 422.33,209.29"/>
    </edge>
    <edge id=":j21_8" function="internal">
        <lane id=":j21_8_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="416.52,214.68 418.98,214.42 420.77,213.44 421.88,211.73 422.33,209.29"/>
    </edge>
    <edge id=":j21_9" function="internal">
        <lane id=":j21_9_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="416.52,214.68 430.91,215.23"/>
    </edge>
    <edge id=":j21_10" function="internal">
        <lane id=":j21_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="416.52,214.68 420.34,215.37 420.49,215.47"/>
    </edge>
    <edge id=":j21_11" function="internal">
        <lane id=":j21_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="416.52,214.68 417.68,215.52"/>
    </edge>
    <edge id=":j21_18" function="internal">
        <lane id=":j21_18_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="420.49,215.47 423.03,217.13 424.57,219.94 424.97,223.81"/>
    </edge>
    <edge id=":j21_19" function="internal">
        <lane id=":j21_19_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="417.68,215.52 418.05,216.34 417.62,217.12 416.39,217.87"/>
    </edge>
    <edge id=":j21_12" function="internal">
        <lane id=":j21_12_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="421.78,223.68 421.52,221.22 420.54,219.43 418.83,218.32 416.39,217.87"/>
    </edge>
    <edge id=":j21_13" function="internal">
        <lane id=":j21_13_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="421.78,223.68 422.33,209.29"/>
    </edge>
    <edge id=":j21_14" function="internal">
        <lane id=":j21_14_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="421.78,223.68 422.47,219.86 424.23,217.17 427.04,215.63 430.91,215.23"/>
    </edge>
    <edge id=":j21_15" function="internal">
        <lane id=":j21_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="421.78,223.68 422.62,222.52 423.44,222.15 424.22,222.58 424.97,223.81"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="423.06,419.64 420.60,419.90 418.81,420.88 417.70,422.59 417.25,425.03"/>
    </edge>
    <edge id=":j22_1" function="internal">
        <lane id=":j22_1_0" index="0" allow="bicycle scooter" speed="9.45" length="14.40" shape="423.06,419.64 408.67,419.09"/>
    </edge>
    <edge id=":j22_2" function="internal">
        <lane id=":j22_2_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="423.06,419.64 419.24,418.95 419.09,418.85"/>
    </edge>
    <edge id=":j22_3" function="internal">
        <lane id=":j22_3_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="423.06,419.64 421.90,418.80"/>
    </edge>
    <edge id=":j22_16" function="internal">
        <lane id=":j22_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="419.09,418.85 416.55,417.19 415.01,414.38 414.61,410.51"/>
    </edge>
    <edge id=":j22_17" function="internal">
        <lane id=":j22_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="421.90,418.80 421.53,417.98 421.96,417.20 423.19,416.45"/>
    </edge>
    <edge id=":j22_4" function="internal">
        <lane id=":j22_4_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="417.80,410.64 418.06,413.10 419.04,414.89 420.75,416.00 423.19,416.45"/>
    </edge>
    <edge id=":j22_5" function="internal">
        <lane id=":j22_5_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="417.80,410.64 417.25,425.03"/>
    </edge>
    <edge id=":j22_6" function="internal">
        <lane id=":j22_6_0" index="0" allow="bicycle scooter" speed="6.67" length="14.19" shape="417.80,410.64 417.11,414.46 415.35,417.15 412.54,418.69 408.67,419.09"/>
    </edge>
    <edge id=":j22_7" function="internal">
        <lane id=":j22_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="417.80,410.64 416.96,411.80 416.14,412.17 415.36,411.74 414.61,410.51"/>
    </edge>
    <edge id=":j22_8" function="internal">
        <lane id=":j22_8_0" index="0" allow="bicycle scooter" speed="6.51" length="9.03" shape="408.80,415.90 411.26,415.64 413.05,414.66 414.16,412.95 414.61,410.51"/>
    </edge>
    <edge id=":j22_9" function="internal">
        <lane id=":j22_9_0" index="0" allow="bicycle scooter" speed="9.45" length="14.40" shape="408.80,415.90 423.19,416.45"/>
    </edge>
    <edge id=":j22_10" function="internal">
        <lane id=":j22_10_0" index="0" allow="bicycle scooter" speed="6.67" length="4.07" shape="408.80,415.90 412.62,416.59 412.77,416.69"/>
    </edge>
    <edge id=":j22_11" function="internal">
        <lane id=":j22_11_0" index="0" allow="pedestrian bicycle scooter" speed="3.65" length="1.44" shape="408.80,415.90 409.96,416.74"/>
    </edge>
    <edge id=":j22_18" function="internal">
        <lane id=":j22_18_0" index="0" allow="bicycle scooter" speed="6.67" length="10.13" shape="412.77,416.69 415.31,418.35 416.85,421.16 417.25,425.03"/>
    </edge>
    <edge id=":j22_19" function="internal">
        <lane id=":j22_19_0" index="0" allow="pedestrian bicycle scooter" speed="3.65" length="3.23" shape="409.96,416.74 410.33,417.56 409.90,418.34 408.67,419.09"/>
    </edge>
    <edge id=":j22_12" function="internal">
        <lane id=":j22_12_0" index="0" allow="bicycle scooter" speed="6.51" length="9.03" shape="414.06,424.90 413.80,422.44 412.82,420.65 411.11,419.54 408.67,419.09"/>
    </edge>
    <edge id=":j22_13" function="internal">
        <lane id=":j22_13_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="414.06,424.90 414.61,410.51"/>
    </edge>
    <edge id=":j22_14" function="internal">
        <lane id=":j22_14_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="414.06,424.90 414.75,421.08 416.51,418.39 419.32,416.85 423.19,416.45"/>
    </edge>
    <edge id=":j22_15" function="internal">
        <lane id=":j22_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="414.06,424.90 414.90,423.74 415.72,423.37 416.50,423.80 417.25,425.03"/>
    </edge>
    <edge id=":j23_0" function="internal">
        <lane id=":j23_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="415.35,620.86 412.89,621.12 411.10,622.10 409.99,623.81 409.54,626.25"/>
    </edge>
    <edge id=":j23_1" function="internal">
        <lane id=":j23_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="415.35,620.86 400.96,620.31"/>
    </edge>
    <edge id=":j23_2" function="internal">
        <lane id=":j23_2_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="415.35,620.86 411.53,620.17 411.38,620.07"/>
    </edge>
    <edge id=":j23_3" function="internal">
        <lane id=":j23_3_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="415.35,620.86 414.19,620.02"/>
    </edge>
    <edge id=":j23_16" function="internal">
        <lane id=":j23_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="411.38,620.07 408.84,618.41 407.30,615.60 406.90,611.73"/>
    </edge>
    <edge id=":j23_17" function="internal">
        <lane id=":j23_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="414.19,620.02 413.82,619.20 414.25,618.42 415.48,617.67"/>
    </edge>
    <edge id=":j23_4" function="internal">
        <lane id=":j23_4_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="410.09,611.86 410.35,614.32 411.33,616.11 413.04,617.22 415.48,617.67"/>
    </edge>
    <edge id=":j23_5" function="internal">
        <lane id=":j23_5_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="410.09,611.86 409.54,626.25"/>
    </edge>
    <edge id=":j23_6" function="internal">
        <lane id=":j23_6_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="410.09,611.86 409.40,615.68 407.64,618.37 404.83,619.91 400.96,620.31"/>
    </edge>
    <edge id=":j23_7" function="internal">
        <lane id=":j23_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="410.09,611.86 409.25,613.02 408.43,613.39 407.65,612.96 406.90,611.73"/>
    </edge>
    <edge id=":j23_8" function="internal">
        <lane id=":j23_8_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="401.09,617.12 403.55,616.86 405.34,615.88 406.45,614.17 406.90,611.73"/>
    </edge>
    <edge id=":j23_9" function="internal">
        <lane id=":j23_9_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="401.09,617.12 415.48,617.67"/>
    </edge>
    <edge id=":j23_10" function="internal">
        <lane id=":j23_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="401.09,617.12 404.91,617.81 405.06,617.91"/>
    </edge>
    <edge id=":j23_11" function="internal">
        <lane id=":j23_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="401.09,617.12 402.25,617.96"/>
    </edge>
    <edge id=":j23_18" function="internal">
        <lane id=":j23_18_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="405.06,617.91 407.60,619.57 409.14,622.38 409.54,626.25"/>
    </edge>
    <edge id=":j23_19" function="internal">
        <lane id=":j23_19_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="402.25,617.96 402.62,618.78 402.19,619.56 400.96,620.31"/>
    </edge>
    <edge id=":j23_12" function="internal">
        <lane id=":j23_12_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="406.35,626.12 406.09,623.66 405.11,621.87 403.40,620.76 400.96,620.31"/>
    </edge>
    <edge id=":j23_13" function="internal">
        <lane id=":j23_13_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="406.35,626.12 406.90,611.73"/>
    </edge>
    <edge id=":j23_14" function="internal">
        <lane id=":j23_14_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="406.35,626.12 407.04,622.30 408.80,619.61 411.61,618.07 415.48,617.67"/>
    </edge>
    <edge id=":j23_15" function="internal">
        <lane id=":j23_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="406.35,626.12 407.19,624.96 408.01,624.59 408.79,625.02 409.54,626.25"/>
    </edge>
    <edge id=":j24_0" function="internal">
        <lane id=":j24_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="402.38,813.07 402.64,815.53 403.62,817.32 405.33,818.43 407.77,818.88"/>
    </edge>
    <edge id=":j24_1" function="internal">
        <lane id=":j24_1_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="402.38,813.07 401.54,814.24 400.72,814.60 399.94,814.17 399.19,812.94"/>
    </edge>
    <edge id=":j24_2" function="internal">
        <lane id=":j24_2_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="393.38,818.33 395.84,818.07 397.63,817.09 398.74,815.38 399.19,812.94"/>
    </edge>
    <edge id=":j24_3" function="internal">
        <lane id=":j24_3_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="393.38,818.33 407.77,818.88"/>
    </edge>
    <edge id=":j30_0" function="internal">
        <lane id=":j30_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="638.78,24.90 636.32,25.15 634.53,26.13 633.42,27.84 632.97,30.28"/>
    </edge>
    <edge id=":j30_1" function="internal">
        <lane id=":j30_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.34" length="14.40" shape="638.78,24.90 624.39,24.34"/>
    </edge>
    <edge id=":j30_2" function="internal">
        <lane id=":j30_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.30" shape="638.78,24.90 637.73,24.13"/>
    </edge>
    <edge id=":j30_9" function="internal">
        <lane id=":j30_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.37" shape="637.73,24.13 637.62,24.05 637.25,23.23 637.68,22.45 638.91,21.70"/>
    </edge>
    <edge id=":j30_3" function="internal">
        <lane id=":j30_3_0" index="0" allow="passenger delivery bicycle scooter" speed="8.34" length="14.40" shape="624.52,21.15 638.91,21.70"/>
    </edge>
    <edge id=":j30_4" function="internal">
        <lane id=":j30_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="624.52,21.15 628.34,21.84 631.03,23.60 632.57,26.41 632.97,30.28"/>
    </edge>
    <edge id=":j30_5" function="internal">
        <lane id=":j30_5_0" index="0" allow="passenger delivery bicycle scooter" speed="2.78" length="4.67" shape="624.52,21.15 625.68,21.99 626.05,22.81 625.62,23.59 624.39,24.34"/>
    </edge>
    <edge id=":j30_6" function="internal">
        <lane id=":j30_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="629.78,30.15 629.52,27.69 628.54,25.90 626.83,24.79 624.39,24.34"/>
    </edge>
    <edge id=":j30_7" function="internal">
        <lane id=":j30_7_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="629.78,30.15 630.47,26.33 632.23,23.64 635.04,22.10 638.91,21.70"/>
    </edge>
    <edge id=":j30_8" function="internal">
        <lane id=":j30_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="629.78,30.15 630.62,28.99"/>
    </edge>
    <edge id=":j30_10" function="internal">
        <lane id=":j30_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="630.62,28.99 631.44,28.62 632.22,29.05 632.97,30.28"/>
    </edge>
    <edge id=":j31_0" function="internal">
        <lane id=":j31_0_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="631.06,226.12 616.67,225.56"/>
    </edge>
    <edge id=":j31_1" function="internal">
        <lane id=":j31_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="631.06,226.12 627.24,225.42 627.09,225.32"/>
    </edge>
    <edge id=":j31_2" function="internal">
        <lane id=":j31_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="631.06,226.12 629.89,225.27"/>
    </edge>
    <edge id=":j31_9" function="internal">
        <lane id=":j31_9_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="627.09,225.32 624.55,223.66 623.01,220.85 622.61,216.98"/>
    </edge>
    <edge id=":j31_10" function="internal">
        <lane id=":j31_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="629.89,225.27 629.53,224.45 629.96,223.67 631.19,222.92"/>
    </edge>
    <edge id=":j31_3" function="internal">
        <lane id=":j31_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="625.80,217.11 626.06,219.57 627.04,221.36 628.75,222.47 631.19,222.92"/>
    </edge>
    <edge id=":j31_4" function="internal">
        <lane id=":j31_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="625.80,217.11 625.11,220.93 623.35,223.62 620.54,225.16 616.67,225.56"/>
    </edge>
    <edge id=":j31_5" function="internal">
        <lane id=":j31_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="625.80,217.11 624.96,218.27 624.14,218.64 623.36,218.21 622.61,216.98"/>
    </edge>
    <edge id=":j31_6" function="internal">
        <lane id=":j31_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="616.80,222.36 619.26,222.11 621.05,221.13 622.16,219.42 622.61,216.98"/>
    </edge>
    <edge id=":j31_7" function="internal">
        <lane id=":j31_7_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="616.80,222.36 631.19,222.92"/>
    </edge>
    <edge id=":j31_8" function="internal">
        <lane id=":j31_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="616.80,222.36 617.96,223.21"/>
    </edge>
    <edge id=":j31_11" function="internal">
        <lane id=":j31_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="617.96,223.21 618.33,224.03 617.90,224.81 616.67,225.56"/>
    </edge>
    <edge id=":j32_0" function="internal">
        <lane id=":j32_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="623.33,427.33 620.87,427.58 619.08,428.56 617.97,430.27 617.52,432.71"/>
    </edge>
    <edge id=":j32_1" function="internal">
        <lane id=":j32_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="623.33,427.33 608.94,426.77"/>
    </edge>
    <edge id=":j32_2" function="internal">
        <lane id=":j32_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="623.33,427.33 622.17,426.48"/>
    </edge>
    <edge id=":j32_9" function="internal">
        <lane id=":j32_9_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="622.17,426.48 621.80,425.66 622.23,424.88 623.46,424.13"/>
    </edge>
    <edge id=":j32_3" function="internal">
        <lane id=":j32_3_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="609.07,423.58 623.46,424.13"/>
    </edge>
    <edge id=":j32_4" function="internal">
        <lane id=":j32_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="609.07,423.58 612.89,424.27 613.04,424.37"/>
    </edge>
    <edge id=":j32_5" function="internal">
        <lane id=":j32_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="609.07,423.58 610.23,424.42"/>
    </edge>
    <edge id=":j32_10" function="internal">
        <lane id=":j32_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="613.04,424.37 615.58,426.03 617.12,428.84 617.52,432.71"/>
    </edge>
    <edge id=":j32_11" function="internal">
        <lane id=":j32_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="610.23,424.42 610.60,425.24 610.17,426.02 608.94,426.77"/>
    </edge>
    <edge id=":j32_6" function="internal">
        <lane id=":j32_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="614.33,432.58 614.07,430.12 613.09,428.33 611.38,427.22 608.94,426.77"/>
    </edge>
    <edge id=":j32_7" function="internal">
        <lane id=":j32_7_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="614.33,432.58 615.02,428.76 616.78,426.07 619.59,424.53 623.46,424.13"/>
    </edge>
    <edge id=":j32_8" function="internal">
        <lane id=":j32_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="614.33,432.58 615.17,431.42 615.99,431.05 616.77,431.48 617.52,432.71"/>
    </edge>
    <edge id=":j33_0" function="internal">
        <lane id=":j33_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="615.61,628.55 613.15,628.80 611.36,629.78 610.25,631.49 609.80,633.93"/>
    </edge>
    <edge id=":j33_1" function="internal">
        <lane id=":j33_1_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="615.61,628.55 601.22,627.99"/>
    </edge>
    <edge id=":j33_2" function="internal">
        <lane id=":j33_2_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="615.61,628.55 611.79,627.85 609.10,626.09 607.56,623.28 607.16,619.41"/>
    </edge>
    <edge id=":j33_3" function="internal">
        <lane id=":j33_3_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="615.61,628.55 614.45,627.70 614.08,626.88 614.51,626.10 615.74,625.35"/>
    </edge>
    <edge id=":j33_4" function="internal">
        <lane id=":j33_4_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="610.35,619.54 610.61,622.00 611.59,623.79 613.30,624.90 615.74,625.35"/>
    </edge>
    <edge id=":j33_5" function="internal">
        <lane id=":j33_5_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="610.35,619.54 609.80,633.93"/>
    </edge>
    <edge id=":j33_6" function="internal">
        <lane id=":j33_6_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="610.35,619.54 609.66,623.36 609.56,623.51"/>
    </edge>
    <edge id=":j33_7" function="internal">
        <lane id=":j33_7_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="610.35,619.54 609.51,620.71"/>
    </edge>
    <edge id=":j33_16" function="internal">
        <lane id=":j33_16_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="609.56,623.51 607.90,626.05 605.09,627.59 601.22,627.99"/>
    </edge>
    <edge id=":j33_17" function="internal">
        <lane id=":j33_17_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="609.51,620.71 608.69,621.07 607.91,620.64 607.16,619.41"/>
    </edge>
    <edge id=":j33_8" function="internal">
        <lane id=":j33_8_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="601.35,624.80 603.81,624.54 605.60,623.56 606.71,621.85 607.16,619.41"/>
    </edge>
    <edge id=":j33_9" function="internal">
        <lane id=":j33_9_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="601.35,624.80 615.74,625.35"/>
    </edge>
    <edge id=":j33_10" function="internal">
        <lane id=":j33_10_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="601.35,624.80 605.17,625.49 607.86,627.25 609.40,630.06 609.80,633.93"/>
    </edge>
    <edge id=":j33_11" function="internal">
        <lane id=":j33_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="601.35,624.80 602.51,625.64 602.88,626.46 602.45,627.24 601.22,627.99"/>
    </edge>
    <edge id=":j33_12" function="internal">
        <lane id=":j33_12_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="606.61,633.80 606.35,631.34 605.37,629.55 603.66,628.44 601.22,627.99"/>
    </edge>
    <edge id=":j33_13" function="internal">
        <lane id=":j33_13_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="606.61,633.80 607.16,619.41"/>
    </edge>
    <edge id=":j33_14" function="internal">
        <lane id=":j33_14_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="606.61,633.80 607.30,629.98 607.40,629.83"/>
    </edge>
    <edge id=":j33_15" function="internal">
        <lane id=":j33_15_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="606.61,633.80 607.45,632.64"/>
    </edge>
    <edge id=":j33_18" function="internal">
        <lane id=":j33_18_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="607.40,629.83 609.06,627.29 611.87,625.75 615.74,625.35"/>
    </edge>
    <edge id=":j33_19" function="internal">
        <lane id=":j33_19_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="607.45,632.64 608.27,632.27 609.05,632.70 609.80,633.93"/>
    </edge>
    <edge id=":j34_0" function="internal">
        <lane id=":j34_0_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="602.63,820.75 602.89,823.21 603.87,825.00 605.58,826.11 608.02,826.56"/>
    </edge>
    <edge id=":j34_1" function="internal">
        <lane id=":j34_1_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="602.63,820.75 601.79,821.92 600.97,822.28 600.19,821.85 599.44,820.62"/>
    </edge>
    <edge id=":j34_2" function="internal">
        <lane id=":j34_2_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="593.63,826.01 596.09,825.75 597.88,824.77 598.99,823.06 599.44,820.62"/>
    </edge>
    <edge id=":j34_3" function="internal">
        <lane id=":j34_3_0" index="0" allow="passenger delivery bicycle scooter" speed="8.33" length="14.40" shape="593.63,826.01 608.02,826.56"/>
    </edge>
    <edge id=":j40_0" function="internal">
        <lane id=":j40_0_0" index="0" allow="passenger delivery bicycle scooter" speed="7.10" length="10.97" shape="826.80,28.91 829.75,29.45 831.83,30.81 833.02,32.98 833.33,35.97"/>
    </edge>
    <edge id=":j40_1" function="internal">
        <lane id=":j40_1_0" index="0" allow="passenger delivery bicycle scooter" speed="5.37" length="5.81" shape="830.13,35.84 829.97,34.26 829.34,33.11 828.24,32.39 826.67,32.11"/>
    </edge>
    <edge id=":j41_0" function="internal">
        <lane id=":j41_0_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="826.08,224.80 825.52,239.19"/>
    </edge>
    <edge id=":j41_1" function="internal">
        <lane id=":j41_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="826.08,224.80 825.38,228.62 825.28,228.77"/>
    </edge>
    <edge id=":j41_2" function="internal">
        <lane id=":j41_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="826.08,224.80 825.23,225.97"/>
    </edge>
    <edge id=":j41_9" function="internal">
        <lane id=":j41_9_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="825.28,228.77 823.62,231.31 820.81,232.85 816.94,233.25"/>
    </edge>
    <edge id=":j41_10" function="internal">
        <lane id=":j41_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="825.23,225.97 824.41,226.33 823.63,225.90 822.88,224.67"/>
    </edge>
    <edge id=":j41_3" function="internal">
        <lane id=":j41_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="817.07,230.05 819.53,229.80 821.32,228.82 822.43,227.11 822.88,224.67"/>
    </edge>
    <edge id=":j41_4" function="internal">
        <lane id=":j41_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="817.07,230.05 820.89,230.75 823.58,232.51 825.12,235.32 825.52,239.19"/>
    </edge>
    <edge id=":j41_5" function="internal">
        <lane id=":j41_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="817.07,230.05 818.24,230.90 818.60,231.72 818.17,232.50 816.94,233.25"/>
    </edge>
    <edge id=":j41_6" function="internal">
        <lane id=":j41_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="822.32,239.06 822.07,236.60 821.09,234.81 819.38,233.70 816.94,233.25"/>
    </edge>
    <edge id=":j41_7" function="internal">
        <lane id=":j41_7_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="822.32,239.06 822.88,224.67"/>
    </edge>
    <edge id=":j41_8" function="internal">
        <lane id=":j41_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="822.32,239.06 823.17,237.89"/>
    </edge>
    <edge id=":j41_11" function="internal">
        <lane id=":j41_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="823.17,237.89 823.99,237.53 824.77,237.96 825.52,239.19"/>
    </edge>
    <edge id=":j42_0" function="internal">
        <lane id=":j42_0_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="818.35,426.01 817.79,440.40"/>
    </edge>
    <edge id=":j42_1" function="internal">
        <lane id=":j42_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="818.35,426.01 817.65,429.83 817.55,429.98"/>
    </edge>
    <edge id=":j42_2" function="internal">
        <lane id=":j42_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="818.35,426.01 817.50,427.18"/>
    </edge>
    <edge id=":j42_9" function="internal">
        <lane id=":j42_9_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="817.55,429.98 815.89,432.52 813.08,434.06 809.21,434.46"/>
    </edge>
    <edge id=":j42_10" function="internal">
        <lane id=":j42_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="817.50,427.18 816.68,427.54 815.90,427.11 815.15,425.88"/>
    </edge>
    <edge id=":j42_3" function="internal">
        <lane id=":j42_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="809.34,431.26 811.80,431.01 813.59,430.03 814.70,428.32 815.15,425.88"/>
    </edge>
    <edge id=":j42_4" function="internal">
        <lane id=":j42_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="809.34,431.26 813.16,431.96 815.85,433.72 817.39,436.53 817.79,440.40"/>
    </edge>
    <edge id=":j42_5" function="internal">
        <lane id=":j42_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="809.34,431.26 810.51,432.11 810.87,432.93 810.44,433.71 809.21,434.46"/>
    </edge>
    <edge id=":j42_6" function="internal">
        <lane id=":j42_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="814.59,440.27 814.34,437.81 813.36,436.02 811.65,434.91 809.21,434.46"/>
    </edge>
    <edge id=":j42_7" function="internal">
        <lane id=":j42_7_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="814.59,440.27 815.15,425.88"/>
    </edge>
    <edge id=":j42_8" function="internal">
        <lane id=":j42_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="814.59,440.27 815.44,439.10"/>
    </edge>
    <edge id=":j42_11" function="internal">
        <lane id=":j42_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="815.44,439.10 816.26,438.74 817.04,439.17 817.79,440.40"/>
    </edge>
    <edge id=":j43_0" function="internal">
        <lane id=":j43_0_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="810.62,627.23 810.06,641.62"/>
    </edge>
    <edge id=":j43_1" function="internal">
        <lane id=":j43_1_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="4.07" shape="810.62,627.23 809.92,631.05 809.82,631.20"/>
    </edge>
    <edge id=":j43_2" function="internal">
        <lane id=":j43_2_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="810.62,627.23 809.77,628.40"/>
    </edge>
    <edge id=":j43_9" function="internal">
        <lane id=":j43_9_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="10.13" shape="809.82,631.20 808.16,633.74 805.35,635.28 801.48,635.68"/>
    </edge>
    <edge id=":j43_10" function="internal">
        <lane id=":j43_10_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="809.77,628.40 808.95,628.76 808.17,628.33 807.42,627.10"/>
    </edge>
    <edge id=":j43_3" function="internal">
        <lane id=":j43_3_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="801.61,632.48 804.07,632.23 805.86,631.25 806.97,629.54 807.42,627.10"/>
    </edge>
    <edge id=":j43_4" function="internal">
        <lane id=":j43_4_0" index="0" allow="passenger delivery bicycle scooter" speed="8.00" length="14.19" shape="801.61,632.48 805.43,633.18 808.12,634.94 809.66,637.75 810.06,641.62"/>
    </edge>
    <edge id=":j43_5" function="internal">
        <lane id=":j43_5_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="801.61,632.48 802.78,633.33 803.14,634.15 802.71,634.93 801.48,635.68"/>
    </edge>
    <edge id=":j43_6" function="internal">
        <lane id=":j43_6_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="806.86,641.49 806.61,639.03 805.63,637.24 803.92,636.13 801.48,635.68"/>
    </edge>
    <edge id=":j43_7" function="internal">
        <lane id=":j43_7_0" index="0" allow="passenger delivery bicycle scooter" speed="13.89" length="14.40" shape="806.86,641.49 807.42,627.10"/>
    </edge>
    <edge id=":j43_8" function="internal">
        <lane id=":j43_8_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="1.44" shape="806.86,641.49 807.71,640.32"/>
    </edge>
    <edge id=":j43_11" function="internal">
        <lane id=":j43_11_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="3.23" shape="807.71,640.32 808.53,639.96 809.31,640.39 810.06,641.62"/>
    </edge>
    <edge id=":j44_0" function="internal">
        <lane id=":j44_0_0" index="0" allow="passenger delivery bicycle scooter" speed="3.65" length="4.67" shape="802.89,828.44 802.04,829.61 801.22,829.97 800.44,829.54 799.69,828.31"/>
    </edge>
    <edge id=":j44_1" function="internal">
        <lane id=":j44_1_0" index="0" allow="passenger delivery bicycle scooter" speed="6.51" length="9.03" shape="793.88,833.69 796.34,833.44 798.13,832.46 799.24,830.75 799.69,828.31"/>
    </edge>

    <edge id="-x00" from="j10" to="j00" priority="-1">
        <lane id="-x00_0" index="0" allow="pedestrian" speed="13.89" length="188.04" width="2.00" shape="223.72,11.59 35.83,4.40"/>
        <lane id="-x00_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.04" shape="223.82,8.99 35.93,1.80"/>
    </edge>
    <edge id="-x01" from="j11" to="j01" priority="-1">
        <lane id="-x01_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="216.01,212.80 30.12,205.69"/>
        <lane id="-x01_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="216.11,210.20 30.22,203.09"/>
    </edge>
    <edge id="-x02" from="j12" to="j02" priority="-1">
        <lane id="-x02_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="208.30,414.02 22.42,406.90"/>
        <lane id="-x02_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="208.40,411.42 22.52,404.30"/>
    </edge>
    <edge id="-x03" from="j13" to="j03" priority="-1">
        <lane id="-x03_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="200.60,615.23 14.73,608.12"/>
        <lane id="-x03_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="200.70,612.63 14.83,605.52"/>
    </edge>
    <edge id="-x10" from="j20" to="j10" priority="-1">
        <lane id="-x10_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="424.00,19.26 238.11,12.14"/>
        <lane id="-x10_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="424.10,16.66 238.21,9.54"/>
    </edge>
    <edge id="-x11" from="j21" to="j11" priority="-1">
        <lane id="-x11_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="416.29,220.47 230.40,213.35"/>
        <lane id="-x11_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="416.39,217.87 230.50,210.75"/>
    </edge>
    <edge id="-x12" from="j22" to="j12" priority="-1">
        <lane id="-x12_0" index="0" allow="pedestrian bicycle scooter" speed="5.00" length="186.02" shape="408.67,419.09 222.79,411.97"/>
    </edge>
    <edge id="-x13" from="j23" to="j13" priority="-1">
        <lane id="-x13_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="400.86,622.91 214.99,615.78"/>
        <lane id="-x13_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="400.96,620.31 215.09,613.18"/>
    </edge>
    <edge id="-x20" from="j30" to="j20" priority="-1">
        <lane id="-x20_0" index="0" allow="pedestrian" speed="2.78" length="186.04" width="2.00" shape="624.29,26.94 438.39,19.81"/>
        <lane id="-x20_1" index="1" allow="passenger delivery bicycle scooter" speed="2.78" length="186.04" shape="624.39,24.34 438.49,17.21"/>
    </edge>
    <edge id="-x21" from="j31" to="j21" priority="-1">
        <lane id="-x21_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="616.57,228.16 430.68,221.02"/>
        <lane id="-x21_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="616.67,225.56 430.78,218.43"/>
    </edge>
    <edge id="-x22" from="j32" to="j22" priority="-1">
        <lane id="-x22_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="608.84,429.37 422.96,422.24"/>
        <lane id="-x22_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="608.94,426.77 423.06,419.64"/>
    </edge>
    <edge id="-x23" from="j33" to="j23" priority="-1">
        <lane id="-x23_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="601.12,630.59 415.25,623.46"/>
        <lane id="-x23_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="601.22,627.99 415.35,620.86"/>
    </edge>
    <edge id="-x30" from="j40" to="j30" priority="-1">
        <lane id="-x30_0" index="0" allow="pedestrian" speed="13.89" length="188.03" width="2.00" shape="826.57,34.71 638.68,27.49"/>
        <lane id="-x30_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.03" shape="826.67,32.11 638.78,24.90"/>
    </edge>
    <edge id="-x31" from="j41" to="j31" priority="-1">
        <lane id="-x31_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="816.84,235.85 630.96,228.71"/>
        <lane id="-x31_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="816.94,233.25 631.06,226.12"/>
    </edge>
    <edge id="-x32" from="j42" to="j32" priority="-1">
        <lane id="-x32_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="809.11,437.06 623.23,429.92"/>
        <lane id="-x32_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="809.21,434.46 623.33,427.33"/>
    </edge>
    <edge id="-x33" from="j43" to="j33" priority="-1">
        <lane id="-x33_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="801.38,638.28 615.51,631.14"/>
        <lane id="-x33_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="801.48,635.68 615.61,628.55"/>
    </edge>
    <edge id="-y00" from="j01" to="j00" priority="-1">
        <lane id="-y00_0" index="0" allow="pedestrian" speed="13.89" length="188.97" width="2.00" shape="19.17,193.86 26.39,5.04"/>
        <lane id="-y00_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.97" shape="21.77,193.96 28.99,5.14"/>
    </edge>
    <edge id="-y01" from="j02" to="j01" priority="-1">
        <lane id="-y01_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="11.47,395.07 18.62,208.25"/>
        <lane id="-y01_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="14.07,395.17 21.22,208.35"/>
    </edge>
    <edge id="-y02" from="j03" to="j02" priority="-1">
        <lane id="-y02_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="3.78,596.30 10.92,409.46"/>
        <lane id="-y02_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="6.38,596.39 13.52,409.56"/>
    </edge>
    <edge id="-y03" from="j04" to="j03" priority="-1">
        <lane id="-y03_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="-3.92,797.50 3.23,610.68"/>
        <lane id="-y03_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="-1.32,797.60 5.83,610.78"/>
    </edge>
    <edge id="-y10" from="j11" to="j10" priority="-1">
        <lane id="-y10_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="219.45,201.52 226.61,14.70"/>
        <lane id="-y10_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="222.05,201.62 229.21,14.80"/>
    </edge>
    <edge id="-y11" from="j12" to="j11" priority="-1">
        <lane id="-y11_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="211.74,402.74 218.90,215.91"/>
        <lane id="-y11_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="214.34,402.84 221.50,216.01"/>
    </edge>
    <edge id="-y12" from="j13" to="j12" priority="-1">
        <lane id="-y12_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="204.04,603.95 211.19,417.13"/>
        <lane id="-y12_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="206.64,604.05 213.79,417.23"/>
    </edge>
    <edge id="-y13" from="j14" to="j13" priority="-1">
        <lane id="-y13_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="196.33,805.17 203.49,618.34"/>
        <lane id="-y13_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="198.93,805.27 206.09,618.44"/>
    </edge>
    <edge id="-y20" from="j21" to="j20" priority="-1">
        <lane id="-y20_0" index="0" allow="pedestrian" speed="8.33" length="186.96" width="2.00" shape="419.73,209.19 426.89,22.37"/>
        <lane id="-y20_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.96" shape="422.33,209.29 429.49,22.47"/>
    </edge>
    <edge id="-y21" from="j22" to="j21" priority="-1">
        <lane id="-y21_0" index="0" allow="pedestrian" speed="8.33" length="186.97" width="2.00" shape="412.01,410.41 419.18,223.58"/>
        <lane id="-y21_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.97" shape="414.61,410.51 421.78,223.68"/>
    </edge>
    <edge id="-y22" from="j23" to="j22" priority="-1">
        <lane id="-y22_0" index="0" allow="pedestrian" speed="8.33" length="186.97" width="2.00" shape="404.30,611.63 411.46,424.80"/>
        <lane id="-y22_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.97" shape="406.90,611.73 414.06,424.90"/>
    </edge>
    <edge id="-y23" from="j24" to="j23" priority="-1">
        <lane id="-y23_0" index="0" allow="pedestrian" speed="8.33" length="186.96" width="2.00" shape="396.59,812.84 403.75,626.02"/>
        <lane id="-y23_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.96" shape="399.19,812.94 406.35,626.12"/>
    </edge>
    <edge id="-y30" from="j31" to="j30" priority="-1">
        <lane id="-y30_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="620.01,216.88 627.18,30.05"/>
        <lane id="-y30_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="622.61,216.98 629.78,30.15"/>
    </edge>
    <edge id="-y31" from="j32" to="j31" priority="-1">
        <lane id="-y31_0" index="0" allow="pedestrian" speed="5.00" length="187.96" shape="614.86,418.69 622.07,230.87"/>
    </edge>
    <edge id="-y32" from="j33" to="j32" priority="-1">
        <lane id="-y32_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="604.56,619.31 611.73,432.48"/>
        <lane id="-y32_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="607.16,619.41 614.33,432.58"/>
    </edge>
    <edge id="-y33" from="j34" to="j33" priority="-1">
        <lane id="-y33_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="596.84,820.52 604.01,633.70"/>
        <lane id="-y33_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="599.44,820.62 606.61,633.80"/>
    </edge>
    <edge id="-y40" from="j41" to="j40" priority="-1">
        <lane id="-y40_0" index="0" allow="pedestrian" speed="13.89" length="188.97" width="2.00" shape="820.28,224.57 827.53,35.75"/>
        <lane id="-y40_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.97" shape="822.88,224.67 830.13,35.84"/>
    </edge>
    <edge id="-y41" from="j42" to="j41" priority="-1">
        <lane id="-y41_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="812.55,425.78 819.73,238.96"/>
        <lane id="-y41_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="815.15,425.88 822.32,239.06"/>
    </edge>
    <edge id="-y42" from="j43" to="j42" priority="-1">
        <lane id="-y42_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="804.82,627.00 812.00,440.17"/>
        <lane id="-y42_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="807.42,627.10 814.59,440.27"/>
    </edge>
    <edge id="-y43" from="j44" to="j43" priority="-1">
        <lane id="-y43_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="797.09,828.21 804.27,641.39"/>
        <lane id="-y43_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="799.69,828.31 806.86,641.49"/>
    </edge>
    <edge id="x00" from="j00" to="j10" priority="-1">
        <lane id="x00_0" index="0" allow="pedestrian" speed="13.89" length="188.04" width="2.00" shape="36.15,-4.00 224.05,3.20"/>
        <lane id="x00_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.04" shape="36.05,-1.40 223.95,5.80"/>
    </edge>
    <edge id="x01" from="j01" to="j11" priority="-1">
        <lane id="x01_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="30.45,197.30 216.34,204.41"/>
        <lane id="x01_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="30.35,199.90 216.24,207.01"/>
    </edge>
    <edge id="x02" from="j02" to="j12" priority="-1">
        <lane id="x02_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="22.75,398.51 208.63,405.63"/>
        <lane id="x02_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="22.65,401.11 208.53,408.23"/>
    </edge>
    <edge id="x03" from="j03" to="j13" priority="-1">
        <lane id="x03_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="15.06,599.73 200.93,606.84"/>
        <lane id="x03_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="14.96,602.33 200.83,609.44"/>
    </edge>
    <edge id="x04" from="j04" to="j14" priority="-1">
        <lane id="x04_0" index="0" allow="pedestrian" speed="8.33" length="186.00" width="2.00" shape="7.36,800.94 193.22,808.06"/>
        <lane id="x04_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.00" shape="7.26,803.54 193.12,810.66"/>
    </edge>
    <edge id="x10" from="j10" to="j20" priority="-1">
        <lane id="x10_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="238.44,3.75 424.33,10.87"/>
        <lane id="x10_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="238.34,6.35 424.23,13.47"/>
    </edge>
    <edge id="x11" from="j11" to="j21" priority="-1">
        <lane id="x11_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="230.73,204.96 416.62,212.08"/>
        <lane id="x11_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="230.63,207.56 416.52,214.68"/>
    </edge>
    <edge id="x12" from="j12" to="j22" priority="-1">
        <lane id="x12_0" index="0" allow="pedestrian bicycle scooter" speed="5.00" length="186.02" shape="222.92,408.78 408.80,415.90"/>
    </edge>
    <edge id="x13" from="j13" to="j23" priority="-1">
        <lane id="x13_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="215.32,607.39 401.19,614.52"/>
        <lane id="x13_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="215.22,609.99 401.09,617.12"/>
    </edge>
    <edge id="x14" from="j14" to="j24" priority="-1">
        <lane id="x14_0" index="0" allow="pedestrian" speed="8.33" length="186.01" width="2.00" shape="207.61,808.61 393.48,815.73"/>
        <lane id="x14_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.01" shape="207.51,811.21 393.38,818.33"/>
    </edge>
    <edge id="x20" from="j20" to="j30" priority="-1">
        <lane id="x20_0" index="0" allow="pedestrian" speed="2.78" length="186.04" width="2.00" shape="438.72,11.42 624.62,18.55"/>
        <lane id="x20_1" index="1" allow="passenger delivery bicycle scooter" speed="2.78" length="186.04" shape="438.62,14.02 624.52,21.15"/>
    </edge>
    <edge id="x21" from="j21" to="j31" priority="-1">
        <lane id="x21_0" index="0" allow="pedestrian" speed="13.89" length="186.03" width="2.00" shape="431.01,212.63 616.90,219.77"/>
        <lane id="x21_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.03" shape="430.91,215.23 616.80,222.36"/>
    </edge>
    <edge id="x22" from="j22" to="j32" priority="-1">
        <lane id="x22_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="423.29,413.85 609.17,420.98"/>
        <lane id="x22_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="423.19,416.45 609.07,423.58"/>
    </edge>
    <edge id="x23" from="j23" to="j33" priority="-1">
        <lane id="x23_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="415.58,615.07 601.45,622.20"/>
        <lane id="x23_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="415.48,617.67 601.35,624.80"/>
    </edge>
    <edge id="x24" from="j24" to="j34" priority="-1">
        <lane id="x24_0" index="0" allow="pedestrian" speed="8.33" length="186.00" width="2.00" shape="407.87,816.28 593.73,823.41"/>
        <lane id="x24_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.00" shape="407.77,818.88 593.63,826.01"/>
    </edge>
    <edge id="x30" from="j30" to="j40" priority="-1">
        <lane id="x30_0" index="0" allow="pedestrian" speed="13.89" length="188.03" width="2.00" shape="639.01,19.10 826.89,26.31"/>
        <lane id="x30_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.03" shape="638.91,21.70 826.80,28.91"/>
    </edge>
    <edge id="x31" from="j31" to="j41" priority="-1">
        <lane id="x31_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="631.29,220.32 817.17,227.46"/>
        <lane id="x31_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="631.19,222.92 817.07,230.05"/>
    </edge>
    <edge id="x32" from="j32" to="j42" priority="-1">
        <lane id="x32_0" index="0" allow="pedestrian" speed="13.89" length="186.02" width="2.00" shape="623.56,421.53 809.44,428.67"/>
        <lane id="x32_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.02" shape="623.46,424.13 809.34,431.26"/>
    </edge>
    <edge id="x33" from="j33" to="j43" priority="-1">
        <lane id="x33_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="615.84,622.75 801.71,629.89"/>
        <lane id="x33_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.01" shape="615.74,625.35 801.61,632.48"/>
    </edge>
    <edge id="x34" from="j34" to="j44" priority="-1">
        <lane id="x34_0" index="0" allow="pedestrian" speed="8.33" length="186.00" width="2.00" shape="608.12,823.96 793.98,831.10"/>
        <lane id="x34_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.00" shape="608.02,826.56 793.88,833.69"/>
    </edge>
    <edge id="y00" from="j00" to="j01" priority="-1">
        <lane id="y00_0" index="0" allow="pedestrian" speed="13.89" length="188.97" width="2.00" shape="34.79,5.36 27.56,194.19"/>
        <lane id="y00_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.97" shape="32.19,5.26 24.96,194.09"/>
    </edge>
    <edge id="y01" from="j01" to="j02" priority="-1">
        <lane id="y01_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="27.01,208.58 19.86,395.40"/>
        <lane id="y01_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="24.41,208.48 17.26,395.30"/>
    </edge>
    <edge id="y02" from="j02" to="j03" priority="-1">
        <lane id="y02_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="19.31,409.79 12.17,596.62"/>
        <lane id="y02_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="16.71,409.69 9.57,596.52"/>
    </edge>
    <edge id="y03" from="j03" to="j04" priority="-1">
        <lane id="y03_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="11.62,611.01 4.47,797.83"/>
        <lane id="y03_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="9.02,610.91 1.87,797.73"/>
    </edge>
    <edge id="y10" from="j10" to="j11" priority="-1">
        <lane id="y10_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="235.00,15.03 227.84,201.85"/>
        <lane id="y10_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="232.40,14.93 225.24,201.75"/>
    </edge>
    <edge id="y11" from="j11" to="j12" priority="-1">
        <lane id="y11_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="227.29,216.24 220.13,403.07"/>
        <lane id="y11_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="224.69,216.14 217.53,402.97"/>
    </edge>
    <edge id="y12" from="j12" to="j13" priority="-1">
        <lane id="y12_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="219.58,417.46 212.43,604.28"/>
        <lane id="y12_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="216.98,417.36 209.83,604.18"/>
    </edge>
    <edge id="y13" from="j13" to="j14" priority="-1">
        <lane id="y13_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="211.88,618.67 204.72,805.50"/>
        <lane id="y13_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="209.28,618.57 202.12,805.40"/>
    </edge>
    <edge id="y20" from="j20" to="j21" priority="-1">
        <lane id="y20_0" index="0" allow="pedestrian" speed="8.33" length="186.96" width="2.00" shape="435.28,22.70 428.12,209.52"/>
        <lane id="y20_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.96" shape="432.68,22.60 425.52,209.42"/>
    </edge>
    <edge id="y21" from="j21" to="j22" priority="-1">
        <lane id="y21_0" index="0" allow="pedestrian" speed="8.33" length="186.97" width="2.00" shape="427.57,223.91 420.40,410.74"/>
        <lane id="y21_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.97" shape="424.97,223.81 417.80,410.64"/>
    </edge>
    <edge id="y22" from="j22" to="j23" priority="-1">
        <lane id="y22_0" index="0" allow="pedestrian" speed="8.33" length="186.97" width="2.00" shape="419.85,425.13 412.69,611.96"/>
        <lane id="y22_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.97" shape="417.25,425.03 410.09,611.86"/>
    </edge>
    <edge id="y23" from="j23" to="j24" priority="-1">
        <lane id="y23_0" index="0" allow="pedestrian" speed="8.33" length="186.96" width="2.00" shape="412.14,626.35 404.98,813.17"/>
        <lane id="y23_1" index="1" allow="passenger delivery bicycle scooter" speed="8.33" length="186.96" shape="409.54,626.25 402.38,813.07"/>
    </edge>
    <edge id="y30" from="j30" to="j31" priority="-1">
        <lane id="y30_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="635.57,30.38 628.40,217.21"/>
        <lane id="y30_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="632.97,30.28 625.80,217.11"/>
    </edge>
    <edge id="y31" from="j31" to="j32" priority="-1">
        <lane id="y31_0" index="0" allow="pedestrian" speed="5.00" length="187.96" shape="625.27,231.00 618.06,418.82"/>
    </edge>
    <edge id="y32" from="j32" to="j33" priority="-1">
        <lane id="y32_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="620.12,432.81 612.95,619.64"/>
        <lane id="y32_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="617.52,432.71 610.35,619.54"/>
    </edge>
    <edge id="y33" from="j33" to="j34" priority="-1">
        <lane id="y33_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="612.40,634.03 605.23,820.85"/>
        <lane id="y33_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="609.80,633.93 602.63,820.75"/>
    </edge>
    <edge id="y40" from="j40" to="j41" priority="-1">
        <lane id="y40_0" index="0" allow="pedestrian" speed="13.89" length="188.97" width="2.00" shape="835.93,36.07 828.67,224.90"/>
        <lane id="y40_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="188.97" shape="833.33,35.97 826.08,224.80"/>
    </edge>
    <edge id="y41" from="j41" to="j42" priority="-1">
        <lane id="y41_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="828.12,239.29 820.94,426.11"/>
        <lane id="y41_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="825.52,239.19 818.35,426.01"/>
    </edge>
    <edge id="y42" from="j42" to="j43" priority="-1">
        <lane id="y42_0" index="0" allow="pedestrian" speed="13.89" length="186.97" width="2.00" shape="820.39,440.50 813.21,627.33"/>
        <lane id="y42_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.97" shape="817.79,440.40 810.62,627.23"/>
    </edge>
    <edge id="y43" from="j43" to="j44" priority="-1">
        <lane id="y43_0" index="0" allow="pedestrian" speed="13.89" length="186.96" width="2.00" shape="812.66,641.72 805.48,828.54"/>
        <lane id="y43_1" index="1" allow="passenger delivery bicycle scooter" speed="13.89" length="186.96" shape="810.06,641.62 802.89,828.44"/>
    </edge>

    <junction id="j00" type="priority" x="30.79" y="0.00" incLanes="-x00_0 -x00_1 -y00_0 -y00_1" intLanes=":j00_0_0 :j00_1_0" shape="35.79,5.40 36.19,-5.00 33.00,-4.83 30.37,-4.06 28.29,-2.70 26.77,-0.73 25.81,1.83 25.39,5.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j01" type="priority" x="23.09" y="201.22" incLanes="-x01_0 -x01_1 y00_0 y00_1 -y01_0 -y01_1" intLanes=":j01_0_0 :j01_1_0 :j01_2_0 :j01_3_0 :j01_4_0 :j01_9_0 :j01_6_0 :j01_10_0 :j01_11_0" shape="30.09,206.69 30.48,196.30 29.38,196.03 29.00,195.74 28.74,195.34 28.59,194.84 28.56,194.22 18.17,193.83 17.62,208.22 28.01,208.61 28.28,207.51 28.57,207.13 28.97,206.87 29.47,206.72">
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
    <junction id="j02" type="priority" x="15.39" y="402.43" incLanes="-x02_0 -x02_1 y01_0 y01_1 -y02_0 -y02_1" intLanes=":j02_0_0 :j02_1_0 :j02_2_0 :j02_3_0 :j02_4_0 :j02_9_0 :j02_6_0 :j02_10_0 :j02_11_0" shape="22.39,407.90 22.78,397.51 21.68,397.24 21.30,396.95 21.04,396.55 20.89,396.05 20.86,395.43 10.47,395.04 9.92,409.43 20.31,409.82 20.58,408.72 20.87,408.34 21.27,408.08 21.77,407.93">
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
    <junction id="j03" type="priority" x="7.70" y="603.65" incLanes="-x03_0 -x03_1 y02_0 y02_1 -y03_0 -y03_1" intLanes=":j03_0_0 :j03_1_0 :j03_2_0 :j03_3_0 :j03_4_0 :j03_9_0 :j03_6_0 :j03_10_0 :j03_11_0" shape="14.70,609.12 15.09,598.73 13.99,598.46 13.61,598.17 13.35,597.77 13.20,597.27 13.17,596.65 2.78,596.26 2.23,610.65 12.62,611.04 12.89,609.94 13.18,609.56 13.58,609.30 14.08,609.15">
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
    <junction id="j04" type="priority" x="0.00" y="804.86" incLanes="y03_0 y03_1" intLanes=":j04_0_0 :j04_1_0" shape="7.19,805.14 7.39,799.94 6.29,799.67 5.91,799.38 5.65,798.98 5.50,798.48 5.47,797.86 -4.92,797.47 -4.66,799.68 -3.70,801.52 -2.03,802.98 0.34,804.07 3.42,804.79">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j10" type="priority" x="231.08" y="7.67" incLanes="-x10_0 -x10_1 x00_0 x00_1 -y10_0 -y10_1" intLanes=":j10_0_0 :j10_1_0 :j10_9_0 :j10_3_0 :j10_10_0 :j10_11_0 :j10_6_0 :j10_7_0 :j10_8_0" shape="238.08,13.14 238.47,2.75 224.08,2.20 223.69,12.59 224.79,12.86 225.17,13.15 225.43,13.55 225.58,14.05 225.61,14.67 236.00,15.06 236.27,13.96 236.56,13.58 236.96,13.32 237.46,13.17">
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
    <junction id="j11" type="priority" x="223.37" y="208.88" incLanes="-x11_0 -x11_1 y10_0 y10_1 x01_0 x01_1 -y11_0 -y11_1" intLanes=":j11_0_0 :j11_1_0 :j11_2_0 :j11_3_0 :j11_4_0 :j11_5_0 :j11_16_0 :j11_17_0 :j11_8_0 :j11_9_0 :j11_10_0 :j11_11_0 :j11_12_0 :j11_13_0 :j11_18_0 :j11_19_0" shape="230.37,214.35 230.76,203.96 229.66,203.69 229.28,203.40 229.02,203.00 228.87,202.50 228.84,201.88 218.45,201.49 218.18,202.59 217.89,202.97 217.49,203.23 216.99,203.38 216.37,203.41 215.98,213.80 217.08,214.07 217.46,214.36 217.72,214.76 217.87,215.26 217.90,215.88 228.29,216.27 228.56,215.17 228.85,214.79 229.25,214.53 229.75,214.38">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000001110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="j12" type="priority" x="215.66" y="410.10" incLanes="-x12_0 y11_0 y11_1 x02_0 x02_1 -y12_0 -y12_1" intLanes=":j12_0_0 :j12_1_0 :j12_2_0 :j12_3_0 :j12_4_0 :j12_5_0 :j12_16_0 :j12_17_0 :j12_8_0 :j12_9_0 :j12_10_0 :j12_11_0 :j12_12_0 :j12_13_0 :j12_18_0 :j12_19_0" shape="222.73,413.57 222.98,407.18 221.88,406.69 221.52,406.12 221.27,405.33 221.14,404.33 221.13,403.10 210.74,402.71 210.47,403.81 210.18,404.19 209.78,404.45 209.28,404.60 208.66,404.63 208.27,415.02 209.37,415.29 209.75,415.58 210.01,415.98 210.16,416.48 210.19,417.10 220.58,417.49 220.89,415.28 221.20,414.51 221.61,413.97 222.12,413.66">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000001110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="j13" type="priority" x="207.96" y="611.31" incLanes="-x13_0 -x13_1 y12_0 y12_1 x03_0 x03_1 -y13_0 -y13_1" intLanes=":j13_0_0 :j13_1_0 :j13_2_0 :j13_3_0 :j13_4_0 :j13_5_0 :j13_16_0 :j13_17_0 :j13_8_0 :j13_9_0 :j13_10_0 :j13_11_0 :j13_12_0 :j13_13_0 :j13_18_0 :j13_19_0" shape="214.96,616.78 215.35,606.39 214.25,606.13 213.87,605.83 213.61,605.43 213.46,604.93 213.43,604.31 203.04,603.92 202.77,605.02 202.48,605.40 202.08,605.66 201.58,605.81 200.96,605.84 200.57,616.23 201.67,616.50 202.05,616.79 202.31,617.19 202.46,617.69 202.49,618.31 212.88,618.70 213.15,617.60 213.44,617.22 213.84,616.96 214.34,616.81">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000001110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="j14" type="priority" x="200.25" y="812.53" incLanes="y13_0 y13_1 x04_0 x04_1" intLanes=":j14_0_0 :j14_1_0 :j14_2_0 :j14_3_0" shape="207.44,812.81 207.64,807.61 206.54,807.34 206.16,807.05 205.90,806.65 205.75,806.15 205.72,805.53 195.33,805.14 195.06,806.24 194.77,806.62 194.37,806.88 193.87,807.03 193.25,807.06 193.06,812.25">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="j20" type="priority" x="431.36" y="15.34" incLanes="-x20_0 -x20_1 x10_0 x10_1 -y20_0 -y20_1" intLanes=":j20_0_0 :j20_1_0 :j20_9_0 :j20_3_0 :j20_10_0 :j20_11_0 :j20_6_0 :j20_7_0 :j20_8_0" shape="438.36,20.81 438.75,10.42 424.36,9.87 423.97,20.26 425.07,20.53 425.45,20.82 425.71,21.22 425.86,21.72 425.89,22.34 436.28,22.73 436.55,21.63 436.84,21.25 437.24,20.99 437.74,20.84">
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
    <junction id="j21" type="priority" x="423.65" y="216.55" incLanes="-x21_0 -x21_1 y20_0 y20_1 x11_0 x11_1 -y21_0 -y21_1" intLanes=":j21_0_0 :j21_1_0 :j21_16_0 :j21_17_0 :j21_4_0 :j21_5_0 :j21_6_0 :j21_7_0 :j21_8_0 :j21_9_0 :j21_18_0 :j21_19_0 :j21_12_0 :j21_13_0 :j21_14_0 :j21_15_0" shape="430.65,222.02 431.04,211.63 429.94,211.37 429.56,211.07 429.30,210.67 429.15,210.17 429.12,209.55 418.73,209.16 418.46,210.26 418.17,210.64 417.77,210.90 417.27,211.05 416.65,211.08 416.26,221.47 417.36,221.74 417.74,222.03 418.00,222.43 418.15,222.93 418.18,223.55 428.57,223.94 428.83,222.84 429.13,222.46 429.53,222.20 430.03,222.05">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000011100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="j22" type="priority" x="415.93" y="417.77" incLanes="-x22_0 -x22_1 y21_0 y21_1 x12_0 -y22_0 -y22_1" intLanes=":j22_0_0 :j22_1_0 :j22_16_0 :j22_17_0 :j22_4_0 :j22_5_0 :j22_6_0 :j22_7_0 :j22_8_0 :j22_9_0 :j22_18_0 :j22_19_0 :j22_12_0 :j22_13_0 :j22_14_0 :j22_15_0" shape="422.93,423.24 423.32,412.85 422.22,412.59 421.84,412.29 421.58,411.89 421.43,411.39 421.40,410.77 411.01,410.38 410.70,412.59 410.40,413.35 409.99,413.90 409.47,414.21 408.86,414.30 408.61,420.69 409.71,421.18 410.07,421.75 410.32,422.54 410.45,423.54 410.46,424.77 420.85,425.16 421.12,424.06 421.41,423.68 421.81,423.42 422.31,423.27">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000011100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="j23" type="priority" x="408.22" y="618.99" incLanes="-x23_0 -x23_1 y22_0 y22_1 x13_0 x13_1 -y23_0 -y23_1" intLanes=":j23_0_0 :j23_1_0 :j23_16_0 :j23_17_0 :j23_4_0 :j23_5_0 :j23_6_0 :j23_7_0 :j23_8_0 :j23_9_0 :j23_18_0 :j23_19_0 :j23_12_0 :j23_13_0 :j23_14_0 :j23_15_0" shape="415.22,624.46 415.61,614.07 414.51,613.81 414.13,613.51 413.87,613.11 413.72,612.61 413.69,611.99 403.30,611.60 403.03,612.70 402.74,613.08 402.34,613.34 401.84,613.49 401.22,613.52 400.83,623.91 401.93,624.17 402.31,624.47 402.57,624.87 402.72,625.37 402.75,625.99 413.14,626.38 413.41,625.28 413.70,624.90 414.10,624.64 414.60,624.49">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000011100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="j24" type="right_before_left" x="400.51" y="820.20" incLanes="y23_0 y23_1 x14_0 x14_1" intLanes=":j24_0_0 :j24_1_0 :j24_2_0 :j24_3_0" shape="407.70,820.48 407.90,815.28 406.80,815.02 406.42,814.72 406.16,814.32 406.01,813.82 405.98,813.20 395.59,812.81 395.32,813.91 395.03,814.29 394.63,814.55 394.13,814.70 393.51,814.73 393.32,819.92">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="j30" type="priority" x="631.65" y="23.02" incLanes="-x30_0 -x30_1 x20_0 x20_1 -y30_0 -y30_1" intLanes=":j30_0_0 :j30_1_0 :j30_9_0 :j30_3_0 :j30_4_0 :j30_5_0 :j30_6_0 :j30_7_0 :j30_10_0" shape="638.65,28.49 639.04,18.10 624.65,17.55 624.26,27.94 625.36,28.20 625.74,28.50 626.00,28.90 626.15,29.40 626.18,30.02 636.57,30.41 636.83,29.31 637.13,28.93 637.53,28.67 638.03,28.52">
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
    <junction id="j31" type="priority" x="623.93" y="224.24" incLanes="-x31_0 -x31_1 y30_0 y30_1 x21_0 x21_1 -y31_0" intLanes=":j31_0_0 :j31_9_0 :j31_10_0 :j31_3_0 :j31_4_0 :j31_5_0 :j31_6_0 :j31_7_0 :j31_11_0" shape="630.93,229.71 631.32,219.32 630.22,219.06 629.84,218.76 629.58,218.36 629.43,217.86 629.40,217.24 619.01,216.85 618.75,217.95 618.45,218.33 618.05,218.59 617.55,218.74 616.93,218.77 616.54,229.16 618.75,229.41 619.52,229.65 620.06,229.96 620.38,230.35 620.48,230.81 626.87,231.06 627.35,230.24 627.91,229.97 628.70,229.79 629.70,229.71">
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
    <junction id="j32" type="priority" x="616.20" y="425.45" incLanes="-x32_0 -x32_1 y31_0 x22_0 x22_1 -y32_0 -y32_1" intLanes=":j32_0_0 :j32_1_0 :j32_9_0 :j32_3_0 :j32_10_0 :j32_11_0 :j32_6_0 :j32_7_0 :j32_8_0" shape="623.20,430.92 623.59,420.53 621.38,420.28 620.61,420.04 620.07,419.73 619.75,419.34 619.65,418.88 613.26,418.63 612.78,419.45 612.22,419.72 611.43,419.90 610.43,419.98 609.20,419.98 608.81,430.37 609.91,430.63 610.29,430.93 610.55,431.33 610.70,431.83 610.73,432.45 621.12,432.84 621.38,431.74 621.68,431.36 622.08,431.10 622.58,430.95">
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
    <junction id="j33" type="priority" x="608.48" y="626.67" incLanes="-x33_0 -x33_1 y32_0 y32_1 x23_0 x23_1 -y33_0 -y33_1" intLanes=":j33_0_0 :j33_1_0 :j33_2_0 :j33_3_0 :j33_4_0 :j33_5_0 :j33_16_0 :j33_17_0 :j33_8_0 :j33_9_0 :j33_10_0 :j33_11_0 :j33_12_0 :j33_13_0 :j33_18_0 :j33_19_0" shape="615.48,632.14 615.87,621.75 614.77,621.49 614.39,621.19 614.13,620.79 613.98,620.29 613.95,619.67 603.56,619.28 603.30,620.38 603.00,620.76 602.60,621.02 602.10,621.17 601.48,621.20 601.09,631.59 602.19,631.85 602.57,632.15 602.83,632.55 602.98,633.05 603.01,633.67 613.40,634.06 613.66,632.96 613.96,632.58 614.36,632.32 614.86,632.17">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000001110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="j34" type="priority" x="600.76" y="827.88" incLanes="y33_0 y33_1 x24_0 x24_1" intLanes=":j34_0_0 :j34_1_0 :j34_2_0 :j34_3_0" shape="607.95,828.16 608.15,822.96 607.05,822.70 606.67,822.40 606.41,822.00 606.26,821.50 606.23,820.88 595.84,820.49 595.58,821.59 595.28,821.97 594.88,822.23 594.38,822.38 593.76,822.41 593.57,827.60">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="j40" type="priority" x="831.93" y="30.71" incLanes="x30_0 x30_1 -y40_0 -y40_1" intLanes=":j40_0_0 :j40_1_0" shape="826.93,25.31 826.53,35.71 836.93,36.11 836.76,32.92 835.99,30.29 834.63,28.21 832.66,26.69 830.10,25.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j41" type="priority" x="824.20" y="231.93" incLanes="y40_0 y40_1 x31_0 x31_1 -y41_0 -y41_1" intLanes=":j41_0_0 :j41_9_0 :j41_10_0 :j41_3_0 :j41_4_0 :j41_5_0 :j41_6_0 :j41_7_0 :j41_11_0" shape="829.67,224.94 819.28,224.54 819.02,225.64 818.72,226.02 818.32,226.28 817.82,226.43 817.20,226.46 816.81,236.85 817.91,237.11 818.29,237.41 818.55,237.81 818.70,238.31 818.73,238.93 829.12,239.32">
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
    <junction id="j42" type="priority" x="816.47" y="433.14" incLanes="y41_0 y41_1 x32_0 x32_1 -y42_0 -y42_1" intLanes=":j42_0_0 :j42_9_0 :j42_10_0 :j42_3_0 :j42_4_0 :j42_5_0 :j42_6_0 :j42_7_0 :j42_11_0" shape="821.94,426.15 811.55,425.75 811.29,426.85 810.99,427.23 810.59,427.49 810.09,427.64 809.47,427.67 809.08,438.06 810.18,438.32 810.56,438.62 810.82,439.02 810.97,439.52 811.00,440.14 821.39,440.53">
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
    <junction id="j43" type="priority" x="808.74" y="634.36" incLanes="y42_0 y42_1 x33_0 x33_1 -y43_0 -y43_1" intLanes=":j43_0_0 :j43_9_0 :j43_10_0 :j43_3_0 :j43_4_0 :j43_5_0 :j43_6_0 :j43_7_0 :j43_11_0" shape="814.21,627.37 803.82,626.97 803.56,628.07 803.26,628.45 802.86,628.71 802.36,628.86 801.74,628.89 801.35,639.28 802.45,639.54 802.83,639.84 803.09,640.24 803.24,640.74 803.27,641.36 813.66,641.75">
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
    <junction id="j44" type="priority" x="801.01" y="835.57" incLanes="y43_0 y43_1 x34_0 x34_1" intLanes=":j44_0_0 :j44_1_0" shape="806.48,828.58 796.09,828.18 795.83,829.28 795.53,829.66 795.13,829.92 794.63,830.07 794.01,830.10 793.82,835.29 797.61,835.24 800.73,834.76 803.18,833.85 804.95,832.52 806.05,830.76">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>

    <junction id=":j01_9_0" type="internal" x="24.12" y="195.25" incLanes=":j01_5_0 -x01_1 -y01_1" intLanes=":j01_1_0 :j01_6_0"/>
    <junction id=":j01_10_0" type="internal" x="22.01" y="204.38" incLanes=":j01_7_0 y00_1" intLanes=":j01_1_0 :j01_2_0 :j01_3_0 :j01_4_0"/>
    <junction id=":j01_11_0" type="internal" x="22.06" y="207.18" incLanes=":j01_8_0 -x01_1 y00_1" intLanes=":j01_0_0 :j01_4_0"/>
    <junction id=":j02_9_0" type="internal" x="16.42" y="396.47" incLanes=":j02_5_0 -x02_1 -y02_1" intLanes=":j02_1_0 :j02_6_0"/>
    <junction id=":j02_10_0" type="internal" x="14.31" y="405.59" incLanes=":j02_7_0 y01_1" intLanes=":j02_1_0 :j02_2_0 :j02_3_0 :j02_4_0"/>
    <junction id=":j02_11_0" type="internal" x="14.36" y="408.40" incLanes=":j02_8_0 -x02_1 y01_1" intLanes=":j02_0_0 :j02_4_0"/>
    <junction id=":j03_9_0" type="internal" x="8.73" y="597.69" incLanes=":j03_5_0 -x03_1 -y03_1" intLanes=":j03_1_0 :j03_6_0"/>
    <junction id=":j03_10_0" type="internal" x="6.62" y="606.81" incLanes=":j03_7_0 y02_1" intLanes=":j03_1_0 :j03_2_0 :j03_3_0 :j03_4_0"/>
    <junction id=":j03_11_0" type="internal" x="6.67" y="609.61" incLanes=":j03_8_0 -x03_1 y02_1" intLanes=":j03_0_0 :j03_4_0"/>
    <junction id=":j10_9_0" type="internal" x="237.04" y="8.70" incLanes=":j10_2_0 -y10_1 x00_1" intLanes=":j10_3_0 :j10_7_0"/>
    <junction id=":j10_10_0" type="internal" x="227.92" y="6.59" incLanes=":j10_4_0 -x10_1" intLanes=":j10_0_0 :j10_1_0 :j10_7_0 :j10_8_0"/>
    <junction id=":j10_11_0" type="internal" x="225.11" y="6.64" incLanes=":j10_5_0 -x10_1 -y10_1" intLanes=":j10_1_0 :j10_6_0"/>
    <junction id=":j11_16_0" type="internal" x="224.45" y="205.72" incLanes=":j11_6_0 -y11_1" intLanes=":j11_1_0 :j11_2_0 :j11_9_0 :j11_10_0 :j11_11_0 :j11_12_0 :j11_13_0"/>
    <junction id=":j11_17_0" type="internal" x="224.40" y="202.91" incLanes=":j11_7_0 -x11_1 -y11_1 x01_1" intLanes=":j11_2_0 :j11_8_0 :j11_13_0"/>
    <junction id=":j11_18_0" type="internal" x="222.29" y="212.04" incLanes=":j11_14_0 y10_1" intLanes=":j11_1_0 :j11_2_0 :j11_3_0 :j11_4_0 :j11_5_0 :j11_9_0 :j11_10_0"/>
    <junction id=":j11_19_0" type="internal" x="222.34" y="214.85" incLanes=":j11_15_0 -x11_1 x01_1 y10_1" intLanes=":j11_0_0 :j11_5_0 :j11_10_0"/>
    <junction id=":j12_16_0" type="internal" x="216.74" y="406.94" incLanes=":j12_6_0 -y12_1" intLanes=":j12_1_0 :j12_2_0 :j12_9_0 :j12_10_0 :j12_11_0 :j12_12_0 :j12_13_0"/>
    <junction id=":j12_17_0" type="internal" x="216.69" y="404.14" incLanes=":j12_7_0 -x12_0 -y12_1 x02_1" intLanes=":j12_2_0 :j12_8_0 :j12_13_0"/>
    <junction id=":j12_18_0" type="internal" x="214.58" y="413.26" incLanes=":j12_14_0 y11_1" intLanes=":j12_1_0 :j12_2_0 :j12_3_0 :j12_4_0 :j12_5_0 :j12_9_0 :j12_10_0"/>
    <junction id=":j12_19_0" type="internal" x="214.63" y="416.06" incLanes=":j12_15_0 -x12_0 x02_1 y11_1" intLanes=":j12_0_0 :j12_5_0 :j12_10_0"/>
    <junction id=":j13_16_0" type="internal" x="209.04" y="608.15" incLanes=":j13_6_0 -y13_1" intLanes=":j13_1_0 :j13_2_0 :j13_9_0 :j13_10_0 :j13_11_0 :j13_12_0 :j13_13_0"/>
    <junction id=":j13_17_0" type="internal" x="208.99" y="605.35" incLanes=":j13_7_0 -x13_1 -y13_1 x03_1" intLanes=":j13_2_0 :j13_8_0 :j13_13_0"/>
    <junction id=":j13_18_0" type="internal" x="206.88" y="614.47" incLanes=":j13_14_0 y12_1" intLanes=":j13_1_0 :j13_2_0 :j13_3_0 :j13_4_0 :j13_5_0 :j13_9_0 :j13_10_0"/>
    <junction id=":j13_19_0" type="internal" x="206.93" y="617.28" incLanes=":j13_15_0 -x13_1 x03_1 y12_1" intLanes=":j13_0_0 :j13_5_0 :j13_10_0"/>
    <junction id=":j20_9_0" type="internal" x="437.33" y="16.37" incLanes=":j20_2_0 -y20_1 x10_1" intLanes=":j20_3_0 :j20_7_0"/>
    <junction id=":j20_10_0" type="internal" x="428.20" y="14.26" incLanes=":j20_4_0 -x20_1" intLanes=":j20_0_0 :j20_1_0 :j20_7_0 :j20_8_0"/>
    <junction id=":j20_11_0" type="internal" x="425.39" y="14.31" incLanes=":j20_5_0 -x20_1 -y20_1" intLanes=":j20_1_0 :j20_6_0"/>
    <junction id=":j21_16_0" type="internal" x="426.81" y="217.63" incLanes=":j21_2_0 x11_1" intLanes=":j21_5_0 :j21_6_0 :j21_7_0 :j21_8_0 :j21_9_0 :j21_13_0 :j21_14_0"/>
    <junction id=":j21_17_0" type="internal" x="429.62" y="217.58" incLanes=":j21_3_0 -y21_1 x11_1 y20_1" intLanes=":j21_4_0 :j21_9_0 :j21_14_0"/>
    <junction id=":j21_18_0" type="internal" x="420.49" y="215.47" incLanes=":j21_10_0 -x21_1" intLanes=":j21_0_0 :j21_1_0 :j21_5_0 :j21_6_0 :j21_13_0 :j21_14_0 :j21_15_0"/>
    <junction id=":j21_19_0" type="internal" x="417.68" y="215.52" incLanes=":j21_11_0 -x21_1 -y21_1 y20_1" intLanes=":j21_1_0 :j21_6_0 :j21_12_0"/>
    <junction id=":j22_16_0" type="internal" x="419.09" y="418.85" incLanes=":j22_2_0 x12_0" intLanes=":j22_5_0 :j22_6_0 :j22_7_0 :j22_8_0 :j22_9_0 :j22_13_0 :j22_14_0"/>
    <junction id=":j22_17_0" type="internal" x="421.90" y="418.80" incLanes=":j22_3_0 -y22_1 x12_0 y21_1" intLanes=":j22_4_0 :j22_9_0 :j22_14_0"/>
    <junction id=":j22_18_0" type="internal" x="412.77" y="416.69" incLanes=":j22_10_0 -x22_1" intLanes=":j22_0_0 :j22_1_0 :j22_5_0 :j22_6_0 :j22_13_0 :j22_14_0 :j22_15_0"/>
    <junction id=":j22_19_0" type="internal" x="409.96" y="416.74" incLanes=":j22_11_0 -x22_1 -y22_1 y21_1" intLanes=":j22_1_0 :j22_6_0 :j22_12_0"/>
    <junction id=":j23_16_0" type="internal" x="411.38" y="620.07" incLanes=":j23_2_0 x13_1" intLanes=":j23_5_0 :j23_6_0 :j23_7_0 :j23_8_0 :j23_9_0 :j23_13_0 :j23_14_0"/>
    <junction id=":j23_17_0" type="internal" x="414.19" y="620.02" incLanes=":j23_3_0 -y23_1 x13_1 y22_1" intLanes=":j23_4_0 :j23_9_0 :j23_14_0"/>
    <junction id=":j23_18_0" type="internal" x="405.06" y="617.91" incLanes=":j23_10_0 -x23_1" intLanes=":j23_0_0 :j23_1_0 :j23_5_0 :j23_6_0 :j23_13_0 :j23_14_0 :j23_15_0"/>
    <junction id=":j23_19_0" type="internal" x="402.25" y="617.96" incLanes=":j23_11_0 -x23_1 -y23_1 y22_1" intLanes=":j23_1_0 :j23_6_0 :j23_12_0"/>
    <junction id=":j30_9_0" type="internal" x="637.73" y="24.13" incLanes=":j30_2_0 -y30_1 x20_1" intLanes=":j30_3_0 :j30_7_0"/>
    <junction id=":j30_10_0" type="internal" x="630.62" y="28.99" incLanes=":j30_8_0 -x30_1 x20_1" intLanes=":j30_0_0 :j30_4_0"/>
    <junction id=":j31_9_0" type="internal" x="627.09" y="225.32" incLanes=":j31_1_0 x21_1" intLanes=":j31_4_0 :j31_5_0 :j31_6_0 :j31_7_0"/>
    <junction id=":j31_10_0" type="internal" x="629.89" y="225.27" incLanes=":j31_2_0 x21_1 y30_1" intLanes=":j31_3_0 :j31_7_0"/>
    <junction id=":j31_11_0" type="internal" x="617.96" y="223.21" incLanes=":j31_8_0 -x31_1 y30_1" intLanes=":j31_0_0 :j31_4_0"/>
    <junction id=":j32_9_0" type="internal" x="622.17" y="426.48" incLanes=":j32_2_0 -y32_1 x22_1" intLanes=":j32_3_0 :j32_7_0"/>
    <junction id=":j32_10_0" type="internal" x="613.04" y="424.37" incLanes=":j32_4_0 -x32_1" intLanes=":j32_0_0 :j32_1_0 :j32_7_0 :j32_8_0"/>
    <junction id=":j32_11_0" type="internal" x="610.23" y="424.42" incLanes=":j32_5_0 -x32_1 -y32_1" intLanes=":j32_1_0 :j32_6_0"/>
    <junction id=":j33_16_0" type="internal" x="609.56" y="623.51" incLanes=":j33_6_0 -y33_1" intLanes=":j33_1_0 :j33_2_0 :j33_9_0 :j33_10_0 :j33_11_0 :j33_12_0 :j33_13_0"/>
    <junction id=":j33_17_0" type="internal" x="609.51" y="620.71" incLanes=":j33_7_0 -x33_1 -y33_1 x23_1" intLanes=":j33_2_0 :j33_8_0 :j33_13_0"/>
    <junction id=":j33_18_0" type="internal" x="607.40" y="629.83" incLanes=":j33_14_0 y32_1" intLanes=":j33_1_0 :j33_2_0 :j33_3_0 :j33_4_0 :j33_5_0 :j33_9_0 :j33_10_0"/>
    <junction id=":j33_19_0" type="internal" x="607.45" y="632.64" incLanes=":j33_15_0 -x33_1 x23_1 y32_1" intLanes=":j33_0_0 :j33_5_0 :j33_10_0"/>
    <junction id=":j41_9_0" type="internal" x="825.28" y="228.77" incLanes=":j41_1_0 -y41_1" intLanes=":j41_4_0 :j41_5_0 :j41_6_0 :j41_7_0"/>
    <junction id=":j41_10_0" type="internal" x="825.23" y="225.97" incLanes=":j41_2_0 -y41_1 x31_1" intLanes=":j41_3_0 :j41_7_0"/>
    <junction id=":j41_11_0" type="internal" x="823.17" y="237.89" incLanes=":j41_8_0 x31_1 y40_1" intLanes=":j41_0_0 :j41_4_0"/>
    <junction id=":j42_9_0" type="internal" x="817.55" y="429.98" incLanes=":j42_1_0 -y42_1" intLanes=":j42_4_0 :j42_5_0 :j42_6_0 :j42_7_0"/>
    <junction id=":j42_10_0" type="internal" x="817.50" y="427.18" incLanes=":j42_2_0 -y42_1 x32_1" intLanes=":j42_3_0 :j42_7_0"/>
    <junction id=":j42_11_0" type="internal" x="815.44" y="439.10" incLanes=":j42_8_0 x32_1 y41_1" intLanes=":j42_0_0 :j42_4_0"/>
    <junction id=":j43_9_0" type="internal" x="809.82" y="631.20" incLanes=":j43_1_0 -y43_1" intLanes=":j43_4_0 :j43_5_0 :j43_6_0 :j43_7_0"/>
    <junction id=":j43_10_0" type="internal" x="809.77" y="628.40" incLanes=":j43_2_0 -y43_1 x33_1" intLanes=":j43_3_0 :j43_7_0"/>
    <junction id=":j43_11_0" type="internal" x="807.71" y="640.32" incLanes=":j43_8_0 x33_1 y42_1" intLanes=":j43_0_0 :j43_4_0"/>

    <connection from="-x00" to="y00" fromLane="1" toLane="1" via=":j00_0_0" dir="r" state="M"/>
    <connection from="-x01" to="y01" fromLane="1" toLane="1" via=":j01_0_0" dir="r" state="m"/>
    <connection from="-x01" to="-y00" fromLane="1" toLane="1" via=":j01_1_0" dir="l" state="m"/>
    <connection from="-x01" to="x01" fromLane="1" toLane="1" via=":j01_2_0" dir="t" state="m"/>
    <connection from="-x02" to="y02" fromLane="1" toLane="1" via=":j02_0_0" dir="r" state="m"/>
    <connection from="-x02" to="-y01" fromLane="1" toLane="1" via=":j02_1_0" dir="l" state="m"/>
    <connection from="-x02" to="x02" fromLane="1" toLane="1" via=":j02_2_0" dir="t" state="m"/>
    <connection from="-x03" to="y03" fromLane="1" toLane="1" via=":j03_0_0" dir="r" state="m"/>
    <connection from="-x03" to="-y02" fromLane="1" toLane="1" via=":j03_1_0" dir="l" state="m"/>
    <connection from="-x03" to="x03" fromLane="1" toLane="1" via=":j03_2_0" dir="t" state="m"/>
    <connection from="-x10" to="y10" fromLane="1" toLane="1" via=":j10_0_0" dir="r" state="M"/>
    <connection from="-x10" to="-x00" fromLane="1" toLane="1" via=":j10_1_0" dir="s" state="M"/>
    <connection from="-x10" to="x10" fromLane="1" toLane="1" via=":j10_2_0" dir="t" state="m"/>
    <connection from="-x11" to="y11" fromLane="1" toLane="1" via=":j11_0_0" dir="r" state="m"/>
    <connection from="-x11" to="-x01" fromLane="1" toLane="1" via=":j11_1_0" dir="s" state="m"/>
    <connection from="-x11" to="-y10" fromLane="1" toLane="1" via=":j11_2_0" dir="l" state="m"/>
    <connection from="-x11" to="x11" fromLane="1" toLane="1" via=":j11_3_0" dir="t" state="m"/>
    <connection from="-x12" to="y12" fromLane="0" toLane="1" via=":j12_0_0" dir="r" state="m"/>
    <connection from="-x12" to="-x02" fromLane="0" toLane="1" via=":j12_1_0" dir="s" state="m"/>
    <connection from="-x12" to="-y11" fromLane="0" toLane="1" via=":j12_2_0" dir="l" state="m"/>
    <connection from="-x12" to="x12" fromLane="0" toLane="0" via=":j12_3_0" dir="t" state="m"/>
    <connection from="-x13" to="y13" fromLane="1" toLane="1" via=":j13_0_0" dir="r" state="m"/>
    <connection from="-x13" to="-x03" fromLane="1" toLane="1" via=":j13_1_0" dir="s" state="m"/>
    <connection from="-x13" to="-y12" fromLane="1" toLane="1" via=":j13_2_0" dir="l" state="m"/>
    <connection from="-x13" to="x13" fromLane="1" toLane="1" via=":j13_3_0" dir="t" state="m"/>
    <connection from="-x20" to="y20" fromLane="1" toLane="1" via=":j20_0_0" dir="r" state="M"/>
    <connection from="-x20" to="-x10" fromLane="1" toLane="1" via=":j20_1_0" dir="s" state="M"/>
    <connection from="-x20" to="x20" fromLane="1" toLane="1" via=":j20_2_0" dir="t" state="m"/>
    <connection from="-x21" to="y21" fromLane="1" toLane="1" via=":j21_0_0" dir="r" state="M"/>
    <connection from="-x21" to="-x11" fromLane="1" toLane="1" via=":j21_1_0" dir="s" state="M"/>
    <connection from="-x21" to="-y20" fromLane="1" toLane="1" via=":j21_2_0" dir="l" state="m"/>
    <connection from="-x21" to="x21" fromLane="1" toLane="1" via=":j21_3_0" dir="t" state="m"/>
    <connection from="-x22" to="y22" fromLane="1" toLane="1" via=":j22_0_0" dir="r" state="M"/>
    <connection from="-x22" to="-x12" fromLane="1" toLane="0" via=":j22_1_0" dir="s" state="M"/>
    <connection from="-x22" to="-y21" fromLane="1" toLane="1" via=":j22_2_0" dir="l" state="m"/>
    <connection from="-x22" to="x22" fromLane="1" toLane="1" via=":j22_3_0" dir="t" state="m"/>
    <connection from="-x23" to="y23" fromLane="1" toLane="1" via=":j23_0_0" dir="r" state="M"/>
    <connection from="-x23" to="-x13" fromLane="1" toLane="1" via=":j23_1_0" dir="s" state="M"/>
    <connection from="-x23" to="-y22" fromLane="1" toLane="1" via=":j23_2_0" dir="l" state="m"/>
    <connection from="-x23" to="x23" fromLane="1" toLane="1" via=":j23_3_0" dir="t" state="m"/>
    <connection from="-x30" to="y30" fromLane="1" toLane="1" via=":j30_0_0" dir="r" state="M"/>
    <connection from="-x30" to="-x20" fromLane="1" toLane="1" via=":j30_1_0" dir="s" state="m"/>
    <connection from="-x30" to="x30" fromLane="1" toLane="1" via=":j30_2_0" dir="t" state="m"/>
    <connection from="-x31" to="-x21" fromLane="1" toLane="1" via=":j31_0_0" dir="s" state="M"/>
    <connection from="-x31" to="-y30" fromLane="1" toLane="1" via=":j31_1_0" dir="l" state="m"/>
    <connection from="-x31" to="x31" fromLane="1" toLane="1" via=":j31_2_0" dir="t" state="m"/>
    <connection from="-x32" to="y32" fromLane="1" toLane="1" via=":j32_0_0" dir="r" state="M"/>
    <connection from="-x32" to="-x22" fromLane="1" toLane="1" via=":j32_1_0" dir="s" state="M"/>
    <connection from="-x32" to="x32" fromLane="1" toLane="1" via=":j32_2_0" dir="t" state="m"/>
    <connection from="-x33" to="y33" fromLane="1" toLane="1" via=":j33_0_0" dir="r" state="m"/>
    <connection from="-x33" to="-x23" fromLane="1" toLane="1" via=":j33_1_0" dir="s" state="m"/>
    <connection from="-x33" to="-y32" fromLane="1" toLane="1" via=":j33_2_0" dir="l" state="m"/>
    <connection from="-x33" to="x33" fromLane="1" toLane="1" via=":j33_3_0" dir="t" state="m"/>
    <connection from="-y00" to="x00" fromLane="1" toLane="1" via=":j00_1_0" dir="l" state="M"/>
    <connection from="-y01" to="-y00" fromLane="1" toLane="1" via=":j01_6_0" dir="s" state="M"/>
    <connection from="-y01" to="x01" fromLane="1" toLane="1" via=":j01_7_0" dir="l" state="m"/>
    <connection from="-y01" to="y01" fromLane="1" toLane="1" via=":j01_8_0" dir="t" state="m"/>
    <connection from="-y02" to="-y01" fromLane="1" toLane="1" via=":j02_6_0" dir="s" state="M"/>
    <connection from="-y02" to="x02" fromLane="1" toLane="1" via=":j02_7_0" dir="l" state="m"/>
    <connection from="-y02" to="y02" fromLane="1" toLane="1" via=":j02_8_0" dir="t" state="m"/>
    <connection from="-y03" to="-y02" fromLane="1" toLane="1" via=":j03_6_0" dir="s" state="M"/>
    <connection from="-y03" to="x03" fromLane="1" toLane="1" via=":j03_7_0" dir="l" state="m"/>
    <connection from="-y03" to="y03" fromLane="1" toLane="1" via=":j03_8_0" dir="t" state="m"/>
    <connection from="-y10" to="-x00" fromLane="1" toLane="1" via=":j10_6_0" dir="r" state="m"/>
    <connection from="-y10" to="x10" fromLane="1" toLane="1" via=":j10_7_0" dir="l" state="m"/>
    <connection from="-y10" to="y10" fromLane="1" toLane="1" via=":j10_8_0" dir="t" state="m"/>
    <connection from="-y11" to="-x01" fromLane="1" toLane="1" via=":j11_12_0" dir="r" state="M"/>
    <connection from="-y11" to="-y10" fromLane="1" toLane="1" via=":j11_13_0" dir="s" state="M"/>
    <connection from="-y11" to="x11" fromLane="1" toLane="1" via=":j11_14_0" dir="l" state="m"/>
    <connection from="-y11" to="y11" fromLane="1" toLane="1" via=":j11_15_0" dir="t" state="m"/>
    <connection from="-y12" to="-x02" fromLane="1" toLane="1" via=":j12_12_0" dir="r" state="M"/>
    <connection from="-y12" to="-y11" fromLane="1" toLane="1" via=":j12_13_0" dir="s" state="M"/>
    <connection from="-y12" to="x12" fromLane="1" toLane="0" via=":j12_14_0" dir="l" state="m"/>
    <connection from="-y12" to="y12" fromLane="1" toLane="1" via=":j12_15_0" dir="t" state="m"/>
    <connection from="-y13" to="-x03" fromLane="1" toLane="1" via=":j13_12_0" dir="r" state="M"/>
    <connection from="-y13" to="-y12" fromLane="1" toLane="1" via=":j13_13_0" dir="s" state="M"/>
    <connection from="-y13" to="x13" fromLane="1" toLane="1" via=":j13_14_0" dir="l" state="m"/>
    <connection from="-y13" to="y13" fromLane="1" toLane="1" via=":j13_15_0" dir="t" state="m"/>
    <connection from="-y20" to="-x10" fromLane="1" toLane="1" via=":j20_6_0" dir="r" state="m"/>
    <connection from="-y20" to="x20" fromLane="1" toLane="1" via=":j20_7_0" dir="l" state="m"/>
    <connection from="-y20" to="y20" fromLane="1" toLane="1" via=":j20_8_0" dir="t" state="m"/>
    <connection from="-y21" to="-x11" fromLane="1" toLane="1" via=":j21_12_0" dir="r" state="m"/>
    <connection from="-y21" to="-y20" fromLane="1" toLane="1" via=":j21_13_0" dir="s" state="m"/>
    <connection from="-y21" to="x21" fromLane="1" toLane="1" via=":j21_14_0" dir="l" state="m"/>
    <connection from="-y21" to="y21" fromLane="1" toLane="1" via=":j21_15_0" dir="t" state="m"/>
    <connection from="-y22" to="-x12" fromLane="1" toLane="0" via=":j22_12_0" dir="r" state="m"/>
    <connection from="-y22" to="-y21" fromLane="1" toLane="1" via=":j22_13_0" dir="s" state="m"/>
    <connection from="-y22" to="x22" fromLane="1" toLane="1" via=":j22_14_0" dir="l" state="m"/>
    <connection from="-y22" to="y22" fromLane="1" toLane="1" via=":j22_15_0" dir="t" state="m"/>
    <connection from="-y23" to="-x13" fromLane="1" toLane="1" via=":j23_12_0" dir="r" state="m"/>
    <connection from="-y23" to="-y22" fromLane="1" toLane="1" via=":j23_13_0" dir="s" state="m"/>
    <connection from="-y23" to="x23" fromLane="1" toLane="1" via=":j23_14_0" dir="l" state="m"/>
    <connection from="-y23" to="y23" fromLane="1" toLane="1" via=":j23_15_0" dir="t" state="m"/>
    <connection from="-y30" to="-x20" fromLane="1" toLane="1" via=":j30_6_0" dir="r" state="M"/>
    <connection from="-y30" to="x30" fromLane="1" toLane="1" via=":j30_7_0" dir="l" state="M"/>
    <connection from="-y30" to="y30" fromLane="1" toLane="1" via=":j30_8_0" dir="t" state="m"/>
    <connection from="-y32" to="-x22" fromLane="1" toLane="1" via=":j32_6_0" dir="r" state="m"/>
    <connection from="-y32" to="x32" fromLane="1" toLane="1" via=":j32_7_0" dir="l" state="m"/>
    <connection from="-y32" to="y32" fromLane="1" toLane="1" via=":j32_8_0" dir="t" state="m"/>
    <connection from="-y33" to="-x23" fromLane="1" toLane="1" via=":j33_12_0" dir="r" state="M"/>
    <connection from="-y33" to="-y32" fromLane="1" toLane="1" via=":j33_13_0" dir="s" state="M"/>
    <connection from="-y33" to="x33" fromLane="1" toLane="1" via=":j33_14_0" dir="l" state="m"/>
    <connection from="-y33" to="y33" fromLane="1" toLane="1" via=":j33_15_0" dir="t" state="m"/>
    <connection from="-y40" to="-x30" fromLane="1" toLane="1" via=":j40_1_0" dir="r" state="M"/>
    <connection from="-y41" to="-x31" fromLane="1" toLane="1" via=":j41_6_0" dir="r" state="M"/>
    <connection from="-y41" to="-y40" fromLane="1" toLane="1" via=":j41_7_0" dir="s" state="M"/>
    <connection from="-y41" to="y41" fromLane="1" toLane="1" via=":j41_8_0" dir="t" state="m"/>
    <connection from="-y42" to="-x32" fromLane="1" toLane="1" via=":j42_6_0" dir="r" state="M"/>
    <connection from="-y42" to="-y41" fromLane="1" toLane="1" via=":j42_7_0" dir="s" state="M"/>
    <connection from="-y42" to="y42" fromLane="1" toLane="1" via=":j42_8_0" dir="t" state="m"/>
    <connection from="-y43" to="-x33" fromLane="1" toLane="1" via=":j43_6_0" dir="r" state="M"/>
    <connection from="-y43" to="-y42" fromLane="1" toLane="1" via=":j43_7_0" dir="s" state="M"/>
    <connection from="-y43" to="y43" fromLane="1" toLane="1" via=":j43_8_0" dir="t" state="m"/>
    <connection from="x00" to="x10" fromLane="1" toLane="1" via=":j10_3_0" dir="s" state="M"/>
    <connection from="x00" to="y10" fromLane="1" toLane="1" via=":j10_4_0" dir="l" state="m"/>
    <connection from="x00" to="-x00" fromLane="1" toLane="1" via=":j10_5_0" dir="t" state="m"/>
    <connection from="x01" to="-y10" fromLane="1" toLane="1" via=":j11_8_0" dir="r" state="m"/>
    <connection from="x01" to="x11" fromLane="1" toLane="1" via=":j11_9_0" dir="s" state="m"/>
    <connection from="x01" to="y11" fromLane="1" toLane="1" via=":j11_10_0" dir="l" state="m"/>
    <connection from="x01" to="-x01" fromLane="1" toLane="1" via=":j11_11_0" dir="t" state="m"/>
    <connection from="x02" to="-y11" fromLane="1" toLane="1" via=":j12_8_0" dir="r" state="m"/>
    <connection from="x02" to="x12" fromLane="1" toLane="0" via=":j12_9_0" dir="s" state="m"/>
    <connection from="x02" to="y12" fromLane="1" toLane="1" via=":j12_10_0" dir="l" state="m"/>
    <connection from="x02" to="-x02" fromLane="1" toLane="1" via=":j12_11_0" dir="t" state="m"/>
    <connection from="x03" to="-y12" fromLane="1" toLane="1" via=":j13_8_0" dir="r" state="m"/>
    <connection from="x03" to="x13" fromLane="1" toLane="1" via=":j13_9_0" dir="s" state="m"/>
    <connection from="x03" to="y13" fromLane="1" toLane="1" via=":j13_10_0" dir="l" state="m"/>
    <connection from="x03" to="-x03" fromLane="1" toLane="1" via=":j13_11_0" dir="t" state="m"/>
    <connection from="x04" to="-y13" fromLane="1" toLane="1" via=":j14_2_0" dir="r" state="M"/>
    <connection from="x04" to="x14" fromLane="1" toLane="1" via=":j14_3_0" dir="s" state="m"/>
    <connection from="x10" to="x20" fromLane="1" toLane="1" via=":j20_3_0" dir="s" state="M"/>
    <connection from="x10" to="y20" fromLane="1" toLane="1" via=":j20_4_0" dir="l" state="m"/>
    <connection from="x10" to="-x10" fromLane="1" toLane="1" via=":j20_5_0" dir="t" state="m"/>
    <connection from="x11" to="-y20" fromLane="1" toLane="1" via=":j21_8_0" dir="r" state="M"/>
    <connection from="x11" to="x21" fromLane="1" toLane="1" via=":j21_9_0" dir="s" state="M"/>
    <connection from="x11" to="y21" fromLane="1" toLane="1" via=":j21_10_0" dir="l" state="m"/>
    <connection from="x11" to="-x11" fromLane="1" toLane="1" via=":j21_11_0" dir="t" state="m"/>
    <connection from="x12" to="-y21" fromLane="0" toLane="1" via=":j22_8_0" dir="r" state="M"/>
    <connection from="x12" to="x22" fromLane="0" toLane="1" via=":j22_9_0" dir="s" state="M"/>
    <connection from="x12" to="y22" fromLane="0" toLane="1" via=":j22_10_0" dir="l" state="m"/>
    <connection from="x12" to="-x12" fromLane="0" toLane="0" via=":j22_11_0" dir="t" state="m"/>
    <connection from="x13" to="-y22" fromLane="1" toLane="1" via=":j23_8_0" dir="r" state="M"/>
    <connection from="x13" to="x23" fromLane="1" toLane="1" via=":j23_9_0" dir="s" state="M"/>
    <connection from="x13" to="y23" fromLane="1" toLane="1" via=":j23_10_0" dir="l" state="m"/>
    <connection from="x13" to="-x13" fromLane="1" toLane="1" via=":j23_11_0" dir="t" state="m"/>
    <connection from="x14" to="-y23" fromLane="1" toLane="1" via=":j24_2_0" dir="r" state="M"/>
    <connection from="x14" to="x24" fromLane="1" toLane="1" via=":j24_3_0" dir="s" state="="/>
    <connection from="x20" to="x30" fromLane="1" toLane="1" via=":j30_3_0" dir="s" state="m"/>
    <connection from="x20" to="y30" fromLane="1" toLane="1" via=":j30_4_0" dir="l" state="m"/>
    <connection from="x20" to="-x20" fromLane="1" toLane="1" via=":j30_5_0" dir="t" state="m"/>
    <connection from="x21" to="-y30" fromLane="1" toLane="1" via=":j31_6_0" dir="r" state="M"/>
    <connection from="x21" to="x31" fromLane="1" toLane="1" via=":j31_7_0" dir="s" state="M"/>
    <connection from="x21" to="-x21" fromLane="1" toLane="1" via=":j31_8_0" dir="t" state="m"/>
    <connection from="x22" to="x32" fromLane="1" toLane="1" via=":j32_3_0" dir="s" state="M"/>
    <connection from="x22" to="y32" fromLane="1" toLane="1" via=":j32_4_0" dir="l" state="m"/>
    <connection from="x22" to="-x22" fromLane="1" toLane="1" via=":j32_5_0" dir="t" state="m"/>
    <connection from="x23" to="-y32" fromLane="1" toLane="1" via=":j33_8_0" dir="r" state="m"/>
    <connection from="x23" to="x33" fromLane="1" toLane="1" via=":j33_9_0" dir="s" state="m"/>
    <connection from="x23" to="y33" fromLane="1" toLane="1" via=":j33_10_0" dir="l" state="m"/>
    <connection from="x23" to="-x23" fromLane="1" toLane="1" via=":j33_11_0" dir="t" state="m"/>
    <connection from="x24" to="-y33" fromLane="1" toLane="1" via=":j34_2_0" dir="r" state="M"/>
    <connection from="x24" to="x34" fromLane="1" toLane="1" via=":j34_3_0" dir="s" state="m"/>
    <connection from="x30" to="y40" fromLane="1" toLane="1" via=":j40_0_0" dir="l" state="M"/>
    <connection from="x31" to="-y40" fromLane="1" toLane="1" via=":j41_3_0" dir="r" state="m"/>
    <connection from="x31" to="y41" fromLane="1" toLane="1" via=":j41_4_0" dir="l" state="m"/>
    <connection from="x31" to="-x31" fromLane="1" toLane="1" via=":j41_5_0" dir="t" state="m"/>
    <connection from="x32" to="-y41" fromLane="1" toLane="1" via=":j42_3_0" dir="r" state="m"/>
    <connection from="x32" to="y42" fromLane="1" toLane="1" via=":j42_4_0" dir="l" state="m"/>
    <connection from="x32" to="-x32" fromLane="1" toLane="1" via=":j42_5_0" dir="t" state="m"/>
    <connection from="x33" to="-y42" fromLane="1" toLane="1" via=":j43_3_0" dir="r" state="m"/>
    <connection from="x33" to="y43" fromLane="1" toLane="1" via=":j43_4_0" dir="l" state="m"/>
    <connection from="x33" to="-x33" fromLane="1" toLane="1" via=":j43_5_0" dir="t" state="m"/>
    <connection from="x34" to="-y43" fromLane="1" toLane="1" via=":j44_1_0" dir="r" state="M"/>
    <connection from="y00" to="x01" fromLane="1" toLane="1" via=":j01_3_0" dir="r" state="M"/>
    <connection from="y00" to="y01" fromLane="1" toLane="1" via=":j01_4_0" dir="s" state="M"/>
    <connection from="y00" to="-y00" fromLane="1" toLane="1" via=":j01_5_0" dir="t" state="m"/>
    <connection from="y01" to="x02" fromLane="1" toLane="1" via=":j02_3_0" dir="r" state="M"/>
    <connection from="y01" to="y02" fromLane="1" toLane="1" via=":j02_4_0" dir="s" state="M"/>
    <connection from="y01" to="-y01" fromLane="1" toLane="1" via=":j02_5_0" dir="t" state="m"/>
    <connection from="y02" to="x03" fromLane="1" toLane="1" via=":j03_3_0" dir="r" state="M"/>
    <connection from="y02" to="y03" fromLane="1" toLane="1" via=":j03_4_0" dir="s" state="M"/>
    <connection from="y02" to="-y02" fromLane="1" toLane="1" via=":j03_5_0" dir="t" state="m"/>
    <connection from="y03" to="x04" fromLane="1" toLane="1" via=":j04_0_0" dir="r" state="M"/>
    <connection from="y03" to="-y03" fromLane="1" toLane="1" via=":j04_1_0" dir="t" state="M"/>
    <connection from="y10" to="x11" fromLane="1" toLane="1" via=":j11_4_0" dir="r" state="M"/>
    <connection from="y10" to="y11" fromLane="1" toLane="1" via=":j11_5_0" dir="s" state="M"/>
    <connection from="y10" to="-x01" fromLane="1" toLane="1" via=":j11_6_0" dir="l" state="m"/>
    <connection from="y10" to="-y10" fromLane="1" toLane="1" via=":j11_7_0" dir="t" state="m"/>
    <connection from="y11" to="x12" fromLane="1" toLane="0" via=":j12_4_0" dir="r" state="M"/>
    <connection from="y11" to="y12" fromLane="1" toLane="1" via=":j12_5_0" dir="s" state="M"/>
    <connection from="y11" to="-x02" fromLane="1" toLane="1" via=":j12_6_0" dir="l" state="m"/>
    <connection from="y11" to="-y11" fromLane="1" toLane="1" via=":j12_7_0" dir="t" state="m"/>
    <connection from="y12" to="x13" fromLane="1" toLane="1" via=":j13_4_0" dir="r" state="M"/>
    <connection from="y12" to="y13" fromLane="1" toLane="1" via=":j13_5_0" dir="s" state="M"/>
    <connection from="y12" to="-x03" fromLane="1" toLane="1" via=":j13_6_0" dir="l" state="m"/>
    <connection from="y12" to="-y12" fromLane="1" toLane="1" via=":j13_7_0" dir="t" state="m"/>
    <connection from="y13" to="x14" fromLane="1" toLane="1" via=":j14_0_0" dir="r" state="M"/>
    <connection from="y13" to="-y13" fromLane="1" toLane="1" via=":j14_1_0" dir="t" state="m"/>
    <connection from="y20" to="x21" fromLane="1" toLane="1" via=":j21_4_0" dir="r" state="m"/>
    <connection from="y20" to="y21" fromLane="1" toLane="1" via=":j21_5_0" dir="s" state="m"/>
    <connection from="y20" to="-x11" fromLane="1" toLane="1" via=":j21_6_0" dir="l" state="m"/>
    <connection from="y20" to="-y20" fromLane="1" toLane="1" via=":j21_7_0" dir="t" state="m"/>
    <connection from="y21" to="x22" fromLane="1" toLane="1" via=":j22_4_0" dir="r" state="m"/>
    <connection from="y21" to="y22" fromLane="1" toLane="1" via=":j22_5_0" dir="s" state="m"/>
    <connection from="y21" to="-x12" fromLane="1" toLane="0" via=":j22_6_0" dir="l" state="m"/>
    <connection from="y21" to="-y21" fromLane="1" toLane="1" via=":j22_7_0" dir="t" state="m"/>
    <connection from="y22" to="x23" fromLane="1" toLane="1" via=":j23_4_0" dir="r" state="m"/>
    <connection from="y22" to="y23" fromLane="1" toLane="1" via=":j23_5_0" dir="s" state="m"/>
    <connection from="y22" to="-x13" fromLane="1" toLane="1" via=":j23_6_0" dir="l" state="m"/>
    <connection from="y22" to="-y22" fromLane="1" toLane="1" via=":j23_7_0" dir="t" state="m"/>
    <connection from="y23" to="x24" fromLane="1" toLane="1" via=":j24_0_0" dir="r" state="M"/>
    <connection from="y23" to="-y23" fromLane="1" toLane="1" via=":j24_1_0" dir="t" state="="/>
    <connection from="y30" to="x31" fromLane="1" toLane="1" via=":j31_3_0" dir="r" state="m"/>
    <connection from="y30" to="-x21" fromLane="1" toLane="1" via=":j31_4_0" dir="l" state="m"/>
    <connection from="y30" to="-y30" fromLane="1" toLane="1" via=":j31_5_0" dir="t" state="m"/>
    <connection from="y32" to="x33" fromLane="1" toLane="1" via=":j33_4_0" dir="r" state="M"/>
    <connection from="y32" to="y33" fromLane="1" toLane="1" via=":j33_5_0" dir="s" state="M"/>
    <connection from="y32" to="-x23" fromLane="1" toLane="1" via=":j33_6_0" dir="l" state="m"/>
    <connection from="y32" to="-y32" fromLane="1" toLane="1" via=":j33_7_0" dir="t" state="m"/>
    <connection from="y33" to="x34" fromLane="1" toLane="1" via=":j34_0_0" dir="r" state="M"/>
    <connection from="y33" to="-y33" fromLane="1" toLane="1" via=":j34_1_0" dir="t" state="m"/>
    <connection from="y40" to="y41" fromLane="1" toLane="1" via=":j41_0_0" dir="s" state="M"/>
    <connection from="y40" to="-x31" fromLane="1" toLane="1" via=":j41_1_0" dir="l" state="m"/>
    <connection from="y40" to="-y40" fromLane="1" toLane="1" via=":j41_2_0" dir="t" state="m"/>
    <connection from="y41" to="y42" fromLane="1" toLane="1" via=":j42_0_0" dir="s" state="M"/>
    <connection from="y41" to="-x32" fromLane="1" toLane="1" via=":j42_1_0" dir="l" state="m"/>
    <connection from="y41" to="-y41" fromLane="1" toLane="1" via=":j42_2_0" dir="t" state="m"/>
    <connection from="y42" to="y43" fromLane="1" toLane="1" via=":j43_0_0" dir="s" state="M"/>
    <connection from="y42" to="-x33" fromLane="1" toLane="1" via=":j43_1_0" dir="l" state="m"/>
    <connection from="y42" to="-y42" fromLane="1" toLane="1" via=":j43_2_0" dir="t" state="m"/>
    <connection from="y43" to="-y43" fromLane="1" toLane="1" via=":j44_0_0" dir="t" state="m"/>

    <connection from=":j00_0" to="y00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j00_1" to="x00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_0" to="y01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_1" to="-y00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_2" to="x01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j01_3" to="x01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_4" to="y01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_5" to="-y00" fromLane="0" toLane="1" via=":j01_9_0" dir="t" state="m"/>
    <connection from=":j01_9" to="-y00" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j01_6" to="-y00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_7" to="x01" fromLane="0" toLane="1" via=":j01_10_0" dir="l" state="m"/>
    <connection from=":j01_10" to="x01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_8" to="y01" fromLane="0" toLane="1" via=":j01_11_0" dir="t" state="m"/>
    <connection from=":j01_11" to="y01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j02_0" to="y02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j02_1" to="-y01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j02_2" to="x02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j02_3" to="x02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j02_4" to="y02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_5" to="-y01" fromLane="0" toLane="1" via=":j02_9_0" dir="t" state="m"/>
    <connection from=":j02_9" to="-y01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j02_6" to="-y01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_7" to="x02" fromLane="0" toLane="1" via=":j02_10_0" dir="l" state="m"/>
    <connection from=":j02_10" to="x02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j02_8" to="y02" fromLane="0" toLane="1" via=":j02_11_0" dir="t" state="m"/>
    <connection from=":j02_11" to="y02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j03_0" to="y03" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j03_1" to="-y02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j03_2" to="x03" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j03_3" to="x03" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j03_4" to="y03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j03_5" to="-y02" fromLane="0" toLane="1" via=":j03_9_0" dir="t" state="m"/>
    <connection from=":j03_9" to="-y02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j03_6" to="-y02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j03_7" to="x03" fromLane="0" toLane="1" via=":j03_10_0" dir="l" state="m"/>
    <connection from=":j03_10" to="x03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j03_8" to="y03" fromLane="0" toLane="1" via=":j03_11_0" dir="t" state="m"/>
    <connection from=":j03_11" to="y03" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j04_0" to="x04" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j04_1" to="-y03" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j10_0" to="y10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j10_1" to="-x00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_2" to="x10" fromLane="0" toLane="1" via=":j10_9_0" dir="t" state="m"/>
    <connection from=":j10_9" to="x10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j10_3" to="x10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_4" to="y10" fromLane="0" toLane="1" via=":j10_10_0" dir="l" state="m"/>
    <connection from=":j10_10" to="y10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j10_5" to="-x00" fromLane="0" toLane="1" via=":j10_11_0" dir="t" state="m"/>
    <connection from=":j10_11" to="-x00" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j10_6" to="-x00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j10_7" to="x10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j10_8" to="y10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j11_0" to="y11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j11_1" to="-x01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_2" to="-y10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_3" to="x11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j11_4" to="x11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j11_5" to="y11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_6" to="-x01" fromLane="0" toLane="1" via=":j11_16_0" dir="l" state="m"/>
    <connection from=":j11_16" to="-x01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_7" to="-y10" fromLane="0" toLane="1" via=":j11_17_0" dir="t" state="m"/>
    <connection from=":j11_17" to="-y10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j11_8" to="-y10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j11_9" to="x11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_10" to="y11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_11" to="-x01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j11_12" to="-x01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j11_13" to="-y10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_14" to="x11" fromLane="0" toLane="1" via=":j11_18_0" dir="l" state="m"/>
    <connection from=":j11_18" to="x11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j11_15" to="y11" fromLane="0" toLane="1" via=":j11_19_0" dir="t" state="m"/>
    <connection from=":j11_19" to="y11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j12_0" to="y12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j12_1" to="-x02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_2" to="-y11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_3" to="x12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":j12_4" to="x12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j12_5" to="y12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_6" to="-x02" fromLane="0" toLane="1" via=":j12_16_0" dir="l" state="m"/>
    <connection from=":j12_16" to="-x02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_7" to="-y11" fromLane="0" toLane="1" via=":j12_17_0" dir="t" state="m"/>
    <connection from=":j12_17" to="-y11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j12_8" to="-y11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j12_9" to="x12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_10" to="y12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_11" to="-x02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j12_12" to="-x02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j12_13" to="-y11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_14" to="x12" fromLane="0" toLane="0" via=":j12_18_0" dir="l" state="m"/>
    <connection from=":j12_18" to="x12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j12_15" to="y12" fromLane="0" toLane="1" via=":j12_19_0" dir="t" state="m"/>
    <connection from=":j12_19" to="y12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j13_0" to="y13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j13_1" to="-x03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j13_2" to="-y12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j13_3" to="x13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j13_4" to="x13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j13_5" to="y13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j13_6" to="-x03" fromLane="0" toLane="1" via=":j13_16_0" dir="l" state="m"/>
    <connection from=":j13_16" to="-x03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j13_7" to="-y12" fromLane="0" toLane="1" via=":j13_17_0" dir="t" state="m"/>
    <connection from=":j13_17" to="-y12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j13_8" to="-y12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j13_9" to="x13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j13_10" to="y13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j13_11" to="-x03" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j13_12" to="-x03" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j13_13" to="-y12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j13_14" to="x13" fromLane="0" toLane="1" via=":j13_18_0" dir="l" state="m"/>
    <connection from=":j13_18" to="x13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j13_15" to="y13" fromLane="0" toLane="1" via=":j13_19_0" dir="t" state="m"/>
    <connection from=":j13_19" to="y13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j14_0" to="x14" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j14_1" to="-y13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j14_2" to="-y13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j14_3" to="x14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_0" to="y20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j20_1" to="-x10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_2" to="x20" fromLane="0" toLane="1" via=":j20_9_0" dir="t" state="m"/>
    <connection from=":j20_9" to="x20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j20_3" to="x20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_4" to="y20" fromLane="0" toLane="1" via=":j20_10_0" dir="l" state="m"/>
    <connection from=":j20_10" to="y20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j20_5" to="-x10" fromLane="0" toLane="1" via=":j20_11_0" dir="t" state="m"/>
    <connection from=":j20_11" to="-x10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j20_6" to="-x10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j20_7" to="x20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j20_8" to="y20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j21_0" to="y21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j21_1" to="-x11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_2" to="-y20" fromLane="0" toLane="1" via=":j21_16_0" dir="l" state="m"/>
    <connection from=":j21_16" to="-y20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j21_3" to="x21" fromLane="0" toLane="1" via=":j21_17_0" dir="t" state="m"/>
    <connection from=":j21_17" to="x21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j21_4" to="x21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j21_5" to="y21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_6" to="-x11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j21_7" to="-y20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j21_8" to="-y20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j21_9" to="x21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_10" to="y21" fromLane="0" toLane="1" via=":j21_18_0" dir="l" state="m"/>
    <connection from=":j21_18" to="y21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j21_11" to="-x11" fromLane="0" toLane="1" via=":j21_19_0" dir="t" state="m"/>
    <connection from=":j21_19" to="-x11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j21_12" to="-x11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j21_13" to="-y20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_14" to="x21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j21_15" to="y21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j22_0" to="y22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j22_1" to="-x12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_2" to="-y21" fromLane="0" toLane="1" via=":j22_16_0" dir="l" state="m"/>
    <connection from=":j22_16" to="-y21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j22_3" to="x22" fromLane="0" toLane="1" via=":j22_17_0" dir="t" state="m"/>
    <connection from=":j22_17" to="x22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j22_4" to="x22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j22_5" to="y22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_6" to="-x12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j22_7" to="-y21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j22_8" to="-y21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j22_9" to="x22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_10" to="y22" fromLane="0" toLane="1" via=":j22_18_0" dir="l" state="m"/>
    <connection from=":j22_18" to="y22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j22_11" to="-x12" fromLane="0" toLane="0" via=":j22_19_0" dir="t" state="m"/>
    <connection from=":j22_19" to="-x12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":j22_12" to="-x12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j22_13" to="-y21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_14" to="x22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j22_15" to="y22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j23_0" to="y23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j23_1" to="-x13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j23_2" to="-y22" fromLane="0" toLane="1" via=":j23_16_0" dir="l" state="m"/>
    <connection from=":j23_16" to="-y22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j23_3" to="x23" fromLane="0" toLane="1" via=":j23_17_0" dir="t" state="m"/>
    <connection from=":j23_17" to="x23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j23_4" to="x23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j23_5" to="y23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j23_6" to="-x13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j23_7" to="-y22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j23_8" to="-y22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j23_9" to="x23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j23_10" to="y23" fromLane="0" toLane="1" via=":j23_18_0" dir="l" state="m"/>
    <connection from=":j23_18" to="y23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j23_11" to="-x13" fromLane="0" toLane="1" via=":j23_19_0" dir="t" state="m"/>
    <connection from=":j23_19" to="-x13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j23_12" to="-x13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j23_13" to="-y22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j23_14" to="x23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j23_15" to="y23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j24_0" to="x24" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j24_1" to="-y23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j24_2" to="-y23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j24_3" to="x24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_0" to="y30" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j30_1" to="-x20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_2" to="x30" fromLane="0" toLane="1" via=":j30_9_0" dir="t" state="m"/>
    <connection from=":j30_9" to="x30" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j30_3" to="x30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_4" to="y30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j30_5" to="-x20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j30_6" to="-x20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j30_7" to="x30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j30_8" to="y30" fromLane="0" toLane="1" via=":j30_10_0" dir="t" state="m"/>
    <connection from=":j30_10" to="y30" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j31_0" to="-x21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_1" to="-y30" fromLane="0" toLane="1" via=":j31_9_0" dir="l" state="m"/>
    <connection from=":j31_9" to="-y30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j31_2" to="x31" fromLane="0" toLane="1" via=":j31_10_0" dir="t" state="m"/>
    <connection from=":j31_10" to="x31" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j31_3" to="x31" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j31_4" to="-x21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j31_5" to="-y30" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j31_6" to="-y30" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j31_7" to="x31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_8" to="-x21" fromLane="0" toLane="1" via=":j31_11_0" dir="t" state="m"/>
    <connection from=":j31_11" to="-x21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j32_0" to="y32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j32_1" to="-x22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_2" to="x32" fromLane="0" toLane="1" via=":j32_9_0" dir="t" state="m"/>
    <connection from=":j32_9" to="x32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j32_3" to="x32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_4" to="y32" fromLane="0" toLane="1" via=":j32_10_0" dir="l" state="m"/>
    <connection from=":j32_10" to="y32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j32_5" to="-x22" fromLane="0" toLane="1" via=":j32_11_0" dir="t" state="m"/>
    <connection from=":j32_11" to="-x22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j32_6" to="-x22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j32_7" to="x32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j32_8" to="y32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j33_0" to="y33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j33_1" to="-x23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j33_2" to="-y32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j33_3" to="x33" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j33_4" to="x33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j33_5" to="y33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j33_6" to="-x23" fromLane="0" toLane="1" via=":j33_16_0" dir="l" state="m"/>
    <connection from=":j33_16" to="-x23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j33_7" to="-y32" fromLane="0" toLane="1" via=":j33_17_0" dir="t" state="m"/>
    <connection from=":j33_17" to="-y32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j33_8" to="-y32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j33_9" to="x33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j33_10" to="y33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j33_11" to="-x23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j33_12" to="-x23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j33_13" to="-y32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j33_14" to="x33" fromLane="0" toLane="1" via=":j33_18_0" dir="l" state="m"/>
    <connection from=":j33_18" to="x33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j33_15" to="y33" fromLane="0" toLane="1" via=":j33_19_0" dir="t" state="m"/>
    <connection from=":j33_19" to="y33" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j34_0" to="x34" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j34_1" to="-y33" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j34_2" to="-y33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j34_3" to="x34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j40_0" to="y40" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j40_1" to="-x30" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j41_0" to="y41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j41_1" to="-x31" fromLane="0" toLane="1" via=":j41_9_0" dir="l" state="m"/>
    <connection from=":j41_9" to="-x31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j41_2" to="-y40" fromLane="0" toLane="1" via=":j41_10_0" dir="t" state="m"/>
    <connection from=":j41_10" to="-y40" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j41_3" to="-y40" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j41_4" to="y41" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j41_5" to="-x31" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j41_6" to="-x31" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j41_7" to="-y40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j41_8" to="y41" fromLane="0" toLane="1" via=":j41_11_0" dir="t" state="m"/>
    <connection from=":j41_11" to="y41" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j42_0" to="y42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j42_1" to="-x32" fromLane="0" toLane="1" via=":j42_9_0" dir="l" state="m"/>
    <connection from=":j42_9" to="-x32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j42_2" to="-y41" fromLane="0" toLane="1" via=":j42_10_0" dir="t" state="m"/>
    <connection from=":j42_10" to="-y41" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j42_3" to="-y41" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j42_4" to="y42" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j42_5" to="-x32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j42_6" to="-x32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j42_7" to="-y41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j42_8" to="y42" fromLane="0" toLane="1" via=":j42_11_0" dir="t" state="m"/>
    <connection from=":j42_11" to="y42" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j43_0" to="y43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j43_1" to="-x33" fromLane="0" toLane="1" via=":j43_9_0" dir="l" state="m"/>
    <connection from=":j43_9" to="-x33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j43_2" to="-y42" fromLane="0" toLane="1" via=":j43_10_0" dir="t" state="m"/>
    <connection from=":j43_10" to="-y42" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j43_3" to="-y42" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j43_4" to="y43" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j43_5" to="-x33" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j43_6" to="-x33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j43_7" to="-y42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j43_8" to="y43" fromLane="0" toLane="1" via=":j43_11_0" dir="t" state="m"/>
    <connection from=":j43_11" to="y43" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j44_0" to="-y43" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":j44_1" to="-y43" fromLane="0" toLane="1" dir="r" state="M"/>

</net>
