// Loading meshes (errors that name the file, polygons triangulated, degenerate triangles
// kept), validation, normalisation to the scenario's frame, and the benchmark meshes'
// triangle counts against ../shared/models/SOURCES.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "ccd/mesh.h"
#include "test_support.h"

using namespace ccd_test;
namespace fs = std::filesystem;

namespace {

// A fresh directory per test, removed afterwards.
class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "ccd-test-mesh-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

// Expects load_mesh to throw InputError whose message names the file.
void expect_input_error(const std::string& path, const std::string& also = "") {
  try {
    ccd::load_mesh(path);
    ADD_FAILURE() << path << ": loaded, expected an InputError";
  } catch (const ccd::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << "message does not name the file: " << message;
    if (!also.empty()) {
      EXPECT_NE(message.find(also), std::string::npos) << "message lacks '" << also << "': " << message;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": threw something other than InputError: " << e.what();
  }
}

double triangle_area(const Mesh& m, std::size_t t) {
  const auto& f = m.triangles[t];
  return 0.5 * (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
}

void bounding_box(const Mesh& m, Vec3* lo, Vec3* hi) {
  *lo = Vec3::Constant(INFINITY);
  *hi = -*lo;
  for (const auto& t : m.triangles)
    for (auto v : t) {
      *lo = lo->cwiseMin(m.vertices[v]);
      *hi = hi->cwiseMax(m.vertices[v]);
    }
}

}  // namespace

// ---------------------------------------------------------------- errors

TEST_F(MeshFiles, MissingFileIsAnInputError) {
  expect_input_error((dir_ / "no-such-file.obj").string(), "cannot open");
}

TEST_F(MeshFiles, EmptyFileIsAnInputError) { expect_input_error(write("empty.obj", "")); }

TEST_F(MeshFiles, FileWithoutTrianglesIsAnInputError) {
  expect_input_error(write("vertices-only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  expect_input_error(write("lines-only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"));
}

TEST_F(MeshFiles, GarbageFileIsAnInputError) {
  expect_input_error(write("garbage.ply", "this is not a mesh\n\x01\x02\x03"));
}

TEST_F(MeshFiles, NanCoordinateIsAnInputError) {
  expect_input_error(write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN");
}

TEST_F(MeshFiles, InfiniteCoordinateIsAnInputError) {
  expect_input_error(write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"), "infinite");
}

// ---------------------------------------------------------------- what is kept

TEST_F(MeshFiles, PolygonsAreTriangulated) {
  // A triangle, a unit square and a regular pentagon, in separate planes.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";        // 1-3
  text += "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";           // 4-7
  double pentagon_area = 0.0;
  {
    Vec3 p[5];
    for (int k = 0; k < 5; ++k) {
      p[k] = Vec3(std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 2.0);
      text += "v " + std::to_string(p[k].x()) + " " + std::to_string(p[k].y()) + " 2\n";  // 8-12
    }
    for (int k = 1; k + 1 < 5; ++k) pentagon_area += 0.5 * (p[k] - p[0]).cross(p[k + 1] - p[0]).norm();
  }
  text += "f 1 2 3\nf 4 5 6 7\nf 8 9 10 11 12\n";
  const Mesh m = ccd::load_mesh(write("polygons.obj", text));
  ASSERT_EQ(m.triangle_count(), 1u + 2u + 3u);
  EXPECT_EQ(m.degenerate_triangle_count(), 0u);
  // The triangles tile the polygons: their areas add up per plane.
  double area[3] = {0, 0, 0};
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const double z = m.vertices[m.triangles[t][0]].z();
    for (auto v : m.triangles[t]) EXPECT_EQ(m.vertices[v].z(), z) << "a triangle mixes polygons";
    area[static_cast<int>(std::lround(z))] += triangle_area(m, t);
  }
  EXPECT_NEAR(area[0], 0.5, 1e-6);
  EXPECT_NEAR(area[1], 1.0, 1e-6);
  EXPECT_NEAR(area[2], pentagon_area, 1e-5);
}

TEST_F(MeshFiles, DegenerateTrianglesAreKeptAndCounted) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 1 0 0\nv 0 0 5\n"
      "f 1 2 3\n"   // proper
      "f 1 3 6\n"   // proper
      "f 1 2 4\n"   // collinear (0,0,0) (1,0,0) (2,0,0)
      "f 2 5 3\n"   // two vertices at the same position (1,0,0)
      "f 1 1 3\n";  // a repeated index
  const Mesh m = ccd::load_mesh(write("degenerate.obj", text));
  EXPECT_EQ(m.triangle_count(), 5u) << "degenerate triangles must be kept, as given";
  EXPECT_EQ(m.degenerate_triangle_count(), 3u);
  EXPECT_EQ(m.name, "degenerate.obj");
  EXPECT_GT(m.memory_bytes(), 0u);
}

TEST_F(MeshFiles, TextCoordinatesAreReadInDoublePrecision) {
  // 0.1000000001 and 1e-3 + 1e-12 are no floats: single precision would move them by 1e-9
  // and more (issue: a contact at 0.9998 thresholds that is 1.0008 on the decimal model).
  const Vec3 expected[3] = {Vec3(0.1000000001, -2.5, 1e-3 + 1e-12), Vec3(12345.678, 0, 7), Vec3(-3, 4.25, -0.001)};
  const std::string obj = "v 0.1000000001 -2.5 0.001000000001\nv 12345.678 0 7\nv -3 4.25 -0.001\nf 1 2 3\n";
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment extra properties around x y z\nelement vertex 3\nproperty float confidence\n"
      "property float x\nproperty float y\nproperty float z\nproperty float intensity\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "7 0.1000000001 -2.5 0.001000000001 1\n7 12345.678 0 7 1\n7 -3 4.25 -0.001 1\n3 0 1 2\n";
  for (const std::string& path : {write("coords.obj", obj), write("coords.ply", ply)}) {
    const Mesh m = ccd::load_mesh(path);
    ASSERT_EQ(m.triangle_count(), 1u) << path;
    for (int k = 0; k < 3; ++k) {
      const Vec3& x = m.vertices[m.triangles[0][k]];
      EXPECT_LE((x - expected[k]).norm(), 1e-15 * (1.0 + expected[k].norm())) << path << " vertex " << k;
    }
  }
}

TEST_F(MeshFiles, ObjIndicesInEveryForm) {
  // v/vt/vn corners, negative (relative) indices, and a quad as a fan of two triangles.
  const Mesh m = ccd::load_mesh(write("forms.obj",
                                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                      "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\nf 1 2 3 4\n"));
  ASSERT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.triangles[1], (std::array<std::int32_t, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<std::int32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[3], (std::array<std::int32_t, 3>{0, 2, 3}));
}

TEST_F(MeshFiles, MalformedTextFilesNameTheLine) {
  expect_input_error(write("bad-number.obj", "v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n"), "line 2");
  expect_input_error(write("bad-index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "out of range");
  expect_input_error(write("short.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n"),
                     "ends inside");
}

TEST_F(MeshFiles, OtherFormatsLoad) {
  const std::string stl =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(ccd::load_mesh(write("square.stl", stl)).triangle_count(), 2u);
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  EXPECT_EQ(ccd::load_mesh(write("quad.ply", ply)).triangle_count(), 2u);
}

// ---------------------------------------------------------------- validate and normalise

TEST(ValidateMesh, RejectsWhatTheMethodsCannotUse) {
  Mesh ok;
  ok.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  ok.triangles = {{0, 1, 2}};
  EXPECT_NO_THROW(ccd::validate_mesh(ok));
  EXPECT_THROW(ccd::validate_mesh(Mesh()), ccd::InputError);
  Mesh out_of_range = ok;
  out_of_range.triangles.push_back({0, 1, 3});
  EXPECT_THROW(ccd::validate_mesh(out_of_range), ccd::InputError);
  Mesh negative = ok;
  negative.triangles.push_back({0, -1, 2});
  EXPECT_THROW(ccd::validate_mesh(negative), ccd::InputError);
  Mesh nan = ok;
  nan.vertices[1].y() = std::nan("");
  EXPECT_THROW(ccd::validate_mesh(nan), ccd::InputError);
  Mesh inf = ok;
  inf.vertices[2].z() = INFINITY;
  EXPECT_THROW(ccd::validate_mesh(inf), ccd::InputError);
}

TEST(NormalizeMesh, CentresTheBoxAndScalesItsDiagonal) {
  std::mt19937 rng(5);
  for (int i = 0; i < 20; ++i) {
    Mesh m = random_triangle_soup(100, uniform(rng, 0.01, 1000.0), uniform(rng, 0.01, 100.0), 100 + i);
    for (Vec3& v : m.vertices) v += random_vector(rng, 1e4);
    const Mesh before = m;
    const double diagonal = i % 2 ? 100.0 : uniform(rng, 0.5, 500.0);
    if (i % 2) ccd::normalize_mesh(m);
    else ccd::normalize_mesh(m, diagonal);
    Vec3 lo, hi;
    bounding_box(m, &lo, &hi);
    EXPECT_LE((0.5 * (lo + hi)).norm(), 1e-9 * diagonal);
    EXPECT_NEAR((hi - lo).norm(), diagonal, 1e-9 * diagonal);
    // Uniform scaling: all distances scale alike.
    const double scale = (m.vertices[1] - m.vertices[0]).norm() / (before.vertices[1] - before.vertices[0]).norm();
    for (std::size_t k = 2; k < m.vertices.size(); k += 17)
      EXPECT_NEAR((m.vertices[k] - m.vertices[0]).norm(), scale * (before.vertices[k] - before.vertices[0]).norm(),
                  1e-9 * diagonal);
    EXPECT_EQ(m.triangles, before.triangles);
  }
}

TEST(NormalizeMesh, RejectsAModelWithoutExtent) {
  Mesh m;
  m.name = "point.obj";
  m.vertices = {Vec3(1, 2, 3)};
  m.triangles = {{0, 0, 0}};
  EXPECT_THROW(ccd::normalize_mesh(m), ccd::InputError);
}

// ---------------------------------------------------------------- benchmark meshes

struct ModelFile {
  const char* name;
  std::size_t triangles;  // ../shared/models/SOURCES.md
};

class BenchmarkMesh : public ::testing::TestWithParam<ModelFile> {};

TEST_P(BenchmarkMesh, LoadsWithTheDocumentedTriangleCount) {
  const fs::path dir(CCD_MODELS_DIR);
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no models folder at " << dir;
  const fs::path path = dir / GetParam().name;
  if (!fs::exists(path)) GTEST_SKIP() << "missing " << path;
  Mesh m = ccd::load_mesh(path.string());
  EXPECT_EQ(m.triangle_count(), GetParam().triangles);
  EXPECT_EQ(m.name, GetParam().name);
  EXPECT_NO_THROW(ccd::validate_mesh(m));
  if (std::string(GetParam().name) == "car.stl") {
    EXPECT_GE(m.degenerate_triangle_count(), 3u) << "SOURCES.md: 3 faces become degenerate after merging";
  }
  ccd::normalize_mesh(m);
  Vec3 lo, hi;
  bounding_box(m, &lo, &hi);
  EXPECT_LE((0.5 * (lo + hi)).norm(), 1e-9);
  EXPECT_NEAR((hi - lo).norm(), 100.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Models, BenchmarkMesh,
                         ::testing::Values(ModelFile{"bunny.ply", 69451}, ModelFile{"armadillo.obj", 50000},
                                           ModelFile{"dragon.ply", 47794}, ModelFile{"car.stl", 39849},
                                           ModelFile{"torusknot.obj", 35000}, ModelFile{"golf.obj", 9680},
                                           ModelFile{"teapot.obj", 30800}, ModelFile{"bunny-closed.obj", 69674}),
                         [](const ::testing::TestParamInfo<ModelFile>& info) {
                           std::string s = info.param.name;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });
