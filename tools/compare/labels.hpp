#pragma once
// How settings and figures read on the tiles, in the tables and in folder
// names: "damper 150", "RK4", "ball spin off"; "12.5 ms per simulated s".

#include <string>
#include <utility>
#include <vector>

namespace swish::cli::compare {

// A key's last part without its unit ("net.structural.damper_n_s_m" ->
// "damper"); with parts 2, the part before it too ("structural damper").
std::string short_name(const std::string& key, int parts = 1);

// 2 when `key` reads with its owner on a tile: another of the `varied` keys
// has its short name, the scene file has the name in another section too
// ("structural stiffness", "balls restitution"), or it is an entry's
// ("throw 0 velocity"); else 1.
int label_parts(const std::string& key, const std::vector<std::string>& varied);

// A value without the quotes a TOML string carries.
std::string unquote(const std::string& v);

// How a setting reads on a tile: "RK4", "damper 150 N s/m", "ball spin off".
std::string describe(const std::string& key, const std::string& value, int parts);

// A folder-name-safe copy: letters, digits, '.' and '-' kept, others '_'.
std::string folder_part(const std::string& s);

// "key=value" -> {key, value}.
std::pair<std::string, std::string> split_set(const std::string& s);

// v with `decimals` decimals.
std::string fixed(double v, int decimals);

// "12.5 ms per simulated s".
std::string cost_text(double ms_per_s);

}  // namespace swish::cli::compare
