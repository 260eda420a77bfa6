#include "tools/drogue/view_page.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/io/output_paths.h"
#include "core/models/error.h"

#ifndef DROGUE_VIEWER_DIR
#define DROGUE_VIEWER_DIR "tools/viewer"
#endif

namespace drogue::tools {
namespace {

constexpr const char* kInstallHint =
    " (install it: scripts/install-deps.sh, or `npm ci` in tools/viewer/; or set "
    "DROGUE_VIEWER_DIR)";

std::string ReadViewerFile(const std::string& relative) {
  const std::string path = ViewerDir() + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ViewerMissingError("viewer file not found: " + path + kInstallHint);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void ReplaceAll(std::string* text, const std::string& from, const std::string& to) {
  for (std::size_t at = text->find(from); at != std::string::npos;
       at = text->find(from, at + to.size())) {
    text->replace(at, from.size(), to);
  }
}

/// Inside <script>…</script> the text must not close the element: "</" becomes "<\/", the
/// same string in JavaScript and in JSON.
std::string ScriptSafe(std::string text) {
  ReplaceAll(&text, "</", "<\\/");
  return text;
}

}  // namespace

std::string ScriptSafeJson(const nlohmann::json& data) {
  // replace: a file name that is not UTF-8 is shown with U+FFFD, not a type_error 316.
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    // Outside strings JSON has none of these, so each is a string's character, and the
    // \u escape is the same character to JSON.parse; the page's parser never sees "<!--",
    // "</script>" or "<script" in the data element.
    if (ch == '<') {
      out += "\\u003c";
    } else if (ch == '>') {
      out += "\\u003e";
    } else if (ch == '&') {
      out += "\\u0026";
    } else if (text.compare(i, 3, "\xE2\x80\xA8") == 0 || text.compare(i, 3, "\xE2\x80\xA9") == 0) {
      out += text[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";  // line terminators to old JS
      i += 2;
    } else {
      out += ch;
    }
  }
  return out;
}

namespace {

/// Replaces each marker of the template (each exactly once, else the template is broken) by
/// its value, all at once: a value may hold any text, a marker included.
std::string Fill(const std::string& page,
                 const std::vector<std::pair<std::string, std::string>>& values) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // (position in page, index in values)
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string& marker = values[i].first;
    const std::size_t pos = page.find(marker);
    if (pos == std::string::npos || page.find(marker, pos + 1) != std::string::npos) {
      throw ViewerMissingError("viewer template " + ViewerDir() + "/template.html must hold " +
                               marker + " once");
    }
    at.emplace_back(pos, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t from = 0;
  for (const auto& [pos, i] : at) {
    out.append(page, from, pos - from);
    out += values[i].second;
    from = pos + values[i].first.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

}  // namespace

std::string ViewerDir() {
  if (const char* env = std::getenv("DROGUE_VIEWER_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return DROGUE_VIEWER_DIR;
}

std::string BuildViewHtml(const nlohmann::json& data) {
  const std::string page = ReadViewerFile("template.html");
  const std::string three = ReadViewerFile("node_modules/three/build/three.module.min.js");
  const std::string viewer = ReadViewerFile("viewer.js");
  return Fill(page, {{"@@DROGUE_DATA@@", ScriptSafeJson(data)},
                    {"@@DROGUE_VIEWER_JS@@", ScriptSafe(viewer)},
                    {"@@DROGUE_THREE_JS@@", ScriptSafe(three)}});
}

void WriteViewHtml(const nlohmann::json& data, const std::string& path) {
  const std::string page = BuildViewHtml(data);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw core::models::OutputError(path + ": cannot be written");
  out << page;
  core::io::CheckWritten(out, path);
}

}  // namespace drogue::tools
