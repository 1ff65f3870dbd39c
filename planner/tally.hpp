#pragma once

// Field-wise arithmetic for the run's counts of work, defined once: a struct of counters lists
// its fields in `fields()` (member pointers), and gets `+=`, `-` and `==` from here, instead of
// each struct spelling out one line per field and operator (motion_stats.hpp's
// `PlanningWork`, executive/run_report.hpp's `PlanningCost`). A field may itself be a tally.

#include <concepts>
#include <tuple>

namespace pabt::planner {

/// A struct whose counters are listed by `static constexpr auto fields()`, a tuple of
/// pointers to its data members.
template <class T>
concept Tally = requires {
  std::tuple_size<decltype(T::fields())>::value;
};

template <Tally T>
T& operator+=(T& a, const T& b) {
  std::apply([&](auto... field) { ((a.*field += b.*field), ...); }, T::fields());
  return a;
}

template <Tally T>
T operator-(T a, const T& b) {
  std::apply([&](auto... field) { ((a.*field = a.*field - b.*field), ...); }, T::fields());
  return a;
}

}  // namespace pabt::planner
