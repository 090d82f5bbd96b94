<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="fill0" depart="0.00" from="C0C1" to="C3C2" type="mixed" departLane="best" departSpeed="max" departPos="68.27"/>
    <trip id="fill1" depart="0.15" from="B0B1" to="B1B2" type="mixed" departLane="best" departSpeed="max" departPos="2.30"/>
    <trip id="fill2" depart="0.30" from="A3A4" to="A0A1" type="mixed" departLane="best" departSpeed="max" departPos="13.04"/>
    <trip id="fill3" depart="0.45" from="C2D2" to="E4E3" type="mixed" departLane="best" departSpeed="max" departPos="54.93"/>
    <trip id="fill4" depart="0.60" from="B4C4" to="C0C1" type="mixed" departLane="best" departSpeed="max" departPos="54.75"/>
    <trip id="fill5" depart="0.75" from="B3B4" to="A2A1" type="mixed" departLane="best" departSpeed="max" departPos="66.65"/>
    <trip id="fill6" depart="0.90" from="D0C0" to="A3A2" type="mixed" departLane="best" departSpeed="max" departPos="5.55"/>
    <trip id="fill7" depart="1.05" from="A2B2" to="E3E2" type="mixed" departLane="best" departSpeed="max" departPos="8.53"/>
    <trip id="fill8" depart="1.20" from="D0D1" to="E3E4" type="mixed" departLane="best" departSpeed="max" departPos="2.77"/>
    <trip id="fill9" depart="1.35" from="B4C4" to="C2B2" type="mixed" departLane="best" departSpeed="max" departPos="72.62"/>
    <trip id="fill10" depart="1.50" from="B0C0" to="B2A2" type="mixed" departLane="best" departSpeed="max" departPos="19.64"/>
    <trip id="fill11" depart="1.65" from="A1A2" to="D1D0" type="mixed" departLane="best" departSpeed="max" departPos="64.68"/>
    <trip id="fill12" depart="1.80" from="C1B1" to="A1A2" type="mixed" departLane="best" departSpeed="max" departPos="56.52"/>
    <trip id="fill13" depart="1.95" from="D2D3" to="D1C1" type="mixed" departLane="best" departSpeed="max" departPos="26.03"/>
    <trip id="fill14" depart="2.10" from="D4E4" to="D0D1" type="mixed" departLane="best" departSpeed="max" departPos="49.09"/>
    <trip id="fill15" depart="2.25" from="C3C2" to="B1B2" type="mixed" departLane="best" departSpeed="max" departPos="36.08"/>
    <trip id="fill16" depart="2.40" from="D3E3" to="D1D2" type="mixed" departLane="best" departSpeed="max" departPos="27.40"/>
    <trip id="fill17" depart="2.55" from="D4D3" to="E0D0" type="mixed" departLane="best" departSpeed="max" departPos="3.45"/>
    <trip id="fill18" depart="2.70" from="A4B4" to="B1B0" type="mixed" departLane="best" departSpeed="max" departPos="1.21"/>
    <trip id="fill19" depart="2.85" from="D3C3" to="D0E0" type="mixed" departLane="best" departSpeed="max" departPos="43.02"/>
    <trip id="fill20" depart="3.00" from="E4E3" to="B4A4" type="mixed" departLane="best" departSpeed="max" departPos="16.56"/>
</routes>
