// Random call sequences, seeded and bounded: each step calls one GL or OSMesa entry point with
// arguments drawn from pools of legal, illegal and non-finite values (unknown enums, negative
// sizes, NaN, huge numbers, calls inside glBegin/glEnd and display lists). Pointer arguments
// always point at buffers large enough for what the arguments ask, as a correct program's
// would. The properties: nothing crashes (CI also runs this under ASan and UBSan), glGetError
// only ever returns a GL error code, and after the sequence a known state renders correctly.
#include "gl_fixture.hpp"

#include <climits>
#include <cmath>
#include <limits>
#include <random>

namespace {

class Fuzzer {
public:
  explicit Fuzzer(std::uint32_t seed) : rng_(seed) {
    for (auto& f : floats_) f = real();
    for (auto& i : ints_) i = integer();
    for (std::size_t k = 0; k < sizeof arrays_ / sizeof arrays_[0]; ++k) arrays_[k] = std::uniform_real_distribution<double>(-2, 2)(rng_);
    for (std::size_t k = 0; k < 64; ++k) {
      ubyte_indices_[k] = GLubyte(k % 32);
      ushort_indices_[k] = GLushort((k * 7) % 32);
      uint_indices_[k] = GLuint((k * 13) % 32);
      list_names_[k] = GLubyte(k % 9);
    }
  }

  void step() {
    switch (pick(48)) {
      case 0: glEnable(enumeration()); break;
      case 1: glDisable(enumeration()); break;
      case 2: glBegin(enumeration()); break;
      case 3: glEnd(); break;
      case 4: for (int k = pick(6); k > 0; --k) glVertex3f(real(), real(), real()); break;
      case 5: glVertex4fv(floats_); break;
      case 6: glNormal3f(real(), real(), real()); break;
      case 7: glColor4f(real(), real(), real(), real()); break;
      case 8: glColor3ub(GLubyte(integer()), GLubyte(integer()), GLubyte(integer())); break;
      case 9: glLightf(enumeration(), enumeration(), real()); break;
      case 10: glLightfv(enumeration(), enumeration(), floats_); break;
      case 11: glLightiv(enumeration(), enumeration(), ints_); break;
      case 12: glLightModelfv(enumeration(), floats_); break;
      case 13: glLightModeli(enumeration(), integer()); break;
      case 14: glMaterialfv(enumeration(), enumeration(), floats_); break;
      case 15: glMaterialf(enumeration(), enumeration(), real()); break;
      case 16: glColorMaterial(enumeration(), enumeration()); break;
      case 17: glShadeModel(enumeration()); break;
      case 18: glMatrixMode(enumeration()); break;
      case 19: pick(2) ? glPushMatrix() : glPopMatrix(); break;
      case 20: glLoadMatrixf(floats_); break;
      case 21: glMultMatrixd(arrays_); break;
      case 22: glRotatef(real(), real(), real(), real()); break;
      case 23: glTranslated(real(), real(), real()); break;
      case 24: glScalef(real(), real(), real()); break;
      case 25: glFrustum(real(), real(), real(), real(), real(), real()); break;
      case 26: glOrtho(real(), real(), real(), real(), real(), real()); break;
      case 27: glViewport(integer(), integer(), integer(), integer()); break;
      case 28: glScissor(integer(), integer(), integer(), integer()); break;
      case 29: glDepthRange(real(), real()); break;
      case 30: glClearColor(real(), real(), real(), real()); glClear(GLbitfield(integer())); break;
      case 31: glDepthFunc(enumeration()); glDepthMask(GLboolean(pick(2))); break;
      case 32: glColorMask(GLboolean(pick(2)), GLboolean(pick(2)), GLboolean(pick(2)), GLboolean(pick(2))); break;
      case 33: glCullFace(enumeration()); glFrontFace(enumeration()); glPolygonMode(enumeration(), enumeration()); break;
      case 34: glHint(enumeration(), enumeration()); break;
      case 35: {
        GLfloat out[16];
        GLint iout[16];
        GLboolean bout[16];
        const GLenum e = enumeration();
        glGetFloatv(e, out);
        glGetIntegerv(e, iout);
        glGetBooleanv(e, bout);
        glGetLightfv(enumeration(), enumeration(), out);
        glGetMaterialiv(enumeration(), enumeration(), iout);
        glIsEnabled(e);
        glGetString(e);
        break;
      }
      case 36: {
        // Pack parameters stay small so that the buffer below holds any read they allow.
        const GLint values[] = {-1, 0, 1, 2, 3, 4, 8};
        glPixelStorei(enumeration(), values[pick(7)]);
        glReadPixels(pick(80) - 8, pick(80) - 8, pick(11) - 2, pick(11) - 2, enumeration(), enumeration(), readback_);
        break;
      }
      case 37: {
        const GLint sizes[] = {-1, 0, 1, 2, 3, 4, 5};
        const GLsizei strides[] = {-4, 0, 8, 16, 32, 64};
        const void* p = pick(8) ? static_cast<const void*>(arrays_) : nullptr;
        switch (pick(4)) {
          case 0: glVertexPointer(sizes[pick(7)], enumeration(), strides[pick(6)], p); break;
          case 1: glNormalPointer(enumeration(), strides[pick(6)], p); break;
          case 2: glColorPointer(sizes[pick(7)], enumeration(), strides[pick(6)], p); break;
          default: glTexCoordPointer(sizes[pick(7)], enumeration(), strides[pick(6)], p); break;
        }
        break;
      }
      case 38: pick(2) ? glEnableClientState(enumeration()) : glDisableClientState(enumeration()); break;
      case 39: glDrawArrays(enumeration(), pick(18) - 1, pick(20) - 2); break;
      case 40: {
        const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT};
        const GLenum type = types[pick(4)];
        const void* indices = type == GL_UNSIGNED_BYTE ? static_cast<const void*>(ubyte_indices_)
                              : type == GL_UNSIGNED_SHORT ? static_cast<const void*>(ushort_indices_)
                                                          : static_cast<const void*>(uint_indices_);
        glDrawElements(enumeration(), pick(40) - 2, type, indices);
        break;
      }
      case 41: glArrayElement(pick(34) - 1); break;
      case 42: glInterleavedArrays(GLenum(GL_V2F + pick(16) - 1), GLsizei(pick(3) * 16), arrays_); break;
      case 43: glNewList(GLuint(pick(10)), enumeration()); break;
      case 44: glEndList(); break;
      case 45: glCallList(GLuint(pick(10))); glIsList(GLuint(pick(10))); break;
      case 46: {
        const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_INT, GL_FLOAT, GL_2_BYTES, GL_4_BYTES, GL_DOUBLE};
        glListBase(GLuint(pick(3)));
        glCallLists(pick(10) - 1, types[pick(7)], list_names_);
        break;
      }
      default: {
        glGenLists(pick(6) - 1);
        glDeleteLists(GLuint(pick(10)), pick(6) - 1);
        glFlush();
        break;
      }
    }
    const GLenum e = glGetError();
    const bool known = e == GL_NO_ERROR || e == GL_INVALID_ENUM || e == GL_INVALID_VALUE || e == GL_INVALID_OPERATION ||
                       e == GL_STACK_OVERFLOW || e == GL_STACK_UNDERFLOW || e == GL_OUT_OF_MEMORY;
    EXPECT_TRUE(known) << "glGetError returned 0x" << std::hex << e;
  }

private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  GLenum enumeration() {
    static const GLenum pool[] = {
        0, GL_LIGHTING, GL_LIGHT0, GL_LIGHT0 + 7, GL_LIGHT0 + 8, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
        GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_DITHER, GL_BLEND, GL_TEXTURE_2D, GL_POINTS, GL_LINES,
        GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
        GL_POLYGON, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
        GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION, GL_EMISSION,
        GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
        GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR, GL_FRONT, GL_BACK,
        GL_FRONT_AND_BACK, GL_FLAT, GL_SMOOTH, GL_PHONG_WIN, GL_PHONG_HINT_WIN, GL_NICEST, GL_FASTEST,
        GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_NEVER, GL_LESS, GL_ALWAYS, GL_GEQUAL, GL_CW, GL_CCW, GL_FILL,
        GL_LINE, GL_POINT, GL_RGBA, GL_RGB, GL_LUMINANCE, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE,
        GL_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_VERTEX_ARRAY,
        GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_COMPILE, GL_COMPILE_AND_EXECUTE,
        GL_MODELVIEW_MATRIX, GL_VIEWPORT, GL_CURRENT_COLOR, GL_COLOR_WRITEMASK, GL_DEPTH_RANGE, GL_PACK_ALIGNMENT,
        GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_VENDOR, GL_EXTENSIONS,
        GL_PERSPECTIVE_CORRECTION_HINT, GL_POLYGON_MODE, 0x1234, 0xffffffffu};
    return pool[pick(int(sizeof pool / sizeof pool[0]))];
  }

  float real() {
    static const float pool[] = {0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 90.0f, 90.5f, 128.0f, 129.0f, 180.0f, -0.0f,
                                 1e-30f, 1e30f, -1e30f, std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
    if (pick(3) == 0) return std::uniform_real_distribution<float>(-3.0f, 3.0f)(rng_);
    return pool[pick(int(sizeof pool / sizeof pool[0]))];
  }

  GLint integer() {
    static const GLint pool[] = {0, 1, -1, 2, 3, 4, 7, 8, 16, 64, 255, 4096, 65536, INT_MAX, INT_MIN};
    if (pick(3) == 0) return std::uniform_int_distribution<GLint>(-100, 100)(rng_);
    return pool[pick(int(sizeof pool / sizeof pool[0]))];
  }

  std::mt19937 rng_;
  GLfloat floats_[16];
  GLint ints_[16];
  // 64 elements of up to 64 bytes each, any type: every pointer command may point here.
  GLdouble arrays_[1024];
  GLubyte ubyte_indices_[64];
  GLushort ushort_indices_[64];
  GLuint uint_indices_[64];
  GLubyte list_names_[64];
  // Reads are at most 8 x 8 pixels, 4 components of 4 bytes, with rows, skips and alignment of at
  // most 8: 8 * 136 + 8 * 16 + 8 * 136 bytes.
  unsigned char readback_[4096];
};

using GlFuzz = GlTest;

TEST_F(GlFuzz, RandomCallSequencesNeverBreakTheContext) {
  for (std::uint32_t seed : {1u, 2u, 3u, 20240611u}) {
    SCOPED_TRACE(seed);
    Fuzzer fuzzer(seed);
    for (int i = 0; i < 20000; ++i) fuzzer.step();
    // Leave any glBegin and list, then set a known state: it must draw as usual.
    glEnd();
    glEndList();
    glGetError();
    for (GLenum cap : {GL_LIGHTING, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_COLOR_MATERIAL})
      glDisable(cap);
    for (GLenum a : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY}) glDisableClientState(a);
    for (GLenum mode : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) {
      glMatrixMode(mode);
      glLoadIdentity();
    }
    glMatrixMode(GL_MODELVIEW);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(0, 0, kWidth, kHeight);
    glDepthRange(0.0, 1.0);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    full_screen_quad();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const std::array<int, 4> p = pixel(20, 40);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[1], 255);
  }
}

}  // namespace
