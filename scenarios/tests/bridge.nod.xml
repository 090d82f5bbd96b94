<?xml version="1.0" encoding="UTF-8"?>
<!-- Test net for the bridge tests: an uphill straight A-B (10 m rise over 447 m), a
     90 degree left curve B-C of radius 60 m at z = 10, a straight C-D. Built into
     bridge.net.xml by make_net.sh (netconvert), committed. -->
<nodes>
  <node id="A" x="0" y="0" z="0"/>
  <node id="B" x="400.000" y="200.000" z="10"/>
  <node id="C" x="426.833" y="280.498" z="10"/>
  <node id="D" x="292.669" y="548.827" z="10"/>
</nodes>
