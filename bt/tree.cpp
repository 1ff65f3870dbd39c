#include "bt/tree.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>

#include "bt/traversal.hpp"

namespace pabt::bt {

/// Forwards every hook to each registered observer, in registration order. Only used when
/// there are two or more, so a single observer is called directly.
class Tree::ObserverFanOut final : public TickObserver {
 public:
  explicit ObserverFanOut(const std::vector<TickObserver*>& all) : all_(all) {}
  void on_tick(const Node& n, Status s) override {
    for (auto* o : all_)
      o->on_tick(n, s);
  }
  void on_halt(const Node& n) override {
    for (auto* o : all_)
      o->on_halt(n);
  }
  void on_action_start(const Action& a) override {
    for (auto* o : all_)
      o->on_action_start(a);
  }
  void on_action_end(const Action& a, Status s) override {
    for (auto* o : all_)
      o->on_action_end(a, s);
  }

 private:
  const std::vector<TickObserver*>& all_;
};

namespace {
double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// The default type id of a leaf: its name up to the first '(' with everything but letters,
// digits and '_' dropped ("Ball Found" → "BallFound", "holding(cube)" → "holding"), so that
// it is a valid BehaviorTree.CPP node ID.
std::string default_type_id(std::string_view name) {
  std::string out;
  for (char c : name.substr(0, name.find('('))) {
    if (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_') out.push_back(c);
  }
  return out.empty() ? "Leaf" : out;
}
}  // namespace

Tree::Tree() : Tree(Clock(steady_seconds)) {}
Tree::Tree(Clock clock) : clock_(std::move(clock)) {}
Tree::~Tree() = default;

void Tree::adopt_node(std::unique_ptr<Node> node, std::string_view name) {
  if (node->id_ != kNoNode) throw std::logic_error("bt: adopt of a node that a tree already owns");
  node->id_ = static_cast<NodeId>(nodes_.size());
  node->name_ = names_.store(name);
  if (auto* leaf = dynamic_cast<Leaf*>(node.get())) {
    leaf->model_ = &*models_.insert(LeafModel{default_type_id(name), {}}).first;
  }
  nodes_.push_back(std::move(node));
}

Action& Tree::action(std::string_view name, ActionHooks hooks, std::string_view type_id) {
  auto& a = create<FunctionAction>(name, std::move(hooks));
  set_type_id(a, type_id);
  return a;
}

void Tree::set_type_id(Leaf& leaf, std::string_view type_id) {
  if (!type_id.empty()) set_model(leaf, LeafModel{std::string(type_id), {}});
}

void Tree::set_model(Leaf& leaf, LeafModel model) {
  if (model.id.empty()) model.id = leaf.model().id;
  leaf.model_ = &*models_.insert(std::move(model)).first;
}

void Tree::set_root(Node& root) {
  require_not_ticking("set_root");
  if (root.parent() != nullptr) throw std::logic_error("bt: the root must not have a parent");
  if (root_ != nullptr && root_ != &root) root_->halt(ctx_);
  root_ = &root;
}

Status Tree::tick() {
  if (root_ == nullptr) return Status::Failure;
  ticking_ = true;
  ctx_.now = clock_();
  ++ctx_.tick_count;
  const Status result = root_->tick(ctx_);
  // Every halt this tick causes has happened inside root_->tick(); only now do the starts
  // take effect, in the order the tick reached the actions.
  for (Action* a : ctx_.pending_starts)
    a->start(ctx_);
  ctx_.pending_starts.clear();
  ticking_ = false;
  return result;
}

void Tree::halt() {
  require_not_ticking("halt");
  if (root_ != nullptr) root_->halt(ctx_);
}

void Tree::add_observer(TickObserver& observer) {
  observers_.push_back(&observer);
  refresh_observer();
}

void Tree::remove_observer(TickObserver& observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), &observer), observers_.end());
  refresh_observer();
}

void Tree::refresh_observer() {
  if (observers_.empty()) {
    ctx_.observer = nullptr;
  } else if (observers_.size() == 1) {
    ctx_.observer = observers_.front();
  } else {
    if (!fan_out_) fan_out_ = std::make_unique<ObserverFanOut>(observers_);
    ctx_.observer = fan_out_.get();
  }
}

Node* Tree::find(NodeId id) const {
  return id < nodes_.size() ? nodes_[id].get() : nullptr;
}

std::vector<Node*> Tree::find_by_name(std::string_view name) const {
  std::vector<Node*> found;
  if (root_ != nullptr) {
    for_each_preorder(*root_, [&](Node& n, std::size_t) {
      if (n.name() == name) found.push_back(&n);
    });
  }
  return found;
}

std::size_t Tree::size() const {
  std::size_t count = 0;
  if (root_ != nullptr) for_each_preorder(*root_, [&](Node&, std::size_t) { ++count; });
  return count;
}

bool Tree::is_attached(const Node& n) const {
  const Node* top = &n;
  while (top->parent() != nullptr)
    top = top->parent();
  return top == root_;
}

void Tree::require_not_ticking(const char* what) const {
  if (ticking_) throw std::logic_error(std::string("bt: Tree::") + what + " during a tick");
}

Tree::Slot Tree::detach(Node& n) {
  require_not_ticking("detach");
  n.halt(ctx_);
  if (&n == root_) {
    root_ = nullptr;
    return {};
  }
  ControlNode* p = n.parent();
  if (p == nullptr) throw std::logic_error("bt: detach of a node that is not attached");
  const std::size_t index = p->index_of(n);
  p->remove_child(index);
  return {p, index};
}

void Tree::attach(Node& n, Slot slot) {
  require_not_ticking("attach");
  if (n.parent() != nullptr || &n == root_) {
    throw std::logic_error("bt: attach of a node that is already attached");
  }
  if (slot.parent == nullptr) {
    if (root_ != nullptr) throw std::logic_error("bt: attach at the root, but the tree has one");
    root_ = &n;
    return;
  }
  slot.parent->insert_child(std::min(slot.index, slot.parent->child_count()), n);
}

void Tree::replace(Node& old, Node& replacement) {
  const Slot slot = detach(old);
  attach(replacement, slot);
}

bool Tree::move_left(Node& n) {
  require_not_ticking("move_left");
  ControlNode* p = n.parent();
  if (p == nullptr) return false;
  const std::size_t i = p->index_of(n);
  if (i == 0) return false;
  p->swap_children(i - 1, i);
  return true;
}

bool Tree::move_before_parent(Node& n) {
  require_not_ticking("move_before_parent");
  return n.parent() != nullptr && move_before(n, *n.parent());
}

bool Tree::move_before(Node& n, Node& anchor) {
  require_not_ticking("move_before");
  ControlNode* from = n.parent();
  ControlNode* to = anchor.parent();
  if (from == nullptr || to == nullptr || &n == &anchor) return false;
  for (const Node* a = &anchor; a != nullptr; a = a->parent()) {
    if (a == &n) return false;  // anchor inside the moved subtree
  }
  if (from == to) {
    // Within one parent, adjacent swaps keep a memory node resuming the same child.
    std::size_t i = from->index_of(n);
    while (i + 1 < from->index_of(anchor)) {
      from->swap_children(i, i + 1);
      ++i;
    }
    while (i > from->index_of(anchor)) {
      from->swap_children(i - 1, i);
      --i;
    }
    return true;
  }
  if (to->child_count() >= to->max_children()) return false;
  from->remove_child(from->index_of(n));
  to->insert_child(to->index_of(anchor), n);
  return true;
}

bool Tree::wrap(Node& n, ControlNode& wrapper, std::size_t index) {
  require_not_ticking("wrap");
  ControlNode* parent = n.parent();
  if (parent == nullptr || wrapper.parent() != nullptr || &wrapper == root_ ||
      wrapper.child_count() >= wrapper.max_children()) {
    return false;
  }
  const std::size_t at = parent->index_of(n);
  parent->remove_child(at);
  parent->insert_child(at, wrapper);
  wrapper.insert_child(std::min(index, wrapper.child_count()), n);
  static_cast<Node&>(wrapper).status_ = n.status();
  return true;
}

void Tree::erase(Node& n) {
  require_not_ticking("erase");
  if (n.parent() != nullptr || &n == root_) throw std::logic_error("bt: erase of an attached node");
  std::vector<NodeId> ids;
  for_each_preorder(n, [&](Node& d, std::size_t) { ids.push_back(d.id()); });
  for (NodeId id : ids)
    nodes_[id].reset();
}

}  // namespace pabt::bt
