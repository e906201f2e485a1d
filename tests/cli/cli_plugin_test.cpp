// Plugins from outside: the built-in ones are listed and used; the example CSV exporter is found
// in a plugin folder and writes what polyp-cli pose says; a plugin built for another API version
// is refused with the reason.

#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {
std::string with(const char* folder) {
  return std::string("POLYP_PLUGIN_PATH=") + folder + " ";
}
}  // namespace

TEST_F(Cli, BuiltInPluginsAreListedAndLoaded) {
  const Result r = run("plugins");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("loaded   glTF [exporter, importer] built-in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("loaded   Mesh files [exporter, importer] built-in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("loaded   Assimp [importer] built-in"), std::string::npos) << r.out;
}

TEST_F(Cli, TheExamplePluginIsFoundAndWritesTheJointTracks) {
  ASSERT_EQ(run("demo anemone --animated --tentacles 2 -o " + path("a.polyp").string()).code, 0);
  // Without its folder there is no .csv exporter, and the message lists what there is.
  const Result missing = run("export " + path("a.polyp").string() + " -o " + path("t.csv").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("no exporter for '.csv'"), std::string::npos) << missing.err;
  const Result list = run("plugins --load " + std::string(POLYP_EXAMPLE_PLUGINS));
  EXPECT_NE(list.out.find("loaded   CSV joint tracks [exporter]"), std::string::npos) << list.out;
  const fs::path csv = path("t.csv");
  const std::string cmd = with(POLYP_EXAMPLE_PLUGINS) + POLYP_CLI + " export " + path("a.polyp").string() +
                          " -o " + csv.string() + " --frames 0:3 --fps 2 2>" + path("err.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(path("err.txt"));
  std::istringstream lines(slurp(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "time,joint,x,y,z");
  int rows = 0;
  std::map<std::string, std::vector<double>> atOne;  // t = 1 s (frame 2 at 2 fps)
  while (std::getline(lines, line)) {
    ++rows;
    std::istringstream cells(line);
    std::string t, joint, x, y, z;
    std::getline(cells, t, ',');
    std::getline(cells, joint, ',');
    std::getline(cells, x, ',');
    std::getline(cells, y, ',');
    std::getline(cells, z, ',');
    if (t == "1") atOne[joint] = {std::stod(x), std::stod(y), std::stod(z)};
  }
  EXPECT_EQ(rows, 4 * 3 * 21);  // 4 frames × 3 parts × 21 joints
  const Json pose = Json::parse(run("pose " + path("a.polyp").string() + " --json --time 1").out);
  const Json& tip = part(pose, "tentacle_1")["joints"][20];
  const auto& mine = atOne.at("tentacle_1_j20");
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(mine[static_cast<std::size_t>(a)], tip[a].get<double>(), 1e-3);
}

TEST_F(Cli, APluginForAnotherApiVersionIsRefusedWithTheReason) {
  const Result r = run("plugins --load " + std::string(POLYP_WRONG_API_PLUGINS));
  ASSERT_EQ(r.code, 0) << r.err;  // refused, listed, and nothing of it ran (its constructor aborts)
  EXPECT_NE(r.out.find("REFUSED  Old exporter [exporter]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("built for Polyp plugin API 0; this Polyp speaks API 2"), std::string::npos) << r.out;
}

// A secondary-motion model from a plugin: with its folder on POLYP_PLUGIN_PATH, a part can use it
// (`set … model=delayed`) and it bakes (the pose changes); without the plugin the project still
// loads, plays with velocity skinning, and saving keeps the model's name.
TEST_F(Cli, APluginSecondaryModelIsUsedAndKeptWhenMissing) {
  ASSERT_EQ(run("demo anemone --animated --tentacles 2 -o " + path("a.polyp").string()).code, 0);
  const std::string plugged = with(POLYP_EXAMPLE_PLUGINS) + POLYP_CLI;
  const std::string set = plugged + " set " + path("a.polyp").string() +
                          " --part tentacle_0 model=delayed -o " + path("d.polyp").string() + " 2>" +
                          path("err.txt").string();
  ASSERT_EQ(std::system(set.c_str()), 0) << slurp(path("err.txt"));
  EXPECT_NE(slurp(path("d.polyp")).find("\"model\": \"delayed\""), std::string::npos);
  const auto tipAt = [&](const std::string& prefix, const std::string& file, double t) {
    const std::string cmd = prefix + " pose " + path(file).string() + " --json --time " + std::to_string(t) +
                            " >" + path("pose.json").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return part(Json::parse(slurp(path("pose.json"))), "tentacle_0")["joints"][20];
  };
  const std::string plain = POLYP_CLI;
  const Json original = tipAt(plain, "a.polyp", 1.0), delayed = tipAt(plugged, "d.polyp", 1.0);
  const auto d = sub(original, delayed);
  EXPECT_GT(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0);  // the bake moved the tip
  // Without the plugin: loads, plays as velocity skinning (the tip where the original's is), keeps the name.
  const Json fallback = tipAt(plain, "d.polyp", 1.0);
  const auto f = sub(original, fallback);
  EXPECT_LT(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), 1e-9);
  ASSERT_EQ(run("loop " + path("d.polyp").string() + " --length 6 -o " + path("e.polyp").string()).code, 0);
  EXPECT_NE(slurp(path("e.polyp")).find("\"model\": \"delayed\""), std::string::npos);
  // An unknown model name is refused with the list of models there are.
  const Result bad = run("set " + path("a.polyp").string() + " --part tentacle_0 model=jelly -o " +
                         path("x.polyp").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("model expects one of velocity_skinning, mass_spring"), std::string::npos)
      << bad.err;
}
