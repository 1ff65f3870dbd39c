#include "bt/xml_reader.hpp"

#include <cctype>
#include <cstdint>

namespace pabt::bt {

const XmlAttribute* XmlElement::attribute(std::string_view attribute_name) const {
  for (const XmlAttribute& a : attributes) {
    if (a.name == attribute_name) return &a;
  }
  return nullptr;
}

namespace {

bool name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ':' ||
         static_cast<unsigned char>(c) >= 0x80;
}
bool name_char(char c) {
  return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '.';
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

class Reader {
 public:
  explicit Reader(std::string_view text) : s_(text) {}

  XmlElement document() {
    if (starts_with("<?xml")) skip_past("?>", "an unterminated XML declaration");
    misc();
    if (at_end() || peek() != '<') fail("expected the root element");
    XmlElement root = element();
    misc();
    if (!at_end()) fail(peek() == '<' ? "a second root element" : "text after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw XmlError{pos_, message}; }
  [[noreturn]] void fail_at(XmlPosition at, const std::string& message) const {
    throw XmlError{at, message};
  }

  bool at_end() const { return i_ >= s_.size(); }
  char peek() const { return s_[i_]; }
  bool starts_with(std::string_view p) const { return s_.substr(i_, p.size()) == p; }
  void advance() {
    if (s_[i_] == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else {
      ++pos_.column;
    }
    ++i_;
  }
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n && !at_end(); ++k)
      advance();
  }
  void blanks() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(peek())) != 0)
      advance();
  }
  void skip_past(std::string_view end, const char* unterminated) {
    const XmlPosition start = pos_;
    while (!at_end() && !starts_with(end))
      advance();
    if (at_end()) fail_at(start, unterminated);
    advance(end.size());
  }
  // Blanks and comments between elements.
  void misc() {
    for (;;) {
      blanks();
      if (starts_with("<!--")) {
        skip_past("-->", "an unterminated comment");
      } else {
        return;
      }
    }
  }

  std::string name() {
    if (at_end() || !name_start(peek())) fail("expected a name");
    const std::size_t start = i_;
    while (!at_end() && name_char(peek()))
      advance();
    return std::string(s_.substr(start, i_ - start));
  }

  void entity(std::string& out) {
    const XmlPosition at = pos_;
    const std::size_t end = s_.find(';', i_);
    if (end == std::string_view::npos || end - i_ > 12) fail_at(at, "a bare '&'");
    const std::string_view e = s_.substr(i_ + 1, end - i_ - 1);
    if (e == "amp") {
      out.push_back('&');
    } else if (e == "lt") {
      out.push_back('<');
    } else if (e == "gt") {
      out.push_back('>');
    } else if (e == "quot") {
      out.push_back('"');
    } else if (e == "apos") {
      out.push_back('\'');
    } else if (e.size() > 1 && e[0] == '#') {
      const bool hex = e[1] == 'x';
      std::uint32_t cp = 0;
      const std::string_view digits = e.substr(hex ? 2 : 1);
      if (digits.empty()) fail_at(at, "an empty character reference");
      for (const char c : digits) {
        const int d = std::isdigit(static_cast<unsigned char>(c)) != 0 ? c - '0'
                      : hex && std::isxdigit(static_cast<unsigned char>(c)) != 0
                          ? std::tolower(static_cast<unsigned char>(c)) - 'a' + 10
                          : -1;
        if (d < 0 || cp > 0x10FFFF) fail_at(at, "a malformed character reference");
        cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
      }
      if (cp == 0 || cp > 0x10FFFF) fail_at(at, "a character reference out of range");
      append_utf8(out, cp);
    } else {
      fail_at(at, "unknown entity '&" + std::string(e) + ";'");
    }
    advance(end + 1 - i_);
  }

  XmlElement element() {
    advance();  // '<'
    XmlElement e;
    e.at = pos_;
    e.name = name();
    for (;;) {
      const bool spaced = !at_end() && std::isspace(static_cast<unsigned char>(peek())) != 0;
      blanks();
      if (at_end()) fail_at(e.at, "the tag <" + e.name + "> is not closed");
      if (starts_with("/>")) {
        advance(2);
        return e;
      }
      if (peek() == '>') {
        advance();
        break;
      }
      if (!spaced) fail("expected a blank before the attribute");
      XmlAttribute a;
      a.at = pos_;
      a.name = name();
      if (e.attribute(a.name) != nullptr) {
        fail_at(a.at, "attribute '" + a.name + "' repeated in <" + e.name + ">");
      }
      blanks();
      if (at_end() || peek() != '=') fail("expected '=' after attribute '" + a.name + "'");
      advance();
      blanks();
      if (at_end() || (peek() != '"' && peek() != '\'')) {
        fail("the value of attribute '" + a.name + "' is not quoted");
      }
      const char quote = peek();
      advance();
      while (!at_end() && peek() != quote) {
        if (peek() == '<') fail("'<' inside the value of attribute '" + a.name + "'");
        if (peek() == '&') {
          entity(a.value);
        } else {
          a.value.push_back(peek());
          advance();
        }
      }
      if (at_end()) fail_at(a.at, "the value of attribute '" + a.name + "' is not closed");
      advance();
      e.attributes.push_back(std::move(a));
    }
    // Content: text, comments, child elements, up to the matching end tag.
    for (;;) {
      if (at_end()) fail_at(e.at, "element <" + e.name + "> is not closed");
      if (starts_with("<!--")) {
        skip_past("-->", "an unterminated comment");
      } else if (starts_with("</")) {
        const XmlPosition at = pos_;
        advance(2);
        const std::string closing = name();
        blanks();
        if (at_end() || peek() != '>') fail("expected '>' to end </" + closing);
        advance();
        if (closing != e.name) {
          fail_at(at, "</" + closing + "> closes <" + e.name + "> (line " +
                          std::to_string(e.at.line) + ")");
        }
        return e;
      } else if (starts_with("<![CDATA[") || starts_with("<!") || starts_with("<?")) {
        fail("CDATA, DTDs and processing instructions are not supported here");
      } else if (peek() == '<') {
        e.children.push_back(element());
      } else if (peek() == '&') {
        entity(e.text);
      } else {
        e.text.push_back(peek());
        advance();
      }
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
  XmlPosition pos_;
};

}  // namespace

XmlElement read_xml(std::string_view text) {
  return Reader(text).document();
}

}  // namespace pabt::bt
