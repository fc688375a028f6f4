// Text escaped for XML: HTML and SVG text and attribute values alike.
#pragma once

#include <string>

namespace supportbench {

// Escapes & < > " (the characters that end text or a double-quoted attribute).
inline std::string XmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace supportbench
