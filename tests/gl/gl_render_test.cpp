// Rendering through the GL API with answers worked out by hand: the lighting equation of
// spec/lighting.md section 5 at chosen pixels (Phong where the value must be exact per pixel),
// two-sided face choice, the provoking vertex of every primitive type (section 6), depth
// functions, clears, glReadPixels packing, the OSMesa buffer formats and depth buffer, arrays,
// and the colour-material cases where Mesa 22.3 departs from the spec (docs/gl.md).
#include "gl_fixture.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace {

using GlRender = GlTest;

void expect_rgb(const std::array<int, 4>& got, int r, int g, int b, int tolerance = 0) {
  EXPECT_NEAR(got[0], r, tolerance) << "red";
  EXPECT_NEAR(got[1], g, tolerance) << "green";
  EXPECT_NEAR(got[2], b, tolerance) << "blue";
}

TEST_F(GlRender, DirectionalDiffuse) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  full_screen_quad();
  // Default light 0 from +z, default material: 0.2 * 0.2 + 0.8 * 1 * (n.l = 1) = 0.84.
  expect_rgb(pixel(32, 32), to8(0.84), to8(0.84), to8(0.84));
  EXPECT_EQ(pixel(32, 32)[3], to8(1.0)) << "alpha is the diffuse alpha";
  const GLfloat from_above[4] = {0, 1, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, from_above);
  full_screen_quad();
  // n.l = cos 45 = 0.70711: 0.04 + 0.8 * 0.70711 = 0.60569 -> 154.
  expect_rgb(pixel(10, 50), 154, 154, 154);
}

TEST_F(GlRender, AttenuatedPositionalLightPerPixel) {
  glShadeModel(GL_PHONG_WIN);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat position[4] = {0, 0, 2, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
  full_screen_quad();
  // Pixel (32, 32) is at (1/64, 1/64, 0): d = 2.000122, att = 1 / (1 + 0.5 d) = 0.499985,
  // n.l = 2 / d = 0.999939: 0.04 + 0.499985 * 0.8 * 0.999939 = 0.43996 -> 112.
  expect_rgb(pixel(32, 32), 112, 112, 112);
}

TEST_F(GlRender, SpotConeAndExponentPerPixel) {
  glShadeModel(GL_PHONG_WIN);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat position[4] = {0, 0, 1, 1};
  const GLfloat down[3] = {0, 0, -1};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
  full_screen_quad();
  // Pixel (48, 32) at (0.515625, 0.015625, 0): t = 1 / |(-0.515625, -0.015625, 1)| = 0.888717
  // (27.3 degrees, inside 30); spot t^2 = 0.789818, n.l = t: 0.04 + 0.789818 * 0.8 * 0.888717
  // = 0.601542 -> 153.
  expect_rgb(pixel(48, 32), 153, 153, 153);
  // Pixel (60, 32) at x = 0.890625 is 41.7 degrees off the axis: outside, only the global
  // ambient 0.04 -> 10 (the light's own ambient is zero anyway).
  expect_rgb(pixel(60, 32), 10, 10, 10);
}

TEST_F(GlRender, TwoSidedFaceByWinding) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat green[4] = {0, 1, 0, 1};
  glMaterialfv(GL_BACK, GL_DIFFUSE, green);
  // Clockwise in window coordinates: a back face with the default glFrontFace(GL_CCW).
  auto back_triangle = [] {
    glNormal3f(0, 0, -1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(-1, 3);
    glVertex2f(3, -1);
    glEnd();
  };
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  back_triangle();
  // Back material, normal -n = +z: 0.2 * 0.2 + (0, 1, 0) -> (0.04, 1, 0.04).
  expect_rgb(pixel(20, 20), 10, 255, 10);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  back_triangle();
  // One-sided: the front colour, lit with n = -z facing away: ambient only.
  expect_rgb(pixel(20, 20), 10, 10, 10);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glFrontFace(GL_CW);
  back_triangle();
  expect_rgb(pixel(20, 20), 10, 10, 10);  // with GL_CW the same triangle is a front face
  glFrontFace(GL_CCW);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_CULL_FACE);
  back_triangle();
  expect_rgb(pixel(20, 20), 0, 0, 0);
}

// Mesa 22.3 draws these two with stale or wrong materials (llvmpipe and softpipe alike, or
// differently): the values here are the spec's (docs/gl.md, "Mesa deviations").
TEST_F(GlRender, ColorMaterialCopyAtEnableIsUsedAtOnce) {
  const GLfloat half[4] = {0.5f, 0.5f, 0.5f, 1}, black[4] = {0, 0, 0, 1}, grey[4] = {0.4f, 0.4f, 0.4f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, half);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  glColor3f(0.2f, 0.9f, 0.3f);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_SPECULAR);
  glColor3f(1.0f, 0.2f, 0.2f);
  glDisable(GL_COLOR_MATERIAL);
  full_screen_quad();
  // Diffuse (0.2, 0.9, 0.3) from the enable: 0.04 + 0.5 * diffuse = (0.14, 0.49, 0.19).
  // (Mesa 22.3 gives 61, 61, 61: the grey it had before the enable.)
  expect_rgb(pixel(32, 32), 36, 125, 48);
}

TEST_F(GlRender, BackOnlyColorMaterialWithPerVertexColours) {
  const GLfloat half[4] = {0.5f, 0.5f, 0.5f, 1}, black[4] = {0, 0, 0, 1}, grey[4] = {0.4f, 0.4f, 0.4f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, half);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
  glColorMaterial(GL_BACK, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glBegin(GL_TRIANGLES);  // clockwise: the back face shows
  glNormal3f(0, 0, -1);
  glColor3f(0.2f, 0.9f, 0.3f);
  glVertex2f(-1, -1);
  glColor3f(0.2f, 0.9f, 0.3f);
  glVertex2f(-1, 3);
  glColor3f(0.2f, 0.9f, 0.3f);
  glVertex2f(3, -1);
  glEnd();
  // Back diffuse = the colour, -n = +z: (0.14, 0.49, 0.19). (llvmpipe: 36, 255, 255;
  // softpipe: 36, 20, 20.)
  expect_rgb(pixel(20, 20), 36, 125, 48);
}

// Flat shading: every pixel of a primitive takes the colour of its provoking vertex
// (GL 2.1 table 2.12). Coordinates are pixels (glOrtho over the buffer).
class GlProvoking : public GlTest {
protected:
  void SetUp() override {
    GlTest::SetUp();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_FLAT);
  }
  static std::array<int, 3> colour(int k) { return {20 * k + 15, 250 - 20 * k, 10 * k + 5}; }
  static void vertex(int k, float x, float y) {
    const std::array<int, 3> c = colour(k);
    glColor3ub(GLubyte(c[0]), GLubyte(c[1]), GLubyte(c[2]));
    glVertex2f(x, y);
  }
  void expect_colour_of(int k, int x, int y) {
    const std::array<int, 3> c = colour(k);
    expect_rgb(pixel(x, y), c[0], c[1], c[2]);
  }
};

TEST_F(GlProvoking, Triangles) {
  glBegin(GL_TRIANGLES);
  vertex(0, 2, 2); vertex(1, 30, 2); vertex(2, 2, 30);
  vertex(3, 34, 34); vertex(4, 62, 34); vertex(5, 34, 62);
  glEnd();
  expect_colour_of(2, 8, 8);
  expect_colour_of(5, 40, 40);
}

TEST_F(GlProvoking, TriangleStrip) {
  glBegin(GL_TRIANGLE_STRIP);
  vertex(0, 2, 2); vertex(1, 2, 30); vertex(2, 30, 2); vertex(3, 30, 30);
  glEnd();
  expect_colour_of(2, 8, 8);    // triangle 0: vertex 2
  expect_colour_of(3, 24, 24);  // triangle 1: vertex 3
}

TEST_F(GlProvoking, TriangleFan) {
  glBegin(GL_TRIANGLE_FAN);
  vertex(0, 16, 16); vertex(1, 2, 2); vertex(2, 30, 2); vertex(3, 30, 30); vertex(4, 2, 30);
  glEnd();
  expect_colour_of(2, 16, 5);
  expect_colour_of(3, 27, 16);
  expect_colour_of(4, 16, 27);
}

TEST_F(GlProvoking, Quads) {
  glBegin(GL_QUADS);
  vertex(0, 2, 2); vertex(1, 30, 2); vertex(2, 30, 30); vertex(3, 2, 30);
  glEnd();
  expect_colour_of(3, 8, 8);
  expect_colour_of(3, 24, 24);
}

TEST_F(GlProvoking, QuadStrip) {
  glBegin(GL_QUAD_STRIP);
  vertex(0, 2, 2); vertex(1, 2, 30); vertex(2, 16, 2); vertex(3, 16, 30); vertex(4, 30, 2); vertex(5, 30, 30);
  glEnd();
  expect_colour_of(3, 9, 16);   // quad 0: its fourth vertex, 3
  expect_colour_of(5, 23, 16);  // quad 1: 5
}

TEST_F(GlProvoking, PolygonTakesItsFirstVertex) {
  glBegin(GL_POLYGON);
  vertex(0, 2, 2); vertex(1, 30, 2); vertex(2, 40, 20); vertex(3, 30, 40); vertex(4, 2, 40);
  glEnd();
  expect_colour_of(0, 8, 8);
  expect_colour_of(0, 30, 20);
  expect_colour_of(0, 8, 36);
}

TEST_F(GlProvoking, LinesTakeTheirSecondVertexAndLoopsClose) {
  glBegin(GL_LINES);
  vertex(0, 2.5f, 10.5f); vertex(1, 30.5f, 10.5f);
  glEnd();
  expect_colour_of(1, 16, 10);
  glBegin(GL_LINE_LOOP);
  vertex(2, 2.5f, 40.5f); vertex(3, 30.5f, 40.5f); vertex(4, 30.5f, 60.5f); vertex(5, 2.5f, 60.5f);
  glEnd();
  expect_colour_of(3, 16, 40);  // segment 2 -> 3
  expect_colour_of(2, 2, 50);   // the closing segment 5 -> 2 takes vertex 2
  glBegin(GL_POINTS);
  vertex(6, 40.5f, 40.5f);
  glEnd();
  expect_colour_of(6, 40, 40);
}

TEST_F(GlRender, DepthFunctions) {
  struct Case {
    GLenum func;
    bool drawn;
  };
  // Cleared depth 0.5 against a quad at window depth 0.5 (z_ndc 0): equal values.
  const Case cases[] = {{GL_NEVER, false}, {GL_LESS, false},    {GL_EQUAL, true},  {GL_LEQUAL, true},
                        {GL_GREATER, false}, {GL_NOTEQUAL, false}, {GL_GEQUAL, true}, {GL_ALWAYS, true}};
  glEnable(GL_DEPTH_TEST);
  glClearDepth(0.5);
  for (const Case& c : cases) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(c.func);
    glColor3f(1, 1, 1);
    full_screen_quad(0.0f);
    EXPECT_EQ(pixel(5, 5)[0], c.drawn ? 255 : 0) << "depth function 0x" << std::hex << c.func;
  }
  // With depth writes off the buffer keeps its value.
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_FALSE);
  full_screen_quad(-0.5f);
  GLfloat depth = 0;
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_NEAR(depth, 0.5f, 1e-7f);
  glDepthMask(GL_TRUE);
  full_screen_quad(-0.5f);  // window depth 0.25
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_NEAR(depth, 0.25f, 1e-7f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlRender, ScissoredAndMaskedClears) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 32, 64);
  glClearColor(1, 1, 0, 1);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT);
  // Left half: red written, green masked, blue cleared to 0; right half untouched.
  expect_rgb(pixel(10, 10), 255, 0, 0);
  expect_rgb(pixel(50, 10), 0, 0, 255);
}

TEST_F(GlRender, ReadPixelsPacking) {
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClearDepth(0.25);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // 3 x 2 RGB bytes with GL_PACK_ALIGNMENT 4: rows of 9 bytes padded to 12.
  std::array<std::uint8_t, 32> rgb;
  rgb.fill(0xee);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  const std::uint8_t expected_row[9] = {51, 102, 153, 51, 102, 153, 51, 102, 153};
  EXPECT_EQ(std::memcmp(rgb.data(), expected_row, 9), 0);
  EXPECT_EQ(rgb[9], 0xee) << "padding is skipped, not written";
  EXPECT_EQ(std::memcmp(rgb.data() + 12, expected_row, 9), 0);
  EXPECT_EQ(rgb[21], 0xee);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  rgb.fill(0xee);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  EXPECT_EQ(std::memcmp(rgb.data() + 9, expected_row, 9), 0);
  EXPECT_EQ(rgb[18], 0xee);
  // Floats: 51 / 255 = 0.2 exactly as stored; alpha 204 / 255 = 0.8.
  GLfloat rgba[4] = {};
  glReadPixels(7, 7, 1, 1, GL_RGBA, GL_FLOAT, rgba);
  EXPECT_FLOAT_EQ(rgba[0], 0.2f);
  EXPECT_FLOAT_EQ(rgba[3], 0.8f);
  // Depth read back with 24 bits: round(0.25 (2^24 - 1)) / (2^24 - 1).
  GLfloat depth = 0;
  glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, float(4194304.0 / 16777215.0));
  GLuint depth_uint = 0;
  glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &depth_uint);
  EXPECT_NEAR(double(depth_uint), 4194304.0 / 16777215.0 * 4294967295.0, 1.0);
  // Pixels outside the framebuffer are left as they were.
  std::uint8_t two[8];
  std::memset(two, 0xee, sizeof two);
  glReadPixels(-1, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, two);
  EXPECT_EQ(two[0], 0xee);
  EXPECT_EQ(two[4], 51);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlRender, PhongWithoutLightingIsGouraud) {
  auto draw = [] {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-1, -1);
    glColor3f(0, 1, 0); glVertex2f(1, -1);
    glColor3f(0, 0, 1); glVertex2f(-1, 1);
    glEnd();
  };
  draw();
  glFinish();
  const std::vector<std::uint8_t> smooth = pixels_;
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_PHONG_WIN);
  draw();
  glFinish();
  EXPECT_EQ(pixels_, smooth);
}

TEST_F(GlRender, ArrayDrawsKeepTheCurrentAttributes) {
  const GLfloat positions[3][2] = {{-1, -1}, {1, -1}, {-1, 1}};
  const GLubyte colours[3][4] = {{255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glColor3f(0, 1, 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  expect_rgb(pixel(5, 5), 255, 0, 0);
  GLfloat c[4] = {};
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 0.0f);
  EXPECT_EQ(c[1], 1.0f) << "glDrawArrays leaves the current colour (as Mesa does)";
  glArrayElement(1);  // outside glBegin/glEnd: the colour is set, the vertex ignored
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlRender, PolygonModeByFace) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, kWidth, 0, kHeight, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(1, 1, 1);
  auto square = [](bool counter_clockwise) {
    glBegin(GL_QUADS);
    glVertex2f(8.5f, 8.5f);
    if (counter_clockwise) {
      glVertex2f(40.5f, 8.5f);
      glVertex2f(40.5f, 40.5f);
      glVertex2f(8.5f, 40.5f);
    } else {
      glVertex2f(8.5f, 40.5f);
      glVertex2f(40.5f, 40.5f);
      glVertex2f(40.5f, 8.5f);
    }
    glEnd();
  };
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  square(true);
  // Edges at pixel centres: the outline is drawn, the inside and the diagonal are not.
  EXPECT_EQ(pixel(20, 8)[0], 255);
  EXPECT_EQ(pixel(8, 20)[0], 255);
  EXPECT_EQ(pixel(24, 24)[0], 0);
  EXPECT_EQ(pixel(30, 20)[0], 0);
  // Front outlined, back filled: a clockwise square is a back face and is filled.
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_FILL);
  square(false);
  EXPECT_EQ(pixel(24, 24)[0], 255);
  // Back faces as points: only the corners.
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_BACK, GL_POINT);
  square(false);
  EXPECT_EQ(pixel(8, 8)[0], 255);
  EXPECT_EQ(pixel(40, 40)[0], 255);
  EXPECT_EQ(pixel(20, 8)[0], 0);
  // Culling applies to outlined polygons as well.
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_CULL_FACE);
  square(false);
  EXPECT_EQ(pixel(20, 8)[0], 0);
  square(true);
  EXPECT_EQ(pixel(20, 8)[0], 255);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlRender, EmptyViewportDrawsNothing) {
  glViewport(0, 0, 0, 0);
  glColor3f(1, 1, 1);
  full_screen_quad();
  expect_rgb(pixel(5, 5), 0, 0, 0);
}

TEST_F(GlRender, NonFiniteInputNeverCrashes) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat bad_position[4] = {nan, 0, inf, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, bad_position);
  glBegin(GL_TRIANGLES);
  glVertex3f(nan, 0, 0);
  glVertex3f(inf, -inf, 0);
  glNormal3f(nan, nan, nan);
  glVertex3f(0, 1, 0);
  glEnd();
  const GLfloat inf_matrix[16] = {inf, 0, 0, 0, 0, inf, 0, 0, 0, 0, inf, 0, 0, 0, 0, 1};
  glLoadMatrixf(inf_matrix);
  full_screen_quad();
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glColor3f(0, 1, 0);
  full_screen_quad();
  expect_rgb(pixel(32, 32), 0, 255, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// OSMesa buffers other than the default: formats, Y_UP, row length and the depth buffer.
TEST(GlOsmesa, FormatsStoreTheirByteOrder) {
  struct Case {
    GLenum format;
    GLenum type;
    int bytes;
    std::array<int, 4> expected;  // the first pixel's bytes after clearing to (1, 0.5, 0, 1)
  };
  // 0.5 -> 128; 5-6-5: r 31, g (128 * 63 + 127) / 255 = 32, b 0 -> 31 << 11 | 32 << 5 = 0xfc00.
  const Case cases[] = {{OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, {0, 128, 255, 255}},
                        {OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, {255, 255, 128, 0}},
                        {OSMESA_RGB, GL_UNSIGNED_BYTE, 3, {255, 128, 0, -1}},
                        {OSMESA_BGR, GL_UNSIGNED_BYTE, 3, {0, 128, 255, -1}},
                        {OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2, {0x00, 0xfc, -1, -1}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.format);
    const int w = 5, h = 3;
    std::vector<std::uint8_t> buffer(std::size_t(w * h * c.bytes) + 8, 0xaa);
    OSMesaContext ctx = OSMesaCreateContextExt(c.format, 16, 0, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), c.type, w, h));
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    for (int k = 0; k < c.bytes; ++k) EXPECT_EQ(buffer[std::size_t(k)], c.expected[std::size_t(k)]) << "byte " << k;
    for (std::size_t k = std::size_t(w * h * c.bytes); k < buffer.size(); ++k) EXPECT_EQ(buffer[k], 0xaa) << "past the end";
    OSMesaDestroyContext(ctx);
  }
}

TEST(GlOsmesa, ShadowedFormatsKeepTheUsersPixels) {
  std::vector<std::uint8_t> buffer(8 * 8 * 4, 77);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 8, 8));
  glColor3f(1, 0, 0);
  glBegin(GL_TRIANGLES);  // covers only the lower-left corner
  glVertex2f(-1, -1);
  glVertex2f(-0.5f, -1);
  glVertex2f(-1, -0.5f);
  glEnd();
  glFinish();
  EXPECT_EQ(buffer[2], 255) << "red, stored third in BGRA";
  EXPECT_EQ(buffer[(7 * 8 + 7) * 4], 77) << "untouched pixel kept";
  OSMesaDestroyContext(ctx);
}

TEST(GlOsmesa, RebindingAShadowedContextFlushesToTheOldBuffer) {
  std::vector<std::uint8_t> small(4 * 4 * 3, 0), large(16 * 16 * 3, 9);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGB, 16, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, small.data(), GL_UNSIGNED_BYTE, 4, 4));
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);  // no glFinish: the rebinding must flush it
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, large.data(), GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_EQ(small[0], 255);
  EXPECT_EQ(small[small.size() - 3], 255);
  glFinish();
  EXPECT_EQ(large[0], 9) << "nothing drawn into the new buffer yet";
  EXPECT_EQ(large[large.size() - 1], 9);
  OSMesaDestroyContext(ctx);
}

TEST(GlOsmesa, YUpAndRowLength) {
  const int w = 4, h = 4, row = 7;
  std::vector<std::uint8_t> buffer(std::size_t(row * h * 4), 0xaa);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, row);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, row);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glBegin(GL_QUADS);  // the bottom half of the window
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 0);
  glVertex2f(-1, 0);
  glEnd();
  glFinish();
  // Top row first: memory row 0 is window row 3 (blue), memory row 3 is window row 0 (red).
  EXPECT_EQ(buffer[2], 255);
  EXPECT_EQ(buffer[std::size_t(3 * row * 4)], 255);
  EXPECT_EQ(buffer[std::size_t(3 * row * 4 + 2)], 0);
  EXPECT_EQ(buffer[std::size_t(w * 4)], 0xaa) << "the row padding is not written";
  OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  OSMesaDestroyContext(ctx);
}

TEST(GlOsmesa, DepthBufferAsMesaLaysItOut) {
  std::vector<std::uint8_t> colour(4 * 4 * 4);
  for (int bits : {16, 24}) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, colour.data(), GL_UNSIGNED_BYTE, 4, 4));
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    GLint w = 0, h = 0, bpv = 0;
    void* depth = nullptr;
    ASSERT_TRUE(OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth));
    EXPECT_EQ(w, 4);
    if (bits == 16) {
      EXPECT_EQ(bpv, 2);
      EXPECT_EQ(static_cast<const std::uint16_t*>(depth)[5], 16384);  // round(0.25 * 65535)
    } else {
      EXPECT_EQ(bpv, 4);
      EXPECT_EQ(static_cast<const std::uint32_t*>(depth)[5], 0x400000u);  // round(0.25 * (2^24 - 1))
    }
    OSMesaDestroyContext(ctx);
  }
  OSMesaContext none = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(none, colour.data(), GL_UNSIGNED_BYTE, 4, 4));
  GLint w = 1, h = 1, bpv = 1;
  void* depth = &w;
  EXPECT_FALSE(OSMesaGetDepthBuffer(none, &w, &h, &bpv, &depth));
  EXPECT_EQ(depth, nullptr);
  EXPECT_EQ(bpv, 0);
  OSMesaDestroyContext(none);
}

}  // namespace
