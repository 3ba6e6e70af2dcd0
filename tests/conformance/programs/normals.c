/* Normal handling under scaled modelviews: unit and length-2 normals with no normalization
   (unnormalized results, as GL gives), GL_RESCALE_NORMAL under a uniform scale, GL_NORMALIZE
   under a non-uniform scale, and both enabled; specular on, so the lengths show. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float light_position[4] = {0.5f, 0.7f, 1.0f, 0.0f};
  static const float diffuse[4] = {0.5f, 0.6f, 0.8f, 1}, specular[4] = {0.6f, 0.6f, 0.6f, 1}, ambient[4] = {0.1f, 0.1f, 0.1f, 1};
  ConfFrame frame;
  int i;
  conf_init(&frame, 256, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-4.0, 4.0, -1.0, 1.0, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  conf_material(GL_FRONT, ambient, diffuse, specular, 20.0f);
  for (i = 0; i < 6; ++i) {
    glPushMatrix();
    glTranslatef(-3.3f + 1.3f * (float)i, 0.0f, 0.0f);
    switch (i) {
      case 0: glScalef(0.5f, 0.5f, 0.5f); conf_sphere(1.8f, 20, 12); break;            /* normals shrink */
      case 1: glEnable(GL_RESCALE_NORMAL); glScalef(0.5f, 0.5f, 0.5f); conf_sphere(1.8f, 20, 12); break;
      case 2: glEnable(GL_NORMALIZE); glScalef(0.3f, 0.9f, 0.6f); conf_sphere(1.0f, 20, 12); break;
      case 3: glEnable(GL_NORMALIZE); glEnable(GL_RESCALE_NORMAL); glScalef(2.0f, 2.0f, 2.0f); conf_sphere(0.3f, 20, 12); break;
      case 4: glScalef(0.3f, 0.9f, 0.6f); conf_sphere(1.0f, 20, 12); break;            /* skewed normals */
      default:
        /* Normals longer than 1, used as given (a triangle fan: llvmpipe and softpipe split
           smooth GL_QUADS differently, docs/gl.md). */
        glBegin(GL_TRIANGLE_FAN);
        glNormal3f(0.0f, 0.0f, 2.0f); glVertex2f(-0.5f, -0.5f);
        glNormal3f(1.0f, 0.0f, 1.5f); glVertex2f(0.5f, -0.5f);
        glNormal3f(0.0f, 1.0f, 1.2f); glVertex2f(0.5f, 0.5f);
        glNormal3f(-0.5f, -0.5f, 0.5f); glVertex2f(-0.5f, 0.5f);
        glEnd();
        break;
    }
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glPopMatrix();
  }
  return conf_finish(&frame, argc, argv);
}
