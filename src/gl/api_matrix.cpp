// GL matrix entry points (GL 2.1 section 2.11.2): glMatrixMode, load, multiply, push/pop
// (modelview depth 32, projection and texture depth 2, with GL_STACK_OVERFLOW/UNDERFLOW),
// translate, rotate, scale, glFrustum and glOrtho. Matrices are column-major, as GL's.
#include "context.hpp"

#include <cmath>

using namespace shade::gl;

namespace {

template <class T> glm::mat4 to_mat4(const T* m) {
  glm::mat4 r;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) r[col][row] = float(m[col * 4 + row]);
  return r;
}

void multiply(Context& c, const glm::mat4& m, const char* where) {
  if (!outside_begin_end(c, where)) return;
  glm::mat4& top = c.current_stack().top();
  top = top * m;
}

// GL 2.1 equation (2.8): rotation by `angle` degrees about (x, y, z), normalized. A zero axis
// leaves the matrix unchanged, as Mesa does (the spec leaves it undefined).
glm::mat4 rotation(double angle, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  glm::mat4 r(1.0f);
  if (!(len > 0.0) || !std::isfinite(len)) return r;
  x /= len;
  y /= len;
  z /= len;
  const double a = angle * (3.14159265358979323846 / 180.0);
  const double s = std::sin(a), co = std::cos(a), t = 1.0 - co;
  r[0][0] = float(x * x * t + co);
  r[0][1] = float(y * x * t + z * s);
  r[0][2] = float(x * z * t - y * s);
  r[1][0] = float(x * y * t - z * s);
  r[1][1] = float(y * y * t + co);
  r[1][2] = float(y * z * t + x * s);
  r[2][0] = float(x * z * t + y * s);
  r[2][1] = float(y * z * t - x * s);
  r[2][2] = float(z * z * t + co);
  return r;
}

glm::mat4 translation(double x, double y, double z) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(float(x), float(y), float(z), 1.0f);
  return m;
}

glm::mat4 scaling(double x, double y, double z) {
  glm::mat4 m(1.0f);
  m[0][0] = float(x);
  m[1][1] = float(y);
  m[2][2] = float(z);
  return m;
}

void frustum(Context& c, double l, double r, double b, double t, double n, double f) {
  if (!outside_begin_end(c, "glFrustum")) return;
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) {
    set_error(c, GL_INVALID_VALUE, "glFrustum");
    return;
  }
  glm::mat4 m(0.0f);  // GL 2.1 equation (2.9), computed in double
  m[0][0] = float(2.0 * n / (r - l));
  m[1][1] = float(2.0 * n / (t - b));
  m[2][0] = float((r + l) / (r - l));
  m[2][1] = float((t + b) / (t - b));
  m[2][2] = float(-(f + n) / (f - n));
  m[2][3] = -1.0f;
  m[3][2] = float(-2.0 * f * n / (f - n));
  multiply(c, m, "glFrustum");
}

void ortho(Context& c, double l, double r, double b, double t, double n, double f) {
  if (!outside_begin_end(c, "glOrtho")) return;
  if (l == r || b == t || n == f) {
    set_error(c, GL_INVALID_VALUE, "glOrtho");
    return;
  }
  glm::mat4 m(1.0f);  // GL 2.1 equation (2.10)
  m[0][0] = float(2.0 / (r - l));
  m[1][1] = float(2.0 / (t - b));
  m[2][2] = float(-2.0 / (f - n));
  m[3][0] = float(-(r + l) / (r - l));
  m[3][1] = float(-(t + b) / (t - b));
  m[3][2] = float(-(f + n) / (f - n));
  multiply(c, m, "glOrtho");
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMatrixMode(GLenum mode) {
  dispatch([=](Context& c) {
    if (!outside_begin_end(c, "glMatrixMode")) return;
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
      set_error(c, GL_INVALID_ENUM, "glMatrixMode");
      return;
    }
    c.matrix_mode = mode;
  });
}

GLAPI void GLAPIENTRY glLoadIdentity(void) {
  dispatch([](Context& c) {
    if (!outside_begin_end(c, "glLoadIdentity")) return;
    c.current_stack().top() = glm::mat4(1.0f);
  });
}

GLAPI void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  if (m == nullptr) return;
  const glm::mat4 v = to_mat4(m);
  dispatch([=](Context& c) {
    if (!outside_begin_end(c, "glLoadMatrixf")) return;
    c.current_stack().top() = v;
  });
}

GLAPI void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  if (m == nullptr) return;
  const glm::mat4 v = to_mat4(m);
  dispatch([=](Context& c) {
    if (!outside_begin_end(c, "glLoadMatrixd")) return;
    c.current_stack().top() = v;
  });
}

GLAPI void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  if (m == nullptr) return;
  const glm::mat4 v = to_mat4(m);
  dispatch([=](Context& c) { multiply(c, v, "glMultMatrixf"); });
}

GLAPI void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  if (m == nullptr) return;
  const glm::mat4 v = to_mat4(m);
  dispatch([=](Context& c) { multiply(c, v, "glMultMatrixd"); });
}

GLAPI void GLAPIENTRY glPushMatrix(void) {
  dispatch([](Context& c) {
    if (!outside_begin_end(c, "glPushMatrix")) return;
    MatrixStack& s = c.current_stack();
    if (int(s.stack.size()) >= s.max_depth) {
      set_error(c, GL_STACK_OVERFLOW, "glPushMatrix");
      return;
    }
    s.stack.push_back(s.top());
  });
}

GLAPI void GLAPIENTRY glPopMatrix(void) {
  dispatch([](Context& c) {
    if (!outside_begin_end(c, "glPopMatrix")) return;
    MatrixStack& s = c.current_stack();
    if (s.stack.size() <= 1) {
      set_error(c, GL_STACK_UNDERFLOW, "glPopMatrix");
      return;
    }
    s.stack.pop_back();
  });
}

GLAPI void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  dispatch([=](Context& c) { multiply(c, translation(double(x), double(y), double(z)), "glTranslatef"); });
}

GLAPI void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  dispatch([=](Context& c) { multiply(c, translation(x, y, z), "glTranslated"); });
}

GLAPI void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  dispatch([=](Context& c) {
    multiply(c, rotation(double(angle), double(x), double(y), double(z)), "glRotatef");
  });
}

GLAPI void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  dispatch([=](Context& c) { multiply(c, rotation(angle, x, y, z), "glRotated"); });
}

GLAPI void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  dispatch([=](Context& c) { multiply(c, scaling(double(x), double(y), double(z)), "glScalef"); });
}

GLAPI void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  dispatch([=](Context& c) { multiply(c, scaling(x, y, z), "glScaled"); });
}

GLAPI void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  dispatch([=](Context& c) { frustum(c, l, r, b, t, n, f); });
}

GLAPI void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  dispatch([=](Context& c) { ortho(c, l, r, b, t, n, f); });
}

}  // extern "C"
