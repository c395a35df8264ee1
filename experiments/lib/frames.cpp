#include "frames.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ccd/mesh.h"

namespace experiments {
namespace {

using nlohmann::json;

struct FieldReader {
  const std::string& where;

  [[noreturn]] void fail(const std::string& what) const { throw ccd::InputError(where + ": " + what); }

  std::vector<double> numbers(const json& object, const std::string& key, std::size_t count) const {
    if (!object.is_object() || !object.contains(key)) fail("missing field '" + key + "'");
    const json& value = object[key];
    if (!value.is_array() || value.size() != count) fail("'" + key + "' must be " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const json& x : value) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail("'" + key + "' holds a non-number or a non-finite value");
      out.push_back(x.get<double>());
    }
    return out;
  }

  // Quaternions in the file are w, x, y, z and unit (up to the file's 12 digits).
  ccd::Quat rotation(const json& object, const std::string& key) const {
    const auto q = numbers(object, key, 4);
    const ccd::Quat r(q[0], q[1], q[2], q[3]);
    if (std::abs(r.norm() - 1.0) > 1e-6) fail("'" + key + "' is not a unit quaternion");
    return r.normalized();
  }

  ccd::Pose pose(const json& frame, const std::string& key) const {
    if (!frame.contains(key) || !frame[key].is_object()) fail("missing object '" + key + "'");
    const auto p = numbers(frame[key], "p", 3);
    ccd::Pose pose;
    pose.rotation = rotation(frame[key], "q").toRotationMatrix();
    pose.translation = ccd::Vec3(p[0], p[1], p[2]);
    return pose;
  }
};

}  // namespace

Frame read_frame(const nlohmann::json& f, const std::string& where) {
  const FieldReader read{where};
  if (!f.is_object()) read.fail("not an object");
  Frame frame;
  frame.fixed = read.pose(f, "fixed");
  frame.moving.start = read.pose(f, "start");
  frame.moving.end_translation = read.pose(f, "end").translation;
  if (f.contains("spin_axis")) {
    // scenario.md: R(t) = Rot(spin_axis, t spin_angle) R(q0); end.q agrees up to rounding.
    const auto axis = read.numbers(f, "spin_axis", 3);
    frame.moving.spin_axis = ccd::Vec3(axis[0], axis[1], axis[2]);
    if (std::abs(frame.moving.spin_axis.norm() - 1.0) > 1e-6) read.fail("'spin_axis' is not a unit vector");
    frame.moving.spin_axis.normalize();
    if (!f.contains("spin_angle") || !f["spin_angle"].is_number()) read.fail("missing number 'spin_angle'");
    frame.moving.spin_angle = f["spin_angle"].get<double>();
    if (!std::isfinite(frame.moving.spin_angle)) read.fail("'spin_angle' is not finite");
  } else {
    // Without a spin, the shortest rotation from start.q to end.q.
    const ccd::Quat q0 = read.rotation(f["start"], "q"), q1 = read.rotation(f["end"], "q");
    const Eigen::AngleAxisd spin(q1 * q0.inverse());
    frame.moving.spin_axis = spin.axis();
    frame.moving.spin_angle = spin.angle();
  }
  return frame;
}

FramesFile load_frames(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ccd::InputError(path + ": cannot open frames file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw ccd::InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("frames") || !doc["frames"].is_array())
    throw ccd::InputError(path + ": no 'frames' list");
  if (doc["frames"].empty()) throw ccd::InputError(path + ": the 'frames' list is empty");

  FramesFile file;
  file.path = path;
  file.scenario = doc.value("scenario", std::string());
  if (doc.contains("threshold")) {
    if (!doc["threshold"].is_number() || !(doc["threshold"].get<double>() > 0.0))
      throw ccd::InputError(path + ": 'threshold' must be a positive number");
    file.threshold = doc["threshold"].get<double>();
  }
  for (std::size_t k = 0; k < doc["frames"].size(); ++k) {
    file.frames.push_back(read_frame(doc["frames"][k], path + ": frame " + std::to_string(k)));
  }
  return file;
}

}  // namespace experiments
