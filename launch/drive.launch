<!-- coopdrive in closed loop against SUMO (DESIGN section 2).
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
  <arg name="v2x_port_offset" default="0" doc="added to every UDP port of config/v2x.yaml's av_ports: two runs at once on one machine need different offsets"/>
  <arg name="seed" default="-1" doc="SUMO's random seed; -1 = scenario.yaml's"/>
  <arg name="lockstep_timeout" default="" doc="override config/sumo_bridge.yaml's lockstep_timeout [s]"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="coopdrive" type="sumo_bridge" name="sumo_bridge" required="true" output="screen">
    <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
    <rosparam command="load" file="$(arg config_dir)/sumo_bridge.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="gui" value="$(arg gui)"/>
    <param name="seed" value="$(arg seed)" type="int"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param if="$(eval arg('lockstep_timeout') != '')" name="lockstep_timeout" value="$(arg lockstep_timeout)" type="double"/>
  </node>

  <node if="$(arg rsu)" pkg="coopdrive" type="rsu_emulator" name="rsu_emulator" required="true" output="screen">
    <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="enabled" value="$(arg advice)"/>
    <param name="v2x_port_offset" value="$(arg v2x_port_offset)" type="int"/>
  </node>

  <group ns="$(arg av)">
    <node pkg="coopdrive" type="v2x_interface" name="v2x_interface" required="true" output="screen">
      <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="v2x_port_offset" value="$(arg v2x_port_offset)" type="int"/>
    </node>
    <node pkg="coopdrive" type="vehicle_sim" name="vehicle_sim" required="true" output="screen">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="plant_config" value="$(arg config_dir)/plant.yaml"/>
      <param name="base_frame" value="$(arg av)/base_link"/>
    </node>
    <node pkg="coopdrive" type="dmm" name="dmm" required="true" output="screen">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="dmm_config" value="$(arg config_dir)/dmm.yaml"/>
      <param name="tactical_config" value="$(arg config_dir)/tactical.yaml"/>
    </node>
    <node pkg="coopdrive" type="tactical_decision" name="tactical_decision" required="true" output="screen">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="tactical_config" value="$(arg config_dir)/tactical.yaml"/>
    </node>
    <node pkg="coopdrive" type="trajectory_planner" name="trajectory_planner" required="true" output="screen">
      <rosparam command="load" file="$(arg config_dir)/route.yaml"/>
      <param name="vehicle_urdf" value="$(arg urdf)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="planner_config" value="$(arg config_dir)/planner.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/lockstep.yaml"/>
    </node>
    <node pkg="coopdrive" type="vehicle_controller" name="vehicle_controller" required="true" output="screen">
      <param name="controller_config" value="$(arg config_dir)/controller.yaml"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find coopdrive)/rviz/drive.rviz"/>
</launch>
