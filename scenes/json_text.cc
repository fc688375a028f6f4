// Bounded JSON text for error messages.
#include "scenes/json_text.h"

namespace supportbench {
namespace {

// Deeper containers are shown as [...] / {...}: more levels than fit in any message.
constexpr int kMaxDepth = 100;

// Appends `value` as compact JSON (as dump() writes it) until `out` holds more than
// `max_chars` characters; containers past kMaxDepth levels are elided.
void Append(const nlohmann::json& value, std::size_t max_chars, int depth, std::string& out) {
  if (!value.is_array() && !value.is_object()) {
    out += value.dump();
    return;
  }
  const bool array = value.is_array();
  if (depth >= kMaxDepth) {
    out += array ? "[...]" : "{...}";
    return;
  }
  out += array ? '[' : '{';
  bool first = true;
  for (auto it = value.begin(); it != value.end() && out.size() <= max_chars; ++it) {
    if (!first) out += ',';
    first = false;
    if (!array) out += nlohmann::json(it.key()).dump() + ':';
    Append(*it, max_chars, depth + 1, out);
  }
  out += array ? ']' : '}';
}

}  // namespace

std::string ShownJson(const nlohmann::json& value, std::size_t max_chars) {
  std::string text;
  Append(value, max_chars, 0, text);
  if (text.size() > max_chars) text = text.substr(0, max_chars) + "...";
  return text;
}

}  // namespace supportbench
