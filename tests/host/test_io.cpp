// Data-set reading and atomic writing: every malformed input is an InputError naming the file.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include "host/core/input_error.h"
#include "host/core/stats.h"
#include "host/io/atomic_file.h"
#include "host/io/frame_folder.h"
#include "host/io/image_io.h"
#include "tests/support/data.h"
#include "tests/support/expect_input_error.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::expect_input_error;
using test::TempDir;

TEST(Intrinsics, ReadsAPinholeMatrix) {
  TempDir dir;
  const auto path = dir.write("k.txt", "585 0 320\n0 586 240\n0 0 1\n");
  const auto k = io::read_intrinsics(path);
  EXPECT_FLOAT_EQ(k.fx, 585);
  EXPECT_FLOAT_EQ(k.fy, 586);
  EXPECT_FLOAT_EQ(k.cx, 320);
  EXPECT_FLOAT_EQ(k.cy, 240);
}

TEST(Intrinsics, RejectsMalformedFiles) {
  TempDir dir;
  expect_input_error([&] { io::read_intrinsics(dir.path() / "missing.txt"); }, dir.path() / "missing.txt", "not found");
  const auto short_file = dir.write("short.txt", "585 0 320 0 585 240");
  expect_input_error([&] { io::read_intrinsics(short_file); }, short_file, "9 numbers");
  const auto text = dir.write("text.txt", "585 0 320 0 abc 240 0 0 1");
  expect_input_error([&] { io::read_intrinsics(text); }, text, "'abc' is not a number");
  const auto nan = dir.write("nan.txt", "585 0 320 0 nan 240 0 0 1");
  expect_input_error([&] { io::read_intrinsics(nan); }, nan, "non-finite");
  const auto skew = dir.write("skew.txt", "585 1 320 0 585 240 0 0 1");
  expect_input_error([&] { io::read_intrinsics(skew); }, skew, "pinhole");
}

TEST(ImageIo, DepthMustBeSixteenBitSingleChannel) {
  TempDir dir;
  const auto eight = dir.path() / "d8.png";
  cv::imwrite(eight.string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)));
  expect_input_error([&] { io::read_depth_png(eight); }, eight, "16-bit single-channel");
  const auto corrupt = dir.write("corrupt.png", "\x89PNG\r\n\x1a\nthis is not a png");
  expect_input_error([&] { io::read_depth_png(corrupt); }, corrupt, "corrupt");
  expect_input_error([&] { io::read_colour_image(dir.path() / "nope.png"); }, dir.path() / "nope.png", "not found");
  const auto good = dir.path() / "d16.png";
  cv::imwrite(good.string(), cv::Mat(3, 5, CV_16UC1, cv::Scalar(1234)));
  const auto depth = io::read_depth_png(good);
  EXPECT_EQ(depth.width, 5);
  EXPECT_EQ(depth.height, 3);
  EXPECT_EQ(depth.at(4, 2), 1234);
}

TEST(ImageIo, ColourIsRgbaWithRedInTheLowByte) {
  TempDir dir;
  const auto path = dir.path() / "c.png";
  cv::imwrite(path.string(), cv::Mat(2, 2, CV_8UC3, cv::Scalar(30, 20, 10)));  // BGR
  const auto rgba = io::read_colour_image(path);
  EXPECT_EQ(rgba.at(1, 1), 0xff1e140au);
}

TEST(FrameFolder, ReadsTheRealDataSet) {
  SLAMM_REQUIRE_REDKITCHEN(dir);
  const io::FrameFolder folder(dir);
  EXPECT_EQ(folder.size(), 50u);
  EXPECT_EQ(folder.id(0), "000150");
  EXPECT_EQ(folder.intrinsics().width, 640);
  EXPECT_EQ(folder.intrinsics().height, 480);
  EXPECT_FLOAT_EQ(folder.intrinsics().fx, 585.0f);
  const auto frame = folder.load(3);
  EXPECT_EQ(frame.id, "000153");
  EXPECT_EQ(frame.rgba.width, 640);
}

TEST(ImageIo, PngDecodingIsBitExactAgainstOpenCv) {
  SLAMM_REQUIRE_REDKITCHEN(dir);
  const auto depth_path = dir / "frame-000150.depth.png";
  const auto colour_path = dir / "frame-000150.color.png";
  const auto depth = io::read_depth_png(depth_path);
  const cv::Mat cv_depth = cv::imread(depth_path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(cv_depth.type(), CV_16UC1);
  const auto colour = io::read_colour_image(colour_path);
  const cv::Mat cv_colour = cv::imread(colour_path.string(), cv::IMREAD_COLOR);
  std::size_t depth_diff = 0, colour_diff = 0;
  for (int y = 0; y < cv_depth.rows; ++y) {
    for (int x = 0; x < cv_depth.cols; ++x) {
      depth_diff += depth.at(x, y) != cv_depth.at<std::uint16_t>(y, x);
      const cv::Vec3b bgr = cv_colour.at<cv::Vec3b>(y, x);
      const std::uint32_t expected = std::uint32_t{bgr[2]} | (std::uint32_t{bgr[1]} << 8) |
                                     (std::uint32_t{bgr[0]} << 16) | 0xff000000u;
      colour_diff += colour.at(x, y) != expected;
    }
  }
  EXPECT_EQ(depth_diff, 0u);
  EXPECT_EQ(colour_diff, 0u);
}

TEST(FrameFolder, RejectsBrokenDataSets) {
  TempDir dir;
  expect_input_error([&] { io::FrameFolder f(dir.path() / "absent"); }, dir.path() / "absent", "not a folder");
  expect_input_error([&] { io::FrameFolder f(dir.path()); }, dir.path(), "no frame-NNNNNN.depth.png");
  cv::imwrite((dir.path() / "frame-000000.depth.png").string(), cv::Mat(8, 8, CV_16UC1, cv::Scalar(1000)));
  expect_input_error([&] { io::FrameFolder f(dir.path()); }, dir.path() / "camera-intrinsics.txt", "not found");
  dir.write("camera-intrinsics.txt", "5 0 4 0 5 4 0 0 1");
  cv::imwrite((dir.path() / "frame-000000.color.png").string(), cv::Mat(8, 9, CV_8UC3));
  const io::FrameFolder folder(dir.path());
  expect_input_error([&] { folder.load(0); }, dir.path() / "frame-000000.color.png", "is 9x8");
  cv::imwrite((dir.path() / "frame-000000.color.png").string(), cv::Mat(8, 8, CV_8UC3));
  cv::imwrite((dir.path() / "frame-000000.depth.png").string(), cv::Mat(8, 8, CV_16UC1, cv::Scalar(0)));
  expect_input_error([&] { folder.load(0); }, dir.path() / "frame-000000.depth.png", "all zero");
}

TEST(AtomicFile, LeavesNoPartialFile) {
  TempDir dir;
  const auto path = dir.path() / "report.json";
  io::write_text_atomic(path, "{}\n");
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "{}\n");
  const auto entries = std::distance(std::filesystem::directory_iterator(dir.path()), {});
  EXPECT_EQ(entries, 1) << "only the final file remains";
  // A writer that fails half-way leaves neither the temporary nor a final file.
  const auto broken = dir.path() / "broken.json";
  EXPECT_THROW(io::write_atomic(broken,
                                [](const std::filesystem::path& tmp) {
                                  std::ofstream(tmp) << "{\"half\":";
                                  throw std::runtime_error("encoder failed");
                                }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(broken));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
  expect_input_error([&] { io::write_text_atomic(dir.path() / "no" / "such" / "dir.json", "x"); },
                     dir.path() / "no" / "such" / "dir.json", "cannot open");
}

TEST(Stats, SummarizesSamples) {
  const double v[] = {4, 1, 3, 2};
  const auto s = summarize(v);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_EQ(summarize({}).count, 0u);
}

}  // namespace
}  // namespace slamm
