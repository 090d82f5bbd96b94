<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="traffic0" type="truck" depart="0.00" departLane="best" departSpeed="max" from="1003#0" to="-1002#0" />
    <trip id="traffic1" type="mixed_car" depart="2.00" departLane="best" departSpeed="max" from="-1013#1" to="-1012#0" />
    <trip id="traffic2" type="mixed_car" depart="4.00" departLane="best" departSpeed="max" from="1010#3" to="1011#3" />
    <trip id="traffic3" type="mixed_car" depart="6.00" departLane="best" departSpeed="max" from="-1015#1" to="-1002#0" />
    <trip id="traffic4" type="mixed_car" depart="8.00" departLane="best" departSpeed="max" from="-1002#0" to="-1012#0" />
    <trip id="traffic5" type="mixed_car" depart="10.00" departLane="best" departSpeed="max" from="1003#0" to="1004#1" />
    <trip id="traffic6" type="mixed_car" depart="12.00" departLane="best" departSpeed="max" from="-1012#3" to="1010#1" />
    <trip id="traffic7" type="mixed_car" depart="14.00" departLane="best" departSpeed="max" from="1012#0" to="-1001#0" />
    <trip id="traffic8" type="mixed_car" depart="16.00" departLane="best" departSpeed="max" from="1012#0" to="1012#2" />
    <trip id="traffic9" type="mixed_car" depart="18.00" departLane="best" departSpeed="max" from="-1013#3" to="-1010#2" />
    <trip id="traffic10" type="mixed_car" depart="20.00" departLane="best" departSpeed="max" from="-1004#1" to="-1003#0" />
    <trip id="traffic11" type="mixed_car" depart="22.00" departLane="best" departSpeed="max" from="1012#0" to="1012#3" />
    <trip id="traffic12" type="mixed_car" depart="24.00" departLane="best" departSpeed="max" from="1000#2" to="1020" />
    <trip id="traffic13" type="mixed_car" depart="26.00" departLane="best" departSpeed="max" from="-1014#1" to="1004#1" />
    <trip id="traffic14" type="mixed_car" depart="28.00" departLane="best" departSpeed="max" from="1012#0" to="1010#3" />
    <trip id="traffic15" type="mixed_car" depart="30.00" departLane="best" departSpeed="max" from="1010#1" to="-1002#2" />
    <trip id="traffic16" type="mixed_car" depart="32.00" departLane="best" departSpeed="max" from="-1012#3" to="-1013#0" />
    <trip id="traffic17" type="truck" depart="34.00" departLane="best" departSpeed="max" from="-1004#1" to="-1012#0" />
    <trip id="traffic18" type="mixed_car" depart="36.00" departLane="best" departSpeed="max" from="-1004#1" to="-1013#0" />
    <trip id="traffic19" type="mixed_car" depart="38.00" departLane="best" departSpeed="max" from="1003#0" to="-1014#0" />
    <trip id="traffic20" type="mixed_car" depart="40.00" departLane="best" departSpeed="max" from="-1014#1" to="-1012#0" />
    <trip id="traffic21" type="mixed_car" depart="42.00" departLane="best" departSpeed="max" from="-1012#3" to="1015#1" />
    <trip id="traffic22" type="mixed_car" depart="44.00" departLane="best" departSpeed="max" from="-1010#3" to="1012#3" />
    <trip id="traffic23" type="mixed_car" depart="46.00" departLane="best" departSpeed="max" from="-1010#2" to="-1014#1" />
    <trip id="traffic24" type="truck" depart="48.00" departLane="best" departSpeed="max" from="1012#0" to="1013#2" />
    <trip id="traffic25" type="van" depart="50.00" departLane="best" departSpeed="max" from="-1012#3" to="-1002#0" />
    <trip id="traffic26" type="truck" depart="52.00" departLane="best" departSpeed="max" from="-1013#3" to="-1012#2" />
    <trip id="traffic27" type="mixed_car" depart="54.00" departLane="best" departSpeed="max" from="-1012#2" to="1020" />
    <trip id="traffic28" type="mixed_car" depart="56.00" departLane="best" departSpeed="max" from="1012#2" to="-1013#0" />
    <trip id="traffic29" type="mixed_car" depart="58.00" departLane="best" departSpeed="max" from="1003#0" to="1000#0" />
</routes>
