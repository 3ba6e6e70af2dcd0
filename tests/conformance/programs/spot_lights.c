/* Spot lights over a finely cut plane: three spots with cutoffs 15, 30 and 60 degrees and
   exponents 0, 8 and 64, one pointing obliquely, plus a directional spot (position w = 0 with a
   cone, as GL applies it) on a sphere. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float colors[3][4] = {{1.0f, 0.3f, 0.3f, 1}, {0.3f, 1.0f, 0.3f, 1}, {0.4f, 0.4f, 1.0f, 1}};
  static const float positions[3][4] = {{-1.2f, 0.6f, 1.5f, 1}, {0.0f, -0.4f, 1.2f, 1}, {1.0f, 0.6f, 0.8f, 1}};
  static const float directions[3][3] = {{0.0f, 0.0f, -1.0f}, {0.2f, 0.3f, -1.0f}, {-0.3f, -0.5f, -1.0f}};
  static const float cutoffs[3] = {15.0f, 30.0f, 60.0f};
  static const float exponents[3] = {0.0f, 8.0f, 64.0f};
  static const float ambient[4] = {0.05f, 0.05f, 0.05f, 1};
  static const float white[4] = {1, 1, 1, 1};
  static const float grey[4] = {0.8f, 0.8f, 0.8f, 1};
  static const float directional[4] = {0.0f, 0.0f, 1.0f, 0.0f};
  static const float down[3] = {0.0f, 0.0f, -1.0f};
  ConfFrame frame;
  int i;
  conf_init(&frame, 192, 192);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  conf_perspective(50.0, 1.0, 0.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -2.6f);
  glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
  for (i = 0; i < 3; ++i) {
    const GLenum light = GL_LIGHT0 + (GLenum)i;
    glLightfv(light, GL_POSITION, positions[i]);
    glLightfv(light, GL_SPOT_DIRECTION, directions[i]);
    glLightf(light, GL_SPOT_CUTOFF, cutoffs[i]);
    glLightf(light, GL_SPOT_EXPONENT, exponents[i]);
    glLightfv(light, GL_DIFFUSE, colors[i]);
    glLightfv(light, GL_SPECULAR, colors[i]);
    glLightfv(light, GL_AMBIENT, ambient);
    glEnable(light);
  }
  /* Light 3: a directional light with a 20-degree cone: the factor is the same everywhere. */
  glLightfv(GL_LIGHT3, GL_POSITION, directional);
  glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, down);
  glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 20.0f);
  glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, 2.0f);
  glLightfv(GL_LIGHT3, GL_DIFFUSE, grey);
  glEnable(GL_LIGHT3);
  glEnable(GL_LIGHTING);
  conf_material(GL_FRONT, grey, grey, white, 20.0f);
  glPushMatrix();
  glScalef(1.6f, 1.6f, 1.0f);
  conf_grid(48);
  glPopMatrix();
  glTranslatef(0.6f, -0.6f, 0.3f);
  conf_sphere(0.3f, 20, 12);
  return conf_finish(&frame, argc, argv);
}
