<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="bldg_0_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,10.40 48.00,10.40 48.00,48.00 10.40,48.00 10.40,10.40">
        <param key="height" value="10.0"/>
    </poly>
    <poly id="bldg_0_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="52.00,10.40 89.60,10.40 89.60,48.00 52.00,48.00 52.00,10.40">
        <param key="height" value="15.1"/>
    </poly>
    <poly id="bldg_0_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,52.00 48.00,52.00 48.00,89.60 10.40,89.60 10.40,52.00">
        <param key="height" value="11.7"/>
    </poly>
    <poly id="bldg_0_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="52.00,52.00 89.60,52.00 89.60,89.60 52.00,89.60 52.00,52.00">
        <param key="height" value="8.7"/>
    </poly>
    <poly id="bldg_0_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,110.40 48.00,110.40 48.00,148.00 10.40,148.00 10.40,110.40">
        <param key="height" value="8.2"/>
    </poly>
    <poly id="bldg_0_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="52.00,110.40 89.60,110.40 89.60,148.00 52.00,148.00 52.00,110.40">
        <param key="height" value="22.9"/>
    </poly>
    <poly id="bldg_0_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="71.00,152.00 89.60,152.00 89.60,189.60 52.00,189.60 52.00,173.80 71.00,173.80 71.00,152.00">
        <param key="height" value="23.7"/>
    </poly>
    <poly id="bldg_0_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,210.40 48.00,210.40 48.00,230.10 33.30,230.10 33.30,248.00 10.40,248.00 10.40,210.40">
        <param key="height" value="15.8"/>
    </poly>
    <poly id="bldg_0_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,252.00 48.00,252.00 48.00,289.60 10.40,289.60 10.40,252.00">
        <param key="height" value="16.2"/>
    </poly>
    <poly id="bldg_0_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="52.00,310.40 89.60,310.40 89.60,348.00 70.50,348.00 70.50,329.00 52.00,329.00 52.00,310.40">
        <param key="height" value="17.4"/>
    </poly>
    <poly id="bldg_0_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="10.40,352.00 33.30,352.00 33.30,372.70 48.00,372.70 48.00,389.60 10.40,389.60 10.40,352.00">
        <param key="height" value="10.6"/>
    </poly>
    <poly id="bldg_0_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="66.00,352.00 89.60,352.00 89.60,389.60 52.00,389.60 52.00,371.30 66.00,371.30 66.00,352.00">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_1_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,10.40 148.00,10.40 148.00,48.00 110.40,48.00 110.40,10.40">
        <param key="height" value="25.9"/>
    </poly>
    <poly id="bldg_1_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,10.40 189.60,10.40 189.60,48.00 152.00,48.00 152.00,10.40">
        <param key="height" value="19.4"/>
    </poly>
    <poly id="bldg_1_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,52.00 189.60,52.00 189.60,89.60 152.00,89.60 152.00,52.00">
        <param key="height" value="16.7"/>
    </poly>
    <poly id="bldg_1_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,110.40 148.00,110.40 148.00,127.30 129.10,127.30 129.10,148.00 110.40,148.00 110.40,110.40">
        <param key="height" value="13.9"/>
    </poly>
    <poly id="bldg_1_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,110.40 189.60,110.40 189.60,148.00 152.00,148.00 152.00,110.40">
        <param key="height" value="29.4"/>
    </poly>
    <poly id="bldg_1_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,152.00 148.00,152.00 148.00,189.60 110.40,189.60 110.40,152.00">
        <param key="height" value="26.9"/>
    </poly>
    <poly id="bldg_1_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="172.90,152.00 189.60,152.00 189.60,189.60 152.00,189.60 152.00,168.10 172.90,168.10 172.90,152.00">
        <param key="height" value="26.1"/>
    </poly>
    <poly id="bldg_1_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,210.40 148.00,210.40 148.00,248.00 110.40,248.00 110.40,210.40">
        <param key="height" value="18.3"/>
    </poly>
    <poly id="bldg_1_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,210.40 189.60,210.40 189.60,248.00 152.00,248.00 152.00,210.40">
        <param key="height" value="15.4"/>
    </poly>
    <poly id="bldg_1_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,252.00 129.20,252.00 129.20,265.80 148.00,265.80 148.00,289.60 110.40,289.60 110.40,252.00">
        <param key="height" value="11.5"/>
    </poly>
    <poly id="bldg_1_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,252.00 189.60,252.00 189.60,289.60 152.00,289.60 152.00,252.00">
        <param key="height" value="9.9"/>
    </poly>
    <poly id="bldg_1_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,310.40 148.00,310.40 148.00,330.80 132.00,330.80 132.00,348.00 110.40,348.00 110.40,310.40">
        <param key="height" value="8.9"/>
    </poly>
    <poly id="bldg_1_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,310.40 189.60,310.40 189.60,348.00 172.90,348.00 172.90,331.70 152.00,331.70 152.00,310.40">
        <param key="height" value="8.4"/>
    </poly>
    <poly id="bldg_1_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="110.40,352.00 148.00,352.00 148.00,389.60 110.40,389.60 110.40,352.00">
        <param key="height" value="28.6"/>
    </poly>
    <poly id="bldg_1_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="152.00,352.00 189.60,352.00 189.60,389.60 152.00,389.60 152.00,352.00">
        <param key="height" value="12.0"/>
    </poly>
    <poly id="bldg_2_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,10.40 248.00,10.40 248.00,26.60 231.10,26.60 231.10,48.00 210.40,48.00 210.40,10.40">
        <param key="height" value="19.0"/>
    </poly>
    <poly id="bldg_2_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="252.00,10.40 289.60,10.40 289.60,48.00 252.00,48.00 252.00,10.40">
        <param key="height" value="22.2"/>
    </poly>
    <poly id="bldg_2_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,52.00 230.40,52.00 230.40,65.90 248.00,65.90 248.00,89.60 210.40,89.60 210.40,52.00">
        <param key="height" value="25.5"/>
    </poly>
    <poly id="bldg_2_0_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="272.80,52.00 289.60,52.00 289.60,89.60 252.00,89.60 252.00,65.80 272.80,65.80 272.80,52.00">
        <param key="height" value="8.1"/>
    </poly>
    <poly id="bldg_2_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,110.40 248.00,110.40 248.00,148.00 210.40,148.00 210.40,110.40">
        <param key="height" value="23.3"/>
    </poly>
    <poly id="bldg_2_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="252.00,110.40 289.60,110.40 289.60,148.00 252.00,148.00 252.00,110.40">
        <param key="height" value="19.2"/>
    </poly>
    <poly id="bldg_2_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,152.00 248.00,152.00 248.00,189.60 210.40,189.60 210.40,152.00">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_2_1_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="252.00,152.00 289.60,152.00 289.60,189.60 252.00,189.60 252.00,152.00">
        <param key="height" value="24.5"/>
    </poly>
    <poly id="bldg_2_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,210.40 248.00,210.40 248.00,248.00 210.40,248.00 210.40,210.40">
        <param key="height" value="21.6"/>
    </poly>
    <poly id="bldg_2_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="252.00,210.40 289.60,210.40 289.60,248.00 252.00,248.00 252.00,210.40">
        <param key="height" value="13.4"/>
    </poly>
    <poly id="bldg_2_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,252.00 229.60,252.00 229.60,273.90 248.00,273.90 248.00,289.60 210.40,289.60 210.40,252.00">
        <param key="height" value="27.1"/>
    </poly>
    <poly id="bldg_2_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="273.90,252.00 289.60,252.00 289.60,289.60 252.00,289.60 252.00,273.50 273.90,273.50 273.90,252.00">
        <param key="height" value="28.2"/>
    </poly>
    <poly id="bldg_2_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,310.40 248.00,310.40 248.00,334.30 225.90,334.30 225.90,348.00 210.40,348.00 210.40,310.40">
        <param key="height" value="15.3"/>
    </poly>
    <poly id="bldg_2_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="252.00,310.40 289.60,310.40 289.60,348.00 252.00,348.00 252.00,310.40">
        <param key="height" value="20.9"/>
    </poly>
    <poly id="bldg_2_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="210.40,352.00 228.80,352.00 228.80,367.60 248.00,367.60 248.00,389.60 210.40,389.60 210.40,352.00">
        <param key="height" value="8.8"/>
    </poly>
    <poly id="bldg_2_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="252.00,352.00 289.60,352.00 289.60,389.60 252.00,389.60 252.00,352.00">
        <param key="height" value="8.8"/>
    </poly>
    <poly id="bldg_3_0_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,10.40 348.00,10.40 348.00,48.00 310.40,48.00 310.40,10.40">
        <param key="height" value="12.5"/>
    </poly>
    <poly id="bldg_3_0_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="352.00,10.40 389.60,10.40 389.60,48.00 352.00,48.00 352.00,10.40">
        <param key="height" value="9.7"/>
    </poly>
    <poly id="bldg_3_0_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,52.00 331.80,52.00 331.80,71.70 348.00,71.70 348.00,89.60 310.40,89.60 310.40,52.00">
        <param key="height" value="23.8"/>
    </poly>
    <poly id="bldg_3_1_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,110.40 348.00,110.40 348.00,148.00 310.40,148.00 310.40,110.40">
        <param key="height" value="17.8"/>
    </poly>
    <poly id="bldg_3_1_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="352.00,110.40 389.60,110.40 389.60,148.00 352.00,148.00 352.00,110.40">
        <param key="height" value="13.5"/>
    </poly>
    <poly id="bldg_3_1_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,152.00 332.60,152.00 332.60,168.70 348.00,168.70 348.00,189.60 310.40,189.60 310.40,152.00">
        <param key="height" value="29.5"/>
    </poly>
    <poly id="bldg_3_2_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,210.40 348.00,210.40 348.00,229.30 326.10,229.30 326.10,248.00 310.40,248.00 310.40,210.40">
        <param key="height" value="13.7"/>
    </poly>
    <poly id="bldg_3_2_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="352.00,210.40 389.60,210.40 389.60,248.00 352.00,248.00 352.00,210.40">
        <param key="height" value="22.3"/>
    </poly>
    <poly id="bldg_3_2_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,252.00 329.10,252.00 329.10,268.10 348.00,268.10 348.00,289.60 310.40,289.60 310.40,252.00">
        <param key="height" value="27.9"/>
    </poly>
    <poly id="bldg_3_2_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="352.00,252.00 389.60,252.00 389.60,289.60 352.00,289.60 352.00,252.00">
        <param key="height" value="16.3"/>
    </poly>
    <poly id="bldg_3_3_0" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,310.40 348.00,310.40 348.00,331.40 329.90,331.40 329.90,348.00 310.40,348.00 310.40,310.40">
        <param key="height" value="11.6"/>
    </poly>
    <poly id="bldg_3_3_1" type="building" color="150,95,60" fill="1" layer="-1.00" shape="352.00,310.40 389.60,310.40 389.60,348.00 372.20,348.00 372.20,332.60 352.00,332.60 352.00,310.40">
        <param key="height" value="24.4"/>
    </poly>
    <poly id="bldg_3_3_2" type="building" color="150,95,60" fill="1" layer="-1.00" shape="310.40,352.00 348.00,352.00 348.00,389.60 310.40,389.60 310.40,352.00">
        <param key="height" value="24.1"/>
    </poly>
    <poly id="bldg_3_3_3" type="building" color="150,95,60" fill="1" layer="-1.00" shape="352.00,352.00 389.60,352.00 389.60,389.60 352.00,389.60 352.00,352.00">
        <param key="height" value="19.1"/>
    </poly>
</additional>
