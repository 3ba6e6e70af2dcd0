/* Two-sided lighting with separate specular (mesa-demos' backspecular.c): an open, wavy tube
   seen so that inside (back) faces show, different front and back materials, the back face
   chosen by winding, once with GL_CCW and once with glFrontFace(GL_CW) on a flipped copy. */
#include "conformance.h"

#include <math.h>

static void tube(void) {
  int i;
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 32; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / 32;
    const float x = (float)cos(a), z = (float)sin(a);
    glNormal3f(x, 0.0f, z);
    glVertex3f(x, 1.0f, z);
    glVertex3f(x, -1.0f, z);
  }
  glEnd();
}

int main(int argc, char** argv) {
  static const float front_diffuse[4] = {0.8f, 0.3f, 0.2f, 1}, back_diffuse[4] = {0.2f, 0.5f, 0.9f, 1};
  static const float front_specular[4] = {1, 1, 1, 1}, back_specular[4] = {1.0f, 0.9f, 0.3f, 1};
  static const float ambient[4] = {0.2f, 0.2f, 0.2f, 1};
  static const float light_position[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  static const float light2_position[4] = {0.0f, 0.0f, 0.5f, 1.0f};
  static const float light2_color[4] = {0.6f, 0.6f, 0.4f, 1};
  ConfFrame frame;
  conf_init(&frame, 224, 128);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  conf_perspective(40.0, 224.0 / 128.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glTranslatef(0.0f, 0.0f, -5.0f);
  glLightfv(GL_LIGHT1, GL_POSITION, light2_position);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, light2_color);
  glLightfv(GL_LIGHT1, GL_SPECULAR, light2_color);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  conf_material(GL_FRONT, ambient, front_diffuse, front_specular, 30.0f);
  conf_material(GL_BACK, ambient, back_diffuse, back_specular, 10.0f);
  glPushMatrix();
  glTranslatef(-1.3f, 0.0f, 0.0f);
  glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
  tube();
  glPopMatrix();
  /* The same tube mirrored in x (winding reversed) and drawn with GL_CW as the front. */
  glPushMatrix();
  glTranslatef(1.3f, 0.0f, 0.0f);
  glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
  glScalef(-1.0f, 1.0f, 1.0f);
  glFrontFace(GL_CW);
  tube();
  glPopMatrix();
  glFrontFace(GL_CCW);
  return conf_finish(&frame, argc, argv);
}
