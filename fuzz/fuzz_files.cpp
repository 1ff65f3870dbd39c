#include "fuzz/fuzz_files.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pabt::fuzz {

namespace {

void remove_work_dir() {
  std::error_code ignored;
  std::filesystem::remove_all(work_dir(), ignored);
}

std::filesystem::path make_work_dir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("pabt-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "robots");
  std::filesystem::create_directories(dir / "case");
  const std::filesystem::path source(PABT_SOURCE_DIR);
  for (const auto* folder : {"scenarios/robots", "tests/executive/data/robots"}) {
    for (const auto& e : std::filesystem::directory_iterator(source / folder)) {
      std::error_code exists;  // a name in both folders: the first one stays
      std::filesystem::create_symlink(e.path(), dir / "robots" / e.path().filename(), exists);
    }
  }
  std::error_code exists;
  std::filesystem::create_directory_symlink(dir / "robots", dir / "case" / "robots", exists);
  return dir;
}

}  // namespace

const std::filesystem::path& work_dir() {
  // Never destroyed: remove_work_dir runs at exit, after static destructors would have run.
  static const std::filesystem::path* const dir = [] {
    const auto* d = new std::filesystem::path(make_work_dir());
    std::atexit(remove_work_dir);
    return d;
  }();
  return *dir;
}

std::filesystem::path write_case(const char* name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = work_dir() / "case" / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write the fuzz input");
  return file;
}

}  // namespace pabt::fuzz
