#pragma once
// Nets built from scene parameters, one builder per shape: a box of faces
// (the reference basket, the goal net), a flat rectangular net (hammock,
// cloth), a cylinder or cone (a hoop's net), a disc (a round trampoline) or
// a mesh (any net a user models), with structural, shear and bending
// springs, named knot sets to pin, pins by selector, and the frame's
// capsules along the pinned edges.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "engine/net_mesh.hpp"

namespace swish {

// What a spring kind is made of; a kind that is not enabled gets no springs.
struct SpringParams {
  bool enabled = true;
  double stiffness_n_m = 2500.0;
  double damper_n_s_m = 50.0;
};

enum class NetShape { kBox, kFlat, kCylinder, kDisc, kMesh };
// Scene-file name of a shape ("cylinder").
const char* net_shape_name(NetShape shape);

// How a disc's knots lie: in rings around its centre and spokes out from
// it, or a square grid clipped to the circle.
enum class DiscLayout { kRings, kGrid };

// Knots pinned besides the named sets: by index, inside an axis-aligned box,
// or the `count` knots nearest to a point (ties: the lower index).
struct PinSelector {
  enum class Kind { kKnots, kBox, kNearest };
  Kind kind = Kind::kKnots;
  std::vector<std::int32_t> knots;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // the box's corners
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int count = 1;
};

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
  // Cylinder: the top ring's centre; disc: its centre (in the x-z plane).
  // Cylinder: points[0] knots around, points[1] rings along; disc in rings:
  // points[0] rings, points[1] spokes; disc on a grid: points[0] across.
  double radius_m = 0.25;         // cylinder: the top ring's; disc: its radius
  double bottom_radius_m = 0.25;  // cylinder: the bottom ring's (0: a cone's tip)
  double length_m = 0.4;          // cylinder: from the top ring down to the bottom one
  bool closed_bottom = false;     // cylinder: rings inwards from the bottom close it
  DiscLayout disc_layout = DiscLayout::kRings;
  NetMesh mesh;                       // mesh: knots and faces, welded and placed (weld_mesh)
  std::string mesh_file;              // where they came from, for messages
  FlapKind flaps = FlapKind::kShear;  // a triangle pair's spring takes these constants
  // Pinned sets (pin_names: each shape's own).
  std::vector<std::string> pins{"top_rim", "vertical_edges"};
  std::vector<PinSelector> selectors;
  double particle_mass_kg = 0.2;  // used when total_mass_kg <= 0
  double total_mass_kg = 0.0;     // if > 0, shared equally by all particles
  std::array<SpringParams, kSpringKinds> springs;
  double frame_radius_m = 0.05;  // 0: no frame capsules
  // Which pinned edges get bars (frame_edge_names); empty: every one.
  std::vector<std::string> frame_edges;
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
  // The shape's named knot sets (those pins may name) and how many knots
  // each of spec.selectors took, in order; the rule each spring came by.
  KnotSets sets;
  std::vector<std::size_t> selected;
  std::size_t flaps = 0, grid_bends = 0;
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

// The names build_net accepts for spec.pins, by shape (a mesh's loops are
// loop_0, loop_1, ... beyond these: how many, its build says).
const std::vector<std::string>& pin_names(NetShape shape);
const std::vector<std::string>& face_names();
// The edges a frame may have bars along, by shape: a box's 12 ("x-y+": the
// edge along z at x's low end and y's high end), a flat net's 4 ("x-"), a
// woven net's pin sets (its loops' edges within the set).
std::vector<std::string> frame_edge_names(const NetSpec& spec);

}  // namespace swish
