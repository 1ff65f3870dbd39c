#pragma once

// Reading BehaviorTree.CPP v4 XML back into a tree: the inverse of xml_export.hpp, for trees
// written by hand (a safety subtree, a starting tree) or exported earlier. Control nodes and
// decorators are BT.CPP's built-ins with pabt's semantics (the table in xml_export.hpp, read
// backwards); every other element is a leaf, which the caller makes, since only the caller's
// domain knows what a leaf ID means.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/leaf.hpp"
#include "bt/xml_reader.hpp"

namespace pabt::bt {

class Node;
class Tree;

/// A leaf element as read: `<Pick name="Pick(left, cube)" arm="left" object="cube"/>` (or the
/// explicit `<Action ID="Pick" .../>`).
struct XmlLeaf {
  const XmlElement& element;
  std::string id;    ///< the node ID: the element's name, or its `ID` in the explicit form
  std::string name;  ///< the `name` attribute, or the ID when there is none (as in BT.CPP)
  /// "Action" or "Condition" when the file's `<TreeNodesModel>` (or the explicit form) says
  /// which; empty otherwise.
  std::string declared_as;
  /// Every attribute but `name` and `ID`: the leaf's ports, in the file's order.
  std::vector<const XmlAttribute*> ports;
  /// The same as a leaf model: `id` and the ports, each with the type the file's model gives
  /// as its description (`<input_port name="arm" ...>arm</input_port>`; empty if none).
  LeafModel model;
  /// The `<Inverter>` whose only child the leaf is, or null. A maker that reads the pair as one
  /// negated condition returns a leaf whose model is `negated` (named `inverter_name`); the
  /// Inverter is then not built. Otherwise it is, over the leaf the maker returned.
  const XmlElement* inverter = nullptr;
  std::string inverter_name;  ///< the Inverter's `name` ("Inverter" when it has none)
};

/// Makes the leaf for `leaf` in the tree (detached). Throws XmlError (at the element or at
/// one of its ports) for an ID or a port it does not know, or a required port that is missing.
using XmlLeafMaker = std::function<Leaf&(const XmlLeaf& leaf)>;

/// Builds the main tree of a BT.CPP v4 document (`main_tree_to_execute`, or its only
/// `<BehaviorTree>`) in `tree`, detached, and returns its root. Throws XmlError, with the
/// position, for a document that is not well formed, is not `BTCPP_format="4"`, uses a node
/// pabt has no equivalent of (`SubTree`, `SequenceWithMemory`, `RetryUntilSuccessful`, ...),
/// gives a node a port it does not have or leaves out one it needs, or has the wrong number of
/// children.
Node& read_btcpp_xml(Tree& tree, std::string_view text, const XmlLeafMaker& make_leaf);

}  // namespace pabt::bt
