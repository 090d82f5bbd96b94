<?xml version="1.0" encoding="UTF-8"?>
<!-- Buildings of the intersection scenario (hand-written, world frame, metres).
     The carriageway ends 6.4 m from each arm's centre line; the corner buildings stand
     3.1 m behind the kerb, so they hide the crossing arms until a vehicle is at the
     stop line: the occlusion cooperative perception is meant to remove. -->
<additional>
    <poly id="corner_ne" type="building" color="150,95,60" fill="1" layer="-1.00" shape="9.50,9.50 70.00,9.50 70.00,30.00 30.00,30.00 30.00,70.00 9.50,70.00 9.50,9.50">
        <param key="height" value="18.0"/>
    </poly>
    <poly id="corner_nw" type="building" color="150,95,60" fill="1" layer="-1.00" shape="-60.00,9.50 -9.50,9.50 -9.50,45.00 -60.00,45.00 -60.00,9.50">
        <param key="height" value="24.0"/>
    </poly>
    <poly id="corner_sw" type="building" color="150,95,60" fill="1" layer="-1.00" shape="-45.00,-45.00 -9.50,-45.00 -9.50,-9.50 -45.00,-9.50 -45.00,-45.00">
        <param key="height" value="12.0"/>
    </poly>
    <poly id="sw_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="-90.00,-40.00 -55.00,-40.00 -55.00,-9.50 -90.00,-9.50 -90.00,-40.00">
        <param key="height" value="9.0"/>
    </poly>
    <poly id="corner_se" type="building" color="150,95,60" fill="1" layer="-1.00" shape="9.50,-60.00 40.00,-60.00 40.00,-25.00 60.00,-25.00 60.00,-9.50 9.50,-9.50 9.50,-60.00">
        <param key="height" value="15.0"/>
    </poly>
    <poly id="north_e" type="building" color="150,95,60" fill="1" layer="-1.00" shape="9.50,90.00 40.00,90.00 40.00,140.00 9.50,140.00 9.50,90.00">
        <param key="height" value="10.0"/>
    </poly>
    <poly id="north_w" type="building" color="150,95,60" fill="1" layer="-1.00" shape="-40.00,100.00 -9.50,100.00 -9.50,150.00 -40.00,150.00 -40.00,100.00">
        <param key="height" value="20.0"/>
    </poly>
    <poly id="east_n" type="building" color="150,95,60" fill="1" layer="-1.00" shape="100.00,9.50 150.00,9.50 150.00,35.00 100.00,35.00 100.00,9.50">
        <param key="height" value="8.0"/>
    </poly>
    <poly id="east_s" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.00,-40.00 160.00,-40.00 160.00,-9.50 110.00,-9.50 110.00,-40.00">
        <param key="height" value="14.0"/>
    </poly>
    <poly id="west_n" type="building" color="150,95,60" fill="1" layer="-1.00" shape="-160.00,9.50 -110.00,9.50 -110.00,40.00 -160.00,40.00 -160.00,9.50">
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="south_e" type="building.house" color="150,95,60" fill="1" layer="-1.00" shape="12.00,-120.00 30.00,-120.00 30.00,-105.00 12.00,-105.00 12.00,-120.00"/>
    <poly id="park_sw" type="landuse.grass" color="80,140,60" fill="1" layer="-2.00" shape="-100.00,-100.00 -20.00,-100.00 -20.00,-60.00 -100.00,-60.00 -100.00,-100.00"/>
</additional>
