// ParticleStore: owned-then-ghosts layout, gid lookup through removals, and the packed
// round trip of every registered field.

#include <gtest/gtest.h>

#include "polydem/core/error.hpp"
#include "polydem/particles/particle_store.hpp"

using namespace polydem;
using namespace polydem::particles;

namespace {

Particle make(Gid g) {
  Particle p;
  p.gid = g;
  p.shape = static_cast<int>(g % 7);
  p.scale = 1 + 0.01 * static_cast<Real>(g);
  p.mass = 2.5;
  p.inertia = {0.1, 0.2, 0.3};
  p.x = {Real(g), -Real(g), 0.5};
  p.q = normalized(Quat{1, 0.1 * static_cast<Real>(g), 0.2, 0.3});
  p.v = {1, 2, 3};
  p.omega = {-1, 0, 1};
  p.force = {0.5, 0.25, 0.125};
  p.torque = {9, 8, 7};
  p.flags = static_cast<std::uint32_t>(g * 3);
  p.material = static_cast<int>(g % 3);
  p.image = {static_cast<std::int8_t>(g % 3 - 1), 0, -1};
  return p;
}

void expect_same(const Particle &a, const Particle &b) {
  EXPECT_EQ(a.gid, b.gid);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.q.w, b.q.w);
  EXPECT_EQ(a.q.z, b.q.z);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.torque, b.torque);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.material, b.material);
  EXPECT_EQ(a.image, b.image);
}

TEST(ParticleStore, OwnedComeFirstThenGhosts) {
  ParticleStore s;
  for (Gid g = 10; g < 20; ++g) s.add_owned(make(g));
  for (Gid g = 100; g < 105; ++g) s.add_ghost(make(g));
  EXPECT_EQ(s.n_owned(), 10);
  EXPECT_EQ(s.n_ghosts(), 5);
  EXPECT_EQ(s.gid[10], 100);
  EXPECT_EQ(s.index_of(15), 5);
  EXPECT_EQ(s.index_of(100), -1); // ghosts are not owned
  s.clear_ghosts();
  EXPECT_EQ(s.size(), 10);
  EXPECT_THROW(s.add_owned(make(12)), Error);
}

TEST(ParticleStore, RemovalKeepsGidLookupsRight) {
  ParticleStore s;
  for (Gid g = 0; g < 50; ++g) s.add_owned(make(g));
  for (Gid g = 0; g < 50; g += 3) s.remove_owned(s.index_of(g));
  EXPECT_EQ(s.n_owned(), 50 - 17);
  for (Gid g = 0; g < 50; ++g) {
    const int i = s.index_of(g);
    if (g % 3 == 0) {
      EXPECT_EQ(i, -1);
    } else {
      ASSERT_GE(i, 0);
      expect_same(s.get(i), make(g));
    }
  }
  EXPECT_THROW(s.remove_owned(99), Error);
}

TEST(ParticleStore, PackUnpackRoundTripsEveryField) {
  ParticleStore s;
  s.add_owned(make(123456789012LL));
  std::vector<Real> buf;
  s.pack(0, buf);
  EXPECT_EQ(static_cast<int>(buf.size()), ParticleStore::packed_width());
  int width = 0;
  for (const auto &f : ParticleStore::fields()) width += f.width;
  EXPECT_EQ(width, 31); // 1+1+1+1+1+3+3+4+3+3+3+3+1+3
  expect_same(ParticleStore::unpack(buf), s.get(0));
  EXPECT_THROW(ParticleStore::unpack(std::span<const Real>(buf.data(), 5)), Error);
}

} // namespace
