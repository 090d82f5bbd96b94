<?xml version="1.0" encoding="UTF-8"?>
<!-- A leader ahead of a follower on the straight; the test stops the leader and
     drives the follower into it with speed mode 0 (no safety checks).
     collisionMinGapFactor 0: only touching boxes count as a collision (the default
     counts any gap under minGap). -->
<routes>
  <vType id="car" length="5.0" width="1.8" height="1.5" accel="2.6" decel="4.5" sigma="0"
         speedDev="0" collisionMinGapFactor="0"/>
  <route id="r" edges="straight curve exit"/>
  <vehicle id="follow" type="car" route="r" depart="0" departPos="10" departSpeed="0"/>
  <vehicle id="lead" type="car" route="r" depart="0" departPos="60" departSpeed="0"/>
</routes>
