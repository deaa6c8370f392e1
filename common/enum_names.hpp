#pragma once
// One facility for the names of enums, as options, files and outputs spell them. Each enum
// declares beside it `constexpr std::array<std::string_view, N> enum_names(E)`, its names in enum
// order; argument-dependent lookup finds it, and these read it: a name, the enum a name spells,
// every name, and the enum or an error naming the accepted names.

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/common/input_error.hpp"
#include "syncopt/common/text.hpp"

namespace syncopt::common {

/// The name of `e` ("engaged"); a string, so that it joins text as the old per-enum names did.
template <class E> std::string name_of(E e) { return std::string(enum_names(e).at(static_cast<std::size_t>(e))); }

/// The enum `name` spells, or nothing.
template <class E> constexpr std::optional<E> parse_choice(std::string_view name) {
  const auto names = enum_names(E{});
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

/// Every name, in enum order.
template <class E> std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (std::string_view n : enum_names(E{})) out.emplace_back(n);
  return out;
}

/// The enum `name` spells; else InputError of the option `what`: "'<name>': not one of 'a', 'b'".
template <class E> E choice_from(std::string_view what, std::string_view name) {
  if (const auto e = parse_choice<E>(name)) return *e;
  throw InputError(std::string(what), "not one of " + quoted_list(names_of<E>()), "'" + std::string(name) + "'");
}

} // namespace syncopt::common
