#pragma once
// The comparison's tables: one row per variant with its outcome and cost,
// as CSV (for scripts) and Markdown (printed, and beside the video).

#include <string>
#include <vector>

#include "tools/compare/results.hpp"

namespace swish::cli::compare {

// The summary tables: CSV and Markdown, each written whole.
// The CSV's last column, folder, is there only when the variants' frames
// were kept (--keep-frames): a temporary folder is gone when it is read.
void write_tables(const std::vector<Result>& results, const std::string& csv, const std::string& md, bool frames_kept);
std::string markdown_table(const std::vector<Result>& results);

}  // namespace swish::cli::compare
