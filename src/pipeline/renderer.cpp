// The Renderer: a facade over the stages (docs/pipeline.md). Each draw runs, in order, its
// state (draw_state.hpp), its vertices (vertices.hpp), and the assembly, clipping, setup and
// binning of its primitives (assembly.hpp) into the frame (frame.hpp); finish() flushes the
// frame: the tiles drawn on the worker pool (tile.hpp), or on the reference back end every
// primitive in submission order on the calling thread, through raster/ and fragment/.
#include "core/index_range.hpp"
#include "core/thread_pool.hpp"
#include "kernels/kernels.hpp"
#include "pipeline/assembly.hpp"
#include "pipeline/draw_state.hpp"
#include "pipeline/frame.hpp"
#include "pipeline/vertices.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace shade {

using namespace detail;

namespace {

// Flush when the frame's setups and vertices pass this size, to bound memory.
constexpr std::size_t kArenaFlushBytes = std::size_t(512) << 20;
// Draws with fewer triangles are binned on the calling thread.
constexpr std::size_t kParallelSetupTriangles = 4096;
// Indices per task of index_range(): lists shorter than two tasks' worth are scanned on the
// calling thread, where starting a parallel loop would cost more than it saves.
constexpr std::size_t kIndexRangeTask = std::size_t(1) << 16;
// Unclipped triangles touching at most this many tiles are set up in each tile they touch
// (cheap, small, no setup in memory); larger ones once, at draw time.
constexpr int kDeferredSetupTiles = 4;

Backend resolve_backend(Backend requested) {
  if (requested != Backend::Auto) return requested;
  if (const char* env = std::getenv("SHADE_BACKEND")) {
    if (std::strcmp(env, "reference") == 0) return Backend::Reference;
  }
  return Backend::Tiled;
}

// threads 0: SHADE_THREADS when set to a number in [1, 256], else one per hardware thread.
int resolve_threads(int requested) {
  if (requested > 0) return requested;
  if (const char* env = std::getenv("SHADE_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1 && n <= 256) return n;
  }
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

// The kernel table name of an ISA other than Auto.
const char* isa_name(Isa isa) { return isa == Isa::Avx512 ? "avx512" : isa == Isa::Avx2 ? "avx2" : "baseline"; }

}  // namespace

struct Renderer::Impl {
  Impl(const RendererOptions& o, const Kernels* k)
      : backend(resolve_backend(o.backend)),
        pool(backend == Backend::Reference ? 1 : resolve_threads(o.threads)),
        kernels(backend == Backend::Reference ? nullptr : k),
        frame(backend, pool, kernels) {}

  Backend backend;
  ThreadPool pool;
  const Kernels* kernels;  // nullptr on the reference back end, which runs no kernel
  Frame frame;
  RenderStats stats;

  Status draw(Framebuffer& fb, const DrawCall& c);
  Status draw_triangles(const DrawCall& c, const DrawState& st, const DrawVertices& v, bool parallel);
};

Status Renderer::Impl::draw(Framebuffer& fb, const DrawCall& c) {
  const std::size_t n = c.positions.size();
  const std::size_t count = c.indices.empty() ? n : c.indices.size();
  // A large indexed triangle draw on the tiled back end checks its indices while it is binned
  // in parallel (millions of indices: one pass over them less on the calling thread) and is
  // dropped whole when one is out of range, with the same error.
  const bool parallel = backend != Backend::Reference && c.primitive == Primitive::Triangles &&
                        frame.task_count() > 1 && count / 3 >= kParallelSetupTriangles;
  if (Status s = validate_draw(fb, c, !(parallel && !c.indices.empty())); !s) return s;
  frame.bind(fb);
  if (frame.arena_bytes() > kArenaFlushBytes) frame.flush();
  stats.triangles_in += count / vertices_per(c.primitive);
  if (count == 0) return Status::success();

  // 1. The draw's state; nothing to do when it can write no pixel.
  DrawState* st = make_draw_state(frame.arena(0), c, fb.width(), fb.height(), kernels, fb.has_stencil());
  if (!st) return Status::success();
  if (st->fragment.texture.texture) frame.keep(c.texturing.texture.impl());
  // 2. Its vertices.
  const DrawVertices v = run_vertex_stage(frame.arena(0), pool, c, *st, fb.width(), fb.height());
  st->set_records(v.records, v.record_stride);
  // 3. Its primitives: assembled, clipped, set up and binned.
  switch (c.primitive) {
    case Primitive::Points: assemble_points(c, *st, v, frame.arena(0), frame.output(st), stats); break;
    case Primitive::Lines: assemble_lines(c, *st, v, frame.arena(0), frame.output(st), stats); break;
    case Primitive::Triangles: return draw_triangles(c, *st, v, parallel);
  }
  return Status::success();
}

// Triangles, on the calling thread or, for a large draw, as contiguous ranges binned in parallel
// into the frame's task bins (in range order, so submission order is kept).
Status Renderer::Impl::draw_triangles(const DrawCall& c, const DrawState& st, const DrawVertices& v, bool parallel) {
  const std::size_t triangles = (c.indices.empty() ? v.count : c.indices.size()) / 3;
  const bool tiled = backend != Backend::Reference;
  const bool kernel_binning = tiled && !c.indices.empty() && v.count < (std::size_t(1) << 30);
  const PrimitiveOut out = frame.output(&st);
  if (!parallel) {
    assemble_triangles(c, st, v, {0, triangles, kernel_binning, false, kDeferredSetupTiles}, frame.arena(0), out, stats);
    return Status::success();
  }
  const int tasks = frame.task_count();
  std::vector<RenderStats> task_stats(static_cast<std::size_t>(tasks));
  std::vector<char> task_ok(static_cast<std::size_t>(tasks), 1);
  pool.parallel_for(tasks, [&](int task, int worker) {
    const std::size_t first = triangles * std::size_t(task) / std::size_t(tasks);
    const std::size_t last = triangles * std::size_t(task + 1) / std::size_t(tasks);
    // Counted on the task's own stack: neighbouring tasks' counters share a cache line.
    RenderStats counts;
    task_ok[std::size_t(task)] = assemble_triangles(c, st, v, {first, last, kernel_binning, true, kDeferredSetupTiles},
                                                    frame.arena(worker), frame.task_output(task, out.draw_slot), counts);
    task_stats[std::size_t(task)] = counts;
  });
  if (std::find(task_ok.begin(), task_ok.end(), 0) != task_ok.end()) {
    // Drop the whole draw, as validate_draw() would have before drawing any of it.
    frame.drop_tasks();
    stats.triangles_in -= triangles;
    return check_indices(c, v.count);
  }
  frame.tasks_binned();
  for (const RenderStats& t : task_stats) {
    stats.triangles_drawn += t.triangles_drawn;
    stats.triangles_culled += t.triangles_culled;
    stats.triangles_clipped += t.triangles_clipped;
    stats.triangles_dropped += t.triangles_dropped;
  }
  return Status::success();
}

Renderer::Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Expected<Renderer> Renderer::create(const RendererOptions& options) {
  if (options.threads < 0) return Status::error("renderer: threads " + std::to_string(options.threads) + " is negative");
  if (options.threads > 256) return Status::error("renderer: threads " + std::to_string(options.threads) + " is more than 256");
  const Kernels* k = options.isa == Isa::Auto ? &detail::kernels() : detail::kernels_for(isa_name(options.isa));
  if (!k)
    return Status::error(std::string("renderer: ISA ") + to_string(options.isa) +
                             " is not available (not built, or this CPU does not run it)",
                         ErrorCode::Unsupported);
  Renderer r;
  r.impl_ = std::make_unique<Impl>(options, k);
  return r;
}

Status Renderer::draw(Framebuffer& target, const DrawCall& call) { return impl_->draw(target, call); }

void Renderer::clear(Framebuffer& target, std::optional<glm::vec4> color, std::optional<float> depth,
                     const std::optional<Rect>& area, std::array<bool, 4> color_mask,
                     std::optional<std::uint8_t> stencil, std::uint8_t stencil_mask) {
  Impl& m = *impl_;
  m.frame.bind(target);
  ClearValues values = clear_values(color, depth, color_mask);
  if (stencil && target.has_stencil() && stencil_mask != 0) {
    values.stencil = true;
    values.stencil_value = *stencil;
    values.stencil_mask = stencil_mask;
  }
  if (!values.color && !values.depth && !values.stencil) return;
  const Rect r = clip_to_view(area, target.width(), target.height());
  if (r.width == 0 || r.height == 0) return;
  m.frame.clear(r, values);
}

void Renderer::finish() { impl_->frame.flush(); }
Backend Renderer::backend() const { return impl_->backend; }
Isa Renderer::isa() const {
  if (!impl_->kernels) return Isa::Auto;
  const std::string name = impl_->kernels->isa;
  return name == "avx512" ? Isa::Avx512 : name == "avx2" ? Isa::Avx2 : Isa::Baseline;
}
std::pair<std::uint32_t, std::uint32_t> Renderer::index_range(std::span<const std::uint32_t> indices) {
  std::uint32_t lo, hi;
  const std::size_t tasks = (indices.size() + kIndexRangeTask - 1) / kIndexRangeTask;
  if (impl_->pool.size() == 1 || tasks < 2) {
    uint_range(indices.data(), indices.size(), lo, hi);
    return {lo, hi};
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> part(tasks);
  impl_->pool.parallel_for(int(tasks), [&](int task, int) {
    const std::size_t first = std::size_t(task) * kIndexRangeTask;
    uint_range(indices.data() + first, std::min(kIndexRangeTask, indices.size() - first), part[std::size_t(task)].first,
               part[std::size_t(task)].second);
  });
  lo = ~std::uint32_t(0);
  hi = 0;
  for (const auto& [l, h] : part) {
    lo = std::min(lo, l);
    hi = std::max(hi, h);
  }
  return {lo, hi};
}

int Renderer::threads() const { return impl_->pool.size(); }
const RenderStats& Renderer::stats() const { return impl_->stats; }
void Renderer::reset_stats() { impl_->stats = {}; }

const char* to_string(Isa isa) {
  switch (isa) {
    case Isa::Auto: return "auto";
    case Isa::Baseline: return "baseline";
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
  }
  return "?";
}

bool isa_available(Isa isa) { return isa == Isa::Auto || detail::kernels_for(isa_name(isa)) != nullptr; }

}  // namespace shade
