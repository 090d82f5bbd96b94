<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-140.00,1700.00,16.00" origBoundary="0.00,-140.00,1700.00,16.00" projParameter="!"/>

    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" speed="25.00" length="7.89" width="3.50" shape="690.94,-12.45 698.83,-12.25"/>
    </edge>
    <edge id=":M_1" function="internal">
        <lane id=":M_1_0" index="0" speed="33.33" length="5.58" width="3.50" shape="693.24,-8.75 698.83,-8.75"/>
        <lane id=":M_1_1" index="1" speed="33.33" length="5.58" width="3.50" shape="693.24,-5.25 698.83,-5.25"/>
        <lane id=":M_1_2" index="2" speed="33.33" length="5.58" width="3.50" shape="693.24,-1.75 698.83,-1.75"/>
    </edge>
    <edge id=":T_0" function="internal">
        <lane id=":T_0_0" index="0" speed="33.33" length="8.24" width="3.50" shape="946.00,-12.25 948.48,-11.70 950.00,-10.50 951.52,-9.30 954.00,-8.75"/>
        <lane id=":T_0_1" index="1" speed="33.33" length="8.24" width="3.50" shape="946.00,-8.75 954.00,-8.75"/>
        <lane id=":T_0_2" index="2" speed="33.33" length="8.24" width="3.50" shape="946.00,-5.25 954.00,-5.25"/>
        <lane id=":T_0_3" index="3" speed="33.33" length="8.24" width="3.50" shape="946.00,-1.75 954.00,-1.75"/>
    </edge>

    <edge id="accel" from="M" to="T" priority="-1">
        <lane id="accel_0" index="0" speed="33.33" length="247.17" width="3.50" shape="698.83,-12.25 946.00,-12.25"/>
        <lane id="accel_1" index="1" speed="33.33" length="247.17" width="3.50" shape="698.83,-8.75 946.00,-8.75"/>
        <lane id="accel_2" index="2" speed="33.33" length="247.17" width="3.50" shape="698.83,-5.25 946.00,-5.25"/>
        <lane id="accel_3" index="3" speed="33.33" length="247.17" width="3.50" shape="698.83,-1.75 946.00,-1.75"/>
    </edge>
    <edge id="main_in" from="A" to="M" priority="-1">
        <lane id="main_in_0" index="0" speed="33.33" length="693.24" width="3.50" shape="0.00,-8.75 693.24,-8.75"/>
        <lane id="main_in_1" index="1" speed="33.33" length="693.24" width="3.50" shape="0.00,-5.25 693.24,-5.25"/>
        <lane id="main_in_2" index="2" speed="33.33" length="693.24" width="3.50" shape="0.00,-1.75 693.24,-1.75"/>
    </edge>
    <edge id="main_out" from="T" to="B" priority="-1">
        <lane id="main_out_0" index="0" speed="33.33" length="746.00" width="3.50" shape="954.00,-8.75 1700.00,-8.75"/>
        <lane id="main_out_1" index="1" speed="33.33" length="746.00" width="3.50" shape="954.00,-5.25 1700.00,-5.25"/>
        <lane id="main_out_2" index="2" speed="33.33" length="746.00" width="3.50" shape="954.00,-1.75 1700.00,-1.75"/>
    </edge>
    <edge id="ramp" from="R0" to="M" priority="-1" shape="250.00,-140.00 420.00,-70.00 560.00,-30.00 640.00,-12.75 696.00,-10.50 700.00,0.00">
        <lane id="ramp_0" index="0" speed="16.67" length="461.58" width="3.50" shape="250.67,-141.62 420.58,-71.66 560.43,-31.70 640.22,-14.49 690.94,-12.45"/>
    </edge>
    <edge id="west" from="WB0" to="WB1" priority="-1">
        <lane id="west_0" index="0" speed="33.33" length="1700.00" width="3.50" shape="1700.00,24.75 0.00,24.75"/>
        <lane id="west_1" index="1" speed="33.33" length="1700.00" width="3.50" shape="1700.00,21.25 0.00,21.25"/>
        <lane id="west_2" index="2" speed="33.33" length="1700.00" width="3.50" shape="1700.00,17.75 0.00,17.75"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>
    <junction id="B" type="dead_end" x="1700.00" y="0.00" incLanes="main_out_0 main_out_1 main_out_2" intLanes="" shape="1700.00,-10.50 1700.00,0.00"/>
    <junction id="M" type="priority" x="700.00" y="0.00" incLanes="ramp_0 main_in_0 main_in_1 main_in_2" intLanes=":M_0_0 :M_1_0 :M_1_1 :M_1_2" shape="698.83,0.00 698.83,-14.00 693.32,-14.11 688.56,-10.80 690.76,-10.71 692.39,-10.63 693.45,-10.57 693.95,-10.53 693.88,-10.51 693.24,-10.50 693.24,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="R0" type="dead_end" x="250.00" y="-140.00" incLanes="" intLanes="" shape="250.00,-140.00 251.33,-143.24"/>
    <junction id="T" type="zipper" x="950.00" y="0.00" incLanes="accel_0 accel_1 accel_2 accel_3" intLanes=":T_0_0 :T_0_1 :T_0_2 :T_0_3" shape="954.00,0.00 954.00,-10.50 950.96,-11.41 949.04,-13.09 947.81,-13.74 946.00,-14.00 946.00,0.00">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="WB0" type="dead_end" x="1700.00" y="16.00" incLanes="" intLanes="" shape="1700.00,16.00 1700.00,26.50"/>
    <junction id="WB1" type="dead_end" x="0.00" y="16.00" incLanes="west_0 west_1 west_2" intLanes="" shape="0.00,26.50 0.00,16.00"/>

    <connection from="accel" to="main_out" fromLane="0" toLane="0" via=":T_0_0" dir="s" state="Z"/>
    <connection from="accel" to="main_out" fromLane="1" toLane="0" via=":T_0_1" dir="s" state="Z"/>
    <connection from="accel" to="main_out" fromLane="2" toLane="1" keepClear="0" via=":T_0_2" dir="s" state="M"/>
    <connection from="accel" to="main_out" fromLane="3" toLane="2" keepClear="0" via=":T_0_3" dir="s" state="M"/>
    <connection from="main_in" to="accel" fromLane="0" toLane="1" via=":M_1_0" dir="s" state="M"/>
    <connection from="main_in" to="accel" fromLane="1" toLane="2" via=":M_1_1" dir="s" state="M"/>
    <connection from="main_in" to="accel" fromLane="2" toLane="3" via=":M_1_2" dir="s" state="M"/>
    <connection from="ramp" to="accel" fromLane="0" toLane="0" via=":M_0_0" dir="r" state="M"/>

    <connection from=":M_0" to="accel" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":M_1" to="accel" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M_1" to="accel" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":T_0" to="main_out" fromLane="3" toLane="2" dir="s" state="M"/>

</net>
