#pragma once
// Checked reading of parsed JSON: every failure names its place ("parts[3].joints[2]").

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "polyp/anim/message.h"
#include "polyp/anim/types.h"

namespace polyp::model::json_read {

using Json = nlohmann::json;

/// A value and the path that leads to it, for messages.
struct Node {
  const Json& value;
  std::string path;

  [[noreturn]] void fail(const std::string& what) const {
    throw anim::Error(path.empty() ? what : path + ": " + what);
  }
  Node operator[](const char* key) const {
    if (!value.is_object()) fail("expected an object");
    const auto it = value.find(key);
    if (it == value.end()) fail(anim::message("missing \"", key, "\""));
    return {*it, path.empty() ? std::string(key) : path + "." + key};
  }
  bool has(const char* key) const { return value.is_object() && value.contains(key); }
  Node item(std::size_t i) const { return {value[i], anim::message(path, "[", i, "]")}; }
  std::size_t size() const {
    if (!value.is_array()) fail("expected an array");
    return value.size();
  }
  double number() const {
    if (!value.is_number()) fail("expected a number");
    return value.get<double>();
  }
  double finite() const {
    const double x = number();
    if (!std::isfinite(x)) fail("expected a finite number");
    return x;
  }
  long long integer(long long lo, long long hi) const {
    if (!value.is_number_integer()) fail("expected an integer");
    const auto x = value.get<long long>();
    if (x < lo || x > hi) fail(anim::message("value ", x, " is out of range ", lo, "..", hi));
    return x;
  }
  bool boolean() const {
    if (!value.is_boolean()) fail("expected true or false");
    return value.get<bool>();
  }
  const std::string& string() const {
    if (!value.is_string()) fail("expected a string");
    return value.get_ref<const std::string&>();
  }
  /// An array of exactly n finite numbers.
  template <int N>
  Eigen::Matrix<double, N, 1> vector() const {
    if (!value.is_array() || value.size() != N) fail(anim::message("expected ", N, " numbers"));
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = item(static_cast<std::size_t>(i)).finite();
    return v;
  }
};

/// Parses JSON or throws Error: "<what> is not valid JSON (line 3, column 7: …)", with a hint
/// when the cause is a NaN, an infinity or an overflowing number.
inline Json parseJson(std::string_view bytes, const char* what) {
  try {
    return Json::parse(bytes);
  } catch (const Json::exception& e) {
    std::string detail = e.what();
    const auto at = detail.find("] ");  // drop the "[json.exception.parse_error.101] " tag
    if (at != std::string::npos) detail = detail.substr(at + 2);
    // The parser quotes the token it stopped in, which may be a whole line or a huge string.
    for (char& c : detail) c = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    if (detail.size() > 160) detail = detail.substr(0, 157) + "...";
    // The parser stops on the first letter of NaN or Infinity, or reports an overflowing number.
    const auto quote = detail.rfind('\'');
    const char stop = quote != std::string::npos && quote > 0 ? detail[quote - 1] : ' ';
    const bool nonFinite = detail.find("overflow") != std::string::npos || stop == 'N' || stop == 'I' ||
                           stop == 'n' || stop == 'i';
    throw anim::Error(anim::message(what, " is not valid JSON (", detail, ")",
                                    nonFinite ? ": NaN or infinite values are not allowed" : ""));
  }
}

}  // namespace polyp::model::json_read
