# Joint targets for one of Baxter's arms, on /robot/limb/<side>/joint_command.
# Declared from the field list of the real baxter_core_msgs (see ../../README.md): the same
# fields, types and constants give the same MD5 sum, which the robot checks on connection.
int32 mode
float64[] command
string[] names

int32 POSITION_MODE=1
int32 VELOCITY_MODE=2
int32 TORQUE_MODE=3
int32 RAW_POSITION_MODE=4
