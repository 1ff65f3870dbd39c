#include "executive/yaml_document.hpp"

#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <yaml-cpp/depthguard.h>

#include "executive/scenario_loader.hpp"
#include "executive/value_ranges.hpp"

namespace pabt::executive {

void fail(const SourceMark& mark, const std::string& message) {
  throw ScenarioError(mark, message);
}

YamlDocument::YamlDocument(std::filesystem::path file, std::string text, YAML::Node root)
    : file_(std::move(file)), text_(std::move(text)), root_(std::move(root)) {}

YamlDocument YamlDocument::load(const std::filesystem::path& file) {
  const SourceMark whole_file{file, 0, 0};
  std::error_code ec;
  // A folder opens as a stream on Linux and then reads as empty: reject it by kind first.
  if (!std::filesystem::is_regular_file(file, ec)) fail(whole_file, "cannot open scenario file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxScenarioBytes) {
    fail(whole_file, "the file has " + std::to_string(bytes) +
                         " bytes; a scenario file has at most " +
                         std::to_string(kMaxScenarioBytes));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(whole_file, "cannot open scenario file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) fail(whole_file, "cannot read scenario file");
  if (buffer.str().size() > kMaxScenarioBytes) {
    fail(whole_file, "the file has more than " + std::to_string(kMaxScenarioBytes) +
                         " bytes, the most a scenario file may have");
  }
  YamlDocument doc(file, buffer.str(), YAML::Node());

  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(doc.text_);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this one is "bad file".
    fail(doc.to_source_mark(e.mark),
         "malformed YAML: nested more than " + std::to_string(e.depth()) + " levels deep");
  } catch (const YAML::Exception& e) {
    fail(doc.to_source_mark(e.mark), "malformed YAML: " + e.msg);
  }
  if (documents.empty() || documents.front().IsNull()) {
    fail({file, 1, 1}, "the scenario file is empty");
  }
  if (documents.size() > 1) {
    fail(doc.mark(documents[1]), "a scenario file holds one YAML document; this is a second one");
  }
  doc.root_ = documents.front();
  return doc;
}

SourceMark YamlDocument::to_source_mark(const YAML::Mark& mark) const {
  // yaml-cpp counts from 0 and marks what it cannot place with -1.
  if (mark.line < 0 || mark.column < 0) return {file_, 0, 0};
  return {file_, mark.line + 1, mark.column + 1};
}

SourceMark YamlDocument::mark(const YAML::Node& node) const {
  return to_source_mark(node.Mark());
}

SourceMark YamlDocument::mark_inside(const YAML::Node& node, std::size_t offset) const {
  SourceMark m = mark(node);
  if (m.line == 0) return m;
  const int pos = node.Mark().pos;
  const bool quoted =
      pos >= 0 && static_cast<std::size_t>(pos) < text_.size() &&
      (text_[static_cast<std::size_t>(pos)] == '"' || text_[static_cast<std::size_t>(pos)] == '\'');
  m.column += static_cast<int>(offset) + (quoted ? 1 : 0);
  return m;
}

bool YamlDocument::followed_by_comma(const YAML::Node& node) const {
  const int pos = node.Mark().pos;
  if (!node.IsScalar() || node.Tag() != "?" || pos < 0) return false;
  std::size_t i = static_cast<std::size_t>(pos) + node.Scalar().size();
  while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t'))
    ++i;
  return i < text_.size() && text_[i] == ',';
}

}  // namespace pabt::executive
