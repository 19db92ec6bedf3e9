# control_msgs/JointTolerance: a tolerance per joint for FollowJointTrajectory (0 = the server's default).
string name
float64 position
float64 velocity
float64 acceleration
