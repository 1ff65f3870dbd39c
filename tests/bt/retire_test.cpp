// A retired action (its attempts used up) is never started again: a tick that reaches it gets
// FAILURE at once, so its Fallback moves on to the next child.

#include <gtest/gtest.h>

#include "bt/fallback.hpp"
#include "bt/tree.hpp"

namespace pabt::bt {
namespace {

TEST(Retire, ARetiredActionFailsAtOnceAndIsNeverStarted) {
  Tree tree;
  int wait_starts = 0, other_starts = 0;
  Action& wait = tree.action("WaitUntilClear(door)", {.start = [&] {
                               ++wait_starts;
                               return Status::Failure;
                             }});
  Action& other = tree.action("PushAside(box)", {.start = [&] {
                                ++other_starts;
                                return Status::Running;
                              }});
  auto& root = tree.create<Fallback>("clear", {&wait, &other});
  tree.set_root(root);
  EXPECT_EQ(tree.tick(), Status::Running);  // the start is queued, then fails
  EXPECT_EQ(tree.tick(), Status::Running);  // its failure is reported, PushAside is queued
  EXPECT_EQ(wait_starts, 1);
  tree.halt();
  EXPECT_FALSE(wait.retired());
  wait.retire();
  EXPECT_TRUE(wait.retired());
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(tree.tick(), Status::Running);
  EXPECT_EQ(wait_starts, 1) << "never started again";
  EXPECT_EQ(other_starts, 2);
  EXPECT_EQ(wait.status(), Status::Failure);
}

}  // namespace
}  // namespace pabt::bt
