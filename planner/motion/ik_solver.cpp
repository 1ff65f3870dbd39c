#include "planner/motion/ik_solver.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/Cholesky>

#include "planner/sampling/random.hpp"

namespace pabt::planner {
namespace {

// Levenberg–Marquardt damping: start small (nearly Gauss–Newton), divide after a step that
// lowers the cost, multiply after one that does not; past the ceiling the attempt has stalled.
constexpr double kInitialDamping = 1e-3;
constexpr double kMinDamping = 1e-9;
constexpr double kMaxDamping = 1e6;
constexpr double kDampingDown = 1.0 / 3.0;
constexpr double kDampingUp = 4.0;
// An accepted step that lowers the cost by less than this fraction means a local minimum.
constexpr double kStallFraction = 1e-9;
// With an approach axis, each attempt first descends with the axis weighted this much less:
// mostly a position solve, which converges from far more starting points, and from there the
// full problem. On the 4-DOF test arm this halves the attempts that end in a local minimum.
constexpr double kPositionFirstWeight = 0.1;

/// J⁻¹(φ) = I - [φ]×/2 + (1/θ² - (1 + cos θ)/(2θ sin θ)) [φ]×², θ = |φ|; I - [φ]×/2 near 0.
Eigen::Matrix3d inverse_left_jacobian(const Eigen::Vector3d& phi) {
  Eigen::Matrix3d k;
  k << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  const double theta = phi.norm();
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity() - 0.5 * k;
  // Near π the coefficient grows without bound: there the first two terms.
  if (theta > 1e-6 && theta < 3.0)
    j +=
        (1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta))) * k * k;
  return j;
}

/// The residual of one configuration, the two errors it stands for, and the TCP's
/// orientation there (for the analytic Jacobian's orientation rows).
struct Evaluation {
  Eigen::VectorXd r;
  double cost = 0.0;
  double position_error = 0.0;
  double angle_error = 0.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// The least-squares problem: FK, target and weights.
class IkProblem {
 public:
  IkProblem(const ForwardKinematics& fk, const IkTarget& target, const IkOptions& options)
      : fk_(fk),
        target_(target),
        full_(target.orientation.has_value()),
        oriented_(full_ || target.approach_axis.has_value()),
        axis_(target.approach_axis ? target.approach_axis->normalized() : Eigen::Vector3d::UnitZ()),
        base_weight_(options.angle_weight),
        weight_(options.angle_weight) {}

  /// Scales the orientation residual by `factor` times the configured weight.
  void scale_axis_weight(double factor) { weight_ = factor * base_weight_; }
  bool oriented() const { return oriented_; }
  Eigen::Index residual_size() const { return oriented_ ? 6 : 3; }

  void evaluate(const Eigen::VectorXd& q, Evaluation& e) {
    const Eigen::Isometry3d tcp = fk_(std::span<const double>(q.data(), q.size()));
    e.rotation = tcp.linear();
    e.r.resize(residual_size());
    e.r.head<3>() = tcp.translation() - target_.position;
    e.position_error = e.r.head<3>().norm();
    e.angle_error = 0.0;
    if (full_) {
      // The rotation from the target to the TCP, in the FK frame, as a rotation vector.
      const Eigen::AngleAxisd error(e.rotation * target_.orientation->transpose());
      e.r.tail<3>() = weight_ * error.angle() * error.axis();
      e.angle_error = std::abs(error.angle());
    } else if (oriented_) {
      const Eigen::Vector3d chord = e.rotation.col(2) - axis_;
      e.r.tail<3>() = weight_ * chord;
      // |z - d| = 2 sin(angle / 2) for unit vectors.
      e.angle_error = 2.0 * std::asin(std::min(1.0, chord.norm() / 2.0));
    }
    e.cost = e.r.squaredNorm();
  }

  /// The residual's Jacobian from the TCP's geometric one `g` at the configuration `e` was
  /// evaluated at. The approach residual's derivative is w (ω × z); the rotation vector φ's is
  /// w J⁻¹(φ) ω, with J⁻¹ the inverse of SO(3)'s left Jacobian (ω alone, its first order, makes
  /// a few descents stall short of the tolerance).
  void residual_jacobian(const Eigen::Matrix<double, 6, Eigen::Dynamic>& g, const Evaluation& e,
                         Eigen::MatrixXd& J) const {
    J.topRows<3>() = g.topRows<3>();
    if (full_) {
      J.bottomRows<3>() = inverse_left_jacobian(e.r.tail<3>() / weight_) * g.bottomRows<3>();
      J.bottomRows<3>() *= weight_;
    } else if (oriented_) {
      const Eigen::Vector3d z = e.rotation.col(2);
      for (Eigen::Index j = 0; j < g.cols(); ++j)
        J.col(j).tail<3>() = weight_ * g.col(j).tail<3>().cross(z);
    }
  }

  bool reached(const Evaluation& e) const {
    return e.position_error <= target_.position_tolerance &&
           (!oriented_ || e.angle_error <= target_.angle_tolerance);
  }

 private:
  const ForwardKinematics& fk_;
  const IkTarget& target_;
  bool full_;
  bool oriented_;
  Eigen::Vector3d axis_;
  double base_weight_;
  double weight_;
};

void clamp_to(const JointLimits& limits, Eigen::VectorXd& q) {
  limits.clamp(std::span<double>(q.data(), q.size()));
}

/// Forward differences, stepping backwards at an upper limit so the FK is never evaluated
/// outside the limits (a URDF chain's FK may not be defined there). A joint that wraps has no
/// limit: its FK is defined at every angle, π + h included.
void jacobian(IkProblem& problem, const JointLimits& limits, const Eigen::VectorXd& q,
              const Evaluation& at_q, double h, Eigen::MatrixXd& J, Evaluation& scratch) {
  Eigen::VectorXd probe = q;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double step = limits.wraps_at(k) || q[j] + h <= limits.upper[k] ? h : -h;
    probe[j] = q[j] + step;
    problem.evaluate(probe, scratch);
    J.col(j) = (scratch.r - at_q.r) / step;
    probe[j] = q[j];
  }
}

/// The damped least-squares step (q_next = q - step) with the joints that sit at a limit and
/// would be pushed past it held still. Clamping the plain step instead spoils the other joints'
/// share of it (computed as if the held joint had moved), and descents then stall against a
/// limit next to a solution: an active-set projection. A joint that wraps is never held: at
/// ±π it goes on round (`clamp_to` wraps it), as the wrist roll of a 7-DOF arm must to reach
/// an orientation on the other side of π from its seed.
Eigen::VectorXd limited_step(const Eigen::MatrixXd& JtJ, const Eigen::VectorXd& gradient,
                             double damping, const Eigen::VectorXd& q, const JointLimits& limits) {
  const Eigen::Index n = q.size();
  std::vector<bool> held(static_cast<std::size_t>(n), false);
  Eigen::VectorXd step;
  // Each pass holds at least one more joint or ends, so at most n + 1 passes.
  for (Eigen::Index pass = 0; pass <= n; ++pass) {
    Eigen::MatrixXd a = JtJ;
    Eigen::VectorXd g = gradient;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!held[static_cast<std::size_t>(j)]) continue;
      a.row(j).setZero();
      a.col(j).setZero();
      a(j, j) = 1.0;
      g[j] = 0.0;
    }
    a.diagonal().array() += damping;
    step = a.ldlt().solve(g);
    bool more = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      if (limits.wraps_at(k)) continue;
      const bool pushed_below = q[j] <= limits.lower[k] && step[j] > 0.0;
      const bool pushed_above = q[j] >= limits.upper[k] && step[j] < 0.0;
      if (!held[k] && (pushed_below || pushed_above)) held[k] = more = true;
    }
    if (!more) break;
  }
  return step;
}

/// One damped-least-squares descent from `q` (modified in place; `current` ends as its
/// evaluation). True when it reached the target.
bool descend(IkProblem& problem, const TcpJacobian& analytic, const JointLimits& limits,
             const IkOptions& options, Eigen::VectorXd& q, Evaluation& current, int& iterations) {
  const Eigen::Index n = q.size();
  Eigen::MatrixXd J(problem.residual_size(), n);
  Evaluation scratch, trial;
  double damping = kInitialDamping;
  problem.evaluate(q, current);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (problem.reached(current)) return true;
    ++iterations;
    if (analytic) {
      problem.residual_jacobian(analytic(std::span<const double>(q.data(), q.size())), current, J);
    } else {
      jacobian(problem, limits, q, current, options.finite_difference_step, J, scratch);
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd gradient = J.transpose() * current.r;
    bool accepted = false;
    while (!accepted && damping <= kMaxDamping) {
      Eigen::VectorXd candidate = q - limited_step(JtJ, gradient, damping, q, limits);
      clamp_to(limits, candidate);
      problem.evaluate(candidate, trial);
      if (trial.cost < current.cost) {
        const bool stalled = current.cost - trial.cost < kStallFraction * current.cost;
        q = candidate;
        std::swap(current, trial);
        damping = std::max(kMinDamping, damping * kDampingDown);
        accepted = true;
        if (stalled) return problem.reached(current);
      } else {
        damping *= kDampingUp;
      }
    }
    if (!accepted) return false;  // no step lowers the cost: a local minimum or a limit
  }
  return problem.reached(current);
}

std::string problem_with(const JointLimits& limits, const IkTarget& target,
                         const IkOptions& options) {
  if (auto why = limits.problem(); !why.empty()) return why;
  if (!options.seed.empty() && options.seed.size() != limits.size()) {
    return "the seed configuration needs one value per joint (" + std::to_string(limits.size()) +
           ")";
  }
  if (!target.position.allFinite()) return "the target position is not finite";
  if (target.approach_axis && !(target.approach_axis->norm() > 1e-9)) {
    return "the approach axis is a zero vector";
  }
  if (target.orientation) {
    if (target.approach_axis) return "give an approach axis or a full orientation, not both";
    const Eigen::Matrix3d& r = *target.orientation;
    if (!r.allFinite() || !(r * r.transpose()).isIdentity(1e-6) || !(r.determinant() > 0.0))
      return "the target orientation is not a rotation matrix";
  }
  if (!(target.position_tolerance > 0.0) || !(target.angle_tolerance > 0.0)) {
    return "the tolerances must be positive";
  }
  if (options.max_iterations < 1 || options.max_restarts < 0) {
    return "max_iterations must be at least 1 and max_restarts not negative";
  }
  if (!(options.finite_difference_step > 0.0) || !(options.angle_weight > 0.0)) {
    return "the finite-difference step and the angle weight must be positive";
  }
  return {};
}

}  // namespace

IkResult solve_ik(const ForwardKinematics& fk, const JointLimits& limits, const IkTarget& target,
                  const IkOptions& options) {
  return solve_ik(fk, TcpJacobian{}, limits, target, options);
}

IkResult solve_ik(const ForwardKinematics& fk, const TcpJacobian& jacobian,
                  const JointLimits& limits, const IkTarget& target, const IkOptions& options) {
  IkResult result;
  if (auto why = problem_with(limits, target, options); !why.empty() || !fk) {
    result.failure_reason = why.empty() ? "no forward-kinematics callback was given" : why;
    return result;
  }
  const auto n = static_cast<Eigen::Index>(limits.size());
  IkProblem problem(fk, target, options);
  std::mt19937_64 rng(options.rng_seed);
  Eigen::VectorXd q(n);
  Evaluation current;
  double best_cost = std::numeric_limits<double>::infinity();

  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (attempt == 0) {
        q[j] = options.seed.empty() ? 0.5 * (limits.lower[j] + limits.upper[j]) : options.seed[j];
      } else {
        q[j] = uniform(rng, limits.lower[j], limits.upper[j]);
      }
    }
    clamp_to(limits, q);
    ++result.attempts;
    if (problem.oriented()) {
      problem.scale_axis_weight(kPositionFirstWeight);
      descend(problem, jacobian, limits, options, q, current, result.iterations);
      problem.scale_axis_weight(1.0);
    }
    const bool reached = descend(problem, jacobian, limits, options, q, current, result.iterations);
    if (current.cost < best_cost || reached) {
      best_cost = current.cost;
      result.position_error = current.position_error;
      result.angle_error = current.angle_error;
    }
    if (reached) {
      result.success = true;
      result.q.assign(q.data(), q.data() + n);
      return result;
    }
  }
  std::ostringstream out;
  out.precision(3);
  out << "no IK solution within tolerance after " << result.attempts
      << " attempts (closest: " << result.position_error << " m";
  if (target.approach_axis) out << ", " << result.angle_error << " rad off the approach axis";
  if (target.orientation) out << ", " << result.angle_error << " rad off the orientation";
  out << ")";
  result.failure_reason = out.str();
  return result;
}

}  // namespace pabt::planner
