#include "executive/yaml_document.hpp"

#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "executive/scenario_loader.hpp"
#include "executive/value_ranges.hpp"

namespace pabt::executive {

void fail(const SourceMark& mark, const std::string& message) {
  throw ScenarioError(mark, message);
}

namespace {

/// Records where each document of a stream starts, and where its root node is written.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  std::vector<YAML::Mark> roots;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (roots.size() < starts.size()) roots.push_back(mark);
  }
};

/// Where the stream's documents start, reading at most two of them. yaml-cpp 0.7's LoadAll
/// never returns on a stream whose next token is a flow entry (a stray ','): it yields empty
/// documents without consuming the token. So the documents are counted here, with a bound,
/// and a document that starts where the one before it started is an error at that place.
DocumentStarts first_documents(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts handler;
  while (handler.starts.size() < 2 && parser.HandleNextDocument(handler)) {
  }
  return handler;
}

}  // namespace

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

  YAML::Node root;
  try {
    const DocumentStarts documents = first_documents(doc.text_);
    const std::vector<YAML::Mark>& starts = documents.starts;
    if (starts.size() > 1) {
      const YAML::Mark& second = starts[1];
      if (second.pos == starts[0].pos) {
        const auto at = static_cast<std::size_t>(second.pos < 0 ? 0 : second.pos);
        fail(doc.to_source_mark(second),
             "malformed YAML: unexpected '" +
                 (at < doc.text_.size() ? std::string(1, doc.text_[at]) : std::string()) +
                 "' where a document should start");
      }
      fail(doc.to_source_mark(documents.roots.size() > 1 ? documents.roots[1] : second),
           "a scenario file holds one YAML document; this is a second one");
    }
    root = YAML::Load(doc.text_);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this one is "bad file".
    fail(doc.to_source_mark(e.mark),
         "malformed YAML: nested more than " + std::to_string(e.depth()) + " levels deep");
  } catch (const YAML::Exception& e) {
    fail(doc.to_source_mark(e.mark), "malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) fail({file, 1, 1}, "the scenario file is empty");
  doc.root_ = root;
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
