#include "executive/tree_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "bt/tree.hpp"
#include "bt/xml_import.hpp"
#include "executive/scenario_loader.hpp"
#include "executive/section_readers.hpp"
#include "planner/xml_subtree.hpp"

namespace pabt::executive {

namespace {

ScenarioError xml_error(const std::filesystem::path& file, const bt::XmlError& e) {
  return ScenarioError({file, e.at.line, e.at.column}, e.message);
}

// A condition that is never ticked: the load-time check builds the tree only to check it.
struct Unbound {
  bool operator()() const { return false; }
};

}  // namespace

TreeFileSpec read_tree_file(LoadContext& ctx, const Item& item,
                            const std::filesystem::path& base_dir) {
  const YamlReader& yaml = ctx.yaml;
  const Mapping m = yaml.mapping(item, "in tree", {"file"});
  const Item file = m.require("file");
  const std::string written = yaml.text(file);
  if (written.empty()) yaml.fail(file, "expected the path of a BehaviorTree.CPP XML file");
  std::filesystem::path path(written);
  if (path.is_relative()) path = base_dir / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    fail(file.mark, "tree file '" + written + "' not found (resolved to " + path.string() + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) fail(file.mark, "tree file '" + written + "' cannot be read");
  TreeFileSpec spec{path, text.str(), file.mark};
  // The XML and its control nodes now, so that `pabt validate` finds their errors; the leaves
  // need the domain, which exists only once the world is built.
  bt::Tree scratch;
  try {
    bt::read_btcpp_xml(scratch, spec.text, [&](const bt::XmlLeaf& leaf) -> bt::Leaf& {
      return scratch.condition(leaf.name, Unbound{}, leaf.id);
    });
  } catch (const bt::XmlError& e) {
    throw xml_error(path, e);
  }
  return spec;
}

bt::Node& build_tree_file(const TreeFileSpec& spec, bt::Tree& tree, const planner::Domain& domain,
                          planner::PabtPlanner& planner) {
  try {
    return planner::read_xml_subtree(
        tree, domain, spec.text,
        [&](const planner::Literal& l, std::string_view name) -> planner::LiteralCondition& {
          return planner.make_condition(l, name);
        });
  } catch (const bt::XmlError& e) {
    throw xml_error(spec.file, e);
  }
}

std::vector<bt::Node*> tree_file_subtrees(const TreeFileSpec& spec, bt::Tree& tree,
                                          const planner::Domain& domain,
                                          planner::PabtPlanner& planner) {
  bt::Node& root = build_tree_file(spec, tree, domain, planner);
  if (root.kind() != bt::NodeKind::Sequence) return {&root};
  std::vector<bt::Node*> children(root.children().begin(), root.children().end());
  for (bt::Node* c : children)
    tree.detach(*c);
  tree.erase(root);
  return children;
}

}  // namespace pabt::executive
