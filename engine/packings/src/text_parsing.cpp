#include "text_parsing.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "grainlog/vocabulary/input_error.h"

namespace grainlog::text {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitWhitespace(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!s.empty() && s.back() == ',') out.push_back("");
  return out;
}

double parseNumber(const std::string& field_text, const std::string& field, const std::string& where) {
  const char* begin = field_text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (field_text.empty() || end != begin + field_text.size() || errno == ERANGE || !std::isfinite(v))
    throw InputError(where + ": " + field + " = '" + field_text + "' is not a finite number");
  return v;
}

long long parseInteger(const std::string& field_text, const std::string& field, const std::string& where) {
  const char* begin = field_text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (field_text.empty() || end != begin + field_text.size() || errno == ERANGE)
    throw InputError(where + ": " + field + " = '" + field_text + "' is not an integer");
  return v;
}

int parseImageCounter(const std::string& field_text, const std::string& field, const std::string& where) {
  const long long v = parseInteger(field_text, field, where);
  constexpr long long kLimit = 1LL << 30;
  if (v <= -kLimit || v >= kLimit)
    throw InputError(where + ": " + field + " = " + field_text + " is out of range (|image| < 2^30)");
  return static_cast<int>(v);
}

std::string location(const std::string& path, size_t line) {
  return path + ":" + std::to_string(line);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace grainlog::text
