#include "plugin/MusclePath.h"

#include <stdexcept>

namespace fsim {

MusclePath::MusclePath(const SimTK::MobilizedBody& origin, const SimTK::Vec3& p_BO,
                       const SimTK::MobilizedBody& insertion, const SimTK::Vec3& p_BI) {
    addPoint(origin, p_BO);
    addPoint(insertion, p_BI);
}

MusclePath& MusclePath::addPoint(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BS) {
    // An empty handle has no index: keep it, the subsystem reports it with the muscle's name.
    const SimTK::MobilizedBodyIndex index =
        (body.isEmptyHandle() || !body.isInSubsystem()) ? SimTK::MobilizedBodyIndex() : body.getMobilizedBodyIndex();
    points_.push_back(MusclePathPoint{index, p_BS, {}, -1, 0, 0, {}, -1, {}});
    bodies_.push_back(body);
    return *this;
}

MusclePath& MusclePath::addViaPoint(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BS) {
    if (points_.size() < 2) throw std::logic_error("MusclePath::addViaPoint: give the origin and insertion first");
    const SimTK::MobilizedBodyIndex index =
        (body.isEmptyHandle() || !body.isInSubsystem()) ? SimTK::MobilizedBodyIndex() : body.getMobilizedBodyIndex();
    points_.insert(points_.end() - 1, MusclePathPoint{index, p_BS, {}, -1, 0, 0, {}, -1, {}});
    bodies_.insert(bodies_.end() - 1, body);
    return *this;
}

MusclePath& MusclePath::setCondition(int i, const SimTK::MobilizedBody& mobod, int which, double lo, double hi) {
    if (i <= 0 || i + 1 >= int(points_.size()))
        throw std::invalid_argument("MusclePath::setCondition: only a via point may be conditional");
    if (!(lo < hi)) throw std::invalid_argument("MusclePath::setCondition: the range needs lo < hi");
    if (mobod.isEmptyHandle() || !mobod.isInSubsystem() || which < 0)
        throw std::invalid_argument("MusclePath::setCondition: no such mobilizer coordinate");
    MusclePathPoint& p = points_[i];
    p.conditionMobod = mobod.getMobilizedBodyIndex();
    p.conditionQ = which;
    p.activeLo = lo;
    p.activeHi = hi;
    return *this;
}

bool MusclePath::hasConditions() const {
    for (const MusclePathPoint& p : points_)
        if (p.conditionQ >= 0) return true;
    return false;
}

MusclePath& MusclePath::setMoving(int i, const SimTK::MobilizedBody& mobod, int which,
                                  std::array<std::shared_ptr<const PathPointFunction>, 3> location) {
    if (i < 0 || i >= int(points_.size())) throw std::invalid_argument("MusclePath::setMoving: no such point");
    if (mobod.isEmptyHandle() || !mobod.isInSubsystem() || which < 0)
        throw std::invalid_argument("MusclePath::setMoving: no such mobilizer coordinate");
    for (const auto& f : location)
        if (!f) throw std::invalid_argument("MusclePath::setMoving: a location function is missing");
    MusclePathPoint& p = points_[i];
    p.movingMobod = mobod.getMobilizedBodyIndex();
    p.movingQ = which;
    p.location = std::move(location);
    return *this;
}

bool MusclePath::hasMovingPoints() const {
    for (const MusclePathPoint& p : points_)
        if (p.movingQ >= 0) return true;
    return false;
}

MusclePath& MusclePath::addWrap(const SimTK::MobilizedBody& body, MusclePathWrap wrap) {
    wrap.body =
        (body.isEmptyHandle() || !body.isInSubsystem()) ? SimTK::MobilizedBodyIndex() : body.getMobilizedBodyIndex();
    wraps_.push_back(wrap);
    wrapBodies_.push_back(body);
    return *this;
}

namespace path_geometry {

double calcLengthAndDirections(const SimTK::Vec3* p_GP, int n, SimTK::Vec3* e_G) {
    double length = 0;
    for (int i = 0; i + 1 < n; ++i) {
        const SimTK::Vec3 d_G = p_GP[i + 1] - p_GP[i];
        const double len = d_G.norm();
        length += len;
        e_G[i] = len > 1e-12 ? SimTK::Vec3(d_G / len) : SimTK::Vec3(0);
    }
    return length;
}

double calcLengtheningSpeed(const SimTK::Vec3* v_GP, const SimTK::Vec3* e_G, int n) {
    double speed = 0;
    for (int i = 0; i + 1 < n; ++i) speed += SimTK::dot(e_G[i], v_GP[i + 1] - v_GP[i]);
    return speed;
}

}  // namespace path_geometry
}  // namespace fsim
