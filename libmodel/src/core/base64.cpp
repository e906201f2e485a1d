#include "core/base64.h"

#include <array>
#include <cstdint>

#include "polyp/anim/message.h"
#include "polyp/anim/types.h"

namespace polyp::model {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<int, 256> decodeTable() {
  std::array<int, 256> table{};
  table.fill(-1);
  for (int i = 0; i < 64; ++i) table[static_cast<unsigned char>(kAlphabet[i])] = i;
  return table;
}
}  // namespace

std::string encodeBase64(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t chunk = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(chunk >> 18) & 63];
    out += kAlphabet[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=';
  }
  return out;
}

std::string decodeBase64(std::string_view text) {
  static constexpr std::array<int, 256> table = decodeTable();
  if (text.size() % 4 != 0) {
    throw anim::Error(anim::message("base64 text has length ", text.size(), ", not a multiple of 4"));
  }
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t chunk = 0;
    int padding = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text[i + k];
      int value = table[static_cast<unsigned char>(c)];
      if (c == '=' && i + 4 == text.size() && k >= 2) {
        value = 0;
        ++padding;
      } else if (value < 0 || padding > 0) {
        throw anim::Error(anim::message("base64 text has a bad character at offset ", i + k));
      }
      chunk = (chunk << 6) | static_cast<std::uint32_t>(value);
    }
    out += static_cast<char>((chunk >> 16) & 255);
    if (padding < 2) out += static_cast<char>((chunk >> 8) & 255);
    if (padding < 1) out += static_cast<char>(chunk & 255);
  }
  return out;
}

}  // namespace polyp::model
