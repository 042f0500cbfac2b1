#include "formulations/FormulationFactory.h"

#include "formulations/MuscleGeometryCheck.h"
#include "formulations/natural/NaturalFormulation.h"
#include "formulations/simbody/SimbodyFormulation.h"

#include <stdexcept>

namespace fsim::formulations {

std::vector<std::string> availableFormulations() { return {"natural", "simbody"}; }

std::unique_ptr<Formulation> makeFormulation(const model::ModelDescription& desc, const std::string& name) {
    if (name != "natural" && name != "simbody")
        throw std::invalid_argument("unknown formulation '" + name + "' (known: natural, simbody)");
    // The muscle geometry is checked on the natural formulation, whose kinematics never refuse a
    // configuration: a Simbody system's plugin would refuse the same muscle at its first realize,
    // without the model file's name and line.
    // A model only the Simbody formulation expresses (natural::checkNaturalSupport throws
    // NotSupported) is checked on the Simbody formulation itself.
    std::unique_ptr<Formulation> natural;
    try {
        natural = makeNaturalFormulation(desc);
    } catch (const NotSupported&) {
        if (name == "natural") throw;
        return makeCheckedSimbodyFormulation(desc);
    }
    checkTendonSlackLengths(*natural);
    if (name == "natural") return natural;
    return makeSimbodyFormulation(desc);
}

}  // namespace fsim::formulations
