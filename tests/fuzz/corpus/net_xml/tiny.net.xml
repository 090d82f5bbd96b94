<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written test net with known coordinates (tests/sim_bridge/net_*_test.cpp).
     E0: J0 (0,0) -> J1 (100,0), two 3.2 m lanes at y = -4.8 and -1.6 (driving east).
     -E0: J1 -> J0, one 3.2 m lane at y = +1.6 (driving west).
     Road surface therefore spans y in [-6.4, 3.2] for x in [0, 100], plus J1's 4 m
     junction box x in [100, 104]. P: a pedestrian-only path at y = 20 (not road). -->
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="-500.00,-200.00" convBoundary="0.00,-6.40,104.00,20.00" origBoundary="500.00,200.00,604.00,220.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.00" length="5.00" width="3.20" shape="100.00,-1.60 102.00,-1.00 102.00,1.00 100.00,1.60"/>
    </edge>

    <edge id="E0" from="J0" to="J1" priority="1">
        <lane id="E0_0" index="0" speed="13.89" length="100.00" shape="0.00,-4.80 100.00,-4.80"/>
        <lane id="E0_1" index="1" speed="13.89" length="100.00" width="3.20" disallow="pedestrian" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="-E0" from="J1" to="J0" priority="1">
        <lane id="-E0_0" index="0" speed="13.89" length="100.00" width="3.20" allow="passenger truck bus" shape="100.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="P" from="J2" to="J3" priority="1">
        <lane id="P_0" index="0" speed="2.00" length="100.00" width="2.00" allow="pedestrian" shape="0.00,20.00 100.00,20.00"/>
    </edge>

    <junction id="J0" type="dead_end" x="0.00" y="0.00" incLanes="-E0_0" intLanes="" shape="0.00,3.20 0.00,-6.40"/>
    <junction id="J1" type="priority" x="100.00" y="0.00" incLanes="E0_0 E0_1" intLanes=":J1_0_0" shape="100.00,3.20 104.00,3.20 104.00,-6.40 100.00,-6.40"/>
    <junction id="J2" type="dead_end" x="0.00" y="20.00" incLanes="" intLanes=""/>
    <junction id="J3" type="dead_end" x="100.00" y="20.00" incLanes="P_0" intLanes=""/>

    <connection from="E0" to="-E0" fromLane="1" toLane="0" via=":J1_0_0" dir="t" state="M"/>
    <connection from=":J1_0" to="-E0" fromLane="0" toLane="0" dir="t" state="M"/>
</net>
