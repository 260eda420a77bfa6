#include "tools/drogue/option_checks.h"

#include <string>

#include "core/app/option_checks.h"

namespace drogue::tools {
namespace {

/// A validator that reads the option's text as a double and applies `ok`.
template <class Predicate>
CLI::Validator NumberCheck(const std::string& description, Predicate ok) {
  return CLI::Validator(
      [description, ok](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "'" + text + "' is not a number";
        if (!ok(value)) return "'" + text + "' is not " + description;
        return {};
      },
      description);
}

}  // namespace

const CLI::Validator& FiniteNumber() {
  static const CLI::Validator v =
      NumberCheck("a finite number", core::app::IsFiniteNumber);
  return v;
}

const CLI::Validator& PositiveFinite() {
  static const CLI::Validator v =
      NumberCheck("a positive finite number", core::app::IsPositiveFinite);
  return v;
}

const CLI::Validator& NonNegativeFinite() {
  static const CLI::Validator v = NumberCheck("a non-negative finite number", core::app::IsNonNegativeFinite);
  return v;
}

void AddWorkLimitOptions(CLI::App* sub, core::models::WorkLimits* limits) {
  const CLI::Validator in_range =
      NumberCheck(core::app::WorkLimitDescription(), core::app::IsWorkLimit);
  sub->add_option("--max-steps", limits->max_steps,
                  "Most integration steps a run may take (a case needing more is refused)")
      ->check(in_range)
      ->capture_default_str();
  sub->add_option("--max-rows", limits->max_rows,
                  "Most output rows a run may write (a case needing more is refused)")
      ->check(in_range)
      ->capture_default_str();
  sub->add_option("--max-work", limits->max_work,
                  "Most state-steps (steps x state size) a sequence run may take (a case "
                  "estimated to need more is refused)")
      ->check(in_range)
      ->capture_default_str();
}

}  // namespace drogue::tools
