#pragma once

// A hand-written subtree in BehaviorTree.CPP v4 XML (the paper's safety subtree, a starting
// tree, or a tree exported earlier), its leaves bound to a domain: an element named by a
// predicate is a condition (`<holding arm="left" object="cube"/>`), one named by an action
// template is an action (`<Pick arm="left" object="cube"/>`), their ports are the predicate's
// parameters (`port_names`) and the template's (`ActionTemplate::params`). A predicate's leaf
// alone under an `<Inverter>` is one negated condition (`not door_open(kitchen_door)`), named
// as the Inverter is: what the export writes for one.

#include <functional>
#include <string_view>

#include "bt/node.hpp"
#include "bt/tree.hpp"
#include "bt/xml_reader.hpp"
#include "planner/domain.hpp"
#include "planner/literal_condition.hpp"

namespace pabt::planner {

/// Makes the condition node for a literal, named `name`: `PabtPlanner::make_condition`, so that
/// the planner can expand it.
using ConditionMaker =
    std::function<LiteralCondition&(const Literal& literal, std::string_view name)>;

/// Builds the main tree of `text` in `tree`, detached, and returns its root. Conditions come
/// from `make_condition`; actions are the domain's instances with the ports' arguments
/// (`Domain::bind_action`: their continuous parameters drawn from the world now). Leaves keep
/// the file's `name`. Throws bt::XmlError, at the element or the attribute, for an ID that is
/// neither a predicate nor a template, a port the predicate or template does not have, a
/// port it needs that is missing, an action that cannot be bound now, and everything
/// bt::read_btcpp_xml rejects.
bt::Node& read_xml_subtree(bt::Tree& tree, const Domain& domain, std::string_view text,
                           const ConditionMaker& make_condition);

}  // namespace pabt::planner
