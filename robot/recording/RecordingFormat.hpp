// The recording format (issue 18; report §3.2.2 and §3.4.3, "offline replay"): one portable,
// versioned serialisation for on-robot recordings, offline replay and the Off-Nao stream.
// README.md in this folder says why CBOR (nlohmann-json) and how a file is laid out:
//
//   file    = magic (8 bytes "RSWREC\r\n") record*
//   record  = length (u32, little-endian) crc32 (u32, little-endian, of the payload) payload
//   payload = one CBOR map with at least "type" (a string); the first record is the header
//             {"type": "header", "format": "runswift-recording", "major": M, "minor": m, ...}
//
// Compatibility: a reader takes files of its own major version and any minor version: fields it
// does not know are ignored, fields it misses keep their defaults, record types it does not know
// are skipped. A newer major version (a change that old readers would misread) is refused with
// the file's name and both versions.
// Every record is written with one write(2) call after the previous one, so a file cut off by a
// crash or a full disk holds whole records up to its last one; the reader reports the cut (or any
// damage) with the file's name and the byte offset of the record, never reads past it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace recording {

inline constexpr char kMagic[8] = {'R', 'S', 'W', 'R', 'E', 'C', '\r', '\n'};
inline constexpr int kMajorVersion = 1;
inline constexpr int kMinorVersion = 1;  // 1.1: the perception record's team and whole game
inline constexpr const char* kFormatName = "runswift-recording";
inline constexpr std::size_t kFrameHeaderBytes = 8;  // length + crc32
// The largest payload a reader accepts: a 640x480 YUV422 frame is 600 KiB; anything near 16 MiB
// is a damaged length, not a record (and must not make a reader allocate it).
inline constexpr std::uint32_t kMaxRecordBytes = 16u << 20;

// What went wrong, where: "recording /tmp/a.rsrec: at byte 1234: record cut short (...)".
class RecordingError : public std::runtime_error {
 public:
  RecordingError(const std::string& file, std::uint64_t offset, const std::string& what)
      : std::runtime_error("recording " + file + ": at byte " + std::to_string(offset) + ": " + what),
        file_(file), offset_(offset) {}
  const std::string& file() const { return file_; }
  std::uint64_t offset() const { return offset_; }

 private:
  std::string file_;
  std::uint64_t offset_;
};

// A file whose last record is incomplete (the recorder was killed, the disk filled): everything
// before offset() was read.
class TruncatedRecording : public RecordingError {
 public:
  using RecordingError::RecordingError;
};

// CRC-32 (IEEE 802.3, as zlib's crc32) of a payload.
std::uint32_t crc32(const std::uint8_t* data, std::size_t n);

// True if p[0..n) is exactly one well-formed CBOR item nested at most maxDepth deep (checked
// without recursion, before nlohmann's recursive reader sees hostile bytes).
bool cborShapeOk(const std::uint8_t* p, std::size_t n, std::size_t maxDepth = 32);

}  // namespace recording
