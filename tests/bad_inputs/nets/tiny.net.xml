<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:52:45.150550+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="t.nod.xml"/>
        <edge-files value="t.edg.xml"/>
    </input>

    <output>
        <output-file value="tiny.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1.00,1.00" origBoundary="0.00,0.00,1.00,1.00" projParameter="!"/>

    <edge id=":a_0" function="internal">
        <lane id=":a_0_0" index="0" speed="3.90" length="2.58" shape="-1.60,0.00 -1.50,-0.70 -1.20,-1.20 -0.70,-1.50 0.00,-1.60"/>
    </edge>
    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="3.90" length="2.58" shape="1.00,-1.60 1.70,-1.50 2.20,-1.20 2.50,-0.70 2.60,0.00"/>
    </edge>
    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="3.90" length="2.58" shape="2.60,1.00 2.50,1.70 2.20,2.20 1.70,2.50 1.00,2.60"/>
    </edge>
    <edge id=":d_0" function="internal">
        <lane id=":d_0_0" index="0" speed="3.90" length="2.58" shape="0.00,2.60 -0.70,2.50 -1.20,2.20 -1.50,1.70 -1.60,1.00"/>
    </edge>

    <edge id="e" from="a" to="b" priority="-1">
        <lane id="e_0" index="0" speed="10.00" length="1.00" shape="0.00,-1.60 1.00,-1.60"/>
    </edge>
    <edge id="n" from="b" to="c" priority="-1">
        <lane id="n_0" index="0" speed="10.00" length="1.00" shape="2.60,0.00 2.60,1.00"/>
    </edge>
    <edge id="s" from="d" to="a" priority="-1">
        <lane id="s_0" index="0" speed="10.00" length="1.00" shape="-1.60,1.00 -1.60,0.00"/>
    </edge>
    <edge id="w" from="c" to="d" priority="-1">
        <lane id="w_0" index="0" speed="10.00" length="1.00" shape="1.00,2.60 0.00,2.60"/>
    </edge>

    <junction id="a" type="priority" x="0.00" y="0.00" incLanes="s_0" intLanes=":a_0_0" shape="-3.20,0.00 0.00,0.00 0.00,-3.20 -1.78,-2.84 -2.40,-2.40 -2.84,-1.78 -3.11,-0.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="b" type="priority" x="1.00" y="0.00" incLanes="e_0" intLanes=":b_0_0" shape="1.00,0.00 4.20,0.00 3.84,-1.78 3.40,-2.40 2.78,-2.84 1.98,-3.11 1.00,-3.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="c" type="priority" x="1.00" y="1.00" incLanes="n_0" intLanes=":c_0_0" shape="4.20,1.00 1.00,1.00 1.00,4.20 2.78,3.84 3.40,3.40 3.84,2.78 4.11,1.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="d" type="priority" x="0.00" y="1.00" incLanes="w_0" intLanes=":d_0_0" shape="0.00,4.20 0.00,1.00 -3.20,1.00 -2.84,2.78 -2.40,3.40 -1.78,3.84 -0.98,4.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="e" to="n" fromLane="0" toLane="0" via=":b_0_0" dir="l" state="M"/>
    <connection from="n" to="w" fromLane="0" toLane="0" via=":c_0_0" dir="l" state="M"/>
    <connection from="s" to="e" fromLane="0" toLane="0" via=":a_0_0" dir="l" state="M"/>
    <connection from="w" to="s" fromLane="0" toLane="0" via=":d_0_0" dir="l" state="M"/>

    <connection from=":a_0" to="e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":b_0" to="n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c_0" to="w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":d_0" to="s" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
