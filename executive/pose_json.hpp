#pragma once

// Numbers and poses as the trace's `scene` and `poses` lines write them (docs/trace-format.md),
// shared by the recorder that writes the trace and the page writer that embeds meshes beside
// it, so that a pose prints alike in both.

#include <cmath>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace pabt::executive::pose_json {

/// Rounded to `1 / scale`; `+ 0.0` turns -0 into 0, so a value that rounds to zero prints as 0.
inline double rounded(double v, double scale) {
  return std::round(v * scale) / scale + 0.0;
}

/// Metres to the millimetre.
inline double mm(double v) {
  return rounded(v, 1000.0);
}

/// [x, y, z, qx, qy, qz, qw]: three.js's order for a position and a quaternion; positions to the
/// millimetre, the quaternion to 1e-4, with one sign per rotation so that equal poses print
/// alike.
inline nlohmann::ordered_json pose7(const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.rotation());
  const double s = q.w() < 0 ? -1.0 : 1.0;
  const Eigen::Vector3d t = p.translation();
  return nlohmann::ordered_json::array({mm(t.x()), mm(t.y()), mm(t.z()), rounded(s * q.x(), 1e4),
                                        rounded(s * q.y(), 1e4), rounded(s * q.z(), 1e4),
                                        rounded(s * q.w(), 1e4)});
}

}  // namespace pabt::executive::pose_json
