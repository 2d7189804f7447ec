// libFuzzer harness of the mesh loader (aar::load_mesh_asset with assimp): the bytes are written
// as a .gltf file if they start with '{', else as a .glb, and loaded as the boom's mesh (its
// geometry too). Only InputError (MeshError is one) is an answer; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "aar/assets/mesh_asset.hpp"
#include "aar/boom/host/boom_mesh.hpp"
#include "aar/io/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool text = size > 0 && data[0] == '{';
  const std::filesystem::path input =
      aar::fuzz::scratch_dir() / (text ? "fuzz_input.gltf" : "fuzz_input.glb");
  aar::fuzz::write_bytes(input, data, size);
  try {
    const aar::MeshAsset mesh = aar::boom::load_boom_mesh(input.string());
    (void)aar::boom::boom_geometry(mesh);
  } catch (const aar::InputError&) {
  }
  return 0;
}
