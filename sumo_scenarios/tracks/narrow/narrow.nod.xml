<?xml version="1.0" encoding="UTF-8"?>
<!-- narrow: looped one-way track, counter-clockwise; nodes join edges tangentially. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="0.000" y="0.000" type="priority"/>
    <node id="n1" x="250.000" y="0.000" type="priority"/>
    <node id="n2" x="290.000" y="40.000" type="priority"/>
    <node id="n3" x="290.000" y="100.000" type="priority"/>
    <node id="n4" x="240.000" y="150.000" type="priority"/>
    <node id="n5" x="-10.000" y="150.000" type="priority"/>
    <node id="n6" x="-40.000" y="120.000" type="priority"/>
    <node id="n7" x="-40.000" y="40.000" type="priority"/>
</nodes>
