#include "kernel/scenes/tillage_tools.hpp"

#include <cmath>
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>

#include "kernel/common/input_error.hpp"
#include "kernel/geometry/stl_reader.hpp"

namespace demcal {

using nlohmann::json;
using Soup = std::vector<std::array<Vec3, 3>>;

namespace {

double rad(double deg) { return deg * M_PI / 180.0; }

// Closes a surface patch P[i][j] into a solid `thickness` thick behind its face, the face being the
// side P_i x P_j points to: the face, its offset copy reversed, and four side strips. Every edge is
// then shared by two triangles running it in opposite directions (outward winding).
void thick_patch(const std::vector<std::vector<Vec3>>& P, double thickness, Soup& out) {
  const int nu = int(P.size()) - 1, nv = int(P[0].size()) - 1;
  std::vector<std::vector<Vec3>> B = P;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Vec3 du = P[std::min(i + 1, nu)][j] - P[std::max(i - 1, 0)][j];
      const Vec3 dv = P[i][std::min(j + 1, nv)] - P[i][std::max(j - 1, 0)];
      B[i][j] = P[i][j] - thickness * du.cross(dv).normalized();
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Vec3 &a = P[i][j], &b = P[i + 1][j], &c = P[i + 1][j + 1], &d = P[i][j + 1];
      out.push_back({a, b, c});
      out.push_back({a, c, d});
      const Vec3 &a2 = B[i][j], &b2 = B[i + 1][j], &c2 = B[i + 1][j + 1], &d2 = B[i][j + 1];
      out.push_back({a2, c2, b2});
      out.push_back({a2, d2, c2});
    }
  // The face's boundary, directed as its triangles run it; each edge a -> b gets a side quad.
  auto side = [&](int ia, int ja, int ib, int jb) {
    const Vec3 &a = P[ia][ja], &b = P[ib][jb], &a2 = B[ia][ja], &b2 = B[ib][jb];
    out.push_back({b, a, a2});
    out.push_back({b, a2, b2});
  };
  for (int i = 0; i < nu; ++i) side(i, 0, i + 1, 0);
  for (int j = 0; j < nv; ++j) side(nu, j, nu, j + 1);
  for (int i = nu; i > 0; --i) side(i, nv, i - 1, nv);
  for (int j = nv; j > 0; --j) side(0, j, 0, j - 1);
}

// A flat plate: the parallelogram o, o + e1, o + e2 as its face, `thickness` behind (e1 x e2 in front).
void plate(const Vec3& o, const Vec3& e1, const Vec3& e2, double thickness, Soup& out) {
  thick_patch({{o, o + e2}, {o + e1, o + e1 + e2}}, thickness, out);
}

}  // namespace

geometry::TriangleMesh tine_mesh(const TineShape& s) {
  const double t = rad(s.rake_deg);
  // Face from the bottom edge (x = 0, z = 0) up along the blade; e1 x e2 points forward (and up for a
  // positive rake): the working side.
  const Vec3 up = Vec3(-std::sin(t), 0.0, std::cos(t)) * (s.height / std::cos(t));
  Soup soup;
  plate(Vec3(0.0, 0.5 * s.width, 0.0), up, Vec3(0.0, -s.width, 0.0), s.thickness, soup);
  return geometry::TriangleMesh::from_triangles(soup);
}

geometry::TriangleMesh strip_till_shank_mesh(const StripTillShape& s) {
  Soup soup;
  const double b = rad(s.point_lift_deg), g = rad(s.shank_rake_deg);
  // The point: its working face rises back from the tip at the lift angle.
  const Vec3 along = Vec3(-std::cos(b), 0.0, std::sin(b));
  plate(Vec3(0.0, 0.5 * s.point_width, 0.0), s.point_length * along, Vec3(0.0, -s.point_width, 0.0), s.point_thickness,
        soup);
  // The shank: one bent solid (no overlapping faces), its leading face starting inside the point,
  // swept back `shank_rake_deg` for `lower_height`, then vertical to the top; `shank_chord` deep.
  const Vec3 foot = 0.35 * s.point_length * along - Vec3(0.0, 0.0, 0.5 * s.point_thickness);
  const Vec3 bend = foot + Vec3(-std::tan(g) * s.lower_height, 0.0, s.lower_height);
  const Vec3 top(bend.x(), 0.0, s.height);
  const double h = 0.5 * s.shank_thickness;
  std::vector<std::vector<Vec3>> P = {{foot + Vec3(0, h, 0), foot - Vec3(0, h, 0)},
                                      {bend + Vec3(0, h, 0), bend - Vec3(0, h, 0)},
                                      {top + Vec3(0, h, 0), top - Vec3(0, h, 0)}};
  thick_patch(P, s.shank_chord, soup);
  return geometry::TriangleMesh::from_triangles(soup);
}

Vec3 plow_surface_point(const PlowShape& s, double u, double v) {
  // Landside edge: a circular arc in y = 0 whose slope turns from a0 to a1 over its length. a0 is
  // chosen so the share's slope measured across its edge (perpendicular to the generatrix, the
  // share angle to the furrow bottom) is share_lift_deg: tan a0 = tan(eps0) sin(theta0).
  const double th0 = rad(s.share_edge_deg);
  const double a0 = std::atan(std::tan(rad(s.share_lift_deg)) * std::sin(th0)), a1 = rad(s.top_lift_deg);
  const double turn = a1 - a0;
  const double length = s.height * turn / (std::cos(a0) - std::cos(a1));  // arc length reaching z = height
  const double a = a0 + turn * u;
  const double k = length / turn;
  const Vec3 edge(-k * (std::sin(a) - std::sin(a0)), 0.0, k * (std::cos(a0) - std::cos(a)));
  const double z = edge.z();
  const double q = z <= s.share_height ? 0.0 : (z - s.share_height) / (s.height - s.share_height);
  const double th = th0 + (rad(s.top_edge_deg) - th0) * q * q;
  const Vec3 gen(-std::cos(th), -std::sin(th), 0.0);  // back and to the right
  return edge + v * (s.width / std::sin(th)) * gen;
}

geometry::TriangleMesh plow_body_mesh(const PlowShape& s) {
  Soup soup;
  std::vector<std::vector<Vec3>> P(s.rows + 1, std::vector<Vec3>(s.columns + 1));
  for (int i = 0; i <= s.rows; ++i)
    for (int j = 0; j <= s.columns; ++j) P[i][j] = plow_surface_point(s, double(i) / s.rows, double(j) / s.columns);
  thick_patch(P, s.thickness, soup);  // P_u x P_v faces forward, right and up: the working side
  // Landside: a vertical plate whose outer face is the plane y = 0 facing the furrow wall (+y),
  // starting a little behind the share point so no vertex coincides with the surface's.
  const double start = 0.02;
  plate(Vec3(-start, 0.0, 0.002), Vec3(-(s.landside_length - start), 0.0, 0.0), Vec3(0.0, 0.0, s.landside_height),
        s.thickness, soup);
  return geometry::TriangleMesh::from_triangles(soup);
}

namespace {

geometry::TriangleMesh placed_stl(JsonReader& r, const json& tool, const std::string& path, const std::string& scene_dir,
                                  json& echo) {
  const auto file = r.string(tool, path, "file");
  double scale = 1.0;
  Vec3 shift = Vec3::Zero(), rotation_deg = Vec3::Zero();
  if (const json* p = r.member(tool, path, "placement", json::value_t::object, false)) {
    r.known_keys(*p, path + "/placement", {"translation", "rotation_deg", "scale"});
    shift = r.vec3(*p, path + "/placement", "translation", Vec3::Zero());
    rotation_deg = r.vec3(*p, path + "/placement", "rotation_deg", Vec3::Zero());
    scale = r.positive(*p, path + "/placement", "scale", 1.0);
  }
  if (!file) return {};
  std::filesystem::path p(*file);
  if (p.is_relative()) p = std::filesystem::path(scene_dir) / p;
  echo = {{"file", p.string()}, {"scale", scale}, {"translation", {shift.x(), shift.y(), shift.z()}},
          {"rotation_deg", {rotation_deg.x(), rotation_deg.y(), rotation_deg.z()}}};
  geometry::TriangleMesh mesh;
  try {
    mesh = geometry::read_stl(p.string(), scale);
  } catch (const InputError& e) {
    r.error(path + "/file", e.what());
    return {};
  }
  // Scale, then rotate about x, y, z in that order (fixed axes), then translate.
  const Mat3 R = (Eigen::AngleAxisd(rad(rotation_deg.z()), Vec3::UnitZ()) *
                  Eigen::AngleAxisd(rad(rotation_deg.y()), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rad(rotation_deg.x()), Vec3::UnitX()))
                     .toRotationMatrix();
  Soup soup;
  for (const auto& t : mesh.triangles)
    soup.push_back({R * mesh.vertices[t[0]] + shift, R * mesh.vertices[t[1]] + shift, R * mesh.vertices[t[2]] + shift});
  return geometry::TriangleMesh::from_triangles(soup);
}

}  // namespace

ToolSpec read_tool(JsonReader& r, const json& tool, const std::string& path, double depth, const std::string& scene_dir) {
  ToolSpec out;
  const auto type = r.string(tool, path, "type");
  if (!type) return out;
  out.type = *type;
  // Default heights put the tool's top a clear 0.15 m or half the depth above the surface.
  const double clear = depth + std::max(0.15, 0.5 * depth);
  if (out.type == "tine") {
    r.known_keys(tool, path, {"type", "material", "width", "thickness", "rake_deg", "height"});
    TineShape s;
    s.width = r.positive(tool, path, "width", s.width);
    s.thickness = r.positive(tool, path, "thickness", s.thickness);
    s.rake_deg = r.in_range(tool, path, "rake_deg", -60.0, 60.0, false, false, s.rake_deg);
    s.height = r.positive(tool, path, "height", clear);
    out.symmetric = true;
    out.parameters = {{"width", s.width}, {"thickness", s.thickness}, {"rake_deg", s.rake_deg}, {"height", s.height}};
    if (r.ok()) out.mesh = tine_mesh(s);
  } else if (out.type == "wide_blade") {
    r.known_keys(tool, path, {"type", "material", "rake_angle_deg", "thickness", "height"});
    TineShape s;
    // McKyes' alpha to the horizontal; below 30 degrees the blade is more a share than a blade and the
    // failure is no longer the single wedge the equation assumes.
    const double alpha = r.in_range(tool, path, "rake_angle_deg", 30.0, 90.0, false, false, 90.0);
    s.rake_deg = 90.0 - alpha;
    s.thickness = r.positive(tool, path, "thickness", s.thickness);
    s.height = r.positive(tool, path, "height", clear);
    out.symmetric = true;
    out.spans_bin = true;
    out.blade = s;
    out.parameters = {{"rake_angle_deg", alpha}, {"thickness", s.thickness}, {"height", s.height}};
  } else if (out.type == "strip_till_shank") {
    r.known_keys(tool, path, {"type", "material", "point_width", "point_length", "point_lift_deg", "point_thickness",
                              "shank_thickness", "shank_chord", "shank_rake_deg", "lower_height", "height"});
    StripTillShape s;
    s.point_width = r.positive(tool, path, "point_width", s.point_width);
    s.point_length = r.positive(tool, path, "point_length", s.point_length);
    s.point_lift_deg = r.in_range(tool, path, "point_lift_deg", 0.0, 60.0, false, false, s.point_lift_deg);
    s.point_thickness = r.positive(tool, path, "point_thickness", s.point_thickness);
    s.shank_thickness = r.positive(tool, path, "shank_thickness", s.shank_thickness);
    s.shank_chord = r.positive(tool, path, "shank_chord", s.shank_chord);
    s.shank_rake_deg = r.in_range(tool, path, "shank_rake_deg", 0.0, 60.0, false, false, s.shank_rake_deg);
    s.lower_height = r.positive(tool, path, "lower_height", s.lower_height);
    s.height = r.positive(tool, path, "height", std::max(clear, s.lower_height + 0.05));
    if (s.height <= s.lower_height) r.error(path + "/height", "must exceed lower_height");
    out.symmetric = true;
    out.parameters = {{"point_width", s.point_width},         {"point_length", s.point_length},
                      {"point_lift_deg", s.point_lift_deg},   {"point_thickness", s.point_thickness},
                      {"shank_thickness", s.shank_thickness}, {"shank_chord", s.shank_chord},
                      {"shank_rake_deg", s.shank_rake_deg},   {"lower_height", s.lower_height},
                      {"height", s.height}};
    if (r.ok()) out.mesh = strip_till_shank_mesh(s);
  } else if (out.type == "plow_body") {
    r.known_keys(tool, path, {"type", "material", "width", "share_lift_deg", "share_edge_deg", "top_lift_deg",
                              "top_edge_deg", "share_height", "height", "thickness", "landside_length",
                              "landside_height", "rows", "columns"});
    PlowShape s;
    s.width = r.positive(tool, path, "width", s.width);
    s.share_lift_deg = r.in_range(tool, path, "share_lift_deg", 5.0, 60.0, false, false, s.share_lift_deg);
    s.share_edge_deg = r.in_range(tool, path, "share_edge_deg", 15.0, 75.0, false, false, s.share_edge_deg);
    s.top_lift_deg = r.in_range(tool, path, "top_lift_deg", 45.0, 130.0, false, false, s.top_lift_deg);
    s.top_edge_deg = r.in_range(tool, path, "top_edge_deg", 15.0, 80.0, false, false, s.top_edge_deg);
    s.share_height = r.positive(tool, path, "share_height", s.share_height);
    s.height = r.positive(tool, path, "height", std::max(s.height, depth + 0.1));
    s.thickness = r.positive(tool, path, "thickness", s.thickness);
    s.landside_length = r.positive(tool, path, "landside_length", s.landside_length);
    s.landside_height = r.positive(tool, path, "landside_height", s.landside_height);
    s.rows = int(r.in_range(tool, path, "rows", 2, 200, false, false, s.rows));
    s.columns = int(r.in_range(tool, path, "columns", 1, 200, false, false, s.columns));
    if (s.share_height >= s.height) r.error(path + "/share_height", "must be below the body height " + std::to_string(s.height));
    out.parameters = {{"width", s.width},
                      {"share_lift_deg", s.share_lift_deg},
                      {"share_edge_deg", s.share_edge_deg},
                      {"top_lift_deg", s.top_lift_deg},
                      {"top_edge_deg", s.top_edge_deg},
                      {"share_height", s.share_height},
                      {"height", s.height},
                      {"thickness", s.thickness},
                      {"landside_length", s.landside_length},
                      {"landside_height", s.landside_height}};
    out.throw_right = s.width;  // the turned slice is laid about one working width to the right
    out.cut_right = -s.width;   // the share cuts from the landside (y = 0) to its wing tip
    // Measured on the coarse seed 001 body (draft_force.hpp, docs/scenes.md): Rx reaches 95 % of its
    // plateau 4.2-5.9 depths past the body's length at 0.27 m depth, 4.2-7.4 at 0.18 m.
    out.transient_depths = 6.0;
    out.cap_depths = 9.0;
    if (r.ok()) out.mesh = plow_body_mesh(s);
  } else if (out.type == "stl") {
    r.known_keys(tool, path, {"type", "material", "file", "placement"});
    out.mesh = placed_stl(r, tool, path, scene_dir, out.parameters);
  } else {
    r.error(path + "/type", "unknown tool type '" + out.type + "'; known: tine, wide_blade, strip_till_shank, plow_body, stl");
  }
  return out;
}

}  // namespace demcal
