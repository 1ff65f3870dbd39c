#include "executive/scenario_loader.hpp"

namespace pabt::executive {

namespace {

// The promise is one line per error: a message that quotes a multi-line YAML scalar or a
// URDF loader's report must not break it, and one that quotes a NUL byte (raw or written
// "\0" in a quoted scalar) must not end at it, as what() is read up to the first NUL.
std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      out += ' ';
    } else if (c == '\0') {
      out += "\\0";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

ScenarioError::ScenarioError(SourceMark mark, const std::string& message)
    : std::runtime_error(mark.to_string() + ": " + one_line(message)),
      mark_(std::move(mark)),
      message_(one_line(message)) {}

}  // namespace pabt::executive
