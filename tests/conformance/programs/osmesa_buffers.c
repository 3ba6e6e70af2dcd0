/* The OSMesa buffer contract: the same scene rendered into (a) the default RGBA buffer, (b) a
   buffer with OSMESA_ROW_LENGTH > width and OSMESA_Y_UP = 0 (top row first), (c) an OSMESA_BGRA
   context, and read back with (d) glReadPixels GL_RGB (PACK_ALIGNMENT 4, odd width) and (e)
   OSMesaGetDepthBuffer shown as grey. Each is converted here by the documented layout and
   placed side by side in the output, so a layout mistake shows as a wrong panel. */
#include "conformance.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 61
#define H 48
#define PANELS 5

static void scene(void) {
  static const float light_position[4] = {0.4f, 0.6f, 1.0f, 0.0f};
  glClearColor(0.2f, 0.1f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.5, 1.5, -1.2, 1.2, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES); /* an unlit marker in the bottom-left corner */
  glColor3f(1, 1, 0); glVertex2f(-1.5f, -1.2f); glVertex2f(-0.5f, -1.2f); glVertex2f(-1.5f, -0.2f);
  glEnd();
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.3f, 0.8f, 0.6f);
  glTranslatef(0.3f, 0.1f, 0.0f);
  conf_sphere(0.9f, 20, 12);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_DEPTH_TEST);
}

static void put(unsigned char* out, int panel, int x, int y, const unsigned char rgba[4]) {
  memcpy(out + ((size_t)y * W * PANELS + (size_t)panel * W + (size_t)x) * 4, rgba, 4);
}

static OSMesaContext context(GLenum format, void* buffer, int width, int height) {
  OSMesaContext c = OSMesaCreateContextExt(format, 24, 0, 0, NULL);
  if (!c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "osmesa_buffers: context for format 0x%x failed\n", format);
    exit(2);
  }
  return c;
}

int main(int argc, char** argv) {
  static unsigned char out[W * PANELS * H * 4];
  static unsigned char plain[W * H * 4], padded[(W + 7) * H * 4], bgra[W * H * 4];
  static unsigned char rgb[((W * 3 + 3) / 4 * 4) * H];
  const int rgb_stride = (W * 3 + 3) / 4 * 4;
  OSMesaContext c;
  int x, y, value, depth_w, depth_h, bpv;
  void* depth;
  GLenum e;
  if (argc < 2) return 2;
  /* (a), (d), (e) from one context. */
  c = context(OSMESA_RGBA, plain, W, H);
  scene();
  glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glFinish();
  OSMesaGetIntegerv(OSMESA_Y_UP, &value);
  if (value != 1) fprintf(stderr, "osmesa_buffers: OSMESA_Y_UP is %d, not 1\n", value);
  if (!OSMesaGetDepthBuffer(c, &depth_w, &depth_h, &bpv, &depth) || depth_w != W || depth_h != H || bpv != 4) {
    fprintf(stderr, "osmesa_buffers: OSMesaGetDepthBuffer gave %dx%d, %d bytes\n", depth_w, depth_h, bpv);
    return 3;
  }
  for (y = 0; y < H; ++y)
    for (x = 0; x < W; ++x) {
      unsigned int z;
      unsigned char grey[4];
      memcpy(&z, (unsigned char*)depth + ((size_t)y * W + (size_t)x) * 4, 4);
      grey[0] = grey[1] = grey[2] = (unsigned char)((z & 0xffffffu) >> 16); /* Z24 in the low bits */
      grey[3] = 255;
      put(out, 0, x, H - 1 - y, plain + ((size_t)y * W + (size_t)x) * 4);
      {
        unsigned char p[4];
        memcpy(p, rgb + (size_t)y * (size_t)rgb_stride + (size_t)x * 3, 3);
        p[3] = 255;
        put(out, 3, x, H - 1 - y, p);
      }
      put(out, 4, x, H - 1 - y, grey);
    }
  e = glGetError();
  OSMesaDestroyContext(c);
  /* (b): rows of W + 7 pixels, top row first. */
  c = context(OSMESA_RGBA, padded, W, H);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, W + 7);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  scene();
  glFinish();
  for (y = 0; y < H; ++y)
    for (x = 0; x < W; ++x) put(out, 1, x, y, padded + ((size_t)y * (W + 7) + (size_t)x) * 4);
  if (e == GL_NO_ERROR) e = glGetError();
  OSMesaDestroyContext(c);
  /* (c): BGRA bytes. */
  c = context(OSMESA_BGRA, bgra, W, H);
  scene();
  glFinish();
  for (y = 0; y < H; ++y)
    for (x = 0; x < W; ++x) {
      const unsigned char* p = bgra + ((size_t)y * W + (size_t)x) * 4;
      const unsigned char q[4] = {p[2], p[1], p[0], p[3]};
      put(out, 2, x, H - 1 - y, q);
    }
  if (e == GL_NO_ERROR) e = glGetError();
  OSMesaDestroyContext(c);
  if (e != GL_NO_ERROR) {
    fprintf(stderr, "osmesa_buffers: GL error 0x%x\n", e);
    return 3;
  }
  {
    /* conf_write_pam writes bottom row first input; `out` is top row first, so flip here. */
    static unsigned char flipped[W * PANELS * H * 4];
    for (y = 0; y < H; ++y) memcpy(flipped + (size_t)y * W * PANELS * 4, out + (size_t)(H - 1 - y) * W * PANELS * 4, W * PANELS * 4);
    return conf_write_pam(argv[1], flipped, W * PANELS, H, W * PANELS);
  }
}
