<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <route id="r_NW" edges="N2C C2W"/>
    <route id="r_NS" edges="N2C C2S"/>
    <route id="r_NE" edges="N2C C2E"/>
    <route id="r_SE" edges="S2C C2E"/>
    <route id="r_SN" edges="S2C C2N"/>
    <route id="r_SW" edges="S2C C2W"/>
    <route id="r_EN" edges="E2C C2N"/>
    <route id="r_EW" edges="E2C C2W"/>
    <route id="r_ES" edges="E2C C2S"/>
    <route id="r_WS" edges="W2C C2S"/>
    <route id="r_WE" edges="W2C C2E"/>
    <route id="r_WN" edges="W2C C2N"/>
    <vehicle id="fill_N0" type="mixed" route="r_NW" depart="0.00" departLane="0" departPos="280.00" departSpeed="0.00"/>
    <vehicle id="fill_N1" type="mixed" route="r_NS" depart="0.00" departLane="1" departPos="218.00" departSpeed="0.00"/>
    <vehicle id="fill_N2" type="mixed" route="r_NE" depart="0.00" departLane="1" departPos="236.00" departSpeed="0.00"/>
    <vehicle id="fill_N3" type="mixed" route="r_NW" depart="0.00" departLane="0" departPos="174.00" departSpeed="0.00"/>
    <vehicle id="fill_N4" type="mixed" route="r_NS" depart="0.00" departLane="1" departPos="192.00" departSpeed="0.00"/>
    <vehicle id="fill_N5" type="mixed" route="r_NE" depart="0.00" departLane="1" departPos="130.00" departSpeed="0.00"/>
    <vehicle id="fill_S0" type="mixed" route="r_SE" depart="0.00" departLane="0" departPos="280.00" departSpeed="0.00"/>
    <vehicle id="fill_S1" type="mixed" route="r_SN" depart="0.00" departLane="1" departPos="218.00" departSpeed="0.00"/>
    <vehicle id="fill_S2" type="mixed" route="r_SW" depart="0.00" departLane="1" departPos="236.00" departSpeed="0.00"/>
    <vehicle id="fill_S3" type="mixed" route="r_SE" depart="0.00" departLane="0" departPos="174.00" departSpeed="0.00"/>
    <vehicle id="fill_S4" type="mixed" route="r_SN" depart="0.00" departLane="1" departPos="192.00" departSpeed="0.00"/>
    <vehicle id="fill_S5" type="mixed" route="r_SW" depart="0.00" departLane="1" departPos="130.00" departSpeed="0.00"/>
    <vehicle id="fill_E0" type="mixed" route="r_EN" depart="0.00" departLane="0" departPos="280.00" departSpeed="0.00"/>
    <vehicle id="fill_E1" type="mixed" route="r_EW" depart="0.00" departLane="1" departPos="218.00" departSpeed="0.00"/>
    <vehicle id="fill_E2" type="mixed" route="r_ES" depart="0.00" departLane="1" departPos="236.00" departSpeed="0.00"/>
    <vehicle id="fill_E3" type="mixed" route="r_EN" depart="0.00" departLane="0" departPos="174.00" departSpeed="0.00"/>
    <vehicle id="fill_E4" type="mixed" route="r_EW" depart="0.00" departLane="1" departPos="192.00" departSpeed="0.00"/>
    <vehicle id="fill_E5" type="mixed" route="r_ES" depart="0.00" departLane="1" departPos="130.00" departSpeed="0.00"/>
    <vehicle id="fill_W0" type="mixed" route="r_WS" depart="0.00" departLane="0" departPos="280.00" departSpeed="0.00"/>
    <vehicle id="fill_W1" type="mixed" route="r_WE" depart="0.00" departLane="1" departPos="218.00" departSpeed="0.00"/>
    <vehicle id="fill_W2" type="mixed" route="r_WN" depart="0.00" departLane="1" departPos="236.00" departSpeed="0.00"/>
    <vehicle id="fill_W3" type="mixed" route="r_WS" depart="0.00" departLane="0" departPos="174.00" departSpeed="0.00"/>
    <vehicle id="fill_W4" type="mixed" route="r_WE" depart="0.00" departLane="1" departPos="192.00" departSpeed="0.00"/>
    <vehicle id="fill_W5" type="mixed" route="r_WN" depart="0.00" departLane="1" departPos="130.00" departSpeed="0.00"/>
    <vehicle id="cav0" type="car" route="r_WE" depart="0.00" departLane="best" departPos="20.00" departSpeed="max"/>
    <flow id="f_NW" type="mixed" route="r_NW" begin="0.00" end="60.00" vehsPerHour="135.00" departLane="best" departSpeed="max"/>
    <flow id="f_NS" type="mixed" route="r_NS" begin="0.00" end="60.00" vehsPerHour="297.00" departLane="best" departSpeed="max"/>
    <flow id="f_NE" type="mixed" route="r_NE" begin="0.00" end="60.00" vehsPerHour="108.00" departLane="best" departSpeed="max"/>
    <flow id="f_SE" type="mixed" route="r_SE" begin="0.00" end="60.00" vehsPerHour="135.00" departLane="best" departSpeed="max"/>
    <flow id="f_SN" type="mixed" route="r_SN" begin="0.00" end="60.00" vehsPerHour="297.00" departLane="best" departSpeed="max"/>
    <flow id="f_SW" type="mixed" route="r_SW" begin="0.00" end="60.00" vehsPerHour="108.00" departLane="best" departSpeed="max"/>
    <flow id="f_EN" type="mixed" route="r_EN" begin="0.00" end="60.00" vehsPerHour="135.00" departLane="best" departSpeed="max"/>
    <flow id="f_EW" type="mixed" route="r_EW" begin="0.00" end="60.00" vehsPerHour="297.00" departLane="best" departSpeed="max"/>
    <flow id="f_ES" type="mixed" route="r_ES" begin="0.00" end="60.00" vehsPerHour="108.00" departLane="best" departSpeed="max"/>
    <flow id="f_WS" type="mixed" route="r_WS" begin="0.00" end="60.00" vehsPerHour="135.00" departLane="best" departSpeed="max"/>
    <flow id="f_WE" type="mixed" route="r_WE" begin="0.00" end="60.00" vehsPerHour="297.00" departLane="best" departSpeed="max"/>
    <flow id="f_WN" type="mixed" route="r_WN" begin="0.00" end="60.00" vehsPerHour="108.00" departLane="best" departSpeed="max"/>
    <vehicle id="cav1" type="car" route="r_SN" depart="1.00" departLane="best" departPos="50.00" departSpeed="max"/>
    <vehicle id="cav2" type="car" route="r_EW" depart="2.00" departLane="best" departPos="80.00" departSpeed="max"/>
    <vehicle id="cav3" type="car" route="r_NE" depart="3.00" departLane="best" departPos="110.00" departSpeed="max"/>
    <vehicle id="cav4" type="car" route="r_SW" depart="4.00" departLane="best" departPos="140.00" departSpeed="max"/>
</routes>
