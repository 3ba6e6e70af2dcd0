/* glPolygonMode: a lit sphere as a wireframe (GL_LINE on both faces), a sphere with front faces
   filled and back faces as points (the far side shows through the gaps of a cut-away), quads
   and a polygon outlined with back-face culling on, and GL_FRONT GL_LINE / GL_BACK GL_FILL on
   a mirrored (clockwise) strip. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float light_position[4] = {0.4f, 0.8f, 1.0f, 0.0f};
  ConfFrame frame;
  int k;
  conf_init(&frame, 192, 96);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-3.0, 3.0, -1.5, 1.5, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);

  glColor3f(0.9f, 0.8f, 0.3f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glPushMatrix();
  glTranslatef(-2.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  conf_sphere(0.9f, 12, 8);
  glPopMatrix();

  glColor3f(0.3f, 0.7f, 0.9f);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_POINT);
  glPushMatrix();
  glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
  conf_sphere(0.9f, 12, 8);
  glPopMatrix();

  glDisable(GL_LIGHTING);
  glEnable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glPushMatrix();
  glTranslatef(1.6f, 0.5f, 0.0f);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0); glVertex2f(0.0f, 0.0f); glVertex2f(0.5f, 0.1f); glVertex2f(0.6f, 0.7f); glVertex2f(0.1f, 0.6f);
  /* Clockwise: culled. */
  glColor3f(0, 1, 0); glVertex2f(0.8f, 0.0f); glVertex2f(0.9f, 0.6f); glVertex2f(1.3f, 0.7f); glVertex2f(1.2f, 0.1f);
  glEnd();
  glBegin(GL_POLYGON);
  glColor3f(0.6f, 0.6f, 1.0f);
  for (k = 0; k < 6; ++k) {
    static const float xy[6][2] = {{0.0f, -1.2f}, {0.6f, -1.3f}, {1.1f, -1.0f}, {1.0f, -0.4f}, {0.4f, -0.2f}, {-0.1f, -0.6f}};
    glVertex2fv(xy[k]);
  }
  glEnd();
  glDisable(GL_CULL_FACE);
  /* Front faces outlined, back faces filled, on a strip whose triangles alternate. */
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_FILL);
  glTranslatef(-3.4f, -1.4f, 0.0f);
  glBegin(GL_TRIANGLE_STRIP);
  for (k = 0; k < 8; ++k) {
    glColor3f(0.2f + 0.1f * (float)k, 0.9f - 0.1f * (float)k, 0.5f);
    glVertex2f(0.2f * (float)k, (k % 2) ? 0.0f : 0.5f);
  }
  glEnd();
  glPopMatrix();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  return conf_finish(&frame, argc, argv);
}
