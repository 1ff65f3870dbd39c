#pragma once

#include "executive/domain_binding.hpp"

namespace pabt::executive {

/// The built-in manipulation domain (docs/domain.md) as the executive runs it, and the default
/// of `RunOptions::domain`: its state is a `world::Simulation` of the scenario's scene, its
/// predicates and templates those of `planner::manipulation::make_manipulation_domain`, and
/// its trace lines the world's scene, poses, node tables and routes (world_recorder.hpp).
///
/// `load_options()` gives the predicates and action templates; the robot's arm names and the
/// scene checks that need its URDF are added by callers that load the robot (the `pabt`
/// command line does).
const DomainBinding& manipulation_binding();

}  // namespace pabt::executive
