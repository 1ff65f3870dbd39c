// Editing a live tree: replace in place, move left, move to the parent's level, find by id and
// name. Edits keep ids stable, halt what they detach if it was running, and keep memory nodes
// resuming the same child.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/fallback.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/sequence.hpp"
#include "test_support.hpp"

namespace pabt::bt {
namespace {

using ::testing::ElementsAre;
using testing::ScriptedAction;

std::vector<std::string> child_names(const Node& n) {
  std::vector<std::string> out;
  for (const Node* c : n.children())
    out.emplace_back(c->name());
  return out;
}

struct EditFixture : ::testing::Test {
  Tree tree;
  testing::Facts facts;
  std::vector<std::string> log;
  std::vector<std::unique_ptr<ScriptedAction>> owner;

  struct RunningSubtree {
    ScriptedAction& act;
    Sequence& sub;
  };
  // `root = Sequence(c, sub = Sequence(act))`, ticked once with c true: act is RUNNING.
  RunningSubtree start_running_subtree() {
    auto& act = ScriptedAction::add(tree, "act", log, owner);
    auto& sub = tree.create<Sequence>("sub", {act.node});
    auto& root = tree.create<Sequence>("root", {&facts.add(tree, "c"), &sub});
    tree.set_root(root);
    facts["c"] = true;
    tree.tick();
    return {act, sub};
  }
};

TEST_F(EditFixture, IdsAreSequentialStableAndFindable) {
  auto& a = facts.add(tree, "a");
  auto& b = facts.add(tree, "b");
  auto& seq = tree.create<Sequence>("seq", {&a, &b});
  tree.set_root(seq);
  EXPECT_EQ(a.id(), 0u);
  EXPECT_EQ(b.id(), 1u);
  EXPECT_EQ(seq.id(), 2u);
  EXPECT_EQ(tree.find(1), &b);
  EXPECT_EQ(tree.find(99), nullptr);
  EXPECT_THAT(tree.find_by_name("b"), ElementsAre(&b));
  EXPECT_TRUE(tree.find_by_name("zzz").empty());
  EXPECT_EQ(tree.size(), 3u);
  tree.move_left(b);
  EXPECT_EQ(b.id(), 1u);
  EXPECT_EQ(tree.find(1), &b);
}

TEST_F(EditFixture, ReplaceAConditionInPlaceByAPpaSubtreeAroundIt) {
  // PA-BT's expansion: the failing condition is wrapped in place.
  auto& g1 = facts.add(tree, "g1");
  auto& g2 = facts.add(tree, "g2");
  auto& root = tree.create<Sequence>("goals", {&g1, &g2});
  tree.set_root(root);
  EXPECT_EQ(tree.tick(), Status::Failure);

  const auto slot = tree.detach(g1);
  EXPECT_EQ(slot.parent, &root);
  EXPECT_EQ(slot.index, 0u);
  auto& act = ScriptedAction::add(tree, "achieve g1", log, owner);
  auto& ppa = tree.create<PpaFallback>("g1?", {&g1, &tree.create<Sequence>("alt", {act.node})});
  tree.attach(ppa, slot);

  EXPECT_THAT(child_names(root), ElementsAre("g1?", "g2"));
  EXPECT_EQ(g1.parent(), &ppa);
  EXPECT_EQ(g1.id(), 0u);
  EXPECT_EQ(tree.tick(), Status::Running);
  EXPECT_THAT(log, ElementsAre("started achieve g1"));
}

TEST_F(EditFixture, ReplaceHaltsTheRunningNodeItDetaches) {
  auto& old_act = ScriptedAction::add(tree, "old", log, owner);
  auto& new_act = ScriptedAction::add(tree, "new", log, owner);
  auto& root = tree.create<Sequence>("root", {&facts.add(tree, "c"), old_act.node});
  tree.set_root(root);
  facts["c"] = true;
  tree.tick();
  ASSERT_EQ(old_act.node->status(), Status::Running);
  tree.replace(*old_act.node, *new_act.node);
  EXPECT_THAT(log, ElementsAre("started old", "halted old"));
  EXPECT_EQ(old_act.node->parent(), nullptr);
  EXPECT_FALSE(tree.is_attached(*old_act.node));
  EXPECT_EQ(tree.find(old_act.node->id()), old_act.node) << "detached nodes stay owned";
  tree.tick();
  EXPECT_THAT(log, ElementsAre("started old", "halted old", "started new"));
}

TEST_F(EditFixture, MoveLeftAndMoveBeforeParent) {
  auto& a = facts.add(tree, "a");
  auto& b = facts.add(tree, "b");
  auto& c = facts.add(tree, "c");
  auto& inner = tree.create<Sequence>("inner", {&a, &b});
  auto& root = tree.create<Sequence>("root", {&c, &inner});
  tree.set_root(root);

  EXPECT_TRUE(tree.move_left(b));
  EXPECT_THAT(child_names(inner), ElementsAre("b", "a"));
  EXPECT_FALSE(tree.move_left(b)) << "already first";
  EXPECT_TRUE(tree.move_before_parent(b));
  EXPECT_THAT(child_names(root), ElementsAre("c", "b", "inner"));
  EXPECT_THAT(child_names(inner), ElementsAre("a"));
  EXPECT_EQ(b.parent(), &root);
  EXPECT_FALSE(tree.move_before_parent(b)) << "its parent is the root";
  EXPECT_FALSE(tree.move_left(root));
  EXPECT_EQ(tree.size(), 5u);
}

TEST_F(EditFixture, MovingARunningSubtreeKeepsItRunning) {
  auto [act, sub] = start_running_subtree();
  EXPECT_TRUE(tree.move_left(sub));
  EXPECT_EQ(act.node->status(), Status::Running);
  tree.tick();
  EXPECT_THAT(log, ElementsAre("started act"));
  EXPECT_EQ(act.ticks_running, 1);
}

TEST_F(EditFixture, WrappingARunningSubtreeKeepsItRunningAndHaltable) {
  // The planner's guard: a hoisted subtree goes into `Fallback(served, subtree)`.
  auto [act, sub] = start_running_subtree();
  ASSERT_EQ(act.node->status(), Status::Running);

  auto& guard = tree.create<Fallback>("unless served", {&facts.add(tree, "served")});
  ASSERT_TRUE(tree.wrap(sub, guard, 1));
  EXPECT_THAT(child_names(*tree.root()), ElementsAre("c", "unless served"));
  EXPECT_THAT(child_names(guard), ElementsAre("served", "sub"));
  EXPECT_EQ(guard.status(), Status::Running) << "takes the wrapped subtree's status";
  EXPECT_FALSE(tree.wrap(sub, guard, 1)) << "the wrapper is attached now";
  EXPECT_FALSE(tree.wrap(*tree.root(), tree.create<Fallback>("x"), 0)) << "the root has no slot";

  tree.tick();  // `served` fails: the subtree is resumed, not restarted
  EXPECT_THAT(log, ElementsAre("started act"));
  EXPECT_EQ(act.ticks_running, 1);
  facts["c"] = false;  // the root stops before the guard: the halt reaches the action
  tree.tick();
  EXPECT_THAT(log, ElementsAre("started act", "halted act"));
}

TEST_F(EditFixture, MemoryNodeResumesTheSameChildAcrossEdits) {
  auto& a1 = ScriptedAction::add(tree, "a1", log, owner);
  auto& a2 = ScriptedAction::add(tree, "a2", log, owner);
  auto& a3 = ScriptedAction::add(tree, "a3", log, owner);
  auto& seq = tree.create<SequenceWithMemory>("seq*", {a1.node, a2.node, a3.node});
  tree.set_root(seq);
  a1.next = Status::Success;
  tree.tick();
  tree.tick();  // a2 running
  ASSERT_EQ(seq.current_child(), 1u);

  // Insert before the running child: it keeps running (the newcomer counts as done).
  auto& extra = facts.add(tree, "extra");
  tree.attach(extra, {&seq, 0});
  EXPECT_EQ(seq.current_child(), 2u);
  // Swap the running child left: the index follows it.
  tree.move_left(*a2.node);
  EXPECT_EQ(seq.current_child(), 1u);
  EXPECT_THAT(child_names(seq), ElementsAre("extra", "a2", "a1", "a3"));
  tree.tick();
  EXPECT_EQ(a2.ticks_running, 1);
  EXPECT_THAT(log, ElementsAre("started a1", "started a2"));
}

TEST_F(EditFixture, PpaResumesTheSameAlternativeAcrossEdits) {
  auto& a1 = ScriptedAction::add(tree, "a1", log, owner);
  auto& a2 = ScriptedAction::add(tree, "a2", log, owner);
  auto& ppa = tree.create<PpaFallback>("ppa", {&facts.add(tree, "goal"), a1.node, a2.node});
  tree.set_root(ppa);
  a1.next = Status::Failure;
  tree.tick();
  tree.tick();  // a1 failed, a2 running
  ASSERT_EQ(ppa.current_child(), 2u);
  auto& a0 = ScriptedAction::add(tree, "a0", log, owner);
  tree.attach(*a0.node, {&ppa, 1});  // a new first alternative
  EXPECT_EQ(ppa.current_child(), 3u);
  tree.tick();
  EXPECT_EQ(a2.ticks_running, 1);
  EXPECT_EQ(a0.starts, 0);
}

TEST_F(EditFixture, DetachAndReattachTheRoot) {
  auto& a = facts.add(tree, "a");
  tree.set_root(a);
  const auto slot = tree.detach(a);
  EXPECT_EQ(slot.parent, nullptr);
  EXPECT_EQ(tree.root(), nullptr);
  EXPECT_EQ(tree.tick(), Status::Failure);
  auto& seq = tree.create<Sequence>("seq", {&a});
  tree.attach(seq, slot);
  EXPECT_EQ(tree.root(), &seq);
}

TEST_F(EditFixture, InvalidEditsThrow) {
  auto& a = facts.add(tree, "a");
  auto& seq = tree.create<Sequence>("seq", {&a});
  tree.set_root(seq);
  EXPECT_THROW(tree.attach(a, {&seq, 0}), std::logic_error) << "already attached";
  EXPECT_THROW(seq.add_child(a), std::logic_error);
  auto& other = tree.create<Sequence>("other");
  tree.detach(seq);
  other.add_child(seq);
  EXPECT_THROW(seq.add_child(other), std::logic_error) << "cycle";
  EXPECT_THROW(tree.erase(a), std::logic_error) << "attached below seq";
}

TEST_F(EditFixture, EditsDuringATickAreRefused) {
  Tree t;
  Node* self = nullptr;
  bool threw = false;
  auto& c = t.condition("edits", [&] {
    try {
      t.move_left(*self);
    } catch (const std::logic_error&) {
      threw = true;
    }
    return true;
  });
  self = &c;
  t.set_root(t.create<Sequence>("s", {&c}));
  t.tick();
  EXPECT_TRUE(threw);
}

TEST_F(EditFixture, EraseDestroysADetachedSubtree) {
  auto& a = facts.add(tree, "a");
  auto& seq = tree.create<Sequence>("seq", {&a});
  const NodeId a_id = a.id(), seq_id = seq.id();
  tree.erase(seq);
  EXPECT_EQ(tree.find(a_id), nullptr);
  EXPECT_EQ(tree.find(seq_id), nullptr);
  EXPECT_EQ(tree.created_count(), 2u);
  EXPECT_EQ(tree.create<Sequence>("next").id(), 2u) << "ids are never reused";
}

}  // namespace
}  // namespace pabt::bt
