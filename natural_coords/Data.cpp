#include "natural_coords/Data.h"

#include <algorithm>

namespace fsim::nc {

Data::Data(const Model& model) {
    n = model.numCoordinates();
    m = model.numConstraints();
    nm = model.numMuscles();
    const std::vector<double> guess = model.initialGuess();
    q = Eigen::Map<const VecX>(guess.data(), n);
    qd = VecX::Zero(n);
    qdd = VecX::Zero(n);
    lambda = VecX::Zero(m);
    phi = VecX::Zero(m);
    phit = VecX::Zero(m);
    gamma = VecX::Zero(m);
    jac = JacobianRows::Zero(m, 24);
    rowBody.resize(m);
    for (int r = 0; r < m; ++r) {
        const ConstraintRow& row = model.rows()[r];
        int a = row.bodyA, b = row.bodyB;
        if (a == b) b = kGround;
        if (a < 0) std::swap(a, b);
        if (b >= 0 && b < a) std::swap(a, b);
        rowBody[r] = {a, b};
    }
    gExt = VecX::Zero(n);
    gPE = VecX::Zero(n);
    g = VecX::Zero(n);
    unitTension = Eigen::MatrixXd::Zero(nm, n);
    chi = Eigen::MatrixXd::Zero(nm, n);
    muscleBodyStart.assign(1, 0);
    pathPointStart.assign(1, 0);
    for (const Muscle& mu : model.muscles()) {
        const int first = static_cast<int>(muscleBodies.size());
        const std::vector<int> bodies = mu.bodies();
        muscleBodies.insert(muscleBodies.end(), bodies.begin(), bodies.end());
        muscleBodyStart.push_back(static_cast<int>(muscleBodies.size()));
        for (const PathPoint& p : mu.path) {
            int slot = -1;
            if (p.body >= 0)
                slot =
                    first + static_cast<int>(std::lower_bound(bodies.begin(), bodies.end(), p.body) - bodies.begin());
            pathPointSlot.push_back(slot);
        }
        pathPointStart.push_back(static_cast<int>(pathPointSlot.size()));
    }
    unitTensionBlocks = VecX::Zero(12 * static_cast<Eigen::Index>(muscleBodies.size()));
    chiBlocks = VecX::Zero(12 * static_cast<Eigen::Index>(muscleBodies.size()));
    pathLength = VecX::Zero(nm);
    pathSpeed = VecX::Zero(nm);
    activation = VecX::Zero(nm);
    residualCapacity = VecX::Ones(nm);
    tension = VecX::Zero(nm);
    tensionRate = VecX::Zero(nm);
    tensionStiffness = VecX::Zero(nm);
    muscleState.resize(nm);
    Mqdd = VecX::Zero(n);
    jointReactions.resize(model.joints().size());
    driverEfforts.resize(model.drivers().size());
    A.init(model, rowBody);
    minNormA.init(model, rowBody, /*musclePairs=*/false);
    for (VecX* v : {&wn1, &wn2, &wn3, &wn4, &wn5, &rkQ, &rkQd, &qhatd, &qhatdd}) *v = VecX::Zero(n);
    for (int k = 0; k < 4; ++k) {
        rkK[k] = VecX::Zero(n);
        rkKd[k] = VecX::Zero(n);
    }
    minNormQ = VecX::Zero(n);
    wm1 = VecX::Zero(m);
    wm2 = VecX::Zero(m);
    std::size_t maxPath = 0;
    for (const Muscle& mu : model.muscles()) maxPath = std::max(maxPath, mu.path.size());
    pathPos.resize(maxPath);
    pathVel.resize(maxPath);
    queryPos.resize(maxPath);
    for (const Muscle& mu : model.muscles()) wrapWork.push_back(makeMuscleWrapWork(mu));
}

}  // namespace fsim::nc
