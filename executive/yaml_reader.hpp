#pragma once

// Typed, checked reading of a scenario file's YAML: every read either returns a value of the
// expected type or throws ScenarioError at the offending node ("mass: expected a number, got
// 'heavy'"), and resolves random ranges on the way.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "executive/random_ranges.hpp"
#include "executive/yaml_document.hpp"
#include "world/scene_spec.hpp"

namespace pabt::executive {

/// A value in the file, with the name that messages call it by (`mass`, `size[2]`) and the
/// place they point at: the value's own place, or its key's when the value is empty
/// (yaml-cpp places an empty value at the next token, which is often on another line).
struct Item {
  YAML::Node node;
  std::string label;
  SourceMark mark;
};

/// Which numbers a key accepts.
enum class Bound {
  Any,
  Positive,     ///< > 0
  NonNegative,  ///< >= 0
  UnitInterval  ///< in [0, 1]
};

/// An interval of numbers, for keys with a documented range (value_ranges.hpp).
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  ///< (lo, hi] rather than [lo, hi]
};

/// A mapping whose keys were checked: all names, none repeated, all among the allowed ones.
class Mapping {
 public:
  /// The value of `key`, or nothing when the key is absent.
  std::optional<Item> get(std::string_view key) const;
  /// The value of `key`; throws "missing required key 'KEY' in CONTEXT" when it is absent.
  Item require(std::string_view key) const;
  bool has(std::string_view key) const { return get(key).has_value(); }
  /// Where the key itself is written (for "does not apply" and "only one of" errors).
  SourceMark key_mark(std::string_view key) const;
  /// The keys present, in file order.
  std::vector<std::string> keys() const;
  const SourceMark& mark() const { return mark_; }
  const std::string& context() const { return context_; }

 private:
  friend class YamlReader;
  struct Entry {
    std::string key;
    SourceMark key_mark;
    Item value;
  };
  std::vector<Entry> entries_;
  std::string context_;
  SourceMark mark_;
};

class YamlReader {
 public:
  YamlReader(const YamlDocument& doc, const RandomRanges& ranges) : doc_(doc), ranges_(ranges) {}

  const YamlDocument& document() const { return doc_; }
  /// The whole document, labelled `label`.
  Item root(std::string label) const;

  /// `item` as a mapping whose keys must all be among `allowed`. An empty value is an empty
  /// mapping. `context` names it in messages: "in object", "at the top level".
  Mapping mapping(const Item& item, std::string context,
                  const std::vector<std::string>& allowed) const;
  /// `item` as a mapping whose keys are names chosen by the file (arm names): (key, value)
  /// pairs in file order, keys checked to be names and not repeated.
  std::vector<std::pair<Item, Item>> entries(const Item& item, const std::string& context) const;
  /// `item` as a list of at most kMaxListLength items; an empty value is an empty list.
  /// Elements are labelled `label[i]`.
  std::vector<Item> sequence(const Item& item) const;

  /// A finite number, at most kMaxMagnitude in magnitude, within `bound`.
  double number(const Item& item, Bound bound = Bound::Any) const;
  /// A number in `range`: "must be in (0, 1000], got 5000".
  double number(const Item& item, Range range) const;
  /// An integer in [min, max].
  std::int64_t integer(const Item& item, std::int64_t min,
                       std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  /// An integer in [min, INT_MAX], for `int` fields.
  int small_integer(const Item& item, int min) const {
    return static_cast<int>(integer(item, min, std::numeric_limits<int>::max()));
  }
  /// A non-negative integer up to 2^64 - 1 (the seed: no `{uniform}` range).
  std::uint64_t unsigned_integer(const Item& item) const;
  bool boolean(const Item& item) const;
  /// Any scalar, as written.
  std::string text(const Item& item) const;
  /// A name that literals can refer to: letters, digits, `_`, `-`, `.` (not `_` alone, which
  /// for_each goals reserve).
  std::string name(const Item& item) const;
  /// A list of names.
  std::vector<std::string> names(const Item& item) const;
  /// One of `allowed`, with a suggestion when it is a near miss.
  std::string keyword(const Item& item, const std::vector<std::string>& allowed) const;
  /// A list of exactly `n` numbers.
  std::vector<double> numbers(const Item& item, std::size_t n, Bound bound = Bound::Any) const;
  /// A list of numbers of any length.
  std::vector<double> numbers(const Item& item) const;
  Eigen::Vector3d vec3(const Item& item, Bound bound = Bound::Any) const;
  Eigen::Vector2d vec2(const Item& item) const;
  /// `[r, g, b]` or `[r, g, b, a]` in [0, 1], or a colour name (`color_names()`).
  world::Color color(const Item& item) const;

  /// True when `node` is a `{uniform}` or `{choice}` range.
  bool is_random(const YAML::Node& node) const {
    return ranges_.uniform(node) != nullptr || ranges_.choice(node) != nullptr;
  }

  /// Throws ScenarioError at `item`: "LABEL: message".
  [[noreturn]] void fail(const Item& item, const std::string& message) const;

  /// Reads `item` with `read(const Item&)`. For a `{choice: [...]}` every option is read (so
  /// that a file is valid or invalid whatever the seed) and the drawn option's value returned.
  template <class Read>
  auto each_option(const Item& item, Read read) const {
    const RandomRanges::Choice* c = ranges_.choice(item.node);
    if (c == nullptr) return read(item);
    const std::size_t chosen = draw_index(c->options.size(), c->u);
    std::optional<decltype(read(item))> result;
    for (std::size_t i = 0; i < c->options.size(); ++i) {
      auto value = read(Item{c->options[i], item.label, doc_.mark(c->options[i])});
      if (i == chosen) result = std::move(value);
    }
    return *result;
  }

 private:
  Item element(const Item& list, const YAML::Node& node, std::size_t index) const;
  /// The scalar of `item` (after resolving a choice), or a "expected WHAT" error.
  const std::string& scalar(const Item& item, std::string_view what) const;
  [[noreturn]] void wrong_type(const Item& item, std::string_view what) const;
  std::string describe(const YAML::Node& node) const;
  double check_bound(const Item& item, double value, Bound bound) const;

  const YamlDocument& doc_;
  const RandomRanges& ranges_;
};

/// The colour names `color:` accepts, with their RGB values.
const std::vector<std::pair<std::string, world::Color>>& color_names();

/// True for a name that a literal can hold: letters, digits, `_`, `-`, `.`.
bool is_valid_name(std::string_view name);

}  // namespace pabt::executive
