<?xml version="1.0" encoding="UTF-8"?>
<!-- Five cars along the uphill straight, the curve and the exit. speedDev 0 and
     sigma 0 make every run the same, so tests can assert exact behaviour. -->
<routes>
  <vType id="car" length="5.0" width="1.8" height="1.5" accel="2.6" decel="4.5" sigma="0"
         speedDev="0" minGap="2.5"/>
  <route id="r" edges="straight curve exit"/>
  <vehicle id="v0" type="car" route="r" depart="0" departSpeed="max"/>
  <vehicle id="v1" type="car" route="r" depart="2" departSpeed="max"/>
  <vehicle id="v2" type="car" route="r" depart="4" departSpeed="max"/>
  <vehicle id="v3" type="car" route="r" depart="6" departSpeed="max"/>
  <vehicle id="v4" type="car" route="r" depart="8" departSpeed="max"/>
</routes>
