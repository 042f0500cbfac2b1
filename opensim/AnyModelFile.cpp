#include "opensim/AnyModelFile.h"

#include "model/ModelLoader.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <fstream>
#include <sstream>

namespace fsim::opensim {

model::ModelDescription loadAnyModelFile(const std::string& path) {
    if (path.size() > 5 && path.compare(path.size() - 5, 5, ".osim") == 0)
        return toModelDescription(readOsimFile(path), false, true).description;
    std::ifstream in(path, std::ios::binary);
    if (!in) return model::loadModelFile(path);  // its error for a file that cannot be opened
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return model::loadModelFile(path);  // and for one that cannot be read
    // Read once: an overlay by its `osim:` key, anything else as the project's YAML model file.
    if (isOverlay(text.str())) return parseOverlay(text.str(), path).description;
    return model::parseModel(text.str(), path);
}

}  // namespace fsim::opensim
