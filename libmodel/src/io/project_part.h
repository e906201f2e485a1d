#pragma once
// A part in the project file (project_file.cpp): its chain, secondary settings and motion layers,
// written and read; and the small JSON helpers the files use. Internal to libmodel.

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/base64.h"
#include "core/json_read.h"
#include "polyp/anim/creature.h"
#include "polyp/anim/message.h"

namespace polyp::model::project_json {

using json_read::Json;
using json_read::Node;

inline Json vec(const anim::Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

inline Json transform(const anim::RigidTransform& t) {
  const anim::Quat& q = t.rotation;
  return {{"rotation_wxyz", Json::array({q.w(), q.x(), q.y(), q.z()})}, {"translation", vec(t.translation)}};
}

template <class T>
inline std::string blob(const std::vector<T>& items) {
  return encodeBase64(
      std::string_view(reinterpret_cast<const char*>(items.data()), items.size() * sizeof(T)));
}

inline anim::RigidTransform readTransform(const Node& n) {
  const Eigen::Vector4d q = n["rotation_wxyz"].vector<4>();
  if (q.norm() < 1e-9) n["rotation_wxyz"].fail("rotation is not a unit quaternion");
  // Unit to rounding as written: kept exactly (so a load gives back the scene that was saved).
  anim::Quat r(q[0], q[1], q[2], q[3]);
  if (std::abs(q.norm() - 1.0) > 1e-9) r.normalize();
  return {r, n["translation"].vector<3>()};
}

template <class T>
inline std::vector<T> readBlob(const Node& n, std::size_t count) {
  std::string bytes;
  try {
    bytes = decodeBase64(n.string());
  } catch (const anim::Error& e) {
    n.fail(e.what());
  }
  if (bytes.size() != count * sizeof(T)) {
    n.fail(anim::message("holds ", bytes.size(), " bytes, expected ", count * sizeof(T)));
  }
  std::vector<T> items(count);
  if (count > 0) std::memcpy(static_cast<void*>(items.data()), bytes.data(), bytes.size());
  return items;
}

/// A part's JSON (the file's `parts[i]`).
Json partJson(const anim::Creature& c, const anim::Part& p);

/// A part read from its JSON, its parent found among those of `c` already read; throws Error
/// naming where what is wrong is.
anim::Part readPart(const Node& n, const anim::Creature& c, long long version);

/// A part's motion layers (version 10's `layers`).
Json layersJson(const anim::Part& p);

/// A part's motion layers read from its JSON: version 10's `layers`, or the slots of versions
/// 1–9 (`motion`, `keyframes`, `wave`, `travel`, `joint_motions`); throws Error naming where.
void readLayers(const Node& n, anim::Part& p, long long version);

}  // namespace polyp::model::project_json
