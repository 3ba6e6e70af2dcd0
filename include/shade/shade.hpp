// shade: the public C++ API. Meshes, materials, lights, cameras, a framebuffer and a renderer
// that draws with the fixed-function lighting model of spec/lighting.md (flat, Gouraud, Phong).
// Coordinates: object -> world -> eye (camera at the origin looking down -z) -> clip; window
// coordinates have y up (OpenGL convention), pixel (0,0) is the bottom-left one.
#pragma once

#include <shade/version.hpp>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace shade {

// ---------------------------------------------------------------------------------------------
// Errors are values: a Status (success or an Error) or an Expected<T> (a value or an Error). An
// Error has a code a program can branch on and a message for people that names the offending
// argument, file or index. Neither can be ignored ([[nodiscard]]), and an Expected cannot be made
// from a success: a function returning Expected<T> returns a T or an Error
// (`return Status::error("...")`, `return other.failure()`).
enum class ErrorCode : std::uint8_t {
  InvalidArgument,  // a value out of range, sizes that disagree, a bad combination of options
  NotFound,         // a file, folder or name that does not exist
  InvalidData,      // a file or buffer whose content is malformed, truncated or hostile
  Unsupported,      // valid, but not something shade does (a format, a feature, an ISA)
  LimitExceeded,    // a size, count, memory or time limit
  IoError,          // a file that cannot be read or written
  Internal,         // a bug in shade
};
const char* to_string(ErrorCode code);

class Error {
public:
  Error(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }

private:
  ErrorCode code_;
  std::string message_;
};

class [[nodiscard]] Status {
public:
  Status() = default;  // success
  Status(Error error) : error_(std::move(error)) {}
  static Status success() { return {}; }
  static Error error(std::string message, ErrorCode code = ErrorCode::InvalidArgument) {
    return Error(code, std::move(message));
  }
  bool ok() const { return !error_; }
  explicit operator bool() const { return ok(); }
  // The error's message; empty on success.
  const std::string& message() const {
    static const std::string none;
    return error_ ? error_->message() : none;
  }
  // The error's code (Internal on success: ask ok() first).
  ErrorCode code() const { return error_ ? error_->code() : ErrorCode::Internal; }
  // The error, to pass on; on success an Internal error that says so.
  Error failure() const { return error_ ? *error_ : Error(ErrorCode::Internal, "failure() of a success"); }

private:
  std::optional<Error> error_;
};

template <class T> class [[nodiscard]] Expected {
public:
  Expected(T value) : v_(std::move(value)) {}
  Expected(Error error) : v_(std::move(error)) {}
  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  // The error's message; empty when there is a value.
  const std::string& message() const {
    static const std::string none;
    return has_value() ? none : std::get<1>(v_).message();
  }
  ErrorCode code() const { return has_value() ? ErrorCode::Internal : std::get<1>(v_).code(); }
  Error failure() const { return has_value() ? Error(ErrorCode::Internal, "failure() of a value") : std::get<1>(v_); }
  Status status() const { return has_value() ? Status::success() : Status(std::get<1>(v_)); }

private:
  std::variant<T, Error> v_;
};

// ---------------------------------------------------------------------------------------------
// Enumerations of the fixed-function state.
enum class Shading { Flat, Gouraud, Phong };
enum class Primitive { Points, Lines, Triangles };
enum class Face { Front, Back, FrontAndBack };
enum class Winding { CounterClockwise, Clockwise };
enum class CompareFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
// How transformed normals are treated (GL_NORMALIZE / GL_RESCALE_NORMAL / neither).
enum class NormalMode { AsTransformed, Normalize, Rescale };
enum class ColorMaterialMode { Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };
// The per-fragment operations after lighting (spec/fragment.md): fog, the stencil test,
// blending and the logic op, in GL's order of their enums.
enum class FogMode { Linear, Exp, Exp2 };
// INCR, DECR saturate at 255 and 0; the wrapping forms (GL 1.4, EXT_stencil_wrap) wrap around.
enum class StencilOp { Keep, Zero, Replace, Increment, Decrement, Invert, IncrementWrap, DecrementWrap };
enum class BlendFactor {
  Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha,
  DstAlpha, OneMinusDstAlpha, SrcAlphaSaturate, ConstantColor, OneMinusConstantColor, ConstantAlpha,
  OneMinusConstantAlpha,
};
enum class BlendEquation { Add, Subtract, ReverseSubtract, Min, Max };
// GL's sixteen logic ops in the order of GL_CLEAR (0x1500) to GL_SET (0x150F).
enum class LogicOp {
  Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, Invert, OrReverse, CopyInverted,
  OrInverted, Nand, Set,
};
// Reference: the plain executable specification (per-pixel edge functions, one thread).
// Tiled: the binned, tiled, multi-threaded path. Auto: Tiled unless SHADE_BACKEND=reference.
enum class Backend { Auto, Reference, Tiled };
// The instruction set of the tiled back end's SIMD kernels. Auto: SHADE_ISA if set, else the best
// this CPU runs. Baseline is SSE2 on x86-64 and NEON on aarch64 (one lane in a scalar build).
enum class Isa { Auto, Baseline, Avx2, Avx512 };
const char* to_string(Isa isa);
// Whether this build has the kernels of `isa` and this CPU runs them (Auto: always).
bool isa_available(Isa isa);

const char* to_string(Shading s);

// ---------------------------------------------------------------------------------------------
// Material, light and light model: spec sections 2-4; defaults are the spec's.
struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;  // [0,128]
};

struct Light {
  // Homogeneous position: w = 0 is a directional light shining from direction xyz.
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  // The defaults of GL_LIGHT0; Light::gl_default(i) gives those of GL_LIGHTi.
  glm::vec4 diffuse{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 specular{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};
  float spot_exponent = 0.0f;  // [0,128]
  float spot_cutoff = 180.0f;  // degrees, [0,90] or exactly 180 (no cone)
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;
  // false: position and direction are in world coordinates, moved to eye coordinates by the
  // camera (Scene) or by DrawCall::eye_from_world; true: they are in eye coordinates (a
  // headlight; what glLight stores).
  bool eye_space = false;

  static Light gl_default(int index);
  static Light directional(glm::vec3 towards_light, glm::vec3 color = glm::vec3(1.0f));
  static Light point(glm::vec3 position, glm::vec3 color = glm::vec3(1.0f));
  static Light spot(glm::vec3 position, glm::vec3 direction, float cutoff_degrees,
                    float exponent, glm::vec3 color = glm::vec3(1.0f));
};

struct LightModel {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  bool local_viewer = false;
  bool two_sided = false;
  bool separate_specular = false;
};

struct ColorMaterial {
  bool enabled = false;
  Face face = Face::FrontAndBack;
  ColorMaterialMode mode = ColorMaterialMode::AmbientAndDiffuse;
};

// Checks the ranges of spec section 8; the message names the offending field.
Status validate(const Material& m);
Status validate(const Light& l);

// Moves a light given in the coordinates that `eye_from_space` maps to eye coordinates (the
// position by the whole matrix, the spot direction by its upper 3x3), as glLight does.
Light to_eye_space(const Light& light, const glm::mat4& eye_from_space);

// ---------------------------------------------------------------------------------------------
// Framebuffer: RGBA8 colour and float depth, and an 8-bit stencil buffer when asked for. Row y = 0 is the bottom row (window coordinates);
// the colour memory holds rows bottom first unless created with top_row_first (PNG order).
struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct FramebufferOptions {
  bool stencil = false;  // an 8-bit stencil buffer (cleared to 0); without one the stencil test passes
};

class Framebuffer {
public:
  static constexpr int kMaxSize = 16384;
  // Owns its storage. Fails on a size <= 0, > kMaxSize, or one whose buffers would not fit.
  static Expected<Framebuffer> create(int width, int height, const FramebufferOptions& options = {});
  // Renders into memory the caller owns (OSMesa style): `row_length` pixels between rows,
  // rows bottom first unless `top_row_first`. The depth (and stencil) buffer is still owned.
  static Expected<Framebuffer> wrap(std::uint8_t* rgba, int width, int height, int row_length,
                                    bool top_row_first, const FramebufferOptions& options = {});

  Framebuffer();
  Framebuffer(Framebuffer&&) noexcept;
  Framebuffer& operator=(Framebuffer&&) noexcept;
  ~Framebuffer();

  int width() const;
  int height() const;
  // The pixel at window coordinates (x, y), y up.
  std::array<std::uint8_t, 4> pixel(int x, int y) const;
  float depth(int x, int y) const;
  std::uint8_t* row(int y);  // RGBA8 row at window y
  const std::uint8_t* row(int y) const;
  float* depth_row(int y);
  const float* depth_row(int y) const;
  bool has_stencil() const;
  std::uint8_t stencil(int x, int y) const;  // 0 outside, or without a stencil buffer
  std::uint8_t* stencil_row(int y);          // nullptr without a stencil buffer
  const std::uint8_t* stencil_row(int y) const;
  // Fills colour and/or depth inside `area` (default: everything) honouring the colour mask.
  void clear_color(glm::vec4 color, const std::optional<Rect>& area = std::nullopt,
                   std::array<bool, 4> mask = {true, true, true, true});
  void clear_depth(float depth, const std::optional<Rect>& area = std::nullopt);
  // The stencil bits `mask` lets change (nothing without a stencil buffer).
  void clear_stencil(std::uint8_t value, const std::optional<Rect>& area = std::nullopt, std::uint8_t mask = 0xff);
  // Tightly packed RGBA8, top row first (image order).
  std::vector<std::uint8_t> to_rgba_top_down() const;
  Status write_png(const std::string& path) const;
  Expected<std::vector<std::uint8_t>> encode_png() const;  // the bytes of a PNG file

private:
  struct Impl;
  // Shared so that a Renderer holding queued work can tell when the storage is gone.
  std::shared_ptr<Impl> impl_;
  friend struct FramebufferAccess;
};

// ---------------------------------------------------------------------------------------------
// Textures (spec/fragment.md sections 2-4): 1D and 2D images with their mipmaps, the sampler
// state that reads them, the texture environment that combines a texel with the fragment's
// colour, and texture coordinate generation.

// GL's base formats: which texel channels mean what. Texels are stored as RGBA8 whatever the
// format; the format says which of them the texture environment reads (Lt, It, At, Ct).
enum class TextureFormat { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };
enum class TextureFilter {
  Nearest, Linear,
  NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear,
};
enum class TextureWrap { Repeat, Clamp, ClampToEdge };
enum class TextureFunction { Modulate, Replace, Decal, Blend };  // the texture environment
enum class TexGenMode { ObjectLinear, EyeLinear, SphereMap };

// One level of a texture image: `width` x `height` texels inside a border of `border` (0 or 1)
// texels on every side; `rgba` holds (width + 2 border) x (height + 2 border) RGBA8 texels, rows
// bottom first (texture coordinate t grows with the row), the border included. A 1D level has
// height 1 and one row of width + 2 border texels (its border is at both ends only).
struct TextureImage {
  int width = 0, height = 1;
  int border = 0;
  std::vector<std::uint8_t> rgba;
};

// An immutable texture: its levels, shared by every copy of the handle (cheap to copy; a draw
// keeps what it reads alive until the frame is written).
class Texture {
public:
  static constexpr int kMaxSize = 16384;  // texels a side (border excluded)
  static constexpr int kMaxLevels = 15;   // 16384 to 1

  Texture() = default;
  // From its levels, level 0 first: each level half the size of the one before (rounded down,
  // at least 1) with the same border, for a mipmapped texture; one level, for a texture used
  // without mipmaps. `dimensions` 1 (heights 1) or 2. Errors name the level and the problem.
  static Expected<Texture> create(std::vector<TextureImage> levels, TextureFormat format, int dimensions = 2);
  // From RGBA8 pixels, tightly packed, rows bottom first, without a border; with `mipmaps`, the
  // whole chain down to 1 x 1 made by averaging 2 x 2 texels (GLU's gluBuild2DMipmaps box filter).
  static Expected<Texture> from_rgba8(std::span<const std::uint8_t> pixels, int width, int height,
                                      TextureFormat format = TextureFormat::Rgba, bool mipmaps = true);

  bool empty() const { return !impl_; }
  int dimensions() const;
  int levels() const;
  TextureFormat format() const;
  TextureImage level(int i) const;  // a copy of level i as given (0 <= i < levels())
  // Levels down to 1 x 1, each half the one before: mipmap filters can read it.
  bool mipmap_complete() const;

  struct Impl;
  const std::shared_ptr<const Impl>& impl() const { return impl_; }

private:
  std::shared_ptr<const Impl> impl_;
};

// How a texture is read (GL's texture parameters; GL's defaults).
struct Sampler {
  TextureFilter min_filter = TextureFilter::NearestMipmapLinear;
  TextureFilter mag_filter = TextureFilter::Linear;  // Nearest or Linear
  TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
  glm::vec4 border_color{0.0f, 0.0f, 0.0f, 0.0f};  // read by Clamp where the image has no border
};

// Texture coordinate generation for one coordinate (s, t, r or q). EyeLinear's plane is in eye
// coordinates (glTexGen's plane times the inverse of the modelview current then); SphereMap
// is for s and t only.
struct TexGen {
  bool enabled = false;
  TexGenMode mode = TexGenMode::EyeLinear;
  glm::vec4 plane{0.0f};
};

struct Texturing {
  Texture texture;  // empty: no texturing
  Sampler sampler;
  TextureFunction function = TextureFunction::Modulate;
  glm::vec4 env_color{0.0f, 0.0f, 0.0f, 0.0f};  // TEXTURE_ENV_COLOR, for Blend
  glm::mat4 texture_matrix{1.0f};               // applied to (s, t, r, q) per vertex
  std::array<TexGen, 4> texgen{};               // s, t, r, q
};

// ---------------------------------------------------------------------------------------------
// DrawCall: one batch of primitives with all the state that draws it. Spans are read during
// Renderer::draw only. Lights are in eye coordinates.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // width == 0: the whole framebuffer
};

// One attribute per vertex in memory the caller owns: `count` elements of `components` floats,
// element i at `data` + i * `stride` bytes (stride 0: tightly packed; else a multiple of 4 bytes,
// at least components * 4). Made from spans and vectors of glm vectors, or from a raw pointer
// with a stride (interleaved vertex arrays, as glVertexPointer gives them).
struct AttributeView {
  const float* data = nullptr;
  std::size_t count = 0;
  int components = 0;
  std::size_t stride = 0;  // bytes

  AttributeView() = default;
  AttributeView(const float* data_, std::size_t count_, int components_, std::size_t stride_ = 0)
      : data(data_), count(count_), components(components_), stride(stride_) {}
  template <glm::length_t N>
  AttributeView(std::span<const glm::vec<N, float, glm::defaultp>> v)
      : data(v.empty() ? nullptr : &v[0][0]), count(v.size()), components(int(N)) {}
  template <glm::length_t N>
  AttributeView(std::span<glm::vec<N, float, glm::defaultp>> v)
      : AttributeView(std::span<const glm::vec<N, float, glm::defaultp>>(v)) {}
  template <glm::length_t N>
  AttributeView(const std::vector<glm::vec<N, float, glm::defaultp>>& v)
      : AttributeView(std::span<const glm::vec<N, float, glm::defaultp>>(v)) {}
  template <glm::length_t N, std::size_t K>
  AttributeView(const std::array<glm::vec<N, float, glm::defaultp>, K>& v)
      : AttributeView(std::span<const glm::vec<N, float, glm::defaultp>>(v)) {}
  template <glm::length_t N, std::size_t K>
  AttributeView(const glm::vec<N, float, glm::defaultp> (&v)[K])
      : AttributeView(std::span<const glm::vec<N, float, glm::defaultp>>(v)) {}

  bool empty() const { return count == 0; }
  std::size_t size() const { return count; }
  std::size_t stride_bytes() const { return stride ? stride : std::size_t(components) * sizeof(float); }
  // Element i with the components it lacks taken from `defaults`.
  glm::vec4 at(std::size_t i, glm::vec4 defaults) const {
    const float* e = reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(data) + i * stride_bytes());
    for (int k = 0; k < components && k < 4; ++k) defaults[k] = e[k];
    return defaults;
  }
};

// The per-fragment operations after lighting (spec/fragment.md sections 5-7), each off by
// default, and the state of wide, stippled and smooth points, lines and polygons (section 8).
struct Fog {
  bool enabled = false;
  FogMode mode = FogMode::Exp;
  float density = 1.0f;            // EXP, EXP2; >= 0
  float start = 0.0f, end = 1.0f;  // LINEAR
  glm::vec4 color{0.0f};           // clamped to [0, 1]; the fragment's alpha is kept
  // The fog factor computed at each vertex and interpolated (GL_FOG_HINT GL_FASTEST) instead of
  // at each fragment from the interpolated eye-space depth |z_e| (the default, as Mesa does).
  bool per_vertex = false;
};

struct AlphaTest {
  bool enabled = false;
  CompareFunc func = CompareFunc::Always;
  float reference = 0.0f;  // clamped to [0, 1]; compared with the alpha at the framebuffer's 8 bits
};

struct StencilTest {
  bool enabled = false;  // without a stencil buffer (FramebufferOptions) the test always passes
  CompareFunc func = CompareFunc::Always;
  int reference = 0;               // clamped to [0, 255]
  std::uint8_t value_mask = 0xff;  // ANDed with the reference and the stored value before comparing
  std::uint8_t write_mask = 0xff;  // the stencil bits the operations may change
  StencilOp fail = StencilOp::Keep;        // the stencil test fails
  StencilOp depth_fail = StencilOp::Keep;  // it passes and the depth test fails
  StencilOp depth_pass = StencilOp::Keep;  // both pass (or the depth test is off)
};

// C = Cs S + Cd D (or the equation's other forms) per channel, clamped to [0, 1]; Cd is what the
// framebuffer holds, destination alpha included.
struct Blend {
  bool enabled = false;
  BlendFactor src_rgb = BlendFactor::One, dst_rgb = BlendFactor::Zero;
  BlendFactor src_alpha = BlendFactor::One, dst_alpha = BlendFactor::Zero;
  BlendEquation equation_rgb = BlendEquation::Add, equation_alpha = BlendEquation::Add;
  glm::vec4 color{0.0f};  // the constant colour of the CONSTANT factors, clamped to [0, 1]
};

// o = m factor + r units added to the window depth of a polygon's fragments, m its largest depth
// slope (max(|dz/dx|, |dz/dy|)), r = `unit`; `fill` for triangles, `line` and `point` for the lines
// and points a polygon mode draws (their polygon's m comes with DrawCall::offset_slopes).
struct PolygonOffset {
  bool fill = false, line = false, point = false;
  float factor = 0.0f, units = 0.0f;
  float unit = 1.0f / 16777215.0f;  // r: the smallest difference a 24-bit depth buffer resolves
};

struct LineStipple {
  int factor = 1;                 // [1, 256]: each bit of the pattern covers `factor` fragments
  std::uint16_t pattern = 0xffff;  // bit 0 first
};

// The two faces' materials of a vertex (two-sided lighting lights back faces with `back`).
struct FaceMaterials {
  Material front;
  Material back;
};

struct DrawCall {
  Primitive primitive = Primitive::Triangles;
  // Per-vertex streams; each non-empty stream has one entry per position.
  AttributeView positions;  // object coordinates: 2, 3 or 4 components (z = 0, w = 1 when absent)
  AttributeView normals;    // 3 components; empty: `normal` for every vertex
  AttributeView colors;     // 3 or 4 components (a = 1 when absent); empty: `color` for every vertex
  AttributeView texcoords;  // 1 to 4 components (t = r = 0, q = 1 when absent); empty: `texcoord`
  // Materials that change from vertex to vertex (glMaterial between glBegin and glEnd): vertex i
  // takes materials[material_index[i]]. Empty: front_material and back_material for every vertex.
  std::span<const FaceMaterials> materials;
  std::span<const std::uint32_t> material_index;
  // Triangles (or lines, points) by index; empty: vertices in order. For flat shading the
  // provoking vertex is the last of each primitive.
  std::span<const std::uint32_t> indices;
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};

  glm::mat4 eye_from_object{1.0f};  // the modelview matrix
  glm::mat4 clip_from_eye{1.0f};    // the projection matrix
  NormalMode normal_mode = NormalMode::AsTransformed;

  bool lighting = true;
  // Lights with eye_space set are in eye coordinates; the others are moved there by
  // eye_from_world (the camera's view matrix; identity: world and eye coordinates agree).
  std::span<const Light> lights;
  glm::mat4 eye_from_world{1.0f};
  LightModel light_model;
  Material front_material;
  Material back_material;
  ColorMaterial color_material;
  Shading shading = Shading::Gouraud;
  // Texturing (on when texturing.texture is not empty and, for a mipmap filter, mipmap-complete).
  Texturing texturing;

  Viewport viewport;
  float depth_near = 0.0f, depth_far = 1.0f;
  std::optional<Rect> scissor;
  bool depth_test = true;
  CompareFunc depth_func = CompareFunc::Less;
  bool depth_write = true;
  std::array<bool, 4> color_mask{true, true, true, true};
  bool cull = false;
  Face cull_face = Face::Back;
  Winding front_face = Winding::CounterClockwise;

  // User clip planes (at most kMaxClipPlanes) in eye coordinates: a point is kept where
  // dot(plane, eye position) >= 0; clipping interpolates every attribute, as the view volume's.
  static constexpr int kMaxClipPlanes = 6;
  std::span<const glm::vec4> clip_planes;

  // Points and lines (spec/fragment.md section 8).
  // Sizes and widths above 255 are drawn at 255.
  float point_size = 1.0f;    // > 0: rounded to a whole size >= 1 unless point_smooth
  bool point_smooth = false;  // a disc of diameter max(point_size, 2), as Mesa 22.3 draws it (no partial coverage)
  float line_width = 1.0f;    // > 0: rounded to a whole width >= 1 unless line_smooth
  bool line_smooth = false;   // Mesa's antialiased lines: each pixel's coverage multiplies alpha
  std::optional<LineStipple> line_stipple;
  // Lines: line i goes on with line i - 1's stipple counter (a strip or loop) where
  // line_continues[i] != 0; empty: every line starts the pattern anew. One entry per line.
  std::span<const std::uint8_t> line_continues;

  // Polygons.
  PolygonOffset polygon_offset;
  // Lines and points that outline polygons (a polygon mode): each primitive's polygon's depth
  // slope m for polygon_offset; empty: m = 0. One entry per line or point.
  std::span<const float> offset_slopes;
  // A 32 x 32 pattern anchored at the window origin: pixel (x, y) is drawn when bit x % 32 of
  // row y % 32 is set.
  std::optional<std::array<std::uint32_t, 32>> polygon_stipple;
  bool polygon_smooth = false;  // edge pixels take their coverage in alpha

  // The per-fragment operations, in GL's order (the depth test, masks and scissor are above).
  Fog fog;
  AlphaTest alpha_test;
  StencilTest stencil;
  Blend blend;
  std::optional<LogicOp> logic_op;  // GL_COLOR_LOGIC_OP; blending is skipped while it is on
};

// The colour the vertex stage gives `call`'s first vertex (its position, normal, colour and
// material, lit with the call's lights and light model, front face), or its colour clamped when
// lighting is off: what GL keeps for the raster position (glRasterPos). No framebuffer needed.
glm::vec4 vertex_color(const DrawCall& call);

// ---------------------------------------------------------------------------------------------
// Feedback: the primitives a DrawCall becomes after the vertex stage, clipping and culling, in
// window coordinates, without drawing them (what OpenGL's feedback and selection modes report,
// GL 2.1 sections 5.2 and 5.3). Vertices are transformed and lit exactly as draw() does it;
// primitives are clipped to the view volume itself (draw() clips x and y to a guard band and
// lets the scissor cut the rest) and triangles are culled by the sign of their window area and
// the call's cull state (a triangle of zero area is back facing, GL 2.1 section 3.5.1).
struct FeedbackVertex {
  glm::vec4 window{0.0f};  // window x, y (not snapped to subpixels) and z (in the depth range); w: clip w
  // The primary colour (with separate specular, without the specular term), lit or unlit,
  // clamped, of the face the primitive shows; flat shading gives every vertex the provoking one's.
  glm::vec4 color{0.0f};
  // The texture coordinates: the call's (or generated), times its texture matrix, clipped.
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};
};

// Where edge k of a fed-back triangle (from its vertex k to vertex k + 1 mod 3) lies: on edge 0
// (v0 v1), 1 (v1 v2) or 2 (v2 v0) of the call's triangle it comes from, on a clip plane (made by
// clipping), or inside the clipped polygon (a diagonal of its fan).
constexpr std::int8_t kFeedbackEdgeClipped = -2;
constexpr std::int8_t kFeedbackEdgeInterior = -1;

struct FeedbackPrimitive {
  Primitive kind = Primitive::Triangles;
  std::uint32_t first = 0;   // vertices[first, first + 1, 2 or 3 by kind)
  std::uint32_t source = 0;  // the call's primitive it comes from (element index / vertices per primitive)
  bool clipped = false;      // cut by a clip plane
  bool front = true;         // triangles: the face shown; points and lines: true
  std::array<std::int8_t, 3> edges{0, 1, 2};  // triangles: see kFeedbackEdgeClipped
};

struct Feedback {
  std::vector<FeedbackVertex> vertices;
  std::vector<FeedbackPrimitive> primitives;  // in the call's order
};

// A triangle cut by clipping comes back as the fan (p[q], p[q + 1], p[0]), q = 1 .. n - 2, of its
// clipped polygon p[0 .. n-1] (draw() rasterizes the same triangles); an uncut one as it is.
// Fails as draw() would on a call it cannot draw; `target` gives the default viewport.
Expected<Feedback> feedback(const Framebuffer& target, const DrawCall& call);

// ---------------------------------------------------------------------------------------------
// Geometry and scenes.
struct Mesh {
  Primitive primitive = Primitive::Triangles;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;          // empty or one per position
  std::vector<glm::vec4> colors;           // empty or one per position (colour material)
  std::vector<glm::vec2> texcoords;        // empty or one per position
  // Materials per vertex: vertex i takes materials[material_index[i]] (both empty: the object's).
  std::vector<FaceMaterials> materials;
  std::vector<std::uint32_t> material_index;
  std::vector<std::uint32_t> indices;      // empty: non-indexed

  // Sizes agree, indices in range, coordinates finite; the message says which is wrong.
  Status validate() const;
};

// Simple shapes (counter-clockwise outside, unit normals), used by the demo, tests and benches.
Mesh make_sphere(float radius, int slices, int stacks);
Mesh make_box(glm::vec3 half_extent);
Mesh make_plane(float width, float depth, int divisions);  // in y = 0, facing +y
Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments);
Mesh make_cylinder(float radius, float height, int segments);  // axis +y, centred, capped

struct Camera {
  glm::mat4 eye_from_world{1.0f};
  glm::mat4 clip_from_eye{1.0f};

  static Camera look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float fovy_degrees,
                        float aspect, float z_near, float z_far);
  static Camera orthographic(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float half_height,
                             float aspect, float z_near, float z_far);
};

// How a scene object's fragments meet what is drawn already (glTF's alphaMode). The alpha is
// the lit diffuse alpha (or the vertex colour's, or the unlit colour's) times the texel's.
enum class AlphaMode {
  Opaque,  // the alpha is not looked at
  Mask,    // fragments with alpha < alpha_cutoff are discarded (the alpha test GEQUAL), the rest opaque
  // Blended over what lies behind it: C = Cs As + Cd (1 - As) (SRC_ALPHA, ONE_MINUS_SRC_ALPHA),
  // A = As + Ad (1 - As), depth tested but not written. Drawn after the opaque objects.
  Blend,
};

struct SceneObject {
  std::shared_ptr<const Mesh> mesh;
  glm::mat4 world_from_object{1.0f};
  Material front_material;
  Material back_material;
  ColorMaterial color_material;
  Texturing texturing;  // the mesh's texcoords (or texgen) and the texture, if any
  std::optional<Shading> shading;  // default: the scene's
  bool lighting = true;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // Mask: in [0, 1]
  // Points and lines of the mesh: the size and width in pixels (> 0, at most kMaxPointSize);
  // smooth: round points and antialiased lines, their edge pixels blended over what lies behind
  // by their coverage (fragments of no coverage discarded; depth written unless Blend).
  static constexpr float kMaxPointSize = 256.0f;
  float point_size = 1.0f;
  float line_width = 1.0f;
  bool smooth = false;
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  LightModel light_model;
  std::vector<SceneObject> objects;
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
  Shading shading = Shading::Gouraud;
  bool cull_back_faces = false;
  NormalMode normal_mode = NormalMode::Normalize;
  // Renderer::render draws the opaque and Mask objects first in their order, then the Blend ones
  // back to front (by the eye-space depth of their bounding box's centre) and, with this on,
  // each Blend object's primitives back to front too (by the eye-space depth of their centroid,
  // sorted again every render: a translucent closed mesh looks right from any side).
  bool sort_blended_primitives = true;
};

// The draw calls Renderer::render makes of a scene, in the order it submits them: object
// objects[i] becomes calls[i]. The calls point into the scene (its meshes and lights) and into
// `sorted_indices` (the blended objects' primitives back to front); both must outlive them.
struct SceneDrawList {
  std::vector<DrawCall> calls;
  std::vector<std::size_t> objects;
  std::vector<std::vector<std::uint32_t>> sorted_indices;
};
// Fails on an object without a mesh, an invalid mesh or an out-of-range alpha cutoff, point
// size or line width; the message names the object.
Expected<SceneDrawList> scene_draw_list(const Scene& scene);

// ---------------------------------------------------------------------------------------------
struct RendererOptions {
  int threads = 0;  // 0: SHADE_THREADS if set, else one per hardware thread; 1: the calling thread only
  Backend backend = Backend::Auto;  // SHADE_BACKEND=reference|tiled overrides Auto
  Isa isa = Isa::Auto;              // the tiled back end's kernels; a given one must be available
};

struct RenderStats {
  std::uint64_t triangles_in = 0;      // primitives submitted
  std::uint64_t triangles_drawn = 0;   // reached rasterization (after clip and cull)
  std::uint64_t triangles_culled = 0;  // back-face culled or zero-area
  std::uint64_t triangles_clipped = 0; // needed clipping
  std::uint64_t triangles_dropped = 0; // non-finite coordinates
};

class Renderer {
public:
  // Fails on a thread count outside [0, 256] or an ISA this build or CPU lacks.
  static Expected<Renderer> create(const RendererOptions& options = {});
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  // Transforms, lights, clips and sets up the primitives now; the pixels are written by the
  // next finish() (or earlier). Draws land in submission order.
  [[nodiscard]] Status draw(Framebuffer& target, const DrawCall& call);
  // Clears after the draws queued so far; the stencil bits `stencil_mask` lets change (when the
  // target has a stencil buffer).
  void clear(Framebuffer& target, std::optional<glm::vec4> color, std::optional<float> depth,
             const std::optional<Rect>& area = std::nullopt,
             std::array<bool, 4> color_mask = {true, true, true, true},
             std::optional<std::uint8_t> stencil = std::nullopt, std::uint8_t stencil_mask = 0xff);
  // Writes every queued pixel; the framebuffer is complete when it returns.
  void finish();
  // Clears to the background, draws every object with the scene's lights and camera (opaque
  // first, then the blended ones back to front: Scene::sort_blended_primitives), finishes.
  [[nodiscard]] Status render(const Scene& scene, Framebuffer& target);

  // The smallest and largest of `indices` ({0xffffffff, 0} when there are none), a long list
  // scanned on the renderer's threads: what a caller whose vertex arrays carry no length needs
  // to know which vertices a draw reads (OpenGL 1.1's glDrawElements).
  std::pair<std::uint32_t, std::uint32_t> index_range(std::span<const std::uint32_t> indices);

  Backend backend() const;
  Isa isa() const;  // the kernels the tiled back end runs (Auto on the reference back end: none)
  int threads() const;
  const RenderStats& stats() const;
  void reset_stats();

private:
  Renderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shade
