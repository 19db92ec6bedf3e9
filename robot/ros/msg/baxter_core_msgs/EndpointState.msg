# Where an arm's endpoint is, how it moves and what it feels, on /robot/limb/<side>/endpoint_state.
std_msgs/Header header
geometry_msgs/Pose pose
geometry_msgs/Twist twist
geometry_msgs/Wrench wrench
