// DOT and BehaviorTree.CPP XML export of a tree holding every node kind, after one tick (so the
// DOT colours show statuses), against golden files in tests/bt/data/.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/decorator.hpp"
#include "bt/dot_export.hpp"
#include "bt/fallback.hpp"
#include "bt/max_tries.hpp"
#include "bt/parallel.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/repeat.hpp"
#include "bt/sequence.hpp"
#include "bt/timeout.hpp"
#include "bt/xml_export.hpp"
#include "golden.hpp"
#include "test_support.hpp"

namespace pabt::bt {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A tree with every kind, in a shape a planner could have grown.
void build_every_kind(Tree& tree) {
  auto cond = [&](const char* name, bool value) -> Node& {
    return tree.condition(name, [value] { return value; });
  };
  auto act = [&](const char* name, const char* type) -> Node& {
    return tree.action(name, {.start = [] { return Status::Running; }}, type);
  };
  auto& ppa = tree.create<PpaFallback>(
      "holding(cube)",
      {&cond("holding(cube)", false),
       &tree.create<Sequence>("Pick(cube)", {&cond("near(cube)", true), &cond("hand_empty", true),
                                             &act("Pick(cube)", "Pick")}),
       &tree.create<Sequence>("Scoop(cube)", {&act("Scoop(cube)", "Scoop")})});
  auto& decorated = tree.create<SequenceWithMemory>(
      "decorated", {&tree.create<Inverter>("not", {&cond("Battery Low", false)}),
                    &tree.create<ForceSuccess>("optional", {&cond("Door Open", false)}),
                    &tree.create<MaxTries>("tries", {&cond("Grasped", true)}, std::size_t{3}),
                    &tree.create<Timeout>("limit", {&cond("Arrived", true)}, 2.5),
                    &tree.create<Repeat>("thrice", {&cond("Beeped", true)}, 3),
                    &tree.create<ForceFailure>("never", {&cond("Unused", true)})});
  auto& par = tree.create<Parallel>(
      "watch", {&cond("Safe", true), &cond("Lit", true), &cond("Quiet <&> \"x\"", true)},
      std::size_t{2});
  auto& memory_fb =
      tree.create<FallbackWithMemory>("try both", {&cond("A", false), &cond("B", true)});
  auto& root = tree.create<Sequence>(
      "goals",
      {&tree.create<Fallback>("ball", {&cond("Ball Found", true), &act("Find Ball", "FindBall")}),
       &par, &memory_fb, &decorated, &ppa});
  tree.set_root(root);
}

std::string data(const char* file) {
  return std::string(PABT_TEST_DATA_DIR) + "/" + file;
}

TEST(Export, DotMatchesGolden) {
  Tree tree([] { return 0.0; });
  build_every_kind(tree);
  tree.tick();
  const std::string dot = to_dot(tree, {.graph_name = "every_kind", .title = "after one tick"});
  pabt::testing::expect_matches_golden(dot, data("every_kind.dot"));
  // The notation the issue asks for, spelled out so a golden update cannot lose it.
  EXPECT_THAT(dot, HasSubstr("label=\"→\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"?\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"→*\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"?*\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"⇉ 2/3\\n#"));
  EXPECT_THAT(dot, HasSubstr("shape=diamond"));
  EXPECT_THAT(dot, HasSubstr("shape=ellipse"));
  EXPECT_THAT(dot, HasSubstr("peripheries=2"));
}

TEST(Export, DotColoursByLastStatus) {
  Tree tree;
  auto& c = tree.condition("Fails", [] { return false; });
  tree.set_root(c);
  EXPECT_THAT(to_dot(tree), HasSubstr("fillcolor=\"#ffffff\""));  // idle before any tick
  tree.tick();
  EXPECT_THAT(to_dot(tree), HasSubstr("fillcolor=\"#f1948a\""));  // failure
}

TEST(Export, DotLegendOnlyWhenAsked) {
  Tree tree;
  tree.set_root(tree.condition("Fails", [] { return false; }));
  EXPECT_THAT(to_dot(tree), Not(HasSubstr("legend")));
  DotOptions with_legend;
  with_legend.legend = true;
  const std::string dot = to_dot(tree, with_legend);
  EXPECT_THAT(dot, HasSubstr("subgraph cluster_legend"));
  for (const char* entry : {"RUNNING", "SUCCESS", "FAILURE", "IDLE (not ticked)", "PPA fallback"})
    EXPECT_THAT(dot, HasSubstr(entry));
}

TEST(Export, XmlMatchesGolden) {
  Tree tree;
  build_every_kind(tree);
  const std::string xml = to_btcpp_xml(tree);
  pabt::testing::expect_matches_golden(xml, data("every_kind.xml"));
  EXPECT_THAT(xml, HasSubstr("<root BTCPP_format=\"4\""));
  EXPECT_THAT(xml, HasSubstr("<Parallel name=\"watch\" success_count=\"2\" failure_count=\"2\">"));
  EXPECT_THAT(xml, HasSubstr("<Action ID=\"Pick\" name=\"Pick(cube)\"/>"));
  EXPECT_THAT(xml, HasSubstr("<Timeout name=\"limit\" msec=\"2500\">"));
  EXPECT_THAT(xml, HasSubstr("Quiet &lt;&amp;&gt; &quot;x&quot;"));
}

TEST(Export, EmptyTree) {
  Tree tree;
  EXPECT_THAT(to_dot(tree), HasSubstr("digraph"));
  EXPECT_THAT(to_btcpp_xml(tree), HasSubstr("<BehaviorTree ID=\"MainTree\">"));
}

}  // namespace
}  // namespace pabt::bt
