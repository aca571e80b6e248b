// recording_dump FILE [--json]: what a recording holds (issue 18), for a person at a desk: the
// header, then per record type the count, bytes and time span, and for perception records a
// line each (stamp, frame, ball, posts, line points, pose). --json prints every record except
// the pixels as JSON lines. A damaged or cut file is reported with its offset (exit 1).
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || (argc == 3 && std::strcmp(argv[2], "--json") != 0)) {
    std::cerr << "usage: recording_dump FILE [--json]\n";
    return 2;
  }
  const bool asJson = argc == 3;
  struct Kind {
    std::uint64_t count = 0, bytes = 0;
    std::int64_t firstUs = 0, lastUs = 0;
  };
  std::map<std::string, Kind> kinds;
  try {
    recording::RecordingReader r(argv[1]);
    std::cout << "header: " << r.header().dump() << '\n';
    std::uint64_t before = r.offset();
    while (auto rec = r.next()) {
      Kind& k = kinds[rec->type];
      const std::int64_t us = rec->body.value("us", std::int64_t{0});
      if (k.count++ == 0) k.firstUs = us;
      k.lastUs = us;
      k.bytes += r.offset() - before;
      before = r.offset();
      if (asJson) {
        nlohmann::json j = rec->body;
        if (j.contains("yuyv")) j["yuyv"] = std::to_string(j["yuyv"].get_binary().size()) + " bytes";
        std::cout << j.dump() << '\n';
      } else if (rec->type == "perception") {
        const recording::PerceptionRecord p = recording::decodePerception(rec->body);
        std::printf("%lld perception %llu: frame %d, ball %s %.0f mm, posts %d, line points %d, edges %d, robots %d; "
                    "pose (%.0f, %.0f, %.2f)%s\n",
                    static_cast<long long>(p.timestampUs), static_cast<unsigned long long>(p.cycle), p.newFrame ? 1 : 0,
                    p.detections.ballSeen ? "seen" : "-", p.detections.ball.rr.distance, p.detections.numPosts,
                    p.detections.numLinePoints, p.detections.numEdges, p.detections.numRobots,
                    p.localisation.pose.x, p.localisation.pose.y, p.localisation.pose.theta,
                    p.localisation.converged ? " converged" : "");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "recording_dump: " << e.what() << '\n';
    for (const auto& [type, k] : kinds)
      std::cerr << "  before it: " << type << " " << k.count << " records\n";
    return 1;
  }
  for (const auto& [type, k] : kinds)
    std::printf("%-12s %8llu records %12llu bytes, %.2f s\n", type.c_str(), static_cast<unsigned long long>(k.count),
                static_cast<unsigned long long>(k.bytes), (k.lastUs - k.firstUs) / 1e6);
  return 0;
}
