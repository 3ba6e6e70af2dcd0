/* Geometry crossing the near plane and the screen edges: a smooth-shaded floor running from
   behind the eye to the distance, big triangles whose vertices lie far outside the viewport,
   one with a vertex behind the eye (w < 0), and a lit sphere cut by the near plane. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float light_position[4] = {0.2f, 1.0f, 0.5f, 0.0f};
  ConfFrame frame;
  conf_init(&frame, 160, 120);
  glClearColor(0.0f, 0.0f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  conf_perspective(60.0, 160.0 / 120.0, 0.5, 30.0);
  glMatrixMode(GL_MODELVIEW);
  /* Floor from z = +5 (behind the eye) to z = -25. */
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-8.0f, -1.0f, 5.0f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(8.0f, -1.0f, 5.0f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(8.0f, -1.0f, -25.0f);
  glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-8.0f, -1.0f, -25.0f);
  glEnd();
  /* A triangle far beyond the left, top and right edges. */
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.5f, 0.1f); glVertex3f(-40.0f, -0.5f, -6.0f);
  glColor3f(0.1f, 0.9f, 0.9f); glVertex3f(40.0f, 0.0f, -6.0f);
  glColor3f(0.9f, 0.1f, 0.9f); glVertex3f(0.0f, 30.0f, -8.0f);
  /* A triangle with one vertex behind the eye. */
  glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-2.0f, 0.5f, -3.0f);
  glColor3f(0.0f, 0.0f, 0.0f); glVertex3f(-1.0f, 0.8f, 2.0f);
  glColor3f(0.5f, 0.5f, 1.0f); glVertex3f(-0.5f, 1.5f, -3.0f);
  glEnd();
  /* A sphere that the near plane cuts open. */
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.8f, 0.7f, 0.2f);
  glTranslatef(0.9f, 0.1f, -1.0f);
  conf_sphere(0.7f, 24, 16);
  return conf_finish(&frame, argc, argv);
}
