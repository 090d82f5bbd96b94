<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 09:35:09.426930 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0"/>
    <end value="60"/>
    <fringe-factor value="5"/>
    <insertion-rate value="1800.0"/>
    <min-distance value="150.0"/>
    <net-file value="town.net.xml"/>
    <trip-attributes value="type=&quot;mixed&quot; departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <output-trip-file value="town.traffic.trips.xml"/>
    <prefix value="veh"/>
    <validate value="True"/>
</configuration>
-->

<!-- generated on 2026-12-12 09:35:09 by Eclipse SUMO duarouter Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="town.net.xml"/>
        <route-files value="town.traffic.trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="60"/>
    </time>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="veh0" type="mixed" depart="0.00" departLane="best" departSpeed="max">
        <route edges="-2008 -2006#0 -2003#0"/>
    </vehicle>
    <vehicle id="veh1" type="mixed" depart="2.00" departLane="best" departSpeed="max">
        <route edges="-2003#1 -2003#0 2001#1 2001#2 2001#3"/>
    </vehicle>
    <vehicle id="veh2" type="mixed" depart="4.00" departLane="best" departSpeed="max">
        <route edges="-2008 -2006#0 -2003#0 2001#1 2001#2 2005#0"/>
    </vehicle>
    <vehicle id="veh3" type="mixed" depart="6.00" departLane="best" departSpeed="max">
        <route edges="-2004#1 -2004#0 2001#2 2001#3 2002#0 -2006#1 -2006#0 -2003#0"/>
    </vehicle>
    <vehicle id="veh4" type="mixed" depart="8.00" departLane="best" departSpeed="max">
        <route edges="-2002#1 -2002#0 2001#0 2001#1 2001#2"/>
    </vehicle>
    <vehicle id="veh5" type="mixed" depart="10.00" departLane="best" departSpeed="max">
        <route edges="-2008 -2006#0 -2003#0 2001#1 2004#0"/>
    </vehicle>
    <vehicle id="veh6" type="mixed" depart="12.00" departLane="best" departSpeed="max">
        <route edges="-2003#1 -2003#0 2001#1 2004#0 2004#1"/>
    </vehicle>
    <vehicle id="veh7" type="mixed" depart="14.00" departLane="best" departSpeed="max">
        <route edges="2001#2 2005#0 2005#1"/>
    </vehicle>
    <vehicle id="veh8" type="mixed" depart="16.00" departLane="best" departSpeed="max">
        <route edges="-2004#1 -2004#0 2001#2 2001#3 2001#0"/>
    </vehicle>
    <vehicle id="veh9" type="mixed" depart="18.00" departLane="best" departSpeed="max">
        <route edges="2006#1 2002#1"/>
    </vehicle>
    <vehicle id="veh10" type="mixed" depart="20.00" departLane="best" departSpeed="max">
        <route edges="-2002#1 -2006#1 -2006#0"/>
    </vehicle>
    <vehicle id="veh11" type="mixed" depart="22.00" departLane="best" departSpeed="max">
        <route edges="2002#0 -2006#1 -2006#0 -2003#0 2001#1 2004#0 2004#1"/>
    </vehicle>
    <vehicle id="veh12" type="mixed" depart="24.00" departLane="best" departSpeed="max">
        <route edges="2001#2 2005#0 2005#1"/>
    </vehicle>
    <vehicle id="veh13" type="mixed" depart="26.00" departLane="best" departSpeed="max">
        <route edges="-2005#1 -2005#0 2001#3 2001#0 2003#0 2006#0 2008"/>
    </vehicle>
    <vehicle id="veh14" type="mixed" depart="28.00" departLane="best" departSpeed="max">
        <route edges="2001#3 2001#0 2001#1 2004#0 2004#1"/>
    </vehicle>
    <vehicle id="veh15" type="mixed" depart="30.00" departLane="best" departSpeed="max">
        <route edges="2003#0 2006#0 2006#1 -2002#0 2001#0 2001#1 2004#0 2004#1"/>
    </vehicle>
    <vehicle id="veh16" type="mixed" depart="32.00" departLane="best" departSpeed="max">
        <route edges="-2008 -2006#0 -2003#0"/>
    </vehicle>
    <vehicle id="veh17" type="mixed" depart="34.00" departLane="best" departSpeed="max">
        <route edges="-2003#1 -2003#0 2001#1 2001#2 2001#3 2002#0 2002#1"/>
    </vehicle>
    <vehicle id="veh18" type="mixed" depart="36.00" departLane="best" departSpeed="max">
        <route edges="-2002#1 -2002#0 2001#0 2001#1 2001#2 2001#3"/>
    </vehicle>
    <vehicle id="veh19" type="mixed" depart="38.00" departLane="best" departSpeed="max">
        <route edges="-2008 2006#1 2002#1"/>
    </vehicle>
    <vehicle id="veh20" type="mixed" depart="40.00" departLane="best" departSpeed="max">
        <route edges="-2004#1 -2004#0 2001#2"/>
    </vehicle>
    <vehicle id="veh21" type="mixed" depart="42.00" departLane="best" departSpeed="max">
        <route edges="-2008 -2006#0 -2003#0 2001#1 2004#0 2004#1"/>
    </vehicle>
    <vehicle id="veh22" type="mixed" depart="44.00" departLane="best" departSpeed="max">
        <route edges="-2003#1 -2003#0 2001#1 2001#2 2005#0 2005#1"/>
    </vehicle>
    <vehicle id="veh23" type="mixed" depart="46.00" departLane="best" departSpeed="max">
        <route edges="-2003#0 2001#1 2001#2 2001#3 2002#0 2002#1"/>
    </vehicle>
    <vehicle id="veh24" type="mixed" depart="48.00" departLane="best" departSpeed="max">
        <route edges="2002#0 -2006#1 -2006#0 -2003#0 2001#1 2001#2 2005#0 2005#1"/>
    </vehicle>
    <vehicle id="veh25" type="mixed" depart="50.00" departLane="best" departSpeed="max">
        <route edges="-2003#1 -2003#0"/>
    </vehicle>
    <vehicle id="veh26" type="mixed" depart="52.00" departLane="best" departSpeed="max">
        <route edges="-2004#1 -2004#0 2001#2 2001#3 2002#0 2002#1"/>
    </vehicle>
    <vehicle id="veh27" type="mixed" depart="54.00" departLane="best" departSpeed="max">
        <route edges="2003#0 2006#0 2006#1 2002#1"/>
    </vehicle>
    <vehicle id="veh29" type="mixed" depart="58.00" departLane="best" departSpeed="max">
        <route edges="-2003#1 -2003#0 2001#1 2001#2 2001#3 2002#0"/>
    </vehicle>
</routes>
