// What a ROS test needs around it, started and stopped by the test itself: a private master on
// a free loopback port (rosmaster --core, Debian's python3-rosmaster), and `slamm sim --ros` as
// a separate process, so that everything between the test and the simulated Baxter crosses a
// real socket as it would to a robot.
#pragma once

#include <gtest/gtest.h>
#include <sys/types.h>

#include <memory>

#include <string>
#include <vector>

namespace slamm::test {

// Starts `args` with stdout and stderr into `log` (appended); throws when it cannot.
pid_t spawn(const std::vector<std::string>& args, const std::string& log);

// The master. Sets ROS_MASTER_URI and ROS_IP in this process (children inherit them).
class RosMaster {
 public:
  RosMaster();
  ~RosMaster();
  RosMaster(const RosMaster&) = delete;
  RosMaster& operator=(const RosMaster&) = delete;
  const std::string& uri() const { return uri_; }

 private:
  pid_t pid_ = -1;
  std::string uri_, log_;
};

// The master for a whole test program, which joins it once as `node` (ROS allows one node per
// process): ::testing::AddGlobalTestEnvironment(new RosGraph("node")).
class RosGraph : public ::testing::Environment {
 public:
  explicit RosGraph(std::string node) : node_(std::move(node)) {}
  void SetUp() override;
  void TearDown() override;

 private:
  std::string node_;
  std::unique_ptr<RosMaster> master_;
};

// `slamm sim --ros [--no-camera] ARGS...`, killed (SIGKILL) when it goes.
class SimRobotProcess {
 public:
  explicit SimRobotProcess(const std::vector<std::string>& extra_args = {}, bool camera = false);
  ~SimRobotProcess();
  SimRobotProcess(const SimRobotProcess&) = delete;
  SimRobotProcess& operator=(const SimRobotProcess&) = delete;

  void kill_now();  // SIGKILL, as a crash or a pulled cable would end it
  // SIGTERM, then its exit status (-1 if it did not exit normally).
  int terminate();
  std::string log() const;

 private:
  pid_t pid_ = -1;
  std::string log_;
};

}  // namespace slamm::test
