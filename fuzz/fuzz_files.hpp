#pragma once

// What both fuzz targets need: the loaders read files, not memory, so each input is written to
// a file in a folder of the fuzzing process's own before it is loaded.

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace pabt::fuzz {

/// This process's work folder, `$TMPDIR/pabt-fuzz-PID/`, made on first use and removed when
/// the process exits normally (and by the next fuzzer when this one crashed or was killed:
/// the folders of dead PIDs are removed when a work folder is made). It holds `robots/` (links to
/// the URDFs of scenarios/robots and tests/executive/data/robots) and `case/robots` (a link to it),
/// so that a seed's `urdf: robots/X.urdf` or `urdf: ../robots/X.urdf` resolves from `case/`. Keyed
/// by PID: parallel fuzzers (-jobs, -fork) do not share one.
const std::filesystem::path& work_dir();

/// Writes `size` bytes to `work_dir()/case/NAME` (truncating it) and returns the path.
std::filesystem::path write_case(const char* name, const std::uint8_t* data, std::size_t size);

}  // namespace pabt::fuzz
