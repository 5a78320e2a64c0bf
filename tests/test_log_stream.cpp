// The run log's stream and header, as log_format writes and reads them:
// every record type round-trips exactly; a stream cut at any byte or with
// any byte damaged reads as a clean prefix of its blocks, never as wrong
// data; a newer format is refused by name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <tuple>

#include "builders.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "grainlog/engine/protocols/protocols.h"
#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/records.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/state_file.h"

namespace fs = std::filesystem;
using namespace grainlog::log;
using grainlog::MacroRow;
using grainlog::RunPhase;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("grainlog_stream_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::vector<uint8_t> readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

void writeBytes(const fs::path& p, const std::vector<uint8_t>& bytes, size_t count) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(count));
}

// Events as the engine makes them: sorted by step then ids, mostly on the
// Coulomb cone (mu fn), some off it.
std::vector<SlipEvent> randomEvents(std::mt19937_64& rng, int64_t first_step, size_t count, double mu) {
  std::vector<SlipEvent> events;
  int64_t step = first_step;
  std::uniform_int_distribution<uint32_t> id(0, 40000);
  std::exponential_distribution<float> force(1.0f);
  for (size_t k = 0; k < count; ++k) {
    if (rng() % 3 == 0) step += static_cast<int64_t>(rng() % 50);
    SlipEvent e;
    e.step = step;
    e.i = id(rng);
    e.j = e.i + 1 + static_cast<uint32_t>(rng() % 3000);
    e.fn = force(rng);
    const float on_cone = static_cast<float>(mu * e.fn);
    e.ft = rng() % 7 == 0 ? force(rng) : (rng() % 2 ? on_cone : -on_cone);
    events.push_back(e);
  }
  std::sort(events.begin(), events.end(), [](const SlipEvent& a, const SlipEvent& b) {
    return std::tie(a.step, a.i, a.j) < std::tie(b.step, b.i, b.j);
  });
  return events;
}

bool sameEvent(const SlipEvent& a, const SlipEvent& b) {
  return a.step == b.step && a.i == b.i && a.j == b.j && std::memcmp(&a.fn, &b.fn, 4) == 0 &&
         std::memcmp(&a.ft, &b.ft, 4) == 0;
}

MacroRow macroRow(int64_t step, RunPhase phase) {
  MacroRow m;
  m.step = step;
  m.time = 0.1 * static_cast<double>(step);
  m.sigma_xx = 1.0 + 1e-9 * static_cast<double>(step);
  m.sigma_yy = 2.5;
  m.sigma_xy = -3e-7;
  m.tau = 1.2345678901234567;
  m.eps1 = 1e-5 / 3.0;
  m.dS_S0 = -1e-3;
  m.inertial_number = 4e-5;
  m.phi = 0.84;
  m.z_star = 4.1;
  m.rattler_fraction = 0.05;
  m.sliding_fraction = 0.01;
  m.contacts = 5000 + step;
  m.kinetic_energy = 1e-9;
  m.phase = phase;
  return m;
}

// A stream of several event and macro blocks, and what it holds block by block.
struct SmallStream {
  fs::path path;
  std::vector<std::vector<SlipEvent>> event_blocks;
};

SmallStream writeSmallStream(const std::string& name) {
  SmallStream s;
  s.path = scratch(name);
  fs::remove(s.path);
  std::mt19937_64 rng(7);
  BlockWriter writer(s.path.string(), 0x5eed);
  int64_t step = 1;
  for (int b = 0; b < 4; ++b) {
    std::vector<SlipEvent> events = randomEvents(rng, step, 20 + 15 * static_cast<size_t>(b), 0.5);
    const int64_t last = events.back().step;
    writer.append(RecordType::kInterval, step, last,
                  encodeInterval(events, step, 0.5, kExactForceBits, {macroRow(last, RunPhase::kBiaxial)}));
    s.event_blocks.push_back(events);
    step = last + 1;
  }
  return s;
}

// Reads every intact block; the events in order.
std::vector<std::vector<SlipEvent>> readEventBlocks(const fs::path& path, StreamEnd& end) {
  std::vector<std::vector<SlipEvent>> blocks;
  BlockReader reader(path.string());
  BlockInfo info;
  std::vector<uint8_t> payload;
  while (reader.next(info, payload))
    if (info.type == RecordType::kInterval)
      blocks.push_back(decodeInterval(payload, info.first_step, info.last_step, "test").events);
  end = reader.end();
  return blocks;
}

void expectPrefix(const std::vector<std::vector<SlipEvent>>& got, const std::vector<std::vector<SlipEvent>>& full,
                  const std::string& where) {
  ASSERT_LE(got.size(), full.size()) << where;
  for (size_t b = 0; b < got.size(); ++b) {
    ASSERT_EQ(got[b].size(), full[b].size()) << where;
    for (size_t k = 0; k < got[b].size(); ++k) ASSERT_TRUE(sameEvent(got[b][k], full[b][k])) << where;
  }
}

}  // namespace

TEST(LogRecords, SlipEventsRoundTripExactlyOnAndOffTheCone) {
  std::mt19937_64 rng(1);
  for (double mu : {1.0, 0.3, 0.0}) {
    const std::vector<SlipEvent> events = randomEvents(rng, 1000, 5000, mu);
    const std::vector<uint8_t> bytes = encodeSlipEvents(events, 1000, mu);
    const std::vector<SlipEvent> back = decodeSlipEvents(bytes, 1000, "test");
    ASSERT_EQ(back.size(), events.size());
    for (size_t k = 0; k < events.size(); ++k)
      ASSERT_TRUE(sameEvent(back[k], events[k]))
          << "mu " << mu << " event " << k << ": " << back[k].step << " " << events[k].step << " " << back[k].j << " "
          << events[k].j << " " << back[k].ft << " " << events[k].ft;
  }
}

TEST(LogRecords, ChatteringPairsRoundTripThroughTheRecentPairList) {
  // Onsets drawn from 100 pairs: repeats at every rank, and beyond the
  // list's reach (64), as contacts at the Coulomb limit produce them.
  std::mt19937_64 rng(5);
  std::vector<SlipEvent> events;
  int64_t step = 10;
  for (int k = 0; k < 20000; ++k) {
    step += static_cast<int64_t>(rng() % 3);
    SlipEvent e;
    e.step = step;
    e.i = static_cast<uint32_t>(1000 + 7 * (rng() % 100));
    e.j = e.i + 1 + static_cast<uint32_t>(e.i % 5);
    e.fn = 0.5f + static_cast<float>(rng() % 1000) * 1e-3f;
    e.ft = rng() % 2 ? e.fn : -e.fn;
    if (!events.empty() && events.back().step == e.step && events.back().i >= e.i) continue;  // keep (step, i) order
    events.push_back(e);
  }
  const std::vector<MacroRow> rows{macroRow(step, RunPhase::kBiaxial)};
  const IntervalRecord back = decodeInterval(encodeInterval(events, 10, 1.0, kExactForceBits, rows), 10, step, "test");
  ASSERT_EQ(back.events.size(), events.size());
  for (size_t k = 0; k < events.size(); ++k) ASSERT_TRUE(sameEvent(back.events[k], events[k])) << "event " << k;
  ASSERT_EQ(back.macro.size(), 1u);
  EXPECT_EQ(back.macro[0].step, step);
  EXPECT_LT(encodeSlipEvents(events, 10, 1.0).size(), 8 * events.size()) << "repeats cost less than a full pair";
}

TEST(LogRecords, OnConeForceCostsNoBytes) {
  std::mt19937_64 rng(2);
  std::vector<SlipEvent> events = randomEvents(rng, 0, 2000, 1.0);
  for (SlipEvent& e : events) e.ft = e.fn;  // all on the cone
  std::vector<SlipEvent> off = events;
  for (SlipEvent& e : off) e.ft = 0.5f * e.fn;
  EXPECT_LE(encodeSlipEvents(events, 0, 1.0).size() + 4 * events.size(), encodeSlipEvents(off, 0, 1.0).size());
}

TEST(LogRecords, MacroRowsRoundTripExactly) {
  std::vector<MacroRow> rows{macroRow(0, RunPhase::kPrepare), macroRow(1000, RunPhase::kBiaxial),
                             macroRow(123456789012, RunPhase::kBiaxial)};
  const std::vector<MacroRow> back = decodeMacro(encodeMacro(rows), "test");
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].step, rows[k].step);
    EXPECT_EQ(back[k].phase, rows[k].phase);
    EXPECT_EQ(back[k].contacts, rows[k].contacts);
    EXPECT_EQ(std::memcmp(&back[k].time, &rows[k].time, sizeof(double) * 7), 0);
    EXPECT_EQ(back[k].kinetic_energy, rows[k].kinetic_energy);
    EXPECT_EQ(back[k].sliding_fraction, rows[k].sliding_fraction);
  }
}

TEST(LogRecords, MalformedPayloadsAreErrorsNotData) {
  std::mt19937_64 rng(3);
  const std::vector<SlipEvent> events = randomEvents(rng, 0, 300, 1.0);
  const std::vector<uint8_t> bytes = encodeSlipEvents(events, 0, 1.0);
  for (size_t cut = 0; cut < bytes.size(); cut += 7) {
    const std::vector<uint8_t> part(bytes.begin(), bytes.begin() + static_cast<long>(cut));
    EXPECT_THROW(decodeSlipEvents(part, 0, "test"), FormatError) << "cut at " << cut;
  }
  std::vector<uint8_t> macro = encodeMacro({macroRow(5, RunPhase::kBiaxial)});
  // A row's phase is a word of the run's phases: "biaxial" (the payload's
  // last seven bytes) made "shaking" is no phase.
  std::vector<uint8_t> foreign_phase = macro;
  const std::string shaking = "shaking";
  std::copy(shaking.begin(), shaking.end(), foreign_phase.end() - 7);
  try {
    decodeMacro(foreign_phase, "test");
    ADD_FAILURE() << "a row of phase 'shaking' was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("test: phase 'shaking' is none of prepare or biaxial"), std::string::npos)
        << e.what();
  }
  macro.resize(macro.size() - 3);
  EXPECT_THROW(decodeMacro(macro, "test"), FormatError);
}

TEST(LogStream, BlocksRoundTripWithSteps) {
  const SmallStream s = writeSmallStream("roundtrip.glog");
  StreamEnd end;
  const auto blocks = readEventBlocks(s.path, end);
  EXPECT_EQ(end.kind, StreamEnd::kClean);
  ASSERT_EQ(blocks.size(), s.event_blocks.size());
  expectPrefix(blocks, s.event_blocks, "intact stream");
}

TEST(LogStream, TruncatedAtEveryOffsetReadsACleanPrefix) {
  const SmallStream s = writeSmallStream("truncate_src.glog");
  const std::vector<uint8_t> bytes = readBytes(s.path);
  const fs::path cut = scratch("truncated.glog");
  size_t clean_ends = 0;
  for (size_t n = 0; n <= bytes.size(); ++n) {
    writeBytes(cut, bytes, n);
    StreamEnd end;
    const auto blocks = readEventBlocks(cut, end);
    expectPrefix(blocks, s.event_blocks, "cut at " + std::to_string(n));
    ASSERT_NE(end.kind, StreamEnd::kCorrupt) << "a cut is not corruption (byte " << n << "): " << end.message;
    if (end.kind == StreamEnd::kClean) {
      ++clean_ends;
    } else {
      EXPECT_LE(end.offset, n);
      EXPECT_NE(end.message.find(std::to_string(end.offset)), std::string::npos) << end.message;
    }
  }
  EXPECT_EQ(clean_ends, s.event_blocks.size() + 1) << "clean exactly at block boundaries";
}

TEST(LogStream, FlippedBytesAreDetectedWithTheirBlockOffset) {
  const SmallStream s = writeSmallStream("flip_src.glog");
  const std::vector<uint8_t> bytes = readBytes(s.path);
  const fs::path damaged = scratch("flipped.glog");
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::vector<uint8_t> copy = bytes;
    copy[at] ^= static_cast<uint8_t>(1u << (at % 8));
    writeBytes(damaged, copy, copy.size());
    StreamEnd end;
    const auto blocks = readEventBlocks(damaged, end);
    expectPrefix(blocks, s.event_blocks, "flip at " + std::to_string(at));
    ASSERT_NE(end.kind, StreamEnd::kClean) << "damage at byte " << at << " went unnoticed";
    EXPECT_LE(end.offset, at) << "reported offset past the damage";
  }
}

TEST(LogStream, NewerMajorVersionIsRefusedByName) {
  const SmallStream s = writeSmallStream("newer.glog");
  std::vector<uint8_t> bytes = readBytes(s.path);
  bytes[4] = static_cast<uint8_t>(kStreamFormatMajor + 1);  // major version of the first block
  const size_t crc_at = blockHeaderBytes(kStreamFormatMajor) - 4;
  const uint32_t header_crc = static_cast<uint32_t>(crc32(0L, bytes.data(), static_cast<uInt>(crc_at)));
  for (size_t k = 0; k < 4; ++k) bytes[crc_at + k] = static_cast<uint8_t>(header_crc >> (8 * k));
  writeBytes(s.path, bytes, bytes.size());
  StreamEnd end;
  EXPECT_TRUE(readEventBlocks(s.path, end).empty());
  EXPECT_EQ(end.kind, StreamEnd::kNewerVersion);
  EXPECT_NE(end.message.find("newer"), std::string::npos) << end.message;
}

TEST(LogHeader, RoundTripsAndRefusesANewerMajorVersion) {
  const fs::path path = scratch("header.h5");
  RunHeader h;
  h.config_ini = "[grains]\ncount = 3\n";
  h.program_version = "grainlog test";
  h.seed = 42;
  h.dt = 0.01;
  h.mu = 1.0;
  h.radius = {0.5, 0.4, 0.3};
  h.mass = {0.8, 0.5, 0.3};
  writeRunHeader(path.string(), h);
  const RunHeader back = readRunHeader(path.string());
  EXPECT_EQ(back.config_ini, h.config_ini);
  EXPECT_EQ(back.seed, 42);
  EXPECT_EQ(back.radius, h.radius);
  EXPECT_EQ(back.mass, h.mass);

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t attr = H5Aopen(file, "format_version", H5P_DEFAULT);
  const int32_t newer[2] = {kLogFormatMajor + 1, 0};
  ASSERT_GE(H5Awrite(attr, H5T_NATIVE_INT32, newer), 0);
  H5Aclose(attr);
  H5Fclose(file);
  try {
    readRunHeader(path.string());
    FAIL() << "a newer header was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
}

// Every file of ours is opened through one check (hdf5_io.h, openOurFile):
// a file that is not HDF5, an HDF5 file of someone else's, and a file of
// our other kind are each refused with the file and the format named.
TEST(LogFiles, EachKindOfFileRefusesTheOthersByName) {
  auto refusal = [](const std::function<void()>& open) {
    try {
      open();
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const fs::path text = scratch("notes.txt");
  std::ofstream(text) << "not a log\n";
  const fs::path foreign = scratch("foreign.h5");
  H5Fclose(H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  const fs::path header = scratch("kind_header.h5");
  RunHeader h;
  h.radius = {0.5};
  h.mass = {0.8};
  writeRunHeader(header.string(), h);

  const std::string not_hdf5 = refusal([&] { readRunHeader(text.string()); });
  EXPECT_NE(not_hdf5.find("notes.txt"), std::string::npos) << not_hdf5;
  EXPECT_NE(not_hdf5.find("is this a run log?"), std::string::npos) << not_hdf5;
  const std::string foreign_header = refusal([&] { readRunHeader(foreign.string()); });
  EXPECT_NE(foreign_header.find("foreign.h5"), std::string::npos) << foreign_header;
  EXPECT_NE(foreign_header.find("not a grainlog run-log header"), std::string::npos) << foreign_header;
  const std::string header_as_state = refusal([&] { isExactStateFile(header.string()); });
  EXPECT_NE(header_as_state.find("kind_header.h5"), std::string::npos) << header_as_state;
  EXPECT_NE(header_as_state.find("not a grainlog state file (no format = grainlog-state)"), std::string::npos)
      << header_as_state;
}

TEST(LogRecords, ReducedForcePrecisionStaysWithinItsBoundAndSavesBytes) {
  std::mt19937_64 rng(4);
  const std::vector<SlipEvent> events = randomEvents(rng, 0, 4000, 1.0);
  const std::vector<uint8_t> exact = encodeSlipEvents(events, 0, 1.0, kExactForceBits);
  const std::vector<uint8_t> reduced = encodeSlipEvents(events, 0, 1.0, 10);
  const std::vector<SlipEvent> back = decodeSlipEvents(reduced, 0, "test");
  ASSERT_EQ(back.size(), events.size());
  for (size_t k = 0; k < events.size(); ++k) {
    EXPECT_EQ(back[k].i, events[k].i);
    EXPECT_EQ(back[k].j, events[k].j);
    EXPECT_LE(std::fabs(back[k].fn - events[k].fn), std::ldexp(std::fabs(events[k].fn), -11)) << k;
    EXPECT_LE(std::fabs(back[k].ft - events[k].ft), std::ldexp(std::fabs(events[k].ft), -11) + 1e-30) << k;
    EXPECT_EQ(std::signbit(back[k].ft), std::signbit(events[k].ft));
  }
  // The dropped bits are zeros in the byte planes: the compressor's work.
  std::vector<uint8_t> packed_exact(compressBound(exact.size())), packed_reduced(compressBound(reduced.size()));
  uLongf n_exact = packed_exact.size(), n_reduced = packed_reduced.size();
  ASSERT_EQ(compress2(packed_exact.data(), &n_exact, exact.data(), exact.size(), 6), Z_OK);
  ASSERT_EQ(compress2(packed_reduced.data(), &n_reduced, reduced.data(), reduced.size(), 6), Z_OK);
  EXPECT_LT(n_reduced + events.size(), n_exact) << "at least a byte per event saved";
  EXPECT_EQ(roundForce(1.0f + std::ldexp(1.0f, -11), 10), 1.0f + std::ldexp(1.0f, -10)) << "rounds half up";
  EXPECT_EQ(roundForce(1.0f + std::ldexp(1.0f, -12), 10), 1.0f);
}

namespace {

// A small real state: a gas of 40 grains after a few steps.
StateRecord smallState() {
  grainlog::PeriodicCell cell;
  grainlog::Grains grains = grainlog::scene::randomGas(40, 0.5, 0.1, 3, cell);
  grainlog::Simulation sim(std::move(grains), cell, grainlog::ContactLaw(1000.0, 1000.0, 0.5, 0.1),
                           grainlog::scene::settingsWith(1e-3));
  EXPECT_TRUE(sim.initialize().ok());
  for (int k = 0; k < 50; ++k) EXPECT_TRUE(sim.step().ok());
  return grainlog::captureState(sim, grainlog::phaseReferenceNow(sim, grainlog::RunPhase::kBiaxial));
}

}  // namespace

TEST(LogFiles, TruncatedSnapshotsAndHeadersAreClearErrors) {
  const fs::path snapshot = scratch("snapshot.h5"), header = scratch("hdr.h5"), cut = scratch("cut.h5");
  writeStateFile(snapshot.string(), smallState(), "grainlog test");
  RunHeader h;
  h.config_ini = "[grains]\ncount = 40\n";
  h.radius.assign(40, 0.3);
  h.mass.assign(40, 0.2);
  writeRunHeader(header.string(), h);
  for (const fs::path& file : {snapshot, header}) {
    const std::vector<uint8_t> bytes = readBytes(file);
    for (size_t n = 0; n < bytes.size(); n += 1 + n / 16) {
      writeBytes(cut, bytes, n);
      try {
        if (file == snapshot)
          (void)readStateFile(cut.string());
        else
          (void)readRunHeader(cut.string());
        ADD_FAILURE() << file << " cut at " << n << " of " << bytes.size() << " read as valid";
      } catch (const FormatError& e) {
        EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << "names the file: " << e.what();
      }
    }
  }
}

TEST(LogFiles, FlippedBytesInASnapshotAreErrorsOrHarmless) {
  const fs::path snapshot = scratch("flip_snapshot.h5"), damaged = scratch("flip_damaged.h5");
  const StateRecord original = smallState();
  writeStateFile(snapshot.string(), original, "grainlog test");
  const std::vector<uint8_t> bytes = readBytes(snapshot);
  size_t errors = 0, harmless = 0;
  for (size_t at = 0; at < bytes.size(); at += 5) {
    std::vector<uint8_t> copy = bytes;
    copy[at] ^= 0x10;
    writeBytes(damaged, copy, copy.size());
    try {
      const StateRecord s = readStateFile(damaged.string());
      // Unused bytes (padding, free space) may change without harm.
      ASSERT_EQ(s.sx, original.sx) << "flip at " << at << " changed a position";
      ASSERT_EQ(s.ux, original.ux) << "flip at " << at;
      ASSERT_EQ(s.fx, original.fx) << "flip at " << at;
      ASSERT_EQ(s.contact_key, original.contact_key) << "flip at " << at;
      ASSERT_EQ(s.contact_ft, original.contact_ft) << "flip at " << at;
      ASSERT_EQ(s.neighbor_sx, original.neighbor_sx) << "flip at " << at;
      ASSERT_EQ(s.step, original.step) << "flip at " << at;
      ASSERT_EQ(s.cell.h, original.cell.h) << "flip at " << at;
      ++harmless;
    } catch (const FormatError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, harmless) << "most bytes of a snapshot matter";
}
