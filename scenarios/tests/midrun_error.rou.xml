<?xml version="1.0" encoding="UTF-8"?>
<!-- Two good cars, then one whose route names an edge the network lacks. With
     route-steps 1 SUMO reads it only about 1 s before its departure (t = 3 s), so the
     run fails mid-run, after steps have been written: the error path tests use. -->
<routes>
  <vType id="car" length="5.0" width="1.8" height="1.5" sigma="0" speedDev="0"/>
  <route id="r" edges="straight curve exit"/>
  <vehicle id="v0" type="car" route="r" depart="0" departSpeed="max"/>
  <vehicle id="v1" type="car" route="r" depart="1" departSpeed="max"/>
  <vehicle id="broken" type="car" depart="3">
    <route edges="straight no_such_edge"/>
  </vehicle>
</routes>
