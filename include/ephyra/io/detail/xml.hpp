// XML text helpers shared by the VTK and SVG writers: escaping of the five characters
// XML 1.0 (Sec. 2.4, 4.6) reserves in text and attribute values.
#pragma once

#include <string>
#include <string_view>

namespace ephyra::io::detail {

/// Escapes the five XML special characters for attribute values and text.
inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace ephyra::io::detail
