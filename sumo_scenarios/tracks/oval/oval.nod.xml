<?xml version="1.0" encoding="UTF-8"?>
<!-- oval: looped one-way track, counter-clockwise; nodes join edges tangentially. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="0.000" y="0.000" type="priority"/>
    <node id="n1" x="286.000" y="0.000" type="priority"/>
    <node id="n2" x="386.000" y="100.000" type="priority"/>
    <node id="n3" x="286.000" y="200.000" type="priority"/>
    <node id="n4" x="0.000" y="200.000" type="priority"/>
    <node id="n5" x="-100.000" y="100.000" type="priority"/>
</nodes>
