// The BehaviorTree.CPP XML of every library scenario: the final tree after a run has the
// structure BT.CPP 4.10 requires (tests/support/btcpp_structure.hpp), and export → import →
// export is byte-identical: through the domain (leaves bound to its predicates and templates,
// as a `tree:` file is read) for the initial trees and for final trees whose actions bind at
// the start, and through the structure-only reader for every final tree.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bt/xml_export.hpp"
#include "bt/xml_import.hpp"
#include "executive/executive.hpp"
#include "executive/scenario_loader.hpp"
#include "scenario_test_support.hpp"
#include "tests/support/btcpp_structure.hpp"

namespace pabt::executive {
namespace {

std::vector<std::string> library() {
  std::vector<std::string> names;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(PABT_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Scenario scenario(const std::string& name) {
  return load_scenario(std::filesystem::path(PABT_SOURCE_DIR) / "scenarios" / (name + ".yaml"),
                       testing::library_options());
}

// Reads `xml` back without a domain: leaves as the file's model declares them.
std::string structural_round_trip(const std::string& xml, const std::string& tree_id) {
  bt::Tree tree;
  tree.set_root(bt::read_btcpp_xml(tree, xml, [&](const bt::XmlLeaf& l) -> bt::Leaf& {
    bt::Leaf& leaf = l.declared_as == "Action" ? static_cast<bt::Leaf&>(tree.action(l.name, {}))
                                               : tree.condition(l.name, [] { return true; });
    tree.set_model(leaf, l.model);
    return leaf;
  }));
  return bt::to_btcpp_xml(tree, {.tree_id = tree_id});
}

// Reads `xml` back through the domain, as a scenario's `tree:` file: a fresh run of `s` with
// the file as its tree and no goals of its own, so that its initial tree is the file's.
std::string domain_round_trip(Scenario s, const std::string& xml) {
  s.goals.clear();
  s.safety.clear();
  s.tree = TreeFileSpec{s.file.parent_path() / "exported.xml", xml, {s.file, 1, 1}};
  Executive exec(s);
  return bt::to_btcpp_xml(exec.tree(), {.tree_id = s.name});
}

class LibraryExport : public ::testing::TestWithParam<std::string> {};

TEST_P(LibraryExport, InitialTreeRoundTripsThroughTheDomain) {
  const Scenario s = scenario(GetParam());
  const std::string xml = bt::to_btcpp_xml(Executive(s).tree(), {.tree_id = s.name});
  EXPECT_EQ(test::btcpp_structure_problem(xml), std::nullopt) << xml;
  EXPECT_EQ(domain_round_trip(s, xml), xml);
}

TEST_P(LibraryExport, FinalTreeHasBtcppStructureAndRoundTrips) {
  const Scenario s = scenario(GetParam());
  Executive exec(s);
  exec.run();
  const std::string xml = bt::to_btcpp_xml(exec.tree(), {.tree_id = s.name});
  EXPECT_EQ(test::btcpp_structure_problem(xml), std::nullopt) << xml;
  EXPECT_EQ(structural_round_trip(xml, s.name), xml);
  // Leaves are compact and carry their arguments: no explicit <Condition ID=...> remains.
  const std::size_t nodes = xml.find('>', xml.find("<BehaviorTree ")) + 1;
  EXPECT_THAT(xml.substr(nodes, xml.find("<TreeNodesModel>") - nodes),
              ::testing::Not(::testing::HasSubstr(" ID=")));
}

// The final trees whose actions bind in the world as it is at the start: every action's
// arguments name objects, regions and the places the file's own actions bind (a Place binds
// `bin#1` for the MoveTo before it). A tree that pushed a ball aside or carried a blocker away
// does not: its blocker is where the run found it, not where the next run starts.
TEST(LibraryExport, FinalTreesRoundTripThroughTheDomain) {
  for (const std::string name : {"example_1_1", "grasp_failure", "slip", "battery_safety"}) {
    const Scenario s = scenario(name);
    Executive exec(s);
    exec.run();
    const std::string xml = bt::to_btcpp_xml(exec.tree(), {.tree_id = s.name});
    EXPECT_EQ(domain_round_trip(s, xml), xml) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, LibraryExport, ::testing::ValuesIn(library()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pabt::executive
