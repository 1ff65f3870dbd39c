// Domain::add_predicate and add_template refuse what would fail later, at the first tick or
// never (a template that achieves nothing is never asked): the mistake is named when the
// domain is built.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "planner/domain.hpp"

namespace pabt::planner {
namespace {

std::string refusal(const std::function<void()>& build) {
  try {
    build();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

auto always_true() {
  return [](const Literal&) { return [] { return true; }; };
}

auto no_instances() {
  return [](const Literal&, std::string&) { return std::vector<ActionInstance>{}; };
}

TEST(DomainChecks, APredicateWithoutItsClosureIsRefusedWhenAdded) {
  Domain d;
  EXPECT_THAT(refusal([&] {
                d.add_predicate({"door_open", {"door"}, nullptr, "open"});
              }),
              ::testing::HasSubstr("predicate 'door_open' has no bind"));
  EXPECT_THAT(refusal([&] {
                d.add_predicate({"", {}, always_true(), ""});
              }),
              ::testing::HasSubstr("needs a name"));
  EXPECT_EQ(refusal([&] {
              d.add_predicate({"door_open", {"door"}, always_true(), "open"});
            }),
            "(accepted)");
  EXPECT_NE(d.predicate("door_open"), nullptr);
}

TEST(DomainChecks, ATemplateWithoutInstantiateOrAchievesIsRefusedWhenAdded) {
  Domain d;
  EXPECT_THAT(refusal([&] {
                d.add_template({"OpenDoor", {"door_open"}, nullptr, ""});
              }),
              ::testing::HasSubstr("'OpenDoor' has no instantiate"));
  EXPECT_THAT(refusal([&] {
                d.add_template({"OpenDoor", {}, no_instances(), ""});
              }),
              ::testing::HasSubstr("'OpenDoor' achieves nothing"));
  EXPECT_EQ(refusal([&] {
              d.add_template({"OpenDoor", {"door_open"}, no_instances(), ""});
            }),
            "(accepted)");
  EXPECT_EQ(d.templates().size(), 1u);
}

}  // namespace
}  // namespace pabt::planner
