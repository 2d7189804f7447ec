#include "aar/replay.hpp"
#include "aar/run_table.hpp"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "aar/boom_pose.hpp"
#include "aar/frames.hpp"
#include "aar/input_error.hpp"
#include "aar/mesh_asset.hpp"
#include "aar/timeseries.hpp"

namespace aar {

namespace {

namespace fs = std::filesystem;

// ---- inputs ---------------------------------------------------------------------------------

using Table = RunTable;

std::string resolve_asset(const fs::path& run_dir, const nlohmann::json& assets,
                          const std::string& key, const std::string& fallback,
                          const fs::path& summary, std::string* notes) {
  if (!assets.is_object() || !assets.contains(key)) {
    *notes += "assets." + key + " not given: using " + fallback + "\n";
    return fallback;
  }
  if (!assets[key].is_string()) {
    throw InputError(SourceLocation{summary.string(), 0, 0}, "assets." + key, assets[key].dump(),
                     "a path (string)");
  }
  const fs::path p = assets[key].get<std::string>();
  if (p.is_absolute()) {
    return p.string();
  }
  if (fs::exists(run_dir / p)) {
    return (run_dir / p).string();
  }
  return p.string();  // relative to the current folder; the loader reports it if missing
}

double number_or(const nlohmann::json& obj, const std::string& key, double fallback,
                 const fs::path& summary, const std::string& path, std::string* notes,
                 bool* given = nullptr) {
  if (given != nullptr) {
    *given = false;
  }
  if (!obj.is_object() || !obj.contains(key)) {
    *notes += path + " not given: using " + format_double(fallback) + "\n";
    return fallback;
  }
  if (!obj[key].is_number()) {
    throw InputError(SourceLocation{summary.string(), 0, 0}, path, obj[key].dump(), "a number");
  }
  if (given != nullptr) {
    *given = true;
  }
  return obj[key].get<double>();
}

// ---- the one W -> glTF conversion -----------------------------------------------------------

/// R_gltf_W: W (north-east-down, read as x forward, y right, z down) to glTF axes (X left, Y up,
/// Z forward). The transpose of mesh_asset.hpp's R_body_gltf; nowhere else.
Mat3 R_gltf_W() {
  return R_body_gltf().transpose();
}

aiVector3D to_ai(const Vec3& v) {
  return aiVector3D(static_cast<float>(v.x()), static_cast<float>(v.y()),
                    static_cast<float>(v.z()));
}
aiQuaternion to_ai_quat(const Mat3& R) {
  const Eigen::Quaterniond q(R);
  return aiQuaternion(static_cast<float>(q.w()), static_cast<float>(q.x()),
                      static_cast<float>(q.y()), static_cast<float>(q.z()));
}
aiMatrix4x4 to_ai_matrix(const Mat3& R, const Vec3& p) {
  aiMatrix4x4 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      m[i][j] = static_cast<float>(R(i, j));
    }
    m[i][3] = static_cast<float>(p(i));
  }
  return m;
}

// ---- scene building -------------------------------------------------------------------------

struct SceneBuilder {
  std::vector<aiMesh*> meshes;
  std::vector<aiMaterial*> materials;

  int material(const std::string& name, float r, float g, float b) {
    auto* m = new aiMaterial();
    const aiString n(name);
    m->AddProperty(&n, AI_MATKEY_NAME);
    const aiColor4D c(r, g, b, 1.0f);
    m->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
    m->AddProperty(&c, 1, AI_MATKEY_BASE_COLOR);
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }

  /// A node holding one mesh part, its vertices [m] given relative to the parent node's origin in
  /// the parent's axes (body axes: the parent's own rotation takes them to glTF).
  aiNode* part_node(const std::string& name, const MeshPart& part, const Vec3& origin,
                    int material_index) {
    auto* mesh = new aiMesh();
    mesh->mName = aiString(name);
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mMaterialIndex = static_cast<unsigned>(material_index);
    mesh->mNumVertices = static_cast<unsigned>(part.vertices_m.size());
    mesh->mVertices = new aiVector3D[mesh->mNumVertices];
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      mesh->mVertices[i] = to_ai(part.vertices_m[i] - origin);
    }
    mesh->mNumFaces = static_cast<unsigned>(part.triangles.size());
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned i = 0; i < mesh->mNumFaces; ++i) {
      mesh->mFaces[i].mNumIndices = 3;
      mesh->mFaces[i].mIndices = new unsigned[3];
      for (int k = 0; k < 3; ++k) {
        mesh->mFaces[i].mIndices[k] = part.triangles[i][static_cast<std::size_t>(k)];
      }
    }
    meshes.push_back(mesh);
    auto* node = new aiNode(name);
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1];
    node->mMeshes[0] = static_cast<unsigned>(meshes.size()) - 1;
    return node;
  }
};

aiNode* empty_node(const std::string& name, const Vec3& p) {
  auto* n = new aiNode(name);
  n->mTransformation = to_ai_matrix(Mat3::Identity(), p);
  return n;
}

void add_children(aiNode* parent, const std::vector<aiNode*>& children) {
  if (children.empty()) {
    return;
  }
  std::vector<aiNode*> c = children;
  parent->addChildren(static_cast<unsigned>(c.size()), c.data());
}

aiNodeAnim* channel(const std::string& node, const std::vector<double>& t,
                    const std::vector<Vec3>* p, const std::vector<Mat3>* R) {
  auto* ch = new aiNodeAnim();
  ch->mNodeName = aiString(node);
  const auto n = static_cast<unsigned>(t.size());
  if (p != nullptr) {
    ch->mNumPositionKeys = n;
    ch->mPositionKeys = new aiVectorKey[n];
    for (unsigned i = 0; i < n; ++i) {
      ch->mPositionKeys[i] = aiVectorKey(t[i], to_ai((*p)[i]));
    }
  }
  if (R != nullptr) {
    ch->mNumRotationKeys = n;
    ch->mRotationKeys = new aiQuatKey[n];
    for (unsigned i = 0; i < n; ++i) {
      ch->mRotationKeys[i] = aiQuatKey(t[i], to_ai_quat((*R)[i]));
    }
  }
  return ch;
}

}  // namespace

ReplayInfo write_replay(const fs::path& run_dir, const fs::path& out) {
  ReplayInfo info;
  const std::string ext = out.extension().string();
  const char* format = ext == ".glb" ? "glb2" : ext == ".gltf" ? "gltf2" : nullptr;
  if (format == nullptr) {
    throw InputError(SourceLocation{out.string(), 0, 0}, "--out", "'" + ext + "'",
                     "a file name ending in .glb or .gltf");
  }
  const fs::path summary_file = run_dir / "summary.json";
  if (!fs::is_directory(run_dir)) {
    throw InputError(SourceLocation{run_dir.string(), 0, 0}, "run folder not found");
  }
  nlohmann::json summary = nlohmann::json::object();
  {
    std::ifstream in(summary_file);
    if (!in) {
      throw InputError(SourceLocation{summary_file.string(), 0, 0}, "cannot open the summary");
    }
    try {
      summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(SourceLocation{summary_file.string(), 0, 0},
                       std::string("not valid JSON: ") + e.what());
    }
  }
  const std::string meshes_dir = std::string(AAR_SOURCE_DIR) + "/assets/meshes/";
  const nlohmann::json assets = summary.value("assets", nlohmann::json());
  info.tanker_mesh = resolve_asset(run_dir, assets, "tanker_mesh", meshes_dir + "kc30a.glb",
                                   summary_file, &info.notes);
  info.boom_mesh = resolve_asset(run_dir, assets, "boom_mesh", meshes_dir + "arbs_boom.glb",
                                 summary_file, &info.notes);
  info.ownship_mesh = resolve_asset(run_dir, assets, "ownship_mesh", meshes_dir + "e7a.glb",
                                    summary_file, &info.notes);
  const MeshAsset tanker = load_tanker_mesh(info.tanker_mesh);
  const MeshAsset boom = load_boom_mesh(info.boom_mesh);
  const MeshAsset own = load_ownship_mesh(info.ownship_mesh);
  const BoomMeshGeometry bg = boom_geometry(boom);
  const Vec3 p_TB_pivot = tanker_geometry(tanker).p_TB_boom_pivot;
  const Vec3 p_OB_uarrsi = ownship_geometry(own).p_OB_uarrsi;

  const nlohmann::json geo = summary.value("boom_geometry", nlohmann::json());
  const double elev0 = number_or(geo, "nominal_elevation_rad", 30.0 * std::numbers::pi / 180.0,
                                 summary_file, "boom_geometry.nominal_elevation_rad", &info.notes);
  const double az0 = number_or(geo, "nominal_azimuth_rad", 0.0, summary_file,
                               "boom_geometry.nominal_azimuth_rad", &info.notes);
  bool length_given = false;
  const double length_file = number_or(geo, "length_full_m", bg.length_full_m, summary_file,
                                       "boom_geometry.length_full_m", &info.notes, &length_given);
  // The summary's boom length and the boom mesh must tell the same story.
  agree_with_mesh(bg.length_full_m,
                  length_given ? std::optional<double>(length_file) : std::nullopt,
                  SourceLocation{summary_file.string(), 0, 0}, "boom_geometry.length_full_m",
                  info.boom_mesh, "nozzle");
  double x0 = 0.0;
  if (geo.is_object() && geo.contains("nominal_retraction_m")) {
    x0 = number_or(geo, "nominal_retraction_m", 0.0, summary_file,
                   "boom_geometry.nominal_retraction_m", &info.notes);
  }

  const Table tab = read_run_table(run_dir);
  // Errors name the time history's line (timeseries.csv) or its row (the binary one).
  const bool text_history = tab.text_file;
  const std::string history_file = tab.file.string();
  auto at_row = [&](std::size_t r) {
    return SourceLocation{history_file, text_history ? static_cast<int>(r) + 2 : 0, 0};
  };
  auto row_key = [&](std::size_t r, const std::string& key) {
    return text_history ? key : "row " + std::to_string(r) + ": " + key;
  };
  const int it = tab.index("t_s");
  if (it < 0) {
    throw InputError(SourceLocation{history_file, text_history ? 1 : 0, 0}, "header",
                     "no t_s column", "a t_s column");
  }
  if (tab.rows.empty()) {
    throw InputError(SourceLocation{history_file, text_history ? 2 : 0, 0},
                     "no rows: nothing to animate");
  }
  auto col = [&](const std::string& name) -> int {
    const int i = tab.index(name);
    if (i < 0) {
      info.notes += "column " + name + " absent: nominal\n";
    }
    return i;
  };
  const int c_tx = col("tanker_p_W_x_m"), c_ty = col("tanker_p_W_y_m"),
            c_tz = col("tanker_p_W_z_m");
  const int c_tphi = col("tanker_phi_rad"), c_ttheta = col("tanker_theta_rad"),
            c_tpsi = col("tanker_psi_rad");
  const int c_ox = col("p_W_x_m"), c_oy = col("p_W_y_m"), c_oz = col("p_W_z_m");
  const int c_ophi = col("phi_rad"), c_otheta = col("theta_rad"), c_opsi = col("psi_rad");
  const int c_bth = col("boom_theta_rad"), c_bps = col("boom_psi_rad"), c_bx = col("boom_x_m");

  std::vector<double> t;
  std::vector<Vec3> p_G_tanker, p_G_own, p_BB_tele;
  std::vector<Mat3> R_G_TB, R_G_OB, R_TB_BBs;
  const Mat3 R_GW = R_gltf_W();
  // Key times are the rows' t_s; only a run starting before 0 is shifted (glTF times are >= 0).
  const double t_first = tab.rows.front()[static_cast<std::size_t>(it)];
  const double t0 = t_first < 0.0 ? t_first : 0.0;
  if (t0 < 0.0) {
    info.notes += "t_s starts at " + format_double(t_first) + ": key times shifted to start at 0\n";
  }
  const Mat3 R_TB_BB_nominal = R_TB_BB_from_boom_coordinates(elev0, az0, 0.0, 0.0);
  for (std::size_t r = 0; r < tab.rows.size(); ++r) {
    const auto& row = tab.rows[r];
    auto v = [&](int c, double fallback) {
      return c < 0 ? fallback : row[static_cast<std::size_t>(c)];
    };
    const double ti = row[static_cast<std::size_t>(it)];
    if (!std::isfinite(ti) || (!t.empty() && !(ti - t0 > t.back()))) {
      throw InputError(at_row(r), row_key(r, "t_s"), format_double(ti),
                       "finite times increasing from row to row");
    }
    t.push_back(ti - t0);
    const Vec3 p_W_t(v(c_tx, 0), v(c_ty, 0), v(c_tz, 0));
    const double tphi = v(c_tphi, 0), ttheta = v(c_ttheta, 0), tpsi = v(c_tpsi, 0);
    const Mat3 R_W_TB = rotation_W_from_euler(tpsi, ttheta, tphi);
    const double theta_b = v(c_bth, 0), psi_b = v(c_bps, 0), x = v(c_bx, x0);
    // The ownship's nominal pose: nozzle (boom at its nominal pose) at the UARRSI, tanker's angles.
    const Vec3 p_W_nozzle_nom =
        p_W_t + R_W_TB * (p_TB_pivot + R_TB_BB_nominal * Vec3(-(bg.length_full_m - x0), 0, 0));
    const Vec3 p_W_own_nom = p_W_nozzle_nom - R_W_TB * p_OB_uarrsi;
    const Vec3 p_W_o(v(c_ox, p_W_own_nom.x()), v(c_oy, p_W_own_nom.y()), v(c_oz, p_W_own_nom.z()));
    const Mat3 R_W_OB =
        rotation_W_from_euler(v(c_opsi, tpsi), v(c_otheta, ttheta), v(c_ophi, tphi));
    for (double q : {p_W_t.x(), p_W_t.y(), p_W_t.z(), p_W_o.x(), p_W_o.y(), p_W_o.z(), theta_b,
                     psi_b, x, tphi, ttheta, tpsi}) {
      if (!std::isfinite(q)) {
        throw InputError(at_row(r), row_key(r, "a pose column"),
                         "a value that is not a finite number", "finite numbers");
      }
    }
    p_G_tanker.push_back(R_GW * p_W_t);
    R_G_TB.push_back(R_GW * R_W_TB);
    p_G_own.push_back(R_GW * p_W_o);
    R_G_OB.push_back(R_GW * R_W_OB);
    R_TB_BBs.push_back(R_TB_BB_from_boom_coordinates(elev0, az0, theta_b, psi_b));
    p_BB_tele.push_back(bg.p_BB_telescope_root + Vec3(x, 0, 0));
  }
  info.keys = t.size();
  info.duration_s = t.back() - t.front();

  // ---- the scene ----
  auto scene = std::make_unique<aiScene>();
  SceneBuilder sb;
  const int m_white = sb.material("white", 0.85f, 0.86f, 0.88f);
  const int m_grey = sb.material("grey", 0.55f, 0.57f, 0.60f);
  const int m_boom = sb.material("boom", 0.95f, 0.60f, 0.10f);
  const int m_own = sb.material("ownship", 0.60f, 0.65f, 0.75f);

  auto* root = new aiNode("replay");
  scene->mRootNode = root;

  // Tanker: node "tanker" at the tanker CG, axes TB (its rotation takes TB to glTF).
  auto* tanker_node = new aiNode("tanker");
  std::vector<aiNode*> tanker_children;
  for (const auto& p : tanker.parts) {
    tanker_children.push_back(
        sb.part_node("tanker." + p.name, p, Vec3::Zero(), p.name == "fuselage" ? m_white : m_grey));
  }
  for (const std::string name : {"boom_pivot", "nose", "tail", "wingtip_left", "wingtip_right",
                                 "engine_left", "engine_right"}) {
    if (tanker.has_node(name)) {
      tanker_children.push_back(empty_node("tanker." + name, tanker.point(name)));
    }
  }
  // Boom: node "boom" at the pivot (static translation in TB, animated rotation R_TB_BB), the
  // tube's parts in BB; node "telescope" (animated translation along BB x) with the telescope
  // and nozzle-head parts and the nozzle point.
  auto* boom_node = new aiNode("boom");
  boom_node->mTransformation = to_ai_matrix(R_TB_BBs.front(), p_TB_pivot);
  auto* tele_node = new aiNode("telescope");
  tele_node->mTransformation = to_ai_matrix(Mat3::Identity(), p_BB_tele.front());
  std::vector<aiNode*> boom_children, tele_children;
  for (const auto& p : boom.parts) {
    const bool on_telescope = p.name == "telescope" || p.name.rfind("nozzle", 0) == 0;
    if (on_telescope) {
      tele_children.push_back(sb.part_node("boom." + p.name, p, bg.p_BB_telescope_root, m_boom));
    } else {
      boom_children.push_back(sb.part_node("boom." + p.name, p, Vec3::Zero(), m_boom));
    }
  }
  tele_children.push_back(empty_node("boom.nozzle", bg.p_BB_nozzle - bg.p_BB_telescope_root));
  add_children(tele_node, tele_children);
  boom_children.push_back(tele_node);
  add_children(boom_node, boom_children);
  tanker_children.push_back(boom_node);
  add_children(tanker_node, tanker_children);

  // Ownship: node "ownship" at its CG, axes OB.
  auto* own_node = new aiNode("ownship");
  std::vector<aiNode*> own_children;
  for (const auto& p : own.parts) {
    own_children.push_back(sb.part_node("ownship." + p.name, p, Vec3::Zero(), m_own));
  }
  for (const auto& name : ownship_required_nodes()) {
    if (name != "cg") {
      own_children.push_back(empty_node("ownship." + name, own.point(name)));
    }
  }
  add_children(own_node, own_children);
  tanker_node->mTransformation = to_ai_matrix(R_G_TB.front(), p_G_tanker.front());
  own_node->mTransformation = to_ai_matrix(R_G_OB.front(), p_G_own.front());
  add_children(root, {tanker_node, own_node});

  scene->mNumMeshes = static_cast<unsigned>(sb.meshes.size());
  scene->mMeshes = new aiMesh*[scene->mNumMeshes];
  std::copy(sb.meshes.begin(), sb.meshes.end(), scene->mMeshes);
  scene->mNumMaterials = static_cast<unsigned>(sb.materials.size());
  scene->mMaterials = new aiMaterial*[scene->mNumMaterials];
  std::copy(sb.materials.begin(), sb.materials.end(), scene->mMaterials);

  // One animation, times in seconds (1 tick per second), one key per time-history row.
  auto* anim = new aiAnimation();
  anim->mName = aiString("run");
  anim->mTicksPerSecond = 1.0;
  anim->mDuration = t.back();
  std::vector<aiNodeAnim*> channels{
      channel("tanker", t, &p_G_tanker, &R_G_TB), channel("boom", t, nullptr, &R_TB_BBs),
      channel("telescope", t, &p_BB_tele, nullptr), channel("ownship", t, &p_G_own, &R_G_OB)};
  anim->mNumChannels = static_cast<unsigned>(channels.size());
  anim->mChannels = new aiNodeAnim*[anim->mNumChannels];
  std::copy(channels.begin(), channels.end(), anim->mChannels);
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation*[1];
  scene->mAnimations[0] = anim;

  // ---- export ----
  if (out.has_parent_path()) {
    fs::create_directories(out.parent_path());
  }
  // .glb: written under a temporary name and renamed, so a failure leaves no half file. (.gltf
  // names its buffer file after itself, so it is written in place.)
  const fs::path target = ext == ".glb" ? fs::path(out.string() + ".partial.glb") : out;
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, target.string()) != aiReturn_SUCCESS) {
    std::error_code ec;
    fs::remove(target, ec);
    throw std::runtime_error("replay: assimp could not export " + out.string() + ": " +
                             exporter.GetErrorString());
  }
  if (target != out) {
    fs::rename(target, out);
  }
  return info;
}

}  // namespace aar
