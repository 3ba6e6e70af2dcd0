// GL state, queries and errors through the C API: the defaults of the GL 1.1 state tables
// (spec/lighting.md sections 2-4), glGet conversions (GL 2.1 section 6.1.2), matrices worked
// out by hand, light positions taken by the modelview current at the call, integer argument
// mappings (spec section 8), the sticky error, display lists and the OSMesa entry points.
#include "gl_fixture.hpp"

#include <climits>
#include <cmath>
#include <cstring>
#include <string>

namespace {

std::array<float, 4> get_floats(GLenum pname) {
  std::array<float, 16> v{};
  glGetFloatv(pname, v.data());
  return {v[0], v[1], v[2], v[3]};
}

std::array<float, 4> light(GLenum l, GLenum pname) {
  std::array<float, 4> v{-9, -9, -9, -9};
  glGetLightfv(l, pname, v.data());
  return v;
}

std::array<float, 4> material(GLenum face, GLenum pname) {
  std::array<float, 4> v{-9, -9, -9, -9};
  glGetMaterialfv(face, pname, v.data());
  return v;
}

GLint get_int(GLenum pname) {
  GLint v[16] = {};
  glGetIntegerv(pname, v);
  return v[0];
}

void expect_near4(const std::array<float, 4>& got, std::array<float, 4> want, float eps = 1e-6f) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[std::size_t(i)], want[std::size_t(i)], eps) << "component " << i;
}

using GlState = GlTest;

TEST_F(GlState, DefaultsAreTheSpecTables) {
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_LIGHT0), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_COLOR_MATERIAL), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_NORMALIZE), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_RESCALE_NORMAL), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_TRUE);
  // Light 0 has white diffuse and specular, the others black (spec section 2).
  expect_near4(light(GL_LIGHT0, GL_DIFFUSE), {1, 1, 1, 1});
  expect_near4(light(GL_LIGHT0, GL_SPECULAR), {1, 1, 1, 1});
  expect_near4(light(GL_LIGHT3, GL_DIFFUSE), {0, 0, 0, 1});
  expect_near4(light(GL_LIGHT7, GL_SPECULAR), {0, 0, 0, 1});
  expect_near4(light(GL_LIGHT1, GL_AMBIENT), {0, 0, 0, 1});
  expect_near4(light(GL_LIGHT1, GL_POSITION), {0, 0, 1, 0});
  const auto dir = light(GL_LIGHT1, GL_SPOT_DIRECTION);
  EXPECT_EQ(dir[0], 0.0f);
  EXPECT_EQ(dir[1], 0.0f);
  EXPECT_EQ(dir[2], -1.0f);
  EXPECT_EQ(dir[3], -9.0f) << "SPOT_DIRECTION writes three values";
  EXPECT_EQ(light(GL_LIGHT2, GL_SPOT_EXPONENT)[0], 0.0f);
  EXPECT_EQ(light(GL_LIGHT2, GL_SPOT_CUTOFF)[0], 180.0f);
  EXPECT_EQ(light(GL_LIGHT2, GL_SPOT_CUTOFF)[1], -9.0f) << "scalars write one value";
  EXPECT_EQ(light(GL_LIGHT2, GL_CONSTANT_ATTENUATION)[0], 1.0f);
  EXPECT_EQ(light(GL_LIGHT2, GL_LINEAR_ATTENUATION)[0], 0.0f);
  EXPECT_EQ(light(GL_LIGHT2, GL_QUADRATIC_ATTENUATION)[0], 0.0f);
  // Materials (spec section 3), both faces.
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    expect_near4(material(face, GL_AMBIENT), {0.2f, 0.2f, 0.2f, 1});
    expect_near4(material(face, GL_DIFFUSE), {0.8f, 0.8f, 0.8f, 1});
    expect_near4(material(face, GL_SPECULAR), {0, 0, 0, 1});
    expect_near4(material(face, GL_EMISSION), {0, 0, 0, 1});
    EXPECT_EQ(material(face, GL_SHININESS)[0], 0.0f);
    const auto idx = material(face, GL_COLOR_INDEXES);
    EXPECT_EQ(idx[0], 0.0f);
    EXPECT_EQ(idx[1], 1.0f);
    EXPECT_EQ(idx[2], 1.0f);
  }
  // Light model (spec section 4) and colour material.
  expect_near4(get_floats(GL_LIGHT_MODEL_AMBIENT), {0.2f, 0.2f, 0.2f, 1});
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_LOCAL_VIEWER), 0);
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_TWO_SIDE), 0);
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SINGLE_COLOR);
  EXPECT_EQ(get_int(GL_COLOR_MATERIAL_FACE), GL_FRONT_AND_BACK);
  EXPECT_EQ(get_int(GL_COLOR_MATERIAL_PARAMETER), GL_AMBIENT_AND_DIFFUSE);
  EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(get_int(GL_PHONG_HINT_WIN), GL_DONT_CARE);
  EXPECT_EQ(get_int(GL_PERSPECTIVE_CORRECTION_HINT), GL_DONT_CARE);
  EXPECT_EQ(get_int(GL_MAX_LIGHTS), 8);
  // Rasterization and fragments.
  EXPECT_EQ(get_int(GL_FRONT_FACE), GL_CCW);
  EXPECT_EQ(get_int(GL_CULL_FACE_MODE), GL_BACK);
  GLint modes[2] = {};
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_FILL);
  EXPECT_EQ(modes[1], GL_FILL);
  EXPECT_EQ(get_int(GL_DEPTH_FUNC), GL_LESS);
  EXPECT_EQ(get_int(GL_DEPTH_WRITEMASK), GL_TRUE);
  EXPECT_EQ(get_floats(GL_DEPTH_CLEAR_VALUE)[0], 1.0f);
  expect_near4(get_floats(GL_COLOR_CLEAR_VALUE), {0, 0, 0, 0});
  GLboolean mask[4] = {};
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  for (GLboolean m : mask) EXPECT_EQ(m, GL_TRUE);
  // The first binding sets viewport and scissor box to the buffer.
  GLint box[4] = {};
  glGetIntegerv(GL_VIEWPORT, box);
  EXPECT_EQ(box[2], kWidth);
  EXPECT_EQ(box[3], kHeight);
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(box[2], kWidth);
  EXPECT_EQ(box[3], kHeight);
  const auto range = get_floats(GL_DEPTH_RANGE);
  EXPECT_EQ(range[0], 0.0f);
  EXPECT_EQ(range[1], 1.0f);
  // Transform.
  EXPECT_EQ(get_int(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(get_int(GL_MODELVIEW_STACK_DEPTH), 1);
  EXPECT_EQ(get_int(GL_MAX_MODELVIEW_STACK_DEPTH), 32);
  EXPECT_EQ(get_int(GL_MAX_PROJECTION_STACK_DEPTH), 2);
  // Current values.
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, 1, 1, 1});
  const auto n = get_floats(GL_CURRENT_NORMAL);
  EXPECT_EQ(n[0], 0.0f);
  EXPECT_EQ(n[1], 0.0f);
  EXPECT_EQ(n[2], 1.0f);
  // Buffers: 8-bit RGBA, 24-bit depth, no stencil.
  EXPECT_EQ(get_int(GL_RED_BITS), 8);
  EXPECT_EQ(get_int(GL_ALPHA_BITS), 8);
  EXPECT_EQ(get_int(GL_DEPTH_BITS), 24);
  EXPECT_EQ(get_int(GL_STENCIL_BITS), 0);
  EXPECT_EQ(get_int(GL_DOUBLEBUFFER), GL_FALSE);
  EXPECT_EQ(get_int(GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, Strings) {
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "shade");
  const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  EXPECT_EQ(version.rfind("1.1 shade ", 0), 0u) << version;
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  EXPECT_NE(renderer.find("shade"), std::string::npos) << renderer;
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(extensions.find("GL_WIN_phong_shading"), std::string::npos);
  EXPECT_EQ(glGetString(0x1234), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlState, GetConvertsByKind) {
  // Colours map [-1, 1] to the integer range: 1 -> 2^31 - 1, 0.5 -> (2^31 - 1) / 2 truncated.
  glColor4f(1.0f, 0.5f, 0.0f, -1.0f);
  GLint c[4] = {};
  glGetIntegerv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], INT_MAX);
  EXPECT_EQ(c[1], 1073741823);
  EXPECT_EQ(c[2], 0);
  EXPECT_EQ(c[3], -INT_MAX);
  // Integers as floats and booleans.
  GLfloat f = 0;
  glGetFloatv(GL_MAX_LIGHTS, &f);
  EXPECT_EQ(f, 8.0f);
  glViewport(0, 5, 7, 0);
  GLboolean b[4] = {9, 9, 9, 9};
  glGetBooleanv(GL_VIEWPORT, b);
  EXPECT_EQ(b[0], GL_FALSE);
  EXPECT_EQ(b[1], GL_TRUE);
  EXPECT_EQ(b[2], GL_TRUE);
  EXPECT_EQ(b[3], GL_FALSE);
  GLdouble d = 0;
  glGetDoublev(GL_DEPTH_CLEAR_VALUE, &d);
  EXPECT_EQ(d, 1.0);
  // glClearColor clamps to [0, 1] (GL 1.x).
  glClearColor(2.0f, -1.0f, 0.25f, 0.5f);
  expect_near4(get_floats(GL_COLOR_CLEAR_VALUE), {1, 0, 0.25f, 0.5f});
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, MatricesAsTheSpecWritesThem) {
  glMatrixMode(GL_PROJECTION);
  // glOrtho(-1, 1, -2, 2, -3, 3): diag(2/2, 2/4, -2/6, 1), no translation (GL 2.1 eq. 2.10).
  glOrtho(-1, 1, -2, 2, -3, 3);
  GLfloat m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  EXPECT_FLOAT_EQ(m[0], 1.0f);
  EXPECT_FLOAT_EQ(m[5], 0.5f);
  EXPECT_FLOAT_EQ(m[10], -1.0f / 3.0f);
  EXPECT_FLOAT_EQ(m[15], 1.0f);
  EXPECT_FLOAT_EQ(m[12], 0.0f);
  // glFrustum(-1, 1, -1, 1, 1, 3): 2n/(r-l) = 1, -(f+n)/(f-n) = -2, -2fn/(f-n) = -3, m[11] = -1.
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 3);
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  EXPECT_FLOAT_EQ(m[0], 1.0f);
  EXPECT_FLOAT_EQ(m[5], 1.0f);
  EXPECT_FLOAT_EQ(m[10], -2.0f);
  EXPECT_FLOAT_EQ(m[11], -1.0f);
  EXPECT_FLOAT_EQ(m[14], -3.0f);
  EXPECT_FLOAT_EQ(m[15], 0.0f);
  glMatrixMode(GL_MODELVIEW);
  // Column-major load; translate multiplies on the right: T(1,2,3) * S(2) maps x to 2x + 1.
  const GLfloat load[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  glTranslatef(1, 2, 3);
  glMultMatrixf(load);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[0], 2.0f);
  EXPECT_FLOAT_EQ(m[12], 1.0f);
  EXPECT_FLOAT_EQ(m[13], 2.0f);
  EXPECT_FLOAT_EQ(m[14], 3.0f);
  glPushMatrix();
  glLoadIdentity();
  glRotated(180.0, 0.0, 0.0, 2.0);  // the axis is normalized: diag(-1, -1, 1)
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_NEAR(m[0], -1.0f, 1e-6f);
  EXPECT_NEAR(m[5], -1.0f, 1e-6f);
  EXPECT_NEAR(m[10], 1.0f, 1e-6f);
  EXPECT_NEAR(m[1], 0.0f, 1e-6f);
  EXPECT_EQ(get_int(GL_MODELVIEW_STACK_DEPTH), 2);
  glPopMatrix();
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 1.0f);
  // Rotation by 90 degrees about z maps x to y (GL 2.1 eq. 2.8).
  glLoadIdentity();
  glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_NEAR(m[1], 1.0f, 1e-6f);
  EXPECT_NEAR(m[4], -1.0f, 1e-6f);
  // A zero axis leaves the matrix as it was.
  glRotatef(30.0f, 0.0f, 0.0f, 0.0f);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_NEAR(m[1], 1.0f, 1e-6f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, LightPositionUsesTheModelviewAtTheCall) {
  const GLfloat origin[4] = {0, 0, 0, 1};
  glTranslatef(1, 2, 3);
  glLightfv(GL_LIGHT0, GL_POSITION, origin);
  glLoadIdentity();  // later changes do not move it
  expect_near4(light(GL_LIGHT0, GL_POSITION), {1, 2, 3, 1});
  // A direction (w = 0) ignores the translation; R_y(90) maps +z to +x.
  const GLfloat towards_z[4] = {0, 0, 1, 0};
  glTranslatef(5, 5, 5);
  glRotatef(90, 0, 1, 0);
  glLightfv(GL_LIGHT1, GL_POSITION, towards_z);
  expect_near4(light(GL_LIGHT1, GL_POSITION), {1, 0, 0, 0}, 1e-6f);
  // Spot direction by the upper 3x3: R_x(90) maps (0, 0, -1) to (0, 1, 0).
  glLoadIdentity();
  glTranslatef(9, 9, 9);
  glRotatef(90, 1, 0, 0);
  const GLfloat down[3] = {0, 0, -1};
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, down);
  const auto d = light(GL_LIGHT2, GL_SPOT_DIRECTION);
  EXPECT_NEAR(d[0], 0.0f, 1e-6f);
  EXPECT_NEAR(d[1], 1.0f, 1e-6f);
  EXPECT_NEAR(d[2], 0.0f, 1e-6f);
  // In a display list the modelview is the one current when the list runs.
  glLoadIdentity();
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glLightfv(GL_LIGHT3, GL_POSITION, origin);
  glEndList();
  glTranslatef(0, 0, -4);
  glCallList(list);
  expect_near4(light(GL_LIGHT3, GL_POSITION), {0, 0, -4, 1});
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, IntegerArgumentsMapAsTable29) {
  // Unsigned c / (2^b - 1); signed (2c + 1) / (2^b - 1).
  glColor4ub(255, 0, 51, 255);
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, 0, 0.2f, 1});
  glColor3b(127, -128, 0);
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, -1, 1.0f / 255.0f, 1});
  glColor4us(65535, 0, 13107, 65535);
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, 0, 0.2f, 1});
  glColor3s(32767, -32768, 0);
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, -1, 1.0f / 65535.0f, 1});
  glColor4ui(0xffffffffu, 0, 0, 0xffffffffu);
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, 0, 0, 1});
  glColor3i(INT_MAX, INT_MIN, 0);
  expect_near4(get_floats(GL_CURRENT_COLOR), {1, -1, 0, 1});
  glNormal3b(127, -128, 0);
  const auto n = get_floats(GL_CURRENT_NORMAL);
  EXPECT_NEAR(n[0], 1.0f, 1e-6f);
  EXPECT_NEAR(n[1], -1.0f, 1e-6f);
  EXPECT_NEAR(n[2], 1.0f / 255.0f, 1e-6f);
  // glLightiv colours map the same way; positions convert as they are.
  const GLint ambient[4] = {INT_MAX, 0, INT_MIN, INT_MAX};
  glLightiv(GL_LIGHT0, GL_AMBIENT, ambient);
  expect_near4(light(GL_LIGHT0, GL_AMBIENT), {1, 0, -1, 1});
  const GLint position[4] = {2, 3, 4, 1};
  glLightiv(GL_LIGHT0, GL_POSITION, position);
  expect_near4(light(GL_LIGHT0, GL_POSITION), {2, 3, 4, 1});
  GLint back[4] = {};
  glGetLightiv(GL_LIGHT0, GL_POSITION, back);
  EXPECT_EQ(back[2], 4);
  glGetLightiv(GL_LIGHT0, GL_AMBIENT, back);
  EXPECT_EQ(back[0], INT_MAX);
  glMateriali(GL_FRONT, GL_SHININESS, 17);
  GLint shininess = 0;
  glGetMaterialiv(GL_FRONT, GL_SHININESS, &shininess);
  EXPECT_EQ(shininess, 17);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, ErrorsChangeNothingAndTheFirstSticks) {
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glColorMaterial(GL_FRONT, GL_SHININESS);
  EXPECT_EQ(get_int(GL_COLOR_MATERIAL_PARAMETER), GL_DIFFUSE);
  glDepthFunc(GL_NEVER - 1);
  glViewport(1, 2, -3, 4);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 200.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << "the first error is kept";
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "reading clears it";
  EXPECT_EQ(get_int(GL_DEPTH_FUNC), GL_LESS);
  EXPECT_EQ(get_int(GL_VIEWPORT), 0);
  EXPECT_EQ(light(GL_LIGHT0, GL_SPOT_EXPONENT)[0], 0.0f);
  // Inside glBegin/glEnd an illegal call is GL_INVALID_OPERATION and changes nothing.
  glBegin(GL_POINTS);
  glShadeModel(GL_FLAT);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_SMOOTH);
  glShadeModel(GL_PHONG_WIN);
  EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_PHONG_WIN);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, ColorMaterialCopiesAtEnableAndAtColorMaterial) {
  const GLfloat grey[4] = {0.4f, 0.4f, 0.4f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
  glColor3f(0.2f, 0.9f, 0.3f);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  expect_near4(material(GL_FRONT, GL_DIFFUSE), {0.4f, 0.4f, 0.4f, 1});  // not enabled yet
  glEnable(GL_COLOR_MATERIAL);
  expect_near4(material(GL_FRONT, GL_DIFFUSE), {0.2f, 0.9f, 0.3f, 1});
  expect_near4(material(GL_BACK, GL_DIFFUSE), {0.4f, 0.4f, 0.4f, 1});  // front only
  glColorMaterial(GL_FRONT, GL_SPECULAR);
  expect_near4(material(GL_FRONT, GL_SPECULAR), {0.2f, 0.9f, 0.3f, 1});
  glColor3f(1.0f, 0.2f, 0.2f);
  glDisable(GL_COLOR_MATERIAL);
  glColor3f(0.0f, 0.0f, 1.0f);
  expect_near4(material(GL_FRONT, GL_SPECULAR), {1.0f, 0.2f, 0.2f, 1});  // what it wrote stays
  expect_near4(material(GL_FRONT, GL_DIFFUSE), {0.2f, 0.9f, 0.3f, 1});
}

TEST_F(GlState, DisplayListsCompileAndExecute) {
  const GLuint first = glGenLists(3);
  ASSERT_NE(first, 0u);
  EXPECT_EQ(glIsList(first), GL_FALSE) << "a name is not a list until glEndList";
  glNewList(first, GL_COMPILE);
  EXPECT_EQ(get_int(GL_LIST_INDEX), GLint(first));
  EXPECT_EQ(get_int(GL_LIST_MODE), GL_COMPILE);
  glEnable(GL_LIGHTING);
  glEndList();
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE) << "GL_COMPILE does not execute";
  EXPECT_EQ(glIsList(first), GL_TRUE);
  glCallList(first);
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_TRUE);
  glNewList(first + 1, GL_COMPILE_AND_EXECUTE);
  glEnable(GL_NORMALIZE);
  glEndList();
  EXPECT_EQ(glIsEnabled(GL_NORMALIZE), GL_TRUE);
  // A list calling itself stops at GL_MAX_LIST_NESTING.
  glNewList(first + 2, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glCallList(first + 2);
  glEndList();
  glCallList(first + 2);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], float(get_int(GL_MAX_LIST_NESTING)));
  // glCallLists adds the base.
  glLoadIdentity();
  const GLubyte offsets[2] = {2, 2};
  glListBase(first);
  glCallLists(2, GL_UNSIGNED_BYTE, offsets);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 2.0f * float(get_int(GL_MAX_LIST_NESTING)));
  glDeleteLists(first, 3);
  EXPECT_EQ(glIsList(first + 1), GL_FALSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, SharedListsAcrossContexts) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(GL_CULL_FACE);
  glEndList();
  std::vector<std::uint8_t> other(16 * 16 * 4);
  OSMesaContext shared = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, context_);
  OSMesaContext alone = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  ASSERT_NE(shared, nullptr);
  ASSERT_NE(alone, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(shared, other.data(), GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_EQ(glIsList(list), GL_TRUE);
  EXPECT_EQ(get_int(GL_DEPTH_BITS), 16);
  ASSERT_TRUE(OSMesaMakeCurrent(alone, other.data(), GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_EQ(glIsList(list), GL_FALSE);
  OSMesaDestroyContext(shared);
  OSMesaDestroyContext(alone);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST_F(GlState, OsmesaEntryPoints) {
  EXPECT_EQ(OSMesaGetCurrentContext(), context_);
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, kWidth);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_RGBA);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  EXPECT_EQ(v, GL_UNSIGNED_BYTE);
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 1);
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, 0);
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
  EXPECT_GE(v, 4096);
  GLint w = 0, h = 0, format = 0;
  void* buffer = nullptr;
  ASSERT_TRUE(OSMesaGetColorBuffer(context_, &w, &h, &format, &buffer));
  EXPECT_EQ(buffer, pixels_.data());
  EXPECT_EQ(format, OSMESA_RGBA);
  // Refused bindings.
  EXPECT_FALSE(OSMesaMakeCurrent(context_, nullptr, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(context_, pixels_.data(), GL_FLOAT, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, 0, 4));
  EXPECT_EQ(OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr), nullptr);
  // Attribute lists: only what a GL 1.1 compatibility context can be.
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  const int gl3[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, 0};
  const int unknown[] = {0x9999, 1, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextAttribs(gl3, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextAttribs(unknown, nullptr), nullptr);
  const int fine[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 32, OSMESA_CONTEXT_MAJOR_VERSION, 1, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(fine, nullptr);
  ASSERT_NE(c, nullptr);
  OSMesaDestroyContext(c);
  EXPECT_EQ(OSMesaGetCurrentContext(), context_) << "destroying another context keeps this one";
  // Procedure addresses are the exported functions.
  EXPECT_EQ(reinterpret_cast<void*>(OSMesaGetProcAddress("glBegin")), reinterpret_cast<void*>(&glBegin));
  EXPECT_EQ(reinterpret_cast<void*>(OSMesaGetProcAddress("OSMesaMakeCurrent")),
            reinterpret_cast<void*>(&OSMesaMakeCurrent));
  EXPECT_EQ(OSMesaGetProcAddress("glCreateShader"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(""), nullptr);
  // Releasing: GL calls without a context do nothing.
  EXPECT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  glEnable(GL_LIGHTING);
  glBegin(GL_TRIANGLES);
  glVertex3f(0, 0, 0);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
}

}  // namespace
