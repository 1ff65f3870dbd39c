#include "executive/replay/replay_page.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bt/dot_export.hpp"
#include "bt/xml_escape.hpp"
#include "executive/dot_snapshots.hpp"
#include "executive/replay/page_meshes.hpp"

namespace pabt::executive::replay {

// The page's template, stylesheet and script (executive/replay/, embedded by CMake).
extern const std::string_view kPageTemplate;
extern const std::string_view kReplayCss;
extern const std::string_view kReplayJs;

namespace {

using Json = nlohmann::ordered_json;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- the tree's versions as DOT, rendered in one Graphviz run ------------------------------

struct TreeVersion {
  double t = 0.0;
  std::vector<bt::DotNode> nodes;
  std::string label;                   // what made it: "expansion of holding(arm, cube)"
  bt::NodeId newest = bt::kNoNode;     // the subtree the last expansion grew
  std::set<bt::NodeId> ran_or_failed;  // never folded: RUNNING or FAILURE at a tick shown
  // SUCCESS at every tick of this version (unset before its first tick): the roots a drawing
  // may fold as finished.
  std::optional<std::set<bt::NodeId>> succeeded;
};

// What a drawing must leave unfolded, and may fold as finished, over every tick it serves: its
// own version's and those of the versions without a drawing that show it.
struct DrawingMarks {
  std::set<bt::NodeId> keep;
  std::set<bt::NodeId> succeeded;
};

// A trace's node table row [id, parent, kind, name(, label)] as the DOT writer takes it.
bt::DotNode dot_node(const Json& row) {
  bt::DotNode n;
  n.id = row.at(0).get<bt::NodeId>();
  n.parent = row.at(1).is_null() ? bt::kNoNode : row.at(1).get<bt::NodeId>();
  const std::string kind = row.at(2).get<std::string>();
  const auto k = bt::node_kind_from_string(kind);
  if (!k) throw std::invalid_argument("unknown node kind '" + kind + "'");
  n.kind = *k;
  n.name = row.at(3).get<std::string>();
  n.symbol = row.size() > 4 ? row.at(4).get<std::string>() : n.name;
  return n;
}

// The DOT of one version, written by bt/dot_export.hpp as snapshots are, with every node IDLE
// (white): the page fills nodes with their status at the tick shown.
std::string version_dot(const TreeVersion& v, std::size_t index, const DrawingMarks& marks,
                        const PageOptions& options) {
  std::ostringstream o;
  bt::write_dot(v.nodes, o,
                {.graph_name = "v" + std::to_string(index),
                 .title = "",
                 .show_ids = true,
                 .legend = false,
                 .newest_subtree = v.newest,
                 .max_children = options.max_tree_children,
                 .keep = marks.keep,
                 .fold_finished = options.fold_finished,
                 .succeeded = marks.succeeded});
  return o.str();
}

// The marks of each drawn version: a drawing serves its own ticks and those of the versions
// before it that have none (`versions_to_draw`).
std::vector<DrawingMarks> drawing_marks(const std::vector<TreeVersion>& versions,
                                        const std::vector<bool>& draw) {
  std::vector<DrawingMarks> marks(versions.size());
  std::optional<std::set<bt::NodeId>> succeeded;  // over the versions gathered so far
  std::set<bt::NodeId> keep;
  for (std::size_t i = 0; i < versions.size(); ++i) {
    const TreeVersion& v = versions[i];
    keep.insert(v.ran_or_failed.begin(), v.ran_or_failed.end());
    if (v.succeeded) {
      if (!succeeded) {
        succeeded = *v.succeeded;
      } else {
        std::set<bt::NodeId> both;
        std::set_intersection(succeeded->begin(), succeeded->end(), v.succeeded->begin(),
                              v.succeeded->end(), std::inserter(both, both.end()));
        succeeded = std::move(both);
      }
    }
    if (!draw[i]) continue;
    marks[i].keep = std::move(keep);
    if (succeeded) marks[i].succeeded = std::move(*succeeded);
    keep.clear();
    succeeded.reset();
  }
  return marks;
}

// A temporary folder, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "pabt-replay-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a temporary folder");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The <svg> element of Graphviz's output alone (no XML prolog, doctype or comments).
std::string svg_element(const std::string& document) {
  const std::size_t begin = document.find("<svg");
  const std::size_t end = document.rfind("</svg>");
  if (begin == std::string::npos || end == std::string::npos) return {};
  std::string clean;
  for (std::size_t i = begin; i < end + 6;) {
    if (document.compare(i, 4, "<!--") == 0) {
      const std::size_t close = document.find("-->", i);
      i = close == std::string::npos ? end + 6 : close + 3;
      while (i < end && document[i] == '\n')
        ++i;
      continue;
    }
    clean.push_back(document[i++]);
  }
  return clean;
}

// Roughly what one node costs in Graphviz's SVG (bytes), and what the page spends on trees at
// most: a long run grows hundreds of versions of a tree of a thousand nodes, which would make
// the page hundreds of megabytes.
constexpr std::size_t kSvgBytesPerNode = 550;
constexpr std::size_t kSvgBudget = 3'000'000;

// Which versions get an SVG: all when they fit in the budget; else every k-th counting back
// from the last (the grown tree), and the first. A version without one is shown as the next
// drawn version after it, which holds its nodes unless a later edit removed them.
std::vector<bool> versions_to_draw(const std::vector<TreeVersion>& versions) {
  std::size_t cost = 0;
  for (const TreeVersion& v : versions)
    cost += v.nodes.size() * kSvgBytesPerNode;
  const std::size_t n = versions.size();
  std::vector<bool> draw(n, cost <= kSvgBudget);
  if (cost <= kSvgBudget || n == 0) return draw;
  const std::size_t stride = (cost + kSvgBudget - 1) / kSvgBudget;
  for (std::size_t back = 0; back < n; back += stride)
    draw[n - 1 - back] = true;
  draw[0] = true;
  return draw;
}

// One Graphviz run per drawn version (`dot` lays out one graph per output file); an empty
// string for the others.
std::vector<std::string> render_versions(const std::vector<TreeVersion>& versions,
                                         const std::vector<bool>& draw,
                                         const PageOptions& options) {
  std::vector<std::string> svgs(versions.size());
  if (versions.empty()) return svgs;
  const std::vector<DrawingMarks> marks = drawing_marks(versions, draw);
  TempDir dir;
  for (std::size_t i = 0; i < versions.size(); ++i) {
    if (!draw[i]) continue;
    const std::filesystem::path dot = dir.path() / ("v" + std::to_string(i) + ".dot");
    {
      std::ofstream out(dot);
      out << version_dot(versions[i], i, marks[i], options);
      if (!out.flush()) throw std::runtime_error(dot.string() + ": cannot write");
    }
    if (!render_svg(dot)) throw std::runtime_error("Graphviz 'dot' could not render the trees");
    std::filesystem::path svg = dot;
    svg.replace_extension(".svg");
    svgs[i] = svg_element(slurp(svg));
    if (svgs[i].empty()) throw std::runtime_error(svg.string() + ": not an SVG from Graphviz");
  }
  return svgs;
}

// The fill of each status as a tick line spells it, from the code that colours the snapshots.
Json status_fills() {
  return Json{{"R", bt::status_fill_colour(bt::Status::Running)},
              {"S", bt::status_fill_colour(bt::Status::Success)},
              {"F", bt::status_fill_colour(bt::Status::Failure)},
              {"idle", bt::status_fill_colour(bt::Status::Idle)}};
}

// ---- the timeline ------------------------------------------------------------------------

std::string join(const Json& list, const char* sep = ", ") {
  std::string out;
  for (const Json& x : list) {
    if (!out.empty()) out += sep;
    out += x.is_string() ? x.get<std::string>() : x.dump();
  }
  return out;
}

std::string str(const Json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string{};
}

// The entry of a trace line, or null for a line the timeline does not list.
Json timeline_entry(const Json& j, const std::string& type,
                    const std::map<long, std::string>& kinds) {
  Json e{{"t", j.value("t", 0.0)}, {"kind", type}};
  std::string text;
  if (type == "action_start") {
    text = "start " + str(j, "name");
    e["node"] = j["id"];
  } else if (type == "action_end") {
    const bool ok = str(j, "result") == "succeeded" || str(j, "result") == "SUCCESS";
    e["kind"] = ok ? "success" : "failure";
    text = str(j, "result") + " " + str(j, "name");
    if (!str(j, "reason").empty()) text += ": " + str(j, "reason");
    e["node"] = j["id"];
  } else if (type == "halt") {
    text = "halt " + str(j, "name");
    if (!str(j, "reason").empty()) text += " (" + str(j, "reason") + ")";
    e["node"] = j["id"];
    const auto k = kinds.find(j.value("id", -1L));
    if (k == kinds.end() || k->second != "Action") e["minor"] = true;
  } else if (type == "expansion") {
    text = "expanded " + str(j, "condition");
    if (!str(j, "why").empty()) text += " [" + str(j, "why") + "]";
    text += " with " + join(j.value("alternatives", Json::array()), " | ");
    if (j.value("duplicate", false)) text += " (duplicate)";
    if (j.value("refreshed", false)) text += " (refreshed)";
    e["node"] = j["subtree"];
  } else if (type == "conflict") {
    text = "conflict: " + str(j, "action") + " deletes " + str(j, "deleted") + ", needed by #" +
           j.value("blocked_by", Json(0)).dump() +
           (j.value("resolved", false) ? "; resolved by " : "; unresolved, ") +
           std::to_string(j.value("moves", Json::array()).size()) + " priority move(s)";
  } else if (type == "resample" || type == "retry") {
    text = type + " " + str(j, "action") + ": " + str(j, "reason");
  } else if (type == "unachievable") {
    text = "unachievable " + str(j, "condition") + ": " + str(j, "reason");
  } else if (type == "plan") {
    text = "plan " + j.value("plan", Json(0)).dump() + " (" + j.value("length", Json(0)).dump() +
           " steps): " + str(j, "reason");
  } else if (type == "event" || type == "fault") {
    text = type + " " + str(j, "name") + " (" + str(j, "kind") + "): " + str(j, "description");
  } else if (type == "end") {
    text = "end: " + str(j, "outcome");
  } else {
    return nullptr;
  }
  e["text"] = text;
  return e;
}

// ---- the template ------------------------------------------------------------------------

// Replaces each `@NAME@` of the template once, in one pass, so that inlined text (three.js)
// is never scanned for markers.
std::string fill_template(std::string_view tpl, const std::map<std::string, std::string>& values) {
  std::string out;
  out.reserve(tpl.size());
  for (const auto& [k, v] : values)
    out.reserve(out.capacity() + v.size());
  std::size_t i = 0;
  while (i < tpl.size()) {
    const std::size_t at = tpl.find('@', i);
    if (at == std::string_view::npos) break;
    const std::size_t close = tpl.find('@', at + 1);
    if (close == std::string_view::npos) break;
    const auto v = values.find(std::string(tpl.substr(at + 1, close - at - 1)));
    if (v == values.end()) {
      out.append(tpl.substr(i, at + 1 - i));
      i = at + 1;
      continue;
    }
    out.append(tpl.substr(i, at - i));
    out.append(v->second);
    i = close + 1;
  }
  out.append(tpl.substr(i));
  return out;
}

// JSON inside <script>: "</" would end the element; "<\/" is the same JSON string.
std::string script_safe(std::string json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out.push_back(json[i]);
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out.push_back('\\');
  }
  return out;
}

}  // namespace

std::filesystem::path three_dir() {
  if (const char* d = std::getenv("PABT_THREE_DIR"); d != nullptr && *d != '\0') return d;
  return "/usr/share/javascript/three";
}

ThreeJs load_three(const std::filesystem::path& dir) {
  ThreeJs t;
  const std::filesystem::path three = dir / "three.min.js";
  const std::filesystem::path orbit = dir / "examples/js/controls/OrbitControls.js";
  t.three = slurp(three);
  if (t.three.empty()) {
    throw std::runtime_error(three.string() +
                             ": three.js is missing; the replay page inlines it (install the "
                             "Debian package libjs-three, or set PABT_THREE_DIR)");
  }
  t.orbit_controls = slurp(orbit);
  if (t.orbit_controls.empty()) {
    throw std::runtime_error(orbit.string() +
                             ": three.js's OrbitControls are missing (install libjs-three)");
  }
  return t;
}

std::string replay_page(std::istream& trace, const std::string& trace_name, const ThreeJs& three,
                        PageStats* stats, const PageOptions& options) {
  Json meta = Json::object(), scene;
  Json poses = Json::array(), ticks = Json::array(), timeline = Json::array(),
       routes = Json::array();
  std::vector<TreeVersion> versions;
  std::map<long, std::string> kinds;      // node id -> kind, over every version so far
  Json node_table = Json::object();       // node id -> [kind, name], the latest of each id
  std::map<std::string, Json> last_rows;  // object -> its row in the last pose sample
  std::optional<long> last_subtree;
  std::string last_expansion;
  double last_t = 0.0;
  std::string text;
  std::size_t line_no = 0;
  while (std::getline(trace, text)) {
    ++line_no;
    if (text.empty()) continue;
    Json j;
    try {
      j = Json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(trace_name + ":" + std::to_string(line_no) +
                               ": not a JSON line of a trace (" + e.what() + ")");
    }
    if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
      throw std::runtime_error(trace_name + ":" + std::to_string(line_no) +
                               ": a trace line needs a \"type\"");
    }
    const std::string type = j["type"].get<std::string>();
    if (j.contains("t") && j["t"].is_number()) last_t = j["t"].get<double>();
    try {
      if (type == "start") {
        meta["scenario"] = j.at("scenario");
        meta["seed"] = j.at("seed");
        meta["tick_hz"] = j.at("tick_hz");
      } else if (type == "scene") {
        j.erase("type");
        scene = std::move(j);
      } else if (type == "poses") {
        j.erase("type");
        j.erase("joints");  // the page draws the links' poses
        // Objects only when they changed since the last sample, and those that left the
        // world: most objects stand still most of the time.
        std::map<std::string, Json> rows;
        for (const Json& r : j.at("objects"))
          rows.emplace(r.at(0).get<std::string>(), r);
        Json changed = Json::array(), gone = Json::array();
        for (auto& [name, row] : rows) {
          const auto last = last_rows.find(name);
          if (last == last_rows.end() || last->second != row) changed.push_back(row);
        }
        for (const auto& [name, row] : last_rows) {
          if (rows.count(name) == 0) gone.push_back(name);
        }
        last_rows = std::move(rows);
        j["objects"] = std::move(changed);
        if (!gone.empty()) j["gone"] = std::move(gone);
        poses.push_back(std::move(j));
      } else if (type == "route") {
        j.erase("type");
        routes.push_back(std::move(j));
      } else if (type == "tree") {
        TreeVersion v;
        v.t = j.at("t").get<double>();
        v.label = last_expansion;
        for (const Json& n : j.at("nodes")) {
          kinds[n.at(0).get<long>()] = n.at(2).get<std::string>();
          node_table[std::to_string(n.at(0).get<long>())] = Json::array({n.at(2), n.at(3)});
          v.nodes.push_back(dot_node(n));
        }
        if (last_subtree) v.newest = static_cast<bt::NodeId>(*last_subtree);
        versions.push_back(std::move(v));
      } else if (type == "tick") {
        std::string statuses;
        std::set<bt::NodeId> succeeded;
        for (const Json& n : j.at("nodes")) {
          if (!statuses.empty()) statuses.push_back(' ');
          const std::string status = n.at(1).get<std::string>();
          statuses += std::to_string(n.at(0).get<long>()) + status;
          if (!versions.empty() && (status == "R" || status == "F"))
            versions.back().ran_or_failed.insert(n.at(0).get<bt::NodeId>());
          if (status == "S") succeeded.insert(n.at(0).get<bt::NodeId>());
        }
        if (!versions.empty()) {
          std::optional<std::set<bt::NodeId>>& every = versions.back().succeeded;
          if (!every) {
            every = std::move(succeeded);
          } else {
            std::erase_if(*every, [&](bt::NodeId id) { return succeeded.count(id) == 0; });
          }
        }
        ticks.push_back(
            Json::array({j.at("t"), static_cast<long>(versions.size()) - 1, std::move(statuses)}));
      } else {
        if (type == "expansion") {
          last_subtree = j.at("subtree").get<long>();
          last_expansion = "expanding " + str(j, "condition");
        }
        if (type == "end") {
          meta["outcome"] = j.at("outcome");
          meta["t_end"] = j.at("t");
        }
        if (Json e = timeline_entry(j, type, kinds); !e.is_null()) timeline.push_back(std::move(e));
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(trace_name + ":" + std::to_string(line_no) + ": a " + type +
                               " line without a field the page needs (" + e.what() + ")");
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(trace_name + ":" + std::to_string(line_no) + ": " + e.what());
    }
  }
  if (!meta.contains("scenario")) {
    throw std::runtime_error(trace_name + ":1: not a pabt trace (no start line)");
  }
  if (scene.is_null() || poses.empty()) {
    throw std::runtime_error(trace_name +
                             ":1: the trace has no scene and poses (written by an older pabt?); "
                             "run the scenario again with --trace");
  }
  if (!meta.contains("t_end")) {  // a trace cut short: show what it has
    meta["outcome"] = "unfinished";
    meta["t_end"] = last_t;
  }
  const std::vector<bool> draw = versions_to_draw(versions);
  const std::vector<std::string> svgs = render_versions(versions, draw, options);
  Json meshes = Json::array();
  std::vector<std::string> notes;
  PageVisuals visuals;
  if (options.visuals) {
    notes = options.visuals->problems;
    Json& robot = scene["robot"];
    const std::string traced = robot.is_object() ? robot.value("name", std::string()) : "";
    if (!robot.is_object() || !robot.contains("links")) {
      notes.push_back(trace_name + ": the scene line has no robot links to draw visuals on");
    } else if (traced != options.visuals->robot) {
      notes.push_back(trace_name + ": the trace's robot is '" + traced + "', the visuals are of '" +
                      options.visuals->robot + "': drawn from collision shapes");
    } else {
      visuals = add_visuals(robot, *options.visuals);
      meshes = std::move(visuals.meshes);
    }
  }
  Json trees = Json::array();
  std::size_t shown = versions.size();  // the next drawn version, counting down
  std::vector<std::size_t> show(versions.size());
  for (std::size_t i = versions.size(); i-- > 0;) {
    if (draw[i]) shown = i;
    show[i] = shown;
  }
  for (std::size_t i = 0; i < versions.size(); ++i) {
    Json v{{"t", versions[i].t},
           {"label", versions[i].label},
           {"count", versions[i].nodes.size()},
           {"show", show[i]}};
    if (draw[i]) v["svg"] = svgs[i];
    trees.push_back(std::move(v));
  }
  if (stats != nullptr) {
    stats->pose_samples = poses.size();
    stats->ticks = ticks.size();
    stats->tree_versions = trees.size();
    stats->tree_versions_drawn =
        static_cast<std::size_t>(std::count(draw.begin(), draw.end(), true));
    stats->timeline_entries = timeline.size();
    stats->visual_links = visuals.links_drawn;
    stats->meshes = meshes.size();
    stats->mesh_triangles = visuals.triangles;
    stats->notes = std::move(notes);
  }
  const std::string title = "pabt replay: " + meta["scenario"].get<std::string>();
  Json data{{"meta", std::move(meta)},         {"scene", std::move(scene)},
            {"nodes", std::move(node_table)},  {"poses", std::move(poses)},
            {"ticks", std::move(ticks)},       {"trees", std::move(trees)},
            {"timeline", std::move(timeline)}, {"routes", std::move(routes)},
            {"meshes", std::move(meshes)},     {"fills", status_fills()}};
  std::string page = fill_template(kPageTemplate, {{"TITLE", bt::xml_escape(title)},
                                                   {"REPLAY_CSS", std::string(kReplayCss)},
                                                   {"THREE_JS", three.three},
                                                   {"ORBIT_JS", three.orbit_controls},
                                                   {"DATA", script_safe(data.dump())},
                                                   {"REPLAY_JS", std::string(kReplayJs)}});
  if (stats != nullptr) stats->bytes = page.size();
  return page;
}

std::optional<world::RobotVisuals> load_page_visuals(const world::RobotSpec& robot,
                                                     std::string& note) {
  try {
    return world::load_robot_visuals(robot.urdf, robot.packages);
  } catch (const std::exception& e) {
    note = e.what();
    return std::nullopt;
  }
}

PageStats write_replay_page(const std::filesystem::path& trace, const std::filesystem::path& page,
                            const ThreeJs& three, const PageOptions& options) {
  std::ifstream in(trace);
  if (!in) throw std::runtime_error(trace.string() + ": cannot read the trace");
  PageStats stats;
  const std::string html = replay_page(in, trace.string(), three, &stats, options);
  if (page.has_parent_path()) std::filesystem::create_directories(page.parent_path());
  std::ofstream out(page, std::ios::binary);
  out << html;
  if (!out.flush()) throw std::runtime_error(page.string() + ": cannot write the page");
  return stats;
}

}  // namespace pabt::executive::replay
