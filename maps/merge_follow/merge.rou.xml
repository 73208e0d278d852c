<routes>
  <!-- The slow car ahead of av1: a delivery van (b_0 disallows it) at 5 m/s; it takes
       lane 1 of b, beside av1's lane 0, and merges back into c_0 inside J2. Its desired
       speed is drawn from SUMO's seed: 5 m/s +- 2.5 % (speedFactor x the 13.89 m/s limit,
       cut at 4.75 and 5.25 m/s: it still drives 850 m within the run's 185 s, and av1 behind
       it stays below the 5.5 m/s test/integration/test_junctions.py allows). departSpeed
       "desired": with a number SUMO raises a lower draw to the depart speed. -->
  <vType id="van" vClass="delivery" length="6.0" maxSpeed="13.89" speedFactor="normc(0.3600,0.0090,0.3420,0.3780)" accel="1.5" decel="4.0" sigma="0"/>
  <route id="abc" edges="a b c"/>
  <vehicle id="slow" type="van" route="abc" depart="0" departPos="90" departSpeed="desired" departLane="0"/>
</routes>
