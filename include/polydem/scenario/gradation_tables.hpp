#pragma once
// Shipped tables of standard railway-ballast gradations, so a deck can name one
// (gradation = "TBT2140-special") instead of typing a sieve table. Each entry holds the grading
// band as the standard publishes it (lower and upper mass fraction passing at each sieve) and
// the table polydem ships: the mid-band curve. See docs/ballast.md §3 for the numbers.
//
// Units: sieve sizes in metres (the standards give square-mesh openings in mm); passing as a mass
// fraction in [0, 1] (the standards give % by mass).
//
// The mid-band rule: at every sieve, the shipped passing is the midpoint (lower + upper) / 2 of
// the published range. Scenario::Gradation needs exactly 0 at the first sieve and exactly 1 at the
// last; every shipped band has lower limit 0 at its first sieve and 100 % at its last, so the one
// adjustment made is to set the first sieve to 0 instead of its midpoint (which stays inside the
// published band). That moves the midpoint's undersize (1.5 % or 2.5 % of the mass) into the
// lowest size class; no sieve is added and nothing is extrapolated outside the published sieves.
// The midpoints of the published bands rise with sieve size, so no other adjustment is needed.
//
// Sources (details, and what could not be verified, in each entry's `source` and in the .cpp):
//   - TB/T 2140-2008 "铁路碎石道砟" (China, railway crushed-stone ballast): special grade
//     (特级道砟), first grade for new lines and first grade for existing lines. The numbers were
//     read from secondary web pages that quote the standard, not from the standard itself.
//   - EN 13450 (aggregates for railway ballast), 31.5/63 mm, grading category A. NOT verified
//     against the standard or a page quoting it: see the entry.
// AREMA gradations (No. 24, No. 4A) are not shipped: no complete, citable table was found.

#include <string_view>
#include <vector>

#include "polydem/core/config.hpp"
#include "polydem/scenario/gradation.hpp"

namespace polydem::scenario {

struct NamedGradation {
  std::string_view name;   ///< what a deck writes, e.g. "EN13450-31.5/63-A"
  std::string_view title;  ///< one line: standard, size range, grade
  std::string_view source; ///< standard, year, table, where the numbers were read, what is unverified
  Gradation table;         ///< the shipped mid-band curve (sieve in m, passing as mass fraction)
  std::vector<Real> lower; ///< published lower limit of mass fraction passing, one per sieve of table
  std::vector<Real> upper; ///< published upper limit, one per sieve of table
};

/// Every shipped gradation, in a fixed order; each passes validate(). Built once, never changed.
const std::vector<NamedGradation> &standard_gradations();

/// The shipped gradation called `name` (exact, case-sensitive). Throws polydem::Error naming the
/// unknown name and listing the shipped ones.
const NamedGradation &standard_gradation(std::string_view name);

/// Which curve of a shipped band: its mid-band table, its coarse limit (the lower limit of
/// passing) or its fine limit (the upper limit, with the first sieve set to 0 as the mid-band's).
enum class Band { Mid, Coarse, Fine };

/// "mid", "coarse", "fine" (what a deck writes).
Band band_from_string(std::string_view s);

/// The curve `band` of `g`; each passes validate().
Gradation band_curve(const NamedGradation &g, Band band);

} // namespace polydem::scenario
