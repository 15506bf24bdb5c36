#include "engine/anim/gltf_import.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>

#include "engine/runtime/playback_clock.h"
#include "engine/scene/gltf_accessor.h"
#include "engine/scene/gltf_nodes.h"
#include "engine/scene/robot_scene.h"

namespace kf {

namespace {

constexpr double kFps = PlaybackClock::kStepsPerSecond;
// The longest animation read: about 46 hours of steps (a hostile file cannot make us sample forever).
constexpr double kMaxSteps = 1e7;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw AnimationFileError(where + ": " + what);
}

enum class Path { translation, rotation };

using AccessorReader = GltfAccessor<AnimationFileError>;

// One channel, read and checked: key times in steps (snapped to whole steps within the tolerance) and values.
struct Channel {
  std::size_t node = 0;  // frame index
  Path path = Path::translation;
  std::string interpolation;               // LINEAR, STEP, CUBICSPLINE
  std::vector<double> u;                   // key times in steps
  std::vector<glm::dvec4> in, value, out;  // xyz (w for rotations: x, y, z, w); tangents for CUBICSPLINE

  glm::dvec4 at(double step) const {
    if (step <= u.front()) return value.front();
    if (step >= u.back()) return value.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(u.begin(), u.end(), step) - u.begin()) - 1;
    const double td = u[k + 1] - u[k], s = (step - u[k]) / td;
    if (interpolation == "STEP") return value[k];
    if (interpolation == "CUBICSPLINE") {
      const double s2 = s * s, s3 = s2 * s;
      const double dt = td / kFps;  // tangents are per second
      glm::dvec4 p = (2 * s3 - 3 * s2 + 1) * value[k] + dt * (s3 - 2 * s2 + s) * out[k] +
                     (-2 * s3 + 3 * s2) * value[k + 1] + dt * (s3 - s2) * in[k + 1];
      if (path == Path::rotation) p = glm::normalize(p);
      return p;
    }
    if (path == Path::translation) return glm::mix(value[k], value[k + 1], s);
    const Quat a(value[k].w, value[k].x, value[k].y, value[k].z),
        b(value[k + 1].w, value[k + 1].x, value[k + 1].y, value[k + 1].z);
    const Quat q = slerp(a, b, s);  // the short way
    return {q.x, q.y, q.z, q.w};
  }
};

std::string sampler_where(const std::string& anim_where, int sampler, const char* part, int accessor) {
  return anim_where + ", sampler " + std::to_string(sampler) + " " + part + " (accessor " + std::to_string(accessor) +
         ")";
}

Channel read_channel(const tinygltf::Model& m, const tinygltf::Animation& a, std::size_t c, std::size_t node, Path path,
                     const std::string& anim_where, double step_tolerance) {
  const tinygltf::AnimationChannel& ch = a.channels[c];
  const std::string where = anim_where + ", channel " + std::to_string(c);
  if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= a.samplers.size())
    fail(where, "no sampler " + std::to_string(ch.sampler));
  const tinygltf::AnimationSampler& s = a.samplers[static_cast<std::size_t>(ch.sampler)];
  Channel out;
  out.node = node;
  out.path = path;
  out.interpolation = s.interpolation.empty() ? "LINEAR" : s.interpolation;
  if (out.interpolation != "LINEAR" && out.interpolation != "STEP" && out.interpolation != "CUBICSPLINE") {
    fail(where, "interpolation \"" + cut_for_message(out.interpolation) + "\" is not LINEAR, STEP or CUBICSPLINE");
  }
  const std::string in_where = sampler_where(anim_where, ch.sampler, "input", s.input);
  const AccessorReader input(m, s.input, in_where);
  if (input.components() != 1 || input.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(in_where, "key times must be float scalars");
  for (std::size_t i = 0; i < input.count(); ++i) {
    const double t = input.at(i, 0);
    if (t < 0) fail(in_where, "key " + std::to_string(i) + " at a negative time (" + format_double(t) + " s)");
    if (i > 0 && t <= input.at(i - 1, 0)) {
      fail(in_where, "times not increasing at key " + std::to_string(i) + " (" + format_double(t) + " s after " +
                         format_double(input.at(i - 1, 0)) + " s)");
    }
    double u = t * kFps;
    if (u > kMaxSteps)
      fail(in_where, "key " + std::to_string(i) + " at " + format_double(t) + " s: longer than Keyframer plays");
    if (std::abs(u - std::round(u)) <= step_tolerance * kFps) u = std::round(u);
    if (i > 0 && u <= out.u.back())
      fail(in_where, "keys " + std::to_string(i - 1) + " and " + std::to_string(i) + " fall on one step");
    out.u.push_back(u);
  }
  const std::string out_where = sampler_where(anim_where, ch.sampler, "output", s.output);
  const AccessorReader output(m, s.output, out_where);
  const int want = path == Path::translation ? 3 : 4;
  if (output.components() != want)
    fail(out_where, std::string(path == Path::translation ? "translations" : "rotations") + " need " +
                        std::to_string(want) + " components, found " + std::to_string(output.components()));
  if (path == Path::translation && output.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(out_where, "translations must be floats");
  if (path == Path::rotation && output.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT && !output.normalized()) {
    fail(out_where, "rotations must be floats or normalized integers");
  }
  const std::size_t per_key = out.interpolation == "CUBICSPLINE" ? 3 : 1;
  if (output.count() != per_key * input.count()) {
    fail(out_where, std::to_string(output.count()) + " outputs for " + std::to_string(input.count()) + " key times (" +
                        out.interpolation + " needs " + (per_key == 3 ? "three" : "one") + " per time)");
  }
  for (std::size_t i = 0; i < output.count(); ++i) {
    glm::dvec4 v(0.0);
    for (int k = 0; k < want; ++k) v[k] = output.at(i, k);
    if (path == Path::rotation && (per_key == 1 || i % 3 == 1)) {  // values, not tangents
      const double len = glm::length(v);
      if (!(len > 1e-12)) fail(out_where, "element " + std::to_string(i) + " is a zero-length quaternion");
      v /= len;
    }
    if (per_key == 1) out.value.push_back(v);
    else if (i % 3 == 0) out.in.push_back(v);
    else if (i % 3 == 1) out.value.push_back(v);
    else out.out.push_back(v);
  }
  return out;
}

RigTForm gltf_node_rest(const tinygltf::Node& n) {
  // A `matrix` is the node's T R S written as one (glTF 2.0, 5.25): its T and R, as a scene of your own reads it.
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) m[c][k] = n.matrix[static_cast<std::size_t>(4 * c + k)];
    if (const auto trs = decompose_trs(m)) return trs->rbt;
  }
  RigTForm r;
  if (n.translation.size() == 3) r.t = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4) {
    if (const auto q = normalised_quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])) r.r = *q;
  }
  return r;
}

double rotation_angle(const Quat& a, const Quat& b) { return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))); }

// The keyframes to keep of dense per-step frames: a keyframe is dropped when lerp and slerp between its kept
// neighbours stay within the tolerance at every step between them.
std::vector<std::int64_t> kept_steps(const std::vector<Frame>& frames, double tolerance) {
  std::vector<std::int64_t> kept{0};
  const auto last = static_cast<std::int64_t>(frames.size()) - 1;
  auto fits = [&](std::int64_t a, std::int64_t b) {
    const Frame& fa = frames[static_cast<std::size_t>(a)];
    const Frame& fb = frames[static_cast<std::size_t>(b)];
    for (std::int64_t i = a + 1; i < b; ++i) {
      const double alpha = static_cast<double>(i - a) / static_cast<double>(b - a);
      const Frame& fi = frames[static_cast<std::size_t>(i)];
      for (std::size_t r = 0; r < fi.size(); ++r) {
        if (glm::length(lerp(fa[r].t, fb[r].t, alpha) - fi[r].t) > tolerance) return false;
        if (rotation_angle(slerp(fa[r].r, fb[r].r, alpha), fi[r].r) > tolerance) return false;
      }
    }
    return true;
  };
  std::int64_t a = 0;
  while (a < last) {
    std::int64_t b = a + 1;
    while (b < last && fits(a, b + 1)) ++b;
    kept.push_back(b);
    a = b;
  }
  return kept;
}

}  // namespace

bool looks_like_gltf(std::string_view text) {
  if (text.size() >= 4 && text.substr(0, 4) == "glTF") return true;
  text = without_byte_order_mark(text);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || text[first] != '{') return false;
  if (text.find("\"keyframer-animation\"") != std::string_view::npos) return false;
  // An "asset" key and no keyframer format: glTF, even broken (then tinygltf says what is wrong with it).
  return text.find("\"asset\"") != std::string_view::npos;
}

namespace {

// The import in three stages, as an offline animation pipeline has them (ozz's gltf2ozz: raw animation, then the
// built one): (1) read the file's channels onto the frame's nodes, by name, saying what was ignored; (2) what that
// gives, raw: per node its own keys (a Channel each, in steps) over a rest pose; (3) keyframes built from the raw
// keys, exact where they allow it, else sampled and reduced. A motion-capture reader adds a first stage and reuses
// the others.
struct RawAnimation {
  Frame rest;                     // every node's pose where no channel moves it
  std::vector<Channel> channels;  // per node and path, its own key times
};

// Which animation of the file: by name, by index, or the first (saying so when there are several).
int pick_animation(const tinygltf::Model& model, const std::string& path, const GltfImportOptions& options,
                   std::vector<std::string>& notes) {
  if (model.animations.empty()) fail(path, "no animations in the file");
  if (!options.animation) {
    if (model.animations.size() > 1) {
      notes.push_back(path + ": " + std::to_string(model.animations.size()) + " animations; reading 0 '" +
                      model.animations[0].name + "' (--animation picks another)");
    }
    return 0;
  }
  const std::string& want = *options.animation;
  int found = -1;
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    if (model.animations[i].name == want) found = static_cast<int>(i);
  }
  if (found < 0 && !want.empty() && std::all_of(want.begin(), want.end(), ::isdigit) && want.size() < 9) {
    found = std::stoi(want);
  }
  if (found < 0 || static_cast<std::size_t>(found) >= model.animations.size()) {
    std::string names;
    for (std::size_t i = 0; i < model.animations.size() && i < 4; ++i)
      names += (i ? ", " : "") + std::to_string(i) + " '" + model.animations[i].name + "'";
    fail(path, "no animation " + cut_for_message(want) + " (the file has " + std::to_string(model.animations.size()) +
                   ": " + names + (model.animations.size() > 4 ? ", ..." : "") + ")");
  }
  return found;
}

// Each file node's name for matching: as a scene of your own names it (engine/scene/gltf_nodes.h) where the frame
// has that name, else its own (a robot file's "sky" is the sky camera, not "sky.3").
std::vector<std::string> match_names(const tinygltf::Model& model,
                                     const std::map<std::string, std::size_t>& frame_index) {
  std::vector<std::string> match_name(model.nodes.size());
  std::set<std::string> taken{"sky", "ground"};
  std::vector<std::vector<int>> children;
  for (const tinygltf::Node& n : model.nodes) children.push_back(n.children);
  std::vector<int> roots;
  if (!model.scenes.empty())
    roots = model
                .scenes[static_cast<std::size_t>(
                    std::clamp(model.defaultScene, 0, static_cast<int>(model.scenes.size()) - 1))]
                .nodes;
  std::vector<OrderedNode> order;
  try {
    order = preorder_nodes(children, roots);
  } catch (const std::invalid_argument&) {
    order.clear();  // a broken tree: the plain names
  }
  for (std::size_t g = 0; g < model.nodes.size(); ++g) match_name[g] = model.nodes[g].name;
  for (const OrderedNode& o : order) {
    const auto g = static_cast<std::size_t>(o.gltf_index);
    const std::string rule = gltf_frame_name(model.nodes[g].name, o.gltf_index, taken);
    if (frame_index.count(rule)) match_name[g] = rule;
  }
  return match_name;
}

// Stage 1: the animation's channels onto the frame's nodes, and the rest pose: a node's own T and R in the file
// for whatever its channels leave (Blender and three.js show a node that nothing animates as the file has it), the
// scene's own pose for a node the file lacks. What was ignored goes into `notes`, a line each.
RawAnimation read_channels(const tinygltf::Model& model, int index, const std::string& path,
                           const std::string& anim_where, const std::vector<std::string>& nodes,
                           const GltfImportOptions& options, std::vector<std::string>& notes) {
  const tinygltf::Animation& anim = model.animations[static_cast<std::size_t>(index)];
  std::map<std::string, std::size_t> frame_index;
  for (std::size_t i = 0; i < nodes.size(); ++i) frame_index[nodes[i]] = i;
  const std::vector<std::string> match_name = match_names(model, frame_index);
  RawAnimation raw;
  std::vector<std::pair<std::string, double>> scale_moves;
  std::vector<std::string> unknown;
  std::size_t unknown_count = 0, scaled = 0, weights = 0;
  std::vector<bool> animated(nodes.size(), false);
  std::vector<RigTForm> node_rest(nodes.size());
  for (std::size_t c = 0; c < anim.channels.size(); ++c) {
    const tinygltf::AnimationChannel& ch = anim.channels[c];
    const std::string where = anim_where + ", channel " + std::to_string(c);
    if (ch.target_node < 0) continue;  // a channel with no target is ignored, as the specification allows
    if (static_cast<std::size_t>(ch.target_node) >= model.nodes.size())
      fail(where, "no node " + std::to_string(ch.target_node));
    const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(ch.target_node)];
    const std::string& name = match_name[static_cast<std::size_t>(ch.target_node)];
    if (ch.target_path == "weights") {
      ++weights;
      continue;
    }
    if (ch.target_path == "scale") {
      ++scaled;
      // How far the scale moves from the node's own, relative: said in one line (scales are not keyframed).
      if (ch.sampler >= 0 && static_cast<std::size_t>(ch.sampler) < anim.samplers.size()) {
        const int out = anim.samplers[static_cast<std::size_t>(ch.sampler)].output;
        const AccessorReader values(model, out, sampler_where(anim_where, ch.sampler, "output", out));
        if (values.components() != 3) fail(where, "scales need 3 components");
        const glm::dvec3 own = n.scale.size() == 3 ? glm::dvec3(n.scale[0], n.scale[1], n.scale[2]) : glm::dvec3(1.0);
        double moved = 0.0;
        for (std::size_t i = 0; i < values.count(); ++i) {
          for (int k = 0; k < 3; ++k)
            moved = std::max(moved, std::abs(values.at(i, k) - own[k]) / std::max(std::abs(own[k]), 1e-12));
        }
        if (moved > 1e-6)
          scale_moves.emplace_back(name.empty() ? "node" + std::to_string(ch.target_node) : name, moved);
      }
      continue;
    }
    if (ch.target_path != "translation" && ch.target_path != "rotation") {
      fail(where, "unknown target path \"" + cut_for_message(ch.target_path) + "\"");
    }
    const auto it = frame_index.find(name);
    if (it == frame_index.end()) {
      if (std::find(unknown.begin(), unknown.end(), name) == unknown.end()) unknown.push_back(name);
      ++unknown_count;
      continue;
    }
    raw.channels.push_back(read_channel(model, anim, c, it->second,
                                        ch.target_path == "translation" ? Path::translation : Path::rotation,
                                        anim_where, options.step_tolerance));
    animated[it->second] = true;
    node_rest[it->second] = gltf_node_rest(n);
  }
  if (unknown_count) {
    std::string names;
    for (std::size_t i = 0; i < unknown.size() && i < 3; ++i)
      names += (i ? ", " : "") + (unknown[i].empty() ? std::string("(unnamed)") : cut_for_message(unknown[i], 40));
    notes.push_back(anim_where + ": " + std::to_string(unknown_count) +
                    " channels target nodes Keyframer does not have (" + names + (unknown.size() > 3 ? ", ..." : "") +
                    "); ignored");
  }
  if (scaled) {
    std::string moved;
    for (std::size_t i = 0; i < scale_moves.size() && i < 4; ++i) {
      moved += (i ? ", " : "") + cut_for_message(scale_moves[i].first, 40) + " by up to " +
               format_double(std::round(scale_moves[i].second * 1e6) / 1e6);
    }
    if (scale_moves.size() > 4) moved += ", ...";
    notes.push_back(anim_where + ": " + std::to_string(scaled) +
                    " scale channels not keyframed (Keyframer keys T and R); " +
                    (scale_moves.empty() ? std::string("no scale moves") : "the scale moves on " + moved));
  }
  if (weights) notes.push_back(anim_where + ": " + std::to_string(weights) + " morph-target weights channels ignored");
  if (raw.channels.empty())
    fail(anim_where, "no channel animates a Keyframer node (by name: sky, ground, robot1, robot1_head, ...)");

  Frame fallback = options.rest ? *options.rest : Frame(nodes.size());
  if (!options.rest) {
    const Scene robots = make_robot_scene();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (const auto k = frame_index_of(robots, nodes[i])) fallback[i] = robots.rbt_nodes[*k]->rbt();
    }
  }
  if (fallback.size() != nodes.size()) fail(path, "the scene's rest pose does not match its nodes");
  std::vector<bool> in_file(nodes.size(), false);
  for (std::size_t g = 0; g < model.nodes.size(); ++g) {
    const auto it = frame_index.find(match_name[g]);
    if (it == frame_index.end()) continue;
    in_file[it->second] = true;
    if (!animated[it->second]) node_rest[it->second] = gltf_node_rest(model.nodes[g]);
  }
  raw.rest.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) raw.rest[i] = in_file[i] ? node_rest[i] : fallback[i];
  return raw;
}

// Stage 3: keyframes from the raw keys. LINEAR keys all on whole steps give a keyframe at each distinct key time
// (exact); anything else is evaluated at every step and reduced to the keyframes the tolerance needs. Keyframes
// -1 and n repeat the first and the last; S is the most common segment length.
struct BuiltAnimation {
  Animation animation;
  bool exact = false;
  std::int64_t steps = 0;  // the last step
};
BuiltAnimation build_animation(const RawAnimation& raw, const std::string& anim_where, double tolerance) {
  auto frame_at = [&](double step) {
    Frame f = raw.rest;
    for (const Channel& ch : raw.channels) {
      const glm::dvec4 v = ch.at(step);
      if (ch.path == Path::translation) f[ch.node].t = Vec3(v.x, v.y, v.z);
      else f[ch.node].r = Quat(v.w, v.x, v.y, v.z);
    }
    return f;
  };

  bool exact = true;
  double end = 0;
  std::vector<std::int64_t> steps{0};
  for (const Channel& ch : raw.channels) {
    end = std::max(end, ch.u.back());
    if (ch.interpolation != "LINEAR") exact = false;
    for (const double u : ch.u) {
      if (u != std::round(u)) exact = false;
      steps.push_back(static_cast<std::int64_t>(u));
    }
  }
  std::vector<Frame> keys;
  if (exact) {
    std::sort(steps.begin(), steps.end());
    steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
    // Each node keeps its own key times: a node a channel animates gets a key only where one of its channels has
    // one (its other part sampled from its channel there); a node nothing animates keeps its pose in every
    // keyframe. A key time no channel has (step 0 before every first key) keys every node.
    std::vector<bool> animated(raw.rest.size(), false);
    for (const Channel& ch : raw.channels) animated[ch.node] = true;
    for (const std::int64_t k : steps) {
      Frame f = frame_at(static_cast<double>(k));
      std::vector<bool> keyed(f.size(), false);
      for (const Channel& ch : raw.channels) {
        if (std::binary_search(ch.u.begin(), ch.u.end(), static_cast<double>(k))) keyed[ch.node] = true;
      }
      if (std::find(keyed.begin(), keyed.end(), true) != keyed.end()) {
        for (std::size_t i = 0; i < f.size(); ++i) {
          if (animated[i] && !keyed[i]) f[i] = kNoKey;
        }
      }
      keys.push_back(std::move(f));
    }
  } else {
    const auto last = static_cast<std::int64_t>(std::ceil(end));
    std::vector<Frame> dense;
    dense.reserve(static_cast<std::size_t>(last + 1));
    for (std::int64_t k = 0; k <= last; ++k) dense.push_back(frame_at(static_cast<double>(k)));
    steps = kept_steps(dense, tolerance);
    for (const std::int64_t k : steps) keys.push_back(dense[static_cast<std::size_t>(k)]);
  }
  BuiltAnimation built;
  built.animation = animation_at_steps(std::move(keys), steps, anim_where);
  built.exact = exact;
  built.steps = steps.size() > 1 ? steps.back() : steps.back() + 1;
  return built;
}

}  // namespace

GltfImport import_gltf(std::string_view bytes, const std::string& path, const std::vector<std::string>& nodes,
                       const GltfImportOptions& options) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_image_undecoded, nullptr);  // animations need no pixels
  tinygltf::Model model;
  load_gltf<AnimationFileError>(loader, model, bytes, path);

  GltfImport result;
  result.index = pick_animation(model, path, options, result.notes);
  const tinygltf::Animation& anim = model.animations[static_cast<std::size_t>(result.index)];
  result.name = anim.name;
  const std::string anim_where =
      path + ": animation " + std::to_string(result.index) + (anim.name.empty() ? "" : " '" + anim.name + "'");
  const RawAnimation raw = read_channels(model, result.index, path, anim_where, nodes, options, result.notes);
  BuiltAnimation built = build_animation(raw, anim_where, options.tolerance);
  result.animation = std::move(built.animation);
  result.exact = built.exact;
  result.steps = built.steps;
  return result;
}

}  // namespace kf
