#pragma once

// What BehaviorTree.CPP 4.10 requires of a file before it builds a tree from it, checked
// without BehaviorTree.CPP (not a Debian package): a test helper written from BT.CPP's
// documented XML format (behaviortree.dev, "The XML schema"), its XSD (`writeTreeXSD`) and
// what its parser rejects (`VerifyXML`, `createNodeFromXML`):
//
// - well formed; `<root BTCPP_format="4">`, with `main_tree_to_execute` naming one of its
//   `<BehaviorTree ID=...>`s (required when there are several); each tree has exactly one
//   child; a single `<TreeNodesModel>`, after the trees (the XSD's order);
// - every node is in the compact form, an element named by its node ID: since 4.7 the parser
//   looks up the children of a `ReactiveSequence` by element name, so `<Condition ID=...>`
//   fails there ("Unknown node type"), and the XSD has no explicit form at all;
// - every node ID is a built-in control node, decorator or leaf, or is declared in the model
//   (`<Action|Condition|Control|Decorator ID=...>`), which the caller's factory must register;
//   no ID attribute on a compact element; a model ID does not reuse a built-in's;
// - control nodes have children, decorators exactly one, leaves none;
// - every attribute but `name` and the `_skipIf`-style scripts is a port of the node (BT.CPP
//   throws for a port missing from `providedPorts()`), with an allowed name (a letter first,
//   not `name` or `ID`); every declared input port without a default is given, and the
//   built-ins' ports that have no default are given.

#include <optional>
#include <string>

namespace pabt::test {

/// nullopt when `xml` has the structure BT.CPP 4.10 needs; otherwise the first problem, with
/// its line.
std::optional<std::string> btcpp_structure_problem(const std::string& xml);

}  // namespace pabt::test
