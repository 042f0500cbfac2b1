#pragma once
/// @file ExternalLoads.h
/// OpenSim's ExternalLoads file (.xml) with its data file: the ground reactions of a trial. Each
/// ExternalForce names the body it acts on, the frames its force and point are expressed in, and
/// the identifiers of its columns in the data file; OpenSim finds a quantity's columns as those
/// whose label begins with its identifier (`ground_force_v` -> ground_force_vx, _vy, _vz), and so
/// does this reader: each identifier given must match exactly three columns (x, y, z in file
/// order).
///
///     <ExternalLoads name="...">
///       <objects>
///         <ExternalForce name="RightForce">
///           <appliesForce>true</appliesForce>                         (optional, default true)
///           <applied_to_body>calcn_r</applied_to_body>                 (required)
///           <force_expressed_in_body>ground</force_expressed_in_body>  (default ground)
///           <point_expressed_in_body>ground</point_expressed_in_body>  (default ground)
///           <force_identifier>ground_force_v</force_identifier>
///           <point_identifier>ground_force_p</point_identifier>
///           <torque_identifier>ground_torque</torque_identifier>
///           <data_source_name />                                       (ignored: one data file)
///         </ExternalForce>
///       </objects>
///       <groups />
///       <datafile>subject01_walk1_grf.mot</datafile>                  (relative to the .xml)
///     </ExternalLoads>
///
/// Refused with FILE:LINE and the element: a document without ExternalLoads, an unknown element,
/// a missing applied_to_body or datafile, an ExternalForce with neither force nor torque, a point
/// without a force, an identifier that matches fewer or more than three columns, two
/// ExternalForces of one name; the data file's own errors are MotionFile.h's. checkBodies() refuses
/// a body or frame the model does not have.

#include "motion/MotionFile.h"

#include <array>
#include <string>
#include <vector>

namespace fsim::motion {

struct ExternalForce {
    std::string name;
    int line = 0;
    bool appliesForce = true;
    std::string appliedToBody;
    std::string forceExpressedIn = "ground", pointExpressedIn = "ground";
    std::string forceIdentifier, pointIdentifier, torqueIdentifier;  ///< empty: not given
    /// Column indices into ExternalLoads::data (x, y, z), -1 when the quantity is not given.
    std::array<int, 3> forceColumns{-1, -1, -1}, pointColumns{-1, -1, -1}, torqueColumns{-1, -1, -1};
    bool hasForce() const { return forceColumns[0] >= 0; }
    bool hasPoint() const { return pointColumns[0] >= 0; }
    bool hasTorque() const { return torqueColumns[0] >= 0; }
};

struct ExternalLoads {
    std::string name;
    std::string source;    ///< the .xml
    std::string dataFile;  ///< as resolved from the .xml's folder
    MotionTable data;
    std::vector<ExternalForce> forces;
};

/// Throws MotionError.
ExternalLoads readExternalLoads(const std::string& path);
/// Same from the .xml's text; `path` names it and locates the data file.
ExternalLoads parseExternalLoads(const std::string& text, const std::string& path);

/// Throws MotionError ("FILE:LINE: <ExternalForce name="x">: ...") unless every applied_to_body and
/// expressed-in frame is `ground` or one of `bodies`.
void checkBodies(const ExternalLoads& loads, const std::vector<std::string>& bodies);

}  // namespace fsim::motion
