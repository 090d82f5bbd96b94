<?xml version="1.0" encoding="UTF-8"?>
<!-- The CAV convoy: one route drawn by randomTrips.py, driven by every CAV. -->
<routes>
    <trip id="cav0" depart="0.00" from="A4B4" to="H7H8" via="G8G7 B6A6 E6E5 G6F6" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav1" depart="1.50" from="A4B4" to="H7H8" via="G8G7 B6A6 E6E5 G6F6" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav2" depart="3.00" from="A4B4" to="H7H8" via="G8G7 B6A6 E6E5 G6F6" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav3" depart="4.50" from="A4B4" to="H7H8" via="G8G7 B6A6 E6E5 G6F6" type="car" departLane="best" departSpeed="max"/>
    <trip id="cav4" depart="6.00" from="A4B4" to="H7H8" via="G8G7 B6A6 E6E5 G6F6" type="car" departLane="best" departSpeed="max"/>
</routes>
