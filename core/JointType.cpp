#include "core/JointType.h"

#include <stdexcept>

namespace fsim::core {

const char* toString(JointType type) {
    switch (type) {
        case JointType::Weld:
            return "weld";
        case JointType::Revolute:
            return "revolute";
        case JointType::Universal:
            return "universal";
        case JointType::Spherical:
            return "spherical";
        case JointType::Planar:
            return "planar";
        case JointType::Custom:
            return "custom";
    }
    return "?";
}

int coordinateCount(JointType type) {
    switch (type) {
        case JointType::Weld:
            return 0;
        case JointType::Revolute:
            return 1;
        case JointType::Universal:
            return 2;
        case JointType::Spherical:
        case JointType::Planar:
            return 3;
        case JointType::Custom:
            throw std::invalid_argument("a custom joint's coordinates are its own list, not its type's");
    }
    return 0;
}

}  // namespace fsim::core
