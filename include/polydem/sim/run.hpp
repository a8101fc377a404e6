#pragma once
// `polydem run DECK [--set key=value]... [-o DIR]`: reads and checks the deck and builds the
// World before anything is written, then runs it, printing (and logging to DIR/log.txt) a
// banner, thermo lines and an end-of-run table of phase times, and writing DIR/series.h5 (at the
// deck's cadence, flushed each time) and DIR/final.h5 (docs/output.md).

#include <iosfwd>
#include <string>
#include <vector>

#include "polydem/parallel/comm.hpp"

namespace polydem::sim {

struct RunOptions {
  std::string deck;
  std::vector<std::string> overrides;
  std::string out_dir; ///< empty: out/<deck name without extension>
  std::string version; ///< "polydem X.Y.Z (git hash)" for the banner
  std::string packing; ///< a ballast deck's packing.h5 (empty: pack first)
  parallel::Comm comm; ///< the ranks the run is shared among (serial by default); rank 0 writes the files
};

/// 0 when the run completed; 2 when it became unstable (the diagnostic is printed and logged,
/// the series written so far is kept, no final.h5). Bad input throws polydem::Error, writing nothing.
int run_deck(const RunOptions &opt, std::ostream &console);

} // namespace polydem::sim
