// The BT.CPP-structure checker itself: it must reject what BehaviorTree.CPP 4.10 rejects, or
// the export tests that rely on it prove nothing.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/btcpp_structure.hpp"

namespace pabt::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Optional;

std::string file(const std::string& tree, const std::string& model) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\" "
         "main_tree_to_execute=\"T\">\n<BehaviorTree ID=\"T\">\n" +
         tree + "\n</BehaviorTree>\n<TreeNodesModel>\n" + model + "\n</TreeNodesModel>\n</root>\n";
}

const std::string kModel =
    R"(<Condition ID="holding"><input_port name="arm" type="std::string"/></Condition>
<Action ID="Pick"><input_port name="arm" type="std::string"/></Action>)";

TEST(BtcppStructure, AcceptsTheCompactForm) {
  EXPECT_EQ(btcpp_structure_problem(file(R"(<ReactiveSequence name="s">
  <holding name="h" arm="left"/>
  <Timeout msec="10"><Pick arm="left" _skipIf="done"/></Timeout>
</ReactiveSequence>)",
                                         kModel)),
            std::nullopt);
}

TEST(BtcppStructure, RejectsWhatBtcppRejects) {
  // The export before the compact form: BT.CPP 4.10 says "Unknown node type: Condition".
  EXPECT_THAT(
      btcpp_structure_problem(file(
          R"(<ReactiveSequence><Condition ID="holding" name="h"/></ReactiveSequence>)", kModel)),
      Optional(HasSubstr("explicit form")));
  EXPECT_THAT(btcpp_structure_problem(file("<Sequence><Place arm=\"left\"/></Sequence>", kModel)),
              Optional(HasSubstr("neither built in nor in the model")));
  EXPECT_THAT(btcpp_structure_problem(file("<Pick arm=\"left\" hand=\"x\"/>", kModel)),
              Optional(HasSubstr("no port 'hand'")));
  EXPECT_THAT(btcpp_structure_problem(file("<Pick/>", kModel)),
              Optional(HasSubstr("lacks its port 'arm'")));
  EXPECT_THAT(btcpp_structure_problem(file("<Timeout><Pick arm=\"l\"/></Timeout>", kModel)),
              Optional(HasSubstr("lacks its port 'msec'")));
  EXPECT_THAT(btcpp_structure_problem(file("<Inverter/>", kModel)),
              Optional(HasSubstr("one child")));
  EXPECT_THAT(btcpp_structure_problem(file("<Sequence/>", kModel)),
              Optional(HasSubstr("without children")));
  EXPECT_THAT(btcpp_structure_problem(file("<Pick ID=\"Pick\" arm=\"l\"/>", kModel)),
              Optional(HasSubstr("ID attribute")));
  EXPECT_THAT(
      btcpp_structure_problem("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><AlwaysSuccess/>"
                              "</BehaviorTree></root>"),
      Optional(HasSubstr("no <TreeNodesModel>")));
  EXPECT_THAT(btcpp_structure_problem("<root><BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree>"
                                      "<TreeNodesModel/></root>"),
              Optional(HasSubstr("BTCPP_format")));
  EXPECT_THAT(btcpp_structure_problem(file("<Sequence><AlwaysSuccess/>", kModel)),
              Optional(HasSubstr("not well formed")));
  EXPECT_THAT(btcpp_structure_problem(file("<AlwaysSuccess/>", "<Action ID=\"Sequence\"/>")),
              Optional(HasSubstr("redeclares the built-in")));
}

}  // namespace
}  // namespace pabt::test
