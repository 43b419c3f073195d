#include "kernel/io/vtk_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "kernel/common/input_error.hpp"

namespace demcal {

namespace fs = std::filesystem;

VtkSeries::VtkSeries(std::string directory) : dir_(std::move(directory)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_ + ": cannot create the VTK output directory: " + ec.message());
}

namespace {

std::string frame_name(const char* stem, int frame) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06d.vtp", stem, frame);
  return buf;
}

void write_vector_array(std::ofstream& out, const char* name, const Eigen::Matrix3Xd& m) {
  out << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int i = 0; i < m.cols(); ++i) out << m(0, i) << ' ' << m(1, i) << ' ' << m(2, i) << '\n';
  out << "</DataArray>\n";
}

void write_particles(const std::string& path, const System& s) {
  const ParticleStore& P = s.particles;
  std::ofstream out(path);
  out.precision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << P.size() << "\" NumberOfVerts=\"" << P.size()
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n";
  write_vector_array(out, "Points", P.position);
  out << "</Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  out << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (int i = 0; i < P.size(); ++i) out << P.radius[i] << '\n';
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n";
  for (int i = 0; i < P.size(); ++i) out << P.id[i] << '\n';
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"material\" format=\"ascii\">\n";
  for (int i = 0; i < P.size(); ++i) out << P.material[i] << '\n';
  out << "</DataArray>\n";
  write_vector_array(out, "velocity", P.velocity);
  write_vector_array(out, "angular_velocity", P.angular_velocity);
  write_vector_array(out, "force", P.force);
  out << "</PointData>\n<Verts>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (int i = 0; i < P.size(); ++i) out << i << '\n';
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int i = 0; i < P.size(); ++i) out << i + 1 << '\n';
  out << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

// Triangles of every wall in world coordinates: meshes as they are, planes as a square patch the size
// of the particle cloud, cylinders as 48 facets.
void wall_triangles(const System& s, std::vector<Vec3>& points, std::vector<int>& tri, std::vector<int>& wall_of) {
  const ParticleStore& P = s.particles;
  Vec3 lo = Vec3::Constant(-0.05), hi = Vec3::Constant(0.05);
  if (P.size() > 0) {
    lo = P.position.rowwise().minCoeff();
    hi = P.position.rowwise().maxCoeff();
  }
  const double half = 0.5 * (hi - lo).norm() + 0.05;
  const Vec3 mid = 0.5 * (lo + hi);
  for (int w = 0; w < static_cast<int>(s.walls.size()); ++w) {
    const Wall& wall = s.walls[w].wall;
    const WallPose& pose = s.walls[w].pose;
    auto world = [&](const Vec3& b) -> Vec3 { return pose.centre + pose.rotation * (b - wall.motion.pivot); };
    auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      const int k = static_cast<int>(points.size());
      points.push_back(world(a));
      points.push_back(world(b));
      points.push_back(world(c));
      tri.insert(tri.end(), {k, k + 1, k + 2});
      wall_of.push_back(w);
    };
    if (wall.kind == WallKind::Mesh) {
      for (const auto& t : wall.mesh->triangles) add(wall.mesh->vertices[t[0]], wall.mesh->vertices[t[1]], wall.mesh->vertices[t[2]]);
    } else if (wall.kind == WallKind::Plane) {
      const Vec3 u = wall.normal.unitOrthogonal(), v = wall.normal.cross(u);
      const Vec3 c = mid - (mid - wall.point).dot(wall.normal) * wall.normal;
      const Vec3 a = c + half * (u + v), b = c + half * (-u + v), d = c + half * (-u - v), e = c + half * (u - v);
      add(a, b, d);
      add(a, d, e);
    } else {
      const Vec3 u = wall.axis_dir.unitOrthogonal(), v = wall.axis_dir.cross(u);
      const int segments = 48;
      for (int k = 0; k < segments; ++k) {
        const double a0 = 2 * std::numbers::pi * k / segments, a1 = 2 * std::numbers::pi * (k + 1) / segments;
        const Vec3 r0 = wall.cyl_radius * (std::cos(a0) * u + std::sin(a0) * v);
        const Vec3 r1 = wall.cyl_radius * (std::cos(a1) * u + std::sin(a1) * v);
        const Vec3 top = wall.length * wall.axis_dir;
        add(wall.point + r0, wall.point + r1, wall.point + r1 + top);
        add(wall.point + r0, wall.point + r1 + top, wall.point + r0 + top);
      }
    }
  }
}

void write_walls(const std::string& path, const System& s) {
  std::vector<Vec3> points;
  std::vector<int> tri, wall_of;
  wall_triangles(s, points, tri, wall_of);
  std::ofstream out(path);
  out.precision(9);
  const int n_tri = static_cast<int>(wall_of.size());
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      << "NumberOfStrips=\"0\" NumberOfPolys=\"" << n_tri << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "</DataArray>\n</Points>\n<CellData Scalars=\"wall\">\n<DataArray type=\"Int32\" Name=\"wall\" format=\"ascii\">\n";
  for (int w : wall_of) out << w << '\n';
  out << "</DataArray>\n</CellData>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (size_t k = 0; k < tri.size(); ++k) out << tri[k] << ((k % 3 == 2) ? '\n' : ' ');
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int k = 0; k < n_tri; ++k) out << 3 * (k + 1) << '\n';
  out << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void write_collection(const std::string& path, const char* stem, const std::vector<double>& times) {
  std::ofstream out(path);
  out.precision(12);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (size_t k = 0; k < times.size(); ++k)
    out << "<DataSet timestep=\"" << times[k] << "\" group=\"\" part=\"0\" file=\"" << frame_name(stem, int(k)) << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
}

}  // namespace

void VtkSeries::write_frame(const System& s) {
  const int frame = frames();
  write_particles((fs::path(dir_) / frame_name("particles", frame)).string(), s);
  has_walls_ = !s.walls.empty();
  if (has_walls_) write_walls((fs::path(dir_) / frame_name("walls", frame)).string(), s);
  times_.push_back(s.time);
  write_collections();
}

void VtkSeries::write_collections() const {
  write_collection((fs::path(dir_) / "particles.pvd").string(), "particles", times_);
  if (has_walls_) write_collection((fs::path(dir_) / "walls.pvd").string(), "walls", times_);
}

}  // namespace demcal
