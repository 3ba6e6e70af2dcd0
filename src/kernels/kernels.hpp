// The SIMD kernels' interface: flat, typed inputs (structure-of-arrays where many items go
// through at once) and a table of function pointers per instruction set (kernels_for(), or the
// best one for this CPU, kernels()). A leaf: this folder includes nothing but itself and core/;
// the stages fill these types (each says which stage) and keep the scalar reference of each
// kernel, which the tests hold every table to.
#pragma once

#include "core/arena.hpp"

#include <cstddef>
#include <cstdint>

namespace shade::detail {

// Sizes the stages' formats share (each stage static_asserts its own against these).
constexpr int kKernelMaterialFloats = 14;  // lighting/: pack_material()
constexpr int kKernelMaxVaryings = 39;     // vertex/: kMaxVaryings
constexpr int kKernelMaxClipDistances = 6; // vertex/: kMaxClipDistances (the user clip planes)
constexpr int kKernelSubpixelBits = 8;     // setup/: 24.8 fixed point
constexpr int kKernelTileSize = 64;        // bin/: kTileSize

// One light of lighting/lighting.hpp's EyeLight, flattened.
struct KernelLight {
  float position[3];
  float ambient[3], diffuse[3], specular[3];
  float spot_direction[3];
  float spot_cos_cutoff, spot_exponent;
  float k0, k1, k2;
  float directional_spot;
  float halfway[3];
  std::int32_t positional, spot, attenuated;
};

struct KernelLighting {
  const KernelLight* lights;
  int count;
  float global_ambient[3];
  std::int32_t local_viewer;
  std::int32_t separate_specular;
};

// `count` points to light. Arrays hold count entries rounded up to a multiple of 16 (the
// widest kernel reads whole vectors; padding lanes are computed and not used).
struct KernelSurface {
  const float* position[3];  // eye space
  const float* normal[3];
  // The 14 channels of lighting.hpp's pack_material (ambient rgb, diffuse rgb, alpha, specular
  // rgb, emission rgb, shininess): one value each (material_stride 0) or one per point (1).
  const float* material[14];
  int material_stride;
  float normal_sign;      // -1 lights the back face with -n
  int normalize_normals;  // renormalize first (Phong)
};

struct KernelOutput {
  float* rgba[4];  // the colour light_surface() gives, per point
  // Or, where these are not null (texturing with separate specular), the specular colour
  // clamped here and clamp(primary) in rgba (light_surface()'s `secondary`).
  float* secondary[3] = {nullptr, nullptr, nullptr};
};

using LightPointsFn = void (*)(const KernelLighting&, const KernelSurface&, int count, const KernelOutput&);

// The vertex stage (vertex_kernel.cpp). transform_vertices: `count` vertices from `first` of
// the draw's arrays to clip and eye space (eye position divided by w) with their normals and
// their distances to the user clip planes, into SoA arrays of count entries rounded up to
// kKernelPadding.
struct KernelVertexIn {
  const float* positions;  // x, y (position_size 2; z = 0, w = 1), x, y, z (3; w = 1) or x, y, z, w (4)
  int position_size;
  int position_stride;     // floats from one vertex's position to the next
  const float* normals;    // x, y, z per vertex, or nullptr: `normal` for every vertex
  int normal_stride;       // floats
  float normal[3];
  float eye_from_object[16], clip_from_eye[16];  // column-major
  float normal_matrix[9];                        // column-major
  float rescale;
  int normal_mode;  // shade::NormalMode: 0 as transformed, 1 normalize, 2 rescale (vertex/ static_asserts it)
  // User clip planes in eye space: a vertex's distance to plane i is (p0 x_e + p1 y_e) +
  // (p2 z_e + p3 w_e), the eye position not divided by w.
  int clip_plane_count = 0;
  float clip_planes[kKernelMaxClipDistances][4];
};
struct KernelVertexOut {
  float* clip[4];
  float* eye[3];
  float* normal[3];
  float* eye_z = nullptr;  // or the eye-space z not divided by w (fog's coordinate); nullptr: not wanted
  float* clip_distance[kKernelMaxClipDistances] = {};  // the first clip_plane_count are written
};
using TransformVerticesFn = void (*)(const KernelVertexIn& in, std::size_t first, int count, const KernelVertexOut& out);

// window_vertices: for `count` vertex records (`stride` floats, the clip position first), the
// outcode against the 7 clip planes and the user clip planes (bit 7 + i where the vertex's
// distance to user plane i, at float user_offset + i of its record, is not >= 0; 0x80000000
// for a non-finite position) and, where it is 0,
// the window position (setup.hpp's WindowVertex) at the start of its setup record, and its
// snapped X, Y in `xy` (two int32 a vertex, for binning: a quarter of a record's bytes; written
// for every vertex, meaningful where the outcode is 0).
struct KernelWindowIn {
  float planes[7][5];  // clip.hpp's ClipPlanes: p.x, p.y, p.z, p.w, d
  float vx, vy, vw, vh;
  float depth_near, depth_far;
  int user_count, user_offset;  // clip.hpp's ClipPlanes: the user clip planes' distances
};
using WindowVerticesFn = void (*)(const KernelWindowIn& in, const float* vertices, int stride, int count,
                                  std::uint32_t* codes, float* records, int record_stride, std::int32_t* xy);

// bin_triangles: binning's decisions for `count` triangles of a triangle list from `first`
// (bin/bin.hpp's classify_triangle() for each, which the tests hold it to): a BinKind per
// triangle, its pixel bounds [x0, x1) x [y0, y1) and, for kBinOneTile, the tile's index.
// Requires vertex_count < 2^30 (int32 gather offsets).
enum BinKind : std::int32_t {
  kBinOneTile = 0,     // unclipped, inside one tile: binned there, set up in the tile
  kBinFewTiles = 1,    // unclipped, at most max_binned_tiles tiles: binned in each
  kBinSetupNow = 2,    // unclipped, more tiles: set up once at draw time
  kBinNoPixel = 3,     // its bounds hold no pixel centre of the raster rectangle: dropped
  kBinCulled = 4,      // zero area or culled by facing: dropped and counted as culled
  kBinClip = 5,        // a vertex outside the clip volume: clipped
  kBinOutside = 6,     // all vertices outside one clip plane: dropped
  kBinDropped = 7,     // a vertex position is not finite: dropped and counted
  kBinOutOfRange = 8,  // an index is not below vertex_count (when check_range)
};
struct KernelBinIn {
  const std::uint32_t* indices;  // 3 per triangle
  const std::uint32_t* codes;    // the vertices' outcodes (0x80000000: not finite)
  const std::int32_t* xy;        // the vertices' snapped window X, Y (window_vertices)
  std::uint32_t vertex_count;
  std::int32_t check_range;
  std::int32_t rx0, ry0, rx1, ry1;  // the raster rectangle [rx0, rx1) x [ry0, ry1)
  std::int32_t front_is_ccw, cull_front, cull_back;
  std::int32_t tile_shift, tile_cols, max_binned_tiles;
};
struct KernelBinOut {
  std::int32_t* kind;
  std::int32_t* tile;
  std::int32_t* bounds[4];  // x0, y0, x1, y1
};
using BinTrianglesFn = void (*)(const KernelBinIn& in, std::size_t first, int count, const KernelBinOut& out);

// ---------------------------------------------------------------------------------------------
// Triangles as setup makes them (setup/setup.hpp's TriangleSetup holds one): what raster and the
// fragment stage read. Pixel bounds [x0, x1) x [y0, y1).
struct KernelBounds {
  std::int32_t x0, y0, x1, y1;
};

// A plane over pixel coordinates relative to the triangle's origin (x0, y0):
// value(x, y) = c + dx * (x - x0) + dy * (y - y0), at pixel centres.
struct KernelPlane {
  float c, dx, dy;
  float at(float fx, float fy) const { return c + dx * fx + dy * fy; }
};

struct KernelDraw;

struct KernelTriangle : KernelBounds {
  const KernelDraw* draw;  // the draw it comes from (deferred shading lights with its state)
  // Edge k (opposite vertex k) in reduced form: pixel (x, y) is covered when
  // c[k] + a[k] * x + b[k] * y > 0 for all k (exactly the 24.8 edge function at the pixel centre
  // with the fill rule; see setup.cpp).
  std::int64_t c[3];
  std::int32_t a[3], b[3];
  KernelPlane z;                 // window depth
  KernelPlane inv_w, bw1, bw2;   // sum(l_k / w_k), l_1 / w_1, l_2 / w_2 (perspective correction)
  float flat_color[4];           // flat shading: the provoking vertex's colour ...
  float flat_secondary[3];       // ... and its secondary colour (0 where there is none)
  std::int32_t back_face;
  // Attributes interpolated per pixel: for each, the value at vertex 0 and the differences to
  // vertices 1 and 2 (3 floats each). Gouraud: rgba; Phong: eye, normal, colour or material.
  std::int32_t attribute_count;
  const float* attributes;  // followed by kKernelAttributeSlack zeros
};
// The zeros after a triangle's attributes: kernels read any attribute's 3 floats as a group of
// 4 (transpose_columns4 in simd.hpp).
constexpr int kKernelAttributeSlack = 3;

// What the triangle kernel does with a covered pixel that passes the depth test.
enum KernelRasterMode : std::int32_t {
  kRasterFlat = 0,       // write the flat colour
  kRasterGouraud = 1,    // write the perspective-correct interpolated colour
  kRasterDeferred = 2,   // record the triangle as the pixel's winner; shaded later, once (Phong, textured)
  kRasterDepthOnly = 3,  // colour mask all false: depth only
  kRasterPhong = 4,      // light each fragment that passes (Phong where the nearest fragment does not suffice)
};

// GL's comparison functions in shade::CompareFunc's order (fragment/ static_asserts it).
enum KernelCompare : std::int32_t {
  kCompareNever = 0, kCompareLess, kCompareEqual, kCompareLessEqual,
  kCompareGreater, kCompareNotEqual, kCompareGreaterEqual, kCompareAlways,
};

// The fragment operations' modes and functions in the order of shade::FogMode + 1,
// shade::StencilOp, shade::BlendFactor, shade::BlendEquation and shade::LogicOp (fragment/
// static_asserts each).
enum KernelFogMode : std::int32_t { kFogOff = 0, kFogLinear, kFogExp, kFogExp2 };
enum KernelStencilOp : std::int32_t {
  kStencilKeep = 0, kStencilZero, kStencilReplace, kStencilIncrement, kStencilDecrement, kStencilInvert,
  kStencilIncrementWrap, kStencilDecrementWrap,
};
enum KernelBlendFactor : std::int32_t {
  kBlendZero = 0, kBlendOne, kBlendSrcColor, kBlendOneMinusSrcColor, kBlendDstColor, kBlendOneMinusDstColor,
  kBlendSrcAlpha, kBlendOneMinusSrcAlpha, kBlendDstAlpha, kBlendOneMinusDstAlpha, kBlendSrcAlphaSaturate,
  kBlendConstantColor, kBlendOneMinusConstantColor, kBlendConstantAlpha, kBlendOneMinusConstantAlpha,
};
enum KernelBlendEquation : std::int32_t { kBlendAdd = 0, kBlendSubtract, kBlendReverseSubtract, kBlendMin, kBlendMax };
constexpr std::int32_t kLogicCopy = 3;  // GL_COPY - GL_CLEAR
// A draw's texturing (fragment/texturing.hpp's TextureState, flattened): the levels in one
// array of ring-bordered RGBA8 texels (fragment/texture.hpp), the sampler, the environment, and
// where the texture coordinates (and the secondary colour) are among a triangle's attributes.
// Enumerations in shade::TextureFilter, TextureWrap, TextureFormat and TextureFunction's order
// (fragment/ static_asserts them).
constexpr int kKernelMaxTextureLevels = 15;
static_assert(kKernelMaxTextureLevels <= 16);
struct KernelTexture {
  const std::uint32_t* texels;
  // Per level (16 slots, the last unused, for lookup16() in simd.hpp):
  std::int32_t origin[16];  // index of level k's texel (0, 0)
  std::int32_t row[16];     // texels from one row to the next
  std::int32_t width[16], height[16];
  std::int32_t levels;      // the minification filter reads levels [0, levels)
  std::int32_t dimensions;  // 1 or 2
  std::int32_t border;      // the image has a border (CLAMP reads it), else the border colour
  std::int32_t min_filter, mag_filter, wrap_s, wrap_t;
  float border_color[4];
  float lod_switch;  // magnification where lambda <= lod_switch
  std::int32_t format, function;
  float env_color[4];
  std::int32_t texcoord;   // attribute index of s (t, r, q follow)
  std::int32_t secondary;  // attribute index of the secondary colour's red, or -1
};

// The per-fragment operations of a draw (fragment/fragment.hpp's FragmentState, flattened), in
// GL's order; each op is skipped when switched off. `ops` is 0 when no operation but fog, the
// depth test, blending and the colour write under the colour mask is on: the triangle kernel
// then runs exactly those on its short path, the common case.
struct KernelFragment {
  const KernelTexture* texture;  // 1. texturing and 2. the colour sum; nullptr: off
  std::int32_t mode;  // KernelRasterMode
  std::int32_t ops;   // any of polygon stipple, alpha test, stencil, logic op, Phong lit per fragment (not fog, blending)
  std::int32_t short_extras;  // fog, blending or texturing on: the short path's one test before the plain colours
  const std::uint32_t* polygon_stipple;  // 32 rows (bit x % 32 of row y % 32), or nullptr
  // 3. fog (fragment/fog.hpp): the fog varying is attribute fog_attribute of the triangle
  std::int32_t fog;  // KernelFogMode, kFogOff when off
  std::int32_t fog_per_vertex;  // the varying holds the factor
  std::int32_t fog_attribute;
  float fog_a, fog_b, fog_color[3];
  // 5. alpha test (fragment/alpha.hpp)
  std::int32_t alpha_test, alpha_func, alpha_reference;  // KernelCompare, unorm8 reference
  // 6. stencil test (fragment/stencil.hpp), on only with a stencil buffer
  std::int32_t stencil_test, stencil_func, stencil_reference, stencil_value_mask, stencil_write_mask;
  std::int32_t stencil_fail, stencil_depth_fail, stencil_depth_pass;  // KernelStencilOp
  // 7. depth test
  std::int32_t depth_test, depth_write;
  std::int32_t depth_func;   // KernelCompare
  float depth_min, depth_max;
  // 8. blending (fragment/blend.hpp), off while the logic op is on
  std::int32_t blend;
  std::int32_t blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha;  // KernelBlendFactor
  std::int32_t blend_equation_rgb, blend_equation_alpha;                       // KernelBlendEquation
  float blend_color[4];
  std::int32_t blend_over;  // SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ADD for RGB and alpha: the common case, without the switches
  // 10. logic op (fragment/logic_op.hpp): -1 off, else GL's op - GL_CLEAR
  std::int32_t logic_op;
  // 11. colour write mask
  std::uint32_t color_mask;  // bytes of an RGBA8 pixel that may change
};

// What setup reads of a draw (setup/setup.hpp's SetupState holds a pointer to it): the
// vertices' setup records (window position, then the varyings), the raster rectangle, facing
// and culling, and which varyings each face interpolates.
struct KernelSetup {
  const float* records;
  std::int32_t record_stride;       // floats
  std::int32_t rx0, ry0, rx1, ry1;  // the raster rectangle (framebuffer & viewport & scissor)
  std::int32_t front_is_ccw, cull_front, cull_back;
  std::int32_t flat;                  // flat shading: the provoking vertex's colour
  std::int32_t no_planes;             // nothing interpolated (flat, untextured): no planes but depth
  std::int32_t flat_color_offset[2];  // varying offset of the front (0) and back (1) colour
  std::int32_t flat_secondary_offset[2];  // ... and of its secondary colour, or -1
  // Polygon offset (spec/fragment.md section 8): o = max(|dz/dx|, |dz/dy|) offset_factor +
  // offset_units (units times the depth buffer's resolution) added to the depth plane.
  std::int32_t offset;
  float offset_factor, offset_units;
  std::int32_t attribute_count[2];    // the attributes a face interpolates ...
  std::int32_t attribute_offset[2][kKernelMaxVaryings];  // ... and their varying offsets
};

// What deferred Phong shading reads of a draw: the lighting, the draw's packed front and back
// materials, whether a back face is lit as such (two-sided), and what the attributes after the
// eye position and normal hold: a packed material (per-vertex materials), or a colour that the
// colour material applies to the face's material, or nothing.
// What a deferred winner's colour is: lit per pixel (Phong); its interpolated colour (Gouraud) or
// its flat colour (flat), both deferred only when textured, so that each visible pixel is textured
// once (fragment/fragment.hpp's PixelShader, whose values these are).
enum : std::int32_t { kShaderFlat = 0, kShaderGouraud = 1, kShaderPhong = 2 };
struct KernelPhong {
  std::int32_t shader;  // kShader*
  KernelLighting lighting;
  float material[2][kKernelMaterialFloats];
  std::int32_t two_sided;
  std::int32_t per_pixel_material;
  std::int32_t color_material[2];    // per face
  std::int32_t color_material_mode;  // shade::ColorMaterialMode (lighting/ static_asserts it)
};

// A draw as the kernels read it (the pipeline's DrawState holds one).
struct KernelDraw {
  KernelSetup setup;
  KernelFragment fragment;  // fragment.texture points at `texture` when texturing is on
  KernelPhong phong;
  KernelTexture texture;
};

// Sets up `count` triangles of one draw that are unclipped and were binned by their bounds,
// from their vertex indices (triangle i's three at indices + i * index_stride) and the draw's
// records, as setup_triangle() does each (its KernelTriangle part), bit for bit, into out[i]
// (allocated in `arena`).
// Returns how many, from the first, it set up: it stops before a group holding a triangle that
// setup_triangle() would reject.
using SetupTrianglesFn = int (*)(const KernelDraw& draw, const std::uint32_t* indices, std::size_t index_stride,
                                 int count, FrameArena& arena, const KernelTriangle** out);
// Triangles a tile hands to setup_triangles or draw_triangles at once (32: 0.3-1.3 % fewer
// instructions a frame than 8, each call's prologue and index copy paid less often; 64 ran the
// 1M-triangle sphere slower, its prefetches reaching too far ahead: docs/performance.md).
constexpr int kSetupBatch = 32;

struct KernelTarget {
  std::uint8_t* color;          // RGBA8 row at window y = 0
  std::ptrdiff_t color_stride;  // bytes from row y to row y + 1
  float* depth;                 // row-major, `width` floats a row
  std::int32_t width;
  std::uint8_t* stencil = nullptr;  // row-major, `width` bytes a row; nullptr: no stencil buffer
};

// One tile; `winners` holds 64 x 64 int32 (row-major, tile-relative): 0 for none, else the
// winner_id of the deferred triangle that last wrote the pixel. Kernels that write a colour
// clear a pixel's entry when `winners_live` (some entry may be non-zero); when it is 0 every
// entry is 0 and they leave the array alone.
struct KernelTile {
  std::int32_t x, y, width, height;
  std::int32_t* winners;
  std::int32_t winners_live = 1;
};

using RasterTriangleFn = void (*)(const KernelTriangle& t, const KernelFragment& fragment, const KernelTile& tile,
                                  const KernelTarget& target, std::int32_t winner_id);

// Sets up and draws, in order, `count` triangles of one draw into one tile, as setup_triangles()
// and raster_triangle() would one by one (bit for bit), with triangle i's vertex indices at
// indices[3 i ...] and winner id first_id + i. A small triangle is drawn straight from the setup
// lanes without a KernelTriangle in memory: out[i] is then nullptr, unless deferred shading made
// it the winner of a pixel (a setup in `arena`, as for every larger triangle). Returns how many,
// from the first, it drew: as setup_triangles(), it stops before a group holding a triangle
// setup_triangle() would reject.
using DrawTrianglesFn = int (*)(const KernelDraw& draw, const std::uint32_t* indices, int count, FrameArena& arena,
                                const KernelTile& tile, const KernelTarget& target, std::int32_t first_id,
                                const KernelTriangle** out);

// Deferred Phong shading's second half (fragment/deferred.hpp): every pixel of the tile whose
// winner id w is not 0 gets the colour of triangles[w - 1] lit there with its draw's state (and
// fog), under its draw's colour mask (fragment/'s phong_color() and colour write, to within the lighting
// kernel's tolerance), and every winner entry is cleared. Runs of one winner along a row are
// interpolated a vector at a time and lit in batches through light_points.
struct KernelResolveScratch {
  static constexpr int kBatch = 256;
  alignas(64) float position[3][kBatch];
  alignas(64) float normal[3][kBatch];
  alignas(64) float material[kKernelMaterialFloats][kBatch];
  alignas(64) float out[4][kBatch];
  alignas(64) float fog[kBatch];  // the fog varying, for draws with fog
  alignas(64) float secondary[3][kBatch];
  alignas(64) float texcoord[3][kBatch];  // textured: s / q, t / q and lambda of each pixel
  std::int32_t pixel_x[kBatch], pixel_y[kBatch];
  const KernelTriangle* triangle[kBatch];  // textured flat and Gouraud: each pixel's winner
};
using ResolveDeferredFn = void (*)(const KernelTile& tile, const KernelTarget& target,
                                   const KernelTriangle* const* triangles, KernelResolveScratch& scratch);

// Texturing and the colour sum of `count` fragments (arrays padded to whole vectors): the level
// of detail lod_log2(rho) (core/lod_log2.hpp), the texel at (s, t) (already divided by q), the
// environment with rgba and the secondary colour added, into rgba.
struct KernelTexturePoints {
  const float* s;
  const float* t;
  const float* rho;  // the scale factor: lambda = log2(rho)
  const float* secondary[3];
  float* rgba[4];
};
using TexturePointsFn = void (*)(const KernelTexture& t, const KernelTexturePoints& points, int count);

// Fills `rows` rows of `width` 32-bit values from `first` (rows `stride` values apart), under
// `mask` (the bits that change; all ones: a plain fill). `streaming`: nothing reads the rows soon,
// so whole aligned rows go past the caches (non-temporal stores where the CPU has them).
using FillRowsFn = void (*)(std::uint32_t* first, std::ptrdiff_t stride, int width, int rows, std::uint32_t value,
                            std::uint32_t mask, int streaming);

struct Kernels {
  const char* isa;  // "baseline", "avx2", "avx512"
  int lanes;        // float lanes (1 in a scalar build)
  LightPointsFn light_points;
  RasterTriangleFn raster_triangle;
  SetupTrianglesFn setup_triangles;
  DrawTrianglesFn draw_triangles;
  BinTrianglesFn bin_triangles;
  TransformVerticesFn transform_vertices;
  WindowVerticesFn window_vertices;
  ResolveDeferredFn resolve_deferred;
  FillRowsFn fill_rows;
  TexturePointsFn texture_points;
};

// The table for this CPU: AVX-512, AVX2 or the baseline build, or the one SHADE_ISA names
// (baseline|avx2|avx512) when this CPU runs it.
const Kernels& kernels();
// A given table, or nullptr when it is not built or this CPU cannot run it.
const Kernels* kernels_for(const char* isa);
// Every table this build has and this CPU runs, the baseline first.
int available_kernels(const Kernels** out, int capacity);

constexpr int kKernelPadding = 16;
inline int padded(int count) { return (count + kKernelPadding - 1) / kKernelPadding * kKernelPadding; }

}  // namespace shade::detail
