#pragma once
/// @file OsimXml.h
/// The reader's XML helpers (internal to opensim/): line numbers from pugixml's offsets, values
/// with file:line messages, and the check that an element has no child the reader does not know.

#include "opensim/OsimModel.h"
#include "opensim/OsimReader.h"

#include <pugixml.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace fsim::opensim::detail {

class Xml {
public:
    Xml(std::string file, const std::string& text);
    const std::string& getFile() const { return m_file; }

    /// 1-based line of the node's start in the file (pugixml gives a byte offset).
    int lineOf(pugi::xml_node n) const;
    /// `<Tag name="x">` or `<Tag>`.
    static std::string label(pugi::xml_node n);
    /// Throws OsimError "FILE:LINE: <Tag name="x">: message".
    [[noreturn]] void fail(pugi::xml_node n, const std::string& message) const;
    /// Throws OsimError "FILE:LINE: <Owner name="x">: <field> message", LINE that of the field.
    [[noreturn]] void failField(pugi::xml_node owner, const char* field, const std::string& message) const;

    /// Trimmed text of child `field` ("" when absent).
    static std::string text(pugi::xml_node parent, const char* field);
    /// The finite number in child `field`; if absent, `fallback` or (when none) an error.
    double number(pugi::xml_node parent, const char* field) const;
    double number(pugi::xml_node parent, const char* field, double fallback) const;
    /// Every number in child `field` (whitespace separated), each finite; `count` > 0 demands that many.
    std::vector<double> numbers(pugi::xml_node parent, const char* field, int count = -1) const;
    /// A control bound in child `field`: a finite number, or an infinity as OpenSim writes it
    /// (inf, Inf, infinity, with a sign); `fallback` when absent.
    double control(pugi::xml_node parent, const char* field, double fallback) const;
    Vec3 vec3(pugi::xml_node parent, const char* field) const;
    Vec3 vec3(pugi::xml_node parent, const char* field, const Vec3& fallback) const;
    bool boolean(pugi::xml_node parent, const char* field, bool fallback) const;
    /// An element child that must be there.
    pugi::xml_node need(pugi::xml_node parent, const char* field) const;

    /// Elements OpenSim uses only for display: skipped wherever they appear.
    static bool isVisual(const std::string& tag);
    /// Fails on the first element child that is neither in `known` nor visual.
    void checkChildren(pugi::xml_node n, std::initializer_list<const char*> known) const;
    /// The element children of a set's <objects> (checks the set holds only objects and groups).
    std::vector<pugi::xml_node> objectsOf(pugi::xml_node set) const;

private:
    std::string m_file;
    std::vector<std::ptrdiff_t> m_lineStarts;
};

/// The function in slot `slot` of `parent`: a child <slot> wrapping one function element (3.x
/// and 4.x), or a function element with name="slot" (4.x). Null when there is none.
FunctionPtr readFunctionSlot(const Xml& xml, pugi::xml_node parent, const char* slot);
/// A function element: Constant, LinearFunction, PolynomialFunction, SimmSpline,
/// NaturalCubicSpline, MultiplierFunction.
FunctionPtr readFunction(const Xml& xml, pugi::xml_node f);

/// The last component of a socket path ("/bodyset/femur_r" -> "femur_r", "../x" -> "x").
std::string lastPathComponent(const std::string& path);

/// p_B = R(o) p + t for an Offset (body-fixed X-Y-Z angles).
Vec3 applyOffset(const Offset& o, const Vec3& p);

}  // namespace fsim::opensim::detail
