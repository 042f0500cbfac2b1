#include "validation/FormulationFactory.h"

#include <stdexcept>

namespace fsim::validation {

std::vector<std::string> availableFormulations() {
    std::vector<std::string> names;
#ifdef FSIM_HAVE_NATURAL_FORMULATION
    names.push_back("natural");
#endif
#ifdef FSIM_HAVE_SIMBODY_FORMULATION
    names.push_back("simbody");
#endif
    return names;
}

std::unique_ptr<Formulation> makeFormulation(const model::ModelDescription& desc, const std::string& name) {
    if (name != "natural" && name != "simbody")
        throw std::invalid_argument("unknown formulation '" + name + "' (known: natural, simbody)");
#ifdef FSIM_HAVE_NATURAL_FORMULATION
    if (name == "natural") return makeNaturalFormulation(desc);
#endif
#ifdef FSIM_HAVE_SIMBODY_FORMULATION
    if (name == "simbody") return makeSimbodyFormulation(desc);
#endif
    throw std::runtime_error("formulation '" + name + "' is not part of this build");
}

}  // namespace fsim::validation
