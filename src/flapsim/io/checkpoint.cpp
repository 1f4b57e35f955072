#include "flapsim/io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "flapsim/core/error.hpp"

namespace fs = std::filesystem;

namespace flapsim::io {

namespace {

constexpr char kMagic[8] = {'F', 'L', 'A', 'P', 'S', 'I', 'M', 'C'};
constexpr std::uint8_t kF64 = 1, kI64 = 2, kBytes = 3;

void put_bytes(std::vector<char>& b, const void* p, std::size_t n) {
  if (n == 0) return;
  const std::size_t at = b.size();
  b.resize(at + n);
  std::memcpy(b.data() + at, p, n);
}
template <class T>
void put(std::vector<char>& b, T v) {
  put_bytes(b, &v, sizeof v);
}
void put_str(std::vector<char>& b, const std::string& s) {
  put<std::uint32_t>(b, static_cast<std::uint32_t>(s.size()));
  put_bytes(b, s.data(), s.size());
}

std::uint32_t crc(const char* p, std::size_t n, std::uint32_t c = 0) {
  // zlib takes uInt lengths: feed it in pieces.
  uLong v = c;
  while (n > 0) {
    const uInt k = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    v = crc32(v, reinterpret_cast<const Bytef*>(p), k);
    p += k, n -= k;
  }
  return static_cast<std::uint32_t>(v);
}

std::string io_error(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

void write_all(int fd, const char* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw RunError(-1, "I/O", io_error("cannot write", path));
    }
    p += w, n -= std::size_t(w);
  }
}

}  // namespace

std::uint64_t scenario_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis and prime (64 bit)
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

// ---- writer ---------------------------------------------------------------------------------

CheckpointWriter::CheckpointWriter(std::string program, std::uint64_t hash) {
  put_str(head_, program);
  put<std::uint64_t>(head_, hash);
}

CheckpointWriter CheckpointWriter::to_file(const std::string& path, std::string program,
                                           std::uint64_t hash) {
  CheckpointWriter w(std::move(program), hash);
  const std::string tmp = path + ".tmp";
  w.fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (w.fd_ < 0) throw RunError(-1, "I/O", io_error("cannot open", tmp));
  w.path_ = path;
  const std::vector<char> room(w.prefix_size(), 0);  // the header goes here at commit
  write_all(w.fd_, room.data(), room.size(), tmp);
  return w;
}

CheckpointWriter::CheckpointWriter(CheckpointWriter&& o) noexcept
    : head_(std::move(o.head_)),
      buf_(std::move(o.buf_)),
      blocks_(o.blocks_),
      body_bytes_(o.body_bytes_),
      body_crc_(o.body_crc_),
      names_(std::move(o.names_)),
      fd_(o.fd_),
      path_(std::move(o.path_)) {
  o.fd_ = -1;
}

CheckpointWriter::~CheckpointWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink((path_ + ".tmp").c_str());
  }
}

std::size_t CheckpointWriter::prefix_size() const { return 8 + 4 + 8 + head_.size() + 8; }

std::vector<char> CheckpointWriter::prefix() const {
  std::vector<char> p;
  put_bytes(p, kMagic, 8);
  put<std::uint32_t>(p, kCheckpointFormat);
  put<std::uint64_t>(p, std::uint64_t(size()));
  put_bytes(p, head_.data(), head_.size());
  put<std::uint64_t>(p, blocks_);
  return p;
}

void CheckpointWriter::emit(const void* p, std::size_t n) {
  if (n == 0) return;
  body_crc_ = crc(static_cast<const char*>(p), n, body_crc_);
  body_bytes_ += n;
  if (fd_ >= 0)
    write_all(fd_, static_cast<const char*>(p), n, path_ + ".tmp");
  else
    put_bytes(buf_, p, n);
}

void CheckpointWriter::block(const std::string& name, std::uint8_t type, std::uint64_t count,
                             const void* data, std::size_t bytes) {
  FLAPSIM_CHECK(!names_.count(name), "checkpoint block '" + name + "' written twice");
  FLAPSIM_CHECK(fd_ >= 0 || path_.empty(), "checkpoint block after commit");
  names_[name] = true;
  std::vector<char> h;
  put_str(h, name);
  put<std::uint8_t>(h, type);
  put<std::uint64_t>(h, count);
  emit(h.data(), h.size());
  emit(data, bytes);
  ++blocks_;
}

void CheckpointWriter::f64(const std::string& name, const double* v, std::size_t n) {
  block(name, kF64, n, v, n * sizeof(double));
}
void CheckpointWriter::i64(const std::string& name, const std::vector<std::int64_t>& v) {
  block(name, kI64, v.size(), v.data(), v.size() * sizeof(std::int64_t));
}
void CheckpointWriter::str(const std::string& name, const std::string& s) {
  block(name, kBytes, s.size(), s.data(), s.size());
}

std::string CheckpointWriter::bytes() const {
  FLAPSIM_CHECK(path_.empty(), "CheckpointWriter::bytes of a streaming writer");
  const std::vector<char> pre = prefix();
  std::string out(pre.begin(), pre.end());
  out.append(buf_.begin(), buf_.end());
  std::vector<char> c;
  put<std::uint32_t>(c, crc(out.data(), out.size()));
  out.append(c.begin(), c.end());
  return out;
}

void CheckpointWriter::commit(const std::string& path) {
  const std::string tmp = path + ".tmp";
  const std::vector<char> pre = prefix();
  // CRC-32 of the header followed by the blocks, from the blocks' own (zlib's combination).
  const std::uint32_t c = static_cast<std::uint32_t>(
      crc32_combine(crc(pre.data(), pre.size()), body_crc_, z_off_t(body_bytes_)));
  std::vector<char> tail;
  put<std::uint32_t>(tail, c);
  if (fd_ < 0) {  // in memory: the whole file now
    FLAPSIM_CHECK(path_.empty(), "CheckpointWriter::commit called twice");
    fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw RunError(-1, "I/O", io_error("cannot open", tmp));
    path_ = path;
    write_all(fd_, pre.data(), pre.size(), tmp);
    write_all(fd_, buf_.data(), buf_.size(), tmp);
  } else {
    FLAPSIM_CHECK(path == path_, "a streaming checkpoint commits to the path it was made for");
    if (::pwrite(fd_, pre.data(), pre.size(), 0) != ssize_t(pre.size()))
      throw RunError(-1, "I/O", io_error("cannot write", tmp));
  }
  write_all(fd_, tail.data(), tail.size(), tmp);
  if (::fsync(fd_) != 0) throw RunError(-1, "I/O", io_error("cannot sync", tmp));
  const int fd = fd_;
  fd_ = -1;  // from here on the file is not removed by the destructor
  if (::close(fd) != 0) throw RunError(-1, "I/O", io_error("cannot close", tmp));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw RunError(-1, "I/O", io_error("cannot rename " + tmp + " to", path));
  // The rename itself is durable once the folder is synced.
  const std::string dir = fs::path(path).parent_path().empty()
                              ? std::string(".")
                              : fs::path(path).parent_path().string();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

// ---- reader ---------------------------------------------------------------------------------

void CheckpointReader::fail(const std::string& what) const {
  throw InputError(where_, "checkpoint: " + what);
}

CheckpointReader CheckpointReader::open(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "checkpoint: cannot open the file");
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) throw InputError(path, "checkpoint: cannot read the file");
  return parse(std::move(bytes), path);
}

CheckpointReader CheckpointReader::parse(std::string bytes, const std::string& where) {
  CheckpointReader r;
  r.where_ = where;
  r.data_ = std::move(bytes);
  const std::string& d = r.data_;
  std::size_t pos = 0;
  auto need = [&](std::size_t n) {
    if (n > d.size() || pos > d.size() - n)
      r.fail("truncated file (" + std::to_string(d.size()) + " bytes)");
  };
  auto get_u32 = [&] {
    need(4);
    std::uint32_t v;
    std::memcpy(&v, d.data() + pos, 4);
    pos += 4;
    return v;
  };
  auto get_u64 = [&] {
    need(8);
    std::uint64_t v;
    std::memcpy(&v, d.data() + pos, 8);
    pos += 8;
    return v;
  };
  auto get_str = [&] {
    const std::uint32_t n = get_u32();
    need(n);
    std::string s = d.substr(pos, n);
    pos += n;
    return s;
  };
  need(8);
  if (std::memcmp(d.data(), kMagic, 8) != 0) r.fail("not a flapsim checkpoint (bad magic)");
  pos = 8;
  r.format_ = get_u32();
  if (r.format_ != kCheckpointFormat)
    r.fail("format version " + std::to_string(r.format_) + ", this flapsim reads version " +
           std::to_string(kCheckpointFormat));
  const std::uint64_t total = get_u64();
  if (total != d.size())
    r.fail(d.size() < total ? "truncated file (" + std::to_string(d.size()) + " of " +
                                  std::to_string(total) + " bytes)"
                            : "file longer (" + std::to_string(d.size()) +
                                  " bytes) than written (" + std::to_string(total) + " bytes)");
  // The checksum covers everything before the last 4 bytes: check it before reading blocks.
  if (d.size() < pos + 4) r.fail("truncated file (" + std::to_string(d.size()) + " bytes)");
  std::uint32_t stored;
  std::memcpy(&stored, d.data() + d.size() - 4, 4);
  if (crc(d.data(), d.size() - 4) != stored)
    r.fail("checksum mismatch (the file is damaged or was changed)");
  const std::size_t end = d.size() - 4;
  auto need_body = [&](std::size_t n) {
    if (n > end || pos > end - n) r.fail("block past the end of the file");
  };
  r.program_ = get_str();
  r.hash_ = get_u64();
  const std::uint64_t blocks = get_u64();
  for (std::uint64_t b = 0; b < blocks; ++b) {
    need_body(4);
    const std::string name = get_str();
    need_body(9);
    const auto type = static_cast<std::uint8_t>(d[pos]);
    ++pos;
    const std::uint64_t count = get_u64();
    if (type != kF64 && type != kI64 && type != kBytes)
      r.fail("block '" + name + "' of unknown type " + std::to_string(type));
    const std::uint64_t size = type == kBytes ? 1 : 8;
    if (count > (end - pos) / size) r.fail("block '" + name + "' past the end of the file");
    if (r.blocks_.count(name)) r.fail("block '" + name + "' appears twice");
    r.blocks_[name] = Block{type, count, pos};
    pos += std::size_t(count * size);
  }
  if (pos != end) r.fail("bytes after the last block");
  return r;
}

const CheckpointReader::Block& CheckpointReader::get(const std::string& name,
                                                     std::uint8_t type) const {
  const auto it = blocks_.find(name);
  if (it == blocks_.end()) fail("no block '" + name + "'");
  if (it->second.type != type) fail("block '" + name + "' has another type");
  return it->second;
}

std::vector<std::string> CheckpointReader::names() const {
  std::vector<std::string> v;
  for (const auto& [name, b] : blocks_) v.push_back(name);
  return v;
}

char CheckpointReader::type(const std::string& name) const {
  const auto it = blocks_.find(name);
  if (it == blocks_.end()) fail("no block '" + name + "'");
  return it->second.type == kF64 ? 'f' : it->second.type == kI64 ? 'i' : 's';
}

std::size_t CheckpointReader::count(const std::string& name) const {
  const auto it = blocks_.find(name);
  if (it == blocks_.end()) fail("no block '" + name + "'");
  return std::size_t(it->second.count);
}

std::vector<double> CheckpointReader::f64(const std::string& name) const {
  const Block& b = get(name, kF64);
  std::vector<double> v(b.count);
  if (b.count) std::memcpy(v.data(), data_.data() + b.offset, b.count * 8);
  return v;
}

double CheckpointReader::f64_1(const std::string& name) const {
  double v;
  f64_into(name, &v, 1);
  return v;
}

void CheckpointReader::f64_into(const std::string& name, double* dst, std::size_t n) const {
  const Block& b = get(name, kF64);
  if (b.count != n)
    fail("block '" + name + "' has " + std::to_string(b.count) + " values, expected " +
         std::to_string(n));
  if (n) std::memcpy(dst, data_.data() + b.offset, n * 8);
}

std::vector<std::int64_t> CheckpointReader::i64(const std::string& name) const {
  const Block& b = get(name, kI64);
  std::vector<std::int64_t> v(b.count);
  if (b.count) std::memcpy(v.data(), data_.data() + b.offset, b.count * 8);
  return v;
}

std::int64_t CheckpointReader::i64_1(const std::string& name) const {
  const std::vector<std::int64_t> v = i64(name);
  if (v.size() != 1) fail("block '" + name + "' should hold one value");
  return v[0];
}

std::string CheckpointReader::str(const std::string& name) const {
  const Block& b = get(name, kBytes);
  return data_.substr(b.offset, b.count);
}

}  // namespace flapsim::io
