/* Colour material in every mode (EMISSION, AMBIENT, DIFFUSE, SPECULAR, AMBIENT_AND_DIFFUSE) and
   face (FRONT, FRONT_AND_BACK): spheres whose vertex colour varies per vertex inside
   glBegin/glEnd, then a sphere drawn after glDisable(GL_COLOR_MATERIAL) that keeps the last
   tracked colour, and one whose tracked component changes from diffuse to specular. */
#include "conformance.h"

#include <math.h>


static void coloured_sphere(float radius, int slices, int stacks) {
  int i, j;
  for (i = 0; i < stacks; ++i) {
    const double t0 = 3.14159265 * i / stacks - 1.5707963, t1 = 3.14159265 * (i + 1) / stacks - 1.5707963;
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= slices; ++j) {
      const double p = 2 * 3.14159265 * j / slices;
      int k;
      for (k = 0; k < 2; ++k) {
        const double t = k == 0 ? t1 : t0;
        const float x = (float)(cos(t) * cos(p)), y = (float)sin(t), z = (float)(cos(t) * sin(-p));
        glColor4f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f - 0.5f * x, 0.8f);
        glNormal3f(x, y, z);
        glVertex3f(radius * x, radius * y, radius * z);
      }
    }
    glEnd();
  }
}

int main(int argc, char** argv) {
  static const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
  static const float light_position[4] = {0.6f, 0.8f, 1.0f, 0.0f};
  static const float light_ambient[4] = {0.3f, 0.3f, 0.3f, 1};
  static const float grey[4] = {0.4f, 0.4f, 0.4f, 1}, white[4] = {0.7f, 0.7f, 0.7f, 1};
  static const float black[4] = {0, 0, 0, 1};
  ConfFrame frame;
  int i;
  conf_init(&frame, 256, 128);
  glClearColor(0.05f, 0.05f, 0.05f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-4.0, 4.0, -2.0, 2.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  for (i = 0; i < 8; ++i) {
    conf_material(GL_FRONT_AND_BACK, grey, grey, white, 16.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glPushMatrix();
    glTranslatef(-3.0f + 2.0f * (float)(i % 4), i < 4 ? 1.0f : -1.0f, 0.0f);
    if (i < 5) {
      glColorMaterial(GL_FRONT_AND_BACK, modes[i]);
      glEnable(GL_COLOR_MATERIAL);
      coloured_sphere(0.9f, 20, 12);
      glDisable(GL_COLOR_MATERIAL);
    } else if (i == 5) {
      /* Front only, under two-sided lighting: the back material stays as set. (GL_BACK alone
         with per-vertex colours is checked in tests/gl: Mesa 22.3's llvmpipe and softpipe
         disagree with each other and with the spec there, see docs/gl.md.) */
      glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
      glEnable(GL_COLOR_MATERIAL);
      glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
      coloured_sphere(0.9f, 20, 12);
      glDisable(GL_COLOR_MATERIAL);
    } else if (i == 6) {
      /* Tracked colour stays in the material after the disable. */
      glColorMaterial(GL_FRONT, GL_DIFFUSE);
      glEnable(GL_COLOR_MATERIAL);
      glColor3f(0.9f, 0.6f, 0.1f);
      glDisable(GL_COLOR_MATERIAL);
      glColor3f(0.0f, 0.0f, 1.0f);
      conf_sphere(0.9f, 20, 12);
    } else {
      /* A change of the tracked component: diffuse then specular take colours, and both stay.
         (The copy that glEnable and glColorMaterial make at once is checked in tests/gl: Mesa
         22.3 draws with the stale material there, see docs/gl.md.) */
      glColorMaterial(GL_FRONT, GL_DIFFUSE);
      glEnable(GL_COLOR_MATERIAL);
      glColor3f(0.2f, 0.9f, 0.3f);
      glColorMaterial(GL_FRONT, GL_SPECULAR);
      glColor3f(1.0f, 0.2f, 0.2f);
      glDisable(GL_COLOR_MATERIAL);
      conf_sphere(0.9f, 20, 12);
    }
    glPopMatrix();
  }
  return conf_finish(&frame, argc, argv);
}
