/* Positional lights with distance attenuation: constant, linear and quadratic terms on a plane
   and on spheres, one light with k0 = k1 = k2 = 3 (mesa-demos' long-fixed-func), specular on. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float p0[4] = {-1.0f, 0.5f, 0.6f, 1}, p1[4] = {1.0f, 0.4f, 0.5f, 1}, p2[4] = {0.0f, -0.8f, 0.9f, 1};
  static const float c0[4] = {1.0f, 0.8f, 0.6f, 1}, c1[4] = {0.5f, 0.8f, 1.0f, 1}, c2[4] = {3.0f, 3.0f, 3.0f, 1};
  static const float white[4] = {1, 1, 1, 1}, grey[4] = {0.7f, 0.7f, 0.7f, 1}, dark[4] = {0.1f, 0.1f, 0.1f, 1};
  ConfFrame frame;
  conf_init(&frame, 160, 160);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  conf_perspective(45.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -3.2f);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c0);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.5f);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, c1);
  glLightfv(GL_LIGHT1, GL_SPECULAR, c1);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 2.0f);
  glLightfv(GL_LIGHT2, GL_POSITION, p2);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, c2);
  glLightfv(GL_LIGHT2, GL_SPECULAR, c2);
  glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 3.0f);
  glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 3.0f);
  glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 3.0f);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_LIGHT2);
  glEnable(GL_LIGHTING);
  conf_material(GL_FRONT, dark, grey, white, 40.0f);
  conf_grid(40);
  glTranslatef(-0.5f, 0.0f, 0.25f);
  conf_sphere(0.25f, 20, 12);
  glTranslatef(1.0f, -0.3f, 0.0f);
  conf_sphere(0.25f, 20, 12);
  return conf_finish(&frame, argc, argv);
}
