# ROS1 (issue 7): the wire messages of a real Baxter, generated into C++ headers by Debian's
# gencpp at build time, and the code that speaks them. No catkin: gen_cpp.py (and genaction.py
# for the action) run from custom commands do the same thing.
# ROS's own headers do not compile as C++20 (ros/serialization.h uses allocator::rebind), so
# what includes them builds as C++17 and keeps ROS out of its public headers (see
# ../../../shared/reference/debian-stack.md).

# Debian's python: genmsg and gencpp are installed for it, not for another python3 on PATH.
find_program(SLAMM_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(SLAMM_GENCPP /usr/lib/gencpp/gen_cpp.py)
set(SLAMM_GENACTION /usr/lib/actionlib_msgs/genaction.py)
set(SLAMM_GENCPP_TEMPLATES /usr/share/gencpp)
set(std_msg_dirs -Istd_msgs:/usr/share/std_msgs/msg -Igeometry_msgs:/usr/share/geometry_msgs/msg
    -Iactionlib_msgs:/usr/share/actionlib_msgs/msg -Itrajectory_msgs:/usr/share/trajectory_msgs/msg)
foreach(path ${SLAMM_GENCPP} ${SLAMM_GENACTION} ${SLAMM_GENCPP_TEMPLATES}/msg.h.template
             /usr/share/std_msgs/msg/Header.msg /usr/share/geometry_msgs/msg/Pose.msg
             /usr/share/actionlib_msgs/msg/GoalID.msg /usr/share/trajectory_msgs/msg/JointTrajectory.msg
             /usr/include/ros/message_traits.h /usr/include/actionlib/client/simple_action_client.h
             /usr/include/sensor_msgs/JointState.h /usr/include/trajectory_msgs/JointTrajectory.h)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "SLAMM_WITH_ROS: ${path} is missing (bash cmake/setup-debian.sh installs it; "
                        "-DSLAMM_WITH_ROS=OFF builds without ROS)")
  endif()
endforeach()

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
set(msg_headers)

# gencpp one message of package `pkg` found in `dir`; the header's path goes to msg_headers.
function(slamm_gencpp pkg dir name)
  set(out ${gen_dir}/${pkg}/${name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SLAMM_ROS_PYTHON} ${SLAMM_GENCPP} ${dir}/${name}.msg -p ${pkg} -I${pkg}:${dir}
            ${std_msg_dirs} -o ${gen_dir}/${pkg} -e ${SLAMM_GENCPP_TEMPLATES}
    DEPENDS ${dir}/${name}.msg ${ARGN}
    COMMENT "gencpp ${pkg}/${name}"
    VERBATIM)
  set(msg_headers ${msg_headers} ${out} PARENT_SCOPE)
endfunction()

# baxter_core_msgs: the four messages a real Baxter uses (../../../shared/reference/baxter.md).
set(baxter_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg/baxter_core_msgs)
foreach(m JointCommand HeadPanCommand EndEffectorCommand EndpointState)
  slamm_gencpp(baxter_core_msgs ${baxter_dir} ${m})
endforeach()

# control_msgs: FollowJointTrajectory, the action Baxter's trajectory server speaks. genaction
# splits the .action into its seven messages, in the build tree beside the declared JointTolerance.
set(control_src ${CMAKE_CURRENT_SOURCE_DIR}/msg/control_msgs)
set(control_dir ${CMAKE_CURRENT_BINARY_DIR}/msg/control_msgs)
set(action_file ${CMAKE_CURRENT_SOURCE_DIR}/action/control_msgs/FollowJointTrajectory.action)
set(action_parts Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
set(action_msgs)
foreach(part ${action_parts})
  list(APPEND action_msgs ${control_dir}/FollowJointTrajectory${part}.msg)
endforeach()
add_custom_command(
  OUTPUT ${action_msgs} ${control_dir}/JointTolerance.msg
  COMMAND ${CMAKE_COMMAND} -E make_directory ${control_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${control_src}/JointTolerance.msg ${control_dir}/JointTolerance.msg
  COMMAND ${SLAMM_ROS_PYTHON} ${SLAMM_GENACTION} -o ${control_dir} ${action_file}
  DEPENDS ${action_file} ${control_src}/JointTolerance.msg
  COMMENT "genaction control_msgs/FollowJointTrajectory"
  VERBATIM)
foreach(m JointTolerance FollowJointTrajectoryAction FollowJointTrajectoryActionGoal
          FollowJointTrajectoryActionResult FollowJointTrajectoryActionFeedback
          FollowJointTrajectoryGoal FollowJointTrajectoryResult FollowJointTrajectoryFeedback)
  slamm_gencpp(control_msgs ${control_dir} ${m} ${action_msgs} ${control_dir}/JointTolerance.msg)
endforeach()
add_custom_target(slamm_ros_msgs_gen DEPENDS ${msg_headers})

# The generated headers and the Debian message packages they include.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROSCPP REQUIRED IMPORTED_TARGET GLOBAL roscpp)
pkg_check_modules(ACTIONLIB REQUIRED IMPORTED_TARGET GLOBAL actionlib)
pkg_check_modules(ROS_MSGS REQUIRED IMPORTED_TARGET GLOBAL std_msgs sensor_msgs trajectory_msgs actionlib_msgs tf2_msgs)
add_library(slamm_ros_msgs INTERFACE)
target_include_directories(slamm_ros_msgs INTERFACE ${gen_dir})
target_link_libraries(slamm_ros_msgs INTERFACE PkgConfig::ROS_MSGS)
add_dependencies(slamm_ros_msgs slamm_ros_msgs_gen)

# What includes ROS headers: C++17, with nothing of ROS in its public headers so that the rest
# of slamm (C++20) can call it.
function(slamm_ros_library name)
  add_library(${name} STATIC ${ARGN})
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE slamm_ros_msgs PkgConfig::ROSCPP PkgConfig::ACTIONLIB
                                        fmt::fmt slamm_warnings)
endfunction()

#   slamm_ros_node   joining the ROS graph once per process; the conversions to and from the wire
#   slamm_ros_robot  RosRobot: the RobotInterface backend for a real Baxter (links slamm_hardware only)
#   slamm_ros_camera the camera on the wire: RgbdSubscriber (colour + depth + CameraInfo, paired
#                    and decoded) and RgbdPublisher (what the simulated camera speaks through)
#   slamm_ros_sim    SimBaxterNode: the simulated robot behind Baxter's wire contract
#   slamm_ros_status RunStatusPublisher: `slamm run --ros`'s state and the learned objects on /tf
slamm_ros_library(slamm_ros_node ros_node.cpp baxter_wire.cpp joint_messages.cpp)
target_link_libraries(slamm_ros_node PUBLIC slamm_hardware)
slamm_ros_library(slamm_ros_robot ros_robot.cpp)
target_link_libraries(slamm_ros_robot PUBLIC slamm_hardware PRIVATE slamm_ros_node)
slamm_ros_library(slamm_ros_camera rgbd_subscriber.cpp rgbd_publisher.cpp rgbd_pairing.cpp rgbd_messages.cpp)
slamm_ros_library(slamm_ros_sim sim_baxter_node.cpp)
slamm_ros_library(slamm_ros_status run_status_publisher.cpp)
target_link_libraries(slamm_ros_status PUBLIC Eigen3::Eigen)

# librosbag_storage: its pkg-config file requires a pluginlib.pc Debian does not ship, and its
# headers include pluginlib's, class_loader's and their ROS 2 helpers' (debian-stack.md). So the
# include folders and libraries by hand, each checked.
set(rosbag_includes)
foreach(dir pluginlib class_loader rcutils rcpputils ament_index_cpp)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "SLAMM_WITH_ROS: /usr/include/${dir} is missing (bash cmake/setup-debian.sh installs librosbag-dev)")
  endif()
  list(APPEND rosbag_includes /usr/include/${dir})
endforeach()
set(rosbag_libs)
foreach(lib rosbag_storage roslz4 console_bridge class_loader)
  find_library(SLAMM_LIB_${lib} ${lib} REQUIRED)
  list(APPEND rosbag_libs ${SLAMM_LIB_${lib}})
endforeach()
add_library(slamm_rosbag INTERFACE)
target_include_directories(slamm_rosbag INTERFACE ${rosbag_includes})
target_link_libraries(slamm_rosbag INTERFACE ${rosbag_libs} PkgConfig::ROSCPP)
#   slamm_ros_bag    RGB-D runs as rosbags: RgbdBagWriter, RgbdBagReader
slamm_ros_library(slamm_ros_bag rgbd_bag.cpp)
target_link_libraries(slamm_ros_bag PUBLIC slamm_hardware PRIVATE slamm_ros_camera slamm_ros_node slamm_rosbag)
target_link_libraries(slamm_ros_sim PUBLIC slamm_ros_camera)
target_link_libraries(slamm_ros_sim PUBLIC slamm_sim_robot PRIVATE slamm_ros_node)
