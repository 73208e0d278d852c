<routes>
  <!-- The slow car ahead of av1: a delivery van (b_0 disallows it) at 5 m/s; it takes
       lane 1 of b, beside av1's lane 0, and merges back into c_0 inside J2. Its desired
       speed is drawn from SUMO's seed: 5 m/s +- 5 % (speedFactor x the 13.89 m/s limit,
       cut at 4.75 and 5.5 m/s: it still drives 850 m within the run's 185 s). -->
  <vType id="van" vClass="delivery" length="6.0" maxSpeed="13.89" speedFactor="normc(0.3600,0.0180,0.3420,0.3960)" accel="1.5" decel="4.0" sigma="0"/>
  <route id="abc" edges="a b c"/>
  <vehicle id="slow" type="van" route="abc" depart="0" departPos="90" departSpeed="5.0" departLane="0"/>
</routes>
