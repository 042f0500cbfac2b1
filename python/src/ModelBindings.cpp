// fatiguesim.load_model / parse_model, the Model with its bodies, joints, coordinates, drivers,
// loads and muscles, and ModelError (file, line and field of a problem in a model file).
#include "python/src/Bindings.h"
#include "python/src/PyModel.h"

#include "formulations/Formulation.h"
#include "formulations/MuscleGeometryCheck.h"
#include "model/ModelLoader.h"
#include "muscle/FatigueModel.h"
#include "opensim/AnyModelFile.h"
#include "opensim/OsimReader.h"

#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace fsim::python {

namespace {

/// The coordinate labels ("elbow", "shoulder_1", ...) of one joint, in q order.
std::vector<std::string> jointCoordinates(const model::ModelDescription& d, int joint) {
    std::vector<std::string> out;
    for (const auto& c : formulations::coordinateLayout(d))
        if (c.joint == joint) out.push_back(c.label);
    return out;
}

std::string functionRepr(const model::TimeFunction& f) {
    switch (f.getType()) {
        case model::TimeFunction::Type::Constant:
            return "constant " + std::to_string(f.getConstantValue());
        case model::TimeFunction::Type::Sinusoid:
            return "sinusoid mean " + std::to_string(f.getMean()) + " amplitude " + std::to_string(f.getAmplitude()) +
                   " frequency " + std::to_string(f.getFrequency()) + " Hz phase " + std::to_string(f.getPhase());
        case model::TimeFunction::Type::Spline:
            return "spline through " + std::to_string(f.getTimes().size()) + " knots";
        case model::TimeFunction::Type::Piecewise:
            return "piecewise polynomial of degree " + std::to_string(f.getDegree()) + " on " +
                   std::to_string(f.getTimes().size()) + " breaks";
    }
    return "?";
}

PyModel wrap(model::ModelDescription d) {
    return PyModel{std::make_shared<const model::ModelDescription>(std::move(d))};
}

}  // namespace

void bindModel(py::module_& m) {
    // ModelError(ValueError): the loader's error with its location as attributes.
    static py::exception<model::ModelError> modelError(m, "ModelError", PyExc_ValueError);
    modelError.doc() =
        "A problem in a model file. str(e) is 'FILE:LINE: FIELD: MESSAGE' as the command-line tool prints it; "
        "the attributes file (str), line (int, 1-based; 0 if unknown), field (str, a path such as "
        "'muscles[0].path[1].body'; '' when the problem is not about one field) and message (str, without the "
        "location) give the parts.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const model::ModelError& e) {
            py::object err = py::reinterpret_borrow<py::object>(modelError.ptr())(e.what());
            err.attr("file") = e.file();
            err.attr("line") = e.line();
            err.attr("field") = e.field();
            err.attr("message") = e.message();
            PyErr_SetObject(modelError.ptr(), err.ptr());
        }
    });
    // OsimError(ValueError): an .osim file the reader refuses or an element the model description
    // cannot express; str(e) is 'FILE:LINE: <Element name="x">: message'.
    static py::exception<opensim::OsimError> osimError(m, "OsimError", PyExc_ValueError);
    osimError.doc() =
        "A problem in an OpenSim .osim file: an element the reader does not understand or refuses (a NaN mass, a "
        "path point on a missing body), or one the model description cannot express (e.g. a planar joint). "
        "str(e) is 'FILE:LINE: <Element name=\"x\">: message'.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const opensim::OsimError& e) {  // also OsimMappingError
            PyErr_SetString(osimError.ptr(), e.what());
        }
    });

    using model::Body;
    py::class_<Body>(m, "Body", "A rigid body of a model (read-only; SI units, body frame).")
        .def_readonly("name", &Body::name)
        .def_readonly("mass", &Body::mass, "Mass [kg].")
        .def_readonly("center_of_mass", &Body::centerOfMass, "Centre of mass [m], body frame.")
        .def_readonly("inertia", &Body::inertia,
                      "Inertia about the centre of mass in body axes [kg m^2], 3x3 rows (I_xy = -integral(x y dm)).")
        .def_property_readonly(
            "points",
            [](const Body& b) {
                py::dict d;
                for (const auto& p : b.points) d[py::str(p.name)] = p.location;
                return d;
            },
            "Named points {name: [x, y, z]} [m], body frame.")
        .def_readonly("line", &Body::line, "Line in the model file (1-based).")
        .def("__repr__", [](const Body& b) { return "<Body " + b.name + " " + std::to_string(b.mass) + " kg>"; });

    using model::Joint;
    py::class_<Joint>(m, "Joint", "A joint between a parent and a child body (read-only).")
        .def_readonly("name", &Joint::name)
        .def_property_readonly(
            "type", [](const Joint& j) { return j.typeName(); },
            "'fixed', 'revolute', 'universal', 'spherical', 'weld', 'planar' or 'custom'.")
        .def_readonly("parent", &Joint::parent, "Parent body name ('ground' allowed).")
        .def_readonly("child", &Joint::child, "Child body name.")
        .def_readonly("initial_angles", &Joint::initialAngles, "Initial coordinates [rad, or m if translational].")
        .def_readonly("initial_rates", &Joint::initialRates, "Initial coordinate rates [rad/s, or m/s].")
        .def_readonly("coordinate_names", &Joint::coordinateNames,
                      "Names of a planar or custom joint's coordinates (empty for the other types).")
        .def_property_readonly(
            "motions",
            [](const Joint& j) {
                py::list out;
                for (model::MotionType t : j.motion) out.append(model::toString(t));
                return out;
            },
            "Per coordinate: 'rotational' or 'translational'.")
        .def_property_readonly(
            "ranges",
            [](const Joint& j) {
                py::list out;
                for (const auto& r : j.ranges)
                    out.append(r ? py::object(py::make_tuple(r->lo, r->hi)) : py::object(py::none()));
                return out;
            },
            "Per coordinate (lo, hi) [rad or m], or None where the file gives no range.")
        .def_readonly("line", &Joint::line, "Line in the model file (1-based).")
        .def("__repr__", [](const Joint& j) {
            return "<Joint " + j.name + " " + j.typeName() + " " + j.parent + " -> " + j.child + ">";
        });

    using model::Driver;
    py::class_<Driver>(m, "Driver", "A rheonomic driver: one joint coordinate follows angle(t) [rad] (read-only).")
        .def_readonly("name", &Driver::name)
        .def_readonly("joint", &Driver::joint)
        .def_readonly("coordinate", &Driver::coordinate, "Coordinate index within the joint (0-based).")
        .def_readonly("bounded_effort", &Driver::boundedEffort,
                      "True: |driver effort| <= eps, so the muscles must produce the motion (paper Eq. 17).")
        .def_readonly("eps", &Driver::eps, "Effort bound [N m].")
        .def(
            "angle", [](const Driver& d, double t, int order) { return d.angle.evaluate(t, order); }, "t"_a,
            "derivative"_a = 0,
            "The driven angle [rad] (or its first or second time derivative, rad/s^k) at time t [s].")
        .def_property_readonly(
            "motion", [](const Driver& d) { return functionRepr(d.angle); },
            "The angle function in words (SI: rad, Hz, rad).")
        .def_readonly("line", &Driver::line)
        .def("__repr__",
             [](const Driver& d) { return "<Driver " + d.joint + "[" + std::to_string(d.coordinate) + "]>"; });

    using model::PointLoad;
    py::class_<PointLoad>(m, "Load", "A point force F(t) = scale(t) * force on a body (read-only).")
        .def_readonly("name", &PointLoad::name)
        .def_readonly("body", &PointLoad::body)
        .def_readonly("point", &PointLoad::point, "Application point [m], body frame.")
        .def_readonly("force", &PointLoad::force, "[N], in ground axes, or body axes when frame is 'body'.")
        .def_property_readonly(
            "frame",
            [](const PointLoad& l) { return std::string(l.frame == model::LoadFrame::Ground ? "ground" : "body"); })
        .def_readonly("line", &PointLoad::line);

    using model::Muscle;
    py::class_<Muscle>(m, "Muscle", "A Hill-type muscle on a via-point path, with fatigue rates (read-only; SI units).")
        .def_property_readonly("name", [](const Muscle& x) { return x.parameters.name; })
        .def_property_readonly(
            "max_isometric_force", [](const Muscle& x) { return x.parameters.maxIsometricForce; }, "F0 [N].")
        .def_property_readonly(
            "optimal_fiber_length", [](const Muscle& x) { return x.parameters.optimalFiberLength; }, "l_opt [m].")
        .def_property_readonly(
            "tendon_slack_length", [](const Muscle& x) { return x.parameters.tendonSlackLength; }, "l_s [m].")
        .def_property_readonly(
            "pennation_angle_at_optimal", [](const Muscle& x) { return x.parameters.pennationAngleAtOptimal; },
            "alpha0 [rad]: the pennation angle at the optimal fibre length (fixed-width pennation; 0: none).")
        .def_property_readonly(
            "max_contraction_velocity", [](const Muscle& x) { return x.parameters.maxContractionVelocity; },
            "v_max [optimal fiber lengths per second].")
        .def_property_readonly(
            "specific_tension", [](const Muscle& x) { return x.parameters.specificTension; },
            "[Pa]; PCSA = F0 / specific tension, stress sigma = F_CE / PCSA.")
        .def_property_readonly(
            "fatigue", [](const Muscle& x) { return FatigueModel(x.fatigue, x.parameters.name); },
            "The muscle's FatigueModel (rates in 1/s).")
        .def_readonly("fatigue_preset", &Muscle::fatiguePreset, "Preset the rates came from ('' if explicit).")
        .def_property_readonly(
            "initial_state",
            [](const Muscle& x) {
                return std::array<double, 3>{x.initialState.MA, x.initialState.MR, x.initialState.MF};
            },
            "(MA, MR, MF) at the analysis start time.")
        .def_property_readonly(
            "path",
            [](const Muscle& x) {
                py::list out;
                for (const auto& p : x.path) out.append(py::make_tuple(p.body, p.location));
                return out;
            },
            "Origin, via points, insertion: [(body, [x, y, z] m in that body's frame), ...].")
        .def_readonly("line", &Muscle::line)
        .def("__repr__", [](const Muscle& x) {
            return "<Muscle " + x.parameters.name + " F0 " + std::to_string(x.parameters.maxIsometricForce) + " N>";
        });

    py::class_<PyModel>(m, "Model",
                        "A model read from a model file (YAML; model/README.md documents every field) and checked. "
                        "Read-only; pass it to ida(), simulate() or validate(). SI units and radians throughout.")
        .def_property_readonly("name", [](const PyModel& p) { return p.get().name; })
        .def_property_readonly("description", [](const PyModel& p) { return p.get().description; })
        .def_property_readonly(
            "source", [](const PyModel& p) { return p.get().sourceName; }, "The file it was read from.")
        .def_property_readonly(
            "gravity", [](const PyModel& p) { return p.get().gravity; }, "[m/s^2], ground axes.")
        .def_property_readonly("bodies", [](const PyModel& p) { return p.get().bodies; })
        .def_property_readonly("joints", [](const PyModel& p) { return p.get().joints; })
        .def_property_readonly("drivers", [](const PyModel& p) { return p.get().drivers; })
        .def_property_readonly("loads", [](const PyModel& p) { return p.get().loads; })
        .def_property_readonly("muscles", [](const PyModel& p) { return p.get().muscles; })
        .def_property_readonly(
            "coordinates",
            [](const PyModel& p) {
                std::vector<std::string> out;
                for (const auto& c : formulations::coordinateLayout(p.get())) out.push_back(c.label);
                return out;
            },
            "Joint coordinate labels in q order (joints in file order): 'elbow' for a one-coordinate joint, "
            "'shoulder_1', ... otherwise. Result columns are named after them ('elbow.q[rad]').")
        .def(
            "joint_coordinates",
            [](const PyModel& p, const std::string& joint) {
                const int j = p.get().findJoint(joint);
                if (j < 0) throw py::key_error("no joint '" + joint + "' in model '" + p.get().name + "'");
                return jointCoordinates(p.get(), j);
            },
            "joint"_a, "The coordinate labels of one joint.")
        .def_property_readonly(
            "topology", [](const PyModel& p) { return p.get().graph.describe(p.get().joints); },
            "How the joints connect the bodies, in words.")
        .def_property_readonly(
            "analysis",
            [](const PyModel& p) {
                const auto& a = p.get().analysis;
                return py::dict("start_time"_a = a.startTime, "end_time"_a = a.endTime, "frame_rate"_a = a.frameRate,
                                "formulation"_a = model::toString(a.formulation), "cost"_a = model::toString(a.cost),
                                "cost_power"_a = a.costPower);
            },
            "The file's analysis section: start_time, end_time [s], frame_rate [Hz], formulation, cost, cost_power.")
        .def("__repr__", [](const PyModel& p) {
            const auto& d = p.get();
            return "<Model " + d.name + ": " + std::to_string(d.bodies.size()) + " bodies, " +
                   std::to_string(d.coordinateCount()) + " coordinates, " + std::to_string(d.muscles.size()) +
                   " muscles, from " + d.sourceName + ">";
        });

    m.def(
        "load_model",
        [](const py::object& path) {
            const std::string p = py::str(py::module_::import("os").attr("fspath")(path));
            model::ModelDescription desc = opensim::loadAnyModelFile(p);
            formulations::checkMuscleGeometry(desc);
            return wrap(std::move(desc));
        },
        "path"_a,
        "Reads and checks a model file: the project's YAML (model/README.md), an OpenSim .osim (default fatigue "
        "rates) or a YAML overlay that adds fatigue, drivers and loads to an .osim (opensim/README.md). Raises "
        "ModelError (a ValueError) with file, line and field for a problem in a YAML file, also when the file "
        "cannot be read, and OsimError (a ValueError) naming the file, line and element for an .osim; nothing "
        "physically impossible is accepted.");
    m.def(
        "parse_model",
        [](const std::string& text, const std::string& source) {
            model::ModelDescription desc = model::parseModel(text, source);
            formulations::checkMuscleGeometry(desc);
            return wrap(std::move(desc));
        },
        "text"_a, "source"_a = "<string>",
        "Reads and checks model text (YAML) as load_model() does; `source` names it in errors and Model.source.");
}

}  // namespace fsim::python
