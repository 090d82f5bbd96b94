<?xml version="1.0" encoding="UTF-8"?>


<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <location netOffset="-391189.10,-5819829.00" convBoundary="-0.00,-0.00,512.28,511.10" origBoundary="13.396309,52.517754,13.403838,52.522336" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <poly id="2009" type="building.apartments" color="255,230,230" fill="1" layer="-1.00" shape="291.548308,274.759340 351.711735,276.419922 350.197272,298.452737 314.093445,297.249471 312.800185,329.258869 290.720237,327.756241 291.548308,274.759340">
        <param key="building" value="apartments"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2010" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="401.839262,277.313027 472.082923,281.756412 471.053858,325.755436 450.975376,324.207812 452.446228,300.184167 424.339557,297.801671 422.862057,321.825476 400.782127,320.322352 401.839262,277.313027">
        <param key="building" value="yes"/>
        <param key="height" value="14"/>
    </poly>
    <poly id="2011" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="110.709185,253.777106 160.896662,257.659755 158.556103,287.700617 108.368929,283.817996 110.709185,253.777106">
        <param key="building" value="yes"/>
        <param key="height" value="22"/>
    </poly>
    <poly id="2012" type="building.house" color="255,230,230" fill="1" layer="-1.00" shape="129.517662,198.378110 149.508463,195.942696 151.953104,215.873663 131.969415,218.320039 129.517662,198.378110">
        <param key="building" value="house"/>
    </poly>
    <poly id="2013" type="building.church" color="255,230,230" fill="1" layer="-1.00" shape="289.666450,189.830616 309.701448,189.386722 309.369550,174.405188 329.397825,173.961526 329.065742,158.968871 309.037405,159.412533 308.373364,129.438346 288.338121,129.882243 289.666450,189.830616">
        <param key="building" value="church"/>
        <param key="height" value="18"/>
    </poly>
    <poly id="2014" type="building.retail" color="255,230,230" fill="1" layer="-1.00" shape="263.160505,350.355172 303.118546,344.473386 305.894698,379.397084 265.943726,385.278701 263.160505,350.355172">
        <param key="building" value="retail"/>
        <param key="building:levels" value="2"/>
    </poly>
    <poly id="2015" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="180.155778,222.247304 215.256106,223.471855 211.541498,191.562329 177.533876,194.319501 180.155778,222.247304">
        <param key="building" value="yes"/>
    </poly>
    <poly id="2016" type="building.commercial" color="255,230,230" fill="1" layer="-1.00" shape="191.277878,271.985878 221.370629,273.310398 219.989672,301.338098 206.970271,301.626795 206.704392,289.637120 189.630924,288.012793 191.277878,271.985878">
        <param key="building" value="commercial"/>
        <param key="height" value="12"/>
    </poly>
    <poly id="2017" type="building.industrial" color="255,230,230" fill="1" layer="-1.00" shape="310.586761,229.348601 380.831236,233.790687 378.254808,207.864779 312.035053,204.335038 310.586761,229.348601">
        <param key="building" value="industrial"/>
        <param key="height" value="8"/>
    </poly>
    <poly id="2018" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="184.366424,412.080114 214.524912,416.407560 210.736763,471.473130 180.578607,467.145712 184.366424,412.080114">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2019" type="leisure.park" color="207,245,201" fill="1" layer="-2.00" shape="51.499180,295.073199 91.672416,299.177526 88.329185,374.229696 48.045403,365.120438 51.499180,295.073199">
        <param key="leisure" value="park"/>
    </poly>
    <poly id="2020" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="482.185156,285.527753 512.277929,286.865180 510.895074,314.881655 480.802718,313.555362 482.185156,285.527753">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2021" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="400.954679,237.351138 451.119842,240.235767 448.366853,206.312999 398.194311,203.417422 400.954679,237.351138">
        <param key="building" value="yes"/>
        <param key="height" value="10"/>
    </poly>
    <poly id="2022" type="building.house" color="255,230,230" fill="1" layer="-1.00" shape="466.191914,241.905282 506.342981,245.012018 503.678675,215.082077 463.520578,211.975510 466.191914,241.905282">
        <param key="building" value="house"/>
    </poly>
    <poly id="2023" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="254.586279,415.519365 304.668080,414.409470 305.442852,449.377515 255.472106,455.481252 254.586279,415.519365">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2024" type="building.office" color="255,230,230" fill="1" layer="-1.00" shape="182.371856,322.157546 227.485305,323.160072 225.321455,361.186602 181.212691,360.172952 182.371856,322.157546">
        <param key="building" value="office"/>
        <param key="height" value="16"/>
    </poly>
    <poly id="2025" type="building.residential" color="255,230,230" fill="1" layer="-1.00" shape="49.613396,210.155633 79.662395,209.488423 79.107808,184.508089 64.079839,184.841747 64.301606,194.829431 49.280452,195.162984 49.613396,210.155633">
        <param key="building" value="residential"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2026" type="building.yes" color="255,230,230" fill="1" layer="-1.00" shape="208.653908,151.644841 233.696160,151.089612 237.817378,111.016743 209.769283,111.638593 208.653908,151.644841">
        <param key="building" value="yes"/>
        <param key="height" value="9"/>
    </poly>
    <poly id="2027" type="building.retail" color="255,230,230" fill="1" layer="-1.00" shape="128.963578,173.408896 188.951015,167.070676 188.397240,142.101460 128.409248,148.428561 128.963578,173.408896">
        <param key="building" value="retail"/>
        <param key="height" value="7"/>
    </poly>
    <poly id="2028" type="building.apartments" color="255,230,230" fill="1" layer="-1.00" shape="292.238517,79.821739 327.295463,79.045120 326.410084,39.072126 296.366843,39.737657 292.238517,79.821739">
        <param key="building" value="apartments"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2029" type="building.garage" color="255,230,230" fill="1" layer="-1.00" shape="20.784873,265.766412 65.898925,266.767456 65.300936,284.774108 20.180265,283.773222 20.784873,265.766412">
        <param key="building" value="garage"/>
    </poly>
</additional>
