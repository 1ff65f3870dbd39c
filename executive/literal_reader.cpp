#include "executive/literal_reader.hpp"
#include "executive/message_text.hpp"

#include <algorithm>
#include <cctype>

namespace pabt::executive {

namespace {

bool is_token_char(char c) {  // as planner::parse_literal reads names
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' ||
         c == '#';
}

std::optional<NameType> name_type(const std::string& param_type) {
  if (param_type == "object") return NameType::Object;
  if (param_type == "region") return NameType::Region;
  if (param_type == "arm") return NameType::Arm;
  if (param_type == "place") return NameType::Place;
  if (param_type == "mover") return NameType::Mover;
  return std::nullopt;
}

const PredicateSignature* find_predicate(const LoadOptions& options, const std::string& name) {
  for (const PredicateSignature& p : options.predicates) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

class LiteralChecker {
 public:
  LiteralChecker(LoadContext& ctx, const Item& item, LiteralUse use)
      : ctx_(ctx), item_(item), use_(use) {}

  planner::Literal read() {
    const std::string text = ctx_.yaml.text(item_);
    planner::LiteralSyntaxError error;
    planner::Literal literal = planner::parse_literal(text, &error);
    if (literal.predicate.empty()) syntax_error(text, error);
    offsets_ = literal_token_offsets(text);
    // parse_literal and literal_token_offsets split names alike; should they ever disagree,
    // errors point at the literal's start rather than past the end of the offsets.
    offsets_.resize(literal.args.size() + 1, 0);
    check_placeholders(literal);
    if (use_ != LiteralUse::ActionName && !ctx_.options.predicates.empty()) {
      check_signature(literal);
    }
    return literal;
  }

 private:
  SourceMark at(std::size_t offset) const {
    return ctx_.yaml.document().mark_inside(item_.node, offset);
  }
  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
    fail(at(offset), item_.label + ": " + message);
  }

  [[noreturn]] void syntax_error(const std::string& text, const planner::LiteralSyntaxError& e) {
    std::string message = "bad literal '" + text + "': " + e.message;
    // In a flow list, [in_region(cube, zone)] is two items, "in_region(cube" and "zone)".
    if (e.column >= text.size() && ctx_.yaml.document().followed_by_comma(item_.node)) {
      message += " (inside [...], quote a literal: the comma ends the list item)";
    }
    fail_at(e.column, message);
  }

  void check_placeholders(const planner::Literal& literal) const {
    bool has_placeholder = false;
    for (std::size_t i = 0; i < literal.args.size(); ++i) {
      const std::string& arg = literal.args[i];
      if (arg == planner::kWildcard &&
          (use_ == LiteralUse::Goal || use_ == LiteralUse::GoalTemplate)) {
        fail_at(offsets_[i + 1],
                "a goal must be ground: '*' is not allowed in '" + literal.to_string() + "'");
      }
      if (arg == "_") {
        if (use_ != LiteralUse::GoalTemplate && use_ != LiteralUse::ActionName) {
          const std::string where = "'" + literal.to_string() + "'";
          fail_at(offsets_[i + 1],
                  "'_' stands for the objects of a for_each goal; it is not allowed in " + where);
        }
        has_placeholder = true;
      }
    }
    if (use_ == LiteralUse::GoalTemplate && !has_placeholder) {
      fail_at(0, "a for_each goal uses '_' for each tagged object; '" + literal.to_string() +
                     "' has none");
    }
  }

  void check_signature(const planner::Literal& literal) {
    const PredicateSignature* p = find_predicate(ctx_.options, literal.predicate);
    if (p == nullptr) {
      std::vector<std::string> known;
      for (const PredicateSignature& s : ctx_.options.predicates)
        known.push_back(s.name);
      fail_at(0, "unknown predicate '" + literal.predicate + "'" +
                     did_you_mean(literal.predicate, known) + "; known: " + join(known));
    }
    if (p->param_types.size() != literal.args.size()) {
      const std::size_t n = p->param_types.size();
      fail_at(0, p->name + " takes " + std::to_string(n) + (n == 1 ? " argument" : " arguments") +
                     (n == 0 ? "" : " (" + join(p->param_types) + ")") + ", got " +
                     std::to_string(literal.args.size()));
    }
    for (std::size_t i = 0; i < literal.args.size(); ++i) {
      const std::string& arg = literal.args[i];
      const std::string& type = p->param_types[i];
      if (arg == planner::kWildcard) continue;
      if (arg == "_") {
        if (type != "object" && type != "place") {
          fail_at(offsets_[i + 1], "'_' stands for an object, but argument " +
                                       std::to_string(i + 1) + " of " + p->name + " is " +
                                       (type == "arm" ? "an " : "a ") + type);
        }
        continue;
      }
      if (const ParameterType* own = find_parameter_type(ctx_.options, type)) {
        check_value(*own, arg, offsets_[i + 1]);
        continue;
      }
      // load_scenario checked every parameter type before reading the file.
      ctx_.check_later(*name_type(type), arg, at(offsets_[i + 1]), item_.label);
    }
  }

  // A name of the domain's own type is known before the file is read: checked at once.
  void check_value(const ParameterType& type, const std::string& arg, std::size_t offset) const {
    if (type.values.empty() ||
        std::find(type.values.begin(), type.values.end(), arg) != type.values.end()) {
      return;
    }
    fail_at(offset, "unknown " + type.name + " '" + arg + "'" + did_you_mean(arg, type.values) +
                        "; known: " + join(type.values));
  }

  LoadContext& ctx_;
  const Item& item_;
  LiteralUse use_;
  std::vector<std::size_t> offsets_;
};

}  // namespace

std::vector<std::size_t> literal_token_offsets(std::string_view text) {
  std::vector<std::size_t> offsets;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '*') {
      offsets.push_back(i++);
    } else if (is_token_char(text[i])) {
      offsets.push_back(i);
      while (i < text.size() && is_token_char(text[i]))
        ++i;
    } else {
      ++i;
    }
  }
  return offsets;
}

bool is_known_parameter_type(const std::string& type) {
  return name_type(type).has_value();
}

const ParameterType* find_parameter_type(const LoadOptions& options, const std::string& name) {
  for (const ParameterType& t : options.types) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

planner::Literal read_literal(LoadContext& ctx, const Item& item, LiteralUse use) {
  return ctx.yaml.each_option(
      item, [&](const Item& option) { return LiteralChecker(ctx, option, use).read(); });
}

std::string read_action_pattern(LoadContext& ctx, const Item& item) {
  const std::string text = ctx.yaml.text(item);
  auto fail_at = [&](std::size_t offset, const std::string& message) {
    fail(ctx.yaml.document().mark_inside(item.node, offset),
         item.label + ": bad action name '" + text + "': " + message);
  };
  if (text.empty()) fail_at(0, "it is empty");
  int depth = 0;
  bool closed = false;  // the outermost parenthesis has closed
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (closed && c != ' ') fail_at(i, "unexpected text after ')'");
    const bool name_char = is_token_char(c) || c == '#' || c == '*';
    if (i == 0 && !name_char) fail_at(0, "expected an action name");
    if (c == '(') {
      ++depth;
    } else if (c == ')') {
      if (--depth < 0) fail_at(i, "')' without '('");
      closed = depth == 0;
    } else if (!name_char && c != ',' && c != ' ') {
      fail_at(i, std::string("unexpected character '") + c + "'");
    }
  }
  if (depth > 0) fail_at(text.size(), "missing ')'");
  return text;
}

}  // namespace pabt::executive
