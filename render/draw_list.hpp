#pragma once
// What a frame shows, as plain data: the renderer draws this and nothing else
// (it never reads engine internals).

#include <Eigen/Core>
#include <vector>

namespace swish::render {

struct Camera {
  Eigen::Vector3f eye{8.0f, 6.0f, 8.0f}, target{2.0f, 1.0f, 2.0f}, up{0.0f, 1.0f, 0.0f};
  float fov_deg = 45.0f;  // vertical field of view
};

// A mesh drawn with a transform: a ball, a frame part, or one of the
// renderer's shapes (RenderAssets::shapes: a unit cube, a unit square, each
// mesh obstacle), by MeshInstance::shape.
enum class MeshKind { kBall, kCylinder, kShape };

// The textures a material can use.
enum class Texture { kNone, kBall };

// How a mesh's surface looks.
struct Material {
  Eigen::Vector3f tint{1.0f, 1.0f, 1.0f};  // sRGB; multiplies the texture, or is the colour
  Texture texture = Texture::kNone;
  float shininess = 64.0f;  // the highlight's Blinn-Phong exponent
};

struct MeshInstance {
  MeshKind mesh;
  Eigen::Matrix4f model;  // object to world
  Material material;
  // A body that moves apart from the net (a ball): its shadow gets a screen
  // rectangle of its own (render/shadow_rects.hpp).
  bool own_shadow_rect = false;
  int shape = -1;  // kShape: which
};

// A string of the net, drawn as a tube.
struct Segment {
  Eigen::Vector3f a, b;
  float radius;
  Eigen::Vector3f color;
};

// A knot of the net, drawn as a small sphere.
struct Knot {
  Eigen::Vector3f center;
  float radius;
  Eigen::Vector3f color;
  // A net's knot is drawn no larger than this (the strings' radius) while
  // the strings are under a pixel or so wide, so that it does not dot the
  // picture; 0 (a frame joint): never shrinks.
  float shrink_to = 0.0f;
};

struct DrawList {
  Camera camera;
  Eigen::Vector3f light_dir{-0.4f, 1.0f, -0.3f};  // towards the sun (normalised by the renderer)
  Eigen::Vector3f sky_top{0.35f, 0.55f, 0.85f}, sky_horizon{0.82f, 0.88f, 0.95f};
  float ground_y = -1.0f;
  float ground_tile_m = 1.0f;  // one texture repeat per this many metres
  std::vector<MeshInstance> meshes;
  std::vector<Segment> segments;
  std::vector<Knot> knots;
  // A box around everything that casts shadows, for fitting the shadow map.
  Eigen::Vector3f bounds_min{-1, -1, -1}, bounds_max{1, 1, 1};
};

}  // namespace swish::render
