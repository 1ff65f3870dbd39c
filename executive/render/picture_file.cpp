#include "executive/render/picture_file.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "executive/render/scene_svg.hpp"

namespace pabt::executive::render {

namespace {

// Writes `text` to `file`; an error names `picture`, the file the user asked for.
void write_text(const std::filesystem::path& file, const std::string& text,
                const std::filesystem::path& picture) {
  if (file.has_parent_path()) {
    std::error_code ignored;  // a folder that cannot be made shows as the file not opening
    std::filesystem::create_directories(file.parent_path(), ignored);
  }
  errno = 0;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) {
    std::string message = picture.string() + ": cannot write the picture";
    if (errno != 0) message += " (" + std::string(std::strerror(errno)) + ")";
    throw std::runtime_error(message);
  }
}

}  // namespace

PictureFormat picture_format(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".svg") return PictureFormat::Svg;
  if (ext == ".png") return PictureFormat::Png;
  if (ext.empty()) {
    throw std::runtime_error(file.string() + ": no picture format (name the picture .svg or .png)");
  }
  throw std::runtime_error(file.string() + ": unknown picture format '" + ext +
                           "' (the picture is written as .svg or .png)");
}

void svg_to_png(const std::filesystem::path& svg, const std::filesystem::path& png) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(png.string() + ": cannot start rsvg-convert");
  if (pid == 0) {
    const std::string in = svg.string(), out = png.string();
    execlp("rsvg-convert", "rsvg-convert", "--format=png", "-o", out.c_str(), in.c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    throw std::runtime_error(png.string() +
                             ": cannot write PNG without 'rsvg-convert' (Debian's librsvg2-bin; "
                             "or write .svg)");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(png.string() + ": rsvg-convert could not write the PNG");
  }
}

void write_picture(const SceneSnapshot& scene, const std::filesystem::path& file) {
  const PictureFormat format = picture_format(file);
  const std::string svg = scene_svg(scene);
  if (format == PictureFormat::Svg) {
    write_text(file, svg, file);
    return;
  }
  // Beside the PNG, so that a folder that cannot be written fails here, named.
  std::filesystem::path temporary = file;
  temporary += ".svg.tmp";
  write_text(temporary, svg, file);
  try {
    svg_to_png(temporary, file);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code ignored;
  std::filesystem::remove(temporary, ignored);
}

}  // namespace pabt::executive::render
