#pragma once
// Where swish's own data (assets/, the example scenes) is: the one folder a
// scene's default assets come from. In order: SWISH_DATA_DIR, when set; the
// installed layout beside the running binary (bin/swish and
// share/swish/, as `cmake --install` puts them, wherever the prefix is
// moved); the source tree the binary was built from (a build folder's
// binary). A folder counts when it holds assets/.

#include <string>

namespace swish {

struct DataDir {
  std::string path;  // the folder holding assets/ (where it was looked for last, when not found)
  std::string how;   // where it came from, for messages: "SWISH_DATA_DIR=...", "beside the binary", ...
};

DataDir find_data_dir();

}  // namespace swish
