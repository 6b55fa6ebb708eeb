<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-22T04:45:37.260863+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="3"/>
        <grid.length value="150"/>
        <grid.attach-length value="60"/>
    </grid_network>

    <output>
        <output-file value="city_grid.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="13.89"/>
        <default.junctions.radius value="10"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A0,A1,A2,B0,B1,B2,C0,C1,C2"/>
        <tls.half-offset value="A1,B0,B2,C1"/>
    </tls_building>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,420.00,420.00" origBoundary="0.00,0.00,420.00,420.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="9.11" length="18.71" shape="58.40,73.20 57.67,68.12 55.50,64.50 51.88,62.33 46.80,61.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="26.40" shape="58.40,73.20 58.40,46.80"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="10.23" length="5.01" shape="58.40,73.20 59.11,68.24"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="3.65" length="1.44" shape="58.40,73.20 59.20,72.00"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="10.23" length="18.86" shape="59.11,68.24 59.33,66.73 62.10,62.10 66.72,59.33 73.20,58.40"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="3.65" length="3.23" shape="59.20,72.00 60.00,71.60 60.80,72.00 61.60,73.20"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="9.11" length="18.71" shape="73.20,61.60 68.12,62.33 64.50,64.50 62.32,68.12 61.60,73.20"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="26.40" shape="73.20,61.60 46.80,61.60"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="10.23" length="5.01" shape="73.20,61.60 68.24,60.89"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="3.65" length="1.44" shape="73.20,61.60 72.00,60.80"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="10.23" length="18.86" shape="68.24,60.89 66.73,60.67 62.10,57.90 59.33,53.28 58.40,46.80"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="3.65" length="3.23" shape="72.00,60.80 71.60,60.00 72.00,59.20 73.20,58.40"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="9.11" length="18.71" shape="61.60,46.80 62.33,51.87 64.50,55.50 68.12,57.67 73.20,58.40"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="26.40" shape="61.60,46.80 61.60,73.20"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="10.23" length="5.01" shape="61.60,46.80 60.89,51.76"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="3.65" length="1.44" shape="61.60,46.80 60.80,48.00"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" speed="10.23" length="18.86" shape="60.89,51.76 60.67,53.27 57.90,57.90 53.28,60.67 46.80,61.60"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" speed="3.65" length="3.23" shape="60.80,48.00 60.00,48.40 59.20,48.00 58.40,46.80"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="9.11" length="18.71" shape="46.80,58.40 51.88,57.67 55.50,55.50 57.68,51.88 58.40,46.80"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="26.40" shape="46.80,58.40 73.20,58.40"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="10.23" length="5.01" shape="46.80,58.40 51.76,59.11"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="3.65" length="1.44" shape="46.80,58.40 48.00,59.20"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" speed="10.23" length="18.86" shape="51.76,59.11 53.27,59.33 57.90,62.10 60.67,66.72 61.60,73.20"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" speed="3.65" length="3.23" shape="48.00,59.20 48.40,60.00 48.00,60.80 46.80,61.60"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="9.11" length="18.71" shape="58.40,223.20 57.67,218.12 55.50,214.50 51.88,212.32 46.80,211.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="26.40" shape="58.40,223.20 58.40,196.80"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="10.23" length="5.01" shape="58.40,223.20 59.11,218.24"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="3.65" length="1.44" shape="58.40,223.20 59.20,222.00"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="10.23" length="18.86" shape="59.11,218.24 59.33,216.72 62.10,212.10 66.72,209.33 73.20,208.40"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="3.65" length="3.23" shape="59.20,222.00 60.00,221.60 60.80,222.00 61.60,223.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.11" length="18.71" shape="73.20,211.60 68.12,212.32 64.50,214.50 62.33,218.12 61.60,223.20"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="26.40" shape="73.20,211.60 46.80,211.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="10.23" length="5.01" shape="73.20,211.60 68.24,210.89"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="3.65" length="1.44" shape="73.20,211.60 72.00,210.80"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="10.23" length="18.86" shape="68.24,210.89 66.73,210.68 62.10,207.90 59.33,203.27 58.40,196.80"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="3.65" length="3.23" shape="72.00,210.80 71.60,210.00 72.00,209.20 73.20,208.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.11" length="18.71" shape="61.60,196.80 62.33,201.88 64.50,205.50 68.12,207.68 73.20,208.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="26.40" shape="61.60,196.80 61.60,223.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="10.23" length="5.01" shape="61.60,196.80 60.89,201.76"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="3.65" length="1.44" shape="61.60,196.80 60.80,198.00"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="10.23" length="18.86" shape="60.89,201.76 60.67,203.28 57.90,207.90 53.28,210.67 46.80,211.60"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="3.65" length="3.23" shape="60.80,198.00 60.00,198.40 59.20,198.00 58.40,196.80"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="9.11" length="18.71" shape="46.80,208.40 51.87,207.68 55.50,205.50 57.67,201.88 58.40,196.80"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="26.40" shape="46.80,208.40 73.20,208.40"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="10.23" length="5.01" shape="46.80,208.40 51.76,209.11"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="3.65" length="1.44" shape="46.80,208.40 48.00,209.20"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="10.23" length="18.86" shape="51.76,209.11 53.27,209.32 57.90,212.10 60.67,216.73 61.60,223.20"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="3.65" length="3.23" shape="48.00,209.20 48.40,210.00 48.00,210.80 46.80,211.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="9.11" length="18.71" shape="58.40,373.20 57.67,368.13 55.50,364.50 51.88,362.33 46.80,361.60"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="26.40" shape="58.40,373.20 58.40,346.80"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="10.23" length="5.01" shape="58.40,373.20 59.11,368.24"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="3.65" length="1.44" shape="58.40,373.20 59.20,372.00"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="10.23" length="18.86" shape="59.11,368.24 59.33,366.72 62.10,362.10 66.72,359.32 73.20,358.40"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="3.65" length="3.23" shape="59.20,372.00 60.00,371.60 60.80,372.00 61.60,373.20"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="9.11" length="18.71" shape="73.20,361.60 68.12,362.32 64.50,364.50 62.33,368.12 61.60,373.20"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="26.40" shape="73.20,361.60 46.80,361.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="10.23" length="5.01" shape="73.20,361.60 68.24,360.89"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="3.65" length="1.44" shape="73.20,361.60 72.00,360.80"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="10.23" length="18.86" shape="68.24,360.89 66.73,360.68 62.10,357.90 59.33,353.27 58.40,346.80"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="3.65" length="3.23" shape="72.00,360.80 71.60,360.00 72.00,359.20 73.20,358.40"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="9.11" length="18.71" shape="61.60,346.80 62.33,351.87 64.50,355.50 68.12,357.67 73.20,358.40"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="26.40" shape="61.60,346.80 61.60,373.20"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="10.23" length="5.01" shape="61.60,346.80 60.89,351.76"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="3.65" length="1.44" shape="61.60,346.80 60.80,348.00"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" speed="10.23" length="18.86" shape="60.89,351.76 60.67,353.28 57.90,357.90 53.28,360.68 46.80,361.60"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" speed="3.65" length="3.23" shape="60.80,348.00 60.00,348.40 59.20,348.00 58.40,346.80"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="9.11" length="18.71" shape="46.80,358.40 51.88,357.68 55.50,355.50 57.68,351.88 58.40,346.80"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="26.40" shape="46.80,358.40 73.20,358.40"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="10.23" length="5.01" shape="46.80,358.40 51.76,359.11"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="3.65" length="1.44" shape="46.80,358.40 48.00,359.20"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" speed="10.23" length="18.86" shape="51.76,359.11 53.27,359.32 57.90,362.10 60.67,366.73 61.60,373.20"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" speed="3.65" length="3.23" shape="48.00,359.20 48.40,360.00 48.00,360.80 46.80,361.60"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="9.11" length="18.71" shape="208.40,73.20 207.68,68.12 205.50,64.50 201.88,62.32 196.80,61.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="26.40" shape="208.40,73.20 208.40,46.80"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="10.23" length="5.01" shape="208.40,73.20 209.11,68.24"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="3.65" length="1.44" shape="208.40,73.20 209.20,72.00"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="10.23" length="18.86" shape="209.11,68.24 209.32,66.73 212.10,62.10 216.73,59.33 223.20,58.40"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="3.65" length="3.23" shape="209.20,72.00 210.00,71.60 210.80,72.00 211.60,73.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="9.11" length="18.71" shape="223.20,61.60 218.12,62.33 214.50,64.50 212.32,68.12 211.60,73.20"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="26.40" shape="223.20,61.60 196.80,61.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="10.23" length="5.01" shape="223.20,61.60 218.24,60.89"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="3.65" length="1.44" shape="223.20,61.60 222.00,60.80"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="10.23" length="18.86" shape="218.24,60.89 216.72,60.67 212.10,57.90 209.33,53.28 208.40,46.80"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="3.65" length="3.23" shape="222.00,60.80 221.60,60.00 222.00,59.20 223.20,58.40"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.11" length="18.71" shape="211.60,46.80 212.32,51.88 214.50,55.50 218.12,57.68 223.20,58.40"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="26.40" shape="211.60,46.80 211.60,73.20"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="10.23" length="5.01" shape="211.60,46.80 210.89,51.76"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="1.44" shape="211.60,46.80 210.80,48.00"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" speed="10.23" length="18.86" shape="210.89,51.76 210.68,53.27 207.90,57.90 203.27,60.67 196.80,61.60"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" speed="3.65" length="3.23" shape="210.80,48.00 210.00,48.40 209.20,48.00 208.40,46.80"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="9.11" length="18.71" shape="196.80,58.40 201.88,57.67 205.50,55.50 207.68,51.88 208.40,46.80"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="26.40" shape="196.80,58.40 223.20,58.40"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="10.23" length="5.01" shape="196.80,58.40 201.76,59.11"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="3.65" length="1.44" shape="196.80,58.40 198.00,59.20"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" speed="10.23" length="18.86" shape="201.76,59.11 203.28,59.33 207.90,62.10 210.68,66.72 211.60,73.20"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" speed="3.65" length="3.23" shape="198.00,59.20 198.40,60.00 198.00,60.80 196.80,61.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.11" length="18.71" shape="208.40,223.20 207.68,218.12 205.50,214.50 201.88,212.32 196.80,211.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="26.40" shape="208.40,223.20 208.40,196.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="10.23" length="5.01" shape="208.40,223.20 209.11,218.24"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="3.65" length="1.44" shape="208.40,223.20 209.20,222.00"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="10.23" length="18.86" shape="209.11,218.24 209.32,216.72 212.10,212.10 216.73,209.33 223.20,208.40"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="3.65" length="3.23" shape="209.20,222.00 210.00,221.60 210.80,222.00 211.60,223.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="9.11" length="18.71" shape="223.20,211.60 218.12,212.32 214.50,214.50 212.32,218.12 211.60,223.20"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="26.40" shape="223.20,211.60 196.80,211.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="10.23" length="5.01" shape="223.20,211.60 218.24,210.89"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="3.65" length="1.44" shape="223.20,211.60 222.00,210.80"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="10.23" length="18.86" shape="218.24,210.89 216.72,210.68 212.10,207.90 209.33,203.27 208.40,196.80"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="3.23" shape="222.00,210.80 221.60,210.00 222.00,209.20 223.20,208.40"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.11" length="18.71" shape="211.60,196.80 212.32,201.88 214.50,205.50 218.12,207.68 223.20,208.40"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="26.40" shape="211.60,196.80 211.60,223.20"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="10.23" length="5.01" shape="211.60,196.80 210.89,201.76"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="3.65" length="1.44" shape="211.60,196.80 210.80,198.00"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="10.23" length="18.86" shape="210.89,201.76 210.68,203.28 207.90,207.90 203.27,210.68 196.80,211.60"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="3.65" length="3.23" shape="210.80,198.00 210.00,198.40 209.20,198.00 208.40,196.80"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="9.11" length="18.71" shape="196.80,208.40 201.88,207.68 205.50,205.50 207.68,201.88 208.40,196.80"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="26.40" shape="196.80,208.40 223.20,208.40"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="10.23" length="5.01" shape="196.80,208.40 201.76,209.11"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="3.65" length="1.44" shape="196.80,208.40 198.00,209.20"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="10.23" length="18.86" shape="201.76,209.11 203.28,209.32 207.90,212.10 210.67,216.73 211.60,223.20"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="3.23" shape="198.00,209.20 198.40,210.00 198.00,210.80 196.80,211.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.11" length="18.71" shape="208.40,373.20 207.68,368.13 205.50,364.50 201.88,362.33 196.80,361.60"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="26.40" shape="208.40,373.20 208.40,346.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="10.23" length="5.01" shape="208.40,373.20 209.11,368.24"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="3.65" length="1.44" shape="208.40,373.20 209.20,372.00"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="10.23" length="18.86" shape="209.11,368.24 209.32,366.72 212.10,362.10 216.73,359.32 223.20,358.40"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="3.65" length="3.23" shape="209.20,372.00 210.00,371.60 210.80,372.00 211.60,373.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="9.11" length="18.71" shape="223.20,361.60 218.12,362.32 214.50,364.50 212.32,368.12 211.60,373.20"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="26.40" shape="223.20,361.60 196.80,361.60"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="10.23" length="5.01" shape="223.20,361.60 218.24,360.89"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="3.65" length="1.44" shape="223.20,361.60 222.00,360.80"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="10.23" length="18.86" shape="218.24,360.89 216.72,360.68 212.10,357.90 209.33,353.27 208.40,346.80"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="3.23" shape="222.00,360.80 221.60,360.00 222.00,359.20 223.20,358.40"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.11" length="18.71" shape="211.60,346.80 212.32,351.87 214.50,355.50 218.12,357.67 223.20,358.40"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="26.40" shape="211.60,346.80 211.60,373.20"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="10.23" length="5.01" shape="211.60,346.80 210.89,351.76"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="3.65" length="1.44" shape="211.60,346.80 210.80,348.00"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="10.23" length="18.86" shape="210.89,351.76 210.68,353.28 207.90,357.90 203.27,360.68 196.80,361.60"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" shape="210.80,348.00 210.00,348.40 209.20,348.00 208.40,346.80"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="9.11" length="18.71" shape="196.80,358.40 201.88,357.68 205.50,355.50 207.68,351.88 208.40,346.80"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="26.40" shape="196.80,358.40 223.20,358.40"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="10.23" length="5.01" shape="196.80,358.40 201.76,359.11"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="3.65" length="1.44" shape="196.80,358.40 198.00,359.20"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="10.23" length="18.86" shape="201.76,359.11 203.28,359.32 207.90,362.10 210.68,366.73 211.60,373.20"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" shape="198.00,359.20 198.40,360.00 198.00,360.80 196.80,361.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="9.11" length="18.71" shape="358.40,73.20 357.68,68.12 355.50,64.50 351.88,62.33 346.80,61.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="26.40" shape="358.40,73.20 358.40,46.80"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="10.23" length="5.01" shape="358.40,73.20 359.11,68.24"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="3.65" length="1.44" shape="358.40,73.20 359.20,72.00"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="10.23" length="18.86" shape="359.11,68.24 359.32,66.73 362.10,62.10 366.73,59.33 373.20,58.40"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="3.65" length="3.23" shape="359.20,72.00 360.00,71.60 360.80,72.00 361.60,73.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="9.11" length="18.71" shape="373.20,61.60 368.13,62.33 364.50,64.50 362.33,68.12 361.60,73.20"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="26.40" shape="373.20,61.60 346.80,61.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="10.23" length="5.01" shape="373.20,61.60 368.24,60.89"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="3.65" length="1.44" shape="373.20,61.60 372.00,60.80"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="10.23" length="18.86" shape="368.24,60.89 366.72,60.67 362.10,57.90 359.32,53.28 358.40,46.80"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="3.65" length="3.23" shape="372.00,60.80 371.60,60.00 372.00,59.20 373.20,58.40"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.11" length="18.71" shape="361.60,46.80 362.32,51.87 364.50,55.50 368.12,57.67 373.20,58.40"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="26.40" shape="361.60,46.80 361.60,73.20"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="10.23" length="5.01" shape="361.60,46.80 360.89,51.76"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="3.65" length="1.44" shape="361.60,46.80 360.80,48.00"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" speed="10.23" length="18.86" shape="360.89,51.76 360.68,53.27 357.90,57.90 353.27,60.67 346.80,61.60"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" speed="3.65" length="3.23" shape="360.80,48.00 360.00,48.40 359.20,48.00 358.40,46.80"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="9.11" length="18.71" shape="346.80,58.40 351.87,57.67 355.50,55.50 357.67,51.88 358.40,46.80"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="26.40" shape="346.80,58.40 373.20,58.40"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="10.23" length="5.01" shape="346.80,58.40 351.76,59.11"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="3.65" length="1.44" shape="346.80,58.40 348.00,59.20"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" speed="10.23" length="18.86" shape="351.76,59.11 353.28,59.33 357.90,62.10 360.68,66.72 361.60,73.20"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" speed="3.65" length="3.23" shape="348.00,59.20 348.40,60.00 348.00,60.80 346.80,61.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="9.11" length="18.71" shape="358.40,223.20 357.68,218.12 355.50,214.50 351.88,212.32 346.80,211.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="26.40" shape="358.40,223.20 358.40,196.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="10.23" length="5.01" shape="358.40,223.20 359.11,218.24"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="3.65" length="1.44" shape="358.40,223.20 359.20,222.00"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="10.23" length="18.86" shape="359.11,218.24 359.32,216.72 362.10,212.10 366.73,209.33 373.20,208.40"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="3.65" length="3.23" shape="359.20,222.00 360.00,221.60 360.80,222.00 361.60,223.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="9.11" length="18.71" shape="373.20,211.60 368.13,212.32 364.50,214.50 362.33,218.12 361.60,223.20"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="26.40" shape="373.20,211.60 346.80,211.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="10.23" length="5.01" shape="373.20,211.60 368.24,210.89"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="3.65" length="1.44" shape="373.20,211.60 372.00,210.80"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="10.23" length="18.86" shape="368.24,210.89 366.72,210.68 362.10,207.90 359.32,203.27 358.40,196.80"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="3.23" shape="372.00,210.80 371.60,210.00 372.00,209.20 373.20,208.40"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.11" length="18.71" shape="361.60,196.80 362.32,201.88 364.50,205.50 368.12,207.68 373.20,208.40"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="26.40" shape="361.60,196.80 361.60,223.20"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="10.23" length="5.01" shape="361.60,196.80 360.89,201.76"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="3.65" length="1.44" shape="361.60,196.80 360.80,198.00"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="10.23" length="18.86" shape="360.89,201.76 360.68,203.28 357.90,207.90 353.27,210.67 346.80,211.60"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="3.65" length="3.23" shape="360.80,198.00 360.00,198.40 359.20,198.00 358.40,196.80"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="9.11" length="18.71" shape="346.80,208.40 351.87,207.68 355.50,205.50 357.67,201.88 358.40,196.80"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="26.40" shape="346.80,208.40 373.20,208.40"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="10.23" length="5.01" shape="346.80,208.40 351.76,209.11"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="3.65" length="1.44" shape="346.80,208.40 348.00,209.20"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="10.23" length="18.86" shape="351.76,209.11 353.28,209.32 357.90,212.10 360.68,216.73 361.60,223.20"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="3.23" shape="348.00,209.20 348.40,210.00 348.00,210.80 346.80,211.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="9.11" length="18.71" shape="358.40,373.20 357.68,368.13 355.50,364.50 351.88,362.33 346.80,361.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="26.40" shape="358.40,373.20 358.40,346.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="10.23" length="5.01" shape="358.40,373.20 359.11,368.24"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="3.65" length="1.44" shape="358.40,373.20 359.20,372.00"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="10.23" length="18.86" shape="359.11,368.24 359.32,366.72 362.10,362.10 366.73,359.32 373.20,358.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="3.65" length="3.23" shape="359.20,372.00 360.00,371.60 360.80,372.00 361.60,373.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="9.11" length="18.71" shape="373.20,361.60 368.13,362.32 364.50,364.50 362.33,368.12 361.60,373.20"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="26.40" shape="373.20,361.60 346.80,361.60"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="10.23" length="5.01" shape="373.20,361.60 368.24,360.89"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="3.65" length="1.44" shape="373.20,361.60 372.00,360.80"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="10.23" length="18.86" shape="368.24,360.89 366.72,360.68 362.10,357.90 359.32,353.27 358.40,346.80"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="3.23" shape="372.00,360.80 371.60,360.00 372.00,359.20 373.20,358.40"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.11" length="18.71" shape="361.60,346.80 362.32,351.87 364.50,355.50 368.12,357.67 373.20,358.40"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="26.40" shape="361.60,346.80 361.60,373.20"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="10.23" length="5.01" shape="361.60,346.80 360.89,351.76"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="3.65" length="1.44" shape="361.60,346.80 360.80,348.00"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="10.23" length="18.86" shape="360.89,351.76 360.68,353.28 357.90,357.90 353.27,360.68 346.80,361.60"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" shape="360.80,348.00 360.00,348.40 359.20,348.00 358.40,346.80"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="9.11" length="18.71" shape="346.80,358.40 351.87,357.68 355.50,355.50 357.67,351.88 358.40,346.80"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="26.40" shape="346.80,358.40 373.20,358.40"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="10.23" length="5.01" shape="346.80,358.40 351.76,359.11"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="3.65" length="1.44" shape="346.80,358.40 348.00,359.20"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="10.23" length="18.86" shape="351.76,359.11 353.28,359.32 357.90,362.10 360.68,366.73 361.60,373.20"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" shape="348.00,359.20 348.40,360.00 348.00,360.80 346.80,361.60"/>
    </edge>
    <edge id=":bottom0_0" function="internal">
        <lane id=":bottom0_0_0" index="0" speed="3.65" length="4.67" shape="58.40,0.00 59.20,-1.20 60.00,-1.60 60.80,-1.20 61.60,0.00"/>
    </edge>
    <edge id=":bottom1_0" function="internal">
        <lane id=":bottom1_0_0" index="0" speed="3.65" length="4.67" shape="208.40,0.00 209.20,-1.20 210.00,-1.60 210.80,-1.20 211.60,0.00"/>
    </edge>
    <edge id=":bottom2_0" function="internal">
        <lane id=":bottom2_0_0" index="0" speed="3.65" length="4.67" shape="358.40,0.00 359.20,-1.20 360.00,-1.60 360.80,-1.20 361.60,0.00"/>
    </edge>
    <edge id=":left0_0" function="internal">
        <lane id=":left0_0_0" index="0" speed="3.65" length="4.67" shape="0.00,61.60 -1.20,60.80 -1.60,60.00 -1.20,59.20 0.00,58.40"/>
    </edge>
    <edge id=":left1_0" function="internal">
        <lane id=":left1_0_0" index="0" speed="3.65" length="4.67" shape="0.00,211.60 -1.20,210.80 -1.60,210.00 -1.20,209.20 0.00,208.40"/>
    </edge>
    <edge id=":left2_0" function="internal">
        <lane id=":left2_0_0" index="0" speed="3.65" length="4.67" shape="0.00,361.60 -1.20,360.80 -1.60,360.00 -1.20,359.20 0.00,358.40"/>
    </edge>
    <edge id=":right0_0" function="internal">
        <lane id=":right0_0_0" index="0" speed="3.65" length="4.67" shape="420.00,58.40 421.20,59.20 421.60,60.00 421.20,60.80 420.00,61.60"/>
    </edge>
    <edge id=":right1_0" function="internal">
        <lane id=":right1_0_0" index="0" speed="3.65" length="4.67" shape="420.00,208.40 421.20,209.20 421.60,210.00 421.20,210.80 420.00,211.60"/>
    </edge>
    <edge id=":right2_0" function="internal">
        <lane id=":right2_0_0" index="0" speed="3.65" length="4.67" shape="420.00,358.40 421.20,359.20 421.60,360.00 421.20,360.80 420.00,361.60"/>
    </edge>
    <edge id=":top0_0" function="internal">
        <lane id=":top0_0_0" index="0" speed="3.65" length="4.67" shape="61.60,420.00 60.80,421.20 60.00,421.60 59.20,421.20 58.40,420.00"/>
    </edge>
    <edge id=":top1_0" function="internal">
        <lane id=":top1_0_0" index="0" speed="3.65" length="4.67" shape="211.60,420.00 210.80,421.20 210.00,421.60 209.20,421.20 208.40,420.00"/>
    </edge>
    <edge id=":top2_0" function="internal">
        <lane id=":top2_0_0" index="0" speed="3.65" length="4.67" shape="361.60,420.00 360.80,421.20 360.00,421.60 359.20,421.20 358.40,420.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="123.60" shape="61.60,73.20 61.60,196.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="123.60" shape="73.20,58.40 196.80,58.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="46.80" shape="58.40,46.80 58.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="46.80" shape="46.80,61.60 0.00,61.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="123.60" shape="58.40,196.80 58.40,73.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="123.60" shape="61.60,223.20 61.60,346.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="123.60" shape="73.20,208.40 196.80,208.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="46.80" shape="46.80,211.60 0.00,211.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="123.60" shape="58.40,346.80 58.40,223.20"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="123.60" shape="73.20,358.40 196.80,358.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="46.80" shape="46.80,361.60 0.00,361.60"/>
    </edge>
    <edge id="A2top0" from="A2" to="top0" priority="-1">
        <lane id="A2top0_0" index="0" speed="13.89" length="46.80" shape="61.60,373.20 61.60,420.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="123.60" shape="196.80,61.60 73.20,61.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="123.60" shape="211.60,73.20 211.60,196.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="123.60" shape="223.20,58.40 346.80,58.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="46.80" shape="208.40,46.80 208.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="123.60" shape="196.80,211.60 73.20,211.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="123.60" shape="208.40,196.80 208.40,73.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="123.60" shape="211.60,223.20 211.60,346.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="123.60" shape="223.20,208.40 346.80,208.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="123.60" shape="196.80,361.60 73.20,361.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="123.60" shape="208.40,346.80 208.40,223.20"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="123.60" shape="223.20,358.40 346.80,358.40"/>
    </edge>
    <edge id="B2top1" from="B2" to="top1" priority="-1">
        <lane id="B2top1_0" index="0" speed="13.89" length="46.80" shape="211.60,373.20 211.60,420.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="123.60" shape="346.80,61.60 223.20,61.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="123.60" shape="361.60,73.20 361.60,196.80"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="46.80" shape="358.40,46.80 358.40,0.00"/>
    </edge>
    <edge id="C0right0" from="C0" to="right0" priority="-1">
        <lane id="C0right0_0" index="0" speed="13.89" length="46.80" shape="373.20,58.40 420.00,58.40"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="123.60" shape="346.80,211.60 223.20,211.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="123.60" shape="358.40,196.80 358.40,73.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="123.60" shape="361.60,223.20 361.60,346.80"/>
    </edge>
    <edge id="C1right1" from="C1" to="right1" priority="-1">
        <lane id="C1right1_0" index="0" speed="13.89" length="46.80" shape="373.20,208.40 420.00,208.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="123.60" shape="346.80,361.60 223.20,361.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="123.60" shape="358.40,346.80 358.40,223.20"/>
    </edge>
    <edge id="C2right2" from="C2" to="right2" priority="-1">
        <lane id="C2right2_0" index="0" speed="13.89" length="46.80" shape="373.20,358.40 420.00,358.40"/>
    </edge>
    <edge id="C2top2" from="C2" to="top2" priority="-1">
        <lane id="C2top2_0" index="0" speed="13.89" length="46.80" shape="361.60,373.20 361.60,420.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="46.80" shape="61.60,0.00 61.60,46.80"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="46.80" shape="211.60,0.00 211.60,46.80"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="46.80" shape="361.60,0.00 361.60,46.80"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="46.80" shape="0.00,58.40 46.80,58.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="46.80" shape="0.00,208.40 46.80,208.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="46.80" shape="0.00,358.40 46.80,358.40"/>
    </edge>
    <edge id="right0C0" from="right0" to="C0" priority="-1">
        <lane id="right0C0_0" index="0" speed="13.89" length="46.80" shape="420.00,61.60 373.20,61.60"/>
    </edge>
    <edge id="right1C1" from="right1" to="C1" priority="-1">
        <lane id="right1C1_0" index="0" speed="13.89" length="46.80" shape="420.00,211.60 373.20,211.60"/>
    </edge>
    <edge id="right2C2" from="right2" to="C2" priority="-1">
        <lane id="right2C2_0" index="0" speed="13.89" length="46.80" shape="420.00,361.60 373.20,361.60"/>
    </edge>
    <edge id="top0A2" from="top0" to="A2" priority="-1">
        <lane id="top0A2_0" index="0" speed="13.89" length="46.80" shape="58.40,420.00 58.40,373.20"/>
    </edge>
    <edge id="top1B2" from="top1" to="B2" priority="-1">
        <lane id="top1B2_0" index="0" speed="13.89" length="46.80" shape="208.40,420.00 208.40,373.20"/>
    </edge>
    <edge id="top2C2" from="top2" to="C2" priority="-1">
        <lane id="top2C2_0" index="0" speed="13.89" length="46.80" shape="358.40,420.00 358.40,373.20"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="45">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="45">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="45">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="45">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="60.00" y="60.00" incLanes="A1A0_0 B0A0_0 bottom0A0_0 left0A0_0" intLanes=":A0_0_0 :A0_1_0 :A0_16_0 :A0_17_0 :A0_4_0 :A0_5_0 :A0_18_0 :A0_19_0 :A0_8_0 :A0_9_0 :A0_20_0 :A0_21_0 :A0_12_0 :A0_13_0 :A0_22_0 :A0_23_0" shape="56.80,73.20 63.20,73.20 63.48,70.14 64.31,67.64 65.70,65.70 67.64,64.31 70.14,63.48 73.20,63.20 73.20,56.80 70.14,56.52 67.64,55.69 65.70,54.30 64.31,52.36 63.48,49.86 63.20,46.80 56.80,46.80 56.52,49.86 55.69,52.36 54.30,54.30 52.36,55.69 49.86,56.52 46.80,56.80 46.80,63.20 49.86,63.48 52.36,64.31 54.30,65.70 55.69,67.64 56.52,70.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="A1" type="traffic_light" x="60.00" y="210.00" incLanes="A2A1_0 B1A1_0 A0A1_0 left1A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_16_0 :A1_17_0 :A1_4_0 :A1_5_0 :A1_18_0 :A1_19_0 :A1_8_0 :A1_9_0 :A1_20_0 :A1_21_0 :A1_12_0 :A1_13_0 :A1_22_0 :A1_23_0" shape="56.80,223.20 63.20,223.20 63.48,220.14 64.31,217.64 65.70,215.70 67.64,214.31 70.14,213.48 73.20,213.20 73.20,206.80 70.14,206.52 67.64,205.69 65.70,204.30 64.31,202.36 63.48,199.86 63.20,196.80 56.80,196.80 56.52,199.86 55.69,202.36 54.30,204.30 52.36,205.69 49.86,206.52 46.80,206.80 46.80,213.20 49.86,213.48 52.36,214.31 54.30,215.70 55.69,217.64 56.52,220.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="60.00" y="360.00" incLanes="top0A2_0 B2A2_0 A1A2_0 left2A2_0" intLanes=":A2_0_0 :A2_1_0 :A2_16_0 :A2_17_0 :A2_4_0 :A2_5_0 :A2_18_0 :A2_19_0 :A2_8_0 :A2_9_0 :A2_20_0 :A2_21_0 :A2_12_0 :A2_13_0 :A2_22_0 :A2_23_0" shape="56.80,373.20 63.20,373.20 63.48,370.14 64.31,367.64 65.70,365.70 67.64,364.31 70.14,363.48 73.20,363.20 73.20,356.80 70.14,356.52 67.64,355.69 65.70,354.30 64.31,352.36 63.48,349.86 63.20,346.80 56.80,346.80 56.52,349.86 55.69,352.36 54.30,354.30 52.36,355.69 49.86,356.52 46.80,356.80 46.80,363.20 49.86,363.48 52.36,364.31 54.30,365.70 55.69,367.64 56.52,370.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="B0" type="traffic_light" x="210.00" y="60.00" incLanes="B1B0_0 C0B0_0 bottom1B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_16_0 :B0_17_0 :B0_4_0 :B0_5_0 :B0_18_0 :B0_19_0 :B0_8_0 :B0_9_0 :B0_20_0 :B0_21_0 :B0_12_0 :B0_13_0 :B0_22_0 :B0_23_0" shape="206.80,73.20 213.20,73.20 213.48,70.14 214.31,67.64 215.70,65.70 217.64,64.31 220.14,63.48 223.20,63.20 223.20,56.80 220.14,56.52 217.64,55.69 215.70,54.30 214.31,52.36 213.48,49.86 213.20,46.80 206.80,46.80 206.52,49.86 205.69,52.36 204.30,54.30 202.36,55.69 199.86,56.52 196.80,56.80 196.80,63.20 199.86,63.48 202.36,64.31 204.30,65.70 205.69,67.64 206.52,70.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="210.00" y="210.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_16_0 :B1_17_0 :B1_4_0 :B1_5_0 :B1_18_0 :B1_19_0 :B1_8_0 :B1_9_0 :B1_20_0 :B1_21_0 :B1_12_0 :B1_13_0 :B1_22_0 :B1_23_0" shape="206.80,223.20 213.20,223.20 213.48,220.14 214.31,217.64 215.70,215.70 217.64,214.31 220.14,213.48 223.20,213.20 223.20,206.80 220.14,206.52 217.64,205.69 215.70,204.30 214.31,202.36 213.48,199.86 213.20,196.80 206.80,196.80 206.52,199.86 205.69,202.36 204.30,204.30 202.36,205.69 199.86,206.52 196.80,206.80 196.80,213.20 199.86,213.48 202.36,214.31 204.30,215.70 205.69,217.64 206.52,220.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="210.00" y="360.00" incLanes="top1B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_16_0 :B2_17_0 :B2_4_0 :B2_5_0 :B2_18_0 :B2_19_0 :B2_8_0 :B2_9_0 :B2_20_0 :B2_21_0 :B2_12_0 :B2_13_0 :B2_22_0 :B2_23_0" shape="206.80,373.20 213.20,373.20 213.48,370.14 214.31,367.64 215.70,365.70 217.64,364.31 220.14,363.48 223.20,363.20 223.20,356.80 220.14,356.52 217.64,355.69 215.70,354.30 214.31,352.36 213.48,349.86 213.20,346.80 206.80,346.80 206.52,349.86 205.69,352.36 204.30,354.30 202.36,355.69 199.86,356.52 196.80,356.80 196.80,363.20 199.86,363.48 202.36,364.31 204.30,365.70 205.69,367.64 206.52,370.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light" x="360.00" y="60.00" incLanes="C1C0_0 right0C0_0 bottom2C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_16_0 :C0_17_0 :C0_4_0 :C0_5_0 :C0_18_0 :C0_19_0 :C0_8_0 :C0_9_0 :C0_20_0 :C0_21_0 :C0_12_0 :C0_13_0 :C0_22_0 :C0_23_0" shape="356.80,73.20 363.20,73.20 363.48,70.14 364.31,67.64 365.70,65.70 367.64,64.31 370.14,63.48 373.20,63.20 373.20,56.80 370.14,56.52 367.64,55.69 365.70,54.30 364.31,52.36 363.48,49.86 363.20,46.80 356.80,46.80 356.52,49.86 355.69,52.36 354.30,54.30 352.36,55.69 349.86,56.52 346.80,56.80 346.80,63.20 349.86,63.48 352.36,64.31 354.30,65.70 355.69,67.64 356.52,70.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="360.00" y="210.00" incLanes="C2C1_0 right1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_16_0 :C1_17_0 :C1_4_0 :C1_5_0 :C1_18_0 :C1_19_0 :C1_8_0 :C1_9_0 :C1_20_0 :C1_21_0 :C1_12_0 :C1_13_0 :C1_22_0 :C1_23_0" shape="356.80,223.20 363.20,223.20 363.48,220.14 364.31,217.64 365.70,215.70 367.64,214.31 370.14,213.48 373.20,213.20 373.20,206.80 370.14,206.52 367.64,205.69 365.70,204.30 364.31,202.36 363.48,199.86 363.20,196.80 356.80,196.80 356.52,199.86 355.69,202.36 354.30,204.30 352.36,205.69 349.86,206.52 346.80,206.80 346.80,213.20 349.86,213.48 352.36,214.31 354.30,215.70 355.69,217.64 356.52,220.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="360.00" y="360.00" incLanes="top2C2_0 right2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_16_0 :C2_17_0 :C2_4_0 :C2_5_0 :C2_18_0 :C2_19_0 :C2_8_0 :C2_9_0 :C2_20_0 :C2_21_0 :C2_12_0 :C2_13_0 :C2_22_0 :C2_23_0" shape="356.80,373.20 363.20,373.20 363.48,370.14 364.31,367.64 365.70,365.70 367.64,364.31 370.14,363.48 373.20,363.20 373.20,356.80 370.14,356.52 367.64,355.69 365.70,354.30 364.31,352.36 363.48,349.86 363.20,346.80 356.80,346.80 356.52,349.86 355.69,352.36 354.30,354.30 352.36,355.69 349.86,356.52 346.80,356.80 346.80,363.20 349.86,363.48 352.36,364.31 354.30,365.70 355.69,367.64 356.52,370.14" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0100000001000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0100001101000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0100000001000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0100000001000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="bottom0" type="priority" x="60.00" y="0.00" incLanes="A0bottom0_0" intLanes=":bottom0_0_0" shape="60.00,0.00 56.80,0.00 60.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom1" type="priority" x="210.00" y="0.00" incLanes="B0bottom1_0" intLanes=":bottom1_0_0" shape="210.00,0.00 206.80,0.00 210.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom2" type="priority" x="360.00" y="0.00" incLanes="C0bottom2_0" intLanes=":bottom2_0_0" shape="360.00,0.00 356.80,0.00 360.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left0" type="priority" x="0.00" y="60.00" incLanes="A0left0_0" intLanes=":left0_0_0" shape="0.00,60.00 0.00,63.20 0.00,60.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left1" type="priority" x="0.00" y="210.00" incLanes="A1left1_0" intLanes=":left1_0_0" shape="0.00,210.00 0.00,213.20 0.00,210.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left2" type="priority" x="0.00" y="360.00" incLanes="A2left2_0" intLanes=":left2_0_0" shape="0.00,360.00 0.00,363.20 0.00,360.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right0" type="priority" x="420.00" y="60.00" incLanes="C0right0_0" intLanes=":right0_0_0" shape="420.00,60.00 420.00,56.80 420.00,60.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right1" type="priority" x="420.00" y="210.00" incLanes="C1right1_0" intLanes=":right1_0_0" shape="420.00,210.00 420.00,206.80 420.00,210.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right2" type="priority" x="420.00" y="360.00" incLanes="C2right2_0" intLanes=":right2_0_0" shape="420.00,360.00 420.00,356.80 420.00,360.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top0" type="priority" x="60.00" y="420.00" incLanes="A2top0_0" intLanes=":top0_0_0" shape="60.00,420.00 63.20,420.00 60.00,420.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top1" type="priority" x="210.00" y="420.00" incLanes="B2top1_0" intLanes=":top1_0_0" shape="210.00,420.00 213.20,420.00 210.00,420.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top2" type="priority" x="360.00" y="420.00" incLanes="C2top2_0" intLanes=":top2_0_0" shape="360.00,420.00 363.20,420.00 360.00,420.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":A0_16_0" type="internal" x="59.11" y="68.24" incLanes=":A0_2_0 bottom0A0_0" intLanes=":A0_5_0 :A0_6_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_13_0 :A0_14_0"/>
    <junction id=":A0_17_0" type="internal" x="59.20" y="72.00" incLanes=":A0_3_0 B0A0_0 bottom0A0_0 left0A0_0" intLanes=":A0_4_0 :A0_9_0 :A0_14_0"/>
    <junction id=":A0_18_0" type="internal" x="68.24" y="60.89" incLanes=":A0_6_0 left0A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_9_0 :A0_10_0 :A0_11_0 :A0_12_0 :A0_13_0"/>
    <junction id=":A0_19_0" type="internal" x="72.00" y="60.80" incLanes=":A0_7_0 A1A0_0 bottom0A0_0 left0A0_0" intLanes=":A0_2_0 :A0_8_0 :A0_13_0"/>
    <junction id=":A0_20_0" type="internal" x="60.89" y="51.76" incLanes=":A0_10_0 A1A0_0" intLanes=":A0_0_0 :A0_1_0 :A0_5_0 :A0_6_0 :A0_13_0 :A0_14_0 :A0_15_0"/>
    <junction id=":A0_21_0" type="internal" x="60.80" y="48.00" incLanes=":A0_11_0 A1A0_0 B0A0_0 left0A0_0" intLanes=":A0_1_0 :A0_6_0 :A0_12_0"/>
    <junction id=":A0_22_0" type="internal" x="51.76" y="59.11" incLanes=":A0_14_0 B0A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_5_0 :A0_9_0 :A0_10_0"/>
    <junction id=":A0_23_0" type="internal" x="48.00" y="59.20" incLanes=":A0_15_0 A1A0_0 B0A0_0 bottom0A0_0" intLanes=":A0_0_0 :A0_5_0 :A0_10_0"/>
    <junction id=":A1_16_0" type="internal" x="59.11" y="218.24" incLanes=":A1_2_0 A0A1_0" intLanes=":A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_13_0 :A1_14_0"/>
    <junction id=":A1_17_0" type="internal" x="59.20" y="222.00" incLanes=":A1_3_0 A0A1_0 B1A1_0 left1A1_0" intLanes=":A1_4_0 :A1_9_0 :A1_14_0"/>
    <junction id=":A1_18_0" type="internal" x="68.24" y="210.89" incLanes=":A1_6_0 left1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0"/>
    <junction id=":A1_19_0" type="internal" x="72.00" y="210.80" incLanes=":A1_7_0 A0A1_0 A2A1_0 left1A1_0" intLanes=":A1_2_0 :A1_8_0 :A1_13_0"/>
    <junction id=":A1_20_0" type="internal" x="60.89" y="201.76" incLanes=":A1_10_0 A2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_5_0 :A1_6_0 :A1_13_0 :A1_14_0 :A1_15_0"/>
    <junction id=":A1_21_0" type="internal" x="60.80" y="198.00" incLanes=":A1_11_0 A2A1_0 B1A1_0 left1A1_0" intLanes=":A1_1_0 :A1_6_0 :A1_12_0"/>
    <junction id=":A1_22_0" type="internal" x="51.76" y="209.11" incLanes=":A1_14_0 B1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_9_0 :A1_10_0"/>
    <junction id=":A1_23_0" type="internal" x="48.00" y="209.20" incLanes=":A1_15_0 A0A1_0 A2A1_0 B1A1_0" intLanes=":A1_0_0 :A1_5_0 :A1_10_0"/>
    <junction id=":A2_16_0" type="internal" x="59.11" y="368.24" incLanes=":A2_2_0 A1A2_0" intLanes=":A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_13_0 :A2_14_0"/>
    <junction id=":A2_17_0" type="internal" x="59.20" y="372.00" incLanes=":A2_3_0 A1A2_0 B2A2_0 left2A2_0" intLanes=":A2_4_0 :A2_9_0 :A2_14_0"/>
    <junction id=":A2_18_0" type="internal" x="68.24" y="360.89" incLanes=":A2_6_0 left2A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_12_0 :A2_13_0"/>
    <junction id=":A2_19_0" type="internal" x="72.00" y="360.80" incLanes=":A2_7_0 A1A2_0 left2A2_0 top0A2_0" intLanes=":A2_2_0 :A2_8_0 :A2_13_0"/>
    <junction id=":A2_20_0" type="internal" x="60.89" y="351.76" incLanes=":A2_10_0 top0A2_0" intLanes=":A2_0_0 :A2_1_0 :A2_5_0 :A2_6_0 :A2_13_0 :A2_14_0 :A2_15_0"/>
    <junction id=":A2_21_0" type="internal" x="60.80" y="348.00" incLanes=":A2_11_0 B2A2_0 left2A2_0 top0A2_0" intLanes=":A2_1_0 :A2_6_0 :A2_12_0"/>
    <junction id=":A2_22_0" type="internal" x="51.76" y="359.11" incLanes=":A2_14_0 B2A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_5_0 :A2_9_0 :A2_10_0"/>
    <junction id=":A2_23_0" type="internal" x="48.00" y="359.20" incLanes=":A2_15_0 A1A2_0 B2A2_0 top0A2_0" intLanes=":A2_0_0 :A2_5_0 :A2_10_0"/>
    <junction id=":B0_16_0" type="internal" x="209.11" y="68.24" incLanes=":B0_2_0 bottom1B0_0" intLanes=":B0_5_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_13_0 :B0_14_0"/>
    <junction id=":B0_17_0" type="internal" x="209.20" y="72.00" incLanes=":B0_3_0 A0B0_0 C0B0_0 bottom1B0_0" intLanes=":B0_4_0 :B0_9_0 :B0_14_0"/>
    <junction id=":B0_18_0" type="internal" x="218.24" y="60.89" incLanes=":B0_6_0 A0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_12_0 :B0_13_0"/>
    <junction id=":B0_19_0" type="internal" x="222.00" y="60.80" incLanes=":B0_7_0 A0B0_0 B1B0_0 bottom1B0_0" intLanes=":B0_2_0 :B0_8_0 :B0_13_0"/>
    <junction id=":B0_20_0" type="internal" x="210.89" y="51.76" incLanes=":B0_10_0 B1B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_5_0 :B0_6_0 :B0_13_0 :B0_14_0 :B0_15_0"/>
    <junction id=":B0_21_0" type="internal" x="210.80" y="48.00" incLanes=":B0_11_0 A0B0_0 B1B0_0 C0B0_0" intLanes=":B0_1_0 :B0_6_0 :B0_12_0"/>
    <junction id=":B0_22_0" type="internal" x="201.76" y="59.11" incLanes=":B0_14_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_9_0 :B0_10_0"/>
    <junction id=":B0_23_0" type="internal" x="198.00" y="59.20" incLanes=":B0_15_0 B1B0_0 C0B0_0 bottom1B0_0" intLanes=":B0_0_0 :B0_5_0 :B0_10_0"/>
    <junction id=":B1_16_0" type="internal" x="209.11" y="218.24" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_13_0 :B1_14_0"/>
    <junction id=":B1_17_0" type="internal" x="209.20" y="222.00" incLanes=":B1_3_0 A1B1_0 B0B1_0 C1B1_0" intLanes=":B1_4_0 :B1_9_0 :B1_14_0"/>
    <junction id=":B1_18_0" type="internal" x="218.24" y="210.89" incLanes=":B1_6_0 A1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0"/>
    <junction id=":B1_19_0" type="internal" x="222.00" y="210.80" incLanes=":B1_7_0 A1B1_0 B0B1_0 B2B1_0" intLanes=":B1_2_0 :B1_8_0 :B1_13_0"/>
    <junction id=":B1_20_0" type="internal" x="210.89" y="201.76" incLanes=":B1_10_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_5_0 :B1_6_0 :B1_13_0 :B1_14_0 :B1_15_0"/>
    <junction id=":B1_21_0" type="internal" x="210.80" y="198.00" incLanes=":B1_11_0 A1B1_0 B2B1_0 C1B1_0" intLanes=":B1_1_0 :B1_6_0 :B1_12_0"/>
    <junction id=":B1_22_0" type="internal" x="201.76" y="209.11" incLanes=":B1_14_0 C1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_9_0 :B1_10_0"/>
    <junction id=":B1_23_0" type="internal" x="198.00" y="209.20" incLanes=":B1_15_0 B0B1_0 B2B1_0 C1B1_0" intLanes=":B1_0_0 :B1_5_0 :B1_10_0"/>
    <junction id=":B2_16_0" type="internal" x="209.11" y="368.24" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_13_0 :B2_14_0"/>
    <junction id=":B2_17_0" type="internal" x="209.20" y="372.00" incLanes=":B2_3_0 A2B2_0 B1B2_0 C2B2_0" intLanes=":B2_4_0 :B2_9_0 :B2_14_0"/>
    <junction id=":B2_18_0" type="internal" x="218.24" y="360.89" incLanes=":B2_6_0 A2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_12_0 :B2_13_0"/>
    <junction id=":B2_19_0" type="internal" x="222.00" y="360.80" incLanes=":B2_7_0 A2B2_0 B1B2_0 top1B2_0" intLanes=":B2_2_0 :B2_8_0 :B2_13_0"/>
    <junction id=":B2_20_0" type="internal" x="210.89" y="351.76" incLanes=":B2_10_0 top1B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_5_0 :B2_6_0 :B2_13_0 :B2_14_0 :B2_15_0"/>
    <junction id=":B2_21_0" type="internal" x="210.80" y="348.00" incLanes=":B2_11_0 A2B2_0 C2B2_0 top1B2_0" intLanes=":B2_1_0 :B2_6_0 :B2_12_0"/>
    <junction id=":B2_22_0" type="internal" x="201.76" y="359.11" incLanes=":B2_14_0 C2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_9_0 :B2_10_0"/>
    <junction id=":B2_23_0" type="internal" x="198.00" y="359.20" incLanes=":B2_15_0 B1B2_0 C2B2_0 top1B2_0" intLanes=":B2_0_0 :B2_5_0 :B2_10_0"/>
    <junction id=":C0_16_0" type="internal" x="359.11" y="68.24" incLanes=":C0_2_0 bottom2C0_0" intLanes=":C0_5_0 :C0_6_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_13_0 :C0_14_0"/>
    <junction id=":C0_17_0" type="internal" x="359.20" y="72.00" incLanes=":C0_3_0 B0C0_0 bottom2C0_0 right0C0_0" intLanes=":C0_4_0 :C0_9_0 :C0_14_0"/>
    <junction id=":C0_18_0" type="internal" x="368.24" y="60.89" incLanes=":C0_6_0 B0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_9_0 :C0_10_0 :C0_11_0 :C0_12_0 :C0_13_0"/>
    <junction id=":C0_19_0" type="internal" x="372.00" y="60.80" incLanes=":C0_7_0 B0C0_0 C1C0_0 bottom2C0_0" intLanes=":C0_2_0 :C0_8_0 :C0_13_0"/>
    <junction id=":C0_20_0" type="internal" x="360.89" y="51.76" incLanes=":C0_10_0 C1C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_5_0 :C0_6_0 :C0_13_0 :C0_14_0 :C0_15_0"/>
    <junction id=":C0_21_0" type="internal" x="360.80" y="48.00" incLanes=":C0_11_0 B0C0_0 C1C0_0 right0C0_0" intLanes=":C0_1_0 :C0_6_0 :C0_12_0"/>
    <junction id=":C0_22_0" type="internal" x="351.76" y="59.11" incLanes=":C0_14_0 right0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_9_0 :C0_10_0"/>
    <junction id=":C0_23_0" type="internal" x="348.00" y="59.20" incLanes=":C0_15_0 C1C0_0 bottom2C0_0 right0C0_0" intLanes=":C0_0_0 :C0_5_0 :C0_10_0"/>
    <junction id=":C1_16_0" type="internal" x="359.11" y="218.24" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_13_0 :C1_14_0"/>
    <junction id=":C1_17_0" type="internal" x="359.20" y="222.00" incLanes=":C1_3_0 B1C1_0 C0C1_0 right1C1_0" intLanes=":C1_4_0 :C1_9_0 :C1_14_0"/>
    <junction id=":C1_18_0" type="internal" x="368.24" y="210.89" incLanes=":C1_6_0 B1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_19_0" type="internal" x="372.00" y="210.80" incLanes=":C1_7_0 B1C1_0 C0C1_0 C2C1_0" intLanes=":C1_2_0 :C1_8_0 :C1_13_0"/>
    <junction id=":C1_20_0" type="internal" x="360.89" y="201.76" incLanes=":C1_10_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_5_0 :C1_6_0 :C1_13_0 :C1_14_0 :C1_15_0"/>
    <junction id=":C1_21_0" type="internal" x="360.80" y="198.00" incLanes=":C1_11_0 B1C1_0 C2C1_0 right1C1_0" intLanes=":C1_1_0 :C1_6_0 :C1_12_0"/>
    <junction id=":C1_22_0" type="internal" x="351.76" y="209.11" incLanes=":C1_14_0 right1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_9_0 :C1_10_0"/>
    <junction id=":C1_23_0" type="internal" x="348.00" y="209.20" incLanes=":C1_15_0 C0C1_0 C2C1_0 right1C1_0" intLanes=":C1_0_0 :C1_5_0 :C1_10_0"/>
    <junction id=":C2_16_0" type="internal" x="359.11" y="368.24" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_13_0 :C2_14_0"/>
    <junction id=":C2_17_0" type="internal" x="359.20" y="372.00" incLanes=":C2_3_0 B2C2_0 C1C2_0 right2C2_0" intLanes=":C2_4_0 :C2_9_0 :C2_14_0"/>
    <junction id=":C2_18_0" type="internal" x="368.24" y="360.89" incLanes=":C2_6_0 B2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_19_0" type="internal" x="372.00" y="360.80" incLanes=":C2_7_0 B2C2_0 C1C2_0 top2C2_0" intLanes=":C2_2_0 :C2_8_0 :C2_13_0"/>
    <junction id=":C2_20_0" type="internal" x="360.89" y="351.76" incLanes=":C2_10_0 top2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_5_0 :C2_6_0 :C2_13_0 :C2_14_0 :C2_15_0"/>
    <junction id=":C2_21_0" type="internal" x="360.80" y="348.00" incLanes=":C2_11_0 B2C2_0 right2C2_0 top2C2_0" intLanes=":C2_1_0 :C2_6_0 :C2_12_0"/>
    <junction id=":C2_22_0" type="internal" x="351.76" y="359.11" incLanes=":C2_14_0 right2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_9_0 :C2_10_0"/>
    <junction id=":C2_23_0" type="internal" x="348.00" y="359.20" incLanes=":C2_15_0 C1C2_0 right2C2_0 top2C2_0" intLanes=":C2_0_0 :C2_5_0 :C2_10_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1" to="A1left1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="l" state="o"/>
    <connection from="A0A1" to="A1A0" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="t" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_14_0" tl="B0" linkIndex="14" dir="l" state="o"/>
    <connection from="A0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_15_0" tl="B0" linkIndex="15" dir="t" state="o"/>
    <connection from="A0bottom0" to="bottom0A0" fromLane="0" toLane="0" via=":bottom0_0_0" dir="t" state="M"/>
    <connection from="A0left0" to="left0A0" fromLane="0" toLane="0" via=":left0_0_0" dir="t" state="M"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="l" state="o"/>
    <connection from="A1A0" to="A0A1" fromLane="0" toLane="0" via=":A0_3_0" tl="A0" linkIndex="3" dir="t" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1A2" to="A2top0" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1A2" to="A2left2" fromLane="0" toLane="0" via=":A2_10_0" tl="A2" linkIndex="10" dir="l" state="o"/>
    <connection from="A1A2" to="A2A1" fromLane="0" toLane="0" via=":A2_11_0" tl="A2" linkIndex="11" dir="t" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_14_0" tl="B1" linkIndex="14" dir="l" state="o"/>
    <connection from="A1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_15_0" tl="B1" linkIndex="15" dir="t" state="o"/>
    <connection from="A1left1" to="left1A1" fromLane="0" toLane="0" via=":left1_0_0" dir="t" state="M"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="t" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2top1" fromLane="0" toLane="0" via=":B2_14_0" tl="B2" linkIndex="14" dir="l" state="o"/>
    <connection from="A2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_15_0" tl="B2" linkIndex="15" dir="t" state="o"/>
    <connection from="A2left2" to="left2A2" fromLane="0" toLane="0" via=":left2_0_0" dir="t" state="M"/>
    <connection from="A2top0" to="top0A2" fromLane="0" toLane="0" via=":top0_0_0" dir="t" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="l" state="o"/>
    <connection from="B0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_7_0" tl="A0" linkIndex="7" dir="t" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="l" state="o"/>
    <connection from="B0B1" to="B1B0" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="t" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0" to="C0right0" fromLane="0" toLane="0" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_14_0" tl="C0" linkIndex="14" dir="l" state="o"/>
    <connection from="B0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_15_0" tl="C0" linkIndex="15" dir="t" state="o"/>
    <connection from="B0bottom1" to="bottom1B0" fromLane="0" toLane="0" via=":bottom1_0_0" dir="t" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="l" state="o"/>
    <connection from="B1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="t" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="t" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2top1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="l" state="o"/>
    <connection from="B1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="t" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1right1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_14_0" tl="C1" linkIndex="14" dir="l" state="o"/>
    <connection from="B1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_15_0" tl="C1" linkIndex="15" dir="t" state="o"/>
    <connection from="B2A2" to="A2top0" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="l" state="o"/>
    <connection from="B2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="t" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="t" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2right2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2top2" fromLane="0" toLane="0" via=":C2_14_0" tl="C2" linkIndex="14" dir="l" state="o"/>
    <connection from="B2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_15_0" tl="C2" linkIndex="15" dir="t" state="o"/>
    <connection from="B2top1" to="top1B2" fromLane="0" toLane="0" via=":top1_0_0" dir="t" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="l" state="o"/>
    <connection from="C0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_7_0" tl="B0" linkIndex="7" dir="t" state="o"/>
    <connection from="C0C1" to="C1right1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="l" state="o"/>
    <connection from="C0C1" to="C1C0" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="t" state="o"/>
    <connection from="C0bottom2" to="bottom2C0" fromLane="0" toLane="0" via=":bottom2_0_0" dir="t" state="M"/>
    <connection from="C0right0" to="right0C0" fromLane="0" toLane="0" via=":right0_0_0" dir="t" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="C1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="t" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0" to="C0right0" fromLane="0" toLane="0" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="t" state="o"/>
    <connection from="C1C2" to="C2right2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2top2" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="l" state="o"/>
    <connection from="C1C2" to="C2C1" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="t" state="o"/>
    <connection from="C1right1" to="right1C1" fromLane="0" toLane="0" via=":right1_0_0" dir="t" state="M"/>
    <connection from="C2B2" to="B2top1" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="l" state="o"/>
    <connection from="C2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="t" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1right1" fromLane="0" toLane="0" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="t" state="o"/>
    <connection from="C2right2" to="right2C2" fromLane="0" toLane="0" via=":right2_0_0" dir="t" state="M"/>
    <connection from="C2top2" to="top2C2" fromLane="0" toLane="0" via=":top2_0_0" dir="t" state="M"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="t" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_11_0" tl="B0" linkIndex="11" dir="t" state="o"/>
    <connection from="bottom2C0" to="C0right0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0B0" fromLane="0" toLane="0" via=":C0_10_0" tl="C0" linkIndex="10" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_11_0" tl="C0" linkIndex="11" dir="t" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_14_0" tl="A0" linkIndex="14" dir="l" state="o"/>
    <connection from="left0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_15_0" tl="A0" linkIndex="15" dir="t" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="l" state="o"/>
    <connection from="left1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="t" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="left2A2" to="A2top0" fromLane="0" toLane="0" via=":A2_14_0" tl="A2" linkIndex="14" dir="l" state="o"/>
    <connection from="left2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_15_0" tl="A2" linkIndex="15" dir="t" state="o"/>
    <connection from="right0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="l" state="o"/>
    <connection from="right0C0" to="C0right0" fromLane="0" toLane="0" via=":C0_7_0" tl="C0" linkIndex="7" dir="t" state="o"/>
    <connection from="right1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="right1C1" to="C1right1" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="t" state="o"/>
    <connection from="right2C2" to="C2top2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="right2C2" to="C2right2" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="t" state="o"/>
    <connection from="top0A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="top0A2" to="A2top0" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="t" state="o"/>
    <connection from="top1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="top1B2" to="B2top1" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="t" state="o"/>
    <connection from="top2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C2" to="C2right2" fromLane="0" toLane="0" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="top2C2" to="C2top2" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="t" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="0" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="0" via=":A0_17_0" dir="t" state="m"/>
    <connection from=":A0_17" to="A0A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_6" to="A0bottom0" fromLane="0" toLane="0" via=":A0_18_0" dir="l" state="m"/>
    <connection from=":A0_18" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_7" to="A0B0" fromLane="0" toLane="0" via=":A0_19_0" dir="t" state="m"/>
    <connection from=":A0_19" to="A0B0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_10" to="A0left0" fromLane="0" toLane="0" via=":A0_20_0" dir="l" state="m"/>
    <connection from=":A0_20" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_11" to="A0bottom0" fromLane="0" toLane="0" via=":A0_21_0" dir="t" state="m"/>
    <connection from=":A0_21" to="A0bottom0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_14" to="A0A1" fromLane="0" toLane="0" via=":A0_22_0" dir="l" state="m"/>
    <connection from=":A0_22" to="A0A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_15" to="A0left0" fromLane="0" toLane="0" via=":A0_23_0" dir="t" state="m"/>
    <connection from=":A0_23" to="A0left0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" via=":A1_17_0" dir="t" state="m"/>
    <connection from=":A1_17" to="A1A2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="0" toLane="0" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="0" via=":A1_19_0" dir="t" state="m"/>
    <connection from=":A1_19" to="A1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_10" to="A1left1" fromLane="0" toLane="0" via=":A1_20_0" dir="l" state="m"/>
    <connection from=":A1_20" to="A1left1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="0" via=":A1_21_0" dir="t" state="m"/>
    <connection from=":A1_21" to="A1A0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1A2" fromLane="0" toLane="0" via=":A1_22_0" dir="l" state="m"/>
    <connection from=":A1_22" to="A1A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_15" to="A1left1" fromLane="0" toLane="0" via=":A1_23_0" dir="t" state="m"/>
    <connection from=":A1_23" to="A1left1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_3" to="A2top0" fromLane="0" toLane="0" via=":A2_17_0" dir="t" state="m"/>
    <connection from=":A2_17" to="A2top0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_4" to="A2top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_6" to="A2A1" fromLane="0" toLane="0" via=":A2_18_0" dir="l" state="m"/>
    <connection from=":A2_18" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="0" via=":A2_19_0" dir="t" state="m"/>
    <connection from=":A2_19" to="A2B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_10" to="A2left2" fromLane="0" toLane="0" via=":A2_20_0" dir="l" state="m"/>
    <connection from=":A2_20" to="A2left2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="0" via=":A2_21_0" dir="t" state="m"/>
    <connection from=":A2_21" to="A2A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_14" to="A2top0" fromLane="0" toLane="0" via=":A2_22_0" dir="l" state="m"/>
    <connection from=":A2_22" to="A2top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_15" to="A2left2" fromLane="0" toLane="0" via=":A2_23_0" dir="t" state="m"/>
    <connection from=":A2_23" to="A2left2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="0" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" via=":B0_17_0" dir="t" state="m"/>
    <connection from=":B0_17" to="B0B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0bottom1" fromLane="0" toLane="0" via=":B0_18_0" dir="l" state="m"/>
    <connection from=":B0_18" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="0" via=":B0_19_0" dir="t" state="m"/>
    <connection from=":B0_19" to="B0C0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_10" to="B0A0" fromLane="0" toLane="0" via=":B0_20_0" dir="l" state="m"/>
    <connection from=":B0_20" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_11" to="B0bottom1" fromLane="0" toLane="0" via=":B0_21_0" dir="t" state="m"/>
    <connection from=":B0_21" to="B0bottom1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_14" to="B0B1" fromLane="0" toLane="0" via=":B0_22_0" dir="l" state="m"/>
    <connection from=":B0_22" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_15" to="B0A0" fromLane="0" toLane="0" via=":B0_23_0" dir="t" state="m"/>
    <connection from=":B0_23" to="B0A0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" via=":B1_17_0" dir="t" state="m"/>
    <connection from=":B1_17" to="B1B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1B0" fromLane="0" toLane="0" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" via=":B1_19_0" dir="t" state="m"/>
    <connection from=":B1_19" to="B1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_10" to="B1A1" fromLane="0" toLane="0" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_11" to="B1B0" fromLane="0" toLane="0" via=":B1_21_0" dir="t" state="m"/>
    <connection from=":B1_21" to="B1B0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="0" via=":B1_22_0" dir="l" state="m"/>
    <connection from=":B1_22" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_15" to="B1A1" fromLane="0" toLane="0" via=":B1_23_0" dir="t" state="m"/>
    <connection from=":B1_23" to="B1A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2top1" fromLane="0" toLane="0" via=":B2_17_0" dir="t" state="m"/>
    <connection from=":B2_17" to="B2top1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_4" to="B2top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" via=":B2_19_0" dir="t" state="m"/>
    <connection from=":B2_19" to="B2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_10" to="B2A2" fromLane="0" toLane="0" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_11" to="B2B1" fromLane="0" toLane="0" via=":B2_21_0" dir="t" state="m"/>
    <connection from=":B2_21" to="B2B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_14" to="B2top1" fromLane="0" toLane="0" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_15" to="B2A2" fromLane="0" toLane="0" via=":B2_23_0" dir="t" state="m"/>
    <connection from=":B2_23" to="B2A2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0right0" fromLane="0" toLane="0" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" via=":C0_17_0" dir="t" state="m"/>
    <connection from=":C0_17" to="C0C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0bottom2" fromLane="0" toLane="0" via=":C0_18_0" dir="l" state="m"/>
    <connection from=":C0_18" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_7" to="C0right0" fromLane="0" toLane="0" via=":C0_19_0" dir="t" state="m"/>
    <connection from=":C0_19" to="C0right0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_8" to="C0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_10" to="C0B0" fromLane="0" toLane="0" via=":C0_20_0" dir="l" state="m"/>
    <connection from=":C0_20" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_11" to="C0bottom2" fromLane="0" toLane="0" via=":C0_21_0" dir="t" state="m"/>
    <connection from=":C0_21" to="C0bottom2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_14" to="C0C1" fromLane="0" toLane="0" via=":C0_22_0" dir="l" state="m"/>
    <connection from=":C0_22" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_15" to="C0B0" fromLane="0" toLane="0" via=":C0_23_0" dir="t" state="m"/>
    <connection from=":C0_23" to="C0B0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1right1" fromLane="0" toLane="0" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1right1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" via=":C1_17_0" dir="t" state="m"/>
    <connection from=":C1_17" to="C1C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="0" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_7" to="C1right1" fromLane="0" toLane="0" via=":C1_19_0" dir="t" state="m"/>
    <connection from=":C1_19" to="C1right1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_8" to="C1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_10" to="C1B1" fromLane="0" toLane="0" via=":C1_20_0" dir="l" state="m"/>
    <connection from=":C1_20" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_11" to="C1C0" fromLane="0" toLane="0" via=":C1_21_0" dir="t" state="m"/>
    <connection from=":C1_21" to="C1C0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_14" to="C1C2" fromLane="0" toLane="0" via=":C1_22_0" dir="l" state="m"/>
    <connection from=":C1_22" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_15" to="C1B1" fromLane="0" toLane="0" via=":C1_23_0" dir="t" state="m"/>
    <connection from=":C1_23" to="C1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2right2" fromLane="0" toLane="0" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2right2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2top2" fromLane="0" toLane="0" via=":C2_17_0" dir="t" state="m"/>
    <connection from=":C2_17" to="C2top2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_4" to="C2top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="0" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_7" to="C2right2" fromLane="0" toLane="0" via=":C2_19_0" dir="t" state="m"/>
    <connection from=":C2_19" to="C2right2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_8" to="C2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_10" to="C2B2" fromLane="0" toLane="0" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_11" to="C2C1" fromLane="0" toLane="0" via=":C2_21_0" dir="t" state="m"/>
    <connection from=":C2_21" to="C2C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_14" to="C2top2" fromLane="0" toLane="0" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_15" to="C2B2" fromLane="0" toLane="0" via=":C2_23_0" dir="t" state="m"/>
    <connection from=":C2_23" to="C2B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":bottom0_0" to="bottom0A0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":bottom1_0" to="bottom1B0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":bottom2_0" to="bottom2C0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":left0_0" to="left0A0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":left1_0" to="left1A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":left2_0" to="left2A2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":right0_0" to="right0C0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":right1_0" to="right1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":right2_0" to="right2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":top0_0" to="top0A2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":top1_0" to="top1B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":top2_0" to="top2C2" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
