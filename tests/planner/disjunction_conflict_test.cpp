// Conflict checks on a disjunction (the book's Remark 7.1): `any_of(a, b)` to the left of a
// new subtree is undone only when the new action makes false every alternative the tree holds
// it through (planner/conflict.hpp, `find_conflict`), not whenever it makes one false.

#include <gtest/gtest.h>

#include <memory>

#include "bt/fallback.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/sequence.hpp"
#include "planner/conflict.hpp"
#include "planner/literal_condition.hpp"
#include "strips_world.hpp"

namespace pabt::planner {
namespace {

using testing::L;

// goals: Sequence(any_of(served(tea), served(coffee)), next), each alternative either a plain
// condition or grown into a PPA subtree.
struct TeaOrCoffee : ::testing::Test {
  bt::Tree tree{[] { return 0.0; }};
  LiteralIndex literals;
  bt::Fallback* any = nullptr;
  bt::Node* next = nullptr;

  LiteralCondition& condition(const std::string& text) {
    auto& c = tree.adopt(std::make_unique<LiteralCondition>(L(text), [] { return false; }), text);
    literals.add(c);
    return c;
  }
  // `grown`: which alternatives are PPA subtrees (as after PA-BT expanded them).
  void build(bool tea_grown, bool coffee_grown) {
    auto& root = tree.create<bt::Sequence>("goals");
    any = &tree.create<bt::Fallback>("any_of(served(tea), served(coffee))");
    const std::vector<std::pair<std::string, bool>> alternatives = {
        {"served(tea)", tea_grown}, {"served(coffee)", coffee_grown}};
    for (const auto& [text, grown] : alternatives) {
      bt::Node* alternative = &condition(text);
      if (grown) {
        auto& ppa = tree.create<bt::PpaFallback>(text);
        ppa.add_child(*alternative);
        alternative = &ppa;
      }
      any->add_child(*alternative);
    }
    literals.add_disjunction(*any);
    next = &condition("door_closed");
    root.add_child(*any);
    root.add_child(*next);
    tree.set_root(root);
  }
  std::optional<ConflictReport> conflict(std::vector<Literal> deletes,
                                         std::vector<Literal> adds = {}) {
    return find_conflict(*next, {{"Act", std::move(adds), std::move(deletes)}}, literals);
  }
};

TEST_F(TeaOrCoffee, HeldThroughTheWorldItIsUndoneOnlyWhenEveryAlternativeIs) {
  build(false, false);
  EXPECT_FALSE(conflict({L("served(tea)")}));
  EXPECT_FALSE(conflict({L("served(coffee)")}));
  const auto c = conflict({L("served(*)")});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->action, "Act");
  EXPECT_EQ(c->deleted, "any_of(served(tea), served(coffee))");
  EXPECT_EQ(c->blocked_by, any->id());
}

TEST_F(TeaOrCoffee, HeldThroughTheAlternativeTheTreeGrewLast) {
  // Tea was grown first and failed; the coffee's subtree is what achieves the goal.
  build(true, true);
  EXPECT_TRUE(conflict({L("served(coffee)")}));
  EXPECT_FALSE(conflict({L("served(tea)")}));
}

TEST_F(TeaOrCoffee, AnActionThatMakesAnotherAlternativeTrueDoesNotUndoIt) {
  build(false, true);
  EXPECT_FALSE(conflict({L("served(coffee)")}, {L("served(tea)")}));
}

}  // namespace
}  // namespace pabt::planner
