// color/optics_diagrams.h on the CPU alone: arcs around the hit point, arrowheads along the ray,
// rays that end 1.5 pixels inside the frame, and the plot's marks where they exist.
#include <gtest/gtest.h>

#include <cmath>

#include "color/optics_diagrams.h"

namespace cglab {
namespace {

TEST(OpticsDiagrams, ArcsArrowsAndRaysStayWhereTheDiagramPutsThem) {
  const optics::Diagram d{300, 200};
  const std::vector<optics::Vec2> arc = d.arc(40, 1, 1, 50);
  ASSERT_EQ(arc.size(), 25u);
  EXPECT_NEAR(arc.front().x, 150, 1e-12);  // from the normal, straight up
  EXPECT_NEAR(arc.front().y, 150, 1e-12);
  for (const optics::Vec2& q : arc) EXPECT_NEAR(std::hypot(q.x - 150, q.y - 100), 50, 1e-9);
  EXPECT_NEAR(arc.back().x, 150 + 50 * std::sin(40 * std::acos(-1.0) / 180), 1e-9);

  const std::array<optics::Vec2, 3> head = optics::arrow_head({0, 0}, {100, 0}, 10);
  EXPECT_NEAR(head[0].x, 65, 1e-12);  // 10 beyond 55 % of the way, pointing along the ray
  EXPECT_NEAR(head[1].y, 6, 1e-12);
  EXPECT_NEAR(head[2].y, -6, 1e-12);

  EXPECT_NEAR(optics::distance_to_edge({100, 100}, {1, 0}, 300, 200), 198.5, 1e-12);
  EXPECT_NEAR(optics::distance_to_edge({100, 100}, {0, -1}, 300, 200), 98.5, 1e-12);
  const optics::RayPath path{{{10, 10}, {20, 20}}, {0, 1}, true, 0};
  const std::vector<optics::Vec2> drawn = optics::drawn_path(path, 300, 200);
  ASSERT_EQ(drawn.size(), 3u);
  EXPECT_NEAR(drawn.back().y, 198.5, 1e-12);

  const std::vector<optics::PlotMark> air_to_glass = optics::fresnel_marks(1, 1.5, 60);
  ASSERT_EQ(air_to_glass.size(), 2u);  // Brewster's angle and R(α); no critical angle into the denser medium
  EXPECT_NEAR(air_to_glass[0].at.x, std::atan(1.5) * 180 / std::acos(-1.0), 1e-9);
  EXPECT_EQ(optics::fresnel_marks(1.5, 1, 30).size(), 3u);
}

}  // namespace
}  // namespace cglab
