// OpenSim's one-variable functions: constant, linear, polynomial, the two cubic splines, multiplier.
#include "opensim/OsimFunction.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::opensim {

namespace {

void checkOrder(int order) {
    if (order != 1 && order != 2) throw std::invalid_argument("derivative order must be 1 or 2");
}

std::string num(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

class Constant final : public OsimFunction {
public:
    explicit Constant(double v) : m_v(v) {}
    std::string getTypeName() const override { return "Constant"; }
    double calcValue(double) const override { return m_v; }
    double calcDerivative(double, int order) const override { return checkOrder(order), 0.0; }
    std::string describe() const override { return "Constant(" + num(m_v) + ")"; }
    bool equals(const OsimFunction& o) const override {
        auto p = dynamic_cast<const Constant*>(&o);
        return p && p->m_v == m_v;
    }
    FunctionParameters parameters() const override { return {{m_v}, {}, {}, 1.0, nullptr}; }

private:
    double m_v;
};

class Polynomial final : public OsimFunction {
public:
    Polynomial(std::vector<double> c, std::string type) : m_c(std::move(c)), m_type(std::move(type)) {}
    std::string getTypeName() const override { return m_type; }
    double calcValue(double x) const override {
        double v = 0;
        for (double c : m_c) v = v * x + c;  // Horner, highest power first
        return v;
    }
    double calcDerivative(double x, int order) const override {
        checkOrder(order);
        const int n = static_cast<int>(m_c.size()) - 1;  // degree
        double v = 0;
        for (int i = 0; i < n + 1 - order; ++i) {
            const int p = n - i;  // power of m_c[i]
            const double k = order == 1 ? p : p * (p - 1.0);
            v = v * x + k * m_c[i];
        }
        return v;
    }
    std::string describe() const override {
        if (m_type == "LinearFunction") return "LinearFunction(" + num(m_c[0]) + " x + " + num(m_c[1]) + ")";
        return "PolynomialFunction(degree " + std::to_string(m_c.size() - 1) + ")";
    }
    bool equals(const OsimFunction& o) const override {
        auto p = dynamic_cast<const Polynomial*>(&o);
        return p && p->m_c == m_c && p->m_type == m_type;
    }
    FunctionParameters parameters() const override { return {m_c, {}, {}, 1.0, nullptr}; }

private:
    std::vector<double> m_c;
    std::string m_type;
};

/// A cubic spline stored as y_k + b_k dx + c_k dx^2 + d_k dx^3 on [x_k, x_k+1], dx = x - x_k.
class CubicSpline final : public OsimFunction {
public:
    CubicSpline(std::vector<double> x, std::vector<double> y, bool natural)
        : m_x(std::move(x)), m_y(std::move(y)), m_natural(natural) {
        if (m_x.size() != m_y.size()) throw std::invalid_argument("spline: x and y differ in length");
        if (m_x.size() < 2) throw std::invalid_argument("spline: needs at least two points");
        for (size_t i = 0; i < m_x.size(); ++i) {
            if (!std::isfinite(m_x[i]) || !std::isfinite(m_y[i]))
                throw std::invalid_argument("spline: a point is not finite");
            if (i > 0 && !(m_x[i] > m_x[i - 1])) throw std::invalid_argument("spline: x values must increase strictly");
        }
        calcCoefficients();
    }
    std::string getTypeName() const override { return m_natural ? "NaturalCubicSpline" : "SimmSpline"; }
    double calcValue(double x) const override {
        const size_t n = m_x.size();
        if (x <= m_x[0]) return m_y[0] + (x - m_x[0]) * m_b[0];
        if (x >= m_x[n - 1]) return m_y[n - 1] + (x - m_x[n - 1]) * m_b[n - 1];
        const size_t k = interval(x);
        const double dx = x - m_x[k];
        return m_y[k] + dx * (m_b[k] + dx * (m_c[k] + dx * m_d[k]));
    }
    double calcDerivative(double x, int order) const override {
        checkOrder(order);
        const size_t n = m_x.size();
        if (x < m_x[0]) return order == 1 ? m_b[0] : 0.0;
        if (x > m_x[n - 1]) return order == 1 ? m_b[n - 1] : 0.0;
        const size_t k = std::min(interval(x), n - 2);
        const double dx = x - m_x[k];
        return order == 1 ? m_b[k] + dx * (2 * m_c[k] + 3 * dx * m_d[k]) : 2 * m_c[k] + 6 * dx * m_d[k];
    }
    std::string describe() const override {
        return getTypeName() + "(" + std::to_string(m_x.size()) + " points, x in [" + num(m_x.front()) + ", " +
               num(m_x.back()) + "])";
    }
    bool equals(const OsimFunction& o) const override {
        auto p = dynamic_cast<const CubicSpline*>(&o);
        return p && p->m_natural == m_natural && p->m_x == m_x && p->m_y == m_y;
    }
    FunctionParameters parameters() const override { return {{}, m_x, m_y, 1.0, nullptr}; }

private:
    size_t interval(double x) const {
        const auto it = std::upper_bound(m_x.begin(), m_x.end(), x);
        return std::min<size_t>(static_cast<size_t>(it - m_x.begin()) - 1, m_x.size() - 2);
    }
    /// Solves for s_i = f''(x_i)/6: interior rows h_i-1 s_i-1 + 2(h_i-1 + h_i) s_i + h_i s_i+1 =
    /// D_i - D_i-1 (D_i the slopes of the chords), end rows from the end condition; then
    /// b_i = D_i - h_i (s_i+1 + 2 s_i), c_i = 3 s_i, d_i = (s_i+1 - s_i)/h_i.
    void calcCoefficients() {
        const size_t n = m_x.size();
        m_b.assign(n, 0);
        m_c.assign(n, 0);
        m_d.assign(n, 0);
        std::vector<double> h(n - 1), D(n - 1);
        for (size_t i = 0; i + 1 < n; ++i) {
            h[i] = m_x[i + 1] - m_x[i];
            D[i] = (m_y[i + 1] - m_y[i]) / h[i];
        }
        if (n == 2) {
            m_b[0] = m_b[1] = D[0];
            return;
        }
        // Tridiagonal system: sub a, diagonal m, super u, right side r.
        std::vector<double> a(n, 0), m(n, 0), u(n, 0), r(n, 0), s(n, 0);
        for (size_t i = 1; i + 1 < n; ++i) {
            a[i] = h[i - 1];
            m[i] = 2 * (h[i - 1] + h[i]);
            u[i] = h[i];
            r[i] = D[i] - D[i - 1];
        }
        if (m_natural) {
            m[0] = m[n - 1] = 1;  // s_0 = s_n-1 = 0
        } else {
            // (s_1 - s_0)/h_0 = third divided difference of the first four points (zero for three).
            m[0] = -h[0];
            u[0] = h[0];
            a[n - 1] = h[n - 2];
            m[n - 1] = -h[n - 2];
            if (n > 3) {
                const double d3a =
                    ((D[2] - D[1]) / (m_x[3] - m_x[1]) - (D[1] - D[0]) / (m_x[2] - m_x[0])) / (m_x[3] - m_x[0]);
                const double d3b = ((D[n - 2] - D[n - 3]) / (m_x[n - 1] - m_x[n - 3]) -
                                    (D[n - 3] - D[n - 4]) / (m_x[n - 2] - m_x[n - 4])) /
                                   (m_x[n - 1] - m_x[n - 4]);
                r[0] = h[0] * h[0] * d3a;
                r[n - 1] = -h[n - 2] * h[n - 2] * d3b;
            }
        }
        // Thomas algorithm.
        for (size_t i = 1; i < n; ++i) {
            const double t = a[i] / m[i - 1];
            m[i] -= t * u[i - 1];
            r[i] -= t * r[i - 1];
        }
        s[n - 1] = r[n - 1] / m[n - 1];
        for (size_t i = n - 1; i-- > 0;) s[i] = (r[i] - u[i] * s[i + 1]) / m[i];
        for (size_t i = 0; i + 1 < n; ++i) {
            m_b[i] = D[i] - h[i] * (s[i + 1] + 2 * s[i]);
            m_c[i] = 3 * s[i];
            m_d[i] = (s[i + 1] - s[i]) / h[i];
        }
        m_b[n - 1] = D[n - 2] + h[n - 2] * (s[n - 2] + 2 * s[n - 1]);
        m_c[n - 1] = 3 * s[n - 1];
    }
    std::vector<double> m_x, m_y, m_b, m_c, m_d;
    bool m_natural;
};

class Multiplier final : public OsimFunction {
public:
    Multiplier(FunctionPtr f, double scale) : m_f(std::move(f)), m_scale(scale) {}
    std::string getTypeName() const override { return "MultiplierFunction"; }
    double calcValue(double x) const override { return m_scale * m_f->calcValue(x); }
    double calcDerivative(double x, int order) const override { return m_scale * m_f->calcDerivative(x, order); }
    std::string describe() const override {
        return "MultiplierFunction(" + num(m_scale) + " * " + m_f->describe() + ")";
    }
    bool equals(const OsimFunction& o) const override {
        auto p = dynamic_cast<const Multiplier*>(&o);
        return p && p->m_scale == m_scale && m_f->equals(*p->m_f);
    }
    FunctionParameters parameters() const override { return {{}, {}, {}, m_scale, m_f}; }

private:
    FunctionPtr m_f;
    double m_scale;
};

}  // namespace

FunctionPtr makeConstant(double value) { return std::make_shared<Constant>(value); }
FunctionPtr makeLinear(double slope, double intercept) {
    return std::make_shared<Polynomial>(std::vector<double>{slope, intercept}, "LinearFunction");
}
FunctionPtr makePolynomial(std::vector<double> coefficients) {
    if (coefficients.empty()) throw std::invalid_argument("PolynomialFunction: no coefficients");
    return std::make_shared<Polynomial>(std::move(coefficients), "PolynomialFunction");
}
FunctionPtr makeSimmSpline(std::vector<double> x, std::vector<double> y) {
    return std::make_shared<CubicSpline>(std::move(x), std::move(y), false);
}
FunctionPtr makeNaturalCubicSpline(std::vector<double> x, std::vector<double> y) {
    return std::make_shared<CubicSpline>(std::move(x), std::move(y), true);
}
FunctionPtr makeMultiplier(FunctionPtr inner, double scale) {
    if (!inner) throw std::invalid_argument("MultiplierFunction: no inner function");
    return std::make_shared<Multiplier>(std::move(inner), scale);
}
bool sameFunction(const FunctionPtr& a, const FunctionPtr& b) {
    if (!a || !b) return !a && !b;
    return a->equals(*b);
}

}  // namespace fsim::opensim
