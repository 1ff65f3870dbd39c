// Reading BehaviorTree.CPP v4 XML back: the exported tree round-trips byte for byte, node kinds
// come back by semantics (the PPA fallback included), and what pabt cannot run is refused
// with its line and column.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/sequence.hpp"
#include "bt/xml_export.hpp"
#include "bt/xml_import.hpp"
#include "every_kind.hpp"
#include "tests/support/btcpp_structure.hpp"

namespace pabt::bt {
namespace {

using ::testing::HasSubstr;

// Leaves as the file declares them, with the file's model: what a domain-free reader can do.
Leaf& structural_leaf(Tree& tree, const XmlLeaf& leaf) {
  Leaf* made = nullptr;
  if (leaf.declared_as == "Action") {
    made = &tree.action(leaf.name, {});
  } else {
    made = &tree.condition(leaf.name, [] { return true; });
  }
  tree.set_model(*made, leaf.model);
  return *made;
}

Node& read(Tree& tree, const std::string& xml) {
  return read_btcpp_xml(tree, xml,
                        [&](const XmlLeaf& l) -> Leaf& { return structural_leaf(tree, l); });
}

XmlError error_of(const std::string& xml) {
  Tree tree;
  try {
    read(tree, xml);
  } catch (const XmlError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << xml;
  return {};
}

std::string document(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"T\">\n" + body +
         "\n  </BehaviorTree>\n</root>\n";
}

TEST(XmlImport, ExportImportExportIsByteIdentical) {
  Tree original;
  build_every_kind(original);
  const std::string first = to_btcpp_xml(original);
  Tree copy;
  copy.set_root(read(copy, first));
  EXPECT_EQ(to_btcpp_xml(copy), first);
}

TEST(XmlImport, NodeKindsComeBackBySemantics) {
  Tree original;
  build_every_kind(original);
  Tree copy;
  copy.set_root(read(copy, to_btcpp_xml(original)));
  std::vector<NodeKind> a, b;
  const auto kinds = [](const Node& n, std::vector<NodeKind>& out, auto& self) -> void {
    out.push_back(n.kind());
    for (const Node* c : n.children())
      self(*c, out, self);
  };
  kinds(*original.root(), a, kinds);
  kinds(*copy.root(), b, kinds);
  EXPECT_EQ(a, b);
  EXPECT_EQ(copy.find_by_name("holding(cube)").front()->kind(), NodeKind::PpaFallback);
  const auto& pick = static_cast<const Leaf&>(*copy.find_by_name("Pick(cube)").back());
  EXPECT_EQ(pick.kind(), NodeKind::Action);
  EXPECT_EQ(pick.model(), (LeafModel{"Pick", {{"object", "cube", "object"}}}));
}

// `not door_open(d)` under a Sequence: a negated condition, as the planner makes one.
void build_negated(Tree& tree) {
  auto& root = tree.create<Sequence>("goals");
  auto& closed = tree.condition("not door_open(d)", [] { return true; });
  tree.set_model(closed, {"door_open", {{"door", "d", "door"}}, true});
  root.add_child(closed);
  tree.set_root(root);
}

TEST(XmlImport, ANegatedConditionIsWrittenUnderAnInverterAndReadBackAsOne) {
  Tree original;
  build_negated(original);
  const std::string xml = to_btcpp_xml(original);
  EXPECT_THAT(xml, HasSubstr("<ReactiveSequence name=\"goals\">\n"
                             "      <Inverter name=\"not door_open(d)\">\n"
                             "        <door_open name=\"door_open\" door=\"d\"/>\n"
                             "      </Inverter>\n"));
  EXPECT_THAT(xml, HasSubstr("<Condition ID=\"door_open\">"));
  EXPECT_EQ(test::btcpp_structure_problem(xml), std::nullopt) << xml;

  // A reader that knows negated conditions folds the pair back into one.
  Tree folded;
  folded.set_root(read_btcpp_xml(folded, xml, [&](const XmlLeaf& l) -> Leaf& {
    auto& c =
        folded.condition(l.inverter != nullptr ? l.inverter_name : l.name, [] { return true; });
    LeafModel model = l.model;
    model.negated = l.inverter != nullptr;
    folded.set_model(c, model);
    return c;
  }));
  ASSERT_EQ(folded.root()->children().size(), 1u);
  const Node& leaf = *folded.root()->children().front();
  EXPECT_EQ(leaf.kind(), NodeKind::Condition);
  EXPECT_EQ(leaf.name(), "not door_open(d)");
  EXPECT_EQ(to_btcpp_xml(folded), xml);

  // One that does not keeps the Inverter, which ticks the same; the file is the same again.
  Tree structural;
  structural.set_root(read(structural, xml));
  EXPECT_EQ(structural.root()->children().front()->kind(), NodeKind::Inverter);
  EXPECT_EQ(to_btcpp_xml(structural), xml);
}

TEST(XmlImport, AnInverterOverAnythingButALeafStaysAnInverter) {
  Tree tree;
  tree.set_root(
      read(tree, document("    <Inverter name=\"i\"><Sequence><A/></Sequence></Inverter>")));
  EXPECT_EQ(tree.root()->kind(), NodeKind::Inverter);
  EXPECT_EQ(tree.root()->children().front()->kind(), NodeKind::SequenceWithMemory);
}

TEST(XmlImport, AHandWrittenReactiveFallbackOverAFallbackIsNoPpaFallback) {
  Tree tree;
  Node& root = read(tree, document(R"(    <ReactiveFallback name="f">
      <A/>
      <Fallback name="other"><B/><C/></Fallback>
    </ReactiveFallback>)"));
  EXPECT_EQ(root.kind(), NodeKind::Fallback);
  EXPECT_EQ(root.children()[1]->kind(), NodeKind::FallbackWithMemory);
  EXPECT_EQ(root.children()[0]->name(), "A");  // no name attribute: the ID, as in BT.CPP
}

TEST(XmlImport, ExplicitLeavesAreReadToo) {
  Tree tree;
  Node& root =
      read(tree, document(R"(<Sequence><Action ID="Go" name="go" to="door"/></Sequence>)"));
  const auto& go = static_cast<const Leaf&>(*root.children()[0]);
  EXPECT_EQ(go.kind(), NodeKind::Action);
  EXPECT_EQ(go.type_id(), "Go");
  EXPECT_EQ(go.model().ports.at(0).value, "door");
}

TEST(XmlImport, ErrorsSayLineAndColumn) {
  XmlError e = error_of(document("    <Timeout name=\"t\" msecs=\"5\"><A/></Timeout>"));
  EXPECT_EQ(e.at.line, 4);
  EXPECT_EQ(e.at.column, 23);
  EXPECT_THAT(e.message, HasSubstr("no port 'msecs'"));

  e = error_of(document("    <Timeout><A/></Timeout>"));
  EXPECT_EQ(e.at.line, 4);
  EXPECT_EQ(e.at.column, 6);
  EXPECT_THAT(e.message, HasSubstr("needs the port 'msec'"));

  e = error_of(document("    <Sequence>\n      <A>\n    </Sequence>"));
  EXPECT_EQ(e.at.line, 6);
  EXPECT_THAT(e.message, HasSubstr("</Sequence> closes <A>"));

  e = error_of(document("    <Inverter><A/><B/></Inverter>"));
  EXPECT_THAT(e.message, HasSubstr("exactly one child"));

  e = error_of(
      document("    <Parallel success_count=\"1\" failure_count=\"1\"><A/><B/></Parallel>"));
  EXPECT_THAT(e.message, HasSubstr("failure_count must be 2"));

  e = error_of("<root BTCPP_format=\"3\"><BehaviorTree ID=\"T\"><A/></BehaviorTree></root>");
  EXPECT_EQ(e.at.column, 7);
  EXPECT_THAT(e.message, HasSubstr("only version 4"));

  e = error_of(document("    <A name=\"x &amp y\"/>"));
  EXPECT_THAT(e.message, HasSubstr("a bare '&'"));
}

TEST(XmlImport, BuiltInsWithOtherSemanticsAreRefused) {
  EXPECT_THAT(
      error_of(document("<RetryUntilSuccessful num_attempts=\"3\"><A/></RetryUntilSuccessful>"))
          .message,
      HasSubstr("MaxTries"));
  EXPECT_THAT(error_of(document("<SequenceWithMemory><A/></SequenceWithMemory>")).message,
              HasSubstr("keeps its place after a failure"));
  EXPECT_THAT(error_of(document("<SubTree ID=\"X\"/>")).message, HasSubstr("not supported"));
}

TEST(XmlImport, MainTreeIsChosen) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="B">
  <BehaviorTree ID="A"><X/></BehaviorTree>
  <BehaviorTree ID="B"><Y/></BehaviorTree>
</root>)";
  Tree tree;
  EXPECT_EQ(read(tree, xml).name(), "Y");
  EXPECT_THAT(error_of(R"(<root BTCPP_format="4"><BehaviorTree ID="A"><X/></BehaviorTree>
<BehaviorTree ID="B"><Y/></BehaviorTree></root>)")
                  .message,
              HasSubstr("no main_tree_to_execute"));
}

}  // namespace
}  // namespace pabt::bt
