<routes>
    <vType id="car" length="5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="55.56" sigma="0.5" tau="1" minGap="2.5" speedDev="0.1" carFollowModel="Krauss" lcSpeedGain="0" lcKeepRight="0" emissionClass="HBEFA3/PC_G_EU4"/>
    <vType id="heavy" length="12" accel="1.3" decel="4" emergencyDecel="7" maxSpeed="25" sigma="0.5" tau="1" minGap="2.5" speedDev="0.1" carFollowModel="Krauss" lcSpeedGain="0" lcKeepRight="0" emissionClass="HBEFA3/PC_G_EU4"/>
    <vehicle id="0" type="car" depart="2.31" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1" type="car" depart="4.37" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="2" type="car" depart="4.51" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="3" type="car" depart="6.49" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="4" type="car" depart="8.22" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="5" type="car" depart="10.49" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="6" type="car" depart="13.92" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="7" type="car" depart="19.35" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="8" type="car" depart="19.84" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="9" type="car" depart="25.10" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="10" type="car" depart="26.71" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="11" type="car" depart="27.73" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="12" type="car" depart="27.75" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="13" type="heavy" depart="28.16" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="14" type="car" depart="30.84" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="15" type="car" depart="31.22" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="16" type="car" depart="40.86" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="17" type="heavy" depart="43.63" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="18" type="heavy" depart="43.86" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="19" type="car" depart="46.45" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="20" type="car" depart="48.82" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="21" type="car" depart="50.53" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="22" type="car" depart="55.95" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="23" type="car" depart="57.17" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="24" type="car" depart="63.03" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="25" type="car" depart="65.60" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="26" type="car" depart="67.27" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="27" type="car" depart="69.69" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="28" type="car" depart="71.04" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="29" type="car" depart="71.85" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="30" type="heavy" depart="77.15" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="31" type="car" depart="78.00" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to5 5to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="32" type="car" depart="78.57" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="33" type="car" depart="79.00" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="34" type="car" depart="79.79" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="35" type="car" depart="79.84" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="36" type="car" depart="82.14" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="37" type="car" depart="83.45" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="38" type="car" depart="85.79" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="39" type="car" depart="87.14" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="40" type="heavy" depart="88.71" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="41" type="car" depart="89.19" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="42" type="heavy" depart="89.86" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="43" type="heavy" depart="90.60" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to9 9to8 8to5 5to6 6to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="44" type="car" depart="93.25" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="45" type="car" depart="95.17" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="46" type="car" depart="96.35" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="47" type="car" depart="96.73" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="48" type="car" depart="98.13" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="49" type="car" depart="98.32" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="50" type="car" depart="98.99" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="51" type="car" depart="102.04" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="52" type="heavy" depart="104.60" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="53" type="car" depart="105.99" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="54" type="car" depart="107.15" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to9 9to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="55" type="car" depart="112.99" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="56" type="car" depart="115.04" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="57" type="car" depart="117.74" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="58" type="car" depart="118.87" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="59" type="car" depart="119.46" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="60" type="car" depart="122.02" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="61" type="car" depart="127.36" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="62" type="car" depart="127.55" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="63" type="car" depart="131.19" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="64" type="car" depart="135.47" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="65" type="car" depart="136.69" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to5 5to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="66" type="car" depart="137.57" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="67" type="heavy" depart="137.69" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="68" type="car" depart="141.63" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="69" type="car" depart="144.73" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="70" type="car" depart="147.76" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="71" type="car" depart="148.82" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="72" type="car" depart="151.22" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="73" type="heavy" depart="157.87" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="74" type="car" depart="161.85" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="75" type="car" depart="162.15" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="76" type="car" depart="165.13" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="77" type="car" depart="173.86" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="78" type="car" depart="176.13" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="79" type="car" depart="179.36" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="80" type="car" depart="184.83" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="81" type="heavy" depart="187.51" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="82" type="car" depart="187.95" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="83" type="car" depart="188.23" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="84" type="car" depart="190.19" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to8 8to11 11to12 12to9 9to6 6to5 5to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="85" type="heavy" depart="191.48" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="86" type="car" depart="193.79" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="87" type="car" depart="196.26" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="88" type="car" depart="196.52" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="89" type="car" depart="198.51" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="90" type="car" depart="199.65" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="91" type="car" depart="199.77" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="92" type="car" depart="206.89" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="93" type="car" depart="207.13" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="94" type="car" depart="210.15" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="95" type="car" depart="211.95" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="96" type="car" depart="215.12" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="97" type="car" depart="218.71" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="98" type="car" depart="219.84" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="99" type="car" depart="220.26" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="100" type="heavy" depart="221.22" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="101" type="car" depart="221.46" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="102" type="car" depart="221.73" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to8 8to11 11to12 12to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="103" type="car" depart="222.63" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="104" type="car" depart="224.81" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="105" type="car" depart="227.90" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="106" type="car" depart="229.87" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="107" type="car" depart="230.22" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="108" type="car" depart="230.24" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="109" type="car" depart="233.90" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="110" type="car" depart="238.51" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="111" type="car" depart="239.33" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to5 5to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="112" type="car" depart="239.55" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="113" type="car" depart="243.40" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="114" type="car" depart="244.02" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="115" type="car" depart="248.54" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="116" type="heavy" depart="249.24" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="117" type="car" depart="249.52" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="118" type="car" depart="251.05" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="119" type="car" depart="256.67" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to9 9to8 8to11 11to12 12to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="120" type="car" depart="258.50" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="121" type="car" depart="259.30" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="122" type="car" depart="261.00" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="123" type="heavy" depart="261.24" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="124" type="heavy" depart="261.45" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="125" type="car" depart="263.52" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="126" type="heavy" depart="274.16" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to9 9to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="127" type="car" depart="275.23" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to13 13to12 12to9 9to8 8to11 11to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="128" type="car" depart="277.63" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="129" type="car" depart="279.90" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="130" type="car" depart="279.91" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="131" type="car" depart="280.58" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="132" type="car" depart="282.35" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="133" type="car" depart="286.66" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="134" type="car" depart="286.80" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="135" type="car" depart="288.06" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="136" type="car" depart="288.92" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="137" type="car" depart="289.22" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="138" type="heavy" depart="289.24" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="139" type="car" depart="289.38" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="140" type="car" depart="294.56" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="141" type="car" depart="294.88" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="142" type="car" depart="296.21" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="143" type="car" depart="297.70" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="144" type="car" depart="298.19" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="145" type="car" depart="300.37" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="146" type="car" depart="304.06" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to13 13to12 12to11 11to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="147" type="car" depart="307.83" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="148" type="car" depart="313.30" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to13 13to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="149" type="car" depart="314.19" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="150" type="car" depart="315.07" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="151" type="heavy" depart="316.95" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="152" type="car" depart="319.46" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="153" type="car" depart="320.93" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="154" type="car" depart="322.32" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="155" type="car" depart="329.72" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="156" type="car" depart="330.03" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="157" type="car" depart="331.09" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="158" type="heavy" depart="333.24" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="159" type="car" depart="334.85" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="160" type="car" depart="339.38" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="161" type="car" depart="343.77" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="162" type="car" depart="344.26" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="163" type="car" depart="346.02" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="164" type="car" depart="347.04" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="165" type="car" depart="348.98" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to11 11to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="166" type="car" depart="350.04" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="167" type="car" depart="352.07" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="168" type="car" depart="352.13" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="169" type="car" depart="354.17" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="170" type="car" depart="356.62" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="171" type="car" depart="356.62" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="172" type="car" depart="360.64" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="173" type="car" depart="361.63" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="174" type="car" depart="364.30" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to9 9to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="175" type="car" depart="367.78" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="176" type="car" depart="372.52" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="177" type="car" depart="375.67" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="178" type="heavy" depart="377.29" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="179" type="heavy" depart="377.64" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="180" type="car" depart="377.74" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="181" type="car" depart="379.74" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="182" type="car" depart="379.88" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="183" type="car" depart="381.24" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="184" type="heavy" depart="385.62" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="185" type="car" depart="386.42" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="186" type="car" depart="390.20" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="187" type="car" depart="390.91" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="188" type="car" depart="392.32" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="189" type="car" depart="393.43" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="190" type="car" depart="393.57" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="191" type="car" depart="395.19" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to9 9to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="192" type="car" depart="395.54" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="193" type="car" depart="399.49" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="194" type="car" depart="402.36" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="195" type="car" depart="403.96" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="196" type="car" depart="410.38" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="197" type="car" depart="411.77" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="198" type="heavy" depart="417.15" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="199" type="car" depart="417.39" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="200" type="car" depart="417.78" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="201" type="car" depart="420.93" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="202" type="car" depart="421.06" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="203" type="car" depart="421.48" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="204" type="car" depart="422.31" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="205" type="car" depart="424.96" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="206" type="car" depart="427.03" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="207" type="car" depart="428.31" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="208" type="car" depart="431.50" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="209" type="car" depart="434.56" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="210" type="car" depart="436.11" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="211" type="car" depart="436.91" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="212" type="car" depart="436.94" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="213" type="car" depart="440.38" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="214" type="car" depart="440.66" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="215" type="car" depart="445.27" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="216" type="car" depart="445.57" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="217" type="car" depart="454.81" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="218" type="car" depart="455.61" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="219" type="heavy" depart="456.80" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="220" type="car" depart="458.47" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="221" type="car" depart="459.75" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="222" type="car" depart="461.66" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="223" type="car" depart="462.82" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="224" type="car" depart="463.16" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="225" type="car" depart="463.59" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to12 12to11 11to8 8to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="226" type="car" depart="471.14" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to7 7to10 10to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="227" type="car" depart="472.05" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="228" type="car" depart="472.73" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="229" type="car" depart="474.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="230" type="car" depart="475.69" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="231" type="car" depart="477.05" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="232" type="car" depart="484.00" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="233" type="car" depart="486.92" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="234" type="car" depart="488.39" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="235" type="car" depart="488.55" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to9 9to12 12to11 11to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="236" type="car" depart="490.43" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="237" type="car" depart="491.93" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="238" type="car" depart="492.79" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="239" type="car" depart="493.61" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="240" type="car" depart="497.84" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="241" type="car" depart="501.98" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="242" type="car" depart="503.02" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="243" type="car" depart="504.38" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="244" type="car" depart="504.70" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="245" type="car" depart="505.52" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="246" type="car" depart="507.47" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="247" type="car" depart="508.90" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="248" type="heavy" depart="512.00" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="249" type="car" depart="513.19" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="250" type="car" depart="514.23" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="251" type="car" depart="514.70" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="252" type="car" depart="515.16" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="253" type="car" depart="521.07" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="254" type="heavy" depart="522.13" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="255" type="heavy" depart="524.16" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="256" type="car" depart="527.62" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="257" type="car" depart="528.91" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="258" type="car" depart="528.97" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="259" type="car" depart="530.32" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="260" type="car" depart="530.52" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="261" type="car" depart="531.47" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="262" type="car" depart="536.47" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to9 9to6 6to7 7to10 10to9 9to12 12to13 13to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="263" type="car" depart="537.90" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="264" type="car" depart="540.94" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="265" type="car" depart="553.16" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="266" type="car" depart="557.07" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="267" type="car" depart="559.30" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="268" type="car" depart="560.36" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="269" type="car" depart="561.90" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="270" type="car" depart="562.04" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="271" type="car" depart="562.55" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="272" type="car" depart="566.35" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="273" type="car" depart="567.85" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="274" type="car" depart="572.83" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="275" type="car" depart="572.93" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="276" type="car" depart="574.15" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="277" type="car" depart="574.22" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="278" type="car" depart="577.19" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="279" type="car" depart="578.45" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="280" type="car" depart="583.39" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="281" type="car" depart="584.04" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="282" type="car" depart="587.35" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="283" type="car" depart="590.96" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="284" type="car" depart="594.22" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="285" type="car" depart="595.19" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="286" type="car" depart="595.48" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="287" type="car" depart="597.27" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="288" type="car" depart="601.72" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="289" type="car" depart="603.91" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="290" type="car" depart="611.00" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="291" type="heavy" depart="614.25" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="292" type="car" depart="618.95" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="293" type="car" depart="620.14" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="294" type="car" depart="623.61" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to12 12to11 11to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="295" type="car" depart="625.45" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="296" type="heavy" depart="625.80" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="297" type="heavy" depart="627.45" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="298" type="car" depart="632.02" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="299" type="car" depart="632.10" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="300" type="car" depart="632.79" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="301" type="car" depart="635.25" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="302" type="car" depart="636.19" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="303" type="heavy" depart="640.27" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="304" type="car" depart="642.99" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="305" type="car" depart="644.44" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="306" type="car" depart="646.01" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="307" type="car" depart="648.69" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="308" type="car" depart="648.70" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="309" type="heavy" depart="648.85" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="310" type="car" depart="653.09" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="311" type="car" depart="653.23" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="312" type="car" depart="653.75" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="313" type="car" depart="654.54" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="314" type="car" depart="655.81" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="315" type="car" depart="658.24" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="316" type="heavy" depart="662.63" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="317" type="car" depart="664.35" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to6 6to7 7to10 10to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="318" type="car" depart="670.29" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="319" type="car" depart="675.08" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="320" type="car" depart="677.45" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="321" type="car" depart="677.67" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="322" type="car" depart="678.15" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="323" type="car" depart="680.14" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to7 7to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="324" type="car" depart="680.93" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="325" type="heavy" depart="684.52" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="326" type="car" depart="685.61" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="327" type="car" depart="689.53" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="328" type="car" depart="693.16" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="329" type="car" depart="693.83" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="330" type="heavy" depart="693.92" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="331" type="car" depart="693.99" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="332" type="car" depart="700.77" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="333" type="car" depart="705.87" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="334" type="car" depart="708.05" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="335" type="car" depart="708.23" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="336" type="car" depart="710.44" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="337" type="car" depart="711.62" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="338" type="car" depart="712.49" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="339" type="car" depart="713.44" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="340" type="car" depart="720.87" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to9 9to8 8to11 11to12 12to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="341" type="car" depart="721.16" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="342" type="car" depart="726.41" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="343" type="car" depart="730.24" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="344" type="car" depart="737.58" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="345" type="car" depart="738.80" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="346" type="car" depart="739.57" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="347" type="car" depart="739.93" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="348" type="heavy" depart="740.59" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="349" type="heavy" depart="741.47" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="350" type="car" depart="743.93" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="351" type="car" depart="746.07" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="352" type="heavy" depart="749.12" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to9 9to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="353" type="car" depart="749.37" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="354" type="car" depart="751.38" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="355" type="car" depart="758.13" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="356" type="heavy" depart="764.84" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="357" type="car" depart="766.39" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to7 7to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="358" type="car" depart="769.27" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="359" type="car" depart="774.12" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="360" type="car" depart="781.37" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="361" type="car" depart="786.36" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="362" type="car" depart="787.76" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="363" type="car" depart="796.81" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to13 13to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="364" type="car" depart="801.04" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="365" type="car" depart="804.57" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="366" type="heavy" depart="805.98" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="367" type="car" depart="816.58" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="368" type="car" depart="818.38" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="369" type="car" depart="818.82" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to9 9to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="370" type="car" depart="819.25" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="371" type="car" depart="824.99" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="372" type="car" depart="826.86" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="373" type="heavy" depart="833.75" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="374" type="heavy" depart="834.01" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="375" type="car" depart="837.12" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="376" type="car" depart="837.64" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="377" type="car" depart="846.82" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="378" type="heavy" depart="846.94" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="379" type="car" depart="856.84" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="380" type="car" depart="857.03" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="381" type="car" depart="857.90" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="382" type="car" depart="859.66" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="383" type="heavy" depart="860.58" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="384" type="car" depart="861.48" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="385" type="car" depart="862.23" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to11 11to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="386" type="car" depart="862.27" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="387" type="car" depart="866.02" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="388" type="car" depart="866.64" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="389" type="car" depart="868.81" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="390" type="car" depart="871.71" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="391" type="car" depart="873.67" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="392" type="car" depart="875.47" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="393" type="car" depart="876.18" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="394" type="car" depart="876.49" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="395" type="car" depart="876.88" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="396" type="car" depart="883.04" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="397" type="car" depart="883.92" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="398" type="car" depart="884.35" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="399" type="car" depart="886.27" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="400" type="car" depart="890.19" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="401" type="car" depart="894.43" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="402" type="car" depart="894.55" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="403" type="car" depart="899.42" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="404" type="car" depart="900.24" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="405" type="car" depart="903.53" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="406" type="car" depart="904.59" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="407" type="car" depart="904.80" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="408" type="car" depart="904.87" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="409" type="car" depart="905.40" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="410" type="car" depart="907.29" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="411" type="car" depart="907.31" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="412" type="car" depart="910.13" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="413" type="car" depart="910.58" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="414" type="car" depart="912.99" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="415" type="car" depart="913.30" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="416" type="heavy" depart="914.61" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="417" type="car" depart="915.37" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="418" type="car" depart="917.25" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="419" type="car" depart="917.55" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="420" type="car" depart="921.04" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="421" type="car" depart="932.43" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="422" type="car" depart="934.20" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="423" type="car" depart="934.93" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="424" type="car" depart="943.21" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="425" type="heavy" depart="943.63" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="426" type="car" depart="945.75" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="427" type="heavy" depart="946.93" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="428" type="car" depart="950.10" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="429" type="car" depart="958.54" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="430" type="car" depart="959.67" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="431" type="car" depart="961.33" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="432" type="car" depart="963.72" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="433" type="car" depart="967.55" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="434" type="car" depart="976.81" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="435" type="car" depart="977.87" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="436" type="car" depart="978.71" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="437" type="car" depart="986.32" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="438" type="car" depart="988.66" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="439" type="car" depart="990.88" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="440" type="heavy" depart="996.45" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="441" type="car" depart="997.38" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="442" type="car" depart="997.49" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="443" type="car" depart="997.73" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="444" type="car" depart="1001.11" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="445" type="car" depart="1004.76" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="446" type="car" depart="1007.08" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="447" type="car" depart="1007.14" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="448" type="car" depart="1008.12" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="449" type="car" depart="1010.43" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="450" type="car" depart="1011.74" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="451" type="car" depart="1011.87" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="452" type="car" depart="1012.84" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="453" type="heavy" depart="1016.44" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="454" type="heavy" depart="1018.63" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="455" type="car" depart="1021.79" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="456" type="car" depart="1023.62" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to7 7to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="457" type="car" depart="1026.21" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="458" type="car" depart="1027.64" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="459" type="car" depart="1028.79" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to5 5to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="460" type="car" depart="1029.29" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="461" type="car" depart="1031.74" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="462" type="heavy" depart="1035.78" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="463" type="car" depart="1036.89" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to11 11to12 12to13 13to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="464" type="car" depart="1036.95" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to9 9to8 8to11 11to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="465" type="car" depart="1037.02" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="466" type="car" depart="1039.05" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="467" type="car" depart="1040.41" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="468" type="car" depart="1044.61" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="469" type="car" depart="1047.12" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="470" type="car" depart="1049.76" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="471" type="car" depart="1049.90" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to8 8to5 5to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="472" type="car" depart="1050.12" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="473" type="car" depart="1053.41" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="474" type="car" depart="1055.20" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="475" type="car" depart="1060.76" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="476" type="car" depart="1060.94" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="477" type="car" depart="1063.78" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="478" type="car" depart="1068.91" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="479" type="car" depart="1068.91" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="480" type="car" depart="1069.62" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="481" type="car" depart="1070.07" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="482" type="heavy" depart="1070.79" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="483" type="car" depart="1072.31" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="484" type="car" depart="1072.74" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="485" type="car" depart="1073.22" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="486" type="car" depart="1074.51" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to8 8to5 5to6 6to9 9to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="487" type="car" depart="1076.03" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="488" type="car" depart="1076.76" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="489" type="car" depart="1078.09" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="490" type="car" depart="1078.37" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="491" type="car" depart="1079.72" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="492" type="car" depart="1079.84" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="493" type="car" depart="1081.21" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to5 5to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="494" type="car" depart="1081.48" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="495" type="heavy" depart="1084.91" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="496" type="car" depart="1085.33" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="497" type="car" depart="1087.15" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="498" type="car" depart="1088.23" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="499" type="car" depart="1088.28" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="500" type="car" depart="1088.73" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="501" type="car" depart="1089.13" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="502" type="car" depart="1100.55" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="503" type="car" depart="1101.76" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="504" type="car" depart="1102.69" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="505" type="car" depart="1103.15" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="506" type="car" depart="1107.45" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="507" type="car" depart="1108.87" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="508" type="car" depart="1110.48" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="509" type="car" depart="1111.94" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="510" type="car" depart="1113.17" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="511" type="heavy" depart="1114.03" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="512" type="car" depart="1114.03" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="513" type="car" depart="1124.35" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="514" type="car" depart="1128.21" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="515" type="car" depart="1129.48" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="516" type="car" depart="1140.44" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="517" type="car" depart="1150.52" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="518" type="car" depart="1150.64" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="519" type="heavy" depart="1151.59" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="520" type="car" depart="1153.92" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="521" type="car" depart="1154.43" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to12 12to11 11to8 8to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="522" type="car" depart="1165.23" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="523" type="car" depart="1165.55" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="524" type="car" depart="1166.21" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="525" type="heavy" depart="1166.66" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="526" type="car" depart="1168.66" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="527" type="car" depart="1169.47" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="528" type="heavy" depart="1171.90" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="529" type="car" depart="1172.87" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="530" type="heavy" depart="1173.43" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="531" type="car" depart="1174.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="532" type="car" depart="1180.65" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to5 5to8 8to11 11to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="533" type="car" depart="1181.50" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="534" type="car" depart="1182.63" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="535" type="heavy" depart="1185.42" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="536" type="car" depart="1186.53" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="537" type="car" depart="1189.46" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="538" type="car" depart="1190.41" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="539" type="car" depart="1190.97" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="540" type="car" depart="1192.37" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="541" type="car" depart="1192.82" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="542" type="car" depart="1197.02" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="543" type="car" depart="1197.16" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="544" type="car" depart="1198.98" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="545" type="car" depart="1201.14" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="546" type="car" depart="1207.50" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="547" type="car" depart="1208.18" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="548" type="car" depart="1212.08" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="549" type="car" depart="1214.24" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="550" type="heavy" depart="1215.21" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="551" type="car" depart="1216.73" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="552" type="car" depart="1220.31" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="553" type="car" depart="1224.48" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="554" type="car" depart="1225.46" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="555" type="car" depart="1225.47" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="556" type="heavy" depart="1229.81" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="557" type="car" depart="1231.56" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="558" type="heavy" depart="1234.57" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="559" type="car" depart="1234.58" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="560" type="car" depart="1234.74" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="561" type="car" depart="1237.26" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="562" type="car" depart="1239.97" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="563" type="car" depart="1240.48" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to7 7to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="564" type="car" depart="1245.63" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="565" type="car" depart="1245.90" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="566" type="car" depart="1246.81" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="567" type="car" depart="1249.51" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="568" type="heavy" depart="1249.58" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="569" type="car" depart="1250.83" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="570" type="car" depart="1251.83" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="571" type="car" depart="1252.47" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="572" type="heavy" depart="1253.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="573" type="heavy" depart="1254.45" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="574" type="car" depart="1256.30" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="575" type="car" depart="1259.51" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="576" type="car" depart="1260.78" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="577" type="car" depart="1261.17" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="578" type="car" depart="1264.06" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="579" type="car" depart="1264.83" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="580" type="car" depart="1264.97" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="581" type="car" depart="1265.35" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="582" type="car" depart="1266.27" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="583" type="car" depart="1267.21" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="584" type="car" depart="1267.95" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="585" type="car" depart="1272.76" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="586" type="car" depart="1273.01" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="587" type="car" depart="1277.08" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="588" type="car" depart="1278.27" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="589" type="car" depart="1279.33" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="590" type="car" depart="1284.13" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="591" type="car" depart="1289.57" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="592" type="car" depart="1291.36" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="593" type="car" depart="1296.00" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="594" type="car" depart="1296.64" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="595" type="car" depart="1300.12" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="596" type="car" depart="1301.31" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="597" type="car" depart="1302.48" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="598" type="car" depart="1303.16" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="599" type="car" depart="1305.85" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="600" type="car" depart="1311.10" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="601" type="car" depart="1311.61" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="602" type="car" depart="1320.70" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="603" type="car" depart="1320.77" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="604" type="car" depart="1323.21" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="605" type="car" depart="1323.27" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="606" type="car" depart="1326.38" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="607" type="car" depart="1327.57" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="608" type="car" depart="1328.40" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="609" type="car" depart="1333.15" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="610" type="car" depart="1336.28" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="611" type="car" depart="1336.92" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="612" type="car" depart="1337.35" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="613" type="car" depart="1338.42" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="614" type="car" depart="1340.07" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="615" type="car" depart="1343.08" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="616" type="car" depart="1344.95" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to11 11to8 8to5 5to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="617" type="car" depart="1345.41" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="618" type="car" depart="1347.49" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="619" type="car" depart="1349.96" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="620" type="car" depart="1355.54" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="621" type="car" depart="1359.24" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="622" type="car" depart="1365.72" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="623" type="car" depart="1370.51" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="624" type="car" depart="1372.60" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="625" type="car" depart="1377.62" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="626" type="car" depart="1378.71" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="627" type="car" depart="1384.14" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="628" type="car" depart="1390.43" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="629" type="car" depart="1391.46" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="630" type="heavy" depart="1392.91" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="631" type="car" depart="1393.95" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to8 8to11 11to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="632" type="car" depart="1399.76" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to9 9to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="633" type="heavy" depart="1400.69" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="634" type="heavy" depart="1401.25" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="635" type="car" depart="1404.66" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="636" type="car" depart="1405.45" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="637" type="heavy" depart="1405.54" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="638" type="car" depart="1406.06" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="639" type="car" depart="1406.63" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="640" type="car" depart="1407.45" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="641" type="car" depart="1416.94" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="642" type="car" depart="1420.11" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="643" type="car" depart="1420.18" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="644" type="car" depart="1423.87" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="645" type="car" depart="1430.67" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="646" type="car" depart="1435.42" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="647" type="car" depart="1436.48" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="648" type="car" depart="1436.74" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="649" type="car" depart="1438.11" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to9 9to8 8to5 5to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="650" type="car" depart="1443.99" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="651" type="car" depart="1445.78" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="652" type="car" depart="1449.35" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="653" type="car" depart="1453.54" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="654" type="car" depart="1455.38" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="655" type="car" depart="1459.63" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="656" type="car" depart="1462.82" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="657" type="car" depart="1466.86" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="658" type="car" depart="1472.96" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="659" type="car" depart="1473.36" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="660" type="car" depart="1476.93" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="661" type="heavy" depart="1479.41" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="662" type="car" depart="1482.85" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="663" type="car" depart="1485.56" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="664" type="car" depart="1486.08" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="665" type="car" depart="1486.40" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="666" type="car" depart="1488.30" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="667" type="car" depart="1490.45" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="668" type="heavy" depart="1490.53" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="669" type="car" depart="1494.48" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="670" type="car" depart="1497.95" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="671" type="car" depart="1498.78" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="672" type="car" depart="1499.61" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="673" type="car" depart="1501.42" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to11 11to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="674" type="car" depart="1505.98" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="675" type="car" depart="1509.37" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="676" type="car" depart="1509.68" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="677" type="car" depart="1514.84" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="678" type="heavy" depart="1515.28" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="679" type="car" depart="1517.03" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="680" type="car" depart="1517.25" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="681" type="car" depart="1520.73" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="682" type="car" depart="1522.12" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to8 8to5 5to6 6to9 9to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="683" type="car" depart="1523.37" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="684" type="heavy" depart="1523.99" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="685" type="car" depart="1524.30" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="686" type="car" depart="1525.29" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="687" type="car" depart="1525.70" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="688" type="heavy" depart="1527.44" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="689" type="car" depart="1528.00" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="690" type="car" depart="1528.37" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="691" type="car" depart="1532.65" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="692" type="car" depart="1532.81" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="693" type="car" depart="1533.42" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="694" type="car" depart="1535.23" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="695" type="car" depart="1537.21" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="696" type="car" depart="1541.26" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="697" type="car" depart="1544.43" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="698" type="car" depart="1546.53" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="699" type="car" depart="1548.17" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="700" type="car" depart="1548.43" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="701" type="car" depart="1548.44" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to9 9to10 10to13 13to12 12to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="702" type="car" depart="1550.74" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="703" type="car" depart="1550.77" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="704" type="car" depart="1551.27" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="705" type="car" depart="1554.32" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="706" type="car" depart="1555.74" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="707" type="car" depart="1556.57" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="708" type="car" depart="1560.75" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="709" type="car" depart="1561.43" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="710" type="car" depart="1564.02" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="711" type="car" depart="1572.28" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="712" type="car" depart="1574.64" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="713" type="car" depart="1584.54" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="714" type="car" depart="1585.95" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="715" type="car" depart="1586.81" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="716" type="heavy" depart="1592.98" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="717" type="car" depart="1598.75" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="718" type="car" depart="1605.24" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="719" type="car" depart="1606.34" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="720" type="car" depart="1607.29" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="721" type="car" depart="1613.06" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="722" type="car" depart="1618.42" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="723" type="car" depart="1619.09" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="724" type="car" depart="1619.27" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="725" type="heavy" depart="1621.28" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="726" type="car" depart="1622.07" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="727" type="car" depart="1623.25" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="728" type="car" depart="1624.99" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="729" type="car" depart="1625.87" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="730" type="car" depart="1631.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="731" type="car" depart="1632.28" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="732" type="car" depart="1635.09" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="733" type="car" depart="1636.61" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="734" type="car" depart="1638.41" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="735" type="car" depart="1639.06" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="736" type="heavy" depart="1639.80" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="737" type="car" depart="1641.53" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="738" type="car" depart="1650.66" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="739" type="car" depart="1651.32" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="740" type="car" depart="1653.21" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="741" type="heavy" depart="1656.96" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="742" type="car" depart="1658.37" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="743" type="car" depart="1658.57" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="744" type="car" depart="1661.26" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="745" type="car" depart="1661.54" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="746" type="car" depart="1663.25" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="747" type="car" depart="1664.86" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="748" type="car" depart="1665.04" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="749" type="car" depart="1665.84" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="750" type="car" depart="1666.05" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="751" type="car" depart="1672.45" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="752" type="car" depart="1673.17" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="753" type="car" depart="1673.80" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="754" type="car" depart="1676.59" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="755" type="car" depart="1678.43" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="756" type="car" depart="1679.82" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="757" type="car" depart="1682.91" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="758" type="car" depart="1684.45" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="759" type="car" depart="1687.04" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="760" type="car" depart="1698.59" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="761" type="heavy" depart="1704.26" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="762" type="car" depart="1706.63" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="763" type="heavy" depart="1713.64" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="764" type="car" depart="1714.07" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="765" type="car" depart="1716.01" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="766" type="car" depart="1716.32" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="767" type="car" depart="1717.50" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="768" type="heavy" depart="1721.17" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="769" type="car" depart="1721.61" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="770" type="car" depart="1721.65" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="771" type="car" depart="1721.70" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="772" type="car" depart="1722.11" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="773" type="car" depart="1725.86" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="774" type="car" depart="1728.83" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="775" type="car" depart="1729.03" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="776" type="car" depart="1730.40" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="777" type="car" depart="1732.62" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="778" type="car" depart="1734.75" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="779" type="heavy" depart="1735.31" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="780" type="car" depart="1736.08" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="781" type="car" depart="1738.14" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="782" type="car" depart="1738.38" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="783" type="heavy" depart="1743.66" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to12 12to11 11to8 8to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="784" type="car" depart="1744.53" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="785" type="car" depart="1748.15" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="786" type="car" depart="1748.64" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="787" type="car" depart="1749.18" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="788" type="car" depart="1749.97" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="789" type="heavy" depart="1751.38" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="790" type="car" depart="1751.97" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="791" type="car" depart="1753.53" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="792" type="car" depart="1755.02" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="793" type="car" depart="1755.25" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="794" type="heavy" depart="1759.80" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="795" type="car" depart="1763.92" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="796" type="heavy" depart="1764.62" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="797" type="car" depart="1765.19" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="798" type="car" depart="1765.85" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="799" type="car" depart="1767.45" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="800" type="heavy" depart="1767.97" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="801" type="car" depart="1769.32" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="802" type="car" depart="1771.15" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="803" type="car" depart="1773.91" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="804" type="car" depart="1774.06" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="805" type="car" depart="1774.62" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="806" type="car" depart="1775.78" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="807" type="car" depart="1782.06" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="808" type="car" depart="1783.26" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="809" type="heavy" depart="1785.78" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="810" type="car" depart="1787.49" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="811" type="car" depart="1787.63" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="812" type="heavy" depart="1788.33" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="813" type="car" depart="1797.23" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="814" type="car" depart="1797.99" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="815" type="car" depart="1798.65" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="816" type="car" depart="1800.35" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="817" type="car" depart="1800.58" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to13 13to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="818" type="car" depart="1801.44" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="819" type="car" depart="1803.89" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="820" type="heavy" depart="1804.93" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="821" type="car" depart="1804.98" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="822" type="car" depart="1805.09" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="823" type="car" depart="1807.79" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="824" type="car" depart="1814.31" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="825" type="car" depart="1816.07" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="826" type="car" depart="1816.86" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="827" type="heavy" depart="1819.68" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="828" type="car" depart="1820.20" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="829" type="car" depart="1823.41" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="830" type="heavy" depart="1824.43" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="831" type="car" depart="1824.82" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="832" type="heavy" depart="1825.58" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="833" type="car" depart="1827.47" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="834" type="car" depart="1828.29" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="835" type="car" depart="1828.86" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="836" type="car" depart="1830.03" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="837" type="car" depart="1833.10" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="838" type="car" depart="1834.17" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="839" type="car" depart="1836.85" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="840" type="car" depart="1838.18" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="841" type="car" depart="1838.33" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to9 9to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="842" type="car" depart="1841.94" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="843" type="car" depart="1842.75" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="844" type="car" depart="1843.21" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="845" type="car" depart="1845.88" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="846" type="heavy" depart="1846.98" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="847" type="car" depart="1847.28" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="848" type="car" depart="1850.37" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="849" type="car" depart="1853.04" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="850" type="car" depart="1853.05" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="851" type="car" depart="1854.29" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="852" type="car" depart="1854.79" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="853" type="car" depart="1862.59" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="854" type="car" depart="1862.76" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="855" type="car" depart="1864.20" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="856" type="car" depart="1864.25" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="857" type="car" depart="1865.92" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="858" type="car" depart="1866.31" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="859" type="car" depart="1866.84" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="860" type="car" depart="1867.15" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="861" type="car" depart="1867.19" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="862" type="car" depart="1868.75" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="863" type="car" depart="1871.27" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="864" type="car" depart="1873.33" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="865" type="car" depart="1873.56" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="866" type="car" depart="1873.97" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="867" type="car" depart="1877.34" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="868" type="car" depart="1878.94" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="869" type="car" depart="1880.70" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="870" type="car" depart="1886.71" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="871" type="car" depart="1889.22" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="872" type="car" depart="1890.41" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="873" type="car" depart="1891.90" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="874" type="car" depart="1892.91" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="875" type="car" depart="1894.49" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="876" type="car" depart="1898.73" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="877" type="car" depart="1905.01" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="878" type="car" depart="1905.78" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="879" type="car" depart="1906.32" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="880" type="car" depart="1906.99" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="881" type="car" depart="1907.24" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="882" type="car" depart="1916.37" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="883" type="car" depart="1920.13" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="884" type="car" depart="1925.58" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="885" type="car" depart="1926.82" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="886" type="car" depart="1928.01" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="887" type="car" depart="1928.26" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="888" type="car" depart="1928.43" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="889" type="car" depart="1931.83" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="890" type="heavy" depart="1932.31" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="891" type="car" depart="1934.79" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="892" type="car" depart="1935.24" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="893" type="car" depart="1938.53" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="894" type="car" depart="1939.17" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="895" type="car" depart="1939.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="896" type="car" depart="1939.59" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="897" type="car" depart="1939.68" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="898" type="heavy" depart="1941.55" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="899" type="heavy" depart="1943.11" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="900" type="car" depart="1948.62" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="901" type="car" depart="1949.36" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="902" type="car" depart="1949.59" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="903" type="car" depart="1949.64" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="904" type="car" depart="1952.06" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="905" type="car" depart="1957.95" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="906" type="car" depart="1960.66" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="907" type="car" depart="1969.94" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="908" type="car" depart="1972.29" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="909" type="car" depart="1973.26" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="910" type="heavy" depart="1975.62" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="911" type="car" depart="1978.39" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="912" type="car" depart="1978.86" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="913" type="car" depart="1984.07" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="914" type="car" depart="1987.37" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="915" type="car" depart="1987.58" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="916" type="car" depart="1988.28" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="917" type="car" depart="1989.98" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="918" type="car" depart="1993.77" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="919" type="car" depart="1994.57" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="920" type="car" depart="1996.28" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="921" type="car" depart="1997.65" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="922" type="car" depart="1997.93" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="923" type="car" depart="2007.40" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="924" type="car" depart="2009.77" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="925" type="car" depart="2011.73" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="926" type="heavy" depart="2012.22" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="927" type="car" depart="2013.50" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="928" type="car" depart="2014.39" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="929" type="car" depart="2017.38" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="930" type="car" depart="2020.41" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="931" type="heavy" depart="2024.28" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="932" type="heavy" depart="2029.47" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="933" type="car" depart="2032.40" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="934" type="car" depart="2035.12" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="935" type="car" depart="2044.19" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="936" type="car" depart="2047.47" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="937" type="car" depart="2048.92" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="938" type="car" depart="2049.38" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="939" type="heavy" depart="2049.73" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="940" type="car" depart="2049.74" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="941" type="car" depart="2051.04" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="942" type="car" depart="2056.90" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="943" type="car" depart="2060.50" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="944" type="car" depart="2062.02" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="945" type="heavy" depart="2062.82" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="946" type="car" depart="2064.81" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="947" type="car" depart="2066.08" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="948" type="car" depart="2069.57" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="949" type="car" depart="2070.10" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="950" type="car" depart="2070.56" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="951" type="car" depart="2070.59" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="952" type="car" depart="2071.47" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="953" type="car" depart="2072.66" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="954" type="car" depart="2074.00" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="955" type="car" depart="2076.47" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="956" type="car" depart="2078.24" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="957" type="car" depart="2081.56" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="958" type="car" depart="2086.39" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="959" type="car" depart="2086.72" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="960" type="heavy" depart="2089.54" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="961" type="car" depart="2094.92" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="962" type="car" depart="2095.65" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to6 6to7 7to10 10to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="963" type="car" depart="2104.30" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="964" type="car" depart="2107.44" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="965" type="car" depart="2107.56" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="966" type="car" depart="2108.23" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="967" type="car" depart="2108.73" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="968" type="car" depart="2110.03" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="969" type="car" depart="2111.78" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="970" type="car" depart="2112.98" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to8 8to11 11to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="971" type="car" depart="2114.66" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="972" type="car" depart="2114.75" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="973" type="car" depart="2115.73" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="974" type="car" depart="2117.45" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="975" type="car" depart="2123.39" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="976" type="car" depart="2123.51" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="977" type="car" depart="2124.51" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="978" type="car" depart="2144.45" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="979" type="heavy" depart="2144.64" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="980" type="car" depart="2151.49" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="981" type="car" depart="2152.65" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="982" type="car" depart="2153.08" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="983" type="car" depart="2153.55" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="984" type="car" depart="2155.06" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="985" type="heavy" depart="2155.82" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="986" type="car" depart="2158.43" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="987" type="car" depart="2162.49" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="988" type="car" depart="2164.15" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="989" type="heavy" depart="2167.51" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="990" type="heavy" depart="2169.63" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="991" type="car" depart="2173.76" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to11 11to8 8to9 9to10 10to13 13to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="992" type="car" depart="2176.74" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="993" type="car" depart="2178.36" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="994" type="car" depart="2185.10" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="995" type="car" depart="2197.21" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="996" type="car" depart="2199.79" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="997" type="car" depart="2200.09" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to13 13to12 12to9 9to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="998" type="car" depart="2204.51" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="999" type="car" depart="2205.98" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1000" type="car" depart="2206.75" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1001" type="car" depart="2206.76" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1002" type="car" depart="2207.66" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1003" type="heavy" depart="2208.26" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1004" type="car" depart="2208.37" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1005" type="car" depart="2208.49" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1006" type="heavy" depart="2218.64" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1007" type="car" depart="2223.14" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1008" type="car" depart="2224.16" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1009" type="car" depart="2225.52" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1010" type="car" depart="2226.83" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1011" type="car" depart="2230.35" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1012" type="car" depart="2232.90" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1013" type="car" depart="2233.08" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1014" type="car" depart="2234.05" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1015" type="car" depart="2234.30" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to7 7to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1016" type="car" depart="2234.50" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1017" type="car" depart="2235.07" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1018" type="car" depart="2240.05" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1019" type="car" depart="2243.04" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1020" type="car" depart="2247.51" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1021" type="car" depart="2253.51" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1022" type="car" depart="2255.97" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1023" type="car" depart="2257.57" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1024" type="car" depart="2259.10" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1025" type="car" depart="2260.18" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1026" type="car" depart="2264.40" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1027" type="car" depart="2265.49" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1028" type="car" depart="2269.75" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1029" type="car" depart="2270.29" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1030" type="car" depart="2273.08" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1031" type="heavy" depart="2279.24" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1032" type="heavy" depart="2279.80" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1033" type="car" depart="2280.39" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1034" type="car" depart="2280.72" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1035" type="car" depart="2282.56" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1036" type="car" depart="2282.57" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1037" type="car" depart="2284.37" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1038" type="car" depart="2284.81" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1039" type="car" depart="2287.27" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1040" type="car" depart="2288.93" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1041" type="car" depart="2292.78" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1042" type="heavy" depart="2294.50" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1043" type="car" depart="2295.35" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1044" type="car" depart="2296.94" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1045" type="car" depart="2298.26" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1046" type="car" depart="2300.04" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to11 11to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1047" type="car" depart="2303.89" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1048" type="car" depart="2304.87" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1049" type="car" depart="2309.35" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to7 7to10 10to9 9to8 8to5 5to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1050" type="car" depart="2310.10" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1051" type="car" depart="2311.12" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1052" type="car" depart="2315.03" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1053" type="car" depart="2316.50" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1054" type="heavy" depart="2321.16" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1055" type="car" depart="2324.52" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1056" type="car" depart="2326.50" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1057" type="car" depart="2327.65" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1058" type="car" depart="2334.38" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to5 5to8 8to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1059" type="car" depart="2335.09" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1060" type="car" depart="2337.38" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1061" type="car" depart="2338.56" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1062" type="car" depart="2342.58" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1063" type="car" depart="2343.76" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1064" type="car" depart="2345.39" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1065" type="car" depart="2345.77" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1066" type="car" depart="2349.56" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1067" type="car" depart="2351.66" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1068" type="heavy" depart="2353.22" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1069" type="car" depart="2353.32" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1070" type="car" depart="2353.84" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1071" type="car" depart="2356.20" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1072" type="car" depart="2358.65" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1073" type="car" depart="2362.40" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1074" type="car" depart="2368.40" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1075" type="heavy" depart="2368.62" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1076" type="car" depart="2370.87" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1077" type="car" depart="2371.68" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1078" type="car" depart="2373.05" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1079" type="car" depart="2376.13" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to8 8to11 11to12 12to9 9to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1080" type="car" depart="2379.02" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1081" type="car" depart="2379.05" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1082" type="car" depart="2379.30" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1083" type="car" depart="2380.10" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1084" type="car" depart="2380.80" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1085" type="car" depart="2382.96" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1086" type="car" depart="2383.24" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1087" type="car" depart="2385.57" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to9 9to10 10to7 7to6 6to9 9to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1088" type="car" depart="2387.71" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1089" type="car" depart="2387.93" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1090" type="car" depart="2388.83" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1091" type="car" depart="2390.39" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to9 9to6 6to7 7to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1092" type="car" depart="2391.89" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1093" type="car" depart="2397.41" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1094" type="car" depart="2408.26" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1095" type="car" depart="2410.19" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1096" type="car" depart="2413.42" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to7 7to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1097" type="car" depart="2416.04" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1098" type="car" depart="2416.29" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1099" type="car" depart="2417.21" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1100" type="car" depart="2417.23" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1101" type="car" depart="2417.54" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1102" type="heavy" depart="2418.99" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1103" type="car" depart="2422.13" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1104" type="car" depart="2430.06" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1105" type="car" depart="2432.19" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1106" type="car" depart="2434.92" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1107" type="car" depart="2435.14" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1108" type="heavy" depart="2435.27" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1109" type="car" depart="2439.16" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1110" type="car" depart="2439.54" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1111" type="car" depart="2439.67" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1112" type="car" depart="2441.71" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1113" type="car" depart="2448.66" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1114" type="car" depart="2449.65" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1115" type="car" depart="2456.00" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1116" type="car" depart="2457.74" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1117" type="car" depart="2459.43" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1118" type="car" depart="2461.61" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1119" type="car" depart="2461.85" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1120" type="car" depart="2464.01" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1121" type="car" depart="2464.08" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1122" type="car" depart="2467.79" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to5 5to6 6to9 9to10 10to7 7to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1123" type="car" depart="2468.95" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1124" type="car" depart="2469.95" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1125" type="car" depart="2472.19" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1126" type="car" depart="2476.78" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1127" type="heavy" depart="2481.52" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1128" type="car" depart="2482.65" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1129" type="car" depart="2484.45" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1130" type="heavy" depart="2486.96" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1131" type="car" depart="2488.54" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1132" type="car" depart="2491.21" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1133" type="car" depart="2491.60" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1134" type="car" depart="2492.68" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1135" type="car" depart="2494.38" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1136" type="car" depart="2494.51" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1137" type="car" depart="2494.77" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1138" type="car" depart="2494.87" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1139" type="car" depart="2495.32" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1140" type="car" depart="2495.65" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1141" type="car" depart="2498.50" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1142" type="car" depart="2504.88" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1143" type="heavy" depart="2505.62" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1144" type="heavy" depart="2507.32" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1145" type="car" depart="2508.57" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1146" type="car" depart="2509.12" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1147" type="car" depart="2513.59" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1148" type="car" depart="2514.42" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1149" type="car" depart="2516.26" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1150" type="car" depart="2521.50" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1151" type="car" depart="2523.71" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1152" type="car" depart="2523.78" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1153" type="car" depart="2524.68" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to8 8to5 5to6 6to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1154" type="car" depart="2529.24" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1155" type="car" depart="2531.55" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1156" type="car" depart="2531.56" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1157" type="car" depart="2533.24" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1158" type="car" depart="2534.69" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1159" type="car" depart="2534.99" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1160" type="car" depart="2538.74" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1161" type="car" depart="2538.79" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1162" type="car" depart="2539.45" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1163" type="car" depart="2540.38" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1164" type="car" depart="2543.30" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1165" type="car" depart="2545.07" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1166" type="car" depart="2545.71" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1167" type="car" depart="2548.27" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1168" type="car" depart="2548.67" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1169" type="car" depart="2548.68" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1170" type="car" depart="2549.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1171" type="car" depart="2557.02" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1172" type="car" depart="2558.58" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1173" type="heavy" depart="2559.00" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1174" type="car" depart="2561.19" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1175" type="car" depart="2563.14" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1176" type="car" depart="2566.08" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1177" type="car" depart="2566.29" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1178" type="car" depart="2567.68" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1179" type="heavy" depart="2568.60" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1180" type="car" depart="2573.41" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1181" type="car" depart="2575.40" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1182" type="car" depart="2576.73" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1183" type="heavy" depart="2577.15" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1184" type="car" depart="2580.55" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1185" type="car" depart="2584.57" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1186" type="heavy" depart="2585.41" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1187" type="car" depart="2585.44" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to9 9to12 12to13 13to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1188" type="car" depart="2586.07" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1189" type="heavy" depart="2590.62" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1190" type="car" depart="2593.43" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1191" type="car" depart="2594.21" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1192" type="car" depart="2603.90" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to9 9to10 10to7 7to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1193" type="car" depart="2605.40" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1194" type="car" depart="2605.95" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1195" type="car" depart="2607.34" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1196" type="heavy" depart="2607.48" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1197" type="heavy" depart="2608.29" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1198" type="heavy" depart="2609.95" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1199" type="car" depart="2618.20" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1200" type="heavy" depart="2618.54" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1201" type="car" depart="2620.52" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1202" type="car" depart="2622.57" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1203" type="car" depart="2623.43" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1204" type="car" depart="2624.49" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1205" type="car" depart="2626.59" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1206" type="car" depart="2626.84" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1207" type="car" depart="2631.06" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1208" type="car" depart="2631.74" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to8 8to5 5to6 6to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1209" type="car" depart="2634.25" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1210" type="car" depart="2635.12" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1211" type="car" depart="2636.55" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1212" type="car" depart="2637.47" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to13 13to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1213" type="car" depart="2647.66" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1214" type="car" depart="2649.87" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1215" type="car" depart="2655.46" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to11 11to12 12to9 9to8 8to11 11to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1216" type="car" depart="2664.00" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1217" type="car" depart="2664.16" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1218" type="car" depart="2667.21" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1219" type="car" depart="2671.60" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1220" type="car" depart="2676.38" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1221" type="car" depart="2676.83" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1222" type="car" depart="2680.92" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1223" type="car" depart="2682.22" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to10 10to7 7to6 6to9 9to10 10to7 7to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1224" type="car" depart="2684.45" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1225" type="car" depart="2688.65" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1226" type="car" depart="2689.71" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1227" type="car" depart="2698.38" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1228" type="car" depart="2703.53" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1229" type="car" depart="2712.66" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1230" type="car" depart="2716.34" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1231" type="car" depart="2717.78" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1232" type="car" depart="2719.54" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1233" type="car" depart="2725.48" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1234" type="car" depart="2726.74" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1235" type="car" depart="2726.77" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1236" type="heavy" depart="2729.89" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1237" type="car" depart="2730.68" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1238" type="car" depart="2732.86" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1239" type="car" depart="2734.98" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1240" type="car" depart="2738.15" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1241" type="car" depart="2741.25" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1242" type="car" depart="2745.90" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1243" type="car" depart="2746.20" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1244" type="car" depart="2747.74" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1245" type="car" depart="2750.76" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1246" type="car" depart="2751.65" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1247" type="car" depart="2752.71" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1248" type="car" depart="2761.11" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1249" type="car" depart="2763.80" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to9 9to6 6to5 5to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1250" type="car" depart="2767.51" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to9 9to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1251" type="car" depart="2767.88" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1252" type="car" depart="2768.40" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1253" type="car" depart="2768.45" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1254" type="car" depart="2768.48" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1255" type="car" depart="2769.10" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1256" type="car" depart="2769.58" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1257" type="car" depart="2775.31" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1258" type="car" depart="2777.42" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to8 8to5 5to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1259" type="car" depart="2782.61" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1260" type="heavy" depart="2785.91" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1261" type="car" depart="2790.60" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1262" type="car" depart="2792.23" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1263" type="heavy" depart="2799.99" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1264" type="car" depart="2805.53" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1265" type="car" depart="2805.65" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1266" type="car" depart="2807.57" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1267" type="car" depart="2807.94" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1268" type="car" depart="2809.47" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1269" type="car" depart="2811.62" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1270" type="car" depart="2812.63" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1271" type="car" depart="2812.69" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1272" type="car" depart="2813.16" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1273" type="heavy" depart="2817.63" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1274" type="car" depart="2818.25" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1275" type="car" depart="2820.10" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1276" type="car" depart="2820.34" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1277" type="car" depart="2820.47" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1278" type="car" depart="2821.39" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1279" type="car" depart="2823.58" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1280" type="car" depart="2828.35" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1281" type="car" depart="2828.43" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1282" type="car" depart="2828.97" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1283" type="car" depart="2830.63" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1284" type="car" depart="2836.42" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1285" type="car" depart="2841.24" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1286" type="car" depart="2842.93" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1287" type="car" depart="2844.20" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to7 7to6 6to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1288" type="car" depart="2844.35" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1289" type="car" depart="2844.72" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1290" type="car" depart="2846.90" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1291" type="car" depart="2848.72" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to9 9to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1292" type="car" depart="2853.05" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1293" type="car" depart="2853.62" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1294" type="heavy" depart="2855.80" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1295" type="car" depart="2857.57" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1296" type="car" depart="2859.67" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1297" type="car" depart="2861.38" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to11 11to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1298" type="car" depart="2861.60" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1299" type="car" depart="2861.82" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to7 7to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1300" type="car" depart="2866.37" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1301" type="car" depart="2873.80" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1302" type="car" depart="2876.44" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1303" type="heavy" depart="2880.36" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1304" type="heavy" depart="2882.33" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1305" type="car" depart="2888.17" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1306" type="car" depart="2890.59" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1307" type="car" depart="2892.29" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1308" type="car" depart="2893.74" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1309" type="car" depart="2894.27" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1310" type="heavy" depart="2896.14" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1311" type="car" depart="2897.06" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1312" type="car" depart="2898.11" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1313" type="car" depart="2901.24" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1314" type="heavy" depart="2905.02" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1315" type="car" depart="2907.20" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1316" type="car" depart="2912.09" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1317" type="car" depart="2914.00" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1318" type="car" depart="2918.16" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1319" type="car" depart="2921.43" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1320" type="car" depart="2922.31" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1321" type="car" depart="2929.13" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1322" type="car" depart="2929.18" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1323" type="car" depart="2929.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1324" type="car" depart="2932.10" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1325" type="car" depart="2935.48" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1326" type="car" depart="2938.09" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1327" type="car" depart="2938.40" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to13 13to12 12to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1328" type="car" depart="2941.26" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1329" type="car" depart="2942.61" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1330" type="car" depart="2943.57" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1331" type="car" depart="2944.14" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1332" type="car" depart="2946.88" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1333" type="car" depart="2947.61" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to7 7to10 10to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1334" type="car" depart="2947.66" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1335" type="car" depart="2953.41" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1336" type="car" depart="2955.16" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to11 11to12 12to9 9to8 8to11 11to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1337" type="car" depart="2959.14" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1338" type="car" depart="2961.81" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1339" type="car" depart="2962.03" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1340" type="car" depart="2966.94" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1341" type="car" depart="2968.81" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1342" type="car" depart="2969.17" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1343" type="car" depart="2970.28" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1344" type="car" depart="2971.18" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1345" type="car" depart="2977.58" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1346" type="car" depart="2977.81" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1347" type="car" depart="2983.41" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1348" type="car" depart="2987.83" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1349" type="car" depart="2988.04" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1350" type="car" depart="2988.13" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to5 5to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1351" type="car" depart="2992.65" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1352" type="car" depart="2996.01" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1353" type="car" depart="2998.26" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1354" type="heavy" depart="3000.90" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1355" type="car" depart="3003.65" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1356" type="heavy" depart="3005.76" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1357" type="heavy" depart="3005.77" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to11 11to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1358" type="car" depart="3006.49" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1359" type="car" depart="3010.95" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1360" type="car" depart="3015.96" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1361" type="heavy" depart="3016.28" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1362" type="car" depart="3017.26" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1363" type="car" depart="3019.11" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1364" type="car" depart="3019.41" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to8 8to5 5to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1365" type="car" depart="3021.27" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1366" type="car" depart="3021.65" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1367" type="car" depart="3022.38" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1368" type="car" depart="3026.25" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1369" type="car" depart="3027.31" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1370" type="car" depart="3028.42" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1371" type="car" depart="3030.93" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1372" type="car" depart="3034.83" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1373" type="car" depart="3037.57" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1374" type="car" depart="3038.37" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1375" type="car" depart="3041.30" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1376" type="car" depart="3042.79" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1377" type="car" depart="3043.18" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1378" type="car" depart="3044.15" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1379" type="car" depart="3045.01" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1380" type="car" depart="3045.70" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1381" type="car" depart="3051.49" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to11 11to8 8to9 9to12 12to13 13to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1382" type="car" depart="3052.76" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1383" type="car" depart="3056.21" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1384" type="car" depart="3056.34" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1385" type="car" depart="3057.06" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1386" type="car" depart="3068.57" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1387" type="car" depart="3068.93" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1388" type="car" depart="3069.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1389" type="car" depart="3069.89" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1390" type="car" depart="3072.25" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1391" type="car" depart="3075.40" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1392" type="car" depart="3077.31" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1393" type="car" depart="3078.73" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1394" type="car" depart="3082.75" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1395" type="car" depart="3086.75" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1396" type="car" depart="3088.95" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1397" type="car" depart="3089.48" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to5 5to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1398" type="car" depart="3091.05" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to11 11to8 8to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1399" type="car" depart="3094.41" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1400" type="car" depart="3100.60" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1401" type="car" depart="3104.80" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to9 9to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1402" type="car" depart="3111.34" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1403" type="car" depart="3112.34" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1404" type="car" depart="3113.88" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1405" type="car" depart="3116.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1406" type="car" depart="3117.30" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1407" type="car" depart="3118.06" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1408" type="car" depart="3128.20" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1409" type="car" depart="3129.47" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1410" type="car" depart="3132.04" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1411" type="car" depart="3132.29" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1412" type="car" depart="3136.93" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1413" type="car" depart="3141.15" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1414" type="car" depart="3141.98" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1415" type="heavy" depart="3147.05" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1416" type="car" depart="3148.42" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1417" type="heavy" depart="3148.90" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to5 5to8 8to9 9to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1418" type="car" depart="3150.49" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1419" type="car" depart="3151.07" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to5 5to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1420" type="car" depart="3156.29" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1421" type="heavy" depart="3158.74" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1422" type="car" depart="3161.86" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1423" type="heavy" depart="3164.92" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1424" type="car" depart="3165.64" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to9 9to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1425" type="car" depart="3167.64" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1426" type="car" depart="3169.00" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1427" type="car" depart="3169.44" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1428" type="car" depart="3169.62" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1429" type="car" depart="3173.15" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1430" type="car" depart="3173.37" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1431" type="car" depart="3173.45" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1432" type="car" depart="3174.01" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1433" type="car" depart="3174.41" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1434" type="car" depart="3175.97" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to10 10to7 7to6 6to5 5to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1435" type="car" depart="3179.22" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1436" type="car" depart="3181.77" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1437" type="car" depart="3182.19" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1438" type="car" depart="3182.31" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1439" type="car" depart="3185.82" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1440" type="car" depart="3186.40" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1441" type="car" depart="3187.27" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1442" type="heavy" depart="3187.51" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1443" type="car" depart="3189.03" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1444" type="car" depart="3190.69" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1445" type="car" depart="3191.15" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1446" type="heavy" depart="3195.96" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1447" type="car" depart="3197.03" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1448" type="car" depart="3202.19" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1449" type="car" depart="3203.69" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to9 9to8 8to11 11to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1450" type="car" depart="3205.63" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1451" type="car" depart="3206.82" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1452" type="car" depart="3208.49" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1453" type="car" depart="3210.95" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1454" type="car" depart="3213.32" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1455" type="car" depart="3217.06" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1456" type="car" depart="3222.30" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to11 11to8 8to5 5to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1457" type="car" depart="3222.76" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1458" type="car" depart="3224.61" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1459" type="car" depart="3225.07" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1460" type="car" depart="3229.99" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1461" type="car" depart="3230.35" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1462" type="car" depart="3233.82" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1463" type="car" depart="3233.99" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1464" type="car" depart="3235.31" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1465" type="car" depart="3238.48" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1466" type="car" depart="3241.06" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1467" type="car" depart="3241.30" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1468" type="car" depart="3241.91" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1469" type="heavy" depart="3253.11" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1470" type="car" depart="3257.38" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1471" type="car" depart="3257.38" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1472" type="car" depart="3258.55" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1473" type="heavy" depart="3259.94" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1474" type="car" depart="3261.09" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1475" type="heavy" depart="3261.33" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1476" type="car" depart="3262.03" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1477" type="car" depart="3271.11" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1478" type="car" depart="3272.32" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1479" type="car" depart="3272.48" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1480" type="car" depart="3274.69" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to6 6to7 7to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1481" type="car" depart="3276.77" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1482" type="heavy" depart="3278.67" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1483" type="car" depart="3279.49" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1484" type="car" depart="3280.70" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1485" type="heavy" depart="3282.74" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1486" type="heavy" depart="3284.00" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1487" type="car" depart="3284.67" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1488" type="car" depart="3286.71" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1489" type="car" depart="3287.08" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1490" type="car" depart="3289.51" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1491" type="car" depart="3289.88" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1492" type="car" depart="3290.48" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1493" type="car" depart="3291.87" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1494" type="car" depart="3292.06" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1495" type="car" depart="3296.06" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1496" type="car" depart="3300.51" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to5 5to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1497" type="car" depart="3303.02" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to13 13to12 12to9 9to8 8to11 11to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1498" type="car" depart="3304.39" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1499" type="car" depart="3304.84" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1500" type="car" depart="3305.77" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1501" type="car" depart="3306.43" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1502" type="car" depart="3307.81" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1503" type="car" depart="3310.22" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1504" type="car" depart="3312.58" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1505" type="car" depart="3315.31" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1506" type="car" depart="3315.43" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1507" type="car" depart="3319.65" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1508" type="car" depart="3320.74" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1509" type="car" depart="3321.19" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1510" type="car" depart="3321.47" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1511" type="car" depart="3321.98" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1512" type="heavy" depart="3322.15" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to13 13to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1513" type="car" depart="3323.22" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1514" type="car" depart="3323.91" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1515" type="heavy" depart="3325.53" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1516" type="car" depart="3326.69" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1517" type="car" depart="3328.42" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1518" type="heavy" depart="3335.47" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1519" type="car" depart="3336.27" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1520" type="car" depart="3339.52" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1521" type="car" depart="3340.80" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1522" type="car" depart="3342.35" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1523" type="car" depart="3344.94" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1524" type="car" depart="3344.98" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1525" type="car" depart="3346.02" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1526" type="car" depart="3346.75" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1527" type="car" depart="3353.69" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1528" type="car" depart="3354.35" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1529" type="car" depart="3358.06" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1530" type="car" depart="3363.33" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1531" type="car" depart="3363.53" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to13 13to10 10to7 7to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1532" type="car" depart="3369.68" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1533" type="car" depart="3372.02" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to6 6to7 7to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1534" type="car" depart="3372.42" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1535" type="car" depart="3373.15" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1536" type="car" depart="3373.22" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1537" type="car" depart="3374.68" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1538" type="car" depart="3382.32" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1539" type="car" depart="3382.71" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1540" type="car" depart="3385.05" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1541" type="car" depart="3387.62" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1542" type="car" depart="3387.69" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1543" type="car" depart="3391.46" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1544" type="car" depart="3391.82" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to11 11to12 12to13 13to10 10to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1545" type="car" depart="3398.56" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1546" type="car" depart="3399.10" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1547" type="car" depart="3405.44" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1548" type="car" depart="3406.02" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1549" type="car" depart="3406.23" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to9 9to6 6to1"/></vehicle>
    <vehicle id="1550" type="car" depart="3407.21" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1551" type="car" depart="3409.93" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1552" type="heavy" depart="3411.02" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1553" type="car" depart="3414.54" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to13 13to12 12to9 9to6 6to7 7to10 10to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1554" type="heavy" depart="3418.87" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1555" type="car" depart="3426.38" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to9 9to12 12to4"/></vehicle>
    <vehicle id="1556" type="car" depart="3427.47" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1557" type="heavy" depart="3428.44" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1558" type="heavy" depart="3430.12" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1559" type="car" depart="3431.20" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1560" type="car" depart="3431.29" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1561" type="car" depart="3432.01" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1562" type="car" depart="3435.45" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1563" type="heavy" depart="3436.43" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1564" type="car" depart="3438.25" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to8 8to5 5to6 6to7 7to10 10to13 13to12 12to9 9to10 10to7 7to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1565" type="car" depart="3440.87" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1566" type="car" depart="3448.14" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1567" type="car" depart="3449.43" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1568" type="car" depart="3453.38" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1569" type="car" depart="3456.72" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to12 12to4"/></vehicle>
    <vehicle id="1570" type="car" depart="3458.68" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1571" type="car" depart="3459.30" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1572" type="car" depart="3459.97" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to7 7to10 10to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1573" type="car" depart="3466.13" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1574" type="car" depart="3466.17" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1575" type="car" depart="3474.28" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to7 7to10 10to13 13to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1576" type="heavy" depart="3475.09" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1577" type="car" depart="3476.83" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1578" type="car" depart="3477.18" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1579" type="car" depart="3477.55" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1580" type="car" depart="3480.88" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1581" type="car" depart="3490.20" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to8 8to2"/></vehicle>
    <vehicle id="1582" type="heavy" depart="3491.32" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1583" type="car" depart="3496.17" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1584" type="car" depart="3499.18" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1585" type="car" depart="3507.82" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to9 9to6 6to5 5to8 8to9 9to10 10to7 7to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1586" type="car" depart="3510.77" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1587" type="car" depart="3511.16" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to9 9to10 10to3"/></vehicle>
    <vehicle id="1588" type="car" depart="3511.35" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1589" type="car" depart="3512.76" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to5 5to6 6to9 9to8 8to2"/></vehicle>
    <vehicle id="1590" type="car" depart="3514.21" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to2"/></vehicle>
    <vehicle id="1591" type="car" depart="3514.66" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1592" type="heavy" depart="3516.19" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to7 7to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1593" type="car" depart="3517.81" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1594" type="car" depart="3519.95" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1595" type="car" depart="3520.13" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to7 7to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1596" type="car" depart="3520.20" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to5 5to8 8to11 11to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1597" type="car" depart="3521.52" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1598" type="car" depart="3523.88" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1599" type="car" depart="3524.50" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to10 10to3"/></vehicle>
    <vehicle id="1600" type="car" depart="3527.33" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to4"/></vehicle>
    <vehicle id="1601" type="car" depart="3529.43" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1602" type="heavy" depart="3531.20" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1603" type="car" depart="3531.47" departLane="best" departSpeed="max"><route edges="4to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1604" type="car" depart="3537.42" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1605" type="car" depart="3537.46" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1606" type="car" depart="3541.63" departLane="best" departSpeed="max"><route edges="1to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1607" type="heavy" depart="3542.98" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1608" type="car" depart="3545.18" departLane="best" departSpeed="max"><route edges="1to6 6to7 7to10 10to3"/></vehicle>
    <vehicle id="1609" type="heavy" depart="3547.34" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1610" type="car" depart="3552.15" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1611" type="car" depart="3553.55" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1612" type="car" depart="3553.96" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to9 9to6 6to1"/></vehicle>
    <vehicle id="1613" type="car" depart="3556.07" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1614" type="car" depart="3558.42" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1615" type="car" depart="3559.11" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to12 12to11 11to8 8to9 9to10 10to3"/></vehicle>
    <vehicle id="1616" type="car" depart="3564.71" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1617" type="car" depart="3565.09" departLane="best" departSpeed="max"><route edges="2to8 8to9 9to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1618" type="car" depart="3568.36" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to9 9to6 6to5 5to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1619" type="car" depart="3572.95" departLane="best" departSpeed="max"><route edges="4to12 12to13 13to10 10to7 7to6 6to1"/></vehicle>
    <vehicle id="1620" type="car" depart="3574.01" departLane="best" departSpeed="max"><route edges="1to6 6to9 9to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1621" type="heavy" depart="3575.78" departLane="best" departSpeed="max"><route edges="2to8 8to5 5to6 6to1"/></vehicle>
    <vehicle id="1622" type="car" depart="3578.60" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to4"/></vehicle>
    <vehicle id="1623" type="heavy" depart="3582.11" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to9 9to8 8to11 11to12 12to9 9to6 6to7 7to10 10to9 9to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1624" type="car" depart="3584.66" departLane="best" departSpeed="max"><route edges="3to10 10to13 13to12 12to11 11to8 8to2"/></vehicle>
    <vehicle id="1625" type="car" depart="3586.03" departLane="best" departSpeed="max"><route edges="3to10 10to7 7to6 6to9 9to8 8to5 5to6 6to9 9to12 12to13 13to10 10to3"/></vehicle>
    <vehicle id="1626" type="car" depart="3588.50" departLane="best" departSpeed="max"><route edges="2to8 8to11 11to12 12to4"/></vehicle>
    <vehicle id="1627" type="car" depart="3593.16" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to6 6to1"/></vehicle>
    <vehicle id="1628" type="car" depart="3595.26" departLane="best" departSpeed="max"><route edges="4to12 12to9 9to6 6to5 5to8 8to2"/></vehicle>
    <vehicle id="1629" type="car" depart="3596.86" departLane="best" departSpeed="max"><route edges="3to10 10to9 9to12 12to11 11to8 8to5 5to6 6to1"/></vehicle>
</routes>
