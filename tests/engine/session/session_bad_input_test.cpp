// The session half of the broken-input corpus: each case is made here from
// a good session, and gets either a specific InputError naming the file and
// field, or a warning naming the damaged part and the rest of the session.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/io/png16.h"
#include "engine/session/session.h"
#include "tests/engine/session/session_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using test::containsText;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

void append(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::app) << text;
}

/// A closed session of `frames` frames with ground truth, in a fresh directory.
std::filesystem::path goodSession(const std::string& name, int frames = 3) {
  const auto dir = test::scratchDir(name) / "s";
  const SessionManifest m = test::testManifest();
  SessionWriter w(dir, m);
  for (int i = 0; i < frames; ++i) {
    w.addFrame(i * 0.1, test::patternFrame(m.intrinsics, i));
    w.addGroundTruthPose(i, lookAt({1.0 * i, 0, 0}, {0, 0, 1}));
  }
  w.addImu({});
  w.close();
  return dir;
}

/// The InputError message from opening `dir`; fails the test when it opens.
std::string openError(const std::filesystem::path& dir) {
  try {
    Session::open(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << dir << " opened, expected an InputError";
  return {};
}

void editManifest(const std::filesystem::path& dir,
                  const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "manifest.json"));
  edit(j);
  spit(dir / "manifest.json", j.dump(2));
}

TEST(SessionBadInput, HalfWrittenLastFrameIsSkippedWithWarnings) {
  const auto dir = goodSession("bad_half_written");
  // Frame 3: its PNG cut in half (what a non-atomic writer leaves), its
  // line whole. Frame 4: its line cut off before the newline.
  const std::string png = slurp(dir / "depth/000002.png");
  spit(dir / "depth/000003.png", png.substr(0, png.size() / 2));
  append(dir / "frames.csv", "3,0.30000000000000004,depth/000003.png\n4,0.4,depth/0000");
  const Session s = Session::open(dir);
  ASSERT_EQ(s.frameCount(), 3);
  EXPECT_EQ(s.frame(2).index, 2);
  EXPECT_TRUE(test::anyWarningContains(s, "depth/000003.png"))
      << testing::PrintToString(s.warnings());
  EXPECT_TRUE(test::anyWarningContains(s, "truncated"));
  EXPECT_TRUE(test::anyWarningContains(s, "frames.csv:6: last line is cut off"));
  EXPECT_EQ(s.loadDepth(2).data, test::patternFrame(s.manifest().intrinsics, 2).data);
}

TEST(SessionBadInput, CutOffSampleLinesAreSkipped) {
  const auto dir = goodSession("bad_cut_samples");
  append(dir / "imu.csv", "0.5,0.1,0.2,0.3,0,9.8,0,20,0,4");  // mz cut after "4"
  append(dir / "odometry.csv", "0.1,5,6\nnot,a,number\n0.2,7,8\n");
  const Session s = Session::open(dir);
  EXPECT_EQ(s.imu().size(), 1u);  // the cut line might hold a wrong value: not read
  EXPECT_TRUE(test::anyWarningContains(s, "imu.csv:3: last line is cut off"));
  ASSERT_EQ(s.odometry().size(), 2u);
  EXPECT_EQ(s.odometry()[1].left_ticks, 7);
  EXPECT_TRUE(test::anyWarningContains(s, "odometry.csv:3"));
}

TEST(SessionBadInput, MissingDepthFileIsSkippedAndPosesStayWithTheirFrames) {
  const auto dir = goodSession("bad_missing_png");
  std::filesystem::remove(dir / "depth/000001.png");
  const Session s = Session::open(dir);
  ASSERT_EQ(s.frameCount(), 2);
  EXPECT_EQ(s.frame(1).index, 2);
  EXPECT_TRUE(test::anyWarningContains(s, "frame 1 (depth/000001.png) file is missing"));
  // Poses follow the frame index, not the position.
  EXPECT_NEAR(s.groundTruthPose(1)->translation().x(), 2.0, 1e-12);
}

TEST(SessionBadInput, WrongImageSize) {
  const auto dir = goodSession("bad_image_size");
  writePng16(dir / "depth/000001.png", {10, 8, std::vector<std::uint16_t>(80, 1000)});
  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), 2);
  EXPECT_TRUE(test::anyWarningContains(s, "is 10 x 8, the session's are 64 x 48"));

  // Replaced after the session was opened: loadDepth names the file.
  writePng16(dir / "depth/000002.png", {10, 8, std::vector<std::uint16_t>(80, 1000)});
  try {
    s.loadDepth(1);
    FAIL() << "a wrong-sized frame decoded";
  } catch (const InputError& e) {
    EXPECT_TRUE(containsText(e.what(), "000002.png")) << e.what();
    EXPECT_TRUE(containsText(e.what(), "10 x 8")) << e.what();
  }
}

TEST(SessionBadInput, CorruptPngBodyFailsLoadDepthNamingTheFile) {
  const auto dir = goodSession("bad_png_body");
  std::string png = slurp(dir / "depth/000000.png");
  for (std::size_t i = 60; i < png.size() - 20; i += 7)
    png[i] = static_cast<char>(png[i] ^ 0x5a);
  spit(dir / "depth/000000.png", png);  // header and IEND intact: passes the cheap check
  const Session s = Session::open(dir);
  ASSERT_EQ(s.frameCount(), 3);
  try {
    s.loadDepth(0);
    FAIL() << "a corrupt PNG decoded";
  } catch (const InputError& e) {
    EXPECT_TRUE(containsText(e.what(), "000000.png")) << e.what();
  }
}

TEST(SessionBadInput, ManifestOfANewerFormatVersionNamesBothVersions) {
  const auto dir = goodSession("bad_newer_version");
  editManifest(dir, [](nlohmann::json& j) { j["format_version"] = kSessionFormatVersion + 1; });
  const std::string e = openError(dir);
  EXPECT_TRUE(containsText(e, "manifest.json")) << e;
  EXPECT_TRUE(containsText(e, "version " + std::to_string(kSessionFormatVersion + 1))) << e;
  EXPECT_TRUE(containsText(e, "format version " + std::to_string(kSessionFormatVersion))) << e;
}

TEST(SessionBadInput, MalformedJsonEmptyAndMissingVersion) {
  const auto dir = goodSession("bad_json");
  const std::string good = slurp(dir / "manifest.json");
  spit(dir / "manifest.json", good.substr(0, good.size() / 2));
  std::string e = openError(dir);
  EXPECT_TRUE(containsText(e, "manifest.json: malformed JSON")) << e;

  spit(dir / "manifest.json", "");
  e = openError(dir);
  EXPECT_TRUE(containsText(e, "manifest.json: is empty")) << e;

  spit(dir / "manifest.json", "[1, 2]");
  e = openError(dir);
  EXPECT_TRUE(containsText(e, "must be a JSON object")) << e;

  spit(dir / "manifest.json", good);
  editManifest(dir, [](nlohmann::json& j) { j.erase("format_version"); });
  e = openError(dir);
  EXPECT_TRUE(containsText(e, "field 'format_version' is missing")) << e;
}

// Found by tests/fuzz/fuzz_manifest: a number beyond a double's range is
// nlohmann's out_of_range, not parse_error, and escaped Session::open as a
// foreign exception instead of an InputError naming the file.
TEST(SessionBadInput, NumberTooLargeForADoubleIsMalformedJson) {
  const auto dir = goodSession("bad_json_overflow");
  std::string text = slurp(dir / "manifest.json");
  const auto at = text.find("\"frame_rate_hz\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"huge\": 1e400, ");
  spit(dir / "manifest.json", text);
  const std::string e = openError(dir);
  EXPECT_TRUE(containsText(e, "manifest.json: malformed JSON")) << e;
  EXPECT_TRUE(containsText(e, "1e400")) << e;
}

// Found by tests/fuzz/fuzz_manifest: 20,000 nested brackets in a stage record
// overflowed the stack (nlohmann copies trees recursively). Refused before
// parsing now, with the depth in the message.
TEST(SessionBadInput, DeeplyNestedJsonIsRefused) {
  const auto dir = goodSession("bad_json_deep");
  std::string text = slurp(dir / "manifest.json");
  const auto at = text.find("\"frame_rate_hz\"");
  ASSERT_NE(at, std::string::npos);
  const int levels = 200000;
  text.insert(at, "\"deep\": " + std::string(levels, '[') + std::string(levels, ']') + ", ");
  spit(dir / "manifest.json", text);
  const std::string e = openError(dir);
  EXPECT_TRUE(containsText(e, "manifest.json: JSON nested 200001 levels deep")) << e;

  // Brackets inside strings are text, not nesting.
  std::string good = slurp(dir / "manifest.json");
  good.erase(at, std::string("\"deep\": ").size() + 2 * levels + 2);
  good.insert(at, "\"text\": \"" + std::string(1000, '[') + "\\\"{{\", ");
  spit(dir / "manifest.json", good);
  EXPECT_NO_THROW(Session::open(dir));
}

TEST(SessionBadInput, WrongTypedFieldsAreNamed) {
  const auto dir = goodSession("bad_types");
  const std::string good = slurp(dir / "manifest.json");
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](nlohmann::json& j) { j["intrinsics"]["fx"] = "fivehundred"; },
       "field 'intrinsics.fx' must be a number"},
      {[](nlohmann::json& j) { j["intrinsics"]["width"] = 64.5; },
       "field 'intrinsics.width' must be an integer"},
      {[](nlohmann::json& j) { j["intrinsics"].erase("cy"); }, "field 'intrinsics.cy' is missing"},
      {[](nlohmann::json& j) { j["intrinsics"] = 3; }, "field 'intrinsics' must be a JSON object"},
      {[](nlohmann::json& j) { j["format_version"] = "1"; },
       "field 'format_version' must be an integer"},
      {[](nlohmann::json& j) { j["depth_units_per_metre"] = -1000; },
       "field 'depth_units_per_metre' must be positive"},
      {[](nlohmann::json& j) { j["device"] = 7; }, "field 'device' must be a string"},
      {[](nlohmann::json& j) { j["robot"] = "fast"; }, "field 'robot' must be a JSON object"},
      {[](nlohmann::json& j) { j["complete"] = "yes"; }, "field 'complete' must be true or false"},
      {[](nlohmann::json& j) { j["format"] = "ply"; },
       "field 'format' must be \"headscan-session\""},
  };
  for (const Case& c : cases) {
    spit(dir / "manifest.json", good);
    editManifest(dir, c.edit);
    const std::string e = openError(dir);
    EXPECT_TRUE(containsText(e, "manifest.json: " + c.expected)) << e;
  }
}

TEST(SessionBadInput, IntrinsicsThatFailValidation) {
  const auto dir = goodSession("bad_intrinsics");
  editManifest(dir, [](nlohmann::json& j) { j["intrinsics"]["fy"] = -365.5; });
  std::string e = openError(dir);
  EXPECT_TRUE(containsText(e, "field 'intrinsics' focal lengths")) << e;
  editManifest(dir, [](nlohmann::json& j) {
    j["intrinsics"]["fy"] = 50.0;
    j["intrinsics"]["max_depth_m"] = 0.1;
  });
  e = openError(dir);
  EXPECT_TRUE(containsText(e, "field 'intrinsics' depth range")) << e;
}

TEST(SessionBadInput, NotASessionAndFilesWhereDirectoriesBelong) {
  const auto root = test::scratchDir("bad_not_session");
  std::string e = openError(root);
  EXPECT_TRUE(containsText(e, "is not a session")) << e;

  e = openError(root / "nowhere");
  EXPECT_TRUE(containsText(e, "nowhere: does not exist")) << e;

  spit(root / "file.txt", "hello");
  e = openError(root / "file.txt");
  EXPECT_TRUE(containsText(e, "file.txt: is a file, expected a session directory")) << e;

  spit(root / "frames.csv", "index,timestamp_s,file\n");
  e = openError(root);
  EXPECT_TRUE(containsText(e, "has frames.csv but no manifest.json")) << e;

  const auto dir = goodSession("bad_depth_is_file");
  std::filesystem::remove_all(dir / "depth");
  spit(dir / "depth", "oops");
  e = openError(dir);
  EXPECT_TRUE(containsText(e, "depth: is a file, expected the directory")) << e;

  const auto dir2 = goodSession("bad_csv_is_dir");
  std::filesystem::remove(dir2 / "frames.csv");
  std::filesystem::create_directory(dir2 / "frames.csv");
  e = openError(dir2);
  EXPECT_TRUE(containsText(e, "frames.csv: is a directory, expected a file")) << e;

  const auto dir3 = goodSession("bad_manifest_is_dir");
  std::filesystem::remove(dir3 / "manifest.json");
  std::filesystem::create_directory(dir3 / "manifest.json");
  e = openError(dir3);
  EXPECT_TRUE(containsText(e, "manifest.json: is a directory")) << e;
}

TEST(SessionBadInput, ForeignCsvHeaderIsAnError) {
  const auto dir = goodSession("bad_csv_header");
  spit(dir / "imu.csv", "time,wx,wy,wz\n0,1,2,3\n");
  const std::string e = openError(dir);
  EXPECT_TRUE(containsText(e, "imu.csv: first line must be 't,gx,gy,gz,ax,ay,az,mx,my,mz'")) << e;
}

TEST(SessionBadInput, MissingSampleFilesAndBrokenPoseLinesAreWarnings) {
  const auto dir = goodSession("bad_missing_samples");
  std::filesystem::remove(dir / "odometry.csv");
  append(dir / "groundtruth/poses.txt", "7 1 2 3 0 0 0 0\n8 1 2\n");  // zero quaternion, short line
  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), 3);
  EXPECT_TRUE(test::anyWarningContains(s, "odometry.csv: missing"));
  EXPECT_TRUE(test::anyWarningContains(s, "poses.txt:5: quaternion has length 0"));
  EXPECT_TRUE(test::anyWarningContains(s, "poses.txt:6: expected 8 fields"));
  EXPECT_EQ(s.groundTruthPoses().size(), 3u);
}

TEST(SessionBadInput, ManyBrokenLinesGiveAFewNamedWarningsAndACount) {
  const auto dir = goodSession("bad_many_lines");
  std::string junk;
  for (int i = 0; i < 1000; ++i)
    junk += "garbage\n";
  append(dir / "imu.csv", junk);
  const Session s = Session::open(dir);
  EXPECT_EQ(s.imu().size(), 1u);
  EXPECT_LT(s.warnings().size(), 10u);
  EXPECT_TRUE(test::anyWarningContains(s, "1000 in all"));
}

TEST(SessionBadInput, UnreadableManifest) {
  const auto dir = goodSession("bad_permissions");
  std::filesystem::permissions(dir / "manifest.json", std::filesystem::perms::none);
  // Root reads any file, so the open runs in a child that drops to "nobody"
  // when the suite runs as root. Exit 0: the expected error; 1: another
  // outcome; 77: could not drop privileges.
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(77);
    try {
      Session::open(dir);
    } catch (const InputError& e) {
      ::_exit(containsText(e.what(), "manifest.json: cannot be opened for reading") ? 0 : 1);
    } catch (...) {
    }
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::filesystem::permissions(dir / "manifest.json", std::filesystem::perms::owner_all);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot drop root privileges here";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "no 'cannot be opened for reading' error for " << dir;
}

TEST(SessionBadInput, StageRecordNeedsAManifest) {
  const auto root = test::scratchDir("bad_stage_record");
  EXPECT_THROW(writeStageRecord(root, "reconstruct", {{"a", 1}}), InputError);
}

}  // namespace
}  // namespace headscan
