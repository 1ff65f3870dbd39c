#include "executive/batch/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "executive/batch/plot_axis.hpp"
#include "executive/batch/statistics.hpp"

namespace pabt::batch {

namespace {

// Figure geometry, in pixels.
constexpr double kPanelWidth = 250;
constexpr double kPanelHeight = 270;
constexpr double kPlotLeft = 58;  // room for tick labels and the axis label
constexpr double kPlotRight = 12;
constexpr double kPlotTop = 34;     // room for the panel title
constexpr double kPlotBottom = 46;  // room for the series labels and counts
constexpr double kHeader = 78;      // title, subtitle, legend
constexpr double kMargin = 10;

std::string num(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << v;
  return o.str();
}

// Deterministic horizontal jitter in [-0.5, 0.5) for the i-th point (golden-ratio sequence),
// so that equal values do not hide each other and the same input draws the same picture.
double jitter(std::size_t i) {
  const double x = std::fmod(static_cast<double>(i) * 0.6180339887498949, 1.0);
  return x - 0.5;
}

struct Frame {
  double x0, y0, w, h;  // the plot area
  const PlotAxis& axis;
  double y(double value) const { return y0 + h * (1.0 - axis.fraction(value)); }
};

void draw_axis(std::ostringstream& o, const Frame& f, const PlotSpec& spec) {
  o << "<g class=\"axis\">\n";
  for (const double t : f.axis.ticks()) {
    const double y = f.y(t);
    o << "<line x1=\"" << num(f.x0) << "\" y1=\"" << num(y) << "\" x2=\"" << num(f.x0 + f.w)
      << "\" y2=\"" << num(y) << "\" stroke=\"#e4e4e4\"/>\n";
    o << "<line x1=\"" << num(f.x0 - 4) << "\" y1=\"" << num(y) << "\" x2=\"" << num(f.x0)
      << "\" y2=\"" << num(y) << "\" stroke=\"#444\"/>\n";
    o << "<text x=\"" << num(f.x0 - 6) << "\" y=\"" << num(y + 3.5)
      << "\" text-anchor=\"end\" font-size=\"10\">" << PlotAxis::label(t) << "</text>\n";
  }
  o << "<line x1=\"" << num(f.x0) << "\" y1=\"" << num(f.y0) << "\" x2=\"" << num(f.x0)
    << "\" y2=\"" << num(f.y0 + f.h) << "\" stroke=\"#444\"/>\n";
  o << "<line x1=\"" << num(f.x0) << "\" y1=\"" << num(f.y0 + f.h) << "\" x2=\"" << num(f.x0 + f.w)
    << "\" y2=\"" << num(f.y0 + f.h) << "\" stroke=\"#444\"/>\n";
  const double ly = f.y0 + f.h / 2;
  const std::string label = spec.y_label + (f.axis.is_log() ? ", log scale" : "");
  o << "<text x=\"" << num(f.x0 - 44) << "\" y=\"" << num(ly) << "\" transform=\"rotate(-90 "
    << num(f.x0 - 44) << " " << num(ly) << ")\" text-anchor=\"middle\" font-size=\"10\">"
    << xml_escape(label) << "</text>\n";
  o << "</g>\n";
}

void draw_series(std::ostringstream& o, const Frame& f, const PlotPanel& panel, const PlotSeries& s,
                 double cx, double slot) {
  const std::size_t n = s.values.size();
  o << "<g class=\"series\" data-panel=\"" << xml_escape(panel.title) << "\" data-label=\""
    << xml_escape(s.label) << "\" data-count=\"" << n << "\"";
  const auto med = median(s.values);
  if (med) o << " data-median=\"" << PlotAxis::label(*med) << "\"";
  o << ">\n";
  const double label_y = f.y0 + f.h + 16;
  o << "<text x=\"" << num(cx) << "\" y=\"" << num(label_y)
    << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"" << s.colour << "\">"
    << xml_escape(s.label) << "</text>\n";
  o << "<text x=\"" << num(cx) << "\" y=\"" << num(label_y + 13)
    << "\" text-anchor=\"middle\" font-size=\"9\" fill=\"#555\">n = " << n << "</text>\n";
  if (n == 0) {
    o << "<text x=\"" << num(cx) << "\" y=\"" << num(f.y0 + f.h / 2)
      << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#888\">" << xml_escape(s.empty_note)
      << "</text>\n</g>\n";
    return;
  }
  const double q1 = f.y(*percentile(s.values, 25));
  const double q3 = f.y(*percentile(s.values, 75));
  const double lo = f.y(*std::min_element(s.values.begin(), s.values.end()));
  const double hi = f.y(*std::max_element(s.values.begin(), s.values.end()));
  const double box = slot * 0.42;
  // Whisker from the smallest to the largest value, with caps.
  o << "<line x1=\"" << num(cx) << "\" y1=\"" << num(lo) << "\" x2=\"" << num(cx) << "\" y2=\""
    << num(hi) << "\" stroke=\"" << s.colour << "\"/>\n";
  for (const double y : {lo, hi}) {
    o << "<line x1=\"" << num(cx - box / 4) << "\" y1=\"" << num(y) << "\" x2=\""
      << num(cx + box / 4) << "\" y2=\"" << num(y) << "\" stroke=\"" << s.colour << "\"/>\n";
  }
  // The box from the 25th to the 75th percentile.
  o << "<rect class=\"box\" x=\"" << num(cx - box / 2) << "\" y=\"" << num(q3) << "\" width=\""
    << num(box) << "\" height=\"" << num(std::max(1.0, q1 - q3)) << "\" fill=\"" << s.colour
    << "\" fill-opacity=\"0.18\" stroke=\"" << s.colour << "\"/>\n";
  // Every run, over the box.
  for (std::size_t i = 0; i < n; ++i) {
    o << "<circle class=\"run\" cx=\"" << num(cx + jitter(i) * box * 0.8) << "\" cy=\""
      << num(f.y(s.values[i])) << "\" r=\"2.2\" fill=\"" << s.colour
      << "\" fill-opacity=\"0.55\"/>\n";
  }
  // The median: a thick dark bar across the box, and its value beside it.
  const double my = f.y(*med);
  o << "<line class=\"median\" x1=\"" << num(cx - box / 2 - 3) << "\" y1=\"" << num(my)
    << "\" x2=\"" << num(cx + box / 2 + 3) << "\" y2=\"" << num(my)
    << "\" stroke=\"#111\" stroke-width=\"2.5\"><title>median " << PlotAxis::label(*med)
    << "</title></line>\n";
  o << "<text x=\"" << num(cx + box / 2 + 5) << "\" y=\"" << num(my - 3)
    << "\" font-size=\"9\" fill=\"#111\">" << PlotAxis::label(*med) << "</text>\n";
  o << "</g>\n";
}

void draw_panel(std::ostringstream& o, const PlotPanel& p, const PlotSpec& spec, double left,
                double top) {
  std::vector<double> all;
  for (const PlotSeries& s : p.series)
    all.insert(all.end(), s.values.begin(), s.values.end());
  const PlotAxis axis = PlotAxis::for_values(all, spec.log_above_ratio);
  const Frame f{left + kPlotLeft, top + kPlotTop, kPanelWidth - kPlotLeft - kPlotRight,
                kPanelHeight - kPlotTop - kPlotBottom, axis};
  o << "<g class=\"panel\" data-panel=\"" << xml_escape(p.title) << "\">\n";
  o << "<text x=\"" << num(f.x0 + f.w / 2) << "\" y=\"" << num(top + 20)
    << "\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\">" << xml_escape(p.title)
    << "</text>\n";
  draw_axis(o, f, spec);
  const double slot = f.w / static_cast<double>(std::max<std::size_t>(1, p.series.size()));
  for (std::size_t i = 0; i < p.series.size(); ++i)
    draw_series(o, f, p, p.series[i], f.x0 + slot * (static_cast<double>(i) + 0.5), slot);
  o << "</g>\n";
}

}  // namespace

std::string distribution_svg(const std::vector<PlotPanel>& panels, const PlotSpec& spec) {
  const int columns = std::max(1, std::min<int>(spec.columns, static_cast<int>(panels.size())));
  const int rows = static_cast<int>((panels.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  const double width = 2 * kMargin + columns * kPanelWidth;
  const double height = kHeader + std::max(1, rows) * kPanelHeight + kMargin;
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
    << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  o << "<title>" << xml_escape(spec.title) << "</title>\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << num(kMargin) << "\" y=\"26\" font-size=\"17\" font-weight=\"bold\">"
    << xml_escape(spec.title) << "</text>\n";
  o << "<text x=\"" << num(kMargin) << "\" y=\"46\" font-size=\"11\" fill=\"#444\">"
    << xml_escape(spec.subtitle) << "</text>\n";
  // Legend: one colour per series label, in the order the series first appear.
  std::vector<std::pair<std::string, std::string>> legend;
  for (const PlotPanel& p : panels) {
    for (const PlotSeries& s : p.series) {
      const bool known = std::any_of(legend.begin(), legend.end(),
                                     [&](const auto& l) { return l.first == s.label; });
      if (!known) legend.emplace_back(s.label, s.colour);
    }
  }
  o << "<g class=\"legend\">\n";
  double lx = kMargin;
  for (const auto& [label, colour] : legend) {
    o << "<rect x=\"" << num(lx) << "\" y=\"56\" width=\"12\" height=\"12\" fill=\"" << colour
      << "\"/>\n<text x=\"" << num(lx + 17) << "\" y=\"66\" font-size=\"11\">" << xml_escape(label)
      << "</text>\n";
    lx += 30 + 7.0 * static_cast<double>(label.size());
  }
  o << "<text x=\"" << num(lx + 10) << "\" y=\"66\" font-size=\"10\" fill=\"#555\">"
    << "box: 25th-75th percentile, whiskers: min-max, bar: median, dots: runs</text>\n";
  o << "</g>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double left =
        kMargin + static_cast<double>(i % static_cast<std::size_t>(columns)) * kPanelWidth;
    const double top =
        kHeader + static_cast<double>(i / static_cast<std::size_t>(columns)) * kPanelHeight;
    draw_panel(o, panels[i], spec, left, top);
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace pabt::batch
