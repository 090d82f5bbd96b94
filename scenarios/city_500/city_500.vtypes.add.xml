<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="car" vClass="passenger" guiShape="passenger" length="4.50" width="1.80" height="1.50" minGap="2.50" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="50.00" color="0.8,0.8,0.8"/>
    <vTypeDistribution id="mixed">
        <vType id="mixed_car" vClass="passenger" guiShape="passenger" length="4.50" width="1.80" height="1.50" minGap="2.50" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="50.00" probability="0.75"/>
        <vType id="van" vClass="delivery" guiShape="delivery" length="5.20" width="2.00" height="2.30" minGap="2.50" accel="2.0" decel="4.0" sigma="0.5" maxSpeed="40.00" probability="0.12"/>
        <vType id="truck" vClass="truck" guiShape="truck" length="12.00" width="2.50" height="3.60" minGap="3.00" accel="1.3" decel="4.0" sigma="0.5" maxSpeed="25.00" probability="0.08"/>
        <vType id="bus" vClass="bus" guiShape="bus" length="12.00" width="2.55" height="3.20" minGap="3.00" accel="1.2" decel="4.0" sigma="0.5" maxSpeed="25.00" probability="0.05"/>
    </vTypeDistribution>
</additional>
