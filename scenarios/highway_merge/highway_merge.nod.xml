<?xml version="1.0" encoding="UTF-8"?>
<!-- Eastbound motorway (3 lanes) with an on-ramp merging at M through a 250 m
     acceleration lane that ends at T; westbound carriageway alongside (source for netconvert). -->
<nodes>
    <node id="A" x="0.0" y="0.0"/>
    <node id="M" x="700.0" y="0.0" type="priority"/>
    <node id="T" x="950.0" y="0.0" type="zipper"/>
    <node id="B" x="1700.0" y="0.0"/>
    <node id="R0" x="250.0" y="-140.0"/>
    <node id="WB0" x="1700.0" y="16.0"/>
    <node id="WB1" x="0.0" y="16.0"/>
</nodes>
