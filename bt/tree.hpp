#pragma once

#include <concepts>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bt/action.hpp"
#include "bt/condition.hpp"
#include "bt/control_node.hpp"
#include "bt/node.hpp"
#include "bt/observer.hpp"
#include "bt/string_arena.hpp"
#include "bt/tick_context.hpp"

namespace pabt::bt {

/// A behavior tree: owns its nodes, ticks them, and edits them while they run.
///
/// Nodes are created by the tree (`create`, `condition`, `action`) and live as long as it;
/// each gets the next `NodeId`, which never changes and is never reused. A node is *attached*
/// when it is the root or below it; detached nodes stay owned (and findable by id) so that
/// the planner can re-use a detached condition inside the subtree that replaces it.
///
/// Editing is first-class because PA-BT grows the tree at run time: `replace` a node by a
/// subtree in place, `move_left` a subtree among its siblings, `move_before_parent` (to the
/// parent's level, just left of the parent), `detach`/`attach`. Edits keep ids stable, halt
/// what they detach if it was running, keep memory nodes resuming the same child, and are
/// refused while a tick is in progress.
class Tree {
 public:
  /// Seconds, for decorators such as Timeout. The executive injects the simulation clock.
  using Clock = std::function<double()>;
  /// Where a node sits: `parent == nullptr` means the root position.
  struct Slot {
    ControlNode* parent = nullptr;
    std::size_t index = 0;
  };

  Tree();  ///< ticks at std::chrono::steady_clock time
  explicit Tree(Clock clock);
  ~Tree();
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  // ---- building ---------------------------------------------------------------------------

  /// Creates a node of kind `T` (detached) with the given name; `args` go to T's constructor.
  template <std::derived_from<Node> T, class... Args>
  T& create(std::string_view name, Args&&... args) {
    auto node = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *node;
    adopt_node(std::move(node), name);
    return ref;
  }

  /// Takes ownership of a node built elsewhere (for example by a planner's action template)
  /// and gives it the next id and `name`. The node must be new: not owned by any tree.
  template <std::derived_from<Node> T>
  T& adopt(std::unique_ptr<T> node, std::string_view name) {
    T& ref = *node;
    adopt_node(std::unique_ptr<Node>(std::move(node)), name);
    return ref;
  }

  /// Creates a control node or decorator of kind `T` with `children` appended in order.
  template <std::derived_from<ControlNode> T, class... Args>
  T& create(std::string_view name, std::initializer_list<Node*> children, Args&&... args) {
    T& ref = create<T>(name, std::forward<Args>(args)...);
    for (Node* c : children)
      ref.add_child(*c);
    return ref;
  }

  /// A condition whose check is `check()`. `type_id` defaults to the name's identifier characters
  /// before any '(' ("Ball Found" → "BallFound").
  template <class Check>
  Condition& condition(std::string_view name, Check check, std::string_view type_id = {}) {
    auto& c = create<FunctionCondition<Check>>(name, std::move(check));
    set_type_id(c, type_id);
    return c;
  }

  /// An action made of callables. `type_id` defaults to the name's identifier characters before any
  /// '(' ("Ball Found" → "BallFound").
  Action& action(std::string_view name, ActionHooks hooks, std::string_view type_id = {});

  /// Sets the leaf's type id (BehaviorTree.CPP's `ID`) and no ports; empty keeps the default.
  void set_type_id(Leaf& leaf, std::string_view type_id);
  /// Sets the leaf's model: its type id and its ports (an empty id keeps the current one).
  /// Models are interned: leaves with equal models share one copy.
  void set_model(Leaf& leaf, LeafModel model);

  void set_root(Node& root);
  Node* root() const { return root_; }

  // ---- running ----------------------------------------------------------------------------

  /// One tick: reads the clock, ticks the root, then starts the actions the tick reached
  /// (after every halt the tick caused; see action.hpp). Returns the root's result (FAILURE
  /// for an empty tree).
  Status tick();
  /// Halts the whole tree (everything running is preempted; all nodes become IDLE).
  void halt();
  void set_clock(Clock clock) { clock_ = std::move(clock); }
  std::uint64_t tick_count() const { return ctx_.tick_count; }
  double last_tick_time() const { return ctx_.now; }

  /// Observers are not owned and must outlive the tree or be removed first.
  void add_observer(TickObserver& observer);
  void remove_observer(TickObserver& observer);

  // ---- lookup -----------------------------------------------------------------------------

  /// Any node this tree created (attached or not); null for an unknown or erased id.
  Node* find(NodeId id) const;
  /// Attached nodes with this exact name, in depth-first (tick) order.
  std::vector<Node*> find_by_name(std::string_view name) const;
  /// Number of attached nodes.
  std::size_t size() const;
  /// Number of nodes ever created (the next id).
  std::size_t created_count() const { return nodes_.size(); }
  bool is_attached(const Node& n) const;
  const StringArena& names() const { return names_; }

  // ---- editing (never during a tick) ------------------------------------------------------

  /// Takes `n` out of the tree (halting it first if it is not IDLE) and returns where it
  /// was. `n` stays owned by the tree and keeps its id.
  Slot detach(Node& n);
  /// Puts the detached node `n` at `slot` (shifting later siblings right).
  void attach(Node& n, Slot slot);
  /// Detaches `old` and attaches the detached `replacement` where `old` was. To wrap `old`
  /// inside its replacement (PA-BT's expansion), detach `old` first, build the subtree
  /// around it, then `attach` the subtree at the returned slot.
  void replace(Node& old, Node& replacement);
  /// Moves `n` one place left among its siblings. Returns false when it is already first
  /// (or is the root). Nothing is halted: the running node keeps running.
  bool move_left(Node& n);
  /// Moves `n` out of its parent P into P's parent, just left of P. Returns false when P is
  /// the root (or `n` is). Nothing is halted.
  bool move_before_parent(Node& n);
  /// Moves `n` (with its subtree) to just left of `anchor`, in `anchor`'s parent. Returns false
  /// when `anchor` is the root, is inside `n`, or its parent is full (a decorator). Nothing is
  /// halted.
  bool move_before(Node& n, Node& anchor);
  /// Puts the detached control node `wrapper` where `n` is, and `n` into `wrapper` at
  /// `index` among the children it already has. Nothing is halted: `wrapper` takes `n`'s
  /// status, so that a later halt still reaches whatever runs inside `n`. Returns false when
  /// `n` is the root, `wrapper` is attached, or `wrapper` is full.
  bool wrap(Node& n, ControlNode& wrapper, std::size_t index);
  /// Destroys a detached node and its subtree; their ids become unknown.
  void erase(Node& n);

  /// The tick context (for advanced use: custom drivers, tests of halting).
  TickContext& context() { return ctx_; }

 private:
  class ObserverFanOut;

  void adopt_node(std::unique_ptr<Node> node, std::string_view name);
  void require_not_ticking(const char* what) const;
  void refresh_observer();

  std::vector<std::unique_ptr<Node>> nodes_;  // index = id
  StringArena names_;
  std::set<LeafModel> models_;  // node-based: stable addresses for the leaves that point here
  Node* root_ = nullptr;
  Clock clock_;
  TickContext ctx_;
  std::vector<TickObserver*> observers_;
  std::unique_ptr<ObserverFanOut> fan_out_;
  bool ticking_ = false;
};

}  // namespace pabt::bt
