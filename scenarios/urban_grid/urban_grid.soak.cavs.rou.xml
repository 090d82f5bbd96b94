<?xml version="1.0" encoding="UTF-8"?>
<!-- soak.yaml's CAV convoy: one closed loop of 10 edges (A1 -> A3 -> D3 -> D1 -> A1,
     about 1 km), repeated so the five CAVs drive it for the whole hour. -->
<routes>
    <route id="soak_loop" edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1 C1B1 B1A1" repeat="80"/>
    <vehicle id="cav0" depart="0.00" route="soak_loop" type="car" departLane="best" departSpeed="max"/>
    <vehicle id="cav1" depart="1.50" route="soak_loop" type="car" departLane="best" departSpeed="max"/>
    <vehicle id="cav2" depart="3.00" route="soak_loop" type="car" departLane="best" departSpeed="max"/>
    <vehicle id="cav3" depart="4.50" route="soak_loop" type="car" departLane="best" departSpeed="max"/>
    <vehicle id="cav4" depart="6.00" route="soak_loop" type="car" departLane="best" departSpeed="max"/>
</routes>
