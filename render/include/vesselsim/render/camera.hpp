#pragma once
// Cameras in the NED world, their GL matrices, and projection of a world point to a pixel.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::render {

struct Camera {
  Eigen::Vector3d eye_N = Eigen::Vector3d(-6, 0, -2);  // [m] NED
  Eigen::Vector3d target_N = Eigen::Vector3d::Zero();  // [m] NED
  Eigen::Vector3d up_N = Eigen::Vector3d(0, 0, -1);    // NED "up"
  double fov_deg = 40;                                  // vertical field of view
  double near_m = 0.05, far_m = 400;
};

// Named presets around the boat at `pose`, sized by the boat's length L:
//   chase: behind and above, following the heading;   side: abeam to starboard, level (pitch, heave);
//   bow: ahead, looking aft (roll);   stern: astern, looking forward (roll);   top: overhead, north up (track).
const std::vector<std::string>& CameraPresets();
std::optional<Camera> PresetCamera(const std::string& name, const hydro::Pose& pose, double length);

// GL view and projection matrices (column vectors, OpenGL clip conventions).
Eigen::Matrix4d ViewMatrix(const Camera& c);
Eigen::Matrix4d ProjectionMatrix(const Camera& c, double aspect);
// The pixel (x right, y down, pixel centres at half integers) where a world point appears in a
// width x height image; nullopt behind the camera.
std::optional<Eigen::Vector2d> ProjectToPixel(const Camera& c, int width, int height, const Eigen::Vector3d& p_N);

}  // namespace vesselsim::render
