<!-- The run-level nodes of coopdrive, once per run (docs/architecture.md §4.1): SUMO (sumo_bridge),
     the road-side unit (rsu_emulator), the radio between the AVs (v2x_channel), RViz.
     Each AV's stack comes from launch/av.launch. drive.launch = this + one av.launch;
     coopdrive_tools.launch writes a launch with this once and one av.launch per AV.
     roslaunch coopdrive sim.launch scenario:=/abs/path/to/maps/fleet_three [av_ids:=av1,av2] ... -->
<launch>
  <arg name="scenario" doc="scenario folder, absolute path (nodes do not run in your working directory)"/>
  <arg name="av_ids" default="" doc="comma-separated AVs of the scenario this run drives (each needs its av.launch); empty = all"/>
  <arg name="gui" default="false" doc="sumo-gui instead of headless sumo: it follows the first AV, each AV in its own colour"/>
  <arg name="rviz" default="false" doc="start RViz with rviz_config"/>
  <arg name="rviz_config" default="$(find coopdrive)/rviz/drive.rviz" doc="the .rviz file (make_launch.py writes one per run with every AV)"/>
  <arg name="realtime" default="$(eval arg('gui') or arg('rviz'))" doc="pace the lockstep to the wall clock (default: with gui or rviz)"/>
  <arg name="output_dir" default="$(env HOME)/.ros/coopdrive_out" doc="kpi.json, fcd.xml, tls_states.xml go here"/>
  <arg name="config_dir" default="$(find coopdrive)/config"/>
  <arg name="urdf" default="$(find coopdrive)/urdf/vehicle.urdf" doc="the vehicle: one source of its geometry"/>
  <arg name="advice" default="true" doc="false: the RSU sends nothing (runs without AGLOSA / LAM)"/>
  <arg name="rsu" default="true" doc="false: no RSU emulator at all (replay_glosa.launch feeds recorded V2X instead)"/>
  <arg name="channel" default="true" doc="false: no v2x_channel node (the radio between AVs)"/>
  <arg name="v2x_port_offset" default="0" doc="added to every UDP port of config/v2x.yaml: two runs at once on one machine need different offsets"/>
  <arg name="v2x_loss" default="" doc="override config/v2x.yaml's channel/loss"/>
  <arg name="v2x_latency" default="" doc="override config/v2x.yaml's channel/latency"/>
  <arg name="v2x_jitter" default="" doc="override config/v2x.yaml's channel/jitter"/>
  <arg name="v2x_duplicate" default="" doc="fault: override config/v2x.yaml's channel/duplicate (probability)"/>
  <arg name="v2x_reorder" default="" doc="fault: override channel/reorder (probability)"/>
  <arg name="v2x_corrupt" default="" doc="fault: override channel/corrupt (probability of one flipped bit)"/>
  <arg name="v2x_spoof" default="" doc="fault: override channel/spoof (none, green_while_red, red_over, lam_blocked, future_stamp; signed: unknown_certificate, av_ticket_spatem, av_ticket_lam, replay, rsu_key_green_while_red)"/>
  <arg name="security" default="" doc="override config/v2x.yaml's security/enabled (true: signed frames, verified; false: nothing signed)"/>
  <arg name="pki_dir" default="$(arg output_dir)/pki" doc="the run's PKI (root CA, AA, a ticket per RSU and AV; docs/security.md): made there by the first node that needs it"/>
  <arg name="kill_node" default="" doc="fault: the node (e.g. av1/trajectory_planner) scripts/fault_killer.py kills at kill_at"/>
  <arg name="kill_at" default="30.0" doc="fault: [s] simulation time of kill_node's kill"/>
  <arg name="seed" default="-1" doc="SUMO's random seed (and the channel's); -1 = scenario.yaml's"/>
  <arg name="lockstep_timeout" default="" doc="override config/sumo_bridge.yaml's lockstep_timeout [s]"/>
  <arg name="map_cache_dir" default="$(arg output_dir)/map_cache" doc="the nodes' HD map cache (map::HdMap::load); empty = none"/>

  <param name="/use_sim_time" value="true"/>
  <param name="/coopdrive/map_cache_dir" value="$(arg map_cache_dir)" type="str"/>

  <node pkg="coopdrive" type="sumo_bridge" name="sumo_bridge" required="true" output="screen">
    <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
    <param name="vehicle_urdf" value="$(arg urdf)"/>
    <rosparam command="load" file="$(arg config_dir)/sumo_bridge.yaml"/>
    <param name="config_dir" value="$(arg config_dir)"/>  <!-- its rosparam files checked against their readers -->
    <param name="scenario" value="$(arg scenario)"/>
    <param name="av_ids" value="$(arg av_ids)" type="str"/>
    <param name="gui" value="$(arg gui)"/>
    <param name="realtime" value="$(arg realtime)" type="bool"/>
    <param name="seed" value="$(arg seed)" type="int"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <!-- TraCI's TCP port = the number of the run's reserved V2X block (v2x/port_base + v2x_port_offset) -->
    <rosparam command="load" file="$(arg config_dir)/v2x.yaml" ns="v2x"/>
    <param name="v2x_port_offset" value="$(arg v2x_port_offset)" type="int"/>
    <param if="$(eval arg('lockstep_timeout') != '')" name="lockstep_timeout" value="$(arg lockstep_timeout)" type="double"/>
  </node>

  <node if="$(arg rsu)" pkg="coopdrive" type="rsu_emulator" name="rsu_emulator" required="true" output="screen">
    <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="enabled" value="$(arg advice)"/>
    <param name="v2x_port_offset" value="$(arg v2x_port_offset)" type="int"/>
    <param name="pki_dir" value="$(arg pki_dir)"/>
    <param if="$(eval arg('security') != '')" name="security/enabled" value="$(arg security)" type="bool"/>
  </node>

  <node if="$(arg channel)" pkg="coopdrive" type="v2x_channel" name="v2x_channel" required="true" output="screen">
    <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="v2x_port_offset" value="$(arg v2x_port_offset)" type="int"/>
    <param name="seed" value="$(arg seed)" type="int"/>
    <param name="av_ids" value="$(arg av_ids)"/>
    <param name="rsu" value="$(arg rsu)" type="bool"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param if="$(eval arg('v2x_loss') != '')" name="channel/loss" value="$(arg v2x_loss)" type="double"/>
    <param if="$(eval arg('v2x_latency') != '')" name="channel/latency" value="$(arg v2x_latency)" type="double"/>
    <param if="$(eval arg('v2x_jitter') != '')" name="channel/jitter" value="$(arg v2x_jitter)" type="double"/>
    <param if="$(eval arg('v2x_duplicate') != '')" name="channel/duplicate" value="$(arg v2x_duplicate)" type="double"/>
    <param if="$(eval arg('v2x_reorder') != '')" name="channel/reorder" value="$(arg v2x_reorder)" type="double"/>
    <param if="$(eval arg('v2x_corrupt') != '')" name="channel/corrupt" value="$(arg v2x_corrupt)" type="double"/>
    <param if="$(eval arg('v2x_spoof') != '')" name="channel/spoof" value="$(arg v2x_spoof)" type="str"/>
    <param name="pki_dir" value="$(arg pki_dir)"/>
    <param if="$(eval arg('security') != '')" name="security/enabled" value="$(arg security)" type="bool"/>
  </node>

  <!-- Fault: a node killed mid-run (the run must end with ok: false and a reason, nothing left hanging). -->
  <node if="$(eval arg('kill_node') != '')" pkg="coopdrive" type="fault_killer.py" name="fault_killer" output="screen">
    <param name="node" value="$(arg kill_node)"/>
    <param name="at" value="$(arg kill_at)" type="double"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
