#pragma once
/// @file mesh_asset.hpp
/// Mesh files (glTF 2.0, read with assimp) as geometry: triangles per named part and the poses of
/// named attachment nodes, all in the asset's body axes from its reference node (`cg` for an
/// aircraft, `pivot` for the boom). The aircraft's and the boom's geometry (UARRSI, engines, wake
/// sampling points, boom pivot and lengths) comes from these nodes; see docs/meshes.md.
///
/// Axis conversion, glTF -> body (the ONE place it is applied in boomsim; the generator
/// assets/meshes/generate_meshes.py has the inverse):
///   glTF 2.0 axes are +X left, +Y up, +Z forward (right-handed). Body axes are x forward,
///   y right, z down. So x_body = Z, y_body = -X, z_body = -Y, i.e. R_body_gltf =
///   [[0,0,1],[-1,0,0],[0,-1,0]], a proper rotation (det +1). The same matrix maps a north-east-
///   down frame to glTF when boomsim writes a replay (W is treated as "x forward, z down").
///
/// Frames of the assets:
///   - ownship: OB (x forward, y right, z down, origin at the `cg` node)
///   - tanker:  TB (same axes, origin at the tanker's `cg` node)
///   - boom:    BB, the boom's body axes: origin at the `pivot` node, axes parallel to TB when the
///     boom is at zero elevation and zero azimuth, so the boom lies aft along -x and the nozzle is
///     at (-L_full, 0, 0). BB is the boom's TR frame; the boom plugin poses it (docs/meshes.md).

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aar/core/frames.hpp"
#include "aar/io/input_error.hpp"

namespace aar {

/// A mesh file that cannot be used: missing, unreadable, a required node missing, empty or
/// degenerate geometry. An InputError (boomsim exits with status 2); the message starts with the
/// file name.
class MeshError : public InputError {
 public:
  MeshError(const std::string& file, const std::string& message)
      : InputError(SourceLocation{file, 0, 0}, message) {}
};

/// R_body_gltf: takes glTF-axes components (X left, Y up, Z forward) to body-axes components
/// (x forward, y right, z down). Its transpose goes back. The only axis conversion in boomsim.
Mat3 R_body_gltf() noexcept;

/// One named part (a glTF node with a mesh): triangles in the asset's body axes [m] from the
/// reference node.
struct MeshPart {
  std::string name;                                     ///< the node's name
  std::vector<Vec3> vertices_m;                         ///< body axes, from the reference node
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices_m
  double area_m2 = 0.0;                                 ///< total triangle area
};

/// Pose of a named node relative to the reference node, in body axes.
struct MeshNode {
  Vec3 p_m = Vec3::Zero();  ///< origin of the node [m], body axes from the reference node
  /// Rotation taking the node's own body-style axes to the reference node's body axes (identity
  /// for an unrotated node).
  Mat3 R = Mat3::Identity();
};

struct MeshAsset {
  std::string file;            ///< path as given
  std::string reference_node;  ///< "cg" or "pivot"
  std::vector<MeshPart> parts;
  std::map<std::string, MeshNode> nodes;  ///< every named node in the file (parts too)

  bool has_node(const std::string& name) const { return nodes.count(name) != 0; }
  /// The node named `name`; MeshError naming the file and listing the nodes there are otherwise.
  const MeshNode& node(const std::string& name) const;
  /// Origin of node `name` [m], body axes from the reference node.
  Vec3 point(const std::string& name) const { return node(name).p_m; }
  /// The part named `name`; MeshError listing the parts otherwise.
  const MeshPart& part(const std::string& name) const;
  /// The names of every node, sorted, comma-separated (for messages).
  std::string node_list() const;
  std::size_t triangle_count() const;
};

/// Reads `file` with assimp. `reference_node` and every name in `required_nodes` must be present
/// exactly once. Throws MeshError for: a missing file ("mesh file not found"), a format assimp
/// cannot read ("assimp cannot read it: <assimp's reason>"), a missing required node ("required
/// node 'x' not found; the file has nodes: a, b, c"), a node name used more than once, no
/// triangles at all ("no triangle mesh in the file"), and a degenerate part (non-finite vertices,
/// or a total triangle area below 1e-6 m^2).
MeshAsset load_mesh_asset(const std::string& file, const std::string& reference_node,
                          const std::vector<std::string>& required_nodes);

class YamlMap;

/// Loads the mesh file named by `key` of `m` (resolved against the folder of the file that sets
/// the key; it must exist) with load_mesh_asset, through AssetCache::process() (aar/assets/
/// asset_cache.hpp: read once per process while the cache is enabled). Errors are InputErrors at
/// the key:
/// "s.yaml:4:9: tanker.mesh: FILE: required node 'boom_pivot' not found; the file has nodes: ...".
MeshAsset load_mesh_at_key(const YamlMap& m, const std::string& key,
                           const std::string& reference_node,
                           const std::vector<std::string>& required_nodes);

/// The nodes each asset kind must have.
const std::vector<std::string>& ownship_required_nodes();  ///< cg, uarrsi, engine_*, wake points
const std::vector<std::string>& tanker_required_nodes();   ///< cg, boom_pivot

/// load_mesh_asset with the ownship's / tanker's reference and required nodes (the boom's are the
/// boom's: aar/boom/host/boom_mesh.hpp).
MeshAsset load_ownship_mesh(const std::string& file);
MeshAsset load_tanker_mesh(const std::string& file);

/// The ownship's geometry from its mesh, OB axes [m] from the CG.
struct OwnshipMeshGeometry {
  Vec3 p_OB_uarrsi, p_OB_engine_left, p_OB_engine_right;
  Vec3 p_OB_nose, p_OB_wingtip_left, p_OB_wingtip_right, p_OB_tail, p_OB_fin_top;
};
OwnshipMeshGeometry ownship_geometry(const MeshAsset& ownship);

/// The tanker's geometry from its mesh, TB axes [m] from the tanker CG.
struct TankerMeshGeometry {
  Vec3 p_TB_boom_pivot;
};
TankerMeshGeometry tanker_geometry(const MeshAsset& tanker);

/// Tolerance for a number given both by a mesh node and by a scenario or aircraft file [m].
inline constexpr double kMeshAgreementTolerance_m = 1e-3;

/// "Overriding nothing silently": returns `mesh_value`. If the user's file also gives a value
/// (`file_value`) that differs from it by more than `tolerance`, throws InputError at `where`
/// (file:line:column of the key) with `key_path`, both values and the mesh file and node:
///   "s.yaml:12:5: ownship.uarrsi_m: found (10.9, 0, -2), expected (10.8, 0, -2) as the mesh
///    e7a.glb node 'uarrsi' gives it (within 0.001 m; the two differ by 0.1 m): remove the key
///    or make the two agree"
/// The same check against any source of the value, named in `source` ("the mesh e7a.glb node
/// 'uarrsi'", "the aircraft file e7a.yaml"): "... expected (10.8, 0, -2) as <source> gives it ...".
Vec3 agree_with_source(const Vec3& value, const std::optional<Vec3>& file_value,
                       const SourceLocation& where, const std::string& key_path,
                       const std::string& source, double tolerance = kMeshAgreementTolerance_m);
/// "the mesh FILE node 'NODE'" (the `source` of agree_with_source for a mesh node).
std::string mesh_node_source(const std::string& mesh_file, const std::string& node);
Vec3 agree_with_mesh(const Vec3& mesh_value, const std::optional<Vec3>& file_value,
                     const SourceLocation& where, const std::string& key_path,
                     const std::string& mesh_file, const std::string& mesh_node,
                     double tolerance = kMeshAgreementTolerance_m);
double agree_with_mesh(double mesh_value, const std::optional<double>& file_value,
                       const SourceLocation& where, const std::string& key_path,
                       const std::string& mesh_file, const std::string& mesh_node,
                       double tolerance = kMeshAgreementTolerance_m);

/// "(x, y, z)" with the shortest round-trip numbers (for messages).
std::string format_vec3(const Vec3& v);

}  // namespace aar
