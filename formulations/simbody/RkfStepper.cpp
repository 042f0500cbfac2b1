#include "formulations/simbody/RkfStepper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fsim::formulations::simbody {

namespace {
// Fehlberg's 4(5) tableau as SimTK::RungeKuttaFeldbergIntegrator writes it: stage nodes c,
// coefficients a (on f0 and the stage derivatives k[0..3]), the propagated 4th-order weights
// (on f0, k[1], k[2], k[3]) and the error weights (5th minus 4th order, on f0, k[1..4]).
constexpr double kC[5] = {1.0 / 4, 3.0 / 8, 12.0 / 13, 1.0, 1.0 / 2};
constexpr double kA[5][5] = {{1.0 / 4, 0, 0, 0, 0},
                             {3.0 / 32, 9.0 / 32, 0, 0, 0},
                             {1932.0 / 2197, -7200.0 / 2197, 7296.0 / 2197, 0, 0},
                             {439.0 / 216, -8.0, 3680.0 / 513, -845.0 / 4104, 0},
                             {-8.0 / 27, 2.0, -3544.0 / 2565, 1859.0 / 4104, -11.0 / 40}};
constexpr double kY[4] = {25.0 / 216, 1408.0 / 2565, 2197.0 / 4104, -1.0 / 5};
constexpr double kE[5] = {16.0 / 135 - 25.0 / 216, 6656.0 / 12825 - 1408.0 / 2565, 28561.0 / 56430 - 2197.0 / 4104,
                          -9.0 / 50 + 1.0 / 5, 2.0 / 55};

// Simbody's relative scaling of u and z (IntegratorRep::calcRelativeScaling): the weight, or
// 1/|v| once |v| w exceeds 1.
void calcRelativeScaling(const SimTK::Vector& v, const SimTK::Vector& w, SimTK::Vector& scale) {
    for (int i = 0; i < v.size(); ++i) {
        const double vi = std::abs(v[i]);
        scale[i] = vi * w[i] > 1 ? 1 / vi : w[i];
    }
}

/// to = from (same size, both contiguous: the State's y and y' and the stepper's buffers), by
/// element rather than SimTK's generic Vector assignment.
void copy(const SimTK::Vector& from, SimTK::Vector& to) {
    const int n = from.size();
    if (n == 0) return;
    const double* f = &from[0];
    double* t = &to[0];
    for (int i = 0; i < n; ++i) t[i] = f[i];
}

/// sqrt(sum (w_i v_i)^2 / n) over v[from, from + n), w = 1 when null; 0 for n = 0 (SimTK's
/// weightedNormRMS / normRMS).
double rms(const SimTK::Vector* w, const SimTK::Vector& v, int from, int n) {
    if (n == 0) return 0;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double x = (w ? (*w)[i] : 1.0) * v[from + i];
        sum += x * x;
    }
    return std::sqrt(sum / n);
}
}  // namespace

bool RkfStepper::canStep(const SimTK::State& s) {
    return s.getNQErr() == 0 && s.getNUErr() == 0 && s.getNUDotErr() == 0 && s.getNEventTriggers() == 0;
}

RkfStepper::RkfStepper(const SimTK::System& system, double accuracy) : system_(system), accuracy_(accuracy) {
    if (!(accuracy > 0)) throw std::invalid_argument("RkfStepper: the accuracy must be positive");
}

namespace {
/// True when every mobilizer's q and u are integrated (Motion::Free) or absent: then
/// System::prescribeQ and prescribeU have nothing to write (their calls still cost a walk of
/// the subsystems per stage evaluation). State realized to Instance.
bool nothingPrescribed(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) {
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(i);
        if (mb.getNumQ(s) == 0 && mb.getNumU(s) == 0) continue;  // a weld
        if (mb.getQMotionMethod(s) != SimTK::Motion::Free || mb.getUMotionMethod(s) != SimTK::Motion::Free)
            return false;
    }
    return true;
}

/// True when q' = u for every mobilizer (N = I): Pin, Slider, Universal, Planar, Weld (Simbody's
/// joint-coordinate mobilizers, whose generalized speeds are the coordinates' rates, in either
/// direction). Then the q error norm's N Wu N^+ is the diagonal Wu.
bool identityN(const SimTK::SimbodyMatterSubsystem& matter) {
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(i);
        using MB = SimTK::MobilizedBody;
        if (!(MB::Pin::isInstanceOf(mb) || MB::Slider::isInstanceOf(mb) || MB::Universal::isInstanceOf(mb) ||
              MB::Planar::isInstanceOf(mb) || MB::Weld::isInstanceOf(mb)))
            return false;
    }
    return true;
}
}  // namespace

void RkfStepper::initialize(SimTK::State& s) {
    if (!canStep(s)) throw std::logic_error("RkfStepper: the system has constraint equations or event triggers in use");
    const bool mbs = SimTK::MultibodySystem::isInstanceOf(system_);
    const SimTK::SimbodyMatterSubsystem* matter =
        mbs ? &SimTK::MultibodySystem::downcast(system_).getMatterSubsystem() : nullptr;
    prescribe_ = !(matter && nothingPrescribed(*matter, s));
    identityN_ = matter && s.getNQ() == s.getNU() && identityN(*matter);
    nq_ = s.getNQ();
    nu_ = s.getNU();
    nz_ = s.getNZ();
    const int ny = s.getNY();
    for (SimTK::Vector* v : {&y0_, &f0_, &y1_, &ytmp_, &err_}) v->resize(ny);
    for (SimTK::Vector& k : k_) k.resize(ny);
    uScale_.resize(nu_);
    zScale_.resize(nz_);
    dq_.resize(nq_);
    du_.resize(nu_);
    dqw_.resize(nq_);
    system_.realize(s, SimTK::Stage::Acceleration);
    if (!s.getY().hasContiguousData() || !s.getYDot().hasContiguousData())
        throw std::logic_error("RkfStepper: the state's y or y' is not contiguous");
    ++realizations_;
    h_ = system_.getDefaultTimeScale() / 10;  // AbstractIntegratorRep::methodInitialize
}

void RkfStepper::realizePosition(SimTK::State& s, double t, const SimTK::Vector& y) const {
    s.updTime() = t;
    copy(y, s.updY());
    if (prescribe_) {
        system_.realize(s, SimTK::Stage::Time);
        system_.prescribeQ(s);
    }
    system_.realize(s, SimTK::Stage::Position);
}

void RkfStepper::realizeAcceleration(SimTK::State& s) const {
    if (prescribe_) {
        system_.prescribeU(s);
        system_.realize(s, SimTK::Stage::Velocity);
    }
    system_.realize(s, SimTK::Stage::Acceleration);
}

void RkfStepper::evaluate(SimTK::State& s, double t, const SimTK::Vector& y, SimTK::Vector& ydot) {
    realizePosition(s, t, y);
    realizeAcceleration(s);
    ++realizations_;
    copy(s.getYDot(), ydot);
}

double RkfStepper::calcErrorNorm(const SimTK::State& s1) {
    double qNorm = 0;
    if (nq_ > 0) {
        const SimTK::Vector& wu = s1.getUWeights();
        if (identityN_) {
            for (int i = 0; i < nq_; ++i) dqw_[i] = err_[i] * wu[i];  // N Wu N^+ = Wu
        } else {
            for (int i = 0; i < nq_; ++i) dq_[i] = err_[i];
            system_.multiplyByNPInv(s1, dq_, du_);
            for (int i = 0; i < nu_; ++i) du_[i] *= wu[i];
            system_.multiplyByN(s1, du_, dqw_);
        }
        qNorm = rms(nullptr, dqw_, 0, nq_);
    }
    const double uNorm = rms(&uScale_, err_, nq_, nu_);
    const double zNorm = rms(&zScale_, err_, nq_ + nu_, nz_);
    return std::max({qNorm, uNorm, zNorm});
}

void RkfStepper::step(SimTK::State& s, double tMax) {
    const int ny = y0_.size();
    const double t0 = s.getTime();
    copy(s.getY(), y0_);
    copy(s.getYDot(), f0_);
    calcRelativeScaling(s.getU(), s.getUWeights(), uScale_);
    calcRelativeScaling(s.getZ(), s.getZWeights(), zScale_);
    // The fatigue states reached at t0 become the committed ones, as SimTK::Integrator swaps
    // auto-update discrete variables before each step.
    s.autoUpdateDiscreteVariables();

    const double* y0 = &y0_[0];
    const double* f0 = &f0_[0];
    std::string lastError;
    for (;;) {
        // AbstractIntegratorRep::takeOneStep: a step that would pass tMax ends there; one cut to
        // less than 95 % of the step size does not let the step size grow.
        bool cut = false;
        double t1 = t0 + h_;
        if (tMax < t0 + 0.95 * h_) {
            cut = true;
            t1 = tMax;
        } else if (!(tMax > t0 + 1.001 * h_)) {
            t1 = tMax;
        }
        const double h = t1 - t0;
        if (!(h > 0)) {
            std::ostringstream os;
            os << "Simbody forward dynamics: unable to advance time past " << t0 << " (step size " << h_ << ")";
            if (!lastError.empty()) os << ": " << lastError;
            throw std::runtime_error(os.str());
        }
        ++attempts_;
        double err = std::numeric_limits<double>::infinity();
        try {
            for (int st = 0; st < 5; ++st) {
                double* yt = &ytmp_[0];
                for (int i = 0; i < ny; ++i) {
                    double sum = kA[st][0] * f0[i];
                    for (int j = 1; j <= st; ++j) sum += kA[st][j] * k_[j - 1][i];
                    yt[i] = y0[i] + h * sum;
                }
                evaluate(s, t0 + kC[st] * h, ytmp_, k_[st]);
            }
            double* y1 = &y1_[0];
            double* e = &err_[0];
            for (int i = 0; i < ny; ++i) {
                y1[i] = y0[i] + h * (kY[0] * f0[i] + kY[1] * k_[1][i] + kY[2] * k_[2][i] + kY[3] * k_[3][i]);
                e[i] = h * (kE[0] * f0[i] + kE[1] * k_[1][i] + kE[2] * k_[2][i] + kE[3] * k_[3][i] + kE[4] * k_[4][i]);
            }
            // The step end realized to Position, which is all the norm reads (N at y1; Simbody's
            // integrator realizes it to Velocity there, which a rejected step never uses). With
            // N = I the norm reads only Wu (set at Model stage): the end is realized only if
            // the step is accepted (err <= accuracy, the success test below).
            if (!identityN_) realizePosition(s, t1, y1_);
            err = calcErrorNorm(s);
            if (identityN_ && err <= accuracy_) realizePosition(s, t1, y1_);
        } catch (const std::exception& ex) {
            lastError = ex.what();  // as in Simbody, a failed evaluation is a failed step
        }
        // AbstractIntegratorRep::adjustStepSize, on the step size h_ (not on a cut step).
        const double hc = h_;
        double hNew;
        if (!std::isfinite(err)) hNew = 0.1 * hc;
        else if (err == 0) hNew = 5 * hc;
        else hNew = 0.9 * hc * std::pow(accuracy_ / err, 0.25);                  // 1 / errOrder, errOrder 4
        if (hNew > hc && (cut || hNew < 1.2 * hc)) hNew = hc;                    // grow only by more than 1.2x
        if (hNew < hc) hNew = err <= accuracy_ ? hc : std::min(hNew, 0.9 * hc);  // shrink on failure
        hNew = std::min(std::max(hNew, 0.1 * hc), 5 * hc);
        h_ = hNew;
        if (hNew >= hc) {  // Simbody's success test, i.e. err <= accuracy
            realizeAcceleration(s);
            ++realizations_;
            ++steps_;
            return;
        }
    }
}

}  // namespace fsim::formulations::simbody
