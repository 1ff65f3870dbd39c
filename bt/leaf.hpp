#pragma once

#include <compare>
#include <string>
#include <string_view>
#include <vector>

#include "bt/node.hpp"

namespace pabt::bt {

/// One argument of a leaf, as a BehaviorTree.CPP input port: `<Pick arm="left" .../>` has the
/// port `arm` with the value `left`. `type` is what the value names in the leaf's domain
/// ("arm", "object"); BehaviorTree.CPP sees every value as a `std::string`.
struct LeafPort {
  std::string name;
  std::string value;
  std::string type;
  friend auto operator<=>(const LeafPort&, const LeafPort&) = default;
};

/// What a leaf is, apart from its instance name: the kind of leaf (`id`, BehaviorTree.CPP's
/// node ID: a predicate such as `holding`, an action template such as `Pick`) and the arguments
/// it was made with. Exporters write a leaf as `<id port="value" ... name="..."/>`; a reader
/// of such a file binds the leaf back by `id` and ports. The runtime never looks at it.
///
/// A negated condition (`not door_open(kitchen_door)`) has the model of its positive with
/// `negated` set: BT.CPP has no negated leaf, so exporters write it as the leaf under an
/// `Inverter` (`<Inverter name="not door_open(kitchen_door)"><door_open door="kitchen_door"
/// .../></Inverter>`), and readers fold that pair back into one negated condition.
struct LeafModel {
  std::string id;
  std::vector<LeafPort> ports;
  bool negated = false;
  friend auto operator<=>(const LeafModel&, const LeafModel&) = default;
};

/// Base of conditions and actions. Besides its instance name ("Pick(left, cube)") a leaf has a
/// model: its type id ("Pick") and its ports (`arm="left" object="cube"`).
class Leaf : public Node {
 public:
  std::string_view type_id() const { return model_->id; }
  const LeafModel& model() const { return *model_; }

 protected:
  using Node::Node;

 private:
  friend class Tree;
  const LeafModel* model_ = nullptr;  // interned by the tree; never null once adopted
};

}  // namespace pabt::bt
