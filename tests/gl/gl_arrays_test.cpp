// Client-array draws (glDrawArrays, glDrawElements) against the same vertices given one by one
// in glBegin/glEnd: GL 2.1 section 2.8 defines an array draw as that sequence of
// glArrayElement calls, so every pixel must match exactly, whatever the array types, strides,
// index types, primitive modes, shading models and enabled arrays. The array path reads float
// arrays in place and converts others once per vertex, so these cases cover both.
#include "gl_fixture.hpp"

#include <cmath>
#include <string>

namespace {

// A 5 x 5 grid of vertices over most of the viewport, with a z bump, leaning normals and
// changing colours, so that lighting, depth and interpolation differ from vertex to vertex.
struct Grid {
  static constexpr int kSide = 5, kCount = kSide * kSide;
  float position[kCount][4];
  float normal[kCount][3];
  float color[kCount][4];
  Grid() {
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) {
        const int k = j * kSide + i;
        const float x = -0.9f + 1.8f * float(i) / (kSide - 1), y = -0.9f + 1.8f * float(j) / (kSide - 1);
        position[k][0] = x;
        position[k][1] = y;
        position[k][2] = 0.3f * std::sin(3.0f * x) * std::cos(2.0f * y);
        position[k][3] = 1.0f;
        const float nx = 0.4f * x, ny = -0.3f * y, nz = 1.0f;
        const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
        normal[k][0] = nx / len;
        normal[k][1] = ny / len;
        normal[k][2] = nz / len;
        color[k][0] = float(i) / (kSide - 1);
        color[k][1] = float(j) / (kSide - 1);
        color[k][2] = 0.5f;
        color[k][3] = 1.0f;
      }
  }
};

// Element sequences over the grid for each mode: quads of the grid as each mode wants them.
std::vector<GLuint> elements_for(GLenum mode) {
  const int s = Grid::kSide;
  auto at = [s](int i, int j) { return GLuint(j * s + i); };
  std::vector<GLuint> e;
  switch (mode) {
    case GL_TRIANGLES:
      for (int j = 0; j + 1 < s; ++j)
        for (int i = 0; i + 1 < s; ++i) {
          // Alternate the diagonal so both windings of shared edges appear.
          e.insert(e.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      break;
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP:
      for (int i = 0; i < s; ++i) e.insert(e.end(), {at(i, 1), at(i, 2)});
      break;
    case GL_TRIANGLE_FAN:
    case GL_POLYGON:
      e = {at(2, 2), at(0, 0), at(2, 0), at(4, 0), at(4, 2), at(4, 4), at(2, 4)};
      break;
    case GL_QUADS:
      for (int j = 0; j + 1 < s; j += 2)
        for (int i = 0; i + 1 < s; ++i) e.insert(e.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      break;
    case GL_LINES:
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
    case GL_POINTS:
      for (int k = 0; k < Grid::kCount; k += 2) e.push_back(GLuint((k * 7) % Grid::kCount));
      break;
    default: break;
  }
  return e;
}

class GlArrays : public GlTest {
protected:
  void SetUp() override {
    GlTest::SetUp();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const GLfloat key[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    const GLfloat spot_position[4] = {0.2f, 0.1f, 1.5f, 1.0f};
    const GLfloat spot_direction[3] = {-0.1f, 0.0f, -1.0f};
    const GLfloat warm[4] = {1.0f, 0.7f, 0.4f, 1.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, spot_position);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot_direction);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 3.0f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.3f);
    const GLfloat white[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  }

  // The frame that glBegin(mode), then for each element glNormal/glColor/glVertex of the grid's
  // values (those enabled), then glEnd draws.
  std::vector<std::uint8_t> immediate(GLenum mode, const std::vector<GLuint>& elements, bool normals, bool colors) {
    clear();
    glBegin(mode);
    for (GLuint k : elements) {
      if (normals) glNormal3fv(grid_.normal[k]);
      if (colors) glColor4fv(grid_.color[k]);
      glVertex4fv(grid_.position[k]);
    }
    glEnd();
    glFinish();
    return pixels_;
  }

  void clear() {
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // Draws `elements` with glDrawElements in the index type given.
  void draw_elements(GLenum mode, const std::vector<GLuint>& elements, GLenum type) {
    std::vector<GLubyte> u8(elements.begin(), elements.end());
    std::vector<GLushort> u16(elements.begin(), elements.end());
    const void* p = type == GL_UNSIGNED_BYTE ? static_cast<const void*>(u8.data())
                    : type == GL_UNSIGNED_SHORT ? static_cast<const void*>(u16.data())
                                                : static_cast<const void*>(elements.data());
    glDrawElements(mode, GLsizei(elements.size()), type, p);
  }

  std::vector<std::uint8_t> elements_frame(GLenum mode, const std::vector<GLuint>& elements, GLenum type) {
    clear();
    draw_elements(mode, elements, type);
    glFinish();
    return pixels_;
  }

  Grid grid_;
};

const GLenum kModes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                         GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

TEST_F(GlArrays, EveryModeAndIndexTypeMatchesImmediateMode) {
  glVertexPointer(4, GL_FLOAT, 0, grid_.position);
  glNormalPointer(GL_FLOAT, 0, grid_.normal);
  glColorPointer(4, GL_FLOAT, 0, grid_.color);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnable(GL_COLOR_MATERIAL);
  for (GLenum shade : {GLenum(GL_FLAT), GLenum(GL_SMOOTH), GLenum(GL_PHONG_WIN)}) {
    glShadeModel(shade);
    for (GLenum mode : kModes) {
      const std::vector<GLuint> e = elements_for(mode);
      const std::vector<std::uint8_t> want = immediate(mode, e, true, true);
      for (GLenum type : {GLenum(GL_UNSIGNED_BYTE), GLenum(GL_UNSIGNED_SHORT), GLenum(GL_UNSIGNED_INT)})
        EXPECT_EQ(elements_frame(mode, e, type), want) << "mode 0x" << std::hex << mode << " type 0x" << type
                                                        << " shade model 0x" << shade;
    }
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlArrays, DrawArraysFromAnOffsetMatchesImmediateMode) {
  glVertexPointer(4, GL_FLOAT, 0, grid_.position);
  glNormalPointer(GL_FLOAT, 0, grid_.normal);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (GLenum mode : {GLenum(GL_TRIANGLES), GLenum(GL_TRIANGLE_STRIP), GLenum(GL_QUADS), GLenum(GL_LINE_LOOP)}) {
    const GLint first = 3;
    const GLsizei count = 20;
    std::vector<GLuint> e;
    for (GLint k = 0; k < count; ++k) e.push_back(GLuint(first + k));
    const std::vector<std::uint8_t> want = immediate(mode, e, true, false);
    clear();
    glDrawArrays(mode, first, count);
    glFinish();
    EXPECT_EQ(pixels_, want) << "mode 0x" << std::hex << mode;
  }
}

TEST_F(GlArrays, ConvertedAndStridedArraysMatchImmediateMode) {
  // Interleaved doubles for the vertex (stride 7 doubles: x y z w then 3 unused), normals as
  // normalized bytes, colours as unsigned bytes: each converted as GL 2.1 table 2.9 says. The
  // immediate reference is given the converted values, so both paths must agree exactly.
  struct Interleaved {
    GLdouble xyzw[4];
    GLdouble unused[3];
  };
  std::vector<Interleaved> v(Grid::kCount);
  std::vector<GLbyte> n(3 * Grid::kCount);
  std::vector<GLubyte> c(4 * Grid::kCount);
  for (int k = 0; k < Grid::kCount; ++k) {
    for (int i = 0; i < 4; ++i) v[std::size_t(k)].xyzw[i] = grid_.position[k][i];
    for (int i = 0; i < 3; ++i) {
      n[std::size_t(3 * k + i)] = GLbyte(std::lround(grid_.normal[k][i] * 127.0f));
      // (2c + 1) / 255, the byte-to-float mapping of GL 2.1 table 2.9.
      grid_.normal[k][i] = float((2.0 * n[std::size_t(3 * k + i)] + 1.0) / 255.0);
    }
    for (int i = 0; i < 4; ++i) {
      c[std::size_t(4 * k + i)] = GLubyte(std::lround(grid_.color[k][i] * 255.0f));
      grid_.color[k][i] = float(c[std::size_t(4 * k + i)] / 255.0);
    }
  }
  glVertexPointer(4, GL_DOUBLE, sizeof(Interleaved), v.data());
  glNormalPointer(GL_BYTE, 0, n.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnable(GL_COLOR_MATERIAL);
  for (GLenum mode : {GLenum(GL_TRIANGLES), GLenum(GL_QUAD_STRIP), GLenum(GL_LINES)}) {
    const std::vector<GLuint> e = elements_for(mode);
    const std::vector<std::uint8_t> want = immediate(mode, e, true, true);
    EXPECT_EQ(elements_frame(mode, e, GL_UNSIGNED_SHORT), want) << "mode 0x" << std::hex << mode;
  }
}

TEST_F(GlArrays, ThreeComponentFloatsInPlaceAndTwoComponentVertices) {
  // Tightly packed xyz floats (read in place) and interleaved xy floats (z = 0, w = 1).
  float xyz[Grid::kCount][3];
  float xy_pad[Grid::kCount][3];
  for (int k = 0; k < Grid::kCount; ++k) {
    for (int i = 0; i < 3; ++i) xyz[k][i] = grid_.position[k][i];
    xy_pad[k][0] = grid_.position[k][0];
    xy_pad[k][1] = grid_.position[k][1];
    xy_pad[k][2] = 99.0f;  // skipped by the stride
  }
  glNormalPointer(GL_FLOAT, 0, grid_.normal);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  const std::vector<GLuint> e = elements_for(GL_TRIANGLES);
  glVertexPointer(3, GL_FLOAT, 0, xyz);
  const std::vector<std::uint8_t> want3 = immediate(GL_TRIANGLES, e, true, false);
  EXPECT_EQ(elements_frame(GL_TRIANGLES, e, GL_UNSIGNED_INT), want3);
  for (int k = 0; k < Grid::kCount; ++k) grid_.position[k][2] = 0.0f;
  glVertexPointer(2, GL_FLOAT, 3 * sizeof(float), xy_pad);
  const std::vector<std::uint8_t> want2 = immediate(GL_TRIANGLES, e, true, false);
  EXPECT_EQ(elements_frame(GL_TRIANGLES, e, GL_UNSIGNED_INT), want2);
  EXPECT_NE(want2, want3) << "the two meshes differ in z, so their shading must too";
}

TEST_F(GlArrays, DisabledArraysTakeTheCurrentNormalAndColour) {
  glVertexPointer(4, GL_FLOAT, 0, grid_.position);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnable(GL_COLOR_MATERIAL);
  const std::vector<GLuint> e = elements_for(GL_TRIANGLES);
  glNormal3f(0.3f, 0.2f, 0.93f);
  glColor4f(0.9f, 0.4f, 0.1f, 1.0f);
  const std::vector<std::uint8_t> want = immediate(GL_TRIANGLES, e, false, false);
  EXPECT_EQ(elements_frame(GL_TRIANGLES, e, GL_UNSIGNED_INT), want);
  GLfloat color[4] = {};
  glGetFloatv(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[1], 0.4f);
}

TEST_F(GlArrays, SparseIndicesAndIndicesAwayFromZero) {
  // Elements that use only the upper part of a large array (the range starts far from 0), and
  // two elements far apart (a sparse range): both must draw what immediate mode draws.
  std::vector<float> big(4 * 200000, 0.0f);
  const GLuint base = 150000;
  for (int k = 0; k < Grid::kCount; ++k)
    for (int i = 0; i < 4; ++i) big[4 * (base + GLuint(k)) + GLuint(i)] = grid_.position[k][i];
  std::vector<float> normals(3 * 200000, 0.0f);
  for (int k = 0; k < Grid::kCount; ++k)
    for (int i = 0; i < 3; ++i) normals[3 * (base + GLuint(k)) + GLuint(i)] = grid_.normal[k][i];
  glVertexPointer(4, GL_FLOAT, 0, big.data());
  glNormalPointer(GL_FLOAT, 0, normals.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  std::vector<GLuint> e = elements_for(GL_TRIANGLES);
  const std::vector<std::uint8_t> want = immediate(GL_TRIANGLES, e, true, false);
  std::vector<GLuint> shifted = e;
  for (GLuint& k : shifted) k += base;
  EXPECT_EQ(elements_frame(GL_TRIANGLES, shifted, GL_UNSIGNED_INT), want);
  // Vertex 0 of the grid also at array index 0: the first triangle uses 0 and far indices.
  for (int i = 0; i < 4; ++i) big[std::size_t(i)] = grid_.position[0][i];
  for (int i = 0; i < 3; ++i) normals[std::size_t(i)] = grid_.normal[0][i];
  shifted[0] = 0;
  EXPECT_EQ(elements_frame(GL_TRIANGLES, shifted, GL_UNSIGNED_INT), want);
}

TEST_F(GlArrays, ALongElementListDrawsWhatItsVertexRangeHolds) {
  // Hundreds of thousands of elements: their range is found on the renderer's threads, in
  // parts. The grid is in the array twice, far apart; every element but the last triangle's
  // uses the upper copy, so the smallest index is in the list's last part.
  const GLuint low = 1000, high = 150000;
  std::vector<float> big(4 * 200000, 0.0f), normals(3 * 200000, 0.0f);
  for (GLuint base : {low, high})
    for (int k = 0; k < Grid::kCount; ++k) {
      for (int i = 0; i < 4; ++i) big[4 * (base + GLuint(k)) + GLuint(i)] = grid_.position[k][i];
      for (int i = 0; i < 3; ++i) normals[3 * (base + GLuint(k)) + GLuint(i)] = grid_.normal[k][i];
    }
  glVertexPointer(4, GL_FLOAT, 0, big.data());
  glNormalPointer(GL_FLOAT, 0, normals.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  const std::vector<GLuint> e = elements_for(GL_TRIANGLES);
  const std::vector<std::uint8_t> want = immediate(GL_TRIANGLES, e, true, false);
  std::vector<GLuint> many;
  while (many.size() < 300000)
    for (GLuint k : e) many.push_back(k + high);
  for (std::size_t i = many.size() - 3; i < many.size(); ++i) many[i] -= high - low;
  EXPECT_EQ(elements_frame(GL_TRIANGLES, many, GL_UNSIGNED_INT), want);
}

TEST_F(GlArrays, PolygonModeAndDisplayListsStillMatch) {
  glVertexPointer(4, GL_FLOAT, 0, grid_.position);
  glNormalPointer(GL_FLOAT, 0, grid_.normal);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  const std::vector<GLuint> e = elements_for(GL_QUADS);
  glPolygonMode(GL_FRONT, GL_LINE);
  const std::vector<std::uint8_t> lines = immediate(GL_QUADS, e, true, false);
  EXPECT_EQ(elements_frame(GL_QUADS, e, GL_UNSIGNED_INT), lines);
  glPolygonMode(GL_FRONT, GL_FILL);
  const std::vector<std::uint8_t> filled = immediate(GL_QUADS, e, true, false);
  EXPECT_NE(lines, filled);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  clear();
  draw_elements(GL_QUADS, e, GL_UNSIGNED_INT);
  glEndList();
  glFinish();
  EXPECT_EQ(pixels_, filled) << "GL_COMPILE_AND_EXECUTE draws at once";
  clear();
  glCallList(list);
  glFinish();
  EXPECT_EQ(pixels_, filled) << "the list replays the draw";
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
