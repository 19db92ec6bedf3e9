#include "tests/ros/ros_test_graph.h"

#include <ros/ros.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "robot/ros/ros_node.h"

namespace slamm::test {
namespace {

// A port the kernel says is free now (bound to 0, read back, released).
int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (s < 0 || bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    throw std::runtime_error("no free loopback port for a ROS master");
  }
  const int port = ntohs(a.sin_port);
  close(s);
  return port;
}

bool accepts(int port) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(s);
  return ok;
}

void stop(pid_t pid, int sig) {
  if (pid <= 0) return;
  ::kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
}

}  // namespace

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

RosMaster::RosMaster() {
  const int port = free_port();
  uri_ = "http://127.0.0.1:" + std::to_string(port);
  log_ = "/tmp/slamm_test_rosmaster_" + std::to_string(getpid()) + ".log";
  setenv("ROS_MASTER_URI", uri_.c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  // ROS_HOME: rosmaster writes its logs there; never the user's ~/.ros.
  setenv("ROS_HOME", "/tmp", 0);
  pid_ = spawn({"rosmaster", "--core", "-p", std::to_string(port)}, log_);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!accepts(port)) {
    if (std::chrono::steady_clock::now() > until || waitpid(pid_, nullptr, WNOHANG) == pid_) {
      throw std::runtime_error("rosmaster did not start on port " + std::to_string(port) + " (log: " + log_ + ")");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

RosMaster::~RosMaster() { stop(pid_, SIGTERM); }

void RosGraph::SetUp() {
  master_ = std::make_unique<RosMaster>();
  ros1::join_ros_graph(node_);
}

void RosGraph::TearDown() {
  ros::shutdown();
  master_.reset();
}

SimRobotProcess::SimRobotProcess(const std::vector<std::string>& extra_args, bool camera) {
  static int count = 0;
  log_ = "/tmp/slamm_test_sim_" + std::to_string(getpid()) + "_" + std::to_string(++count) + ".log";
  std::ofstream(log_, std::ios::trunc).flush();
  std::vector<std::string> args = {SLAMM_BINARY, "sim", "--ros"};
  if (!camera) args.push_back("--no-camera");
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = spawn(args, log_);
}

SimRobotProcess::~SimRobotProcess() { kill_now(); }

void SimRobotProcess::kill_now() {
  stop(pid_, SIGKILL);
  pid_ = -1;
}

int SimRobotProcess::terminate() {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string SimRobotProcess::log() const {
  std::ifstream in(log_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace slamm::test
