// The guard in front of toml++: it refuses what toml++ 3.3.0 mishandles and
// passes every valid document.

#include "scene/toml_guard.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace swish {
namespace {

TEST(TomlGuard, PassesValidTomlWithTextInStringsAndComments) {
  for (const char* ok : {"a = 1\n", "# K\xc3\xb6rbe\n[net]\nx = \"B\xc3\xa4lle\" # \xc2\xb0\n",
                         "s = '''\nmulti \xc3\xa9\n[not a header]\n'''\n", "a = [\n  [1, 2],\n  [3],\n]\n",
                         "t = { a = \"\xc3\xa9\", b = [1] }\n", "[\"k\xc3\xa9y\".sub]\nv = 1\n", "[[arr]] # c\nx = 1\n",
                         "e = \"esc \\\" \xc3\xa9\"\n", "q = \"\"\"a \"\" b\"\"\"\n"}) {
    EXPECT_FALSE(toml_guard(ok)) << ok;
  }
  for (const char* name : {"basket", "cloth", "goal_net", "hammock", "peer_net", "swing"}) {
    std::ifstream in(std::string(SWISH_SOURCE_DIR) + "/scenes/" + name + ".toml");
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_FALSE(toml_guard(s.str())) << name;
  }
}

TEST(TomlGuard, RefusesNonAsciiOutsideStringsWithItsPlace) {
  const auto e = toml_guard("a = 1\nx = 2.\xc3\xa9\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line, 2);
  EXPECT_EQ(e->column, 7);
  for (const char* bad : {"x = 1\xc2\xa1", "x = true\xd2\x99", "k\xc3\xa9 = 1", "[a]\xc3\xa9\n", "[a\xc3\xa9]\n",
                          "a = [1,\n \xc3\xa9]\n"})
    EXPECT_TRUE(toml_guard(bad)) << bad;
}

TEST(TomlGuard, RefusesAHeaderThatDoesNotCloseOnItsLine) {
  for (const char* bad : {"a = 1\n[\nb]\n", "[[\nb]]\n", "[a.\nb]\n", "[ # c\nb]\n", "[a"}) {
    const auto e = toml_guard(bad);
    ASSERT_TRUE(e) << bad;
    EXPECT_NE(e->message.find("header"), std::string::npos);
  }
}

}  // namespace
}  // namespace swish
