// Small helpers shared by the text packing formats (internal).
#pragma once

#include <string>
#include <vector>

namespace grainlog::text {

std::string trim(const std::string& s);
std::vector<std::string> splitWhitespace(const std::string& s);
std::vector<std::string> splitComma(const std::string& s);
// Parses the whole field as a double / integer, or throws InputError
// "FILE:LINE: FIELD = 'TEXT' is not a number".
double parseNumber(const std::string& field_text, const std::string& field, const std::string& where);
long long parseInteger(const std::string& field_text, const std::string& field, const std::string& where);
// An image counter: an integer that fits the state's int32 with room for
// the run's own crossings (|n| < 2^30).
int parseImageCounter(const std::string& field_text, const std::string& field, const std::string& where);
std::string location(const std::string& path, size_t line);
bool endsWith(const std::string& s, const std::string& suffix);

}  // namespace grainlog::text
