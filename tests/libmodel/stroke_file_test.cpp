#include "polyp/model/io/stroke_file.h"

#include <gtest/gtest.h>

#include "polyp/model/scenes/anemone.h"

using namespace polyp;

namespace {
std::string error(std::string_view bytes) {
  try {
    model::parseStrokeFile(bytes);
  } catch (const anim::Error& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST(StrokeFile, ParsesMillisecondsIntoSeconds) {
  const auto f = model::parseStrokeFile(
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[100, 0, 1, 2], [150, 1, 1, 2]]})");
  ASSERT_EQ(f.stroke.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(f.stroke.samples[1].t, 0.15);
  EXPECT_EQ(f.stroke.samples[1].p, anim::Vec3(1, 1, 2));
  EXPECT_EQ(model::parseStrokeFile(model::serializeStrokeFile(f)).stroke, f.stroke);
}

TEST(StrokeFile, RefusesBadStrokesWithTheirReason) {
  EXPECT_EQ(error(R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 1, 2]]})"),
            "stroke has 1 sample; at least 2 are needed");
  for (const char* bad : {"1e999", "NaN", "Infinity", "-Infinity"}) {
    const std::string text =
        std::string(R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 1, 2], [10, )") + bad +
        ", 0, 0]]}";
    const std::string e = error(text);
    EXPECT_NE(e.find("stroke file is not valid JSON ("), std::string::npos) << e;
    EXPECT_NE(e.find("NaN or infinite values are not allowed"), std::string::npos) << e;
  }
  EXPECT_NE(error(R"({"polyp_stroke": 1, "frame": "part", "samples": [[50, 0, 1, 2], [10, 1, 0, 0]]})")
                .find("stroke time goes backwards at sample 1"),
            std::string::npos);
  EXPECT_EQ(error(R"({"polyp_stroke": 1, "frame": "side", "samples": []})"),
            "frame: expected \"part\" or \"world\"");
  EXPECT_EQ(error(R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 1, 2]]})"),
            "samples[0]: expected [t_ms, x, y, z]");
  EXPECT_EQ(error(R"([1, 2])"), "not a Polyp stroke file (no \"polyp_stroke\" key)");
  EXPECT_NE(error(R"({"polyp_stroke": 1, "fr)").find("not valid JSON"), std::string::npos);
}

TEST(StrokeFile, WorldStrokesAreConvertedToThePartRestFrame) {
  const anim::Creature c = model::buildAnemone({});
  model::StrokeFile f;
  f.frame = model::StrokeFrame::World;
  const anim::RigidTransform frame = c.parts[3].restFrame;
  f.stroke.samples = {{0.0, frame * anim::Vec3(0, 10, 0)}, {0.1, frame * anim::Vec3(2, 10, 0)}};
  const anim::Stroke local = model::strokeInPartFrame(f, c, 3);
  EXPECT_LT((local.samples[0].p - anim::Vec3(0, 10, 0)).norm(), 1e-12);
  EXPECT_LT((local.samples[1].p - anim::Vec3(2, 10, 0)).norm(), 1e-12);
}
