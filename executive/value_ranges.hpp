#pragma once

// The ranges of a scenario's numbers and the sizes of its lists, in one place: the readers
// refuse a value outside them at its FILE:LINE:COL, the command line refuses the flags that
// override them, and docs/scenario-format.md ("Ranges and limits") lists them. Each bound is
// far beyond any scene pabt is meant for and close enough that the run stays bounded: a
// NaN, an infinity or 1e300 is never a scene, only a typo or a fuzzer.

#include <cstddef>
#include <cstdint>

namespace pabt::executive {

/// Every number in a file (coordinates, sizes, times, masses, angles) is finite and at most
/// this in magnitude.
inline constexpr double kMaxMagnitude = 1e6;

/// `limits.max_sim_time`, `--max-sim-time`, `batch --timeout`: seconds in (0, 1e6] (11 days).
inline constexpr double kMaxSimTimeLimit = 1e6;
/// `limits.tick_hz`: control rate in (0, 1000] Hz.
inline constexpr double kMaxTickHz = 1000.0;
/// `physics.step_hz`: physics rate in (0, 10000] Hz.
inline constexpr double kMaxStepHz = 10000.0;
/// Physics steps per control tick, `step_hz / tick_hz` rounded: at least one (else simulated
/// time never advances), at most this many (else one tick costs minutes).
inline constexpr double kMaxStepsPerTick = 1000.0;

/// Any list (objects, furniture, regions, movers, waypoints, events, faults, goals) has at
/// most this many items.
inline constexpr std::size_t kMaxListLength = 10000;
/// A scenario file is at most this many bytes: yaml-cpp holds ~90 bytes per byte read (a 3 MB
/// list of waypoints took 260 MB and 15 s), and a generated 1000-object scene is ~190 kB.
inline constexpr std::size_t kMaxScenarioBytes = 1u << 20;

/// The counts of `limits:`.
inline constexpr std::int64_t kMaxExpansionsLimit = 1'000'000;
inline constexpr std::int64_t kMaxDepthLimit = 1000;
inline constexpr std::int64_t kMaxTreeNodesLimit = 10'000'000;
inline constexpr std::int64_t kMaxRetriesLimit = 1000;
/// A fault's `on_attempt` and `count`.
inline constexpr std::int64_t kMaxFaultCount = 1'000'000;

}  // namespace pabt::executive
