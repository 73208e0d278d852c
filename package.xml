<?xml version="1.0"?>
<package format="2">
  <name>coopdrive</name>
  <version>0.1.0</version>
  <description>
    Open cooperative-driving stack implementing the cooperative manoeuvre and
    trajectory planning of MAVEN deliverable D3.3: an optimal-control
    trajectory planner (single-track model, RK4 multiple shooting, Ipopt),
    tactical decision, decision making module, vehicle control and platoon
    logic, driven in SUMO.
  </description>
  <maintainer email="engineering@coopdrive.org">coopdrive developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>rosbag</depend>
  <depend>diagnostic_msgs</depend>
  <!-- one process per AV: its nodes are nodelets (nodelet_plugins.xml) -->
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <build_depend>eigen</build_depend>
  <!-- system libraries the cores link: build and run time -->
  <depend>yaml-cpp</depend>
  <depend>coinor-libipopt-dev</depend>
  <depend>urdfdom</depend>
  <depend>pugixml-dev</depend>
  <depend>libsundials-dev</depend>
  <depend>zlib</depend>
  <depend>libpcap</depend>
  <depend>proj</depend>
  <!-- SUMO and its C++ client (libtracicpp) -->
  <depend>sumo</depend>
  <exec_depend>sumo-tools</exec_depend>
  <!-- launch, tools and plots -->
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tshark</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
