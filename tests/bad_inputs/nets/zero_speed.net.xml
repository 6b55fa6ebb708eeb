<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T14:52:49.272517+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="nets/square.nod.xml"/>
        <edge-files value="nets/square.edg.xml"/>
    </input>

    <output>
        <output-file value="nets/square.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":a_0" function="internal">
        <lane id=":a_0_0" index="0" speed="6.08" length="7.74" shape="-4.80,0.00 -4.50,-2.10 -3.60,-3.60 -2.10,-4.50 0.00,-4.80"/>
        <lane id=":a_0_1" index="1" speed="3.90" length="2.58" shape="-1.60,0.00 -1.50,-0.70 -1.20,-1.20 -0.70,-1.50 0.00,-1.60"/>
    </edge>
    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="6.08" length="7.74" shape="200.00,-4.80 202.10,-4.50 203.60,-3.60 204.50,-2.10 204.80,0.00"/>
        <lane id=":b_0_1" index="1" speed="3.90" length="2.58" shape="200.00,-1.60 200.70,-1.50 201.20,-1.20 201.50,-0.70 201.60,0.00"/>
    </edge>
    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="6.08" length="7.74" shape="204.80,200.00 204.50,202.10 203.60,203.60 202.10,204.50 200.00,204.80"/>
        <lane id=":c_0_1" index="1" speed="3.90" length="2.58" shape="201.60,200.00 201.50,200.70 201.20,201.20 200.70,201.50 200.00,201.60"/>
    </edge>
    <edge id=":d_0" function="internal">
        <lane id=":d_0_0" index="0" speed="6.08" length="7.74" shape="0.00,204.80 -2.10,204.50 -3.60,203.60 -4.50,202.10 -4.80,200.00"/>
        <lane id=":d_0_1" index="1" speed="3.90" length="2.58" shape="0.00,201.60 -0.70,201.50 -1.20,201.20 -1.50,200.70 -1.60,200.00"/>
    </edge>

    <edge id="e" from="a" to="b" priority="-1">
        <lane id="e_0" index="0" speed="20.00" length="200.00" shape="0.00,-4.80 200.00,-4.80"/>
        <lane id="e_1" index="1" speed="20.00" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="n" from="b" to="c" priority="-1">
        <lane id="n_0" index="0" speed="20.00" length="200.00" shape="204.80,0.00 204.80,200.00"/>
        <lane id="n_1" index="1" speed="0.00" length="200.00" shape="201.60,0.00 201.60,200.00"/>
    </edge>
    <edge id="s" from="d" to="a" priority="-1">
        <lane id="s_0" index="0" speed="20.00" length="200.00" shape="-4.80,200.00 -4.80,0.00"/>
        <lane id="s_1" index="1" speed="20.00" length="200.00" shape="-1.60,200.00 -1.60,0.00"/>
    </edge>
    <edge id="w" from="c" to="d" priority="-1">
        <lane id="w_0" index="0" speed="20.00" length="200.00" shape="200.00,204.80 0.00,204.80"/>
        <lane id="w_1" index="1" speed="20.00" length="200.00" shape="200.00,201.60 0.00,201.60"/>
    </edge>

    <junction id="a" type="priority" x="0.00" y="0.00" incLanes="s_0 s_1" intLanes=":a_0_0 :a_0_1" shape="-6.40,0.00 0.00,0.00 0.00,-6.40 -3.56,-5.69 -4.80,-4.80 -5.69,-3.56 -6.22,-1.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="b" type="priority" x="200.00" y="0.00" incLanes="e_0 e_1" intLanes=":b_0_0 :b_0_1" shape="200.00,0.00 206.40,0.00 205.69,-3.56 204.80,-4.80 203.56,-5.69 201.96,-6.22 200.00,-6.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="c" type="priority" x="200.00" y="200.00" incLanes="n_0 n_1" intLanes=":c_0_0 :c_0_1" shape="206.40,200.00 200.00,200.00 200.00,206.40 203.56,205.69 204.80,204.80 205.69,203.56 206.22,201.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="d" type="priority" x="0.00" y="200.00" incLanes="w_0 w_1" intLanes=":d_0_0 :d_0_1" shape="0.00,206.40 0.00,200.00 -6.40,200.00 -5.69,203.56 -4.80,204.80 -3.56,205.69 -1.96,206.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="e" to="n" fromLane="0" toLane="0" via=":b_0_0" dir="l" state="M"/>
    <connection from="e" to="n" fromLane="1" toLane="1" via=":b_0_1" dir="l" state="M"/>
    <connection from="n" to="w" fromLane="0" toLane="0" via=":c_0_0" dir="l" state="M"/>
    <connection from="n" to="w" fromLane="1" toLane="1" via=":c_0_1" dir="l" state="M"/>
    <connection from="s" to="e" fromLane="0" toLane="0" via=":a_0_0" dir="l" state="M"/>
    <connection from="s" to="e" fromLane="1" toLane="1" via=":a_0_1" dir="l" state="M"/>
    <connection from="w" to="s" fromLane="0" toLane="0" via=":d_0_0" dir="l" state="M"/>
    <connection from="w" to="s" fromLane="1" toLane="1" via=":d_0_1" dir="l" state="M"/>

    <connection from=":a_0" to="e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a_0" to="e" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":b_0" to="n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":b_0" to="n" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":c_0" to="w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c_0" to="w" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":d_0" to="s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":d_0" to="s" fromLane="1" toLane="1" dir="l" state="M"/>

</net>
