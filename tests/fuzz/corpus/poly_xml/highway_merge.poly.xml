<?xml version="1.0" encoding="UTF-8"?>
<!-- Roadside buildings of highway_merge (hand-written, metres): warehouses south of the
     ramp that hide it from the main line until the merge, a noise-wall-like hall north
     of the westbound carriageway, an L-shaped depot at the merge. -->
<additional>
    <poly id="warehouse_1" type="building.warehouse" color="150,95,60" fill="1" layer="-1.00" shape="300.00,-60.00 420.00,-30.00 410.00,-12.00 290.00,-42.00 300.00,-60.00">
        <param key="height" value="11.0"/>
    </poly>
    <poly id="warehouse_2" type="building.warehouse" color="150,95,60" fill="1" layer="-1.00" shape="450.00,-36.00 560.00,-18.00 556.00,-9.00 446.00,-26.00 450.00,-36.00">
        <param key="height" value="9.0"/>
    </poly>
    <poly id="depot" type="building.industrial" color="150,95,60" fill="1" layer="-1.00" shape="700.00,-40.00 820.00,-40.00 820.00,-14.00 760.00,-14.00 760.00,-25.00 700.00,-25.00 700.00,-40.00">
        <param key="height" value="8.0"/>
    </poly>
    <poly id="hall_north" type="building" color="150,95,60" fill="1" layer="-1.00" shape="900.00,30.00 1150.00,30.00 1150.00,60.00 900.00,60.00 900.00,30.00">
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="office_north" type="building.office" color="150,95,60" fill="1" layer="-1.00" shape="300.00,32.00 340.00,32.00 340.00,70.00 300.00,70.00 300.00,32.00">
        <param key="height" value="25.0"/>
    </poly>
    <poly id="field" type="landuse.farmland" color="180,170,80" fill="1" layer="-2.00" shape="1200.00,-200.00 1600.00,-200.00 1600.00,-30.00 1200.00,-30.00 1200.00,-200.00"/>
</additional>
