#pragma once

// The office robot's symbolic domain bound to pabt's executive (docs/writing-a-domain.md): a
// robot serves a coffee; the machine is in the kitchen, behind a door off the corridor. The
// state is a set of facts (pabt::executive::SymbolicState) that the scenario file gives
// (`facts:`) and changes on a schedule (`changes:`: a door swings shut); actions take
// simulated time and apply their effects when they finish.

#include <pabt/executive/domain_binding.hpp>

namespace office {

/// The binding: the office's predicates and parameter types for the scenario loader, and a
/// fresh office for every run. Pass it as `RunOptions::domain` and load scenarios with its
/// `load_options()`.
const pabt::executive::DomainBinding& office_binding();

}  // namespace office
