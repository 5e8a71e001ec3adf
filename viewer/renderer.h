#pragma once
// Draws a mesh with OpenGL 3.3 core from vertex and index buffers, rebuilt only when the mesh
// changes, so a million faces stay interactive. Needs a current context (see window.h).
#include <array>
#include <cstdint>
#include <vector>

#include "viewer/controls.h"
#include "viewer/curvature_colours.h"

namespace meshpro::viewer {

inline constexpr std::array<float, 3> kBackground{0.11f, 0.11f, 0.13f};

class Renderer {
 public:
  Renderer();  // compiles the shaders; throws std::runtime_error with the compiler's log
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws into the bound framebuffer's (0, 0, width, height).
  void draw(const Session& session, const Controls& controls, int width, int height);
  // The curvature map of the mesh last drawn, for the legend (range 0 when none).
  const CurvatureColours& curvature() const { return curvature_; }
  // Screen position (pixels, y down) of each vertex last drawn and whether it faces the viewer,
  // for the vertex-id labels.
  struct Label {
    float x, y;
    Index vertex;
  };
  std::vector<Label> visible_vertex_labels(const Session& session, const Controls& controls, size_t limit) const;

 private:
  void upload(const Mesh& mesh, double crease_degrees);
  void upload_normals(const Mesh& mesh);
  unsigned surface_program_ = 0, line_program_ = 0;
  unsigned vao_ = 0, vertex_buffer_ = 0, triangle_buffer_ = 0, edge_buffer_ = 0;
  unsigned line_vao_ = 0, line_buffer_ = 0;  // normals, box and pick, streamed
  size_t triangle_indices_ = 0, edge_indices_ = 0;
  uint64_t uploaded_generation_ = 0;
  double uploaded_crease_degrees_ = -1;
  Vec3 origin_;  // the mesh's centre: positions are uploaded relative to it, as floats
  std::vector<float> normal_lines_;
  uint64_t normals_generation_ = 0;
  std::vector<Vec3> vertex_normals_;
  CurvatureColours curvature_;
};

// An offscreen framebuffer with depth, for images that must not depend on the window (its size,
// whether it is shown): bind, draw, read.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;
  void bind();                  // subsequent drawing goes here
  std::vector<uint8_t> read();  // and unbinds
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

// The bound framebuffer's pixels, top row first, RGB.
std::vector<uint8_t> read_pixels(int width, int height);

}  // namespace meshpro::viewer
