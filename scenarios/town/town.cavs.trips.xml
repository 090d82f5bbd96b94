<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="cav0" type="car" depart="0.00" departLane="best" departSpeed="max" from="-2002#0" to="2004#1"/>
    <trip id="cav1" type="car" depart="1.00" departLane="best" departSpeed="max" from="-2002#1" to="2004#0"/>
    <trip id="cav2" type="car" depart="2.00" departLane="best" departSpeed="max" from="-2003#1" to="2005#1"/>
    <trip id="cav3" type="car" depart="3.00" departLane="best" departSpeed="max" from="-2008" to="2007"/>
    <trip id="cav4" type="car" depart="4.00" departLane="best" departSpeed="max" from="-2002#1" to="2004#1"/>
</routes>
