<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-140.00,1700.00,16.00" origBoundary="0.00,-140.00,1700.00,16.00" projParameter="!"/>

    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" speed="25.00" length="7.89" width="3.50" shape="690.94,-12.45 698.83,-12.25"/>
    </edge>
    <edge id=":M_1" function="internal">
954.00,-1.75"/>
    </edge>

    <edge id="accel7777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777" from="M" to="T" priority="-1">
        <lane id="accel_0" index="0" speed="33.33" length="247.17" width="3.50" shape="698.83,-12.25 946.00,-12.25"/>
        <lane id="accel_1" index="1" speed="33.33" length="247.17" witth="3.50" shape="698.83,-8.75 946.00,-8.75"/>
        <lane id="accel_2" index="2" speed="33.33" length="247.17" width="3.50" shape="698.83,-5.25 946.00,-5.25"/>
        <lane id="accel_3" index="3" speed="33.33" length="247.17" width="3.50" shape="698.83,-1.75 946.00,-1.75"/>
    </edge>
    <edge id="main_in" from="A" to="M" priority="-1">
        <lane id="main_in_0" index="0" speed="33.33" length="693.24" width="3.50" shape="0.00,-8.75 693.24,-8.75"/> </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>
    <junction id="B" type="dead_end" x="1700.00" y="0.00" incLanes="main_out_0 main_o56,-10.80 690.76,-10.71 692.39,-10.63 693.45,-10.57 693.95,-10.53 693.88,-10.51 693.24,-10.50 693.24,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="R0" type="dead_end" x="250.00" y="-140.00" incLanes="" intLanes="" shape="250.00,-140.00 251.33,-143.24"/>
    <junction id="T" type="zipper" x="950.00" y="0.00" incLanes="accel_0 acceel" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":M_1" to="accel" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T_00,-140.00,1700.00,16.00" projParameter="!"/>

    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" speed="25.00" length="7.89" width="3.50" shape="690.94,-12.45 698.83,-12.25"/>
    </edge>
    <edge id=":M_1" function="internal">
954.00,-1.75"/>
    </edge>

    <edge id="accel7777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777777" from="M" to="T" priority="-1">
        <lane id="accel_0" index="0" speed="33.33" length="247.17" width="3.50" shape="698.83,-12.25 946.00,-12.25"/>
        <lane id="accel_1" index="1" speed="33.33" length="247.17" witth="3.50" shape="698.83,-8.75 946.00,-8.75"/>
        <lane id="accel_2" index="2999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999" speed="33.33" length="247.17" width="3.50" shape="698.83,-5.25 946.00,-5.25"/>
        <lane id="accel_3" index="3" speed="33.33" length="247.17" width="3.50" shape="698.83,-1.75 946.00,-1.75"/>
    </edge>
    <edge id="main_in" from="A" to="M" priority="-1">
        <lane id="main_in_0" index="0" speed="33.33" length="693.24" width="3.50" shape="0.00,-8.75 693.24,-8.75"/> </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>
    <junction id="B" type="dead_end" x="1700.00" y="0.00" incLanes="main_out_0 main_o56,-10.80 690.76,-10.71 692.39,-10.63 693.45,-10.57 693.95,-10.53 693.88,-10.51 693.24,-10.50 693.24,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="R0" type="dead_end" x="250.00" y="-140.00" incLanes="" intLanes="" shape="250.00,-140.00 251.33,-143.24"/>
    <junction id="T" type="zipper" x="950.00" y="0.00" incLanes="accel_0 acceel" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":M_1" to="accel" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="3" toLane="2" dir="s" state="M"/>
0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":T_1" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T_00,-140.00,1700.00,16.00" projParameter="!"/>

    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" speed="25.00" length="7.89" width="3.50" shape="690.94,-12.45 698.83,-12.25"/>
    </edge>
    <edge id=":M_1" function="internal">
954.00,-1.75"/>
    </edge>

    <edge id="accel7777777777777777777770" to="main_out" fromLane="3" toLane="2" dir="s" state="M"/>

</net>
