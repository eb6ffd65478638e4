// world.scenes: 3D scenes, each a mesh (PLY, OBJ, STL, ...), a point cloud (PCD, PLY) or an OctoMap
// (io/scene_import.h, docs/WORLDS3D-IMPORT.md).
#include "explore/error.h"
#include "explore/experiment/world_source.h"
#include "explore/io/scene_import.h"

namespace explore {
namespace {

struct ScenesParams : WorldSourceParams {
  SceneImportConfig scene;  ///< world.resolution, world.up, world.margin, world.scale, world.max_voxels
};

}  // namespace

WorldSourceKind make_scenes_source() {
  WorldSourceKind k;
  k.name = "scenes";
  k.summary = "3D scenes: meshes, point clouds or OctoMaps";
  k.volumetric = true;
  k.imported = true;
  k.read = [](ConfigTree& t) {
    auto p = std::make_shared<ScenesParams>();
    auto& s = p->scene;
    s.resolution = t.get_double("world.resolution", s.resolution);
    s.up = t.get_string("world.up", s.up);
    s.margin = t.get_double("world.margin", s.margin);
    s.scale = parse_scene_scale(t.get_string("world.scale", "m"), t.where("world.scale"));
    s.max_voxels = static_cast<std::size_t>(t.get_uint64("world.max_voxels", s.max_voxels));
    validate(s, "world.");
    return p;
  };
  k.load = [](const WorldSourceParams& params, const std::string& file, const WorldLoadContext&) {
    return load_scene(file, static_cast<const ScenesParams&>(params).scene);
  };
  return k;
}

}  // namespace explore
