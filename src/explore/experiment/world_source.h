#pragma once
// World sources: where the ground-truth worlds of an experiment come from. The default is a generator
// (world.generator or world.generators, eval.worlds seeded draws, world/generator.h). The others each
// read a list of files, world.<name>, one world per entry, and their own world.* parameters. A new file
// source is one file under experiment/world_sources/ that defines make_<name>_source() plus one line in
// the table of world_source.cpp (docs/ARCHITECTURE.md, "Adding a world source").
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "explore/experiment/config_tree.h"
#include "explore/sensor/sensor.h"
#include "explore/world/generator.h"
#include "explore/grid.h"

namespace explore {

/// A file source's own parameters (read from its world.* keys); each source derives its own.
struct WorldSourceParams {
  virtual ~WorldSourceParams() = default;
};

/// What a file source may take from the rest of the experiment when it loads a file.
struct WorldLoadContext {
  const SensorConfig& sensor;  ///< the run's sensor (a recording takes its ray stride and ranges)
  int threads = 0;             ///< the run's threads (0 = all cores); results must not depend on them
};

/// One kind of file source, as registered in world_source_kinds().
struct WorldSourceKind {
  std::string name;         ///< the files are listed under world.<name>
  std::string summary;      ///< one line: what each entry is (docs and messages)
  bool volumetric = false;  ///< 3D worlds (depth camera) rather than 2D maps (laser)
  /// Real maps or scans that a robot drives around: travel.cost defaults to geodesic. Otherwise (the
  /// generators, the paper's setting, and recordings, whose frames are where the camera was) Euclidean.
  bool imported = false;
  /// The nodes are the recorded frames and their measurements the recorded ones: start, views.*,
  /// sensor.camera intrinsics, the hallucinating oracle and the online planner do not apply.
  bool nodes_are_frames = false;
  /// Reads the source's world.* parameters (not world.<name> itself); throws InputError naming the key.
  std::function<std::shared_ptr<const WorldSourceParams>(ConfigTree&)> read;
  /// Checks the parameters against the run's sensor once it is read (empty: nothing to check).
  std::function<void(const WorldSourceParams&, const SensorConfig&)> check_sensor;
  /// Loads one entry of world.<name> as a world; throws InputError naming the file.
  std::function<World(const WorldSourceParams&, const std::string& file, const WorldLoadContext&)> load;
};

/// Every file source, in the order the docs list them.
const std::vector<WorldSourceKind>& world_source_kinds();

/// The world source of an experiment: the generator, or one kind of file source with its files.
struct WorldSource {
  GeneratorMixture generator;  ///< world.generator, or world.generators with weights, and world.resolutions
  const WorldSourceKind* files_kind = nullptr;      ///< null: generated worlds
  std::vector<std::string> files;                   ///< the world.<name> entries
  std::shared_ptr<const WorldSourceParams> params;  ///< the file source's parameters

  bool from_files() const { return files_kind != nullptr; }
  bool volumetric() const { return from_files() ? files_kind->volumetric : generator.volumetric(); }
  bool imported() const { return from_files() && files_kind->imported; }
  bool nodes_are_frames() const { return from_files() && files_kind->nodes_are_frames; }
  /// The file source's name ("maps", "scenes", "tum"), or the generator's name.
  std::string name() const { return from_files() ? files_kind->name : generator.name(); }
  /// "generator" or the file source's name (episodes.jsonl's world.kind).
  std::string kind_name() const { return from_files() ? files_kind->name : "generator"; }
  /// Loads entry w of the files.
  World load(std::size_t w, const WorldLoadContext& context) const {
    return files_kind->load(*params, files[w], context);
  }
};

/// Image size and pinhole intrinsics of a camera under `prefix` (sensor.camera. or world.camera.).
void read_camera_intrinsics(ConfigTree& tree, const std::string& prefix, CameraConfig& camera);

}  // namespace explore
