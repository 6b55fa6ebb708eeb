<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>
    <edge id="bc" from="b" to="c" numLanes="1" speed="13.89"/>
    <edge id="cd" from="c" to="d" numLanes="1" speed="13.89"/>
    <edge id="da" from="d" to="a" numLanes="1" speed="13.89"/>
    <edge id="ba" from="b" to="a" numLanes="1" speed="13.89"/>
    <edge id="cb" from="c" to="b" numLanes="1" speed="13.89"/>
    <edge id="dc" from="d" to="c" numLanes="1" speed="13.89"/>
    <edge id="ad" from="a" to="d" numLanes="1" speed="13.89"/>
</edges>
