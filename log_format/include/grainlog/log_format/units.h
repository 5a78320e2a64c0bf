// The units a log or packing file's numbers are in, as its `units` text.
// Stresses are always in sigma3 = 1. A generated packing has Dmax = 1 and
// 2D mass density 1; a packing read from a file keeps its own lengths and
// masses (nothing is rescaled), and the text says so with its Dmax.
#pragma once

#include <string>
#include <vector>

namespace grainlog::log {

std::string unitsDescription(const std::vector<double>& radius, const std::vector<double>& mass);

}  // namespace grainlog::log
