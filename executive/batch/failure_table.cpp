#include "executive/batch/failure_table.hpp"

#include <map>
#include <ostream>
#include <tuple>

#include "executive/batch/text_table.hpp"

namespace pabt::batch {

std::vector<FailureCount> count_failure_classes(const std::vector<ResultLine>& lines) {
  std::map<std::tuple<std::string, std::string, std::string>, FailureCount> by_key;
  for (const ResultLine& l : lines) {
    if (l.undisturbed || l.failure_class.empty()) continue;
    FailureCount& c = by_key[{l.scenario, l.executive, l.failure_class}];
    c.scenario = l.scenario;
    c.executive = l.executive;
    c.failure_class = l.failure_class;
    ++c.runs;
    if (l.success) ++c.expected;
  }
  std::vector<FailureCount> out;
  for (auto& [key, c] : by_key)
    out.push_back(std::move(c));
  return out;
}

void print_failure_classes(const std::vector<ResultLine>& lines, std::ostream& out, bool markdown) {
  const std::vector<FailureCount> counts = count_failure_classes(lines);
  out << "\n";
  if (counts.empty()) {
    out << "failure classes: none (every run reached its goal)\n";
    return;
  }
  using A = TextTable::Align;
  TextTable table({{"scenario", A::Left},
                   {"executive", A::Left},
                   {"failure class", A::Left},
                   {"runs"},
                   {"expected"}});
  std::map<std::string, std::size_t> totals;
  for (const FailureCount& c : counts) {
    table.add_row({c.scenario, c.executive, c.failure_class, std::to_string(c.runs),
                   std::to_string(c.expected)});
    totals[c.failure_class] += c.runs;
  }
  table.print(out, markdown);
  out << (markdown ? "\n" : "") << "failure classes:";
  const char* sep = " ";
  for (const auto& [cls, n] : totals) {
    out << sep << cls << " " << n;
    sep = ", ";
  }
  out << ". expected: of them, runs whose outcome was the scenario's expected one.\n";
}

}  // namespace pabt::batch
