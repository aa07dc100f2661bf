#include "sim/tag_family.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace aspectlab::sim {
namespace {

TEST(TagFamily, TheDetectorReadsBackTheTagsTheLibraryDraws) {
  TagFamily family;
  cv::Mat scene(480, 640, CV_8UC1, cv::Scalar(200));
  const cv::Mat tag3 = family.render(3, 12), tag17 = family.render(17, 10);
  ASSERT_EQ(tag3.rows, 10 * 12);  // 10x10 cells with the white border
  tag3.copyTo(scene(cv::Rect(60, 100, tag3.cols, tag3.rows)));
  tag17.copyTo(scene(cv::Rect(400, 200, tag17.cols, tag17.rows)));

  auto found = family.detect(scene);
  ASSERT_EQ(found.size(), 2u);
  std::sort(found.begin(), found.end(), [](auto& a, auto& b) { return a.id < b.id; });
  EXPECT_EQ(found[0].id, 3);
  EXPECT_EQ(found[1].id, 17);
  // The tag's centre is the centre of the pasted bitmap (within a pixel).
  EXPECT_NEAR(found[0].center.x, 60 + tag3.cols / 2.0 - 0.5, 1.0);
  EXPECT_NEAR(found[0].center.y, 100 + tag3.rows / 2.0 - 0.5, 1.0);
}

TEST(TagFamily, FindsNothingInAnEmptyImageAndRefusesColour) {
  TagFamily family;
  EXPECT_TRUE(family.detect(cv::Mat(240, 320, CV_8UC1, cv::Scalar(128))).empty());
  EXPECT_THROW(family.detect(cv::Mat(10, 10, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(family.render(100000, 4), std::out_of_range);
}

}  // namespace
}  // namespace aspectlab::sim
