<?xml version="1.0" encoding="UTF-8"?>
<!-- a 300 m x 150 m rectangle loop with dead-end side roads (x, y: two-way; z: one-way out) -->
<nodes>
    <node id="a" x="0" y="0" type="priority"/>
    <node id="b" x="300" y="0" type="priority"/>
    <node id="c" x="300" y="150" type="priority"/>
    <node id="d" x="0" y="150" type="priority"/>
    <node id="x" x="300" y="-100" type="priority"/>
    <node id="y" x="450" y="150" type="priority"/>
    <node id="z" x="-100" y="150" type="priority"/>
</nodes>
