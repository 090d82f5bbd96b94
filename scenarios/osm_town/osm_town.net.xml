<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">
    <location netOffset="-356378.27,-5644606.43" convBoundary="0.00,0.00,621.47,501.36" origBoundary="6.955925,50.935220,6.964675,50.939789" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>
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
    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.45" shape="339.90,253.53 337.63,253.85 335.95,254.80 334.85,256.40 334.32,258.63"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.30" length="8.96" shape="333.00,245.71 333.97,247.73 335.44,249.17 337.42,250.04 339.90,250.33"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="13.08" shape="333.00,245.71 333.90,249.04 334.39,252.09 334.51,255.18 334.32,258.63"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.29" length="8.95" shape="309.37,222.68 309.89,225.12 310.95,227.00 312.52,228.32 314.63,229.08"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.45" shape="301.65,229.03 303.82,228.29 305.29,227.04 306.08,225.27 306.18,222.98"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="13.08" shape="301.65,229.03 305.06,228.50 308.14,228.33 311.22,228.52 314.63,229.08"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="20.82" shape="9.79,264.38 7.56,243.67"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.57" length="17.20" shape="9.79,264.38 9.80,259.00 11.13,255.09 13.78,252.66 17.76,251.71"/>
    </edge>
    <edge id=":17_2" function="internal">
        <lane id=":17_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.38" length="9.04" shape="18.06,258.10 15.60,258.57 13.94,259.72 13.06,261.54 12.97,264.04"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.93" length="17.12" shape="17.91,254.91 13.85,254.36 10.78,252.31 8.68,248.75 7.56,243.67"/>
    </edge>
    <edge id=":17_4" function="internal">
        <lane id=":17_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.86" length="9.67" shape="10.75,243.33 11.40,245.71 12.76,247.36 14.83,248.30 17.61,248.51"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="20.82" shape="10.75,243.33 12.97,264.04"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.28" length="10.67" shape="160.04,260.59 159.33,257.92 157.86,256.01 155.63,254.88 152.65,254.52"/>
    </edge>
    <edge id=":20_1" function="internal">
        <lane id=":20_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="21.56" shape="160.04,260.59 157.73,239.15"/>
    </edge>
    <edge id=":20_2" function="internal">
        <lane id=":20_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.49" length="5.59" shape="160.04,260.59 160.06,255.11 160.10,255.00"/>
    </edge>
    <edge id=":20_14" function="internal">
        <lane id=":20_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.49" length="11.92" shape="160.10,255.00 161.46,251.21 164.26,248.88 168.44,248.13"/>
    </edge>
    <edge id=":20_3" function="internal">
        <lane id=":20_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.27" length="9.04" shape="168.39,254.53 165.90,254.87 164.20,255.93 163.31,257.73 163.22,260.25"/>
    </edge>
    <edge id=":20_4" function="internal">
        <lane id=":20_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.77" shape="168.39,254.53 152.65,254.52"/>
        <lane id=":20_4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.77" shape="168.42,251.33 152.62,251.32"/>
    </edge>
    <edge id=":20_6" function="internal">
        <lane id=":20_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.34" length="3.88" shape="168.42,251.33 164.61,250.61"/>
    </edge>
    <edge id=":20_15" function="internal">
        <lane id=":20_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.34" length="14.10" shape="164.61,250.61 164.23,250.54 161.05,248.25 158.89,244.45 157.73,239.15"/>
    </edge>
    <edge id=":20_7" function="internal">
        <lane id=":20_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.36" length="10.82" shape="160.91,238.80 161.63,241.46 163.13,243.37 165.41,244.53 168.47,244.93"/>
    </edge>
    <edge id=":20_8" function="internal">
        <lane id=":20_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="21.56" shape="160.91,238.80 163.22,260.25"/>
    </edge>
    <edge id=":20_9" function="internal">
        <lane id=":20_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.51" length="5.58" shape="160.91,238.80 160.90,244.26 160.85,244.38"/>
    </edge>
    <edge id=":20_16" function="internal">
        <lane id=":20_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.51" length="11.85" shape="160.85,244.38 159.51,248.16 156.75,250.51 152.62,251.32"/>
    </edge>
    <edge id=":20_10" function="internal">
        <lane id=":20_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.30" length="9.04" shape="152.58,244.92 155.07,244.55 156.75,243.46 157.64,241.66 157.73,239.15"/>
    </edge>
    <edge id=":20_11" function="internal">
        <lane id=":20_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.86" shape="152.58,244.92 168.47,244.93"/>
        <lane id=":20_11_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.86" shape="152.60,248.12 168.44,248.13"/>
    </edge>
    <edge id=":20_13" function="internal">
        <lane id=":20_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.27" length="4.04" shape="152.60,248.12 156.58,248.82"/>
    </edge>
    <edge id=":20_17" function="internal">
        <lane id=":20_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.27" length="13.88" shape="156.58,248.82 156.76,248.86 159.91,251.12 162.06,254.92 163.22,260.25"/>
    </edge>
    <edge id=":25_0" function="internal">
        <lane id=":25_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.92" length="9.77" shape="460.36,257.46 459.71,254.90 458.40,253.10 456.41,252.05 453.77,251.77"/>
    </edge>
    <edge id=":25_1" function="internal">
        <lane id=":25_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.84" shape="460.36,257.46 458.77,242.70"/>
    </edge>
    <edge id=":25_2" function="internal">
        <lane id=":25_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="4.12" shape="460.36,257.46 460.50,253.47 460.56,253.36"/>
    </edge>
    <edge id=":25_12" function="internal">
        <lane id=":25_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="10.31" shape="460.56,253.36 461.90,250.57 464.56,248.74 468.47,247.98"/>
    </edge>
    <edge id=":25_3" function="internal">
        <lane id=":25_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.38" length="9.04" shape="468.62,251.18 466.17,251.65 464.51,252.80 463.63,254.62 463.54,257.11"/>
    </edge>
    <edge id=":25_4" function="internal">
        <lane id=":25_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.87" shape="468.62,251.18 453.77,251.77"/>
    </edge>
    <edge id=":25_5" function="internal">
        <lane id=":25_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.30" length="4.20" shape="468.62,251.18 464.67,250.81 464.47,250.70"/>
    </edge>
    <edge id=":25_13" function="internal">
        <lane id=":25_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.30" length="10.43" shape="464.47,250.70 461.71,249.27 459.75,246.57 458.77,242.70"/>
    </edge>
    <edge id=":25_6" function="internal">
        <lane id=":25_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.86" length="9.69" shape="461.95,242.35 462.60,244.92 463.90,246.71 465.86,247.73 468.47,247.98"/>
    </edge>
    <edge id=":25_7" function="internal">
        <lane id=":25_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.84" shape="461.95,242.35 463.54,257.11"/>
    </edge>
    <edge id=":25_8" function="internal">
        <lane id=":25_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.87" length="4.13" shape="461.95,242.35 461.81,246.36 461.76,246.47"/>
    </edge>
    <edge id=":25_14" function="internal">
        <lane id=":25_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.87" length="10.35" shape="461.76,246.47 460.40,249.27 457.72,251.07 453.77,251.77"/>
    </edge>
    <edge id=":25_9" function="internal">
        <lane id=":25_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.35" length="9.04" shape="453.66,248.57 456.13,248.14 457.80,247.01 458.68,245.20 458.77,242.70"/>
    </edge>
    <edge id=":25_10" function="internal">
        <lane id=":25_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.82" shape="453.66,248.57 468.47,247.98"/>
    </edge>
    <edge id=":25_11" function="internal">
        <lane id=":25_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.35" length="4.12" shape="453.66,248.57 457.63,249.00 457.74,249.06"/>
    </edge>
    <edge id=":25_15" function="internal">
        <lane id=":25_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.35" length="10.54" shape="457.74,249.06 460.60,250.56 462.57,253.27 463.54,257.11"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.64" length="9.21" shape="610.40,247.80 609.78,245.42 608.52,243.77 606.61,242.87 604.06,242.70"/>
    </edge>
    <edge id=":29_1" function="internal">
        <lane id=":29_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="610.40,247.80 608.86,233.48"/>
    </edge>
    <edge id=":29_2" function="internal">
        <lane id=":29_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="612.05,233.14 613.58,247.46"/>
    </edge>
    <edge id=":29_3" function="internal">
        <lane id=":29_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.94" length="14.33" shape="612.05,233.14 611.91,237.08 610.53,239.99 607.91,241.86 604.06,242.70"/>
    </edge>
    <edge id=":29_4" function="internal">
        <lane id=":29_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.43" length="9.03" shape="603.83,239.51 606.26,238.98 607.91,237.80 608.78,235.97 608.86,233.48"/>
    </edge>
    <edge id=":29_5" function="internal">
        <lane id=":29_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.12" length="14.24" shape="603.83,239.51 607.75,239.77 610.68,241.18 612.63,243.74 613.58,247.46"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.91" length="9.70" shape="299.50,139.55 298.97,136.94 297.76,135.07 295.87,133.93 293.30,133.52"/>
    </edge>
    <edge id=":33_1" function="internal">
        <lane id=":33_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.81" shape="299.50,139.55 298.89,124.75"/>
    </edge>
    <edge id=":33_2" function="internal">
        <lane id=":33_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.88" length="4.29" shape="299.50,139.55 299.82,135.56 299.96,135.31"/>
    </edge>
    <edge id=":33_12" function="internal">
        <lane id=":33_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.88" length="10.17" shape="299.96,135.31 301.36,132.72 304.11,131.03 308.07,130.48"/>
    </edge>
    <edge id=":33_3" function="internal">
        <lane id=":33_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.36" length="9.04" shape="308.05,133.68 305.57,134.02 303.86,135.08 302.90,136.85 302.69,139.35"/>
    </edge>
    <edge id=":33_4" function="internal">
        <lane id=":33_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.76" shape="308.05,133.68 293.30,133.52"/>
    </edge>
    <edge id=":33_5" function="internal">
        <lane id=":33_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.16" length="14.50" shape="308.05,133.68 304.11,133.10 301.27,131.42 299.53,128.64 298.89,124.75"/>
    </edge>
    <edge id=":33_6" function="internal">
        <lane id=":33_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.70" length="9.44" shape="302.09,124.69 302.51,127.21 303.64,129.01 305.50,130.10 308.07,130.48"/>
    </edge>
    <edge id=":33_7" function="internal">
        <lane id=":33_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.67" shape="302.09,124.69 302.69,139.35"/>
    </edge>
    <edge id=":33_8" function="internal">
        <lane id=":33_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.94" length="3.95" shape="302.09,124.69 301.61,128.61"/>
    </edge>
    <edge id=":33_13" function="internal">
        <lane id=":33_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.94" length="10.38" shape="301.61,128.61 299.98,131.38 297.21,133.02 293.30,133.52"/>
    </edge>
    <edge id=":33_9" function="internal">
        <lane id=":33_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.43" length="9.03" shape="293.35,130.32 295.81,130.01 297.56,128.97 298.58,127.22 298.89,124.75"/>
    </edge>
    <edge id=":33_10" function="internal">
        <lane id=":33_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.73" shape="293.35,130.32 308.07,130.48"/>
    </edge>
    <edge id=":33_11" function="internal">
        <lane id=":33_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="14.58" shape="293.35,130.32 297.23,130.94 300.08,132.65 301.90,135.45 302.69,139.35"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.69" length="9.34" shape="319.62,377.08 319.21,374.56 318.10,372.75 316.28,371.65 313.77,371.25"/>
    </edge>
    <edge id=":36_1" function="internal">
        <lane id=":36_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.47" shape="319.62,377.08 319.14,365.62"/>
    </edge>
    <edge id=":36_2" function="internal">
        <lane id=":36_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.45" length="9.03" shape="328.35,371.41 325.88,371.74 324.14,372.79 323.12,374.55 322.82,377.01"/>
    </edge>
    <edge id=":36_3" function="internal">
        <lane id=":36_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.58" shape="328.35,371.41 313.77,371.25"/>
    </edge>
    <edge id=":36_4" function="internal">
        <lane id=":36_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.61" length="12.08" shape="328.35,371.41 324.45,371.02 321.62,369.93 319.85,368.13 319.14,365.62"/>
    </edge>
    <edge id=":36_5" function="internal">
        <lane id=":36_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.60" shape="322.34,365.42 322.82,377.01"/>
    </edge>
    <edge id=":36_6" function="internal">
        <lane id=":36_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.17" length="2.76" shape="322.34,365.42 321.94,368.02 321.85,368.12"/>
    </edge>
    <edge id=":36_7" function="internal">
        <lane id=":36_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.17" length="9.11" shape="321.85,368.12 320.38,369.86 317.66,370.94 313.77,371.25"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.08" length="7.81" shape="-1.41,137.32 -1.23,135.19 -0.41,133.63 1.06,132.65 3.16,132.24"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.90" length="2.60" shape="3.31,135.44 2.61,135.57 2.12,135.90 1.85,136.42 1.79,137.13"/>
    </edge>
    <edge id=":43_0" function="internal">
        <lane id=":43_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.78" length="9.51" shape="149.08,137.50 148.56,134.92 147.38,133.09 145.53,132.00 143.00,131.65"/>
    </edge>
    <edge id=":43_1" function="internal">
        <lane id=":43_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.72" shape="149.08,137.50 148.49,122.79"/>
    </edge>
    <edge id=":43_2" function="internal">
        <lane id=":43_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.89" length="14.45" shape="149.08,137.50 149.41,133.52 150.95,130.68 153.70,128.99 157.66,128.45"/>
    </edge>
    <edge id=":43_3" function="internal">
        <lane id=":43_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.37" length="9.04" shape="157.64,131.65 155.16,131.99 153.44,133.05 152.48,134.82 152.27,137.31"/>
    </edge>
    <edge id=":43_4" function="internal">
        <lane id=":43_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.64" shape="157.64,131.65 143.00,131.65"/>
    </edge>
    <edge id=":43_5" function="internal">
        <lane id=":43_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.15" length="14.44" shape="157.64,131.65 153.70,131.07 150.87,129.40 149.13,126.64 148.49,122.79"/>
    </edge>
    <edge id=":43_6" function="internal">
        <lane id=":43_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.68" length="9.38" shape="151.69,122.73 152.11,125.22 153.24,127.00 155.09,128.08 157.66,128.45"/>
    </edge>
    <edge id=":43_7" function="internal">
        <lane id=":43_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.60" shape="151.69,122.73 152.27,137.31"/>
    </edge>
    <edge id=":43_8" function="internal">
        <lane id=":43_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.98" length="14.24" shape="151.69,122.73 151.21,126.61 149.61,129.39 146.87,131.07 143.00,131.65"/>
    </edge>
    <edge id=":43_9" function="internal">
        <lane id=":43_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.48" length="9.03" shape="142.98,128.45 145.43,128.08 147.17,127.01 148.19,125.25 148.49,122.79"/>
    </edge>
    <edge id=":43_10" function="internal">
        <lane id=":43_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.68" shape="142.98,128.45 157.66,128.45"/>
    </edge>
    <edge id=":43_11" function="internal">
        <lane id=":43_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.23" length="14.48" shape="142.98,128.45 146.85,128.98 149.68,130.63 151.49,133.41 152.27,137.31"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.39" shape="232.47,132.53 218.08,132.30"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.14" length="14.24" shape="232.47,132.53 228.69,131.91 225.96,130.21 224.28,127.41 223.65,123.53"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.67" length="9.24" shape="226.85,123.45 227.26,125.99 228.34,127.81 230.09,128.93 232.52,129.33"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.93" length="14.34" shape="226.85,123.45 226.38,127.37 224.76,130.16 222.00,131.80 218.08,132.30"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.43" length="9.03" shape="218.12,129.10 220.59,128.79 222.34,127.75 223.36,126.00 223.65,123.53"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.40" shape="218.12,129.10 232.52,129.33"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.62" length="9.17" shape="449.75,137.57 449.25,135.11 448.10,133.37 446.28,132.36 443.81,132.08"/>
    </edge>
    <edge id=":49_1" function="internal">
        <lane id=":49_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.59" shape="449.75,137.57 449.18,123.00"/>
    </edge>
    <edge id=":49_2" function="internal">
        <lane id=":49_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="14.28" shape="449.75,137.57 450.08,133.68 451.59,130.84 454.27,129.05 458.13,128.30"/>
    </edge>
    <edge id=":49_3" function="internal">
        <lane id=":49_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.50" length="9.09" shape="458.29,131.50 455.83,131.97 454.12,133.11 453.16,134.92 452.95,137.39"/>
    </edge>
    <edge id=":49_4" function="internal">
        <lane id=":49_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.49" shape="458.29,131.50 443.81,132.08"/>
    </edge>
    <edge id=":49_5" function="internal">
        <lane id=":49_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.95" length="14.31" shape="458.29,131.50 454.37,131.13 451.54,129.59 449.81,126.88 449.18,123.00"/>
    </edge>
    <edge id=":49_6" function="internal">
        <lane id=":49_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.44" length="9.03" shape="452.38,122.93 452.78,125.39 453.87,127.10 455.66,128.07 458.13,128.30"/>
    </edge>
    <edge id=":49_7" function="internal">
        <lane id=":49_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.46" shape="452.38,122.93 452.95,137.39"/>
    </edge>
    <edge id=":49_8" function="internal">
        <lane id=":49_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.05" length="14.26" shape="452.38,122.93 451.91,126.84 450.32,129.66 447.62,131.41 443.81,132.08"/>
    </edge>
    <edge id=":49_9" function="internal">
        <lane id=":49_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.57" length="9.14" shape="443.71,128.88 446.15,128.45 447.87,127.33 448.88,125.51 449.18,123.00"/>
    </edge>
    <edge id=":49_10" function="internal">
        <lane id=":49_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.43" shape="443.71,128.88 458.13,128.30"/>
    </edge>
    <edge id=":49_11" function="internal">
        <lane id=":49_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.09" length="14.23" shape="443.71,128.88 447.56,129.31 450.38,130.87 452.17,133.57 452.95,137.39"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.29" length="8.94" shape="312.37,280.70 311.84,278.27 310.79,276.39 309.22,275.07 307.11,274.30"/>
    </edge>
    <edge id=":5_1" function="internal">
        <lane id=":5_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.44" shape="320.08,274.35 317.92,275.09 316.44,276.34 315.65,278.11 315.55,280.39"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="13.06" shape="320.08,274.35 316.67,274.88 313.59,275.06 310.52,274.87 307.11,274.30"/>
    </edge>
    <edge id=":52_0" function="internal">
        <lane id=":52_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.90" length="2.60" shape="599.60,124.24 599.46,123.54 599.13,123.06 598.60,122.79 597.89,122.74"/>
    </edge>
    <edge id=":52_1" function="internal">
        <lane id=":52_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.08" length="7.81" shape="597.66,119.55 599.80,119.70 601.37,120.50 602.37,121.95 602.80,124.05"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.10" length="7.72" shape="622.89,357.09 622.57,358.45 621.45,359.48 619.53,360.19 616.80,360.58"/>
    </edge>
    <edge id=":56_0" function="internal">
        <lane id=":56_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.49" length="9.06" shape="469.90,375.27 469.50,372.82 468.41,371.10 466.62,370.10 464.15,369.82"/>
    </edge>
    <edge id=":56_1" function="internal">
        <lane id=":56_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.26" shape="469.90,375.27 469.46,364.01"/>
    </edge>
    <edge id=":56_2" function="internal">
        <lane id=":56_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.62" length="9.16" shape="478.57,369.24 476.13,369.72 474.41,370.87 473.40,372.70 473.10,375.20"/>
    </edge>
    <edge id=":56_3" function="internal">
        <lane id=":56_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.43" shape="478.57,369.24 464.15,369.82"/>
    </edge>
    <edge id=":56_4" function="internal">
        <lane id=":56_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.37" length="11.80" shape="478.57,369.24 474.71,369.08 471.90,368.15 470.15,366.47 469.46,364.01"/>
    </edge>
    <edge id=":56_5" function="internal">
        <lane id=":56_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.39" shape="472.65,363.82 473.10,375.20"/>
    </edge>
    <edge id=":56_6" function="internal">
        <lane id=":56_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.27" length="11.78" shape="472.65,363.82 472.25,366.35 470.70,368.19 468.00,369.35 464.15,369.82"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.60" length="9.22" shape="169.23,375.05 168.82,372.55 167.72,370.77 165.92,369.72 163.43,369.38"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.39" shape="169.23,375.05 168.78,363.66"/>
    </edge>
    <edge id=":61_2" function="internal">
        <lane id=":61_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.45" length="9.03" shape="177.96,369.39 175.50,369.72 173.76,370.76 172.73,372.52 172.43,374.98"/>
    </edge>
    <edge id=":61_3" function="internal">
        <lane id=":61_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.53" shape="177.96,369.39 163.43,369.38"/>
    </edge>
    <edge id=":61_4" function="internal">
        <lane id=":61_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.59" length="12.02" shape="177.96,369.39 174.07,369.00 171.24,367.92 169.48,366.14 168.78,363.66"/>
    </edge>
    <edge id=":61_5" function="internal">
        <lane id=":61_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.52" shape="171.97,363.47 172.43,374.98"/>
    </edge>
    <edge id=":61_6" function="internal">
        <lane id=":61_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.22" length="11.82" shape="171.97,363.47 171.57,366.03 170.01,367.87 167.30,368.98 163.43,369.38"/>
    </edge>
    <edge id=":64_0" function="internal">
        <lane id=":64_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.10" length="7.72" shape="25.16,373.11 22.41,373.05 20.42,372.57 19.18,371.68 18.71,370.37"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.36" length="9.58" shape="289.84,260.79 288.00,258.75 286.06,257.29 284.01,256.40 281.87,256.07"/>
        <lane id=":9_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.14" length="11.33" shape="289.84,260.79 287.06,257.34 284.81,254.87 283.10,253.38 281.92,252.87"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="20.66" shape="289.84,260.79 286.97,256.02 285.72,251.21 286.08,246.36 288.05,241.49"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.74" length="8.17" shape="282.03,246.47 283.59,246.18 285.12,245.25 286.60,243.69 288.05,241.49"/>
    </edge>
    <edge id="-1001#0" from="20" to="17" name="Hauptstraße" priority="12" type="highway.primary" shape="160.47,249.67 110.37,250.01 60.29,251.34 10.25,253.66">
        <lane id="-1001#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="134.72" shape="152.65,254.52 110.45,254.81 60.47,256.14 18.06,258.10"/>
        <lane id="-1001#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="134.72" shape="152.62,251.32 110.40,251.61 60.35,252.94 17.91,254.91"/>
    </edge>
    <edge id="-1001#1" from="9" to="20" name="Hauptstraße" priority="12" type="highway.primary" shape="286.81,251.36 244.69,250.63 202.57,249.98 160.47,249.67">
        <lane id="-1001#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="113.50" shape="281.87,256.07 244.61,255.43 202.52,254.78 168.39,254.53"/>
        <lane id="-1001#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="113.50" shape="281.92,252.87 244.67,252.23 202.56,251.58 168.42,251.33"/>
    </edge>
    <edge id="-1002#0" from="25" to="1" name="Hauptstraße" priority="12" type="highway.primary" shape="461.16,249.93 419.10,251.28 377.02,251.92 334.93,251.93">
        <lane id="-1002#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="113.89" shape="453.77,251.77 419.14,252.88 377.03,253.52 339.90,253.53"/>
    </edge>
    <edge id="-1002#2" from="29" to="25" name="Hauptstraße" priority="12" type="highway.primary" shape="611.24,240.58 573.73,243.30 536.21,245.88 498.69,248.14 461.16,249.93">
        <lane id="-1002#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="135.70" shape="604.06,242.70 573.84,244.89 536.32,247.48 498.78,249.74 468.62,251.18"/>
    </edge>
    <edge id="-1003#0" from="33" to="30" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="300.63,132.04 299.77,88.74 300.59,45.40 302.57,2.04">
        <lane id="-1003#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="122.85" shape="298.89,124.75 298.17,88.74 298.99,45.35 300.97,1.96"/>
    </edge>
    <edge id="-1003#1" from="13" to="33" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="308.25,227.78 303.62,179.92 300.63,132.04">
        <lane id="-1003#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.72" shape="306.18,222.98 302.03,180.05 299.50,139.55"/>
    </edge>
    <edge id="-1004#0" from="36" to="5" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="321.10,371.36 318.11,323.46 313.48,275.61">
        <lane id="-1004#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="85.20" shape="319.14,365.62 316.52,323.59 312.37,280.70"/>
    </edge>
    <edge id="-1004#1" from="39" to="36" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="319.17,501.36 321.15,457.99 321.96,414.66 321.10,371.36">
        <lane id="-1004#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="124.27" shape="317.57,501.29 319.55,457.94 320.36,414.66 319.62,377.08"/>
    </edge>
    <edge id="-1010#0" from="43" to="40" name="Südring" priority="3" type="highway.residential" shape="150.23,130.00 100.13,130.34 50.05,131.67 0.00,133.99">
        <lane id="-1010#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="139.76" shape="143.00,131.65 100.16,131.94 50.11,133.27 3.31,135.44"/>
    </edge>
    <edge id="-1010#1" from="45" to="43" name="Südring" priority="3" type="highway.residential" shape="225.42,130.81 187.83,130.26 150.23,130.00">
        <lane id="-1010#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.44" shape="218.08,132.30 187.81,131.86 157.64,131.65"/>
    </edge>
    <edge id="-1010#2" from="33" to="45" name="Südring" priority="3" type="highway.residential" shape="300.63,132.04 263.03,131.46 225.42,130.81">
        <lane id="-1010#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.84" shape="293.30,133.52 263.00,133.06 232.47,132.53"/>
    </edge>
    <edge id="-1010#3" from="49" to="33" name="Südring" priority="3" type="highway.residential" shape="450.92,130.26 400.85,131.80 350.75,132.33 300.63,132.04">
        <lane id="-1010#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="135.78" shape="443.81,132.08 400.89,133.40 350.76,133.93 308.05,133.68"/>
    </edge>
    <edge id="-1010#4" from="52" to="49" name="Südring" priority="3" type="highway.residential" shape="601.01,120.91 551.00,124.52 500.97,127.77 450.92,130.26">
        <lane id="-1010#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="139.88" shape="597.89,122.74 551.11,126.11 501.06,129.36 458.29,131.50"/>
    </edge>
    <edge id="-1012#0" from="43" to="65" name="Westweg" priority="3" type="highway.residential" shape="150.23,130.00 149.37,86.70 150.19,43.36 152.17,0.00">
        <lane id="-1012#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="122.92" shape="148.49,122.79 147.77,86.70 148.59,43.31 150.57,-0.07"/>
    </edge>
    <edge id="-1012#1" from="20" to="43" name="Westweg" priority="3" type="highway.residential" shape="160.47,249.67 156.19,209.79 152.60,169.91 150.23,130.00">
        <lane id="-1012#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="102.03" shape="157.73,239.15 154.60,209.95 151.00,170.03 149.08,137.50"/>
    </edge>
    <edge id="-1012#2" from="61" to="20" name="Westweg" priority="3" type="highway.residential" shape="170.72,369.33 168.35,329.41 164.76,289.53 160.47,249.67">
        <lane id="-1012#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="103.46" shape="168.78,363.66 166.76,329.53 163.17,289.69 160.04,260.59"/>
    </edge>
    <edge id="-1012#3" from="74" to="61" name="Westweg" priority="3" type="highway.residential" shape="168.78,499.32 170.76,455.96 171.57,412.62 170.72,369.33">
        <lane id="-1012#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="124.26" shape="167.18,499.25 169.16,455.91 169.97,412.62 169.23,375.05"/>
    </edge>
    <edge id="-1013#0" from="49" to="75" name="Ostweg" priority="3" type="highway.residential" shape="450.92,130.26 450.07,86.98 450.88,43.64 452.86,0.26">
        <lane id="-1013#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="122.87" shape="449.18,123.00 448.47,86.98 449.29,43.59 451.27,0.19"/>
    </edge>
    <edge id="-1013#1" from="25" to="49" name="Ostweg" priority="3" type="highway.residential" shape="461.16,249.93 456.87,210.07 453.28,170.19 450.92,130.26">
        <lane id="-1013#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="105.53" shape="458.77,242.70 455.28,210.23 451.69,170.31 449.75,137.57"/>
    </edge>
    <edge id="-1013#2" from="56" to="25" name="Ostweg" priority="3" type="highway.residential" shape="471.39,369.60 469.03,329.69 465.44,289.79 461.16,249.93">
        <lane id="-1013#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="106.97" shape="469.46,364.01 467.43,329.81 463.85,289.95 460.36,257.46"/>
    </edge>
    <edge id="-1013#3" from="84" to="56" name="Ostweg" priority="3" type="highway.residential" shape="469.45,499.60 471.43,456.23 472.25,412.89 471.39,369.60">
        <lane id="-1013#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="124.32" shape="467.85,499.53 469.83,456.17 470.65,412.89 469.90,375.27"/>
    </edge>
    <edge id="-1014#0" from="17" to="40" priority="10" type="highway.tertiary" shape="10.25,253.66 5.96,213.80 2.36,173.92 0.00,133.99">
        <lane id="-1014#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="106.75" shape="7.56,243.67 4.37,213.96 0.77,174.04 -1.41,137.32"/>
    </edge>
    <edge id="-1014#1" from="64" to="17" priority="10" type="highway.tertiary" shape="20.49,373.33 18.13,333.42 14.53,293.52 10.25,253.66">
        <lane id="-1014#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="106.39" shape="18.71,370.37 16.53,333.53 12.94,293.68 9.79,264.38"/>
    </edge>
    <edge id="-1015#0" from="29" to="52" priority="10" type="highway.tertiary" shape="611.24,240.58 606.96,200.71 603.37,160.83 601.01,120.91">
        <lane id="-1015#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.65" shape="608.86,233.48 605.36,200.86 601.77,160.95 599.60,124.24"/>
    </edge>
    <edge id="-1015#1" from="53" to="29" priority="10" type="highway.tertiary" shape="621.47,360.24 619.11,320.32 615.52,280.44 611.24,240.58">
        <lane id="-1015#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.89" shape="619.69,357.28 617.51,320.44 613.93,280.60 610.40,247.80"/>
    </edge>
    <edge id="-1020" from="94" to="45" name="Sackgasse" priority="3" type="highway.residential" shape="224.90,60.86 224.60,95.85 225.42,130.81">
        <lane id="-1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="62.59" shape="226.50,60.87 226.20,95.84 226.85,123.45"/>
    </edge>
    <edge id="1000#0" from="1" to="5" name="Marktkreisel" priority="11" type="highway.secondary" spreadType="center" shape="334.93,251.93 334.10,261.07 329.74,268.79 322.50,273.89 313.48,275.61">
        <lane id="1000#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="22.64" shape="334.32,258.63 334.10,261.07 329.74,268.79 322.50,273.89 320.08,274.35"/>
    </edge>
    <edge id="1000#1" from="5" to="9" name="Marktkreisel" priority="11" type="highway.secondary" spreadType="center" shape="313.48,275.61 304.08,273.68 295.71,268.38 289.65,260.54 286.81,251.36">
        <lane id="1000#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="22.59" shape="307.11,274.30 304.08,273.68 295.71,268.38 289.84,260.79"/>
    </edge>
    <edge id="1000#2" from="9" to="13" name="Marktkreisel" priority="11" type="highway.secondary" spreadType="center" shape="286.81,251.36 287.63,242.23 292.00,234.56 299.24,229.48 308.25,227.78">
        <lane id="1000#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="19.27" shape="288.05,241.49 292.00,234.56 299.24,229.48 301.65,229.03"/>
    </edge>
    <edge id="1000#3" from="13" to="1" name="Marktkreisel" priority="11" type="highway.secondary" spreadType="center" shape="308.25,227.78 317.66,229.71 326.02,234.96 332.09,242.76 334.93,251.93">
        <lane id="1000#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="25.94" shape="314.63,229.08 317.66,229.71 326.02,234.96 332.09,242.76 333.00,245.71"/>
    </edge>
    <edge id="1001#0" from="17" to="20" name="Hauptstraße" priority="12" type="highway.primary" shape="10.25,253.66 60.29,251.34 110.37,250.01 160.47,249.67">
        <lane id="1001#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="134.97" shape="17.61,248.51 60.12,246.54 110.29,245.21 152.58,244.92"/>
        <lane id="1001#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="134.97" shape="17.76,251.71 60.24,249.74 110.35,248.41 152.60,248.12"/>
    </edge>
    <edge id="1001#1" from="20" to="9" name="Hauptstraße" priority="12" type="highway.primary" shape="160.47,249.67 202.57,249.98 244.69,250.63 286.81,251.36">
        <lane id="1001#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="113.56" shape="168.47,244.93 202.63,245.18 244.77,245.83 282.03,246.47"/>
        <lane id="1001#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="113.56" shape="168.44,248.13 202.59,248.38 244.72,249.03 281.98,249.67"/>
    </edge>
    <edge id="1002#0" from="1" to="25" name="Hauptstraße" priority="12" type="highway.primary" shape="334.93,251.93 377.02,251.92 419.10,251.28 461.16,249.93">
        <lane id="1002#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="113.79" shape="339.90,250.33 377.01,250.32 419.07,249.68 453.66,248.57"/>
    </edge>
    <edge id="1002#1" from="25" to="29" name="Hauptstraße" priority="12" type="highway.primary" shape="461.16,249.93 498.69,248.14 536.21,245.88 573.73,243.30 611.24,240.58">
        <lane id="1002#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="135.63" shape="468.47,247.98 498.60,246.54 536.11,244.28 573.62,241.70 603.83,239.51"/>
    </edge>
    <edge id="1003#0" from="30" to="33" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="302.57,2.04 300.59,45.40 299.77,88.74 300.63,132.04">
        <lane id="1003#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="122.64" shape="304.16,2.11 302.19,45.45 301.37,88.74 302.09,124.69"/>
    </edge>
    <edge id="1003#1" from="33" to="13" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="300.63,132.04 303.62,179.92 308.25,227.78">
        <lane id="1003#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.61" shape="302.69,139.35 305.22,179.80 309.37,222.68"/>
    </edge>
    <edge id="1004#0" from="5" to="36" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="313.48,275.61 318.11,323.46 321.10,371.36">
        <lane id="1004#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="85.31" shape="315.55,280.39 319.71,323.34 322.34,365.42"/>
    </edge>
    <edge id="1004#1" from="36" to="39" name="Bahnhofstraße" priority="11" type="highway.secondary" shape="321.10,371.36 321.96,414.66 321.15,457.99 319.17,501.36">
        <lane id="1004#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="124.48" shape="322.82,377.01 323.56,414.66 322.75,458.04 320.77,501.43"/>
    </edge>
    <edge id="1010#0" from="40" to="43" name="Südring" priority="3" type="highway.residential" shape="0.00,133.99 50.05,131.67 100.13,130.34 150.23,130.00">
        <lane id="1010#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="139.89" shape="3.16,132.24 49.99,130.07 100.11,128.74 142.98,128.45"/>
    </edge>
    <edge id="1010#1" from="43" to="45" name="Südring" priority="3" type="highway.residential" shape="150.23,130.00 187.83,130.26 225.42,130.81">
        <lane id="1010#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.46" shape="157.66,128.45 187.85,128.66 218.12,129.10"/>
    </edge>
    <edge id="1010#2" from="45" to="33" name="Südring" priority="3" type="highway.residential" shape="225.42,130.81 263.03,131.46 300.63,132.04">
        <lane id="1010#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.83" shape="232.52,129.33 263.06,129.86 293.35,130.32"/>
    </edge>
    <edge id="1010#3" from="33" to="49" name="Südring" priority="3" type="highway.residential" shape="300.63,132.04 350.75,132.33 400.85,131.80 450.92,130.26">
        <lane id="1010#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="135.67" shape="308.07,130.48 350.75,130.73 400.82,130.20 443.71,128.88"/>
    </edge>
    <edge id="1010#4" from="49" to="52" name="Südring" priority="3" type="highway.residential" shape="450.92,130.26 500.97,127.77 551.00,124.52 601.01,120.91">
        <lane id="1010#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="139.81" shape="458.13,128.30 500.88,126.17 550.89,122.92 597.66,119.55"/>
    </edge>
    <edge id="1011#0" from="53" to="56" name="Nordgasse" priority="3" type="highway.residential" spreadType="center" shape="621.47,360.24 571.45,363.86 521.43,367.10 471.39,369.60">
        <lane id="1011#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="138.51" shape="616.80,360.58 571.45,363.86 521.43,367.10 478.57,369.24"/>
    </edge>
    <edge id="1011#1" from="56" to="36" name="Nordgasse" priority="3" type="highway.residential" spreadType="center" shape="471.39,369.60 421.32,371.13 371.23,371.66 321.10,371.36">
        <lane id="1011#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="135.83" shape="464.15,369.82 421.32,371.13 371.23,371.66 328.35,371.41"/>
    </edge>
    <edge id="1011#2" from="36" to="61" name="Nordgasse" priority="3" type="highway.residential" spreadType="center" shape="321.10,371.36 270.97,370.58 220.84,369.75 170.72,369.33">
        <lane id="1011#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="135.82" shape="313.77,371.25 270.97,370.58 220.84,369.75 177.96,369.39"/>
    </edge>
    <edge id="1011#3" from="61" to="64" name="Nordgasse" priority="3" type="highway.residential" spreadType="center" shape="170.72,369.33 120.61,369.68 70.53,371.01 20.49,373.33">
        <lane id="1011#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="138.33" shape="163.43,369.38 120.61,369.68 70.53,371.01 25.16,373.11"/>
    </edge>
    <edge id="1012#0" from="65" to="43" name="Westweg" priority="3" type="highway.residential" shape="152.17,0.00 150.19,43.36 149.37,86.70 150.23,130.00">
        <lane id="1012#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="122.71" shape="153.77,0.07 151.79,43.41 150.97,86.70 151.69,122.73"/>
    </edge>
    <edge id="1012#1" from="43" to="20" name="Westweg" priority="3" type="highway.residential" shape="150.23,130.00 152.60,169.91 156.19,209.79 160.47,249.67">
        <lane id="1012#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="101.88" shape="152.27,137.31 154.19,169.79 157.78,209.64 160.91,238.80"/>
    </edge>
    <edge id="1012#2" from="20" to="61" name="Westweg" priority="3" type="highway.residential" shape="160.47,249.67 164.76,289.53 168.35,329.41 170.72,369.33">
        <lane id="1012#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="103.62" shape="163.22,260.25 166.35,289.37 169.95,329.29 171.97,363.47"/>
    </edge>
    <edge id="1012#3" from="61" to="74" name="Westweg" priority="3" type="highway.residential" shape="170.72,369.33 171.57,412.62 170.76,455.96 168.78,499.32">
        <lane id="1012#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="124.47" shape="172.43,374.98 173.17,412.62 172.36,456.01 170.38,499.40"/>
    </edge>
    <edge id="1013#0" from="75" to="49" name="Ostweg" priority="3" type="highway.residential" shape="452.86,0.26 450.88,43.64 450.07,86.98 450.92,130.26">
        <lane id="1013#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="122.66" shape="454.46,0.34 452.48,43.69 451.67,86.98 452.38,122.93"/>
    </edge>
    <edge id="1013#1" from="49" to="25" name="Ostweg" priority="3" type="highway.residential" shape="450.92,130.26 453.28,170.19 456.87,210.07 461.16,249.93">
        <lane id="1013#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="105.37" shape="452.95,137.39 454.88,170.07 458.47,209.91 461.95,242.35"/>
    </edge>
    <edge id="1013#2" from="25" to="56" name="Ostweg" priority="3" type="highway.residential" shape="461.16,249.93 465.44,289.79 469.03,329.69 471.39,369.60">
        <lane id="1013#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="107.12" shape="463.54,257.11 467.03,289.64 470.63,329.57 472.65,363.82"/>
    </edge>
    <edge id="1013#3" from="56" to="84" name="Ostweg" priority="3" type="highway.residential" shape="471.39,369.60 472.25,412.89 471.43,456.23 469.45,499.60">
        <lane id="1013#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="124.53" shape="473.10,375.20 473.85,412.88 473.03,456.28 471.05,499.67"/>
    </edge>
    <edge id="1014#0" from="40" to="17" priority="10" type="highway.tertiary" shape="0.00,133.99 2.36,173.92 5.96,213.80 10.25,253.66">
        <lane id="1014#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="106.60" shape="1.79,137.13 3.96,173.80 7.55,213.64 10.75,243.33"/>
    </edge>
    <edge id="1014#1" from="17" to="64" priority="10" type="highway.tertiary" shape="10.25,253.66 14.53,293.52 18.13,333.42 20.49,373.33">
        <lane id="1014#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="106.54" shape="12.97,264.04 16.12,293.37 19.72,333.30 21.91,370.18"/>
    </edge>
    <edge id="1015#0" from="52" to="29" priority="10" type="highway.tertiary" shape="601.01,120.91 603.37,160.83 606.96,200.71 611.24,240.58">
        <lane id="1015#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.50" shape="602.80,124.05 604.96,160.71 608.55,200.55 612.05,233.14"/>
    </edge>
    <edge id="1015#1" from="29" to="53" priority="10" type="highway.tertiary" shape="611.24,240.58 615.52,280.44 619.11,320.32 621.47,360.24">
        <lane id="1015#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.05" shape="613.58,247.46 617.11,280.29 620.71,320.21 622.89,357.09"/>
    </edge>
    <edge id="1020" from="45" to="94" name="Sackgasse" priority="3" type="highway.residential" shape="225.42,130.81 224.60,95.85 224.90,60.86">
        <lane id="1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="62.69" shape="223.65,123.53 223.00,95.86 223.30,60.84"/>
    </edge>
    <tlLogic id="20" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="25" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <junction id="1" type="priority" x="334.93" y="251.93" incLanes="-1002#0_0 1000#3_0" intLanes=":1_0_0 :1_1_0 :1_2_0" shape="339.90,255.13 339.90,248.73 337.40,248.34 336.41,247.86 335.61,247.18 334.98,246.30 334.53,245.24 331.47,246.18 332.24,248.72 332.74,250.63 333.00,252.24 333.06,253.87 332.96,255.84 332.73,258.48 335.92,258.77 336.51,256.75 337.08,256.04 337.83,255.53 338.78,255.23">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="13" type="priority" x="308.25" y="227.78" incLanes="1003#1_0 1000#2_0" intLanes=":13_0_0 :13_1_0 :13_2_0" shape="314.31,230.65 314.95,227.52 312.92,226.64 312.16,225.90 311.59,224.97 311.18,223.84 310.96,222.52 304.59,223.14 304.39,225.23 303.96,226.03 303.31,226.67 302.44,227.14 301.35,227.45 301.95,230.60 304.55,230.12 306.50,229.82 308.13,229.73 309.76,229.83 311.71,230.14">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="17" type="priority" x="10.25" y="253.66" incLanes="-1014#1_0 -1001#0_0 -1001#0_1 1014#0_0" intLanes=":17_0_0 :17_1_0 :17_2_0 :17_3_0 :17_4_0 :17_5_0" shape="8.20,264.55 14.56,263.87 14.77,261.64 15.24,260.84 15.96,260.25 16.92,259.87 18.13,259.70 17.54,246.92 14.84,246.60 13.85,246.09 13.11,245.35 12.60,244.37 12.34,243.16 5.97,243.85">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="20" type="traffic_light" x="160.47" y="249.67" incLanes="-1012#2_0 -1001#1_0 -1001#1_1 1012#1_0 1001#0_0 1001#0_1" intLanes=":20_0_0 :20_1_0 :20_14_0 :20_3_0 :20_4_0 :20_4_1 :20_15_0 :20_7_0 :20_8_0 :20_16_0 :20_10_0 :20_11_0 :20_11_1 :20_17_0" shape="158.45,260.76 164.81,260.07 165.02,257.87 165.49,257.10 166.21,256.55 167.17,256.23 168.38,256.13 168.48,243.33 165.38,242.79 164.25,242.13 163.39,241.22 162.81,240.06 162.51,238.63 156.14,239.32 155.93,241.53 155.46,242.31 154.74,242.86 153.78,243.20 152.57,243.32 152.66,256.12 155.65,256.62 156.75,257.26 157.58,258.17 158.15,259.33">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="25" type="traffic_light" x="461.16" y="249.93" incLanes="-1013#2_0 -1002#2_0 1013#1_0 1002#0_0" intLanes=":25_0_0 :25_1_0 :25_12_0 :25_3_0 :25_4_0 :25_13_0 :25_6_0 :25_7_0 :25_14_0 :25_9_0 :25_10_0 :25_15_0" shape="458.77,257.63 465.13,256.94 465.34,254.71 465.81,253.91 466.53,253.32 467.49,252.94 468.70,252.78 468.39,246.38 465.91,246.01 464.99,245.44 464.29,244.61 463.81,243.52 463.55,242.18 457.18,242.87 456.98,245.09 456.50,245.88 455.79,246.46 454.82,246.82 453.61,246.97 453.82,253.37 456.36,253.78 457.29,254.36 458.01,255.20 458.50,256.29">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="29" type="priority" x="611.24" y="240.58" incLanes="-1015#1_0 1015#0_0 1002#1_0" intLanes=":29_0_0 :29_1_0 :29_2_0 :29_3_0 :29_4_0 :29_5_0" shape="608.81,247.97 615.17,247.29 613.64,232.97 607.27,233.65 607.07,235.89 606.60,236.71 605.88,237.31 604.92,237.72 603.71,237.92 604.17,244.30 606.56,244.57 607.44,245.07 608.11,245.80 608.56,246.77">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="30" type="dead_end" x="302.57" y="2.04" incLanes="-1003#0_0" intLanes="" shape="302.57,2.04 299.37,1.89 302.57,2.04"/>
    <junction id="33" type="priority" x="300.63" y="132.04" incLanes="-1003#1_0 -1010#3_0 1003#0_0 1010#2_0" intLanes=":33_0_0 :33_1_0 :33_12_0 :33_3_0 :33_4_0 :33_5_0 :33_6_0 :33_7_0 :33_13_0 :33_9_0 :33_10_0 :33_11_0" shape="297.90,139.65 304.29,139.25 304.60,137.03 305.10,136.26 305.85,135.71 306.83,135.38 308.04,135.28 308.08,128.88 305.68,128.40 304.83,127.81 304.21,126.99 303.83,125.94 303.69,124.66 297.29,124.79 296.89,127.00 296.35,127.77 295.58,128.31 294.59,128.63 293.37,128.72 293.27,135.12 295.72,135.66 296.61,136.29 297.27,137.16 297.70,138.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="36" type="priority" x="321.10" y="371.36" incLanes="-1004#1_0 1011#1_0 1004#0_0" intLanes=":36_0_0 :36_1_0 :36_2_0 :36_3_0 :36_4_0 :36_5_0 :36_7_0" shape="318.02,377.11 324.42,376.98 324.82,374.76 325.36,373.99 326.12,373.44 327.12,373.11 328.34,373.01 328.35,369.81 326.02,369.30 325.18,368.67 324.55,367.80 324.13,366.68 323.93,365.32 317.54,365.72 317.24,367.93 316.73,368.70 315.99,369.24 315.01,369.56 313.79,369.65 313.74,372.85 316.08,373.35 316.91,373.95 317.50,374.77 317.87,375.82">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="39" type="dead_end" x="319.17" y="501.36" incLanes="1004#1_0" intLanes="" shape="319.17,501.36 322.37,501.51 319.17,501.36"/>
    <junction id="40" type="priority" x="0.00" y="133.99" incLanes="-1014#0_0 -1010#0_0" intLanes=":40_0_0 :40_1_0" shape="-3.00,137.42 3.39,137.04 3.09,130.65 -0.47,131.53 -1.67,132.49 -2.50,133.79 -2.94,135.43">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="43" type="right_before_left" x="150.23" y="130.00" incLanes="-1012#1_0 -1010#1_0 1012#0_0 1010#0_0" intLanes=":43_0_0 :43_1_0 :43_2_0 :43_3_0 :43_4_0 :43_5_0 :43_6_0 :43_7_0 :43_8_0 :43_9_0 :43_10_0 :43_11_0" shape="147.48,137.59 153.87,137.22 154.18,135.00 154.69,134.23 155.43,133.68 156.41,133.35 157.63,133.25 157.67,126.85 155.27,126.38 154.43,125.80 153.81,124.99 153.43,123.96 153.29,122.69 146.89,122.82 146.49,125.05 145.95,125.83 145.18,126.39 144.19,126.73 142.97,126.85 143.01,133.25 145.38,133.72 146.23,134.32 146.87,135.17 147.28,136.26">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="45" type="right_before_left" x="225.42" y="130.81" incLanes="-1010#2_0 -1020_0 1010#1_0" intLanes=":45_0_0 :45_1_0 :45_2_0 :45_3_0 :45_4_0 :45_5_0" shape="232.44,134.13 232.55,127.73 230.32,127.22 229.53,126.62 228.95,125.78 228.59,124.71 228.45,123.41 222.05,123.56 221.66,125.78 221.12,126.55 220.36,127.09 219.37,127.41 218.15,127.50 218.05,133.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="49" type="right_before_left" x="450.92" y="130.26" incLanes="-1013#1_0 -1010#4_0 1013#0_0 1010#3_0" intLanes=":49_0_0 :49_1_0 :49_2_0 :49_3_0 :49_4_0 :49_5_0 :49_6_0 :49_7_0 :49_8_0 :49_9_0 :49_10_0 :49_11_0" shape="448.15,137.67 454.54,137.29 454.86,135.05 455.38,134.25 456.14,133.65 457.14,133.27 458.37,133.10 458.05,126.70 455.82,126.37 455.04,125.85 454.47,125.10 454.11,124.12 453.98,122.90 447.58,123.03 447.18,125.34 446.64,126.16 445.87,126.76 444.88,127.13 443.66,127.28 443.86,133.68 446.14,134.07 446.96,134.62 447.57,135.40 447.97,136.42">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="5" type="priority" x="313.48" y="275.61" incLanes="-1004#0_0 1000#0_0" intLanes=":5_0_0 :5_1_0 :5_2_0" shape="310.78,280.86 317.15,280.24 317.35,278.15 317.78,277.35 318.43,276.71 319.29,276.24 320.38,275.93 319.78,272.78 317.18,273.27 315.23,273.56 313.60,273.66 311.98,273.56 310.03,273.25 307.44,272.74 306.79,275.87 308.82,276.75 309.58,277.48 310.15,278.41 310.55,279.54">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="52" type="priority" x="601.01" y="120.91" incLanes="-1015#0_0 1010#4_0" intLanes=":52_0_0 :52_1_0" shape="598.00,124.34 604.39,123.96 603.46,120.41 602.49,119.22 601.18,118.41 599.53,117.99 597.54,117.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="53" type="priority" x="621.47" y="360.24" incLanes="1015#1_0" intLanes=":53_0_0" shape="624.48,357.00 618.09,357.38 617.98,358.22 617.79,358.53 617.51,358.75 617.14,358.91 616.69,358.98 616.92,362.17 619.31,361.87 621.24,361.35 622.73,360.60 623.76,359.62 624.35,358.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="56" type="right_before_left" x="471.39" y="369.60" incLanes="-1013#3_0 1011#0_0 1013#2_0" intLanes=":56_0_0 :56_1_0 :56_2_0 :56_3_0 :56_4_0 :56_5_0 :56_6_0" shape="468.30,375.30 474.70,375.17 475.10,372.85 475.65,372.02 476.42,371.41 477.42,371.02 478.65,370.84 478.49,367.64 476.24,367.30 475.43,366.77 474.83,365.99 474.43,364.98 474.25,363.73 467.86,364.11 467.55,366.34 467.04,367.13 466.29,367.71 465.31,368.08 464.10,368.22 464.20,371.42 466.44,371.80 467.24,372.33 467.81,373.09 468.17,374.08">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0100000" cont="0"/>
        <request index="3" response="0000011" foes="1100011" cont="0"/>
        <request index="4" response="0000010" foes="1100010" cont="0"/>
        <request index="5" response="0011100" foes="0011100" cont="0"/>
        <request index="6" response="0011011" foes="0011011" cont="0"/>
    </junction>
    <junction id="61" type="right_before_left" x="170.72" y="369.33" incLanes="-1012#3_0 1011#2_0 1012#2_0" intLanes=":61_0_0 :61_1_0 :61_2_0 :61_3_0 :61_4_0 :61_5_0 :61_6_0" shape="167.63,375.08 174.03,374.95 174.43,372.73 174.97,371.96 175.74,371.41 176.73,371.09 177.95,370.99 177.98,367.79 175.64,367.28 174.80,366.67 174.17,365.81 173.76,364.72 173.57,363.38 167.18,363.76 166.87,365.98 166.36,366.76 165.61,367.32 164.63,367.66 163.42,367.78 163.44,370.98 165.73,371.42 166.54,371.99 167.13,372.79 167.49,373.82">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0100000" cont="0"/>
        <request index="3" response="0000011" foes="1100011" cont="0"/>
        <request index="4" response="0000010" foes="1100010" cont="0"/>
        <request index="5" response="0011100" foes="0011100" cont="0"/>
        <request index="6" response="0011011" foes="0011011" cont="0"/>
    </junction>
    <junction id="64" type="priority" x="20.49" y="373.33" incLanes="1011#3_0 1014#1_0" intLanes=":64_0_0" shape="25.24,374.71 25.09,371.52 24.25,371.39 23.94,371.19 23.72,370.91 23.57,370.54 23.50,370.09 17.11,370.47 18.14,372.99 19.28,373.83 20.85,374.40 22.83,374.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="65" type="dead_end" x="152.17" y="0.00" incLanes="-1012#0_0" intLanes="" shape="152.17,0.00 148.97,-0.15 152.17,0.00"/>
    <junction id="74" type="dead_end" x="168.78" y="499.32" incLanes="1012#3_0" intLanes="" shape="168.78,499.32 171.98,499.47 168.78,499.32"/>
    <junction id="75" type="dead_end" x="452.86" y="0.26" incLanes="-1013#0_0" intLanes="" shape="452.86,0.26 449.67,0.12 452.86,0.26"/>
    <junction id="84" type="dead_end" x="469.45" y="499.60" incLanes="1013#3_0" intLanes="" shape="469.45,499.60 472.65,499.75 469.45,499.60"/>
    <junction id="9" type="priority" x="286.81" y="251.36" incLanes="1000#1_0 1001#1_0 1001#1_1" intLanes=":9_0_0 :9_0_1 :9_2_0 :9_3_0" shape="288.22,261.31 291.46,260.27 289.46,257.22 288.14,254.15 287.52,251.06 287.58,247.95 288.34,244.82 289.79,241.67 286.32,241.30 284.93,243.30 284.23,244.00 283.51,244.49 282.79,244.79 282.06,244.87 281.84,257.67 284.16,258.10 285.24,258.61 286.28,259.31 287.27,260.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0100" foes="0100" cont="0"/>
    </junction>
    <junction id="94" type="dead_end" x="224.90" y="60.86" incLanes="1020_0" intLanes="" shape="224.90,60.86 221.70,60.83 224.90,60.86"/>
    <junction id=":20_14_0" type="internal" x="160.10" y="255.00" incLanes=":20_2_0 1012#1_0" intLanes=":20_4_0 :20_4_1 :20_6_0 :20_7_0 :20_8_0 :20_11_0 :20_11_1 :20_13_0"/>
    <junction id=":20_15_0" type="internal" x="164.61" y="250.61" incLanes=":20_6_0 1001#0_0 1001#0_1" intLanes=":20_1_0 :20_2_0 :20_8_0 :20_9_0 :20_10_0 :20_11_0 :20_11_1"/>
    <junction id=":20_16_0" type="internal" x="160.85" y="244.38" incLanes=":20_9_0 -1012#2_0" intLanes=":20_0_0 :20_1_0 :20_4_0 :20_4_1 :20_6_0 :20_11_0 :20_11_1 :20_13_0"/>
    <junction id=":20_17_0" type="internal" x="156.58" y="248.82" incLanes=":20_13_0 -1001#1_0 -1001#1_1" intLanes=":20_1_0 :20_2_0 :20_3_0 :20_4_0 :20_4_1 :20_8_0 :20_9_0"/>
    <junction id=":25_12_0" type="internal" x="460.56" y="253.36" incLanes=":25_2_0 1013#1_0" intLanes=":25_4_0 :25_5_0 :25_6_0 :25_7_0 :25_10_0 :25_11_0"/>
    <junction id=":25_13_0" type="internal" x="464.47" y="250.70" incLanes=":25_5_0 1002#0_0" intLanes=":25_1_0 :25_2_0 :25_7_0 :25_8_0 :25_9_0 :25_10_0"/>
    <junction id=":25_14_0" type="internal" x="461.76" y="246.47" incLanes=":25_8_0 -1013#2_0" intLanes=":25_0_0 :25_1_0 :25_4_0 :25_5_0 :25_10_0 :25_11_0"/>
    <junction id=":25_15_0" type="internal" x="457.74" y="249.06" incLanes=":25_11_0 -1002#2_0" intLanes=":25_1_0 :25_2_0 :25_3_0 :25_4_0 :25_7_0 :25_8_0"/>
    <junction id=":33_12_0" type="internal" x="299.96" y="135.31" incLanes=":33_2_0 1003#0_0" intLanes=":33_4_0 :33_5_0 :33_6_0 :33_7_0 :33_10_0 :33_11_0"/>
    <junction id=":33_13_0" type="internal" x="301.61" y="128.61" incLanes=":33_8_0 -1003#1_0" intLanes=":33_0_0 :33_1_0 :33_4_0 :33_5_0 :33_10_0 :33_11_0"/>
    <junction id=":36_7_0" type="internal" x="321.85" y="368.12" incLanes=":36_6_0 -1004#1_0" intLanes=":36_0_0 :36_1_0 :36_3_0 :36_4_0"/>
    <connection from="-1001#0" to="1014#1" fromLane="0" toLane="0" via=":17_2_0" dir="r" state="M"/>
    <connection from="-1001#0" to="-1014#0" fromLane="1" toLane="0" via=":17_3_0" dir="l" state="M"/>
    <connection from="-1001#1" to="1012#2" fromLane="0" toLane="0" via=":20_3_0" tl="20" linkIndex="3" dir="r" state="O"/>
    <connection from="-1001#1" to="-1001#0" fromLane="0" toLane="0" via=":20_4_0" tl="20" linkIndex="4" dir="s" state="O"/>
    <connection from="-1001#1" to="-1001#0" fromLane="1" toLane="1" via=":20_4_1" tl="20" linkIndex="5" dir="s" state="O"/>
    <connection from="-1001#1" to="-1012#1" fromLane="1" toLane="0" via=":20_6_0" tl="20" linkIndex="6" dir="l" state="o"/>
    <connection from="-1002#0" to="1000#0" fromLane="0" toLane="0" via=":1_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1002#2" to="1013#2" fromLane="0" toLane="0" via=":25_3_0" tl="25" linkIndex="3" dir="r" state="O"/>
    <connection from="-1002#2" to="-1002#0" fromLane="0" toLane="0" via=":25_4_0" tl="25" linkIndex="4" dir="s" state="O"/>
    <connection from="-1002#2" to="-1013#1" fromLane="0" toLane="0" via=":25_5_0" tl="25" linkIndex="5" dir="l" state="o"/>
    <connection from="-1003#1" to="-1010#2" fromLane="0" toLane="0" via=":33_0_0" dir="r" state="M"/>
    <connection from="-1003#1" to="-1003#0" fromLane="0" toLane="0" via=":33_1_0" dir="s" state="M"/>
    <connection from="-1003#1" to="1010#3" fromLane="0" toLane="0" via=":33_2_0" dir="l" state="m"/>
    <connection from="-1004#0" to="1000#1" fromLane="0" toLane="0" via=":5_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1004#1" to="1011#2" fromLane="0" toLane="0" via=":36_0_0" dir="r" state="M"/>
    <connection from="-1004#1" to="-1004#0" fromLane="0" toLane="0" via=":36_1_0" dir="s" state="M"/>
    <connection from="-1010#0" to="1014#0" fromLane="0" toLane="0" via=":40_1_0" dir="r" state="M"/>
    <connection from="-1010#1" to="1012#1" fromLane="0" toLane="0" via=":43_3_0" dir="r" state="M"/>
    <connection from="-1010#1" to="-1010#0" fromLane="0" toLane="0" via=":43_4_0" dir="s" state="="/>
    <connection from="-1010#1" to="-1012#0" fromLane="0" toLane="0" via=":43_5_0" dir="l" state="="/>
    <connection from="-1010#2" to="-1010#1" fromLane="0" toLane="0" via=":45_0_0" dir="s" state="M"/>
    <connection from="-1010#2" to="1020" fromLane="0" toLane="0" via=":45_1_0" dir="l" state="="/>
    <connection from="-1010#3" to="1003#1" fromLane="0" toLane="0" via=":33_3_0" dir="r" state="m"/>
    <connection from="-1010#3" to="-1010#2" fromLane="0" toLane="0" via=":33_4_0" dir="s" state="m"/>
    <connection from="-1010#3" to="-1003#0" fromLane="0" toLane="0" via=":33_5_0" dir="l" state="m"/>
    <connection from="-1010#4" to="1013#1" fromLane="0" toLane="0" via=":49_3_0" dir="r" state="M"/>
    <connection from="-1010#4" to="-1010#3" fromLane="0" toLane="0" via=":49_4_0" dir="s" state="="/>
    <connection from="-1010#4" to="-1013#0" fromLane="0" toLane="0" via=":49_5_0" dir="l" state="="/>
    <connection from="-1012#1" to="-1010#0" fromLane="0" toLane="0" via=":43_0_0" dir="r" state="M"/>
    <connection from="-1012#1" to="-1012#0" fromLane="0" toLane="0" via=":43_1_0" dir="s" state="="/>
    <connection from="-1012#1" to="1010#1" fromLane="0" toLane="0" via=":43_2_0" dir="l" state="="/>
    <connection from="-1012#2" to="-1001#0" fromLane="0" toLane="0" via=":20_0_0" tl="20" linkIndex="0" dir="r" state="o"/>
    <connection from="-1012#2" to="-1012#1" fromLane="0" toLane="0" via=":20_1_0" tl="20" linkIndex="1" dir="s" state="o"/>
    <connection from="-1012#2" to="1001#1" fromLane="0" toLane="1" via=":20_2_0" tl="20" linkIndex="2" dir="l" state="o"/>
    <connection from="-1012#3" to="1011#3" fromLane="0" toLane="0" via=":61_0_0" dir="r" state="M"/>
    <connection from="-1012#3" to="-1012#2" fromLane="0" toLane="0" via=":61_1_0" dir="s" state="M"/>
    <connection from="-1013#1" to="-1010#3" fromLane="0" toLane="0" via=":49_0_0" dir="r" state="M"/>
    <connection from="-1013#1" to="-1013#0" fromLane="0" toLane="0" via=":49_1_0" dir="s" state="="/>
    <connection from="-1013#1" to="1010#4" fromLane="0" toLane="0" via=":49_2_0" dir="l" state="="/>
    <connection from="-1013#2" to="-1002#0" fromLane="0" toLane="0" via=":25_0_0" tl="25" linkIndex="0" dir="r" state="o"/>
    <connection from="-1013#2" to="-1013#1" fromLane="0" toLane="0" via=":25_1_0" tl="25" linkIndex="1" dir="s" state="o"/>
    <connection from="-1013#2" to="1002#1" fromLane="0" toLane="0" via=":25_2_0" tl="25" linkIndex="2" dir="l" state="o"/>
    <connection from="-1013#3" to="1011#1" fromLane="0" toLane="0" via=":56_0_0" dir="r" state="M"/>
    <connection from="-1013#3" to="-1013#2" fromLane="0" toLane="0" via=":56_1_0" dir="s" state="M"/>
    <connection from="-1014#0" to="1010#0" fromLane="0" toLane="0" via=":40_0_0" dir="l" state="M"/>
    <connection from="-1014#1" to="-1014#0" fromLane="0" toLane="0" via=":17_0_0" dir="s" state="m"/>
    <connection from="-1014#1" to="1001#0" fromLane="0" toLane="1" via=":17_1_0" dir="l" state="m"/>
    <connection from="-1015#0" to="-1010#4" fromLane="0" toLane="0" via=":52_0_0" dir="r" state="M"/>
    <connection from="-1015#1" to="-1002#2" fromLane="0" toLane="0" via=":29_0_0" dir="r" state="M"/>
    <connection from="-1015#1" to="-1015#0" fromLane="0" toLane="0" via=":29_1_0" dir="s" state="m"/>
    <connection from="-1020" to="1010#2" fromLane="0" toLane="0" via=":45_2_0" dir="r" state="M"/>
    <connection from="-1020" to="-1010#1" fromLane="0" toLane="0" via=":45_3_0" dir="l" state="="/>
    <connection from="1000#0" to="1004#0" fromLane="0" toLane="0" via=":5_1_0" dir="r" state="M"/>
    <connection from="1000#0" to="1000#1" fromLane="0" toLane="0" via=":5_2_0" dir="s" state="M"/>
    <connection from="1000#1" to="-1001#1" fromLane="0" toLane="0" via=":9_0_0" dir="r" state="M"/>
    <connection from="1000#1" to="-1001#1" fromLane="0" toLane="1" via=":9_0_1" dir="r" state="M"/>
    <connection from="1000#1" to="1000#2" fromLane="0" toLane="0" via=":9_2_0" dir="s" state="M"/>
    <connection from="1000#2" to="-1003#1" fromLane="0" toLane="0" via=":13_1_0" dir="r" state="M"/>
    <connection from="1000#2" to="1000#3" fromLane="0" toLane="0" via=":13_2_0" dir="s" state="M"/>
    <connection from="1000#3" to="1002#0" fromLane="0" toLane="0" via=":1_1_0" dir="r" state="M"/>
    <connection from="1000#3" to="1000#0" fromLane="0" toLane="0" via=":1_2_0" dir="s" state="M"/>
    <connection from="1001#0" to="-1012#1" fromLane="0" toLane="0" via=":20_10_0" tl="20" linkIndex="10" dir="r" state="O"/>
    <connection from="1001#0" to="1001#1" fromLane="0" toLane="0" via=":20_11_0" tl="20" linkIndex="11" dir="s" state="O"/>
    <connection from="1001#0" to="1001#1" fromLane="1" toLane="1" via=":20_11_1" tl="20" linkIndex="12" dir="s" state="O"/>
    <connection from="1001#0" to="1012#2" fromLane="1" toLane="0" via=":20_13_0" tl="20" linkIndex="13" dir="l" state="o"/>
    <connection from="1001#1" to="1000#2" fromLane="0" toLane="0" via=":9_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="1002#0" to="-1013#1" fromLane="0" toLane="0" via=":25_9_0" tl="25" linkIndex="9" dir="r" state="O"/>
    <connection from="1002#0" to="1002#1" fromLane="0" toLane="0" via=":25_10_0" tl="25" linkIndex="10" dir="s" state="O"/>
    <connection from="1002#0" to="1013#2" fromLane="0" toLane="0" via=":25_11_0" tl="25" linkIndex="11" dir="l" state="o"/>
    <connection from="1002#1" to="-1015#0" fromLane="0" toLane="0" via=":29_4_0" dir="r" state="M"/>
    <connection from="1002#1" to="1015#1" fromLane="0" toLane="0" via=":29_5_0" dir="l" state="M"/>
    <connection from="1003#0" to="1010#3" fromLane="0" toLane="0" via=":33_6_0" dir="r" state="M"/>
    <connection from="1003#0" to="1003#1" fromLane="0" toLane="0" via=":33_7_0" dir="s" state="M"/>
    <connection from="1003#0" to="-1010#2" fromLane="0" toLane="0" via=":33_8_0" dir="l" state="m"/>
    <connection from="1003#1" to="1000#3" fromLane="0" toLane="0" via=":13_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="1004#0" to="1004#1" fromLane="0" toLane="0" via=":36_5_0" dir="s" state="M"/>
    <connection from="1004#0" to="1011#2" fromLane="0" toLane="0" via=":36_6_0" dir="l" state="m"/>
    <connection from="1010#0" to="-1012#0" fromLane="0" toLane="0" via=":43_9_0" dir="r" state="M"/>
    <connection from="1010#0" to="1010#1" fromLane="0" toLane="0" via=":43_10_0" dir="s" state="="/>
    <connection from="1010#0" to="1012#1" fromLane="0" toLane="0" via=":43_11_0" dir="l" state="="/>
    <connection from="1010#1" to="1020" fromLane="0" toLane="0" via=":45_4_0" dir="r" state="M"/>
    <connection from="1010#1" to="1010#2" fromLane="0" toLane="0" via=":45_5_0" dir="s" state="="/>
    <connection from="1010#2" to="-1003#0" fromLane="0" toLane="0" via=":33_9_0" dir="r" state="m"/>
    <connection from="1010#2" to="1010#3" fromLane="0" toLane="0" via=":33_10_0" dir="s" state="m"/>
    <connection from="1010#2" to="1003#1" fromLane="0" toLane="0" via=":33_11_0" dir="l" state="m"/>
    <connection from="1010#3" to="-1013#0" fromLane="0" toLane="0" via=":49_9_0" dir="r" state="M"/>
    <connection from="1010#3" to="1010#4" fromLane="0" toLane="0" via=":49_10_0" dir="s" state="="/>
    <connection from="1010#3" to="1013#1" fromLane="0" toLane="0" via=":49_11_0" dir="l" state="="/>
    <connection from="1010#4" to="1015#0" fromLane="0" toLane="0" via=":52_1_0" dir="l" state="M"/>
    <connection from="1011#0" to="1013#3" fromLane="0" toLane="0" via=":56_2_0" dir="r" state="M"/>
    <connection from="1011#0" to="1011#1" fromLane="0" toLane="0" via=":56_3_0" dir="s" state="="/>
    <connection from="1011#0" to="-1013#2" fromLane="0" toLane="0" via=":56_4_0" dir="l" state="="/>
    <connection from="1011#1" to="1004#1" fromLane="0" toLane="0" via=":36_2_0" dir="r" state="m"/>
    <connection from="1011#1" to="1011#2" fromLane="0" toLane="0" via=":36_3_0" dir="s" state="m"/>
    <connection from="1011#1" to="-1004#0" fromLane="0" toLane="0" via=":36_4_0" dir="l" state="m"/>
    <connection from="1011#2" to="1012#3" fromLane="0" toLane="0" via=":61_2_0" dir="r" state="M"/>
    <connection from="1011#2" to="1011#3" fromLane="0" toLane="0" via=":61_3_0" dir="s" state="="/>
    <connection from="1011#2" to="-1012#2" fromLane="0" toLane="0" via=":61_4_0" dir="l" state="="/>
    <connection from="1011#3" to="-1014#1" fromLane="0" toLane="0" via=":64_0_0" dir="l" state="M"/>
    <connection from="1012#0" to="1010#1" fromLane="0" toLane="0" via=":43_6_0" dir="r" state="M"/>
    <connection from="1012#0" to="1012#1" fromLane="0" toLane="0" via=":43_7_0" dir="s" state="="/>
    <connection from="1012#0" to="-1010#0" fromLane="0" toLane="0" via=":43_8_0" dir="l" state="="/>
    <connection from="1012#1" to="1001#1" fromLane="0" toLane="0" via=":20_7_0" tl="20" linkIndex="7" dir="r" state="o"/>
    <connection from="1012#1" to="1012#2" fromLane="0" toLane="0" via=":20_8_0" tl="20" linkIndex="8" dir="s" state="o"/>
    <connection from="1012#1" to="-1001#0" fromLane="0" toLane="1" via=":20_9_0" tl="20" linkIndex="9" dir="l" state="o"/>
    <connection from="1012#2" to="1012#3" fromLane="0" toLane="0" via=":61_5_0" dir="s" state="="/>
    <connection from="1012#2" to="1011#3" fromLane="0" toLane="0" via=":61_6_0" dir="l" state="="/>
    <connection from="1013#0" to="1010#4" fromLane="0" toLane="0" via=":49_6_0" dir="r" state="M"/>
    <connection from="1013#0" to="1013#1" fromLane="0" toLane="0" via=":49_7_0" dir="s" state="="/>
    <connection from="1013#0" to="-1010#3" fromLane="0" toLane="0" via=":49_8_0" dir="l" state="="/>
    <connection from="1013#1" to="1002#1" fromLane="0" toLane="0" via=":25_6_0" tl="25" linkIndex="6" dir="r" state="o"/>
    <connection from="1013#1" to="1013#2" fromLane="0" toLane="0" via=":25_7_0" tl="25" linkIndex="7" dir="s" state="o"/>
    <connection from="1013#1" to="-1002#0" fromLane="0" toLane="0" via=":25_8_0" tl="25" linkIndex="8" dir="l" state="o"/>
    <connection from="1013#2" to="1013#3" fromLane="0" toLane="0" via=":56_5_0" dir="s" state="="/>
    <connection from="1013#2" to="1011#1" fromLane="0" toLane="0" via=":56_6_0" dir="l" state="="/>
    <connection from="1014#0" to="1001#0" fromLane="0" toLane="0" via=":17_4_0" dir="r" state="M"/>
    <connection from="1014#0" to="1014#1" fromLane="0" toLane="0" via=":17_5_0" dir="s" state="m"/>
    <connection from="1015#0" to="1015#1" fromLane="0" toLane="0" via=":29_2_0" dir="s" state="m"/>
    <connection from="1015#0" to="-1002#2" fromLane="0" toLane="0" via=":29_3_0" dir="l" state="m"/>
    <connection from="1015#1" to="1011#0" fromLane="0" toLane="0" via=":53_0_0" dir="l" state="M"/>
    <connection from=":1_0" to="1000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="1002#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_2" to="1000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_0" to="1000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_1" to="-1003#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_2" to="1000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_0" to="-1014#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_1" to="1001#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_2" to="1014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_3" to="-1014#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_4" to="1001#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_5" to="1014#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_0" to="-1001#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_1" to="-1012#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_2" to="1001#1" fromLane="0" toLane="1" via=":20_14_0" dir="l" state="m"/>
    <connection from=":20_14" to="1001#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":20_3" to="1012#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_4" to="-1001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_4" to="-1001#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20_6" to="-1012#1" fromLane="0" toLane="0" via=":20_15_0" dir="l" state="m"/>
    <connection from=":20_15" to="-1012#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20_7" to="1001#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_8" to="1012#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_9" to="-1001#0" fromLane="0" toLane="1" via=":20_16_0" dir="l" state="m"/>
    <connection from=":20_16" to="-1001#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":20_10" to="-1012#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_11" to="1001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_11" to="1001#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20_13" to="1012#2" fromLane="0" toLane="0" via=":20_17_0" dir="l" state="m"/>
    <connection from=":20_17" to="1012#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_0" to="-1002#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_1" to="-1013#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_2" to="1002#1" fromLane="0" toLane="0" via=":25_12_0" dir="l" state="m"/>
    <connection from=":25_12" to="1002#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_3" to="1013#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_4" to="-1002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_5" to="-1013#1" fromLane="0" toLane="0" via=":25_13_0" dir="l" state="m"/>
    <connection from=":25_13" to="-1013#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_6" to="1002#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_7" to="1013#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_8" to="-1002#0" fromLane="0" toLane="0" via=":25_14_0" dir="l" state="m"/>
    <connection from=":25_14" to="-1002#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_9" to="-1013#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_10" to="1002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_11" to="1013#2" fromLane="0" toLane="0" via=":25_15_0" dir="l" state="m"/>
    <connection from=":25_15" to="1013#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_0" to="-1002#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_1" to="-1015#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_2" to="1015#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_3" to="-1002#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_4" to="-1015#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_5" to="1015#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_0" to="-1010#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_1" to="-1003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_2" to="1010#3" fromLane="0" toLane="0" via=":33_12_0" dir="l" state="m"/>
    <connection from=":33_12" to="1010#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_3" to="1003#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_4" to="-1010#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_5" to="-1003#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_6" to="1010#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_7" to="1003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_8" to="-1010#2" fromLane="0" toLane="0" via=":33_13_0" dir="l" state="m"/>
    <connection from=":33_13" to="-1010#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_9" to="-1003#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_10" to="1010#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_11" to="1003#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_0" to="1011#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_1" to="-1004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_2" to="1004#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_3" to="1011#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_4" to="-1004#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_5" to="1004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_6" to="1011#2" fromLane="0" toLane="0" via=":36_7_0" dir="l" state="m"/>
    <connection from=":36_7" to="1011#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":40_0" to="1010#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":40_1" to="1014#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_0" to="-1010#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_1" to="-1012#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_2" to="1010#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":43_3" to="1012#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_4" to="-1010#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_5" to="-1012#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":43_6" to="1010#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_7" to="1012#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_8" to="-1010#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":43_9" to="-1012#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_10" to="1010#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_11" to="1012#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_0" to="-1010#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_1" to="1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_2" to="1010#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_3" to="-1010#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_4" to="1020" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_5" to="1010#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_0" to="-1010#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_1" to="-1013#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_2" to="1010#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":49_3" to="1013#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_4" to="-1010#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_5" to="-1013#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":49_6" to="1010#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_7" to="1013#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_8" to="-1010#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":49_9" to="-1013#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_10" to="1010#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_11" to="1013#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5_0" to="1000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_1" to="1004#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5_2" to="1000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_0" to="-1010#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_1" to="1015#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":53_0" to="1011#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":56_0" to="1011#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":56_1" to="-1013#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_2" to="1013#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":56_3" to="1011#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_4" to="-1013#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":56_5" to="1013#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_6" to="1011#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":61_0" to="1011#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_1" to="-1012#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_2" to="1012#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_3" to="1011#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_4" to="-1012#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":61_5" to="1012#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_6" to="1011#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":64_0" to="-1014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_0" to="-1001#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_0" to="-1001#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":9_2" to="1000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_3" to="1000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <roundabout nodes="1 13 5 9" edges="1000#0 1000#1 1000#2 1000#3"/>
</net>
