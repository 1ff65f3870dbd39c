#pragma once

// Generated rearrangement scenarios for the scaling study: N cubes in rows on the floor of a
// room, each to be carried into the bin of its row at the far wall, while a cleaning robot (a
// mover) crosses the room between the cubes and the bins. The room, the bins and the limits
// grow with N; the cubes' start poses and the mover's speed are random ranges, so that one
// file varies over the seeds of a batch.
//
// By default the rows make a square grid, so a row (and the drive along it, and the number of
// cubes its bin receives) grows as the square root of N. With a fixed row length only the
// number of rows grows: every cube's carry and its bin's crowding are the same at every N, and
// what grows with N is the task's count of objects alone.

#include <cstdint>
#include <string>

namespace pabt::generate {

struct RearrangementOptions {
  int objects = 1;         ///< N, at least 1
  std::uint64_t seed = 1;  ///< written as the file's `seed:`
  bool mover = true;       ///< the cleaning robot crossing the room
  /// The robot's URDF as the file should name it: absolute, or relative to where the file
  /// will be saved.
  std::string urdf = "robots/single_arm.urdf";
  /// Cubes per row, and so per bin; 0: as many rows as columns (a square grid).
  int row_length = 0;
};

/// The scenario as YAML text (docs/scenario-format.md). Throws std::invalid_argument for
/// fewer than 1 object or a negative row length.
std::string rearrangement_yaml(const RearrangementOptions& options);

}  // namespace pabt::generate
