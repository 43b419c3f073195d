// STL input and output: binary and ASCII cubes, binary files whose header says "solid", and the
// messages a user sees for missing, truncated and malformed files.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/kernel/geometry/geometry_test_shapes.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/geometry/stl_reader.hpp"

namespace demcal::geometry {
namespace {

namespace fs = std::filesystem;

// Unit cube [0,1]^3 as 12 outward-wound triangles.
std::vector<std::array<Vec3, 3>> cube_soup() { return test_shapes::cube_soup(1, Vec3::Zero(), 1.0); }

void expect_unit_cube(const TriangleMesh& m, double size = 1.0) {
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.edges.size(), 18u);
  ASSERT_EQ(m.triangles.size(), 12u);
  const Vec3 middle = Vec3::Constant(0.5 * size);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 centroid = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
    EXPECT_NEAR(m.face_normals[t].dot(centroid - middle), 0.5 * size, 1e-6 * size)
        << "outward normal of triangle " << t;
  }
  EXPECT_LE((m.bbox_max - m.bbox_min - Vec3::Constant(size)).norm(), 1e-7 * size);
}

std::string ascii_cube() {
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& tri : cube_soup()) {
    const Vec3 n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized();
    s << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (const Vec3& p : tri) s << "      vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

class StlFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device rd;
    dir_ =
        fs::temp_directory_path() / ("demcal_stl_" + std::string(info->name()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }

  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  // The InputError message read_stl throws, or "" if it does not throw.
  static std::string error_of(const std::string& p) {
    try {
      read_stl(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(StlFiles, BinaryRoundTrip) {
  const TriangleMesh cube = TriangleMesh::from_triangles(cube_soup());
  const std::string p = path("cube.stl");
  write_stl_binary(p, cube);
  EXPECT_EQ(fs::file_size(p), 84u + 50u * 12u);
  EXPECT_NE(read(p).substr(0, 5), "solid");
  const TriangleMesh back = read_stl(p);
  expect_unit_cube(back);
  EXPECT_EQ(back.triangles, cube.triangles);
}

TEST_F(StlFiles, AsciiCubeWithScale) {
  const std::string p = write("cube_ascii.stl", ascii_cube());
  expect_unit_cube(read_stl(p));
  expect_unit_cube(read_stl(p, 0.001), 0.001);  // a file in millimetres
}

TEST_F(StlFiles, AsciiToleratesCaseSignsCrlfAndSeveralSolids) {
  const auto soup = cube_soup();
  std::ostringstream s;
  s << "\xEF\xBB\xBF  SOLID first\r\n\r\n";
  for (std::size_t t = 0; t < soup.size(); ++t) {
    if (t == 6) s << "ENDSOLID first\r\nsolid second\r\n";
    s << "Facet Normal 0 0 0\r\n OUTER LOOP\r\n";
    for (const Vec3& p : soup[t])
      s << "\tvertex " << std::showpos << p.x() << "e+00 " << p.y() << ' ' << p.z() << std::noshowpos
        << "\r\n";
    s << "ENDLOOP\r\nENDFACET\r\n";
  }
  s << "endsolid second\r\n";
  expect_unit_cube(read_stl(write("mixed.stl", s.str())));
}

TEST_F(StlFiles, BinaryWhoseHeaderSaysSolidIsReadAsBinary) {
  const std::string p = path("solid_header.stl");
  write_stl_binary(p, TriangleMesh::from_triangles(cube_soup()));
  std::string bytes = read(p);
  bytes.replace(0, 11, "solid cube ");
  write("solid_header.stl", bytes);
  expect_unit_cube(read_stl(p));
}

TEST_F(StlFiles, MissingFileMessage) {
  const std::string p = path("tool.stl");
  EXPECT_EQ(error_of(p), p + ": cannot open file: No such file or directory");
}

TEST_F(StlFiles, TruncatedBinaryMessage) {
  const std::string p = path("tool.stl");
  write_stl_binary(p, TriangleMesh::from_triangles(cube_soup()));
  std::string bytes = read(p).substr(0, 84 + 50 * 3 + 17);
  write("tool.stl", bytes);
  EXPECT_EQ(error_of(p), p + ": truncated binary STL: header says 12 triangles, file holds 3");
  // Also when the header starts with "solid": binary data is not text.
  bytes.replace(0, 5, "solid");
  write("tool.stl", bytes);
  EXPECT_EQ(error_of(p), p + ": truncated binary STL: header says 12 triangles, file holds 3");
  write("tool.stl", bytes.substr(0, 40));
  EXPECT_NE(error_of(p).find(p + ": truncated binary STL"), std::string::npos);
}

TEST_F(StlFiles, MalformedAsciiMessages) {
  const std::string bad_vertex =
      "solid t\n"
      "facet normal 0 0 1\n"
      "  outer loop\n"
      "    vertex 0 0 0\n"
      "    vertex 1 0 0\n"
      "\n"
      "    vertex 0 1\n"
      "  endloop\n"
      "endfacet\n"
      "endsolid t\n";
  std::string p = write("tool.stl", bad_vertex);
  EXPECT_EQ(error_of(p), p + ": line 7: expected 'vertex x y z'");

  p = write("empty_solid.stl", "solid nothing\nendsolid nothing\n");
  EXPECT_EQ(error_of(p), p + ": no triangles");

  std::string text = ascii_cube();
  p = write("no_end.stl", text.substr(0, text.rfind("endsolid")));
  EXPECT_EQ(error_of(p), p + ": unexpected end of file: expected 'endsolid'");

  text.replace(text.find("vertex 0 0 0"), 12, "vertex 0 nan 0");
  p = write("nan.stl", text);
  EXPECT_EQ(error_of(p), p + ": line 4: vertex coordinate is not finite");

  p = write("degenerate.stl",
            "solid d\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 1 1\n"
            "vertex 2 2 2\nendloop\nendfacet\nendsolid d\n");
  EXPECT_EQ(error_of(p), p + ": no triangles: all 1 are degenerate (zero area)");
}

TEST_F(StlFiles, GarbageIsRejectedWithThePath) {
  for (const std::string& garbage : {std::string("hello, I am not a mesh\n"), std::string(300, 'x'),
                                     std::string("solid but then\nnonsense here\n"), std::string()}) {
    const std::string p = write("garbage.stl", garbage);
    const std::string message = error_of(p);
    EXPECT_EQ(message.rfind(p + ": ", 0), 0u) << "message: '" << message << "'";
  }
}

TEST_F(StlFiles, RejectsBadScaleAndReportsWriteFailures) {
  const std::string p = write("cube_ascii.stl", ascii_cube());
  EXPECT_THROW(read_stl(p, 0.0), InputError);
  EXPECT_THROW(read_stl(p, -1.0), InputError);
  const TriangleMesh cube = TriangleMesh::from_triangles(cube_soup());
  EXPECT_THROW(write_stl_binary(path("no_such_dir/out.stl"), cube), std::runtime_error);
}

}  // namespace
}  // namespace demcal::geometry
