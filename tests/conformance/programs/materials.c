/* Material spheres (after the Red Book's material.c): eight materials (ambient, diffuse,
   specular with shininess 0 to 128, emission) under one directional and one positional light,
   the global ambient raised; built with -DLOCAL_VIEWER for GL_LIGHT_MODEL_LOCAL_VIEWER. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float materials[8][5][4] = {
      /* ambient, diffuse, specular, emission, {shininess} */
      {{0.33f, 0.22f, 0.03f, 1}, {0.78f, 0.57f, 0.11f, 1}, {0.99f, 0.94f, 0.81f, 1}, {0, 0, 0, 1}, {27.9f}},
      {{0.0f, 0.0f, 0.0f, 1}, {0.5f, 0.0f, 0.0f, 1}, {0.7f, 0.6f, 0.6f, 1}, {0, 0, 0, 1}, {32}},
      {{0.1f, 0.18f, 0.17f, 1}, {0.4f, 0.74f, 0.69f, 1}, {0.3f, 0.3f, 0.3f, 1}, {0, 0, 0, 1}, {12.8f}},
      {{0.2f, 0.2f, 0.2f, 1}, {0.8f, 0.8f, 0.8f, 1}, {1.0f, 1.0f, 1.0f, 1}, {0, 0, 0, 1}, {0}},
      {{0.0f, 0.1f, 0.06f, 1}, {0.0f, 0.51f, 0.51f, 1}, {0.5f, 0.5f, 0.5f, 1}, {0, 0, 0, 1}, {128}},
      {{0.25f, 0.25f, 0.25f, 1}, {0.4f, 0.4f, 0.4f, 1}, {0.77f, 0.77f, 0.77f, 1}, {0, 0, 0, 1}, {76.8f}},
      {{0.1f, 0.1f, 0.1f, 1}, {0.1f, 0.5f, 0.8f, 1}, {0, 0, 0, 1}, {0.3f, 0.2f, 0.2f, 1}, {0}},
      {{0.3f, 0.1f, 0.1f, 1}, {0.2f, 0.2f, 0.6f, 0.5f}, {0.9f, 0.9f, 0.2f, 1}, {0, 0, 0.2f, 1}, {5}},
  };
  static const float light0_position[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  static const float light1_position[4] = {-2.0f, -1.0f, 1.5f, 1.0f};
  static const float light1_diffuse[4] = {0.5f, 0.5f, 0.9f, 1.0f};
  static const float light1_specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static const float model_ambient[4] = {0.3f, 0.3f, 0.3f, 1.0f};
  ConfFrame frame;
  int i;
  conf_init(&frame, 256, 128);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-4.0, 4.0, -2.0, 2.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
  glLightfv(GL_LIGHT1, GL_POSITION, light1_position);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, light1_specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
#ifdef LOCAL_VIEWER
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
#endif
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  for (i = 0; i < 8; ++i) {
    glPushMatrix();
    glTranslatef(-3.0f + 2.0f * (float)(i % 4), i < 4 ? 1.0f : -1.0f, 0.0f);
    conf_material(GL_FRONT, materials[i][0], materials[i][1], materials[i][2], materials[i][4][0]);
    glMaterialfv(GL_FRONT, GL_EMISSION, materials[i][3]);
    conf_sphere(0.9f, 24, 16);
    glPopMatrix();
  }
  return conf_finish(&frame, argc, argv);
}
