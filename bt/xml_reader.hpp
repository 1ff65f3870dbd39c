#pragma once

// A small XML reader for behavior-tree files: elements, attributes, text, comments and the
// XML declaration, with the line and column of every element and attribute, so that errors in
// a hand-written tree can say FILE:LINE:COL. No DTDs, CDATA, namespaces or processing
// instructions beyond the declaration: BehaviorTree.CPP files use none. (tinyxml2 reports
// lines only, and bt/ uses the standard library only.)

#include <string>
#include <string_view>
#include <vector>

namespace pabt::bt {

/// 1-based line and column (in bytes) in the text that was read.
struct XmlPosition {
  int line = 1;
  int column = 1;
};

struct XmlAttribute {
  std::string name;
  std::string value;  ///< entities resolved
  XmlPosition at;     ///< of the attribute's name
};

struct XmlElement {
  std::string name;
  XmlPosition at;  ///< of the element's name, just after '<'
  std::vector<XmlAttribute> attributes;
  std::vector<XmlElement> children;
  std::string text;  ///< the character data directly inside, entities resolved

  /// The attribute called `name`, or null.
  const XmlAttribute* attribute(std::string_view name) const;
};

/// What is wrong with a document, and where.
struct XmlError {
  XmlPosition at;
  std::string message;
};

/// Reads a document with one root element. Throws XmlError when it is not well formed.
XmlElement read_xml(std::string_view text);

}  // namespace pabt::bt
