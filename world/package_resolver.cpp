#include "world/package_resolver.hpp"

#include <cstdlib>
#include <system_error>

#include "world/world_error.hpp"

namespace pabt::world {
namespace {

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

}  // namespace

PackageResolver::PackageResolver(PackageMap packages,
                                 std::vector<std::filesystem::path> search_path)
    : packages_(std::move(packages)), search_path_(std::move(search_path)) {}

std::vector<std::filesystem::path> PackageResolver::parse_search_path(std::string_view list) {
  std::vector<std::filesystem::path> out;
  while (!list.empty()) {
    const std::size_t colon = list.find(':');
    const std::string_view entry = list.substr(0, colon);
    if (!entry.empty()) out.emplace_back(entry);
    if (colon == std::string_view::npos) break;
    list.remove_prefix(colon + 1);
  }
  return out;
}

std::vector<std::filesystem::path> PackageResolver::search_path_from_environment() {
  const char* value = std::getenv("PABT_PACKAGE_PATH");
  return value ? parse_search_path(value) : std::vector<std::filesystem::path>{};
}

std::filesystem::path PackageResolver::package_dir(std::string_view package) const {
  if (const auto it = packages_.find(package); it != packages_.end()) return it->second;
  std::error_code ec;
  for (const std::filesystem::path& dir : search_path_) {
    const std::filesystem::path candidate = dir / package;
    if (std::filesystem::is_directory(candidate, ec)) return candidate;
  }
  std::string where = "robot.packages";
  where += search_path_.empty() ? " (PABT_PACKAGE_PATH is empty)"
                                : " nor in a folder of PABT_PACKAGE_PATH";
  throw WorldError("unknown package '" + std::string(package) + "': not in " + where);
}

std::filesystem::path PackageResolver::resolve(std::string_view uri,
                                               const std::filesystem::path& urdf_dir) const {
  if (uri.starts_with(kPackageScheme)) {
    std::string_view rest = uri.substr(kPackageScheme.size());
    const std::size_t slash = rest.find('/');
    const std::string_view package = rest.substr(0, slash);
    if (package.empty() || slash == std::string_view::npos || slash + 1 == rest.size())
      throw WorldError("'" + std::string(uri) +
                       "' is not of the form package://PACKAGE/PATH/TO/FILE");
    return (package_dir(package) / rest.substr(slash + 1)).lexically_normal();
  }
  if (uri.starts_with(kFileScheme)) {
    const std::filesystem::path path(uri.substr(kFileScheme.size()));
    if (!path.is_absolute())
      throw WorldError("'" + std::string(uri) + "': a file:// URI needs an absolute path");
    return path.lexically_normal();
  }
  if (const std::size_t scheme = uri.find("://"); scheme != std::string_view::npos)
    throw WorldError("'" + std::string(uri) + "': only package://, file:// and plain paths " +
                     "are supported");
  if (uri.empty()) throw WorldError("empty mesh file name");
  const std::filesystem::path path(uri);
  return (path.is_absolute() ? path : urdf_dir / path).lexically_normal();
}

}  // namespace pabt::world
