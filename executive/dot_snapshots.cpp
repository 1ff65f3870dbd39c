#include "executive/dot_snapshots.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bt/dot_export.hpp"

namespace pabt::executive {

namespace {

// A file-name-friendly version of a label: letters, digits and a few marks kept.
std::string file_safe(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' ||
                      c == '(' || c == ')' || c == '#' || c == ',' || c == '.';
    out.push_back(keep ? c : '_');
  }
  return out.substr(0, 80);
}

}  // namespace

DotSnapshots::DotSnapshots(std::filesystem::path dir, bool svg) : dir_(std::move(dir)), svg_(svg) {
  if (!dir_.empty()) std::filesystem::create_directories(dir_);
}

std::filesystem::path DotSnapshots::write(const bt::Tree& tree, const std::string& label,
                                          const std::string& title, bt::NodeId newest_subtree) {
  if (!enabled()) return {};
  std::ostringstream name;
  name << std::setw(3) << std::setfill('0') << ++count_ << "-" << file_safe(label) << ".dot";
  const std::filesystem::path path = dir_ / name.str();
  std::ofstream out(path);
  bt::write_dot(tree, out,
                {.graph_name = label,
                 .title = title,
                 .show_ids = true,
                 .legend = true,
                 .newest_subtree = newest_subtree});
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write the DOT snapshot");
  if (svg_) render_svg(path);
  return path;
}

bool render_svg(const std::filesystem::path& dot_file) {
  std::filesystem::path svg = dot_file;
  svg.replace_extension(".svg");
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    const std::string in = dot_file.string(), out = svg.string();
    execlp("dot", "dot", "-Tsvg", in.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << dot_file.string()
              << ": could not render SVG with Graphviz 'dot' (is the "
                 "'graphviz' package installed?)\n";
    return false;
  }
  return true;
}

}  // namespace pabt::executive
