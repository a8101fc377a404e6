#include "polydem/interactions/pair_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "face_patch.hpp"
#include "polydem/interactions/contact_radius.hpp"
#include "polydem/laws/damping.hpp"
#include "polydem/laws/tangential.hpp"

namespace polydem::interactions {

ContactKey contact_key(Gid gid_a, Gid gid_b, const contact::FeatureContact &c) {
  return {gid_a, gid_b, static_cast<std::uint8_t>(c.kind_a), static_cast<std::uint8_t>(c.kind_b), c.id_a, c.id_b};
}

ContactKey pair_key(Gid gid_a, Gid gid_b) { return {gid_a, gid_b, kPairKeyKind, kPairKeyKind, -1, -1}; }

ContactKey contact_key(Gid gid_a, Gid gid_b, std::span<const contact::FeatureContact> contacts, int k) {
  if (contacts.size() == 1 && !contacts[0].face_face) return pair_key(gid_a, gid_b);
  return contact_key(gid_a, gid_b, contacts[k]);
}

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

void apply(PairResult &out, const Vec3 &force_a, const Vec3 &lever_a, const Vec3 &lever_b) {
  out.force_a += force_a;
  out.torque_a += cross(lever_a, force_a);
  out.torque_b -= cross(lever_b, force_a);
}

/// One step's laws of a pair, per contact k: its history slot and stored state (spring, age), its
/// normal force and tangential stiffness, the relative velocity at its point. Plain arrays, left
/// uninitialised: a pair has a few contacts of the 64 it may have.
struct PairWork {
  int n = 0;
  int slot[contact::kMaxPairContacts];
  Vec3 spring[contact::kMaxPairContacts];
  std::int64_t age[contact::kMaxPairContacts];
  Real f_n[contact::kMaxPairContacts], k_t[contact::kMaxPairContacts];
  Vec3 v_rel[contact::kMaxPairContacts];
  FacePatch patch; ///< the face–face contact's corners (patch.n = 0: none)
};

/// Normal forces and tangential stiffnesses: a single contact's K_t(F_n, R_c) of its type; a
/// face–face contact's corners F_n,k = w_k F_n(δ_k; R_c(A)) and K_t,k = w_k K_t(Σ F_n, R_c(A)).
void normal_forces(std::span<const FeatureContact> contacts, const PairSetup &s, PairWork &w) {
  bool patch_done = false;
  for (int k = 0; k < w.n; ++k) {
    const FeatureContact &c = contacts[k];
    if (c.face_face) {
      if (patch_done) continue;
      patch_done = true;
      make_face_patch(contacts, w.patch);
      const Real r_c = std::max(2 * smallest_radius(s), std::sqrt(w.patch.area / std::numbers::pi_v<Real>));
      Real f_total = 0;
      for (int j = 0; j < w.patch.n; ++j) {
        const int i = w.patch.index[j];
        w.v_rel[i] = relative_velocity(s, contacts[i].lever_a, contacts[i].lever_b);
        w.f_n[i] =
            w.patch.weight[j] * laws::damped_hertz_force(s.law->k_hertz, r_c, s.law->beta, s.m_eff, contacts[i].overlap,
                                                         -dot(w.v_rel[i], contacts[i].normal));
        f_total += w.f_n[i];
      }
      const Real k_patch = laws::mindlin_stiffness_effective(s.law->g_star, s.law->e_star, f_total, r_c);
      for (int j = 0; j < w.patch.n; ++j) w.k_t[w.patch.index[j]] = w.patch.weight[j] * k_patch;
      continue;
    }
    const Real r_c = contact_radius(c.type, c.kind_a, s.rho_a, s.rho_b);
    w.v_rel[k] = relative_velocity(s, c.lever_a, c.lever_b);
    w.f_n[k] =
        laws::damped_hertz_force(s.law->k_hertz, r_c, s.law->beta, s.m_eff, c.overlap, -dot(w.v_rel[k], c.normal));
    w.k_t[k] = laws::mindlin_stiffness_effective(s.law->g_star, s.law->e_star, w.f_n[k], r_c);
  }
}

/// The pair's new keys take over the springs of its unclaimed entries at the same place: each such
/// entry goes to the new contact nearest its last contact point if that is closer than the pair's
/// smaller dilation radius ρ (a renamed touching moves by far less between steps); an entry with
/// no new contact that near ended (a corner that lifted while another landed starts from zero).
void hand_over(std::span<const FeatureContact> contacts, const PairSetup &s, ContactHistory &history, PairWork &w) {
  if (std::all_of(w.slot, w.slot + w.n, [](int slot) { return slot >= 0; })) return;
  const Real reach2 = s.overlap_scale * s.overlap_scale;
  history.hand_over_unclaimed(s.gid_a, s.gid_b, [&](const ContactState &old) {
    int best = -1;
    Real best_d2 = reach2;
    for (int k = 0; k < w.n; ++k) {
      if (w.slot[k] >= 0) continue;
      const Vec3 d = contacts[k].lever_a - old.lever;
      if (dot(d, d) < best_d2) best = k, best_d2 = dot(d, d);
    }
    if (best < 0) return false;
    w.spring[best] += old.tangential_force;
    w.age[best] = std::max(w.age[best], old.age);
    return true;
  });
}

/// Contact k's tangential force from its stored state (Coulomb limit μ F_n,k); stores the new
/// state and applies the contact's force.
void tangential(std::span<const FeatureContact> contacts, int k, const PairSetup &s, ContactHistory &history,
                PairWork &w, PairResult &out) {
  const FeatureContact &c = contacts[k];
  const laws::TangentialUpdate u = laws::update_tangential(w.spring[k], c.normal, -w.v_rel[k], w.k_t[k], s.dt,
                                                           s.law->friction, w.f_n[k], tangential_damping(s, w.k_t[k]));
  history.update(w.slot[k], contact_key(s.gid_a, s.gid_b, contacts, k), {u.stored, w.age[k] + 1, c.lever_a});
  apply(out, -w.f_n[k] * c.normal + u.force, c.lever_a, c.lever_b);
}

} // namespace

void pair_forces(std::span<const FeatureContact> contacts, const PairSetup &s, ContactHistory &history,
                 PairResult &out) {
  out = PairResult{};
  PairWork w;
  w.n = static_cast<int>(contacts.size());
  for (int k = 0; k < w.n; ++k) {
    const FeatureContact &c = contacts[k];
    w.slot[k] = history.claim(contact_key(s.gid_a, s.gid_b, contacts, k));
    const ContactState st = history.at(w.slot[k]);
    w.spring[k] = st.tangential_force;
    w.age[k] = st.age;
    const Real ratio = c.overlap / s.overlap_scale;
    out.max_overlap = std::max(out.max_overlap, c.overlap);
    if (!(ratio <= out.max_overlap_ratio)) { // also catches NaN
      out.max_overlap_ratio = ratio;
      out.worst = k;
    }
  }
  normal_forces(contacts, s, w);
  hand_over(contacts, s, history, w);
  // In the contacts' order; the face–face contact's corners in polygon order, at its first corner.
  bool patch_done = false;
  for (int k = 0; k < w.n; ++k) {
    if (!contacts[k].face_face) {
      tangential(contacts, k, s, history, w, out);
      ++out.contacts;
    } else if (!patch_done) {
      for (int j = 0; j < w.patch.n; ++j) tangential(contacts, w.patch.index[j], s, history, w, out);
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
