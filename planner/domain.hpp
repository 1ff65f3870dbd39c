#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/action.hpp"
#include "bt/leaf.hpp"
#include "planner/condition.hpp"
#include "planner/literal.hpp"

namespace pabt::planner {

/// A typed, parameterised predicate: `holding(arm, object)`.
///
/// `bind` turns a ground literal into a cheap closure that evaluates it against the current
/// state; condition nodes store that closure, so no lookup happens at tick time.
struct PredicateDef {
  std::string name;
  /// One type name per parameter ("arm", "object", "region", ...), for validating scenario
  /// files and for documentation.
  std::vector<std::string> param_types;
  std::function<std::function<bool()>(const Literal&)> bind;
  std::string doc;
};

/// A parameter of an action template: how its actions' arguments are named (the ports of
/// `<Pick arm="left" object="cube"/>` in BehaviorTree.CPP XML) and what they name.
struct Parameter {
  std::string name;  ///< "arm"
  std::string type;  ///< "arm", "object", "region", "place"
};

/// One way of achieving a condition, with every parameter bound: what it needs, what it does,
/// and how to build the executable BT action. Write it with designated initialisers
/// (`{.name = ..., .preconditions = ..., .adds = ..., .deletes = ...}`): `adds` and `deletes`
/// have the same type, and a positional list would swap them silently.
///
/// Preconditions are ticked in order before the action, so list the ones that should be
/// checked (and achieved) first first. `deletes` may use the wildcard `*`.
struct ActionInstance {
  std::string name{};           ///< "Pick(arm, cube)": the BT action's name
  std::string template_name{};  ///< "Pick": the BT action's type id
  std::vector<Literal> preconditions{};
  std::vector<Literal> adds{};     ///< postconditions: what becomes true
  std::vector<Literal> deletes{};  ///< what becomes false
  double cost = 1.0;
  /// Builds the executable action (it is given to the tree, which then owns it).
  std::function<std::unique_ptr<bt::Action>()> make_action{};
  /// The values of the template's parameters, in order (`{"left", "cube"}`); empty when the
  /// template declares none.
  std::vector<std::string> args{};
  /// Preconditions that hold through any of their literals (the book's Remark 7.1), ticked
  /// after `preconditions` and before the action: PA-BT puts each in the sequence as a
  /// Fallback of its conditions, each expanded when it fails. The baseline's plan search
  /// grounds the instance once per choice of alternatives (relevant_actions.hpp).
  std::vector<Condition> any_of_preconditions{};
};

/// What a template's `instantiate` (and `Domain::achievers`) found for a goal: the instances,
/// or, when there are none, why ("'vase' is not in the world"), for the "unachievable" report.
struct Instances {
  std::vector<ActionInstance> found;
  std::string why_not;  ///< empty while `found` is not (and when nothing is known to say)

  Instances() = default;
  /// What was found: `return out;`, `return {{ActionInstance{...}}};`.
  Instances(std::vector<ActionInstance> instances)  // NOLINT(google-explicit-constructor)
      : found(std::move(instances)) {}
  /// Nothing, and why: `return Instances::none("'" + obj + "' is not in the world");`.
  static Instances none(std::string why) {
    Instances i;
    i.why_not = std::move(why);
    return i;
  }
  bool empty() const { return found.empty(); }
  std::size_t size() const { return found.size(); }
};

/// An action template: data plus small functions, so that a user can add one without touching
/// the expansion algorithm. Written with designated initialisers, as ActionInstance is:
///
///     ActionTemplate{.name = "Pick",
///                    .instantiate = [](const Literal& goal) -> Instances { ... },
///                    .doc = "Grasp the object from above.",
///                    .params = {{"arm", "arm"}, {"object", "object"}},
///                    .adds = {parse_literal("holding(arm, object)")}};
///
/// `instantiate(goal)` returns the instances of the template whose postconditions contain
/// `goal`, with symbolic parameters unified with the goal and continuous ones sampled (HBF
/// style: only values that satisfy the preconditions that led here). It may find none, and
/// then says why (`Instances::none`).
struct ActionTemplate {
  std::string name{};
  /// Names of the predicates the template can make true (a quick filter before
  /// `instantiate`). Derived from `adds` when not given (Domain::add_template); `not
  /// door_open` for a template whose instances make `door_open` false, which negated goals and
  /// preconditions (`not door_open(kitchen_door)`) ask for (not derived: give it).
  std::vector<std::string> achieves{};
  std::function<Instances(const Literal& goal)> instantiate{};
  std::string doc{};
  /// The parameters of its actions: their ports in BehaviorTree.CPP XML.
  std::vector<Parameter> params{};
  /// What its actions make true, written over the parameter names (`holding(arm, object)`):
  /// the postconditions the planner asks the template for, as a PDDL action's effects name
  /// its parameters. `achieves` is their predicates unless given. An action read from a file
  /// (`<Pick arm="left" object="cube"/>`) is bound through the first of them: the template is
  /// instantiated for that literal over the file's arguments (`holding(left, cube)`) and the
  /// instance with these arguments taken, so that its continuous parameters are drawn as the
  /// planner's are. A parameter that the literal does not name is matched after
  /// instantiation (`PutDown`'s object: the one the arm holds).
  std::vector<Literal> adds{};
};

/// The ports of a predicate's conditions (`<holding arm="left" object="cube"/>`): its
/// parameter types, numbered when a type repeats (`object1`, `object2`).
std::vector<std::string> port_names(const PredicateDef& predicate);

/// The planner's model of the world: predicates and action templates.
class Domain {
 public:
  /// Adds (or replaces) a predicate. Throws std::invalid_argument for one without a name or a
  /// `bind`: a domain that forgets a closure fails when it is built, not at its first tick.
  void add_predicate(PredicateDef predicate);
  /// Adds a template, its `achieves` derived from its `adds` when not given. Throws
  /// std::invalid_argument for one without a name or an `instantiate`, for one that achieves
  /// nothing (the planner would never ask it), and for one whose `adds` name a predicate its
  /// `achieves` leaves out.
  void add_template(ActionTemplate action_template);

  const PredicateDef* predicate(std::string_view name) const;
  const std::vector<ActionTemplate>& templates() const { return templates_; }
  std::vector<std::string> predicate_names() const;

  /// The closure that evaluates `literal` (a negated one: the negation of its positive's).
  /// Throws std::invalid_argument for an unknown predicate or a wrong number of arguments.
  std::function<bool()> bind(const Literal& literal) const;

  /// Every instance of every template whose effects make `goal` true (planner/effects.hpp:
  /// its adds hold it; for a negated goal, a delete matches its positive), cheapest first
  /// (templates in the order they were added among equal costs). When there is none, `why_not`
  /// collects the templates' reasons (or says that no template achieves the predicate).
  Instances achievers(const Literal& goal) const;

  const ActionTemplate* action_template(std::string_view name) const;
  /// The model of a condition on `literal` (its predicate and one port per argument) and of an
  /// instance's action (its template and one port per parameter), for the tree's leaves.
  bt::LeafModel condition_model(const Literal& literal) const;
  bt::LeafModel action_model(const ActionInstance& instance) const;
  /// The instance of template `template_name` with these arguments (one per parameter), bound
  /// through the first of its `adds`: one instance found, or none and why.
  Instances bind_action(const std::string& template_name,
                        const std::vector<std::string>& args) const;

 private:
  std::map<std::string, PredicateDef, std::less<>> predicates_;
  std::vector<ActionTemplate> templates_;
};

}  // namespace pabt::planner
