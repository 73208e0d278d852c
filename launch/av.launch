<!-- One automated vehicle's stack in its namespace /<av> (DESIGN section 2): V2X,
     plant, DMM, tactical decision, planner, controller, and its URDF as
     /<av>/robot_description (RViz draws it at <av>/base_link). The run-level nodes
     come from launch/sim.launch, whose sumo_bridge must drive this AV (av_ids).
     roslaunch coopdrive av.launch scenario:=/abs/path/to/maps/fleet_three av:=av2 -->
<launch>
  <arg name="av" doc="the automated vehicle of the scenario this stack drives (its id in scenario.yaml)"/>
  <arg name="scenario" doc="scenario folder, absolute path"/>
  <arg name="config_dir" default="$(find coopdrive)/config"/>
  <arg name="urdf" default="$(find coopdrive)/urdf/vehicle.urdf" doc="the vehicle: one source of its geometry"/>
  <arg name="v2x_port_offset" default="0" doc="added to every UDP port of config/v2x.yaml (see sim.launch)"/>

  <group ns="$(arg av)">
    <param name="robot_description" textfile="$(arg urdf)"/>
    <node pkg="coopdrive" type="v2x_interface" name="v2x_interface" required="true" output="screen">
      <rosparam command="load" file="$(arg config_dir)/v2x.yaml"/>
      <param name="av_id" value="$(arg av)"/>
      <param name="scenario" value="$(arg scenario)"/>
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
      <param name="platoon_config" value="$(arg config_dir)/platoon.yaml"/>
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
</launch>
