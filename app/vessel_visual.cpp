#include "vessel_visual.hpp"

#include "vesselsim/hydro/hull_shapes.hpp"

namespace vesselsim::app {
namespace {

Eigen::Vector3f ColorFor(const std::string& name) {
  if (name.find("battery") != std::string::npos) return {0.15f, 0.25f, 0.55f};
  if (name.find("electronics") != std::string::npos) return {0.20f, 0.20f, 0.22f};
  if (name.find("ballast") != std::string::npos) return {0.35f, 0.35f, 0.35f};
  if (name.find("probe") != std::string::npos) return {0.90f, 0.50f, 0.10f};
  return {0.60f, 0.60f, 0.55f};
}

}  // namespace

render::VesselVisual BuildVesselVisual(const sim::Model& m) {
  const sim::VesselGeometry g = sim::BuildVesselGeometry(m.scenario.vessel);
  render::VesselVisual v;
  render::VisualPart hull{"hull", {}, {0.93f, 0.93f, 0.89f}}, deck{"deck", {}, {0.66f, 0.48f, 0.30f}};
  hull.mesh_B.vertices = g.hull_V.vertices;
  deck.mesh_B.vertices = g.hull_V.vertices;
  for (std::size_t i = 0; i < g.hull_V.triangles.size(); ++i) {
    (i >= g.deck_first_triangle ? deck : hull).mesh_B.triangles.push_back(g.hull_V.triangles[i]);
  }
  for (render::VisualPart* p : {&hull, &deck}) {
    if (p->mesh_B.triangles.empty()) continue;
    p->mesh_B.Transform(hydro::Mat3::Identity(), -m.cg_V);
    v.parts.push_back(*p);
  }
  for (const sim::MassItem& item : m.scenario.vessel.masses) {
    if (item.size.minCoeff() <= 0) continue;
    render::VisualPart box{item.name, hydro::MakeBox(item.position - m.cg_V, item.size, 1), ColorFor(item.name)};
    v.parts.push_back(box);
  }
  for (const hydro::Thruster& t : m.thrusters) {
    const hydro::Vec3 c = t.spec().position_B, d = t.spec().direction_B;
    render::VisualPart pod{t.spec().name, hydro::MakeCylinder(c - 0.07 * d, c + 0.07 * d, 0.03, 16, 1), {0.08f, 0.08f, 0.08f}};
    v.parts.push_back(pod);
  }
  hydro::Vec3 lo = hydro::Vec3::Constant(1e300), hi = hydro::Vec3::Constant(-1e300);
  for (const auto& p : g.hull_V.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  v.length = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  return v;
}

}  // namespace vesselsim::app
