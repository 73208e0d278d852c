<!-- Records a GLOSA session (D3.3 3.2.2, the HMETC emulation approach): a drive with
     the RSU emulator, and a bag of the raw V2X datagrams as received, the ego state,
     the decoded advice, the OCP requests and the signals.
     roslaunch coopdrive record_glosa.launch bag:=/abs/path/session.bag
                                             [scenario:=/abs/path/maps/griesheim_track] -->
<launch>
  <arg name="bag" doc="the bag to write (absolute path)"/>
  <arg name="scenario" default="$(find coopdrive)/maps/griesheim_track" doc="scenario folder, absolute path"/>
  <arg name="av" default="av1"/>
  <arg name="output_dir" default="$(env HOME)/.ros/coopdrive_out/record_glosa" doc="the run's kpi.json, logs"/>
  <arg name="config_dir" default="$(find coopdrive)/config"/>
  <arg name="v2x_port_offset" default="0" doc="added to config/v2x.yaml's UDP ports (see drive.launch)"/>
  <arg name="pcap" default="false" doc="true: also a pcap of the GeoNetworking frames received (output_dir/v2x_&lt;av&gt;.pcap)"/>

  <include file="$(find coopdrive)/launch/drive.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="av" value="$(arg av)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="v2x_port_offset" value="$(arg v2x_port_offset)"/>
    <arg name="pcap" value="$(arg pcap)"/>
  </include>
  <node pkg="rosbag" type="record" name="record_glosa" output="screen"
        args="--bz2 -O $(arg bag) /$(arg av)/v2x/raw /$(arg av)/vehicle_state /$(arg av)/v2x/glosa /$(arg av)/ocp_request /sumo/signals"/>
</launch>
