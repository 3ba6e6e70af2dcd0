/* The GL error program: a list of wrong (and a few right) calls, glGetError after each, checked
   against the error the specification requires (GL 2.1 sections 2.5, 2.6.3 and the command
   descriptions; spec/lighting.md section 8). Each line states the spec's error; where Mesa
   22.3 answers differently the line also names Mesa's answer and why, and the Mesa build checks
   that answer instead, so the same program proves both. Prints one line per call; exits 1 on
   any mismatch. Also checks that an erroneous call changes nothing. */
#include "conformance.h"

#include <stdio.h>
#include <stdlib.h>

static int failures;
static int checks;

static const char* name(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown";
  }
}

#ifdef CONFORMANCE_MESA
#define IMPLEMENTATION_EXPECTS(spec, mesa) (mesa)
#else
#define IMPLEMENTATION_EXPECTS(spec, mesa) (spec)
#endif

/* Runs `call`, reads glGetError, compares with the spec's error (or Mesa's, where `why` says
   Mesa differs). */
static void report(const char* text, GLenum spec, GLenum mesa, const char* why) {
  const GLenum got = glGetError();
  const GLenum expected = IMPLEMENTATION_EXPECTS(spec, mesa);
  const int ok = got == expected;
  ++checks;
  if (!ok) ++failures;
  printf("%-62s spec %-22s got %-22s %s", text, name(spec), name(got), ok ? "ok" : "MISMATCH");
  if (spec != mesa) printf("  [Mesa: %s: %s]", name(mesa), why);
  printf("\n");
}

#define SCALAR_FORMS "Mesa's scalar glLight/glLightModel/glMaterial pass (param, 0, 0, 0) on to the vector form"

#define CHECK(spec, call) \
  do { call; report(#call, spec, spec, ""); } while (0)
#define CHECK_MESA(spec, mesa, why, call) \
  do { call; report(#call, spec, mesa, why); } while (0)
/* The call between glBegin and glEnd; the error is read after glEnd (glGetError itself is not
   allowed inside). */
#define CHECK_INSIDE(spec, call) \
  do { glBegin(GL_TRIANGLES); call; glEnd(); report("glBegin; " #call "; glEnd", spec, spec, ""); } while (0)

static void check_value(const char* what, float got, float expected) {
  ++checks;
  if (got != expected) ++failures;
  printf("%-62s expect %-11g got %-11g %s\n", what, (double)expected, (double)got, got == expected ? "ok" : "MISMATCH");
}

int main(int argc, char** argv) {
  static const float v4[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLubyte indices[3] = {0, 1, 2};
  static const float vertices[9] = {0};
  float f4[16]; /* room for a matrix */
  GLint i4[4];
  GLint depth = 0, max_depth = 0, k;
  GLuint list;
  ConfFrame frame;
  unsigned char pixel[16];
  (void)argc;
  (void)argv;
  conf_init(&frame, 8, 8);

  printf("-- glLight: values out of range and enums (spec/lighting.md 8)\n");
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f));
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f));
  CHECK(GL_NO_ERROR, glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f));
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.5f));
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0f));
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179.0f));
  CHECK(GL_NO_ERROR, glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f));
  CHECK(GL_NO_ERROR, glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f));
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, -0.5f));
  CHECK(GL_INVALID_VALUE, glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -1.0f));
  CHECK(GL_INVALID_VALUE, glLighti(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, -1));
  CHECK(GL_INVALID_ENUM, glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f));
  CHECK_MESA(GL_INVALID_ENUM, GL_NO_ERROR, SCALAR_FORMS, glLightf(GL_LIGHT0, GL_POSITION, 1.0f));
  CHECK_MESA(GL_INVALID_ENUM, GL_NO_ERROR, SCALAR_FORMS, glLightf(GL_LIGHT0, GL_AMBIENT, 1.0f));
  CHECK_MESA(GL_INVALID_ENUM, GL_NO_ERROR, SCALAR_FORMS, glLighti(GL_LIGHT0, GL_SPOT_DIRECTION, 0));
  CHECK(GL_INVALID_ENUM, glLightfv(GL_LIGHT0, GL_SHININESS, v4));
  CHECK(GL_INVALID_ENUM, glLightfv(GL_LIGHT0, 0x1234, v4));
  CHECK(GL_INVALID_ENUM, glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f4));
  CHECK(GL_INVALID_ENUM, glGetLightfv(GL_LIGHT0, GL_SHININESS, f4));
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45.0f);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 100.0f);
  glGetError();
  glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, f4);
  check_value("the cutoff stays 45 after glLightf(cutoff, 100)", f4[0], 45.0f);

  printf("-- glLightModel\n");
  CHECK_MESA(GL_INVALID_ENUM, GL_NO_ERROR, SCALAR_FORMS, glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1.0f));
  CHECK(GL_INVALID_ENUM, glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT));
  CHECK(GL_NO_ERROR, glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR));
  CHECK(GL_INVALID_ENUM, glLightModeli(0x1234, 0));

  printf("-- glMaterial, glColorMaterial, glShadeModel\n");
  CHECK(GL_INVALID_VALUE, glMaterialf(GL_FRONT, GL_SHININESS, 128.5f));
  CHECK(GL_INVALID_VALUE, glMaterialf(GL_FRONT, GL_SHININESS, -1.0f));
  CHECK_MESA(GL_INVALID_ENUM, GL_NO_ERROR, SCALAR_FORMS, glMaterialf(GL_FRONT, GL_DIFFUSE, 1.0f));
  CHECK(GL_INVALID_ENUM, glMaterialfv(GL_LEFT, GL_DIFFUSE, v4));
  CHECK(GL_INVALID_ENUM, glMaterialfv(GL_FRONT, GL_POSITION, v4));
  CHECK(GL_INVALID_ENUM, glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f4));
  CHECK(GL_INVALID_ENUM, glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f4));
  glMaterialf(GL_BACK, GL_SHININESS, 7.0f);
  glMaterialf(GL_BACK, GL_SHININESS, 200.0f);
  glGetError();
  glGetMaterialfv(GL_BACK, GL_SHININESS, f4);
  check_value("the shininess stays 7 after glMaterialf(shininess, 200)", f4[0], 7.0f);
  CHECK(GL_INVALID_ENUM, glColorMaterial(GL_FRONT, GL_SHININESS));
  CHECK(GL_INVALID_ENUM, glColorMaterial(GL_LEFT, GL_DIFFUSE));
  CHECK(GL_INVALID_ENUM, glShadeModel(GL_SMOOTH + 5));
  CHECK_MESA(GL_NO_ERROR, GL_INVALID_ENUM, "Mesa has no GL_WIN_phong_shading", glShadeModel(GL_PHONG_WIN));
  glShadeModel(GL_SMOOTH);
  CHECK_MESA(GL_NO_ERROR, GL_INVALID_ENUM, "Mesa has no GL_WIN_phong_shading", glHint(GL_PHONG_HINT_WIN, GL_NICEST));

  printf("-- between glBegin and glEnd (GL 2.1 2.6.3)\n");
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glEndList();
  CHECK(GL_INVALID_ENUM, glBegin(0x1234));
  CHECK(GL_INVALID_OPERATION, glEnd());
  CHECK_INSIDE(GL_NO_ERROR, glMaterialf(GL_FRONT, GL_SHININESS, 10.0f));
  CHECK_INSIDE(GL_NO_ERROR, glCallList(list));
  CHECK_INSIDE(GL_NO_ERROR, glColor3f(1.0f, 0.0f, 0.0f); glNormal3f(0.0f, 1.0f, 0.0f); glVertex3f(0.0f, 0.0f, 0.0f));
  CHECK_INSIDE(GL_INVALID_OPERATION, glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f));
  CHECK_INSIDE(GL_INVALID_OPERATION, glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1));
  CHECK_INSIDE(GL_INVALID_OPERATION, glShadeModel(GL_FLAT));
  CHECK_INSIDE(GL_INVALID_OPERATION, glColorMaterial(GL_FRONT, GL_DIFFUSE));
  CHECK_INSIDE(GL_INVALID_OPERATION, glBegin(GL_TRIANGLES));
  CHECK_INSIDE(GL_INVALID_OPERATION, glEnable(GL_LIGHTING));
  CHECK_INSIDE(GL_INVALID_OPERATION, glMatrixMode(GL_PROJECTION));
  CHECK_INSIDE(GL_INVALID_OPERATION, glLoadIdentity());
  CHECK_INSIDE(GL_INVALID_OPERATION, glPushMatrix());
  CHECK_INSIDE(GL_INVALID_OPERATION, glTranslatef(1.0f, 0.0f, 0.0f));
  CHECK_INSIDE(GL_INVALID_OPERATION, glViewport(0, 0, 4, 4));
  CHECK_INSIDE(GL_INVALID_OPERATION, glClear(GL_COLOR_BUFFER_BIT));
  CHECK_INSIDE(GL_INVALID_OPERATION, glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
  CHECK_INSIDE(GL_INVALID_OPERATION, glGetIntegerv(GL_VIEWPORT, i4));
  CHECK_INSIDE(GL_INVALID_OPERATION, glNewList(list + 1, GL_COMPILE));
  CHECK_INSIDE(GL_INVALID_OPERATION, glFinish());
  {
    GLenum inside;
    glBegin(GL_TRIANGLES);
    inside = glGetError(); /* itself an error here: reports nothing */
    glEnd();
    ++checks;
    if (inside != GL_NO_ERROR) ++failures;
    printf("%-62s spec %-22s got %-22s %s\n", "glGetError() inside glBegin/glEnd returns", name(GL_NO_ERROR),
           name(inside), inside == GL_NO_ERROR ? "ok" : "MISMATCH");
    report("... and records GL_INVALID_OPERATION, read after glEnd()", GL_INVALID_OPERATION, GL_INVALID_OPERATION, "");
  }

  printf("-- matrices\n");
  CHECK(GL_INVALID_ENUM, glMatrixMode(0x1234));
  glMatrixMode(GL_PROJECTION);
  CHECK(GL_STACK_UNDERFLOW, glPopMatrix());
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max_depth);
  for (k = 1; k < max_depth; ++k) glPushMatrix();
  glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  report("push to GL_MAX_PROJECTION_STACK_DEPTH", GL_NO_ERROR, GL_NO_ERROR, "");
  CHECK(GL_STACK_OVERFLOW, glPushMatrix());
  for (k = 1; k < max_depth; ++k) glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max_depth);
  for (k = 1; k < max_depth; ++k) glPushMatrix();
  CHECK(GL_STACK_OVERFLOW, glPushMatrix());
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  check_value("the modelview depth stays at its maximum", (float)depth, (float)max_depth);
  for (k = 1; k < max_depth; ++k) glPopMatrix();
  CHECK(GL_INVALID_VALUE, glFrustum(-1, 1, -1, 1, 0, 10));
  CHECK(GL_INVALID_VALUE, glFrustum(-1, 1, -1, 1, -1, 10));
  CHECK(GL_INVALID_VALUE, glFrustum(1, 1, -1, 1, 1, 10));
  CHECK(GL_INVALID_VALUE, glFrustum(-1, 1, -1, 1, 2, 2));
  CHECK(GL_INVALID_VALUE, glOrtho(-1, 1, 2, 2, -1, 1));
  glGetFloatv(GL_MODELVIEW_MATRIX, f4);
  check_value("the modelview stays the identity after them", f4[0], 1.0f);

  printf("-- state\n");
  CHECK(GL_INVALID_ENUM, glEnable(0x1234));
  CHECK_MESA(GL_INVALID_ENUM, GL_NO_ERROR, "Mesa accepts the client array enums in glEnable",
             glEnable(GL_VERTEX_ARRAY));
  glDisableClientState(GL_VERTEX_ARRAY);
  CHECK(GL_INVALID_ENUM, glIsEnabled(0x1234));
  CHECK(GL_INVALID_ENUM, glDepthFunc(GL_NEVER - 1));
  CHECK(GL_INVALID_ENUM, glCullFace(GL_CW));
  CHECK(GL_INVALID_ENUM, glFrontFace(GL_FRONT));
  CHECK(GL_INVALID_ENUM, glPolygonMode(GL_FRONT, GL_TRIANGLES));
  CHECK(GL_INVALID_ENUM, glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_LESS));
  CHECK(GL_INVALID_ENUM, glHint(0x1234, GL_NICEST));
  CHECK(GL_INVALID_VALUE, glViewport(0, 0, -1, 1));
  CHECK(GL_INVALID_VALUE, glScissor(0, 0, 1, -1));
  CHECK(GL_INVALID_VALUE, glClear(0x00100000));
  CHECK(GL_INVALID_ENUM, glGetIntegerv(0x1234, i4));
  CHECK(GL_INVALID_ENUM, glGetString(0x1234));
  CHECK(GL_INVALID_VALUE, glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
  CHECK_MESA(GL_INVALID_ENUM, GL_INVALID_OPERATION, "Mesa reports an unknown format as a bad format/type pair",
             glReadPixels(0, 0, 1, 1, GL_LIGHTING, GL_UNSIGNED_BYTE, pixel));
  CHECK(GL_INVALID_ENUM, glReadPixels(0, 0, 1, 1, GL_RGBA, GL_LIGHTING, pixel));
  glGetIntegerv(GL_VIEWPORT, i4);
  check_value("the viewport width stays 8", (float)i4[2], 8.0f);

  printf("-- client arrays\n");
  CHECK(GL_INVALID_VALUE, glVertexPointer(1, GL_FLOAT, 0, vertices));
  CHECK(GL_INVALID_ENUM, glVertexPointer(3, GL_UNSIGNED_BYTE, 0, vertices));
  CHECK(GL_INVALID_VALUE, glVertexPointer(3, GL_FLOAT, -1, vertices));
  CHECK(GL_INVALID_VALUE, glColorPointer(2, GL_FLOAT, 0, vertices));
  CHECK(GL_INVALID_ENUM, glNormalPointer(GL_UNSIGNED_BYTE, 0, vertices));
  CHECK(GL_INVALID_ENUM, glEnableClientState(GL_LIGHTING));
  CHECK(GL_INVALID_ENUM, glInterleavedArrays(0x1234, 0, vertices));
  glVertexPointer(3, GL_FLOAT, 0, vertices);
  glEnableClientState(GL_VERTEX_ARRAY);
  CHECK(GL_INVALID_ENUM, glDrawArrays(0x1234, 0, 3));
  CHECK(GL_INVALID_VALUE, glDrawArrays(GL_TRIANGLES, 0, -1));
  CHECK(GL_INVALID_ENUM, glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, indices));
  CHECK(GL_INVALID_VALUE, glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, indices));
  CHECK(GL_NO_ERROR, glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices));
  glDisableClientState(GL_VERTEX_ARRAY);

  printf("-- display lists (GL 2.1 5.4)\n");
  CHECK(GL_INVALID_VALUE, glNewList(0, GL_COMPILE));
  CHECK(GL_INVALID_ENUM, glNewList(list, GL_FLAT));
  CHECK(GL_INVALID_OPERATION, glEndList());
  CHECK(GL_INVALID_VALUE, glGenLists(-1));
  CHECK(GL_INVALID_VALUE, glDeleteLists(list, -1));
  CHECK(GL_INVALID_VALUE, glCallLists(-1, GL_UNSIGNED_BYTE, indices));
  CHECK(GL_INVALID_ENUM, glCallLists(1, GL_DOUBLE, indices));
  glNewList(list, GL_COMPILE);
  CHECK(GL_INVALID_OPERATION, glNewList(list + 1, GL_COMPILE));
  glShadeModel(0x1234); /* compiled: its error belongs to the execution */
  glEndList();
  report("a bad enum compiled into a list: no error at compile time", GL_NO_ERROR, GL_NO_ERROR, "");
  CHECK(GL_INVALID_ENUM, glCallList(list));
  CHECK(GL_NO_ERROR, glIsList(list));
  glDeleteLists(list, 1);
  check_value("glIsList after glDeleteLists", (float)glIsList(list), 0.0f);

  printf("-- the first error sticks until read\n");
  glEnable(0x1234);
  glViewport(0, 0, -1, -1);
  report("glEnable(0x1234); glViewport(0, 0, -1, -1)", GL_INVALID_ENUM, GL_INVALID_ENUM, "");
  report("then nothing is left", GL_NO_ERROR, GL_NO_ERROR, "");

  printf("%d checks, %d mismatches\n", checks, failures);
  OSMesaDestroyContext(frame.context);
  free(frame.pixels);
  return failures == 0 ? 0 : 1;
}
