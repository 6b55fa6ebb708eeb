<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="c0" from="n0" to="n1" numLanes="2" width="3.2" speed="13.89" spreadType="center" shape="128.000,0.000 131.106,0.409 134.000,1.608 136.485,3.515 138.392,6.000 139.591,8.894 140.000,12.000"/>
    <edge id="s0" from="n1" to="n2" numLanes="2" width="3.2" speed="13.89" spreadType="center"/>
    <edge id="c1" from="n2" to="n3" numLanes="2" width="3.2" speed="13.89" spreadType="center" shape="140.000,55.000 139.489,58.882 137.990,62.500 135.607,65.607 132.500,67.990 128.882,69.489 125.000,70.000"/>
    <edge id="s1" from="n3" to="n4" numLanes="2" width="3.2" speed="13.89" spreadType="center"/>
    <edge id="c2" from="n4" to="n5" numLanes="2" width="3.2" speed="13.89" spreadType="center" shape="10.000,70.000 7.412,69.659 5.000,68.660 2.929,67.071 1.340,65.000 0.341,62.588 0.000,60.000"/>
    <edge id="s2" from="n5" to="n6" numLanes="2" width="3.2" speed="13.89" spreadType="center"/>
    <edge id="c3" from="n6" to="n7" numLanes="2" width="3.2" speed="13.89" spreadType="center" shape="0.000,12.000 0.409,8.894 1.608,6.000 3.515,3.515 6.000,1.608 8.894,0.409 12.000,0.000"/>
    <edge id="s3" from="n7" to="n0" numLanes="2" width="3.2" speed="13.89" spreadType="center"/>
</edges>
