#pragma once
/// UTF-8 validity: what a scenario's text must be, since names end up in
/// solution.json and JSON is UTF-8.

#include <cstddef>
#include <string>
#include <string_view>

namespace kleg {

/// The offset of the first byte that does not belong to a well-formed UTF-8
/// sequence (overlong forms, surrogates and code points above U+10FFFF are
/// not), or std::string_view::npos when `text` is valid.
std::size_t invalidUtf8(std::string_view text);

/// `text` with every byte that is not valid UTF-8 replaced by '?', for messages.
std::string printableUtf8(std::string_view text);

}  // namespace kleg
