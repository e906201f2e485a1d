#include "polyp/anim/creature.h"

#include <algorithm>
#include <cmath>

#include "polyp/anim/groups.h"
#include "polyp/anim/message.h"
#include "polyp/anim/scene.h"

namespace polyp::anim {

int Creature::jointCount() const {
  int count = 0;
  for (const auto& part : parts) count += part.jointCount();
  return count;
}

std::vector<int> Creature::jointOffsets() const {
  std::vector<int> offsets(parts.size());
  int next = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    offsets[i] = next;
    next += parts[i].jointCount();
  }
  return offsets;
}

int Creature::findPart(const std::string& partName) const {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].name == partName) return static_cast<int>(i);
  }
  return -1;
}

int Creature::findGroup(const std::string& groupName) const {
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (groups[i].name == groupName) return static_cast<int>(i);
  }
  return -1;
}

RigidTransform Creature::restJointFrame(int part, int joint) const {
  const Part& p = parts[part];
  return {p.restFrame.rotation, p.restFrame * p.restJoints[joint]};
}

namespace {

/// The look's arrays match the skin, its colours lie in [0, 1], its image is PNG or JPEG.
void validateLook(const SkinLook& look, std::size_t vertices, const std::string& name) {
  const auto bad = [&](const char* what) { return Error(message("creature '", name, "': ", what)); };
  if (!look.colours.empty() && look.colours.size() != vertices)
    throw bad("the skin's colours do not match its vertices");
  for (const auto& c : look.colours) {
    if (!c.allFinite() || c.minCoeff() < 0.0f || c.maxCoeff() > 1.0f)
      throw bad("a skin colour is outside [0, 1]");
  }
  if (look.image.empty() != look.uvs.empty())
    throw bad("a texture needs both its image and texture coordinates");
  if (!look.uvs.empty() && look.uvs.size() != vertices)
    throw bad("the texture coordinates do not match the vertices");
  if (!look.textured.empty() && look.textured.size() != vertices)
    throw bad("the textured flags do not match the vertices");
  for (const auto& uv : look.uvs) {
    if (!uv.allFinite()) throw bad("a texture coordinate is NaN or infinite");
  }
  if (!look.image.empty() && look.imageType != "image/png" && look.imageType != "image/jpeg")
    throw bad("the texture is neither PNG nor JPEG");
}

}  // namespace

void Creature::validate() const {
  if (parts.empty()) throw Error(message("creature '", name, "' has no parts"));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    const std::string where = message("creature '", name, "', part '", p.name, "'");
    if (p.name.empty()) throw Error(message("creature '", name, "': part ", i, " has no name"));
    if (findPart(p.name) != static_cast<int>(i)) throw Error(where + ": the name is used twice");
    if (p.jointCount() < 2) throw Error(where + ": a chain needs at least 2 joints");
    for (const auto& j : p.restJoints) {
      if (!j.allFinite()) throw Error(where + ": a joint has a NaN or infinite coordinate");
    }
    if (p.parent >= static_cast<int>(i) || p.parent < -1 || (i == 0) != (p.parent == -1)) {
      throw Error(where + ": parts must be listed parents first, with exactly one root, listed first");
    }
    if (p.parent >= 0 &&
        (p.attachment.parentJoint < 0 || p.attachment.parentJoint >= parts[p.parent].jointCount())) {
      throw Error(where + message(": attachment joint ", p.attachment.parentJoint, " does not exist"));
    }
    try {
      p.layers.validate(p);
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
  }
  validateGroups(*this);
  const auto& s = skin;
  const std::size_t v = s.restVertices.size();
  if (s.joints.size() != v || s.weights.size() != v || s.vertexPart.size() != v) {
    throw Error(message("creature '", name, "': skin arrays have different vertex counts"));
  }
  const auto joints = static_cast<std::uint32_t>(jointCount());
  for (std::size_t i = 0; i < v; ++i) {
    float sum = 0.0f;
    for (int k = 0; k < SkinBinding::kMaxInfluences; ++k) {
      if (s.joints[i][k] >= joints || !(s.weights[i][k] >= 0.0f)) {
        throw Error(message("creature '", name, "': vertex ", i, " has an invalid joint or weight"));
      }
      sum += s.weights[i][k];
    }
    if (std::abs(sum - 1.0f) > 1e-4f || !s.restVertices[i].allFinite() || s.vertexPart[i] < 0 ||
        s.vertexPart[i] >= static_cast<int>(parts.size())) {
      throw Error(message("creature '", name, "': vertex ", i, " has weights not summing to 1, ",
                          "a bad position or a bad part"));
    }
  }
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    for (auto index : s.triangles[f]) {
      if (index >= v) throw Error(message("creature '", name, "': triangle ", f, " has a bad vertex"));
    }
  }
  validateLook(s.look, v, name);
}

void bindAttachments(Creature& creature) {
  constexpr std::size_t kAround = 8;
  const SkinBinding& skin = creature.skin;
  const std::vector<int> offsets = creature.jointOffsets();
  std::vector<std::vector<std::uint32_t>> vertices(creature.parts.size());  // of each part
  for (std::size_t v = 0; v < skin.vertexCount(); ++v) {
    const auto p = static_cast<std::size_t>(skin.vertexPart[v]);
    if (p < vertices.size()) vertices[p].push_back(static_cast<std::uint32_t>(v));
  }
  std::vector<std::pair<double, std::uint32_t>> near;
  for (Part& part : creature.parts) {
    part.attachment.skin.clear();
    if (part.parent < 0 || part.attachment.carriedBy == Attachment::CarriedBy::Joint) continue;
    const auto parent = static_cast<std::size_t>(part.parent);
    const auto first = static_cast<std::uint32_t>(offsets[parent]);
    const auto count = static_cast<std::uint32_t>(creature.parts[parent].jointCount());
    near.clear();
    for (const std::uint32_t v : vertices[parent])
      near.push_back({(skin.restVertices[v].cast<double>() - part.restFrame.translation).squaredNorm(), v});
    const std::size_t n =
        std::min(part.attachment.carriedBy == Attachment::CarriedBy::Vertex ? 1 : kAround, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(n), near.end());
    std::vector<double> weights(count, 0.0);
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      for (int i = 0; i < SkinBinding::kMaxInfluences; ++i) {
        const std::uint32_t j = skin.joints[near[k].second][i];
        const double w = skin.weights[near[k].second][i];
        if (w <= 0.0 || j < first || j >= first + count) continue;
        weights[j - first] += w;
        sum += w;
      }
    }
    if (sum < 1e-9) continue;  // no skin of the parent there: the attachment joint carries it
    for (double& w : weights) w /= sum;
    part.attachment.skin = std::move(weights);
  }
}

int Scene::partCount() const {
  int count = 0;
  for (const auto& c : creatures) count += static_cast<int>(c.parts.size());
  return count;
}

int Scene::jointCount() const {
  int count = 0;
  for (const auto& c : creatures) count += c.jointCount();
  return count;
}

std::size_t Scene::vertexCount() const {
  std::size_t count = 0;
  for (const auto& c : creatures) count += c.skin.vertexCount();
  return count;
}

}  // namespace polyp::anim
