#pragma once
/// @file
/// A screen in front of the TOML library. Debian's toml++ 3.3.0 asserts on the two bytes
/// "[\0" and reaches TOML_UNREACHABLE (undefined behaviour) on a bare character in
/// U+00A1–U+0499 such as "И" (upstream issues #190, #295). Text that passes this screen
/// cannot reach either: it has no NUL or other control byte but tab, LF and CR, is valid
/// UTF-8, and has non-ASCII characters only inside strings and comments, where TOML allows
/// them (a bare key is ASCII in TOML 1.0, so nothing valid is refused). Two more toml++
/// assertions found by the fuzzers are kept out the same way: a table header's "[" not
/// followed by a key ("[+"), and a "}" that closes no inline table ("a = [1, }2]").

#include <string>
#include <string_view>

namespace drogue::core::io {

/// Throws InputError "SOURCE: line L, column C: …" at the first byte the screen refuses.
/// Columns count bytes from 1.
void ScreenTomlText(std::string_view text, const std::string& source);

}  // namespace drogue::core::io
