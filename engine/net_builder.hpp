#pragma once
// Nets built from scene parameters: a box of faces (the reference basket, the
// goal net) or a flat rectangular net (hammock, cloth), with structural, shear
// and bending springs and the frame capsules along their pinned edges.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/model.hpp"

namespace swish {

// What a spring kind is made of; a kind that is not enabled gets no springs.
struct SpringParams {
  bool enabled = true;
  double stiffness_n_m = 2500.0;
  double damper_n_s_m = 50.0;
};

enum class NetShape { kBox, kFlat };

struct NetSpec {
  NetShape shape = NetShape::kBox;
  // Box: origin ("init position"); grid point (i,j,k) sits at
  //   origin + (idx - N/2) * size / (N - 1) per axis (integer N/2, as the reference).
  // Flat: the net's centre; it lies in the x-z plane at origin.y.
  Eigen::Vector3d origin_m{2.0, 1.0, 2.0};
  Eigen::Vector3d size_m{2.0, 3.0, 2.0};  // flat: x and z extents are used
  std::array<int, 3> points{10, 15, 10};  // grid points per axis; flat: x and z used
  // Box faces present: "x-", "x+", "y-", "y+", "z-", "z+".
  std::vector<std::string> faces{"x-", "x+", "z-", "z+", "y-"};
  // Pinned sets. Box: "top_rim", "vertical_edges", "edges". Flat: "corners",
  // "border", "edge_x-", "edge_x+", "edge_z-", "edge_z+", "corner_x-z-",
  // "corner_x-z+", "corner_x+z-", "corner_x+z+".
  std::vector<std::string> pins{"top_rim", "vertical_edges"};
  double particle_mass_kg = 0.2;  // used when total_mass_kg <= 0
  double total_mass_kg = 0.0;     // if > 0, shared equally by all particles
  std::array<SpringParams, kSpringKinds> springs;
  double frame_radius_m = 0.05;        // 0: no frame capsules
  double frame_leg_extension_m = 0.5;  // box: vertical frame edges extended downwards
  bool frame_legs = true;              // flat: a leg from each end of the frame's bars down to legs_to_y_m
  double legs_to_y_m = -1.0;           // where flat nets' legs end: the ground (the loader sets it)
};

struct NetGeometry {
  Eigen::Matrix3Xd x;                // positions (3 x n), m
  Eigen::VectorXd mass_kg;           // (n)
  std::vector<std::uint8_t> pinned;  // (n)
  std::array<SpringSet, kSpringKinds> springs;
  std::vector<Capsule> capsules;
  std::vector<std::array<std::int32_t, 3>> cells;  // two triangles per grid cell
};

// How big a net a spec makes, computed without building it (64-bit, so that
// no grid overflows): knots exactly, springs and cell triangles as upper
// bounds, and the rows of a box net's id table.
struct NetCounts {
  std::int64_t knots = 0, springs = 0, cells = 0, index_rows = 0;
};
NetCounts count_net(const NetSpec& spec);

// Throws std::invalid_argument naming the offending field on bad specs.
NetGeometry build_net(const NetSpec& spec);

// The names build_net accepts for spec.pins, by shape.
const std::vector<std::string>& pin_names(NetShape shape);
const std::vector<std::string>& face_names();

}  // namespace swish
