// An object's fitted numbers as a parameter vector for the scene fit (sim/scene_fit.hpp says which numbers
// each shape fits): encode, decode into a valid object (sizes kept positive, a handle kept on the body), and
// names for reports. Internal to ildvs_sim.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace ildvs::sim {

// How many numbers `prior`'s shape fits.
Eigen::Index object_parameter_count(const SceneObject& prior);

// The fitted numbers of `object` (of the prior's shape) into x[0, count).
void encode_object(const SceneObject& object, double* x);

// `prior` with the fitted numbers x[0, count) put in, made valid.
SceneObject decode_object(const SceneObject& prior, const double* x);

// One name per number ("position x m", "handle yaw rad", ...).
std::vector<std::string> object_parameter_names(const SceneObject& prior);

}  // namespace ildvs::sim
