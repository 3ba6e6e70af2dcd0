/* A minimal OpenGL 1.1 + OSMesa program for the install test: built with
   `cc probe.c $(pkg-config --cflags --libs shadegl)` (and through find_package(shade)), it must
   link libshadegl (vendor "shade", never Mesa) and render a red triangle over a blue clear. */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdio.h>
#include <string.h>

int main(void) {
  static unsigned char pixels[16 * 16 * 4];
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  const unsigned char* inside = pixels + (4 * 16 + 4) * 4;
  const unsigned char* outside = pixels + (14 * 16 + 14) * 4;
  if (!c || !OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, 16, 16)) return 1;
  if (strcmp((const char*)glGetString(GL_VENDOR), "shade") != 0) {
    fprintf(stderr, "probe: vendor is %s\n", (const char*)glGetString(GL_VENDOR));
    return 1;
  }
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  glFinish();
  /* Rows bottom first: (4, 4) is inside the lower-left triangle, (14, 14) outside. */
  if (inside[0] != 255 || inside[2] != 0 || outside[0] != 0 || outside[2] != 255) {
    fprintf(stderr, "probe: wrong pixels %d,%d,%d / %d,%d,%d\n", inside[0], inside[1], inside[2], outside[0],
            outside[1], outside[2]);
    return 1;
  }
  OSMesaDestroyContext(c);
  printf("probe: rendered with shadegl\n");
  return 0;
}
