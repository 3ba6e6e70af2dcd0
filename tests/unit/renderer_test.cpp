// The Renderer's API contract: errors as values that name what is wrong, draws landing in
// order across framebuffers, queued work surviving a moved framebuffer and dropped (not
// written) for a destroyed one, and the statistics.
#include <shade/shade.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using namespace shade;

// A unit quad in the z = 0 plane, drawn unlit in white over an identity projection: it covers
// the middle half of the framebuffer ([-0.5, 0.5] in NDC).
struct Quad {
  std::vector<glm::vec3> positions{{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
  std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
  DrawCall call() const {
    DrawCall c;
    c.positions = positions;
    c.indices = indices;
    c.lighting = false;
    return c;
  }
};

// A draw large enough to be binned in parallel checks its indices there: one out of range near
// the end still fails the whole draw with the same message, draws nothing and counts nothing.
TEST(Renderer, RejectsALargeDrawWithAnIndexOutOfRangeWhole) {
  for (int threads : {1, 2, 3}) {
    auto fb = Framebuffer::create(16, 16);
    auto r = Renderer::create({threads});
    ASSERT_TRUE(r);
    Quad q;
    std::vector<std::uint32_t> many;
    for (int t = 0; t < 6000; ++t) many.insert(many.end(), {0, 1, 2});
    many[17000] = 77;
    DrawCall c = q.call();
    c.indices = many;
    r->clear(*fb, glm::vec4(0, 0, 0, 1), 1.0f);
    const Status s = r->draw(*fb, c);
    EXPECT_FALSE(s) << threads;
    EXPECT_NE(s.message().find("index 77 at position 17000"), std::string::npos) << s.message();
    r->finish();
    EXPECT_EQ(r->stats().triangles_in, 0u) << threads;
    EXPECT_EQ(fb->pixel(8, 8), (std::array<std::uint8_t, 4>{0, 0, 0, 255})) << threads << ": the bad draw drew";
    // The renderer goes on: the same draw with the index mended lands.
    many[17000] = 2;
    c.indices = many;
    EXPECT_TRUE(r->draw(*fb, c));
    r->finish();
    EXPECT_EQ(fb->pixel(8, 8), (std::array<std::uint8_t, 4>{255, 255, 255, 255})) << threads;
  }
}

TEST(Renderer, RejectsBadDrawsWithAMessageNamingTheProblem) {
  auto fb = Framebuffer::create(8, 8);
  auto r = Renderer::create({1});
  ASSERT_TRUE(r);
  Quad q;
  std::vector<glm::vec3> two_normals(2);
  DrawCall c = q.call();
  c.normals = two_normals;
  Status s = r->draw(*fb, c);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("normals"), std::string::npos) << s.message();

  std::vector<std::uint32_t> bad{0, 1, 9};
  c = q.call();
  c.indices = bad;
  s = r->draw(*fb, c);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("index 9"), std::string::npos) << s.message();

  std::vector<std::uint32_t> partial{0, 1};
  c = q.call();
  c.indices = partial;
  EXPECT_FALSE(r->draw(*fb, c));

  c = q.call();
  c.eye_from_object[1][2] = std::numeric_limits<float>::quiet_NaN();
  s = r->draw(*fb, c);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("eye_from_object"), std::string::npos) << s.message();

  c = q.call();
  c.clip_from_eye[3][3] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(r->draw(*fb, c));

  c = q.call();
  c.viewport = {0, 0, -4, 4};
  EXPECT_FALSE(r->draw(*fb, c));

  Light l;
  l.spot_cutoff = 95.0f;
  std::vector<Light> lights{l};
  c = q.call();
  c.lights = lights;
  s = r->draw(*fb, c);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("light 0"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("cutoff"), std::string::npos) << s.message();

  c = q.call();
  c.front_material.shininess = 200.0f;
  s = r->draw(*fb, c);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("shininess"), std::string::npos) << s.message();

  Framebuffer empty;
  EXPECT_FALSE(r->draw(empty, q.call()));
  // Nothing of the rejected draws reached the pixels.
  r->finish();
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(fb->pixel(x, y)[0], 0);
}

TEST(Renderer, RejectsBadOptions) {
  EXPECT_FALSE(Renderer::create({-1}));
  EXPECT_FALSE(Renderer::create({1000}));
  auto r = Renderer::create({3, Backend::Tiled});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->threads(), 3);
  EXPECT_EQ(r->backend(), Backend::Tiled);
  auto ref = Renderer::create({4, Backend::Reference});
  EXPECT_EQ(ref->threads(), 1);  // the reference back end runs on the calling thread
}

TEST(Renderer, DrawsLandInOrderAcrossFramebuffers) {
  for (Backend b : {Backend::Reference, Backend::Tiled}) {
    auto fa = Framebuffer::create(8, 8);
    auto fb = Framebuffer::create(8, 8);
    auto r = Renderer::create({2, b});
    Quad q;
    DrawCall c = q.call();
    c.depth_test = false;
    c.color = {1, 0, 0, 1};
    ASSERT_TRUE(r->draw(*fa, c));
    c.color = {0, 1, 0, 1};
    ASSERT_TRUE(r->draw(*fb, c));  // switching target writes fa's queued work first
    c.color = {0, 0, 1, 1};
    ASSERT_TRUE(r->draw(*fa, c));
    r->finish();
    EXPECT_EQ(fa->pixel(4, 4), (std::array<std::uint8_t, 4>{0, 0, 255, 255}));
    EXPECT_EQ(fb->pixel(4, 4), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
    EXPECT_EQ(fa->pixel(0, 0), (std::array<std::uint8_t, 4>{0, 0, 0, 0}));
  }
}

TEST(Renderer, QueuedWorkFollowsAMovedFramebufferAndIsDroppedForADestroyedOne) {
  auto r = Renderer::create({2});
  Quad q;
  {
    auto fb = Framebuffer::create(8, 8);
    ASSERT_TRUE(r->draw(*fb, q.call()));
    Framebuffer moved = std::move(*fb);
    r->finish();
    EXPECT_EQ(moved.pixel(4, 4)[0], 255);
  }
  {
    auto doomed = Framebuffer::create(16, 16);
    ASSERT_TRUE(r->draw(*doomed, q.call()));
  }  // destroyed with work queued: must not be written (AddressSanitizer would see it)
  auto next = Framebuffer::create(8, 8);
  ASSERT_TRUE(r->draw(*next, q.call()));
  r->finish();
  EXPECT_EQ(next->pixel(4, 4)[0], 255);
}

TEST(Renderer, StatisticsCountWhatHappened) {
  auto fb = Framebuffer::create(16, 16);
  auto r = Renderer::create({1});
  Quad q;
  DrawCall c = q.call();
  ASSERT_TRUE(r->draw(*fb, c));
  // The same quad seen from behind, with culling: both triangles culled.
  c.cull = true;
  c.eye_from_object = glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 0, 1));
  ASSERT_TRUE(r->draw(*fb, c));
  // A triangle with a NaN vertex is dropped; one crossing the near plane is clipped.
  std::vector<glm::vec4> odd{{0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, std::nanf(""), 0, 1},
                             {-0.5f, -0.5f, -3, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
  DrawCall d;
  d.positions = odd;
  d.lighting = false;
  ASSERT_TRUE(r->draw(*fb, d));
  r->finish();
  const RenderStats& s = r->stats();
  EXPECT_EQ(s.triangles_in, 6u);
  EXPECT_EQ(s.triangles_culled, 2u);
  EXPECT_EQ(s.triangles_dropped, 1u);
  EXPECT_EQ(s.triangles_clipped, 1u);
  // The front quad gives two; cutting one corner off the clipped triangle leaves a
  // quadrilateral, two more.
  EXPECT_EQ(s.triangles_drawn, 4u);
  r->reset_stats();
  EXPECT_EQ(r->stats().triangles_in, 0u);
}

}  // namespace

namespace {

// Clears are queued like draws and done tile by tile at the flush (tiled back end) or at once
// (reference): either way, every clear and draw lands in the order it was given, on every tile
// of a framebuffer several tiles wide, inside its area and under its colour mask.
TEST(Renderer, ClearsLandInOrderWithDrawsOnEveryTile) {
  for (Backend backend : {Backend::Tiled, Backend::Reference}) {
    for (int threads : {1, 2}) {
      auto fb = Framebuffer::create(200, 130);  // 4 x 3 tiles, the last ones partial
      auto r = Renderer::create({threads, backend});
      ASSERT_TRUE(fb && r);
      Quad q;
      // Red everywhere, then the quad (white) over the middle half, then a green clear of the
      // left 50 columns with only the green channel written, then depth cleared to 0 in the top
      // 30 rows, then a second, blue quad at the first one's depth.
      r->clear(*fb, glm::vec4(1, 0, 0, 1), 1.0f);
      ASSERT_TRUE(r->draw(*fb, q.call()));
      r->clear(*fb, glm::vec4(0, 1, 0, 0), std::nullopt, Rect{0, 0, 50, 130}, {false, true, false, false});
      r->clear(*fb, std::nullopt, 0.0f, Rect{0, 100, 200, 30});
      DrawCall second = q.call();
      second.color = glm::vec4(0, 0, 1, 1);
      second.depth_func = CompareFunc::LessEqual;  // same depth as the first quad: passes
      ASSERT_TRUE(r->draw(*fb, second));
      r->finish();
      auto rgba = [&](int x, int y) {
        const auto p = fb->pixel(x, y);
        return std::array<int, 4>{p[0], p[1], p[2], p[3]};
      };
      const std::string where = std::string(backend == Backend::Tiled ? "tiled" : "reference") + " threads " +
                                std::to_string(threads);
      EXPECT_EQ(rgba(199, 0), (std::array<int, 4>{255, 0, 0, 255})) << where << ": the first clear, far corner";
      EXPECT_EQ(rgba(10, 10), (std::array<int, 4>{255, 255, 0, 255})) << where << ": red, green channel cleared";
      EXPECT_EQ(rgba(100, 65), (std::array<int, 4>{0, 0, 255, 255})) << where << ": the second quad";
      // The quads cover pixel centres x in [50, 150), y in [32.5, 97.5): rows 32 (its centre on
      // the owned bottom edge) to 96; rows 31 and 100 lie outside, and so do the left 50
      // columns, where the green clear shows untouched.
      EXPECT_EQ(rgba(100, 96), (std::array<int, 4>{0, 0, 255, 255})) << where;
      EXPECT_EQ(rgba(100, 31), (std::array<int, 4>{255, 0, 0, 255})) << where << ": below the quad";
      EXPECT_EQ(rgba(100, 110), (std::array<int, 4>{255, 0, 0, 255})) << where << ": outside the quad";
      EXPECT_EQ(fb->depth_row(110)[100], 0.0f) << where << ": the depth clear of the top rows";
      EXPECT_EQ(fb->depth_row(65)[100], 0.5f) << where << ": the quads' depth";
      EXPECT_EQ(fb->depth_row(5)[5], 1.0f) << where;
    }
  }
}

// A clear alone, with nothing drawn after it, is written by finish().
TEST(Renderer, AClearAloneIsWrittenByFinish) {
  auto fb = Framebuffer::create(70, 70);
  auto r = Renderer::create({2});
  ASSERT_TRUE(fb && r);
  r->clear(*fb, glm::vec4(0, 0, 1, 1), 0.25f);
  r->finish();
  for (int y : {0, 69})
    for (int x : {0, 69}) {
      EXPECT_EQ(fb->pixel(x, y)[2], 255);
      EXPECT_EQ(fb->depth_row(y)[x], 0.25f);
    }
}

// index_range: the smallest and largest index, whatever the thread count and wherever they lie
// (the first or the last element, a task boundary, the short last task); none gives {~0u, 0}.
TEST(Renderer, IndexRangeFindsTheSmallestAndLargestIndexOnAnyThreadCount) {
  std::vector<std::uint32_t> random(300007);
  std::uint32_t state = 12345;
  for (std::uint32_t& i : random) {
    state = state * 1664525u + 1013904223u;
    i = 1000 + (state >> 8) % 5000000;
  }
  struct Case {
    std::size_t size, low_at, high_at;
  };
  const std::size_t task = std::size_t(1) << 16;
  const Case cases[] = {{1, 0, 0},          {task - 1, 3, task - 2},   {task, task - 1, 0},
                        {task + 1, task, 7}, {2 * task, task, task - 1}, {2 * task + 5, 2 * task + 4, 2 * task},
                        {random.size(), 0, random.size() - 1},           {random.size(), 123456, 250000}};
  for (int threads : {1, 2, 3, 7}) {
    auto r = Renderer::create({threads});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->index_range({}), (std::pair<std::uint32_t, std::uint32_t>{0xffffffffu, 0u}));
    for (const Case& c : cases) {
      std::vector<std::uint32_t> v(random.begin(), random.begin() + std::ptrdiff_t(c.size));
      v[c.low_at] = 17;
      v[c.high_at] = c.low_at == c.high_at ? 17 : 0xfffffff0u;
      const auto want = std::minmax_element(v.begin(), v.end());
      EXPECT_EQ(r->index_range(v), std::make_pair(*want.first, *want.second))
          << threads << " threads, " << c.size << " indices";
    }
  }
}

}  // namespace
