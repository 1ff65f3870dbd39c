#pragma once

// Where a picture's labels go: each beside the thing it names (inside it when it is large
// enough, else above, below, right or left of it), the first place that overlaps no label
// placed before and stays in the picture. Labels are placed in the order asked, so the caller
// asks for the most important first.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace pabt::executive::render {

/// A box in picture coordinates (pixels, y down).
struct PixelBox {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  bool overlaps(const PixelBox& o) const;
  bool inside(const PixelBox& o) const;
};

struct PlacedLabel {
  double x = 0.0;  ///< the text's centre (text-anchor middle)
  double y = 0.0;  ///< its baseline
  PixelBox box;
};

class LabelLayout {
 public:
  /// Labels must stay within `area`; `font_px` is their size.
  LabelLayout(PixelBox area, double font_px) : area_(area), font_(font_px) {}

  /// The place for `text` naming a thing whose outline has the bounding box `target`.
  /// `may_go_inside`: the label may sit inside the thing (furniture, regions).
  PlacedLabel place(const std::string& text, const PixelBox& target, bool may_go_inside);

  /// The width of `text` at the layout's size, estimated (no font metrics headless): an
  /// average sans-serif glyph is about 0.6 em wide.
  double text_width(const std::string& text) const;

 private:
  PixelBox area_;
  double font_;
  std::vector<PixelBox> placed_;
};

}  // namespace pabt::executive::render
