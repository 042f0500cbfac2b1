#include "formulations/IdaActuators.h"

#include "formulations/CostWeight.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsim::formulations {

IdaActuators::IdaActuators(const model::ModelDescription& desc, const IdaOptions& options) {
    const std::vector<CoordinateRef> layout = coordinateLayout(desc);
    for (const model::CoordinateActuator& a : desc.actuators) {
        Column c;
        c.name = a.name;
        c.joint = a.jointIndex;
        c.coordinate = a.coordinate;
        c.layoutIndex = findCoordinate(layout, a.jointIndex, a.coordinate);
        if (c.layoutIndex < 0)
            throw std::runtime_error("ida: actuator '" + a.name + "' names coordinate " + std::to_string(a.coordinate) +
                                     " of joint index " + std::to_string(a.jointIndex) +
                                     ", which the model does not have");
        c.optimalForce = a.optimalForce;
        c.lower = a.minControl;
        c.upper = a.maxControl;
        columns_.push_back(c);
    }
    exponent_ = activationCostExponent(options);
    weight_ = 1.0;
    if (!options.opensimStaticOptimization && options.cost == model::Cost::Sigma3) {
        double sigma = 0.0;
        for (const model::Muscle& m : desc.muscles) sigma = std::max(sigma, m.parameters.specificTension);
        if (!(sigma > 0)) sigma = MuscleParameters().specificTension;
        weight_ = std::pow(sigma, 3);
    }
}

bool IdaActuators::actuates(int joint, int coordinate) const {
    for (const Column& c : columns_)
        if (c.joint == joint && c.coordinate == coordinate) return true;
    return false;
}

void IdaActuators::setBounds(double* lower, double* upper, double* weights, int first) const {
    for (int k = 0; k < size(); ++k) {
        lower[first + k] = columns_[static_cast<std::size_t>(k)].lower;
        upper[first + k] = columns_[static_cast<std::size_t>(k)].upper;
        weights[first + k] = weight_;
    }
}

void IdaActuators::setExponents(std::vector<double>& exponents, int first) const {
    for (int k = 0; k < size(); ++k) exponents[static_cast<std::size_t>(first + k)] = exponent_;
}

void IdaActuators::appendSamples(const double* x, int first, IdaFrame& frame) const {
    for (int k = 0; k < size(); ++k) {
        ActuatorSample s;
        s.control = x[first + k];
        s.force = columns_[static_cast<std::size_t>(k)].optimalForce * s.control;
        frame.actuators.push_back(s);
    }
}

}  // namespace fsim::formulations
