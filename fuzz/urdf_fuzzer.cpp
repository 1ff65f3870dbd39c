// libFuzzer target: URDF text -> world::RobotModel, through RobotModel::load (what a scenario's
// `robot.urdf` goes through when it is validated and when it runs). The property, beyond "no
// sanitizer report, no crash, no hang": whatever the text, the loader either returns a model
// or throws a WorldError (a message that names the file and the part at fault). Any other
// exception would reach the user as an unlocated "pabt: error: ..." and is reported as a crash.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "fuzz/fuzz_files.hpp"
#include "world/robot_model.hpp"
#include "world/world_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = pabt::fuzz::write_case("fuzz.urdf", data, size);
  try {
    (void)pabt::world::RobotModel::load(file);
  } catch (const pabt::world::WorldError&) {
    // A refusal: what the loader promises for a file it cannot use.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_urdf: an error other than WorldError escaped: %s\n", e.what());
    std::abort();
  }
  return 0;
}
