#pragma once

// A scene snapshot as one SVG picture (`pabt render`): a top-down view (x right, y up) above
// a side view (x right, z up, seen from -y), both orthographic and at the same scale, their x
// axes aligned, with a metre grid.
//
// Every item is a `<g class="KIND" data-name="NAME">` (KIND: floor, furniture, region,
// charger, object, mover, link, reach, robot, mover-path) holding its outline: a `<polygon>`
// (the convex hull of the solid's projection, exact for boxes, cylinders and meshes' hulls) or
// a `<circle>` (spheres, reach envelopes). Labels are `<text class="label"
// data-for="KIND:NAME">`, laid out so that they do not overlap where there is room. Each view
// is a `<g class="view" data-view="top|side">` whose `data-origin-x`, `data-origin-y` and
// `data-px-per-m` give the mapping from metres to the picture: px = origin_x + k * x,
// py = origin_y - k * (y or z). Tools and tests read the picture through them.

#include <string>

#include "executive/render/scene_snapshot.hpp"

namespace pabt::executive::render {

struct SvgOptions {
  double width_px = 960.0;     ///< the picture's width (the height follows the scene)
  double max_view_px = 900.0;  ///< no view is taller than this
  double label_font_px = 11.0;
};

std::string scene_svg(const SceneSnapshot& scene, const SvgOptions& options = {});

}  // namespace pabt::executive::render
