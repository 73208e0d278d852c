<!-- One automated vehicle's stack in its namespace /<av> (docs/architecture.md §4.1): V2X,
     plant, DMM, tactical decision, planner, controller, and its URDF as
     /<av>/robot_description (RViz draws it at <av>/base_link). The run-level nodes
     come from launch/sim.launch, whose sumo_bridge must drive this AV (av_ids).
     Processes (docs/running.md): with nodelets:=true (the default) the AV is one
     process, /<av>/stack (av_stack: a nodelet manager that loads the nodes below
     itself; required: a node that fails at start or is unloaded ends that process,
     and roslaunch ends the run; kpi.json names /<av>/<node>); nodelets:=false
     runs each node as its own process, as `rosrun coopdrive <node>` does (for
     debugging one node). Either way the nodes' names, parameters
     (/<av>/<node>/..., set below whichever way they run) and topics are the same.
     roslaunch coopdrive av.launch scenario:=/abs/path/to/maps/fleet_three av:=av2 -->
<launch>
  <arg name="av" doc="the automated vehicle of the scenario this stack drives (its id in scenario.yaml)"/>
  <arg name="scenario" doc="scenario folder, absolute path"/>
  <arg name="config_dir" default="$(find coopdrive)/config"/>
  <arg name="urdf" default="$(find coopdrive)/urdf/vehicle.urdf" doc="the vehicle: one source of its geometry"/>
  <arg name="v2x_port_offset" default="0" doc="added to every UDP port of config/v2x.yaml (see sim.launch)"/>
  <arg name="output_dir" default="$(env HOME)/.ros/coopdrive_out" doc="the run's folder (v2x_interface writes v2x_&lt;av&gt;.json there)"/>
  <arg name="security" default="" doc="override config/v2x.yaml's security/enabled (see sim.launch)"/>
  <arg name="pki_dir" default="$(arg output_dir)/pki" doc="the run's PKI (see sim.launch)"/>
  <arg name="pcap" default="false" doc="true: v2x_interface records the GeoNetworking frames it receives in output_dir/v2x_&lt;av&gt;.pcap (Wireshark reads it)"/>
  <arg name="channel" default="true" doc="false: the run has no v2x_channel (sim.launch channel:=false): v2x_interface publishes its inbox on /clock, not in the channel's step"/>
  <arg name="nodelets" default="true" doc="true: the AV is one process, /&lt;av&gt;/stack (its nodes nodelets in it); false: each node its own process"/>
  <!-- Faults (docs/faults.md; off by default) -->
  <arg name="planner_fail_every" default="0" doc="fault: every k-th OCP solve fails (0 = never)"/>
  <arg name="planner_overrun_every" default="0" doc="fault: every k-th OCP solve overruns its budget (0 = never)"/>
  <arg name="state_delay" default="0.0" doc="fault: [s] the planning stack (dmm, tactical, planner) sees the vehicle state this old"/>
  <arg name="state_drop_at" default="-1.0" doc="fault: [s] from then the planning stack gets no vehicle state ... (&lt; 0 = never)"/>
  <arg name="state_drop_for" default="0.0" doc="fault: [s] ... for this long"/>
  <arg name="objects_delay" default="0.0" doc="fault: [s] the planning stack sees the objects this old"/>
  <arg name="objects_drop_at" default="-1.0" doc="fault: [s] from then the planning stack gets no objects ... (&lt; 0 = never)"/>
  <arg name="objects_drop_for" default="0.0" doc="fault: [s] ... for this long"/>
  <arg name="state_fault" value="$(eval 'true' if float(arg('state_delay')) > 0 or float(arg('state_drop_at')) >= 0 else 'false')"/>
  <arg name="objects_fault" value="$(eval 'true' if float(arg('objects_delay')) > 0 or float(arg('objects_drop_at')) >= 0 else 'false')"/>
  <!-- roslaunch's eval gives arg() typed: 'true' is True. (Comparing with the string 'true' was always
       false: the faults ran beside a stack that never read them.) -->
  <arg name="state_in" value="$(eval 'vehicle_state_faulty' if arg('state_fault') else 'vehicle_state')"/>
  <arg name="objects_in" value="$(eval 'objects_faulty' if arg('objects_fault') else 'objects')"/>

  <group ns="$(arg av)">
    <param name="robot_description" textfile="$(arg urdf)"/>

    <!-- Each node's parameters, /<av>/<node>/..., whichever way the nodes run. -->
    <group ns="v2x_interface">
      <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="v2x_port_offset" value="$(arg v2x_port_offset)" type="int"/>
      <param name="output_dir" value="$(arg output_dir)"/>
      <param name="stepped" value="$(arg channel)" type="bool"/>
      <param name="pcap" value="$(arg pcap)" type="bool"/>
      <param name="pki_dir" value="$(arg pki_dir)"/>
      <param if="$(eval arg('security') != '')" name="security/enabled" value="$(arg security)" type="bool"/>
    </group>
    <group ns="vehicle_sim">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="plant_config" value="$(arg config_dir)/plant.yaml"/>
      <param name="base_frame" value="$(arg av)/base_link"/>
    </group>
    <group ns="dmm">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="dmm_config" value="$(arg config_dir)/dmm.yaml"/>
      <param name="tactical_config" value="$(arg config_dir)/tactical.yaml"/>
    </group>
    <group ns="tactical_decision">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="tactical_config" value="$(arg config_dir)/tactical.yaml"/>
      <param name="platoon_config" value="$(arg config_dir)/platoon.yaml"/>
    </group>
    <group ns="trajectory_planner">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="planner_config" value="$(arg config_dir)/planner.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/lockstep.yaml"/>
      <param name="fault/fail_every" value="$(arg planner_fail_every)" type="int"/>
      <param name="fault/overrun_every" value="$(arg planner_overrun_every)" type="int"/>
    </group>
    <group ns="vehicle_controller">
      <param name="controller_config" value="$(arg config_dir)/controller.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
    </group>
    <!-- Faults on the planning stack's inputs (input_fault: delay / drop in simulation time). -->
    <group if="$(arg state_fault)" ns="state_fault">
      <param name="kind" value="vehicle_state"/>
      <param name="input" value="vehicle_state"/>
      <param name="output" value="vehicle_state_faulty"/>
      <param name="delay" value="$(arg state_delay)" type="double"/>
      <param name="drop_at" value="$(arg state_drop_at)" type="double"/>
      <param name="drop_for" value="$(arg state_drop_for)" type="double"/>
    </group>
    <group if="$(arg objects_fault)" ns="objects_fault">
      <param name="kind" value="objects"/>
      <param name="input" value="objects"/>
      <param name="output" value="objects_faulty"/>
      <param name="delay" value="$(arg objects_delay)" type="double"/>
      <param name="drop_at" value="$(arg objects_drop_at)" type="double"/>
      <param name="drop_for" value="$(arg objects_drop_for)" type="double"/>
    </group>

    <!-- nodelets:=true: the AV is one process; the nodes load in this order, with these remaps. -->
    <node if="$(arg nodelets)" pkg="coopdrive" type="av_stack" name="stack" required="true" output="screen">
      <param name="nodelets" value="$(eval 'v2x_interface vehicle_sim dmm tactical_decision trajectory_planner vehicle_controller' + (' state_fault=coopdrive/input_fault' if arg('state_fault') else '') + (' objects_fault=coopdrive/input_fault' if arg('objects_fault') else ''))"/>
      <rosparam param="remap" subst_value="true">
        dmm: {vehicle_state: $(arg state_in), objects: $(arg objects_in)}
        tactical_decision: {vehicle_state: $(arg state_in), objects: $(arg objects_in)}
        trajectory_planner: {vehicle_state: $(arg state_in)}
      </rosparam>
    </node>

    <!-- nodelets:=false: each node its own process (the same code: src/nodes/node_main.cpp). -->
    <group unless="$(arg nodelets)">
      <node pkg="coopdrive" type="v2x_interface" name="v2x_interface" required="true" output="screen"/>
      <node pkg="coopdrive" type="vehicle_sim" name="vehicle_sim" required="true" output="screen"/>
      <node pkg="coopdrive" type="dmm" name="dmm" required="true" output="screen">
        <remap from="vehicle_state" to="$(arg state_in)"/>
        <remap from="objects" to="$(arg objects_in)"/>
      </node>
      <node pkg="coopdrive" type="tactical_decision" name="tactical_decision" required="true" output="screen">
        <remap from="vehicle_state" to="$(arg state_in)"/>
        <remap from="objects" to="$(arg objects_in)"/>
      </node>
      <node pkg="coopdrive" type="trajectory_planner" name="trajectory_planner" required="true" output="screen">
        <remap from="vehicle_state" to="$(arg state_in)"/>
      </node>
      <node pkg="coopdrive" type="vehicle_controller" name="vehicle_controller" required="true" output="screen"/>
      <node if="$(arg state_fault)" pkg="coopdrive" type="input_fault" name="state_fault" required="true" output="screen"/>
      <node if="$(arg objects_fault)" pkg="coopdrive" type="input_fault" name="objects_fault" required="true" output="screen"/>
    </group>
  </group>
</launch>
