// The replay page of a real run: one HTML file with the run's data, three.js inlined, every
// version of the tree as SVG, and no reference to anything outside the file.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "executive/executive.hpp"
#include "executive/replay/page_meshes.hpp"
#include "executive/replay/replay_page.hpp"
#include "run_test_scenarios.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive::replay {
namespace {

using ::testing::HasSubstr;

// A stand-in for three.js with a URL in it: the page may carry three's own text as it is.
ThreeJs fake_three() {
  return {"/* three.js stand-in, see https://threejs.org */ var THREE = {};",
          "/* OrbitControls stand-in */ THREE.OrbitControls = function () {};"};
}

std::string pick_and_place_trace(const testing::TempDir& dir) {
  RunOptions o;
  o.trace_file = dir.path() / "trace.jsonl";
  Executive(testing::pick_and_place(), o).run();
  return testing::read_text(o.trace_file);
}

// The page's data, parsed back from its <script type="application/json"> element.
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script id=\"replay-data\" type=\"application/json\">";
  const std::size_t begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = page.find("</script>", begin);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

TEST(ReplayPage, HoldsTheRunsDataTheTreesAndThreeJs) {
  testing::TempDir dir("replay_page");
  std::istringstream trace(pick_and_place_trace(dir));
  PageStats stats;
  const std::string page = replay_page(trace, "trace.jsonl", fake_three(), &stats);
  EXPECT_THAT(page, ::testing::StartsWith("<!DOCTYPE html>"));
  EXPECT_THAT(page, HasSubstr("var THREE = {};")) << "three.js inlined";
  EXPECT_THAT(page, HasSubstr("THREE.OrbitControls = function"));
  EXPECT_THAT(page, HasSubstr("function showWorld(t)")) << "the page's script";
  EXPECT_THAT(page, HasSubstr("#timeline li")) << "the page's stylesheet";
  EXPECT_EQ(page.find("@DATA@"), std::string::npos) << "every marker filled";
  EXPECT_EQ(stats.bytes, page.size());

  const nlohmann::json data = page_data(page);
  EXPECT_EQ(data["meta"]["scenario"], "pick_and_place");
  EXPECT_EQ(data["meta"]["outcome"], "goal_reached");
  EXPECT_EQ(data["scene"]["objects"][0]["name"], "cube");
  EXPECT_EQ(data["poses"].size(), stats.pose_samples);
  EXPECT_GT(stats.pose_samples, 10u);
  EXPECT_EQ(data["ticks"].size(), stats.ticks);
  ASSERT_EQ(data["trees"].size(), stats.tree_versions);
  ASSERT_GE(stats.tree_versions, 2u);
  EXPECT_EQ(stats.tree_versions_drawn, stats.tree_versions) << "a small run: every version";
  for (const auto& t : data["trees"]) {
    const std::string svg = t["svg"];
    EXPECT_THAT(svg, ::testing::StartsWith("<svg"));
    std::size_t drawn = 0;
    for (std::size_t at = svg.find("class=\"node\""); at != std::string::npos;
         at = svg.find("class=\"node\"", at + 1))
      ++drawn;
    EXPECT_EQ(t["count"].get<std::size_t>(), drawn) << "one drawn node per node of the version";
  }
  for (const auto& [id, row] : data["nodes"].items())
    EXPECT_EQ(row.size(), 2u) << "kind and name of #" << id;
  // Pose samples list only the objects that moved: the cube at the start, and while carried.
  EXPECT_EQ(data["poses"][0]["objects"].size(), 1u);
  std::size_t still = 0;
  for (const auto& p : data["poses"])
    still += p["objects"].empty() ? 1 : 0;
  EXPECT_GT(still, 0u) << "samples where the cube stood still list no object";
  // The newest subtree is drawn with a blue border; the initial tree has none.
  EXPECT_THAT(data["trees"][1]["svg"].get<std::string>(), HasSubstr("stroke=\"#1f5fd6\""));
  EXPECT_THAT(data["trees"][0]["svg"].get<std::string>(),
              ::testing::Not(HasSubstr("stroke=\"#1f5fd6\"")));
  // Ticks name their tree version; the timeline has the expansions with their reasons.
  for (const auto& k : data["ticks"])
    EXPECT_LT(k[1].get<long>(), static_cast<long>(stats.tree_versions));
  bool why = false;
  for (const auto& e : data["timeline"]) {
    const std::string text = e["text"];
    if (text.find("expanded in_region(cube, zone) [cube is at (1.200, 0.400, 0.025)]") == 0)
      why = true;
  }
  EXPECT_TRUE(why);
}

// A trace of a goal sequence of 30 conditions and an action: at the first tick c0..c1 hold and
// c2 fails, at the second the action (#31) runs. One drawing serves both ticks.
std::string wide_tree_trace() {
  std::string nodes = "[0,null,\"Sequence\",\"goals\",\"→\"]";
  for (int k = 1; k <= 30; ++k)
    nodes += ",[" + std::to_string(k) + ",0,\"Condition\",\"c" + std::to_string(k) + "\"]";
  nodes += ",[31,0,\"Action\",\"Act\"]";
  return "{\"type\":\"start\",\"scenario\":\"wide\",\"seed\":1,\"tick_hz\":10}\n"
         "{\"type\":\"scene\",\"floor\":{}}\n"
         "{\"type\":\"poses\",\"t\":0,\"objects\":[]}\n"
         "{\"type\":\"tree\",\"t\":0,\"nodes\":[" +
         nodes +
         "]}\n"
         "{\"type\":\"tick\",\"t\":0,\"nodes\":[[0,\"F\"],[1,\"S\"],[2,\"F\"]]}\n"
         "{\"type\":\"tick\",\"t\":0.1,\"nodes\":[[0,\"R\"],[31,\"R\"]]}\n"
         "{\"type\":\"end\",\"t\":0.2,\"outcome\":\"goal_reached\"}\n";
}

TEST(ReplayPage, WideNodesAreFoldedButNotTheChildrenThatRunOrFailAtAnyTickOfTheDrawing) {
  std::istringstream trace(wide_tree_trace());
  const nlohmann::json data = page_data(replay_page(trace, "wide.jsonl", fake_three()));
  const std::string svg = data["trees"][0]["svg"];
  const auto drawn = [&](const std::string& name) {
    return svg.find("<title>" + name + "</title>") != std::string::npos;
  };
  EXPECT_TRUE(drawn("n2")) << "failed at the first tick";
  EXPECT_TRUE(drawn("n31")) << "running at the second";
  EXPECT_TRUE(drawn("n1"));
  EXPECT_FALSE(drawn("n20"));
  EXPECT_FALSE(drawn("n30"));
  EXPECT_THAT(svg, HasSubstr("… 19 more")) << "c12..c30: twelve places for c2, #31, c1, c3..c11";
  EXPECT_THAT(svg, HasSubstr("folded:&#10;c12 #12&#10;c13 #13")) << "listed in the tooltip";
  EXPECT_THAT(svg, HasSubstr("→ goals")) << "a control node's name beside its symbol";

  std::istringstream again(wide_tree_trace());
  const nlohmann::json unfolded =
      page_data(replay_page(again, "wide.jsonl", fake_three(), nullptr, {.max_tree_children = 0}));
  EXPECT_THAT(unfolded["trees"][0]["svg"].get<std::string>(), HasSubstr("<title>n30</title>"));
  EXPECT_THAT(unfolded["trees"][0]["svg"].get<std::string>(), ::testing::Not(HasSubstr("more")));
}

// A goal sequence of three PA-BT goals (Fallback of the condition and an action's Sequence):
// goal #1 holds at both ticks of the one drawing, goal #5 runs at the first and fails at the
// second, goal #9 holds at the first tick only (not ticked at the second).
std::string finished_goals_trace() {
  std::string nodes = "[0,null,\"Sequence\",\"goals\",\"→\"]";
  for (int g : {1, 5, 9}) {
    const std::string k = std::to_string(g), name = "in_region(o" + k + ")";
    nodes += ",[" + k + ",0,\"Fallback\",\"" + name + "\",\"?\"]";
    nodes += ",[" + std::to_string(g + 1) + "," + k + ",\"Condition\",\"" + name + "\"]";
    nodes += ",[" + std::to_string(g + 2) + "," + k + ",\"Sequence\",\"Place(o" + k + ")\",\"→\"]";
    nodes += ",[" + std::to_string(g + 3) + "," + std::to_string(g + 2) + ",\"Action\",\"Place(o" +
             k + ")\"]";
  }
  return "{\"type\":\"start\",\"scenario\":\"goals\",\"seed\":1,\"tick_hz\":10}\n"
         "{\"type\":\"scene\",\"floor\":{}}\n"
         "{\"type\":\"poses\",\"t\":0,\"objects\":[]}\n"
         "{\"type\":\"tree\",\"t\":0,\"nodes\":[" +
         nodes +
         "]}\n"
         "{\"type\":\"tick\",\"t\":0,\"nodes\":[[0,\"R\"],[1,\"S\"],[2,\"S\"],[5,\"R\"],[6,\"F\"],"
         "[7,\"R\"],[8,\"R\"],[9,\"S\"],[10,\"S\"]]}\n"
         "{\"type\":\"tick\",\"t\":0.1,\"nodes\":[[0,\"F\"],[1,\"S\"],[2,\"S\"],[5,\"F\"],[6,\"F\"]"
         ","
         "[7,\"F\"],[8,\"F\"]]}\n"
         "{\"type\":\"end\",\"t\":0.2,\"outcome\":\"goal_unreachable\"}\n";
}

TEST(ReplayPage, SubtreesFinishedAtEveryTickOfTheDrawingAreFoldedNeverARunningOrFailedOne) {
  std::istringstream trace(finished_goals_trace());
  const std::string svg =
      page_data(replay_page(trace, "goals.jsonl", fake_three()))["trees"][0]["svg"];
  const auto drawn = [&](int id) {
    return svg.find("<title>n" + std::to_string(id) + "</title>") != std::string::npos;
  };
  EXPECT_THAT(svg, HasSubstr("✓ in_region(o1) — 4 nodes"));
  EXPECT_TRUE(drawn(1)) << "the box keeps its root's name, so the page colours it";
  for (int id : {2, 3, 4})
    EXPECT_FALSE(drawn(id)) << "#" << id << " is inside the finished box";
  for (int id : {5, 6, 7, 8})
    EXPECT_TRUE(drawn(id)) << "#" << id << " runs or fails at a tick of the drawing";
  for (int id : {9, 10, 11})
    EXPECT_TRUE(drawn(id)) << "#" << id << ": goal #9 is not ticked at the second tick";

  std::istringstream again(finished_goals_trace());
  const std::string unfolded = page_data(replay_page(again, "goals.jsonl", fake_three(), nullptr,
                                                     {.fold_finished = false}))["trees"][0]["svg"];
  EXPECT_THAT(unfolded, ::testing::Not(HasSubstr("✓")));
  EXPECT_THAT(unfolded, HasSubstr("<title>n3</title>"));
}

// The bytes of standard base64 text.
std::vector<unsigned char> unbase64(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<std::uint32_t>(digits.find(c));
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<unsigned char>((bits >> count) & 0xFF));
    }
  }
  return out;
}

// A trace of pabt_mobile7 with two links posed: the gripper (a mesh in its URDF) and a frame
// of the URDF that has no <visual>.
std::string mobile7_trace(const std::string& robot = "pabt_mobile7") {
  const std::string box =
      "{\"shape\":{\"type\":\"box\",\"size\":[0.05,0.05,0.05]},\"origin\":[0,0,0,0,0,0,1]}";
  return "{\"type\":\"start\",\"scenario\":\"m7\",\"seed\":1,\"tick_hz\":10}\n"
         "{\"type\":\"scene\",\"floor\":{},\"robot\":{\"name\":\"" +
         robot +
         "\",\"links\":["
         "{\"name\":\"gripper_link\",\"parent\":\"\",\"arm\":\"arm\",\"collisions\":[" +
         box +
         "]},"
         "{\"name\":\"gripper_grasping_frame\",\"parent\":\"\",\"arm\":\"arm\",\"collisions\":[" +
         box +
         "]}],\"arms\":[]}}\n"
         "{\"type\":\"poses\",\"t\":0,\"objects\":[]}\n"
         "{\"type\":\"end\",\"t\":0.1,\"outcome\":\"goal_reached\"}\n";
}

world::RobotVisuals mobile7_visuals() {
  const std::filesystem::path robot =
      std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots/pabt_mobile7";
  return world::load_robot_visuals(robot / "urdf/pabt_mobile7.urdf", {{"pabt_mobile7", robot}});
}

TEST(ReplayPage, AMeshLinkIsDrawnFromItsVisualMeshEmbeddedOnce) {
  const world::RobotVisuals visuals = mobile7_visuals();
  ASSERT_TRUE(visuals.problems.empty()) << visuals.problems.front();
  const world::TriangleMesh& gripper = *visuals.links.at("gripper_link").at(0).mesh;
  std::istringstream trace(mobile7_trace());
  PageStats stats;
  const nlohmann::json data =
      page_data(replay_page(trace, "m7.jsonl", fake_three(), &stats, {.visuals = visuals}));
  const nlohmann::json& links = data["scene"]["robot"]["links"];
  ASSERT_TRUE(links[0].contains("visuals"));
  const nlohmann::json& v = links[0]["visuals"][0];
  EXPECT_EQ(v["shape"]["type"], "mesh");
  EXPECT_EQ(v["origin"], nlohmann::json::parse("[0,0,0,0,0,0,1]"));
  EXPECT_EQ(v["color"].size(), 4u) << "the URDF's material";
  EXPECT_FALSE(links[1].contains("visuals")) << "no <visual>: drawn from its collision box";
  EXPECT_EQ(links[1]["collisions"].size(), 1u);
  EXPECT_EQ(stats.visual_links, 1u);
  ASSERT_EQ(data["meshes"].size(), 1u) << "only the meshes of links the trace poses";

  // Every vertex of the visual mesh, back from its 16-bit positions within half a step.
  const nlohmann::json& m = data["meshes"][v["shape"]["mesh"].get<std::size_t>()];
  ASSERT_LE(gripper.triangles.size(), kMaxPageMeshTriangles);
  EXPECT_EQ(m["vertices"], gripper.vertices.size());
  EXPECT_EQ(m["triangles"], gripper.triangles.size());
  EXPECT_EQ(stats.mesh_triangles, gripper.triangles.size());
  const std::vector<unsigned char> bytes = unbase64(m["positions"]);
  ASSERT_EQ(bytes.size(), 6 * gripper.vertices.size());
  for (std::size_t i = 0; i < gripper.vertices.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      const std::size_t at = 2 * (3 * i + static_cast<std::size_t>(a));
      const double q = bytes[at] | (bytes[at + 1] << 8);
      const double step = m["step"][a];
      EXPECT_NEAR(m["min"][a].get<double>() + step * q, gripper.vertices[i][a], step / 2 + 1e-9);
    }
  }
  EXPECT_EQ(unbase64(m["indices"]).size(), 3 * 2 * gripper.triangles.size()) << "16-bit indices";

  // Visuals of another robot are not drawn on this one.
  std::istringstream other(mobile7_trace("single_arm"));
  PageStats other_stats;
  const nlohmann::json plain =
      page_data(replay_page(other, "m7.jsonl", fake_three(), &other_stats, {.visuals = visuals}));
  EXPECT_FALSE(plain["scene"]["robot"]["links"][0].contains("visuals"));
  EXPECT_TRUE(plain["meshes"].empty());
  ASSERT_EQ(other_stats.notes.size(), 1u);
  EXPECT_THAT(other_stats.notes[0], HasSubstr("drawn from collision shapes"));
}

TEST(ReplayPage, MeshesPastTheCapAreDecimated) {
  // A 200 x 100 grid of quads folded into a tube: 40 000 triangles.
  world::TriangleMesh tube;
  const int around = 200, along = 100;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double a = 2 * 3.141592653589793 * i / around;
      tube.vertices.emplace_back(0.1 * std::cos(a), 0.1 * std::sin(a), 0.5 * j / along);
    }
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      const int p = j * around + i, q = j * around + (i + 1) % around;
      tube.triangles.push_back({p, q, q + around});
      tube.triangles.push_back({p, q + around, p + around});
    }
  const CompactMesh m = compact_mesh(tube, 4000);
  EXPECT_TRUE(m.decimated);
  EXPECT_EQ(m.source_triangles, 40000u);
  EXPECT_LE(m.indices.size() / 3, 4000u);
  EXPECT_GE(m.indices.size() / 3, 1000u) << "as fine a grid as fits";
  for (int a = 0; a < 3; ++a)  // the decimated tube still spans the tube's box
    EXPECT_NEAR(65535 * m.step[a], a == 2 ? 0.5 : 0.2, 0.02);
  const CompactMesh small = compact_mesh(tube, 50000);
  EXPECT_FALSE(small.decimated);
  EXPECT_EQ(small.indices.size(), 3 * tube.triangles.size());
}

TEST(ReplayPage, NodesAreFilledWithTheSnapshotsColours) {
  std::istringstream trace(wide_tree_trace());
  const nlohmann::json fills = page_data(replay_page(trace, "wide.jsonl", fake_three()))["fills"];
  EXPECT_EQ(fills["R"], bt::status_fill_colour(bt::Status::Running));
  EXPECT_EQ(fills["S"], bt::status_fill_colour(bt::Status::Success));
  EXPECT_EQ(fills["F"], bt::status_fill_colour(bt::Status::Failure));
  EXPECT_EQ(fills["idle"], bt::status_fill_colour(bt::Status::Idle));
}

TEST(ReplayPage, ReferencesNothingOutsideTheFile) {
  testing::TempDir dir("replay_offline");
  std::istringstream trace(pick_and_place_trace(dir));
  std::string page = replay_page(trace, "trace.jsonl", fake_three());
  // Leave out three.js's own text (its comments cite web pages), then look for URLs: only the
  // XML namespaces of the inlined SVG may remain, which a browser never fetches.
  for (const std::string& s : {fake_three().three, fake_three().orbit_controls}) {
    const std::size_t at = page.find(s);
    ASSERT_NE(at, std::string::npos);
    page.erase(at, s.size());
  }
  const std::regex url(R"(https?://[^"'\\\s<>)]*)");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), url); it != std::sregex_iterator();
       ++it) {
    EXPECT_THAT(it->str(),
                ::testing::AnyOf("http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"));
  }
  EXPECT_EQ(page.find(" src="), std::string::npos) << "no external script or image";
}

TEST(ReplayPage, TheRealThreeJsIsInlinedWhenInstalled) {
  ThreeJs three;
  try {
    three = load_three();
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << e.what();
  }
  EXPECT_THAT(three.three, HasSubstr("REVISION"));
  EXPECT_THAT(three.orbit_controls, HasSubstr("OrbitControls"));
  EXPECT_EQ(three.three.find("</script"), std::string::npos) << "safe to inline in <script>";
}

TEST(ReplayPage, MissingThreeJsSaysWhichPackageInstallsIt) {
  try {
    load_three("/nonexistent/three");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/three/three.min.js"));
    EXPECT_THAT(e.what(), HasSubstr("libjs-three"));
  }
}

TEST(ReplayPage, BadTracesAreRefusedWithTheirLine) {
  const auto error_of = [](const std::string& text) {
    std::istringstream in(text);
    try {
      replay_page(in, "t.jsonl", fake_three());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(
      error_of("{\"type\":\"start\",\"scenario\":\"s\",\"seed\":1,\"tick_hz\":10}\nnot json\n"),
      ::testing::StartsWith("t.jsonl:2: not a JSON line of a trace"));
  EXPECT_THAT(error_of("{\"type\":\"start\",\"scenario\":\"s\",\"seed\":1,\"tick_hz\":10}\n"),
              ::testing::StartsWith("t.jsonl:1: the trace has no scene and poses"));
  EXPECT_THAT(error_of("{\"t\":1}\n"), ::testing::StartsWith("t.jsonl:1: a trace line needs"));
  EXPECT_THAT(error_of("{\"type\":\"tick\",\"t\":0}\n"),
              ::testing::StartsWith("t.jsonl:1: a tick line without a field"));
  EXPECT_THAT(error_of(""), ::testing::StartsWith("t.jsonl:1: not a pabt trace"));
  EXPECT_THAT(error_of("{\"type\":\"tree\",\"t\":0,\"nodes\":[[0,null,\"Blob\",\"b\"]]}\n"),
              ::testing::StartsWith("t.jsonl:1: unknown node kind 'Blob'"));
}

}  // namespace
}  // namespace pabt::executive::replay
