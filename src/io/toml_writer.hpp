#pragma once
// A TOML writer for the resolved deck that prints every float in its shortest exact form
// (0.2, not toml++'s 0.20000000000000001): values and sub-tables in toml++'s key order, arrays
// of tables as [[name]]. Reading the text back gives the same tree (tested). Private to io.

#include <string>

#include <toml++/toml.h>

namespace polydem::io::detail {

std::string to_toml(const toml::table &root);

} // namespace polydem::io::detail
