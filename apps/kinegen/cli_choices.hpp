// An option whose value is one of an enum's words (codegen/enum_words.hpp):
// CLI11's check from the one table, so that the help, the check and the
// library's from_string cannot drift apart.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "kinegen/codegen/enum_words.hpp"

namespace kinegen::cli {

template <class E, std::size_t N>
CLI::IsMember one_of(const EnumWords<E, N>& words) {
  std::vector<std::string> list;
  for (const auto& [e, w] : words) list.emplace_back(w);
  return CLI::IsMember(list);
}

}  // namespace kinegen::cli
