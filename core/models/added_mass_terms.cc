#include "core/models/added_mass_terms.h"

#include <sstream>

#include "core/models/error.h"

namespace drogue::core::models {

std::string AddedMassTermsName(const AddedMassTerms& terms) {
  if (terms == AddedMassTerms{}) return "listing";
  if (terms.coupling && terms.density_rate && terms.exact_inertia_rates) return "complete";
  std::string name;
  const auto add = [&](bool on, const char* part) {
    if (!on) return;
    if (!name.empty()) name += ',';
    name += part;
  };
  add(terms.coupling, "coupling");
  add(terms.density_rate, "density-rate");
  add(terms.exact_inertia_rates, "inertia-rates");
  return name;
}

AddedMassTerms AddedMassTermsFromName(const std::string& name) {
  AddedMassTerms terms;
  if (name == "listing") return terms;
  if (name == "complete") return AddedMassTerms{true, true, true};
  std::istringstream parts(name);
  std::string part;
  int count = 0;
  while (std::getline(parts, part, ',')) {
    ++count;
    if (part == "coupling") {
      terms.coupling = true;
    } else if (part == "density-rate") {
      terms.density_rate = true;
    } else if (part == "inertia-rates") {
      terms.exact_inertia_rates = true;
    } else {
      throw InputError("added-mass terms '" + name + "': '" + part +
                       "' is none of listing, complete, coupling, density-rate, "
                       "inertia-rates (a comma-separated set of the last three)");
    }
  }
  if (count == 0) {
    throw InputError("added-mass terms '': expected listing, complete or a set of coupling, "
                     "density-rate, inertia-rates");
  }
  return terms;
}

}  // namespace drogue::core::models
