#pragma once
/// @file CostWeight.h
/// The weight of one muscle's term in the static-optimization cost, the same for both
/// formulations (the optimizer minimises sum_j w_j a_j^e, ida/StaticOptimizer.h).

#include "formulations/Formulation.h"
#include "model/ModelDescription.h"

#include <cmath>

namespace fsim::formulations {

/// w_j for a muscle whose contractile force at full activation is F = RC F^_CE [N] this frame:
///   sigma3:  w = (F / PCSA)^3 [Pa^3], so w a^3 is the stress cubed (paper Eq. 20);
///   a2, a3:  w = 1;
///   force_p: w = (F / F0)^p, dimensionless (F0 the maximum isometric force [N], p >= 1).
inline double costWeight(model::Cost cost, double F, double pcsa, double F0, double p) {
    switch (cost) {
        case model::Cost::Sigma3:
            return std::pow(F / pcsa, 3);
        case model::Cost::ForceP:
            return std::pow(F / F0, p);
        case model::Cost::A2:
        case model::Cost::A3:
            break;
    }
    return 1.0;
}

/// The exponent p of every activation's cost term: the cost's (sigma3, a3: 3; a2: 2; force_p:
/// cost_power), or activationExponent under OpenSim's static-optimization conventions.
inline double activationCostExponent(const IdaOptions& o) {
    if (o.opensimStaticOptimization) return o.activationExponent;
    switch (o.cost) {
        case model::Cost::Sigma3:
        case model::Cost::A3:
            return 3.0;
        case model::Cost::A2:
            return 2.0;
        case model::Cost::ForceP:
            return o.costPower;
    }
    return 3.0;
}

/// w_j of the run's cost: costWeight(), or 1 (sum a^p) under OpenSim's conventions.
inline double activationCostWeight(const IdaOptions& o, double F, double pcsa, double F0) {
    return o.opensimStaticOptimization ? 1.0 : costWeight(o.cost, F, pcsa, F0, o.costPower);
}

/// Activation bounds of muscle j: [0, 1], or its [min_control, max_control] under OpenSim's
/// conventions.
inline double activationLower(const IdaOptions& o, const model::Muscle& m) {
    return o.opensimStaticOptimization ? m.minControl : 0.0;
}
inline double activationUpper(const IdaOptions& o, const model::Muscle& m) {
    return o.opensimStaticOptimization ? m.maxControl : 1.0;
}

}  // namespace fsim::formulations
