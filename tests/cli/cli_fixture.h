#pragma once
// The polyp-cli test fixture: runs the real binary in a scratch directory per test.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace polyp_cli_test {

struct Result {
  int code;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("polyp_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = std::string(POLYP_CLI) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  fs::path path(const std::string& name) const { return dir_ / name; }
  /// The demo anemone (a.polyp) with a short sweep (s.json) drawn on tentacle_0, saved as `out`.
  bool demoWithStroke(const std::string& out) {
    write(
        "s.json",
        R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 22, 0], [300, 6, 21, 0], [600, 12, 19, 2]]})");
    return run("demo anemone -o " + path("a.polyp").string()).code == 0 &&
           run("stroke " + path("a.polyp").string() + " --part tentacle_0 --effector 15 --input " +
               path("s.json").string() + " -o " + path(out).string())
                   .code == 0;
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  fs::path dir_;
};

inline double angle(const std::vector<double>& a, const std::vector<double>& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot);
}

inline std::vector<double> sub(const Json& a, const Json& b) {
  return {a[0].get<double>() - b[0].get<double>(), a[1].get<double>() - b[1].get<double>(),
          a[2].get<double>() - b[2].get<double>()};
}

inline const Json& part(const Json& pose, const std::string& name) {
  for (const auto& p : pose["parts"]) {
    if (p["name"] == name) return p;
  }
  throw std::runtime_error("no part " + name);
}

/// The layers of a part in `info --json` of that kind ("bend", "wave", "per-joint", "clip"…).
inline std::vector<Json> layers(const Json& part, const std::string& kind) {
  std::vector<Json> out;
  for (const auto& l : part["layers"])
    if (l["kind"] == kind) out.push_back(l);
  return out;
}

}  // namespace polyp_cli_test
