// pabt render: the picture of shipped scenarios, read back from the SVG it writes — every
// labelled thing where the world has it, at the time asked — and the PNG converted from it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <string>

#include "../batch/xml_check.hpp"
#include "executive/render/label_layout.hpp"
#include "executive/render/outline.hpp"
#include "executive/render/picture_file.hpp"
#include "executive/render/scene_snapshot.hpp"
#include "executive/render/scene_svg.hpp"
#include "run_test_scenarios.hpp"
#include "scenario_test_support.hpp"
#include "world/robot_model.hpp"
#include "world/simulation.hpp"

namespace pabt::executive::render {
namespace {

// One view of the picture, read back: its mapping from metres to pixels and its elements.
struct ViewText {
  std::string text;
  double ox = 0, oy = 0, k = 0;
  Eigen::Vector2d world(double px, double py) const { return {(px - ox) / k, (oy - py) / k}; }
};

double attribute(const std::string& s, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(s, m, std::regex(name + "=\"([-0-9.e]+)\""))) return NAN;
  return std::stod(m[1]);
}

ViewText view_of(const std::string& svg, const std::string& name) {
  const auto start = svg.find("<g class=\"view\" data-view=\"" + name + "\"");
  EXPECT_NE(start, std::string::npos) << name;
  const auto end = svg.find("<g class=\"view\"", start + 1);
  ViewText v;
  v.text = svg.substr(start, end == std::string::npos ? std::string::npos : end - start);
  const std::string head = v.text.substr(0, v.text.find('>'));
  v.ox = attribute(head, "data-origin-x");
  v.oy = attribute(head, "data-origin-y");
  v.k = attribute(head, "data-px-per-m");
  return v;
}

// The group of one item: `<g class="KIND" data-name="NAME" ...>...</g>`.
std::string group(const ViewText& v, const std::string& kind, const std::string& name) {
  const std::string open = "<g class=\"" + kind + "\" data-name=\"" + name + "\"";
  const auto start = v.text.find(open);
  if (start == std::string::npos) return {};
  return v.text.substr(start, v.text.find("</g>", start) - start);
}

// The bounding box, in metres, of the polygons and circles of a group.
struct Box {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  Eigen::Vector2d centre() const { return 0.5 * (lo + hi); }
  Eigen::Vector2d size() const { return hi - lo; }
};
Box box_of(const ViewText& v, const std::string& g) {
  Box b;
  const auto add = [&](double px, double py) {
    const Eigen::Vector2d w = v.world(px, py);
    b.lo = b.lo.cwiseMin(w);
    b.hi = b.hi.cwiseMax(w);
  };
  const std::regex points("points=\"([^\"]*)\"");
  for (std::sregex_iterator i(g.begin(), g.end(), points), e; i != e; ++i) {
    std::istringstream in((*i)[1].str());
    for (std::string pair; in >> pair;) {
      const auto comma = pair.find(',');
      add(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
    }
  }
  const std::regex circle("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" r=\"([0-9.]+)\"");
  for (std::sregex_iterator i(g.begin(), g.end(), circle), e; i != e; ++i) {
    const double cx = std::stod((*i)[1]), cy = std::stod((*i)[2]), r = std::stod((*i)[3]);
    add(cx - r, cy + r);
    add(cx + r, cy - r);
  }
  return b;
}

struct Label {
  bool found = false;
  std::string text;
  Eigen::Vector2d at;  // metres
};
Label label_of(const ViewText& v, const std::string& key) {
  std::smatch m;
  const std::regex re("<text class=\"label [a-z-]+\" data-for=\"" + key +
                      "\" x=\"([-0-9.]+)\" y=\"([-0-9.]+)\">([^<]*)</text>");
  if (!std::regex_search(v.text, m, re)) return {};
  return {true, m[3], v.world(std::stod(m[1]), std::stod(m[2]))};
}

// Half a pixel: the picture's coordinates are written to 0.1 px.
double tolerance(const ViewText& v) {
  return 0.5 / v.k;
}

std::string picture(const Scenario& s, double t) {
  return scene_svg(snapshot_at(s, t));
}

TEST(Render, ThePictureIsWellFormedSvgWithBothViews) {
  const std::string svg = picture(testing::shipped("blocking_cube"), 0.0);
  EXPECT_EQ(pabt::test::xml_problem(svg), std::nullopt);
  for (const char* name : {"top", "side"}) {
    const ViewText v = view_of(svg, name);
    EXPECT_GT(v.k, 0.0) << name;
  }
}

TEST(Render, ObjectsFurnitureAndRegionsAreDrawnAndLabelledWhereTheWorldHasThem) {
  const Scenario s = testing::shipped("blocking_cube");
  world::Simulation sim(s.world);
  const std::string svg = picture(s, 0.0);
  const ViewText top = view_of(svg, "top"), side = view_of(svg, "side");
  for (const std::string object : {"blocker", "cube"}) {
    const Eigen::Vector3d p = sim.object_pose(object).translation();
    const double half = 0.5 * sim.object_spec(object).shape.size.x();
    const Box b = box_of(top, group(top, "object", object));
    EXPECT_NEAR(b.centre().x(), p.x(), tolerance(top)) << object;
    EXPECT_NEAR(b.centre().y(), p.y(), tolerance(top)) << object;
    const Box z = box_of(side, group(side, "object", object));
    EXPECT_NEAR(z.centre().y(), p.z(), tolerance(side)) << object;
    EXPECT_NEAR(z.lo.y(), p.z() - half, 2 * tolerance(side)) << object;
    // Its label names it (the held cube says by which arm) and sits beside it.
    const Label l = label_of(top, "object:" + object);
    ASSERT_TRUE(l.found) << object;
    EXPECT_EQ(l.text, object == "cube" ? "cube (held by arm)" : object);
    EXPECT_LT((l.at - b.centre()).norm(), 0.5) << object;
  }
  // The walls: furniture boxes, 0.1 x 2.6 m at x = 0, y = -1.7 and 1.7.
  for (const auto& [wall, y] : {std::pair{"wall_left", -1.7}, std::pair{"wall_right", 1.7}}) {
    const Box b = box_of(top, group(top, "furniture", wall));
    EXPECT_NEAR(b.centre().x(), 0.0, tolerance(top)) << wall;
    EXPECT_NEAR(b.centre().y(), y, tolerance(top)) << wall;
    EXPECT_NEAR(b.size().x(), 0.1, 2 * tolerance(top)) << wall;
    EXPECT_NEAR(b.size().y(), 2.6, 2 * tolerance(top)) << wall;
    EXPECT_NEAR(box_of(side, group(side, "furniture", wall)).hi.y(), 0.8, tolerance(side));
    EXPECT_TRUE(label_of(top, std::string("furniture:") + wall).found) << wall;
  }
  const Box zone = box_of(top, group(top, "region", "goal_zone"));
  EXPECT_NEAR(zone.lo.x(), 1.8, tolerance(top));
  EXPECT_NEAR(zone.hi.y(), 0.3, tolerance(top));
  EXPECT_TRUE(label_of(side, "region:goal_zone").found);
  // The floor, whose edge is the world's wall.
  const Box floor = box_of(top, group(top, "floor", "floor"));
  EXPECT_NEAR(floor.lo.x(), -4.0, tolerance(top));
  EXPECT_NEAR(floor.hi.y(), 3.0, tolerance(top));
}

TEST(Render, TheRobotsLinksAndEachArmsReachAreWhereForwardKinematicsPutsThem) {
  const Scenario s = testing::shipped("arm_failure");  // two arms
  world::Simulation sim(s.world);
  const world::RobotModel& robot = sim.robot();
  const std::string svg = picture(s, 0.0);
  const ViewText top = view_of(svg, "top"), side = view_of(svg, "side");
  std::size_t drawn = 0;
  for (const world::LinkModel& l : robot.links()) {
    if (l.collisions.empty()) continue;
    ++drawn;
    EXPECT_NE(group(top, "link", l.name), "") << l.name;
  }
  EXPECT_GT(drawn, 4u);
  ASSERT_EQ(robot.arms().size(), 2u);
  for (std::size_t a = 0; a < robot.arms().size(); ++a) {
    const std::string arm = robot.arm(a).name;
    const Eigen::Vector3d c = robot.workspace_centre(a, sim.base_pose());
    const double r = robot.arm(a).workspace_radius;
    const Box b = box_of(top, group(top, "reach", arm));
    EXPECT_NEAR(b.centre().x(), c.x(), tolerance(top)) << arm;
    EXPECT_NEAR(b.centre().y(), c.y(), tolerance(top)) << arm;
    EXPECT_NEAR(b.size().x(), 2 * r, 2 * tolerance(top)) << arm;
    EXPECT_NEAR(box_of(side, group(side, "reach", arm)).centre().y(), c.z(), tolerance(side));
    EXPECT_EQ(label_of(top, "reach:" + arm).text, arm + " reach");
  }
  const Label robot_label = label_of(top, "robot:" + robot.name());
  ASSERT_TRUE(robot_label.found);
  EXPECT_LT((robot_label.at - sim.base_pose().position()).norm(), 0.8);
}

TEST(Render, AtATimeMoversHaveMovedAndScheduledFaultsHaveHappened) {
  const Scenario warehouse = testing::shipped("warehouse");
  world::Simulation later(warehouse.world);
  later.advance(10.0);
  const Eigen::Vector3d start = warehouse.world.movers.at(0).waypoints.at(0);
  const Eigen::Vector3d at10 = later.mover_position("cleaner");
  ASSERT_GT((at10 - start).norm(), 1.0);
  for (const auto& [t, where] : {std::pair{0.0, start}, std::pair{10.0, at10}}) {
    const ViewText top = view_of(picture(warehouse, t), "top");
    const Box b = box_of(top, group(top, "mover", "cleaner"));
    EXPECT_NEAR(b.centre().x(), where.x(), tolerance(top)) << t;
    EXPECT_NEAR(b.centre().y(), where.y(), tolerance(top)) << t;
    EXPECT_TRUE(label_of(top, "mover:cleaner").found);
    EXPECT_NE(group(top, "mover-path", "cleaner"), "");
  }
  // arm_failure breaks the left arm between 6 and 8 s.
  const Scenario arm_failure = testing::shipped("arm_failure");
  EXPECT_EQ(label_of(view_of(picture(arm_failure, 0.0), "top"), "reach:left").text, "left reach");
  EXPECT_EQ(label_of(view_of(picture(arm_failure, 9.0), "top"), "reach:left").text,
            "left reach (broken)");
}

TEST(Render, ThePngIsThePictureAtItsSize) {
  testing::TempDir dir("render_png");
  const SceneSnapshot scene = snapshot_at(testing::shipped("moving_obstacle"), 0.0);
  write_picture(scene, dir.path() / "scene.png");
  const std::string png = testing::read_text(dir.path() / "scene.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i)
      v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  const std::string svg = scene_svg(scene);
  const std::string head = svg.substr(svg.find("<svg"), svg.find('>', svg.find("<svg")));
  EXPECT_EQ(be32(16), static_cast<std::uint32_t>(attribute(head, "width")));
  EXPECT_EQ(be32(20), static_cast<std::uint32_t>(attribute(head, "height")));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "scene.png.svg.tmp"));
}

TEST(Render, APictureIsSvgOrPngAndAnythingElseIsRefusedByName) {
  EXPECT_EQ(picture_format("a/b.svg"), PictureFormat::Svg);
  EXPECT_EQ(picture_format("B.PNG"), PictureFormat::Png);
  EXPECT_THAT([] { picture_format("scene.jpg"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::StartsWith("scene.jpg: unknown picture format '.jpg'")));
  EXPECT_THROW(picture_format("scene"), std::runtime_error);
  const SceneSnapshot scene = snapshot_at(testing::pick_and_place(), 0.0);
  EXPECT_THAT([&] { write_picture(scene, "/dev/full/scene.svg"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::StartsWith("/dev/full/scene.svg: cannot write the picture")));
}

TEST(RenderOutline, ABoxLyingTiltedIsTheHullOfItsCorners) {
  Solid box{world::Shape::box(0.4, 0.2, 0.1), Eigen::Isometry3d::Identity(), nullptr};
  box.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Outline top = outline(box, ViewAxis::Top);
  ASSERT_EQ(top.polygon.size(), 4u);
  EXPECT_NEAR(top.max().x() - top.min().x(), 0.2, 1e-9);
  EXPECT_NEAR(top.max().y() - top.min().y(), 0.4, 1e-9);
  // A cylinder on its side (axis along y) is a rectangle from above and a circle from -y.
  Solid can{world::Shape::cylinder(0.1, 0.5), Eigen::Isometry3d::Identity(), nullptr};
  can.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Outline above = outline(can, ViewAxis::Top), front = outline(can, ViewAxis::Side);
  EXPECT_NEAR(above.max().y() - above.min().y(), 0.5, 1e-9);
  EXPECT_NEAR(above.max().x() - above.min().x(), 0.2, 1e-9);
  EXPECT_NEAR(front.max().x() - front.min().x(), 0.2, 1e-9);
  EXPECT_NEAR(front.max().y() - front.min().y(), 0.2, 1e-9);
}

TEST(RenderOutline, TheHullDropsInnerAndCollinearPoints) {
  const auto hull = convex_hull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {0, 1}, {2, 2}});
  EXPECT_EQ(hull.size(), 4u);
}

TEST(RenderLabels, TwoLabelsForOnePlaceDoNotOverlap) {
  LabelLayout layout({{0, 0}, {500, 500}}, 11.0);
  const PixelBox thing{{240, 240}, {250, 250}};
  const PlacedLabel a = layout.place("cube", thing, false);
  const PlacedLabel b = layout.place("cube_2", thing, false);
  EXPECT_FALSE(a.box.overlaps(b.box));
  EXPECT_TRUE(a.box.inside({{0, 0}, {500, 500}}));
}

}  // namespace
}  // namespace pabt::executive::render
