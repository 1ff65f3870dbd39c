#include "planner/conflict.hpp"

#include <algorithm>

#include "planner/effects.hpp"
#include "planner/literal_condition.hpp"

namespace pabt::planner {

namespace {

bool is_sequence(const bt::Node* n) {
  return n != nullptr &&
         (n->kind() == bt::NodeKind::Sequence || n->kind() == bt::NodeKind::SequenceWithMemory);
}

// Does `effect` make `literal` false? (A negated literal: when it adds the positive.)
bool deletes(const ActionEffects& effect, const Literal& literal) {
  return makes_false(effect.adds, effect.deletes, literal);
}

const ActionEffects* deleter_of(const Literal& literal, const std::vector<ActionEffects>& effects) {
  for (const ActionEffects& e : effects) {
    if (deletes(e, literal)) return &e;
  }
  return nullptr;
}

// The effect that makes the disjunction `node` false (see `find_conflict`), or null.
const ActionEffects* undoer_of_disjunction(const bt::Node& node,
                                           const std::vector<ActionEffects>& effects,
                                           const LiteralIndex& literals) {
  const std::vector<const Literal*> all = literals.alternatives(node);
  const std::vector<const Literal*> relied = literals.relied_on(node);
  for (const ActionEffects& e : effects) {
    const bool undoes = std::all_of(relied.begin(), relied.end(), [&](const Literal* l) {
      return makes_false(e.adds, e.deletes, *l);
    });
    const bool keeps = std::any_of(all.begin(), all.end(), [&](const Literal* l) {
      return makes_true(e.adds, e.deletes, *l);
    });
    if (undoes && !keeps) return &e;
  }
  return nullptr;
}

// The leftmost sibling left of `branch` in `parent` (a Sequence) that one of the effects
// makes false, from index `from` on.
std::optional<ConflictReport> leftmost_conflict_in(const bt::ControlNode& parent,
                                                   const bt::Node& branch,
                                                   const std::vector<ActionEffects>& effects,
                                                   const LiteralIndex& literals) {
  const auto siblings = parent.children();
  for (auto left_it = siblings.begin(); left_it != siblings.end() && *left_it != &branch;
       ++left_it) {
    const bt::Node* left = *left_it;
    if (!literals.alternatives(*left).empty()) {
      if (const ActionEffects* e = undoer_of_disjunction(*left, effects, literals)) {
        return ConflictReport{e->action, std::string(left->name()), left->id()};
      }
      continue;
    }
    const Literal* needed = literals.achieved_by(*left);
    if (needed == nullptr) continue;
    if (const Literal* served = literals.served_by(*left)) {
      bool served_before_branch = false;
      for (auto s = left_it + 1; !served_before_branch && s != siblings.end() && *s != &branch;
           ++s) {
        const Literal* l = literals.achieved_by(**s);
        served_before_branch = l != nullptr && *l == *served;
      }
      if (served_before_branch) continue;
    }
    if (const ActionEffects* e = deleter_of(*needed, effects)) {
      return ConflictReport{e->action, needed->to_string(), left->id()};
    }
  }
  return std::nullopt;
}

// The child of the root that holds `n` (`n` itself when it is one), or null when `n` is the
// root or the root is not a Sequence.
bt::Node* goal_subtree_of(const bt::Tree& tree, bt::Node& n) {
  bt::Node* goal = &n;
  while (goal->parent() != nullptr && goal->parent() != tree.root())
    goal = goal->parent();
  return goal->parent() != nullptr && is_sequence(goal->parent()) ? goal : nullptr;
}

}  // namespace

bool move_goal_ahead(bt::Tree& tree, bt::Node& subtree, const std::vector<ActionEffects>& effects,
                     const LiteralIndex& literals, std::size_t protected_root_children,
                     std::vector<PriorityMove>& moves) {
  bt::Node* goal = goal_subtree_of(tree, subtree);
  if (goal == nullptr) return false;
  bt::ControlNode& root = *goal->parent();
  const auto conflict = leftmost_conflict_in(root, *goal, effects, literals);
  if (!conflict) return false;
  bt::Node* undone = tree.find(conflict->blocked_by);
  if (undone == nullptr || root.index_of(*undone) < protected_root_children) return false;
  tree.move_before(*goal, *undone);
  moves.push_back({PriorityMove::Kind::Left, goal->id(), root.id(), root.index_of(*goal)});
  return true;
}

void LiteralIndex::add(const LiteralCondition& condition) {
  if (by_id_.size() <= condition.id()) by_id_.resize(condition.id() + 1, nullptr);
  by_id_[condition.id()] = &condition.literal();
}

void LiteralIndex::add_guard(const bt::Node& guard) {
  if (guards_.size() <= guard.id()) guards_.resize(guard.id() + 1, false);
  guards_[guard.id()] = true;
}

bool LiteralIndex::is_guard(const bt::Node& node) const {
  // The kind first: most nodes a conflict check reads are conditions.
  return node.kind() == bt::NodeKind::Fallback && node.id() < guards_.size() &&
         guards_[node.id()] && node.children().size() == 2;
}

void LiteralIndex::add_disjunction(const bt::Node& disjunction) {
  if (disjunctions_.size() <= disjunction.id()) disjunctions_.resize(disjunction.id() + 1, false);
  disjunctions_[disjunction.id()] = true;
}

bool LiteralIndex::is_disjunction(const bt::Node& node) const {
  return node.kind() == bt::NodeKind::Fallback && node.id() < disjunctions_.size() &&
         disjunctions_[node.id()];
}

std::vector<const Literal*> LiteralIndex::alternatives(const bt::Node& node) const {
  std::vector<const Literal*> out;
  if (!is_disjunction(node)) return out;
  for (const bt::Node* child : node.children()) {
    if (const Literal* l = achieved_by(*child)) out.push_back(l);
  }
  return out;
}

std::vector<const Literal*> LiteralIndex::relied_on(const bt::Node& node) const {
  if (!is_disjunction(node)) return {};
  const auto kids = node.children();
  for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
    if ((*it)->kind() != bt::NodeKind::PpaFallback) continue;
    if (const Literal* l = achieved_by(**it)) return {l};
  }
  return alternatives(node);
}

const Literal* LiteralIndex::served_by(const bt::Node& node) const {
  return is_guard(node) ? achieved_by(*node.children()[0]) : nullptr;
}

const Literal* LiteralIndex::achieved_by(const bt::Node& node) const {
  if (node.kind() == bt::NodeKind::PpaFallback) {
    const auto kids = node.children();
    return kids.empty() ? nullptr : achieved_by(*kids.front());
  }
  if (node.kind() == bt::NodeKind::Condition) {
    return node.id() < by_id_.size() ? by_id_[node.id()] : nullptr;
  }
  return is_guard(node) ? achieved_by(*node.children()[1]) : nullptr;
}

std::optional<ConflictReport> find_conflict(const bt::Node& unit,
                                            const std::vector<ActionEffects>& effects,
                                            const LiteralIndex& literals) {
  for (const bt::Node* branch = &unit; branch->parent() != nullptr; branch = branch->parent()) {
    const bt::ControlNode* parent = branch->parent();
    if (!is_sequence(parent)) continue;
    if (auto c = leftmost_conflict_in(*parent, *branch, effects, literals)) return c;
  }
  return std::nullopt;
}

bool increase_priority(bt::Tree& tree, bt::Node& subtree, const std::vector<ActionEffects>& effects,
                       const LiteralIndex& literals, std::size_t protected_root_children,
                       int max_moves, std::vector<PriorityMove>& moves,
                       const GuardMaker& make_guard) {
  bt::Node* unit = &subtree;
  auto record = [&](PriorityMove::Kind kind) {
    moves.push_back({kind, unit->id(), unit->parent()->id(), unit->parent()->index_of(*unit)});
  };
  // Between goals, the goal that undoes another moves ahead of it whole, first: the levels
  // below then only order its own steps.
  if (max_moves > 0 &&
      move_goal_ahead(tree, subtree, effects, literals, protected_root_children, moves))
    --max_moves;
  for (int step = 0; step < max_moves; ++step) {
    const std::optional<ConflictReport> conflict = find_conflict(*unit, effects, literals);
    if (!conflict) return true;
    bt::ControlNode* parent = unit->parent();
    const std::size_t first_allowed = parent == tree.root() ? protected_root_children : 0;
    // Within its Sequence the unit moves just left of the leftmost sibling it conflicts with
    // (the steps of one place left at a time, taken as one jump), and past nothing else: a
    // precondition that no effect undoes keeps its place ahead of the unit. The first
    // precondition of an alternative can be what makes it apply at all (`blocks(object,
    // place)` of a MoveAside): moved behind the unit, the unit would run for an alternative
    // that no longer applies.
    if (is_sequence(parent)) {
      if (const auto here = leftmost_conflict_in(*parent, *unit, effects, literals)) {
        const std::size_t target =
            std::max(first_allowed, parent->index_of(*tree.find(here->blocked_by)));
        if (parent->index_of(*unit) > target) {
          tree.move_before(*unit, parent->child(target));
          record(PriorityMove::Kind::Left);
          continue;
        }
      }
    }
    // No conflict left in its own Sequence: the conflict is above, and the unit climbs. Find Q,
    // the enclosing subtree that sits in a Sequence.
    bt::Node* carrier = parent;
    while (carrier != nullptr && !is_sequence(carrier->parent()))
      carrier = carrier->parent();
    if (carrier == nullptr) return false;  // at the root: nowhere left to go
    const bt::Node* blocker = tree.find(conflict->blocked_by);
    if (is_sequence(parent) && blocker != nullptr && blocker->parent() == carrier->parent()) {
      tree.move_before(*unit, *carrier);  // hoisted to the level of the condition
      if (const Literal* served = literals.achieved_by(*carrier); served != nullptr) {
        bt::ControlNode& guard = make_guard(*served);  // needed only until `served` holds
        if (tree.wrap(*unit, guard, guard.child_count())) unit = &guard;
      }
      record(PriorityMove::Kind::Up);
    } else {
      unit = carrier;  // Q carries the unit up
      record(PriorityMove::Kind::Carry);
    }
  }
  return !find_conflict(*unit, effects, literals);
}

}  // namespace pabt::planner
