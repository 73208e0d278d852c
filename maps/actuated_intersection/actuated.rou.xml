<?xml version="1.0" encoding="UTF-8"?>
<!-- Random cross traffic at the actuated junction J1 (the AV, av1, comes from scenario.yaml).
     q_*: standing queues at t = 0 on in_N, in_S, in_E; f_*/t_*: flows, probability =
     insertion chance per second. Flows on in_W start at t = 1 s, after av1 is inserted
     on in_W lane 0 (they insert at the edge start, behind it). -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="9.0" width="2.4" maxSpeed="12.0" accel="1.2" decel="4.0" sigma="0.3"/>
    <route id="W_E" edges="in_W out_E"/>
    <route id="W_N" edges="in_W out_N"/>
    <route id="W_S" edges="in_W out_S"/>
    <route id="E_W" edges="in_E out_W"/>
    <route id="E_S" edges="in_E out_S"/>
    <route id="E_N" edges="in_E out_N"/>
    <route id="S_N" edges="in_S out_N"/>
    <route id="S_W" edges="in_S out_W"/>
    <route id="S_E" edges="in_S out_E"/>
    <route id="N_S" edges="in_N out_S"/>
    <route id="N_E" edges="in_N out_E"/>
    <route id="N_W" edges="in_N out_W"/>
    <vehicle id="q_N0_0" type="car" route="N_S" depart="0" departLane="0" departPos="438.6" departSpeed="0"/>
    <vehicle id="q_N0_1" type="car" route="N_S" depart="0" departLane="0" departPos="431.6" departSpeed="0"/>
    <vehicle id="q_N0_2" type="car" route="N_S" depart="0" departLane="0" departPos="424.6" departSpeed="0"/>
    <vehicle id="q_N0_3" type="car" route="N_S" depart="0" departLane="0" departPos="417.6" departSpeed="0"/>
    <vehicle id="q_N0_4" type="car" route="N_S" depart="0" departLane="0" departPos="410.6" departSpeed="0"/>
    <vehicle id="q_N0_5" type="car" route="N_S" depart="0" departLane="0" departPos="403.6" departSpeed="0"/>
    <vehicle id="q_N0_6" type="car" route="N_S" depart="0" departLane="0" departPos="396.6" departSpeed="0"/>
    <vehicle id="q_N0_7" type="car" route="N_S" depart="0" departLane="0" departPos="389.6" departSpeed="0"/>
    <vehicle id="q_N1_0" type="car" route="N_S" depart="0" departLane="1" departPos="438.6" departSpeed="0"/>
    <vehicle id="q_N1_1" type="car" route="N_S" depart="0" departLane="1" departPos="431.6" departSpeed="0"/>
    <vehicle id="q_N1_2" type="car" route="N_S" depart="0" departLane="1" departPos="424.6" departSpeed="0"/>
    <vehicle id="q_N1_3" type="car" route="N_S" depart="0" departLane="1" departPos="417.6" departSpeed="0"/>
    <vehicle id="q_N1_4" type="car" route="N_S" depart="0" departLane="1" departPos="410.6" departSpeed="0"/>
    <vehicle id="q_N1_5" type="car" route="N_S" depart="0" departLane="1" departPos="403.6" departSpeed="0"/>
    <vehicle id="q_N1_6" type="car" route="N_S" depart="0" departLane="1" departPos="396.6" departSpeed="0"/>
    <vehicle id="q_N1_7" type="car" route="N_S" depart="0" departLane="1" departPos="389.6" departSpeed="0"/>
    <vehicle id="q_S0_0" type="car" route="S_N" depart="0" departLane="0" departPos="438.6" departSpeed="0"/>
    <vehicle id="q_S0_1" type="car" route="S_N" depart="0" departLane="0" departPos="431.6" departSpeed="0"/>
    <vehicle id="q_S0_2" type="car" route="S_N" depart="0" departLane="0" departPos="424.6" departSpeed="0"/>
    <vehicle id="q_S0_3" type="car" route="S_N" depart="0" departLane="0" departPos="417.6" departSpeed="0"/>
    <vehicle id="q_S0_4" type="car" route="S_N" depart="0" departLane="0" departPos="410.6" departSpeed="0"/>
    <vehicle id="q_S0_5" type="car" route="S_N" depart="0" departLane="0" departPos="403.6" departSpeed="0"/>
    <vehicle id="q_S0_6" type="car" route="S_N" depart="0" departLane="0" departPos="396.6" departSpeed="0"/>
    <vehicle id="q_S0_7" type="car" route="S_N" depart="0" departLane="0" departPos="389.6" departSpeed="0"/>
    <vehicle id="q_S1_0" type="car" route="S_N" depart="0" departLane="1" departPos="438.6" departSpeed="0"/>
    <vehicle id="q_S1_1" type="car" route="S_N" depart="0" departLane="1" departPos="431.6" departSpeed="0"/>
    <vehicle id="q_S1_2" type="car" route="S_N" depart="0" departLane="1" departPos="424.6" departSpeed="0"/>
    <vehicle id="q_S1_3" type="car" route="S_N" depart="0" departLane="1" departPos="417.6" departSpeed="0"/>
    <vehicle id="q_S1_4" type="car" route="S_N" depart="0" departLane="1" departPos="410.6" departSpeed="0"/>
    <vehicle id="q_S1_5" type="car" route="S_N" depart="0" departLane="1" departPos="403.6" departSpeed="0"/>
    <vehicle id="q_S1_6" type="car" route="S_N" depart="0" departLane="1" departPos="396.6" departSpeed="0"/>
    <vehicle id="q_S1_7" type="car" route="S_N" depart="0" departLane="1" departPos="389.6" departSpeed="0"/>
    <vehicle id="q_E0_0" type="car" route="E_W" depart="0" departLane="0" departPos="468.6" departSpeed="0"/>
    <vehicle id="q_E0_1" type="car" route="E_W" depart="0" departLane="0" departPos="461.6" departSpeed="0"/>
    <vehicle id="q_E0_2" type="car" route="E_W" depart="0" departLane="0" departPos="454.6" departSpeed="0"/>
    <vehicle id="q_E0_3" type="car" route="E_W" depart="0" departLane="0" departPos="447.6" departSpeed="0"/>
    <vehicle id="q_E1_0" type="car" route="E_W" depart="0" departLane="1" departPos="468.6" departSpeed="0"/>
    <vehicle id="q_E1_1" type="car" route="E_W" depart="0" departLane="1" departPos="461.6" departSpeed="0"/>
    <vehicle id="q_E1_2" type="car" route="E_W" depart="0" departLane="1" departPos="454.6" departSpeed="0"/>
    <vehicle id="q_E1_3" type="car" route="E_W" depart="0" departLane="1" departPos="447.6" departSpeed="0"/>
    <flow id="f_E_W" type="car" route="E_W" begin="0" end="3600" probability="0.200" departLane="best" departSpeed="max"/>
    <flow id="f_E_S" type="car" route="E_S" begin="0" end="3600" probability="0.020" departLane="best" departSpeed="max"/>
    <flow id="f_E_N" type="car" route="E_N" begin="0" end="3600" probability="0.045" departLane="best" departSpeed="max"/>
    <flow id="f_S_N" type="car" route="S_N" begin="0" end="3600" probability="0.110" departLane="best" departSpeed="max"/>
    <flow id="f_S_W" type="car" route="S_W" begin="0" end="3600" probability="0.020" departLane="best" departSpeed="max"/>
    <flow id="f_S_E" type="car" route="S_E" begin="0" end="3600" probability="0.030" departLane="best" departSpeed="max"/>
    <flow id="f_N_S" type="car" route="N_S" begin="0" end="3600" probability="0.080" departLane="best" departSpeed="max"/>
    <flow id="f_N_E" type="car" route="N_E" begin="0" end="3600" probability="0.015" departLane="best" departSpeed="max"/>
    <flow id="f_N_W" type="car" route="N_W" begin="0" end="3600" probability="0.030" departLane="best" departSpeed="max"/>
    <flow id="t_E_W" type="truck" route="E_W" begin="0" end="3600" probability="0.010" departLane="random" departSpeed="max"/>
    <flow id="f_W_E" type="car" route="W_E" begin="1" end="3600" probability="0.150" departLane="best" departSpeed="max"/>
    <flow id="f_W_N" type="car" route="W_N" begin="1" end="3600" probability="0.020" departLane="best" departSpeed="max"/>
    <flow id="f_W_S" type="car" route="W_S" begin="1" end="3600" probability="0.045" departLane="best" departSpeed="max"/>
    <flow id="t_W_E" type="truck" route="W_E" begin="1" end="3600" probability="0.010" departLane="random" departSpeed="max"/>
</routes>
