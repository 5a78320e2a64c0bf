#include "grainlog/log_format/run_id.h"

#include <algorithm>
#include <boost/crc.hpp>
#include <boost/program_options/options_description.hpp>
#include <boost/program_options/parsers.hpp>
#include <cctype>
#include <cstdio>
#include <map>
#include <sstream>

#include "grainlog/log_format/format_error.h"
#include "grainlog/vocabulary/assertions.h"
#include "grainlog/vocabulary/config_keys.h"

namespace grainlog::log {
namespace {

using Crc64 = boost::crc_optimal<64, 0x42F0E1EBA9EA3693ull, ~0ull, ~0ull, true, true>;  // CRC-64/XZ

void addDoubles(Crc64& crc, const std::vector<double>& values) {
  crc.process_bytes(values.data(), values.size() * sizeof(double));
}

std::string hexOf(uint64_t checksum) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(checksum));
  return text;
}

}  // namespace

// Definition 1 is fixed as the logs that follow it were written, apart
// from the key table's roles, which may grow.
bool notInRunIdentity(const std::string& key) {
  return key.rfind("output.", 0) == 0 || key == "run.threads" || key == "run.max_steps" ||
         key == "numerics.pair_kernel";
}

const std::map<std::string, std::string>& keysWrittenOnlyAwayFromDefault() {
  static const std::map<std::string, std::string> keys = quietKeyDefaults();
  return keys;
}

std::map<std::string, std::string> settingKeys(const std::string& ini) {
  std::istringstream in(ini);
  const boost::program_options::options_description none;
  std::map<std::string, std::string> keys;
  for (const auto& option : boost::program_options::parse_config_file(in, none, true).options)
    keys[option.string_key] = option.value.empty() ? "" : option.value.front();
  return keys;
}

std::map<std::string, std::string> settingKeysInEffect(const std::string& config_ini) {
  std::map<std::string, std::string> keys = settingKeys(config_ini);
  for (const auto& [key, value] : keysWrittenOnlyAwayFromDefault()) keys.emplace(key, value);
  return keys;
}

std::string runIdentity(const std::string& config_ini) {
  return runIdentityOfKeys(settingKeys(config_ini));
}

std::string runIdentityOfKeys(const std::map<std::string, std::string>& keys) {
  std::string identity;
  for (const auto& [key, value] : keys)
    if (!notInRunIdentity(key)) identity += key + " = " + value + "\n";
  return identity;
}

namespace {

std::string idOfIdentity(const std::string& identity, const std::vector<double>& radius,
                         const std::vector<double>& mass) {
  static_assert(sizeof(double) == 8, "the id hashes float64 bytes");
  Crc64 crc;
  crc.process_bytes(identity.data(), identity.size());
  addDoubles(crc, radius);
  addDoubles(crc, mass);
  return hexOf(crc.checksum());
}

}  // namespace

std::string runIdOf(const std::string& config_ini, const std::vector<double>& radius, const std::vector<double>& mass) {
  return idOfIdentity(runIdentity(config_ini), radius, mass);
}

std::string readKeysIdentity(const std::string& config_ini) {
  const std::map<std::string, std::string> keys = settingKeysInEffect(config_ini);
  std::string identity;
  for (const auto& [key, value] : keys)
    if (runReadsKey(key, keys)) identity += key + " = " + value + "\n";
  return identity;
}

std::string runIdOf(const RunIdInputs& in) {
  if (in.definition == 1) return runIdOf(in.config_ini, in.radius, in.mass);
  GRAINLOG_ASSERT(in.definition == 2, "a run id definition this library knows");
  return idOfIdentity("run id 2\n" + readKeysIdentity(in.config_ini) + "initial state = " + in.initial_state + "\n",
                      in.radius, in.mass);
}

bool runIdNames(const std::string& run_id, const RunIdInputs& in) {
  if (in.definition != 1) return runIdOf(in) == run_id;
  const std::map<std::string, std::string> keys = settingKeys(in.config_ini);
  if (idOfIdentity(runIdentityOfKeys(keys), in.radius, in.mass) == run_id) return true;
  const auto kernel = keys.find("numerics.pair_kernel");
  if (kernel == keys.end()) return false;
  std::string identity;  // the first definition's: every key but output.*, run.threads, run.max_steps
  for (const auto& [key, value] : keys)
    if (!notInRunIdentity(key) || key == kernel->first) identity += key + " = " + value + "\n";
  return idOfIdentity(identity, in.radius, in.mass) == run_id;
}

std::string stateDigest(const StateRecord& s) {
  Crc64 crc;
  auto add = [&](const auto& values) {
    crc.process_bytes(values.data(), values.size() * sizeof(values[0]));
  };
  add(s.cell.h);
  add(s.cell.hdot);
  for (const auto* column : {&s.sx, &s.sy, &s.ux, &s.uy, &s.spin}) add(*column);
  add(s.image_x);
  add(s.image_y);
  add(s.contact_key);
  add(s.contact_ft);
  add(s.contact_flags);
  return hexOf(crc.checksum());
}

std::string macroSeriesDigest(const std::vector<MacroRow>& rows) {
  if (rows.empty()) return "";
  const std::vector<uint8_t> bytes = encodeMacro(rows);
  Crc64 crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return hexOf(crc.checksum());
}

uint64_t streamTagOf(const std::string& run_id, int stream_major) {
  if (run_id.empty()) return 0;
  if (run_id.size() != 16 || !std::all_of(run_id.begin(), run_id.end(), [](char c) { return std::isxdigit(c); }))
    throw FormatError("run id '" + run_id + "' is not 16 hex digits");
  const uint64_t id = std::stoull(run_id, nullptr, 16);
  const uint64_t tag = stream_major >= 2 ? id : (id & 0xffffffffu);
  return tag != 0 ? tag : 1u;
}

}  // namespace grainlog::log
