#include "executive/manipulation_binding.hpp"

#include <memory>
#include <optional>

#include "executive/world_recorder.hpp"
#include "planner/manipulation/manipulation_domain.hpp"
#include "world/simulation.hpp"

namespace pabt::executive {

namespace {

planner::manipulation::DomainParams domain_params(const Scenario& s) {
  planner::manipulation::DomainParams p;
  p.seed = s.seed;
  p.battery_low = s.limits.battery_low;
  p.wait_timeout = s.limits.wait_timeout;
  return p;
}

class BoundManipulation final : public BoundDomain {
 public:
  explicit BoundManipulation(const Scenario& s)
      : sim_(s.world),
        ctx_(sim_, domain_params(s)),
        domain_(planner::manipulation::make_manipulation_domain(ctx_)) {}

  planner::Domain& domain() override { return domain_; }
  double time() const override { return sim_.time(); }
  void advance(double dt) override { ctx_.advance(dt); }
  std::vector<world::Report> drain_reports() override { return sim_.drain_reports(); }
  std::vector<std::string> object_names() const override { return sim_.object_names(); }
  bool object_exists(const std::string& object) const override {
    return sim_.object_exists(object);
  }
  std::string why_false(const planner::Literal& literal) const override {
    return executive::why_false(literal, sim_, ctx_);
  }
  planner::manipulation::MotionStats motion_stats() const override { return ctx_.stats(); }
  void planning_begins() override { scope_.emplace(ctx_.meter()); }
  void planning_ends() override { scope_.reset(); }
  std::unique_ptr<StateRecorder> make_state_recorder(TraceWriter& trace, const bt::Tree& tree,
                                                     double poses_hz) override {
    return std::make_unique<WorldRecorder>(trace, sim_, ctx_, tree, poses_hz);
  }

 private:
  world::Simulation sim_;
  // Mutable: why_false (a const question) sweeps routes with the context's caches, as the
  // path_clear condition itself does.
  mutable planner::manipulation::ManipulationContext ctx_;
  planner::Domain domain_;
  std::optional<planner::manipulation::PlanningMeter::Scope> scope_;
};

DomainBinding make_binding() {
  DomainBinding b;
  b.name = "manipulation";
  for (const auto& p : planner::manipulation::manipulation_vocabulary()) {
    b.predicates.push_back({p.name, p.param_types});
  }
  b.action_templates = planner::manipulation::manipulation_action_names();
  b.has_world = true;
  b.bind = [](const Scenario& s) -> std::unique_ptr<BoundDomain> {
    return std::make_unique<BoundManipulation>(s);
  };
  return b;
}

}  // namespace

const DomainBinding& manipulation_binding() {
  static const DomainBinding binding = make_binding();
  return binding;
}

}  // namespace pabt::executive
