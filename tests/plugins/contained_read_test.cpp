// Contained reads (issue 28): a foreign file's reader runs in a child process with a memory and a
// time budget. Readers that allocate without end, loop forever, crash or throw end the child,
// never this process, with a message naming what happened; Cancel ends the child at once; a
// reader that works gives the same scene as in-process (the built-in Assimp reader on Blender's
// FBX and COLLADA of the test creature).

#include "polyp/plugin/contained_read.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "polyp/model/io/project_file.h"
#include "polyp/plugin/registry.h"

using namespace polyp;

namespace {

const std::filesystem::path kRigs =
    std::filesystem::path(POLYP_TEST_DATA) / ".." / "tests" / "fixtures" / "rigs";

/// A reader whose read() does `body` (real code run in the real child, not a stand-in for it).
class Reader : public plugin::Importer {
 public:
  using Body = std::function<anim::Scene(const model::Progress&)>;
  explicit Reader(Body body) : body_(std::move(body)) {}
  std::vector<std::string> extensions() const override { return {".test"}; }
  std::string description() const override { return "test reader"; }
  anim::Scene read(const std::filesystem::path&, std::vector<std::string>& notes,
                   const model::Progress& progress) const override {
    notes.push_back("read by the test reader");
    return body_(progress);
  }

 private:
  Body body_;
};

std::string refusal(const plugin::Importer& reader, const plugin::ReadLimits& limits) {
  std::vector<std::string> notes;
  try {
    (void)plugin::readContained(reader, "hostile.test", notes, {}, limits);
  } catch (const model::Cancelled&) {
    return "cancelled";
  } catch (const anim::Error& e) {
    return e.what();
  }
  return "read";
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

TEST(ContainedRead, AReaderThatWorksGivesTheSameSceneAsInProcess) {
  for (const char* name : {"creature.fbx", "creature.dae"}) {
    SCOPED_TRACE(name);
    const auto path = kRigs / name;
    const plugin::Importer& assimp = plugin::importerFor(path);
    EXPECT_FALSE(plugin::Registry::instance().readsInProcess(&assimp));
    std::vector<std::string> inNotes, outNotes;
    const anim::Scene in = assimp.read(path, inNotes, {});
    std::vector<double> fractions;
    const anim::Scene out = plugin::readScene(path, outNotes, [&](double f, const char*) {
      fractions.push_back(f);
      return true;
    });
    EXPECT_EQ(model::serializeProject(out), model::serializeProject(in));
    EXPECT_EQ(outNotes, inNotes);
    ASSERT_FALSE(fractions.empty());
    EXPECT_GT(fractions.back(), 0.5);  // the child's progress came through
  }
  // Polyp's own formats read in this process.
  EXPECT_TRUE(plugin::Registry::instance().readsInProcess(&plugin::importerFor(kRigs / "creature.glb")));
}

TEST(ContainedRead, AReaderThatEatsMemoryIsRefusedAtItsBudget) {
  const Reader greedy([](const model::Progress&) {
    std::vector<std::vector<char>> held;
    for (;;) held.emplace_back(64 << 20, 'x');  // 64 MB at a time, touched
    return anim::Scene{};
  });
  const auto start = std::chrono::steady_clock::now();
  const std::string why = refusal(greedy, {.memoryGB = 0.5, .seconds = 60.0});
  EXPECT_NE(why.find("needed more than the memory limit of 0.5 GB"), std::string::npos) << why;
  EXPECT_LT(seconds(start), 30.0);
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator ends the process on a failed allocation instead of "
                  "throwing, so no reader can swallow one";
#endif
  // A reader that swallows the failed allocation and goes on is refused all the same.
  const Reader swallows([](const model::Progress&) {
    try {
      std::vector<char> huge(std::size_t(8) << 30);  // 8 GB
      huge[0] = 1;
    } catch (const std::bad_alloc&) {
    }
    return anim::Scene{};
  });
  EXPECT_NE(refusal(swallows, {.memoryGB = 0.5, .seconds = 60.0}).find("memory limit"), std::string::npos);
}

TEST(ContainedRead, AReaderThatNeverEndsIsRefusedAtItsTimeLimit) {
  const Reader endless([](const model::Progress&) {
    for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return anim::Scene{};
  });
  const auto start = std::chrono::steady_clock::now();
  const std::string why = refusal(endless, {.memoryGB = 1.0, .seconds = 1.0});
  EXPECT_NE(why.find("took longer than the time limit of 1 s"), std::string::npos) << why;
  EXPECT_LT(seconds(start), 10.0);
}

TEST(ContainedRead, AReaderThatCrashesOrThrowsLeavesThisProcessStanding) {
  const Reader crashes([](const model::Progress&) {
    std::raise(SIGSEGV);
    return anim::Scene{};
  });
  const std::string why = refusal(crashes, {});
  EXPECT_NE(why.find("the reader crashed on it"), std::string::npos) << why;
  const Reader throws([](const model::Progress&) -> anim::Scene {
    throw anim::Error("hostile.test: accessor 3 is out of range");
  });
  EXPECT_EQ(refusal(throws, {}), "hostile.test: accessor 3 is out of range");
}

TEST(ContainedRead, CancelEndsTheReaderAtOnce) {
  const Reader slow([](const model::Progress& progress) {
    for (int k = 0;; ++k) {
      (void)progress(0.01 * (k % 100), "reading");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return anim::Scene{};
  });
  std::vector<std::string> notes;
  const auto start = std::chrono::steady_clock::now();
  bool sawStage = false;
  EXPECT_THROW((void)plugin::readContained(slow, "slow.test", notes,
                                           [&](double, const char* stage) {
                                             sawStage = sawStage || std::string(stage) == "reading";
                                             return seconds(start) < 0.5;
                                           }),
               model::Cancelled);
  EXPECT_LT(seconds(start), 5.0);
  EXPECT_TRUE(sawStage);
  EXPECT_TRUE(notes.empty());  // nothing of a cancelled read is kept
}
