#pragma once
// Off-screen rendering of the boat in its waves: an OSMesa OpenGL 3.3 core-profile context (software,
// no display, no GPU), shader-lit flat-shaded meshes, a water surface tessellated around the boat and
// displaced by the same WaveField the physics used, drawn translucent after the boat so the waterline
// cuts the struts where the physics puts the surface, distance fog into a sky colour, 4x multisampling.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vesselsim/hydro/geometry.hpp"
#include "vesselsim/hydro/triangle_mesh.hpp"
#include "vesselsim/hydro/wave_field.hpp"
#include "vesselsim/render/camera.hpp"
#include "vesselsim/render/chart_overlay.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::render {

// One coloured part of the vessel in its body frame (origin at the CG).
struct VisualPart {
  std::string name;
  hydro::TriangleMesh mesh_B;
  Eigen::Vector3f color = Eigen::Vector3f(0.9f, 0.9f, 0.88f);  // linear RGB 0-1
};
struct VesselVisual {
  std::vector<VisualPart> parts;
  double length = 1;  // [m] for camera presets and the water patch
};

struct Frame {
  Camera camera;
  hydro::Pose pose;                        // the vessel's pose
  const hydro::WaveField* waves = nullptr; // calm water if null
  double t = 0;                            // [s] for the wave field
  std::vector<std::string> overlay;        // text lines drawn top left
  std::optional<ChartOverlay> chart;       // track, waypoints, scale and north, under the text
};

// Not copyable (owns the GL context). One renderer per thread.
class Renderer {
 public:
  // Throws RenderError when OSMesa cannot create a 3.3 core context of this size.
  Renderer(int width, int height, VesselVisual vessel);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image Render(const Frame& frame);
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vesselsim::render
