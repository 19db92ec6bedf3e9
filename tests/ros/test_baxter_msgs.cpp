// The baxter_core_msgs this project declares (ros/msg/baxter_core_msgs) must be the ones a real
// Baxter speaks: ROS compares the MD5 sums of publisher and subscriber when they connect and
// drops the connection when they differ. The expected sums are those of the upstream
// definitions (../shared/reference/baxter.md, section 5). C++17: ROS's headers are not C++20.
#include <baxter_core_msgs/EndEffectorCommand.h>
#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/JointCommand.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/JointTolerance.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

template <class M>
std::string md5() {
  return ros::message_traits::MD5Sum<M>::value();
}

TEST(BaxterMessages, Md5SumsAreTheRealRobots) {
  EXPECT_EQ(md5<baxter_core_msgs::JointCommand>(), "19bfec8434dd568ab3c633d187c36f2e");
  EXPECT_EQ(md5<baxter_core_msgs::HeadPanCommand>(), "23b8a3f4b7ee9de7099d029e57660a8c");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorCommand>(), "c003234e90416f2ca02ac7837c42cbb7");
  EXPECT_EQ(md5<baxter_core_msgs::EndpointState>(), "44bea01d596ff699fa1447bec34167ac");
  EXPECT_STREQ(ros::message_traits::DataType<baxter_core_msgs::JointCommand>::value(), "baxter_core_msgs/JointCommand");
  EXPECT_EQ(baxter_core_msgs::JointCommand::POSITION_MODE, 1);
  EXPECT_EQ(baxter_core_msgs::JointCommand::RAW_POSITION_MODE, 4);
  EXPECT_EQ(baxter_core_msgs::EndEffectorCommand::CMD_GRIP, "grip");
}

// control_msgs/FollowJointTrajectory as Debian-era ROS (control_msgs 1.5, Noetic) declares it:
// the action, its goal (trajectory, path and goal tolerances, goal time tolerance), result
// (error_code, error_string) and feedback. actionlib compares the sums of each topic's type.
TEST(BaxterMessages, TheTrajectoryActionHasControlMsgsSums) {
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryAction>(), "bc4f9b743838566551c0390c65f1a248");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionGoal>(), "cff5c1d533bf2f82dd0138d57f4304bb");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryGoal>(), "69636787b6ecbde4d61d711979bc7ecb");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryResult>(), "493383b18409bfb604b4e26c676401d2");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryFeedback>(), "10817c60c2486ef6b33e97dcd87f4474");
  EXPECT_EQ(md5<control_msgs::JointTolerance>(), "f544fe9c16cf04547e135dd6063ff5be");
  EXPECT_STREQ(ros::message_traits::DataType<control_msgs::FollowJointTrajectoryActionGoal>::value(),
               "control_msgs/FollowJointTrajectoryActionGoal");
  EXPECT_EQ(control_msgs::FollowJointTrajectoryResult::PATH_TOLERANCE_VIOLATED, -4);
}

TEST(BaxterMessages, AJointCommandHasTheWireLayout) {
  // ROS1's layout: int32 mode; float64[] as a uint32 count and the values; string[] as a
  // count, then per string its uint32 length and bytes. All little-endian.
  baxter_core_msgs::JointCommand c;
  c.mode = baxter_core_msgs::JointCommand::POSITION_MODE;
  c.command = {0.5, -1.25};
  c.names = {"left_s0", "left_e1"};
  const std::uint32_t size = ros::serialization::serializationLength(c);
  ASSERT_EQ(size, 4u + 4u + 16u + 4u + 2u * (4u + 7u));
  std::vector<std::uint8_t> bytes(size);
  ros::serialization::OStream out(bytes.data(), size);
  ros::serialization::serialize(out, c);
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  EXPECT_EQ(u32(0), 1u);  // mode
  EXPECT_EQ(u32(4), 2u);  // two commands
  double second;
  std::memcpy(&second, bytes.data() + 16, 8);
  EXPECT_EQ(second, -1.25);
  EXPECT_EQ(u32(24), 2u);  // two names
  EXPECT_EQ(u32(28), 7u);
  EXPECT_EQ(std::string(bytes.begin() + 32, bytes.begin() + 39), "left_s0");
  baxter_core_msgs::JointCommand back;
  ros::serialization::IStream in(bytes.data(), size);
  ros::serialization::deserialize(in, back);
  EXPECT_EQ(back.command, c.command);
  EXPECT_EQ(back.names, c.names);
}

}  // namespace
