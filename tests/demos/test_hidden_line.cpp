// hidden_line on real GL pixels: with the cube's corners projected through GL's own matrices, every
// edge of a front-facing face must be drawn and every edge between two back faces must stay hidden.
// The stencil and polygon-offset methods draw all visible edges; the naive method loses edge pixels
// to z-fighting. The stencil method's third step leaves the stencil buffer all 0 again.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "support/demo_harness.h"
#include "toolkit/readback.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using HiddenLineDemo = DemoClass;
#include "hidden_line.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

struct Point {
  double x, y;  // window coordinates, y up
};

// The corners as GL projects them with the matrices the demo left set.
std::array<Point, 8> projected_corners() {
  double modelview[16], projection[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  std::array<Point, 8> out{};
  for (int c = 0; c < 8; ++c) {
    double eye[4] = {0, 0, 0, 0}, clip[4] = {0, 0, 0, 0};
    const double v[4] = {kCorners[c][0], kCorners[c][1], kCorners[c][2], 1};
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) eye[r] += modelview[k * 4 + r] * v[k];
    }
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) clip[r] += projection[k * 4 + r] * eye[k];
    }
    out[c] = {(clip[0] / clip[3] + 1) / 2 * kSize, (clip[1] / clip[3] + 1) / 2 * kSize};
  }
  return out;
}

struct Edges {
  std::vector<std::pair<Point, Point>> visible, hidden;
};

// An edge is visible when one of its two faces faces the eye (counter-clockwise on screen).
Edges classify_edges(const std::array<Point, 8>& p) {
  std::map<std::pair<int, int>, int> front_faces;
  for (const auto& f : kFaces) {
    double area = 0;
    for (int i = 0; i < 4; ++i) {
      const Point a = p[f[i]], b = p[f[(i + 1) % 4]];
      area += a.x * b.y - b.x * a.y;
    }
    for (int i = 0; i < 4; ++i) {
      const auto key = std::minmax(f[i], f[(i + 1) % 4]);
      front_faces[key] += area > 0;
    }
  }
  Edges edges;
  for (const auto& [key, fronts] : front_faces) {
    (fronts > 0 ? edges.visible : edges.hidden).emplace_back(p[key.first], p[key.second]);
  }
  return edges;
}

bool lit_near(const cglab::Image& image, Point at) {
  const int cx = int(at.x), cy = kSize - 1 - int(at.y);
  for (int y = cy - 1; y <= cy + 1; ++y) {
    for (int x = cx - 1; x <= cx + 1; ++x) {
      if (x >= 0 && y >= 0 && x < kSize && y < kSize && lit(image.pixel(x, y))) return true;
    }
  }
  return false;
}

double distance_to_segment(Point q, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(q.x - a.x - t * dx, q.y - a.y - t * dy);
}

struct EdgeCheck {
  int visible_samples = 0, visible_missing = 0;  // points on visible edges without a lit pixel
  int hidden_samples = 0, hidden_shown = 0;      // points on hidden edges (away from visible ones) that are lit
};

EdgeCheck check_edges(const cglab::Image& image, const Edges& edges) {
  EdgeCheck c;
  auto points = [](const std::pair<Point, Point>& e, auto&& visit) {
    const double length = std::hypot(e.second.x - e.first.x, e.second.y - e.first.y);
    for (double t = 0.1; t <= 0.9; t += 1 / length) {
      visit(Point{e.first.x + t * (e.second.x - e.first.x), e.first.y + t * (e.second.y - e.first.y)});
    }
  };
  for (const auto& e : edges.visible) {
    points(e, [&](Point q) {
      ++c.visible_samples;
      c.visible_missing += !lit_near(image, q);
    });
  }
  for (const auto& e : edges.hidden) {
    points(e, [&](Point q) {
      for (const auto& v : edges.visible) {
        if (distance_to_segment(q, v.first, v.second) < 4) return;
      }
      ++c.hidden_samples;
      c.hidden_shown += lit_near(image, q);
    });
  }
  return c;
}

EdgeCheck render_and_check(const std::string& variant, const cglab::Settings& settings = {}) {
  DemoHarness h(std::make_unique<HiddenLineDemo>(), variant, settings, kSize, kSize);
  std::array<Point, 8> corners;
  const cglab::Image image = h.draw(0, [&] { corners = projected_corners(); });  // the matrices draw() set
  return check_edges(image, classify_edges(corners));
}

TEST(HiddenLine, StencilMethodDrawsExactlyTheVisibleEdges) {
  for (const auto& [rx, ry] : {std::pair{"25", "35"}, {"-20", "60"}, {"40", "-30"}, {"150", "20"}}) {
    const EdgeCheck c = render_and_check("stencil", {{"rot_x", rx}, {"rot_y", ry}});
    ASSERT_GT(c.visible_samples, 300);
    ASSERT_GT(c.hidden_samples, 30);
    EXPECT_EQ(c.visible_missing, 0) << "rot " << rx << " " << ry;
    EXPECT_EQ(c.hidden_shown, 0) << "rot " << rx << " " << ry;
  }
}

TEST(HiddenLine, PolygonOffsetDrawsTheVisibleEdges) {
  const EdgeCheck c = render_and_check("polygon_offset");
  EXPECT_EQ(c.visible_missing, 0);
  EXPECT_EQ(c.hidden_shown, 0);
}

TEST(HiddenLine, NaiveMethodLosesEdgePixelsToZFighting) {
  const EdgeCheck c = render_and_check("naive");
  EXPECT_GT(c.visible_missing, 10) << "of " << c.visible_samples << " points on visible edges";
  EXPECT_EQ(c.hidden_shown, 0) << "the filled faces still hide the back edges";
}

TEST(HiddenLine, DifferenceViewCountsTheLostPixels) {
  DemoHarness naive(std::make_unique<HiddenLineDemo>(), "difference", {}, kSize, kSize);
  naive.draw();
  EXPECT_GT(naive.metric("missing_edge_pixels"), 50);
  DemoHarness same(std::make_unique<HiddenLineDemo>(), "difference", {{"method", "stencil"}}, kSize, kSize);
  same.draw();
  EXPECT_EQ(same.metric("missing_edge_pixels"), 0);
  EXPECT_EQ(same.metric("extra_edge_pixels"), 0);
}

TEST(HiddenLine, StencilMethodLeavesTheStencilBufferClear) {
  DemoHarness h(std::make_unique<HiddenLineDemo>(), "stencil", {{"line_width", "3"}}, kSize, kSize);
  h.draw();
  const std::vector<std::uint8_t> stencil = cglab::read_stencil(kSize, kSize).values;
  EXPECT_EQ(std::count(stencil.begin(), stencil.end(), 0), long(stencil.size()));
}

}  // namespace
