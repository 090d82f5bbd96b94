<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <route id="r_main" edges="main_in accel main_out"/>
    <route id="r_ramp" edges="ramp accel main_out"/>
    <route id="r_west" edges="west"/>
    <vehicle id="fill0" type="mixed" route="r_main" depart="0.00" departLane="0" departPos="40.00" departSpeed="max"/>
    <vehicle id="fill1" type="mixed" route="r_main" depart="0.00" departLane="0" departPos="190.00" departSpeed="max"/>
    <vehicle id="fill2" type="mixed" route="r_main" depart="0.00" departLane="0" departPos="340.00" departSpeed="max"/>
    <vehicle id="fill3" type="mixed" route="r_main" depart="0.00" departLane="0" departPos="490.00" departSpeed="max"/>
    <vehicle id="fill4" type="mixed" route="r_main" depart="0.00" departLane="0" departPos="640.00" departSpeed="max"/>
    <vehicle id="fill5" type="mixed" route="r_main" depart="0.00" departLane="1" departPos="90.00" departSpeed="max"/>
    <vehicle id="fill6" type="mixed" route="r_main" depart="0.00" departLane="1" departPos="240.00" departSpeed="max"/>
    <vehicle id="fill7" type="mixed" route="r_main" depart="0.00" departLane="1" departPos="390.00" departSpeed="max"/>
    <vehicle id="fill8" type="mixed" route="r_main" depart="0.00" departLane="1" departPos="540.00" departSpeed="max"/>
    <vehicle id="fill9" type="mixed" route="r_main" depart="0.00" departLane="2" departPos="140.00" departSpeed="max"/>
    <vehicle id="fill10" type="mixed" route="r_main" depart="0.00" departLane="2" departPos="290.00" departSpeed="max"/>
    <vehicle id="fill11" type="mixed" route="r_main" depart="0.00" departLane="2" departPos="440.00" departSpeed="max"/>
    <vehicle id="fill12" type="mixed" route="r_main" depart="0.00" departLane="2" departPos="590.00" departSpeed="max"/>
    <vehicle id="fill13" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="40.00" departSpeed="max"/>
    <vehicle id="fill14" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="190.00" departSpeed="max"/>
    <vehicle id="fill15" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="340.00" departSpeed="max"/>
    <vehicle id="fill16" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="490.00" departSpeed="max"/>
    <vehicle id="fill17" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="640.00" departSpeed="max"/>
    <vehicle id="fill18" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="790.00" departSpeed="max"/>
    <vehicle id="fill19" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="940.00" departSpeed="max"/>
    <vehicle id="fill20" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="1090.00" departSpeed="max"/>
    <vehicle id="fill21" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="1240.00" departSpeed="max"/>
    <vehicle id="fill22" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="1390.00" departSpeed="max"/>
    <vehicle id="fill23" type="mixed" route="r_west" depart="0.00" departLane="0" departPos="1540.00" departSpeed="max"/>
    <vehicle id="fill24" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="90.00" departSpeed="max"/>
    <vehicle id="fill25" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="240.00" departSpeed="max"/>
    <vehicle id="fill26" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="390.00" departSpeed="max"/>
    <vehicle id="fill27" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="540.00" departSpeed="max"/>
    <vehicle id="fill28" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="690.00" departSpeed="max"/>
    <vehicle id="fill29" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="840.00" departSpeed="max"/>
    <vehicle id="fill30" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="990.00" departSpeed="max"/>
    <vehicle id="fill31" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="1140.00" departSpeed="max"/>
    <vehicle id="fill32" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="1290.00" departSpeed="max"/>
    <vehicle id="fill33" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="1440.00" departSpeed="max"/>
    <vehicle id="fill34" type="mixed" route="r_west" depart="0.00" departLane="1" departPos="1590.00" departSpeed="max"/>
    <vehicle id="fill35" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="140.00" departSpeed="max"/>
    <vehicle id="fill36" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="290.00" departSpeed="max"/>
    <vehicle id="fill37" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="440.00" departSpeed="max"/>
    <vehicle id="fill38" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="590.00" departSpeed="max"/>
    <vehicle id="fill39" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="740.00" departSpeed="max"/>
    <vehicle id="fill40" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="890.00" departSpeed="max"/>
    <vehicle id="fill41" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="1040.00" departSpeed="max"/>
    <vehicle id="fill42" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="1190.00" departSpeed="max"/>
    <vehicle id="fill43" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="1340.00" departSpeed="max"/>
    <vehicle id="fill44" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="1490.00" departSpeed="max"/>
    <vehicle id="fill45" type="mixed" route="r_west" depart="0.00" departLane="2" departPos="1640.00" departSpeed="max"/>
    <vehicle id="cav0" type="car" route="r_main" depart="0.00" departLane="1" departSpeed="max"/>
    <flow id="f_main" type="mixed" route="r_main" begin="0.00" end="60.00" vehsPerHour="2000.00" departLane="best" departSpeed="max"/>
    <flow id="f_ramp" type="mixed" route="r_ramp" begin="0.00" end="60.00" vehsPerHour="500.00" departLane="best" departSpeed="max"/>
    <flow id="f_west" type="mixed" route="r_west" begin="0.00" end="60.00" vehsPerHour="1500.00" departLane="best" departSpeed="max"/>
    <vehicle id="cav1" type="car" route="r_ramp" depart="1.00" departLane="0" departSpeed="max"/>
    <vehicle id="cav2" type="car" route="r_main" depart="2.00" departLane="2" departSpeed="max"/>
    <vehicle id="cav3" type="car" route="r_main" depart="3.00" departLane="0" departSpeed="max"/>
    <vehicle id="cav4" type="car" route="r_main" depart="4.00" departLane="1" departSpeed="max"/>
</routes>
