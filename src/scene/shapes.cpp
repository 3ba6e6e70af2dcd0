// Tessellated shapes with unit normals and counter-clockwise outer faces (object space).
#include <shade/shade.hpp>

#include <algorithm>
#include <cmath>

namespace shade {
namespace {
constexpr float kTau = 6.28318530717958647692f;
constexpr float kPi = 3.14159265358979323846f;

void quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  // a b c d counter-clockwise
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}
}  // namespace

Mesh make_sphere(float radius, int slices, int stacks) {
  Mesh m;
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 2);
  for (int j = 0; j <= stacks; ++j) {
    const float v = float(j) / float(stacks);
    const float phi = v * kPi;  // from the north pole
    for (int i = 0; i <= slices; ++i) {
      const float theta = float(i % slices) / float(slices) * kTau;  // the seam closes exactly
      const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta));
      m.normals.push_back(n);
      m.positions.push_back(radius * n);
    }
  }
  const std::uint32_t row = std::uint32_t(slices + 1);
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = std::uint32_t(j) * row + std::uint32_t(i);
      const std::uint32_t b = a + row;
      // a (upper left), b (lower left), b+1, a+1: counter-clockwise seen from outside
      if (j != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (j != stacks - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  return m;
}

Mesh make_box(glm::vec3 h) {
  Mesh m;
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    // u x v = n, so (-u-v), (u-v), (u+v), (-u+v) run counter-clockwise seen from outside.
    const glm::vec3 a = std::fabs(n.y) < 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 u = glm::normalize(glm::cross(a, n));
    const glm::vec3 v = glm::cross(n, u);
    const std::uint32_t base = std::uint32_t(m.positions.size());
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const glm::vec2& c : corners) {
      m.positions.push_back((n + c.x * u + c.y * v) * h);
      m.normals.push_back(n);
    }
    quad(m, base, base + 1, base + 2, base + 3);
  }
  return m;
}

Mesh make_plane(float width, float depth, int divisions) {
  Mesh m;
  divisions = std::max(divisions, 1);
  for (int j = 0; j <= divisions; ++j)
    for (int i = 0; i <= divisions; ++i) {
      const float x = (float(i) / float(divisions) - 0.5f) * width;
      const float z = (0.5f - float(j) / float(divisions)) * depth;
      m.positions.push_back({x, 0.0f, z});
      m.normals.push_back({0.0f, 1.0f, 0.0f});
    }
  const std::uint32_t row = std::uint32_t(divisions + 1);
  for (int j = 0; j < divisions; ++j)
    for (int i = 0; i < divisions; ++i) {
      const std::uint32_t a = std::uint32_t(j) * row + std::uint32_t(i);
      // a at (x, z), a+1 at (x+dx, z), a+row at (x, z-dz): seen from +y, a, a+1, a+row+1 is
      // counter-clockwise when z points towards the viewer.
      quad(m, a, a + 1, a + row + 1, a + row);
    }
  return m;
}

Mesh make_torus(float R, float r, int major, int minor) {
  Mesh m;
  major = std::max(major, 3);
  minor = std::max(minor, 3);
  for (int j = 0; j <= major; ++j) {
    const float u = float(j % major) / float(major) * kTau;
    const glm::vec3 centre(R * std::cos(u), 0.0f, -R * std::sin(u));
    for (int i = 0; i <= minor; ++i) {
      const float v = float(i % minor) / float(minor) * kTau;
      const glm::vec3 n(std::cos(v) * std::cos(u), std::sin(v), -std::cos(v) * std::sin(u));
      m.normals.push_back(n);
      m.positions.push_back(centre + r * n);
    }
  }
  const std::uint32_t row = std::uint32_t(minor + 1);
  for (int j = 0; j < major; ++j)
    for (int i = 0; i < minor; ++i) {
      const std::uint32_t a = std::uint32_t(j) * row + std::uint32_t(i);
      quad(m, a, a + row, a + row + 1, a + 1);
    }
  return m;
}

Mesh make_cylinder(float radius, float height, int segments) {
  Mesh m;
  segments = std::max(segments, 3);
  const float h = height * 0.5f;
  for (int i = 0; i <= segments; ++i) {
    const float t = float(i % segments) / float(segments) * kTau;
    const glm::vec3 n(std::cos(t), 0.0f, -std::sin(t));
    m.positions.push_back(radius * n + glm::vec3(0, -h, 0));
    m.normals.push_back(n);
    m.positions.push_back(radius * n + glm::vec3(0, h, 0));
    m.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t a = std::uint32_t(2 * i);
    quad(m, a, a + 2, a + 3, a + 1);
  }
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap ? h : -h;
    const glm::vec3 n(0.0f, cap ? 1.0f : -1.0f, 0.0f);
    const std::uint32_t centre = std::uint32_t(m.positions.size());
    m.positions.push_back({0.0f, y, 0.0f});
    m.normals.push_back(n);
    for (int i = 0; i <= segments; ++i) {
      const float t = float(i % segments) / float(segments) * kTau;
      m.positions.push_back({radius * std::cos(t), y, -radius * std::sin(t)});
      m.normals.push_back(n);
    }
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = centre + 1 + std::uint32_t(i);
      if (cap)
        m.indices.insert(m.indices.end(), {centre, a, a + 1});
      else
        m.indices.insert(m.indices.end(), {centre, a + 1, a});
    }
  }
  return m;
}

}  // namespace shade
