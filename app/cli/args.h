#pragma once
// A small, strict command-line reader for polyp-cli: positional words and --options.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace polyp::cli {

class Args {
 public:
  /// `flags` take no value; every other --name takes the next word.
  Args(int argc, char** argv, int first, const std::vector<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string required(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  long long integer(const std::string& name, long long fallback, long long lo, long long hi) const;
  /// Throws when an option was given that the command does not know.
  void allow(const std::vector<std::string>& names) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> flags_;
};

/// The items of a comma-separated list ("a,b,c"; an empty item stays an empty string).
std::vector<std::string> commaList(const std::string& list);

}  // namespace polyp::cli
