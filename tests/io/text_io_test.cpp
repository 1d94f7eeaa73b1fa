// Files written whole: nothing under the name until commit, nothing at all
// when not committed, an older file replaced at once.

#include "io/text_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace swish::io {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("swish-text-io-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

TEST(WholeFile, HasNoNameUntilCommitted) {
  TempDir d;
  const std::string f = (d.path / "a.txt").string();
  {
    WholeFile w(f);
    w.write("half");
    EXPECT_EQ(d.entries(), 0u);  // unnamed while being written
    w.write(" and the rest\n");
    w.commit();
  }
  EXPECT_EQ(read_text(f), "half and the rest");
  EXPECT_EQ(d.entries(), 1u);
}

TEST(WholeFile, UncommittedLeavesNothingAndKeepsTheOldFile) {
  TempDir d;
  const std::string f = (d.path / "b.txt").string();
  write_text_whole(f, "good\n");
  {
    WholeFile w(f);
    w.write("a failed run's half");
  }
  EXPECT_EQ(read_text(f), "good");
  EXPECT_EQ(d.entries(), 1u);
  write_text_whole(f, "newer\n");
  EXPECT_EQ(read_text(f), "newer");
  EXPECT_EQ(d.entries(), 1u);
}

TEST(WholeFile, AFolderThatCannotTakeItIsAnErrorNamingThePath) {
  TempDir d;
  try {
    WholeFile w((d.path / "missing" / "c.txt").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/c.txt: cannot write"), std::string::npos) << e.what();
  }
  // A folder of that name: the rename fails, and nothing is left.
  fs::create_directories(d.path / "dir.txt" / "x");
  EXPECT_THROW(write_text_whole((d.path / "dir.txt").string(), "x"), std::runtime_error);
  EXPECT_EQ(d.entries(), 1u);
}

TEST(LastLines, SkipsRepeatsAndBlankLines) {
  EXPECT_EQ(last_lines("a\n\nb: why\n    Last message repeated 3 times\nError -- \n", 2), "b: why; Error");
  EXPECT_EQ(last_lines("", 2), "");
}

}  // namespace
}  // namespace swish::io
