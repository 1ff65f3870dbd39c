#pragma once

// The domain's achievers of a literal written as text, for the manipulation domain's test
// fixtures: `why` receives the domain's reason when there are none.

#include <string>
#include <vector>

#include "planner/domain.hpp"
#include "planner/literal.hpp"

namespace pabt::planner::testing {

inline std::vector<ActionInstance> achievers_of(Domain& domain, const char* text,
                                                std::string* why = nullptr) {
  std::string w;
  auto out = domain.achievers(parse_literal(text), w);
  if (why != nullptr) *why = w;
  return out;
}

}  // namespace pabt::planner::testing
