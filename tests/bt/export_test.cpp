// DOT and BehaviorTree.CPP XML export of a tree holding every node kind, after one tick (so the
// DOT colours show statuses), against golden files in tests/bt/data/.

#include <sstream>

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
  // The notation the issue asks for, spelled out so a golden update cannot lose it: a control
  // node's symbol, then its name; the PPA fallback's name is its first child, left out.
  EXPECT_THAT(dot, HasSubstr("label=\"→ goals\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"? ball\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"→* decorated\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"?* try both\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"⇉ 2/3 watch\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"?* PPA\\n#"));
  EXPECT_THAT(dot, HasSubstr("label=\"→ Pick(cube)\\n#")) << "the action a PPA alternative runs";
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

TEST(Export, DotCaptionsNameControlNodesShortlyAndLeaveDefaultNamesOut) {
  const auto caption = [](NodeKind kind, const std::string& name, const std::string& symbol) {
    return dot_caption({.id = 1, .kind = kind, .name = name, .symbol = symbol});
  };
  EXPECT_EQ(caption(NodeKind::Sequence, "Place(cube, goal)", "→"), "→ Place(cube, goal)");
  EXPECT_EQ(caption(NodeKind::Fallback, "unless near(goal)", "?"), "? unless near(goal)");
  EXPECT_EQ(caption(NodeKind::Sequence, "Sequence", "→"), "→") << "BT.CPP XML without a name";
  EXPECT_EQ(caption(NodeKind::Fallback, "ReactiveFallback", "?"), "?");
  EXPECT_EQ(caption(NodeKind::PpaFallback, "holding(cube)", "?* PPA"), "?* PPA");
  EXPECT_EQ(caption(NodeKind::Inverter, "not", "Inverter"), "Inverter") << "name in the tooltip";
  EXPECT_EQ(caption(NodeKind::Action, "Pick(cube)", "Pick(cube)"), "Pick(cube)");
  // Long names are cut at 40 characters, on a UTF-8 character boundary.
  const std::string forty(40, 'x');
  EXPECT_EQ(caption(NodeKind::Sequence, forty, "→"), "→ " + forty);
  EXPECT_EQ(caption(NodeKind::Sequence, forty + "y", "→"), "→ " + std::string(39, 'x') + "…");
  EXPECT_EQ(caption(NodeKind::Sequence, std::string(39, 'x') + "ééé", "→"),
            "→ " + std::string(39, 'x') + "…");
}

// The DOT line of node `name` ("n12", "fold0_3"), or "" when it is not drawn.
std::string node_line(const std::string& dot, const std::string& name) {
  const auto at = dot.find("\n  " + name + " [");
  return at == std::string::npos ? std::string()
                                 : dot.substr(at + 1, dot.find('\n', at + 1) - at - 1);
}

// A Sequence of `n` conditions of which the first `succeed` hold (so child `succeed` fails and
// the rest are not ticked), ticked once.
Sequence& wide_sequence(Tree& tree, int n, int succeed) {
  std::vector<Node*> kids;
  for (int k = 0; k < n; ++k)
    kids.push_back(&tree.condition("c" + std::to_string(k), [k, succeed] { return k < succeed; }));
  auto& seq = tree.create<Sequence>("goals");
  for (Node* c : kids)
    seq.add_child(*c);
  tree.set_root(seq);
  tree.tick();
  return seq;
}

TEST(Export, DotFoldsWideNodesButNeverTheFailedChild) {
  Tree tree;
  Sequence& seq = wide_sequence(tree, 30, 19);  // c0..c18 SUCCESS, c19 FAILURE, c20.. IDLE
  DotOptions options;
  options.max_children = 5;
  options.legend = true;
  const std::string dot = to_dot(tree, options);
  const auto id = [&](int k) { return std::to_string(seq.children()[k]->id()); };
  // Four places go to the first children, one to the failed child.
  for (int k : {0, 1, 2, 3, 19})
    EXPECT_NE(node_line(dot, "n" + id(k)), "") << "c" << k;
  for (int k : {4, 18, 20, 29})
    EXPECT_EQ(node_line(dot, "n" + id(k)), "") << "c" << k;
  const std::string root = std::to_string(seq.id());
  const std::string before = node_line(dot, "fold" + root + "_4");
  const std::string after = node_line(dot, "fold" + root + "_20");
  EXPECT_THAT(before, HasSubstr("label=\"… 15 more\""));
  EXPECT_THAT(before, HasSubstr("style=\"filled,dashed\""));
  EXPECT_THAT(before, HasSubstr("tooltip=\"folded:\\nc4 #" + id(4) + " SUCCESS\\n"));
  EXPECT_THAT(before, HasSubstr("\\nc18 #" + id(18) + " SUCCESS\""));
  EXPECT_THAT(after, HasSubstr("label=\"… 10 more\""));
  EXPECT_THAT(after, HasSubstr("\\nc20 #" + id(20) + "\\n"));
  // The boxes stand where their children would, in tick order.
  const auto edge = [&](const std::string& to) {
    return dot.find("  n" + root + " -> " + to + ";");
  };
  EXPECT_LT(edge("n" + id(3)), edge("fold" + root + "_4"));
  EXPECT_LT(edge("fold" + root + "_4"), edge("n" + id(19)));
  EXPECT_LT(edge("n" + id(19)), edge("fold" + root + "_20"));
  EXPECT_THAT(dot, HasSubstr("children folded")) << "the legend says what the box is";
  // Without folding, or at the threshold, every child is drawn.
  options.max_children = 0;
  EXPECT_THAT(to_dot(tree, options), Not(HasSubstr("more\"")));
  options.max_children = 30;
  EXPECT_THAT(to_dot(tree, options), Not(HasSubstr("fold")));
  options.max_children = 29;
  EXPECT_THAT(to_dot(tree, options), HasSubstr("label=\"… 1 more\""));
}

TEST(Export, AFoldedPpaFallbackIsListedWithItsCondition) {
  Tree tree;
  auto& root = tree.create<Sequence>("goals");
  std::vector<Node*> ppas;
  for (int k = 0; k < 4; ++k) {
    auto& c = tree.condition("in_region(obj_" + std::to_string(k) + ", goal)", [] { return true; });
    ppas.push_back(&tree.create<PpaFallback>(c.name(), {&c}));
    root.add_child(*ppas.back());
  }
  tree.set_root(root);
  DotOptions options;
  options.max_children = 2;
  EXPECT_THAT(to_dot(tree, options),
              HasSubstr("\\n?* PPA in_region(obj_2, goal) #" + std::to_string(ppas[2]->id())));
}

TEST(Export, DotNeverFoldsTheRunningChildKeptNodesOrThePathToTheNewestSubtree) {
  Tree tree;
  std::vector<Node*> kids;
  for (int k = 0; k < 20; ++k)
    kids.push_back(&tree.condition("c" + std::to_string(k), [] { return true; }));
  auto& busy = tree.action("Busy", {.start = [] { return Status::Running; }});
  kids.push_back(&busy);
  auto& seq = tree.create<Sequence>("goals");
  for (Node* c : kids)
    seq.add_child(*c);
  tree.set_root(seq);
  tree.tick();
  ASSERT_EQ(busy.status(), Status::Running);
  DotOptions options;
  options.max_children = 5;  // three places taken by the running, kept and newest children
  options.keep = {kids[10]->id()};
  options.newest_subtree = kids[15]->id();
  const std::string dot = to_dot(tree, options);
  for (const Node* n : {kids[0], kids[1], kids[10], kids[15], static_cast<Node*>(&busy)})
    EXPECT_NE(node_line(dot, "n" + std::to_string(n->id())), "") << n->name();
  for (const Node* n : {kids[2], kids[9], kids[11], kids[19]})
    EXPECT_EQ(node_line(dot, "n" + std::to_string(n->id())), "") << n->name();
}

// A goal sequence of PA-BT's shape: each goal a Fallback of its condition and a Sequence
// "Act(k)" of a precondition and the action. Goal 0 holds (finished), goal 1 holds after a
// failed first alternative, goal 2 holds and is the newest subtree, goal 3's action runs.
struct Goals {
  std::vector<Node*> goals;
  Node* failed = nullptr;  // under goal 1
  Node* running = nullptr;
};

Goals goal_sequence(Tree& tree) {
  Goals g;
  auto& root = tree.create<Sequence>("goals");
  for (int k = 0; k < 4; ++k) {
    const std::string n = std::to_string(k);
    auto& holds = tree.condition("done(" + n + ")", [k] { return k < 3; });
    auto& pre = tree.condition("ready(" + n + ")", [] { return true; });
    auto& act = tree.action("Act(" + n + ")", {.start = [] { return Status::Running; }});
    auto& seq = tree.create<Sequence>("Act(" + n + ")", {&pre, &act});
    Node* first = &holds;
    if (k == 1) {  // a Fallback whose first alternative fails and whose second holds
      auto& no = tree.condition("blocked(1)", [] { return false; });
      auto& inner = tree.create<Fallback>("", {&no, &holds});
      g.failed = &no;
      first = &inner;
    }
    g.goals.push_back(&tree.create<Fallback>("done(" + n + ")", {first, &seq}));
    root.add_child(*g.goals.back());
    if (k == 3) g.running = &act;
  }
  tree.set_root(root);
  tree.tick();
  return g;
}

TEST(Export, DotFoldsFinishedSubtreesButNeverARunningOrFailedNode) {
  Tree tree;
  const Goals g = goal_sequence(tree);
  ASSERT_EQ(g.running->status(), Status::Running);
  ASSERT_EQ(g.failed->status(), Status::Failure);
  const auto id = [](const Node* n) { return "n" + std::to_string(n->id()); };
  DotOptions options;
  options.fold_finished = true;
  options.legend = true;
  options.newest_subtree = g.goals[2]->id();
  const std::string dot = to_dot(tree, options);
  // Goal 0: its Fallback, condition, Sequence, precondition and action as one box.
  const std::string done = node_line(dot, id(g.goals[0]));
  EXPECT_THAT(done, HasSubstr("label=\"✓ done(0) — 5 nodes\\n#"));
  EXPECT_THAT(done, HasSubstr("fillcolor=\"#82e0aa\""));
  EXPECT_THAT(done, HasSubstr("tooltip=\"finished, folded:\\n? done(0) #"));
  EXPECT_THAT(done, HasSubstr("\\nAct(0) #"));
  for (const Node* c : g.goals[0]->children())
    EXPECT_EQ(node_line(dot, id(c)), "") << c->name();
  // Goal 1 succeeded with a failed node inside, goal 2 is the newest, goal 3 runs: all drawn.
  EXPECT_NE(node_line(dot, id(g.failed)), "");
  EXPECT_NE(node_line(dot, id(g.goals[2]->children()[0])), "") << "the newest subtree";
  EXPECT_NE(node_line(dot, id(g.running)), "");
  EXPECT_NE(node_line(dot, id(tree.root())), "") << "the root is never folded";
  EXPECT_THAT(dot, HasSubstr("a finished subtree folded")) << "the legend says what it is";
  // A node listed in `keep` (it ran at another tick the drawing serves) keeps its subtree.
  options.keep = {g.goals[0]->children()[0]->id()};
  EXPECT_NE(node_line(to_dot(tree, options), id(g.goals[0]->children()[0])), "");
  // Off (the snapshots' default): every node drawn, nothing says "✓".
  options = {};
  EXPECT_THAT(to_dot(tree, options), Not(HasSubstr("✓")));
  EXPECT_NE(node_line(to_dot(tree, options), id(g.goals[0]->children()[0])), "");
}

TEST(Export, DotFoldsAsFinishedTheNodesListedAsSucceeded) {
  Tree tree;
  const Goals g = goal_sequence(tree);
  std::vector<DotNode> nodes = dot_nodes(tree);
  for (DotNode& n : nodes)
    n.status = Status::Idle;  // as the replay page draws them
  DotOptions options;
  options.fold_finished = true;
  std::ostringstream unlisted;
  write_dot(nodes, unlisted, options);
  EXPECT_THAT(unlisted.str(), Not(HasSubstr("✓"))) << "an IDLE root is not finished";
  options.succeeded = {g.goals[0]->id(), g.goals[3]->id()};
  options.keep = {g.running->id()};
  std::ostringstream listed;
  write_dot(nodes, listed, options);
  EXPECT_THAT(listed.str(), HasSubstr("✓ done(0) — 5 nodes"));
  EXPECT_THAT(listed.str(), Not(HasSubstr("✓ done(3)"))) << "its action is kept";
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
