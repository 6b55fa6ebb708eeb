<edges>
  <edge id="e" from="a" to="b" numLanes="2" speed="20"/>
  <edge id="n" from="b" to="c" numLanes="2" speed="20"/>
  <edge id="w" from="c" to="d" numLanes="2" speed="20"/>
  <edge id="s" from="d" to="a" numLanes="2" speed="20"/>
</edges>
