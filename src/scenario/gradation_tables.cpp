#include "polydem/scenario/gradation_tables.hpp"

#include <string>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::scenario {
namespace {

/// One shipped entry from the band as published (sieve openings in mm, % passing by mass).
/// The shipped table is the mid-band curve, with the first sieve set to 0 (see the header): this
/// is checked to stay inside the published band, and the last sieve must pass 100 % in the band.
NamedGradation from_band(std::string_view name, std::string_view title, std::string_view source,
                         const std::vector<Real> &sieve_mm, const std::vector<Real> &lower_pct,
                         const std::vector<Real> &upper_pct) {
  const size_t n = sieve_mm.size();
  POLYDEM_VERIFY(n >= 2 && lower_pct.size() == n && upper_pct.size() == n,
                 fmt::format("gradation table {}: expected one band per sieve", name));
  POLYDEM_VERIFY(lower_pct.front() == 0 && lower_pct.back() == 100 && upper_pct.back() == 100,
                 fmt::format("gradation table {}: the band must allow 0 % at the first sieve and require 100 % "
                             "at the last",
                             name));
  NamedGradation g{name, title, source, {}, {}, {}};
  for (size_t k = 0; k < n; ++k) {
    POLYDEM_VERIFY(lower_pct[k] <= upper_pct[k], fmt::format("gradation table {}: band inverted at sieve {}", name, k));
    g.table.sieve.push_back(sieve_mm[k] / 1000);
    g.lower.push_back(lower_pct[k] / 100);
    g.upper.push_back(upper_pct[k] / 100);
    g.table.passing.push_back((lower_pct[k] + upper_pct[k]) / 200);
  }
  g.table.passing.front() = 0; // the end adjustment; inside the band since lower_pct[0] == 0
  g.table.passing.back() = 1;  // already the midpoint of [100, 100]; exact
  validate(g.table);
  return g;
}

std::vector<NamedGradation> build() {
  std::vector<NamedGradation> out;

  // EN 13450, railway ballast size 31.5/63 mm, grading category A.
  // NOT VERIFIED. No page quoting the EN 13450 grading table could be found with the lookups
  // available (the draft FprEN 13450:2012 on scribd.com and PD 6682-8:2004 show only their
  // opening pages). The band below is the one recalled for category A; it equals the TB/T
  // 2140-2008 special-grade band (verified from secondary sources, next entry) plus the 80 mm
  // sieve at 100 %. Check it against the standard before relying on it.
  // Edition: EN 13450:2002 (DIN EN 13450:2003-06); per baunormenlexikon.de, CEN withdrew the
  // 2013 edition (DIN EN 13450:2013-08) and reinstated the 2002 one.
  out.push_back(from_band(
      "EN13450-31.5/63-A", "EN 13450 railway ballast 31.5/63 mm, grading category A (UNVERIFIED band)",
      "EN 13450:2002, grading of railway ballast, size 31.5/63, category A. UNVERIFIED: band recalled, not read "
      "from the standard or a page quoting it; equals the TB/T 2140-2008 special-grade band plus 80 mm at 100 %.",
      {22.4, 31.5, 40, 50, 63, 80}, {0, 1, 30, 70, 100, 100}, {3, 25, 65, 99, 100, 100}));

  // TB/T 2140-2008 铁路碎石道砟 (railway crushed-stone ballast), 特级道砟 (special grade), for
  // high-speed and passenger-dedicated lines; size 22.4-63 mm. Band (% passing, square mesh):
  // 22.4: 0-3, 31.5: 1-25, 40: 30-65, 50: 70-99, 63: 100. Read from
  // https://kxting.com/article/20230117/6809731.html ("高铁道砟级配要求 ... 特级道砟：级配22.4(0~3%)
  // ..."), and the same numbers on a second, unrelated page
  // (foodservicesmallwares.com/sylt/sell-543451385.html). The edition (2008, replacing
  // TB/T 2140-1990, adding the special grade) from 360docs.net/doc/5a8321895.html and
  // max.book118.com/html/2025/0104/7056133116010016.shtm. The table number in the standard was
  // not seen. Mid-band 1.5, 13, 47.5, 84.5, 100 %; shipped with 0 at 22.4 mm.
  out.push_back(from_band("TBT2140-special", "TB/T 2140-2008 special-grade ballast, 22.4-63 mm",
                          "TB/T 2140-2008 Railway crushed-stone ballast, special grade (grading table number not "
                          "seen). Band read from secondary pages quoting it (kxting.com/article/20230117/6809731.html "
                          "and one other), not from the standard's text.",
                          {22.4, 31.5, 40, 50, 63}, {0, 1, 30, 70, 100}, {3, 25, 65, 99, 100}));

  // TB/T 2140-2008, 新建铁路一级道砟 (first grade, new lines); size 16-63 mm. Band: 16: 0-5,
  // 25: 5-15, 35.5: 25-40, 45: 55-75, 56: 92-97, 63: 100. Same pages as above. Mid-band 2.5, 10,
  // 32.5, 65, 94.5, 100 %; shipped with 0 at 16 mm.
  out.push_back(from_band("TBT2140-first", "TB/T 2140-2008 first-grade ballast for new lines, 16-63 mm",
                          "TB/T 2140-2008 Railway crushed-stone ballast, first grade, new railways (grading table "
                          "number not seen). Band read from secondary pages quoting it "
                          "(kxting.com/article/20230117/6809731.html and one other), not from the standard's text.",
                          {16, 25, 35.5, 45, 56, 63}, {0, 5, 25, 55, 92, 100}, {5, 15, 40, 75, 97, 100}));

  // TB/T 2140-2008, 既有线一级道砟 (first grade, existing lines); size 25-63 mm. Band: 25: 0-5,
  // 35.5: 25-40, 45: 55-75, 56: 92-97, 63: 100. Same pages. Mid-band 2.5, 32.5, 65, 94.5, 100 %;
  // shipped with 0 at 25 mm.
  out.push_back(from_band("TBT2140-first-existing", "TB/T 2140-2008 first-grade ballast for existing lines, 25-63 mm",
                          "TB/T 2140-2008 Railway crushed-stone ballast, first grade, existing railways (grading "
                          "table number not seen). Band read from secondary pages quoting it "
                          "(kxting.com/article/20230117/6809731.html and one other), not from the standard's text.",
                          {25, 35.5, 45, 56, 63}, {0, 25, 55, 92, 100}, {5, 40, 75, 97, 100}));
  return out;
}

} // namespace

const std::vector<NamedGradation> &standard_gradations() {
  static const std::vector<NamedGradation> tables = build();
  return tables;
}

const NamedGradation &standard_gradation(std::string_view name) {
  const std::vector<NamedGradation> &all = standard_gradations();
  for (const NamedGradation &g : all)
    if (g.name == name) return g;
  std::string names;
  for (const NamedGradation &g : all) {
    if (!names.empty()) names += ", ";
    names += g.name;
  }
  throw Error(fmt::format("no gradation \"{}\"; the shipped gradations are: {}", name, names));
}

Band band_from_string(std::string_view s) {
  if (s == "mid") return Band::Mid;
  if (s == "coarse") return Band::Coarse;
  if (s == "fine") return Band::Fine;
  throw Error(fmt::format("gradation band \"{}\": expected mid, coarse or fine", s));
}

Gradation band_curve(const NamedGradation &g, Band band) {
  if (band == Band::Mid) return g.table;
  Gradation out{g.table.sieve, band == Band::Coarse ? g.lower : g.upper};
  out.passing.front() = 0; // the coarse limit is 0 there already; the fine one as the mid-band's
  validate(out);
  return out;
}

} // namespace polydem::scenario
