<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="bldg_0_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,10.40 98.00,10.40 98.00,98.00 10.40,98.00 10.40,10.40">
        <param key="height" value="10.0"/>
    </poly>
    <poly id="bldg_0_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,10.40 189.60,10.40 189.60,98.00 102.00,98.00 102.00,10.40">
        <param key="height" value="15.1"/>
    </poly>
    <poly id="bldg_0_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,102.00 98.00,102.00 98.00,189.60 10.40,189.60 10.40,102.00">
        <param key="height" value="11.7"/>
    </poly>
    <poly id="bldg_0_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,102.00 189.60,102.00 189.60,189.60 102.00,189.60 102.00,102.00">
        <param key="height" value="8.7"/>
    </poly>
    <poly id="bldg_0_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,210.40 98.00,210.40 98.00,298.00 10.40,298.00 10.40,210.40">
        <param key="height" value="8.2"/>
    </poly>
    <poly id="bldg_0_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,210.40 189.60,210.40 189.60,298.00 102.00,298.00 102.00,210.40">
        <param key="height" value="22.9"/>
    </poly>
    <poly id="bldg_0_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="146.20,302.00 189.60,302.00 189.60,389.60 102.00,389.60 102.00,352.70 146.20,352.70 146.20,302.00">
        <param key="height" value="23.7"/>
    </poly>
    <poly id="bldg_0_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,410.40 98.00,410.40 98.00,456.30 63.70,456.30 63.70,498.00 10.40,498.00 10.40,410.40">
        <param key="height" value="15.8"/>
    </poly>
    <poly id="bldg_0_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,502.00 98.00,502.00 98.00,589.60 10.40,589.60 10.40,502.00">
        <param key="height" value="16.2"/>
    </poly>
    <poly id="bldg_0_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,610.40 189.60,610.40 189.60,698.00 145.00,698.00 145.00,653.80 102.00,653.80 102.00,610.40">
        <param key="height" value="17.4"/>
    </poly>
    <poly id="bldg_0_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,702.00 63.70,702.00 63.70,750.20 98.00,750.20 98.00,789.60 10.40,789.60 10.40,702.00">
        <param key="height" value="10.6"/>
    </poly>
    <poly id="bldg_0_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="134.50,702.00 189.60,702.00 189.60,789.60 102.00,789.60 102.00,747.10 134.50,747.10 134.50,702.00">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_0_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,810.40 98.00,810.40 98.00,898.00 10.40,898.00 10.40,810.40">
        <param key="height" value="25.9"/>
    </poly>
    <poly id="bldg_0_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,810.40 189.60,810.40 189.60,898.00 102.00,898.00 102.00,810.40">
        <param key="height" value="19.4"/>
    </poly>
    <poly id="bldg_0_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,902.00 189.60,902.00 189.60,989.60 102.00,989.60 102.00,902.00">
        <param key="height" value="16.7"/>
    </poly>
    <poly id="bldg_0_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1010.40 98.00,1010.40 98.00,1049.80 54.00,1049.80 54.00,1098.00 10.40,1098.00 10.40,1010.40">
        <param key="height" value="13.9"/>
    </poly>
    <poly id="bldg_0_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,1010.40 189.60,1010.40 189.60,1098.00 102.00,1098.00 102.00,1010.40">
        <param key="height" value="29.4"/>
    </poly>
    <poly id="bldg_0_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1102.00 98.00,1102.00 98.00,1189.60 10.40,1189.60 10.40,1102.00">
        <param key="height" value="26.9"/>
    </poly>
    <poly id="bldg_0_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="150.60,1102.00 189.60,1102.00 189.60,1189.60 102.00,1189.60 102.00,1139.60 150.60,1139.60 150.60,1102.00">
        <param key="height" value="26.1"/>
    </poly>
    <poly id="bldg_0_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1210.40 98.00,1210.40 98.00,1298.00 10.40,1298.00 10.40,1210.40">
        <param key="height" value="18.3"/>
    </poly>
    <poly id="bldg_0_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,1210.40 189.60,1210.40 189.60,1298.00 102.00,1298.00 102.00,1210.40">
        <param key="height" value="15.4"/>
    </poly>
    <poly id="bldg_0_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1302.00 54.20,1302.00 54.20,1334.20 98.00,1334.20 98.00,1389.60 10.40,1389.60 10.40,1302.00">
        <param key="height" value="11.5"/>
    </poly>
    <poly id="bldg_0_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,1302.00 189.60,1302.00 189.60,1389.60 102.00,1389.60 102.00,1302.00">
        <param key="height" value="9.9"/>
    </poly>
    <poly id="bldg_0_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1410.40 98.00,1410.40 98.00,1457.90 60.60,1457.90 60.60,1498.00 10.40,1498.00 10.40,1410.40">
        <param key="height" value="8.9"/>
    </poly>
    <poly id="bldg_0_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,1410.40 189.60,1410.40 189.60,1498.00 150.70,1498.00 150.70,1460.00 102.00,1460.00 102.00,1410.40">
        <param key="height" value="8.4"/>
    </poly>
    <poly id="bldg_0_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1502.00 98.00,1502.00 98.00,1589.60 10.40,1589.60 10.40,1502.00">
        <param key="height" value="28.6"/>
    </poly>
    <poly id="bldg_0_7_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,1502.00 189.60,1502.00 189.60,1589.60 102.00,1589.60 102.00,1502.00">
        <param key="height" value="12.0"/>
    </poly>
    <poly id="bldg_0_8_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1610.40 98.00,1610.40 98.00,1648.00 58.70,1648.00 58.70,1698.00 10.40,1698.00 10.40,1610.40">
        <param key="height" value="19.0"/>
    </poly>
    <poly id="bldg_0_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="102.00,1610.40 189.60,1610.40 189.60,1698.00 102.00,1698.00 102.00,1610.40">
        <param key="height" value="22.2"/>
    </poly>
    <poly id="bldg_0_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,1702.00 57.10,1702.00 57.10,1734.30 98.00,1734.30 98.00,1789.60 10.40,1789.60 10.40,1702.00">
        <param key="height" value="25.5"/>
    </poly>
    <poly id="bldg_0_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="150.60,1702.00 189.60,1702.00 189.60,1789.60 102.00,1789.60 102.00,1734.10 150.60,1734.10 150.60,1702.00">
        <param key="height" value="8.1"/>
    </poly>
    <poly id="bldg_1_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,10.40 298.00,10.40 298.00,98.00 210.40,98.00 210.40,10.40">
        <param key="height" value="23.3"/>
    </poly>
    <poly id="bldg_1_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,10.40 389.60,10.40 389.60,98.00 302.00,98.00 302.00,10.40">
        <param key="height" value="19.2"/>
    </poly>
    <poly id="bldg_1_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,102.00 298.00,102.00 298.00,189.60 210.40,189.60 210.40,102.00">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_1_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,102.00 389.60,102.00 389.60,189.60 302.00,189.60 302.00,102.00">
        <param key="height" value="24.5"/>
    </poly>
    <poly id="bldg_1_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,210.40 298.00,210.40 298.00,298.00 210.40,298.00 210.40,210.40">
        <param key="height" value="21.6"/>
    </poly>
    <poly id="bldg_1_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,210.40 389.60,210.40 389.60,298.00 302.00,298.00 302.00,210.40">
        <param key="height" value="13.4"/>
    </poly>
    <poly id="bldg_1_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,302.00 255.00,302.00 255.00,353.00 298.00,353.00 298.00,389.60 210.40,389.60 210.40,302.00">
        <param key="height" value="27.1"/>
    </poly>
    <poly id="bldg_1_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="353.00,302.00 389.60,302.00 389.60,389.60 302.00,389.60 302.00,352.10 353.00,352.10 353.00,302.00">
        <param key="height" value="28.2"/>
    </poly>
    <poly id="bldg_1_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,410.40 298.00,410.40 298.00,466.00 246.50,466.00 246.50,498.00 210.40,498.00 210.40,410.40">
        <param key="height" value="15.3"/>
    </poly>
    <poly id="bldg_1_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,410.40 389.60,410.40 389.60,498.00 302.00,498.00 302.00,410.40">
        <param key="height" value="20.9"/>
    </poly>
    <poly id="bldg_1_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,502.00 253.30,502.00 253.30,538.30 298.00,538.30 298.00,589.60 210.40,589.60 210.40,502.00">
        <param key="height" value="8.8"/>
    </poly>
    <poly id="bldg_1_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,502.00 389.60,502.00 389.60,589.60 302.00,589.60 302.00,502.00">
        <param key="height" value="8.8"/>
    </poly>
    <poly id="bldg_1_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,610.40 298.00,610.40 298.00,698.00 210.40,698.00 210.40,610.40">
        <param key="height" value="12.5"/>
    </poly>
    <poly id="bldg_1_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,610.40 389.60,610.40 389.60,698.00 302.00,698.00 302.00,610.40">
        <param key="height" value="9.7"/>
    </poly>
    <poly id="bldg_1_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,702.00 260.20,702.00 260.20,747.90 298.00,747.90 298.00,789.60 210.40,789.60 210.40,702.00">
        <param key="height" value="23.8"/>
    </poly>
    <poly id="bldg_1_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,810.40 298.00,810.40 298.00,898.00 210.40,898.00 210.40,810.40">
        <param key="height" value="17.8"/>
    </poly>
    <poly id="bldg_1_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,810.40 389.60,810.40 389.60,898.00 302.00,898.00 302.00,810.40">
        <param key="height" value="13.5"/>
    </poly>
    <poly id="bldg_1_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,902.00 262.10,902.00 262.10,941.00 298.00,941.00 298.00,989.60 210.40,989.60 210.40,902.00">
        <param key="height" value="29.5"/>
    </poly>
    <poly id="bldg_1_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1010.40 298.00,1010.40 298.00,1054.40 247.00,1054.40 247.00,1098.00 210.40,1098.00 210.40,1010.40">
        <param key="height" value="13.7"/>
    </poly>
    <poly id="bldg_1_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1010.40 389.60,1010.40 389.60,1098.00 302.00,1098.00 302.00,1010.40">
        <param key="height" value="22.3"/>
    </poly>
    <poly id="bldg_1_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1102.00 254.00,1102.00 254.00,1139.60 298.00,1139.60 298.00,1189.60 210.40,1189.60 210.40,1102.00">
        <param key="height" value="27.9"/>
    </poly>
    <poly id="bldg_1_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1102.00 389.60,1102.00 389.60,1189.60 302.00,1189.60 302.00,1102.00">
        <param key="height" value="16.3"/>
    </poly>
    <poly id="bldg_1_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1210.40 298.00,1210.40 298.00,1259.20 255.90,1259.20 255.90,1298.00 210.40,1298.00 210.40,1210.40">
        <param key="height" value="11.6"/>
    </poly>
    <poly id="bldg_1_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1210.40 389.60,1210.40 389.60,1298.00 349.10,1298.00 349.10,1262.10 302.00,1262.10 302.00,1210.40">
        <param key="height" value="24.4"/>
    </poly>
    <poly id="bldg_1_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1302.00 298.00,1302.00 298.00,1389.60 210.40,1389.60 210.40,1302.00">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_1_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1302.00 389.60,1302.00 389.60,1389.60 302.00,1389.60 302.00,1302.00">
        <param key="height" value="19.1"/>
    </poly>
    <poly id="bldg_1_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1410.40 298.00,1410.40 298.00,1462.70 250.10,1462.70 250.10,1498.00 210.40,1498.00 210.40,1410.40">
        <param key="height" value="13.5"/>
    </poly>
    <poly id="bldg_1_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1410.40 389.60,1410.40 389.60,1498.00 302.00,1498.00 302.00,1410.40">
        <param key="height" value="14.0"/>
    </poly>
    <poly id="bldg_1_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1502.00 298.00,1502.00 298.00,1589.60 210.40,1589.60 210.40,1502.00">
        <param key="height" value="30.0"/>
    </poly>
    <poly id="bldg_1_7_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1502.00 389.60,1502.00 389.60,1589.60 302.00,1589.60 302.00,1502.00">
        <param key="height" value="15.5"/>
    </poly>
    <poly id="bldg_1_8_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1610.40 298.00,1610.40 298.00,1657.90 265.50,1657.90 265.50,1698.00 210.40,1698.00 210.40,1610.40">
        <param key="height" value="20.0"/>
    </poly>
    <poly id="bldg_1_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="302.00,1610.40 389.60,1610.40 389.60,1698.00 351.70,1698.00 351.70,1648.10 302.00,1648.10 302.00,1610.40">
        <param key="height" value="29.4"/>
    </poly>
    <poly id="bldg_1_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,1702.00 256.30,1702.00 256.30,1739.30 298.00,1739.30 298.00,1789.60 210.40,1789.60 210.40,1702.00">
        <param key="height" value="22.6"/>
    </poly>
    <poly id="bldg_1_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="336.20,1702.00 389.60,1702.00 389.60,1789.60 302.00,1789.60 302.00,1740.30 336.20,1740.30 336.20,1702.00">
        <param key="height" value="26.0"/>
    </poly>
    <poly id="bldg_2_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,10.40 498.00,10.40 498.00,60.70 464.80,60.70 464.80,98.00 410.40,98.00 410.40,10.40">
        <param key="height" value="21.6"/>
    </poly>
    <poly id="bldg_2_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,102.00 498.00,102.00 498.00,189.60 410.40,189.60 410.40,102.00">
        <param key="height" value="14.2"/>
    </poly>
    <poly id="bldg_2_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,102.00 589.60,102.00 589.60,189.60 502.00,189.60 502.00,102.00">
        <param key="height" value="11.2"/>
    </poly>
    <poly id="bldg_2_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,210.40 498.00,210.40 498.00,298.00 410.40,298.00 410.40,210.40">
        <param key="height" value="19.3"/>
    </poly>
    <poly id="bldg_2_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,302.00 498.00,302.00 498.00,389.60 410.40,389.60 410.40,302.00">
        <param key="height" value="25.9"/>
    </poly>
    <poly id="bldg_2_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,302.00 589.60,302.00 589.60,389.60 502.00,389.60 502.00,302.00">
        <param key="height" value="16.3"/>
    </poly>
    <poly id="bldg_2_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,410.40 498.00,410.40 498.00,498.00 410.40,498.00 410.40,410.40">
        <param key="height" value="8.6"/>
    </poly>
    <poly id="bldg_2_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,410.40 589.60,410.40 589.60,498.00 502.00,498.00 502.00,410.40">
        <param key="height" value="17.7"/>
    </poly>
    <poly id="bldg_2_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,502.00 454.00,502.00 454.00,548.20 498.00,548.20 498.00,589.60 410.40,589.60 410.40,502.00">
        <param key="height" value="27.1"/>
    </poly>
    <poly id="bldg_2_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="538.40,502.00 589.60,502.00 589.60,589.60 502.00,589.60 502.00,554.00 538.40,554.00 538.40,502.00">
        <param key="height" value="25.0"/>
    </poly>
    <poly id="bldg_2_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,610.40 498.00,610.40 498.00,698.00 410.40,698.00 410.40,610.40">
        <param key="height" value="24.7"/>
    </poly>
    <poly id="bldg_2_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,610.40 589.60,610.40 589.60,698.00 552.70,698.00 552.70,661.80 502.00,661.80 502.00,610.40">
        <param key="height" value="8.3"/>
    </poly>
    <poly id="bldg_2_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,702.00 458.90,702.00 458.90,742.30 498.00,742.30 498.00,789.60 410.40,789.60 410.40,702.00">
        <param key="height" value="16.0"/>
    </poly>
    <poly id="bldg_2_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,702.00 589.60,702.00 589.60,789.60 502.00,789.60 502.00,702.00">
        <param key="height" value="15.4"/>
    </poly>
    <poly id="bldg_2_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,810.40 498.00,810.40 498.00,852.10 454.30,852.10 454.30,898.00 410.40,898.00 410.40,810.40">
        <param key="height" value="10.1"/>
    </poly>
    <poly id="bldg_2_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,810.40 589.60,810.40 589.60,898.00 502.00,898.00 502.00,810.40">
        <param key="height" value="9.4"/>
    </poly>
    <poly id="bldg_2_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,902.00 465.90,902.00 465.90,937.50 498.00,937.50 498.00,989.60 410.40,989.60 410.40,902.00">
        <param key="height" value="19.8"/>
    </poly>
    <poly id="bldg_2_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,902.00 589.60,902.00 589.60,989.60 502.00,989.60 502.00,902.00">
        <param key="height" value="9.4"/>
    </poly>
    <poly id="bldg_2_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1010.40 498.00,1010.40 498.00,1049.60 451.40,1049.60 451.40,1098.00 410.40,1098.00 410.40,1010.40">
        <param key="height" value="12.7"/>
    </poly>
    <poly id="bldg_2_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1102.00 465.80,1102.00 465.80,1132.90 498.00,1132.90 498.00,1189.60 410.40,1189.60 410.40,1102.00">
        <param key="height" value="14.4"/>
    </poly>
    <poly id="bldg_2_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,1102.00 589.60,1102.00 589.60,1189.60 502.00,1189.60 502.00,1102.00">
        <param key="height" value="24.4"/>
    </poly>
    <poly id="bldg_2_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1210.40 498.00,1210.40 498.00,1298.00 410.40,1298.00 410.40,1210.40">
        <param key="height" value="19.8"/>
    </poly>
    <poly id="bldg_2_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,1210.40 589.60,1210.40 589.60,1298.00 502.00,1298.00 502.00,1210.40">
        <param key="height" value="25.0"/>
    </poly>
    <poly id="bldg_2_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1302.00 498.00,1302.00 498.00,1389.60 410.40,1389.60 410.40,1302.00">
        <param key="height" value="29.3"/>
    </poly>
    <poly id="bldg_2_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="550.10,1302.00 589.60,1302.00 589.60,1389.60 502.00,1389.60 502.00,1342.20 550.10,1342.20 550.10,1302.00">
        <param key="height" value="12.3"/>
    </poly>
    <poly id="bldg_2_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1410.40 498.00,1410.40 498.00,1462.40 447.80,1462.40 447.80,1498.00 410.40,1498.00 410.40,1410.40">
        <param key="height" value="18.8"/>
    </poly>
    <poly id="bldg_2_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,1410.40 589.60,1410.40 589.60,1498.00 502.00,1498.00 502.00,1410.40">
        <param key="height" value="16.8"/>
    </poly>
    <poly id="bldg_2_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1502.00 456.70,1502.00 456.70,1554.00 498.00,1554.00 498.00,1589.60 410.40,1589.60 410.40,1502.00">
        <param key="height" value="10.9"/>
    </poly>
    <poly id="bldg_2_7_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,1502.00 589.60,1502.00 589.60,1589.60 502.00,1589.60 502.00,1502.00">
        <param key="height" value="26.2"/>
    </poly>
    <poly id="bldg_2_8_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1610.40 498.00,1610.40 498.00,1645.70 449.20,1645.70 449.20,1698.00 410.40,1698.00 410.40,1610.40">
        <param key="height" value="9.0"/>
    </poly>
    <poly id="bldg_2_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,1610.40 589.60,1610.40 589.60,1698.00 502.00,1698.00 502.00,1610.40">
        <param key="height" value="27.6"/>
    </poly>
    <poly id="bldg_2_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="410.40,1702.00 465.80,1702.00 465.80,1738.40 498.00,1738.40 498.00,1789.60 410.40,1789.60 410.40,1702.00">
        <param key="height" value="20.0"/>
    </poly>
    <poly id="bldg_2_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="502.00,1702.00 589.60,1702.00 589.60,1789.60 502.00,1789.60 502.00,1702.00">
        <param key="height" value="26.5"/>
    </poly>
    <poly id="bldg_3_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,10.40 698.00,10.40 698.00,63.80 665.10,63.80 665.10,98.00 610.40,98.00 610.40,10.40">
        <param key="height" value="18.3"/>
    </poly>
    <poly id="bldg_3_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,10.40 789.60,10.40 789.60,98.00 702.00,98.00 702.00,10.40">
        <param key="height" value="9.2"/>
    </poly>
    <poly id="bldg_3_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,102.00 698.00,102.00 698.00,189.60 610.40,189.60 610.40,102.00">
        <param key="height" value="8.4"/>
    </poly>
    <poly id="bldg_3_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,102.00 789.60,102.00 789.60,189.60 702.00,189.60 702.00,102.00">
        <param key="height" value="11.9"/>
    </poly>
    <poly id="bldg_3_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,210.40 698.00,210.40 698.00,298.00 610.40,298.00 610.40,210.40">
        <param key="height" value="8.1"/>
    </poly>
    <poly id="bldg_3_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,210.40 789.60,210.40 789.60,298.00 702.00,298.00 702.00,210.40">
        <param key="height" value="12.2"/>
    </poly>
    <poly id="bldg_3_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,302.00 698.00,302.00 698.00,389.60 610.40,389.60 610.40,302.00">
        <param key="height" value="11.5"/>
    </poly>
    <poly id="bldg_3_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,302.00 789.60,302.00 789.60,389.60 702.00,389.60 702.00,302.00">
        <param key="height" value="26.8"/>
    </poly>
    <poly id="bldg_3_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,410.40 698.00,410.40 698.00,498.00 610.40,498.00 610.40,410.40">
        <param key="height" value="12.2"/>
    </poly>
    <poly id="bldg_3_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,410.40 789.60,410.40 789.60,498.00 740.30,498.00 740.30,453.80 702.00,453.80 702.00,410.40">
        <param key="height" value="17.8"/>
    </poly>
    <poly id="bldg_3_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,502.00 789.60,502.00 789.60,589.60 702.00,589.60 702.00,502.00">
        <param key="height" value="15.7"/>
    </poly>
    <poly id="bldg_3_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,610.40 789.60,610.40 789.60,698.00 751.60,698.00 751.60,653.80 702.00,653.80 702.00,610.40">
        <param key="height" value="18.2"/>
    </poly>
    <poly id="bldg_3_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,702.00 698.00,702.00 698.00,789.60 610.40,789.60 610.40,702.00">
        <param key="height" value="28.7"/>
    </poly>
    <poly id="bldg_3_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,702.00 789.60,702.00 789.60,789.60 702.00,789.60 702.00,702.00">
        <param key="height" value="12.6"/>
    </poly>
    <poly id="bldg_3_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,810.40 698.00,810.40 698.00,898.00 610.40,898.00 610.40,810.40">
        <param key="height" value="18.7"/>
    </poly>
    <poly id="bldg_3_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,810.40 789.60,810.40 789.60,898.00 702.00,898.00 702.00,810.40">
        <param key="height" value="15.3"/>
    </poly>
    <poly id="bldg_3_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,902.00 655.50,902.00 655.50,943.40 698.00,943.40 698.00,989.60 610.40,989.60 610.40,902.00">
        <param key="height" value="15.6"/>
    </poly>
    <poly id="bldg_3_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="735.60,902.00 789.60,902.00 789.60,989.60 702.00,989.60 702.00,944.90 735.60,944.90 735.60,902.00">
        <param key="height" value="8.9"/>
    </poly>
    <poly id="bldg_3_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1010.40 698.00,1010.40 698.00,1098.00 610.40,1098.00 610.40,1010.40">
        <param key="height" value="22.8"/>
    </poly>
    <poly id="bldg_3_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,1010.40 789.60,1010.40 789.60,1098.00 702.00,1098.00 702.00,1010.40">
        <param key="height" value="17.4"/>
    </poly>
    <poly id="bldg_3_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1102.00 698.00,1102.00 698.00,1189.60 610.40,1189.60 610.40,1102.00">
        <param key="height" value="22.3"/>
    </poly>
    <poly id="bldg_3_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="745.60,1102.00 789.60,1102.00 789.60,1189.60 702.00,1189.60 702.00,1140.00 745.60,1140.00 745.60,1102.00">
        <param key="height" value="29.3"/>
    </poly>
    <poly id="bldg_3_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1210.40 698.00,1210.40 698.00,1298.00 610.40,1298.00 610.40,1210.40">
        <param key="height" value="15.7"/>
    </poly>
    <poly id="bldg_3_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,1210.40 789.60,1210.40 789.60,1298.00 702.00,1298.00 702.00,1210.40">
        <param key="height" value="8.3"/>
    </poly>
    <poly id="bldg_3_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1302.00 698.00,1302.00 698.00,1389.60 610.40,1389.60 610.40,1302.00">
        <param key="height" value="21.3"/>
    </poly>
    <poly id="bldg_3_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="738.00,1302.00 789.60,1302.00 789.60,1389.60 702.00,1389.60 702.00,1334.10 738.00,1334.10 738.00,1302.00">
        <param key="height" value="12.0"/>
    </poly>
    <poly id="bldg_3_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1410.40 698.00,1410.40 698.00,1498.00 610.40,1498.00 610.40,1410.40">
        <param key="height" value="20.7"/>
    </poly>
    <poly id="bldg_3_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,1410.40 789.60,1410.40 789.60,1498.00 744.80,1498.00 744.80,1466.90 702.00,1466.90 702.00,1410.40">
        <param key="height" value="14.3"/>
    </poly>
    <poly id="bldg_3_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1502.00 698.00,1502.00 698.00,1589.60 610.40,1589.60 610.40,1502.00">
        <param key="height" value="14.9"/>
    </poly>
    <poly id="bldg_3_7_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,1502.00 789.60,1502.00 789.60,1589.60 702.00,1589.60 702.00,1502.00">
        <param key="height" value="15.1"/>
    </poly>
    <poly id="bldg_3_8_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1610.40 698.00,1610.40 698.00,1698.00 610.40,1698.00 610.40,1610.40">
        <param key="height" value="9.1"/>
    </poly>
    <poly id="bldg_3_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="702.00,1610.40 789.60,1610.40 789.60,1698.00 702.00,1698.00 702.00,1610.40">
        <param key="height" value="12.3"/>
    </poly>
    <poly id="bldg_3_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="610.40,1702.00 698.00,1702.00 698.00,1789.60 610.40,1789.60 610.40,1702.00">
        <param key="height" value="12.7"/>
    </poly>
    <poly id="bldg_4_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,10.40 989.60,10.40 989.60,98.00 902.00,98.00 902.00,10.40">
        <param key="height" value="10.6"/>
    </poly>
    <poly id="bldg_4_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,102.00 867.10,102.00 867.10,145.70 898.00,145.70 898.00,189.60 810.40,189.60 810.40,102.00">
        <param key="height" value="17.6"/>
    </poly>
    <poly id="bldg_4_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,210.40 989.60,210.40 989.60,298.00 948.60,298.00 948.60,247.30 902.00,247.30 902.00,210.40">
        <param key="height" value="19.3"/>
    </poly>
    <poly id="bldg_4_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,302.00 898.00,302.00 898.00,389.60 810.40,389.60 810.40,302.00">
        <param key="height" value="19.2"/>
    </poly>
    <poly id="bldg_4_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="946.20,302.00 989.60,302.00 989.60,389.60 902.00,389.60 902.00,350.80 946.20,350.80 946.20,302.00">
        <param key="height" value="18.9"/>
    </poly>
    <poly id="bldg_4_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,410.40 898.00,410.40 898.00,453.60 852.70,453.60 852.70,498.00 810.40,498.00 810.40,410.40">
        <param key="height" value="22.9"/>
    </poly>
    <poly id="bldg_4_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,410.40 989.60,410.40 989.60,498.00 943.00,498.00 943.00,454.50 902.00,454.50 902.00,410.40">
        <param key="height" value="29.2"/>
    </poly>
    <poly id="bldg_4_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,502.00 861.50,502.00 861.50,537.60 898.00,537.60 898.00,589.60 810.40,589.60 810.40,502.00">
        <param key="height" value="24.7"/>
    </poly>
    <poly id="bldg_4_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,502.00 989.60,502.00 989.60,589.60 902.00,589.60 902.00,502.00">
        <param key="height" value="23.2"/>
    </poly>
    <poly id="bldg_4_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,610.40 898.00,610.40 898.00,698.00 810.40,698.00 810.40,610.40">
        <param key="height" value="27.7"/>
    </poly>
    <poly id="bldg_4_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,610.40 989.60,610.40 989.60,698.00 902.00,698.00 902.00,610.40">
        <param key="height" value="26.4"/>
    </poly>
    <poly id="bldg_4_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,702.00 898.00,702.00 898.00,789.60 810.40,789.60 810.40,702.00">
        <param key="height" value="22.0"/>
    </poly>
    <poly id="bldg_4_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,810.40 898.00,810.40 898.00,898.00 810.40,898.00 810.40,810.40">
        <param key="height" value="12.1"/>
    </poly>
    <poly id="bldg_4_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,810.40 989.60,810.40 989.60,898.00 902.00,898.00 902.00,810.40">
        <param key="height" value="24.9"/>
    </poly>
    <poly id="bldg_4_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,902.00 898.00,902.00 898.00,989.60 810.40,989.60 810.40,902.00">
        <param key="height" value="22.7"/>
    </poly>
    <poly id="bldg_4_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="954.50,902.00 989.60,902.00 989.60,989.60 902.00,989.60 902.00,940.80 954.50,940.80 954.50,902.00">
        <param key="height" value="20.8"/>
    </poly>
    <poly id="bldg_4_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1010.40 898.00,1010.40 898.00,1098.00 810.40,1098.00 810.40,1010.40">
        <param key="height" value="13.0"/>
    </poly>
    <poly id="bldg_4_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1102.00 856.70,1102.00 856.70,1150.60 898.00,1150.60 898.00,1189.60 810.40,1189.60 810.40,1102.00">
        <param key="height" value="18.7"/>
    </poly>
    <poly id="bldg_4_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,1102.00 989.60,1102.00 989.60,1189.60 902.00,1189.60 902.00,1102.00">
        <param key="height" value="10.5"/>
    </poly>
    <poly id="bldg_4_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1210.40 898.00,1210.40 898.00,1298.00 810.40,1298.00 810.40,1210.40">
        <param key="height" value="17.6"/>
    </poly>
    <poly id="bldg_4_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,1210.40 989.60,1210.40 989.60,1298.00 940.70,1298.00 940.70,1253.90 902.00,1253.90 902.00,1210.40">
        <param key="height" value="28.3"/>
    </poly>
    <poly id="bldg_4_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1302.00 898.00,1302.00 898.00,1389.60 810.40,1389.60 810.40,1302.00">
        <param key="height" value="22.3"/>
    </poly>
    <poly id="bldg_4_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,1302.00 989.60,1302.00 989.60,1389.60 902.00,1389.60 902.00,1302.00">
        <param key="height" value="21.5"/>
    </poly>
    <poly id="bldg_4_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1410.40 898.00,1410.40 898.00,1498.00 810.40,1498.00 810.40,1410.40">
        <param key="height" value="22.4"/>
    </poly>
    <poly id="bldg_4_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,1410.40 989.60,1410.40 989.60,1498.00 902.00,1498.00 902.00,1410.40">
        <param key="height" value="8.6"/>
    </poly>
    <poly id="bldg_4_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1502.00 898.00,1502.00 898.00,1589.60 810.40,1589.60 810.40,1502.00">
        <param key="height" value="24.2"/>
    </poly>
    <poly id="bldg_4_8_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1610.40 898.00,1610.40 898.00,1654.10 855.20,1654.10 855.20,1698.00 810.40,1698.00 810.40,1610.40">
        <param key="height" value="14.7"/>
    </poly>
    <poly id="bldg_4_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,1610.40 989.60,1610.40 989.60,1698.00 902.00,1698.00 902.00,1610.40">
        <param key="height" value="22.2"/>
    </poly>
    <poly id="bldg_4_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="810.40,1702.00 898.00,1702.00 898.00,1789.60 810.40,1789.60 810.40,1702.00">
        <param key="height" value="15.7"/>
    </poly>
    <poly id="bldg_4_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="902.00,1702.00 989.60,1702.00 989.60,1789.60 902.00,1789.60 902.00,1702.00">
        <param key="height" value="28.6"/>
    </poly>
    <poly id="bldg_5_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,10.40 1098.00,10.40 1098.00,98.00 1010.40,98.00 1010.40,10.40">
        <param key="height" value="27.5"/>
    </poly>
    <poly id="bldg_5_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,10.40 1189.60,10.40 1189.60,98.00 1146.00,98.00 1146.00,53.90 1102.00,53.90 1102.00,10.40">
        <param key="height" value="18.8"/>
    </poly>
    <poly id="bldg_5_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,102.00 1098.00,102.00 1098.00,189.60 1010.40,189.60 1010.40,102.00">
        <param key="height" value="13.7"/>
    </poly>
    <poly id="bldg_5_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1148.40,102.00 1189.60,102.00 1189.60,189.60 1102.00,189.60 1102.00,148.40 1148.40,148.40 1148.40,102.00">
        <param key="height" value="29.9"/>
    </poly>
    <poly id="bldg_5_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,210.40 1098.00,210.40 1098.00,298.00 1010.40,298.00 1010.40,210.40">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_5_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,210.40 1189.60,210.40 1189.60,298.00 1102.00,298.00 1102.00,210.40">
        <param key="height" value="9.9"/>
    </poly>
    <poly id="bldg_5_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,302.00 1058.90,302.00 1058.90,351.50 1098.00,351.50 1098.00,389.60 1010.40,389.60 1010.40,302.00">
        <param key="height" value="8.8"/>
    </poly>
    <poly id="bldg_5_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,302.00 1189.60,302.00 1189.60,389.60 1102.00,389.60 1102.00,302.00">
        <param key="height" value="28.5"/>
    </poly>
    <poly id="bldg_5_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,410.40 1098.00,410.40 1098.00,457.00 1049.50,457.00 1049.50,498.00 1010.40,498.00 1010.40,410.40">
        <param key="height" value="25.9"/>
    </poly>
    <poly id="bldg_5_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,410.40 1189.60,410.40 1189.60,498.00 1141.00,498.00 1141.00,450.00 1102.00,450.00 1102.00,410.40">
        <param key="height" value="10.4"/>
    </poly>
    <poly id="bldg_5_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,502.00 1098.00,502.00 1098.00,589.60 1010.40,589.60 1010.40,502.00">
        <param key="height" value="27.5"/>
    </poly>
    <poly id="bldg_5_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1138.40,502.00 1189.60,502.00 1189.60,589.60 1102.00,589.60 1102.00,540.50 1138.40,540.50 1138.40,502.00">
        <param key="height" value="22.0"/>
    </poly>
    <poly id="bldg_5_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,610.40 1098.00,610.40 1098.00,657.10 1054.40,657.10 1054.40,698.00 1010.40,698.00 1010.40,610.40">
        <param key="height" value="15.7"/>
    </poly>
    <poly id="bldg_5_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,610.40 1189.60,610.40 1189.60,698.00 1133.70,698.00 1133.70,647.70 1102.00,647.70 1102.00,610.40">
        <param key="height" value="15.9"/>
    </poly>
    <poly id="bldg_5_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1152.90,702.00 1189.60,702.00 1189.60,789.60 1102.00,789.60 1102.00,738.20 1152.90,738.20 1152.90,702.00">
        <param key="height" value="17.7"/>
    </poly>
    <poly id="bldg_5_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,810.40 1098.00,810.40 1098.00,861.60 1054.70,861.60 1054.70,898.00 1010.40,898.00 1010.40,810.40">
        <param key="height" value="12.4"/>
    </poly>
    <poly id="bldg_5_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,810.40 1189.60,810.40 1189.60,898.00 1102.00,898.00 1102.00,810.40">
        <param key="height" value="19.9"/>
    </poly>
    <poly id="bldg_5_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,902.00 1046.90,902.00 1046.90,949.30 1098.00,949.30 1098.00,989.60 1010.40,989.60 1010.40,902.00">
        <param key="height" value="23.4"/>
    </poly>
    <poly id="bldg_5_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,902.00 1189.60,902.00 1189.60,989.60 1102.00,989.60 1102.00,902.00">
        <param key="height" value="27.6"/>
    </poly>
    <poly id="bldg_5_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,1010.40 1098.00,1010.40 1098.00,1098.00 1010.40,1098.00 1010.40,1010.40">
        <param key="height" value="26.7"/>
    </poly>
    <poly id="bldg_5_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,1010.40 1189.60,1010.40 1189.60,1098.00 1148.00,1098.00 1148.00,1048.50 1102.00,1048.50 1102.00,1010.40">
        <param key="height" value="18.4"/>
    </poly>
    <poly id="bldg_5_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,1102.00 1189.60,1102.00 1189.60,1189.60 1102.00,1189.60 1102.00,1102.00">
        <param key="height" value="20.4"/>
    </poly>
    <poly id="bldg_5_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,1210.40 1098.00,1210.40 1098.00,1258.40 1065.90,1258.40 1065.90,1298.00 1010.40,1298.00 1010.40,1210.40">
        <param key="height" value="8.6"/>
    </poly>
    <poly id="bldg_5_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,1210.40 1189.60,1210.40 1189.60,1298.00 1138.60,1298.00 1138.60,1251.40 1102.00,1251.40 1102.00,1210.40">
        <param key="height" value="21.1"/>
    </poly>
    <poly id="bldg_5_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,1302.00 1189.60,1302.00 1189.60,1389.60 1102.00,1389.60 1102.00,1302.00">
        <param key="height" value="23.3"/>
    </poly>
    <poly id="bldg_5_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,1410.40 1098.00,1410.40 1098.00,1461.70 1066.90,1461.70 1066.90,1498.00 1010.40,1498.00 1010.40,1410.40">
        <param key="height" value="14.9"/>
    </poly>
    <poly id="bldg_5_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,1410.40 1189.60,1410.40 1189.60,1498.00 1102.00,1498.00 1102.00,1410.40">
        <param key="height" value="19.4"/>
    </poly>
    <poly id="bldg_5_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,1502.00 1098.00,1502.00 1098.00,1589.60 1010.40,1589.60 1010.40,1502.00">
        <param key="height" value="16.6"/>
    </poly>
    <poly id="bldg_5_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1102.00,1610.40 1189.60,1610.40 1189.60,1698.00 1102.00,1698.00 1102.00,1610.40">
        <param key="height" value="17.0"/>
    </poly>
    <poly id="bldg_5_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1010.40,1702.00 1054.10,1702.00 1054.10,1746.40 1098.00,1746.40 1098.00,1789.60 1010.40,1789.60 1010.40,1702.00">
        <param key="height" value="15.0"/>
    </poly>
    <poly id="bldg_5_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1136.00,1702.00 1189.60,1702.00 1189.60,1789.60 1102.00,1789.60 1102.00,1733.20 1136.00,1733.20 1136.00,1702.00">
        <param key="height" value="10.4"/>
    </poly>
    <poly id="bldg_6_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,10.40 1389.60,10.40 1389.60,98.00 1348.60,98.00 1348.60,61.90 1302.00,61.90 1302.00,10.40">
        <param key="height" value="10.2"/>
    </poly>
    <poly id="bldg_6_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1340.40,102.00 1389.60,102.00 1389.60,189.60 1302.00,189.60 1302.00,133.90 1340.40,133.90 1340.40,102.00">
        <param key="height" value="24.3"/>
    </poly>
    <poly id="bldg_6_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,210.40 1298.00,210.40 1298.00,261.10 1257.50,261.10 1257.50,298.00 1210.40,298.00 1210.40,210.40">
        <param key="height" value="8.7"/>
    </poly>
    <poly id="bldg_6_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,210.40 1389.60,210.40 1389.60,298.00 1336.50,298.00 1336.50,253.20 1302.00,253.20 1302.00,210.40">
        <param key="height" value="12.8"/>
    </poly>
    <poly id="bldg_6_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,302.00 1298.00,302.00 1298.00,389.60 1210.40,389.60 1210.40,302.00">
        <param key="height" value="14.9"/>
    </poly>
    <poly id="bldg_6_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1337.90,302.00 1389.60,302.00 1389.60,389.60 1302.00,389.60 1302.00,336.00 1337.90,336.00 1337.90,302.00">
        <param key="height" value="15.0"/>
    </poly>
    <poly id="bldg_6_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,410.40 1298.00,410.40 1298.00,459.20 1266.70,459.20 1266.70,498.00 1210.40,498.00 1210.40,410.40">
        <param key="height" value="9.0"/>
    </poly>
    <poly id="bldg_6_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,410.40 1389.60,410.40 1389.60,498.00 1302.00,498.00 1302.00,410.40">
        <param key="height" value="19.6"/>
    </poly>
    <poly id="bldg_6_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,502.00 1298.00,502.00 1298.00,589.60 1210.40,589.60 1210.40,502.00">
        <param key="height" value="9.9"/>
    </poly>
    <poly id="bldg_6_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,502.00 1389.60,502.00 1389.60,589.60 1302.00,589.60 1302.00,502.00">
        <param key="height" value="23.2"/>
    </poly>
    <poly id="bldg_6_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,610.40 1298.00,610.40 1298.00,698.00 1210.40,698.00 1210.40,610.40">
        <param key="height" value="11.8"/>
    </poly>
    <poly id="bldg_6_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,702.00 1298.00,702.00 1298.00,789.60 1210.40,789.60 1210.40,702.00">
        <param key="height" value="14.7"/>
    </poly>
    <poly id="bldg_6_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,702.00 1389.60,702.00 1389.60,789.60 1302.00,789.60 1302.00,702.00">
        <param key="height" value="17.3"/>
    </poly>
    <poly id="bldg_6_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,810.40 1298.00,810.40 1298.00,859.60 1250.10,859.60 1250.10,898.00 1210.40,898.00 1210.40,810.40">
        <param key="height" value="26.7"/>
    </poly>
    <poly id="bldg_6_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,810.40 1389.60,810.40 1389.60,898.00 1302.00,898.00 1302.00,810.40">
        <param key="height" value="29.3"/>
    </poly>
    <poly id="bldg_6_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,902.00 1298.00,902.00 1298.00,989.60 1210.40,989.60 1210.40,902.00">
        <param key="height" value="14.0"/>
    </poly>
    <poly id="bldg_6_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,902.00 1389.60,902.00 1389.60,989.60 1302.00,989.60 1302.00,902.00">
        <param key="height" value="19.9"/>
    </poly>
    <poly id="bldg_6_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,1010.40 1298.00,1010.40 1298.00,1048.20 1263.80,1048.20 1263.80,1098.00 1210.40,1098.00 1210.40,1010.40">
        <param key="height" value="24.5"/>
    </poly>
    <poly id="bldg_6_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,1010.40 1389.60,1010.40 1389.60,1098.00 1351.20,1098.00 1351.20,1045.60 1302.00,1045.60 1302.00,1010.40">
        <param key="height" value="27.0"/>
    </poly>
    <poly id="bldg_6_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,1102.00 1298.00,1102.00 1298.00,1189.60 1210.40,1189.60 1210.40,1102.00">
        <param key="height" value="17.1"/>
    </poly>
    <poly id="bldg_6_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,1102.00 1389.60,1102.00 1389.60,1189.60 1302.00,1189.60 1302.00,1102.00">
        <param key="height" value="19.4"/>
    </poly>
    <poly id="bldg_6_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,1210.40 1389.60,1210.40 1389.60,1298.00 1302.00,1298.00 1302.00,1210.40">
        <param key="height" value="9.9"/>
    </poly>
    <poly id="bldg_6_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,1302.00 1298.00,1302.00 1298.00,1389.60 1210.40,1389.60 1210.40,1302.00">
        <param key="height" value="27.5"/>
    </poly>
    <poly id="bldg_6_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1336.70,1302.00 1389.60,1302.00 1389.60,1389.60 1302.00,1389.60 1302.00,1333.00 1336.70,1333.00 1336.70,1302.00">
        <param key="height" value="28.5"/>
    </poly>
    <poly id="bldg_6_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,1410.40 1298.00,1410.40 1298.00,1498.00 1210.40,1498.00 1210.40,1410.40">
        <param key="height" value="11.6"/>
    </poly>
    <poly id="bldg_6_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,1410.40 1389.60,1410.40 1389.60,1498.00 1302.00,1498.00 1302.00,1410.40">
        <param key="height" value="17.2"/>
    </poly>
    <poly id="bldg_6_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,1502.00 1298.00,1502.00 1298.00,1589.60 1210.40,1589.60 1210.40,1502.00">
        <param key="height" value="25.4"/>
    </poly>
    <poly id="bldg_6_7_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,1502.00 1389.60,1502.00 1389.60,1589.60 1302.00,1589.60 1302.00,1502.00">
        <param key="height" value="18.9"/>
    </poly>
    <poly id="bldg_6_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1302.00,1610.40 1389.60,1610.40 1389.60,1698.00 1302.00,1698.00 1302.00,1610.40">
        <param key="height" value="22.4"/>
    </poly>
    <poly id="bldg_6_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1210.40,1702.00 1298.00,1702.00 1298.00,1789.60 1210.40,1789.60 1210.40,1702.00">
        <param key="height" value="18.8"/>
    </poly>
    <poly id="bldg_6_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1337.30,1702.00 1389.60,1702.00 1389.60,1789.60 1302.00,1789.60 1302.00,1748.40 1337.30,1748.40 1337.30,1702.00">
        <param key="height" value="13.4"/>
    </poly>
    <poly id="bldg_7_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,10.40 1498.00,10.40 1498.00,98.00 1410.40,98.00 1410.40,10.40">
        <param key="height" value="17.6"/>
    </poly>
    <poly id="bldg_7_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,10.40 1589.60,10.40 1589.60,98.00 1502.00,98.00 1502.00,10.40">
        <param key="height" value="18.0"/>
    </poly>
    <poly id="bldg_7_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,102.00 1461.60,102.00 1461.60,151.80 1498.00,151.80 1498.00,189.60 1410.40,189.60 1410.40,102.00">
        <param key="height" value="14.5"/>
    </poly>
    <poly id="bldg_7_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1548.20,102.00 1589.60,102.00 1589.60,189.60 1502.00,189.60 1502.00,141.60 1548.20,141.60 1548.20,102.00">
        <param key="height" value="18.9"/>
    </poly>
    <poly id="bldg_7_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,210.40 1498.00,210.40 1498.00,298.00 1410.40,298.00 1410.40,210.40">
        <param key="height" value="8.5"/>
    </poly>
    <poly id="bldg_7_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,210.40 1589.60,210.40 1589.60,298.00 1502.00,298.00 1502.00,210.40">
        <param key="height" value="11.5"/>
    </poly>
    <poly id="bldg_7_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,302.00 1589.60,302.00 1589.60,389.60 1502.00,389.60 1502.00,302.00">
        <param key="height" value="25.0"/>
    </poly>
    <poly id="bldg_7_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,410.40 1498.00,410.40 1498.00,498.00 1410.40,498.00 1410.40,410.40">
        <param key="height" value="20.3"/>
    </poly>
    <poly id="bldg_7_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,410.40 1589.60,410.40 1589.60,498.00 1502.00,498.00 1502.00,410.40">
        <param key="height" value="8.3"/>
    </poly>
    <poly id="bldg_7_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,502.00 1498.00,502.00 1498.00,589.60 1410.40,589.60 1410.40,502.00">
        <param key="height" value="21.6"/>
    </poly>
    <poly id="bldg_7_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,502.00 1589.60,502.00 1589.60,589.60 1502.00,589.60 1502.00,502.00">
        <param key="height" value="8.9"/>
    </poly>
    <poly id="bldg_7_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,610.40 1498.00,610.40 1498.00,698.00 1410.40,698.00 1410.40,610.40">
        <param key="height" value="20.4"/>
    </poly>
    <poly id="bldg_7_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,610.40 1589.60,610.40 1589.60,698.00 1502.00,698.00 1502.00,610.40">
        <param key="height" value="18.4"/>
    </poly>
    <poly id="bldg_7_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,702.00 1498.00,702.00 1498.00,789.60 1410.40,789.60 1410.40,702.00">
        <param key="height" value="14.1"/>
    </poly>
    <poly id="bldg_7_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,702.00 1589.60,702.00 1589.60,789.60 1502.00,789.60 1502.00,702.00">
        <param key="height" value="25.9"/>
    </poly>
    <poly id="bldg_7_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,810.40 1498.00,810.40 1498.00,863.60 1463.20,863.60 1463.20,898.00 1410.40,898.00 1410.40,810.40">
        <param key="height" value="22.3"/>
    </poly>
    <poly id="bldg_7_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,810.40 1589.60,810.40 1589.60,898.00 1502.00,898.00 1502.00,810.40">
        <param key="height" value="14.4"/>
    </poly>
    <poly id="bldg_7_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,902.00 1498.00,902.00 1498.00,989.60 1410.40,989.60 1410.40,902.00">
        <param key="height" value="17.4"/>
    </poly>
    <poly id="bldg_7_4_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,902.00 1589.60,902.00 1589.60,989.60 1502.00,989.60 1502.00,902.00">
        <param key="height" value="12.4"/>
    </poly>
    <poly id="bldg_7_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,1010.40 1498.00,1010.40 1498.00,1098.00 1410.40,1098.00 1410.40,1010.40">
        <param key="height" value="29.1"/>
    </poly>
    <poly id="bldg_7_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,1010.40 1589.60,1010.40 1589.60,1098.00 1554.30,1098.00 1554.30,1063.10 1502.00,1063.10 1502.00,1010.40">
        <param key="height" value="26.3"/>
    </poly>
    <poly id="bldg_7_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,1102.00 1446.90,1102.00 1446.90,1154.10 1498.00,1154.10 1498.00,1189.60 1410.40,1189.60 1410.40,1102.00">
        <param key="height" value="28.8"/>
    </poly>
    <poly id="bldg_7_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,1102.00 1589.60,1102.00 1589.60,1189.60 1502.00,1189.60 1502.00,1102.00">
        <param key="height" value="27.1"/>
    </poly>
    <poly id="bldg_7_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,1210.40 1498.00,1210.40 1498.00,1248.20 1454.90,1248.20 1454.90,1298.00 1410.40,1298.00 1410.40,1210.40">
        <param key="height" value="20.7"/>
    </poly>
    <poly id="bldg_7_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,1302.00 1498.00,1302.00 1498.00,1389.60 1410.40,1389.60 1410.40,1302.00">
        <param key="height" value="17.5"/>
    </poly>
    <poly id="bldg_7_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1551.80,1302.00 1589.60,1302.00 1589.60,1389.60 1502.00,1389.60 1502.00,1350.60 1551.80,1350.60 1551.80,1302.00">
        <param key="height" value="30.0"/>
    </poly>
    <poly id="bldg_7_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,1410.40 1498.00,1410.40 1498.00,1498.00 1410.40,1498.00 1410.40,1410.40">
        <param key="height" value="13.9"/>
    </poly>
    <poly id="bldg_7_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,1410.40 1589.60,1410.40 1589.60,1498.00 1502.00,1498.00 1502.00,1410.40">
        <param key="height" value="20.9"/>
    </poly>
    <poly id="bldg_7_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,1610.40 1589.60,1610.40 1589.60,1698.00 1502.00,1698.00 1502.00,1610.40">
        <param key="height" value="29.8"/>
    </poly>
    <poly id="bldg_7_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1410.40,1702.00 1498.00,1702.00 1498.00,1789.60 1410.40,1789.60 1410.40,1702.00">
        <param key="height" value="23.8"/>
    </poly>
    <poly id="bldg_7_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1502.00,1702.00 1589.60,1702.00 1589.60,1789.60 1502.00,1789.60 1502.00,1702.00">
        <param key="height" value="10.5"/>
    </poly>
    <poly id="bldg_8_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,10.40 1698.00,10.40 1698.00,98.00 1610.40,98.00 1610.40,10.40">
        <param key="height" value="22.5"/>
    </poly>
    <poly id="bldg_8_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,10.40 1789.60,10.40 1789.60,98.00 1702.00,98.00 1702.00,10.40">
        <param key="height" value="29.0"/>
    </poly>
    <poly id="bldg_8_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,102.00 1698.00,102.00 1698.00,189.60 1610.40,189.60 1610.40,102.00">
        <param key="height" value="11.4"/>
    </poly>
    <poly id="bldg_8_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,102.00 1789.60,102.00 1789.60,189.60 1702.00,189.60 1702.00,102.00">
        <param key="height" value="26.6"/>
    </poly>
    <poly id="bldg_8_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,210.40 1698.00,210.40 1698.00,298.00 1610.40,298.00 1610.40,210.40">
        <param key="height" value="21.5"/>
    </poly>
    <poly id="bldg_8_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,210.40 1789.60,210.40 1789.60,298.00 1735.80,298.00 1735.80,252.80 1702.00,252.80 1702.00,210.40">
        <param key="height" value="17.2"/>
    </poly>
    <poly id="bldg_8_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,302.00 1698.00,302.00 1698.00,389.60 1610.40,389.60 1610.40,302.00">
        <param key="height" value="28.3"/>
    </poly>
    <poly id="bldg_8_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1739.60,302.00 1789.60,302.00 1789.60,389.60 1702.00,389.60 1702.00,341.40 1739.60,341.40 1739.60,302.00">
        <param key="height" value="19.8"/>
    </poly>
    <poly id="bldg_8_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,410.40 1698.00,410.40 1698.00,498.00 1610.40,498.00 1610.40,410.40">
        <param key="height" value="24.6"/>
    </poly>
    <poly id="bldg_8_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,502.00 1698.00,502.00 1698.00,589.60 1610.40,589.60 1610.40,502.00">
        <param key="height" value="26.7"/>
    </poly>
    <poly id="bldg_8_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,502.00 1789.60,502.00 1789.60,589.60 1702.00,589.60 1702.00,502.00">
        <param key="height" value="27.1"/>
    </poly>
    <poly id="bldg_8_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,610.40 1698.00,610.40 1698.00,698.00 1610.40,698.00 1610.40,610.40">
        <param key="height" value="8.6"/>
    </poly>
    <poly id="bldg_8_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,610.40 1789.60,610.40 1789.60,698.00 1738.70,698.00 1738.70,660.90 1702.00,660.90 1702.00,610.40">
        <param key="height" value="13.4"/>
    </poly>
    <poly id="bldg_8_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,702.00 1698.00,702.00 1698.00,789.60 1610.40,789.60 1610.40,702.00">
        <param key="height" value="15.2"/>
    </poly>
    <poly id="bldg_8_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,702.00 1789.60,702.00 1789.60,789.60 1702.00,789.60 1702.00,702.00">
        <param key="height" value="20.7"/>
    </poly>
    <poly id="bldg_8_4_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,810.40 1698.00,810.40 1698.00,898.00 1610.40,898.00 1610.40,810.40">
        <param key="height" value="25.2"/>
    </poly>
    <poly id="bldg_8_4_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,810.40 1789.60,810.40 1789.60,898.00 1753.30,898.00 1753.30,845.80 1702.00,845.80 1702.00,810.40">
        <param key="height" value="12.3"/>
    </poly>
    <poly id="bldg_8_4_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,902.00 1654.90,902.00 1654.90,951.20 1698.00,951.20 1698.00,989.60 1610.40,989.60 1610.40,902.00">
        <param key="height" value="26.6"/>
    </poly>
    <poly id="bldg_8_5_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1010.40 1698.00,1010.40 1698.00,1098.00 1610.40,1098.00 1610.40,1010.40">
        <param key="height" value="26.7"/>
    </poly>
    <poly id="bldg_8_5_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1010.40 1789.60,1010.40 1789.60,1098.00 1747.10,1098.00 1747.10,1062.90 1702.00,1062.90 1702.00,1010.40">
        <param key="height" value="20.6"/>
    </poly>
    <poly id="bldg_8_5_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1102.00 1698.00,1102.00 1698.00,1189.60 1610.40,1189.60 1610.40,1102.00">
        <param key="height" value="15.8"/>
    </poly>
    <poly id="bldg_8_5_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1102.00 1789.60,1102.00 1789.60,1189.60 1702.00,1189.60 1702.00,1102.00">
        <param key="height" value="8.1"/>
    </poly>
    <poly id="bldg_8_6_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1210.40 1698.00,1210.40 1698.00,1298.00 1610.40,1298.00 1610.40,1210.40">
        <param key="height" value="29.7"/>
    </poly>
    <poly id="bldg_8_6_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1210.40 1789.60,1210.40 1789.60,1298.00 1702.00,1298.00 1702.00,1210.40">
        <param key="height" value="25.1"/>
    </poly>
    <poly id="bldg_8_6_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1302.00 1698.00,1302.00 1698.00,1389.60 1610.40,1389.60 1610.40,1302.00">
        <param key="height" value="22.8"/>
    </poly>
    <poly id="bldg_8_6_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1302.00 1789.60,1302.00 1789.60,1389.60 1702.00,1389.60 1702.00,1302.00">
        <param key="height" value="27.4"/>
    </poly>
    <poly id="bldg_8_7_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1410.40 1698.00,1410.40 1698.00,1498.00 1610.40,1498.00 1610.40,1410.40">
        <param key="height" value="19.0"/>
    </poly>
    <poly id="bldg_8_7_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1410.40 1789.60,1410.40 1789.60,1498.00 1702.00,1498.00 1702.00,1410.40">
        <param key="height" value="12.7"/>
    </poly>
    <poly id="bldg_8_7_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1502.00 1659.20,1502.00 1659.20,1549.50 1698.00,1549.50 1698.00,1589.60 1610.40,1589.60 1610.40,1502.00">
        <param key="height" value="12.8"/>
    </poly>
    <poly id="bldg_8_7_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1502.00 1789.60,1502.00 1789.60,1589.60 1702.00,1589.60 1702.00,1502.00">
        <param key="height" value="22.2"/>
    </poly>
    <poly id="bldg_8_8_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1610.40 1698.00,1610.40 1698.00,1698.00 1610.40,1698.00 1610.40,1610.40">
        <param key="height" value="16.0"/>
    </poly>
    <poly id="bldg_8_8_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1610.40 1789.60,1610.40 1789.60,1698.00 1702.00,1698.00 1702.00,1610.40">
        <param key="height" value="16.0"/>
    </poly>
    <poly id="bldg_8_8_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1610.40,1702.00 1663.50,1702.00 1663.50,1744.80 1698.00,1744.80 1698.00,1789.60 1610.40,1789.60 1610.40,1702.00">
        <param key="height" value="28.4"/>
    </poly>
    <poly id="bldg_8_8_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="1702.00,1702.00 1789.60,1702.00 1789.60,1789.60 1702.00,1789.60 1702.00,1702.00">
        <param key="height" value="25.0"/>
    </poly>
</additional>
