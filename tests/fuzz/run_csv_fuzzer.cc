// libFuzzer harness for the run-CSV reader of `drogue view` (core/io/run_table.h) and what
// the view makes of an accepted run (tools/drogue/view_data.h, the page's embedded JSON,
// tools/drogue/view_page.h). One input holds both files: the CSV, then a line "@units",
// then the units file (without that line the units file is empty). Properties: the reader
// accepts the texts or throws core::InputError (no crash, no undefined behaviour under the
// sanitizers); an accepted table has a unit per column and as many values per column as
// rows; the view's JSON of it is made or refused with InputError, and its page form dumps
// without an exception (no json type_error 316 on a byte that is not UTF-8), holds no '<',
// '>' or '&' (nothing in it can end or change the page's <script> element) and parses back.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/io/run_table.h"
#include "core/models/error.h"
#include "tests/fuzz/fuzz_check.h"
#include "tools/drogue/view_data.h"
#include "tools/drogue/view_page.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace drogue;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kMarker = "\n@units\n";
  const std::size_t at = input.find(kMarker);
  const std::string_view csv = input.substr(0, at);
  const std::string_view units =
      at == std::string_view::npos ? std::string_view() : input.substr(at + kMarker.size());
  core::io::RunTable run;
  try {
    run = core::io::ParseRunTable(csv, units, "fuzz.csv", "fuzz.csv.units");
  } catch (const core::models::InputError&) {
    return 0;  // refused: the expected outcome for most inputs
  }
  fuzz::Require(run.rows() > 0, "an accepted run has no row");
  fuzz::Require(run.units.size() == run.names.size(), "an accepted run lacks a unit");
  fuzz::Require(std::all_of(run.columns.begin(), run.columns.end(),
                            [&](const auto& c) { return c.size() == run.rows(); }),
                "an accepted run's columns differ in length");
  nlohmann::json view;
  try {
    view = {{"title", "fuzz.csv"},
            {"runs", {tools::ViewRunJson(run, tools::DefaultGeometry(run), "fuzz")}}};
  } catch (const core::models::InputError&) {
    return 0;  // a column the view needs is absent
  }
  const std::string page_json = tools::ScriptSafeJson(view);  // throws nothing
  fuzz::Require(page_json.find_first_of("<>&") == std::string::npos,
                "the page's JSON holds a character that HTML reads");
  fuzz::Require(!nlohmann::json::parse(page_json, nullptr, false).is_discarded(),
                "the page's JSON does not parse back");
  return 0;
}
