#include "executive/scenario.hpp"

namespace pabt::executive {

std::string SourceMark::to_string() const {
  std::string out = file.string();
  // A mark without a line (a file that cannot be opened) names only the file.
  if (line <= 0) return out;
  out += ':' + std::to_string(line);
  if (column > 0) out += ':' + std::to_string(column);
  return out;
}

void remove_disturbances(Scenario& s) {
  s.world.events.clear();
  s.world.faults.clear();
}

}  // namespace pabt::executive
