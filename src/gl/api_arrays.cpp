// GL client vertex arrays (GL 2.1 section 2.8, GL 1.1's arrays, colour index and edge flag ones
// included): the pointer commands, glEnable/DisableClientState, glArrayElement, glDrawArrays,
// glDrawElements, glInterleavedArrays and glGetPointerv. Array elements feed the immediate-mode path, so they
// are lit, coloured and assembled exactly as glBegin/glEnd. In a display list the array data
// is read when the list is compiled, as GL requires.
#include "context.hpp"

#include "primitive.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>

using namespace shade::gl;

namespace {

std::size_t type_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

// Component k of element i as a float; `normalized` maps integers as colours and normals do.
float read_component(const ClientArray& a, GLint i, int k, bool normalized) {
  const std::size_t size = type_size(a.type);
  const std::size_t stride = a.stride > 0 ? std::size_t(a.stride) : size * std::size_t(a.size);
  const unsigned char* p =
      static_cast<const unsigned char*>(a.pointer) + std::size_t(i) * stride + std::size_t(k) * size;
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (a.type) {
    case GL_BYTE: { const double v = load(GLbyte{}); return normalized ? signed_to_float(v, 8) : float(v); }
    case GL_UNSIGNED_BYTE: { const double v = load(GLubyte{}); return normalized ? unsigned_to_float(v, 8) : float(v); }
    case GL_SHORT: { const double v = load(GLshort{}); return normalized ? signed_to_float(v, 16) : float(v); }
    case GL_UNSIGNED_SHORT: { const double v = load(GLushort{}); return normalized ? unsigned_to_float(v, 16) : float(v); }
    case GL_INT: { const double v = load(GLint{}); return normalized ? signed_to_float(v, 32) : float(v); }
    case GL_UNSIGNED_INT: { const double v = load(GLuint{}); return normalized ? unsigned_to_float(v, 32) : float(v); }
    case GL_FLOAT: return load(GLfloat{});
    case GL_DOUBLE: return float(load(GLdouble{}));
    default: return 0.0f;
  }
}

glm::vec4 read_element(const ClientArray& a, GLint i, bool normalized, glm::vec4 v) {
  for (int k = 0; k < a.size && k < 4; ++k) v[k] = read_component(a, i, k, normalized);
  return v;
}

bool usable(const ClientArray& a) { return a.enabled && a.pointer != nullptr; }

// The attributes of one array element, read now (for display lists).
struct Element {
  bool has_normal = false, has_color = false, has_texcoord = false, has_vertex = false;
  bool has_index = false, has_edge_flag = false;
  glm::vec3 normal{0.0f};
  glm::vec4 color{0.0f}, texcoord{0.0f}, vertex{0.0f};
  float index = 0.0f;
  bool edge_flag = true;
};

// Colour indices convert as they are; an edge flag is a GLboolean, true when not zero.
float read_index_value(const ClientArray& a, GLint i) { return read_component(a, i, 0, false); }
bool read_edge_flag(const ClientArray& a, GLint i) { return read_component(a, i, 0, false) != 0.0f; }

Element read(const Context& c, GLint i) {
  Element e;
  if ((e.has_normal = usable(c.normal_array)))
    e.normal = glm::vec3(read_element(c.normal_array, i, true, glm::vec4(0.0f)));
  if ((e.has_color = usable(c.color_array)))
    e.color = read_element(c.color_array, i, true, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if ((e.has_texcoord = usable(c.texcoord_array)))
    e.texcoord = read_element(c.texcoord_array, i, false, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if ((e.has_index = usable(c.index_array))) e.index = read_index_value(c.index_array, i);
  if ((e.has_edge_flag = usable(c.edge_flag_array))) e.edge_flag = read_edge_flag(c.edge_flag_array, i);
  if ((e.has_vertex = usable(c.vertex_array)))
    e.vertex = read_element(c.vertex_array, i, false, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  return e;
}

// The vertex comes last: it takes the attributes just set (GL 2.1 section 2.8).
void emit(Context& c, const Element& e) {
  if (e.has_normal) immediate_normal(c, e.normal);
  if (e.has_color) immediate_color(c, e.color);
  if (e.has_texcoord) immediate_texcoord(c, e.texcoord);
  if (e.has_index) immediate_index(c, e.index);
  if (e.has_edge_flag) immediate_edge_flag(c, e.edge_flag);
  if (e.has_vertex) immediate_vertex(c, e.vertex);
}

void emit_index(Context& c, GLint i) {
  if (usable(c.normal_array)) immediate_normal(c, glm::vec3(read_element(c.normal_array, i, true, glm::vec4(0.0f))));
  if (usable(c.color_array)) immediate_color(c, read_element(c.color_array, i, true, glm::vec4(0, 0, 0, 1)));
  if (usable(c.texcoord_array)) immediate_texcoord(c, read_element(c.texcoord_array, i, false, glm::vec4(0, 0, 0, 1)));
  if (usable(c.index_array)) immediate_index(c, read_index_value(c.index_array, i));
  if (usable(c.edge_flag_array)) immediate_edge_flag(c, read_edge_flag(c.edge_flag_array, i));
  if (usable(c.vertex_array)) immediate_vertex(c, read_element(c.vertex_array, i, false, glm::vec4(0, 0, 0, 1)));
}

GLuint read_index(GLenum type, const void* indices, GLsizei k) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return static_cast<const GLubyte*>(indices)[k];
    case GL_UNSIGNED_SHORT: { GLushort v; std::memcpy(&v, static_cast<const GLushort*>(indices) + k, 2); return v; }
    default: { GLuint v; std::memcpy(&v, static_cast<const GLuint*>(indices) + k, 4); return v; }
  }
}

// The checks of glDrawArrays / glDrawElements; false after setting the error.
bool check_draw(Context& c, GLenum mode, GLsizei count, const char* where) {
  if (!outside_begin_end(c, where)) return false;
  if (!is_primitive_mode(mode)) {
    set_error(c, GL_INVALID_ENUM, where);
    return false;
  }
  if (count < 0) {
    set_error(c, GL_INVALID_VALUE, where);
    return false;
  }
  return true;
}

// Client arrays straight into one DrawCall, the path of glDrawArrays and glDrawElements outside
// display lists: float arrays of the renderer's layouts are read in place, other types are
// converted once per vertex of the range the elements use (not once per element, as the
// immediate path would). The current attributes stand in for disabled normal and colour
// arrays and are left unchanged, as the immediate path leaves them (see CurrentAttributes).
// Returns false when the immediate path must draw instead: polygon modes other than GL_FILL,
// or elements so sparse that their vertex range is much larger than their count.
static_assert(alignof(glm::vec3) == alignof(float) && alignof(glm::vec4) == alignof(float));
static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec4) == 4 * sizeof(float));

// Float arrays of `lo` to `hi` components, aligned, with a stride of whole floats: read in place.
bool floats_in_place(const ClientArray& a, int lo, int hi) {
  return a.type == GL_FLOAT && a.size >= lo && a.size <= hi && a.stride % GLsizei(sizeof(float)) == 0 &&
         reinterpret_cast<std::uintptr_t>(a.pointer) % alignof(float) == 0;
}

// Elements [first, first + n) of an array as an attribute of `lo` to `hi` components: in place
// when floats_in_place(), else converted into `scratch` (missing components from `defaults`)
// and given `hi` components.
shade::AttributeView stream(const ClientArray& a, int lo, int hi, bool normalized, glm::vec4 defaults,
                            std::uint64_t first, std::uint64_t n, std::vector<glm::vec4>& scratch) {
  if (floats_in_place(a, lo, hi)) {
    const std::size_t stride = a.stride != 0 ? std::size_t(a.stride) : std::size_t(a.size) * sizeof(float);
    const auto* base = static_cast<const unsigned char*>(a.pointer) + first * stride;
    return {reinterpret_cast<const float*>(base), std::size_t(n), a.size, stride};
  }
  scratch.resize(std::size_t(n));
  for (std::uint64_t i = 0; i < n; ++i) scratch[std::size_t(i)] = read_element(a, GLint(first + i), normalized, defaults);
  return {scratch.empty() ? nullptr : &scratch[0].x, std::size_t(n), hi, sizeof(glm::vec4)};
}

bool draw_direct(Context& c, GLenum mode, GLsizei count, GLint first, GLenum index_type, const void* indices) {
  if (c.polygon_mode_front != GL_FILL || c.polygon_mode_back != GL_FILL) return false;
  // Selection and feedback (api_select.cpp) work on the immediate path's vertices.
  if (c.render_mode != GL_RENDER) return false;
  if (count == 0 || c.viewport_width == 0 || c.viewport_height == 0) return true;
  // The vertex range [lo, hi] the elements use.
  std::uint64_t lo = std::uint64_t(first), hi = std::uint64_t(first) + std::uint64_t(count) - 1;
  if (indices != nullptr) {
    lo = ~std::uint64_t(0);
    hi = 0;
    if (index_type == GL_UNSIGNED_INT && reinterpret_cast<std::uintptr_t>(indices) % alignof(GLuint) == 0) {
      const auto [l, h] = c.renderer.index_range({static_cast<const std::uint32_t*>(indices), std::size_t(count)});
      lo = l;
      hi = h;
    } else {
      for (GLsizei k = 0; k < count; ++k) {
        const std::uint64_t i = read_index(index_type, indices, k);
        lo = std::min(lo, i);
        hi = std::max(hi, i);
      }
    }
  }
  const std::uint64_t n = hi - lo + 1;
  if (n > 4 * std::uint64_t(count) + 4096) return false;
  if (!ensure_framebuffer(c)) return true;

  // Primitive assembly over the element sequence, then element -> vertex of the range. A
  // GL_UNSIGNED_INT triangle list starting at vertex 0 is its own index list.
  shade::DrawCall call = draw_state(c);
  c.scratch_indices.clear();
  if (mode == GL_TRIANGLES && index_type == GL_UNSIGNED_INT && indices != nullptr && lo == 0 &&
      reinterpret_cast<std::uintptr_t>(indices) % alignof(std::uint32_t) == 0) {
    // Whole triangles of the element list, which is their index list as it stands.
    const std::size_t whole = std::size_t(count) / 3 * 3;
    if (whole == 0) return true;
    call.primitive = shade::Primitive::Triangles;
    call.indices = {static_cast<const std::uint32_t*>(indices), whole};
  } else {
    call.primitive = assemble(mode, std::uint32_t(count), c.scratch_indices);
    if (c.scratch_indices.empty()) return true;
    for (std::uint32_t& k : c.scratch_indices)
      k = std::uint32_t((indices ? read_index(index_type, indices, GLsizei(k)) : std::uint64_t(first) + k) - lo);
    call.indices = c.scratch_indices;
    line_continuation(mode, c.scratch_indices.size() / 2, c.scratch_line_continues);
    if (call.primitive == shade::Primitive::Lines) call.line_continues = c.scratch_line_continues;
    call = real_primitive_state(call, call.primitive);
  }

  call.positions = stream(c.vertex_array, 2, 4, false, glm::vec4(0, 0, 0, 1), lo, n, c.scratch_positions);
  call.normal = c.current_normal;
  call.normals = usable(c.normal_array)
                     ? stream(c.normal_array, 3, 3, true, glm::vec4(0.0f), lo, n, c.scratch_normals)
                     : shade::AttributeView{};
  call.color = c.current_color;
  call.colors = usable(c.color_array)
                    ? stream(c.color_array, 3, 4, true, glm::vec4(0, 0, 0, 1), lo, n, c.scratch_colors)
                    : shade::AttributeView{};
  call.materials = {};
  call.material_index = {};
  // Texture coordinates only for a textured draw (draw_state decided); the current ones stand in
  // for a disabled array.
  call.texcoord = c.current_texcoord;
  call.texcoords = !call.texturing.texture.empty() && usable(c.texcoord_array)
                       ? stream(c.texcoord_array, 1, 4, false, glm::vec4(0, 0, 0, 1), lo, n, c.scratch_texcoords)
                       : shade::AttributeView{};
  submit_draw(c, call);
  return true;
}

// glDrawArrays and glDrawElements leave the current colour, normal and texture coordinates
// as they were (GL 2.1 section 2.8 leaves them undefined; Mesa keeps them), and with them the
// material that colour material tracked.
struct CurrentAttributes {
  explicit CurrentAttributes(const Context& c)
      : color(c.current_color), normal(c.current_normal), texcoord(c.current_texcoord),
        front(c.front_material), back(c.back_material), index(c.current_index), edge_flag(c.current_edge_flag) {}
  void restore(Context& c) const {
    c.current_color = color;
    c.current_normal = normal;
    c.current_texcoord = texcoord;
    c.current_index = index;
    c.current_edge_flag = edge_flag;
    c.front_material = front;
    c.back_material = back;
  }
  glm::vec4 color;
  glm::vec3 normal;
  glm::vec4 texcoord;
  shade::Material front, back;
  float index;
  bool edge_flag;
};

void draw_elements_now(Context& c, GLenum mode, const std::vector<Element>& elements) {
  const CurrentAttributes saved(c);
  immediate_begin(c, mode);
  for (const Element& e : elements) emit(c, e);
  immediate_end(c);
  saved.restore(c);
}

// While compiling: records `elements` drawn with `mode`, or the error the call makes.
void record_draw(Context& c, GLenum mode, std::vector<Element> elements) {
  c.compiling_list->emplace_back([mode, elements = std::move(elements)](Context& x) {
    if (!check_draw(x, mode, 0, "glDrawArrays")) return;
    draw_elements_now(x, mode, elements);
  });
}

void set_array(ClientArray& a, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
}

ClientArray* client_array(Context& c, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY: return &c.vertex_array;
    case GL_NORMAL_ARRAY: return &c.normal_array;
    case GL_COLOR_ARRAY: return &c.color_array;
    case GL_TEXTURE_COORD_ARRAY: return &c.texcoord_array;
    case GL_INDEX_ARRAY: return &c.index_array;
    case GL_EDGE_FLAG_ARRAY: return &c.edge_flag_array;
    default: return nullptr;
  }
}

void client_state(GLenum array, bool on, const char* where) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, where)) return;
  ClientArray* a = client_array(*c, array);
  if (a == nullptr) {
    set_error(*c, GL_INVALID_ENUM, where);
    return;
  }
  a->enabled = on;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, "glVertexPointer")) return;
  if (size < 2 || size > 4 || stride < 0) return set_error(*c, GL_INVALID_VALUE, "glVertexPointer");
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
    return set_error(*c, GL_INVALID_ENUM, "glVertexPointer");
  set_array(c->vertex_array, size, type, stride, pointer);
}

GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* pointer) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, "glNormalPointer")) return;
  if (stride < 0) return set_error(*c, GL_INVALID_VALUE, "glNormalPointer");
  if (type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
    return set_error(*c, GL_INVALID_ENUM, "glNormalPointer");
  set_array(c->normal_array, 3, type, stride, pointer);
}

GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, "glColorPointer")) return;
  if (size < 3 || size > 4 || stride < 0) return set_error(*c, GL_INVALID_VALUE, "glColorPointer");
  if (type_size(type) == 0) return set_error(*c, GL_INVALID_ENUM, "glColorPointer");
  set_array(c->color_array, size, type, stride, pointer);
}

GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, "glTexCoordPointer")) return;
  if (size < 1 || size > 4 || stride < 0) return set_error(*c, GL_INVALID_VALUE, "glTexCoordPointer");
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
    return set_error(*c, GL_INVALID_ENUM, "glTexCoordPointer");
  set_array(c->texcoord_array, size, type, stride, pointer);
}

GLAPI void GLAPIENTRY glEnableClientState(GLenum array) { client_state(array, true, "glEnableClientState"); }
GLAPI void GLAPIENTRY glDisableClientState(GLenum array) { client_state(array, false, "glDisableClientState"); }

GLAPI void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *params = const_cast<GLvoid*>(c->vertex_array.pointer); return;
    case GL_NORMAL_ARRAY_POINTER: *params = const_cast<GLvoid*>(c->normal_array.pointer); return;
    case GL_COLOR_ARRAY_POINTER: *params = const_cast<GLvoid*>(c->color_array.pointer); return;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *params = const_cast<GLvoid*>(c->texcoord_array.pointer); return;
    case GL_INDEX_ARRAY_POINTER: *params = const_cast<GLvoid*>(c->index_array.pointer); return;
    case GL_EDGE_FLAG_ARRAY_POINTER: *params = const_cast<GLvoid*>(c->edge_flag_array.pointer); return;
    case GL_FEEDBACK_BUFFER_POINTER: *params = c->feedback.buffer; return;
    case GL_SELECTION_BUFFER_POINTER: *params = c->select.buffer; return;
    default: set_error(*c, GL_INVALID_ENUM, "glGetPointerv");
  }
}

GLAPI void GLAPIENTRY glArrayElement(GLint i) {
  Context* c = current();
  if (c == nullptr) return;
  if (i < 0) return set_error(*c, GL_INVALID_VALUE, "glArrayElement");
  if (c->compiling) {
    const Element e = read(*c, i);
    c->compiling_list->emplace_back([e](Context& x) { emit(x, e); });
    if (!c->compile_and_execute) return;
  }
  emit_index(*c, i);
}

GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* c = current();
  if (c == nullptr) return;
  if (first < 0) return set_error(*c, GL_INVALID_VALUE, "glDrawArrays");
  if (c->compiling) {
    std::vector<Element> elements;
    if (count > 0 && is_primitive_mode(mode) && usable(c->vertex_array)) {
      elements.reserve(std::size_t(count));
      for (GLsizei k = 0; k < count; ++k) elements.push_back(read(*c, first + k));
    }
    if (count < 0) {
      c->compiling_list->emplace_back([](Context& x) { set_error(x, GL_INVALID_VALUE, "glDrawArrays"); });
    } else {
      record_draw(*c, mode, std::move(elements));
    }
    if (!c->compile_and_execute) return;
  }
  if (!check_draw(*c, mode, count, "glDrawArrays") || !usable(c->vertex_array)) return;
  if (draw_direct(*c, mode, count, first, GL_UNSIGNED_INT, nullptr)) return;
  const CurrentAttributes saved(*c);
  immediate_begin(*c, mode);
  for (GLsizei k = 0; k < count; ++k) emit_index(*c, first + k);
  immediate_end(*c);
  saved.restore(*c);
}

GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  Context* c = current();
  if (c == nullptr) return;
  const bool type_ok = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
  if (c->compiling) {
    if (!type_ok) {
      c->compiling_list->emplace_back([](Context& x) { set_error(x, GL_INVALID_ENUM, "glDrawElements"); });
    } else if (count < 0) {
      c->compiling_list->emplace_back([](Context& x) { set_error(x, GL_INVALID_VALUE, "glDrawElements"); });
    } else {
      std::vector<Element> elements;
      if (count > 0 && indices != nullptr && is_primitive_mode(mode) && usable(c->vertex_array)) {
        elements.reserve(std::size_t(count));
        for (GLsizei k = 0; k < count; ++k) elements.push_back(read(*c, GLint(read_index(type, indices, k))));
      }
      record_draw(*c, mode, std::move(elements));
    }
    if (!c->compile_and_execute) return;
  }
  if (!check_draw(*c, mode, count, "glDrawElements")) return;
  if (!type_ok) return set_error(*c, GL_INVALID_ENUM, "glDrawElements");
  if (indices == nullptr || !usable(c->vertex_array)) return;
  if (draw_direct(*c, mode, count, 0, type, indices)) return;
  const CurrentAttributes saved(*c);
  immediate_begin(*c, mode);
  for (GLsizei k = 0; k < count; ++k) emit_index(*c, GLint(read_index(type, indices, k)));
  immediate_end(*c);
  saved.restore(*c);
}

GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, "glInterleavedArrays")) return;
  if (stride < 0) return set_error(*c, GL_INVALID_VALUE, "glInterleavedArrays");
  // GL 2.1 table 2.5: which arrays a format has, their sizes, and the offsets in floats.
  struct Layout {
    int texcoord, color, vertex;  // sizes, 0: absent
    bool color_ubyte, normal;
    int color_offset, normal_offset, vertex_offset, floats;  // floats: the packed element size
  };
  Layout l{};
  constexpr int f = int(sizeof(GLfloat));
  switch (format) {
    case GL_V2F: l = {0, 0, 2, false, false, 0, 0, 0, 2}; break;
    case GL_V3F: l = {0, 0, 3, false, false, 0, 0, 0, 3}; break;
    case GL_C4UB_V2F: l = {0, 4, 2, true, false, 0, 0, 1, 3}; break;
    case GL_C4UB_V3F: l = {0, 4, 3, true, false, 0, 0, 1, 4}; break;
    case GL_C3F_V3F: l = {0, 3, 3, false, false, 0, 0, 3, 6}; break;
    case GL_N3F_V3F: l = {0, 0, 3, false, true, 0, 0, 3, 6}; break;
    case GL_C4F_N3F_V3F: l = {0, 4, 3, false, true, 0, 4, 7, 10}; break;
    case GL_T2F_V3F: l = {2, 0, 3, false, false, 0, 0, 2, 5}; break;
    case GL_T4F_V4F: l = {4, 0, 4, false, false, 0, 0, 4, 8}; break;
    case GL_T2F_C4UB_V3F: l = {2, 4, 3, true, false, 2, 0, 3, 6}; break;
    case GL_T2F_C3F_V3F: l = {2, 3, 3, false, false, 2, 0, 5, 8}; break;
    case GL_T2F_N3F_V3F: l = {2, 0, 3, false, true, 0, 2, 5, 8}; break;
    case GL_T2F_C4F_N3F_V3F: l = {2, 4, 3, false, true, 2, 6, 9, 12}; break;
    case GL_T4F_C4F_N3F_V4F: l = {4, 4, 4, false, true, 4, 8, 11, 15}; break;
    default: return set_error(*c, GL_INVALID_ENUM, "glInterleavedArrays");
  }
  const GLsizei s = stride != 0 ? stride : GLsizei(l.floats * f);
  const unsigned char* base = static_cast<const unsigned char*>(pointer);
  // The formats have no edge flags or colour indices: those arrays are disabled (GL 2.1 2.8).
  c->edge_flag_array.enabled = false;
  c->index_array.enabled = false;
  c->texcoord_array.enabled = l.texcoord != 0;
  if (l.texcoord) set_array(c->texcoord_array, l.texcoord, GL_FLOAT, s, base);
  c->color_array.enabled = l.color != 0;
  if (l.color) set_array(c->color_array, l.color, l.color_ubyte ? GL_UNSIGNED_BYTE : GL_FLOAT, s, base + l.color_offset * f);
  c->normal_array.enabled = l.normal;
  if (l.normal) set_array(c->normal_array, 3, GL_FLOAT, s, base + l.normal_offset * f);
  c->vertex_array.enabled = true;
  set_array(c->vertex_array, l.vertex, GL_FLOAT, s, base + l.vertex_offset * f);
}

}  // extern "C"
