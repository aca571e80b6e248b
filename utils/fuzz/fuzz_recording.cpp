// libFuzzer target: the recording reader (robot/recording/RecordingFile.hpp) and the record
// decoders (RecordCodec.hpp) on any bytes as a recording file. Properties: no crash, no
// sanitizer report, no exception but RecordingError (the file's damage, at an offset inside it)
// and FieldError (a record's field of the wrong kind); a decoded sensor record re-encodes to one
// that decodes the same, and so does a perception record's team and game.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "FuzzCheck.hpp"
#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace recording;
  try {
    RecordingReader r("fuzz", std::make_unique<std::istringstream>(std::string(reinterpret_cast<const char*>(data), size)));
    FUZZ_CHECK(r.major() >= 1 && r.major() <= kMajorVersion);
    while (auto rec = r.next()) {
      FUZZ_CHECK(rec->offset < size && r.offset() <= size);
      try {
        if (rec->type == "sensors") {
          const TouchFrame f = decodeSensors(rec->body);
          const TouchFrame g = decodeSensors(encode(f));
          FUZZ_CHECK(g.timestamp == f.timestamp && g.sequence == f.sequence);
        } else if (rec->type == "camera") {
          const CameraRecord c = decodeCamera(rec->body);
          FUZZ_CHECK(c.yuyv.size() == static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height) * 2);
        } else if (rec->type == "perception") {
          const PerceptionRecord p = decodePerception(rec->body);
          FUZZ_CHECK(p.detections.numPosts >= 0 && p.detections.numPosts <= vision::VisionFrame::MAX_POSTS);
          FUZZ_CHECK(p.detections.numLinePoints >= 0 &&
                     p.detections.numLinePoints <= vision::VisionFrame::MAX_FIELD_LINE_POINTS);
          FUZZ_CHECK(p.localisation.numObstacles >= 0 &&
                     p.localisation.numObstacles <= loc::LocalisationState::MAX_OBSTACLES);
          // The team and game (1.1) survive a round trip as they were read.
          const PerceptionRecord q = decodePerception(encode(p));
          // (As CBOR bytes: a NaN the fuzzer put in a pose is not equal to itself as a json value.)
          FUZZ_CHECK(json::to_cbor(encode(q.team)) == json::to_cbor(encode(p.team)) &&
                     json::to_cbor(encode(q.game)) == json::to_cbor(encode(p.game)) && q.teamNowUs == p.teamNowUs);
        }
      } catch (const FieldError&) {
      }
    }
  } catch (const RecordingError& e) {
    FUZZ_CHECK(e.offset() <= size);
  }
  return 0;
}
