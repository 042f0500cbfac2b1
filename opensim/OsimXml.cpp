// XML helpers of the .osim reader: lines, values, known children, functions.
#include "opensim/OsimXml.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace fsim::opensim::detail {

Xml::Xml(std::string file, const std::string& text) : m_file(std::move(file)) {
    m_lineStarts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') m_lineStarts.push_back(static_cast<std::ptrdiff_t>(i + 1));
}

int Xml::lineOf(pugi::xml_node n) const {
    const std::ptrdiff_t off = n.offset_debug();
    if (off < 0) return 0;
    return static_cast<int>(std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), off) - m_lineStarts.begin());
}

std::string Xml::label(pugi::xml_node n) {
    std::string s = "<" + std::string(n.name());
    if (n.attribute("name")) s += " name=\"" + std::string(n.attribute("name").value()) + "\"";
    return s + ">";
}

void Xml::fail(pugi::xml_node n, const std::string& message) const {
    throw OsimError(m_file + ":" + std::to_string(lineOf(n)) + ": " + label(n) + ": " + message);
}

void Xml::failField(pugi::xml_node owner, const char* field, const std::string& message) const {
    const pugi::xml_node c = owner.child(field);
    throw OsimError(m_file + ":" + std::to_string(lineOf(c ? c : owner)) + ": " + label(owner) + ": <" + field + "> " +
                    message);
}

std::string Xml::text(pugi::xml_node parent, const char* field) {
    const std::string t = parent.child(field).text().as_string();
    const auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

namespace {
/// Parses all whitespace-separated numbers of `t`; false on a token that is not a number.
bool parseNumbers(const std::string& t, std::vector<double>& out, std::string& bad) {
    std::istringstream is(t);
    std::string tok;
    while (is >> tok) {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0' || errno == ERANGE) {
            bad = tok;
            return false;
        }
        out.push_back(v);
    }
    return true;
}
}  // namespace

std::vector<double> Xml::numbers(pugi::xml_node parent, const char* field, int count) const {
    const pugi::xml_node c = parent.child(field);
    if (!c) fail(parent, std::string("missing <") + field + ">");
    std::vector<double> v;
    std::string bad;
    if (!parseNumbers(text(parent, field), v, bad)) failField(parent, field, "'" + bad + "' is not a number");
    for (double x : v)
        if (!std::isfinite(x)) failField(parent, field, "'" + text(parent, field) + "' is not a finite number");
    if (count > 0 && static_cast<int>(v.size()) != count)
        failField(parent, field, "needs " + std::to_string(count) + " numbers, has " + std::to_string(v.size()));
    return v;
}

double Xml::number(pugi::xml_node parent, const char* field) const { return numbers(parent, field, 1)[0]; }
double Xml::number(pugi::xml_node parent, const char* field, double fallback) const {
    return parent.child(field) ? number(parent, field) : fallback;
}
double Xml::control(pugi::xml_node parent, const char* field, double fallback) const {
    if (!parent.child(field)) return fallback;
    std::string t = text(parent, field);
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    const bool negative = !t.empty() && t[0] == '-';
    const std::string body = !t.empty() && (t[0] == '-' || t[0] == '+') ? t.substr(1) : t;
    if (body == "inf" || body == "infinity") return negative ? -HUGE_VAL : HUGE_VAL;
    return number(parent, field);
}
Vec3 Xml::vec3(pugi::xml_node parent, const char* field) const {
    const auto v = numbers(parent, field, 3);
    return {v[0], v[1], v[2]};
}
Vec3 Xml::vec3(pugi::xml_node parent, const char* field, const Vec3& fallback) const {
    return parent.child(field) ? vec3(parent, field) : fallback;
}

bool Xml::boolean(pugi::xml_node parent, const char* field, bool fallback) const {
    if (!parent.child(field)) return fallback;
    std::string t = text(parent, field);
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    if (t == "true" || t == "1") return true;
    if (t == "false" || t == "0") return false;
    failField(parent, field, "'" + t + "' is not true or false");
}

pugi::xml_node Xml::need(pugi::xml_node parent, const char* field) const {
    const pugi::xml_node c = parent.child(field);
    if (!c) fail(parent, std::string("missing <") + field + ">");
    return c;
}

bool Xml::isVisual(const std::string& tag) {
    static const char* const kVisual[] = {
        "VisibleObject", "GeometrySet",   "DisplayGeometry", "attached_geometry", "FrameGeometry", "Appearance",
        "Mesh",          "Brick",         "Sphere",          "Cylinder",          "Ellipsoid",     "display_preference",
        "color",         "default_color", "show_axes",       "opacity",           "texture_file",  "geometry_file",
        "mesh_file",     "scale_factors", "groups",          "MarkerSet",         "credits",       "publications",
        "notes"};
    for (const char* v : kVisual)
        if (tag == v) return true;
    return false;
}

void Xml::checkChildren(pugi::xml_node n, std::initializer_list<const char*> known) const {
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
        if (c.type() != pugi::node_element) continue;
        const std::string tag = c.name();
        if (isVisual(tag)) continue;
        bool ok = false;
        for (const char* k : known) ok = ok || tag == k;
        if (!ok) fail(c, "unknown element inside " + label(n) + " (it may affect the dynamics, so it is not ignored)");
    }
}

std::vector<pugi::xml_node> Xml::objectsOf(pugi::xml_node set) const {
    std::vector<pugi::xml_node> out;
    if (!set) return out;
    checkChildren(set, {"objects"});
    for (pugi::xml_node c = set.child("objects").first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element) out.push_back(c);
    return out;
}

namespace {
bool isFunctionTag(const std::string& t) {
    return t == "Constant" || t == "LinearFunction" || t == "PolynomialFunction" || t == "SimmSpline" ||
           t == "NaturalCubicSpline" || t == "MultiplierFunction";
}
}  // namespace

FunctionPtr readFunction(const Xml& xml, pugi::xml_node f) {
    const std::string t = f.name();
    try {
        if (t == "Constant") {
            xml.checkChildren(f, {"value"});
            return makeConstant(xml.number(f, "value"));
        }
        if (t == "LinearFunction") {
            xml.checkChildren(f, {"coefficients"});
            const auto c = xml.numbers(f, "coefficients", 2);
            return makeLinear(c[0], c[1]);
        }
        if (t == "PolynomialFunction") {
            xml.checkChildren(f, {"coefficients"});
            return makePolynomial(xml.numbers(f, "coefficients"));
        }
        if (t == "SimmSpline" || t == "NaturalCubicSpline") {
            xml.checkChildren(f, {"x", "y"});
            auto x = xml.numbers(f, "x"), y = xml.numbers(f, "y");
            return t == "SimmSpline" ? makeSimmSpline(std::move(x), std::move(y))
                                     : makeNaturalCubicSpline(std::move(x), std::move(y));
        }
        if (t == "MultiplierFunction") {
            xml.checkChildren(f, {"function", "scale"});
            FunctionPtr inner = readFunctionSlot(xml, f, "function");
            if (!inner) xml.fail(f, "missing its <function>");
            return makeMultiplier(inner, xml.number(f, "scale", 1.0));
        }
    } catch (const std::invalid_argument& e) {
        xml.fail(f, e.what());
    }
    xml.fail(f,
             "unknown function type (known: Constant, LinearFunction, PolynomialFunction, SimmSpline, "
             "NaturalCubicSpline, MultiplierFunction)");
}

FunctionPtr readFunctionSlot(const Xml& xml, pugi::xml_node parent, const char* slot) {
    if (pugi::xml_node s = parent.child(slot)) {
        std::vector<pugi::xml_node> fs;
        for (pugi::xml_node c = s.first_child(); c; c = c.next_sibling())
            if (c.type() == pugi::node_element) fs.push_back(c);
        if (fs.empty()) return nullptr;
        if (fs.size() > 1) xml.fail(s, "holds more than one function");
        return readFunction(xml, fs[0]);
    }
    for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element && isFunctionTag(c.name()) &&
            std::strcmp(c.attribute("name").value(), slot) == 0)
            return readFunction(xml, c);
    return nullptr;
}

std::string lastPathComponent(const std::string& path) {
    const auto p = path.find_last_of('/');
    return p == std::string::npos ? path : path.substr(p + 1);
}

Vec3 applyOffset(const Offset& o, const Vec3& p) {
    // R = Rx(a) Ry(b) Rz(c): apply Rz, then Ry, then Rx to p.
    double x = p[0], y = p[1], z = p[2];
    const double a = o.orientation[0], b = o.orientation[1], c = o.orientation[2];
    double x1 = std::cos(c) * x - std::sin(c) * y, y1 = std::sin(c) * x + std::cos(c) * y, z1 = z;
    double x2 = std::cos(b) * x1 + std::sin(b) * z1, y2 = y1, z2 = -std::sin(b) * x1 + std::cos(b) * z1;
    double x3 = x2, y3 = std::cos(a) * y2 - std::sin(a) * z2, z3 = std::sin(a) * y2 + std::cos(a) * z2;
    return {x3 + o.translation[0], y3 + o.translation[1], z3 + o.translation[2]};
}

}  // namespace fsim::opensim::detail
