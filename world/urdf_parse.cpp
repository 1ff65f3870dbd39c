#include "world/urdf_parse.hpp"

#include <exception>
#include <mutex>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace pabt::world {
namespace {

// urdfdom reports why a file does not parse only through console_bridge; collect the errors
// so that the caller can say it (instead of a bare "parse failed" and a line on stderr).
class ErrorCollector final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

}  // namespace

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, std::string& errors) {
  // console_bridge's handler is process-wide.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  ErrorCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    collector.errors += e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  errors = std::move(collector.errors);
  return model;
}

}  // namespace pabt::world
