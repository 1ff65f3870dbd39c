// with_clearance (planner/motion/base_clearance.hpp): a pose the bare validity accepts next to a
// wall is refused when the margin reaches the wall along x or y, or at a turned corner; a pose with
// room on every side passes; an invalid pose stays invalid.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "planner/motion/base_clearance.hpp"

namespace pabt::planner {
namespace {

using world::Pose2;

// Free where a 0.2 m half-width square base, turned by theta, keeps its corners at x < 1 and
// y < 1 (walls at x = 1 and y = 1).
bool square_free(const Pose2& p) {
  for (const double cx : {-0.2, 0.2}) {
    for (const double cy : {-0.2, 0.2}) {
      const double x = p.x + cx * std::cos(p.theta) - cy * std::sin(p.theta);
      const double y = p.y + cx * std::sin(p.theta) + cy * std::cos(p.theta);
      if (x >= 1.0 || y >= 1.0) return false;
    }
  }
  return true;
}

constexpr double kMargin = 0.03;
constexpr double kCorner = 0.2 * M_SQRT2;  // the square's half diagonal

TEST(BaseClearance, RefusesAPoseThatLeavesLessThanTheMarginAlongX) {
  const BaseValidity clear = with_clearance(square_free, kMargin, kCorner);
  const Pose2 near_wall{0.79, 0.0, 0.0};  // 1 cm from x = 1
  EXPECT_TRUE(square_free(near_wall));
  EXPECT_FALSE(clear(near_wall));
}

TEST(BaseClearance, RefusesAPoseThatLeavesLessThanTheMarginAlongY) {
  const BaseValidity clear = with_clearance(square_free, kMargin, kCorner);
  const Pose2 near_wall{0.0, 0.785, 0.0};
  EXPECT_TRUE(square_free(near_wall));
  EXPECT_FALSE(clear(near_wall));
}

TEST(BaseClearance, RefusesAPoseFromWhichATurnByTheMarginAtTheCornerTouches) {
  // At theta = 0.4 a corner of the square is nearest the wall at x = 1; turning further by
  // margin / half diagonal swings it closer, while a shift of the margin along y alone would not.
  const Pose2 turned{0.70, 0.0, 0.4};
  ASSERT_TRUE(square_free(turned));
  const auto corner_x = [](const Pose2& p) {
    double best = -1e9;
    for (const double cx : {-0.2, 0.2})
      for (const double cy : {-0.2, 0.2})
        best = std::max(best, p.x + cx * std::cos(p.theta) - cy * std::sin(p.theta));
    return best;
  };
  ASSERT_LT(corner_x(turned), 1.0);
  const double gap = 1.0 - corner_x(turned);
  // A margin just above the gap refuses it; one well below passes.
  EXPECT_FALSE(with_clearance(square_free, gap + 0.005, kCorner)(turned));
  EXPECT_TRUE(with_clearance(square_free, 0.5 * gap, kCorner)(turned));
}

TEST(BaseClearance, AcceptsAPoseWithRoomOnEverySide) {
  EXPECT_TRUE(with_clearance(square_free, kMargin, kCorner)(Pose2{0.0, 0.0, 0.3}));
}

TEST(BaseClearance, AnInvalidPoseStaysInvalid) {
  EXPECT_FALSE(with_clearance(square_free, kMargin, kCorner)(Pose2{1.5, 0.0, 0.0}));
}

}  // namespace
}  // namespace pabt::planner
