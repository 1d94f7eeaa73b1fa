#pragma once
// Small text files: a child's complaint read back, tables and summaries
// written whole.

#include <string>

namespace swish::render {

// A file's text ("" if unreadable), trailing newlines dropped.
std::string read_text(const std::string& path);

// Writes `text` to "<path>.part" and renames it to `path`, so that a reader
// never sees half of it. Throws std::runtime_error naming the file.
void write_text_whole(const std::string& path, const std::string& text);

}  // namespace swish::render
