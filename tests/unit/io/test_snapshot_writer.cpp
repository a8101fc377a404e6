// SnapshotWriter: the cores' surfaces come out transformed to the world frame (checked against
// hand-computed positions) and fan-triangulated (exact connectivity, outward normals, areas),
// with per-triangle fields of their body; the centres, the wall quads in their planes and the
// attributes round-trip; the XDMF index lists every snapshot with its time, also across a
// restart; failures name the path. SnapshotWriterFixture also leaves a run for the ctest
// io.check_xdmf (tools/post/check_xdmf.py) in $POLYDEM_SNAPSHOT_FIXTURE_DIR when that is set.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "h5_read.hpp"
#include "polydem/core/error.hpp"
#include "polydem/io/snapshot_writer.hpp"
#include "scratch_dir_test.hpp"

using namespace polydem;
using namespace polydem::io;
using polydem::test::H5Read;
namespace fs = std::filesystem;

namespace {

class SnapshotWriterTest : public polydem::test::ScratchDirTest {};

/// Cube of edge 1 centred at 0: vertex i = x + 2y + 4z (bit set: +0.5); faces wound outward.
SnapshotShape cube() {
  SnapshotShape s;
  for (int i = 0; i < 8; ++i) s.vertices.push_back({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5});
  s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  s.radius = 0.05;
  return s;
}

/// Regular tetrahedron of edge 2*sqrt(2) centred at 0, faces wound outward.
SnapshotShape tetrahedron() {
  SnapshotShape s;
  s.vertices = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  s.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  s.radius = 0.02;
  return s;
}

SnapshotShape segment() {
  SnapshotShape s;
  s.vertices = {{0, 0, -0.4}, {0, 0, 0.4}};
  s.radius = 0.1;
  return s;
}

std::vector<SnapshotShape> shapes() { return {cube(), tetrahedron(), segment()}; }

std::vector<SnapshotBody> bodies(Real shift = 0) {
  SnapshotBody c;
  c.gid = 3;
  c.shape = 0;
  c.scale = 2;
  c.x = {1 + shift, 2, 3};
  c.q = quat_from_axis_angle({0, 0, 1}, std::acos(Real(-1)) / 2); // (x, y, z) -> (-y, x, z)
  c.v = {0.1, 0.2, 0.3};
  c.omega = {0, 0, 1};
  c.contacts = 4;
  SnapshotBody t;
  t.gid = 7;
  t.shape = 1;
  t.scale = 0.5;
  t.x = {-1, 0, 2};
  t.q = quat_from_axis_angle(normalized(Vec3{1, 1, 1}), 2 * std::acos(Real(-1)) / 3); // (x, y, z) -> (z, x, y)
  t.v = {-1, 0, 0};
  t.omega = {0.5, 0, 0};
  t.contacts = 2;
  SnapshotBody s;
  s.gid = 11;
  s.shape = 2;
  s.scale = 1.5;
  s.x = {0, 0, 5};
  s.v = {0, 0, -2};
  return {c, t, s};
}

Box box() {
  Box b;
  b.lo = {-2, -2, 0};
  b.hi = {2, 2, 6};
  return b;
}

std::vector<SnapshotWall> walls() {
  return {{"floor", {0, 0, 0.5}, {0, 0, 1}}, {"ceiling", {0, 0, 6}, {0, 0, -1}}, {"slope", {0, 0, 1}, {1, 0, 1}}};
}

Vec3 row3(const H5Read::Array<double> &a, std::size_t i) {
  return {a.data[3 * i], a.data[3 * i + 1], a.data[3 * i + 2]};
}

void expect_near(const Vec3 &a, const Vec3 &b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

std::string read_text(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST_F(SnapshotWriterTest, SurfacesAreTheTransformedCoresFanTriangulated) {
  SnapshotWriter w(dir_.string());
  w.write(0.25, 100, shapes(), bodies(), walls(), box());
  ASSERT_EQ(w.count(), 1);
  EXPECT_FALSE(fs::exists(w.snapshot_path(0) + ".tmp"));
  H5Read f(w.snapshot_path(0));
  EXPECT_EQ(f.str_attr("/", "format"), "polydem-snapshot-1");
  EXPECT_EQ(f.f64_attr("/", "time"), 0.25);
  EXPECT_EQ(f.i64_attr("/", "step"), 100);

  // Points: hand-computed world positions (cube: 90 deg about z, scale 2; tetrahedron: 120 deg
  // about (1,1,1), scale 1/2; segment: identity, scale 1.5).
  const auto pts = f.f64("/particles/points");
  ASSERT_EQ(pts.dims, (std::vector<hsize_t>{8 + 4 + 2, 3}));
  for (int i = 0; i < 8; ++i) {
    const Real sx = i & 1 ? 1 : -1, sy = i & 2 ? 1 : -1, sz = i & 4 ? 1 : -1;
    expect_near(row3(pts, static_cast<std::size_t>(i)), {1 - sy, 2 + sx, 3 + sz});
  }
  const std::vector<Vec3> tv = tetrahedron().vertices;
  for (std::size_t i = 0; i < 4; ++i)
    expect_near(row3(pts, 8 + i), Vec3{-1, 0, 2} + 0.5 * Vec3{tv[i].z, tv[i].x, tv[i].y});
  expect_near(row3(pts, 12), {0, 0, 5 - 0.6});
  expect_near(row3(pts, 13), {0, 0, 5 + 0.6});

  // Triangles: sum of (face vertices - 2) = 6*2 + 4*1 + 0; fans (v0, vk, vk+1) of each face.
  const auto tri = f.i64("/particles/triangles");
  ASSERT_EQ(tri.dims, (std::vector<hsize_t>{16, 3}));
  const std::vector<std::int64_t> first{0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};
  EXPECT_EQ(std::vector<std::int64_t>(tri.data.begin(), tri.data.begin() + 12), first);
  const std::vector<std::int64_t> tetra{8, 9, 10, 8, 11, 9, 8, 10, 11, 9, 11, 10};
  EXPECT_EQ(std::vector<std::int64_t>(tri.data.begin() + 36, tri.data.end()), tetra);

  // Every triangle faces outward from its body's centre; the areas add up to the surfaces.
  const auto gid = f.i64("/particles/gid");
  const std::vector<Vec3> centre{{1, 2, 3}, {-1, 0, 2}};
  std::vector<Real> area(2, 0);
  for (std::size_t t = 0; t < 16; ++t) {
    const Vec3 a = row3(pts, static_cast<std::size_t>(tri.data[3 * t])),
               b = row3(pts, static_cast<std::size_t>(tri.data[3 * t + 1])),
               c = row3(pts, static_cast<std::size_t>(tri.data[3 * t + 2]));
    const Vec3 n = cross(b - a, c - a);
    const std::size_t body = t < 12 ? 0 : 1;
    EXPECT_GT(dot(n, (a + b + c) / 3 - centre[body]), 0) << "triangle " << t;
    area[body] += norm(n) / 2;
  }
  EXPECT_NEAR(area[0], 6 * 2 * 2, 1e-12);
  EXPECT_NEAR(area[1], 4 * std::sqrt(3.0) / 2, 1e-12);

  // Cell fields: each triangle carries its body's values.
  const auto shape = f.i32("/particles/shape_id"), contacts = f.i32("/particles/contacts");
  const auto vel = f.f64("/particles/velocity"), radius = f.f64("/particles/radius");
  ASSERT_EQ(gid.dims, std::vector<hsize_t>{16});
  ASSERT_EQ(vel.dims, (std::vector<hsize_t>{16, 3}));
  for (std::size_t t = 0; t < 16; ++t) {
    const bool c = t < 12;
    EXPECT_EQ(gid.data[t], c ? 3 : 7);
    EXPECT_EQ(shape.data[t], c ? 0 : 1);
    EXPECT_EQ(contacts.data[t], c ? 4 : 2);
    EXPECT_EQ(radius.data[t], c ? 2 * 0.05 : 0.5 * 0.02);
    expect_near(row3(vel, t), c ? Vec3{0.1, 0.2, 0.3} : Vec3{-1, 0, 0}, 0);
  }
}

TEST_F(SnapshotWriterTest, CentresHoldEveryBodyAndPointCoresToo) {
  SnapshotWriter w(dir_.string());
  w.write(1, 5, shapes(), bodies(), {}, box());
  H5Read f(w.snapshot_path(0));
  EXPECT_EQ(f.i64("/centres/gid").data, (std::vector<std::int64_t>{3, 7, 11}));
  EXPECT_EQ(f.i64("/centres/vertices").data, (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(f.i32("/centres/shape_id").data, (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_EQ(f.i32("/centres/contacts").data, (std::vector<std::int32_t>{4, 2, 0}));
  EXPECT_EQ(f.f64("/centres/radius").data, (std::vector<double>{0.1, 0.01, 1.5 * 0.1}));
  const auto x = f.f64("/centres/position"), v = f.f64("/centres/velocity"), om = f.f64("/centres/angular_velocity");
  ASSERT_EQ(x.dims, (std::vector<hsize_t>{3, 3}));
  const auto b = bodies();
  for (std::size_t i = 0; i < 3; ++i) {
    expect_near(row3(x, i), b[i].x, 0);
    expect_near(row3(v, i), b[i].v, 0);
    expect_near(row3(om, i), b[i].omega, 0);
  }
  EXPECT_EQ(f.f64("/centres/quaternion").dims, (std::vector<hsize_t>{3, 4}));
  EXPECT_EQ(f.f64("/walls/points").dims, (std::vector<hsize_t>{0, 3})); // no walls: empty, still there
  EXPECT_EQ(f.str_attr("/centres/radius", "units"), "m");
  EXPECT_EQ(f.str_attr("/centres/angular_velocity", "units"), "rad/s");
}

TEST_F(SnapshotWriterTest, WallQuadsLieInTheirPlanesClippedToTheBox) {
  SnapshotWriter w(dir_.string());
  w.write(0, 0, shapes(), bodies(), walls(), box());
  H5Read f(w.snapshot_path(0));
  const auto pts = f.f64("/walls/points");
  const auto tri = f.i64("/walls/triangles");
  ASSERT_EQ(pts.dims, (std::vector<hsize_t>{12, 3}));
  ASSERT_EQ(tri.dims, (std::vector<hsize_t>{6, 3}));
  EXPECT_EQ(f.i32("/walls/wall").data, (std::vector<std::int32_t>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(f.str_attr("/walls", "names"), "floor\nceiling\nslope\n");
  const auto ws = walls();
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3 n = normalized(ws[k].normal);
    for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(dot(row3(pts, 4 * k + c) - ws[k].point, n), 0, 1e-12);
    for (std::size_t t = 2 * k; t < 2 * k + 2; ++t) {
      const Vec3 a = row3(pts, static_cast<std::size_t>(tri.data[3 * t])),
                 b = row3(pts, static_cast<std::size_t>(tri.data[3 * t + 1])),
                 c = row3(pts, static_cast<std::size_t>(tri.data[3 * t + 2]));
      EXPECT_NEAR(dot(normalized(cross(b - a, c - a)), n), 1, 1e-12) << "wall " << k; // faces along its normal
    }
  }
  // Axis-aligned: the box's extent at the plane's height.
  expect_near(row3(pts, 0), {-2, -2, 0.5});
  expect_near(row3(pts, 2), {2, 2, 0.5});
  expect_near(row3(pts, 4), {-2, -2, 6});
  expect_near(row3(pts, 6), {2, 2, 6});
  // General: a square of side the box diagonal (2*sqrt(17)) centred at the box centre's projection.
  Vec3 mid{0, 0, 0};
  for (std::size_t c = 8; c < 12; ++c) mid += 0.25 * row3(pts, c);
  expect_near(mid, {-1, 0, 2});
  for (std::size_t c = 0; c < 4; ++c)
    EXPECT_NEAR(norm(row3(pts, 8 + (c + 1) % 4) - row3(pts, 8 + c)), 2 * std::sqrt(17.0), 1e-12);
}

TEST_F(SnapshotWriterTest, IndexListsEverySnapshotAlsoAfterARestart) {
  {
    SnapshotWriter w(dir_.string());
    w.write(0.25, 100, shapes(), bodies(), walls(), box());
    w.write(0.5, 200, shapes(), bodies(0.1), walls(), box());
    EXPECT_EQ(w.count(), 2);
    EXPECT_EQ(w.index_path(), file("snapshots.xmf"));
  }
  const std::string two = read_text(file("snapshots.xmf"));
  EXPECT_FALSE(fs::exists(file("snapshots.xmf.tmp")));
  EXPECT_NE(two.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_NE(two.find("CollectionType=\"Temporal\""), std::string::npos);
  const auto t0 = two.find("<Time Value=\"0.25\"/>"), t1 = two.find("<Time Value=\"0.5\"/>");
  const auto s0 = two.find("snapshots/snap_000000.h5:/particles/points"),
             s1 = two.find("snapshots/snap_000001.h5:/particles/points");
  ASSERT_NE(t0, std::string::npos);
  ASSERT_NE(t1, std::string::npos);
  ASSERT_NE(s0, std::string::npos);
  ASSERT_NE(s1, std::string::npos);
  EXPECT_LT(t0, s0);
  EXPECT_LT(s0, t1);
  EXPECT_LT(t1, s1);
  EXPECT_NE(two.find("Dimensions=\"14 3\" NumberType=\"Float\" Precision=\"8\""), std::string::npos);
  EXPECT_NE(two.find("snapshots/snap_000001.h5:/walls/wall"), std::string::npos);
  EXPECT_EQ(two.find("snap_000002"), std::string::npos);

  SnapshotWriter r(dir_.string(), 2); // re-reads times and extents of snapshots 0 and 1
  EXPECT_EQ(r.count(), 2);
  r.write(0.75, 300, shapes(), bodies(0.2), walls(), box());
  EXPECT_EQ(r.count(), 3);
  const std::string three = read_text(file("snapshots.xmf"));
  const std::string listed = two.substr(0, two.rfind("    </Grid>\n  </Domain>")); // snapshots 0 and 1
  EXPECT_EQ(three.substr(0, listed.size()), listed);                               // re-read exactly
  const auto t2 = three.find("<Time Value=\"0.75\"/>");
  ASSERT_NE(t2, std::string::npos);
  EXPECT_LT(three.find("<Time Value=\"0.5\"/>"), t2);
  EXPECT_NE(three.find("snapshots/snap_000002.h5:/centres/position"), std::string::npos);
  EXPECT_EQ(H5Read(r.snapshot_path(2)).i64_attr("/", "step"), 300);

  const std::string missing = error_of([&] { SnapshotWriter(dir_.string(), 5); });
  EXPECT_NE(missing.find(file("snapshots/snap_000003.h5")), std::string::npos) << missing;
}

TEST_F(SnapshotWriterTest, FailuresNameThePath) {
  { std::ofstream(file("plain")) << "not a directory\n"; }
  const std::string e = error_of([&] { SnapshotWriter(file("plain")); });
  EXPECT_NE(e.find(file("plain")), std::string::npos) << e;

  SnapshotWriter w(dir_.string());
  auto bad = shapes();
  bad[1].faces[2][1] = 4; // the tetrahedron has vertices 0..3
  const std::string face = error_of([&] { w.write(0, 0, bad, bodies(), walls(), box()); });
  EXPECT_NE(face.find(w.snapshot_path(0)), std::string::npos) << face;
  auto unsorted = bodies();
  std::swap(unsorted[0], unsorted[1]);
  EXPECT_NE(error_of([&] { w.write(0, 0, shapes(), unsorted, walls(), box()); }).find("sorted"), std::string::npos);
  EXPECT_EQ(w.count(), 0);
  EXPECT_FALSE(fs::exists(w.snapshot_path(0)));
  EXPECT_FALSE(fs::exists(w.index_path()));

  w.write(1, 10, shapes(), bodies(), walls(), box());
  const std::string time = error_of([&] { w.write(1, 11, shapes(), bodies(), walls(), box()); });
  EXPECT_NE(time.find(w.snapshot_path(1)), std::string::npos) << time;
  EXPECT_EQ(w.count(), 1);
}

// A small run for io.check_xdmf: three snapshots (the last without walls and with a point-core
// body only), and snapshots_bad.xmf, whose first geometry declares one point too many.
TEST(SnapshotWriterFixture, WritesARunForCheckXdmf) {
  const char *env = std::getenv("POLYDEM_SNAPSHOT_FIXTURE_DIR");
  const fs::path dir = env && *env
                           ? fs::path(env)
                           : fs::temp_directory_path() / ("polydem_snapshot_fixture_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SnapshotWriter w(dir.string());
  w.write(0.0, 0, shapes(), bodies(), walls(), box());
  w.write(0.01, 1000, shapes(), bodies(0.05), walls(), box());
  w.write(0.02, 2000, shapes(), {bodies()[2]}, {}, box());
  ASSERT_EQ(w.count(), 3);
  std::string text = read_text(w.index_path());
  const std::string good = "Dimensions=\"14 3\"";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, good.size(), "Dimensions=\"15 3\"");
  std::ofstream(dir / "snapshots_bad.xmf") << text;
  if (!(env && *env)) fs::remove_all(dir);
}
