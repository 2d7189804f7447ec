#include "aar/assets/mesh_asset.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "aar/assets/asset_cache.hpp"
#include "aar/io/input_file.hpp"
#include "aar/io/number_text.hpp"
#include "aar/io/yaml_reader.hpp"

namespace aar {

namespace {

using Mat4 = Eigen::Matrix4d;

/// glTF stores 32-bit floats: a translation written as 16.3 m holds 16.299999237 m. Every element
/// of a node's transform is read at that precision, as the shortest decimal that rounds to the
/// same float (16.3), and so is each composed node position: a node and the same number written
/// in a scenario then agree exactly and messages show what the generator wrote. The change is
/// below float resolution (6e-8 relative), far inside the 1 mm agreement tolerance.
double float_decimal(double v) {
  const float f = static_cast<float>(v);
  if (!std::isfinite(f)) {
    return v;
  }
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
  double d = v;
  std::from_chars(buf, end, d);
  return d;
}

Mat4 to_eigen4(const aiMatrix4x4& m) {
  Mat4 r;
  r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return r.unaryExpr([](double v) { return float_decimal(v); });
}

struct FlatNode {
  const aiNode* node = nullptr;
  Mat4 T_scene_node;  ///< node local glTF coordinates -> scene glTF coordinates (double)
};

// Deeper node hierarchies than this are refused (no asset needs more than a handful of levels;
// the bound keeps the recursion off the end of the stack).
constexpr int kMaxNodeDepth = 64;

void flatten(const std::string& file, const aiNode* n, const Mat4& T_parent, int depth,
             std::vector<FlatNode>* out) {
  if (depth > kMaxNodeDepth) {
    throw MeshError(file, "nodes nested more than " + std::to_string(kMaxNodeDepth) + " deep");
  }
  const Mat4 T = T_parent * to_eigen4(n->mTransformation);
  out->push_back({n, T});
  for (unsigned i = 0; i < n->mNumChildren; ++i) {
    flatten(file, n->mChildren[i], T, depth + 1, out);
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) {
      s += ", ";
    }
    s += n;
  }
  return s;
}

// Only glTF 2.0 goes to assimp (which would otherwise read any of its dozens of formats): a
// binary .glb with its header ("glTF", version 2, the file's length) and a JSON chunk first, or a
// text .gltf. The JSON must parse, and every buffer and image it refers to must be embedded
// (a data: URI, or the .glb's own binary chunk) or a regular file beside it, so that assimp never
// opens a device or a folder, nor anything outside the mesh's folder.
void check_gltf(const std::string& file) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".glb" && ext != ".gltf") {
    throw MeshError(file, "not a glTF 2.0 file (expected the extension .glb or .gltf)");
  }
  const std::string bytes = read_input_file(file, kMaxMeshFileBytes, "a mesh file");
  std::string json_text = bytes;
  if (ext == ".glb") {
    const auto u32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (int k = 3; k >= 0; --k) {
        v = v << 8 | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(k)]);
      }
      return v;
    };
    if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0 || u32(4) != 2 ||
        u32(8) != bytes.size() || bytes.compare(16, 4, "JSON") != 0 ||
        u32(12) > bytes.size() - 20) {
      throw MeshError(file,
                      "not a binary glTF 2.0 file (expected the header 'glTF', version 2, the "
                      "file's length, then a JSON chunk within the file)");
    }
    json_text = bytes.substr(20, u32(12));
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw MeshError(file,
                    std::string("not a glTF 2.0 file: its JSON does not parse (") + e.what() + ")");
  }
  for (const char* list : {"buffers", "images"}) {
    if (!j.is_object() || !j.contains(list) || !j[list].is_array()) {
      continue;
    }
    for (const auto& item : j[list]) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) {
        continue;
      }
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) {
        continue;
      }
      const fs::path rel = fs::path(uri).lexically_normal();
      const auto problem = rel.is_absolute() || rel.empty() || *rel.begin() == ".."
                               ? std::optional<std::string>("is not beside the mesh file")
                               : input_file_problem((fs::path(file).parent_path() / rel).string(),
                                                    kMaxMeshFileBytes, "a mesh buffer");
      if (problem) {
        throw MeshError(file, std::string("the ") + list + " URI '" + uri + "' " + *problem);
      }
    }
  }
}

}  // namespace

Mat3 R_body_gltf() noexcept {
  Mat3 R;
  // x_body = Z_gltf, y_body = -X_gltf, z_body = -Y_gltf
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return R;
}

std::string format_vec3(const Vec3& v) {
  return "(" + format_double(v.x()) + ", " + format_double(v.y()) + ", " + format_double(v.z()) +
         ")";
}

const MeshNode& MeshAsset::node(const std::string& name) const {
  const auto it = nodes.find(name);
  if (it == nodes.end()) {
    throw MeshError(file,
                    "required node '" + name + "' not found; the file has nodes: " + node_list());
  }
  return it->second;
}

const MeshPart& MeshAsset::part(const std::string& name) const {
  for (const auto& p : parts) {
    if (p.name == name) {
      return p;
    }
  }
  std::vector<std::string> names;
  for (const auto& p : parts) {
    names.push_back(p.name);
  }
  throw MeshError(file, "part '" + name + "' not found; the file has parts: " + join(names));
}

std::string MeshAsset::node_list() const {
  std::vector<std::string> names;
  for (const auto& [n, _] : nodes) {
    names.push_back(n);
  }
  return join(names);
}

std::size_t MeshAsset::triangle_count() const {
  std::size_t n = 0;
  for (const auto& p : parts) {
    n += p.triangles.size();
  }
  return n;
}

MeshAsset load_mesh_asset(const std::string& file, const std::string& reference_node,
                          const std::vector<std::string>& required_nodes) {
  if (const auto problem = input_file_problem(file, kMaxMeshFileBytes, "a mesh file")) {
    throw MeshError(file, *problem == "does not exist"
                              ? "mesh file not found"
                              : "cannot be read as a mesh file: it " + *problem);
  }
  check_gltf(file);
  Assimp::Importer importer;
  // No graph optimisation or pre-transformed vertices: those would drop or merge the empty
  // attachment nodes. No degenerate removal either: we report degenerate parts ourselves.
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) {
      why.pop_back();
    }
    throw MeshError(file, "assimp cannot read it: " + (why.empty() ? "no scene" : why));
  }

  std::vector<FlatNode> flat;
  flatten(file, scene->mRootNode, Mat4::Identity(), 0, &flat);

  MeshAsset asset;
  asset.file = file;
  asset.reference_node = reference_node;

  // Name counts, for the missing and duplicate checks.
  std::map<std::string, int> count;
  for (const auto& f : flat) {
    ++count[f.node->mName.C_Str()];
  }
  std::vector<std::string> all_names;
  for (const auto& [n, _] : count) {
    all_names.push_back(n);
  }
  std::vector<std::string> required = required_nodes;
  if (std::find(required.begin(), required.end(), reference_node) == required.end()) {
    required.insert(required.begin(), reference_node);
  }
  for (const auto& r : required) {
    const auto it = count.find(r);
    if (it == count.end()) {
      throw MeshError(
          file, "required node '" + r + "' not found; the file has nodes: " + join(all_names));
    }
    if (it->second > 1) {
      throw MeshError(file, "node '" + r + "' appears " + std::to_string(it->second) +
                                " times; attachment node names must be unique");
    }
  }

  // The reference node's frame: T_ref maps its local glTF coordinates to the scene's.
  Mat4 T_ref_inv = Mat4::Identity();
  for (const auto& f : flat) {
    if (reference_node == f.node->mName.C_Str()) {
      T_ref_inv = f.T_scene_node.inverse();
    }
  }
  const Mat3 R_BG = R_body_gltf();

  for (const auto& f : flat) {
    const Mat4 T_rel = T_ref_inv * f.T_scene_node;  // node -> reference, glTF axes
    MeshNode mn;
    mn.p_m = R_BG * T_rel.block<3, 1>(0, 3);
    for (int i = 0; i < 3; ++i) {
      mn.p_m[i] = float_decimal(mn.p_m[i]);  // the sum of decimals, back at float precision
    }
    mn.R = R_BG * T_rel.block<3, 3>(0, 0) * R_BG.transpose();
    asset.nodes.emplace(f.node->mName.C_Str(), mn);  // first occurrence wins for duplicates

    if (f.node->mNumMeshes == 0) {
      continue;
    }
    MeshPart part;
    part.name = f.node->mName.C_Str();
    for (unsigned k = 0; k < f.node->mNumMeshes; ++k) {
      const aiMesh* m = scene->mMeshes[f.node->mMeshes[k]];
      if ((m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) {
        continue;  // points and lines carry no surface
      }
      const auto base = static_cast<std::uint32_t>(part.vertices_m.size());
      for (unsigned i = 0; i < m->mNumVertices; ++i) {
        const aiVector3D& v = m->mVertices[i];
        const Eigen::Vector4d g = T_rel * Eigen::Vector4d(v.x, v.y, v.z, 1.0);
        part.vertices_m.push_back(R_BG * g.head<3>());
      }
      for (unsigned i = 0; i < m->mNumFaces; ++i) {
        const aiFace& face = m->mFaces[i];
        if (face.mNumIndices != 3) {
          continue;
        }
        part.triangles.push_back(
            {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      }
    }
    if (part.triangles.empty()) {
      continue;
    }
    bool finite = true;
    for (const auto& v : part.vertices_m) {
      finite = finite && v.allFinite();
    }
    for (const auto& t : part.triangles) {
      const Vec3& a = part.vertices_m[t[0]];
      part.area_m2 += 0.5 * (part.vertices_m[t[1]] - a).cross(part.vertices_m[t[2]] - a).norm();
    }
    if (!finite) {
      throw MeshError(file,
                      "part '" + part.name + "' is degenerate: non-finite vertex coordinates");
    }
    // 1e-6 m^2 is a square millimetre: nothing a collision or a viewer can use.
    if (!(part.area_m2 >= 1e-6)) {
      throw MeshError(file, "part '" + part.name + "' is degenerate: its " +
                                std::to_string(part.triangles.size()) +
                                " triangles have a total area of " + format_double(part.area_m2) +
                                " m^2 (expected at least 1e-06)");
    }
    asset.parts.push_back(std::move(part));
  }
  if (asset.parts.empty()) {
    throw MeshError(file,
                    "no triangle mesh in the file (only empty nodes: " + join(all_names) + ")");
  }
  return asset;
}

MeshAsset load_mesh_at_key(const YamlMap& m, const std::string& key,
                           const std::string& reference_node,
                           const std::vector<std::string>& required_nodes) {
  const std::string file = m.existing_file(key);
  try {
    std::string options = reference_node;
    for (const std::string& n : required_nodes) {
      options += '\n' + n;
    }
    return *AssetCache::process().get<MeshAsset>("mesh", file, options, [&] {
      return std::make_shared<const MeshAsset>(
          load_mesh_asset(file, reference_node, required_nodes));
    });
  } catch (const MeshError& e) {
    throw InputError(m.location_of(key), m.key_path(key) + ": " + e.what());
  }
}

const std::vector<std::string>& ownship_required_nodes() {
  static const std::vector<std::string> v{"cg",     "uarrsi",       "engine_left",   "engine_right",
                                          "nose",   "wingtip_left", "wingtip_right", "tail",
                                          "fin_top"};
  return v;
}
const std::vector<std::string>& tanker_required_nodes() {
  static const std::vector<std::string> v{"cg", "boom_pivot"};
  return v;
}

MeshAsset load_ownship_mesh(const std::string& file) {
  return load_mesh_asset(file, "cg", ownship_required_nodes());
}
MeshAsset load_tanker_mesh(const std::string& file) {
  return load_mesh_asset(file, "cg", tanker_required_nodes());
}

OwnshipMeshGeometry ownship_geometry(const MeshAsset& a) {
  OwnshipMeshGeometry g;
  g.p_OB_uarrsi = a.point("uarrsi");
  g.p_OB_engine_left = a.point("engine_left");
  g.p_OB_engine_right = a.point("engine_right");
  g.p_OB_nose = a.point("nose");
  g.p_OB_wingtip_left = a.point("wingtip_left");
  g.p_OB_wingtip_right = a.point("wingtip_right");
  g.p_OB_tail = a.point("tail");
  g.p_OB_fin_top = a.point("fin_top");
  return g;
}

TankerMeshGeometry tanker_geometry(const MeshAsset& a) {
  return {a.point("boom_pivot")};
}

namespace {
/// A difference for a message: 4 significant digits (0.1, not 0.09999999999999964).
std::string format_difference(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", d);
  return buf;
}
}  // namespace

std::string mesh_node_source(const std::string& mesh_file, const std::string& node) {
  return "the mesh " + mesh_file + " node '" + node + "'";
}

Vec3 agree_with_source(const Vec3& value, const std::optional<Vec3>& file_value,
                       const SourceLocation& where, const std::string& key_path,
                       const std::string& source, double tolerance) {
  if (file_value) {
    const double d = (*file_value - value).norm();
    if (!(d <= tolerance)) {
      throw InputError(where, key_path, format_vec3(*file_value),
                       format_vec3(value) + " as " + source + " gives it (within " +
                           format_double(tolerance) + " m; the two differ by " +
                           format_difference(d) + " m): remove the key or make the two agree");
    }
  }
  return value;
}

Vec3 agree_with_mesh(const Vec3& mesh_value, const std::optional<Vec3>& file_value,
                     const SourceLocation& where, const std::string& key_path,
                     const std::string& mesh_file, const std::string& mesh_node, double tolerance) {
  return agree_with_source(mesh_value, file_value, where, key_path,
                           mesh_node_source(mesh_file, mesh_node), tolerance);
}

double agree_with_mesh(double mesh_value, const std::optional<double>& file_value,
                       const SourceLocation& where, const std::string& key_path,
                       const std::string& mesh_file, const std::string& mesh_node,
                       double tolerance) {
  if (file_value) {
    const double d = std::abs(*file_value - mesh_value);
    if (!(d <= tolerance)) {
      throw InputError(where, key_path, format_double(*file_value),
                       format_double(mesh_value) + " as " + mesh_node_source(mesh_file, mesh_node) +
                           " gives it (within " + format_double(tolerance) +
                           " m; the two differ by " + format_difference(d) +
                           " m): remove the key or make the two agree");
    }
  }
  return mesh_value;
}

}  // namespace aar
