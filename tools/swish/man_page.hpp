#pragma once
// swish(1): the manual page, in roff, generated from the same option
// definitions as --help (`swish --man`; the build writes it as swish.1 and
// installs it under share/man/man1).

#include <CLI/CLI.hpp>
#include <string>

namespace swish::cli {

std::string man_page(const CLI::App& app, const std::string& version);

}  // namespace swish::cli
