#include "info_command.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/io/file_info.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::app {
namespace {

struct InfoArgs {
  std::string file;
  bool deck = false;
};

std::size_t line_count(const std::string &text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
         (!text.empty() && text.back() != '\n' ? 1 : 0);
}

void print_info(const io::FileInfo &info, const InfoArgs &args, std::ostream &out) {
  std::vector<std::pair<std::string, std::string>> lines{{"file", args.file},
                                                         {"format", fmt::format("{} ({})", info.format, info.kind)}};
  lines.insert(lines.end(), info.fields.begin(), info.fields.end());
  if (info.deck) {
    const std::size_t n = line_count(*info.deck);
    lines.emplace_back("deck", n == 0      ? std::string("(empty)")
                               : args.deck ? fmt::format("{} lines", n)
                                           : fmt::format("{} lines (--deck prints the resolved deck)", n));
  }
  lines.emplace_back("usable", info.usable ? "yes" : "no");
  std::size_t width = 0;
  for (const auto &kv : lines) width = std::max(width, kv.first.size());
  for (const auto &[key, value] : lines) out << fmt::format("{:<{}} {}\n", key + ":", width + 1, value);
  if (args.deck && info.deck) {
    out << "---- resolved deck ----\n" << *info.deck;
    if (!info.deck->empty() && info.deck->back() != '\n') out << '\n';
    out << "---- end of deck ----\n";
  }
}

/// Every rank reads the same file alike (collectively: one message from rank 0); rank 0 prints.
void run_info(const InfoArgs &args) {
  const io::FileInfo info = collectively([&] { return io::describe_file(args.file); });
  if (parallel::Comm::world().root()) print_info(info, args, std::cout);
  if (!info.usable) throw CollectiveError(fmt::format("{}: not usable: {}", args.file, info.problem));
}

} // namespace

void add_info_command(CLI::App &app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App *cmd = app.add_subcommand(
      "info", "What a polydem HDF5 file holds (checkpoint, packing, snapshot, series or final state)");
  cmd->add_option("file", args->file, "A polydem HDF5 file")->required();
  cmd->add_flag("--deck", args->deck, "Also print the resolved deck stored in the file");
  cmd->callback([args] { run_info(*args); });
}

} // namespace polydem::app
