<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written buildings next to tiny.net.xml (tests/sim_bridge/poly_*_test.cpp).
     Expected: 4 buildings (heights 12, 15, 6, 9 m), 1 ignored polygon, 2 warnings. -->
<additional>
    <!-- 20 x 10 m block, explicit height -->
    <poly id="b_rect" type="building" color="150,95,60" fill="1" shape="10.00,10.00 30.00,10.00 30.00,15.00 10.00,15.00 10.00,10.00">
        <param key="height" value="12"/>
    </poly>
    <!-- L-shape (non-convex), clockwise on purpose: 5 levels -> 15 m -->
    <poly id="b_l" type="building.apartments" shape="40.00,10.00 40.00,20.00 45.00,20.00 45.00,15.00 60.00,15.00 60.00,10.00">
        <param key="building:levels" value="5"/>
    </poly>
    <!-- house without height: the house default (6 m) -->
    <poly id="b_house" type="building.house" shape="70.00,-20.00 80.00,-20.00 80.00,-12.00 70.00,-12.00"/>
    <!-- plain building without height: the default (9 m) -->
    <poly id="b_plain" type="building" shape="10.00,-20.00 20.00,-20.00 20.00,-10.00 10.00,-10.00"/>
    <!-- not a building -->
    <poly id="pond" type="water" shape="50.00,-30.00 60.00,-30.00 60.00,-25.00"/>
    <poi id="tree" type="tree" x="5.00" y="5.00"/>
    <!-- broken: two distinct points only -->
    <poly id="b_line" type="building" shape="0.00,30.00 10.00,30.00 0.00,30.00"/>
    <!-- broken: a bow-tie -->
    <poly id="b_bowtie" type="building" shape="0.00,40.00 10.00,50.00 10.00,40.00 0.00,50.00"/>
</additional>
