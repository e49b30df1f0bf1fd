// manifest.json: the session's description (docs/session-format.md, "Manifest").
// Every field read is type-checked; a wrong one is an InputError naming the
// file and the field, never a silent default.

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/session/session_internal.h"

namespace headscan {

namespace {

using nlohmann::json;

constexpr const char* kFormatName = "headscan-session";

std::string typeName(const json& v) {
  if (v.is_number()) return "a number (" + v.dump() + ")";
  if (v.is_string()) return "a string (" + v.dump() + ")";
  if (v.is_boolean()) return std::string("a boolean (") + (v.get<bool>() ? "true" : "false") + ")";
  return std::string(v.type_name());
}

[[noreturn]] void fieldError(const std::string& source, const std::string& field,
                             const std::string& what) {
  throw InputError(source, "field '" + field + "' " + what);
}

const json* member(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

double number(const json& obj, const char* key, const std::string& prefix,
              const std::string& source, std::optional<double> fallback) {
  const json* v = member(obj, key);
  const std::string field = prefix + key;
  if (!v || v->is_null()) {
    if (fallback) return *fallback;
    fieldError(source, field, "is missing");
  }
  if (!v->is_number()) fieldError(source, field, "must be a number, found " + typeName(*v));
  const double d = v->get<double>();
  if (!std::isfinite(d)) fieldError(source, field, "must be finite");
  return d;
}

std::int64_t integer(const json& obj, const char* key, const std::string& prefix,
                     const std::string& source, std::optional<std::int64_t> fallback) {
  const json* v = member(obj, key);
  const std::string field = prefix + key;
  if (!v || v->is_null()) {
    if (fallback) return *fallback;
    fieldError(source, field, "is missing");
  }
  if (!v->is_number_integer())
    fieldError(source, field, "must be an integer, found " + typeName(*v));
  return v->get<std::int64_t>();
}

std::string text(const json& obj, const char* key, const std::string& source,
                 const std::string& fallback) {
  const json* v = member(obj, key);
  if (!v || v->is_null()) return fallback;
  if (!v->is_string()) fieldError(source, key, "must be a string, found " + typeName(*v));
  return v->get<std::string>();
}

json object(const json& obj, const char* key, const std::string& source) {
  const json* v = member(obj, key);
  if (!v || v->is_null()) return json::object();
  if (!v->is_object()) fieldError(source, key, "must be a JSON object, found " + typeName(*v));
  return *v;
}

// Deeper nesting than any manifest has (ours are 4 levels deep; stage records
// add a few). nlohmann copies and compares trees recursively, so a manifest of
// 20,000 nested brackets (40 KB) overflowed the stack in fromJson, and a few
// thousand made dump(2) write megabytes of indentation (found by
// tests/fuzz/fuzz_manifest).
constexpr std::size_t kMaxManifestDepth = 64;

/// Deepest nesting of arrays and objects in JSON text, brackets inside
/// strings not counted. Linear, and needs no parsing.
std::size_t nestingDepth(const std::string& text) {
  std::size_t depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (const char c : text) {
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

nlohmann::json SessionManifest::toJson() const {
  json j;
  j["format"] = kFormatName;
  j["format_version"] = format_version;
  j["device"] = device;
  j["serial"] = serial;
  j["intrinsics"] = {{"width", intrinsics.width},
                     {"height", intrinsics.height},
                     {"fx", intrinsics.fx},
                     {"fy", intrinsics.fy},
                     {"cx", intrinsics.cx},
                     {"cy", intrinsics.cy},
                     {"min_depth_m", intrinsics.min_depth_m},
                     {"max_depth_m", intrinsics.max_depth_m}};
  j["depth_units_per_metre"] = depth_units_per_metre;
  j["frame_rate_hz"] = frame_rate_hz;
  j["clock_offset_s"] = clock_offset_s;
  j["robot"] = robot;
  j["sensor"] = sensor;
  j["scene"] = scene;
  j["stages"] = stages;
  j["complete"] = complete;
  return j;
}

SessionManifest SessionManifest::fromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object())
    throw InputError(source, "manifest must be a JSON object, found " + typeName(j));
  SessionManifest m;
  if (const json* f = member(j, "format")) {
    if (!f->is_string() || f->get<std::string>() != kFormatName)
      fieldError(source, "format",
                 std::string("must be \"") + kFormatName + "\", found " + typeName(*f));
  }
  if (!member(j, "format_version"))
    fieldError(source, "format_version", "is missing (not a headscan session manifest?)");
  const std::int64_t version = integer(j, "format_version", "", source, std::nullopt);
  if (version > kSessionFormatVersion) {
    throw InputError(source, "session format version " + std::to_string(version) +
                                 " is newer than this headscan reads (format version " +
                                 std::to_string(kSessionFormatVersion) + "); update headscan");
  }
  if (version < 1)
    fieldError(source, "format_version", "must be 1 or more, found " + std::to_string(version));
  m.format_version = static_cast<int>(version);
  m.device = text(j, "device", source, "unknown");
  m.serial = text(j, "serial", source, "");

  const json* in = member(j, "intrinsics");
  if (!in) fieldError(source, "intrinsics", "is missing");
  if (!in->is_object())
    fieldError(source, "intrinsics", "must be a JSON object, found " + typeName(*in));
  const CameraIntrinsics defaults;
  auto dimension = [&](const char* key) {
    const std::int64_t v = integer(*in, key, "intrinsics.", source, std::nullopt);
    if (v <= 0 || v > 16384)
      fieldError(source, std::string("intrinsics.") + key,
                 "must be in 1..16384, found " + std::to_string(v));
    return static_cast<int>(v);
  };
  m.intrinsics.width = dimension("width");
  m.intrinsics.height = dimension("height");
  m.intrinsics.fx = number(*in, "fx", "intrinsics.", source, std::nullopt);
  m.intrinsics.fy = number(*in, "fy", "intrinsics.", source, std::nullopt);
  m.intrinsics.cx = number(*in, "cx", "intrinsics.", source, std::nullopt);
  m.intrinsics.cy = number(*in, "cy", "intrinsics.", source, std::nullopt);
  m.intrinsics.min_depth_m =
      number(*in, "min_depth_m", "intrinsics.", source, defaults.min_depth_m);
  m.intrinsics.max_depth_m =
      number(*in, "max_depth_m", "intrinsics.", source, defaults.max_depth_m);
  if (const std::string why = m.intrinsics.validate(); !why.empty())
    fieldError(source, "intrinsics", why);

  m.depth_units_per_metre = number(j, "depth_units_per_metre", "", source, std::nullopt);
  if (m.depth_units_per_metre <= 0)
    fieldError(source, "depth_units_per_metre",
               "must be positive, found " + session_detail::formatDouble(m.depth_units_per_metre));
  m.frame_rate_hz = number(j, "frame_rate_hz", "", source, 30.0);
  if (m.frame_rate_hz <= 0)
    fieldError(source, "frame_rate_hz",
               "must be positive, found " + session_detail::formatDouble(m.frame_rate_hz));
  m.clock_offset_s = number(j, "clock_offset_s", "", source, 0.0);
  m.robot = object(j, "robot", source);
  m.sensor = object(j, "sensor", source);
  m.scene = object(j, "scene", source);
  m.stages = object(j, "stages", source);
  if (const json* c = member(j, "complete")) {
    if (!c->is_boolean())
      fieldError(source, "complete", "must be true or false, found " + typeName(*c));
    m.complete = c->get<bool>();
  } else {
    m.complete = false;
  }
  return m;
}

std::string toString(TrackingState state) {
  switch (state) {
    case TrackingState::Good:
      return "good";
    case TrackingState::Lost:
      return "lost";
    case TrackingState::Recovered:
      return "recovered";
    case TrackingState::Rejected:
      return "rejected";
  }
  return "good";
}

namespace session_detail {

SessionManifest readManifestFile(const std::filesystem::path& file) {
  const std::string content = readWholeFile(file);
  if (content.empty()) throw InputError(file, "is empty (expected the session's JSON manifest)");
  if (const std::size_t depth = nestingDepth(content); depth > kMaxManifestDepth)
    throw InputError(file, "JSON nested " + std::to_string(depth) +
                               " levels deep; a manifest has at most " +
                               std::to_string(kMaxManifestDepth));
  json j;
  try {
    j = json::parse(content);
  } catch (const json::exception& e) {
    // Not only parse_error: a number too large for a double ("1e400") is
    // out_of_range (406), and must not escape as anything but InputError
    // (found by tests/fuzz/fuzz_manifest).
    // nlohmann's message carries the byte position; keep it, drop its prefix.
    std::string what = e.what();
    if (const auto p = what.find("parse error"); p != std::string::npos)
      what = what.substr(p);
    else if (const auto q = what.find("] "); q != std::string::npos)
      what = what.substr(q + 2);
    throw InputError(file, "malformed JSON: " + what);
  }
  return SessionManifest::fromJson(j, file.string());
}

void writeManifestFile(const std::filesystem::path& file, const SessionManifest& manifest) {
  writeFileAtomically(file, manifest.toJson().dump(2) + "\n");
}

}  // namespace session_detail

}  // namespace headscan
