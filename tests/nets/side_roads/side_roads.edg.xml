<?xml version="1.0" encoding="UTF-8"?>
<!-- the loop ab bc cd da (2 lanes) and two-way dead ends bx/xb, cy/yc: built with netconvert's default
     turnarounds, a longest edge-simple cycle would detour ab bx xb bc cy yc cd da (U-turns at x and y) -->
<edges>
    <edge id="ab" from="a" to="b" numLanes="2" speed="20" priority="2"/>
    <edge id="bc" from="b" to="c" numLanes="2" speed="20" priority="2"/>
    <edge id="cd" from="c" to="d" numLanes="2" speed="20" priority="2"/>
    <edge id="da" from="d" to="a" numLanes="2" speed="20" priority="2"/>
    <edge id="bx" from="b" to="x" numLanes="1" speed="13" priority="1"/>
    <edge id="xb" from="x" to="b" numLanes="1" speed="13" priority="1"/>
    <edge id="cy" from="c" to="y" numLanes="1" speed="13" priority="1"/>
    <edge id="yc" from="y" to="c" numLanes="1" speed="13" priority="1"/>
    <edge id="dz" from="d" to="z" numLanes="1" speed="13" priority="1"/>
</edges>
