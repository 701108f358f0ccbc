// An enum's words both ways (Ceres' XToString / StringToX) from one table of
// (value, word) pairs, so that the two directions (and the list of the words a
// message or a help text gives) cannot drift apart. Every enum with words uses
// it: to_string(E) is word_of, e_from_string is value_of.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>

namespace kinegen {

template <class E, std::size_t N>
using EnumWords = std::array<std::pair<E, const char*>, N>;

// The value's word ("?" for a value not in the table).
template <class E, std::size_t N>
const char* word_of(const EnumWords<E, N>& words, E value) {
  for (const auto& [e, w] : words) {
    if (e == value) return w;
  }
  return "?";
}

// The word's value, or nothing for a word not in the table.
template <class E, std::size_t N>
std::optional<E> value_of(const EnumWords<E, N>& words, const std::string& word) {
  for (const auto& [e, w] : words) {
    if (word == w) return e;
  }
  return std::nullopt;
}

// Every word in the table's order, joined by `separator` ("ur, opw, dh"). Words that are "" are left out.
template <class E, std::size_t N>
std::string words_list(const EnumWords<E, N>& words, const char* separator = ", ") {
  std::string out;
  for (const auto& [e, w] : words) {
    if (*w == '\0') continue;
    if (!out.empty()) out += separator;
    out += w;
  }
  return out;
}

}  // namespace kinegen
