#pragma once

#include <ostream>
#include <string>
#include <string_view>

namespace pabt::bt {

class Tree;

struct XmlOptions {
  std::string tree_id = "MainTree";
};

/// The suffix of the name of the `Fallback` that holds a PPA fallback's alternatives in XML
/// (`<Fallback name="holding(left, cube) alternatives">`): how a reader tells the exported
/// PPA fallback from a hand-written `ReactiveFallback(condition, Fallback(...))`, which ticks
/// the same way.
inline constexpr std::string_view kPpaAlternativesSuffix = " alternatives";
/// The custom decorator that max-N-tries is exported as, and its port.
inline constexpr std::string_view kMaxTriesId = "MaxTries";
inline constexpr std::string_view kMaxTriesPort = "max_failures";

/// Writes the attached tree as BehaviorTree.CPP v4 XML (`<root BTCPP_format="4">`) in the
/// compact form that BT.CPP's own writer emits and its XSD accepts: every node is an element
/// named by its node ID, with its arguments as attributes (ports). A leaf is
/// `<Pick name="Pick(left, cube)" arm="left" object="cube"/>`: its model's id and ports
/// (leaf.hpp), its instance name kept readable in `name`. A `<TreeNodesModel>` after the tree
/// declares every leaf ID (`<Action ID=...>`, `<Condition ID=...>`) with an `input_port`
/// (name, type `std::string`, the domain's type of the value as description) per port, and
/// the custom decorator when one is used. The file loads with
/// `BehaviorTreeFactory::createTreeFromText` once nodes with these IDs and ports are
/// registered; BT.CPP since 4.7 rejects the explicit form (`<Condition ID=...>`) under its
/// reactive nodes, and a port it does not find in the node's `providedPorts()`.
///
/// Control nodes and decorators map by semantics, not by name (docs/btcpp-xml.md):
///
/// | pabt                      | BehaviorTree.CPP v4                                        |
/// |---------------------------|------------------------------------------------------------|
/// | Sequence (reactive)       | `ReactiveSequence`                                         |
/// | Fallback (reactive)       | `ReactiveFallback`                                         |
/// | Sequence* (memory)        | `Sequence` (v4's Sequence resumes at the running child and |
/// |                           | restarts after a failure: the thesis' Sequence*; v4's      |
/// |                           | `SequenceWithMemory` also keeps its place after a failure, |
/// |                           | which Sequence* does not)                                  |
/// | Fallback* (memory)        | `Fallback`                                                 |
/// | PPA fallback              | `ReactiveFallback(condition, Fallback(alternatives…))`,    |
/// |                           | the inner one named "<name> alternatives": exactly its     |
/// |                           | semantics, with built-in nodes only                        |
/// | Parallel (M of N)         | `Parallel success_count=M failure_count=N−M+1` (BT.CPP     |
/// |                           | does not tick again a child that finished in the same      |
/// |                           | activation; pabt ticks every child every tick)             |
/// | Inverter, ForceSuccess, ForceFailure | same names                                      |
/// | max-N-tries               | custom `MaxTries max_failures=N`, declared in the model:   |
/// |                           | BT.CPP's `RetryUntilSuccessful` hides failures (it retries |
/// |                           | within the tick) and forgets its count when halted or      |
/// |                           | done; max-N-tries passes every failure up and stays        |
/// |                           | exhausted                                                  |
/// | max-T-sec                 | `Timeout msec=T·1000`                                      |
/// | Repeat(n)                 | `Repeat num_cycles=n` (−1 for ever)                        |
/// | Condition / Action        | `<ID name=… port=…/>`                                      |
/// | negated condition         | `<Inverter name=…><ID name="ID" port=…/></Inverter>`       |
void write_btcpp_xml(const Tree& tree, std::ostream& out, const XmlOptions& options = {});
std::string to_btcpp_xml(const Tree& tree, const XmlOptions& options = {});

}  // namespace pabt::bt
