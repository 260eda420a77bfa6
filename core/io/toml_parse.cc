#include "core/io/toml_parse.h"

#include "core/io/toml_screen.h"
#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {

toml::table ParseScreenedToml(std::string_view text, const std::string& source) {
  ScreenTomlText(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError((source.empty() ? "" : source + ": ") + "TOML syntax error at line " +
                     std::to_string(e.source().begin.line) + ", column " +
                     std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
}

}  // namespace drogue::core::io
