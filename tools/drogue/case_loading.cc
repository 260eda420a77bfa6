#include "tools/drogue/case_loading.h"

namespace drogue::tools {

void AddTablePathFlag(CLI::App* sub, bool* flag) {
  sub->add_flag("--allow-any-table-path", *flag,
                "TOML case: accept table files named by absolute paths, outside the case's "
                "folder, or not regular files (the size limit stays)");
}

}  // namespace drogue::tools
