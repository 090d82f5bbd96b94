<?xml version="1.0" encoding="UTF-8"?>
<!-- 120 km/h main line, 60 km/h ramp, 3.5 m motorway lanes. -->
<edges>
    <edge id="main_in" from="A" to="M" numLanes="3" speed="33.33" width="3.50"/>
    <edge id="accel" from="M" to="T" numLanes="4" speed="33.33" width="3.50"/>
    <edge id="main_out" from="T" to="B" numLanes="3" speed="33.33" width="3.50"/>
    <edge id="ramp" from="R0" to="M" numLanes="1" speed="16.67" width="3.50" shape="250.00,-140.00 420.00,-70.00 560.00,-30.00 640.00,-12.75 696.00,-10.50 700.00,0.00"/>
    <edge id="west" from="WB0" to="WB1" numLanes="3" speed="33.33" width="3.50"/>
</edges>
