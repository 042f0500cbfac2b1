#include "model/ModelDescription.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::model {

// ---------------------------------------------------------------------------------------------
// Names

const char* toString(Formulation f) {
    switch (f) {
        case Formulation::Natural:
            return "natural";
        case Formulation::Simbody:
            return "simbody";
        case Formulation::Both:
            return "both";
    }
    return "?";
}

const char* toString(MotionType m) { return m == MotionType::Rotational ? "rotational" : "translational"; }

const char* toString(Cost c) {
    switch (c) {
        case Cost::Sigma3:
            return "sigma3";
        case Cost::A2:
            return "a2";
        case Cost::A3:
            return "a3";
        case Cost::ForceP:
            return "force_p";
    }
    return "?";
}

// ---------------------------------------------------------------------------------------------
// Look-ups

const NamedPoint* Body::findPoint(const std::string& n) const {
    for (const NamedPoint& p : points)
        if (p.name == n) return &p;
    return nullptr;
}

std::string JointGraph::describe(const std::vector<Joint>& joints) const {
    std::ostringstream os;
    os << "tree of " << treeJoints.size() << " joint" << (treeJoints.size() == 1 ? "" : "s") << " rooted at ground";
    if (!closureJoints.empty()) {
        os << " plus " << closureJoints.size() << " closure joint" << (closureJoints.size() == 1 ? "" : "s") << " (";
        for (std::size_t k = 0; k < closureJoints.size(); ++k)
            os << (k ? ", " : "") << joints.at(static_cast<std::size_t>(closureJoints[k])).name;
        os << ")";
    }
    return os.str();
}

bool JointGraph::reversedInTree(int k, const std::vector<Joint>& joints) const {
    const Joint& j = joints.at(static_cast<std::size_t>(k));
    if (std::find(treeJoints.begin(), treeJoints.end(), k) == treeJoints.end()) return false;
    // The joint is the inboard joint of exactly one of its two bodies.
    return j.parentIndex != kGround && inboardJoint.at(static_cast<std::size_t>(j.parentIndex)) == k;
}

int ModelDescription::findBody(const std::string& n) const {
    if (n == "ground") return kGround;
    for (std::size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i].name == n) return static_cast<int>(i);
    return -2;
}

int ModelDescription::findJoint(const std::string& n) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == n) return static_cast<int>(i);
    return -1;
}

const char* toString(WrapType t) {
    switch (t) {
        case WrapType::Cylinder:
            return "cylinder";
        case WrapType::Sphere:
            return "sphere";
        case WrapType::Ellipsoid:
            return "ellipsoid";
    }
    return "?";
}

int ModelDescription::findWrapObject(const std::string& n) const {
    for (std::size_t i = 0; i < wrapObjects.size(); ++i)
        if (wrapObjects[i].name == n) return static_cast<int>(i);
    return -1;
}

int ModelDescription::findMuscle(const std::string& n) const {
    for (std::size_t i = 0; i < muscles.size(); ++i)
        if (muscles[i].parameters.name == n) return static_cast<int>(i);
    return -1;
}

int ModelDescription::coordinateCount() const {
    int n = 0;
    for (const Joint& j : joints) n += j.coordinateCount();
    return n;
}

std::vector<int> ModelDescription::treePathJoints(int a, int b) const {
    if (graph.inboardJoint.size() != bodies.size()) throw std::logic_error("treePathJoints: joint graph not computed");
    auto chain = [&](int body) {
        std::vector<int> bodiesToGround;  // body, its inboard body, ..., kGround
        for (int x = body; x != kGround; x = graph.inboardBody.at(static_cast<std::size_t>(x))) {
            bodiesToGround.push_back(x);
            if (bodiesToGround.size() > bodies.size()) throw std::logic_error("treePathJoints: cycle in inboard chain");
        }
        bodiesToGround.push_back(kGround);
        return bodiesToGround;
    };
    const std::vector<int> ca = chain(a), cb = chain(b);
    // Strip the common part from the ground end.
    std::size_t ia = ca.size(), ib = cb.size();
    while (ia > 0 && ib > 0 && ca[ia - 1] == cb[ib - 1]) {
        --ia;
        --ib;
    }
    std::vector<int> out;
    for (std::size_t k = 0; k < ia; ++k) out.push_back(graph.inboardJoint.at(static_cast<std::size_t>(ca[k])));
    for (std::size_t k = 0; k < ib; ++k) out.push_back(graph.inboardJoint.at(static_cast<std::size_t>(cb[k])));
    return out;
}

}  // namespace fsim::model
