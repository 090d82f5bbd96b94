<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="cav0" depart="0.00" from="A1A2" to="D1E1" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav1" depart="1.00" from="A4A3" to="C1D1" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav2" depart="2.00" from="B4B3" to="E0E1" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav3" depart="3.00" from="E0E1" to="D4D3" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav4" depart="4.00" from="A1B1" to="E3D3" type="car" departLane="best" departSpeed="max"/>
</routes>
