#include "executive/render/scene_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "bt/xml_escape.hpp"
#include "executive/render/label_layout.hpp"
#include "executive/render/outline.hpp"

namespace pabt::executive::render {

namespace {

using bt::xml_escape;

// Layout of the picture, in pixels.
constexpr double kMarginLeft = 52.0;  // room for the grid's labels
constexpr double kMarginRight = 16.0;
constexpr double kTitleHeight = 30.0;
constexpr double kCaptionHeight = 20.0;
constexpr double kAxisLabelsHeight = 22.0;
constexpr double kViewGap = 18.0;
constexpr double kLegendHeight = 30.0;
constexpr double kPadding = 0.15;       // metres around the scene in each view
constexpr double kHeadingArrow = 0.35;  // metres: the base's heading arrow

// The reach envelopes' colours, one per arm (an arm's is the same in both views).
constexpr const char* kArmColours[] = {"#d62728", "#9467bd", "#17becf", "#ff7f0e", "#2ca02c"};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v + 0.0);
  std::string s = buf;
  if (s == "-0.0") s = "0.0";
  return s;
}

std::string rgb(const world::Color& c) {
  const auto byte = [](float f) {
    return static_cast<int>(std::lround(std::clamp(f, 0.f, 1.f) * 255));
  };
  char buf[32];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::round(v * 1000.0) / 1000.0 + 0.0);
  return buf;
}

struct Range {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Outline& o) {
    add(o.min());
    add(o.max());
  }
};

// One view: its plane, the part of it shown (metres) and where that goes in the picture.
struct View {
  ViewAxis axis;
  Range range;
  double k = 1.0;         // px per metre
  double origin_x = 0.0;  // px of u = 0
  double origin_y = 0.0;  // px of v = 0
  Eigen::Vector2d px(const Eigen::Vector2d& m) const {
    return {origin_x + k * m.x(), origin_y - k * m.y()};
  }
  PixelBox area() const {
    const Eigen::Vector2d a = px(range.lo), b = px(range.hi);
    return PixelBox{a.cwiseMin(b), a.cwiseMax(b)};
  }
  PixelBox box(const Outline& o) const {
    const Eigen::Vector2d a = px(o.min()), b = px(o.max());
    return PixelBox{a.cwiseMin(b), a.cwiseMax(b)};
  }
};

std::string shape_element(const View& v, const Outline& o) {
  std::ostringstream s;
  if (o.circle) {
    const Eigen::Vector2d c = v.px(o.centre);
    s << "<circle cx=\"" << num(c.x()) << "\" cy=\"" << num(c.y()) << "\" r=\""
      << num(v.k * o.radius) << "\"/>";
    return s.str();
  }
  s << "<polygon points=\"";
  for (std::size_t i = 0; i < o.polygon.size(); ++i) {
    const Eigen::Vector2d p = v.px(o.polygon[i]);
    s << (i ? " " : "") << num(p.x()) << "," << num(p.y());
  }
  s << "\"/>";
  return s.str();
}

// What an item needs to be drawn and labelled in one view.
struct Drawn {
  const Item* item = nullptr;
  std::vector<Outline> outlines;
  double depth = 0.0;  // drawn in increasing depth
  PixelBox box;
};

// The order of drawing: seen from above, lower things first (a region from its floor, so that
// what stands in it is drawn over it); seen from -y, farther things (larger y) first.
double depth_of(const Item& item, ViewAxis view) {
  double d = view == ViewAxis::Top ? -std::numeric_limits<double>::infinity()
                                   : std::numeric_limits<double>::infinity();
  for (const Solid& s : item.solids) {
    if (view == ViewAxis::Side) {
      d = std::min(d, -s.pose.translation().y());
    } else {
      d = std::max(d, item.kind == "region" ? lowest_z(s) : highest_z(s));
    }
  }
  return d;
}

std::string label_text(const Item& item) {
  return item.note.empty() ? item.name : item.name + " (" + item.note + ")";
}

// The order of labelling: the small things a reader looks for first.
int label_rank(const std::string& kind) {
  if (kind == "object") return 0;
  if (kind == "mover") return 1;
  if (kind == "robot") return 2;
  if (kind == "reach") return 3;
  if (kind == "charger") return 4;
  if (kind == "region") return 5;
  return 6;
}

// A grid step of 1, 2 or 5 times a power of ten, at least `min_px` apart.
double grid_step(double k, double min_px) {
  for (double decade = 0.01;; decade *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * decade * k >= min_px) return m * decade;
    }
  }
}

class SvgWriter {
 public:
  SvgWriter(const SceneSnapshot& scene, const SvgOptions& options) : scene_(scene), opt_(options) {}

  std::string write();

 private:
  void lay_out();
  void write_view(const View& v, const std::string& caption);
  void write_grid(const View& v);
  std::string arm_colour(std::size_t arm) const {
    return kArmColours[arm % std::size(kArmColours)];
  }

  const SceneSnapshot& scene_;
  SvgOptions opt_;
  View top_{ViewAxis::Top, {}}, side_{ViewAxis::Side, {}};
  double width_ = 0.0, height_ = 0.0;
  std::ostringstream out_;
};

void SvgWriter::lay_out() {
  for (View* v : {&top_, &side_}) {
    Range& r = v->range;
    if (v->axis == ViewAxis::Top) {
      r.add(scene_.floor_min);
      r.add(scene_.floor_max);
    } else {
      r.add(Eigen::Vector2d(scene_.floor_min.x(), 0.0));
      r.add(Eigen::Vector2d(scene_.floor_max.x(), 0.0));
    }
    for (const Item& item : scene_.items) {
      for (const Solid& s : item.solids)
        r.add(outline(s, v->axis));
    }
    for (const auto& [name, path] : scene_.mover_paths) {
      for (const Eigen::Vector3d& p : path)
        r.add(project(v->axis, p));
    }
    // A reach envelope adds its top in the side view (its bottom is under the floor: not
    // drawn), and all of it seen from above.
    for (const ReachEnvelope& e : scene_.reach) {
      const Eigen::Vector2d c = project(v->axis, e.centre);
      if (v->axis == ViewAxis::Top) {
        r.add(c - Eigen::Vector2d::Constant(e.radius));
        r.add(c + Eigen::Vector2d::Constant(e.radius));
      } else {
        r.add(Eigen::Vector2d(c.x() - e.radius, c.y() + e.radius));
        r.add(Eigen::Vector2d(c.x() + e.radius, c.y() + e.radius));
      }
    }
    r.lo -= Eigen::Vector2d::Constant(kPadding);
    r.hi += Eigen::Vector2d::Constant(kPadding);
  }
  // Both views share the x range, so that a thing sits at the same column in each.
  top_.range.lo.x() = side_.range.lo.x() = std::min(top_.range.lo.x(), side_.range.lo.x());
  top_.range.hi.x() = side_.range.hi.x() = std::max(top_.range.hi.x(), side_.range.hi.x());
  const double u = top_.range.hi.x() - top_.range.lo.x();
  const double v_top = top_.range.hi.y() - top_.range.lo.y();
  const double v_side = side_.range.hi.y() - side_.range.lo.y();
  const double k = std::min({(opt_.width_px - kMarginLeft - kMarginRight) / u,
                             opt_.max_view_px / v_top, opt_.max_view_px / v_side});
  width_ = std::ceil(kMarginLeft + kMarginRight + u * k);
  double y = kTitleHeight + kCaptionHeight;
  for (View* v : {&top_, &side_}) {
    v->k = k;
    v->origin_x = kMarginLeft - k * v->range.lo.x();
    v->origin_y = y + k * v->range.hi.y();
    y += k * (v->range.hi.y() - v->range.lo.y()) + kAxisLabelsHeight + kViewGap + kCaptionHeight;
  }
  height_ = std::ceil(y - kCaptionHeight + kLegendHeight);
}

void SvgWriter::write_grid(const View& v) {
  const double step = grid_step(v.k, 48.0);
  const PixelBox a = v.area();
  out_ << "<g class=\"grid\">\n";
  for (int dim = 0; dim < 2; ++dim) {
    const double lo = v.range.lo[dim], hi = v.range.hi[dim];
    for (double g = std::ceil(lo / step) * step; g <= hi + 1e-9; g += step) {
      Eigen::Vector2d m = v.range.lo;
      m[dim] = g;
      const Eigen::Vector2d p = v.px(m);
      if (dim == 0) {
        out_ << "<line x1=\"" << num(p.x()) << "\" y1=\"" << num(a.min.y()) << "\" x2=\""
             << num(p.x()) << "\" y2=\"" << num(a.max.y()) << "\"/>"
             << "<text class=\"tick\" x=\"" << num(p.x()) << "\" y=\"" << num(a.max.y() + 14)
             << "\" text-anchor=\"middle\">" << metres(g) << "</text>\n";
      } else {
        out_ << "<line x1=\"" << num(a.min.x()) << "\" y1=\"" << num(p.y()) << "\" x2=\""
             << num(a.max.x()) << "\" y2=\"" << num(p.y()) << "\"/>"
             << "<text class=\"tick\" x=\"" << num(a.min.x() - 4) << "\" y=\"" << num(p.y() + 4)
             << "\" text-anchor=\"end\">" << metres(g) << "</text>\n";
      }
    }
  }
  out_ << "</g>\n";
}

void SvgWriter::write_view(const View& v, const std::string& caption) {
  const PixelBox area = v.area();
  const std::string name = v.axis == ViewAxis::Top ? "top" : "side";
  out_ << "<text class=\"caption\" x=\"" << num(kMarginLeft) << "\" y=\"" << num(area.min.y() - 6)
       << "\">" << xml_escape(caption) << "</text>\n";
  out_ << "<clipPath id=\"clip-" << name << "\"><rect x=\"" << num(area.min.x()) << "\" y=\""
       << num(area.min.y()) << "\" width=\"" << num(area.max.x() - area.min.x()) << "\" height=\""
       << num(area.max.y() - area.min.y()) << "\"/></clipPath>\n";
  out_ << "<g class=\"view\" data-view=\"" << name << "\" data-origin-x=\"" << v.origin_x
       << "\" data-origin-y=\"" << v.origin_y << "\" data-px-per-m=\"" << v.k << "\">\n";
  out_ << "<rect class=\"frame\" x=\"" << num(area.min.x()) << "\" y=\"" << num(area.min.y())
       << "\" width=\"" << num(area.max.x() - area.min.x()) << "\" height=\""
       << num(area.max.y() - area.min.y()) << "\"/>\n";
  write_grid(v);
  out_ << "<g clip-path=\"url(#clip-" << name << ")\">\n";

  // The floor, whose edge is the world's wall: seen from above its rectangle, from the side
  // the ground under z = 0.
  const double ground = 0.05;
  Outline floor;
  if (v.axis == ViewAxis::Top) {
    floor.polygon = {scene_.floor_min,
                     {scene_.floor_max.x(), scene_.floor_min.y()},
                     scene_.floor_max,
                     {scene_.floor_min.x(), scene_.floor_max.y()}};
  } else {
    floor.polygon = {{scene_.floor_min.x(), -ground},
                     {scene_.floor_max.x(), -ground},
                     {scene_.floor_max.x(), 0.0},
                     {scene_.floor_min.x(), 0.0}};
  }
  out_ << "<g class=\"floor\" data-name=\"floor\">" << shape_element(v, floor) << "</g>\n";

  std::vector<Drawn> drawn;
  for (const Item& item : scene_.items) {
    Drawn d{&item, {}, depth_of(item, v.axis), {}};
    Range r;
    for (const Solid& s : item.solids) {
      d.outlines.push_back(outline(s, v.axis));
      r.add(d.outlines.back());
    }
    const Eigen::Vector2d a = v.px(r.lo), b = v.px(r.hi);
    d.box = PixelBox{a.cwiseMin(b), a.cwiseMax(b)};
    drawn.push_back(std::move(d));
  }
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const Drawn& a, const Drawn& b) { return a.depth < b.depth; });

  // Movers' paths under everything that stands on the floor.
  for (const auto& [mover, path] : scene_.mover_paths) {
    out_ << "<g class=\"mover-path\" data-name=\"" << xml_escape(mover) << "\"><polyline points=\"";
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Eigen::Vector2d p = v.px(project(v.axis, path[i]));
      out_ << (i ? " " : "") << num(p.x()) << "," << num(p.y());
    }
    out_ << "\"/></g>\n";
  }
  for (const Drawn& d : drawn) {
    const Item& item = *d.item;
    out_ << "<g class=\"" << item.kind << "\" data-name=\"" << xml_escape(item.name) << "\"";
    if (!item.arm.empty()) out_ << " data-arm=\"" << xml_escape(item.arm) << "\"";
    out_ << " fill=\"" << rgb(item.color) << "\"";
    // Seen from the side, furniture in front would hide what stands behind it (a wall hides
    // the room): it is drawn see-through.
    const double opacity =
        v.axis == ViewAxis::Side && item.kind == "furniture" ? 0.4 * item.color.a : item.color.a;
    if (opacity < 1.0) out_ << " fill-opacity=\"" << metres(opacity) << "\"";
    out_ << ">";
    for (const Outline& o : d.outlines)
      out_ << shape_element(v, o);
    out_ << "</g>\n";
  }

  // The robot: where its base frame is and which way it faces (seen from above), and each
  // arm's reach envelope.
  const Eigen::Vector2d base(scene_.base.x, scene_.base.y);
  PixelBox robot_box{v.px(project(v.axis, Eigen::Vector3d(base.x(), base.y(), 0.0))), {}};
  robot_box.max = robot_box.min;
  for (const Drawn& d : drawn) {
    if (d.item->kind != "link") continue;
    robot_box.min = robot_box.min.cwiseMin(d.box.min);
    robot_box.max = robot_box.max.cwiseMax(d.box.max);
  }
  out_ << "<g class=\"robot\" data-name=\"" << xml_escape(scene_.robot) << "\">";
  if (v.axis == ViewAxis::Top) {
    const Eigen::Vector2d a = v.px(base);
    const Eigen::Vector2d b =
        v.px(base + kHeadingArrow *
                        Eigen::Vector2d(std::cos(scene_.base.theta), std::sin(scene_.base.theta)));
    out_ << "<circle cx=\"" << num(a.x()) << "\" cy=\"" << num(a.y()) << "\" r=\"3\"/><line x1=\""
         << num(a.x()) << "\" y1=\"" << num(a.y()) << "\" x2=\"" << num(b.x()) << "\" y2=\""
         << num(b.y()) << "\" marker-end=\"url(#arrow)\"/>";
  }
  out_ << "</g>\n";
  std::vector<PixelBox> reach_boxes;
  for (std::size_t a = 0; a < scene_.reach.size(); ++a) {
    const ReachEnvelope& e = scene_.reach[a];
    Outline o;
    o.circle = true;
    o.centre = project(v.axis, e.centre);
    o.radius = e.radius;
    reach_boxes.push_back(v.box(o));
    out_ << "<g class=\"reach\" data-name=\"" << xml_escape(e.arm) << "\" stroke=\""
         << arm_colour(a) << "\">" << shape_element(v, o) << "</g>\n";
  }
  out_ << "</g>\n";  // the clipped part

  // Labels last, over everything, the small things first.
  struct Wanted {
    int rank;
    std::string kind, name, text;
    PixelBox box;
    bool inside;
  };
  std::vector<Wanted> wanted;
  for (const Drawn& d : drawn) {
    if (d.item->kind == "link") continue;
    const bool inside = d.item->kind == "furniture" || d.item->kind == "region";
    wanted.push_back(
        {label_rank(d.item->kind), d.item->kind, d.item->name, label_text(*d.item), d.box, inside});
  }
  wanted.push_back(
      {label_rank("robot"), "robot", scene_.robot, "robot " + scene_.robot, robot_box, false});
  for (std::size_t a = 0; a < scene_.reach.size(); ++a) {
    const ReachEnvelope& e = scene_.reach[a];
    // Above the circle's top, where it is not hidden by the robot it is drawn around.
    PixelBox top = reach_boxes[a];
    top.max.y() = top.min.y();
    const double cx = 0.5 * (top.min.x() + top.max.x());
    top.min.x() = top.max.x() = cx;
    wanted.push_back({label_rank("reach"), "reach", e.arm,
                      e.arm + " reach" + (e.broken ? " (broken)" : ""), top, false});
  }
  std::stable_sort(wanted.begin(), wanted.end(),
                   [](const Wanted& a, const Wanted& b) { return a.rank < b.rank; });
  LabelLayout layout(area, opt_.label_font_px);
  out_ << "<g class=\"labels\">\n";
  for (const Wanted& w : wanted) {
    const PlacedLabel p = layout.place(w.text, w.box, w.inside);
    out_ << "<text class=\"label " << w.kind << "\" data-for=\"" << w.kind << ":"
         << xml_escape(w.name) << "\" x=\"" << num(p.x) << "\" y=\"" << num(p.y) << "\">"
         << xml_escape(w.text) << "</text>\n";
  }
  out_ << "</g>\n</g>\n";
}

std::string SvgWriter::write() {
  lay_out();
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\""
       << height_ << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\">\n"
       << "<style>\n"
       << "text { font-family: 'DejaVu Sans', sans-serif; font-size: " << opt_.label_font_px
       << "px; fill: #222; }\n"
       << ".title { font-size: 15px; font-weight: bold; }\n"
       << ".caption { font-size: 12px; fill: #444; }\n"
       << ".tick { font-size: 10px; fill: #777; }\n"
       << ".label { text-anchor: middle; paint-order: stroke; stroke: #fff; stroke-width: 3px; "
          "stroke-linejoin: round; }\n"
       << ".frame { fill: #fbfbfb; stroke: #bbb; }\n"
       << ".grid line { stroke: #e3e3e3; stroke-width: 1; }\n"
       << ".floor polygon { fill: #efece6; stroke: #444; stroke-width: 3; }\n"
       << ".furniture polygon, .object polygon, .object circle, .mover polygon, .mover circle, "
          ".charger polygon { stroke: #333; stroke-width: 1; }\n"
       << ".region polygon { stroke: #2457c5; stroke-width: 1.5; stroke-dasharray: 5 3; }\n"
       << ".link polygon, .link circle { stroke: #222; stroke-width: 0.8; fill-opacity: 0.85; }\n"
       << ".mover-path polyline { fill: none; stroke: #c0392b; stroke-width: 1.2; "
          "stroke-dasharray: 2 4; }\n"
       << ".reach circle { fill: none; stroke-width: 1.5; stroke-dasharray: 8 4; }\n"
       << ".robot line { stroke: #111; stroke-width: 2; }\n"
       << ".robot circle { fill: #111; }\n"
       << "</style>\n"
       << "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" "
          "markerWidth=\"7\" markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" "
          "fill=\"#111\"/></marker></defs>\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  char t[64];
  std::snprintf(t, sizeof t, "%.2f", scene_.time);
  out_ << "<text class=\"title\" x=\"" << num(kMarginLeft) << "\" y=\"20\">"
       << xml_escape(scene_.scenario) << " at t = " << t << " s</text>\n";
  write_view(top_, "top view: x right, y up (metres); the thick edge is the floor's, a wall");
  write_view(side_, "side view: x right, z up, seen from -y");
  // The legend: what the dashed lines mean.
  const double y = height_ - 10;
  out_ << "<g class=\"legend\">"
       << "<text x=\"" << num(kMarginLeft) << "\" y=\"" << num(y)
       << "\">dashed blue box: region; dashed circle: an arm's reach (every TCP position it can "
          "take from here); dotted red: a mover's path; arrow: the base's heading</text></g>\n";
  out_ << "</svg>\n";
  return out_.str();
}

}  // namespace

std::string scene_svg(const SceneSnapshot& scene, const SvgOptions& options) {
  return SvgWriter(scene, options).write();
}

}  // namespace pabt::executive::render
