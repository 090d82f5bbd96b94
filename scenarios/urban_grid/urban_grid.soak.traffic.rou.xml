<?xml version="1.0" encoding="UTF-8"?>
<!-- soak.yaml's background traffic: each trip of urban_grid.traffic.trips.xml as a flow
     that departs again every 60 s for the hour, so the first minute's density holds. -->
<routes>
    <flow id="veh0" begin="0.00" end="3600.00" period="60" from="D0E0" to="A1A0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh1" begin="1.50" end="3600.00" period="60" from="B2B3" to="B1B0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh2" begin="3.00" end="3600.00" period="60" from="E1E2" to="A2A3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh3" begin="4.50" end="3600.00" period="60" from="C0D0" to="A1A0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh4" begin="6.00" end="3600.00" period="60" from="B1B0" to="C2C3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh5" begin="7.50" end="3600.00" period="60" from="A1A0" to="B0C0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh6" begin="9.00" end="3600.00" period="60" from="D0E0" to="C3C2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh7" begin="10.50" end="3600.00" period="60" from="B1B0" to="C4C3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh8" begin="12.00" end="3600.00" period="60" from="D4C4" to="A0A1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh9" begin="13.50" end="3600.00" period="60" from="D4C4" to="D1E1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh10" begin="15.00" end="3600.00" period="60" from="E3E2" to="B3B4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh11" begin="16.50" end="3600.00" period="60" from="E0D0" to="C4D4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh12" begin="18.00" end="3600.00" period="60" from="C3B3" to="E3E4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh13" begin="19.50" end="3600.00" period="60" from="D4E4" to="D0C0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh14" begin="21.00" end="3600.00" period="60" from="E0E1" to="C4B4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh15" begin="22.50" end="3600.00" period="60" from="D2C2" to="A1A2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh16" begin="24.00" end="3600.00" period="60" from="B1B2" to="B2C2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh17" begin="25.50" end="3600.00" period="60" from="D0D1" to="B4B3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh18" begin="27.00" end="3600.00" period="60" from="B4B3" to="B1A1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh19" begin="28.50" end="3600.00" period="60" from="B2B1" to="E2E3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh20" begin="30.00" end="3600.00" period="60" from="D0E0" to="C4D4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh21" begin="31.50" end="3600.00" period="60" from="B0A0" to="D2D3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh22" begin="33.00" end="3600.00" period="60" from="B0A0" to="B4C4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh23" begin="34.50" end="3600.00" period="60" from="E4E3" to="D0E0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh24" begin="36.00" end="3600.00" period="60" from="C3C4" to="D1D2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh25" begin="37.50" end="3600.00" period="60" from="E0D0" to="D3D4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh26" begin="39.00" end="3600.00" period="60" from="B1B2" to="A1A0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh27" begin="40.50" end="3600.00" period="60" from="B3B2" to="B2B1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh28" begin="42.00" end="3600.00" period="60" from="B1A1" to="E3D3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh29" begin="43.50" end="3600.00" period="60" from="E1E0" to="B3B2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh30" begin="45.00" end="3600.00" period="60" from="D1C1" to="C0B0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh31" begin="46.50" end="3600.00" period="60" from="E2E1" to="C1C2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh32" begin="48.00" end="3600.00" period="60" from="B2B1" to="B1C1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh33" begin="49.50" end="3600.00" period="60" from="C3C4" to="B2B1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh34" begin="51.00" end="3600.00" period="60" from="C4B4" to="E1E2" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh35" begin="52.50" end="3600.00" period="60" from="E4E3" to="C2C3" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh36" begin="54.00" end="3600.00" period="60" from="A3A2" to="D0D1" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh37" begin="55.50" end="3600.00" period="60" from="D3E3" to="C0D0" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh38" begin="57.00" end="3600.00" period="60" from="A2A1" to="B4C4" type="mixed" departLane="best" departSpeed="max"/>
    <flow id="veh39" begin="58.50" end="3600.00" period="60" from="E4E3" to="C3B3" type="mixed" departLane="best" departSpeed="max"/>
</routes>
