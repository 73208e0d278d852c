<?xml version="1.0"?>
<!-- The automated vehicle: the one source of its geometry (wheelbase, l_f, l_r, track,
     body dimensions) and its steering limit for planner, controller, plant and bridge. base_link is at the
     centre of gravity; x forward, y left (REP-103). The <visual> elements are for RViz
     only (RobotModel of <av>/robot_description): nothing reads their numbers. -->
<robot name="coopdrive_vehicle">
  <material name="body"><color rgba="0.85 0.1 0.1 0.9"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <link name="base_link">
    <visual>
      <!-- the collision box below, drawn -->
      <origin xyz="-0.1 0 0.75" rpy="0 0 0"/>
      <geometry><box size="4.6 1.8 1.5"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <!-- body box: 4.6 x 1.8 x 1.5 m, its centre 0.1 m behind the centre of gravity -->
      <origin xyz="-0.1 0 0.75" rpy="0 0 0"/>
      <geometry><box size="4.6 1.8 1.5"/></geometry>
    </collision>
  </link>
  <link name="front_axle"/>
  <link name="rear_axle"/>
  <!-- front wheels, drawn only: radius 0.32 m, width 0.22 m, centre 0.32 m above the ground (base_link z = 0) -->
  <link name="front_left_wheel">
    <visual>
      <origin xyz="0 0 0.32" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.32" length="0.22"/></geometry>
      <material name="tyre"/>
    </visual>
  </link>
  <link name="front_right_wheel">
    <visual>
      <origin xyz="0 0 0.32" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.32" length="0.22"/></geometry>
      <material name="tyre"/>
    </visual>
  </link>
  <joint name="base_to_front_axle" type="fixed">
    <parent link="base_link"/><child link="front_axle"/>
    <origin xyz="1.2 0 0" rpy="0 0 0"/>   <!-- l_f -->
  </joint>
  <joint name="base_to_rear_axle" type="fixed">
    <parent link="base_link"/><child link="rear_axle"/>
    <origin xyz="-1.5 0 0" rpy="0 0 0"/>  <!-- -l_r -->
  </joint>
  <!-- The steered front wheels: the road wheel angle delta of the single-track model
       about z. Their <limit> is the car's steering: lower = -upper = max_steering [rad]
       (the plant's actuator saturation, the controller's clamp, the planner's |delta|
       bound, eq. 6), velocity = the actuator's rate [rad/s] (the planner's comfort bound
       ocp.max_steering_rate may not exceed it). effort: unused. vehicle_sim publishes
       them on /tf with the plant's delta (both wheels the same angle: no Ackermann). -->
  <joint name="front_left_steering" type="revolute">
    <parent link="front_axle"/><child link="front_left_wheel"/>
    <origin xyz="0 0.8 0" rpy="0 0 0"/>   <!-- track / 2 -->
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="0.5" effort="0"/>
  </joint>
  <joint name="front_right_steering" type="revolute">
    <parent link="front_axle"/><child link="front_right_wheel"/>
    <origin xyz="0 -0.8 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="0.5" effort="0"/>
  </joint>
</robot>
