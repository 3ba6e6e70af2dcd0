/* Flat shading over every polygon primitive: triangles, a strip, a fan, quads, a quad strip
   and a polygon, each vertex a different colour, unlit in the top row and lit (per-vertex
   normals, so each provoking vertex lights differently) in the bottom row. The provoking vertex
   decides each face's colour (GL 2.1 table 2.12). */
#include "conformance.h"

#include <math.h>

static void vertex(int k, float x, float y) {
  /* Distinct colours and normals per vertex index. */
  const float r = (float)((k * 37) % 11) / 10.0f, g = (float)((k * 53) % 7) / 6.0f, b = (float)((k * 19) % 5) / 4.0f;
  glColor3f(r, g, b);
  glNormal3f(0.6f * (r - 0.5f), 0.6f * (g - 0.5f), 1.0f);
  glVertex2f(x, y);
}

static void primitives(void) {
  int k;
  glPushMatrix();
  glBegin(GL_TRIANGLES);
  vertex(0, 0.0f, 0.0f); vertex(1, 0.9f, 0.1f); vertex(2, 0.2f, 0.9f);
  vertex(3, 0.9f, 0.2f); vertex(4, 0.9f, 0.9f); vertex(5, 0.3f, 0.95f);
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLE_STRIP);
  for (k = 0; k < 6; ++k) vertex(k + 6, 0.15f * (float)k + 0.05f, (k % 2) ? 0.1f : 0.9f);
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLE_FAN);
  vertex(12, 0.5f, 0.5f);
  for (k = 0; k < 6; ++k) {
    const double a = 0.3 + 1.1 * k;
    vertex(13 + k, 0.5f + 0.45f * (float)cos(a), 0.5f + 0.45f * (float)sin(a));
  }
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glBegin(GL_QUADS);
  vertex(20, 0.05f, 0.05f); vertex(21, 0.45f, 0.1f); vertex(22, 0.5f, 0.5f); vertex(23, 0.1f, 0.45f);
  vertex(24, 0.5f, 0.5f); vertex(25, 0.95f, 0.55f); vertex(26, 0.9f, 0.95f); vertex(27, 0.55f, 0.9f);
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glBegin(GL_QUAD_STRIP);
  for (k = 0; k < 8; ++k) vertex(30 + k, 0.05f + 0.3f * (float)(k / 2), (k % 2) ? 0.1f : 0.85f + 0.05f * (float)(k / 2 % 2));
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glBegin(GL_POLYGON);
  for (k = 0; k < 7; ++k) {
    const double a = 0.5 + 0.9 * k;
    vertex(40 + k, 0.5f + 0.45f * (float)cos(a), 0.5f + 0.45f * (float)sin(a));
  }
  glEnd();
  glPopMatrix();
}

int main(int argc, char** argv) {
  static const float light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  ConfFrame frame;
  conf_init(&frame, 240, 96);
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0.0, 6.0, 0.0, 2.4, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glShadeModel(GL_FLAT);
  glTranslatef(0.0f, 1.3f, 0.0f);
  primitives();
  glTranslatef(0.0f, -1.2f, 0.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  primitives();
  return conf_finish(&frame, argc, argv);
}
