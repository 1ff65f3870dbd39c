#include "world/urdf_text.hpp"

#include <algorithm>
#include <string_view>

namespace pabt::world {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

}  // namespace

UrdfText::UrdfText(std::string text) : text_(std::move(text)) {}

std::size_t UrdfText::line_at(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  return 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + offset, '\n'));
}

std::size_t UrdfText::tag_end(std::size_t start) const {
  char quote = 0;
  for (std::size_t j = start + 1; j < text_.size(); ++j) {
    const char c = text_[j];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return j;
    }
  }
  return std::string::npos;
}

// A scan of the tags only: malformed text is left to the parser.
template <class OnTag, class OnClose>
void UrdfText::scan_tags(OnTag on_tag, OnClose on_close) const {
  std::size_t i = text_.find('<');
  while (i != std::string::npos) {
    const std::string_view rest = std::string_view(text_).substr(i);
    std::size_t end = std::string::npos;
    bool stop = false;
    if (rest.starts_with("<!--")) {
      end = text_.find("-->", i + 4);
      if (end != std::string::npos) end += 2;
    } else if (rest.starts_with("<![CDATA[")) {
      end = text_.find("]]>", i + 9);
      if (end != std::string::npos) end += 2;
    } else if (rest.starts_with("<?") || rest.starts_with("<!")) {
      end = text_.find('>', i);
    } else if (rest.starts_with("</")) {
      end = text_.find('>', i);
      stop = on_close();
    } else {
      end = tag_end(i);
      if (end != std::string::npos) stop = on_tag(i, end);
    }
    if (stop || end == std::string::npos) return;
    i = text_.find('<', end + 1);
  }
}

std::size_t UrdfText::line_deeper_than(std::size_t max_depth) const {
  std::size_t depth = 0;
  std::size_t found = 0;
  scan_tags(
      [&](std::size_t start, std::size_t end) {
        if (text_[end - 1] == '/' || ++depth <= max_depth) return false;
        found = line_at(start);
        return true;
      },
      [&] {
        if (depth > 0) --depth;
        return false;
      });
  return found;
}

std::optional<UrdfAttribute> UrdfText::attribute_with_percent() const {
  std::optional<UrdfAttribute> found;
  const auto name_end = [&](std::size_t from, std::size_t end) {
    while (from < end && !is_space(text_[from]) && text_[from] != '=' && text_[from] != '/' &&
           text_[from] != '>')
      ++from;
    return from;
  };
  scan_tags(
      [&](std::size_t start, std::size_t end) {
        const std::size_t element_end = name_end(start + 1, end);
        std::size_t i = element_end;
        while (i < end) {
          while (i < end && (is_space(text_[i]) || text_[i] == '/'))
            ++i;
          const std::size_t attribute_end = name_end(i, end);
          const std::size_t equals = text_.find('=', attribute_end);
          if (attribute_end == i || equals == std::string::npos || equals >= end) return false;
          std::size_t open = equals + 1;
          while (open < end && is_space(text_[open]))
            ++open;
          if (open >= end || (text_[open] != '"' && text_[open] != '\'')) return false;
          const std::size_t close = text_.find(text_[open], open + 1);
          if (close == std::string::npos || close > end) return false;
          const std::string attribute = text_.substr(i, attribute_end - i);
          const std::string value = text_.substr(open + 1, close - open - 1);
          if (value.find('%') != std::string::npos && attribute != "filename") {
            found = UrdfAttribute{line_at(open), text_.substr(start + 1, element_end - start - 1),
                                  attribute, value};
            return true;
          }
          i = close + 1;
        }
        return false;
      },
      [] { return false; });
  return found;
}

std::size_t UrdfText::element_start(std::string_view kind, std::string_view name) const {
  const std::string open = "<" + std::string(kind);
  for (std::size_t i = text_.find(open); i != std::string::npos; i = text_.find(open, i + 1)) {
    const std::size_t after = i + open.size();
    if (after >= text_.size() || !is_space(text_[after])) continue;
    const std::size_t end = text_.find('>', after);
    const std::string_view tag = std::string_view(text_).substr(after, end - after);
    for (const char q : {'"', '\''}) {
      const std::string attribute = std::string("name=") + q + std::string(name) + q;
      const std::size_t at = tag.find(attribute);
      if (at != std::string_view::npos && (at == 0 || is_space(tag[at - 1]))) return i;
    }
  }
  return std::string::npos;
}

std::size_t UrdfText::line_of(std::string_view kind, std::string_view name) const {
  const std::size_t start = element_start(kind, name);
  return start == std::string::npos ? 0 : line_at(start);
}

std::size_t UrdfText::line_of(std::string_view kind, std::string_view name,
                              std::string_view attribute) const {
  const std::size_t start = element_start(kind, name);
  if (start == std::string::npos) return 0;
  const std::size_t close = text_.find("</" + std::string(kind), start);
  const std::string wanted = std::string(attribute) + "=";
  for (std::size_t at = text_.find(wanted, start); at != std::string::npos && at < close;
       at = text_.find(wanted, at + 1)) {
    if (is_space(text_[at - 1])) return line_at(at);
  }
  return line_at(start);
}

}  // namespace pabt::world
