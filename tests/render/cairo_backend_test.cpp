#include "dvp/render/cairo_backend.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/render/compose.hpp"
#include "test_runs.hpp"
#include "test_scenes.hpp"

namespace dvp::render {
namespace {

using namespace testing;

// Minimal XML well-formedness: every element closed in order, attributes quoted,
// exactly one root element. Enough to catch truncated or mangled SVG.
::testing::AssertionResult well_formed_xml(const std::string& x) {
  std::vector<std::string> stack;
  int roots = 0;
  std::size_t i = 0;
  while ((i = x.find('<', i)) != std::string::npos) {
    if (x.compare(i, 4, "<!--") == 0) {
      const auto e = x.find("-->", i);
      if (e == std::string::npos) return ::testing::AssertionFailure() << "unclosed comment";
      i = e + 3;
      continue;
    }
    if (x.compare(i, 2, "<?") == 0 || x.compare(i, 2, "<!") == 0) {
      const auto e = x.find('>', i);
      if (e == std::string::npos) return ::testing::AssertionFailure() << "unclosed declaration";
      i = e + 1;
      continue;
    }
    // Find the end of the tag, skipping quoted attribute values.
    std::size_t j = i + 1;
    char quote = 0;
    for (; j < x.size(); ++j) {
      if (quote != 0) {
        if (x[j] == quote) quote = 0;
      } else if (x[j] == '"' || x[j] == '\'') {
        quote = x[j];
      } else if (x[j] == '>') {
        break;
      }
    }
    if (j >= x.size()) return ::testing::AssertionFailure() << "unterminated tag at " << i;
    const std::string tag = x.substr(i + 1, j - i - 1);
    const bool closing = !tag.empty() && tag[0] == '/';
    const bool self_closing = !tag.empty() && tag.back() == '/';
    std::string name = tag.substr(closing ? 1 : 0);
    name = name.substr(0, std::min(name.find_first_of(" \t\r\n/"), name.size()));
    if (name.empty()) return ::testing::AssertionFailure() << "empty tag name at " << i;
    if (closing) {
      if (stack.empty() || stack.back() != name) {
        return ::testing::AssertionFailure() << "</" << name << "> does not close <"
                                             << (stack.empty() ? "" : stack.back()) << ">";
      }
      stack.pop_back();
    } else if (!self_closing) {
      if (stack.empty()) ++roots;
      stack.push_back(name);
    } else if (stack.empty()) {
      ++roots;
    }
    i = j + 1;
  }
  if (!stack.empty())
    return ::testing::AssertionFailure() << "<" << stack.back() << "> never closed";
  if (roots != 1) return ::testing::AssertionFailure() << roots << " root elements";
  return ::testing::AssertionSuccess();
}

TEST(XmlCheck, RejectsBrokenDocuments) {
  EXPECT_TRUE(well_formed_xml("<?xml version=\"1.0\"?><svg a=\"x>y\"><g><path/></g></svg>"));
  EXPECT_FALSE(well_formed_xml("<svg><g></svg>"));
  EXPECT_FALSE(well_formed_xml("<svg><g>"));
  EXPECT_FALSE(well_formed_xml("<svg></svg><svg></svg>"));
}

TEST(CairoBackend, KnownPixelsHaveTheirColours) {
  expect_known_scene_pixels(draw_cairo(known_scene()));
}

TEST(CairoBackend, ComposedFrameShowsRoadAndVehicleColours) {
  const auto run = two_mev_run();
  Style style;
  const Scene scene = compose(run, 0, style);
  const image::Image img = draw_cairo(scene);
  const ViewTransform tf =
      ViewTransform::fit(resolve_view(run, style),
                         plot_area({0, 0, 1600, static_cast<double>(scene.height_px)}, style));
  // Rear of M1's body: its light tint of Okabe-Ito blue.
  const Vec2 m1 = tf.to_px(-1.5, 1.25 - 0.4);
  const Rgba body = at(img, static_cast<int>(m1.x), static_cast<int>(m1.y));
  EXPECT_GT(body.b, body.r);
  EXPECT_GT(body.b, 200);
  EXPECT_LT(body.r, 200);
  // Empty road between M2 and the top edge, at x = 15 m: road surface grey.
  const Vec2 road = tf.to_px(15.0, 6.4);
  EXPECT_TRUE(
      near_colour(img, static_cast<int>(road.x), static_cast<int>(road.y), {236, 236, 236, 255}));
  // Obstacle rear: dark grey.
  const Vec2 h1 = tf.to_px(20.6, 1.25 + 0.4);
  EXPECT_TRUE(near_colour(img, static_cast<int>(h1.x), static_cast<int>(h1.y), {77, 77, 77, 255}));
  // Off the road, below it (y = -0.3 m): white.
  const Vec2 off = tf.to_px(15.0, -0.35);
  EXPECT_TRUE(
      near_colour(img, static_cast<int>(off.x), static_cast<int>(off.y), {255, 255, 255, 255}));
}

TEST(CairoBackend, PngHasSignatureAndSize) {
  const std::string png = encode_cairo(known_scene(), FileFormat::kPng);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  auto be32 = [&](std::size_t o) {
    return (static_cast<unsigned char>(png[o]) << 24) |
           (static_cast<unsigned char>(png[o + 1]) << 16) |
           (static_cast<unsigned char>(png[o + 2]) << 8) | static_cast<unsigned char>(png[o + 3]);
  };
  EXPECT_EQ(be32(16), 200);
  EXPECT_EQ(be32(20), 100);
}

TEST(CairoBackend, SvgIsWellFormedVectorOutput) {
  const std::string svg = encode_cairo(compose(two_mev_run(), 1), FileFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"1600"), std::string::npos);
  EXPECT_NE(svg.find("<path"), std::string::npos);
  EXPECT_TRUE(well_formed_xml(svg));
}

TEST(CairoBackend, PdfHasHeaderXrefAndEofAndEmbedsTheFont) {
  const std::string pdf = encode_cairo(compose(two_mev_run(), 1), FileFormat::kPdf);
  EXPECT_EQ(pdf.rfind("%PDF-1.", 0), 0u);
  const std::string tail = pdf.substr(pdf.size() - 6);
  EXPECT_NE(tail.find("%%EOF"), std::string::npos);
  const auto sx = pdf.rfind("startxref");
  ASSERT_NE(sx, std::string::npos);
  const long offset = std::stol(pdf.substr(sx + 9));
  ASSERT_GT(offset, 0);
  ASSERT_LT(static_cast<std::size_t>(offset), pdf.size());
  EXPECT_EQ(pdf.compare(static_cast<std::size_t>(offset), 4, "xref"),
            0);  // startxref points at the table
  EXPECT_NE(pdf.find("DejaVuSans"), std::string::npos);
  EXPECT_NE(pdf.find("/FontFile"), std::string::npos);
  EXPECT_EQ(pdf.find("fontconfig"), std::string::npos);
}

TEST(CairoBackend, SameFrameTwiceGivesIdenticalBytes) {
  const auto run = two_mev_run();
  const Scene scene = compose(run, 2);
  EXPECT_TRUE(draw_cairo(scene) == draw_cairo(compose(run, 2)));
  for (const auto f : {FileFormat::kPng, FileFormat::kSvg, FileFormat::kPdf}) {
    EXPECT_TRUE(encode_cairo(scene, f) == encode_cairo(scene, f))
        << "format " << static_cast<int>(f);
  }
  EXPECT_FALSE(draw_cairo(compose(run, 0)) == draw_cairo(scene));  // and different steps differ
}

TEST(CairoBackend, ThreadsDrawTheSamePixelsInParallel) {
  const Scene scene = compose(two_mev_run(), 2);
  const image::Image expected = draw_cairo(scene);
  std::vector<image::Image> got(3);
  std::vector<std::thread> threads;
  for (auto& g : got) threads.emplace_back([&scene, &g] { g = draw_cairo(scene); });
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_TRUE(g == expected);
}

TEST(CairoBackend, WritesAtomicallyAndRejectsUnknownExtensions) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("dvp_render_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Scene scene = known_scene();
  EXPECT_THROW(write_cairo(scene, dir / "frame.jpg"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "frame.jpg"));
  EXPECT_THROW(write_cairo(scene, dir / "missing" / "frame.png"), InputError);
  for (const char* name : {"frame.png", "frame.svg", "frame.PDF"}) {
    write_cairo(scene, dir / name);
    EXPECT_GT(std::filesystem::file_size(dir / name), 100u) << name;
  }
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3u);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dvp::render
