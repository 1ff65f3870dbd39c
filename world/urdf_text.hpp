#pragma once

// What the URDF reader needs from a file's text that urdfdom does not give: a bound on the
// element nesting checked before parsing (tinyxml2 recurses once per level, so a file nested
// tens of thousands deep overflows the stack), the attribute values urdfdom must not see (it
// passes some of them to printf as the format), and the line each link and joint is written on
// (urdfdom's model keeps no lines, so its errors and ours would otherwise name none).

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace pabt::world {

/// Deeper nesting than this is refused before the XML parser sees the file. A URDF nests five
/// levels (robot, link, collision, geometry, box); the bound leaves room for comments' and
/// extensions' elements.
inline constexpr std::size_t kMaxUrdfDepth = 100;

/// An attribute as written: `<mass value="%n"/>` is element "mass", attribute "value".
struct UrdfAttribute {
  std::size_t line = 0;  // 1-based, of the value
  std::string element;
  std::string attribute;
  std::string value;
};

class UrdfText {
 public:
  explicit UrdfText(std::string text);

  const std::string& text() const { return text_; }
  /// The line (1-based) where the element nesting first exceeds `max_depth`, or 0.
  std::size_t line_deeper_than(std::size_t max_depth) const;
  /// The first attribute whose value holds a '%', other than a `filename` (a URI may be
  /// percent-encoded). urdfdom writes the value of a number it cannot parse (a mass, an
  /// origin, a box size, a colour) into its error message and hands that message to
  /// console_bridge as a printf format: "%n" aborts the program, "%s" reads stray memory.
  std::optional<UrdfAttribute> attribute_with_percent() const;
  /// The line of `<link name="NAME"` (`kind` "link") or `<joint name="NAME"` ("joint"), or 0.
  std::size_t line_of(std::string_view kind, std::string_view name) const;
  /// The line where `attribute="value"` first appears inside the element `kind` named `name`
  /// (the `<inertial>` or `<box>` that is wrong), or the element's own line.
  std::size_t line_of(std::string_view kind, std::string_view name,
                      std::string_view attribute) const;

 private:
  std::size_t line_at(std::size_t offset) const;
  /// The end ('>') of the tag that starts at `start` ('<'), or npos; quoted values may hold '>'.
  std::size_t tag_end(std::size_t start) const;
  /// Calls `on_tag(start, end)` for every start tag (`<name ...>` or `<name .../>`) and
  /// `on_close()` for every end tag, skipping comments, CDATA, declarations and processing
  /// instructions; stops when a callback returns true or the text ends in an unclosed tag.
  template <class OnTag, class OnClose>
  void scan_tags(OnTag on_tag, OnClose on_close) const;
  std::size_t element_start(std::string_view kind, std::string_view name) const;

  std::string text_;
};

}  // namespace pabt::world
