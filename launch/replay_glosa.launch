<!-- Drives a recorded GLOSA session again (D3.3 3.2.2): no RSU runs; the bag's raw
     V2X datagrams go through v2x_interface's decoder at their recorded simulation
     times (v2x_replay follows /clock, not the wall clock as rosbag play would).
     roslaunch coopdrive replay_glosa.launch bag:=/abs/path/session.bag
                                             [scenario:=/abs/path/maps/griesheim_track] [output_dir:=...] -->
<launch>
  <arg name="bag" doc="a bag written by record_glosa.launch, or a pcap of GeoNetworking frames (*.pcap; absolute path)"/>
  <arg name="scenario" default="$(find coopdrive)/maps/griesheim_track" doc="scenario folder, absolute path"/>
  <arg name="av" default="av1"/>
  <arg name="topic" default="/$(arg av)/v2x/raw" doc="the datagram topic in the bag"/>
  <arg name="time_offset" default="0.0" doc="[s] added to the recorded reception times"/>
  <arg name="output_dir" default="$(env HOME)/.ros/coopdrive_out/replay_glosa" doc="the run's kpi.json, logs"/>
  <arg name="config_dir" default="$(find coopdrive)/config"/>
  <arg name="v2x_port_offset" default="0" doc="added to config/v2x.yaml's UDP ports (see drive.launch)"/>
  <arg name="gui" default="false"/>

  <include file="$(find coopdrive)/launch/drive.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="av" value="$(arg av)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="v2x_port_offset" value="$(arg v2x_port_offset)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="rsu" value="false"/>
    <!-- A recording is replayed as it was heard, not verified again: its frames were signed by the
         recording run's PKI at the recording's times (docs/security.md). -->
    <arg name="security" value="false"/>
  </include>
  <node pkg="coopdrive" type="v2x_replay" name="v2x_replay" ns="$(arg av)" required="true" output="screen">
    <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>  <!-- a pcap's capture times: its clock -->
    <param name="bag" value="$(arg bag)"/>
    <param name="topic" value="$(arg topic)"/>
    <param name="time_offset" value="$(arg time_offset)" type="double"/>
  </node>
</launch>
