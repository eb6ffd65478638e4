// world.maps: 2D occupancy maps, each a map_server YAML or a PGM (io/map_import.h, docs/CONFIG.md, "World").
#include "explore/experiment/world_source.h"
#include "explore/io/map_import.h"

namespace explore {
namespace {

struct MapsParams : WorldSourceParams {
  double resolution = 0.0;  ///< world.resolution: metres per pixel for bare PGMs (a YAML gives its own)
};

}  // namespace

WorldSourceKind make_maps_source() {
  WorldSourceKind k;
  k.name = "maps";
  k.summary = "2D occupancy maps: map_server YAML files or PGM images";
  k.volumetric = false;
  k.imported = true;
  k.read = [](ConfigTree& t) {
    auto p = std::make_shared<MapsParams>();
    p->resolution = t.get_double("world.resolution", p->resolution);
    return p;
  };
  k.load = [](const WorldSourceParams& params, const std::string& file, const WorldLoadContext&) {
    return load_map(file, static_cast<const MapsParams&>(params).resolution);
  };
  return k;
}

}  // namespace explore
