// light_sources on real GL pixels: the headlight's l = a puts each highlight where the normal
// faces the eye; a directional light lights the flat wall evenly, a point light does not; the spot's axis passes
// through the middle sphere's centre, its cone ends at GL_SPOT_CUTOFF on the wall, GL_SPOT_EXPONENT weights it by (l_N
// . -l)^t, and per vertex its edge is ragged; no highlight clips to white.
#include <gtest/gtest.h>

#include "support/lit_demo_test.h"
#include "toolkit/text.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using LightSourcesDemo = DemoClass;
#include "light_sources.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::lit_scene;
constexpr int kSize = 256;
constexpr double kPixel = 2.0 / kSize;  // the view is 2 high
// The labels (two title lines at the top, "light" under the marker) cover the wall there.
constexpr double kTitleBottom = 0.65;
bool under_marker_label(double dx, double dy) { return std::abs(dx) < 0.3 && dy < -0.04 && dy > -0.25; }

// The centre of a sphere's brightest plateau: the mean view point of the pixels within 90% of its
// radius whose channel sum is within 3 of the largest (where the highlight clips, a plateau).
glm::dvec2 highlight_centre(const cglab::Image& frame, const cglab::OrthoView& view, const cglab::SphereProbe& sphere) {
  const std::array<int, 3> peak = cglab::testing::brightest_pixel(frame, view, sphere);
  glm::dvec2 sum(0);
  int n = 0;
  cglab::testing::for_each_pixel(frame, view, [&](double x, double y, const std::uint8_t* p) {
    if (cglab::testing::on_sphere(sphere, x, y, 0.9) && p[0] + p[1] + p[2] + 3 >= peak[0] + peak[1] + peak[2]) {
      sum += glm::dvec2(x, y);
      ++n;
    }
  });
  return sum / double(n);
}

// l = a: diffuse and specular peak where the normal points at the eye (the origin), which the
// orthographic view shows at centre + radius * (-centre / |centre|) in x and y.
TEST(LightSources, TheHeadlightsHighlightIsWhereTheNormalFacesTheEye) {
  DemoHarness h(std::make_unique<LightSourcesDemo>(), "headlight", {}, kSize, kSize);
  const cglab::Image frame = h.draw();
  const auto& spheres = lit_scene(h).spheres();
  ASSERT_EQ(spheres.size(), 3u);
  EXPECT_EQ(spheres[0].state.lights[0].position, glm::dvec4(0, 0, 0, 1)) << "the light at the eye";
  EXPECT_TRUE(spheres[0].state.model.local_viewer) << "a, the direction to the eye, is then l";
  for (const cglab::SphereProbe& sphere : spheres) {
    const glm::dvec3 facing = sphere.centre - sphere.radius * glm::normalize(sphere.centre);
    const glm::dvec2 centre = highlight_centre(frame, lit_scene(h).view(), sphere);
    EXPECT_NEAR(centre.x, facing.x, kPixel) << "sphere at x = " << sphere.centre.x;
    EXPECT_NEAR(centre.y, facing.y, kPixel) << "sphere at x = " << sphere.centre.x;
  }
}

// The matte wall's pixels away from the spheres: the smallest and largest red value.
std::pair<int, int> wall_range(const char* variant) {
  DemoHarness h(std::make_unique<LightSourcesDemo>(), variant, {}, kSize, kSize);
  const cglab::Image frame = h.draw();
  std::pair<int, int> range{255, 0};
  cglab::testing::for_each_pixel(frame, lit_scene(h).view(), [&](double, double y, const std::uint8_t* p) {
    if (y > -0.2 && y < kTitleBottom) range = {std::min<int>(range.first, p[0]), std::max<int>(range.second, p[0])};
  });
  return range;
}

// Parallel rays (w = 0): one l, one l.N on the flat wall, one colour. A point light's l turns
// across the wall, and the part nearest the light is brightest.
TEST(LightSources, ParallelRaysLightTheWallEvenly) {
  const auto [directional_min, directional_max] = wall_range("directional");
  EXPECT_LE(directional_max - directional_min, 1);
  EXPECT_GT(directional_min, 40) << "and it is lit";
  const auto [point_min, point_max] = wall_range("point");
  EXPECT_GT(point_max - point_min, 40);
}

// The spot as GL holds it (glGetLight, in eye coordinates): its position, its unit axis l_N.
struct Spot {
  glm::dvec3 position, axis;
  double cutoff_degrees, exponent;
};
Spot spot_of(const DemoHarness& h) {
  const cglab::lighting::Light& light = lit_scene(h).spheres().at(1).state.lights[0];
  return {glm::dvec3(light.position), glm::normalize(light.spot_direction), light.spot_cutoff, light.spot_exponent};
}

// The angle between the spot's axis and the ray from the light to the wall point under (x, y).
double wall_angle_degrees(const Spot& spot, double x, double y) {
  const glm::dvec3 ray = glm::normalize(glm::dvec3(x, y, cglab::kWallZ) - spot.position);
  return glm::degrees(std::acos(std::clamp(glm::dot(ray, spot.axis), -1.0, 1.0)));
}

// Whether the wall shows at (x, y): no sphere in front (with a pixel's margin), nor the light's
// marker, its label or the title.
bool wall_visible(const DemoHarness& h, const Spot& spot, double x, double y) {
  for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
    if (cglab::testing::on_sphere(sphere, x, y, 1 + 2 * kPixel / sphere.radius)) return false;
  }
  return std::hypot(x - spot.position.x, y - spot.position.y) > 0.04 + 2 * kPixel && y < kTitleBottom &&
         !under_marker_label(x - spot.position.x, y - spot.position.y);
}

TEST(LightSources, TheSpotIsAimedAtTheMiddleSphere) {
  DemoHarness h(std::make_unique<LightSourcesDemo>(), "spot", {}, kSize, kSize);
  h.draw();
  const Spot spot = spot_of(h);
  const glm::dvec3 to_centre = lit_scene(h).spheres()[1].centre - spot.position;
  EXPECT_LT(glm::length(glm::cross(spot.axis, to_centre)), 1e-5) << "the centre's distance from the axis";
  EXPECT_GT(glm::dot(spot.axis, to_centre), 0);
  EXPECT_EQ(spot.cutoff_degrees, 15);
  EXPECT_EQ(spot.exponent, 2);
}

// Per pixel, the wall is lit inside the cone and only by the scene's ambient light outside it,
// with the step within half a degree of GL_SPOT_CUTOFF. Per vertex on 8 x 8 quads the light
// is interpolated across the edge: wall pixels well inside and outside the cone are wrong.
TEST(LightSources, TheConeEndsAtTheCutoffPerPixelAndRaggedPerVertex) {
  struct Count {
    int inside = 0, dark_inside = 0, outside = 0, lit_outside = 0;
  };
  const auto count = [](const char* variant) {
    DemoHarness h(std::make_unique<LightSourcesDemo>(), variant, {}, kSize, kSize);
    const cglab::Image frame = h.draw();
    const Spot spot = spot_of(h);
    Count c;
    cglab::testing::for_each_pixel(frame, lit_scene(h).view(), [&](double x, double y, const std::uint8_t* p) {
      if (!wall_visible(h, spot, x, y)) return;
      const double angle = wall_angle_degrees(spot, x, y);
      const bool lit = p[0] > 40;  // the scene's ambient alone: 0.08 * 0.6 * 255 = 12
      if (angle < spot.cutoff_degrees - 0.5) {
        ++c.inside;
        c.dark_inside += !lit;
      } else if (angle > spot.cutoff_degrees + 0.5) {
        ++c.outside;
        c.lit_outside += lit;
      }
    });
    return c;
  };
  const Count per_pixel = count("spot");
  EXPECT_GT(per_pixel.inside, 3000);
  EXPECT_GT(per_pixel.outside, 3000);
  EXPECT_EQ(per_pixel.dark_inside, 0);
  EXPECT_EQ(per_pixel.lit_outside, 0);
  const Count per_vertex = count("spot_gouraud");
  EXPECT_GT(per_vertex.dark_inside + per_vertex.lit_outside, 500);
}

// spot_focused differs from spot only in t (40 instead of 2): above the scene's ambient light,
// each wall pixel inside the cone is weighted by (l_N . -l)^(40 - 2) = cos(angle)^38 more.
TEST(LightSources, TheSpotExponentWeightsByTheCosinePowerT) {
  DemoHarness wide(std::make_unique<LightSourcesDemo>(), "spot", {}, kSize, kSize);
  const cglab::Image wide_frame = wide.draw();
  DemoHarness focused(std::make_unique<LightSourcesDemo>(), "spot_focused", {}, kSize, kSize);
  const cglab::Image focused_frame = focused.draw();
  const Spot spot = spot_of(focused);
  ASSERT_EQ(spot.exponent, 40);
  const cglab::OrthoView& view = lit_scene(focused).view();
  double ambient = -1;  // measured outside the cone
  cglab::testing::for_each_pixel(wide_frame, view, [&](double x, double y, const std::uint8_t* p) {
    if (wall_visible(wide, spot, x, y) && wall_angle_degrees(spot, x, y) > 20) ambient = p[0];
  });
  ASSERT_GT(ambient, 0);
  int checked = 0;
  cglab::testing::for_each_pixel(focused_frame, view, [&](double x, double y, const std::uint8_t* p) {
    const double angle = wall_angle_degrees(spot, x, y);
    if (!wall_visible(focused, spot, x, y) || angle > spot.cutoff_degrees - 1) return;
    const double above = cglab::testing::pixel_at(wide_frame, view, x, y)[0] - ambient;
    EXPECT_NEAR(p[0] - ambient, above * std::pow(std::cos(glm::radians(angle)), 38), 2.5)
        << "at " << angle << " degrees";
    ++checked;
  });
  EXPECT_GT(checked, 3000);
}

// The numbers in the variant texts are the parameters the variants draw with.
TEST(LightSources, TheVariantTextsNumbersAreTheParameters) {
  using cglab::testing::contains;
  using cglab::testing::variant_text;
  DemoHarness spot(std::make_unique<LightSourcesDemo>(), "spot", {}, 32, 32);
  EXPECT_TRUE(contains(variant_text(spot, "spot"), "cutoff " + spot.params().text("spot_cutoff") + " degrees"));
  EXPECT_TRUE(contains(variant_text(spot, "spot"), "t = " + spot.params().text("spot_exponent")));
  DemoHarness focused(std::make_unique<LightSourcesDemo>(), "spot_focused", {}, 32, 32);
  EXPECT_TRUE(contains(variant_text(focused, "spot_focused"), "t = " + focused.params().text("spot_exponent")));
  DemoHarness ragged(std::make_unique<LightSourcesDemo>(), "spot_gouraud", {}, 32, 32);
  const std::string slices = ragged.params().text("slices");
  EXPECT_TRUE(contains(variant_text(ragged, "spot_gouraud"), slices + " x " + slices + " quads"));
}

// Every variant names its light at the top of the picture, each line within the frame: text
// pixels (over 180 in every channel, which the lit wall never reaches: its k_d 0.6..0.65 under
// the light stays below 0.7 * 255) in the top band; the point and spot pictures also label the marker.
// I_in 0.8 and k_s 0.35 keep every sphere's sum below 1, also where l = a: no checked pixel of any
// variant has a channel at 255, per vertex or per pixel.
TEST(LightSources, NoHighlightClipsToWhite) {
  cglab::testing::expect_nothing_clips<LightSourcesDemo>(
      {"headlight", "point", "directional", "spot", "spot_focused", "spot_gouraud"}, {"gouraud", "per_pixel"}, kSize,
      kSize);
}

TEST(LightSources, EveryVariantNamesItsLight) {
  for (const char* variant : {"headlight", "point", "directional", "spot", "spot_focused", "spot_gouraud"}) {
    DemoHarness h(std::make_unique<LightSourcesDemo>(), variant, {}, kSize, kSize);
    const cglab::Image frame = h.draw();
    int top = 0, near_marker = 0;
    const double light_x = h.params().num("light_x"), light_y = h.params().num("light_y");
    cglab::testing::for_each_pixel(frame, lit_scene(h).view(), [&](double x, double y, const std::uint8_t* p) {
      const bool text = p[0] > 180 && p[1] > 180 && p[2] > 180;
      top += y > kTitleBottom && text;
      near_marker += under_marker_label(x - light_x, y - light_y) && text;
    });
    EXPECT_GT(top, 100) << variant;
    if (h.params().text("type") == "point" || h.params().text("type") == "spot") {
      EXPECT_GT(near_marker, 10) << variant;
    }
    std::string title = LightSourcesDemo::title(h.params());
    for (size_t start = 0; start <= title.size();) {
      const size_t end = std::min(title.find('\n', start), title.size());
      EXPECT_LT(cglab::text::width(title.substr(start, end - start), kSize / 20), kSize) << variant;
      start = end + 1;
    }
  }
}

}  // namespace
