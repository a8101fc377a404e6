#pragma once
// World: the serial time-stepping engine (DESIGN.md §5). It owns the shape templates, materials,
// walls, the particle store (owned particles then their periodic images as ghosts), the Verlet
// list, the narrow phase's per-pair caches and the contact history, and advances them by
// velocity Verlet:
//   integrate_first_half → move walls → [rebuild? wrap, images, neighbour list] | refresh images
//   → narrow phase → contact laws → force assembly (canonical order) → integrate_second_half
// Each phase is timed (times()). Pairs are identified by gids and computed in the frame of the
// lower-gid body from unshifted coordinates plus integer image offsets; each particle's force is
// summed in a canonical order — gravity, then its pairs by partner gid (each pair's contacts in the
// detector's canonical order), then walls by index — so results do not depend on storage order.
// A step that finds a NaN or an overlap δ > r (r the pair's smaller dilation radius) throws
// Unstable naming the step, the gids and the values; the state is then that of the failed step.
//
// Parallel (Options::comm with several ranks; DESIGN.md §4, docs/architecture.md "Parallel"):
// the domain's coarse cell grid (cells ≥ halo / 2, halo = 2 R_max + skin, so bodies that can
// pair are at most 2 cells apart) is partitioned among the ranks; a rank owns the bodies whose
// centre was in its cells at the last neighbour-list build. Ghosts are the copies (with an
// integer image offset) of every body in a cell within 2 cells of one of my cells — other ranks'
// bodies and periodic images alike — plus every big body, sent to every rank.
// Ownership invariant: a pair is computed once, by the rank owning its lower-gid body (a pair
// with a big body: the rank owning the other body), in the lower-gid body's frame from unshifted
// coordinates plus the image offset; its contribution to a body owned elsewhere is sent to that
// body's owner, which sums it with its own pairs in the same canonical order (partner gid, then
// image code) as a serial run. The contact history of a pair lives with the body that computes
// it and migrates with it. Every input of a pair is then bitwise the serial run's, so the
// trajectory is identical on any number of ranks and any partition. Errors found on one rank
// (NaN, overlap, detector limits) are agreed on collectively: every rank throws the same message.
// With a serial Comm none of this makes an MPI call.

#include <array>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "polydem/contact/detector.hpp"
#include "polydem/contact/packed_core.hpp"
#include "polydem/contact/wall_detector.hpp"
#include "polydem/core/box.hpp"
#include "polydem/core/error.hpp"
#include "polydem/domain/partition.hpp"
#include "polydem/geometry/shape_template.hpp"
#include "polydem/integration/motion.hpp"
#include "polydem/interactions/contact_history.hpp"
#include "polydem/interactions/pair_forces.hpp"
#include "polydem/laws/material.hpp"
#include "polydem/neighbor/verlet_list.hpp"
#include "polydem/parallel/comm.hpp"
#include "polydem/particles/particle_store.hpp"

namespace polydem::sim {

/// The run became unstable (NaN, or an overlap beyond the dilation radius).
class Unstable : public Error {
public:
  using Error::Error;
};

struct BodyInit {
  int shape = 0, material = 0;
  Real scale = 1;
  Vec3 x{0, 0, 0};
  Quat q = Quat::identity();
  Vec3 v{0, 0, 0}, omega{0, 0, 0};
  integration::Motion motion = integration::Motion::Free;
  Vec3 axis{0, 0, 1}; ///< Motion::Axis only
  Gid gid = -1;       ///< < 0: the next gid (the number of bodies added so far)
  /// A body much larger than the others (the sleeper): kept out of the Verlet list and of the
  /// periodic images, so it sets neither the cell size nor the periodic-box check. Each other body
  /// meets it through its nearest periodic image only (found at each rebuild by the big body's
  /// body-frame bounding box when it cannot rotate, by its bounding sphere otherwise). That image
  /// is the only one in reach when, along each periodic axis, the big body's core is either shorter
  /// than L − 2(R + ε) or longer than L + 2(R + ε) (R the largest other bounding radius): a body
  /// longer than the period then acts as an endless prism along that axis, with no seam (start()
  /// checks it). Big bodies do not meet each other.
  bool big = false;
};

/// Force-bearing contacts by type (vertex–vertex counted as vertex–edge; a face–face contact
/// once, whatever its corners) and the coordination number Z = 2 P / N of the free bodies (P the
/// touching pairs of free bodies, N the free bodies).
struct ContactCensus {
  std::int64_t vertex_edge = 0, edge_edge = 0, vertex_face = 0, face_face = 0;
  Real coordination = 0;
};

struct WallInit {
  std::string name;
  contact::Wall plane;
  Vec3 velocity{0, 0, 0};
  int material = 0;
};

/// How the cell grid is shared among ranks (ignored with one rank).
struct DomainOptions {
  domain::Partitioner partitioner = domain::Partitioner::Metis;
  /// Repartition at a neighbour-list build when the max/mean cost ratio exceeds this …
  Real rebalance_threshold = 1.2;
  /// … and at least this many steps have passed since the last partition (and at start()).
  std::int64_t rebalance_every = 1000;
};

/// Everything a started World holds beyond its set-up (shapes, materials, bodies' shapes, scales,
/// motions, walls, loads, options): what the next step depends on, so a World set up the same way
/// and restarted from it continues bitwise as the original would have (docs/architecture.md
/// "Checkpoints"). Taken between steps. The neighbour list is not in it: a restart rebuilds it
/// from the positions at the last build (`x_at_build`, which the rebuild trigger also measures
/// from), so it is the list the original run held; the narrow-phase caches start empty (results
/// do not depend on them).
struct DynamicState {
  struct Body {
    Gid gid = 0;
    Vec3 x{0, 0, 0};
    Quat q = Quat::identity();
    Vec3 v{0, 0, 0}, omega{0, 0, 0}, force{0, 0, 0}, torque{0, 0, 0};
    Vec3 x_at_build{0, 0, 0}; ///< the position at the last neighbour-list build (wrapped then)
  };
  Real time = 0;
  std::int64_t steps = 0;
  std::vector<Body> bodies;                                  ///< sorted by gid
  std::vector<Vec3> wall_points, wall_points_at_build;       ///< per wall, in set-up order
  std::vector<interactions::ContactHistory::Entry> contacts; ///< sorted by key
};

struct Options {
  Real dt = 0;
  Vec3 gravity{0, 0, 0};
  Box box;       ///< periodic axes wrap; open axes only bound the initial check
  Real skin = 0; ///< Verlet skin ε (m), > 0
  Real parallel_tol = 1e-2;
  bool reference_detector = false;
  /// Viscous drag (1/s) on free bodies, −drag·m·v and −drag·I·ω: a deposition aid (packing) that
  /// bounds the fall speed by g/drag; 0 in every physical run.
  Real drag = 0;
  parallel::Comm comm; ///< serial by default
  DomainOptions domain;
};

enum class Phase { Integrate, Neighbour, NarrowPhase, Laws, Assembly, Count };
const char *to_string(Phase p);

class World {
public:
  World();
  ~World();
  World(const World &) = delete;
  World &operator=(const World &) = delete;

  // Set-up (before start()).
  int add_material(const laws::Material &m);
  /// Explicit friction / restitution for a material pair (< 0 keeps the mixing rule's value).
  void set_pair_law(int a, int b, Real friction, Real restitution);
  int add_shape(geometry::ShapeTemplate t);
  Gid add_body(const BodyInit &b); ///< gids 0, 1, 2, … in call order unless b.gid is given (unique)
  void add_wall(const WallInit &w);
  /// A prescribed external force F(t) (N, world frame) on body `gid`, added after its contacts;
  /// t is the time the forces are evaluated at.
  void set_load(Gid gid, std::function<Vec3(Real)> load);
  void set_options(const Options &o);
  /// Mixes the pair laws, checks the set-up, builds the neighbour list and computes the first forces.
  /// With several ranks every rank adds the same bodies, walls and loads; start() then keeps on
  /// each rank the bodies in its cells (collective).
  void start();

  /// Instead of start(), on a World set up as the one `state` was taken from (the same bodies,
  /// shapes, walls and options): continues from that state (collective; every rank passes the
  /// whole state). Throws polydem::Error (on every rank alike) when the bodies or walls differ.
  void restart(const DynamicState &state);

  void step();

  // Observation. Members marked (collective) are called by every rank and return the global value.
  /// This rank's bodies [0, n_owned) and ghosts.
  const particles::ParticleStore &store() const { return store_; }
  const parallel::Comm &comm() const { return opt_.comm; }
  /// Every body, sorted by gid, on every rank (collective).
  std::vector<particles::Particle> gather() const;
  /// This rank's share of the dynamic state (its owned bodies and the contact histories of the
  /// pairs it computes; time, steps and walls as every rank has them), between steps. The union
  /// over the ranks, sorted, is the state of the whole World, the same on any number of ranks.
  DynamicState local_state() const;
  /// Body `gid`'s state and the prescribed load on it at the last evaluation, on every rank
  /// (collective; throws when no rank has it).
  struct BodyState {
    particles::Particle body;
    Vec3 load{0, 0, 0};
  };
  BodyState body(Gid gid) const;
  std::int64_t bodies() const; ///< (collective)
  /// Partitions made so far and the max/mean cost ratio of the current one (1 with one rank).
  int partitions() const { return partitions_; }
  int cells() const { return grid_.count(); } ///< of the decomposition's grid
  /// Communication per step since the last rebuild, summed over the ranks (collective): ghosts
  /// received from other ranks, point-to-point messages and their payload (the halo update and
  /// the returned contributions; counts travel by one MPI_Alltoall each, not counted here).
  struct HaloStats {
    std::int64_t ghosts = 0, messages = 0, bytes = 0;
  };
  HaloStats halo_stats() const;
  Real imbalance() const { return imbalance_; }
  const geometry::ShapeTemplate &shape(int id) const;
  const contact::CoreView &core_view(int id) const; ///< the narrow phase's view of template `id`
  int num_shapes() const { return static_cast<int>(shapes_.size()); }
  const laws::Material &material(int id) const { return materials_[id]; }
  const laws::PairLaw &pair_law(int a, int b) const;
  const std::vector<WallInit> &walls() const { return walls_; }
  const Options &options() const { return opt_; }
  Real time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  // Sums over bodies or pairs are taken in gid / pair-key order, whatever the ranks (collective).
  Real kinetic_translational() const;
  Real kinetic_rotational() const;
  int contacts() const;           ///< force-bearing contacts of the last force evaluation (collective)
  Real max_overlap_ratio() const; ///< max δ/r of the last force evaluation (collective)
  Real max_overlap() const;       ///< max δ (m) of the last force evaluation (collective)
  /// Elastic energy stored in the contacts of the last force evaluation (J; pair_elastic_energy; collective).
  Real elastic_energy() const;
  std::int64_t neighbour_builds() const { return verlet_.builds(); }
  const interactions::ContactHistory &history() const { return history_; }
  const std::array<double, static_cast<int>(Phase::Count)> &times() const { return times_; }
  /// The force on wall w in the last evaluation (N, on the wall; collective).
  Vec3 wall_force(int w) const;
  /// The prescribed load on owned particle i at the last evaluation (N; 0 without one).
  Vec3 load_on(int i) const;
  ContactCensus census() const; ///< (collective)
  /// Force-bearing contacts on each body in the last force evaluation, as (gid, count) sorted by
  /// gid, bodies without contacts left out (collective).
  std::vector<std::pair<Gid, int>> contacts_per_body() const;
  /// Every feature contact of the last force evaluation on this rank, keyed by its features
  /// (interactions::contact_key; the history keys a pair touching at one point by the pair
  /// instead), sorted: which features touch, for diagnostics and tests.
  std::vector<interactions::ContactKey> feature_keys() const;

private:
  struct Shape;
  struct Pair {
    int a, b;            ///< store indices, gid[a] < gid[b] (owned, or the owner of an image)
    particles::Image dk; ///< image of b minus image of a
  };
  /// A pair's identity: (gid_a, gid_b, image code of dk); one pair may meet a big body through
  /// several of its images.
  using PairKey = std::array<Gid, 3>;
  struct Load {
    Gid gid;
    int particle; ///< owned index, -1 when owned by another rank (resolved at each rebuild)
    std::function<Vec3(Real)> force;
    Vec3 last{0, 0, 0};
  };
  /// A contribution to a body owned by another rank, sent there each step.
  struct Term {
    Vec3 force, torque;
  };
  /// A ghost's moving state, sent by its owner each step.
  struct GhostState {
    Vec3 x;
    Quat q;
    Vec3 v, omega;
  };
  void integrate_first_half();
  void integrate_second_half();
  bool needs_rebuild() const;
  void rebuild();
  void build_pairs();
  void add_big_body_pairs(std::vector<std::pair<PairKey, Pair>> &found) const;
  void check_big_bodies() const;
  void build_wall_candidates();
  void build_order();
  void narrow_phase();
  void contact_laws();
  void assemble();
  void compute_forces();
  void check_state() const;
  void mix_pair_laws();
  void check_state_everywhere(); ///< check_state() on every rank, agreed (collective)
  // Parallel pieces (world_domain.cpp): all collective.
  void remove_body(int i); ///< owned body i leaves this rank (its place taken by the last owned body)
  void keep_my_share();
  void partition_cells(bool first);
  void migrate();
  void exchange_ghosts();
  void update_ghosts();
  void build_returns();
  void exchange_returns();
  /// Throws on every rank what one rank caught (the lowest such rank's message); no-op otherwise.
  void agree(std::exception_ptr local) const;
  Gid computing_body(Gid a, Gid b) const; ///< whose owner computes pair (a, b) (a < b; a < 0: a wall)
  bool is_big_gid(Gid g) const;
  contact::Pose pose(int i) const;
  void restart_travel();
  void advance_travel();
  interactions::PairSetup pair_setup(int a, int b) const;
  interactions::PairSetup wall_setup(int i, int w) const;
  std::string overlap_diagnostic(int pair, int wall) const;

  std::vector<std::unique_ptr<Shape>> shapes_;
  std::vector<laws::Material> materials_;
  std::vector<std::array<Real, 2>> pair_overrides_; ///< per material pair (row-major), < 0 unset
  std::vector<laws::PairLaw> pair_laws_;
  std::vector<WallInit> walls_;
  std::vector<Vec3> axes_;    ///< per owned particle (Motion::Axis)
  std::vector<char> big_;     ///< per store entry, owned and ghosts (BodyInit::big)
  std::vector<Gid> big_gids_; ///< sorted, the same on every rank
  std::vector<Load> loads_;
  Options opt_;
  particles::ParticleStore store_;
  neighbor::VerletList verlet_;
  std::vector<Vec3> x_at_build_, wall_at_build_;
  // Per store entry (owned and ghosts), restarted at each rebuild: the travel clock Σ |Δx| +
  // 2 R |vec(Δq)| over the steps (R its scaled core radius: a bound on how far its core points
  // moved, for contact::proven_apart) and the pose it last counted from.
  std::vector<Real> travel_, travel_radius_;
  std::vector<Vec3> travel_x_;
  std::vector<Quat> travel_q_;
  std::vector<int> ghost_owner_; ///< per ghost: the owned index it images, or its own index (another rank's body)
  std::vector<int> ghost_rank_;  ///< per ghost: the rank owning its body
  domain::CellGrid grid_;
  std::vector<int> cell_owner_;
  std::int64_t partitioned_at_ = 0;
  bool costed_partition_ = false; ///< made with the pairs' costs (the first one sees the bodies only)
  int partitions_ = 0;
  Real imbalance_ = 1;
  std::vector<std::vector<int>> halo_send_; ///< per rank: the owned indices whose copies it holds, in order
  std::vector<int> halo_recv_;              ///< per rank: the ghosts it sent, in order from ghost 0
  std::vector<std::vector<std::array<int, 2>>> return_send_; ///< per rank: (pair, +1 as A / −1 as B)
  std::vector<int> return_recv_;                             ///< per rank: the contributions it sends each step
  std::vector<Term> remote_terms_; ///< received this step, in the order of the last build_returns()
  // The per-step exchanges' buffers, kept from step to step (by destination / source rank).
  std::vector<std::vector<GhostState>> ghost_out_, ghost_in_;
  std::vector<std::vector<Term>> return_out_, return_in_;
  struct RemoteSlot {
    int particle;
    Gid partner, code;
  };
  std::vector<RemoteSlot> remote_slots_;
  std::vector<int> verlet_index_;  ///< store index of each Verlet-list entry (big bodies left out)
  std::vector<PairKey> pair_keys_; ///< of pairs_, sorted
  contact::DetectorOptions detector_;
  bool started_ = false;

  std::vector<Pair> pairs_;
  std::vector<contact::PairCache> caches_;
  std::vector<contact::PairCache> spare_caches_; ///< build_pairs' output buffer (swapped with caches_)
  contact::PairListStore pair_lists_;            ///< the caches' feature-pair lists
  std::vector<int> contact_offsets_;             ///< CSR of the pairs' feature contacts in contacts_
  std::vector<contact::FeatureContact> contacts_buf_;
  std::vector<int> pair_patch_;                        ///< per pair: its face–face patch in patches_, or -1
  std::vector<contact::FacePatch> patches_;            ///< this step's pair patches
  std::vector<interactions::PairResult> pair_results_; ///< zero for the pairs without contact
  std::vector<int> touching_; ///< this step's pairs with feature contacts, in order (narrow_phase)
  std::vector<int> lawed_;    ///< the pairs whose results the last contact_laws wrote
  std::vector<std::array<int, 2>> wall_candidates_; ///< (particle, wall), sorted
  std::vector<int> wall_offsets_;
  std::vector<contact::FeatureContact> wall_contacts_;
  std::vector<int> wall_patch_; ///< per wall candidate: its patch in wall_patches_, or -1
  std::vector<contact::FacePatch> wall_patches_;
  std::vector<interactions::PairResult> wall_results_;
  /// Per owned particle, its pairs in partner-gid order: (pair index, +1 as A / −1 as B), or
  /// (remote_terms_ index, 0) for a pair computed on another rank.
  std::vector<int> order_offsets_;
  std::vector<std::array<int, 2>> order_;
  std::vector<int> wall_order_offsets_; ///< per owned particle, its range of wall_candidates_
  interactions::ContactHistory history_;

  Real time_ = 0;
  std::int64_t steps_ = 0;
  int contacts_ = 0;
  Real max_ratio_ = 0, max_overlap_ = 0;
  std::array<double, static_cast<int>(Phase::Count)> times_{};
};

} // namespace polydem::sim
