# ROS1 (issue 7): the wire messages of a real Baxter, generated into C++ headers by Debian's
# gencpp at build time. No catkin: gen_cpp.py run from a custom command does the same thing.
# ROS's own headers do not compile as C++20 (ros/serialization.h uses allocator::rebind), so
# what includes them builds as C++17 (see ../../shared/reference/debian-stack.md).

# Debian's python: genmsg and gencpp are installed for it, not for another python3 on PATH.
find_program(SLAMM_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(SLAMM_GENCPP /usr/lib/gencpp/gen_cpp.py)
set(SLAMM_GENCPP_TEMPLATES /usr/share/gencpp)
foreach(path ${SLAMM_GENCPP} ${SLAMM_GENCPP_TEMPLATES}/msg.h.template /usr/share/std_msgs/msg/Header.msg
             /usr/share/geometry_msgs/msg/Pose.msg /usr/include/ros/message_traits.h)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "SLAMM_WITH_ROS: ${path} is missing (bash cmake/setup-debian.sh installs it; "
                        "-DSLAMM_WITH_ROS=OFF builds without ROS)")
  endif()
endforeach()

set(msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg/baxter_core_msgs)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
set(headers)
foreach(m JointCommand HeadPanCommand EndEffectorCommand EndpointState)
  set(out ${gen_dir}/baxter_core_msgs/${m}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SLAMM_ROS_PYTHON} ${SLAMM_GENCPP} ${msg_dir}/${m}.msg -p baxter_core_msgs
            -Ibaxter_core_msgs:${msg_dir} -Istd_msgs:/usr/share/std_msgs/msg
            -Igeometry_msgs:/usr/share/geometry_msgs/msg -o ${gen_dir}/baxter_core_msgs
            -e ${SLAMM_GENCPP_TEMPLATES}
    DEPENDS ${msg_dir}/${m}.msg
    COMMENT "gencpp baxter_core_msgs/${m}"
    VERBATIM)
  list(APPEND headers ${out})
endforeach()
add_custom_target(slamm_ros_msgs_gen DEPENDS ${headers})

# The generated headers (and ROS's message headers they include).
add_library(slamm_ros_msgs INTERFACE)
target_include_directories(slamm_ros_msgs INTERFACE ${gen_dir})
add_dependencies(slamm_ros_msgs slamm_ros_msgs_gen)
