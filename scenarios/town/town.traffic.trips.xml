<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="veh0" type="mixed" depart="0.00" departLane="best" departSpeed="max" from="-2008" to="-2003#0"/>
    <trip id="veh1" type="mixed" depart="2.00" departLane="best" departSpeed="max" from="-2003#1" to="2001#3"/>
    <trip id="veh2" type="mixed" depart="4.00" departLane="best" departSpeed="max" from="-2008" to="2005#0"/>
    <trip id="veh3" type="mixed" depart="6.00" departLane="best" departSpeed="max" from="-2004#1" to="-2003#0"/>
    <trip id="veh4" type="mixed" depart="8.00" departLane="best" departSpeed="max" from="-2002#1" to="2001#2"/>
    <trip id="veh5" type="mixed" depart="10.00" departLane="best" departSpeed="max" from="-2008" to="2004#0"/>
    <trip id="veh6" type="mixed" depart="12.00" departLane="best" departSpeed="max" from="-2003#1" to="2004#1"/>
    <trip id="veh7" type="mixed" depart="14.00" departLane="best" departSpeed="max" from="2001#2" to="2005#1"/>
    <trip id="veh8" type="mixed" depart="16.00" departLane="best" departSpeed="max" from="-2004#1" to="2001#0"/>
    <trip id="veh9" type="mixed" depart="18.00" departLane="best" departSpeed="max" from="2006#1" to="2002#1"/>
    <trip id="veh10" type="mixed" depart="20.00" departLane="best" departSpeed="max" from="-2002#1" to="-2006#0"/>
    <trip id="veh11" type="mixed" depart="22.00" departLane="best" departSpeed="max" from="2002#0" to="2004#1"/>
    <trip id="veh12" type="mixed" depart="24.00" departLane="best" departSpeed="max" from="2001#2" to="2005#1"/>
    <trip id="veh13" type="mixed" depart="26.00" departLane="best" departSpeed="max" from="-2005#1" to="2008"/>
    <trip id="veh14" type="mixed" depart="28.00" departLane="best" departSpeed="max" from="2001#3" to="2004#1"/>
    <trip id="veh15" type="mixed" depart="30.00" departLane="best" departSpeed="max" from="2003#0" to="2004#1"/>
    <trip id="veh16" type="mixed" depart="32.00" departLane="best" departSpeed="max" from="-2008" to="-2003#0"/>
    <trip id="veh17" type="mixed" depart="34.00" departLane="best" departSpeed="max" from="-2003#1" to="2002#1"/>
    <trip id="veh18" type="mixed" depart="36.00" departLane="best" departSpeed="max" from="-2002#1" to="2001#3"/>
    <trip id="veh19" type="mixed" depart="38.00" departLane="best" departSpeed="max" from="-2008" to="2002#1"/>
    <trip id="veh20" type="mixed" depart="40.00" departLane="best" departSpeed="max" from="-2004#1" to="2001#2"/>
    <trip id="veh21" type="mixed" depart="42.00" departLane="best" departSpeed="max" from="-2008" to="2004#1"/>
    <trip id="veh22" type="mixed" depart="44.00" departLane="best" departSpeed="max" from="-2003#1" to="2005#1"/>
    <trip id="veh23" type="mixed" depart="46.00" departLane="best" departSpeed="max" from="-2003#0" to="2002#1"/>
    <trip id="veh24" type="mixed" depart="48.00" departLane="best" departSpeed="max" from="2002#0" to="2005#1"/>
    <trip id="veh25" type="mixed" depart="50.00" departLane="best" departSpeed="max" from="-2003#1" to="-2003#0"/>
    <trip id="veh26" type="mixed" depart="52.00" departLane="best" departSpeed="max" from="-2004#1" to="2002#1"/>
    <trip id="veh27" type="mixed" depart="54.00" departLane="best" departSpeed="max" from="2003#0" to="2002#1"/>
    <trip id="veh29" type="mixed" depart="58.00" departLane="best" departSpeed="max" from="-2003#1" to="2002#0"/>
</routes>
