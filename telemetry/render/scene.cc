#include "telemetry/render/scene.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "telemetry/render/gl_context.h"

namespace telemetry {
namespace {

const char* kLitVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 nrm;
uniform mat4 mvp;
uniform mat4 model;
uniform mat3 normal_matrix;
out vec3 n_world;
out vec3 p_world;
void main() {
  n_world = normal_matrix * nrm;
  p_world = (model * vec4(pos, 1.0)).xyz;
  gl_Position = mvp * vec4(pos, 1.0);
})";

// Sun and sky light, a little specular; unlit: the colour as it is (shadows, decals).
const char* kLitFs = R"(#version 330 core
in vec3 n_world;
in vec3 p_world;
uniform vec4 color;
uniform vec3 sun;      // towards the sun
uniform vec3 eye;
uniform int lit;
out vec4 frag;
void main() {
  if (lit == 0) { frag = color; return; }
  vec3 n = normalize(n_world);
  vec3 v = normalize(eye - p_world);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, sun), 0.0);
  float sky = 0.5 + 0.5 * n.z;
  float spec = pow(max(dot(n, normalize(sun + v)), 0.0), 32.0);
  vec3 c = color.rgb * (0.28 + 0.22 * sky + 0.62 * diffuse) + vec3(0.18 * spec);
  frag = vec4(c, color.a);
})";

// The background in one full-screen pass (a full-screen layer costs as much as the rest of
// the frame on a CPU rasteriser): each pixel's ray through the camera model either meets the
// ground, 0.5 m checkers with a line every metre fading into the haze, or the sky's gradient.
const char* kBackgroundVs = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(p, 1.0, 1.0);
})";

// gl_FragCoord is the image pixel (u, v): the image is drawn with its top row first
const char* kBackgroundFs = R"(#version 330 core
uniform vec3 eye;
uniform mat3 rot;       // camera (optical) frame in the world
uniform vec3 intrinsics;  // focal length, width / 2, height / 2 [px]
out vec4 frag;
const vec3 haze_color = vec3(0.86, 0.90, 0.95);
void main() {
  vec3 ray = rot * vec3((gl_FragCoord.x - intrinsics.y) / intrinsics.x, (gl_FragCoord.y - intrinsics.z) / intrinsics.x, 1.0);
  ray = normalize(ray);
  if (ray.z > -1e-4 || eye.z <= 0.0) {
    frag = vec4(mix(haze_color, vec3(0.42, 0.62, 0.88), clamp(ray.z * 2.5, 0.0, 1.0)), 1.0);
    return;
  }
  float dist = -eye.z / ray.z;
  vec3 p = eye + dist * ray;
  vec2 xy = p.xy;
  vec2 c = floor(xy / 0.5);
  float checker = mod(c.x + c.y, 2.0);
  vec3 col = mix(vec3(0.78, 0.78, 0.76), vec3(0.70, 0.70, 0.68), checker);
  vec2 w = fwidth(xy);
  vec2 g = abs(fract(xy + 0.5) - 0.5) / max(w, vec2(1e-4));
  float line = 1.0 - clamp(min(g.x, g.y) - 0.5, 0.0, 1.0);
  col = mix(col, vec3(0.45, 0.45, 0.45), line * 0.8 * clamp(1.0 - max(w.x, w.y) * 4.0, 0.0, 1.0));
  float haze = clamp((dist - 12.0) / 40.0, 0.0, 1.0);
  frag = vec4(mix(col, haze_color, haze), 1.0);
})";

unsigned compile(GLenum type, const char* src) {
  const unsigned s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("render: shader: ") + log);
  }
  return s;
}

unsigned program(const char* vs, const char* fs) {
  const unsigned p = glCreateProgram();
  const unsigned v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw RenderError("render: shader program does not link");
  return p;
}

void triangle(MeshData& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
              const Eigen::Vector3f& na, const Eigen::Vector3f& nb, const Eigen::Vector3f& nc) {
  for (const auto* v : {&a, &na, &b, &nb, &c, &nc}) m.vertices.insert(m.vertices.end(), v->data(), v->data() + 3);
}

MeshData unitBox() {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = side;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f, v = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f;
      const Eigen::Vector3f c = n * 0.5f;
      triangle(m, c - u - v, c + u - v, c + u + v, n, n, n);
      triangle(m, c - u - v, c + u + v, c - u + v, n, n, n);
    }
  return m;
}

MeshData unitCylinder(int segments = 24) {
  MeshData m;
  const Eigen::Vector3f up(0, 0, 1), down(0, 0, -1);
  for (int k = 0; k < segments; ++k) {
    const float a0 = 2.0f * M_PI * k / segments, a1 = 2.0f * M_PI * (k + 1) / segments;
    const Eigen::Vector3f r0(std::cos(a0), std::sin(a0), 0), r1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3f t(0, 0, 0.5f);
    triangle(m, r0 - t, r1 - t, r1 + t, r0, r1, r1);
    triangle(m, r0 - t, r1 + t, r0 + t, r0, r1, r0);
    triangle(m, t, r0 + t, r1 + t, up, up, up);
    triangle(m, -t, r1 - t, r0 - t, down, down, down);
  }
  return m;
}

MeshData unitSphere(int rings = 12, int segments = 24) {
  MeshData m;
  auto at = [&](int i, int j) {
    const float th = M_PI * i / rings, ph = 2.0f * M_PI * j / segments;
    return Eigen::Vector3f(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const Eigen::Vector3f a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      triangle(m, a, b, c, a, b, c);
      triangle(m, a, c, d, a, c, d);
    }
  return m;
}

// Towards the sun, and the planar shadow it casts: every point pushed along the rays onto
// z = 1 mm (above the ground, so that it does not fight it for depth).
const Eigen::Vector3f kSun = Eigen::Vector3f(-0.35f, 0.45f, 1.0f).normalized();

Eigen::Matrix4d shadowProjection() {
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d L = -kSun.cast<double>();  // the rays' direction
  S.block<3, 1>(0, 2) -= L / L.z();
  S(2, 2) = 0.0;
  S(2, 3) = 0.001;
  return S;
}

}  // namespace

SceneRenderer::SceneRenderer() : shadow_(shadowProjection()) {
  lit_ = program(kLitVs, kLitFs);
  background_ = program(kBackgroundVs, kBackgroundFs);
  // the uniforms' locations, once
  for (auto [loc, name] : {std::pair{&u_.mvp, "mvp"}, {&u_.model, "model"}, {&u_.normal_matrix, "normal_matrix"},
                           {&u_.color, "color"}, {&u_.lit, "lit"}, {&u_.sun, "sun"}, {&u_.eye, "eye"}})
    *loc = glGetUniformLocation(lit_, name);
  for (auto [loc, name] : {std::pair{&u_.bg_eye, "eye"}, {&u_.bg_rot, "rot"}, {&u_.bg_intrinsics, "intrinsics"}})
    *loc = glGetUniformLocation(background_, name);
  glGenVertexArrays(1, &empty_vao_);
  shapes_.push_back(upload(unitBox()));
  shapes_.push_back(upload(unitCylinder()));
  shapes_.push_back(upload(unitSphere()));
}

SceneRenderer::~SceneRenderer() {
  for (const Gpu& g : shapes_) {
    glDeleteBuffers(1, &g.vbo);
    glDeleteVertexArrays(1, &g.vao);
  }
  glDeleteVertexArrays(1, &empty_vao_);
  for (unsigned p : {lit_, background_}) glDeleteProgram(p);
}

SceneRenderer::Gpu SceneRenderer::upload(const MeshData& m) {
  Gpu g;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, m.vertices.size() * sizeof(float), m.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  g.count = static_cast<int>(m.vertices.size() / 6);
  return g;
}

int SceneRenderer::addMesh(const MeshData& mesh) {
  // shapes_: box, cylinder, sphere, then the meshes
  shapes_.push_back(upload(mesh));
  return static_cast<int>(shapes_.size()) - 1;
}

void SceneRenderer::drawItem(const SceneItem& it, const Eigen::Matrix4f& viewproj, const Eigen::Matrix4d& extra,
                             bool lit) {
  Eigen::Matrix4d model = it.pose.matrix();
  model.block<3, 3>(0, 0) = model.block<3, 3>(0, 0) * it.scale.asDiagonal();
  model = extra * model;
  const Eigen::Matrix4f mf = model.cast<float>();
  const Eigen::Matrix4f mvp = viewproj * mf;
  glUniformMatrix4fv(u_.mvp, 1, GL_FALSE, mvp.data());
  glUniformMatrix4fv(u_.model, 1, GL_FALSE, mf.data());
  glUniform1i(u_.lit, lit ? 1 : 0);
  if (lit) {  // (an unlit shadow's projection is singular: no normals)
    const Eigen::Matrix3f nm = model.block<3, 3>(0, 0).inverse().transpose().cast<float>();
    glUniformMatrix3fv(u_.normal_matrix, 1, GL_FALSE, nm.data());
    glUniform4fv(u_.color, 1, it.rgba.data());
  }
  const Gpu& g = shapes_[it.shape];
  glBindVertexArray(g.vao);
  glDrawArrays(GL_TRIANGLES, 0, g.count);
}

void SceneRenderer::draw(const PinholeCamera& cam, const std::vector<SceneItem>& flat,
                         const std::vector<SceneItem>& solid) {
  const Eigen::Matrix4f viewproj = cam.projectionMatrix() * cam.viewMatrix();
  const Eigen::Vector3f eye = cam.pose.translation().cast<float>();
  glDisable(GL_CULL_FACE);
  glClearStencil(0);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);  // the background covers every pixel
  // sky and ground, beneath everything: nothing is below the ground, so it needs no depth
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glUseProgram(background_);
  glUniform3fv(u_.bg_eye, 1, eye.data());
  const Eigen::Matrix3f rot = cam.pose.linear().cast<float>();
  glUniformMatrix3fv(u_.bg_rot, 1, GL_FALSE, rot.data());
  glUniform3f(u_.bg_intrinsics, cam.focal(), 0.5f * cam.width, 0.5f * cam.height);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);

  glUseProgram(lit_);
  glUniform3fv(u_.sun, 1, kSun.data());
  glUniform3fv(u_.eye, 1, eye.data());
  // footprints and shadows lie on the ground, blended, without writing depth
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const SceneItem& it : flat) drawItem(it, viewproj, Eigen::Matrix4d::Identity(), true);
  // the planar shadow, each pixel darkened once (stencil)
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  const Eigen::Vector4f shade(0.0f, 0.0f, 0.05f, 0.30f);
  glUniform4fv(u_.color, 1, shade.data());
  for (const SceneItem& it : solid)
    if (it.shadow) drawItem(it, viewproj, shadow_, false);
  glDisable(GL_STENCIL_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  for (const SceneItem& it : solid) drawItem(it, viewproj, Eigen::Matrix4d::Identity(), true);
  glBindVertexArray(0);
}

}  // namespace telemetry
