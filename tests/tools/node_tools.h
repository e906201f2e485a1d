#pragma once
// The tests' outside referees: run with Node.js from build/npm (make deps), the Khronos glTF
// validator (validate_gltf.js) and three.js playing a file (three_pose.mjs); and any command.

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace polyp_test {

/// Runs a shell command: its exit status and what it printed on stdout.
inline std::pair<int, std::string> runCommand(const std::string& cmd) {
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {-1, "could not run " + cmd};
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  return {pclose(pipe), out};
}

/// Runs `node SCRIPT ARGS...` with the project's node modules; its exit status and its output
/// (stdout; stderr too when `withErrors`).
inline std::pair<int, std::string> runNode(const std::string& script, const std::vector<std::string>& args,
                                           bool withErrors = true) {
  std::string cmd = std::string("POLYP_NODE_MODULES=") + POLYP_NODE_MODULES +
                    " NODE_PATH=" + POLYP_NODE_MODULES + " node " + script;
  for (const auto& a : args) cmd += " '" + a + "'";
  if (withErrors) cmd += " 2>&1";
  return runCommand(cmd);
}

/// The validator's issues for one file (numErrors, numWarnings, messages), or {"failed": why}.
inline nlohmann::json validateGltf(const std::filesystem::path& file) {
  const auto [status, out] = runNode(POLYP_VALIDATE_GLTF, {file.string()}, false);
  if (status != 0) return {{"failed", out}};
  return nlohmann::json::parse(out);
}

/// three.js's bones and vertices at the given times after the clip's first key (three_pose.mjs),
/// or {"failed": why}.
inline nlohmann::json threePose(const std::filesystem::path& file, const std::vector<double>& times) {
  std::string list;
  for (const double t : times) {
    if (!list.empty()) list += ',';
    list += std::to_string(t);
  }
  const auto [status, out] = runNode(POLYP_THREE_POSE, {file.string(), list});
  if (status != 0) return {{"failed", out}};
  return nlohmann::json::parse(out);
}

}  // namespace polyp_test
