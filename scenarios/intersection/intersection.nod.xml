<?xml version="1.0" encoding="UTF-8"?>
<!-- Four-way signalised intersection at the origin, 300 m arms (source for netconvert). -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="traffic_light"/>
    <node id="N" x="0.0" y="300.0" type="priority"/>
    <node id="S" x="0.0" y="-300.0" type="priority"/>
    <node id="E" x="300.0" y="0.0" type="priority"/>
    <node id="W" x="-300.0" y="0.0" type="priority"/>
</nodes>
