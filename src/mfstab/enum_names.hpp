// The names of an enum's values, written once beside the enum as a table, and the one parser and
// printer every front end uses (scene files, command line, Python keywords, sidecars).
//
// Beside the enum (found by argument-dependent lookup):
//   enum class KernelFrame { lagrangian, eulerian };
//   constexpr std::array<EnumName<KernelFrame>, 2> names_of(KernelFrame) {
//     return {{{KernelFrame::lagrangian, "lagrangian"}, {KernelFrame::eulerian, "eulerian"}}};
//   }
// Then:
//   to_string(KernelFrame::eulerian)                 ->  "eulerian"
//   parse_enum<KernelFrame>("eulerain", "--kernel")  ->  InvalidInput
//       "--kernel = 'eulerain': allowed are lagrangian, eulerian"
#pragma once

#include "mfstab/types.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace mfstab {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
  std::string_view note = {}; // shown after the name in the allowed list: "triangles (2D)"
};

/// Whether E has a name table names_of(E).
template <class E, class = void>
struct has_enum_names : std::false_type {};
template <class E>
struct has_enum_names<E, std::void_t<decltype(names_of(E{}))>> : std::true_type {};

/// The name of a value, as the user writes it.
template <class E, class = std::enable_if_t<has_enum_names<E>::value>>
std::string to_string(E value) {
  for (const EnumName<E>& n : names_of(E{}))
    if (n.value == value) return std::string(n.name);
  return "?";
}

/// Every value of E, in the table's order.
template <class E>
constexpr auto all_values() {
  constexpr auto table = names_of(E{});
  std::array<E, table.size()> values{};
  for (std::size_t i = 0; i < table.size(); ++i)
    values[i] = table[i].value;
  return values;
}

/// Every name of E, in the table's order, separated by ", ".
template <class E>
std::string allowed_names() {
  std::string s;
  for (const EnumName<E>& n : names_of(E{})) {
    s += (s.empty() ? "" : ", ") + std::string(n.name);
    if (!n.note.empty()) s += " (" + std::string(n.note) + ")";
  }
  return s;
}

/// The value named `text`, if any.
template <class E>
std::optional<E> find_enum(std::string_view text) {
  for (const EnumName<E>& n : names_of(E{}))
    if (n.name == text) return n.value;
  return std::nullopt;
}

/// The value named `text`; throws InvalidInput "<where> = '<text>': allowed are a, b, c", with
/// `where` the option as the user wrote it ("--kernel", "scene.toml: discretisation.kernel").
template <class E>
E parse_enum(std::string_view text, const std::string& where) {
  if (const std::optional<E> v = find_enum<E>(text)) return *v;
  throw InvalidInput(where + " = '" + std::string(text) + "': allowed are " + allowed_names<E>());
}

} // namespace mfstab
