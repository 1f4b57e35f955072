// The checkpoint file format (io/checkpoint.hpp): blocks read back exactly, and every kind of
// bad file (truncated, changed, of another format version, not a checkpoint) is an InputError
// naming the file, never a crash or a silently wrong value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "flapsim/core/error.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/io/csv.hpp"

using namespace flapsim;
using namespace flapsim::io;

namespace {

CheckpointWriter sample() {
  CheckpointWriter w("flapsim 9.9.9", scenario_hash("kind = \"x\"\n"));
  w.f64("flow/alpha", {1.0, -0.0, std::numeric_limits<double>::denorm_min(), 1.0 / 3.0,
                       std::numeric_limits<double>::infinity()});
  w.f64("empty", std::vector<double>{});
  w.f64("one", 2.5);
  w.i64("steps", {0, -7, std::numeric_limits<std::int64_t>::max()});
  w.str("text", std::string("a\0b\nc", 5));
  return w;
}

std::string expect_input_error(const std::string& bytes) {
  try {
    CheckpointReader::parse(bytes, "ck.bin");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "ck.bin");
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace

TEST(Checkpoint, RoundTripIsBitExact) {
  const CheckpointWriter w = sample();
  const std::string bytes = w.bytes();
  EXPECT_EQ(bytes.size(), w.size());
  const CheckpointReader r = CheckpointReader::parse(bytes, "ck.bin");
  EXPECT_EQ(r.format(), kCheckpointFormat);
  EXPECT_EQ(r.program(), "flapsim 9.9.9");
  EXPECT_EQ(r.scenario_hash(), scenario_hash("kind = \"x\"\n"));
  const std::vector<double> a = r.f64("flow/alpha");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(std::memcmp(&a[1], "\0\0\0\0\0\0\0\x80", 8), 0);  // -0.0 keeps its sign bit
  EXPECT_EQ(a[2], std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(a[3], 1.0 / 3.0);
  EXPECT_TRUE(std::isinf(a[4]));
  EXPECT_TRUE(r.f64("empty").empty());
  EXPECT_EQ(r.f64_1("one"), 2.5);
  EXPECT_EQ(r.i64("steps")[2], std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(r.str("text"), std::string("a\0b\nc", 5));
  EXPECT_TRUE(r.has("steps"));
  EXPECT_FALSE(r.has("nothing"));
  EXPECT_THROW(r.f64("nothing"), InputError);  // missing block
  EXPECT_THROW(r.i64("one"), InputError);      // another type
  double two[2];
  EXPECT_THROW(r.f64_into("one", two, 2), InputError);  // another count
}

TEST(Checkpoint, CommitReplacesTheFileAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / "flapsim_checkpoint_test";
  std::filesystem::create_directories(dir);
  const std::string p = (dir / "checkpoint.bin").string();
  sample().commit(p);
  CheckpointWriter w2("flapsim 9.9.9", 1);
  w2.f64("x", 1.0);
  w2.commit(p);  // over the previous one; no temporary left behind
  EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
  EXPECT_EQ(CheckpointReader::open(p).f64_1("x"), 1.0);
  EXPECT_THROW(CheckpointReader::open((dir / "none.bin").string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, StreamedFileEqualsTheInMemoryOneAndAnAbandonedOneLeavesThePrevious) {
  const auto dir = std::filesystem::temp_directory_path() / "flapsim_checkpoint_stream";
  std::filesystem::create_directories(dir);
  const std::string p = (dir / "checkpoint.bin").string();
  {
    CheckpointWriter w =
        CheckpointWriter::to_file(p, "flapsim 9.9.9", scenario_hash("kind = \"x\"\n"));
    const CheckpointWriter m = sample();
    w.f64("flow/alpha", CheckpointReader::parse(m.bytes(), "m").f64("flow/alpha"));
    w.f64("empty", std::vector<double>{});
    w.f64("one", 2.5);
    w.i64("steps", {0, -7, std::numeric_limits<std::int64_t>::max()});
    w.str("text", std::string("a\0b\nc", 5));
    EXPECT_EQ(w.size(), m.size());
    w.commit(p);
    std::ifstream f(p, std::ios::binary);
    const std::string on_disk((std::istreambuf_iterator<char>(f)),
                              std::istreambuf_iterator<char>());
    EXPECT_EQ(on_disk, m.bytes());
  }
  {  // a writer dropped before its commit (an error, a kill): the previous file stays
    CheckpointWriter w = CheckpointWriter::to_file(p, "flapsim 9.9.9", 2);
    w.f64("x", 1.0);
    EXPECT_TRUE(std::filesystem::exists(p + ".tmp"));
  }
  EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
  EXPECT_EQ(CheckpointReader::open(p).f64_1("one"), 2.5);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, TruncatedFileIsRefusedAtEveryLength) {
  const std::string bytes = sample().bytes();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string what = expect_input_error(bytes.substr(0, n));
    EXPECT_TRUE(what.find("truncated") != std::string::npos ||
                what.find("not a flapsim checkpoint") != std::string::npos)
        << n << ": " << what;
  }
}

TEST(Checkpoint, AnyChangedByteIsRefused) {
  const std::string bytes = sample().bytes();
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string b = bytes;
    b[k] = char(b[k] ^ 0x01);
    expect_input_error(b);  // the CRC-32 detects every single-bit error
  }
  std::string b = bytes;
  b[b.size() / 2] = char(b[b.size() / 2] ^ 0x40);
  EXPECT_NE(expect_input_error(b).find("checksum"), std::string::npos);
}

TEST(Checkpoint, OtherFormatVersionIsRefusedByName) {
  std::string b = sample().bytes();
  const std::uint32_t v = kCheckpointFormat + 1;
  std::memcpy(&b[8], &v, 4);
  const std::string what = expect_input_error(b);
  EXPECT_NE(what.find("format version " + std::to_string(v)), std::string::npos) << what;
  EXPECT_NE(expect_input_error("PK\x03\x04 not a checkpoint").find("not a flapsim checkpoint"),
            std::string::npos);
}

TEST(Checkpoint, BlockNamesAreUnique) {
  CheckpointWriter w("p", 0);
  w.f64("a", 1.0);
  EXPECT_THROW(w.f64("a", 2.0), std::invalid_argument);
}

TEST(Checkpoint, ScenarioHashTellsTextsApart) {
  EXPECT_EQ(scenario_hash("f = 4.0\n"), scenario_hash("f = 4.0\n"));
  EXPECT_NE(scenario_hash("f = 4.0\n"), scenario_hash("f = 4.5\n"));
}

TEST(Checkpoint, TimeSeriesContinuesFromItsRecordedSize) {
  const auto p = (std::filesystem::temp_directory_path() / "flapsim_ckpt_series.csv").string();
  std::size_t rows = 0, bytes = 0;
  {
    CsvWriter w(p, {"t_s", "F_N"});
    w.row({0.0, 1.0});
    rows = w.rows(), bytes = w.bytes();
    w.row({0.1, 2.0});  // after the checkpoint: dropped on resume
  }
  EXPECT_EQ(bytes, std::string("t_s,F_N\n0,1\n").size());
  {
    CsvWriter w(p, {"t_s", "F_N"}, rows, bytes);
    w.row({0.1, 3.0});
    EXPECT_EQ(w.rows(), 2u);
  }
  std::ifstream f(p);
  const std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "t_s,F_N\n0,1\n0.1,3\n");
  EXPECT_THROW(CsvWriter(p, {"t_s", "G_N"}, 1, bytes), InputError);    // other columns
  EXPECT_THROW(CsvWriter(p, {"t_s", "F_N"}, 9, 1 << 20), InputError);  // file too short
  std::filesystem::remove(p);
}
