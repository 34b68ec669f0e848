// BVH reading: a single pass over the text with an explicit joint stack (no recursion, so a
// deeply nested file cannot overflow the call stack) and a line counter for every message.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/base/read_file.h"
#include "core/motion/bvh.h"
#include "core/motion/euler.h"

namespace ks {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// A token for messages: printable, at most 24 characters.
std::string printable(std::string_view t) {
  std::string s;
  for (char c : t.substr(0, 24)) s += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (t.size() > 24) s += "...";
  return s;
}

// Parses a finite decimal number occupying the whole token ("+1.5", ".25", "-3e-2").
bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && end == t.data() + t.size() && std::isfinite(out);
}

bool parse_int(std::string_view t, long long& out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

bool parse_channel(std::string_view t, Channel& out) {
  static constexpr const char* kNames[] = {"Xposition", "Yposition", "Zposition",
                                           "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i) {
    if (iequals(t, kNames[i])) {
      out = static_cast<Channel>(i);
      return true;
    }
  }
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file, const BvhLimits& limits)
      : text_(text), file_(file), limits_(limits) {}

  Result<BvhData> run() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
    if (text_.find_first_not_of(" \t\r\n", pos_) == std::string_view::npos)
      return Error{file_ + ": empty file"};
    if (text_.find('\0') != std::string_view::npos)
      return fail("binary data (NUL byte), not a BVH text file", line_of(text_.find('\0')));
    if (auto e = hierarchy()) return *e;
    if (auto e = motion()) return *e;
    return std::move(data_);
  }

 private:
  struct Token {
    std::string_view text;
    int line = 0;
    bool eof() const { return text.empty(); }
  };

  Error fail(const std::string& what, int line) const {
    return Error{file_ + ":" + std::to_string(line) + ": " + what};
  }

  int line_of(size_t pos) const {
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + pos, '\n'));
  }

  // Next whitespace-separated token; braces are always tokens of their own.
  Token next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    size_t start = pos_;
    if (text_[pos_] == '{' || text_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' &&
             text_[pos_] != '}')
        ++pos_;
    }
    t.text = text_.substr(start, pos_ - start);
    return t;
  }

  // The rest of the current line up to an opening brace, as a joint name.
  Token name_until_brace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    Token t;
    t.line = line_;
    size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r' && text_[pos_] != '{')
      ++pos_;
    std::string_view s = text_.substr(start, pos_ - start);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    t.text = s;
    return t;
  }

  std::optional<Error> expect(std::string_view keyword) {
    Token t = next();
    if (t.eof())
      return fail("unexpected end of file, expected '" + std::string(keyword) + "'", t.line);
    if (!iequals(t.text, keyword))
      return fail("expected '" + std::string(keyword) + "', found '" + printable(t.text) + "'",
                  t.line);
    return std::nullopt;
  }

  std::optional<Error> number(double& out, const char* what) {
    Token t = next();
    if (t.eof()) return fail(std::string("unexpected end of file in ") + what, t.line);
    if (!parse_double(t.text, out))
      return fail(std::string("bad number '") + printable(t.text) + "' in " + what, t.line);
    return std::nullopt;
  }

  std::optional<Error> open_joint(int parent) {
    Token name = name_until_brace();
    if (name.text.empty()) return fail("joint without a name", name.line);
    if (static_cast<int>(data_.skeleton.joints.size()) >= limits_.max_joints)
      return fail("more than " + std::to_string(limits_.max_joints) + " joints", name.line);
    if (auto e = expect("{")) return e;
    Joint j;
    j.name = std::string(name.text);
    j.parent = parent;
    if (data_.skeleton.find(j.name) >= 0)
      data_.warnings.push_back(file_ + ":" + std::to_string(name.line) +
                               ": duplicate joint name '" + j.name + "'");
    data_.skeleton.joints.push_back(std::move(j));
    stack_.push_back(static_cast<int>(data_.skeleton.joints.size()) - 1);
    if (static_cast<int>(stack_.size()) > limits_.max_depth)
      return fail("joints nested deeper than " + std::to_string(limits_.max_depth), name.line);
    return std::nullopt;
  }

  std::optional<Error> hierarchy() {
    if (auto e = expect("HIERARCHY")) return e;
    Token root = next();
    if (root.eof() || !iequals(root.text, "ROOT"))
      return fail("no joints: expected 'ROOT', found '" + printable(root.text) + "'", root.line);
    if (auto e = open_joint(-1)) return e;
    bool in_end_site = false;
    while (!stack_.empty() || in_end_site) {
      Token t = next();
      if (t.eof())
        return fail("unexpected end of file inside the hierarchy (missing '}'?)", t.line);
      Joint& joint = data_.skeleton.joints[stack_.back()];
      if (iequals(t.text, "OFFSET")) {
        Vec3 v;
        for (int k = 0; k < 3; ++k)
          if (auto e = number(v[k], "OFFSET")) return e;
        if (in_end_site)
          joint.end_site = v;
        else
          joint.offset = v;
      } else if (iequals(t.text, "CHANNELS")) {
        if (in_end_site) return fail("CHANNELS inside an End Site", t.line);
        if (auto e = channels(joint, t.line)) return e;
      } else if (iequals(t.text, "JOINT")) {
        if (in_end_site) return fail("JOINT inside an End Site", t.line);
        if (auto e = open_joint(stack_.back())) return e;
      } else if (iequals(t.text, "End")) {
        if (in_end_site) return fail("End Site inside an End Site", t.line);
        if (auto e = expect("Site")) return e;
        if (auto e = expect("{")) return e;
        in_end_site = true;
      } else if (t.text == "}") {
        if (in_end_site)
          in_end_site = false;
        else
          stack_.pop_back();
      } else if (iequals(t.text, "ROOT")) {
        return fail("a second ROOT inside the hierarchy", t.line);
      } else if (iequals(t.text, "MOTION")) {
        return fail("'MOTION' before the hierarchy is closed (missing '}'?)", t.line);
      } else {
        return fail("unexpected '" + printable(t.text) + "' in the hierarchy", t.line);
      }
    }
    return std::nullopt;
  }

  std::optional<Error> channels(Joint& joint, int line) {
    Token t = next();
    long long n = 0;
    if (!parse_int(t.text, n) || n < 0 || n > 6)
      return fail("CHANNELS count must be 0 to 6, found '" + printable(t.text) + "'", line);
    if (!joint.channels.empty())
      return fail("second CHANNELS line for joint '" + joint.name + "'", line);
    for (long long k = 0; k < n; ++k) {
      Token c = next();
      Channel ch;
      if (c.eof()) return fail("unexpected end of file in CHANNELS", c.line);
      if (!parse_channel(c.text, ch))
        return fail("unknown channel '" + printable(c.text) + "'", c.line);
      if (std::find(joint.channels.begin(), joint.channels.end(), ch) != joint.channels.end())
        return fail(std::string("channel ") + channel_name(ch) + " listed twice", c.line);
      joint.channels.push_back(ch);
    }
    return std::nullopt;
  }

  std::optional<Error> motion() {
    Token t = next();
    if (t.eof()) return fail("unexpected end of file, expected 'MOTION'", t.line);
    if (iequals(t.text, "ROOT")) return fail("more than one ROOT is not supported", t.line);
    if (t.text == "}") return fail("unbalanced '}' after the hierarchy", t.line);
    if (!iequals(t.text, "MOTION"))
      return fail("expected 'MOTION', found '" + printable(t.text) + "'", t.line);

    // "Frames: N" (also "Frames:N").
    t = next();
    std::string_view count_text;
    if (t.text.size() > 7 && iequals(t.text.substr(0, 7), "Frames:"))
      count_text = t.text.substr(7);
    else if (iequals(t.text, "Frames:"))
      count_text = next().text;
    else
      return fail("expected 'Frames:', found '" + printable(t.text) + "'", t.line);
    long long declared = 0;
    if (!parse_int(count_text, declared) || declared < 0)
      return fail("bad frame count '" + printable(count_text) + "'", t.line);
    if (declared > limits_.max_frames)
      return fail("declares " + std::to_string(declared) + " frames, more than the limit of " +
                      std::to_string(limits_.max_frames),
                  t.line);
    data_.declared_frames = static_cast<int>(declared);

    if (auto e = expect("Frame")) return e;
    t = next();
    std::string_view time_text;
    if (t.text.size() > 5 && iequals(t.text.substr(0, 5), "Time:"))
      time_text = t.text.substr(5);
    else if (iequals(t.text, "Time:"))
      time_text = next().text;
    else
      return fail("expected 'Time:', found '" + printable(t.text) + "'", t.line);
    double dt = 0;
    if (!parse_double(time_text, dt) || dt < 1e-4 || dt > 1.0)
      return fail("frame time must be a number between 0.0001 and 1 second, found '" +
                      printable(time_text) + "'",
                  t.line);
    data_.frame_time = dt;
    return frames();
  }

  // Data lines: one frame per line, exactly channel_count numbers each; blank lines are skipped.
  std::optional<Error> frames() {
    const int channels = data_.skeleton.channel_count();
    const std::int64_t joints = static_cast<std::int64_t>(data_.skeleton.joints.size());
    if (channels == 0) return fail("the skeleton has no channels to animate", line_);
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;  // rest of the Frame Time line
    const size_t remaining = text_.size() - pos_;
    const size_t upper = std::min<size_t>(data_.declared_frames, remaining / (2 * channels) + 1);
    data_.values.reserve(upper * channels);
    int frames = 0;
    while (pos_ < text_.size()) {
      ++pos_;  // the '\n' ending the previous line
      ++line_;
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end;
      int found = 0;
      size_t k = 0;
      while (true) {
        while (k < line.size() && is_space(line[k])) ++k;
        if (k >= line.size()) break;
        size_t s = k;
        while (k < line.size() && !is_space(line[k])) ++k;
        std::string_view tok = line.substr(s, k - s);
        double v;
        if (!parse_double(tok, v))
          return fail("bad value '" + printable(tok) + "' (value " + std::to_string(found + 1) +
                          " of frame " + std::to_string(frames + 1) + ")",
                      line_);
        if (found < channels) data_.values.push_back(v);
        ++found;
      }
      if (found == 0) continue;
      if (found != channels) {
        return fail("expected " + std::to_string(channels) + " values, found " +
                        std::to_string(found) +
                        (found < channels && pos_ >= text_.size() ? " (truncated file?)" : ""),
                    line_);
      }
      if (++frames > limits_.max_frames)
        return fail("more than " + std::to_string(limits_.max_frames) + " frames", line_);
      if (static_cast<std::int64_t>(frames) * joints > limits_.max_samples)
        return fail(std::to_string(frames) + " frames of " + std::to_string(joints) +
                        " joints: more than the limit of " + std::to_string(limits_.max_samples) +
                        " joint samples",
                    line_);
    }
    if (frames == 0) return fail("no frames of motion data", line_);
    data_.frame_count = frames;
    if (frames != data_.declared_frames)
      data_.warnings.push_back(
          file_ + ": header declares " + std::to_string(data_.declared_frames) +
          " frames but the data holds " + std::to_string(frames) + "; using the data");
    return std::nullopt;
  }

  std::string_view text_;
  const std::string& file_;
  BvhLimits limits_;
  size_t pos_ = 0;
  int line_ = 1;
  std::vector<int> stack_;
  BvhData data_;
};

}  // namespace

double BvhData::fps() const {
  const double raw = 1.0 / frame_time;
  const double rounded = std::round(raw);
  return std::abs(raw - rounded) < 1e-4 * raw ? rounded : raw;
}

Result<BvhData> parse_bvh(std::string_view text, const std::string& file_name,
                          const BvhLimits& limits) {
  return Parser(text, file_name, limits).run();
}

Result<BvhData> read_bvh(const std::string& path, const BvhLimits& limits) {
  Result<std::string> text = read_file(path, limits.max_file_bytes);
  if (!text) return text.error();
  return parse_bvh(*text, path, limits);
}

Clip clip_from_bvh(const BvhData& data, const std::string& path) {
  Clip clip;
  clip.path = path;
  std::string name = path.substr(path.find_last_of("/\\") + 1);
  clip.name = name.substr(0, name.find_last_of('.'));
  clip.skeleton = data.skeleton;
  clip.fps = data.fps();
  clip.frame_count = data.frame_count;
  const int joints = clip.joint_count();
  const int channels = data.skeleton.channel_count();
  clip.translations.resize(static_cast<size_t>(data.frame_count) * joints);
  clip.rotations.resize(static_cast<size_t>(data.frame_count) * joints);
  for (int f = 0; f < data.frame_count; ++f) {
    const double* v = &data.values[static_cast<size_t>(f) * channels];
    for (int j = 0; j < joints; ++j) {
      const Joint& joint = clip.skeleton.joints[j];
      Vec3 t = joint.offset;
      Quat r = Quat::Identity();
      for (Channel c : joint.channels) {
        const double x = *v++;
        if (is_rotation(c))
          r = r * axis_rotation(channel_axis(c), x);
        else
          t[channel_axis(c)] = x;  // a position channel replaces the OFFSET component
      }
      clip.translations[static_cast<size_t>(f) * joints + j] = t;
      clip.rotations[static_cast<size_t>(f) * joints + j] = r.normalized();
    }
  }
  return clip;
}

}  // namespace ks
