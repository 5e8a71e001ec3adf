#include "viewer/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "approx/analysis/normals_curvature.h"
#include "approx/mesh/bounding_box.h"

namespace meshpro::viewer {

namespace {
const char* const kSurfaceVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
uniform mat4 model_view;
uniform mat4 projection;
out vec3 eye_position;
out vec3 eye_normal;
out vec3 vertex_colour;
void main() {
  vec4 p = model_view * vec4(position, 1.0);
  eye_position = p.xyz;
  eye_normal = mat3(model_view) * normal;
  vertex_colour = colour;
  gl_Position = projection * p;
}
)";

// Two directional lights fixed to the eye, as the original viewer's: a key light from the upper
// right front and a weaker fill from the lower left back. Back faces (seen through holes) are
// tinted so the inside of an open mesh is recognisable.
const char* const kSurfaceFragmentShader = R"(#version 330 core
in vec3 eye_position;
in vec3 eye_normal;
in vec3 vertex_colour;
uniform bool smooth_shading;
uniform bool per_vertex_colour;
uniform vec3 base_colour;
out vec4 fragment;
void main() {
  vec3 n = smooth_shading ? normalize(eye_normal) : normalize(cross(dFdx(eye_position), dFdy(eye_position)));
  vec3 to_eye = normalize(-eye_position);
  if (dot(n, to_eye) < 0.0) n = -n;
  vec3 albedo = per_vertex_colour ? vertex_colour : base_colour;
  if (!gl_FrontFacing && !per_vertex_colour) albedo = vec3(0.75, 0.55, 0.35);
  vec3 key = normalize(vec3(3.0, 4.0, 5.0)), fill = normalize(vec3(-3.0, -2.0, -3.0));
  float diffuse = 0.75 * max(dot(n, key), 0.0) + 0.35 * max(dot(n, fill), 0.0);
  float specular = 0.25 * pow(max(dot(reflect(-key, n), to_eye), 0.0), 24.0);
  fragment = vec4(albedo * (0.22 + diffuse) + vec3(specular), 1.0);
}
)";

const char* const kLineVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model_view;
uniform mat4 projection;
uniform float point_size;
void main() {
  gl_Position = projection * (model_view * vec4(position, 1.0));
  gl_PointSize = point_size;
}
)";

const char* const kLineFragmentShader = R"(#version 330 core
uniform vec3 colour;
out vec4 fragment;
void main() { fragment = vec4(colour, 1.0); }
)";

unsigned compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader does not compile: ") + log);
  }
  return shader;
}

unsigned link(const char* vertex_source, const char* fragment_source) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source), fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shaders do not link: ") + log);
  }
  return program;
}

void set_matrix(unsigned program, const char* name, const Mat4& m) {
  const auto f = m.as_floats();
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, f.data());
}

void set_colour(unsigned program, const char* name, float r, float g, float b) {
  glUniform3f(glGetUniformLocation(program, name), r, g, b);
}

Mat4 translation(const Vec3& t) {
  Mat4 m = Mat4::identity();
  m.m[12] = t.x, m.m[13] = t.y, m.m[14] = t.z;
  return m;
}

void push(std::vector<float>& out, const Vec3& p) {
  out.push_back(static_cast<float>(p.x));
  out.push_back(static_cast<float>(p.y));
  out.push_back(static_cast<float>(p.z));
}
}  // namespace

Renderer::Renderer() {
  surface_program_ = link(kSurfaceVertexShader, kSurfaceFragmentShader);
  line_program_ = link(kLineVertexShader, kLineFragmentShader);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertex_buffer_);
  glGenBuffers(1, &triangle_buffer_);
  glGenBuffers(1, &edge_buffer_);
  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  for (GLuint attribute = 0; attribute < 3; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                          reinterpret_cast<void*>(3 * attribute * sizeof(float)));
  }
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  const GLuint buffers[] = {vertex_buffer_, triangle_buffer_, edge_buffer_, line_buffer_};
  glDeleteBuffers(4, buffers);
  const GLuint arrays[] = {vao_, line_vao_};
  glDeleteVertexArrays(2, arrays);
  glDeleteProgram(surface_program_);
  glDeleteProgram(line_program_);
}

void Renderer::upload(const Mesh& mesh, double crease_degrees) {
  const BoundingBox box = bounding_box(mesh);
  origin_ = box.empty ? Vec3{} : (box.min + box.max) * 0.5;
  vertex_normals_ = vertex_normals(mesh);
  curvature_ = curvature_colours(vertex_gaussian_curvature(mesh));
  // Render vertices: the mesh's, then copies of the vertices on sharp edges (one per extra group of
  // faces), so edges and points index the first ones as mesh vertices.
  const ShadingNormals shading = shading_normals(mesh, crease_degrees);
  std::vector<float> vertices;
  vertices.reserve(9 * shading.normals.size());
  for (size_t r = 0; r < shading.normals.size(); ++r) {
    const Index v = shading.mesh_vertex[r];
    push(vertices, mesh.position(v) - origin_);
    push(vertices, shading.normals[r]);
    const Rgb& c = curvature_.colours[v];
    vertices.insert(vertices.end(), c.begin(), c.end());
  }
  std::vector<GLuint> triangles, edges;
  triangles.reserve(3 * mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    // The same fan as Mesh::for_each_fan_triangle, by corners.
    const Index h0 = mesh.face_halfedge(f);
    for (Index h = mesh.next(h0); mesh.next(h) != h0; h = mesh.next(h))
      triangles.insert(triangles.end(), {shading.corner[h0], shading.corner[h], shading.corner[mesh.next(h)]});
  }
  edges.reserve(2 * mesh.num_edges());
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    edges.insert(edges.end(), {mesh.from_vertex(h), mesh.to_vertex(h)});
  }
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangle_buffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(GLuint)), triangles.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_buffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(GLuint)), edges.data(),
               GL_STATIC_DRAW);
  triangle_indices_ = triangles.size();
  edge_indices_ = edges.size();
}

void Renderer::upload_normals(const Mesh& mesh) {
  // Each normal is drawn as long as its vertex's average edge length (the spec's rule).
  const std::vector<double> lengths = vertex_average_edge_lengths(mesh);
  normal_lines_.clear();
  normal_lines_.reserve(6 * mesh.num_vertices());
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    const Vec3 p = mesh.position(v) - origin_;
    push(normal_lines_, p);
    push(normal_lines_, p + vertex_normals_[v] * lengths[v]);
  }
}

void Renderer::draw(const Session& session, const Controls& controls, int width, int height) {
  const Mesh& mesh = session.mesh();
  const DisplayOptions& show = controls.display;
  if (uploaded_generation_ != session.generation() || uploaded_crease_degrees_ != show.crease_degrees) {
    upload(mesh, show.crease_degrees);
    uploaded_generation_ = session.generation();
    uploaded_crease_degrees_ = show.crease_degrees;
  }
  glViewport(0, 0, width, height);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const Mat4 model_view = controls.camera.view() * translation(origin_);
  const Mat4 projection = controls.camera.projection(height > 0 ? static_cast<double>(width) / height : 1);

  if (show.faces && triangle_indices_ > 0) {
    glUseProgram(surface_program_);
    set_matrix(surface_program_, "model_view", model_view);
    set_matrix(surface_program_, "projection", projection);
    glUniform1i(glGetUniformLocation(surface_program_, "smooth_shading"), show.smooth);
    glUniform1i(glGetUniformLocation(surface_program_, "per_vertex_colour"), show.curvature);
    set_colour(surface_program_, "base_colour", 0.62f, 0.68f, 0.78f);
    // Faces sit slightly behind, so edges and the pick drawn at the same depth stay visible.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangle_indices_), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  glUseProgram(line_program_);
  set_matrix(line_program_, "model_view", model_view);
  set_matrix(line_program_, "projection", projection);
  glUniform1f(glGetUniformLocation(line_program_, "point_size"), 4.0f);
  glEnable(GL_PROGRAM_POINT_SIZE);
  // The surface's VAO also feeds the line shader: attribute 0 is the position.
  glBindVertexArray(vao_);
  if (show.edges && edge_indices_ > 0) {
    set_colour(line_program_, "colour", 0.05f, 0.05f, 0.08f);
    if (!show.faces) set_colour(line_program_, "colour", 0.85f, 0.85f, 0.9f);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_buffer_);
    glDrawElements(GL_LINES, static_cast<GLsizei>(edge_indices_), GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangle_buffer_);
  }
  if (show.vertices && mesh.num_vertices() > 0) {
    set_colour(line_program_, "colour", 0.95f, 0.85f, 0.2f);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(mesh.num_vertices()));
  }

  // Streamed lines: normals, the bounding box, the picked face's outline.
  std::vector<float> lines;
  const auto draw_lines = [&](const std::vector<float>& data, GLenum mode, float r, float g, float b) {
    if (data.empty()) return;
    glBindVertexArray(line_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    set_colour(line_program_, "colour", r, g, b);
    glDrawArrays(mode, 0, static_cast<GLsizei>(data.size() / 3));
  };
  if (show.normals) {
    if (normals_generation_ != session.generation()) {
      upload_normals(mesh);
      normals_generation_ = session.generation();
    }
    draw_lines(normal_lines_, GL_LINES, 0.3f, 0.9f, 0.4f);
  }
  if (show.bounding_box && !mesh.empty()) {
    const BoundingBox box = bounding_box(mesh);
    for (int axis = 0; axis < 3; ++axis)
      for (int corner = 0; corner < 4; ++corner) {
        // The 4 box edges along `axis`, at the 4 combinations of the other two coordinates.
        Vec3 a = box.min, b = box.min;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        a[u] = b[u] = (corner & 1) ? box.max[u] : box.min[u];
        a[w] = b[w] = (corner & 2) ? box.max[w] : box.min[w];
        b[axis] = box.max[axis];
        push(lines, a - origin_);
        push(lines, b - origin_);
      }
    draw_lines(lines, GL_LINES, 0.9f, 0.6f, 0.2f);
  }
  if (show.show_pick && controls.pick && controls.pick->face < mesh.num_faces()) {
    std::vector<float> fill;
    mesh.for_each_fan_triangle(controls.pick->face, [&](Index a, Index b, Index c) {
      for (const Index v : {a, b, c}) push(fill, mesh.position(v) - origin_);
    });
    glDepthFunc(GL_LEQUAL);
    draw_lines(fill, GL_TRIANGLES, 1.0f, 0.25f, 0.6f);
    lines.clear();
    push(lines, controls.pick->point - origin_);
    glUniform1f(glGetUniformLocation(line_program_, "point_size"), 8.0f);
    draw_lines(lines, GL_POINTS, 1.0f, 1.0f, 0.3f);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

std::vector<Renderer::Label> Renderer::visible_vertex_labels(const Session& session, const Controls& controls,
                                                             size_t limit) const {
  const Mesh& mesh = session.mesh();
  std::vector<Label> labels;
  const int width = controls.width(), height = controls.height();
  const Mat4 view = controls.camera.view();
  const Mat4 projection = controls.camera.projection(height > 0 ? static_cast<double>(width) / height : 1);
  const Vec3 eye = controls.camera.eye();
  const bool have_normals = vertex_normals_.size() == mesh.num_vertices();
  for (Index v = 0; v < mesh.num_vertices() && labels.size() < limit; ++v) {
    const Vec3& p = mesh.position(v);
    if (have_normals && dot(vertex_normals_[v], eye - p) <= 0) continue;  // faces away
    const Vec3 e = view.transform_point(p);
    if (e.z >= 0) continue;  // behind the eye
    const double clip_x = projection.at(0, 0) * e.x, clip_y = projection.at(1, 1) * e.y, w = -e.z;
    const double x = (clip_x / w * 0.5 + 0.5) * width, y = (0.5 - clip_y / w * 0.5) * height;
    if (x < 0 || y < 0 || x >= width || y >= height) continue;
    labels.push_back({static_cast<float>(x), static_cast<float>(y), v});
  }
  return labels;
}

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height) {
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &colour_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the offscreen framebuffer is incomplete (OpenGL status " + std::to_string(status) + ")");
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteFramebuffers(1, &framebuffer_);
  const GLuint buffers[] = {colour_, depth_};
  glDeleteRenderbuffers(2, buffers);
}

void OffscreenTarget::bind() { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_); }

std::vector<uint8_t> OffscreenTarget::read() {
  std::vector<uint8_t> pixels = read_pixels(width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return pixels;
}

std::vector<uint8_t> read_pixels(int width, int height) {
  std::vector<uint8_t> rows(static_cast<size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  // OpenGL reads bottom row first; images are written top row first.
  std::vector<uint8_t> flipped(rows.size());
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(rows.begin() + static_cast<long>(y * stride), stride,
                flipped.begin() + static_cast<long>((height - 1 - y) * stride));
  return flipped;
}

}  // namespace meshpro::viewer
