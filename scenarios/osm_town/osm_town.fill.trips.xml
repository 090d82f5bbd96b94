<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <trip id="fill0" type="truck" depart="0.00" departLane="best" departPos="94.73" departSpeed="max" from="-1015#1" to="1002#1" />
    <trip id="fill1" type="mixed_car" depart="0.20" departLane="best" departPos="1.77" departSpeed="max" from="-1010#2" to="-1010#4" />
    <trip id="fill2" type="mixed_car" depart="0.40" departLane="best" departPos="19.47" departSpeed="max" from="-1004#1" to="-1001#0" />
    <trip id="fill3" type="mixed_car" depart="0.60" departLane="best" departPos="17.99" departSpeed="max" from="1000#3" to="1020" />
    <trip id="fill4" type="mixed_car" depart="0.80" departLane="best" departPos="73.55" departSpeed="max" from="-1014#1" to="1000#0" />
    <trip id="fill5" type="mixed_car" depart="1.00" departLane="best" departPos="90.02" departSpeed="max" from="-1013#2" to="-1002#2" />
    <trip id="fill6" type="mixed_car" depart="1.20" departLane="best" departPos="130.13" departSpeed="max" from="-1002#2" to="-1003#0" />
    <trip id="fill7" type="mixed_car" depart="1.40" departLane="best" departPos="82.61" departSpeed="max" from="-1004#0" to="1010#0" />
    <trip id="fill8" type="mixed_car" depart="1.60" departLane="best" departPos="54.17" departSpeed="max" from="-1001#1" to="-1015#0" />
    <trip id="fill9" type="mixed_car" depart="1.80" departLane="best" departPos="27.22" departSpeed="max" from="1013#1" to="-1010#2" />
    <trip id="fill10" type="mixed_car" depart="2.00" departLane="best" departPos="68.74" departSpeed="max" from="-1012#1" to="-1002#0" />
    <trip id="fill11" type="mixed_car" depart="2.20" departLane="best" departPos="5.23" departSpeed="max" from="1011#3" to="1000#1" />
    <trip id="fill12" type="mixed_car" depart="2.40" departLane="best" departPos="88.65" departSpeed="max" from="1010#3" to="1011#1" />
    <trip id="fill13" type="mixed_car" depart="2.60" departLane="best" departPos="78.39" departSpeed="max" from="-1013#3" to="1012#3" />
    <trip id="fill14" type="mixed_car" depart="2.80" departLane="best" departPos="31.64" departSpeed="max" from="1002#1" to="1002#1" />
</routes>
