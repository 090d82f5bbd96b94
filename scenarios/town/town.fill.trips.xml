<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="fill0" type="mixed" depart="0.00" departLane="best" departPos="57.98" departSpeed="max" from="-2006#0" to="2002#1"/>
    <trip id="fill1" type="mixed" depart="0.12" departLane="best" departPos="3.01" departSpeed="max" from="-2003#1" to="-2006#0"/>
    <trip id="fill2" type="mixed" depart="0.24" departLane="best" departPos="18.04" departSpeed="max" from="-2003#0" to="-2002#0"/>
    <trip id="fill3" type="mixed" depart="0.36" departLane="best" departPos="13.11" departSpeed="max" from="2001#0" to="2008"/>
    <trip id="fill4" type="mixed" depart="0.48" departLane="best" departPos="46.50" departSpeed="max" from="-2006#0" to="2001#2"/>
    <trip id="fill5" type="mixed" depart="0.60" departLane="best" departPos="73.25" departSpeed="max" from="-2005#1" to="-2003#0"/>
    <trip id="fill7" type="mixed" depart="0.84" departLane="best" departPos="12.40" departSpeed="max" from="-2003#0" to="2008"/>
    <trip id="fill8" type="mixed" depart="0.96" departLane="best" departPos="0.76" departSpeed="max" from="2001#2" to="2008"/>
    <trip id="fill9" type="mixed" depart="1.08" departLane="best" departPos="61.67" departSpeed="max" from="-2006#0" to="2002#0"/>
    <trip id="fill10" type="mixed" depart="1.20" departLane="best" departPos="31.73" departSpeed="max" from="-2004#0" to="-2006#1"/>
    <trip id="fill11" type="mixed" depart="1.32" departLane="best" departPos="94.85" departSpeed="max" from="-2002#1" to="2004#0"/>
    <trip id="fill12" type="mixed" depart="1.44" departLane="best" departPos="104.01" departSpeed="max" from="-2006#1" to="-2002#0"/>
    <trip id="fill13" type="mixed" depart="1.56" departLane="best" departPos="37.97" departSpeed="max" from="2003#0" to="2004#0"/>
    <trip id="fill15" type="mixed" depart="1.80" departLane="best" departPos="8.61" departSpeed="max" from="2001#0" to="-2006#1"/>
    <trip id="fill16" type="mixed" depart="1.92" departLane="best" departPos="44.34" departSpeed="max" from="2004#0" to="2004#1"/>
    <trip id="fill18" type="mixed" depart="2.16" departLane="best" departPos="1.51" departSpeed="max" from="-2003#1" to="-2006#0"/>
    <trip id="fill19" type="mixed" depart="2.28" departLane="best" departPos="62.76" departSpeed="max" from="2003#0" to="2004#0"/>
    <trip id="fill20" type="mixed" depart="2.40" departLane="best" departPos="53.91" departSpeed="max" from="2007" to="2001#1"/>
    <trip id="fill21" type="mixed" depart="2.52" departLane="best" departPos="96.51" departSpeed="max" from="-2003#0" to="2001#1"/>
    <trip id="fill22" type="mixed" depart="2.64" departLane="best" departPos="9.44" departSpeed="max" from="2001#2" to="-2003#0"/>
    <trip id="fill23" type="mixed" depart="2.76" departLane="best" departPos="14.23" departSpeed="max" from="-2002#1" to="2003#1"/>
    <trip id="fill24" type="mixed" depart="2.88" departLane="best" departPos="86.45" departSpeed="max" from="-2003#1" to="2004#0"/>
</routes>
