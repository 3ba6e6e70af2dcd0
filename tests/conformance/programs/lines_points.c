/* Points and lines, 1 pixel wide, unlit and lit, smooth and flat: GL_POINTS, GL_LINES,
   GL_LINE_STRIP and GL_LINE_LOOP with a different colour per vertex (flat lines take their
   second vertex's colour; the loop's closing segment takes vertex 0's), plus lines crossing
   the screen edges. */
#include "conformance.h"

#include <math.h>

static void colour(int k) {
  glColor3f((float)((k * 37) % 11) / 10.0f, (float)((k * 53) % 7) / 6.0f, (float)((k * 19) % 5) / 4.0f);
}

static void figures(void) {
  int k;
  glBegin(GL_POINTS);
  for (k = 0; k < 24; ++k) {
    colour(k);
    glVertex2f(0.1f + 0.035f * (float)k, 0.1f + 0.8f * (float)((k * 7) % 24) / 24.0f);
  }
  glEnd();
  glBegin(GL_LINES);
  for (k = 0; k < 12; ++k) {
    colour(k);
    glVertex2f(1.1f + 0.06f * (float)k, 0.1f);
    colour(k + 5);
    glVertex2f(1.3f + 0.04f * (float)k, 0.9f);
  }
  glEnd();
  glBegin(GL_LINE_STRIP);
  for (k = 0; k < 10; ++k) {
    colour(k + 2);
    glVertex2f(2.1f + 0.09f * (float)k, 0.5f + 0.4f * (float)sin(k * 1.3));
  }
  glEnd();
  glBegin(GL_LINE_LOOP);
  for (k = 0; k < 7; ++k) {
    const double a = 0.2 + 0.9 * k;
    colour(k + 9);
    glVertex2f(3.5f + 0.4f * (float)cos(a), 0.5f + 0.4f * (float)sin(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  static const float light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  ConfFrame frame;
  conf_init(&frame, 200, 100);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0.0, 4.0, 0.0, 2.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 1.0f, 0.0f);
  figures();
  glShadeModel(GL_FLAT);
  glTranslatef(0.0f, -1.0f, 0.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glNormal3f(0.2f, 0.3f, 1.0f);
  figures();
  glDisable(GL_LIGHTING);
  /* Lines leaving the screen on every side. */
  glBegin(GL_LINES);
  glColor3f(1, 1, 1); glVertex2f(-1.0f, 0.95f); glVertex2f(5.0f, 1.05f);
  glColor3f(1, 1, 0); glVertex2f(1.95f, -1.0f); glVertex2f(2.05f, 3.0f);
  glEnd();
  return conf_finish(&frame, argc, argv);
}
