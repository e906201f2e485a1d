#include "args.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "polyp/anim/message.h"
#include "polyp/anim/types.h"

namespace polyp::cli {

using anim::Error;
using anim::message;

Args::Args(int argc, char** argv, int first, const std::vector<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    std::string word = argv[i];
    if (word.size() > 1 && word[0] == '-' && !(word[1] >= '0' && word[1] <= '9') && word[1] != '.') {
      const std::string name = word.substr(word.find_first_not_of('-'));
      if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
        flags_.push_back(name);
      } else if (i + 1 < argc) {
        values_[name] = argv[++i];
      } else {
        throw Error(message("option ", word, " needs a value"));
      }
    } else {
      positional_.push_back(word);
    }
  }
}

bool Args::flag(const std::string& name) const {
  return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(const std::string& name) const {
  auto v = value(name);
  if (!v) throw Error(message("missing option --", name));
  return *v;
}

double Args::number(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  double x = 0.0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || end != v->data() + v->size() || !std::isfinite(x)) {
    throw Error(message("--", name, " expects a finite number, got \"", *v, "\""));
  }
  return x;
}

long long Args::integer(const std::string& name, long long fallback, long long lo, long long hi) const {
  const auto v = value(name);
  if (!v) return fallback;
  long long x = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || end != v->data() + v->size() || x < lo || x > hi) {
    throw Error(message("--", name, " expects an integer in ", lo, "..", hi, ", got \"", *v, "\""));
  }
  return x;
}

void Args::allow(const std::vector<std::string>& names) const {
  auto known = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  for (const auto& [name, v] : values_) {
    if (!known(name)) throw Error(message("unknown option --", name));
  }
  for (const auto& name : flags_) {
    if (!known(name)) throw Error(message("unknown option --", name));
  }
}

std::vector<std::string> commaList(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

}  // namespace polyp::cli
