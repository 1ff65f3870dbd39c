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
#include "every_kind.hpp"
#include "golden.hpp"
#include "test_support.hpp"
#include "tests/support/btcpp_structure.hpp"

namespace pabt::bt {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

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

TEST(Export, DotMarksTheSubtreeTheNewestRefinementGrewAndExplainsItInTheLegend) {
  Tree tree;
  auto& done = tree.condition("Done", [] { return false; });
  auto& other = tree.condition("Other", [] { return true; });
  auto& act = tree.action("Act", {});
  auto& grown = tree.create<Sequence>("grown", {&other, &act});
  tree.set_root(tree.create<Fallback>("root", {&done, &grown}));
  const auto line_of = [](const std::string& dot, const std::string& start) {
    const auto at = dot.find(start);
    return at == std::string::npos ? std::string() : dot.substr(at, dot.find('\n', at) - at);
  };
  DotOptions options;
  options.legend = true;
  EXPECT_THAT(to_dot(tree, options), Not(HasSubstr("#1f5fd6")));
  options.newest_subtree = grown.id();
  const std::string dot = to_dot(tree, options);
  const std::string blue = "color=\"#1f5fd6\", penwidth=2.5";
  for (const Node* n : std::vector<const Node*>{&grown, &other, &act})
    EXPECT_THAT(line_of(dot, "  n" + std::to_string(n->id()) + " [label"), HasSubstr(blue));
  for (const Node* n : std::vector<const Node*>{tree.root(), &done})
    EXPECT_THAT(line_of(dot, "  n" + std::to_string(n->id()) + " [label"), Not(HasSubstr(blue)));
  EXPECT_THAT(line_of(dot, "  n" + std::to_string(grown.id()) + " -> n"), HasSubstr("#1f5fd6"));
  EXPECT_THAT(line_of(dot, "  n" + std::to_string(tree.root()->id()) + " -> n"),
              Not(HasSubstr("#1f5fd6")));
  EXPECT_THAT(dot, HasSubstr("grown by the newest refinement"));
}

TEST(Export, XmlMatchesGolden) {
  Tree tree;
  build_every_kind(tree);
  const std::string xml = to_btcpp_xml(tree);
  pabt::testing::expect_matches_golden(xml, data("every_kind.xml"));
  EXPECT_THAT(xml, HasSubstr("<root BTCPP_format=\"4\""));
  EXPECT_THAT(xml, HasSubstr("<Parallel name=\"watch\" success_count=\"2\" failure_count=\"2\">"));
  // The compact form, arguments as ports, declared in the model.
  EXPECT_THAT(xml, HasSubstr("<Pick name=\"Pick(cube)\" object=\"cube\"/>"));
  EXPECT_THAT(xml, HasSubstr("<Action ID=\"Pick\">\n      <input_port name=\"object\" "
                             "type=\"std::string\">object</input_port>"));
  EXPECT_THAT(xml, Not(HasSubstr("<Condition ID=\"holding\" name")));
  // max-N-tries is no RetryUntilSuccessful: a custom decorator, declared.
  EXPECT_THAT(xml, HasSubstr("<MaxTries name=\"tries\" max_failures=\"3\">"));
  EXPECT_THAT(xml, HasSubstr("<Decorator ID=\"MaxTries\">"));
  EXPECT_THAT(xml, HasSubstr("<Timeout name=\"limit\" msec=\"2500\">"));
  EXPECT_THAT(xml, HasSubstr("Quiet &lt;&amp;&gt; &quot;x&quot;"));
}

TEST(Export, XmlHasTheStructureBtcppRequires) {
  Tree tree;
  build_every_kind(tree);
  EXPECT_EQ(pabt::test::btcpp_structure_problem(to_btcpp_xml(tree)), std::nullopt);
}

TEST(Export, EmptyTree) {
  Tree tree;
  EXPECT_THAT(to_dot(tree), HasSubstr("digraph"));
  EXPECT_THAT(to_btcpp_xml(tree), HasSubstr("<BehaviorTree ID=\"MainTree\">"));
}

}  // namespace
}  // namespace pabt::bt
