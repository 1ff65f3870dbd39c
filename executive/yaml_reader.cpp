#include "executive/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "executive/message_text.hpp"
#include "executive/scenario_loader.hpp"
#include "executive/value_ranges.hpp"
#include "executive/yaml_scalars.hpp"

namespace pabt::executive {

namespace {

const char* bound_text(Bound bound) {
  switch (bound) {
    case Bound::Positive:
      return "must be > 0";
    case Bound::NonNegative:
      return "must be >= 0";
    case Bound::UnitInterval:
      return "must be between 0 and 1";
    case Bound::Any:
      break;
  }
  return "";
}

bool within(double v, Bound bound) {
  switch (bound) {
    case Bound::Positive:
      return v > 0.0;
    case Bound::NonNegative:
      return v >= 0.0;
    case Bound::UnitInterval:
      return v >= 0.0 && v <= 1.0;
    case Bound::Any:
      break;
  }
  return true;
}

}  // namespace

bool is_valid_name(std::string_view name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
  });
}

const std::vector<std::pair<std::string, world::Color>>& color_names() {
  static const std::vector<std::pair<std::string, world::Color>> names = {
      {"red", {0.9f, 0.1f, 0.1f, 1.0f}},      {"green", {0.1f, 0.7f, 0.2f, 1.0f}},
      {"blue", {0.1f, 0.3f, 0.9f, 1.0f}},     {"yellow", {0.95f, 0.85f, 0.1f, 1.0f}},
      {"orange", {1.0f, 0.55f, 0.0f, 1.0f}},  {"grey", {0.5f, 0.5f, 0.5f, 1.0f}},
      {"white", {1.0f, 1.0f, 1.0f, 1.0f}},    {"black", {0.0f, 0.0f, 0.0f, 1.0f}},
      {"brown", {0.55f, 0.35f, 0.17f, 1.0f}},
  };
  return names;
}

// ---- Mapping ----------------------------------------------------------------------------

std::optional<Item> Mapping::get(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return e.value;
  }
  return std::nullopt;
}

Item Mapping::require(std::string_view key) const {
  if (auto item = get(key)) return *item;
  fail(mark_, "missing required key '" + std::string(key) + "' " + context_);
}

SourceMark Mapping::key_mark(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return e.key_mark;
  }
  return mark_;
}

std::vector<std::string> Mapping::keys() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_)
    out.push_back(e.key);
  return out;
}

// ---- YamlReader -------------------------------------------------------------------------

Item YamlReader::root(std::string label) const {
  return {doc_.root(), std::move(label), doc_.mark(doc_.root())};
}

void YamlReader::fail(const Item& item, const std::string& message) const {
  executive::fail(item.mark, item.label.empty() ? message : item.label + ": " + message);
}

std::string YamlReader::describe(const YAML::Node& node) const {
  if (ranges_.uniform(node) != nullptr) return "a random {uniform} range";
  if (ranges_.choice(node) != nullptr) return "a random {choice}";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  if (!node.IsScalar()) return "nothing";
  std::string text = node.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return is_plain_scalar(node) ? "'" + text + "'" : "the string \"" + text + "\"";
}

void YamlReader::wrong_type(const Item& item, std::string_view what) const {
  fail(item, "expected " + std::string(what) + ", got " + describe(item.node));
}

const std::string& YamlReader::scalar(const Item& item, std::string_view what) const {
  if (!item.node.IsScalar()) wrong_type(item, what);
  return item.node.Scalar();
}

Mapping YamlReader::mapping(const Item& item, std::string context,
                            const std::vector<std::string>& allowed) const {
  Mapping m;
  m.context_ = std::move(context);
  m.mark_ = item.mark;
  if (item.node.IsNull()) return m;
  if (!item.node.IsMap() || ranges_.uniform(item.node) != nullptr ||
      ranges_.choice(item.node) != nullptr) {
    wrong_type(item, "a mapping");
  }
  for (const auto& entry : item.node) {
    const SourceMark key_mark = doc_.mark(entry.first);
    if (!entry.first.IsScalar()) {
      executive::fail(key_mark,
                      "expected a key name " + m.context_ + ", got " + describe(entry.first));
    }
    const std::string& key = entry.first.Scalar();
    for (const Mapping::Entry& seen : m.entries_) {
      if (seen.key == key) {
        executive::fail(key_mark, "duplicate key '" + key + "' " + m.context_ + " (first at line " +
                                      std::to_string(seen.key_mark.line) + ")");
      }
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      executive::fail(key_mark, "unknown key '" + key + "' " + m.context_ +
                                    did_you_mean(key, allowed) + "; allowed: " + join(allowed));
    }
    const YAML::Node& value = entry.second;
    m.entries_.push_back(
        {key, key_mark, Item{value, key, value.IsNull() ? key_mark : doc_.mark(value)}});
  }
  return m;
}

std::vector<std::pair<Item, Item>> YamlReader::entries(const Item& item,
                                                       const std::string& context) const {
  std::vector<std::pair<Item, Item>> out;
  if (item.node.IsNull()) return out;
  if (!item.node.IsMap() || ranges_.uniform(item.node) != nullptr ||
      ranges_.choice(item.node) != nullptr) {
    wrong_type(item, "a mapping");
  }
  for (const auto& entry : item.node) {
    const Item key{entry.first, item.label, doc_.mark(entry.first)};
    const std::string name = this->name(key);
    for (const auto& [seen, value] : out) {
      if (seen.node.Scalar() == name) {
        executive::fail(key.mark, "duplicate key '" + name + "' " + context + " (first at line " +
                                      std::to_string(seen.mark.line) + ")");
      }
    }
    const YAML::Node& value = entry.second;
    out.emplace_back(key, Item{value, name, value.IsNull() ? key.mark : doc_.mark(value)});
  }
  return out;
}

Item YamlReader::element(const Item& list, const YAML::Node& node, std::size_t index) const {
  SourceMark at = doc_.mark(node);
  if (at.line == 0) at = list.mark;
  return {node, list.label + "[" + std::to_string(index) + "]", at};
}

std::vector<Item> YamlReader::sequence(const Item& item) const {
  if (item.node.IsNull()) return {};
  if (!item.node.IsSequence()) wrong_type(item, "a list");
  if (item.node.size() > kMaxListLength) {
    fail(item, "a list of " + std::to_string(item.node.size()) + " items; at most " +
                   std::to_string(kMaxListLength) + " are supported");
  }
  std::vector<Item> out;
  std::size_t i = 0;
  for (const YAML::Node& node : item.node)
    out.push_back(element(item, node, i++));
  return out;
}

double YamlReader::check_bound(const Item& item, double value, Bound bound) const {
  if (!(std::abs(value) <= kMaxMagnitude))
    fail(item, "must be at most " + format_number(kMaxMagnitude) + " in magnitude, got " +
                   format_number(value));
  if (!within(value, bound))
    fail(item, std::string(bound_text(bound)) + ", got " + format_number(value));
  return value;
}

double YamlReader::number(const Item& item, Bound bound) const {
  if (const RandomRanges::Uniform* u = ranges_.uniform(item.node)) {
    // The whole range must be valid, not only this seed's draw.
    if (!within(u->lo, bound) || !within(u->hi, bound) || !(std::abs(u->lo) <= kMaxMagnitude) ||
        !(std::abs(u->hi) <= kMaxMagnitude)) {
      fail(item, std::string(bound_text(bound)) + ", got the range [" + format_number(u->lo) +
                     ", " + format_number(u->hi) + "]");
    }
    return draw_real(u->lo, u->hi, u->u);
  }
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, "a number");
    const std::optional<double> v = parse_real(s);
    if (v && !is_plain_scalar(it.node)) {
      fail(it, "expected a number, got the string \"" + s + "\" (write numbers without quotes)");
    }
    if (!v) wrong_type(it, "a number");
    return check_bound(it, *v, bound);
  });
}

double YamlReader::number(const Item& item, Range range) const {
  const auto inside = [&](double v) {
    return (range.lo_open ? v > range.lo : v >= range.lo) && v <= range.hi;
  };
  const std::string must = std::string("must be in ") + (range.lo_open ? "(" : "[") +
                           format_number(range.lo) + ", " + format_number(range.hi) + "], got ";
  // The whole random range must be inside, not only this seed's draw.
  if (const RandomRanges::Uniform* u = ranges_.uniform(item.node)) {
    if (!inside(u->lo) || !inside(u->hi)) {
      fail(item, must + "the range [" + format_number(u->lo) + ", " + format_number(u->hi) + "]");
    }
  }
  const double v = number(item);
  if (!inside(v)) fail(item, must + format_number(v));
  return v;
}

std::int64_t YamlReader::integer(const Item& item, std::int64_t min, std::int64_t max) const {
  const std::string at_least = "must be >= " + std::to_string(min);
  const std::string at_most = "must be <= " + std::to_string(max);
  if (const RandomRanges::Uniform* u = ranges_.uniform(item.node)) {
    const auto lo = parse_integer(u->lo_node.Scalar());
    const auto hi = parse_integer(u->hi_node.Scalar());
    if (!lo || !hi) {
      fail(item, "an integer range needs integer bounds, got [" + u->lo_node.Scalar() + ", " +
                     u->hi_node.Scalar() + "]");
    }
    if (*lo < min || *hi > max) {
      fail(item, (*lo < min ? at_least : at_most) + ", got the range [" + std::to_string(*lo) +
                     ", " + std::to_string(*hi) + "]");
    }
    return draw_integer(*lo, *hi, u->u);
  }
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, "an integer");
    const std::optional<std::int64_t> v =
        is_plain_scalar(it.node) ? parse_integer(s) : std::nullopt;
    if (!v) wrong_type(it, "an integer");
    if (*v < min) fail(it, at_least + ", got " + std::to_string(*v));
    if (*v > max) fail(it, at_most + ", got " + std::to_string(*v));
    return *v;
  });
}

std::uint64_t YamlReader::unsigned_integer(const Item& item) const {
  if (ranges_.uniform(item.node) != nullptr) wrong_type(item, "a non-negative integer");
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, "a non-negative integer");
    if (is_plain_scalar(it.node)) {
      if (const auto v = parse_unsigned(s)) return *v;
      if (parse_integer(s)) fail(it, "must be >= 0, got " + s);
    }
    wrong_type(it, "a non-negative integer");
  });
}

bool YamlReader::boolean(const Item& item) const {
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, "true or false");
    if (is_plain_scalar(it.node)) {
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    wrong_type(it, "true or false");
  });
}

std::string YamlReader::text(const Item& item) const {
  return each_option(item, [&](const Item& it) { return scalar(it, "a string"); });
}

std::string YamlReader::name(const Item& item) const {
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, "a name");
    if (s.empty()) fail(it, "expected a name, got an empty string");
    if (!is_valid_name(s)) {
      fail(it, "'" + s + "' is not a valid name: use letters, digits, '_', '-' and '.'");
    }
    if (s == "_") fail(it, "'_' is not a valid name: for_each goals use it for their objects");
    return s;
  });
}

std::vector<std::string> YamlReader::names(const Item& item) const {
  std::vector<std::string> out;
  for (const Item& element : sequence(item))
    out.push_back(name(element));
  return out;
}

std::string YamlReader::keyword(const Item& item, const std::vector<std::string>& allowed) const {
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, "one of " + join(allowed));
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      fail(it,
           "unknown value '" + s + "'" + did_you_mean(s, allowed) + "; allowed: " + join(allowed));
    }
    return s;
  });
}

std::vector<double> YamlReader::numbers(const Item& item) const {
  std::vector<double> out;
  for (const Item& element : sequence(item))
    out.push_back(number(element));
  return out;
}

std::vector<double> YamlReader::numbers(const Item& item, std::size_t n, Bound bound) const {
  const std::string what = "a list of " + std::to_string(n) + " numbers";
  if (!item.node.IsSequence() || ranges_.uniform(item.node) != nullptr) wrong_type(item, what);
  if (item.node.size() != n) {
    fail(item, "expected " + what + ", got " + std::to_string(item.node.size()));
  }
  std::vector<double> out;
  for (const Item& element : sequence(item))
    out.push_back(number(element, bound));
  return out;
}

Eigen::Vector3d YamlReader::vec3(const Item& item, Bound bound) const {
  const std::vector<double> v = numbers(item, 3, bound);
  return {v[0], v[1], v[2]};
}

Eigen::Vector2d YamlReader::vec2(const Item& item) const {
  const std::vector<double> v = numbers(item, 2);
  return {v[0], v[1]};
}

world::Color YamlReader::color(const Item& item) const {
  const std::string what = "a colour: a name (" + [] {
    std::vector<std::string> names;
    for (const auto& [name, rgb] : color_names())
      names.push_back(name);
    return join(names);
  }() + ") or [r, g, b] / [r, g, b, a] in 0..1";
  if (item.node.IsSequence()) {
    if (item.node.size() != 3 && item.node.size() != 4) {
      fail(item, "expected " + what + ", got a list of " + std::to_string(item.node.size()));
    }
    const std::vector<Item> elements = sequence(item);
    world::Color c;
    c.r = static_cast<float>(number(elements[0], Bound::UnitInterval));
    c.g = static_cast<float>(number(elements[1], Bound::UnitInterval));
    c.b = static_cast<float>(number(elements[2], Bound::UnitInterval));
    if (elements.size() == 4) c.a = static_cast<float>(number(elements[3], Bound::UnitInterval));
    return c;
  }
  return each_option(item, [&](const Item& it) {
    const std::string& s = scalar(it, what);
    std::vector<std::string> known;
    for (const auto& [name, rgb] : color_names()) {
      if (name == s) return rgb;
      known.push_back(name);
    }
    fail(it, "unknown colour '" + s + "'" + did_you_mean(s, known) + "; use one of " + join(known) +
                 ", or [r, g, b] / [r, g, b, a] in 0..1");
  });
}

}  // namespace pabt::executive
