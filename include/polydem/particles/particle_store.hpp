#pragma once
// ParticleStore: per-particle fields as structure-of-arrays. Indices [0, n_owned) are the
// particles this rank owns, [n_owned, size) its ghosts (copies of other ranks' particles and
// periodic images). Everything persistent refers to gids, never to indices (DESIGN.md §3).
//
// Invalidation: add_owned() and add_ghost() may reallocate every field (capacity grows
// geometrically), so pointers and spans into fields are invalid after them; clear_ghosts() and
// remove_owned() change indices, so gid lookups must be redone with index_of().
// The field registry lists every per-particle field with its width in Reals, in a fixed order:
// pack()/unpack() move whole particles (migration, halos, checkpoints) through it.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "polydem/core/quat.hpp"

namespace polydem::particles {

/// One particle's state as a value (for building stores and tests; not the hot path).
/// Integer periodic image offset k: a ghost that is a periodic image stands at x + k·L (its owner's
/// unshifted x); owned particles have k = 0 (DESIGN.md §4).
using Image = std::array<std::int8_t, 3>;

struct Particle {
  Gid gid = 0;
  int shape = 0, material = 0;
  Real scale = 1, mass = 0;
  Vec3 inertia{0, 0, 0}; ///< principal moments (kg·m²)
  Vec3 x{0, 0, 0};
  Quat q = Quat::identity();
  Vec3 v{0, 0, 0}, omega{0, 0, 0}, force{0, 0, 0}, torque{0, 0, 0};
  std::uint32_t flags = 0;
  Image image{0, 0, 0};
};

class ParticleStore {
public:
  /// Appends an owned particle (before the ghosts; clears the ghosts). Throws on a duplicate gid.
  void add_owned(const Particle &p);
  /// Appends a ghost.
  void add_ghost(const Particle &p);
  void clear_ghosts();
  /// Removes owned particle `index` (the last owned particle takes its place; ghosts cleared).
  void remove_owned(int index);

  int size() const { return static_cast<int>(gid.size()); }
  int n_owned() const { return n_owned_; }
  int n_ghosts() const { return size() - n_owned_; }
  /// Index of an owned particle with this gid, or -1.
  int index_of(Gid g) const;
  Particle get(int index) const;

  /// Field registry: names and widths (Reals per particle), in pack order.
  struct FieldInfo {
    std::string_view name;
    int width;
  };
  static std::span<const FieldInfo> fields();
  static int packed_width();
  /// Appends particle `index` to `out` as packed_width() Reals; unpack() reads one back.
  void pack(int index, std::vector<Real> &out) const;
  static Particle unpack(std::span<const Real> in);

  // SoA fields (public, as in a struct of arrays; sizes always equal size()).
  std::vector<Gid> gid;
  std::vector<int> shape, material;
  std::vector<Real> scale, mass;
  std::vector<Vec3> inertia, x;
  std::vector<Quat> q;
  std::vector<Vec3> v, omega, force, torque;
  std::vector<std::uint32_t> flags;
  std::vector<Image> image;

private:
  /// Calls f(field vector, matching Particle member pointer) for every field, in registry order.
  template <class Store, class F> static void each_field(Store &s, F &&f);
  void push(const Particle &p);
  void set(int index, const Particle &p);
  void pop();
  int n_owned_ = 0;
  std::unordered_map<Gid, int> index_of_;
};

} // namespace polydem::particles
