// Unit tests of device selection and the other engine logic that needs no device.
#include <gtest/gtest.h>

#include <cstdlib>

#include "engine/device_choice.h"
#include "engine/error.h"
#include "engine/stream.h"
#include "engine/validation.h"

namespace slamm::engine {
namespace {

const std::vector<DeviceSummary> kDevices = {
    {"llvmpipe (LLVM 15.0.6, 256 bits)", DeviceType::Cpu},
    {"Intel(R) UHD Graphics 770", DeviceType::Integrated},
    {"NVIDIA H100 80GB HBM3", DeviceType::Discrete},
};

TEST(DeviceChoice, PrefersDiscreteThenIntegratedThenCpu) {
  EXPECT_EQ(choose_device(kDevices, std::nullopt), 2u);
  EXPECT_EQ(choose_device(std::span(kDevices).first(2), std::nullopt), 1u);
  EXPECT_EQ(choose_device(std::span(kDevices).first(1), std::nullopt), 0u);
}

TEST(DeviceChoice, SelectorByIndexOrCaseInsensitiveName) {
  EXPECT_EQ(choose_device(kDevices, "0"), 0u);
  EXPECT_EQ(choose_device(kDevices, "1"), 1u);
  EXPECT_EQ(choose_device(kDevices, "LLVMpipe"), 0u);
  EXPECT_EQ(choose_device(kDevices, "nvidia"), 2u);
  EXPECT_EQ(choose_device(kDevices, ""), 2u);  // empty means no preference
}

TEST(DeviceChoice, UnknownSelectorListsTheDevices) {
  try {
    choose_device(kDevices, "radeon");
    FAIL() << "expected NoDeviceError";
  } catch (const NoDeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("SLAMM_DEVICE=radeon"), std::string::npos) << what;
    EXPECT_NE(what.find("0: llvmpipe"), std::string::npos) << what;
    EXPECT_NE(what.find("2: NVIDIA H100"), std::string::npos) << what;
  }
  EXPECT_THROW(choose_device(kDevices, "7"), NoDeviceError);
  EXPECT_THROW(choose_device(kDevices, "-1"), NoDeviceError);
}

TEST(DeviceChoice, NoDevicesSaysHowToInstallLavapipe) {
  try {
    choose_device({}, std::nullopt);
    FAIL() << "expected NoDeviceError";
  } catch (const NoDeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("mesa-vulkan-drivers"), std::string::npos);
  }
}

TEST(VulkanError, NamesTheCallTheResultAndTheOperator) {
  try {
    check(VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkAllocateMemory(device, &info, nullptr, &memory)", "tsdf volume");
    FAIL();
  } catch (const VulkanError& e) {
    EXPECT_STREQ(e.what(), "vkAllocateMemory failed in tsdf volume: VK_ERROR_OUT_OF_DEVICE_MEMORY");
    EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  EXPECT_NO_THROW(check(VK_SUCCESS, "vkFoo()"));
  EXPECT_NO_THROW(check(VK_INCOMPLETE, "vkFoo()"));  // a status, not an error
}

TEST(GroupsForCount, SpillsIntoYBeyondTheLimit) {
  EXPECT_EQ(groups_for_count(1, 64), (Groups{1, 1, 1}));
  EXPECT_EQ(groups_for_count(64, 64), (Groups{1, 1, 1}));
  EXPECT_EQ(groups_for_count(65, 64), (Groups{2, 1, 1}));
  EXPECT_EQ(groups_for_count(0, 64), (Groups{1, 1, 1}));
  // 2^28 words (1 GiB) at 256 per group: 2^20 groups -> 65535 x 17.
  const auto g = groups_for_count(1ull << 28, 256);
  EXPECT_EQ(g[0], 65535u);
  EXPECT_EQ(g[1], 17u);
  EXPECT_GE(std::uint64_t{g[0]} * g[1] * 256, 1ull << 28);
}

TEST(ValidationSink, CollectsAndThrowsOnce) {
  ValidationSink sink;
  EXPECT_NO_THROW(sink.throw_if_errors());
  sink.report_error("VUID-A: first");
  sink.report_error("VUID-B: second");
  EXPECT_EQ(sink.error_count(), 2u);
  try {
    sink.throw_if_errors();
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("VUID-A: first | VUID-B: second"), std::string::npos);
  }
  EXPECT_NO_THROW(sink.throw_if_errors());  // cleared
}

TEST(ValidationMode, ParsedFromTheEnvironment) {
  const char* saved = std::getenv("SLAMM_VALIDATION");
  const std::string keep = saved ? saved : "";
  setenv("SLAMM_VALIDATION", "require", 1);
  EXPECT_EQ(validation_mode_from_environment(), ValidationMode::Required);
  setenv("SLAMM_VALIDATION", "on", 1);
  EXPECT_EQ(validation_mode_from_environment(), ValidationMode::IfAvailable);
  setenv("SLAMM_VALIDATION", "off", 1);
  EXPECT_EQ(validation_mode_from_environment(), ValidationMode::Off);
  setenv("SLAMM_VALIDATION", "maybe", 1);
  EXPECT_THROW(validation_mode_from_environment(), Error);
  if (saved) setenv("SLAMM_VALIDATION", keep.c_str(), 1); else unsetenv("SLAMM_VALIDATION");
}

}  // namespace
}  // namespace slamm::engine
