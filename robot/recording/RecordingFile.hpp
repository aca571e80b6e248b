// Writing and reading recording files (RecordingFormat.hpp has the layout and its promises).
#pragma once

#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "recording/RecordCodec.hpp"
#include "recording/RecordingFormat.hpp"

namespace recording {

// Appends framed records to a new file, never past maxBytes: a record that would cross it is
// not written (append() says false) and the file stays a complete recording. Every record goes
// out in one write(2); a write that fails (a full disk) stops the file where the last whole
// record ended (it is cut back to there) and throws RecordingError.
class RecordingWriter {
 public:
  // Creates (truncates) `path` and writes the magic and `header`. Throws RecordingError naming
  // the file when it cannot.
  RecordingWriter(std::string path, std::uint64_t maxBytes, const json& header);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // `payload` is one CBOR-encoded record (encodeRecord()).
  bool append(const std::vector<std::uint8_t>& payload);
  std::uint64_t bytes() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  void writeAll(const std::vector<std::uint8_t>& framed);
  std::string path_;
  std::uint64_t maxBytes_;
  int fd_ = -1;
  std::uint64_t bytes_ = 0;
};

// A record's payload as it goes into a file or onto the Off-Nao stream.
std::vector<std::uint8_t> encodeRecord(const json& record);
// The frame (length, crc, payload) around it.
std::vector<std::uint8_t> frameRecord(const std::vector<std::uint8_t>& payload);

struct Record {
  std::string type;
  json body;                // the whole map, "type" included
  std::uint64_t offset = 0;  // of its frame in the file
};

// Reads a recording from the start. The constructor reads the magic and the header and refuses
// a file that is not a recording, or one of a newer major version (RecordingError naming the
// file and both versions); next() gives the records in order and nullopt at the end. Damage is a
// RecordingError naming the file and the record's byte offset: TruncatedRecording for a last
// record cut short, the base class for a bad length, checksum, CBOR or a record that is not a
// map with a "type".
class RecordingReader {
 public:
  explicit RecordingReader(const std::string& path);
  // From any stream (tests, the fuzz target); `name` stands for the file in messages.
  RecordingReader(std::string name, std::unique_ptr<std::istream> in);

  std::optional<Record> next();
  const json& header() const { return header_; }
  int major() const { return major_; }
  int minor() const { return minor_; }
  const std::string& name() const { return name_; }
  std::uint64_t offset() const { return offset_; }  // where the next record starts

 private:
  void readHeader();
  std::optional<Record> readFrame();
  std::string name_;
  std::unique_ptr<std::istream> in_;
  std::uint64_t offset_ = 0;
  json header_;
  int major_ = 0, minor_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace recording
