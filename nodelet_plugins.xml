<!-- The per-AV nodes as nodelets (src/nodes/nodelet_of.hpp): launch/av.launch loads them into
     one nodelet manager per AV, /<av>/stack. The same classes run alone as executables. -->
<library path="lib/libcoopdrive_nodelets">
  <class name="coopdrive/vehicle_sim" type="coopdrive::nodelets::vehicle_sim" base_class_type="nodelet::Nodelet">
    <description>The ego vehicle's plant (sim::VehiclePlant) in lockstep.</description>
  </class>
  <class name="coopdrive/trajectory_planner" type="coopdrive::nodelets::trajectory_planner" base_class_type="nodelet::Nodelet">
    <description>The moving-horizon OCP trajectory planner.</description>
  </class>
  <class name="coopdrive/vehicle_controller" type="coopdrive::nodelets::vehicle_controller" base_class_type="nodelet::Nodelet">
    <description>The trajectory tracker: actuator commands.</description>
  </class>
  <class name="coopdrive/tactical_decision" type="coopdrive::nodelets::tactical_decision" base_class_type="nodelet::Nodelet">
    <description>Speed candidates, lane change, platoon logic: OCP requests.</description>
  </class>
  <class name="coopdrive/dmm" type="coopdrive::nodelets::dmm" base_class_type="nodelet::Nodelet">
    <description>The HMETC Decision Making Module: manoeuvres.</description>
  </class>
  <class name="coopdrive/v2x_interface" type="coopdrive::nodelets::v2x_interface" base_class_type="nodelet::Nodelet">
    <description>The AV's V2X radio interface (UDP).</description>
  </class>
  <class name="coopdrive/input_fault" type="coopdrive::nodelets::input_fault" base_class_type="nodelet::Nodelet">
    <description>Fault stage: delays / drops the planning stack's inputs (docs/faults.md).</description>
  </class>
</library>
