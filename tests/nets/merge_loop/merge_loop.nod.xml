<?xml version="1.0" encoding="UTF-8"?>
<!-- stadium loop whose lane count and width change: 2 lanes of 3.5 m feed 1 lane of 4 m, 2 lanes of 3 m, 1 lane of 3.5 m (SUMO's default spreadType right, as user nets have it) -->
<nodes>
    <node id="n0" x="0.000" y="0.000" type="priority"/>
    <node id="n1" x="200.000" y="0.000" type="priority"/>
    <node id="n2" x="200.000" y="120.000" type="priority"/>
    <node id="n3" x="0.000" y="120.000" type="priority"/>
</nodes>
