#pragma once

// Distribution plots as hand-written SVG (no plotting library): one panel per scenario, in each
// a box plot per executive side by side, with every run drawn as a point over its box.

#include <string>
#include <vector>

#include "bt/xml_escape.hpp"

namespace pabt::batch {

/// The values of one executive in one panel.
struct PlotSeries {
  std::string label;   ///< "pabt"
  std::string colour;  ///< any SVG colour: "#1f77b4"
  std::vector<double> values;
  /// Shown in the series' place when it has no values ("no runs", "no successful runs").
  std::string empty_note = "no runs";
};

struct PlotPanel {
  std::string title;  ///< the scenario
  std::vector<PlotSeries> series;
};

struct PlotSpec {
  std::string title;     ///< "Simulated time to goal"
  std::string subtitle;  ///< what the values are, over which runs
  std::string y_label;   ///< "time to goal (s)"
  /// A panel whose values span more than this ratio gets a logarithmic axis.
  double log_above_ratio = 1e300;
  int columns = 4;
};

/// The whole figure as an SVG document: the title and a legend (a colour per series label) at
/// the top, the panels below in rows. Every series is a `<g class="series">` carrying
/// `data-panel`, `data-label`, `data-count` and (with values) `data-median`, so that tools and
/// tests can find what was drawn.
std::string distribution_svg(const std::vector<PlotPanel>& panels, const PlotSpec& spec);

/// `text` with & < > " ' escaped for XML (one definition, shared with the tree's XML export).
using bt::xml_escape;

}  // namespace pabt::batch
