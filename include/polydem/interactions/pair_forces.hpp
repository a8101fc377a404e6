#pragma once
// The forces of one pair's feature contacts (docs/theory.md §10), each contact's law evaluated
// with its history, summed in the contacts' canonical order (the detector's output order).
// Per feature contact, n from A to B, v_rel = velocity of B's surface point − A's at the point:
//   δ̇ = −v_rel·n,   F_n = max(0, K δ^{3/2} + β √(m K) δ^{1/4} δ̇),  K = k_H √R_c  (damping.hpp)
//   F_t ← R(F_t) − K_t Δt v_t,  v_t the tangential part of −v_rel,  |F_t| ≤ μ F_n  (tangential.hpp)
//   force on A: −F_n n + F_t;  on B the opposite; torques about each mass centre.
// A face–face contact (N ≥ 3 corners c_k of the faces' overlap polygon, area A) is one contact:
//   w_k = the corner's share of A (half the two fan triangles centroid–c_{k−1}–c_k, c_k–c_{k+1}),
//   R_c = max(2ρ_min, √(A/π)),   F_n,k = w_k F_n(δ_k, δ̇_k; R_c) at c_k along n_k,
//   one tangential spring (history key: the two faces) at c̄ = Σ w_k c_k with F_n = Σ F_n,k.
// Σ w_k = 1, so a uniform overlap δ gives F_n(δ; R_c) whatever N is, and R_c follows the area.

#include <span>

#include "polydem/contact/feature_contact.hpp"
#include "polydem/interactions/contact_history.hpp"
#include "polydem/laws/material.hpp"

namespace polydem::interactions {

struct BodyKinematics {
  Vec3 v{0, 0, 0}, omega{0, 0, 0}; ///< world frame
};

struct PairSetup {
  const laws::PairLaw *law = nullptr;
  Real m_eff = 0;                 ///< effective mass m_a m_b/(m_a + m_b) (kg; a non-free body counts as infinite)
  Real rho_a = 0, rho_b = 0;      ///< scaled dilation radii (m); a wall's surface counts as flat
  BodyKinematics a, b;
  Real dt = 0;
  Gid gid_a = 0, gid_b = 1;       ///< history key (gid_a < gid_b; a wall: its index as gid_b)
  Real overlap_scale = 1;         ///< the radius r of the stability check δ/r (m)
};

struct PairResult {
  Vec3 force_a{0, 0, 0}, torque_a{0, 0, 0}, torque_b{0, 0, 0};
  int contacts = 0;            ///< force-bearing contacts (a face–face contact counts once)
  Real max_overlap = 0;        ///< max δ over the pair's contacts (m)
  Real max_overlap_ratio = 0;  ///< max δ/r over the pair's contacts
  int worst = -1;              ///< the contact with that ratio
};

/// Evaluates every contact of one pair and stores their new states in `history`.
void pair_forces(std::span<const contact::FeatureContact> contacts, const PairSetup &setup, ContactHistory &history,
                 PairResult &out);

} // namespace polydem::interactions
