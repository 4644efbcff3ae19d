// X3D side of the validator (internal): humanoids of a scene and their file-level checks.
#pragma once

#include "converters/validator/figure.h"

#include <vector>

namespace hanim::x3d {
class Scene;
struct Node;
}  // namespace hanim::x3d

namespace hanim::validate {

/// Every HAnimHumanoid (or 1.1 Humanoid proto instance) of the scene, in document order, USEs excluded.
std::vector<const x3d::Node*> findHumanoids(const x3d::Scene& scene);

/// All checks of one humanoid into `report` (which holds file and receives humanoid, version, loa).
void validateHumanoid(const x3d::Scene& scene, const x3d::Node* humanoid, bool oneHumanoid, const Options& options,
                      HumanoidReport& report);

/// version / loa / X3D version / component consistency of one humanoid (validator_version.cpp).
void checkVersion(const x3d::Scene& scene, const x3d::Node* humanoid, const HumanoidReport& report, const Figure& f);

/// File-level checks, once per file: component names against the X3D version, HAnimMotion in X3D 3.
void checkFileVersion(const x3d::Scene& scene, const Figure& f);

}  // namespace hanim::validate
