#include "fuzz/fuzz_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace pabt::fuzz {

namespace {

void remove_work_dir() {
  std::error_code ignored;
  std::filesystem::remove_all(work_dir(), ignored);
}

constexpr std::string_view kPrefix = "pabt-fuzz-";

// A fuzzer that crashed, timed out or was killed (libFuzzer ends such a process itself, and
// -fork ends its jobs) could not remove its folder: the next one removes the folders of
// processes that no longer exist.
void remove_stale_work_dirs(const std::filesystem::path& temp) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(temp, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0) continue;
    const std::string pid = name.substr(kPrefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      std::filesystem::remove_all(e.path(), ignored);
    }
  }
}

std::filesystem::path make_work_dir() {
  const std::filesystem::path temp = std::filesystem::temp_directory_path();
  remove_stale_work_dirs(temp);
  const std::filesystem::path dir = temp / (std::string(kPrefix) + std::to_string(::getpid()));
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
