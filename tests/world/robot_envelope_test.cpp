// The broad phase of the FCL scene's whole-robot queries (CollisionScene::robot_envelope_free):
// one convex body around the robot at fixed joints. It may only ever say "free" where the
// link-by-link check says free, and with it the scene's answers stay the same.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tests/world/mobile7_fixture.hpp"
#include "world/collision_scene.hpp"
#include "world/convex_envelope.hpp"
#include "world/robot_model.hpp"

namespace pabt::world {
namespace {

using testing::load_mobile7;

// The scenarios' tucked arm (arm_start in tests/scenarios/mobile7).
const std::vector<double> kTucked{0.0, -1.1, 0.0, 2.25, 0.0, 1.05, 0.0};

// Furniture at every height the robot has parts at, close together, so that random base
// poses among it touch it with the base, the mast, the head, the tucked arm or a held object
// alone: a low step (base and wheels only), a counter (arm and torso), a shelf overhead (head
// only), a wall, a thin post; and a cube on the counter.
void furnish(CollisionScene& scene) {
  const auto box = [&](std::string name, BodyCategory c, Eigen::Vector3d size, Eigen::Vector3d at,
                       double yaw) {
    scene.add_body(name, c, {ShapePart{Shape::box(size.x(), size.y(), size.z())}},
                   make_pose(at, yaw));
  };
  box("floor", BodyCategory::Furniture, {10, 10, 1}, {0, 0, -0.5}, 0.0);
  box("step", BodyCategory::Furniture, {0.6, 0.4, 0.08}, {1.0, 0.0, 0.04}, 0.3);
  box("counter", BodyCategory::Furniture, {1.2, 0.5, 0.75}, {-1.0, 1.0, 0.375}, 0.0);
  box("shelf", BodyCategory::Furniture, {0.8, 0.3, 0.05}, {0.0, -1.0, 1.15}, -0.4);
  box("wall", BodyCategory::Furniture, {0.1, 3.0, 1.0}, {-2.0, -0.5, 0.5}, 0.0);
  scene.add_body("post", BodyCategory::Furniture, {ShapePart{Shape::cylinder(0.02, 1.4)}},
                 make_pose({0.6, 1.2, 0.7}));
  box("cube", BodyCategory::Object, {0.05, 0.05, 0.05}, {-0.9, 0.8, 0.776}, 0.2);
  scene.add_body("rod", BodyCategory::Object, {ShapePart{Shape::box(0.6, 0.03, 0.03)}},
                 make_pose({3.0, 3.0, 0.015}));
}

struct Draw {
  Pose2 base;
  ArmJoints q;
};

// Base poses over the furnished square; the arm tucked, tucked with the wrist rolled, or
// anywhere within its limits (a continuous joint over a turn).
std::vector<Draw> draws(const RobotModel& robot, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Draw> out;
  for (std::size_t i = 0; i < n; ++i) {
    Draw d;
    d.base = {-2.2 + 3.6 * u(rng), -1.8 + 3.4 * u(rng), -M_PI + 2 * M_PI * u(rng)};
    std::vector<double> q = kTucked;
    const int kind = static_cast<int>(3 * u(rng));
    if (kind == 1) q[6] = -M_PI + 2 * M_PI * u(rng);
    if (kind == 2) {
      for (std::size_t j = 0; j < q.size(); ++j) {
        const JointModel& jm = robot.arm(0).joints[j];
        q[j] = jm.lower + (jm.upper - jm.lower) * u(rng);
      }
    }
    d.q = {q};
    out.push_back(d);
  }
  return out;
}

struct Counts {
  int cleared = 0;    // the envelope said free
  int colliding = 0;  // the exact check found a contact
  int exact_free = 0;
};

// Over seeded random states: whenever the envelope says free, the link-by-link check (the
// broad phase off) says free too.
Counts check_never_clears_a_collision(CollisionScene& cheap, CollisionScene& exact,
                                      const RobotModel& robot, const IgnoreSet& ignore,
                                      unsigned seed) {
  exact.set_envelope_broad_phase(false);
  Counts c;
  for (const Draw& d : draws(robot, 1500, seed)) {
    const auto hit = exact.robot_config_collision(d.base, d.q, ignore);
    const bool cleared = cheap.robot_envelope_free(d.base, d.q, ignore);
    c.cleared += cleared;
    c.colliding += hit.has_value();
    c.exact_free += !hit;
    EXPECT_FALSE(cleared && hit) << "the envelope cleared a state that hits " << *hit << " at ("
                                 << d.base.x << ", " << d.base.y << ", " << d.base.theta << ")";
  }
  return c;
}

TEST(RobotEnvelope, NeverClearsAStateTheRobotCollidesIn) {
  const RobotModel robot = load_mobile7();
  CollisionScene cheap(robot), exact(robot);
  furnish(cheap);
  furnish(exact);
  const Counts c = check_never_clears_a_collision(cheap, exact, robot, {}, 7);
  // Both answers occur often, so the property is put to the test; and the envelope clears most
  // of the free states, so it is worth having.
  EXPECT_GT(c.colliding, 300);
  EXPECT_GT(c.exact_free, 300);
  EXPECT_GT(c.cleared, c.exact_free / 2);
}

TEST(RobotEnvelope, NeverClearsAStateWhereOnlyTheHeldObjectCollides) {
  const RobotModel robot = load_mobile7();
  CollisionScene cheap(robot), exact(robot);
  furnish(cheap);
  furnish(exact);
  // A 0.6 m rod across the fingers: it sticks out 0.3 m on either side of the hand.
  for (CollisionScene* s : {&cheap, &exact})
    s->attach("rod", 0, Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
  const Counts c = check_never_clears_a_collision(cheap, exact, robot, {}, 11);
  EXPECT_GT(c.colliding, 300);
  EXPECT_GT(c.cleared, 100);
  // Without the rod in the hand, some of those states are free: the rod alone hit there.
  exact.detach("rod");
  cheap.detach("rod");
  int freed = 0;
  for (const Draw& d : draws(robot, 1500, 11)) {
    exact.attach("rod", 0,
                 Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
    const bool with_rod = exact.robot_config_free(d.base, d.q);
    exact.detach("rod");
    freed += !with_rod && exact.robot_config_free(d.base, d.q);
  }
  EXPECT_GT(freed, 20);
}

TEST(RobotEnvelope, IgnoringBodiesOrSelfCollisionKeepsItConservative) {
  const RobotModel robot = load_mobile7();
  CollisionScene cheap(robot), exact(robot);
  furnish(cheap);
  furnish(exact);
  check_never_clears_a_collision(cheap, exact, robot, IgnoreSet().add(BodyCategory::Object), 3);
  check_never_clears_a_collision(cheap, exact, robot, IgnoreSet().add(BodyCategory::Robot), 5);
  check_never_clears_a_collision(cheap, exact, robot, IgnoreSet{"counter"}, 9);
}

// The scene asks the envelope by itself once queries repeat their joints: the answers are the
// link-by-link ones, a base route's runs of queries at the tucked arm included, across an
// attach and a detach.
TEST(RobotEnvelope, TheScenesAnswersAreTheSameWithIt) {
  const RobotModel robot = load_mobile7();
  CollisionScene with(robot), without(robot);
  furnish(with);
  furnish(without);
  without.set_envelope_broad_phase(false);
  const Eigen::Isometry3d across(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const std::vector<Draw> states = draws(robot, 600, 21);
  int n = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (i == 200)
      for (CollisionScene* s : {&with, &without})
        s->attach("rod", 0, across);
    if (i == 400)
      for (CollisionScene* s : {&with, &without})
        s->detach("rod");
    // Runs of base poses at one arm configuration, as a route's validity checks come.
    for (int k = 0; k < 6; ++k) {
      const Pose2 base{states[i].base.x + 0.05 * k, states[i].base.y, states[i].base.theta};
      EXPECT_EQ(with.robot_config_collision(base, states[i].q),
                without.robot_config_collision(base, states[i].q));
      EXPECT_EQ(
          with.robot_config_free(base, states[i].q, IgnoreSet().add(BodyCategory::Object)),
          without.robot_config_free(base, states[i].q, IgnoreSet().add(BodyCategory::Object)));
      ++n;
    }
  }
  EXPECT_EQ(n, 3600);
}

TEST(ConvexEnvelope, HoldsEveryPointWithItsMargin) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 300; ++i)
    points.emplace_back(0.4 * g(rng), 0.2 * g(rng), 1.0 + 0.6 * g(rng));
  const double margin = 1e-3;
  const auto hull = convex_envelope(points, margin);
  ASSERT_TRUE(hull);
  for (std::size_t at = 0; at < hull->hull_faces.size();
       at += 1 + static_cast<std::size_t>(hull->hull_faces[at])) {
    const auto corner = [&](int k) -> const Eigen::Vector3d& {
      return hull->hull_vertices[static_cast<std::size_t>(hull->hull_faces[at + 1 + k])];
    };
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    const int count = hull->hull_faces[at];
    for (int k = 0; k < count; ++k)
      n += corner(k).cross(corner((k + 1) % count));
    n.normalize();
    for (const Eigen::Vector3d& p : points)
      EXPECT_LE(n.dot(p - corner(0)), -margin + 1e-7) << "a point lies outside the envelope";
  }
  EXPECT_FALSE(convex_envelope(std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero()), margin));
  EXPECT_FALSE(convex_envelope(
      std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, margin))
      << "four points in a plane span no volume";
}

}  // namespace
}  // namespace pabt::world
