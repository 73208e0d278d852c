<routes>
  <!-- Priority traffic on the main road, timed to reach J with av1 (which comes from the side road).
       Each car's desired speed is drawn from SUMO's seed: the 13.89 m/s limit x normc(1, 0.02,
       0.96, 1.04), raised by SUMO to at least the 13.89 m/s departSpeed (13.89..14.45 m/s): J is
       reached up to ~0.5 s earlier. -->
  <vType id="car" length="4.5" maxSpeed="14.5" speedFactor="normc(1,0.02,0.96,1.04)" accel="2.6" decel="4.5" sigma="0"/>
  <route id="main" edges="main_in main_out"/>
  <vehicle id="prio1" type="car" route="main" depart="0" departPos="90" departSpeed="13.89"/>
  <vehicle id="prio2" type="car" route="main" depart="2" departPos="90" departSpeed="13.89"/>
</routes>
