#include "executive/render/label_layout.hpp"

namespace pabt::executive::render {

bool PixelBox::overlaps(const PixelBox& o) const {
  return min.x() < o.max.x() && o.min.x() < max.x() && min.y() < o.max.y() && o.min.y() < max.y();
}

bool PixelBox::inside(const PixelBox& o) const {
  return min.x() >= o.min.x() && min.y() >= o.min.y() && max.x() <= o.max.x() &&
         max.y() <= o.max.y();
}

double LabelLayout::text_width(const std::string& text) const {
  std::size_t glyphs = 0;
  for (unsigned char c : text)
    glyphs += (c & 0xC0) != 0x80 ? 1 : 0;  // UTF-8: count the first byte of each character
  return 0.6 * font_ * static_cast<double>(glyphs);
}

PlacedLabel LabelLayout::place(const std::string& text, const PixelBox& target,
                               bool may_go_inside) {
  const double w = text_width(text), gap = 3.0;
  const Eigen::Vector2d c = 0.5 * (target.min + target.max);
  // Baselines: the text spans [baseline - 0.8 em, baseline + 0.25 em].
  const double ascent = 0.8 * font_, descent = 0.25 * font_;
  std::vector<Eigen::Vector2d> candidates;  // (centre x, baseline)
  const bool fits_inside =
      target.max.x() - target.min.x() >= w + 4 && target.max.y() - target.min.y() >= font_ + 4;
  if (may_go_inside && fits_inside) candidates.emplace_back(c.x(), c.y() + 0.35 * font_);
  candidates.emplace_back(c.x(), target.min.y() - gap - descent);
  candidates.emplace_back(c.x(), target.max.y() + gap + ascent);
  candidates.emplace_back(target.max.x() + gap + w / 2, c.y() + 0.35 * font_);
  candidates.emplace_back(target.min.x() - gap - w / 2, c.y() + 0.35 * font_);
  for (int step = 1; step <= 3; ++step) {
    const double up = step * (font_ + 2);
    candidates.emplace_back(c.x(), target.min.y() - gap - descent - up);
    candidates.emplace_back(c.x(), target.max.y() + gap + ascent + up);
  }
  const auto box_at = [&](const Eigen::Vector2d& p) {
    return PixelBox{{p.x() - w / 2, p.y() - ascent}, {p.x() + w / 2, p.y() + descent}};
  };
  std::size_t chosen = candidates.size();
  for (std::size_t i = 0; i < candidates.size() && chosen == candidates.size(); ++i) {
    const PixelBox b = box_at(candidates[i]);
    if (!b.inside(area_)) continue;
    bool free = true;
    for (const PixelBox& p : placed_)
      free = free && !p.overlaps(b);
    if (free) chosen = i;
  }
  // Crowded: above the thing (the first outside place), overlapping or not.
  if (chosen == candidates.size()) chosen = may_go_inside && fits_inside ? 1 : 0;
  const PixelBox b = box_at(candidates[chosen]);
  placed_.push_back(b);
  return PlacedLabel{candidates[chosen].x(), candidates[chosen].y(), b};
}

}  // namespace pabt::executive::render
