/* Client vertex arrays: glDrawArrays and glDrawElements (UNSIGNED_BYTE, SHORT and INT indices)
   over a lit torus with per-vertex colours (GL_COLOR_MATERIAL), glArrayElement inside
   glBegin/glEnd, glInterleavedArrays (GL_C4UB_V3F, GL_N3F_V3F, GL_C3F_V3F), integer and double
   array types, a stride, and arrays compiled into a display list. */
#include "conformance.h"

#include <math.h>

#define MAJOR 24
#define MINOR 12
static float positions[(MAJOR + 1) * (MINOR + 1)][3];
static float normals[(MAJOR + 1) * (MINOR + 1)][3];
static unsigned char colours[(MAJOR + 1) * (MINOR + 1)][4];

static void make_torus(void) {
  int i, j;
  for (i = 0; i <= MAJOR; ++i)
    for (j = 0; j <= MINOR; ++j) {
      const double u = 2 * 3.14159265358979 * i / MAJOR, v = 2 * 3.14159265358979 * j / MINOR;
      const int k = i * (MINOR + 1) + j;
      normals[k][0] = (float)(cos(v) * cos(u));
      normals[k][1] = (float)(cos(v) * sin(u));
      normals[k][2] = (float)sin(v);
      positions[k][0] = (float)((0.6 + 0.25 * cos(v)) * cos(u));
      positions[k][1] = (float)((0.6 + 0.25 * cos(v)) * sin(u));
      positions[k][2] = (float)(0.25 * sin(v));
      colours[k][0] = (unsigned char)(128 + 127 * cos(u));
      colours[k][1] = (unsigned char)(128 + 127 * sin(v));
      colours[k][2] = (unsigned char)(200);
      colours[k][3] = 255;
    }
}

int main(int argc, char** argv) {
  static const float light_position[4] = {0.5f, 0.8f, 1.0f, 0.0f};
  static unsigned int strip_uint[(MINOR + 1) * 2];
  static unsigned short tris_ushort[MAJOR * MINOR * 6];
  static const unsigned char quad_ubyte[4] = {0, 1, 2, 3};
  static const GLint int_square[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  static const GLdouble double_square[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  static const struct {
    unsigned char c[4];
    float v[3];
  } c4ub_v3f[3] = {{{255, 0, 0, 255}, {0, 0, 0}}, {{0, 255, 0, 255}, {1, 0, 0}}, {{0, 0, 255, 255}, {0.5f, 1, 0}}};
  static const float n3f_v3f[3][6] = {{0, 0, 1, 0, 0, 0}, {0.5f, 0, 1, 1, 0, 0}, {0, 0.5f, 1, 0.5f, 1, 0}};
  static const float c3f_v3f[4][6] = {{1, 1, 0, 0, 0, 0}, {0, 1, 1, 1, 0, 0}, {1, 0, 1, 1, 1, 0}, {1, 1, 1, 0, 1, 0}};
  static const float strided[4][5] = {{0, 0, 9, 9, 9}, {1, 0, 9, 9, 9}, {1, 1, 9, 9, 9}, {0, 1, 9, 9, 9}};
  ConfFrame frame;
  GLuint list;
  int i, j, n = 0;
  make_torus();
  conf_init(&frame, 192, 128);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-3.0, 3.0, -2.0, 2.0, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);

  glVertexPointer(3, GL_FLOAT, 0, positions);
  glNormalPointer(GL_FLOAT, 0, normals);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  /* Torus 1: glDrawElements with GL_UNSIGNED_SHORT triangles. */
  for (i = 0; i < MAJOR; ++i)
    for (j = 0; j < MINOR; ++j) {
      const unsigned short a = (unsigned short)(i * (MINOR + 1) + j), b = (unsigned short)((i + 1) * (MINOR + 1) + j);
      tris_ushort[n++] = a; tris_ushort[n++] = b; tris_ushort[n++] = (unsigned short)(b + 1);
      tris_ushort[n++] = a; tris_ushort[n++] = (unsigned short)(b + 1); tris_ushort[n++] = (unsigned short)(a + 1);
    }
  glPushMatrix();
  glTranslatef(-1.8f, 0.9f, 0.0f);
  glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
  glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, tris_ushort);
  glPopMatrix();

  /* Torus 2: one triangle strip per ring with GL_UNSIGNED_INT indices, compiled in a list. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  for (i = 0; i < MAJOR; ++i) {
    for (j = 0; j <= MINOR; ++j) {
      strip_uint[2 * j] = (unsigned int)((i + 1) * (MINOR + 1) + j);
      strip_uint[2 * j + 1] = (unsigned int)(i * (MINOR + 1) + j);
    }
    glDrawElements(GL_TRIANGLE_STRIP, 2 * (MINOR + 1), GL_UNSIGNED_INT, strip_uint);
  }
  glEndList();
  glPushMatrix();
  glTranslatef(0.0f, 0.9f, 0.0f);
  glRotatef(-50.0f, 1.0f, 1.0f, 0.0f);
  glCallList(list);
  glPopMatrix();

  /* Torus 3: glArrayElement inside glBegin/glEnd (quad strips), flat shaded. */
  glShadeModel(GL_FLAT);
  glPushMatrix();
  glTranslatef(1.8f, 0.9f, 0.0f);
  glRotatef(70.0f, 0.0f, 1.0f, 0.0f);
  for (i = 0; i < MAJOR; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= MINOR; ++j) {
      glArrayElement((i + 1) * (MINOR + 1) + j);
      glArrayElement(i * (MINOR + 1) + j);
    }
    glEnd();
  }
  glPopMatrix();
  glShadeModel(GL_SMOOTH);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glNormal3f(0.0f, 0.0f, 1.0f);

  /* Interleaved arrays and other types along the bottom. */
  glPushMatrix();
  glTranslatef(-2.8f, -1.6f, 0.0f);
  glInterleavedArrays(GL_C4UB_V3F, 0, c4ub_v3f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glTranslatef(1.1f, 0.0f, 0.0f);
  glColor3f(0.8f, 0.8f, 0.3f);
  glInterleavedArrays(GL_N3F_V3F, 0, n3f_v3f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glTranslatef(1.1f, 0.0f, 0.0f);
  glInterleavedArrays(GL_C3F_V3F, 0, c3f_v3f);
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, quad_ubyte);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glColor3f(0.3f, 0.9f, 0.5f);
  glTranslatef(1.1f, 0.0f, 0.0f);
  glVertexPointer(2, GL_INT, 0, int_square);
  glDrawArrays(GL_POLYGON, 0, 4);
  glTranslatef(1.1f, 0.0f, 0.0f);
  glColor3f(0.9f, 0.4f, 0.6f);
  glVertexPointer(3, GL_DOUBLE, 0, double_square);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glTranslatef(1.1f, 0.0f, 0.0f);
  glColor3f(0.5f, 0.6f, 1.0f);
  glVertexPointer(2, GL_FLOAT, 5 * sizeof(float), strided);
  glDrawArrays(GL_QUADS, 0, 4);
  glPopMatrix();
  glDisableClientState(GL_VERTEX_ARRAY);
  glDeleteLists(list, 1);
  return conf_finish(&frame, argc, argv);
}
