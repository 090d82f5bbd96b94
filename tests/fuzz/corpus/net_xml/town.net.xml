<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-391189.10,-5819829.00" convBoundary="0.00,0.00,511.80,511.10" origBoundary="13.396309,52.517754,13.403838,52.522336" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="0"/>
    <type id="highway.living_street" priority="2" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="5.56" allow="pedestrian bicycle" oneway="0" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.primary_link" priority="7" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.raceway" priority="15" numLanes="2" speed="83.33" allow="vip" oneway="0"/>
    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="0"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" allow="pedestrian motorcycle moped bicycle" oneway="0"/>
    <type id="highway.trunk" priority="13" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.trunk_link" priority="8" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unclassified" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="railway.highspeed" priority="21" numLanes="1" speed="69.44" allow="rail_fast" oneway="1"/>
    <type id="railway.light_rail" priority="19" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="16" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="20" numLanes="1" speed="44.44" allow="rail" oneway="1"/>
    <type id="railway.subway" priority="18" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="17" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":1001_0" function="internal">
        <lane id=":1001_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.72" length="7.74" shape="278.59,255.15 277.12,255.40 275.65,256.25 274.17,257.68 272.70,259.70"/>
        <lane id=":1001_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.58" length="12.24" shape="278.69,251.96 276.32,252.34 273.97,253.66 271.63,255.89 269.31,259.05"/>
    </edge>
    <edge id=":1001_2" function="internal">
        <lane id=":1001_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.53" length="8.27" shape="272.40,240.86 274.02,242.88 275.64,244.33 277.26,245.23 278.88,245.56"/>
        <lane id=":1001_2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.41" length="10.20" shape="272.40,240.86 273.50,242.43 275.43,245.10 277.45,247.62 278.78,248.76"/>
    </edge>
    <edge id=":1001_4" function="internal">
        <lane id=":1001_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="19.32" shape="272.40,240.86 274.84,245.48 275.70,250.16 274.99,254.90 272.70,259.70"/>
        <lane id=":1001_4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="19.32" shape="269.05,241.65 271.30,245.92 272.09,250.24 271.43,254.62 269.31,259.05"/>
    </edge>
    <edge id=":1005_0" function="internal">
        <lane id=":1005_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.12" length="8.66" shape="257.62,272.92 255.55,273.69 254.03,275.00 253.06,276.82 252.63,279.17"/>
    </edge>
    <edge id=":1005_1" function="internal">
        <lane id=":1005_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.33" shape="257.62,272.92 253.86,273.69 251.23,273.95 248.59,273.74 244.81,273.11"/>
        <lane id=":1005_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.33" shape="256.93,269.79 253.54,270.49 251.16,270.72 248.78,270.53 245.36,269.96"/>
    </edge>
    <edge id=":1005_3" function="internal">
        <lane id=":1005_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="8.32" shape="249.43,278.97 249.26,276.73 248.43,275.01 246.95,273.80 244.81,273.11"/>
    </edge>
    <edge id=":1009_0" function="internal">
        <lane id=":1009_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.26" length="8.86" shape="228.64,257.36 227.85,255.28 226.52,253.73 224.65,252.71 222.24,252.22"/>
    </edge>
    <edge id=":1009_1" function="internal">
        <lane id=":1009_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.46" shape="228.64,257.36 227.86,253.57 227.60,250.92 227.82,248.25 228.46,244.43"/>
        <lane id=":1009_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.46" shape="231.77,256.67 231.06,253.25 230.83,250.84 231.03,248.43 231.61,244.98"/>
    </edge>
    <edge id=":1009_3" function="internal">
        <lane id=":1009_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.43" shape="222.50,249.03 224.77,248.90 226.53,248.09 227.76,246.60 228.46,244.43"/>
    </edge>
    <edge id=":1013_0" function="internal">
        <lane id=":1013_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.44" shape="252.58,222.28 252.71,224.56 253.52,226.31 255.02,227.54 257.19,228.25"/>
    </edge>
    <edge id=":1013_1" function="internal">
        <lane id=":1013_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.26" length="8.88" shape="244.23,228.43 246.33,227.63 247.88,226.30 248.90,224.43 249.39,222.02"/>
    </edge>
    <edge id=":1013_2" function="internal">
        <lane id=":1013_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.48" shape="244.23,228.43 248.03,227.65 250.69,227.39 253.37,227.61 257.19,228.25"/>
        <lane id=":1013_2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.48" shape="244.93,231.55 248.36,230.85 250.76,230.62 253.18,230.82 256.64,231.40"/>
    </edge>
    <edge id=":1018_0" function="internal">
        <lane id=":1018_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.74" length="11.71" shape="395.63,260.71 393.19,260.98 390.91,262.19 388.78,264.33 386.81,267.40"/>
    </edge>
    <edge id=":1018_1" function="internal">
        <lane id=":1018_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.14" shape="395.63,260.71 380.55,259.80"/>
        <lane id=":1018_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.14" shape="395.88,257.52 380.72,256.60"/>
    </edge>
    <edge id=":1018_3" function="internal">
        <lane id=":1018_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.30" shape="381.06,250.21 396.37,251.14"/>
        <lane id=":1018_3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.30" shape="380.89,253.41 396.13,254.33"/>
    </edge>
    <edge id=":1018_5" function="internal">
        <lane id=":1018_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.17" length="4.70" shape="380.89,253.41 385.49,254.40"/>
    </edge>
    <edge id=":1018_8" function="internal">
        <lane id=":1018_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.17" length="15.13" shape="385.49,254.40 386.15,254.54 388.89,257.25 389.11,261.54 386.81,267.40"/>
    </edge>
    <edge id=":1018_6" function="internal">
        <lane id=":1018_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.76" length="9.16" shape="383.99,265.89 384.93,263.35 384.67,261.49 383.21,260.31 380.55,259.80"/>
    </edge>
    <edge id=":1018_7" function="internal">
        <lane id=":1018_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.59" length="17.51" shape="383.99,265.89 387.16,260.66 390.24,257.00 393.23,254.88 396.13,254.33"/>
    </edge>
    <edge id=":1021_0" function="internal">
        <lane id=":1021_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.99" length="9.85" shape="242.16,402.41 239.32,402.81 237.24,403.88 235.91,405.61 235.35,408.00"/>
    </edge>
    <edge id=":1021_1" function="internal">
        <lane id=":1021_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.69" length="15.00" shape="242.16,402.41 237.96,401.90 235.20,400.15 233.89,397.15 234.03,392.92"/>
    </edge>
    <edge id=":1021_2" function="internal">
        <lane id=":1021_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.12" length="9.06" shape="237.18,393.48 237.10,396.04 237.89,397.84 239.55,398.90 242.09,399.21"/>
    </edge>
    <edge id=":1021_3" function="internal">
        <lane id=":1021_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.64" shape="237.18,393.48 236.57,397.12 236.06,400.72 235.65,404.32 235.35,408.00"/>
    </edge>
    <edge id=":1021_4" function="internal">
        <lane id=":1021_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.98" shape="232.15,407.78 232.47,404.05 232.89,400.33 233.42,396.62 234.03,392.92"/>
    </edge>
    <edge id=":1021_5" function="internal">
        <lane id=":1021_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.41" length="3.98" shape="232.15,407.78 232.99,404.11 233.12,403.94"/>
    </edge>
    <edge id=":1021_6" function="internal">
        <lane id=":1021_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.41" length="10.69" shape="233.12,403.94 234.93,401.46 237.96,399.82 242.09,399.21"/>
    </edge>
    <edge id=":1024_0" function="internal">
        <lane id=":1024_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.15" shape="95.09,236.59 92.13,236.16 90.06,235.92 87.98,235.80 84.99,235.72"/>
    </edge>
    <edge id=":1024_1" function="internal">
        <lane id=":1024_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="2.41" shape="95.09,236.59 92.95,235.73 92.89,235.65"/>
    </edge>
    <edge id=":1024_4" function="internal">
        <lane id=":1024_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="8.85" shape="92.89,235.65 91.52,233.91 90.79,231.12 90.77,227.36"/>
    </edge>
    <edge id=":1024_2" function="internal">
        <lane id=":1024_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.67" shape="85.06,232.52 87.41,232.24 89.14,231.29 90.26,229.66 90.77,227.36"/>
    </edge>
    <edge id=":1024_3" function="internal">
        <lane id=":1024_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.56" shape="85.06,232.52 88.12,232.61 90.34,232.74 92.55,232.99 95.57,233.43"/>
    </edge>
    <edge id=":1027_0" function="internal">
        <lane id=":1027_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.22" shape="279.34,86.84 279.02,89.82 278.63,91.89 278.08,93.93 277.26,96.82"/>
    </edge>
    <edge id=":1027_1" function="internal">
        <lane id=":1027_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.24" length="8.55" shape="270.23,91.91 272.69,91.06 274.50,89.89 275.65,88.39 276.16,86.56"/>
    </edge>
    <edge id=":1027_2" function="internal">
        <lane id=":1027_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.25" length="11.46" shape="270.23,91.91 274.04,91.39 276.48,92.04 277.55,93.85 277.26,96.82"/>
    </edge>
    <edge id=":1027_3" function="internal">
        <lane id=":1027_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.64" shape="274.17,95.97 274.96,93.22 275.48,91.32 275.85,89.40 276.16,86.56"/>
    </edge>
    <edge id=":1029_0" function="internal">
        <lane id=":1029_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.63" length="6.83" shape="314.73,404.43 313.85,402.86 312.67,401.75 311.19,401.11 309.41,400.92"/>
    </edge>
    <edge id=":1029_1" function="internal">
        <lane id=":1029_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.41" shape="314.73,404.43 313.95,401.81 313.76,399.25 314.16,396.77 315.13,394.37"/>
    </edge>
    <edge id=":1029_2" function="internal">
        <lane id=":1029_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.61" shape="317.96,395.88 317.25,397.62 316.97,399.43 317.12,401.30 317.70,403.24"/>
    </edge>
    <edge id=":1029_3" function="internal">
        <lane id=":1029_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.43" shape="317.96,395.88 316.43,398.03 314.50,399.59 312.16,400.55 309.41,400.92"/>
    </edge>
    <edge id=":1029_4" function="internal">
        <lane id=":1029_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.29" length="7.04" shape="309.33,397.72 311.22,397.48 312.81,396.84 314.12,395.80 315.13,394.37"/>
    </edge>
    <edge id=":1029_5" function="internal">
        <lane id=":1029_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.16" length="10.73" shape="309.33,397.72 312.14,398.01 314.47,399.03 316.32,400.77 317.70,403.24"/>
    </edge>

    <edge id="-2002#0" from="1018" to="1001" name="Hauptstrasse" priority="12" type="highway.primary" shape="391.34,255.56 311.08,251.34 272.97,250.18">
        <lane id="-2002#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="102.11" shape="380.55,259.80 310.88,256.14 278.59,255.15"/>
        <lane id="-2002#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="102.11" shape="380.72,256.60 311.01,252.94 278.69,251.96"/>
    </edge>
    <edge id="-2002#1" from="1019" to="1018" name="Hauptstrasse" priority="12" type="highway.primary">
        <lane id="-2002#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.14" shape="511.43,269.68 395.63,260.71"/>
        <lane id="-2002#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.14" shape="511.67,266.49 395.88,257.52"/>
    </edge>
    <edge id="-2003#0" from="1021" to="1005" name="Nordallee" priority="11" type="highway.secondary" shape="234.22,400.98 248.48,320.69 251.42,272.65">
        <lane id="-2003#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.16" shape="234.03,392.92 246.89,320.50 249.43,278.97"/>
    </edge>
    <edge id="-2003#1" from="1022" to="1021" name="Nordallee" priority="11" type="highway.secondary">
        <lane id="-2003#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.46" shape="225.05,510.99 232.15,407.78"/>
    </edge>
    <edge id="-2004#0" from="1024" to="1009" name="Westring" priority="11" type="highway.secondary" shape="90.24,234.24 170.68,246.45 228.90,251.16">
        <lane id="-2004#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="127.96" shape="95.57,233.43 170.86,244.86 222.50,249.03"/>
    </edge>
    <edge id="-2004#1" from="1025" to="1024" name="Westring" priority="11" type="highway.secondary">
        <lane id="-2004#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="85.05" shape="0.04,230.65 85.06,232.52"/>
    </edge>
    <edge id="-2005#0" from="1027" to="1013" name="Suedweg" priority="10" type="highway.tertiary" shape="277.44,90.14 255.18,170.61 250.45,228.69">
        <lane id="-2005#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="128.41" shape="277.26,96.82 256.76,170.89 252.58,222.28"/>
    </edge>
    <edge id="-2005#1" from="1028" to="1027" name="Suedweg" priority="10" type="highway.tertiary">
        <lane id="-2005#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="87.04" shape="287.06,0.14 279.34,86.84"/>
    </edge>
    <edge id="-2006#0" from="1029" to="1021" name="Gartenstrasse" priority="3" type="highway.residential">
        <lane id="-2006#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="67.26" shape="309.41,400.92 242.16,402.41"/>
    </edge>
    <edge id="-2006#1" from="1018" to="1029" name="Gartenstrasse" priority="3" type="highway.residential">
        <lane id="-2006#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="145.76" shape="386.81,267.40 317.96,395.88"/>
    </edge>
    <edge id="-2008" from="1031" to="1029" name="Sackgasse" priority="3" type="highway.residential">
        <lane id="-2008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="80.42" shape="344.69,479.06 314.73,404.43"/>
    </edge>
    <edge id="2001#0" from="1001" to="1005" name="Marktkreisel" priority="12" type="highway.primary" spreadType="center" shape="272.97,250.18 271.48,258.63 266.87,265.86 259.82,270.79 251.42,272.65">
        <lane id="2001#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.90" shape="272.70,259.70 268.04,266.99 260.48,272.28 257.62,272.92"/>
        <lane id="2001#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.90" shape="269.31,259.05 265.69,264.73 259.16,269.30 256.93,269.79"/>
    </edge>
    <edge id="2001#1" from="1005" to="1009" name="Marktkreisel" priority="12" type="highway.primary" spreadType="center" shape="251.42,272.65 242.95,271.17 235.70,266.55 230.76,259.53 228.90,251.16">
        <lane id="2001#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="21.92" shape="244.81,273.11 242.36,272.69 234.57,267.73 229.27,260.19 228.64,257.36"/>
        <lane id="2001#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="21.92" shape="245.36,269.96 243.54,269.64 236.82,265.37 232.26,258.87 231.77,256.67"/>
    </edge>
    <edge id="2001#2" from="1009" to="1013" name="Marktkreisel" priority="12" type="highway.primary" spreadType="center" shape="228.90,251.16 230.39,242.71 235.01,235.48 242.05,230.55 250.45,228.69">
        <lane id="2001#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="21.79" shape="228.46,244.43 228.87,242.12 233.83,234.35 241.40,229.05 244.23,228.43"/>
        <lane id="2001#2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="21.79" shape="231.61,244.98 231.91,243.30 236.19,236.61 242.71,232.04 244.93,231.55"/>
    </edge>
    <edge id="2001#3" from="1013" to="1001" name="Marktkreisel" priority="12" type="highway.primary" spreadType="center" shape="250.45,228.69 258.92,230.17 266.18,234.79 271.11,241.81 272.97,250.18">
        <lane id="2001#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.54" shape="257.19,228.25 259.51,228.65 267.30,233.61 272.40,240.86"/>
        <lane id="2001#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.54" shape="256.64,231.40 258.33,231.69 265.05,235.97 269.05,241.65"/>
    </edge>
    <edge id="2002#0" from="1001" to="1018" name="Hauptstrasse" priority="12" type="highway.primary" shape="272.97,250.18 311.08,251.34 391.34,255.56">
        <lane id="2002#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="102.25" shape="278.88,245.56 311.28,246.54 381.06,250.21"/>
        <lane id="2002#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="102.25" shape="278.78,248.76 311.14,249.74 380.89,253.41"/>
    </edge>
    <edge id="2002#1" from="1018" to="1019" name="Hauptstrasse" priority="12" type="highway.primary">
        <lane id="2002#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.14" shape="396.37,251.14 512.17,260.10"/>
        <lane id="2002#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.14" shape="396.13,254.33 511.92,263.29"/>
    </edge>
    <edge id="2003#0" from="1005" to="1021" name="Nordallee" priority="11" type="highway.secondary" shape="251.42,272.65 248.48,320.69 234.22,400.98">
        <lane id="2003#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.53" shape="252.63,279.17 250.07,320.88 237.18,393.48"/>
    </edge>
    <edge id="2003#1" from="1021" to="1022" name="Nordallee" priority="11" type="highway.secondary">
        <lane id="2003#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.46" shape="235.35,408.00 228.24,511.21"/>
    </edge>
    <edge id="2004#0" from="1009" to="1024" name="Westring" priority="11" type="highway.secondary" shape="228.90,251.16 170.68,246.45 90.24,234.24">
        <lane id="2004#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="128.18" shape="222.24,252.22 170.49,248.04 95.09,236.59"/>
    </edge>
    <edge id="2004#1" from="1024" to="1025" name="Westring" priority="11" type="highway.secondary">
        <lane id="2004#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="85.05" shape="84.99,235.72 -0.04,233.85"/>
    </edge>
    <edge id="2005#0" from="1013" to="1027" name="Suedweg" priority="10" type="highway.tertiary" shape="250.45,228.69 255.18,170.61 277.44,90.14">
        <lane id="2005#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="129.01" shape="249.39,222.02 253.59,170.33 274.17,95.97"/>
    </edge>
    <edge id="2005#1" from="1027" to="1028" name="Suedweg" priority="10" type="highway.tertiary">
        <lane id="2005#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="87.04" shape="276.16,86.56 283.87,-0.14"/>
    </edge>
    <edge id="2006#0" from="1021" to="1029" name="Gartenstrasse" priority="3" type="highway.residential">
        <lane id="2006#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="67.26" shape="242.09,399.21 309.33,397.72"/>
    </edge>
    <edge id="2006#1" from="1029" to="1018" name="Gartenstrasse" priority="3" type="highway.residential">
        <lane id="2006#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="145.76" shape="315.13,394.37 383.99,265.89"/>
    </edge>
    <edge id="2007" from="1024" to="1027" name="Muehlgasse" priority="3" type="highway.residential" spreadType="center" shape="90.24,234.24 98.03,134.10 277.44,90.14">
        <lane id="2007_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="270.83" shape="90.77,227.36 98.03,134.10 270.23,91.91"/>
    </edge>
    <edge id="2008" from="1029" to="1031" name="Sackgasse" priority="3" type="highway.residential">
        <lane id="2008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="80.42" shape="317.70,403.24 347.66,477.87"/>
    </edge>

    <junction id="1001" type="priority" x="272.97" y="250.18" incLanes="-2002#0_0 -2002#0_1 2001#3_0 2001#3_1" intLanes=":1001_0_0 :1001_0_1 :1001_2_0 :1001_2_1 :1001_4_0 :1001_4_1" shape="278.54,256.75 278.93,243.96 277.30,243.54 276.50,243.05 275.69,242.38 274.89,241.53 274.07,240.46 267.37,242.05 268.96,244.77 269.94,247.52 270.29,250.28 270.02,253.08 269.13,255.89 267.62,258.73 274.39,260.02 275.80,258.18 276.49,257.54 277.18,257.09 277.86,256.83">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="1005" type="priority" x="251.42" y="272.65" incLanes="2001#0_0 2001#0_1 -2003#0_0" intLanes=":1005_0_0 :1005_1_0 :1005_1_1 :1005_3_0" shape="257.96,274.48 256.58,268.23 254.29,268.72 252.57,269.00 251.13,269.10 249.68,269.03 247.95,268.78 245.63,268.39 244.53,274.69 246.46,275.43 247.12,276.04 247.57,276.82 247.80,277.77 247.84,278.87 254.22,279.27 254.75,276.95 255.28,276.06 255.99,275.35 256.89,274.83">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="1009" type="priority" x="228.90" y="251.16" incLanes="2001#1_0 2001#1_1 -2004#0_0" intLanes=":1009_0_0 :1009_1_0 :1009_1_1 :1009_3_0" shape="227.08,257.71 233.33,256.32 232.83,254.01 232.54,252.26 232.45,250.81 232.53,249.35 232.78,247.60 233.19,245.26 226.89,244.15 226.13,246.11 225.51,246.76 224.71,247.20 223.75,247.43 222.63,247.44 222.11,253.82 224.52,254.40 225.44,254.96 226.18,255.70 226.72,256.62">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="1013" type="priority" x="250.45" y="228.69" incLanes="-2005#0_0 2001#2_0 2001#2_1" intLanes=":1013_0_0 :1013_1_0 :1013_2_0 :1013_2_1" shape="256.37,232.98 257.47,226.67 255.51,225.92 254.85,225.29 254.41,224.50 254.18,223.53 254.17,222.41 247.79,221.89 247.21,224.30 246.65,225.23 245.91,225.96 244.99,226.51 243.89,226.86 245.27,233.11 247.59,232.62 249.34,232.33 250.80,232.24 252.26,232.32 254.02,232.57">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1018" type="priority" x="391.34" y="255.56" incLanes="-2002#1_0 -2002#1_1 2002#0_0 2002#0_1 2006#1_0" intLanes=":1018_0_0 :1018_1_0 :1018_1_1 :1018_3_0 :1018_3_1 :1018_8_0 :1018_6_0 :1018_7_0" shape="395.51,262.30 396.50,249.54 381.14,248.61 380.47,261.40 382.48,261.91 382.99,262.44 383.18,263.15 383.04,264.05 382.58,265.13 388.22,268.16 389.34,266.28 390.49,264.77 391.69,263.61 392.92,262.82 394.20,262.38">
        <request index="0" response="00000000" foes="00100000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000111" foes="10000111" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="1019" type="dead_end" x="511.80" y="264.89" incLanes="2002#1_0 2002#1_1" intLanes="" shape="511.80,264.89 512.29,258.51 511.80,264.89"/>
    <junction id="1021" type="priority" x="234.22" y="400.98" incLanes="-2006#0_0 2003#0_0 -2003#1_0" intLanes=":1021_0_0 :1021_1_0 :1021_2_0 :1021_3_0 :1021_4_0 :1021_6_0" shape="242.20,404.01 242.06,397.61 239.91,397.22 239.23,396.69 238.81,395.94 238.65,394.96 238.76,393.76 232.46,392.64 231.89,395.82 231.49,398.17 231.20,400.12 230.99,402.07 230.79,404.45 230.56,407.67 236.94,408.11 237.65,405.88 238.39,405.09 239.40,404.51 240.67,404.15">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="1022" type="dead_end" x="226.65" y="511.10" incLanes="2003#1_0" intLanes="" shape="226.65,511.10 229.84,511.32 226.65,511.10"/>
    <junction id="1024" type="priority" x="90.24" y="234.24" incLanes="2004#0_0 -2004#1_0" intLanes=":1024_0_0 :1024_4_0 :1024_2_0 :1024_3_0" shape="94.85,238.17 95.81,231.85 93.77,231.11 93.08,230.47 92.62,229.66 92.38,228.66 92.37,227.48 89.18,227.23 88.59,229.32 88.01,230.04 87.23,230.55 86.26,230.84 85.10,230.92 84.96,237.32 87.07,237.37 88.64,237.43 89.92,237.51 91.21,237.65 92.76,237.86">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="1025" type="dead_end" x="0.00" y="232.25" incLanes="2004#1_0" intLanes="" shape="0.00,232.25 -0.07,235.45 0.00,232.25"/>
    <junction id="1027" type="priority" x="277.44" y="90.14" incLanes="-2005#1_0 2007_0 2005#0_0" intLanes=":1027_0_0 :1027_1_0 :1027_2_0 :1027_3_0" shape="280.94,86.98 274.56,86.42 273.93,88.12 273.26,88.83 272.36,89.43 271.22,89.94 269.85,90.36 270.61,93.47 272.07,93.39 272.51,93.64 272.74,94.09 272.79,94.72 272.63,95.54 278.80,97.25 279.41,95.10 279.87,93.50 280.22,92.18 280.49,90.84 280.71,89.21">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="1028" type="dead_end" x="285.46" y="0.00" incLanes="2005#1_0" intLanes="" shape="285.46,0.00 282.28,-0.28 285.46,0.00"/>
    <junction id="1029" type="right_before_left" x="314.35" y="399.21" incLanes="-2008_0 -2006#1_0 2006#0_0" intLanes=":1029_0_0 :1029_1_0 :1029_2_0 :1029_3_0 :1029_4_0 :1029_5_0" shape="313.24,405.03 319.18,402.64 318.62,400.53 318.58,399.52 318.68,398.53 318.95,397.57 319.37,396.63 313.72,393.61 312.65,394.97 311.96,395.46 311.18,395.81 310.29,396.03 309.30,396.12 309.44,402.52 311.09,402.77 311.78,403.11 312.36,403.61 312.85,404.24">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="1031" type="dead_end" x="346.17" y="478.47" incLanes="2008_0" intLanes="" shape="346.17,478.47 349.14,477.27 346.17,478.47"/>

    <junction id=":1018_8_0" type="internal" x="385.49" y="254.40" incLanes=":1018_5_0 -2002#1_0 -2002#1_1" intLanes=":1018_0_0 :1018_1_0 :1018_1_1 :1018_7_0"/>
    <junction id=":1021_6_0" type="internal" x="233.12" y="403.94" incLanes=":1021_5_0 2003#0_0" intLanes=":1021_1_0 :1021_2_0 :1021_3_0"/>
    <junction id=":1024_4_0" type="internal" x="92.89" y="235.65" incLanes=":1024_1_0 -2004#1_0" intLanes=":1024_2_0 :1024_3_0"/>

    <connection from="-2002#0" to="2001#0" fromLane="0" toLane="0" via=":1001_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-2002#0" to="2001#0" fromLane="1" toLane="1" via=":1001_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-2002#1" to="-2006#1" fromLane="0" toLane="0" via=":1018_0_0" dir="r" state="M"/>
    <connection from="-2002#1" to="-2002#0" fromLane="0" toLane="0" via=":1018_1_0" dir="s" state="M"/>
    <connection from="-2002#1" to="-2002#0" fromLane="1" toLane="1" via=":1018_1_1" dir="s" state="M"/>
    <connection from="-2003#0" to="2001#1" fromLane="0" toLane="0" via=":1005_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-2003#1" to="-2003#0" fromLane="0" toLane="0" via=":1021_4_0" dir="s" state="M"/>
    <connection from="-2003#1" to="2006#0" fromLane="0" toLane="0" via=":1021_5_0" dir="l" state="m"/>
    <connection from="-2004#0" to="2001#2" fromLane="0" toLane="0" via=":1009_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-2004#1" to="2007" fromLane="0" toLane="0" via=":1024_2_0" dir="r" state="M"/>
    <connection from="-2004#1" to="-2004#0" fromLane="0" toLane="0" via=":1024_3_0" dir="s" state="M"/>
    <connection from="-2005#0" to="2001#3" fromLane="0" toLane="0" via=":1013_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-2005#1" to="-2005#0" fromLane="0" toLane="0" via=":1027_0_0" dir="s" state="M"/>
    <connection from="-2006#0" to="2003#1" fromLane="0" toLane="0" via=":1021_0_0" dir="r" state="m"/>
    <connection from="-2006#0" to="-2003#0" fromLane="0" toLane="0" via=":1021_1_0" dir="l" state="m"/>
    <connection from="-2006#1" to="2008" fromLane="0" toLane="0" via=":1029_2_0" dir="r" state="M"/>
    <connection from="-2006#1" to="-2006#0" fromLane="0" toLane="0" via=":1029_3_0" dir="l" state="="/>
    <connection from="-2008" to="-2006#0" fromLane="0" toLane="0" via=":1029_0_0" dir="r" state="M"/>
    <connection from="-2008" to="2006#1" fromLane="0" toLane="0" via=":1029_1_0" dir="l" state="="/>
    <connection from="2001#0" to="2003#0" fromLane="0" toLane="0" via=":1005_0_0" dir="r" state="M"/>
    <connection from="2001#0" to="2001#1" fromLane="0" toLane="0" via=":1005_1_0" dir="s" state="M"/>
    <connection from="2001#0" to="2001#1" fromLane="1" toLane="1" via=":1005_1_1" dir="s" state="M"/>
    <connection from="2001#1" to="2004#0" fromLane="0" toLane="0" via=":1009_0_0" dir="r" state="M"/>
    <connection from="2001#1" to="2001#2" fromLane="0" toLane="0" via=":1009_1_0" dir="s" state="M"/>
    <connection from="2001#1" to="2001#2" fromLane="1" toLane="1" via=":1009_1_1" dir="s" state="M"/>
    <connection from="2001#2" to="2005#0" fromLane="0" toLane="0" via=":1013_1_0" dir="r" state="M"/>
    <connection from="2001#2" to="2001#3" fromLane="0" toLane="0" via=":1013_2_0" dir="s" state="M"/>
    <connection from="2001#2" to="2001#3" fromLane="1" toLane="1" via=":1013_2_1" dir="s" state="M"/>
    <connection from="2001#3" to="2002#0" fromLane="0" toLane="0" via=":1001_2_0" dir="r" state="M"/>
    <connection from="2001#3" to="2002#0" fromLane="0" toLane="1" via=":1001_2_1" dir="r" state="M"/>
    <connection from="2001#3" to="2001#0" fromLane="0" toLane="0" via=":1001_4_0" dir="s" state="M"/>
    <connection from="2001#3" to="2001#0" fromLane="1" toLane="1" via=":1001_4_1" dir="s" state="M"/>
    <connection from="2002#0" to="2002#1" fromLane="0" toLane="0" via=":1018_3_0" dir="s" state="M"/>
    <connection from="2002#0" to="2002#1" fromLane="1" toLane="1" via=":1018_3_1" dir="s" state="M"/>
    <connection from="2002#0" to="-2006#1" fromLane="1" toLane="0" via=":1018_5_0" dir="l" state="m"/>
    <connection from="2003#0" to="2006#0" fromLane="0" toLane="0" via=":1021_2_0" dir="r" state="M"/>
    <connection from="2003#0" to="2003#1" fromLane="0" toLane="0" via=":1021_3_0" dir="s" state="M"/>
    <connection from="2004#0" to="2004#1" fromLane="0" toLane="0" via=":1024_0_0" dir="s" state="M"/>
    <connection from="2004#0" to="2007" fromLane="0" toLane="0" via=":1024_1_0" dir="l" state="m"/>
    <connection from="2005#0" to="2005#1" fromLane="0" toLane="0" via=":1027_3_0" dir="s" state="M"/>
    <connection from="2006#0" to="2006#1" fromLane="0" toLane="0" via=":1029_4_0" dir="r" state="M"/>
    <connection from="2006#0" to="2008" fromLane="0" toLane="0" via=":1029_5_0" dir="l" state="="/>
    <connection from="2006#1" to="-2002#0" fromLane="0" toLane="0" via=":1018_6_0" dir="r" state="m"/>
    <connection from="2006#1" to="2002#1" fromLane="0" toLane="1" via=":1018_7_0" dir="l" state="m"/>
    <connection from="2007" to="2005#1" fromLane="0" toLane="0" via=":1027_1_0" dir="r" state="m"/>
    <connection from="2007" to="-2005#0" fromLane="0" toLane="0" via=":1027_2_0" dir="l" state="m"/>

    <connection from=":1001_0" to="2001#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1001_0" to="2001#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1001_2" to="2002#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1001_2" to="2002#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1001_4" to="2001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1001_4" to="2001#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1005_0" to="2003#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1005_1" to="2001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1005_1" to="2001#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1005_3" to="2001#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1009_0" to="2004#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1009_1" to="2001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1009_1" to="2001#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1009_3" to="2001#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1013_0" to="2001#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1013_1" to="2005#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1013_2" to="2001#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1013_2" to="2001#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1018_0" to="-2006#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1018_1" to="-2002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1018_1" to="-2002#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1018_3" to="2002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1018_3" to="2002#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1018_5" to="-2006#1" fromLane="0" toLane="0" via=":1018_8_0" dir="l" state="m"/>
    <connection from=":1018_8" to="-2006#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1018_6" to="-2002#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1018_7" to="2002#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1021_0" to="2003#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1021_1" to="-2003#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1021_2" to="2006#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1021_3" to="2003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1021_4" to="-2003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1021_5" to="2006#0" fromLane="0" toLane="0" via=":1021_6_0" dir="l" state="m"/>
    <connection from=":1021_6" to="2006#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1024_0" to="2004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1024_1" to="2007" fromLane="0" toLane="0" via=":1024_4_0" dir="l" state="m"/>
    <connection from=":1024_4" to="2007" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1024_2" to="2007" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1024_3" to="-2004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1027_0" to="-2005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1027_1" to="2005#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1027_2" to="-2005#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1027_3" to="2005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1029_0" to="-2006#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1029_1" to="2006#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1029_2" to="2008" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1029_3" to="-2006#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1029_4" to="2006#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1029_5" to="2008" fromLane="0" toLane="0" dir="l" state="M"/>

    <roundabout nodes="1001 1005 1009 1013" edges="2001#0 2001#1 2001#2 2001#3"/>

</net>
