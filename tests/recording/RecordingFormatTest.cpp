// The recording format (issue 18; robot/recording/RecordingFormat.hpp): records survive the
// round trip, old files stay readable (unknown fields ignored, missing ones defaulted), a newer
// major version is refused by name, and a cut or damaged file is an error naming the file and the
// offset, with every record before it read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"

namespace {

using namespace recording;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rs-rec-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::vector<std::uint8_t> fileBytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeBytes(const std::string& p, const std::vector<std::uint8_t>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

TouchFrame someSensors(int i) {
  TouchFrame f;
  f.timestamp = 1'000'000 + 10'000 * i;
  f.sequence = static_cast<std::uint64_t>(i);
  for (std::size_t j = 0; j < f.sensors.jointAngles.size(); ++j) f.sensors.jointAngles[j] = 0.01f * static_cast<float>(i + static_cast<int>(j));
  f.sensors.sensors[body::Sensors::InertialAccZ] = -9.81f;
  f.sensors.sonar[0] = 0.7f;
  f.standing = i % 2 == 0;
  return f;
}

PerceptionRecord somePerception() {
  PerceptionRecord p;
  p.timestampUs = 1'230'000;
  p.cycle = 7;
  p.newFrame = true;
  p.frameUs = 1'220'000;
  p.detections.ballSeen = true;
  p.detections.ball.centreU = 321.5f;
  p.detections.ball.rr.distance = 1500;
  p.detections.ball.rrValid = true;
  p.detections.numPosts = 1;
  p.detections.posts[0].colour = vision::Yellow;
  p.detections.posts[0].box = {10, 20, 30, 200};
  p.detections.numLinePoints = 3;
  p.detections.linePoints[2].rr.heading = 0.25f;
  p.localisation.pose.x = -1200;
  p.localisation.pose.var[8] = 0.04f;
  p.localisation.converged = true;
  p.localisation.ballEgo.valid = true;
  p.localisation.ballEgo.var[3] = 99;
  p.localisation.numObstacles = 1;
  p.localisation.obstacles[0].type = loc::ObstacleType::Blue;
  p.action.body.actionType = ActionCommand::Body::WALK;
  p.action.body.forward = 80;
  p.action.leds.leftEye = {true, false, true};
  p.kinematics.cameraToRobot[1].t.z = 480;
  p.game.state = gc::GameState::Playing;
  p.game.ourScore = 2;
  p.game.ourGoalColour = gc::GoalColour::Yellow;
  p.team.accepted = 12;
  p.team.mates[3].present = true;
  p.team.mates[3].accepted = 12;
  p.team.mates[3].sentUs = 1'180'000;
  p.team.mates[3].packet.player = 3;
  p.team.mates[3].packet.pose = {1500, -400, 0.5f};
  p.team.mates[3].packet.ballAgeMs = 250;
  p.teamNowUs = 1'200'000;
  return p;
}

TEST(RecordingFormat, RecordsSurviveTheRoundTrip) {
  const std::string path = tempPath("roundtrip");
  std::vector<std::uint8_t> pixels(64 * 48 * 2);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 7);
  vision::CameraFrame frame;
  frame.yuyv = pixels.data();
  frame.width = 64;
  frame.height = 48;
  frame.timestampUs = 1'220'000;
  frame.which = kinematics::Camera::Bottom;
  {
    RecordingWriter w(path, 1 << 20, header("nao1", "test"));
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(w.append(encodeRecord(encode(someSensors(i)))));
    ASSERT_TRUE(w.append(encodeRecord(encode(frame))));
    ASSERT_TRUE(w.append(encodeRecord(encode(somePerception()))));
  }
  RecordingReader r(path);
  EXPECT_EQ(r.major(), kMajorVersion);
  EXPECT_EQ(r.header().at("robot"), "nao1");
  for (int i = 0; i < 3; ++i) {
    const auto rec = r.next();
    ASSERT_TRUE(rec);
    ASSERT_EQ(rec->type, "sensors");
    const TouchFrame f = decodeSensors(rec->body), want = someSensors(i);
    EXPECT_EQ(f.timestamp, want.timestamp);
    EXPECT_EQ(f.sequence, want.sequence);
    EXPECT_EQ(f.sensors.jointAngles, want.sensors.jointAngles);
    EXPECT_EQ(f.sensors.sensors, want.sensors.sensors);
    EXPECT_EQ(f.sensors.sonar, want.sensors.sonar);
    EXPECT_EQ(f.standing, want.standing);
  }
  const auto cam = r.next();
  ASSERT_TRUE(cam);
  const CameraRecord c = decodeCamera(cam->body);
  EXPECT_EQ(c.width, 64);
  EXPECT_EQ(c.which, kinematics::Camera::Bottom);
  EXPECT_EQ(c.timestampUs, 1'220'000);
  EXPECT_EQ(c.yuyv, pixels);
  const auto per = r.next();
  ASSERT_TRUE(per);
  const PerceptionRecord p = decodePerception(per->body), want = somePerception();
  EXPECT_EQ(p.cycle, 7u);
  EXPECT_TRUE(p.detections.ballSeen);
  EXPECT_FLOAT_EQ(p.detections.ball.centreU, 321.5f);
  EXPECT_EQ(p.detections.numPosts, 1);
  EXPECT_EQ(p.detections.posts[0].colour, vision::Yellow);
  EXPECT_EQ(p.detections.posts[0].box.bottom, 200);
  EXPECT_EQ(p.detections.numLinePoints, 3);
  EXPECT_FLOAT_EQ(p.detections.linePoints[2].rr.heading, 0.25f);
  EXPECT_FLOAT_EQ(p.localisation.pose.x, -1200);
  EXPECT_FLOAT_EQ(p.localisation.pose.var[8], 0.04f);
  EXPECT_TRUE(p.localisation.converged);
  EXPECT_FLOAT_EQ(p.localisation.ballEgo.var[3], 99);
  EXPECT_EQ(p.localisation.obstacles[0].type, loc::ObstacleType::Blue);
  EXPECT_EQ(p.action.body.actionType, ActionCommand::Body::WALK);
  EXPECT_EQ(p.action.body.forward, 80);
  EXPECT_EQ(p.action.leds.leftEye, want.action.leds.leftEye);
  EXPECT_FLOAT_EQ(p.kinematics.cameraToRobot[1].t.z, 480);
  EXPECT_EQ(p.game.state, gc::GameState::Playing);
  EXPECT_EQ(p.game.ourScore, 2);
  EXPECT_EQ(p.game.ourGoalColour, gc::GoalColour::Yellow);
  EXPECT_EQ(p.team.accepted, 12u);
  EXPECT_TRUE(p.team.mates[3].present);
  EXPECT_EQ(p.team.mates[3].packet, want.team.mates[3].packet);
  EXPECT_EQ(p.team.mates[3].sentUs, 1'180'000);
  EXPECT_FALSE(p.team.mates[2].present);
  EXPECT_EQ(p.teamNowUs, 1'200'000);
  EXPECT_FALSE(r.next());
  std::filesystem::remove(path);
}

TEST(RecordingFormat, UnknownFieldsAreIgnoredAndMissingOnesDefaulted) {
  // A newer minor version's record: extra fields and record types; an older one's: fields missing.
  json newer = encode(somePerception());
  newer["futureField"] = {{"x", 1}};
  newer["detections"]["futureDetector"] = json::array({1, 2, 3});
  newer["localisation"]["pose"].push_back(42.0);  // a longer array than this reader holds
  const PerceptionRecord p = decodePerception(newer);
  EXPECT_FLOAT_EQ(p.localisation.pose.x, -1200);
  EXPECT_TRUE(p.detections.ballSeen);

  json older = encode(somePerception());
  older.erase("localisation");
  older["detections"].erase("ball");
  const PerceptionRecord q = decodePerception(older);
  EXPECT_EQ(q.localisation.pose.x, loc::LocalisationState{}.pose.x);
  EXPECT_FALSE(q.localisation.converged);
  EXPECT_EQ(q.detections.ball.centreU, 0);
  EXPECT_TRUE(q.detections.ballSeen);

  // An unknown record type and a header of a newer minor version are read, not refused.
  const std::string path = tempPath("minor");
  json h = header("nao1", "");
  h["minor"] = kMinorVersion + 5;
  h["newHeaderField"] = "x";
  {
    RecordingWriter w(path, 1 << 20, h);
    ASSERT_TRUE(w.append(encodeRecord({{"type", "hologram"}, {"us", 5}})));
    ASSERT_TRUE(w.append(encodeRecord(encode(someSensors(1)))));
  }
  RecordingReader r(path);
  EXPECT_EQ(r.minor(), kMinorVersion + 5);
  EXPECT_EQ(r.next()->type, "hologram");
  EXPECT_EQ(r.next()->type, "sensors");
  std::filesystem::remove(path);

  // A field of the wrong kind is an error naming it.
  json wrong = encode(someSensors(1));
  wrong["us"] = "soon";
  try {
    decodeSensors(wrong);
    FAIL() << "a string stamp was taken";
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("'us'"), std::string::npos) << e.what();
  }
}

TEST(RecordingFormat, ANewerMajorVersionIsRefusedNamingFileAndVersions) {
  const std::string path = tempPath("major");
  json h = header("nao1", "");
  h["major"] = kMajorVersion + 1;
  { RecordingWriter w(path, 1 << 20, h); }
  try {
    RecordingReader r(path);
    FAIL() << "a version " << kMajorVersion + 1 << " file was read";
  } catch (const RecordingError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("version " + std::to_string(kMajorVersion + 1) + "." + std::to_string(kMinorVersion)), std::string::npos) << m;
    EXPECT_NE(m.find("reads version " + std::to_string(kMajorVersion) + ".x"), std::string::npos) << m;
  }
  writeBytes(path, {'n', 'o', 't', ' ', 'o', 'n', 'e', '!', 0, 0});
  EXPECT_THROW(RecordingReader{path}, RecordingError);
  std::filesystem::remove(path);
  EXPECT_THROW(RecordingReader{path}, RecordingError);  // absent
  EXPECT_THROW(RecordingReader{"/dev/zero"}, RecordingError);  // not a regular file
}

TEST(RecordingFormat, ACutOrDamagedFileIsAnErrorAtItsOffsetAfterTheWholeRecords) {
  const std::string path = tempPath("cut");
  std::vector<std::uint64_t> offsets;
  {
    RecordingWriter w(path, 1 << 20, header("nao1", ""));
    for (int i = 0; i < 5; ++i) {
      offsets.push_back(w.bytes());
      ASSERT_TRUE(w.append(encodeRecord(encode(someSensors(i)))));
    }
  }
  const std::vector<std::uint8_t> whole = fileBytes(path);
  // Cut anywhere inside the last record: four records, then TruncatedRecording at its offset.
  for (std::size_t cut : {whole.size() - 1, whole.size() - 50, static_cast<std::size_t>(offsets[4] + 3)}) {
    writeBytes(path, {whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut)});
    RecordingReader r(path);
    int n = 0;
    try {
      while (r.next()) ++n;
      FAIL() << "a file cut at " << cut << " read to its end";
    } catch (const TruncatedRecording& e) {
      EXPECT_EQ(e.offset(), offsets[4]);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("at byte " + std::to_string(offsets[4])), std::string::npos) << e.what();
    }
    EXPECT_EQ(n, 4);
  }
  // A flipped byte in record 2's payload: the checksum, at its offset.
  std::vector<std::uint8_t> bad = whole;
  bad[static_cast<std::size_t>(offsets[2]) + 20] ^= 0x40;
  writeBytes(path, bad);
  {
    RecordingReader r(path);
    r.next();
    r.next();
    try {
      r.next();
      FAIL() << "a damaged record was read";
    } catch (const RecordingError& e) {
      EXPECT_EQ(e.offset(), offsets[2]);
      EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    }
  }
  // A huge length is refused before anything is allocated.
  bad = whole;
  for (int i = 0; i < 4; ++i) bad[static_cast<std::size_t>(offsets[1]) + static_cast<std::size_t>(i)] = 0xFF;
  writeBytes(path, bad);
  {
    RecordingReader r(path);
    r.next();
    try {
      r.next();
      FAIL();
    } catch (const RecordingError& e) {
      EXPECT_EQ(e.offset(), offsets[1]);
      EXPECT_NE(std::string(e.what()).find("exceeds"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}

TEST(RecordingFormat, Crc32IsZlibs) {
  const std::string check = "123456789";  // the CRC-32/ISO-HDLC check value
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0xCBF43926u);
  std::vector<std::uint8_t> b(1000);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(i * 31 + 7);
  // Every length (the 8-byte steps and the tail) against the bytewise definition.
  for (std::size_t n : {0u, 1u, 7u, 8u, 9u, 15u, 16u, 17u, 999u, 1000u}) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
      c ^= b[i];
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    EXPECT_EQ(crc32(b.data(), n), c ^ 0xFFFFFFFFu) << n;
  }
}

TEST(RecordingFormat, TheWriterStopsAtItsCapOnAWholeRecord) {
  const std::string path = tempPath("cap");
  int written = 0;
  std::uint64_t bytes = 0;
  {
    RecordingWriter w(path, 5000, header("nao1", ""));
    for (int i = 0; i < 100; ++i)
      if (w.append(encodeRecord(encode(someSensors(i))))) ++written;
    bytes = w.bytes();
  }
  EXPECT_GT(written, 0);
  EXPECT_LT(written, 100);
  EXPECT_LE(bytes, 5000u);
  EXPECT_EQ(std::filesystem::file_size(path), bytes);
  RecordingReader r(path);
  int n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, written);
  std::filesystem::remove(path);
}

TEST(RecordingFormat, CborShapeCheckRefusesDeepNestingAndShortItems) {
  std::vector<std::uint8_t> deep(100000, 0x81);  // [[[[...
  deep.push_back(0x01);
  EXPECT_FALSE(cborShapeOk(deep.data(), deep.size()));
  const std::vector<std::uint8_t> ok = json::to_cbor(json{{"type", "x"}, {"a", json::array({1, 2.5, "s"})}});
  EXPECT_TRUE(cborShapeOk(ok.data(), ok.size()));
  EXPECT_FALSE(cborShapeOk(ok.data(), ok.size() - 1));
  const std::vector<std::uint8_t> hugeArray = {0x9B, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_FALSE(cborShapeOk(hugeArray.data(), hugeArray.size()));
  // From a stream too: a record of deep nesting is damage at its offset, not a stack overflow.
  std::string file(kMagic, kMagic + sizeof kMagic);
  const auto h = frameRecord(encodeRecord(header("x", "")));
  file.append(h.begin(), h.end());
  const std::size_t at = file.size();
  const auto d = frameRecord(deep);
  file.append(d.begin(), d.end());
  RecordingReader r("memory", std::make_unique<std::istringstream>(file));
  try {
    r.next();
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.offset(), at);
  }
}

}  // namespace
