#pragma once
// A triangle mesh as plain arrays.

#include <cstdint>
#include <vector>

namespace swish::render {

struct Mesh {
  std::vector<float> position;       // (n_vertices x 3)
  std::vector<float> normal;         // (n_vertices x 3)
  std::vector<float> uv;             // (n_vertices x 2)
  std::vector<std::uint32_t> index;  // (n_triangles x 3)
  std::size_t vertices() const { return position.size() / 3; }
};

}  // namespace swish::render
