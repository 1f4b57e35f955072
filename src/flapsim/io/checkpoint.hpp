// The checkpoint file of a run: named, typed blocks of numbers and text behind a versioned
// header, closed by a checksum, written so that a kill at any moment leaves the previous file
// valid (README "Checkpoint and resume").
//
// Layout (little-endian; the machines flapsim builds for are):
//   "FLAPSIMC"                      8 bytes, magic
//   u32 format                      kCheckpointFormat
//   u64 size                        bytes of the whole file (a truncated file says so)
//   str program                     "flapsim X.Y.Z" of the writer
//   u64 scenario_hash               scenario_hash() of the resolved scenario the run ran
//   u64 blocks                      number of blocks, then per block:
//     str name, u8 type (1 f64, 2 i64, 3 bytes), u64 count, count values (8 bytes each; bytes: 1)
//   u32 crc32                       zlib's CRC-32 of every byte before it
// with str = u32 length + bytes. Names are unique; readers look blocks up by name, so a block
// a reader does not ask for is ignored and a missing one is a clear error.
// Writing (CheckpointWriter::to_file, commit): the blocks stream to PATH.tmp as they come, the
// header (with the size and the block count) is written last at the front, the file is flushed
// to the disk (fsync), renamed over PATH and the folder is synced: PATH is always either the
// previous checkpoint or the new one, complete.
// Reading (CheckpointReader): the whole file is read and checked (magic, format, sizes,
// checksum) before any block is handed out; a bad file throws InputError naming it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flapsim::io {

/// Version of the layout above; a reader refuses any other.
inline constexpr std::uint32_t kCheckpointFormat = 1;

/// 64-bit FNV-1a hash of text (the resolved scenario): equal texts, equal hashes.
std::uint64_t scenario_hash(const std::string& text);

class CheckpointWriter {
 public:
  /// A writer that keeps the file in memory until commit (tests, fuzzing seeds).
  CheckpointWriter(std::string program, std::uint64_t scenario_hash);
  /// A writer that streams each block to path.tmp as it is written (no copy of the data in
  /// memory); commit(path) completes the file and renames it. Throws RunError on I/O failure.
  static CheckpointWriter to_file(const std::string& path, std::string program,
                                  std::uint64_t scenario_hash);
  CheckpointWriter(CheckpointWriter&& o) noexcept;
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(CheckpointWriter&&) = delete;
  ~CheckpointWriter();  ///< a streamed file never committed is removed

  void f64(const std::string& name, const double* v, std::size_t n);
  void f64(const std::string& name, const std::vector<double>& v) { f64(name, v.data(), v.size()); }
  void f64(const std::string& name, double v) { f64(name, &v, 1); }
  void i64(const std::string& name, const std::vector<std::int64_t>& v);
  void i64(const std::string& name, std::int64_t v) { i64(name, std::vector<std::int64_t>{v}); }
  void str(const std::string& name, const std::string& s);

  /// Bytes of the file with the blocks so far.
  std::size_t size() const { return prefix_size() + std::size_t(body_bytes_) + 4; }
  /// Writes the file atomically (see the top of this file); a streaming writer's path must be
  /// the one it was made for. Once only. Throws RunError on I/O failure.
  void commit(const std::string& path);
  /// The complete file's bytes (in-memory writers only).
  std::string bytes() const;

 private:
  void block(const std::string& name, std::uint8_t type, std::uint64_t count, const void* data,
             std::size_t bytes);
  void emit(const void* p, std::size_t n);  // a block's bytes: to the file or buf_
  std::size_t prefix_size() const;          // magic, format, size, head_, block count
  std::vector<char> prefix() const;
  std::vector<char> head_;  // program, hash
  std::vector<char> buf_;   // the blocks (in-memory writer)
  std::uint64_t blocks_ = 0, body_bytes_ = 0;
  std::uint32_t body_crc_ = 0;  // CRC-32 of the blocks' bytes
  std::map<std::string, bool> names_;
  int fd_ = -1;       // streaming writer: path_.tmp, open
  std::string path_;  // streaming writer: the final path
};

class CheckpointReader {
 public:
  /// Reads and checks path. Throws InputError(path, ...) if it is missing, truncated, of
  /// another format version, or its checksum does not match.
  static CheckpointReader open(const std::string& path);
  /// The same on bytes in memory; where names them in errors.
  static CheckpointReader parse(std::string bytes, const std::string& where);

  std::uint32_t format() const { return format_; }
  const std::string& program() const { return program_; }
  std::uint64_t scenario_hash() const { return hash_; }
  const std::string& where() const { return where_; }

  bool has(const std::string& name) const { return blocks_.count(name) > 0; }
  /// The names of all blocks, sorted.
  std::vector<std::string> names() const;
  /// A block's type: 'f' (f64), 'i' (i64) or 's' (bytes). InputError if there is none.
  char type(const std::string& name) const;
  /// Number of values of a block. Throws InputError if there is no such block.
  std::size_t count(const std::string& name) const;
  std::vector<double> f64(const std::string& name) const;
  double f64_1(const std::string& name) const;
  /// Exactly n values into dst (InputError on another count).
  void f64_into(const std::string& name, double* dst, std::size_t n) const;
  std::vector<std::int64_t> i64(const std::string& name) const;
  std::int64_t i64_1(const std::string& name) const;
  std::string str(const std::string& name) const;

 private:
  struct Block {
    std::uint8_t type;
    std::uint64_t count;
    std::size_t offset;  // into data_
  };
  const Block& get(const std::string& name, std::uint8_t type) const;
  [[noreturn]] void fail(const std::string& what) const;
  std::string where_;
  std::string data_;
  std::uint32_t format_ = 0;
  std::string program_;
  std::uint64_t hash_ = 0;
  std::map<std::string, Block> blocks_;
};

}  // namespace flapsim::io
