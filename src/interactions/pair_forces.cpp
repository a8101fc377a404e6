#include "polydem/interactions/pair_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "face_patch.hpp"
#include "polydem/interactions/contact_radius.hpp"
#include "polydem/laws/damping.hpp"
#include "polydem/laws/tangential.hpp"

namespace polydem::interactions {

namespace {

using contact::FeatureContact;

/// Velocity of B's surface point minus A's at a contact (m/s).
Vec3 relative_velocity(const PairSetup &s, const Vec3 &lever_a, const Vec3 &lever_b) {
  return (s.b.v + cross(s.b.omega, lever_b)) - (s.a.v + cross(s.a.omega, lever_a));
}

Real smallest_radius(const PairSetup &s) {
  if (s.rho_a > 0 && s.rho_b > 0) return std::min(s.rho_a, s.rho_b);
  return std::max(s.rho_a, s.rho_b);
}

/// The tangential dashpot c_t = β √(m* K_t) (N·s/m): the normal law's damping with the Mindlin
/// stiffness, so stuck contacts (a resting block's rocking and twisting) are damped as the normal
/// oscillation is; β = 0 (e = 1) gives none.
Real tangential_damping(const PairSetup &s, Real k_t) { return s.law->beta * std::sqrt(s.m_eff * k_t); }

ContactKey key_of(const PairSetup &s, contact::FeatureKind ka, int ia, contact::FeatureKind kb, int ib) {
  return {s.gid_a, s.gid_b, static_cast<std::uint8_t>(ka), static_cast<std::uint8_t>(kb), ia, ib};
}

/// The tangential force at a point, from the stored one; stores the new state.
Vec3 tangential(const PairSetup &s, ContactHistory &history, const ContactKey &key, const Vec3 &n, const Vec3 &v_rel,
                Real normal_force, Real contact_radius) {
  int slot;
  ContactState st = history.state(key, slot);
  const Real k_t = laws::mindlin_stiffness_effective(s.law->g_star, s.law->e_star, normal_force, contact_radius);
  const laws::TangentialUpdate u = laws::update_tangential(st.tangential_force, n, -v_rel, k_t, s.dt, s.law->friction,
                                                           normal_force, tangential_damping(s, k_t));
  st.tangential_force = u.stored;
  ++st.age;
  history.update(slot, key, st);
  return u.force;
}

void apply(PairResult &out, const Vec3 &force_a, const Vec3 &lever_a, const Vec3 &lever_b) {
  out.force_a += force_a;
  out.torque_a += cross(lever_a, force_a);
  out.torque_b -= cross(lever_b, force_a);
}

void single_contact(const FeatureContact &c, const PairSetup &s, ContactHistory &history, PairResult &out) {
  const Real r_c = contact_radius(c.type, c.kind_a, s.rho_a, s.rho_b);
  const Vec3 v_rel = relative_velocity(s, c.lever_a, c.lever_b);
  const Real f_n =
      laws::damped_hertz_force(s.law->k_hertz, r_c, s.law->beta, s.m_eff, c.overlap, -dot(v_rel, c.normal));
  const Vec3 f_t = tangential(s, history, key_of(s, c.kind_a, c.id_a, c.kind_b, c.id_b), c.normal, v_rel, f_n, r_c);
  apply(out, -f_n * c.normal + f_t, c.lever_a, c.lever_b);
}

void face_face_contact(std::span<const FeatureContact> contacts, const PairSetup &s, ContactHistory &history,
                       PairResult &out) {
  FacePatch patch;
  make_face_patch(contacts, patch);
  const Real r_c = std::max(2 * smallest_radius(s), std::sqrt(patch.area / std::numbers::pi_v<Real>));
  Real f_n[contact::kMaxPairContacts], f_total = 0;
  Vec3 v_rel[contact::kMaxPairContacts];
  for (int k = 0; k < patch.n; ++k) {
    const FeatureContact &c = contacts[patch.index[k]];
    v_rel[k] = relative_velocity(s, c.lever_a, c.lever_b);
    f_n[k] = patch.weight[k] *
             laws::damped_hertz_force(s.law->k_hertz, r_c, s.law->beta, s.m_eff, c.overlap, -dot(v_rel[k], c.normal));
    f_total += f_n[k];
  }
  // The patch's tangential stiffness K_t(Σ F_n, R_c), shared among the corners by their weights.
  const Real k_patch = laws::mindlin_stiffness_effective(s.law->g_star, s.law->e_star, f_total, r_c);
  for (int k = 0; k < patch.n; ++k) {
    const FeatureContact &c = contacts[patch.index[k]];
    const ContactKey key = key_of(s, c.kind_a, c.id_a, c.kind_b, c.id_b);
    int slot;
    ContactState st = history.state(key, slot);
    const Real k_t = patch.weight[k] * k_patch;
    const laws::TangentialUpdate u = laws::update_tangential(st.tangential_force, c.normal, -v_rel[k], k_t, s.dt,
                                                             s.law->friction, f_n[k], tangential_damping(s, k_t));
    st.tangential_force = u.stored;
    ++st.age;
    history.update(slot, key, st);
    apply(out, -f_n[k] * c.normal + u.force, c.lever_a, c.lever_b);
  }
}

} // namespace

void pair_forces(std::span<const FeatureContact> contacts, const PairSetup &s, ContactHistory &history,
                 PairResult &out) {
  out = PairResult{};
  bool patch_done = false;
  for (int k = 0; k < static_cast<int>(contacts.size()); ++k) {
    const FeatureContact &c = contacts[k];
    const Real ratio = c.overlap / s.overlap_scale;
    out.max_overlap = std::max(out.max_overlap, c.overlap);
    if (!(ratio <= out.max_overlap_ratio)) { // also catches NaN
      out.max_overlap_ratio = ratio;
      out.worst = k;
    }
    if (!c.face_face) {
      single_contact(c, s, history, out);
      ++out.contacts;
    } else if (!patch_done) {
      face_face_contact(contacts, s, history, out);
      patch_done = true;
      ++out.contacts;
    }
  }
}

Real pair_elastic_energy(std::span<const FeatureContact> contacts, const PairSetup &s) {
  const auto energy = [&](Real r_c, Real overlap) {
    return overlap > 0 ? Real(0.4) * s.law->k_hertz * std::sqrt(r_c) * overlap * overlap * std::sqrt(overlap) : Real(0);
  };
  Real e = 0;
  bool patch_done = false;
  for (const FeatureContact &c : contacts) {
    if (!c.face_face) {
      e += energy(contact_radius(c.type, c.kind_a, s.rho_a, s.rho_b), c.overlap);
    } else if (!patch_done) {
      FacePatch patch;
      make_face_patch(contacts, patch);
      const Real r_c = std::max(2 * smallest_radius(s), std::sqrt(patch.area / std::numbers::pi_v<Real>));
      for (int k = 0; k < patch.n; ++k) e += patch.weight[k] * energy(r_c, contacts[patch.index[k]].overlap);
      patch_done = true;
    }
  }
  return e;
}

} // namespace polydem::interactions
