<!-- coopdrive in closed loop against SUMO (docs/architecture.md §2), one AV: sim.launch (SUMO, RSU,
     radio channel, RViz) + av.launch for `av`. The bridge drives only that AV even if the
     scenario lists more (coopdrive_tools.launch writes the launch that drives all of them).
     roslaunch coopdrive drive.launch scenario:=/abs/path/to/maps/curvy_road [gui:=true] [av:=av1]
                                      [output_dir:=/abs/path/out/curvy_road] -->
<launch>
  <arg name="scenario" doc="scenario folder, absolute path (nodes do not run in your working directory)"/>
  <arg name="gui" default="false" doc="sumo-gui instead of headless sumo"/>
  <arg name="av" default="av1" doc="the automated vehicle of the scenario this stack drives"/>
  <arg name="output_dir" default="$(env HOME)/.ros/coopdrive_out" doc="kpi.json, fcd.xml, tls_states.xml go here"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/drive.rviz"/>
  <arg name="config_dir" default="$(find coopdrive)/config"/>
  <arg name="urdf" default="$(find coopdrive)/urdf/vehicle.urdf" doc="the vehicle: one source of its geometry"/>
  <arg name="advice" default="true" doc="false: the RSU sends nothing (runs without AGLOSA / LAM)"/>
  <arg name="rsu" default="true" doc="false: no RSU emulator at all (replay_glosa.launch feeds recorded V2X instead)"/>
  <arg name="v2x_port_offset" default="0" doc="added to every UDP port of config/v2x.yaml: two runs at once on one machine need different offsets"/>
  <arg name="seed" default="-1" doc="SUMO's random seed; -1 = scenario.yaml's"/>
  <arg name="lockstep_timeout" default="" doc="override config/sumo_bridge.yaml's lockstep_timeout [s]"/>
  <arg name="nodelets" default="true" doc="true: the AV is one process (its nodes nodelets of /&lt;av&gt;/stack); false: each node its own process"/>
  <!-- new with sim.launch (see there) -->
  <arg name="realtime" default="$(eval arg('gui') or arg('rviz'))" doc="pace the lockstep to the wall clock"/>
  <arg name="rviz_config" default="$(find coopdrive)/rviz/drive.rviz"/>
  <arg name="channel" default="true" doc="false: no v2x_channel node"/>
  <arg name="pcap" default="false" doc="true: the AV records the GeoNetworking frames it receives in output_dir/v2x_&lt;av&gt;.pcap"/>
  <arg name="security" default="" doc="override config/v2x.yaml's security/enabled"/>
  <arg name="v2x_loss" default=""/>
  <arg name="v2x_latency" default=""/>
  <arg name="v2x_jitter" default=""/>

  <include file="$(find coopdrive)/launch/sim.launch" pass_all_args="true">
    <arg name="av_ids" value="$(arg av)"/>
  </include>
  <include file="$(find coopdrive)/launch/av.launch" pass_all_args="true"/>
</launch>
