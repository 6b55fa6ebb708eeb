<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T02:08:21.668637+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tight_src/tight.nod.xml"/>
        <edge-files value="tight_src/tight.edg.xml"/>
    </input>

    <output>
        <output-file value="tight_corners.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,140.00,70.00" origBoundary="0.00,0.00,140.00,70.00" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="127.79,-1.60 127.98,-1.60 128.10,-1.59 128.23,-1.58 128.42,-1.56"/>
        <lane id=":n0_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="127.79,1.60 127.85,1.60 127.89,1.60 127.94,1.61 128.00,1.61"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="141.56,11.58 141.58,11.77 141.59,11.90 141.60,12.02 141.60,12.21"/>
        <lane id=":n1_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="138.39,12.00 138.39,12.06 138.40,12.11 138.40,12.15 138.40,12.21"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="141.60,54.79 141.60,54.98 141.59,55.10 141.58,55.23 141.56,55.42"/>
        <lane id=":n2_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="138.40,54.79 138.40,54.85 138.40,54.90 138.39,54.94 138.39,55.00"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="125.42,71.56 125.23,71.58 125.10,71.59 124.98,71.60 124.79,71.60"/>
        <lane id=":n3_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="125.00,68.39 124.94,68.39 124.90,68.40 124.85,68.40 124.79,68.40"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="10.21,71.60 10.02,71.60 9.90,71.59 9.77,71.58 9.58,71.56"/>
        <lane id=":n4_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="10.21,68.40 10.15,68.40 10.10,68.40 10.06,68.39 10.00,68.39"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="-1.56,60.42 -1.58,60.23 -1.59,60.10 -1.60,59.98 -1.60,59.79"/>
        <lane id=":n5_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="1.61,60.00 1.61,59.94 1.60,59.90 1.60,59.85 1.60,59.79"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="-1.60,12.21 -1.60,12.02 -1.59,11.90 -1.58,11.77 -1.56,11.58"/>
        <lane id=":n6_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="1.60,12.21 1.60,12.15 1.60,12.11 1.61,12.06 1.61,12.00"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="13.89" length="0.42" width="3.20" shape="11.58,-1.56 11.77,-1.58 11.90,-1.59 12.02,-1.60 12.21,-1.60"/>
        <lane id=":n7_0_1" index="1" speed="13.89" length="0.42" width="3.20" shape="12.00,1.61 12.06,1.61 12.11,1.60 12.15,1.60 12.21,1.60"/>
    </edge>

    <edge id="c0" from="n0" to="n1" priority="-1" spreadType="center" shape="128.00,0.00 131.11,0.41 134.00,1.61 136.48,3.51 138.39,6.00 139.59,8.89 140.00,12.00">
        <lane id="c0_0" index="0" speed="13.89" length="18.37" width="3.20" shape="128.42,-1.56 131.53,-1.15 134.81,0.21 137.62,2.37 139.79,5.19 141.15,8.47 141.56,11.58"/>
        <lane id="c0_1" index="1" speed="13.89" length="18.37" width="3.20" shape="128.00,1.61 130.69,1.97 133.19,3.01 135.34,4.65 136.99,6.81 138.03,9.31 138.39,12.00"/>
    </edge>
    <edge id="c1" from="n2" to="n3" priority="-1" spreadType="center" shape="140.00,55.00 139.49,58.88 137.99,62.50 135.61,65.61 132.50,67.99 128.88,69.49 125.00,70.00">
        <lane id="c1_0" index="0" speed="13.89" length="23.08" width="3.20" shape="141.56,55.42 141.05,59.30 139.39,63.31 136.75,66.75 133.31,69.39 129.30,71.05 125.42,71.56"/>
        <lane id="c1_1" index="1" speed="13.89" length="23.08" width="3.20" shape="138.39,55.00 137.93,58.46 136.59,61.69 134.47,64.47 131.69,66.59 128.46,67.93 125.00,68.39"/>
    </edge>
    <edge id="c2" from="n4" to="n5" priority="-1" spreadType="center" shape="10.00,70.00 7.41,69.66 5.00,68.66 2.93,67.07 1.34,65.00 0.34,62.59 0.00,60.00">
        <lane id="c2_0" index="0" speed="13.89" length="15.24" width="3.20" shape="9.58,71.56 6.99,71.22 4.19,70.06 1.79,68.21 -0.06,65.81 -1.22,63.01 -1.56,60.42"/>
        <lane id="c2_1" index="1" speed="13.89" length="15.24" width="3.20" shape="10.00,68.39 7.83,68.10 5.81,67.26 4.07,65.93 2.74,64.19 1.90,62.17 1.61,60.00"/>
    </edge>
    <edge id="c3" from="n6" to="n7" priority="-1" spreadType="center" shape="0.00,12.00 0.41,8.89 1.61,6.00 3.51,3.51 6.00,1.61 8.89,0.41 12.00,0.00">
        <lane id="c3_0" index="0" speed="13.89" length="18.38" width="3.20" shape="-1.56,11.58 -1.15,8.47 0.21,5.19 2.37,2.37 5.19,0.21 8.47,-1.15 11.58,-1.56"/>
        <lane id="c3_1" index="1" speed="13.89" length="18.38" width="3.20" shape="1.61,12.00 1.97,9.31 3.01,6.81 4.65,4.65 6.81,3.01 9.31,1.97 12.00,1.61"/>
    </edge>
    <edge id="s0" from="n1" to="n2" priority="-1" spreadType="center">
        <lane id="s0_0" index="0" speed="13.89" length="42.58" width="3.20" shape="141.60,12.21 141.60,54.79"/>
        <lane id="s0_1" index="1" speed="13.89" length="42.58" width="3.20" shape="138.40,12.21 138.40,54.79"/>
    </edge>
    <edge id="s1" from="n3" to="n4" priority="-1" spreadType="center">
        <lane id="s1_0" index="0" speed="13.89" length="114.58" width="3.20" shape="124.79,71.60 10.21,71.60"/>
        <lane id="s1_1" index="1" speed="13.89" length="114.58" width="3.20" shape="124.79,68.40 10.21,68.40"/>
    </edge>
    <edge id="s2" from="n5" to="n6" priority="-1" spreadType="center">
        <lane id="s2_0" index="0" speed="13.89" length="47.58" width="3.20" shape="-1.60,59.79 -1.60,12.21"/>
        <lane id="s2_1" index="1" speed="13.89" length="47.58" width="3.20" shape="1.60,59.79 1.60,12.21"/>
    </edge>
    <edge id="s3" from="n7" to="n0" priority="-1" spreadType="center">
        <lane id="s3_0" index="0" speed="13.89" length="115.58" width="3.20" shape="12.21,-1.60 127.79,-1.60"/>
        <lane id="s3_1" index="1" speed="13.89" length="115.58" width="3.20" shape="12.21,1.60 127.79,1.60"/>
    </edge>

    <junction id="n0" type="priority" x="128.00" y="0.00" incLanes="s3_0 s3_1" intLanes=":n0_0_0 :n0_0_1" shape="127.79,3.20 128.63,-3.15 128.32,-3.18 128.21,-3.19 128.10,-3.20 127.79,-3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="140.00" y="12.00" incLanes="c0_0 c0_1" intLanes=":n1_0_0 :n1_0_1" shape="136.80,12.21 143.20,12.21 143.20,11.90 143.19,11.79 143.18,11.68 143.15,11.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="140.00" y="55.00" incLanes="s0_0 s0_1" intLanes=":n2_0_0 :n2_0_1" shape="143.20,54.79 136.80,54.79 143.15,55.62 143.18,55.32 143.19,55.21 143.20,55.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="125.00" y="70.00" incLanes="c1_0 c1_1" intLanes=":n3_0_0 :n3_0_1" shape="125.62,73.15 124.79,66.80 124.79,73.20 125.10,73.20 125.21,73.19 125.32,73.18">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="10.00" y="70.00" incLanes="s1_0 s1_1" intLanes=":n4_0_0 :n4_0_1" shape="10.21,73.20 10.21,66.80 9.38,73.15 9.68,73.18 9.79,73.19 9.90,73.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="0.00" y="60.00" incLanes="c2_0 c2_1" intLanes=":n5_0_0 :n5_0_1" shape="-3.15,60.62 3.20,59.79 -3.20,59.79 -3.20,60.10 -3.19,60.21 -3.18,60.32">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="0.00" y="12.00" incLanes="s2_0 s2_1" intLanes=":n6_0_0 :n6_0_1" shape="-3.20,12.21 3.20,12.21 -3.15,11.37 -3.18,11.68 -3.19,11.79 -3.20,11.90">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n7" type="priority" x="12.00" y="0.00" incLanes="c3_0 c3_1" intLanes=":n7_0_0 :n7_0_1" shape="12.21,3.20 12.21,-3.20 11.90,-3.20 11.79,-3.19 11.68,-3.18 11.37,-3.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="c0" to="s0" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="c0" to="s0" fromLane="1" toLane="1" via=":n1_0_1" dir="s" state="M"/>
    <connection from="c1" to="s1" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="c1" to="s1" fromLane="1" toLane="1" via=":n3_0_1" dir="s" state="M"/>
    <connection from="c2" to="s2" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="c2" to="s2" fromLane="1" toLane="1" via=":n5_0_1" dir="s" state="M"/>
    <connection from="c3" to="s3" fromLane="0" toLane="0" via=":n7_0_0" dir="s" state="M"/>
    <connection from="c3" to="s3" fromLane="1" toLane="1" via=":n7_0_1" dir="s" state="M"/>
    <connection from="s0" to="c1" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="s0" to="c1" fromLane="1" toLane="1" via=":n2_0_1" dir="s" state="M"/>
    <connection from="s1" to="c2" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="s1" to="c2" fromLane="1" toLane="1" via=":n4_0_1" dir="s" state="M"/>
    <connection from="s2" to="c3" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="s2" to="c3" fromLane="1" toLane="1" via=":n6_0_1" dir="s" state="M"/>
    <connection from="s3" to="c0" fromLane="0" toLane="0" via=":n0_0_0" dir="s" state="M"/>
    <connection from="s3" to="c0" fromLane="1" toLane="1" via=":n0_0_1" dir="s" state="M"/>

    <connection from=":n0_0" to="c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_0" to="c0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="s0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="c1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0" to="s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="s1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_0" to="c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="c2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n5_0" to="s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="s2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n6_0" to="c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="c3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n7_0" to="s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="s3" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
