#pragma once
// Base64 (RFC 4648) for the binary arrays of project files.

#include <string>
#include <string_view>

namespace polyp::model {

std::string encodeBase64(std::string_view bytes);
/// Throws Error on a character outside the alphabet or a bad length.
std::string decodeBase64(std::string_view text);

}  // namespace polyp::model
