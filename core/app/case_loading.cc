#include "core/app/case_loading.h"

#include "core/io/read_case.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

namespace drogue::core::app {

std::vector<Case> LoadCases(const std::string& path, bool allow_any_table_path) {
  io::TomlReadOptions options;
  options.allow_any_table_path = allow_any_table_path;
  return io::ReadCases(path, options);
}

Case LoadCase(const std::string& path, int index, bool allow_any_table_path) {
  return PickCase(LoadCases(path, allow_any_table_path), path, index);
}

Case PickCase(const std::vector<Case>& cases, const std::string& path, int index) {
  if (index < 1 || static_cast<std::size_t>(index) > cases.size()) {
    throw InputError(path + ": case " + std::to_string(index) + " requested, the file has " +
                     std::to_string(cases.size()));
  }
  return cases[static_cast<std::size_t>(index - 1)];
}

std::vector<Case> LoadComparedCases(const std::string& path, bool allow_any_table_path,
                                    std::string* note) {
  note->clear();
  if (!io::IsSequenceCaseFile(path)) return LoadCases(path, allow_any_table_path);
  io::TomlReadOptions options;
  options.allow_any_table_path = allow_any_table_path;
  const io::SequenceCaseFile file = io::ReadSequenceFile(path, options);
  if (!file.case_1974) {
    throw InputError(path + ": is a sequence case without a 1974 pair ([case_1974] and the "
                     "law_1974 bodies; docs/multibody-case.md): drogue compare runs both "
                     "formulations, and the legacy one is the 1974 forebody-decelerator pair "
                     "only; `drogue run` runs it");
  }
  const sequence::SequenceCase& s = file.sequence;
  std::string left;
  for (const multibody::Node& n : s.initial.nodes) {
    if (s.initial.case_1974->forebody == &n - s.initial.nodes.data() ||
        s.initial.case_1974->decelerator == &n - s.initial.nodes.data()) {
      continue;
    }
    left += (left.empty() ? "" : ", ") + ("body " + n.name);
  }
  for (const multibody::Link& l : s.initial.links) {
    if (l.law.form != multibody::LinkLaw::Form::kCase1974) left += (left.empty() ? "" : ", ") + ("link " + l.name);
  }
  for (const multibody::Riser& r : s.initial_risers) left += (left.empty() ? "" : ", ") + ("riser " + r.name);
  for (const sequence::Event& e : s.events) left += (left.empty() ? "" : ", ") + ("event " + e.name);
  if (!left.empty()) {
    *note = path + ": comparing its 1974 pair only (the law_1974 bodies and tether); not in the "
            "comparison, as the legacy formulation has no such parts: " + left;
  }
  return {*file.case_1974};
}

void RefuseSequenceCase(const std::string& path, const std::string& why) {
  if (io::IsSequenceCaseFile(path)) {
    throw InputError(path + ": is a sequence case (bodies, links and events; " +
                     "docs/multibody-case.md): " + why + "; `drogue run` runs it");
  }
}

}  // namespace drogue::core::app
