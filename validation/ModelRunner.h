#pragma once
/// @file ModelRunner.h
/// Internal to validation/: runs every applicable check group on one model with the two
/// formulations (ValidationSuite.h describes the checks; Comparison.h the machinery).

#include "validation/Comparison.h"

#include <memory>
#include <string>
#include <vector>

namespace fsim::validation::detail {

using namespace fsim::formulations;

class ModelRunner {
public:
    ModelRunner(const ModelDescription& d, const FormulationMaker& make, const SuiteSettings& s)
        : d_(d), s_(s), layout_(coordinateLayout(d)), points_(pointsOf(d)) {
        const char* names[2] = {kFormulationA, kFormulationB};
        for (int i = 0; i < 2; ++i) {
            names_[i] = names[i];
            try {
                f_[i] = make(names[i]);
                if (!f_[i]) throw std::runtime_error("the builder returned nothing");
            } catch (const NotSupported& e) {
                makeError_[i] = fmt::format("{} could not be built for this model: {}", names[i], e.what());
                makeUnavailable_[i] = true;
            } catch (const std::exception& e) {
                makeError_[i] = fmt::format("{} could not be built for this model: {}", names[i], e.what());
                makeUnavailable_[i] = false;
            }
        }
    }

    ModelResult run() {
        r_.name = d_.name;
        r_.source = d_.sourceName;
        r_.description = d_.description;
        r_.topology = d_.graph.describe(d_.joints);
        if (f_[0] && !f_[1] && makeUnavailable_[1] && simbodyOnlyModel()) {
            simbodyAlone();
            return r_;
        }
        if (wants("kinematics")) kinematics();
        if (wants("fda")) forwardDynamics();
        if (wants("id")) inverseDynamics();
        if (wants("so")) staticOptimization();
        return r_;
    }

private:
    bool wants(const std::string& g) const { return s_.groups.empty() || s_.groups.count(g) != 0; }
    bool tree() const { return d_.graph.isTree(); }
    double t0() const { return d_.analysis.startTime; }
    /// Spans within the model's analysis span (time functions need only cover that).
    double drivenSpan() const { return std::min(s_.kinematicsSpan, d_.analysis.endTime - t0()); }
    double fdaSpan() const { return std::min(s_.fdaDuration, d_.analysis.endTime - t0()); }

    /// Runs `body` (which fills the checks of `specs` in order) unless a formulation is missing;
    /// anything a formulation throws marks every check of the group not available or failed.
    template <class Body>
    void group(const std::vector<Spec>& specs, Body&& body) {
        std::string reason;
        bool unavailable = true;
        for (int i = 0; i < 2; ++i)
            if (!f_[i]) {
                reason += (reason.empty() ? "" : "; ") + makeError_[i];
                unavailable = unavailable && makeUnavailable_[i];
            }
        if (reason.empty()) {
            try {
                std::vector<CheckResult> out = body(specs);
                for (auto& c : out) r_.checks.push_back(std::move(c));
                return;
            } catch (const CallError& e) {
                reason = e.what();
                unavailable = e.unavailable;
            } catch (const std::exception& e) {
                reason = fmt::format("the suite failed: {}", e.what());
                unavailable = false;
            }
        }
        for (const Spec& sp : specs) r_.checks.push_back(unrunCheck(sp, unavailable, reason));
    }

    /// Calls formulation i, turning what it throws into a CallError that names it.
    template <class Fn>
    auto call(int i, const char* what, Fn&& fn) -> decltype(fn()) {
        try {
            return fn();
        } catch (const CallError&) {
            throw;
        } catch (const NotSupported& e) {
            throw CallError(fmt::format("{} {}: {}", names_[i], what, e.what()), true);
        } catch (const std::exception& e) {
            throw CallError(fmt::format("{} {}: {}", names_[i], what, e.what()), false);
        }
    }

    void notApplicable(const std::string& what) { r_.notApplicable.push_back(what); }

    static double at(const std::vector<double>& v, int i) {
        return i < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(i)] : kNaN;
    }
    std::vector<double> initialQ() const;
    std::vector<double> initialU() const;

    // The check groups, one file each: KinematicsChecks.cpp, DynamicsChecks.cpp (forward and
    // inverse dynamics), StaticOptimizationChecks.cpp.
    void kinematics();
    void forwardDynamics();
    void inverseDynamics();
    void staticOptimization();
    // SingleFormulationChecks.cpp: a model the natural formulation cannot express (planar or
    // custom joints, couplers: it throws NotSupported) gets the Simbody formulation checked
    // against references of its own.
    bool simbodyOnlyModel() const;
    void simbodyAlone();
    void referenceKinematics();
    void lagrangeInverseDynamics();
    /// As group(), for checks of formulation A alone.
    template <class Body>
    void single(const std::vector<Spec>& specs, Body&& body);

    const ModelDescription& d_;
    const SuiteSettings& s_;
    std::vector<CoordinateRef> layout_;
    std::vector<PointRef> points_;
    std::unique_ptr<Formulation> f_[2];
    std::string names_[2], makeError_[2];
    bool makeUnavailable_[2] = {false, false};
    ModelResult r_;
};

}  // namespace fsim::validation::detail
