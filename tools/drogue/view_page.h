#pragma once
/// @file
/// The one self-contained HTML page of the viewer: tools/viewer/template.html with
/// three.js (tools/viewer/node_modules/three/build/three.module.min.js, the npm package
/// pinned in tools/viewer/package-lock.json), tools/viewer/viewer.js and the runs' JSON
/// inlined, read at run time from the viewer directory (DROGUE_VIEWER_DIR in the
/// environment, else the source tree's tools/viewer/ compiled in, as the plot scripts are).
/// The page loads nothing else: it works from file:// with no network.

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace drogue::tools {

/// The viewer's sources are not installed (no template, or three.js not installed by
/// `npm ci`): the viewer cannot be written, as plots cannot without matplotlib (exit 4).
struct ViewerMissingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// $DROGUE_VIEWER_DIR if set, else the compiled-in tools/viewer/ of the source tree.
std::string ViewerDir();

/// `data` as JSON text that can stand inside the page's <script> element: '<', '>', '&',
/// U+2028 and U+2029 written as \u escapes, so no string from a file ("</script>", "<!--")
/// can end or change the element; bytes that are not UTF-8 (a file name) become U+FFFD.
std::string ScriptSafeJson(const nlohmann::json& data);

/// The page for `data` ({"runs": [main, ghost?], "title": ...}). Throws ViewerMissingError
/// naming the missing file and how to install it.
std::string BuildViewHtml(const nlohmann::json& data);

/// Writes BuildViewHtml(data) to `path` (OutputError naming it on failure).
void WriteViewHtml(const nlohmann::json& data, const std::string& path);

}  // namespace drogue::tools
