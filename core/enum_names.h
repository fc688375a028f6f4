// One table per closed enum gives both directions, the name of a value and the value of a
// name, so the two can never drift apart:
//
//   inline constexpr EnumNames<GtMode, 3> kGtModeNames{
//       "ground truth mode",
//       {{{GtMode::kDirect, "direct"}, {GtMode::kReduced, "reduced"}, {GtMode::kClosure,
//       "closure"}}}};
//   kGtModeNames.Name(GtMode::kReduced);  // "reduced"
//   kGtModeNames.Parse("closure");        // GtMode::kClosure
//   kGtModeNames.Parse("exact");  // throws "unknown ground truth mode 'exact' (expected direct,
//                                 //          reduced or closure)"
//
// Names are matched exactly unless the table is made with kAnyCase.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace supportbench {

enum class NameCase { kExact, kAnyCase };

template <typename E, std::size_t N>
struct EnumNames {
  struct Entry {
    E value;
    const char* name;
  };

  const char* what;  // the kind of value, for messages ("ground truth mode")
  std::array<Entry, N> entries;
  NameCase name_case = NameCase::kExact;

  // The name of `value`. @pre value is one of the table's (every enumerator is listed; a
  // value cast from an out-of-range integer gets the first entry's name).
  constexpr const char* Name(E value) const {
    for (const Entry& e : entries) {
      if (e.value == value) return e.name;
    }
    return entries[0].name;
  }

  // The value named `text`, or nothing.
  std::optional<E> Find(std::string_view text) const {
    for (const Entry& e : entries) {
      if (Same(text, e.name)) return e.value;
    }
    return std::nullopt;
  }

  // The value named `text`. @throws std::invalid_argument "unknown WHAT 'TEXT' (expected a, b
  // or c)", TEXT cut to 40 characters.
  E Parse(std::string_view text) const {
    if (const std::optional<E> v = Find(text)) return *v;
    const std::string shown =
        text.size() > 40 ? std::string(text.substr(0, 40)) + "..." : std::string(text);
    throw std::invalid_argument("unknown " + std::string(what) + " '" + shown + "' (expected " +
                                Expected() + ")");
  }

  // "a, b or c": every name, in table order.
  std::string Expected() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) out += i + 1 == N ? " or " : ", ";
      out += entries[i].name;
    }
    return out;
  }

 private:
  bool Same(std::string_view text, std::string_view name) const {
    if (text.size() != name.size()) return false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      char a = text[i], b = name[i];
      if (name_case == NameCase::kAnyCase) {
        if (a >= 'A' && a <= 'Z') a = static_cast<char>(a - 'A' + 'a');
        if (b >= 'A' && b <= 'Z') b = static_cast<char>(b - 'A' + 'a');
      }
      if (a != b) return false;
    }
    return true;
  }
};

}  // namespace supportbench
