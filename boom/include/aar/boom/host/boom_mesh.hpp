#pragma once
/// @file boom_mesh.hpp
/// The boom's glTF mesh: the nodes it must have and the geometry they give (the mesh format and
/// the one axis conversion are the engine's, aar/assets/mesh_asset.hpp). BB, the boom's body axes:
/// origin at the `pivot` node, axes parallel to TB with the boom at zero elevation and azimuth, so
/// the boom lies aft along -x and the nozzle is at (-L_full, 0, 0) fully extended.
/// docs/meshes.md lists the nodes.

#include <string>
#include <vector>

#include "aar/assets/mesh_asset.hpp"

namespace aar::boom {

/// The nodes a boom mesh must have: pivot (the reference), telescope_root, nozzle.
const std::vector<std::string>& boom_required_nodes();
/// load_mesh_asset with the boom's reference and required nodes.
MeshAsset load_boom_mesh(const std::string& file);

/// The boom's geometry from its mesh, BB axes [m] from the pivot, at full extension.
struct BoomMeshGeometry {
  Vec3 p_BB_telescope_root;  ///< inner end of the telescope at full extension
  Vec3 p_BB_nozzle;          ///< nozzle tip at full extension
  /// |nozzle - pivot| at full extension [m]: the boom model's L_full (d_b = L_full - x).
  double length_full_m = 0.0;
  /// |nozzle_retracted - pivot| [m] if the optional `nozzle_retracted` node is there, else NaN.
  double length_retracted_m = 0.0;
  /// length_full_m - length_retracted_m [m] (NaN without `nozzle_retracted`).
  double telescope_travel_m = 0.0;
};
/// Throws MeshError when the nozzle is at the pivot.
BoomMeshGeometry boom_geometry(const MeshAsset& boom);

}  // namespace aar::boom
