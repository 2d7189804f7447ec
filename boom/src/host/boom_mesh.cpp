#include "aar/boom/host/boom_mesh.hpp"

#include <limits>

namespace aar::boom {

const std::vector<std::string>& boom_required_nodes() {
  static const std::vector<std::string> v{"pivot", "telescope_root", "nozzle"};
  return v;
}

MeshAsset load_boom_mesh(const std::string& file) {
  return load_mesh_asset(file, "pivot", boom_required_nodes());
}

BoomMeshGeometry boom_geometry(const MeshAsset& a) {
  BoomMeshGeometry g;
  g.p_BB_telescope_root = a.point("telescope_root");
  g.p_BB_nozzle = a.point("nozzle");
  g.length_full_m = g.p_BB_nozzle.norm();  // from the pivot, the reference node
  if (!(g.length_full_m > 0.0)) {
    throw MeshError(a.file, "node 'nozzle' is at the pivot: the boom has no length");
  }
  if (a.has_node("nozzle_retracted")) {
    g.length_retracted_m = a.point("nozzle_retracted").norm();
    g.telescope_travel_m = g.length_full_m - g.length_retracted_m;
  } else {
    g.length_retracted_m = std::numeric_limits<double>::quiet_NaN();
    g.telescope_travel_m = std::numeric_limits<double>::quiet_NaN();
  }
  return g;
}

}  // namespace aar::boom
