#pragma once
/// @file
/// The one way drogue's readers hand text to toml++ (the TOML case and the sweep spec): the
/// screen first (core/io/toml_screen.h), so that toml++'s known defects cannot be reached,
/// then the parse, its error turned into an InputError naming line and column. Private to
/// drogue_io (toml++ is a private dependency): only its .cc files include this header.

#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace drogue::core::io {

/// The TOML table `text` holds. Throws InputError "SOURCE: line L, column C: …" for a byte
/// the screen refuses, "SOURCE: TOML syntax error at line L, column C: …" for a parse error.
toml::table ParseScreenedToml(std::string_view text, const std::string& source);

}  // namespace drogue::core::io
