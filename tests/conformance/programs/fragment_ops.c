/* Per-fragment state: the eight depth functions (a slanted quad against a flat one), the depth
   and colour masks, glDepthRange, scissored and colour-masked clears, a scissored draw and a
   viewport partly outside the buffer. Each case in its own viewport tile. */
#include "conformance.h"

static void tile(int k) {
  glViewport(8 + (k % 6) * 40, 8 + (k / 6) * 40, 36, 36);
}

/* Quads as two triangles with one fixed diagonal: llvmpipe splits an unclipped smooth GL_QUADS
   along the other diagonal than softpipe does (docs/gl.md), which is not what this tests. */
static void flat_quad(float z, float r, float g, float b) {
  glColor3f(r, g, b);
  glBegin(GL_TRIANGLES);
  glVertex3f(-1, -1, z); glVertex3f(1, -1, z); glVertex3f(-1, 1, z);
  glVertex3f(1, -1, z); glVertex3f(1, 1, z); glVertex3f(-1, 1, z);
  glEnd();
}

static void corner(int k) {
  static const float xyz[4][3] = {{-0.9f, -0.9f, -0.8f}, {0.9f, -0.9f, -0.8f}, {0.9f, 0.9f, 0.8f}, {-0.9f, 0.9f, 0.8f}};
  static const float rgb[4][3] = {{1, 0.3f, 0.2f}, {0.2f, 1, 0.3f}, {0.2f, 0.3f, 1}, {1, 1, 0.2f}};
  glColor3fv(rgb[k]);
  glVertex3fv(xyz[k]);
}

static void slanted_quad(void) {
  glBegin(GL_TRIANGLES);
  corner(0); corner(1); corner(3);
  corner(1); corner(2); corner(3);
  glEnd();
}

int main(int argc, char** argv) {
  static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  ConfFrame frame;
  int k;
  conf_init(&frame, 256, 136);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  for (k = 0; k < 8; ++k) {
    tile(k);
    glDepthFunc(GL_LESS);
    flat_quad(0.0f, 0.5f, 0.5f, 0.5f);
    glDepthFunc(funcs[k]);
    slanted_quad();
    /* EQUAL against the same plane drawn again. */
    if (funcs[k] == GL_EQUAL) flat_quad(0.0f, 0.9f, 0.9f, 0.9f);
  }
  glDepthFunc(GL_LESS);
  /* 8: depth writes off: the second quad does not occlude the third. */
  tile(8);
  glDepthMask(GL_FALSE);
  flat_quad(-0.5f, 0.8f, 0.2f, 0.2f);
  glDepthMask(GL_TRUE);
  glBegin(GL_TRIANGLES);
  glColor3f(0.2f, 0.8f, 0.2f); glVertex3f(-1, -1, 0.2f); glVertex3f(1, -1, 0.2f); glVertex3f(0, 1, 0.2f);
  glEnd();
  /* 9: colour mask green only over a white quad. */
  tile(9);
  flat_quad(0.5f, 1, 1, 1);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  flat_quad(0.0f, 0.2f, 0.4f, 0.6f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  /* 10: depth range [0.5, 1]: a near quad lands behind one drawn with the full range. */
  tile(10);
  flat_quad(0.2f, 0.3f, 0.3f, 0.9f);
  glDepthRange(0.5, 1.0);
  flat_quad(-0.9f, 0.9f, 0.6f, 0.1f);
  glDepthRange(0.0, 1.0);
  /* 11: scissored draw. */
  tile(11);
  glEnable(GL_SCISSOR_TEST);
  glScissor(8 + 5 * 40 + 10, 8 + 40 + 4, 14, 26);
  slanted_quad();
  /* Scissored and colour-masked clears. */
  glScissor(20, 100, 60, 20);
  glClearColor(0.9f, 0.5f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(100, 96, 50, 30);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClearColor(0.3f, 0.9f, 0.8f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
  /* A viewport hanging over the right and top edges. */
  glViewport(200, 100, 100, 60);
  slanted_quad();
  return conf_finish(&frame, argc, argv);
}
