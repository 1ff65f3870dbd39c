#pragma once

// A tree with every node kind, for the export and import tests.

#include "bt/decorator.hpp"
#include "bt/fallback.hpp"
#include "bt/max_tries.hpp"
#include "bt/parallel.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/repeat.hpp"
#include "bt/sequence.hpp"
#include "bt/timeout.hpp"
#include "bt/tree.hpp"

namespace pabt::bt {

// A tree with every kind, in a shape a planner could have grown.
inline void build_every_kind(Tree& tree) {
  auto cond = [&](const char* name, bool value) -> Node& {
    return tree.condition(name, [value] { return value; });
  };
  auto act = [&](const char* name, const char* type) -> Node& {
    return tree.action(name, {.start = [] { return Status::Running; }}, type);
  };
  // Leaves with ports, as the planner makes them: <holding object="cube"/>, <Pick object=.../>.
  auto with_ports = [&](Node& n, const char* id, const char* value) -> Node& {
    tree.set_model(static_cast<Leaf&>(n), {id, {{"object", value, "object"}}});
    return n;
  };
  auto& ppa = tree.create<PpaFallback>(
      "holding(cube)", {&with_ports(cond("holding(cube)", false), "holding", "cube"),
                        &tree.create<Sequence>(
                            "Pick(cube)", {&with_ports(cond("near(cube)", true), "near", "cube"),
                                           &cond("hand_empty", true),
                                           &with_ports(act("Pick(cube)", "Pick"), "Pick", "cube")}),
                        &tree.create<Sequence>("Scoop(cube)", {&act("Scoop(cube)", "Scoop")})});
  auto& decorated = tree.create<SequenceWithMemory>(
      "decorated", {&tree.create<Inverter>("not", {&cond("Battery Low", false)}),
                    &tree.create<ForceSuccess>("optional", {&cond("Door Open", false)}),
                    &tree.create<MaxTries>("tries", {&cond("Grasped", true)}, std::size_t{3}),
                    &tree.create<Timeout>("limit", {&cond("Arrived", true)}, 2.5),
                    &tree.create<Repeat>("thrice", {&cond("Beeped", true)}, 3),
                    &tree.create<ForceFailure>("never", {&cond("Unused", true)})});
  auto& par = tree.create<Parallel>(
      "watch", {&cond("Safe", true), &cond("Lit", true), &cond("Quiet <&> \"x\"", true)},
      std::size_t{2});
  auto& memory_fb =
      tree.create<FallbackWithMemory>("try both", {&cond("A", false), &cond("B", true)});
  auto& root = tree.create<Sequence>(
      "goals",
      {&tree.create<Fallback>("ball", {&cond("Ball Found", true), &act("Find Ball", "FindBall")}),
       &par, &memory_fb, &decorated, &ppa});
  tree.set_root(root);
}

}  // namespace pabt::bt
