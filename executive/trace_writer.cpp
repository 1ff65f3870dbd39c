#include "executive/trace_writer.hpp"

#include <nlohmann/json.hpp>

namespace pabt::executive {

namespace {

using Json = nlohmann::ordered_json;

const char* letter(bt::Status s) {
  switch (s) {
    case bt::Status::Success:
      return "S";
    case bt::Status::Failure:
      return "F";
    case bt::Status::Running:
      return "R";
    case bt::Status::Idle:
      return "I";
  }
  return "?";
}

Json event(const char* type, double t) {
  return Json{{"type", type}, {"t", TraceWriter::time(t)}};
}

}  // namespace

TraceWriter::TraceWriter(const std::filesystem::path& path) {
  if (path.empty()) return;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  out_ = std::make_unique<std::ofstream>(path);
  path_ = path;
  if (!*out_) throw std::runtime_error(path.string() + ": cannot write the trace");
}

void TraceWriter::line(const std::string& json) {
  *out_ << json << '\n';
}

void TraceWriter::start(const std::string& scenario, std::uint64_t seed, double tick_hz) {
  if (!out_) return;
  line(
      Json{{"type", "start"}, {"scenario", scenario}, {"seed", seed}, {"tick_hz", tick_hz}}.dump());
}

void TraceWriter::tick(double t, std::uint64_t tick, bt::Status result,
                       const std::vector<std::pair<bt::NodeId, bt::Status>>& nodes) {
  if (!out_) return;
  Json j = event("tick", t);
  j["tick"] = tick;
  j["result"] = to_string(result);
  Json list = Json::array();
  for (const auto& [id, s] : nodes)
    list.push_back(Json::array({id, letter(s)}));
  j["nodes"] = std::move(list);
  line(j.dump());
}

void TraceWriter::halt(double t, const bt::Node& node, const std::string& reason) {
  if (!out_) return;
  Json j = event("halt", t);
  j["id"] = node.id();
  j["name"] = node.name();
  j["reason"] = reason;
  line(j.dump());
}

void TraceWriter::action(double t, const ActionEvent& e, bt::NodeId id) {
  if (!out_ || e.kind == ActionEvent::Kind::Halted) return;  // halts have their own lines
  Json j = event(e.kind == ActionEvent::Kind::Started ? "action_start" : "action_end", t);
  j["id"] = id;
  j["name"] = e.action;
  if (e.kind != ActionEvent::Kind::Started) j["result"] = to_string(e.kind);
  if (!e.reason.empty()) j["reason"] = e.reason;
  line(j.dump());
}

void TraceWriter::refinement(double t, const planner::RefineResult& r) {
  if (!out_) return;
  using Kind = planner::RefineResult::Kind;
  switch (r.kind) {
    case Kind::Expanded: {
      const planner::ExpansionReport& x = *r.expansion;
      Json j = event("expansion", t);
      j["condition"] = x.condition.to_string();
      if (explain_) {
        if (std::string why = explain_(x.condition); !why.empty()) j["why"] = std::move(why);
      }
      j["node"] = x.condition_node;
      j["subtree"] = x.subtree;
      j["depth"] = x.depth;
      j["alternatives"] = x.alternatives;
      j["path"] = x.path;
      j["tree_size"] = x.tree_size;
      j["duplicate"] = x.duplicate;
      if (x.refreshed) j["refreshed"] = true;  // alternatives appended to a stale subtree
      line(j.dump());
      if (x.conflict) {
        Json c = event("conflict", t);
        c["condition"] = x.condition.to_string();
        c["action"] = x.conflict->action;
        c["deleted"] = x.conflict->deleted;
        c["blocked_by"] = x.conflict->blocked_by;
        c["resolved"] = x.conflict_resolved;
        Json moves = Json::array();
        for (const auto& m : x.moves) {
          const char* kind = m.kind == planner::PriorityMove::Kind::Left ? "left"
                             : m.kind == planner::PriorityMove::Kind::Up ? "up"
                                                                         : "carry";
          moves.push_back(Json::array({kind, m.unit, m.parent, m.index}));
        }
        c["moves"] = std::move(moves);
        line(c.dump());
      }
      return;
    }
    case Kind::Resampled:
    case Kind::Retried: {
      Json j = event(r.kind == Kind::Resampled ? "resample" : "retry", t);
      j["action"] = r.action;
      j["reason"] = r.reason;
      line(j.dump());
      return;
    }
    case Kind::Unachievable: {
      Json j = event("unachievable", t);
      j["condition"] = r.condition.to_string();
      j["reason"] = r.reason;
      line(j.dump());
      return;
    }
  }
}

void TraceWriter::plan(std::size_t number, const PlanRecord& p) {
  if (!out_) return;
  Json j = event("plan", p.time);
  j["plan"] = number;
  j["reason"] = p.reason;
  j["length"] = p.steps.size();
  j["expansions"] = p.instantiations;
  j["nodes"] = p.expanded_nodes;
  j["steps"] = p.steps;
  line(j.dump());
}

void TraceWriter::world_event(const world::Report& r) {
  if (!out_) return;
  Json j = event(r.type == world::Report::Type::Event ? "event" : "fault", r.time);
  j["name"] = r.name;
  j["kind"] = r.kind;
  j["description"] = r.description;
  line(j.dump());
}

void TraceWriter::raw(const std::string& json) {
  if (out_) line(json);
}

void TraceWriter::end(double t, Outcome outcome, std::uint64_t ticks, std::size_t expansions) {
  if (!out_) return;
  Json j = event("end", t);
  j["outcome"] = to_string(outcome);
  j["ticks"] = ticks;
  j["expansions"] = expansions;
  line(j.dump());
  if (!out_->flush()) throw std::runtime_error(path_.string() + ": cannot write the trace");
}

}  // namespace pabt::executive
