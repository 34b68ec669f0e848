// The music a project keeps (format version 5): every setting survives a save and a load, the
// track is stored relative to the project's folder when inside it, a version 4 project reads
// with no music (the migration), and bad settings are errors naming the field.

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/io/project_file.h"

namespace {

ks::ProjectMusic full_music(const std::string& track) {
  ks::ProjectMusic m;
  m.track = track;
  m.section_start = 12.5;
  m.section_end = 44.0;
  m.cut_on_bars = true;
  m.beats_per_bar = 3;
  m.downbeat = 13.1;
  m.bpm = 96.0;
  m.warp = 0.1;
  return m;
}

std::string music_error(const std::string& music) {
  const ks::Result<ks::Project> p =
      ks::parse_project(R"({"version": 5, "music": )" + music + "}", "/work/p.json");
  return p ? "" : p.error().message;
}

}  // namespace

TEST_CASE("a project's music survives a save and a load, its track relative to the project") {
  ks::Project p;
  p.music = full_music("/work/songs/waltz.ogg");
  const ks::Result<std::string> text = ks::encode_project(p, "/work/proj.json");
  REQUIRE_MESSAGE(text.ok(), (text.ok() ? "" : text.error().message));
  const nlohmann::json j = nlohmann::json::parse(*text);
  CHECK(j["version"] == 5);
  CHECK(j["music"]["track"] == "songs/waltz.ogg");
  CHECK(j["music"]["cut_on"] == "bars");
  const ks::Result<ks::Project> back = ks::parse_project(*text, "/work/proj.json");
  REQUIRE(back.ok());
  REQUIRE(back->music.has_value());
  CHECK(*back->music == full_music("/work/songs/waltz.ogg"));
  // A track outside the project's folder is stored whole.
  p.music->track = "/usr/share/music/gr1.ogg";
  CHECK(nlohmann::json::parse(*ks::encode_project(p, "/work/proj.json"))["music"]["track"] ==
        "/usr/share/music/gr1.ogg");
}

TEST_CASE("a version 4 project has no music, and is saved again as version 5 with none") {
  const std::string v4 = R"({"format": "kinesphere-project", "version": 4, "dance_cuts": 7})";
  const ks::Result<ks::Project> old = ks::parse_project(v4, "/work/old.json");
  REQUIRE(old.ok());
  CHECK_FALSE(old->music.has_value());
  CHECK(old->dance_cuts == 7);
  const nlohmann::json again = nlohmann::json::parse(*ks::encode_project(*old, "/work/old.json"));
  CHECK(again["version"] == 5);
  CHECK(again["music"].is_null());
}

TEST_CASE("only the track is needed: the other settings take their defaults") {
  const ks::Result<ks::Project> p =
      ks::parse_project(R"({"version": 5, "music": {"track": "a.wav"}})", "/work/p.json");
  REQUIRE(p.ok());
  ks::ProjectMusic expected;
  expected.track = "/work/a.wav";
  CHECK(*p->music == expected);
}

TEST_CASE("bad music settings are errors naming the field") {
  CHECK(music_error(R"({})") == "/work/p.json: /music/track: missing");
  CHECK(music_error(R"({"track": ""})") == "/work/p.json: /music/track: expected a path");
  CHECK(music_error(R"({"track": "a.ogg", "cut_on": "notes"})") ==
        "/work/p.json: /music/cut_on: expected \"beats\" or \"bars\"");
  CHECK(music_error(R"({"track": "a.ogg", "section_start": 5, "section_end": 4})") ==
        "/work/p.json: /music/section_end: must be after section_start");
  CHECK(music_error(R"({"track": "a.ogg", "warp": 0.7})").find("/music/warp") != std::string::npos);
  CHECK(music_error(R"({"track": "a.ogg", "bpm": 5})").find("/music/bpm") != std::string::npos);
  CHECK(music_error(R"({"track": "a.ogg", "beats_per_bar": 0})").find("/music/beats_per_bar") !=
        std::string::npos);
  CHECK(music_error(R"({"track": "a.ogg", "tempo": 1})").find("/music/tempo") != std::string::npos);
}
