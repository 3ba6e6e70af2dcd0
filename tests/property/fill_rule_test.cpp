// The fill rule at exact edges through the public Renderer (both back ends): edges through
// pixel centres (left and bottom edges own them, right and top do not), diagonal shared edges,
// vertices on centres, both windings, zero-area and sub-pixel triangles; and invariance of
// coverage, depth and colour under the order of a triangle's vertices. Expected coverage is
// worked out by hand in the comments, or by the independent oracle (support/raster_probe.hpp).
// Window coordinates in pixels, y up; pixel (x, y) has its centre at (x + 0.5, y + 0.5).
#include "support/raster_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace shade::test {
namespace {

constexpr int kW = 64, kH = 64;

class FillRule : public testing::TestWithParam<Backend> {
protected:
  void SetUp() override {
    auto r = Renderer::create({1, GetParam()});
    ASSERT_TRUE(r) << r.message();
    renderer_ = std::make_unique<Renderer>(std::move(*r));
    auto fb = Framebuffer::create(kW, kH);
    ASSERT_TRUE(fb) << fb.message();
    fb_ = std::make_unique<Framebuffer>(std::move(*fb));
    fb_->clear_color({0, 0, 0, 0});
  }
  // Coverage counts of window-space triangles (corners exact in 1/256), each drawn alone.
  CoverageMap draw(const std::vector<std::array<glm::dvec2, 3>>& triangles) {
    std::vector<glm::vec4> p;
    for (const auto& t : triangles)
      for (const glm::dvec2& v : t) p.push_back(window_point(v.x, v.y));
    const CoverageMap m = count_coverage(*renderer_, *fb_, window_call(p));
    EXPECT_EQ(m.stray_writes, 0);
    return m;
  }
  CoverageMap draw(const std::array<glm::dvec2, 3>& t) { return draw(std::vector<std::array<glm::dvec2, 3>>{t}); }
  static std::array<glm::dvec2, 3> reversed(const std::array<glm::dvec2, 3>& t) { return {t[0], t[2], t[1]}; }
  static CoverageMap rule(const std::function<bool(int, int)>& covered) {
    CoverageMap m(kW, kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) m.at(x, y) = covered(x, y);
    return m;
  }
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Framebuffer> fb_;
};

// 1/256 pixel grid.
double snap(double v) { return std::nearbyint(v * 256) / 256; }
std::array<Fixed2, 3> fixed(const std::array<glm::dvec2, 3>& t) {
  return {to_fixed(t[0].x, t[0].y), to_fixed(t[1].x, t[1].y), to_fixed(t[2].x, t[2].y)};
}

// A square with corners on the centres of pixels (a, c) and (b, d), b - a = d - c = n, split
// along its rising diagonal. Lower-right triangle, counter-clockwise (a,c) -> (b,c) -> (b,d):
// the bottom edge goes right (owned), the right edge goes up (not owned), the diagonal goes
// down (owned): pixels a <= x < b, y >= c, y - c <= x - a; n (n + 1) / 2 of them. Upper-left
// (a,c) -> (b,d) -> (a,d): the diagonal goes up (not owned), the top goes left (not owned),
// the left edge goes down (owned): x >= a, y < d, y - c > x - a; n (n - 1) / 2. Together: the
// n x n pixels a <= x < b, c <= y < d, each once.
TEST_P(FillRule, SquareOnPixelCentres) {
  const int a = 5, c = 9, n = 17, b = a + n, d = c + n;
  const glm::dvec2 A(a + 0.5, c + 0.5), B(b + 0.5, c + 0.5), C(b + 0.5, d + 0.5), D(a + 0.5, d + 0.5);
  const CoverageMap lower = rule([&](int x, int y) { return a <= x && x < b && y >= c && y - c <= x - a; });
  const CoverageMap upper = rule([&](int x, int y) { return x >= a && y < d && y - c > x - a; });
  ASSERT_EQ(lower.total(), n * (n + 1) / 2);
  ASSERT_EQ(upper.total(), n * (n - 1) / 2);
  for (const auto& t : {std::array<glm::dvec2, 3>{A, B, C}, std::array<glm::dvec2, 3>{B, C, A}}) {
    EXPECT_EQ(first_difference(draw(t), lower), "");
    EXPECT_EQ(first_difference(draw(reversed(t)), lower), "") << "clockwise";
  }
  EXPECT_EQ(first_difference(draw({A, C, D}), upper), "");
  EXPECT_EQ(first_difference(draw(reversed({A, C, D})), upper), "") << "clockwise";
  const CoverageMap both = draw({{A, B, C}, {A, C, D}});
  EXPECT_EQ(first_difference(both, rule([&](int x, int y) { return a <= x && x < b && c <= y && y < d; })), "");
  // The other diagonal: (a,c) -> (b,c) -> (a,d) and (b,c) -> (b,d) -> (a,d); together the same.
  EXPECT_EQ(first_difference(draw({{A, B, D}, {B, C, D}}), rule([&](int x, int y) {
              return a <= x && x < b && c <= y && y < d;
            })),
            "");
}

// Axis-aligned rectangles (two triangles) with edges on centres, corners or in between: pixel
// (x, y) is covered when x0 <= x + 0.5 < x1 and y0 <= y + 0.5 < y1 (left and bottom in, right
// and top out; see watertight_test.cpp).
TEST_P(FillRule, AxisAlignedEdgesLeftAndBottomInRightAndTopOut) {
  const double edges[][4] = {
      {10.5, 5.0, 13.5, 9.0},          // left and right on centre columns: columns 10..12
      {10.0, 5.5, 14.0, 8.5},          // bottom and top on centre rows: rows 5..7
      {10.5, 5.5, 11.5, 6.5},          // one pixel: (10, 5)
      {10.5, 5.5, 10.5 + 1 / 256.0, 30.5},  // 1/256 wide, left edge on centres: column 10
      {10.5 - 1 / 256.0, 5.5, 10.5, 30.5},  // right edge on centres: nothing
      {3.25, 7.75, 40.0 + 3 / 256.0, 41.5},
  };
  for (const auto& e : edges) {
    const glm::dvec2 p0(e[0], e[1]), p1(e[2], e[1]), p2(e[2], e[3]), p3(e[0], e[3]);
    const CoverageMap want = rule([&](int x, int y) {
      return e[0] <= x + 0.5 && x + 0.5 < e[2] && e[1] <= y + 0.5 && y + 0.5 < e[3];
    });
    EXPECT_EQ(first_difference(draw({{p0, p1, p2}, {p0, p2, p3}}), want), "") << e[0] << " " << e[1] << " " << e[2] << " " << e[3];
    EXPECT_EQ(first_difference(draw({{p0, p3, p2}, {p0, p2, p1}}), want), "") << "clockwise";
  }
  const glm::dvec2 a(10.5, 5.5), b(11.5, 5.5), c(11.5, 6.5), d(10.5, 6.5);
  EXPECT_EQ(draw({{a, b, c}, {a, c, d}}).total(), 1);
}

// Shared edges through many pixel centres (integer directions from a centre): the two
// triangles on either side cover every pixel at most once and each centre on the shared edge
// exactly once; each triangle alone covers what the oracle says.
TEST_P(FillRule, DiagonalSharedEdgesCoverEachCentreOnce) {
  const glm::ivec2 directions[] = {{1, 1}, {2, 1}, {1, -3}, {3, 2}, {-1, 2}, {-2, -1}, {1, 0}, {0, 1}};
  Rng rng(5);
  for (const glm::ivec2 dir : directions) {
    // From the centre of pixel (32, 32) along dir, staying on screen.
    const glm::dvec2 p(32.5, 32.5);
    const int steps = 28 / std::max(std::abs(dir.x), std::abs(dir.y));
    const glm::dvec2 q = p + double(steps) * glm::dvec2(dir);
    const glm::dvec2 normal = glm::normalize(glm::dvec2(-dir.y, dir.x));  // to the left of p -> q
    auto off_edge = [&](double side) {
      const glm::dvec2 v = (p + q) / 2.0 + normal * (side * rng.uniform(3, 8)) + glm::dvec2(dir) * rng.uniform(-3, 3);
      return glm::dvec2(snap(v.x), snap(v.y));
    };
    const glm::dvec2 r = off_edge(1), s = off_edge(-1);
    const std::array<glm::dvec2, 3> left{p, q, r}, right{q, p, s};
    const CoverageMap a = draw(left), b = draw(right);
    const std::array<Fixed2, 3> fa = fixed(left), fb = fixed(right);
    EXPECT_EQ(first_difference(a, oracle_coverage(std::span(&fa, 1), kW, kH)), "");
    EXPECT_EQ(first_difference(b, oracle_coverage(std::span(&fb, 1), kW, kH)), "");
    for (int k = 1; k < steps; ++k) {
      const glm::dvec2 centre = p + double(k) * glm::dvec2(dir);
      const int x = int(centre.x), y = int(centre.y);
      EXPECT_EQ(a.at(x, y) + b.at(x, y), 1) << "centre " << k << " of direction " << dir.x << "," << dir.y;
    }
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) ASSERT_LE(a.at(x, y) + b.at(x, y), 1) << x << "," << y;
  }
}

// Eight triangles around a vertex on the centre of pixel (30, 30), edges every 45 degrees. The
// rule is "the centre moved by (e, e^2) is inside": only the triangle spanning directions 0 to
// 45 degrees contains that point, so it alone covers pixel (30, 30).
TEST_P(FillRule, VertexOnAPixelCentreBelongsToOneTriangle) {
  const glm::dvec2 v(30.5, 30.5);
  const glm::dvec2 rim[8] = {{10, 0}, {10, 10}, {0, 10}, {-10, 10}, {-10, 0}, {-10, -10}, {0, -10}, {10, -10}};
  int total = 0;
  for (int k = 0; k < 8; ++k) {
    for (bool cw : {false, true}) {
      std::array<glm::dvec2, 3> t{v, v + rim[k], v + rim[(k + 1) % 8]};
      if (cw) t = reversed(t);
      const int c = draw(t).at(30, 30);
      EXPECT_EQ(c, k == 0 ? 1 : 0) << "triangle " << k << (cw ? " clockwise" : "");
      total += c;
    }
  }
  EXPECT_EQ(total, 2);
}

// Zero-area triangles cover nothing and are counted as culled.
TEST_P(FillRule, DegenerateTrianglesCoverNothing) {
  const std::vector<std::array<glm::dvec2, 3>> degenerate = {
      {{{5.5, 5.5}, {10.5, 5.5}, {20.5, 5.5}}},    // along a row of centres
      {{{5.5, 5.5}, {10.5, 10.5}, {20.5, 20.5}}},  // along a diagonal of centres
      {{{5.5, 5.5}, {30.5, 5.5}, {5.5, 5.5}}},     // two corners equal
      {{{7.25, 9.75}, {7.25, 9.75}, {7.25, 9.75}}},
      {{{40.5, 10.5}, {40.5, 50.5}, {40.5, 30.5}}},  // along a column, middle vertex last
  };
  renderer_->reset_stats();
  for (const auto& t : degenerate) {
    EXPECT_EQ(draw(t).total(), 0);
    EXPECT_EQ(draw(reversed(t)).total(), 0);
  }
  EXPECT_EQ(renderer_->stats().triangles_culled, 2 * degenerate.size());
  EXPECT_EQ(renderer_->stats().triangles_drawn, 0u);
}

// Sub-pixel triangles: one containing a single centre covers exactly that pixel; one
// containing none covers none; one with the centre on its edge follows the edge's ownership.
TEST_P(FillRule, SubpixelTriangles) {
  auto t = [](double x0, double y0, double x1, double y1, double x2, double y2) {
    return std::array<glm::dvec2, 3>{glm::dvec2(snap(x0), snap(y0)), glm::dvec2(snap(x1), snap(y1)), glm::dvec2(snap(x2), snap(y2))};
  };
  struct Case {
    std::array<glm::dvec2, 3> tri;
    int pixels;  // 1: pixel (20, 20) alone; 0: none
    const char* what;
  };
  const Case cases[] = {
      {t(20.3, 20.3, 20.8, 20.4, 20.4, 20.8), 1, "centre strictly inside"},
      {t(20.1, 20.1, 20.4, 20.1, 20.1, 20.4), 0, "inside the pixel, below-left of the centre"},
      {t(20.6, 20.6, 21.4, 20.6, 20.6, 21.4), 0, "across a pixel corner, no centre"},
      // Counter-clockwise with one edge exactly through the centre (20.5, 20.5):
      {t(20.5, 20.9, 20.5, 20.1, 20.9, 20.5), 1, "left edge (going down) through the centre"},
      {t(20.5, 20.1, 20.5, 20.9, 20.1, 20.5), 0, "right edge (going up) through the centre"},
      {t(20.1, 20.5, 20.9, 20.5, 20.5, 20.9), 1, "bottom edge (going right) through the centre"},
      {t(20.9, 20.5, 20.1, 20.5, 20.5, 20.1), 0, "top edge (going left) through the centre"},
      // Edges from the centre at -10 and 45 degrees: direction 0+ is inside.
      {t(20.5, 20.5, 20.9, 20.43, 20.8, 20.8), 1, "vertex on the centre, (e, e^2) inside"},
      // Edges at 76 and 166 degrees.
      {t(20.5, 20.5, 20.6, 20.9, 20.1, 20.6), 0, "vertex on the centre, (e, e^2) outside"},
  };
  for (const Case& c : cases) {
    for (bool cw : {false, true}) {
      const CoverageMap m = draw(cw ? reversed(c.tri) : c.tri);
      EXPECT_EQ(m.total(), c.pixels) << c.what << (cw ? ", clockwise" : "");
      if (c.pixels) {
        EXPECT_EQ(m.at(20, 20), 1) << c.what;
      }
    }
  }
  // Random sub-pixel triangles anywhere: exactly the oracle's pixels (0 or 1, rarely 2).
  Rng rng(8);
  std::vector<std::array<glm::dvec2, 3>> tiny;
  for (int i = 0; i < 300; ++i) {
    const glm::dvec2 o(rng.uniform(1, kW - 2), rng.uniform(1, kH - 2));
    std::array<glm::dvec2, 3> tri;
    for (auto& v : tri) v = {snap(o.x + rng.uniform(-0.45, 0.45)), snap(o.y + rng.uniform(-0.45, 0.45))};
    if (rng.chance(0.3)) tri[0] = glm::floor(tri[0]) + 0.5;  // a vertex on a centre
    tiny.push_back(tri);
  }
  std::vector<std::array<Fixed2, 3>> fixed_tiny;
  for (const auto& tri : tiny) fixed_tiny.push_back(fixed(tri));
  const CoverageMap got = draw(tiny);
  EXPECT_EQ(first_difference(got, oracle_coverage(fixed_tiny, kW, kH)), "");
  EXPECT_GT(got.total(), 15);  // about 0.1 px^2 each: some cover a centre
}

// Vertex order: the rotations abc, bca, cab and the reversals acb, cba, bac (clockwise, which
// setup turns back into a rotation) give identical coverage and depth (bit for bit) and colour
// within 1/255. Random triangles, sub-pixel to larger than the screen, random depths and
// Gouraud colours, each drawn alone with a depth test against the cleared depth 1.
TEST_P(FillRule, VertexOrderChangesNeitherCoverageNorDepth) {
  Rng rng(12);
  auto fb = Framebuffer::create(kW, kH);
  ASSERT_TRUE(fb);
  std::vector<Framebuffer> results;
  for (int i = 0; i < 6; ++i) results.push_back(std::move(*Framebuffer::create(kW, kH)));
  const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  int covered = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const double size = std::pow(2.0, rng.uniform(-2, 8));
    const glm::dvec2 o(rng.uniform(0, kW), rng.uniform(0, kH));
    glm::vec4 p[3], color[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = window_point(o.x + rng.uniform(-size, size), o.y + rng.uniform(-size, size), rng.uniform(0.0, 0.99));
      color[k] = {float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), float(rng.uniform(0, 1)), 1.0f};
    }
    for (int i = 0; i < 6; ++i) {
      const glm::vec4 pos[3] = {p[perm[i][0]], p[perm[i][1]], p[perm[i][2]]};
      const glm::vec4 col[3] = {color[perm[i][0]], color[perm[i][1]], color[perm[i][2]]};
      DrawCall call = window_call(pos);
      call.colors = col;
      call.shading = Shading::Gouraud;
      call.depth_test = true;
      renderer_->clear(results[std::size_t(i)], glm::vec4(0.0f), 1.0f);
      ASSERT_TRUE(renderer_->draw(results[std::size_t(i)], call));
      renderer_->finish();
    }
    for (int i = 1; i < 6; ++i) {
      const FramebufferDiff d = compare(results[0], results[std::size_t(i)]);
      ASSERT_EQ(d.depth_pixels, 0) << "trial " << trial << " order " << i << ": " << d.first;
      ASSERT_LE(d.max_color, 1) << "trial " << trial << " order " << i << ": " << d.first;
    }
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) covered += results[0].depth(x, y) != 1.0f;
  }
  EXPECT_GT(covered, 20000);
}

INSTANTIATE_TEST_SUITE_P(Backends, FillRule, testing::Values(Backend::Reference, Backend::Tiled),
                         [](const testing::TestParamInfo<Backend>& p) {
                           return std::string(p.param == Backend::Reference ? "Reference" : "Tiled");
                         });

}  // namespace
}  // namespace shade::test
