/* The gears of mesa-demos (src/demos/gears.c, Brian Paul's), at a fixed angle: three gears
   built in display lists with flat-shaded faces and teeth and a smooth inner cylinder,
   GL_CULL_FACE, GL_NORMALIZE, a directional light and GL_AMBIENT_AND_DIFFUSE materials. */
#include "conformance.h"

#include <math.h>

static void gear(float inner_radius, float outer_radius, float width, int teeth, float tooth_depth) {
  const float r0 = inner_radius, r1 = outer_radius - tooth_depth / 2.0f, r2 = outer_radius + tooth_depth / 2.0f;
  const double da = 2.0 * 3.14159265358979 / teeth / 4.0;
  int i;
  glShadeModel(GL_FLAT);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUAD_STRIP); /* front face */
  for (i = 0; i <= teeth; i++) {
    const double a = i * 2.0 * 3.14159265358979 / teeth;
    glVertex3f(r0 * (float)cos(a), r0 * (float)sin(a), width * 0.5f);
    glVertex3f(r1 * (float)cos(a), r1 * (float)sin(a), width * 0.5f);
    if (i < teeth) {
      glVertex3f(r0 * (float)cos(a), r0 * (float)sin(a), width * 0.5f);
      glVertex3f(r1 * (float)cos(a + 3 * da), r1 * (float)sin(a + 3 * da), width * 0.5f);
    }
  }
  glEnd();
  glBegin(GL_QUADS); /* front sides of teeth */
  for (i = 0; i < teeth; i++) {
    const double a = i * 2.0 * 3.14159265358979 / teeth;
    glVertex3f(r1 * (float)cos(a), r1 * (float)sin(a), width * 0.5f);
    glVertex3f(r2 * (float)cos(a + da), r2 * (float)sin(a + da), width * 0.5f);
    glVertex3f(r2 * (float)cos(a + 2 * da), r2 * (float)sin(a + 2 * da), width * 0.5f);
    glVertex3f(r1 * (float)cos(a + 3 * da), r1 * (float)sin(a + 3 * da), width * 0.5f);
  }
  glEnd();
  glNormal3f(0.0f, 0.0f, -1.0f);
  glBegin(GL_QUAD_STRIP); /* back face */
  for (i = 0; i <= teeth; i++) {
    const double a = i * 2.0 * 3.14159265358979 / teeth;
    glVertex3f(r1 * (float)cos(a), r1 * (float)sin(a), -width * 0.5f);
    glVertex3f(r0 * (float)cos(a), r0 * (float)sin(a), -width * 0.5f);
    if (i < teeth) {
      glVertex3f(r1 * (float)cos(a + 3 * da), r1 * (float)sin(a + 3 * da), -width * 0.5f);
      glVertex3f(r0 * (float)cos(a), r0 * (float)sin(a), -width * 0.5f);
    }
  }
  glEnd();
  glBegin(GL_QUADS); /* back sides of teeth */
  for (i = 0; i < teeth; i++) {
    const double a = i * 2.0 * 3.14159265358979 / teeth;
    glVertex3f(r1 * (float)cos(a + 3 * da), r1 * (float)sin(a + 3 * da), -width * 0.5f);
    glVertex3f(r2 * (float)cos(a + 2 * da), r2 * (float)sin(a + 2 * da), -width * 0.5f);
    glVertex3f(r2 * (float)cos(a + da), r2 * (float)sin(a + da), -width * 0.5f);
    glVertex3f(r1 * (float)cos(a), r1 * (float)sin(a), -width * 0.5f);
  }
  glEnd();
  glBegin(GL_QUAD_STRIP); /* outward faces of teeth */
  for (i = 0; i < teeth; i++) {
    const double a = i * 2.0 * 3.14159265358979 / teeth;
    double u, v, len;
    glVertex3f(r1 * (float)cos(a), r1 * (float)sin(a), width * 0.5f);
    glVertex3f(r1 * (float)cos(a), r1 * (float)sin(a), -width * 0.5f);
    u = r2 * cos(a + da) - r1 * cos(a);
    v = r2 * sin(a + da) - r1 * sin(a);
    len = sqrt(u * u + v * v);
    glNormal3f((float)(v / len), (float)(-u / len), 0.0f);
    glVertex3f(r2 * (float)cos(a + da), r2 * (float)sin(a + da), width * 0.5f);
    glVertex3f(r2 * (float)cos(a + da), r2 * (float)sin(a + da), -width * 0.5f);
    glNormal3f((float)cos(a), (float)sin(a), 0.0f);
    glVertex3f(r2 * (float)cos(a + 2 * da), r2 * (float)sin(a + 2 * da), width * 0.5f);
    glVertex3f(r2 * (float)cos(a + 2 * da), r2 * (float)sin(a + 2 * da), -width * 0.5f);
    u = r1 * cos(a + 3 * da) - r2 * cos(a + 2 * da);
    v = r1 * sin(a + 3 * da) - r2 * sin(a + 2 * da);
    glNormal3f((float)v, (float)-u, 0.0f);
    glVertex3f(r1 * (float)cos(a + 3 * da), r1 * (float)sin(a + 3 * da), width * 0.5f);
    glVertex3f(r1 * (float)cos(a + 3 * da), r1 * (float)sin(a + 3 * da), -width * 0.5f);
    glNormal3f((float)cos(a), (float)sin(a), 0.0f);
  }
  glVertex3f(r1, 0.0f, width * 0.5f);
  glVertex3f(r1, 0.0f, -width * 0.5f);
  glEnd();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP); /* inside radius cylinder */
  for (i = 0; i <= teeth; i++) {
    const double a = i * 2.0 * 3.14159265358979 / teeth;
    glNormal3f(-(float)cos(a), -(float)sin(a), 0.0f);
    glVertex3f(r0 * (float)cos(a), r0 * (float)sin(a), -width * 0.5f);
    glVertex3f(r0 * (float)cos(a), r0 * (float)sin(a), width * 0.5f);
  }
  glEnd();
}

int main(int argc, char** argv) {
  static const float pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  static const float red[4] = {0.8f, 0.1f, 0.0f, 1.0f}, green[4] = {0.0f, 0.8f, 0.2f, 1.0f},
                     blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
  const float angle = 10.0f;
  ConfFrame frame;
  GLuint gear1, gear2, gear3;
  conf_init(&frame, 256, 192);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  gear1 = glGenLists(1);
  glNewList(gear1, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  gear(1.0f, 4.0f, 1.0f, 20, 0.7f);
  glEndList();
  gear2 = glGenLists(1);
  glNewList(gear2, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
  gear(0.5f, 2.0f, 2.0f, 10, 0.7f);
  glEndList();
  gear3 = glGenLists(1);
  glNewList(gear3, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  gear(1.3f, 2.0f, 0.5f, 10, 0.7f);
  glEndList();
  glEnable(GL_NORMALIZE);
  glViewport(0, 0, 256, 192);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -40.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-3.0f, -2.0f, 0.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glCallList(gear1);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(3.1f, -2.0f, 0.0f);
  glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
  glCallList(gear2);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-3.1f, 4.2f, 0.0f);
  glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
  glCallList(gear3);
  glPopMatrix();
  glPopMatrix();
  return conf_finish(&frame, argc, argv);
}
