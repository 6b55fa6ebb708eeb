<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="n0" x="128.000" y="0.000" type="priority"/>
    <node id="n1" x="140.000" y="12.000" type="priority"/>
    <node id="n2" x="140.000" y="55.000" type="priority"/>
    <node id="n3" x="125.000" y="70.000" type="priority"/>
    <node id="n4" x="10.000" y="70.000" type="priority"/>
    <node id="n5" x="0.000" y="60.000" type="priority"/>
    <node id="n6" x="0.000" y="12.000" type="priority"/>
    <node id="n7" x="12.000" y="0.000" type="priority"/>
</nodes>
