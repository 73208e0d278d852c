<routes>
  <!-- Priority traffic on the main road, timed to reach J with av1 (which comes from the side road). -->
  <vType id="car" length="4.5" maxSpeed="13.89" accel="2.6" decel="4.5" sigma="0"/>
  <route id="main" edges="main_in main_out"/>
  <vehicle id="prio1" type="car" route="main" depart="0" departPos="90" departSpeed="13.89"/>
  <vehicle id="prio2" type="car" route="main" depart="2" departPos="90" departSpeed="13.89"/>
</routes>
