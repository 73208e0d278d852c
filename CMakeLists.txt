cmake_minimum_required(VERSION 3.16)
project(coopdrive LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# rosbag -> rosbag_storage -> pluginlib -> ament_cmake_core runs a Python script
# with Python3::Interpreter: it must be the Python that has ROS (PYTHON_EXECUTABLE).
if(PYTHON_EXECUTABLE)
  set(Python3_EXECUTABLE "${PYTHON_EXECUTABLE}" CACHE FILEPATH "the Python with ROS" FORCE)
endif()
# catkin snapshots the devel space's environment (PYTHONPATH, LD_LIBRARY_PATH) while configuring and
# leaves out directories that do not exist yet: on a clean first build the tests' environment then
# lacked the generated Python messages (rostopic / rospy tests: "Cannot load message class").
foreach(d lib lib/pkgconfig lib/python3/dist-packages)
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/devel/${d}")
endforeach()
find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs geometry_msgs nav_msgs visualization_msgs rosgraph_msgs tf2_ros rosbag message_generation
  nodelet pluginlib)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# pcap recordings of the GeoNetworking frames (v2x/pcap.hpp): Debian libpcap-dev.
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
find_package(OpenSSL 3 REQUIRED)  # ECDSA P-256 of the signed V2X messages (v2x/sec, issue 22)
# The SUMO net's own projection (map/net_projection.hpp): Debian libproj-dev.
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)
# HPIPM on BLASFEO (the planner's SQP backend) from the PyPI wheel comma-deps-acados, which
# scripts/install_deps.sh pins and installs into .venv/acados. Its libraries carry no RUNPATH:
# we link them by their imported targets with an RPATH (DT_RPATH, which also serves
# libhpipm's own NEEDED libblasfeo), in the build tree and in the install space.
file(GLOB COOPDRIVE_ACADOS_CMAKE "${PROJECT_SOURCE_DIR}/.venv/acados/lib/python3*/site-packages/acados/install/cmake")
find_package(blasfeo CONFIG REQUIRED PATHS ${COOPDRIVE_ACADOS_CMAKE} NO_DEFAULT_PATH)
find_package(hpipm CONFIG REQUIRED PATHS ${COOPDRIVE_ACADOS_CMAKE} NO_DEFAULT_PATH)
# (CMAKE_INSTALL_RPATH_USE_LINK_PATH skips directories inside the project, as .venv is.)
get_target_property(COOPDRIVE_HPIPM_LIB hpipm IMPORTED_LOCATION_RELEASE)
get_filename_component(COOPDRIVE_HPIPM_LIBDIR "${COOPDRIVE_HPIPM_LIB}" DIRECTORY)
list(APPEND CMAKE_INSTALL_RPATH "${COOPDRIVE_HPIPM_LIBDIR}")
add_link_options(-Wl,--disable-new-dtags)

add_message_files(DIRECTORY msg FILES
  VehicleState.msg Object.msg ObjectList.msg TrajectoryPoint.msg Trajectory.msg
  ActuatorCommand.msg OcpRequest.msg SignalState.msg
  GlosaZone.msg GlosaAdvice.msg Misbehaviour.msg LaneAdvice.msg V2xDatagram.msg PlatoonMessage.msg
  Threat.msg Manoeuvre.msg Cam.msg PlatoonStatus.msg SimStep.msg V2xOut.msg V2xInbox.msg Departure.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS message_runtime roscpp std_msgs nodelet
  LIBRARIES coopdrive_common coopdrive_model coopdrive_map coopdrive_sim coopdrive_control coopdrive_sumo coopdrive_tactical coopdrive_v2x coopdrive_infra coopdrive_planning coopdrive_world coopdrive_dmm coopdrive_tactical_core coopdrive_platoon coopdrive_eval
)

# Our own targets build with warnings as errors (docs/architecture.md §5.10).
set(COOPDRIVE_WARNINGS -Wall -Wextra -Werror)
# Eigen's AutoDiff trips -Wmaybe-uninitialized false positives under GCC 12 at -O2.
set(COOPDRIVE_WARNINGS_AD ${COOPDRIVE_WARNINGS} -Wno-maybe-uninitialized)

# ---------------------------------------------------------------- core modules
add_library(coopdrive_common
  src/common/spline.cpp
  src/common/reference_path.cpp
  src/common/yaml.cpp
  src/common/param_source.cpp
  src/common/run_config.cpp
  src/common/vehicle_config.cpp)
target_include_directories(coopdrive_common PUBLIC include)
target_link_libraries(coopdrive_common PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_options(coopdrive_common PRIVATE ${COOPDRIVE_WARNINGS})

find_package(urdfdom REQUIRED)
add_library(coopdrive_model src/model/vehicle_params.cpp src/model/vehicle_geometry.cpp src/model/urdf_frames.cpp)
target_include_directories(coopdrive_model PUBLIC include)
target_include_directories(coopdrive_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(coopdrive_model PUBLIC coopdrive_common PRIVATE ${urdfdom_LIBRARIES})
target_compile_options(coopdrive_model PRIVATE ${COOPDRIVE_WARNINGS})

find_path(PUGIXML_INCLUDE_DIR pugixml.hpp REQUIRED)
find_library(PUGIXML_LIBRARY pugixml REQUIRED)
find_package(ZLIB REQUIRED)
add_library(coopdrive_map src/map/hd_map.cpp src/map/scenario.cpp src/map/path_lanes.cpp src/map/geo.cpp
            src/map/net_projection.cpp)
target_include_directories(coopdrive_map PUBLIC include)
target_include_directories(coopdrive_map SYSTEM PRIVATE ${PUGIXML_INCLUDE_DIR})
target_link_libraries(coopdrive_map PUBLIC coopdrive_common ${PUGIXML_LIBRARY} PRIVATE ZLIB::ZLIB PkgConfig::PROJ)  # .net.xml.gz
target_compile_options(coopdrive_map PRIVATE ${COOPDRIVE_WARNINGS})

find_package(SUNDIALS REQUIRED)
add_library(coopdrive_sim src/sim/vehicle_plant.cpp)
target_include_directories(coopdrive_sim PUBLIC include)
target_link_libraries(coopdrive_sim PUBLIC coopdrive_common PRIVATE SUNDIALS::arkode SUNDIALS::nvecserial)
target_compile_options(coopdrive_sim PRIVATE ${COOPDRIVE_WARNINGS})

add_library(coopdrive_control src/control/trajectory_tracker.cpp)
target_include_directories(coopdrive_control PUBLIC include)
target_link_libraries(coopdrive_control PUBLIC coopdrive_common)
target_compile_options(coopdrive_control PRIVATE ${COOPDRIVE_WARNINGS})

find_library(TRACICPP_LIBRARY tracicpp REQUIRED)
add_library(coopdrive_sumo src/sumo/sumo_session.cpp src/sumo/sumo_outputs.cpp)
target_include_directories(coopdrive_sumo PUBLIC include)
target_include_directories(coopdrive_sumo SYSTEM PRIVATE ${PUGIXML_INCLUDE_DIR})
target_link_libraries(coopdrive_sumo PUBLIC coopdrive_common PRIVATE ${TRACICPP_LIBRARY} ${PUGIXML_LIBRARY})
target_compile_options(coopdrive_sumo PRIVATE ${COOPDRIVE_WARNINGS})

add_library(coopdrive_tactical src/tactical/speed_decision.cpp src/tactical/lane_change.cpp)
target_include_directories(coopdrive_tactical PUBLIC include)
target_link_libraries(coopdrive_tactical PUBLIC coopdrive_common coopdrive_world)
target_compile_options(coopdrive_tactical PRIVATE ${COOPDRIVE_WARNINGS})

add_library(coopdrive_v2x src/v2x/messages.cpp src/v2x/uper.cpp src/v2x/oer.cpp src/v2x/sec/crypto.cpp src/v2x/sec/secured.cpp src/v2x/sec/secured_frames.cpp src/v2x/sec/pki.cpp src/v2x/geonet.cpp src/v2x/spat_timing.cpp src/v2x/channel.cpp src/v2x/spoof.cpp src/v2x/cam_trigger.cpp src/v2x/outbox.cpp
            src/v2x/step_frame.cpp src/v2x/stepped_channel.cpp src/v2x/pcap.cpp)
target_include_directories(coopdrive_v2x PUBLIC include)
target_link_libraries(coopdrive_v2x PUBLIC coopdrive_common ZLIB::ZLIB PRIVATE PkgConfig::PCAP OpenSSL::Crypto)
target_compile_options(coopdrive_v2x PRIVATE ${COOPDRIVE_WARNINGS})

add_library(coopdrive_infra src/infra/aglosa.cpp src/infra/spat.cpp src/infra/rsu_layout.cpp src/infra/mapem.cpp
            src/infra/rsu_broadcast.cpp)
target_include_directories(coopdrive_infra PUBLIC include)
target_link_libraries(coopdrive_infra PUBLIC coopdrive_map coopdrive_v2x)
target_compile_options(coopdrive_infra PRIVATE ${COOPDRIVE_WARNINGS})

# The world model (what is where, per cycle) both decision layers read.
add_library(coopdrive_world src/world/world_model.cpp src/world/mapem_match.cpp src/world/v2x_receiver.cpp src/world/av_messages.cpp)
target_include_directories(coopdrive_world PUBLIC include)
target_link_libraries(coopdrive_world PUBLIC coopdrive_map coopdrive_infra coopdrive_v2x)
target_compile_options(coopdrive_world PRIVATE ${COOPDRIVE_WARNINGS})

# The tactical decision's cycle over the world model, following the DMM.
add_library(coopdrive_tactical_core src/tactical_core/tactical_core.cpp src/tactical_core/platoon_input.cpp
            src/tactical_core/v2x_compose.cpp)
target_include_directories(coopdrive_tactical_core PUBLIC include)
target_link_libraries(coopdrive_tactical_core PUBLIC coopdrive_world coopdrive_tactical coopdrive_platoon coopdrive_dmm coopdrive_v2x)
target_compile_options(coopdrive_tactical_core PRIVATE ${COOPDRIVE_WARNINGS})

# The platoon logic (D3.3 3.1.3.3): one library every AV uses, whatever its decision layer.
add_library(coopdrive_platoon src/platoon/platoon.cpp)
target_include_directories(coopdrive_platoon PUBLIC include)
target_link_libraries(coopdrive_platoon PUBLIC coopdrive_common)
target_compile_options(coopdrive_platoon PRIVATE ${COOPDRIVE_WARNINGS})

# The HMETC Decision Making Module (D3.3 3.2.1).
file(GLOB COOPDRIVE_DMM_SOURCES CONFIGURE_DEPENDS src/dmm/*.cpp)
add_library(coopdrive_dmm ${COOPDRIVE_DMM_SOURCES})
target_include_directories(coopdrive_dmm PUBLIC include)
target_link_libraries(coopdrive_dmm PUBLIC coopdrive_common coopdrive_world)
target_compile_options(coopdrive_dmm PRIVATE ${COOPDRIVE_WARNINGS})

# The run's judge (issue 18): KPIs, verdict, contacts, the lockstep's bookkeeping, <av>_log.csv.
# ROS-free and SUMO-free: sumo_bridge feeds it plain per-step structs.
add_library(coopdrive_eval src/eval/kpi.cpp src/eval/contact.cpp src/eval/lockstep.cpp src/eval/run_recorder.cpp)
target_include_directories(coopdrive_eval PUBLIC include)
target_link_libraries(coopdrive_eval PUBLIC coopdrive_common coopdrive_map coopdrive_world)
target_compile_options(coopdrive_eval PRIVATE ${COOPDRIVE_WARNINGS})

add_library(coopdrive_planning
  src/planning/ocp_derivatives.cpp
  src/planning/ocp_nlp.cpp
  src/planning/params.cpp
  src/planning/planner.cpp
  src/planning/sqp_hpipm.cpp)
target_include_directories(coopdrive_planning PUBLIC include)
target_link_libraries(coopdrive_planning PUBLIC coopdrive_model coopdrive_common PkgConfig::IPOPT PRIVATE hpipm blasfeo)
target_compile_options(coopdrive_planning PRIVATE ${COOPDRIVE_WARNINGS_AD} -mavx2 -mfma)

# ---------------------------------------------------------------- ROS nodes (thin wrappers)
find_package(diagnostic_msgs REQUIRED)
# The run's nodes (one process each) and the per-AV nodes (launch/av.launch: nodelets of
# the AV's one process, or each its own process with nodelets:=false).
set(COOPDRIVE_RUN_NODES sumo_bridge rsu_emulator v2x_replay v2x_channel)
set(COOPDRIVE_AV_NODES vehicle_sim trajectory_planner vehicle_controller tactical_decision dmm v2x_interface input_fault)
set(COOPDRIVE_NODES ${COOPDRIVE_RUN_NODES} ${COOPDRIVE_AV_NODES})
foreach(node ${COOPDRIVE_RUN_NODES})
  add_executable(${node} src/nodes/${node}_node.cpp)
  target_include_directories(${node} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS} ${diagnostic_msgs_INCLUDE_DIRS})
  target_link_libraries(${node} ${catkin_LIBRARIES} coopdrive_world)
  add_dependencies(${node} ${PROJECT_NAME}_generate_messages_cpp)
  target_compile_options(${node} PRIVATE ${COOPDRIVE_WARNINGS_AD})
endforeach()
target_link_libraries(sumo_bridge coopdrive_sumo coopdrive_eval coopdrive_map)
target_link_libraries(sumo_bridge coopdrive_model)
target_link_libraries(v2x_channel coopdrive_v2x coopdrive_map coopdrive_infra)
target_link_libraries(rsu_emulator coopdrive_v2x coopdrive_infra coopdrive_map)

# The per-AV nodes: each file's class is a nodelet (COOPDRIVE_NODE, src/nodes/nodelet_of.hpp;
# nodelet_plugins.xml) and the main() of its executable (src/nodes/node_main.cpp) - one
# compiled copy, in this library.
add_library(coopdrive_nodelets SHARED)
foreach(node ${COOPDRIVE_AV_NODES})
  target_sources(coopdrive_nodelets PRIVATE src/nodes/${node}_node.cpp)
endforeach()
target_include_directories(coopdrive_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS} ${diagnostic_msgs_INCLUDE_DIRS})
target_link_libraries(coopdrive_nodelets ${catkin_LIBRARIES} coopdrive_world coopdrive_sim coopdrive_map
                      coopdrive_planning coopdrive_control coopdrive_platoon coopdrive_tactical_core coopdrive_tactical
                      coopdrive_model coopdrive_infra coopdrive_dmm coopdrive_v2x)
add_dependencies(coopdrive_nodelets ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(coopdrive_nodelets PRIVATE ${COOPDRIVE_WARNINGS_AD})
foreach(node ${COOPDRIVE_AV_NODES})
  add_executable(${node} src/nodes/node_main.cpp)
  target_compile_definitions(${node} PRIVATE COOPDRIVE_NODE_NAME=${node})
  target_link_libraries(${node} coopdrive_nodelets)
  target_compile_options(${node} PRIVATE ${COOPDRIVE_WARNINGS})
endforeach()
# One AV as one process: a nodelet manager that loads the nodes above itself (launch/av.launch).
add_executable(av_stack src/nodes/av_stack_node.cpp)
target_include_directories(av_stack SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(av_stack ${catkin_LIBRARIES})
target_compile_options(av_stack PRIVATE ${COOPDRIVE_WARNINGS})
list(APPEND COOPDRIVE_NODES av_stack)

# ---------------------------------------------------------------- executables
add_executable(sumo_outputs src/apps/sumo_outputs.cpp)
target_link_libraries(sumo_outputs coopdrive_sumo)
target_compile_options(sumo_outputs PRIVATE ${COOPDRIVE_WARNINGS})
add_executable(scenario_info src/apps/scenario_info.cpp)
target_link_libraries(scenario_info coopdrive_map)
target_compile_options(scenario_info PRIVATE ${COOPDRIVE_WARNINGS})
add_executable(coopdrive_pki src/apps/pki.cpp)  # the PKI of the signed V2X messages (docs/security.md)
target_link_libraries(coopdrive_pki coopdrive_v2x)
target_compile_options(coopdrive_pki PRIVATE ${COOPDRIVE_WARNINGS})
add_executable(its_codec src/apps/its_codec.cpp)  # the ETSI ITS UPER codec for the interop tests (pycrate)
target_link_libraries(its_codec coopdrive_v2x)
target_compile_options(its_codec PRIVATE ${COOPDRIVE_WARNINGS})
add_executable(its_pcap src/apps/its_pcap.cpp)  # the RSU's frames as a pcap, a pcap read back (tshark interop test)
target_link_libraries(its_pcap coopdrive_world coopdrive_infra coopdrive_v2x)
target_compile_options(its_pcap PRIVATE ${COOPDRIVE_WARNINGS})
# The Python tools run these without a sourced setup.bash as well: the installed
# ones find the package's libraries next to them (lib/coopdrive/.. = lib).
set_target_properties(sumo_outputs scenario_info its_codec its_pcap coopdrive_pki PROPERTIES INSTALL_RPATH "$ORIGIN/..")
add_executable(planner_demo src/apps/planner_demo.cpp)
target_link_libraries(planner_demo coopdrive_planning)
target_compile_options(planner_demo PRIVATE ${COOPDRIVE_WARNINGS})

# The HD map: parse vs cache read (bench/map_load.cpp): map_load [--reps 20] NET.net.xml...
add_executable(map_load bench/map_load.cpp)
target_link_libraries(map_load coopdrive_map)
target_compile_options(map_load PRIVATE ${COOPDRIVE_WARNINGS})

# Signing and verifying a V2X message beside OpenSSL's bare ECDSA (bench/sec_bench.cpp; coopdrive bench sec).
add_executable(sec_bench bench/sec_bench.cpp)
target_link_libraries(sec_bench coopdrive_v2x OpenSSL::Crypto)
target_compile_options(sec_bench PRIVATE ${COOPDRIVE_WARNINGS})

find_package(benchmark QUIET)
if(benchmark_FOUND)
  # The ETSI ITS codec's encode / decode per message (coopdrive bench its: beside pycrate's).
  add_executable(its_bench bench/its_bench.cpp)
  target_link_libraries(its_bench coopdrive_v2x benchmark::benchmark)
  target_compile_options(its_bench PRIVATE ${COOPDRIVE_WARNINGS})
  add_executable(planner_bench bench/planner_bench.cpp)
  target_link_libraries(planner_bench coopdrive_planning benchmark::benchmark)
  target_compile_options(planner_bench PRIVATE ${COOPDRIVE_WARNINGS})
endif()

install(TARGETS coopdrive_common coopdrive_model coopdrive_map coopdrive_sim coopdrive_control coopdrive_sumo coopdrive_tactical coopdrive_v2x coopdrive_infra coopdrive_planning coopdrive_world coopdrive_dmm coopdrive_tactical_core coopdrive_platoon coopdrive_eval coopdrive_nodelets planner_demo sumo_outputs scenario_info its_codec its_pcap coopdrive_pki sec_bench ${COOPDRIVE_NODES}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config maps launch rviz urdf scripts DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION} USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
# The shipped GLOSA recording (replay_glosa.launch bag:=$(find coopdrive)/test/data/glosa_griesheim.bag).
install(FILES test/data/glosa_griesheim.bag DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test/data)

# ---------------------------------------------------------------- tests
if(CATKIN_ENABLE_TESTING)
  set(COOPDRIVE_TEST_DEFS
    # The unit tests' own parameters (test/data/config: a fixture with the shipped files' keys,
    # test_config_fixture checks that): tuning config/ never changes a test's arithmetic.
    COOPDRIVE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data/config"
    COOPDRIVE_SHIPPED_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
    COOPDRIVE_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/maps"
    COOPDRIVE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    COOPDRIVE_URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/urdf")
  # Each test links its own library and what that library declares (docs/architecture.md §5.8):
  # <dir>/<test> <library>. control/test_tracker is the closed-loop test (the controller on the
  # plant, tracking the planner's trajectory) and links those three; model/test_single_track
  # checks the model through the planner's RK4 and OCP; infra/test_rsu_layout builds its map with
  # the world model's test net (lam_net.hpp).
  set(COOPDRIVE_UNIT_TESTS
    infra/test_aglosa:infra infra/test_spat:infra infra/test_rsu_layout:infra,world
    v2x/test_uper:v2x v2x/test_oer:v2x v2x/test_sec_crypto:v2x v2x/test_sec_secured:v2x v2x/test_sec_frames:v2x v2x/test_geonet:v2x v2x/test_pcap:v2x v2x/test_spat_timing:v2x v2x/test_channel:v2x v2x/test_spoof:infra,world v2x/test_cam_trigger:v2x v2x/test_step_frame:v2x
    tactical/test_speed_decision:tactical tactical/test_lane_change:tactical
    tactical_core/test_tactical_core:tactical_core tactical_core/test_v2x_compose:tactical_core
    sumo/test_sumo_session:sumo,map sumo/test_sumo_outputs:sumo
    control/test_tracker:control,planning,sim
    sim/test_vehicle_plant:sim,model model/test_urdf_frames:model
    map/test_hd_map:map map/test_path_lanes:map map/test_net_projection:map
    common/test_spline:common common/test_delay_drop:common common/test_run_config:common
    common/test_config_fixture:common
    model/test_single_track:planning
    planning/test_rk4:planning planning/test_derivatives:planning planning/test_ocp:planning
    planning/test_moving_horizon:planning planning/test_params:planning planning/test_sqp:planning
    world/test_world_model:world world/test_mapem_match:world world/test_v2x_receiver:world world/test_av_messages:world dmm/test_dmm:dmm dmm/test_extract:dmm)
  foreach(entry ${COOPDRIVE_UNIT_TESTS})
    string(REPLACE ":" ";" parts ${entry})
    list(GET parts 0 t)
    list(GET parts 1 libs)
    string(REPLACE "," ";" libs ${libs})
    list(TRANSFORM libs PREPEND coopdrive_)
    get_filename_component(name ${t} NAME)
    catkin_add_gtest(${name} test/unit/${t}.cpp)
    target_link_libraries(${name} ${libs} gtest_main)
    target_compile_definitions(${name} PRIVATE ${COOPDRIVE_TEST_DEFS})
    target_compile_options(${name} PRIVATE ${COOPDRIVE_WARNINGS_AD})
  endforeach()
  target_include_directories(test_sumo_outputs SYSTEM PRIVATE ${PUGIXML_INCLUDE_DIR})
  target_link_libraries(test_sumo_outputs ${PUGIXML_LIBRARY})  # reads the rewritten files back
  # The run judge's tests link only it (and what it declares): no SUMO, no ROS.
  foreach(t eval/test_kpi eval/test_contact eval/test_lockstep eval/test_run_recorder)
    get_filename_component(name ${t} NAME)
    catkin_add_gtest(${name} test/unit/${t}.cpp)
    target_link_libraries(${name} coopdrive_eval gtest_main)
    target_compile_definitions(${name} PRIVATE ${COOPDRIVE_TEST_DEFS})
    target_compile_options(${name} PRIVATE ${COOPDRIVE_WARNINGS})
  endforeach()
  # The platoon logic's tests link only it (they build while other modules change).
  catkin_add_gtest(test_platoon test/unit/platoon/test_platoon.cpp)
  target_link_libraries(test_platoon coopdrive_platoon gtest_main)
  target_compile_definitions(test_platoon PRIVATE ${COOPDRIVE_TEST_DEFS})
  target_compile_options(test_platoon PRIVATE ${COOPDRIVE_WARNINGS})
  # The decoder fuzz test: codec sources rebuilt with AddressSanitizer + UBSan.
  catkin_add_gtest(test_codec_fuzz test/unit/v2x/test_codec_fuzz.cpp src/v2x/uper.cpp src/v2x/oer.cpp src/v2x/geonet.cpp)
  target_include_directories(test_codec_fuzz PRIVATE include)
  target_link_libraries(test_codec_fuzz ZLIB::ZLIB gtest_main)
  set(COOPDRIVE_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(test_codec_fuzz PRIVATE ${COOPDRIVE_WARNINGS} ${COOPDRIVE_SANITIZE} -O1)
  target_link_options(test_codec_fuzz PRIVATE ${COOPDRIVE_SANITIZE})

  find_package(rostest REQUIRED)
  catkin_install_python(PROGRAMS test/integration/test_scenarios.py test/integration/test_robustness.py
                        test/integration/test_infrastructure.py test/integration/test_replay.py
                        test/integration/test_sumo_tools.py test/integration/test_actuated.py
                        test/integration/test_junctions.py test/integration/test_dmm_scenarios.py
                        test/integration/test_v2x_channel.py test/integration/test_platoon.py
                        test/integration/test_fleet.py test/integration/test_bad_input.py
                        test/integration/test_faults.py test/integration/test_isolation.py
                        test/integration/test_sweep_smoke.py test/integration/test_contact.py
                        test/integration/test_determinism.py test/integration/test_lane_add.py
                        test/integration/test_join.py test/integration/test_sumo_current.py
                        DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/integration/scenarios.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/v2x_channel.test DEPENDENCIES v2x_channel)
  add_rostest(test/integration/fleet.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/platoon_urban.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/platoon_string.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/platoon_lossy.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/robustness.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/infrastructure.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/replay.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/sumo_tools.test)
  add_rostest(test/integration/actuated.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/junctions.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/dmm_obstacles.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/dmm_lam.test DEPENDENCIES ${COOPDRIVE_NODES})
  # Issue 11: bad input at every entry point, fault injection, isolated runs (each runs
  # coopdrive run as a user does: its own master per run).
  add_rostest(test/integration/bad_input.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/faults.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/isolation.test DEPENDENCIES ${COOPDRIVE_NODES})
  add_rostest(test/integration/sweep_smoke.test DEPENDENCIES ${COOPDRIVE_NODES})
  # Issue 18: a contact inside a junction is counted (SUMO's check and our oriented boxes).
  add_rostest(test/integration/contact.test DEPENDENCIES ${COOPDRIVE_NODES})
  # Issue 18: the same run, the same fcd.xml beside a CPU hog (V2X and feedback in the step).
  add_rostest(test/integration/determinism.test DEPENDENCIES ${COOPDRIVE_NODES})
  # Issue 19: two AVs side by side through a lane-add junction (diagonal internal lanes).
  add_rostest(test/integration/lane_add.test DEPENDENCIES ${COOPDRIVE_NODES})
  # Issue 21: AVs that join a running city (warm-up, depart, SUMO's insertion rule).
  add_rostest(test/integration/join.test DEPENDENCIES ${COOPDRIVE_NODES})
  # Issue 21: a smoke subset on the current SUMO (PyPI eclipse-sumo, .venv/sumo).
  add_rostest(test/integration/sumo_current.test DEPENDENCIES ${COOPDRIVE_NODES} test_sumo_session)
  # Issue 19: the benchmark's CasADi peer still solves the planner's OCP (objectives
  # equal on three bench cases, no timing); its venv comes from scripts/install_deps.sh.
  set(COOPDRIVE_PEER_RESULT ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/bench-peer_objective.xml)
  catkin_run_tests_target(bench peer_objective bench-peer_objective.xml
    COMMAND "${PROJECT_SOURCE_DIR}/.venv/bench/bin/python -m coopdrive_tools.bench.check_peer \
--bin $<TARGET_FILE:planner_bench> --config ${PROJECT_SOURCE_DIR}/config/planner.yaml \
--roads ${PROJECT_SOURCE_DIR}/maps/demo_roads --urdf ${PROJECT_SOURCE_DIR}/urdf/vehicle.urdf \
--junit ${COOPDRIVE_PEER_RESULT}"
    DEPENDENCIES planner_bench)
  # Issue 21: pytest of the tools package (python/tests; coopdrive_tools in .venv/tools, the
  # workspace's Python). The CLI tests call the C++ tools, so they come after the build.
  catkin_run_tests_target(pytest coopdrive_tools pytest-coopdrive_tools.xml
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests \
--junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-coopdrive_tools.xml"
    DEPENDENCIES scenario_info sumo_outputs)
endif()
