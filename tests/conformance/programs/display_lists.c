/* Display lists: a lit model compiled with GL_COMPILE and called under several transforms,
   nested lists, glCallLists with glListBase and GL_UNSIGNED_BYTE names, a list compiled with
   GL_COMPILE_AND_EXECUTE, state changes (material, shade model, light position) recorded in a
   list, a list redefined, and a deleted list that draws nothing. */
#include "conformance.h"

int main(int argc, char** argv) {
  static const float red[4] = {0.9f, 0.2f, 0.1f, 1}, blue[4] = {0.2f, 0.3f, 0.9f, 1}, white[4] = {1, 1, 1, 1};
  static const float light_position[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  static const unsigned char names[3] = {0, 1, 2};
  ConfFrame frame;
  GLuint sphere, red_sphere, composite, light_list, gone;
  conf_init(&frame, 192, 128);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-3.0, 3.0, -2.0, 2.0, -5.0, 5.0);
  glMatrixMode(GL_MODELVIEW);

  light_list = glGenLists(1);
  glNewList(light_list, GL_COMPILE);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);  /* transformed when the list runs */
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEndList();

  sphere = glGenLists(3);
  glNewList(sphere, GL_COMPILE);
  conf_sphere(0.5f, 16, 10);
  glEndList();
  red_sphere = sphere + 1;
  glNewList(red_sphere, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glCallList(sphere);
  glEndList();
  composite = sphere + 2;
  glNewList(composite, GL_COMPILE);
  glPushMatrix();
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glCallList(red_sphere);
  glTranslatef(1.2f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
  glCallList(sphere);
  glShadeModel(GL_SMOOTH);
  glPopMatrix();
  glEndList();

  glPushMatrix();
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glCallList(light_list);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(-1.5f, 1.0f, 0.0f);
  glCallList(composite);
  glPopMatrix();

  /* glCallLists: base + {0, 1, 2} = sphere, red sphere, composite. */
  glListBase(sphere);
  glPushMatrix();
  glTranslatef(1.5f, 1.0f, 0.0f);
  glScalef(0.6f, 0.6f, 0.6f);
  glCallLists(3, GL_UNSIGNED_BYTE, names);
  glPopMatrix();
  glListBase(0);

  /* GL_COMPILE_AND_EXECUTE draws now; calling it again draws it moved. */
  gone = glGenLists(1);
  glNewList(gone, GL_COMPILE_AND_EXECUTE);
  glTranslatef(-1.5f, -1.0f, 0.0f);
  glCallList(red_sphere);
  glEndList();
  glTranslatef(1.5f, 0.0f, 0.0f);
  glCallList(gone);
  /* Redefined: the new contents replace the old. */
  glNewList(gone, GL_COMPILE);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
  glCallList(sphere);
  glEndList();
  glCallList(gone);
  glDeleteLists(gone, 1);
  glTranslatef(0.0f, 1.0f, 0.0f);
  glCallList(gone); /* deleted: draws nothing */
  glDeleteLists(sphere, 3);
  glDeleteLists(light_list, 1);
  return conf_finish(&frame, argc, argv);
}
