#pragma once
// Builds a RobotModel from a URDF (urdfdom) and the names in a RobotSpec.
//
// urdfdom logs through console_bridge, whose default handler prints to stdout and stderr; while
// parsing, the loader routes those messages into the error it throws instead, so nothing is
// printed (the language server speaks JSON-RPC on stdout).

#include "world/robot_model.h"

#include <string_view>

namespace rcl::verifier {

/// Reads spec.urdf (at most kMaxUrdfBytes) and builds the model. Throws LoadError.
RobotModel loadRobotModel(const RobotSpec& spec);

/// The same from URDF text; spec.urdf only names the text in errors.
RobotModel parseRobotModel(std::string_view urdfXml, const RobotSpec& spec);

} // namespace rcl::verifier
