#include "tools/drogue/exit_codes.h"

#include <exception>
#include <iostream>
#include <new>

#include "core/models/error.h"

namespace drogue::tools {

int ReportFailure(std::string_view command) noexcept {
  const auto say = [&](std::string_view what, const char* message) {
    try {
      std::cerr << command << ": " << what << message << '\n';
    } catch (...) {  // stderr itself failed: nothing left to tell
    }
  };
  try {
    throw;
  } catch (const core::models::InputError& e) {
    say("", e.what());
    return kExitInput;
  } catch (const core::models::RunError& e) {
    say("", e.what());
    return kExitRun;
  } catch (const core::models::OutputError& e) {
    say("", e.what());
    return kExitOutput;
  } catch (const std::bad_alloc&) {
    say("out of memory", "");
    return kExitInternal;
  } catch (const std::exception& e) {
    say("internal error: ", e.what());
    return kExitInternal;
  } catch (...) {
    say("internal error: unknown exception", "");
    return kExitInternal;
  }
}

}  // namespace drogue::tools
