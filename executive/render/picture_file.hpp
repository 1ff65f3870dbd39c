#pragma once

// Writing a scene's picture to a file: SVG as `scene_svg` writes it, or PNG converted from
// that SVG by `rsvg-convert` (Debian's librsvg2-bin), so that both formats show the same
// drawing from one piece of code.

#include <filesystem>
#include <string>

#include "executive/render/scene_snapshot.hpp"

namespace pabt::executive::render {

enum class PictureFormat { Svg, Png };

/// The format a file name asks for, from its extension (.svg or .png, in any case). Throws
/// std::runtime_error "FILE: ..." naming the formats for any other.
PictureFormat picture_format(const std::filesystem::path& file);

/// Writes `scene` to `file` (its folder is created when missing). Throws std::runtime_error
/// "FILE: ..." when the file cannot be written or, for PNG, `rsvg-convert` is missing or
/// fails.
void write_picture(const SceneSnapshot& scene, const std::filesystem::path& file);

/// Converts the SVG file `svg` to the PNG file `png` with `rsvg-convert`; throws as above.
void svg_to_png(const std::filesystem::path& svg, const std::filesystem::path& png);

}  // namespace pabt::executive::render
