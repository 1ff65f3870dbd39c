// The PPA fallback PA-BT grows (docs/architecture.md step 3): the condition is re-ticked every tick
// and halts the running alternative when it holds; alternatives have memory (the running one
// is resumed, failed ones are skipped until the node returns SUCCESS or FAILURE or is halted).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "bt/fallback.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/sequence.hpp"
#include "test_support.hpp"

namespace pabt::bt {
namespace {

using ::testing::ElementsAre;
using testing::ScriptedAction;

constexpr Status S = Status::Success, F = Status::Failure, R = Status::Running;

struct PpaFixture : ::testing::Test {
  Tree tree;
  testing::Facts facts;
  testing::Recorder rec;
  std::vector<std::string> log;
  std::vector<std::unique_ptr<ScriptedAction>> owner;
  ScriptedAction* push = nullptr;
  ScriptedAction* detour = nullptr;
  PpaFallback* ppa = nullptr;

  // path_clear ← PPA( path_clear, →(near sphere, Push), →(Detour) )
  void SetUp() override {
    push = &ScriptedAction::add(tree, "Push", log, owner);
    detour = &ScriptedAction::add(tree, "Detour", log, owner);
    auto& alt1 = tree.create<Sequence>("alt push", {&facts.add(tree, "near sphere"), push->node});
    auto& alt2 = tree.create<Sequence>("alt detour", {detour->node});
    ppa = &tree.create<PpaFallback>("clear", {&facts.add(tree, "path clear"), &alt1, &alt2});
    tree.set_root(*ppa);
    tree.add_observer(rec);
    facts["near sphere"] = true;
  }
};

TEST_F(PpaFixture, ConditionHoldingSkipsEverything) {
  facts["path clear"] = true;
  EXPECT_EQ(tree.tick(), S);
  EXPECT_THAT(rec.take(), ElementsAre("path clear=SUCCESS", "clear=SUCCESS"));
}

TEST_F(PpaFixture, ConditionIsReTickedEveryTickAndHaltsTheRunningAlternative) {
  tree.tick();
  tree.tick();
  ASSERT_EQ(push->node->status(), R);
  rec.take();
  facts["path clear"] = true;  // the sphere left the path by itself
  EXPECT_EQ(tree.tick(), S);
  EXPECT_THAT(rec.take(),
              ElementsAre("path clear=SUCCESS", "halt Push", "halt alt push", "clear=SUCCESS"));
  EXPECT_THAT(log, ElementsAre("started Push", "halted Push"));
}

TEST_F(PpaFixture, FailedAlternativeIsSkippedAndTheNextTakesOver) {
  push->next = F;
  tree.tick();  // Push queued
  tree.tick();  // Push failed at start; Detour queued
  EXPECT_EQ(ppa->current_child(), 2u);
  push->next = S;
  tree.tick();
  tree.tick();
  EXPECT_EQ(push->starts, 1) << "a failed alternative must not be retried at once";
  EXPECT_EQ(detour->starts, 1);
}

TEST_F(PpaFixture, AlternativeFailingAfterAPreconditionFlipIsNotRetried) {
  // The running alternative fails because its precondition stops holding: memory moves on.
  tree.tick();
  tree.tick();
  facts["near sphere"] = false;
  EXPECT_EQ(tree.tick(), R);  // alt push fails, Detour queued in the same tick
  EXPECT_THAT(log, ElementsAre("started Push", "halted Push", "started Detour"));
  facts["near sphere"] = true;  // alt push would work again, but memory skips it
  tree.tick();
  EXPECT_EQ(push->starts, 1);
}

TEST_F(PpaFixture, AllAlternativesFailedReturnsFailureAndClearsMemory) {
  push->next = F;
  detour->next = F;
  tree.tick();
  tree.tick();
  EXPECT_EQ(tree.tick(), F);
  EXPECT_EQ(ppa->current_child(), 1u);
  // The next activation tries from the first alternative again.
  push->next = R;
  tree.tick();
  EXPECT_EQ(push->starts, 2);
}

TEST_F(PpaFixture, HaltClearsMemory) {
  push->next = F;
  tree.tick();
  tree.tick();
  EXPECT_EQ(ppa->current_child(), 2u);
  tree.halt();
  EXPECT_EQ(ppa->current_child(), 1u);
  EXPECT_THAT(log, ElementsAre("started Push", "started Detour", "halted Detour"));
}

// The PPA fallback must behave exactly like Fallback(condition, Fallback*(alternatives…)):
// random scripts of condition values and action outcomes give identical traces.
TEST(PpaEquivalence, SameAsReactiveFallbackOverMemoryFallback) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    std::mt19937 rng(seed);
    struct Script {
      std::vector<bool> condition;
      std::vector<std::array<Status, 3>> outcome;
    } script;
    for (int t = 0; t < 60; ++t) {
      script.condition.push_back(rng() % 5 == 0);
      std::array<Status, 3> o{};
      for (auto& s : o)
        s = std::array{R, R, S, F}[rng() % 4];
      script.outcome.push_back(o);
    }
    auto run = [&](bool composite) {
      Tree tree;
      std::vector<std::string> log;
      std::vector<std::unique_ptr<ScriptedAction>> owner;
      int t = 0;
      auto& cond = tree.condition("goal", [&] { return script.condition[t]; });
      std::vector<ScriptedAction*> acts;
      for (int i = 0; i < 3; ++i)
        acts.push_back(&ScriptedAction::add(tree, "a" + std::to_string(i), log, owner));
      Node* root = nullptr;
      if (composite) {
        auto& alts =
            tree.create<FallbackWithMemory>("alts", {acts[0]->node, acts[1]->node, acts[2]->node});
        root = &tree.create<Fallback>("ppa", {&cond, &alts});
      } else {
        root =
            &tree.create<PpaFallback>("ppa", {&cond, acts[0]->node, acts[1]->node, acts[2]->node});
      }
      tree.set_root(*root);
      std::vector<std::string> trace;
      for (; t < 60; ++t) {
        for (int i = 0; i < 3; ++i)
          acts[i]->next = script.outcome[t][i];
        trace.push_back(std::string(to_string(tree.tick())));
      }
      trace.insert(trace.end(), log.begin(), log.end());
      return trace;
    };
    EXPECT_EQ(run(false), run(true)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace pabt::bt
