// The units a log or packing file's numbers are in, as its `units` text.
// Stresses are always in sigma3 = 1. A generated packing's lengths are in
// units of its size distribution's largest diameter, Dmax = 1 (its disks are
// all at most that), and its 2D mass density is 1. A packing read from a file
// keeps its own lengths and masses (nothing is rescaled): when its disks are
// larger than 1, or its masses not pi R^2, the text says so and gives its
// largest diameter.
#pragma once

#include <string>
#include <vector>

namespace grainlog::log {

std::string unitsDescription(const std::vector<double>& radius, const std::vector<double>& mass);

}  // namespace grainlog::log
