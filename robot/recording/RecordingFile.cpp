#include "recording/RecordingFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <filesystem>

namespace recording {
namespace {

// Slicing-by-8 tables: eight bytes a step (a frame's 600 KB took ~1.5 ms a byte at a time).
using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;
CrcTables crcTables() {
  CrcTables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i)
    for (std::size_t k = 1; k < 8; ++k) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFF];
  return t;
}

void putU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t getU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  static const CrcTables t = crcTables();
  std::uint32_t c = 0xFFFFFFFFu;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const std::uint32_t lo = c ^ getU32(data + i);
    const std::uint32_t hi = getU32(data + i + 4);
    c = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^ t[3][hi & 0xFF] ^
        t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
  }
  for (; i < n; ++i) c = t[0][(c ^ data[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

bool cborShapeOk(const std::uint8_t* p, std::size_t n, std::size_t maxDepth) {
  struct Level {
    std::uint64_t remaining;  // items still to come (definite length)
    bool indefinite;          // ends with the 0xFF "break" instead
  };
  std::vector<Level> stack{{1, false}};
  std::size_t i = 0;
  while (!stack.empty()) {
    if (!stack.back().indefinite && stack.back().remaining == 0) {
      stack.pop_back();
      continue;
    }
    if (i >= n) return false;
    const std::uint8_t b = p[i++];
    if (stack.back().indefinite && b == 0xFF) {
      stack.pop_back();
      continue;
    }
    if (!stack.back().indefinite) --stack.back().remaining;
    const int major = b >> 5, info = b & 31;
    std::uint64_t len = 0;
    bool indefinite = false;
    if (info < 24) {
      len = static_cast<std::uint64_t>(info);
    } else if (info <= 27) {
      const std::size_t k = std::size_t{1} << (info - 24);
      if (k > n - i) return false;
      for (std::size_t j = 0; j < k; ++j) len = len << 8 | p[i++];
    } else if (info == 31 && major >= 2 && major <= 5) {
      indefinite = true;
    } else {
      return false;  // reserved, or a break outside an indefinite item
    }
    switch (major) {
      case 2:
      case 3:  // byte and text strings: the bytes, or definite-length chunks up to a break
        if (indefinite) {
          stack.push_back({0, true});
        } else {
          if (len > n - i) return false;
          i += static_cast<std::size_t>(len);
        }
        break;
      case 4:
      case 5:  // arrays and maps (a map's items are its keys and values)
        if (indefinite) {
          stack.push_back({0, true});
        } else {
          if (len > n - i) return false;  // every item takes at least a byte
          stack.push_back({major == 5 ? 2 * len : len, false});
        }
        break;
      case 6:  // a tag wraps one item
        stack.push_back({1, false});
        break;
      default:  // integers, simple values and floats: their bytes were read above
        break;
    }
    if (stack.size() > maxDepth) return false;
  }
  return i == n;
}

std::vector<std::uint8_t> encodeRecord(const json& record) { return json::to_cbor(record); }

std::vector<std::uint8_t> frameRecord(const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(kFrameHeaderBytes + payload.size());
  putU32(out.data(), static_cast<std::uint32_t>(payload.size()));
  putU32(out.data() + 4, crc32(payload.data(), payload.size()));
  if (!payload.empty()) std::memcpy(out.data() + kFrameHeaderBytes, payload.data(), payload.size());
  return out;
}

// --- writer ---

RecordingWriter::RecordingWriter(std::string path, std::uint64_t maxBytes, const json& header)
    : path_(std::move(path)), maxBytes_(maxBytes) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw RecordingError(path_, 0, std::string("cannot create: ") + std::strerror(errno));
  std::vector<std::uint8_t> start(kMagic, kMagic + sizeof kMagic);
  const std::vector<std::uint8_t> h = frameRecord(encodeRecord(header));
  start.insert(start.end(), h.begin(), h.end());
  if (start.size() > maxBytes_) {
    ::close(fd_);
    fd_ = -1;
    throw RecordingError(path_, 0, "the size cap of " + std::to_string(maxBytes_) + " bytes is below the header");
  }
  writeAll(start);
}

RecordingWriter::~RecordingWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordingWriter::writeAll(const std::vector<std::uint8_t>& framed) {
  std::size_t done = 0;
  while (done < framed.size()) {
    const ssize_t n = ::write(fd_, framed.data() + done, framed.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // Cut a partial record off, so the file ends on a whole one.
      if (::ftruncate(fd_, static_cast<off_t>(bytes_)) == 0) (void)::lseek(fd_, static_cast<off_t>(bytes_), SEEK_SET);
      throw RecordingError(path_, bytes_, std::string("write failed: ") + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += framed.size();
}

bool RecordingWriter::append(const std::vector<std::uint8_t>& payload) {
  if (fd_ < 0) return false;
  if (bytes_ + kFrameHeaderBytes + payload.size() > maxBytes_) return false;
  writeAll(frameRecord(payload));
  return true;
}

// --- reader ---

RecordingReader::RecordingReader(const std::string& path) : name_(path) {
  // A recording is a regular file (ReadFile.hpp's rule: /dev/zero or a FIFO never hangs us).
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw RecordingError(path, 0, "no such file");
  if (!std::filesystem::is_regular_file(status)) throw RecordingError(path, 0, "not a regular file");
  auto f = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*f) throw RecordingError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  in_ = std::move(f);
  readHeader();
}

RecordingReader::RecordingReader(std::string name, std::unique_ptr<std::istream> in)
    : name_(std::move(name)), in_(std::move(in)) {
  readHeader();
}

void RecordingReader::readHeader() {
  char magic[sizeof kMagic] = {};
  in_->read(magic, sizeof magic);
  if (in_->gcount() != static_cast<std::streamsize>(sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw RecordingError(name_, 0, "not a runswift recording (no RSWREC magic)");
  offset_ = sizeof kMagic;
  std::optional<Record> h = readFrame();
  if (!h || h->type != "header") throw RecordingError(name_, sizeof kMagic, "the first record is not the header");
  const json& j = h->body;
  const auto format = j.find("format");
  const auto major = j.find("major");
  const auto minor = j.find("minor");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kFormatName ||
      major == j.end() || !major->is_number_integer() || minor == j.end() || !minor->is_number_integer())
    throw RecordingError(name_, sizeof kMagic, "the header does not say format runswift-recording and its version");
  major_ = major->get<int>();
  minor_ = minor->get<int>();
  if (major_ > kMajorVersion || major_ < 1)
    throw RecordingError(name_, sizeof kMagic,
                         "recording format version " + std::to_string(major_) + "." + std::to_string(minor_) +
                             " is not readable by this runswift, which reads version " +
                             std::to_string(kMajorVersion) + ".x (up to " + std::to_string(kMajorVersion) + "." +
                             std::to_string(kMinorVersion) + ")");
  header_ = j;
}

std::optional<Record> RecordingReader::readFrame() {
  const std::uint64_t at = offset_;
  std::uint8_t head[kFrameHeaderBytes];
  in_->read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize got = in_->gcount();
  if (got == 0) return std::nullopt;
  if (got != static_cast<std::streamsize>(sizeof head))
    throw TruncatedRecording(name_, at, "record cut short (" + std::to_string(got) + " of 8 header bytes)");
  const std::uint32_t length = getU32(head);
  const std::uint32_t crc = getU32(head + 4);
  if (length > kMaxRecordBytes)
    throw RecordingError(name_, at, "record length " + std::to_string(length) + " exceeds " +
                                        std::to_string(kMaxRecordBytes) + " bytes (damaged)");
  // Grown as the bytes arrive, so a damaged length in a short file never allocates megabytes.
  buffer_.clear();
  while (buffer_.size() < length) {
    const std::size_t have = buffer_.size();
    const std::size_t want = std::min<std::size_t>(length - have, std::size_t{1} << 20);
    buffer_.resize(have + want);
    in_->read(reinterpret_cast<char*>(buffer_.data() + have), static_cast<std::streamsize>(want));
    const auto arrived = static_cast<std::size_t>(in_->gcount());
    if (arrived != want)
      throw TruncatedRecording(name_, at, "record cut short (" + std::to_string(have + arrived) + " of " +
                                              std::to_string(length) + " bytes)");
  }
  if (crc32(buffer_.data(), buffer_.size()) != crc) throw RecordingError(name_, at, "record checksum mismatch (damaged)");
  Record r;
  r.offset = at;
  // nlohmann's CBOR reader recurses per nesting level: a hostile record of nested arrays would
  // overflow the stack, so the shape is checked first without recursion.
  if (!cborShapeOk(buffer_.data(), buffer_.size())) throw RecordingError(name_, at, "record is not valid CBOR");
  r.body = json::from_cbor(buffer_, true, false);
  if (r.body.is_discarded()) throw RecordingError(name_, at, "record is not valid CBOR");
  const auto type = r.body.is_object() ? r.body.find("type") : r.body.end();
  if (!r.body.is_object() || type == r.body.end() || !type->is_string())
    throw RecordingError(name_, at, "record is not a map with a \"type\"");
  r.type = type->get<std::string>();
  offset_ = at + sizeof head + length;
  return r;
}

std::optional<Record> RecordingReader::next() { return readFrame(); }

}  // namespace recording
