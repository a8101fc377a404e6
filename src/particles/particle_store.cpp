#include "polydem/particles/particle_store.hpp"

#include <array>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::particles {

namespace {

constexpr std::array<ParticleStore::FieldInfo, 14> kFields{{{"gid", 1},
                                                            {"shape", 1},
                                                            {"material", 1},
                                                            {"scale", 1},
                                                            {"mass", 1},
                                                            {"inertia", 3},
                                                            {"position", 3},
                                                            {"quaternion", 4},
                                                            {"velocity", 3},
                                                            {"angular_velocity", 3},
                                                            {"force", 3},
                                                            {"torque", 3},
                                                            {"flags", 1},
                                                            {"image", 3}}};

void put(std::vector<Real> &out, const Vec3 &a) { out.insert(out.end(), {a.x, a.y, a.z}); }
Vec3 take3(std::span<const Real> in, size_t &k) {
  const Vec3 a{in[k], in[k + 1], in[k + 2]};
  k += 3;
  return a;
}

} // namespace

std::span<const ParticleStore::FieldInfo> ParticleStore::fields() { return kFields; }

int ParticleStore::packed_width() {
  int w = 0;
  for (const auto &f : kFields) w += f.width;
  return w;
}

template <class Store, class F> void ParticleStore::each_field(Store &s, F &&f) {
  f(s.gid, &Particle::gid);
  f(s.shape, &Particle::shape);
  f(s.material, &Particle::material);
  f(s.scale, &Particle::scale);
  f(s.mass, &Particle::mass);
  f(s.inertia, &Particle::inertia);
  f(s.x, &Particle::x);
  f(s.q, &Particle::q);
  f(s.v, &Particle::v);
  f(s.omega, &Particle::omega);
  f(s.force, &Particle::force);
  f(s.torque, &Particle::torque);
  f(s.flags, &Particle::flags);
  f(s.image, &Particle::image);
}

void ParticleStore::push(const Particle &p) {
  each_field(*this, [&](auto &field, auto member) { field.push_back(p.*member); });
}

void ParticleStore::set(int i, const Particle &p) {
  each_field(*this, [&](auto &field, auto member) { field[i] = p.*member; });
}

void ParticleStore::pop() {
  each_field(*this, [](auto &field, auto) { field.pop_back(); });
}

void ParticleStore::add_owned(const Particle &p) {
  POLYDEM_VERIFY(!index_of_.count(p.gid), fmt::format("particle gid {} added twice", p.gid));
  clear_ghosts();
  push(p);
  index_of_[p.gid] = n_owned_++;
}

void ParticleStore::add_ghost(const Particle &p) { push(p); }

void ParticleStore::clear_ghosts() {
  while (size() > n_owned_) pop();
}

void ParticleStore::remove_owned(int index) {
  POLYDEM_VERIFY(index >= 0 && index < n_owned_, fmt::format("remove_owned: no owned particle at index {}", index));
  clear_ghosts();
  index_of_.erase(gid[index]);
  const int last = n_owned_ - 1;
  if (index != last) {
    set(index, get(last));
    index_of_[gid[index]] = index;
  }
  pop();
  --n_owned_;
}

int ParticleStore::index_of(Gid g) const {
  const auto it = index_of_.find(g);
  return it == index_of_.end() ? -1 : it->second;
}

Particle ParticleStore::get(int i) const {
  Particle p;
  each_field(*this, [&](const auto &field, auto member) { p.*member = field[i]; });
  return p;
}

void ParticleStore::pack(int i, std::vector<Real> &out) const {
  // Integers travel exactly as Reals below 2^53.
  out.insert(out.end(), {static_cast<Real>(gid[i]), static_cast<Real>(shape[i]), static_cast<Real>(material[i]),
                         scale[i], mass[i]});
  put(out, inertia[i]);
  put(out, x[i]);
  out.insert(out.end(), {q[i].w, q[i].x, q[i].y, q[i].z});
  put(out, v[i]);
  put(out, omega[i]);
  put(out, force[i]);
  put(out, torque[i]);
  out.push_back(static_cast<Real>(flags[i]));
  for (const std::int8_t k : image[i]) out.push_back(k);
}

Particle ParticleStore::unpack(std::span<const Real> in) {
  POLYDEM_VERIFY(static_cast<int>(in.size()) >= packed_width(), "ParticleStore::unpack: short buffer");
  Particle p;
  size_t k = 0;
  p.gid = static_cast<Gid>(in[k++]);
  p.shape = static_cast<int>(in[k++]);
  p.material = static_cast<int>(in[k++]);
  p.scale = in[k++];
  p.mass = in[k++];
  p.inertia = take3(in, k);
  p.x = take3(in, k);
  p.q = {in[k], in[k + 1], in[k + 2], in[k + 3]};
  k += 4;
  p.v = take3(in, k);
  p.omega = take3(in, k);
  p.force = take3(in, k);
  p.torque = take3(in, k);
  p.flags = static_cast<std::uint32_t>(in[k++]);
  for (std::int8_t &c : p.image) c = static_cast<std::int8_t>(in[k++]);
  return p;
}

} // namespace polydem::particles
