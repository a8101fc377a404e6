#pragma once
// The ballast box's shared pieces (private to sim): the gradation of a [ballast] table, a World
// holding a bed of stones (a deposition stage or the loading run), the stones' tops, and the
// round trip of templates through packing.h5.

#include <memory>
#include <vector>

#include "polydem/io/packing_file.hpp"
#include "polydem/io/run_config.hpp"
#include "polydem/scenario/gradation.hpp"
#include "polydem/sim/setup.hpp"

namespace polydem::sim::detail {

/// The [ballast] table's gradation: a shipped table or the deck's own; errors name the deck key.
scenario::Gradation gradation_of(const io::BallastSpec &b);

/// How a World for the bed differs from the deck's physics.
struct BedPhysics {
  Real stiffness_factor = 1; ///< every material's shear modulus × this
  Real friction = -1;        ///< ≥ 0: the ballast material's friction
  Real drag = 0;             ///< Options::drag
  Real dt_fraction = 0;      ///< > 0: dt = this × critical; 0: the deck's [time]
};

/// A bed: templates, then the stones (their gids, at rest), then the deck's walls — not started:
/// the caller may add the sleeper, then calls finish_bed().
std::unique_ptr<World> bed_world(const io::RunConfig &cfg, const std::vector<geometry::ShapeTemplate> &templates,
                                 const std::vector<io::PackedStone> &stones, const BedPhysics &physics);

/// The time step, skin and options of a bed World; starts it (restarts it from `resume`).
TimeStepReport finish_bed(World &w, const io::RunConfig &cfg, const BedPhysics &physics,
                          const parallel::Comm &comm = {}, const DynamicState *resume = nullptr);

/// Highest point of body p (m): its core's highest vertex + its dilation radius.
Real top_of(const World &w, const particles::Particle &p);

/// Templates to the file's form (body-frame core vertices and radius) and back. Reading rebuilds
/// each template from its vertices and re-expresses every stone's pose in the rebuilt template's
/// principal frame, so a stone stands exactly where it was written.
std::vector<io::PackedTemplate> packed_templates(const std::vector<geometry::ShapeTemplate> &t);
std::vector<geometry::ShapeTemplate> unpack_templates(io::Packing &p);

} // namespace polydem::sim::detail
