#pragma once

#include <string>
#include <string_view>

namespace pabt::bt {

/// `text` with the five characters XML reserves (& < > " ') written as entities, so that it can
/// stand in an attribute value or in element text. Header-only: the SVG plots use it too.
inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

}  // namespace pabt::bt
