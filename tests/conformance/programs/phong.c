/* Per-pixel Phong shading. Against shade the program selects glShadeModel(GL_PHONG_WIN); against
   Mesa, which has no GL_WIN_phong_shading, it installs a GLSL 1.20 program that evaluates the
   equation of spec/lighting.md section 5 per pixel from the same fixed-function state
   (gl_LightSource, gl_FrontMaterial, gl_LightModel), with the interpolated eye position and
   renormalized normal. Coarse spheres (the highlights fall between vertices, where Gouraud
   would miss them), a directional, an attenuated positional and a spot light, infinite and
   local viewer. */
#include "conformance.h"

#include <stdio.h>
#include <stdlib.h>

#ifdef CONFORMANCE_MESA
#include <GL/glext.h>

static const char* kVertexShader =
    "#version 120\n"
    "varying vec3 eye_position;\n"
    "varying vec3 eye_normal;\n"
    "void main() {\n"
    "  eye_position = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  eye_normal = gl_NormalMatrix * gl_Normal;\n"
    "  gl_Position = ftransform();\n"
    "}\n";

static const char* kFragmentShader =
    "#version 120\n"
    "varying vec3 eye_position;\n"
    "varying vec3 eye_normal;\n"
    "uniform int light_count;\n"
    "uniform bool local_viewer;\n"
    "void main() {\n"
    "  vec3 n = normalize(eye_normal);\n"
    "  vec3 c = gl_FrontMaterial.emission.rgb + gl_FrontMaterial.ambient.rgb * gl_LightModel.ambient.rgb;\n"
    "  for (int i = 0; i < 8; ++i) {\n"
    "    if (i >= light_count) break;\n"
    "    vec4 p = gl_LightSource[i].position;\n"
    "    vec3 l;\n"
    "    float att = 1.0;\n"
    "    if (p.w != 0.0) {\n"
    "      vec3 d = p.xyz / p.w - eye_position;\n"
    "      float dist = length(d);\n"
    "      l = d / dist;\n"
    "      att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * dist +\n"
    "                   gl_LightSource[i].quadraticAttenuation * dist * dist);\n"
    "    } else {\n"
    "      l = normalize(p.xyz);\n"
    "    }\n"
    "    float spot = 1.0;\n"
    "    if (gl_LightSource[i].spotCutoff != 180.0) {\n"
    "      float t = dot(-l, normalize(gl_LightSource[i].spotDirection));\n"
    "      spot = t >= gl_LightSource[i].spotCosCutoff ? pow(max(t, 0.0), gl_LightSource[i].spotExponent) : 0.0;\n"
    "    }\n"
    "    vec3 e = local_viewer ? normalize(-eye_position) : vec3(0.0, 0.0, 1.0);\n"
    "    vec3 h = normalize(l + e);\n"
    "    float ndl = max(dot(n, l), 0.0);\n"
    "    vec3 term = gl_FrontMaterial.ambient.rgb * gl_LightSource[i].ambient.rgb +\n"
    "                ndl * gl_FrontMaterial.diffuse.rgb * gl_LightSource[i].diffuse.rgb;\n"
    "    if (ndl > 0.0)\n"
    "      term += pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) * gl_FrontMaterial.specular.rgb *\n"
    "              gl_LightSource[i].specular.rgb;\n"
    "    c += att * spot * term;\n"
    "  }\n"
    "  gl_FragColor = vec4(clamp(c, 0.0, 1.0), clamp(gl_FrontMaterial.diffuse.a, 0.0, 1.0));\n"
    "}\n";

static PFNGLUSEPROGRAMPROC use_program;
static PFNGLGETUNIFORMLOCATIONPROC uniform_location;
static PFNGLUNIFORM1IPROC uniform1i;

/* void (*)(void) converts to and from every function pointer type without a warning. */
typedef void (*GenericProc)(void);

static GenericProc proc(const char* name) {
  GenericProc p = (GenericProc)OSMesaGetProcAddress(name);
  if (!p) {
    fprintf(stderr, "phong: %s is missing\n", name);
    exit(2);
  }
  return p;
}

static GLuint shader(GLenum type, const char* source) {
  PFNGLCREATESHADERPROC create = (PFNGLCREATESHADERPROC)proc("glCreateShader");
  PFNGLSHADERSOURCEPROC set_source = (PFNGLSHADERSOURCEPROC)proc("glShaderSource");
  PFNGLCOMPILESHADERPROC compile = (PFNGLCOMPILESHADERPROC)proc("glCompileShader");
  PFNGLGETSHADERIVPROC get = (PFNGLGETSHADERIVPROC)proc("glGetShaderiv");
  PFNGLGETSHADERINFOLOGPROC info = (PFNGLGETSHADERINFOLOGPROC)proc("glGetShaderInfoLog");
  GLuint s = create(type);
  GLint ok = 0;
  set_source(s, 1, &source, NULL);
  compile(s);
  get(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    info(s, sizeof log, NULL, log);
    fprintf(stderr, "phong: shader: %s\n", log);
    exit(2);
  }
  return s;
}

static GLuint program;

static void per_pixel_lighting(int light_count, int local_viewer) {
  if (!program) {
    PFNGLCREATEPROGRAMPROC create = (PFNGLCREATEPROGRAMPROC)proc("glCreateProgram");
    PFNGLATTACHSHADERPROC attach = (PFNGLATTACHSHADERPROC)proc("glAttachShader");
    PFNGLLINKPROGRAMPROC link = (PFNGLLINKPROGRAMPROC)proc("glLinkProgram");
    PFNGLGETPROGRAMIVPROC get = (PFNGLGETPROGRAMIVPROC)proc("glGetProgramiv");
    GLint ok = 0;
    use_program = (PFNGLUSEPROGRAMPROC)proc("glUseProgram");
    uniform_location = (PFNGLGETUNIFORMLOCATIONPROC)proc("glGetUniformLocation");
    uniform1i = (PFNGLUNIFORM1IPROC)proc("glUniform1i");
    program = create();
    attach(program, shader(GL_VERTEX_SHADER, kVertexShader));
    attach(program, shader(GL_FRAGMENT_SHADER, kFragmentShader));
    link(program);
    get(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      fprintf(stderr, "phong: the program does not link\n");
      exit(2);
    }
  }
  use_program(program);
  uniform1i(uniform_location(program, "light_count"), light_count);
  uniform1i(uniform_location(program, "local_viewer"), local_viewer);
}
#else
static void per_pixel_lighting(int light_count, int local_viewer) {
  (void)light_count;
  (void)local_viewer;
  glShadeModel(GL_PHONG_WIN);
  glHint(GL_PHONG_HINT_WIN, GL_NICEST);
}
#endif

int main(int argc, char** argv) {
  static const float l0[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  static const float l1[4] = {-1.5f, 0.5f, 1.5f, 1.0f}, l1_color[4] = {0.6f, 0.5f, 0.9f, 1};
  static const float l2[4] = {0.0f, 2.0f, 1.0f, 1.0f}, l2_dir[3] = {0.3f, -1.0f, -0.5f}, l2_color[4] = {0.9f, 0.9f, 0.5f, 1};
  static const float ambient[4] = {0.1f, 0.1f, 0.1f, 1}, white[4] = {1, 1, 1, 1};
  static const float diffuse[4][4] = {{0.8f, 0.2f, 0.1f, 1}, {0.1f, 0.6f, 0.3f, 1}, {0.2f, 0.3f, 0.8f, 1}, {0.6f, 0.6f, 0.6f, 1}};
  static const float shininess[4] = {10.0f, 40.0f, 90.0f, 128.0f};
  ConfFrame frame;
  int row, i;
  conf_init(&frame, 256, 128);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  conf_perspective(30.0, 2.0, 5.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -10.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, l0);
  glLightfv(GL_LIGHT1, GL_POSITION, l1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, l1_color);
  glLightfv(GL_LIGHT1, GL_SPECULAR, l1_color);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glLightfv(GL_LIGHT2, GL_POSITION, l2);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, l2_dir);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 35.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4.0f);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, l2_color);
  glLightfv(GL_LIGHT2, GL_SPECULAR, l2_color);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_LIGHT2);
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  for (row = 0; row < 2; ++row) {
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, row);
    per_pixel_lighting(3, row);
    for (i = 0; i < 4; ++i) {
      glPushMatrix();
      glTranslatef(-3.3f + 2.2f * (float)i, row == 0 ? 0.68f : -0.68f, 0.0f);
      conf_material(GL_FRONT, ambient, diffuse[i], white, shininess[i]);
      conf_sphere(0.62f, 10 + 2 * i, 6 + i);
      glPopMatrix();
    }
  }
  return conf_finish(&frame, argc, argv);
}
