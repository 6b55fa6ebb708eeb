<?xml version="1.0" encoding="UTF-8"?>
<!-- roadcourse: looped one-way track, counter-clockwise; nodes join edges tangentially. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="0.000" y="0.000" type="priority"/>
    <node id="n1" x="242.301" y="0.000" type="priority"/>
    <node id="n2" x="332.301" y="90.000" type="priority"/>
    <node id="n3" x="332.301" y="210.000" type="priority"/>
    <node id="n4" x="283.115" y="405.000" type="priority"/>
    <node id="n5" x="-116.885" y="405.000" type="priority"/>
    <node id="n6" x="-195.885" y="440.000" type="priority"/>
    <node id="n7" x="-195.885" y="177.846" type="priority"/>
</nodes>
