#pragma once

// Literals as the manipulation domain's templates write them, shared by the files that define
// templates.

#include <string>
#include <utility>
#include <vector>

#include "planner/literal.hpp"
#include "planner/manipulation/manipulation_context.hpp"

namespace pabt::planner::manipulation {

inline Literal lit(std::string predicate, std::vector<std::string> args = {}) {
  return Literal{std::move(predicate), std::move(args)};
}

/// With more than one arm, an object that one hand holds is out of the other hands' reach: a
/// grasp needs `not_held(object)`, which nothing achieves (a hand-over would be a plan of its
/// own), so an arm's Pick alternatives fail at once, before their MoveTo, while the other hand
/// holds the object, and the fallback moves on to that hand's alternative instead of driving
/// the robot (and the held object) to where the empty hand "reaches" it. Pick makes the literal
/// false and every release (Place, PutDown, MoveAside, MakeRoom) true again, so the replanning
/// baseline's search sees it too. With one arm, `holding(arm, object)` failing already says
/// that no hand holds the object: the literal is left out and the single-arm domain stays as
/// it was.
inline bool objects_pass_between_hands(ManipulationContext& ctx) {
  return ctx.sim().robot().arms().size() > 1;
}

/// The adds of an action that lets go of `object`: `adds`, and `not_held(object)` where that
/// literal is part of the domain.
inline std::vector<Literal> released(ManipulationContext& ctx, const std::string& object,
                                     std::vector<Literal> adds) {
  if (objects_pass_between_hands(ctx)) adds.push_back(lit("not_held", {object}));
  return adds;
}

}  // namespace pabt::planner::manipulation
