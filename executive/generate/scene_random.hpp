#pragma once

// The generator's random draws. std::mt19937_64's output is fixed by the standard, but the
// standard distributions are not (libstdc++ and libc++ draw different numbers), so a scene
// would differ between compilers; these draws are written out, as the scenario loader's
// random ranges are (docs/scenario-format.md, "Random ranges").

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace pabt::generate {

class SceneRandom {
 public:
  explicit SceneRandom(std::uint64_t seed) : engine_(seed) {}

  /// In [0, 1): the top 53 bits of the next output.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + unit() * (hi - lo); }
  /// In lo..hi, both included.
  int integer(int lo, int hi) {
    return lo + static_cast<int>(unit() * static_cast<double>(hi - lo + 1));
  }
  bool chance(double p) { return unit() < p; }
  template <typename T>
  const T& pick(const std::vector<T>& options) {
    return options[static_cast<std::size_t>(unit() * static_cast<double>(options.size()))];
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace pabt::generate
